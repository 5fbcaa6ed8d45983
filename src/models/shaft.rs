//! `Shaft`: a compliant-type torsional shaft between two flanges. It takes the angles and
//! speeds of both ends and gives the torques it applies to them.
//!
//! * `shaftModel = 1`, massless spring–damper: `T = c (phi_b - phi_a) + d (w_b - w_a)`.
//! * `shaftModel = 2`, distributed elastic shaft by the wave method (the wave-method paper)
//!   ([`crate::physics::wave_line`]): `a = sqrt(G/rho)`, `I_p = pi (D^4 - d^4)/32`,
//!   travel time `T_d = length/a`, impedance `Z = I_p sqrt(G rho)`; the shaft's own inertia
//!   `rho I_p length` is carried by the line.
//!
//! Material damping (both models): a viscous damper `d` between the ends, in parallel with
//! the line. The wave-method paper applies the shaft material damping as the boundary moment
//! `c_l l theta_xt`; with the end-to-end mean strain rate `theta_xt = (w_b - w_a)/l` this is
//! `d (w_b - w_a)` with `d = c_l`. It dissipates exactly `d (w_b - w_a)^2`, leaves the static
//! twist alone and gives model 1 as the limit of model 2 for a vanishing shaft inertia.
//!
//! Ports: `flange_a.tau = T(0)`, `flange_b.tau = -T(L)` (the torques the shaft applies to
//! what is connected; `T` the internal torque, positive for `phi_b > phi_a`).
//!
//! Model 2 between communication points: each end follows the trajectory
//! `psi(t) = psi_k + integral of w(t) + kappa (t - t_k)`, `w(t)` the speed input extrapolated
//! by its derivatives when the master gives them (held otherwise), and the constant `kappa =
//! (phi(t_k) - psi_k)/h` steers the trajectory back onto the angle input, so the line's end
//! angles never drift from the inputs by more than one step's extrapolation error. Each cell
//! of the line takes the mean speed `(psi(end) - psi(start))/dt` over it.
use super::params::{self, param};
use super::{table, InputSignal, Kind, Model, ModelError, StepEnd, Variable};
use crate::physics::wave_line::WaveLine;
use tlm::{TlmShaft, TlmStart};

mod exchange;
mod me_dependencies;
pub mod tlm;
use serde::{Deserialize, Serialize};

/// Most wave cells one doStep may compute (bounds the work of a call).
pub const MAX_CELLS_PER_STEP: f64 = 1e7;

/// Value references. Row `vr` of [`Shaft::variables`].
pub mod vr {
    pub const PHI_A: u32 = 0;
    pub const W_A: u32 = 1;
    pub const PHI_B: u32 = 2;
    pub const W_B: u32 = 3;
    pub const TAU_A: u32 = 4;
    pub const TAU_B: u32 = 5;
    pub const TWIST: u32 = 6;
    pub const TAU_MID: u32 = 7;
    pub const E_STORED: u32 = 8;
    pub const E_DISSIPATED: u32 = 9;
    pub const E_INPUT: u32 = 10;
    pub const MODEL: u32 = 11;
    pub const C: u32 = 12;
    pub const D: u32 = 13;
    pub const G: u32 = 14;
    pub const RHO: u32 = 15;
    pub const LENGTH: u32 = 16;
    pub const D_OUTER: u32 = 17;
    pub const D_INNER: u32 = 18;
    pub const CELLS: u32 = 19;
    /// Transmission-line mode ([`tlm`]), appended.
    pub const COUPLING: u32 = 20;
    pub const TLM_DELAY: u32 = 21;
    pub const C_A: u32 = 22;
    pub const C_RATE_A: u32 = 23;
    pub const ZC_A: u32 = 24;
    pub const C_B: u32 = 25;
    pub const C_RATE_B: u32 = 26;
    pub const ZC_B: u32 = 27;
    pub const TLM_SLOPE: u32 = 28;
    pub const COUNT: u32 = 29;
}

