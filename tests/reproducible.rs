//! The same commit gives the same FMUs byte for byte wherever it is built: the checkout's files
//! copied to a second path, built there by its own `cargo build --release` (the tool, then every
//! platform's library by the tool), and every archive that `ridefmu package` writes there —
//! each unit in both editions, the systems, and the example model files packaged as a user's —
//! compared with the same archives from this checkout. The second tool is built unoptimized
//! (`CARGO_PROFILE_RELEASE_OPT_LEVEL=0`, 3 minutes less on 2 cores): the libraries it builds
//! take no profile setting from its environment, and what it writes itself must not depend on
//! how it was compiled either.

mod common;

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The files of this checkout as git sees them: tracked, and new ones not ignored.
fn checkout_files(root: &Path) -> Vec<PathBuf> {
    let output = Command::new("git")
        .args(["ls-files", "-z", "--cached", "--others", "--exclude-standard"])
        .current_dir(root)
        .output()
        .expect("git runs");
    assert!(output.status.success(), "git ls-files failed: {}", String::from_utf8_lossy(&output.stderr));
    output.stdout.split(|&b| b == 0).filter(|p| !p.is_empty()).map(|p| PathBuf::from(String::from_utf8(p.to_vec()).unwrap())).collect()
}

/// A copy of this checkout at `copy`. Unchanged files are left alone, so that cargo rebuilds
/// only what changed when the test runs again on the same machine.
fn copy_checkout(root: &Path, copy: &Path) {
    for relative in checkout_files(root) {
        let (from, to) = (root.join(&relative), copy.join(&relative));
        let Ok(metadata) = std::fs::symlink_metadata(&from) else { continue }; // deleted, not yet committed
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        if metadata.file_type().is_symlink() {
            let link = std::fs::read_link(&from).unwrap();
            if std::fs::read_link(&to).ok() != Some(link.clone()) {
                let _ = std::fs::remove_file(&to);
                std::os::unix::fs::symlink(&link, &to).unwrap();
            }
        } else {
            let bytes = std::fs::read(&from).unwrap();
            if std::fs::read(&to).ok() != Some(bytes.clone()) {
                std::fs::write(&to, &bytes).unwrap();
                std::fs::set_permissions(&to, metadata.permissions()).unwrap();
            }
        }
    }
}

fn run(command: &mut Command) {
    let output = command.output().unwrap_or_else(|e| panic!("cannot run {command:?}: {e}"));
    assert!(output.status.success(), "{command:?} failed:\n{}", String::from_utf8_lossy(&output.stderr));
}

/// What the test suite's FMU folder holds, packaged by `ridefmu` into `out`: every shipped
/// unit and its systems, then the example model files of `checkout`.
fn package(ridefmu: &Path, checkout: &Path, out: &Path) {
    // Each tool builds its own checkout's libraries, not one from a folder of shipped FMUs.
    let tool = || {
        let mut command = Command::new(ridefmu);
        command.env_remove("RIDEFMU_FMUS").args(["package", "--quiet", "--out"]).arg(out);
        command
    };
    run(&mut tool());
    let examples = std::fs::read_dir(checkout.join("examples/models")).unwrap().map(|e| e.unwrap().path());
    let mut files: Vec<PathBuf> = examples.filter(|p| p.extension().is_some_and(|x| x == "toml")).collect();
    files.sort();
    run(tool().args(files.iter().flat_map(|f| [Path::new("--model"), f])));
}

/// Every archive under `folder`, by its path relative to it.
fn archives(folder: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut found = BTreeMap::new();
    let mut pending = vec![folder.to_path_buf()];
    while let Some(dir) = pending.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                pending.push(path);
            } else if path.extension().is_some_and(|x| x == "fmu" || x == "ssp") {
                found.insert(path.strip_prefix(folder).unwrap().to_path_buf(), std::fs::read(&path).unwrap());
            }
        }
    }
    found
}

/// The entries in which two archives differ, to say what is not reproducible.
fn differing_entries(a: &[u8], b: &[u8]) -> Vec<String> {
    let entries = |bytes: &[u8]| -> BTreeMap<String, Vec<u8>> {
        let mut archive = zip::ZipArchive::new(std::io::Cursor::new(bytes.to_vec())).unwrap();
        (0..archive.len())
            .map(|i| {
                let mut file = archive.by_index(i).unwrap();
                let mut content = Vec::new();
                file.read_to_end(&mut content).unwrap();
                (file.name().unwrap().to_string(), content)
            })
            .collect()
    };
    let (a, b) = (entries(a), entries(b));
    let names: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
    let differ = names.into_iter().filter(|n| a.get(*n) != b.get(*n)).cloned().collect::<Vec<_>>();
    if differ.is_empty() { vec!["(the same entries: the archive's metadata or order differs)".into()] } else { differ }
}

#[test]
fn a_second_checkout_at_another_path_packages_the_same_archives_byte_for_byte() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    // Kept between runs (not a scratch folder), so that a second run rebuilds only what changed.
    let second = Path::new(env!("CARGO_TARGET_TMPDIR")).join("second-checkout/ridefmu");
    copy_checkout(root, &second);
    let mut build = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    build.args(["build", "--release", "--quiet", "--bin", "ridefmu"]).current_dir(&second);
    // A clean environment for the nested build: cargo's variables for this test describe the
    // first checkout.
    for (name, _) in std::env::vars_os() {
        if name.to_str().is_some_and(|n| n.starts_with("CARGO_") && n != "CARGO_HOME") {
            build.env_remove(&name);
        }
    }
    build.env("CARGO_PROFILE_RELEASE_OPT_LEVEL", "0");
    run(&mut build);

    let (first_out, second_out) = (common::scratch_dir("reproducible-first"), common::scratch_dir("reproducible-second"));
    package(Path::new(env!("CARGO_BIN_EXE_ridefmu")), root, &first_out);
    package(&second.join("target/release/ridefmu"), &second, &second_out);
    let (first, second) = (archives(&first_out), archives(&second_out));
    assert!(first.keys().any(|p| p.starts_with("fmi3")) && first.keys().any(|p| p.starts_with("systems")), "{:?}", first.keys());
    assert!(first.len() > 30, "every unit in both editions, the systems and the examples: {:?}", first.keys());
    assert_eq!(first.keys().collect::<Vec<_>>(), second.keys().collect::<Vec<_>>(), "the same archives");
    let differing: Vec<String> = first
        .iter()
        .filter(|(path, bytes)| second[*path] != **bytes)
        .map(|(path, bytes)| format!("{}: {}", path.display(), differing_entries(bytes, &second[path]).join(", ")))
        .collect();
    assert!(
        differing.is_empty(),
        "{} of {} archives differ between the checkouts:\n{}",
        differing.len(),
        first.len(),
        differing.join("\n")
    );
}
