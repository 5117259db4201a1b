//! The fuzzers both FMI editions go through: random call sequences, each answer checked against
//! the standard's calling-sequence rules, and mutated or random bytes for deserialization. An
//! edition supplies what differs (its functions and their rules, how a call is made through its
//! raw bindings); the drivers here hold the rest, so both editions are held to the same checks.

use std::ffi::c_void;

use super::fmi3::{ERROR3, OK3, Raw3, messages3};
use super::{ERROR, Lcg, OK, Raw, messages, models, table};

// The drivers compare with one OK and one Error: both standards number their statuses alike.
const _: () = assert!(OK == OK3 && ERROR == ERROR3);

/// An FMU state of either edition (`fmi2FMUstate`, `fmi3FMUState`).
pub type FmuState = *mut c_void;

/// What both fuzzers need of an instance of either edition.
pub trait Fmi: Sized {
    /// FMI 3.0: a refused call leaves the instance Terminated; FMI 2.0: where it was.
    const ERROR_TERMINATES: bool;
    fn reset(&self) -> u32;
    fn free_state(&self, state: FmuState);
    fn messages(&self) -> Vec<String>;
}

impl Fmi for Raw {
    const ERROR_TERMINATES: bool = false;
    fn reset(&self) -> u32 {
        unsafe { self.lib.fmi2Reset(self.c) }
    }
    fn free_state(&self, mut state: FmuState) {
        assert_eq!(unsafe { self.lib.fmi2FreeFMUstate(self.c, &mut state) }, OK);
        assert!(state.is_null());
    }
    fn messages(&self) -> Vec<String> {
        messages(&self.name)
    }
}

impl Fmi for Raw3 {
    const ERROR_TERMINATES: bool = true;
    fn reset(&self) -> u32 {
        unsafe { self.lib.fmi3Reset(self.c) }
    }
    fn free_state(&self, state: FmuState) {
        Raw3::free_state(self, state);
    }
    fn messages(&self) -> Vec<String> {
        messages3(&self.name)
    }
}

// ---- Random call sequences ----------------------------------------------------------------

/// The states of the calling-sequence diagrams that a well-behaved synchronous FMU visits: the
/// same six in FMI 2.0 (§3.2.3, §4.2.4) and FMI 3.0 (§2.3, §3.2, §4.2). `Step` is FMI 2.0's
/// stepComplete and FMI 3.0's Step Mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    Instantiated,
    Initialization,
    Step,
    Event,
    Continuous,
    Terminated,
}

/// An FMU state saved during a sequence, with the calling-sequence state and time it was saved
/// in, which come back with it.
pub type Saved = (FmuState, Mode, f64);

/// One call of a sequence as it was made: the function (without its edition's prefix), whether
/// its arguments were valid, the state and time it leads to when accepted, and its status.
pub struct Answer {
    pub function: &'static str,
    pub valid: bool,
    pub next: Mode,
    pub next_t: f64,
    pub status: u32,
}

/// Where a sequence stands when a call is drawn, and the arguments the editions draw alike.
pub struct Draw<'a> {
    pub rng: &'a mut Lcg,
    /// Whether the call is to get valid arguments, where it has any.
    pub valid: bool,
    pub mode: Mode,
    pub t: f64,
    pub cs: bool,
}

