//! Runs a scenario on a packaged FMU through the `fmi` crate (the Rust master of the
//! cross-master matrix) and writes the outputs at every communication point as CSV.
//!
//! cargo run --release --example fmi_crate_run -- FMU SCENARIO OUT.csv NAME...
#[path = "../tests/common/master.rs"]
mod master;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use std::io::Write;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let (fmu, scen, out, names) = (&args[1], &args[2], &args[3], &args[4..]);
    let (stop, step, params) = master::scenario(scen);
    let import: Fmi2Import = fmi::import::from_path(fmu).expect("load FMU");
    let vars = master::variables(&import);
    let mut inst = import
        .instantiate_cs("fmi-crate", false, false)
        .expect("instantiate");
    master::start(&mut inst, &vars, &params);
    let vrs: Vec<u32> = names.iter().map(|n| vars[n.as_str()].0).collect();
    let mut f = std::io::BufWriter::new(std::fs::File::create(out).unwrap());
    let mut vals = vec![0.0; vrs.len()];
    let n = (stop / step).round() as usize;
    for i in 0..=n {
        if i > 0 {
            inst.do_step((i - 1) as f64 * step, step, true).unwrap();
        }
        inst.get_real(&vrs, &mut vals).unwrap();
        let row: Vec<String> = vals.iter().map(|v| format!("{v:e}")).collect();
        writeln!(f, "{},{}", i as f64 * step, row.join(",")).unwrap();
    }
    inst.terminate().unwrap();
}
