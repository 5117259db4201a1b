//! The exported `fmi3*` entry points, every function of the FMI 3.0 headers. Each turns its C
//! arguments into checked Rust values and hands them to [`Instance`]; none of them knows which
//! unit it runs. Functions of capabilities these FMUs do not have (clocks, configuration,
//! Scheduled Execution, per-element dependencies, variable types the units never use) answer
//! as the standard requires: `fmi3Error` for any value reference or in any state, with the
//! reason logged.
//!
//! # Safety
//!
//! Every function here relies on the FMI 3.0 contract for its pointer arguments, as the
//! standard states it for the importer: an instance is NULL or a live pointer returned by an
//! instantiate function of this library; an array argument of length `n > 0` points to `n`
//! valid elements for the duration of the call (writable where the function writes them); a
//! string is NUL-terminated; an FMU state is NULL or one this instance returned; callbacks
//! stay callable for the lifetime of the instance. [`crate::ffi`] and [`Instance::of`] are the only
//! places that turn such pointers into references; everything past them is safe code. NULL
//! arrays of non-zero length, NULL strings and FMU states this instance did not make are
//! detected and refused.

// The contract above is every function's: one `# Safety` section for the module.
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::instance::{Instance, Kind, Refusal};
use super::sequence::{
    ANY_LIVE, Allowed, CLOCK_TIMING, CLOCKS, CONFIGURABLE, CONFIGURING, CONTINUOUS, ENTER_EVENT, ENTER_STEP, EVENT, FREEABLE, GETTABLE,
    INITIALIZING, INSTANTIATED, ME_EVENT, MODEL_GETTABLE, OUTPUT_DERIVATIVES, PARTIALS, SCHEDULED, SETTABLE, SIZES, STEPPING, State,
    TERMINABLE, UPDATED,
};
use super::*;
use crate::ffi::{In, Out, text, texts};
use ridefmu_core::error::Result;

/// The body of a function of a capability these FMUs do not have.
fn refuse(why: &str) -> Result<()> {
    Err(why.into())
}

// ---- Common functions -------------------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3SetDebugLogging",
        ANY_LIVE,
        move || format!("loggingOn={loggingOn}, nCategories={nCategories}"),
        |i| {
            let names = texts(categories, nCategories, "categories")?;
            let names: Vec<Option<&str>> = names.iter().map(|s| s.as_deref()).collect();
            i.set_debug_logging(loggingOn, &names)
        },
    )
}

