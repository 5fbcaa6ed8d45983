//! The exported `fmi3*` functions of the common and Co-Simulation API: each borrows the
//! master's arrays and hands the call to the shared instance ([`crate::fmu`]) under the shared
//! guard, with the FMI 3.0 variable table for arrays and the FMI 3.0 step options (event mode,
//! early return, intermediate update) kept beside the instance ([`Ext`]).
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::callbacks::{Fmi3Sink, NAMES};
use super::types::*;
use super::values;
use super::variables::{table_for, Table, Type3};
use crate::fmu::carray::{In, Out};
use crate::fmu::component::{self, guard_free, ok, string};
use crate::fmu::instance::{FmuInstance, Interface};
use crate::fmu::logger::{Category, Logger};
use crate::fmu::status::*;
use std::ffi::CStr;
use std::os::raw::c_char;

const INSTANCE_MAGIC: u64 = 0x6765_6172_666d_7533; // "gearfmu3"

/// What an FMI 3.0 instance keeps beside the shared instance.
pub struct Ext {
    pub table: Table,
    /// Co-Simulation: the master handles events in event mode (`eventModeUsed`).
    pub event_mode_used: bool,
    /// Co-Simulation: `fmi3DoStep` may return before the end of the step.
    pub early_return_allowed: bool,
    pub env: fmi3InstanceEnvironment,
    pub intermediate: fmi3IntermediateUpdateCallback,
    /// Inside the intermediate-update callback: only getters are allowed.
    pub in_callback: bool,
}

/// Runs `f` on the FMI 3.0 instance behind `c` (see [`component::guard`]); inside the
/// intermediate-update callback only functions with `in_callback_ok` may run.
pub(super) fn guard3(
    c: fmi3Instance,
    api: &str,
    in_callback_ok: bool,
    f: impl FnOnce(&mut dyn FmuInstance, &mut Ext) -> Result<Status, String>,
) -> fmi3Status {
    // SAFETY: `c` is NULL or an instance of this layer not yet freed (the FMI contract; the
    // magic number catches most violations).
    let s = unsafe {
        component::guard::<Ext>(c, INSTANCE_MAGIC, api, |inst, ext| {
            if ext.in_callback && !in_callback_ok {
                return Err(format!(
                    "{api} is not allowed inside the intermediate-update callback"
                ));
            }
            f(inst, ext)
        })
    };
    s as fmi3Status
}

/// [`guard3`] for a function allowed anywhere but inside the intermediate-update callback.
pub(super) fn guard(
    c: fmi3Instance,
    api: &str,
    f: impl FnOnce(&mut dyn FmuInstance, &mut Ext) -> Result<Status, String>,
) -> fmi3Status {
    guard3(c, api, false, f)
}

static VERSION: &CStr = c"3.0";

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

