//! `ridefmu`: builds the FMUs and runs the thesis' analyses from the command line.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use ridefmu::model_description::model_description;
use ridefmu::package::{library_beside_executable, package};
use ridefmu::simulator::Simulator;
use ridefmu::spec::Spec;

#[derive(Parser)]
#[command(version, about = "Road-vehicle ride models as exact FMI 2.0 Co-Simulation FMUs")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Package FMUs (every model when none is named) into a folder.
    Package {
        /// Where the .fmu files are written.
        #[arg(long, default_value = "fmu")]
        out: PathBuf,
        /// Models to package: QuarterCar1DOF, QuarterCar2DOF, BicycleCar, HalfCar.
        models: Vec<String>,
    },
    /// Write every model's modelDescription.xml into a folder (the committed copies live in
    /// modelDescription/, and a test fails when they are stale).
    ModelDescriptions {
        #[arg(long, default_value = "modelDescription")]
        out: PathBuf,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => package_models(&PathBuf::from("fmu"), &[]),
        Some(Command::Package { out, models }) => package_models(&out, &models),
        Some(Command::ModelDescriptions { out }) => write_model_descriptions(&out),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("ridefmu: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Looks up models by name; every model when `names` is empty.
fn models(names: &[String]) -> Result<Vec<&'static Spec>, String> {
    if names.is_empty() {
        return Ok(Spec::all().iter().collect());
    }
    names
        .iter()
        .map(|n| {
            Spec::find(n).ok_or_else(|| {
                let known: Vec<&str> = Spec::all().iter().map(|s| s.def.name).collect();
                format!("unknown model {n:?} (known: {})", known.join(", "))
            })
        })
        .collect()
}

fn package_models(out: &PathBuf, names: &[String]) -> Result<(), String> {
    let specs = models(names)?;
    let library = library_beside_executable()?;
    println!("{:<16} {:<28} {:>9}  natural frequencies (rad/s)", "model", "file", "size");
    for spec in specs {
        let path = package(spec, &library, out)?;
        let size = std::fs::metadata(&path).map_err(|e| format!("{}: {e}", path.display()))?.len();
        let mut sim = Simulator::new(spec);
        let omega: Vec<String> = sim.modes().omega.iter().map(|w| format!("{w:.3}")).collect();
        println!("{:<16} {:<28} {:>6} kB  {}", spec.def.name, path.display(), size / 1024, omega.join(", "));
    }
    Ok(())
}

fn write_model_descriptions(out: &PathBuf) -> Result<(), String> {
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    for spec in Spec::all() {
        let path = out.join(format!("{}.xml", spec.def.name));
        std::fs::write(&path, model_description(spec)).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        println!("{}", path.display());
    }
    Ok(())
}