/// Steel shaft, 1 m long, 100 mm solid.
pub mod defaults {
    pub const G: f64 = 8.1e10;
    pub const RHO: f64 = 7850.0;
    pub const LENGTH: f64 = 1.0;
    pub const D_OUTER: f64 = 0.1;
    /// `G I_p / length` of the default geometry.
    pub const C: f64 = 795_215.640_439_916_5;
}

pub const SHAFT_MODELS: &[(i32, &str)] = &[(1, "massless spring-damper"), (2, "wave method")];
/// `coupling` choices.
pub const SHAFT_COUPLINGS: &[(i32, &str)] = &[
    (1, "torque: outputs flange_a.tau, flange_b.tau"),
    (
        2,
        "TLM: outputs the waves, their slopes and the impedances flange_x.c, flange_x.c_rate, flange_x.Zc for TLM flanges",
    ),
];

const ALL_INPUTS: &[u32] = &[vr::PHI_A, vr::W_A, vr::PHI_B, vr::W_B];
const ANGLES: &[u32] = &[vr::PHI_A, vr::PHI_B];

static TABLE: [Variable; vr::COUNT as usize] = {
    use crate::models::ranges::*;
    use table::{input, output, within};
    use Kind::*;
    table::join(&[
        &[
            within(ANGLE, input("flange_a.phi", "rad", "angle of end a")),
            within(SPEED, input("flange_a.w", "rad/s", "speed of end a")),
            within(ANGLE, input("flange_b.phi", "rad", "angle of end b")),
            within(SPEED, input("flange_b.w", "rad/s", "speed of end b")),
            output(
                "flange_a.tau",
                Real,
                "N.m",
                "torque the shaft applies at end a",
                ALL_INPUTS,
            ),
            output(
                "flange_b.tau",
                Real,
                "N.m",
                "torque the shaft applies at end b",
                ALL_INPUTS,
            ),
            output("twist", Real, "rad", "phi_b - phi_a", ANGLES),
            output(
                "tau_mid",
                Real,
                "N.m",
                "internal torque at mid-length",
                ALL_INPUTS,
            ),
            output(
                "energy.stored",
                Real,
                "J",
                "strain (+ kinetic, model 2) energy of the shaft",
                ANGLES,
            ),
            output(
                "energy.dissipated",
                Real,
                "J",
                "energy dissipated by the damping d",
                &[],
            ),
            output(
                "energy.input",
                Real,
                "J",
                "work done on the shaft at its ends",
                &[],
            ),
        ],
        &crate::shaft_rows!(""),
        // Appended: the transmission-line mode.
        &[
            table::choice("coupling", 1, SHAFT_COUPLINGS, "coupling to the flanges at the ends"),
            within(
                DURATION,
                table::parameter(
                    "tlmDelay",
                    Real,
                    0.0,
                    "s",
                    "TLM with shaftModel 1: delay T of the TLM spring (impedance c*T, parasitic inertia c*T^2), at least twice the first communication step; 0: exactly that",
                ),
            ),
            output("flange_a.c", Real, "N.m", "TLM: wave arriving at end a at the start of the coming communication step (the flange applies c + c_rate*(t - t_step) - Zc*w)", &[]),
            output("flange_a.c_rate", Real, "N.m/s", "TLM: slope over the coming communication step of the wave arriving at end a", &[]),
            output("flange_a.Zc", Real, "N.m.s/rad", "TLM: impedance at end a (line impedance + d)", &[]),
            output("flange_b.c", Real, "N.m", "TLM: wave arriving at end b at the start of the coming communication step", &[]),
            output("flange_b.c_rate", Real, "N.m/s", "TLM: slope of the wave arriving at end b", &[]),
            output("flange_b.Zc", Real, "N.m.s/rad", "TLM: impedance at end b", &[]),
            table::parameter(
                "tlmSlope",
                Boolean,
                1.0,
                "",
                "TLM: exchange the waves with their slopes (connect flange_x.c_rate to the flanges' c_rate: second order, higher without damper); false: held at their means over each step (c and Zc only: second order without damper, first with)",
            ),
        ],
    ])
};

