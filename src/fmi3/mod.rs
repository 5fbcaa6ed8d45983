//! FMI 3.0 layer (Co-Simulation and Model Exchange) over the same models and the same shared
//! instance logic ([`crate::fmu`]) as the FMI 2.0 layer: the exported `fmi3*` functions, the
//! FMI 3.0 C types, names and logger callback, the FMI 3.0 variable table (arrays,
//! enumerations, the independent time, event indicators), and the modelDescription and
//! terminalsAndIcons writers.
pub mod callbacks;
pub mod exports;
pub mod exports_me;
pub mod exports_other;
pub mod exports_step;
pub mod model_description;
pub mod terminals;
pub mod types;
pub mod values;
pub mod variables;
