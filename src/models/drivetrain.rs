//! `Drivetrain`: the wave-method paper's whole discrete–continuous drive in one FMU. Motor rotor, `n`
//! gear stages (`n` <= 8), `n + 1` shafts between them and the driven machine, in a chain:
//!
//! `motor =shaft[1]= pinion 1 |mesh 1| wheel 1 =shaft[2]= pinion 2 ... wheel n =shaft[n+1]= load`
//!
//! * Motor: the built-in fifth-order dq induction machine on a stiff grid
//!   ([`super::induction_motor::Electrics`], `motorModel = 1`), or none (`motorModel = 2`);
//!   the input `motor.tau` is added to the rotor in both cases.
//! * Stages: every GearStage mesh option, from the same code ([`super::mesh`]): `F =
//!   k(phase) g(x) + damping`, `x = delta - e`, `delta = rb_a phi_a - rb_b phi_b`; pinion
//!   torque `-rb_a F`, wheel torque `+rb_b F` (Margielewicz et al. 2017, eq. 1). A spur
//!   stage may have mesh friction and gear losses (group E, `stage[i].mesh.frictionModel`
//!   1..3, [`super::mesh`]'s `MeshCoupling::transmit` and `drag`): constant efficiency per
//!   power direction, sliding friction along the path of contact, bearing/churning drag;
//!   outputs `stage[i].loss.power`, `stage[i].mesh.friction`, `loss.power` (their sum) and
//!   `loss.energy` (its integral, a state of lossy drives only, [`NL`]). Planetary stages
//!   have none yet (refused).
//!   `loss.power` counts the mesh loss `P_a + P_b` (the power the mesh torques take from
//!   pinion and wheel) and the drag's `-(T_a w_a + T_b w_b)`.
//! * Shafts: `shaftModel = 0` rigid (its ends are one body), `1` massless (`T = c (phi_b -
//!   phi_a) + d (w_b - w_a)`), `2` wave method (the wave-method paper: d'Alembert's solution, the
//!   end torques read the other end's wave `T_d` earlier, [`history`]), with the damper `d`
//!   in parallel. The model with wave shafts is a system with constant delays (the wave-method paper,
//!   eq. 2.4), integrated by the adaptive solver with the waves recorded from its dense
//!   output; steps are bounded by the shortest travel time, events are located as ever.
//! * Load: a load law ([`crate::physics::load_law`], `load.law` 1..4) or none (`0`), plus
//!   the input `load.tau`.
//! * Planetary stages (`stage[i].type = 2`, [`planetary`]): the ring held, sun and carrier
//!   the stage's input and output members in the chain (either way round), `N` equally spaced
//!   single planets whose sun-mesh deflections `delta_sn` are states after the chain's (a
//!   drive with one integrates `NW` states; without, the `N` of before); geometry, phasing
//!   and mesh laws from the code PlanetaryStage uses ([`crate::models::planetary`]).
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
use super::port::Port;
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
/// Most planets in all the planetary stages of a drive.
pub const MAX_DT_PLANETS: usize = 8;
/// Most meshes: one per stage, and the other meshes of the planetary stages' planets.
const MAX_MESHES: usize = MAX_STAGES + 2 * MAX_DT_PLANETS;
/// State size of a drive with planetary stages: the chain's `N`, then each planet's
/// `delta_sn` and its rate (a drive without keeps the `N` states, and the solver's error
/// norm over them, of before).
const NW: usize = N + 2 * MAX_DT_PLANETS;
/// First planet state.
const PL_STATE: usize = N;
type Wide = SVector<f64, NW>;
/// State size of a drive without planetary stages with mesh losses (some stage's
/// `mesh.frictionModel` > 0) whose chain uses all its `N` states (8 stages, no rigid shaft,
/// the built-in motor): the chain's `N`, then `loss.energy` \[J\] at [`LOSS_STATE`].
///
/// `loss.energy' = loss.power` is integrated in the first state the chain leaves unused
/// (identically 0 without losses: "Unused states stay 0", off in the error norm) when it has
/// one ([`Train::loss_state`], [`Integ::Chain`]), so that a drive whose losses vanish (drag
/// coefficients 0) runs bit for bit as without them; only a full chain takes this `NL`-state
/// system ([`Integ::Lossy`]). A drive without losses keeps the `N` states, tolerances and
/// error norm of before. A drive with planetary stages keeps its `NW` states and integrates
/// `loss.energy` in a free chain state or after its planets' states, so a drive is either
/// wide or lossy, never both (in the padded [`Wide`] vectors of [`Integ::state_at`] the loss
/// energy of `NL` sits where a planetary drive's first planet state would, which no lossy
/// drive reads).
const NL: usize = N + 1;
/// The `loss.energy` state of the `NL`-state system.
const LOSS_STATE: usize = N;
/// [`Train::loss_state`] of a drive without losses.
const NO_LOSS_STATE: usize = usize::MAX;
type Lossy = SVector<f64, NL>;

