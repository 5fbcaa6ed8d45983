//! The instance's data as an FMU state holds it ([`Core`]), and the reading of a serialized
//! state, which checks everything in it before it may touch an instance.
use super::instance::Phase;
use crate::models::{Causality, InputSignal, Kind, Model};
use serde::{Deserialize, Serialize};

/// Everything an FMU state snapshot holds.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
pub(super) struct Core<M: Model> {
    pub(super) phase: Phase,
    /// Parameter values by value reference (outputs unused).
    pub(super) values: Vec<f64>,
    /// String parameter values by value reference (empty for other rows).
    pub(super) strings: Vec<String>,
    /// Input signals, in table order of the inputs.
    pub(super) inputs: Vec<InputSignal>,
    pub(super) model: Option<M>,
    pub(super) start_time: f64,
    pub(super) stop_time: Option<f64>,
    pub(super) tolerance: Option<f64>,
    /// Local time \[s\] since `start_time`.
    pub(super) time: f64,
}

pub(super) fn fresh_core<M: Model>() -> Core<M> {
    let vars = M::variables();
    let values = vars.iter().map(|v| v.start.unwrap_or(0.0)).collect();
    let strings = vars.iter().map(|v| v.start_text.to_string()).collect();
    let inputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| InputSignal {
            value: v.start.unwrap_or(0.0),
            ..Default::default()
        })
        .collect();
    Core {
        phase: Phase::Instantiated,
        values,
        strings,
        inputs,
        model: None,
        start_time: 0.0,
        stop_time: None,
        tolerance: None,
        time: 0.0,
    }
}

/// The C strings of String variable values (NUL characters, refused by fmi2SetString and
/// by [`parse_state`], become empty strings).
pub(super) fn c_strings(strings: &[String]) -> Vec<std::ffi::CString> {
    strings
        .iter()
        .map(|s| std::ffi::CString::new(s.as_str()).unwrap_or_default())
        .collect()
}

/// Reads an FMU state body and checks everything in it before it may touch an instance:
/// no trailing bytes, the table sizes of this model, finite numbers, parameter values that
/// are choices where the table says so, a phase that fits the presence of a model, and the
/// model itself re-validated against one rebuilt from the parameters ([`Model::restored`]).
pub(super) fn parse_state<M: Model>(
    bytes: &[u8],
    resources: Option<&std::path::Path>,
) -> Result<Core<M>, String> {
    let (core, rest): (Core<M>, &[u8]) =
        postcard::take_from_bytes(bytes).map_err(|e| format!("FMU state is corrupt: {e}"))?;
    if !rest.is_empty() {
        return Err(format!(
            "FMU state is corrupt: {} bytes after its end",
            rest.len()
        ));
    }
    let vars = M::variables();
    let n_inputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .count();
    if core.values.len() != vars.len()
        || core.strings.len() != vars.len()
        || core.inputs.len() != n_inputs
    {
        return Err("FMU state does not belong to this model".into());
    }
    for (v, &x) in vars.iter().zip(&core.values) {
        let ok = match v.kind {
            _ if !x.is_finite() => false,
            Kind::Boolean => x == 0.0 || x == 1.0,
            Kind::Integer => {
                x.fract() == 0.0 && x.abs() <= i32::MAX as f64 && v.refusal(x).is_none()
            }
            Kind::Real => v.causality != Causality::Parameter || v.refusal(x).is_none(),
            Kind::String => true,
        };
        if !ok {
            return Err(format!(
                "FMU state refused: '{}' = {x} is not valid",
                v.name
            ));
        }
    }
    if !core.inputs.iter().all(InputSignal::is_finite) {
        return Err("FMU state refused: an input is not finite".into());
    }
    let input_vars = vars.iter().filter(|v| v.causality == Causality::Input);
    if let Some(why) = input_vars
        .zip(&core.inputs)
        .find_map(|(v, u)| v.refusal(u.value))
    {
        return Err(format!("FMU state refused: {why}"));
    }
    let times_ok = core.start_time.is_finite()
        && core.time.is_finite()
        && core.time >= 0.0
        && core
            .stop_time
            .is_none_or(|s| s.is_finite() && s >= core.start_time)
        && core.tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
    if !times_ok {
        return Err("FMU state refused: its times are not valid".into());
    }
    let needs_model = matches!(
        core.phase,
        Phase::StepMode | Phase::EventMode | Phase::ContinuousTimeMode | Phase::Terminated
    );
    let may_have_model = needs_model || core.phase == Phase::Error;
    if (needs_model && core.model.is_none()) || (!may_have_model && core.model.is_some()) {
        return Err("FMU state refused: phase and model do not fit".into());
    }
    let mut core = core;
    if let Some(m) = core.model.take() {
        let mut values = core.values.clone();
        M::restore_parameters(&mut values);
        let fresh = M::initialize_with_strings(
            &values,
            &core.strings,
            resources,
            &core.inputs,
            0.0,
            core.tolerance,
        )
        .map_err(|e| format!("FMU state refused: its parameters are invalid: {e}"))?;
        core.model = Some(m.restored(fresh, &core.inputs).map_err(|e| e.to_string())?);
    }
    Ok(core)
}
