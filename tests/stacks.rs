//! Every FMU entry point works on a small thread stack, as importers run FMUs on worker threads:
//! each call of every unit, both editions and both interfaces, runs on a 256 KiB stack of the
//! test's own memory under a guard page (an overflow kills the test process, as it would an
//! importer), and the depth each call reached is measured from the pattern the stack was filled
//! with. The figures print as a table (`cargo test --test stacks -- --nocapture`).

mod common;

use std::ffi::{CString, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind, resume_unwind};

use common::fmi3::*;
use common::*;
use fmi_sys::fmi2 as sys;
use ridefmu_runtime::fmu::{Causality, Table, Type};

/// The stack an entry point must work on (glibc's static TLS and thread descriptor take the
/// top of it, as they do of any thread's).
const STACK: usize = 256 * 1024;
const PATTERN: u8 = 0xA5;

/// Runs `f` on a thread with a [`STACK`]-byte stack of mapped memory over a guard page, filled
/// with [`PATTERN`] first; returns what `f` returned and the bytes of the stack it touched.
fn on_small_stack<F: FnOnce() -> R, R>(f: F) -> (R, usize) {
    struct Job<F, R> {
        f: Option<F>,
        result: Option<std::thread::Result<R>>,
    }
    extern "C" fn run<F: FnOnce() -> R, R>(job: *mut c_void) -> *mut c_void {
        // SAFETY: `job` is the `Job` below, alive until the thread is joined.
        let job = unsafe { &mut *job.cast::<Job<F, R>>() };
        let f = job.f.take().expect("run once");
        job.result = Some(catch_unwind(AssertUnwindSafe(f)));
        std::ptr::null_mut()
    }
    // SAFETY: the mapping outlives the thread, which is joined before it is unmapped; the job
    // is only touched by the thread between create and join.
    unsafe {
        let page = libc::sysconf(libc::_SC_PAGESIZE) as usize;
        let flags = libc::MAP_PRIVATE | libc::MAP_ANONYMOUS | libc::MAP_STACK;
        let base = libc::mmap(std::ptr::null_mut(), page + STACK, libc::PROT_READ | libc::PROT_WRITE, flags, -1, 0);
        assert_ne!(base, libc::MAP_FAILED);
        assert_eq!(libc::mprotect(base, page, libc::PROT_NONE), 0);
        let stack = base.cast::<u8>().add(page);
        std::ptr::write_bytes(stack, PATTERN, STACK);
        let mut attr: libc::pthread_attr_t = std::mem::zeroed();
        assert_eq!(libc::pthread_attr_init(&mut attr), 0);
        assert_eq!(libc::pthread_attr_setstack(&mut attr, stack.cast(), STACK), 0);
        let mut job = Job { f: Some(f), result: None };
        let mut thread: libc::pthread_t = 0;
        let job_pointer = (&raw mut job).cast::<c_void>();
        assert_eq!(libc::pthread_create(&mut thread, &attr, run::<F, R>, job_pointer), 0);
        assert_eq!(libc::pthread_join(thread, std::ptr::null_mut()), 0);
        libc::pthread_attr_destroy(&mut attr);
        let untouched = std::slice::from_raw_parts(stack, STACK).iter().position(|&b| b != PATTERN).unwrap_or(STACK);
        libc::munmap(base, page + STACK);
        match job.result.expect("the thread ran") {
            Ok(r) => (r, STACK - untouched),
            Err(panic) => resume_unwind(panic),
        }
    }
}

/// The deepest stack each entry point reached, over every unit and interface.
#[derive(Default)]
struct Depths(Vec<(String, usize, String)>);

impl Depths {
    /// Calls `f` on a small stack, keeps its depth under `entry` for `unit`, and returns its status.
    fn call<R>(&mut self, unit: &str, entry: &str, f: impl FnOnce() -> R) -> R {
        let (r, used) = on_small_stack(f);
        match self.0.iter_mut().find(|(e, _, _)| e == entry) {
            Some(row) if row.1 < used => *row = (entry.to_string(), used, unit.to_string()),
            Some(_) => {}
            None => self.0.push((entry.to_string(), used, unit.to_string())),
        }
        r
    }

    fn print(&self) {
        println!("{:<36} {:>9}  deepest for", "entry point", "stack (B)");
        for (entry, used, unit) in &self.0 {
            println!("{entry:<36} {used:>9}  {unit}");
        }
    }
}