/// The two shaft models.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum Body {
    Massless {
        c: f64,
    },
    Wave(WaveLine),
    /// Either model as a transmission line (`coupling = 2`), boxed (its history is large).
    Tlm(Box<TlmShaft>),
}

/// The Shaft FMU model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Shaft {
    body: Body,
    d: f64,
    t: f64,
    /// End trajectories at `t` (model 2) \[rad\].
    psi: [f64; 2],
    /// End trajectories at the start of the line's next cell (model 2) \[rad\].
    psi_cell: [f64; 2],
    e_diss: f64,
    e_in: f64,
    /// `waveCells = 0`: the line's initial state, rebuilt at the first step with
    /// `T_d/(4h)` cells (at least 4 communication steps per cell, see the README).
    auto_cells: Option<LineStart>,
    /// Model Exchange: the end angles and speeds `[phi_a, w_a, phi_b, w_b]` the master set
    /// last ([`exchange`]); unused in Co-Simulation.
    #[serde(default)]
    ends: [f64; 4],
}

/// What a wave line is built from \[N.m.s/rad, s, s, N.m, rad/s, rad/s\].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct LineStart {
    z: f64,
    td: f64,
    t0: f64,
    t_static: f64,
    w_a: f64,
    w_b: f64,
}

impl LineStart {
    fn build(&self, n: usize) -> WaveLine {
        WaveLine::new(
            self.z,
            self.td,
            n,
            self.t0,
            self.t_static,
            self.w_a,
            self.w_b,
        )
    }
}

/// Stiffness, travel time, impedance of the geometry \[N.m/rad, s, N.m.s/rad\].
pub fn wave_parameters(
    g: f64,
    rho: f64,
    length: f64,
    d_outer: f64,
    d_inner: f64,
) -> (f64, f64, f64) {
    let ip = std::f64::consts::PI * (d_outer.powi(4) - d_inner.powi(4)) / 32.0;
    let a = (g / rho).sqrt();
    (g * ip / length, length / a, ip * (g * rho).sqrt())
}

/// Row offsets of the shaft rows ([`shaft_rows!`](crate::shaft_rows)) from `shaftModel`.
pub mod sv {
    pub const MODEL: u32 = 0;
    pub const C: u32 = 1;
    pub const D: u32 = 2;
    pub const G: u32 = 3;
    pub const RHO: u32 = 4;
    pub const LENGTH: u32 = 5;
    pub const D_OUTER: u32 = 6;
    pub const D_INNER: u32 = 7;
    pub const CELLS: u32 = 8;
}

/// What a shaft is, from its parameters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum ShaftKind {
    /// Infinitely stiff (Drivetrain `shaftModel = 0`): its two ends are one body.
    Rigid,
    /// Massless spring of stiffness `c` \[N.m/rad\].
    Massless { c: f64 },
    /// Wave line of static stiffness `k` \[N.m/rad\], travel time `td` \[s\] and impedance
    /// `z` \[N.m.s/rad\] ([`wave_parameters`]).
    Wave { k: f64, td: f64, z: f64 },
}

/// A validated shaft: its kind, the damper `d` between its ends \[N.m.s/rad\] and the wave
/// cells asked for (`None`: automatic).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShaftSpec {
    pub kind: ShaftKind,
    pub d: f64,
    pub cells: Option<usize>,
}

