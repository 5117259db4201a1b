//! Parsing of the values users type: models (shipped names or model files), `--set
//! NAME=VALUE`, speeds with units.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::simulator::Simulator;
use ridefmu_runtime::fmu::Definition;

/// The model an analysis runs: a shipped one by name, or a model file.
pub struct Chosen {
    pub model: Arc<Model>,
    pub definition: Definition,
    /// The model file it was read from, if not a shipped model.
    pub file: Option<PathBuf>,
}

/// A model given by name (a shipped model, or a path to a model file) or by `--model FILE`.
pub fn model(name: Option<&str>, file: Option<&Path>) -> Result<Chosen> {
    match (name, file) {
        (Some(_), Some(_)) => Err(Error::Invalid("give either a model name or --model FILE, not both".into())),
        (None, None) => Err(Error::Invalid(format!("name a model ({}) or give --model FILE", shipped_names()))),
        (None, Some(path)) => from_file(path),
        (Some(name), None) if name.ends_with(".toml") || Path::new(name).is_file() => from_file(Path::new(name)),
        (Some(name), None) => {
            let unknown = || Error::Invalid(format!("unknown model {name:?} (known: {}; or a model file)", shipped_names()));
            let definition = Definition::find(name).ok_or_else(unknown)?;
            let model = definition.model().ok_or_else(unknown)?.clone();
            Ok(Chosen { model, definition, file: None })
        }
    }
}

fn from_file(path: &Path) -> Result<Chosen> {
    let text = ridefmu_core::model::file::read(path)?;
    let definition = Definition::from_resource(&path.display().to_string(), &text)?;
    let model = definition
        .model()
        .ok_or_else(|| {
            Error::Invalid(format!(
                "{}: names the unit {1}, which ridefmu ships as it is (`ridefmu describe {1}`); a model file describes a car (coordinates, elements, roads)",
                path.display(),
                definition.name()
            ))
        })?
        .clone();
    Ok(Chosen { model, definition, file: Some(path.to_path_buf()) })
}

/// What an analysis of the linear model prints first of a nonlinear one (none for a linear
/// one): that `what` is the linearization's, and what is the model `itself`. Its JSON says
/// `"linearized": true`.
pub fn linearization(model: &Model, what: &str, itself: &str) -> Option<String> {
    let nonlinear: Vec<&str> = model.elements.iter().filter(|e| !e.is_linear()).map(|e| e.name.as_str()).collect();
    (!nonlinear.is_empty()).then(|| {
        format!(
            "{what} linearized about the static equilibrium: {} at each characteristic's slope at 0 (a bump stop open, a lift-off tire in contact); {itself}",
            nonlinear.join(", ")
        )
    })
}

/// `chosen` for an analysis of the linear model (`command`): a nonlinear model is refused by
/// name, since its numbers would be the linearization's without saying so.
pub fn linear_only(chosen: Chosen, command: &str) -> Result<Chosen> {
    match chosen.model.elements.iter().find(|e| !e.is_linear()) {
        None => Ok(chosen),
        Some(e) => Err(Error::Invalid(format!(
            "{}: element {} is nonlinear (a characteristic table, an asymmetric damper, a bump stop or lift-off): `ridefmu {command}` serves linear models only in this version; `ridefmu simulate` runs it and `ridefmu package` packages it as an FMU",
            chosen.file.as_deref().map_or(chosen.model.name.clone(), |f| f.display().to_string()),
            e.name
        ))),
    }
}

pub fn shipped_names() -> String {
    models::FILES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

/// `NAME=VALUE` pairs, each name a parameter (or a start value) of the model's FMU.
pub fn assignments(model: &Model, sets: &[String]) -> Result<Vec<(String, f64)>> {
    sets.iter()
        .map(|set| {
            let (name, value) = set.split_once('=').ok_or_else(|| Error::Invalid(format!("--set {set:?}: expected NAME=VALUE")))?;
            let value: f64 = value.trim().parse().map_err(|_| Error::Invalid(format!("--set {set}: {value:?} is not a number")))?;
            let name = name.trim();
            let is_start = name.strip_prefix("start.").is_some_and(|s| model.states.iter().any(|(n, _)| n == s));
            if model.parameter(name).is_some() || is_start {
                Ok((name.to_string(), value))
            } else {
                let known: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
                Err(Error::Invalid(format!(
                    "--set {set}: {name:?} is not a parameter of {} (parameters: {})",
                    model.name,
                    known.join(", ")
                )))
            }
        })
        .collect()
}

/// The model's physical parameters with the assignments applied and checked. Start values
/// are refused unless `starts_allowed` (only a time response uses them).
pub fn parameters(model: &Arc<Model>, assignments: &[(String, f64)], starts_allowed: bool) -> Result<Vec<f64>> {
    let mut changes = Vec::new();
    for (name, value) in assignments {
        match model.parameter(name) {
            Some(i) => changes.push((i, *value)),
            None if starts_allowed => {}
            None => return Err(Error::Invalid(format!("--set {name}: a start value has no effect on this analysis"))),
        }
    }
    let mut sim = Simulator::new(model.clone());
    sim.set_parameters(&changes)?;
    Ok(sim.parameters().to_vec())
}

/// A speed in m/s from `13.9`, `13.9m/s`, `50km/h` or `31mph` (0.44704 m/s each, exactly).
pub fn speed(text: &str) -> Result<f64> {
    let t = text.trim().replace(' ', "");
    let units = [("km/h", 1.0 / 3.6), ("m/s", 1.0), ("mph", 0.44704)];
    let (number, factor) = units.iter().find_map(|(unit, f)| t.strip_suffix(unit).map(|n| (n, *f))).unwrap_or((t.as_str(), 1.0));
    let what = "a speed is a positive number in m/s, or with its unit: 13.9, 13.9m/s, 50km/h or 31mph";
    match number.parse::<f64>() {
        // Beyond these the road's spectrum and delays leave double precision's range.
        Ok(v) if v.is_finite() && (1e-3..=1e3).contains(&(v * factor)) => Ok(v * factor),
        Ok(v) if v > 0.0 => Err(Error::Invalid(format!("--speed {text}: a road vehicle's speed is between 1e-3 and 1e3 m/s"))),
        Ok(v) if v <= 0.0 => Err(Error::Invalid(format!("--speed {text}: the car drives forward along the road, so {what}"))),
        _ => Err(Error::Invalid(format!("--speed {text:?}: {what}"))),
    }
}

/// A position `X,Y` in m.
pub fn point(name: &str, text: &str) -> Result<(f64, f64)> {
    let parsed = text.split_once(',').and_then(|(x, y)| Some((x.trim().parse::<f64>().ok()?, y.trim().parse::<f64>().ok()?)));
    match parsed {
        Some((x, y)) if x.is_finite() && y.is_finite() => Ok((x, y)),
        _ => Err(Error::Invalid(format!("{name} {text:?}: expected two numbers X,Y in m, such as 0.4,0.35"))),
    }
}

pub fn positive(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::Invalid(format!("{name} = {value} must be a finite positive number")))
    }
}
