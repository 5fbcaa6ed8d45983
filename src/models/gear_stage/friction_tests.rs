//! GearStage runs with mesh friction and gear losses, and with the load-dependent Hertzian
//! contact (the laws themselves are unit-tested in [`crate::physics::friction`]).
use super::tests::{defaults, inputs};
use super::*;
use crate::physics::friction::{ohlendorf_loss_factor, palmgren_deflection};
use std::f64::consts::TAU;

const W0: f64 = 151.843_644_923_506_67;

fn with(changes: &[(u32, f64)]) -> Vec<f64> {
    let mut v = defaults();
    for &(r, x) in changes {
        v[r as usize] = x;
    }
    v
}

/// A smooth mesh at speed: constant stiffness, no transmission error, `startInEquilibrium`.
fn smooth(extra: &[(u32, f64)]) -> Vec<f64> {
    let mut c = vec![
        (vr::STIFFNESS_MODEL, 1.0),
        (vr::TE_AMPLITUDE, 0.0),
        (vr::W_A_START, W0),
        (vr::START_EQ, 1.0),
    ];
    c.extend_from_slice(extra);
    with(&c)
}

fn out(m: &GearStage, v: u32, u: &[InputSignal]) -> f64 {
    m.output(v, u)
}

/// Runs `steps` steps of `h` from 0; calls `each` after every step.
fn run(
    v: &[f64],
    u: &[InputSignal],
    h: f64,
    steps: usize,
    mut each: impl FnMut(&GearStage),
) -> GearStage {
    let mut m = GearStage::initialize(v, u, 0.0, None).unwrap();
    each(&m);
    for i in 0..steps {
        m.do_step(u, i as f64 * h, h).unwrap();
        each(&m);
    }
    m
}

#[test]
fn efficiency_loss_is_one_minus_eta_of_the_transmitted_power_in_both_directions() {
    let (eta_ab, eta_ba) = (0.97, 0.9);
    let (ra, rb) = (defaults::RB_A, defaults::RB_B);
    let f0 = 79.0 / ra;
    // a drives: tau_a = rb_a F, tau_b = -eta rb_b F; b drives on the back flank (F = -f0):
    // tau_b = rb_b f0, tau_a = -eta rb_a f0.
    for (dir, tau_a, tau_b, eta) in [
        ("a drives", ra * f0, -eta_ab * rb * f0, eta_ab),
        ("b drives", -eta_ba * ra * f0, rb * f0, eta_ba),
    ] {
        let v = smooth(&[
            (vr::FRICTION_MODEL, 1.0),
            (vr::ETA, eta_ab),
            (vr::ETA_REVERSE, eta_ba),
        ]);
        let u = inputs(tau_a, tau_b);
        let m = run(&v, &u, 1e-3, 40, |_| {});
        // The transmitted power: what the driving flange puts in.
        let p_in = if tau_a > 0.0 {
            tau_a * out(&m, vr::W_A, &u)
        } else {
            tau_b * out(&m, vr::W_B, &u)
        };
        let ratio = out(&m, vr::LOSS_POWER, &u) / p_in;
        assert!(
            (ratio - (1.0 - eta)).abs() < 1e-6,
            "{dir}: loss/transmitted = {ratio}, 1 - eta = {}",
            1.0 - eta
        );
        // Steady: the speed holds.
        assert!((out(&m, vr::W_A, &u) - W0).abs() < 1e-6 * W0, "{dir}");
    }
}

/// The seed 003 gear at 5 % of rated load with 50 um of transmission error (the
/// `light_rattle` scenario): the teeth leave the drive flank in every mesh cycle and rattle
/// on both flanks, so the power flow through the mesh reverses at every impact.
fn rattle(extra: &[(u32, f64)]) -> (Vec<f64>, Vec<InputSignal>) {
    let mut c = vec![
        (vr::W_A_START, W0),
        (vr::START_EQ, 1.0),
        (vr::TE_AMPLITUDE, 5e-5),
    ];
    c.extend_from_slice(extra);
    (
        with(&c),
        inputs(3.951_433_069_867_746_5, -23.990_843_638_482_744),
    )
}

