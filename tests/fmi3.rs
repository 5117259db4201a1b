//! The FMI 3.0 editions through their C API: every export has the standard's signature; they
//! compute what the FMI 2.0 editions compute, bit for bit (stepping, first-order hold by
//! intermediate update against input derivatives, Model Exchange, output and partial
//! derivatives); rejected calls return fmi3Error, log why (when logging is on) and leave the
//! run as it was, shown against a twin that never saw them; FMU states replay bit for bit and
//! refuse what is not theirs; instantiation refuses what it must.

mod common;

use std::ffi::CString;

use common::fmi3::*;
use common::*;
use ridefmu_runtime::fmi3 as ours;

macro_rules! same_signature {
    ($($function:ident : $ty:ident),* $(,)?) => {
        $(const _: sys3::$ty = Some(ours::$function);)*
    };
}

same_signature! {
    fmi3GetVersion: fmi3GetVersionTYPE,
    fmi3SetDebugLogging: fmi3SetDebugLoggingTYPE,
    fmi3InstantiateModelExchange: fmi3InstantiateModelExchangeTYPE,
    fmi3InstantiateCoSimulation: fmi3InstantiateCoSimulationTYPE,
    fmi3InstantiateScheduledExecution: fmi3InstantiateScheduledExecutionTYPE,
    fmi3FreeInstance: fmi3FreeInstanceTYPE,
    fmi3EnterInitializationMode: fmi3EnterInitializationModeTYPE,
    fmi3ExitInitializationMode: fmi3ExitInitializationModeTYPE,
    fmi3EnterEventMode: fmi3EnterEventModeTYPE,
    fmi3Terminate: fmi3TerminateTYPE,
    fmi3Reset: fmi3ResetTYPE,
    fmi3GetFloat32: fmi3GetFloat32TYPE,
    fmi3GetFloat64: fmi3GetFloat64TYPE,
    fmi3GetInt8: fmi3GetInt8TYPE,
    fmi3GetUInt8: fmi3GetUInt8TYPE,
    fmi3GetInt16: fmi3GetInt16TYPE,
    fmi3GetUInt16: fmi3GetUInt16TYPE,
    fmi3GetInt32: fmi3GetInt32TYPE,
    fmi3GetUInt32: fmi3GetUInt32TYPE,
    fmi3GetInt64: fmi3GetInt64TYPE,
    fmi3GetUInt64: fmi3GetUInt64TYPE,
    fmi3GetBoolean: fmi3GetBooleanTYPE,
    fmi3GetString: fmi3GetStringTYPE,
    fmi3GetBinary: fmi3GetBinaryTYPE,
    fmi3GetClock: fmi3GetClockTYPE,
    fmi3SetFloat32: fmi3SetFloat32TYPE,
    fmi3SetFloat64: fmi3SetFloat64TYPE,
    fmi3SetInt8: fmi3SetInt8TYPE,
    fmi3SetUInt8: fmi3SetUInt8TYPE,
    fmi3SetInt16: fmi3SetInt16TYPE,
    fmi3SetUInt16: fmi3SetUInt16TYPE,
    fmi3SetInt32: fmi3SetInt32TYPE,
    fmi3SetUInt32: fmi3SetUInt32TYPE,
    fmi3SetInt64: fmi3SetInt64TYPE,
    fmi3SetUInt64: fmi3SetUInt64TYPE,
    fmi3SetBoolean: fmi3SetBooleanTYPE,
    fmi3SetString: fmi3SetStringTYPE,
    fmi3SetBinary: fmi3SetBinaryTYPE,
    fmi3SetClock: fmi3SetClockTYPE,
    fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
    fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
    fmi3GetFMUState: fmi3GetFMUStateTYPE,
    fmi3SetFMUState: fmi3SetFMUStateTYPE,
    fmi3FreeFMUState: fmi3FreeFMUStateTYPE,
    fmi3SerializedFMUStateSize: fmi3SerializedFMUStateSizeTYPE,
    fmi3SerializeFMUState: fmi3SerializeFMUStateTYPE,
    fmi3DeserializeFMUState: fmi3DeserializeFMUStateTYPE,
    fmi3GetDirectionalDerivative: fmi3GetDirectionalDerivativeTYPE,
    fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
    fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
    fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
    fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
    fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
    fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
    fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
    fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
    fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
    fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
    fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
    fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
    fmi3UpdateDiscreteStates: fmi3UpdateDiscreteStatesTYPE,
    fmi3EnterContinuousTimeMode: fmi3EnterContinuousTimeModeTYPE,
    fmi3CompletedIntegratorStep: fmi3CompletedIntegratorStepTYPE,
    fmi3SetTime: fmi3SetTimeTYPE,
    fmi3SetContinuousStates: fmi3SetContinuousStatesTYPE,
    fmi3GetContinuousStateDerivatives: fmi3GetContinuousStateDerivativesTYPE,
    fmi3GetEventIndicators: fmi3GetEventIndicatorsTYPE,
    fmi3GetContinuousStates: fmi3GetContinuousStatesTYPE,
    fmi3GetNominalsOfContinuousStates: fmi3GetNominalsOfContinuousStatesTYPE,
    fmi3GetNumberOfEventIndicators: fmi3GetNumberOfEventIndicatorsTYPE,
    fmi3GetNumberOfContinuousStates: fmi3GetNumberOfContinuousStatesTYPE,
    fmi3EnterStepMode: fmi3EnterStepModeTYPE,
    fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
    fmi3DoStep: fmi3DoStepTYPE,
    fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
}

#[test]
fn the_library_exports_every_fmi3_function_beside_the_fmi2_ones() {
    for model in models() {
        let lib = unsafe { libloading::Library::new(binary3(model)) }.unwrap();
        for symbol in FMI3_FUNCTIONS.iter().chain(["fmi2Instantiate", "fmi2DoStep"].iter()) {
            assert!(unsafe { lib.get::<*const ()>(symbol.as_bytes()) }.is_ok(), "{model} does not export {symbol}");
        }
    }
}

#[test]
fn status_constants_and_version_match_the_standard() {
    assert_eq!(ours::fmi3OK, sys3::fmi3Status_fmi3OK);
    assert_eq!(ours::fmi3Warning, sys3::fmi3Status_fmi3Warning);
    assert_eq!(ours::fmi3Discard, sys3::fmi3Status_fmi3Discard);
    assert_eq!(ours::fmi3Error, sys3::fmi3Status_fmi3Error);
    assert_eq!(ours::fmi3Fatal, sys3::fmi3Status_fmi3Fatal);
    let r = Raw3::new("QuarterCar1DOF", "version");
    let version = unsafe { std::ffi::CStr::from_ptr(r.lib.fmi3GetVersion()) };
    assert_eq!(version.to_str().unwrap(), "3.0");
}

