//! What bounds and ends an integration: the step budget and hard cap of one
//! [`Integrator::advance`](super::Integrator::advance) call, the resolution of a step, the
//! places it may stop early ([`Stop`]), why it fails ([`IntegrationError`]), and its counters.
use serde::{Deserialize, Serialize};

/// Counters, for diagnostics and benchmarks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    pub steps: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
    pub events: u64,
}

/// What bounded the step size when integration could not go on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StepLimit {
    /// The caller's `max_step`.
    MaxStep,
    /// The system's [`System::step_bound`].
    SystemBound,
    /// The error control.
    ErrorControl,
}

/// Why integration failed. In every case the integrator is left consistent at its last
/// accepted point `Integrator::t`, so it can be read or continued (with other inputs).
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError {
    StepSizeTooSmall {
        t: f64,
        h: f64,
    },
    NonFinite {
        t: f64,
    },
    TooManyEvents {
        t: f64,
    },
    /// The step `h` allowed at `t` does not advance `t` in floating point (or hardly): time
    /// would stop.
    BelowResolution {
        t: f64,
        h: f64,
        limit: StepLimit,
    },
    /// The call used up its budget of trial steps; `t` is the last accepted point.
    BudgetExhausted {
        t: f64,
        steps: u64,
    },
}

/// Most trial steps (accepted, rejected, redone to an event) one [`Integrator::advance`] call
/// may take, whatever budget the caller asks for. At ~0.5 us a step (GearStage, callgrind
/// ~4,600 instructions) this bounds one call to about half a second. Builds for fuzzing
/// (feature `fuzzing`) use 20,000, so that a fuzzer's time limit flags only work that
/// escapes the budget.
#[cfg(not(feature = "fuzzing"))]
pub const HARD_STEP_CAP: u64 = 1_000_000;
#[cfg(feature = "fuzzing")]
pub const HARD_STEP_CAP: u64 = 20_000;

/// Trial steps allowed per fastest time scale of the system in [`step_budget`].
pub const STEPS_PER_TIME_SCALE: f64 = 400.0;

/// Budget of trial steps for integrating over `span` \[s\] with steps no longer than
/// `max_step` \[s\] and a fastest time scale `t_fast` \[s\] of the system (its shortest period
/// or time constant; `INFINITY` if it has none): room for [`STEPS_PER_TIME_SCALE`] steps per
/// `t_fast` and 4 per `max_step`, at least 10,000, at most [`HARD_STEP_CAP`]. The error
/// control of a 5th-order method needs ~20 to ~300 steps per period from rtol 1e-8 to 1e-14
/// (GearStage also samples the fastest TE term 32 times a period), so a run that uses up the
/// budget is not converging (step sizes collapsing, chattering).
pub fn step_budget(span: f64, max_step: f64, t_fast: f64) -> u64 {
    let need = 4.0 * span / max_step + STEPS_PER_TIME_SCALE * span / t_fast;
    if need.is_finite() {
        (10_000.0 + need).min(HARD_STEP_CAP as f64) as u64
    } else {
        HARD_STEP_CAP
    }
}

/// Whether a step of `h` from `t` advances time by a resolvable amount (more than 4 ulps).
pub fn resolvable(t: f64, h: f64) -> bool {
    h > 4.0 * f64::EPSILON * t.abs() && t + h > t
}

impl std::fmt::Display for IntegrationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            IntegrationError::StepSizeTooSmall { t, h } => {
                write!(f, "step size {h:e} s too small at t = {t} s")
            }
            IntegrationError::NonFinite { t } => {
                write!(f, "state became NaN or infinite at t = {t} s")
            }
            IntegrationError::TooManyEvents { t } => {
                write!(
                    f,
                    "more than 1000 events at one instant near t = {t} s (chattering)"
                )
            }
            IntegrationError::BelowResolution { t, h, limit } => {
                let by = match limit {
                    StepLimit::MaxStep => "maxStep",
                    StepLimit::SystemBound => "the model's step bound",
                    StepLimit::ErrorControl => "the error control",
                };
                write!(
                    f,
                    "the step {h:e} s set by {by} is below the time resolution at t = {t} s"
                )
            }
            IntegrationError::BudgetExhausted { t, steps } => write!(
                f,
                "stopped at t = {t} s after {steps} internal steps, the most one call may take"
            ),
        }
    }
}

/// Where [`Integrator::advance`] returns before reaching its target. Returning at a point
/// the integrator reaches anyway changes nothing in its steps: continuing from there takes
/// the very steps a run without stops takes (bit for bit), because an unclipped advance
/// never shortens a step for its target.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Stop {
    /// Only at the target.
    #[default]
    Never,
    /// Also at the first event located on the way (the point just after it, in the new mode).
    AtEvent,
    /// Also after every accepted step and at every event.
    EachStep,
}
