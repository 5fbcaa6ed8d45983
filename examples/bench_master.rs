//! Benchmark driver for scripts/bench (not a test): runs a scenario through the `fmi` crate
//! (Rust master) and prints `key=value` lines.
//!
//! cargo run --release --example bench_master -- dist/GearStage.fmu tests/scenarios/seed003_rated.txt REPEATS
#[path = "../tests/common/master.rs"]
mod master;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (fmu, scen, repeats) = (
        &args[1],
        &args[2],
        args.get(3).map_or(5, |r| r.parse().unwrap()),
    );
    let (stop, step, params) = master::scenario(scen);
    let import: Fmi2Import = fmi::import::from_path(fmu).unwrap();
    let vars = master::variables(&import);
    let start = |inst: &mut fmi::fmi2::instance::InstanceCS| master::start(inst, &vars, &params);
    let outs: Vec<u32> = ["mesh.delta", "mesh.force", "flange_a.w", "flange_b.w"]
        .iter()
        .map(|n| vars[*n].0)
        .collect();
    let n = (stop / step).round() as usize;
    let mut best = f64::INFINITY;
    let mut buf = vec![0.0; outs.len()];
    let mut counters = [0i32; 2];
    for r in 0..repeats {
        let mut inst = import.instantiate_cs("bench", false, false).unwrap();
        start(&mut inst);
        let t0 = Instant::now();
        for i in 0..n {
            inst.do_step(i as f64 * step, step, true).unwrap();
            inst.get_real(&outs, &mut buf).unwrap();
        }
        let dt = t0.elapsed().as_secs_f64();
        best = best.min(dt);
        inst.get_integer(
            &[vars["solver.steps"].0, vars["solver.rhsEvaluations"].0],
            &mut counters,
        )
        .unwrap();
        eprintln!("  rust master run {}/{repeats}: {dt:.4} s", r + 1);
    }
    println!("rust_sim_per_wall={}", stop / best);
    // The same work without the FMI layer: the model called directly, same calls per step.
    {
        use gearfmu::models::gear_stage::GearStage;
        use gearfmu::models::{InputSignal, Model};
        let table = GearStage::variables();
        let mut values: Vec<f64> = table.iter().map(|v| v.start.unwrap_or(0.0)).collect();
        let mut inputs = vec![InputSignal::default(); 2];
        for (k, v) in &params {
            let i = table.iter().position(|r| r.name == k).unwrap();
            match k.as_str() {
                "flange_a.tau" => inputs[0].value = *v,
                "flange_b.tau" => inputs[1].value = *v,
                _ => values[i] = *v,
            }
        }
        let mut best_direct = f64::INFINITY;
        for _ in 0..repeats {
            let mut m = GearStage::initialize(&values, &inputs, 0.0, None).unwrap();
            let t0 = Instant::now();
            for i in 0..n {
                m.do_step(&inputs, i as f64 * step, step).unwrap();
                for (b, &vr) in buf.iter_mut().zip(&outs) {
                    *b = m.output(vr, &inputs);
                }
            }
            best_direct = best_direct.min(t0.elapsed().as_secs_f64());
        }
        println!("direct_sim_per_wall={}", stop / best_direct);
    }
    println!("steps_per_sim_s={}", counters[0] as f64 / stop);
    println!("rhs_per_sim_s={}", counters[1] as f64 / stop);
    // Calls that need no integration work.
    let mut inst = import.instantiate_cs("bench0", false, false).unwrap();
    start(&mut inst);
    inst.do_step(0.0, step, true).unwrap();
    let m = 200_000;
    let t0 = Instant::now();
    for _ in 0..m {
        inst.do_step(step, 0.0, true).unwrap();
    }
    println!(
        "zero_step_ns={}",
        t0.elapsed().as_secs_f64() / m as f64 * 1e9
    );
    let t0 = Instant::now();
    for _ in 0..m {
        inst.get_real(&outs, &mut buf).unwrap();
    }
    println!(
        "get_real4_ns={}",
        t0.elapsed().as_secs_f64() / m as f64 * 1e9
    );
    // A step inside the last internal step (dense output only).
    let t0 = Instant::now();
    let mut t = step;
    let h = 1e-9;
    for _ in 0..m {
        inst.do_step(t, h, true).unwrap();
        t += h;
    }
    println!(
        "dense_step_ns={}",
        t0.elapsed().as_secs_f64() / m as f64 * 1e9
    );
}