mod build;
mod equilibrium;
mod exchange;
mod me_dependencies;
mod modes;
mod outputs;
mod planetary;
mod seed000;
mod system;
mod variables;
use crate::models::planetary_stage::MAX_PLANETS;
use build::{tolerances, train_from_params, Settings};
use modes::natural_frequencies;
use planetary::{PlanetLosses, PlanetStage};
use system::*;
pub use variables::*;

/// Output block of the communication point.
const N_OUT: usize = (vr::NAT_FREQ - vr::MOTOR_PHI) as usize;
/// The planetary stages' output block, cached after the first.
const N_PL_OUT: usize = (vr::MESH_E - vr::PL_OUT) as usize;
/// The loss outputs, cached after the planetary ones.
const N_LOSS_OUT: usize = (vr::LOSS_END - vr::LOSS_POWER) as usize;

/// The solver: on the chain's `N` states, on `NW` with planetary stages, or on `NL` with
/// mesh losses.
// Not boxed: one per model, and the hot loops reach the integrator without an indirection.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(super) enum Integ {
    Chain(Integrator<N, TrainMode>),
    Wide(Integrator<NW, TrainMode>),
    Lossy(Integrator<NL, TrainMode>),
}

/// `$body` with `$it` the integrator, whichever its size.
macro_rules! with_integ {
    ($e:expr, $it:ident => $body:expr) => {
        match $e {
            Integ::Chain($it) => $body,
            Integ::Wide($it) => $body,
            Integ::Lossy($it) => $body,
        }
    };
}
pub(super) use with_integ;

impl Integ {
    /// State (padded to `NW`) and mode at `t`.
    pub(super) fn state_at(&self, t: f64) -> (Wide, TrainMode) {
        with_integ!(self, it => {
            let (y, m) = it.state_at(t);
            let mut w = Wide::zeros();
            w.as_mut_slice()[..y.len()].copy_from_slice(y.as_slice());
            (w, m)
        })
    }
    /// The current state (padded).
    pub(super) fn y(&self) -> Wide {
        with_integ!(self, it => {
            let mut w = Wide::zeros();
            w.as_mut_slice()[..it.y.len()].copy_from_slice(it.y.as_slice());
            w
        })
    }
    pub(super) fn mode(&self) -> TrainMode {
        with_integ!(self, it => it.mode)
    }
    pub(super) fn stats(&self) -> crate::integrator::Stats {
        with_integ!(self, it => it.stats)
    }
    pub(super) fn max_step(&self) -> f64 {
        with_integ!(self, it => it.max_step)
    }
    /// The chain's integrator (tests of drives without planetary stages).
    #[cfg(test)]
    pub(super) fn chain(&self) -> &Integrator<N, TrainMode> {
        match self {
            Integ::Chain(it) => it,
            _ => panic!("a drive with planetary stages or losses"),
        }
    }
    #[cfg(test)]
    pub(super) fn chain_mut(&mut self) -> &mut Integrator<N, TrainMode> {
        match self {
            Integ::Chain(it) => it,
            _ => panic!("a drive with planetary stages or losses"),
        }
    }
}

/// The Drivetrain FMU model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drivetrain {
    sys: Train,
    integ: Integ,
    t: f64,
    out: Vec<f64>,
    freqs: [f64; N_FREQ],
    /// The modal analysis for `logEvents`.
    #[serde(skip)]
    modal_report: String,
    mode_before: TrainMode,
}

fn check_inputs(inputs: &[InputSignal], t: f64) -> Result<(), ModelError> {
    params::finite_inputs(&TABLE, inputs)?;
    super::induction_motor::check_supply(
        (inputs[2].at(t), TABLE[vr::VOLTAGE as usize].name),
        (inputs[3].at(t), TABLE[vr::FREQUENCY as usize].name),
    )
}

