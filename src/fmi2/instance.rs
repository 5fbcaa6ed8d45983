//! The instance state machine and value-reference dispatch, generic over [`Model`].
//!
//! States follow the FMI 2.0 Co-Simulation state machine. A call that is not allowed in the
//! current state, or a rejected value, returns `fmi2Error`, logs why and puts the instance
//! into the error state (from there: get, `fmi2Reset`, `fmi2SetFMUstate`, free).
use super::logger::{Category, Logger};
use super::types::*;
use crate::models::{Causality, InputSignal, Kind, Model, Variability};
use serde::{Deserialize, Serialize};

/// FMI 2.0 Co-Simulation states.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Error,
}

/// States in which values can be read.
const READABLE: &[Phase] = &[
    Phase::InitializationMode,
    Phase::StepMode,
    Phase::Terminated,
    Phase::Error,
];
/// States in which values can be set.
const WRITABLE: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepMode,
];

/// A call's outcome: the status and, for anything but OK, the message to log.
pub type CallResult = Result<(), String>;

/// What the exported functions need from an instance, independent of the model.
pub trait FmuInstance {
    fn guid(&self) -> &'static str;
    fn logger(&mut self) -> &mut Logger;
    fn phase(&self) -> Phase;
    fn set_error(&mut self);
    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult;
    fn enter_initialization_mode(&mut self) -> CallResult;
    fn exit_initialization_mode(&mut self) -> CallResult;
    fn terminate(&mut self) -> CallResult;
    fn reset(&mut self) -> CallResult;
    fn get_real(&self, vr: &[u32], out: &mut [f64]) -> CallResult;
    fn get_integer(&self, vr: &[u32], out: &mut [i32]) -> CallResult;
    fn get_boolean(&self, vr: &[u32], out: &mut [i32]) -> CallResult;
    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> CallResult;
    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> CallResult;
    fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> CallResult;
    /// String values, valid until the next call on this instance.
    fn get_string(&mut self, vr: &[u32]) -> Result<Vec<*const std::os::raw::c_char>, String>;
    fn set_string(&mut self, vr: &[u32], values: &[String]) -> CallResult;
    fn set_input_derivatives(&mut self, vr: &[u32], order: &[i32], values: &[f64]) -> CallResult;
    fn get_output_derivatives(&self, vr: &[u32], order: &[i32], out: &mut [f64]) -> CallResult;
    fn do_step(&mut self, t: f64, h: f64) -> CallResult;
    fn time(&self) -> f64;
    fn save_state(&self) -> Vec<u8>;
    fn restore_state(&mut self, bytes: &[u8]) -> CallResult;
    /// Whether `bytes` is a state of this model (checked by `fmi2DeSerializeFMUstate`).
    fn check_state(&self, bytes: &[u8]) -> CallResult;
}

/// Everything an FMU state snapshot holds.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
struct Core<M: Model> {
    phase: Phase,
    /// Parameter values by value reference (outputs unused).
    values: Vec<f64>,
    /// String parameter values by value reference (empty for other rows).
    strings: Vec<String>,
    /// Input signals, in table order of the inputs.
    inputs: Vec<InputSignal>,
    model: Option<M>,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    time: f64,
}

pub struct Instance<M: Model> {
    logger: Logger,
    core: Core<M>,
    /// The strings the last fmi2GetString returned (kept alive until the next call).
    string_out: Vec<std::ffi::CString>,
    /// Input slot of each value reference, if it is an input.
    input_slot: Vec<Option<usize>>,
}