#[test]
fn the_instantiation_token_is_the_fmi2_guid() {
    for model in models() {
        assert_eq!(token(model), guid(model), "{model}");
    }
}

// ---- Rejected calls change nothing ------------------------------------------------------

/// A started Co-Simulation instance and its twin, both displaced from rest so the state matters.
fn twins(model: &'static str, name: &str) -> (Raw3, Raw3) {
    let pair = (Raw3::new(model, name), Raw3::new(model, &format!("{name}-twin")));
    for r in [&pair.0, &pair.1] {
        assert_eq!(r.set(&["start.body.z"], &[0.02]), OK3);
        r.enter_init(Some(100.0));
        r.exit_init();
        assert_eq!(r.step(0.0, 0.01).0, OK3);
    }
    pair
}

fn assert_logged(instance: &str, parts: &[&str]) {
    let message = last_message3(instance);
    for part in parts {
        assert!(message.contains(part), "message {message:?} does not contain {part:?}");
    }
}

/// After a rejected call: the instance is Terminated, as FMI 3.0 prescribes, with every value
/// and its whole FMU state equal to those of the twin terminated by fmi3Terminate; reset, both
/// run alike again.
fn assert_unchanged(abused: &Raw3, clean: &Raw3) {
    assert_eq!(abused.step(0.01, 0.002).0, ERROR3, "the instance is Terminated after an error");
    assert_logged(&abused.name, &["fmi3DoStep", "illegal call sequence", "Terminated"]);
    assert_eq!(unsafe { clean.lib.fmi3Terminate(clean.c) }, OK3);
    assert_eq!(abused.everything(), clean.everything());
    let (a, b) = (abused.get_state(), clean.get_state());
    assert!(abused.serialize(a) == clean.serialize(b), "the FMU states differ");
    abused.free_state(a);
    clean.free_state(b);
    let road = first_road(abused.model);
    let mut runs = Vec::new();
    for r in [abused, clean] {
        assert_eq!(unsafe { r.lib.fmi3Reset(r.c) }, OK3);
        r.initialize();
        let mut bits = Vec::new();
        for k in 0..30 {
            assert_eq!(r.set(&[&road], &[0.01 * (k as f64 * 0.3).sin()]), OK3);
            assert_eq!(r.step(k as f64 * 0.002, 0.002).0, OK3);
            bits.extend(r.outputs().iter().map(|v| v.to_bits()));
        }
        runs.push(bits);
    }
    assert!(runs[0] == runs[1], "reset instances run differently");
}

/// Runs `call` on the first of fresh twins, checks it is refused with a message holding
/// `parts`, and that it changed nothing.
fn refused(model: &'static str, name: &str, parts: &[&str], call: impl FnOnce(&Raw3) -> sys3::fmi3Status) {
    let (a, b) = twins(model, name);
    assert_eq!(call(&a), ERROR3, "{name}: not refused");
    assert_logged(&a.name, parts);
    assert_unchanged(&a, &b);
}

#[test]
fn unknown_value_references_and_bad_arrays_are_errors() {
    refused("QuarterCar2DOF", "unknown-get", &["fmi3GetFloat64", "value reference 9999 is unknown"], |a| {
        let mut v = [0.0];
        unsafe { a.lib.fmi3GetFloat64(a.c, [9999].as_ptr(), 1, v.as_mut_ptr(), 1) }
    });
    // A valid value before the bad one is not applied either: sets are all or nothing.
    refused("QuarterCar2DOF", "all-or-nothing", &["fmi3SetFloat64", "9999"], |a| {
        let vrs = [a.vr("road.z"), 9999];
        unsafe { a.lib.fmi3SetFloat64(a.c, vrs.as_ptr(), 2, [0.5, 1.0].as_ptr(), 2) }
    });
    refused("BicycleCar", "null-values", &["fmi3SetFloat64", "values is NULL but its length is 1"], |a| unsafe {
        a.lib.fmi3SetFloat64(a.c, [a.vr("front.road.z")].as_ptr(), 1, std::ptr::null(), 1)
    });
    refused("BicycleCar", "n-values", &["nValues = 2", "scalars"], |a| {
        let mut v = [0.0; 2];
        unsafe { a.lib.fmi3GetFloat64(a.c, [a.vr("body.z")].as_ptr(), 1, v.as_mut_ptr(), 2) }
    });
    refused("HalfCar", "int8", &["fmi3GetInt8", "not a Int8 variable", "only Float64 variables"], |a| {
        let mut v = [0i8];
        unsafe { a.lib.fmi3GetInt8(a.c, [0].as_ptr(), 1, v.as_mut_ptr(), 1) }
    });
    refused("HalfCar", "int32", &["fmi3SetInt32", "body.mass (vr 0) is not a Int32 variable (it is Float64)"], |a| unsafe {
        a.lib.fmi3SetInt32(a.c, [0].as_ptr(), 1, [1].as_ptr(), 1)
    });
    refused("HalfCar", "time-int", &["fmi3GetBoolean", "time", "is not a Boolean variable: it is a Float64"], |a| {
        let mut v = [false];
        unsafe { a.lib.fmi3GetBoolean(a.c, [a.time_vr()].as_ptr(), 1, v.as_mut_ptr(), 1) }
    });
}

#[test]
fn calls_with_nothing_to_do_are_fine() {
    let (a, _) = twins("QuarterCar1DOF", "empty-calls");
    unsafe {
        assert_eq!(a.lib.fmi3GetFloat64(a.c, std::ptr::null(), 0, std::ptr::null_mut(), 0), OK3);
        assert_eq!(a.lib.fmi3SetFloat64(a.c, std::ptr::null(), 0, std::ptr::null(), 0), OK3);
        assert_eq!(a.lib.fmi3GetUInt64(a.c, std::ptr::null(), 0, std::ptr::null_mut(), 0), OK3);
        assert_eq!(a.lib.fmi3SetBinary(a.c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null(), 0), OK3);
        assert_eq!(a.lib.fmi3GetString(a.c, std::ptr::null(), 0, std::ptr::null_mut(), 0), OK3);
    }
    assert_eq!(a.step(0.01, 0.01).0, OK3);
}

