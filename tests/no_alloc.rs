//! `do_step` of GearStage allocates nothing on the heap (issue 11): a counting global
//! allocator watches the model's `do_step` and output reads through a rattle (events, both
//! flanks) and a coupled run (inputs change at every step, rollback and restart), with both
//! Runge–Kutta pairs.
mod common;
use common::peer;
use gearfmu::models::gear_stage::{vr, GearStage};
use gearfmu::models::Model;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

thread_local! {
    static ALLOCS: Cell<u64> = const { Cell::new(0) };
}

struct Counting;
// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(p, l) }
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(p, l, n) }
    }
}

#[global_allocator]
static A: Counting = Counting;

fn allocs() -> u64 {
    ALLOCS.with(|c| c.get())
}

#[test]
fn do_step_does_not_allocate() {
    let path = format!(
        "{}/tests/scenarios/light_rattle.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    for method in [1.0, 2.0] {
        for coupled in [false, true] {
            let mut c = peer::case(&path);
            peer::set(&mut c, "solver.method", method);
            let mut inputs = c.inputs.clone();
            let mut m = GearStage::initialize(&c.values, &inputs, 0.0, None).unwrap();
            let before = allocs();
            let mut sum = 0.0;
            for i in 0..500 {
                if coupled {
                    inputs[0].value = 4.0 - 0.01 * (m.output(vr::W_A, &inputs) - 151.8);
                }
                m.do_step(&inputs, i as f64 * c.step, c.step).unwrap();
                sum += m.output(vr::FORCE, &inputs) + m.output(vr::W_A, &inputs);
            }
            let n = allocs() - before;
            assert!(sum.is_finite());
            assert!(m.output(vr::IMPACTS, &inputs) > 10.0, "the run has impacts");
            assert_eq!(
                n, 0,
                "method {method}, coupled {coupled}: {n} heap allocations"
            );
        }
    }
}

/// The Drivetrain's step (wave shafts, motor, meshes) allocates nothing either.
#[test]
fn drivetrain_do_step_does_not_allocate() {
    use gearfmu::models::drivetrain::{vr as dvr, Drivetrain};
    use gearfmu::models::{Causality, InputSignal, Model};
    let values: Vec<f64> = Drivetrain::variables()
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect();
    let mut inputs: Vec<InputSignal> = Drivetrain::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| InputSignal {
            value: v.start.unwrap_or(0.0),
            ..Default::default()
        })
        .collect();
    let mut m = Drivetrain::initialize(&values, &inputs, 0.0, None).unwrap();
    let h = 1e-4;
    m.do_step(&inputs, 0.0, h).unwrap();
    let before = allocs();
    let mut sum = 0.0;
    for i in 1..300 {
        // A changed input every step: rollback of the wave history included.
        inputs[0].value = (i % 7) as f64;
        m.do_step(&inputs, i as f64 * h, h).unwrap();
        sum += m.output(dvr::STAGE_OUT, &inputs) + m.output(dvr::MOTOR_W, &inputs);
    }
    let n = allocs() - before;
    assert!(sum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations");
}

/// The same with stage 1 a planetary stage (3 planets, the wider integrator) and a spur stage.
#[test]
fn drivetrain_planetary_do_step_does_not_allocate() {
    use gearfmu::models::drivetrain::{vr as dvr, Drivetrain};
    use gearfmu::models::{Causality, InputSignal, Model};
    let vars = Drivetrain::variables();
    let mut values: Vec<f64> = vars.iter().map(|v| v.start.unwrap_or(0.0)).collect();
    let mut set = |name: &str, x: f64| {
        let i = vars.iter().position(|v| v.name == name).unwrap();
        values[i] = x;
    };
    for (name, x) in [
        ("n", 2.0),
        ("stage[1].type", 2.0),
        ("stage[1].z_a", 20.0),
        ("stage[1].z_b", 31.0),
        ("stage[1].z_r", 82.0),
        ("stage[1].geometry.module", 3e-3),
        ("stage[1].mesh.stiffnessFromGeometry", 0.0),
    ] {
        set(name, x);
    }
    let mut inputs: Vec<InputSignal> = vars
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| InputSignal {
            value: v.start.unwrap_or(0.0),
            ..Default::default()
        })
        .collect();
    let mut m = Drivetrain::initialize(&values, &inputs, 0.0, None).unwrap();
    let h = 1e-4;
    m.do_step(&inputs, 0.0, h).unwrap();
    let before = allocs();
    let mut sum = 0.0;
    for i in 1..300 {
        inputs[0].value = (i % 7) as f64;
        m.do_step(&inputs, i as f64 * h, h).unwrap();
        sum += m.output(dvr::STAGE_OUT, &inputs) + m.output(dvr::PL_OUT, &inputs);
    }
    let n = allocs() - before;
    assert!(sum.is_finite());
    assert_eq!(n, 0, "{n} heap allocations");
}

