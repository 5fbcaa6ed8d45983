//! Natural frequencies and mode shapes of the linearised drive.
use super::*;

/// Linearised chain at mean mesh stiffness: DOF mass matrix and, per connection, the
/// stiffness it adds (`lumped`) or the wave shaft it is. The planets of planetary stages are
/// coordinates after the chain's DOFs (their absolute angles, inertia `J_p`), each joined to
/// the sun's and the carrier's DOFs by its sun mesh `delta_sn = rb_s phi_s - (rb_s + rb_p)
/// phi_c + rb_p phi_n` and its ring mesh `delta_rn = -(rb_r - rb_p) phi_c - rb_p phi_n`.
pub(super) fn natural_frequencies(sys: &Train) -> Result<([f64; N_FREQ], String), ModelError> {
    let nd = sys.n_dof();
    let n_pl: usize = sys.planetary.iter().map(|p| p.n).sum();
    let ns = nd + n_pl;
    let mut jd = sys.j_dof.clone();
    for ps in &sys.planetary {
        jd.extend(std::iter::repeat_n(ps.j_p, ps.n));
    }
    let m = DMatrix::from_diagonal(&nalgebra::DVector::from_vec(jd));
    // Static part of K and the wave shafts (k, Z, T_d).
    let mut k = DMatrix::<f64>::zeros(ns, ns);
    let mut waves = Vec::new();
    for (i, c) in sys.conns.iter().enumerate() {
        let (ga, gb, kc) = match *c {
            Conn::Massless { c, .. } => (1.0, -1.0, c),
            Conn::Mesh { stage, rb_a, rb_b } => (rb_a, rb_b, sys.meshes[stage].k_mean()),
            Conn::Planetary { p, .. } => {
                let ps = &sys.planetary[p];
                let (ks, kc) = ps.members(i);
                let [rbs, rbp, _, rbr] = ps.rb;
                for n in 0..ps.n {
                    let pn = nd + ps.planet0 + n;
                    let springs = [
                        (
                            sys.meshes[ps.sun[n]].k_mean(),
                            [(ks, rbs), (kc, -(rbs + rbp)), (pn, rbp)],
                        ),
                        (
                            sys.meshes[ps.ring[n]].k_mean(),
                            [(kc, -(rbr - rbp)), (pn, -rbp), (pn, 0.0)],
                        ),
                    ];
                    for (kk, g) in springs {
                        for &(a, ga) in &g {
                            for &(b, gb) in &g {
                                k[(a, b)] += kk * ga * gb;
                            }
                        }
                    }
                }
                continue;
            }
            Conn::Wave { line, .. } => {
                let l = &sys.lines.borrow()[line];
                waves.push((i, l.z, l.td));
                continue;
            }
        };
        // Potential kc/2 (ga phi_i - gb phi_{i+1})^2 (shafts: ga = 1, gb = -1 gives the twist).
        let (a, b) = (ga, -gb);
        k[(i, i)] += kc * a * a;
        k[(i + 1, i + 1)] += kc * b * b;
        k[(i, i + 1)] += kc * a * b;
        k[(i + 1, i)] += kc * a * b;
    }
    let mut freqs = [0.0; N_FREQ];
    let mut report = String::new();
    if waves.is_empty() {
        let (f, modes) = modal::lumped_frequencies(&m, &k).map_err(modal_error)?;
        report.push_str("natural frequencies of the linearised drive (lumped shafts, mean mesh stiffness); mode shapes = DOF angles (motor first), mass-normalized:");
        for (i, fi) in f.iter().skip(1).take(N_FREQ).enumerate() {
            freqs[i] = *fi;
            let shape: Vec<String> = modes
                .column(i + 1)
                .iter()
                .map(|v| format!("{v:.4e}"))
                .collect();
            report.push_str(&format!(
                "\n  f{} = {fi:.3} Hz: [{}]",
                i + 1,
                shape.join(", ")
            ));
        }
        return Ok((freqs, report));
    }
    // Wave shafts: det(K_static + D_wave(w) - w^2 M) = 0, scanned up to the frequency of the
    // stiffest lumped element or 40 travel-time harmonics, whichever is higher.
    let td_min = waves.iter().map(|w| w.2).fold(f64::INFINITY, f64::min);
    let dyn_matrix = |w: f64| {
        let mut a = &k - &m * (w * w);
        for &(i, z, td) in &waves {
            let d = modal::wave_shaft_stiffness(z, td, w);
            a[(i, i)] += d[0][0];
            a[(i, i + 1)] += d[0][1];
            a[(i + 1, i)] += d[1][0];
            a[(i + 1, i + 1)] += d[1][1];
        }
        a
    };
    let lumped_top = modal::lumped_frequencies(&m, &k)
        .map_err(modal_error)?
        .0
        .last()
        .copied()
        .unwrap_or(0.0);
    let w_max = (TAU * lumped_top * 1.5)
        .max(4.0 * TAU / td_min.max(1e-12))
        .min(1e7);
    let w_min = 1e-3 * TAU;
    // The determinant on stack matrices (unused rows: identity), each row divided by its
    // mass (no overflow): one evaluation costs about a microsecond. With planets beyond the
    // chain's largest size, a larger stack matrix.
    let roots = if ns <= MAX_BODIES {
        modal::roots(
            scaled_det::<MAX_BODIES>(&k, &m, ns, &waves),
            w_min,
            w_max,
            SCAN_INTERVALS,
        )
    } else {
        modal::roots(
            scaled_det::<{ MAX_BODIES + MAX_DT_PLANETS }>(&k, &m, ns, &waves),
            w_min,
            w_max,
            SCAN_INTERVALS,
        )
    };
    report.push_str("natural frequencies of the linearised drive (wave shafts: roots of det(D(w) - w^2 M)); mode shapes = DOF angles (motor first), normalized to the largest:");
    for (i, r) in roots.iter().take(N_FREQ).enumerate() {
        freqs[i] = r / TAU;
        let shape = mode_shape(dyn_matrix(*r));
        report.push_str(&format!(
            "\n  f{} = {:.3} Hz: [{}]",
            i + 1,
            freqs[i],
            shape.join(", ")
        ));
    }
    Ok((freqs, report))
}

