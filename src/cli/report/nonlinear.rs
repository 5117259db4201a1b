//! The nonlinear quarter car beside its linearization: over a bump, and on class C and D roads
//! in the time domain and by the two linear analyses (about the static position, and the
//! Gaussian equivalent).

use std::path::Path;
use std::sync::Arc;

use crate::master;
use crate::output::sci;
use ridefmu_core::analysis::equivalent;
use ridefmu_core::analysis::ride::{self, Ride};
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::road::Tracks;
use ridefmu_runtime::fmu::Definition;

use super::super::package::PackagedForRun;
use super::super::plot::{self, Panel, Series};
use super::road::completed;
use super::{Section, Table};

/// The examples, as the binary carries them: the report runs from any folder.
const NONLINEAR: (&str, &str) = ("QuarterCarNonlinear.toml", include_str!("../../../examples/models/QuarterCarNonlinear.toml"));
const LINEARIZED: (&str, &str) = ("QuarterCarLinearized.toml", include_str!("../../../examples/models/QuarterCarLinearized.toml"));
/// The road runs' speed, m/s: 80 km/h.
const SPEED: f64 = 80.0 / 3.6;
const OUTPUTS: [&str; 3] = ["body.a", "suspension.deflection", "tire.force"];

/// An example's model and its FMU, packaged for the report's runs.
struct Example {
    model: Arc<Model>,
    packaged: PackagedForRun,
}

fn example((name, text): (&str, &str)) -> Result<Example> {
    let packaged = PackagedForRun::of(&Definition::from_resource(name, text)?, "report")?;
    Ok(Example { model: Arc::new(models::parse(name, text)?), packaged })
}

fn run(fmu_dir: &Path, car: &Example, road: &str, duration: f64, settle: f64, sets: &[&str]) -> Result<master::Run> {
    let mut options = master::Options::new(road.into(), SPEED, duration, fmu_dir.to_path_buf());
    options.car_fmu = Some(car.packaged.fmu.clone());
    options.settle = settle;
    options.sets = sets.iter().map(|s| s.to_string()).collect();
    options.outputs = Some(OUTPUTS.iter().map(|s| s.to_string()).collect());
    completed(&car.model, &options)
}

/// Both cars' traces of each output in one panel.
fn beside(nonlinear: &master::Run, linear: &master::Run) -> Vec<Panel> {
    OUTPUTS
        .iter()
        .map(|name| {
            let series = [("nonlinear", nonlinear), ("linearized", linear)].map(|(label, run)| {
                let k = run.traces.names.iter().position(|n| n == name).expect("a traced output");
                Series { label: label.into(), points: run.traces.points[k].clone() }
            });
            Panel { y_label: name.to_string(), series: series.into() }
        })
        .collect()
}

pub fn nonlinear_section(fmu_dir: &Path, figures: &Path) -> Result<Section> {
    let (nonlinear_car, linear) = (example(NONLINEAR)?, example(LINEARIZED)?);
    let nonlinear = nonlinear_car.model.clone();
    let bump = ["bump.height=0.1"];
    let file = "nonlinear-bump.svg".to_string();
    let title = "QuarterCarNonlinear and its linearization over a bump 100 mm high at 80 km/h";
    let (over, under) = (run(fmu_dir, &nonlinear_car, "bump", 2.0, 0.0, &bump)?, run(fmu_dir, &linear, "bump", 2.0, 0.0, &bump)?);
    plot::time_histories(&figures.join(&file), title, &beside(&over, &under))?;
    let peak = |r: &master::Run, name: &str| r.summary_json()[name]["peak"].as_f64().unwrap_or(f64::NAN);
    let mut bump_rows = Vec::new();
    for name in OUTPUTS {
        bump_rows.push(vec![name.to_string(), sci(peak(&over, name), 4), sci(peak(&under, name), 4)]);
    }
    let parameters = nonlinear.defaults();
    let (settle, duration) = (5.0, 600.0);
    let band = (Some(ride::iso_band(SPEED).0), Some(ride::iso_band(SPEED).1));
    let mut rows = Vec::new();
    for class in ['C', 'D'] {
        let gd = ride::road_class(&class.to_string())?;
        let road = format!("iso8608:{class}");
        let time = run(fmu_dir, &nonlinear_car, &road, duration + settle, settle, &[])?.summary_json();
        let linear_time = run(fmu_dir, &linear, &road, duration + settle, settle, &[])?.summary_json();
        let equivalent = equivalent::linearize(&nonlinear, &parameters, gd, SPEED, Tracks::Independent, band)?;
        let rides = [
            Ride::with_values(&nonlinear, &parameters, &equivalent.values, gd, SPEED, Tracks::Independent, band)?,
            Ride::new(&nonlinear, &parameters, gd, SPEED, Tracks::Independent, band)?,
        ];
        for name in ["body.a", "tire.force"] {
            let o = nonlinear.outputs.iter().position(|x| x.name == name).expect("an output of the example");
            let analysed = rides.each_ref().map(|r| r.rms(o, false).value().unwrap_or(f64::NAN));
            let simulated = time[name]["rms"].as_f64().unwrap_or(f64::NAN);
            rows.push(vec![
                format!("{class} ({} iterations)", equivalent.iterations),
                name.to_string(),
                sci(simulated, 4),
                format!("{} ({:+.1}%)", sci(analysed[0], 4), 100.0 * (analysed[0] / simulated - 1.0)),
                format!("{} ({:+.1}%)", sci(analysed[1], 4), 100.0 * (analysed[1] / simulated - 1.0)),
                sci(linear_time[name]["rms"].as_f64().unwrap_or(f64::NAN), 4),
            ]);
        }
        let tire = &time["tire.force"];
        let stop = &time["bumpstop.force"];
        rows.push(vec![
            format!("{class}"),
            "lift-offs, bump-stop hits".into(),
            format!(
                "{} ({} s in the air), {} ({} s in contact)",
                tire["liftoff_count"],
                sci(tire["airborne_time"].as_f64().unwrap_or(0.0), 3),
                stop["contact_count"],
                sci(stop["contact_time"].as_f64().unwrap_or(0.0), 3)
            ),
            String::new(),
            String::new(),
            String::new(),
        ]);
    }
    Ok(Section {
        title: "A nonlinear quarter car".into(),
        text: format!(
            "QuarterCarNonlinear (examples/models/), a passenger car's rear corner from IPG CarMaker's example vehicle \
             DemoCar: an asymmetric, digressive damper, a progressive bump stop 80 mm from the static position and a \
             tire that leaves the road; beside it QuarterCarLinearized, the same car with each characteristic at its \
             slope at the static position. Both are co-simulated with the Road FMU by ridefmu simulate, the nonlinear \
             one stepped exactly between its kinks. On the roads, {duration} s at 80 km/h after {settle} s of \
             settling, against ridefmu ride over ISO 8608's band: the Gaussian equivalent linearization (ride \
             --equivalent) and the linearization about the static position."
        ),
        tables: vec![
            Table {
                caption: "Over the bump (100 mm, 80 km/h): peaks".into(),
                header: ["output", "nonlinear", "linearized"].map(String::from).to_vec(),
                rows: bump_rows,
            },
            Table {
                caption: "RMS on ISO 8608 roads at 80 km/h: the nonlinear car simulated, its two linear analyses, and the linearized car simulated".into(),
                header: ["class", "output", "simulated", "equivalent linearization", "linearization at rest", "linearized car simulated"]
                    .map(String::from)
                    .to_vec(),
                rows,
            },
        ],
        figures: vec![(file, format!("{title}: the Road and car FMUs co-simulated by ridefmu simulate"))],
    })
}
