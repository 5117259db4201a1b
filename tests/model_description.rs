//! The committed `modelDescription/` files (FMI 3.0 ones in `modelDescription/fmi3/`) are
//! exactly what the generator writes, the packaged FMUs carry the same bytes and the resource
//! file their GUID was made from, and generation is reproducible.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::fmi3::fmu3_entry;
use common::*;
use ridefmu_runtime::fmi2::description::model_description;
use ridefmu_runtime::fmi3::description::model_description as model_description3;
use ridefmu_runtime::fmu::{Definition, RESOURCE_FILE};

#[test]
fn committed_model_descriptions_are_current() {
    for definition in Definition::shipped() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription").join(format!("{}.xml", definition.name()));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == model_description(&definition).unwrap(),
            "{} is stale: run `cargo run --release -- model-descriptions` and commit the result",
            path.display()
        );
    }
}

#[test]
fn committed_fmi3_model_descriptions_are_current() {
    for definition in Definition::shipped() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription/fmi3").join(format!("{}.xml", definition.name()));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == model_description3(&definition).unwrap(),
            "{} is stale: run `cargo run --release -- model-descriptions` and commit the result",
            path.display()
        );
    }
}

#[test]
fn packaged_fmi3_fmus_carry_their_description_resource_and_documentation() {
    for definition in Definition::shipped() {
        let name = definition.name();
        assert_eq!(String::from_utf8(fmu3_entry(name, "modelDescription.xml")).unwrap(), model_description3(&definition).unwrap());
        assert_eq!(String::from_utf8(fmu3_entry(name, &format!("resources/{RESOURCE_FILE}"))).unwrap(), definition.table.resource);
        let html = String::from_utf8(fmu3_entry(name, "documentation/index.html")).unwrap();
        assert!(html.contains("FMI 3.0 FMU") && !html.contains("fmi2"), "{name}: the FMI 3.0 documentation speaks of FMI 2.0");
    }
}

#[test]
fn packaged_fmus_carry_the_committed_description_and_their_resource() {
    for definition in Definition::shipped() {
        let name = definition.name();
        assert_eq!(String::from_utf8(fmu_entry(name, "modelDescription.xml")).unwrap(), model_description(&definition).unwrap());
        assert_eq!(String::from_utf8(fmu_entry(name, &format!("resources/{RESOURCE_FILE}"))).unwrap(), definition.table.resource);
    }
}

#[test]
fn two_runs_of_the_generator_write_the_same_bytes() {
    let runs: Vec<PathBuf> = (0..2)
        .map(|k| {
            let out = common::scratch_dir(&format!("descriptions-{k}"));
            let status = Command::new(env!("CARGO_BIN_EXE_ridefmu")).arg("model-descriptions").arg("--out").arg(&out).output().unwrap();
            assert!(status.status.success());
            out
        })
        .collect();
    for definition in Definition::shipped() {
        for edition in ["", "fmi3"] {
            let read = |dir: &Path| std::fs::read(dir.join(edition).join(format!("{}.xml", definition.name()))).unwrap();
            assert_eq!(read(&runs[0]), read(&runs[1]), "{} {edition}", definition.name());
            assert_eq!(
                read(&runs[0]),
                read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription")),
                "{} {edition}",
                definition.name()
            );
        }
    }
}

#[test]
fn guids_are_distinct_and_follow_the_resource() {
    let shipped = Definition::shipped();
    let mut guids: Vec<&str> = shipped.iter().map(|d| d.table.guid.as_str()).collect();
    guids.sort();
    guids.dedup();
    assert_eq!(guids.len(), shipped.len());
    // The GUID is a content hash: a comment added to the model file changes it, nothing else.
    for definition in &shipped {
        let altered = format!("{}\n# a comment\n", definition.table.resource);
        let other = Definition::from_resource("altered.toml", &altered).unwrap();
        assert_ne!(other.table.guid, definition.table.guid, "{}", definition.name());
        assert_eq!(
            model_description(&other).unwrap().replace(&other.table.guid, &definition.table.guid),
            model_description(definition).unwrap()
        );
    }
}

#[test]
fn documentation_lists_every_variable() {
    for definition in Definition::shipped() {
        let html = String::from_utf8(fmu_entry(definition.name(), "documentation/index.html")).unwrap();
        for v in &definition.table.variables {
            assert!(html.contains(&format!("<code>{}</code>", v.name)), "{} documentation lacks {}", definition.name(), v.name);
        }
    }
}
