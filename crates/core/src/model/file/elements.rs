//! The `[[elements]]` entries: kinds, characteristics (numbers, asymmetric dampers, tables,
//! bump stops) and their parameters, road links and lift-off.

use std::ops::Range;

use serde::Deserialize;
use toml::Spanned;

use super::{Builder, GeometryEntry, Parameters, Scope, label_of, list};
use crate::error::{Result, quoted};
use crate::model::characteristic::{Acting, Characteristic};
use crate::model::{Bound, Element, ElementKind, Parameter, Road};
use crate::si::Unit;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ElementEntry {
    pub name: Spanned<String>,
    pub kind: Spanned<String>,
    pub label: Option<String>,
    pub geometry: GeometryEntry,
    pub road: Option<Spanned<String>>,
    pub stiffness: Spanned<toml::Value>,
    pub damping: Option<Spanned<toml::Value>>,
    pub clearance: Option<Spanned<f64>>,
    pub liftoff: Option<Spanned<bool>>,
    #[serde(rename = "staticLoad")]
    pub static_load: Option<Spanned<f64>>,
}

/// An element as far as its parameters: its geometry and road come once every parameter and
/// road is known.
pub(super) struct ElementParameters {
    pub name: String,
    pub kind: ElementKind,
    pub label: String,
    pub stiffness: Characteristic,
    pub damping: Option<Characteristic>,
}

/// The standard gravity, the default of the parameter `gravity` (m/s²).
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// What a characteristic is for: the element, its kind and label, and which of its forces.
struct Owner<'a> {
    name: &'a str,
    kind: ElementKind,
    label: &'a str,
    acting: Acting,
}

impl Owner<'_> {
    fn what(&self) -> &'static str {
        match self.acting {
            Acting::Stiffness => "stiffness",
            Acting::Damping => "damping",
        }
    }

    /// `front.suspension.damping`.
    fn prefix(&self) -> String {
        format!("{}.{}", self.name, self.what())
    }
}

fn number(value: &toml::Value) -> Option<f64> {
    match value {
        toml::Value::Float(x) => Some(*x),
        toml::Value::Integer(i) => Some(*i as f64),
        _ => None,
    }
}

