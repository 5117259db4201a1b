//! Co-Simulation and Scheduled Execution.

// The contract of the module above is every function's.
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use super::*;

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