/// Every unit the FMUs are made of: the cars (shipped and examples), the road, the controller.
fn units() -> Vec<&'static str> {
    models().into_iter().chain(["Road", "SuspensionController"]).collect()
}

/// The unit's Real inputs, each at a value that makes a car's first step move (and a nonlinear
/// one cross its kinks: a 0.1 m step of the road engages bump stops and lifts wheels).
fn inputs(table: &Table) -> (Vec<u32>, Vec<f64>) {
    let vrs: Vec<u32> = (0..table.variables.len() as u32)
        .filter(|&v| table.variables[v as usize].causality == Causality::Input && table.slots[v as usize].ty == Type::Real)
        .collect();
    let values = vec![0.1; vrs.len()];
    (vrs, values)
}

fn outputs(table: &Table) -> Vec<u32> {
    (0..table.variables.len() as u32).filter(|&v| table.variables[v as usize].causality == Causality::Output).collect()
}

/// A handle the small-stack thread uses while its creator waits.
struct Shared<T>(T);
unsafe impl<T> Send for Shared<T> {}

fn fmi2(d: &mut Depths, unit: &'static str, co_simulation: bool) {
    let table = table(unit);
    let lib = unsafe { sys::Fmi2Binding::new(binary(unit)) }.expect("the FMU binary loads");
    let callbacks = callbacks();
    let (name, guid, location) =
        (CString::new(format!("{unit}-small-stack")).unwrap(), CString::new(guid(unit)).unwrap(), resource_location(unit));
    let kind = if co_simulation { sys::fmi2Type_fmi2CoSimulation } else { sys::fmi2Type_fmi2ModelExchange };
    let suffix = if co_simulation { "" } else { " (ME)" };
    let c = d.call(unit, &format!("fmi2Instantiate{suffix}"), || {
        Shared(unsafe { lib.fmi2Instantiate(name.as_ptr(), kind, guid.as_ptr(), location.as_ptr(), &*callbacks, 0, 0) })
    });
    let c = c.0;
    assert!(!c.is_null(), "{unit}: {:?}", messages(name.to_str().unwrap()));
    let ok = |entry: &str, status: sys::fmi2Status| assert_eq!(status, OK, "{unit} {entry}: {:?}", messages(name.to_str().unwrap()));
    let (vrs, values) = inputs(&table);
    let outs = outputs(&table);
    let mut out = vec![0.0; outs.len()];
    ok("setup", d.call(unit, "fmi2SetupExperiment", || unsafe { lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) }));
    ok("enter", d.call(unit, "fmi2EnterInitializationMode", || unsafe { lib.fmi2EnterInitializationMode(c) }));
    ok("exit", d.call(unit, "fmi2ExitInitializationMode", || unsafe { lib.fmi2ExitInitializationMode(c) }));
    ok("set", d.call(unit, "fmi2SetReal", || unsafe { lib.fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }));
    if co_simulation {
        let mut t = 0.0;
        for h in [1e-3, 0.05] {
            ok("step", d.call(unit, "fmi2DoStep (first of its size)", || unsafe { lib.fmi2DoStep(c, t, h, 1) }));
            t += h;
        }
    } else {
        let (nx, nz) = (table.states.len(), table.event_indicators());
        let (mut x, mut dx, mut z) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nz]);
        let mut info = sys::fmi2EventInfo::default();
        ok("new", d.call(unit, "fmi2NewDiscreteStates", || unsafe { lib.fmi2NewDiscreteStates(c, &mut info) }));
        ok("continuous", d.call(unit, "fmi2EnterContinuousTimeMode", || unsafe { lib.fmi2EnterContinuousTimeMode(c) }));
        ok("time", d.call(unit, "fmi2SetTime", || unsafe { lib.fmi2SetTime(c, 0.01) }));
        ok("x", d.call(unit, "fmi2GetContinuousStates", || unsafe { lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), nx) }));
        ok("set x", d.call(unit, "fmi2SetContinuousStates", || unsafe { lib.fmi2SetContinuousStates(c, x.as_ptr(), nx) }));
        ok("dx", d.call(unit, "fmi2GetDerivatives", || unsafe { lib.fmi2GetDerivatives(c, dx.as_mut_ptr(), nx) }));
        ok("z", d.call(unit, "fmi2GetEventIndicators", || unsafe { lib.fmi2GetEventIndicators(c, z.as_mut_ptr(), nz) }));
        let (mut enter, mut terminate) = (0, 0);
        ok(
            "completed",
            d.call(unit, "fmi2CompletedIntegratorStep", || unsafe { lib.fmi2CompletedIntegratorStep(c, 1, &mut enter, &mut terminate) }),
        );
    }
    ok("get", d.call(unit, "fmi2GetReal", || unsafe { lib.fmi2GetReal(c, outs.as_ptr(), outs.len(), out.as_mut_ptr()) }));
    let mut state: sys::fmi2FMUstate = std::ptr::null_mut();
    ok("state", d.call(unit, "fmi2GetFMUstate", || unsafe { lib.fmi2GetFMUstate(c, &mut state) }));
    let mut size = 0;
    ok("size", d.call(unit, "fmi2SerializedFMUstateSize", || unsafe { lib.fmi2SerializedFMUstateSize(c, state, &mut size) }));
    let mut bytes = vec![0 as std::ffi::c_char; size];
    ok("serialize", d.call(unit, "fmi2SerializeFMUstate", || unsafe { lib.fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr(), size) }));
    let mut restored: sys::fmi2FMUstate = std::ptr::null_mut();
    ok(
        "deserialize",
        d.call(unit, "fmi2DeSerializeFMUstate", || unsafe { lib.fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut restored) }),
    );
    ok("restore", d.call(unit, "fmi2SetFMUstate", || unsafe { lib.fmi2SetFMUstate(c, restored) }));
    for s in [&mut state, &mut restored] {
        ok("free state", d.call(unit, "fmi2FreeFMUstate", || unsafe { lib.fmi2FreeFMUstate(c, s) }));
    }
    ok("reset", d.call(unit, "fmi2Reset", || unsafe { lib.fmi2Reset(c) }));
    d.call(unit, "fmi2FreeInstance", || unsafe { lib.fmi2FreeInstance(c) });
}

