//! Building the set from its parameters: validation (tooth numbers that assemble, planets
//! that do not collide, one held member at most), base radii, planet positions, the mesh
//! phasing and one mesh law per mesh, and the start state.
use super::set::*;
use super::system::*;
use super::*;
use crate::physics::planetary::{ring_planet_phases, sun_planet_phases};
use std::f64::consts::{PI, TAU};

fn name(v: u32) -> &'static str {
    TABLE[v as usize].name
}

/// Tolerance of "an integer" for tooth counts times angles given in radians.
const WHOLE: f64 = 1e-9;

/// An integer-valued parameter within `[lo, hi]`.
fn integer(values: &[f64], v: u32, lo: f64, hi: f64) -> Result<f64, ModelError> {
    let x = params::in_range(&TABLE, values, v, lo, hi)?;
    if x.fract() != 0.0 {
        return Err(ModelError::var(
            name(v),
            format!("must be an integer, got {x}"),
        ));
    }
    Ok(x)
}

/// The planet (pair) angles: equally spaced or the user's, relative to planet 1.
fn planet_angles(values: &[f64], n: usize) -> Result<Vec<f64>, ModelError> {
    if params::param(values, vr::EQUALLY_SPACED) != 0.0 {
        return Ok((0..n).map(|i| TAU * i as f64 / n as f64).collect());
    }
    let mut a = Vec::with_capacity(n);
    for i in 0..n {
        a.push(params::finite(&TABLE, values, vr::ANGLE + i as u32)?);
    }
    let a0 = a[0];
    Ok(a.iter().map(|x| (x - a0).rem_euclid(TAU)).collect())
}

/// Why the planets cannot be mounted, naming the variable: `(z_s + z_r) psi_n/(2 pi)`
/// (single planets) or `(z_r - z_s) psi_n/(2 pi)` (double planets) must be an integer for
/// every planet.
fn check_assembly(
    values: &[f64],
    z: [f64; 4],
    double: bool,
    angles: &[f64],
) -> Result<(), ModelError> {
    let [z_s, _, _, z_r] = z;
    let count = if double { z_r - z_s } else { z_s + z_r };
    let equal = params::param(values, vr::EQUALLY_SPACED) != 0.0;
    let rule = if double { "z_r - z_s" } else { "z_s + z_r" };
    for (i, psi) in angles.iter().enumerate().skip(1) {
        let teeth = count * psi / TAU;
        if (teeth - teeth.round()).abs() > WHOLE * count.max(1.0) {
            return Err(if equal {
                ModelError::var(
                    "N",
                    format!("{} equally spaced planets cannot be assembled: ({rule})/N = {count}/{} is not an integer", angles.len(), angles.len()),
                )
            } else {
                ModelError::var(
                    &format!("planet.angle[{}]", i + 1),
                    format!("planet {} at {psi} rad from planet 1 cannot be assembled: ({rule}) psi/(2 pi) = {teeth} is not an integer", i + 1),
                )
            });
        }
    }
    Ok(())
}

/// The geometry: base radii, planet-centre radii, the angle from planet 1 to planet 2 of a
/// pair, and the transverse pressure angle. Refuses tooth numbers that do not fit
/// (`z_r = z_s + 2 z_p` for single planets; a triangle of centre distances for double ones).
fn geometry(
    values: &[f64],
    z: [f64; 4],
    double: bool,
) -> Result<([f64; 4], [f64; 2], f64, f64), ModelError> {
    let m_n = params::positive(&TABLE, values, vr::MODULE)?;
    let alpha_n = params::finite(&TABLE, values, vr::PRESSURE_ANGLE)?;
    if !(alpha_n > 0.0 && alpha_n < 0.5 * PI) {
        return Err(ModelError::var(
            "pressureAngle",
            format!("must be in (0, pi/2), got {alpha_n}"),
        ));
    }
    let beta = params::finite(&TABLE, values, vr::HELIX_ANGLE)?;
    if beta.abs() >= 0.5 * PI * 0.99 {
        return Err(ModelError::var(
            "helixAngle",
            format!("must be in (-0.99 pi/2, 0.99 pi/2), got {beta}"),
        ));
    }
    let alpha_t = (alpha_n.tan() / beta.cos()).atan();
    let m_t = m_n / beta.cos();
    let [z_s, z_p1, z_p2, z_r] = z;
    let rb = z.map(|zi| base_radius(m_n, zi, alpha_n, beta));
    let r_c1 = m_t * (z_s + z_p1) / 2.0;
    if !double {
        if z_r != z_s + 2.0 * z_p1 {
            return Err(ModelError::var(
                "z_r",
                format!("ring teeth z_r = {z_r} must equal z_s + 2 z_p = {} (sun {z_s}, planets {z_p1}): otherwise the planets cannot mesh with both", z_s + 2.0 * z_p1),
            ));
        }
        return Ok((rb, [r_c1, r_c1], 0.0, alpha_t));
    }
    let r_c2 = m_t * (z_r - z_p2) / 2.0;
    let d12 = m_t * (z_p1 + z_p2) / 2.0;
    if !(r_c2 > 0.0 && d12 < r_c1 + r_c2 && d12 > (r_c2 - r_c1).abs()) {
        return Err(ModelError::var(
            "z_p2",
            format!("double planets of {z_p1} and {z_p2} teeth between a sun of {z_s} and a ring of {z_r} teeth do not close a triangle of centre distances (planet 1 at {r_c1} m, planet 2 at {r_c2} m from the centre, {d12} m apart)"),
        ));
    }
    let cos_b = (r_c1 * r_c1 + r_c2 * r_c2 - d12 * d12) / (2.0 * r_c1 * r_c2);
    Ok((rb, [r_c1, r_c2], cos_b.clamp(-1.0, 1.0).acos(), alpha_t))
}