/// What both instantiate functions share: the strings, the logger, the table.
///
/// # Safety
/// The strings are NULL or NUL-terminated (FMI contract).
#[allow(clippy::too_many_arguments)]
unsafe fn instantiate(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    loggingOn: fmi3Boolean,
    interface: Interface,
    env: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    ext: impl FnOnce(Table) -> Ext,
) -> fmi3Instance {
    guard_free(std::ptr::null_mut(), || {
        // SAFETY: the strings are NULL or NUL-terminated (FMI contract).
        let (name, token, path) = unsafe {
            (
                string(instanceName),
                string(instantiationToken),
                string(resourcePath),
            )
        };
        // FMI 3.0 passes the resources folder as a native path (with a trailing separator).
        let resources = path.filter(|p| !p.is_empty()).map(std::path::PathBuf::from);
        let logger = Logger::new(
            Box::new(Fmi3Sink {
                env,
                log: logMessage,
            }),
            name.as_deref().unwrap_or(""),
            loggingOn,
        );
        let token = token.unwrap_or_default();
        let Some(table) = table_for(&token) else {
            let n = name.unwrap_or_default();
            logger.log(
                ERROR,
                Category::Error,
                &format!("fmi3Instantiate: '{n}': unknown instantiationToken {token}"),
            );
            return std::ptr::null_mut();
        };
        let req = component::Request {
            name,
            guid: Some(token),
            resources,
            interface,
            names: &NAMES,
            magic: INSTANCE_MAGIC,
            logger,
            refused: None,
        };
        component::instantiate(req, ext(table))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let ext = |table| Ext {
        table,
        event_mode_used: eventModeUsed,
        early_return_allowed: earlyReturnAllowed,
        env: instanceEnvironment,
        intermediate: intermediateUpdate,
        in_callback: false,
    };
    // SAFETY: forwarded FMI contract on the strings.
    unsafe {
        instantiate(
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            Interface::CoSimulation,
            instanceEnvironment,
            logMessage,
            ext,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let ext = |table| Ext {
        table,
        event_mode_used: false,
        early_return_allowed: false,
        env: instanceEnvironment,
        intermediate: None,
        in_callback: false,
    };
    // SAFETY: forwarded FMI contract on the strings.
    unsafe {
        instantiate(
            instanceName,
            instantiationToken,
            resourcePath,
            loggingOn,
            Interface::ModelExchange,
            instanceEnvironment,
            logMessage,
            ext,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // SAFETY: `c` is NULL or an instance of this layer (FMI contract; magic checked).
    unsafe { component::free::<Ext>(c, INSTANCE_MAGIC, "fmi3FreeInstance") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let api = "fmi3SetDebugLogging";
    guard(c, api, |inst, _| {
        // SAFETY: `categories` holds `nCategories` strings (FMI contract).
        unsafe { component::set_debug_logging(inst, loggingOn, nCategories, categories, api) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    guard(c, "fmi3EnterInitializationMode", |inst, _| {
        let tol = toleranceDefined.then_some(tolerance);
        let stop = stopTimeDefined.then_some(stopTime);
        inst.setup_experiment(tol, startTime, stop)?;
        ok(inst.enter_initialization_mode())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3ExitInitializationMode", |inst, ext| {
        inst.exit_initialization_mode()?;
        // With eventModeUsed, Co-Simulation starts in event mode (FMI 3.0, 4.2.1).
        if inst.interface() == Interface::CoSimulation && ext.event_mode_used {
            inst.enter_step_event_mode()?;
        }
        inst.logger().log(
            OK,
            Category::Events,
            "initialized, leaving initialization mode",
        );
        Ok(OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3EnterEventMode", |inst, ext| {
        match inst.interface() {
            Interface::ModelExchange => ok(inst.enter_event_mode()),
            Interface::CoSimulation if ext.event_mode_used => ok(inst.enter_step_event_mode()),
            Interface::CoSimulation => Err(
                "fmi3EnterEventMode: this Co-Simulation instance was instantiated with eventModeUsed = false".into(),
            ),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    let api = "fmi3EnterStepMode";
    guard(c, api, |inst, _| {
        if inst.interface() != Interface::CoSimulation {
            return Err(format!("{api} is a Co-Simulation function: this instance was instantiated for Model Exchange"));
        }
        ok(inst.enter_step_mode(api))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3Terminate", |inst, _| ok(inst.terminate()))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    guard(c, "fmi3Reset", |inst, _| ok(inst.reset()))
}

macro_rules! getter {
    ($fn:ident, $ty:ty, |$inst:ident, $table:ident, $vr:ident, $out:ident, $api:ident| $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $ty,
            nValues: usize,
        ) -> fmi3Status {
            let $api = stringify!($fn);
            guard3(c, $api, true, |$inst, ext| {
                let $table = &ext.table;
                // SAFETY: the arrays hold nValueReferences and nValues elements (FMI
                // contract); they are read and written one by one as the call gets to them.
                let ($vr, $out) = unsafe {
                    (
                        In::new(valueReferences, nValueReferences, "valueReferences")?,
                        Out::new(values, nValues, "values")?,
                    )
                };
                ok($body)
            })
        }
    };
}

macro_rules! setter {
    ($fn:ident, $ty:ty, |$inst:ident, $table:ident, $vr:ident, $v:ident, $api:ident| $body:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(
            c: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $ty,
            nValues: usize,
        ) -> fmi3Status {
            let $api = stringify!($fn);
            guard(c, $api, |$inst, ext| {
                let $table = &ext.table;
                // SAFETY: the arrays hold nValueReferences and nValues elements (FMI
                // contract); they are read one by one as the call gets to them.
                let ($vr, $v) = unsafe {
                    (
                        In::new(valueReferences, nValueReferences, "valueReferences")?,
                        In::new(values, nValues, "values")?,
                    )
                };
                ok($body)
            })
        }
    };
}

getter!(fmi3GetFloat64, fmi3Float64, |inst, t, vr, out, api| {
    values::get_float64(inst, t, vr, out, api)
});
getter!(fmi3GetInt32, fmi3Int32, |inst, t, vr, out, api| {
    values::get_integers(inst, t, vr, out, Type3::Int32, api)
});
getter!(fmi3GetInt64, fmi3Int64, |inst, t, vr, out, api| {
    values::get_integers(inst, t, vr, out, Type3::Enumeration, api)
});
getter!(fmi3GetBoolean, fmi3Boolean, |inst, t, vr, out, api| {
    values::get_boolean(inst, t, vr, out, api)
});
getter!(fmi3GetString, fmi3String, |inst, t, vr, out, api| {
    values::get_string(inst, t, vr, out, api)
});
setter!(fmi3SetFloat64, fmi3Float64, |inst, t, vr, v, api| {
    values::set_float64(inst, t, vr, v, api)
});
setter!(fmi3SetInt32, fmi3Int32, |inst, t, vr, v, api| {
    values::set_integers(inst, t, vr, v, Type3::Int32, api)
});
setter!(fmi3SetInt64, fmi3Int64, |inst, t, vr, v, api| {
    values::set_integers(inst, t, vr, v, Type3::Enumeration, api)
});
setter!(fmi3SetBoolean, fmi3Boolean, |inst, t, vr, v, api| {
    values::set_boolean(inst, t, vr, v, api)
});
setter!(fmi3SetString, fmi3String, |inst, t, vr, v, api| {
    // SAFETY: each value is NULL or a NUL-terminated string (FMI contract).
    let text = |i: usize| unsafe { string(v.get(i)) };
    values::set_string(inst, t, vr, v.len(), &text, api)
});

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let api = "fmi3GetFMUState";
    // SAFETY: FMUState is NULL or a writable state pointer (FMI contract).
    guard(c, api, |inst, _| unsafe {
        component::get_state(inst, FMUState, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    let api = "fmi3SetFMUState";
    guard(c, api, |inst, _| component::set_state(inst, FMUState, api))
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(
    c: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let api = "fmi3FreeFMUState";
    // SAFETY: FMUState is NULL or a writable state pointer (FMI contract).
    guard(c, api, |inst, _| unsafe {
        component::free_state(inst, FMUState, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    let api = "fmi3SerializedFMUStateSize";
    // SAFETY: `size` is NULL or writable (FMI contract).
    guard(c, api, |inst, _| unsafe {
        component::serialized_size(inst, FMUState, size, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    let api = "fmi3SerializeFMUState";
    // SAFETY: the buffer holds `size` writable bytes (FMI contract).
    guard(c, api, |inst, _| unsafe {
        component::serialize(inst, FMUState, serializedState, size, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    let api = "fmi3DeserializeFMUState";
    // SAFETY: the buffer holds `size` bytes and FMUState is NULL or writable (FMI contract).
    guard(c, api, |inst, _| unsafe {
        component::deserialize(inst, serializedState, size, FMUState, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let api = "fmi3GetOutputDerivatives";
    guard3(c, api, true, |inst, ext| {
        // SAFETY: the arrays hold nValueReferences (vr, orders) and nValues elements (FMI
        // contract), used one by one.
        let (vr, o, out) = unsafe {
            (
                In::new(valueReferences, nValueReferences, "valueReferences")?,
                In::new(orders, nValueReferences, "orders")?,
                Out::new(values, nValues, "values")?,
            )
        };
        let mut core_vr = Vec::new();
        let mut core_order = Vec::new();
        for i in 0..vr.len() {
            let e = values::elements(&ext.table, In::from_slice(&[vr.get(i)]), api)?;
            core_order.extend(std::iter::repeat_n(o.get(i), e.len()));
            core_vr.extend(e);
        }
        if core_vr.len() != out.len() {
            return Err(format!(
                "{api}: nValues = {}, but the value references given have {} elements",
                out.len(),
                core_vr.len()
            ));
        }
        ok(inst.get_output_derivatives(In::from_slice(&core_vr), In::from_slice(&core_order), out))
    })
}
