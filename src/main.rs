//! `ridefmu`: builds the FMUs and reproduces and extends the thesis' analyses.

mod cli;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand};
use ridefmu::package::package;
use ridefmu::platform::{self, Platform};
use ridefmu::ssp;
use ridefmu_core::assembly::{Mechanics, Modes};
use ridefmu_core::control::Law;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::file;
use ridefmu_core::road::Tracks;
use ridefmu_runtime::fmu::Definition;
use ridefmu_runtime::fmu::Edition;
use ridefmu_runtime::{fmi2, fmi3};

use cli::{args, bench, compare, harmonic, modes, random, report, ride, simulate, sweep};
use ridefmu_core::analysis::sweep::Sampling;

#[derive(Parser)]
#[command(version, about = "Road-vehicle ride models as exact FMI 2.0 and FMI 3.0 FMUs, and the thesis' analyses")]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

/// Options every analysis takes.
#[derive(Args)]
struct Common {
    /// A model file to analyse instead of a shipped model.
    #[arg(long = "model", value_name = "FILE")]
    model_file: Option<PathBuf>,
    /// Set a parameter, with the FMU's name (repeatable): --set rayleigh.beta=0.05
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Print machine-readable JSON on stdout.
    #[arg(long)]
    json: bool,
}

/// The road of `ride` and `sweep`.
#[derive(Args)]
struct RoadArgs {
    /// ISO 8608 road class, A to H.
    #[arg(long)]
    road_class: String,
    /// Vehicle speed: 13.9 (m/s), 13.9m/s or 50km/h.
    #[arg(long)]
    speed: String,
    /// Drive the HalfCar's left and right wheels over the same profile (--tracks identical).
    #[arg(long, conflicts_with = "tracks")]
    coherent: bool,
    /// How the left and right tracks relate: independent, identical, or isotropic (two lines
    /// --track-width apart on an isotropic surface).
    #[arg(long, value_parser = ["independent", "identical", "isotropic"])]
    tracks: Option<String>,
    /// Distance between the tracks for --tracks isotropic, m.
    #[arg(long, default_value_t = 1.45)]
    track_width: f64,
    /// The idealized road: white road velocity from 0 Hz to infinity (closed forms), instead of
    /// ISO 8608's band of 0.011 to 2.83 cycles/m at the speed.
    #[arg(long)]
    white: bool,
    /// Start the road spectrum at this temporal frequency in Hz (default: 0.011 cycles/m at the
    /// speed; 0 with --white).
    #[arg(long, value_name = "HZ")]
    min_frequency: Option<f64>,
    /// End the road spectrum at this temporal frequency in Hz (default: 2.83 cycles/m at the
    /// speed; infinity with --white).
    #[arg(long, value_name = "HZ")]
    max_frequency: Option<f64>,
}

impl RoadArgs {
    fn road(self) -> Result<ride::Road> {
        for (name, f) in [("--min-frequency", self.min_frequency), ("--max-frequency", self.max_frequency)] {
            if let Some(f) = f {
                args::positive(name, f)?;
            }
        }
        let tracks = match (self.coherent, self.tracks.as_deref()) {
            (true, _) | (_, Some("identical")) => Tracks::Identical,
            (_, Some("isotropic")) => Tracks::Isotropic { width: args::positive("--track-width", self.track_width)? },
            _ => Tracks::Independent,
        };
        let road = ride::Road::new(self.road_class, args::speed(&self.speed)?, tracks, self.white, self.min_frequency, self.max_frequency);
        if let (Some(lo), Some(hi)) = (road.min_frequency, road.max_frequency)
            && lo >= hi
        {
            return Err(Error::Invalid(format!(
                "the road spectrum's band {} to {} Hz is empty: --min-frequency must be below --max-frequency",
                ride::short(lo),
                ride::short(hi)
            )));
        }
        Ok(road)
    }
}