impl ShaftSpec {
    /// Validates the shaft rows starting at value reference `base` (`shaftModel`) of
    /// `table`; `allow_rigid` admits `shaftModel = 0`; `waveCells` must be 0 (automatic) or
    /// in `min_cells..=100000`.
    pub fn from_params(
        table: &[Variable],
        values: &[f64],
        base: u32,
        allow_rigid: bool,
        min_cells: f64,
    ) -> Result<ShaftSpec, ModelError> {
        let name = |o: u32| table[(base + o) as usize].name;
        let d = params::non_negative(table, values, base + sv::D)?;
        let model = param(values, base + sv::MODEL) as i32;
        let kind = match model {
            0 if allow_rigid => ShaftKind::Rigid,
            1 => ShaftKind::Massless {
                c: params::positive(table, values, base + sv::C)?,
            },
            2 => {
                let pos = |o| params::positive(table, values, base + o);
                let g = pos(sv::G)?;
                let rho = pos(sv::RHO)?;
                let length = pos(sv::LENGTH)?;
                let d_o = pos(sv::D_OUTER)?;
                let d_i = params::non_negative(table, values, base + sv::D_INNER)?;
                if d_i >= d_o {
                    return Err(ModelError::var(
                        name(sv::D_INNER),
                        format!("must be < {} = {d_o}, got {d_i}", name(sv::D_OUTER)),
                    ));
                }
                let (k, td, z) = wave_parameters(g, rho, length, d_o, d_i);
                ShaftKind::Wave { k, td, z }
            }
            m => {
                let rigid = if allow_rigid { "0 (rigid), " } else { "" };
                return Err(ModelError::var(
                    name(sv::MODEL),
                    format!("must be {rigid}1 (massless) or 2 (wave), got {m}"),
                ));
            }
        };
        // Cells matter for (and are checked with) the wave model only.
        let cells =
            if param(values, base + sv::CELLS) == 0.0 || !matches!(kind, ShaftKind::Wave { .. }) {
                None
            } else {
                Some(params::in_range(table, values, base + sv::CELLS, min_cells, 1e5)? as usize)
            };
        Ok(ShaftSpec { kind, d, cells })
    }
}

/// `integral of u from t0 to t1` for an input polynomial.
fn integral(u: &InputSignal, t0: f64, t1: f64) -> f64 {
    let prim = |t: f64| {
        let s = t - u.t_ref;
        s * (u.value + s * (u.der[0] / 2.0 + s * u.der[1] / 6.0))
    };
    prim(t1) - prim(t0)
}

/// 3-point Gauss–Legendre rule on `[t0, t1]` (exact for polynomials of degree 5).
fn gauss3(t0: f64, t1: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (m, r) = (0.5 * (t0 + t1), 0.5 * (t1 - t0));
    let x = (0.6f64).sqrt() * r;
    r * (5.0 * f(m - x) + 8.0 * f(m) + 5.0 * f(m + x)) / 9.0
}

impl Shaft {
    fn ends(inputs: &[InputSignal], t: f64) -> [f64; 4] {
        [
            inputs[0].at(t),
            inputs[1].at(t),
            inputs[2].at(t),
            inputs[3].at(t),
        ]
    }

    /// `(tau_a, tau_b, tau_mid, stored)` at the current time.
    fn state_outputs(&self, inputs: &[InputSignal]) -> (f64, f64, f64, f64) {
        let [pa, wa, pb, wb] = Self::ends(inputs, self.t);
        let damper = self.d * (wb - wa);
        match &self.body {
            Body::Massless { c } => {
                let tw = pb - pa;
                let t = c * tw + damper;
                (t, -t, t, 0.5 * c * tw * tw)
            }
            Body::Wave(line) => {
                let e = line.end_torques(wa, wb);
                (
                    e.at_a + damper,
                    -(e.at_b + damper),
                    line.mid_torque() + damper,
                    line.stored_energy(),
                )
            }
            // The torque each end applies to a flange turning at its speed input: c - Zc*w.
            Body::Tlm(line) => {
                let zc = line.zc();
                (
                    line.c(0) - zc * wa,
                    line.c(1) - zc * wb,
                    line.mid_torque() + damper,
                    line.stored_energy(),
                )
            }
        }
    }

