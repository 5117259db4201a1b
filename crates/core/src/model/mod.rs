//! A ride model as data: the coordinates of its rigid bodies, its parameters, its
//! spring–damper elements with their geometry, the road inputs under its wheels and any extra
//! body points to report. Everything else (matrices, state space, variables) is derived from
//! this description by generic code. Models are read from model files ([`file`]); the shipped
//! ones are model files too ([`crate::models`]).

pub mod characteristic;
pub mod expr;
pub mod file;

use crate::si::Unit;
pub use characteristic::{Characteristic, Curve};
pub use expr::Expr;

/// How a coordinate moves; fixes its variable names and units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Motion {
    Bounce,
    Pitch,
    Roll,
}

impl Motion {
    /// Suffixes of the displacement, velocity and acceleration variables.
    pub fn suffixes(self) -> [&'static str; 3] {
        match self {
            Motion::Bounce => ["z", "v", "a"],
            Motion::Pitch => ["pitch", "pitchRate", "pitchAcc"],
            Motion::Roll => ["roll", "rollRate", "rollAcc"],
        }
    }

    /// Units of displacement, velocity and acceleration.
    pub fn units(self) -> [Unit; 3] {
        match self {
            Motion::Bounce => [Unit::M, Unit::MPerS, Unit::MPerS2],
            Motion::Pitch | Motion::Roll => [Unit::Rad, Unit::RadPerS, Unit::RadPerS2],
        }
    }

    /// Unit of the mass or moment of inertia belonging to the coordinate.
    pub fn inertia_unit(self) -> Unit {
        match self {
            Motion::Bounce => Unit::Kg,
            Motion::Pitch | Motion::Roll => Unit::KgM2,
        }
    }
}

/// The range of physically meaningful values of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    /// Masses, inertias and lengths: strictly positive.
    Positive,
    /// Stiffnesses, dampings and Rayleigh coefficients: zero or positive.
    NonNegative,
    /// Any finite value (e.g. a signed position).
    Finite,
}

impl Bound {
    pub fn admits(self, value: f64) -> bool {
        value.is_finite()
            && match self {
                Bound::Positive => value > 0.0,
                Bound::NonNegative => value >= 0.0,
                Bound::Finite => true,
            }
    }

    pub fn describe(self) -> &'static str {
        match self {
            Bound::Positive => "> 0",
            Bound::NonNegative => ">= 0",
            Bound::Finite => "finite",
        }
    }
}

/// A named physical parameter with its default.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    pub name: String,
    pub unit: Unit,
    pub default: f64,
    pub bound: Bound,
    pub description: String,
}

/// One degree of freedom: the bounce, pitch or roll of a rigid body.
#[derive(Clone, Debug, PartialEq)]
pub struct Coordinate {
    /// Name prefix of the body ("body", "front.wheel").
    pub body: String,
    /// The body in words, for descriptions ("body", "front wheel").
    pub label: String,
    pub motion: Motion,
    /// Index of the mass (bounce) or moment of inertia (pitch, roll) parameter.
    pub inertia: usize,
}

impl Coordinate {
    /// Names of the displacement, velocity and acceleration variables.
    pub fn names(&self) -> [String; 3] {
        self.motion.suffixes().map(|s| format!("{}.{s}", self.body))
    }
}

/// What an element is; decides its parameter units and the outputs it offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementKind {
    /// Spring and damper between body and wheel (or road): outputs its deflection.
    Suspension,
    /// Tire between wheel and road: outputs deflection and dynamic tire load.
    Tire,
    /// Torsional spring (no damper of its own), e.g. an anti-roll bar.
    AntiRoll,
    /// Any other spring and damper (a seat cushion, a cab mount): outputs its deflection.
    Spring,
    /// A spring that acts only in compression beyond its clearance: outputs its deflection and
    /// its force.
    BumpStop,
}

impl ElementKind {
    pub fn stiffness_unit(self) -> Unit {
        match self {
            ElementKind::AntiRoll => Unit::NMPerRad,
            _ => Unit::NPerM,
        }
    }

    pub fn damped(self) -> bool {
        self != ElementKind::AntiRoll
    }

    pub fn has_deflection_output(self) -> bool {
        self != ElementKind::AntiRoll
    }

    pub fn has_force_output(self) -> bool {
        matches!(self, ElementKind::Tire | ElementKind::BumpStop)
    }

