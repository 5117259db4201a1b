//! `ridefmu compare`: passive against each control law on one ISO 8608 road — the comfort /
//! road-holding trade-off. The passive car and the ideal laws (skyhook, groundhook) are exact:
//! spectral RMS values of the (closed-loop) state space over the Road unit's band; the
//! semi-active laws are co-simulated by `simulate` on a long road of the same class and band.
//! A carpet over the skyhook gain and the passive damping shows the trade-off surface.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::args;
use crate::master;
use crate::output::{sci, write_atomically};
use crate::shipped;
use clap::Args;
use ridefmu_core::analysis::ride::{self, ISO_8608_BAND, Metric, Ride, Rms};
use ridefmu_core::control::{self, Law};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_core::road::Tracks;
use serde_json::{Value, json};

use super::package::PackagedForRun;
use super::plot::{self, Series};
use super::shared::{ModelArgs, SpeedArg};

#[derive(Args)]
pub struct CompareArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// ISO 8608 road class, A to H.
    #[arg(long, default_value = "C")]
    road_class: String,
    #[command(flatten)]
    speed: SpeedArg,
    /// Co-simulated time of each semi-active run in s (after 10 s to settle).
    #[arg(long, default_value_t = 300.0)]
    duration: f64,
    /// Draw the carpet (Wk body acceleration against tire load) as an SVG figure.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Folder with the packaged FMUs (default: ./fmu, else the FMUs shipped with ridefmu).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
    /// Set a car parameter or a controller one as controller.NAME (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Print machine-readable JSON on stdout.
    #[arg(long)]
    json: bool,
}

impl CompareArgs {
    pub fn run(self) -> Result<()> {
        let chosen = args::linear_only(self.model.on_road("compare")?, "compare")?;
        if chosen.model.output("body.a").is_none() {
            return Err(Error::Invalid(format!(
                "compare ranks the laws by the body's acceleration body.a, and {} has none: give the sprung mass's bounce coordinate body = \"body\"",
                chosen.model.name
            )));
        }
        // A model file's car is packaged for the co-simulated laws; the folder goes with it.
        let packaged = PackagedForRun::new(&chosen, "compare")?;
        let options = Options {
            car_fmu: packaged.as_ref().map(|p| p.fmu.clone()),
            road_class: self.road_class,
            speed: self.speed.value()?,
            duration: args::positive("--duration", self.duration)?,
            sets: self.set,
            fmu_dir: shipped::fmu_folder(self.fmu_dir.as_deref())?,
            plot: self.plot,
            json: self.json,
        };
        run(&chosen.model, &options)
    }
}

struct Options {
    pub road_class: String,
    pub speed: f64,
    /// Co-simulated time of each semi-active run, s (after 10 s left to settle).
    pub duration: f64,
    pub sets: Vec<String>,
    pub fmu_dir: PathBuf,
    /// The car's FMU when it is a model file's, packaged for the run.
    pub car_fmu: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    pub json: bool,
}

/// One row: RMS body acceleration, its Wk-weighted RMS, and the root mean square over the
/// corners of suspension travel and dynamic tire load.
struct Row {
    label: String,
    method: &'static str,
    values: [f64; 4],
}

const SETTLE: f64 = 10.0;
/// The carpet's skyhook gains and passive dampings, N.s/m.
const SKYHOOK_GAINS: [f64; 4] = [0.0, 1000.0, 2500.0, 5000.0];
const PASSIVE_DAMPINGS: [f64; 5] = [250.0, 500.0, 1000.0, 2000.0, 4000.0];

/// The root mean square over the outputs whose name ends with `suffix`.
fn pooled(values: impl Iterator<Item = (String, f64)>, suffix: &str) -> f64 {
    let picked: Vec<f64> = values.filter(|(n, _)| n.ends_with(suffix)).map(|(_, v)| v * v).collect();
    (picked.iter().sum::<f64>() / picked.len().max(1) as f64).sqrt()
}

