//! What an FMU instance is and does whatever the FMI version: the unit behind value references,
//! the calling-sequence state, the logger, the stop time and the FMU states it made; the runner
//! every exported call goes through (sequence check, error and panic handling, call logging),
//! the fast paths of a master's per-step calls, reset, FMU states and the Model Exchange
//! vectors. Each FMI layer supplies its [`Policy`]: its states, where its functions may be
//! called, what a refused call does to the instance, and what is settable when. The layer's
//! own functions are `impl Instance<ItsPolicy>` blocks beside its policy.

use std::ffi::c_void;
use std::fmt::Debug;
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::ffi::Out;
use crate::fmu::access::{Access, Settable};
use crate::fmu::logger::{Category, Logger, Sink};
use crate::fmu::saved::{Registry, Saved, Sequence};
use crate::fmu::{Interface, Slot, Table};
use ridefmu_core::error::{Error, Result};

/// The status codes of both FMI versions, which agree on them (each layer asserts so).
pub const OK: u32 = 0;
pub const ERROR: u32 = 3;
pub const FATAL: u32 = 4;

/// One FMI version's rules for an instance.
pub trait Policy: Sized {
    /// The calling-sequence states.
    type State: Sequence + PartialEq + Debug;
    /// Where a function may be called.
    type Allowed: Copy;
    /// The importer's logger callback.
    type Sink: Sink;

    const INSTANTIATED: Self::State;
    /// After a panic: only freeing is left.
    const FATAL: Self::State;
    /// Where initialization leaves a Co-Simulation instance (Model Exchange: Event Mode).
    const STEPPING: Self::State;
    const EVENT_MODE: Self::State;

    fn admits(allowed: Self::Allowed, state: Self::State, interface: Interface) -> bool;
    /// Whether a function exists at all for instances of `interface`.
    fn serves(allowed: Self::Allowed, interface: Interface) -> bool;
    /// Why `function` refused an instance of `interface` it does not serve.
    fn foreign(function: &str, allowed: Self::Allowed, interface: Interface) -> String;
    /// What a refused call does to the instance; the note the log then adds to the reason.
    fn refused(instance: &mut Instance<Self>) -> &'static str;
    /// Whether the fast path may set inputs in the present state.
    fn takes_inputs(instance: &Instance<Self>) -> bool;
    /// Whether a variable may be set in `state` of an `interface` instance, and how, or why not.
    fn settable(state: Self::State, interface: Interface, table: &Table, vr: u32, slot: Slot) -> std::result::Result<Settable, String>;
}

/// What an exported call answers when its body succeeds: a plain success, or a status of its
/// own (an FMI 2.0 status function's `fmi2Discard`).
pub trait Answer {
    fn status(self) -> u32;
}

impl Answer for () {
    fn status(self) -> u32 {
        OK
    }
}

impl Answer for u32 {
    fn status(self) -> u32 {
        self
    }
}

pub struct Instance<P: Policy> {
    pub interface: Interface,
    pub state: P::State,
    pub logger: Logger<P::Sink>,
    /// Categories enabled at instantiation, restored by a reset.
    initial_logging: u8,
    pub access: Access,
    pub stop_time: Option<f64>,
    saved: Registry<P::State>,
    /// What the layer keeps of its own.
    pub layer: P,
}

impl<P: Policy> Instance<P> {
    pub fn new(interface: Interface, logger: Logger<P::Sink>, access: Access, layer: P) -> Box<Instance<P>> {
        let initial_logging = logger.enabled;
        Box::new(Instance {
            interface,
            state: P::INSTANTIATED,
            logger,
            initial_logging,
            access,
            stop_time: None,
            saved: Registry::default(),
            layer,
        })
    }

    /// The instance behind a handle; `None` for NULL.
    pub fn of<'a>(handle: *mut c_void) -> Option<&'a mut Instance<P>> {
        // SAFETY: the exports' contract: a non-NULL handle is a live instance of this layer,
        // used by one thread at a time and, while an FMI 3.0 intermediate-update callback
        // runs, only through the handle the importer calls back with (fmi3DoStep holds no
        // reference then).
        unsafe { handle.cast::<Instance<P>>().as_mut() }
    }

