//! `ridefmu._native`: the tool's commands run in the Python process. Every analysis the Python
//! package offers is a command line run here with its `--json` values kept instead of printed
//! ([`ridefmu::output::capture`]), so its numbers are the command line's bit for bit and its
//! arguments are checked by the same code; the Python side turns them into numpy arrays and
//! pandas frames.

use std::ffi::OsString;
use std::path::PathBuf;

use clap::Parser;
use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use ridefmu::cli::{self, Cli};
use ridefmu::{output, shipped};
use ridefmu_core::error::Error;
use ridefmu_runtime::fmu::Definition;

create_exception!(
    _native,
    ModelError,
    PyValueError,
    "A model file (or dict) that cannot be made into a model: `.file`, `.line` and `.column` say where, the message what to change."
);

/// The Python exception for an error of the tool: a model file's mistake is a `ModelError`
/// with its place, a file that cannot be read an `OSError`, a step or FMU call that fails a
/// `RuntimeError`, and any other refused argument or model a `ValueError`.
fn exception(py: Python, error: Error) -> PyErr {
    let message = error.to_string();
    match error {
        Error::ModelFile(d) => {
            let e = ModelError::new_err(message);
            let value = e.value(py);
            // Attributes of a new exception object: setting them cannot fail.
            let _ = value.setattr("file", d.file);
            let _ = value.setattr("line", d.line);
            let _ = value.setattr("column", d.column);
            let _ = value.setattr("message", d.message);
            e
        }
        Error::Io { .. } => PyOSError::new_err(message),
        Error::Step(_) | Error::Call(_) => PyRuntimeError::new_err(message),
        _ => PyValueError::new_err(message),
    }
}

/// Runs the command line `argv` (without the program's name) and returns the JSON values it
/// would print, as JSON texts; its other output (tables, files it was asked to write) as the
/// command line's. The interpreter's lock is released meanwhile.
#[pyfunction]
fn run(py: Python, argv: Vec<String>) -> PyResult<Vec<String>> {
    let args = std::iter::once("ridefmu".to_string()).chain(argv);
    let cli = Cli::try_parse_from(args).map_err(|e| PyValueError::new_err(e.render().to_string()))?;
    let command = cli.command.ok_or_else(|| PyValueError::new_err("name a command"))?;
    let (result, values) = py.detach(|| output::capture(|| command.run()));
    result.map_err(|e| exception(py, e))?;
    Ok(values.iter().map(|v| serde_json::to_string(v).unwrap_or_default()).collect())
}

/// The `ridefmu` command: runs the command line `argv` (the program's name first) as the
/// binary does and returns its exit code.
#[pyfunction]
fn main(py: Python, argv: Vec<String>) -> u8 {
    cli::restore_sigpipe();
    ridefmu::master::stop_on_ctrl_c();
    py.detach(|| cli::command_line(argv.into_iter().map(OsString::from).collect()))
}

/// Names the folder of the shipped FMUs, which `package` takes the runtime library from.
#[pyfunction]
fn set_fmu_folder(path: PathBuf) {
    shipped::set_folder(path);
}

/// A model file's text from the model-file structure as JSON (the Python package's
/// `Model.from_dict`): TOML with the same tables and values.
#[pyfunction]
fn toml_from_json(json: &str) -> PyResult<String> {
    let value: toml::Value = serde_json::from_str(json).map_err(|e| PyValueError::new_err(format!("not a model-file structure: {e}")))?;
    toml::to_string(&value).map_err(|e| PyValueError::new_err(format!("not a model-file structure: {e}")))
}

/// The shipped car models' names.
#[pyfunction]
fn models() -> Vec<String> {
    Definition::shipped().into_iter().filter(|d| d.model().is_some()).map(|d| d.name().to_string()).collect()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ModelError", m.py().get_type::<ModelError>())?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    m.add_function(wrap_pyfunction!(main, m)?)?;
    m.add_function(wrap_pyfunction!(set_fmu_folder, m)?)?;
    m.add_function(wrap_pyfunction!(toml_from_json, m)?)?;
    Ok(())
}
