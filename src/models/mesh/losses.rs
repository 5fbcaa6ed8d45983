//! Mesh friction and gear losses (group E, `mesh.frictionModel`) and the load-dependent
//! Hertzian line contact (`mesh.stiffnessModel` 7): building them from the parameters and
//! applying them to the mesh ([`crate::physics::friction`]).
//!
//! A model with a mesh applies [`MeshCoupling::transmit`] instead of `-rb_a F`, `+rb_b F`,
//! adds [`MeshCoupling::drag`] to its bodies and integrates `loss.energy' = loss.power`
//! (the sum of both [`Transmit::loss`] and [`DragTorques::loss`]), so that
//! `input = stored + dissipated - excitation + loss.energy`. With `mesh.frictionModel = 0`
//! (`Losses::None`) nothing changes: a model keeps its own arithmetic.
use super::*;
use crate::physics::friction::{
    palmgren_deflection, Drag, Efficiency, FrictionLaw, Sliding, PALMGREN_SI,
};

/// The loss model of a mesh.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub enum Losses {
    /// No losses (the default).
    #[default]
    None,
    /// Constant efficiency per power direction.
    Efficiency(Efficiency),
    /// Sliding friction along the path of contact.
    Sliding(Sliding),
    /// The load-independent drag only.
    DragOnly,
}

/// The losses of a mesh: the mesh model and the drag of its pinion and wheel.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MeshLosses {
    pub kind: Losses,
    pub drag: [Drag; 2],
}

/// What the mesh applies to its two members.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Transmit {
    /// Torques on the pinion and the wheel \[N.m\] (`-rb_a F`, `+rb_b F` without losses).
    pub tau_a: f64,
    pub tau_b: f64,
    /// Mesh loss power \[W\].
    pub loss: f64,
    /// Friction force \[N\]: the sliding friction `sum xi mu |F_j|`, or the force the driven
    /// member misses in the efficiency model, `(lambda_a + lambda_b) F`.
    pub friction: f64,
}

/// Drag torques on the pinion and the wheel \[N.m\] and their loss power \[W\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DragTorques {
    pub tau_a: f64,
    pub tau_b: f64,
    pub loss: f64,
}

/// Hysteresis \[rad of mesh phase\] of the friction segments: a segment holds until the
/// phase is this far beyond its bounds, so that a mesh at rest on a boundary (a drive started
/// from rest, the phases all 0) does not switch segments at every rounding of its phase
/// (chattering). Well above the rounding of a phase of 1e5 rad (1.5e-11), and a shift of the
/// segment ends by 1.6e-11 of a mesh cycle.
pub const FRICTION_SEGMENT_BAND: f64 = 1e-10;

/// Palmgren load per pair at which the reference stiffness of stiffness model 7 is taken
/// \[N\] (its tangent stiffness sizes the solver's step budget and tolerances).
pub const PALMGREN_REF_LOAD: f64 = 1e5;

impl MeshLosses {
    pub fn is_none(&self) -> bool {
        self.kind == Losses::None
    }
}

impl MeshCoupling {
    /// Whether the mesh has any loss (`mesh.frictionModel` > 0).
    #[inline]
    pub fn has_losses(&self) -> bool {
        !self.losses.is_none()
    }

    /// Whether the mesh has sliding friction (and its segment events).
    #[inline]
    pub fn sliding(&self) -> Option<&Sliding> {
        match &self.losses.kind {
            Losses::Sliding(s) => Some(s),
            _ => None,
        }
    }

    /// Sets the base radii \[m\] the sliding friction's arms and base pitch follow from:
    /// `X_p = rb tan(alpha_w)`, `p_b = 2 pi rb_a/z_a`. Every model with a mesh calls it once
    /// after [`MeshCoupling::from_params`].
    pub fn bind_radii(&mut self, rb_a: f64, rb_b: f64) {
        let z_a = self.z_a;
        if let Losses::Sliding(s) = &mut self.losses.kind {
            // xp_a holds tan(alpha_w) until the radii are known.
            let tan_a = self.tan_alpha;
            s.xp_a = rb_a * tan_a;
            s.xp_b = rb_b * tan_a;
            s.p_b = TAU * rb_a / z_a;
        }
    }

