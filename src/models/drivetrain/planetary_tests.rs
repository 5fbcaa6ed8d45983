//! Planetary stages in the Drivetrain (`stage[i].type = 2`): Willis' ratio, an independent
//! integration of the set, the static start with its load sharing, the refused values, and
//! the default drive's integrator.
use super::tests::{bare_drive, set};
use super::*;
use std::f64::consts::PI;

const Z: (f64, f64, f64) = (20.0, 31.0, 82.0);
const MODULE: f64 = 3e-3;
const ALPHA: f64 = 20.0 * PI / 180.0;
const J_S: f64 = 4e-4;
const J_C: f64 = 5e-2;
const J_P: f64 = 1.5e-3;
const M_P: f64 = 1.5;
const J_MOTOR: f64 = 2e-3;
const J_LOAD: f64 = 0.4;
const N_PL: usize = 3;

fn inputs_with(motor_tau: f64, load_tau: f64) -> Vec<InputSignal> {
    let mut u = super::tests::inputs();
    u[0].value = motor_tau;
    u[1].value = load_tau;
    u
}

/// Mesh block `prefix` (`stage[1].` or `stage[1].ringMesh.`): Fourier stiffness `k` with a
/// first harmonic `k1`, no transmission error, half gap `backlash/2`, linear damping `d`,
/// the force pulling as well (`noPulling` off).
fn mesh(v: &mut [f64], prefix: &str, k: f64, k1: f64, backlash: f64, d: f64) {
    set(v, &format!("{prefix}mesh.stiffnessModel"), 2.0);
    set(v, &format!("{prefix}mesh.k_mean"), k);
    for j in 1..=8 {
        set(
            v,
            &format!("{prefix}mesh.k_cos[{j}]"),
            if j == 1 { k1 } else { 0.0 },
        );
        set(v, &format!("{prefix}mesh.k_sin[{j}]"), 0.0);
        set(v, &format!("{prefix}te.amplitude[{j}]"), 0.0);
    }
    set(v, &format!("{prefix}backlash"), backlash);
    set(v, &format!("{prefix}mesh.d"), d);
    set(v, &format!("{prefix}mesh.noPulling"), 0.0);
}

/// One planetary stage (ring held, 3 planets, z = 20/31/82) between the motor rotor and the
/// driven machine on rigid shafts; `input` 1 sun, 2 carrier on the motor side.
fn planetary_drive(input: f64, k: f64, k1: f64, backlash: f64, d: f64) -> Vec<f64> {
    let mut v = bare_drive(1, 0.0);
    set(&mut v, "stage[1].type", 2.0);
    set(&mut v, "stage[1].N", N_PL as f64);
    set(&mut v, "stage[1].input", input);
    set(&mut v, "stage[1].z_a", Z.0);
    set(&mut v, "stage[1].z_b", Z.1);
    set(&mut v, "stage[1].z_r", Z.2);
    set(&mut v, "stage[1].geometry.module", MODULE);
    set(&mut v, "stage[1].geometry.pressureAngle", ALPHA);
    set(&mut v, "stage[1].geometry.helixAngle", 0.0);
    set(&mut v, "stage[1].J_s", J_S);
    set(&mut v, "stage[1].J_c", J_C);
    set(&mut v, "stage[1].J_p", J_P);
    set(&mut v, "stage[1].m_p", M_P);
    set(&mut v, "motor.J", J_MOTOR);
    set(&mut v, "load.J", J_LOAD);
    mesh(&mut v, "stage[1].", k, k1, backlash, d);
    mesh(&mut v, "stage[1].ringMesh.", k, k1, backlash, d);
    set(&mut v, "rtol", 1e-10);
    v
}

fn radii() -> (f64, f64, f64, f64) {
    let rb = |z: f64| MODULE * z * ALPHA.cos() / 2.0;
    (rb(Z.0), rb(Z.1), rb(Z.2), MODULE * (Z.0 + Z.1) / 2.0)
}

