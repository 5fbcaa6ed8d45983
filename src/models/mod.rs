//! Models layer: one file per FMU. A model holds its states, derivatives, events and a
//! table of variables, and plugs into the FMI layer through the [`Model`] trait. It knows
//! the physics and the integrator, never the FMI C API.
pub mod drivetrain;
pub mod exchange;
pub mod files;
pub mod gear_stage;
#[macro_use]
pub mod mesh;
pub mod induction_motor;
pub mod load;
pub mod params;
pub mod planetary;
pub mod planetary_stage;
#[macro_use]
pub mod port;
pub mod ranges;
pub mod shaft;

use serde::{de::DeserializeOwned, Deserialize, Serialize};

/// Scalar type of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
    /// Text; only as a parameter (value in the instance's string table, not in `values`).
    String,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Parameter fixed after initialization.
    Fixed,
    /// Parameter that may also be set in step mode, between steps ([`Model::set_tunable`]).
    Tunable,
    Discrete,
    Continuous,
}

/// One row of a model's variable table. Value references are the row index.
///
/// Tables are static data (`static TABLE: [Variable; N] = table::join(...)`), built at
/// compile time by the `const fn`s of [`table`]: nothing is allocated when the library is
/// loaded or a model first used, so loading and unloading the library leaks nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value (parameters and inputs); Booleans as 0/1. None for Strings.
    pub start: Option<f64>,
    /// Start value of a String parameter ("" for other kinds).
    pub start_text: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// For outputs: the inputs (value references) it depends on directly at a communication
    /// point (`<ModelStructure><Outputs>`). In initialization mode the dependencies can be
    /// wider: see [`Model::initial_dependencies`].
    pub depends_on: &'static [u32],
    /// For Integer choices: the allowed values and their meaning (written as min/max and
    /// in the description; checked by `fmi2SetInteger`). FMI 2.0 Enumerations would say
    /// this more directly, but libcosim ignores Enumeration variables, so choices are Integers.
    pub choices: &'static [(i32, &'static str)],
    /// Admissible values of a settable Real or Integer variable (written as `min`/`max` and
    /// checked by the FMI layer where a value enters; see [`ranges`]). `None` for outputs,
    /// Booleans, Strings and choices (whose list is the range).
    pub range: Option<ranges::Range>,
}

impl Variable {
    /// The admissible interval `[min, max]` of a settable numeric variable: its declared range,
    /// or for choices the smallest and largest choice.
    pub fn bounds(&self) -> Option<(f64, f64)> {
        if let Some(r) = self.range {
            return Some((r.min, r.max));
        }
        let lo = self.choices.iter().map(|c| c.0).min()?;
        let hi = self.choices.iter().map(|c| c.0).max()?;
        Some((lo as f64, hi as f64))
    }

    /// Why `x` is not admissible for this variable, if it is not: outside its declared range
    /// or not one of its choices (the text of the FMI layer's error message).
    pub fn refusal(&self, x: f64) -> Option<String> {
        if !self.choices.is_empty() {
            if self.choices.iter().any(|c| c.0 as f64 == x) {
                return None;
            }
            let allowed: Vec<String> = self
                .choices
                .iter()
                .map(|(n, d)| format!("{n} ({d})"))
                .collect();
            return Some(format!(
                "'{}' = {x} is not one of {}",
                self.name,
                allowed.join(", ")
            ));
        }
        let r = self.range?;
        if r.contains(x) {
            return None;
        }
        let unit = if self.unit.is_empty() || self.unit == "1" {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        Some(format!(
            "'{}' = {} is outside its admissible range [{}, {}]{unit} ({})",
            self.name,
            ranges::number(x),
            ranges::number(r.min),
            ranges::number(r.max),
            r.quantity
        ))
    }

    /// The description as written to the modelDescription: for choices, followed by the list
    /// of allowed values (`"mesh stiffness model: 1 constant, 2 Fourier"`).
    pub fn full_description(&self) -> String {
        if self.choices.is_empty() {
            return self.description.to_string();
        }
        let list: Vec<String> = self
            .choices
            .iter()
            .map(|(v, n)| format!("{v} {n}"))
            .collect();
        format!("{}: {}", self.description, list.join(", "))
    }
}

/// An input signal, extrapolated by its derivatives (FMI `canInterpolateInputs`):
/// `u(t) = value + d1*(t - t_ref) + d2*(t - t_ref)^2/2`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct InputSignal {
    pub value: f64,
    pub t_ref: f64,
    pub der: [f64; 2],
}

