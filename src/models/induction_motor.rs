//! `InductionMotor`: a squirrel-cage induction machine on a stiff grid, inertia-type: it takes
//! the load torque at its flange and gives angle, speed and acceleration.
//!
//! Electrical part: the fifth-order dq model of [`crate::physics::induction_machine`] in the
//! synchronous frame, line voltage `V = voltageScale * V_rated` (soft starter), supply
//! frequency `f = frequencyScale * f_rated` (VFD). Mechanics: `J w_m' = T_e + flange.tau`.
//! States `[psi_qs, psi_ds, psi_qr, psi_dr, w_m, phi]`, integrated by the shared DOPRI5.
//! A start from rest with zero flux shows the switching-on transient with its
//! supply-frequency torque pulsation (the wave-method paper, Fig. 2).
//!
//! Default machine: the 500 hp, 2300 V, 4-pole, 60 Hz machine of Krause, Wasynczuk and
//! Sudhoff, *Analysis of Electric Machinery and Drive Systems* (2nd ed., 2002), Ch. 6
//! (induction machine parameter table: `r_s = 0.262`, `X_ls = X'_lr = 1.206`, `X_M = 54.02`,
//! `r'_r = 0.187` ohm at 60 Hz, `J = 11.06 kg m2`, base torque 1.98e3 N.m).
use super::params;
use super::port::Port;
use super::{
    check_restored, step_integrated, table, Driven, InputSignal, Kind, Model, ModelError, StepEnd,
    Variable,
};
use crate::integrator::{Integrator, System, MAX_INDICATORS};
use crate::models::exchange::EventUpdate;
use crate::physics::induction_machine::Machine;
use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Value references. Row `vr` of [`InductionMotor::variables`].
pub mod vr {
    pub const TAU: u32 = 0;
    pub const VOLTAGE_SCALE: u32 = 1;
    pub const FREQUENCY_SCALE: u32 = 2;
    pub const PHI: u32 = 3;
    pub const W: u32 = 4;
    pub const A: u32 = 5;
    pub const TAU_EL: u32 = 6;
    pub const I_S: u32 = 7;
    pub const SLIP: u32 = 8;
    pub const RS: u32 = 9;
    pub const RR: u32 = 10;
    pub const LS_SIGMA: u32 = 11;
    pub const LR_SIGMA: u32 = 12;
    pub const LM: u32 = 13;
    pub const POLE_PAIRS: u32 = 14;
    pub const V_RATED: u32 = 15;
    pub const F_RATED: u32 = 16;
    pub const J: u32 = 17;
    pub const PHI_START: u32 = 18;
    pub const W_START: u32 = 19;
    pub const RTOL: u32 = 20;
    pub const MAX_STEP: u32 = 21;
    /// The flange coupling (torque or TLM, [`crate::models::port`]), appended.
    pub const COUPLING: u32 = 22;
    pub const C: u32 = 23;
    pub const C_RATE: u32 = 24;
    pub const ZC: u32 = 25;
    pub const TAU_LINE: u32 = 26;
    pub const COUNT: u32 = 27;
}

/// Krause's 500 hp machine; inductances from the 60 Hz reactances, `L = X/(2 pi 60)`.
pub mod defaults {
    const W60: f64 = std::f64::consts::TAU * 60.0;
    pub const RS: f64 = 0.262;
    pub const RR: f64 = 0.187;
    pub const LS_SIGMA: f64 = 1.206 / W60;
    pub const LR_SIGMA: f64 = 1.206 / W60;
    pub const LM: f64 = 54.02 / W60;
    pub const POLE_PAIRS: f64 = 2.0;
    pub const V_RATED: f64 = 2300.0;
    pub const F_RATED: f64 = 60.0;
    pub const J: f64 = 11.06;
    /// Krause's base torque `T_b = P_b / w_b,mech` = 500 hp at 1800 rpm.
    pub const TORQUE_BASE: f64 = 1.98e3;
}

const N: usize = 6;
type State = SVector<f64, N>;
const W_M: usize = 4;
const PHI: usize = 5;

/// The acceleration reads the flange torque: the input `flange.tau`, or `c - Zc*w` in TLM mode.
const TORQUE_IN: &[u32] = &[vr::TAU, vr::C, vr::ZC];
/// Input slots: `flange.tau`, `voltageScale`, `frequencyScale`, then the TLM inputs
/// `flange.c`, `flange.c_rate`, `flange.Zc`.
const N_INPUTS: usize = 6;
const FREQUENCY_IN: &[u32] = &[vr::FREQUENCY_SCALE];

