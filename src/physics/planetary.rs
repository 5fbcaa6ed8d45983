//! Kinematics, assembly and mesh phasing of a planetary gear set with single or double
//! planets (no FMI; the ground work of a planetary stage).
//!
//! * **Willis' equation** (relative to the carrier `c`): single planets (sun – planet – ring,
//!   an external and an internal mesh) `(w_s - w_c)/(w_r - w_c) = -z_r/z_s`; double planets
//!   (sun – planet 1 – planet 2 – ring, two external meshes and an internal one)
//!   `(w_s - w_c)/(w_r - w_c) = +z_r/z_s`: the planets' own tooth numbers cancel.
//! * **Assembly** (single planets): planet `n` at carrier angle `psi_n` (planet 1 at 0) can be
//!   mounted with its teeth in both the sun and the ring iff `(z_s + z_r) psi_n / (2 pi)` is an
//!   integer; for `N` equally spaced planets iff `(z_s + z_r)/N` is one. The sun, planet and
//!   ring teeth also fit together only if `z_r = z_s + 2 z_p` (standard gears, equal module).
//! * **Mesh phasing** (Parker and Lin, "Mesh phasing relationships in planetary and epicyclic
//!   gears", J. Mech. Des. 126, 2004, eq. 6 and 11): the mesh of planet `n` with the sun lags
//!   that of planet 1 by the fraction `gamma_sn = frac(z_s psi_n / (2 pi))` of a mesh cycle, the
//!   mesh with the ring by `gamma_rn = frac(-z_r psi_n / (2 pi))` (carrier and planets turning
//!   counterclockwise; fractions in `[0, 1)`).
//! * **Which mesh harmonics reach the central members** (Parker, "A physical explanation for
//!   the effectiveness of planet phasing to suppress planetary gear vibration", J. Sound Vib.
//!   236, 2000): with `N` equally spaced identical planets the `l`-th harmonic of the mesh
//!   forces sums over the planets to a net torque on sun, ring and carrier only if
//!   `l z_s / N` is an integer (rotational modes), to a net force only if `l z_s mod N = ±1`
//!   (translational modes), and to neither otherwise (planet modes only).
//! * **Purely rotational lumped model** (Lin and Parker, "Analytical characterization of the
//!   unique properties of planetary gear free vibration", J. Vib. Acoust. 121, 1999, the
//!   rotational part): coordinates `u_j = r_j theta_j` \[m\] of sun, ring, carrier (at the
//!   planet-centre radius) and each planet (base radii for the gears), mesh deflections
//!   `delta_sn = u_s + u_n - u_c cos(alpha_s)` and `delta_rn = u_r - u_n - u_c cos(alpha_r)`
//!   on the lines of action, springs `k_sp`, `k_rp` \[N/m\] at mean stiffness and torsional
//!   supports of the central members; equivalent masses `I/r^2`, the carrier's with the
//!   planet masses `N m_p`.
use nalgebra::DMatrix;
use std::f64::consts::TAU;

/// Planet arrangement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanetType {
    /// Sun – planet – ring.
    Single,
    /// Sun – planet 1 – planet 2 – ring (each planet pair meshing with each other).
    Double,
}

/// `(w_s - w_c)/(w_r - w_c)`, the stationary-carrier ratio of sun to ring speed (Willis).
pub fn willis_ratio(kind: PlanetType, z_s: u32, z_r: u32) -> f64 {
    let r = z_r as f64 / z_s as f64;
    match kind {
        PlanetType::Single => -r,
        PlanetType::Double => r,
    }
}

/// Sun speed \[rad/s\] from the ring and carrier speeds by Willis' equation.
pub fn sun_speed(kind: PlanetType, z_s: u32, z_r: u32, w_r: f64, w_c: f64) -> f64 {
    w_c + willis_ratio(kind, z_s, z_r) * (w_r - w_c)
}

/// Carrier angles \[rad\] of `n` equally spaced planets, planet 1 at 0.
pub fn equally_spaced(n: usize) -> Vec<f64> {
    (0..n).map(|i| TAU * i as f64 / n as f64).collect()
}