fn fresh_core<M: Model>() -> Core<M> {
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

fn parse_state<M: Model>(bytes: &[u8]) -> Result<Core<M>, String> {
    let core: Core<M> =
        postcard::from_bytes(bytes).map_err(|e| format!("FMU state is corrupt: {e}"))?;
    let n_inputs = M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .count();
    if core.values.len() != M::variables().len()
        || core.strings.len() != M::variables().len()
        || core.inputs.len() != n_inputs
        || (core.phase == Phase::StepMode && core.model.is_none())
    {
        return Err("FMU state does not belong to this model".into());
    }
    Ok(core)
}

impl<M: Model> Instance<M> {
    pub fn new(logger: Logger) -> Self {
        let mut n = 0;
        let input_slot = M::variables()
            .iter()
            .map(|v| {
                (v.causality == Causality::Input).then(|| {
                    n += 1;
                    n - 1
                })
            })
            .collect();
        Instance {
            logger,
            core: fresh_core::<M>(),
            string_out: Vec::new(),
            input_slot,
        }
    }

    fn require(&self, allowed: &[Phase], what: &str) -> CallResult {
        if allowed.contains(&self.core.phase) {
            Ok(())
        } else {
            Err(format!(
                "{what} is not allowed in state {:?}",
                self.core.phase
            ))
        }
    }

    fn var(&self, vr: u32) -> Result<&'static crate::models::Variable, String> {
        M::variables()
            .get(vr as usize)
            .ok_or_else(|| format!("unknown value reference {vr}"))
    }

    fn check_kind(v: &crate::models::Variable, want: &[Kind], api: &str) -> CallResult {
        let ok = want.contains(&v.kind);
        if ok {
            Ok(())
        } else {
            Err(format!(
                "{api}: variable '{}' (vr {}) is of type {:?}",
                v.name, v.vr, v.kind
            ))
        }
    }

    /// Model for outputs: the running one, or in initialization mode one built from the
    /// current parameters (once per call).
    fn output_model(&self) -> Result<std::borrow::Cow<'_, M>, String> {
        match (&self.core.model, self.core.phase) {
            (Some(m), _) => Ok(std::borrow::Cow::Borrowed(m)),
            (None, Phase::InitializationMode) => {
                let c = &self.core;
                let m = M::initialize_with_strings(
                    &c.values,
                    &c.strings,
                    &c.inputs,
                    c.start_time,
                    c.tolerance,
                )
                .map_err(|e| e.to_string())?;
                Ok(std::borrow::Cow::Owned(m))
            }
            _ => Err("outputs are not available before initialization".into()),
        }
    }

    fn get_values(&self, vr: &[u32], out: &mut [f64], kinds: &[Kind], api: &str) -> CallResult {
        self.require(READABLE, api)?;
        let mut model = None;
        for (i, &r) in vr.iter().enumerate() {
            let v = self.var(r)?;
            Self::check_kind(v, kinds, api)?;
            out[i] = match v.causality {
                Causality::Parameter => self.core.values[r as usize],
                Causality::Input => {
                    self.core.inputs[self.input_slot[r as usize].unwrap()].at(self.core.time)
                }
                Causality::Output => {
                    if model.is_none() {
                        model = Some(
                            self.output_model()
                                .map_err(|e| format!("{api}: '{}': {e}", v.name))?,
                        );
                    }
                    model.as_ref().unwrap().output(r, &self.core.inputs)
                }
            };
        }
        Ok(())
    }

    fn set_values(&mut self, vr: &[u32], values: &[f64], kinds: &[Kind], api: &str) -> CallResult {
        self.require(WRITABLE, api)?;
        for (&r, &x) in vr.iter().zip(values) {
            let v = self.var(r)?;
            Self::check_kind(v, kinds, api)?;
            if !x.is_finite() {
                return Err(format!("{api}: '{}' must be finite, got {x}", v.name));
            }
            match v.causality {
                Causality::Output => {
                    return Err(format!(
                        "{api}: '{}' is an output and cannot be set",
                        v.name
                    ))
                }
                Causality::Parameter => {
                    if v.variability == Variability::Fixed && self.core.phase == Phase::StepMode {
                        return Err(format!("{api}: '{}' is a fixed parameter and cannot be set after initialization", v.name));
                    }
                    if !v.choices.is_empty() && !v.choices.iter().any(|c| c.0 as f64 == x) {
                        let allowed: Vec<String> = v
                            .choices
                            .iter()
                            .map(|(n, d)| format!("{n} ({d})"))
                            .collect();
                        return Err(format!(
                            "{api}: '{}' = {x} is not one of {}",
                            v.name,
                            allowed.join(", ")
                        ));
                    }
                    self.core.values[r as usize] = x;
                }
                Causality::Input => {
                    let slot = self.input_slot[r as usize].unwrap();
                    self.core.inputs[slot] = InputSignal {
                        value: x,
                        t_ref: self.core.time,
                        der: [0.0, 0.0],
                    };
                }
            }
        }
        Ok(())
    }
}

