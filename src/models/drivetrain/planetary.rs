//! Planetary stages in the chain (`stage[i].type = 2`): a planetary set with the ring held,
//! sun and carrier two chain members, `N` equally spaced single planets, every mesh the shared
//! mesh law ([`crate::models::mesh`]) with the phasing of [`crate::models::planetary`] (the
//! same as PlanetaryStage's).
//!
//! Coordinates (PlanetaryStage's, [`crate::models::planetary_stage::set`], with `phi_r = 0`):
//! relative to the carrier `q_s = phi_s - phi_c`, `q_n = phi_n - phi_c`;
//! * `delta_sn = rb_s q_s + rb_p q_n` (sun mesh of planet `n`), a state with its rate;
//! * `delta_rn = -rb_r phi_c - rb_p q_n = sigma - delta_sn` (ring mesh);
//! * `sigma = rb_s phi_s - (rb_s + rb_r) phi_c`, the same for every planet (Willis' equation
//!   `sigma = 0` with stiff meshes: `w_s/w_c = 1 + z_r/z_s`), is the chain's relative
//!   coordinate of the stage, `q = rb_a phi_in - rb_b phi_out` as a spur mesh's: sun in,
//!   `(rb_a, rb_b) = (rb_s, rb_s + rb_r)` and `q = sigma`; carrier in,
//!   `(rb_a, rb_b) = (rb_s + rb_r, rb_s)` and `q = -sigma`.
//!
//! Forces `F = k(phase) g(x) + damping`, `x = delta - e` act with `-F d(delta)/d(phi)` on each
//! rotation: sun `-rb_s F_sn`, carrier `(rb_s + rb_p) F_sn + (rb_r - rb_p) F_rn`, planet
//! `rb_p (F_rn - F_sn)`; the ring's reaction goes to the housing. The absolute inertias are
//! diagonal (`J_s`, `J_c* = J_c + N m_p r_c^2`, `J_p`: the planet masses move with the
//! carrier at the planet-centre radius `r_c`), so the chain's accelerations follow as
//! for the other members and `delta_sn'' = rb_s (a_s - a_c) + rb_p (a_n - a_c)`. Excitation
//! angles (PlanetaryStage's): the sun meshes' `q_s`, the ring meshes' `phi_c z_r/z_p` (the
//! planet's rotation relative to the carrier in the sense it meshes with the held ring), so
//! every mesh runs at the mesh frequency `z_s (w_s - w_c) = z_r w_c`.
use super::equilibrium::StageStatics;
use super::*;

/// One planetary stage of the chain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct PlanetStage {
    /// Stage (0-based).
    pub stage: usize,
    pub n: usize,
    /// Sun on the motor side (else the carrier).
    pub sun_input: bool,
    /// Tooth numbers `[z_s, z_p, z_p, z_r]`.
    pub z: [f64; 4],
    /// Base radii `[rb_s, rb_p, rb_p, rb_r]` \[m\].
    pub rb: [f64; 4],
    /// Planet-centre radius \[m\].
    pub r_c: f64,
    pub j_p: f64,
    pub m_p: f64,
    /// State of planet 1's `delta_s1` (its rate the next); planet `n` at `state0 + 2 n`.
    pub state0: usize,
    /// Index of planet 1's coordinate among all planets of the drive (`Eval::pdd`).
    pub planet0: usize,
    /// Indices in `Train::meshes` of each planet's sun mesh and ring mesh.
    pub sun: Vec<usize>,
    pub ring: Vec<usize>,
}

/// A planetary stage's forces at one instant.
pub(super) struct StageForces {
    /// Torques on sun and carrier \[N.m\].
    pub tau_s: f64,
    pub tau_c: f64,
    /// Torque on each planet \[N.m\].
    pub tau_p: [f64; MAX_PLANETS],
}

/// What the losses of one planet's meshes add to the stage's lossless torques, and their
/// power ([`PlanetStage::losses`]).
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct PlanetLosses {
    /// Torques on sun, carrier and the planet beyond the lossless mesh torques \[N.m\].
    pub tau_s: f64,
    pub tau_c: f64,
    pub tau_p: f64,
    /// Loss power of both meshes and their members' drag \[W\].
    pub loss: f64,
    /// Friction force of the sun mesh \[N\] ([`crate::models::mesh::Transmit::friction`]).
    pub friction: f64,
}

