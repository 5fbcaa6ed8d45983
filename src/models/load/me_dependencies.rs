//! Load's Model Exchange structure: `<Derivatives>` and the `<InitialUnknowns>` of the state
//! and derivative variables, from `J w' = flange.tau + M(t, w) + tau_ext` (states `[phi, w]`).
//! TLM coupling (`c - Zc w` instead of `flange.tau`) has no Model Exchange form: the state and
//! derivative variables read 0 then (in either interface and mode), so no TLM input appears,
//! and in initialization mode every variable that is not 0 by itself reads the coupling.
use super::vr;

/// `<Derivatives>`: the states and inputs the derivative of state `i` reads.
pub(super) fn derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
    match i {
        // der(phi) = w.
        0 => (vec![1], vec![]),
        // der(w) = (flange.tau + M(t, w) + tau_ext)/J; M reads w with the fan law (law 3).
        1 => (vec![1], vec![vr::TAU, vr::TAU_EXT]),
        _ => unreachable!("Load has 2 states, not {i}"),
    }
}

/// `<InitialUnknowns>` of `state.phi`, `state.w` (`i` = 0, 1) and their derivatives (2, 3):
/// the start state `[phi_start, w_start]` and `J w' = flange.tau + M(0, w_start) + tau_ext`
/// (the model starts at local time 0, where the ramp is 0: `t_ramp` is not read), and
/// `flange.coupling` (0 with TLM coupling).
pub(super) fn initial_dependencies(i: usize) -> Vec<u32> {
    use vr::*;
    let mut d = match i {
        0 => vec![PHI_START],
        1 | 2 => vec![W_START],
        3 => vec![TAU, TAU_EXT, LAW, TAU0, C_FAN, TABLE_FILE, J, W_START],
        _ => unreachable!("Load has 4 state and derivative variables, not {i}"),
    };
    d.push(COUPLING);
    d.sort_unstable();
    d
}

/// `<Outputs>`, the states an output reads directly: the angle and speed are the states; the
/// acceleration and the load torque read the speed (the fan law `-c w|w|`); `flange.tau_line`
/// is the torque input (TLM has no Model Exchange form).
pub(super) fn output_state_dependencies(v: u32) -> Vec<usize> {
    match v {
        vr::PHI => vec![0],
        vr::W | vr::A | vr::TAU_LOAD => vec![1],
        _ => vec![],
    }
}