impl InputSignal {
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        let dt = t - self.t_ref;
        self.value + dt * (self.der[0] + 0.5 * dt * self.der[1])
    }

    /// `du/dt` at `t`.
    #[inline]
    pub fn rate(&self, t: f64) -> f64 {
        self.der[0] + (t - self.t_ref) * self.der[1]
    }

    pub fn is_constant(&self) -> bool {
        self.der == [0.0, 0.0]
    }

    /// Same signal over time: for constants the reference time does not matter, so a master
    /// that sets an unchanged value again does not count as a change.
    pub fn same_as(&self, other: &InputSignal) -> bool {
        if self.is_constant() && other.is_constant() {
            self.value == other.value
        } else {
            self == other
        }
    }

    /// Whether its value, reference time and derivatives are all finite (checked for signals
    /// read back from an FMU state).
    pub fn is_finite(&self) -> bool {
        self.value.is_finite() && self.t_ref.is_finite() && self.der.iter().all(|d| d.is_finite())
    }

    /// [`InputSignal::same_as`] for every signal of two lists.
    pub fn all_same(a: &[InputSignal], b: &[InputSignal]) -> bool {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.same_as(y))
    }
}

/// An ODE system that holds the input signals of its model (the first `inputs().len()`
/// inputs of the FMU, in table order).
pub trait Driven: Clone {
    fn inputs(&self) -> &[InputSignal];
    fn inputs_mut(&mut self) -> &mut [InputSignal];

    /// Whether every step must restart the solver at its start even when the inputs did not
    /// change (a TLM port's wave ramp starts at each step's start: [`port::Port`]).
    fn restart_each_step(&self) -> bool {
        false
    }

    /// The communication step being integrated, `Some((t, t + h))`, or `None` between steps
    /// (a TLM port applies its wave ramp inside a step only).
    fn set_step(&mut self, step: Option<(f64, f64)>) {
        let _ = step;
    }

    /// The master set the input of slot `slot`: a TLM port it belongs to shows from now on
    /// the coming step's start value (see [`crate::models::port::Port::input_set`]). Returns
    /// whether an output changed.
    fn input_set(&mut self, slot: usize) -> bool {
        let _ = slot;
        false
    }

    /// After an FMU state restore: take over from `saved` (the system of the saved state,
    /// at time `t` \[s\]) where the last step's wave ramp started, the one thing of a TLM
    /// port that is not a parameter.
    fn resume_from(&mut self, saved: &Self, t: f64) {
        let _ = (saved, t);
    }

    /// The system with `inputs`: borrowed when they are the ones it holds (every doStep),
    /// a copy only for outputs read after a new input was set.
    fn with_inputs(&self, inputs: &[InputSignal]) -> std::borrow::Cow<'_, Self> {
        let n = self.inputs().len();
        if InputSignal::all_same(&inputs[..n], self.inputs()) {
            std::borrow::Cow::Borrowed(self)
        } else {
            let mut sys = self.clone();
            sys.inputs_mut().copy_from_slice(&inputs[..n]);
            std::borrow::Cow::Owned(sys)
        }
    }
}