impl PlanetStage {
    /// The losses of planet `n`'s sun and ring meshes at their forces `f = (F_sn, F_rn)`,
    /// the sun's and the carrier's absolute speeds `w_s`, `w_c` and the planet's speed
    /// relative to the carrier `w_n` \[rad/s\]. Each mesh transmits its force with its
    /// losses in the carrier frame ([`crate::models::planetary::transmit`], the ring mesh an
    /// internal pair), in PlanetaryStage's mesh senses
    /// ([`crate::models::planetary_stage::set::Set::members`]): the sun mesh's pinion is the
    /// sun (angle `q_s`), its wheel the planet (`-q_n`); the ring mesh's pinion the planet
    /// (`-q_n`), its wheel the held ring (`phi_c`). What each adds to the lossless `-rb_a F`,
    /// `+rb_b F` acts on the member, the carrier taking its negative (the ring's goes to the
    /// housing). Drag: the sun's on its absolute speed (from planet 1's sun mesh only, once
    /// for the stage), each planet's on its speed relative to the carrier (the reaction on
    /// the carrier pin) from both its meshes' rows, the held ring's none.
    #[allow(clippy::too_many_arguments)]
    pub fn losses(
        &self,
        meshes: &[MeshCoupling],
        modes: &[Mode],
        kins: (&Kin, &Kin),
        f: (f64, f64),
        n: usize,
        w_s: f64,
        w_c: f64,
        w_n: f64,
    ) -> PlanetLosses {
        use crate::models::planetary::transmit;
        let [rbs, rbp, _, rbr] = self.rb;
        let (is, ir) = (self.sun[n], self.ring[n]);
        let mut out = PlanetLosses::default();
        if meshes[is].has_losses() {
            let m = &meshes[is];
            let tr = transmit(m, false, &modes[is], kins.0, f.0, rbs, w_s - w_c, rbp, -w_n);
            let (da, db) = (tr.tau_a + rbs * f.0, tr.tau_b - rbp * f.0);
            let dr = m.drag(if n == 0 { w_s } else { 0.0 }, w_n);
            out.tau_s += da + dr.tau_a;
            out.tau_p += dr.tau_b - db;
            out.tau_c += db - da - dr.tau_b;
            out.loss += tr.loss + dr.loss;
            out.friction = tr.friction;
        }
        if meshes[ir].has_losses() {
            let m = &meshes[ir];
            let tr = transmit(m, true, &modes[ir], kins.1, f.1, rbp, -w_n, rbr, w_c);
            let (da, db) = (tr.tau_a + rbp * f.1, tr.tau_b - rbr * f.1);
            let dr = m.drag(w_n, 0.0);
            out.tau_p += dr.tau_a - da;
            out.tau_c += da + db - dr.tau_a;
            out.loss += tr.loss + dr.loss;
        }
        out
    }

    /// Whether any of the stage's meshes has losses.
    pub fn has_losses(&self, meshes: &[MeshCoupling]) -> bool {
        self.sun
            .iter()
            .chain(&self.ring)
            .any(|&i| meshes[i].has_losses())
    }

    /// Speed of planet `n` relative to the carrier \[rad/s\], `q_n' = (delta_sn' - rb_s
    /// q_s')/rb_p`, from its state and the sun's speed relative to the carrier `q_s'`.
    #[inline]
    pub fn planet_speed<const S: usize>(&self, y: &SVector<f64, S>, n: usize, qs_dot: f64) -> f64 {
        let [rbs, rbp, _, _] = self.rb;
        (y[self.state0 + 2 * n + 1] - rbs * qs_dot) / rbp
    }

    /// `(rb_a, rb_b)` of the chain coordinate `q = rb_a phi_in - rb_b phi_out`.
    pub fn chain_radii(&self) -> (f64, f64) {
        let (s, r) = (self.rb[0], self.rb[3]);
        if self.sun_input {
            (s, s + r)
        } else {
            (s + r, s)
        }
    }

