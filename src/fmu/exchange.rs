//! The FMI 2.0 Model Exchange part of an instance: continuous states, derivatives, event
//! indicators, the event update and directional derivatives, on the model's
//! [`Exchange`] view (the same `Model` code as Co-Simulation; the instance logic, state
//! machine and FMU states are [`Instance`]'s).
//!
//! Model Exchange state machine (FMI 2.0, section 3.2.3): `fmi2ExitInitializationMode`
//! leads to event mode; `fmi2NewDiscreteStates` there, `fmi2EnterContinuousTimeMode` to
//! continuous-time mode, where the master's solver calls `fmi2SetTime`,
//! `fmi2SetContinuousStates`, `fmi2GetDerivatives`, `fmi2GetEventIndicators` and
//! `fmi2CompletedIntegratorStep`, and `fmi2EnterEventMode` back to event mode. Any other
//! call gets `ERROR` naming the state.
//!
//! Value references: the model's variables, then its continuous states `state.<name>` and
//! their derivatives `der(state.<name>)` (causality local, written to the modelDescription
//! for both interfaces and readable in both).
use super::carray::{In, Out};
use super::instance::{CallResult, Instance, Interface, Phase, READABLE};
use super::status::*;
use crate::models::exchange::{column, Exchange};
use crate::models::{Causality, InputSignal, Kind, Model};

/// What the master changed since the model last took it in.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stale {
    pub inputs: bool,
    pub outputs: bool,
}

/// `fmi2EventInfo` as our event update fills it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Event {
    pub values_of_states_changed: bool,
    pub next_time: Option<f64>,
}

/// The Model Exchange functions of an instance (FMI 2.0 section 3.2.1).
pub trait MeInstance {
    fn set_time(&mut self, t: f64) -> CallResult;
    fn set_continuous_states(&mut self, x: In<f64>) -> CallResult;
    fn get_continuous_states(&mut self, x: Out<f64>) -> CallResult;
    fn get_nominals(&mut self, x: Out<f64>) -> CallResult;
    /// `Ok(None)`, or `Ok(Some(message))` for DISCARD: states the model cannot evaluate.
    fn get_derivatives(&mut self, dx: Out<f64>) -> Result<Option<String>, String>;
    fn get_event_indicators(&mut self, z: Out<f64>) -> Result<Option<String>, String>;
    fn enter_event_mode(&mut self) -> CallResult;
    fn new_discrete_states(&mut self) -> Result<Event, String>;
    fn enter_continuous_time_mode(&mut self) -> CallResult;
    fn completed_integrator_step(&mut self) -> CallResult;
    fn directional_derivative(
        &mut self,
        unknown: In<u32>,
        known: In<u32>,
        seed: In<f64>,
        out: Out<f64>,
    ) -> CallResult;
    /// Whether this instance may be one of Model Exchange (checked at instantiation).
    fn supports_model_exchange(&self) -> bool;
}

/// The name of value reference `vr` if it is a state (`state.<name>`) or a derivative
/// (`der(state.<name>)`) of model `M`.
pub fn state_variable_name<M: Model>(vr: u32) -> Option<String> {
    let (n, nx) = (M::variables().len(), M::me_states().len());
    let i = (vr as usize).checked_sub(n)?;
    if i < nx {
        Some(format!("state.{}", M::me_states()[i].name))
    } else if i < 2 * nx {
        Some(format!("der(state.{})", M::me_states()[i - nx].name))
    } else {
        None
    }
}

/// At `fmi2ExitInitializationMode` in Model Exchange: the model's configuration must be an
/// ODE with events; the model takes the inputs over.
pub(super) fn enter<M: Model>(m: &mut M, inputs: &[InputSignal], api: &str) -> CallResult {
    let ex = m
        .exchange_mut()
        .ok_or_else(|| format!("{api}: {} has no Model Exchange interface", M::NAME))?;
    if let Some(e) = ex.refusal() {
        return Err(format!("{api}: not available in Model Exchange: {e}"));
    }
    ex.take_inputs(inputs);
    Ok(())
}

/// What a known of a directional derivative is.
#[derive(Clone, Copy)]
enum Known {
    State(usize),
    Input(usize),
}

/// What an unknown of a directional derivative is.
#[derive(Clone, Copy)]
enum Unknown {
    Derivative(usize),
    Output(u32),
}

/// The first step of Ridders' extrapolation relative to a known's scale.
const FIRST_STEP: f64 = 1e-3;
/// Largest ratio of the first steps of the knowns differenced together.
const GROUP_SPREAD: f64 = 1e2;

