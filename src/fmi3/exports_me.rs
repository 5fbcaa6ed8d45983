//! The exported FMI 3.0 Model Exchange functions (and `fmi3UpdateDiscreteStates`, which
//! Co-Simulation's event mode shares): each borrows the master's arrays and hands the call to
//! the shared Model Exchange logic ([`crate::fmu::exchange::MeInstance`]).
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::exports::guard;
use super::types::*;
use super::values;
use super::variables::Source;
use crate::fmu::carray::{In, Out};
use crate::fmu::component::ok;
use crate::fmu::instance::Interface;
use crate::fmu::logger::Category;
use crate::fmu::status::*;

/// Writes `v` to `p` if the master passed a place for it.
///
/// # Safety
/// `p` must be NULL or writable.
unsafe fn put<T>(p: *mut T, v: T) {
    if !p.is_null() {
        // SAFETY: a non-NULL `p` is writable (FMI contract).
        unsafe { p.write(v) };
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let api = "fmi3UpdateDiscreteStates";
    guard(c, api, |inst, _| {
        let (changed, next) = match inst.interface() {
            Interface::ModelExchange => {
                let e = inst.new_discrete_states()?;
                (e.values_of_states_changed, e.next_time)
            }
            // Co-Simulation event mode: the contact mode already changed at the event.
            Interface::CoSimulation => {
                if inst.phase() != crate::fmu::instance::Phase::StepEventMode {
                    return Err(format!("{api} is not allowed in state {:?}", inst.phase()));
                }
                (false, None)
            }
        };
        // SAFETY: each pointer is NULL or writable (FMI contract).
        unsafe {
            put(discreteStatesNeedUpdate, false);
            put(terminateSimulation, false);
            put(nominalsOfContinuousStatesChanged, false);
            put(valuesOfContinuousStatesChanged, changed);
            put(nextEventTimeDefined, next.is_some());
            put(nextEventTime, next.unwrap_or(0.0));
        }
        Ok(OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3EvaluateDiscreteStates", |_, _| {
        Err("fmi3EvaluateDiscreteStates: the FMU has no discrete states to evaluate (providesEvaluateDiscreteStates = false)".into())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3EnterContinuousTimeMode", |inst, _| {
        ok(inst.enter_continuous_time_mode())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    guard(c, "fmi3CompletedIntegratorStep", |inst, _| {
        if enterEventMode.is_null() || terminateSimulation.is_null() {
            return Err("fmi3CompletedIntegratorStep: enterEventMode and terminateSimulation must not be NULL".into());
        }
        inst.completed_integrator_step()?;
        // SAFETY: both pointers were checked non-NULL and are writable (FMI contract).
        unsafe {
            enterEventMode.write(false);
            terminateSimulation.write(false);
        }
        Ok(OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    guard(c, "fmi3SetTime", |inst, _| ok(inst.set_time(time)))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    guard(c, "fmi3SetContinuousStates", |inst, _| {
        // SAFETY: `continuousStates` holds nContinuousStates elements (FMI contract).
        let x = unsafe { In::new(continuousStates, nContinuousStates, "continuousStates")? };
        ok(inst.set_continuous_states(x))
    })
}

macro_rules! array_getter {
    ($fn:ident, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(c: fmi3Instance, x: *mut fmi3Float64, n: usize) -> fmi3Status {
            guard(c, stringify!($fn), |inst, _| {
                // SAFETY: `x` holds `n` writable elements (FMI contract); written only after
                // the count is checked.
                let x = unsafe { Out::new(x, n, "values")? };
                ok(inst.$method(x))
            })
        }
    };
}

array_getter!(fmi3GetContinuousStates, get_continuous_states);
array_getter!(fmi3GetNominalsOfContinuousStates, get_nominals);

/// The derivatives and event indicators: Discard (with the message) when the model cannot
/// evaluate at the master's states.
macro_rules! evaluation {
    ($fn:ident, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(c: fmi3Instance, x: *mut fmi3Float64, n: usize) -> fmi3Status {
            guard(c, stringify!($fn), |inst, _| {
                // SAFETY: `x` holds `n` writable elements (FMI contract).
                let x = unsafe { Out::new(x, n, "values")? };
                match inst.$method(x)? {
                    None => Ok(OK),
                    Some(msg) => {
                        inst.logger().log(DISCARD, Category::Warning, &msg);
                        Ok(DISCARD)
                    }
                }
            })
        }
    };
}

evaluation!(fmi3GetContinuousStateDerivatives, get_derivatives);
evaluation!(fmi3GetEventIndicators, get_event_indicators);

/// `fmi3GetNumberOfContinuousStates` and `fmi3GetNumberOfEventIndicators`: the counts of the
/// variable table.
macro_rules! count {
    ($fn:ident, $source:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(c: fmi3Instance, n: *mut usize) -> fmi3Status {
            guard(c, stringify!($fn), |_, ext| {
                if n.is_null() {
                    return Err(format!("{}: the count pointer is NULL", stringify!($fn)));
                }
                let k = ext
                    .table
                    .vars()
                    .iter()
                    .filter(|v| v.source == $source)
                    .count();
                // SAFETY: `n` is non-NULL and writable (FMI contract).
                unsafe { n.write(k) };
                Ok(OK)
            })
        }
    };
}

count!(fmi3GetNumberOfContinuousStates, Source::State);
count!(fmi3GetNumberOfEventIndicators, Source::Indicator);

/// The FMI 3.0 arrays of a directional or adjoint derivative, as core value references.
///
/// # Safety
/// The arrays hold the counts given (FMI contract).
#[allow(clippy::too_many_arguments)]
unsafe fn derivative_args(
    table: &super::variables::Table,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    api: &str,
) -> Result<(Vec<u32>, Vec<u32>), String> {
    // SAFETY: forwarded FMI contract.
    let (u, k) = unsafe {
        (
            In::<u32>::new(unknowns, nUnknowns, "unknowns")?,
            In::<u32>::new(knowns, nKnowns, "knowns")?,
        )
    };
    Ok((
        values::elements(table, u, api)?,
        values::elements(table, k, api)?,
    ))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let api = "fmi3GetDirectionalDerivative";
    guard(c, api, |inst, ext| {
        // SAFETY: the arrays hold the counts given (FMI contract).
        let (u, k) =
            unsafe { derivative_args(&ext.table, unknowns, nUnknowns, knowns, nKnowns, api)? };
        if nSeed != k.len() || nSensitivity != u.len() {
            return Err(format!("{api}: nSeed = {nSeed} and nSensitivity = {nSensitivity} must equal the {} and {} elements of the knowns and unknowns", k.len(), u.len()));
        }
        // SAFETY: seed and sensitivity hold nSeed and nSensitivity elements (FMI contract).
        let (s, out) = unsafe {
            (
                In::new(seed, nSeed, "seed")?,
                Out::new(sensitivity, nSensitivity, "sensitivity")?,
            )
        };
        ok(inst.directional_derivative(In::from_slice(&u), In::from_slice(&k), s, out))
    })
}

/// The adjoint derivative `v^T J` = sum over unknowns i of seed_i dU_i/dK_j, from one
/// directional derivative (a column of the Jacobian) per known.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let api = "fmi3GetAdjointDerivative";
    guard(c, api, |inst, ext| {
        // SAFETY: the arrays hold the counts given (FMI contract).
        let (u, k) =
            unsafe { derivative_args(&ext.table, unknowns, nUnknowns, knowns, nKnowns, api)? };
        if nSeed != u.len() || nSensitivity != k.len() {
            return Err(format!("{api}: nSeed = {nSeed} and nSensitivity = {nSensitivity} must equal the {} and {} elements of the unknowns and knowns", u.len(), k.len()));
        }
        // SAFETY: seed and sensitivity hold nSeed and nSensitivity elements (FMI contract).
        let (s, mut out) = unsafe {
            (
                In::new(seed, nSeed, "seed")?,
                Out::new(sensitivity, nSensitivity, "sensitivity")?,
            )
        };
        let v: Vec<f64> = s.iter().collect();
        let mut column = vec![0.0; u.len()];
        for (j, &known) in k.iter().enumerate() {
            inst.directional_derivative(
                In::from_slice(&u),
                In::from_slice(&[known]),
                In::from_slice(&[1.0]),
                Out::from_slice(&mut column),
            )?;
            out.set(j, v.iter().zip(&column).map(|(a, b)| a * b).sum());
        }
        Ok(OK)
    })
}
