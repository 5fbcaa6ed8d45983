//! The Drivetrain's variable table: value references, the stage and shaft row groups, and
//! the start values of the wave-method paper's drive.
use super::*;

/// Rows per stage: body rows, mesh groups A, B, C and D.
pub const STAGE_ROWS: u32 = 4 + crate::models::mesh::mv::D_END;
/// Rows per shaft.
pub const SHAFT_ROWS: u32 = 9;
/// Output rows per stage and per shaft.
pub(super) const STAGE_OUTS: u32 = 4;
pub(super) const SHAFT_OUTS: u32 = 2;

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
    /// The couplings of the motor and the load flange (torque or TLM,
    /// [`crate::models::port`]), appended: coupling, `c`, `Zc`, `tau_line` of each.
    pub const PORTS: u32 = SHAFT + SHAFT_ROWS * MAX_SHAFTS as u32;
    pub const MOTOR_COUPLING: u32 = PORTS;
    pub const MOTOR_C: u32 = PORTS + 1;
    pub const MOTOR_C_RATE: u32 = PORTS + 2;
    pub const MOTOR_ZC: u32 = PORTS + 3;
    pub const MOTOR_TAU_LINE: u32 = PORTS + 4;
    pub const LOAD_COUPLING: u32 = PORTS + 5;
    pub const LOAD_C: u32 = PORTS + 6;
    pub const LOAD_C_RATE: u32 = PORTS + 7;
    pub const LOAD_ZC: u32 = PORTS + 8;
    pub const LOAD_TAU_LINE: u32 = PORTS + 9;
    /// `startInEquilibrium`, appended so that the value references above stay as they were.
    pub const START_EQ: u32 = PORTS + 10;
    /// Planetary stage rows of stage `i` at `PLANETARY + PLANETARY_ROWS (i-1)` (appended):
    /// `type, N, input, z_r, J_s, J_c, J_p, m_p`, then the ring mesh block.
    pub const PLANETARY: u32 = PORTS + 11;
    /// Planetary outputs of stage `i` at `PL_OUT + PL_OUTS (i-1)`: `sunMesh.force[1..8]`,
    /// `ringMesh.force[1..8]`, `loadSharing[1..8]`.
    pub const PL_OUT: u32 = PLANETARY + PLANETARY_ROWS * MAX_STAGES as u32;
    /// Mesh group E of stage `i` at `MESH_E + E_LEN (i-1)` (appended): mesh friction and gear
    /// losses ([`crate::models::mesh::mv`] `E_START..E_END`) of a spur stage's mesh, or of a
    /// planetary stage's sun meshes.
    pub const MESH_E: u32 = PL_OUT + PL_OUTS * MAX_STAGES as u32;
    /// The loss outputs (appended): `loss.power`, `loss.energy`, then `stage[i].loss.power`
    /// and `stage[i].mesh.friction` at `STAGE_LOSS + 2 (i-1)`.
    pub const LOSS_POWER: u32 = MESH_E + mv::E_LEN * MAX_STAGES as u32;
    pub const LOSS_ENERGY: u32 = LOSS_POWER + 1;
    pub const STAGE_LOSS: u32 = LOSS_POWER + 2;
    /// One past the loss outputs.
    pub const LOSS_END: u32 = STAGE_LOSS + STAGE_LOSS_OUTS * MAX_STAGES as u32;
    /// Group E of stage `i`'s ring meshes (planetary stages) at `RING_E + E_LEN (i-1)`
    /// (appended).
    pub const RING_E: u32 = LOSS_END;
    pub const COUNT: u32 = RING_E + mv::E_LEN * MAX_STAGES as u32;
}

/// Loss output rows per stage: `stage[i].loss.power`, `stage[i].mesh.friction`.
pub(super) const STAGE_LOSS_OUTS: u32 = 2;

