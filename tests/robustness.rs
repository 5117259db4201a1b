//! Abuse that never crashes: thousands of random FMI call sequences with random (also invalid)
//! arguments, each answer checked against the standard's calling-sequence tables as written
//! out here; threads; many instance lifetimes with flat memory; and valgrind memcheck.

mod common;

use std::ffi::CString;

use common::fuzz::{Answer, CallSequences, Draw, Mode, Mode::*, Saved, random_call_sequences};
use common::*;
use fmi_sys::fmi2 as sys;

/// FMI 2.0's share of the call-sequence fuzzer: its functions, their rules and its bindings.
impl CallSequences for Raw {
    const TAG: &'static str = "";

    fn new_instance(model: &'static str, name: &str, cs: bool) -> Raw {
        if cs { Raw::new(model, name) } else { Raw::new_model_exchange(model, name) }
    }

    /// From the standard's tables (§3.2.3, §4.2.4).
    fn allowed(function: &str, mode: Mode, cs: bool) -> bool {
        let any = true;
        match function {
            "SetDebugLogging" | "Reset" | "GetFMUstate" | "SetFMUstate" => any,
            "CancelStep" => false,
            "GetRealStatus" => cs && matches!(mode, Step | Terminated),
            "GetNominalsOfContinuousStates" => !cs && mode != Step,
            "SetupExperiment" | "EnterInitializationMode" => mode == Instantiated,
            "ExitInitializationMode" => mode == Initialization,
            "Terminate" => matches!(mode, Step | Event | Continuous),
            "GetReal" | "GetDirectionalDerivative" => mode != Instantiated,
            "SetReal" => mode != Terminated,
            "DoStep" => cs && mode == Step,
            "SetRealInputDerivatives" => cs && matches!(mode, Instantiated | Initialization | Step),
            "GetRealOutputDerivatives" => cs && matches!(mode, Step | Terminated),
            "EnterEventMode" | "SetTime" => !cs && matches!(mode, Event | Continuous),
            "NewDiscreteStates" | "EnterContinuousTimeMode" => !cs && mode == Event,
            "SetContinuousStates" | "CompletedIntegratorStep" => !cs && mode == Continuous,
            "GetDerivatives" | "GetContinuousStates" => !cs && matches!(mode, Initialization | Event | Continuous | Terminated),
            other => panic!("no rule for {other}"),
        }
    }

    fn random_call(&self, d: &mut Draw, saved: &mut Vec<Saved>) -> Answer {
        // One more than the continuous states, for calls given too many.
        let mut scratch = vec![0.0; table(self.model).states.len() + 1];
        match d.rng.below(27) {
            slot @ 0..14 => lifecycle_and_value_call(self, d, slot, &mut scratch),
            slot => model_exchange_and_state_call(self, d, saved, slot, &mut scratch),
        }
    }

    fn initialize(&self) {
        Raw::initialize(self);
    }

    fn set_road(&self, value: f64) -> u32 {
        self.set(&[&first_road(self.model)], &[value])
    }

    fn do_step(&self, t: f64, h: f64) -> u32 {
        Raw::step(self, t, h)
    }

    fn outputs(&self) -> Vec<f64> {
        Raw::outputs(self)
    }

    fn derivatives_at(&self, x: &[f64]) -> Vec<f64> {
        let mut dx = vec![0.0; x.len()];
        unsafe {
            assert_eq!(self.lib.fmi2EnterContinuousTimeMode(self.c), OK);
            assert_eq!(self.lib.fmi2SetContinuousStates(self.c, x.as_ptr(), x.len()), OK);
            assert_eq!(self.lib.fmi2GetDerivatives(self.c, dx.as_mut_ptr(), dx.len()), OK);
        }
        dx
    }
}