/// Creates an instance, or logs why not and returns NULL.
fn instantiate<'a>(
    function: &str,
    (name, token, resource_path): (fmi3String, fmi3String, fmi3String),
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    kind: impl FnOnce() -> Result<Kind<'a>>,
) -> fmi3Instance {
    let created = catch_unwind(AssertUnwindSafe(|| {
        let (name, token, path) = (text(name), text(token), text(resource_path));
        let created = kind().map_err(|e| Refusal::new(format!("{function}: {e}"), environment, log_message)).and_then(|kind| {
            Instance::instantiate(
                function,
                (name.as_deref(), token.as_deref(), path.as_deref()),
                logging_on,
                environment,
                log_message,
                kind,
            )
        });
        created.inspect_err(Refusal::report).ok()
    }));
    match created {
        Ok(Some(instance)) => Box::into_raw(instance).cast(),
        _ => std::ptr::null_mut(),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let strings = (instanceName, instantiationToken, resourcePath);
    instantiate("fmi3InstantiateModelExchange", strings, loggingOn, instanceEnvironment, logMessage, || Ok(Kind::ModelExchange))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    // This FMU never returns early, so earlyReturnAllowed changes nothing.
    let strings = (instanceName, instantiationToken, resourcePath);
    instantiate("fmi3InstantiateCoSimulation", strings, loggingOn, instanceEnvironment, logMessage, || {
        let required = In(requiredIntermediateVariables).slice(nRequiredIntermediateVariables, "requiredIntermediateVariables")?;
        Ok(Kind::CoSimulation { event_mode_used: eventModeUsed, required, intermediate_update: intermediateUpdate })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        let name = text(instanceName).unwrap_or_default();
        let refusal = Refusal::new(
            format!(
                "fmi3InstantiateScheduledExecution: {name}: this FMU has no Scheduled Execution interface (no <ScheduledExecution> in its modelDescription)"
            ),
            instanceEnvironment,
            logMessage,
        );
        refusal.report();
    });
    std::ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    // A NULL instance is a no-op by the standard.
    if c.is_null() {
        return;
    }
    // Refused, and the instance kept, while its own fmi3DoStep waits for the importer's
    // intermediate-update callback to return.
    if Instance::with(c, "fmi3FreeInstance", FREEABLE, String::new, |_| Ok(())) == fmi3OK {
        // SAFETY: the module's contract: `c` came from `Box::into_raw` in an instantiate
        // function and is not used after this call.
        drop(unsafe { Box::from_raw(c.cast::<Instance>()) });
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    let arguments = move || {
        format!(
            "toleranceDefined={toleranceDefined}, tolerance={tolerance}, startTime={startTime}, stopTimeDefined={stopTimeDefined}, stopTime={stopTime}"
        )
    };
    Instance::with(instance, "fmi3EnterInitializationMode", INSTANTIATED, arguments, |i| {
        i.enter_initialization_mode(toleranceDefined.then_some(tolerance), startTime, stopTimeDefined.then_some(stopTime))
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3ExitInitializationMode", INITIALIZING, String::new, Instance::exit_initialization_mode)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3EnterEventMode", ENTER_EVENT, String::new, |i| i.enter(State::EventMode))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3Terminate", TERMINABLE, String::new, |i| i.enter(State::Terminated))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3Reset", ANY_LIVE, String::new, Instance::reset)
}

// ---- Getting and setting variable values ------------------------------------------------

/// A get or set of scalars: the call logged with its sizes, which must agree.
fn scalars(
    c: fmi3Instance,
    function: &str,
    allowed: Allowed,
    n_value_references: usize,
    n_values: usize,
    body: impl FnOnce(&mut Instance) -> Result<()>,
) -> fmi3Status {
    Instance::with(
        c,
        function,
        allowed,
        move || format!("nValueReferences={n_value_references}, nValues={n_values}"),
        |i| {
            Instance::scalars(n_value_references, n_values)?;
            body(i)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let fast = move |i: &mut Instance| {
        nValues == nValueReferences
            && In(valueReferences)
                .array(nValueReferences)
                .zip(Out(values).array(nValues))
                .is_some_and(|(vrs, values)| i.get_outputs(vrs, values))
    };
    Instance::with_fast(instance, "fmi3GetFloat64", GETTABLE, fast, || {
        get_float64(instance, valueReferences, nValueReferences, values, nValues)
    })
}

#[inline(never)]
extern "C" fn get_float64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3GetFloat64", GETTABLE, nValueReferences, nValues, |i| {
        i.get_float64(In(valueReferences).slice(nValueReferences, "valueReferences")?, Out(values).slice(nValues, "values")?)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let fast = move |i: &mut Instance| {
        nValues == nValueReferences
            && In(valueReferences)
                .array(nValueReferences)
                .zip(In(values).array(nValues))
                .is_some_and(|(vrs, values)| i.set_inputs(vrs, values))
    };
    Instance::with_fast(instance, "fmi3SetFloat64", SETTABLE, fast, || {
        set_float64(instance, valueReferences, nValueReferences, values, nValues)
    })
}

#[inline(never)]
extern "C" fn set_float64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3SetFloat64", SETTABLE, nValueReferences, nValues, |i| {
        i.set_float64(In(valueReferences).slice(nValueReferences, "valueReferences")?, In(values).slice(nValues, "values")?)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3GetInt32", GETTABLE, nValueReferences, nValues, |i| {
        i.get_int32(In(valueReferences).slice(nValueReferences, "valueReferences")?, Out(values).slice(nValues, "values")?)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3SetInt32", SETTABLE, nValueReferences, nValues, |i| {
        i.set_int32(In(valueReferences).slice(nValueReferences, "valueReferences")?, In(values).slice(nValues, "values")?)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3GetString", GETTABLE, nValueReferences, nValues, |i| {
        let out = Out(values).slice(nValues, "values")?;
        i.get_string(In(valueReferences).slice(nValueReferences, "valueReferences")?, out)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3SetString", SETTABLE, nValueReferences, nValues, |i| {
        let vrs = In(valueReferences).slice(nValueReferences, "valueReferences")?;
        let values = texts(values, nValues, "values")?;
        let values: Vec<Option<&str>> = values.iter().map(|s| s.as_deref()).collect();
        i.set_string(vrs, &values)
    })
}