    /// The energy accounts and, in TLM mode, the waves and impedances at the ends (0 in
    /// torque mode).
    fn tlm_output(&self, v: u32) -> f64 {
        let Body::Tlm(line) = &self.body else {
            return match v {
                vr::E_DISSIPATED => self.e_diss,
                vr::E_INPUT => self.e_in,
                _ => 0.0,
            };
        };
        let (e_in, e_diss) = line.energies();
        match v {
            vr::E_DISSIPATED => e_diss,
            vr::E_INPUT => e_in,
            vr::C_A => line.c(0),
            vr::C_B => line.c(1),
            vr::C_RATE_A => line.c_rate(0),
            vr::C_RATE_B => line.c_rate(1),
            _ => line.zc(),
        }
    }

    fn step_massless(&mut self, c: f64, inputs: &[InputSignal], t: f64, h: f64) {
        let d = self.d;
        let dw = |s: f64| inputs[3].at(s) - inputs[1].at(s);
        let torque = |s: f64| c * (inputs[2].at(s) - inputs[0].at(s)) + d * dw(s);
        // Work on the shaft: -(tau_a w_a + tau_b w_b) = T (w_b - w_a).
        self.e_in += gauss3(t, t + h, |s| torque(s) * dw(s));
        self.e_diss += gauss3(t, t + h, |s| d * dw(s) * dw(s));
    }

    /// Model 2: computes every cell of the line that ends by `t + h`.
    fn step_wave(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<(), ModelError> {
        let Body::Wave(line) = &mut self.body else {
            unreachable!("step_wave on a wave shaft")
        };
        let dt = line.cell();
        let t_end = t + h;
        let cells = (t_end - line.cell_start(line.next_cell())) / dt;
        if cells > MAX_CELLS_PER_STEP {
            return Err(ModelError::msg(format!(
                "a communication step of {h} s spans {cells:.3e} wave cells of {dt:.3e} s (at most {MAX_CELLS_PER_STEP:e} per doStep): take shorter steps or fewer waveCells"
            )));
        }
        let speed = [&inputs[1], &inputs[3]];
        let kappa = [
            (inputs[0].at(t) - self.psi[0]) / h,
            (inputs[2].at(t) - self.psi[1]) / h,
        ];
        let psi0 = self.psi;
        let traj = |e: usize, s: f64| psi0[e] + integral(speed[e], t, s) + kappa[e] * (s - t);
        let tol = 1e-9 * dt;
        loop {
            let j = line.next_cell();
            let t1 = line.cell_start(j + 1);
            if t1 > t_end + tol {
                break;
            }
            let psi1 = [traj(0, t1), traj(1, t1)];
            let wa = (psi1[0] - self.psi_cell[0]) / dt;
            let wb = (psi1[1] - self.psi_cell[1]) / dt;
            self.psi_cell = psi1;
            let e = line.advance(wa, wb);
            let dw = wb - wa;
            let tau_a = e.at_a + self.d * dw;
            let tau_b = -(e.at_b + self.d * dw);
            self.e_in -= (tau_a * wa + tau_b * wb) * dt;
            self.e_diss += self.d * dw * dw * dt;
        }
        self.psi = [traj(0, t_end), traj(1, t_end)];
        Ok(())
    }
}

impl Model for Shaft {
    const NAME: &'static str = "Shaft";
    const GUID: &'static str = "{7d4e1f60-2b3a-4c8d-9e5f-1a2b3c4d5e02}";
    const DESCRIPTION: &'static str =
        "Torsional shaft: massless spring-damper or distributed elastic shaft by the wave (d'Alembert) method";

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
        params::finite_inputs(&TABLE, inputs)?;
        let spec = ShaftSpec::from_params(&TABLE, values, vr::MODEL, false, 2.0)?;
        let [pa, wa, pb, wb] = Self::ends(inputs, t0);
        let mut auto_cells = None;
        let d = spec.d;
        let tlm = match param(values, vr::COUPLING) {
            1.0 => false,
            2.0 => true,
            x => {
                return Err(ModelError::var(
                    "coupling",
                    format!("must be 1 (torque) or 2 (TLM), got {x}"),
                ))
            }
        };
        let delay = params::non_negative(&TABLE, values, vr::TLM_DELAY)?;
        let slope = param(values, vr::TLM_SLOPE) != 0.0;
        let tlm_start = |t_static: f64| TlmStart {
            d,
            slope,
            t0,
            t_static,
            phi: [pa, pb],
            w: [wa, wb],
        };
        let body = match spec.kind {
            ShaftKind::Massless { c } if tlm => Body::Tlm(Box::new(TlmShaft::spring(
                c,
                delay,
                tlm_start(c * (pb - pa)),
            ))),
            ShaftKind::Wave { k, td, z } if tlm => {
                Body::Tlm(Box::new(TlmShaft::wave((z, td), tlm_start(k * (pb - pa)))))
            }
            ShaftKind::Massless { c } => Body::Massless { c },
            ShaftKind::Wave { k, td, z } => {
                let start = LineStart {
                    z,
                    td,
                    t0,
                    t_static: k * (pb - pa),
                    w_a: wa,
                    w_b: wb,
                };
                let n = match spec.cells {
                    None => {
                        auto_cells = Some(start);
                        2
                    }
                    Some(n) => n,
                };
                Body::Wave(start.build(n))
            }
            ShaftKind::Rigid => unreachable!("rigid shafts are refused by from_params"),
        };
        Ok(Shaft {
            body,
            d,
            t: t0,
            psi: [pa, pb],
            psi_cell: [pa, pb],
            e_diss: 0.0,
            e_in: 0.0,
            auto_cells,
            ends: Self::ends(inputs, t0),
        })
    }