/// Planetary rows per stage before the ring mesh block.
pub const PL_PARAMS: u32 = 8;
/// Planetary rows per stage.
pub const PLANETARY_ROWS: u32 = PL_PARAMS + crate::models::planetary::block::RING_BLOCK_ROWS;
/// Planetary output rows per stage.
pub const PL_OUTS: u32 = 3 * crate::models::planetary_stage::MAX_PLANETS as u32;

/// First planetary row of stage `i` (1-based): `stage[i].type`.
pub const fn planetary_base(i: usize) -> u32 {
    vr::PLANETARY + PLANETARY_ROWS * (i as u32 - 1)
}
/// Planetary output `q` (0 sun-mesh force, 1 ring-mesh force, 2 load sharing) of planet `n`
/// (0-based) of stage `i` (1-based).
pub const fn pl_out(i: usize, q: u32, n: usize) -> u32 {
    vr::PL_OUT
        + PL_OUTS * (i as u32 - 1)
        + q * crate::models::planetary_stage::MAX_PLANETS as u32
        + n as u32
}

/// The rows stage `i`'s ring mesh shares with the stage (`z_a` the planet's `stage[i].z_b`,
/// `z_b` `stage[i].z_r`, the geometry rows of the stage's own mesh block) and the one it has
/// not (no ISO 6336 option for the internal mesh).
const fn ring_shared(i: usize) -> [(u32, u32); 6] {
    let m = mesh_map(i);
    [
        (mv::Z_A, m.vr(mv::Z_B)),
        (mv::Z_B, planetary_base(i) + 3),
        (mv::MODULE, m.vr(mv::MODULE)),
        (mv::PRESSURE_ANGLE, m.vr(mv::PRESSURE_ANGLE)),
        (mv::HELIX_ANGLE, m.vr(mv::HELIX_ANGLE)),
        (mv::FROM_GEOMETRY, crate::models::mesh::NO_ROW),
    ]
}
static RING_SHARED: [[(u32, u32); 6]; MAX_STAGES] = [
    ring_shared(1),
    ring_shared(2),
    ring_shared(3),
    ring_shared(4),
    ring_shared(5),
    ring_shared(6),
    ring_shared(7),
    ring_shared(8),
];

/// Ring mesh rows of stage `i` (1-based).
pub(super) fn ring_map(i: usize) -> VrMap {
    crate::models::planetary::with_losses(
        crate::models::planetary::block_map(
            planetary_base(i) + PL_PARAMS,
            true,
            &RING_SHARED[i - 1],
        ),
        vr::RING_E + mv::E_LEN * (i as u32 - 1),
    )
}

pub(super) const STAGE_TYPES: &[(i32, &str)] = &[
    (1, "spur stage: pinion, wheel and one mesh"),
    (
        2,
        "planetary stage, ring held: sun, carrier and N planets (the stage's mesh block is the sun mesh's)",
    ),
];
pub(super) const PL_INPUTS: &[(i32, &str)] = &[
    (1, "sun in (the motor side), carrier out: a reduction"),
    (
        2,
        "carrier in (the motor side), sun out: a speed-up (wind turbine)",
    ),
];

/// The planetary rows of stage prefix `$p` (before its ring block).
macro_rules! planetary_rows {
    ($p:literal) => {{
        use crate::models::ranges::*;
        use crate::models::table::{choice, parameter, within};
        use Kind::*;
        [
            choice(concat!($p, "type"), 1, STAGE_TYPES, "stage kind"),
            within(PLANETS, parameter(concat!($p, "N"), Integer, 3.0, "", "planetary stage: number of planets, equally spaced, 1..8 (at most 8 in all the stages)")),
            choice(concat!($p, "input"), 1, PL_INPUTS, "planetary stage: the member on the motor side"),
            within(TEETH, parameter(concat!($p, "z_r"), Integer, 81.0, "", "planetary stage: ring teeth (internal; z_r = z_a + 2 z_b, the stage's z_a the sun's and z_b the planets' teeth)")),
            within(INERTIA, parameter(concat!($p, "J_s"), Real, 3.64e-4, "kg.m2", "planetary stage: sun inertia")),
            within(INERTIA, parameter(concat!($p, "J_c"), Real, 5.0e-2, "kg.m2", "planetary stage: carrier inertia without the planets (their masses N m_p r_c^2 are added)")),
            within(INERTIA, parameter(concat!($p, "J_p"), Real, 1.52e-3, "kg.m2", "planetary stage: inertia of one planet about its own axis")),
            within(MASS, parameter(concat!($p, "m_p"), Real, 1.5, "kg", "planetary stage: planet mass (in the carrier inertia at the planet-centre radius)")),
        ]
    }};
}

