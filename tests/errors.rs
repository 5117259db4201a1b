//! Bad input through the C API of the packaged FMUs: every rejected call returns fmi2Error,
//! logs a message naming the problem, and leaves the instance exactly as it was — shown by
//! stepping it beside a twin that never saw the bad call and comparing every output bit for bit.

mod common;

use std::ffi::CString;

use common::*;
use fmi_sys::fmi2 as sys;

/// Steps `abused` and `clean` together under the same inputs and asserts identical outputs.
fn assert_twins(abused: &Raw, clean: &Raw, t0: f64) {
    let road = first_road(abused.model);
    let mut t = t0;
    for k in 0..50 {
        let z = 0.01 * (k as f64 * 0.3).sin();
        assert_eq!(abused.set(&[&road], &[z]), OK);
        assert_eq!(clean.set(&[&road], &[z]), OK);
        assert_eq!(abused.step(t, 0.002), OK, "{:?}", messages(&abused.name));
        assert_eq!(clean.step(t, 0.002), OK);
        t += 0.002;
        let (a, b) = (abused.outputs(), clean.outputs());
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "outputs differ: {a:?} vs {b:?}");
    }
}

/// A started instance and its twin, both displaced from rest so the state matters.
fn twins(model: &'static str, name: &str) -> (Raw, Raw) {
    let pair = (Raw::new(model, name), Raw::new(model, &format!("{name}-twin")));
    for r in [&pair.0, &pair.1] {
        r.setup(Some(100.0));
        assert_eq!(r.set(&["start.body.z"], &[0.02]), OK);
        r.enter_init();
        r.exit_init();
        assert_eq!(r.step(0.0, 0.01), OK);
    }
    pair
}

fn assert_logged(instance: &str, parts: &[&str]) {
    let message = last_message(instance);
    for part in parts {
        assert!(message.contains(part), "message {message:?} does not contain {part:?}");
    }
}

