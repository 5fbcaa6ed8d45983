//! Shaft's Model Exchange structure: `<Derivatives>` and the `<InitialUnknowns>` of the state
//! and derivative variables. Model Exchange admits the massless torque-coupled shaft only,
//! whose states are its energy accounts ([`super::exchange`]): `E_input' = T (w_b - w_a)`,
//! `E_dissipated' = d (w_b - w_a)^2`, `T = c (phi_b - phi_a) + d (w_b - w_a)`, functions of
//! the inputs alone. The wave shaft and the TLM shaft have no Model Exchange form: their state
//! and derivative variables read 0 (in either interface and mode), so in initialization mode
//! the derivatives read `shaftModel` and `coupling` too.
use super::vr;

/// `<Derivatives>`: the states and inputs the derivative of state `i` reads.
pub(super) fn derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
    match i {
        // E_input' = (c (phi_b - phi_a) + d (w_b - w_a)) (w_b - w_a).
        0 => (vec![], vec![vr::PHI_A, vr::W_A, vr::PHI_B, vr::W_B]),
        // E_dissipated' = d (w_b - w_a)^2 (0 with d = 0, the default).
        1 => (vec![], vec![vr::W_A, vr::W_B]),
        _ => unreachable!("Shaft has 2 states, not {i}"),
    }
}

/// `<InitialUnknowns>` of `state.E_input`, `state.E_dissipated` (`i` = 0, 1: 0 at the start)
/// and their derivatives (2, 3) at the start inputs, as in [`derivative_dependencies`] with
/// the parameters `c` and `d`, and `shaftModel` and `coupling` (0 unless massless and torque
/// coupled).
pub(super) fn initial_dependencies(i: usize) -> Vec<u32> {
    use vr::*;
    match i {
        0 | 1 => vec![],
        2 => vec![PHI_A, W_A, PHI_B, W_B, MODEL, C, D, COUPLING],
        3 => vec![W_A, W_B, MODEL, D, COUPLING],
        _ => unreachable!("Shaft has 4 state and derivative variables, not {i}"),
    }
}

/// `<Outputs>`, the states an output reads directly: only the energy accounts are states
/// (`energy.input`, `energy.dissipated`); the torques, twist and stored energy of the massless
/// shaft are functions of the end inputs.
pub(super) fn output_state_dependencies(v: u32) -> Vec<usize> {
    match v {
        vr::E_INPUT => vec![0],
        vr::E_DISSIPATED => vec![1],
        _ => vec![],
    }
}
