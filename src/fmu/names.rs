//! The names of the functions of one FMI standard, as the shared instance logic writes them
//! into its messages (each FMI layer hands its table to the instance it creates).

/// The function names of one standard (a function the standard lacks names what stands in).
#[derive(Debug)]
pub struct Names {
    pub instantiate: &'static str,
    pub set_debug_logging: &'static str,
    /// Where the start time, stop time and tolerance are given.
    pub setup_experiment: &'static str,
    pub enter_initialization_mode: &'static str,
    pub exit_initialization_mode: &'static str,
    pub terminate: &'static str,
    pub reset: &'static str,
    pub get_real: &'static str,
    pub get_integer: &'static str,
    pub get_boolean: &'static str,
    pub get_string: &'static str,
    pub set_real: &'static str,
    pub set_integer: &'static str,
    pub set_boolean: &'static str,
    pub set_string: &'static str,
    pub set_input_derivatives: &'static str,
    pub get_output_derivatives: &'static str,
    pub do_step: &'static str,
    /// How the time of a step that ended early is reported.
    pub last_successful_time: &'static str,
    pub set_fmu_state: &'static str,
    pub deserialize_fmu_state: &'static str,
    pub set_time: &'static str,
    pub set_continuous_states: &'static str,
    pub get_continuous_states: &'static str,
    pub get_nominals: &'static str,
    pub get_derivatives: &'static str,
    pub get_event_indicators: &'static str,
    pub enter_event_mode: &'static str,
    pub new_discrete_states: &'static str,
    pub enter_continuous_time_mode: &'static str,
    pub completed_integrator_step: &'static str,
    pub get_directional_derivative: &'static str,
}
