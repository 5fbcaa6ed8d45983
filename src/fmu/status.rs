//! Call outcomes, numbered as `fmi2Status` and `fmi3Status` both number them (OK 0,
//! Warning 1, Discard 2, Error 3, Fatal 4), so each FMI layer passes them on unchanged.
pub type Status = u32;
pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
