//! Interprets bytes as a sequence of FMI 2.0 calls with arguments on the models of the
//! registry, through the exported `fmi2*` functions themselves: the fuzz target
//! (`tests/fuzz/fuzz_targets/fmi_calls.rs`, `cargo fuzz`) and the regression test
//! (`tests/fuzz_regressions.rs`) share it.
//!
//! Each instantiation draws the interface (bit 3 of its flags byte; bit 0 is loggingOn; the
//! kept inputs of `tests/fuzz/regressions`, all Co-Simulation, have bit 3 clear): a
//! Model Exchange instance takes the Model Exchange functions where a Co-Simulation one
//! steps (`fmi2SetTime`, `fmi2SetContinuousStates` near the current states or anywhere, the
//! event functions, `fmi2GetDerivatives`, `fmi2GetEventIndicators`, the states, nominals and
//! directional derivatives, with right and wrong lengths); a value returned with `fmi2OK` by
//! any of them must be finite.
//!
//! Each call must return a valid status (0..=4); an `fmi2Fatal` (a caught panic) and a
//! non-finite value returned by `fmi2GetReal` with `fmi2OK` are findings too, so `run`
//! panics on them and the fuzzer records the input. Values set are drawn mostly from each
//! variable's own table row (start, min, max: what the modelDescription declares). Memory safety,
//! aborts and hangs are found by the fuzzer itself (sanitizer, crash, `-timeout`).
#![allow(dead_code)]
use gearfmu::fmi2::exports::*;
use gearfmu::fmi2::exports_me::*;
use gearfmu::fmi2::types::*;
use gearfmu::fmu::registry::MODELS;
use std::ffi::CString;

#[path = "fuzz_bytes.rs"]
mod fuzz_bytes;
use fuzz_bytes::*;

fn check(status: fmi2Status, what: &str) -> fmi2Status {
    if std::env::var_os("GEARFMU_SCRIPT_TRACE").is_some() {
        eprintln!("{what} -> {status}");
    }
    assert!(
        status <= fmi2Fatal,
        "{what} returned the invalid status {status}"
    );
    assert_ne!(
        status, fmi2Fatal,
        "{what} returned fmi2Fatal (an internal error)"
    );
    status
}

/// Environment variable restricting the instances to one model by name (`scripts/fuzz
/// SECONDS MODEL` fuzzes one FMU at a time).
pub const ONLY_MODEL_ENV: &str = "GEARFMU_FUZZ_MODEL";

fn only_model() -> Option<usize> {
    static ONLY: std::sync::OnceLock<Option<usize>> = std::sync::OnceLock::new();
    *ONLY.get_or_init(|| model_index(&std::env::var(ONLY_MODEL_ENV).ok()?))
}

/// The index of the model called `name`; panics if there is none.
pub fn model_index(name: &str) -> Option<usize> {
    Some(
        MODELS
            .iter()
            .position(|m| m.name == name)
            .unwrap_or_else(|| panic!("{name}: no such model")),
    )
}

struct Slot {
    c: fmi2Component,
    model: usize,
    time: f64,
    states: Vec<fmi2FMUstate>,
    /// Instantiated for Model Exchange.
    me: bool,
}

/// `(nx, nz)` of each model: the `<Derivatives>` of its modelDescription and its
/// numberOfEventIndicators.
fn me_sizes(model: usize) -> (usize, usize) {
    static SIZES: std::sync::OnceLock<Vec<(usize, usize)>> = std::sync::OnceLock::new();
    SIZES.get_or_init(|| {
        gearfmu::fmi2::model_description::all()
            .into_iter()
            .map(|(_, xml)| {
                let nz = xml
                    .split_once("numberOfEventIndicators=\"")
                    .and_then(|(_, r)| r.split('"').next()?.parse().ok())
                    .unwrap_or(0);
                let nx = xml
                    .split_once("<Derivatives>")
                    .and_then(|(_, r)| r.split_once("</Derivatives>"))
                    .map_or(0, |(d, _)| d.matches("<Unknown").count());
                (nx, nz)
            })
            .collect()
    })[model]
}

