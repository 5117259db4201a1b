//! The FMI 3.0 editions through their C API: every export has the standard's signature; they
//! step as the FMI 2.0 editions do, bit for bit (also the first-order hold by intermediate
//! update against input derivatives, and output derivatives); rejected calls return fmi3Error,
//! log why (when logging is on) and leave the run as it was, shown against a twin that never
//! saw them; logging follows the importer's switches; instantiation refuses what it must.
//! Model Exchange, FMU states and the fuzzers are in fmi3_states.rs.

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
    assert!(last_message3("wrong-token").contains("instantiationToken {00000000-0000-0000-0000-000000000000} does not match"));
    assert!(cs("null-token", std::ptr::null(), path.as_ptr(), false, &[], None).is_null());
    assert!(last_message3("null-token").contains("instantiationToken is NULL"));
    assert!(cs("  ", good.as_ptr(), path.as_ptr(), false, &[], None).is_null());
    assert!(last_message3("  ").contains("only white space"));
    assert!(cs("no-resources", good.as_ptr(), std::ptr::null(), false, &[], None).is_null());
    assert!(last_message3("no-resources").contains("resourcePath is NULL"));
    let elsewhere = CString::new("/nonexistent/resources/").unwrap();
    assert!(cs("elsewhere", good.as_ptr(), elsewhere.as_ptr(), false, &[], None).is_null());
    assert!(last_message3("elsewhere").contains("cannot read /nonexistent/resources/model.toml"));
    assert!(cs("event-mode-used", good.as_ptr(), path.as_ptr(), true, &[], None).is_null());
    // Its own name: another test logs an instance called "event-mode" at the same time.
    assert!(last_message3("event-mode-used").contains("eventModeUsed = true"));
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
