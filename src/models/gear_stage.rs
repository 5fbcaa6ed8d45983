//! `GearStage`: one spur-gear stage with backlash, time-varying mesh stiffness, static
//! transmission error and mesh damping (Stanescu et al.; Korka and Mituletu 2014; Margielewicz et al. 2017; the combined-damping paper).
//!
//! Bodies: pinion `a` (`J_a`, base radius `rb_a`, `z_a` teeth) and wheel `b` (`J_b`, `rb_b`,
//! `z_b`), coupled along the line of action:
//! * `delta = rb_a*phi_a - rb_b*phi_b` \[m\], `x = delta - e`;
//! * `F = k(phase)*g(x) + damping` ([`crate::physics::mesh_force`]);
//! * `J_a*phi_a'' = tau_a - rb_a*F`, `J_b*phi_b'' = tau_b + rb_b*F` (Margielewicz et al. 2017, eq. 1).
//!
//! States: `[phi_a, w_a, delta, delta', E_in, E_diss, E_exc]`. The relative coordinates are
//! integrated directly so `mesh.delta` stays accurate when the angles grow; `phi_b` and `w_b`
//! follow from `phi_b = (rb_a*phi_a - delta)/rb_b`, `w_b = (rb_a*w_a - delta')/rb_b`.
//!
//! Bearing flexibility (`bearings.flexible`, the 3-DOF model of Korka and Mituletu 2014,
//! [`crate::physics::bearings`]): pinion and wheel centres move along the line of action by
//! `y1`, `y2` on bearings `(c, d, m)`; the mesh sees `x = delta + y1 - y2 - e` (the dynamic
//! transmission error of Korka and Mituletu 2014 eq. 17), `m1 y1'' = -F - c1 y1 - d1 y1'`,
//! `m2 y2'' = F - c2 y2 - d2 y2'`. That model is a second system with the states
//! `[..., y1, y1', y2, y2']` (11), chosen at initialization: with rigid bearings (the
//! default) the model, its 7 states, tolerances and error norm are exactly the previous ones.
//! With bearings, `stored` adds `m_i y_i'^2/2 + c_i y_i^2/2` and `dissipated'` adds
//! `d_i y_i'^2`.
//!
//! Energy bookkeeping \[J\] (exact, so `input + excitation - dissipated - stored = 0`):
//! * `stored = J_a w_a^2/2 + J_b w_b^2/2 + k g^2/2`;
//! * `input' = tau_a w_a + tau_b w_b` (work of the flange torques);
//! * `dissipated' = (F - k g) x'` (damping and `noPulling` clamping, always >= 0);
//! * `excitation' = -F e' + (dk/dt) g^2/2`, plus `(k+ - k-) g^2/2` at a stiffness jump: the
//!   work the transmission error and the stiffness variation do on the mesh (0 for constant
//!   stiffness and no transmission error).
use super::mesh::{Kin, MeshCoupling, MeshForce, MeshParams, Mode, VrMap};
pub use super::mesh::{MAX_TEETH, MAX_TE_ORDER, MIN_TIME_SCALE};
use super::port::Port;
use super::{
    check_restored, params, step_integrated, table, Driven, InputSignal, Kind, Model, ModelError,
    StepEnd, Variable,
};
use crate::integrator::{Integrator, Method, System, MAX_INDICATORS};
use crate::physics::bearings::Bearing;
use crate::physics::{reduced_mass, static_mesh_force};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// `$e` with `$s` bound to the [`Stage`] inside a [`GearStage`], whichever it is.
macro_rules! each {
    ($m:expr, $s:ident => $e:expr) => {
        match $m {
            GearStage::Rigid($s) => $e,
            GearStage::Bearings($s) => $e,
            GearStage::Lossy($s) => $e,
            GearStage::LossyBearings($s) => $e,
        }
    };
}

mod build;
mod exchange;
mod me_dependencies;
mod stage;
mod system;
mod variables;
pub use stage::*;
use system::*;
pub use variables::*;

/// Number of outputs (vr 2..=19).
const N_OUT: usize = (vr::RHS_EVALS - vr::PHI_A + 1) as usize;

fn param(values: &[f64], v: u32) -> f64 {
    values[v as usize]
}

fn name(v: u32) -> &'static str {
    TABLE[v as usize].name
}

fn positive(values: &[f64], v: u32) -> Result<f64, ModelError> {
    params::positive(&TABLE, values, v)
}