impl<M: Model> Instance<M> {
    fn nx() -> usize {
        M::me_states().len()
    }

    fn model_exchange_only(&self, api: &str) -> CallResult {
        match self.interface {
            Interface::ModelExchange => Ok(()),
            Interface::CoSimulation => Err(format!(
                "{api} is a Model Exchange function: this instance was instantiated for Co-Simulation"
            )),
        }
    }

    fn exchange_mut(&mut self) -> &mut dyn Exchange {
        self.core
            .model
            .as_mut()
            .and_then(|m| m.exchange_mut())
            .expect(
                "a Model Exchange instance has a model with an Exchange view after initialization",
            )
    }

    /// Hands what the master changed to the model (the inputs; with `outputs`, the cached
    /// outputs too) before anything is read from it.
    pub(super) fn me_sync(&mut self, outputs: bool) {
        if self.interface != Interface::ModelExchange || !self.core.phase.running() {
            return;
        }
        if self.me_stale.inputs {
            let inputs = self.core.inputs.clone();
            self.exchange_mut().take_inputs(&inputs);
            self.me_stale.inputs = false;
            self.me_stale.outputs = true;
        }
        if outputs && self.me_stale.outputs {
            self.exchange_mut().refresh();
            self.me_stale.outputs = false;
        }
    }

    /// The value of `vr` if it is a state or derivative variable (`None` for the model's
    /// own variables): read from the running model or, in initialization mode, from the one
    /// built from the current parameters.
    pub(super) fn state_variable(
        &self,
        vr: u32,
        kinds: &[Kind],
        api: &str,
    ) -> Result<Option<f64>, String> {
        let Some(name) = state_variable_name::<M>(vr) else {
            return Ok(None);
        };
        if kinds != [Kind::Real] {
            return Err(format!(
                "{api}: variable '{name}' (vr {vr}) is of type Real"
            ));
        }
        let m = self
            .output_model()
            .map_err(|e| format!("{api}: '{name}': {e}"))?;
        let ex = m
            .exchange()
            .ok_or_else(|| format!("{api}: '{name}': no states in this configuration"))?;
        // A configuration without a Model Exchange form (wave shaft, TLM) has none of these
        // states: they read 0 (an error here would stop masters that observe every variable).
        if ex.refusal().is_some() {
            return Ok(Some(0.0));
        }
        let nx = Self::nx();
        let mut v = vec![0.0; nx];
        let i = vr as usize - M::variables().len();
        let x = if i < nx {
            ex.states(&mut v);
            v[i]
        } else if self.interface == Interface::ModelExchange {
            ex.derivatives(&mut v);
            v[i - nx]
        } else {
            // Co-Simulation: the model holds the inputs of its last step; the derivatives
            // read the ones set since.
            let mut m = m.into_owned();
            let ex = m.exchange_mut().expect("an Exchange view above");
            ex.take_inputs(&self.core.inputs);
            ex.derivatives(&mut v);
            v[i - nx]
        };
        if !x.is_finite() {
            return Err(format!("{api}: '{name}' is {x} (not finite)"));
        }
        Ok(Some(x))
    }

    fn check_count(api: &str, what: &str, n: usize, want: usize) -> CallResult {
        if n == want {
            Ok(())
        } else {
            Err(format!("{api}: {what} = {n}, but the model has {want}"))
        }
    }

    /// The knowns of a directional derivative: states (by their vr) and inputs.
    fn known(&self, vr: u32, api: &str) -> Result<Known, String> {
        let n = M::variables().len();
        let nx = Self::nx();
        if (n..n + nx).contains(&(vr as usize)) {
            return Ok(Known::State(vr as usize - n));
        }
        let v = M::variables()
            .get(vr as usize)
            .ok_or_else(|| format!("{api}: unknown value reference {vr}"))?;
        if v.causality != Causality::Input {
            return Err(format!(
                "{api}: '{}' is not a known of the Jacobian (a continuous state or an input)",
                v.name
            ));
        }
        let slot = M::variables()[..vr as usize]
            .iter()
            .filter(|w| w.causality == Causality::Input)
            .count();
        Ok(Known::Input(slot))
    }