fn check_finite(st: fmi2Status, v: &[f64], what: &str) {
    assert!(
        st != fmi2OK || v.iter().all(|x| x.is_finite()),
        "{what} returned {v:?} with fmi2OK"
    );
}

/// The Model Exchange calls of op `op` (8, 9, 13 or 14, the Co-Simulation ones' places).
fn me_op(op: u8, b: &mut Bytes, s: &mut Slot) {
    let c = s.c;
    let (nx, nz) = me_sizes(s.model);
    let n_vars = (MODELS[s.model].variables)().len() as u32;
    // SAFETY (every block below): `c` is a live instance; every array passed holds at least
    // the number of elements passed with it.
    match op {
        8 => {
            let t = match b.u8() % 8 {
                0 => b.f64(),
                k => s.time + 10f64.powi(-(k as i32) - 2),
            };
            if check(unsafe { fmi2SetTime(c, t) }, &format!("fmi2SetTime({t})")) == fmi2OK {
                s.time = t;
            }
        }
        9 => {
            // Near the current states, or anywhere.
            let mut x = vec![0.0; nx.max(1) + 1];
            if b.u8() & 1 == 1 {
                unsafe { fmi2GetContinuousStates(c, x.as_mut_ptr(), nx) };
            }
            for v in x.iter_mut() {
                *v = match b.u8() % 4 {
                    0 => *v,
                    1 => *v * (1.0 + 1e-9 * (b.u8() as f64 - 128.0)),
                    2 => *v + 1e-6 * b.f64(),
                    _ => b.f64(),
                };
            }
            let n = b.len(nx);
            check(
                unsafe { fmi2SetContinuousStates(c, x.as_ptr(), n) },
                &format!("fmi2SetContinuousStates({:?}, {n})", &x[..n.min(x.len())]),
            );
        }
        13 => {
            let which = b.u8() % 6;
            let st = match which {
                0 => unsafe { fmi2Reset(c) },
                1 => unsafe { fmi2Terminate(c) },
                2 => unsafe { fmi2EnterEventMode(c) },
                3 => {
                    let mut e = fmi2EventInfo {
                        newDiscreteStatesNeeded: 0,
                        terminateSimulation: 0,
                        nominalsOfContinuousStatesChanged: 0,
                        valuesOfContinuousStatesChanged: 0,
                        nextEventTimeDefined: 0,
                        nextEventTime: 0.0,
                    };
                    let st = unsafe { fmi2NewDiscreteStates(c, &mut e) };
                    assert!(
                        st != fmi2OK || e.nextEventTimeDefined == 0 || e.nextEventTime.is_finite(),
                        "fmi2NewDiscreteStates: nextEventTime {} with fmi2OK",
                        e.nextEventTime
                    );
                    st
                }
                4 => unsafe { fmi2EnterContinuousTimeMode(c) },
                _ => {
                    let (mut enter, mut term) = (0, 0);
                    unsafe { fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut term) }
                }
            };
            if check(st, "Model Exchange event function") == fmi2OK && which == 0 {
                s.time = 0.0;
            }
        }
        _ => {
            let which = b.u8() % 5;
            if which == 4 {
                // A directional derivative: unknowns and knowns among the states, their
                // derivatives and any variable; seeds of any value.
                let pick = |b: &mut Bytes| match b.u8() % 4 {
                    0 => n_vars + (b.u8() as u32 % nx.max(1) as u32),
                    1 => n_vars + nx as u32 + (b.u8() as u32 % nx.max(1) as u32),
                    2 => b.u8() as u32 % n_vars,
                    _ => b.u32(),
                };
                let nu = 1 + b.u8() as usize % 3;
                let nk = 1 + b.u8() as usize % 3;
                let u: Vec<u32> = (0..nu).map(|_| pick(b)).collect();
                let k: Vec<u32> = (0..nk).map(|_| pick(b)).collect();
                let dv: Vec<f64> = (0..nk).map(|_| b.f64()).collect();
                let mut out = vec![0.0; nu];
                let st = unsafe {
                    fmi2GetDirectionalDerivative(
                        c,
                        u.as_ptr(),
                        nu,
                        k.as_ptr(),
                        nk,
                        dv.as_ptr(),
                        out.as_mut_ptr(),
                    )
                };
                check(
                    st,
                    &format!("fmi2GetDirectionalDerivative({u:?}, {k:?}, {dv:?})"),
                );
                check_finite(st, &out, "fmi2GetDirectionalDerivative");
                return;
            }
            let want = if which == 1 { nz } else { nx };
            let n = b.len(want);
            let mut v = vec![0.0; n.max(1)];
            let (st, name) = unsafe {
                match which {
                    0 => (
                        fmi2GetDerivatives(c, v.as_mut_ptr(), n),
                        "fmi2GetDerivatives",
                    ),
                    1 => (
                        fmi2GetEventIndicators(c, v.as_mut_ptr(), n),
                        "fmi2GetEventIndicators",
                    ),
                    2 => (
                        fmi2GetContinuousStates(c, v.as_mut_ptr(), n),
                        "fmi2GetContinuousStates",
                    ),
                    _ => (
                        fmi2GetNominalsOfContinuousStates(c, v.as_mut_ptr(), n),
                        "fmi2GetNominalsOfContinuousStates",
                    ),
                }
            };
            check(st, name);
            check_finite(st, &v[..n], name);
        }
    }
}

