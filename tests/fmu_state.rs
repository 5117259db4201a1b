//! FMU states through the packaged binaries: restoring and re-running is bit-identical, also in
//! a fresh instance from serialized bytes; truncated, corrupted, foreign and random blobs are
//! refused with a reason and change nothing; and property tests throw mutated and random bytes
//! at fmi2DeSerializeFMUstate, sealed or damaged inside a right seal.

mod common;

use common::fuzz::{Blobs, FmuState, deserialization_survives, mutated};
use common::*;
use fmi_sys::fmi2 as sys;

/// A started instance with inputs and an input slope set, so every part of the state matters.
fn running(model: &'static str, name: &str) -> Raw {
    let r = Raw::new(model, name);
    r.setup(Some(50.0));
    assert_eq!(r.set(&["start.body.z", "rayleigh.beta", "body.mass"], &[0.02, 0.03, 700.0]), OK);
    r.enter_init();
    r.exit_init();
    r
}

/// Steps with a road that moves, and every output after each step.
fn run(r: &Raw, t0: f64, steps: usize) -> Vec<Vec<u64>> {
    let road = r.vr(&first_road(r.model));
    (0..steps)
        .map(|k| {
            let t = t0 + k as f64 * 0.005;
            assert_eq!(unsafe { r.lib.fmi2SetReal(r.c, [road].as_ptr(), 1, [0.01 * (3.0 * t).sin()].as_ptr()) }, OK);
            let slope = 0.03 * (3.0 * t).cos();
            assert_eq!(unsafe { r.lib.fmi2SetRealInputDerivatives(r.c, [road].as_ptr(), 1, [1].as_ptr(), [slope].as_ptr()) }, OK);
            assert_eq!(r.step(t, 0.005), OK, "{:?}", messages(&r.name));
            r.outputs().iter().map(|v| v.to_bits()).collect()
        })
        .collect()
}

fn save(r: &Raw) -> sys::fmi2FMUstate {
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { r.lib.fmi2GetFMUstate(r.c, &mut state) }, OK);
    assert!(!state.is_null());
    state
}

fn serialize(r: &Raw, state: sys::fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(unsafe { r.lib.fmi2SerializedFMUstateSize(r.c, state, &mut size) }, OK);
    let mut bytes = vec![0u8; size];
    assert_eq!(unsafe { r.lib.fmi2SerializeFMUstate(r.c, state, bytes.as_mut_ptr().cast(), size) }, OK);
    bytes
}

