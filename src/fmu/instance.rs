//! The instance state machine and value-reference dispatch, generic over [`Model`].
//!
//! States follow the FMI 2.0 Co-Simulation state machine. A call that is not allowed in the
//! current state, or a rejected value, returns `ERROR`, logs why and puts the instance
//! into the error state (from there: get, `fmi2Reset`, `fmi2SetFMUstate`, free).
//!
//! Time: the instance keeps the *local* time, seconds since `startTime`, and gives models
//! local times only; absolute times (`currentCommunicationPoint`, `fmi2LastSuccessfulTime`)
//! are `startTime + local`. A start time of 1.7e9 s therefore costs no resolution inside the
//! model; a communication step whose absolute end rounds to its start is refused.
use super::carray::{In, Out};
use super::checks::{culprit, non_finite_output};
use super::logger::{Category, Logger};
use super::names::Names;
use super::state::{c_strings, fresh_core, parse_state, Core};
use super::status::*;
use super::step::Stepped;
use crate::integrator::Stop;
use crate::models::ranges::MAX_ABS_TIME;
use crate::models::{Causality, InputSignal, Kind, Model, Variability};
use serde::{Deserialize, Serialize};

/// FMI 2.0 states: Co-Simulation's (`StepMode`) and Model Exchange's (`EventMode`,
/// `ContinuousTimeMode`; appended, so Co-Simulation FMU states serialize as before).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepMode,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
    /// Co-Simulation event mode (FMI 3.0 with `eventModeUsed`).
    StepEventMode,
}

impl Phase {
    /// After initialization, before termination: Co-Simulation's step mode or one of Model
    /// Exchange's two modes.
    pub fn running(self) -> bool {
        matches!(
            self,
            Phase::StepMode | Phase::EventMode | Phase::ContinuousTimeMode | Phase::StepEventMode
        )
    }
}

/// The interface an instance was instantiated for (`fmuType`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// States in which values can be read.
pub(super) const READABLE: &[Phase] = &[
    Phase::InitializationMode,
    Phase::StepMode,
    Phase::StepEventMode,
    Phase::EventMode,
    Phase::ContinuousTimeMode,
    Phase::Terminated,
    Phase::Error,
];
/// States in which values can be set.
const WRITABLE: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepMode,
    Phase::StepEventMode,
    Phase::EventMode,
    Phase::ContinuousTimeMode,
];

/// A call's outcome: the status and, for anything but OK, the message to log.
pub type CallResult = Result<(), String>;

/// What the exported functions need from an instance, independent of the model (the Model
/// Exchange functions in [`super::exchange::MeInstance`]).
pub trait FmuInstance: super::exchange::MeInstance {
    fn guid(&self) -> &'static str;
    fn logger(&mut self) -> &mut Logger;
    fn phase(&self) -> Phase;
    /// The interface the instance was instantiated for.
    fn interface(&self) -> Interface;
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
    fn get_real(&mut self, vr: In<u32>, out: Out<f64>) -> CallResult;
    fn get_integer(&mut self, vr: In<u32>, out: Out<i32>) -> CallResult;
    fn get_boolean(&mut self, vr: In<u32>, out: Out<i32>) -> CallResult;
    fn set_real(&mut self, vr: In<u32>, values: In<f64>) -> CallResult;
    fn set_integer(&mut self, vr: In<u32>, values: In<i32>) -> CallResult;
    fn set_boolean(&mut self, vr: In<u32>, values: In<i32>) -> CallResult;
    /// String values, each valid until the next `fmi2SetString`, reset or state restore.
    fn get_string(&self, vr: In<u32>, out: Out<*const std::os::raw::c_char>) -> CallResult;
    /// Sets String variables to `value(i)` (`None`: a NULL string, refused).
    fn set_string(&mut self, vr: In<u32>, value: &dyn Fn(usize) -> Option<String>) -> CallResult;
    fn set_input_derivatives(&mut self, vr: In<u32>, order: In<i32>, values: In<f64>)
        -> CallResult;
    fn get_output_derivatives(&self, vr: In<u32>, order: In<i32>, out: Out<f64>) -> CallResult;
    /// A Co-Simulation step from `t` by `h`, returning early where `stop` allows (see
    /// [`Stepped`]).
    fn do_step(&mut self, t: f64, h: f64, stop: Stop) -> Result<Stepped, String>;
    /// Co-Simulation event mode (FMI 3.0, `eventModeUsed`): from step mode, at the time
    /// reached.
    fn enter_step_event_mode(&mut self) -> CallResult;
    /// Back to step mode from Co-Simulation event mode (`api` names the call).
    fn enter_step_mode(&mut self, api: &str) -> CallResult;
    /// Absolute time of the instance (`startTime` + local time).
    fn time(&self) -> f64;
    fn save_state(&self) -> Vec<u8>;
    fn restore_state(&mut self, bytes: &[u8]) -> CallResult;
    /// Whether `bytes` is a state of this model (checked by `fmi2DeSerializeFMUstate`).
    fn check_state(&self, bytes: &[u8]) -> CallResult;
}

