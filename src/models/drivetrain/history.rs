//! History of the travelling waves of one wave-method shaft inside the Drivetrain (the wave-method paper,
//! eq. 2.4: the equations of motion with "shifted arguments" `t - T_d`).
//!
//! With `c+ = Z w - T` carried from end `a` to end `b` and `c- = Z w + T` from `b` to `a` in
//! the travel time `T_d` ([`crate::physics::wave_line`]):
//! * `T(0,t) = cb(t - T_d) - Z w_a(t)`, `ca(t) = 2 Z w_a(t) - cb(t - T_d)`;
//! * `T(L,t) = Z w_b(t) - ca(t - T_d)`, `cb(t) = 2 Z w_b(t) - ca(t - T_d)`.
//!
//! The waves leaving the ends are recorded on the grid `t_j = t0 + j*dt`, `dt = T_d/n`, from
//! the solver's dense output of every accepted step; `ca(t_j)` needs `cb(t_j - T_d) =
//! cb(t_{j-n})`, a grid value, so the recursion itself is exact. The delayed values the
//! right-hand side reads between grid points are cubic Lagrange interpolants (error
//! `O(dt^4)`, the order of the solver's dense output). Before `t0` the line is at rest
//! relative to the start state (no torque, uniform speed): `ca = Z w_a0`, `cb = Z w_b0`; or,
//! for the static start ([`WaveHistory::preload`]), twisted and accelerating uniformly.
//! The ring buffer keeps `2n + 8` grid values, enough for one step of up to `T_d` and a
//! rollback inside it.
use serde::{Deserialize, Serialize};

/// Wave history of one shaft.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WaveHistory {
    /// Impedance `Z` \[N.m.s/rad\] and travel time `T_d` \[s\].
    pub z: f64,
    pub td: f64,
    /// Cells per travel time.
    pub n: usize,
    pub dt: f64,
    pub t0: f64,
    /// Values before `t0`: `init + slope (t - t0)`.
    init: [f64; 2],
    /// \[N.m/s\]; 0 but for a preloaded line under uniform acceleration.
    slope: [f64; 2],
    /// Index of the newest grid value recorded (0: none after `t0`).
    pub last: i64,
    /// `ca`, `cb` of grid point `j` at slot `j mod cap`.
    ca: Vec<f64>,
    cb: Vec<f64>,
}

impl WaveHistory {
    /// A line at rest relative to end speeds `w_a`, `w_b` at `t0`, `n >= 8` cells per travel
    /// time.
    pub fn new(z: f64, td: f64, n: usize, t0: f64, w_a: f64, w_b: f64) -> WaveHistory {
        let cap = 2 * n + 8;
        WaveHistory {
            z,
            td,
            n,
            dt: td / n as f64,
            t0,
            init: [z * w_a, z * w_b],
            slope: [0.0; 2],
            last: 0,
            ca: vec![0.0; cap],
            cb: vec![0.0; cap],
        }
    }

    /// The line before `t0` in the quasi-static state of the static start: both ends at speed
    /// `w` at `t0` and accelerating at `alpha` \[rad/s2\] with the shaft, internal torques
    /// `t_a` at end a and `t_b = t_a + J_s alpha` at end b (`J_s = Z T_d = rho I_p l`, the
    /// shaft's own inertia, takes the difference). That is d'Alembert's exact solution `w(x,
    /// t) = w + alpha (t - t0)`, `T(x) = t_a + (t_b - t_a) x/l`, whose waves are `ca(t) = Z w -
    /// t_a + Z alpha (t - t0)` leaving end a and `cb(t) = Z w + t_b + Z alpha (t - t0)` leaving
    /// end b; the end torques then read `T(0) = t_a`, `T(L) = t_b` at `t0`.
    pub fn preload(&mut self, w: f64, t_a: f64, t_b: f64, alpha: f64) {
        self.init = [self.z * w - t_a, self.z * w + t_b];
        self.slope = [self.z * alpha; 2];
    }