impl Model for Drivetrain {
    const NAME: &'static str = "Drivetrain";
    const GUID: &'static str = "{7d4e2b19-6a3c-4f8e-9b1d-2c5a8e0f3b05}";
    const DESCRIPTION: &'static str =
        "Monolithic drive train: dq induction motor, n spur or planetary gear stages with the GearStage mesh, rigid, massless or wave-method shafts, driven machine";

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
        let (
            mut sys,
            Settings {
                w0,
                rtol,
                max_step,
                start_eq,
            },
        ) = train_from_params(values, strings, resources, inputs, t0)?;
        let mut y = Wide::zeros();
        y[1] = w0;
        // Relative coordinates start at 0 with 0 rates (the kinematic start speeds), or in the
        // quasi-static state.
        let mut static_report = String::new();
        if start_eq {
            let s = sys.static_start(t0, w0)?;
            y = s.y;
            static_report = equilibrium::report(&s);
        }
        let (ts, var) = sys.time_scale(t0, &y);
        if ts < super::mesh::MIN_TIME_SCALE {
            return Err(ModelError::var(
                var,
                format!("makes the fastest time scale of the drive {ts:e} s, below {:e} s: no solver can follow it", super::mesh::MIN_TIME_SCALE),
            ));
        }
        let mode = sys.consistent_mode(None, t0, &y);
        let integ = if sys.loss_state == LOSS_STATE && sys.planetary.is_empty() {
            // The chain's tolerances, and loss.energy's ([`tolerances`]).
            let (rel, nominal) = tolerances::<NL>(&sys, rtol, w0);
            let y = Lossy::from_fn(|i, _| if i < N { y[i] } else { 0.0 });
            let mut it = Integrator::new(&sys, t0, y, mode, rel, nominal * rtol, max_step);
            it.method = Method::Dopri5;
            Integ::Lossy(it)
        } else if sys.planetary.is_empty() {
            let (rel, nominal) = tolerances::<N>(&sys, rtol, w0);
            let y = State::from_column_slice(&y.as_slice()[..N]);
            let mut it = Integrator::new(&sys, t0, y, mode, rel, nominal * rtol, max_step);
            it.method = Method::Dopri5;
            Integ::Chain(it)
        } else {
            let (rel, nominal) = tolerances::<NW>(&sys, rtol, w0);
            let mut it = Integrator::new(&sys, t0, y, mode, rel, nominal * rtol, max_step);
            it.method = Method::Dopri5;
            Integ::Wide(it)
        };
        let (freqs, mut modal_report) = natural_frequencies(&sys)?;
        modal_report.push_str(&static_report);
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
        let t_fast = self.sys.time_scale(self.t, &self.integ.y()).0;
        let (meshes, blocks) = (&mut self.sys.meshes, &self.sys.blocks);
        for (i, m) in meshes.iter_mut().enumerate() {
            m.prepare_step(self.t, t + h, &|r| planetary::block_name(blocks, i, r))?;
        }
        let (sys, now) = (&mut self.sys, self.t);
        let end = with_integ!(&mut self.integ, it => {
            step_integrated(sys, it, inputs, now, t + h, t_fast, "maxStep")?
        });
        self.t = end.reached(t + h);
        let mut out = std::mem::take(&mut self.out);
        self.fill_outputs(inputs, &mut out);
        self.out = out;
        Ok(end)
    }

    fn restored(self, fresh: Self, inputs: &[InputSignal]) -> Result<Self, ModelError> {
        let bad = |what: &str| ModelError::msg(format!("FMU state refused: {what}"));
        let lines = self.sys.lines.replace(Vec::new());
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
        let mut sys = Train {
            inputs: self.sys.inputs,
            meshes,
            lines: RefCell::new(lines),
            ..fresh.sys
        };
        sys.resume_from(&self.sys, self.t);
        let integ = match (self.integ, &fresh.integ) {
            (Integ::Chain(it), Integ::Chain(f)) => Integ::Chain(
                it.restored(f, |m: &TrainMode, t: f64, y: &State| {
                    sys.mode_is_valid(m, t, y)
                })
                .map_err(|e| bad(&e))?,
            ),
            (Integ::Wide(it), Integ::Wide(f)) => Integ::Wide(
                it.restored(f, |m: &TrainMode, t: f64, y: &Wide| {
                    sys.mode_is_valid(m, t, y)
                })
                .map_err(|e| bad(&e))?,
            ),
            (Integ::Lossy(it), Integ::Lossy(f)) => Integ::Lossy(
                it.restored(f, |m: &TrainMode, t: f64, y: &Lossy| {
                    sys.mode_is_valid(m, t, y)
                })
                .map_err(|e| bad(&e))?,
            ),
            _ => {
                return Err(bad(
                    "planetary stages or mesh losses (stage[i].mesh.frictionModel) do not fit the parameters",
                ))
            }
        };
        let integ_t = with_integ!(&integ, it => it.t);
        check_restored(&sys.inputs, self.t, integ_t)?;
        let history_ok = sys.lines.borrow().iter().all(|l| {
            let newest = l.time(l.last);
            newest <= integ_t + l.dt && newest >= integ_t - l.td - 2.0 * l.dt || l.last == 0
        });
        if !history_ok {
            return Err(bad("wave-shaft history does not reach the solver time"));
        }
        if !sys.mode_is_valid(&self.mode_before, self.t, &integ.state_at(self.t).0) {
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

    fn set_stop(&mut self, stop: crate::integrator::Stop) {
        with_integ!(&mut self.integ, it => it.stop = stop);
    }

    fn inputs_set(&mut self, slot: usize) {
        if self.sys.input_set(slot) {
            let (held, mut out) = (self.sys.inputs, std::mem::take(&mut self.out));
            self.fill_outputs(&held, &mut out);
            self.out = out;
        }
    }

    fn output(&self, v: u32, inputs: &[InputSignal]) -> f64 {
        if (vr::NAT_FREQ..vr::NAT_FREQ + N_FREQ as u32).contains(&v) {
            return self.freqs[(v - vr::NAT_FREQ) as usize];
        }
        if v == vr::MOTOR_TAU_LINE || v == vr::LOAD_TAU_LINE {
            return self.tau_line(v == vr::LOAD_TAU_LINE, inputs);
        }
        let i = if v >= vr::LOSS_POWER {
            N_OUT + N_PL_OUT + (v - vr::LOSS_POWER) as usize
        } else if v >= vr::PL_OUT {
            N_OUT + (v - vr::PL_OUT) as usize
        } else {
            (v - vr::MOTOR_PHI) as usize
        };
        if InputSignal::all_same(&inputs[..N_INPUTS], &self.sys.inputs) {
            self.out[i]
        } else {
            self.outputs(inputs)[i]
        }
    }

    /// Without the static start: the restored state has its own.
    fn restore_parameters(values: &mut [f64]) {
        values[vr::START_EQ as usize] = 0.0;
    }

    fn me_states() -> &'static [crate::models::exchange::StateVar] {
        &exchange::STATES
    }

    fn me_indicator_count() -> usize {
        exchange::INDICATORS
    }

    /// From the equations, over every configuration ([`me_dependencies::derivative_dependencies`]).
    fn me_derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
        me_dependencies::derivative_dependencies(i)
    }

    /// From the start state ([`me_dependencies::initial_dependencies`]).
    fn me_initial_dependencies(i: usize) -> Vec<u32> {
        me_dependencies::initial_dependencies(i)
    }

    /// The conservative default with the flange torques for the outputs that the static start
    /// makes read them ([`me_dependencies::output_initial_dependencies`]).
    fn initial_dependencies(v: u32) -> Vec<u32> {
        me_dependencies::output_initial_dependencies(v)
    }

    fn exchange(&self) -> Option<&dyn crate::models::exchange::Exchange> {
        Some(self)
    }

    fn exchange_mut(&mut self) -> Option<&mut dyn crate::models::exchange::Exchange> {
        Some(self)
    }

    fn step_limit(&self) -> Option<(f64, &'static str)> {
        Some((self.integ.max_step(), "maxStep"))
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
mod equilibrium_tests;
#[cfg(test)]
mod friction_tests;
#[cfg(test)]
mod planetary_friction_tests;
#[cfg(test)]
mod planetary_tests;
#[cfg(test)]
mod tests;
