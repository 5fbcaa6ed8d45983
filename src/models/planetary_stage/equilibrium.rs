//! Linear analyses of the set: the static equilibrium it may start in, its natural
//! frequencies at mean mesh stiffness, and the solver tolerances.
use super::set::*;
use super::system::*;
use super::*;
use crate::physics::backlash::Contact;
use nalgebra::{DMatrix, DVector};

/// Incidence `c` of slot `s` on the coordinates: `delta_s = c . z`.
fn incidence(set: &Set, s: usize) -> [f64; NZ] {
    let mut c = [0.0; NZ];
    let n = s % MAX_PLANETS;
    match s / MAX_PLANETS {
        SUN => c[DS + n] = 1.0,
        PLANETS => c[DP + n] = 1.0,
        _ => {
            c[SIGMA] = 1.0;
            c[DS + n] = -1.0;
            if set.double {
                c[DP + n] = -1.0;
            }
        }
    }
    c
}

/// The mass matrix `T^T J T` on the active coordinates `idx`.
fn mass(set: &Set, idx: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(idx.len(), idx.len(), |r, c| {
        (0..NA)
            .map(|i| set.t[i * NZ + idx[r]] * set.j[i] * set.t[i * NZ + idx[c]])
            .sum()
    })
}

/// The mesh stiffness matrix `sum k c c^T` on the active coordinates for stiffnesses `k`
/// by slot.
fn stiffness(sys: &Planetary, idx: &[usize], k: &[f64; SLOTS]) -> DMatrix<f64> {
    let mut m = DMatrix::zeros(idx.len(), idx.len());
    for s in sys.slots() {
        let c = incidence(&sys.set, s);
        for (r, &i) in idx.iter().enumerate() {
            for (q, &j) in idx.iter().enumerate() {
                m[(r, q)] += k[s] * c[i] * c[j];
            }
        }
    }
    m
}

fn active(set: &Set) -> Vec<usize> {
    (0..NZ).filter(|&k| set.active[k]).collect()
}

/// Starts `y` (the rigid start motion) in the static equilibrium of the start torques: the
/// set accelerating rigidly (`z''` zero on every deflection), every loaded mesh on the flank
/// its force presses, `F = k(phase0) (delta - e - e_n - b sgn F)`, the load shared as the
/// stiffnesses and mesh errors decide. Solved as a linear system for the deflections and the
/// rigid accelerations, with the flank of each mesh taken from the previous solution until no
/// force changes sign. Refused when a loaded set has no such equilibrium (a mesh would have
/// to lift off: an unloaded planet has no unique position in its backlash).
pub(super) fn start_in_equilibrium(
    sys: &Planetary,
    t0: f64,
    y: &mut State,
) -> Result<(), ModelError> {
    let set = &sys.set;
    let idx = active(set);
    let kins = sys.kins(t0, y);
    let zd: Vec<f64> = y.as_slice()[ZD..ZD + NZ].to_vec();
    let w = set.absolute(&zd);
    let mut tau = [0.0; NA];
    for (f, p) in sys.ports.iter().enumerate() {
        if set.held != Some(f) {
            tau[f] = p.torque(&sys.inputs, t0, w[f]);
        }
    }
    if tau.iter().all(|t| *t == 0.0) {
        return Ok(());
    }
    let mut q = [0.0; NZ];
    set.generalized(&tau, &mut q);
    let mut k = [0.0; SLOTS];
    let mut offset = [0.0; SLOTS];
    for s in sys.slots() {
        let kin = kins[s].expect("slot in use");
        k[s] = sys.meshes[s].stiffness.at(kin.phase);
        // x = delta - e - e_n: the offset of delta where the spring is relaxed.
        let (d, _) = sys.deflection(s, y);
        offset[s] = kin.e
            + (incidence(set, s)
                .iter()
                .zip(y.as_slice())
                .map(|(c, z)| c * z)
                .sum::<f64>()
                - d);
    }
    let large: Vec<usize> = idx
        .iter()
        .copied()
        .filter(|&i| i == L0 || i == L1)
        .collect();
    let m = mass(set, &idx);
    let kk = stiffness(sys, &idx, &k);
    let mut flank = [0.0; SLOTS];
    for _ in 0..(2 * SLOTS) {
        // Unknowns: the deflection coordinates (the large ones' positions stay) and the large
        // accelerations, in the columns of the large coordinates.
        let mut a = kk.clone();
        let mut rhs = DVector::from_fn(idx.len(), |r, _| q[idx[r]]);
        for s in sys.slots() {
            let c = incidence(set, s);
            let x0 = offset[s] + sys.meshes[s].b * flank[s];
            for (r, &i) in idx.iter().enumerate() {
                rhs[r] += k[s] * c[i] * x0;
            }
        }
        for (col, &l) in large.iter().enumerate() {
            let lc = idx.iter().position(|&i| i == l).expect("active");
            let _ = col;
            for r in 0..idx.len() {
                a[(r, lc)] = m[(r, lc)];
            }
        }
        let sol = a.lu().solve(&rhs).ok_or_else(|| {
            ModelError::var(
                "startInEquilibrium",
                "the set has no static equilibrium under the start torques (singular stiffness)",
            )
        })?;
        let mut zs = [0.0; NZ];
        for (r, &i) in idx.iter().enumerate() {
            if !large.contains(&i) {
                zs[i] = sol[r];
            }
        }
        let mut changed = false;
        let mut forces = [0.0; SLOTS];
        for s in sys.slots() {
            let c = incidence(set, s);
            let delta: f64 = c.iter().zip(&zs).map(|(a, b)| a * b).sum();
            let f = k[s] * (delta - offset[s] - sys.meshes[s].b * flank[s]);
            forces[s] = f;
            let want = if sys.meshes[s].b == 0.0 {
                0.0
            } else {
                f.signum() * (f != 0.0) as i32 as f64
            };
            if want != flank[s] {
                changed = true;
                flank[s] = want;
            }
        }
        if !changed {
            for i in 0..NZ {
                if !large.contains(&i) && set.active[i] {
                    y[i] = zs[i];
                }
            }
            // The teeth at rest on the flanks: delta' = e' on every mesh is not possible for
            // all meshes at once; the deflections start at rest relative to the rigid motion.
            let _ = Contact::Drive;
            return Ok(());
        }
    }
    Err(ModelError::var(
        "startInEquilibrium",
        "no static equilibrium with every mesh in contact under the start torques (a planet would lift off its mesh: start without startInEquilibrium)",
    ))
}