/// Getters and setters of the variable types no unit has: the arrays are checked, and any
/// value reference is refused.
macro_rules! absent_type {
    ($($get:ident, $set:ident, $ty:ty, $name:literal;)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut $ty, nValues: usize) -> fmi3Status {
            scalars(instance, stringify!($get), GETTABLE, nValueReferences, nValues, |i| {
                Out(values).slice(nValues, "values")?;
                i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, $name)
            })
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const $ty, nValues: usize) -> fmi3Status {
            scalars(instance, stringify!($set), SETTABLE, nValueReferences, nValues, |i| {
                In(values).slice(nValues, "values")?;
                i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, $name)
            })
        }
    )*};
}

absent_type! {
    fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, "Float32";
    fmi3GetInt8, fmi3SetInt8, fmi3Int8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, "UInt8";
    fmi3GetInt16, fmi3SetInt16, fmi3Int16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, "UInt16";
    fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, "UInt32";
    fmi3GetInt64, fmi3SetInt64, fmi3Int64, "Int64";
    fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, "UInt64";
    fmi3GetBoolean, fmi3SetBoolean, fmi3Boolean, "Boolean";
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3GetBinary", GETTABLE, nValueReferences, nValues, |i| {
        Out(valueSizes).slice(nValues, "valueSizes")?;
        Out(values).slice(nValues, "values")?;
        i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, "Binary")
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3SetBinary", SETTABLE, nValueReferences, nValues, |i| {
        In(valueSizes).slice(nValues, "valueSizes")?;
        In(values).slice(nValues, "values")?;
        i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, "Binary")
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetClock",
        CLOCKS,
        move || format!("nValueReferences={nValueReferences}"),
        |i| {
            Out(values).slice(nValueReferences, "values")?;
            i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, "Clock")
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3SetClock",
        CLOCKS,
        move || format!("nValueReferences={nValueReferences}"),
        |i| {
            In(values).slice(nValueReferences, "values")?;
            i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, "Clock")
        },
    )
}

// ---- Variable dependencies --------------------------------------------------------------

const NO_PER_ELEMENT: &str = "this FMU provides no per-element dependencies (providesPerElementDependencies = false): its variables are scalars, and their dependencies are in the modelDescription's ModelStructure";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetNumberOfVariableDependencies",
        ANY_LIVE,
        move || format!("valueReference={valueReference}"),
        |_| {
            Out(nDependencies).get("nDependencies")?;
            refuse(NO_PER_ELEMENT)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    _elementIndicesOfDependent: *mut usize,
    _independents: *mut fmi3ValueReference,
    _elementIndicesOfIndependents: *mut usize,
    _dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetVariableDependencies",
        ANY_LIVE,
        move || format!("dependent={dependent}, nDependencies={nDependencies}"),
        |_| refuse(NO_PER_ELEMENT),
    )
}

