//! The gear mesh, shared by every model that has one (GearStage, Drivetrain): the mesh
//! coupling law between a pinion `a` and a wheel `b`, its discrete modes and events, and its
//! parameters. The models own the bodies; this module only sees the mesh kinematics.
//!
//! * `delta = rb_a*phi_a - rb_b*phi_b` \[m\], `x = delta - e` (`e` the static transmission
//!   error, Stanescu et al.; Korka and Mituletu 2014; Margielewicz et al. 2017);
//! * `F = k(phase)*g(x) + damping` ([`crate::physics::mesh_force`]), `g` the dead zone of half
//!   gap `b = backlash/2` (Margielewicz et al. 2017, eq. 3);
//! * mesh phase `z_a*theta + phase0`, `theta = phi_a` (angle-driven) or the integrated
//!   `w_ref` (time-driven), read by the stiffness and the transmission error.
//!
//! Parameters: every mesh parameter row is declared once, by the macros of [`rows`]
//! (`mesh_rows_a!`, `mesh_rows_b!`), which each model expands with its own name prefix
//! (`""` in GearStage, `"stage[i]."` in Drivetrain). Row `m` of the mesh block is addressed by
//! [`mv`]; a model tells [`MeshParams`] where its groups start ([`VrMap`]), and
//! [`MeshCoupling::from_params`] validates and builds the mesh from the values, naming the
//! model's variable in every error. A new mesh option is a row in a macro, an `mv` constant
//! and its parsing here: every model with a mesh gets it.
//!
//! Group D (`mesh_rows_d!`, `mv` 66..97, issue 8) holds the damping laws
//! ([`crate::physics::damping`]), the Hertzian stiffness ([`crate::physics::hertz`]) and the
//! time-varying backlash ([`crate::physics::varying_backlash`]). A model whose mesh has a
//! random backlash part (`backlash.intensity > 0`) must, besides the calls every model makes:
//! call [`MeshCoupling::start`] once at initialization (grid origin and start angle), call
//! [`MeshCoupling::prepare_step`] before each integration over `[now, target]` (draws the
//! noise samples), bound its solver steps by [`MeshCoupling::noise_step_bound`] (steps end on
//! the noise grid) and add [`MeshForce::p_backlash`] to its excitation power.
use super::{files, params, ModelError, Variable};
use crate::integrator::MAX_INDICATORS;
use crate::physics::backlash::{dead_zone, Contact};
use crate::physics::damping::{
    restitution_factor, DampingLaw, DeflectionLaw, Polynomial, Restitution,
};
use crate::physics::filtered_noise::{NoiseFilter, NoisePath, MAX_SAMPLES};
use crate::physics::harmonics::Harmonics;
use crate::physics::hertz::Hertz;
use crate::physics::iso6336::{mesh_stiffness, GearPair, MeshStiffness};
use crate::physics::mesh_force::{classify_regime, regime_indicators, MeshDamping, Regime};
use crate::physics::static_mesh_force;
use crate::physics::stiffness::{Stiffness, N_HARMONICS};
use crate::physics::transmission_error::{TransmissionError, N_TE};
use crate::physics::varying_backlash::{BacklashVariation, N_BACKLASH_HARMONICS};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

mod build;
mod exchange;
mod losses;
pub use exchange::ME_INDICATORS;
pub use losses::{DragTorques, Losses, MeshLosses, Transmit};
#[macro_use]
pub mod rows;

use build::{build_damping, build_stiffness, build_variation};

/// Indicator samples per period of the fastest transmission-error term.
const TE_SAMPLES_PER_PERIOD: f64 = 32.0;

/// Shortest time scale \[s\] (period or time constant) a mesh may have: below it the
/// parameters describe no gear (a 1e-12 s mesh period is a 1 THz vibration) and the solver
/// would need more steps than one call may take. Checked at initialization.
pub const MIN_TIME_SCALE: f64 = 1e-12;
/// Largest tooth count accepted.
pub const MAX_TEETH: f64 = 10_000.0;
/// Largest `|te.order[j]|` accepted (8 mesh harmonics of a 10,000-tooth pinion is 8e4).
pub const MAX_TE_ORDER: f64 = 1e5;

pub mod mv;
mod row_map;
pub use row_map::*;

