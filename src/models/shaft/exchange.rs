//! The massless Shaft in Model Exchange: no dynamics of its own (its torque is an algebraic
//! function of the end angles and speeds, a direct feedthrough), only the energy accounts
//! as states: `E_input' = T (w_b - w_a)`, `E_dissipated' = d (w_b - w_a)^2`, `T = c (phi_b -
//! phi_a) + d (w_b - w_a)`. The wave shaft (`shaftModel = 2`) is a system with a delay, the
//! TLM shaft a delay line: neither is an ODE, and both are refused.
use super::{Body, Shaft};
use crate::models::exchange::{state, EventUpdate, Exchange, StateVar};
use crate::models::{InputSignal, ModelError};

pub static STATES: [StateVar; 2] = [
    state(
        "E_input",
        "J",
        1e3,
        "work done on the shaft by its ends (energy.input)",
    ),
    state(
        "E_dissipated",
        "J",
        1e3,
        "energy dissipated by the damper d (energy.dissipated)",
    ),
];

impl Exchange for Shaft {
    fn refusal(&self) -> Option<ModelError> {
        match self.body {
            Body::Massless { .. } => None,
            Body::Wave(_) => Some(ModelError::var(
                "shaftModel",
                "2 (wave method) is a system with a delay (d'Alembert's waves travel the shaft in T_d), not an ODE, and has no Model Exchange form: use shaftModel = 1 (massless) in Model Exchange, or Co-Simulation (torque or TLM coupling) for the wave shaft",
            )),
            Body::Tlm(_) => Some(ModelError::var(
                "coupling",
                "2 (TLM) is a delay line of Co-Simulation and has no Model Exchange form: use coupling = 1 (torque) in Model Exchange, or Co-Simulation for TLM",
            )),
        }
    }
    fn set_time(&mut self, t: f64) {
        self.t = t;
    }
    fn states(&self, x: &mut [f64]) {
        x[0] = self.e_in;
        x[1] = self.e_diss;
    }
    fn set_states(&mut self, x: &[f64]) {
        self.e_in = x[0];
        self.e_diss = x[1];
    }
    fn nominals(&self, x: &mut [f64]) {
        x[..2].fill(1e3);
    }
    fn derivatives(&self, dx: &mut [f64]) {
        let Body::Massless { c } = self.body else {
            dx[..2].fill(0.0);
            return;
        };
        let [pa, wa, pb, wb] = self.ends;
        let dw = wb - wa;
        dx[0] = (c * (pb - pa) + self.d * dw) * dw;
        dx[1] = self.d * dw * dw;
    }
    fn indicators(&self, _z: &mut [f64]) {}
    fn event_update(&mut self) -> Result<EventUpdate, ModelError> {
        Ok(EventUpdate::default())
    }
    fn take_inputs(&mut self, inputs: &[InputSignal]) {
        self.ends = Shaft::ends(inputs, self.t);
    }
    fn refresh(&mut self) {}
}
