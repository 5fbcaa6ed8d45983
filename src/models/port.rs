//! The coupling of an inertia-type flange: torque (the flange takes the torque input
//! `<flange>.tau`) or transmission line (TLM).
//!
//! In TLM mode the flange reads the wave `c` \[N·m\] arriving from the line at the start of
//! the communication step, its slope `c_rate` \[N·m/s\] over the step and the line impedance
//! `Zc` \[N·m·s/rad\] (inputs `<flange>.c`, `<flange>.c_rate`, `<flange>.Zc`); within the step
//! `[t, t + h]` the line applies the torque
//!
//! `tau(s) = c + c_rate*(s - t) - Zc*w(s)`
//!
//! with `w` the flange's own speed, evaluated continuously inside the FMU's solver (at every
//! internal step, with events located as ever): the arriving wave as the Shaft in TLM mode
//! gives it, the L2 projection of the wave on the linear functions of the step, by its value
//! at the step's start and its slope (left unconnected, `c_rate = 0` and the wave is held at
//! `c`). This is the inertia ("Q-type") side of transmission-line modelling (Hopsan; Braun and
//! Fritzson, SIMULATION 2022): only the wave, known one line delay ahead, crosses the FMU
//! boundary, and the impedance acts inside the inertia as a damper, implicitly, so the
//! coupling is stable by construction. At a communication point (outputs) the wave is where
//! the last step's ramp ended, `c + c_rate*h`, until the master sets that flange's `c`, `c_rate` or `Zc` (any value, the same included),
//! then `c`: `<flange>.tau_line` is the torque actually applied.
//!
//! Every inertia-type model declares its flanges' rows with [`tlm_port_rows!`] (the
//! parameter `<flange>.coupling`, the inputs `<flange>.c`, `<flange>.c_rate`, `<flange>.Zc`,
//! the output `<flange>.tau_line`) and builds a [`Port`] per flange.
use super::{InputSignal, ModelError, Variable};
use serde::{Deserialize, Serialize};

/// `<flange>.coupling` choices.
pub const COUPLINGS: &[(i32, &str)] = &[
    (1, "torque: the input <flange>.tau"),
    (
        2,
        "TLM: tau = <flange>.c + <flange>.c_rate*(t - t_step) - <flange>.Zc*w from the transmission-line inputs",
    ),
];

/// How a flange takes the torque of what it is connected to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Coupling {
    Torque,
    Tlm,
}

/// One flange's coupling and the input slots it reads (indices into the model's inputs).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Port {
    pub coupling: Coupling,
    /// Slot of `<flange>.tau`.
    pub tau: usize,
    /// Slots of `<flange>.c`, `<flange>.c_rate` and `<flange>.Zc`.
    pub c: usize,
    pub c_rate: usize,
    pub zc: usize,
    /// Start of the communication step being integrated (`None` between steps).
    #[serde(skip)]
    pub t_step: Option<f64>,
    /// Start of the last step taken with the inputs the system holds (`None` before the first
    /// or once an input is set): between steps the wave is then where that step's ramp
    /// ended, `c + c_rate*(t - t_last)`, else `c`.
    pub t_last: Option<f64>,
}

impl Port {
    /// The port of a flange whose `<flange>.coupling` row is `values[coupling_vr]`, reading
    /// the input slots `tau` and `c` (its TLM inputs `c`, `c_rate`, `Zc` in consecutive slots).
    pub fn from_params(
        table: &[Variable],
        values: &[f64],
        coupling_vr: u32,
        tau: usize,
        c: usize,
    ) -> Result<Port, ModelError> {
        let coupling = match values[coupling_vr as usize] {
            1.0 => Coupling::Torque,
            2.0 => Coupling::Tlm,
            x => {
                return Err(ModelError::var(
                    table[coupling_vr as usize].name,
                    format!("must be 1 (torque) or 2 (TLM), got {x}"),
                ))
            }
        };
        Ok(Port {
            coupling,
            tau,
            c,
            c_rate: c + 1,
            zc: c + 2,
            t_step: None,
            t_last: None,
        })
    }

    /// The communication step being integrated (see [`crate::models::Driven::set_step`]).
    pub fn set_step(&mut self, step: Option<(f64, f64)>) {
        self.t_step = step.map(|(t0, _)| t0);
        if let Some(t0) = self.t_step {
            self.t_last = Some(t0);
        }
    }

    /// The master set the input of slot `slot` (whatever its value): if it is one of this
    /// TLM port's `c`, `c_rate`, `Zc`, the wave between steps is from now on the coming
    /// step's start value `c`. Returns whether that changed what the port shows.
    pub fn input_set(&mut self, slot: usize) -> bool {
        let hit = self.coupling == Coupling::Tlm
            && self.t_last.is_some()
            && [self.c, self.c_rate, self.zc].contains(&slot);
        if hit {
            self.t_last = None;
        }
        hit
    }

    /// The start of the last step from the port of a saved FMU state at time `t` \[s\]: kept
    /// when it is a time not after `t`, dropped otherwise (a forged state then reads `c`).
    pub fn resume_from(&mut self, saved: &Port, t: f64) {
        self.t_last = saved.t_last.filter(|&t0| t0.is_finite() && t0 <= t);
    }

