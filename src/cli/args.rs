//! Parsing of the values users type: models, `--set NAME=VALUE`, speeds with units.

use ridefmu::simulator::Simulator;
use ridefmu::spec::{Causality, Role, Spec};

pub fn model(name: &str) -> Result<&'static Spec, String> {
    Spec::find(name).ok_or_else(|| {
        let known: Vec<&str> = Spec::all().iter().map(|s| s.def.name).collect();
        format!("unknown model {name:?} (known: {})", known.join(", "))
    })
}

/// `NAME=VALUE` pairs, each name a parameter of the model's FMU.
pub fn assignments(spec: &Spec, sets: &[String]) -> Result<Vec<(String, f64)>, String> {
    sets.iter()
        .map(|set| {
            let (name, value) = set.split_once('=').ok_or_else(|| format!("--set {set:?}: expected NAME=VALUE"))?;
            let value: f64 = value.trim().parse().map_err(|_| format!("--set {set}: {value:?} is not a number"))?;
            match spec.variable(name.trim()) {
                Some(v) if spec.variables[v].causality == Causality::Parameter => Ok((name.trim().to_string(), value)),
                _ => Err(format!("--set {set}: {name:?} is not a parameter of {}", spec.def.name)),
            }
        })
        .collect()
}

/// The model's physical parameters with the assignments applied and checked. Start values
/// are refused unless `starts_allowed` (only a time response uses them).
pub fn parameters(spec: &'static Spec, assignments: &[(String, f64)], starts_allowed: bool) -> Result<Vec<f64>, String> {
    let mut changes = Vec::new();
    for (name, value) in assignments {
        match spec.variables[spec.variable(name).expect("checked")].role {
            Role::Parameter(i) => changes.push((i, *value)),
            _ if starts_allowed => {}
            _ => return Err(format!("--set {name}: a start value has no effect on this analysis")),
        }
    }
    let mut sim = Simulator::new(spec);
    sim.set_parameters(&changes)?;
    Ok(sim.parameters().to_vec())
}

/// A speed in m/s from `13.9`, `13.9m/s` or `50km/h`.
pub fn speed(text: &str) -> Result<f64, String> {
    let t = text.trim().replace(' ', "");
    let (number, factor) = if let Some(n) = t.strip_suffix("km/h") {
        (n, 1.0 / 3.6)
    } else if let Some(n) = t.strip_suffix("m/s") {
        (n, 1.0)
    } else {
        (t.as_str(), 1.0)
    };
    match number.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v * factor),
        _ => Err(format!("--speed {text:?}: expected a positive speed such as 13.9 (m/s), 13.9m/s or 50km/h")),
    }
}

pub fn positive(name: &str, value: f64) -> Result<f64, String> {
    if value.is_finite() && value > 0.0 { Ok(value) } else { Err(format!("{name} = {value} must be a finite positive number")) }
}
