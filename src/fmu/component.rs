//! What an instance pointer of either FMI standard points to ([`Component`]), the guard every
//! exported function runs under, and the FMU-state objects (get, set, free, serialize) — the
//! C-boundary logic both FMI layers share.
//!
//! Every call is guarded ([`guard`]): a panic becomes Fatal with a logged message and the
//! instance refuses further calls; an `Err` is logged and puts the instance into the error
//! state. Pointers from the master are checked for NULL; an instance pointer carries the magic
//! number of its standard, so a freed, foreign or other-standard pointer is refused.
use super::instance::{FmuInstance, Interface};
use super::logger::{Category, Logger};
use super::names::Names;
use super::registry;
use super::status::*;
use std::ffi::{c_void, CStr};
use std::os::raw::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

const STATE_MAGIC: u64 = 0x6765_6172_7374_6174; // "gearstat"
/// Serialized FMU state, little endian: magic (8 bytes), format version (4), total length in
/// bytes (8), GUID length (4), GUID, body (postcard), CRC-32 (4) of everything before it.
const STATE_FORMAT: u32 = 2;
/// Bytes before the GUID.
const STATE_HEAD: usize = 24;

/// What the instance pointer points to: the instance and what its FMI layer keeps beside it
/// (`X`: nothing for FMI 2.0, the callbacks and step options for FMI 3.0). `repr(C)`: the
/// magic number is the first 8 bytes of every layer's component, so a pointer of the other
/// layer is told apart by reading those bytes only.
#[repr(C)]
pub struct Component<X> {
    magic: u64,
    fatal: bool,
    pub inst: Box<dyn FmuInstance>,
    pub ext: X,
}

/// What an FMU state pointer points to.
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

/// The component behind `c`, if `c` is a live instance of the layer with `magic`.
///
/// # Safety
/// `c` must be NULL, or a pointer returned by that layer's instantiate function and not yet
/// freed (the FMI contract; the magic number catches most violations).
unsafe fn component<'a, X>(c: *mut c_void, magic: u64) -> Option<&'a mut Component<X>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: by the caller's contract `c` points to a live component of one of the layers
    // (or foreign memory of at least 8 bytes, which the magic check is there to catch): the
    // first 8 bytes are its magic number.
    if unsafe { (c as *const u64).read_unaligned() } != magic {
        return None;
    }
    // SAFETY: the magic number says `c` is a Component<X> of this layer.
    Some(unsafe { &mut *(c as *mut Component<X>) })
}

/// Runs `f` on the instance behind `c`: NULL or foreign pointers give Error, an `Err` is logged
/// and gives Error (error state), a panic gives Fatal.
///
/// # Safety
/// As [`component`].
pub unsafe fn guard<X>(
    c: *mut c_void,
    magic: u64,
    api: &str,
    f: impl FnOnce(&mut dyn FmuInstance, &mut X) -> Result<Status, String>,
) -> Status {
    // SAFETY: forwarded contract.
    let Some(comp) = (unsafe { component::<X>(c, magic) }) else {
        return ERROR;
    };
    if comp.fatal {
        comp.inst.logger().log(
            FATAL,
            Category::Error,
            &format!("{api}: the instance is in the fatal state after an internal error"),
        );
        return ERROR;
    }
    if comp.inst.logger().enabled(Category::All) {
        comp.inst.logger().log(OK, Category::All, api);
    }
    let status = run_guarded(comp, api, f);
    let _ = catch_unwind(AssertUnwindSafe(|| comp.inst.logger().trace(api, status)));
    status
}

fn run_guarded<X>(
    comp: &mut Component<X>,
    api: &str,
    f: impl FnOnce(&mut dyn FmuInstance, &mut X) -> Result<Status, String>,
) -> Status {
    let (inst, ext) = (&mut *comp.inst, &mut comp.ext);
    match catch_unwind(AssertUnwindSafe(|| f(inst, ext))) {
        Ok(Ok(s)) => s,
        Ok(Err(msg)) => {
            let inst = &mut *comp.inst;
            inst.logger().log(ERROR, Category::Error, &msg);
            inst.set_error();
            ERROR
        }
        Err(p) => {
            comp.fatal = true;
            let msg = format!("{api}: internal error (panic): {}", panic_text(&*p));
            // The logger itself may be what panicked; never let that escape.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                comp.inst.logger().log(FATAL, Category::Error, &msg)
            }));
            FATAL
        }
    }
}

