//! The models this shared library serves, chosen by GUID in `fmi2Instantiate`.
//! Adding an FMU: one line here, one model file, one XML.
use super::instance::{FmuInstance, Instance};
use super::logger::Logger;
use crate::models::gear_stage::GearStage;
use crate::models::Model;

/// `(name, guid)` of every model.
pub fn models() -> Vec<(&'static str, &'static str)> {
    vec![(GearStage::NAME, GearStage::GUID)]
}

/// A new instance of the model with this GUID; the logger back if there is none.
pub fn instantiate(guid: &str, logger: Logger) -> Result<Box<dyn FmuInstance>, Logger> {
    match guid {
        g if g == GearStage::GUID => Ok(Box::new(Instance::<GearStage>::new(logger))),
        _ => Err(logger),
    }
}
