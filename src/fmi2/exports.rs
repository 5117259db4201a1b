//! The exported `fmi2*` entry points. Each one turns its C arguments into checked Rust values
//! and hands them to [`Instance`]; none of them knows which model it runs.

use std::borrow::Cow;
use std::ffi::{CStr, c_char};
use std::panic::catch_unwind;

use super::instance::*;
use super::saved::SavedState;
use super::*;

/// A C string argument; `None` for NULL.
unsafe fn text<'a>(s: fmi2String) -> Option<Cow<'a, str>> {
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy())
}

/// Whether `n` values of `T` at `ptr` can be an array argument: NULL only for `n == 0`, and
/// no more bytes than a Rust slice may span.
fn check_array<T>(null: bool, n: usize, what: &str) -> Result<bool, String> {
    match (n, null) {
        (0, _) => Ok(false),
        (_, true) => Err(format!("{what} is NULL but its length is {n}")),
        _ if n > isize::MAX as usize / size_of::<T>().max(1) => Err(format!("{what} has an impossible length {n}")),
        _ => Ok(true),
    }
}

/// An array argument of `n` values.
unsafe fn array<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    Ok(if check_array::<T>(ptr.is_null(), n, what)? { unsafe { std::slice::from_raw_parts(ptr, n) } } else { &[] })
}

unsafe fn array_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    Ok(if check_array::<T>(ptr.is_null(), n, what)? { unsafe { std::slice::from_raw_parts_mut(ptr, n) } } else { &mut [] })
}

unsafe fn out<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut T, String> {
    unsafe { ptr.as_mut() }.ok_or_else(|| format!("{what} is NULL"))
}

/// Runs `body` on the instance behind `c`; a pointer that is not a live instance is an error
/// that cannot be logged (there is no logger to log it with).
unsafe fn with(
    c: fmi2Component,
    function: &str,
    allowed: Allowed,
    arguments: impl FnOnce() -> String,
    body: impl FnOnce(&mut Instance) -> Result<fmi2Status, String>,
) -> fmi2Status {
    match unsafe { Instance::from_handle(c) } {
        Some(instance) => instance.call(function, allowed, arguments, body),
        None => fmi2Error,
    }
}

fn boolean(b: fmi2Boolean) -> bool {
    b != fmi2False
}

// ---- Common functions -------------------------------------------------------------------

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2SetDebugLogging", ANY_LIVE, || format!("loggingOn={loggingOn}, nCategories={nCategories}"), |i| {
            let names = array(categories, nCategories, "categories")?;
            let names: Vec<Option<Cow<str>>> = names.iter().map(|&s| text(s)).collect();
            let names: Vec<Option<&str>> = names.iter().map(|s| s.as_deref()).collect();
            i.set_debug_logging(boolean(loggingOn), &names)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let created = catch_unwind(|| unsafe {
        let name = text(instanceName);
        let guid = text(fmuGUID);
        Instance::instantiate(name.as_deref(), fmuType, guid.as_deref(), functions.as_ref(), boolean(loggingOn))
            .inspect_err(|refusal| refusal.report())
    });
    match created {
        Ok(Ok(instance)) => Box::into_raw(instance).cast(),
        _ => std::ptr::null_mut(),
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // A NULL component is a no-op by the standard.
    if c.is_null() {
        return;
    }
    unsafe {
        with(c, "fmi2FreeInstance", FREEABLE, String::new, |_| Ok(fmi2OK));
        Instance::free(c);
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    let arguments = || {
        format!("toleranceDefined={toleranceDefined}, tolerance={tolerance}, startTime={startTime}, stopTimeDefined={stopTimeDefined}, stopTime={stopTime}")
    };
    // The tolerance is accepted and unused: stepping is exact.
    unsafe {
        with(c, "fmi2SetupExperiment", INSTANTIATED, arguments, |i| {
            i.setup_experiment(startTime, boolean(stopTimeDefined).then_some(stopTime))
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, "fmi2EnterInitializationMode", INSTANTIATED, String::new, Instance::enter_initialization_mode) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, "fmi2ExitInitializationMode", INITIALIZING, String::new, Instance::exit_initialization_mode) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, "fmi2Terminate", TERMINABLE, String::new, Instance::terminate) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, "fmi2Reset", ANY_LIVE, String::new, Instance::reset) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetReal", GETTABLE, || format!("nvr={nvr}"), |i| {
            let vrs = array(vr, nvr, "vr")?;
            let values = array_mut(value, nvr, "value")?;
            i.get_real(vrs, values)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2SetReal", SETTABLE, || format!("nvr={nvr}"), |i| {
            let vrs = array(vr, nvr, "vr")?;
            let values = array(value, nvr, "value")?;
            i.set_real(vrs, values)
        })
    }
}

