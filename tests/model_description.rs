//! The committed `modelDescription/` files are exactly what the generator writes, the packaged
//! FMUs carry the same bytes, and generation is reproducible.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::*;
use ridefmu::model_description::model_description;
use ridefmu::spec::Spec;

#[test]
fn committed_model_descriptions_are_current() {
    for spec in Spec::all() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription").join(format!("{}.xml", spec.def.name));
        let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            committed == model_description(spec),
            "{} is stale: run `cargo run --release -- model-descriptions` and commit the result",
            path.display()
        );
    }
}

#[test]
fn packaged_fmus_carry_the_committed_description() {
    for model in MODELS {
        let spec = Spec::find(model).unwrap();
        assert_eq!(String::from_utf8(fmu_entry(model, "modelDescription.xml")).unwrap(), model_description(spec));
    }
}

#[test]
fn two_runs_of_the_generator_write_the_same_bytes() {
    let runs: Vec<PathBuf> = (0..2)
        .map(|k| {
            let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("descriptions-{}-{k}", std::process::id()));
            let status = Command::new(env!("CARGO_BIN_EXE_ridefmu")).arg("model-descriptions").arg("--out").arg(&out).output().unwrap();
            assert!(status.status.success());
            out
        })
        .collect();
    for model in MODELS {
        let read = |dir: &Path| std::fs::read(dir.join(format!("{model}.xml"))).unwrap();
        assert_eq!(read(&runs[0]), read(&runs[1]), "{model}");
        assert_eq!(read(&runs[0]), read(&Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription")), "{model}");
    }
}

#[test]
fn guids_are_distinct() {
    let mut guids: Vec<&str> = Spec::all().iter().map(|s| s.guid.as_str()).collect();
    guids.sort();
    guids.dedup();
    assert_eq!(guids.len(), Spec::all().len());
}

#[test]
fn documentation_lists_every_variable() {
    for model in MODELS {
        let html = String::from_utf8(fmu_entry(model, "documentation/index.html")).unwrap();
        for v in &Spec::find(model).unwrap().variables {
            assert!(html.contains(&format!("<code>{}</code>", v.name)), "{model} documentation lacks {}", v.name);
        }
    }
}