    fn do_step(&mut self, inputs: &[InputSignal], t: f64, h: f64) -> Result<StepEnd, ModelError> {
        if let Some(start) = self.auto_cells.take() {
            let n = (start.td / (4.0 * h)).floor().clamp(2.0, 1e5) as usize;
            self.body = Body::Wave(start.build(n));
        }
        match self.body {
            Body::Tlm(ref mut line) => {
                let [pa, wa, pb, wb] = Self::ends(inputs, t);
                line.step(t, h, [pa, pb], [wa, wb])
                    .map_err(ModelError::msg)?;
            }
            Body::Massless { c } => self.step_massless(c, inputs, t, h),
            Body::Wave(_) => self.step_wave(inputs, t, h)?,
        }
        self.t = t + h;
        Ok(StepEnd::Complete)
    }

    /// The conservative default, plus the end speeds for `energy.stored` (a wave line starts
    /// with the speeds varying linearly along it, so it stores their kinetic energy) and the
    /// end angles and speeds for the TLM waves (the static start state).
    fn initial_dependencies(v: u32) -> Vec<u32> {
        let extra: &[u32] = match v {
            vr::E_STORED => &[vr::W_A, vr::W_B],
            // TLM: the wave arriving at an end at the start comes from the static twist and
            // that end's speed (the line at rest relative to it there), plus the damper's
            // pull d*w_other.
            vr::C_A | vr::C_B => ALL_INPUTS,
            // Their slopes: the start history's, from the two end speeds.
            vr::C_RATE_A | vr::C_RATE_B => &[vr::W_A, vr::W_B],
            _ => &[],
        };
        super::conservative_initial_dependencies(Self::variables(), v, extra)
    }