/// `(impacts, solver steps)` of the rattle run, and the largest audit residual relative
/// to the turnover.
fn rattle_run(extra: &[(u32, f64)]) -> (f64, f64, f64) {
    let (v, u) = rattle(extra);
    let mut s0 = None;
    let (mut worst, mut turnover) = (0.0f64, 0.0f64);
    let m = run(&v, &u, 1e-4, 1000, |m| {
        let e = |r| out(m, r, &u);
        let stored = e(vr::E_STORED);
        let s0 = *s0.get_or_insert(stored);
        let (inp, exc, diss, loss) = (
            e(vr::E_INPUT),
            e(vr::E_EXCITATION),
            e(vr::E_DISSIPATED),
            e(vr::LOSS_ENERGY),
        );
        worst = worst.max((inp + exc - diss - loss - (stored - s0)).abs());
        turnover = turnover.max(inp.abs() + exc.abs() + diss.abs() + loss.abs());
    });
    (
        out(&m, vr::IMPACTS, &u),
        out(&m, vr::STEPS, &u),
        worst / turnover,
    )
}

#[test]
fn energy_audit_closes_with_every_friction_model_and_damping_law() {
    let models: Vec<(&str, Vec<(u32, f64)>)> = vec![
        (
            "efficiency",
            vec![(vr::FRICTION_MODEL, 1.0), (vr::ETA, 0.95)],
        ),
        (
            "sliding, constant mu",
            vec![(vr::FRICTION_MODEL, 2.0), (vr::MU, 0.08)],
        ),
        (
            "sliding, Benedict-Kelley",
            vec![(vr::FRICTION_MODEL, 2.0), (vr::MU_MODEL, 2.0)],
        ),
        (
            "drag",
            vec![
                (vr::FRICTION_MODEL, 3.0),
                (vr::FRICTION_MODEL + 10, 0.01),
                (vr::FRICTION_MODEL + 11, 0.2),
                (vr::FRICTION_MODEL + 12, 1e-5),
                (vr::FRICTION_MODEL + 13, 0.05),
                (vr::FRICTION_MODEL + 14, 1.0),
                (vr::FRICTION_MODEL + 15, 1e-3),
            ],
        ),
    ];
    let laws: Vec<(&str, Vec<(u32, f64)>)> = vec![
        ("linear", vec![]),
        ("polynomial", vec![(vr::K2, 2e4), (vr::K3, 1e5)]),
        ("parabolic", vec![(vr::DAMPING_MODEL, 2.0), (vr::C2, 0.5)]),
        ("exponential", vec![(vr::DAMPING_MODEL, 3.0), (vr::C2, 1.0)]),
        ("restitution", vec![(vr::DAMPING_MODEL, 4.0)]),
    ];
    for (mname, mc) in &models {
        for (lname, lc) in &laws {
            // At rtol 1e-10: the audit's residual is the solver's error (2.6e-7 of the
            // turnover at the default 1e-8 without any loss, in this rattle).
            let c: Vec<_> = mc
                .iter()
                .chain(lc.iter())
                .copied()
                .chain([(vr::RTOL, 1e-10)])
                .collect();
            let (impacts, _, rel) = rattle_run(&c);
            assert!(impacts > 0.0, "{mname}/{lname}: no rattle");
            assert!(rel < 1e-8, "{mname}/{lname}: audit residual {rel:e}");
        }
    }
    // With Palmgren's contact (stiffness model 7) too, with DOP853 at rtol 1e-12: its force
    // has an infinite curvature at zero load, so the onsets and separations converge slowly
    // (1.2e-7 with DOPRI5 at 1e-10). Kelvin-Voigt contact (`noPulling` off) and the default
    // `noPulling`, whose clamped regime releases the spring energy into `energy.dissipated`
    // up to the separation (the step bound of `MeshCoupling::separation_bound`; without it
    // 1.1e-7 of the turnover).
    for (name, c) in [
        (
            "Palmgren, noPulling",
            vec![
                (vr::STIFFNESS_MODEL, 7.0),
                (vr::RTOL, 1e-12),
                (vr::SOLVER_METHOD, 2.0),
            ],
        ),
        (
            "Palmgren",
            vec![
                (vr::STIFFNESS_MODEL, 7.0),
                (vr::NO_PULLING, 0.0),
                (vr::RTOL, 1e-12),
                (vr::SOLVER_METHOD, 2.0),
            ],
        ),
        (
            "Palmgren + sliding",
            vec![
                (vr::STIFFNESS_MODEL, 7.0),
                (vr::NO_PULLING, 0.0),
                (vr::FRICTION_MODEL, 2.0),
                (vr::RTOL, 1e-12),
                (vr::SOLVER_METHOD, 2.0),
            ],
        ),
    ] {
        let (impacts, _, rel) = rattle_run(&c);
        assert!(
            impacts > 0.0 && rel < 1e-8,
            "{name}: {rel:e}, {impacts} impacts"
        );
    }
}

