//! The packaged Road FMU through its C API: FMU states replay bit for bit (also serialized into
//! a fresh instance), Model Exchange gives the Co-Simulation outputs at the same distance with
//! the speed as the state derivative, directional derivatives are the profile's slopes, and
//! rejected calls change nothing.

mod common;

use std::ffi::CString;

use common::*;
use fmi_sys::fmi2 as sys;

const OUTPUTS: [&str; 9] = [
    "front.left.z",
    "front.left.v",
    "front.right.z",
    "front.right.v",
    "rear.left.z",
    "rear.left.v",
    "rear.right.z",
    "rear.right.v",
    "distance",
];

fn set_integer(r: &Raw, name: &str, value: i32) -> sys::fmi2Status {
    unsafe { r.lib.fmi2SetInteger(r.c, [r.vr(name)].as_ptr(), 1, [value].as_ptr()) }
}

fn set_string(r: &Raw, name: &str, value: &str) -> sys::fmi2Status {
    let value = CString::new(value).unwrap();
    unsafe { r.lib.fmi2SetString(r.c, [r.vr(name)].as_ptr(), 1, [value.as_ptr()].as_ptr()) }
}

/// A started road whose speed changes, so that every part of the state matters.
fn started(name: &str) -> Raw {
    let r = Raw::new("Road", name);
    r.setup(None);
    assert_eq!(set_integer(&r, "seed", 7), OK);
    assert_eq!(r.set(&["start.distance", "iso8608.length"], &[3.0, 500.0]), OK);
    r.enter_init();
    r.exit_init();
    r
}

fn run(r: &Raw, t0: f64, steps: usize) -> Vec<Vec<u64>> {
    let speed = r.vr("vehicle.speed");
    (0..steps)
        .map(|k| {
            let t = t0 + k as f64 * 0.004;
            assert_eq!(
                unsafe { r.lib.fmi2SetRealInputDerivatives(r.c, [speed].as_ptr(), 1, [1].as_ptr(), [0.5 * (3.0 * t).cos()].as_ptr()) },
                OK
            );
            assert_eq!(r.step(t, 0.004), OK, "{:?}", messages(&r.name));
            r.get(&OUTPUTS).iter().map(|v| v.to_bits()).collect()
        })
        .collect()
}

#[test]
fn fmu_states_replay_bit_for_bit() {
    let r = started("road-replay");
    run(&r, 0.0, 50);
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { r.lib.fmi2GetFMUstate(r.c, &mut state) }, OK);
    let first = run(&r, 0.2, 50);
    assert_eq!(unsafe { r.lib.fmi2SetFMUstate(r.c, state) }, OK);
    assert_eq!(run(&r, 0.2, 50), first);
    let mut size = 0;
    assert_eq!(unsafe { r.lib.fmi2SerializedFMUstateSize(r.c, state, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { r.lib.fmi2SerializeFMUstate(r.c, state, bytes.as_mut_ptr().cast(), size) }, OK);
    // A fresh instance at its defaults takes the whole run from the bytes: parameters too.
    let fresh = Raw::new("Road", "road-fresh");
    fresh.initialize();
    let mut copy: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { fresh.lib.fmi2DeSerializeFMUstate(fresh.c, bytes.as_ptr().cast(), size, &mut copy) }, OK);
    assert_eq!(unsafe { fresh.lib.fmi2SetFMUstate(fresh.c, copy) }, OK);
    assert_eq!(run(&fresh, 0.2, 50), first);
    // A truncated blob is refused.
    assert_eq!(unsafe { fresh.lib.fmi2DeSerializeFMUstate(fresh.c, bytes.as_ptr().cast(), size - 1, &mut copy) }, ERROR);
    assert_eq!(unsafe { r.lib.fmi2FreeFMUstate(r.c, &mut state) }, OK);
}