/// Discrete state of a mesh, held fixed during an integration step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    pub contact: Contact,
    pub regime: Regime,
    /// Stiffness segment (piecewise models).
    pub seg: i64,
    pub impacts: u64,
    /// Relative velocity `x'` at the last contact onset \[m/s\] (0 before the first one):
    /// the impact velocity of the restitution damping.
    pub v_impact: f64,
    /// Segment of the sliding friction (pairs in contact, pitch point; 0 without it).
    #[serde(default)]
    pub fseg: i64,
}

/// Mesh kinematics at one instant.
#[derive(Clone, Copy, Debug)]
pub struct Kin {
    pub phase: f64,
    pub phase_dot: f64,
    pub h: Harmonics,
    pub e: f64,
    pub e_dot: f64,
    pub x: f64,
    pub x_dot: f64,
    /// Half gap `b` \[m\] and its rate \[m/s\] (constant `backlash/2` unless it varies).
    pub b: f64,
    pub b_dot: f64,
}

/// Mesh stiffness, spring deflection and force at one instant.
#[derive(Clone, Copy, Debug, Default)]
pub struct MeshForce {
    /// Stiffness `k` \[N/m\] and `dk/dphase` \[N/m/rad\].
    pub k: f64,
    pub dk: f64,
    /// Spring deflection `g(x)` \[m\].
    pub g: f64,
    /// Spring energy \[J\]: `k g^2/2`, or for the load-dependent Hertzian contact (stiffness
    /// model 7, whose `k` is the secant stiffness) the integral of its force law.
    pub u: f64,
    /// Mesh force `F` \[N\].
    pub f: f64,
    /// Power \[W\] a moving gap feeds into the spring, `k*g*(dg/db)*b'` (0 for a constant
    /// backlash): part of the excitation power.
    pub p_backlash: f64,
}

/// The mesh law between a pinion and a wheel: everything but the bodies.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeshCoupling {
    pub z_a: f64,
    /// Half gap `b` \[m\].
    pub b: f64,
    pub damping: MeshDamping,
    pub time_driven: bool,
    pub w_ref: f64,
    /// Phase accumulator of the time-driven excitation: `theta = theta_off + w_ref*(t - t_off)`
    /// (both 0 until `w_ref` is tuned, so `theta = w_ref*t` bit for bit).
    pub theta_off: f64,
    pub t_off: f64,
    /// Excitation angle the mesh lags behind the one it is given \[rad\]: it sees
    /// `theta - theta_shift` (0 but in a planetary set, whose planet `n` meshes as planet 1's
    /// did `theta_shift` earlier: stiffness, transmission error and backlash alike).
    #[serde(default)]
    pub theta_shift: f64,
    pub phase0: f64,
    pub stiffness: Stiffness,
    pub te: TransmissionError,
    /// Harmonics of the mesh phase the stiffness and the TE read.
    pub n_harmonics: usize,
    /// Largest TE order (for the step bound).
    pub te_max_order: f64,
    /// Mesh row that sets the largest stiffness (for messages).
    pub stiffness_row: u32,
    /// Time-varying backlash (`None`: constant `b`).
    pub varying: Option<BacklashVariation>,
    /// Grid step of the random backlash \[s\] (`INFINITY` without one), from the parameters.
    /// Kept apart from `varying` so that no code reads it through the nested `Option`: the
    /// test LLVM makes of the two niche-packed discriminants reads bytes a `None` leaves
    /// unwritten, which valgrind memcheck reports (tests/python/test_hostile_master.py).
    pub noise_dt: f64,
    /// Mesh friction and gear losses (`mesh.frictionModel`; none by default).
    #[serde(default)]
    pub losses: MeshLosses,
    /// `tan(alpha_w)` of the sliding friction's arms (`geometry.pressureAngle`).
    #[serde(default)]
    pub tan_alpha: f64,
    /// Stiffness model 7 (Palmgren line contact): `k` of the segment is `m A`, the force
    /// `m A |g|^(1/9) g`.
    #[serde(default)]
    pub palmgren: bool,
    /// Reference (tangent) stiffness of one Palmgren pair \[N/m\] (0 for other models).
    #[serde(default)]
    pub k_tangent: f64,
}

