//! The platforms every FMU carries, and how their binaries are built: by cargo into the
//! executable's target folder, one target each — linux64 with the system linker, win64 with
//! mingw-w64, aarch64-linux with Debian's aarch64 cross gcc and darwin64 with cargo-zigbuild
//! (zig as the linker), which `tools/install-cross.sh` installs.
//!
//! aarch64-linux is a platform of FMI 3.0 only: FMI 2.0 names no arm64 folder, and importers
//! of FMI 2.0 on arm64 Linux (fmpy among them) look in `binaries/linux64`, which holds the
//! x86_64 library. So the FMI 3.0 editions carry `binaries/aarch64-linux/`, the FMI 2.0
//! editions do not, and FMI 2.0 users on arm64 take the FMI 3.0 edition.
//!
//! The same commit gives the same binaries in any checkout: the source tree's and cargo's home
//! paths are written as `/ridefmu` and `/cargo` (`--remap-path-prefix`; they were in panic
//! locations, and through them in the ThinLTO symbol hashes and the linux build ID), a Mac
//! image's UUID, which zig draws anew at every link, is set from its content, and the DLL has
//! no link time in its header and its import tables in an order that does not depend on the
//! checkout's path (`tools/link-win64.sh`).
//!
//! The builds are cdylib-only with link-time optimization: LLVM then internalizes almost
//! every symbol but the `fmi2*` functions and the linker drops the code nothing calls. zig's
//! Mach-O linker ignores export lists, so without LTO each darwin slice exported some 2700 Rust
//! symbols and kept their code (2.9 MB instead of 0.7); the DLL shrinks from 3.1 to 0.75 MB and
//! no longer imports `bcryptprimitives.dll`, which wine 8 lacks.

use ridefmu_core::error::{Error, Result};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::macho;
use crate::package::{Binary, RUNTIME_LIBRARY};
use ridefmu_runtime::fmu::Edition;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    Linux64,
    Win64,
    Darwin64,
    Aarch64Linux,
}

/// The minimum macOS: the first with arm64, and what the Reference FMUs require too.
const MACOS_DEPLOYMENT_TARGET: &str = "11.0";

impl Platform {
    pub const ALL: [Platform; 4] = [Platform::Linux64, Platform::Win64, Platform::Darwin64, Platform::Aarch64Linux];

    /// The platform's name: the folder under `binaries/` as FMI 2.0 names it, and as FMI 3.0
    /// does for the platform FMI 2.0 lacks.
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::Darwin64 => "darwin64",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// Whether an FMI 2.0 FMU can carry it.
    pub fn in_fmi2(self) -> bool {
        self != Platform::Aarch64Linux
    }

    pub fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 | Platform::Aarch64Linux => "so",
            Platform::Win64 => "dll",
            Platform::Darwin64 => "dylib",
        }
    }

    /// The Rust targets built for it: darwin64 is one universal file of both Mac architectures.
    pub fn targets(self) -> &'static [&'static str] {
        match self {
            Platform::Linux64 => &["x86_64-unknown-linux-gnu"],
            Platform::Win64 => &["x86_64-pc-windows-gnu"],
            Platform::Darwin64 => &["x86_64-apple-darwin", "aarch64-apple-darwin"],
            Platform::Aarch64Linux => &["aarch64-unknown-linux-gnu"],
        }
    }

    pub fn parse(name: &str) -> Result<Platform> {
        Platform::ALL.into_iter().find(|p| p.folder() == name).ok_or_else(|| {
            let known: Vec<&str> = Platform::ALL.iter().map(|p| p.folder()).collect();
            Error::Invalid(format!("unknown platform {name:?}: one of {}", known.join(", ")))
        })
    }

    /// The platforms named, each once, in the order named; all of them when none is.
    pub fn select(names: &[String]) -> Result<Vec<Platform>> {
        let mut selected = Vec::new();
        for name in names {
            let p = Platform::parse(name)?;
            if !selected.contains(&p) {
                selected.push(p);
            }
        }
        if !selected.is_empty() && !selected.iter().any(|p| p.in_fmi2()) {
            return Err(Error::Invalid(
                "aarch64-linux is a platform of FMI 3.0 only (FMI 2.0 names no arm64 folder), and every unit is packaged in FMI 2.0 too: add linux64, win64 or darwin64".into(),
            ));
        }
        Ok(if selected.is_empty() { Platform::ALL.to_vec() } else { selected })
    }
}

