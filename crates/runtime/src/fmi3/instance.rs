//! An FMI 3.0 instance: the unit plus FMI 3.0's state machine, the logger, the FMU states it
//! made and, in Co-Simulation, the importer's intermediate-update callback.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use super::logger::{Callback, Fmi3Sink, Logger};
use super::sequence::{Allowed, State};
use super::{TIME, TYPE_NAMES, fmi3Error, fmi3Fatal, fmi3InstanceEnvironment, fmi3OK, fmi3Status, fmi3ValueReference};
use crate::fmu::access::{Access, Settable};
use crate::fmu::logger::{ALL_CATEGORIES, Category, Sink, c_text};
use crate::fmu::saved::{Registry, Saved};
use crate::fmu::{Causality, Interface, RESOURCE_FILE, Role, Slot, Table, Type, Variability, resources};
use ridefmu_core::error::{Error, Result};

pub type IntermediateUpdate = unsafe extern "C" fn(fmi3InstanceEnvironment, f64, bool, bool, bool, bool, *mut bool, *mut f64);

/// The importer's intermediate-update callback and the inputs it registered for it.
#[derive(Clone)]
struct Intermediate {
    callback: IntermediateUpdate,
    environment: fmi3InstanceEnvironment,
    /// Value references of `requiredIntermediateVariables`.
    inputs: Vec<u32>,
}

/// A callback that `fmi3DoStep` is to make, outside any borrow of the instance (the importer
/// calls back into it).
pub struct Update {
    pub callback: IntermediateUpdate,
    pub environment: fmi3InstanceEnvironment,
    pub time: f64,
    pub set_requested: bool,
}

/// The communication step under way while the intermediate-update callback runs.
struct Step {
    current: f64,
    h: f64,
    /// The inputs' values at the end of the step, as the importer set them in the callback.
    ends: Vec<(usize, f64)>,
}

/// What the importer asked for at instantiation.
pub enum Kind<'a> {
    ModelExchange,
    CoSimulation { event_mode_used: bool, required: &'a [u32], intermediate_update: Option<IntermediateUpdate> },
}

pub struct Instance {
    interface: Interface,
    state: State,
    logger: Logger,
    /// Categories enabled at instantiation, restored by `fmi3Reset`.
    initial_logging: u8,
    access: Access,
    stop_time: Option<f64>,
    saved: Registry<State>,
    intermediate: Option<Intermediate>,
    step: Option<Step>,
}

/// Why an instantiation created no instance; FMI 3.0 requires the reason to be logged.
pub struct Refusal {
    reason: String,
    sink: Option<Fmi3Sink>,
}

impl Refusal {
    pub fn new(reason: String, environment: fmi3InstanceEnvironment, log_message: Option<Callback>) -> Refusal {
        Refusal { reason, sink: log_message.map(|callback| Fmi3Sink::new(Some(callback), environment)) }
    }

    pub fn report(&self) {
        match &self.sink {
            Some(sink) => sink.send(fmi3Error, &c_text(Fmi3Sink::CATEGORIES[Category::Error as usize].0), &self.reason),
            None => eprintln!("{}", self.reason),
        }
    }
}

