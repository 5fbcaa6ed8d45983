//! FMI 2.0 layer (Co-Simulation and Model Exchange): the exported `fmi2*` C functions, the
//! FMI 2.0 C types, names and logger callback, and the modelDescription writer. The instance
//! logic they call is the shared one of [`crate::fmu`].
pub mod callbacks;
pub mod exports;
pub mod exports_me;
pub mod exports_status;
pub mod model_description;
pub mod types;
