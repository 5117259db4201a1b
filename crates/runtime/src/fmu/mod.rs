//! What an FMU is, whatever the FMI version: its variable table (names, types, causality,
//! variability, units, starts), its capabilities, and the running [`Unit`] behind an instance.
//! The FMI layers ([`crate::fmi2`], [`crate::fmi3`]) serve a unit through this table and write the
//! modelDescription from it, so that ABI and XML cannot disagree; they never name a unit.

pub mod access;
mod car;
pub mod catalog;
pub mod controller;
pub mod logger;
pub mod resources;
pub mod road;
pub mod saved;
pub mod state;
pub mod structure;
pub mod xml;

use std::sync::Arc;

pub use catalog::Definition;

use ridefmu_core::error::Result;
use ridefmu_core::si::Unit as SiUnit;

/// The name of the file in an FMU's `resources/` folder that says what the FMU simulates (for a
/// car, its model file); its content is part of the GUID.
pub const RESOURCE_FILE: &str = "model.toml";

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

/// The value type of a variable (FMI 2.0 Real, Integer, String; FMI 3.0 Float64, Int32, String).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    Real,
    Integer,
    String,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    String(String),
}

/// What a variable stands for inside its unit; the indices are the unit's own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    Parameter(usize),
    /// Start value of continuous state `j`.
    Start(usize),
    Input(usize),
    Output(usize),
    /// A calculated parameter (e.g. a natural frequency).
    Calculated(usize),
    /// Time derivative of continuous state `j`, `der(...)` for Model Exchange.
    Derivative(usize),
    /// Event indicator `k` of a nonlinear model, for Model Exchange.
    EventIndicator(usize),
}

/// One variable; its value reference is its index in [`Table::variables`].
#[derive(Clone, Debug)]
pub struct Variable {
    pub name: String,
    pub description: String,
    pub ty: Type,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub unit: Option<SiUnit>,
    pub start: Option<Start>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub role: Role,
    /// Index of the variable this one is the time derivative of.
    pub derivative: Option<usize>,
}

/// How a variable is used: the causality, variability and initial of the combinations units
/// declare.
#[derive(Clone, Copy, Debug)]
pub struct Usage {
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
}

impl Usage {
    pub const TUNABLE_PARAMETER: Usage = Usage::new(Causality::Parameter, Variability::Tunable, Some(Initial::Exact));
    pub const FIXED_PARAMETER: Usage = Usage::new(Causality::Parameter, Variability::Fixed, Some(Initial::Exact));
    pub const CALCULATED_PARAMETER: Usage = Usage::new(Causality::CalculatedParameter, Variability::Tunable, Some(Initial::Calculated));
    pub const INPUT: Usage = Usage::new(Causality::Input, Variability::Continuous, None);
    pub const OUTPUT: Usage = Usage::new(Causality::Output, Variability::Continuous, Some(Initial::Calculated));
    /// A local variable the unit computes: a state derivative `der(...)`, an event indicator.
    pub const CALCULATED_LOCAL: Usage = Usage::new(Causality::Local, Variability::Continuous, Some(Initial::Calculated));

    const fn new(causality: Causality, variability: Variability, initial: Option<Initial>) -> Usage {
        Usage { causality, variability, initial }
    }
}

impl Variable {
    /// A variable with no start value, bounds or derivative link; units add those by struct
    /// update where they have them.
    pub fn new(
        name: impl Into<String>,
        description: impl Into<String>,
        ty: Type,
        usage: Usage,
        unit: Option<SiUnit>,
        role: Role,
    ) -> Variable {
        Variable {
            name: name.into(),
            description: description.into(),
            ty,
            causality: usage.causality,
            variability: usage.variability,
            initial: usage.initial,
            unit,
            start: None,
            min: None,
            max: None,
            role,
            derivative: None,
        }
    }
}

/// What the FMI layer needs of a variable on every call, packed apart from names and
/// descriptions so that value-reference lookups stay in cache.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    pub ty: Type,
    pub role: Role,
    pub causality: Causality,
    pub variability: Variability,
}

/// What a unit can do beyond stepping with held inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// Input derivatives of order 1 make a step exact for inputs linear over it.
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub provides_directional_derivative: bool,
}

/// Which FMI interface an instance was created for (the FMI 2.0 `fmi2Type` values).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    ModelExchange = 0,
    CoSimulation = 1,
}