impl Instance {
    /// Checks the arguments of `fmi3InstantiateModelExchange` or `fmi3InstantiateCoSimulation`
    /// (`function`) and creates the instance.
    /// `strings` are the instance name, the instantiation token and the resource path.
    pub fn instantiate(
        function: &str,
        (name, token, resource_path): (Option<&str>, Option<&str>, Option<&str>),
        logging_on: bool,
        environment: fmi3InstanceEnvironment,
        log_message: Option<Callback>,
        kind: Kind,
    ) -> std::result::Result<Box<Instance>, Refusal> {
        let refuse = |reason: String| Refusal::new(format!("{function}: {reason}"), environment, log_message);
        if name.is_none_or(|n| n.trim().is_empty()) {
            return Err(refuse("the instance name is NULL, empty or only white space".into()));
        }
        let token = token.ok_or_else(|| refuse("instantiationToken is NULL".into()))?;
        let path = resource_path
            .ok_or_else(|| refuse(format!("resourcePath is NULL: this FMU reads what it simulates from resources/{RESOURCE_FILE}")))?;
        let definition =
            resources::definition(Path::new(path), &format!("resourcePath {path:?}"), "instantiationToken", token).map_err(refuse)?;
        let access = Access::new(definition.instantiate(), TYPE_NAMES);
        let (interface, intermediate) = match kind {
            Kind::ModelExchange => (Interface::ModelExchange, None),
            Kind::CoSimulation { event_mode_used, required, intermediate_update } => {
                if event_mode_used {
                    return Err(refuse(
                        "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation (hasEventMode = false)".into(),
                    ));
                }
                for &vr in required {
                    intermediate_input(access.table(), vr).map_err(refuse)?;
                }
                let intermediate = match intermediate_update {
                    Some(callback) => Some(Intermediate { callback, environment, inputs: required.to_vec() }),
                    None if required.is_empty() => None,
                    None => return Err(refuse("requiredIntermediateVariables are given, but intermediateUpdate is NULL".into())),
                };
                (Interface::CoSimulation, intermediate)
            }
        };
        let enabled = if logging_on { ALL_CATEGORIES } else { 0 };
        Ok(Box::new(Instance {
            interface,
            state: State::Instantiated,
            logger: Logger::new(Fmi3Sink::new(log_message, environment), enabled),
            initial_logging: enabled,
            access,
            stop_time: None,
            saved: Registry::default(),
            intermediate,
            step: None,
        }))
    }

    pub fn log(&self, status: fmi3Status, category: Category, message: &str) {
        self.logger.log(status, category, message);
    }

    fn table(&self) -> &Table {
        self.access.table()
    }

    /// The value reference of the independent variable, after the table's variables.
    fn time_vr(&self) -> u32 {
        self.table().variables.len() as u32
    }

    /// Runs one FMI function: logs the call, then as [`Instance::run`].
    #[inline(always)]
    pub fn call<T>(
        &mut self,
        function: &str,
        allowed: Allowed,
        arguments: impl FnOnce() -> String,
        body: impl FnOnce(&mut Instance) -> Result<T>,
    ) -> std::result::Result<T, fmi3Status> {
        if self.logger.logs_calls() {
            self.log_call(function, arguments);
        }
        self.run(function, allowed, body)
    }

    /// The fast path of a master's per-step call, as the FMI 2.0 layer's: `work` runs where
    /// the call is admitted in this state and not logged, and says whether it did all of it
    /// (changing nothing where not). `None` leaves the call to [`Instance::call`], which does
    /// it or finds and reports what is wrong; the fast path builds no error and no message.
    #[inline(always)]
    pub fn fast(&mut self, function: &str, allowed: Allowed, work: impl FnOnce(&mut Instance) -> bool) -> Option<fmi3Status> {
        if self.logger.logs_calls() || !allowed.admits(self.state, self.interface) {
            return None;
        }
        match catch_unwind(AssertUnwindSafe(|| work(self))) {
            Ok(true) => Some(fmi3OK),
            Ok(false) => None,
            Err(panic) => Some(self.panicked(function, panic)),
        }
    }

    /// [`Instance::get_float64`] of outputs only.
    #[inline(always)]
    pub fn get_outputs(&mut self, vrs: &[fmi3ValueReference], values: &mut [f64]) -> bool {
        self.access.get_outputs(vrs, values)
    }

    /// [`Instance::set_float64`] of admissible inputs only, outside an intermediate update.
    #[inline(always)]
    pub fn set_inputs(&mut self, vrs: &[fmi3ValueReference], values: &[f64]) -> bool {
        self.state != State::IntermediateUpdateMode && self.access.set_inputs(vrs, values)
    }

    /// [`Instance::begin_step`] where no intermediate update is asked for and the step
    /// succeeds in the common case (see [`crate::fmu::Unit::try_step`]); then the instance
    /// time, for `lastSuccessfulTime`.
    #[inline(always)]
    pub fn step(&mut self, current: f64, h: f64) -> Option<f64> {
        (self.intermediate.is_none() && self.access.try_step(current, h, self.stop_time)).then(|| self.access.unit.time())
    }

