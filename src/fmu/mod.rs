//! The FMU instance, common to the FMI 2.0 and FMI 3.0 layers: the instance state machine and
//! value-reference dispatch generic over the model, Model Exchange, FMU states, the logger,
//! the guard around every exported call, and the registry of models. Each FMI layer adds only
//! its C signatures, its names and what its standard alone has.
pub mod carray;
mod checks;
pub mod component;
pub mod exchange;
pub mod instance;
pub mod logger;
pub mod names;
pub mod registry;
pub mod resources;
mod state;
pub mod status;
pub mod step;