impl MeshCoupling {
    /// Validates the mesh parameters and builds the mesh law.
    pub fn from_params(p: &MeshParams) -> Result<Self, ModelError> {
        let z_a = p.teeth(mv::Z_A)?;
        p.teeth(mv::Z_B)?;
        let b = 0.5 * p.non_negative(mv::BACKLASH)?;
        let damping = MeshDamping {
            law: build_damping(p, b)?,
            no_pulling: p.get(mv::NO_PULLING) != 0.0,
        };
        let (varying, noise_dt) = build_variation(p, b, z_a)?;
        let exc = p.get(mv::EXCITATION);
        if exc != 1.0 && exc != 2.0 {
            return Err(ModelError::var(
                p.name(mv::EXCITATION),
                format!("must be 1 (angle) or 2 (time), got {exc}"),
            ));
        }
        let w_ref = p.finite(mv::W_REF)?;
        let phase0 = p.finite(mv::PHASE0)?;
        let stiffness = build_stiffness(p)?;
        let palmgren = p.get(mv::STIFFNESS_MODEL) as i32 == 7;
        if palmgren && p.map.e.is_none() {
            return Err(ModelError::var(
                p.name(mv::STIFFNESS_MODEL),
                "the load-dependent Hertzian contact (model 7) is not available in this model: use 1 to 6",
            ));
        }
        let k_tangent = if palmgren {
            losses::palmgren_pair(p.positive(mv::TOOTH_WIDTH)?).1
        } else {
            0.0
        };
        let losses = losses::build_losses(p)?;
        let tan_alpha = p.finite(mv::PRESSURE_ANGLE)?.tan();
        let orders = p.array::<N_TE>(mv::TE_ORDER)?;
        if let Some(j) = orders.iter().position(|o| o.abs() > MAX_TE_ORDER) {
            return Err(ModelError::var(
                p.name(mv::TE_ORDER + j as u32),
                format!(
                    "|order| must be <= {MAX_TE_ORDER:e} per pinion revolution, got {:e}",
                    orders[j]
                ),
            ));
        }
        let mut te = TransmissionError::new(
            &p.array::<N_TE>(mv::TE_AMPLITUDE)?,
            &orders,
            &p.array::<N_TE>(mv::TE_PHASE)?,
            z_a,
            phase0,
        );
        let te_table = p.text(mv::TE_TABLE);
        if !te_table.is_empty() {
            te = te.with_table(files::periodic_table(
                p.name(mv::TE_TABLE),
                te_table,
                p.resources,
            )?);
        }
        let (stiffness_h, te_h) = (stiffness.harmonics_needed(), te.harmonics_needed());
        let te_max_order = te.max_order();
        let stiffness_row = match (p.get(mv::STIFFNESS_MODEL) as i32, &stiffness) {
            // (the choice, not mesh.E: a model without group C rows has no mesh.E row)
            (6 | 7, _) => mv::STIFFNESS_MODEL,
            (5, _) => mv::STIFFNESS_TABLE,
            (_, Stiffness::Piecewise(_)) => mv::K_MAX,
            _ => mv::K_MEAN,
        };
        Ok(MeshCoupling {
            z_a,
            b,
            damping,
            time_driven: exc == 2.0,
            w_ref,
            theta_off: 0.0,
            theta_shift: 0.0,
            t_off: 0.0,
            phase0,
            stiffness,
            te,
            n_harmonics: stiffness_h.max(te_h),
            te_max_order,
            stiffness_row,
            varying,
            noise_dt,
            losses,
            tan_alpha,
            palmgren,
            k_tangent,
        })
    }

    /// Sets the start of a time-varying backlash: the excitation angle the wear counts from
    /// and the time grid of the random part (its origin `t0`, first sample drawn from the
    /// seed). Call once at initialization, after [`MeshCoupling::from_params`].
    pub fn start(&mut self, t0: f64, phi_a: f64, w_a: f64) {
        let theta0 = self.theta(t0, phi_a, w_a).0;
        if let Some(v) = &mut self.varying {
            v.theta0 = theta0;
            if let Some(n) = &v.noise {
                v.noise = Some(NoisePath::new(*n.filter(), v.seed, t0));
            }
        }
    }

    /// Before integrating from the communication point `now` to `target`: forgets the noise
    /// samples before `now` and draws those up to `target`. `Err` names the grid step if the
    /// step needs more than [`MAX_SAMPLES`] samples.
    pub fn prepare_step(
        &mut self,
        now: f64,
        target: f64,
        names: &dyn Fn(u32) -> &'static str,
    ) -> Result<(), ModelError> {
        if self.noise_dt == f64::INFINITY {
            return Ok(()); // no random part (and no read through the nested Option)
        }
        if let Some(n) = self.varying.as_mut().and_then(|v| v.noise.as_mut()) {
            n.forget_before(now);
            if !n.extend_to(target) {
                return Err(ModelError::var(
                    names(mv::NOISE_STEP),
                    format!("a communication step of {:e} s needs more than {MAX_SAMPLES} random backlash samples of {:e} s: use shorter communication steps or a larger grid step", target - now, n.filter().dt),
                ));
            }
        }
        Ok(())
    }

