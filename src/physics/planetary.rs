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
}
