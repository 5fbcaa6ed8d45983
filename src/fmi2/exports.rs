//! The 34 exported `fmi2*` functions of the common and Co-Simulation API.
//!
//! Every function runs under the shared guard ([`crate::fmu::component::guard`]): a panic
//! becomes `fmi2Fatal` with a logged message, and the instance refuses further calls. Pointers
//! from the master are checked for NULL; an instance pointer carries a magic number so a freed,
//! foreign or FMI 3.0 pointer is refused.
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::callbacks::{Fmi2Sink, NAMES};
use super::types::*;
use crate::fmu::carray::{In, Out};
use crate::fmu::component::{self, guard_free, ok, string};
use crate::fmu::instance::{FmuInstance, Interface};
use crate::fmu::logger::{Category, Logger};
use crate::integrator::Stop;
// The status inquiries live in their own file; callers reach every export through this module.
pub use super::exports_status::*;
use std::ffi::CStr;
use std::os::raw::c_char;

const INSTANCE_MAGIC: u64 = 0x6765_6172_666d_7532; // "gearfmu2"

/// Runs `f` on the FMI 2.0 instance behind `c` (see [`component::guard`]).
pub(super) fn guard(
    c: fmi2Component,
    api: &str,
    f: impl FnOnce(&mut dyn FmuInstance) -> Result<fmi2Status, String>,
) -> fmi2Status {
    // SAFETY: `c` is NULL or an instance of this layer not yet freed (the FMI contract; the
    // magic number catches most violations).
    unsafe { component::guard::<()>(c, INSTANCE_MAGIC, api, |inst, _| f(inst)) }
}