    /// Largest solver step from `t` \[s\]: to the next point of the random-backlash grid, so
    /// that every step sees one cubic piece of the noise path (`INFINITY` without noise).
    #[inline]
    pub fn noise_step_bound(&self, t: f64) -> f64 {
        if self.noise_dt == f64::INFINITY {
            return f64::INFINITY;
        }
        match self.varying.as_ref().and_then(|v| v.noise.as_ref()) {
            Some(n) => n.to_next_grid(t),
            None => f64::INFINITY,
        }
    }

    /// Half gap `b` \[m\] and its rate at time `t` and excitation angle `theta`.
    #[inline]
    pub fn half_gap(&self, t: f64, theta: f64, theta_dot: f64) -> (f64, f64) {
        match &self.varying {
            None => (self.b, 0.0),
            Some(v) => v.half_gap(2.0 * self.b, t, theta, theta_dot),
        }
    }

    /// Random part of the backlash `e_r(t)` \[m\] (0 without one).
    pub fn backlash_random(&self, t: f64) -> f64 {
        self.varying.as_ref().map_or(0.0, |v| v.random(t))
    }

    /// `fresh` (built from the parameters) with the dynamic part of `self` (the phase
    /// accumulator of a tuned `w_ref`, the start angle and the noise path of a varying
    /// backlash), for FMU states read back; `None` if it is not finite or does not belong to
    /// these parameters.
    pub fn restored(&self, fresh: &MeshCoupling) -> Option<MeshCoupling> {
        if !(self.theta_off.is_finite() && self.t_off.is_finite()) {
            return None;
        }
        // The backlash variation: the start angle and the noise path (generator and samples)
        // from the state, checked against the one the parameters give.
        let mut varying = fresh.varying.clone();
        match (varying.as_mut(), self.varying.as_ref()) {
            (None, None) => {}
            (Some(v), Some(mine)) => {
                if !mine.theta0.is_finite() {
                    return None;
                }
                v.theta0 = mine.theta0;
                match (&v.noise, &mine.noise) {
                    (None, None) => {}
                    (Some(f), Some(n)) if n.is_consistent(f) => v.noise = Some(n.clone()),
                    _ => return None,
                }
            }
            _ => return None,
        }
        Some(MeshCoupling {
            theta_off: self.theta_off,
            t_off: self.t_off,
            varying,
            ..fresh.clone()
        })
    }

    /// The mesh with `w_ref` changed to `value` at time `t`: the excitation angle goes on
    /// from `theta(t)` at the new speed, `theta = theta(t) + w_ref*(t' - t)`.
    pub fn retuned(&self, t: f64, value: f64) -> MeshCoupling {
        let mut m = self.clone();
        m.theta_off = self.theta_off + self.w_ref * (t - self.t_off);
        m.t_off = t;
        m.w_ref = value;
        m
    }

    /// Excitation angle `theta` and its rate: the pinion's `(phi_a, w_a)` or `w_ref*t`.
    #[inline]
    pub fn theta(&self, t: f64, phi_a: f64, w_a: f64) -> (f64, f64) {
        if self.time_driven {
            (
                self.theta_off + self.w_ref * (t - self.t_off) - self.theta_shift,
                self.w_ref,
            )
        } else {
            (phi_a - self.theta_shift, w_a)
        }
    }

    #[inline]
    pub fn phase(&self, t: f64, phi_a: f64, w_a: f64) -> f64 {
        self.z_a * self.theta(t, phi_a, w_a).0 + self.phase0
    }

    /// Kinematics of the mesh at `t` for the pinion's `(phi_a, w_a)` and the deflection
    /// `(delta, delta')`: mesh phase and its harmonics (computed once, shared by the
    /// stiffness and the transmission error), `e`, `e'`, `x`, `x'`.
    #[inline]
    pub fn kin(&self, t: f64, phi_a: f64, w_a: f64, delta: f64, ddelta: f64) -> Kin {
        let (th, th_dot) = self.theta(t, phi_a, w_a);
        let phase = self.z_a * th + self.phase0;
        let h = Harmonics::new(phase, self.n_harmonics);
        let (e, de) = self.te.eval_with(th, &h);
        let e_dot = de * th_dot;
        let (b, b_dot) = self.half_gap(t, th, th_dot);
        Kin {
            phase,
            phase_dot: self.z_a * th_dot,
            h,
            e,
            e_dot,
            x: delta - e,
            x_dot: ddelta - e_dot,
            b,
            b_dot,
        }
    }