/// Willis' equation with stiff meshes: `w_s/w_c = 1 + z_r/z_s` to 1e-6, sun in and carrier
/// in, accelerating under unbalanced torques.
#[test]
fn planetary_stage_follows_willis() {
    let ratio = 1.0 + Z.2 / Z.0;
    for input in [1.0, 2.0] {
        let mut v = planetary_drive(input, 1e10, 0.0, 0.0, 2e4);
        set(&mut v, "w_start", 50.0);
        set(&mut v, "maxStep", 1e-5);
        // Net torque forwards at either end (the load is reflected by the ratio).
        let u = inputs_with(50.0, if input == 1.0 { -20.0 } else { -2.0 });
        let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        assert!(matches!(d.integ, Integ::Wide(_)));
        let h = 1e-3;
        for k in 0..20 {
            d.do_step(&u, k as f64 * h, h).unwrap();
        }
        let (wm, wl) = (d.output(vr::MOTOR_W, &u), d.output(vr::LOAD_W, &u));
        let (w_s, w_c) = if input == 1.0 { (wm, wl) } else { (wl, wm) };
        let err = (w_s / w_c - ratio).abs() / ratio;
        eprintln!(
            "input {input}: w_s/w_c = {}, relative error {err:e}",
            w_s / w_c
        );
        assert!(err < 1e-6, "{err}");
        assert!(wm > 50.0, "the drive accelerates");
    }
}

/// The set of the test drive in absolute angles `[phi_s, phi_c, phi_1.., w_s, w_c, w_1..]`,
/// written from the equations of Lin and Parker's rotational model with the ring held, mesh
/// phasing from Parker and Lin (2004) in closed form: sun mesh `n` at phase
/// `z_s (phi_s - phi_c - psi_n)`, ring mesh `n` at `z_r phi_c - 2 pi (gamma_rn + lag)` with
/// `gamma_rn = frac(-z_r psi_n/(2 pi))`, `lag = frac(z_p/2 - 1/2)`; `k = k_m + k_1
/// cos(phase)`, `F = k delta + d delta'`. Torques `t_in` on the motor-side member.
struct Reference {
    sun_input: bool,
    k: f64,
    k1: f64,
    d: f64,
    t_motor: f64,
    t_load: f64,
}

impl Reference {
    const NS: usize = 2 * (2 + N_PL);

    fn forces(&self, y: &[f64]) -> Vec<(f64, f64)> {
        let (rbs, rbp, rbr, _) = radii();
        let n = N_PL;
        let (ps, pc, ws, wc) = (y[0], y[1], y[2 + n], y[3 + n]);
        (0..n)
            .map(|i| {
                let psi = 2.0 * PI * i as f64 / n as f64;
                let (pn, wn) = (y[2 + i], y[4 + n + i]);
                let ds = rbs * (ps - pc) + rbp * (pn - pc);
                let dds = rbs * (ws - wc) + rbp * (wn - wc);
                let dr = -rbr * pc - rbp * (pn - pc);
                let ddr = -rbr * wc - rbp * (wn - wc);
                let ph_s = Z.0 * (ps - pc - psi);
                let gamma_r = (-Z.2 * psi / (2.0 * PI)).rem_euclid(1.0);
                let lag = (Z.1 / 2.0 - 0.5).rem_euclid(1.0);
                let ph_r = Z.2 * pc - 2.0 * PI * (gamma_r + lag);
                let fs = (self.k + self.k1 * ph_s.cos()) * ds + self.d * dds;
                let fr = (self.k + self.k1 * ph_r.cos()) * dr + self.d * ddr;
                (fs, fr)
            })
            .collect()
    }