#[test]
fn what_cannot_be_set_is_refused() {
    refused("HalfCar", "output", &["body.z", "cannot be set", "it is an output"], |a| a.set(&["body.z"], &[1.0]));
    refused("HalfCar", "calculated", &["modal.omega[1]", "calculated parameter"], |a| a.set(&["modal.omega[1]"], &[1.0]));
    refused("HalfCar", "fixed", &["start.body.z", "fixed parameter"], |a| a.set(&["start.body.z"], &[1.0]));
    refused("HalfCar", "derivative", &["der(body.z)", "computed by the model"], |a| a.set(&["der(body.z)"], &[1.0]));
    refused("HalfCar", "time", &["time", "independent variable", "cannot be set"], |a| unsafe {
        a.lib.fmi3SetFloat64(a.c, [a.time_vr()].as_ptr(), 1, [1.0].as_ptr(), 1)
    });
    refused("QuarterCar2DOF", "nan", &["road.z", "NaN", "not finite"], |a| a.set(&["road.z"], &[f64::NAN]));
    refused("QuarterCar2DOF", "negative-mass", &["wheel.mass", "-40", "not physical"], |a| {
        a.set(&["rayleigh.beta", "wheel.mass"], &[0.5, -40.0])
    });
}

#[test]
fn rejected_steps_leave_the_run_as_it_was() {
    for (k, (t, h, why)) in [
        (0.01, 0.0, "communicationStepSize = 0"),
        (0.01, -0.001, "communicationStepSize = -0.001"),
        (0.01, f64::NAN, "communicationStepSize = NaN"),
        (0.02, 0.001, "currentCommunicationPoint = 0.02 differs from the instance time 0.01"),
        (0.01, 200.0, "past stopTime = 100"),
    ]
    .into_iter()
    .enumerate()
    {
        refused("BicycleCar", &format!("bad-step-{k}"), &["fmi3DoStep", why], |a| a.step(t, h).0);
    }
    refused("BicycleCar", "null-out", &["fmi3DoStep", "lastSuccessfulTime is NULL"], |a| {
        let (mut e, mut t, mut r) = (false, false, false);
        unsafe { a.lib.fmi3DoStep(a.c, 0.01, 0.01, true, &mut e, &mut t, &mut r, std::ptr::null_mut()) }
    });
}

#[test]
fn functions_of_what_these_fmus_do_not_have_are_refused() {
    let m = "QuarterCar2DOF";
    refused(m, "event-mode", &["fmi3EnterEventMode", "no Event Mode in Co-Simulation"], |a| unsafe { a.lib.fmi3EnterEventMode(a.c) });
    refused(m, "step-mode", &["fmi3EnterStepMode", "hasEventMode = false"], |a| unsafe { a.lib.fmi3EnterStepMode(a.c) });
    refused(m, "update", &["fmi3UpdateDiscreteStates", "no Event Mode"], |a| {
        let mut f = [false; 5];
        let mut t = 0.0;
        unsafe { a.lib.fmi3UpdateDiscreteStates(a.c, &mut f[0], &mut f[1], &mut f[2], &mut f[3], &mut f[4], &mut t) }
    });
    refused(m, "continuous", &["fmi3SetContinuousStates", "Model Exchange function"], |a| unsafe {
        a.lib.fmi3SetContinuousStates(a.c, [0.0; 4].as_ptr(), 4)
    });
    refused(m, "configuration", &["fmi3EnterConfigurationMode", "no structural parameters"], |a| unsafe {
        a.lib.fmi3EnterConfigurationMode(a.c)
    });
    refused(m, "exit-configuration", &["fmi3ExitConfigurationMode", "no structural parameters"], |a| unsafe {
        a.lib.fmi3ExitConfigurationMode(a.c)
    });
    refused(m, "dependencies", &["fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies = false"], |a| {
        let mut n = 0;
        unsafe { a.lib.fmi3GetNumberOfVariableDependencies(a.c, 0, &mut n) }
    });
    refused(m, "partition", &["fmi3ActivateModelPartition", "Scheduled Execution"], |a| unsafe {
        a.lib.fmi3ActivateModelPartition(a.c, 0, 0.0)
    });
    refused(m, "clock", &["fmi3GetClock", "no Event Mode"], |a| {
        let mut v = [false];
        unsafe { a.lib.fmi3GetClock(a.c, [0].as_ptr(), 1, v.as_mut_ptr()) }
    });
    refused(m, "order", &["fmi3GetOutputDerivatives", "order 4", "orders 1 to 3"], |a| {
        let mut v = [0.0];
        unsafe { a.lib.fmi3GetOutputDerivatives(a.c, [a.vr("body.z")].as_ptr(), 1, [4].as_ptr(), v.as_mut_ptr(), 1) }
    });
    refused(m, "parameter-partial", &["fmi3GetDirectionalDerivative", "body.mass", "not a known"], |a| {
        let mut v = [0.0];
        unsafe {
            a.lib.fmi3GetDirectionalDerivative(
                a.c,
                [a.vr("body.a")].as_ptr(),
                1,
                [a.vr("body.mass")].as_ptr(),
                1,
                [1.0].as_ptr(),
                1,
                v.as_mut_ptr(),
                1,
            )
        }
    });
    refused(m, "seed-size", &["fmi3GetAdjointDerivative", "nSeed = 1"], |a| {
        let mut v = [0.0; 2];
        let unknowns = [a.vr("body.a"), a.vr("wheel.a")];
        unsafe {
            a.lib.fmi3GetAdjointDerivative(a.c, unknowns.as_ptr(), 2, [a.vr("road.z")].as_ptr(), 1, [1.0].as_ptr(), 1, v.as_mut_ptr(), 1)
        }
    });
}

#[test]
fn illegal_call_sequences_are_errors() {
    let a = Raw3::new("QuarterCar2DOF", "sequence");
    assert_eq!(a.step(0.0, 0.001).0, ERROR3);
    assert_logged(&a.name, &["fmi3DoStep", "not allowed in state Instantiated"]);
    // Terminated now: only values, FMU states and reset are left.
    assert_eq!(unsafe { a.lib.fmi3EnterInitializationMode(a.c, false, 0.0, 0.0, false, 0.0) }, ERROR3);
    assert_logged(&a.name, &["fmi3EnterInitializationMode", "not allowed in state Terminated"]);
    assert_eq!(a.get(&["body.z"]), [0.0]);
    assert_eq!(unsafe { a.lib.fmi3Reset(a.c) }, OK3);
    a.initialize();
    assert_eq!(unsafe { a.lib.fmi3ExitInitializationMode(a.c) }, ERROR3);
    assert_logged(&a.name, &["fmi3ExitInitializationMode", "not allowed in state StepMode"]);
    let me = Raw3::new_model_exchange("QuarterCar2DOF", "sequence-me");
    assert_eq!(me.step(0.0, 0.001).0, ERROR3);
    assert_logged(&me.name, &["fmi3DoStep", "cannot be called on a ModelExchange instance", "Co-Simulation function"]);
}