#[test]
fn rattle_with_efficiency_neither_sticks_nor_chatters() {
    let (i1, s1, _) = rattle_run(&[]);
    let (i2, s2, _) = rattle_run(&[
        (vr::FRICTION_MODEL, 1.0),
        (vr::ETA, 0.95),
        (vr::ETA_REVERSE, 0.95),
    ]);
    // The efficiency model adds no discrete state: the impacts and the solver's work stay
    // of the lossless run's order (a stuck or chattering mode would multiply the steps).
    eprintln!("impacts {i1} -> {i2}, steps {s1} -> {s2}");
    assert!(i1 > 10.0 && i2 > 10.0, "{i1} {i2}");
    assert!((i2 / i1 - 1.0).abs() < 0.5, "impacts {i1} -> {i2}");
    assert!(s2 < 1.5 * s1, "steps {s1} -> {s2}");
}

/// Mean over a mesh cycle of `sum_j share_j sgn(Y_j) X(Y_j)` for the arm `X(Y) = x_p + sign *
/// Y p_b` (midpoint rule, `n` points): the mean friction torque per `mu F`.
fn mean_arm(eps: f64, eps1: f64, x_p: f64, p_b: f64, sign: f64, n: usize) -> f64 {
    let mut acc = 0.0;
    for i in 0..n {
        let s = (i as f64 + 0.5) / n as f64;
        let two = s + 1.0 < eps;
        let share = if two { 0.5 } else { 1.0 };
        for j in 0..1 + two as usize {
            let y = s + j as f64 - eps1;
            acc += share * y.signum() * (x_p + sign * y * p_b);
        }
    }
    acc / n as f64
}

#[test]
fn mean_sliding_loss_is_ohlendorfs() {
    // Heavy gears (inertias in the ratio of the radii squared, no mesh damping): the speeds
    // and the mesh force hold over the run, the friction torques' ripple being far above
    // the mesh mode (0.4 Hz; the force ripple is ~1e-7 of the load), so the mean loss is
    // that of a constant load. Friction shifts that load from tau_a/rb_a (the mean friction
    // torques enter the torque balance), so the run starts at the shifted static load,
    // `F = (rb_a tau_a/J_a - rb_b tau_b/J_b)/(rb_a^2/J_a + rb_b^2/J_b + mu (rb_a A_a/J_a -
    // rb_b A_b/J_b))` with the mean arms `A` over the cycle, and the transmitted power is the
    // mean of F rb_a w_a over the run.
    let (ra, rb) = (defaults::RB_A, defaults::RB_B);
    let (mu, eps, eps1) = (0.06, 1.569, 0.7);
    let (ja, jb) = (2e5, 2e5 * (rb / ra).powi(2));
    let f0 = 2000.0;
    let (tau_a, tau_b) = (ra * f0, -rb * f0);
    let tan_a = crate::models::mesh::rows::DEG20.tan();
    let p_b = TAU * ra / 14.0;
    let a_a = mean_arm(eps, eps1, ra * tan_a, p_b, 1.0, 1 << 20);
    let a_b = mean_arm(eps, eps1, rb * tan_a, p_b, -1.0, 1 << 20);
    let f = (ra * tau_a / ja - rb * tau_b / jb)
        / (ra * ra / ja + rb * rb / jb + mu * (ra * a_a / ja - rb * a_b / jb));
    let b = 0.5 * crate::models::mesh::rows::defaults::BACKLASH;
    let v = smooth(&[
        (vr::J_A, ja),
        (vr::J_B, jb),
        (vr::D, 0.0),
        (vr::START_EQ, 0.0),
        (vr::DELTA_START, f / 5.03e8 + b),
        (vr::FRICTION_MODEL, 2.0),
        (vr::MU, mu),
        (vr::CONTACT_RATIO, eps),
        (vr::APPROACH_RATIO, eps1),
    ]);
    let u = inputs(tau_a, tau_b);
    let cycle = TAU / (14.0 * W0);
    let (n, per) = (40, 32);
    let mut p = vec![];
    let m = run(&v, &u, cycle / per as f64, n * per, |m| {
        p.push(out(m, vr::FORCE, &u) * ra * out(m, vr::W_A, &u));
    });
    // Trapezoidal mean of the transmitted power.
    let p_in = (p.iter().sum::<f64>() - 0.5 * (p[0] + p[p.len() - 1])) / (p.len() - 1) as f64;
    let mean = out(&m, vr::LOSS_ENERGY, &u) / (n as f64 * cycle);
    let want = mu * p_in * ohlendorf_loss_factor(14.0, 85.0, eps1, eps - eps1);
    assert!(
        (mean / want - 1.0).abs() < 1e-6,
        "mean loss {mean} W vs Ohlendorf {want} W ({:e})",
        mean / want - 1.0
    );
}

