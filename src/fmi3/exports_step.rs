//! `fmi3DoStep`, with FMI 3.0's early return and intermediate update.
//!
//! - With `eventModeUsed` and `earlyReturnAllowed`, a step returns early at the first event
//!   the model locates inside it (a contact change of a mesh, a stiffness-segment end):
//!   `earlyReturn` and `eventHandlingNeeded` are set and `lastSuccessfulTime` is the event
//!   time; the master then calls `fmi3EnterEventMode`, `fmi3UpdateDiscreteStates` and
//!   `fmi3EnterStepMode` (the model has no discrete states of its own to update: the contact
//!   mode changed at the event) and steps on from there.
//! - With an `intermediateUpdate` callback, it is called after every internal step of the
//!   model's integrator (`intermediateStepFinished`, outputs readable), outside any borrow
//!   of the instance; the master may ask to return early there (`earlyReturnAllowed`).
//!
//! The integrator takes the same internal steps whether it returns early or not
//! ([`crate::integrator::Stop`]), so a run with early returns equals the plain run.
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::exports::{guard, guard3};
use super::types::*;
use crate::fmu::instance::Interface;
use crate::fmu::logger::Category;
use crate::fmu::status::*;
use crate::integrator::Stop;

/// How one part of a step ended.
#[derive(Default)]
struct Part {
    reached: f64,
    /// Returned early (at an event: `Some(true)`; after an internal step: `Some(false)`).
    early: Option<bool>,
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let api = "fmi3DoStep";
    let t = currentCommunicationPoint;
    let target = t + communicationStepSize;
    let mut from = t;
    let mut callback = None;
    loop {
        let mut part = Part::default();
        let s = guard(c, api, |inst, ext| {
            if eventHandlingNeeded.is_null()
                || terminateSimulation.is_null()
                || earlyReturn.is_null()
                || lastSuccessfulTime.is_null()
            {
                return Err(format!("{api}: eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be NULL"));
            }
            if inst.interface() != Interface::CoSimulation {
                return Err(format!("{api} is a Co-Simulation function: this instance was instantiated for Model Exchange"));
            }
            let at_events = ext.event_mode_used && ext.early_return_allowed;
            callback = ext
                .intermediate
                .map(|f| (f, ext.env, ext.early_return_allowed));
            let stop = match (callback.is_some(), at_events) {
                (true, _) => Stop::EachStep,
                (false, true) => Stop::AtEvent,
                (false, false) => Stop::Never,
            };
            // The first part is the master's step; later parts go on to its end.
            let h = if from == t {
                communicationStepSize
            } else {
                target - from
            };
            let step = inst.do_step(from, h, stop)?;
            if let Some(msg) = &step.note {
                inst.logger().log(step.status, Category::Warning, msg);
            }
            part = Part {
                reached: inst.time(),
                early: step.early,
            };
            // An event in a master that does not handle them in event mode is no reason to stop.
            if step.early == Some(true) && !at_events {
                part.early = Some(false);
            }
            if part.early == Some(true) && inst.logger().enabled(Category::Events) {
                let msg = format!("{api}: returned early at the event at t = {}", part.reached);
                inst.logger().log(OK, Category::Events, &msg);
            }
            Ok(step.status)
        });
        let done = |event: bool, early: bool, time: f64| {
            // SAFETY: the four pointers were checked non-NULL inside the guard (the status is
            // OK, Warning or Discard only then) and point to the master's writable values.
            unsafe {
                eventHandlingNeeded.write(event);
                terminateSimulation.write(false);
                earlyReturn.write(early);
                lastSuccessfulTime.write(time);
            }
        };
        if s != OK as fmi3Status && s != WARNING as fmi3Status {
            if s == DISCARD as fmi3Status {
                done(false, false, part.reached);
            }
            return s;
        }
        match part.early {
            None => {
                done(false, false, target);
                return s;
            }
            Some(true) => {
                done(true, true, part.reached);
                return s;
            }
            Some(false) => {}
        }
        // After an internal step: the callback, with no borrow of the instance held.
        let Some((f, env, can_return_early)) = callback else {
            from = part.reached;
            continue;
        };
        let set_flag = |on: bool| {
            guard3(c, api, true, |_, ext| {
                ext.in_callback = on;
                Ok(OK)
            })
        };
        set_flag(true);
        let (mut requested, mut when) = (false, part.reached);
        // SAFETY: `f` is the master's callback; the out-pointers are valid locals.
        unsafe {
            f(
                env,
                part.reached,
                false,
                true,
                true,
                can_return_early,
                &mut requested,
                &mut when,
            )
        };
        set_flag(false);
        if requested && can_return_early {
            done(false, true, part.reached);
            return s;
        }
        from = part.reached;
    }
}