#[test]
fn logging_follows_the_importers_switches() {
    let model = "QuarterCar1DOF";
    let lib = unsafe { sys3::Fmi3Binding::new(binary3(model)) }.unwrap();
    let (name, token, path) = (CString::new("quiet").unwrap(), CString::new(token(model)).unwrap(), resource_path(model));
    let c = unsafe {
        lib.fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            path.as_ptr(),
            false,
            false,
            false,
            false,
            std::ptr::null(),
            0,
            environment("quiet", std::ptr::null_mut()),
            Some(logger),
            None,
        )
    };
    assert!(!c.is_null());
    // loggingOn = false: FMI 3.0 forbids calling the logger at all.
    let mut v = [0.0];
    assert_eq!(unsafe { lib.fmi3GetFloat64(c, [999].as_ptr(), 1, v.as_mut_ptr(), 1) }, ERROR3);
    assert!(messages3("quiet").is_empty(), "{:?}", messages3("quiet"));
    assert_eq!(unsafe { lib.fmi3Reset(c) }, OK3);
    let errors = [c"logStatusError".as_ptr()];
    assert_eq!(unsafe { lib.fmi3SetDebugLogging(c, true, 1, errors.as_ptr()) }, OK3);
    // '#' opens a value reference in FMI 3.0 messages: a literal one arrives doubled.
    let odd = [c"log #1".as_ptr()];
    assert_eq!(unsafe { lib.fmi3SetDebugLogging(c, true, 1, odd.as_ptr()) }, ERROR3);
    assert!(last_message3("quiet").contains("unknown log category \"log ##1\""), "{:?}", messages3("quiet"));
    unsafe { lib.fmi3FreeInstance(c) };
}

#[test]
fn instantiation_refuses_what_it_must() {
    let model = "QuarterCar2DOF";
    let lib = unsafe { sys3::Fmi3Binding::new(binary3(model)) }.unwrap();
    let good = CString::new(token(model)).unwrap();
    let path = resource_path(model);
    let cs = |name: &str,
              token: *const i8,
              path: *const i8,
              event_mode: bool,
              required: &[u32],
              update: sys3::fmi3IntermediateUpdateCallback| {
        let cname = CString::new(name).unwrap();
        let env = environment(name, std::ptr::null_mut());
        unsafe {
            lib.fmi3InstantiateCoSimulation(
                cname.as_ptr(),
                token,
                path,
                false,
                true,
                event_mode,
                false,
                required.as_ptr(),
                required.len(),
                env,
                Some(logger),
                update,
            )
        }
    };
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(cs("wrong-token", wrong.as_ptr(), path.as_ptr(), false, &[], None).is_null());
    assert!(
        last_message3("wrong-token").contains("instantiationToken {00000000-0000-0000-0000-000000000000} does not match QuarterCar2DOF")
    );
    assert!(cs("null-token", std::ptr::null(), path.as_ptr(), false, &[], None).is_null());
    assert!(last_message3("null-token").contains("instantiationToken is NULL"));
    assert!(cs("  ", good.as_ptr(), path.as_ptr(), false, &[], None).is_null());
    assert!(last_message3("  ").contains("only white space"));
    assert!(cs("no-resources", good.as_ptr(), std::ptr::null(), false, &[], None).is_null());
    assert!(last_message3("no-resources").contains("resourcePath is NULL"));
    let elsewhere = CString::new("/nonexistent/resources/").unwrap();
    assert!(cs("elsewhere", good.as_ptr(), elsewhere.as_ptr(), false, &[], None).is_null());
    assert!(last_message3("elsewhere").contains("cannot read /nonexistent/resources/model.toml"));
    assert!(cs("event-mode", good.as_ptr(), path.as_ptr(), true, &[], None).is_null());
    assert!(last_message3("event-mode").contains("eventModeUsed = true"));
    let road = table(model).variable("road.z").unwrap() as u32;
    let body = table(model).variable("body.z").unwrap() as u32;
    assert!(cs("not-intermediate", good.as_ptr(), path.as_ptr(), false, &[body], Some(feed_inputs)).is_null());
    assert!(last_message3("not-intermediate").contains("body.z (vr"));
    assert!(cs("no-callback", good.as_ptr(), path.as_ptr(), false, &[road], None).is_null());
    assert!(last_message3("no-callback").contains("intermediateUpdate is NULL"));
    let name = CString::new("scheduled").unwrap();
    let se = unsafe {
        lib.fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            good.as_ptr(),
            path.as_ptr(),
            false,
            true,
            environment("scheduled", std::ptr::null_mut()),
            Some(logger),
            None,
            None,
            None,
        )
    };
    assert!(se.is_null());
    assert!(last_message3("scheduled").contains("no Scheduled Execution interface"));
    // The right arguments still work after all of that, for either interface.
    let c = cs("right", good.as_ptr(), path.as_ptr(), false, &[road], Some(feed_inputs));
    assert!(!c.is_null());
    unsafe { lib.fmi3FreeInstance(c) };
    let name = CString::new("right-me").unwrap();
    let c =
        unsafe { lib.fmi3InstantiateModelExchange(name.as_ptr(), good.as_ptr(), path.as_ptr(), false, false, std::ptr::null_mut(), None) };
    assert!(!c.is_null(), "a NULL logger is allowed");
    unsafe { lib.fmi3FreeInstance(c) };
    unsafe { lib.fmi3FreeInstance(std::ptr::null_mut()) };
}

// ---- The same numbers as FMI 2.0 --------------------------------------------------------