/// A platform's library, ready to be packaged under any model identifier.
pub struct Library {
    pub platform: Platform,
    /// One image per target, in [`Platform::targets`] order.
    images: Vec<Vec<u8>>,
}

impl Library {
    /// The binaries of an FMU of `edition` for `identifier`. FMI 2.0 names one folder a
    /// platform (darwin64: one universal file of both Mac architectures); FMI 3.0 one folder an
    /// architecture and system (`x86_64-darwin` and `aarch64-darwin` apart). A Mac binary
    /// names itself `@rpath/<identifier>.dylib`, as a library linked under that name would.
    pub fn binaries(&self, identifier: &str, edition: Edition) -> Result<Vec<Binary>> {
        if edition == Edition::Fmi2 && !self.platform.in_fmi2() {
            return Ok(Vec::new());
        }
        let suffix = match self.platform.extension() {
            "so" => ".so",
            "dll" => ".dll",
            _ => ".dylib",
        };
        let images = if self.platform == Platform::Darwin64 {
            self.images
                .iter()
                .map(|image| {
                    let mut image = image.clone();
                    macho::set_install_name(&mut image, &format!("@rpath/{identifier}.dylib"))?;
                    macho::update_code_signature(&mut image)?;
                    Ok(image)
                })
                .collect::<Result<Vec<_>>>()?
        } else {
            self.images.clone()
        };
        Ok(match edition {
            Edition::Fmi2 if self.platform == Platform::Darwin64 => {
                vec![Binary {
                    folder: self.platform.folder().into(),
                    suffix,
                    bytes: macho::fat(&images.iter().map(Vec::as_slice).collect::<Vec<_>>())?,
                }]
            }
            Edition::Fmi2 => {
                vec![Binary { folder: self.platform.folder().into(), suffix, bytes: images.into_iter().next().expect("one image") }]
            }
            Edition::Fmi3 => self
                .platform
                .targets()
                .iter()
                .zip(images)
                .map(|(target, bytes)| Binary { folder: fmi3_folder(target), suffix, bytes })
                .collect(),
        })
    }
}

/// FMI 3.0's `binaries/` folder for a Rust target: `<architecture>-<system>`
/// (`x86_64-linux`, `x86_64-windows`, `aarch64-darwin`).
fn fmi3_folder(target: &str) -> String {
    let architecture = target.split('-').next().expect("a target has an architecture");
    let system = if target.contains("windows") {
        "windows"
    } else if target.contains("apple") {
        "darwin"
    } else {
        "linux"
    };
    format!("{architecture}-{system}")
}

/// Where and how the running executable was built, so the cross builds go beside it.
struct Build {
    cargo: PathBuf,
    manifest_dir: PathBuf,
    target_dir: PathBuf,
    /// The profile's output folder (`release`, `debug`) and its name (`release`, `dev`).
    profile_dir: String,
    profile: String,
}

impl Build {
    fn of_this_executable() -> Result<Build> {
        let exe = std::env::current_exe().map_err(|e| format!("cannot locate the running executable: {e}"))?;
        let dir = exe.parent().ok_or("the running executable has no folder")?;
        let target_dir = dir.parent().ok_or("the running executable is not in a cargo target folder")?.to_path_buf();
        let profile_dir = dir.file_name().and_then(|n| n.to_str()).ok_or("unnamed profile folder")?.to_string();
        let profile = if profile_dir == "debug" { "dev".to_string() } else { profile_dir.clone() };
        Ok(Build {
            // `cargo run` says which cargo runs it.
            cargo: std::env::var_os("CARGO").map_or_else(|| PathBuf::from("cargo"), PathBuf::from),
            manifest_dir: PathBuf::from(env!("CARGO_MANIFEST_DIR")),
            target_dir,
            profile_dir,
            profile,
        })
    }