#[test]
fn friction_reverses_at_the_pitch_point() {
    let (eps, eps1, mu) = (1.569, 0.7, 0.05);
    let v = smooth(&[
        (vr::FRICTION_MODEL, 2.0),
        (vr::MU, mu),
        (vr::CONTACT_RATIO, eps),
        (vr::APPROACH_RATIO, eps1),
    ]);
    let ra = defaults::RB_A;
    let f0 = 79.0 / ra;
    let u = inputs(79.0, -79.0 * defaults::RB_B / ra);
    let (mut single, mut double) = (0, 0);
    run(&v, &u, 1.7e-5, 400, |m| {
        let s = (out(m, vr::PHASE, &u) / TAU).rem_euclid(1.0);
        let fr = out(m, vr::FRICTION, &u);
        let f = out(m, vr::FORCE, &u);
        if (s - eps1).abs() < 1e-3 || s < 1e-3 || (s - (eps - 1.0)).abs() < 1e-3 {
            return; // at a boundary
        }
        if s < eps - 1.0 {
            // Two pairs, one on each side of the pitch point: their friction forces cancel.
            assert!(fr.abs() < 1e-6 * f0, "s = {s}: {fr}");
            double += 1;
        } else {
            // One pair: mu F, against the approach before the pitch point.
            let want = mu * f * (s - eps1).signum();
            assert!((fr - want).abs() < 1e-9 * f0, "s = {s}: {fr} vs {want}");
            single += 1;
        }
    });
    assert!(single > 100 && double > 50, "{single} {double}");
}

#[test]
fn palmgren_static_deflection_matches_the_formula_over_loads() {
    let l = 0.02;
    let b = 0.5 * crate::models::mesh::rows::defaults::BACKLASH;
    for (i, torque) in [5.0, 79.0, 400.0, 2000.0].into_iter().enumerate() {
        // Single-pair zone (phase0 in [eps - 1, 1)) and double-pair zone (phase0 = 0.2).
        let s = if i % 2 == 0 { 0.8 } else { 0.2 };
        let pairs = if s < 1.569 - 1.0 { 2.0 } else { 1.0 };
        let v = smooth(&[
            (vr::STIFFNESS_MODEL, 7.0),
            (vr::TOOTH_WIDTH, l),
            (vr::PHASE0, TAU * s),
            (vr::EXCITATION, 2.0),
            (vr::W_REF, 1e-9),
        ]);
        let ra = defaults::RB_A;
        let u = inputs(torque, -torque * defaults::RB_B / ra);
        let m = run(&v, &u, 1e-4, 10, |_| {});
        let f = torque / ra;
        let want = palmgren_deflection(f / pairs, l) + b;
        let got = out(&m, vr::DELTA, &u);
        assert!(
            (got / want - 1.0).abs() < 1e-6,
            "{torque} N.m: delta {got} vs Palmgren {want}"
        );
        assert!((out(&m, vr::FORCE, &u) / f - 1.0).abs() < 1e-6);
    }
}

#[test]
fn bad_friction_values_are_refused_by_name() {
    let cases = [
        (vr::ETA, 0.0, "friction.eta"),
        (vr::ETA, 1.2, "friction.eta"),
        (vr::ETA_REVERSE, f64::NAN, "friction.etaReverse"),
        (vr::MU, -0.1, "friction.mu"),
        (vr::APPROACH_RATIO, 1.8, "friction.approachRatio"),
        (vr::FRICTION_MODEL, 4.0, "mesh.frictionModel"),
    ];
    for (row, value, name) in cases {
        let model = if name == "mesh.frictionModel" {
            4.0
        } else {
            2.0
        };
        let v = with(&[(vr::FRICTION_MODEL, model), (row, value)]);
        let e = GearStage::initialize(&v, &inputs(0.0, 0.0), 0.0, None).unwrap_err();
        assert_eq!(e.variable.as_deref(), Some(name), "{row} = {value}: {e:?}");
    }
}

#[test]
fn model_exchange_refuses_losses_by_name() {
    let v = with(&[(vr::FRICTION_MODEL, 1.0)]);
    let m = GearStage::initialize(&v, &inputs(0.0, 0.0), 0.0, None).unwrap();
    let e = m.exchange().unwrap().refusal().expect("refused");
    assert_eq!(e.variable.as_deref(), Some("mesh.frictionModel"));
    let m = GearStage::initialize(&defaults(), &inputs(0.0, 0.0), 0.0, None).unwrap();
    assert!(m.exchange().unwrap().refusal().is_none());
}