impl Draw<'_> {
    /// The answer of a call that leads to `next` at `next_t` when accepted.
    pub fn to(&self, function: &'static str, valid: bool, next: Mode, next_t: f64, status: u32) -> Answer {
        Answer { function, valid, next, next_t, status }
    }

    /// The answer of a call that leaves state and time as they are.
    pub fn stays(&self, function: &'static str, valid: bool, status: u32) -> Answer {
        self.to(function, valid, self.mode, self.t, status)
    }

    /// Where leaving initialization leads.
    pub fn after_initialization(&self) -> Mode {
        if self.cs { Mode::Step } else { Mode::Event }
    }

    /// `valid` or else `invalid`, as the call is to have it.
    pub fn pick<T>(&self, valid: T, invalid: T) -> T {
        if self.valid { valid } else { invalid }
    }

    /// A stop time; an invalid one lies before the start.
    pub fn stop_time(&self) -> f64 {
        self.pick(1e6, -1.0)
    }

    /// A road elevation; an invalid one is not finite.
    pub fn road_value(&mut self) -> f64 {
        let value = 0.001 * self.rng.below(10) as f64;
        self.pick(value, f64::NAN)
    }

    /// A step's communication point and size; an invalid one starts away from the instance time.
    pub fn step(&mut self) -> (f64, f64) {
        let h = 0.001 * (1 + self.rng.below(20)) as f64;
        (self.pick(self.t, self.t + 1.0), h)
    }

    /// A new Model Exchange time; an invalid one is not finite.
    pub fn new_time(&self) -> f64 {
        self.pick(self.t + 0.01, f64::INFINITY)
    }

    /// An order of output derivatives; an invalid one is past the third.
    pub fn derivative_order(&mut self) -> i32 {
        let order = 1 + self.rng.below(3) as i32;
        self.pick(order, 9)
    }

    /// The answer of a call that saves an FMU state, which goes to `saved` when it was made.
    pub fn saves(&self, function: &'static str, status: u32, made: bool, state: FmuState, saved: &mut Vec<Saved>) -> Answer {
        if made {
            saved.push((state, self.mode, self.t));
        }
        self.stays(function, true, status)
    }

    /// A `saved` state for restoring, at random.
    pub fn saved_one(&mut self, saved: &[Saved]) -> Saved {
        saved[self.rng.below(saved.len() as u64) as usize]
    }
}

