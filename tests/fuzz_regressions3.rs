//! The FMI 3.0 counterpart of `fuzz_regressions.rs`: replays the kept inputs of the
//! `fmi3_calls` fuzz target (`tests/fuzz/regressions3/`: the seed corpus, and each crash or
//! hang found and fixed since) and a few thousand pseudo-random call sequences through the
//! same interpreter (`tests/common/fmi3_script.rs`): every call returns a valid status, never
//! fmi3Fatal, and the invariants of the interpreter hold. A kept input found while fuzzing one
//! model is named `<MODEL>.<name>.bin` and replays on that model.
#[path = "common/fmi3_script.rs"]
mod fmi3_script;

#[test]
fn kept_fmi3_fuzz_inputs_run_clean() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz/regressions3");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).expect("tests/fuzz/regressions3") {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "bin") {
            let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
            let only = stem
                .split_once('.')
                .and_then(|(model, _)| fmi3_script::model_index(model));
            let t0 = std::time::Instant::now();
            fmi3_script::run_on(&std::fs::read(&path).unwrap(), only);
            eprintln!("{stem}: {:.2} s", t0.elapsed().as_secs_f64());
            n += 1;
        }
    }
    assert!(n > 0, "no kept inputs in {}", dir.display());
}

#[test]
fn random_fmi3_call_sequences_run_clean() {
    // xorshift64*: deterministic, so a failure is reproducible from its index.
    let mut x: u64 = 0x2545_F491_4F6C_DD1D;
    for _case in 0..2000 {
        let len = 16 + (x % 400) as usize;
        let data: Vec<u8> = (0..len)
            .map(|_| {
                x ^= x >> 12;
                x ^= x << 25;
                x ^= x >> 27;
                (x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 56) as u8
            })
            .collect();
        fmi3_script::run(&data);
    }
}