    /// Parameters (stiffness, damping, line impedance and travel time) from `fresh`; a wave
    /// line only with buffers that fit them.
    fn restored(self, fresh: Self, _inputs: &[InputSignal]) -> Result<Self, ModelError> {
        let bad = |what: &str| ModelError::msg(format!("FMU state refused: {what}"));
        let body = match (&self.body, &fresh.body) {
            (Body::Massless { .. }, Body::Massless { .. }) => fresh.body.clone(),
            (Body::Wave(line), Body::Wave(f)) => {
                let (z, td) = f.impedance_and_travel_time();
                if !line.is_consistent_with(z, td) {
                    return Err(bad("the wave line does not fit the shaft's parameters"));
                }
                self.body.clone()
            }
            (Body::Tlm(line), Body::Tlm(f)) => {
                if !line.is_consistent_with(f) {
                    return Err(bad("the TLM line does not fit the shaft's parameters"));
                }
                self.body.clone()
            }
            _ => return Err(bad("the shaft model does not fit the parameters")),
        };
        if self.auto_cells.is_some() && fresh.auto_cells.is_none() {
            return Err(bad("automatic wave cells without waveCells = 0"));
        }
        let finite = [self.t, self.e_diss, self.e_in]
            .iter()
            .chain(&self.ends)
            .chain(&self.psi)
            .chain(&self.psi_cell)
            .all(|v| v.is_finite());
        if !finite {
            return Err(bad("the shaft state is not finite"));
        }
        Ok(Shaft {
            body,
            d: fresh.d,
            auto_cells: self.auto_cells.and(fresh.auto_cells),
            ..self
        })
    }

    fn output(&self, v: u32, inputs: &[InputSignal]) -> f64 {
        let out = || self.state_outputs(inputs);
        match v {
            vr::TAU_A => out().0,
            vr::TAU_B => out().1,
            vr::TWIST => inputs[2].at(self.t) - inputs[0].at(self.t),
            vr::TAU_MID => out().2,
            vr::E_STORED => out().3,
            vr::E_DISSIPATED..=vr::E_INPUT | vr::C_A..=vr::ZC_B => self.tlm_output(v),
            _ => f64::NAN,
        }
    }

    fn me_states() -> &'static [crate::models::exchange::StateVar] {
        &exchange::STATES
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

    fn output_derivative(&self, _vr: u32, _order: i32, _inputs: &[InputSignal]) -> Option<f64> {
        None
    }

    /// In TLM mode, once: the line lengthened to the master's latency (steps over T/2).
    fn take_warning(&mut self) -> Option<String> {
        match &mut self.body {
            Body::Tlm(line) => line.take_warning(),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests;

/// Shaft rows `shaftModel` .. `waveCells` (9 rows), names prefixed by `$p`: declared once for Shaft and Drivetrain.
#[macro_export]
macro_rules! shaft_rows {
    ($p:literal) => {{
        use $crate::models::shaft::{defaults, SHAFT_MODELS};
        use $crate::models::ranges::*;
        use $crate::models::table::{choice, parameter, within};
        use $crate::models::Kind::*;
        [
        choice(concat!($p, "shaftModel"), 1, SHAFT_MODELS, "shaft model"),
        within(TORSIONAL_STIFFNESS, parameter(concat!($p, "c"),
            Real,
            defaults::C,
            "N.m/rad",
            "torsional stiffness (model 1)",
        )),
        within(TORSIONAL_DAMPING, parameter(concat!($p, "d"),
            Real,
            0.0,
            "N.m.s/rad",
            "material damping between the ends (c_l of the wave-method paper)",
        )),
        within(MODULUS, parameter(concat!($p, "G"), Real, defaults::G, "Pa", "shear modulus (model 2)")),
        within(DENSITY, parameter(concat!($p, "rho"), Real, defaults::RHO, "kg/m3", "density (model 2)")),
        within(SHAFT_LENGTH, parameter(concat!($p, "length"),
            Real,
            defaults::LENGTH,
            "m",
            "shaft length (model 2)",
        )),
        within(DIAMETER, parameter(concat!($p, "d_outer"),
            Real,
            defaults::D_OUTER,
            "m",
            "outer diameter (model 2)",
        )),
        within(BORE, parameter(concat!($p, "d_inner"),
            Real,
            0.0,
            "m",
            "bore diameter, 0 for a solid shaft (model 2)",
        )),
        within(WAVE_CELLS, parameter(concat!($p, "waveCells"),
            Integer,
            0.0,
            "",
            "cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)",
        )),
        ]
    }};
}
