//! Mesh friction and gear losses in the Drivetrain (group E on the spur stages): the
//! efficiency of a loaded drive against the product of its stages' `eta`, `loss.energy`
//! against the integral of `loss.power`, the seed 000 start-up with sliding friction, and the
//! defaults left as they were.
use super::tests::{bare_drive, defaults, inputs, set};
use super::*;

/// Inputs with the torques `motor.tau`, `load.tau`.
pub(super) fn torques(motor_tau: f64, load_tau: f64) -> Vec<InputSignal> {
    let mut u = inputs();
    u[0].value = motor_tau;
    u[1].value = load_tau;
    u
}

pub(super) fn out(d: &Drivetrain, name: &str, u: &[InputSignal]) -> f64 {
    let v = TABLE
        .iter()
        .position(|r| r.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"));
    d.output(v as u32, u)
}

/// Two stages on rigid shafts with constant mesh stiffness, no transmission error and no
/// backlash (so that the loaded drive has an exact steady state), started in the
/// quasi-static state.
fn steady_drive() -> Vec<f64> {
    let mut v = bare_drive(2, 0.0);
    for i in 1..=2 {
        set(&mut v, &format!("stage[{i}].backlash"), 0.0);
        set(&mut v, &format!("stage[{i}].mesh.stiffnessModel"), 1.0);
        set(&mut v, &format!("stage[{i}].te.amplitude[1]"), 0.0);
    }
    set(&mut v, "motor.J", 0.01);
    set(&mut v, "load.J", 2.0);
    set(&mut v, "w_start", 100.0);
    set(&mut v, "rtol", 1e-10);
    set(&mut v, "startInEquilibrium", 1.0);
    v
}

/// Runs the drive `steps` steps of 1 ms under the torques `u` (`motor.tau`, `load.tau`)
/// and returns the power the motor flange puts in and the load flange takes out \[W\].
pub(super) fn steady_powers(d: &mut Drivetrain, u: &[InputSignal], steps: usize) -> (f64, f64) {
    let h = 1e-3;
    for k in 0..steps {
        d.do_step(u, k as f64 * h, h).unwrap();
    }
    (
        u[0].value * out(d, "motor.w", u),
        -u[1].value * out(d, "load.w", u),
    )
}

/// Speed ratio `w_in/w_out` of stage `i` (`rb_b/rb_a`).
fn ratio(v: &[f64], i: usize) -> f64 {
    v[(stage_base(i) + 3) as usize] / v[(stage_base(i) + 2) as usize]
}

/// (a) Constant efficiency at steady load: the motor torque `tau_in`, the load torque
/// `-eta_1 eta_2 i_1 i_2 tau_in` balance the lossy chain (`tau_out = -eta i tau_in` per
/// stage), so after the start transient has died out the drive turns steadily and
/// `P_out/P_in = eta_1 eta_2`; each stage loses `(1 - eta)` of the power it transmits, and
/// its friction force is the force its wheel misses, `(1 - eta) F`.
#[test]
fn steady_efficiency_is_the_product_of_the_stage_efficiencies() {
    let (eta1, eta2) = (0.97, 0.95);
    let mut v = steady_drive();
    for (i, eta) in [(1, eta1), (2, eta2)] {
        set(&mut v, &format!("stage[{i}].mesh.frictionModel"), 1.0);
        set(&mut v, &format!("stage[{i}].friction.eta"), eta);
    }
    let tau_in = 20.0;
    let tau_load = -eta1 * eta2 * ratio(&v, 1) * ratio(&v, 2) * tau_in;
    let u = torques(tau_in, tau_load);
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    // 2 stages on rigid shafts: 3 DOFs, loss.energy in the first unused chain state.
    assert!(matches!(d.integ, Integ::Chain(_)));
    assert_eq!(d.sys.loss_state, 6);
    let (p_in, p_out) = steady_powers(&mut d, &u, 2000);
    let eff = p_out / p_in;
    eprintln!(
        "P_in = {p_in} W, P_out/P_in = {eff}, eta1 eta2 = {}",
        eta1 * eta2
    );
    assert!((eff - eta1 * eta2).abs() < 1e-6, "{eff}");
    let (l1, l2) = (
        out(&d, "stage[1].loss.power", &u),
        out(&d, "stage[2].loss.power", &u),
    );
    assert!((l1 / ((1.0 - eta1) * p_in) - 1.0).abs() < 1e-6, "{l1}");
    assert!(
        (l2 / ((1.0 - eta2) * eta1 * p_in) - 1.0).abs() < 1e-6,
        "{l2}"
    );
    let lp = out(&d, "loss.power", &u);
    assert_eq!(lp, l1 + l2);
    assert!(((p_in - p_out) / lp - 1.0).abs() < 1e-6, "{lp}");
    let f1 = out(&d, "stage[1].force", &u);
    let fr1 = out(&d, "stage[1].mesh.friction", &u);
    assert!((fr1 / ((1.0 - eta1) * f1) - 1.0).abs() < 1e-9, "{fr1} {f1}");
    assert!(out(&d, "loss.energy", &u) > 0.0);
}

/// `loss.energy` against the trapezoid integral of `loss.power`, with efficiency, sliding
/// friction and drag, in the chain's free state and in the 41-state system of a full chain
/// (8 stages on massless shafts, the built-in motor). No backlash and smooth stiffness laws: the contact onsets would
/// make `loss.power` jump (the mesh damping), as would a rectangular stiffness, which the trapezoid rule on a fixed grid
/// resolves only to `O(h)`; the sliding friction's jumps at the pitch point and at the
/// changes of the number of pairs (about 700 per second here) need steps of 0.1 us.
#[test]
fn loss_energy_is_the_integral_of_loss_power() {
    // 2 stages: efficiency and drag on both, from the (lossless) quasi-static start.
    let mut v = steady_drive();
    for i in 1..=2 {
        set(&mut v, &format!("stage[{i}].mesh.frictionModel"), 1.0);
        set(&mut v, &format!("stage[{i}].drag.c_a"), 1e-3);
        set(&mut v, &format!("stage[{i}].drag.T_b"), 0.2);
        set(&mut v, &format!("stage[{i}].drag.c_ch_b"), 1e-4);
    }
    let u = torques(20.0, -300.0);
    check_loss_integral(&v, &u, 1e-5, 0.05, "2 stages, efficiency and drag");
    // Sliding friction on stage 2.
    set(&mut v, "stage[2].mesh.frictionModel", 2.0);
    check_loss_integral(&v, &u, 1e-7, 0.005, "2 stages, sliding friction on stage 2");
    // The full chain, starting up with the motor.
    let mut v = bare_drive(8, 1.0);
    set(&mut v, "motorModel", 1.0);
    set(&mut v, "w_start", 150.0);
    set(&mut v, "rtol", 1e-9);
    for i in 1..=8 {
        set(&mut v, &format!("stage[{i}].backlash"), 0.0);
        set(&mut v, &format!("stage[{i}].mesh.stiffnessModel"), 2.0);
        set(&mut v, &format!("stage[{i}].mesh.frictionModel"), 1.0);
        set(&mut v, &format!("stage[{i}].drag.c_b"), 1e-3);
    }
    // A motor.tau well above the air-gap torque's start oscillation: every mesh force keeps
    // its sign (the efficiency model's factors switch with the power direction).
    let u = torques(1e4, 0.0);
    let d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    assert!(matches!(d.integ, Integ::Lossy(_)));
    check_loss_integral(&v, &u, 1e-6, 0.002, "8 stages, motor");
}

fn check_loss_integral(v: &[f64], u: &[InputSignal], h: f64, t_end: f64, what: &str) {
    let mut d = Drivetrain::initialize(v, u, 0.0, None).unwrap();
    let steps = (t_end / h).round() as usize;
    let (mut p0, mut e) = (out(&d, "loss.power", u), 0.0);
    assert_eq!(out(&d, "loss.energy", u), 0.0);
    for k in 0..steps {
        d.do_step(u, k as f64 * h, h).unwrap();
        let p1 = out(&d, "loss.power", u);
        e += 0.5 * h * (p0 + p1);
        p0 = p1;
    }
    let got = out(&d, "loss.energy", u);
    eprintln!(
        "{what}: loss.energy {got} J, trapezoid {e} J, relative difference {:e}",
        (got - e) / e
    );
    assert!(e > 0.0);
    assert!(((got - e) / e).abs() < 1e-6, "{what}: {got} vs {e}");
}

/// Amplitude of the component of frequency `f` \[Hz\] in `x` sampled every `dt` (Hann
/// window, amplitude-corrected).
fn amplitude(x: &[f64], dt: f64, f: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    for (j, xj) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (TAU * j as f64 / (n - 1) as f64).cos();
        let a = TAU * f * j as f64 * dt;
        re += w * (xj - mean) * a.cos();
        im += w * (xj - mean) * a.sin();
        wsum += w;
    }
    2.0 * (re * re + im * im).sqrt() / wsum
}

