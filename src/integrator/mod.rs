//! Adaptive Dormand–Prince 5(4) integrator with dense output and event location.
//!
//! * Method: DOPRI5 (Dormand & Prince 1980), FSAL, embedded 4th-order error estimate,
//!   4th-order continuous extension (Hairer, Nørsett & Wanner, *Solving ODEs I*, `contd5`).
//! * Error control: `err = rms_i(e_i / (atol_i + rtol_i*max(|y_i|, |y_new_i|)))`, step accepted
//!   for `err <= 1`, new step `h*min(5, max(0.2, 0.9*err^(-1/5)))`.
//! * Events: the system holds a discrete *mode* fixed during a step and supplies oriented
//!   indicator functions (the mode is valid while all are `>= 0`). When one is negative at
//!   the end of an accepted step, the first instant it turns negative is located on the dense
//!   output by Illinois regula falsi to a bracket of `1e-12*(|t| + h)`, the step is cut at the
//!   right end of the bracket (where the indicator is `< 0`) and the system picks the mode
//!   valid there. Simultaneous events are resolved by that one classification. No step
//!   integrates across a kink.
//! * Internal steps do not depend on where the caller asks for output: [`Integrator::advance`]
//!   with `clip = false` runs past the requested time and answers from the dense output.
//! * [`Method::Dop853`] swaps the step for Dormand–Prince 8(5,3) with its 7th-order dense
//!   output ([`dop853`]) and the step-size exponent for `-1/8`; everything else (error
//!   control, events, rollback) is shared. [`Method::Dopri5`] is the default.
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

mod dop853;
mod limits;
pub use limits::*;

/// The Runge–Kutta pair.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Dormand–Prince 5(4), 6 RHS evaluations per step, 4th-order dense output.
    #[default]
    Dopri5,
    /// Dormand–Prince 8(5,3), 15 RHS evaluations per step, 7th-order dense output.
    Dop853,
}

impl Method {
    /// Exponent of the step-size factor `0.9*err^exponent`.
    #[inline]
    fn exponent(self) -> f64 {
        match self {
            Method::Dopri5 => -0.2,
            Method::Dop853 => dop853::ERROR_EXPONENT,
        }
    }
}

/// Most indicators a system may use in one mode (a Drivetrain of 8 meshes uses up to 48, a
/// PlanetaryStage of 8 double planets, 24 meshes, up to 144).
pub const MAX_INDICATORS: usize = 160;

/// A system of ODEs `y' = f(mode, t, y)` with events.
pub trait System<const N: usize> {
    /// Discrete state, constant during a step.
    type Mode: Copy + PartialEq;
    /// The right-hand side.
    fn rhs(&self, mode: &Self::Mode, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
    /// Writes the event indicators of `mode` into `out`; returns how many. Indicators are
    /// oriented: `mode` is valid while all of them are `>= 0`, and an event is the first
    /// instant one of them becomes negative.
    fn indicators(
        &self,
        mode: &Self::Mode,
        t: f64,
        y: &SVector<f64, N>,
        out: &mut [f64; MAX_INDICATORS],
    ) -> usize;
    /// Called just after indicator `fired` became negative (it is `< 0` at `t`). Returns the
    /// mode valid at `(t, y)` (all its indicators `>= 0`); may change `y` (jumps).
    fn on_event(
        &self,
        mode: &Self::Mode,
        fired: usize,
        t: f64,
        y: &mut SVector<f64, N>,
    ) -> Self::Mode;
    /// Indicator checks inside each step of `mode`, on the dense output, besides the step end
    /// (an indicator that dips below zero and back within a step is found if a sample falls
    /// into the dip). Default: none.
    fn interior_samples(&self, _mode: &Self::Mode) -> usize {
        0
    }
    /// Largest step the system allows from `(t, y)` so that its indicators are sampled finely
    /// enough (events are detected from signs at step ends). Default: no bound.
    fn step_bound(&self, _mode: &Self::Mode, _t: f64, _y: &SVector<f64, N>) -> f64 {
        f64::INFINITY
    }
    /// Called for every accepted step `[t0, t1]` of `mode`, with its dense output `y(t)`:
    /// systems with memory (delays) record their history here (through interior
    /// mutability; the step is final unless [`System::rolled_back`] voids it). Default:
    /// nothing.
    fn accepted(
        &self,
        _mode: &Self::Mode,
        _t0: f64,
        _t1: f64,
        _y: &dyn Fn(f64) -> SVector<f64, N>,
    ) {
    }
    /// Called when the integrator moves its current point back to `t`: history recorded
    /// after `t` is void. Default: nothing.
    fn rolled_back(&self, _t: f64) {}
    /// Whether the step redone to an event point must pass the error test too (else the
    /// step is retried shorter). A step that crosses an event runs past it on the old mode's
    /// law, and its error estimate speaks for the whole step; the redone step to the event is
    /// shorter, so its error is smaller where the law is smooth up to the event, which it
    /// need not be: a force `~ g^(10/9)` (Palmgren's contact) has an infinite curvature at
    /// `g = 0`, where a contact ends. Default: false (the redone step is taken as it is).
    fn checks_event_steps(&self, _mode: &Self::Mode) -> bool {
        false
    }
}

/// The last accepted step, for output between steps and for rollback.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Dense<const N: usize, M> {
    t0: f64,
    h: f64,
    r: Coefficients<N>,
    mode: M,
}