    /// The torques the mesh force `f` \[N\] applies to the pinion and the wheel, with the
    /// mesh losses, at the speeds `w_a`, `w_b` \[rad/s\] ([`crate::physics::friction`]).
    #[inline]
    #[allow(clippy::too_many_arguments)]
    pub fn transmit(
        &self,
        mode: &Mode,
        kin: &Kin,
        f: f64,
        rb_a: f64,
        w_a: f64,
        rb_b: f64,
        w_b: f64,
    ) -> Transmit {
        let (v_a, v_b) = (rb_a * w_a, rb_b * w_b);
        match &self.losses.kind {
            Losses::None | Losses::DragOnly => Transmit {
                tau_a: -rb_a * f,
                tau_b: rb_b * f,
                loss: 0.0,
                friction: 0.0,
            },
            Losses::Efficiency(e) => {
                let (la, lb) = e.factors(f, v_a, v_b);
                Transmit {
                    tau_a: -(1.0 - la) * rb_a * f,
                    tau_b: (1.0 - lb) * rb_b * f,
                    loss: lb * f * v_b - la * f * v_a,
                    friction: (la + lb) * f,
                }
            }
            Losses::Sliding(s) => {
                let fe = s.eval(f, mode.fseg, kin.phase, w_a, w_b, 0.5 * (v_a + v_b));
                Transmit {
                    tau_a: -rb_a * f + fe.tau_a,
                    tau_b: rb_b * f + fe.tau_b,
                    loss: fe.loss,
                    friction: fe.force,
                }
            }
        }
    }

    /// The drag torques on the pinion and the wheel at `w_a`, `w_b` \[rad/s\].
    #[inline]
    pub fn drag(&self, w_a: f64, w_b: f64) -> DragTorques {
        let [da, db] = &self.losses.drag;
        let (tau_a, tau_b) = (da.torque(w_a), db.torque(w_b));
        DragTorques {
            tau_a,
            tau_b,
            loss: -(tau_a * w_a + tau_b * w_b),
        }
    }

    /// The friction segment valid at `phase` starting from `prev`'s (0 without sliding
    /// friction): `prev`'s while `phase` is within [`FRICTION_SEGMENT_BAND`] of it (the
    /// indicators' band, [`MeshCoupling::indicators`]), else the one holding `phase`.
    pub(super) fn friction_segment(&self, prev: Option<i64>, phase: f64) -> i64 {
        let Some(s) = self.sliding() else {
            return 0;
        };
        if let Some(p) = prev {
            let (lo, hi) = s.segment_bounds(p);
            // The indicators' expressions: an event located where one is negative moves on.
            if phase - lo + FRICTION_SEGMENT_BAND >= 0.0
                && hi - phase + FRICTION_SEGMENT_BAND >= 0.0
            {
                return p;
            }
        }
        let seg = prev.unwrap_or_else(|| s.segment_of(phase));
        super::segment_containing(seg, phase, |k| s.segment_bounds(k))
    }

    /// Spring law of the segment's linear law `k` \[N/m\] at the deflection `g` \[m\]: the
    /// (secant) stiffness and the spring energy \[J\]. Linear: `(k, k g^2/2)`. Stiffness model
    /// 7 (`k = m A`, Palmgren): `F = m A |g|^(1/9) g`, `U = 9/19 m A |g|^(1/9) g^2`.
    #[inline]
    pub(super) fn spring_law(&self, k: f64, g: f64) -> (f64, f64) {
        if self.palmgren {
            let ks = k * g.abs().powf(1.0 / 9.0);
            (ks, 9.0 / 19.0 * ks * g * g)
        } else {
            (k, 0.5 * k * g * g)
        }
    }

    /// Deflection `g` \[m\] of the spring under the static force `f` \[N\] with the linear law
    /// `k` of the segment: `f/k`, or Palmgren's `sgn(f) (|f|/k)^(9/10)`.
    pub(super) fn static_deflection(&self, f: f64, k: f64) -> f64 {
        if self.palmgren {
            f.signum() * (f.abs() / k).powf(0.9)
        } else {
            f / k
        }
    }
}