// ---- FMU state --------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    Instance::with(instance, "fmi3GetFMUState", ANY_LIVE, String::new, |i| i.get_state(Out(FMUState).get("FMUState")?))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status {
    Instance::with(instance, "fmi3SetFMUState", ANY_LIVE, String::new, |i| i.set_state(FMUState))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status {
    Instance::with(instance, "fmi3FreeFMUState", ANY_LIVE, String::new, |i| i.free_state(Out(FMUState).get("FMUState")?))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status {
    Instance::with(instance, "fmi3SerializedFMUStateSize", ANY_LIVE, String::new, |i| {
        let size = Out(size).get("size")?;
        *size = i.serialize_state(FMUState)?.len();
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3SerializeFMUState",
        ANY_LIVE,
        move || format!("size={size}"),
        |i| i.serialize_state_into(FMUState, Out(serializedState), size, "fmi3SerializedFMUStateSize"),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3DeserializeFMUState",
        ANY_LIVE,
        move || format!("size={size}"),
        |i| {
            let bytes = In(serializedState).slice(size, "serializedState")?;
            i.deserialize_state(bytes, Out(FMUState).get("FMUState")?)
        },
    )
}

// ---- Partial derivatives ----------------------------------------------------------------

/// The arrays of a directional (`adjoint = false`) or adjoint derivative call, checked: the seed
/// has one value per known (per unknown for adjoints), the sensitivity one per unknown (known).
fn partials(
    instance: fmi3Instance,
    function: &str,
    adjoint: bool,
    (unknowns, n_unknowns, knowns, n_knowns): (*const fmi3ValueReference, usize, *const fmi3ValueReference, usize),
    (seed, n_seed, sensitivity, n_sensitivity): (*const fmi3Float64, usize, *mut fmi3Float64, usize),
) -> fmi3Status {
    let arguments = move || format!("nUnknowns={n_unknowns}, nKnowns={n_knowns}, nSeed={n_seed}, nSensitivity={n_sensitivity}");
    Instance::with(instance, function, PARTIALS, arguments, |i| {
        let (seeds, sensitivities) = if adjoint { (n_unknowns, n_knowns) } else { (n_knowns, n_unknowns) };
        if n_seed != seeds || n_sensitivity != sensitivities {
            return Err(format!(
                "nSeed = {n_seed} and nSensitivity = {n_sensitivity}, but for scalar variables they are {seeds} and {sensitivities} (the numbers of {})",
                if adjoint { "unknowns and knowns" } else { "knowns and unknowns" }
            )
            .into());
        }
        let unknowns = In(unknowns).slice(n_unknowns, "unknowns")?;
        let knowns = In(knowns).slice(n_knowns, "knowns")?;
        let seed = In(seed).slice(n_seed, "seed")?;
        let sensitivity = Out(sensitivity).slice(n_sensitivity, "sensitivity")?;
        if adjoint {
            i.adjoint_derivative(unknowns, knowns, seed, sensitivity)
        } else {
            i.directional_derivative(unknowns, knowns, seed, sensitivity)
        }
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    partials(
        instance,
        "fmi3GetDirectionalDerivative",
        false,
        (unknowns, nUnknowns, knowns, nKnowns),
        (seed, nSeed, sensitivity, nSensitivity),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    partials(instance, "fmi3GetAdjointDerivative", true, (unknowns, nUnknowns, knowns, nKnowns), (seed, nSeed, sensitivity, nSensitivity))
}

// ---- Configuration, clocks and discrete states ------------------------------------------

const NO_STRUCTURAL: &str = "this FMU has no structural parameters: there is no Configuration Mode to enter";

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3EnterConfigurationMode", CONFIGURABLE, String::new, |_| refuse(NO_STRUCTURAL))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3ExitConfigurationMode", CONFIGURING, String::new, |_| refuse(NO_STRUCTURAL))
}

/// Getters of clock timing: the arrays are checked, and any value reference is refused.
macro_rules! clock_timing {
    ($($function:ident($($array:ident: *mut $ty:ty),*);)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $function(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, $($array: *mut $ty),*) -> fmi3Status {
            Instance::with(instance, stringify!($function), CLOCK_TIMING, move || format!("nValueReferences={nValueReferences}"), |i| {
                $(Out($array).slice(nValueReferences, stringify!($array))?;)*
                i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, "Clock")
            })
        }
    )*};
}

clock_timing! {
    fmi3GetIntervalDecimal(intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetIntervalFraction(counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64, qualifiers: *mut fmi3IntervalQualifier);
    fmi3GetShiftDecimal(shifts: *mut fmi3Float64);
    fmi3GetShiftFraction(counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64);
}

/// Setters of clock timing: the arrays are checked, and any value reference is refused.
macro_rules! set_clock_timing {
    ($($function:ident($($array:ident: *const $ty:ty),*);)*) => {$(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $function(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, $($array: *const $ty),*) -> fmi3Status {
            Instance::with(instance, stringify!($function), CLOCK_TIMING, move || format!("nValueReferences={nValueReferences}"), |i| {
                $(In($array).slice(nValueReferences, stringify!($array))?;)*
                i.none_of(In(valueReferences).slice(nValueReferences, "valueReferences")?, "Clock")
            })
        }
    )*};
}

set_clock_timing! {
    fmi3SetIntervalDecimal(intervals: *const fmi3Float64);
    fmi3SetIntervalFraction(counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
    fmi3SetShiftDecimal(shifts: *const fmi3Float64);
    fmi3SetShiftFraction(counters: *const fmi3UInt64, resolutions: *const fmi3UInt64);
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    // providesEvaluateDiscreteStates = false: the standard has the call ignored.
    Instance::with(instance, "fmi3EvaluateDiscreteStates", EVENT, String::new, |_| Ok(()))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    Instance::with(instance, "fmi3UpdateDiscreteStates", EVENT, String::new, |_| {
        let flags = [
            Out(discreteStatesNeedUpdate).get("discreteStatesNeedUpdate")?,
            Out(terminateSimulation).get("terminateSimulation")?,
            Out(nominalsOfContinuousStatesChanged).get("nominalsOfContinuousStatesChanged")?,
            Out(valuesOfContinuousStatesChanged).get("valuesOfContinuousStatesChanged")?,
            Out(nextEventTimeDefined).get("nextEventTimeDefined")?,
        ];
        let next = Out(nextEventTime).get("nextEventTime")?;
        // A purely continuous model: no discrete states, no events, nothing to iterate.
        for flag in flags {
            *flag = false;
        }
        *next = 0.0;
        Ok(())
    })
}

// ---- Model Exchange ---------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3EnterContinuousTimeMode", ME_EVENT, String::new, |i| i.enter(State::ContinuousTimeMode))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    Instance::with(instance, "fmi3CompletedIntegratorStep", CONTINUOUS, String::new, |_| {
        let enter = Out(enterEventMode).get("enterEventMode")?;
        *Out(terminateSimulation).get("terminateSimulation")? = false;
        *enter = false;
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    Instance::with(instance, "fmi3SetTime", CONTINUOUS, move || format!("time={time}"), |i| i.set_time(time))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3SetContinuousStates",
        CONTINUOUS,
        move || format!("nContinuousStates={nContinuousStates}"),
        |i| i.set_continuous_states(In(continuousStates).slice(nContinuousStates, "continuousStates")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetContinuousStateDerivatives",
        MODEL_GETTABLE,
        move || format!("nContinuousStates={nContinuousStates}"),
        |i| i.get_derivatives(Out(derivatives).slice(nContinuousStates, "derivatives")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetEventIndicators",
        MODEL_GETTABLE,
        move || format!("nEventIndicators={nEventIndicators}"),
        |i| {
            Out(eventIndicators).slice(nEventIndicators, "eventIndicators")?;
            i.get_event_indicators(nEventIndicators)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetContinuousStates",
        MODEL_GETTABLE,
        move || format!("nContinuousStates={nContinuousStates}"),
        |i| i.get_continuous_states(Out(continuousStates).slice(nContinuousStates, "continuousStates")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3GetNominalsOfContinuousStates",
        MODEL_GETTABLE,
        move || format!("nContinuousStates={nContinuousStates}"),
        |i| i.get_nominals(Out(nominals).slice(nContinuousStates, "nominals")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, nEventIndicators: *mut usize) -> fmi3Status {
    Instance::with(instance, "fmi3GetNumberOfEventIndicators", SIZES, String::new, |_| {
        *Out(nEventIndicators).get("nEventIndicators")? = 0;
        Ok(())
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, nContinuousStates: *mut usize) -> fmi3Status {
    Instance::with(instance, "fmi3GetNumberOfContinuousStates", SIZES, String::new, |i| {
        *Out(nContinuousStates).get("nContinuousStates")? = i.continuous_states();
        Ok(())
    })
}

// ---- Co-Simulation ----------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    Instance::with(instance, "fmi3EnterStepMode", ENTER_STEP, String::new, |_| Ok(()))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    scalars(instance, "fmi3GetOutputDerivatives", OUTPUT_DERIVATIVES, nValueReferences, nValues, |i| {
        let vrs = In(valueReferences).slice(nValueReferences, "valueReferences")?;
        i.get_output_derivatives(vrs, In(orders).slice(nValueReferences, "orders")?, Out(values).slice(nValues, "values")?)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    // Every result pointer before the step, which may then not be undone.
    let fast = move |i: &mut Instance| {
        let results =
            (Out(eventHandlingNeeded).value(), Out(terminateSimulation).value(), Out(earlyReturn).value(), Out(lastSuccessfulTime).value());
        let (Some(event), Some(terminate), Some(early), Some(last)) = results else { return false };
        let Some(time) = i.step(currentCommunicationPoint, communicationStepSize) else { return false };
        (*event, *terminate, *early, *last) = (false, false, false, time);
        true
    };
    Instance::with_fast(instance, "fmi3DoStep", STEPPING, fast, || {
        do_step(
            instance,
            currentCommunicationPoint,
            communicationStepSize,
            noSetFMUStatePriorToCurrentPoint,
            eventHandlingNeeded,
            terminateSimulation,
            earlyReturn,
            lastSuccessfulTime,
        )
    })
}

/// `fmi3DoStep`'s general path: the step, with an intermediate update where the importer asked
/// for one, or why it cannot be taken.
#[inline(never)]
extern "C" fn do_step(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let arguments = move || {
        format!(
            "currentCommunicationPoint={currentCommunicationPoint}, communicationStepSize={communicationStepSize}, noSetFMUStatePriorToCurrentPoint={noSetFMUStatePriorToCurrentPoint}"
        )
    };
    // The step never needs events, never ends the simulation and never returns early.
    let report = |i: &Instance| -> Result<()> {
        *Out(eventHandlingNeeded).get("eventHandlingNeeded")? = false;
        *Out(terminateSimulation).get("terminateSimulation")? = false;
        *Out(earlyReturn).get("earlyReturn")? = false;
        *Out(lastSuccessfulTime).get("lastSuccessfulTime")? = i.time();
        Ok(())
    };
    let Some(begun) = Instance::of(instance) else { return fmi3Error };
    let update = begun.call("fmi3DoStep", STEPPING, arguments, |i| {
        for (null, what) in [
            (eventHandlingNeeded.is_null(), "eventHandlingNeeded"),
            (terminateSimulation.is_null(), "terminateSimulation"),
            (earlyReturn.is_null(), "earlyReturn"),
            (lastSuccessfulTime.is_null(), "lastSuccessfulTime"),
        ] {
            if null {
                return Err(format!("{what} is NULL").into());
            }
        }
        let update = i.begin_step(currentCommunicationPoint, communicationStepSize)?;
        if update.is_none() {
            report(i)?;
        }
        Ok(update)
    });
    let update = match update {
        Ok(Some(update)) => update,
        Ok(None) => return fmi3OK,
        Err(status) => return status,
    };
    // No reference to the instance lives across the callback: the importer calls back into it.
    let (mut early, mut early_time) = (false, 0.0);
    // SAFETY: the module's contract: the callback the importer registered stays callable.
    unsafe { (update.callback)(update.environment, update.time, update.set_requested, false, false, false, &mut early, &mut early_time) };
    let Some(i) = Instance::of(instance) else { return fmi3Error };
    i.run("fmi3DoStep", UPDATED, |i| {
        i.end_step()?;
        report(i)
    })
    .map_or_else(|status| status, |()| fmi3OK)
}

// ---- Scheduled Execution ----------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    Instance::with(
        instance,
        "fmi3ActivateModelPartition",
        SCHEDULED,
        move || format!("clockReference={clockReference}, activationTime={activationTime}"),
        |_| Ok(()),
    )
}
