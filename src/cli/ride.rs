//! `ridefmu ride`: ride comfort and road holding on an ISO 8608 road.

use std::sync::Arc;

use crate::args;
use crate::output::{print_json, sci};
use clap::Args;
use ridefmu_core::analysis::equivalent::{self, Linearization};
use ridefmu_core::analysis::ride::{self, Metric, RELATIVE_TOLERANCE, Ride, Rms};
use ridefmu_core::analysis::weighting::comfort;
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::control::Law;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_core::road::Tracks;
use serde_json::{Map, Value, json};

use super::shared::{Common, ModelArgs, RoadArgs, SeatArg};

#[derive(Args)]
pub struct RideArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    seat: SeatArg,
    /// Close every corner's actuator by an ideal linear law (gain --set
    /// controller.skyhook.damping=... or controller.groundhook.damping=...).
    #[arg(long, value_parser = ["skyhook", "groundhook"])]
    controller: Option<String>,
    /// A nonlinear model's Gaussian equivalent linearization in place of its linearization
    /// about the static equilibrium: each characteristic's gain minimizing the mean-square
    /// force error under the Gaussian response (mean shift included), iterated to a fixed
    /// point.
    #[arg(long)]
    equivalent: bool,
    #[command(flatten)]
    common: Common,
}

impl RideArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.on_road("ride")?;
        let car = match &self.controller {
            Some(name) => Arc::new(ridefmu_core::control::closed_loop(&chosen.model, Law::from_name(name)?)?),
            None => chosen.model.clone(),
        };
        let parameters = self.common.parameters(&car)?;
        let road = self.road.road(car.track_width(&parameters))?;
        let model = self.seat.on(&car)?;
        if self.equivalent && model.is_linear() {
            return Err(Error::Invalid(format!("{} is linear: --equivalent linearizes nonlinear elements, and it has none", model.name)));
        }
        run(&model, &parameters, &road, self.equivalent, self.common.json)
    }
}

pub struct Road {
    pub class: String,
    pub speed: f64,
    pub tracks: Tracks,
    pub min_frequency: Option<f64>,
    pub max_frequency: Option<f64>,
    /// Which ends are ISO 8608's (in cycles/m, so in Hz they move with the speed).
    pub iso_ends: (bool, bool),
}

impl Road {
    /// The road spectrum's band: ISO 8608's at `speed` unless `white`, with the ends given
    /// (Hz) in its place; `white` leaves the other ends at 0 and infinity.
    pub fn new(class: String, speed: f64, tracks: Tracks, white: bool, min_frequency: Option<f64>, max_frequency: Option<f64>) -> Road {
        let (lo, hi) = if white { (None, None) } else { (Some(ride::iso_band(speed).0), Some(ride::iso_band(speed).1)) };
        let iso_ends = (!white && min_frequency.is_none(), !white && max_frequency.is_none());
        Road { class, speed, tracks, min_frequency: min_frequency.or(lo), max_frequency: max_frequency.or(hi), iso_ends }
    }

    /// How the tracks relate, in words after a comma, on a model with more than one (empty
    /// on one track, where they do not matter).
    pub fn tracks_phrase(&self, model: &Model) -> String {
        if model.roads.iter().all(|r| r.track == model.roads[0].track) {
            return String::new();
        }
        match self.tracks {
            Tracks::Independent => ", tracks independent".into(),
            Tracks::Identical => ", tracks identical".into(),
            Tracks::Isotropic { width } => format!(", tracks {width} m apart on an isotropic surface"),
        }
    }

    /// The tracks' name and width (isotropic) for JSON.
    pub fn tracks_json(&self) -> (&'static str, Option<f64>) {
        match self.tracks {
            Tracks::Independent => ("independent", None),
            Tracks::Identical => ("identical", None),
            Tracks::Isotropic { width } => ("isotropic", Some(width)),
        }
    }