fn exact_values(metrics: &[Metric]) -> [f64; 4] {
    let rms = |m: &Metric| m.rms.value().unwrap_or(f64::NAN);
    let body = metrics.iter().find(|m| m.name == "body.a").expect("compare refuses a car without body.a");
    let all = || metrics.iter().map(|m| (m.name.clone(), rms(m)));
    [rms(body), body.rms_wk.and_then(Rms::value).unwrap_or(f64::NAN), pooled(all(), "suspension.deflection"), pooled(all(), "tire.force")]
}

/// The car's exact ride on the band-limited road, with `law` closing every corner if given.
fn exact(model: &Model, sets: &[(String, f64)], law: Option<Law>, options: &Options) -> Result<[f64; 4]> {
    let car = Arc::new(match law {
        Some(law) => control::closed_loop(model, law)?,
        None => model.clone(),
    });
    let parameters = args::parameters(&car, sets, false)?;
    let gd = ride::road_class(&options.road_class)?;
    let band = (Some(options.speed * ISO_8608_BAND.0), Some(options.speed * ISO_8608_BAND.1));
    let ride = Ride::new(
        &car,
        &parameters,
        gd,
        options.speed,
        Tracks::Isotropic { width: car.track_width(&parameters).unwrap_or(ridefmu_core::road::DEFAULT_TRACK_WIDTH) },
        band,
    )?;
    Ok(exact_values(&ride::metrics(&car, &parameters, &ride)))
}

/// A semi-active law co-simulated on the same road, the car's own dampers at 0 (the
/// controller's damper replaces them).
fn simulated(model: &Arc<Model>, law: Law, options: &Options) -> Result<[f64; 4]> {
    let mut sets: Vec<String> =
        model.elements.iter().filter(|e| e.kind.has_actuator() && e.damping.is_some()).map(|e| format!("{}.damping=0", e.name)).collect();
    sets.extend(options.sets.iter().cloned());
    let mut run_options =
        master::Options::new(format!("iso8608:{}", options.road_class), options.speed, options.duration + SETTLE, options.fmu_dir.clone());
    run_options.settle = SETTLE;
    run_options.sets = sets;
    run_options.controller = Some(law);
    run_options.car_fmu = options.car_fmu.clone();
    let run = master::run(model, &run_options)?;
    if run.stopped {
        return Err(Error::Invalid("interrupted: no comparison".into()));
    }
    let summary = run.summary_json();
    let map = summary.as_object().expect("a summary object");
    let all = || map.iter().map(|(n, v)| (n.clone(), v["rms"].as_f64().unwrap_or(f64::NAN)));
    Ok([
        summary["body.a"]["rms"].as_f64().unwrap_or(f64::NAN),
        summary["body.a"]["rms_wk"].as_f64().unwrap_or(f64::NAN),
        pooled(all(), "suspension.deflection"),
        pooled(all(), "tire.force"),
    ])
}

/// Wk body acceleration against tire load over skyhook gain and passive damping: a line per
/// gain of `(damping, Wk body.a, tire load)`.
type Carpet = Vec<(f64, Vec<(f64, f64, f64)>)>;

fn run(model: &Arc<Model>, options: &Options) -> Result<()> {
    // The car's own parameters go to every row; controller.* to the laws that have them.
    let (car_sets, controller_sets): (Vec<String>, Vec<String>) =
        options.sets.iter().cloned().partition(|s| !s.trim_start().starts_with("controller."));
    let car_assignments = args::assignments(model, &car_sets)?;
    let gain = |law: Law| -> Result<Vec<(String, f64)>> {
        let closed = control::closed_loop(model, law)?;
        let mut all = car_assignments.clone();
        for set in &controller_sets {
            if let Some((name, value)) = set.split_once('=')
                && closed.parameter(name.trim()).is_some()
            {
                all.push((
                    name.trim().to_string(),
                    value.trim().parse().map_err(|_| Error::Invalid(format!("--set {set}: not a number")))?,
                ));
            }
        }
        Ok(all)
    };
    let mut rows = vec![Row { label: "passive".into(), method: "exact", values: exact(model, &car_assignments, None, options)? }];
    for law in [Law::Skyhook, Law::Groundhook] {
        rows.push(Row { label: law.name().into(), method: "exact", values: exact(model, &gain(law)?, Some(law), options)? });
    }
    for law in [Law::SemiSkyhook, Law::AccelerationDriven] {
        rows.push(Row { label: law.name().into(), method: "simulated", values: simulated(model, law, options)? });
    }
    let carpet = carpet(model, &car_assignments, options)?;
    if let Some(path) = &options.plot {
        plot_carpet(model, options, &carpet, path)?;
    }
    if options.json {
        print_json(model, options, &rows, &carpet);
    } else {
        print_table(model, options, &rows);
    }
    Ok(())
}