static TABLE: [Variable; vr::COUNT as usize] = {
    use crate::models::ranges::*;
    use table::{input, input_start, output, parameter, within};
    use Kind::*;
    table::join(&[
        &[
            within(
                TORQUE,
                input(
                    "flange.tau",
                    "N.m",
                    "torque the outside (load) applies to the rotor",
                ),
            ),
            within(
                VOLTAGE_SCALE,
                input_start(
                    "voltageScale",
                    1.0,
                    "1",
                    "supply voltage / V_rated (soft starter), >= 0",
                ),
            ),
            within(
                FREQUENCY_SCALE,
                input_start(
                    "frequencyScale",
                    1.0,
                    "1",
                    "supply frequency / f_rated (VFD), > 0",
                ),
            ),
            output("flange.phi", Real, "rad", "rotor angle", &[]),
            output("flange.w", Real, "rad/s", "rotor speed", &[]),
            output("flange.a", Real, "rad/s2", "rotor acceleration", TORQUE_IN),
            output(
                "tau_el",
                Real,
                "N.m",
                "air-gap (electromagnetic) torque",
                &[],
            ),
            output(
                "i_s",
                Real,
                "A",
                "stator current amplitude (peak phase current)",
                &[],
            ),
            output("slip", Real, "1", "(w_sync - w)/w_sync", FREQUENCY_IN),
        ],
        &crate::motor_rows!(""),
        &[
            within(
                ANGLE,
                parameter("phi_start", Real, 0.0, "rad", "initial rotor angle"),
            ),
            within(
                SPEED,
                parameter(
                    "w_start",
                    Real,
                    0.0,
                    "rad/s",
                    "initial rotor speed (fluxes start at 0: switching on)",
                ),
            ),
            within(
                RTOL,
                parameter("rtol", Real, 1e-8, "1", "solver relative tolerance"),
            ),
            within(
                SOLVER_STEP,
                parameter("maxStep", Real, 1e-3, "s", "largest internal solver step"),
            ),
        ],
        // Appended: the flange coupling (torque or TLM).
        &crate::tlm_port_rows!("flange.", TORQUE_IN),
    ])
};

/// Parameters and current inputs: the ODE system.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Drive {
    el: Electrics,
    j: f64,
    /// The coupling of `flange` (torque or TLM).
    ports: [Port; 1],
    inputs: [InputSignal; N_INPUTS],
}

/// Row offsets of the machine rows ([`motor_rows!`](crate::motor_rows)) from `Rs`.
pub mod mv {
    pub const RS: u32 = 0;
    pub const RR: u32 = 1;
    pub const LS_SIGMA: u32 = 2;
    pub const LR_SIGMA: u32 = 3;
    pub const LM: u32 = 4;
    pub const POLE_PAIRS: u32 = 5;
    pub const V_RATED: u32 = 6;
    pub const F_RATED: u32 = 7;
    pub const J: u32 = 8;
}

/// The machine on its stiff grid: the electrical part of the dq model
/// ([`crate::physics::induction_machine`]), shared by InductionMotor and Drivetrain.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Electrics {
    pub m: Machine,
    /// `sqrt(2/3) V_rated`: q-axis stator voltage at voltageScale 1 \[V\].
    pub v_q: f64,
    /// `2 pi f_rated` \[rad/s\].
    pub w_rated: f64,
}

/// Air-gap torque, stator current amplitude and flux rates at one instant.
pub struct ElectricalState {
    pub torque: f64,
    pub i_s: f64,
    pub rates: [f64; 4],
}

impl Electrics {
    /// Validates the machine rows starting at `base` (`Rs`); returns the machine and the
    /// rotor inertia `J` \[kg.m2\].
    pub fn from_params(
        table: &[Variable],
        values: &[f64],
        base: u32,
    ) -> Result<(Electrics, f64), ModelError> {
        let pos = |o| params::positive(table, values, base + o);
        let m = Machine {
            rs: pos(mv::RS)?,
            rr: pos(mv::RR)?,
            lls: pos(mv::LS_SIGMA)?,
            llr: pos(mv::LR_SIGMA)?,
            lm: pos(mv::LM)?,
            p: params::in_range(table, values, base + mv::POLE_PAIRS, 1.0, 64.0)?,
        };
        let v_rated = pos(mv::V_RATED)?;
        let f_rated = pos(mv::F_RATED)?;
        let j = pos(mv::J)?;
        let el = Electrics {
            m,
            v_q: (2.0f64 / 3.0).sqrt() * v_rated,
            w_rated: TAU * f_rated,
        };
        Ok((el, j))
    }