/// Refuses planets whose tip circles (addendum one module) overlap: every two planets but the
/// two of a pair must be farther apart than the sum of their tip radii.
fn check_clearance(values: &[f64], set: &Set, m_n: f64) -> Result<(), ModelError> {
    let m_t = m_n / (params::param(values, vr::HELIX_ANGLE)).cos();
    let mut centres = Vec::new();
    for (i, psi) in set.angles.iter().enumerate() {
        let tip = m_t * set.z[1] / 2.0 + m_n;
        centres.push((i, set.r_c[0] * psi.cos(), set.r_c[0] * psi.sin(), tip));
        if set.double {
            let a = psi + set.pair_angle;
            centres.push((
                i,
                set.r_c[1] * a.cos(),
                set.r_c[1] * a.sin(),
                m_t * set.z[2] / 2.0 + m_n,
            ));
        }
    }
    for (a, &(i, xa, ya, ra)) in centres.iter().enumerate() {
        for &(j, xb, yb, rb) in &centres[a + 1..] {
            if i == j {
                continue;
            }
            let d = (xa - xb).hypot(ya - yb);
            if d < ra + rb {
                let var = if params::param(values, vr::EQUALLY_SPACED) != 0.0 {
                    "N".to_string()
                } else {
                    format!("planet.angle[{}]", j + 1)
                };
                return Err(ModelError::var(
                    &var,
                    format!("planets {} and {} collide: their centres are {d:.6} m apart, less than the sum of their tip radii {:.6} m", i + 1, j + 1, ra + rb),
                ));
            }
        }
    }
    Ok(())
}

/// The phase lag \[mesh cycles\] of the outgoing mesh of an idler planet behind its incoming
/// one, the two contacts `dtheta` apart around it in its sense of rotation: opposite flanks of
/// its teeth, half a base pitch apart at the pitch circle (standard teeth), so
/// `frac(z dtheta/(2 pi) - 1/2)` between the passages of the two pitch points. For a single
/// planet (`dtheta = pi`) it is 0 for an odd and 1/2 for an even tooth number: the
/// sun-against-ring phase of Parker and Lin (2004) for standard gears.
pub fn idler_lag(z: f64, dtheta: f64) -> f64 {
    (z * dtheta / TAU - 0.5).rem_euclid(1.0)
}

/// Lags \[mesh cycles\] of planet 1's planet mesh and ring mesh behind its sun mesh.
fn pair_lags(set: &Set) -> (f64, f64) {
    if !set.double {
        return (0.0, idler_lag(set.z[1], PI));
    }
    // Carrier frame: sun centre at the origin, planet 1 at (r_c1, 0), planet 2 at angle
    // pair_angle. Planet 1 turns against the sun (clockwise for a counterclockwise sun):
    // from its sun contact (towards the origin) to its planet-2 contact, clockwise.
    let (r1, r2, b) = (set.r_c[0], set.r_c[1], set.pair_angle);
    let (x2, y2) = (r2 * b.cos(), r2 * b.sin());
    let to_p2 = y2.atan2(x2 - r1);
    let d1 = (PI - to_p2).rem_euclid(TAU);
    // Planet 2 turns with the sun: counterclockwise from its planet-1 contact to its ring
    // contact (radially outwards).
    let to_p1 = (-y2).atan2(r1 - x2);
    let d2 = (b - to_p1).rem_euclid(TAU);
    let g1 = idler_lag(set.z[1], d1);
    (g1, (g1 + idler_lag(set.z[2], d2)).rem_euclid(1.0))
}