    /// Wave `w` before `t0` at `s`.
    #[inline]
    fn before(&self, w: usize, s: f64) -> f64 {
        if self.slope[w] == 0.0 {
            self.init[w]
        } else {
            self.init[w] + self.slope[w] * (s - self.t0)
        }
    }

    fn cap(&self) -> i64 {
        self.ca.len() as i64
    }

    /// Grid value `j` of wave `w` (0: `ca`, 1: `cb`).
    fn at(&self, w: usize, j: i64) -> f64 {
        if j <= 0 {
            return self.before(w, self.time(j));
        }
        let slot = j.rem_euclid(self.cap()) as usize;
        if w == 0 {
            self.ca[slot]
        } else {
            self.cb[slot]
        }
    }

    /// Wave `w` at time `s` by cubic Lagrange interpolation on the grid (the stencil is
    /// shifted back where it would reach past the newest value).
    fn interp(&self, w: usize, s: f64) -> f64 {
        let u = (s - self.t0) / self.dt;
        let j = u.floor();
        if j <= -2.0 {
            return self.before(w, s);
        }
        let mut j0 = j as i64 - 1;
        if j0 + 3 > self.last {
            j0 = (self.last - 3).max(-3);
        }
        let x = u - j0 as f64;
        let (f0, f1, f2, f3) = (
            self.at(w, j0),
            self.at(w, j0 + 1),
            self.at(w, j0 + 2),
            self.at(w, j0 + 3),
        );
        // Lagrange basis on the nodes 0, 1, 2, 3.
        let (x1, x2, x3) = (x - 1.0, x - 2.0, x - 3.0);
        -f0 * x1 * x2 * x3 / 6.0 + f1 * x * x2 * x3 / 2.0 - f2 * x * x1 * x3 / 2.0
            + f3 * x * x1 * x2 / 6.0
    }

    /// End torques `(T(0,t), T(L,t))` \[N.m\] (internal torque at each end) for end speeds
    /// `w_a`, `w_b` at `t`.
    #[inline]
    pub fn end_torques(&self, t: f64, w_a: f64, w_b: f64) -> (f64, f64) {
        let s = t - self.td;
        (
            self.interp(1, s) - self.z * w_a,
            self.z * w_b - self.interp(0, s),
        )
    }

    /// Grid times not yet recorded up to `t1`, as indices.
    pub fn pending(&self, t1: f64) -> std::ops::RangeInclusive<i64> {
        let j1 = ((t1 - self.t0) / self.dt).floor() as i64;
        self.last + 1..=j1
    }

    /// Time of grid point `j`.
    pub fn time(&self, j: i64) -> f64 {
        self.t0 + j as f64 * self.dt
    }

    /// Records grid point `j = last + 1` from the end speeds there.
    pub fn record(&mut self, j: i64, w_a: f64, w_b: f64) {
        debug_assert_eq!(j, self.last + 1);
        let ca = 2.0 * self.z * w_a - self.at(1, j - self.n as i64);
        let cb = 2.0 * self.z * w_b - self.at(0, j - self.n as i64);
        let slot = j.rem_euclid(self.cap()) as usize;
        self.ca[slot] = ca;
        self.cb[slot] = cb;
        self.last = j;
    }

    /// Voids the grid values after `t`.
    pub fn truncate(&mut self, t: f64) {
        let j = ((t - self.t0) / self.dt).floor() as i64;
        self.last = self.last.min(j.max(0));
    }

    /// Largest solver step \[s\] whose delayed reads stay on recorded values: `T_d - 4 dt`.
    pub fn step_bound(&self) -> f64 {
        self.td - 4.0 * self.dt
    }