    /// Rust flags that write the source tree's path as `/ridefmu` and cargo's home (the
    /// registry's sources) as `/cargo` into the library (panic locations, debug info), and keep
    /// the build time out of a DLL's header: the same library from any checkout, at any time.
    /// They replace any `RUSTFLAGS` of the caller's.
    fn rust_flags(&self, target: &str) -> String {
        let home = std::env::var_os("CARGO_HOME")
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")))
            .unwrap_or_default();
        let remap = |from: &Path, to: &str| format!("--remap-path-prefix={}={to}", from.display());
        let mut flags = vec![remap(&self.manifest_dir, "/ridefmu"), remap(&home, "/cargo")];
        if target.contains("windows") {
            flags.push("-Clink-arg=-Wl,--no-insert-timestamp".into());
        }
        flags.join("\u{1f}")
    }

    fn tools(&self) -> PathBuf {
        self.target_dir.join("tools")
    }

    /// The cdylib for `target`, built by `cargo rustc` (or `cargo-zigbuild rustc`).
    fn cross(&self, target: &str, zig: bool) -> Result<Vec<u8>> {
        let mut command = if zig {
            let mut c = Command::new(self.tools().join("zig/bin/cargo-zigbuild"));
            c.env("CARGO", &self.cargo)
                .env("CARGO_ZIGBUILD_PYTHON_PATH", self.tools().join("zig/bin/python3"))
                .env("MACOSX_DEPLOYMENT_TARGET", MACOS_DEPLOYMENT_TARGET);
            c
        } else {
            Command::new(&self.cargo)
        };
        // The libraries are built as the shipped ones are, whatever profile settings the
        // caller's environment holds.
        for (name, _) in std::env::vars_os() {
            if name.to_str().is_some_and(|n| n.starts_with("CARGO_PROFILE_")) {
                command.env_remove(name);
            }
        }
        command
            .arg("rustc")
            .arg("--manifest-path")
            .arg(self.manifest_dir.join("crates/runtime/Cargo.toml"))
            .arg("--target-dir")
            .arg(&self.target_dir)
            .args(["--profile", &self.profile, "--lib", "--crate-type", "cdylib", "--target", target])
            .args(["--config", &format!("profile.{}.lto=true", self.profile)])
            .env("CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER", "aarch64-linux-gnu-gcc")
            .env("CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER", self.manifest_dir.join("tools/link-win64.sh"))
            .env("CARGO_ENCODED_RUSTFLAGS", self.rust_flags(target));
        let output = command.output().map_err(|e| format!("cannot run {:?}: {e}", command.get_program()))?;
        if !output.status.success() {
            return Err(Error::Invalid(format!(
                "building the library for {target} failed:\n{}{}",
                String::from_utf8_lossy(&output.stdout),
                String::from_utf8_lossy(&output.stderr)
            )));
        }
        let file = if zig {
            format!("lib{RUNTIME_LIBRARY}.dylib")
        } else if target.contains("windows") {
            format!("{RUNTIME_LIBRARY}.dll")
        } else {
            format!("lib{RUNTIME_LIBRARY}.so")
        };
        let path = self.target_dir.join(target).join(&self.profile_dir).join(file);
        std::fs::read(&path).map_err(|e| Error::io(&path, e))
    }
}

/// Installs what the cross builds of `platforms` need and is missing (Rust targets,
/// mingw-w64, zig, cargo-zigbuild), with `tools/install-cross.sh`, which says nothing when
/// nothing is missing.
pub fn install_tools(platforms: &[Platform]) -> Result<()> {
    let cross: Vec<&str> = platforms.iter().filter(|&&p| p != Platform::Linux64).map(|p| p.folder()).collect();
    if cross.is_empty() {
        return Ok(());
    }
    let build = Build::of_this_executable()?;
    let script = build.manifest_dir.join("tools/install-cross.sh");
    let status = Command::new("bash")
        .arg(&script)
        .args(&cross)
        .env("RIDEFMU_TOOLS", build.tools())
        .status()
        .map_err(|e| format!("cannot run {}: {e}", script.display()))?;
    if !status.success() {
        return Err(Error::Invalid(format!(
            "{} could not install the cross-build tools (see above); run it by hand, or package only linux64 with `--platform linux64`",
            script.display()
        )));
    }
    Ok(())
}

