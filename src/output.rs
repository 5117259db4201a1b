//! Writing the tools' results: files and folders replaced only when complete, and numbers as
//! engineers read them.

use std::path::Path;

use ridefmu_core::error::{Error, Result};

/// Writes one file through a temporary name, so a failure leaves no partial file.
pub fn write_atomically(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let partial = path.with_extension("partial.svg");
    write(&partial).and_then(|()| std::fs::rename(&partial, path).map_err(|e| Error::io(path, e))).inspect_err(|_| {
        let _ = std::fs::remove_file(&partial);
    })
}

/// Builds a folder in a hidden staging folder beside `out` that replaces `out` only when
/// `build` succeeds, so a failure leaves the previous folder as it was.
pub fn write_folder_atomically(out: &Path, build: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = out.file_name().ok_or_else(|| Error::Invalid(format!("{} is not a folder name", out.display())))?.to_string_lossy();
    let staging = parent.join(format!(".{name}.partial-{}", std::process::id()));
    let built = build(&staging).and_then(|()| {
        if out.exists() {
            std::fs::remove_dir_all(out).map_err(|e| Error::io(out, e))?;
        }
        std::fs::rename(&staging, out).map_err(|e| Error::io(out, e))
    });
    if built.is_err() {
        let _ = std::fs::remove_dir_all(&staging);
    }
    built
}

/// Scientific notation with a signed two-digit exponent, as engineers read it: `1.035e+00`.
pub fn sci(x: f64, digits: usize) -> String {
    let s = format!("{x:.digits$e}");
    match s.split_once('e') {
        Some((mantissa, exponent)) => {
            let e: i32 = exponent.parse().unwrap_or(0);
            format!("{mantissa}e{}{:02}", if e < 0 { '-' } else { '+' }, e.abs())
        }
        None => s,
    }
}

/// Prints `value` as indented JSON on stdout, what every command's `--json` writes, or keeps it
/// where [`capture`] runs the command. A `Value` always serializes: its map keys are strings,
/// and `json!` has made non-finite numbers null.
pub fn print_json(value: &serde_json::Value) {
    let kept = CAPTURED.with_borrow_mut(|captured| captured.as_mut().map(|values| values.push(value.clone())).is_some());
    if !kept {
        println!("{}", serde_json::to_string_pretty(value).expect("a serde_json::Value serializes"));
    }
}

thread_local! {
    /// The values [`print_json`] keeps while [`capture`] runs.
    static CAPTURED: std::cell::RefCell<Option<Vec<serde_json::Value>>> = const { std::cell::RefCell::new(None) };
}

/// Runs `command` on this thread with what it would print as JSON kept instead: its result and
/// the values, in order (the Python package's calls, which get the `--json` values themselves).
pub fn capture<T>(command: impl FnOnce() -> T) -> (T, Vec<serde_json::Value>) {
    let outer = CAPTURED.replace(Some(Vec::new()));
    let result = command();
    let values = CAPTURED.replace(outer).unwrap_or_default();
    (result, values)
}