pub struct Instance<M: Model> {
    pub(super) logger: Logger,
    /// The function names of the instance's FMI standard, for its messages.
    pub(super) names: &'static Names,
    pub(super) core: Core<M>,
    pub(super) interface: Interface,
    /// Model Exchange: what the master changed since the model last took it in (the inputs
    /// the model holds, the outputs it caches), see [`super::exchange`].
    pub(super) me_stale: super::exchange::Stale,
    /// `core.strings` as C strings: what fmi2GetString hands out (valid until the next
    /// fmi2SetString, reset or state restore; never reallocated by a get).
    string_c: Vec<std::ffi::CString>,
    /// Input slot of each value reference, if it is an input.
    input_slot: Vec<Option<usize>>,
    /// The FMU's resources folder (from `fmuResourceLocation`), where models find the files
    /// their String parameters name. Not part of an FMU state: a state restored into another
    /// instance reads that instance's files.
    resources: Option<std::path::PathBuf>,
    /// The model of initialization mode and the knowns it was built from (parameters,
    /// strings, inputs, tolerance): a master reading the outputs one at a time builds it
    /// once, not once per output.
    init_cache: std::cell::RefCell<Option<InitCache<M>>>,
}

pub(super) struct InitCache<M> {
    values: Vec<f64>,
    strings: Vec<String>,
    inputs: Vec<InputSignal>,
    tolerance: Option<f64>,
    model: M,
}

