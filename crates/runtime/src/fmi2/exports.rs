//! The exported `fmi2*` entry points. Each turns its C arguments into checked Rust values and
//! hands them to [`Instance`]; none of them knows which unit it runs.
//!
//! # Safety
//!
//! Every function here relies on the FMI 2.0 contract for its pointer arguments, as the
//! standard states it for the importer: a component is NULL or a live pointer returned by
//! `fmi2Instantiate` of this library; an array argument of length `n > 0` points to `n` valid
//! elements for the duration of the call (writable where the function writes them); a string
//! is NUL-terminated; an FMU state is NULL or one this instance returned. [`In`], [`Out`] and
//! [`Instance::of`] are the only places that turn such pointers into references; everything past
//! them is safe code. NULL arrays of non-zero length, NULL strings and FMU states this
//! instance did not make are detected and refused (see [`crate::ffi`]).

// The contract above is every function's: one `# Safety` section for the module.
#![allow(clippy::missing_safety_doc)]

use std::ffi::c_char;
use std::panic::catch_unwind;

use super::instance::Instance;
use super::sequence::{
    ANY_LIVE, CANCELING, CONTINUOUS, EVENT, EVENT_OR_CONTINUOUS, FREEABLE, GETTABLE, INITIALIZING, INPUT_DERIVATIVES, INSTANTIATED,
    MODEL_GETTABLE, NOMINALS, OUTPUT_DERIVATIVES, SETTABLE, STATUS, STEPPING, State, TERMINABLE,
};
use super::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2Discard, fmi2EventInfo, fmi2FMUstate, fmi2False, fmi2Integer,
    fmi2LastSuccessfulTime, fmi2OK, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Terminated, fmi2Type, fmi2ValueReference,
};
use crate::ffi::{In, Out, text, texts};
use crate::fmu::logger::Category;
use ridefmu_core::error::Result;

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
    Instance::with(
        c,
        "fmi2SetDebugLogging",
        ANY_LIVE,
        move || format!("loggingOn={loggingOn}, nCategories={nCategories}"),
        |i| {
            let names = texts(categories, nCategories, "categories")?;
            let names: Vec<Option<&str>> = names.iter().map(|s| s.as_deref()).collect();
            i.set_debug_logging(boolean(loggingOn), &names)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let created = catch_unwind(|| {
        let (name, guid, location) = (text(instanceName), text(fmuGUID), text(fmuResourceLocation));
        Instance::instantiate(name.as_deref(), fmuType, guid.as_deref(), location.as_deref(), In(functions).get(), boolean(loggingOn))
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
    Instance::with(c, "fmi2FreeInstance", FREEABLE, String::new, |_| Ok(()));
    // SAFETY: the module's contract: `c` came from `Box::into_raw` in fmi2Instantiate and is
    // not used after this call.
    drop(unsafe { Box::from_raw(c.cast::<Instance>()) });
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
    let arguments = move || {
        format!(
            "toleranceDefined={toleranceDefined}, tolerance={tolerance}, startTime={startTime}, stopTimeDefined={stopTimeDefined}, stopTime={stopTime}"
        )
    };
    // The tolerance is accepted and unused: stepping is exact.
    Instance::with(c, "fmi2SetupExperiment", INSTANTIATED, arguments, |i| i.start(startTime, boolean(stopTimeDefined).then_some(stopTime)))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    Instance::with(c, "fmi2EnterInitializationMode", INSTANTIATED, String::new, |i| i.enter(State::InitializationMode))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    Instance::with(c, "fmi2ExitInitializationMode", INITIALIZING, String::new, Instance::exit_initialization_mode)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    Instance::with(c, "fmi2Terminate", TERMINABLE, String::new, |i| i.enter(State::Terminated))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    Instance::with(c, "fmi2Reset", ANY_LIVE, String::new, Instance::reset)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    let fast = |i: &mut Instance| In(vr).array(nvr).zip(Out(value).array(nvr)).is_some_and(|(vrs, values)| i.get_outputs(vrs, values));
    Instance::with_fast(c, "fmi2GetReal", GETTABLE, fast, || get_real(c, vr, nvr, value))
}

#[inline(never)]
extern "C" fn get_real(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetReal",
        GETTABLE,
        move || format!("nvr={nvr}"),
        |i| i.get_reals(In(vr).slice(nvr, "vr")?, Out(value).slice(nvr, "value")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetInteger",
        GETTABLE,
        move || format!("nvr={nvr}"),
        |i| i.get_integers(In(vr).slice(nvr, "vr")?, Out(value).slice(nvr, "value")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetBoolean",
        GETTABLE,
        move || format!("nvr={nvr}"),
        |i| {
            Out(value).slice(nvr, "value")?;
            i.no_booleans(In(vr).slice(nvr, "vr")?)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetString",
        GETTABLE,
        move || format!("nvr={nvr}"),
        |i| {
            let out = Out(value).slice(nvr, "value")?;
            i.get_strings(In(vr).slice(nvr, "vr")?, out)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    let fast = |i: &mut Instance| In(vr).array(nvr).zip(In(value).array(nvr)).is_some_and(|(vrs, values)| i.set_inputs(vrs, values));
    Instance::with_fast(c, "fmi2SetReal", SETTABLE, fast, || set_real(c, vr, nvr, value))
}

#[inline(never)]
extern "C" fn set_real(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
    Instance::with(
        c,
        "fmi2SetReal",
        SETTABLE,
        move || format!("nvr={nvr}"),
        |i| i.set_reals(In(vr).slice(nvr, "vr")?, In(value).slice(nvr, "value")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2SetInteger",
        SETTABLE,
        move || format!("nvr={nvr}"),
        |i| i.set_integers(In(vr).slice(nvr, "vr")?, In(value).slice(nvr, "value")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2SetBoolean",
        SETTABLE,
        move || format!("nvr={nvr}"),
        |i| {
            In(value).slice(nvr, "value")?;
            i.no_booleans(In(vr).slice(nvr, "vr")?)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2SetString",
        SETTABLE,
        move || format!("nvr={nvr}"),
        |i| {
            let vrs = In(vr).slice(nvr, "vr")?;
            let values = texts(value, nvr, "value")?;
            let values: Vec<Option<&str>> = values.iter().map(|s| s.as_deref()).collect();
            i.set_strings(vrs, &values)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    Instance::with(c, "fmi2GetFMUstate", ANY_LIVE, String::new, |i| i.get_state(Out(FMUstate).get("FMUstate")?))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    Instance::with(c, "fmi2SetFMUstate", ANY_LIVE, String::new, |i| i.set_state(FMUstate))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    Instance::with(c, "fmi2FreeFMUstate", ANY_LIVE, String::new, |i| i.free_state(Out(FMUstate).get("FMUstate")?))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    Instance::with(c, "fmi2SerializedFMUstateSize", ANY_LIVE, String::new, |i| {
        let size = Out(size).get("size")?;
        *size = i.serialize_state(FMUstate)?.len();
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2SerializeFMUstate",
        ANY_LIVE,
        move || format!("size={size}"),
        |i| i.serialize_state_into(FMUstate, Out(serializedState.cast::<u8>()), size, "fmi2SerializedFMUstateSize"),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2DeSerializeFMUstate",
        ANY_LIVE,
        move || format!("size={size}"),
        |i| {
            let bytes = In(serializedState.cast::<u8>()).slice(size, "serializedState")?;
            i.deserialize_state(bytes, Out(FMUstate).get("FMUstate")?)
        },
    )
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
    Instance::with(
        c,
        "fmi2GetDirectionalDerivative",
        GETTABLE,
        move || format!("nUnknown={nUnknown}, nKnown={nKnown}"),
        |i| {
            let unknowns = In(vUnknown_ref).slice(nUnknown, "vUnknown_ref")?;
            let knowns = In(vKnown_ref).slice(nKnown, "vKnown_ref")?;
            let dv_known = In(dvKnown).slice(nKnown, "dvKnown")?;
            let dv_unknown = Out(dvUnknown).slice(nUnknown, "dvUnknown")?;
            i.directional(unknowns, knowns, dv_known, dv_unknown)
        },
    )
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
    Instance::with(
        c,
        "fmi2SetRealInputDerivatives",
        INPUT_DERIVATIVES,
        move || format!("nvr={nvr}"),
        |i| i.set_input_derivatives(In(vr).slice(nvr, "vr")?, In(order).slice(nvr, "order")?, In(value).slice(nvr, "value")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetRealOutputDerivatives",
        OUTPUT_DERIVATIVES,
        move || format!("nvr={nvr}"),
        |i| i.output_derivatives(In(vr).slice(nvr, "vr")?, In(order).slice(nvr, "order")?, Out(value).slice(nvr, "value")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let fast = |i: &mut Instance| i.try_step(currentCommunicationPoint, communicationStepSize);
    Instance::with_fast(c, "fmi2DoStep", STEPPING, fast, || {
        do_step(c, currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint)
    })
}

#[inline(never)]
extern "C" fn do_step(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let arguments = move || {
        format!(
            "currentCommunicationPoint={currentCommunicationPoint}, communicationStepSize={communicationStepSize}, noSetFMUStatePriorToCurrentPoint={noSetFMUStatePriorToCurrentPoint}"
        )
    };
    Instance::with(c, "fmi2DoStep", STEPPING, arguments, |i| i.do_step(currentCommunicationPoint, communicationStepSize))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // Only an asynchronous step in progress can be canceled; this FMU has none.
    Instance::with(c, "fmi2CancelStep", CANCELING, String::new, |_| Ok(fmi2OK))
}

/// A status this synchronous FMU cannot provide: `fmi2Discard`, as the standard asks.
fn no_such_status(i: &Instance, function: &str, kind: fmi2StatusKind) -> Result<fmi2Status> {
    i.log(
        fmi2Discard,
        Category::Warning,
        &format!("{function}: status kind {kind} is not available: fmi2DoStep never returns fmi2Pending or fmi2Discard"),
    );
    Ok(fmi2Discard)
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetStatus",
        STATUS,
        move || format!("s={s}"),
        |i| {
            Out(value).get("value")?;
            no_such_status(i, "fmi2GetStatus", s)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetRealStatus",
        STATUS,
        move || format!("s={s}"),
        |i| {
            let value = Out(value).get("value")?;
            if s != fmi2LastSuccessfulTime {
                return no_such_status(i, "fmi2GetRealStatus", s);
            }
            *value = i.time();
            Ok(fmi2OK)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetIntegerStatus",
        STATUS,
        move || format!("s={s}"),
        |i| {
            Out(value).get("value")?;
            no_such_status(i, "fmi2GetIntegerStatus", s)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetBooleanStatus",
        STATUS,
        move || format!("s={s}"),
        |i| {
            let value = Out(value).get("value")?;
            if s != fmi2Terminated {
                return no_such_status(i, "fmi2GetBooleanStatus", s);
            }
            // The models run for ever; only the master ends a simulation.
            *value = fmi2False;
            Ok(fmi2OK)
        },
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetStringStatus",
        STATUS,
        move || format!("s={s}"),
        |i| {
            Out(value).get("value")?;
            no_such_status(i, "fmi2GetStringStatus", s)
        },
    )
}

// ---- Model Exchange functions -----------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    Instance::with(c, "fmi2EnterEventMode", EVENT_OR_CONTINUOUS, String::new, |i| i.enter(State::EventMode))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, fmi2eventInfo: *mut fmi2EventInfo) -> fmi2Status {
    Instance::with(c, "fmi2NewDiscreteStates", EVENT, String::new, |_| {
        // A purely continuous model: no discrete states, no events, nothing to iterate.
        *Out(fmi2eventInfo).get("fmi2eventInfo")? = fmi2EventInfo::default();
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    Instance::with(c, "fmi2EnterContinuousTimeMode", EVENT, String::new, |i| i.enter(State::ContinuousTimeMode))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    Instance::with(c, "fmi2CompletedIntegratorStep", CONTINUOUS, String::new, |_| {
        *Out(enterEventMode).get("enterEventMode")? = fmi2False;
        *Out(terminateSimulation).get("terminateSimulation")? = fmi2False;
        Ok(fmi2OK)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    Instance::with(c, "fmi2SetTime", EVENT_OR_CONTINUOUS, move || format!("time={time}"), |i| i.set_time(time))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
    Instance::with(c, "fmi2SetContinuousStates", CONTINUOUS, move || format!("nx={nx}"), |i| i.set_continuous_states(In(x).slice(nx, "x")?))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetDerivatives",
        MODEL_GETTABLE,
        move || format!("nx={nx}"),
        |i| i.get_derivatives(Out(derivatives).slice(nx, "derivatives")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetEventIndicators",
        MODEL_GETTABLE,
        move || format!("ni={ni}"),
        |i| i.get_event_indicators(Out(eventIndicators).slice(ni, "eventIndicators")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetContinuousStates",
        MODEL_GETTABLE,
        move || format!("nx={nx}"),
        |i| i.get_continuous_states(Out(x).slice(nx, "x")?),
    )
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
    Instance::with(
        c,
        "fmi2GetNominalsOfContinuousStates",
        NOMINALS,
        move || format!("nx={nx}"),
        |i| i.get_nominals(Out(x_nominal).slice(nx, "x_nominal")?),
    )
}