    /// Torque, current and flux rates for fluxes `psi` \[Wb\], mechanical rotor speed `w_m`
    /// \[rad/s\] and the supply scaled by `voltage` and `frequency` (1 = rated).
    #[inline]
    pub fn eval(&self, psi: &[f64; 4], w_m: f64, voltage: f64, frequency: f64) -> ElectricalState {
        let i = self.m.currents(psi);
        let torque = self.m.torque(psi, &i);
        let v = (self.v_q * voltage, 0.0);
        let w_e = self.w_rated * frequency;
        let rates = self.m.flux_rates(psi, &i, v, w_e, self.m.p * w_m);
        ElectricalState {
            torque,
            i_s: i[0].hypot(i[1]),
            rates,
        }
    }

    /// Flux scale for the error control: `v_q/w_rated` \[Wb\].
    pub fn flux_scale(&self) -> f64 {
        self.v_q / self.w_rated
    }

    /// Synchronous mechanical speed at supply frequency scale `frequency` \[rad/s\].
    pub fn w_sync(&self, frequency: f64) -> f64 {
        self.w_rated * frequency / self.m.p
    }
}

/// Everything derived from `(t, y)`.
struct Eval {
    torque: f64,
    i_s: f64,
    accel: f64,
}

impl Drive {
    fn psi(y: &State) -> [f64; 4] {
        [y[0], y[1], y[2], y[3]]
    }

    fn eval(&self, t: f64, y: &State) -> (Eval, [f64; 4]) {
        let psi = Self::psi(y);
        let e = self
            .el
            .eval(&psi, y[W_M], self.inputs[1].at(t), self.inputs[2].at(t));
        let accel = (e.torque + self.ports[0].torque(&self.inputs, t, y[W_M])) / self.j;
        (
            Eval {
                torque: e.torque,
                i_s: e.i_s,
                accel,
            },
            e.rates,
        )
    }

    /// Synchronous mechanical speed at `t` \[rad/s\].
    fn w_sync(&self, t: f64) -> f64 {
        self.el.w_sync(self.inputs[2].at(t))
    }
}

impl System<N> for Drive {
    type Mode = ();

    fn rhs(&self, _mode: &(), t: f64, y: &State) -> State {
        let (e, r) = self.eval(t, y);
        State::from([r[0], r[1], r[2], r[3], e.accel, y[W_M]])
    }

    fn indicators(&self, _: &(), _: f64, _: &State, _: &mut [f64; MAX_INDICATORS]) -> usize {
        0
    }

    fn on_event(&self, _: &(), _: usize, _: f64, _: &mut State) {}
}

mod me_dependencies;

/// The InductionMotor FMU model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InductionMotor {
    sys: Drive,
    integ: Integrator<N, ()>,
    t: f64,
}

fn check_inputs(inputs: &[InputSignal], t: f64) -> Result<(), ModelError> {
    params::finite_inputs(&TABLE, inputs)?;
    check_supply(
        (inputs[1].at(t), TABLE[vr::VOLTAGE_SCALE as usize].name),
        (inputs[2].at(t), TABLE[vr::FREQUENCY_SCALE as usize].name),
    )
}

/// The supply inputs `(value, name)`: the voltage scale must be >= 0, the frequency scale
/// > 0 (shared by every model with the dq machine).
pub fn check_supply(voltage: (f64, &str), frequency: (f64, &str)) -> Result<(), ModelError> {
    if voltage.0 < 0.0 {
        return Err(ModelError::var(
            voltage.1,
            format!("must be >= 0, got {}", voltage.0),
        ));
    }
    if frequency.0 <= 0.0 {
        return Err(ModelError::var(
            frequency.1,
            format!("must be > 0, got {}", frequency.0),
        ));
    }
    Ok(())
}

crate::driven_by_field!(Drive, ports);

/// The states in Model Exchange: those of the integrator, `[psi_qs, psi_ds, psi_qr, psi_dr,
/// w_m, phi]`.
static ME_STATES: [crate::models::exchange::StateVar; N] = {
    use crate::models::exchange::state;
    [
        state(
            "psi_qs",
            "Wb",
            10.0,
            "stator flux linkage, q axis (synchronous frame)",
        ),
        state("psi_ds", "Wb", 10.0, "stator flux linkage, d axis"),
        state("psi_qr", "Wb", 10.0, "rotor flux linkage, q axis"),
        state("psi_dr", "Wb", 10.0, "rotor flux linkage, d axis"),
        state("w", "rad/s", 100.0, "rotor speed"),
        state("phi", "rad", 1.0, "rotor angle"),
    ]
};