impl Builder<'_> {
    /// An `[[elements]]` entry's characteristics, their parameters added to `parameters`.
    pub(super) fn element_parameters(&self, e: &ElementEntry, parameters: &mut Parameters) -> Result<ElementParameters> {
        let name = self.name(&e.name, "element")?;
        let kind = match e.kind.get_ref().as_str() {
            "suspension" => ElementKind::Suspension,
            "tire" => ElementKind::Tire,
            "anti-roll" => ElementKind::AntiRoll,
            "spring" => ElementKind::Spring,
            "bumpstop" => ElementKind::BumpStop,
            other => {
                return self.error(
                    e.kind.span(),
                    format!("element kind {} is unknown: use suspension, tire, anti-roll, spring or bumpstop", quoted(other)),
                );
            }
        };
        let label = e.label.clone().unwrap_or_else(|| label_of(&name));
        let span = e.name.span();
        let owner = |acting| Owner { name: &name, kind, label: &label, acting };
        let stiffness = match (kind, &e.clearance) {
            (ElementKind::BumpStop, Some(c)) => {
                let value = self.value(c, &format!("{name}.clearance"), Bound::NonNegative)?;
                let clearance = parameters.add(
                    Parameter {
                        name: format!("{name}.clearance"),
                        unit: Unit::M,
                        default: value,
                        bound: Bound::NonNegative,
                        description: format!("Clearance of the {label}: it touches when compressed by more than this"),
                    },
                    span.clone(),
                );
                let contact = self.characteristic(&e.stiffness, &owner(Acting::Stiffness), parameters, span.clone())?;
                Characteristic::Stop { clearance, contact: Box::new(contact) }
            }
            (ElementKind::BumpStop, None) => {
                return self.error(span, format!("bump stop {name} has no clearance: add clearance = <m> (0 for one in contact at rest)"));
            }
            (_, Some(c)) => {
                return self.error(c.span(), format!("{name} is a {} element: only a bumpstop has a clearance", e.kind.get_ref()));
            }
            (_, None) => self.characteristic(&e.stiffness, &owner(Acting::Stiffness), parameters, span.clone())?,
        };
        let damping = match (kind, &e.damping) {
            (ElementKind::AntiRoll, Some(d)) => {
                return self.error(d.span(), "an anti-roll element has no damper of its own: remove damping (rayleigh.beta still applies)");
            }
            (ElementKind::AntiRoll, None) | (ElementKind::BumpStop, None) => None,
            (_, Some(d)) => Some(self.characteristic(d, &owner(Acting::Damping), parameters, span)?),
            (_, None) => Some(Characteristic::Linear(self.linear(&owner(Acting::Damping), 0.0, parameters, span))),
        };
        Ok(ElementParameters { name, kind, label, stiffness, damping })
    }

    /// A stiffness or damping as written: a number, `{ rebound, compression }` (a damper), or a
    /// table `{ extension | velocity, force }`.
    fn characteristic(
        &self,
        entry: &Spanned<toml::Value>,
        owner: &Owner,
        parameters: &mut Parameters,
        span: Range<usize>,
    ) -> Result<Characteristic> {
        let at = entry.span();
        let prefix = owner.prefix();
        let argument = match owner.acting {
            Acting::Stiffness => "extension",
            Acting::Damping => "velocity",
        };
        let forms = match owner.acting {
            Acting::Stiffness => "a number (N/m) or a table { extension = [m...], force = [N...] }",
            Acting::Damping => {
                "a number (N.s/m), { rebound = <N.s/m>, compression = <N.s/m> } or a table { velocity = [m/s...], force = [N...] }"
            }
        };
        if let Some(value) = number(entry.get_ref()) {
            let value = self.value(&Spanned::new(at.clone(), value), &prefix, Bound::NonNegative)?;
            return Ok(Characteristic::Linear(self.linear(owner, value, parameters, span)));
        }
        let Some(table) = entry.get_ref().as_table() else {
            return self.error(at, format!("{prefix}: expected {forms}"));
        };
        let mut keys: Vec<&str> = table.keys().map(String::as_str).collect();
        keys.sort_unstable();
        match (owner.acting, keys.as_slice()) {
            (Acting::Damping, ["compression", "rebound"]) => {
                let mut side = |key: &str, words: &str| -> Result<usize> {
                    let Some(value) = number(&table[key]) else {
                        return self.error(at.clone(), format!("{prefix}.{key}: expected a number (N.s/m)"));
                    };
                    let value = self.value(&Spanned::new(at.clone(), value), &format!("{prefix}.{key}"), Bound::NonNegative)?;
                    Ok(parameters.add(
                        Parameter {
                            name: format!("{prefix}.{key}"),
                            unit: Unit::NSPerM,
                            default: value,
                            bound: Bound::NonNegative,
                            description: format!("Damping of the {} in {words}", owner.label),
                        },
                        span.clone(),
                    ))
                };
                let rebound = side("rebound", "rebound (extending)")?;
                let compression = side("compression", "compression")?;
                Ok(Characteristic::Asymmetric { rebound, compression })
            }
            (_, [_, _]) if keys.contains(&argument) && keys.contains(&"force") => self.table(table, argument, owner, parameters, at, span),
            _ => self.error(at, format!("{prefix}: keys {} are not a characteristic: expected {forms}", list(&keys))),
        }
    }

    /// A linear stiffness or damping parameter, named and described as models always had them.
    fn linear(&self, owner: &Owner, value: f64, parameters: &mut Parameters, span: Range<usize>) -> usize {
        let description = match owner.acting {
            Acting::Stiffness => format!("Stiffness of the {}", owner.label),
            Acting::Damping if owner.kind == ElementKind::BumpStop => format!("Viscous damping of the {}", owner.label),
            Acting::Damping => format!("Viscous damping of the {} (in addition to rayleigh.beta times its stiffness)", owner.label),
        };
        let unit = match owner.acting {
            Acting::Stiffness => owner.kind.stiffness_unit(),
            Acting::Damping => Unit::NSPerM,
        };
        parameters.add(Parameter { name: owner.prefix(), unit, default: value, bound: Bound::NonNegative, description }, span)
    }

    /// A force table: numbers, as many forces as points, the points strictly increasing and
    /// through the origin (a bump stop's ending there), the forces as a spring's or a damper's.
    fn table(
        &self,
        table: &toml::Table,
        argument: &str,
        owner: &Owner,
        parameters: &mut Parameters,
        at: Range<usize>,
        span: Range<usize>,
    ) -> Result<Characteristic> {
        let prefix = owner.prefix();
        let numbers = |key: &str| -> Result<Vec<f64>> {
            let values = table[key].as_array().map(|a| a.iter().map(number).collect::<Option<Vec<f64>>>());
            match values {
                Some(Some(v)) if v.iter().all(|x| x.is_finite()) => Ok(v),
                _ => self.error(at.clone(), format!("{prefix}.{key}: expected an array of finite numbers")),
            }
        };
        let (x, f) = (numbers(argument)?, numbers("force")?);
        if x.len() > super::limits::MAX_TABLE_POINTS {
            return self.error(
                at,
                format!(
                    "{prefix}: {} points: a table has at most {} (each is an event of the stepping)",
                    x.len(),
                    super::limits::MAX_TABLE_POINTS
                ),
            );
        }
        if x.len() != f.len() || x.len() < 2 {
            return self.error(at, format!("{prefix}: {} {argument}s and {} forces: give as many of each, at least two", x.len(), f.len()));
        }
        if let Some(k) = (1..x.len()).find(|&k| x[k] <= x[k - 1]) {
            return self.error(at, format!("{prefix}.{argument}: {} then {} is not strictly increasing: sort the points", x[k - 1], x[k]));
        }
        let Some(origin) = x.iter().position(|&x| x == 0.0) else {
            return self
                .error(at, format!("{prefix}: no point at {argument} 0: a characteristic passes through (0, 0) (the static equilibrium)"));
        };
        if f[origin] != 0.0 {
            return self.error(at, format!("{prefix}: the force at {argument} 0 is {}: it must be 0 (the static equilibrium)", f[origin]));
        }
        if owner.kind == ElementKind::BumpStop && origin != x.len() - 1 {
            return self.error(at, format!("{prefix}: a bump stop's table ends at contact: extensions from compressed (< 0) to 0"));
        }
        let (rising, needed) = match owner.acting {
            Acting::Stiffness => {
                ((1..f.len()).find(|&k| f[k] <= f[k - 1]), "strictly increasing (a spring's force grows with its extension)")
            }
            Acting::Damping => ((1..f.len()).find(|&k| f[k] < f[k - 1]), "nondecreasing (a passive damper never pushes)"),
        };
        if let Some(k) = rising {
            return self.error(at, format!("{prefix}.force: {} then {} is not {needed}", f[k - 1], f[k]));
        }
        let forces = f
            .iter()
            .enumerate()
            .map(|(k, &force)| {
                (k != origin).then(|| {
                    parameters.add(
                        Parameter {
                            name: format!("{prefix}.force[{}]", k + 1),
                            unit: Unit::N,
                            default: force,
                            bound: Bound::Finite,
                            description: format!(
                                "Force of the {} {} at {argument} {} (point {} of its table)",
                                owner.label,
                                owner.what(),
                                x[k],
                                k + 1
                            ),
                        },
                        span.clone(),
                    )
                })
            })
            .collect();
        Ok(Characteristic::Table { x, forces })
    }

    /// An `[[elements]]` entry with its road link and geometry; `liftoff` is the parameter of
    /// its static load where it can lift off.
    pub(super) fn element(
        &self,
        e: &ElementEntry,
        made: ElementParameters,
        roads: &[Road],
        scope: &Scope,
        liftoff: Option<usize>,
    ) -> Result<Element> {
        let ElementParameters { name, kind, label, stiffness, damping } = made;
        let road = match &e.road {
            Some(link) => match roads.iter().position(|r| r.name == *link.get_ref()) {
                Some(r) => Some(r),
                None => {
                    let known = if roads.is_empty() {
                        "the model has no [[roads]]".to_string()
                    } else {
                        format!("roads: {}", list(roads.iter().map(|r| &r.name)))
                    };
                    return self.error(link.span(), format!("road {} is not defined ({known})", quoted(link.get_ref())));
                }
            },
            None if kind == ElementKind::Tire => {
                return self.error(e.name.span(), format!("tire {name} rests on no road: add road = \"<one of the [[roads]]>\""));
            }
            None => None,
        };
        Ok(Element {
            name,
            label,
            kind,
            geometry: self.geometry(&e.geometry, scope, kind == ElementKind::AntiRoll)?,
            road,
            stiffness,
            damping,
            liftoff,
        })
    }

    /// Whether the entry asks for lift-off, checked: only a tire can lose contact, and a static
    /// load is given only where it does.
    pub(super) fn lifts_off(&self, e: &ElementEntry) -> Result<bool> {
        let liftoff = e.liftoff.as_ref().is_some_and(|l| *l.get_ref());
        if let Some(l) = &e.liftoff
            && *l.get_ref()
            && e.kind.get_ref() != "tire"
        {
            return self.error(
                l.span(),
                format!("liftoff: {} is a {} element; only a tire can leave the road", e.name.get_ref(), e.kind.get_ref()),
            );
        }
        if let Some(s) = &e.static_load
            && !liftoff
        {
            return self.error(
                s.span(),
                "staticLoad: only a tire with liftoff = true has one (it bounds the tire's pull): add liftoff = true or remove it",
            );
        }
        Ok(liftoff)
    }
}