    /// The torque the outside applies to the flange at `t` \[N·m\], the flange turning at `w`
    /// \[rad/s\]: the torque input, or `c - Zc*w` in TLM mode.
    #[inline]
    pub fn torque(&self, inputs: &[InputSignal], t: f64, w: f64) -> f64 {
        match self.coupling {
            Coupling::Torque => inputs[self.tau].at(t),
            Coupling::Tlm => {
                let ramp = self
                    .t_step
                    .or(self.t_last)
                    .map_or(0.0, |t0| inputs[self.c_rate].at(t) * (t - t0));
                inputs[self.c].at(t) + ramp - inputs[self.zc].at(t) * w
            }
        }
    }

    /// The line impedance acting on the flange at `t` \[N·m·s/rad\] (0 with torque coupling):
    /// with the flange's inertia `J` it sets the time constant `J/Zc` of the model.
    #[inline]
    pub fn impedance(&self, inputs: &[InputSignal], t: f64) -> f64 {
        match self.coupling {
            Coupling::Torque => 0.0,
            Coupling::Tlm => inputs[self.zc].at(t),
        }
    }

    /// The time constant `j/Zc` \[s\] of a flange of inertia `j` in TLM mode, `INFINITY`
    /// with torque coupling or `Zc = 0`.
    pub fn time_constant(&self, inputs: &[InputSignal], t: f64, j: f64) -> f64 {
        let zc = self.impedance(inputs, t);
        if zc > 0.0 {
            j / zc
        } else {
            f64::INFINITY
        }
    }
}

/// The rows of a flange's coupling, names prefixed by `$f` (the flange, e.g. `"flange_a."`):
/// `[coupling parameter, c input, c_rate input, Zc input, tau_line output]`.
/// `$tau_line_deps` are the inputs `tau_line` reads at a communication point (the torque
/// input, `c` and `Zc` of this flange).
#[macro_export]
macro_rules! tlm_port_rows {
    ($f:literal, $tau_line_deps:expr) => {{
        use $crate::models::port::COUPLINGS;
        use $crate::models::ranges::{TORQUE, TORQUE_RATE, TORSIONAL_DAMPING};
        use $crate::models::table::{choice, input, output, within};
        [
            choice(
                concat!($f, "coupling"),
                1,
                COUPLINGS,
                "coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)",
            ),
            within(
                TORQUE,
                input(
                    concat!($f, "c"),
                    "N.m",
                    "TLM: wave torque arriving from the line at the start of the communication step",
                ),
            ),
            within(
                TORQUE_RATE,
                input(
                    concat!($f, "c_rate"),
                    "N.m/s",
                    "TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)",
                ),
            ),
            within(
                TORSIONAL_DAMPING,
                input(
                    concat!($f, "Zc"),
                    "N.m.s/rad",
                    "TLM: characteristic impedance of the line",
                ),
            ),
            output(
                concat!($f, "tau_line"),
                $crate::models::Kind::Real,
                "N.m",
                "torque the outside applies to the flange: tau (torque coupling) or the line's c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange's c, c_rate or Zc is set)",
                $tau_line_deps,
            ),
        ]
    }};
}

/// Model Exchange refuses TLM coupling: a TLM port takes the wave of a line at each
/// communication step and ramps it over the step, a construct of Co-Simulation (the line's
/// delay is what decouples the FMUs); in Model Exchange the master's solver joins the FMUs
/// directly. `flanges` names each port's flange prefix (`"flange_a."`).
pub fn me_refusal(ports: &[Port], flanges: &[&str]) -> Option<super::ModelError> {
    ports
        .iter()
        .zip(flanges)
        .find(|(p, _)| p.coupling == Coupling::Tlm)
        .map(|(_, f)| {
            super::ModelError::var(
                &format!("{f}coupling"),
                "2 (TLM) is a Co-Simulation coupling (the line's wave ramped over each communication step) and has no Model Exchange form: in Model Exchange connect the torque (coupling = 1); for TLM use Co-Simulation",
            )
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signal(value: f64) -> InputSignal {
        InputSignal {
            value,
            ..Default::default()
        }
    }

    #[test]
    fn tlm_torque_is_the_wave_minus_the_impedance_times_the_speed() {
        let inputs = [signal(7.0), signal(100.0), signal(40.0), signal(3.0)];
        let mut p = Port {
            coupling: Coupling::Tlm,
            tau: 0,
            c: 1,
            c_rate: 2,
            zc: 3,
            t_step: None,
            t_last: None,
        };
        assert_eq!(p.torque(&inputs, 0.0, 5.0), 100.0 - 3.0 * 5.0);
        assert_eq!(p.time_constant(&inputs, 0.0, 6.0), 2.0);
        // Inside a step the wave ramps from its value at the step's start.
        p.set_step(Some((1.0, 1.5)));
        assert_eq!(p.torque(&inputs, 1.5, 5.0), 100.0 + 40.0 * 0.5 - 3.0 * 5.0);
        // After the step, where its ramp ended, also when another input is set; once one of
        // the port's own is set, its start value.
        p.set_step(None);
        assert_eq!(p.torque(&inputs, 1.5, 5.0), 100.0 + 40.0 * 0.5 - 3.0 * 5.0);
        assert!(!p.input_set(0));
        assert_eq!(p.torque(&inputs, 1.5, 5.0), 100.0 + 40.0 * 0.5 - 3.0 * 5.0);
        assert!(p.input_set(2));
        assert_eq!(p.torque(&inputs, 1.5, 5.0), 100.0 - 3.0 * 5.0);
        assert!(!p.input_set(1), "already showing the start value");
        let q = Port {
            coupling: Coupling::Torque,
            ..p
        };
        assert_eq!(q.torque(&inputs, 0.0, 5.0), 7.0);
        assert_eq!(q.time_constant(&inputs, 0.0, 6.0), f64::INFINITY);
    }
}
