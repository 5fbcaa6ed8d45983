//! What the FMI 3.0 layer gives the shared instance: its function names and its logger
//! callback (`fmi3LogMessageCallback`), and the other callbacks it keeps beside an instance.
use super::types::*;
use crate::fmu::logger::LogSink;
use crate::fmu::names::Names;
use crate::fmu::status::Status;
use std::ffi::CStr;

/// The FMI 3.0 function names, for the messages of the shared instance logic.
pub static NAMES: Names = Names {
    instantiate: "fmi3Instantiate",
    set_debug_logging: "fmi3SetDebugLogging",
    setup_experiment: "fmi3EnterInitializationMode",
    enter_initialization_mode: "fmi3EnterInitializationMode",
    exit_initialization_mode: "fmi3ExitInitializationMode",
    terminate: "fmi3Terminate",
    reset: "fmi3Reset",
    get_real: "fmi3GetFloat64",
    get_integer: "fmi3GetInt32/Int64",
    get_boolean: "fmi3GetBoolean",
    get_string: "fmi3GetString",
    set_real: "fmi3SetFloat64",
    set_integer: "fmi3SetInt32/Int64",
    set_boolean: "fmi3SetBoolean",
    set_string: "fmi3SetString",
    set_input_derivatives: "input derivatives (not in FMI 3.0)",
    get_output_derivatives: "fmi3GetOutputDerivatives",
    do_step: "fmi3DoStep",
    last_successful_time: "lastSuccessfulTime",
    set_fmu_state: "fmi3SetFMUState",
    deserialize_fmu_state: "fmi3DeserializeFMUState",
    set_time: "fmi3SetTime",
    set_continuous_states: "fmi3SetContinuousStates",
    get_continuous_states: "fmi3GetContinuousStates",
    get_nominals: "fmi3GetNominalsOfContinuousStates",
    get_derivatives: "fmi3GetContinuousStateDerivatives",
    get_event_indicators: "fmi3GetEventIndicators",
    enter_event_mode: "fmi3EnterEventMode",
    new_discrete_states: "fmi3UpdateDiscreteStates",
    enter_continuous_time_mode: "fmi3EnterContinuousTimeMode",
    completed_integrator_step: "fmi3CompletedIntegratorStep",
    get_directional_derivative: "fmi3GetDirectionalDerivative",
};

/// The master's FMI 3.0 logger, as the instance's log sink.
pub struct Fmi3Sink {
    pub env: fmi3InstanceEnvironment,
    pub log: fmi3LogMessageCallback,
}

impl LogSink for Fmi3Sink {
    fn emit(&self, _instance_name: &CStr, status: Status, category: &CStr, message: &CStr) {
        let Some(f) = self.log else {
            return;
        };
        // SAFETY: `f` is the master's logger; the strings are valid and NUL-terminated for
        // the duration of the call (FMI 3.0 messages are not format strings).
        unsafe {
            f(
                self.env,
                status as fmi3Status,
                category.as_ptr(),
                message.as_ptr(),
            )
        }
    }
}