/// Like [`guard`] for functions that need no instance.
pub fn guard_free<T>(fallback: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

/// OK for `Ok`.
pub fn ok(r: Result<(), String>) -> Result<Status, String> {
    r.map(|_| OK)
}

/// Borrows a C array of `n` elements; `n = 0` allows NULL.
///
/// # Safety
/// `p` must point to `n` valid elements when `n > 0`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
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
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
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
pub unsafe fn string(s: *const c_char) -> Option<String> {
    if s.is_null() {
        return None;
    }
    // SAFETY: the caller guarantees a NUL-terminated string.
    Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
}

/// What an instantiate function was asked for.
pub struct Request<'a> {
    pub name: Option<String>,
    pub guid: Option<String>,
    pub resources: Option<std::path::PathBuf>,
    pub interface: Interface,
    pub names: &'static Names,
    pub magic: u64,
    pub logger: Logger,
    /// Why the interface cannot be served, decided by the layer from its arguments.
    pub refused: Option<&'a str>,
}

/// A new instance for `req`, or NULL with the reason logged.
pub fn instantiate<X>(req: Request<'_>, ext: X) -> *mut c_void {
    let api = req.names.instantiate;
    let logger = req.logger;
    let fail = |logger: &Logger, msg: String| {
        logger.log(ERROR, Category::Error, &msg);
        std::ptr::null_mut()
    };
    let Some(name) = req.name.filter(|n| !n.is_empty()) else {
        return fail(
            &logger,
            format!("{api}: instanceName must be a non-empty string"),
        );
    };
    if let Some(why) = req.refused {
        return fail(&logger, format!("{api}: '{name}': {why}"));
    }
    let guid = req.guid.unwrap_or_default();
    match registry::instantiate(&guid, logger, req.resources, req.interface, req.names) {
        Ok(mut inst)
            if req.interface == Interface::ModelExchange && !inst.supports_model_exchange() =>
        {
            let msg = format!("{api}: '{name}': this model has no Model Exchange interface");
            fail(inst.logger(), msg)
        }
        Ok(mut inst) => {
            inst.logger().trace(api, OK);
            Box::into_raw(Box::new(Component {
                magic: req.magic,
                fatal: false,
                inst,
                ext,
            })) as *mut c_void
        }
        Err(logger) => fail(&logger, format!("{api}: '{name}': unknown GUID {guid}")),
    }
}

/// Frees the instance behind `c` (nothing for NULL or a foreign pointer).
///
/// # Safety
/// As [`component`].
pub unsafe fn free<X>(c: *mut c_void, magic: u64, api: &str) {
    guard_free((), || {
        // SAFETY: forwarded contract.
        let Some(comp) = (unsafe { component::<X>(c, magic) }) else {
            return;
        };
        comp.inst.logger().trace(api, OK);
        // The magic is cleared before the box is dropped: the pointer is freed once.
        comp.magic = 0;
        // SAFETY: `c` came from `instantiate` as a Box<Component<X>> and is freed once.
        drop(unsafe { Box::from_raw(c as *mut Component<X>) });
    })
}

/// Switches the log categories (`n` names at `categories`).
///
/// # Safety
/// `categories` must hold `n` NULL or NUL-terminated strings when `n > 0`.
pub unsafe fn set_debug_logging(
    inst: &mut dyn FmuInstance,
    on: bool,
    n: usize,
    categories: *const *const c_char,
    api: &str,
) -> Result<Status, String> {
    // SAFETY: `categories` holds `n` strings (FMI contract), read one by one.
    let cats = unsafe { super::carray::In::new(categories, n, "categories")? };
    // SAFETY: each element is NULL or a NUL-terminated string (FMI contract).
    let names = cats
        .iter()
        .map(|s| unsafe { string(s) }.unwrap_or_default());
    inst.logger()
        .set(on, names)
        .map_err(|e| format!("{api}: {e}"))?;
    Ok(OK)
}

fn state_ref<'a>(s: *mut c_void, guid: &str) -> Result<&'a mut SavedState, String> {
    if s.is_null() {
        return Err("FMU state is NULL".into());
    }
    // SAFETY: a non-NULL state was created by `get_state` or `deserialize` (FMI contract);
    // the magic number catches most violations.
    let st = unsafe { &mut *(s as *mut SavedState) };
    if st.magic != STATE_MAGIC {
        return Err("FMU state pointer is not a gearfmu state (or was freed)".into());
    }
    if st.guid != guid {
        return Err(format!("FMU state belongs to model {} not {guid}", st.guid));
    }
    Ok(st)
}