/// The largest runtime image read from a shipped FMU: a bound for a damaged archive (the
/// library is under 5 MB).
const MOST_IMAGE_BYTES: u64 = 64 << 20;

/// A platform's library as the shipped FMUs in `folder` carry it: from the FMI 3.0 edition of
/// the first of them by name (every unit carries the same library), which keeps each target's
/// image apart. A Mac image already has its exports cut; [`Library::binaries`] renames it.
pub fn shipped(platform: Platform, folder: &Path) -> Result<Library> {
    let fmi3 = folder.join("fmi3");
    let entries = std::fs::read_dir(&fmi3).map_err(|e| Error::io(&fmi3, e))?;
    let mut fmus: Vec<PathBuf> =
        entries.filter_map(|e| Some(e.ok()?.path())).filter(|p| p.extension().is_some_and(|x| x == "fmu")).collect();
    fmus.sort();
    let fmu = fmus.first().ok_or_else(|| Error::Invalid(format!("no shipped FMU in {}", fmi3.display())))?;
    let file = std::fs::File::open(fmu).map_err(|e| Error::io(fmu, e))?;
    let fail = |what: String| Error::Invalid(format!("{}: {what}", fmu.display()));
    let mut archive = zip::ZipArchive::new(file).map_err(|e| fail(format!("not an FMU archive ({e})")))?;
    let images = platform
        .targets()
        .iter()
        .map(|target| {
            let prefix = format!("binaries/{}/", fmi3_folder(target));
            let name = archive
                .file_names()
                .filter_map(|n| n.ok().map(|n| n.to_string()))
                .find(|n| n.starts_with(&prefix) && n.ends_with(&format!(".{}", platform.extension())))
                .ok_or_else(|| fail(format!("no {prefix} binary")))?;
            let entry = archive.by_name(&name).map_err(|e| fail(format!("{name}: {e}")))?;
            if entry.size() > MOST_IMAGE_BYTES {
                return Err(fail(format!("{name} is {} bytes, more than a runtime library has", entry.size())));
            }
            let mut image = Vec::with_capacity(entry.size() as usize);
            entry.take(MOST_IMAGE_BYTES).read_to_end(&mut image).map_err(|e| fail(format!("{name}: {e}")))?;
            Ok(image)
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Library { platform, images })
}

/// Builds (or finds up to date) the library of one platform.
pub fn build(platform: Platform) -> Result<Library> {
    let build = Build::of_this_executable()?;
    let images = match platform {
        Platform::Linux64 => {
            if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
                return Err("linux64 binaries come from a build on x86_64 Linux".into());
            }
            vec![build.cross(platform.targets()[0], false)?]
        }
        Platform::Win64 | Platform::Aarch64Linux => vec![build.cross(platform.targets()[0], false)?],
        Platform::Darwin64 => platform
            .targets()
            .iter()
            .map(|target| {
                let mut image = build.cross(target, true)?;
                // The FMI functions are the library's interface; zig's linker exports
                // every global symbol, which LTO leaves only a few of.
                macho::keep_exports(&mut image, |name| name.starts_with("_fmi2") || name.starts_with("_fmi3"))
                    .map_err(|e| format!("{target}: {e}"))?;
                macho::set_content_uuid(&mut image).map_err(|e| format!("{target}: {e}"))?;
                Ok(image)
            })
            .collect::<Result<Vec<_>>>()?,
    };
    Ok(Library { platform, images })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn platforms_are_selected_by_folder_name_each_once_and_all_by_default() {
        let names = |n: &[&str]| n.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert_eq!(Platform::select(&[]).unwrap(), Platform::ALL);
        assert_eq!(Platform::select(&names(&["win64", "linux64", "win64"])).unwrap(), [Platform::Win64, Platform::Linux64]);
        assert!(Platform::select(&names(&["linux64", "mac"])).unwrap_err().to_string().contains("unknown platform \"mac\""));
        assert!(Platform::select(&names(&["aarch64-linux"])).unwrap_err().to_string().contains("FMI 3.0 only"));
        assert_eq!(Platform::select(&names(&["aarch64-linux", "linux64"])).unwrap(), [Platform::Aarch64Linux, Platform::Linux64]);
    }
}