    /// `(DOF of the sun, DOF of the carrier)` for the stage between DOFs `k` and `k + 1`.
    #[inline]
    pub fn members(&self, k: usize) -> (usize, usize) {
        if self.sun_input {
            (k, k + 1)
        } else {
            (k + 1, k)
        }
    }

    /// `sigma` (or its rate) from the chain coordinate `q`.
    #[inline]
    pub fn sigma(&self, q: f64) -> f64 {
        if self.sun_input {
            q
        } else {
            -q
        }
    }

    /// Excitation `(theta, theta')` of the sun meshes (`q_s`) and of the ring meshes
    /// (`phi_c z_r/z_p`) from the sun's and the carrier's angle and speed.
    #[inline]
    pub fn excitations(&self, s: (f64, f64), c: (f64, f64)) -> [(f64, f64); 2] {
        let g = self.z[3] / self.z[1];
        [(s.0 - c.0, s.1 - c.1), (c.0 * g, c.1 * g)]
    }

    /// Kinematics of planet `n`'s sun and ring meshes.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub fn kins<const S: usize>(
        &self,
        meshes: &[MeshCoupling],
        t: f64,
        exc: &[(f64, f64); 2],
        sig: (f64, f64),
        y: &SVector<f64, S>,
        n: usize,
    ) -> (Kin, Kin) {
        let (d, dd) = (y[self.state0 + 2 * n], y[self.state0 + 2 * n + 1]);
        let ks = meshes[self.sun[n]].kin(t, exc[0].0, exc[0].1, d, dd);
        let kr = meshes[self.ring[n]].kin(t, exc[1].0, exc[1].1, sig.0 - d, sig.1 - dd);
        (ks, kr)
    }

    /// The torques of planet forces `(F_sn, F_rn)` on sun, carrier and planets.
    pub fn torques(&self, f: &[(f64, f64)]) -> StageForces {
        let [rbs, rbp, _, rbr] = self.rb;
        let mut out = StageForces {
            tau_s: 0.0,
            tau_c: 0.0,
            tau_p: [0.0; MAX_PLANETS],
        };
        for (n, &(fs, fr)) in f.iter().enumerate() {
            out.tau_s -= rbs * fs;
            out.tau_c += (rbs + rbp) * fs + (rbr - rbp) * fr;
            out.tau_p[n] = rbp * (fr - fs);
        }
        out
    }

    /// Inertia of the carrier with the planet masses \[kg.m2\].
    pub fn carrier_inertia(&self, j_c: f64) -> f64 {
        j_c + self.n as f64 * self.m_p * self.r_c * self.r_c
    }

    /// Effective masses \[kg\] of a sun mesh and a ring mesh, `1/(c^T M^-1 c)` with the
    /// absolute inertias `j_s`, `j_c` of the sun's and the carrier's DOFs.
    pub fn effective_masses(&self, j_s: f64, j_c: f64) -> (f64, f64) {
        let [rbs, rbp, _, rbr] = self.rb;
        let inv_s = rbs * rbs / j_s + (rbs + rbp).powi(2) / j_c + rbp * rbp / self.j_p;
        let inv_r = (rbr - rbp).powi(2) / j_c + rbp * rbp / self.j_p;
        (1.0 / inv_s, 1.0 / inv_r)
    }

    /// Speed of a planet relative to the carrier per unit `w_s - w_c` in rigid motion,
    /// `-rb_s/rb_p`, and its absolute speed per unit input speed.
    pub fn planet_ratio(&self) -> f64 {
        let [rbs, rbp, _, rbr] = self.rb;
        // w_c/w_s = rb_s/(rb_s + rb_r); w_n = w_c - rb_s/rb_p (w_s - w_c).
        let c_per_s = rbs / (rbs + rbr);
        let n_per_s = c_per_s - rbs / rbp * (1.0 - c_per_s);
        if self.sun_input {
            n_per_s
        } else {
            n_per_s / c_per_s
        }
    }
}

