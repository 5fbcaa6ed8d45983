//! The drive as an ODE system with delays: connections, bodies, the right-hand side, event
//! indicators and time scales ([`crate::integrator::System`]).
use super::*;

/// A connection between DOF `k` and DOF `k + 1` (the relative coordinate of DOF `k + 1`).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub(super) enum Conn {
    /// Shaft `shaft` (0-based), massless: `T = c q + d q'`.
    Massless { shaft: usize, c: f64, d: f64 },
    /// Shaft `shaft`, wave method: history `line`, damper `d`.
    Wave { shaft: usize, line: usize, d: f64 },
    /// Mesh of stage `stage` (0-based).
    Mesh { stage: usize, rb_a: f64, rb_b: f64 },
    /// Planetary stage `stage` (0-based), `Train::planetary[p]`: the chain coordinate
    /// `q = rb_a phi_k - rb_b phi_k+1` is `+-sigma` ([`super::planetary`]).
    Planetary {
        stage: usize,
        rb_a: f64,
        rb_b: f64,
        p: usize,
    },
}

/// The drive: parameters, wave histories and current inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Train {
    pub(super) n_stages: usize,
    /// Connections in chain order; `conns.len() + 1` DOFs.
    pub(super) conns: Vec<Conn>,
    /// Inertia of each DOF \[kg.m2\] and its inverse.
    pub(super) j_dof: Vec<f64>,
    pub(super) inv_j: Vec<f64>,
    /// Each body's DOF (bodies: motor, pinion 1, wheel 1, ..., load) and inertia.
    pub(super) dof_of: Vec<usize>,
    pub(super) j_body: Vec<f64>,
    /// Shafts: kind and damper.
    pub(super) shafts: Vec<ShaftSpec>,
    /// The mesh laws: one per stage (a planetary stage's: planet 1's sun mesh), then the
    /// other meshes of the planetary stages' planets.
    pub(super) meshes: Vec<MeshCoupling>,
    /// Each mesh's block: `(stage, ring mesh)`.
    pub(super) blocks: Vec<(usize, bool)>,
    /// The planetary stages.
    pub(super) planetary: Vec<PlanetStage>,
    /// DOF of each stage's pinion (a planetary stage's input member).
    pub(super) pinion_dof: Vec<usize>,
    pub(super) motor: Option<Electrics>,
    pub(super) law: LoadLaw,
    pub(super) kinks: Vec<f64>,
    pub(super) lines: RefCell<Vec<WaveHistory>>,
    /// The couplings of the motor and the load flange (torque or TLM).
    pub(super) ports: [Port; 2],
    pub(super) inputs: [InputSignal; N_INPUTS],
    /// The state of `loss.energy`: the first one the chain leaves unused, or [`LOSS_STATE`]
    /// of the `NL`-state system if it uses all `N`; [`NO_LOSS_STATE`] without losses.
    pub(super) loss_state: usize,
}

crate::driven_by_field!(Train, ports);

/// Discrete state: the mesh modes and the segment between kinks of the load law.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrainMode {
    pub(super) mesh: [Mode; MAX_MESHES],
    pub(super) load_seg: usize,
}

/// Everything derived from `(mode, t, y)`.
#[derive(Clone, Debug)]
pub(super) struct Eval {
    pub(super) phi: [f64; MAX_BODIES],
    pub(super) w: [f64; MAX_BODIES],
    pub(super) alpha: [f64; MAX_BODIES],
    /// Torque the connection applies to its left and right DOF.
    pub(super) conn_tau: [(f64, f64); MAX_BODIES],
    /// Kinematics of each stage's mesh (a planetary stage's: planet 1's sun mesh).
    pub(super) kin: [Option<Kin>; MAX_STAGES],
    /// Each stage's mesh force (a planetary stage's: the sum of its sun-mesh forces).
    pub(super) force: [f64; MAX_STAGES],
    /// Every mesh's force.
    pub(super) mforce: [f64; MAX_MESHES],
    /// Each stage's loss power (mesh friction and drag) \[W\] and mesh friction force \[N\]
    /// ([`MeshCoupling::transmit`], [`MeshCoupling::drag`]; a planetary stage's: all its
    /// meshes' loss and its sun meshes' friction, [`PlanetStage::losses`]; 0 without losses),
    /// and the sum of the loss powers.
    pub(super) loss: [f64; MAX_STAGES],
    pub(super) friction: [f64; MAX_STAGES],
    pub(super) p_loss: f64,
    /// Accelerations of the planets' coordinates `delta_sn''`, planet by planet.
    pub(super) pdd: [f64; MAX_DT_PLANETS],
    pub(super) tau_el: f64,
    pub(super) i_s: f64,
    pub(super) tau_law: f64,
    pub(super) psi_rates: [f64; 4],
}