static TYPES_PLATFORM: &CStr = c"default";
static VERSION: &CStr = c"2.0";

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    guard_free(std::ptr::null_mut(), || {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL `functions` points to the master's callback struct; we copy it.
        let callbacks = unsafe { *functions };
        // SAFETY: instanceName and fmuGUID are NULL or NUL-terminated strings (FMI contract).
        let (name, guid) = unsafe { (string(instanceName), string(fmuGUID)) };
        // SAFETY: fmuResourceLocation is NULL or a NUL-terminated string (FMI contract).
        let resources = unsafe { string(fmuResourceLocation) }
            .as_deref()
            .and_then(crate::fmu::resources::folder_from_uri);
        let logger = Logger::new(
            Box::new(Fmi2Sink(callbacks)),
            name.as_deref().unwrap_or(""),
            loggingOn != 0,
        );
        let (interface, refused) = if fmuType == fmi2CoSimulation {
            (Interface::CoSimulation, None)
        } else if fmuType == fmi2ModelExchange {
            (Interface::ModelExchange, None)
        } else {
            let why = format!(
                "fmuType = {fmuType} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            );
            (Interface::CoSimulation, Some(why))
        };
        let req = component::Request {
            name,
            guid,
            resources,
            interface,
            names: &NAMES,
            magic: INSTANCE_MAGIC,
            logger,
            refused: refused.as_deref(),
        };
        component::instantiate(req, ()) as fmi2Component
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: `c` is NULL or an instance of this layer (FMI contract; magic checked).
    unsafe { component::free::<()>(c, INSTANCE_MAGIC, "fmi2FreeInstance") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let api = "fmi2SetDebugLogging";
    guard(c, api, |inst| {
        // SAFETY: `categories` holds `nCategories` strings (FMI contract).
        unsafe { component::set_debug_logging(inst, loggingOn != 0, nCategories, categories, api) }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetupExperiment", |inst| {
        let tol = (toleranceDefined != 0).then_some(tolerance);
        let stop = (stopTimeDefined != 0).then_some(stopTime);
        ok(inst.setup_experiment(tol, startTime, stop))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2EnterInitializationMode", |inst| {
        ok(inst.enter_initialization_mode())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2ExitInitializationMode", |inst| {
        inst.exit_initialization_mode()?;
        inst.logger()
            .log(fmi2OK, Category::Events, "initialized, entering step mode");
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Terminate", |inst| ok(inst.terminate()))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2Reset", |inst| ok(inst.reset()))
}

macro_rules! getter {
    ($fn:ident, $ty:ty, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            guard(c, stringify!($fn), |inst| {
                // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract); they are read
                // and written one by one as the call gets to them.
                let (vr, out) =
                    unsafe { (In::new(vr, nvr, "vr")?, Out::new(value, nvr, "value")?) };
                ok(inst.$method(vr, out))
            })
        }
    };
}

macro_rules! setter {
    ($fn:ident, $ty:ty, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $fn(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $ty,
        ) -> fmi2Status {
            guard(c, stringify!($fn), |inst| {
                // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract); they are read
                // one by one as the call gets to them.
                let (vr, v) = unsafe { (In::new(vr, nvr, "vr")?, In::new(value, nvr, "value")?) };
                ok(inst.$method(vr, v))
            })
        }
    };
}

getter!(fmi2GetReal, fmi2Real, get_real);
getter!(fmi2GetInteger, fmi2Integer, get_integer);
getter!(fmi2GetBoolean, fmi2Boolean, get_boolean);
setter!(fmi2SetReal, fmi2Real, set_real);
setter!(fmi2SetInteger, fmi2Integer, set_integer);
setter!(fmi2SetBoolean, fmi2Boolean, set_boolean);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guard(c, "fmi2GetString", |inst| {
        // SAFETY: `vr` holds `nvr` elements and `value` room for `nvr` (FMI contract); they
        // are read and written one by one as the call gets to them.
        let (vr, out) = unsafe { (In::new(vr, nvr, "vr")?, Out::new(value, nvr, "value")?) };
        ok(inst.get_string(vr, out))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetString", |inst| {
        // SAFETY: `vr` and `value` hold `nvr` elements (FMI contract), read one by one.
        let (vr, value) = unsafe { (In::new(vr, nvr, "vr")?, In::new(value, nvr, "value")?) };
        // SAFETY: each value is NULL or a NUL-terminated string (FMI contract).
        let text = |i: usize| unsafe { string(value.get(i)) };
        ok(inst.set_string(vr, &text))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let api = "fmi2GetFMUstate";
    // SAFETY: FMUstate is NULL or a writable state pointer (FMI contract).
    guard(c, api, |inst| unsafe {
        component::get_state(inst, FMUstate, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    let api = "fmi2SetFMUstate";
    guard(c, api, |inst| component::set_state(inst, FMUstate, api))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let api = "fmi2FreeFMUstate";
    // SAFETY: FMUstate is NULL or a writable state pointer (FMI contract).
    guard(c, api, |inst| unsafe {
        component::free_state(inst, FMUstate, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let api = "fmi2SerializedFMUstateSize";
    // SAFETY: `size` is NULL or writable (FMI contract).
    guard(c, api, |inst| unsafe {
        component::serialized_size(inst, FMUstate, size, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let api = "fmi2SerializeFMUstate";
    let buf = serializedState as *mut u8;
    // SAFETY: the buffer holds `size` writable bytes (FMI contract).
    guard(c, api, |inst| unsafe {
        component::serialize(inst, FMUstate, buf, size, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let api = "fmi2DeSerializeFMUstate";
    let data = serializedState as *const u8;
    // SAFETY: the buffer holds `size` bytes and FMUstate is NULL or writable (FMI contract).
    guard(c, api, |inst| unsafe {
        component::deserialize(inst, data, size, FMUstate, api)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2SetRealInputDerivatives", |inst| {
        // SAFETY: the three arrays hold `nvr` elements (FMI contract), read one by one.
        let (vr, o, v) = unsafe {
            (
                In::new(vr, nvr, "vr")?,
                In::new(order, nvr, "order")?,
                In::new(value, nvr, "value")?,
            )
        };
        ok(inst.set_input_derivatives(vr, o, v))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    guard(c, "fmi2GetRealOutputDerivatives", |inst| {
        // SAFETY: the three arrays hold `nvr` elements (FMI contract), used one by one.
        let (vr, o, v) = unsafe {
            (
                In::new(vr, nvr, "vr")?,
                In::new(order, nvr, "order")?,
                Out::new(value, nvr, "value")?,
            )
        };
        ok(inst.get_output_derivatives(vr, o, v))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    guard(c, "fmi2DoStep", |inst| {
        let step = inst.do_step(
            currentCommunicationPoint,
            communicationStepSize,
            Stop::Never,
        )?;
        if let Some(msg) = step.note {
            inst.logger().log(step.status, Category::Warning, &msg);
        }
        Ok(step.status)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guard(c, "fmi2CancelStep", |_| {
        Err("fmi2CancelStep: fmi2DoStep is synchronous, there is no step to cancel".into())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::gear_stage::GearStage;
    use crate::models::Model;

    fn instantiate() -> fmi2Component {
        let cb = fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        let guid = std::ffi::CString::new(GearStage::GUID).unwrap();
        // SAFETY: valid strings and callback struct that outlive the call.
        unsafe {
            fmi2Instantiate(
                c"t".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                0,
            )
        }
    }

    #[test]
    fn a_panic_becomes_fatal_and_the_instance_refuses_further_calls() {
        let c = instantiate();
        assert!(!c.is_null());
        assert_eq!(guard(c, "test", |_| panic!("boom")), fmi2Fatal);
        // SAFETY: `c` is a live instance from fmi2Instantiate.
        unsafe {
            assert_eq!(fmi2Reset(c), fmi2Error);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn null_and_foreign_pointers_are_refused() {
        let mut junk = [0u64; 8];
        // SAFETY: NULL is checked first; `junk` is readable memory without our magic number.
        unsafe {
            assert_eq!(fmi2Reset(std::ptr::null_mut()), fmi2Error);
            assert_eq!(fmi2Reset(junk.as_mut_ptr() as fmi2Component), fmi2Error);
            fmi2FreeInstance(junk.as_mut_ptr() as fmi2Component);
            assert!(fmi2Instantiate(
                c"x".as_ptr(),
                fmi2CoSimulation,
                c"{x}".as_ptr(),
                std::ptr::null(),
                std::ptr::null(),
                0,
                0
            )
            .is_null());
        }
        let c = instantiate();
        let mut v = [0.0f64; 1];
        // SAFETY: `c` is live; NULL arrays with n > 0 are reported, not dereferenced.
        unsafe {
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            assert_eq!(
                fmi2GetReal(c, std::ptr::null(), 1, v.as_mut_ptr()),
                fmi2Error
            );
            fmi2FreeInstance(c);
        }
    }
}