macro_rules! planetary_outputs {
    ($p:literal) => {{
        const fn row(name: &'static str, unit: &'static str, d: &'static str) -> Variable {
            table::output(name, Kind::Real, unit, d, &[])
        }
        table::join::<{ PL_OUTS as usize }>(&[
            &crate::indexed!(prefix $p, row, "sunMesh.force", [1 2 3 4 5 6 7 8], |j| ("N"), "planetary stage: sun-planet mesh force of planet"),
            &crate::indexed!(prefix $p, row, "ringMesh.force", [1 2 3 4 5 6 7 8], |j| ("N"), "planetary stage: ring-planet mesh force of planet"),
            &crate::indexed!(prefix $p, row, "loadSharing", [1 2 3 4 5 6 7 8], |j| ("1"), "planetary stage: load-sharing factor N F_sn/sum(F_s) (1 if no force) of planet"),
        ])
    }};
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
pub(super) fn mesh_name(i: usize, m: u32) -> &'static str {
    TABLE[mesh_map(i + 1).vr(m) as usize].name
}

/// Mesh rows of stage `i`.
pub(super) const fn mesh_map(i: usize) -> VrMap {
    let b = stage_base(i) + 4;
    VrMap {
        a: b,
        b: b + mv::A_LEN,
        c: b + mv::AB_LEN,
        d: Some(b + mv::D_START),
        // Group E is its own appended block (a planetary stage's sun meshes read it, its ring
        // meshes their own, [`ring_map`]).
        e: Some(vr::MESH_E + mv::E_LEN * (i as u32 - 1)),
        shared: &[],
    }
}

pub(super) const MOTOR_MODELS: &[(i32, &str)] = &[
    (1, "built-in dq induction machine (motor.* parameters)"),
    (
        2,
        "none: the rotor (inertia motor.J) is driven by the input motor.tau only",
    ),
];
pub(super) const SHAFT_MODELS: &[(i32, &str)] = &[
    (0, "rigid"),
    (1, "massless spring-damper"),
    (2, "wave method"),
];
pub(super) const LOAD_LAWS: &[(i32, &str)] = &[
    (0, "none: the input load.tau only"),
    (1, "constant tau0"),
    (2, "ramp to the plateau tau0 at t_ramp"),
    (3, "fan/pump -c_fan*w*|w|"),
    (4, "table over time from load.table.file"),
];

/// The motor's and the load's torque from outside: the torque input, or `c - Zc*w` in TLM
/// mode.
pub(super) const MOTOR_TAU_IN: &[u32] = &[vr::MOTOR_TAU, vr::MOTOR_C, vr::MOTOR_ZC];
pub(super) const LOAD_TAU_IN: &[u32] = &[vr::LOAD_TAU, vr::LOAD_C, vr::LOAD_ZC];
/// Input slots: `motor.tau`, `load.tau`, `motor.voltageScale`, `motor.frequencyScale`, then
/// the TLM inputs `motor.c`, `motor.c_rate`, `motor.Zc`, `load.c`, `load.c_rate`, `load.Zc`.
pub(super) const N_INPUTS: usize = 10;
pub(super) const FREQUENCY_IN: &[u32] = &[vr::FREQUENCY];

