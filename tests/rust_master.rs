//! Loads dist/GearStage.fmu with the `fmi` crate (a Rust master) and checks that it gives
//! the same numbers as fmpy on the same scenario (issue 2, point 7).
mod common;
use common::master;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use std::path::PathBuf;
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

const OUTPUTS: [&str; 6] = [
    "mesh.delta",
    "mesh.force",
    "flange_a.w",
    "flange_b.phi",
    "mesh.k",
    "energy.stored",
];

fn run_rust_master(fmu: &PathBuf, name: &str) -> Vec<Vec<f64>> {
    let import: Fmi2Import = fmi::import::from_path(fmu).expect("load FMU");
    let vars = master::variables(&import);
    let path = root().join(format!("tests/scenarios/{name}.txt"));
    let (stop, step, params) = master::scenario(path.to_str().unwrap());
    let mut inst = import
        .instantiate_cs("rust-master", false, false)
        .expect("instantiate");
    master::start(&mut inst, &vars, &params);
    let vrs: Vec<u32> = OUTPUTS.iter().map(|n| vars[*n].0).collect();
    let n = (stop / step).round() as usize;
    let mut rows = Vec::with_capacity(n + 1);
    let mut out = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut out).unwrap();
    rows.push(out.clone());
    let mut t = 0.0;
    for i in 0..n {
        inst.do_step(t, step, true).unwrap();
        t = (i + 1) as f64 * step;
        inst.get_real(&vrs, &mut out).unwrap();
        rows.push(out.clone());
    }
    inst.terminate().unwrap();
    rows
}

#[test]
fn rust_master_matches_fmpy() {
    let fmu = root().join("dist/GearStage.fmu");
    assert!(fmu.exists(), "run scripts/build-fmus first");
    let rust = run_rust_master(&fmu, "seed003_rated");
    let py = root().join(".venv/bin/python");
    assert!(py.exists(), "run scripts/setup first");
    let csv = tempfile::NamedTempFile::new().unwrap();
    let status = Command::new(py)
        .current_dir(root().join("tests/python"))
        .arg("run_scenario.py")
        .arg("seed003_rated")
        .arg(csv.path())
        .args(OUTPUTS)
        .status()
        .unwrap();
    assert!(status.success());
    let text = std::fs::read_to_string(csv.path()).unwrap();
    let fmpy: Vec<Vec<f64>> = text
        .lines()
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(
        fmpy.len(),
        rust.len(),
        "same number of communication points"
    );
    let mut worst: f64 = 0.0;
    for (j, name) in OUTPUTS.iter().enumerate() {
        let scale = rust.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
        let err = rust
            .iter()
            .zip(&fmpy)
            .map(|(a, b)| (a[j] - b[j]).abs())
            .fold(0.0, f64::max)
            / scale;
        println!("{name}: max rel difference {err:e}");
        worst = worst.max(err);
    }
    assert!(worst <= 1e-12, "rust master and fmpy differ by {worst}");
    // The run did real work: the force oscillates around the rated tooth force.
    let f: Vec<f64> = rust.iter().map(|r| r[1]).collect();
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    assert!(
        (mean - 79.028_661_397_354_92 / 0.032_889_241_727_506_8).abs() < 0.05 * mean,
        "{mean}"
    );
}

#[test]
fn every_packaged_fmu_loads_and_runs_in_the_fmi_crate() {
    let dist = root().join("dist");
    let mut n = 0;
    for entry in std::fs::read_dir(&dist).expect("dist/ exists: run scripts/build-fmus") {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "fmu") {
            continue;
        }
        n += 1;
        let import: Fmi2Import = fmi::import::from_path(&path).expect("load FMU");
        let vars = master::variables(&import);
        let outputs: Vec<u32> = import
            .model_description()
            .get_model_variables()
            .filter(|v| {
                format!("{:?}", v.causality) == "Output"
                    && format!("{:?}", v.elem).starts_with("Real")
            })
            .map(|v| v.value_reference)
            .collect();
        assert!(!outputs.is_empty(), "{path:?} has Real outputs");
        let mut inst = import
            .instantiate_cs("every", false, false)
            .expect("instantiate");
        master::start(&mut inst, &vars, &[]);
        let mut vals = vec![0.0; outputs.len()];
        for i in 0..100 {
            inst.do_step(i as f64 * 1e-4, 1e-4, true).unwrap();
        }
        inst.get_real(&outputs, &mut vals).unwrap();
        assert!(vals.iter().all(|v| v.is_finite()), "{path:?}: {vals:?}");
        inst.terminate().unwrap();
    }
    assert!(n >= 1, "no FMU in dist/");
}