    /// Runs `body` on the instance behind `handle` and answers its status; a NULL handle is an
    /// error that cannot be logged (there is no logger to log it with).
    #[inline(always)]
    pub fn with<T: Answer>(
        handle: *mut c_void,
        function: &str,
        allowed: P::Allowed,
        arguments: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance<P>) -> Result<T>,
    ) -> u32 {
        match Instance::of(handle) {
            Some(instance) => instance.call(function, allowed, arguments, body).map_or_else(|status| status, Answer::status),
            None => ERROR,
        }
    }

    /// A master's per-step call: `fast` first (see [`Instance::fast`]), `general` where it
    /// leaves the call. The general path is a function of its own, out of line, with the
    /// export's arguments; `extern "C"`, so that it cannot unwind (it catches its body's panics,
    /// and anything else aborts there as it would out of the export): the fast path then ends
    /// in a jump to it and keeps a small frame.
    #[inline(always)]
    pub fn with_fast(
        handle: *mut c_void,
        function: &str,
        allowed: P::Allowed,
        fast: impl FnOnce(&mut Instance<P>) -> bool,
        general: impl FnOnce() -> u32,
    ) -> u32 {
        match Instance::of(handle).and_then(|instance| instance.fast(function, allowed, fast)) {
            Some(status) => status,
            None => general(),
        }
    }

    pub fn log(&self, status: u32, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    pub fn table(&self) -> &Table {
        self.access.table()
    }

    /// Runs one FMI function: logs the call, then as [`Instance::run`].
    #[inline(always)]
    pub fn call<T>(
        &mut self,
        function: &str,
        allowed: P::Allowed,
        arguments: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance<P>) -> Result<T>,
    ) -> std::result::Result<T, u32> {
        if self.logger.logs_calls() {
            self.log_call(function, arguments);
        }
        self.run(function, allowed, body)
    }

    /// Checks the calling sequence and runs `body`; its error becomes a logged error status
    /// (and what the policy makes of a refused call), a panic the fatal status. Inlined into
    /// each export with everything but the value or a plain status out of line and cold: the
    /// per-step calls then pass no error value (and no message) on their way out.
    #[inline(always)]
    pub fn run<T>(
        &mut self,
        function: &str,
        allowed: P::Allowed,
        body: impl FnOnce(&mut Instance<P>) -> Result<T>,
    ) -> std::result::Result<T, u32> {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            if !P::serves(allowed, self.interface) || !P::admits(allowed, self.state, self.interface) {
                return Err(self.out_of_sequence(function, allowed));
            }
            body(self).map_err(|error| self.failed(function, &error))
        }));
        outcome.unwrap_or_else(|panic| Err(self.panicked(function, panic)))
    }

    /// The fast path of a master's per-step call: `work` runs where the call is admitted in
    /// this state and not logged, and says whether it did all of it (changing nothing where
    /// not). `None` leaves the call to [`Instance::call`], which does it or finds and reports
    /// what is wrong; the fast path itself builds no error and no message.
    #[inline(always)]
    pub fn fast(&mut self, function: &str, allowed: P::Allowed, work: impl FnOnce(&mut Instance<P>) -> bool) -> Option<u32> {
        if self.logger.logs_calls() || !P::admits(allowed, self.state, self.interface) {
            return None;
        }
        match catch_unwind(AssertUnwindSafe(|| work(self))) {
            Ok(true) => Some(OK),
            Ok(false) => None,
            Err(panic) => Some(self.panicked(function, panic)),
        }
    }

    #[cold]
    #[inline(never)]
    fn log_call(&self, function: &str, arguments: impl FnOnce() -> String) {
        let arguments = arguments();
        self.log(OK, Category::Calls, &format!("{function}({arguments})"));
    }

    #[cold]
    #[inline(never)]
    fn out_of_sequence(&mut self, function: &str, allowed: P::Allowed) -> u32 {
        let why = if P::serves(allowed, self.interface) {
            format!("{function} is not allowed in state {:?} of a {:?} instance", self.state, self.interface)
        } else {
            P::foreign(function, allowed, self.interface)
        };
        self.failed(function, &Error::Invalid(format!("illegal call sequence: {why}")))
    }

    #[cold]
    #[inline(never)]
    fn failed(&mut self, function: &str, error: &Error) -> u32 {
        let note = P::refused(self);
        self.log(ERROR, Category::Error, &format!("{function}: {error}{note}"));
        ERROR
    }

    #[cold]
    #[inline(never)]
    fn panicked(&mut self, function: &str, panic: Box<dyn std::any::Any + Send>) -> u32 {
        self.state = P::FATAL;
        self.log(FATAL, Category::Fatal, &format!("{function}: internal error: {}", crate::ffi::panic_text(&*panic)));
        FATAL
    }

    // ---- Lifecycle --------------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<()> {
        self.logger.switch(on, categories)?;
        Ok(())
    }

    /// The start and stop time of the experiment.
    pub fn start(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        self.access.start(start, stop)?;
        self.stop_time = stop;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.access.unit.initialize()?;
        self.state = match self.interface {
            Interface::CoSimulation => P::STEPPING,
            Interface::ModelExchange => P::EVENT_MODE,
        };
        Ok(())
    }

    pub fn enter(&mut self, state: P::State) -> Result<()> {
        self.state = state;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.access.unit.reset();
        self.stop_time = None;
        self.logger.enabled = self.initial_logging;
        self.state = P::INSTANTIATED;
        Ok(())
    }

    // ---- Values -----------------------------------------------------------------------

    /// [`Instance::get_reals`] of outputs only.
    #[inline(always)]
    pub fn get_outputs(&mut self, vrs: &[u32], values: &mut [f64]) -> bool {
        self.access.get_outputs(vrs, values)
    }

    /// [`Instance::set_reals`] of admissible inputs only, where the policy takes them.
    #[inline(always)]
    pub fn set_inputs(&mut self, vrs: &[u32], values: &[f64]) -> bool {
        P::takes_inputs(self) && self.access.set_inputs(vrs, values)
    }

    #[inline]
    pub fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        self.access.get_reals(vrs, values)
    }

    /// Sets all values or, if one is refused, none.
    #[inline]
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let (state, interface) = (self.state, self.interface);
        self.access.set_reals(vrs, values, &|table, vr, slot| P::settable(state, interface, table, vr, slot))
    }

    pub fn get_integers(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        self.access.get_integers(vrs, values)
    }

    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32]) -> Result<()> {
        let (state, interface) = (self.state, self.interface);
        self.access.set_integers(vrs, values, &|table, vr, slot| P::settable(state, interface, table, vr, slot))
    }

    /// Writes the strings of `vrs` to `out`: the unit keeps its strings NUL-terminated, so the
    /// pointers stay valid until its next call, as the standard asks.
    pub fn get_strings(&mut self, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> Result<()> {
        for (out, s) in out.iter_mut().zip(self.access.get_strings(vrs)?) {
            *out = s.as_ptr();
        }
        Ok(())
    }

    pub fn set_strings(&mut self, vrs: &[u32], values: &[Option<&str>]) -> Result<()> {
        let (state, interface) = (self.state, self.interface);
        self.access.set_strings(vrs, values, &|table, vr, slot| P::settable(state, interface, table, vr, slot))
    }

    // ---- Stepping and derivatives -----------------------------------------------------

    /// A communication step where it succeeds in the common case (see
    /// [`crate::fmu::Unit::try_step`]).
    #[inline(always)]
    pub fn try_step(&mut self, current: f64, h: f64) -> bool {
        self.access.try_step(current, h, self.stop_time)
    }

    pub fn time(&self) -> f64 {
        self.access.unit.time()
    }

    pub fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &mut [f64]) -> Result<()> {
        self.access.output_derivatives(vrs, orders, values)
    }

    /// `sensitivity = J seed`, `J` the exact partials of outputs and state derivatives with
    /// respect to continuous states and inputs.
    pub fn directional(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        self.access.directional(unknowns, knowns, seed, sensitivity)
    }

    // ---- FMU state --------------------------------------------------------------------

    /// A new FMU state, or the given one overwritten.
    pub fn get_state(&mut self, slot: &mut *mut c_void) -> Result<()> {
        let saved = Saved { interface: self.interface, state: self.state, stop_time: self.stop_time, unit: self.access.unit.clone() };
        self.saved.store(saved, slot)
    }

    pub fn set_state(&mut self, handle: *mut c_void) -> Result<()> {
        // A state this instance made fits it: same unit, same interface.
        let saved = self.saved.get(handle)?;
        self.access.unit = saved.unit.clone();
        self.state = saved.state;
        self.stop_time = saved.stop_time;
        Ok(())
    }

    pub fn free_state(&mut self, slot: &mut *mut c_void) -> Result<()> {
        self.saved.free(slot)
    }

    pub fn serialize_state(&self, handle: *mut c_void) -> Result<Vec<u8>> {
        Ok(self.saved.get(handle)?.serialize())
    }

    /// Serializes the state into the importer's buffer of `size` bytes, which the size function
    /// (`size_function`) said it takes.
    pub fn serialize_state_into(&self, handle: *mut c_void, buffer: Out<u8>, size: usize, size_function: &str) -> Result<()> {
        let bytes = self.serialize_state(handle)?;
        if size < bytes.len() {
            return Err(format!("size = {size} is too small: the state takes {} bytes ({size_function})", bytes.len()).into());
        }
        buffer.slice(bytes.len(), "serializedState")?.copy_from_slice(&bytes);
        Ok(())
    }

    pub fn deserialize_state(&mut self, bytes: &[u8], slot: &mut *mut c_void) -> Result<()> {
        let saved = Saved::deserialize(bytes, &self.access.unit, self.interface)?;
        self.saved.store(saved, slot)
    }

    // ---- Model Exchange ---------------------------------------------------------------

    pub fn set_time(&mut self, time: f64) -> Result<()> {
        self.access.set_time(time)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        self.access.set_states(x)
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Result<()> {
        self.access.get_states(x)
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<()> {
        self.access.derivatives(dx)
    }

    pub fn get_nominals(&self, nominals: &mut [f64]) -> Result<()> {
        self.access.nominals(nominals)
    }

    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        self.access.event_indicators(out)
    }
}
