//! Getting and setting variable values, and the variable dependencies.

// The contract of the module above is every function's.
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use super::*;

// ---- Getting and setting variable values ------------------------------------------------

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
