//! Static transmission error (seeds 001, 002, 003):
//! `e(theta) = sum_j A_j sin(o_j*theta + p_j)` \[m\], j = 1..8, where `theta` is the pinion
//! angle `phi_a` (angle-driven) or `w_ref*t` (time-driven) and `o_j` a real order per pinion
//! revolution (1 for run-out, `z_a` for the mesh frequency, ...).
use serde::{Deserialize, Serialize};

/// Number of transmission-error harmonics.
pub const N_TE: usize = 8;

/// The active (non-zero amplitude) harmonics.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TransmissionError {
    terms: Vec<(f64, f64, f64)>,
}

impl TransmissionError {
    /// From amplitudes \[m\], orders \[1\] and phases \[rad\].
    pub fn new(amplitude: &[f64; N_TE], order: &[f64; N_TE], phase: &[f64; N_TE]) -> Self {
        let terms = (0..N_TE)
            .filter(|&j| amplitude[j] != 0.0)
            .map(|j| (amplitude[j], order[j], phase[j]))
            .collect();
        TransmissionError { terms }
    }

    /// Sum of the amplitudes \[m\] (a bound on `|e|`).
    pub fn amplitude_sum(&self) -> f64 {
        self.terms.iter().map(|t| t.0.abs()).sum()
    }

    /// `(e, de/dtheta)` \[m, m/rad\].
    #[inline]
    pub fn eval(&self, theta: f64) -> (f64, f64) {
        let (mut e, mut de) = (0.0, 0.0);
        for &(a, o, p) in &self.terms {
            let (s, c) = (o * theta + p).sin_cos();
            e += a * s;
            de += a * o * c;
        }
        (e, de)
    }

    /// `d2e/dtheta2` \[m/rad^2\].
    pub fn second_derivative(&self, theta: f64) -> f64 {
        self.terms
            .iter()
            .map(|&(a, o, p)| -a * o * o * (o * theta + p).sin())
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_finite_differences() {
        let mut a = [0.0; N_TE];
        let mut o = [0.0; N_TE];
        let mut p = [0.0; N_TE];
        (a[0], o[0], p[0]) = (1e-5, 14.0, 0.3);
        (a[3], o[3], p[3]) = (2e-6, 1.0, -1.0);
        let te = TransmissionError::new(&a, &o, &p);
        assert_eq!(te.terms.len(), 2);
        let h = 1e-6;
        for i in 0..50 {
            let th = -2.0 + 0.13 * i as f64;
            let (e, de) = te.eval(th);
            let want = 1e-5 * (14.0 * th + 0.3).sin() + 2e-6 * (th - 1.0).sin();
            assert!((e - want).abs() < 1e-18);
            let fd = (te.eval(th + h).0 - te.eval(th - h).0) / (2.0 * h);
            assert!((de - fd).abs() < 1e-12);
            let fd2 = (te.eval(th + h).1 - te.eval(th - h).1) / (2.0 * h);
            assert!((te.second_derivative(th) - fd2).abs() < 1e-10);
        }
    }
}