    /// Stiffness, spring deflection and force in `mode`.
    #[inline]
    pub fn force(&self, mode: &Mode, kin: &Kin) -> MeshForce {
        let (k, dk) = self.stiffness.eval_with(mode.seg, kin.phase, &kin.h);
        let g = dead_zone(mode.contact, kin.x, kin.b);
        let (k, u) = self.spring_law(k, g);
        let fd = self
            .damping
            .damping_force(mode.contact, kin.x, k, g, kin.x_dot, mode.v_impact);
        let f = self.damping.force(mode.contact, mode.regime, k * g, fd);
        let p_backlash = match (&self.varying, mode.contact) {
            (Some(_), Contact::Drive) => -k * g * kin.b_dot,
            (Some(_), Contact::Back) => k * g * kin.b_dot,
            _ => 0.0,
        };
        MeshForce {
            k,
            dk,
            g,
            u,
            f,
            p_backlash,
        }
    }

    fn regime_ind_with(&self, mode: &Mode, contact: Contact, kin: &Kin) -> [f64; 2] {
        let (k, _) = self.stiffness.eval_with(mode.seg, kin.phase, &kin.h);
        let g = dead_zone(contact, kin.x, kin.b);
        let (k, _) = self.spring_law(k, g);
        let fd = self
            .damping
            .damping_force(contact, kin.x, k, g, kin.x_dot, mode.v_impact);
        regime_indicators(contact, k * g, fd)
    }

    /// The mode valid at `kin`, keeping `prev`'s choices wherever they are still valid
    /// (ties at a boundary stay with the previous mode). Every choice uses the same
    /// expressions as [`MeshCoupling::indicators`], so the result satisfies all of them.
    pub fn consistent_mode(&self, prev: Option<&Mode>, kin: &Kin) -> Mode {
        let x = kin.x;
        let phase = kin.phase;
        let (ed, eb) = (x - kin.b, x + kin.b);
        let valid = |c: Contact| match c {
            Contact::Drive => ed >= 0.0,
            Contact::Back => eb <= 0.0,
            Contact::Gap => ed <= 0.0 && eb >= 0.0,
            Contact::TwoFlank => true,
        };
        let contact = match prev {
            Some(p) if valid(p.contact) => p.contact,
            // Contact::classify with the current half gap (which may have closed to 0
            // without the mesh becoming a two-flank one).
            _ if self.b == 0.0 => Contact::TwoFlank,
            _ if x > kin.b => Contact::Drive,
            _ if x < -kin.b => Contact::Back,
            _ => Contact::Gap,
        };
        let mut seg = prev.map_or_else(|| self.stiffness.segment_of(phase), |p| p.seg);
        if self.stiffness.is_piecewise() {
            seg = segment_containing(seg, phase, |s| self.stiffness.segment_bounds(s));
        }
        let onset = prev.is_some_and(|p| p.contact == Contact::Gap && contact.touching());
        let impacts = prev.map_or(0, |p| p.impacts + onset as u64);
        let v_impact = if onset {
            kin.x_dot
        } else {
            prev.map_or(0.0, |p| p.v_impact)
        };
        let fseg = self.friction_segment(prev.map(|p| p.fseg), phase);
        let mut m = Mode {
            contact,
            regime: Regime::Full,
            seg,
            impacts,
            v_impact,
            fseg,
        };
        if self.damping.has_regimes(contact) {
            let ind = self.regime_ind_with(&m, contact, kin);
            let still = |r: Regime| match r {
                Regime::Full => ind[0] >= 0.0 && ind[1] >= 0.0,
                Regime::Limited => ind[0] <= 0.0,
                Regime::Clamped => ind[1] <= 0.0,
            };
            m.regime = match prev {
                Some(p) if p.contact == contact && still(p.regime) => p.regime,
                _ => classify_regime(ind),
            };
        }
        m
    }

