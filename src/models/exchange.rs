//! Model Exchange: a model's continuous states, derivatives and event indicators handed to
//! a master's own solver, from the same systems the shared integrator runs in
//! Co-Simulation (no second copy of any physics).
//!
//! Between events the discrete mode (contact, `noPulling` regime, stiffness segment, load
//! segment) is held fixed, exactly as during a Co-Simulation step: the right-hand side is
//! then smooth in the states, the master locates the sign changes of the event indicators,
//! and the event update picks the mode valid there ([`crate::integrator::Integrator::settle`]).
//! Everything a Co-Simulation step does at its ends happens at a time event instead (the
//! load ramp's end and table points, the random-backlash grid).
//!
//! Directional derivatives ([`column`]): the Jacobian column of the derivatives and outputs
//! along a direction of the states and inputs, at the fixed mode, by Ridders' polynomial
//! extrapolation of central differences (Ridders 1982, *Adv. Eng. Software* 4(2); Press et
//! al., *Numerical Recipes*, 3rd ed., §5.7, `dfridr`). For a function smooth at the scale of
//! the first step (the right-hand side at fixed mode is) the extrapolation removes the
//! truncation error order by order and its error estimate reaches ~1e-12 relative: the
//! master gets converged Jacobian columns and needs no differences of its own.
use super::{InputSignal, ModelError};

/// One continuous state as the modelDescription declares it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateVar {
    /// Name after `state.`; the derivative is `der(state.<name>)`.
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// The declared `nominal` (the model reports its own, from its parameters, through
    /// `fmi2GetNominalsOfContinuousStates`).
    pub nominal: f64,
}

/// A state row (const, for the models' static state tables).
pub const fn state(
    name: &'static str,
    unit: &'static str,
    nominal: f64,
    description: &'static str,
) -> StateVar {
    StateVar {
        name,
        unit,
        description,
        nominal,
    }
}

/// What an event update did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// The mode changed (contact, regime, segment).
    pub discrete_changed: bool,
    /// The continuous states jumped (a stiffness jump moves the excitation energy).
    pub states_changed: bool,
    /// The next time event \[s, local\], if there is one.
    pub next_time: Option<f64>,
}

/// The Model Exchange view of a model (a configuration that can be one: see
/// [`Exchange::refusal`]). Slices are the model's full state and indicator vectors
/// (`Model::me_states().len()`, `Model::ME_INDICATORS`); states a configuration does not use
/// are 0 with derivative 0.
pub trait Exchange {
    /// Why this configuration is not an ODE with events, if it is not.
    fn refusal(&self) -> Option<ModelError>;
    /// The local time \[s\].
    fn set_time(&mut self, t: f64);
    fn states(&self, x: &mut [f64]);
    fn set_states(&mut self, x: &[f64]);
    fn nominals(&self, x: &mut [f64]);
    fn derivatives(&self, dx: &mut [f64]);
    fn indicators(&self, z: &mut [f64]);
    /// The event update at the current time, states and inputs.
    fn event_update(&mut self) -> Result<EventUpdate, ModelError>;
    /// Takes the master's current inputs over as the model's own (the derivatives,
    /// indicators and outputs read them from then on).
    fn take_inputs(&mut self, inputs: &[InputSignal]);
    /// Brings the outputs the model keeps cached up to the current time, states and inputs:
    /// called before outputs are read after a change.
    fn refresh(&mut self);
}

/// Steps of Ridders' tableau and the factor between them.
const RIDDERS_STEPS: usize = 8;
const RIDDERS_SHRINK: f64 = 1.4;

/// The derivative at `s = 0` of `g(s)` (written into `out`, one entry per component), by
/// Ridders' extrapolation of central differences from the first step `h0` (module docs).
/// `g` writes the function's components for an offset `s` into its slice. Returns an error
/// estimate of each component: the tableau's, and at least the rounding error of a difference
/// over the first step, `eps |g| / h0` (in a tableau of rounding noise two entries can agree
/// by chance).
pub fn column(h0: f64, n: usize, mut g: impl FnMut(f64, &mut [f64]), out: &mut [f64]) -> Vec<f64> {
    let mut tab = vec![[[0.0; RIDDERS_STEPS]; RIDDERS_STEPS]; n];
    let mut err = vec![f64::INFINITY; n];
    let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
    let mut h = h0;
    let c2 = RIDDERS_SHRINK * RIDDERS_SHRINK;
    // The components' magnitude, for the rounding floor of the error estimate.
    let mut magnitude = vec![0.0f64; n];
    let mut diff = |h: f64, d: &mut [f64]| {
        g(h, &mut plus);
        g(-h, &mut minus);
        for k in 0..n {
            d[k] = (plus[k] - minus[k]) / (2.0 * h);
            magnitude[k] = magnitude[k].max(plus[k].abs()).max(minus[k].abs());
        }
    };
    let mut d = vec![0.0; n];
    diff(h, &mut d);
    for k in 0..n {
        tab[k][0][0] = d[k];
        out[k] = d[k];
    }
    let mut done = vec![false; n];
    for i in 1..RIDDERS_STEPS {
        h /= RIDDERS_SHRINK;
        diff(h, &mut d);
        for k in 0..n {
            if done[k] {
                continue;
            }
            let a = &mut tab[k];
            a[0][i] = d[k];
            let mut fac = c2;
            for j in 1..=i {
                a[j][i] = (a[j - 1][i] * fac - a[j - 1][i - 1]) / (fac - 1.0);
                fac *= c2;
                let e = (a[j][i] - a[j - 1][i])
                    .abs()
                    .max((a[j][i] - a[j - 1][i - 1]).abs());
                if e <= err[k] {
                    err[k] = e;
                    out[k] = a[j][i];
                }
            }
            // Higher orders got worse by a factor of 2: rounding has taken over.
            if (a[i][i] - a[i - 1][i - 1]).abs() >= 2.0 * err[k] {
                done[k] = true;
            }
        }
        if done.iter().all(|&x| x) {
            break;
        }
    }
    for k in 0..n {
        err[k] = err[k].max(f64::EPSILON * magnitude[k] / h0);
    }
    err
}

