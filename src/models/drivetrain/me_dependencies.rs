//! The Drivetrain's Model Exchange structure: `<Derivatives>` and the `<InitialUnknowns>` of the
//! state and derivative variables, from [`Train::eval`] and [`Train::derivatives`].
//!
//! States ([`STATES`](super::exchange::STATES)): `phi_0`, `w_0` (the motor's DOF), then
//! `q[k+1]`, `q_dot[k+1]` at `2 + 2k`, `3 + 2k`, the relative coordinate of connection `k`
//! (0-based, chain order; connection `k` joins DOF `k` and DOF `k + 1`), then the four motor
//! fluxes. Which element connection `k` is depends on the configuration (the number of stages,
//! which shafts are rigid), so each list is the union over every configuration:
//! * a connection's torque reads its own `q`, `q_dot` and, for a mesh, the absolute angle and
//!   speed of its left DOF (the mesh phase, the transmission error and its rate), which are
//!   `phi_0`, `w_0` and the relative coordinates and rates of every connection to its left;
//! * DOF `d`'s acceleration reads the connections `d - 1` and `d`, on DOF 0 the motor's air-gap
//!   torque (the four fluxes) and `motor.tau`, on the last DOF (any `d >= 1`: with fewer stages
//!   or rigid shafts the load moves left) the load law at its speed and `load.tau`;
//! * `q_dot[k+1]' = w_{k+1}' - w_k'` (shaft) or `rb_a w_k' - rb_b w_{k+1}'` (mesh) reads DOFs `k`
//!   and `k + 1`: the connections `k - 1` to `k + 1`, so every state up to connection `k + 1`.
//!
//! TLM coupling of the motor or the load flange (`c - Zc w`) and wave shafts have no Model
//! Exchange form: the state and derivative variables read 0 then (in either interface and
//! mode), so no TLM input and no wave-shaft parameter appears, and in initialization mode every
//! variable that is not 0 by itself reads both couplings and every shaft's `shaftModel`.
use super::*;

/// Connections (the chain's elements between bodies, less the rigid shafts).
const CONNS: usize = MAX_BODIES - 1;

const fn q(k: usize) -> usize {
    2 + 2 * k
}

/// States `phi_0, w_0, q[1], q_dot[1], ..., q[k+1], q_dot[k+1]` (connections `0..=k`).
fn up_to(k: usize) -> Vec<usize> {
    (0..q(k) + 2).collect()
}

const PSI_ALL: [usize; 4] = [PSI, PSI + 1, PSI + 2, PSI + 3];

/// `<Derivatives>`: the states and inputs the derivative of state `i` reads.
pub(super) fn derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
    use vr::{FREQUENCY as FS, LOAD_TAU, MOTOR_TAU, VOLTAGE as VS};
    let (qs, ds, qr, dr) = (PSI, PSI + 1, PSI + 2, PSI + 3);
    match i {
        // phi_0' = w_0.
        0 => (vec![1], vec![]),
        // J_0 w_0' = T_e(psi) + motor.tau + the torque of connection 0 (a shaft: q[1], q_dot[1];
        // mesh 1 with shaft 1 rigid: also phi_0, w_0).
        1 => ([&up_to(0)[..], &PSI_ALL].concat(), vec![MOTOR_TAU]),
        // q[k+1]' = q_dot[k+1].
        _ if i < PSI && i.is_multiple_of(2) => (vec![i + 1], vec![]),
        // q_dot[k+1]': DOFs k and k + 1, connections k - 1 to k + 1; the motor on DOF 0; the
        // load on DOF k + 1 when connection k is the last.
        _ if i < PSI => {
            let k = (i - 3) / 2;
            let mut xs = up_to((k + 1).min(CONNS - 1));
            let mut us = vec![LOAD_TAU];
            if k == 0 {
                xs.extend(PSI_ALL);
                us.insert(0, MOTOR_TAU);
            }
            (xs, us)
        }
        // psi_qs' = v_qs - w_e psi_ds - R_s i_qs(psi_qs, psi_qr).
        _ if i == qs => (vec![qs, ds, qr], vec![VS, FS]),
        // psi_ds' = w_e psi_qs - R_s i_ds(psi_ds, psi_dr).
        _ if i == ds => (vec![qs, ds, dr], vec![FS]),
        // psi_qr' = -(w_e - p w_0) psi_dr - R_r i_qr(psi_qs, psi_qr).
        _ if i == qr => (vec![1, qs, qr, dr], vec![FS]),
        // psi_dr' = (w_e - p w_0) psi_qr - R_r i_dr(psi_ds, psi_dr).
        _ if i == dr => (vec![1, ds, qr, dr], vec![FS]),
        _ => unreachable!("Drivetrain has {N} states, not {i}"),
    }
}

/// What the static start reads ([`super::equilibrium`]): `startInEquilibrium`, the start
/// speed, the stage count, the torque inputs, the motor's and the load's inertia, the load
/// law, every stage (inertias, radii, mesh: stiffness at the start phase, backlash, TE) and
/// every shaft (stiffness, wave impedance and travel time). The air-gap torque of the start
/// fluxes (0) reads nothing, nor the TLM inputs (no Model Exchange form).
fn static_chain() -> Vec<u32> {
    use vr::*;
    let mut d = vec![START_EQ, W_START, N_STAGES, MOTOR_TAU, LOAD_TAU, MOTOR + 8];
    d.extend(rows(LOAD, 6));
    for s in 1..=MAX_STAGES {
        d.extend(rows(stage_base(s), STAGE_ROWS));
    }
    for j in 1..=MAX_SHAFTS {
        d.extend(rows(shaft_base(j), SHAFT_ROWS));
    }
    d
}