    /// A suspension carries an actuator input and reports its damper velocity.
    pub fn has_actuator(self) -> bool {
        self == ElementKind::Suspension
    }
}

/// A geometry vector `g` as its non-zero entries `(coordinate index, coefficient)`.
pub type Geometry = Vec<(usize, Expr)>;

/// A spring with a parallel damper whose extension is `e = g·q - z_road` (the road term only
/// where `road` is set): it resists with `f_k(e) + f_c(ė)`, the characteristics linear or not;
/// a tire with lift-off resists with at most its static load.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Name prefix of the element's parameters and outputs ("front.suspension").
    pub name: String,
    pub label: String,
    pub kind: ElementKind,
    pub geometry: Geometry,
    /// Index of the road input the element rests on.
    pub road: Option<usize>,
    pub stiffness: Characteristic,
    pub damping: Option<Characteristic>,
    /// A tire that can leave the road: the parameter of its static load.
    pub liftoff: Option<usize>,
}

impl Element {
    /// Whether the element is linear: linear characteristics and no lift-off.
    pub fn is_linear(&self) -> bool {
        self.stiffness.is_linear() && self.damping.as_ref().is_none_or(Characteristic::is_linear) && self.liftoff.is_none()
    }
}

/// A road input: the elevation and vertical velocity of the road under one wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct Road {
    /// Name prefix of the inputs ("road", "front.road").
    pub name: String,
    /// Where the road acts, in words ("front wheel").
    pub label: String,
    /// Roads on the same track see the same profile, each at its own time.
    pub track: usize,
    /// Longitudinal position of the contact point ahead of the centre of gravity: a road
    /// point reaches this wheel `(foremost position - position) / speed` after the foremost.
    pub position: Expr,
    /// Lateral position of the contact point, positive to the left of the centre of gravity,
    /// where the model file gives one: what sets the road's track width.
    pub lateral: Option<Expr>,
}

/// A point of a body whose displacement `g·q` is reported (with velocity and acceleration).
#[derive(Clone, Debug, PartialEq)]
pub struct Point {
    /// Name prefix of the outputs ("seat", "front.left.body").
    pub name: String,
    pub label: String,
    pub geometry: Geometry,
}

/// What an input is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    RoadElevation(usize),
    RoadVelocity(usize),
    /// An ideal actuator in parallel with a suspension element, pushing it to extend.
    Force(usize),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    pub name: String,
    pub unit: Unit,
    pub description: String,
    pub kind: InputKind,
}

/// What an output measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Displacement(usize),
    Velocity(usize),
    Acceleration(usize),
    /// Extension `e` of an element.
    Deflection(usize),
    /// Its rate `ė` (the damper's velocity).
    DeflectionRate(usize),
    /// Dynamic load `-(f_k(e) + f_c(ė))` of a tire or a bump stop (`-(k e + c_eff ė)` where
    /// linear), bounded below by minus the static load of a tire that can lift off.
    TireForce(usize),
    /// 1 while a tire that can lift off is on the road, 0 while it is in the air.
    Contact(usize),
    /// Displacement, velocity or acceleration (order 0, 1, 2) of a point.
    Point(usize, u8),
}

impl Quantity {
    /// The state that an output of this quantity is, in a model of `dof` degrees of freedom
    /// (`x = [q, q̇]`): a mass's displacement or velocity.
    pub fn state(self, dof: usize) -> Option<usize> {
        match self {
            Quantity::Displacement(i) => Some(i),
            Quantity::Velocity(i) => Some(dof + i),
            _ => None,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub name: String,
    pub unit: Unit,
    pub description: String,
    pub quantity: Quantity,
}

/// A linear velocity feedback closing an actuator's loop: the actuator of element `element`
/// pushes with `-gain · (geometry · q̇)`, `gain` a parameter (an ideal skyhook or groundhook).
#[derive(Clone, Debug, PartialEq)]
pub struct Feedback {
    pub element: usize,
    pub gain: usize,
    pub geometry: Geometry,
}

/// A complete ride model.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Model name, FMU model identifier.
    pub name: String,
    pub description: String,
    /// Where the model comes from.
    pub source: String,
    pub coordinates: Vec<Coordinate>,
    /// Every parameter: inertias, then geometry, then element stiffnesses and dampings, then
    /// the Rayleigh coefficients.
    pub parameters: Vec<Parameter>,
    pub elements: Vec<Element>,
    pub roads: Vec<Road>,
    pub points: Vec<Point>,
    /// Actuators driven by the model's own velocities (none in a model file).
    pub feedback: Vec<Feedback>,
    pub alpha: usize,
    pub beta: usize,
    /// The parameter `gravity`, in a model with a tire that can lift off.
    pub gravity: Option<usize>,
    /// Names and units of the state vector `x = [q, q̇]`.
    pub states: Vec<(String, Unit)>,
    pub inputs: Vec<Input>,
    pub outputs: Vec<Output>,
}

impl Model {
    pub fn dof(&self) -> usize {
        self.coordinates.len()
    }

