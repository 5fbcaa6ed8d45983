//! `Load`: a driven machine, inertia-type: it takes the torque at its flange and gives angle,
//! speed and acceleration. `J w' = flange.tau + M(t, w) + tau_ext`, with `M` one of the laws
//! of [`crate::physics::load_law`]; states `[phi, w]` integrated by the shared DOPRI5.
//!
//! The table law reads a CSV file `time, torque` named by the String parameter `table.file`
//! (an absolute path; a relative one is looked up in the FMU's resources folder first, then
//! in the master's working directory, see [`super::files::resolve`]), once, at
//! initialization; the table travels with the FMU state.
use super::params::{self, param};
use super::port::Port;
use super::{
    check_restored, step_integrated, table, Driven, InputSignal, Kind, Model, ModelError, StepEnd,
    Variable,
};
use crate::integrator::{Integrator, System, MAX_INDICATORS};
use crate::models::exchange::EventUpdate;
use crate::physics::load_law::{parse_table, LoadLaw};
use nalgebra::SVector;
use serde::{Deserialize, Serialize};

/// Value references. Row `vr` of [`Load::variables`].
pub mod vr {
    pub const TAU: u32 = 0;
    pub const TAU_EXT: u32 = 1;
    pub const PHI: u32 = 2;
    pub const W: u32 = 3;
    pub const A: u32 = 4;
    pub const TAU_LOAD: u32 = 5;
    pub const LAW: u32 = 6;
    pub const TAU0: u32 = 7;
    pub const T_RAMP: u32 = 8;
    pub const C_FAN: u32 = 9;
    pub const TABLE_FILE: u32 = 10;
    pub const J: u32 = 11;
    pub const PHI_START: u32 = 12;
    pub const W_START: u32 = 13;
    pub const RTOL: u32 = 14;
    pub const MAX_STEP: u32 = 15;
    /// The flange coupling (torque or TLM, [`crate::models::port`]), appended.
    pub const COUPLING: u32 = 16;
    pub const C: u32 = 17;
    pub const C_RATE: u32 = 18;
    pub const ZC: u32 = 19;
    pub const TAU_LINE: u32 = 20;
    pub const COUNT: u32 = 21;
}

pub const LAWS: &[(i32, &str)] = &[
    (1, "constant tau0"),
    (2, "ramp to the plateau tau0 at t_ramp"),
    (3, "fan/pump -c_fan*w*|w|"),
    (4, "table over time from table.file"),
];

/// The acceleration reads the flange torque (the input `flange.tau`, or `c - Zc*w` in TLM
/// mode) and the extra torque.
const BOTH_TORQUES: &[u32] = &[vr::TAU, vr::TAU_EXT, vr::C, vr::ZC];
const FLANGE_IN: &[u32] = &[vr::TAU, vr::C, vr::ZC];
/// Input slots: `flange.tau`, `tau_ext`, then the TLM inputs `flange.c`, `flange.c_rate`,
/// `flange.Zc`.
const N_INPUTS: usize = 5;
const EXT: &[u32] = &[vr::TAU_EXT];

static TABLE: [Variable; vr::COUNT as usize] = {
    use crate::models::ranges::*;
    use table::{input, output, parameter, within};
    use Kind::*;
    table::join(&[
        &[
            within(
                TORQUE,
                input(
                    "flange.tau",
                    "N.m",
                    "torque the outside (drive shaft) applies to the load rotor",
                ),
            ),
            within(
                TORQUE,
                input(
                    "tau_ext",
                    "N.m",
                    "extra torque on the rotor, added to the law",
                ),
            ),
            output("flange.phi", Real, "rad", "rotor angle", &[]),
            output("flange.w", Real, "rad/s", "rotor speed", &[]),
            output(
                "flange.a",
                Real,
                "rad/s2",
                "rotor acceleration",
                BOTH_TORQUES,
            ),
            output(
                "tau_load",
                Real,
                "N.m",
                "torque of the load law plus tau_ext on the rotor",
                EXT,
            ),
        ],
        &crate::load_rows!(""),
        &[
            within(
                ANGLE,
                parameter("phi_start", Real, 0.0, "rad", "initial angle"),
            ),
            within(
                SPEED,
                parameter("w_start", Real, 0.0, "rad/s", "initial speed"),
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
        &crate::tlm_port_rows!("flange.", FLANGE_IN),
    ])
};

/// Parameters and current inputs: the ODE system.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rotor {
    law: LoadLaw,
    /// Kinks of the law in time ([`LoadLaw::breakpoints`]): integration stops at each.
    kinks: Vec<f64>,
    j: f64,
    /// The coupling of `flange` (torque or TLM).
    ports: [Port; 1],
    inputs: [InputSignal; N_INPUTS],
}

impl Rotor {
    fn tau_load(&self, t: f64, w: f64) -> f64 {
        self.law.torque(t, w) + self.inputs[1].at(t)
    }

    fn accel(&self, t: f64, w: f64) -> f64 {
        (self.ports[0].torque(&self.inputs, t, w) + self.tau_load(t, w)) / self.j
    }

    /// Segment of the kinks that `t` is in: the number of kinks `<= t`.
    fn segment(&self, t: f64) -> usize {
        self.kinks.partition_point(|&k| k <= t)
    }
}

/// Mode: the segment between kinks of the law; its indicator `next kink - t` makes the
/// integrator stop exactly at each kink instead of stepping across it.
impl System<2> for Rotor {
    type Mode = usize;

    fn rhs(&self, _: &usize, t: f64, y: &SVector<f64, 2>) -> SVector<f64, 2> {
        SVector::<f64, 2>::new(y[1], self.accel(t, y[1]))
    }

    fn indicators(
        &self,
        seg: &usize,
        t: f64,
        _: &SVector<f64, 2>,
        out: &mut [f64; MAX_INDICATORS],
    ) -> usize {
        match self.kinks.get(*seg) {
            Some(&k) => {
                out[0] = k - t;
                1
            }
            None => 0,
        }
    }

    fn on_event(&self, _: &usize, _: usize, t: f64, _: &mut SVector<f64, 2>) -> usize {
        self.segment(t)
    }
}

mod me_dependencies;

/// The Load FMU model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Load {
    sys: Rotor,
    integ: Integrator<2, usize>,
    t: f64,
}

