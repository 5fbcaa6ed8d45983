//! Interprets bytes as a sequence of FMI 3.0 calls with arguments on the models of the
//! registry, through the exported `fmi3*` functions themselves: the FMI 3.0 counterpart of
//! `fmi_script.rs`, shared by the fuzz target (`tests/fuzz/fuzz_targets/fmi3_calls.rs`,
//! `cargo fuzz`) and the regression test (`tests/fuzz_regressions3.rs`).
//!
//! The bytes are read as `fmi_script.rs` reads them (an op byte, then its arguments; values
//! drawn mostly from each variable's own table row). Each instantiation draws, from its flags
//! byte, the interface (bit 3: Model Exchange) and for Co-Simulation `eventModeUsed` (bit 1),
//! `earlyReturnAllowed` (bit 2) and an intermediate-update callback (bit 4; bit 5: the callback
//! asks to return early), plus loggingOn (bit 0). Calls address the FMI 3.0 variables (scalars
//! and arrays, with the right `nValues` mostly and a wrong one sometimes), step with early
//! return and event mode, run the event functions and the Model Exchange functions, take,
//! restore, serialize, corrupt and deserialize FMU states, and call the functions for what
//! the FMU lacks.
//!
//! Each call must return a valid status (0..=4) and never `fmi3Fatal` (a caught panic); a
//! Float64 returned with `fmi3OK` must be finite; an `fmi3DoStep` returning `fmi3OK` must
//! report a whole step, or an early return only where allowed, with `lastSuccessfulTime` inside
//! the step; `eventHandlingNeeded` only with `eventModeUsed`. `run` panics on a violation and
//! the fuzzer records the input.
#![allow(dead_code)]
use gearfmu::fmi3::exports::*;
use gearfmu::fmi3::exports_me::*;
use gearfmu::fmi3::exports_other::*;
use gearfmu::fmi3::exports_step::*;
use gearfmu::fmi3::types::*;
use gearfmu::fmi3::variables::{table_for, Source, Table, Type3, Var3};
use gearfmu::fmu::registry::MODELS;
use std::ffi::{CStr, CString};

#[path = "fuzz_bytes.rs"]
mod fuzz_bytes;
use fuzz_bytes::*;

impl Bytes<'_> {
    /// A value for the model variable with core value reference `core` ([`Bytes::value_for`]
    /// on its table row); any number for the others (states, indicators, time).
    fn value_of(&mut self, model: usize, core: u32) -> f64 {
        match (MODELS[model].variables)().get(core as usize) {
            Some(v) => self.value_for(v),
            None => self.f64(),
        }
    }
}

fn trace() -> bool {
    static ON: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *ON.get_or_init(|| std::env::var_os("GEARFMU_SCRIPT_TRACE").is_some())
}

fn check(status: fmi3Status, what: &str) -> fmi3Status {
    if trace() {
        eprintln!("{what} -> {status}");
    }
    assert!(
        (0..=4).contains(&status),
        "{what} returned the invalid status {status}"
    );
    assert_ne!(status, 4, "{what} returned fmi3Fatal (an internal error)");
    status
}

fn check_finite(st: fmi3Status, v: &[f64], what: &str) {
    assert!(
        st != fmi3OK || v.iter().all(|x| x.is_finite()),
        "{what} returned {v:?} with fmi3OK"
    );
}

/// Environment variable restricting the instances to one model by name (as for FMI 2.0).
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

/// What the intermediate-update callback gets as its instance environment.
struct CallbackEnv {
    inst: fmi3Instance,
    /// A Float64 FMI 3.0 value reference read inside the callback.
    vr: u32,
    request_early: bool,
    calls: usize,
}

unsafe extern "C" fn intermediate(
    env: fmi3InstanceEnvironment,
    time: fmi3Float64,
    _set_requested: fmi3Boolean,
    get_allowed: fmi3Boolean,
    _step_finished: fmi3Boolean,
    can_return_early: fmi3Boolean,
    early_return_requested: *mut fmi3Boolean,
    _early_return_time: *mut fmi3Float64,
) {
    // SAFETY: `env` is the CallbackEnv of this instance, alive while it lives; the FMU passes
    // writable out-pointers.
    let e = unsafe { &mut *(env as *mut CallbackEnv) };
    e.calls += 1;
    assert!(time.is_finite(), "intermediate update at t = {time}");
    if get_allowed && !e.inst.is_null() {
        let mut y = 0.0;
        // SAFETY: a live instance; one value reference and one value.
        let st = unsafe { fmi3GetFloat64(e.inst, &e.vr, 1, &mut y, 1) };
        check(st, "fmi3GetFloat64 inside the intermediate-update callback");
    }
    if e.request_early && can_return_early && e.calls % 3 == 0 {
        // SAFETY: writable (FMI contract).
        unsafe { *early_return_requested = true };
    }
}