/// The FMI version of an FMU edition (of a layer, a saved state, a package).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edition {
    Fmi2 = 0,
    Fmi3 = 1,
}

impl Edition {
    pub fn name(self) -> &'static str {
        match self {
            Edition::Fmi2 => "FMI 2.0",
            Edition::Fmi3 => "FMI 3.0",
        }
    }
}

/// No index, in [`Table::output_of`] and [`Table::input_of`].
pub const NONE: u32 = u32::MAX;

/// A value reference as an input: a master's per-step value `v` with `least ≤ v ≤ f64::MAX`
/// is admissible and goes straight to input `index`; anything else (not finite, below the
/// input's `min`, or for a variable that is no input, whose `least` is +∞) takes the checked
/// path, which refuses it with a message.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Input {
    pub index: u32,
    pub least: f64,
}

impl Input {
    #[inline(always)]
    pub fn admits(self, v: f64) -> bool {
        v >= self.least && v <= f64::MAX
    }
}

/// An FMU's variables and everything derived from them once.
#[derive(Debug)]
pub struct Table {
    /// Model name and model identifier.
    pub name: String,
    /// The modelDescription's description.
    pub description: String,
    pub variables: Vec<Variable>,
    /// `variables` reduced to their slots, indexed by value reference.
    pub slots: Vec<Slot>,
    /// The variable holding each continuous state.
    pub states: Vec<usize>,
    /// The output index of each value reference ([`NONE`] where it is no output): the
    /// variables a master reads on every step, found without a `match`.
    pub output_of: Vec<u32>,
    /// The input of each value reference, and the least value that goes straight to the unit.
    pub input_of: Vec<Input>,
    pub capabilities: Capabilities,
    /// The content of the FMU's [`RESOURCE_FILE`].
    pub resource: String,
    pub guid: String,
}

/// The GUID of an FMU whose resource file is `resource` and whose whole content `text` states:
/// a UUID (version 8, RFC 9562) whose first half digests the resource file alone, so that an
/// instance checks the file it is handed against its importer's GUID before reading it as a
/// model, and whose second half digests everything. Each digest is a name-based (SHA-1) UUID's
/// first 8 bytes.
pub fn guid(resource: &[u8], text: &str) -> String {
    let digest = |bytes: &[u8]| uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_URL, bytes).into_bytes();
    let mut bytes = digest(resource);
    bytes[8..].copy_from_slice(&digest(text.as_bytes())[..8]);
    format!("{{{}}}", uuid::Uuid::new_v8(bytes))
}

/// Whether `guid` is one [`guid`] made for a resource file of these bytes: its first half
/// (the 8 bytes v8 leaves the resource digest, less the 4 version bits).
pub fn guid_fits_resource(guid: &str, resource: &[u8]) -> bool {
    let first_half =
        |g: &str| uuid::Uuid::parse_str(g.trim_start_matches('{').trim_end_matches('}')).ok().map(|u| u.into_bytes()[..8].to_vec());
    first_half(guid).is_some_and(|given| Some(given) == first_half(&self::guid(resource, "")))
}

impl Table {
    /// Completes a table from its variables: slots, lookups and the [`guid`] of every
    /// variable's name, value reference, causality, variability, initial, unit and start, and of
    /// the resource file, so that it changes exactly when the FMU's content does.
    pub fn new(name: String, description: String, variables: Vec<Variable>, capabilities: Capabilities, resource: String) -> Table {
        let slots: Vec<Slot> =
            variables.iter().map(|v| Slot { ty: v.ty, role: v.role, causality: v.causality, variability: v.variability }).collect();
        let output_of = slots.iter().map(|s| if let Role::Output(o) = s.role { o as u32 } else { NONE }).collect();
        let input_of = variables
            .iter()
            .map(|v| match v.role {
                Role::Input(i) => Input { index: i as u32, least: v.min.unwrap_or(f64::NEG_INFINITY).max(-f64::MAX) },
                _ => Input { index: NONE, least: f64::INFINITY },
            })
            .collect();
        let derivatives: Vec<&Variable> = variables.iter().filter(|v| v.derivative.is_some()).collect();
        let states = derivatives.iter().map(|v| v.derivative.expect("filtered")).collect();
        let mut text = format!("fmi2|{name}");
        for (vr, v) in variables.iter().enumerate() {
            let unit = v.unit.map_or("", |u| u.name());
            let start = match &v.start {
                None => "None".to_string(),
                Some(Start::Real(x)) => format!("Some({x:?})"),
                Some(Start::Integer(k)) => format!("Some(Integer({k}))"),
                Some(Start::String(s)) => format!("Some(String({s:?}))"),
            };
            text += &format!("\n{}|{vr}|{:?}|{:?}|{:?}|{unit}|{start}|{:?}", v.name, v.causality, v.variability, v.initial, v.derivative);
        }
        text += "\nresource|";
        text += &resource;
        let guid = guid(resource.as_bytes(), &text);
        Table { name, description, variables, slots, states, output_of, input_of, capabilities, resource, guid }
    }

