//! Squirrel-cage induction machine: the standard fifth-order space-vector (dq) model in the
//! synchronously rotating reference frame (Krause, Wasynczuk, Sudhoff, *Analysis of Electric
//! Machinery and Drive Systems*, 2nd ed., 2002, Ch. 6), rotor quantities referred
//! to the stator, amplitude-invariant transformation.
//!
//! Flux linkages \[Wb\] `psi = [psi_qs, psi_ds, psi_qr, psi_dr]`, currents \[A\] from
//! `psi_s = L_s i_s + L_m i_r`, `psi_r = L_m i_s + L_r i_r` (`L_s = L_ls + L_m`,
//! `L_r = L_lr + L_m`); with `w_e` the supply and `w_r = p w_m` the electrical rotor speed:
//! * `psi_qs' = v_qs - w_e psi_ds - R_s i_qs`,  `psi_ds' = v_ds + w_e psi_qs - R_s i_ds`;
//! * `psi_qr' = -(w_e - w_r) psi_dr - R_r i_qr`,  `psi_dr' = (w_e - w_r) psi_qr - R_r i_dr`;
//! * air-gap torque `T_e = 3/2 p (psi_ds i_qs - psi_qs i_ds)` \[N.m\].
//!
//! On a stiff grid of line voltage `V` (RMS) the frame is aligned with the phase-a voltage:
//! `v_qs = sqrt(2/3) V`, `v_ds = 0`. The fifth state is the rotor speed (mechanics in the model).
use nalgebra::Complex;
use serde::{Deserialize, Serialize};

/// Electrical parameters (SI: ohm, henry; `p` pole pairs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Machine {
    pub rs: f64,
    pub rr: f64,
    pub lls: f64,
    pub llr: f64,
    pub lm: f64,
    pub p: f64,
}

impl Machine {
    /// `[i_qs, i_ds, i_qr, i_dr]` from the flux linkages.
    #[inline]
    pub fn currents(&self, psi: &[f64; 4]) -> [f64; 4] {
        let (ls, lr) = (self.lls + self.lm, self.llr + self.lm);
        let det = ls * lr - self.lm * self.lm;
        let s = |a: f64, b: f64| (lr * a - self.lm * b) / det;
        let r = |a: f64, b: f64| (ls * b - self.lm * a) / det;
        [
            s(psi[0], psi[2]),
            s(psi[1], psi[3]),
            r(psi[0], psi[2]),
            r(psi[1], psi[3]),
        ]
    }

    /// Flux derivatives for stator voltages `(v_qs, v_ds)`, supply `w_e` and electrical
    /// rotor speed `w_r` \[rad/s\], with the currents `i` of `psi`.
    #[inline]
    pub fn flux_rates(
        &self,
        psi: &[f64; 4],
        i: &[f64; 4],
        v: (f64, f64),
        w_e: f64,
        w_r: f64,
    ) -> [f64; 4] {
        let ws = w_e - w_r;
        [
            v.0 - w_e * psi[1] - self.rs * i[0],
            v.1 + w_e * psi[0] - self.rs * i[1],
            -ws * psi[3] - self.rr * i[2],
            ws * psi[2] - self.rr * i[3],
        ]
    }

    /// Air-gap torque \[N.m\].
    #[inline]
    pub fn torque(&self, psi: &[f64; 4], i: &[f64; 4]) -> f64 {
        1.5 * self.p * (psi[1] * i[0] - psi[0] * i[1])
    }

    /// Steady-state torque from the per-phase equivalent circuit \[N.m\] (Krause Ch. 6):
    /// `T = 3 p |I_r|^2 R_r / (s w_e)` with `I_r` the rotor current of the circuit
    /// `R_s + j X_ls` in series with `j X_m || (R_r/s + j X_lr)`, fed by the RMS phase
    /// voltage `v_phase` at `w_e`. `s = (w_e - w_r)/w_e`, `s != 0`.
    pub fn equivalent_circuit_torque(&self, v_phase: f64, w_e: f64, s: f64) -> f64 {
        let j = Complex::new(0.0, 1.0);
        let zs = self.rs + j * (w_e * self.lls);
        let zm = j * (w_e * self.lm);
        let zr = self.rr / s + j * (w_e * self.llr);
        let z_par = zm * zr / (zm + zr);
        let i_s = v_phase / (zs + z_par);
        let i_r = i_s * zm / (zm + zr);
        3.0 * self.p * i_r.norm_sqr() * self.rr / (s * w_e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn machine() -> Machine {
        let x = |v: f64| v / (std::f64::consts::TAU * 60.0);
        Machine {
            rs: 0.262,
            rr: 0.187,
            lls: x(1.206),
            llr: x(1.206),
            lm: x(54.02),
            p: 2.0,
        }
    }

    #[test]
    fn currents_invert_the_flux_equations() {
        let m = machine();
        let psi = [3.0, -1.0, 2.5, -0.7];
        let i = m.currents(&psi);
        let (ls, lr) = (m.lls + m.lm, m.llr + m.lm);
        for k in 0..2 {
            assert!((ls * i[k] + m.lm * i[k + 2] - psi[k]).abs() < 1e-12);
            assert!((m.lm * i[k] + lr * i[k + 2] - psi[k + 2]).abs() < 1e-12);
        }
    }

    #[test]
    fn steady_state_of_the_dq_equations_gives_the_circuit_torque() {
        // Solve the 4 linear flux equations (rates = 0) at a fixed slip by Newton on the
        // linear map (one step is exact), then compare torques.
        let m = machine();
        let w_e = std::f64::consts::TAU * 60.0;
        let v = (2300.0 * (2.0f64 / 3.0).sqrt(), 0.0);
        for s in [0.005, 0.02, 0.1, 0.5, 1.0] {
            let w_r = (1.0 - s) * w_e;
            let f = |psi: &[f64; 4]| m.flux_rates(psi, &m.currents(psi), v, w_e, w_r);
            let f0 = f(&[0.0; 4]);
            let mut jac = nalgebra::Matrix4::zeros();
            for c in 0..4 {
                let mut e = [0.0; 4];
                e[c] = 1.0;
                let fc = f(&e);
                for r in 0..4 {
                    jac[(r, c)] = fc[r] - f0[r];
                }
            }
            let sol = jac.lu().solve(&(-nalgebra::Vector4::from(f0))).unwrap();
            let psi = [sol[0], sol[1], sol[2], sol[3]];
            let t_dq = m.torque(&psi, &m.currents(&psi));
            let t_ec = m.equivalent_circuit_torque(2300.0 / 3f64.sqrt(), w_e, s);
            assert!(
                (t_dq - t_ec).abs() < 1e-9 * t_ec,
                "s = {s}: {t_dq} vs {t_ec}"
            );
        }
    }
}