    pub fn parameter(&self, name: &str) -> Option<usize> {
        self.parameters.iter().position(|p| p.name == name)
    }

    pub fn output(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|o| o.name == name)
    }

    /// The distance from the left track to the right one, where the roads have lateral
    /// positions and there are two tracks.
    pub fn track_width(&self, parameters: &[f64]) -> Option<f64> {
        let lateral = |track: usize| self.roads.iter().find(|r| r.track == track)?.lateral.as_ref().map(|l| l.value(parameters));
        Some(lateral(0)? - lateral(1)?)
    }

    /// Whether every element is linear (the model is then exactly as models were before
    /// nonlinear elements: same variables, same numbers).
    pub fn is_linear(&self) -> bool {
        self.elements.iter().all(Element::is_linear)
    }

    /// Whether parameter `i` is a force of a characteristic table (see
    /// [`Characteristic::table_forces`]).
    pub fn is_table_force(&self, i: usize) -> bool {
        self.elements.iter().flat_map(|e| std::iter::once(&e.stiffness).chain(&e.damping)).any(|c| c.has_table_force(i))
    }

    /// Checks that every characteristic at `parameters` is one its element can have (see
    /// [`Characteristic::check`]).
    pub fn check_characteristics(&self, parameters: &[f64]) -> crate::error::Result<()> {
        use characteristic::Acting;
        let names = |p: usize| self.parameters[p].name.clone();
        for e in &self.elements {
            e.stiffness.check(&e.name, Acting::Stiffness, parameters, &names)?;
            if let Some(d) = &e.damping {
                d.check(&e.name, Acting::Damping, parameters, &names)?;
            }
        }
        Ok(())
    }

    pub fn defaults(&self) -> Vec<f64> {
        self.parameters.iter().map(|p| p.default).collect()
    }

    /// The index of input `kind`.
    pub fn input(&self, kind: InputKind) -> usize {
        self.inputs.iter().position(|i| i.kind == kind).expect("every road has both inputs")
    }

    /// How long after the foremost contact each road contact sees the same road point.
    pub fn road_delays(&self, parameters: &[f64], speed: f64) -> Vec<f64> {
        let positions: Vec<f64> = self.roads.iter().map(|r| r.position.value(parameters)).collect();
        let foremost = positions.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        positions.iter().map(|p| (foremost - p) / speed).collect()
    }

    /// Derives states, inputs and outputs from the coordinates, elements, roads and points.
    pub(crate) fn derive_signals(&mut self) {
        self.states =
            (0..2).flat_map(|order| self.coordinates.iter().map(move |c| (c.names()[order].clone(), c.motion.units()[order]))).collect();
        self.inputs = self
            .roads
            .iter()
            .enumerate()
            .flat_map(|(r, road)| {
                [
                    Input {
                        name: format!("{}.z", road.name),
                        unit: Unit::M,
                        description: format!("Road elevation under the {}, positive up", road.label),
                        kind: InputKind::RoadElevation(r),
                    },
                    Input {
                        name: format!("{}.v", road.name),
                        unit: Unit::MPerS,
                        description: format!("Vertical velocity of the road under the {} (time derivative of {}.z)", road.label, road.name),
                        kind: InputKind::RoadVelocity(r),
                    },
                ]
            })
            .chain(self.elements.iter().enumerate().filter(|(_, e)| e.kind.has_actuator()).map(|(k, e)| Input {
                name: format!("{}.force", e.name),
                unit: Unit::N,
                description: format!(
                    "Force of an actuator in parallel with the {}, positive pushing it to extend ({})",
                    e.label,
                    if e.road.is_some() { "the body up" } else { "the body up, the wheel down" }
                ),
                kind: InputKind::Force(k),
            }))
            .collect();
        self.outputs = self.derive_outputs();
    }

