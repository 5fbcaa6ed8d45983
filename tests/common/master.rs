//! Shared by the Rust-master test and the benchmark driver: scenario files and starting an
//! instance of a packaged FMU through the `fmi` crate.
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::traits::FmiImport;
use std::collections::HashMap;

/// A scenario file `name = value` per line: `(stop_time, step, start values)`.
pub fn scenario(path: &str) -> (f64, f64, Vec<(String, f64)>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let mut kv: Vec<(String, f64)> = text
        .lines()
        .map(|l| l.split('#').next().unwrap().trim())
        .filter(|l| !l.is_empty())
        .map(|l| {
            let (k, v) = l.split_once('=').unwrap();
            (k.trim().to_string(), v.trim().parse().unwrap())
        })
        .collect();
    let mut take = |k: &str| {
        let i = kv.iter().position(|(n, _)| n == k).unwrap();
        kv.remove(i).1
    };
    let (stop, step) = (take("stop_time"), take("step"));
    (stop, step, kv)
}

/// Value reference and element kind (`Real`, `Integer`, ...) by variable name.
pub fn variables(import: &Fmi2Import) -> HashMap<String, (u32, String)> {
    import
        .model_description()
        .get_model_variables()
        .map(|v| (v.name.clone(), (v.value_reference, format!("{:?}", v.elem))))
        .collect()
}

/// setupExperiment, initialization mode with the start values, exit.
pub fn start(
    inst: &mut InstanceCS,
    vars: &HashMap<String, (u32, String)>,
    params: &[(String, f64)],
) {
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (k, v) in params {
        let (vr, kind) = &vars[k];
        if kind.starts_with("Boolean") {
            inst.set_boolean(&[*vr], &[(*v != 0.0) as i32]).unwrap();
        } else if kind.starts_with("Integer") || kind.starts_with("Enumeration") {
            inst.set_integer(&[*vr], &[*v as i32]).unwrap();
        } else {
            inst.set_real(&[*vr], &[*v]).unwrap();
        }
    }
    inst.exit_initialization_mode().unwrap();
}