static ME_STATES: [crate::models::exchange::StateVar; 2] = {
    use crate::models::exchange::state;
    [
        state("phi", "rad", 1.0, "rotor angle"),
        state("w", "rad/s", 100.0, "rotor speed"),
    ]
};

/// Model Exchange: no state events (the fan law `-c w|w|` is continuously differentiable);
/// the kinks of the law in time (the ramp's end, the table's points) are time events, where
/// the segment (the mode) advances.
impl crate::models::exchange::Exchange for Load {
    fn refusal(&self) -> Option<ModelError> {
        super::port::me_refusal(&self.sys.ports, &["flange."])
    }
    crate::exchange_integrated!();
    fn indicators(&self, _z: &mut [f64]) {}
    fn event_update(&mut self) -> Result<EventUpdate, ModelError> {
        let seg = self.sys.segment(self.t);
        let changed = seg != self.integ.mode;
        if changed {
            self.integ.mode = seg;
            self.integ.stats.events += 1;
        }
        Ok(EventUpdate {
            discrete_changed: changed,
            states_changed: false,
            next_time: self.sys.kinks.get(seg).copied(),
        })
    }
    fn refresh(&mut self) {}
}

/// Row offsets of the load-law rows ([`load_rows!`](crate::load_rows)) from `law`.
pub mod lv {
    pub const LAW: u32 = 0;
    pub const TAU0: u32 = 1;
    pub const T_RAMP: u32 = 2;
    pub const C_FAN: u32 = 3;
    pub const TABLE_FILE: u32 = 4;
    pub const J: u32 = 5;
}

/// Validates the load-law rows starting at `base` (`law`) of `table` and builds the law
/// (law 4 reads its CSV table from the String parameter at `base + lv::TABLE_FILE`);
/// `allow_none` admits `law = 0`: no law (torque from the input only).
pub fn build_law(
    table: &[Variable],
    values: &[f64],
    strings: &[String],
    base: u32,
    allow_none: bool,
    resources: Option<&std::path::Path>,
) -> Result<LoadLaw, ModelError> {
    let name = |o: u32| table[(base + o) as usize].name;
    let law = param(values, base + lv::LAW) as i32;
    Ok(match law {
        0 if allow_none => LoadLaw::Constant { tau0: 0.0 },
        1 => LoadLaw::Constant {
            tau0: params::finite(table, values, base + lv::TAU0)?,
        },
        2 => LoadLaw::Ramp {
            tau0: params::finite(table, values, base + lv::TAU0)?,
            t_ramp: params::positive(table, values, base + lv::T_RAMP)?,
        },
        3 => LoadLaw::Fan {
            c: params::non_negative(table, values, base + lv::C_FAN)?,
        },
        4 => {
            let file = name(lv::TABLE_FILE);
            let path = strings
                .get((base + lv::TABLE_FILE) as usize)
                .map(String::as_str)
                .unwrap_or("");
            if path.is_empty() {
                return Err(ModelError::var(file, "law 4 needs a CSV file name"));
            }
            let resolved = super::files::resolve(path, resources);
            let path = resolved.display();
            let text = std::fs::read_to_string(&resolved)
                .map_err(|e| ModelError::var(file, format!("cannot read '{path}': {e}")))?;
            let (t, tau) =
                parse_table(&text).map_err(|e| ModelError::var(file, format!("'{path}': {e}")))?;
            LoadLaw::Table { t, tau }
        }
        _ => {
            let none = if allow_none { "0 (none), " } else { "" };
            return Err(ModelError::var(
                name(lv::LAW),
                format!("must be {none}1, 2, 3 or 4, got {law}"),
            ));
        }
    })
}

crate::driven_by_field!(Rotor, ports);

