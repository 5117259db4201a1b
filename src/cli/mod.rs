//! The command-line tools on top of the library: each command's arguments and run in its
//! module, the argument groups several take in [`shared`].

pub mod bench;
pub mod compare;
pub mod describe;
pub mod frf;
pub mod harmonic;
pub mod modes;
pub mod optimize;
pub mod package;
pub mod plot;
pub mod random;
pub mod report;
pub mod ride;
pub mod shared;
pub mod simulate;
pub mod sweep;
pub mod table;

use std::ffi::OsString;

use clap::{CommandFactory, Parser, Subcommand};
use ridefmu_core::error::Result;

#[derive(Parser)]
#[command(version, about = "Road-vehicle ride models as exact FMI 2.0 and FMI 3.0 FMUs, and the thesis' analyses")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand)]
pub enum Command {
    /// Package FMUs into a folder: shipped models by name, and model files with --model
    /// (every shipped unit when nothing is named); the FMI 3.0 editions go into its fmi3/.
    #[command(after_help = "Example:\n  ridefmu package --model examples/models/ThreeAxleTruck.toml --out my-fmus")]
    Package(package::PackageArgs),
    /// Write every model's modelDescription.xml into a folder, the FMI 3.0 ones into its fmi3/
    /// (the committed copies live in modelDescription/, and a test fails when they are stale).
    #[command(after_help = "Example:\n  ridefmu model-descriptions --out modelDescription")]
    ModelDescriptions(package::ModelDescriptionsArgs),
    /// A model's parameters (at the values --set gives), states, inputs and outputs with their
    /// units, and its state space A, B, C, D (with --json).
    #[command(after_help = "Example:\n  ridefmu describe QuarterCar2DOF --set suspension.damping=1500 --json")]
    Describe(describe::DescribeArgs),
    /// Undamped natural frequencies, modal damping ratios and mass-normalized mode shapes.
    #[command(after_help = "Example:\n  ridefmu modes BicycleCar --set rear.suspension.stiffness=8000")]
    Modes(modes::ModesArgs),
    /// Response to a sinusoidal road from rest, run through the packaged FMU, with the
    /// analytic steady state of every output.
    #[command(after_help = "Example:\n  ridefmu harmonic QuarterCar2DOF --wavelength 6 --speed 50km/h --plot run.svg")]
    Harmonic(harmonic::HarmonicArgs),
    /// Frequency response G(iω) between named inputs and outputs (a road's name for its
    /// profile): magnitude and phase over a logarithmic grid, as a table, CSV, JSON or SVG.
    #[command(
        after_help = "Example:\n  ridefmu frf QuarterCar2DOF --outputs body.a,tire.force --from 0.5 --to 25 --out frf.csv --plot frf.svg"
    )]
    Frf(frf::FrfArgs),
    /// Mean squares under white-noise wheel forces (thesis §3.3): modal-diagonal and exact.
    #[command(after_help = "Example:\n  ridefmu random HalfCar --set antiroll.stiffness=10000")]
    Random(random::RandomArgs),
    /// Ride comfort and road holding on an ISO 8608 road (its band of 0.011 to 2.83 cycles/m, or white with --white).
    #[command(after_help = "Example:\n  ridefmu ride FullCar --road-class C --speed 50km/h --seat 0.4,0.35")]
    Ride(ride::RideArgs),
    /// Ride metrics of many designs in parallel: a grid, a random or Latin-hypercube sample over
    /// --vary ranges, or a CSV of designs; CSV, Parquet and JSON per design, a carpet plot and
    /// the Pareto front of comfort, road holding and suspension travel.
    #[command(
        after_help = "Example:\n  ridefmu sweep QuarterCar2DOF --road-class C --speed 50km/h --vary suspension.damping=500..3000 --grid 20"
    )]
    Sweep(sweep::SweepArgs),
    /// The design that minimizes one ride criterion (comfort, road holding, travel, or any
    /// metric) with others held under limits, over ranges of parameters: a Latin-hypercube start
    /// refined by COBYLA.
    #[command(
        after_help = "Example:\n  ridefmu optimize QuarterCar2DOF --road-class C --speed 80km/h --minimize comfort --subject-to holding<=1500 --vary suspension.damping=300..6000 --vary suspension.stiffness=8000..40000"
    )]
    Optimize(optimize::OptimizeArgs),
    /// Drive a car over a road: the packaged Road and car FMUs co-simulated through their C
    /// API, with a CSV of every output, a figure and a ride summary (RMS, Wk-weighted RMS, peak
    /// and VDV of body.a, RMS deflections and tire loads, lift-offs).
    #[command(after_help = "Example:\n  ridefmu simulate HalfCar --road iso8608:D --speed 80km/h --duration 60 --plot run.svg")]
    #[command(mut_arg("speed", |a| a.default_value("50km/h").required(false)))]
    Simulate(simulate::SimulateArgs),
    /// Passive against every control law on one ISO 8608 road: RMS and Wk body acceleration,
    /// suspension travel and dynamic tire load (ideal laws exact, semi-active ones
    /// co-simulated), and a carpet plot over the skyhook gain and the passive damping.
    #[command(after_help = "Example:\n  ridefmu compare QuarterCar2DOF --road-class C --speed 50km/h --plot compare.svg")]
    #[command(mut_arg("speed", |a| a.default_value("50km/h").required(false)))]
    Compare(compare::CompareArgs),
    /// Reproduce the thesis' chapter 3 as one page (index.html and report.md) with figures.
    #[command(after_help = "Example:\n  ridefmu report --out report   # then open report/index.html")]
    Report(report::ReportArgs),
    /// Benchmark the co-simulation step through the C ABI against a fixed-size kernel, the price of
    /// accuracy against RK4 and Euler, retuning, and fmpy runs; writes JSON as well.
    #[command(after_help = "Example:\n  ridefmu bench --out bench.json")]
    Bench(bench::BenchArgs),
}