/// Dense-output polynomial of either pair.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum Coefficients<const N: usize> {
    Dopri5([SVector<f64, N>; 5]),
    Dop853([SVector<f64, N>; 8]),
}

impl<const N: usize> Coefficients<N> {
    /// The coefficient vectors; the first is the state at the step start.
    fn vectors(&self) -> &[SVector<f64, N>] {
        match self {
            Coefficients::Dopri5(r) => r,
            Coefficients::Dop853(r) => r,
        }
    }
}

impl<const N: usize, M> Dense<N, M> {
    fn eval(&self, t: f64) -> SVector<f64, N> {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        match &self.r {
            Coefficients::Dopri5(r) => r[0] + (r[1] + (r[2] + (r[3] + r[4] * th1) * th) * th1) * th,
            Coefficients::Dop853(r) => dop853::eval(r, th),
        }
    }
}

/// Result of one trial step.
struct Step<const N: usize, M> {
    y_new: SVector<f64, N>,
    f_new: SVector<f64, N>,
    err: f64,
    dense: Dense<N, M>,
}

/// Integrator state: everything needed to continue bit-identically.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Integrator<const N: usize, M> {
    /// Time of `y` \[s\].
    pub t: f64,
    pub y: SVector<f64, N>,
    /// Mode holding at `t` (after any event there).
    pub mode: M,
    /// `f(mode, t, y)` (first stage of the next step).
    f: SVector<f64, N>,
    /// Next trial step \[s\]; 0 until the first step chooses one.
    h: f64,
    /// Relative tolerance per state (0 for states controlled by `atol` alone).
    pub rtol: SVector<f64, N>,
    pub atol: SVector<f64, N>,
    pub max_step: f64,
    dense: Option<Dense<N, M>>,
    pub stats: Stats,
    events_here: u32,
    /// The Runge–Kutta pair (set before the first step).
    #[serde(default)]
    pub method: Method,
    /// Where [`Integrator::advance`] may end before its target (the master's choice for the
    /// coming step, not part of a saved state).
    #[serde(skip)]
    pub stop: Stop,
}

// Dormand–Prince 5(4) coefficients.
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Relative width of the bracket an event is located to.
pub const EVENT_TOL: f64 = 1e-12;

impl<const N: usize, M: Copy + PartialEq> Integrator<N, M> {
    /// Starts at `(t, y)` in `mode`.
    pub fn new<S: System<N, Mode = M>>(
        sys: &S,
        t: f64,
        y: SVector<f64, N>,
        mode: M,
        rtol: SVector<f64, N>,
        atol: SVector<f64, N>,
        max_step: f64,
    ) -> Self {
        let f = sys.rhs(&mode, t, &y);
        let stats = Stats {
            rhs_evals: 1,
            ..Stats::default()
        };
        Integrator {
            t,
            y,
            mode,
            f,
            h: 0.0,
            rtol,
            atol,
            max_step,
            dense: None,
            stats,
            events_here: 0,
            method: Method::Dopri5,
            stop: Stop::Never,
        }
    }

