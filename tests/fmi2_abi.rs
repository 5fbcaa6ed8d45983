//! Compile-time check of the hand-written FMI 2.0 C types and of all 44 exported functions
//! against `fmi-sys`'s bindgen output of the official headers. A mismatch fails to compile.
use fmi_sys::fmi2 as sys;
use gearfmu::fmi2::exports::*;
use gearfmu::fmi2::exports_me::*;
use gearfmu::fmi2::types as t;

/// Each exported function coerces to the header's function-pointer typedef.
#[allow(dead_code)]
const SIGNATURES: () = {
    let _: sys::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: sys::fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: sys::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    // The callback struct is our own #[repr(C)] type (its layout is checked below), so the
    // pointer parameter is spelled with it; every other parameter uses the header's types.
    let _: unsafe extern "C" fn(
        sys::fmi2String,
        sys::fmi2Type,
        sys::fmi2String,
        sys::fmi2String,
        *const t::fmi2CallbackFunctions,
        sys::fmi2Boolean,
        sys::fmi2Boolean,
    ) -> sys::fmi2Component = fmi2Instantiate;
    let _: sys::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: sys::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: sys::fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: sys::fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: sys::fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: sys::fmi2ResetTYPE = Some(fmi2Reset);
    let _: sys::fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: sys::fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: sys::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: sys::fmi2GetStringTYPE = Some(fmi2GetString);
    let _: sys::fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: sys::fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: sys::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: sys::fmi2SetStringTYPE = Some(fmi2SetString);
    let _: sys::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: sys::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: sys::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: sys::fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: sys::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: sys::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: sys::fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: sys::fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: sys::fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: sys::fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: sys::fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: sys::fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: sys::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: sys::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: sys::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: sys::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
    // Model Exchange; the event-info struct is our own #[repr(C)] type (layout checked below).
    let _: sys::fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);
    let _: unsafe extern "C" fn(sys::fmi2Component, *mut t::fmi2EventInfo) -> sys::fmi2Status =
        fmi2NewDiscreteStates;
    let _: sys::fmi2EnterContinuousTimeModeTYPE = Some(fmi2EnterContinuousTimeMode);
    let _: sys::fmi2CompletedIntegratorStepTYPE = Some(fmi2CompletedIntegratorStep);
    let _: sys::fmi2SetTimeTYPE = Some(fmi2SetTime);
    let _: sys::fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);
    let _: sys::fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);
    let _: sys::fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);
    let _: sys::fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);
    let _: sys::fmi2GetNominalsOfContinuousStatesTYPE = Some(fmi2GetNominalsOfContinuousStates);
};

/// Identity functions compile only if our alias and the header's are the same type.
#[allow(dead_code, clippy::type_complexity)]
const ALIASES: () = {
    const fn same<T>(x: T) -> T {
        x
    }
    let _: fn(t::fmi2Component) -> sys::fmi2Component = same;
    let _: fn(t::fmi2ComponentEnvironment) -> sys::fmi2ComponentEnvironment = same;
    let _: fn(t::fmi2FMUstate) -> sys::fmi2FMUstate = same;
    let _: fn(t::fmi2ValueReference) -> sys::fmi2ValueReference = same;
    let _: fn(t::fmi2Real) -> sys::fmi2Real = same;
    let _: fn(t::fmi2Integer) -> sys::fmi2Integer = same;
    let _: fn(t::fmi2Boolean) -> sys::fmi2Boolean = same;
    let _: fn(t::fmi2Char) -> sys::fmi2Char = same;
    let _: fn(t::fmi2String) -> sys::fmi2String = same;
    let _: fn(t::fmi2Byte) -> sys::fmi2Byte = same;
    let _: fn(t::fmi2Status) -> sys::fmi2Status = same;
    let _: fn(t::fmi2Type) -> sys::fmi2Type = same;
    let _: fn(t::fmi2StatusKind) -> sys::fmi2StatusKind = same;
    let _: fn(t::fmi2CallbackLogger) -> sys::fmi2CallbackLogger = same;
    let _: fn(t::fmi2CallbackAllocateMemory) -> sys::fmi2CallbackAllocateMemory = same;
    let _: fn(t::fmi2CallbackFreeMemory) -> sys::fmi2CallbackFreeMemory = same;
    let _: fn(t::fmi2StepFinished) -> sys::fmi2StepFinished = same;
};

#[test]
fn enum_values_and_callback_struct_layout_match_the_headers() {
    assert_eq!(t::fmi2OK, sys::fmi2Status_fmi2OK);
    assert_eq!(t::fmi2Warning, sys::fmi2Status_fmi2Warning);
    assert_eq!(t::fmi2Discard, sys::fmi2Status_fmi2Discard);
    assert_eq!(t::fmi2Error, sys::fmi2Status_fmi2Error);
    assert_eq!(t::fmi2Fatal, sys::fmi2Status_fmi2Fatal);
    assert_eq!(t::fmi2Pending, sys::fmi2Status_fmi2Pending);
    assert_eq!(t::fmi2ModelExchange, sys::fmi2Type_fmi2ModelExchange);
    assert_eq!(t::fmi2CoSimulation, sys::fmi2Type_fmi2CoSimulation);
    assert_eq!(t::fmi2DoStepStatus, sys::fmi2StatusKind_fmi2DoStepStatus);
    assert_eq!(t::fmi2PendingStatus, sys::fmi2StatusKind_fmi2PendingStatus);
    assert_eq!(
        t::fmi2LastSuccessfulTime,
        sys::fmi2StatusKind_fmi2LastSuccessfulTime
    );
    assert_eq!(t::fmi2Terminated, sys::fmi2StatusKind_fmi2Terminated);
    assert_eq!(
        std::mem::size_of::<t::fmi2CallbackFunctions>(),
        std::mem::size_of::<sys::fmi2CallbackFunctions>()
    );
    assert_eq!(
        std::mem::align_of::<t::fmi2CallbackFunctions>(),
        std::mem::align_of::<sys::fmi2CallbackFunctions>()
    );
    let ours = std::mem::offset_of!(t::fmi2CallbackFunctions, componentEnvironment);
    assert_eq!(
        ours,
        std::mem::offset_of!(sys::fmi2CallbackFunctions, componentEnvironment)
    );
    assert_eq!(
        std::mem::offset_of!(t::fmi2CallbackFunctions, stepFinished),
        std::mem::offset_of!(sys::fmi2CallbackFunctions, stepFinished)
    );
    assert_eq!(
        std::mem::size_of::<t::fmi2EventInfo>(),
        std::mem::size_of::<sys::fmi2EventInfo>()
    );
    assert_eq!(
        std::mem::offset_of!(t::fmi2EventInfo, nextEventTime),
        std::mem::offset_of!(sys::fmi2EventInfo, nextEventTime)
    );
    assert_eq!(
        std::mem::offset_of!(t::fmi2EventInfo, valuesOfContinuousStatesChanged),
        std::mem::offset_of!(sys::fmi2EventInfo, valuesOfContinuousStatesChanged)
    );
}

#[test]
fn the_shared_library_exports_exactly_the_44_functions() {
    let lib = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/release/libgearfmu.so");
    if !lib.exists() {
        panic!("build the release library first (scripts/build-fmus)");
    }
    let out = std::process::Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&lib)
        .output()
        .expect("nm");
    let text = String::from_utf8_lossy(&out.stdout);
    let mut syms: Vec<&str> = text
        .split_whitespace()
        .filter(|s| s.starts_with("fmi2"))
        .collect();
    syms.sort();
    syms.dedup();
    assert_eq!(syms.len(), 44, "{syms:?}");
}