/// The seed 000 start-up (the defaults) to its end at 4 s with `frictionModel` on every
/// stage: the drive efficiency at nominal speed (power into the load over the motor shaft
/// power, means over the last 0.5 s) and the largest amplitude of `stage[1].force` in
/// 600-640 Hz over the last 2 s (the stage 1 mesh frequency meets the 620 Hz mode near
/// nominal speed).
fn seed000_run(friction_model: f64) -> (f64, f64, f64) {
    let mut v = defaults();
    for i in 1..=4 {
        set(
            &mut v,
            &format!("stage[{i}].mesh.frictionModel"),
            friction_model,
        );
        set(&mut v, &format!("stage[{i}].friction.muModel"), 1.0);
        set(&mut v, &format!("stage[{i}].friction.mu"), 0.05);
    }
    let u = inputs();
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    let (h, t_end): (f64, f64) = (1e-4, 4.0);
    let steps = (t_end / h).round() as usize;
    let (mut force, mut p_load, mut p_motor, mut w) = (vec![], 0.0, 0.0, 0.0);
    for k in 0..steps {
        d.do_step(&u, k as f64 * h, h).unwrap();
        let t = (k + 1) as f64 * h;
        if t > 2.0 {
            force.push(out(&d, "stage[1].force", &u));
        }
        if t > 3.5 {
            p_load += out(&d, "shaft[5].tau_b", &u) * out(&d, "load.w", &u);
            p_motor += -out(&d, "shaft[1].tau_a", &u) * out(&d, "motor.w", &u);
            w = out(&d, "motor.w", &u);
        }
    }
    let peak = (0..=80)
        .map(|j| amplitude(&force, h, 600.0 + 0.5 * j as f64))
        .fold(0.0, f64::max);
    (p_load / p_motor, peak, w)
}