    fn unknown(&self, vr: u32, api: &str) -> Result<Unknown, String> {
        let n = M::variables().len();
        let nx = Self::nx();
        if (n + nx..n + 2 * nx).contains(&(vr as usize)) {
            return Ok(Unknown::Derivative(vr as usize - n - nx));
        }
        let v = M::variables()
            .get(vr as usize)
            .ok_or_else(|| format!("{api}: unknown value reference {vr}"))?;
        if v.causality != Causality::Output || v.kind != Kind::Real {
            return Err(format!("{api}: '{}' is not an unknown of the Jacobian (a state derivative or a Real output)", v.name));
        }
        Ok(Unknown::Output(vr))
    }
}

impl<M: Model> MeInstance for Instance<M> {
    fn supports_model_exchange(&self) -> bool {
        !M::me_states().is_empty()
    }

    fn set_time(&mut self, t: f64) -> CallResult {
        let api = self.names.set_time;
        self.model_exchange_only(api)?;
        self.require(&[Phase::EventMode, Phase::ContinuousTimeMode], api)?;
        if !(t.is_finite() && t.abs() <= crate::models::ranges::MAX_ABS_TIME) {
            return Err(format!(
                "{api}: time = {t} must be finite and within ±{:e} s",
                crate::models::ranges::MAX_ABS_TIME
            ));
        }
        let local = t - self.core.start_time;
        if local < 0.0 {
            return Err(format!(
                "{api}: time = {t} is before startTime = {}",
                self.core.start_time
            ));
        }
        // No stopTime check: a master's solver may evaluate past stopTime inside its last
        // step (CVODE does) and interpolate back.
        self.core.time = local;
        self.exchange_mut().set_time(local);
        // Inputs are held at their values (Model Exchange has no input derivatives).
        for u in self.core.inputs.iter_mut() {
            u.t_ref = local;
        }
        self.me_stale.inputs = true;
        Ok(())
    }

