//! Linear analyses of the set: the static equilibrium it may start in, its natural
//! frequencies at mean mesh stiffness, and the solver tolerances.
use super::set::*;
use super::system::*;
use super::*;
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
/// set accelerating rigidly (`z''` zero on every deflection), every mesh of a loaded planet on
/// the flank its force presses, `F = k(phase0) (delta - e - e_n - b sgn F)`, the load shared
/// as the stiffnesses and mesh errors decide. A planet whose mesh error keeps it off the load
/// carries nothing: its meshes (all of a planet's meshes carry the same force) sit in their
/// gaps, sharing the clearance equally. Solved as a linear system for the
/// deflections and the rigid accelerations, with the flanks and the unloaded planets taken
/// from the previous solution until they no longer change. Refused when that does not settle
/// (or no planet can carry the load), when an unloaded planet would have to accelerate with
/// the set (no force turns it: unbalanced start torques), or when a mesh error would put its
/// planet past its back flanks.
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
    // delta at which each mesh's spring is relaxed: x = delta - offset.
    let mut offset = [0.0; SLOTS];
    for s in sys.slots() {
        let kin = kins[s].expect("slot in use");
        k[s] = sys.meshes[s].stiffness.at(kin.phase);
        let c = incidence(set, s);
        let delta: f64 = c.iter().zip(y.as_slice()).map(|(c, z)| c * z).sum();
        offset[s] = delta - kin.x;
    }
    let large: Vec<usize> = idx
        .iter()
        .copied()
        .filter(|&i| i == L0 || i == L1)
        .collect();
    let m = mass(set, &idx);
    let row = |i: usize| idx.iter().position(|&r| r == i).expect("active");
    type Solution = ([f64; NZ], [f64; NZ]);
    // The deflections, and the rigid accelerations at the large coordinates.
    let solve = |loaded: &[bool; MAX_PLANETS], flank: f64| -> Result<Solution, ModelError> {
        let mut kk = k;
        for s in sys.slots() {
            if !loaded[s % MAX_PLANETS] {
                kk[s] = 0.0;
            }
        }
        let mut a = stiffness(sys, &idx, &kk);
        let mut rhs = DVector::from_fn(idx.len(), |r, _| q[idx[r]]);
        for s in sys.slots() {
            let c = incidence(set, s);
            let x0 = offset[s] + sys.meshes[s].b * flank;
            for (r, &i) in idx.iter().enumerate() {
                rhs[r] += kk[s] * c[i] * x0;
            }
        }
        // The rigid accelerations are unknowns in place of the large coordinates: their
        // columns carry the inertia of the rigid motion, M z'' (before an unloaded planet's
        // rows are replaced below, which have none).
        for &l in &large {
            let lc = row(l);
            for r in 0..idx.len() {
                a[(r, lc)] = m[(r, lc)];
            }
        }
        // An unloaded planet's own coordinates: its meshes (m of them) share the clearance
        // equally, x_s = x_p = x_r = (sigma - sum of their offsets)/m, so m delta_s - sigma =
        // m offset_s - sum (and the same for delta_p).
        for n in (0..set.n).filter(|&n| !loaded[n]) {
            let slots: Vec<usize> = sys.slots().filter(|s| s % MAX_PLANETS == n).collect();
            let meshes = slots.len() as f64;
            let sum: f64 = slots.iter().map(|&s| offset[s]).sum();
            let own = [(DS + n, n)]
                .into_iter()
                .chain(set.double.then_some((DP + n, PLANETS * MAX_PLANETS + n)));
            for (coord, s) in own {
                let r = row(coord);
                for c in 0..idx.len() {
                    a[(r, c)] = 0.0;
                }
                a[(r, r)] = meshes;
                a[(r, row(SIGMA))] = -1.0;
                rhs[r] = meshes * offset[s] - sum;
            }
        }
        let sol = a.lu().solve(&rhs).ok_or_else(|| {
            ModelError::var(
                "startInEquilibrium",
                "the set has no static equilibrium under the start torques (singular stiffness)",
            )
        })?;
        let (mut zs, mut acc) = ([0.0; NZ], [0.0; NZ]);
        for (r, &i) in idx.iter().enumerate() {
            if large.contains(&i) {
                acc[i] = sol[r];
            } else {
                zs[i] = sol[r];
            }
        }
        Ok((zs, acc))
    };
    let x = |zs: &[f64; NZ], s: usize| {
        incidence(set, s)
            .iter()
            .zip(zs)
            .map(|(a, b)| a * b)
            .sum::<f64>()
            - offset[s]
    };
    // The direction the load presses the meshes, from the set without backlash.
    let mut loaded = [false; MAX_PLANETS];
    loaded[..set.n].fill(true);
    let (z0, _) = solve(&loaded, 0.0)?;
    let press = (0..set.n).map(|n| k[n] * x(&z0, n)).sum::<f64>().signum();
    if press == 0.0 {
        return Ok(());
    }
    // Which planets carry load is a linear complementarity problem (a planet carries a force
    // pressing its flanks, or none with its meshes in their gaps): Murty's least-index
    // pivoting (Murty 1974) flips the first planet that violates it until none does.
    for _ in 0..(1 << (set.n + 2)) {
        let (zs, acc) = solve(&loaded, press)?;
        let violates = |n: usize| {
            let slots = sys.slots().filter(move |s| s % MAX_PLANETS == n);
            if loaded[n] {
                let b = sys.meshes[n].b;
                k[n] * (x(&zs, n) - b * press) * press < 0.0
            } else {
                slots
                    .into_iter()
                    .any(|s| x(&zs, s) * press > sys.meshes[s].b)
            }
        };
        match (0..set.n).find(|&n| violates(n)) {
            Some(n) => loaded[n] = !loaded[n],
            None => {
                if !loaded[..set.n].iter().any(|l| *l) {
                    break;
                }
                // An unloaded planet whose gaps the solution puts past its back flanks (a mesh
                // error larger than the clearance) would start wedged, loaded backwards: not a
                // state this start offers.
                let wedged = sys
                    .slots()
                    .find(|&s| !loaded[s % MAX_PLANETS] && x(&zs, s) * press < -sys.meshes[s].b);
                if let Some(s) = wedged {
                    return Err(ModelError::var(
                        "startInEquilibrium",
                        format!(
                            "planet {}'s mesh error would start it on its back flanks (past its backlash): start without startInEquilibrium",
                            s % MAX_PLANETS + 1
                        ),
                    ));
                }
                // A planet in its gaps has no force to turn it with the set: it can rest there
                // only while the set does not accelerate (its inertia torque below 1e-9 of a
                // loaded planet's mesh torque).
                let a = set.absolute(&acc);
                let n_loaded = loaded[..set.n].iter().filter(|l| **l).count() as f64;
                let mean = (0..set.n)
                    .filter(|&n| loaded[n])
                    .map(|n| (k[n] * (x(&zs, n) - sys.meshes[n].b * press)).abs())
                    .sum::<f64>()
                    / n_loaded;
                let adrift = (0..set.n).find(|&n| {
                    !loaded[n]
                        && [A_P1 + n, A_P2 + n]
                            .iter()
                            .any(|&p| (set.j[p] * a[p]).abs() > 1e-9 * set.rb[1] * mean)
                });
                if let Some(n) = adrift {
                    return Err(ModelError::var(
                        "startInEquilibrium",
                        format!(
                            "planet {} carries no load while the set accelerates under the start torques: it has no static state (balance the start torques, or start without startInEquilibrium)",
                            n + 1
                        ),
                    ));
                }
                for i in 0..NZ {
                    if !large.contains(&i) && set.active[i] {
                        y[i] = zs[i];
                    }
                }
                return Ok(());
            }
        }
    }
    Err(ModelError::var(
        "startInEquilibrium",
        "the static equilibrium under the start torques does not settle (the loaded planets and flanks keep changing): start without startInEquilibrium",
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
