//! `sin(j*phase)` and `cos(j*phase)` for j = 1..n from one `sin_cos` and the angle-addition
//! recurrence `cos((j+1)p) = cos(jp)cos(p) - sin(jp)sin(p)`, `sin((j+1)p) = sin(jp)cos(p) + cos(jp)sin(p)`.
//! Shared by the Fourier stiffness and the transmission-error terms at mesh orders, which
//! are harmonics of the same mesh phase.

/// Most harmonics kept.
pub const MAX_HARMONICS: usize = 8;

#[derive(Clone, Copy, Debug, Default)]
pub struct Harmonics {
    /// `s[j-1] = sin(j*phase)`.
    pub s: [f64; MAX_HARMONICS],
    /// `c[j-1] = cos(j*phase)`.
    pub c: [f64; MAX_HARMONICS],
}

impl Harmonics {
    /// Harmonics 1..=n of `phase` (n <= 8; none for n = 0).
    #[inline]
    pub fn new(phase: f64, n: usize) -> Self {
        let mut h = Harmonics::default();
        if n == 0 {
            return h;
        }
        let (s1, c1) = phase.sin_cos();
        let (mut s, mut c) = (s1, c1);
        for j in 0..n.min(MAX_HARMONICS) {
            h.s[j] = s;
            h.c[j] = c;
            let cn = c * c1 - s * s1;
            s = s * c1 + c * s1;
            c = cn;
        }
        h
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recurrence_matches_direct_trig() {
        for i in 0..100 {
            let p = -500.0 + 10.37 * i as f64;
            let h = Harmonics::new(p, 8);
            for j in 0..8 {
                let jp = (j + 1) as f64 * p;
                // The direct argument j*p itself carries a rounding error of eps*|j*p|.
                let tol = 8.0 * f64::EPSILON * (1.0 + jp.abs());
                assert!(
                    (h.s[j] - jp.sin()).abs() < tol && (h.c[j] - jp.cos()).abs() < tol,
                    "{p} {j}"
                );
            }
        }
    }
}