struct Slot {
    c: fmi3Instance,
    model: usize,
    table: &'static Table,
    time: f64,
    states: Vec<fmi3FMUState>,
    me: bool,
    event_mode: bool,
    early: bool,
    env: Box<CallbackEnv>,
}

fn count(t: &Table, s: Source) -> usize {
    t.vars().iter().filter(|v| v.source == s).count()
}

/// The FMI 3.0 table of model `model` (of `MODELS`), built once per process for the script
/// (the FMU builds its own per instance).
fn shared_table(model: usize) -> &'static Table {
    static TABLES: std::sync::OnceLock<Vec<Table>> = std::sync::OnceLock::new();
    &TABLES.get_or_init(|| {
        MODELS
            .iter()
            .map(|m| table_for(m.guid).expect("an FMI 3.0 table"))
            .collect()
    })[model]
}

/// A variable of the table: mostly drawn from it, sometimes an unknown value reference.
fn pick_vr(b: &mut Bytes, t: &Table) -> u32 {
    let vars = t.vars();
    if b.u8() < 240 {
        vars[(b.u8() as usize | (b.u8() as usize) << 8) % vars.len()].vr
    } else {
        b.u32()
    }
}

fn var_of(b: &mut Bytes, t: &'static Table) -> &'static Var3 {
    let vars = t.vars();
    &vars[(b.u8() as usize | (b.u8() as usize) << 8) % vars.len()]
}

/// The number of values of `vrs` (unknown references count 1).
fn n_values(t: &Table, vrs: &[u32]) -> usize {
    vrs.iter()
        .map(|&r| t.get(r).map_or(1, |v| v.elements.len()))
        .sum()
}

const CATEGORIES: [&CStr; 4] = [c"logEvents", c"logStatusWarning", c"logAll", c"nope"];

/// One variable set through the setter of its type, all its elements drawn from their rows.
fn set_var(b: &mut Bytes, s: &Slot, v: &Var3) -> fmi3Status {
    let c = s.c;
    let n = b.len(v.elements.len());
    let vals: Vec<f64> = (0..n.max(1))
        .map(|k| {
            let core = v.elements.get(k).copied().unwrap_or(u32::MAX);
            b.value_of(s.model, core)
        })
        .collect();
    let r = [v.vr];
    // SAFETY (each arm): a live instance; each array holds at least the count passed.
    let st = unsafe {
        match v.ty {
            Type3::Float64 => fmi3SetFloat64(c, r.as_ptr(), 1, vals.as_ptr(), n),
            Type3::Int32 => {
                let iv: Vec<i32> = vals.iter().map(|&x| x as i32).collect();
                fmi3SetInt32(c, r.as_ptr(), 1, iv.as_ptr(), n)
            }
            Type3::Enumeration => {
                let iv: Vec<i64> = vals.iter().map(|&x| x as i64).collect();
                fmi3SetInt64(c, r.as_ptr(), 1, iv.as_ptr(), n)
            }
            Type3::Boolean => {
                let bv: Vec<bool> = vals.iter().map(|&x| x != 0.0).collect();
                fmi3SetBoolean(c, r.as_ptr(), 1, bv.as_ptr(), n)
            }
            Type3::String => {
                let texts: Vec<CString> = vals
                    .iter()
                    .map(|x| CString::new(format!("{x}.csv")).unwrap())
                    .collect();
                let ptrs: Vec<fmi3String> = texts.iter().map(|t| t.as_ptr()).collect();
                fmi3SetString(c, r.as_ptr(), 1, ptrs.as_ptr(), n)
            }
        }
    };
    check(st, &format!("set '{}' = {vals:?} (nValues {n})", v.name))
}

/// Reads `vrs` through every getter (a wrong type is refused), nValues as drawn.
fn get_vars(b: &mut Bytes, s: &Slot, vrs: &[u32]) {
    let c = s.c;
    let n = b.len(n_values(s.table, vrs));
    let mut f = vec![0.0; n.max(1)];
    let mut i = vec![0i32; n.max(1)];
    let mut l = vec![0i64; n.max(1)];
    let mut bo = vec![false; n.max(1)];
    let mut st = vec![std::ptr::null(); n.max(1)];
    let k = vrs.len();
    // SAFETY: a live instance; each array holds at least the count passed.
    unsafe {
        let r = check(
            fmi3GetFloat64(c, vrs.as_ptr(), k, f.as_mut_ptr(), n),
            "fmi3GetFloat64",
        );
        check_finite(r, &f[..n], &format!("fmi3GetFloat64({vrs:?})"));
        check(
            fmi3GetInt32(c, vrs.as_ptr(), k, i.as_mut_ptr(), n),
            "fmi3GetInt32",
        );
        check(
            fmi3GetInt64(c, vrs.as_ptr(), k, l.as_mut_ptr(), n),
            "fmi3GetInt64",
        );
        check(
            fmi3GetBoolean(c, vrs.as_ptr(), k, bo.as_mut_ptr(), n),
            "fmi3GetBoolean",
        );
        if check(
            fmi3GetString(c, vrs.as_ptr(), k, st.as_mut_ptr(), n),
            "fmi3GetString",
        ) == fmi3OK
        {
            assert!(
                st[..n].iter().all(|p| !p.is_null()),
                "a NULL string with fmi3OK"
            );
        }
    }
}

fn do_step(b: &mut Bytes, s: &mut Slot) {
    let t = if b.u8() < 230 { s.time } else { b.f64() };
    let h = b.step();
    let (mut event, mut term, mut early, mut last) = (false, false, false, f64::NAN);
    // SAFETY: a live instance; four writable out-values.
    let st = unsafe {
        fmi3DoStep(
            s.c, t, h, false, &mut event, &mut term, &mut early, &mut last,
        )
    };
    let what = format!("fmi3DoStep({t}, {h})");
    check(st, &what);
    if st == fmi3OK || st == 1 {
        assert!(!term, "{what}: terminateSimulation");
        assert!(
            !event || s.event_mode,
            "{what}: eventHandlingNeeded without eventModeUsed"
        );
        assert!(!early || s.early, "{what}: an early return not allowed");
        if early {
            assert!(
                last >= t && last <= t + h,
                "{what}: returned early at lastSuccessfulTime {last}"
            );
        } else {
            assert_eq!(last, t + h, "{what}: a whole step ends at t + h");
        }
    }
    if st == fmi3OK || st == 1 || st == 2 {
        s.time = last;
    }
}

fn me_call(b: &mut Bytes, s: &mut Slot) {
    let c = s.c;
    let nx = count(s.table, Source::State);
    let nz = count(s.table, Source::Indicator);
    // SAFETY (every block): a live instance; each array holds at least the count passed.
    match b.u8() % 10 {
        0 => {
            let t = match b.u8() % 8 {
                0 => b.f64(),
                k => s.time + 10f64.powi(-(k as i32) - 2),
            };
            if check(unsafe { fmi3SetTime(c, t) }, &format!("fmi3SetTime({t})")) == fmi3OK {
                s.time = t;
            }
        }
        1 => {
            let mut x = vec![0.0; nx + 1];
            if b.u8() & 1 == 1 {
                unsafe { fmi3GetContinuousStates(c, x.as_mut_ptr(), nx) };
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
                unsafe { fmi3SetContinuousStates(c, x.as_ptr(), n) },
                &format!("fmi3SetContinuousStates({:?}, {n})", &x[..n.min(x.len())]),
            );
        }
        2..=5 => {
            let which = b.u8() % 4;
            let n = b.len(if which == 1 { nz } else { nx });
            let mut v = vec![0.0; n.max(1)];
            let (st, name) = unsafe {
                match which {
                    0 => (
                        fmi3GetContinuousStateDerivatives(c, v.as_mut_ptr(), n),
                        "fmi3GetContinuousStateDerivatives",
                    ),
                    1 => (
                        fmi3GetEventIndicators(c, v.as_mut_ptr(), n),
                        "fmi3GetEventIndicators",
                    ),
                    2 => (
                        fmi3GetContinuousStates(c, v.as_mut_ptr(), n),
                        "fmi3GetContinuousStates",
                    ),
                    _ => (
                        fmi3GetNominalsOfContinuousStates(c, v.as_mut_ptr(), n),
                        "fmi3GetNominalsOfContinuousStates",
                    ),
                }
            };
            check(st, name);
            check_finite(st, &v[..n], name);
        }
        6 => {
            let (mut enter, mut term) = (false, false);
            check(
                unsafe { fmi3CompletedIntegratorStep(c, true, &mut enter, &mut term) },
                "fmi3CompletedIntegratorStep",
            );
        }
        7 => {
            let (mut a, mut bb) = (0usize, 0usize);
            unsafe {
                check(fmi3GetNumberOfContinuousStates(c, &mut a), "nx");
                check(fmi3GetNumberOfEventIndicators(c, &mut bb), "nz");
            }
        }
        _ => derivative(b, s),
    }
}

/// A directional or adjoint derivative with unknowns and knowns among the states, their
/// derivatives, the outputs and any variable; seeds of any value, counts right or wrong.
fn derivative(b: &mut Bytes, s: &Slot) {
    let t = s.table;
    let pick = |b: &mut Bytes| -> u32 {
        let kind = match b.u8() % 4 {
            0 => Some(Source::State),
            1 => Some(Source::Derivative),
            _ => None,
        };
        match kind {
            Some(src) => {
                let vs: Vec<&Var3> = t.vars().iter().filter(|v| v.source == src).collect();
                if vs.is_empty() {
                    pick_vr(b, t)
                } else {
                    vs[b.u8() as usize % vs.len()].vr
                }
            }
            None => pick_vr(b, t),
        }
    };
    let u: Vec<u32> = (0..1 + b.u8() as usize % 3).map(|_| pick(b)).collect();
    let k: Vec<u32> = (0..1 + b.u8() as usize % 3).map(|_| pick(b)).collect();
    let adjoint = b.u8() & 1 == 1;
    let (nu, nk) = (n_values(t, &u), n_values(t, &k));
    let (ns, no) = if adjoint { (nu, nk) } else { (nk, nu) };
    let ns = b.len(ns);
    let no = b.len(no);
    let seed: Vec<f64> = (0..ns.max(1)).map(|_| b.f64()).collect();
    let mut out = vec![0.0; no.max(1)];
    let f = if adjoint {
        fmi3GetAdjointDerivative
    } else {
        fmi3GetDirectionalDerivative
    };
    // SAFETY: a live instance; each array holds at least the count passed.
    let st = unsafe {
        f(
            s.c,
            u.as_ptr(),
            u.len(),
            k.as_ptr(),
            k.len(),
            seed.as_ptr(),
            ns,
            out.as_mut_ptr(),
            no,
        )
    };
    let what = format!("derivative (adjoint {adjoint}) {u:?} by {k:?}, seed {seed:?}");
    check(st, &what);
    check_finite(st, &out[..no], &what);
}

/// The event and mode functions.
fn mode_call(b: &mut Bytes, s: &mut Slot) {
    let c = s.c;
    // SAFETY (every arm): a live instance; the out-pointers are NULL or writable locals.
    let (st, name) = unsafe {
        match b.u8() % 6 {
            0 => (fmi3EnterEventMode(c), "fmi3EnterEventMode"),
            1 => (fmi3EnterStepMode(c), "fmi3EnterStepMode"),
            2 => (
                fmi3EnterContinuousTimeMode(c),
                "fmi3EnterContinuousTimeMode",
            ),
            3 => (fmi3EvaluateDiscreteStates(c), "fmi3EvaluateDiscreteStates"),
            _ => {
                let mut f = [false; 5];
                let mut next = f64::NAN;
                let [a, bb, cc, d, e] = &mut f;
                let st = if b.u8() & 1 == 1 {
                    fmi3UpdateDiscreteStates(c, a, bb, cc, d, e, &mut next)
                } else {
                    let n = std::ptr::null_mut();
                    fmi3UpdateDiscreteStates(c, n, n, n, n, n, std::ptr::null_mut())
                };
                if st == fmi3OK && f[4] {
                    assert!(next.is_finite(), "nextEventTime {next} with fmi3OK");
                }
                (st, "fmi3UpdateDiscreteStates")
            }
        }
    };
    check(st, name);
}

fn refused_call(b: &mut Bytes, s: &Slot) {
    let c = s.c;
    let r = [pick_vr(b, s.table)];
    let n = b.u8() as usize % 2;
    let mut f32v = [0f32; 2];
    let u64v = [0u64; 2];
    let mut d = [0f64; 2];
    let mut q = [0 as fmi3IntervalQualifier; 2];
    let mut clk = [false; 2];
    // SAFETY (every arm): a live instance; each array holds at least the count passed.
    let st = unsafe {
        match b.u8() % 10 {
            0 => fmi3GetFloat32(c, r.as_ptr(), n, f32v.as_mut_ptr(), n),
            1 => fmi3SetUInt64(c, r.as_ptr(), n, u64v.as_ptr(), n),
            2 => fmi3GetClock(c, r.as_ptr(), n, clk.as_mut_ptr()),
            3 => fmi3GetIntervalDecimal(c, r.as_ptr(), n, d.as_mut_ptr(), q.as_mut_ptr()),
            4 => fmi3EnterConfigurationMode(c),
            5 => fmi3ExitConfigurationMode(c),
            6 => {
                let mut k = 0usize;
                fmi3GetNumberOfVariableDependencies(c, r[0], &mut k)
            }
            7 => {
                let cats: Vec<fmi3String> = CATEGORIES.iter().map(|c| c.as_ptr()).collect();
                fmi3SetDebugLogging(c, b.u8() & 1 == 1, b.u8() as usize % 5, cats.as_ptr())
            }
            8 => {
                let o = [b.u8() as i32 % 4 - 1];
                let nv = b.len(n_values(s.table, &r));
                let mut out = vec![0.0; nv.max(1)];
                let st =
                    fmi3GetOutputDerivatives(c, r.as_ptr(), 1, o.as_ptr(), out.as_mut_ptr(), nv);
                check_finite(st, &out[..nv], "fmi3GetOutputDerivatives");
                st
            }
            _ => fmi3ActivateModelPartition(c, r[0], 0.0),
        }
    };
    check(st, "refused/other function");
}

/// Runs the calls encoded in `data` (on the models [`ONLY_MODEL_ENV`] names, or any).
pub fn run(data: &[u8]) {
    run_on(data, only_model())
}

/// Runs the calls encoded in `data`, every instance of model `only` if given.
pub fn run_on(data: &[u8], only: Option<usize>) {
    let mut b = Bytes { data, pos: 0 };
    let mut slots: Vec<Slot> = Vec::new();
    let mut ops = 0;
    while !b.done() && ops < 200 {
        ops += 1;
        let op = b.u8() % 16;
        if op == 0 || slots.is_empty() {
            if slots.len() < 3 {
                let model = only.unwrap_or(b.u8() as usize % MODELS.len());
                let guid = CString::new(MODELS[model].guid).unwrap();
                let table = shared_table(model);
                let flags = b.u8();
                let me = flags & 8 != 0;
                let (event_mode, early) = (flags & 2 != 0, flags & 4 != 0);
                let callback = !me && flags & 16 != 0;
                let out = table
                    .vars()
                    .iter()
                    .find(|v| v.ty == Type3::Float64 && v.source == Source::Model)
                    .map_or(0, |v| v.vr);
                let mut env = Box::new(CallbackEnv {
                    inst: std::ptr::null_mut(),
                    vr: out,
                    request_early: flags & 32 != 0,
                    calls: 0,
                });
                let env_ptr = &mut *env as *mut CallbackEnv as fmi3InstanceEnvironment;
                // SAFETY: valid strings; the environment outlives the instance (freed after it).
                let c = unsafe {
                    if me {
                        fmi3InstantiateModelExchange(
                            c"fuzz3".as_ptr(),
                            guid.as_ptr(),
                            std::ptr::null(),
                            false,
                            flags & 1 != 0,
                            env_ptr,
                            None,
                        )
                    } else {
                        fmi3InstantiateCoSimulation(
                            c"fuzz3".as_ptr(),
                            guid.as_ptr(),
                            std::ptr::null(),
                            false,
                            flags & 1 != 0,
                            event_mode,
                            early,
                            std::ptr::null(),
                            0,
                            env_ptr,
                            None,
                            if callback { Some(intermediate) } else { None },
                        )
                    }
                };
                if trace() {
                    eprintln!(
                        "instantiate {} me {me} eventMode {event_mode} early {early} callback {callback}",
                        MODELS[model].name
                    );
                }
                assert!(!c.is_null(), "fmi3Instantiate {}", MODELS[model].name);
                env.inst = c;
                slots.push(Slot {
                    c,
                    model,
                    table,
                    time: 0.0,
                    states: Vec::new(),
                    me,
                    event_mode: event_mode && !me,
                    early: early && !me,
                    env,
                });
            }
            continue;
        }
        let k = b.u8() as usize % slots.len();
        let s = &mut slots[k];
        let c = s.c;
        // SAFETY (every block below): `c` is a live instance; every array passed holds the
        // number of elements passed with it.
        match op {
            1 => {
                let (tol, start, stop) = (b.f64(), b.f64(), b.f64());
                let st = unsafe {
                    fmi3EnterInitializationMode(
                        c,
                        b.u8() & 1 == 1,
                        tol,
                        start,
                        b.u8() & 1 == 1,
                        stop,
                    )
                };
                if check(st, "fmi3EnterInitializationMode") == fmi3OK {
                    s.time = start;
                }
            }
            2 => {
                check(unsafe { fmi3ExitInitializationMode(c) }, "exit");
            }
            3 => mode_call(&mut b, s),
            4 | 5 => {
                let v = var_of(&mut b, s.table);
                set_var(&mut b, s, v);
            }
            6 => {
                // Several variables, any types, one setter: nValues right or wrong.
                let n = 1 + b.u8() as usize % 3;
                let vrs: Vec<u32> = (0..n).map(|_| pick_vr(&mut b, s.table)).collect();
                let nv = b.len(n_values(s.table, &vrs));
                let vals: Vec<f64> = (0..nv.max(1)).map(|_| b.f64()).collect();
                let st = unsafe {
                    match b.u8() % 3 {
                        0 => fmi3SetFloat64(c, vrs.as_ptr(), n, vals.as_ptr(), nv),
                        1 => {
                            let iv: Vec<i32> = vals.iter().map(|&x| x as i32).collect();
                            fmi3SetInt32(c, vrs.as_ptr(), n, iv.as_ptr(), nv)
                        }
                        _ => {
                            let iv: Vec<i64> = vals.iter().map(|&x| x as i64).collect();
                            fmi3SetInt64(c, vrs.as_ptr(), n, iv.as_ptr(), nv)
                        }
                    }
                };
                check(st, &format!("set {vrs:?} = {vals:?} (nValues {nv})"));
            }
            7 => {
                let n = 1 + b.u8() as usize % 4;
                let vrs: Vec<u32> = (0..n).map(|_| pick_vr(&mut b, s.table)).collect();
                get_vars(&mut b, s, &vrs);
            }
            8 | 9 if s.me => me_call(&mut b, s),
            8 | 9 => do_step(&mut b, s),
            10 => {
                let mut st: fmi3FMUState = std::ptr::null_mut();
                if check(unsafe { fmi3GetFMUState(c, &mut st) }, "get state") == fmi3OK {
                    s.states.push(st);
                }
            }
            11 => {
                if let Some(&st) = s.states.get(b.u8() as usize % s.states.len().max(1)) {
                    check(unsafe { fmi3SetFMUState(c, st) }, "set state");
                    s.time = f64::NAN; // unknown: steps then mostly refuse until set again
                }
            }
            12 => {
                let Some(&st) = s.states.first() else {
                    continue;
                };
                let mut size = 0usize;
                if check(
                    unsafe { fmi3SerializedFMUStateSize(c, st, &mut size) },
                    "size",
                ) != fmi3OK
                {
                    continue;
                }
                let mut buf = vec![0u8; size];
                unsafe { fmi3SerializeFMUState(c, st, buf.as_mut_ptr(), size) };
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
                let mut out: fmi3FMUState = 1 as fmi3FMUState; // garbage: must not be read
                let r = unsafe { fmi3DeserializeFMUState(c, buf.as_ptr(), buf.len(), &mut out) };
                if check(r, "deserialize") == fmi3OK {
                    check(unsafe { fmi3SetFMUState(c, out) }, "restore");
                    s.states.push(out);
                    s.time = f64::NAN;
                }
            }
            13 => {
                let st = match b.u8() % 2 {
                    0 => unsafe { fmi3Reset(c) },
                    _ => unsafe { fmi3Terminate(c) },
                };
                check(st, "reset/terminate");
                s.time = 0.0;
            }
            14 if s.me => me_call(&mut b, s),
            14 => derivative(&mut b, s),
            _ => refused_call(&mut b, s),
        }
        // After a restore the time is read back: the time variable.
        if s.time.is_nan() {
            let tv = s
                .table
                .vars()
                .iter()
                .find(|v| v.source == Source::Time)
                .map(|v| v.vr);
            if let Some(r) = tv {
                let mut t = 0.0;
                unsafe { fmi3GetFloat64(c, &r, 1, &mut t, 1) };
                s.time = t;
            }
        }
    }
    for s in slots {
        for mut st in s.states {
            // SAFETY: states of this live instance, freed once.
            unsafe { fmi3FreeFMUState(s.c, &mut st) };
        }
        // SAFETY: a live instance, freed once (its callback environment after it).
        unsafe { fmi3FreeInstance(s.c) };
        drop(s.env);
    }
}