impl Train {
    pub(super) fn n_dof(&self) -> usize {
        self.conns.len() + 1
    }

    /// Whether some stage has mesh friction or gear losses: the system then integrates
    /// `loss.energy` too ([`Train::loss_state`]).
    pub(super) fn has_losses(&self) -> bool {
        self.meshes.iter().any(|m| m.has_losses())
    }

    /// Where `loss.energy` goes ([`Train::loss_state`]): after the relative coordinates of
    /// the chain's connections, or in the motor's flux states without the built-in motor;
    /// with planetary stages after the planets' states (`NW`, none left with 8 planets:
    /// `NW` itself, which [`super::build`] refuses), else in the `NL`-state system.
    pub(super) fn choose_loss_state(&self) -> usize {
        if !self.has_losses() {
            NO_LOSS_STATE
        } else if 2 * self.n_dof() < PSI {
            2 * self.n_dof()
        } else if self.motor.is_none() {
            PSI
        } else if !self.planetary.is_empty() {
            PL_STATE + 2 * self.planetary.iter().map(|p| p.n).sum::<usize>()
        } else {
            LOSS_STATE
        }
    }

    /// `loss.energy` \[J\] in the (padded) state `y` (0 without losses).
    pub(super) fn loss_energy<const S: usize>(&self, y: &SVector<f64, S>) -> f64 {
        if self.loss_state < S {
            y[self.loss_state]
        } else {
            0.0
        }
    }

    /// Absolute angles and speeds of the DOFs from the state.
    #[inline]
    pub(super) fn kinematics<const S: usize>(
        &self,
        y: &SVector<f64, S>,
    ) -> ([f64; MAX_BODIES], [f64; MAX_BODIES]) {
        let mut phi = [0.0; MAX_BODIES];
        let mut w = [0.0; MAX_BODIES];
        phi[0] = y[0];
        w[0] = y[1];
        for (k, c) in self.conns.iter().enumerate() {
            let (q, qd) = (y[2 + 2 * k], y[3 + 2 * k]);
            match *c {
                Conn::Mesh { rb_a, rb_b, .. } | Conn::Planetary { rb_a, rb_b, .. } => {
                    phi[k + 1] = (rb_a * phi[k] - q) / rb_b;
                    w[k + 1] = (rb_a * w[k] - qd) / rb_b;
                }
                _ => {
                    phi[k + 1] = phi[k] + q;
                    w[k + 1] = w[k] + qd;
                }
            }
        }
        (phi, w)
    }

    pub(super) fn psi<const S: usize>(y: &SVector<f64, S>) -> [f64; 4] {
        [y[PSI], y[PSI + 1], y[PSI + 2], y[PSI + 3]]
    }