#[test]
fn intermediate_update_gives_the_first_order_hold_of_fmi2_bit_for_bit() {
    for model in models() {
        let (r3, feed) = fed(model, &format!("foh3-{model}"));
        let r2 = Raw::new(model, &format!("foh2-{model}"));
        r2.setup(Some(50.0));
        assert_eq!(r2.set(&["start.body.z", "rayleigh.beta"], &[0.02, 0.03]), OK);
        r2.enter_init();
        r2.exit_init();
        assert_eq!(r3.set(&["start.body.z", "rayleigh.beta"], &[0.02, 0.03]), OK3);
        r3.enter_init(Some(50.0));
        r3.exit_init();
        let inputs: Vec<String> = feed.vrs.borrow().iter().map(|&v| table(model).variables[v as usize].name.clone()).collect();
        let names: Vec<&str> = inputs.iter().map(String::as_str).collect();
        let vrs2: Vec<u32> = names.iter().map(|n| r2.vr(n)).collect();
        let mut rng = Lcg(7);
        let (mut t, h) = (0.0, 0.004);
        for k in 0..200 {
            let start: Vec<f64> = names.iter().map(|_| rng.between(-0.02, 0.02)).collect();
            let end: Vec<f64> = if k % 3 == 0 { start.clone() } else { names.iter().map(|_| rng.between(-0.02, 0.02)).collect() };
            // FMI 2.0: values and slopes; FMI 3.0: values, and the end values in the callback.
            let slopes: Vec<f64> = start.iter().zip(&end).map(|(u, e)| (e - u) / h).collect();
            assert_eq!(r2.set(&names, &start), OK);
            assert_eq!(
                unsafe {
                    r2.lib.fmi2SetRealInputDerivatives(r2.c, vrs2.as_ptr(), vrs2.len(), vec![1; vrs2.len()].as_ptr(), slopes.as_ptr())
                },
                OK
            );
            assert_eq!(r2.step(t, h), OK);
            assert_eq!(r3.set(&names, &start), OK3);
            *feed.ends.borrow_mut() = end.clone();
            let (status, last) = r3.step(t, h);
            assert_eq!(status, OK3, "{:?}", messages3(&r3.name));
            assert_eq!(feed.status.get(), OK3, "{:?}", messages3(&r3.name));
            t += h;
            assert_eq!(last, t);
            // FMI 2.0 leaves the inputs at start + slope · h; the FMI 3.0 ones stand exactly at
            // the values set, which FMI 2.0 is given too, so direct feedthrough sees the same.
            assert_eq!(r3.get(&names), end);
            assert_eq!(r2.set(&names, &end), OK);
            let (a, b) = (r3.outputs(), r2.outputs());
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{model} step {k}: {a:?} vs {b:?}");
        }
        let calls = feed.calls.borrow();
        assert_eq!(calls.len(), 200);
        // At the step's end, inputs requested, nothing to get, no early return offered.
        assert!(calls.iter().enumerate().all(|(k, c)| c.0 == (k + 1) as f64 * h || (c.0 - (k + 1) as f64 * h).abs() < 1e-12), "{calls:?}");
        assert!(calls.iter().all(|&(_, set, get, finished, early)| set && !get && !finished && !early));
    }
}

#[test]
fn a_refused_intermediate_input_refuses_the_step_and_changes_nothing() {
    let (a, feed) = fed("QuarterCar2DOF", "bad-intermediate");
    assert_eq!(a.set(&["start.body.z"], &[0.02]), OK3);
    a.initialize();
    assert_eq!(a.set(&["road.z", "road.v"], &[0.01, 0.0]), OK3);
    // The inputs' ends, road.z first; the rest (road.v, the actuator's force) at 0.
    let ends = |z: f64| std::iter::once(z).chain(std::iter::repeat(0.0)).take(feed.vrs.borrow().len()).collect::<Vec<_>>();
    *feed.ends.borrow_mut() = ends(0.02);
    assert_eq!(a.step(0.0, 0.01).0, OK3);
    let before = a.everything();
    *feed.ends.borrow_mut() = ends(f64::NAN);
    assert_eq!(a.step(0.01, 0.01).0, ERROR3);
    assert_eq!(feed.status.get(), ERROR3);
    let log = messages3(&a.name);
    assert!(log.iter().any(|m| m.contains("fmi3SetFloat64") && m.contains("road.z") && m.contains("not finite")), "{log:?}");
    assert!(last_message3(&a.name).contains("the step was not taken"));
    assert_eq!(a.everything(), before, "the refused step changed a value");
    // Only registered inputs may be set in the callback: outputs, parameters are refused.
    let (b, feed) = fed("QuarterCar2DOF", "parameter-in-intermediate");
    b.initialize();
    *feed.vrs.borrow_mut() = vec![0];
    *feed.ends.borrow_mut() = vec![500.0];
    assert_eq!(b.step(0.0, 0.01).0, ERROR3);
    assert_eq!(feed.status.get(), ERROR3);
    assert!(messages3(&b.name).iter().any(|m| m.contains("body.mass (vr 0) is not an intermediate variable")), "{:?}", messages3(&b.name));
}

#[test]
fn steps_match_fmi2_bit_for_bit_and_time_is_the_independent_variable() {
    for model in models() {
        let r3 = Raw3::new(model, &format!("zoh3-{model}"));
        let r2 = Raw::new(model, &format!("zoh2-{model}"));
        r2.setup(None);
        r2.enter_init();
        r2.exit_init();
        r3.initialize();
        let road = first_road(model);
        let mut t = 0.0f64;
        for k in 0..300 {
            let h = [0.001, 0.0037, 0.02][k % 3];
            let z = 0.01 * (7.0 * t).sin();
            assert_eq!(r2.set(&[&road], &[z]), OK);
            assert_eq!(r3.set(&[&road], &[z]), OK3);
            assert_eq!(r2.step(t, h), OK);
            assert_eq!(r3.step(t, h).0, OK3);
            t += h;
            let (a, b) = (r3.outputs(), r2.outputs());
            assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "{model}: {a:?} vs {b:?}");
        }
        assert_eq!(r3.get_vrs(&[r3.time_vr()]), [t]);
        let order = [1, 2, 3];
        let vr = [r3.vr("body.z"); 3];
        let (mut d3, mut d2) = ([0.0; 3], [0.0; 3]);
        assert_eq!(unsafe { r3.lib.fmi3GetOutputDerivatives(r3.c, vr.as_ptr(), 3, order.as_ptr(), d3.as_mut_ptr(), 3) }, OK3);
        assert_eq!(unsafe { r2.lib.fmi2GetRealOutputDerivatives(r2.c, vr.as_ptr(), 3, order.as_ptr(), d2.as_mut_ptr()) }, OK);
        assert_eq!(d3.map(f64::to_bits), d2.map(f64::to_bits), "{model}");
    }
}