/// No events: a smooth ODE.
impl crate::models::exchange::Exchange for InductionMotor {
    fn refusal(&self) -> Option<ModelError> {
        super::port::me_refusal(&self.sys.ports, &["flange."])
    }
    crate::exchange_integrated!();
    fn indicators(&self, _z: &mut [f64]) {}
    fn event_update(&mut self) -> Result<EventUpdate, ModelError> {
        Ok(EventUpdate::default())
    }
    fn refresh(&mut self) {}
}

impl Model for InductionMotor {
    const NAME: &'static str = "InductionMotor";
    const GUID: &'static str = "{3c9a5e21-8f4b-4d7c-a2e6-5b1d0f9c8a03}";
    const DESCRIPTION: &'static str =
        "Squirrel-cage induction motor on a stiff grid: fifth-order dq model with rotor inertia";

    fn variables() -> &'static [Variable] {
        &TABLE
    }

    fn initialize_with_strings(
        values: &[f64],
        _strings: &[String],
        _resources: Option<&std::path::Path>,
        inputs: &[InputSignal],
        t0: f64,
        _tolerance: Option<f64>,
    ) -> Result<Self, ModelError> {
        let (el, j) = Electrics::from_params(&TABLE, values, vr::RS)?;
        let pos = |v| params::positive(&TABLE, values, v);
        let phi0 = params::finite(&TABLE, values, vr::PHI_START)?;
        let w0 = params::finite(&TABLE, values, vr::W_START)?;
        let rtol = params::in_range(&TABLE, values, vr::RTOL, 1e-14, 0.1)?;
        let max_step = pos(vr::MAX_STEP)?;
        check_inputs(inputs, t0)?;
        let m = el.m;
        let mut held = [InputSignal::default(); N_INPUTS];
        held.copy_from_slice(&inputs[..N_INPUTS]);
        let sys = Drive {
            el,
            j,
            ports: [Port::from_params(&TABLE, values, vr::COUPLING, 0, 3)?],
            inputs: held,
        };
        // Error scales: flux V/w_e, speed w_sync, angle 1 rad.
        let psi_n = sys.el.flux_scale();
        let w_n = sys.el.w_rated / m.p;
        let nominal = State::from([psi_n, psi_n, psi_n, psi_n, w_n, 1.0]);
        let y = State::from([0.0, 0.0, 0.0, 0.0, w0, phi0]);
        let integ = Integrator::new(
            &sys,
            t0,
            y,
            (),
            State::repeat(rtol),
            nominal * rtol,
            max_step,
        );
        Ok(InductionMotor { sys, integ, t: t0 })
    }

    /// The budget of a step counts in supply periods (the fastest time scale of the machine
    /// on a stiff grid, besides its electrical time constants that the error control follows).
    fn do_step(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<StepEnd, ModelError> {
        check_inputs(inputs, t)?;
        let period = TAU / (self.sys.el.w_rated * inputs[2].at(t).max(1e-300));
        // A TLM flange adds the time constant J/Zc.
        let period = period.min(self.sys.ports[0].time_constant(inputs, t, self.sys.j));
        let (sys, integ) = (&mut self.sys, &mut self.integ);
        let end = step_integrated(sys, integ, inputs, self.t, t + h, period, "maxStep")?;
        self.t = end.reached(t + h);
        Ok(end)
    }

    fn restored(self, fresh: Self, _inputs: &[InputSignal]) -> Result<Self, ModelError> {
        let mut sys = Drive {
            inputs: self.sys.inputs,
            ..fresh.sys
        };
        sys.resume_from(&self.sys, self.t);
        let integ = self
            .integ
            .restored(&fresh.integ, |_, _, _| true)
            .map_err(|e| ModelError::msg(format!("FMU state refused: {e}")))?;
        check_restored(&sys.inputs, self.t, integ.t)?;
        Ok(InductionMotor {
            sys,
            integ,
            t: self.t,
        })
    }

    fn set_stop(&mut self, stop: crate::integrator::Stop) {
        self.integ.stop = stop;
    }

    fn inputs_set(&mut self, slot: usize) {
        self.sys.input_set(slot);
    }

    fn output(&self, v: u32, inputs: &[InputSignal]) -> f64 {
        let sys = self.sys.with_inputs(inputs);
        let (y, _) = self.integ.state_at(self.t);
        let (e, _) = sys.eval(self.t, &y);
        match v {
            vr::PHI => y[PHI],
            vr::W => y[W_M],
            vr::A => e.accel,
            vr::TAU_EL => e.torque,
            vr::I_S => e.i_s,
            vr::SLIP => {
                let ws = sys.w_sync(self.t);
                (ws - y[W_M]) / ws
            }
            vr::TAU_LINE => sys.ports[0].torque(&sys.inputs, self.t, y[W_M]),
            _ => f64::NAN,
        }
    }

    fn me_states() -> &'static [crate::models::exchange::StateVar] {
        &ME_STATES
    }

    /// From the equations ([`me_dependencies::derivative_dependencies`]).
    fn me_derivative_dependencies(i: usize) -> (Vec<usize>, Vec<u32>) {
        me_dependencies::derivative_dependencies(i)
    }

    /// From the start state ([`me_dependencies::initial_dependencies`]).
    fn me_initial_dependencies(i: usize) -> Vec<u32> {
        me_dependencies::initial_dependencies(i)
    }

    /// From the output equations ([`me_dependencies::output_state_dependencies`]).
    fn me_output_state_dependencies(v: u32) -> Vec<usize> {
        me_dependencies::output_state_dependencies(v)
    }

    fn exchange(&self) -> Option<&dyn crate::models::exchange::Exchange> {
        Some(self)
    }

    fn exchange_mut(&mut self) -> Option<&mut dyn crate::models::exchange::Exchange> {
        Some(self)
    }

    fn output_derivative(&self, v: u32, order: i32, inputs: &[InputSignal]) -> Option<f64> {
        if order != 1 {
            return None;
        }
        let sys = self.sys.with_inputs(inputs);
        let (y, _) = self.integ.state_at(self.t);
        let (e, _) = sys.eval(self.t, &y);
        match v {
            vr::PHI => Some(y[W_M]),
            vr::W => Some(e.accel),
            _ => None,
        }
    }
}

