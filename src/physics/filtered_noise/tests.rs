use super::*;
use std::f64::consts::TAU;

/// 50 Hz filter, damping ratio 0.3, standard deviation 10 um, grid 0.1 ms.
fn filter() -> NoiseFilter {
    let wn = TAU * 50.0;
    let (b1, b2) = (2.0 * 0.3 * wn, wn * wn);
    let sigma = 1e-5;
    NoiseFilter {
        b1,
        b2,
        q: 2.0 * b1 * b2 * sigma * sigma,
        dt: 1e-4,
    }
}

#[test]
fn transition_is_the_exact_solution_of_the_filter() {
    let f = filter();
    let (phi, q) = f.transition();
    let s = 0.5 * f.b1;
    let wd = (f.b2 - s * s).sqrt();
    let t = f.dt;
    let (c, sn, ex) = ((wd * t).cos(), (wd * t).sin(), (-s * t).exp());
    let expect = Matrix2::new(
        ex * (c + s / wd * sn),
        ex * sn / wd,
        -ex * f.b2 * sn / wd,
        ex * (c - s / wd * sn),
    );
    assert!(
        (phi - expect).norm() < 1e-12 * expect.norm(),
        "{phi} {expect}"
    );
    // Q = P - Phi P Phi' (stationarity), checked where the difference is well conditioned
    let big = NoiseFilter { dt: 2e-3, ..f };
    let (phi, q2) = big.transition();
    let p = Matrix2::new(big.variance(), 0.0, 0.0, big.rate_variance());
    let expect = p - phi * p * phi.transpose();
    assert!((q2 - expect).norm() < 1e-9 * expect.norm(), "{q2} {expect}");
    // small step: Q ~ q [[dt^3/3, dt^2/2], [dt^2/2, dt]]
    assert!((q[(1, 1)] / (f.q * t) - 1.0).abs() < 0.05);
    assert!((q[(0, 0)] / (f.q * t.powi(3) / 3.0) - 1.0).abs() < 0.05);
}

#[test]
fn same_seed_same_path_other_seed_other_path_and_state_round_trip() {
    let f = filter();
    let mut a = NoisePath::new(f, 7, 0.0);
    let mut b = NoisePath::new(f, 7, 0.0);
    let mut c = NoisePath::new(f, 8, 0.0);
    // a in one go, b in pieces with trimming: identical samples
    assert!(a.extend_to(0.05));
    for k in 1..=50 {
        b.forget_before(k as f64 * 1e-3 - 1e-3);
        assert!(b.extend_to(k as f64 * 1e-3));
    }
    c.extend_to(0.05);
    // b kept only the samples from t = 0.049 s on
    assert_eq!(b.sample(489), None);
    for n in 490..500 {
        assert_eq!(a.sample(n), b.sample(n));
    }
    for n in 0..500 {
        assert!(a.sample(n).is_some());
        assert_ne!(a.sample(n), c.sample(n));
    }
    // serialized state continues bit for bit (the generator state is part of it)
    let bytes = postcard::to_allocvec(&b).unwrap();
    let mut r: NoisePath = postcard::from_bytes(&bytes).unwrap();
    assert!(r.is_consistent(&NoisePath::new(f, 7, 0.0)));
    r.extend_to(0.1);
    b.extend_to(0.1);
    a.extend_to(0.1);
    for n in 900..1000 {
        assert_eq!(r.sample(n), b.sample(n));
        assert_eq!(r.sample(n), a.sample(n));
    }
}

#[test]
fn interpolant_hits_the_samples_and_is_c1() {
    let f = filter();
    let mut p = NoisePath::new(f, 1, 0.25);
    p.extend_to(0.3);
    for n in 1..400 {
        let t = p.grid(n);
        let z = p.sample(n).unwrap();
        let (e, de) = p.eval(t);
        assert!((e - z[0]).abs() < 1e-12 * f.variance().sqrt(), "{n}");
        assert!((de - z[1]).abs() < 1e-9 * f.rate_variance().sqrt(), "{n}");
        // both sides of the grid point
        let h = 1e-9 * f.dt;
        let (el, dl) = p.eval(t - h);
        let (er, dr) = p.eval(t + h);
        assert!((el - er).abs() < 1e-6 * f.variance().sqrt());
        assert!((dl - dr).abs() < 1e-5 * f.rate_variance().sqrt());
        assert_eq!(p.segment(t), n);
        assert!((p.to_next_grid(t) - f.dt).abs() < 1e-9 * f.dt);
    }
}

