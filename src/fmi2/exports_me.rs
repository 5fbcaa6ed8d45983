//! The exported FMI 2.0 Model Exchange functions: each borrows the master's arrays and hands
//! the call to the instance ([`super::exchange::MeInstance`]) under [`guard`], like every
//! other export.
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::exports::guard;
use super::exports_status::discard;
use super::types::*;
use crate::fmu::carray::{In, Out};

fn ok(r: Result<(), String>) -> Result<fmi2Status, String> {
    r.map(|_| fmi2OK)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterEventMode", |inst| ok(inst.enter_event_mode()))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    guard(c, "fmi2NewDiscreteStates", |inst| {
        if eventInfo.is_null() {
            return Err("fmi2NewDiscreteStates: eventInfo is NULL".into());
        }
        let e = inst.new_discrete_states()?;
        let info = fmi2EventInfo {
            newDiscreteStatesNeeded: fmi2False,
            terminateSimulation: fmi2False,
            nominalsOfContinuousStatesChanged: fmi2False,
            valuesOfContinuousStatesChanged: e.values_of_states_changed as fmi2Boolean,
            nextEventTimeDefined: e.next_time.is_some() as fmi2Boolean,
            nextEventTime: e.next_time.unwrap_or(0.0),
        };
        // SAFETY: a non-NULL `eventInfo` points to the master's writable fmi2EventInfo.
        unsafe { eventInfo.write_unaligned(info) };
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterContinuousTimeMode", |inst| {
        ok(inst.enter_continuous_time_mode())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2CompletedIntegratorStep", |inst| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err(
                "fmi2CompletedIntegratorStep: enterEventMode or terminateSimulation is NULL".into(),
            );
        }
        inst.completed_integrator_step()?;
        // SAFETY: both are non-NULL pointers to the master's writable fmi2Booleans.
        unsafe {
            enterEventMode.write_unaligned(fmi2False);
            terminateSimulation.write_unaligned(fmi2False);
        }
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    guard(c, "fmi2SetTime", |inst| ok(inst.set_time(time)))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard(c, "fmi2SetContinuousStates", |inst| {
        // SAFETY: `x` holds `nx` elements (FMI contract); read only after `nx` is checked.
        let x = unsafe { In::new(x, nx, "x")? };
        ok(inst.set_continuous_states(x))
    })
}

/// The exports that fill an array of the model's size: `$method` checks the count first.
macro_rules! array_getter {
    ($fn:ident, $n:ident, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(c: fmi2Component, x: *mut fmi2Real, $n: usize) -> fmi2Status {
            guard(c, stringify!($fn), |inst| {
                // SAFETY: `x` holds `n` writable elements (FMI contract); written only after
                // the count is checked.
                let x = unsafe { Out::new(x, $n, "x")? };
                ok(inst.$method(x))
            })
        }
    };
}

array_getter!(fmi2GetContinuousStates, nx, get_continuous_states);
array_getter!(fmi2GetNominalsOfContinuousStates, nx, get_nominals);

/// `fmi2GetDerivatives` and `fmi2GetEventIndicators`: fmi2Discard (with the message) when
/// the model cannot evaluate at the master's states.
macro_rules! evaluation {
    ($fn:ident, $n:ident, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(c: fmi2Component, x: *mut fmi2Real, $n: usize) -> fmi2Status {
            guard(c, stringify!($fn), |inst| {
                // SAFETY: `x` holds `n` writable elements (FMI contract); written only after
                // the count is checked.
                let x = unsafe { Out::new(x, $n, "x")? };
                match inst.$method(x)? {
                    None => Ok(fmi2OK),
                    Some(msg) => discard(inst, &msg),
                }
            })
        }
    };
}

evaluation!(fmi2GetDerivatives, nx, get_derivatives);
evaluation!(fmi2GetEventIndicators, ni, get_event_indicators);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetDirectionalDerivative", |inst| {
        // SAFETY: the arrays hold nUnknown and nKnown elements (FMI contract); the counts are
        // checked against the model's size before any element is read.
        let (u, k, dv, out) = unsafe {
            (
                In::new(vUnknown_ref, nUnknown, "vUnknown_ref")?,
                In::new(vKnown_ref, nKnown, "vKnown_ref")?,
                In::new(dvKnown, nKnown, "dvKnown")?,
                Out::new(dvUnknown, nUnknown, "dvUnknown")?,
            )
        };
        ok(inst.directional_derivative(u, k, dv, out))
    })
}