/// (c) Sliding friction (constant mu = 0.05) on every stage of the seed 000 start-up.
#[test]
fn seed000_startup_with_sliding_friction() {
    let (eff0, peak0, w0) = seed000_run(0.0);
    let (eff2, peak2, w2) = seed000_run(2.0);
    eprintln!(
        "seed 000 at nominal speed: efficiency {eff2:.5} with mu = 0.05 (frictionModel 0: {eff0:.5}), motor speed {w2:.3} rad/s ({w0:.3}); stage[1].force 600-640 Hz peak amplitude {peak2:.4e} N vs {peak0:.4e} N ({:+.2} %)",
        100.0 * (peak2 / peak0 - 1.0)
    );
    assert!(eff2 < eff0 && eff2 > 0.8, "{eff2} vs {eff0}");
    assert!(peak0 > 0.0 && peak2 > 0.0);
}

/// (d) The defaults as they were: the default drive has no losses, the chain's 40 states and
/// outputs equal to a run with every group E row set to its start value; a drive whose only
/// losses are drag of coefficient 0 (`frictionModel = 3`) runs as without losses.
#[test]
fn defaults_and_vanishing_losses_are_unchanged() {
    let u = inputs();
    let v0 = defaults();
    let mut v1 = v0.clone();
    for i in 1..=MAX_STAGES {
        let map = mesh_map(i);
        for m in mv::E_START..mv::E_END {
            let r = map.vr(m) as usize;
            v1[r] = TABLE[r].start.unwrap_or(0.0);
        }
    }
    let run = |v: &[f64], steps: usize| {
        let mut d = Drivetrain::initialize(v, &u, 0.0, None).unwrap();
        assert!(matches!(d.integ, Integ::Chain(_)));
        assert_eq!(d.sys.loss_state, NO_LOSS_STATE);
        let mut outs = vec![];
        for k in 0..steps {
            d.do_step(&u, k as f64 * 1e-4, 1e-4).unwrap();
            outs.push(d.out.clone());
        }
        outs
    };
    let (a, b) = (run(&v0, 200), run(&v1, 200));
    assert!(a
        .iter()
        .zip(&b)
        .all(|(x, y)| x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits())));
    // frictionModel 3 with no drag against 0: the seed 000 drive and a loaded 2-stage drive
    // on massless shafts.
    let mut v2 = bare_drive(2, 1.0);
    set(&mut v2, "w_start", 100.0);
    let cases = [(defaults(), inputs()), (v2, torques(20.0, -300.0))];
    for (v, u) in cases {
        let mut v3 = v.clone();
        for i in 1..=4 {
            set(&mut v3, &format!("stage[{i}].mesh.frictionModel"), 3.0);
        }
        let mut d0 = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        let mut d3 = Drivetrain::initialize(&v3, &u, 0.0, None).unwrap();
        assert!(matches!(d3.integ, Integ::Chain(_)));
        let mut worst: f64 = 0.0;
        for k in 0..500 {
            d0.do_step(&u, k as f64 * 1e-4, 1e-4).unwrap();
            d3.do_step(&u, k as f64 * 1e-4, 1e-4).unwrap();
            let (y0, y3) = (d0.integ.y(), d3.integ.y());
            let (_, w0) = d0.sys.kinematics(&y0);
            let (_, w3) = d3.sys.kinematics(&y3);
            for (a, b) in w0.iter().zip(&w3) {
                worst = worst.max((a - b).abs() / a.abs().max(1e-300));
            }
            assert_eq!(out(&d3, "loss.power", &u), 0.0);
            assert_eq!(out(&d3, "loss.energy", &u), 0.0);
        }
        eprintln!("frictionModel 3 without drag vs 0: largest relative speed difference {worst:e}");
        assert!(worst <= 1e-12, "{worst}");
    }
}

/// Model Exchange with losses is refused, naming the variable (planetary stages:
/// [`super::planetary_friction_tests`]).
#[test]
fn model_exchange_with_losses_is_refused() {
    let mut v = bare_drive(2, 1.0);
    set(&mut v, "stage[2].mesh.frictionModel", 2.0);
    let d = Drivetrain::initialize(&v, &inputs(), 0.0, None).unwrap();
    use crate::models::exchange::Exchange;
    let e = d.refusal().expect("refused in Model Exchange");
    assert!(e.to_string().contains("stage[2].mesh.frictionModel"), "{e}");
}
