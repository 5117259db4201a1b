//! The model file: a ride model written as TOML (the format is documented in the README). A
//! file is checked completely before a model is made from it; the first problem found is
//! reported with file, line, column and what to change.

use std::collections::BTreeMap;
use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::{Bound, Coordinate, Element, ElementKind, Expr, Geometry, InputKind, Model, Motion, Parameter, Point, Quantity, Road};
use crate::error::{Diagnostic, Error, Result};
use crate::si::Unit;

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
    #[serde(default)]
    track: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ElementEntry {
    name: Spanned<String>,
    kind: Spanned<String>,
    label: Option<String>,
    geometry: Spanned<BTreeMap<Spanned<String>, Spanned<Coefficient>>>,
    road: Option<Spanned<String>>,
    stiffness: Spanned<f64>,
    damping: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PointEntry {
    name: Spanned<String>,
    label: Option<String>,
    geometry: Spanned<BTreeMap<Spanned<String>, Spanned<Coefficient>>>,
}

#[derive(Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RayleighEntry {
    alpha: Option<Spanned<f64>>,
    beta: Option<Spanned<f64>>,
}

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
    let fail = |span: Option<Range<usize>>, message: String| Error::ModelFile(Box::new(Diagnostic::at(file, text, span, message)));
    let parsed: File = toml::from_str(text).map_err(|e| fail(e.span(), e.message().trim_end().to_string()))?;
    Builder { fail: &fail }.build(parsed)
}

struct Builder<'a> {
    fail: &'a dyn Fn(Option<Range<usize>>, String) -> Error,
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

fn list(names: impl IntoIterator<Item = impl AsRef<str>>) -> String {
    names.into_iter().map(|n| n.as_ref().to_string()).collect::<Vec<_>>().join(", ")
}