    pub fn variable(&self, name: &str) -> Option<usize> {
        self.variables.iter().position(|v| v.name == name)
    }

    /// The variable with `role`.
    pub fn with_role(&self, role: Role) -> Option<usize> {
        self.slots.iter().position(|s| s.role == role)
    }

    /// The variable of type `ty` with `role` (a unit with parameters of several types numbers
    /// each type's own).
    pub fn with_role_and_type(&self, role: Role, ty: Type) -> Option<usize> {
        self.slots.iter().position(|s| s.role == role && s.ty == ty)
    }

    /// The continuous state a variable holds.
    pub fn state_of_variable(&self, v: usize) -> Option<usize> {
        self.states.iter().position(|&s| s == v)
    }

    /// How many event indicators the unit has (Model Exchange).
    pub fn event_indicators(&self) -> usize {
        self.slots.iter().filter(|s| matches!(s.role, Role::EventIndicator(_))).count()
    }

    /// How many variables have `causality`.
    pub fn count(&self, causality: Causality) -> usize {
        self.variables.iter().filter(|v| v.causality == causality).count()
    }
}

pub use ridefmu_core::simulator::{Known, Unknown};

/// A running FMU: the model behind an instance, driven by the FMI layer. The FMI layer checks
/// value references, types and the calling sequence; a unit checks values (finite, physical)
/// and changes nothing when it refuses them.
pub trait Unit: Send {
    fn table(&self) -> &Arc<Table>;
    /// Back to the condition right after instantiation.
    fn reset(&mut self);

    /// A Real variable of any role.
    fn real(&mut self, role: Role) -> f64;
    /// Output `o`.
    fn output(&mut self, o: usize) -> f64;
    /// Reads the outputs with value references `vrs` into `values` where the unit has them at
    /// hand, computed together (as after a step): the hot path of a master's step. `false` when
    /// one of `vrs` is not an output or they would need computing (or the unit has no such
    /// path): the caller then reads them one by one.
    fn read_outputs(&mut self, _vrs: &[u32], _values: &mut [f64]) -> bool {
        false
    }
    /// Sets Real parameters, start values and inputs: all of them, or none.
    fn set_reals(&mut self, changes: &[(Role, f64)]) -> Result<()>;
    /// The inputs, input `i` at `i`, for a caller that writes only admissible values (finite,
    /// at least the input's `min`): a master's per-step sets take this way.
    fn inputs_mut(&mut self) -> &mut [f64];
    fn integer(&self, _role: Role) -> i32 {
        unreachable!("the table has no Integer variables")
    }
    fn set_integers(&mut self, _changes: &[(Role, i32)]) -> Result<()> {
        unreachable!("the table has no Integer variables")
    }
    /// A String variable, NUL-terminated so that a C importer can keep the pointer.
    fn string(&self, _role: Role) -> &std::ffi::CStr {
        unreachable!("the table has no String variables")
    }
    fn set_strings(&mut self, _changes: &[(Role, &str)]) -> Result<()> {
        unreachable!("the table has no String variables")
    }
    /// Called when initialization ends: a last check of the parameters as a whole.
    fn initialize(&mut self) -> Result<()> {
        Ok(())
    }

    fn time(&self) -> f64;
    fn set_time(&mut self, time: f64);
    /// Advances from `start` (the master's communication point) by `h`; on error nothing
    /// changes.
    fn step(&mut self, start: f64, h: f64) -> Result<()>;
    /// A master's communication step from `current` by `h` where it is admitted (see
    /// `access::step_admitted`) and succeeds: whether it was taken (else nothing changed,
    /// and the caller's general path takes it or says why not). A unit may leave cases that
    /// need more work (a new step size) to that path.
    #[inline(always)]
    fn try_step(&mut self, current: f64, h: f64, stop: Option<f64>) -> bool {
        access::step_admitted(current, h, self.time(), stop) && self.step(current, h).is_ok()
    }
    /// First derivatives of inputs over the coming step (all finite): `(input, slope)`.
    fn set_input_slopes(&mut self, slopes: &[(usize, f64)]);
    /// The `order`-th time derivative of output `o` now.
    fn output_derivative(&mut self, o: usize, order: u32) -> f64;