/// `impl Driven` for a system type whose input signals are its field `inputs`.
#[macro_export]
macro_rules! driven_by_field {
    ($t:ty) => {
        impl $crate::models::Driven for $t {
            fn inputs(&self) -> &[$crate::models::InputSignal] {
                &self.inputs
            }
            fn inputs_mut(&mut self) -> &mut [$crate::models::InputSignal] {
                &mut self.inputs
            }
        }
    };
    // A system with TLM ports in its field `ports` (a slice or array of
    // [`port::Port`](crate::models::port::Port)).
    ($t:ty, ports) => {
        impl $crate::models::Driven for $t {
            fn inputs(&self) -> &[$crate::models::InputSignal] {
                &self.inputs
            }
            fn inputs_mut(&mut self) -> &mut [$crate::models::InputSignal] {
                &mut self.inputs
            }
            fn restart_each_step(&self) -> bool {
                self.ports
                    .iter()
                    .any(|p| p.coupling == $crate::models::port::Coupling::Tlm)
            }
            fn set_step(&mut self, step: Option<(f64, f64)>) {
                for p in self.ports.iter_mut() {
                    p.set_step(step);
                }
            }
            fn input_set(&mut self, slot: usize) -> bool {
                let mut hit = false;
                for p in self.ports.iter_mut() {
                    hit |= p.input_set(slot);
                }
                hit
            }
            fn resume_from(&mut self, saved: &Self, t: f64) {
                for (p, s) in self.ports.iter_mut().zip(saved.ports.iter()) {
                    p.resume_from(s, t);
                }
            }
        }
    };
}

/// One doStep of a model integrated by the shared integrator, with bounded work (see
/// [`crate::integrator::step_budget`]): new inputs roll the integrator back to the model's
/// time `now`, then it advances to `target`. A step that needs more trial steps than
/// [`crate::integrator::HARD_STEP_CAP`] at the largest step alone is refused naming
/// `max_step_var`; one whose budget runs out (from `t_fast`, the model's fastest time scale
/// \[s\], `INFINITY` if it has none) ends at the last accepted point, [`StepEnd::Partial`].
/// On `Complete` the integrator has reached `target`; on `Partial { t, .. }` it is at `t`.
pub fn step_integrated<const N: usize, S>(
    sys: &mut S,
    integ: &mut crate::integrator::Integrator<N, S::Mode>,
    inputs: &[InputSignal],
    now: f64,
    target: f64,
    t_fast: f64,
    max_step_var: &'static str,
) -> Result<StepEnd, ModelError>
where
    S: Driven + crate::integrator::System<N>,
{
    use crate::integrator::{step_budget, IntegrationError, Stop, HARD_STEP_CAP};
    let h = target - now;
    let needed = h / integ.max_step;
    if needed > HARD_STEP_CAP as f64 {
        return Err(ModelError::var(
            max_step_var,
            format!("a communication step of {h:e} s needs at least {needed:.3e} internal steps of {max_step_var} = {:e} s, more than the {HARD_STEP_CAP} one fmi2DoStep may take: use shorter communication steps or a larger {max_step_var}", integ.max_step),
        ));
    }
    let n = sys.inputs().len();
    let changed = sys.restart_each_step() || !InputSignal::all_same(&inputs[..n], sys.inputs());
    // The step is set before the rollback: restarting evaluates the right-hand side at `now`
    // (the first stage of the next internal step), which must see this step's TLM wave ramp.
    sys.set_step(Some((now, target)));
    if changed {
        sys.inputs_mut().copy_from_slice(&inputs[..n]);
        integ.rollback(sys, now);
    }
    let budget = step_budget(h, integ.max_step, t_fast);
    // A TLM port's wave ramps over the whole communication step: its steps never stop early.
    let stop = if sys.restart_each_step() {
        Stop::Never
    } else {
        integ.stop
    };
    // The last internal step of the previous communication step may have run past its end to
    // a point this step may stop at (an event there, or the step end itself): stop there first.
    let ahead = integ.t > now && integ.t < target;
    if !changed
        && ahead
        && (stop == Stop::EachStep || (stop == Stop::AtEvent && integ.at_mode_change()))
    {
        sys.set_step(None);
        return Ok(StepEnd::Stopped {
            t: integ.t,
            event: integ.at_mode_change(),
        });
    }
    let saved = std::mem::replace(&mut integ.stop, stop);
    let advanced = integ.advance(sys, target, changed, budget);
    integ.stop = saved;
    sys.set_step(None);
    match advanced {
        Ok(()) if integ.t < target => Ok(StepEnd::Stopped {
            t: integ.t,
            event: integ.at_mode_change(),
        }),
        Ok(()) => Ok(StepEnd::Complete),
        Err(IntegrationError::BudgetExhausted { t: reached, steps }) => Ok(StepEnd::Partial {
            t: reached,
            reason: format!("{steps} internal steps (the budget for a {h:e} s step at the model's fastest time scale {t_fast:.3e} s) only reached t = {reached} s: the steps are collapsing (forces or speeds out of range, or chattering contact)"),
        }),
        Err(e) => Err(ModelError::msg(format!("integration failed: {e}"))),
    }
}

