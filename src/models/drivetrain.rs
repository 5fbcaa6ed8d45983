//! `Drivetrain`: seed 000's whole discrete–continuous drive in one FMU. Motor rotor, `n`
//! gear stages (`n` <= 8), `n + 1` shafts between them and the driven machine, in a chain:
//!
//! `motor =shaft[1]= pinion 1 |mesh 1| wheel 1 =shaft[2]= pinion 2 ... wheel n =shaft[n+1]= load`
//!
//! * Motor: the built-in fifth-order dq induction machine on a stiff grid
//!   ([`super::induction_motor::Electrics`], `motorModel = 1`), or none (`motorModel = 2`);
//!   the input `motor.tau` is added to the rotor in both cases.
//! * Stages: every GearStage mesh option, from the same code ([`super::mesh`]): `F =
//!   k(phase) g(x) + damping`, `x = delta - e`, `delta = rb_a phi_a - rb_b phi_b`; pinion
//!   torque `-rb_a F`, wheel torque `+rb_b F` (seed 003, eq. 1).
//! * Shafts: `shaftModel = 0` rigid (its ends are one body), `1` massless (`T = c (phi_b -
//!   phi_a) + d (w_b - w_a)`), `2` wave method (seed 000: d'Alembert's solution, the
//!   end torques read the other end's wave `T_d` earlier, [`history`]), with the damper `d`
//!   in parallel. The model with wave shafts is a system with constant delays (seed 000,
//!   eq. 2.4), integrated by the adaptive solver with the waves recorded from its dense
//!   output; steps are bounded by the shortest travel time, events are located as ever.
//! * Load: a load law ([`crate::physics::load_law`], `load.law` 1..4) or none (`0`), plus
//!   the input `load.tau`.
//!
//! States: the bodies joined by rigid shafts are one degree of freedom (DOF); DOF 0 (the
//! motor rotor) has its absolute angle and speed `[phi_0, w_0]`, each further DOF the
//! relative coordinate of the connection to its left and its rate: the twist `phi_{k+1} -
//! phi_k` of a shaft, the deflection `delta = rb_a phi_k - rb_b phi_{k+1}` of a mesh (so the
//! small mesh and shaft deflections stay accurate when the angles grow). Then the four
//! motor flux linkages. Unused states stay 0.
//!
//! Natural frequencies: the undamped linearised chain at mean mesh stiffness (backlash
//! closed, motor electromagnetic stiffness neglected): `K v = w^2 M v` for lumped shafts
//! (nalgebra's symmetric eigen-solver, [`crate::physics::modal`]), or the roots of
//! `det(D(w) - w^2 M) = 0` with the wave shafts' dynamic stiffness. The rigid-body mode
//! (0 Hz) is not listed.
use super::induction_motor::Electrics;
use super::load::build_law;
use super::mesh::{mv, Kin, MeshCoupling, MeshParams, Mode, VrMap};
use super::shaft::{ShaftKind, ShaftSpec};
use super::{
    check_restored, params, step_integrated, table, Driven, InputSignal, Kind, Model, ModelError,
    StepEnd, Variable,
};
use crate::integrator::{Integrator, Method, System, MAX_INDICATORS};
use crate::physics::load_law::LoadLaw;
use crate::physics::modal;
use history::WaveHistory;
use nalgebra::{DMatrix, SVector};
use serde::{Deserialize, Serialize};
use std::cell::RefCell;
use std::f64::consts::TAU;

pub mod history;

/// Most gear stages.
pub const MAX_STAGES: usize = 8;
const MAX_SHAFTS: usize = MAX_STAGES + 1;
const MAX_BODIES: usize = 2 * MAX_STAGES + 2;
/// Natural frequencies listed.
pub const N_FREQ: usize = 16;
/// Intervals of the scan for the roots of the wave shafts' frequency equation (roots closer
/// than two intervals, `w_max/4000`, may be missed).
const SCAN_INTERVALS: usize = 8_000;
/// Grid cells per travel time of a wave shaft when `waveCells = 0` (other values below 8
/// use 8).
pub const DEFAULT_WAVE_CELLS: usize = 32;

const N: usize = 2 * MAX_BODIES + 4;
type State = SVector<f64, N>;
/// First motor flux state.
const PSI: usize = 2 * MAX_BODIES;

/// Rows per stage: body rows, mesh groups A, B, C and D.
pub const STAGE_ROWS: u32 = 4 + super::mesh::mv::D_END;
/// Rows per shaft.
pub const SHAFT_ROWS: u32 = 9;
/// Output rows per stage and per shaft.
const STAGE_OUTS: u32 = 4;
const SHAFT_OUTS: u32 = 2;

/// Value references. Row `vr` of [`Drivetrain::variables`].
pub mod vr {
    use super::*;
    pub const MOTOR_TAU: u32 = 0;
    pub const LOAD_TAU: u32 = 1;
    pub const VOLTAGE: u32 = 2;
    pub const FREQUENCY: u32 = 3;
    pub const MOTOR_PHI: u32 = 4;
    pub const MOTOR_W: u32 = 5;
    pub const MOTOR_A: u32 = 6;
    pub const TAU_EL: u32 = 7;
    pub const I_S: u32 = 8;
    pub const SLIP: u32 = 9;
    pub const LOAD_PHI: u32 = 10;
    pub const LOAD_W: u32 = 11;
    pub const LOAD_A: u32 = 12;
    pub const LOAD_TAU_LAW: u32 = 13;
    pub const STEPS: u32 = 14;
    pub const RHS_EVALS: u32 = 15;
    /// `stage[i].force`, `.delta`, `.contact`, `.tau` of stage `i` at `STAGE_OUT + 4 (i-1)`.
    pub const STAGE_OUT: u32 = 16;
    /// `shaft[j].tau_a`, `.tau_b` at `SHAFT_OUT + 2 (j-1)`.
    pub const SHAFT_OUT: u32 = STAGE_OUT + STAGE_OUTS * MAX_STAGES as u32;
    pub const NAT_FREQ: u32 = SHAFT_OUT + SHAFT_OUTS * MAX_SHAFTS as u32;
    pub const N_STAGES: u32 = NAT_FREQ + N_FREQ as u32;
    pub const MOTOR_MODEL: u32 = N_STAGES + 1;
    pub const W_START: u32 = N_STAGES + 2;
    pub const RTOL: u32 = N_STAGES + 3;
    pub const MAX_STEP: u32 = N_STAGES + 4;
    /// Machine rows `motor.Rs` .. `motor.J`.
    pub const MOTOR: u32 = N_STAGES + 5;
    /// Load rows `load.law` .. `load.J`.
    pub const LOAD: u32 = MOTOR + 9;
    /// Stage `i` rows at `STAGE + STAGE_ROWS (i-1)`: `J_a, J_b, rb_a, rb_b`, mesh A to D.
    pub const STAGE: u32 = LOAD + 6;
    /// Shaft `j` rows at `SHAFT + SHAFT_ROWS (j-1)`.
    pub const SHAFT: u32 = STAGE + STAGE_ROWS * MAX_STAGES as u32;
    pub const COUNT: u32 = SHAFT + SHAFT_ROWS * MAX_SHAFTS as u32;
}

