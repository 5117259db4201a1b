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

mod co_simulation;
mod model_exchange;
mod states;
mod values;

// One namespace of every fmi3* function, as the headers have it.
pub use co_simulation::*;
pub use model_exchange::*;
pub use states::*;
pub use values::*;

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