/// Checks for [`Model::restored`]: the input signals a model held are finite, and its
/// communication time `t` is finite and covered by its solver, which is at `solver_t`.
pub fn check_restored(inputs: &[InputSignal], t: f64, solver_t: f64) -> Result<(), ModelError> {
    if !inputs.iter().all(InputSignal::is_finite) {
        return Err(ModelError::msg(
            "FMU state refused: solver inputs are not finite",
        ));
    }
    if !(t.is_finite() && t <= solver_t + 1e-9 * (1.0 + solver_t.abs())) {
        return Err(ModelError::msg(
            "FMU state refused: communication time is not covered by the solver state",
        ));
    }
    Ok(())
}

/// A rejected value or failed computation, naming the variable where there is one.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelError {
    pub variable: Option<String>,
    pub message: String,
}

impl ModelError {
    pub fn var(name: &str, message: impl Into<String>) -> Self {
        ModelError {
            variable: Some(name.to_string()),
            message: message.into(),
        }
    }
    pub fn msg(message: impl Into<String>) -> Self {
        ModelError {
            variable: None,
            message: message.into(),
        }
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.variable {
            Some(v) => write!(f, "{v}: {}", self.message),
            None => write!(f, "{}", self.message),
        }
    }
}

/// How far a [`Model::do_step`] got.
#[derive(Clone, Debug, PartialEq)]
pub enum StepEnd {
    /// Reached `t + h`.
    Complete,
    /// Stopped at local time `t` < `t + h` (state valid there), for the reason given.
    Partial { t: f64, reason: String },
    /// Returned early at local time `t` < `t + h`, as [`Model::set_stop`] allowed: at an event
    /// located there (`event`), or after an internal step. Continuing from `t` gives the
    /// results of a step that did not stop.
    Stopped { t: f64, event: bool },
}

impl StepEnd {
    /// The local time the step reached, for a step asked to end at `target`.
    pub fn reached(&self, target: f64) -> f64 {
        match self {
            StepEnd::Complete => target,
            StepEnd::Partial { t, .. } | StepEnd::Stopped { t, .. } => *t,
        }
    }
}

