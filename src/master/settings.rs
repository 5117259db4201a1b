//! What a run sets before initialization: the road a `--road` choice stands for, the speed, the
//! controllers' law, and `--set NAME=VALUE` on whichever FMU has the variable.

use ridefmu_core::analysis::ride;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::road::Grid;

use crate::loader::{Fmu, Instance};

/// Which FMU a setting is for: the road, the car, or every corner's controller.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Road,
    Car,
    Controller,
}

/// A value for a variable of either FMU, typed as its modelDescription declares it.
pub enum Setting {
    Real(f64),
    Integer(i32),
    Text(String),
}

/// The road settings a `--road` choice stands for.
pub fn road_settings(road: &str) -> Result<Vec<(String, Setting)>> {
    let profile = |k| ("profile".to_string(), Setting::Integer(k));
    let (kind, argument) = road.split_once(':').map_or((road, None), |(k, a)| (k, Some(a)));
    Ok(match (kind, argument) {
        ("flat", None) => vec![profile(0)],
        ("harmonic", None) => vec![profile(1)],
        ("bump", None) => vec![profile(3)],
        ("iso8608", Some(class)) => {
            let index = ride::ROAD_CLASSES.iter().position(|(c, _)| class.eq_ignore_ascii_case(&c.to_string()));
            let index = index.ok_or_else(|| Error::Invalid(format!("--road {road}: unknown ISO 8608 class {class:?} (A to H)")))?;
            vec![profile(2), ("iso8608.class".into(), Setting::Integer(index as i32 + 1))]
        }
        ("file", Some(path)) => {
            let path = std::fs::canonicalize(path).map_err(|e| Error::io(path, e))?;
            vec![profile(4), ("file".into(), Setting::Text(path.display().to_string()))]
        }
        _ => return Err(Error::Invalid(format!("--road {road:?}: expected iso8608:CLASS, harmonic, bump, flat or file:PATH"))),
    })
}

/// Applies `name = value` to whichever FMU has the variable.
pub fn assign(fmu: &Fmu, instance: &Instance, name: &str, value: &Setting) -> Result<()> {
    let vr = [fmu.value_reference(name)?];
    match value {
        Setting::Real(x) => instance.set_real(&vr, &[*x]),
        Setting::Integer(k) => instance.set_integer(&vr, &[*k]),
        Setting::Text(s) => instance.set_string(&vr, &[s]),
    }
}

/// `--set NAME=VALUE`, parsed for the type of the variable in the FMU that has it;
/// `controller.NAME` is the controllers' `NAME`.
pub fn parse_set(road: &Fmu, car: &Fmu, controller: Option<&Fmu>, set: &str) -> Result<(Target, String, Setting)> {
    let (name, text) = set.split_once('=').ok_or_else(|| Error::Invalid(format!("--set {set:?}: expected NAME=VALUE")))?;
    let name = name.trim();
    let on_controller = name.strip_prefix("controller.").and_then(|n| controller.and_then(|c| c.variable(n)).map(|v| (n, v)));
    let (target, name, variable) = match (on_controller, car.variable(name), road.variable(name)) {
        (Some((n, v)), _, _) => (Target::Controller, n, v),
        (None, Some(v), _) => (Target::Car, name, v),
        (None, None, Some(v)) => (Target::Road, name, v),
        (None, None, None) => {
            let controllers = if controller.is_some() { ", the controllers (controller.NAME)" } else { "" };
            return Err(Error::Invalid(format!(
                "--set {set}: neither {}{controllers} nor the road has a variable {name:?}",
                car.model_name
            )));
        }
    };
    let (article, kind) = if variable.ty == "Integer" { ("an", "a whole number") } else { ("a", "a number") };
    let bad = || Error::Invalid(format!("--set {set}: {name} is {article} {} variable: give {kind}, not {text:?}", variable.ty));
    let value = match variable.ty.as_str() {
        "Integer" => Setting::Integer(text.trim().parse().map_err(|_| bad())?),
        "String" => Setting::Text(text.to_string()),
        _ => Setting::Real(text.trim().parse().map_err(|_| bad())?),
    };
    Ok((target, name.to_string(), value))
}

