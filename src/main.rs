//! `ridefmu`: builds the FMUs and reproduces and extends the thesis' analyses.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use ridefmu::{cli, master};

fn main() -> ExitCode {
    cli::restore_sigpipe();
    cli::keep_freed_memory();
    master::stop_on_ctrl_c();
    let args: Vec<OsString> = std::env::args_os().collect();
    if args.len() == 1
        && let Some(out) = checkout_fmu_folder()
    {
        return match cli::package::package_units(&out, &[], &[], &[], false) {
            Ok(()) => ExitCode::SUCCESS,
            Err(message) => {
                eprintln!("ridefmu: {message}");
                ExitCode::FAILURE
            }
        };
    }
    ExitCode::from(cli::command_line(args))
}

/// Where bare `ridefmu` (as `cargo run --release`) builds every FMU: the `fmu` folder of the
/// checkout it was built from, when run in it or below it; `None` anywhere else.
fn checkout_fmu_folder() -> Option<PathBuf> {
    let checkout = std::fs::canonicalize(env!("CARGO_MANIFEST_DIR")).ok()?;
    let here = std::env::current_dir().and_then(std::fs::canonicalize).ok()?;
    if here == checkout { Some(Path::new("fmu").to_path_buf()) } else { here.starts_with(&checkout).then(|| checkout.join("fmu")) }
}