/// First row of stage `i` (1-based).
pub const fn stage_base(i: usize) -> u32 {
    vr::STAGE + STAGE_ROWS * (i as u32 - 1)
}
/// First row of shaft `j` (1-based).
pub const fn shaft_base(j: usize) -> u32 {
    vr::SHAFT + SHAFT_ROWS * (j as u32 - 1)
}
/// Name of mesh row `m` ([`mv`]) of stage `i + 1` (0-based `i`, as in `Train::meshes`).
fn mesh_name(i: usize, m: u32) -> &'static str {
    TABLE[mesh_map(i + 1).vr(m) as usize].name
}

/// Mesh rows of stage `i`.
const fn mesh_map(i: usize) -> VrMap {
    let b = stage_base(i) + 4;
    VrMap {
        a: b,
        b: b + mv::A_LEN,
        c: b + mv::AB_LEN,
        d: Some(b + mv::D_START),
    }
}

const MOTOR_MODELS: &[(i32, &str)] = &[
    (1, "built-in dq induction machine (motor.* parameters)"),
    (2, "none: the rotor is driven by the input motor.tau only"),
];
const SHAFT_MODELS: &[(i32, &str)] = &[
    (0, "rigid"),
    (1, "massless spring-damper"),
    (2, "wave method"),
];
const LOAD_LAWS: &[(i32, &str)] = &[
    (0, "none: the input load.tau only"),
    (1, "constant tau0"),
    (2, "ramp to the plateau tau0 at t_ramp"),
    (3, "fan/pump -c_fan*w*|w|"),
    (4, "table over time from load.table.file"),
];

const MOTOR_TAU_IN: &[u32] = &[vr::MOTOR_TAU];
const LOAD_TAU_IN: &[u32] = &[vr::LOAD_TAU];
const FREQUENCY_IN: &[u32] = &[vr::FREQUENCY];

const fn nat_row(name: &'static str, kind: Kind, description: &'static str) -> Variable {
    table::output(name, kind, "Hz", description, &[])
}

macro_rules! stage_rows {
    ($p:literal) => {
        [
            &crate::stage_body_rows!($p) as &[Variable],
            &crate::mesh_rows_a!($p),
            &crate::mesh_rows_b!($p),
            &crate::mesh_rows_c!($p),
            &crate::mesh_rows_d!($p),
        ]
    };
}

macro_rules! stage_outputs {
    ($p:literal) => {{
        use table::output;
        use Kind::*;
        [
            output(
                concat!($p, "force"),
                Real,
                "N",
                "mesh force on the line of action",
                &[],
            ),
            output(
                concat!($p, "delta"),
                Real,
                "m",
                "mesh deflection rb_a*phi_a - rb_b*phi_b",
                &[],
            ),
            output(
                concat!($p, "contact"),
                Integer,
                "",
                "1 drive flank, 0 gap, -1 back flank",
                &[],
            ),
            output(
                concat!($p, "tau"),
                Real,
                "N.m",
                "dynamic torque the mesh applies to the wheel, rb_b*F",
                &[],
            ),
        ]
    }};
}

macro_rules! shaft_outputs {
    ($p:literal) => {{
        use table::output;
        use Kind::*;
        [
            output(
                concat!($p, "tau_a"),
                Real,
                "N.m",
                "torque the shaft applies to the body at its end a (motor side)",
                &[],
            ),
            output(
                concat!($p, "tau_b"),
                Real,
                "N.m",
                "torque the shaft applies to the body at its end b (load side)",
                &[],
            ),
        ]
    }};
}

/// The seed 000 drive (see the README): 4 stages, wave shafts, the seed's load ramp.
const DEFAULTS: &[(u32, f64)] = &seed000::VALUES;
mod seed000;

const fn set_choices<const K: usize>(
    mut t: [Variable; K],
    vr: u32,
    choices: &'static [(i32, &'static str)],
) -> [Variable; K] {
    t[vr as usize].choices = choices;
    t
}