impl Model for Load {
    const NAME: &'static str = "Load";
    const GUID: &'static str = "{9e2b7c44-1d6f-4a3e-b8c5-7f0a2d1e6b04}";
    const DESCRIPTION: &'static str =
        "Driven machine: rotor inertia with a constant, ramp, fan/pump or tabulated load torque";

    fn variables() -> &'static [Variable] {
        &TABLE
    }

    fn initialize_with_strings(
        values: &[f64],
        strings: &[String],
        resources: Option<&std::path::Path>,
        inputs: &[InputSignal],
        t0: f64,
        _tolerance: Option<f64>,
    ) -> Result<Self, ModelError> {
        let law = build_law(&TABLE, values, strings, vr::LAW, false, resources)?;
        let j = params::positive(&TABLE, values, vr::J)?;
        let phi0 = params::finite(&TABLE, values, vr::PHI_START)?;
        let w0 = params::finite(&TABLE, values, vr::W_START)?;
        let rtol = params::in_range(&TABLE, values, vr::RTOL, 1e-14, 0.1)?;
        let max_step = params::positive(&TABLE, values, vr::MAX_STEP)?;
        params::finite_inputs(&TABLE, inputs)?;
        let mut held = [InputSignal::default(); N_INPUTS];
        held.copy_from_slice(&inputs[..N_INPUTS]);
        let sys = Rotor {
            kinks: law.breakpoints(),
            law,
            j,
            ports: [Port::from_params(&TABLE, values, vr::COUPLING, 0, 2)?],
            inputs: held,
        };
        let y = SVector::<f64, 2>::new(phi0, w0);
        let nominal = SVector::<f64, 2>::new(1.0, w0.abs().max(1.0));
        let seg = sys.segment(t0);
        let integ = Integrator::new(
            &sys,
            t0,
            y,
            seg,
            SVector::repeat(rtol),
            nominal * rtol,
            max_step,
        );
        Ok(Load { sys, integ, t: t0 })
    }

    fn do_step(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<StepEnd, ModelError> {
        params::finite_inputs(&TABLE, inputs)?;
        let (sys, integ) = (&mut self.sys, &mut self.integ);
        // The fastest time scale: J/Zc of a TLM flange (none with torque coupling).
        let t_fast = sys.ports[0].time_constant(inputs, t, sys.j);
        let end = step_integrated(sys, integ, inputs, self.t, t + h, t_fast, "maxStep")?;
        self.t = end.reached(t + h);
        Ok(end)
    }

    /// The law and its kinks come from `fresh`; the segment (mode) must index a kink interval.
    fn restored(self, fresh: Self, _inputs: &[InputSignal]) -> Result<Self, ModelError> {
        let mut sys = Rotor {
            inputs: self.sys.inputs,
            ..fresh.sys
        };
        sys.resume_from(&self.sys, self.t);
        let n_seg = sys.kinks.len();
        let integ = self
            .integ
            .restored(&fresh.integ, |&seg, _, _| seg <= n_seg)
            .map_err(|e| ModelError::msg(format!("FMU state refused: {e}")))?;
        check_restored(&sys.inputs, self.t, integ.t)?;
        Ok(Load {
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
        match v {
            vr::PHI => y[0],
            vr::W => y[1],
            vr::A => sys.accel(self.t, y[1]),
            vr::TAU_LOAD => sys.tau_load(self.t, y[1]),
            vr::TAU_LINE => sys.ports[0].torque(&sys.inputs, self.t, y[1]),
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
        match v {
            vr::PHI => Some(y[1]),
            vr::W => Some(sys.accel(self.t, y[1])),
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

/// Load-law rows `law` .. `J` (6 rows), names prefixed by `$p`: declared once for Load and Drivetrain.
#[macro_export]
macro_rules! load_rows {
    ($p:literal) => {{
        use $crate::models::load::LAWS;
        use $crate::models::ranges::*;
        use $crate::models::table::{choice, parameter, text_parameter, within};
        use $crate::models::Kind::*;
        [
            choice(concat!($p, "law"), 2, LAWS, "load torque law"),
            within(
                TORQUE,
                parameter(
                    concat!($p, "tau0"),
                    Real,
                    -1.4e5,
                    "N.m",
                    "constant torque (law 1), plateau (law 2)",
                ),
            ),
            within(
                DURATION,
                parameter(
                    concat!($p, "t_ramp"),
                    Real,
                    0.5,
                    "s",
                    "time at which the ramp reaches tau0 (law 2)",
                ),
            ),
            within(
                FAN,
                parameter(
                    concat!($p, "c_fan"),
                    Real,
                    1.0,
                    "N.m.s2/rad2",
                    "fan/pump coefficient (law 3)",
                ),
            ),
            text_parameter(
                concat!($p, "table.file"),
                "",
                "CSV file of rows 'time, torque' over the simulation time (law 4): a path, or a file of the FMU's resources folder",
            ),
            within(
                INERTIA,
                parameter(
                    concat!($p, "J"),
                    Real,
                    500.0,
                    "kg.m2",
                    "rotor inertia of the driven machine",
                ),
            ),
        ]
    }};
}
