//! An FMU instance: the simulator plus the FMI state machine and the logger.

use std::ffi::{CString, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};

use super::saved::SavedState;
use super::*;
use crate::simulator::Simulator;
use crate::spec::{Causality, NONE, Role, Slot, Spec, Variability, Variable};

/// Which FMI interface an instance was created for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange = 0,
    CoSimulation = 1,
}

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

impl State {
    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// A state that an FMU state saved by an instance of `interface` may carry back.
    pub fn from_u8(k: u8, interface: Interface) -> Option<State> {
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
}

use State::*;

// The calling-sequence tables of FMI 2.0 (§3.2.3 Model Exchange, §4.2.4 Co-Simulation),
// restricted to the states above.
pub const ANY_LIVE: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated]);
pub const INSTANTIATED: Allowed = Allowed::of(&[Instantiated]);
pub const INITIALIZING: Allowed = Allowed::of(&[InitializationMode]);
pub const GETTABLE: Allowed = Allowed::of(&[InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated]);
pub const SETTABLE: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode]);
pub const TERMINABLE: Allowed = Allowed::of(&[StepComplete, EventMode, ContinuousTimeMode]);
pub const FREEABLE: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete, EventMode, ContinuousTimeMode, Terminated, Fatal]);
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

const MAGIC: u64 = 0x7269_6465_666d_7532; // "ridefmu2"

/// The highest `order` that `fmi2GetRealOutputDerivatives` serves.
pub const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 3;

/// Bit of a category in [`LOG_CATEGORIES`].
#[derive(Clone, Copy)]
pub enum Category {
    Warning = 0,
    Error = 1,
    Fatal = 2,
    Calls = 3,
}

const ALL_CATEGORIES: u8 = 0b1111;
const ALWAYS_LOGGED: u8 = (1 << Category::Error as u8) | (1 << Category::Fatal as u8);

#[derive(Clone)]
struct Logger {
    callback: unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    enabled: u8,
}

impl Logger {
    fn log(&self, status: fmi2Status, category: Category, message: &str) {
        let bit = 1 << category as u8;
        if (self.enabled | ALWAYS_LOGGED) & bit == 0 {
            return;
        }
        let category = CString::new(LOG_CATEGORIES[category as usize].0).unwrap_or_default();
        // The message is a printf format string for the importer: escape '%' so it arrives
        // as written; an interior NUL would cut it short, so it is replaced.
        let text = CString::new(message.replace('%', "%%").replace('\0', "\\0")).unwrap_or_default();
        // SAFETY: the importer promised a callback that takes these C strings for the
        // lifetime of the instance; the strings outlive the call.
        unsafe { (self.callback)(self.environment, self.instance_name.as_ptr(), status, category.as_ptr(), text.as_ptr()) }
    }
}

pub struct Instance {
    magic: u64,
    interface: Interface,
    state: State,
    logger: Logger,
    /// Categories enabled at instantiation, restored by `fmi2Reset`.
    initial_logging: u8,
    sim: Simulator,
    stop_time: Option<f64>,
}

/// Why `fmi2Instantiate` created no instance, and whom to tell.
pub struct Refusal {
    pub reason: String,
    logger: Option<Logger>,
}

impl Refusal {
    /// Logs the reason, or prints it when no logger was passed.
    pub fn report(&self) {
        match &self.logger {
            Some(logger) => logger.log(fmi2Error, Category::Error, &self.reason),
            None => eprintln!("{}", self.reason),
        }
    }
}

/// The component of `[x, u]` that a known of `fmi2GetDirectionalDerivative` stands for.
fn known_component(spec: &Spec, vr: fmi2ValueReference) -> Result<usize, String> {
    let v = vr as usize;
    match spec.variables.get(v).map(|var| var.role) {
        Some(Role::Input(i)) => Ok(spec.states.len() + i),
        Some(_) if spec.state_of_variable(v).is_some() => Ok(spec.state_of_variable(v).expect("checked")),
        Some(_) => Err(format!(
            "{} (vr {vr}) is not a known of a directional derivative: those are the inputs and the continuous states",
            spec.variables[v].name
        )),
        None => Err(format!("value reference {vr} is unknown")),
    }
}

