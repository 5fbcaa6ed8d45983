//! The models this shared library serves, chosen by GUID (instantiation token) when an
//! instance is made.
//! Adding an FMU: its model file, one line in [`MODELS`], and its XML
//! (`cargo run --bin write-model-descriptions`).
use super::instance::{FmuInstance, Instance, Interface};
use super::logger::Logger;
use super::names::Names;
use crate::models::drivetrain::Drivetrain;
use crate::models::gear_stage::GearStage;
use crate::models::induction_motor::InductionMotor;
use crate::models::load::Load;
use crate::models::planetary_stage::PlanetaryStage;
use crate::models::shaft::Shaft;
use crate::models::{Model, Variable};

/// One model as the FMI layer sees it.
pub struct Entry {
    pub name: &'static str,
    pub guid: &'static str,
    pub make:
        fn(Logger, Option<std::path::PathBuf>, Interface, &'static Names) -> Box<dyn FmuInstance>,
    pub variables: fn() -> &'static [Variable],
}

const fn entry<M: Model>() -> Entry {
    fn make<M: Model>(
        logger: Logger,
        resources: Option<std::path::PathBuf>,
        interface: Interface,
        names: &'static Names,
    ) -> Box<dyn FmuInstance> {
        Box::new(Instance::<M>::new(logger, resources, interface, names))
    }
    Entry {
        name: M::NAME,
        guid: M::GUID,
        make: make::<M>,
        variables: M::variables,
    }
}

/// Code generic over the model, run for every model by [`visit`] (the FMI 3.0 layer builds
/// its variable tables and both layers their modelDescriptions with it).
pub trait Visit {
    fn model<M: Model>(&mut self);
}

/// The one list of models: [`MODELS`] and [`visit`] are written from it.
macro_rules! models {
    ($($m:ty),* $(,)?) => {
        /// Every model.
        pub const MODELS: &[Entry] = &[$(entry::<$m>()),*];

        /// Runs `v` for every model, in the order of [`MODELS`].
        pub fn visit(v: &mut impl Visit) {
            $(v.model::<$m>();)*
        }
    };
}

models!(
    GearStage,
    Shaft,
    InductionMotor,
    Load,
    Drivetrain,
    PlanetaryStage
);

/// A new instance of the model with this GUID for `interface`, finding its resource files
/// in `resources`; the logger back if there is none.
pub fn instantiate(
    guid: &str,
    logger: Logger,
    resources: Option<std::path::PathBuf>,
    interface: Interface,
    names: &'static Names,
) -> Result<Box<dyn FmuInstance>, Logger> {
    match MODELS.iter().find(|e| e.guid == guid) {
        Some(e) => Ok((e.make)(logger, resources, interface, names)),
        None => Err(logger),
    }
}

#[cfg(test)]
mod tests {
    use super::MODELS;
    use crate::models::{Causality, Kind};

    /// Every settable Real and Integer variable of every model declares its admissible range
    /// (a range or a list of choices), and every start value lies inside it: a new FMU that
    /// forgets one fails here.
    #[test]
    fn every_settable_number_has_a_range_holding_its_start() {
        for e in MODELS {
            for v in (e.variables)() {
                let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
                if !settable || !matches!(v.kind, Kind::Real | Kind::Integer) {
                    continue;
                }
                let (lo, hi) = v
                    .bounds()
                    .unwrap_or_else(|| panic!("{}: '{}' has no range", e.name, v.name));
                let x = v.start.expect("numbers have a start value");
                assert!(
                    lo <= x && x <= hi,
                    "{}: '{}' start {x} outside [{lo}, {hi}]",
                    e.name,
                    v.name
                );
                assert!(v.refusal(x).is_none());
                assert!(v.refusal(f64::from_bits(hi.to_bits() + 1)).is_some() || hi == f64::MAX);
            }
        }
    }
}