    /// Continuous states (Model Exchange).
    fn states(&self) -> &[f64];
    fn set_states(&mut self, x: &[f64]) -> Result<()>;
    fn derivative(&mut self, j: usize) -> f64;
    fn nominals(&self, out: &mut [f64]) {
        out.fill(1.0);
    }
    /// The event indicators now (Model Exchange), as many as the table has.
    fn event_indicators(&mut self, _out: &mut [f64]) {}
    /// The partial derivative of an unknown with respect to a known, now.
    fn partial(&mut self, unknown: Unknown, known: Known) -> f64;
    /// An admissible value for a Real parameter, start value or input, given a generic number
    /// `g` in [0.5, 1.5): what [`structure`] evaluates the unit at.
    fn generic(&self, _role: Role, g: f64) -> f64 {
        g
    }

    /// Appends everything that makes up the run (parameters, state, inputs, time) to `out`.
    fn save(&self, out: &mut state::Writer);
    /// A unit in the condition `save` wrote, after checking it fits this unit.
    fn load(&self, saved: &mut state::Reader) -> Result<Self>
    where
        Self: Sized;
}

/// `match` over the kinds of [`AnyUnit`], binding the unit to `$u` in `$body`.
macro_rules! each_kind {
    ($unit:expr, $u:ident => $body:expr) => {
        match $unit {
            AnyUnit::Car($u) => $body,
            AnyUnit::Road($u) => $body,
            AnyUnit::Controller($u) => $body,
        }
    };
}

/// The unit behind an instance, of whichever kind. A `match` rather than a trait object: a
/// master's per-step calls ([`AnyUnit::inputs_mut`], [`AnyUnit::try_step`],
/// [`AnyUnit::read_outputs`]) then reach the unit's own code inlined, without an indirect call;
/// everything else goes through [`Unit`] by dereference.
// The car is held inline, its hot fields one load away from the instance's; an instance holds
// one unit, so the size of the others costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Clone)]
pub enum AnyUnit {
    Car(car::Car),
    Road(road::Road),
    Controller(controller::Controller),
}

impl AnyUnit {
    /// [`Unit::inputs_mut`].
    #[inline(always)]
    pub fn inputs_mut(&mut self) -> &mut [f64] {
        each_kind!(self, u => u.inputs_mut())
    }

    /// [`Unit::try_step`].
    #[inline(always)]
    pub fn try_step(&mut self, current: f64, h: f64, stop: Option<f64>) -> bool {
        each_kind!(self, u => u.try_step(current, h, stop))
    }

    /// [`Unit::read_outputs`].
    #[inline(always)]
    pub fn read_outputs(&mut self, vrs: &[u32], values: &mut [f64]) -> bool {
        each_kind!(self, u => u.read_outputs(vrs, values))
    }

    /// [`Unit::load`]: a unit of this kind in the condition `saved` holds.
    pub fn load(&self, saved: &mut state::Reader) -> Result<AnyUnit> {
        Ok(each_kind!(self, u => AnyUnit::from(u.load(saved)?)))
    }
}

impl std::ops::Deref for AnyUnit {
    type Target = dyn Unit;

    fn deref(&self) -> &(dyn Unit + 'static) {
        each_kind!(self, u => u)
    }
}

impl std::ops::DerefMut for AnyUnit {
    fn deref_mut(&mut self) -> &mut (dyn Unit + 'static) {
        each_kind!(self, u => u)
    }
}

impl From<car::Car> for AnyUnit {
    fn from(unit: car::Car) -> AnyUnit {
        AnyUnit::Car(unit)
    }
}

impl From<road::Road> for AnyUnit {
    fn from(unit: road::Road) -> AnyUnit {
        AnyUnit::Road(unit)
    }
}

impl From<controller::Controller> for AnyUnit {
    fn from(unit: controller::Controller) -> AnyUnit {
        AnyUnit::Controller(unit)
    }
}
