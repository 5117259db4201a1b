//! The FMI 2.0 calling-sequence state machines (§3.2.3 Model Exchange, §4.2.4 Co-Simulation):
//! the states an instance can be in and, for each function, the states it may be called in.

pub use crate::fmu::Interface;
use crate::fmu::saved::{Edition, Sequence};

/// States of the FMI 2.0 calling-sequence state machines that this FMU can be in. It never
/// returns `fmi2Pending` or `fmi2Discard` from a step and a rejected call changes nothing, so
/// stepInProgress, stepFailed, stepCanceled and error do not occur.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// Co-Simulation between steps.
    StepComplete,
    /// Model Exchange.
    EventMode,
    /// Model Exchange.
    ContinuousTimeMode,
    Terminated,
    Fatal,
}

use State::*;

impl State {
    const fn bit(self) -> u8 {
        1 << self as u8
    }
}

impl Sequence for State {
    const EDITION: Edition = Edition::Fmi2;

    fn code(self) -> u8 {
        self as u8
    }

    fn from_code(k: u8, interface: Interface) -> Option<State> {
        let state = [Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated].get(k as usize).copied()?;
        let foreign = match interface {
            Interface::CoSimulation => matches!(state, EventMode | ContinuousTimeMode),
            Interface::ModelExchange => state == StepComplete,
        };
        (!foreign).then_some(state)
    }
}

/// Where a function may be called: a set of states, and for the functions of one interface,
/// that interface.
#[derive(Clone, Copy)]
pub struct Allowed {
    states: u8,
    only: Option<Interface>,
}

impl Allowed {
    pub const fn of(states: &[State]) -> Allowed {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        Allowed { states: bits, only: None }
    }

    /// The same states, for a function of one interface only.
    pub const fn only(self, interface: Interface) -> Allowed {
        Allowed { only: Some(interface), ..self }
    }

    pub fn admits(self, state: State, interface: Interface) -> bool {
        self.states & state.bit() != 0 && self.only.is_none_or(|i| i == interface)
    }

    /// The interface a function belongs to, if only one.
    pub fn interface(self) -> Option<Interface> {
        self.only
    }
}

pub const ANY_LIVE: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated]);
pub const INSTANTIATED: Allowed = Allowed::of(&[Instantiated]);
pub const INITIALIZING: Allowed = Allowed::of(&[InitializationMode]);
pub const GETTABLE: Allowed = Allowed::of(&[InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated]);
pub const SETTABLE: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode]);
pub const TERMINABLE: Allowed = Allowed::of(&[StepComplete, EventMode, ContinuousTimeMode]);
pub const FREEABLE: Allowed =
    Allowed::of(&[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated, Fatal]);
const CS: Interface = Interface::CoSimulation;
const ME: Interface = Interface::ModelExchange;
pub const STEPPING: Allowed = Allowed::of(&[StepComplete]).only(CS);
pub const CANCELING: Allowed = Allowed::of(&[]).only(CS);
pub const STATUS: Allowed = Allowed::of(&[StepComplete, Terminated]).only(CS);
pub const INPUT_DERIVATIVES: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete]).only(CS);
pub const OUTPUT_DERIVATIVES: Allowed = Allowed::of(&[StepComplete, Terminated]).only(CS);
pub const EVENT: Allowed = Allowed::of(&[EventMode]).only(ME);
pub const EVENT_OR_CONTINUOUS: Allowed = Allowed::of(&[EventMode, ContinuousTimeMode]).only(ME);
pub const CONTINUOUS: Allowed = Allowed::of(&[ContinuousTimeMode]).only(ME);
pub const MODEL_GETTABLE: Allowed = Allowed::of(&[InitializationMode, EventMode, ContinuousTimeMode, Terminated]).only(ME);
pub const NOMINALS: Allowed = Allowed::of(&[Instantiated, InitializationMode, EventMode, ContinuousTimeMode, Terminated]).only(ME);
