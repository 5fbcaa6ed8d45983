//! The 34 exported `fmi2*` functions of the common and Co-Simulation API.
//!
//! Every function catches panics ([`guard`]): a panic becomes `fmi2Fatal` with a logged
//! message, and the instance refuses further calls. Pointers from the master are checked for
//! NULL; an instance pointer carries a magic number so a freed or foreign pointer is refused.
#![allow(non_snake_case, clippy::missing_safety_doc)]
use super::carray::{In, Out};
use super::instance::{FmuInstance, Interface};
use super::logger::{Category, Logger};
use super::registry;
use super::types::*;
// The status inquiries live in their own file; callers reach every export through this module.
pub use super::exports_status::*;
use std::ffi::CStr;
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

const INSTANCE_MAGIC: u64 = 0x6765_6172_666d_7532; // "gearfmu2"
const STATE_MAGIC: u64 = 0x6765_6172_7374_6174; // "gearstat"
/// Serialized FMU state, little endian: magic (8 bytes), format version (4), total length in
/// bytes (8), GUID length (4), GUID, body (postcard), CRC-32 (4) of everything before it.
const STATE_FORMAT: u32 = 2;
/// Bytes before the GUID.
const STATE_HEAD: usize = 24;

/// What the component pointer points to.
pub struct Component {
    magic: u64,
    fatal: bool,
    inst: Box<dyn FmuInstance>,
}

/// What an `fmi2FMUstate` points to.
struct SavedState {
    magic: u64,
    guid: &'static str,
    bytes: Vec<u8>,
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        s.to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".into()
    }
}

/// Runs `f` on the instance behind `c`: NULL or foreign pointers give `fmi2Error`, an `Err`
/// is logged and gives `fmi2Error` (error state), a panic gives `fmi2Fatal`.
pub(super) fn guard(
    c: fmi2Component,
    api: &str,
    f: impl FnOnce(&mut dyn FmuInstance) -> Result<fmi2Status, String>,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    let comp = c as *mut Component;
    // SAFETY: a non-NULL component was returned by fmi2Instantiate and not yet freed (the
    // FMI contract); the magic number catches most violations of that contract.
    let comp = unsafe { &mut *comp };
    if comp.magic != INSTANCE_MAGIC {
        return fmi2Error;
    }
    if comp.fatal {
        comp.inst.logger().log(
            fmi2Fatal,
            Category::Error,
            &format!("{api}: the instance is in the fatal state after an internal error"),
        );
        return fmi2Error;
    }
    let inst = &mut *comp.inst;
    if inst.logger().enabled(Category::All) {
        inst.logger().log(fmi2OK, Category::All, api);
    }
    let status = run_guarded(comp, api, f);
    let _ = catch_unwind(AssertUnwindSafe(|| comp.inst.logger().trace(api, status)));
    status
}

fn run_guarded(
    comp: &mut Component,
    api: &str,
    f: impl FnOnce(&mut dyn FmuInstance) -> Result<fmi2Status, String>,
) -> fmi2Status {
    let inst = &mut *comp.inst;
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(Ok(s)) => s,
        Ok(Err(msg)) => {
            let inst = &mut *comp.inst;
            inst.logger().log(fmi2Error, Category::Error, &msg);
            inst.set_error();
            fmi2Error
        }
        Err(p) => {
            comp.fatal = true;
            let msg = format!("{api}: internal error (panic): {}", panic_text(&*p));
            // The logger itself may be what panicked; never let that escape.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                comp.inst.logger().log(fmi2Fatal, Category::Error, &msg)
            }));
            fmi2Fatal
        }
    }
}

