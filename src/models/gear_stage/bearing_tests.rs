//! Flexible bearings (seed 002 3-DOF model) in GearStage runs.
use super::tests::{defaults, inputs};
use super::*;
use crate::physics::bearings::{natural_frequencies, Bearing};
use std::f64::consts::TAU;

fn with_bearings(v: &mut [f64], c: f64) {
    v[vr::BEARINGS as usize] = 1.0;
    v[vr::BA_C as usize] = c;
    v[vr::BB_C as usize] = c;
}

/// Outputs `vrs` at every `h` up to `stop`.
fn run(v: &[f64], u: &[InputSignal], stop: f64, h: f64, vrs: &[u32]) -> Vec<Vec<f64>> {
    let mut m = GearStage::initialize(v, u, 0.0, None).unwrap();
    let n = (stop / h).round() as usize;
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        assert_eq!(m.do_step(u, i as f64 * h, h).unwrap(), StepEnd::Complete);
        out.push(vrs.iter().map(|&r| m.output(r, u)).collect());
    }
    out
}

/// The loaded run-up of the energy test: backlash, TE, Fourier stiffness, damping in the gap.
fn loaded() -> (Vec<f64>, Vec<InputSignal>) {
    let mut v = defaults();
    v[vr::D_GAP as usize] = 50.0;
    v[vr::W_A_START as usize] = 100.0;
    let tau = 79.0;
    (v, inputs(tau, -0.6 * tau * defaults::RB_B / defaults::RB_A))
}

#[test]
fn rigid_is_the_default_and_its_bearing_outputs_are_zero() {
    let (v, u) = loaded();
    let m = GearStage::initialize(&v, &u, 0.0, None).unwrap();
    assert!(matches!(m, GearStage::Rigid(_)));
    for r in vr::BA_FORCE..=vr::BB_Y {
        assert_eq!(m.output(r, &u), 0.0);
    }
}

#[test]
fn very_stiff_bearings_converge_to_the_rigid_run() {
    // Loaded run-up in contact (1 um of TE, below the 4.8 um static deflection), so the
    // trajectories are smooth and comparable point by point.
    let (mut v, u) = loaded();
    v[vr::TE_AMPLITUDE as usize] = 1e-6;
    v[vr::START_EQ as usize] = 1.0;
    let outs = [vr::W_A, vr::DELTA, vr::FORCE, vr::W_B];
    let rigid = run(&v, &u, 0.02, 1e-3, &outs);
    let dev = |c: f64| {
        let mut vb = v.clone();
        with_bearings(&mut vb, c);
        let r = run(&vb, &u, 0.02, 1e-3, &outs);
        // Largest deviation of each output relative to its range in the rigid run.
        (0..outs.len())
            .map(|j| {
                let scale = rigid.iter().map(|o| o[j].abs()).fold(0.0, f64::max);
                r.iter()
                    .zip(&rigid)
                    .map(|(a, b)| (a[j] - b[j]).abs())
                    .fold(0.0, f64::max)
                    / scale
            })
            .fold(0.0, f64::max)
    };
    let (d10, d11, d12) = (dev(1e10), dev(1e11), dev(1e12));
    println!("deviation from rigid: c=1e10 {d10:.2e}, 1e11 {d11:.2e}, 1e12 {d12:.2e}");
    // The bearing compliance 1/c adds to the mesh compliance: the deviation falls ~ 1/c.
    assert!(d11 < 0.3 * d10 && d12 < 0.3 * d11, "{d10} {d11} {d12}");
    assert!(d12 < 1e-2, "{d12}");
}

#[test]
fn energy_balance_closes_with_bearings() {
    let (mut v, u) = loaded();
    with_bearings(&mut v, 1e9);
    let outs = super::tests::ENERGY_OUTPUTS;
    let r = run(&v, &u, 0.05, 1e-4, &outs);
    let e0 = GearStage::initialize(&v, &u, 0.0, None)
        .unwrap()
        .output(vr::E_STORED, &u);
    let turnover = r
        .iter()
        .map(|o| o[0].abs() + o[1].abs() + o[2].abs())
        .fold(0.0, f64::max);
    let worst = r
        .iter()
        .map(|o| (o[0] + o[1] - o[2] - (o[3] - e0)).abs())
        .fold(0.0, f64::max);
    println!(
        "balance {:.2e} of {turnover:.3e} J, {} impacts",
        worst / turnover,
        r.last().unwrap()[4]
    );
    assert!(worst < 1e-6 * turnover, "{}", worst / turnover);
    // The bearing dampers dissipate too: more than the mesh alone in the rigid run? At least
    // dissipation never decreases.
    assert!(r.windows(2).all(|w| w[1][2] >= w[0][2] - 1e-15));
    assert!(r.last().unwrap()[4] >= 1.0, "the run rattles");
}

