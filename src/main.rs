//! `ridefmu`: builds the FMUs and reproduces and extends the thesis' analyses.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{CommandFactory, Parser};

use ridefmu::cli::{self, Cli};

fn main() -> ExitCode {
    restore_sigpipe();
    let result = match Cli::parse().command {
        Some(command) => command.run(),
        None => match checkout_fmu_folder() {
            Some(out) => cli::package::package_units(&out, &[], &[], &[]),
            None => return bare_outside_checkout(),
        },
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("ridefmu: {message}");
            ExitCode::FAILURE
        }
    }
}

/// Rust ignores SIGPIPE, so printing into a closed pipe (`ridefmu ride … | head`) fails, and
/// `println!` panics on it; a command-line tool ends quietly there, as with the default action.
fn restore_sigpipe() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default, before any other thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

/// Where bare `ridefmu` (as `cargo run --release`) builds every FMU: the `fmu` folder of the
/// checkout it was built from, when run in it or below it; `None` anywhere else.
fn checkout_fmu_folder() -> Option<PathBuf> {
    let checkout = std::fs::canonicalize(env!("CARGO_MANIFEST_DIR")).ok()?;
    let here = std::env::current_dir().and_then(std::fs::canonicalize).ok()?;
    if here == checkout { Some(Path::new("fmu").to_path_buf()) } else { here.starts_with(&checkout).then(|| checkout.join("fmu")) }
}

/// Bare `ridefmu` anywhere else writes nothing: it prints the help on stderr and exits with
/// 2, clap's code for a missing subcommand, so a script that expected FMUs fails.
fn bare_outside_checkout() -> ExitCode {
    eprint!("{}", Cli::command().render_help());
    eprintln!("\nridefmu: name a command; `ridefmu package` builds every FMU into ./fmu");
    ExitCode::from(2)
}
