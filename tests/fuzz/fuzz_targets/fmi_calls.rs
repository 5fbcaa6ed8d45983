//! Fuzz target: the input is a sequence of FMI calls with arguments on every model of the
//! registry, including serialize/corrupt/deserialize of FMU states, each instance drawn as a
//! Co-Simulation or a Model Exchange one (then its calls are drawn among the Model Exchange
//! functions: time, states, event mode, the event iteration, derivatives, indicators,
//! directional derivatives) (tests/common/fmi_script.rs).
#![no_main]
use libfuzzer_sys::fuzz_target;

#[path = "../../common/fmi_script.rs"]
mod fmi_script;

fuzz_target!(|data: &[u8]| fmi_script::run(data));