    /// Whether `m` is a discrete state this mesh can be in at mesh phase `phase` (for FMU
    /// states read back): a contact kind that exists for this backlash, a `noPulling`
    /// regime only where the force law has regimes, a stiffness segment within one of the
    /// phase's own.
    pub fn mode_is_valid(&self, m: &Mode, phase: f64) -> bool {
        let contact_ok = (m.contact == Contact::TwoFlank) == (self.b == 0.0);
        let regime_ok = self.damping.has_regimes(m.contact) || m.regime == Regime::Full;
        let seg_ok = if self.stiffness.is_piecewise() {
            phase.is_finite() && (m.seg.saturating_sub(self.stiffness.segment_of(phase))).abs() <= 1
        } else {
            m.seg == 0
        };
        let fseg_ok = match self.sliding() {
            Some(s) => phase.is_finite() && (m.fseg.saturating_sub(s.segment_of(phase))).abs() <= 1,
            None => m.fseg == 0,
        };
        contact_ok && regime_ok && seg_ok && fseg_ok && m.v_impact.is_finite()
    }

    /// Fastest time scale of the mesh \[s\] and the parameter that sets it, for a reduced
    /// mass `m_red` \[kg\] and an excitation speed `theta'`: the contact natural period
    /// `2*pi*sqrt(m_red/k_max)`, the damping time constants `m_red/d` and `m_red/d_gap`, the
    /// mesh period `2*pi/(n*z_a*|theta'|)` of a varying stiffness with `n` harmonics
    /// (piecewise models count as 8) and the period `2*pi/(o_max*|theta'|)` of the fastest
    /// TE term. `speed_var` names the parameter that sets `theta'` when it is angle-driven.
    pub fn time_scale(
        &self,
        m_red: f64,
        theta_dot: f64,
        speed_var: &'static str,
        names: &dyn Fn(u32) -> &'static str,
    ) -> (f64, &'static str) {
        let speed_var = if self.time_driven {
            names(mv::W_REF)
        } else {
            speed_var
        };
        let th_dot = theta_dot.abs();
        let n_k = match &self.stiffness {
            Stiffness::Constant { .. } => 0.0,
            Stiffness::Fourier { n, .. } => *n as f64,
            Stiffness::Piecewise(_) => 8.0,
            Stiffness::Table(sp) => sp.effective_harmonic(),
        };
        let stiffness_var = names(self.stiffness_row);
        // Deflection-dependent laws: the coefficient one half gap deep into the contact.
        let shaped = self.damping.d() * self.damping.law.shape.factor(2.0 * self.b);
        let noise_dt = self.noise_dt;
        let candidates = [
            (TAU * (m_red / self.k_ref()).sqrt(), stiffness_var),
            (m_red / self.damping.d(), names(mv::D)),
            (m_red / self.damping.d_gap(), names(mv::D_GAP)),
            (TAU / (n_k * self.z_a * th_dot), speed_var),
            (TAU / (self.te_max_order * th_dot), speed_var),
        ];
        let mut best = candidates
            .into_iter()
            .filter(|c| !c.0.is_nan())
            .fold((f64::INFINITY, ""), |a, c| if c.0 < a.0 { c } else { a });
        // Group C rows are named only when they set the scale (a model may not have them;
        // then they hold their defaults and never do).
        for (ts, m) in [(m_red / shaped, mv::C2), (noise_dt, mv::NOISE_STEP)] {
            if ts < best.0 {
                best = (ts, names(m));
            }
        }
        best
    }

    /// Largest stiffness of the mesh \[N/m\].
    pub fn k_ref(&self) -> f64 {
        if self.palmgren {
            2.0 * self.k_tangent
        } else {
            self.stiffness.max()
        }
    }

    /// Mean stiffness over a mesh cycle \[N/m\] (for linearised models).
    pub fn k_mean(&self) -> f64 {
        if self.palmgren {
            // the mean pair count times the tangent stiffness at the reference load
            2.0 * self.stiffness.mean() / self.stiffness.max() * self.k_tangent
        } else {
            self.stiffness.mean()
        }
    }

    /// Start deflection `(delta, delta')` in static equilibrium under the mesh force `f_s`
    /// \[N\] at the excitation state `(t0, phi_a, w_a)`: `k(phase0)*g(x) = F_s`, and the
    /// teeth follow the transmission error (`x' = 0`, i.e. `delta' = e'`).
    pub fn equilibrium(&self, f_s: f64, t0: f64, phi_a: f64, w_a: f64) -> (f64, f64) {
        let phase = self.phase(t0, phi_a, w_a);
        let k0 = self.stiffness.at(phase);
        let (th, th_dot) = self.theta(t0, phi_a, w_a);
        let b = self.half_gap(t0, th, th_dot).0;
        let x_eq = self.static_deflection(f_s, k0) + b * f_s.signum() * (f_s != 0.0) as i32 as f64;
        let (e, de) = self.te.eval(th);
        (x_eq + e, de * th_dot)
    }