impl Model for GearStage {
    const NAME: &'static str = "GearStage";
    const GUID: &'static str = "{5b0e3c2a-9f1d-4c6e-8a7b-3d2f1e0c9a01}";
    const DESCRIPTION: &'static str =
        "Spur-gear stage: backlash, time-varying mesh stiffness, transmission error, mesh damping, friction and gear losses";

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
        let (mut sys, start) = build::mesh_system(values, strings, resources, inputs)?;
        let (y, y_bearings) = build::start_state(&mut sys, values, &start, t0)?;
        let (rtol, max_step) = (start.rtol, start.max_step);
        let (nominal, rel, scales) = build::tolerances(&sys, start.w0, rtol);
        let build::Scales {
            f_s0,
            l,
            k_ref,
            w_n,
        } = scales;
        if sys.mesh.palmgren {
            sys.g_sep = l * rtol.sqrt();
        }
        let m = param(values, vr::SOLVER_METHOD);
        let method = if m == 1.0 {
            Method::Dopri5
        } else if m == 2.0 {
            Method::Dop853
        } else {
            return Err(ModelError::var(
                "solver.method",
                format!("must be 1 (DOPRI5) or 2 (DOP853), got {m}"),
            ));
        };
        let lossy = sys.mesh.has_losses();
        macro_rules! s {
            ($sys:expr, $y:expr, $rel:expr, $atol:expr) => {
                Settings {
                    sys: $sys,
                    t0,
                    y: $y,
                    rel: $rel,
                    atol: $atol,
                    max_step,
                    method,
                }
            };
        }
        let Some([ba, bb]) = sys.bearings else {
            let atol = nominal * rtol;
            return Ok(if lossy {
                GearStage::Lossy(s!(sys, y, rel, atol).lossy(inputs))
            } else {
                GearStage::Rigid(s!(sys, y, rel, atol).stage(inputs))
            });
        };
        // Flexible bearings: the bearing displacements absolute, with the length scale of
        // their static deflection, and their rates at the bearing frequency.
        let extend = |v: &State, tail: [f64; 4]| {
            let mut e = St::<NB>::zeros();
            e.fixed_rows_mut::<N>(0).copy_from(v);
            e.fixed_rows_mut::<4>(N)
                .copy_from(&SVector::<f64, 4>::from(tail));
            e
        };
        let l_a = l.max(f_s0.abs() / ba.c);
        let l_b = l.max(f_s0.abs() / bb.c);
        let w_a = ((ba.c + k_ref) / ba.m).sqrt().max(w_n);
        let w_b = ((bb.c + k_ref) / bb.m).sqrt().max(w_n);
        let yb = extend(&y, [y_bearings[0], 0.0, y_bearings[1], 0.0]);
        let nominal = extend(&nominal, [l_a, l_a * w_a, l_b, l_b * w_b]);
        let rel = extend(&rel, [0.0; 4]);
        let atol = nominal * rtol;
        Ok(if lossy {
            GearStage::LossyBearings(s!(sys, yb, rel, atol).lossy(inputs))
        } else {
            GearStage::Bearings(s!(sys, yb, rel, atol).stage(inputs))
        })
    }

    fn do_step(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<StepEnd, ModelError> {
        each!(self, s => s.do_step(inputs, t, h))
    }

    fn set_stop(&mut self, stop: crate::integrator::Stop) {
        each!(self, s => s.integ.stop = stop)
    }

    fn inputs_set(&mut self, slot: usize) {
        each!(self, s => s.inputs_set(slot))
    }

    fn restored(self, fresh: Self, inputs: &[InputSignal]) -> Result<Self, ModelError> {
        match (self, fresh) {
            (GearStage::Rigid(a), GearStage::Rigid(b)) => {
                Ok(GearStage::Rigid(a.restored(b, inputs)?))
            }
            (GearStage::Bearings(a), GearStage::Bearings(b)) => {
                Ok(GearStage::Bearings(a.restored(b, inputs)?))
            }
            (GearStage::Lossy(a), GearStage::Lossy(b)) => {
                Ok(GearStage::Lossy(a.restored(b, inputs)?))
            }
            (GearStage::LossyBearings(a), GearStage::LossyBearings(b)) => {
                Ok(GearStage::LossyBearings(a.restored(b, inputs)?))
            }
            _ => Err(ModelError::msg(
                "FMU state refused: it is of another model (bearings.flexible or mesh.frictionModel differ)",
            )),
        }
    }

    fn output(&self, v: u32, inputs: &[InputSignal]) -> f64 {
        each!(self, s => s.output(v, inputs))
    }

    fn step_limit(&self) -> Option<(f64, &'static str)> {
        Some((each!(self, s => s.integ.max_step), "maxStep"))
    }

    /// `w_ref` (the only tunable parameter): from the current time on the excitation angle
    /// advances at the new speed, `theta(t) = theta(t_c) + w_ref*(t - t_c)`, so the mesh phase
    /// and the transmission error are continuous (their rates jump). The solver restarts at
    /// `t_c`. Refused if the new speed makes the model faster than [`MIN_TIME_SCALE`].
    fn set_tunable(&mut self, v: u32, value: f64) -> Result<(), ModelError> {
        each!(self, s => s.set_tunable(v, value))
    }

    fn event_report(&self) -> Option<String> {
        each!(self, s => s.event_report())
    }

    fn initial_dependencies(v: u32) -> Vec<u32> {
        initial_dependencies(v)
    }

    fn output_derivative(&self, v: u32, order: i32, inputs: &[InputSignal]) -> Option<f64> {
        each!(self, s => s.output_derivative(v, order, inputs))
    }

    fn me_states() -> &'static [crate::models::exchange::StateVar] {
        &exchange::STATES
    }

    fn me_indicator_count() -> usize {
        super::mesh::ME_INDICATORS
    }

    /// From the equations ([`me_dependencies::derivative_dependencies`]).
    fn me_derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
        me_dependencies::derivative_dependencies(i)
    }

    /// From the start state ([`me_dependencies::initial_dependencies_me`]).
    fn me_initial_dependencies(i: usize) -> Vec<u32> {
        me_dependencies::initial_dependencies_me(i)
    }

    fn exchange(&self) -> Option<&dyn crate::models::exchange::Exchange> {
        Some(each!(self, s => s as &dyn crate::models::exchange::Exchange))
    }

    fn exchange_mut(&mut self) -> Option<&mut dyn crate::models::exchange::Exchange> {
        Some(each!(self, s => s as &mut dyn crate::models::exchange::Exchange))
    }
}