/// Fractional part in `[0, 1)`.
fn frac(x: f64) -> f64 {
    let f = x - x.floor();
    if f >= 1.0 {
        0.0
    } else {
        f
    }
}

/// Tolerance on a tooth count that should be an integer (angles given in radians carry the
/// rounding of `2 pi`).
const WHOLE_TOL: f64 = 1e-9;

/// Whether `x` is an integer within [`WHOLE_TOL`].
fn whole(x: f64) -> bool {
    (x - x.round()).abs() <= WHOLE_TOL
}

/// Why single planets at carrier angles `angles` \[rad\] (planet 1 at 0) cannot be mounted
/// between a sun of `z_s` and a ring of `z_r` teeth with planets of `z_p` teeth, if they cannot:
/// the ring not `z_s + 2 z_p`, a planet not at 0 first, or `(z_s + z_r) psi_n / (2 pi)` not an
/// integer for some planet.
pub fn single_planet_assembly(z_s: u32, z_p: u32, z_r: u32, angles: &[f64]) -> Option<String> {
    if z_r != z_s + 2 * z_p {
        return Some(format!(
            "ring teeth z_r = {z_r} must equal z_s + 2 z_p = {} for sun {z_s} and planets {z_p}",
            z_s + 2 * z_p
        ));
    }
    if angles.first().is_some_and(|a| *a != 0.0) {
        return Some("planet 1 must be at angle 0".into());
    }
    for (n, psi) in angles.iter().enumerate() {
        let teeth = (z_s + z_r) as f64 * psi / TAU;
        if !whole(teeth) {
            return Some(format!(
                "planet {} at {psi} rad cannot be assembled: (z_s + z_r) psi/(2 pi) = {teeth} is not an integer",
                n + 1
            ));
        }
    }
    None
}

/// Mesh phases of the sun–planet meshes relative to planet 1, fractions of a mesh cycle.
pub fn sun_planet_phases(z_s: u32, angles: &[f64]) -> Vec<f64> {
    angles
        .iter()
        .map(|psi| frac(z_s as f64 * psi / TAU))
        .collect()
}

/// Mesh phases of the ring–planet meshes relative to planet 1, fractions of a mesh cycle.
pub fn ring_planet_phases(z_r: u32, angles: &[f64]) -> Vec<f64> {
    angles
        .iter()
        .map(|psi| frac(-(z_r as f64) * psi / TAU))
        .collect()
}

/// What the `l`-th mesh harmonic of `n` equally spaced identical planets excites.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HarmonicReach {
    /// A net torque on the central members: rotational modes (`l z_s / N` an integer).
    Rotational,
    /// A net force on them: translational modes (`l z_s mod N = ±1`).
    Translational,
    /// Neither: the planets' forces cancel on the central members (planet modes only).
    Planets,
}

/// [`HarmonicReach`] of harmonic `l >= 1` for a sun of `z_s` teeth and `n` equally spaced
/// planets.
pub fn harmonic_reach(l: u32, z_s: u32, n: u32) -> HarmonicReach {
    let k = (l as u64 * z_s as u64) % n as u64;
    if k == 0 {
        HarmonicReach::Rotational
    } else if k == 1 || k + 1 == n as u64 {
        HarmonicReach::Translational
    } else {
        HarmonicReach::Planets
    }
}

/// The data of the purely rotational model of single planets (SI units).
#[derive(Clone, Debug)]
pub struct RotationalSet {
    /// Inertias \[kg.m2\] of sun, ring, carrier and one planet.
    pub j_s: f64,
    pub j_r: f64,
    pub j_c: f64,
    pub j_p: f64,
    /// Planet mass \[kg\] (in the carrier's inertia at radius `r_c`).
    pub m_p: f64,
    /// Base radii of sun, ring, planet and the carrier radius of the planet centres \[m\].
    pub r_s: f64,
    pub r_r: f64,
    pub r_p: f64,
    pub r_c: f64,
    /// Pressure angles of the sun–planet and ring–planet meshes \[rad\].
    pub alpha_s: f64,
    pub alpha_r: f64,
    /// Mean mesh stiffnesses \[N/m\].
    pub k_sp: f64,
    pub k_rp: f64,
    /// Torsional supports of sun, ring, carrier as translational stiffness along their
    /// coordinate \[N/m\] (`k_theta / r^2`; 0 = free).
    pub k_su: f64,
    pub k_ru: f64,
    pub k_cu: f64,
    /// Number of planets.
    pub n: usize,
}

