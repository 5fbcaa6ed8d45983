//! Work-precision driver for scripts/bench (not a test): GearStage called directly through
//! the `Model` trait (the FMI layer adds ~2 %, see examples/bench_master.rs), with the same
//! command line and output as the SUNDIALS peer (scripts/peer/gear_peer.c).
//!
//! cargo run --release --example bench_wp -- params SCENARIO
//!     every parameter and input as "name value" (the peer's parameter file)
//! cargo run --release --example bench_wp -- run SCENARIO METHOD RTOL W_SYNC REPEATS TRAJ
//!     METHOD dopri5 | dop853 (`solver.method`). W_SYNC > 0: coupled run, the pinion torque
//!     tau_a = T_r (W_SYNC - w_a)/(W_SYNC - w_r) is recomputed from the pinion speed output at
//!     every communication step (T_r = flange_a.tau, w_r = w_a_start). Prints key=value lines
//!     (best wall time of REPEATS runs in this process, counters); TRAJ ("-" for none) gets
//!     "t force w_a delta stored contact" at every communication point.
#[path = "../tests/common/master.rs"]
#[allow(dead_code)]
mod master;
#[path = "../tests/common/peer.rs"]
mod peer;
use gearfmu::models::gear_stage::{vr, GearStage};
use gearfmu::models::{InputSignal, Model};
use peer::{case, Case};
use std::io::Write;
use std::time::Instant;

#[derive(Default)]
struct Counts {
    steps: f64,
    rhs: f64,
    impacts: f64,
}

/// One whole simulation: the part the instruction counts of scripts/bench are collected for
/// (`valgrind --toggle-collect=*run_case*`).
#[inline(never)]
fn run_case(c: &Case, w_sync: f64, traj: &mut [[f64; 6]]) -> Counts {
    let mut inputs = c.inputs.clone();
    let (t_r, w_r) = (
        c.values[vr::TAU_A as usize],
        c.values[vr::W_A_START as usize],
    );
    let motor = |w: f64| t_r * (w_sync - w) / (w_sync - w_r);
    if w_sync > 0.0 {
        inputs[0].value = motor(w_r);
    }
    let mut m = GearStage::initialize(&c.values, &inputs, 0.0, None).unwrap();
    let n = traj.len() - 1;
    let sample = |m: &GearStage, inputs: &[InputSignal], t: f64| {
        [
            t,
            m.output(vr::FORCE, inputs),
            m.output(vr::W_A, inputs),
            m.output(vr::DELTA, inputs),
            m.output(vr::E_STORED, inputs),
            m.output(vr::CONTACT, inputs),
        ]
    };
    traj[0] = sample(&m, &inputs, 0.0);
    for i in 0..n {
        if w_sync > 0.0 {
            inputs[0].value = motor(m.output(vr::W_A, &inputs));
        }
        let t = i as f64 * c.step;
        m.do_step(&inputs, t, c.step).unwrap();
        traj[i + 1] = sample(&m, &inputs, t + c.step);
    }
    Counts {
        steps: m.output(vr::STEPS, &inputs),
        rhs: m.output(vr::RHS_EVALS, &inputs),
        impacts: m.output(vr::IMPACTS, &inputs),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    match args.get(1).map(String::as_str) {
        Some("params") => {
            print!("{}", peer::peer_params(&case(&args[2])));
        }
        Some("run") => {
            let mut c = case(&args[2]);
            let method = match args[3].as_str() {
                "dopri5" => 1.0,
                "dop853" => 2.0,
                m => panic!("method must be dopri5 or dop853, got {m}"),
            };
            peer::set(&mut c, "solver.method", method);
            c.values[vr::RTOL as usize] = args[4].parse().unwrap();
            let w_sync: f64 = args[5].parse().unwrap();
            let repeats: usize = args[6].parse().unwrap();
            let n = (c.stop / c.step).round() as usize;
            let mut traj = vec![[0.0; 6]; n + 1];
            let mut best = f64::INFINITY;
            let mut counts = Counts::default();
            for _ in 0..repeats {
                let t0 = Instant::now();
                counts = run_case(&c, w_sync, &mut traj);
                best = best.min(t0.elapsed().as_secs_f64());
            }
            println!(
                "wall={best:.9e}\nsteps={}\nrhs={}\nimpacts={}",
                counts.steps, counts.rhs, counts.impacts
            );
            if args[7] != "-" {
                let mut f = std::io::BufWriter::new(std::fs::File::create(&args[7]).unwrap());
                for s in &traj {
                    writeln!(
                        f,
                        "{:.17e} {:.17e} {:.17e} {:.17e} {:.17e} {}",
                        s[0], s[1], s[2], s[3], s[4], s[5]
                    )
                    .unwrap();
                }
            }
        }
        _ => {
            eprintln!("usage: bench_wp params SCENARIO | bench_wp run SCENARIO METHOD RTOL W_SYNC REPEATS TRAJ");
            std::process::exit(2);
        }
    }
}