#[derive(Subcommand)]
enum Command {
    /// Package FMUs into a folder: shipped models by name, and model files with --model
    /// (every shipped unit when nothing is named); the FMI 3.0 editions go into its fmi3/.
    #[command(after_help = "Example:\n  ridefmu package --model examples/models/ThreeAxleTruck.toml --out my-fmus")]
    Package {
        /// Where the .fmu files are written.
        #[arg(long, default_value = "fmu")]
        out: PathBuf,
        /// A model file to package (repeatable).
        #[arg(long = "model", value_name = "FILE")]
        files: Vec<PathBuf>,
        /// Platforms to build binaries for (comma-separated; default all): linux64, win64,
        /// darwin64. A subset is for quick local builds: a shipped FMU carries all three.
        #[arg(long = "platform", value_name = "PLATFORM", value_delimiter = ',')]
        platforms: Vec<String>,
        /// Shipped units to package: QuarterCar1DOF, QuarterCar2DOF, BicycleCar, HalfCar, FullCar,
        /// Road (with Road, each car's system too).
        models: Vec<String>,
    },
    /// Write every model's modelDescription.xml into a folder, the FMI 3.0 ones into its fmi3/
    /// (the committed copies live in modelDescription/, and a test fails when they are stale).
    #[command(after_help = "Example:\n  ridefmu model-descriptions --out modelDescription")]
    ModelDescriptions {
        #[arg(long, default_value = "modelDescription")]
        out: PathBuf,
    },
    /// Undamped natural frequencies, modal damping ratios and mass-normalized mode shapes.
    #[command(after_help = "Example:\n  ridefmu modes BicycleCar --set rear.suspension.stiffness=8000")]
    Modes {
        /// A shipped model's name or a model file.
        model: Option<String>,
        #[command(flatten)]
        common: Common,
    },
    /// Response to a sinusoidal road from rest, run through the packaged FMU, with the
    /// analytic steady state of every output.
    #[command(after_help = "Example:\n  ridefmu harmonic QuarterCar2DOF --wavelength 6 --speed 50km/h --plot run.svg")]
    Harmonic {
        /// A shipped model's name or a model file.
        model: Option<String>,
        /// Road wavelength L in m.
        #[arg(long)]
        wavelength: f64,
        /// Vehicle speed: 13.9 (m/s), 13.9m/s or 50km/h.
        #[arg(long)]
        speed: String,
        /// Road amplitude Y in m.
        #[arg(long, default_value_t = 0.01)]
        amplitude: f64,
        /// Simulated time in s.
        #[arg(long, default_value_t = 10.0)]
        duration: f64,
        /// Communication step in s.
        #[arg(long, default_value_t = 0.001)]
        step: f64,
        /// Delay each wheel by its distance behind the foremost one (BicycleCar, FullCar:
        /// (a1 + a2) / v).
        #[arg(long)]
        wheelbase_delay: bool,
        /// Drive the right track out of phase with the left (HalfCar, FullCar: roll).
        #[arg(long)]
        anti_phase: bool,
        /// Hold each input over its step, as a zero-order-hold master does, instead of passing
        /// the road's slope (first-order hold).
        #[arg(long)]
        hold: bool,
        /// Write the input and the body and wheel responses as an SVG figure.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// The FMU to run (default: fmu/<MODEL>.fmu for a shipped model; a model file is
        /// packaged into a temporary folder first).
        #[arg(long)]
        fmu: Option<PathBuf>,
        #[command(flatten)]
        common: Common,
    },
    /// Mean squares under white-noise wheel forces (thesis §3.3): modal-diagonal and exact.
    #[command(after_help = "Example:\n  ridefmu random HalfCar --set antiroll.stiffness=10000")]
    Random {
        /// A shipped model's name or a model file.
        model: Option<String>,
        /// Force level S0 (two-sided spectral density, N² s/rad) on every wheel.
        #[arg(long, default_value_t = 1.0)]
        s0: f64,
        #[command(flatten)]
        common: Common,
    },
    /// Ride comfort and road holding on an ISO 8608 road (its band of 0.011 to 2.83 cycles/m, or white with --white).
    #[command(after_help = "Example:\n  ridefmu ride FullCar --road-class C --speed 50km/h --seat 0.4,0.35")]
    Ride {
        /// A shipped model's name or a model file.
        model: Option<String>,
        #[command(flatten)]
        road: RoadArgs,
        /// The driver's position on the body, m ahead of and m left of the centre of gravity,
        /// where ISO 2631-1's comfort value is taken (as driver.a).
        #[arg(long, value_name = "X,Y", default_value = "0.4,0.35")]
        seat: String,
        /// Close every corner's actuator by an ideal linear law (gain --set
        /// controller.skyhook.damping=... or controller.groundhook.damping=...).
        #[arg(long, value_parser = ["skyhook", "groundhook"])]
        controller: Option<String>,
        #[command(flatten)]
        common: Common,
    },
    /// Ride metrics of many designs in parallel: a grid, a random or Latin-hypercube sample over
    /// --vary ranges, or a CSV of designs; CSV, Parquet and JSON per design, a carpet plot and
    /// the Pareto front of comfort, road holding and suspension travel.
    #[command(
        after_help = "Example:\n  ridefmu sweep QuarterCar2DOF --road-class C --speed 50km/h --vary suspension.damping=500..3000 --grid 20"
    )]
    Sweep {
        /// A shipped model's name or a model file.
        model: Option<String>,
        #[command(flatten)]
        road: RoadArgs,
        /// The driver's position on the body, m ahead of and m left of the centre of gravity.
        #[arg(long, value_name = "X,Y", default_value = "0.4,0.35")]
        seat: String,
        /// Vary a parameter over a range (repeatable): --vary suspension.stiffness=8000..20000
        #[arg(long, value_name = "NAME=LOW..HIGH")]
        vary: Vec<String>,
        /// N evenly spaced values of each varied parameter, every combination.
        #[arg(long, value_name = "N")]
        grid: Option<usize>,
        /// N designs drawn uniformly from the ranges.
        #[arg(long, value_name = "N")]
        random: Option<usize>,
        /// N designs of a Latin hypercube over the ranges.
        #[arg(long, value_name = "N")]
        lhs: Option<usize>,
        /// A CSV of designs: a header of parameter names, one row per design.
        #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["grid", "random", "lhs", "vary"])]
        designs: Option<PathBuf>,
        /// Seed of the random and Latin-hypercube samples.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Write every design's metrics to this CSV file.
        #[arg(long, value_name = "FILE.csv")]
        out: Option<PathBuf>,
        /// Write the CSV's columns to this Parquet file (typed: INT64, DOUBLE, BOOLEAN, UTF-8;
        /// null where the CSV cell is empty).
        #[arg(long, value_name = "FILE.parquet")]
        parquet: Option<PathBuf>,
        /// Write every design's metrics and the Pareto front to this JSON file.
        #[arg(long, value_name = "FILE.json")]
        json: Option<PathBuf>,
        /// Draw the carpet plot (comfort, road holding, suspension travel) as SVG.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// A model file to analyse instead of a shipped model.
        #[arg(long = "model", value_name = "FILE")]
        model_file: Option<PathBuf>,
        /// Set a parameter of every design (repeatable): --set rayleigh.beta=0
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
    },
    /// Drive a car over a road: the packaged Road and car FMUs co-simulated through their C
    /// API, with a CSV of every output, a figure and a ride summary (RMS, Wk-weighted RMS, peak
    /// and VDV of body.a, RMS deflections and tire loads, lift-offs).
    #[command(after_help = "Example:\n  ridefmu simulate HalfCar --road iso8608:D --speed 80km/h --duration 60 --plot run.svg")]
    Simulate {
        /// A shipped car model's name, or a model file.
        model: Option<String>,
        /// A model file to drive instead of a shipped model.
        #[arg(long = "model", value_name = "FILE")]
        model_file: Option<PathBuf>,
        /// iso8608:CLASS (A to H), harmonic, bump, flat or file:PATH (CSV or OpenCRG).
        #[arg(long, default_value = "iso8608:C")]
        road: String,
        /// Vehicle speed: 13.9 (m/s), 13.9m/s or 50km/h.
        #[arg(long, default_value = "50km/h")]
        speed: String,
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
        /// Set a car or road variable (repeatable): --set iso8608.seed=7 --set body.mass=300
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
        /// Write every road and car output at every step to this CSV file.
        #[arg(long, value_name = "FILE.csv")]
        out: Option<PathBuf>,
        /// Draw the --outputs over time as an SVG figure.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// Outputs to draw, road or car (comma-separated).
        #[arg(long, value_delimiter = ',', default_value = "front.left.z,body.z,body.a")]
        outputs: Vec<String>,
        /// Folder with the packaged FMUs.
        #[arg(long, default_value = "fmu")]
        fmu_dir: PathBuf,
        /// Print machine-readable JSON on stdout.
        #[arg(long)]
        json: bool,
        /// Close every corner by a SuspensionController FMU with this law (its coefficients by
        /// --set controller.skyhook.damping=..., controller.damper.max=...).
        #[arg(long, value_parser = ["off", "skyhook", "semi-skyhook", "groundhook", "add"])]
        controller: Option<String>,
    },
    /// Passive against every control law on one ISO 8608 road: RMS and Wk body acceleration,
    /// suspension travel and dynamic tire load (ideal laws exact, semi-active ones
    /// co-simulated), and a carpet plot over the skyhook gain and the passive damping.
    #[command(after_help = "Example:\n  ridefmu compare QuarterCar2DOF --road-class C --speed 50km/h --plot compare.svg")]
    Compare {
        /// A shipped car model's name.
        model: String,
        /// ISO 8608 road class, A to H.
        #[arg(long, default_value = "C")]
        road_class: String,
        /// Vehicle speed: 13.9 (m/s), 13.9m/s or 50km/h.
        #[arg(long, default_value = "50km/h")]
        speed: String,
        /// Co-simulated time of each semi-active run in s (after 10 s to settle).
        #[arg(long, default_value_t = 300.0)]
        duration: f64,
        /// Draw the carpet (Wk body acceleration against tire load) as an SVG figure.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<PathBuf>,
        /// Folder with the packaged FMUs.
        #[arg(long, default_value = "fmu")]
        fmu_dir: PathBuf,
        /// Set a car parameter or a controller one as controller.NAME (repeatable).
        #[arg(long = "set", value_name = "NAME=VALUE")]
        set: Vec<String>,
        /// Print machine-readable JSON on stdout.
        #[arg(long)]
        json: bool,
    },
    /// Reproduce the thesis' chapter 3 as one page (index.html and report.md) with figures.
    #[command(after_help = "Example:\n  ridefmu report --out report   # then open report/index.html")]
    Report {
        #[arg(long, default_value = "report")]
        out: PathBuf,
        /// Folder with the packaged FMUs that produce the harmonic figures.
        #[arg(long, default_value = "fmu")]
        fmu_dir: PathBuf,
    },
    /// Benchmark the co-simulation step through the C ABI against a fixed-size kernel, the price of
    /// accuracy against RK4 and Euler, retuning, and fmpy runs; writes JSON as well.
    #[command(after_help = "Example:\n  ridefmu bench --out bench.json")]
    Bench {
        #[arg(long, default_value = "fmu")]
        fmu_dir: PathBuf,
        #[arg(long, default_value = "bench.json")]
        out: PathBuf,
        /// Python with fmpy, for the fmpy timings.
        #[arg(long, default_value = ".venv/bin/python")]
        python: PathBuf,
        /// Few, short repetitions: checks that the benchmark runs, measures nothing reliable.
        #[arg(long)]
        quick: bool,
        /// Runs of the cycle benchmark (medians and spreads are over these).
        #[arg(long, default_value_t = 21)]
        repetitions: usize,
        /// A model file whose FMU (packaged into --fmu-dir) is timed too; repeatable.
        #[arg(long = "model")]
        models: Vec<PathBuf>,
        /// Only the cycle benchmark (section 1).
        #[arg(long)]
        cycle_only: bool,
    },
}