/// `det(K + D(w) - w^2 M)` with each row divided by its mass, on a `D x D` stack matrix
/// whose rows beyond `ns` are the identity's.
fn scaled_det<'a, const D: usize>(
    k: &DMatrix<f64>,
    m: &DMatrix<f64>,
    ns: usize,
    waves: &'a [(usize, f64, f64)],
) -> impl Fn(f64) -> f64 + 'a
where
    nalgebra::Const<D>: nalgebra::DimMin<nalgebra::Const<D>, Output = nalgebra::Const<D>>,
{
    let mut k_s = nalgebra::SMatrix::<f64, D, D>::identity();
    let mut inv_m = [0.0; D];
    for i in 0..ns {
        inv_m[i] = 1.0 / m[(i, i)];
        for j in 0..ns {
            k_s[(i, j)] = k[(i, j)] * inv_m[i];
        }
    }
    move |w: f64| {
        let mut a = k_s;
        for i in 0..ns {
            a[(i, i)] -= w * w;
        }
        for &(i, z, td) in waves {
            let d = modal::wave_shaft_stiffness(z, td, w);
            a[(i, i)] += d[0][0] * inv_m[i];
            a[(i, i + 1)] += d[0][1] * inv_m[i];
            a[(i + 1, i)] += d[1][0] * inv_m[i + 1];
            a[(i + 1, i + 1)] += d[1][1] * inv_m[i + 1];
        }
        a.determinant()
    }
}

/// The natural-frequency computation's failure as the model's error.
fn modal_error(e: modal::ModalError) -> ModelError {
    ModelError::msg(format!(
        "natural frequencies of the linearised drive: {e} (inertias, stiffnesses or radii out of proportion)"
    ))
}

/// The mode shape at a root of `det(a(w)) = 0`: the right singular vector of the smallest
/// singular value of `a`, normalized to its largest entry; empty if the SVD does not converge
/// within its iteration bound.
fn mode_shape(a: DMatrix<f64>) -> Vec<String> {
    if !a.iter().all(|x| x.is_finite()) {
        return Vec::new();
    }
    let iterations = modal::ITERATIONS_PER_ROW * a.nrows().max(1);
    let Some(svd) =
        nalgebra::SVD::try_new_unordered(a, false, true, 5.0 * f64::EPSILON, iterations)
    else {
        return Vec::new();
    };
    let shape = svd.v_t.map(|vt| {
        let (imin, _) =
            svd.singular_values
                .iter()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |a, (j, &s)| if s < a.1 { (j, s) } else { a },
                );
        let row = vt.row(imin).transpose();
        let big = row.amax().max(1e-300);
        row.iter()
            .map(|v| format!("{:.4}", v / big))
            .collect::<Vec<_>>()
    });
    shape.unwrap_or_default()
}