#[test]
fn model_exchange_matches_fmi2_and_sets_states_by_value_reference() {
    for model in models() {
        let n = table(model).states.len();
        let me3 = Raw3::new_model_exchange(model, &format!("me3-{model}"));
        let me2 = Raw::new_model_exchange(model, &format!("me2-{model}"));
        me3.initialize();
        me2.initialize();
        let mut count = 0;
        assert_eq!(unsafe { me3.lib.fmi3GetNumberOfContinuousStates(me3.c, &mut count) }, OK3);
        assert_eq!(count, n);
        let mut flags = [true; 5];
        let mut next = 1.0;
        let f = &mut flags;
        assert_eq!(
            unsafe { me3.lib.fmi3UpdateDiscreteStates(me3.c, &mut f[0], &mut f[1], &mut f[2], &mut f[3], &mut f[4], &mut next) },
            OK3
        );
        assert_eq!(flags, [false; 5]);
        unsafe {
            assert_eq!(me3.lib.fmi3EnterContinuousTimeMode(me3.c), OK3);
            assert_eq!(me2.lib.fmi2EnterContinuousTimeMode(me2.c), OK);
        }
        let mut rng = Lcg(11);
        let x: Vec<f64> = (0..n).map(|_| rng.between(-0.02, 0.02)).collect();
        let (mut d3, mut d2) = (vec![0.0; n], vec![0.0; n]);
        unsafe {
            assert_eq!(me3.lib.fmi3SetContinuousStates(me3.c, x.as_ptr(), n), OK3);
            assert_eq!(me2.lib.fmi2SetContinuousStates(me2.c, x.as_ptr(), n), OK);
            assert_eq!(me3.lib.fmi3GetContinuousStateDerivatives(me3.c, d3.as_mut_ptr(), n), OK3);
            assert_eq!(me2.lib.fmi2GetDerivatives(me2.c, d2.as_mut_ptr(), n), OK);
        }
        assert_eq!(d3, d2, "{model}");
        // A continuous state is set by value reference as well (FMI 3.0 §3.2).
        let states = &table(model).states;
        let moved = vec![0.004; n];
        let vrs: Vec<u32> = states.iter().map(|&v| v as u32).collect();
        assert_eq!(unsafe { me3.lib.fmi3SetFloat64(me3.c, vrs.as_ptr(), n, moved.as_ptr(), n) }, OK3, "{:?}", messages3(&me3.name));
        let mut back = vec![0.0; n];
        assert_eq!(unsafe { me3.lib.fmi3GetContinuousStates(me3.c, back.as_mut_ptr(), n) }, OK3);
        assert_eq!(back, moved);
        // Partials: the adjoint's rows are the directional derivative's columns, and both the
        // FMI 2.0 edition's numbers.
        let unknowns: Vec<u32> = (0..table(model).variables.len() as u32)
            .filter(|&v| {
                matches!(
                    table(model).slots[v as usize].role,
                    ridefmu_runtime::fmu::Role::Output(_) | ridefmu_runtime::fmu::Role::Derivative(_)
                )
            })
            .collect();
        let knowns: Vec<u32> = vrs
            .iter()
            .copied()
            .chain(
                (0..table(model).variables.len() as u32)
                    .filter(|&v| matches!(table(model).slots[v as usize].role, ridefmu_runtime::fmu::Role::Input(_))),
            )
            .collect();
        let (nu, nk) = (unknowns.len(), knowns.len());
        for (k, &known) in knowns.iter().enumerate() {
            let (mut col3, mut col2) = (vec![0.0; nu], vec![0.0; nu]);
            unsafe {
                assert_eq!(
                    me3.lib.fmi3GetDirectionalDerivative(
                        me3.c,
                        unknowns.as_ptr(),
                        nu,
                        [known].as_ptr(),
                        1,
                        [1.0].as_ptr(),
                        1,
                        col3.as_mut_ptr(),
                        nu
                    ),
                    OK3
                );
                assert_eq!(
                    me2.lib.fmi2GetDirectionalDerivative(
                        me2.c,
                        unknowns.as_ptr(),
                        nu,
                        [known].as_ptr(),
                        1,
                        [1.0].as_ptr(),
                        col2.as_mut_ptr()
                    ),
                    OK
                );
            }
            assert_eq!(col3, col2, "{model} column {k}");
            for (u, &unknown) in unknowns.iter().enumerate() {
                let mut row = vec![0.0; nk];
                assert_eq!(
                    unsafe {
                        me3.lib.fmi3GetAdjointDerivative(
                            me3.c,
                            [unknown].as_ptr(),
                            1,
                            knowns.as_ptr(),
                            nk,
                            [1.0].as_ptr(),
                            1,
                            row.as_mut_ptr(),
                            nk,
                        )
                    },
                    OK3
                );
                assert_eq!(row[k].to_bits(), col3[u].to_bits(), "{model} J[{u}][{k}]");
            }
        }
        // A state is not settable in Initialization Mode, where it is calculated.
        assert_eq!(unsafe { me3.lib.fmi3Reset(me3.c) }, OK3);
        me3.enter_init(None);
        assert_eq!(unsafe { me3.lib.fmi3SetFloat64(me3.c, vrs.as_ptr(), 1, moved.as_ptr(), 1) }, ERROR3);
        assert!(last_message3(&me3.name).contains("a continuous state, set in Event and Continuous-Time Mode"));
    }
}

// ---- FMU states -------------------------------------------------------------------------

fn run3(r: &Raw3, t0: f64, steps: usize) -> Vec<Vec<u64>> {
    let road = first_road(r.model);
    (0..steps)
        .map(|k| {
            let t = t0 + k as f64 * 0.005;
            assert_eq!(r.set(&[&road], &[0.01 * (3.0 * t).sin()]), OK3);
            assert_eq!(r.step(t, 0.005).0, OK3, "{:?}", messages3(&r.name));
            r.outputs().iter().map(|v| v.to_bits()).collect()
        })
        .collect()
}

#[test]
fn fmu_states_replay_bit_for_bit_and_refuse_what_is_not_theirs() {
    for model in models() {
        let r = Raw3::new(model, &format!("replay3-{model}"));
        assert_eq!(r.set(&["start.body.z", "rayleigh.beta", "body.mass"], &[0.02, 0.03, 700.0]), OK3);
        r.enter_init(Some(50.0));
        r.exit_init();
        run3(&r, 0.0, 40);
        let state = r.get_state();
        let first = run3(&r, 0.2, 60);
        assert_eq!(unsafe { r.lib.fmi3SetFMUState(r.c, state) }, OK3);
        assert_eq!(run3(&r, 0.2, 60), first, "{model}: replay differs");
        // An error terminates the instance; the saved state takes it back.
        assert_eq!(r.set(&["body.z"], &[1.0]), ERROR3);
        assert_eq!(unsafe { r.lib.fmi3SetFMUState(r.c, state) }, OK3);
        assert_eq!(run3(&r, 0.2, 60), first, "{model}: replay after an error differs");
        let bytes = r.serialize(state);
        r.free_state(state);
        let fresh = Raw3::new(model, &format!("fresh3-{model}"));
        let (status, restored) = fresh.deserialize(&bytes);
        assert_eq!(status, OK3, "{:?}", messages3(&fresh.name));
        assert_eq!(unsafe { fresh.lib.fmi3SetFMUState(fresh.c, restored) }, OK3);
        assert_eq!(fresh.get(&["body.mass", "rayleigh.beta", "start.body.z"]), [700.0, 0.03, 0.02]);
        assert_eq!(run3(&fresh, 0.2, 60), first, "{model}: restored in a fresh instance differs");
        fresh.free_state(restored);
        // Not another interface's, not the FMI 2.0 edition's.
        let me = Raw3::new_model_exchange(model, &format!("replay3-me-{model}"));
        assert_eq!(me.deserialize(&bytes).0, ERROR3);
        assert!(last_message3(&me.name).contains("saved by a CoSimulation instance"));
        let r2 = Raw::new(model, &format!("replay2-{model}"));
        let mut s2: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { r2.lib.fmi2GetFMUstate(r2.c, &mut s2) }, OK);
        let mut size = 0;
        assert_eq!(unsafe { r2.lib.fmi2SerializedFMUstateSize(r2.c, s2, &mut size) }, OK);
        let mut fmi2_bytes = vec![0u8; size];
        assert_eq!(unsafe { r2.lib.fmi2SerializeFMUstate(r2.c, s2, fmi2_bytes.as_mut_ptr().cast(), size) }, OK);
        let other = Raw3::new(model, &format!("fmi2-blob-{model}"));
        assert_eq!(other.deserialize(&fmi2_bytes).0, ERROR3);
        assert!(last_message3(&other.name).contains("saved by an FMI 2.0 instance, this one is FMI 3.0"));
        let mut back: fmi_sys::fmi2::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { r2.lib.fmi2DeSerializeFMUstate(r2.c, bytes.as_ptr().cast(), bytes.len(), &mut back) }, ERROR);
        assert!(last_message(&r2.name).contains("saved by an FMI 3.0 instance, this one is FMI 2.0"));
        assert_eq!(unsafe { r2.lib.fmi2FreeFMUstate(r2.c, &mut s2) }, OK);
    }
}

