//! An FMU instance: the unit plus the FMI state machine, the logger and the FMU states it made.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;

use super::logger::{Fmi2Sink, Logger};
use super::sequence::{Allowed, Interface, State};
use super::{
    fmi2CallbackFunctions, fmi2CoSimulation, fmi2Error, fmi2Fatal, fmi2Integer, fmi2ModelExchange, fmi2OK, fmi2Status, fmi2Type,
    fmi2ValueReference,
};
use crate::fmu::access::{Access, Settable};
use crate::fmu::logger::{ALL_CATEGORIES, Category};
use crate::fmu::saved::{Registry, Saved};
use crate::fmu::{Causality, RESOURCE_FILE, Role, Slot, Type, Variability, resources};
use ridefmu_core::error::{Error, Result};

/// FMI 2.0's names of the value types.
const TYPE_NAMES: [&str; 3] = ["Real", "Integer", "String"];

pub struct Instance {
    interface: Interface,
    state: State,
    logger: Logger,
    /// Categories enabled at instantiation, restored by `fmi2Reset`.
    initial_logging: u8,
    access: Access,
    stop_time: Option<f64>,
    saved: Registry<State>,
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

/// The folder an `fmuResourceLocation` URI names (a plain path is taken as it is).
fn resource_folder(location: &str) -> std::result::Result<PathBuf, String> {
    match url::Url::parse(location) {
        Ok(url) if url.scheme() == "file" => {
            url.to_file_path().map_err(|()| format!("fmuResourceLocation {location:?} is a file URI of another host"))
        }
        Ok(url) if url.scheme().len() > 1 => {
            Err(format!("fmuResourceLocation {location:?} is a {} URI: this FMU reads local files only", url.scheme()))
        }
        // No scheme, or a Windows drive letter taken for one.
        _ => Ok(PathBuf::from(location)),
    }
}

impl Instance {
    /// Checks the arguments of `fmi2Instantiate` and creates the instance.
    pub fn instantiate(
        name: Option<&str>,
        fmu_type: fmi2Type,
        guid: Option<&str>,
        resource_location: Option<&str>,
        functions: Option<&fmi2CallbackFunctions>,
        logging_on: bool,
    ) -> std::result::Result<Box<Instance>, Refusal> {
        let silent = |reason: &str| Refusal { reason: format!("fmi2Instantiate: {reason}"), logger: None };
        let functions = functions.ok_or_else(|| silent("the callback functions pointer is NULL"))?;
        let callback = functions.logger.ok_or_else(|| silent("the callback functions have no logger"))?;
        let enabled = if logging_on { ALL_CATEGORIES } else { 0 };
        let logger = Logger::new(Fmi2Sink::new(callback, functions.componentEnvironment, name.unwrap_or("")), enabled);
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
        let guid = guid.ok_or_else(|| refusal("fmuGUID is NULL".into()))?;
        let location = resource_location.ok_or_else(|| {
            refusal(format!("fmuResourceLocation is NULL: this FMU reads what it simulates from resources/{RESOURCE_FILE}"))
        })?;
        let folder = resource_folder(location).map_err(refusal)?;
        let definition = resources::definition(&folder, &format!("fmuResourceLocation {location:?}"), "fmuGUID", guid).map_err(refusal)?;
        Ok(Box::new(Instance {
            interface,
            state: State::Instantiated,
            logger,
            initial_logging: enabled,
            access: Access::new(definition.instantiate(), TYPE_NAMES),
            stop_time: None,
            saved: Registry::default(),
        }))
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    /// Runs one FMI function: logs the call, checks the calling sequence, runs `body`, and
    /// turns its error into a logged `fmi2Error` and a panic into `fmi2Fatal`. Inlined into
    /// each export with everything but a plain status out of line and cold: the per-step calls
    /// then pass no error value (and no message) on their way out.
    #[inline(always)]
    pub fn call(
        &mut self,
        function: &str,
        allowed: Allowed,
        arguments: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance) -> Result<fmi2Status>,
    ) -> fmi2Status {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            if self.logger.logs_calls() {
                self.log_call(function, arguments);
            }
            if allowed.interface().is_some_and(|i| i != self.interface) || !allowed.admits(self.state, self.interface) {
                return self.out_of_sequence(function, allowed);
            }
            match body(self) {
                Ok(status) => status,
                Err(error) => self.failed(function, &error),
            }
        }));
        outcome.unwrap_or_else(|panic| self.panicked(function, panic))
    }

    /// The fast path of a master's per-step call: `work` runs where the call is admitted in
    /// this state and not logged, and says whether it did all of it (changing nothing where
    /// not). `None` leaves the call to [`Instance::call`], which does it or finds and reports
    /// what is wrong; the fast path itself builds no error and no message.
    #[inline(always)]
    pub fn fast(&mut self, function: &str, allowed: Allowed, work: impl FnOnce(&mut Instance) -> bool) -> Option<fmi2Status> {
        if self.logger.logs_calls() || !allowed.admits(self.state, self.interface) {
            return None;
        }
        match catch_unwind(AssertUnwindSafe(|| work(self))) {
            Ok(true) => Some(fmi2OK),
            Ok(false) => None,
            Err(panic) => Some(self.panicked(function, panic)),
        }
    }

    #[cold]
    #[inline(never)]
    fn log_call(&self, function: &str, arguments: impl FnOnce() -> String) {
        let arguments = arguments();
        self.log(fmi2OK, Category::Calls, &format!("{function}({arguments})"));
    }

    #[cold]
    #[inline(never)]
    fn out_of_sequence(&self, function: &str, allowed: Allowed) -> fmi2Status {
        let why = match allowed.interface().filter(|i| *i != self.interface) {
            Some(interface) => format!("{function} is a {interface:?} function and this is a {:?} instance", self.interface),
            None => format!("{function} is not allowed in state {:?} of a {:?} instance", self.state, self.interface),
        };
        self.failed(function, &Error::Invalid(format!("illegal call sequence: {why}")))
    }

    #[cold]
    #[inline(never)]
    fn failed(&self, function: &str, error: &Error) -> fmi2Status {
        self.log(fmi2Error, Category::Error, &format!("{function}: {error}"));
        fmi2Error
    }

    #[cold]
    #[inline(never)]
    fn panicked(&mut self, function: &str, panic: Box<dyn std::any::Any + Send>) -> fmi2Status {
        self.state = State::Fatal;
        self.log(fmi2Fatal, Category::Fatal, &format!("{function}: internal error: {}", crate::ffi::panic_text(&*panic)));
        fmi2Fatal
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<fmi2Status> {
        self.logger.switch(on, categories)?;
        Ok(fmi2OK)
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<fmi2Status> {
        self.access.start(start, stop)?;
        self.stop_time = stop;
        Ok(fmi2OK)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<fmi2Status> {
        self.state = State::InitializationMode;
        Ok(fmi2OK)
    }

    pub fn exit_initialization_mode(&mut self) -> Result<fmi2Status> {
        self.access.unit.initialize()?;
        self.state = match self.interface {
            Interface::CoSimulation => State::StepComplete,
            Interface::ModelExchange => State::EventMode,
        };
        Ok(fmi2OK)
    }

    pub fn terminate(&mut self) -> Result<fmi2Status> {
        self.state = State::Terminated;
        Ok(fmi2OK)
    }

    pub fn reset(&mut self) -> Result<fmi2Status> {
        self.access.unit.reset();
        self.stop_time = None;
        self.logger.enabled = self.initial_logging;
        self.state = State::Instantiated;
        Ok(fmi2OK)
    }

    /// [`Instance::get_real`] of outputs only.
    #[inline(always)]
    pub fn get_outputs(&mut self, vrs: &[fmi2ValueReference], values: &mut [f64]) -> bool {
        self.access.get_outputs(vrs, values)
    }

    #[inline]
    pub fn get_real(&mut self, vrs: &[fmi2ValueReference], values: &mut [f64]) -> Result<fmi2Status> {
        self.access.get_reals(vrs, values)?;
        Ok(fmi2OK)
    }

    /// [`Instance::set_real`] of admissible inputs only.
    #[inline(always)]
    pub fn set_inputs(&mut self, vrs: &[fmi2ValueReference], values: &[f64]) -> bool {
        self.access.set_inputs(vrs, values)
    }

    /// Sets all values or, if one is refused, none.
    #[inline]
    pub fn set_real(&mut self, vrs: &[fmi2ValueReference], values: &[f64]) -> Result<fmi2Status> {
        let state = self.state;
        self.access.set_reals(vrs, values, &|_, _, slot| settable(state, slot))?;
        Ok(fmi2OK)
    }

    pub fn get_integer(&mut self, vrs: &[fmi2ValueReference], values: &mut [fmi2Integer]) -> Result<fmi2Status> {
        self.access.get_integers(vrs, values)?;
        Ok(fmi2OK)
    }

    pub fn set_integer(&mut self, vrs: &[fmi2ValueReference], values: &[fmi2Integer]) -> Result<fmi2Status> {
        let state = self.state;
        self.access.set_integers(vrs, values, &|_, _, slot| settable(state, slot))?;
        Ok(fmi2OK)
    }

    /// The strings of `vrs`, borrowed from the unit until its next call.
    pub fn get_string(&mut self, vrs: &[fmi2ValueReference]) -> Result<Vec<&std::ffi::CStr>> {
        self.access.get_strings(vrs)
    }

    pub fn set_string(&mut self, vrs: &[fmi2ValueReference], values: &[Option<&str>]) -> Result<fmi2Status> {
        let state = self.state;
        self.access.set_strings(vrs, values, &|_, _, slot| settable(state, slot))?;
        Ok(fmi2OK)
    }

    /// Rejects any value reference: no unit has Boolean variables.
    pub fn no_booleans(&self, vrs: &[fmi2ValueReference]) -> Result<fmi2Status> {
        self.access.none_of(vrs, "Boolean")?;
        Ok(fmi2OK)
    }

    /// `dv_unknown = J dv_known` with `J` the exact partials of outputs and state derivatives
    /// with respect to states and inputs.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[fmi2ValueReference],
        knowns: &[fmi2ValueReference],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result<fmi2Status> {
        self.access.directional(unknowns, knowns, dv_known, dv_unknown)?;
        Ok(fmi2OK)
    }

    // ---- Co-Simulation ----------------------------------------------------------------

    /// [`Instance::do_step`] where it succeeds in the common case (see
    /// [`crate::fmu::Unit::try_step`]).
    #[inline(always)]
    pub fn step(&mut self, current: f64, h: f64) -> bool {
        self.access.try_step(current, h, self.stop_time)
    }

    #[inline]
    pub fn do_step(&mut self, current: f64, h: f64) -> Result<fmi2Status> {
        self.access.check_step(current, h, self.stop_time)?;
        self.access.unit.step(current, h)?;
        Ok(fmi2OK)
    }

    pub fn time(&self) -> f64 {
        self.access.unit.time()
    }

    /// First derivatives of inputs over the coming step; all or none are set.
    pub fn set_input_derivatives(&mut self, vrs: &[fmi2ValueReference], orders: &[fmi2Integer], values: &[f64]) -> Result<fmi2Status> {
        let access = &mut self.access;
        if !access.table().capabilities.can_interpolate_inputs && !vrs.is_empty() {
            return Err("this FMU does not interpolate inputs (canInterpolateInputs = false)".into());
        }
        let mut slopes = Vec::with_capacity(vrs.len());
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let Role::Input(i) = access.typed(vr, Type::Real)?.role else {
                return Err(format!("{} (vr {vr}) is not an input", access.name(vr)).into());
            };
            if order != 1 {
                return Err(format!(
                    "order {order} for {}: this FMU interpolates inputs linearly and takes first derivatives (order 1) only",
                    access.name(vr)
                )
                .into());
            }
            if !value.is_finite() {
                return Err(format!("the derivative of {} (vr {vr}) = {value} is not finite", access.name(vr)).into());
            }
            slopes.push((i, value));
        }
        access.unit.set_input_slopes(&slopes);
        Ok(fmi2OK)
    }

    pub fn get_output_derivatives(&mut self, vrs: &[fmi2ValueReference], orders: &[fmi2Integer], values: &mut [f64]) -> Result<fmi2Status> {
        self.access.output_derivatives(vrs, orders, values)?;
        Ok(fmi2OK)
    }

    // ---- FMU state --------------------------------------------------------------------

    fn save(&self) -> Saved<State> {
        Saved { interface: self.interface, state: self.state, stop_time: self.stop_time, unit: self.access.unit.clone() }
    }

    /// `fmi2GetFMUstate`: a new state, or the given one overwritten.
    pub fn get_state(&mut self, slot: &mut *mut std::ffi::c_void) -> Result<fmi2Status> {
        let saved = self.save();
        self.saved.store(saved, slot)?;
        Ok(fmi2OK)
    }

    pub fn set_state(&mut self, handle: *mut std::ffi::c_void) -> Result<fmi2Status> {
        // A state this instance made fits it: same unit, same interface.
        let saved = self.saved.get(handle)?;
        self.access.unit = saved.unit.clone();
        self.state = saved.state;
        self.stop_time = saved.stop_time;
        Ok(fmi2OK)
    }

    pub fn free_state(&mut self, slot: &mut *mut std::ffi::c_void) -> Result<fmi2Status> {
        self.saved.free(slot)?;
        Ok(fmi2OK)
    }

    pub fn serialize_state(&self, handle: *mut std::ffi::c_void) -> Result<Vec<u8>> {
        Ok(self.saved.get(handle)?.serialize())
    }

    pub fn deserialize_state(&mut self, bytes: &[u8], slot: &mut *mut std::ffi::c_void) -> Result<fmi2Status> {
        let saved = Saved::deserialize(bytes, &self.access.unit, self.interface)?;
        self.saved.store(saved, slot)?;
        Ok(fmi2OK)
    }

    // ---- Model Exchange ---------------------------------------------------------------

    pub fn enter_event_mode(&mut self) -> Result<fmi2Status> {
        self.state = State::EventMode;
        Ok(fmi2OK)
    }

    pub fn enter_continuous_time_mode(&mut self) -> Result<fmi2Status> {
        self.state = State::ContinuousTimeMode;
        Ok(fmi2OK)
    }

    pub fn set_time(&mut self, time: f64) -> Result<fmi2Status> {
        self.access.set_time(time)?;
        Ok(fmi2OK)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<fmi2Status> {
        self.access.set_states(x)?;
        Ok(fmi2OK)
    }

    pub fn get_continuous_states(&self, x: &mut [f64]) -> Result<fmi2Status> {
        self.access.get_states(x)?;
        Ok(fmi2OK)
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<fmi2Status> {
        self.access.derivatives(dx)?;
        Ok(fmi2OK)
    }

    pub fn get_nominals(&self, nominals: &mut [f64]) -> Result<fmi2Status> {
        self.access.nominals(nominals)?;
        Ok(fmi2OK)
    }

    pub fn get_event_indicators(&self, indicators: &[f64]) -> Result<fmi2Status> {
        self.access.event_indicators(indicators.len())?;
        Ok(fmi2OK)
    }
}

/// Whether a variable may be set in `state` (FMI 2.0 §2.2.7), or why not.
fn settable(state: State, slot: Slot) -> std::result::Result<Settable, String> {
    use State::*;
    let settable = match (slot.causality, state) {
        (Causality::Output | Causality::CalculatedParameter | Causality::Local, _) => false,
        (Causality::Input, _) => true,
        (Causality::Parameter, Instantiated | InitializationMode) => true,
        (Causality::Parameter, StepComplete | EventMode) => slot.variability == Variability::Tunable,
        (Causality::Parameter, _) => false,
    };
    if settable {
        return Ok(Settable::Value);
    }
    let why = match (slot.causality, slot.variability) {
        (Causality::Output, _) => "it is an output",
        (Causality::CalculatedParameter, _) => "it is a calculated parameter",
        (Causality::Local, _) => "it is computed by the model",
        (_, Variability::Fixed) => "it is a fixed parameter, settable only before fmi2ExitInitializationMode",
        _ => "in continuous-time mode only inputs can be set",
    };
    Err(format!("in state {state:?}: {why}"))
}