/// The name of row `m` of mesh `idx` of the drive (a stage's own block, or a planetary
/// stage's ring block).
pub(super) fn block_name(blocks: &[(usize, bool)], idx: usize, m: u32) -> &'static str {
    let (stage, ring) = blocks[idx];
    if ring {
        TABLE[ring_map(stage + 1).vr(m) as usize].name
    } else {
        mesh_name(stage, m)
    }
}

/// An integer parameter within `[lo, hi]`, naming it.
fn integer(values: &[f64], v: u32, lo: f64, hi: f64) -> Result<f64, ModelError> {
    let x = params::in_range(&TABLE, values, v, lo, hi)?;
    if x.fract() != 0.0 {
        return Err(ModelError::var(
            TABLE[v as usize].name,
            format!("must be an integer, got {x}"),
        ));
    }
    Ok(x)
}

/// Planetary stage `i` (1-based) from the parameters, its first planet `planet0` among the
/// drive's: the stage, the inertias of its input and output members, and its mesh laws (the
/// sun meshes of planets 1..N, then their ring meshes), each planet's lagging by its
/// phasing ([`crate::models::planetary::theta_shifts`]) and with the random backlash seed
/// advanced by `n - 1` (each planet's own noise path), as in PlanetaryStage.
pub(super) fn from_params(
    values: &[f64],
    strings: &[String],
    resources: Option<&std::path::Path>,
    i: usize,
    planet0: usize,
) -> Result<(PlanetStage, f64, f64, Vec<MeshCoupling>), ModelError> {
    use crate::models::planetary::{self as shared, Names};
    let pb = planetary_base(i);
    let name = |v: u32| TABLE[v as usize].name;
    let n = integer(values, pb + 1, 1.0, MAX_PLANETS as f64)? as usize;
    if planet0 + n > MAX_DT_PLANETS {
        return Err(ModelError::var(
            name(pb + 1),
            format!(
                "the planetary stages up to stage {i} have {} planets in all, more than the {MAX_DT_PLANETS} a Drivetrain holds",
                planet0 + n
            ),
        ));
    }
    let sun_input = match params::param(values, pb + 2) {
        1.0 => true,
        2.0 => false,
        x => {
            return Err(ModelError::var(
                name(pb + 2),
                format!("must be 1 (sun in, carrier out) or 2 (carrier in, sun out), got {x}"),
            ))
        }
    };
    // The sun meshes read the stage's group E, the ring meshes their block's.
    let sun = mesh_map(i);
    let z_s = integer(values, sun.vr(mv::Z_A), 1.0, crate::models::mesh::MAX_TEETH)?;
    let z_p = integer(values, sun.vr(mv::Z_B), 1.0, crate::models::mesh::MAX_TEETH)?;
    let z_r = integer(values, pb + 3, 1.0, crate::models::mesh::MAX_TEETH)?;
    let z = [z_s, z_p, z_p, z_r];
    let m_n = params::positive(&TABLE, values, sun.vr(mv::MODULE))?;
    let alpha_n = params::finite(&TABLE, values, sun.vr(mv::PRESSURE_ANGLE))?;
    let beta = params::finite(&TABLE, values, sun.vr(mv::HELIX_ANGLE))?;
    let no_angle = |_: usize| name(pb + 1).to_string();
    let names = Names {
        pressure_angle: name(sun.vr(mv::PRESSURE_ANGLE)),
        helix_angle: name(sun.vr(mv::HELIX_ANGLE)),
        z_r: name(pb + 3),
        z_p2: name(sun.vr(mv::Z_B)),
        n: name(pb + 1),
        angle: &no_angle,
    };
    let g = shared::geometry(m_n, alpha_n, beta, z, false, &names)?;
    let angles = crate::physics::planetary::equally_spaced(n);
    shared::check_assembly(z, false, &angles, true, &names)?;
    shared::check_clearance(&g, z, false, &angles, m_n, beta, true, &names)?;
    let pos = |v: u32| params::positive(&TABLE, values, v);
    let (j_s, j_c, j_p, m_p) = (pos(pb + 4)?, pos(pb + 5)?, pos(pb + 6)?, pos(pb + 7)?);
    let ps = PlanetStage {
        stage: i - 1,
        n,
        sun_input,
        z,
        rb: g.rb,
        r_c: g.r_c[0],
        j_p,
        m_p,
        state0: PL_STATE + 2 * planet0,
        planet0,
        sun: Vec::new(),
        ring: Vec::new(),
    };
    let j_cs = ps.carrier_inertia(j_c);
    let (j_in, j_out) = if sun_input { (j_s, j_cs) } else { (j_cs, j_s) };
    let shifts = shared::theta_shifts(&g, z, false, &angles, [z_s, z_p, z_p]);
    let mut laws = Vec::with_capacity(2 * n);
    let mut local = values.to_vec();
    for (k, map) in [sun, ring_map(i)].into_iter().enumerate() {
        let seed = map.vr(mv::NOISE_SEED) as usize;
        for (p, shift) in shifts[k].iter().enumerate().take(n) {
            local[seed] = values[seed] + p as f64;
            let mut law = MeshCoupling::from_params(&MeshParams {
                values: &local,
                strings,
                resources,
                table: &TABLE,
                map,
            })?;
            if law.palmgren {
                // The chain's planetary statics take the linear spring law.
                return Err(ModelError::var(
                    TABLE[map.vr(mv::STIFFNESS_MODEL) as usize].name,
                    "the load-dependent Hertzian contact (model 7) is not available on a planetary stage (stage[i].type = 2): use 1 to 6",
                ));
            }
            law.theta_shift = *shift;
            // The sliding friction's arms: sun-planet, planet-ring (the ring internal).
            let (rb_a, rb_b) = if k == 0 {
                (g.rb[0], g.rb[1])
            } else {
                (g.rb[1], g.rb[3])
            };
            law.bind_radii(rb_a, rb_b);
            laws.push(law);
        }
        local[seed] = values[seed];
    }
    Ok((ps, j_in, j_out, laws))
}