/// With a random backlash (seeded noise drawn per communication step, on flexible bearings)
/// the step allocates nothing once the sample buffer has grown to one step's worth: the
/// samples before the communication point are dropped in place, the buffer is reused.
#[test]
fn random_backlash_do_step_does_not_allocate_after_the_first_step() {
    let path = format!(
        "{}/tests/scenarios/random_backlash.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    let c = peer::case(&path);
    let inputs = c.inputs.clone();
    let mut m = GearStage::initialize(&c.values, &inputs, 0.0, None).unwrap();
    m.do_step(&inputs, 0.0, c.step).unwrap();
    let before = allocs();
    let (mut sum, mut e_r, mut y_a) = (0.0, 0.0f64, 0.0f64);
    for i in 1..300 {
        m.do_step(&inputs, i as f64 * c.step, c.step).unwrap();
        sum += m.output(vr::FORCE, &inputs);
        e_r = e_r.max(m.output(vr::BACKLASH_RANDOM, &inputs).abs());
        y_a = y_a.max(m.output(vr::BA_Y, &inputs).abs());
    }
    let n = allocs() - before;
    assert!(sum.is_finite());
    assert!(
        e_r > 1e-6 && y_a > 0.0,
        "noise {e_r} m, bearing {y_a} m: both on"
    );
    assert_eq!(n, 0, "{n} heap allocations");
}

#[test]
fn tlm_do_step_does_not_allocate_after_the_first_steps() {
    // A GearStage with both flanges on TLM lines (waves changing at every step) and a wave
    // Shaft in TLM mode (its wave history reserved at the first step).
    use gearfmu::models::shaft::{vr as svr, Shaft};
    use gearfmu::models::InputSignal;
    let path = format!(
        "{}/tests/scenarios/light_rattle.txt",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut c = peer::case(&path);
    c.values[vr::COUPLING_A as usize] = 2.0;
    c.values[vr::COUPLING_B as usize] = 2.0;
    let mut inputs = c.inputs.clone();
    (
        inputs[2].value,
        inputs[4].value,
        inputs[5].value,
        inputs[7].value,
    ) = (10.0, 5.0, -40.0, 50.0);
    let mut m = GearStage::initialize(&c.values, &inputs, 0.0, None).unwrap();
    let mut sv: Vec<f64> = Shaft::variables()
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect();
    sv[svr::MODEL as usize] = 2.0;
    sv[svr::COUPLING as usize] = 2.0;
    let mut su = vec![InputSignal::default(); 4];
    let mut s = Shaft::initialize(&sv, &su, 0.0, None).unwrap();
    let h = 2e-5;
    for i in 0..20 {
        m.do_step(&inputs, i as f64 * h, h).unwrap();
        s.do_step(&su, i as f64 * h, h).unwrap();
    }
    let before = allocs();
    let mut sum = 0.0;
    for i in 20..400 {
        inputs[2].value = 10.0 + (i % 5) as f64;
        inputs[3].value = 1e3 * ((i % 3) as f64 - 1.0);
        m.do_step(&inputs, i as f64 * h, h).unwrap();
        sum += m.output(vr::FORCE, &inputs) + m.output(vr::TAU_LINE_A, &inputs);
        su[0].value += 1e-4;
        su[1].value = 5.0;
        s.do_step(&su, i as f64 * h, h).unwrap();
        sum += s.output(svr::C_A, &su) + s.output(svr::E_STORED, &su);
    }
    assert_eq!(allocs() - before, 0, "TLM do_step allocated");
    assert!(sum.is_finite());
}