fn fmi3(d: &mut Depths, unit: &'static str, co_simulation: bool) {
    let table = table(unit);
    let lib = unsafe { sys3::Fmi3Binding::new(binary3(unit)) }.expect("the FMI 3.0 binary loads");
    let instance = format!("{unit}-small-stack-3");
    let (name, token, path) = (CString::new(instance.clone()).unwrap(), CString::new(token(unit)).unwrap(), resource_path(unit));
    let env = Shared(environment(&instance, std::ptr::null_mut()));
    let instantiated = if co_simulation {
        d.call(unit, "fmi3InstantiateCoSimulation", || {
            let env = &env;
            Shared(unsafe {
                lib.fmi3InstantiateCoSimulation(
                    name.as_ptr(),
                    token.as_ptr(),
                    path.as_ptr(),
                    false,
                    true,
                    false,
                    false,
                    std::ptr::null(),
                    0,
                    env.0,
                    Some(logger),
                    None,
                )
            })
        })
    } else {
        d.call(unit, "fmi3InstantiateModelExchange", || {
            let env = &env;
            Shared(unsafe {
                lib.fmi3InstantiateModelExchange(name.as_ptr(), token.as_ptr(), path.as_ptr(), false, true, env.0, Some(logger))
            })
        })
    };
    let c = instantiated.0;
    assert!(!c.is_null(), "{unit}: {:?}", messages3(&instance));
    let ok = |entry: &str, status: sys3::fmi3Status| assert_eq!(status, OK3, "{unit} {entry}: {:?}", messages3(&instance));
    let (vrs, values) = inputs(&table);
    let outs = outputs(&table);
    let mut out = vec![0.0; outs.len()];
    ok("enter", d.call(unit, "fmi3EnterInitializationMode", || unsafe { lib.fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0) }));
    ok("exit", d.call(unit, "fmi3ExitInitializationMode", || unsafe { lib.fmi3ExitInitializationMode(c) }));
    if co_simulation {
        ok(
            "set",
            d.call(unit, "fmi3SetFloat64", || unsafe { lib.fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }),
        );
        let mut t = 0.0;
        for h in [1e-3, 0.05] {
            let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
            ok(
                "step",
                d.call(unit, "fmi3DoStep (first of its size)", || unsafe {
                    lib.fmi3DoStep(c, t, h, true, &mut event, &mut terminate, &mut early, &mut last)
                }),
            );
            t += h;
        }
    } else {
        fmi3_model_exchange(d, unit, &lib, c, &table, &ok);
    }
    ok("get", d.call(unit, "fmi3GetFloat64", || unsafe { lib.fmi3GetFloat64(c, outs.as_ptr(), outs.len(), out.as_mut_ptr(), out.len()) }));
    let mut state: sys3::fmi3FMUState = std::ptr::null_mut();
    ok("state", d.call(unit, "fmi3GetFMUState", || unsafe { lib.fmi3GetFMUState(c, &mut state) }));
    let mut size = 0;
    ok("size", d.call(unit, "fmi3SerializedFMUStateSize", || unsafe { lib.fmi3SerializedFMUStateSize(c, state, &mut size) }));
    let mut bytes = vec![0u8; size];
    ok("serialize", d.call(unit, "fmi3SerializeFMUState", || unsafe { lib.fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size) }));
    let mut restored: sys3::fmi3FMUState = std::ptr::null_mut();
    ok(
        "deserialize",
        d.call(unit, "fmi3DeserializeFMUState", || unsafe { lib.fmi3DeserializeFMUState(c, bytes.as_ptr(), size, &mut restored) }),
    );
    ok("restore", d.call(unit, "fmi3SetFMUState", || unsafe { lib.fmi3SetFMUState(c, restored) }));
    for s in [&mut state, &mut restored] {
        ok("free state", d.call(unit, "fmi3FreeFMUState", || unsafe { lib.fmi3FreeFMUState(c, s) }));
    }
    ok("reset", d.call(unit, "fmi3Reset", || unsafe { lib.fmi3Reset(c) }));
    d.call(unit, "fmi3FreeInstance", || unsafe { lib.fmi3FreeInstance(c) });
}