    fn derive_outputs(&self) -> Vec<Output> {
        let mut outputs = Vec::new();
        for (i, c) in self.coordinates.iter().enumerate() {
            let [z, v, a] = c.names();
            let [uz, uv, ua] = c.motion.units();
            let label = &c.label;
            let (displacement, velocity, acceleration) = match c.motion {
                Motion::Bounce => (
                    format!("Vertical displacement of the {label} from static equilibrium, positive up"),
                    format!("Vertical velocity of the {label}"),
                    format!("Vertical acceleration of the {label}"),
                ),
                Motion::Pitch => (
                    format!("Pitch angle of the {label}, positive when the front goes down"),
                    format!("Pitch rate of the {label}"),
                    format!("Pitch acceleration of the {label}"),
                ),
                Motion::Roll => (
                    format!("Roll angle of the {label}, positive when the left side goes up"),
                    format!("Roll rate of the {label}"),
                    format!("Roll acceleration of the {label}"),
                ),
            };
            outputs.push(Output { name: z, unit: uz, description: displacement, quantity: Quantity::Displacement(i) });
            outputs.push(Output { name: v, unit: uv, description: velocity, quantity: Quantity::Velocity(i) });
            outputs.push(Output { name: a, unit: ua, description: acceleration, quantity: Quantity::Acceleration(i) });
        }
        for (i, e) in self.elements.iter().enumerate().filter(|(_, e)| e.kind.has_deflection_output()) {
            let label = &e.label;
            let description = match (e.kind, e.road) {
                (ElementKind::Tire, _) => format!("Deflection of the {label}: wheel minus road, positive = extension (unloading)"),
                (ElementKind::Suspension, Some(_)) => format!("Deflection of the {label}: body minus road, positive = extension"),
                (ElementKind::Suspension, None) => format!("Deflection of the {label}: body point minus wheel, positive = extension"),
                (ElementKind::BumpStop, _) => {
                    format!("Deflection of the {label}, positive = extension; in contact below minus its clearance")
                }
                _ => format!("Deflection of the {label}, positive = extension"),
            };
            outputs.push(Output { name: format!("{}.deflection", e.name), unit: Unit::M, description, quantity: Quantity::Deflection(i) });
        }
        for (i, e) in self.elements.iter().enumerate().filter(|(_, e)| e.kind.has_force_output()) {
            let description = match (e.kind, e.liftoff, e.is_linear()) {
                (ElementKind::BumpStop, ..) => format!("Force of the {}, positive in compression (0 out of contact)", e.label),
                (_, Some(_), _) => format!(
                    "Dynamic load of the {} on the road, -(f_k(e) + f_c(de/dt)), positive = more load; not below minus its static load (lift-off)",
                    e.label
                ),
                (_, None, true) => {
                    format!("Dynamic load of the {} on the road, -(k e + (c + beta k) de/dt), positive = more load", e.label)
                }
                (_, None, false) => format!("Dynamic load of the {} on the road, -(f_k(e) + f_c(de/dt)), positive = more load", e.label),
            };
            outputs.push(Output { name: format!("{}.force", e.name), unit: Unit::N, description, quantity: Quantity::TireForce(i) });
        }
        for (i, e) in self.elements.iter().enumerate().filter(|(_, e)| e.liftoff.is_some()) {
            outputs.push(Output {
                name: format!("{}.contact", e.name),
                unit: Unit::One,
                description: format!("Whether the {} is on the road: 1 in contact, 0 lifted off", e.label),
                quantity: Quantity::Contact(i),
            });
        }
        for (i, e) in self.elements.iter().enumerate().filter(|(_, e)| e.kind.has_actuator()) {
            outputs.push(Output {
                name: format!("{}.velocity", e.name),
                unit: Unit::MPerS,
                description: format!("Extension rate of the {} (the damper's velocity), positive = extending", e.label),
                quantity: Quantity::DeflectionRate(i),
            });
        }
        for (i, p) in self.points.iter().enumerate() {
            let what = ["Vertical displacement", "Vertical velocity", "Vertical acceleration"];
            for (order, (suffix, unit)) in [("z", Unit::M), ("v", Unit::MPerS), ("a", Unit::MPerS2)].into_iter().enumerate() {
                outputs.push(Output {
                    name: format!("{}.{suffix}", p.name),
                    unit,
                    description: format!("{} of the {}", what[order], p.label),
                    quantity: Quantity::Point(i, order as u8),
                });
            }
        }
        outputs
    }
}