static TABLE: [Variable; vr::COUNT as usize] =
    {
        use table::{choice, input, input_start, output, parameter, text_parameter};
        use Kind::*;
        let _ = text_parameter;
        let s1 = stage_rows!("stage[1].");
        let s2 = stage_rows!("stage[2].");
        let s3 = stage_rows!("stage[3].");
        let s4 = stage_rows!("stage[4].");
        let s5 = stage_rows!("stage[5].");
        let s6 = stage_rows!("stage[6].");
        let s7 = stage_rows!("stage[7].");
        let s8 = stage_rows!("stage[8].");
        let mut t = table::join::<{ vr::COUNT as usize }>(&[
        &[
            input(
                "motor.tau",
                "N.m",
                "torque the outside applies to the motor rotor (added to the air-gap torque)",
            ),
            input(
                "load.tau",
                "N.m",
                "torque the outside applies to the driven machine (added to the load law)",
            ),
            input_start(
                "motor.voltageScale",
                1.0,
                "1",
                "supply voltage / V_rated (soft starter), >= 0",
            ),
            input_start(
                "motor.frequencyScale",
                1.0,
                "1",
                "supply frequency / f_rated (VFD), > 0",
            ),
            output("motor.phi", Real, "rad", "motor rotor angle", &[]),
            output("motor.w", Real, "rad/s", "motor rotor speed", &[]),
            output(
                "motor.a",
                Real,
                "rad/s2",
                "motor rotor acceleration",
                MOTOR_TAU_IN,
            ),
            output("motor.tau_el", Real, "N.m", "air-gap (electromagnetic) torque", &[]),
            output("motor.i_s", Real, "A", "stator current amplitude", &[]),
            output("motor.slip", Real, "1", "(w_sync - w)/w_sync", FREQUENCY_IN),
            output("load.phi", Real, "rad", "driven machine angle", &[]),
            output("load.w", Real, "rad/s", "driven machine speed", &[]),
            output(
                "load.a",
                Real,
                "rad/s2",
                "driven machine acceleration",
                LOAD_TAU_IN,
            ),
            output(
                "load.tau_law",
                Real,
                "N.m",
                "torque of the load law on the driven machine",
                &[],
            ),
            output("solver.steps", Integer, "", "accepted internal solver steps", &[]),
            output(
                "solver.rhsEvaluations",
                Integer,
                "",
                "right-hand-side evaluations",
                &[],
            ),
        ],
        &stage_outputs!("stage[1]."),
        &stage_outputs!("stage[2]."),
        &stage_outputs!("stage[3]."),
        &stage_outputs!("stage[4]."),
        &stage_outputs!("stage[5]."),
        &stage_outputs!("stage[6]."),
        &stage_outputs!("stage[7]."),
        &stage_outputs!("stage[8]."),
        &shaft_outputs!("shaft[1]."),
        &shaft_outputs!("shaft[2]."),
        &shaft_outputs!("shaft[3]."),
        &shaft_outputs!("shaft[4]."),
        &shaft_outputs!("shaft[5]."),
        &shaft_outputs!("shaft[6]."),
        &shaft_outputs!("shaft[7]."),
        &shaft_outputs!("shaft[8]."),
        &shaft_outputs!("shaft[9]."),
        &crate::indexed!(
            nat_row,
            "natural_frequency",
            [1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16],
            |j| (Real),
            "undamped natural frequency of the linearised drive (0 if the drive has fewer), mode"
        ),
        &[
            parameter("n", Integer, 4.0, "", "number of gear stages, 1..8"),
            choice("motorModel", 1, MOTOR_MODELS, "motor model"),
            parameter(
                "w_start",
                Real,
                0.0,
                "rad/s",
                "initial motor speed (all bodies turn with it, at their ratios; fluxes start at 0)",
            ),
            parameter("rtol", Real, 1e-6, "1", "solver relative tolerance"),
            parameter("maxStep", Real, 1e-4, "s", "largest internal solver step"),
        ],
        &crate::motor_rows!("motor."),
        &crate::load_rows!("load."),
        s1[0],
        s1[1],
        s1[2],
        s1[3],
        s1[4],
        s2[0],
        s2[1],
        s2[2],
        s2[3],
        s2[4],
        s3[0],
        s3[1],
        s3[2],
        s3[3],
        s3[4],
        s4[0],
        s4[1],
        s4[2],
        s4[3],
        s4[4],
        s5[0],
        s5[1],
        s5[2],
        s5[3],
        s5[4],
        s6[0],
        s6[1],
        s6[2],
        s6[3],
        s6[4],
        s7[0],
        s7[1],
        s7[2],
        s7[3],
        s7[4],
        s8[0],
        s8[1],
        s8[2],
        s8[3],
        s8[4],
        &crate::shaft_rows!("shaft[1]."),
        &crate::shaft_rows!("shaft[2]."),
        &crate::shaft_rows!("shaft[3]."),
        &crate::shaft_rows!("shaft[4]."),
        &crate::shaft_rows!("shaft[5]."),
        &crate::shaft_rows!("shaft[6]."),
        &crate::shaft_rows!("shaft[7]."),
        &crate::shaft_rows!("shaft[8]."),
        &crate::shaft_rows!("shaft[9]."),
    ]);
        t = set_choices(t, vr::LOAD, LOAD_LAWS);
        let mut j = 1;
        while j <= MAX_SHAFTS {
            t = set_choices(t, shaft_base(j), SHAFT_MODELS);
            j += 1;
        }
        let mut i = 0;
        while i < DEFAULTS.len() {
            t = super::mesh::rows::with_start(t, DEFAULTS[i].0, DEFAULTS[i].1);
            i += 1;
        }
        t
    };

/// A connection between DOF `k` and DOF `k + 1` (the relative coordinate of DOF `k + 1`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
enum Conn {
    /// Shaft `shaft` (0-based), massless: `T = c q + d q'`.
    Massless { shaft: usize, c: f64, d: f64 },
    /// Shaft `shaft`, wave method: history `line`, damper `d`.
    Wave { shaft: usize, line: usize, d: f64 },
    /// Mesh of stage `stage` (0-based).
    Mesh { stage: usize, rb_a: f64, rb_b: f64 },
}

/// The drive: parameters, wave histories and current inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Train {
    n_stages: usize,
    /// Connections in chain order; `conns.len() + 1` DOFs.
    conns: Vec<Conn>,
    /// Inertia of each DOF \[kg.m2\] and its inverse.
    j_dof: Vec<f64>,
    inv_j: Vec<f64>,
    /// Each body's DOF (bodies: motor, pinion 1, wheel 1, ..., load) and inertia.
    dof_of: Vec<usize>,
    j_body: Vec<f64>,
    /// Shafts: kind and damper.
    shafts: Vec<ShaftSpec>,
    meshes: Vec<MeshCoupling>,
    /// DOF of each stage's pinion.
    pinion_dof: Vec<usize>,
    motor: Option<Electrics>,
    law: LoadLaw,
    kinks: Vec<f64>,
    lines: RefCell<Vec<WaveHistory>>,
    inputs: [InputSignal; 4],
}

crate::driven_by_field!(Train);

/// Discrete state: the mesh modes and the segment between kinks of the load law.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainMode {
    mesh: [Mode; MAX_STAGES],
    load_seg: usize,
}

/// Everything derived from `(mode, t, y)`.
#[derive(Clone, Debug)]
struct Eval {
    phi: [f64; MAX_BODIES],
    w: [f64; MAX_BODIES],
    alpha: [f64; MAX_BODIES],
    /// Torque the connection applies to its left and right DOF.
    conn_tau: [(f64, f64); MAX_BODIES],
    kin: [Option<Kin>; MAX_STAGES],
    force: [f64; MAX_STAGES],
    tau_el: f64,
    i_s: f64,
    tau_law: f64,
    psi_rates: [f64; 4],
}

impl Train {
    fn n_dof(&self) -> usize {
        self.conns.len() + 1
    }

    /// Absolute angles and speeds of the DOFs from the state.
    #[inline]
    fn kinematics(&self, y: &State) -> ([f64; MAX_BODIES], [f64; MAX_BODIES]) {
        let mut phi = [0.0; MAX_BODIES];
        let mut w = [0.0; MAX_BODIES];
        phi[0] = y[0];
        w[0] = y[1];
        for (k, c) in self.conns.iter().enumerate() {
            let (q, qd) = (y[2 + 2 * k], y[3 + 2 * k]);
            match *c {
                Conn::Mesh { rb_a, rb_b, .. } => {
                    phi[k + 1] = (rb_a * phi[k] - q) / rb_b;
                    w[k + 1] = (rb_a * w[k] - qd) / rb_b;
                }
                _ => {
                    phi[k + 1] = phi[k] + q;
                    w[k + 1] = w[k] + qd;
                }
            }
        }
        (phi, w)
    }

    fn psi(y: &State) -> [f64; 4] {
        [y[PSI], y[PSI + 1], y[PSI + 2], y[PSI + 3]]
    }

