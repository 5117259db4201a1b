//! Configuration, clocks and discrete states, and Model Exchange.

// The contract of the module above is every function's.
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use super::*;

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
        |i| i.get_event_indicators(Out(eventIndicators).slice(nEventIndicators, "eventIndicators")?),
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
    Instance::with(instance, "fmi3GetNumberOfEventIndicators", SIZES, String::new, |i| {
        *Out(nEventIndicators).get("nEventIndicators")? = i.table().event_indicators();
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