/// Slots 0 to 13 of [`Raw::random_call`]: setup, initialization, termination, values, steps.
fn lifecycle_and_value_call(r: &Raw, d: &mut Draw, slot: u64, scratch: &mut [f64]) -> Answer {
    let (lib, c, t) = (&r.lib, r.c, d.t);
    let (road, output) = (r.vr(&first_road(r.model)), r.vr("body.z"));
    unsafe {
        match slot {
            0 => {
                let category = CString::new(d.pick("logAll", "logNothing")).unwrap();
                let on = d.rng.below(2) as i32;
                d.stays("SetDebugLogging", d.valid, lib.fmi2SetDebugLogging(c, on, 1, [category.as_ptr()].as_ptr()))
            }
            1 => d.to("SetupExperiment", d.valid, d.mode, 0.0, lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, d.stop_time())),
            2 => d.to("EnterInitializationMode", true, Initialization, t, lib.fmi2EnterInitializationMode(c)),
            3 => d.to("ExitInitializationMode", true, d.after_initialization(), t, lib.fmi2ExitInitializationMode(c)),
            4 => d.to("Terminate", true, Terminated, t, lib.fmi2Terminate(c)),
            5 if d.rng.chance(20) => d.to("Reset", true, Instantiated, 0.0, lib.fmi2Reset(c)),
            5 | 6 => d.stays("GetReal", d.valid, lib.fmi2GetReal(c, [d.pick(output, 100_000)].as_ptr(), 1, scratch.as_mut_ptr())),
            7 | 8 => {
                let value = d.road_value();
                d.stays("SetReal", d.valid, lib.fmi2SetReal(c, [road].as_ptr(), 1, [value].as_ptr()))
            }
            9 => {
                let (at, h) = d.step();
                d.to("DoStep", d.valid, d.mode, t + h, lib.fmi2DoStep(c, at, h, 1))
            }
            10 => d.to("SetTime", d.valid, d.mode, d.new_time(), lib.fmi2SetTime(c, d.new_time())),
            11 => {
                let order = d.pick(1, 2);
                let status = lib.fmi2SetRealInputDerivatives(c, [road].as_ptr(), 1, [order].as_ptr(), [0.1].as_ptr());
                d.stays("SetRealInputDerivatives", d.valid, status)
            }
            12 => {
                let n = scratch.len() - 1;
                d.stays("SetContinuousStates", d.valid, lib.fmi2SetContinuousStates(c, scratch.as_ptr(), d.pick(n, n + 1)))
            }
            _ => {
                let order = d.derivative_order();
                let status = lib.fmi2GetRealOutputDerivatives(c, [output].as_ptr(), 1, [order].as_ptr(), scratch.as_mut_ptr());
                d.stays("GetRealOutputDerivatives", d.valid, status)
            }
        }
    }
}

/// Slots 14 to 26 of [`Raw::random_call`]: Model Exchange, FMU states, partial derivatives and
/// status queries.
fn model_exchange_and_state_call(r: &Raw, d: &mut Draw, saved: &mut Vec<Saved>, slot: u64, scratch: &mut [f64]) -> Answer {
    let (lib, c, t) = (&r.lib, r.c, d.t);
    let (road, output, mass) = (r.vr(&first_road(r.model)), r.vr("body.z"), r.vr("body.mass"));
    let n = scratch.len() - 1;
    unsafe {
        match slot {
            14 => d.to("EnterEventMode", true, Event, t, lib.fmi2EnterEventMode(c)),
            15 => d.to("EnterContinuousTimeMode", true, Continuous, t, lib.fmi2EnterContinuousTimeMode(c)),
            16 => d.stays("NewDiscreteStates", true, lib.fmi2NewDiscreteStates(c, &mut sys::fmi2EventInfo::default())),
            17 => d.stays("GetDerivatives", d.valid, lib.fmi2GetDerivatives(c, scratch.as_mut_ptr(), d.pick(n, n - 1))),
            18 => {
                let (mut enter, mut terminate) = (1, 1);
                d.stays("CompletedIntegratorStep", true, lib.fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate))
            }
            19 | 20 => {
                let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
                let status = lib.fmi2GetFMUstate(c, &mut state);
                d.saves("GetFMUstate", status, status == OK, state, saved)
            }
            21 if !saved.is_empty() => {
                let (state, saved_mode, saved_t) = d.saved_one(saved);
                d.to("SetFMUstate", true, saved_mode, saved_t, lib.fmi2SetFMUstate(c, state))
            }
            21 | 22 => {
                let known = d.pick(road, mass);
                let status =
                    lib.fmi2GetDirectionalDerivative(c, [output].as_ptr(), 1, [known].as_ptr(), 1, [1.0].as_ptr(), scratch.as_mut_ptr());
                d.stays("GetDirectionalDerivative", d.valid, status)
            }
            23 => d.stays("GetContinuousStates", true, lib.fmi2GetContinuousStates(c, scratch.as_mut_ptr(), n)),
            24 => {
                let mut time = 0.0;
                d.stays("GetRealStatus", true, lib.fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut time))
            }
            25 => d.stays("GetNominalsOfContinuousStates", true, lib.fmi2GetNominalsOfContinuousStates(c, scratch.as_mut_ptr(), n)),
            _ => d.stays("CancelStep", true, lib.fmi2CancelStep(c)),
        }
    }
}