/// The parameter rows `first..first + len`.
fn rows(first: u32, len: u32) -> impl Iterator<Item = u32> {
    (first..first + len)
        .filter(|&v| TABLE[v as usize].causality == crate::models::Causality::Parameter)
}

/// `<InitialUnknowns>` of `state.*` (`i < 40`) and `der(state.*)` (`40 <= i < 80`). The drive
/// starts with every body at angle 0 turning at `w_start` times its ratio, shafts untwisted,
/// meshes at zero deflection, fluxes 0 ([`Drivetrain::initialize`]): only `w_0` is not 0, and
/// of the derivatives `phi_0' = w_start`, the fluxes' `psi_qs' = v_qs` (the currents and the
/// air-gap torque are 0), the `q' = q_dot = 0`, and the accelerations, which read the torque
/// inputs, the meshes' forces at zero deflection (transmission error, backlash, damping at the
/// start speeds), the load law at local time 0 (where the ramp is 0: `t_ramp` is not read) and
/// the inertias; the massless shafts' torques `c q + d q_dot` are 0:
/// * `w_0'`: `motor.tau`, `motor.J`, shaft 1's `shaftModel` and stage 1 (with shaft 1 rigid,
///   pinion 1 turns with the motor and connection 0 is mesh 1);
/// * `q_dot[k+1]'` (DOFs `k`, `k + 1`, connections `k - 1` to `k + 1`): connection `c` is the
///   chain element `e >= c` (rigid shafts before it move it left), so the stages `i >= k/2`
///   with all their rows, every stage's radii (the start speeds follow the ratios), `n`, the
///   load and `w_start`; for `k = 0` `motor.tau` and `motor.J`;
/// * and each of these every shaft's `shaftModel` (which shafts are rigid decides what
///   connection `k` is; a wave shaft has no Model Exchange form), both couplings and every
///   stage's `mesh.frictionModel` (mesh losses have no Model Exchange form).
///
/// With `startInEquilibrium` ([`super::equilibrium`]) every relative coordinate and its rate
/// (`delta' = e'` of a mesh), and so every `q'` and acceleration, read the whole static chain
/// ([`static_chain`]); `w_0 = w_start` and the fluxes are as without it.
pub(super) fn initial_dependencies(i: usize) -> Vec<u32> {
    use vr::*;
    let motor = [MOTOR_TAU, MOTOR + 8];
    let mut d: Vec<u32> = match i {
        // The states: only w_0 = w_start is not 0 (and the static chain's coordinates).
        0 => return vec![],
        1 => vec![W_START],
        _ if i < PSI => static_chain(),
        _ if i < N => return vec![],
        // phi_0' = w_0.
        _ if i == N => vec![W_START],
        _ if i == N + 1 => [&motor[..], &[W_START]]
            .concat()
            .into_iter()
            .chain(rows(stage_base(1), STAGE_ROWS))
            .chain(static_chain())
            .collect(),
        // psi_qs' = v_qs = sqrt(2/3) V_rated voltageScale (motorModel 1); the other flux rates 0.
        _ if i == N + PSI => vec![VOLTAGE, MOTOR_MODEL, MOTOR + 6],
        _ if i > N + PSI => return vec![],
        // q[k+1]' = q_dot[k+1] = 0 (e' of a mesh in the static start).
        _ if (i - N).is_multiple_of(2) => static_chain(),
        _ => {
            let k = (i - N - 3) / 2;
            let mut d = vec![W_START, N_STAGES, LOAD_TAU];
            d.extend(rows(LOAD, 6).filter(|&v| v != LOAD + 2));
            if k == 0 {
                d.extend(motor);
            }
            for s in 1..=MAX_STAGES {
                let b = stage_base(s);
                if 2 * s >= k {
                    d.extend(rows(b, STAGE_ROWS));
                } else {
                    d.extend([b + 2, b + 3]);
                }
            }
            d.extend(static_chain());
            d
        }
    };
    d.extend([MOTOR_COUPLING, LOAD_COUPLING]);
    d.extend((1..=MAX_SHAFTS).map(shaft_base));
    // Mesh losses have no Model Exchange form either (refused: the variables read 0).
    d.extend((1..=MAX_STAGES).map(|s| mesh_map(s).vr(mv::FRICTION_MODEL)));
    d.sort_unstable();
    d.dedup();
    d
}

/// `<InitialUnknowns>` of the outputs: the conservative default (the step-mode inputs and every
/// parameter) and, for the outputs that read the relative coordinates of the start state, the
/// flange torques of both ends (`motor.tau`, `load.tau`, or `c` and `Zc` in TLM mode), which
/// `startInEquilibrium` ([`super::equilibrium`]) makes them read: the motor's and the load's
/// acceleration, the load angle, every stage's and shaft's outputs, and the load speed with
/// what reads it (the load law, the load flange's `c - Zc w`): a mesh's start rate `delta' =
/// e'(theta) theta'` follows the transmission error at its pinion's angle, which the twists
/// and deflections to its left move. The motor's speed and angle are the start values. The
/// loss powers and friction forces read the start mesh forces too (`loss.energy` starts at 0).
pub(super) fn output_initial_dependencies(v: u32) -> Vec<u32> {
    use vr::*;
    let reads_static = matches!(
        v,
        MOTOR_A | LOAD_PHI | LOAD_W | LOAD_A | LOAD_TAU_LAW | LOAD_TAU_LINE
    ) || (STAGE_OUT..NAT_FREQ).contains(&v)
        || v == LOSS_POWER
        || (STAGE_LOSS..LOSS_END).contains(&v);
    let extra = if reads_static {
        [MOTOR_TAU_IN, LOAD_TAU_IN].concat()
    } else {
        Vec::new()
    };
    crate::models::conservative_initial_dependencies(&TABLE, v, &extra)
}