/// Runs the calls encoded in `data` (on the models [`ONLY_MODEL_ENV`] names, or any).
/// Panics on an invalid status or an `fmi2Fatal`.
pub fn run(data: &[u8]) {
    run_on(data, only_model())
}

/// Runs the calls encoded in `data`, every instance of model `only` if given (the index of
/// [`model_index`]), else of the model each instantiation picks.
pub fn run_on(data: &[u8], only: Option<usize>) {
    let mut b = Bytes { data, pos: 0 };
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let mut slots: Vec<Slot> = Vec::new();
    let mut ops = 0;
    while !b.done() && ops < 200 {
        ops += 1;
        let op = b.u8() % 16;
        if op == 0 || slots.is_empty() {
            if slots.len() < 3 {
                let pick = b.u8() as usize;
                let model = only.unwrap_or(pick % MODELS.len());
                let guid = CString::new(MODELS[model].guid).unwrap();
                // Bit 0: loggingOn; bit 3: Model Exchange.
                let flags = b.u8();
                let me = flags & 8 != 0;
                let kind = if me {
                    fmi2ModelExchange
                } else {
                    fmi2CoSimulation
                };
                // SAFETY: valid strings and callbacks that outlive the call.
                let c = unsafe {
                    fmi2Instantiate(
                        c"fuzz".as_ptr(),
                        kind,
                        guid.as_ptr(),
                        std::ptr::null(),
                        &callbacks,
                        0,
                        (flags & 1) as fmi2Boolean,
                    )
                };
                if std::env::var_os("GEARFMU_SCRIPT_TRACE").is_some() {
                    eprintln!("fmi2Instantiate({}, me = {me})", MODELS[model].name);
                }
                // A model without a Model Exchange form refuses that interface.
                assert!(!c.is_null() || me, "instantiate");
                if !c.is_null() {
                    slots.push(Slot {
                        c,
                        model,
                        time: 0.0,
                        states: Vec::new(),
                        me,
                    });
                }
            }
            continue;
        }
        let k = b.u8() as usize % slots.len();
        let n_vars = (MODELS[slots[k].model].variables)().len() as u32;
        let s = &mut slots[k];
        let c = s.c;
        if s.me && matches!(op, 8 | 9 | 13 | 14) {
            me_op(op, &mut b, s);
            continue;
        }
        // A value reference: mostly valid, sometimes not.
        let vr = |b: &mut Bytes| {
            if b.u8() < 240 {
                b.u8() as u32 % n_vars
            } else {
                b.u32()
            }
        };
        // SAFETY (every block below): `c` is a live instance; every array passed holds the
        // number of elements passed with it.
        match op {
            1 => {
                let (tol, start, stop) = (b.f64(), b.f64(), b.f64());
                let st = unsafe {
                    fmi2SetupExperiment(
                        c,
                        (b.u8() & 1) as i32,
                        tol,
                        start,
                        (b.u8() & 1) as i32,
                        stop,
                    )
                };
                if check(st, "fmi2SetupExperiment") == fmi2OK {
                    s.time = start;
                }
            }
            2 => {
                check(unsafe { fmi2EnterInitializationMode(c) }, "enter");
            }
            3 => {
                check(unsafe { fmi2ExitInitializationMode(c) }, "exit");
            }
            4 if b.u8() < 192 => {
                // One variable set through the setter of its kind, to a value drawn from its
                // table row (the modelDescription's start, min, max).
                let vars = (MODELS[s.model].variables)();
                let v = &vars[b.row(vars.len())];
                let x = b.value_for(v);
                let r = [v.vr];
                use gearfmu::models::Kind;
                let st = unsafe {
                    match v.kind {
                        Kind::Real => fmi2SetReal(c, r.as_ptr(), 1, [x].as_ptr()),
                        Kind::Integer => fmi2SetInteger(c, r.as_ptr(), 1, [x as i32].as_ptr()),
                        Kind::Boolean => {
                            fmi2SetBoolean(c, r.as_ptr(), 1, [(x != 0.0) as i32].as_ptr())
                        }
                        Kind::String => {
                            let text = CString::new(format!("{x}.csv")).unwrap();
                            fmi2SetString(c, r.as_ptr(), 1, [text.as_ptr()].as_ptr())
                        }
                    }
                };
                check(st, &format!("set '{}' = {x:e}", v.name));
            }
            4..=6 => {
                let n = 1 + b.u8() as usize % 4;
                let refs: Vec<u32> = (0..n).map(|_| vr(&mut b)).collect();
                let vals: Vec<f64> = (0..n).map(|_| b.f64()).collect();
                let st = unsafe {
                    match op {
                        4 => fmi2SetReal(c, refs.as_ptr(), n, vals.as_ptr()),
                        5 => {
                            let iv: Vec<i32> = vals.iter().map(|&x| x as i32).collect();
                            fmi2SetInteger(c, refs.as_ptr(), n, iv.as_ptr())
                        }
                        _ => {
                            let bv: Vec<i32> = vals.iter().map(|&x| (x != 0.0) as i32).collect();
                            fmi2SetBoolean(c, refs.as_ptr(), n, bv.as_ptr())
                        }
                    }
                };
                check(st, &format!("set {refs:?} = {vals:?}"));
            }
            7 => {
                let n = 1 + b.u8() as usize % 4;
                let refs: Vec<u32> = (0..n).map(|_| vr(&mut b)).collect();
                let mut r = vec![0.0; n];
                let mut i = vec![0; n];
                unsafe {
                    let st = check(fmi2GetReal(c, refs.as_ptr(), n, r.as_mut_ptr()), "getReal");
                    // fmi2GetReal never returns a non-finite value with fmi2OK.
                    assert!(
                        st != fmi2OK || r.iter().all(|x| x.is_finite()),
                        "getReal {refs:?} returned {r:?} with fmi2OK"
                    );
                    check(
                        fmi2GetInteger(c, refs.as_ptr(), n, i.as_mut_ptr()),
                        "getInteger",
                    );
                    check(
                        fmi2GetBoolean(c, refs.as_ptr(), n, i.as_mut_ptr()),
                        "getBoolean",
                    );
                }
            }
            8 | 9 => {
                let t = if b.u8() < 230 { s.time } else { b.f64() };
                let h = b.step();
                let t0 = std::time::Instant::now();
                let st = unsafe { fmi2DoStep(c, t, h, 0) };
                check(st, &format!("fmi2DoStep({t}, {h}) in {:?}", t0.elapsed()));
                let mut now = 0.0;
                unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut now) };
                if st == fmi2OK || st == fmi2Discard {
                    s.time = now;
                }
            }
            10 => {
                let mut st: fmi2FMUstate = std::ptr::null_mut();
                if check(unsafe { fmi2GetFMUstate(c, &mut st) }, "get state") == fmi2OK {
                    s.states.push(st);
                }
            }
            11 => {
                if let Some(&st) = s.states.get(b.u8() as usize % s.states.len().max(1)) {
                    // (fmi2GetRealStatus is a Co-Simulation status: Model Exchange refuses it.)
                    if check(unsafe { fmi2SetFMUstate(c, st) }, "set state") == fmi2OK && !s.me {
                        unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut s.time) };
                    }
                }
            }
            12 => {
                // Serialize, corrupt (flip, overwrite, truncate or extend), deserialize, restore.
                let Some(&st) = s.states.first() else {
                    continue;
                };
                let mut size = 0usize;
                if check(
                    unsafe { fmi2SerializedFMUstateSize(c, st, &mut size) },
                    "size",
                ) != fmi2OK
                {
                    continue;
                }
                let mut buf = vec![0u8; size];
                unsafe { fmi2SerializeFMUstate(c, st, buf.as_mut_ptr() as *mut fmi2Byte, size) };
                for _ in 0..(b.u8() % 4) {
                    if buf.is_empty() {
                        break;
                    }
                    let at = b.u32() as usize % buf.len();
                    match b.u8() % 4 {
                        0 => buf[at] ^= 1 << (b.u8() % 8),
                        1 => buf[at] = b.u8(),
                        2 => buf.truncate(at),
                        _ => buf.push(b.u8()),
                    }
                }
                if b.u8() & 1 == 1 && buf.len() > 4 {
                    // Forge: recompute the CRC so the body's own checks are what stands.
                    let n = buf.len() - 4;
                    let crc = crc32fast::hash(&buf[..n]);
                    buf[n..].copy_from_slice(&crc.to_le_bytes());
                }
                let mut out: fmi2FMUstate = 1 as fmi2FMUstate; // garbage: must not be read
                let r = unsafe {
                    fmi2DeSerializeFMUstate(c, buf.as_ptr() as *const fmi2Byte, buf.len(), &mut out)
                };
                if check(r, "deserialize") == fmi2OK {
                    // (fmi2GetRealStatus is a Co-Simulation status: Model Exchange refuses it.)
                    if check(unsafe { fmi2SetFMUstate(c, out) }, "restore") == fmi2OK && !s.me {
                        unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut s.time) };
                    }
                    s.states.push(out);
                }
            }
            13 => {
                let st = match b.u8() % 3 {
                    0 => unsafe { fmi2Reset(c) },
                    1 => unsafe { fmi2Terminate(c) },
                    _ => {
                        let mut v = 0.0;
                        let mut i = 0;
                        unsafe {
                            check(fmi2GetRealStatus(c, b.u8() as u32 % 5, &mut v), "status");
                            check(fmi2GetBooleanStatus(c, b.u8() as u32 % 5, &mut i), "status");
                            fmi2CancelStep(c)
                        }
                    }
                };
                if check(st, "reset/terminate") == fmi2OK {
                    s.time = 0.0;
                }
            }
            14 => {
                let r = [vr(&mut b)];
                let o = [b.u8() as i32 % 4 - 1];
                let v = [b.f64()];
                let mut out = [0.0];
                unsafe {
                    check(
                        fmi2SetRealInputDerivatives(c, r.as_ptr(), 1, o.as_ptr(), v.as_ptr()),
                        "der",
                    );
                    check(
                        fmi2GetRealOutputDerivatives(
                            c,
                            r.as_ptr(),
                            1,
                            o.as_ptr(),
                            out.as_mut_ptr(),
                        ),
                        "der",
                    );
                }
            }
            _ => {
                let cats = [c"logEvents".as_ptr(), c"logAll".as_ptr(), c"nope".as_ptr()];
                let n = b.u8() as usize % 4;
                check(
                    unsafe { fmi2SetDebugLogging(c, 1, n, cats.as_ptr()) },
                    "logging",
                );
            }
        }
    }
    for s in slots {
        for mut st in s.states {
            // SAFETY: states of this live instance, freed once.
            unsafe { fmi2FreeFMUstate(s.c, &mut st) };
        }
        // SAFETY: a live instance, freed once.
        unsafe { fmi2FreeInstance(s.c) };
    }
}
