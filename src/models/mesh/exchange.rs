//! The mesh as Model Exchange sees it: event indicators with one meaning per slot whatever
//! the mode, and the time events of the random-backlash grid.
//!
//! Slots (always [`ME_INDICATORS`] per mesh; a slot the mesh does not use holds 1):
//! 0. drive flank `x - b + s_d*eps` \[m\], `s_d = +1` in drive contact and `-1` otherwise;
//! 1. back flank `x + b - s_b*eps` \[m\], `s_b = +1` in back contact and `-1` otherwise;
//! 2. the `noPulling` regime boundary `fc - fd` \[N\] of the flank in contact
//!    ([`crate::physics::mesh_force::regime_indicators`]);
//! 3. the `noPulling` regime boundary `fc + fd` \[N\];
//! 4. the stiffness segment's lower end `phase - lower` \[rad\] (piecewise models);
//! 5. its upper end `upper - phase` \[rad\].
//!
//! The flank slots are the contact distances `x -+ b` themselves (Margielewicz et al. 2017,
//! eq. 3), not signs, so a master locates an impact as accurately as its root finder allows.
//! They carry a hysteresis band of `2 eps` ([`MeshCoupling::flank_hysteresis`], 1e-9 of the
//! deflection's length scale, at most 1e-12 of the backlash): a slot changes sign only
//! `eps` beyond the flank, where the mode of the mesh is no longer valid, so the event
//! update always switches contact and a master that stops a hair before the flank does not
//! chatter between the two contacts. The shift of an impact time is `eps/|x'|`.
//!
//! The regime and segment slots carry the same kind of band, on the valid side of their
//! mode: `eps_f = 1e-12 (|fc - fd| + |fc + fd|) + k_max eps` \[N\] and `eps_p = 1e-9 (upper -
//! lower) + 16 ulp` \[rad\]. Without it a root finder that returns the boundary itself (a
//! slot exactly 0, as CVODE does) left the mode unchanged (ties stay with the previous
//! mode) and then masked the slot, which went on negative: the stiffness segment (the
//! `mesh.k` output) and a `noPulling` regime stayed stale until the next event.
use super::{Contact, Kin, MeshCoupling, Mode};
use crate::models::ModelError;
use crate::physics::mesh_force::Regime;

/// Event indicators per mesh in Model Exchange.
pub const ME_INDICATORS: usize = 6;

impl MeshCoupling {
    /// Half width `eps` \[m\] of the flank hysteresis band.
    pub fn flank_hysteresis(&self) -> f64 {
        let scale = self.length_scale(0.0);
        let eps = 1e-9 * scale;
        if self.b > 0.0 {
            eps.min(1e-12 * self.b.max(scale))
        } else {
            eps
        }
    }

    /// The Model Exchange event indicators of this mesh in `mode` at `kin` (module docs).
    pub fn me_indicators(&self, mode: &Mode, kin: &Kin, out: &mut [f64]) {
        out[..ME_INDICATORS].fill(1.0);
        if self.b > 0.0 {
            let eps = self.flank_hysteresis();
            let s_d = if mode.contact == Contact::Drive {
                1.0
            } else {
                -1.0
            };
            let s_b = if mode.contact == Contact::Back {
                1.0
            } else {
                -1.0
            };
            out[0] = kin.x - kin.b + s_d * eps;
            out[1] = kin.x + kin.b - s_b * eps;
        }
        if self.damping.has_regimes(mode.contact) {
            let r = self.regime_ind_with(mode, mode.contact, kin);
            let eps = 1e-12 * (r[0].abs() + r[1].abs()) + self.k_ref() * self.flank_hysteresis();
            let s0 = if mode.regime == Regime::Limited {
                -1.0
            } else {
                1.0
            };
            let s1 = if mode.regime == Regime::Clamped {
                -1.0
            } else {
                1.0
            };
            out[2] = r[0] + s0 * eps;
            out[3] = r[1] + s1 * eps;
        }
        if self.stiffness.is_piecewise() {
            let (lo, hi) = self.stiffness.segment_bounds(mode.seg);
            let eps = 1e-9 * (hi - lo) + 16.0 * f64::EPSILON * lo.abs().max(hi.abs());
            out[4] = kin.phase - lo + eps;
            out[5] = hi - kin.phase + eps;
        }
    }

    /// The next point of the random-backlash grid after `t` \[s\] (a time event in Model
    /// Exchange), if the backlash has a random part; before it, the noise samples up to one
    /// grid step beyond it are drawn.
    pub fn me_next_time_event(
        &mut self,
        t: f64,
        names: &dyn Fn(u32) -> &'static str,
    ) -> Result<Option<f64>, ModelError> {
        let h = self.noise_step_bound(t);
        if !h.is_finite() {
            return Ok(None);
        }
        self.prepare_step(t, t + h + self.noise_dt, names)?;
        Ok(Some(t + h))
    }
}