impl Instance {
    /// Checks the arguments of `fmi2Instantiate` and creates the instance.
    pub fn instantiate(
        name: Option<&str>,
        fmu_type: fmi2Type,
        guid: Option<&str>,
        functions: Option<&fmi2CallbackFunctions>,
        logging_on: bool,
    ) -> Result<Box<Instance>, Refusal> {
        let silent = |reason: &str| Refusal { reason: format!("fmi2Instantiate: {reason}"), logger: None };
        let functions = functions.ok_or_else(|| silent("the callback functions pointer is NULL"))?;
        let callback = functions.logger.ok_or_else(|| silent("the callback functions have no logger"))?;
        let enabled = if logging_on { ALL_CATEGORIES } else { 0 };
        let logger = Logger {
            callback,
            environment: functions.componentEnvironment,
            instance_name: CString::new(name.unwrap_or("")).unwrap_or_default(),
            enabled,
        };
        let refusal = |reason: String| Refusal { reason: format!("fmi2Instantiate: {reason}"), logger: Some(logger.clone()) };
        if name.is_none_or(str::is_empty) {
            return Err(refusal("the instance name is NULL or empty".into()));
        }
        let interface = match fmu_type {
            fmi2ModelExchange => Interface::ModelExchange,
            fmi2CoSimulation => Interface::CoSimulation,
            other => {
                return Err(refusal(format!(
                    "fmuType {other} is neither Model Exchange ({fmi2ModelExchange}) nor Co-Simulation ({fmi2CoSimulation})"
                )));
            }
        };
        let Some(spec) = guid.and_then(Spec::by_guid) else {
            let known: Vec<String> = Spec::all().iter().map(|s| format!("{} {}", s.def.name, s.guid)).collect();
            return Err(refusal(format!(
                "fmuGUID {} matches none of the models in this binary ({})",
                guid.unwrap_or("NULL"),
                known.join(", ")
            )));
        };
        Ok(Box::new(Instance {
            magic: MAGIC,
            interface,
            state: Instantiated,
            logger,
            initial_logging: enabled,
            sim: Simulator::new(spec),
            stop_time: None,
        }))
    }

    /// The instance behind a component pointer, if it is one of ours and still alive.
    ///
    /// # Safety
    /// `c` must be NULL or a pointer returned by `fmi2Instantiate` (freed ones are detected
    /// on a best-effort basis only).
    pub unsafe fn from_handle<'a>(c: *mut c_void) -> Option<&'a mut Instance> {
        let instance = unsafe { (c as *mut Instance).as_mut()? };
        (instance.magic == MAGIC).then_some(instance)
    }

    /// Frees an instance created by [`Instance::instantiate`].
    ///
    /// # Safety
    /// `c` must come from `Box::into_raw` of an instance that is not used afterwards.
    pub unsafe fn free(c: *mut c_void) {
        if let Some(instance) = unsafe { Instance::from_handle(c) } {
            instance.magic = 0;
            drop(unsafe { Box::from_raw(instance as *mut Instance) });
        }
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    fn spec(&self) -> &'static Spec {
        self.sim.spec()
    }

