//! The Co-Simulation step of an instance: the checks of the master's times, the model's step,
//! and how it ended (complete, discarded with the last successful time, or returned early at
//! an event or an internal step where the master allowed it).
use super::checks::{check_input_ranges, non_finite_output};
use super::instance::{Instance, Phase};
use super::logger::Category;
use super::status::*;
use crate::integrator::Stop;
use crate::models::{Model, StepEnd};

/// How a Co-Simulation step ended.
#[derive(Debug)]
pub struct Stepped {
    /// OK, Warning (with `note`), or Discard (with `note`: the step ended at the last
    /// successful time, the instance's time).
    pub status: Status,
    pub note: Option<String>,
    /// Returned early at the instance's time: at an event there (`Some(true)`) or after an
    /// internal step (`Some(false)`).
    pub early: Option<bool>,
}

impl Stepped {
    fn plain(status: Status, note: Option<String>) -> Self {
        Stepped {
            status,
            note,
            early: None,
        }
    }
}

impl<M: Model> Instance<M> {
    pub(super) fn step(&mut self, t: f64, h: f64, stop: Stop) -> Result<Stepped, String> {
        let api = self.names.do_step;
        let lst = self.names.last_successful_time;
        self.co_simulation_only(api)?;
        self.require(&[Phase::StepMode], api)?;
        let c = &mut self.core;
        if !t.is_finite() || !h.is_finite() || h < 0.0 {
            return Err(format!("{api}: currentCommunicationPoint = {t} and communicationStepSize = {h} must be finite, the step >= 0"));
        }
        let now = c.start_time + c.time;
        // The master's times carry its own rounding: a few ulps of the absolute time plus a
        // relative 1e-9 of the local time.
        let slack = 8.0 * f64::EPSILON * now.abs() + 1e-9 * c.time.max(1e-3);
        if (t - now).abs() > slack {
            return Err(format!(
                "{api}: currentCommunicationPoint = {t} does not match the FMU time {now}"
            ));
        }
        if let Some(stop) = c.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(format!(
                    "{api}: step to {} passes the stopTime {stop}",
                    t + h
                ));
            }
        }
        if h == 0.0 {
            return Ok(Stepped::plain(OK, None));
        }
        if t + h == t || c.start_time + (c.time + h) == now {
            return Err(format!(
                "{api}: communicationStepSize = {h:e} s is below the time resolution at t = {t} s (the end of the step rounds to its start)"
            ));
        }
        // The step runs from the master's communication point, in local time: `t - start` is
        // exact while t <= 2*start (Sterbenz), and otherwise as exact as the master's `t`.
        let local = t - c.start_time;
        check_input_ranges::<M>(&c.inputs, local, local + h)
            .map_err(|e| format!("{api} at t = {t}: {e}"))?;
        let m = c.model.as_mut().expect("model exists in step mode");
        m.set_stop(stop);
        let end = m.do_step(&c.inputs, local, h);
        m.set_stop(Stop::Never);
        let end = end.map_err(|e| format!("{api} at t = {t}: {e}"))?;
        if let Some((out, x)) = non_finite_output(m, &c.inputs) {
            return Err(format!("{api} from t = {t} by {h:e} s: the output '{out}' became {x} (not finite): the inputs or parameters are out of what the model can integrate"));
        }
        let mut early = None;
        let (status, note) = match end {
            StepEnd::Stopped { t: reached, event } => {
                c.time = reached;
                early = Some(event);
                (OK, None)
            }
            StepEnd::Complete => {
                c.time = local + h;
                match m.take_warning() {
                    Some(w) => (WARNING, Some(format!("{api} at t = {t}: {w}"))),
                    None => (OK, None),
                }
            }
            StepEnd::Partial { t: reached, reason } => {
                c.time = reached;

                let abs = c.start_time + reached;
                (
                    DISCARD,
                    Some(format!("{api} from t = {t} by {h:e} s: discarded after t = {abs} ({lst}): {reason}")),
                )
            }
        };
        if self.logger.enabled(Category::Events) {
            if let Some(msg) = m.event_report() {
                let at = c.start_time + c.time;
                self.logger
                    .log(OK, Category::Events, &format!("step to t = {at}: {msg}"));
            }
        }
        Ok(Stepped {
            status,
            note,
            early,
        })
    }
}