fn deserialize(r: &Raw, bytes: &[u8]) -> (sys::fmi2Status, sys::fmi2FMUstate) {
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    let status = unsafe { r.lib.fmi2DeSerializeFMUstate(r.c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
    (status, state)
}

fn free(r: &Raw, mut state: sys::fmi2FMUstate) {
    assert_eq!(unsafe { r.lib.fmi2FreeFMUstate(r.c, &mut state) }, OK);
    assert!(state.is_null());
}

#[test]
fn restoring_a_state_replays_bit_for_bit() {
    for model in models() {
        let r = running(model, &format!("replay-{model}"));
        run(&r, 0.0, 40);
        // Saved with an input slope pending: the first step after restoring must use it.
        let road = [r.vr(&first_road(model))];
        assert_eq!(unsafe { r.lib.fmi2SetRealInputDerivatives(r.c, road.as_ptr(), 1, [1].as_ptr(), [0.7].as_ptr()) }, OK);
        let state = save(&r);
        let continue_run = |x: &Raw| {
            assert_eq!(x.step(0.2, 0.005), OK);
            let mut bits = vec![x.outputs().iter().map(|v| v.to_bits()).collect::<Vec<_>>()];
            bits.extend(run(x, 0.205, 60));
            bits
        };
        let first = continue_run(&r);
        assert_eq!(unsafe { r.lib.fmi2SetFMUstate(r.c, state) }, OK);
        assert_eq!(continue_run(&r), first, "{model}: replay differs");
        // Into a fresh instance, through bytes.
        let bytes = serialize(&r, state);
        free(&r, state);
        let fresh = Raw::new(model, &format!("fresh-{model}"));
        let (status, restored) = deserialize(&fresh, &bytes);
        assert_eq!(status, OK, "{:?}", messages(&fresh.name));
        assert_eq!(unsafe { fresh.lib.fmi2SetFMUstate(fresh.c, restored) }, OK);
        assert_eq!(fresh.get(&["body.mass", "rayleigh.beta", "start.body.z"]), [700.0, 0.03, 0.02]);
        assert_eq!(continue_run(&fresh), first, "{model}: restored in a fresh instance differs");
        // The same state serializes to the same bytes.
        let again = save(&fresh);
        assert_eq!(unsafe { fresh.lib.fmi2SetFMUstate(fresh.c, restored) }, OK);
        let replayed = save(&fresh);
        assert_eq!(serialize(&fresh, replayed), bytes);
        for s in [again, restored, replayed] {
            free(&fresh, s);
        }
    }
}

#[test]
fn get_fmu_state_overwrites_a_state_it_is_given() {
    let r = running("HalfCar", "overwrite");
    let state = save(&r);
    run(&r, 0.0, 10);
    let mut same = state;
    assert_eq!(unsafe { r.lib.fmi2GetFMUstate(r.c, &mut same) }, OK);
    assert_eq!(same, state);
    let after = run(&r, 0.05, 5);
    assert_eq!(unsafe { r.lib.fmi2SetFMUstate(r.c, state) }, OK);
    assert_eq!(run(&r, 0.05, 5), after);
    free(&r, state);
}

#[test]
fn bad_blobs_are_refused_and_change_nothing() {
    let r = running("BicycleCar", "bad-blobs");
    let twin = running("BicycleCar", "bad-blobs-twin");
    run(&r, 0.0, 10);
    run(&twin, 0.0, 10);
    let state = save(&r);
    let bytes = serialize(&r, state);
    free(&r, state);
    let mut corrupted = bytes.clone();
    corrupted[bytes.len() / 2] ^= 0x10;
    let mut bad_version = bytes.clone();
    bad_version[8] = 9;
    let foreign = {
        let other = running("HalfCar", "foreign");
        let s = save(&other);
        let b = serialize(&other, s);
        free(&other, s);
        b
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("empty", Vec::new(), "truncated"),
        ("truncated", bytes[..bytes.len() - 9].to_vec(), "truncated or padded"),
        ("padded", [bytes.clone(), vec![0]].concat(), "truncated or padded"),
        ("corrupted", corrupted, "checksum"),
        ("version", bad_version, "version 9 is not supported"),
        ("foreign", foreign, "belongs to another model"),
        ("random", (0..300u32).map(|i| (i.wrapping_mul(2654435761) >> 13) as u8).collect(), "wrong magic tag"),
    ];
    for (what, blob, why) in cases {
        let (status, state) = deserialize(&r, &blob);
        assert_eq!(status, ERROR, "{what}");
        assert!(state.is_null(), "{what}: a state was made");
        let message = last_message(&r.name);
        assert!(message.contains(why), "{what}: {message:?}");
    }
    // A state of another interface is refused too.
    let me = Raw::new_model_exchange("BicycleCar", "bad-blobs-me");
    let (status, _) = deserialize(&me, &bytes);
    assert_eq!(status, ERROR);
    assert!(last_message(&me.name).contains("saved by a CoSimulation instance"));
    // NULL and foreign pointers as states.
    assert_eq!(unsafe { r.lib.fmi2SetFMUstate(r.c, std::ptr::null_mut()) }, ERROR);
    let mut garbage = [0u64; 8];
    assert_eq!(unsafe { r.lib.fmi2SetFMUstate(r.c, garbage.as_mut_ptr().cast()) }, ERROR);
    assert!(last_message(&r.name).contains("not one this FMU made"));
    assert_eq!(run(&r, 0.05, 20), run(&twin, 0.05, 20));
}

/// FMI 2.0's share of the deserialization fuzzer.
impl Blobs for Raw {
    fn deserialize(&self, bytes: &[u8]) -> (u32, FmuState) {
        deserialize(self, bytes)
    }

    fn carry_on(&self) -> Vec<Vec<u64>> {
        run(self, 0.025, 20)
    }
}

#[test]
fn deserialization_survives_mutated_and_random_bytes() {
    let r = running("QuarterCar2DOF", "fuzz");
    let twin = running("QuarterCar2DOF", "fuzz-twin");
    run(&r, 0.0, 5);
    run(&twin, 0.0, 5);
    let state = save(&r);
    let valid = serialize(&r, state);
    free(&r, state);
    deserialization_survives(&r, &twin, &valid, 2024, 200_000);
}

/// `valid` with its payload damaged as [`mutated`] damages a blob, and sealed again with a right
/// CRC-32 (the layout of crates/runtime/src/fmu/state.rs): the damage reaches the payload's
/// reader instead of stopping at the seal.
fn resealed(valid: &[u8], rng: &mut Lcg, case: usize) -> Vec<u8> {
    let guid_length = u32::from_le_bytes(valid[12..16].try_into().unwrap()) as usize;
    let payload_at = 16 + guid_length + 8;
    let payload = mutated(&valid[payload_at..valid.len() - 4], rng, case);
    let mut blob = valid[..payload_at - 8].to_vec();
    blob.extend((payload.len() as u64).to_le_bytes());
    blob.extend(&payload);
    blob.extend(crc32fast::hash(&blob).to_le_bytes());
    blob
}

#[test]
fn damaged_payloads_of_nonlinear_units_are_refused_or_restore_an_instance_that_still_answers() {
    // Each payload that reads rebuilds the unit at its parameters: 600 cases take 20 s.
    const CASES: usize = 600;
    for model in ["QuarterCarNonlinear", "FullCarNonlinear"] {
        let r = running(model, &format!("reseal-{model}"));
        let twin = running(model, &format!("reseal-twin-{model}"));
        run(&r, 0.0, 5);
        run(&twin, 0.0, 5);
        let state = save(&r);
        let valid = serialize(&r, state);
        let mut rng = Lcg(29);
        let (mut accepted, mut stepped) = (0, 0);
        for case in 0..CASES {
            let (status, restored) = deserialize(&r, &resealed(&valid, &mut rng, case));
            if status != OK {
                assert_eq!(status, ERROR);
                assert!(restored.is_null());
                continue;
            }
            // A payload that still reads (a changed number, say) is a state: set, it steps or
            // refuses the step with a reason, and never takes the process down.
            accepted += 1;
            if unsafe { r.lib.fmi2SetFMUstate(r.c, restored) } == OK {
                // At the saved time; a payload whose time was changed is refused the step.
                let status = r.step(0.025, 0.005);
                assert!([OK, ERROR, DISCARD].contains(&status));
                stepped += (status == OK) as usize;
            }
            free(&r, restored);
            assert_eq!(unsafe { r.lib.fmi2SetFMUstate(r.c, state) }, OK, "{:?}", messages(&r.name));
        }
        println!("{model}: {accepted} of {CASES} damaged payloads read, {stepped} of them stepped");
        assert!(accepted > 0, "no damaged payload got past the reader: the test reached only its checks");
        free(&r, state);
        assert_eq!(run(&r, 0.025, 20), run(&twin, 0.025, 20));
    }
}