impl RotationalSet {
    /// Mass and stiffness matrices over `[u_s, u_r, u_c, u_1 .. u_N]`.
    pub fn matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let dim = 3 + self.n;
        let mut m = DMatrix::zeros(dim, dim);
        m[(0, 0)] = self.j_s / (self.r_s * self.r_s);
        m[(1, 1)] = self.j_r / (self.r_r * self.r_r);
        m[(2, 2)] = self.j_c / (self.r_c * self.r_c) + self.n as f64 * self.m_p;
        let mut k = DMatrix::zeros(dim, dim);
        k[(0, 0)] = self.k_su;
        k[(1, 1)] = self.k_ru;
        k[(2, 2)] = self.k_cu;
        let (cs, cr) = (self.alpha_s.cos(), self.alpha_r.cos());
        for p in 0..self.n {
            let i = 3 + p;
            m[(i, i)] = self.j_p / (self.r_p * self.r_p);
            // delta = g . u for each mesh: add k g g^T.
            let mut add = |g: &[(usize, f64)], kk: f64| {
                for &(a, ga) in g {
                    for &(b, gb) in g {
                        k[(a, b)] += kk * ga * gb;
                    }
                }
            };
            add(&[(0, 1.0), (i, 1.0), (2, -cs)], self.k_sp);
            add(&[(1, 1.0), (i, -1.0), (2, -cr)], self.k_rp);
        }
        (m, k)
    }

    /// Static equilibrium under the forces `f` \[N\] on the coordinates `[u_s, u_r, u_c, u_n..]`
    /// (a torque `T` on a member is `T/r` on its coordinate) with mesh errors `e_s[n]`, `e_r[n]`
    /// \[m\] (a positive error opens the mesh: `F = k (delta - e)` while in contact, linear
    /// here), and the sun–planet mesh forces \[N\]. `None` if the set is not held (singular
    /// stiffness: ground at least two members for the rotational model).
    pub fn statics(&self, f: &[f64], e_s: &[f64], e_r: &[f64]) -> Option<(Vec<f64>, Vec<f64>)> {
        let (_, k) = self.matrices();
        let dim = 3 + self.n;
        let mut rhs = nalgebra::DVector::from_fn(dim, |i, _| f.get(i).copied().unwrap_or(0.0));
        let (cs, cr) = (self.alpha_s.cos(), self.alpha_r.cos());
        let g_s = |p: usize| [(0usize, 1.0), (3 + p, 1.0), (2, -cs)];
        let g_r = |p: usize| [(1usize, 1.0), (3 + p, -1.0), (2, -cr)];
        for p in 0..self.n {
            for (a, ga) in g_s(p) {
                rhs[a] += self.k_sp * ga * e_s.get(p).copied().unwrap_or(0.0);
            }
            for (a, ga) in g_r(p) {
                rhs[a] += self.k_rp * ga * e_r.get(p).copied().unwrap_or(0.0);
            }
        }
        let u = k.lu().solve(&rhs)?;
        if !u.iter().all(|x| x.is_finite()) {
            return None;
        }
        let force = (0..self.n)
            .map(|p| {
                let d: f64 = g_s(p).iter().map(|&(a, ga)| ga * u[a]).sum();
                self.k_sp * (d - e_s.get(p).copied().unwrap_or(0.0))
            })
            .collect();
        Some((u.iter().copied().collect(), force))
    }

    /// Natural frequencies \[Hz\] (ascending) and mass-normalized mode shapes.
    pub fn modes(&self) -> Result<(Vec<f64>, DMatrix<f64>), super::modal::ModalError> {
        let (m, k) = self.matrices();
        super::modal::lumped_frequencies(&m, &k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn willis_holds_for_a_single_planet_chain_built_mesh_by_mesh() {
        // Carrier held: sun -> planet (external, -z_s/z_p) -> ring (internal, +z_p/z_r).
        let (z_s, z_p, z_r) = (21u32, 30u32, 81u32);
        let w_s = 10.0;
        let w_p = -w_s * z_s as f64 / z_p as f64;
        let w_r = w_p * z_p as f64 / z_r as f64;
        assert!((w_s / w_r - willis_ratio(PlanetType::Single, z_s, z_r)).abs() < 1e-12);
        // With the carrier turning, relative speeds obey the same ratio.
        let (w_c, w_r) = (3.0, -1.5);
        let s = sun_speed(PlanetType::Single, z_s, z_r, w_r, w_c);
        assert!(((s - w_c) / (w_r - w_c) + z_r as f64 / z_s as f64).abs() < 1e-12);
    }

    #[test]
    fn willis_for_double_planets_has_the_other_sign() {
        // sun -> p1 (external) -> p2 (external) -> ring (internal), carrier held.
        let (z_s, z_p1, z_p2, z_r) = (24u32, 17u32, 19u32, 90u32);
        let w_s = 7.0;
        let w_p1 = -w_s * z_s as f64 / z_p1 as f64;
        let w_p2 = -w_p1 * z_p1 as f64 / z_p2 as f64;
        let w_r = w_p2 * z_p2 as f64 / z_r as f64;
        assert!((w_s / w_r - willis_ratio(PlanetType::Double, z_s, z_r)).abs() < 1e-12);
    }

    #[test]
    fn assembly_condition() {
        // (21 + 81)/3 = 34: three equally spaced planets fit; four do not (102/4 = 25.5).
        assert!(single_planet_assembly(21, 30, 81, &equally_spaced(3)).is_none());
        let e = single_planet_assembly(21, 30, 81, &equally_spaced(4)).unwrap();
        assert!(e.contains("planet 2") && e.contains("25.5"), "{e}");
        assert!(single_planet_assembly(21, 30, 80, &equally_spaced(3))
            .unwrap()
            .contains("z_r = 80"));
        // Unequal spacing at multiples of 2 pi/102 assembles.
        let a = [0.0, TAU * 30.0 / 102.0, TAU * 71.0 / 102.0];
        assert!(single_planet_assembly(21, 30, 81, &a).is_none());
    }

    #[test]
    fn mesh_phases_of_equally_spaced_planets() {
        // z_s = 21, N = 3: z_s/N = 7, in phase; z_r = 81: 81/3 = 27, in phase too.
        let a = equally_spaced(3);
        assert!(sun_planet_phases(21, &a)
            .iter()
            .all(|g| *g < 1e-9 || 1.0 - g < 1e-9));
        // z_s = 22, z_r = 80, N = 3 ((22 + 80)/3 = 34 assembles): sequential phases 1/3, 2/3.
        let gs = sun_planet_phases(22, &a);
        assert!((gs[1] - 1.0 / 3.0).abs() < 1e-12 && (gs[2] - 2.0 / 3.0).abs() < 1e-12);
        let gr = ring_planet_phases(80, &a);
        // -80/3 = -26.67: fraction 1/3; -160/3: fraction 2/3. Sun and ring phases agree
        // because (z_s + z_r)/N is an integer.
        assert!((gr[1] - gs[1]).abs() < 1e-12 && (gr[2] - gs[2]).abs() < 1e-12);
    }

    #[test]
    fn harmonic_reach_follows_the_sum_of_the_planet_phasors() {
        // The net torque of harmonic l is sum_n exp(i 2 pi l gamma_sn); the net force
        // (translation) sum_n exp(i 2 pi l gamma_sn) exp(±i psi_n). Check the rule against them.
        for (z_s, n) in [(21u32, 3u32), (22, 3), (23, 4), (31, 5), (26, 4)] {
            let a = equally_spaced(n as usize);
            let g = sun_planet_phases(z_s, &a);
            for l in 1..=12u32 {
                let sum = |shift: f64| -> f64 {
                    let (mut re, mut im) = (0.0, 0.0);
                    for (gn, psi) in g.iter().zip(&a) {
                        let ph = TAU * l as f64 * gn + shift * psi;
                        re += ph.cos();
                        im += ph.sin();
                    }
                    (re * re + im * im).sqrt()
                };
                let torque = sum(0.0) > 1e-9;
                let force = sum(1.0) > 1e-9 || sum(-1.0) > 1e-9;
                let want = match (torque, force) {
                    (true, _) => HarmonicReach::Rotational,
                    (false, true) => HarmonicReach::Translational,
                    (false, false) => HarmonicReach::Planets,
                };
                assert_eq!(harmonic_reach(l, z_s, n), want, "z_s {z_s}, N {n}, l {l}");
            }
        }
    }

    fn set(n: usize) -> RotationalSet {
        RotationalSet {
            j_s: 0.02,
            j_r: 0.8,
            j_c: 0.5,
            j_p: 0.015,
            m_p: 2.5,
            r_s: 0.05,
            r_r: 0.19,
            r_p: 0.07,
            r_c: 0.12,
            alpha_s: 20f64.to_radians(),
            alpha_r: 20f64.to_radians(),
            k_sp: 5e8,
            k_rp: 6e8,
            k_su: 0.0,
            k_ru: 1e10,
            k_cu: 0.0,
            n,
        }
    }

    #[test]
    fn planet_modes_have_multiplicity_n_minus_1_and_still_central_members() {
        for n in 3..=6 {
            let s = set(n);
            let (f, v) = s.modes().unwrap();
            assert_eq!(f.len(), n + 3);
            // Closed form: the central members at rest and sum u_n = 0 leave each planet on
            // both mesh springs, w^2 = (k_sp + k_rp) r_p^2 / J_p.
            let fp = ((s.k_sp + s.k_rp) * s.r_p * s.r_p / s.j_p).sqrt() / TAU;
            let planet: Vec<usize> = (0..f.len())
                .filter(|&i| (f[i] - fp).abs() <= 1e-9 * fp)
                .collect();
            assert_eq!(planet.len(), n - 1, "N = {n}: {f:?}, planet mode {fp}");
            for &i in &planet {
                let col = v.column(i);
                let scale = col.amax();
                for c in 0..3 {
                    assert!(
                        col[c].abs() <= 1e-9 * scale,
                        "N = {n}: central member {c} moves"
                    );
                }
            }
            // The set with its ring held and nothing else grounded is a mechanism: one zero
            // frequency (the rigid rotation by Willis' equation), the others positive.
            assert!(f[0] < 1e-6 * f[1] && f[1] > 0.0, "{f:?}");
        }
    }

    /// Load sharing factors `N F_n / sum F` of the sun–planet mesh forces.
    fn sharing(f: &[f64]) -> Vec<f64> {
        let total: f64 = f.iter().sum();
        f.iter().map(|x| f.len() as f64 * x / total).collect()
    }

    #[test]
    fn statics_share_the_load_equally_and_a_position_error_unloads_its_planet() {
        let mut s = set(4);
        s.k_cu = 2e9; // the carrier held by its output
        let torque = 500.0; // N.m on the sun
        let f = [torque / s.r_s];
        let (u, forces) = s.statics(&f, &[], &[]).unwrap();
        assert!(
            sharing(&forces).iter().all(|x| (x - 1.0).abs() < 1e-12),
            "{forces:?}"
        );
        // Torque balance of the sun: sum of the mesh forces times its base radius.
        assert!((forces.iter().sum::<f64>() * s.r_s - torque).abs() < 1e-9 * torque);
        assert!(u.iter().all(|x| x.is_finite()));
        // 10 um of clearance on planet 1's sun mesh: planet 1 carries less, the others more,
        // the total still balances the torque.
        let (_, forces) = s.statics(&f, &[10e-6, 0.0, 0.0, 0.0], &[]).unwrap();
        let share = sharing(&forces);
        assert!(
            share[0] < 1.0 && share[1..].iter().all(|x| *x > 1.0),
            "{share:?}"
        );
        assert!((forces.iter().sum::<f64>() * s.r_s - torque).abs() < 1e-9 * torque);
        // Without a held carrier the set is a mechanism: no static solution.
        assert!(set(4).statics(&f, &[], &[]).is_none());
    }
}