/// The set, its meshes and ports from the parameters.
pub(super) fn planetary(
    values: &[f64],
    strings: &[String],
    resources: Option<&std::path::Path>,
    inputs: &[InputSignal],
) -> Result<Planetary, ModelError> {
    let n = integer(values, vr::N, 1.0, MAX_PLANETS as f64)? as usize;
    let double = match params::param(values, vr::PLANET_TYPE) {
        1.0 => false,
        2.0 => true,
        x => {
            return Err(ModelError::var(
                "planetType",
                format!("must be 1 (single) or 2 (double planets), got {x}"),
            ))
        }
    };
    let mut held = None;
    for (f, v) in [
        (SUN_M, vr::SUN_FIXED),
        (CARRIER_M, vr::CARRIER_FIXED),
        (RING_M, vr::RING_FIXED),
    ] {
        if params::param(values, v) != 0.0 {
            if let Some(h) = held {
                return Err(ModelError::var(
                    name(v),
                    format!(
                        "only one member may be held, and {} already is",
                        ["sun", "carrier", "ring"][h]
                    ),
                ));
            }
            held = Some(f);
        }
    }
    let mut z = [0.0; 4];
    for (i, v) in [vr::Z_S, vr::Z_P, vr::Z_P2, vr::Z_R]
        .into_iter()
        .enumerate()
    {
        z[i] = integer(values, v, 1.0, MAX_TEETH)?;
    }
    if !double {
        z[2] = z[1];
    }
    let (rb, r_c, pair_angle, alpha_t) = geometry(values, z, double)?;
    let angles = planet_angles(values, n)?;
    check_assembly(values, z, double, &angles)?;
    let mut errors = vec![0.0; MAX_PLANETS];
    for (i, e) in errors.iter_mut().enumerate().take(n) {
        *e = params::finite(&TABLE, values, vr::ERROR + i as u32)?;
    }
    let pos = |v| params::positive(&TABLE, values, v);
    let inertias = [
        pos(vr::J_S)?,
        pos(vr::J_R)?,
        pos(vr::J_C)?,
        pos(vr::J_P)?,
        pos(vr::J_P2)?,
    ];
    let masses = [pos(vr::M_P)?, pos(vr::M_P2)?];
    let set = Set::new(
        n, double, held, z, rb, r_c, alpha_t, angles, pair_angle, errors, inertias, masses,
    )?;
    check_clearance(values, &set, params::param(values, vr::MODULE))?;
    let meshes = mesh_laws(values, strings, resources, &set)?;
    let ports = [
        Port::from_params(&TABLE, values, vr::port(0), 0, 3)?,
        Port::from_params(&TABLE, values, vr::port(1), 1, 6)?,
        Port::from_params(&TABLE, values, vr::port(2), 2, 9)?,
    ];
    let mut held_inputs = [InputSignal::default(); N_INPUTS];
    held_inputs.copy_from_slice(&inputs[..N_INPUTS]);
    let mut sys = Planetary {
        set,
        meshes,
        m_red: [0.0; 3],
        ports,
        inputs: held_inputs,
    };
    sys.m_red = [SUN, RING, PLANETS].map(|k| effective_mass(&sys, k));
    Ok(sys)
}

/// `1/(c^T M^-1 c)` \[kg\] of planet 1's mesh of kind `k` (`c` its incidence on the
/// coordinates).
fn effective_mass(sys: &Planetary, k: usize) -> f64 {
    let mut c = [0.0; NZ];
    match k {
        SUN => c[DS] = 1.0,
        PLANETS => c[DP] = 1.0,
        _ => {
            c[SIGMA] = 1.0;
            c[DS] = -1.0;
            if sys.set.double {
                c[DP] = -1.0;
            }
        }
    }
    let mc = sys.set.accelerations(&c);
    let inv: f64 = c.iter().zip(&mc).map(|(a, b)| a * b).sum();
    if inv > 0.0 {
        1.0 / inv
    } else {
        f64::INFINITY
    }
}