#[test]
fn model_exchange_gives_the_co_simulation_road_at_the_same_distance() {
    let cs = started("road-cs");
    let me = Raw::new_model_exchange("Road", "road-me");
    me.setup(None);
    assert_eq!(set_integer(&me, "seed", 7), OK);
    assert_eq!(me.set(&["start.distance", "iso8608.length"], &[3.0, 500.0]), OK);
    me.enter_init();
    me.exit_init();
    assert_eq!(unsafe { me.lib.fmi2EnterContinuousTimeMode(me.c) }, OK);
    for k in 0..40 {
        assert_eq!(cs.step(k as f64 * 0.01, 0.01), OK);
        let distance = cs.get(&["distance"]);
        assert_eq!(unsafe { me.lib.fmi2SetContinuousStates(me.c, distance.as_ptr(), 1) }, OK);
        assert_eq!(me.get(&OUTPUTS), cs.get(&OUTPUTS));
        let mut rate = [0.0];
        assert_eq!(unsafe { me.lib.fmi2GetDerivatives(me.c, rate.as_mut_ptr(), 1) }, OK);
        assert_eq!(rate[0], 50.0 / 3.6);
    }
}

#[test]
fn directional_derivatives_are_the_profile_slopes() {
    let r = Raw::new_model_exchange("Road", "road-partials");
    r.setup(None);
    assert_eq!(set_integer(&r, "profile", 1), OK);
    r.enter_init();
    r.exit_init();
    assert_eq!(unsafe { r.lib.fmi2EnterContinuousTimeMode(r.c) }, OK);
    let (amplitude, k, speed) = (0.01, 2.0 * std::f64::consts::PI / 6.0, 50.0 / 3.6);
    for s in [0.3, 1.7, 4.2] {
        assert_eq!(unsafe { r.lib.fmi2SetContinuousStates(r.c, [s].as_ptr(), 1) }, OK);
        let partial = |unknown: &str, known: &str| {
            let mut value = [f64::NAN];
            let status = unsafe {
                r.lib.fmi2GetDirectionalDerivative(
                    r.c,
                    [r.vr(unknown)].as_ptr(),
                    1,
                    [r.vr(known)].as_ptr(),
                    1,
                    [1.0].as_ptr(),
                    value.as_mut_ptr(),
                )
            };
            assert_eq!(status, OK);
            value[0]
        };
        // z = A sin(k s), v = A k cos(k s) V.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs().max(1e-3);
        assert!(close(partial("front.left.z", "distance"), amplitude * k * (k * s).cos()));
        assert!(close(partial("front.left.v", "distance"), -amplitude * k * k * (k * s).sin() * speed));
        assert!(close(partial("front.left.v", "vehicle.speed"), amplitude * k * (k * s).cos()));
        assert_eq!(partial("front.left.z", "vehicle.speed"), 0.0);
        assert_eq!(partial("der(distance)", "vehicle.speed"), 1.0);
    }
}

#[test]
fn rejected_calls_change_nothing() {
    let (a, b) = (started("road-abused"), started("road-clean"));
    assert_eq!(a.set(&["vehicle.speed"], &[-2.0]), ERROR);
    assert!(last_message(&a.name).contains("vehicle.speed = -2 is not physical"));
    // All or nothing: the valid value beside the refused one is not taken either.
    assert_eq!(a.set(&["vehicle.speed", "vehicle.speed"], &[5.0, f64::NAN]), ERROR);
    assert_eq!(set_integer(&a, "tracks", 2), ERROR);
    assert!(last_message(&a.name).contains("fixed parameter"));
    assert_eq!(set_string(&a, "file", "missing.csv"), ERROR);
    // A slope that would take the speed below zero within the step.
    let speed = a.vr("vehicle.speed");
    assert_eq!(unsafe { a.lib.fmi2SetRealInputDerivatives(a.c, [speed].as_ptr(), 1, [1].as_ptr(), [-1000.0].as_ptr()) }, OK);
    assert_eq!(a.step(0.0, 0.1), ERROR);
    assert!(last_message(&a.name).contains("would fall to"), "{:?}", messages(&a.name));
    assert_eq!(unsafe { a.lib.fmi2SetRealInputDerivatives(a.c, [speed].as_ptr(), 1, [1].as_ptr(), [0.0].as_ptr()) }, OK);
    assert_eq!(run(&a, 0.0, 30), run(&b, 0.0, 30));
}

