//! The FMI 2.0 interface (Co-Simulation and Model Exchange), one layer for every unit:
//! instance lifecycle, the calling-sequence state machines, argument checks, logging, value
//! references, FMU states and derivatives, and the modelDescription. Which unit an instance
//! runs is decided by the FMU's resource file, checked against the GUID it is instantiated
//! with; this layer reaches the unit only through [`crate::fmu::Unit`].
//!
//! A rejected call (wrong state, bad argument) returns `fmi2Error`, logs why, and changes
//! nothing, so the instance stays usable. A panic never crosses `extern "C"`: it is caught,
//! logged, answered with `fmi2Fatal`, and the instance is then only good for freeing.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

pub mod description;
mod exports;
mod instance;
mod logger;
mod sequence;

pub use exports::{
    fmi2CancelStep, fmi2CompletedIntegratorStep, fmi2DeSerializeFMUstate, fmi2DoStep, fmi2EnterContinuousTimeMode, fmi2EnterEventMode,
    fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeFMUstate, fmi2FreeInstance, fmi2GetBoolean, fmi2GetBooleanStatus,
    fmi2GetContinuousStates, fmi2GetDerivatives, fmi2GetDirectionalDerivative, fmi2GetEventIndicators, fmi2GetFMUstate, fmi2GetInteger,
    fmi2GetIntegerStatus, fmi2GetNominalsOfContinuousStates, fmi2GetReal, fmi2GetRealOutputDerivatives, fmi2GetRealStatus, fmi2GetStatus,
    fmi2GetString, fmi2GetStringStatus, fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate, fmi2NewDiscreteStates, fmi2Reset,
    fmi2SerializeFMUstate, fmi2SerializedFMUstateSize, fmi2SetBoolean, fmi2SetContinuousStates, fmi2SetDebugLogging, fmi2SetFMUstate,
    fmi2SetInteger, fmi2SetReal, fmi2SetRealInputDerivatives, fmi2SetString, fmi2SetTime, fmi2SetupExperiment, fmi2Terminate,
};

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_uint;
pub type fmi2Type = c_uint;
pub type fmi2StatusKind = c_uint;

pub const fmi2True: fmi2Boolean = 1;
pub const fmi2False: fmi2Boolean = 0;

pub const fmi2OK: fmi2Status = 0;
pub const fmi2Warning: fmi2Status = 1;
pub const fmi2Discard: fmi2Status = 2;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;
pub const fmi2Pending: fmi2Status = 5;

pub const fmi2ModelExchange: fmi2Type = 0;
pub const fmi2CoSimulation: fmi2Type = 1;

pub const fmi2DoStepStatus: fmi2StatusKind = 0;
pub const fmi2PendingStatus: fmi2StatusKind = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        componentEnvironment: fmi2ComponentEnvironment,
        instanceName: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
pub type fmi2CallbackAllocateMemory = Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
pub type fmi2StepFinished = Option<unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status)>;

#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct fmi2CallbackFunctions {
    pub logger: fmi2CallbackLogger,
    pub allocateMemory: fmi2CallbackAllocateMemory,
    pub freeMemory: fmi2CallbackFreeMemory,
    pub stepFinished: fmi2StepFinished,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

#[repr(C)]
#[derive(Clone, Copy, Debug, Default)]
pub struct fmi2EventInfo {
    pub newDiscreteStatesNeeded: fmi2Boolean,
    pub terminateSimulation: fmi2Boolean,
    pub nominalsOfContinuousStatesChanged: fmi2Boolean,
    pub valuesOfContinuousStatesChanged: fmi2Boolean,
    pub nextEventTimeDefined: fmi2Boolean,
    pub nextEventTime: fmi2Real,
}

/// What every FMU declares in `<CoSimulation>` and `<ModelExchange>` whatever its unit; the
/// unit's own capabilities are in its table.
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub model_exchange: bool,
}

pub const CAPABILITIES: Capabilities = Capabilities {
    can_handle_variable_communication_step_size: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    model_exchange: true,
};

/// Log categories with their descriptions, as `fmi2SetDebugLogging` accepts them. Error and
/// fatal messages are always passed to the logger: they explain a failed call.
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    ("logStatusWarning", "Calls that return fmi2Warning"),
    ("logStatusError", "Calls that return fmi2Error: what was wrong (always logged)"),
    ("logStatusFatal", "Calls that return fmi2Fatal (always logged)"),
    ("logCalls", "Every FMI call with its arguments (only when named: logging on alone leaves it off)"),
    ("logAll", "All of the above"),
];
