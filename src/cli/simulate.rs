//! `ridefmu simulate`: a car on a road through the co-simulation master ([`crate::master`]),
//! with a CSV of every output written as it comes, a figure and a ride summary. Ctrl-C stops
//! after the current step with everything so far written and summarized.

use std::io::Write;
use std::path::PathBuf;

use crate::master;
use crate::output::{sci, write_atomically};
use crate::shipped;
use clap::Args;
use ridefmu_core::control::Law;
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use serde_json::json;

use super::package::PackagedForRun;
use super::plot;
use super::shared::{ModelArgs, SpeedArg};

#[derive(Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// iso8608:CLASS (A to H), harmonic, bump, flat or file:PATH (CSV or OpenCRG).
    #[arg(long, default_value = "iso8608:C")]
    road: String,
    #[command(flatten)]
    speed: SpeedArg,
    /// Simulated time in s.
    #[arg(long, default_value_t = 10.0)]
    duration: f64,
    /// Communication step in s (default: on a random road the time to cross one road
    /// sample, which makes each coupled step exact; else 1 ms).
    #[arg(long)]
    step: Option<f64>,
    /// Leave the first seconds out of the summary (the start from rest).
    #[arg(long, default_value_t = 0.0)]
    settle: f64,
    /// Set a car or road variable (repeatable): --set seed=7 --set body.mass=300
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Write the road and car outputs (every one, or the --outputs) at every step (or every
    /// --every steps) to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Write a CSV row every N steps only.
    #[arg(long, value_name = "N", default_value_t = 1)]
    every: usize,
    /// Draw the --outputs over time as an SVG figure.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Outputs, road or car (comma-separated), for the CSV's columns and the figure (default:
    /// every output in the CSV; front.left.z, body.z and body.a in the figure).
    #[arg(long, value_delimiter = ',')]
    outputs: Option<Vec<String>>,
    /// Folder with the packaged FMUs (default: ./fmu, else the FMUs shipped with ridefmu).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
    /// Print machine-readable JSON on stdout.
    #[arg(long)]
    json: bool,
    /// Close every corner by a SuspensionController FMU with this law (its coefficients by
    /// --set controller.skyhook.damping=..., controller.damper.max=...).
    #[arg(long, value_parser = ["off", "skyhook", "semi-skyhook", "groundhook", "add"])]
    controller: Option<String>,
}

impl SimulateArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.on_road("simulate")?;
        let controller = self.controller.as_deref().map(Law::from_name).transpose()?;
        let packaged = PackagedForRun::new(&chosen, "simulate")?;
        let options = master::Options {
            road: self.road,
            speed: self.speed.value()?,
            duration: self.duration,
            step: self.step,
            settle: self.settle,
            sets: self.set,
            outputs: self.outputs,
            every: self.every,
            fmu_dir: shipped::fmu_folder(self.fmu_dir.as_deref())?,
            car_fmu: packaged.as_ref().map(|p| p.fmu.clone()),
            controller,
            csv: self.out,
        };
        let run = master::run(&chosen.model, &options)?;
        for warning in &run.warnings {
            eprintln!("warning: {warning}");
        }
        if let Some(path) = &self.plot {
            let title = format!("{} on {} at {:.1} km/h", chosen.model.name, options.road, options.speed * 3.6);
            write_atomically(path, |partial| Ok(plot::time_histories(partial, &title, &plot::traces(&run.traces))?))?;
        }
        if self.json {
            print_json(&chosen.model, &options, &run);
        } else {
            print_table(&chosen.model, &options, &run);
        }
        let _ = std::io::stdout().flush();
        Ok(())
    }
}

fn print_json(model: &Model, options: &master::Options, run: &master::Run) {
    let out = json!({
        "model": model.name,
        "road": options.road,
        "road_unit": run.road.to_json(),
        "speed": options.speed,
        "step": run.step,
        "steps": run.steps,
        "warnings": run.warnings,
        "duration": run.steps as f64 * run.step,
        "settle": options.settle,
        "controller": options.controller.map(|l| l.short_name()),
        "stopped": run.stopped,
        "summary": run.summary_json(),
    });
    crate::output::print_json(&out);
}

fn print_table(model: &Model, options: &master::Options, run: &master::Run) {
    let (h, done) = (run.step, run.steps);
    println!(
        "{} on {} at {:.2} m/s ({:.1} km/h): {:.3} s in {done} steps of {} s{}",
        model.name,
        options.road,
        options.speed,
        options.speed * 3.6,
        done as f64 * h,
        sci(h, 4),
        if run.stopped { ", stopped by Ctrl-C" } else { "" }
    );
    println!("{}", run.road.describe());
    if let Some(law) = options.controller {
        println!("every corner closed by a SuspensionController running the {} law", law.name());
    }
    if options.settle > 0.0 {
        println!("statistics from t = {} s on", options.settle);
    }
    print!("{}", run.summary.table());
}
