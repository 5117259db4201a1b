//! What an installed tool carries: the packaged FMUs and SSP systems of the shipped units (the
//! Python package holds them; a copied `ridefmu` binary finds them in the `fmu` folder beside
//! it). Their binaries are the generic runtime library, the same for every unit, so they are
//! also what `package` puts into a new FMU where no source tree can build one: packaging then
//! only writes archives, with no cargo, compiler or cross linker.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use ridefmu_core::error::{Error, Result};

/// The environment variable that names the folder of shipped FMUs, and makes `package` take its
/// binaries even in a source tree.
pub const FOLDER_VARIABLE: &str = "RIDEFMU_FMUS";

static FOLDER: OnceLock<PathBuf> = OnceLock::new();

/// Sets the folder of the shipped FMUs for this process (the Python package names its own).
pub fn set_folder(folder: PathBuf) {
    let _ = FOLDER.set(folder);
}

/// Where the runtime library of new FMUs comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Runtime {
    /// Built by cargo from the source tree this executable was built from.
    Build,
    /// Taken from the shipped FMUs in this folder.
    Shipped(PathBuf),
}

/// The folder of shipped FMUs: as set for the process, else named by [`FOLDER_VARIABLE`], else
/// `fmu` beside the executable; `None` where there is none.
pub fn folder() -> Option<PathBuf> {
    if let Some(folder) = FOLDER.get() {
        return Some(folder.clone());
    }
    if let Some(folder) = std::env::var_os(FOLDER_VARIABLE) {
        return Some(PathBuf::from(folder));
    }
    let exe = std::env::current_exe().ok()?;
    let beside = exe.parent()?.join("fmu");
    beside.join("fmi3").is_dir().then_some(beside)
}

/// Where `package` takes the runtime library from: the shipped FMUs where a folder of them is
/// named (for the process or by [`FOLDER_VARIABLE`]), else a build where this executable runs
/// from a cargo target folder of a source tree that is still there, else the FMUs beside it.
pub fn runtime() -> Result<Runtime> {
    let named = FOLDER.get().cloned().or_else(|| std::env::var_os(FOLDER_VARIABLE).map(PathBuf::from));
    if let Some(folder) = named {
        return Ok(Runtime::Shipped(folder));
    }
    if built_in_source_tree() {
        return Ok(Runtime::Build);
    }
    folder().map(Runtime::Shipped).ok_or_else(|| {
        let exe = std::env::current_exe().map_or_else(|_| "the executable".to_string(), |p| p.display().to_string());
        Error::Invalid(format!(
            "no runtime library to package with: {exe} has no `fmu` folder of shipped FMUs beside it (copy the checkout's fmu/ \
             there, set {FOLDER_VARIABLE} to such a folder, or install with `pip install .`)"
        ))
    })
}

/// Whether the running executable is in a cargo target folder (`<target>/<profile>/`, with the
/// `.rustc_info.json` cargo keeps there) and the source tree it was built from is still there.
fn built_in_source_tree() -> bool {
    let source = Path::new(env!("CARGO_MANIFEST_DIR"));
    let in_target = std::env::current_exe()
        .ok()
        .and_then(|exe| exe.parent()?.parent().map(|target| target.join(".rustc_info.json").is_file()))
        .unwrap_or(false);
    in_target && source.join("Cargo.toml").is_file() && source.join("crates/runtime").is_dir()
}

/// The folder of packaged FMUs a command runs: the one named, else `./fmu` where it exists,
/// else the shipped ones, which it says on stderr.
pub fn fmu_folder(named: Option<&Path>) -> Result<PathBuf> {
    if let Some(folder) = named {
        return Ok(folder.to_path_buf());
    }
    let here = PathBuf::from("fmu");
    if here.is_dir() {
        return Ok(here);
    }
    match folder() {
        Some(shipped) => {
            eprintln!("ridefmu: no fmu/ folder here: using the FMUs shipped with ridefmu in {}", shipped.display());
            Ok(shipped)
        }
        None => Err(Error::Invalid(
            "no fmu/ folder here and no shipped FMUs: build them with `ridefmu package`, or name a folder with --fmu-dir".into(),
        )),
    }
}