/// Static information and behaviour of one FMU model.
pub trait Model: Clone + Serialize + DeserializeOwned + Send + 'static {
    /// Model name and FMI `modelIdentifier`.
    const NAME: &'static str;
    const GUID: &'static str;
    const DESCRIPTION: &'static str;

    /// The variable table; row `i` has value reference `i`.
    fn variables() -> &'static [Variable];

    /// Builds the model from the parameter values (`values[vr]`) and the inputs at `t0`,
    /// validating every parameter. `tolerance` is the master's, if it gave one. String
    /// parameters are at their start values: [`Model::initialize_with_strings`] with no
    /// resources folder.
    ///
    /// Times given to a model are *local*: seconds since the start of the experiment (the FMI
    /// layer subtracts `startTime`), so start times like 1.7e9 s lose no resolution.
    fn initialize(
        values: &[f64],
        inputs: &[InputSignal],
        t0: f64,
        tolerance: Option<f64>,
    ) -> Result<Self, ModelError> {
        let strings: Vec<String> = Self::variables()
            .iter()
            .map(|v| v.start_text.to_string())
            .collect();
        Self::initialize_with_strings(values, &strings, None, inputs, t0, tolerance)
    }

    /// [`Model::initialize`] with the String parameters: `strings[vr]` holds their values
    /// (empty for the other rows); files they name by a relative path are looked up in
    /// `resources`, the FMU's resources folder ([`files::resolve`]). The FMI layer calls this
    /// one; models without String parameters ignore both.
    fn initialize_with_strings(
        values: &[f64],
        strings: &[String],
        resources: Option<&std::path::Path>,
        inputs: &[InputSignal],
        t0: f64,
        tolerance: Option<f64>,
    ) -> Result<Self, ModelError>;

    /// Advances from `t` to `t + h` with the given inputs. The work is bounded: a model
    /// that cannot reach `t + h` within its step budget stops at the last time it reached
    /// ([`StepEnd::Partial`]); what cannot be solved at all is an error.
    fn do_step(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<StepEnd, ModelError>;

    /// Where the coming [`Model::do_step`]s may return early ([`StepEnd::Stopped`]): at the
    /// events the model's integrator locates, or after each internal step. Models without
    /// such points (or whose steps are not independent of the communication step, as TLM
    /// ports are) ignore it and always run to the end of the step.
    fn set_stop(&mut self, _stop: crate::integrator::Stop) {}

    /// Accepts a model deserialized from an FMU state, given `fresh`, the model that
    /// `initialize` builds from the same (validated) parameters. Everything derived from the
    /// parameters is taken from `fresh`; the dynamic state is taken from `self` only after
    /// every index, count and value of it has been checked. A state that fails is refused.
    fn restored(self, fresh: Self, inputs: &[InputSignal]) -> Result<Self, ModelError>;

    /// Value of output `vr` at the current time.
    fn output(&self, vr: u32, inputs: &[InputSignal]) -> f64;

    /// The largest internal step the model allows \[s\] and the variable that sets it, if it
    /// has one: the FMI layer refuses it at initialization when it is below the time
    /// resolution of the experiment (4 ulps of the local stop time `stopTime - startTime`).
    fn step_limit(&self) -> Option<(f64, &'static str)> {
        None
    }

    /// What initialization computed worth a `logEvents` message (the Drivetrain's natural
    /// frequencies and mode shapes), if anything.
    fn initialization_report(&self) -> Option<String> {
        None
    }

    /// A warning about the last step, to be logged and returned as `fmi2Warning` (the step
    /// itself completed), if there is one: given once.
    fn take_warning(&mut self) -> Option<String> {
        None
    }

    /// The master set the input of slot `slot` (in the order of the model's inputs) at the
    /// current communication point, whatever its value (the same as before included): if it
    /// is a TLM port's `c`, `c_rate` or `Zc`, that port's wave is from now on the coming
    /// step's start value `c`, no longer where the last step's ramp ended.
    fn inputs_set(&mut self, slot: usize) {
        let _ = slot;
    }

    /// What happened in the last step worth a `logEvents` message (contact changes, ...),
    /// if anything.
    fn event_report(&self) -> Option<String> {
        None
    }

    /// Sets the tunable parameter `vr` (variability [`Variability::Tunable`]) to `value`
    /// between steps, in step mode. The FMI layer has checked the kind and that `value` is
    /// finite; the model checks the range and takes effect from the current time on. A
    /// model without tunable parameters refuses.
    fn set_tunable(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        let _ = value;
        Err(ModelError::msg(format!(
            "value reference {vr} is not a tunable parameter of {}",
            Self::NAME
        )))
    }

    /// Model Exchange: the continuous states, the same list for every configuration of the
    /// model (states a configuration does not use stay 0). Empty: no Model Exchange.
    fn me_states() -> &'static [exchange::StateVar] {
        &[]
    }

    /// Model Exchange: the number of event indicators.
    fn me_indicator_count() -> usize {
        0
    }

    /// Model Exchange `<Derivatives>`: the states (indices into [`Model::me_states`]) and the
    /// inputs (value references) the derivative of state `i` can depend on, over every
    /// configuration. The default is conservative: every state and every input.
    fn me_derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
        let _ = i;
        let inputs = Self::variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.vr)
            .collect();
        ((0..Self::me_states().len()).collect(), inputs)
    }

    /// Model Exchange `<Outputs>`: the states (indices into [`Model::me_states`]) output `vr`
    /// can depend on directly, besides its inputs. Conservative default: every state.
    fn me_output_state_dependencies(vr: u32) -> Vec<usize> {
        let _ = vr;
        (0..Self::me_states().len()).collect()
    }

    /// `<InitialUnknowns>` of the Model Exchange variables: the knowns (value references of
    /// inputs and parameters) that state `i` (`i < n`) or the derivative of state `i - n`
    /// (`n = me_states().len()`) depends on in initialization mode. Conservative default:
    /// every input and parameter.
    fn me_initial_dependencies(i: usize) -> Vec<u32> {
        let _ = i;
        Self::variables()
            .iter()
            .filter(|v| matches!(v.causality, Causality::Input | Causality::Parameter))
            .map(|v| v.vr)
            .collect()
    }

    /// The Model Exchange view of the model ([`exchange::Exchange`]), if it has one.
    fn exchange(&self) -> Option<&dyn exchange::Exchange> {
        None
    }

    fn exchange_mut(&mut self) -> Option<&mut dyn exchange::Exchange> {
        None
    }

    /// `order`-th time derivative of output `vr` (order >= 1), if the model provides it.
    fn output_derivative(&self, vr: u32, order: i32, inputs: &[InputSignal]) -> Option<f64>;

    /// The knowns output `vr` depends on in initialization mode (`<InitialUnknowns>`), by
    /// value reference, ascending: inputs and parameters (FMI 2.0: the knowns there are the
    /// inputs and the variables with `initial="exact"`). The default is conservative: the
    /// output's step-mode input dependencies and every parameter. Models override it with
    /// what their initialization really reads; `tests/python/test_dependencies.py` checks
    /// the declaration against numerical perturbation of the FMU.
    fn initial_dependencies(vr: u32) -> Vec<u32> {
        conservative_initial_dependencies(Self::variables(), vr, &[])
    }

    /// The parameters of the fresh model that a restored FMU state is checked against
    /// ([`Model::restored`]), from the run's: a model whose start solves something from the
    /// inputs (`startInEquilibrium`) leaves that out, for the restored state brings its own
    /// start, and the inputs of now (with the derivatives a master set) may have no solution.
    fn restore_parameters(_values: &mut [f64]) {}
}

/// The conservative initial dependencies of output `vr`: its step-mode inputs (`depends_on`),
/// the `extra` knowns, and every parameter; sorted, without repeats.
pub fn conservative_initial_dependencies(vars: &[Variable], vr: u32, extra: &[u32]) -> Vec<u32> {
    let mut deps: Vec<u32> = vars[vr as usize].depends_on.to_vec();
    deps.extend_from_slice(extra);
    deps.extend(
        vars.iter()
            .filter(|v| v.causality == Causality::Parameter)
            .map(|v| v.vr),
    );
    deps.sort_unstable();
    deps.dedup();
    deps
}

pub mod table;