impl<M: Model> Instance<M> {
    pub fn new(
        logger: Logger,
        resources: Option<std::path::PathBuf>,
        interface: Interface,
        names: &'static Names,
    ) -> Self {
        let core = fresh_core::<M>();
        let string_c = c_strings(&core.strings);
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
            names,
            core,
            interface,
            me_stale: Default::default(),
            string_c,
            input_slot,
            resources,
            init_cache: std::cell::RefCell::new(None),
        }
    }

    /// Refuses a Co-Simulation function in a Model Exchange instance.
    pub(super) fn co_simulation_only(&self, api: &str) -> CallResult {
        match self.interface {
            Interface::CoSimulation => Ok(()),
            Interface::ModelExchange => Err(format!(
                "{api} is a Co-Simulation function: this instance was instantiated for Model Exchange"
            )),
        }
    }

    pub(super) fn require(&self, allowed: &[Phase], what: &str) -> CallResult {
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
    pub(super) fn output_model(&self) -> Result<std::borrow::Cow<'_, M>, String> {
        match (&self.core.model, self.core.phase) {
            (Some(m), _) => Ok(std::borrow::Cow::Borrowed(m)),
            (None, Phase::InitializationMode) => {
                let c = &self.core;
                let same = |k: &InitCache<M>| {
                    // Bitwise, so that NaN knowns and signed zeros are told apart too.
                    k.values.len() == c.values.len()
                        && k.values
                            .iter()
                            .zip(&c.values)
                            .all(|(a, b)| a.to_bits() == b.to_bits())
                        && k.strings == c.strings
                        && k.inputs == c.inputs
                        && k.tolerance.map(f64::to_bits) == c.tolerance.map(f64::to_bits)
                };
                if let Some(k) = self.init_cache.borrow().as_ref().filter(|k| same(k)) {
                    return Ok(std::borrow::Cow::Owned(k.model.clone()));
                }
                let m = M::initialize_with_strings(
                    &c.values,
                    &c.strings,
                    self.resources.as_deref(),
                    &c.inputs,
                    0.0,
                    c.tolerance,
                )
                .map_err(|e| e.to_string())?;
                *self.init_cache.borrow_mut() = Some(InitCache {
                    values: c.values.clone(),
                    strings: c.strings.clone(),
                    inputs: c.inputs.clone(),
                    tolerance: c.tolerance,
                    model: m.clone(),
                });
                Ok(std::borrow::Cow::Owned(m))
            }
            _ => Err("outputs are not available before initialization".into()),
        }
    }

    /// Reads the variables `vr` one by one, handing each value to `put(i, value)`: nothing is
    /// allocated by the size of the request, and a bad value reference stops the call there.
    fn get_values(
        &self,
        vr: In<u32>,
        mut put: impl FnMut(usize, f64),
        kinds: &[Kind],
        api: &str,
    ) -> CallResult {
        self.require(READABLE, api)?;
        let mut model = None;
        for i in 0..vr.len() {
            let r = vr.get(i);
            if let Some(x) = self.state_variable(r, kinds, api)? {
                put(i, x);
                continue;
            }
            let v = self.var(r)?;
            Self::check_kind(v, kinds, api)?;
            let x = match v.causality {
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
                    let x = model.as_ref().unwrap().output(r, &self.core.inputs);
                    if !x.is_finite() {
                        return Err(format!("{api}: output '{}' is {x} (not finite): the state of the model is not valid", v.name));
                    }
                    x
                }
            };
            put(i, x);
        }
        Ok(())
    }

    /// Sets the variables `vr` one by one to `value(i)`; as [`Instance::get_values`], nothing
    /// is allocated by the size of the request.
    fn set_values(
        &mut self,
        vr: In<u32>,
        value: impl Fn(usize) -> f64,
        kinds: &[Kind],
        api: &str,
    ) -> CallResult {
        self.require(WRITABLE, api)?;
        for i in 0..vr.len() {
            let r = vr.get(i);
            if let Some(name) = super::exchange::state_variable_name::<M>(r) {
                return Err(format!("{api}: '{name}' is a continuous state or its derivative (causality local): Model Exchange sets the states by {}", self.names.set_continuous_states));
            }
            let v = self.var(r)?;
            Self::check_kind(v, kinds, api)?;
            if self.core.phase == Phase::ContinuousTimeMode && v.causality != Causality::Input {
                return Err(format!("{api}: '{}' cannot be set in continuous-time mode (only continuous Real inputs can)", v.name));
            }
            let x = value(i);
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
                    if v.variability == Variability::Fixed && self.core.phase.running() {
                        return Err(format!("{api}: '{}' is a fixed parameter and cannot be set after initialization", v.name));
                    }
                    if self.core.phase == Phase::ContinuousTimeMode {
                        return Err(format!("{api}: '{}' is a tunable parameter: it may change in event mode only ({} first), not in continuous-time mode", self.names.enter_event_mode, v.name));
                    }
                    if let Some(why) = v.refusal(x) {
                        return Err(format!("{api}: {why}"));
                    }
                    if v.variability == Variability::Tunable && self.core.phase.running() {
                        if let Some(m) = self.core.model.as_mut() {
                            m.set_tunable(r, x)
                                .map_err(|e| format!("{api}: '{}' = {x} refused: {e}", v.name))?;
                        }
                    }
                    self.core.values[r as usize] = x;
                    self.me_stale.outputs = true;
                }
                Causality::Input => {
                    if let Some(why) = v.refusal(x) {
                        return Err(format!("{api}: {why}"));
                    }
                    let slot = self.input_slot[r as usize].unwrap();
                    self.core.inputs[slot] = InputSignal {
                        value: x,
                        t_ref: self.core.time,
                        der: [0.0, 0.0],
                    };
                    self.inputs_set(slot);
                    self.me_stale.inputs = true;
                }
            }
        }
        Ok(())
    }

    /// The input of slot `slot` was set at this communication point: tell the model (a TLM
    /// port's wave is then the coming step's start value, see [`Model::inputs_set`]).
    fn inputs_set(&mut self, slot: usize) {
        if let Some(m) = self.core.model.as_mut() {
            m.inputs_set(slot);
        }
    }
}