#[test]
fn random_call_sequences_get_the_answers_of_the_standard() {
    assert_eq!(random_call_sequences::<Raw>(99, 2000), 80_000);
}

/// Every output of a CS run of `model` over a moving road, as bits.
fn trajectory(model: &'static str, name: &str, steps: usize) -> Vec<u64> {
    let r = Raw::new(model, name);
    r.initialize();
    let mut bits = Vec::with_capacity(steps * 20);
    let road = first_road(model);
    for k in 0..steps {
        let t = k as f64 * 0.002;
        assert_eq!(r.set(&[&road], &[0.01 * (7.0 * t).sin()]), OK);
        assert_eq!(r.step(t, 0.002), OK);
        bits.extend(r.outputs().iter().map(|v| v.to_bits()));
    }
    bits
}

#[test]
fn eight_threads_give_the_single_thread_results() {
    let models = models();
    let alone: Vec<Vec<u64>> = models.iter().map(|m| trajectory(m, &format!("alone-{m}"), 2000)).collect();
    let threads: Vec<_> = (0..8)
        .map(|k| {
            let models = models.clone();
            std::thread::spawn(move || {
                // Each thread runs every model, starting with a different one.
                (0..models.len())
                    .map(|i| {
                        let m = (i + k) % models.len();
                        (m, trajectory(models[m], &format!("thread-{k}-{m}"), 2000))
                    })
                    .collect::<Vec<_>>()
            })
        })
        .collect();
    for t in threads {
        for (m, bits) in t.join().expect("no thread panics") {
            assert!(bits == alone[m], "{} differs in a thread", models[m]);
        }
    }
}

fn resident_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4
}