    #[inline]
    pub(super) fn eval<const S: usize>(
        &self,
        mode: &TrainMode,
        t: f64,
        y: &SVector<f64, S>,
    ) -> Eval {
        let (phi, w) = self.kinematics(y);
        let nd = self.n_dof();
        let mut tau = [0.0; MAX_BODIES];
        let mut conn_tau = [(0.0, 0.0); MAX_BODIES];
        let mut kin = [None; MAX_STAGES];
        let mut force = [0.0; MAX_STAGES];
        let mut mforce = [0.0; MAX_MESHES];
        let (mut loss, mut friction, mut p_loss) = ([0.0; MAX_STAGES], [0.0; MAX_STAGES], 0.0);
        let mut tau_p = [0.0; MAX_DT_PLANETS];
        let (mut tau_el, mut i_s, mut psi_rates) = (0.0, 0.0, [0.0; 4]);
        if let Some(el) = &self.motor {
            let e = el.eval(
                &Self::psi(y),
                w[0],
                self.inputs[2].at(t),
                self.inputs[3].at(t),
            );
            (tau_el, i_s, psi_rates) = (e.torque, e.i_s, e.rates);
        }
        tau[0] += tau_el + self.ports[0].torque(&self.inputs, t, w[0]);
        let tau_law = self.law.torque(t, w[nd - 1]);
        tau[nd - 1] += tau_law + self.ports[1].torque(&self.inputs, t, w[nd - 1]);
        let lines = self.lines.borrow();
        for (k, c) in self.conns.iter().enumerate() {
            let (q, qd) = (y[2 + 2 * k], y[3 + 2 * k]);
            let (left, right) = match *c {
                Conn::Massless { c, d, .. } => {
                    let t_s = c * q + d * qd;
                    (t_s, -t_s)
                }
                Conn::Wave { line, d, .. } => {
                    let (t0, tl) = lines[line].end_torques(t, w[k], w[k + 1]);
                    (t0 + d * qd, -(tl + d * qd))
                }
                Conn::Mesh {
                    stage, rb_a, rb_b, ..
                } => {
                    let m = &self.meshes[stage];
                    let md = &mode.mesh[stage];
                    let kn = m.kin(t, phi[k], w[k], q, qd);
                    let f = m.force(md, &kn).f;
                    kin[stage] = Some(kn);
                    force[stage] = f;
                    mforce[stage] = f;
                    if m.has_losses() {
                        // The mesh torques with friction, and the drag of pinion and wheel.
                        let tr = m.transmit(md, &kn, f, rb_a, w[k], rb_b, w[k + 1]);
                        let dr = m.drag(w[k], w[k + 1]);
                        loss[stage] = tr.loss + dr.loss;
                        friction[stage] = tr.friction;
                        p_loss += loss[stage];
                        (tr.tau_a + dr.tau_a, tr.tau_b + dr.tau_b)
                    } else {
                        (-rb_a * f, rb_b * f)
                    }
                }
                Conn::Planetary { stage, p, .. } => {
                    let ps = &self.planetary[p];
                    let (ks, kc) = ps.members(k);
                    let exc = ps.excitations((phi[ks], w[ks]), (phi[kc], w[kc]));
                    let sig = (ps.sigma(q), ps.sigma(qd));
                    let mut f = [(0.0, 0.0); MAX_PLANETS];
                    let mut lost = [PlanetLosses::default(); MAX_PLANETS];
                    let lossy = ps.has_losses(&self.meshes);
                    let (w_s, w_c) = (w[ks], w[kc]);
                    for (n, fn_) in f.iter_mut().enumerate().take(ps.n) {
                        let (kns, knr) = ps.kins(&self.meshes, t, &exc, sig, y, n);
                        let (is, ir) = (ps.sun[n], ps.ring[n]);
                        let fs = self.meshes[is].force(&mode.mesh[is], &kns).f;
                        let fr = self.meshes[ir].force(&mode.mesh[ir], &knr).f;
                        if n == 0 {
                            kin[stage] = Some(kns);
                        }
                        (mforce[is], mforce[ir]) = (fs, fr);
                        force[stage] += fs;
                        *fn_ = (fs, fr);
                        if lossy {
                            let w_n = ps.planet_speed(y, n, w_s - w_c);
                            let l = ps.losses(
                                &self.meshes,
                                &mode.mesh,
                                (&kns, &knr),
                                (fs, fr),
                                n,
                                w_s,
                                w_c,
                                w_n,
                            );
                            loss[stage] += l.loss;
                            friction[stage] += l.friction;
                            p_loss += l.loss;
                            lost[n] = l;
                        }
                    }
                    let mut tq = ps.torques(&f[..ps.n]);
                    if lossy {
                        for (n, l) in lost.iter().enumerate().take(ps.n) {
                            tq.tau_s += l.tau_s;
                            tq.tau_c += l.tau_c;
                            tq.tau_p[n] += l.tau_p;
                        }
                    }
                    tau_p[ps.planet0..ps.planet0 + ps.n].copy_from_slice(&tq.tau_p[..ps.n]);
                    if ps.sun_input {
                        (tq.tau_s, tq.tau_c)
                    } else {
                        (tq.tau_c, tq.tau_s)
                    }
                }
            };
            conn_tau[k] = (left, right);
            tau[k] += left;
            tau[k + 1] += right;
        }
        let mut alpha = [0.0; MAX_BODIES];
        for d in 0..nd {
            alpha[d] = tau[d] * self.inv_j[d];
        }
        let mut pdd = [0.0; MAX_DT_PLANETS];
        for (ps, c) in self.planetary.iter().zip(self.planetary_conns()) {
            let (ks, kc) = ps.members(c);
            let [rbs, rbp, _, _] = ps.rb;
            let rel = rbs * (alpha[ks] - alpha[kc]) - rbp * alpha[kc];
            for n in ps.planet0..ps.planet0 + ps.n {
                pdd[n] = rel + rbp * tau_p[n] / ps.j_p;
            }
        }
        Eval {
            phi,
            w,
            alpha,
            conn_tau,
            kin,
            force,
            mforce,
            loss,
            friction,
            p_loss,
            pdd,
            tau_el,
            i_s,
            tau_law,
            psi_rates,
        }
    }