    /// The static mesh law at the excitation state `(t0, phi_a, w_a)`: stiffness
    /// `k(phase0)` \[N/m\], half gap `b` \[m\], transmission error `e` \[m\] and its rate
    /// `e'` \[m/s\] (so `delta = F/k + b sign F + e` under a static force `F`, as in
    /// [`MeshCoupling::equilibrium`]).
    pub fn static_law(&self, t0: f64, phi_a: f64, w_a: f64) -> (f64, f64, f64, f64) {
        let phase = self.phase(t0, phi_a, w_a);
        let k0 = self.stiffness.at(phase);
        let (th, th_dot) = self.theta(t0, phi_a, w_a);
        let b = self.half_gap(t0, th, th_dot).0;
        let (e, de) = self.te.eval(th);
        (k0, b, e, de * th_dot)
    }

    /// Length scale of the deflection error control \[m\]: `max(sum |TE|, |F_s|/k, 1 um)`.
    pub fn length_scale(&self, f_s: f64) -> f64 {
        self.te
            .amplitude_sum()
            .max(f_s.abs() / self.k_ref())
            .max(1e-6)
    }

    /// Appends the oriented indicators of `mode` (>= 0 while it is valid) to `out` from
    /// `*n` on: gap `[b - x, x + b]`, drive flank `[x - b]`, back flank `[-(x + b)]`;
    /// `noPulling` regimes Full `[fc - fd, fc + fd]`, Limited `[fd - fc]`, Clamped
    /// `[-(fc + fd)]`; stiffness segment `[phase - lower, upper - phase]`.
    #[inline]
    pub fn indicators(
        &self,
        mode: &Mode,
        kin: &Kin,
        out: &mut [f64; MAX_INDICATORS],
        n: &mut usize,
    ) {
        let x = kin.x;
        let mut push = |v: f64| {
            out[*n] = v;
            *n += 1;
        };
        match mode.contact {
            Contact::Gap => {
                push(kin.b - x);
                push(x + kin.b);
            }
            Contact::Drive => push(x - kin.b),
            Contact::Back => push(-(x + kin.b)),
            Contact::TwoFlank => {}
        }
        if self.damping.has_regimes(mode.contact) {
            let r = self.regime_ind_with(mode, mode.contact, kin);
            match mode.regime {
                Regime::Full => {
                    push(r[0]);
                    push(r[1]);
                }
                Regime::Limited => push(-r[0]),
                Regime::Clamped => push(-r[1]),
            }
        }
        if self.stiffness.is_piecewise() {
            let (lo, hi) = self.stiffness.segment_bounds(mode.seg);
            push(kin.phase - lo);
            push(hi - kin.phase);
        }
        if let Some(s) = self.sliding() {
            // With the segments' hysteresis (MeshCoupling::friction_segment).
            let (lo, hi) = s.segment_bounds(mode.fseg);
            push(kin.phase - lo + losses::FRICTION_SEGMENT_BAND);
            push(hi - kin.phase + losses::FRICTION_SEGMENT_BAND);
        }
    }

    /// Whether a flank excursion in the `noPulling` clamped regime changes the dynamics or
    /// the energy account: gap (oil-film) damping, which acts in the gap but not in the
    /// clamped regime; restitution damping, which reads the impact speed of the return; or
    /// a time-varying backlash, whose power counts in contact only.
    pub fn gap_differs_from_clamped(&self) -> bool {
        let gap = &self.damping.law.gap;
        gap.c1 != 0.0
            || gap.is_nonlinear()
            || self.damping.law.restitution.is_some()
            || self.varying.is_some()
    }

    /// Most indicators one mesh pushes.
    pub const MAX_INDICATORS: usize = 8;