/// A planetary stage in the quasi-static chain ([`super::equilibrium`]): the load shared by
/// the planets as their mesh compliances, transmission errors and backlash decide.
pub(super) struct PlanetaryStatics<'a> {
    pub ps: &'a PlanetStage,
    pub meshes: &'a [MeshCoupling],
}

impl PlanetaryStatics<'_> {
    /// Accelerations of sun and carrier and each planet's absolute acceleration in the
    /// rigid motion at the input's `alpha_in`.
    fn rigid_accelerations(&self, alpha_in: f64) -> (f64, f64, f64) {
        let [rbs, rbp, _, rbr] = self.ps.rb;
        let c_per_s = rbs / (rbs + rbr);
        let (a_s, a_c) = if self.ps.sun_input {
            (alpha_in, alpha_in * c_per_s)
        } else {
            (alpha_in / c_per_s, alpha_in)
        };
        (a_s, a_c, a_c - rbs / rbp * (a_s - a_c))
    }

    /// Sun and carrier `(angle, speed)` for the input's and the chain coordinate's.
    fn members(&self, phi_in: f64, w_in: f64, q: (f64, f64)) -> ((f64, f64), (f64, f64)) {
        let out = self.output_motion(phi_in, w_in, &[q]);
        if self.ps.sun_input {
            ((phi_in, w_in), out)
        } else {
            (out, (phi_in, w_in))
        }
    }
}