#[test]
fn unknown_value_references_are_errors() {
    let (a, b) = twins("QuarterCar2DOF", "unknown-vr");
    let vr = [9999u32];
    let mut value = [0.0];
    assert_eq!(unsafe { a.lib.fmi2GetReal(a.c, vr.as_ptr(), 1, value.as_mut_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2GetReal", "value reference 9999 is unknown"]);
    assert_eq!(unsafe { a.lib.fmi2SetReal(a.c, vr.as_ptr(), 1, [1.0].as_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2SetReal", "9999"]);
    // A valid value before the bad one is not applied either: SetReal is all or nothing.
    let vrs = [a.vr("road.z"), 9999];
    assert_eq!(unsafe { a.lib.fmi2SetReal(a.c, vrs.as_ptr(), 2, [0.5, 1.0].as_ptr()) }, ERROR);
    assert_eq!(a.get(&["road.z"]), [0.0]);
    assert_twins(&a, &b, 0.01);
}

#[test]
fn null_arrays_with_nonzero_length_are_errors() {
    let (a, b) = twins("BicycleCar", "null-arrays");
    let vr = [a.vr("body.z")];
    let mut value = [0.0];
    assert_eq!(unsafe { a.lib.fmi2GetReal(a.c, std::ptr::null(), 1, value.as_mut_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2GetReal", "vr is NULL but its length is 1"]);
    assert_eq!(unsafe { a.lib.fmi2GetReal(a.c, vr.as_ptr(), 1, std::ptr::null_mut()) }, ERROR);
    assert_logged(&a.name, &["value is NULL"]);
    assert_eq!(unsafe { a.lib.fmi2SetReal(a.c, vr.as_ptr(), 1, std::ptr::null()) }, ERROR);
    assert_logged(&a.name, &["fmi2SetReal", "value is NULL"]);
    // Zero-length calls with NULL arrays are fine.
    assert_eq!(unsafe { a.lib.fmi2GetReal(a.c, std::ptr::null(), 0, std::ptr::null_mut()) }, OK);
    assert_eq!(unsafe { a.lib.fmi2SetReal(a.c, std::ptr::null(), 0, std::ptr::null()) }, OK);
    assert_twins(&a, &b, 0.01);
}

#[test]
fn outputs_calculated_and_fixed_parameters_cannot_be_set() {
    let (a, b) = twins("HalfCar", "not-settable");
    assert_eq!(a.set(&["body.z"], &[1.0]), ERROR);
    assert_logged(&a.name, &["body.z", "cannot be set", "output"]);
    assert_eq!(a.set(&["modal.omega[1]"], &[1.0]), ERROR);
    assert_logged(&a.name, &["modal.omega[1]", "calculated parameter"]);
    assert_eq!(a.set(&["start.body.z"], &[1.0]), ERROR);
    assert_logged(&a.name, &["start.body.z", "fixed parameter"]);
    assert_twins(&a, &b, 0.01);
}

#[test]
fn non_finite_values_are_errors() {
    let (a, b) = twins("QuarterCar2DOF", "non-finite");
    for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(a.set(&["road.z"], &[value]), ERROR);
        assert_logged(&a.name, &["road.z", &value.to_string(), "not finite"]);
        assert_eq!(a.set(&["suspension.stiffness"], &[value]), ERROR);
        assert_logged(&a.name, &["suspension.stiffness", &value.to_string()]);
    }
    assert_twins(&a, &b, 0.01);
}

#[test]
fn non_physical_parameters_are_errors() {
    let cases: [(&'static str, &str, f64); 12] = [
        ("QuarterCar1DOF", "body.mass", 0.0),
        ("QuarterCar2DOF", "wheel.mass", -40.0),
        ("BicycleCar", "body.pitchInertia", 0.0),
        ("BicycleCar", "front.distance", 0.0),
        ("BicycleCar", "rear.distance", -1.47),
        ("HalfCar", "body.rollInertia", -1.0),
        ("HalfCar", "left.distance", 0.0),
        ("QuarterCar2DOF", "tire.stiffness", -1.0),
        ("QuarterCar2DOF", "suspension.damping", -0.5),
        ("HalfCar", "antiroll.stiffness", -10.0),
        ("BicycleCar", "rayleigh.beta", -0.08),
        ("QuarterCar1DOF", "rayleigh.alpha", -1e-3),
    ];
    for (k, (model, name, value)) in cases.into_iter().enumerate() {
        let (a, b) = twins(model, &format!("non-physical-{k}"));
        assert_eq!(a.set(&[name], &[value]), ERROR, "{model} {name} = {value}");
        assert_logged(&a.name, &[name, &value.to_string(), "not physical"]);
        // The other parameters of the same call are not applied either.
        assert_eq!(a.set(&["rayleigh.beta", name], &[0.5, value]), ERROR);
        assert_twins(&a, &b, 0.01);
    }
}

#[test]
fn tunable_parameters_take_effect_at_the_next_step_with_the_state_continuous() {
    let (a, b) = twins("QuarterCar2DOF", "retune");
    let before = a.get(&["body.z", "body.v", "wheel.z", "wheel.v"]);
    assert_eq!(a.set(&["suspension.stiffness"], &[20000.0]), OK);
    assert_eq!(a.get(&["body.z", "body.v", "wheel.z", "wheel.v"]), before);
    assert_eq!(a.step(0.01, 0.002), OK);
    assert_eq!(b.step(0.01, 0.002), OK);
    assert_ne!(a.get(&["body.z"]), b.get(&["body.z"]));
}

#[test]
fn rejected_steps_leave_the_state_as_it_was() {
    let (a, b) = twins("BicycleCar", "bad-steps");
    for (t, h, why) in [
        (0.01, 0.0, "communicationStepSize = 0"),
        (0.01, -0.001, "communicationStepSize = -0.001"),
        (0.01, f64::NAN, "communicationStepSize = NaN"),
        (0.01, f64::INFINITY, "communicationStepSize = inf"),
        (0.02, 0.001, "currentCommunicationPoint = 0.02 differs from the instance time 0.01"),
        (f64::NAN, 0.001, "currentCommunicationPoint = NaN"),
        (0.01, 200.0, "past stopTime = 100"),
    ] {
        assert_eq!(a.step(t, h), ERROR, "DoStep({t}, {h})");
        assert_logged(&a.name, &["fmi2DoStep", why]);
    }
    assert_twins(&a, &b, 0.01);
}

#[test]
fn illegal_call_sequences_are_errors_that_change_nothing() {
    let a = Raw::new("QuarterCar2DOF", "sequence");
    let b = Raw::new("QuarterCar2DOF", "sequence-twin");
    assert_eq!(a.step(0.0, 0.001), ERROR);
    assert_logged(&a.name, &["fmi2DoStep", "illegal call sequence"]);
    let mut value = [0.0];
    let vr = [a.vr("body.z")];
    assert_eq!(unsafe { a.lib.fmi2GetReal(a.c, vr.as_ptr(), 1, value.as_mut_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2GetReal", "illegal call sequence"]);
    assert_eq!(unsafe { a.lib.fmi2ExitInitializationMode(a.c) }, ERROR);
    assert_logged(&a.name, &["fmi2ExitInitializationMode", "illegal call sequence"]);
    assert_eq!(unsafe { a.lib.fmi2Terminate(a.c) }, ERROR);
    assert_logged(&a.name, &["fmi2Terminate", "illegal call sequence"]);
    for r in [&a, &b] {
        r.initialize();
    }
    assert_eq!(unsafe { a.lib.fmi2SetupExperiment(a.c, 0, 0.0, 0.0, 0, 0.0) }, ERROR);
    assert_logged(&a.name, &["fmi2SetupExperiment", "illegal call sequence"]);
    assert_eq!(unsafe { a.lib.fmi2EnterInitializationMode(a.c) }, ERROR);
    assert_logged(&a.name, &["fmi2EnterInitializationMode", "illegal call sequence"]);
    assert_eq!(unsafe { a.lib.fmi2CancelStep(a.c) }, ERROR);
    assert_logged(&a.name, &["fmi2CancelStep", "illegal call sequence"]);
    assert_twins(&a, &b, 0.0);
}

#[test]
fn terminate_then_reset_gives_a_fresh_instance() {
    let a = Raw::new("HalfCar", "reset");
    a.setup(None);
    assert_eq!(a.set(&["start.body.roll"], &[0.01]), OK);
    assert_eq!(a.set(&["antiroll.stiffness"], &[10000.0]), OK);
    a.enter_init();
    a.exit_init();
    assert_eq!(a.step(0.0, 0.1), OK);
    assert_eq!(unsafe { a.lib.fmi2Terminate(a.c) }, OK);
    let last = a.get(&["body.roll"]);
    assert_ne!(last, [0.01]);
    assert_eq!(a.step(0.1, 0.1), ERROR);
    assert_logged(&a.name, &["fmi2DoStep", "illegal call sequence", "Terminated"]);
    assert_eq!(unsafe { a.lib.fmi2Reset(a.c) }, OK);
    let b = Raw::new("HalfCar", "reset-twin");
    for r in [&a, &b] {
        r.initialize();
    }
    assert_eq!(a.get(&["antiroll.stiffness", "start.body.roll", "body.roll"]), [0.0, 0.0, 0.0]);
    assert_twins(&a, &b, 0.0);
}

#[test]
fn instantiate_refuses_wrong_guid_type_name_and_callbacks() {
    capture_logs();
    let model = "QuarterCar2DOF";
    let lib = unsafe { sys::Fmi2Binding::new(binary(model)) }.unwrap();
    let guid = CString::new(guid(model)).unwrap();
    let location = resource_location(model);
    let instantiate = |name: &str, kind, guid: &CString, callbacks: *const sys::fmi2CallbackFunctions| {
        let name = CString::new(name).unwrap();
        unsafe { lib.fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), location.as_ptr(), callbacks, 0, 0) }
    };
    let callbacks = callbacks();
    let wrong = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap();
    assert!(instantiate("wrong-guid", sys::fmi2Type_fmi2CoSimulation, &wrong, &*callbacks).is_null());
    assert!(last_message("wrong-guid").contains("fmuGUID {00000000-0000-0000-0000-000000000000} does not match"));
    assert!(instantiate("wrong-type", 7, &guid, &*callbacks).is_null());
    assert!(last_message("wrong-type").contains("fmuType 7 is neither Model Exchange (0) nor Co-Simulation (1)"));
    assert!(instantiate("", sys::fmi2Type_fmi2CoSimulation, &guid, &*callbacks).is_null());
    assert!(last_message("").contains("instance name is NULL or empty"));
    assert!(instantiate("no-callbacks", sys::fmi2Type_fmi2CoSimulation, &guid, std::ptr::null()).is_null());
    let no_logger = sys::fmi2CallbackFunctions { logger: None, ..*callbacks };
    assert!(instantiate("no-logger", sys::fmi2Type_fmi2CoSimulation, &guid, &no_logger).is_null());
    // The right arguments still work after all of that, for either interface.
    for kind in [sys::fmi2Type_fmi2CoSimulation, sys::fmi2Type_fmi2ModelExchange] {
        let c = instantiate("right", kind, &guid, &*callbacks);
        assert!(!c.is_null());
        unsafe { lib.fmi2FreeInstance(c) };
    }
    unsafe { lib.fmi2FreeInstance(std::ptr::null_mut()) };
}

#[test]
fn debug_logging_rejects_unknown_categories_and_percent_signs_arrive_intact() {
    let (a, b) = twins("QuarterCar1DOF", "logging");
    let categories = [CString::new("logStatusWarning").unwrap(), CString::new("log 100% of it").unwrap()];
    let pointers: Vec<_> = categories.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(unsafe { a.lib.fmi2SetDebugLogging(a.c, 1, 2, pointers.as_ptr()) }, ERROR);
    assert_logged(&a.name, &["unknown log category \"log 100% of it\""]);
    assert_eq!(unsafe { a.lib.fmi2SetDebugLogging(a.c, 1, 1, std::ptr::null()) }, ERROR);
    assert_logged(&a.name, &["categories is NULL"]);
    let null_name = [std::ptr::null()];
    assert_eq!(unsafe { a.lib.fmi2SetDebugLogging(a.c, 1, 1, null_name.as_ptr()) }, ERROR);
    assert_logged(&a.name, &["category name is NULL"]);
    assert_eq!(unsafe { a.lib.fmi2SetDebugLogging(a.c, 1, 1, pointers.as_ptr()) }, OK);
    let all = [c"logAll".as_ptr()];
    assert_eq!(unsafe { a.lib.fmi2SetDebugLogging(a.c, 1, 1, all.as_ptr()) }, OK);
    assert_eq!(a.step(0.01, 0.002), OK);
    assert_logged(&a.name, &["fmi2DoStep(currentCommunicationPoint=0.01"]);
    assert_eq!(unsafe { a.lib.fmi2SetDebugLogging(a.c, 0, 0, std::ptr::null()) }, OK);
    assert_eq!(b.step(0.01, 0.002), OK);
    assert_twins(&a, &b, 0.012);
}

#[test]
fn other_variable_types_and_unsupported_derivative_orders_are_errors() {
    let (a, b) = twins("QuarterCar2DOF", "capabilities");
    let vr = [0u32];
    let mut int = [0i32];
    assert_eq!(unsafe { a.lib.fmi2GetInteger(a.c, vr.as_ptr(), 1, int.as_mut_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2GetInteger", "not a Integer variable"]);
    assert_eq!(unsafe { a.lib.fmi2SetBoolean(a.c, vr.as_ptr(), 1, int.as_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2SetBoolean", "only Real variables"]);
    assert_eq!(unsafe { a.lib.fmi2GetString(a.c, vr.as_ptr(), 0, std::ptr::null_mut()) }, OK);
    let road = [a.vr("road.z")];
    for (order, why) in [(2, "order 2"), (0, "order 0"), (-1, "order -1")] {
        assert_eq!(unsafe { a.lib.fmi2SetRealInputDerivatives(a.c, road.as_ptr(), 1, [order].as_ptr(), [1.0].as_ptr()) }, ERROR);
        assert_logged(&a.name, &["fmi2SetRealInputDerivatives", why, "first derivatives (order 1) only"]);
    }
    assert_eq!(unsafe { a.lib.fmi2SetRealInputDerivatives(a.c, vr.as_ptr(), 1, [1].as_ptr(), [1.0].as_ptr()) }, ERROR);
    assert_logged(&a.name, &["body.mass", "not an input"]);
    assert_eq!(unsafe { a.lib.fmi2SetRealInputDerivatives(a.c, road.as_ptr(), 1, [1].as_ptr(), [f64::NAN].as_ptr()) }, ERROR);
    assert_logged(&a.name, &["road.z", "NaN", "not finite"]);
    let body = [a.vr("body.z")];
    let mut value = [0.0];
    assert_eq!(unsafe { a.lib.fmi2GetRealOutputDerivatives(a.c, body.as_ptr(), 1, [4].as_ptr(), value.as_mut_ptr()) }, ERROR);
    assert_logged(&a.name, &["fmi2GetRealOutputDerivatives", "order 4", "orders 1 to 3"]);
    assert_eq!(unsafe { a.lib.fmi2GetRealOutputDerivatives(a.c, road.as_ptr(), 1, [1].as_ptr(), value.as_mut_ptr()) }, ERROR);
    assert_logged(&a.name, &["road.z", "not an output"]);
    let mut time = 0.0;
    assert_eq!(unsafe { a.lib.fmi2GetRealStatus(a.c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut time) }, OK);
    assert_eq!(time, 0.01);
    let mut status = 0;
    assert_eq!(unsafe { a.lib.fmi2GetStatus(a.c, sys::fmi2StatusKind_fmi2DoStepStatus, &mut status) }, DISCARD);
    let mut terminated = 1;
    assert_eq!(unsafe { a.lib.fmi2GetBooleanStatus(a.c, sys::fmi2StatusKind_fmi2Terminated, &mut terminated) }, OK);
    assert_eq!(terminated, 0);
    assert_eq!(a.version(), "2.0");
    assert_twins(&a, &b, 0.01);
}

#[test]
fn instances_of_different_models_run_side_by_side() {
    let models = models();
    let mut together: Vec<Raw> = models.iter().map(|m| Raw::new(m, &format!("together-{m}"))).collect();
    for r in &together {
        r.setup(None);
        assert_eq!(r.set(&["start.body.z"], &[0.01]), OK);
        r.enter_init();
        r.exit_init();
    }
    for k in 0..100 {
        for r in &together {
            assert_eq!(r.step(k as f64 * 0.01, 0.01), OK);
        }
    }
    for (m, r) in models.iter().zip(together.drain(..)) {
        let alone = Raw::new(m, &format!("alone-{m}"));
        alone.setup(None);
        assert_eq!(alone.set(&["start.body.z"], &[0.01]), OK);
        alone.enter_init();
        alone.exit_init();
        for k in 0..100 {
            assert_eq!(alone.step(k as f64 * 0.01, 0.01), OK);
        }
        assert_eq!(alone.outputs(), r.outputs(), "{m}");
    }
}