    /// Step bound \[s\] of Palmgren's contact (stiffness model 7) in the `noPulling` clamped
    /// regime, where the force is 0 and the overlap `|g|` still closes: half the time to the
    /// separation `|g|/|g'|` while `|g|` exceeds `g_tol` \[m\], so that the step that ends at
    /// the separation event starts from an overlap below `g_tol` (else unbounded). There the
    /// spring energy `9/19 F g` goes to `energy.dissipated` at the rate `F_spring |g'|`, whose
    /// infinite curvature at `g = 0` no step's error estimate sees: the error of the last step
    /// is a fixed fraction of the energy left, `~ |g|^(19/9)` at its start.
    pub fn separation_bound(&self, mode: &Mode, kin: &Kin, g_tol: f64) -> f64 {
        if !self.palmgren
            || mode.regime != Regime::Clamped
            || !matches!(mode.contact, Contact::Drive | Contact::Back)
        {
            return f64::INFINITY;
        }
        let g = dead_zone(mode.contact, kin.x, kin.b);
        let closing = -g.signum() * (kin.x_dot - g.signum() * kin.b_dot);
        if g.abs() <= g_tol || closing <= 0.0 {
            f64::INFINITY
        } else {
            0.5 * g.abs() / closing
        }
    }

    /// Most indicators this mesh pushes: [`MeshCoupling::MAX_INDICATORS`], 2 fewer without
    /// sliding friction (its segment events).
    pub fn indicator_count(&self) -> usize {
        Self::MAX_INDICATORS - if self.sliding().is_some() { 0 } else { 2 }
    }

    /// In the gap the solver takes long steps (free flight is smooth), so the contact
    /// indicators are also checked at 3 interior points of each step: a graze of a flank
    /// inside one step is found unless it lasts less than a quarter step. The same holds in
    /// the `noPulling` clamped regime (`F = 0` while the flanks still overlap: free flight
    /// too), where the teeth may leave the flank and come back within one long step, when
    /// that excursion changes the force ([`MeshCoupling::gap_differs_from_clamped`]). With
    /// the default mesh it does not (no gap damping: `F = 0` in both), and the step sequence
    /// stays that of the model before issue 8, bit for bit.
    pub fn interior_samples(&self, mode: &Mode) -> usize {
        if mode.contact == Contact::Gap
            || (mode.regime == Regime::Clamped && self.gap_differs_from_clamped())
        {
            3
        } else {
            0
        }
    }

    /// The contact indicators see the transmission error, which the error control does not
    /// (in free flight `delta` is exact with any step): sample them at least
    /// `TE_SAMPLES_PER_PERIOD` times per period of the fastest TE term, so an excursion across
    /// the flank lasting 1/32 of that period (a depth of ~0.5 % of its amplitude) is not
    /// missed. `theta'` is the excitation speed.
    pub fn step_bound(&self, mode: &Mode, theta_dot: f64) -> f64 {
        if mode.contact == Contact::TwoFlank && !self.damping.has_regimes(mode.contact) {
            return f64::INFINITY;
        }
        let rate = self.te_max_order * theta_dot.abs();
        if rate > 0.0 {
            TAU / (TE_SAMPLES_PER_PERIOD * rate)
        } else {
            f64::INFINITY
        }
    }

    /// The spring energy jump \[J\] from mode `old` to `new` at `kin` (non-zero at a
    /// stiffness discontinuity: work of the excitation).
    pub fn energy_jump(&self, old: &Mode, new: &Mode, kin: &Kin) -> f64 {
        if new.seg == old.seg {
            return 0.0;
        }
        let u = |md: &Mode| {
            let g = dead_zone(md.contact, kin.x, kin.b);
            self.spring_law(self.stiffness.eval(md.seg, kin.phase).0, g)
                .1
        };
        u(new) - u(old)
    }
}

/// The segment holding `phase`, stepping from `seg` through the neighbours (`bounds`: a
/// segment's phase interval; at most 64 steps, a boundary staying with the segment it ends).
pub(super) fn segment_containing(
    mut seg: i64,
    phase: f64,
    bounds: impl Fn(i64) -> (f64, f64),
) -> i64 {
    for _ in 0..64 {
        let (lo, hi) = bounds(seg);
        if phase > hi {
            seg += 1;
        } else if phase < lo {
            seg -= 1;
        } else {
            break;
        }
    }
    seg
}

/// Mesh force in static equilibrium of two bodies accelerated as a whole by `tau_a`,
/// `tau_b` \[N\] (see [`static_mesh_force`]).
pub fn equilibrium_force(j_a: f64, rb_a: f64, tau_a: f64, j_b: f64, rb_b: f64, tau_b: f64) -> f64 {
    let m_red = crate::physics::reduced_mass(j_a, rb_a, j_b, rb_b);
    static_mesh_force(m_red, j_a, rb_a, tau_a, j_b, rb_b, tau_b)
}
