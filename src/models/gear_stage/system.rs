//! The pinion and the wheel coupled by the mesh as an ODE system ([`crate::integrator::System`]):
//! states, right-hand side, energy bookkeeping, indicators and time scales.
use super::*;

/// States of the rigid-bearing model.
pub(super) const N: usize = 7;
/// States with flexible bearings: `[..., y1, y1', y2, y2']`.
pub(super) const NB: usize = 11;
/// With mesh losses (`mesh.frictionModel` > 0) the system has one more state, the last:
/// `loss.energy` (8 states with rigid bearings, 12 with flexible ones), under the error
/// control of `energy.dissipated`.
pub(super) const NL: usize = N + 1;
pub(super) const NBL: usize = NB + 1;
/// Whether the `K`-state system has flexible bearings.
pub(super) const fn has_bearings(k: usize) -> bool {
    k >= NB
}
/// Whether the `K`-state system integrates `loss.energy` (its last state).
pub(super) const fn has_loss(k: usize) -> bool {
    k == NL || k == NBL
}
pub(super) type State = SVector<f64, N>;
pub(super) type St<const K: usize> = SVector<f64, K>;
pub(super) const Y1: usize = 7;
pub(super) const DY1: usize = 8;
pub(super) const Y2: usize = 9;
pub(super) const DY2: usize = 10;
pub(super) const PHI: usize = 0;
pub(super) const W: usize = 1;
pub(super) const DELTA: usize = 2;
pub(super) const DDELTA: usize = 3;
pub(super) const E_IN: usize = 4;
pub(super) const E_DISS: usize = 5;
pub(super) const E_EXC: usize = 6;

/// The two bodies coupled by the mesh, with the current inputs: the ODE system.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mesh {
    pub(super) j_a: f64,
    pub(super) j_b: f64,
    pub(super) rb_a: f64,
    pub(super) rb_b: f64,
    pub(super) mesh: MeshCoupling,
    /// `rb_a^2/J_a + rb_b^2/J_b` = 1/m_red \[1/kg\].
    pub(super) inv_m: f64,
    pub(super) inv_j_a: f64,
    pub(super) inv_j_b: f64,
    pub(super) inv_rb_b: f64,
    /// Flexible bearings (pinion, wheel); `None`: rigid (the 7-state system).
    pub(super) bearings: Option<[Bearing; 2]>,
    /// The couplings of `flange_a` and `flange_b` (torque or TLM).
    pub(super) ports: [Port; 2],
    pub(super) inputs: [InputSignal; N_INPUTS],
    /// Overlap \[m\] below which a Palmgren contact's clamped step may reach the separation
    /// ([`MeshCoupling::separation_bound`]): `sqrt(rtol)` of the length scale (0: no bound).
    pub(super) g_sep: f64,
}

/// Everything derived from `(mode, t, y)`.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Eval {
    pub(super) e: f64,
    pub(super) e_dot: f64,
    pub(super) x: f64,
    pub(super) x_dot: f64,
    pub(super) phase_dot: f64,
    pub(super) k: f64,
    pub(super) dk: f64,
    pub(super) g: f64,
    /// Spring energy \[J\] (`k g^2/2` but for stiffness model 7).
    pub(super) u: f64,
    pub(super) f: f64,
    pub(super) tau_a: f64,
    pub(super) tau_b: f64,
    pub(super) w_b: f64,
    pub(super) a_a: f64,
    pub(super) a_b: f64,
    pub(super) dd_delta: f64,
    /// Bearing accelerations and damper power (flexible bearings only).
    pub(super) a_y1: f64,
    pub(super) a_y2: f64,
    pub(super) p_bearings: f64,
    /// Work rate of a moving backlash on the spring (issue 8, time-varying backlash).
    pub(super) p_backlash: f64,
    /// Loss power of the mesh friction and the drag \[W\], and the friction force \[N\].
    pub(super) p_loss: f64,
    pub(super) friction: f64,
}

impl Mesh {
    #[inline]
    pub(super) fn theta<const K: usize>(&self, t: f64, y: &St<K>) -> (f64, f64) {
        self.mesh.theta(t, y[PHI], y[W])
    }

    #[inline]
    pub(super) fn phase<const K: usize>(&self, t: f64, y: &St<K>) -> f64 {
        self.mesh.phase(t, y[PHI], y[W])
    }

