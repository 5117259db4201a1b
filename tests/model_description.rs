//! The committed `modelDescription/` files are exactly what the generator writes, the packaged
//! FMUs carry the same bytes, and generation is reproducible.

mod common;

use std::path::Path;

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
fn generation_is_reproducible_and_guids_are_distinct() {
    let mut guids: Vec<&str> = Spec::all().iter().map(|s| s.guid.as_str()).collect();
    for spec in Spec::all() {
        assert_eq!(model_description(spec), model_description(spec));
    }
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