    #[inline]
    fn eval(&self, mode: &TrainMode, t: f64, y: &State) -> Eval {
        let (phi, w) = self.kinematics(y);
        let nd = self.n_dof();
        let mut tau = [0.0; MAX_BODIES];
        let mut conn_tau = [(0.0, 0.0); MAX_BODIES];
        let mut kin = [None; MAX_STAGES];
        let mut force = [0.0; MAX_STAGES];
        let (mut tau_el, mut i_s, mut psi_rates) = (0.0, 0.0, [0.0; 4]);
        if let Some(el) = &self.motor {
            let e = el.eval(
                &Self::psi(y),
                w[0],
                self.inputs[2].at(t),
                self.inputs[3].at(t),
            );
            (tau_el, i_s, psi_rates) = (e.torque, e.i_s, e.rates);
        }
        tau[0] += tau_el + self.inputs[0].at(t);
        let tau_law = self.law.torque(t, w[nd - 1]);
        tau[nd - 1] += tau_law + self.inputs[1].at(t);
        let lines = self.lines.borrow();
        for (k, c) in self.conns.iter().enumerate() {
            let (q, qd) = (y[2 + 2 * k], y[3 + 2 * k]);
            let (left, right) = match *c {
                Conn::Massless { c, d, .. } => {
                    let t_s = c * q + d * qd;
                    (t_s, -t_s)
                }
                Conn::Wave { line, d, .. } => {
                    let (t0, tl) = lines[line].end_torques(t, w[k], w[k + 1]);
                    (t0 + d * qd, -(tl + d * qd))
                }
                Conn::Mesh {
                    stage, rb_a, rb_b, ..
                } => {
                    let m = &self.meshes[stage];
                    let kn = m.kin(t, phi[k], w[k], q, qd);
                    let f = m.force(&mode.mesh[stage], &kn).f;
                    kin[stage] = Some(kn);
                    force[stage] = f;
                    (-rb_a * f, rb_b * f)
                }
            };
            conn_tau[k] = (left, right);
            tau[k] += left;
            tau[k + 1] += right;
        }
        let mut alpha = [0.0; MAX_BODIES];
        for d in 0..nd {
            alpha[d] = tau[d] * self.inv_j[d];
        }
        Eval {
            phi,
            w,
            alpha,
            conn_tau,
            kin,
            force,
            tau_el,
            i_s,
            tau_law,
            psi_rates,
        }
    }

    fn derivatives(&self, y: &State, v: &Eval) -> State {
        let mut dy = State::zeros();
        dy[0] = y[1];
        dy[1] = v.alpha[0];
        for (k, c) in self.conns.iter().enumerate() {
            dy[2 + 2 * k] = y[3 + 2 * k];
            dy[3 + 2 * k] = match *c {
                Conn::Mesh { rb_a, rb_b, .. } => rb_a * v.alpha[k] - rb_b * v.alpha[k + 1],
                _ => v.alpha[k + 1] - v.alpha[k],
            };
        }
        if self.motor.is_some() {
            for i in 0..4 {
                dy[PSI + i] = v.psi_rates[i];
            }
        }
        dy
    }

    /// Mesh kinematics of every stage at `(t, y)`.
    fn mesh_kin(&self, t: f64, y: &State) -> [Option<Kin>; MAX_STAGES] {
        let (phi, w) = self.kinematics(y);
        let mut out = [None; MAX_STAGES];
        for (k, c) in self.conns.iter().enumerate() {
            if let Conn::Mesh { stage, .. } = *c {
                out[stage] =
                    Some(self.meshes[stage].kin(t, phi[k], w[k], y[2 + 2 * k], y[3 + 2 * k]));
            }
        }
        out
    }

    fn consistent_mode(&self, prev: Option<&TrainMode>, t: f64, y: &State) -> TrainMode {
        let kin = self.mesh_kin(t, y);
        let mut m = prev.copied().unwrap_or(TrainMode {
            mesh: [Mode {
                contact: crate::physics::backlash::Contact::TwoFlank,
                regime: crate::physics::mesh_force::Regime::Full,
                seg: 0,
                impacts: 0,
                v_impact: 0.0,
            }; MAX_STAGES],
            load_seg: 0,
        });
        for (i, mesh) in self.meshes.iter().enumerate() {
            let kn = kin[i].as_ref().expect("every stage has a mesh connection");
            m.mesh[i] = mesh.consistent_mode(prev.map(|p| &p.mesh[i]), kn);
        }
        m.load_seg = self.kinks.partition_point(|&k| k <= t);
        m
    }

    fn mode_is_valid(&self, m: &TrainMode, t: f64, y: &State) -> bool {
        let kin = self.mesh_kin(t, y);
        let meshes_ok = self
            .meshes
            .iter()
            .enumerate()
            .all(|(i, mesh)| kin[i].is_some_and(|k| mesh.mode_is_valid(&m.mesh[i], k.phase)));
        let unused_ok = m.mesh[self.meshes.len()..]
            .iter()
            .all(|md| md.seg == 0 && md.impacts == 0);
        meshes_ok && unused_ok && m.load_seg <= self.kinks.len()
    }

    /// Fastest time scale \[s\] and the parameter that sets it: each mesh's
    /// ([`MeshCoupling::time_scale`] with the reduced mass of its two DOFs), each massless
    /// shaft's period `2 pi sqrt(J_min/c)`, each wave shaft's travel time and `J_min/Z`, each
    /// damper's `J_min/d`, the supply period.
    fn time_scale(&self, y: &State) -> (f64, &'static str) {
        let (_, w) = self.kinematics(y);
        let mut best = (f64::INFINITY, "");
        let mut take = |ts: f64, name: &'static str| {
            if ts < best.0 {
                best = (ts, name);
            }
        };
        for (k, c) in self.conns.iter().enumerate() {
            match *c {
                Conn::Mesh { stage, rb_a, rb_b } => {
                    let m_red =
                        crate::physics::reduced_mass(self.j_dof[k], rb_a, self.j_dof[k + 1], rb_b);
                    let map = mesh_map(stage + 1);
                    let (ts, var) = self.meshes[stage]
                        .time_scale(m_red, w[k], "w_start", &|m| TABLE[map.vr(m) as usize].name);
                    take(ts, var);
                }
                Conn::Massless { shaft, c, d } => {
                    let j = self.j_dof[k].min(self.j_dof[k + 1]);
                    let base = shaft_base(shaft + 1);
                    take(TAU * (j / c).sqrt(), TABLE[(base + 1) as usize].name);
                    take(j / d, TABLE[(base + 2) as usize].name);
                }
                Conn::Wave { shaft, line, d } => {
                    let (td, z) = {
                        let l = &self.lines.borrow()[line];
                        (l.td, l.z)
                    };
                    let base = shaft_base(shaft + 1);
                    take(td, TABLE[(base + 5) as usize].name);
                    // The line's impedance and the damper act on the lighter end body as
                    // dampers: time constants J/Z and J/d.
                    let j = self.j_dof[k].min(self.j_dof[k + 1]);
                    take(j / z, TABLE[(base + 6) as usize].name);
                    take(j / d, TABLE[(base + 2) as usize].name);
                }
            }
        }
        if let Some(el) = &self.motor {
            take(TAU / el.w_rated, "motor.f_rated");
        }
        best
    }

    /// Records the waves of every wave shaft on their grids inside `[t0, t1]`.
    fn record(&self, t1: f64, y: &dyn Fn(f64) -> State) {
        let mut lines = self.lines.borrow_mut();
        for (k, c) in self.conns.iter().enumerate() {
            if let Conn::Wave { line, .. } = *c {
                let h = &mut lines[line];
                for j in h.pending(t1) {
                    let (_, w) = self.kinematics(&y(h.time(j)));
                    h.record(j, w[k], w[k + 1]);
                }
            }
        }
    }
}