#[test]
fn deserialization_survives_mutated_and_random_bytes() {
    let r = Raw3::new("HalfCar", "fuzz3");
    r.initialize();
    run3(&r, 0.0, 5);
    let state = r.get_state();
    let valid = r.serialize(state);
    r.free_state(state);
    let mut rng = Lcg(2025);
    let (mut accepted, mut unchanged) = (0, 0);
    for case in 0..50_000 {
        let blob = mutated(&valid, &mut rng, case);
        unchanged += (blob == valid) as usize;
        let (status, restored) = r.deserialize(&blob);
        if status == OK3 {
            assert_eq!(blob, valid, "a damaged blob was accepted");
            accepted += 1;
            r.free_state(restored);
        } else {
            assert_eq!(status, ERROR3);
            assert!(restored.is_null());
            // A refused call terminates the instance: reset it for the next case.
            assert_eq!(unsafe { r.lib.fmi3Reset(r.c) }, OK3);
        }
    }
    assert_eq!(accepted, unchanged);
}

// ---- Random call sequences ----------------------------------------------------------------

/// The states of FMI 3.0's state machines (§2.3, §3.2, §4.2) these FMUs visit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum S {
    Instantiated,
    Initialization,
    Event,
    Continuous,
    Step,
    Terminated,
}

use S::*;

/// The reference model, written out from the standard's state descriptions: where each call is
/// allowed. (Co-Simulation has no Event Mode here, hasEventMode = false.)
fn allowed3(function: &str, s: S, cs: bool) -> bool {
    let me = !cs;
    match function {
        "SetDebugLogging" | "Reset" | "GetFMUState" | "SetFMUState" | "GetFloat64" => true,
        "EnterInitializationMode" => s == Instantiated,
        "ExitInitializationMode" => s == Initialization,
        "Terminate" => matches!(s, Step | Event | Continuous),
        "SetFloat64" => s != Terminated,
        "DoStep" => cs && s == Step,
        "GetOutputDerivatives" => cs && matches!(s, Step | Terminated),
        "SetTime" | "SetContinuousStates" | "CompletedIntegratorStep" | "EnterEventMode" => me && s == Continuous,
        "EnterContinuousTimeMode" | "UpdateDiscreteStates" | "EvaluateDiscreteStates" => me && s == Event,
        "GetContinuousStateDerivatives" | "GetContinuousStates" | "GetNominalsOfContinuousStates" => {
            me && matches!(s, Initialization | Event | Continuous | Terminated)
        }
        "GetDirectionalDerivative" | "GetAdjointDerivative" => s != Instantiated,
        "GetNumberOfContinuousStates" => me,
        "EnterStepMode" | "EnterConfigurationMode" => false,
        other => panic!("no rule for {other}"),
    }
}

