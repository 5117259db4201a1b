//! FMI 2.0's policy for an instance (a refused call changes nothing; what may be set in which
//! state, §2.2.7), its instantiation and the functions only FMI 2.0 has.

use std::path::PathBuf;

use super::logger::{Fmi2Sink, Logger};
use super::sequence::{Allowed, Interface, State};
use super::{
    fmi2CallbackFunctions, fmi2CoSimulation, fmi2Error, fmi2Fatal, fmi2Integer, fmi2ModelExchange, fmi2OK, fmi2Type, fmi2ValueReference,
};
use crate::fmu::access::{Access, Settable};
use crate::fmu::logger::{Category, DEFAULT_CATEGORIES};
use crate::fmu::{Causality, RESOURCE_FILE, Role, Slot, Table, Type, Variability, resources};
use crate::instance::{self, Policy};
use ridefmu_core::error::Result;

const _: () = assert!(fmi2OK == instance::OK && fmi2Error == instance::ERROR && fmi2Fatal == instance::FATAL);

/// FMI 2.0's names of the value types.
const TYPE_NAMES: [&str; 3] = ["Real", "Integer", "String"];

/// FMI 2.0 keeps nothing of its own in an instance.
pub struct Fmi2;

pub type Instance = instance::Instance<Fmi2>;

impl Policy for Fmi2 {
    type State = State;
    type Allowed = Allowed;
    type Sink = Fmi2Sink;

    const INSTANTIATED: State = State::Instantiated;
    const FATAL: State = State::Fatal;
    const STEPPING: State = State::StepComplete;
    const EVENT_MODE: State = State::EventMode;

    #[inline(always)]
    fn admits(allowed: Allowed, state: State, interface: Interface) -> bool {
        allowed.admits(state, interface)
    }

    #[inline(always)]
    fn serves(allowed: Allowed, interface: Interface) -> bool {
        allowed.interface().is_none_or(|only| only == interface)
    }

    fn foreign(function: &str, allowed: Allowed, interface: Interface) -> String {
        format!("{function} is a {:?} function and this is a {interface:?} instance", allowed.interface().unwrap_or(interface))
    }

    /// A refused call changes nothing: the instance stays usable.
    fn refused(_: &mut Instance) -> &'static str {
        ""
    }

    #[inline(always)]
    fn takes_inputs(_: &Instance) -> bool {
        true
    }

    fn settable(state: State, _: Interface, _: &Table, _: u32, slot: Slot) -> std::result::Result<Settable, String> {
        settable(state, slot)
    }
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
        let enabled = if logging_on { DEFAULT_CATEGORIES } else { 0 };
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
        Ok(Instance::new(interface, logger, Access::new(definition.instantiate(), TYPE_NAMES), Fmi2))
    }

    /// Rejects any value reference: no unit has Boolean variables.
    pub fn no_booleans(&self, vrs: &[fmi2ValueReference]) -> Result<()> {
        self.access.none_of(vrs, "Boolean")
    }

    // ---- Co-Simulation ----------------------------------------------------------------

    #[inline]
    pub fn do_step(&mut self, current: f64, h: f64) -> Result<()> {
        self.access.check_step(current, h, self.stop_time)?;
        self.access.unit.step(current, h)
    }

    /// First derivatives of inputs over the coming step; all or none are set.
    pub fn set_input_derivatives(&mut self, vrs: &[fmi2ValueReference], orders: &[fmi2Integer], values: &[f64]) -> Result<()> {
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
        Ok(())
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