    /// Kinematics of the mesh: with flexible bearings it sees `delta + y1 - y2` (Korka and Mituletu 2014
    /// eq. 17); with rigid ones `delta` itself (the same arithmetic as before bearings).
    #[inline]
    pub(super) fn kin<const K: usize>(&self, t: f64, y: &St<K>) -> Kin {
        if has_bearings(K) {
            let d = y[DELTA] + (y[Y1] - y[Y2]);
            let dd = y[DDELTA] + (y[DY1] - y[DY2]);
            self.mesh.kin(t, y[PHI], y[W], d, dd)
        } else {
            self.mesh.kin(t, y[PHI], y[W], y[DELTA], y[DDELTA])
        }
    }

    #[inline]
    pub(super) fn eval<const K: usize>(&self, mode: &Mode, t: f64, y: &St<K>) -> Eval {
        let kin = self.kin(t, y);
        let MeshForce {
            k,
            dk,
            g,
            u,
            f,
            p_backlash,
        } = self.mesh.force(mode, &kin);
        let w_b = (self.rb_a * y[W] - y[DDELTA]) * self.inv_rb_b;
        let tau_a = self.ports[0].torque(&self.inputs, t, y[W]);
        let tau_b = self.ports[1].torque(&self.inputs, t, w_b);
        let (a_a, a_b, p_loss, friction) = if self.mesh.has_losses() {
            // Mesh torques with friction, and the drag ([`MeshCoupling::transmit`]).
            let tr = self
                .mesh
                .transmit(mode, &kin, f, self.rb_a, y[W], self.rb_b, w_b);
            let dr = self.mesh.drag(y[W], w_b);
            (
                (tau_a + tr.tau_a + dr.tau_a) * self.inv_j_a,
                (tau_b + tr.tau_b + dr.tau_b) * self.inv_j_b,
                tr.loss + dr.loss,
                tr.friction,
            )
        } else {
            (
                (tau_a - self.rb_a * f) * self.inv_j_a,
                (tau_b + self.rb_b * f) * self.inv_j_b,
                0.0,
                0.0,
            )
        };
        let dd_delta = self.rb_a * a_a - self.rb_b * a_b;
        let (mut a_y1, mut a_y2, mut p_bearings) = (0.0, 0.0, 0.0);
        if has_bearings(K) {
            if let Some([ba, bb]) = &self.bearings {
                a_y1 = ba.acceleration(-f, y[Y1], y[DY1]);
                a_y2 = bb.acceleration(f, y[Y2], y[DY2]);
                p_bearings = ba.dissipation(y[DY1]) + bb.dissipation(y[DY2]);
            }
        }
        Eval {
            e: kin.e,
            e_dot: kin.e_dot,
            x: kin.x,
            x_dot: kin.x_dot,
            phase_dot: kin.phase_dot,
            k,
            dk,
            g,
            u,
            f,
            tau_a,
            tau_b,
            w_b,
            a_a,
            a_b,
            dd_delta,
            a_y1,
            a_y2,
            p_bearings,
            p_backlash,
            p_loss,
            friction,
        }
    }

    pub(super) fn derivatives<const K: usize>(&self, y: &St<K>, v: &Eval) -> St<K> {
        let p_in = v.tau_a * y[W] + v.tau_b * v.w_b;
        let p_diss = (v.f - v.k * v.g) * v.x_dot;
        let p_exc = -v.f * v.e_dot + 0.5 * v.dk * v.phase_dot * v.g * v.g + v.p_backlash;
        let mut d = St::<K>::zeros();
        for (i, x) in [y[W], v.a_a, y[DDELTA], v.dd_delta, p_in, p_diss, p_exc]
            .into_iter()
            .enumerate()
        {
            d[i] = x;
        }
        if has_bearings(K) {
            d[E_DISS] += v.p_bearings;
            (d[Y1], d[DY1], d[Y2], d[DY2]) = (y[DY1], v.a_y1, y[DY2], v.a_y2);
        }
        if has_loss(K) {
            d[K - 1] = v.p_loss;
        }
        d
    }

    /// Kinetic and spring energy of the bearing masses \[J\] (0 with rigid bearings).
    pub(super) fn bearing_energy<const K: usize>(&self, y: &St<K>) -> f64 {
        match (&self.bearings, has_bearings(K)) {
            (Some([ba, bb]), true) => {
                0.5 * (ba.m * y[DY1] * y[DY1]
                    + bb.m * y[DY2] * y[DY2]
                    + ba.c * y[Y1] * y[Y1]
                    + bb.c * y[Y2] * y[Y2])
            }
            _ => 0.0,
        }
    }

    /// `(force, displacement)` of the pinion and the wheel bearing (zeros when rigid).
    pub(super) fn bearing_outputs<const K: usize>(&self, y: &St<K>) -> [f64; 4] {
        match (&self.bearings, has_bearings(K)) {
            (Some([ba, bb]), true) => [
                ba.force(y[Y1], y[DY1]),
                y[Y1],
                bb.force(y[Y2], y[DY2]),
                y[Y2],
            ],
            _ => [0.0; 4],
        }
    }