impl System<N> for Train {
    type Mode = TrainMode;

    #[inline]
    fn rhs(&self, mode: &TrainMode, t: f64, y: &State) -> State {
        let v = self.eval(mode, t, y);
        self.derivatives(y, &v)
    }

    /// Every mesh's indicators ([`MeshCoupling::indicators`]), then the next kink of the
    /// load law.
    fn indicators(
        &self,
        mode: &TrainMode,
        t: f64,
        y: &State,
        out: &mut [f64; MAX_INDICATORS],
    ) -> usize {
        let kin = self.mesh_kin(t, y);
        let mut n = 0;
        for (i, mesh) in self.meshes.iter().enumerate() {
            if let Some(k) = &kin[i] {
                mesh.indicators(&mode.mesh[i], k, out, &mut n);
            }
        }
        if let Some(&k) = self.kinks.get(mode.load_seg) {
            out[n] = k - t;
            n += 1;
        }
        n
    }

    fn interior_samples(&self, mode: &TrainMode) -> usize {
        self.meshes
            .iter()
            .enumerate()
            .map(|(i, m)| m.interior_samples(&mode.mesh[i]))
            .max()
            .unwrap_or(0)
    }

    /// The meshes' bounds at their pinion speeds (and random-backlash grids) and the wave
    /// shafts' `T_d - 4 dt`.
    fn step_bound(&self, mode: &TrainMode, t: f64, y: &State) -> f64 {
        let (_, w) = self.kinematics(y);
        let mut b = f64::INFINITY;
        for (i, m) in self.meshes.iter().enumerate() {
            b = b
                .min(m.step_bound(&mode.mesh[i], w[self.pinion_dof[i]]))
                .min(m.noise_step_bound(t));
        }
        for l in self.lines.borrow().iter() {
            b = b.min(l.step_bound());
        }
        b
    }

    fn on_event(&self, mode: &TrainMode, _fired: usize, t: f64, y: &mut State) -> TrainMode {
        self.consistent_mode(Some(mode), t, y)
    }

    fn accepted(&self, _mode: &TrainMode, _t0: f64, t1: f64, y: &dyn Fn(f64) -> State) {
        if !self.lines.borrow().is_empty() {
            self.record(t1, y);
        }
    }

    fn rolled_back(&self, t: f64) {
        for l in self.lines.borrow_mut().iter_mut() {
            l.truncate(t);
        }
    }
}

/// Output block of the communication point.
const N_OUT: usize = (vr::NAT_FREQ - vr::MOTOR_PHI) as usize;

/// The Drivetrain FMU model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drivetrain {
    sys: Train,
    integ: Integrator<N, TrainMode>,
    t: f64,
    out: Vec<f64>,
    freqs: [f64; N_FREQ],
    /// The modal analysis for `logEvents`.
    #[serde(skip)]
    modal_report: String,
    mode_before: TrainMode,
}

/// Linearised chain at mean mesh stiffness: DOF mass matrix and, per connection, the
/// stiffness it adds (`lumped`) or the wave shaft it is.
fn natural_frequencies(sys: &Train) -> Result<([f64; N_FREQ], String), ModelError> {
    let nd = sys.n_dof();
    let m = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(sys.j_dof.clone()));
    // Static part of K and the wave shafts (k, Z, T_d).
    let mut k = DMatrix::<f64>::zeros(nd, nd);
    let mut waves = Vec::new();
    for (i, c) in sys.conns.iter().enumerate() {
        let (ga, gb, kc) = match *c {
            Conn::Massless { c, .. } => (1.0, -1.0, c),
            Conn::Mesh { stage, rb_a, rb_b } => (rb_a, rb_b, sys.meshes[stage].k_mean()),
            Conn::Wave { line, .. } => {
                let l = &sys.lines.borrow()[line];
                waves.push((i, l.z, l.td));
                continue;
            }
        };
        // Potential kc/2 (ga phi_i - gb phi_{i+1})^2 (shafts: ga = 1, gb = -1 gives the twist).
        let (a, b) = (ga, -gb);
        k[(i, i)] += kc * a * a;
        k[(i + 1, i + 1)] += kc * b * b;
        k[(i, i + 1)] += kc * a * b;
        k[(i + 1, i)] += kc * a * b;
    }
    let mut freqs = [0.0; N_FREQ];
    let mut report = String::new();
    if waves.is_empty() {
        let (f, modes) = modal::lumped_frequencies(&m, &k)
            .ok_or_else(|| ModelError::msg("natural frequencies: mass matrix not positive"))?;
        report.push_str("natural frequencies of the linearised drive (lumped shafts, mean mesh stiffness); mode shapes = DOF angles (motor first), mass-normalized:");
        for (i, fi) in f.iter().skip(1).take(N_FREQ).enumerate() {
            freqs[i] = *fi;
            let shape: Vec<String> = modes
                .column(i + 1)
                .iter()
                .map(|v| format!("{v:.4e}"))
                .collect();
            report.push_str(&format!(
                "\n  f{} = {fi:.3} Hz: [{}]",
                i + 1,
                shape.join(", ")
            ));
        }
        return Ok((freqs, report));
    }
    // Wave shafts: det(K_static + D_wave(w) - w^2 M) = 0, scanned up to the frequency of the
    // stiffest lumped element or 40 travel-time harmonics, whichever is higher.
    let td_min = waves.iter().map(|w| w.2).fold(f64::INFINITY, f64::min);
    let dyn_matrix = |w: f64| {
        let mut a = &k - &m * (w * w);
        for &(i, z, td) in &waves {
            let d = modal::wave_shaft_stiffness(z, td, w);
            a[(i, i)] += d[0][0];
            a[(i, i + 1)] += d[0][1];
            a[(i + 1, i)] += d[1][0];
            a[(i + 1, i + 1)] += d[1][1];
        }
        a
    };
    let lumped_top = modal::lumped_frequencies(&m, &k)
        .map(|(f, _)| f.last().copied().unwrap_or(0.0))
        .unwrap_or(0.0);
    let w_max = (TAU * lumped_top * 1.5)
        .max(4.0 * TAU / td_min.max(1e-12))
        .min(1e7);
    // The determinant on stack matrices (unused rows: identity), each row divided by its
    // mass (no overflow): one evaluation costs about a microsecond.
    type Big = nalgebra::SMatrix<f64, MAX_BODIES, MAX_BODIES>;
    let mut k_s = Big::identity();
    let mut inv_m = [0.0; MAX_BODIES];
    for i in 0..nd {
        inv_m[i] = 1.0 / m[(i, i)];
        for j in 0..nd {
            k_s[(i, j)] = k[(i, j)] * inv_m[i];
        }
    }
    let det = |w: f64| {
        let mut a = k_s;
        for i in 0..nd {
            a[(i, i)] -= w * w;
        }
        for &(i, z, td) in &waves {
            let d = modal::wave_shaft_stiffness(z, td, w);
            a[(i, i)] += d[0][0] * inv_m[i];
            a[(i, i + 1)] += d[0][1] * inv_m[i];
            a[(i + 1, i)] += d[1][0] * inv_m[i + 1];
            a[(i + 1, i + 1)] += d[1][1] * inv_m[i + 1];
        }
        a.determinant()
    };
    let w_min = 1e-3 * TAU;
    let roots = modal::roots(det, w_min, w_max, SCAN_INTERVALS);
    report.push_str("natural frequencies of the linearised drive (wave shafts: roots of det(D(w) - w^2 M)); mode shapes = DOF angles (motor first), normalized to the largest:");
    for (i, r) in roots.iter().take(N_FREQ).enumerate() {
        freqs[i] = r / TAU;
        let svd = dyn_matrix(*r).svd(false, true);
        let shape =
            svd.v_t.map(|vt| {
                let (imin, _) = svd.singular_values.iter().enumerate().fold(
                    (0, f64::INFINITY),
                    |a, (j, &s)| if s < a.1 { (j, s) } else { a },
                );
                let row = vt.row(imin).transpose();
                let big = row.amax().max(1e-300);
                row.iter()
                    .map(|v| format!("{:.4}", v / big))
                    .collect::<Vec<_>>()
            });
        report.push_str(&format!(
            "\n  f{} = {:.3} Hz: [{}]",
            i + 1,
            freqs[i],
            shape.unwrap_or_default().join(", ")
        ));
    }
    Ok((freqs, report))
}