impl StageStatics for PlanetaryStatics<'_> {
    fn ratio(&self) -> f64 {
        let (a, b) = self.ps.chain_radii();
        a / b
    }

    /// The planets' own rotation, `N J_p (w_n/w_in)^2` (their masses are in the carrier's
    /// inertia, a chain member).
    fn internal_inertia(&self) -> f64 {
        self.ps.n as f64 * self.ps.j_p * self.ps.planet_ratio().powi(2)
    }

    /// Torque balance of the input member gives the sum of the sun-mesh forces; each
    /// planet's, `rb_p (F_rn - F_sn) = J_p a_n`, its ring-mesh force; the planets share
    /// the load so that every planet's meshes close the same `sigma`:
    /// `F_sn/k_sn + F_rn/k_rn + b_s + b_r (on the loaded flanks) + e_sn + e_rn = sigma`,
    /// linear in `sigma` for the loaded planets. A planet whose result pulls is taken off the
    /// load (its meshes share their clearance equally, no force) and the rest solved again.
    /// The excitation (mesh phases, TE) is evaluated at the start angles, iterated with the
    /// output member's angle. Rates: the teeth follow the TE of planet 1's meshes
    /// (`sigma' = e_s1' + e_r1'`, `delta_sn' = e_sn'`).
    fn transfer(
        &self,
        tau_in: f64,
        alpha_in: f64,
        t0: f64,
        phi_in: f64,
        w_in: f64,
    ) -> super::equilibrium::StageTransfer {
        let ps = self.ps;
        let [rbs, rbp, _, rbr] = ps.rb;
        let n = ps.n;
        let (_, _, a_n) = self.rigid_accelerations(alpha_in);
        // Ring force minus sun force of every planet.
        let c = ps.j_p * a_n / rbp;
        let f_tot = if ps.sun_input {
            tau_in / rbs
        } else {
            -(tau_in + n as f64 * (rbr - rbp) * c) / (rbs + rbr)
        };
        let s = if f_tot >= 0.0 { 1.0 } else { -1.0 };
        let mut q = (0.0, 0.0);
        let mut fs = vec![0.0; n];
        let mut deltas = vec![(0.0, 0.0); n];
        for _ in 0..4 {
            let (sun, car) = self.members(phi_in, w_in, q);
            let exc = ps.excitations(sun, car);
            let laws: Vec<_> = (0..n)
                .map(|p| {
                    (
                        self.meshes[ps.sun[p]].static_law(t0, exc[0].0, exc[0].1),
                        self.meshes[ps.ring[p]].static_law(t0, exc[1].0, exc[1].1),
                    )
                })
                .collect();
            let mut loaded = vec![true; n];
            let mut sigma = 0.0;
            for _ in 0..=n {
                let (mut sg, mut sgd) = (0.0, 0.0);
                for p in (0..n).filter(|&p| loaded[p]) {
                    let ((ks, bs, es, _), (kr, br, er, _)) = laws[p];
                    let g = 1.0 / (1.0 / ks + 1.0 / kr);
                    let d = es + er + s * (bs + br) + c / kr;
                    sg += g;
                    sgd += g * d;
                }
                sigma = if sg > 0.0 { (f_tot + sgd) / sg } else { 0.0 };
                let mut changed = false;
                for p in 0..n {
                    let ((ks, bs, es, _), (kr, br, er, _)) = laws[p];
                    let g = 1.0 / (1.0 / ks + 1.0 / kr);
                    let f = g * (sigma - (es + er + s * (bs + br) + c / kr));
                    fs[p] = if loaded[p] { f } else { 0.0 };
                    if loaded[p] && f * s < 0.0 {
                        loaded[p] = false;
                        changed = true;
                    }
                }
                if !changed {
                    break;
                }
            }
            let (_, _, e1, de1) = laws[0].0;
            let sigma_dot = de1 + laws[0].1 .3;
            let _ = e1;
            for p in 0..n {
                let ((_, _, es, des), (_, _, er, _)) = laws[p];
                deltas[p] = if loaded[p] {
                    let m = &self.meshes[ps.sun[p]];
                    (m.equilibrium(fs[p], t0, exc[0].0, exc[0].1).0, des)
                } else {
                    (es + 0.5 * (sigma - es - er), des)
                };
            }
            q = (ps.sigma(sigma), ps.sigma(sigma_dot));
        }
        let f: Vec<(f64, f64)> = (0..n)
            .map(|p| (fs[p], if fs[p] != 0.0 { fs[p] + c } else { 0.0 }))
            .collect();
        let tq = ps.torques(&f);
        let mut coords = vec![q];
        coords.extend(deltas);
        super::equilibrium::StageTransfer {
            forces: fs,
            coords,
            tau_out: if ps.sun_input { tq.tau_c } else { tq.tau_s },
        }
    }

    fn output_motion(&self, phi_in: f64, w_in: f64, coords: &[(f64, f64)]) -> (f64, f64) {
        let (a, b) = self.ps.chain_radii();
        let (q, qd) = coords[0];
        ((a * phi_in - q) / b, (a * w_in - qd) / b)
    }
}