#[test]
fn every_entry_point_of_every_unit_works_on_a_256_kib_stack() {
    capture_logs();
    let mut depths = Depths::default();
    for unit in units() {
        for co_simulation in [true, false] {
            fmi2(&mut depths, unit, co_simulation);
            fmi3(&mut depths, unit, co_simulation);
        }
    }
    depths.print();
}

/// The Model Exchange calls of an FMI 3.0 instance after initialization.
fn fmi3_model_exchange(
    d: &mut Depths,
    unit: &str,
    lib: &sys3::Fmi3Binding,
    c: sys3::fmi3Instance,
    table: &Table,
    ok: &dyn Fn(&str, sys3::fmi3Status),
) {
    let (vrs, values) = inputs(table);
    let (nx, nz) = (table.states.len(), table.event_indicators());
    let (mut x, mut dx, mut z) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nz]);
    let [mut update, mut terminate, mut nominals, mut values_changed, mut next_defined] = [false; 5];
    let mut next = 0.0;
    ok(
        "update",
        d.call(unit, "fmi3UpdateDiscreteStates", || unsafe {
            lib.fmi3UpdateDiscreteStates(c, &mut update, &mut terminate, &mut nominals, &mut values_changed, &mut next_defined, &mut next)
        }),
    );
    ok("continuous", d.call(unit, "fmi3EnterContinuousTimeMode", || unsafe { lib.fmi3EnterContinuousTimeMode(c) }));
    ok("set", d.call(unit, "fmi3SetFloat64", || unsafe { lib.fmi3SetFloat64(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len()) }));
    ok("time", d.call(unit, "fmi3SetTime", || unsafe { lib.fmi3SetTime(c, 0.01) }));
    ok("x", d.call(unit, "fmi3GetContinuousStates", || unsafe { lib.fmi3GetContinuousStates(c, x.as_mut_ptr(), nx) }));
    ok("set x", d.call(unit, "fmi3SetContinuousStates", || unsafe { lib.fmi3SetContinuousStates(c, x.as_ptr(), nx) }));
    ok(
        "dx",
        d.call(unit, "fmi3GetContinuousStateDerivatives", || unsafe { lib.fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), nx) }),
    );
    ok("z", d.call(unit, "fmi3GetEventIndicators", || unsafe { lib.fmi3GetEventIndicators(c, z.as_mut_ptr(), nz) }));
    let (mut enter, mut terminate) = (false, false);
    ok(
        "completed",
        d.call(unit, "fmi3CompletedIntegratorStep", || unsafe { lib.fmi3CompletedIntegratorStep(c, true, &mut enter, &mut terminate) }),
    );
}