    /// Whether a history read back from an FMU state fits `fresh` (same line) and is finite.
    pub fn consistent_with(&self, fresh: &WaveHistory) -> bool {
        self.z == fresh.z
            && self.td == fresh.td
            && self.n == fresh.n
            && self.dt == fresh.dt
            && self.t0 == fresh.t0
            && self.ca.len() == fresh.ca.len()
            && self.cb.len() == fresh.cb.len()
            && self.last >= 0
            && self
                .init
                .iter()
                .chain(self.slope.iter())
                .all(|v| v.is_finite())
            && self.ca.iter().chain(self.cb.iter()).all(|v| v.is_finite())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A line driven at end `a` with speed `w_a(t)` and held at `b` (`w_b = 0`): the torque
    /// at `b` is `-Z (w_a(t - T_d) + ...)`: the first wave arrives after exactly `T_d`.
    #[test]
    fn wave_arrives_after_travel_time() {
        let (z, td) = (100.0, 1e-3);
        let mut h = WaveHistory::new(z, td, 32, 0.0, 0.0, 0.0);
        let w_a = |t: f64| if t > 0.0 { (t * 1e3).sin() } else { 0.0 };
        // The ring keeps 2n + 8 grid values: record to just past the reads.
        for j in h.pending(1.6 * td) {
            let t = h.time(j);
            h.record(j, w_a(t), 0.0);
        }
        // Before T_d end b feels nothing; after it, T(L) = -ca(t - T_d) = -2 Z w_a(t - T_d).
        let (_, tl) = h.end_torques(0.9 * td, 0.0, 0.0);
        assert_eq!(tl, 0.0);
        let t = 1.5 * td;
        let (_, tl) = h.end_torques(t, 0.0, 0.0);
        let exact = -2.0 * z * w_a(t - td);
        assert!((tl - exact).abs() < 1e-6 * exact.abs(), "{tl} vs {exact}");
    }

    #[test]
    fn interpolation_is_cubic_exact() {
        let mut h = WaveHistory::new(1.0, 1.0, 16, 0.0, 0.0, 0.0);
        // ca(t) = 2 w_a(t) - cb(t - 1) with w_b = 0 and cb = -ca(t-1): feed a cubic w_a on
        // the first travel time, where cb(t - 1) = 0.
        let w = |t: f64| 0.5 * t * t * t - t * t + 0.25 * t;
        for j in h.pending(1.0) {
            h.record(j, w(h.time(j)), 0.0);
        }
        for &s in &[0.3, 0.55, 0.71] {
            let v = h.interp(0, s);
            assert!((v - 2.0 * w(s)).abs() < 1e-12, "{v} vs {}", 2.0 * w(s));
        }
    }

    #[test]
    fn truncate_voids_the_values_after_it() {
        let (z, td) = (50.0, 1e-3);
        let wa = |t: f64| (t * 3e3).sin();
        let wb = |t: f64| 0.3 * (t * 2e3).cos();
        let (tc, t1) = (1.37e-3, 1.9e-3);
        // Trajectory A to t1, back to tc, trajectory B to t1 ...
        let mut h = WaveHistory::new(z, td, 16, 0.0, 0.0, 0.0);
        for j in h.pending(t1) {
            let t = h.time(j);
            h.record(j, wa(t), wb(t));
        }
        h.truncate(tc);
        for j in h.pending(t1) {
            let t = h.time(j);
            h.record(j, 2.0 * wa(t), wb(t));
        }
        // ... equals A to tc, then B.
        let mut g = WaveHistory::new(z, td, 16, 0.0, 0.0, 0.0);
        for j in g.pending(t1) {
            let t = g.time(j);
            let k = if t <= tc { 1.0 } else { 2.0 };
            g.record(j, k * wa(t), wb(t));
        }
        assert_eq!(h, g);
        for &t in &[1.5e-3, 2.2e-3, 2.8e-3] {
            assert_eq!(h.end_torques(t, 0.1, 0.2), g.end_torques(t, 0.1, 0.2));
        }
    }
}