    /// Accepts `self`, an integrator read back from a serialized state, for continuing with
    /// the tolerances and step limit of `fresh` (built from validated parameters). Refused
    /// unless every number is finite and consistent: `h >= 0`, the dense output (if any) a
    /// step of positive length ending at `t`, at most 1000 events at the current instant, and
    /// `mode_ok` true for the current mode at `(t, y)` and the dense output's mode at its start.
    pub fn restored(
        self,
        fresh: &Self,
        mode_ok: impl Fn(&M, f64, &SVector<f64, N>) -> bool,
    ) -> Result<Self, String> {
        let finite = |v: &SVector<f64, N>| v.iter().all(|x| x.is_finite());
        if !(self.t.is_finite() && finite(&self.y) && finite(&self.f)) {
            return Err("solver state is not finite".into());
        }
        if !(self.h.is_finite() && self.h >= 0.0) {
            return Err(format!("solver step {} is not a step size", self.h));
        }
        if self.events_here > 1000 {
            return Err("solver event counter out of range".into());
        }
        if !mode_ok(&self.mode, self.t, &self.y) {
            return Err("discrete state (mode) is not valid at the solver state".into());
        }
        if let Some(d) = &self.dense {
            let ends_at_t = (d.t0 + d.h - self.t).abs() <= 1e-9 * (d.h + self.t.abs());
            if !(d.t0.is_finite()
                && d.h.is_finite()
                && d.h > 0.0
                && d.r.vectors().iter().all(finite)
                && (d.t0 + d.h >= self.t || ends_at_t)
                && d.t0 <= self.t)
            {
                return Err("solver dense output is not consistent with its state".into());
            }
            if !mode_ok(&d.mode, d.t0, &d.r.vectors()[0]) {
                return Err("discrete state of the dense output is not valid".into());
            }
        }
        Ok(Integrator {
            rtol: fresh.rtol,
            atol: fresh.atol,
            max_step: fresh.max_step,
            method: fresh.method,
            ..self
        })
    }

    /// Re-evaluates `f` at the current point, after the system's inputs changed.
    pub fn refresh<S: System<N, Mode = M>>(&mut self, sys: &S) {
        self.f = sys.rhs(&self.mode, self.t, &self.y);
        self.stats.rhs_evals += 1;
        self.dense = None;
    }

    /// State and mode at `t`, for `t` in the last accepted step or at the current point.
    pub fn state_at(&self, t: f64) -> (SVector<f64, N>, M) {
        match &self.dense {
            Some(d) if t < self.t && t >= d.t0 => (d.eval(t), d.mode),
            _ => (self.y, self.mode),
        }
    }

    /// Moves the current point back to `t` inside the last step (the inputs or the system
    /// change at `t`). `t` may lie inside the bracket of an event located just after it (the
    /// step was cut at the bracket's right end): the dense output's mode then holds at `t`
    /// while one of its indicators is already a hair below zero, and no sign change would
    /// ever fire it. So the mode is re-established as at an event wherever an indicator of
    /// the restored mode is negative at `t`.
    pub fn rollback<S: System<N, Mode = M>>(&mut self, sys: &S, t: f64) {
        if t < self.t {
            let (y, mode) = self.state_at(t);
            self.t = t;
            self.y = y;
            self.mode = mode;
            sys.rolled_back(t);
        }
        let mut ind = [0.0; MAX_INDICATORS];
        let n = sys.indicators(&self.mode, self.t, &self.y, &mut ind);
        if let Some(i) = ind[..n].iter().position(|&v| v < 0.0) {
            self.mode = sys.on_event(&self.mode, i, self.t, &mut self.y);
            self.stats.events += 1;
        }
        self.refresh(sys);
    }

    /// Whether the current point is an event at which the mode changed (the last step's
    /// dense output holds the mode before it).
    pub fn at_mode_change(&self) -> bool {
        self.events_here > 0 && self.dense.as_ref().is_some_and(|d| d.mode != self.mode)
    }

    /// Model Exchange: the master's solver sets the time and the state. The mode stays; the
    /// last step's dense output and the next step size are void (a Co-Simulation step after
    /// this, as after a restore, starts afresh from `(t, y)`).
    pub fn set_point(&mut self, t: f64, y: SVector<f64, N>) {
        self.t = t;
        self.y = y;
        self.dense = None;
        self.h = 0.0;
    }

