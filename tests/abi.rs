//! Every exported function (common, Co-Simulation and Model Exchange) has exactly the FMI 2.0 C signature: each is assigned, at compile
//! time, to the function-pointer type that fmi-sys generates from the standard's headers.

use std::mem::{align_of, offset_of, size_of};

use fmi_sys::fmi2 as sys;
use ridefmu_runtime::fmi2 as ours;

macro_rules! same_signature {
    ($($function:ident : $ty:ident),* $(,)?) => {
        $(const _: sys::$ty = Some(ours::$function);)*
    };
}

same_signature! {
    fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    fmi2GetVersion: fmi2GetVersionTYPE,
    fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    fmi2FreeInstance: fmi2FreeInstanceTYPE,
    fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    fmi2Terminate: fmi2TerminateTYPE,
    fmi2Reset: fmi2ResetTYPE,
    fmi2GetReal: fmi2GetRealTYPE,
    fmi2GetInteger: fmi2GetIntegerTYPE,
    fmi2GetBoolean: fmi2GetBooleanTYPE,
    fmi2GetString: fmi2GetStringTYPE,
    fmi2SetReal: fmi2SetRealTYPE,
    fmi2SetInteger: fmi2SetIntegerTYPE,
    fmi2SetBoolean: fmi2SetBooleanTYPE,
    fmi2SetString: fmi2SetStringTYPE,
    fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    fmi2DoStep: fmi2DoStepTYPE,
    fmi2CancelStep: fmi2CancelStepTYPE,
    fmi2GetStatus: fmi2GetStatusTYPE,
    fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    fmi2GetStringStatus: fmi2GetStringStatusTYPE,
    fmi2EnterEventMode: fmi2EnterEventModeTYPE,
    fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
    fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
    fmi2SetTime: fmi2SetTimeTYPE,
    fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
    fmi2GetDerivatives: fmi2GetDerivativesTYPE,
    fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
    fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
    fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE,
}

/// `fmi2NewDiscreteStates` takes the event-info struct, checked like the callbacks.
const _: unsafe extern "C" fn(sys::fmi2Component, *mut ours::fmi2EventInfo) -> sys::fmi2Status = ours::fmi2NewDiscreteStates;

#[test]
fn event_info_struct_has_the_standard_layout() {
    assert_eq!(size_of::<ours::fmi2EventInfo>(), size_of::<sys::fmi2EventInfo>());
    assert_eq!(align_of::<ours::fmi2EventInfo>(), align_of::<sys::fmi2EventInfo>());
    assert_eq!(offset_of!(ours::fmi2EventInfo, nextEventTime), offset_of!(sys::fmi2EventInfo, nextEventTime));
    assert_eq!(offset_of!(ours::fmi2EventInfo, nextEventTimeDefined), offset_of!(sys::fmi2EventInfo, nextEventTimeDefined));
}

/// `fmi2Instantiate` takes the callback struct, a nominal type of each crate: its other
/// arguments are checked as above, the struct field by field.
const _: unsafe extern "C" fn(
    sys::fmi2String,
    sys::fmi2Type,
    sys::fmi2String,
    sys::fmi2String,
    *const ours::fmi2CallbackFunctions,
    sys::fmi2Boolean,
    sys::fmi2Boolean,
) -> sys::fmi2Component = ours::fmi2Instantiate;

#[allow(dead_code)]
fn callback_fields_have_the_standard_types(ours: ours::fmi2CallbackFunctions) -> sys::fmi2CallbackFunctions {
    sys::fmi2CallbackFunctions {
        logger: ours.logger,
        allocateMemory: ours.allocateMemory,
        freeMemory: ours.freeMemory,
        stepFinished: ours.stepFinished,
        componentEnvironment: ours.componentEnvironment,
    }
}

#[test]
fn callback_struct_has_the_standard_layout() {
    assert_eq!(size_of::<ours::fmi2CallbackFunctions>(), size_of::<sys::fmi2CallbackFunctions>());
    assert_eq!(align_of::<ours::fmi2CallbackFunctions>(), align_of::<sys::fmi2CallbackFunctions>());
    macro_rules! same_offset {
        ($($field:ident),*) => {
            $(assert_eq!(offset_of!(ours::fmi2CallbackFunctions, $field), offset_of!(sys::fmi2CallbackFunctions, $field));)*
        };
    }
    same_offset!(logger, allocateMemory, freeMemory, stepFinished, componentEnvironment);
}

#[test]
fn status_and_type_constants_match_the_standard() {
    assert_eq!(ours::fmi2OK, sys::fmi2Status_fmi2OK);
    assert_eq!(ours::fmi2Warning, sys::fmi2Status_fmi2Warning);
    assert_eq!(ours::fmi2Discard, sys::fmi2Status_fmi2Discard);
    assert_eq!(ours::fmi2Error, sys::fmi2Status_fmi2Error);
    assert_eq!(ours::fmi2Fatal, sys::fmi2Status_fmi2Fatal);
    assert_eq!(ours::fmi2Pending, sys::fmi2Status_fmi2Pending);
    assert_eq!(ours::fmi2ModelExchange, sys::fmi2Type_fmi2ModelExchange);
    assert_eq!(ours::fmi2CoSimulation, sys::fmi2Type_fmi2CoSimulation);
    assert_eq!(ours::fmi2DoStepStatus, sys::fmi2StatusKind_fmi2DoStepStatus);
    assert_eq!(ours::fmi2PendingStatus, sys::fmi2StatusKind_fmi2PendingStatus);
    assert_eq!(ours::fmi2LastSuccessfulTime, sys::fmi2StatusKind_fmi2LastSuccessfulTime);
    assert_eq!(ours::fmi2Terminated, sys::fmi2StatusKind_fmi2Terminated);
}