fn main() -> ExitCode {
    let result = match Cli::parse().command {
        None => package_units(Path::new("fmu"), &[], &[], &[]),
        Some(command) => run(command),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("ridefmu: {message}");
            ExitCode::FAILURE
        }
    }
}

fn run(command: Command) -> Result<()> {
    match command {
        Command::Package { out, files, platforms, models } => package_units(&out, &files, &models, &platforms),
        Command::ModelDescriptions { out } => write_model_descriptions(&out),
        Command::Modes { model, common } => {
            let chosen = args::model(model.as_deref(), common.model_file.as_deref())?;
            let parameters = args::parameters(&chosen.model, &args::assignments(&chosen.model, &common.set)?, false)?;
            modes::run(&chosen.model, &parameters, common.json)
        }
        Command::Harmonic { model, wavelength, speed, amplitude, duration, step, wheelbase_delay, anti_phase, hold, plot, fmu, common } => {
            let chosen = args::model(model.as_deref(), common.model_file.as_deref())?;
            let model = &chosen.model;
            let assignments = args::assignments(model, &common.set)?;
            let excitation = harmonic::Excitation {
                wavelength: args::positive("--wavelength", wavelength)?,
                speed: args::speed(&speed)?,
                amplitude: args::positive("--amplitude", amplitude)?,
                duration: args::positive("--duration", duration)?,
                step: args::positive("--step", step)?,
                wheelbase_delay,
                anti_phase,
                hold,
            };
            let packaged = if fmu.is_none() { PackagedForRun::new(&chosen, "harmonic")? } else { None };
            let fmu = match (fmu, &packaged) {
                (Some(path), _) => path,
                (None, Some(packaged)) => packaged.fmu.clone(),
                (None, None) => Path::new("fmu").join(format!("{}.fmu", model.name)),
            };
            if !fmu.is_file() {
                return Err(Error::Invalid(format!("{} is missing: build the FMUs with `cargo run --release`", fmu.display())));
            }
            let response = harmonic::simulate(model, &fmu, &assignments, &excitation)?;
            if let Some(path) = plot {
                let title = format!(
                    "{}: L = {} m, v = {:.1} km/h, Y = {} m",
                    model.name,
                    excitation.wavelength,
                    excitation.speed * 3.6,
                    excitation.amplitude
                );
                report::write_atomically(&path, |partial| harmonic::plot(partial, &title, &response))?;
            }
            if common.json {
                println!("{}", serde_json::to_string(&harmonic::to_json(model, &excitation, &response)).expect("JSON"));
            } else {
                harmonic::print(model, &excitation, &response);
            }
            Ok(())
        }
        Command::Random { model, s0, common } => {
            let chosen = args::model(model.as_deref(), common.model_file.as_deref())?;
            let parameters = args::parameters(&chosen.model, &args::assignments(&chosen.model, &common.set)?, false)?;
            random::run(&chosen.model, &parameters, args::positive("--s0", s0)?, common.json)
        }
        Command::Ride { model, road, seat, controller, common } => {
            let chosen = args::model(model.as_deref(), common.model_file.as_deref())?;
            let car = match &controller {
                Some(name) => std::sync::Arc::new(ridefmu_core::control::closed_loop(&chosen.model, Law::from_name(name)?)?),
                None => chosen.model.clone(),
            };
            let parameters = args::parameters(&car, &args::assignments(&car, &common.set)?, false)?;
            let road = road.road()?;
            let (x, y) = args::point("--seat", &seat)?;
            let model = ridefmu_core::analysis::ride::with_driver(&car, x, y)?;
            ride::run(&model, &parameters, &road, common.json)
        }
        Command::Sweep { model, road, seat, grid, random, lhs, designs, seed, vary, out, parquet, json, plot, model_file, set } => {
            let chosen = args::model(model.as_deref(), model_file.as_deref())?;
            let parameters = args::parameters(&chosen.model, &args::assignments(&chosen.model, &set)?, false)?;
            let road = road.road()?;
            let (x, y) = args::point("--seat", &seat)?;
            let model = ridefmu_core::analysis::ride::with_driver(&chosen.model, x, y)?;
            let sampling = match (grid, random, lhs) {
                (Some(n), None, None) => Some(Sampling::Grid(n)),
                (None, Some(n), None) => Some(Sampling::Random(n)),
                (None, None, Some(n)) => Some(Sampling::LatinHypercube(n)),
                (None, None, None) => None,
                _ => return Err(Error::Invalid("give one of --grid, --random and --lhs".into())),
            };
            sweep::run(&model, &parameters, &road, &sweep::Options { vary, sampling, designs, seed, out, parquet, json, plot })
        }
        Command::Simulate {
            model,
            model_file,
            road,
            speed,
            duration,
            step,
            settle,
            set,
            out,
            plot,
            outputs,
            fmu_dir,
            json,
            controller,
        } => {
            let chosen = args::model(model.as_deref(), model_file.as_deref())?;
            let controller = controller.as_deref().map(Law::from_name).transpose()?;
            let packaged = PackagedForRun::new(&chosen, "simulate")?;
            let car_fmu = packaged.as_ref().map(|p| p.fmu.clone());
            let options = simulate::Options {
                road,
                speed: args::speed(&speed)?,
                duration,
                step,
                settle,
                sets: set,
                out,
                plot,
                outputs,
                fmu_dir,
                car_fmu,
                json,
                controller,
            };
            simulate::run(&chosen.model, &options)
        }
        Command::Compare { model, road_class, speed, duration, plot, fmu_dir, set, json } => {
            let chosen = args::model(Some(&model), None)?;
            let options = compare::Options {
                road_class,
                speed: args::speed(&speed)?,
                duration: args::positive("--duration", duration)?,
                sets: set,
                fmu_dir,
                plot,
                json,
            };
            compare::run(&chosen.model, &options)
        }
        Command::Report { out, fmu_dir } => report::build(&out, &fmu_dir),
        Command::Bench { fmu_dir, out, python, quick, repetitions, models, cycle_only } => {
            bench::run(&bench::Options { fmu_dir, out, python, quick, repetitions, models, cycle_only })
        }
    }
}