    fn rhs(&self, y: &[f64]) -> Vec<f64> {
        let (rbs, rbp, rbr, r_c) = radii();
        let n = N_PL;
        let j_cs = J_C + n as f64 * M_P * r_c * r_c;
        let (j_s, j_c, t_s, t_c) = if self.sun_input {
            (J_S + J_MOTOR, j_cs + J_LOAD, self.t_motor, self.t_load)
        } else {
            (J_S + J_LOAD, j_cs + J_MOTOR, self.t_load, self.t_motor)
        };
        let f = self.forces(y);
        let mut dy = vec![0.0; Self::NS];
        let (mut ts, mut tc) = (t_s, t_c);
        for (i, &(fs, fr)) in f.iter().enumerate() {
            ts -= rbs * fs;
            tc += (rbs + rbp) * fs + (rbr - rbp) * fr;
            dy[4 + n + i] = rbp * (fr - fs) / J_P;
        }
        dy[2 + n] = ts / j_s;
        dy[3 + n] = tc / j_c;
        for i in 0..2 + n {
            dy[i] = y[2 + n + i];
        }
        dy
    }

    /// Classical fourth-order Runge-Kutta over `[0, t_end]` with `steps` steps from the rigid
    /// start at sun speed `w_s0`.
    fn run(&self, w_s0: f64, t_end: f64, steps: usize) -> Vec<f64> {
        let (rbs, rbp, rbr, _) = radii();
        let n = N_PL;
        let w_c0 = w_s0 * rbs / (rbs + rbr);
        let mut y = vec![0.0; Self::NS];
        y[2 + n] = w_s0;
        y[3 + n] = w_c0;
        for i in 0..n {
            y[4 + n + i] = w_c0 - rbs / rbp * (w_s0 - w_c0);
        }
        let h = t_end / steps as f64;
        let add = |a: &[f64], b: &[f64], s: f64| -> Vec<f64> {
            a.iter().zip(b).map(|(x, y)| x + s * y).collect()
        };
        for _ in 0..steps {
            let k1 = self.rhs(&y);
            let k2 = self.rhs(&add(&y, &k1, h / 2.0));
            let k3 = self.rhs(&add(&y, &k2, h / 2.0));
            let k4 = self.rhs(&add(&y, &k3, h));
            for i in 0..Self::NS {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        y
    }
}

/// One planetary stage on rigid shafts against the set integrated in the test
/// ([`Reference`]), with a varying, phased mesh stiffness: speeds and every planet's mesh
/// forces agree to 1e-7 of their scale, sun in and carrier in.
#[test]
fn planetary_stage_matches_an_independent_integration() {
    let (k, k1, dmp) = (5e8, 5e7, 2000.0);
    for (input, tm, tl) in [(1.0, 40.0, -100.0), (2.0, 150.0, -10.0)] {
        let sun_input = input == 1.0;
        let (rbs, _, rbr, _) = radii();
        let w_s0 = 60.0;
        let w_m0 = if sun_input {
            w_s0
        } else {
            w_s0 * rbs / (rbs + rbr)
        };
        let mut v = planetary_drive(input, k, k1, 0.0, dmp);
        set(&mut v, "w_start", w_m0);
        let u = inputs_with(tm, tl);
        let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        let (h, steps) = (1e-3, 20);
        for s in 0..steps {
            d.do_step(&u, s as f64 * h, h).unwrap();
        }
        let t_end = h * steps as f64;
        let r = Reference {
            sun_input,
            k,
            k1,
            d: dmp,
            t_motor: tm,
            t_load: tl,
        };
        let y = r.run(w_s0, t_end, 80_000);
        let n = N_PL;
        let (w_s, w_c) = (y[2 + n], y[3 + n]);
        let (wm, wl) = if sun_input { (w_s, w_c) } else { (w_c, w_s) };
        let ew = (d.output(vr::MOTOR_W, &u) - wm)
            .abs()
            .max((d.output(vr::LOAD_W, &u) - wl).abs())
            / wm.abs();
        let f = r.forces(&y);
        let f_scale = f.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
        let mut ef = 0.0f64;
        for (i, &(fs, fr)) in f.iter().enumerate() {
            let ds = d.output(pl_out(1, 0, i), &u);
            let dr = d.output(pl_out(1, 1, i), &u);
            ef = ef.max((ds - fs).abs()).max((dr - fr).abs());
        }
        ef /= f_scale;
        let total: f64 = f.iter().map(|p| p.0).sum();
        let et = (d.output(vr::STAGE_OUT, &u) - total).abs() / f_scale;
        eprintln!("input {input}: speed error {ew:e}, force error {ef:e} (scale {f_scale:.3} N), total {et:e}");
        assert!(ew < 1e-7 && ef < 1e-7 && et < 1e-7, "{ew} {ef} {et}");
        // The phased stiffness shares the load unequally.
        let ls: Vec<f64> = (0..n).map(|i| d.output(pl_out(1, 2, i), &u)).collect();
        assert!((ls.iter().sum::<f64>() - n as f64).abs() < 1e-9);
    }
}

/// Started in equilibrium under a constant load (motor torque = load torque through the
/// ratio), with backlash and damping: the deflections stay at their start values to 1e-9 of
/// the static deflection, the planets share the load equally, sun in and carrier in.
#[test]
fn planetary_stage_starts_in_equilibrium() {
    let ratio = 1.0 + Z.2 / Z.0;
    for input in [1.0, 2.0] {
        let mut v = planetary_drive(input, 5e8, 0.0, 1e-4, 2000.0);
        set(&mut v, "startInEquilibrium", 1.0);
        set(&mut v, "w_start", 30.0);
        let tm = 80.0;
        let tl = if input == 1.0 {
            -tm * ratio
        } else {
            -tm / ratio
        };
        let u = inputs_with(tm, tl);
        let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        let y0 = d.integ.y();
        let ps = d.sys.planetary[0].clone();
        let idx: Vec<usize> = std::iter::once(2)
            .chain((0..ps.n).map(|n| ps.state0 + 2 * n))
            .collect();
        let scale = idx.iter().map(|&i| y0[i].abs()).fold(0.0, f64::max);
        assert!(scale > 1e-4, "loaded flanks beyond the half gap: {scale}");
        let f0 = d.output(vr::STAGE_OUT, &u);
        let f_expect = if input == 1.0 {
            tm / radii().0
        } else {
            tl.abs() / radii().0
        };
        assert!(
            (f0.abs() - f_expect).abs() < 1e-9 * f_expect,
            "{f0} {f_expect}"
        );
        let mut dev = 0.0f64;
        let h = 1e-3;
        for k in 0..50 {
            d.do_step(&u, k as f64 * h, h).unwrap();
            let y = d.integ.y();
            for &i in &idx {
                dev = dev.max((y[i] - y0[i]).abs());
            }
            for n in 0..ps.n {
                assert!((d.output(pl_out(1, 2, n), &u) - 1.0).abs() < 1e-9);
            }
        }
        eprintln!("input {input}: deviation {dev:e} of the static deflection {scale:e}");
        assert!(dev <= 1e-9 * scale, "{dev} vs {scale}");
        let w = d.output(vr::MOTOR_W, &u);
        assert!((w - 30.0).abs() < 1e-9 * 30.0, "{w}");
    }
}

/// Bad planetary values are refused naming the variable.
#[test]
fn bad_planetary_values_name_the_variable() {
    let u = inputs_with(0.0, 0.0);
    let cases: [(&str, f64, &str); 7] = [
        ("stage[1].z_r", 81.0, "stage[1].z_r"),
        ("stage[1].N", 4.0, "stage[1].N"),
        ("stage[1].J_p", 0.0, "stage[1].J_p"),
        ("stage[1].type", 3.0, "stage[1].type"),
        ("stage[1].input", 0.0, "stage[1].input"),
        ("stage[1].N", 2.5, "stage[1].N"),
        ("stage[1].m_p", -1.0, "stage[1].m_p"),
    ];
    for (name, x, var) in cases {
        let mut v = planetary_drive(1.0, 5e8, 0.0, 1e-4, 2000.0);
        set(&mut v, name, x);
        let e = Drivetrain::initialize(&v, &u, 0.0, None).unwrap_err();
        assert!(e.to_string().contains(var), "{name} = {x}: {e}");
    }
    // Nine planets in all in two stages.
    let mut v = planetary_drive(1.0, 5e8, 0.0, 1e-4, 2000.0);
    set(&mut v, "n", 2.0);
    for (k, m) in [
        ("type", 2.0),
        ("N", 6.0),
        ("z_a", 20.0),
        ("z_b", 31.0),
        ("z_r", 82.0),
    ] {
        set(&mut v, &format!("stage[2].{k}"), m);
    }
    set(&mut v, "stage[2].geometry.module", MODULE);
    set(&mut v, "stage[1].N", 3.0);
    set(&mut v, "shaft[3].shaftModel", 0.0);
    let e = Drivetrain::initialize(&v, &u, 0.0, None).unwrap_err();
    assert!(e.to_string().contains("stage[2].N"), "{e}");
    // Model Exchange refuses planetary stages.
    let v = planetary_drive(1.0, 5e8, 0.0, 1e-4, 2000.0);
    let d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    use crate::models::exchange::Exchange;
    let e = d.refusal().expect("refused in Model Exchange");
    assert!(e.to_string().contains("stage[1].type"), "{e}");
}

/// The default drive (spur stages only) keeps the chain's integrator of `N` states, and the
/// planetary rows are appended after every row of before.
#[test]
fn default_drive_keeps_the_chain_integrator() {
    let d = Drivetrain::initialize(
        &super::tests::defaults(),
        &super::tests::inputs(),
        0.0,
        None,
    )
    .unwrap();
    assert!(matches!(d.integ, Integ::Chain(_)));
    const { assert!(vr::PLANETARY > vr::START_EQ) };
    assert_eq!(TABLE[planetary_base(1) as usize].name, "stage[1].type");
    assert_eq!(
        TABLE[ring_map(8).vr(mv::WEAR_RATE) as usize].name,
        "stage[8].ringMesh.backlash.wearRate"
    );
    assert_eq!(TABLE[ring_map(3).vr(mv::Z_B) as usize].name, "stage[3].z_r");
    assert_eq!(
        TABLE[pl_out(8, 2, 7) as usize].name,
        "stage[8].loadSharing[8]"
    );
}

/// The natural frequencies of a planetary stage on rigid shafts include the planets: equal to
/// an eigen-solution of the mass and stiffness matrices written here in absolute angles
/// `[phi_s, phi_c, phi_1..3]` from the mesh deflections of [`Reference`] (mean stiffness),
/// to 1e-9.
#[test]
fn planetary_natural_frequencies_include_the_planets() {
    let (k, k1) = (5e8, 5e7);
    let v = planetary_drive(1.0, k, k1, 1e-4, 2000.0);
    let u = inputs_with(0.0, 0.0);
    let d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    let (rbs, rbp, rbr, r_c) = radii();
    let n = N_PL;
    let dim = 2 + n;
    let mut m = nalgebra::DMatrix::<f64>::zeros(dim, dim);
    m[(0, 0)] = J_S + J_MOTOR;
    m[(1, 1)] = J_C + n as f64 * M_P * r_c * r_c + J_LOAD;
    for i in 0..n {
        m[(2 + i, 2 + i)] = J_P;
    }
    let mut kk = nalgebra::DMatrix::<f64>::zeros(dim, dim);
    for i in 0..n {
        let mut gs = nalgebra::DVector::<f64>::zeros(dim);
        gs[0] = rbs;
        gs[1] = -rbs - rbp;
        gs[2 + i] = rbp;
        let mut gr = nalgebra::DVector::<f64>::zeros(dim);
        gr[1] = -rbr + rbp;
        gr[2 + i] = -rbp;
        kk += &gs * gs.transpose() * k + &gr * gr.transpose() * k;
    }
    let mut s = m.clone();
    for i in 0..dim {
        s[(i, i)] = 1.0 / m[(i, i)].sqrt();
    }
    let a = &s * kk * &s;
    let mut w2: Vec<f64> = nalgebra::SymmetricEigen::new(a)
        .eigenvalues
        .iter()
        .copied()
        .collect();
    w2.sort_by(f64::total_cmp);
    let f: Vec<f64> = w2[1..]
        .iter()
        .map(|x| x.max(0.0).sqrt() / (2.0 * PI))
        .collect();
    assert_eq!(f.len(), 4);
    for (i, fi) in f.iter().enumerate() {
        let got = d.output(vr::NAT_FREQ + i as u32, &u);
        assert!((got - fi).abs() <= 1e-9 * fi, "f{}: {got} vs {fi}", i + 1);
    }
    assert_eq!(d.output(vr::NAT_FREQ + 4, &u), 0.0);
}

/// Started in the static state under unbalanced torques, the drive accelerates as one rigid
/// body and every deflection stays at its start value (constant stiffness) to 1e-9 of the
/// static deflection: the planets' own inertia makes their ring-mesh forces exceed their
/// sun-mesh forces by `J_p a_n/r_p`. Carrier in (the speed-up) and sun in.
#[test]
fn accelerating_static_start_is_the_uniformly_accelerated_motion() {
    for input in [2.0, 1.0] {
        let mut v = planetary_drive(input, 5e8, 0.0, 1e-4, 2000.0);
        set(&mut v, "startInEquilibrium", 1.0);
        set(&mut v, "w_start", 20.0);
        let u = inputs_with(200.0, -5.0);
        let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        let y0 = d.integ.y();
        let ps = d.sys.planetary[0].clone();
        let idx: Vec<usize> = std::iter::once(2)
            .chain((0..ps.n).map(|n| ps.state0 + 2 * n))
            .collect();
        let scale = idx.iter().map(|&i| y0[i].abs()).fold(0.0, f64::max);
        let a0 = d.output(vr::MOTOR_A, &u);
        assert!(a0 > 1.0, "{a0}");
        let (_, rbp, _, _) = radii();
        let (mut dev, h) = (0.0f64, 1e-3);
        for k in 0..30 {
            d.do_step(&u, k as f64 * h, h).unwrap();
            let y = d.integ.y();
            for &i in &idx {
                dev = dev.max((y[i] - y0[i]).abs());
            }
        }
        // The planets' inertia torque: F_r - F_s = J_p a_n/r_p, a_n the planets' acceleration
        // in the rigid motion.
        let (rbs, _, rbr, _) = radii();
        let a_m = d.output(vr::MOTOR_A, &u);
        let (a_s, a_c) = if input == 1.0 {
            (a_m, a_m * rbs / (rbs + rbr))
        } else {
            (a_m * (rbs + rbr) / rbs, a_m)
        };
        let a_n = a_c - rbs / rbp * (a_s - a_c);
        let (fs, fr) = (d.output(pl_out(1, 0, 0), &u), d.output(pl_out(1, 1, 0), &u));
        let want = J_P * a_n / rbp;
        eprintln!(
            "input {input}: a0 {a0:.4} rad/s2, deviation {dev:e} of {scale:e}, F_r - F_s = {} (J_p a_n/r_p = {want})",
            fr - fs
        );
        assert!(dev <= 1e-9 * scale, "{dev} vs {scale}");
        assert!(
            ((fr - fs) - want).abs() <= 1e-6 * want.abs(),
            "{} vs {want}",
            fr - fs
        );
        assert!((d.output(vr::MOTOR_A, &u) - a0).abs() <= 1e-9 * a0);
    }
}

/// An FMU state of a drive with a planetary stage (its wider integrator) restores and goes on
/// bit for bit.
#[test]
fn planetary_state_round_trip_continues_bit_for_bit() {
    let mut v = planetary_drive(2.0, 5e8, 5e7, 1e-4, 2000.0);
    set(&mut v, "w_start", 10.0);
    let u = inputs_with(60.0, -3.0);
    let mut a = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    let h = 1e-3;
    for k in 0..10 {
        a.do_step(&u, k as f64 * h, h).unwrap();
    }
    let bytes = postcard::to_allocvec(&a).unwrap();
    let saved: Drivetrain = postcard::from_bytes(&bytes).unwrap();
    let fresh = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    let mut b = saved.restored(fresh, &u).unwrap();
    let outs: Vec<u32> = (0..vr::COUNT)
        .filter(|&r| {
            TABLE[r as usize].causality == crate::models::Causality::Output
                && TABLE[r as usize].kind == crate::models::Kind::Real
        })
        .collect();
    for k in 10..20 {
        a.do_step(&u, k as f64 * h, h).unwrap();
        b.do_step(&u, k as f64 * h, h).unwrap();
        for &o in &outs {
            assert_eq!(
                a.output(o, &u).to_bits(),
                b.output(o, &u).to_bits(),
                "{}",
                TABLE[o as usize].name
            );
        }
    }
    // A planetary state does not restore into a drive without.
    let plain = Drivetrain::initialize(&bare_drive(1, 0.0), &u, 0.0, None).unwrap();
    let saved: Drivetrain = postcard::from_bytes(&bytes).unwrap();
    assert!(saved.restored(plain, &u).is_err());
}

/// A planetary stage between wave shafts, followed by a spur stage: the natural frequencies
/// (the roots of the wave shafts' frequency equation, with the planets) and a run.
#[test]
fn planetary_stage_between_wave_shafts_runs() {
    let mut v = planetary_drive(1.0, 5e8, 5e7, 1e-4, 2000.0);
    let spur = bare_drive(2, 2.0);
    let base = stage_base(2) as usize;
    v[base..base + STAGE_ROWS as usize].copy_from_slice(&spur[base..base + STAGE_ROWS as usize]);
    set(&mut v, "n", 2.0);
    for j in 1..=3 {
        set(&mut v, &format!("shaft[{j}].shaftModel"), 2.0);
    }
    set(&mut v, "w_start", 20.0);
    set(&mut v, "rtol", 1e-6);
    let u = inputs_with(30.0, -50.0);
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    // motor, sun, carrier, pinion 2, wheel 2, load; 3 planets.
    assert_eq!(d.sys.n_dof(), 6);
    let f1 = d.output(vr::NAT_FREQ, &u);
    assert!(f1 > 0.0 && f1.is_finite(), "{f1}");
    assert!(d.modal_report.contains("f3 = "), "{}", d.modal_report);
    for k in 0..20 {
        d.do_step(&u, k as f64 * 1e-3, 1e-3).unwrap();
    }
    assert!(d.output(vr::LOAD_W, &u).is_finite());
}

/// The default drive (wave shafts, the dq motor, the load ramp) with its four stages made
/// planetary (2 planets each, ring teeth `z_a + 2 z_b`, sun and carrier the stage's pinion
/// and wheel inertias, planets a tenth of the wheel's): 8 planets in all, 22 coordinates in
/// the frequency scan of the wave shafts (beyond the chain's 18); it starts and runs (the
/// configuration of tests/python/test_dependencies.py).
#[test]
fn default_drive_with_four_planetary_stages_runs() {
    let mut v = super::tests::defaults();
    let m_p = [11.0, 43.0, 152.0, 550.0];
    for i in 1..=4 {
        let m = mesh_map(i);
        let (za, zb) = (v[m.vr(mv::Z_A) as usize], v[m.vr(mv::Z_B) as usize]);
        let (ja, jb) = (v[stage_base(i) as usize], v[stage_base(i) as usize + 1]);
        set(&mut v, &format!("stage[{i}].type"), 2.0);
        set(&mut v, &format!("stage[{i}].N"), 2.0);
        set(&mut v, &format!("stage[{i}].z_r"), za + 2.0 * zb);
        set(&mut v, &format!("stage[{i}].J_s"), ja);
        set(&mut v, &format!("stage[{i}].J_c"), jb);
        set(&mut v, &format!("stage[{i}].J_p"), jb / 10.0);
        set(&mut v, &format!("stage[{i}].m_p"), m_p[i - 1]);
    }
    let u = super::tests::inputs();
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    assert_eq!(d.sys.planetary.len(), 4);
    let f1 = d.output(vr::NAT_FREQ, &u);
    assert!(f1 > 0.0 && f1.is_finite(), "{f1}");
    for k in 0..10 {
        d.do_step(&u, k as f64 * 1e-3, 1e-3).unwrap();
    }
    assert!(d.output(vr::MOTOR_W, &u).is_finite());
}