fn carpet(model: &Model, car_assignments: &[(String, f64)], options: &Options) -> Result<Carpet> {
    let dampers: Vec<String> =
        model.elements.iter().filter(|e| e.kind.has_actuator() && e.damping.is_some()).map(|e| format!("{}.damping", e.name)).collect();
    let mut carpet = Vec::new();
    for &c_sky in &SKYHOOK_GAINS {
        let mut line = Vec::new();
        for &c in &PASSIVE_DAMPINGS {
            let mut sets = car_assignments.to_vec();
            sets.extend(dampers.iter().map(|d| (d.clone(), c)));
            sets.push(("controller.skyhook.damping".into(), c_sky));
            let v = exact(model, &sets, Some(Law::Skyhook), options)?;
            line.push((c, v[1], v[3]));
        }
        carpet.push((c_sky, line));
    }
    Ok(carpet)
}

fn plot_carpet(model: &Model, options: &Options, carpet: &Carpet, path: &Path) -> Result<()> {
    let mut series: Vec<Series> = carpet
        .iter()
        .map(|(c_sky, line)| Series { label: format!("c_sky = {c_sky} N.s/m"), points: line.iter().map(|p| (p.1, p.2)).collect() })
        .collect();
    for (k, &c) in PASSIVE_DAMPINGS.iter().enumerate() {
        series.push(Series {
            label: format!("passive c = {c} N.s/m"),
            points: carpet.iter().map(|(_, line)| (line[k].1, line[k].2)).collect(),
        });
    }
    let title = format!(
        "{} on ISO 8608 class {} at {:.1} km/h: ideal skyhook over passive damping",
        model.name,
        options.road_class.to_ascii_uppercase(),
        options.speed * 3.6
    );
    write_atomically(path, |partial| {
        Ok(plot::lines(partial, &title, "Wk-weighted body acceleration RMS (m/s2)", "dynamic tire load RMS (N)", &series)?)
    })
}

fn print_json(model: &Model, options: &Options, rows: &[Row], carpet: &Carpet) {
    let table: Vec<Value> = rows
        .iter()
        .map(|r| json!({"law": r.label, "method": r.method, "body.a": r.values[0], "body.a_wk": r.values[1], "suspension.deflection": r.values[2], "tire.force": r.values[3]}))
        .collect();
    let grid: Vec<Value> = carpet
        .iter()
        .flat_map(|(c_sky, line)| line.iter().map(move |p| json!({"skyhook": c_sky, "passive": p.0, "body.a_wk": p.1, "tire.force": p.2})))
        .collect();
    crate::output::print_json(
        &json!({"model": model.name, "road_class": options.road_class, "speed": options.speed, "laws": table, "carpet": grid}),
    );
}

fn print_table(model: &Model, options: &Options, rows: &[Row]) {
    println!(
        "{} on ISO 8608 class {} at {:.2} m/s ({:.1} km/h), road band {}-{} cycles/m; semi-active laws co-simulated for {} s",
        model.name,
        options.road_class.to_ascii_uppercase(),
        options.speed,
        options.speed * 3.6,
        ISO_8608_BAND.0,
        ISO_8608_BAND.1,
        options.duration
    );
    println!("{:<28} {:<10} {:>12} {:>12} {:>14} {:>14}", "law", "method", "body.a", "Wk body.a", "travel (m)", "tire load (N)");
    for r in rows {
        println!(
            "{:<28} {:<10} {:>12} {:>12} {:>14} {:>14}",
            r.label,
            r.method,
            sci(r.values[0], 4),
            sci(r.values[1], 4),
            sci(r.values[2], 4),
            sci(r.values[3], 4)
        );
    }
}