/// Natural frequencies \[Hz\] of the set at mean mesh stiffness (every mesh in contact),
/// ascending, with the mode type: a planet mode if the central members stay at rest (their
/// rotations below 1e-6 of the planets'), a rotational mode otherwise. A zero frequency is
/// the set's rigid motion (a mechanism when fewer than two members are held or loaded).
pub(super) fn natural_frequencies(sys: &Planetary) -> Result<Vec<(f64, &'static str)>, ModelError> {
    let set = &sys.set;
    let idx = active(set);
    let mut k = [0.0; SLOTS];
    for s in sys.slots() {
        k[s] = sys.meshes[s].k_mean();
    }
    let (f, modes) =
        crate::physics::modal::lumped_frequencies(&mass(set, &idx), &stiffness(sys, &idx, &k))
            .map_err(|e| ModelError::msg(format!("natural frequencies of the set: {e:?}")))?;
    let mut out = Vec::with_capacity(f.len());
    for (i, fi) in f.iter().enumerate() {
        let mut z = [0.0; NZ];
        for (r, &c) in idx.iter().enumerate() {
            z[c] = modes[(r, i)];
        }
        let a = set.absolute(&z);
        let central = (0..3).map(|j| (a[j] * set.rb[0]).abs()).fold(0.0, f64::max);
        let planets = (A_P1..NA)
            .map(|j| (a[j] * set.rb[1]).abs())
            .fold(0.0, f64::max);
        let kind = if *fi == 0.0 || fi.abs() < 1e-9 * f.last().copied().unwrap_or(1.0) {
            "rigid motion"
        } else if central < 1e-6 * planets {
            "planet mode"
        } else {
            "rotational mode"
        };
        out.push((*fi, kind));
    }
    Ok(out)
}

/// Tolerance scales: angles, speeds and energies relative; the deflection coordinates
/// absolute at the mesh length scale `L = max(sum |TE|, F/k, 1 um)` over the meshes (`F/k`
/// the spring deflection of the start state, the static one when the set starts in
/// equilibrium: as GearStage's `F_s/k`; not the backlash offset, which `delta` carries but
/// the error of the spring deflection does not depend on) and their rates at the fastest
/// mesh frequency. Returns `(nominal, rel)`.
pub(super) fn tolerances(
    sys: &Planetary,
    mode: &SetMode,
    t0: f64,
    y: &State,
    rtol: f64,
) -> (State, State) {
    let v = sys.eval(mode, t0, y);
    let mut l: f64 = 1e-6;
    let mut w_n: f64 = 0.0;
    for s in sys.slots() {
        let m = &sys.meshes[s];
        l = l.max(m.length_scale(v.mesh[s].force.f));
        w_n = w_n.max((m.k_ref() / sys.m_red[s / MAX_PLANETS]).sqrt());
    }
    let w0 = (0..NZ).map(|i| y[ZD + i].abs()).fold(1.0, f64::max);
    let e_ref = sys
        .set
        .kinetic(&y.as_slice()[ZD..ZD + NZ])
        .max(0.5 * sys.meshes[0].k_ref() * l * l);
    let mut nominal = State::zeros();
    let mut rel = State::zeros();
    for i in 0..NZ {
        let large = i == L0 || i == L1;
        nominal[i] = if large { 1.0 } else { l };
        nominal[ZD + i] = if large { w0 } else { l * w_n };
        rel[i] = if large { rtol } else { 0.0 };
        rel[ZD + i] = rel[i];
    }
    for i in [E_IN, E_DISS, E_EXC] {
        nominal[i] = e_ref;
        rel[i] = rtol;
    }
    (nominal, rel)
}
