//! A ride model as data: the coordinates of its rigid bodies, its spring–damper elements with
//! their geometry, and the road inputs under its wheels. Everything else (parameters, variables,
//! matrices) is derived from this description by generic code.

use crate::units::Unit;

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
}

impl Bound {
    pub fn admits(self, value: f64) -> bool {
        match self {
            Bound::Positive => value > 0.0,
            Bound::NonNegative => value >= 0.0,
        }
    }

    pub fn describe(self) -> &'static str {
        match self {
            Bound::Positive => "> 0",
            Bound::NonNegative => ">= 0",
        }
    }
}

/// A named physical parameter with its default (the thesis' numerical example).
#[derive(Clone, Copy, Debug)]
pub struct ParamDef {
    pub name: &'static str,
    pub unit: Unit,
    pub default: f64,
    pub description: &'static str,
}

/// One degree of freedom: the bounce, pitch or roll of a rigid body.
#[derive(Clone, Copy, Debug)]
pub struct Coordinate {
    /// Name prefix of the body ("body", "front.wheel").
    pub body: &'static str,
    /// The body in words, for descriptions ("body", "front wheel").
    pub label: &'static str,
    pub motion: Motion,
    /// Parameter name of the mass (bounce) or moment of inertia (pitch, roll).
    pub inertia: &'static str,
    pub inertia_default: f64,
}

impl Coordinate {
    /// Names of the displacement, velocity and acceleration variables.
    pub fn names(&self) -> [String; 3] {
        self.motion.suffixes().map(|s| format!("{}.{s}", self.body))
    }
}

/// A coefficient of an element's geometry vector `g`.
#[derive(Clone, Copy, Debug)]
pub enum Coef {
    Const(f64),
    /// `factor × parameter`, e.g. `-a1` as `Scaled(-1.0, "front.distance")`.
    Scaled(f64, &'static str),
}

/// What an element is; decides its parameter units and the outputs it offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementKind {
    /// Linear spring and damper between body and wheel (or road): outputs its deflection.
    Suspension,
    /// Tire between wheel and road: outputs deflection and dynamic tire load.
    Tire,
    /// Torsional spring on the body's roll angle alone (no damper of its own).
    AntiRollBar,
}

impl ElementKind {
    pub fn stiffness_unit(self) -> Unit {
        match self {
            ElementKind::AntiRollBar => Unit::NMPerRad,
            ElementKind::Suspension | ElementKind::Tire => Unit::NPerM,
        }
    }

    pub fn damped(self) -> bool {
        self != ElementKind::AntiRollBar
    }

    pub fn has_deflection_output(self) -> bool {
        self != ElementKind::AntiRollBar
    }

    pub fn has_force_output(self) -> bool {
        self == ElementKind::Tire
    }
}

/// A linear spring `k` with a parallel damper `c` whose extension is `e = g·q - z_road`
/// (the road term only where `road` is set).
#[derive(Clone, Copy, Debug)]
pub struct Element {
    /// Name prefix of the element's parameters and outputs ("front.suspension").
    pub name: &'static str,
    pub label: &'static str,
    pub kind: ElementKind,
    /// Non-zero entries `(coordinate index, coefficient)` of `g`.
    pub geometry: &'static [(usize, Coef)],
    /// Index of the road input the element rests on.
    pub road: Option<usize>,
    /// Default stiffness; the default damping of every element is 0 (the thesis uses
    /// Rayleigh damping only).
    pub stiffness: f64,
}

/// A road input: the elevation and vertical velocity of the road under one wheel.
#[derive(Clone, Copy, Debug)]
pub struct Road {
    /// Name prefix of the inputs ("road", "front.road").
    pub name: &'static str,
    /// Where the road acts, in words ("front wheel").
    pub label: &'static str,
    /// Roads on the same track see the same profile, each at its own time.
    pub track: usize,
    /// Longitudinal position of the contact point ahead of the centre of gravity: a road
    /// point reaches this wheel `(foremost position - position) / speed` after the foremost.
    pub position: Coef,
}

/// A complete ride model.
#[derive(Debug)]
pub struct ModelDef {
    /// FMU model name and model identifier.
    pub name: &'static str,
    pub description: &'static str,
    /// Where the model comes from in the source thesis.
    pub source: &'static str,
    pub coordinates: &'static [Coordinate],
    /// Lengths that enter the geometry vectors.
    pub geometry: &'static [ParamDef],
    pub roads: &'static [Road],
    pub elements: &'static [Element],
}