/// The units to package: shipped ones by name and model files; every shipped unit when none
/// is named.
fn units(files: &[PathBuf], names: &[String]) -> Result<Vec<(Definition, Vec<String>)>> {
    if files.is_empty() && names.is_empty() {
        return Ok(Definition::shipped().into_iter().map(|d| (d, Vec::new())).collect());
    }
    let mut units = Vec::new();
    for name in names {
        let definition = match Definition::find(name) {
            Some(definition) => definition,
            None => args::model(Some(name), None)?.definition,
        };
        units.push((definition, Vec::new()));
    }
    for path in files {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        let loaded = file::parse(&path.display().to_string(), &text)?;
        units.push((Definition::from_resource(&path.display().to_string(), &text)?, loaded.notes));
    }
    Ok(units)
}

/// Builds the binaries of `platforms` (every platform when none is named), then packages the
/// units; prints how long each platform's build took and each FMU's size.
fn package_units(out: &Path, files: &[PathBuf], names: &[String], platforms: &[String]) -> Result<()> {
    let units = units(files, names)?;
    let libraries = build_libraries(&Platform::select(platforms)?)?;
    println!("{:<22} {:<32} {:>9}  natural frequencies (rad/s)", "unit", "file (FMI 2.0; FMI 3.0 in fmi3/)", "size");
    let mut packaged = Vec::new();
    for (definition, notes) in units {
        let path = package_with(&definition, Edition::Fmi2, &libraries, out)?;
        package_with(&definition, Edition::Fmi3, &libraries, &out.join("fmi3"))?;
        packaged.push((definition.clone(), path.clone()));
        let size = std::fs::metadata(&path).map_err(|e| Error::io(&path, e))?.len();
        let omega = definition.model().map_or(String::new(), |model| {
            let modes = Modes::new(&Mechanics::assemble(model, &model.defaults()));
            modes.omega.iter().map(|w| format!("{w:.3}")).collect::<Vec<_>>().join(", ")
        });
        println!("{:<22} {:<32} {:>6} kB  {omega}", definition.name(), path.display(), size / 1024);
        for note in notes {
            println!("  note: {note}");
        }
    }
    // Every car packaged with the road also gets its system, and with the controller too its
    // closed loop.
    let find = |name: &str| packaged.iter().find(|(d, _)| d.name() == name && d.model().is_none()).map(|(d, _)| d);
    let fmus: Vec<(&Definition, &Path)> = packaged.iter().map(|(d, p)| (d, p.as_path())).collect();
    if let Some(road) = find("Road") {
        for car in packaged.iter().map(|(d, _)| d).filter(|d| d.model().is_some()) {
            for controller in [None].into_iter().chain(find("SuspensionController").map(Some)) {
                let path = ssp::write(car, road, controller, &fmus, &out.join("systems"))?;
                let size = std::fs::metadata(&path).map_err(|e| Error::io(&path, e))?.len();
                let what = if controller.is_some() { "closed by a skyhook controller per corner" } else { "on the road" };
                println!(
                    "{:<22} {:<32} {:>6} kB  {} {what}",
                    ssp::system_name(car.name(), controller.is_some()),
                    path.display(),
                    size / 1024,
                    car.name()
                );
            }
        }
    }
    Ok(())
}

