//! FMU states and partial derivatives.

// The contract of the module above is every function's.
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use super::*;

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
