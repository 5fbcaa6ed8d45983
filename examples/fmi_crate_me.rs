//! Runs a scenario on a packaged FMU in Model Exchange through the `fmi` crate (the Rust
//! master of the cross-master matrix, its Model Exchange import `instantiate_me`) with a solver
//! loop of its own, and writes the outputs at every communication point as CSV.
//!
//! cargo run --release --example fmi_crate_me -- FMU SCENARIO OUT.csv RTOL NAME...
//!
//! The solver: Dormand–Prince 5(4) with Hairer's error control (`err = rms(e_i / (atol_i +
//! rtol max(|x_i|, |x_new_i|)))`, `atol_i = rtol * nominal_i` from
//! fmi2GetNominalsOfContinuousStates) and its 4th-order dense output. Steps end on every
//! communication point and on every time event (`nextEventTime`). A state event is a change of
//! sign of an event indicator between the ends of an accepted step; it is located by bisection
//! on the dense output to 4 ulp of the time, and the step is cut at the right end of that
//! bracket (where the indicator has changed sign). At each event: fmi2EnterEventMode, the
//! event iteration (fmi2NewDiscreteStates until no new discrete states are needed), the states
//! read back if they changed, fmi2EnterContinuousTimeMode. fmi2CompletedIntegratorStep after
//! every accepted step. A derivative the FMU discards (fmi2Discard) rejects the step.
#[path = "../tests/common/master.rs"]
#[allow(dead_code)]
mod master;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, ModelExchange};
use fmi::traits::FmiImport;
use fmi::EventFlags;
use std::io::Write;

/// Dormand–Prince 5(4): nodes, stage coefficients, error weights, dense-output weights.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

struct Me {
    inst: fmi::fmi2::instance::InstanceME,
    nx: usize,
    nz: usize,
    /// Right-hand-side evaluations, for the report on stderr.
    evals: u64,
}