    /// The band in words, in Hz and in cycles/m at the speed.
    pub fn band(&self) -> String {
        let (lo, hi) = (self.min_frequency.unwrap_or(0.0), self.max_frequency.unwrap_or(f64::INFINITY));
        if (lo, hi) == (0.0, f64::INFINITY) {
            return "white road velocity, 0 Hz to infinity".into();
        }
        let hz = format!("{} to {} Hz", short(lo), short(hi));
        if (lo, hi) == ride::iso_band(self.speed) {
            format!("ISO 8608's band, {} to {} cycles/m: {hz} at this speed", ride::ISO_8608_BAND.0, ride::ISO_8608_BAND.1)
        } else {
            format!("a road spectrum from {hz} ({} to {} cycles/m)", short(lo / self.speed), short(hi / self.speed))
        }
    }
}

/// The equivalent linearization's first lines: how it was reached and each element's gains.
fn print_equivalent(model: &Model, e: &Linearization) {
    println!(
        "everything below is the Gaussian equivalent linearization on this road ({} iterations to a relative {:e}); `ridefmu simulate` runs the model itself",
        e.iterations,
        equivalent::TOLERANCE
    );
    for q in &e.equivalents {
        let contact = q.contact.map_or(String::new(), |p| format!(", on the road {:.4} % of the time", 100.0 * p));
        println!(
            "  {}: stiffness {} N/m, damping {} N.s/m, mean extension {} m (RMS {} m, rate RMS {} m/s){contact}",
            model.elements[q.element].name,
            sci(q.stiffness, 4),
            sci(q.damping, 4),
            sci(q.mean_extension, 4),
            sci(q.extension_rms, 4),
            sci(q.rate_rms, 4)
        );
    }
}

/// Four significant digits without trailing zeros; "infinity" for ∞.
pub fn short(x: f64) -> String {
    if !x.is_finite() {
        return "infinity".into();
    }
    if x == 0.0 {
        return "0".into();
    }
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    let text = format!("{x:.decimals$}");
    if text.contains('.') { text.trim_end_matches('0').trim_end_matches('.').to_string() } else { text }
}

/// The metrics and how they were computed, of the equivalent linearization where it is given.
pub fn compute(model: &Model, parameters: &[f64], road: &Road, equivalent: Option<&Linearization>) -> Result<(Vec<Metric>, &'static str)> {
    let gd = ride::road_class(&road.class)?;
    // A feedback can destabilize what the passive car's damping holds: the spectrum of an
    // unstable loop is no stationary response.
    if !model.feedback.is_empty() {
        let a = StateSpace::new(model, parameters).a;
        if let Some(l) = a.complex_eigenvalues().iter().find(|l| l.re >= 0.0) {
            return Err(Error::Invalid(format!(
                "{} closed by its controllers is not stable (eigenvalue {l}): no stationary ride",
                model.name
            )));
        }
    }
    let band = (road.min_frequency, road.max_frequency);
    let ride = match equivalent {
        Some(e) => Ride::with_values(model, parameters, &e.values, gd, road.speed, road.tracks, band)?,
        None => Ride::new(model, parameters, gd, road.speed, road.tracks, band)?,
    };
    Ok((ride::metrics(model, parameters, &ride), ride.method()))
}

/// The Gaussian equivalent linearization of `model` on `road`.
fn equivalent(model: &Model, parameters: &[f64], road: &Road) -> Result<Linearization> {
    let gd = ride::road_class(&road.class)?;
    equivalent::linearize(model, parameters, gd, road.speed, road.tracks, (road.min_frequency, road.max_frequency))
}

/// Each equivalent element's gains, mean extension and contact, as JSON.
fn equivalent_json(model: &Model, e: &Linearization) -> Value {
    let elements: Map<String, Value> = e
        .equivalents
        .iter()
        .map(|q| {
            let entry = json!({
                "stiffness": q.stiffness,
                "damping": q.damping,
                "mean_extension": q.mean_extension,
                "extension_rms": q.extension_rms,
                "rate_rms": q.rate_rms,
                "contact_probability": q.contact,
            });
            (model.elements[q.element].name.clone(), entry)
        })
        .collect();
    json!({"iterations": e.iterations, "relative_tolerance": equivalent::TOLERANCE, "elements": elements})
}

fn rms_json(rms: Rms) -> Value {
    rms.value().map_or(Value::Null, Value::from)
}

