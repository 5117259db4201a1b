//! The FMI 3.0 interface (Co-Simulation and Model Exchange), one layer for every unit, beside
//! [`crate::fmi2`] in the same shared library: instance lifecycle, FMI 3.0's calling-sequence
//! state machine, argument checks, logging, value references, FMU states, directional and
//! adjoint derivatives, intermediate updates, and the modelDescription. Which unit an instance
//! runs is decided by the FMU's resource file, checked against the instantiation token (the
//! FMI 2.0 GUID); this layer reaches the unit only through [`crate::fmu::Unit`].
//!
//! The variables are the table's, with the same value references as in FMI 2.0 (Real as
//! `Float64`, Integer as `Int32`, String as `String`, all scalars), plus the independent
//! variable `time` that FMI 3.0 requires, after them.
//!
//! A rejected call (wrong state, bad argument) returns `fmi3Error`, logs why if logging is on,
//! and changes nothing in the run; as FMI 3.0's state machine prescribes, the instance is then
//! Terminated: its values can be read and an FMU state set, or it can be reset. A panic never
//! crosses `extern "C"`: it is caught, logged, answered with `fmi3Fatal`, and the instance is
//! then only good for freeing.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

pub mod description;
mod exports;
mod instance;
mod logger;
mod sequence;

pub use exports::*;

use std::ffi::{c_char, c_uint, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
pub type fmi3Boolean = bool;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = bool;
pub type fmi3Status = c_uint;
pub type fmi3DependencyKind = c_uint;
pub type fmi3IntervalQualifier = c_uint;

pub const fmi3OK: fmi3Status = 0;
pub const fmi3Warning: fmi3Status = 1;
pub const fmi3Discard: fmi3Status = 2;
pub const fmi3Error: fmi3Status = 3;
pub const fmi3Fatal: fmi3Status = 4;

pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment, status: fmi3Status, category: fmi3String, message: fmi3String),
>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

/// Log categories with their descriptions, as `fmi3SetDebugLogging` accepts them (the order of
/// [`crate::fmu::logger::Category`]). As FMI 3.0 requires, nothing is logged unless the
/// importer switches logging on.
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    ("logStatusWarning", "Calls that return fmi3Warning"),
    ("logStatusError", "Calls that return fmi3Error: what was wrong"),
    ("logStatusFatal", "Calls that return fmi3Fatal"),
    ("logCalls", "Every FMI call with its arguments (only when named: logging on alone leaves it off)"),
    ("logAll", "All of the above"),
];

/// FMI 3.0's names of the table's value types.
pub const TYPE_NAMES: [&str; 3] = ["Float64", "Int32", "String"];

/// The name of the independent variable every FMI 3.0 FMU has.
pub const TIME: &str = "time";

/// What every FMU declares in `<CoSimulation>` and `<ModelExchange>` whatever its unit; the
/// unit's own capabilities are in its table.
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    /// Co-Simulation has no Event Mode: the units have no events.
    pub has_event_mode: bool,
}

pub const CAPABILITIES: Capabilities = Capabilities {
    can_handle_variable_communication_step_size: true,
    can_get_and_set_fmu_state: true,
    can_serialize_fmu_state: true,
    has_event_mode: false,
};
