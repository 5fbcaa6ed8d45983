//! Fuzz target: the input is a sequence of FMI 3.0 calls with arguments on every model of the
//! registry (tests/common/fmi3_script.rs): Co-Simulation instances with and without event
//! mode, early return and the intermediate-update callback, Model Exchange instances, scalar
//! and array variables with right and wrong nValues, FMU states serialized, corrupted and
//! deserialized, and the functions for what the FMU lacks.
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../../common/fmi3_script.rs"]
mod fmi3_script;

fuzz_target!(|data: &[u8]| fmi3_script::run(data));