pub fn to_json(model: &Model, road: &Road, metrics: &[Metric], method: &str, equivalent: Option<&Linearization>) -> Value {
    let mut map = Map::new();
    let mut worst: f64 = 0.0;
    for m in metrics {
        let mut entry = Map::new();
        entry.insert("rms".into(), rms_json(m.rms));
        if let Rms::Finite { relative_error, .. } = m.rms {
            worst = worst.max(relative_error);
        } else {
            entry.insert("unbounded".into(), Value::Bool(true));
        }
        if let Some(wk) = m.rms_wk {
            entry.insert("rms_wk".into(), rms_json(wk));
            if let Some(v) = wk.value() {
                entry.insert("comfort".into(), comfort(v).into());
            }
        }
        if let Some(load) = m.static_load {
            entry.insert("static_load".into(), load.into());
            entry.insert("liftoff_probability".into(), m.liftoff_probability.map_or(Value::Null, Value::from));
        }
        map.insert(m.name.clone(), Value::Object(entry));
    }
    let (tracks, track_width) = road.tracks_json();
    let mut value = json!({
        "model": model.name,
        "linearized": !model.is_linear(),
        "road_class": road.class.to_ascii_uppercase(),
        "speed": road.speed,
        "tracks": tracks,
        "track_width": track_width,
        "min_frequency": road.min_frequency,
        "max_frequency": road.max_frequency,
        "band": road.band(),
        "metrics": map,
        "integration": {
            "method": method,
            "relative_tolerance": RELATIVE_TOLERANCE,
            "largest_estimated_relative_error": worst,
        },
    });
    if let Some(e) = equivalent {
        value["equivalent_linearization"] = equivalent_json(model, e);
    }
    value
}

pub fn run(model: &Model, parameters: &[f64], road: &Road, equivalent: bool, as_json: bool) -> Result<()> {
    let linearization = if equivalent { Some(self::equivalent(model, parameters, road)?) } else { None };
    let (metrics, method) = compute(model, parameters, road, linearization.as_ref())?;
    if as_json {
        let value = to_json(model, road, &metrics, method, linearization.as_ref());
        print_json(&value);
        return Ok(());
    }
    match &linearization {
        Some(e) => print_equivalent(model, e),
        None => {
            if let Some(note) = args::linearization(model, "everything below", "`ridefmu simulate` runs the model itself") {
                println!("{note}");
            }
        }
    }
    println!(
        "{} on an ISO 8608 class {} road at {:.2} m/s ({:.1} km/h){}",
        model.name,
        road.class.to_ascii_uppercase(),
        road.speed,
        road.speed * 3.6,
        road.tracks_phrase(model)
    );
    println!("RMS over {}", road.band());
    for parameter in model.parameters.iter().filter(|p| p.name.starts_with("controller.")) {
        let value = parameters[model.parameter(&parameter.name).expect("listed")];
        println!("closed loop: every corner's actuator driven by the ideal law, {} = {value} N.s/m", parameter.name);
    }
    let width = metrics.iter().map(|m| m.name.len()).max().unwrap_or(0).max(6);
    println!("{:<width$} {:>12} {:>12} {:>12}  comfort", "metric", "RMS", "Wk RMS", "P(lift-off)");
    let mut unbounded = false;
    for m in &metrics {
        let mut show = |r: Option<Rms>| match r {
            Some(Rms::Finite { rms, .. }) => sci(rms, 4),
            Some(Rms::Unbounded) => {
                unbounded = true;
                "unbounded".into()
            }
            None => String::new(),
        };
        let rms = show(Some(m.rms));
        let wk = show(m.rms_wk);
        let liftoff = m.liftoff_probability.map_or(String::new(), |p| sci(p, 3));
        let band = m.rms_wk.and_then(Rms::value).map_or(String::new(), comfort);
        println!("{:<width$} {rms:>12} {wk:>12} {liftoff:>12}  {band}", m.name);
    }
    if unbounded {
        println!(
            "unbounded: the output feeds through the road velocity by a damper on the road (tire damping or \
             rayleigh.beta), and white road velocity has infinite power; set that damping to 0 or limit the \
             road spectrum (ISO 8608's band without --white, or --max-frequency)"
        );
    }
    Ok(())
}