impl Builder<'_> {
    fn error<T>(&self, span: Range<usize>, message: impl Into<String>) -> Result<T> {
        Err((self.fail)(Some(span), message.into()))
    }

    fn name(&self, name: &Spanned<String>, what: &str) -> Result<String> {
        let first = name.get_ref().split('.').next().unwrap_or("");
        if RESERVED.contains(&first) {
            return self.error(
                name.span(),
                format!("{what} {:?}: names starting with {first}. are the FMU's own (start values, modal results)", name.get_ref()),
            );
        }
        if is_structured_name(name.get_ref()) {
            Ok(name.get_ref().clone())
        } else {
            self.error(
                name.span(),
                format!(
                    "{what} {:?} is not a valid variable name: use identifiers (letters, digits, _) joined by dots, e.g. front.left.wheel",
                    name.get_ref()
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
        let name = file.name.get_ref();
        if !is_identifier(name) {
            return self.error(file.name.span(), format!("model name {name:?} must be an identifier (letters, digits, _; not starting with a digit): it names the FMU and its binary"));
        }
        if file.coordinates.is_empty() {
            return self.error(file.name.span(), "the model has no [[coordinates]]: give at least one body motion");
        }
        let mut parameters: Vec<Parameter> = Vec::new();
        let mut spans: Vec<Range<usize>> = Vec::new();
        let mut add = |p: Parameter, span: Range<usize>| {
            parameters.push(p);
            spans.push(span);
            parameters.len() - 1
        };

        let mut coordinates = Vec::new();
        for c in &file.coordinates {
            let body = self.name(&c.body, "body")?;
            let motion = match c.motion.get_ref().as_str() {
                "bounce" => Motion::Bounce,
                "pitch" => Motion::Pitch,
                "roll" => Motion::Roll,
                other => return self.error(c.motion.span(), format!("motion {other:?} is unknown: use bounce, pitch or roll")),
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
            let index =
                add(Parameter { name: parameter_name, unit: motion.inertia_unit(), default, bound: Bound::Positive, description }, span);
            coordinates.push(Coordinate { body, label, motion, inertia: index });
        }

        for p in &file.parameters {
            let name = self.name(&p.name, "parameter")?;
            let unit = Unit::from_name(p.unit.get_ref()).ok_or_else(|| {
                (self.fail)(
                    Some(p.unit.span()),
                    format!("unit {:?} is unknown (known: {})", p.unit.get_ref(), list(Unit::ALL.iter().map(|u| u.name()))),
                )
            })?;
            let bound = match p.bound.as_ref().map(|b| b.get_ref().as_str()) {
                None | Some("positive") => Bound::Positive,
                Some("nonnegative") => Bound::NonNegative,
                Some("finite") => Bound::Finite,
                Some(other) => {
                    return self.error(
                        p.bound.as_ref().expect("some").span(),
                        format!("bound {other:?} is unknown: use positive, nonnegative or finite"),
                    );
                }
            };
            let default = self.value(&p.default, &name, bound)?;
            add(Parameter { name, unit, default, bound, description: p.description.clone() }, p.name.span());
        }

        // Element parameters come after the geometry, so geometry can only read earlier ones
        // by order — but expressions are resolved against the full list below.
        let mut element_parameters = Vec::new();
        for e in &file.elements {
            let name = self.name(&e.name, "element")?;
            let kind = match e.kind.get_ref().as_str() {
                "suspension" => ElementKind::Suspension,
                "tire" => ElementKind::Tire,
                "anti-roll" => ElementKind::AntiRoll,
                "spring" => ElementKind::Spring,
                other => {
                    return self
                        .error(e.kind.span(), format!("element kind {other:?} is unknown: use suspension, tire, anti-roll or spring"));
                }
            };
            let label = e.label.clone().unwrap_or_else(|| label_of(&name));
            let k = self.value(&e.stiffness, &format!("{name}.stiffness"), Bound::NonNegative)?;
            let stiffness = add(
                Parameter {
                    name: format!("{name}.stiffness"),
                    unit: kind.stiffness_unit(),
                    default: k,
                    bound: Bound::NonNegative,
                    description: format!("Stiffness of the {label}"),
                },
                e.name.span(),
            );
            let damping = match (kind.damped(), &e.damping) {
                (false, Some(d)) => {
                    return self.error(
                        d.span(),
                        format!("an {} element has no damper of its own: remove damping (rayleigh.beta still applies)", e.kind.get_ref()),
                    );
                }
                (false, None) => None,
                (true, d) => {
                    let c = match d {
                        Some(d) => self.value(d, &format!("{name}.damping"), Bound::NonNegative)?,
                        None => 0.0,
                    };
                    Some(add(
                        Parameter {
                            name: format!("{name}.damping"),
                            unit: Unit::NSPerM,
                            default: c,
                            bound: Bound::NonNegative,
                            description: format!("Viscous damping of the {label} (in addition to rayleigh.beta times its stiffness)"),
                        },
                        e.name.span(),
                    ))
                }
            };
            element_parameters.push((name, kind, label, stiffness, damping));
        }
        let rayleigh = |value: &Option<Spanned<f64>>, name: &str| -> Result<(f64, Range<usize>)> {
            match value {
                Some(v) => Ok((self.value(v, name, Bound::NonNegative)?, v.span())),
                None => Ok((0.0, file.name.span())),
            }
        };
        let (alpha_default, alpha_span) = rayleigh(&file.rayleigh.alpha, "rayleigh.alpha")?;
        let (beta_default, beta_span) = rayleigh(&file.rayleigh.beta, "rayleigh.beta")?;
        let alpha = add(
            Parameter {
                name: "rayleigh.alpha".into(),
                unit: Unit::PerS,
                default: alpha_default,
                bound: Bound::NonNegative,
                description: "Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)".into(),
            },
            alpha_span,
        );
        let beta = add(
            Parameter {
                name: "rayleigh.beta".into(),
                unit: Unit::S,
                default: beta_default,
                bound: Bound::NonNegative,
                description: "Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k".into(),
            },
            beta_span,
        );

        let names: Vec<String> = parameters.iter().map(|p| p.name.clone()).collect();
        let expression = |c: &Spanned<Coefficient>| -> Result<Expr> {
            match c.get_ref() {
                Coefficient::Number(x) if x.is_finite() => Ok(Expr::Number(*x)),
                Coefficient::Number(x) => self.error(c.span(), format!("{x} is not a finite number")),
                Coefficient::Text(t) => {
                    // The span of a string value includes its opening quote.
                    let offset = c.span().start + 1;
                    Expr::parse(t, &|n| names.iter().position(|k| k == n), &|n| {
                        format!("unknown parameter {n:?} (parameters: {})", list(&names))
                    })
                    .map_err(|e| (self.fail)(Some(offset + e.span.start..offset + e.span.end), e.message))
                }
            }
        };
        let coordinate_names: Vec<String> = coordinates.iter().map(|c| c.names()[0].clone()).collect();
        let geometry = |g: &Spanned<BTreeMap<Spanned<String>, Spanned<Coefficient>>>| -> Result<Geometry> {
            if g.get_ref().is_empty() {
                return self.error(g.span(), "the geometry is empty: give the coefficient of at least one coordinate");
            }
            let mut entries = Vec::new();
            for (key, coefficient) in g.get_ref() {
                let Some(i) = coordinate_names.iter().position(|n| n == key.get_ref()) else {
                    return self.error(
                        key.span(),
                        format!("{:?} is not a coordinate of this model (coordinates: {})", key.get_ref(), list(&coordinate_names)),
                    );
                };
                entries.push((i, expression(coefficient)?));
            }
            entries.sort_by_key(|(i, _)| *i);
            Ok(entries)
        };

        let mut tracks: Vec<String> = Vec::new();
        let mut roads = Vec::new();
        for r in &file.roads {
            let name = self.name(&r.name, "road")?;
            let track = tracks.iter().position(|t| *t == r.track).unwrap_or_else(|| {
                tracks.push(r.track.clone());
                tracks.len() - 1
            });
            let position = match &r.position {
                Some(p) => expression(p)?,
                None => Expr::Number(0.0),
            };
            let label = r.label.clone().unwrap_or_else(|| label_of(&name));
            roads.push(Road { name, label, track, position });
        }

        let mut elements = Vec::new();
        for (e, (name, kind, label, stiffness, damping)) in file.elements.iter().zip(element_parameters) {
            let road = match &e.road {
                Some(link) => match roads.iter().position(|r| r.name == *link.get_ref()) {
                    Some(r) => Some(r),
                    None => {
                        let known = if roads.is_empty() {
                            "the model has no [[roads]]".to_string()
                        } else {
                            format!("roads: {}", list(roads.iter().map(|r| &r.name)))
                        };
                        return self.error(link.span(), format!("road {:?} is not defined ({known})", link.get_ref()));
                    }
                },
                None if kind == ElementKind::Tire => {
                    return self.error(e.name.span(), format!("tire {name} rests on no road: add road = \"<one of the [[roads]]>\""));
                }
                None => None,
            };
            elements.push(Element { name, label, kind, geometry: geometry(&e.geometry)?, road, stiffness, damping });
        }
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

        let mut points = Vec::new();
        for p in &file.points {
            let name = self.name(&p.name, "point")?;
            let label = p.label.clone().unwrap_or_else(|| label_of(&name));
            points.push(Point { name, label, geometry: geometry(&p.geometry)? });
        }

        let mut model = Model {
            name: name.clone(),
            description: file.description.clone(),
            source: file.source.clone(),
            coordinates,
            parameters,
            elements,
            roads,
            points,
            feedback: Vec::new(),
            alpha,
            beta,
            states: Vec::new(),
            inputs: Vec::new(),
            outputs: Vec::new(),
        };
        model.derive_signals();
        self.check_names(&model, &file, &spans)?;
        let notes = self.check_system(&model, &file)?;
        Ok(Loaded { model, notes })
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
                Quantity::Deflection(e) | Quantity::DeflectionRate(e) | Quantity::TireForce(e) => file.elements[e].name.span(),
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
        Ok(if rigid > 0 {
            vec![format!(
                "{}: {rigid} rigid-body mode(s) at the defaults (no stiffness holds them): free vibration and exact stepping work; random and ride report the displacements they set free as unbounded",
                model.name
            )]
        } else {
            Vec::new()
        })
    }
}