/// `v` with one more state, the last, set to `last` (`loss.energy` and its tolerances).
fn with_loss<const K: usize, const L: usize>(v: &St<K>, last: f64) -> St<L> {
    St::<L>::from_fn(|i, _| if i < K { v[i] } else { last })
}

/// The start of a `K`-state stage: system, start state and solver settings.
struct Settings<const K: usize> {
    sys: Mesh,
    t0: f64,
    y: St<K>,
    rel: St<K>,
    atol: St<K>,
    max_step: f64,
    method: Method,
}

impl<const K: usize> Settings<K> {
    /// The stage started in the consistent mode of its start state.
    fn stage(self, inputs: &[InputSignal]) -> Stage<K>
    where
        Mesh: System<K, Mode = Mode>,
    {
        let mode = self.sys.consistent_mode(None, self.t0, &self.y);
        let mut integ = Integrator::new(
            &self.sys,
            self.t0,
            self.y,
            mode,
            self.rel,
            self.atol,
            self.max_step,
        );
        integ.method = self.method;
        Stage::new(self.sys, integ, self.t0, inputs)
    }

    /// The stage with mesh losses: `loss.energy` appended as its last state (from 0, with the
    /// tolerances of `energy.dissipated`).
    fn lossy<const L: usize>(self, inputs: &[InputSignal]) -> Stage<L>
    where
        Mesh: System<L, Mode = Mode>,
    {
        Settings {
            sys: self.sys,
            t0: self.t0,
            y: with_loss(&self.y, 0.0),
            rel: with_loss(&self.rel, self.rel[E_DISS]),
            atol: with_loss(&self.atol, self.atol[E_DISS]),
            max_step: self.max_step,
            method: self.method,
        }
        .stage(inputs)
    }
}

#[cfg(test)]
impl GearStage {
    /// The rigid-bearing stage (tests of its internals).
    fn rigid(&self) -> &Stage<N> {
        match self {
            GearStage::Rigid(s) => s,
            _ => panic!("rigid-bearing model expected"),
        }
    }
    fn rigid_mut(&mut self) -> &mut Stage<N> {
        match self {
            GearStage::Rigid(s) => s,
            _ => panic!("rigid-bearing model expected"),
        }
    }
}

#[cfg(test)]
mod analysis_tests;
#[cfg(test)]
mod bearing_tests;
#[cfg(test)]
mod friction_tests;
#[cfg(test)]
mod mesh_physics_tests;
#[cfg(test)]
pub(crate) mod tests;