    /// Model Exchange event update at the current point: if the master's solver carried the
    /// state beyond a boundary of the mode (one of its oriented indicators is negative), the
    /// mode valid there ([`System::on_event`], which may make the state jump). Returns
    /// whether the mode or the state changed.
    pub fn settle<S: System<N, Mode = M>>(&mut self, sys: &S) -> bool {
        let mut ind = [0.0; MAX_INDICATORS];
        let n = sys.indicators(&self.mode, self.t, &self.y, &mut ind);
        let Some(i) = ind[..n].iter().position(|&v| v < 0.0) else {
            return false;
        };
        let (mode, y) = (self.mode, self.y);
        self.mode = sys.on_event(&self.mode, i, self.t, &mut self.y);
        self.stats.events += 1;
        self.refresh(sys);
        self.mode != mode || self.y != y
    }

    fn scale(&self, a: &SVector<f64, N>, b: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::from_fn(|i, _| self.atol[i] + self.rtol[i] * a[i].abs().max(b[i].abs()))
    }

    fn initial_step<S: System<N, Mode = M>>(&mut self, sys: &S, span: f64) -> f64 {
        // Hairer's HINIT, order 5.
        let sc = self.scale(&self.y, &self.y);
        let d0 = (self.y.component_div(&sc)).norm() / (N as f64).sqrt();
        let d1 = (self.f.component_div(&sc)).norm() / (N as f64).sqrt();
        let mut h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(self.max_step).min(span.abs().max(1e-12));
        let y1 = self.y + self.f * h0;
        let f1 = sys.rhs(&self.mode, self.t + h0, &y1);
        self.stats.rhs_evals += 1;
        let d2 = ((f1 - self.f).component_div(&sc)).norm() / (N as f64).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(-self.method.exponent())
        };
        (100.0 * h0).min(h1).min(self.max_step)
    }

    /// Integrates until the current point reaches `t_end`. With `clip` the last step ends
    /// exactly at `t_end`; without it the last step may run past `t_end` (read the state
    /// there with [`Integrator::state_at`]). At most `budget` trial steps are taken (and never
    /// more than [`HARD_STEP_CAP`]); every error leaves the integrator at its last accepted
    /// point.
    pub fn advance<S: System<N, Mode = M>>(
        &mut self,
        sys: &S,
        t_end: f64,
        clip: bool,
        budget: u64,
    ) -> Result<(), IntegrationError> {
        let budget = budget.min(HARD_STEP_CAP);
        let mut trials: u64 = 0;
        if let Some(d) = &self.dense {
            if !clip && t_end <= self.t && t_end >= d.t0 {
                return Ok(());
            }
        }
        let mut ind0 = [0.0; MAX_INDICATORS];
        let mut ind1 = [0.0; MAX_INDICATORS];
        let mut n_ind = sys.indicators(&self.mode, self.t, &self.y, &mut ind0);
        let tiny = |t: f64| 4.0 * f64::EPSILON * t.abs().max(1e-300);
        while t_end - self.t > tiny(t_end) {
            if self.h <= 0.0 {
                self.h = self.initial_step(sys, t_end - self.t);
            }
            if trials >= budget {
                return Err(IntegrationError::BudgetExhausted {
                    t: self.t,
                    steps: trials,
                });
            }
            trials += 1;
            let bound = sys.step_bound(&self.mode, self.t, &self.y);
            let mut h = self.h.min(self.max_step).min(bound);
            if !resolvable(self.t, h) {
                let limit = if h == self.max_step {
                    StepLimit::MaxStep
                } else if h == bound {
                    StepLimit::SystemBound
                } else {
                    StepLimit::ErrorControl
                };
                return Err(IntegrationError::BelowResolution {
                    t: self.t,
                    h,
                    limit,
                });
            }
            let mut clipped = false;
            if clip && self.t + h >= t_end - tiny(t_end) {
                h = t_end - self.t;
                clipped = true;
            }
            let (t, y, f1) = (self.t, self.y, self.f);
            let mode = self.mode;
            let t_new = if clipped { t_end } else { t + h };
            let st = self.step(sys, t, &y, &f1, h, t_new);
            let (y_new, k7, err) = (st.y_new, st.f_new, st.err);
            if !err.is_finite() || !y_new.iter().all(|v| v.is_finite()) {
                if h < 1e-14 * t.abs().max(1.0) {
                    return Err(IntegrationError::NonFinite { t });
                }
                self.h = 0.25 * h;
                self.stats.rejected += 1;
                continue;
            }
            if err > 1.0 {
                self.stats.rejected += 1;
                let fac = (0.9 * err.powf(self.method.exponent())).max(0.2);
                self.h = h * fac;
                if self.h < 1e-14 * t.abs().max(1e-3) {
                    return Err(IntegrationError::StepSizeTooSmall { t, h: self.h });
                }
                continue;
            }
            let dense = st.dense;
            let fac = if err > 0.0 {
                (0.9 * err.powf(self.method.exponent())).clamp(0.2, 5.0)
            } else {
                5.0
            };
            let h_next = h * fac;
            self.h = if clipped { h_next.max(self.h) } else { h_next };
            self.stats.steps += 1;

            n_ind = n_ind.min(sys.indicators(&mode, t_new, &y_new, &mut ind1));
            // Earliest instant an indicator turns negative: scan the interior samples the
            // system asks for (on the dense output), then the step end.
            let mut first: Option<(usize, f64, f64)> = None;
            let k = sys.interior_samples(&mode);
            let (mut ta, mut ia) = (t, ind0);
            for j in 1..=k + 1 {
                let (tb, ib) = if j <= k {
                    let tj = t + h * j as f64 / (k + 1) as f64;
                    let mut buf = [0.0; MAX_INDICATORS];
                    sys.indicators(&mode, tj, &dense.eval(tj), &mut buf);
                    (tj, buf)
                } else {
                    (t_new, ind1)
                };
                for i in 0..n_ind {
                    if ib[i] < 0.0 && ia[i] >= 0.0 {
                        let (lo, hi) = self.locate(sys, &dense, i, ta, ia[i], tb, ib[i]);
                        if first.is_none_or(|f| hi < f.2) {
                            first = Some((i, lo, hi));
                        }
                    }
                }
                if first.is_some() {
                    break;
                }
                (ta, ia) = (tb, ib);
            }
            match first {
                None => {
                    sys.accepted(&mode, t, t_new, &|s| dense.eval(s));
                    self.t = t_new;
                    self.y = y_new;
                    self.f = k7;
                    self.dense = Some(dense);
                    ind0 = ind1;
                    self.events_here = 0;
                    if self.stop == Stop::EachStep {
                        break;
                    }
                }
                Some((i, _lo, hi)) => {
                    // Redo the step to the event point: a full RK step is more accurate there
                    // than the 4th-order dense output, and it is shorter than an accepted one.
                    let (mut y_hi, dense) = if hi >= t_new {
                        (y_new, dense)
                    } else {
                        let redo = self.step(sys, t, &y, &f1, hi - t, hi);
                        if redo.err > 1.0 && sys.checks_event_steps(&mode) {
                            // Retried shorter: the next steps close in on the event.
                            self.stats.rejected += 1;
                            let fac = (0.9 * redo.err.powf(self.method.exponent())).max(0.2);
                            self.h = (hi - t) * fac;
                            if self.h < 1e-14 * t.abs().max(1e-3) {
                                return Err(IntegrationError::StepSizeTooSmall { t, h: self.h });
                            }
                            continue;
                        }
                        (redo.y_new, redo.dense)
                    };
                    sys.accepted(&mode, t, hi, &|s| dense.eval(s));
                    let new_mode = sys.on_event(&mode, i, hi, &mut y_hi);
                    self.stats.events += 1;
                    self.events_here += 1;
                    if self.events_here > 1000 {
                        return Err(IntegrationError::TooManyEvents { t: hi });
                    }
                    // The dense output stays valid on [t, hi], in the old mode.
                    self.t = hi;
                    self.y = y_hi;
                    self.mode = new_mode;
                    self.f = sys.rhs(&new_mode, hi, &y_hi);
                    self.stats.rhs_evals += 1;
                    self.dense = Some(dense);
                    n_ind = sys.indicators(&new_mode, hi, &y_hi, &mut ind0);
                    // An event that changed nothing (the indicator was a hair below zero on
                    // the dense output, not on the redone step) is no place to stop at.
                    if self.stop == Stop::EachStep
                        || (self.stop == Stop::AtEvent && new_mode != mode)
                    {
                        break;
                    }
                }
            }
        }
        if clip || self.t < t_end {
            // Snap tiny remainders so the point sits exactly at the target.
            if (self.t - t_end).abs() <= tiny(t_end) && self.t != t_end {
                self.t = t_end;
            }
        }
        Ok(())
    }

    /// One step of the pair `self.method` (DOPRI5 below) of size `h` from `(t, y)` with `f1 = f(t, y)`, ending at `t_new`
    /// (`t + h`, or exactly the target when clipped).
    fn step<S: System<N, Mode = M>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &SVector<f64, N>,
        f1: &SVector<f64, N>,
        h: f64,
        t_new: f64,
    ) -> Step<N, M> {
        if self.method == Method::Dop853 {
            let (y_new, f_new, err, r) =
                dop853::step(sys, &self.mode, t, y, f1, h, t_new, &self.rtol, &self.atol);
            self.stats.rhs_evals += dop853::RHS_PER_STEP;
            return Step {
                y_new,
                f_new,
                err,
                dense: Dense {
                    t0: t,
                    h,
                    r: Coefficients::Dop853(r),
                    mode: self.mode,
                },
            };
        }
        let (y, f1) = (*y, *f1);
        let mode = self.mode;
        let k2 = sys.rhs(&mode, t + C2 * h, &(y + f1 * (A21 * h)));
        let k3 = sys.rhs(&mode, t + C3 * h, &(y + (f1 * A31 + k2 * A32) * h));
        let k4 = sys.rhs(
            &mode,
            t + C4 * h,
            &(y + (f1 * A41 + k2 * A42 + k3 * A43) * h),
        );
        let k5 = sys.rhs(
            &mode,
            t + C5 * h,
            &(y + (f1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h),
        );
        let k6 = sys.rhs(
            &mode,
            t + h,
            &(y + (f1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h),
        );
        let y_new = y + (f1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
        let k7 = sys.rhs(&mode, t_new, &y_new);
        self.stats.rhs_evals += 6;
        let err_v = (f1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
        let sc = self.scale(&y, &y_new);
        let err = (err_v.component_div(&sc)).norm() / (N as f64).sqrt();
        let ydiff = y_new - y;
        let bspl = f1 * h - ydiff;
        let dense = Dense {
            t0: t,
            h,
            r: Coefficients::Dopri5([
                y,
                ydiff,
                bspl,
                ydiff - k7 * h - bspl,
                (f1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h,
            ]),
            mode,
        };
        Step {
            y_new,
            f_new: k7,
            err,
            dense,
        }
    }

    /// Illinois regula falsi on indicator `i` along the dense output, for the boundary
    /// between `>= 0` (at `ta`) and `< 0` (at `tb`). Returns the final bracket.
    #[allow(clippy::too_many_arguments)]
    fn locate<S: System<N, Mode = M>>(
        &mut self,
        sys: &S,
        d: &Dense<N, M>,
        i: usize,
        mut ta: f64,
        mut fa: f64,
        mut tb: f64,
        mut fb: f64,
    ) -> (f64, f64) {
        let tol = EVENT_TOL * (tb.abs() + d.h);
        let mut buf = [0.0; MAX_INDICATORS];
        let mut side = 0i8;
        for _ in 0..200 {
            let w = tb - ta;
            if w <= tol {
                break;
            }
            let mut tm = if fa - fb > 0.0 {
                ta + w * fa / (fa - fb)
            } else {
                0.5 * (ta + tb)
            };
            // Stay strictly inside so the bracket always shrinks.
            tm = tm.clamp(ta + 0.25 * tol.min(w), tb - 0.25 * tol.min(w));
            sys.indicators(&d.mode, tm, &d.eval(tm), &mut buf);
            let fm = buf[i];
            if fm >= 0.0 {
                ta = tm;
                fa = fm;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            } else {
                tb = tm;
                fb = fm;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            }
        }
        (ta, tb)
    }
}

#[cfg(test)]
mod tests;