impl<M: Model> FmuInstance for Instance<M> {
    fn guid(&self) -> &'static str {
        M::GUID
    }

    fn logger(&mut self) -> &mut Logger {
        &mut self.logger
    }

    fn phase(&self) -> Phase {
        self.core.phase
    }

    fn set_error(&mut self) {
        self.core.phase = Phase::Error;
    }

    fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult {
        self.require(&[Phase::Instantiated], "fmi2SetupExperiment")?;
        if !start.is_finite() {
            return Err(format!(
                "fmi2SetupExperiment: startTime must be finite, got {start}"
            ));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(format!(
                    "fmi2SetupExperiment: stopTime must be finite and >= startTime, got {s}"
                ));
            }
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!(
                    "fmi2SetupExperiment: tolerance must be finite and > 0, got {t}"
                ));
            }
        }
        let c = &mut self.core;
        (c.tolerance, c.start_time, c.stop_time, c.time) = (tolerance, start, stop, start);
        for u in &mut c.inputs {
            u.t_ref = start;
        }
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> CallResult {
        self.require(&[Phase::Instantiated], "fmi2EnterInitializationMode")?;
        self.core.phase = Phase::InitializationMode;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> CallResult {
        self.require(&[Phase::InitializationMode], "fmi2ExitInitializationMode")?;
        let c = &mut self.core;
        let m =
            M::initialize_with_strings(&c.values, &c.strings, &c.inputs, c.start_time, c.tolerance)
                .map_err(|e| format!("fmi2ExitInitializationMode: invalid parameter {e}"))?;
        c.model = Some(m);
        c.time = c.start_time;
        c.phase = Phase::StepMode;
        Ok(())
    }

    fn terminate(&mut self) -> CallResult {
        self.require(&[Phase::StepMode], "fmi2Terminate")?;
        self.core.phase = Phase::Terminated;
        Ok(())
    }

    fn reset(&mut self) -> CallResult {
        self.require(
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepMode,
                Phase::Terminated,
                Phase::Error,
            ],
            "fmi2Reset",
        )?;
        self.core = fresh_core::<M>();
        Ok(())
    }

    fn get_real(&self, vr: &[u32], out: &mut [f64]) -> CallResult {
        self.get_values(vr, out, &[Kind::Real], "fmi2GetReal")
    }

    fn get_integer(&self, vr: &[u32], out: &mut [i32]) -> CallResult {
        let mut tmp = vec![0.0; vr.len()];
        self.get_values(vr, &mut tmp, &[Kind::Integer], "fmi2GetInteger")?;
        for (o, t) in out.iter_mut().zip(tmp) {
            *o = t as i32;
        }
        Ok(())
    }

    fn get_boolean(&self, vr: &[u32], out: &mut [i32]) -> CallResult {
        let mut tmp = vec![0.0; vr.len()];
        self.get_values(vr, &mut tmp, &[Kind::Boolean], "fmi2GetBoolean")?;
        for (o, t) in out.iter_mut().zip(tmp) {
            *o = (t != 0.0) as i32;
        }
        Ok(())
    }

    fn set_real(&mut self, vr: &[u32], values: &[f64]) -> CallResult {
        self.set_values(vr, values, &[Kind::Real], "fmi2SetReal")
    }

    fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> CallResult {
        let v: Vec<f64> = values.iter().map(|&x| x as f64).collect();
        self.set_values(vr, &v, &[Kind::Integer], "fmi2SetInteger")
    }

    fn set_boolean(&mut self, vr: &[u32], values: &[i32]) -> CallResult {
        let v: Vec<f64> = values.iter().map(|&x| (x != 0) as i32 as f64).collect();
        self.set_values(vr, &v, &[Kind::Boolean], "fmi2SetBoolean")
    }

    fn get_string(&mut self, vr: &[u32]) -> Result<Vec<*const std::os::raw::c_char>, String> {
        let api = "fmi2GetString";
        self.require(READABLE, api)?;
        let mut out = Vec::with_capacity(vr.len());
        for &r in vr {
            let v = self.var(r)?;
            Self::check_kind(v, &[Kind::String], api)?;
            // Strings set through fmi2SetString contain no NUL (checked there).
            out.push(
                std::ffi::CString::new(self.core.strings[r as usize].clone()).unwrap_or_default(),
            );
        }
        self.string_out = out;
        Ok(self.string_out.iter().map(|c| c.as_ptr()).collect())
    }

    fn set_string(&mut self, vr: &[u32], values: &[String]) -> CallResult {
        let api = "fmi2SetString";
        self.require(WRITABLE, api)?;
        for (&r, x) in vr.iter().zip(values) {
            let v = self.var(r)?;
            Self::check_kind(v, &[Kind::String], api)?;
            if v.variability == Variability::Fixed && self.core.phase == Phase::StepMode {
                return Err(format!(
                    "{api}: '{}' is a fixed parameter and cannot be set after initialization",
                    v.name
                ));
            }
            self.core.strings[r as usize] = x.clone();
        }
        Ok(())
    }

    fn set_input_derivatives(&mut self, vr: &[u32], order: &[i32], values: &[f64]) -> CallResult {
        let api = "fmi2SetRealInputDerivatives";
        self.require(WRITABLE, api)?;
        for ((&r, &o), &x) in vr.iter().zip(order).zip(values) {
            let v = self.var(r)?;
            let slot = self.input_slot[r as usize]
                .ok_or_else(|| format!("{api}: '{}' is not an input", v.name))?;
            if !(1..=2).contains(&o) {
                return Err(format!(
                    "{api}: order {o} for '{}' is not supported (1 or 2)",
                    v.name
                ));
            }
            if !x.is_finite() {
                return Err(format!(
                    "{api}: derivative of '{}' must be finite, got {x}",
                    v.name
                ));
            }
            let t = self.core.time;
            let u = &mut self.core.inputs[slot];
            // Re-base the polynomial at the current time, keeping its value and other order.
            let (value, d1) = (u.at(t), u.rate(t));
            *u = InputSignal {
                value,
                t_ref: t,
                der: [d1, u.der[1]],
            };
            u.der[(o - 1) as usize] = x;
        }
        Ok(())
    }

    fn get_output_derivatives(&self, vr: &[u32], order: &[i32], out: &mut [f64]) -> CallResult {
        let api = "fmi2GetRealOutputDerivatives";
        self.require(&[Phase::StepMode, Phase::Terminated, Phase::Error], api)?;
        for (i, (&r, &o)) in vr.iter().zip(order).enumerate() {
            let v = self.var(r)?;
            if v.causality != Causality::Output || v.kind != Kind::Real {
                return Err(format!("{api}: '{}' is not a Real output", v.name));
            }
            if o != 1 {
                return Err(format!(
                    "{api}: order {o} for '{}' exceeds maxOutputDerivativeOrder = 1",
                    v.name
                ));
            }
            out[i] = self
                .output_model()?
                .output_derivative(r, o, &self.core.inputs)
                .ok_or_else(|| format!("{api}: no derivative for '{}'", v.name))?;
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        self.require(&[Phase::StepMode], "fmi2DoStep")?;
        let c = &mut self.core;
        if !t.is_finite() || !h.is_finite() || h < 0.0 {
            return Err(format!("fmi2DoStep: currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, the step >= 0"));
        }
        if (t - c.time).abs() > 1e-9 * c.time.abs().max(1.0) {
            return Err(format!(
                "fmi2DoStep: currentCommunicationPoint = {t} does not match the FMU time {}",
                c.time
            ));
        }
        if let Some(stop) = c.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!(
                    "fmi2DoStep: step to {} passes the stopTime {stop}",
                    t + h
                ));
            }
        }
        if h == 0.0 {
            return Ok(());
        }
        let m = c.model.as_mut().expect("model exists in step mode");
        m.do_step(&c.inputs, t, h)
            .map_err(|e| format!("fmi2DoStep at t = {t}: {e}"))?;
        c.time = t + h;
        if self.logger.enabled(Category::Events) {
            if let Some(msg) = m.event_report() {
                self.logger.log(
                    fmi2OK,
                    Category::Events,
                    &format!("step to t = {}: {msg}", t + h),
                );
            }
        }
        Ok(())
    }

    fn time(&self) -> f64 {
        self.core.time
    }

    fn save_state(&self) -> Vec<u8> {
        postcard::to_stdvec(&self.core).expect("state serializes")
    }

    fn restore_state(&mut self, bytes: &[u8]) -> CallResult {
        self.core = parse_state::<M>(bytes)?;
        self.logger
            .log(fmi2OK, Category::Events, "FMU state restored");
        Ok(())
    }

    fn check_state(&self, bytes: &[u8]) -> CallResult {
        parse_state::<M>(bytes).map(|_| ())
    }
}