/// Runs an ignored test of this binary alone in a child process (with the FMUs of this one).
fn run_alone(test: &str, wrapper: &[&str]) -> std::process::Output {
    let exe = std::env::current_exe().unwrap();
    let mut command = match wrapper.split_first() {
        Some((program, args)) => {
            let mut c = std::process::Command::new(program);
            c.args(args).arg(&exe);
            c
        }
        None => std::process::Command::new(&exe),
    };
    let output = command
        .args(["--ignored", "--exact", test, "--test-threads=1", "--nocapture"])
        .env("RIDEFMU_TEST_FMU_DIR", fmu_dir())
        .output()
        .expect("the test binary runs");
    assert!(
        String::from_utf8_lossy(&output.stdout).contains("1 passed"),
        "{test} did not pass:\n{}\n{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

#[test]
fn instance_lifetimes_leave_memory_flat() {
    // Alone, so that no other test's allocations move the process's resident memory.
    run_alone("memory_payload", &[]);
}

/// 10⁵ instantiate/step/free cycles in a loaded library, and load/unload cycles of the
/// library itself, with the resident memory measured around each.
#[test]
#[ignore = "run alone by instance_lifetimes_leave_memory_flat"]
fn memory_payload() {
    let r = Raw::new("HalfCar", "memory-probe");
    let guid = CString::new(guid("HalfCar")).unwrap();
    let location = resource_location("HalfCar");
    let callbacks = callbacks();
    let name = CString::new("cycle").unwrap();
    let road = r.vr("left.road.z");
    let cycle = |lib: &sys::Fmi2Binding, k: usize| unsafe {
        let c = lib.fmi2Instantiate(name.as_ptr(), sys::fmi2Type_fmi2CoSimulation, guid.as_ptr(), location.as_ptr(), &*callbacks, 0, 0);
        assert!(!c.is_null());
        assert_eq!(lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(lib.fmi2EnterInitializationMode(c), OK);
        assert_eq!(lib.fmi2ExitInitializationMode(c), OK);
        assert_eq!(lib.fmi2SetReal(c, [road].as_ptr(), 1, [0.001 * (k % 7) as f64].as_ptr()), OK);
        assert_eq!(lib.fmi2DoStep(c, 0.0, 0.001, 1), OK);
        let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(lib.fmi2GetFMUstate(c, &mut state), OK);
        assert_eq!(lib.fmi2FreeFMUstate(c, &mut state), OK);
        lib.fmi2FreeInstance(c);
    };
    for k in 0..2_000 {
        cycle(&r.lib, k);
    }
    let before = resident_kib();
    for k in 0..100_000 {
        cycle(&r.lib, k);
    }
    let grown = resident_kib().saturating_sub(before);
    // An instance with its matrices and step cache is over a kilobyte: a leak of one per cycle
    // would grow by 100 MB; allocator noise stays within a few hundred kB.
    assert!(grown < 2048, "resident memory grew by {grown} KiB over 100000 instance cycles");
    drop(r);

    // fmpy loads and unloads the library for every run: nothing may stay behind.
    let binary = binary("HalfCar");
    let load_cycle = |k: usize| {
        let lib = unsafe { sys::Fmi2Binding::new(&binary) }.unwrap();
        cycle(&lib, k);
    };
    for k in 0..50 {
        load_cycle(k);
    }
    let before = resident_kib();
    for k in 0..1_000 {
        load_cycle(k);
    }
    let grown = resident_kib().saturating_sub(before);
    // A loaded library's data is some 250 kB: a leak per load would grow by 250 MB.
    assert!(grown < 4096, "resident memory grew by {grown} KiB over 1000 library loads");
    println!("flat: {grown} KiB over 1000 loads");
}

/// Co-Simulation and Model Exchange runs with FMU states, for valgrind to watch; FMI 3.0 also
/// with intermediate updates, where the importer calls back into a step under way.
#[test]
#[ignore = "run under valgrind by valgrind_finds_no_leak_and_no_invalid_access"]
fn memcheck_payload() {
    for model in models() {
        let (r, feed) = common::fmi3::fed(model, &format!("memcheck3-{model}"));
        r.initialize();
        for k in 0..20 {
            *feed.ends.borrow_mut() = vec![0.001 * k as f64; feed.vrs.borrow().len()];
            assert_eq!(r.step(k as f64 * 0.01, 0.01).0, common::fmi3::OK3);
        }
        let state = r.get_state();
        let bytes = r.serialize(state);
        let (status, copy) = r.deserialize(&bytes);
        assert_eq!(status, common::fmi3::OK3);
        assert_eq!(r.deserialize(&bytes[..bytes.len() / 2]).0, common::fmi3::ERROR3);
        r.free_state(state);
        r.free_state(copy);
    }
    for model in models() {
        trajectory(model, &format!("memcheck-{model}"), 50);
        let me = Raw::new_model_exchange(model, &format!("memcheck-me-{model}"));
        me.initialize();
        let n = table(model).states.len();
        let mut dx = vec![0.0; n];
        unsafe {
            assert_eq!(me.lib.fmi2EnterContinuousTimeMode(me.c), OK);
            assert_eq!(me.lib.fmi2GetDerivatives(me.c, dx.as_mut_ptr(), n), OK);
            let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(me.lib.fmi2GetFMUstate(me.c, &mut state), OK);
            let mut size = 0;
            assert_eq!(me.lib.fmi2SerializedFMUstateSize(me.c, state, &mut size), OK);
            let mut bytes = vec![0u8; size];
            assert_eq!(me.lib.fmi2SerializeFMUstate(me.c, state, bytes.as_mut_ptr().cast(), size), OK);
            let mut copy: sys::fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(me.lib.fmi2DeSerializeFMUstate(me.c, bytes.as_ptr().cast(), size, &mut copy), OK);
            assert_eq!(me.lib.fmi2SetFMUstate(me.c, copy), OK);
            assert_eq!(me.lib.fmi2DeSerializeFMUstate(me.c, bytes.as_ptr().cast(), size / 2, &mut copy), ERROR);
            for mut s in [state, copy] {
                assert_eq!(me.lib.fmi2FreeFMUstate(me.c, &mut s), OK);
            }
        }
    }
}

#[test]
fn valgrind_finds_no_leak_and_no_invalid_access() {
    if std::process::Command::new("valgrind").arg("--version").output().is_err() {
        println!("skipped: valgrind is not installed (tools/test.sh installs it)");
        return;
    }
    let valgrind =
        ["valgrind", "--tool=memcheck", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect", "--error-exitcode=97", "-q"];
    let output = run_alone("memcheck_payload", &valgrind);
    assert!(output.status.success(), "valgrind reported problems:\n{}", String::from_utf8_lossy(&output.stderr));
}
