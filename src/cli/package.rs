//! `ridefmu package` and `ridefmu model-descriptions`: FMUs and their model descriptions
//! written into folders, and a model file's FMU packaged for one run of another command.

use std::path::{Path, PathBuf};

use crate::args;
use crate::package::package;
use crate::platform::{self, Platform};
use crate::shipped::{self, Runtime};
use crate::ssp;
use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use ridefmu_core::assembly::{Mechanics, Modes};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::file;
use ridefmu_runtime::fmu::{Definition, Edition, structure};
use ridefmu_runtime::{fmi2, fmi3};

#[derive(Args)]
pub struct PackageArgs {
    /// Where the .fmu files are written.
    #[arg(long, default_value = "fmu")]
    out: PathBuf,
    /// A model file to package (repeatable).
    #[arg(long = "model", value_name = "FILE")]
    files: Vec<PathBuf>,
    /// Platforms to build binaries for (comma-separated; default all): linux64, win64,
    /// darwin64, aarch64-linux (FMI 3.0 editions only). A subset is for quick local builds: a
    /// shipped FMU carries them all.
    #[arg(long = "platform", value_name = "PLATFORM", value_delimiter = ',')]
    platforms: Vec<String>,
    /// Print nothing but errors.
    #[arg(long)]
    quiet: bool,
    /// Shipped units to package: QuarterCar1DOF, QuarterCar2DOF, BicycleCar, HalfCar, FullCar,
    /// Road (with Road, each car's system too).
    models: Vec<String>,
}

impl PackageArgs {
    pub fn run(self) -> Result<()> {
        package_units(&self.out, &self.files, &self.models, &self.platforms, self.quiet)
    }
}

#[derive(Args)]
pub struct ModelDescriptionsArgs {
    #[arg(long, default_value = "modelDescription")]
    out: PathBuf,
}

impl ModelDescriptionsArgs {
    pub fn run(self) -> Result<()> {
        write_model_descriptions(&self.out)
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
        let text = file::read(path)?;
        let loaded = file::parse(&path.display().to_string(), &text)?;
        units.push((Definition::from_resource(&path.display().to_string(), &text)?, loaded.notes));
    }
    Ok(units)
}

/// Builds the binaries of `platforms` (every platform when none is named), then packages the
/// units; prints how long each platform's build took and each FMU's size, unless `quiet`.
pub fn package_units(out: &Path, files: &[PathBuf], names: &[String], platforms: &[String], quiet: bool) -> Result<()> {
    let units = units(files, names)?;
    let libraries = build_libraries(&Platform::select(platforms)?, quiet)?;
    let say = |line: String| {
        if !quiet {
            println!("{line}");
        }
    };
    say(format!("{:<22} {:<32} {:>9}  natural frequencies (rad/s)", "unit", "file (FMI 2.0; FMI 3.0 in fmi3/)", "size"));
    let mut packaged = Vec::new();
    for (definition, notes) in units {
        probe_with_progress(&definition, quiet);
        let path = package_with(&definition, Edition::Fmi2, &libraries, out)?;
        package_with(&definition, Edition::Fmi3, &libraries, &out.join("fmi3"))?;
        packaged.push((definition.clone(), path.clone()));
        let size = std::fs::metadata(&path).map_err(|e| Error::io(&path, e))?.len();
        let omega = definition.model().map_or(String::new(), |model| {
            let modes = Modes::new(&Mechanics::assemble(model, &model.defaults()));
            modes.omega.iter().map(|w| format!("{w:.3}")).collect::<Vec<_>>().join(", ")
        });
        say(format!("{:<22} {:<32} {:>6} kB  {omega}", definition.name(), path.display(), size / 1024));
        for note in notes {
            say(format!("  note: {note}"));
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
                say(format!(
                    "{:<22} {:<32} {:>6} kB  {} {what}",
                    ssp::system_name(car.name(), controller.is_some()),
                    path.display(),
                    size / 1024,
                    car.name()
                ));
            }
        }
    }
    Ok(())
}

/// The FMU library for each platform: built (and the cross tools installed) where missing in a
/// source tree, else taken from the shipped FMUs (see [`shipped::runtime`]).
fn build_libraries(selected: &[Platform], quiet: bool) -> Result<Vec<platform::Library>> {
    let runtime = shipped::runtime()?;
    if runtime == Runtime::Build {
        platform::install_tools(selected)?;
    }
    let mut libraries = Vec::new();
    for &p in selected {
        // Progress on stderr: the commands that package for a run print their results on stdout.
        if !quiet {
            eprint!("{:<13} {:<42} ", p.folder(), p.targets().join(", "));
        }
        let start = std::time::Instant::now();
        let source = match &runtime {
            Runtime::Build => {
                libraries.push(platform::build(p)?);
                String::new()
            }
            Runtime::Shipped(folder) => {
                libraries.push(platform::shipped(p, folder)?);
                format!("  from the FMUs shipped in {}", folder.display())
            }
        };
        if !quiet {
            eprintln!("{:>6.1} s{source}", start.elapsed().as_secs_f64());
        }
    }
    Ok(libraries)
}

/// A model file's FMU packaged for one run of a command (linux64 only), in a temporary folder
/// that goes with it.
pub struct PackagedForRun {
    folder: PathBuf,
    pub fmu: PathBuf,
}

impl PackagedForRun {
    /// `None` for a shipped model: its FMU is the packaged one.
    pub fn new(chosen: &args::Chosen, command: &str) -> Result<Option<PackagedForRun>> {
        if chosen.file.is_none() {
            return Ok(None);
        }
        PackagedForRun::of(&chosen.definition, command).map(Some)
    }

    /// The FMI 2.0 edition of `definition`, for this platform, in a folder of its own for
    /// `command` (`name`: one per unit a command packages).
    pub fn of(definition: &Definition, command: &str) -> Result<PackagedForRun> {
        let folder = std::env::temp_dir().join(format!("ridefmu-{command}-{}-{}", definition.name(), std::process::id()));
        let libraries = build_libraries(&[Platform::Linux64], true)?;
        probe_with_progress(definition, false);
        let fmu = package_with(definition, Edition::Fmi2, &libraries, &folder)?;
        Ok(PackagedForRun { folder, fmu })
    }
}

impl Drop for PackagedForRun {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.folder);
    }
}

/// Finds a unit's dependencies ahead of its descriptions, with a progress bar on stderr once that has taken a second: it grows with
/// the model's size (indicatif draws nothing where stderr is not a terminal).
fn probe_with_progress(definition: &Definition, quiet: bool) {
    let bar = ProgressBar::with_draw_target(Some(structure::probes(definition)), ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} steps of probing {msg} for its model structure, {eta} left")
            .expect("a valid template"),
    );
    bar.set_message(definition.name().to_string());
    let start = std::time::Instant::now();
    let shown = std::cell::Cell::new(quiet);
    structure::probe(definition, &|| {
        bar.inc(1);
        if !shown.get() && start.elapsed().as_secs_f64() > 1.0 {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            shown.set(true);
        }
    });
    bar.finish_and_clear();
}

/// Packages one edition of a unit with the libraries built.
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
            [(out, fmi2::description::model_description(&definition)?), (&fmi3_out, fmi3::description::model_description(&definition)?)];
        for (folder, xml) in editions {
            let path = folder.join(format!("{}.xml", definition.name()));
            std::fs::write(&path, xml).map_err(|e| Error::io(&path, e))?;
            println!("{}", path.display());
        }
    }
    Ok(())
}
