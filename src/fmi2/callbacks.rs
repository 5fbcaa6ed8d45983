//! What the FMI 2.0 layer gives the shared instance: its function names and its logger
//! callback (`fmi2CallbackLogger`).
use super::types::*;
use crate::fmu::logger::LogSink;
use crate::fmu::names::Names;
use crate::fmu::status::Status;
use std::ffi::{CStr, CString};

/// The FMI 2.0 function names, for the messages of the shared instance logic.
pub static NAMES: Names = Names {
    instantiate: "fmi2Instantiate",
    set_debug_logging: "fmi2SetDebugLogging",
    setup_experiment: "fmi2SetupExperiment",
    enter_initialization_mode: "fmi2EnterInitializationMode",
    exit_initialization_mode: "fmi2ExitInitializationMode",
    terminate: "fmi2Terminate",
    reset: "fmi2Reset",
    get_real: "fmi2GetReal",
    get_integer: "fmi2GetInteger",
    get_boolean: "fmi2GetBoolean",
    get_string: "fmi2GetString",
    set_real: "fmi2SetReal",
    set_integer: "fmi2SetInteger",
    set_boolean: "fmi2SetBoolean",
    set_string: "fmi2SetString",
    set_input_derivatives: "fmi2SetRealInputDerivatives",
    get_output_derivatives: "fmi2GetRealOutputDerivatives",
    do_step: "fmi2DoStep",
    last_successful_time: "fmi2LastSuccessfulTime",
    set_fmu_state: "fmi2SetFMUstate",
    deserialize_fmu_state: "fmi2DeSerializeFMUstate",
    set_time: "fmi2SetTime",
    set_continuous_states: "fmi2SetContinuousStates",
    get_continuous_states: "fmi2GetContinuousStates",
    get_nominals: "fmi2GetNominalsOfContinuousStates",
    get_derivatives: "fmi2GetDerivatives",
    get_event_indicators: "fmi2GetEventIndicators",
    enter_event_mode: "fmi2EnterEventMode",
    new_discrete_states: "fmi2NewDiscreteStates",
    enter_continuous_time_mode: "fmi2EnterContinuousTimeMode",
    completed_integrator_step: "fmi2CompletedIntegratorStep",
    get_directional_derivative: "fmi2GetDirectionalDerivative",
};

/// The master's FMI 2.0 callbacks, as the instance's log sink.
pub struct Fmi2Sink(pub fmi2CallbackFunctions);

impl LogSink for Fmi2Sink {
    fn emit(&self, instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        let Some(f) = self.0.logger else {
            return;
        };
        // The message is passed as the format string with '%' escaped, so it reads right both
        // in loggers that format (printf) and in loggers that print the format as is.
        let text = message.to_string_lossy().replace('%', "%%");
        let text = CString::new(text).unwrap_or_default();
        // SAFETY: `f` is the master's logger; every pointer passed is a valid NUL-terminated
        // string that outlives the call, and the format has no conversion directives.
        unsafe {
            f(
                self.0.componentEnvironment,
                instance_name.as_ptr(),
                status,
                category.as_ptr(),
                text.as_ptr(),
            )
        }
    }
}