pub(super) const fn nat_row(name: &'static str, kind: Kind, description: &'static str) -> Variable {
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

macro_rules! stage_loss_outputs {
    ($p:literal) => {{
        use table::output;
        use Kind::*;
        [
            output(
                concat!($p, "loss.power"),
                Real,
                "W",
                "power the stage loses to mesh friction (or the efficiency loss) and to the drag of pinion and wheel (0 with mesh.frictionModel = 0); a planetary stage: of all its sun and ring meshes and their members' drag",
                &[],
            ),
            output(
                concat!($p, "mesh.friction"),
                Real,
                "N",
                "friction force of the mesh: sum of xi*mu*|F_j| over the pairs (sliding friction), or the force the driven member misses (efficiency model); 0 otherwise; a planetary stage: the sum over its sun meshes",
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

/// The start-up drive of the wave-method paper (see the README): 4 stages, wave shafts, the paper's load ramp.
pub(super) const DEFAULTS: &[(u32, f64)] = &seed000::VALUES;

pub(super) const fn set_choices<const K: usize>(
    mut t: [Variable; K],
    vr: u32,
    choices: &'static [(i32, &'static str)],
) -> [Variable; K] {
    t[vr as usize].choices = choices;
    t
}

pub(super) static TABLE: [Variable; vr::COUNT as usize] = {
    use crate::models::ranges::*;
    use table::{choice, input, input_start, output, parameter, text_parameter, within};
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
            within(TORQUE, input(
                "motor.tau",
                "N.m",
                "torque the outside applies to the motor rotor (added to the air-gap torque; read with motor.coupling = 1)",
            )),
            within(TORQUE, input(
                "load.tau",
                "N.m",
                "torque the outside applies to the driven machine (added to the load law; read with load.coupling = 1)",
            )),
            within(VOLTAGE_SCALE, input_start(
                "motor.voltageScale",
                1.0,
                "1",
                "supply voltage / V_rated (soft starter), >= 0",
            )),
            within(FREQUENCY_SCALE, input_start(
                "motor.frequencyScale",
                1.0,
                "1",
                "supply frequency / f_rated (VFD), > 0",
            )),
            output("motor.phi", Real, "rad", "motor rotor angle", &[]),
            output("motor.w", Real, "rad/s", "motor rotor speed", &[]),
            output(
                "motor.a",
                Real,
                "rad/s2",
                "motor rotor acceleration",
                MOTOR_TAU_IN,
            ),
            output("motor.tau_el", Real, "N.m", "air-gap (electromagnetic) torque (0 with motorModel = 2)", &[]),
            output("motor.i_s", Real, "A", "stator current amplitude (0 with motorModel = 2)", &[]),
            output("motor.slip", Real, "1", "(w_sync - w)/w_sync (0 with motorModel = 2)", FREQUENCY_IN),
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
            within(STAGES, parameter("n", Integer, 4.0, "", "number of gear stages, 1..8")),
            choice("motorModel", 1, MOTOR_MODELS, "motor model"),
            within(SPEED, parameter(
                "w_start",
                Real,
                0.0,
                "rad/s",
                "initial motor speed: all bodies turn with it at their ratios, shafts untwisted, every mesh at zero deflection (the middle of its backlash when its transmission error is 0 at the start), all bodies at angle 0, motor fluxes 0",
            )),
            within(RTOL, parameter("rtol", Real, 1e-6, "1", "solver relative tolerance")),
            within(SOLVER_STEP, parameter("maxStep", Real, 1e-4, "s", "largest internal solver step")),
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
        &crate::tlm_port_rows!("motor.", MOTOR_TAU_IN),
        &crate::tlm_port_rows!("load.", LOAD_TAU_IN),
        // Appended: the static start.
        &[parameter(
            "startInEquilibrium",
            Boolean,
            0.0,
            "",
            "start in the quasi-static state under the start torques (motor, load law and both flanges at t0): every shaft twisted and every mesh deflected on its loaded flank (x = F/k(phase0) + b sign F, teeth following the TE; planetary stages with their load sharing), the drive accelerating as one rigid body if the torques do not balance; false: the w_start state",
        )],
        // Appended: planetary stages.
        &planetary_rows!("stage[1]."),
        &crate::planetary_mesh_block!(ring "stage[1].ringMesh."),
        &planetary_rows!("stage[2]."),
        &crate::planetary_mesh_block!(ring "stage[2].ringMesh."),
        &planetary_rows!("stage[3]."),
        &crate::planetary_mesh_block!(ring "stage[3].ringMesh."),
        &planetary_rows!("stage[4]."),
        &crate::planetary_mesh_block!(ring "stage[4].ringMesh."),
        &planetary_rows!("stage[5]."),
        &crate::planetary_mesh_block!(ring "stage[5].ringMesh."),
        &planetary_rows!("stage[6]."),
        &crate::planetary_mesh_block!(ring "stage[6].ringMesh."),
        &planetary_rows!("stage[7]."),
        &crate::planetary_mesh_block!(ring "stage[7].ringMesh."),
        &planetary_rows!("stage[8]."),
        &crate::planetary_mesh_block!(ring "stage[8].ringMesh."),
        &planetary_outputs!("stage[1]."),
        &planetary_outputs!("stage[2]."),
        &planetary_outputs!("stage[3]."),
        &planetary_outputs!("stage[4]."),
        &planetary_outputs!("stage[5]."),
        &planetary_outputs!("stage[6]."),
        &planetary_outputs!("stage[7]."),
        &planetary_outputs!("stage[8]."),
        // Appended: mesh friction and gear losses of the stages (group E; a planetary stage's
        // sun meshes), and their outputs.
        &crate::mesh_rows_e!("stage[1]."),
        &crate::mesh_rows_e!("stage[2]."),
        &crate::mesh_rows_e!("stage[3]."),
        &crate::mesh_rows_e!("stage[4]."),
        &crate::mesh_rows_e!("stage[5]."),
        &crate::mesh_rows_e!("stage[6]."),
        &crate::mesh_rows_e!("stage[7]."),
        &crate::mesh_rows_e!("stage[8]."),
        &[
            output("loss.power", Real, "W", "power lost to mesh friction (or the efficiency loss) and drag in all the stages", &[]),
            output("loss.energy", Real, "J", "energy lost to mesh friction and drag since the start, the integral of loss.power (0 without losses)", &[]),
        ],
        &stage_loss_outputs!("stage[1]."),
        &stage_loss_outputs!("stage[2]."),
        &stage_loss_outputs!("stage[3]."),
        &stage_loss_outputs!("stage[4]."),
        &stage_loss_outputs!("stage[5]."),
        &stage_loss_outputs!("stage[6]."),
        &stage_loss_outputs!("stage[7]."),
        &stage_loss_outputs!("stage[8]."),
        // Appended: the losses of the planetary stages' ring meshes.
        &crate::mesh_rows_e!("stage[1].ringMesh."),
        &crate::mesh_rows_e!("stage[2].ringMesh."),
        &crate::mesh_rows_e!("stage[3].ringMesh."),
        &crate::mesh_rows_e!("stage[4].ringMesh."),
        &crate::mesh_rows_e!("stage[5].ringMesh."),
        &crate::mesh_rows_e!("stage[6].ringMesh."),
        &crate::mesh_rows_e!("stage[7].ringMesh."),
        &crate::mesh_rows_e!("stage[8].ringMesh."),
    ]);
    t = set_choices(t, vr::LOAD, LOAD_LAWS);
    let mut j = 1;
    while j <= MAX_SHAFTS {
        t = set_choices(t, shaft_base(j), SHAFT_MODELS);
        j += 1;
    }
    let mut i = 0;
    while i < DEFAULTS.len() {
        t = crate::models::mesh::rows::with_start(t, DEFAULTS[i].0, DEFAULTS[i].1);
        i += 1;
    }
    t
};