/// What an edition supplies to the call-sequence fuzzer.
pub trait CallSequences: Fmi {
    /// Tells the instance names of this edition apart.
    const TAG: &'static str;
    fn new_instance(model: &'static str, name: &str, cs: bool) -> Self;
    /// The reference model: where each function is allowed, from the standard's tables.
    fn allowed(function: &str, mode: Mode, cs: bool) -> bool;
    /// One random call, every function on every instance: a Model Exchange call on a
    /// Co-Simulation instance (and the reverse) is part of the abuse. FMU states it saves go
    /// to `saved`.
    fn random_call(&self, draw: &mut Draw, saved: &mut Vec<Saved>) -> Answer;
    /// Setup and initialization as a plain importer does it.
    fn initialize(&self);
    fn set_road(&self, value: f64) -> u32;
    fn do_step(&self, t: f64, h: f64) -> u32;
    fn outputs(&self) -> Vec<f64>;
    /// In Continuous-Time Mode, the derivatives at the continuous states `x`.
    fn derivatives_at(&self, x: &[f64]) -> Vec<f64>;
}

const CALLS_PER_SEQUENCE: usize = 40;

/// Runs `sequences` random call sequences over every model, two in three on Co-Simulation
/// instances, and checks each status against `allowed`; returns how many calls were made.
pub fn random_call_sequences<E: CallSequences>(seed: u64, sequences: usize) -> usize {
    let mut rng = Lcg(seed);
    let mut calls = 0;
    let models = models();
    for sequence in 0..sequences {
        let model = models[sequence % models.len()];
        let cs = sequence % 3 != 0;
        let x = E::new_instance(model, &format!("sequence{}-{sequence}", E::TAG), cs);
        let fresh = E::new_instance(model, &format!("fresh{}-{sequence}", E::TAG), cs);
        let mut saved = Vec::new();
        let (mut mode, mut t) = (Mode::Instantiated, 0.0);
        for _ in 0..CALLS_PER_SEQUENCE {
            let valid = rng.chance(75);
            let answer = x.random_call(&mut Draw { rng: &mut rng, valid, mode, t, cs }, &mut saved);
            let Answer { function, valid, .. } = answer;
            let expected = if E::allowed(function, mode, cs) && valid { OK } else { ERROR };
            let interface = if cs { "CS" } else { "ME" };
            assert_eq!(
                answer.status,
                expected,
                "sequence {sequence} ({model}, {interface}): {function} in {mode:?} with valid arguments {valid}: {:?}",
                x.messages().last()
            );
            if answer.status == OK {
                (mode, t) = (answer.next, answer.next_t);
            } else if E::ERROR_TERMINATES {
                mode = Mode::Terminated;
            }
            calls += 1;
        }
        for (state, _, _) in saved {
            x.free_state(state);
        }
        still_works(&x, &fresh, model, cs);
    }
    calls
}

/// After a sequence: reset, then the same initialization and use as a fresh instance must give
/// the same numbers bit for bit.
fn still_works<E: CallSequences>(x: &E, fresh: &E, model: &str, cs: bool) {
    let results: Vec<Vec<f64>> = [x, fresh]
        .into_iter()
        .map(|y| {
            assert_eq!(y.reset(), OK, "{:?}", y.messages());
            y.initialize();
            assert_eq!(y.set_road(0.01), OK);
            if cs {
                for k in 0..20 {
                    assert_eq!(y.do_step(k as f64 * 0.01, 0.01), OK);
                }
                y.outputs()
            } else {
                y.derivatives_at(&vec![0.003; table(model).states.len()])
            }
        })
        .collect();
    assert_eq!(results[0], results[1]);
}

// ---- Deserialization of damaged bytes -----------------------------------------------------

/// What an edition supplies to the deserialization fuzzer.
pub trait Blobs: Fmi {
    /// `fmi2DeSerializeFMUstate` or `fmi3DeserializeFMUState`: its status and the state made.
    fn deserialize(&self, bytes: &[u8]) -> (u32, FmuState);
    /// A run whose outputs show the instance works as its twin does.
    fn carry_on(&self) -> Vec<Vec<u64>>;
}

/// A damaged or random copy of a serialized FMU state, the kind of damage chosen by `case`:
/// a flipped bit, a truncation, appended bytes, two overwritten bytes, or random bytes.
pub fn mutated(valid: &[u8], rng: &mut Lcg, case: usize) -> Vec<u8> {
    let mut blob = valid.to_vec();
    match case % 5 {
        0 => {
            let i = rng.next() as usize % blob.len();
            blob[i] ^= 1 << (rng.next() % 8);
        }
        1 => blob.truncate(rng.next() as usize % blob.len()),
        2 => blob.extend((0..rng.next() % 64).map(|_| rng.next() as u8)),
        3 => {
            let i = rng.next() as usize % blob.len();
            blob[i] = rng.next() as u8;
            let j = rng.next() as usize % blob.len();
            blob[j] = rng.next() as u8;
        }
        _ => blob = (0..rng.next() % 400).map(|_| rng.next() as u8).collect(),
    }
    blob
}

/// Throws `cases` damaged copies of `valid`, a state `r` serialized, at `r`'s deserialization:
/// exactly the copies that came out unchanged (an append of nothing, a same-value write) are
/// accepted, every other is refused without a state, and afterwards `r` carries on like `twin`.
pub fn deserialization_survives<E: Blobs>(r: &E, twin: &E, valid: &[u8], seed: u64, cases: usize) {
    let mut rng = Lcg(seed);
    let (mut accepted, mut unchanged) = (0, 0);
    for case in 0..cases {
        let blob = mutated(valid, &mut rng, case);
        unchanged += (blob == valid) as usize;
        let (status, restored) = r.deserialize(&blob);
        if status == OK {
            assert_eq!(blob, valid, "a damaged blob was accepted");
            accepted += 1;
            r.free_state(restored);
        } else {
            assert_eq!(status, ERROR);
            assert!(restored.is_null());
            if E::ERROR_TERMINATES {
                // Reset for the next case, which would otherwise meet a Terminated instance.
                assert_eq!(r.reset(), OK, "{:?}", r.messages());
            }
        }
    }
    assert_eq!(accepted, unchanged);
    assert_eq!(r.carry_on(), twin.carry_on());
}
