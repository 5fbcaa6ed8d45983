//! InductionMotor's Model Exchange structure: `<Derivatives>` and the `<InitialUnknowns>` of
//! the state and derivative variables, from the dq model of
//! [`crate::physics::induction_machine`] (states `[psi_qs, psi_ds, psi_qr, psi_dr, w, phi]`).
//!
//! The currents are linear in the fluxes, `i_qs, i_qr` in `(psi_qs, psi_qr)` and `i_ds, i_dr` in
//! `(psi_ds, psi_dr)`; `v_qs = sqrt(2/3) V_rated voltageScale`, `w_e = 2 pi f_rated
//! frequencyScale`, `w_r = p w`. TLM coupling (`c - Zc w` instead of `flange.tau`) has no Model
//! Exchange form: the state and derivative variables read 0 then (in either interface and
//! mode), so no TLM input appears, and in initialization mode every variable that is not 0 by
//! itself reads the coupling.
use super::vr;

const QS: usize = 0;
const DS: usize = 1;
const QR: usize = 2;
const DR: usize = 3;
const W: usize = 4;
const PHI: usize = 5;

/// `<Derivatives>`: the states and inputs the derivative of state `i` reads.
pub(super) fn derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
    use vr::{FREQUENCY_SCALE as FS, TAU, VOLTAGE_SCALE as VS};
    match i {
        // psi_qs' = v_qs - w_e psi_ds - R_s i_qs(psi_qs, psi_qr).
        QS => (vec![QS, DS, QR], vec![VS, FS]),
        // psi_ds' = w_e psi_qs - R_s i_ds(psi_ds, psi_dr).
        DS => (vec![QS, DS, DR], vec![FS]),
        // psi_qr' = -(w_e - p w) psi_dr - R_r i_qr(psi_qs, psi_qr).
        QR => (vec![QS, QR, DR, W], vec![FS]),
        // psi_dr' = (w_e - p w) psi_qr - R_r i_dr(psi_ds, psi_dr).
        DR => (vec![DS, QR, DR, W], vec![FS]),
        // w' = (T_e + flange.tau)/J, T_e = 3/2 p (psi_ds i_qs - psi_qs i_ds).
        W => (vec![QS, DS, QR, DR], vec![TAU]),
        // phi' = w.
        PHI => (vec![W], vec![]),
        _ => unreachable!("InductionMotor has 6 states, not {i}"),
    }
}

/// `<InitialUnknowns>` of `state.*` (`i < 6`) and `der(state.*)` (`6 <= i < 12`): the machine
/// is switched on with zero fluxes at `[w_start, phi_start]`, so at the start the currents and
/// the air-gap torque are 0, `psi_qs' = v_qs` and the other flux rates are 0, `J w' =
/// flange.tau`, `phi' = w_start`; and `flange.coupling` (0 with TLM coupling).
pub(super) fn initial_dependencies(i: usize) -> Vec<u32> {
    let d = match i {
        QS | DS | QR | DR => return vec![],
        W => vec![vr::W_START],
        PHI => vec![vr::PHI_START],
        6 => vec![vr::VOLTAGE_SCALE, vr::V_RATED],
        7..=9 => return vec![],
        10 => vec![vr::TAU, vr::J],
        11 => vec![vr::W_START],
        _ => unreachable!("InductionMotor has 12 state and derivative variables, not {i}"),
    };
    let mut d = [&d[..], &[vr::COUPLING]].concat();
    d.sort_unstable();
    d
}

/// `<Outputs>`, the states an output reads directly: the angle and speed are states; the
/// air-gap torque, the stator current and so the acceleration are functions of the four flux
/// linkages (the currents follow from the fluxes by the inductance matrix); the slip reads the
/// speed; `flange.tau_line` is the torque input (TLM has no Model Exchange form).
pub(super) fn output_state_dependencies(v: u32) -> Vec<usize> {
    match v {
        vr::PHI => vec![5],
        vr::W | vr::SLIP => vec![4],
        vr::A | vr::TAU_EL | vr::I_S => vec![0, 1, 2, 3],
        _ => vec![],
    }
}