/// `values[vr]` of the defaults (for tests and examples).
pub fn default_values() -> Vec<f64> {
    TABLE.iter().map(|v| v.start.unwrap_or(0.0)).collect()
}

#[cfg(test)]
mod tests;

/// Machine rows `Rs` .. `J` (9 rows), names prefixed by `$p`: declared once for InductionMotor and Drivetrain.
#[macro_export]
macro_rules! motor_rows {
    ($p:literal) => {{
        use $crate::models::induction_motor::defaults;
        use $crate::models::ranges::*;
        use $crate::models::table::{parameter, within};
        use $crate::models::Kind::*;
        [
            within(
                RESISTANCE,
                parameter(
                    concat!($p, "Rs"),
                    Real,
                    defaults::RS,
                    "Ohm",
                    "stator resistance",
                ),
            ),
            within(
                RESISTANCE,
                parameter(
                    concat!($p, "Rr"),
                    Real,
                    defaults::RR,
                    "Ohm",
                    "rotor resistance referred to the stator",
                ),
            ),
            within(
                INDUCTANCE,
                parameter(
                    concat!($p, "Ls_sigma"),
                    Real,
                    defaults::LS_SIGMA,
                    "H",
                    "stator leakage inductance",
                ),
            ),
            within(
                INDUCTANCE,
                parameter(
                    concat!($p, "Lr_sigma"),
                    Real,
                    defaults::LR_SIGMA,
                    "H",
                    "rotor leakage inductance referred to the stator",
                ),
            ),
            within(
                INDUCTANCE,
                parameter(
                    concat!($p, "Lm"),
                    Real,
                    defaults::LM,
                    "H",
                    "magnetizing inductance",
                ),
            ),
            within(
                POLE_PAIRS,
                parameter(
                    concat!($p, "polePairs"),
                    Integer,
                    defaults::POLE_PAIRS,
                    "",
                    "pole pairs",
                ),
            ),
            within(
                VOLTAGE,
                parameter(
                    concat!($p, "V_rated"),
                    Real,
                    defaults::V_RATED,
                    "V",
                    "rated line-to-line voltage (RMS)",
                ),
            ),
            within(
                FREQUENCY,
                parameter(
                    concat!($p, "f_rated"),
                    Real,
                    defaults::F_RATED,
                    "Hz",
                    "rated supply frequency",
                ),
            ),
            within(
                INERTIA,
                parameter(
                    concat!($p, "J"),
                    Real,
                    defaults::J,
                    "kg.m2",
                    "rotor inertia",
                ),
            ),
        ]
    }};
}
