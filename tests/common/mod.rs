#[allow(dead_code)]
pub mod master;
pub mod peer;
