//! The model file: a ride model written as TOML (the format is documented in the README). A
//! file is checked completely before a model is made from it; the first problem found is
//! reported with file, line, column and what to change.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

mod elements;
mod expressions;
mod limits;
mod roads;
pub use limits::{MAX_COORDINATES, MAX_ENTRIES, MAX_FILE, MAX_LINE, MAX_TABLE_POINTS, read};

use super::{Bound, Coordinate, Element, InputKind, Model, Motion, Parameter, Point, Quantity, Road};
use crate::error::{Diagnostic, Error, Result, quoted};
use crate::si::Unit;
use elements::ElementEntry;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Spanned<String>,
    #[serde(default)]
    description: String,
    #[serde(default)]
    source: String,
    #[serde(default)]
    coordinates: Vec<CoordinateEntry>,
    #[serde(default)]
    parameters: Vec<ParameterEntry>,
    #[serde(default)]
    roads: Vec<RoadEntry>,
    #[serde(default)]
    elements: Vec<ElementEntry>,
    #[serde(default)]
    points: Vec<PointEntry>,
    #[serde(default)]
    rayleigh: RayleighEntry,
    gravity: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CoordinateEntry {
    body: Spanned<String>,
    label: Option<String>,
    motion: Spanned<String>,
    inertia: Spanned<InertiaEntry>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InertiaEntry {
    name: Option<Spanned<String>>,
    default: Spanned<f64>,
    unit: Option<Spanned<String>>,
    description: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ParameterEntry {
    name: Spanned<String>,
    default: Spanned<f64>,
    unit: Spanned<String>,
    #[serde(default)]
    description: String,
    bound: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RoadEntry {
    name: Spanned<String>,
    label: Option<String>,
    position: Option<Spanned<Coefficient>>,
    lateral: Option<Spanned<Coefficient>>,
    #[serde(default)]
    track: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PointEntry {
    name: Spanned<String>,
    label: Option<String>,
    geometry: GeometryEntry,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RayleighEntry {
    alpha: Option<Spanned<f64>>,
    beta: Option<Spanned<f64>>,
}

/// A geometry table as written: coefficients by coordinate name.
type GeometryEntry = Spanned<BTreeMap<Spanned<String>, Spanned<Coefficient>>>;

/// A geometry coefficient or road position as written: a number or an expression.
enum Coefficient {
    Number(f64),
    Text(String),
}

impl<'de> Deserialize<'de> for Coefficient {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Coefficient;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("a number or an expression in quotes, such as \"-front.distance\"")
            }
            fn visit_f64<E>(self, v: f64) -> std::result::Result<Coefficient, E> {
                Ok(Coefficient::Number(v))
            }
            fn visit_i64<E>(self, v: i64) -> std::result::Result<Coefficient, E> {
                Ok(Coefficient::Number(v as f64))
            }
            fn visit_str<E>(self, v: &str) -> std::result::Result<Coefficient, E> {
                Ok(Coefficient::Text(v.to_string()))
            }
        }
        d.deserialize_any(Visitor)
    }
}

/// A model read from a file, with what is worth telling but does not stop it.
pub struct Loaded {
    pub model: Model,
    pub notes: Vec<String>,
}

/// Reads a model file. `file` names it in messages.
pub fn parse(file: &str, text: &str) -> Result<Loaded> {
    let builder = Builder { file, text };
    builder.check_text()?;
    let parsed: File = toml::from_str(text).map_err(|e| builder.fail(e.span(), e.message().trim_end()))?;
    builder.check_sizes(&parsed)?;
    builder.build(parsed)
}

/// Makes the model from a parsed file, section by section in the order of the model's
/// parameters; every problem becomes a diagnostic at its place in `text`.
struct Builder<'a> {
    file: &'a str,
    text: &'a str,
}

/// The model's parameters in order, with the span of what defines each (for the check that
/// names are unique).
#[derive(Default)]
struct Parameters {
    list: Vec<Parameter>,
    spans: Vec<Range<usize>>,
}

impl Parameters {
    /// Appends `parameter`, returning its index.
    fn add(&mut self, parameter: Parameter, span: Range<usize>) -> usize {
        self.list.push(parameter);
        self.spans.push(span);
        self.list.len() - 1
    }
}

/// By element: where it can lift off, the parameter of its static load and whether the file
/// gives that load.
type Liftoffs = Vec<Option<(usize, bool)>>;

/// What geometry coefficients and road positions may refer to.
struct Scope {
    parameters: Vec<String>,
    units: Vec<Unit>,
    coordinates: Vec<String>,
    motions: Vec<Motion>,
}

/// First name parts the FMU's generated variables use.
const RESERVED: [&str; 2] = ["start", "modal"];

/// The parts of an FMI structured name: identifiers separated by dots.
fn is_structured_name(name: &str) -> bool {
    name.split('.').all(is_identifier)
}

fn is_identifier(part: &str) -> bool {
    let mut chars = part.chars();
    chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_') && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// `front.wheel` → `front wheel`.
fn label_of(name: &str) -> String {
    name.replace('.', " ")
}

/// Names for a message: the first [`LISTED`], and how many more.
fn list(names: impl IntoIterator<Item = impl AsRef<str>>) -> String {
    let names: Vec<String> = names.into_iter().map(|n| n.as_ref().to_string()).collect();
    match names.len().checked_sub(LISTED) {
        Some(more) if more > 0 => format!("{} and {more} more", names[..LISTED].join(", ")),
        _ => names.join(", "),
    }
}

/// The most names [`list`] shows: a message with a large model's every parameter is unread.
const LISTED: usize = 30;

impl Builder<'_> {
    fn fail(&self, span: Option<Range<usize>>, message: impl Into<String>) -> Error {
        Error::ModelFile(Box::new(Diagnostic::at(self.file, self.text, span, message)))
    }

    fn error<T>(&self, span: Range<usize>, message: impl Into<String>) -> Result<T> {
        Err(self.fail(Some(span), message))
    }

    fn name(&self, name: &Spanned<String>, what: &str) -> Result<String> {
        let first = name.get_ref().split('.').next().unwrap_or("");
        if RESERVED.contains(&first) {
            return self.error(
                name.span(),
                format!("{what} {}: names starting with {first}. are the FMU's own (start values, modal results)", quoted(name.get_ref())),
            );
        }
        if first == crate::analysis::ride::DRIVER {
            return self.error(
                name.span(),
                format!(
                    "{what} {}: driver is the point ride and sweep put at the driver's seat (--seat X,Y on the body): name this one otherwise, e.g. seat",
                    quoted(name.get_ref())
                ),
            );
        }
        if is_structured_name(name.get_ref()) {
            Ok(name.get_ref().clone())
        } else {
            self.error(
                name.span(),
                format!(
                    "{what} {} is not a valid variable name: use identifiers (letters, digits, _) joined by dots, e.g. front.left.wheel",
                    quoted(name.get_ref())
                ),
            )
        }
    }

    fn value(&self, value: &Spanned<f64>, what: &str, bound: Bound) -> Result<f64> {
        let v = *value.get_ref();
        if bound.admits(v) {
            Ok(v)
        } else {
            let hint = if bound == Bound::Positive && what.contains("inertia") {
                " (a zero mass or inertia makes the mass matrix singular)"
            } else {
                ""
            };
            self.error(value.span(), format!("{what} = {v} is not physical: it must be finite and {}{hint}", bound.describe()))
        }
    }

    fn build(&self, file: File) -> Result<Loaded> {
        self.check_header(&file)?;
        let mut parameters = Parameters::default();
        let coordinates = file.coordinates.iter().map(|c| self.coordinate(c, &mut parameters)).collect::<Result<Vec<_>>>()?;
        for (k, c) in coordinates.iter().enumerate() {
            if let Some(first) = coordinates[..k].iter().position(|d| d.body == c.body && d.motion == c.motion) {
                return self.error(
                    file.coordinates[k].body.span(),
                    format!(
                        "{} is given twice ([[coordinates]] {} and {}): a body has one coordinate per motion, so rename this body or give it another motion",
                        c.names()[0],
                        first + 1,
                        k + 1
                    ),
                );
            }
        }
        for p in &file.parameters {
            let parameter = self.parameter(p)?;
            parameters.add(parameter, p.name.span());
        }
        // Element parameters come after the geometry, so geometry can only read earlier ones
        // by order — but expressions are resolved against the full list below.
        let element_parameters = file.elements.iter().map(|e| self.element_parameters(e, &mut parameters)).collect::<Result<Vec<_>>>()?;
        let (alpha, beta) = self.rayleigh(&file, &mut parameters)?;
        let (gravity, liftoffs) = self.liftoff_parameters(&file, &mut parameters)?;
        let scope = Scope {
            parameters: parameters.list.iter().map(|p| p.name.clone()).collect(),
            units: parameters.list.iter().map(|p| p.unit).collect(),
            coordinates: coordinates.iter().map(|c| c.names()[0].clone()).collect(),
            motions: coordinates.iter().map(|c| c.motion).collect(),
        };
        let defaults: Vec<f64> = parameters.list.iter().map(|p| p.default).collect();
        let roads = self.roads(&file, &scope, &defaults)?;
        let elements = file
            .elements
            .iter()
            .zip(element_parameters)
            .zip(&liftoffs)
            .map(|((e, made), liftoff)| self.element(e, made, &roads, &scope, liftoff.map(|(p, _)| p)))
            .collect::<Result<Vec<_>>>()?;
        self.check_links(&file, &coordinates, &roads, &elements)?;
        let points = file.points.iter().map(|p| self.point(p, &scope)).collect::<Result<Vec<_>>>()?;
        let mut model = Model {
            name: file.name.get_ref().clone(),
            description: file.description.clone(),
            source: file.source.clone(),
            coordinates,
            parameters: parameters.list,
            elements,
            roads,
            points,
            feedback: Vec::new(),
            alpha,
            beta,
            gravity,
            states: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
        };
        model.derive_signals();
        self.check_geometries(&model, &file)?;
        self.static_loads(&mut model, &file, &liftoffs)?;
        self.check_names(&model, &file, &parameters.spans)?;
        let notes = self.check_system(&model, &file)?;
        Ok(Loaded { model, notes })
    }

    /// The model's name names the FMU and its binary, and a model moves at least one body.
    fn check_header(&self, file: &File) -> Result<()> {
        let name = file.name.get_ref();
        if !is_identifier(name) {
            return self.error(
                file.name.span(),
                format!(
                    "model name {} must be an identifier (letters, digits, _; not starting with a digit): it names the FMU and its binary",
                    quoted(name)
                ),
            );
        }
        if file.coordinates.is_empty() {
            return self.error(file.name.span(), "the model has no [[coordinates]]: give at least one body motion");
        }
        Ok(())
    }

    /// A `[[coordinates]]` entry, its mass or moment of inertia added to `parameters`.
    fn coordinate(&self, c: &CoordinateEntry, parameters: &mut Parameters) -> Result<Coordinate> {
        let body = self.name(&c.body, "body")?;
        let motion = match c.motion.get_ref().as_str() {
            "bounce" => Motion::Bounce,
            "pitch" => Motion::Pitch,
            "roll" => Motion::Roll,
            other => return self.error(c.motion.span(), format!("motion {} is unknown: use bounce, pitch or roll", quoted(other))),
        };
        let label = c.label.clone().unwrap_or_else(|| label_of(&body));
        let inertia = c.inertia.get_ref();
        let default_name = match motion {
            Motion::Bounce => format!("{body}.mass"),
            Motion::Pitch => format!("{body}.pitchInertia"),
            Motion::Roll => format!("{body}.rollInertia"),
        };
        let (parameter_name, span) = match &inertia.name {
            Some(n) => (self.name(n, "inertia parameter")?, n.span()),
            None => (default_name, c.inertia.span()),
        };
        if let Some(unit) = &inertia.unit
            && unit.get_ref() != motion.inertia_unit().name()
        {
            return self.error(
                unit.span(),
                format!(
                    "the inertia of a {} coordinate is in {}, not {}",
                    c.motion.get_ref(),
                    motion.inertia_unit().name(),
                    unit.get_ref()
                ),
            );
        }
        let what = match motion {
            Motion::Bounce => "Mass",
            Motion::Pitch => "Pitch moment of inertia",
            Motion::Roll => "Roll moment of inertia",
        };
        let default = self.value(&inertia.default, &format!("the inertia {parameter_name}"), Bound::Positive)?;
        let description = inertia.description.clone().unwrap_or_else(|| format!("{what} of the {label}"));
        let index = parameters
            .add(Parameter { name: parameter_name, unit: motion.inertia_unit(), default, bound: Bound::Positive, description }, span);
        Ok(Coordinate { body, label, motion, inertia: index })
    }

    /// A `[[parameters]]` entry.
    fn parameter(&self, p: &ParameterEntry) -> Result<Parameter> {
        let name = self.name(&p.name, "parameter")?;
        let unit = Unit::from_name(p.unit.get_ref()).ok_or_else(|| {
            self.fail(
                Some(p.unit.span()),
                format!("unit {} is unknown (known: {})", quoted(p.unit.get_ref()), list(Unit::ALL.iter().map(|u| u.name()))),
            )
        })?;
        let bound = match p.bound.as_ref().map(|b| b.get_ref().as_str()) {
            None | Some("positive") => Bound::Positive,
            Some("nonnegative") => Bound::NonNegative,
            Some("finite") => Bound::Finite,
            Some(other) => {
                return self.error(
                    p.bound.as_ref().expect("some").span(),
                    format!("bound {} is unknown: use positive, nonnegative or finite", quoted(other)),
                );
            }
        };
        let default = self.value(&p.default, &name, bound)?;
        Ok(Parameter { name, unit, default, bound, description: p.description.clone() })
    }

    /// The `[rayleigh]` table's alpha and beta, added to `parameters`; their indices.
    fn rayleigh(&self, file: &File, parameters: &mut Parameters) -> Result<(usize, usize)> {
        let value = |value: &Option<Spanned<f64>>, name: &str| -> Result<(f64, Range<usize>)> {
            match value {
                Some(v) => Ok((self.value(v, name, Bound::NonNegative)?, v.span())),
                None => Ok((0.0, file.name.span())),
            }
        };
        let (alpha_default, alpha_span) = value(&file.rayleigh.alpha, "rayleigh.alpha")?;
        let (beta_default, beta_span) = value(&file.rayleigh.beta, "rayleigh.beta")?;
        let alpha = parameters.add(
            Parameter {
                name: "rayleigh.alpha".into(),
                unit: Unit::PerS,
                default: alpha_default,
                bound: Bound::NonNegative,
                description: "Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)".into(),
            },
            alpha_span,
        );
        let beta = parameters.add(
            Parameter {
                name: "rayleigh.beta".into(),
                unit: Unit::S,
                default: beta_default,
                bound: Bound::NonNegative,
                description: "Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k".into(),
            },
            beta_span,
        );
        Ok((alpha, beta))
    }

    /// `gravity` and the static loads of the tires that can lift off, added to `parameters`
    /// where a tire can: the parameter of each such element's static load, and whether it was
    /// given (else [`Builder::static_loads`] computes it).
    fn liftoff_parameters(&self, file: &File, parameters: &mut Parameters) -> Result<(Option<usize>, Liftoffs)> {
        let lifting = file.elements.iter().map(|e| self.lifts_off(e)).collect::<Result<Vec<bool>>>()?;
        if !lifting.contains(&true) {
            if let Some(g) = &file.gravity {
                return self.error(
                    g.span(),
                    "gravity only sets the static loads of tires with liftoff = true, and no tire has it: remove gravity",
                );
            }
            return Ok((None, vec![None; lifting.len()]));
        }
        let (g, span) = match &file.gravity {
            Some(g) => (self.value(g, "gravity", Bound::Positive)?, g.span()),
            None => (elements::STANDARD_GRAVITY, file.name.span()),
        };
        let gravity = parameters.add(
            Parameter {
                name: "gravity".into(),
                unit: Unit::MPerS2,
                default: g,
                bound: Bound::Positive,
                description: "Gravitational acceleration, for the default static loads of the tires that can lift off".into(),
            },
            span,
        );
        let mut liftoffs = Vec::new();
        for (e, lifts) in file.elements.iter().zip(lifting) {
            if !lifts {
                liftoffs.push(None);
                continue;
            }
            let given = e
                .static_load
                .as_ref()
                .map(|s| self.value(s, &format!("{}.staticLoad", e.name.get_ref()), Bound::NonNegative))
                .transpose()?;
            let name = e.name.get_ref();
            let p = parameters.add(
                Parameter {
                    name: format!("{name}.staticLoad"),
                    unit: Unit::N,
                    default: given.unwrap_or(f64::NAN),
                    bound: Bound::NonNegative,
                    description: format!(
                        "Static load of the {}: the most its dynamic load can fall before it lifts off",
                        e.label.clone().unwrap_or_else(|| label_of(name))
                    ),
                },
                e.name.span(),
            );
            liftoffs.push(Some((p, given.is_some())));
        }
        Ok((Some(gravity), liftoffs))
    }

    /// The default static load of each lift-off tire whose file gives none: its share of the
    /// weight from the linear statics, `K q = -W` with `W` the weights along the bounce
    /// coordinates, the load `-k e` at the static deflection.
    fn static_loads(&self, model: &mut Model, file: &File, liftoffs: &Liftoffs) -> Result<()> {
        let Some(gravity) = model.gravity else { return Ok(()) };
        let parameters = model.defaults();
        let mechanics = crate::assembly::Mechanics::assemble(model, &parameters);
        let g = parameters[gravity];
        let weight = nalgebra::DVector::from_iterator(
            model.dof(),
            model.coordinates.iter().zip(&mechanics.mass).map(|(c, m)| if c.motion == Motion::Bounce { -m * g } else { 0.0 }),
        );
        let statics = mechanics.stiffness.clone().lu().solve(&weight).filter(|q| q.iter().all(|x| x.is_finite()));
        let values = crate::assembly::element_values(model, &parameters);
        for (k, liftoff) in liftoffs.iter().enumerate() {
            let Some((p, false)) = *liftoff else { continue };
            let span = file.elements[k].name.span();
            let Some(q) = &statics else {
                return self.error(span, "the statics have no solution (a rigid-body mode): give the tire's staticLoad = <N>");
            };
            let load = -values[k].stiffness * values[k].geometry.dot(q);
            if load.is_nan() || load <= 0.0 {
                return self.error(
                    span,
                    format!(
                        "the statics give tire {} a load of {load} N: a tire that can lift off carries weight; give staticLoad = <N>",
                        model.elements[k].name
                    ),
                );
            }
            model.parameters[p].default = load;
        }
        Ok(())
    }

    /// Every road carries an element and every coordinate is held by one.
    fn check_links(&self, file: &File, coordinates: &[Coordinate], roads: &[Road], elements: &[Element]) -> Result<()> {
        for (r, road) in roads.iter().enumerate() {
            if !elements.iter().any(|e| e.road == Some(r)) {
                return self.error(
                    file.roads[r].name.span(),
                    format!("road {} is linked to no element: give an element road = \"{}\", or remove the road", road.name, road.name),
                );
            }
        }
        for (i, c) in coordinates.iter().enumerate() {
            if !elements.iter().any(|e| e.geometry.iter().any(|(j, _)| *j == i)) {
                return self.error(
                    file.coordinates[i].body.span(),
                    format!("no element acts on {}: add it to the geometry of the element that holds it", c.names()[0]),
                );
            }
        }
        Ok(())
    }

    /// A `[[points]]` entry.
    fn point(&self, p: &PointEntry, scope: &Scope) -> Result<Point> {
        let name = self.name(&p.name, "point")?;
        let label = p.label.clone().unwrap_or_else(|| label_of(&name));
        Ok(Point { name, label, geometry: self.geometry(&p.geometry, scope, false)? })
    }

    /// Every variable name the model will have is unique (the FMU's own names included).
    fn check_names(&self, model: &Model, file: &File, parameter_spans: &[Range<usize>]) -> Result<()> {
        let coordinate_span = |i: usize| file.coordinates[i].body.span();
        let mut names: Vec<(String, Range<usize>)> = Vec::new();
        names.extend(model.parameters.iter().map(|p| p.name.clone()).zip(parameter_spans.iter().cloned()));
        names.extend(model.states.iter().enumerate().map(|(j, (state, _))| (format!("start.{state}"), coordinate_span(j % model.dof()))));
        names.extend(model.inputs.iter().map(|i| {
            let span = match i.kind {
                InputKind::RoadElevation(r) | InputKind::RoadVelocity(r) => file.roads[r].name.span(),
                InputKind::Force(e) => file.elements[e].name.span(),
            };
            (i.name.clone(), span)
        }));
        names.extend(model.outputs.iter().map(|o| {
            let span = match o.quantity {
                Quantity::Displacement(i) | Quantity::Velocity(i) | Quantity::Acceleration(i) => coordinate_span(i),
                Quantity::Deflection(e) | Quantity::DeflectionRate(e) | Quantity::TireForce(e) | Quantity::Contact(e) => {
                    file.elements[e].name.span()
                }
                Quantity::Point(p, _) => file.points[p].name.span(),
            };
            (o.name.clone(), span)
        }));
        for (k, (name, span)) in names.iter().enumerate() {
            if names[..k].iter().any(|(n, _)| n == name) {
                return self.error(
                    span.clone(),
                    format!("variable name {name} is given twice: rename one of the bodies, elements, roads, points or parameters"),
                );
            }
        }
        Ok(())
    }

    /// Every geometry coefficient finite at the defaults (else the coefficient's place: a
    /// division by zero), and no element whose coefficients are all 0 (it would act on nothing).
    fn check_geometries(&self, model: &Model, file: &File) -> Result<()> {
        let parameters = model.defaults();
        let names: Vec<String> = model.coordinates.iter().map(|c| c.names()[0].clone()).collect();
        let written = file.elements.iter().map(|e| (&e.name, &e.geometry)).chain(file.points.iter().map(|p| (&p.name, &p.geometry)));
        let read = model.elements.iter().map(|e| &e.geometry).chain(model.points.iter().map(|p| &p.geometry));
        for ((name, table), geometry) in written.zip(read) {
            for (key, coefficient) in table.get_ref() {
                let i = names.iter().position(|n| n == key.get_ref());
                let value = geometry.iter().find(|(j, _)| Some(*j) == i).map(|(_, e)| e.value(&parameters));
                if let Some(v) = value.filter(|v| !v.is_finite()) {
                    return self.error(
                        coefficient.span(),
                        format!(
                            "{}'s coefficient of {} is {v} at the default parameters: a division by zero?",
                            name.get_ref(),
                            key.get_ref()
                        ),
                    );
                }
            }
        }
        for e in &file.elements {
            if e.geometry.get_ref().values().all(|c| matches!(c.get_ref(), Coefficient::Number(x) if *x == 0.0)) {
                return self.error(
                    e.geometry.span(),
                    format!(
                        "every coefficient of {}'s geometry is 0, so it acts on nothing: give its lever on each coordinate it moves, or remove it",
                        e.name.get_ref()
                    ),
                );
            }
        }
        Ok(())
    }

    /// The assembled system at the defaults: finite, and its rigid-body modes noted.
    fn check_system(&self, model: &Model, file: &File) -> Result<Vec<String>> {
        let parameters = model.defaults();
        let ss = crate::assembly::StateSpace::new(model, &parameters);
        if !ss.is_finite() {
            return self.error(
                file.name.span(),
                "the default parameters give a system matrix that is not finite: check the geometry expressions (a division by zero?)",
            );
        }
        let modes = crate::assembly::Modes::new(&crate::assembly::Mechanics::assemble(model, &parameters));
        let rigid = (0..model.dof()).filter(|&r| modes.is_rigid(r)).count();
        let rigid = (rigid > 0).then(|| format!(
            "{}: {rigid} rigid-body mode(s) at the defaults (no stiffness holds them): free vibration and exact stepping work; random and ride report the displacements they set free as unbounded",
            model.name
        ));
        Ok(rigid.into_iter().chain(crate::control::unmeasured(model)).collect())
    }
}
