//! Building the set from its parameters: validation (tooth numbers that assemble, planets
//! that do not collide, one held member at most), base radii, planet positions, the mesh
//! phasing and one mesh law per mesh, and the start state.
use super::set::*;
use super::system::*;
use super::*;
use crate::models::planetary::{self as shared, Names};
use std::f64::consts::TAU;

fn name(v: u32) -> &'static str {
    TABLE[v as usize].name
}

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
    let angle = |i: usize| format!("planet.angle[{i}]");
    let names = Names {
        pressure_angle: name(vr::PRESSURE_ANGLE),
        helix_angle: name(vr::HELIX_ANGLE),
        z_r: name(vr::Z_R),
        z_p2: name(vr::Z_P2),
        n: name(vr::N),
        angle: &angle,
    };
    let m_n = params::positive(&TABLE, values, vr::MODULE)?;
    let alpha_n = params::finite(&TABLE, values, vr::PRESSURE_ANGLE)?;
    let beta = params::finite(&TABLE, values, vr::HELIX_ANGLE)?;
    let g = shared::geometry(m_n, alpha_n, beta, z, double, &names)?;
    let (rb, r_c, pair_angle, alpha_t) = (g.rb, g.r_c, g.pair_angle, g.alpha_t);
    let angles = planet_angles(values, n)?;
    let equal = params::param(values, vr::EQUALLY_SPACED) != 0.0;
    shared::check_assembly(z, double, &angles, equal, &names)?;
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
    shared::check_clearance(&g, z, double, &set.angles, m_n, beta, equal, &names)?;
    let meshes = mesh_laws(values, strings, resources, &set, &g)?;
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
    g: &shared::Geometry,
) -> Result<Vec<MeshCoupling>, ModelError> {
    let kinds = if set.double { 3 } else { 2 };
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
        if base.palmgren {
            // The set's energy account, statics and tolerances take the linear spring law.
            return Err(ModelError::var(
                name(map.vr(mv::STIFFNESS_MODEL)),
                "the load-dependent Hertzian contact (model 7) is not available in PlanetaryStage: use 1 to 6",
            ));
        }
        let z_a = [0, 1, 2].map(|j| {
            MeshParams {
                values,
                strings,
                resources,
                table: &TABLE,
                map: mesh_map(j, set.double),
            }
            .get(mv::Z_A)
        });
        let shifts = shared::theta_shifts(g, set.z, set.double, &set.angles, z_a);
        let seed = map.vr(mv::NOISE_SEED) as usize;
        for p in 0..MAX_PLANETS {
            if k >= kinds || p >= set.n {
                out.push(base.clone());
                continue;
            }
            local[seed] = values[seed] + p as f64;
            let mut law = params(&local)?;
            law.theta_shift = shifts[k].get(p).copied().unwrap_or(0.0);
            let [(_, _, rb_a), (_, _, rb_b)] = set.members(k * MAX_PLANETS + p);
            law.bind_radii(rb_a, rb_b);
            out.push(law);
        }
        local[seed] = values[seed];
    }
    // The set's indicators must fit the solver's.
    let mut budget = 0;
    for s in (0..3 * MAX_PLANETS).filter(|s| s / MAX_PLANETS < kinds && s % MAX_PLANETS < set.n) {
        budget += out[s].indicator_count();
        if budget > crate::integrator::MAX_INDICATORS {
            let map = mesh_map(s / MAX_PLANETS, set.double);
            return Err(ModelError::var(
                name(map.vr(mv::FRICTION_MODEL)),
                format!("the sliding friction's segment events on {} meshes make more event indicators than the solver has ({}): use it on fewer mesh kinds or planets, or friction model 1", 3 * set.n, crate::integrator::MAX_INDICATORS),
            ));
        }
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
