//! The command line as a user outside the checkout meets it.

use std::process::Command;

/// Bare `ridefmu` anywhere but its checkout prints the help, fails, and leaves the folder as
/// it was (it used to package every FMU into `./fmu`, over whatever was there).
#[test]
fn bare_ridefmu_outside_the_checkout_prints_help_and_writes_nothing() {
    let here = std::env::temp_dir().join(format!("ridefmu-bare-{}", std::process::id()));
    std::fs::create_dir_all(here.join("fmu")).unwrap();
    std::fs::write(here.join("fmu/mine.fmu"), b"a user's file").unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_ridefmu")).current_dir(&here).output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("Usage:") && stderr.contains("package"), "{stderr}");
    assert!(output.stdout.is_empty());
    let mut left: Vec<_> = walk(&here);
    left.sort();
    assert_eq!(left, [here.join("fmu"), here.join("fmu/mine.fmu")]);
    assert_eq!(std::fs::read(here.join("fmu/mine.fmu")).unwrap(), b"a user's file");
    std::fs::remove_dir_all(&here).unwrap();
}

fn walk(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            found.extend(walk(&path));
        }
        found.push(path);
    }
    found
}

/// A model file with a nonlinear element is refused by name before anything is built: the
/// FMU layers serve linear models only, and a linearized FMU would be a silent wrong number.
#[test]
fn packaging_a_nonlinear_model_is_refused_by_name() {
    let here = std::env::temp_dir().join(format!("ridefmu-nonlinear-{}", std::process::id()));
    std::fs::create_dir_all(&here).unwrap();
    let text = include_str!("../crates/core/src/models/QuarterCar2DOF.toml")
        .replace("stiffness = 10000", "stiffness = 10000\ndamping = { rebound = 3000, compression = 1000 }");
    std::fs::write(here.join("car.toml"), text).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_ridefmu"))
        .args(["package", "--model", "car.toml", "--out", "out"])
        .current_dir(&here)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success());
    assert!(stderr.contains("element suspension is nonlinear") && stderr.contains("linear models only"), "{stderr}");
    assert!(!here.join("out").exists());
    std::fs::remove_dir_all(&here).unwrap();
}
