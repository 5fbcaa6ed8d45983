//! The static start (`startInEquilibrium`) against the statics of the chain written here.
use super::tests::{bare_drive, inputs, set};
use super::*;
use crate::models::exchange::Exchange;

const W0: f64 = 100.0;
const T_MOTOR: f64 = 60.0;
/// Shafts 1..4 of the three-stage test drive: wave, massless, rigid, wave.
const SHAFTS: [f64; 4] = [2.0, 1.0, 0.0, 2.0];
const C_MASSLESS: f64 = 2.0e5;
const WAVE: (f64, f64, f64, f64) = (8.1e10, 7850.0, 0.5, 0.06); // G, rho, length, d_outer

/// Three spur stages with constant mesh stiffness, no transmission error and a backlash, on
/// the shafts [`SHAFTS`], no motor electrics, the constant load law `tau0`, started at `W0`
/// in equilibrium.
fn drive(tau0: f64) -> Vec<f64> {
    let mut v = bare_drive(3, 1.0);
    for i in 1..=3 {
        set(&mut v, &format!("stage[{i}].mesh.stiffnessModel"), 1.0);
        set(&mut v, &format!("stage[{i}].te.amplitude[1]"), 0.0);
        set(&mut v, &format!("stage[{i}].backlash"), 1e-4 * i as f64);
    }
    for (j, &m) in SHAFTS.iter().enumerate() {
        let s = |r: &str| format!("shaft[{}].{r}", j + 1);
        set(&mut v, &s("shaftModel"), m);
        set(&mut v, &s("c"), C_MASSLESS);
        set(&mut v, &s("d"), 10.0);
        set(&mut v, &s("G"), WAVE.0);
        set(&mut v, &s("rho"), WAVE.1);
        set(&mut v, &s("length"), WAVE.2);
        set(&mut v, &s("d_outer"), WAVE.3);
        set(&mut v, &s("d_inner"), 0.0);
    }
    set(&mut v, "load.law", 1.0);
    set(&mut v, "load.tau0", tau0);
    set(&mut v, "load.J", 2.0);
    set(&mut v, "motor.J", 0.05);
    set(&mut v, "w_start", W0);
    set(&mut v, "rtol", 1e-10);
    set(&mut v, "startInEquilibrium", 1.0);
    v
}

fn get(v: &[f64], name: &str) -> f64 {
    v[TABLE.iter().position(|r| r.name == name).unwrap()]
}

fn motor_input(tau: f64) -> Vec<InputSignal> {
    let mut u = inputs();
    u[0].value = tau;
    u
}

/// The rigid-body statics of the test drive, from its data alone: speed ratio of each body
/// to the motor (motor, pinion 1, wheel 1, ..., load), its inertia, each wave shaft's own
/// inertia `rho I_p l` at its speed ratio.
struct Statics {
    /// `(J, r)` of every body and wave shaft in chain order, the stage of a mesh between.
    bodies: Vec<(f64, f64)>,
    /// Index into `bodies` of the first item right of each mesh, and the mesh's `rb_a`.
    mesh_at: Vec<(usize, f64, f64)>,
    r_load: f64,
}

fn statics(v: &[f64]) -> Statics {
    let (g, rho, l, d) = WAVE;
    let ip = std::f64::consts::PI * d.powi(4) / 32.0;
    let j_wave = rho * ip * l;
    let _ = g;
    let mut bodies = vec![(get(v, "motor.J"), 1.0)];
    let mut mesh_at = Vec::new();
    let mut r = 1.0;
    for i in 1..=4 {
        if SHAFTS[i - 1] == 2.0 {
            bodies.push((j_wave, r));
        }
        if i == 4 {
            break;
        }
        let p = |n: &str| get(v, &format!("stage[{i}].{n}"));
        bodies.push((p("J_a"), r));
        mesh_at.push((bodies.len(), p("rb_a"), r));
        r *= p("rb_a") / p("rb_b");
        bodies.push((p("J_b"), r));
    }
    bodies.push((get(v, "load.J"), r));
    Statics {
        bodies,
        mesh_at,
        r_load: r,
    }
}

