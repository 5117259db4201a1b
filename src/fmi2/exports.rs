//! The exported `fmi2*` entry points. Each one turns its C arguments into checked Rust values
//! and hands them to [`Instance`]; none of them knows which model it runs.

use std::borrow::Cow;
use std::ffi::{CStr, c_char};
use std::panic::catch_unwind;

use super::instance::*;
use super::*;

/// A C string argument; `None` for NULL.
unsafe fn text<'a>(s: fmi2String) -> Option<Cow<'a, str>> {
    (!s.is_null()).then(|| unsafe { CStr::from_ptr(s) }.to_string_lossy())
}

/// An array argument of `n` values; NULL is accepted only for `n == 0`.
unsafe fn array<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    match (n, ptr.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => Err(format!("{what} is NULL but its length is {n}")),
        _ => Ok(unsafe { std::slice::from_raw_parts(ptr, n) }),
    }
}

unsafe fn array_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    match (n, ptr.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => Err(format!("{what} is NULL but its length is {n}")),
        _ => Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) }),
    }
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

unsafe fn unsupported(c: fmi2Component, function: &str, capability: &str) -> fmi2Status {
    unsafe {
        with(c, function, ANY_LIVE, String::new, |_| {
            Err(format!("not supported: this FMU declares {capability}=\"false\""))
        })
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
    });
    match created {
        Ok(Ok(instance)) => Box::into_raw(instance).cast(),
        Ok(Err(refusal)) => {
            refusal.report();
            std::ptr::null_mut()
        }
        Err(_) => std::ptr::null_mut(),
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
    unsafe { with(c, "fmi2Terminate", STEPPING, String::new, Instance::terminate) }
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
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, _FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, _FMUstate: fmi2FMUstate) -> fmi2Status {
    unsafe { unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, _FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    _FMUstate: fmi2FMUstate,
    _size: *mut usize,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    _FMUstate: fmi2FMUstate,
    _serializedState: *mut fmi2Byte,
    _size: usize,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    _serializedState: *const fmi2Byte,
    _size: usize,
    _FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative") }
}

// ---- Co-Simulation functions ------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder") }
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
    unsafe { with(c, "fmi2CancelStep", Allowed::of(&[]), String::new, |_| Ok(fmi2OK)) }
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