    pub(super) fn consistent_mode<const K: usize>(
        &self,
        prev: Option<&Mode>,
        t: f64,
        y: &St<K>,
    ) -> Mode {
        self.mesh.consistent_mode(prev, &self.kin(t, y))
    }

    pub(super) fn mode_is_valid<const K: usize>(&self, m: &Mode, t: f64, y: &St<K>) -> bool {
        self.mesh.mode_is_valid(m, self.phase(t, y))
    }

    /// Fastest time scale of the model at `(t, y)` \[s\] and the parameter that sets it
    /// ([`MeshCoupling::time_scale`] at the reduced mass). Sizes the step budget of a doStep
    /// and is checked against [`MIN_TIME_SCALE`] at initialization.
    /// With flexible bearings also the bearing periods `2 pi sqrt(m_i/(c_i + k_max))` (the
    /// bearing mass between its bearing and the mesh spring) and time constants `m_i/d_i`.
    pub(super) fn time_scale<const K: usize>(&self, t: f64, y: &St<K>) -> (f64, &'static str) {
        let m_red = 1.0 / self.inv_m;
        let th_dot = self.theta(t, y).1;
        let mesh = self
            .mesh
            .time_scale(m_red, th_dot, "w_a_start", &|m| name(MESH_MAP.vr(m)));
        // TLM flanges: the line impedance damps each body with the time constant J/Zc.
        let flanges = [
            (
                self.ports[0].time_constant(&self.inputs, t, self.j_a),
                name(vr::ZC_A),
            ),
            (
                self.ports[1].time_constant(&self.inputs, t, self.j_b),
                name(vr::ZC_B),
            ),
        ];
        let mesh = flanges
            .into_iter()
            .fold(mesh, |a, c| if c.0 < a.0 { c } else { a });
        let Some([ba, bb]) = &self.bearings else {
            return mesh;
        };
        let k = self.k_ref();
        let tau = std::f64::consts::TAU;
        [
            (tau * (ba.m / (ba.c + k)).sqrt(), "bearing_a.m"),
            (ba.m / ba.d, "bearing_a.d"),
            (tau * (bb.m / (bb.c + k)).sqrt(), "bearing_b.m"),
            (bb.m / bb.d, "bearing_b.d"),
        ]
        .into_iter()
        .filter(|c| !c.0.is_nan())
        .fold(mesh, |a, c| if c.0 < a.0 { c } else { a })
    }

    pub(super) fn k_ref(&self) -> f64 {
        self.mesh.k_ref()
    }
}

crate::driven_by_field!(Mesh, ports);

/// The rigid-bearing system (`K = 7`) and the flexible-bearing one (`K = 11`), each with
/// `loss.energy` (`K = 8`, `12`).
impl<const K: usize> System<K> for Mesh {
    type Mode = Mode;

    #[inline]
    fn rhs(&self, mode: &Mode, t: f64, y: &St<K>) -> St<K> {
        let v = self.eval(mode, t, y);
        self.derivatives(y, &v)
    }

    /// The mesh's oriented indicators ([`MeshCoupling::indicators`]).
    fn indicators(&self, mode: &Mode, t: f64, y: &St<K>, out: &mut [f64; MAX_INDICATORS]) -> usize {
        let mut n = 0;
        self.mesh.indicators(mode, &self.kin(t, y), out, &mut n);
        n
    }

    fn interior_samples(&self, mode: &Mode) -> usize {
        self.mesh.interior_samples(mode)
    }

    /// Palmgren's contact ([`crate::integrator::System::checks_event_steps`]).
    fn checks_event_steps(&self, _mode: &Mode) -> bool {
        self.mesh.palmgren
    }

    fn step_bound(&self, mode: &Mode, t: f64, y: &St<K>) -> f64 {
        let b = self
            .mesh
            .step_bound(mode, self.theta(t, y).1)
            .min(self.mesh.noise_step_bound(t));
        if self.mesh.palmgren {
            b.min(
                self.mesh
                    .separation_bound(mode, &self.kin(t, y), self.g_sep),
            )
        } else {
            b
        }
    }

    fn on_event(&self, mode: &Mode, _fired: usize, t: f64, y: &mut St<K>) -> Mode {
        let kin = self.kin(t, y);
        let m = self.mesh.consistent_mode(Some(mode), &kin);
        if m.seg != mode.seg {
            // The spring energy jump at a stiffness discontinuity is work of the excitation.
            y[E_EXC] += self.mesh.energy_jump(mode, &m, &kin);
        }
        m
    }
}