fn check_inputs(inputs: &[InputSignal], t: f64) -> Result<(), ModelError> {
    params::finite_inputs(&TABLE, inputs)?;
    super::induction_motor::check_supply(
        (inputs[2].at(t), TABLE[vr::VOLTAGE as usize].name),
        (inputs[3].at(t), TABLE[vr::FREQUENCY as usize].name),
    )
}

impl Drivetrain {
    fn outputs(&self, inputs: &[InputSignal]) -> Vec<f64> {
        let mut out = vec![0.0; N_OUT];
        self.fill_outputs(inputs, &mut out);
        out
    }

    /// The outputs at the communication point into `out` (no allocation).
    fn fill_outputs(&self, inputs: &[InputSignal], out: &mut [f64]) {
        let sys = self.sys.with_inputs(inputs);
        let (y, mode) = self.integ.state_at(self.t);
        let v = sys.eval(&mode, self.t, &y);
        let nd = sys.n_dof();
        let o = |v: u32| (v - vr::MOTOR_PHI) as usize;
        out[o(vr::MOTOR_PHI)] = v.phi[0];
        out[o(vr::MOTOR_W)] = v.w[0];
        out[o(vr::MOTOR_A)] = v.alpha[0];
        out[o(vr::TAU_EL)] = v.tau_el;
        out[o(vr::I_S)] = v.i_s;
        out[o(vr::SLIP)] = match &sys.motor {
            Some(el) => {
                let ws = el.w_sync(sys.inputs[3].at(self.t));
                (ws - v.w[0]) / ws
            }
            None => 0.0,
        };
        out[o(vr::LOAD_PHI)] = v.phi[nd - 1];
        out[o(vr::LOAD_W)] = v.w[nd - 1];
        out[o(vr::LOAD_A)] = v.alpha[nd - 1];
        out[o(vr::LOAD_TAU_LAW)] = v.tau_law;
        let sat = |n: u64| n.min(i32::MAX as u64) as f64;
        out[o(vr::STEPS)] = sat(self.integ.stats.steps);
        out[o(vr::RHS_EVALS)] = sat(self.integ.stats.rhs_evals);
        // Connection torques by shaft, and the rigid shafts' reactions.
        let mut shaft_tau = [(0.0, 0.0); MAX_SHAFTS];
        for (k, c) in sys.conns.iter().enumerate() {
            match *c {
                Conn::Massless { shaft, .. } | Conn::Wave { shaft, .. } => {
                    shaft_tau[shaft] = v.conn_tau[k];
                }
                Conn::Mesh { stage, rb_b, .. } => {
                    let base = o(vr::STAGE_OUT + STAGE_OUTS * stage as u32);
                    let kin = v.kin[stage].expect("mesh kinematics");
                    out[base] = v.force[stage];
                    out[base + 1] = y[2 + 2 * k];
                    out[base + 2] = mode.mesh[stage].contact.code(kin.x) as f64;
                    out[base + 3] = rb_b * v.force[stage];
                }
            }
        }
        for (s, spec) in sys.shafts.iter().enumerate() {
            if spec.kind == ShaftKind::Rigid {
                // Body a of shaft s+1 is the motor (s = 0) or wheel s; the shaft's torque on
                // it is what accelerates it beyond the other torques it takes.
                let body = 2 * s;
                let other = if s == 0 {
                    v.tau_el + sys.inputs[0].at(self.t)
                } else {
                    let rb_b = match sys
                        .conns
                        .iter()
                        .find(|c| matches!(c, Conn::Mesh { stage, .. } if *stage == s - 1))
                    {
                        Some(Conn::Mesh { rb_b, .. }) => *rb_b,
                        _ => 0.0,
                    };
                    rb_b * v.force[s - 1]
                };
                let ta = sys.j_body[body] * v.alpha[sys.dof_of[body]] - other;
                shaft_tau[s] = (ta, -ta);
            }
            let base = o(vr::SHAFT_OUT + SHAFT_OUTS * s as u32);
            out[base] = shaft_tau[s].0;
            out[base + 1] = shaft_tau[s].1;
        }
    }
}

