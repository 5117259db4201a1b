//! The road chapter: the Road and car FMUs co-simulated, against the frequency domain.

use std::f64::consts::PI;
use std::path::Path;
use std::sync::Arc;

use crate::args;
use crate::master;
use crate::output::sci;
use ridefmu_core::analysis::ride;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::road::Tracks;

use super::super::plot;
use super::{SPEED, Section, Table};

/// The road unit's sample spacing, m.
const ROAD_SPACING: f64 = 0.01;

/// A road run of `model` for the report: the packaged FMUs through `ridefmu simulate`'s master.
fn road_run(
    fmu_dir: &Path,
    model: &Arc<Model>,
    road: &str,
    duration: f64,
    settle: f64,
    sets: &[&str],
    outputs: &[&str],
) -> Result<master::Run> {
    let mut options = master::Options::new(road.into(), SPEED, duration, fmu_dir.to_path_buf());
    options.settle = settle;
    options.sets = sets.iter().map(|s| s.to_string()).collect();
    options.outputs = Some(outputs.iter().map(|s| s.to_string()).collect());
    completed(model, &options)
}

/// A run for the report, whole: one cut short by Ctrl-C would put a shorter run's statistics
/// in it.
pub(super) fn completed(model: &Arc<Model>, options: &master::Options) -> Result<master::Run> {
    let run = master::run(model, options)?;
    if run.stopped {
        return Err(Error::Invalid("interrupted: the report is not written".into()));
    }
    Ok(run)
}

/// Time histories on a class C road and a bump, and long runs on the class C road against the
/// frequency-domain ride values for the same band, track coherence and wheelbase delay.
pub fn road_section(fmu_dir: &Path, figures: &Path) -> Result<Section> {
    let bicycle = args::model(Some("BicycleCar"), None)?.model;
    let mut list = Vec::new();
    for (road, duration, outputs, caption) in [
        ("iso8608:C", 10.0, ["front.left.z", "rear.left.z", "body.a", "front.tire.force"], "on an ISO 8608 class C road"),
        ("bump", 3.0, ["front.left.z", "rear.left.z", "body.a", "body.pitch"], "over a half-sine bump 80 mm high, 0.5 m long"),
    ] {
        let run = road_run(fmu_dir, &bicycle, road, duration, 0.0, &[], &outputs)?;
        let file = format!("road-{}.svg", road.replace(':', "-"));
        let title = format!("BicycleCar {caption} at 50 km/h");
        plot::time_histories(&figures.join(&file), &title, &plot::traces(&run.traces))?;
        list.push((file, format!("{title}: the Road and BicycleCar FMUs co-simulated by ridefmu simulate")));
    }
    let (settle, duration) = (30.0, 2400.0);
    let (f_min, f_max) = (SPEED * ride::ISO_8608_BAND.0, SPEED * ride::ISO_8608_BAND.1);
    // The interpolation between road samples moves a mean square by at most β = (π n Δs)² at
    // the band's top; the Wk filter's interpolation of body.a samples once more.
    let beta = (PI * ride::ISO_8608_BAND.1 * ROAD_SPACING).powi(2);
    let mut rows = Vec::new();
    for model in models::all() {
        let model = Arc::new(model);
        let parameters = model.defaults();
        let run = road_run(fmu_dir, &model, "iso8608:C", duration + settle, settle, &["iso8608.length=40000"], &[])?;
        let summary = run.summary_json();
        let tracks = Tracks::Isotropic { width: model.track_width(&parameters).unwrap_or(ridefmu_core::road::DEFAULT_TRACK_WIDTH) };
        let ride = ride::Ride::new(&model, &parameters, ride::ROAD_CLASSES[2].1, SPEED, tracks, (Some(f_min), Some(f_max)))?;
        for (o, output) in model.outputs.iter().enumerate() {
            let name = output.name.as_str();
            if !(name == "body.a" || name.ends_with("suspension.deflection") || name.ends_with("tire.force")) {
                continue;
            }
            for weighted in [false, true].into_iter().filter(|w| !w || name == "body.a") {
                let key = if weighted { "rms_wk" } else { "rms" };
                let time_rms = summary[name][key].as_f64().unwrap_or(f64::NAN);
                let frequency_rms = ride.rms(o, weighted).value().unwrap_or(f64::NAN);
                // Standard error of a mean square over T: sqrt(∫ G² df / T), one-sided G.
                let grid: Vec<f64> = (0..=20_000).map(|k| f_min + (f_max - f_min) * k as f64 / 20_000.0).collect();
                let squares: Vec<f64> = grid.iter().map(|&f| ride.psd(o, f, weighted).powi(2)).collect();
                let integral = squares.windows(2).map(|w| 0.5 * (w[0] + w[1])).sum::<f64>() * (grid[1] - grid[0]);
                let relative_se = 0.5 * (integral / duration).sqrt() / frequency_rms.powi(2);
                let bound = 0.5 * if weighted { 2.0 } else { 1.0 } * beta + 4.5 * relative_se;
                rows.push(vec![
                    model.name.clone(),
                    if weighted { format!("{name} (Wk)") } else { name.to_string() },
                    sci(time_rms, 4),
                    sci(frequency_rms, 4),
                    format!("{:+.2}%", 100.0 * (time_rms / frequency_rms - 1.0)),
                    format!("{:.2}%", 100.0 * relative_se),
                    format!("{:.2}%", 100.0 * bound),
                ]);
            }
        }
    }
    Ok(Section {
        title: "Time and frequency domain on the road".into(),
        text: format!(
            "Each car on the Road FMU's ISO 8608 class C road (isotropic-surface tracks a track width apart, 1.45 m for each shipped car, the bicycle car's \
             rear axle a wheelbase behind), co-simulated at 50 km/h in steps of one road sample ({ROAD_SPACING} m), so \
             that each coupled step is exact; {duration} s after {settle} s of settling. Beside it the frequency-domain \
             RMS of ridefmu ride for the same band, {f_min:.3} to {f_max:.2} Hz (the ISO band {} to {} cycles/m at \
             50 km/h), the same coherence and delay. The standard error of a run's RMS follows from the output's \
             spectrum, sqrt(∫G² df / T) / (2σ²) relative; the bound is 4.5 of them plus the linear interpolation's \
             effect (π n_max Δs)² / 2, twice that for Wk.",
            ride::ISO_8608_BAND.0,
            ride::ISO_8608_BAND.1
        ),
        tables: vec![Table {
            caption: "RMS on a class C road, 50 km/h: time domain against frequency domain".into(),
            header: ["model", "output", "time domain", "frequency domain", "difference", "standard error", "bound"]
                .map(String::from)
                .to_vec(),
            rows,
        }],
        figures: list,
    })
}