/// Batch means: mean and standard error of per-batch estimates.
fn mean_se(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - m) * (x - m)).sum::<f64>() / (n - 1.0);
    (m, (var / n).sqrt())
}

/// PSD of the sampled sequence: the continuous PSD folded at the sampling rate.
fn aliased_psd(f: &NoiseFilter, freq: f64) -> f64 {
    let fs = 1.0 / f.dt;
    (-4000..=4000).map(|k| f.psd(freq + k as f64 * fs)).sum()
}

#[test]
fn variance_and_psd_match_theory_over_a_long_run() {
    let f = filter();
    let mut p = NoisePath::new(f, 2026, 0.0);
    let seg_len = 4096usize;
    let n_seg = 200usize;
    let n = seg_len * n_seg;
    assert!(p.extend_to(n as f64 * f.dt));
    let e: Vec<f64> = (0..n as i64).map(|i| p.sample(i).unwrap()[0]).collect();
    // variance: per-segment estimates (segments are ~40 correlation times long)
    let vars: Vec<f64> = e
        .chunks(seg_len)
        .map(|c| c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64)
        .collect();
    let (v, se) = mean_se(&vars);
    let theory = f.variance();
    eprintln!("variance {v:.4e} m2, theory {theory:.4e} m2, standard error {se:.2e}");
    assert!(se < 0.03 * theory, "standard error {se} too large to test");
    assert!(
        (v - theory).abs() < 4.0 * se,
        "variance {v:e} vs theory {theory:e} (se {se:e})"
    );
    // velocity variance too
    let dv: Vec<f64> = (0..n as i64)
        .map(|i| p.sample(i).unwrap()[1])
        .collect::<Vec<_>>()
        .chunks(seg_len)
        .map(|c| c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64)
        .collect();
    let (v1, se1) = mean_se(&dv);
    assert!((v1 - f.rate_variance()).abs() < 4.0 * se1);
    // PSD: Welch (Hann window, non-overlapping segments), one DFT bin at a time; the
    // two-sided estimate at bin k is dt/(L*U) |sum w_i e_i exp(-2 pi i k i/L)|^2, U = mean(w^2).
    let w: Vec<f64> = (0..seg_len)
        .map(|i| 0.5 - 0.5 * (TAU * i as f64 / seg_len as f64).cos())
        .collect();
    let u = w.iter().map(|x| x * x).sum::<f64>() / seg_len as f64;
    let df = 1.0 / (seg_len as f64 * f.dt);
    for &bin in &[4usize, 10, 16, 20, 24, 40, 80, 160, 400] {
        let freq = bin as f64 * df;
        let per_seg: Vec<f64> = e
            .chunks(seg_len)
            .map(|c| {
                let (mut re, mut im) = (0.0, 0.0);
                for (i, (x, wi)) in c.iter().zip(&w).enumerate() {
                    let a = TAU * (bin * i % seg_len) as f64 / seg_len as f64;
                    re += wi * x * a.cos();
                    im -= wi * x * a.sin();
                }
                f.dt / (seg_len as f64 * u) * (re * re + im * im)
            })
            .collect();
        let (s, se) = mean_se(&per_seg);
        let theory = aliased_psd(&f, freq);
        eprintln!(
            "PSD {freq:7.2} Hz: {s:.4e} vs {theory:.4e} m2/Hz ({:+.2} standard errors)",
            (s - theory) / se
        );
        // window leakage: the Hann window smooths over ~2 bins (2.4 Hz) a peak 30 Hz wide,
        // a relative bias below 1 %; allow it on top of 4 standard errors.
        assert!(se < 0.1 * theory);
        assert!(
            (s - theory).abs() < 4.0 * se + 0.01 * theory,
            "PSD at {freq} Hz: {s:e} vs {theory:e} (se {se:e})"
        );
    }
}