/// The FMU library for each platform, built (and the cross tools installed) where missing.
fn build_libraries(selected: &[Platform]) -> Result<Vec<platform::Library>> {
    platform::install_tools(selected)?;
    let mut libraries = Vec::new();
    for &p in selected {
        // Progress on stderr: the commands that package for a run print their results on stdout.
        eprint!("{:<9} {:<42} ", p.folder(), p.targets().join(", "));
        let start = std::time::Instant::now();
        libraries.push(platform::build(p)?);
        eprintln!("{:>6.1} s", start.elapsed().as_secs_f64());
    }
    Ok(libraries)
}

/// Packages one edition of a unit with the libraries built.
/// A model file's FMU packaged for one run of a command (linux64 only), in a temporary folder
/// that goes with it.
struct PackagedForRun {
    folder: PathBuf,
    fmu: PathBuf,
}

impl PackagedForRun {
    /// `None` for a shipped model: its FMU is the packaged one.
    fn new(chosen: &args::Chosen, command: &str) -> Result<Option<PackagedForRun>> {
        if chosen.file.is_none() {
            return Ok(None);
        }
        let folder = std::env::temp_dir().join(format!("ridefmu-{command}-{}", std::process::id()));
        let fmu = package_with(&chosen.definition, Edition::Fmi2, &build_libraries(&[Platform::Linux64])?, &folder)?;
        Ok(Some(PackagedForRun { folder, fmu }))
    }
}

impl Drop for PackagedForRun {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.folder);
    }
}

fn package_with(definition: &Definition, edition: Edition, libraries: &[platform::Library], out: &Path) -> Result<PathBuf> {
    let mut binaries = Vec::new();
    for library in libraries {
        binaries.extend(library.binaries(definition.name(), edition)?);
    }
    package(definition, edition, binaries, out)
}

fn write_model_descriptions(out: &Path) -> Result<()> {
    let fmi3_out = out.join("fmi3");
    std::fs::create_dir_all(&fmi3_out).map_err(|e| Error::io(&fmi3_out, e))?;
    for definition in Definition::shipped() {
        let editions =
            [(out, fmi2::description::model_description(&definition)), (&fmi3_out, fmi3::description::model_description(&definition))];
        for (folder, xml) in editions {
            let path = folder.join(format!("{}.xml", definition.name()));
            std::fs::write(&path, xml).map_err(|e| Error::io(&path, e))?;
            println!("{}", path.display());
        }
    }
    Ok(())
}