    fn set_continuous_states(&mut self, x: In<f64>) -> CallResult {
        let api = self.names.set_continuous_states;
        self.model_exchange_only(api)?;
        self.require(&[Phase::ContinuousTimeMode], api)?;
        Self::check_count(api, "nx", x.len(), Self::nx())?;
        let v: Vec<f64> = x.iter().collect();
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(format!(
                "{api}: 'state.{}' must be finite, got {}",
                M::me_states()[i].name,
                v[i]
            ));
        }
        self.exchange_mut().set_states(&v);
        self.me_stale.outputs = true;
        Ok(())
    }

    fn get_continuous_states(&mut self, mut x: Out<f64>) -> CallResult {
        let api = self.names.get_continuous_states;
        self.model_exchange_only(api)?;
        self.require(READABLE, api)?;
        Self::check_count(api, "nx", x.len(), Self::nx())?;
        let m = self.output_model()?;
        let mut v = vec![0.0; Self::nx()];
        m.exchange()
            .ok_or_else(|| format!("{api}: no states"))?
            .states(&mut v);
        for (i, s) in v.into_iter().enumerate() {
            x.set(i, s);
        }
        Ok(())
    }

    fn get_nominals(&mut self, mut x: Out<f64>) -> CallResult {
        let api = self.names.get_nominals;
        self.model_exchange_only(api)?;
        Self::check_count(api, "nx", x.len(), Self::nx())?;
        let mut v: Vec<f64> = M::me_states().iter().map(|s| s.nominal).collect();
        if self.core.phase != Phase::Instantiated {
            self.require(READABLE, api)?;
            if let Some(ex) = self.output_model()?.exchange() {
                ex.nominals(&mut v);
            }
        }
        for (i, s) in v.into_iter().enumerate() {
            x.set(i, s);
        }
        Ok(())
    }

    fn get_derivatives(&mut self, mut dx: Out<f64>) -> Result<Option<String>, String> {
        let api = self.names.get_derivatives;
        self.model_exchange_only(api)?;
        self.require(READABLE, api)?;
        Self::check_count(api, "nx", dx.len(), Self::nx())?;
        self.me_sync(false);
        let mut v = vec![0.0; Self::nx()];
        self.output_model()?
            .exchange()
            .ok_or_else(|| format!("{api}: no states"))?
            .derivatives(&mut v);
        if let Some(i) = v.iter().position(|d| !d.is_finite()) {
            return Ok(Some(format!("{api} at t = {}: the derivative of 'state.{}' is {} at these states: they are out of what the model can evaluate (reduce the step)", self.core.start_time + self.core.time, M::me_states()[i].name, v[i])));
        }
        for (i, d) in v.into_iter().enumerate() {
            dx.set(i, d);
        }
        Ok(None)
    }

    fn get_event_indicators(&mut self, mut z: Out<f64>) -> Result<Option<String>, String> {
        let api = self.names.get_event_indicators;
        self.model_exchange_only(api)?;
        self.require(READABLE, api)?;
        let nz = M::me_indicator_count();
        Self::check_count(api, "ni", z.len(), nz)?;
        self.me_sync(false);
        let mut v = vec![0.0; nz];
        self.output_model()?
            .exchange()
            .ok_or_else(|| format!("{api}: no event indicators"))?
            .indicators(&mut v);
        if let Some(i) = v.iter().position(|d| !d.is_finite()) {
            return Ok(Some(format!(
                "{api}: event indicator {i} is {} at these states (reduce the step)",
                v[i]
            )));
        }
        for (i, d) in v.into_iter().enumerate() {
            z.set(i, d);
        }
        Ok(None)
    }

    fn enter_event_mode(&mut self) -> CallResult {
        let api = self.names.enter_event_mode;
        self.model_exchange_only(api)?;
        self.require(&[Phase::EventMode, Phase::ContinuousTimeMode], api)?;
        self.core.phase = Phase::EventMode;
        Ok(())
    }

    fn new_discrete_states(&mut self) -> Result<Event, String> {
        let api = self.names.new_discrete_states;
        self.model_exchange_only(api)?;
        self.require(&[Phase::EventMode], api)?;
        self.me_sync(false);
        let t = self.core.start_time + self.core.time;
        let up = self
            .exchange_mut()
            .event_update()
            .map_err(|e| format!("{api} at t = {t}: {e}"))?;
        self.me_stale.outputs = true;
        if up.discrete_changed && self.logger.enabled(super::logger::Category::Events) {
            if let Some(msg) = self.core.model.as_ref().and_then(|m| m.event_report()) {
                self.logger.log(
                    OK,
                    super::logger::Category::Events,
                    &format!("event at t = {t}: {msg}"),
                );
            }
        }
        Ok(Event {
            values_of_states_changed: up.states_changed,
            next_time: up.next_time.map(|n| self.core.start_time + n),
        })
    }

    fn enter_continuous_time_mode(&mut self) -> CallResult {
        let api = self.names.enter_continuous_time_mode;
        self.model_exchange_only(api)?;
        self.require(&[Phase::EventMode], api)?;
        self.core.phase = Phase::ContinuousTimeMode;
        Ok(())
    }

    fn completed_integrator_step(&mut self) -> CallResult {
        let api = self.names.completed_integrator_step;
        self.model_exchange_only(api)?;
        self.require(&[Phase::ContinuousTimeMode], api)
    }

    /// The Jacobian column of the unknowns along `seed` over the knowns, at the current
    /// point and mode ([`column`]: Ridders' extrapolation on a copy of the model).
    fn directional_derivative(
        &mut self,
        unknown: In<u32>,
        known: In<u32>,
        seed: In<f64>,
        mut out: Out<f64>,
    ) -> CallResult {
        let api = self.names.get_directional_derivative;
        self.model_exchange_only(api)?;
        self.require(READABLE, api)?;
        let limit = M::variables().len() + 2 * Self::nx();
        if unknown.len() > limit || known.len() > limit {
            return Err(format!("{api}: nUnknown = {} and nKnown = {} may not exceed the {limit} variables of the model", unknown.len(), known.len()));
        }
        if known.len() != seed.len() || unknown.len() != out.len() {
            return Err(format!("{api}: array lengths differ"));
        }
        let knowns: Vec<Known> = known
            .iter()
            .map(|r| self.known(r, api))
            .collect::<Result<_, _>>()?;
        let unknowns: Vec<Unknown> = unknown
            .iter()
            .map(|r| self.unknown(r, api))
            .collect::<Result<_, _>>()?;
        let dv: Vec<f64> = seed.iter().collect();
        if let Some(i) = dv.iter().position(|d| !d.is_finite()) {
            return Err(format!("{api}: dvKnown[{i}] = {} must be finite", dv[i]));
        }
        self.me_sync(true);
        let base = self.output_model()?.into_owned();
        let nx = Self::nx();
        let (mut x0, mut nominal) = (vec![0.0; nx], vec![1.0; nx]);
        {
            let ex = base.exchange().ok_or_else(|| format!("{api}: no states"))?;
            ex.states(&mut x0);
            ex.nominals(&mut nominal);
        }
        let inputs0 = self.core.inputs.clone();
        let t = self.core.time;
        // The first step of each known: FIRST_STEP of its scale over its seed, a state's scale
        // being its nominal or its magnitude, an input's its magnitude (at least 1). Neither
        // state scale serves every state, and the tableau cannot make up for a wrong one (its
        // step shrinks by 1.4^7, about 10): the right-hand side varies with an angle on the
        // scale of a mesh period whatever the angle is (a step of 1e-3 of a 1e3 rad angle spans
        // whole mesh periods and does not converge), while a rate far above its nominal (a
        // shaft's twist rate of 0.05 rad/s at a nominal of 2e-4) acts on a right-hand side
        // whose rounding, over a step of 1e-3 of the nominal, is 1e-6 of the derivative. So the
        // column is taken from both first steps where they differ, and each entry from the
        // one with the smaller error estimate.
        let mut steps: Vec<(usize, f64, f64)> = Vec::new();
        for (j, (k, d)) in knowns.iter().zip(&dv).enumerate() {
            if *d == 0.0 {
                continue;
            }
            let (nom, mag) = match *k {
                Known::State(i) => (nominal[i].abs(), nominal[i].abs().max(x0[i].abs())),
                Known::Input(s) => {
                    let u = inputs0[s].at(t).abs().max(1.0);
                    (u, u)
                }
            };
            steps.push((j, FIRST_STEP * nom / d.abs(), FIRST_STEP * mag / d.abs()));
        }
        let h0 = steps.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
        if !h0.is_finite() || h0 <= 0.0 {
            for i in 0..out.len() {
                out.set(i, 0.0);
            }
            return Ok(());
        }
        let vars = M::variables();
        // The unknowns at offset `s` along the seed `dv`.
        let eval = |dv: &[f64], s: f64, vals: &mut [f64]| {
            let mut m = base.clone();
            let mut x = x0.clone();
            let mut u = inputs0.clone();
            for (k, d) in knowns.iter().zip(dv) {
                match *k {
                    Known::State(i) => x[i] += s * d,
                    Known::Input(j) => u[j].value += s * d,
                }
            }
            let Some(ex) = m.exchange_mut() else { return };
            ex.set_states(&x);
            ex.take_inputs(&u);
            ex.refresh();
            let mut dx = vec![0.0; nx];
            ex.derivatives(&mut dx);
            for (o, un) in vals.iter_mut().zip(&unknowns) {
                *o = match *un {
                    Unknown::Derivative(i) => dx[i],
                    Unknown::Output(r) => m.output(r, &u),
                };
            }
        };
        // Knowns whose first steps differ by more than GROUP_SPREAD are differenced apart and
        // their columns added (the derivative is linear in the seed): one step for a seed of
        // 1 m on a deflection and 1e-5 N.m on a torque moves the torque by 1e-15 of itself, lost
        // in rounding. The usual seeds (one known, or several of like scale) are one group.
        steps.sort_by(|a, b| a.1.total_cmp(&b.1));
        let n = unknowns.len();
        let mut col = vec![0.0; n];
        let mut first = 0;
        while first < steps.len() {
            let h_lo = steps[first].1;
            let end = steps[first..]
                .iter()
                .position(|s| s.1 > GROUP_SPREAD * h_lo)
                .map_or(steps.len(), |p| first + p);
            let group = &steps[first..end];
            let mut dv_g = vec![0.0; dv.len()];
            for s in group {
                dv_g[s.0] = dv[s.0];
            }
            let h_mag = group.iter().map(|s| s.2).fold(f64::INFINITY, f64::min);
            let mut col_g = vec![0.0; n];
            let err = column(h_lo, n, |s, v| eval(&dv_g, s, v), &mut col_g);
            if h_mag > h_lo {
                let mut col_m = vec![0.0; n];
                let err_m = column(h_mag, n, |s, v| eval(&dv_g, s, v), &mut col_m);
                for i in 0..n {
                    if err_m[i] < err[i] {
                        col_g[i] = col_m[i];
                    }
                }
            }
            for i in 0..n {
                col[i] += col_g[i];
            }
            first = end;
        }
        if let Some(i) = col.iter().position(|c| !c.is_finite()) {
            return Err(format!(
                "{api}: the derivative of '{}' is not finite at this point",
                match unknowns[i] {
                    Unknown::Derivative(j) => format!("der(state.{})", M::me_states()[j].name),
                    Unknown::Output(r) => vars[r as usize].name.to_string(),
                }
            ));
        }
        for (i, c) in col.into_iter().enumerate() {
            out.set(i, c);
        }
        Ok(())
    }
}