#[test]
fn equilibrium_start_deflects_the_bearings_by_the_static_force() {
    let mut v = defaults();
    with_bearings(&mut v, 2e9);
    v[vr::START_EQ as usize] = 1.0;
    v[vr::TE_AMPLITUDE as usize] = 0.0;
    v[vr::STIFFNESS_MODEL as usize] = 1.0;
    let tau_a = 79.0;
    let u = inputs(tau_a, -tau_a * defaults::RB_B / defaults::RB_A);
    let mut m = GearStage::initialize(&v, &u, 0.0, None).unwrap();
    let f0 = tau_a / defaults::RB_A;
    for _ in 0..2 {
        assert!((m.output(vr::FORCE, &u) - f0).abs() < 1e-6 * f0);
        // Both bearings carry the mesh force (pinion pushed back, wheel forward).
        assert!((m.output(vr::BA_FORCE, &u) + f0).abs() < 1e-6 * f0);
        assert!((m.output(vr::BB_FORCE, &u) - f0).abs() < 1e-6 * f0);
        assert!((m.output(vr::BA_Y, &u) + f0 / 2e9).abs() < 1e-6 * f0 / 2e9);
        m.do_step(&u, 0.0, 0.02).unwrap();
    }
}

/// Amplitude of the fundamental at `w` of `x(t)` sampled at `t0 + i*dt` (projection on
/// `cos`, `sin` over whole periods).
fn fundamental(x: &[f64], t0: f64, dt: f64, w: f64) -> f64 {
    let (mut c, mut s) = (0.0, 0.0);
    for (i, v) in x.iter().enumerate() {
        let t = t0 + i as f64 * dt;
        c += v * (w * t).cos();
        s += v * (w * t).sin();
    }
    2.0 * (c * c + s * s).sqrt() / x.len() as f64
}

/// Parameters of the sweep: balanced preload (teeth on the drive flank throughout), constant
/// stiffness, light damping, a 0.1 um TE at order 14, time-driven.
struct Sweep {
    v: Vec<f64>,
    u: Vec<InputSignal>,
    ba: Bearing,
    bb: Bearing,
}

fn sweep_case() -> Sweep {
    let mut v = defaults();
    let ba = Bearing {
        c: 2.5e9,
        d: 0.0,
        m: 1.8,
    };
    let bb = Bearing {
        c: 1e9,
        d: 0.0,
        m: 49.6,
    };
    let ba = Bearing {
        d: 0.01 * 2.0 * (ba.c * ba.m).sqrt(),
        ..ba
    };
    let bb = Bearing {
        d: 0.01 * 2.0 * (bb.c * bb.m).sqrt(),
        ..bb
    };
    v[vr::BEARINGS as usize] = 1.0;
    (
        v[vr::BA_C as usize],
        v[vr::BA_D as usize],
        v[vr::BA_M as usize],
    ) = (ba.c, ba.d, ba.m);
    (
        v[vr::BB_C as usize],
        v[vr::BB_D as usize],
        v[vr::BB_M as usize],
    ) = (bb.c, bb.d, bb.m);
    v[vr::STIFFNESS_MODEL as usize] = 1.0;
    v[vr::D as usize] = 444.0; // zeta ~ 0.01 of the mesh alone
    v[vr::START_EQ as usize] = 1.0;
    v[vr::EXCITATION as usize] = 2.0;
    v[vr::TE_AMPLITUDE as usize] = 1e-7;
    let tau_a = 79.0;
    let u = inputs(tau_a, -tau_a * defaults::RB_B / defaults::RB_A);
    Sweep { v, u, ba, bb }
}

/// Steady-state amplitudes of `mesh.force`, `bearing_a.y`, `bearing_b.y` at the excitation
/// frequency `f` \[Hz\] (TE order 14: `w_ref = 2 pi f / 14`).
fn response(s: &Sweep, f: f64) -> [f64; 3] {
    let mut v = s.v.clone();
    v[vr::W_REF as usize] = TAU * f / 14.0;
    let period = 1.0 / f;
    let dt = period / 32.0;
    // Settle for 400 periods at zeta ~ 0.01 (transient e^{-zeta w t} < 1e-10), then record 20.
    let settle = 400.0 * period;
    let mut m = GearStage::initialize(&v, &s.u, 0.0, None).unwrap();
    m.do_step(&s.u, 0.0, settle).unwrap();
    let mut rec = [vec![], vec![], vec![]];
    let mut t = settle;
    for _ in 0..(20 * 32) {
        m.do_step(&s.u, t, dt).unwrap();
        t += dt;
        for (j, r) in [vr::FORCE, vr::BA_Y, vr::BB_Y].iter().enumerate() {
            rec[j].push(m.output(*r, &s.u));
        }
    }
    let w = TAU * f;
    [0, 1, 2].map(|j| fundamental(&rec[j], settle + dt, dt, w))
}