impl Me {
    /// Sets the time and the states; then `dx` (false: the FMU discarded them).
    fn rhs(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> bool {
        self.evals += 1;
        self.inst.set_time(t).expect("fmi2SetTime");
        if self.nx > 0 {
            self.inst
                .set_continuous_states(x)
                .expect("fmi2SetContinuousStates");
        }
        match self.inst.get_derivatives(dx) {
            Ok(_) => dx.iter().all(|d| d.is_finite()),
            Err(fmi::fmi2::Fmi2Error::Discard) => false,
            Err(e) => panic!("fmi2GetDerivatives: {e:?}"),
        }
    }

    /// The event indicators at `(t, x)`.
    fn indicators(&mut self, t: f64, x: &[f64], z: &mut [f64]) {
        self.inst.set_time(t).expect("fmi2SetTime");
        if self.nx > 0 {
            self.inst
                .set_continuous_states(x)
                .expect("fmi2SetContinuousStates");
        }
        self.indicators_here(z);
    }

    fn indicators_here(&mut self, z: &mut [f64]) {
        if self.nz > 0 {
            let ok = self
                .inst
                .get_event_indicators(z)
                .expect("fmi2GetEventIndicators");
            assert!(ok, "fmi2GetEventIndicators discarded the indicators");
        }
    }

    /// Event mode, the event iteration, continuous-time mode; the states read back.
    fn event(&mut self, x: &mut [f64]) -> Option<f64> {
        self.inst.enter_event_mode().expect("fmi2EnterEventMode");
        let next = self.iterate(x);
        self.inst
            .enter_continuous_time_mode()
            .expect("fmi2EnterContinuousTimeMode");
        next
    }

    fn iterate(&mut self, x: &mut [f64]) -> Option<f64> {
        let mut flags = EventFlags::default();
        for _ in 0..100 {
            flags.reset();
            self.inst
                .new_discrete_states(&mut flags)
                .expect("fmi2NewDiscreteStates");
            assert!(!flags.terminate_simulation, "the FMU asked to terminate");
            if !flags.discrete_states_need_update {
                break;
            }
        }
        assert!(
            !flags.discrete_states_need_update,
            "the event iteration did not end"
        );
        if self.nx > 0 {
            self.inst
                .get_continuous_states(x)
                .expect("fmi2GetContinuousStates");
        }
        flags.next_event_time
    }
}

/// The dense output of the last step `[t0, t0 + h]`.
struct Dense {
    t0: f64,
    h: f64,
    r: [Vec<f64>; 5],
}

impl Dense {
    fn at(&self, t: f64, out: &mut [f64]) {
        let th = (t - self.t0) / self.h;
        let th1 = 1.0 - th;
        for (i, o) in out.iter_mut().enumerate() {
            let r = &self.r;
            *o = r[0][i] + th * (r[1][i] + th1 * (r[2][i] + th * (r[3][i] + th1 * r[4][i])));
        }
    }
}

fn crossed(z0: &[f64], z: &[f64]) -> bool {
    z0.iter()
        .zip(z)
        .any(|(a, b)| *a != 0.0 && (*a > 0.0) != (*b > 0.0))
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (fmu, scen, out, rtol, names) = (
        &args[1],
        &args[2],
        &args[3],
        args[4].parse::<f64>().expect("RTOL"),
        &args[5..],
    );
    let (stop, step, params) = master::scenario(scen);
    let import: Fmi2Import = fmi::import::from_path(fmu).expect("load FMU");
    let vars = master::variables(&import);
    let md = import.model_description();
    let (nx, nz) = (md.num_states(), md.num_event_indicators());
    let inst = import
        .instantiate_me("fmi-crate-me", false, false)
        .expect("instantiate for Model Exchange");
    let mut me = Me {
        inst,
        nx,
        nz,
        evals: 0,
    };
    me.inst.setup_experiment(None, 0.0, None).unwrap();
    me.inst.enter_initialization_mode().unwrap();
    for (k, v) in &params {
        let (vr, kind) = &vars[k];
        if kind.starts_with("Boolean") {
            me.inst.set_boolean(&[*vr], &[(*v != 0.0) as i32]).unwrap();
        } else if kind.starts_with("Integer") || kind.starts_with("Enumeration") {
            me.inst.set_integer(&[*vr], &[*v as i32]).unwrap();
        } else {
            me.inst.set_real(&[*vr], &[*v]).unwrap();
        }
    }
    me.inst.exit_initialization_mode().unwrap();
    let mut x = vec![0.0; nx];
    let mut next_event = me.iterate(&mut x);
    me.inst.enter_continuous_time_mode().unwrap();
    let mut nominal = vec![1.0; nx];
    if nx > 0 {
        me.inst
            .get_nominals_of_continuous_states(&mut nominal)
            .unwrap();
    }
    let atol: Vec<f64> = nominal.iter().map(|n| rtol * n.abs().max(1e-300)).collect();

    let vrs: Vec<u32> = names.iter().map(|n| vars[n.as_str()].0).collect();
    let mut f = std::io::BufWriter::new(std::fs::File::create(out).unwrap());
    let mut vals = vec![0.0; vrs.len()];
    let mut write_row = |me: &mut Me, t: f64| {
        me.inst.get_real(&vrs, &mut vals).unwrap();
        let row: Vec<String> = vals.iter().map(|v| format!("{v:e}")).collect();
        writeln!(f, "{t},{}", row.join(",")).unwrap();
    };

    let mut t = 0.0;
    let mut k: Vec<Vec<f64>> = vec![vec![0.0; nx]; 7];
    let mut z0 = vec![0.0; nz];
    let mut z = vec![0.0; nz];
    let mut xs = vec![0.0; nx];
    let mut y1 = vec![0.0; nx];
    assert!(me.rhs(t, &x, &mut k[0]), "the derivatives at the start");
    me.indicators_here(&mut z0);
    write_row(&mut me, 0.0);
    let n_out = (stop / step).round() as usize;
    let mut h = step.min(1e-6);
    let (mut accepted, mut rejected, mut events) = (0u64, 0u64, 0u64);
    for i in 1..=n_out {
        let t_out = i as f64 * step;
        while t < t_out {
            // The step ends on the communication point or on the time event before it.
            let mut end = t_out;
            if let Some(te) = next_event.filter(|&te| te > t && te < t_out) {
                end = te;
            }
            let last = t + h >= end;
            let hh = if last { end - t } else { h };
            let t1 = if last { end } else { t + hh };
            // The stages (k[0] holds f(t, x): FSAL).
            let mut ok = true;
            for s in 1..7 {
                for j in 0..nx {
                    let mut acc = 0.0;
                    for (m, km) in k.iter().enumerate().take(s) {
                        acc += A[s][m] * km[j];
                    }
                    xs[j] = x[j] + hh * acc;
                }
                let ts = if s == 6 { t1 } else { t + C[s] * hh };
                let (head, tail) = k.split_at_mut(s);
                let _ = head;
                if !me.rhs(ts, &xs, &mut tail[0]) {
                    ok = false;
                    break;
                }
            }
            if !ok {
                rejected += 1;
                h = hh * 0.25;
                assert!(
                    h > 1e-15 * t.abs().max(1e-3),
                    "step size underflow at t = {t}"
                );
                continue;
            }
            // y1 is the 6th stage's argument (the 5th-order solution, row 7 of A).
            y1.copy_from_slice(&xs);
            let mut err = 0.0;
            for j in 0..nx {
                let e: f64 = (0..7).map(|m| E[m] * k[m][j]).sum::<f64>() * hh;
                let sk = atol[j] + rtol * x[j].abs().max(y1[j].abs());
                err += (e / sk) * (e / sk);
            }
            let err = (err / nx.max(1) as f64).sqrt();
            let fac = (0.9 * err.powf(-0.2)).clamp(0.2, 5.0);
            if err > 1.0 {
                rejected += 1;
                h = hh * fac.min(1.0);
                continue;
            }
            // Accepted: the dense output, then the events inside the step.
            let mut r: [Vec<f64>; 5] = std::array::from_fn(|_| vec![0.0; nx]);
            for j in 0..nx {
                let dy = y1[j] - x[j];
                let bspl = hh * k[0][j] - dy;
                r[0][j] = x[j];
                r[1][j] = dy;
                r[2][j] = bspl;
                r[3][j] = dy - hh * k[6][j] - bspl;
                r[4][j] = hh * (0..7).map(|m| D[m] * k[m][j]).sum::<f64>();
            }
            let dense = Dense { t0: t, h: hh, r };
            me.indicators_here(&mut z); // the FMU is at (t1, y1) (the last stage)
            if crossed(&z0, &z) {
                let (mut a, mut b) = (t, t1);
                let tol = 4.0 * f64::EPSILON * t1.abs().max(1e-3);
                let mut xm = vec![0.0; nx];
                while b - a > tol {
                    let m = 0.5 * (a + b);
                    dense.at(m, &mut xm);
                    me.indicators(m, &xm, &mut z);
                    if crossed(&z0, &z) {
                        b = m;
                    } else {
                        a = m;
                    }
                }
                dense.at(b, &mut x);
                me.inst.set_time(b).unwrap();
                if nx > 0 {
                    me.inst.set_continuous_states(&x).unwrap();
                }
                let (mut enter, mut terminate) = (false, false);
                me.inst
                    .completed_integrator_step(true, &mut enter, &mut terminate)
                    .unwrap();
                t = b;
                if let Some(te) = me.event(&mut x) {
                    next_event = Some(te);
                }
                events += 1;
                accepted += 1;
                assert!(me.rhs(t, &x, &mut k[0]), "the derivatives after an event");
                me.indicators_here(&mut z0);
                h = hh.max(1e-12);
                continue;
            }
            let (mut enter, mut terminate) = (false, false);
            me.inst
                .completed_integrator_step(true, &mut enter, &mut terminate)
                .unwrap();
            accepted += 1;
            t = t1;
            x.copy_from_slice(&y1);
            k.swap(0, 6);
            z0.copy_from_slice(&z);
            let time_event = next_event.is_some_and(|te| te <= t);
            if time_event || enter {
                next_event = me.event(&mut x);
                events += 1;
                assert!(
                    me.rhs(t, &x, &mut k[0]),
                    "the derivatives after a time event"
                );
                me.indicators_here(&mut z0);
            }
            if !last {
                h = hh * fac;
            }
        }
        write_row(&mut me, t_out);
    }
    me.inst.terminate().unwrap();
    eprintln!(
        "fmi_crate_me: {accepted} steps accepted, {rejected} rejected, {events} events, {} derivative evaluations",
        me.evals
    );
}