/// Like [`guard`] for functions that need no instance.
fn guard_free<T>(fallback: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

fn ok(r: Result<(), String>) -> Result<fmi2Status, String> {
    r.map(|_| fmi2OK)
}

/// Borrows a C array of `n` elements; `n = 0` allows NULL.
///
/// # Safety
/// `p` must point to `n` valid elements when `n > 0`.
pub(super) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: the caller guarantees `n` valid elements at `p`.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// # Safety
/// `p` must point to `n` writable elements when `n > 0`.
pub(super) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    // SAFETY: the caller guarantees `n` writable elements at `p`.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// # Safety
/// `s` must be NULL or a NUL-terminated string.
unsafe fn string(s: fmi2String) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: the caller guarantees a NUL-terminated string.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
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
            .and_then(super::resources::folder_from_uri);
        let logger = Logger::new(callbacks, name.as_deref().unwrap_or(""), loggingOn != 0);
        let fail = |msg: String| {
            logger.log(fmi2Error, Category::Error, &msg);
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return fail("fmi2Instantiate: instanceName must be a non-empty string".into());
        };
        let interface = if fmuType == fmi2CoSimulation {
            Interface::CoSimulation
        } else if fmuType == fmi2ModelExchange {
            Interface::ModelExchange
        } else {
            return fail(format!(
                "fmi2Instantiate: '{name}': fmuType = {fmuType} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            ));
        };
        let guid = guid.unwrap_or_default();
        match registry::instantiate(&guid, logger, resources, interface) {
            Ok(mut inst)
                if interface == Interface::ModelExchange && !inst.supports_model_exchange() =>
            {
                inst.logger().log(
                    fmi2Error,
                    Category::Error,
                    &format!(
                        "fmi2Instantiate: '{name}': this model has no Model Exchange interface"
                    ),
                );
                std::ptr::null_mut()
            }
            Ok(mut inst) => {
                inst.logger().trace("fmi2Instantiate", fmi2OK);
                Box::into_raw(Box::new(Component {
                    magic: INSTANCE_MAGIC,
                    fatal: false,
                    inst,
                })) as fmi2Component
            }
            Err(logger) => {
                logger.log(
                    fmi2Error,
                    Category::Error,
                    &format!("fmi2Instantiate: '{name}': unknown GUID {guid}"),
                );
                std::ptr::null_mut()
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    guard_free((), || {
        if c.is_null() {
            return;
        }
        let comp = c as *mut Component;
        // SAFETY: `c` came from fmi2Instantiate (checked by the magic number) and is freed once:
        // the magic is cleared before the box is dropped.
        unsafe {
            if (*comp).magic != INSTANCE_MAGIC {
                return;
            }
            (*comp).inst.logger().trace("fmi2FreeInstance", fmi2OK);
            (*comp).magic = 0;
            drop(Box::from_raw(comp));
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard(c, "fmi2SetDebugLogging", |inst| {
        // SAFETY: `categories` holds `nCategories` strings (FMI contract), read one by one.
        let cats = unsafe { In::new(categories, nCategories, "categories")? };
        // SAFETY: each element is NULL or a NUL-terminated string (FMI contract).
        let names = cats
            .iter()
            .map(|s| unsafe { string(s) }.unwrap_or_default());
        inst.logger()
            .set(loggingOn != 0, names)
            .map_err(|e| format!("fmi2SetDebugLogging: {e}"))?;
        Ok(fmi2OK)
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

fn state_ref<'a>(s: fmi2FMUstate, guid: &str) -> Result<&'a mut SavedState, String> {
    if s.is_null() {
        return Err("FMU state is NULL".into());
    }
    // SAFETY: a non-NULL state was created by fmi2GetFMUstate or fmi2DeSerializeFMUstate
    // (FMI contract); the magic number catches most violations.
    let st = unsafe { &mut *(s as *mut SavedState) };
    if st.magic != STATE_MAGIC {
        return Err("FMU state pointer is not a gearfmu state (or was freed)".into());
    }
    if st.guid != guid {
        return Err(format!("FMU state belongs to model {} not {guid}", st.guid));
    }
    Ok(st)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2GetFMUstate", |inst| {
        if FMUstate.is_null() {
            return Err("fmi2GetFMUstate: FMUstate is NULL".into());
        }
        let bytes = inst.save_state();
        let guid = inst.guid();
        // SAFETY: FMUstate points to a writable fmi2FMUstate (checked non-NULL above).
        let slot = unsafe { &mut *FMUstate };
        if !slot.is_null() {
            let st = state_ref(*slot, guid).map_err(|e| format!("fmi2GetFMUstate: {e}"))?;
            st.bytes = bytes;
        } else {
            *slot = Box::into_raw(Box::new(SavedState {
                magic: STATE_MAGIC,
                guid,
                bytes,
            })) as fmi2FMUstate;
        }
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    guard(c, "fmi2SetFMUstate", |inst| {
        let st = state_ref(FMUstate, inst.guid()).map_err(|e| format!("fmi2SetFMUstate: {e}"))?;
        let bytes = st.bytes.clone();
        ok(inst.restore_state(&bytes))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2FreeFMUstate", |inst| {
        if FMUstate.is_null() {
            return Ok(fmi2OK);
        }
        // SAFETY: FMUstate points to a writable fmi2FMUstate (checked non-NULL above).
        let slot = unsafe { &mut *FMUstate };
        if slot.is_null() {
            return Ok(fmi2OK);
        }
        let st = state_ref(*slot, inst.guid()).map_err(|e| format!("fmi2FreeFMUstate: {e}"))?;
        st.magic = 0;
        // SAFETY: the state was created with Box::into_raw and is freed once (magic cleared).
        drop(unsafe { Box::from_raw(st as *mut SavedState) });
        *slot = std::ptr::null_mut();
        Ok(fmi2OK)
    })
}

/// The serialized form of a state (see [`STATE_FORMAT`]).
fn serialized(st: &SavedState) -> Vec<u8> {
    let len = STATE_HEAD + st.guid.len() + st.bytes.len() + 4;
    let mut out = Vec::with_capacity(len);
    out.extend_from_slice(&STATE_MAGIC.to_le_bytes());
    out.extend_from_slice(&STATE_FORMAT.to_le_bytes());
    out.extend_from_slice(&(len as u64).to_le_bytes());
    out.extend_from_slice(&(st.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(st.guid.as_bytes());
    out.extend_from_slice(&st.bytes);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// The body of a serialized state of the model with `guid`, after checking its header, its
/// exact length and its CRC-32. The body itself is then parsed and checked by the instance.
fn serialized_body<'a>(data: &'a [u8], guid: &str) -> Result<&'a [u8], String> {
    let head = STATE_HEAD + guid.len();
    let not_ours =
        || format!("the data is not a serialized state of this model (format {STATE_FORMAT})");
    if data.len() < head + 4
        || data[0..8] != STATE_MAGIC.to_le_bytes()
        || data[8..12] != STATE_FORMAT.to_le_bytes()
        || data[20..24] != (guid.len() as u32).to_le_bytes()
        || &data[24..head] != guid.as_bytes()
    {
        return Err(not_ours());
    }
    let declared = u64::from_le_bytes(data[12..20].try_into().expect("8 bytes"));
    if declared != data.len() as u64 {
        return Err(format!(
            "the serialized state is corrupt: {} bytes, but its header says {declared}",
            data.len()
        ));
    }
    let (signed, crc) = data.split_at(data.len() - 4);
    if crc32fast::hash(signed).to_le_bytes() != crc {
        return Err("the serialized state is corrupt (CRC-32 mismatch)".into());
    }
    Ok(&signed[head..])
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard(c, "fmi2SerializedFMUstateSize", |inst| {
        let st = state_ref(FMUstate, inst.guid())
            .map_err(|e| format!("fmi2SerializedFMUstateSize: {e}"))?;
        if size.is_null() {
            return Err("fmi2SerializedFMUstateSize: size is NULL".into());
        }
        // SAFETY: `size` is a non-NULL writable size_t.
        unsafe { *size = serialized(st).len() };
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard(c, "fmi2SerializeFMUstate", |inst| {
        let st =
            state_ref(FMUstate, inst.guid()).map_err(|e| format!("fmi2SerializeFMUstate: {e}"))?;
        let data = serialized(st);
        if size < data.len() {
            return Err(format!(
                "fmi2SerializeFMUstate: buffer of {size} bytes is smaller than the {} needed",
                data.len()
            ));
        }
        // SAFETY: the buffer holds `size` >= data.len() bytes (FMI contract).
        let out = unsafe { slice_mut(serializedState as *mut u8, data.len(), "serializedState")? };
        out.copy_from_slice(&data);
        Ok(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    guard(c, "fmi2DeSerializeFMUstate", |inst| {
        let api = "fmi2DeSerializeFMUstate";
        // SAFETY: the buffer holds `size` bytes (FMI contract).
        let data = unsafe { slice(serializedState as *const u8, size, "serializedState")? };
        if FMUstate.is_null() {
            return Err(format!("{api}: FMUstate is NULL"));
        }
        let guid = inst.guid();
        let body = serialized_body(data, guid).map_err(|e| format!("{api}: {e}"))?;
        inst.check_state(body).map_err(|e| format!("{api}: {e}"))?;
        let st = Box::new(SavedState {
            magic: STATE_MAGIC,
            guid,
            bytes: body.to_vec(),
        });
        // SAFETY: FMUstate points to a writable fmi2FMUstate (checked non-NULL above). Its old
        // value is not read: the standard does not require the master to initialise it.
        unsafe { FMUstate.write(Box::into_raw(st) as fmi2FMUstate) };
        Ok(fmi2OK)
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
        let (status, note) = inst.do_step(currentCommunicationPoint, communicationStepSize)?;
        if let Some(msg) = note {
            inst.logger().log(status, Category::Warning, &msg);
        }
        Ok(status)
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
