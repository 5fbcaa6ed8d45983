//! FMI 2.0 layer (Co-Simulation and Model Exchange), written once for all models: exported C functions, the
//! instance state machine, value-reference dispatch, the logger, FMU-state
//! get/set/serialize, and the modelDescription writer.
pub mod carray;
mod checks;
pub mod exchange;
pub mod exports;
pub mod exports_me;
pub mod exports_status;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod registry;
pub mod resources;
mod state;
pub mod types;
