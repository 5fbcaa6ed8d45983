//! The FMI 3.0 functions for what these FMUs do not have: variables of the other base types
//! (Float32, Int8..UInt64 but Int32/Int64, Binary, Clock), clocks, structural parameters
//! (configuration mode), Scheduled Execution and per-element dependencies
//! (`providesPerElementDependencies` is false). Each is exported, as the standard requires;
//! an empty get/set succeeds, everything else returns fmi3Error naming why.
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::exports::guard;
use super::types::*;
use super::values::none_of_type;
use crate::fmu::carray::In;
use crate::fmu::component::{guard_free, ok};
use std::os::raw::c_void;

macro_rules! no_variables {
    ($($fn:ident, $ty:ty;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $fn(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: $ty,
            nValues: usize,
        ) -> fmi3Status {
            let api = stringify!($fn);
            guard(c, api, |_, ext| {
                // SAFETY: `valueReferences` holds nValueReferences elements (FMI contract),
                // read one by one; the values are never touched.
                let vr = unsafe { In::new(valueReferences, nValueReferences, "valueReferences")? };
                ok(none_of_type(&ext.table, vr, nValues, api))
            })
        }
    )*};
}

no_variables! {
    fmi3GetFloat32, *mut fmi3Float32;
    fmi3GetInt8, *mut fmi3Int8;
    fmi3GetUInt8, *mut fmi3UInt8;
    fmi3GetInt16, *mut fmi3Int16;
    fmi3GetUInt16, *mut fmi3UInt16;
    fmi3GetUInt32, *mut fmi3UInt32;
    fmi3GetUInt64, *mut fmi3UInt64;
    fmi3SetFloat32, *const fmi3Float32;
    fmi3SetInt8, *const fmi3Int8;
    fmi3SetUInt8, *const fmi3UInt8;
    fmi3SetInt16, *const fmi3Int16;
    fmi3SetUInt16, *const fmi3UInt16;
    fmi3SetUInt32, *const fmi3UInt32;
    fmi3SetUInt64, *const fmi3UInt64;
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let api = "fmi3GetBinary";
    guard(c, api, |_, ext| {
        // SAFETY: `valueReferences` holds nValueReferences elements (FMI contract).
        let vr = unsafe { In::new(valueReferences, nValueReferences, "valueReferences")? };
        ok(none_of_type(&ext.table, vr, nValues, api))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let api = "fmi3SetBinary";
    guard(c, api, |_, ext| {
        // SAFETY: `valueReferences` holds nValueReferences elements (FMI contract).
        let vr = unsafe { In::new(valueReferences, nValueReferences, "valueReferences")? };
        ok(none_of_type(&ext.table, vr, nValues, api))
    })
}

/// Functions that always refuse, with the reason.
macro_rules! refused {
    ($($fn:ident($($arg:ident: $ty:ty),*) => $why:expr;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $fn(c: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            $(let _ = $arg;)*
            guard(c, stringify!($fn), |_, _| Err(format!("{}: {}", stringify!($fn), $why)))
        }
    )*};
}

const NO_CLOCKS: &str = "the FMU has no clocks";

refused! {
    fmi3GetClock(vr: *const fmi3ValueReference, n: usize, v: *mut fmi3Clock) => NO_CLOCKS;
    fmi3SetClock(vr: *const fmi3ValueReference, n: usize, v: *const fmi3Clock) => NO_CLOCKS;
    fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, i: *mut fmi3Float64, q: *mut fmi3IntervalQualifier) => NO_CLOCKS;
    fmi3GetIntervalFraction(vr: *const fmi3ValueReference, n: usize, c1: *mut fmi3UInt64, r: *mut fmi3UInt64, q: *mut fmi3IntervalQualifier) => NO_CLOCKS;
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, n: usize, s: *mut fmi3Float64) => NO_CLOCKS;
    fmi3GetShiftFraction(vr: *const fmi3ValueReference, n: usize, c1: *mut fmi3UInt64, r: *mut fmi3UInt64) => NO_CLOCKS;
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, i: *const fmi3Float64) => NO_CLOCKS;
    fmi3SetIntervalFraction(vr: *const fmi3ValueReference, n: usize, c1: *const fmi3UInt64, r: *const fmi3UInt64) => NO_CLOCKS;
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, n: usize, s: *const fmi3Float64) => NO_CLOCKS;
    fmi3SetShiftFraction(vr: *const fmi3ValueReference, n: usize, c1: *const fmi3UInt64, r: *const fmi3UInt64) => NO_CLOCKS;
    fmi3ActivateModelPartition(clock: fmi3ValueReference, t: fmi3Float64) => "the FMU has no Scheduled Execution interface";
    fmi3EnterConfigurationMode() => "the FMU has no structural parameters";
    fmi3ExitConfigurationMode() => "the FMU has no structural parameters (and is not in configuration mode)";
    fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, n: *mut usize) => "the dependencies are those of <ModelStructure> (providesPerElementDependencies = false)";
    fmi3GetVariableDependencies(vr: fmi3ValueReference, e: *mut usize, i: *mut fmi3ValueReference, ei: *mut usize, k: *mut fmi3DependencyKind, n: usize) => "the dependencies are those of <ModelStructure> (providesPerElementDependencies = false)";
}

/// Scheduled Execution is not offered: no instance (the master learns it from the
/// modelDescription, which has no `<ScheduledExecution>`).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    _instanceEnvironment: fmi3InstanceEnvironment,
    _logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    guard_free(std::ptr::null_mut::<c_void>(), std::ptr::null_mut)
}