/// One mesh law per slot: the block's parameters, validated once per kind (errors name the
/// block's variable), planet `n`'s lagging by `theta_shift` (its meshes are planet 1's at the
/// excitation angle `theta - theta_shift`: stiffness, transmission error and varying backlash
/// alike) and with the random backlash seed advanced by `n` (each planet's own noise path).
/// Sun meshes lag by the planet angle `psi_n` (a feature of the sun reaches planet `n` that
/// much later), which is the mesh lag `gamma_sn = frac(z_s psi_n/(2 pi))` of Parker and Lin
/// (2004) in mesh phase; ring and planet meshes by their mesh lag over `z_a`,
/// `2 pi (gamma + lag)/z_a`, with `gamma_rn = frac(-z_r psi_n/(2 pi))` (planet meshes: as their
/// sun meshes) and `lag` the kind's lag behind the sun mesh within a planet ([`idler_lag`]).
fn mesh_laws(
    values: &[f64],
    strings: &[String],
    resources: Option<&std::path::Path>,
    set: &Set,
) -> Result<Vec<MeshCoupling>, ModelError> {
    let kinds = if set.double { 3 } else { 2 };
    let gamma_s = sun_planet_phases(set.z[0] as u32, &set.angles);
    let gamma_r = ring_planet_phases(set.z[3] as u32, &set.angles);
    let (lag_p, lag_r) = pair_lags(set);
    let mut local = values.to_vec();
    let mut out = Vec::with_capacity(SLOTS);
    for k in 0..3 {
        let map = mesh_map(k, set.double);
        let params = |v: &[f64]| -> Result<MeshCoupling, ModelError> {
            MeshCoupling::from_params(&MeshParams {
                values: v,
                strings,
                resources,
                table: &TABLE,
                map,
            })
        };
        let base = params(values)?;
        let seed = map.vr(mv::NOISE_SEED) as usize;
        for p in 0..MAX_PLANETS {
            if k >= kinds || p >= set.n {
                out.push(base.clone());
                continue;
            }
            local[seed] = values[seed] + p as f64;
            let mut law = params(&local)?;
            law.theta_shift = match k {
                SUN => set.angles[p],
                RING => TAU * (gamma_r[p] + lag_r) / law.z_a,
                _ => TAU * (gamma_s[p] + lag_p) / law.z_a,
            };
            out.push(law);
        }
        local[seed] = values[seed];
    }
    Ok(out)
}

/// The rigid start speeds `(w_s, w_c, w_r)`: `w_start` on `w_startMember`, the held member at
/// rest and the third by Willis' equation `(w_s - w_c) = i0 (w_r - w_c)`, `i0 = -z_r/z_s`
/// (single) or `z_r/z_s` (double); with no member held the set turns as a whole.
pub(super) fn start_speeds(values: &[f64], set: &Set) -> Result<[f64; 3], ModelError> {
    let w = params::finite(&TABLE, values, vr::W_START)?;
    let member = match params::param(values, vr::W_START_MEMBER) {
        1.0 => SUN_M,
        2.0 => CARRIER_M,
        3.0 => RING_M,
        x => {
            return Err(ModelError::var(
                "w_startMember",
                format!("must be 1 (sun), 2 (carrier) or 3 (ring), got {x}"),
            ))
        }
    };
    let Some(h) = set.held else {
        return Ok([w; 3]);
    };
    if h == member {
        if w != 0.0 {
            return Err(ModelError::var(
                "w_start",
                format!(
                    "{w} rad/s is the start speed of the {} member, which is held",
                    ["sun", "carrier", "ring"][h]
                ),
            ));
        }
        return Ok([0.0; 3]);
    }
    let i0 = if set.double {
        set.z[3] / set.z[0]
    } else {
        -set.z[3] / set.z[0]
    };
    // Unknowns among (w_s, w_c, w_r) with w_h = 0 and w_member = w.
    let mut s = [f64::NAN; 3];
    s[h] = 0.0;
    s[member] = w;
    let third = 3 - h - member;
    s[third] = match third {
        SUN_M => s[1] + i0 * (s[2] - s[1]),
        CARRIER_M => (s[0] - i0 * s[2]) / (1.0 - i0),
        _ => s[1] + (s[0] - s[1]) / i0,
    };
    Ok(s)
}

/// The coordinate rates of the rigid motion at member speeds `w = (w_s, w_c, w_r)`.
pub(super) fn rigid_rates(set: &Set, w: [f64; 3]) -> [f64; NZ] {
    let mut zd = [0.0; NZ];
    let (w_s, w_c) = (w[0], w[1]);
    match set.held {
        None | Some(RING_M) | Some(SUN_M) => {
            zd[L0] = w_c;
            if set.held.is_none() {
                zd[L1] = w_s - w_c;
            }
        }
        _ => zd[L0] = w_s,
    }
    zd
}