/// The checks a run's length makes of a measured road (`path`): the front wheels, `start` m
/// along it at the start, must not run past its end in `duration` s at `speed` (beyond it the
/// profile is level, and the summary would average a flat road in); and a warning where its
/// elevations look like millimetres: an RMS slope between samples beyond ISO 8608's class H
/// over its band (`√(4π² Gd(n0) n0² (n_max − n_min))`, 0.54), which no road has and a profile
/// in mm read as m (1000 times steeper) always does.
pub fn measured_road(path: &str, start: f64, speed: f64, duration: f64) -> Result<Option<String>> {
    let measured = ridefmu_core::road::measured::Measured::read(std::path::Path::new(path))?;
    let distances: Vec<f64> = match &measured.distances {
        Grid::Uniform { start, spacing } => (0..measured.sections[0].len()).map(|k| start + *spacing * k as f64).collect(),
        Grid::Listed(d) => d.clone(),
    };
    let (first, last) = (distances[0], distances[distances.len() - 1]);
    let reach = start + speed * duration;
    // Past the end by more than the rounding of the steps' sum.
    if reach - last > 1e-9 * last.abs().max(1.0) {
        let longest = format!("{:.6}", (last - start) / speed);
        let longest = longest.trim_end_matches('0').trim_end_matches('.');
        return Err(Error::Invalid(format!(
            "--road file:{path}: the profile ends at {last} m, but the front wheels reach {reach} m in {duration} s at {speed} m/s from {start} m: \
             give --duration {longest:.6} or less, or a longer profile (it spans {first} m to {last} m)"
        )));
    }
    let (class_h, (n_min, n_max)) = (ride::ROAD_CLASSES[7].1, ride::ISO_8608_BAND);
    let limit = (4.0 * std::f64::consts::PI.powi(2) * class_h * ride::N0 * ride::N0 * (n_max - n_min)).sqrt();
    let slopes = measured.sections.iter().flat_map(|z| z.windows(2).zip(distances.windows(2)).map(|(z, d)| (z[1] - z[0]) / (d[1] - d[0])));
    let (sum, count) = slopes.fold((0.0, 0usize), |(s, n), g| (s + g * g, n + 1));
    let rms = (sum / count.max(1) as f64).sqrt();
    Ok((rms > limit).then(|| {
        format!(
            "--road file:{path}: the elevations' RMS slope is {rms:.3}, steeper than ISO 8608's class H ({limit:.2} over its band): are they in mm? A road file's elevations are read as m"
        )
    }))
}

/// The road a run drove on, as the Road unit has it after initialization: what a reader of the
/// results needs to reproduce it.
#[derive(Clone, Debug, PartialEq)]
pub struct RoadRecord {
    /// The Road unit's `profile`: 0 flat, 1 harmonic, 2 ISO 8608 random, 3 bump, 4 measured.
    pub profile: i32,
    /// ISO 8608 class 1..8 (A..H), and `Gd(n0)` where it overrides the class (> 0).
    pub class: i32,
    pub gd0: f64,
    pub seed: i32,
    /// 1 identical, 2 independent, 3 isotropic surface.
    pub tracks: i32,
    /// Track width and wheelbase, m.
    pub track: f64,
    pub wheelbase: f64,
    /// The measured road's file.
    pub file: Option<String>,
}

impl RoadRecord {
    pub fn read(fmu: &Fmu, road: &Instance, file: Option<String>) -> Result<RoadRecord> {
        let integers =
            ["profile", "iso8608.class", "seed", "tracks"].map(|n| fmu.value_reference(n)).into_iter().collect::<Result<Vec<_>>>()?;
        let reals = ["iso8608.Gd0", "track", "wheelbase"].map(|n| fmu.value_reference(n)).into_iter().collect::<Result<Vec<_>>>()?;
        let (mut k, mut x) = ([0; 4], [0.0; 3]);
        road.get_integer(&integers, &mut k)?;
        road.get_real(&reals, &mut x)?;
        Ok(RoadRecord { profile: k[0], class: k[1], seed: k[2], tracks: k[3], gd0: x[0], track: x[1], wheelbase: x[2], file })
    }

    fn tracks_name(&self) -> &'static str {
        match self.tracks {
            1 => "identical",
            2 => "independent",
            _ => "isotropic",
        }
    }

    fn class_name(&self) -> String {
        ride::ROAD_CLASSES.get(self.class as usize - 1).map_or_else(|| self.class.to_string(), |(c, _)| c.to_string())
    }

    /// One line for a summary's header.
    pub fn describe(&self) -> String {
        let profile = match self.profile {
            0 => "flat".to_string(),
            1 => "harmonic".to_string(),
            2 if self.gd0 > 0.0 => format!("ISO 8608 random, Gd(n0) = {} m3, seed {}, {} tracks", self.gd0, self.seed, self.tracks_name()),
            2 => format!("ISO 8608 class {} random, seed {}, {} tracks", self.class_name(), self.seed, self.tracks_name()),
            3 => "half-sine bump".to_string(),
            _ => format!("measured, {}", self.file.as_deref().unwrap_or("")),
        };
        format!("road: {profile}; track width {} m, wheelbase {} m", self.track, self.wheelbase)
    }

    pub fn to_json(&self) -> serde_json::Value {
        let profile = ["flat", "harmonic", "iso8608", "bump", "file"].get(self.profile as usize).copied().unwrap_or("file");
        serde_json::json!({
            "profile": profile,
            "class": (self.profile == 2 && self.gd0 == 0.0).then(|| self.class_name()),
            "Gd0": (self.profile == 2 && self.gd0 > 0.0).then_some(self.gd0),
            "seed": (self.profile == 2).then_some(self.seed),
            "tracks": (self.profile == 2).then(|| self.tracks_name()),
            "track_width": self.track,
            "wheelbase": self.wheelbase,
            "file": self.file,
        })
    }
}