    pub(super) fn derivatives<const S: usize>(
        &self,
        y: &SVector<f64, S>,
        v: &Eval,
    ) -> SVector<f64, S> {
        let mut dy = SVector::<f64, S>::zeros();
        dy[0] = y[1];
        dy[1] = v.alpha[0];
        for (k, c) in self.conns.iter().enumerate() {
            dy[2 + 2 * k] = y[3 + 2 * k];
            dy[3 + 2 * k] = match *c {
                Conn::Mesh { rb_a, rb_b, .. } | Conn::Planetary { rb_a, rb_b, .. } => {
                    rb_a * v.alpha[k] - rb_b * v.alpha[k + 1]
                }
                _ => v.alpha[k + 1] - v.alpha[k],
            };
        }
        for ps in &self.planetary {
            for n in 0..ps.n {
                let i = ps.state0 + 2 * n;
                dy[i] = y[i + 1];
                dy[i + 1] = v.pdd[ps.planet0 + n];
            }
        }
        if self.motor.is_some() {
            for i in 0..4 {
                dy[PSI + i] = v.psi_rates[i];
            }
        }
        if self.loss_state < S {
            dy[self.loss_state] = v.p_loss;
        }
        dy
    }

    /// The chain connection of each planetary stage, in `self.planetary`'s order.
    pub(super) fn planetary_conns(&self) -> impl Iterator<Item = usize> + '_ {
        self.conns
            .iter()
            .enumerate()
            .filter_map(|(k, c)| matches!(c, Conn::Planetary { .. }).then_some(k))
    }

    /// Kinematics of every mesh at `(t, y)`.
    pub(super) fn mesh_kin<const S: usize>(
        &self,
        t: f64,
        y: &SVector<f64, S>,
    ) -> [Option<Kin>; MAX_MESHES] {
        let (phi, w) = self.kinematics(y);
        let mut out = [None; MAX_MESHES];
        for (k, c) in self.conns.iter().enumerate() {
            match *c {
                Conn::Mesh { stage, .. } => {
                    out[stage] =
                        Some(self.meshes[stage].kin(t, phi[k], w[k], y[2 + 2 * k], y[3 + 2 * k]));
                }
                Conn::Planetary { p, .. } => {
                    let ps = &self.planetary[p];
                    let (ks, kc) = ps.members(k);
                    let exc = ps.excitations((phi[ks], w[ks]), (phi[kc], w[kc]));
                    let sig = (ps.sigma(y[2 + 2 * k]), ps.sigma(y[3 + 2 * k]));
                    for n in 0..ps.n {
                        let (a, b) = ps.kins(&self.meshes, t, &exc, sig, y, n);
                        out[ps.sun[n]] = Some(a);
                        out[ps.ring[n]] = Some(b);
                    }
                }
                _ => {}
            }
        }
        out
    }

    /// Excitation speed of every mesh (a spur mesh's: its pinion's speed).
    pub(super) fn mesh_rates(&self, w: &[f64; MAX_BODIES]) -> [f64; MAX_MESHES] {
        let mut out = [0.0; MAX_MESHES];
        for (i, d) in self.pinion_dof.iter().enumerate() {
            out[i] = w[*d];
        }
        for (ps, k) in self.planetary.iter().zip(self.planetary_conns()) {
            let (ks, kc) = ps.members(k);
            let exc = ps.excitations((0.0, w[ks]), (0.0, w[kc]));
            for n in 0..ps.n {
                out[ps.sun[n]] = exc[0].1;
                out[ps.ring[n]] = exc[1].1;
            }
        }
        out
    }

    pub(super) fn consistent_mode<const S: usize>(
        &self,
        prev: Option<&TrainMode>,
        t: f64,
        y: &SVector<f64, S>,
    ) -> TrainMode {
        let kin = self.mesh_kin(t, y);
        let mut m = prev.copied().unwrap_or(TrainMode {
            mesh: [Mode {
                contact: crate::physics::backlash::Contact::TwoFlank,
                regime: crate::physics::mesh_force::Regime::Full,
                seg: 0,
                impacts: 0,
                v_impact: 0.0,
                fseg: 0,
            }; MAX_MESHES],
            load_seg: 0,
        });
        for (i, mesh) in self.meshes.iter().enumerate() {
            let kn = kin[i].as_ref().expect("every stage has a mesh connection");
            m.mesh[i] = mesh.consistent_mode(prev.map(|p| &p.mesh[i]), kn);
        }
        m.load_seg = self.kinks.partition_point(|&k| k <= t);
        m
    }

    pub(super) fn mode_is_valid<const S: usize>(
        &self,
        m: &TrainMode,
        t: f64,
        y: &SVector<f64, S>,
    ) -> bool {
        let kin = self.mesh_kin(t, y);
        let meshes_ok = self
            .meshes
            .iter()
            .enumerate()
            .all(|(i, mesh)| kin[i].is_some_and(|k| mesh.mode_is_valid(&m.mesh[i], k.phase)));
        let unused_ok = m.mesh[self.meshes.len()..]
            .iter()
            .all(|md| md.seg == 0 && md.impacts == 0);
        meshes_ok && unused_ok && m.load_seg <= self.kinks.len()
    }

    /// Fastest time scale \[s\] and the parameter that sets it: each mesh's
    /// ([`MeshCoupling::time_scale`] with the reduced mass of its two DOFs), each massless
    /// shaft's period `2 pi sqrt(J_min/c)`, each wave shaft's travel time and `J_min/Z`, each
    /// damper's `J_min/d`, the supply period.
    pub(super) fn time_scale<const S: usize>(
        &self,
        t: f64,
        y: &SVector<f64, S>,
    ) -> (f64, &'static str) {
        let (_, w) = self.kinematics(y);
        let mut best = (f64::INFINITY, "");
        let mut take = |ts: f64, name: &'static str| {
            if ts < best.0 {
                best = (ts, name);
            }
        };
        // TLM flanges at the motor and the load: time constants J/Zc.
        let nd = self.n_dof();
        let ends = [(0, vr::MOTOR_ZC), (nd - 1, vr::LOAD_ZC)];
        for (port, (dof, zc)) in self.ports.iter().zip(ends) {
            take(
                port.time_constant(&self.inputs, t, self.j_dof[dof]),
                TABLE[zc as usize].name,
            );
        }
        for (k, c) in self.conns.iter().enumerate() {
            match *c {
                Conn::Mesh { stage, rb_a, rb_b } => {
                    let m_red =
                        crate::physics::reduced_mass(self.j_dof[k], rb_a, self.j_dof[k + 1], rb_b);
                    let map = mesh_map(stage + 1);
                    let (ts, var) = self.meshes[stage]
                        .time_scale(m_red, w[k], "w_start", &|m| TABLE[map.vr(m) as usize].name);
                    take(ts, var);
                }
                Conn::Planetary { stage, p, .. } => {
                    let ps = &self.planetary[p];
                    let (ks, kc) = ps.members(k);
                    let (m_s, m_r) = ps.effective_masses(self.j_dof[ks], self.j_dof[kc]);
                    let exc = ps.excitations((0.0, w[ks]), (0.0, w[kc]));
                    let (sun, ring) = (mesh_map(stage + 1), ring_map(stage + 1));
                    for n in 0..ps.n {
                        let (ts, var) =
                            self.meshes[ps.sun[n]].time_scale(m_s, exc[0].1, "w_start", &|m| {
                                TABLE[sun.vr(m) as usize].name
                            });
                        take(ts, var);
                        let (ts, var) =
                            self.meshes[ps.ring[n]].time_scale(m_r, exc[1].1, "w_start", &|m| {
                                TABLE[ring.vr(m) as usize].name
                            });
                        take(ts, var);
                    }
                }
                Conn::Massless { shaft, c, d } => {
                    let j = self.j_dof[k].min(self.j_dof[k + 1]);
                    let base = shaft_base(shaft + 1);
                    take(TAU * (j / c).sqrt(), TABLE[(base + 1) as usize].name);
                    take(j / d, TABLE[(base + 2) as usize].name);
                }
                Conn::Wave { shaft, line, d } => {
                    let (td, z) = {
                        let l = &self.lines.borrow()[line];
                        (l.td, l.z)
                    };
                    let base = shaft_base(shaft + 1);
                    take(td, TABLE[(base + 5) as usize].name);
                    // The line's impedance and the damper act on the lighter end body as
                    // dampers: time constants J/Z and J/d.
                    let j = self.j_dof[k].min(self.j_dof[k + 1]);
                    take(j / z, TABLE[(base + 6) as usize].name);
                    take(j / d, TABLE[(base + 2) as usize].name);
                }
            }
        }
        if let Some(el) = &self.motor {
            take(TAU / el.w_rated, "motor.f_rated");
        }
        best
    }

    /// Records the waves of every wave shaft on their grids inside `[t0, t1]`.
    pub(super) fn record<const S: usize>(&self, t1: f64, y: &dyn Fn(f64) -> SVector<f64, S>) {
        let mut lines = self.lines.borrow_mut();
        for (k, c) in self.conns.iter().enumerate() {
            if let Conn::Wave { line, .. } = *c {
                let h = &mut lines[line];
                for j in h.pending(t1) {
                    let (_, w) = self.kinematics(&y(h.time(j)));
                    h.record(j, w[k], w[k + 1]);
                }
            }
        }
    }
}