/// Get-FMU-state: a new state in `*slot`, or the state already there overwritten.
///
/// # Safety
/// `slot` must be NULL or point to a writable state pointer.
pub unsafe fn get_state(
    inst: &mut dyn FmuInstance,
    slot: *mut *mut c_void,
    api: &str,
) -> Result<Status, String> {
    if slot.is_null() {
        return Err(format!("{api}: FMUstate is NULL"));
    }
    let bytes = inst.save_state();
    let guid = inst.guid();
    // SAFETY: `slot` is a non-NULL writable state pointer (checked above).
    let slot = unsafe { &mut *slot };
    if !slot.is_null() {
        let st = state_ref(*slot, guid).map_err(|e| format!("{api}: {e}"))?;
        st.bytes = bytes;
    } else {
        *slot = Box::into_raw(Box::new(SavedState {
            magic: STATE_MAGIC,
            guid,
            bytes,
        })) as *mut c_void;
    }
    Ok(OK)
}

/// Set-FMU-state.
pub fn set_state(inst: &mut dyn FmuInstance, s: *mut c_void, api: &str) -> Result<Status, String> {
    let st = state_ref(s, inst.guid()).map_err(|e| format!("{api}: {e}"))?;
    let bytes = st.bytes.clone();
    ok(inst.restore_state(&bytes))
}

/// Free-FMU-state: frees `*slot` and sets it to NULL (nothing for NULL).
///
/// # Safety
/// `slot` must be NULL or point to a writable state pointer.
pub unsafe fn free_state(
    inst: &mut dyn FmuInstance,
    slot: *mut *mut c_void,
    api: &str,
) -> Result<Status, String> {
    if slot.is_null() {
        return Ok(OK);
    }
    // SAFETY: `slot` is a non-NULL writable state pointer (checked above).
    let slot = unsafe { &mut *slot };
    if slot.is_null() {
        return Ok(OK);
    }
    let st = state_ref(*slot, inst.guid()).map_err(|e| format!("{api}: {e}"))?;
    st.magic = 0;
    // SAFETY: the state was created with Box::into_raw and is freed once (magic cleared).
    drop(unsafe { Box::from_raw(st as *mut SavedState) });
    *slot = std::ptr::null_mut();
    Ok(OK)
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

/// Serialized-FMU-state-size into `*size`.
///
/// # Safety
/// `size` must be NULL or writable.
pub unsafe fn serialized_size(
    inst: &mut dyn FmuInstance,
    s: *mut c_void,
    size: *mut usize,
    api: &str,
) -> Result<Status, String> {
    let st = state_ref(s, inst.guid()).map_err(|e| format!("{api}: {e}"))?;
    if size.is_null() {
        return Err(format!("{api}: size is NULL"));
    }
    // SAFETY: `size` is a non-NULL writable size_t.
    unsafe { *size = serialized(st).len() };
    Ok(OK)
}

/// Serialize-FMU-state into the master's buffer of `size` bytes.
///
/// # Safety
/// `buffer` must hold `size` writable bytes.
pub unsafe fn serialize(
    inst: &mut dyn FmuInstance,
    s: *mut c_void,
    buffer: *mut u8,
    size: usize,
    api: &str,
) -> Result<Status, String> {
    let st = state_ref(s, inst.guid()).map_err(|e| format!("{api}: {e}"))?;
    let data = serialized(st);
    if size < data.len() {
        return Err(format!(
            "{api}: buffer of {size} bytes is smaller than the {} needed",
            data.len()
        ));
    }
    // SAFETY: the buffer holds `size` >= data.len() bytes (FMI contract).
    let out = unsafe { slice_mut(buffer, data.len(), "serializedState")? };
    out.copy_from_slice(&data);
    Ok(OK)
}

/// De-serialize-FMU-state: a new state in `*slot` from `size` bytes at `data`.
///
/// # Safety
/// `data` must hold `size` readable bytes; `slot` must be NULL or writable.
pub unsafe fn deserialize(
    inst: &mut dyn FmuInstance,
    data: *const u8,
    size: usize,
    slot: *mut *mut c_void,
    api: &str,
) -> Result<Status, String> {
    // SAFETY: the buffer holds `size` bytes (FMI contract).
    let data = unsafe { slice(data, size, "serializedState")? };
    if slot.is_null() {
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
    // SAFETY: `slot` is non-NULL and writable (checked above). Its old value is not read:
    // the standard does not require the master to initialise it.
    unsafe { slot.write(Box::into_raw(st) as *mut c_void) };
    Ok(OK)
}