/// The coefficient `A` \[N/m^(10/9)\] of one Palmgren pair of contact length `l` \[m\],
/// `F = A delta^(10/9)`, and the tangent stiffness at [`PALMGREN_REF_LOAD`] \[N/m\].
pub(super) fn palmgren_pair(l: f64) -> (f64, f64) {
    let a = (l.powf(0.8) / PALMGREN_SI).powf(10.0 / 9.0);
    let d = palmgren_deflection(PALMGREN_REF_LOAD, l);
    (a, 10.0 / 9.0 * PALMGREN_REF_LOAD / d)
}

/// The losses of group E (validated, naming the variable).
pub(super) fn build_losses(p: &MeshParams) -> Result<MeshLosses, ModelError> {
    let model = p.get(mv::FRICTION_MODEL);
    let eta = |m: u32| -> Result<f64, ModelError> {
        let e = p.finite(m)?;
        if e > 0.0 && e <= 1.0 {
            Ok(e)
        } else {
            Err(ModelError::var(
                p.name(m),
                format!("efficiency must be in (0, 1], got {e}"),
            ))
        }
    };
    let v_s = p.positive(mv::FRICTION_V_S)?;
    let (eta_ab, eta_ba) = (eta(mv::ETA)?, eta(mv::ETA_REVERSE)?);
    let mu = p.non_negative(mv::MU)?;
    let nu0 = p.positive(mv::NU0)?;
    let c_r = p.positive(mv::C_R)?;
    let mu_max = p.non_negative(mv::MU_MAX)?;
    let w_s = p.positive(mv::DRAG_W_S)?;
    let drag = |c: u32, t: u32, ch: u32| -> Result<Drag, ModelError> {
        Ok(Drag {
            c_v: p.non_negative(c)?,
            t_c: p.non_negative(t)?,
            c_ch: p.non_negative(ch)?,
            w_s,
        })
    };
    let drag = [
        drag(mv::DRAG_C_A, mv::DRAG_T_A, mv::DRAG_CH_A)?,
        drag(mv::DRAG_C_B, mv::DRAG_T_B, mv::DRAG_CH_B)?,
    ];
    let kind = match model as i32 {
        0 => return Ok(MeshLosses::default()),
        1 => Losses::Efficiency(Efficiency {
            eta_ab,
            eta_ba,
            v_s,
        }),
        2 => {
            let eps = p.finite(mv::CONTACT_RATIO)?;
            if !(1.0..2.0).contains(&eps) {
                return Err(ModelError::var(
                    p.name(mv::CONTACT_RATIO),
                    format!("must be in [1, 2) for the sliding friction, got {eps}"),
                ));
            }
            let eps1 = p.finite(mv::APPROACH_RATIO)?;
            if !(eps1 > 0.0 && eps1 < eps) {
                return Err(ModelError::var(
                    p.name(mv::APPROACH_RATIO),
                    format!("must be in (0, mesh.contactRatio = {eps}), got {eps1}"),
                ));
            }
            let law = match p.get(mv::MU_MODEL) as i32 {
                1 => FrictionLaw::Constant { mu },
                2 => FrictionLaw::BenedictKelley {
                    c_r,
                    // the law's nu_0 is in cSt (mm2/s)
                    nu0: nu0 * 1e6,
                    mu_max,
                    width: p.positive(mv::TOOTH_WIDTH)?,
                },
                m => {
                    return Err(ModelError::var(
                        p.name(mv::MU_MODEL),
                        format!("must be 1 (constant) or 2 (Benedict-Kelley), got {m}"),
                    ))
                }
            };
            Losses::Sliding(Sliding {
                law,
                eps,
                eps1,
                xp_a: f64::NAN,
                xp_b: f64::NAN,
                p_b: f64::NAN,
                v_s,
            })
        }
        3 => Losses::DragOnly,
        _ => {
            return Err(ModelError::var(
                p.name(mv::FRICTION_MODEL),
                format!("must be 0, 1, 2 or 3, got {model}"),
            ))
        }
    };
    Ok(MeshLosses { kind, drag })
}