/// The response peaks of a stepped-sine sweep from `f_lo` to `f_hi` of each output: local
/// maxima on a 2 % grid that stand out (20 % above the lower neighbour, 1 % of the output's
/// largest response), each refined by
/// golden-section search on that output to 1e-5 relative.
fn peaks(s: &Sweep, f_lo: f64, f_hi: f64) -> Vec<(usize, f64)> {
    let n = ((f_hi / f_lo).ln() / 1.02f64.ln()).ceil() as usize;
    let grid: Vec<f64> = (0..=n).map(|i| f_lo * 1.02f64.powi(i as i32)).collect();
    let amp: Vec<[f64; 3]> = grid.iter().map(|&f| response(s, f)).collect();
    let mut out = vec![];
    for j in 0..3 {
        for i in 1..n {
            let (l, c, r) = (amp[i - 1][j], amp[i][j], amp[i + 1][j]);
            // Far from its resonances an output barely moves (1e-6 of its peak and less) and
            // the solver's tolerance shows as ripple: only peaks above 1 % of the largest count.
            let top = amp.iter().map(|a| a[j]).fold(0.0, f64::max);
            if c >= l && c >= r && c > 1.2 * l.min(r) && c > 0.01 * top {
                let (mut a, mut b) = (grid[i - 1], grid[i + 1]);
                let g = 0.5 * (5f64.sqrt() - 1.0);
                while b - a > 1e-5 * a {
                    let (x1, x2) = (b - g * (b - a), a + g * (b - a));
                    if response(s, x1)[j] > response(s, x2)[j] {
                        b = x2;
                    } else {
                        a = x1;
                    }
                }
                out.push((j, 0.5 * (a + b)));
            }
        }
    }
    out
}

/// The natural frequencies of the linearised 3-DOF model (nalgebra's symmetric
/// eigen-solver) are the resonances of the simulated model: a stepped-sine sweep of the TE
/// excitation from 400 Hz to 9 kHz, small amplitude about a preloaded contact, has response
/// peaks (in the mesh force or a bearing displacement) within 1 % of each natural frequency,
/// and no other peak.
#[test]
fn linearised_natural_frequencies_match_the_peaks_of_a_frequency_sweep() {
    let s = sweep_case();
    let f = natural_frequencies(
        defaults::J_A,
        defaults::RB_A,
        defaults::J_B,
        defaults::RB_B,
        5.03e8,
        &s.ba,
        &s.bb,
    )
    .unwrap();
    println!("natural frequencies (nalgebra eigen-solver): {f:.2?} Hz");
    let found = peaks(&s, 400.0, 9000.0);
    println!("sweep peaks (output, Hz; 0 mesh.force, 1 bearing_a.y, 2 bearing_b.y): {found:.2?}");
    for fi in f {
        let best = found
            .iter()
            .map(|p| (p.1 - fi).abs() / fi)
            .fold(f64::INFINITY, f64::min);
        assert!(
            best < 0.01,
            "no sweep peak within 1 % of {fi} Hz: {found:?}"
        );
    }
    for p in &found {
        assert!(
            f.iter().any(|fi| (p.1 - fi).abs() < 0.01 * fi),
            "peak {p:?} is no natural frequency {f:?}"
        );
    }
}

/// The natural frequencies printed in modelDescription/GearStage.md are the eigen-solver's.
#[test]
fn documented_natural_frequencies_are_the_eigen_solvers() {
    let doc = include_str!("../../../modelDescription/GearStage.md");
    let fmt = |f: f64| format!("{f:.1}");
    let v = defaults();
    let default = [
        Bearing {
            c: v[vr::BA_C as usize],
            d: v[vr::BA_D as usize],
            m: v[vr::BA_M as usize],
        },
        Bearing {
            c: v[vr::BB_C as usize],
            d: v[vr::BB_D as usize],
            m: v[vr::BB_M as usize],
        },
    ];
    let s = sweep_case();
    let freqs = |a: &Bearing, b: &Bearing| {
        natural_frequencies(
            defaults::J_A,
            defaults::RB_A,
            defaults::J_B,
            defaults::RB_B,
            5.03e8,
            a,
            b,
        )
        .unwrap()
    };
    let fd = freqs(&default[0], &default[1]);
    let fs = freqs(&s.ba, &s.bb);
    let m_red =
        crate::physics::reduced_mass(defaults::J_A, defaults::RB_A, defaults::J_B, defaults::RB_B);
    let rigid = (5.03e8 / m_red).sqrt() / TAU;
    let row = |f: [f64; 3]| format!("| {} | {} | {} |", fmt(f[0]), fmt(f[1]), fmt(f[2]));
    println!(
        "defaults {} sweep {} rigid {}",
        row(fd),
        row(fs),
        fmt(rigid)
    );
    assert!(doc.contains(&row(fd)), "defaults {}", row(fd));
    assert!(doc.contains(&row(fs)), "sweep case {}", row(fs));
    assert!(doc.contains(&format!("= {} Hz", fmt(rigid))));
}