/// The value and value-reference arrays of one call have one length (`nvr`) by the FMI
/// signature; [`Out`]/[`In`] built from the same `nvr` always agree, this guards other callers.
fn check_lengths(a: usize, b: usize) -> CallResult {
    if a == b {
        Ok(())
    } else {
        Err(format!("array lengths differ: {a} and {b}"))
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

    fn interface(&self) -> Interface {
        self.interface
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
        let api = self.names.setup_experiment;
        self.require(&[Phase::Instantiated], api)?;
        if !(start.is_finite() && start.abs() <= MAX_ABS_TIME) {
            return Err(format!(
                "{api}: startTime must be in [-{MAX_ABS_TIME:e}, {MAX_ABS_TIME:e}] s (beyond, the absolute time cannot resolve steps of 2 microseconds), got {start}"
            ));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start && s <= MAX_ABS_TIME) {
                return Err(format!(
                    "{api}: stopTime must be >= startTime and <= {MAX_ABS_TIME:e} s, got {s}"
                ));
            }
        }
        if let Some(t) = tolerance {
            if !(t.is_finite() && t > 0.0 && t < 1.0) {
                return Err(format!("{api}: tolerance must be in (0, 1), got {t}"));
            }
        }
        let c = &mut self.core;
        (c.tolerance, c.start_time, c.stop_time, c.time) = (tolerance, start, stop, 0.0);
        Ok(())
    }

    fn enter_initialization_mode(&mut self) -> CallResult {
        self.require(&[Phase::Instantiated], self.names.enter_initialization_mode)?;
        self.core.phase = Phase::InitializationMode;
        Ok(())
    }

    fn exit_initialization_mode(&mut self) -> CallResult {
        let api = self.names.exit_initialization_mode;
        self.require(&[Phase::InitializationMode], api)?;
        let c = &mut self.core;
        let m = M::initialize_with_strings(
            &c.values,
            &c.strings,
            self.resources.as_deref(),
            &c.inputs,
            0.0,
            c.tolerance,
        )
        .map_err(|e| format!("{api}: invalid parameter {e}"))?;
        if let Some((out, x)) = non_finite_output(&m, &c.inputs) {
            let cause = culprit::<M>(
                &c.values,
                &c.strings,
                self.resources.as_deref(),
                &c.inputs,
                c.tolerance,
            );
            return Err(format!(
                "{api}: {cause} makes the output '{out}' {x} (not finite): refused"
            ));
        }
        let mut m = m;
        if self.interface == Interface::ModelExchange {
            super::exchange::enter(&mut m, &c.inputs, api)?;
        } else if let (Some((h, var)), Some(stop)) = (m.step_limit(), c.stop_time) {
            let horizon = stop - c.start_time;
            let resolution = 4.0 * f64::EPSILON * horizon;
            if h <= resolution {
                return Err(format!("{api}: invalid parameter {var}: {h:e} s is below the time resolution {resolution:.3e} s of the experiment (4 ulps of the {horizon} s from startTime to stopTime)"));
            }
        }
        let report = m.initialization_report();
        c.model = Some(m);
        c.time = 0.0;
        c.phase = match self.interface {
            Interface::CoSimulation => Phase::StepMode,
            Interface::ModelExchange => Phase::EventMode,
        };
        if let Some(msg) = report {
            if self.logger.enabled(Category::Events) {
                self.logger
                    .log(OK, Category::Events, &format!("initialization: {msg}"));
            }
        }
        Ok(())
    }

    fn terminate(&mut self) -> CallResult {
        self.require(
            &[
                Phase::StepMode,
                Phase::StepEventMode,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
            ],
            self.names.terminate,
        )?;
        self.core.phase = Phase::Terminated;
        Ok(())
    }

    fn reset(&mut self) -> CallResult {
        self.require(
            &[
                Phase::Instantiated,
                Phase::InitializationMode,
                Phase::StepMode,
                Phase::EventMode,
                Phase::ContinuousTimeMode,
                Phase::StepEventMode,
                Phase::Terminated,
                Phase::Error,
            ],
            self.names.reset,
        )?;
        self.core = fresh_core::<M>();
        self.string_c = c_strings(&self.core.strings);
        self.me_stale = Default::default();
        Ok(())
    }

    fn get_real(&mut self, vr: In<u32>, mut out: Out<f64>) -> CallResult {
        self.me_sync(true);
        check_lengths(vr.len(), out.len())?;
        self.get_values(vr, |i, x| out.set(i, x), &[Kind::Real], self.names.get_real)
    }

    fn get_integer(&mut self, vr: In<u32>, mut out: Out<i32>) -> CallResult {
        self.me_sync(true);
        check_lengths(vr.len(), out.len())?;
        self.get_values(
            vr,
            |i, x| out.set(i, x as i32),
            &[Kind::Integer],
            self.names.get_integer,
        )
    }

    fn get_boolean(&mut self, vr: In<u32>, mut out: Out<i32>) -> CallResult {
        self.me_sync(true);
        check_lengths(vr.len(), out.len())?;
        let put = |i, x: f64| out.set(i, (x != 0.0) as i32);
        self.get_values(vr, put, &[Kind::Boolean], self.names.get_boolean)
    }

    fn set_real(&mut self, vr: In<u32>, values: In<f64>) -> CallResult {
        check_lengths(vr.len(), values.len())?;
        self.set_values(vr, |i| values.get(i), &[Kind::Real], self.names.set_real)
    }

    fn set_integer(&mut self, vr: In<u32>, values: In<i32>) -> CallResult {
        check_lengths(vr.len(), values.len())?;
        self.set_values(
            vr,
            |i| values.get(i) as f64,
            &[Kind::Integer],
            self.names.set_integer,
        )
    }

    fn set_boolean(&mut self, vr: In<u32>, values: In<i32>) -> CallResult {
        check_lengths(vr.len(), values.len())?;
        let value = |i| (values.get(i) != 0) as i32 as f64;
        self.set_values(vr, value, &[Kind::Boolean], self.names.set_boolean)
    }

    fn get_string(&self, vr: In<u32>, mut out: Out<*const std::os::raw::c_char>) -> CallResult {
        let api = self.names.get_string;
        self.require(READABLE, api)?;
        check_lengths(vr.len(), out.len())?;
        for i in 0..vr.len() {
            let r = vr.get(i);
            let v = self.var(r)?;
            Self::check_kind(v, &[Kind::String], api)?;
            out.set(i, self.string_c[r as usize].as_ptr());
        }
        Ok(())
    }

    fn set_string(&mut self, vr: In<u32>, value: &dyn Fn(usize) -> Option<String>) -> CallResult {
        let api = self.names.set_string;
        self.require(WRITABLE, api)?;
        for i in 0..vr.len() {
            let r = vr.get(i);
            let v = self.var(r)?;
            Self::check_kind(v, &[Kind::String], api)?;
            if v.variability == Variability::Fixed && self.core.phase.running() {
                return Err(format!(
                    "{api}: '{}' is a fixed parameter and cannot be set after initialization",
                    v.name
                ));
            }
            let x = value(i).ok_or_else(|| format!("{api}: '{}': the value is NULL", v.name))?;
            let c = std::ffi::CString::new(x.clone())
                .map_err(|_| format!("{api}: '{}' must not contain NUL", v.name))?;
            self.core.strings[r as usize] = x;
            self.string_c[r as usize] = c;
        }
        Ok(())
    }

    fn set_input_derivatives(
        &mut self,
        vr: In<u32>,
        order: In<i32>,
        values: In<f64>,
    ) -> CallResult {
        let api = self.names.set_input_derivatives;
        self.co_simulation_only(api)?;
        self.require(WRITABLE, api)?;
        check_lengths(vr.len(), order.len())?;
        check_lengths(vr.len(), values.len())?;
        for i in 0..vr.len() {
            let (r, o, x) = (vr.get(i), order.get(i), values.get(i));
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
            self.inputs_set(slot);
        }
        Ok(())
    }

    fn get_output_derivatives(&self, vr: In<u32>, order: In<i32>, mut out: Out<f64>) -> CallResult {
        let api = self.names.get_output_derivatives;
        self.co_simulation_only(api)?;
        self.require(&[Phase::StepMode, Phase::Terminated, Phase::Error], api)?;
        check_lengths(vr.len(), order.len())?;
        check_lengths(vr.len(), out.len())?;
        for i in 0..vr.len() {
            let (r, o) = (vr.get(i), order.get(i));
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
            let d = self
                .output_model()?
                .output_derivative(r, o, &self.core.inputs)
                .ok_or_else(|| format!("{api}: no derivative for '{}'", v.name))?;
            out.set(i, d);
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, stop: Stop) -> Result<Stepped, String> {
        self.step(t, h, stop)
    }

    fn enter_step_event_mode(&mut self) -> CallResult {
        self.require(&[Phase::StepMode], self.names.enter_event_mode)?;
        self.core.phase = Phase::StepEventMode;
        Ok(())
    }

    fn enter_step_mode(&mut self, api: &str) -> CallResult {
        self.require(&[Phase::StepEventMode], api)?;
        self.core.phase = Phase::StepMode;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.core.start_time + self.core.time
    }

    fn save_state(&self) -> Vec<u8> {
        postcard::to_stdvec(&self.core).expect("state serializes")
    }

    fn restore_state(&mut self, bytes: &[u8]) -> CallResult {
        let core = parse_state::<M>(bytes, self.resources.as_deref())?;
        let me_phase = matches!(core.phase, Phase::EventMode | Phase::ContinuousTimeMode);
        if me_phase != (self.interface == Interface::ModelExchange) && core.phase.running() {
            return Err(format!(
                "FMU state refused: it was taken in {:?} of the other interface than this instance's ({:?})",
                core.phase, self.interface
            ));
        }
        self.core = core;
        self.me_stale = super::exchange::Stale {
            inputs: true,
            outputs: true,
        };
        self.string_c = c_strings(&self.core.strings);
        self.logger.log(OK, Category::Events, "FMU state restored");
        Ok(())
    }

    fn check_state(&self, bytes: &[u8]) -> CallResult {
        parse_state::<M>(bytes, self.resources.as_deref()).map(|_| ())
    }
}
