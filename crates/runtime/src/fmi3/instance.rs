//! FMI 3.0's policy for an instance (a refused call terminates it, §2.3; what may be set in
//! which state), its instantiation, the independent variable, and the intermediate update of
//! Co-Simulation: the importer's callback and the step under way while it runs.

use std::path::Path;

use super::logger::{Callback, Fmi3Sink, Logger};
use super::sequence::{Allowed, State};
use super::{TIME, TYPE_NAMES, fmi3Error, fmi3Fatal, fmi3InstanceEnvironment, fmi3OK, fmi3ValueReference};
use crate::fmu::access::{Access, Settable};
use crate::fmu::logger::{Category, DEFAULT_CATEGORIES, Sink, c_text};
use crate::fmu::{Causality, Interface, RESOURCE_FILE, Role, Slot, Table, Type, Variability, resources};
use crate::instance::{self, Policy};
use ridefmu_core::error::Result;

const _: () = assert!(fmi3OK == instance::OK && fmi3Error == instance::ERROR && fmi3Fatal == instance::FATAL);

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

/// What FMI 3.0 keeps of its own in an instance.
pub struct Fmi3 {
    intermediate: Option<Intermediate>,
    step: Option<Step>,
}

pub type Instance = instance::Instance<Fmi3>;

impl Policy for Fmi3 {
    type State = State;
    type Allowed = Allowed;
    type Sink = Fmi3Sink;

    const INSTANTIATED: State = State::Instantiated;
    const FATAL: State = State::Fatal;
    const STEPPING: State = State::StepMode;
    const EVENT_MODE: State = State::EventMode;

    #[inline(always)]
    fn admits(allowed: Allowed, state: State, interface: Interface) -> bool {
        allowed.admits(state, interface)
    }

    #[inline(always)]
    fn serves(allowed: Allowed, interface: Interface) -> bool {
        allowed.serves(interface)
    }

    fn foreign(function: &str, allowed: Allowed, interface: Interface) -> String {
        let why = allowed.why_not.unwrap_or("it is not available to this interface");
        format!("{function} cannot be called on a {interface:?} instance: {why}")
    }

    /// FMI 3.0's state machine has a refused call end in Terminated, the step under way too.
    fn refused(instance: &mut Instance) -> &'static str {
        if instance.state != State::Fatal {
            instance.state = State::Terminated;
            instance.layer.step = None;
        }
        " (the instance is now Terminated)"
    }

    /// Outside an intermediate update: there only the registered inputs' end values are set.
    #[inline(always)]
    fn takes_inputs(instance: &Instance) -> bool {
        instance.state != State::IntermediateUpdateMode
    }

    fn settable(state: State, interface: Interface, table: &Table, vr: u32, slot: Slot) -> std::result::Result<Settable, String> {
        settable(state, interface, table, vr, slot)
    }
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
        let enabled = if logging_on { DEFAULT_CATEGORIES } else { 0 };
        let logger = Logger::new(Fmi3Sink::new(log_message, environment), enabled);
        Ok(Instance::new(interface, logger, access, Fmi3 { intermediate, step: None }))
    }

    /// The value reference of the independent variable, after the table's variables.
    fn time_vr(&self) -> u32 {
        self.table().variables.len() as u32
    }

    /// [`Instance::begin_step`] where no intermediate update is asked for and the step
    /// succeeds in the common case (see [`crate::fmu::Unit::try_step`]); then the instance
    /// time, for `lastSuccessfulTime`.
    #[inline(always)]
    pub fn step(&mut self, current: f64, h: f64) -> Option<f64> {
        (self.layer.intermediate.is_none() && self.try_step(current, h)).then(|| self.time())
    }

    pub fn enter_initialization_mode(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Result<()> {
        // The tolerance is accepted and unused: stepping is exact.
        if let Some(tolerance) = tolerance
            && !(tolerance.is_finite() && tolerance > 0.0)
        {
            return Err(format!("tolerance = {tolerance} must be finite and > 0").into());
        }
        self.start(start, stop)?;
        self.state = State::InitializationMode;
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
        self.set_reals(vrs, values)
    }

    pub fn get_int32(&mut self, vrs: &[fmi3ValueReference], values: &mut [i32]) -> Result<()> {
        self.not_time(vrs)?;
        self.get_integers(vrs, values)
    }

    pub fn set_int32(&mut self, vrs: &[fmi3ValueReference], values: &[i32]) -> Result<()> {
        self.not_time(vrs)?;
        self.not_intermediate()?;
        self.set_integers(vrs, values)
    }

    pub fn get_string(&mut self, vrs: &[fmi3ValueReference], out: &mut [*const std::ffi::c_char]) -> Result<()> {
        self.not_time(vrs)?;
        self.get_strings(vrs, out)
    }

    pub fn set_string(&mut self, vrs: &[fmi3ValueReference], values: &[Option<&str>]) -> Result<()> {
        self.not_time(vrs)?;
        self.not_intermediate()?;
        self.set_strings(vrs, values)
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
        let intermediate = self.layer.intermediate.as_ref().expect("Intermediate Update Mode has a callback");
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
        let step = self.layer.step.as_mut().expect("Intermediate Update Mode has a step under way");
        step.ends.extend(ends);
        Ok(())
    }

    // ---- Co-Simulation ----------------------------------------------------------------

    /// Checks a communication step and takes it, or, with an intermediate-update callback,
    /// enters Intermediate Update Mode and returns the callback to make at the step's end, where
    /// the importer may set the inputs' end values: the inputs then move linearly over the step
    /// (first-order hold), as FMI 2.0's input derivatives made them. [`Instance::end_step`]
    /// finishes the step.
    #[inline]
    pub fn begin_step(&mut self, current: f64, h: f64) -> Result<Option<Update>> {
        self.access.check_step(current, h, self.stop_time)?;
        match &self.layer.intermediate {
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
                self.layer.step = Some(Step { current, h, ends: Vec::new() });
                self.state = State::IntermediateUpdateMode;
                Ok(Some(update))
            }
        }
    }

    /// The step [`Instance::begin_step`] started, after the callback returned.
    pub fn end_step(&mut self) -> Result<()> {
        let Some(step) = self.layer.step.take() else {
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
        self.output_derivatives(vrs, orders, values)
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
    pub fn directional_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        self.no_time_partials(unknowns, knowns)?;
        self.directional(unknowns, knowns, seed, sensitivity)
    }

    /// `sensitivityᵀ = seedᵀ J`.
    pub fn adjoint_derivative(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        self.no_time_partials(unknowns, knowns)?;
        self.access.adjoint(unknowns, knowns, seed, sensitivity)
    }

    // ---- Model Exchange ---------------------------------------------------------------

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