impl Statics {
    /// `a_0 = (T_m + r_load tau0) / sum J r^2` (power balance of the rigid drive).
    fn a0(&self, tau0: f64) -> f64 {
        let j_red: f64 = self.bodies.iter().map(|(j, r)| j * r * r).sum();
        (T_MOTOR + self.r_load * tau0) / j_red
    }

    /// Mesh force of each stage: the power balance of the part left of it, `T_m w_0 - F rb_a
    /// w_pinion = a_0 w_0 sum_left J r^2`.
    fn forces(&self, a0: f64) -> Vec<f64> {
        self.mesh_at
            .iter()
            .map(|&(at, rb_a, r)| {
                let left: f64 = self.bodies[..at].iter().map(|(j, r)| j * r * r).sum();
                (T_MOTOR - a0 * left) / (rb_a * r)
            })
            .collect()
    }
}

fn stage_out(d: &Drivetrain, i: usize, o: u32, u: &[InputSignal]) -> f64 {
    d.output(vr::STAGE_OUT + STAGE_OUTS * i as u32 + o, u)
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Balanced torques (`T_m r_load + tau0 = 0`): the drive stays in the static state, every mesh
/// on its drive flank at `delta = F/k + b`, every shaft at `q = -T/c` (the torque it carries
/// at its ratio), every body at its start speed, for 0.05 s.
#[test]
fn balanced_start_stays_in_equilibrium() {
    let st = statics(&drive(0.0));
    let tau0 = -T_MOTOR / st.r_load;
    let v = drive(tau0);
    let u = motor_input(T_MOTOR);
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    assert!(st.a0(tau0).abs() < 1e-12);
    let f = st.forces(0.0);
    let y0 = d.integ.chain().y;
    // The static values from the statics above: meshes (connections 1, 2, 4 are shaft 1
    // (wave), mesh 1, shaft 2 (massless), mesh 2, mesh 3 (shaft 3 rigid), shaft 4 (wave)).
    let k = |i: usize| get(&v, &format!("stage[{i}].mesh.k_mean"));
    let b = |i: usize| 0.5e-4 * i as f64;
    let (g, _, l, dia) = WAVE;
    let k_wave = g * std::f64::consts::PI * dia.powi(4) / 32.0 / l;
    let rb = |i: usize, n: &str| get(&v, &format!("stage[{i}].{n}"));
    let t_shaft2 = f[0] * rb(1, "rb_b");
    let t_shaft4 = f[2] * rb(3, "rb_b");
    let expect = [
        -T_MOTOR / k_wave,
        f[0] / k(1) + b(1),
        -t_shaft2 / C_MASSLESS,
        f[1] / k(2) + b(2),
        f[2] / k(3) + b(3),
        -t_shaft4 / k_wave,
    ];
    assert_eq!(d.sys.conns.len(), expect.len());
    for (c, e) in expect.iter().enumerate() {
        assert!(
            rel(y0[2 + 2 * c], *e) < 1e-12,
            "q[{}] {} vs {e}",
            c + 1,
            y0[2 + 2 * c]
        );
        assert_eq!(y0[3 + 2 * c], 0.0);
    }
    for (i, fi) in f.iter().enumerate() {
        assert!(rel(stage_out(&d, i, 0, &u), *fi) < 1e-12);
    }
    let w_start: Vec<f64> = d.sys.kinematics(&y0).1.to_vec();
    for k in 0..50 {
        d.do_step(&u, k as f64 * 1e-3, 1e-3).unwrap();
    }
    assert!((d.t - 0.05).abs() < 1e-15);
    let y = d.integ.chain().y;
    let (mut worst_q, mut worst_w) = (0.0f64, 0.0f64);
    for c in 0..expect.len() {
        worst_q = worst_q.max(rel(y[2 + 2 * c], y0[2 + 2 * c]));
    }
    let w = d.sys.kinematics(&y).1;
    for dof in 0..d.sys.n_dof() {
        worst_w = worst_w.max(rel(w[dof], w_start[dof]));
    }
    for i in 0..3 {
        assert_eq!(
            stage_out(&d, i, 2, &u),
            1.0,
            "stage {} on its drive flank",
            i + 1
        );
        assert_eq!(d.integ.chain().mode.mesh[i].impacts, 0);
    }
    println!("balanced: worst relative drift of q {worst_q:e}, of the speeds {worst_w:e}");
    assert!(worst_q < 1e-9, "deflections drift by {worst_q:e}");
    assert!(worst_w < 1e-9, "speeds drift by {worst_w:e}");
    assert!(rel(d.output(vr::MOTOR_W, &u), W0) < 1e-9);
}

/// Unbalanced torques: the drive accelerates as one body at `a_0 = (T_m + r_load tau0)/J_red`
/// (the wave shafts' own inertia counted), the mesh forces constant at the statics' values.
#[test]
fn unbalanced_start_accelerates_uniformly() {
    let st = statics(&drive(0.0));
    let tau0 = -0.4 * T_MOTOR / st.r_load;
    let v = drive(tau0);
    let u = motor_input(T_MOTOR);
    let mut d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    let a0 = st.a0(tau0);
    let f = st.forces(a0);
    assert!(rel(d.output(vr::MOTOR_A, &u), a0) < 1e-9);
    let f_start: Vec<f64> = (0..3).map(|i| stage_out(&d, i, 0, &u)).collect();
    for i in 0..3 {
        assert!(
            rel(f_start[i], f[i]) < 1e-12,
            "F{} {} vs {}",
            i + 1,
            f_start[i],
            f[i]
        );
    }
    let (mut worst_f, mut worst_a) = (0.0f64, 0.0f64);
    for k in 0..50 {
        d.do_step(&u, k as f64 * 1e-3, 1e-3).unwrap();
        for (i, fi) in f.iter().enumerate() {
            worst_f = worst_f.max(rel(stage_out(&d, i, 0, &u), *fi));
        }
        worst_a = worst_a
            .max(rel(d.output(vr::MOTOR_A, &u), a0))
            .max(rel(d.output(vr::LOAD_A, &u), st.r_load * a0));
    }
    let t = d.t;
    println!("unbalanced: a0 = {a0:e} rad/s2, forces {f:?} N; worst relative force {worst_f:e}, acceleration {worst_a:e}");
    assert!(worst_f < 1e-9, "forces vary by {worst_f:e}");
    assert!(worst_a < 1e-9, "accelerations differ by {worst_a:e}");
    assert!(rel(d.output(vr::MOTOR_W, &u), W0 + a0 * t) < 1e-9);
    assert!(rel(d.output(vr::LOAD_W, &u), st.r_load * (W0 + a0 * t)) < 1e-9);
    for i in 0..3 {
        assert_eq!(d.integ.chain().mode.mesh[i].impacts, 0);
    }
}

/// `startInEquilibrium = false` (the default) starts as before: motor at `w_start`, every
/// relative coordinate and rate 0, the wave lines at rest, under any load.
#[test]
fn default_start_is_the_w_start_state() {
    let mut v = drive(-500.0);
    set(&mut v, "startInEquilibrium", 0.0);
    let u = motor_input(T_MOTOR);
    let d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
    let mut y = State::zeros();
    y[1] = W0;
    assert_eq!(d.integ.chain().y, y);
    // The kinematic start speeds carried through the ratios as the chain is built.
    let mut w = W0;
    let lines = d.sys.lines.borrow();
    for c in d.sys.conns.iter() {
        match *c {
            Conn::Wave { line, .. } => {
                let l = &lines[line];
                assert_eq!(*l, WaveHistory::new(l.z, l.td, l.n, 0.0, w, w));
            }
            Conn::Mesh { rb_a, rb_b, .. } | Conn::Planetary { rb_a, rb_b, .. } => {
                w = rb_a * w / rb_b
            }
            Conn::Massless { .. } => {}
        }
    }
    assert_eq!(lines.len(), 2);
    assert_eq!(TABLE[vr::START_EQ as usize].start, Some(0.0));
    // Appended after the rows of before (only the planetary rows come after it).
    assert_eq!(
        vr::START_EQ,
        vr::PLANETARY - 1,
        "appended: no value reference moves"
    );
}

/// Model Exchange starts from the same state (massless and rigid shafts: the wave shafts have no
/// Model Exchange form): the states read are the Co-Simulation start, and the derivatives are
/// those of the static state, `q' = 0`, `q_dot' = 0`, `w_0' = a_0`.
#[test]
fn model_exchange_starts_in_the_same_state() {
    let mut v = drive(0.0);
    for j in [1, 4] {
        set(&mut v, &format!("shaft[{j}].shaftModel"), 1.0);
    }
    let r_load = statics(&v).r_load;
    let u = motor_input(T_MOTOR);
    for tau0 in [-T_MOTOR / r_load, -0.4 * T_MOTOR / r_load] {
        set(&mut v, "load.tau0", tau0);
        let d = Drivetrain::initialize(&v, &u, 0.0, None).unwrap();
        assert!(d.refusal().is_none());
        let mut x = vec![0.0; N];
        d.states(&mut x);
        assert_eq!(&x[..], d.integ.chain().y.as_slice());
        assert!(x[2] != 0.0 && x[4] != 0.0);
        let mut dx = vec![0.0; N];
        d.derivatives(&mut dx);
        // The static state's accelerations, from the same torques and inertias.
        let mut j_red = 0.0;
        let (_, w) = d.sys.kinematics(&d.integ.chain().y);
        for (wd, j) in w.iter().zip(&d.sys.j_dof) {
            let r = wd / W0;
            j_red += j * r * r;
        }
        let a0 = (T_MOTOR + r_load * tau0) / j_red;
        assert!((dx[1] - a0).abs() < 1e-9 * a0.abs().max(1e-3 * T_MOTOR / j_red));
        let nd = d.sys.n_dof();
        for c in 0..nd - 1 {
            assert_eq!(dx[2 + 2 * c], 0.0);
            // Relative accelerations vanish to rounding of the torques over the inertias.
            let scale = T_MOTOR / d.sys.j_dof[c].min(d.sys.j_dof[c + 1]);
            assert!(
                dx[3 + 2 * c].abs() < 1e-9 * scale,
                "q_dot[{}]' = {}",
                c + 1,
                dx[3 + 2 * c]
            );
        }
    }
}

/// One stage on rigid shafts is a GearStage: the same start deflection with
/// `startInEquilibrium` on both, under unbalanced torques (GearStage's `F_s`).
#[test]
fn one_stage_start_equals_gear_stage() {
    use crate::models::gear_stage::{vr as gvr, GearStage};
    let mut v = bare_drive(1, 0.0);
    set(&mut v, "startInEquilibrium", 1.0);
    set(&mut v, "w_start", W0);
    set(&mut v, "stage[1].te.amplitude[1]", 3e-6);
    let (j_m, j_l) = (get(&v, "motor.J"), get(&v, "load.J"));
    let mut g: Vec<f64> = GearStage::variables()
        .iter()
        .map(|v| v.start.unwrap_or(0.0))
        .collect();
    g[gvr::J_A as usize] += j_m;
    g[gvr::J_B as usize] += j_l;
    g[gvr::W_A_START as usize] = W0;
    g[gvr::START_EQ as usize] = 1.0;
    g[gvr::TE_AMPLITUDE as usize] = 3e-6;
    let (ta, tb) = (40.0, -90.0);
    let mut ud = inputs();
    ud[0].value = ta;
    ud[1].value = tb;
    let ug = crate::models::gear_stage::tests::inputs(ta, tb);
    let d = Drivetrain::initialize(&v, &ud, 0.0, None).unwrap();
    let s = GearStage::initialize(&g, &ug, 0.0, None).unwrap();
    let (fd, fs) = (d.output(vr::STAGE_OUT, &ud), s.output(gvr::FORCE, &ug));
    let (dd, ds) = (d.output(vr::STAGE_OUT + 1, &ud), s.output(gvr::DELTA, &ug));
    assert!(rel(fd, fs) < 1e-12, "force {fd} vs {fs}");
    assert!(rel(dd, ds) < 1e-12, "delta {dd} vs {ds}");
    let (wd, ws) = (d.output(vr::LOAD_W, &ud), s.output(gvr::W_B, &ug));
    assert!(rel(wd, ws) < 1e-14, "wheel speed {wd} vs {ws}");
}