#[test]
fn integer_and_string_parameters_are_checked_before_initialization() {
    let r = Raw::new("Road", "road-parameters");
    r.setup(None);
    for (name, value, message) in
        [("profile", 5, "profile = 5 is not one of 0 to 4"), ("iso8608.class", 0, "iso8608.class = 0"), ("tracks", 4, "tracks = 4")]
    {
        assert_eq!(set_integer(&r, name, value), ERROR);
        assert!(last_message(&r.name).contains(message), "{:?}", messages(&r.name));
    }
    assert_eq!(set_integer(&r, "seed", -12345), OK);
    assert_eq!(set_string(&r, "file", "/no/such/profile.crg"), ERROR);
    assert!(last_message(&r.name).contains("/no/such/profile.crg"));
    assert_eq!(r.set(&["iso8608.spacing"], &[0.5]), OK);
    r.enter_init();
    assert_eq!(unsafe { r.lib.fmi2ExitInitializationMode(r.c) }, ERROR);
    assert!(last_message(&r.name).contains("needs iso8608.spacing below"));
}

/// A random road too long for its grid is a flat road while initialization reads it (the
/// parameters are checked together only at its end, where it is refused), not a grid of
/// 2^64 points.
#[test]
fn a_road_too_long_to_sample_reads_flat_during_initialization() {
    let r = Raw::new("Road", "road-too-long");
    r.setup(None);
    assert_eq!(set_integer(&r, "profile", 2), OK);
    assert_eq!(r.set(&["iso8608.length"], &[1e300]), OK);
    r.enter_init();
    assert_eq!(r.get(&OUTPUTS[..4]), [0.0; 4]);
    assert_eq!(unsafe { r.lib.fmi2ExitInitializationMode(r.c) }, ERROR);
    assert!(last_message(&r.name).contains("samples exceeds 16777216"), "{:?}", messages(&r.name));
}

/// The road heights of a started ISO 8608 road, bit for bit.
fn iso_heights(name: &str, class: i32, gd0: f64) -> Vec<u64> {
    let r = Raw::new("Road", name);
    r.setup(None);
    assert_eq!(set_integer(&r, "profile", 2), OK);
    assert_eq!(set_integer(&r, "iso8608.class", class), OK);
    assert_eq!(r.set(&["iso8608.Gd0", "iso8608.length", "vehicle.speed"], &[gd0, 200.0, 20.0]), OK);
    r.enter_init();
    r.exit_init();
    (0..20)
        .flat_map(|k| {
            assert_eq!(r.step(k as f64 * 0.05, 0.05), OK);
            r.get(&OUTPUTS[..4]).into_iter().map(f64::to_bits)
        })
        .collect()
}

#[test]
fn each_iso8608_class_is_the_geometric_mean_of_its_table_row() {
    let reference = reference("Road");
    let classes = reference["classes"].as_table().unwrap();
    assert_eq!(classes.len(), 8);
    for (k, (name, row)) in classes.iter().enumerate() {
        let row: Vec<f64> = row.as_array().unwrap().iter().map(|x| x.as_integer().unwrap() as f64).collect();
        // The class (Gd0 = 0 lets it decide) gives the same road as its mean given explicitly.
        let by_class = iso_heights(&format!("class-{name}"), k as i32 + 1, 0.0);
        assert_eq!(by_class, iso_heights(&format!("gd0-{name}"), 1, row[1] * 1e-6), "class {name}");
        assert!(by_class.iter().any(|&h| f64::from_bits(h) != 0.0));
    }
}