#[cfg(test)]
mod tests {
    use super::column;

    /// Ridders' extrapolation reproduces the derivatives of smooth functions to ~1e-12.
    #[test]
    fn column_of_smooth_functions_is_converged() {
        let mut out = [0.0; 3];
        column(
            0.1,
            3,
            |s, v| {
                let x = 0.7 + s;
                v[0] = x.sin();
                v[1] = (2.0 * x).exp();
                v[2] = x * x * x;
            },
            &mut out,
        );
        let want = [0.7f64.cos(), 2.0 * 1.4f64.exp(), 3.0 * 0.49];
        for (o, w) in out.iter().zip(want) {
            assert!((o - w).abs() <= 1e-11 * w.abs(), "{o} vs {w}");
        }
    }
}

/// The [`Exchange`] methods of a model whose fields `sys` (the ODE system), `integ` (its
/// [`crate::integrator::Integrator`]) and `t` (the model's time) hold everything, and whose
/// states are the integrator's as they are ([`integrated`]): `set_time`, `states`,
/// `set_states`, `nominals`, `derivatives`, `take_inputs`. Expanded inside the model's
/// `impl Exchange`.
#[macro_export]
macro_rules! exchange_integrated {
    () => {
        fn set_time(&mut self, t: f64) {
            self.t = t;
            $crate::models::exchange::integrated::set_time(&mut self.integ, t);
        }
        fn states(&self, x: &mut [f64]) {
            $crate::models::exchange::integrated::states(&self.integ, self.t, x);
        }
        fn set_states(&mut self, x: &[f64]) {
            $crate::models::exchange::integrated::set_states(&mut self.integ, x);
        }
        fn nominals(&self, x: &mut [f64]) {
            $crate::models::exchange::integrated::nominals(&self.integ, x);
        }
        fn derivatives(&self, dx: &mut [f64]) {
            $crate::models::exchange::integrated::derivatives(&self.sys, &self.integ, self.t, dx);
        }
        fn take_inputs(&mut self, inputs: &[$crate::models::InputSignal]) {
            $crate::models::exchange::integrated::take_inputs(&mut self.sys, inputs);
        }
    };
}

/// The pieces of [`Exchange`] that every model integrated by the shared integrator has in
/// common: its state vector is the integrator's (padded with zeros to the model's count).
pub mod integrated {
    use crate::integrator::{Integrator, System};
    use crate::models::{Driven, InputSignal};
    use nalgebra::SVector;

    /// The states at the model's time `t` (in Model Exchange the integrator's point; in
    /// Co-Simulation its dense output may run past the communication point).
    pub fn states<const N: usize, M: Copy + PartialEq>(
        integ: &Integrator<N, M>,
        t: f64,
        x: &mut [f64],
    ) {
        x.fill(0.0);
        x[..N].copy_from_slice(integ.state_at(t).0.as_slice());
    }

    /// Sets the states from the master's `x` (its first `N` entries; the padding is not
    /// read).
    pub fn set_states<const N: usize, M: Copy + PartialEq>(
        integ: &mut Integrator<N, M>,
        x: &[f64],
    ) {
        let y = SVector::<f64, N>::from_column_slice(&x[..N]);
        integ.set_point(integ.t, y);
    }

    pub fn set_time<const N: usize, M: Copy + PartialEq>(integ: &mut Integrator<N, M>, t: f64) {
        integ.set_point(t, integ.y);
    }

    /// Nominal values: the absolute tolerance of each state over the relative one (the
    /// integrator's `atol = nominal*rtol`); 1 for the padding.
    pub fn nominals<const N: usize, M>(integ: &Integrator<N, M>, x: &mut [f64]) {
        x.fill(1.0);
        let rtol = integ.rtol.max();
        if rtol > 0.0 {
            for (i, a) in integ.atol.iter().enumerate() {
                if *a > 0.0 && a.is_finite() {
                    x[i] = a / rtol;
                }
            }
        }
    }

    /// `f(mode, t, y)` at the model's time `t` (padding: 0).
    pub fn derivatives<const N: usize, S: System<N>>(
        sys: &S,
        integ: &Integrator<N, S::Mode>,
        t: f64,
        dx: &mut [f64],
    ) where
        S::Mode: Copy + PartialEq,
    {
        dx.fill(0.0);
        let (y, mode) = integ.state_at(t);
        let f = sys.rhs(&mode, t, &y);
        dx[..N].copy_from_slice(f.as_slice());
    }

    /// Takes the master's inputs over as the system's own.
    pub fn take_inputs<S: Driven>(sys: &mut S, inputs: &[InputSignal]) {
        let n = sys.inputs().len();
        sys.inputs_mut().copy_from_slice(&inputs[..n]);
    }
}