impl<const S: usize> System<S> for Train {
    type Mode = TrainMode;

    #[inline]
    fn rhs(&self, mode: &TrainMode, t: f64, y: &SVector<f64, S>) -> SVector<f64, S> {
        let v = self.eval(mode, t, y);
        self.derivatives(y, &v)
    }

    /// Every mesh's indicators ([`MeshCoupling::indicators`]), then the next kink of the
    /// load law.
    fn indicators(
        &self,
        mode: &TrainMode,
        t: f64,
        y: &SVector<f64, S>,
        out: &mut [f64; MAX_INDICATORS],
    ) -> usize {
        let kin = self.mesh_kin(t, y);
        let mut n = 0;
        for (i, mesh) in self.meshes.iter().enumerate() {
            if let Some(k) = &kin[i] {
                mesh.indicators(&mode.mesh[i], k, out, &mut n);
            }
        }
        if let Some(&k) = self.kinks.get(mode.load_seg) {
            out[n] = k - t;
            n += 1;
        }
        n
    }

    fn interior_samples(&self, mode: &TrainMode) -> usize {
        self.meshes
            .iter()
            .enumerate()
            .map(|(i, m)| m.interior_samples(&mode.mesh[i]))
            .max()
            .unwrap_or(0)
    }

    /// Palmgren's contact on some stage ([`crate::integrator::System::checks_event_steps`]).
    fn checks_event_steps(&self, _mode: &TrainMode) -> bool {
        self.meshes.iter().any(|m| m.palmgren)
    }