    /// Runs one FMI function: logs the call, checks the calling sequence, runs `body`, and
    /// turns its error into a logged `fmi2Error` and a panic into `fmi2Fatal`.
    pub fn call(
        &mut self,
        function: &str,
        allowed: Allowed,
        arguments: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance) -> Result<fmi2Status, String>,
    ) -> fmi2Status {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            if self.logger.enabled & (1 << Category::Calls as u8) != 0 {
                self.log(fmi2OK, Category::Calls, &format!("{function}({})", arguments()));
            }
            if let Some(interface) = allowed.only.filter(|i| *i != self.interface) {
                return Err(format!(
                    "illegal call sequence: {function} is a {interface:?} function and this is a {:?} instance",
                    self.interface
                ));
            }
            if allowed.states & self.state.bit() == 0 {
                return Err(format!(
                    "illegal call sequence: {function} is not allowed in state {:?} of a {:?} instance",
                    self.state, self.interface
                ));
            }
            body(self)
        }));
        match outcome {
            Ok(Ok(status)) => status,
            Ok(Err(message)) => {
                self.log(fmi2Error, Category::Error, &format!("{function}: {message}"));
                fmi2Error
            }
            Err(panic) => {
                self.state = Fatal;
                let what = panic
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| panic.downcast_ref::<String>().cloned())
                    .unwrap_or_default();
                self.log(fmi2Fatal, Category::Fatal, &format!("{function}: internal error: {what}"));
                fmi2Fatal
            }
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<fmi2Status, String> {
        let mut bits = 0;
        for category in categories {
            let name = category.ok_or("a category name is NULL")?;
            bits |= match LOG_CATEGORIES.iter().position(|(c, _)| *c == name) {
                Some(i) if i == LOG_CATEGORIES.len() - 1 => ALL_CATEGORIES,
                Some(i) => 1 << i,
                None => {
                    let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(c, _)| *c).collect();
                    return Err(format!("unknown log category \"{name}\" (known: {})", known.join(", ")));
                }
            };
        }
        if categories.is_empty() {
            bits = ALL_CATEGORIES;
        }
        if on {
            self.logger.enabled |= bits;
        } else {
            self.logger.enabled &= !bits;
        }
        Ok(fmi2OK)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<fmi2Status, String> {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return Err(format!("stopTime = {stop} must be finite and >= startTime = {start}"));
            }
        }
        self.sim.set_time(start);
        self.stop_time = stop;
        Ok(fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.state = InitializationMode;
        Ok(fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status, String> {
        self.state = match self.interface {
            Interface::CoSimulation => StepComplete,
            Interface::ModelExchange => EventMode,
        };
        Ok(fmi2OK)
    }

    pub fn terminate(&mut self) -> Result<fmi2Status, String> {
        self.state = Terminated;
        Ok(fmi2OK)
    }

    pub fn reset(&mut self) -> Result<fmi2Status, String> {
        self.sim = Simulator::new(self.spec());
        self.stop_time = None;
        self.logger.enabled = self.initial_logging;
        self.state = Instantiated;
        Ok(fmi2OK)
    }

    fn variable(&self, vr: fmi2ValueReference) -> Result<&'static Variable, String> {
        self.slot(vr)?;
        Ok(&self.spec().variables[vr as usize])
    }

    /// The slot of a value reference: what the hot paths need, without names.
    #[inline]
    fn slot(&self, vr: fmi2ValueReference) -> Result<Slot, String> {
        match self.spec().slots.get(vr as usize) {
            Some(slot) => Ok(*slot),
            None => Err(self.unknown(vr)),
        }
    }

    #[cold]
    fn unknown(&self, vr: fmi2ValueReference) -> String {
        format!("value reference {vr} is unknown (this model has value references 0 to {})", self.spec().slots.len() - 1)
    }

    /// Whether the variable may be set in the present state (FMI 2.0 §2.2.7).
    #[inline]
    fn check_settable(&self, vr: fmi2ValueReference, slot: Slot) -> Result<(), String> {
        let settable = match (slot.causality, self.state) {
            (Causality::Output | Causality::CalculatedParameter | Causality::Local, _) => false,
            (Causality::Input, _) => true,
            (Causality::Parameter, Instantiated | InitializationMode) => true,
            (Causality::Parameter, StepComplete | EventMode) => slot.variability == Variability::Tunable,
            (Causality::Parameter, _) => false,
        };
        if settable { Ok(()) } else { Err(self.not_settable(vr, slot)) }
    }

    #[cold]
    fn not_settable(&self, vr: fmi2ValueReference, slot: Slot) -> String {
        let v = &self.spec().variables[vr as usize];
        let why = match (slot.causality, slot.variability) {
            (Causality::Output, _) => "it is an output",
            (Causality::CalculatedParameter, _) => "it is a calculated parameter",
            (Causality::Local, _) => "it is computed by the model",
            (_, Variability::Fixed) => "it is a fixed parameter, settable only before fmi2ExitInitializationMode",
            _ => "in continuous-time mode only inputs can be set",
        };
        format!("{} (vr {vr}) cannot be set in state {:?}: {why}", v.name, self.state)
    }

    pub fn get_real(&mut self, vrs: &[fmi2ValueReference], values: &mut [f64]) -> Result<fmi2Status, String> {
        let spec = self.sim.spec();
        for (&vr, value) in vrs.iter().zip(values) {
            match spec.output_of.get(vr as usize) {
                Some(&o) if o != NONE => *value = self.sim.output(o as usize),
                _ => *value = self.get_other(vr)?,
            }
        }
        Ok(fmi2OK)
    }

    /// A variable other than an output.
    fn get_other(&mut self, vr: fmi2ValueReference) -> Result<f64, String> {
        Ok(match self.slot(vr)?.role {
                Role::Parameter(i) => self.sim.parameter(i),
                Role::Start(i) => self.sim.start(i),
                Role::Input(i) => self.sim.input(i),
                Role::Output(i) => self.sim.output(i),
                Role::ModalOmega(k) => self.sim.modes().omega[k],
                Role::ModalZeta(k) => self.sim.modes().zeta[k],
                Role::Derivative(j) => self.sim.state_derivative(j),
        })
    }

    /// Sets all values or, if one is refused, none.
    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[f64]) -> Result<fmi2Status, String> {
        // Inputs are settable in every state SetReal is allowed in: the master's per-step
        // call needs only the finiteness check.
        let spec = self.sim.spec();
        let inputs_only = vrs.iter().zip(values).all(|(&vr, v)| spec.input_of.get(vr as usize).is_some_and(|&i| i != NONE) && v.is_finite());
        if inputs_only {
            for (&vr, &value) in vrs.iter().zip(values) {
                self.sim.set_input(spec.input_of[vr as usize] as usize, value)?;
            }
            return Ok(fmi2OK);
        }
        let slots = &spec.slots;
        let mut parameters = Vec::new();
        for (&vr, &value) in vrs.iter().zip(values) {
            let slot = self.slot(vr)?;
            self.check_settable(vr, slot)?;
            if !value.is_finite() {
                return Err(self.not_finite(vr, value));
            }
            if let Role::Parameter(i) = slot.role {
                parameters.push((i, value));
            }
        }
        if !parameters.is_empty() {
            self.sim.set_parameters(&parameters)?;
        }
        // Everything is checked: nothing below can fail.
        for (&vr, &value) in vrs.iter().zip(values) {
            match slots[vr as usize].role {
                Role::Start(i) => self.sim.set_start(i, value)?,
                Role::Input(i) => self.sim.set_input(i, value)?,
                _ => {}
            }
        }
        Ok(fmi2OK)
    }

    #[cold]
    fn not_finite(&self, vr: fmi2ValueReference, value: f64) -> String {
        format!("{} (vr {vr}) = {value} is not finite", self.spec().variables[vr as usize].name)
    }

    /// Rejects any value reference: every variable of these models is a Real.
    pub fn no_variables_of_type(&self, type_name: &str, vrs: &[fmi2ValueReference]) -> Result<fmi2Status, String> {
        match vrs.first() {
            None => Ok(fmi2OK),
            Some(&vr) => Err(format!("value reference {vr} is not a {type_name} variable: this model has only Real variables")),
        }
    }

    // ---- Co-Simulation ----------------------------------------------------------------

    pub fn do_step(&mut self, current: f64, h: f64) -> Result<fmi2Status, String> {
        let time = self.sim.time();
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communicationStepSize = {h} must be finite and > 0"));
        }
        // Masters compute communication points in their own way (t0 + n h, or by summing);
        // only roundoff may separate them from the instance's time.
        let tolerance = 1e-9 * time.abs().max(h);
        if !(current - time).abs().le(&tolerance) {
            return Err(format!("currentCommunicationPoint = {current} differs from the instance time {time}"));
        }
        let end = current + h;
        if let Some(stop) = self.stop_time {
            if end > stop + 1e-9 * stop.abs().max(h) {
                return Err(format!("a step from {current} by {h} ends past stopTime = {stop}"));
            }
        }
        self.sim.step_from(current, h)?;
        Ok(fmi2OK)
    }

    pub fn time(&self) -> f64 {
        self.sim.time()
    }

    /// First derivatives of inputs over the coming step; all or none are set.
    pub fn set_input_derivatives(&mut self, vrs: &[fmi2ValueReference], orders: &[fmi2Integer], values: &[f64]) -> Result<fmi2Status, String> {
        let mut slopes = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(vr)?;
            let Role::Input(i) = v.role else {
                return Err(format!("{} (vr {vr}) is not an input", v.name));
            };
            if order != 1 {
                return Err(format!(
                    "order {order} for {}: this FMU interpolates inputs linearly and takes first derivatives (order 1) only",
                    v.name
                ));
            }
            if !value.is_finite() {
                return Err(format!("the derivative of {} (vr {vr}) = {value} is not finite", v.name));
            }
            slopes.push((i, value));
        }
        for (i, value) in slopes {
            self.sim.set_input_slope(i, value)?;
        }
        Ok(fmi2OK)
    }

    pub fn get_output_derivatives(&mut self, vrs: &[fmi2ValueReference], orders: &[fmi2Integer], values: &mut [f64]) -> Result<fmi2Status, String> {
        for ((&vr, &order), value) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(vr)?;
            let Role::Output(o) = v.role else {
                return Err(format!("{} (vr {vr}) is not an output", v.name));
            };
            if !(1..=MAX_OUTPUT_DERIVATIVE_ORDER as fmi2Integer).contains(&order) {
                return Err(format!("order {order} for {}: orders 1 to {MAX_OUTPUT_DERIVATIVE_ORDER} are provided", v.name));
            }
            *value = self.sim.output_derivative(o, order as u32);
        }
        Ok(fmi2OK)
    }

    // ---- Directional derivatives ------------------------------------------------------

    /// `dv_unknown = J dv_known` with `J` the exact partials of outputs (`[C | D]`) and state
    /// derivatives (`[A | B]`) with respect to states and inputs.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[fmi2ValueReference],
        knowns: &[fmi2ValueReference],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<fmi2Status, String> {
        let spec = self.spec();
        let components = knowns.iter().map(|&vr| known_component(spec, vr)).collect::<Result<Vec<_>, _>>()?;
        if let Some(v) = dv_known.iter().find(|v| !v.is_finite()) {
            return Err(format!("a seed value {v} is not finite"));
        }
        let mut rows = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            let v = self.variable(vr)?;
            rows.push(match v.role {
                Role::Output(o) => (true, o),
                Role::Derivative(j) => (false, j),
                _ => return Err(format!("{} (vr {vr}) is not an unknown of a directional derivative: those are outputs and state derivatives", v.name)),
            });
        }
        let ss = self.sim.state_space();
        let n = ss.a.nrows();
        let entry = |output: bool, row: usize, z: usize| match (output, z < n) {
            (true, true) => ss.c[(row, z)],
            (true, false) => ss.d[(row, z - n)],
            (false, true) => ss.a[(row, z)],
            (false, false) => ss.b[(row, z - n)],
        };
        for ((output, row), out) in rows.into_iter().zip(dv_unknown) {
            *out = components.iter().zip(dv_known).map(|(&z, dv)| entry(output, row, z) * dv).sum();
        }
        Ok(fmi2OK)
    }

    // ---- FMU state --------------------------------------------------------------------

    pub fn save(&self) -> SavedState {
        SavedState::new(self.interface, self.state, self.stop_time, self.sim.clone())
    }

    pub fn restore(&mut self, saved: &SavedState) -> Result<fmi2Status, String> {
        if saved.spec.guid != self.spec().guid || saved.interface != self.interface {
            return Err(format!(
                "the FMU state belongs to a {:?} instance of {}, this is a {:?} instance of {}",
                saved.interface,
                saved.spec.def.name,
                self.interface,
                self.spec().def.name
            ));
        }
        self.sim = saved.sim.clone();
        self.state = saved.state;
        self.stop_time = saved.stop_time;
        Ok(fmi2OK)
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<SavedState, String> {
        SavedState::deserialize(bytes, self.spec(), self.interface)
    }

    // ---- Model Exchange ---------------------------------------------------------------

    pub fn enter_event_mode(&mut self) -> Result<fmi2Status, String> {
        self.state = EventMode;
        Ok(fmi2OK)
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<fmi2Status, String> {
        self.state = ContinuousTimeMode;
        Ok(fmi2OK)
    }

    pub fn set_time(&mut self, time: f64) -> Result<fmi2Status, String> {
        if !time.is_finite() {
            return Err(format!("time = {time} is not finite"));
        }
        self.sim.set_time(time);
        Ok(fmi2OK)
    }

    fn check_states(&self, n: usize) -> Result<(), String> {
        let expected = self.spec().states.len();
        if n == expected { Ok(()) } else { Err(format!("nx = {n}, but the model has {expected} continuous states")) }
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<fmi2Status, String> {
        self.check_states(x.len())?;
        self.sim.set_state(x)?;
        Ok(fmi2OK)
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Result<fmi2Status, String> {
        self.check_states(x.len())?;
        x.copy_from_slice(self.sim.state());
        Ok(fmi2OK)
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<fmi2Status, String> {
        self.check_states(dx.len())?;
        for (j, d) in dx.iter_mut().enumerate() {
            *d = self.sim.state_derivative(j);
        }
        Ok(fmi2OK)
    }

    pub fn get_nominals(&self, nominals: &mut [f64]) -> Result<fmi2Status, String> {
        self.check_states(nominals.len())?;
        nominals.fill(1.0);
        Ok(fmi2OK)
    }

    pub fn get_event_indicators(&self, indicators: &[f64]) -> Result<fmi2Status, String> {
        if indicators.is_empty() { Ok(fmi2OK) } else { Err(format!("ni = {}, but the model has no event indicators", indicators.len())) }
    }
}