impl Model for Drivetrain {
    const NAME: &'static str = "Drivetrain";
    const GUID: &'static str = "{7d4e2b19-6a3c-4f8e-9b1d-2c5a8e0f3b05}";
    const DESCRIPTION: &'static str =
        "Monolithic drive train (seed 000): dq induction motor, n gear stages with the GearStage mesh, massless or wave-method shafts, driven machine";

    fn variables() -> &'static [Variable] {
        &TABLE
    }

    fn initialize_with_strings(
        values: &[f64],
        strings: &[String],
        resources: Option<&std::path::Path>,
        inputs: &[InputSignal],
        t0: f64,
        _tolerance: Option<f64>,
    ) -> Result<Self, ModelError> {
        let n_stages = params::in_range(&TABLE, values, vr::N_STAGES, 1.0, MAX_STAGES as f64)?;
        if n_stages.fract() != 0.0 {
            return Err(ModelError::var(
                "n",
                format!("must be an integer, got {n_stages}"),
            ));
        }
        let n_stages = n_stages as usize;
        check_inputs(inputs, t0)?;
        let motor = match params::param(values, vr::MOTOR_MODEL) as i32 {
            1 => Some(Electrics::from_params(&TABLE, values, vr::MOTOR)?.0),
            2 => None,
            m => {
                return Err(ModelError::var(
                    "motorModel",
                    format!("must be 1 (dq machine) or 2 (none), got {m}"),
                ))
            }
        };
        // The rotor inertia counts with either motor model.
        let j_motor = params::positive(&TABLE, values, vr::MOTOR + 8)?;
        let law = build_law(&TABLE, values, strings, vr::LOAD, true, resources)?;
        let j_load = params::positive(&TABLE, values, vr::LOAD + 5)?;
        let w0 = params::finite(&TABLE, values, vr::W_START)?;
        let rtol = params::in_range(&TABLE, values, vr::RTOL, 1e-14, 0.1)?;
        let max_step = params::positive(&TABLE, values, vr::MAX_STEP)?;
        if max_step < super::mesh::MIN_TIME_SCALE {
            return Err(ModelError::var(
                "maxStep",
                format!(
                    "{max_step:e} s is below {:e} s, the time resolution of the model",
                    super::mesh::MIN_TIME_SCALE
                ),
            ));
        }
        // Bodies: motor, (pinion, wheel) per stage, load.
        let mut j_body = vec![j_motor];
        let mut meshes = Vec::new();
        let mut radii = Vec::new();
        for i in 1..=n_stages {
            let b = stage_base(i);
            let pos = |v| params::positive(&TABLE, values, v);
            j_body.push(pos(b)?);
            j_body.push(pos(b + 1)?);
            radii.push((pos(b + 2)?, pos(b + 3)?));
            meshes.push(MeshCoupling::from_params(&MeshParams {
                values,
                strings,
                resources,
                table: &TABLE,
                map: mesh_map(i),
            })?);
        }
        j_body.push(j_load);
        let mut shafts = Vec::new();
        for j in 1..=n_stages + 1 {
            shafts.push(ShaftSpec::from_params(
                &TABLE,
                values,
                shaft_base(j),
                true,
                1.0,
            )?);
        }
        // DOFs and connections in chain order; speeds of the start state.
        let mut dof_of = vec![0usize];
        let mut j_dof = vec![j_motor];
        let mut conns = Vec::new();
        let mut pinion_dof = Vec::new();
        let mut w_body = vec![w0];
        let mut line_specs = Vec::new();
        for b in 0..2 * n_stages + 1 {
            let d = *dof_of.last().expect("motor");
            let w_left = w_body[b];
            let right_j = j_body[b + 1];
            if b % 2 == 0 {
                let s = b / 2;
                let spec = shafts[s];
                w_body.push(w_left);
                match spec.kind {
                    ShaftKind::Rigid => {
                        dof_of.push(d);
                        j_dof[d] += right_j;
                        if b + 1 < 2 * n_stages + 1 {
                            pinion_dof.push(d);
                        }
                        continue;
                    }
                    ShaftKind::Massless { c } => conns.push(Conn::Massless {
                        shaft: s,
                        c,
                        d: spec.d,
                    }),
                    ShaftKind::Wave { td, z, .. } => {
                        let cells = spec.cells.unwrap_or(DEFAULT_WAVE_CELLS).max(8);
                        conns.push(Conn::Wave {
                            shaft: s,
                            line: line_specs.len(),
                            d: spec.d,
                        });
                        line_specs.push(WaveHistory::new(z, td, cells, t0, w_left, w_left));
                    }
                }
                if b + 1 < 2 * n_stages + 1 {
                    pinion_dof.push(d + 1);
                }
            } else {
                let stage = b / 2;
                let (rb_a, rb_b) = radii[stage];
                w_body.push(rb_a * w_left / rb_b);
                conns.push(Conn::Mesh { stage, rb_a, rb_b });
            }
            dof_of.push(d + 1);
            j_dof.push(right_j);
        }
        let inv_j = j_dof.iter().map(|j| 1.0 / j).collect();
        let kinks = law.breakpoints().into_iter().filter(|&k| k > t0).collect();
        // A time-varying backlash starts at the start angle 0 and speed of each pinion.
        for (i, m) in meshes.iter_mut().enumerate() {
            m.start(t0, 0.0, w_body[1 + 2 * i]);
            m.prepare_step(t0, t0, &|r| mesh_name(i, r))?;
        }
        let sys = Train {
            n_stages,
            conns,
            j_dof,
            inv_j,
            dof_of,
            j_body,
            shafts,
            meshes,
            pinion_dof,
            motor,
            law,
            kinks,
            lines: RefCell::new(line_specs),
            inputs: [inputs[0], inputs[1], inputs[2], inputs[3]],
        };
        let mut y = State::zeros();
        y[1] = w0;
        // Relative coordinates start at 0 with 0 rates (the kinematic start speeds).
        let (ts, var) = sys.time_scale(&y);
        if ts < super::mesh::MIN_TIME_SCALE {
            return Err(ModelError::var(
                var,
                format!("makes the fastest time scale of the drive {ts:e} s, below {:e} s: no solver can follow it", super::mesh::MIN_TIME_SCALE),
            ));
        }
        let mode = sys.consistent_mode(None, t0, &y);
        // Tolerances: relative rtol with absolute floors rtol*nominal; unused states off.
        let nd = sys.n_dof();
        let mut rel = State::zeros();
        let mut nominal = State::repeat(1.0);
        let w_nom = sys
            .motor
            .as_ref()
            .map_or(w0.abs().max(1.0), |el| el.w_sync(1.0));
        rel[0] = rtol;
        rel[1] = rtol;
        nominal[1] = w_nom;
        for (k, c) in sys.conns.iter().enumerate() {
            rel[2 + 2 * k] = rtol;
            rel[3 + 2 * k] = rtol;
            let (lq, wq) = match *c {
                Conn::Mesh { stage, rb_a, rb_b } => {
                    let m = &sys.meshes[stage];
                    let l = m.length_scale(0.0);
                    let m_red =
                        crate::physics::reduced_mass(sys.j_dof[k], rb_a, sys.j_dof[k + 1], rb_b);
                    (l, l * (m.k_ref() / m_red).sqrt())
                }
                _ => (1e-6, 1e-6 * w_nom),
            };
            nominal[2 + 2 * k] = lq;
            nominal[3 + 2 * k] = wq;
        }
        for i in 2 + 2 * (nd - 1)..PSI {
            nominal[i] = 1.0;
        }
        if let Some(el) = &sys.motor {
            for i in 0..4 {
                rel[PSI + i] = rtol;
                nominal[PSI + i] = el.flux_scale();
            }
        }
        let integ = {
            let mut it = Integrator::new(&sys, t0, y, mode, rel, nominal * rtol, max_step);
            it.method = Method::Dopri5;
            it
        };
        let (freqs, modal_report) = natural_frequencies(&sys)?;
        let mut dt = Drivetrain {
            sys,
            integ,
            t: t0,
            out: Vec::new(),
            freqs,
            modal_report,
            mode_before: mode,
        };
        dt.out = dt.outputs(inputs);
        Ok(dt)
    }

    fn do_step(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<StepEnd, ModelError> {
        check_inputs(inputs, t)?;
        self.mode_before = self.integ.state_at(self.t).1;
        let t_fast = self.sys.time_scale(&self.integ.y).0;
        for (i, m) in self.sys.meshes.iter_mut().enumerate() {
            m.prepare_step(self.t, t + h, &|r| mesh_name(i, r))?;
        }
        let (sys, integ) = (&mut self.sys, &mut self.integ);
        let end = step_integrated(sys, integ, inputs, self.t, t + h, t_fast, "maxStep")?;
        self.t = end.reached(t + h);
        let mut out = std::mem::take(&mut self.out);
        self.fill_outputs(inputs, &mut out);
        self.out = out;
        Ok(end)
    }

    fn restored(self, fresh: Self, inputs: &[InputSignal]) -> Result<Self, ModelError> {
        let bad = |what: &str| ModelError::msg(format!("FMU state refused: {what}"));
        let lines = self.sys.lines.into_inner();
        let fresh_lines = fresh.sys.lines.borrow();
        if lines.len() != fresh_lines.len()
            || !lines
                .iter()
                .zip(fresh_lines.iter())
                .all(|(a, b)| a.consistent_with(b))
        {
            return Err(bad("wave-shaft history does not fit the parameters"));
        }
        drop(fresh_lines);
        let mut meshes = Vec::new();
        for (m, f) in self.sys.meshes.iter().zip(fresh.sys.meshes.iter()) {
            meshes.push(
                m.restored(f)
                    .ok_or_else(|| bad("excitation phase accumulator is not finite"))?,
            );
        }
        if meshes.len() != fresh.sys.meshes.len() {
            return Err(bad("stage count does not fit the parameters"));
        }
        let sys = Train {
            inputs: self.sys.inputs,
            meshes,
            lines: RefCell::new(lines),
            ..fresh.sys
        };
        let mode_ok = |m: &TrainMode, t: f64, y: &State| sys.mode_is_valid(m, t, y);
        let integ = self
            .integ
            .restored(&fresh.integ, mode_ok)
            .map_err(|e| bad(&e))?;
        check_restored(&sys.inputs, self.t, integ.t)?;
        let history_ok = sys.lines.borrow().iter().all(|l| {
            let newest = l.time(l.last);
            newest <= integ.t + l.dt && newest >= integ.t - l.td - 2.0 * l.dt || l.last == 0
        });
        if !history_ok {
            return Err(bad("wave-shaft history does not reach the solver time"));
        }
        if !mode_ok(&self.mode_before, self.t, &integ.state_at(self.t).0) {
            return Err(bad("previous discrete state is not valid"));
        }
        let mut dt = Drivetrain {
            sys,
            integ,
            t: self.t,
            out: Vec::new(),
            freqs: fresh.freqs,
            modal_report: fresh.modal_report,
            mode_before: self.mode_before,
        };
        dt.out = dt.outputs(inputs);
        Ok(dt)
    }

    fn output(&self, v: u32, inputs: &[InputSignal]) -> f64 {
        if (vr::NAT_FREQ..vr::NAT_FREQ + N_FREQ as u32).contains(&v) {
            return self.freqs[(v - vr::NAT_FREQ) as usize];
        }
        let i = (v - vr::MOTOR_PHI) as usize;
        if InputSignal::all_same(&inputs[..4], &self.sys.inputs) {
            self.out[i]
        } else {
            self.outputs(inputs)[i]
        }
    }

    fn step_limit(&self) -> Option<(f64, &'static str)> {
        Some((self.integ.max_step, "maxStep"))
    }

    fn initialization_report(&self) -> Option<String> {
        Some(self.modal_report.clone())
    }

    fn event_report(&self) -> Option<String> {
        let (m0, m1) = (self.mode_before, self.integ.state_at(self.t).1);
        if m0 == m1 {
            return None;
        }
        let mut parts = Vec::new();
        for i in 0..self.sys.n_stages {
            let (a, b) = (m0.mesh[i], m1.mesh[i]);
            if a != b {
                parts.push(format!(
                    "stage {}: contact {:?} -> {:?} ({} impacts in all), noPulling {:?} -> {:?}, segment {} -> {}",
                    i + 1,
                    a.contact,
                    b.contact,
                    b.impacts,
                    a.regime,
                    b.regime,
                    a.seg,
                    b.seg
                ));
            }
        }
        if m0.load_seg != m1.load_seg {
            parts.push(format!(
                "load law segment {} -> {}",
                m0.load_seg, m1.load_seg
            ));
        }
        Some(parts.join("; "))
    }

    /// First derivatives of the motor and load angles and speeds (the speeds and the
    /// accelerations); the other outputs have none.
    fn output_derivative(&self, v: u32, order: i32, inputs: &[InputSignal]) -> Option<f64> {
        if order != 1 {
            return None;
        }
        let of = match v {
            vr::MOTOR_PHI => vr::MOTOR_W,
            vr::MOTOR_W => vr::MOTOR_A,
            vr::LOAD_PHI => vr::LOAD_W,
            vr::LOAD_W => vr::LOAD_A,
            _ => return None,
        };
        Some(self.output(of, inputs))
    }
}

#[cfg(test)]
mod tests;