    /// The meshes' bounds at their pinion speeds (and random-backlash grids) and the wave
    /// shafts' `T_d - 4 dt`.
    fn step_bound(&self, mode: &TrainMode, t: f64, y: &SVector<f64, S>) -> f64 {
        let (_, w) = self.kinematics(y);
        let rates = self.mesh_rates(&w);
        let mut b = f64::INFINITY;
        for (i, m) in self.meshes.iter().enumerate() {
            b = b
                .min(m.step_bound(&mode.mesh[i], rates[i]))
                .min(m.noise_step_bound(t));
        }
        for l in self.lines.borrow().iter() {
            b = b.min(l.step_bound());
        }
        b
    }

    fn on_event(
        &self,
        mode: &TrainMode,
        _fired: usize,
        t: f64,
        y: &mut SVector<f64, S>,
    ) -> TrainMode {
        self.consistent_mode(Some(mode), t, y)
    }

    fn accepted(&self, _mode: &TrainMode, _t0: f64, t1: f64, y: &dyn Fn(f64) -> SVector<f64, S>) {
        if !self.lines.borrow().is_empty() {
            self.record(t1, y);
        }
    }

    fn rolled_back(&self, t: f64) {
        for l in self.lines.borrow_mut().iter_mut() {
            l.truncate(t);
        }
    }
}