impl Command {
    pub fn run(self) -> Result<()> {
        match self {
            Command::Package(a) => a.run(),
            Command::ModelDescriptions(a) => a.run(),
            Command::Describe(a) => a.run(),
            Command::Modes(a) => a.run(),
            Command::Harmonic(a) => a.run(),
            Command::Frf(a) => a.run(),
            Command::Random(a) => a.run(),
            Command::Ride(a) => a.run(),
            Command::Sweep(a) => a.run(),
            Command::Optimize(a) => a.run(),
            Command::Simulate(a) => a.run(),
            Command::Compare(a) => a.run(),
            Command::Report(a) => a.run(),
            Command::Bench(a) => a.run(),
        }
    }
}

/// Runs the command line `args` (the program's name first) and returns the exit code: 0, 1 with
/// the error on stderr, clap's code for arguments it refuses, and 2 with the help where no
/// command is named (so a script that expected FMUs fails; bare `ridefmu` builds them only in
/// its own checkout).
pub fn command_line(args: Vec<OsString>) -> u8 {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return u8::try_from(e.exit_code()).unwrap_or(2);
        }
    };
    let Some(command) = cli.command else {
        eprint!("{}", Cli::command().render_help());
        eprintln!("\nridefmu: name a command; `ridefmu package` builds every FMU into ./fmu");
        return 2;
    };
    match command.run() {
        Ok(()) => 0,
        Err(message) => {
            eprintln!("ridefmu: {message}");
            1
        }
    }
}

/// glibc hands each freed block of more than 128 KiB back to the kernel and faults the next one
/// in page by page, which took a third of packaging a large model: probing its structure forms
/// its matrices, megabytes each, once per parameter, as a sweep does per design. The tool keeps
/// such blocks in its heap instead.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: tuning the allocator, before the command's threads exist.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        libc::mallopt(libc::M_TRIM_THRESHOLD, 256 << 20);
    }
}

/// Rust ignores SIGPIPE, so printing into a closed pipe (`ridefmu ride … | head`) fails, and
/// `println!` panics on it; a command-line tool ends quietly there, as with the default action.
pub fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default, before the command's threads exist.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