/// Get and set of a type this model has no variables of.
macro_rules! no_variables {
    ($get:ident, $set:ident, $ty:ty, $name:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $ty,
        ) -> fmi2Status {
            unsafe {
                with(c, stringify!($get), GETTABLE, || format!("nvr={nvr}"), |i| {
                    array_mut(value, nvr, "value")?;
                    i.no_variables_of_type($name, array(vr, nvr, "vr")?)
                })
            }
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $ty,
        ) -> fmi2Status {
            unsafe {
                with(c, stringify!($set), SETTABLE, || format!("nvr={nvr}"), |i| {
                    array(value, nvr, "value")?;
                    i.no_variables_of_type($name, array(vr, nvr, "vr")?)
                })
            }
        }
    };
}

no_variables!(fmi2GetInteger, fmi2SetInteger, fmi2Integer, "Integer");
no_variables!(fmi2GetBoolean, fmi2SetBoolean, fmi2Boolean, "Boolean");
no_variables!(fmi2GetString, fmi2SetString, fmi2String, "String");

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetFMUstate", ANY_LIVE, String::new, |i| {
            let slot = out(FMUstate, "FMUstate")?;
            let saved = i.save();
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(saved)).cast();
            } else {
                // The standard lets the master pass a state to overwrite.
                *SavedState::from_handle(*slot)? = saved;
            }
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe { with(c, "fmi2SetFMUstate", ANY_LIVE, String::new, |i| i.restore(SavedState::from_handle(FMUstate)?)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with(c, "fmi2FreeFMUstate", ANY_LIVE, String::new, |_| {
            let slot = out(FMUstate, "FMUstate")?;
            if !slot.is_null() {
                SavedState::free(*slot)?;
                *slot = std::ptr::null_mut();
            }
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    unsafe {
        with(c, "fmi2SerializedFMUstateSize", ANY_LIVE, String::new, |_| {
            let size = out(size, "size")?;
            *size = SavedState::from_handle(FMUstate)?.serialize().len();
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2SerializeFMUstate", ANY_LIVE, || format!("size={size}"), |_| {
            let bytes = SavedState::from_handle(FMUstate)?.serialize();
            if size < bytes.len() {
                return Err(format!("size = {size} is too small: the state takes {} bytes (fmi2SerializedFMUstateSize)", bytes.len()));
            }
            let buffer = array_mut(serializedState.cast::<u8>(), bytes.len(), "serializedState")?;
            buffer.copy_from_slice(&bytes);
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2DeSerializeFMUstate", ANY_LIVE, || format!("size={size}"), |i| {
            let bytes = array(serializedState.cast::<u8>(), size, "serializedState")?;
            let slot = out(FMUstate, "FMUstate")?;
            let saved = i.deserialize(bytes)?;
            if slot.is_null() {
                *slot = Box::into_raw(Box::new(saved)).cast();
            } else {
                *SavedState::from_handle(*slot)? = saved;
            }
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetDirectionalDerivative", GETTABLE, || format!("nUnknown={nUnknown}, nKnown={nKnown}"), |i| {
            let unknowns = array(vUnknown_ref, nUnknown, "vUnknown_ref")?;
            let knowns = array(vKnown_ref, nKnown, "vKnown_ref")?;
            let dv_known = array(dvKnown, nKnown, "dvKnown")?;
            let dv_unknown = array_mut(dvUnknown, nUnknown, "dvUnknown")?;
            i.directional_derivative(unknowns, knowns, dv_known, dv_unknown)
        })
    }
}

// ---- Co-Simulation functions ------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2SetRealInputDerivatives", INPUT_DERIVATIVES, || format!("nvr={nvr}"), |i| {
            i.set_input_derivatives(array(vr, nvr, "vr")?, array(order, nvr, "order")?, array(value, nvr, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetRealOutputDerivatives", OUTPUT_DERIVATIVES, || format!("nvr={nvr}"), |i| {
            i.get_output_derivatives(array(vr, nvr, "vr")?, array(order, nvr, "order")?, array_mut(value, nvr, "value")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let arguments = || {
        format!(
            "currentCommunicationPoint={currentCommunicationPoint}, communicationStepSize={communicationStepSize}, noSetFMUStatePriorToCurrentPoint={noSetFMUStatePriorToCurrentPoint}"
        )
    };
    unsafe {
        with(c, "fmi2DoStep", STEPPING, arguments, |i| i.do_step(currentCommunicationPoint, communicationStepSize))
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Only an asynchronous step in progress can be canceled; this FMU has none.
    unsafe { with(c, "fmi2CancelStep", CANCELING, String::new, |_| Ok(fmi2OK)) }
}

/// A status this synchronous FMU cannot provide: `fmi2Discard`, as the standard asks.
fn no_such_status(i: &Instance, function: &str, kind: fmi2StatusKind) -> Result<fmi2Status, String> {
    i.log(
        fmi2Discard,
        Category::Warning,
        &format!("{function}: status kind {kind} is not available: fmi2DoStep never returns fmi2Pending or fmi2Discard"),
    );
    Ok(fmi2Discard)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetStatus", STATUS, || format!("s={s}"), |i| {
            out(value, "value")?;
            no_such_status(i, "fmi2GetStatus", s)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetRealStatus", STATUS, || format!("s={s}"), |i| {
            let value = out(value, "value")?;
            if s != fmi2LastSuccessfulTime {
                return no_such_status(i, "fmi2GetRealStatus", s);
            }
            *value = i.time();
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetIntegerStatus", STATUS, || format!("s={s}"), |i| {
            out(value, "value")?;
            no_such_status(i, "fmi2GetIntegerStatus", s)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetBooleanStatus", STATUS, || format!("s={s}"), |i| {
            let value = out(value, "value")?;
            if s != fmi2Terminated {
                return no_such_status(i, "fmi2GetBooleanStatus", s);
            }
            // The models run for ever; only the master ends a simulation.
            *value = fmi2False;
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetStringStatus", STATUS, || format!("s={s}"), |i| {
            out(value, "value")?;
            no_such_status(i, "fmi2GetStringStatus", s)
        })
    }
}

// ---- Model Exchange functions -----------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, "fmi2EnterEventMode", EVENT_OR_CONTINUOUS, String::new, Instance::enter_event_mode) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    unsafe {
        with(c, "fmi2NewDiscreteStates", EVENT, String::new, |_| {
            // A purely continuous model: no discrete states, no events, nothing to iterate.
            *out(fmi2eventInfo, "fmi2eventInfo")? = fmi2EventInfo::default();
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    unsafe { with(c, "fmi2EnterContinuousTimeMode", EVENT, String::new, Instance::enter_continuous_time_mode) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with(c, "fmi2CompletedIntegratorStep", CONTINUOUS, String::new, |_| {
            *out(enterEventMode, "enterEventMode")? = fmi2False;
            *out(terminateSimulation, "terminateSimulation")? = fmi2False;
            Ok(fmi2OK)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    unsafe { with(c, "fmi2SetTime", EVENT_OR_CONTINUOUS, || format!("time={time}"), |i| i.set_time(time)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    unsafe { with(c, "fmi2SetContinuousStates", CONTINUOUS, || format!("nx={nx}"), |i| i.set_continuous_states(array(x, nx, "x")?)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetDerivatives", MODEL_GETTABLE, || format!("nx={nx}"), |i| i.get_derivatives(array_mut(derivatives, nx, "derivatives")?))
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetEventIndicators", MODEL_GETTABLE, || format!("ni={ni}"), |i| {
            i.get_event_indicators(array_mut(eventIndicators, ni, "eventIndicators")?)
        })
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
    unsafe { with(c, "fmi2GetContinuousStates", MODEL_GETTABLE, || format!("nx={nx}"), |i| i.get_continuous_states(array_mut(x, nx, "x")?)) }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
    unsafe {
        with(c, "fmi2GetNominalsOfContinuousStates", NOMINALS, || format!("nx={nx}"), |i| i.get_nominals(array_mut(x_nominal, nx, "x_nominal")?))
    }
}