    /// Checks the calling sequence and runs `body`; its error becomes a logged `fmi3Error` and
    /// the Terminated state (FMI 3.0 §2.3), a panic `fmi3Fatal`. Inlined with everything but
    /// the value or a plain status out of line and cold, as the FMI 2.0 layer's.
    #[inline(always)]
    pub fn run<T>(
        &mut self,
        function: &str,
        allowed: Allowed,
        body: impl FnOnce(&mut Instance) -> Result<T>,
    ) -> std::result::Result<T, fmi3Status> {
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            if !allowed.serves(self.interface) || !allowed.admits(self.state, self.interface) {
                return Err(self.out_of_sequence(function, allowed));
            }
            body(self).map_err(|error| self.failed(function, &error))
        }));
        outcome.unwrap_or_else(|panic| Err(self.panicked(function, panic)))
    }

    #[cold]
    #[inline(never)]
    fn log_call(&self, function: &str, arguments: impl FnOnce() -> String) {
        let arguments = arguments();
        self.log(fmi3OK, Category::Calls, &format!("{function}({arguments})"));
    }

    #[cold]
    #[inline(never)]
    fn out_of_sequence(&mut self, function: &str, allowed: Allowed) -> fmi3Status {
        let why = if allowed.serves(self.interface) {
            format!("{function} is not allowed in state {:?} of a {:?} instance", self.state, self.interface)
        } else {
            let why = allowed.why_not.unwrap_or("it is not available to this interface");
            format!("{function} cannot be called on a {:?} instance: {why}", self.interface)
        };
        self.failed(function, &Error::Invalid(format!("illegal call sequence: {why}")))
    }

    #[cold]
    #[inline(never)]
    fn failed(&mut self, function: &str, error: &Error) -> fmi3Status {
        if self.state != State::Fatal {
            self.state = State::Terminated;
            self.step = None;
        }
        self.log(fmi3Error, Category::Error, &format!("{function}: {error} (the instance is now Terminated)"));
        fmi3Error
    }

    #[cold]
    #[inline(never)]
    fn panicked(&mut self, function: &str, panic: Box<dyn std::any::Any + Send>) -> fmi3Status {
        self.state = State::Fatal;
        self.log(fmi3Fatal, Category::Fatal, &format!("{function}: internal error: {}", crate::ffi::panic_text(&*panic)));
        fmi3Fatal
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[Option<&str>]) -> Result<()> {
        self.logger.switch(on, categories)?;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<()> {
        // The tolerance is accepted and unused: stepping is exact.
        if let Some(tolerance) = tolerance
            && !(tolerance.is_finite() && tolerance > 0.0)
        {
            return Err(format!("tolerance = {tolerance} must be finite and > 0").into());
        }
        self.access.start(start, stop)?;
        self.stop_time = stop;
        self.state = State::InitializationMode;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<()> {
        self.access.unit.initialize()?;
        self.state = match self.interface {
            Interface::CoSimulation => State::StepMode,
            Interface::ModelExchange => State::EventMode,
        };
        Ok(())
    }

    pub fn enter(&mut self, state: State) -> Result<()> {
        self.state = state;
        Ok(())
    }

    pub fn reset(&mut self) -> Result<()> {
        self.access.unit.reset();
        self.stop_time = None;
        self.logger.enabled = self.initial_logging;
        self.state = State::Instantiated;
        Ok(())
    }

    // ---- Values -----------------------------------------------------------------------

    /// Refuses `nValues` that do not fit: every variable is a scalar.
    pub fn scalars(n_value_references: usize, n_values: usize) -> Result<()> {
        if n_values == n_value_references {
            Ok(())
        } else {
            Err(format!(
                "nValues = {n_values}, but the {n_value_references} value references are scalars: {n_value_references} values are expected"
            )
            .into())
        }
    }

    fn not_time(&self, vrs: &[u32]) -> Result<()> {
        let time = self.time_vr();
        if vrs.contains(&time) {
            return Err(format!("{TIME} (vr {time}) is the independent variable: it is not set by value, and it is a Float64").into());
        }
        Ok(())
    }

    #[inline]
    pub fn get_float64(&mut self, vrs: &[fmi3ValueReference], values: &mut [f64]) -> Result<()> {
        let time = self.time_vr();
        if !vrs.contains(&time) {
            return self.access.get_reals(vrs, values);
        }
        for (&vr, value) in vrs.iter().zip(values) {
            if vr == time {
                *value = self.access.unit.time();
            } else {
                self.access.get_reals(&[vr], std::slice::from_mut(value))?;
            }
        }
        Ok(())
    }

    /// Sets all values or, if one is refused, none.
    #[inline]
    pub fn set_float64(&mut self, vrs: &[fmi3ValueReference], values: &[f64]) -> Result<()> {
        let time = self.time_vr();
        if vrs.contains(&time) {
            return Err(format!("{TIME} (vr {time}) is the independent variable: it cannot be set").into());
        }
        if self.state == State::IntermediateUpdateMode {
            return self.set_intermediate(vrs, values);
        }
        let (state, interface) = (self.state, self.interface);
        self.access.set_reals(vrs, values, &|table, vr, slot| settable(state, interface, table, vr, slot))
    }

    pub fn get_int32(&mut self, vrs: &[fmi3ValueReference], values: &mut [i32]) -> Result<()> {
        self.not_time(vrs)?;
        self.access.get_integers(vrs, values)
    }

    pub fn set_int32(&mut self, vrs: &[fmi3ValueReference], values: &[i32]) -> Result<()> {
        self.not_time(vrs)?;
        let (state, interface) = (self.state, self.interface);
        self.not_intermediate()?;
        self.access.set_integers(vrs, values, &|table, vr, slot| settable(state, interface, table, vr, slot))
    }

    /// The strings of `vrs`, borrowed from the unit until its next call.
    pub fn get_string(&mut self, vrs: &[fmi3ValueReference]) -> Result<Vec<&std::ffi::CStr>> {
        self.not_time(vrs)?;
        self.access.get_strings(vrs)
    }

    pub fn set_string(&mut self, vrs: &[fmi3ValueReference], values: &[Option<&str>]) -> Result<()> {
        self.not_time(vrs)?;
        self.not_intermediate()?;
        let (state, interface) = (self.state, self.interface);
        self.access.set_strings(vrs, values, &|table, vr, slot| settable(state, interface, table, vr, slot))
    }

    /// Refuses any value reference for a type (`name`) the units never have.
    pub fn none_of(&self, vrs: &[fmi3ValueReference], name: &str) -> Result<()> {
        let time = self.time_vr();
        if let Some(&vr) = vrs.first()
            && vr == time
        {
            return Err(format!("{TIME} (vr {time}) is not a {name} variable: it is a Float64").into());
        }
        if let Some(&vr) = vrs.iter().find(|&&vr| vr > time) {
            return Err(format!("value reference {vr} is unknown (this model has value references 0 to {time})").into());
        }
        self.access.none_of(vrs, name)
    }

    fn not_intermediate(&self) -> Result<()> {
        if self.state == State::IntermediateUpdateMode {
            return Err(
                "in Intermediate Update Mode only the continuous inputs registered as requiredIntermediateVariables can be set".into()
            );
        }
        Ok(())
    }

    /// An input value at the end of the step under way, from the intermediate-update callback.
    fn set_intermediate(&mut self, vrs: &[u32], values: &[f64]) -> Result<()> {
        let intermediate = self.intermediate.as_ref().expect("Intermediate Update Mode has a callback");
        let mut ends = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let i = intermediate_input(self.table(), vr)?;
            if !intermediate.inputs.contains(&vr) {
                return Err(
                    format!("{} (vr {vr}) is not among the requiredIntermediateVariables of this instance", self.access.name(vr)).into()
                );
            }
            if !value.is_finite() {
                return Err(format!("{} (vr {vr}) = {value} is not finite", self.access.name(vr)).into());
            }
            ends.push((i, value));
        }
        let step = self.step.as_mut().expect("Intermediate Update Mode has a step under way");
        step.ends.extend(ends);
        Ok(())
    }

    // ---- Co-Simulation ----------------------------------------------------------------

    pub fn time(&self) -> f64 {
        self.access.unit.time()
    }

    /// Checks a communication step and takes it, or, with an intermediate-update callback,
    /// enters Intermediate Update Mode and returns the callback to make at the step's end, where
    /// the importer may set the inputs' end values: the inputs then move linearly over the step
    /// (first-order hold), as FMI 2.0's input derivatives made them. [`Instance::end_step`]
    /// finishes the step.
    #[inline]
    pub fn begin_step(&mut self, current: f64, h: f64) -> Result<Option<Update>> {
        self.access.check_step(current, h, self.stop_time)?;
        match &self.intermediate {
            None => {
                self.access.unit.step(current, h)?;
                Ok(None)
            }
            Some(intermediate) => {
                let update = Update {
                    callback: intermediate.callback,
                    environment: intermediate.environment,
                    time: current + h,
                    set_requested: !intermediate.inputs.is_empty(),
                };
                self.step = Some(Step { current, h, ends: Vec::new() });
                self.state = State::IntermediateUpdateMode;
                Ok(Some(update))
            }
        }
    }

    /// The step [`Instance::begin_step`] started, after the callback returned.
    pub fn end_step(&mut self) -> Result<()> {
        let Some(step) = self.step.take() else {
            return Err("the step was not taken: a call in the intermediate update was refused".into());
        };
        self.state = State::StepMode;
        let start: Vec<f64> = step.ends.iter().map(|&(i, _)| self.access.unit.real(Role::Input(i))).collect();
        let slopes: Vec<(usize, f64)> = step.ends.iter().zip(&start).map(|(&(i, end), u)| (i, (end - u) / step.h)).collect();
        if let Some((i, _)) = slopes.iter().find(|(_, s)| !s.is_finite()) {
            let name = &self.table().variables[self.table().with_role(Role::Input(*i)).expect("an input")].name;
            return Err(format!("the change of {name} over the step is too large for a slope").into());
        }
        self.access.unit.set_input_slopes(&slopes);
        if let Err(e) = self.access.unit.step(step.current, step.h) {
            // The slopes were for this step only: nothing of the refused step remains.
            self.access.unit.set_input_slopes(&slopes.iter().map(|&(i, _)| (i, 0.0)).collect::<Vec<_>>());
            return Err(e);
        }
        // The inputs end exactly at the values set (checked when set), not at start + slope · h.
        let inputs = self.access.unit.inputs_mut();
        for &(i, end) in &step.ends {
            inputs[i] = end;
        }
        Ok(())
    }

    pub fn get_output_derivatives(&mut self, vrs: &[fmi3ValueReference], orders: &[i32], values: &mut [f64]) -> Result<()> {
        self.not_time(vrs)?;
        self.access.output_derivatives(vrs, orders, values)
    }

    // ---- Partial derivatives ----------------------------------------------------------

    fn no_time_partials(&self, unknowns: &[u32], knowns: &[u32]) -> Result<()> {
        let time = self.time_vr();
        if unknowns.contains(&time) || knowns.contains(&time) {
            return Err(
                format!("{TIME} (vr {time}): partial derivatives with respect to or of the independent variable are not provided").into()
            );
        }
        Ok(())
    }

    /// `sensitivity = J seed`, `J` the exact partials of outputs and state derivatives with
    /// respect to continuous states and inputs.
    pub fn directional(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        self.no_time_partials(unknowns, knowns)?;
        self.access.directional(unknowns, knowns, seed, sensitivity)
    }

    /// `sensitivityᵀ = seedᵀ J`.
    pub fn adjoint(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        self.no_time_partials(unknowns, knowns)?;
        self.access.adjoint(unknowns, knowns, seed, sensitivity)
    }

    // ---- FMU state --------------------------------------------------------------------

    pub fn get_state(&mut self, slot: &mut *mut std::ffi::c_void) -> Result<()> {
        let saved = Saved { interface: self.interface, state: self.state, stop_time: self.stop_time, unit: self.access.unit.clone() };
        self.saved.store(saved, slot)
    }

    pub fn set_state(&mut self, handle: *mut std::ffi::c_void) -> Result<()> {
        // A state this instance made fits it: same unit, same interface.
        let saved = self.saved.get(handle)?;
        self.access.unit = saved.unit.clone();
        self.state = saved.state;
        self.stop_time = saved.stop_time;
        Ok(())
    }

    pub fn free_state(&mut self, slot: &mut *mut std::ffi::c_void) -> Result<()> {
        self.saved.free(slot)
    }

    pub fn serialize_state(&self, handle: *mut std::ffi::c_void) -> Result<Vec<u8>> {
        Ok(self.saved.get(handle)?.serialize())
    }

    pub fn deserialize_state(&mut self, bytes: &[u8], slot: &mut *mut std::ffi::c_void) -> Result<()> {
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

    pub fn get_event_indicators(&self, n: usize) -> Result<()> {
        self.access.event_indicators(n)
    }

    pub fn continuous_states(&self) -> usize {
        self.table().states.len()
    }
}

/// The input index of an intermediate variable: a continuous Float64 input of a unit that
/// interpolates its inputs (`intermediateUpdate = "true"` in the modelDescription).
fn intermediate_input(table: &Table, vr: u32) -> std::result::Result<usize, String> {
    let slot = table
        .slots
        .get(vr as usize)
        .ok_or_else(|| format!("value reference {vr} is unknown (this model has value references 0 to {})", table.slots.len()))?;
    match slot.role {
        Role::Input(i)
            if slot.ty == Type::Real && slot.variability == Variability::Continuous && table.capabilities.can_interpolate_inputs =>
        {
            Ok(i)
        }
        _ => Err(format!(
            "{} (vr {vr}) is not an intermediate variable: only the continuous inputs have intermediateUpdate = true",
            table.variables[vr as usize].name
        )),
    }
}

/// Whether a variable may be set in `state` of an `interface` instance (FMI 3.0 §2.3, §3.2,
/// §4.2), and how, or why not.
fn settable(state: State, interface: Interface, table: &Table, vr: u32, slot: Slot) -> std::result::Result<Settable, String> {
    use State::*;
    let continuous_state = table.state_of_variable(vr as usize);
    let settable = match (slot.causality, state) {
        (Causality::Input, _) => true,
        (Causality::Parameter, Instantiated | InitializationMode) => true,
        (Causality::Parameter, EventMode | StepMode) => slot.variability == Variability::Tunable,
        (Causality::Output | Causality::Local, EventMode | ContinuousTimeMode) if interface == Interface::ModelExchange => {
            return continuous_state.map(Settable::State).ok_or_else(|| format!("in state {state:?}: {}", computed(slot.causality)));
        }
        _ => false,
    };
    if settable {
        return Ok(Settable::Value);
    }
    let why = match (slot.causality, slot.variability) {
        (Causality::Output | Causality::Local, _) if continuous_state.is_some() && interface == Interface::ModelExchange => {
            "it is a continuous state, set in Event and Continuous-Time Mode"
        }
        (Causality::Output | Causality::Local | Causality::CalculatedParameter, _) => computed(slot.causality),
        (_, Variability::Fixed) => "it is a fixed parameter, settable only before fmi3ExitInitializationMode",
        _ => "in Continuous-Time Mode only continuous inputs and continuous states can be set",
    };
    Err(format!("in state {state:?}: {why}"))
}

fn computed(causality: Causality) -> &'static str {
    match causality {
        Causality::Output => "it is an output",
        Causality::CalculatedParameter => "it is a calculated parameter",
        _ => "it is computed by the model",
    }
}
