//! FMI 3.0's calling-sequence state machine (§2.3 common states, §3.2 Model Exchange, §4.2
//! Co-Simulation) as far as these FMUs have it: the states an instance can be in and, for each
//! function, the states it may be called in, for each interface.

use crate::fmu::Interface;
use crate::fmu::saved::{Edition, Sequence};

/// The states an instance of these FMUs visits. There are no structural parameters
/// (Configuration and Reconfiguration Mode), no Event Mode in Co-Simulation, no Scheduled
/// Execution and no step that fails half-way (Step Discarded).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// Model Exchange.
    EventMode,
    /// Model Exchange.
    ContinuousTimeMode,
    /// Co-Simulation.
    StepMode,
    /// Co-Simulation, while the importer's intermediate-update callback runs inside `fmi3DoStep`.
    IntermediateUpdateMode,
    Terminated,
    /// After a panic: only `fmi3FreeInstance` is left.
    Fatal,
}

use State::*;

impl State {
    const fn bit(self) -> u16 {
        1 << self as u16
    }
}

impl Sequence for State {
    const EDITION: Edition = Edition::Fmi3;

    fn code(self) -> u8 {
        self as u8
    }

    /// FMU states are neither taken in Intermediate Update Mode nor after a panic.
    fn from_code(k: u8, interface: Interface) -> Option<State> {
        let state = [Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepMode]
            .get(k as usize)
            .copied()
            .or((k == Terminated as u8).then_some(Terminated))?;
        let foreign = match interface {
            Interface::CoSimulation => matches!(state, EventMode | ContinuousTimeMode),
            Interface::ModelExchange => state == StepMode,
        };
        (!foreign).then_some(state)
    }
}

/// Where a function may be called: the states for each interface (none: not on that interface),
/// and why not when a whole interface is excluded.
#[derive(Clone, Copy)]
pub struct Allowed {
    me: u16,
    cs: u16,
    /// Said when the function has no state at all on the instance's interface.
    pub why_not: Option<&'static str>,
}

const fn bits(states: &[State]) -> u16 {
    let mut bits = 0;
    let mut i = 0;
    while i < states.len() {
        bits |= states[i].bit();
        i += 1;
    }
    bits
}

impl Allowed {
    const fn split(me: &[State], cs: &[State]) -> Allowed {
        Allowed { me: bits(me), cs: bits(cs), why_not: None }
    }

    const fn both(states: &[State]) -> Allowed {
        Allowed::split(states, states)
    }

    const fn because(self, why: &'static str) -> Allowed {
        Allowed { why_not: Some(why), ..self }
    }

    fn mask(self, interface: Interface) -> u16 {
        match interface {
            Interface::ModelExchange => self.me,
            Interface::CoSimulation => self.cs,
        }
    }

    pub fn admits(self, state: State, interface: Interface) -> bool {
        self.mask(interface) & state.bit() != 0
    }

    /// Whether the function exists at all for instances of `interface`.
    pub fn serves(self, interface: Interface) -> bool {
        self.mask(interface) != 0
    }
}

const LIVE: &[State] = &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepMode, Terminated];
const NO_EVENT_MODE: &str = "this FMU has no Event Mode in Co-Simulation (hasEventMode = false)";
const ME_ONLY: &str = "it is a Model Exchange function";
const CS_ONLY: &str = "it is a Co-Simulation function";
const NO_CONFIGURATION: &str = "this FMU has no structural parameters, hence no Configuration Mode";

pub const ANY_LIVE: Allowed = Allowed::both(LIVE);
pub const FREEABLE: Allowed =
    Allowed::both(&[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, StepMode, Terminated, Fatal]);
pub const INSTANTIATED: Allowed = Allowed::both(&[Instantiated]);
pub const INITIALIZING: Allowed = Allowed::both(&[InitializationMode]);
pub const TERMINABLE: Allowed = Allowed::split(&[EventMode, ContinuousTimeMode], &[StepMode]);
pub const GETTABLE: Allowed = Allowed::split(
    &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated],
    &[Instantiated, InitializationMode, StepMode, Terminated],
);
pub const SETTABLE: Allowed = Allowed::split(
    &[Instantiated, InitializationMode, EventMode, ContinuousTimeMode],
    &[Instantiated, InitializationMode, StepMode, IntermediateUpdateMode],
);
pub const PARTIALS: Allowed =
    Allowed::split(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated], &[InitializationMode, StepMode, Terminated]);
pub const CONFIGURABLE: Allowed = Allowed::split(&[Instantiated, EventMode], &[Instantiated, StepMode]);
pub const CONFIGURING: Allowed = Allowed::both(&[]).because(NO_CONFIGURATION);
pub const CLOCKS: Allowed = Allowed::split(&[EventMode], &[]).because(NO_EVENT_MODE);
pub const CLOCK_TIMING: Allowed = Allowed::split(&[InitializationMode, EventMode], &[InitializationMode]);
pub const EVENT: Allowed = Allowed::split(&[EventMode], &[]).because(NO_EVENT_MODE);
pub const ENTER_EVENT: Allowed = Allowed::split(&[ContinuousTimeMode], &[]).because(NO_EVENT_MODE);
pub const ENTER_STEP: Allowed = Allowed::split(&[], &[]).because("this FMU has no Event Mode to leave (hasEventMode = false); only Model Exchange has Event Mode, and it leaves it with fmi3EnterContinuousTimeMode");
pub const ME_EVENT: Allowed = Allowed::split(&[EventMode], &[]).because(ME_ONLY);
pub const CONTINUOUS: Allowed = Allowed::split(&[ContinuousTimeMode], &[]).because(ME_ONLY);
pub const MODEL_GETTABLE: Allowed = Allowed::split(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated], &[]).because(ME_ONLY);
pub const SIZES: Allowed = Allowed::split(LIVE, &[]).because(ME_ONLY);
pub const STEPPING: Allowed = Allowed::split(&[], &[StepMode]).because(CS_ONLY);
pub const OUTPUT_DERIVATIVES: Allowed = Allowed::split(&[], &[StepMode, Terminated]).because(CS_ONLY);
/// The second half of `fmi3DoStep`, after the intermediate update (which may have ended in
/// Terminated, by a refused call).
pub const UPDATED: Allowed = Allowed::split(&[], &[IntermediateUpdateMode, Terminated]);
pub const SCHEDULED: Allowed =
    Allowed::both(&[]).because("it is a Scheduled Execution function and this FMU has no Scheduled Execution interface");