/// One random call with valid or invalid arguments: its name, whether the arguments were valid,
/// the state and time it leads to when accepted, and its status.
fn random_call3(
    r: &Raw3,
    saved: &mut Vec<(sys3::fmi3FMUState, S, f64)>,
    rng: &mut Lcg,
    s: S,
    t: f64,
) -> (&'static str, bool, S, f64, sys3::fmi3Status) {
    let n = table(r.model).states.len();
    let (road, output, mass) = (r.vr(&first_road(r.model)), r.vr("body.z"), r.vr("body.mass"));
    let (lib, c) = (&r.lib, r.c);
    let valid = rng.chance(75);
    let after_init = if r.cs { Step } else { Event };
    let mut scratch = vec![0.0; n + 1];
    let mut flags = [false; 5];
    unsafe {
        match rng.below(25) {
            0 => {
                let name = if valid { c"logStatusError" } else { c"logNothing" };
                ("SetDebugLogging", valid, s, t, lib.fmi3SetDebugLogging(c, rng.below(2) == 1, 1, [name.as_ptr()].as_ptr()))
            }
            1 => {
                let stop = if valid { 1e6 } else { -1.0 };
                ("EnterInitializationMode", valid, Initialization, 0.0, lib.fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, stop))
            }
            2 => ("ExitInitializationMode", true, after_init, t, lib.fmi3ExitInitializationMode(c)),
            3 => ("Terminate", true, Terminated, t, lib.fmi3Terminate(c)),
            4 if rng.chance(30) => ("Reset", true, Instantiated, 0.0, lib.fmi3Reset(c)),
            4 | 5 => {
                let vr = if valid { output } else { 100_000 };
                ("GetFloat64", valid, s, t, lib.fmi3GetFloat64(c, [vr].as_ptr(), 1, scratch.as_mut_ptr(), 1))
            }
            6 | 7 => {
                let value = if valid { 0.001 * rng.below(10) as f64 } else { f64::NAN };
                ("SetFloat64", valid, s, t, lib.fmi3SetFloat64(c, [road].as_ptr(), 1, [value].as_ptr(), 1))
            }
            8 => {
                let h = 0.001 * (1 + rng.below(20)) as f64;
                let at = if valid { t } else { t + 1.0 };
                let (mut e, mut term, mut early, mut last) = (false, false, false, 0.0);
                ("DoStep", valid, s, t + h, lib.fmi3DoStep(c, at, h, true, &mut e, &mut term, &mut early, &mut last))
            }
            9 => {
                let time = if valid { t + 0.01 } else { f64::INFINITY };
                ("SetTime", valid, s, time, lib.fmi3SetTime(c, time))
            }
            10 => {
                let nx = if valid { n } else { n + 1 };
                ("SetContinuousStates", valid, s, t, lib.fmi3SetContinuousStates(c, scratch.as_ptr(), nx))
            }
            11 => {
                let order = if valid { 1 + rng.below(3) as i32 } else { 9 };
                (
                    "GetOutputDerivatives",
                    valid,
                    s,
                    t,
                    lib.fmi3GetOutputDerivatives(c, [output].as_ptr(), 1, [order].as_ptr(), scratch.as_mut_ptr(), 1),
                )
            }
            12 => ("EnterEventMode", true, Event, t, lib.fmi3EnterEventMode(c)),
            13 => ("EnterContinuousTimeMode", true, Continuous, t, lib.fmi3EnterContinuousTimeMode(c)),
            14 => {
                let f = &mut flags;
                let mut next = 0.0;
                (
                    "UpdateDiscreteStates",
                    true,
                    s,
                    t,
                    lib.fmi3UpdateDiscreteStates(c, &mut f[0], &mut f[1], &mut f[2], &mut f[3], &mut f[4], &mut next),
                )
            }
            15 => {
                let nx = if valid { n } else { n - 1 };
                ("GetContinuousStateDerivatives", valid, s, t, lib.fmi3GetContinuousStateDerivatives(c, scratch.as_mut_ptr(), nx))
            }
            16 => {
                let (mut enter, mut terminate) = (true, true);
                ("CompletedIntegratorStep", true, s, t, lib.fmi3CompletedIntegratorStep(c, true, &mut enter, &mut terminate))
            }
            17 | 18 => {
                let mut state: sys3::fmi3FMUState = std::ptr::null_mut();
                let status = lib.fmi3GetFMUState(c, &mut state);
                if status == OK3 {
                    saved.push((state, s, t));
                }
                ("GetFMUState", true, s, t, status)
            }
            19 if !saved.is_empty() => {
                // The saved calling-sequence state and time come back with the state.
                let (state, saved_s, saved_t) = saved[rng.below(saved.len() as u64) as usize];
                ("SetFMUState", true, saved_s, saved_t, lib.fmi3SetFMUState(c, state))
            }
            19 | 20 => {
                let known = if valid { road } else { mass };
                let status = if rng.chance(50) {
                    (
                        "GetDirectionalDerivative",
                        lib.fmi3GetDirectionalDerivative(
                            c,
                            [output].as_ptr(),
                            1,
                            [known].as_ptr(),
                            1,
                            [1.0].as_ptr(),
                            1,
                            scratch.as_mut_ptr(),
                            1,
                        ),
                    )
                } else {
                    (
                        "GetAdjointDerivative",
                        lib.fmi3GetAdjointDerivative(
                            c,
                            [output].as_ptr(),
                            1,
                            [known].as_ptr(),
                            1,
                            [1.0].as_ptr(),
                            1,
                            scratch.as_mut_ptr(),
                            1,
                        ),
                    )
                };
                (status.0, valid, s, t, status.1)
            }
            21 => ("GetContinuousStates", true, s, t, lib.fmi3GetContinuousStates(c, scratch.as_mut_ptr(), n)),
            22 => ("GetNominalsOfContinuousStates", true, s, t, lib.fmi3GetNominalsOfContinuousStates(c, scratch.as_mut_ptr(), n)),
            23 => {
                let mut count = 0;
                ("GetNumberOfContinuousStates", true, s, t, lib.fmi3GetNumberOfContinuousStates(c, &mut count))
            }
            _ => match rng.below(3) {
                0 => ("EnterStepMode", true, s, t, lib.fmi3EnterStepMode(c)),
                1 => ("EvaluateDiscreteStates", true, s, t, lib.fmi3EvaluateDiscreteStates(c)),
                _ => ("EnterConfigurationMode", true, s, t, lib.fmi3EnterConfigurationMode(c)),
            },
        }
    }
}

#[test]
fn random_call_sequences_get_the_answers_of_the_standard() {
    let mut rng = Lcg(303);
    let mut calls = 0;
    let models = models();
    for sequence in 0..1000 {
        let model = models[sequence % models.len()];
        let cs = sequence % 3 != 0;
        let make = |name: String| if cs { Raw3::new(model, &name) } else { Raw3::new_model_exchange(model, &name) };
        let x = make(format!("sequence3-{sequence}"));
        let fresh = make(format!("fresh3-{sequence}"));
        let mut saved = Vec::new();
        let (mut s, mut t) = (Instantiated, 0.0);
        for _ in 0..40 {
            let (function, valid, next, next_t, status) = random_call3(&x, &mut saved, &mut rng, s, t);
            let expected = if allowed3(function, s, cs) && valid { OK3 } else { ERROR3 };
            assert_eq!(
                status,
                expected,
                "sequence {sequence} ({model}, cs {cs}): {function} in {s:?}, valid arguments {valid}: {:?}",
                messages3(&x.name).last()
            );
            // FMI 3.0: an error leaves the instance Terminated.
            (s, t) = if status == OK3 { (next, next_t) } else { (Terminated, t) };
            calls += 1;
        }
        for (state, _, _) in std::mem::take(&mut saved) {
            x.free_state(state);
        }
        // Reset, the instance that saw all of that works like a fresh one, bit for bit.
        let mut results = Vec::new();
        for r in [&x, &fresh] {
            assert_eq!(unsafe { r.lib.fmi3Reset(r.c) }, OK3, "{:?}", messages3(&r.name));
            r.initialize();
            assert_eq!(r.set(&[&first_road(model)], &[0.01]), OK3);
            if cs {
                for k in 0..20 {
                    assert_eq!(r.step(k as f64 * 0.01, 0.01).0, OK3);
                }
                results.push(r.outputs());
            } else {
                let n = table(model).states.len();
                let (states, mut dx) = (vec![0.003; n], vec![0.0; n]);
                unsafe {
                    assert_eq!(r.lib.fmi3EnterContinuousTimeMode(r.c), OK3);
                    assert_eq!(r.lib.fmi3SetContinuousStates(r.c, states.as_ptr(), n), OK3);
                    assert_eq!(r.lib.fmi3GetContinuousStateDerivatives(r.c, dx.as_mut_ptr(), n), OK3);
                }
                results.push(dx);
            }
        }
        assert_eq!(results[0], results[1]);
    }
    assert_eq!(calls, 40_000);
}
