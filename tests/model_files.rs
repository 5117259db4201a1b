//! Model files as users write them: every kind of mistake is refused with file, line, column
//! and what to change; `ridefmu package --model` writes nothing for a refused file; the FMU
//! refuses a missing or altered resource file; and 10⁴ mutated files are each either a working
//! FMU or a refusal with a message — never a panic.

mod common;

use std::ffi::CString;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::process::Command;

use common::*;
use fmi_sys::fmi2 as sys;
use rayon::prelude::*;
use ridefmu_core::error::Error;
use ridefmu_core::model::file;
use ridefmu_runtime::fmi2::description::model_description;
use ridefmu_runtime::fmu::{Definition, Role};

const TWO_DOF: &str = include_str!("../crates/core/src/models/QuarterCar2DOF.toml");

/// `TWO_DOF` with one text replaced (which must be there).
fn edit(from: &str, to: &str) -> String {
    assert!(TWO_DOF.contains(from), "{from:?} is not in the file");
    TWO_DOF.replacen(from, to, 1)
}

/// The refusal of `text`, as (line, column, message).
fn refusal(text: &str) -> (usize, usize, String) {
    match file::parse("car.toml", text) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(Error::ModelFile(d)) => {
            assert_eq!(d.file, "car.toml");
            (d.line, d.column, d.message)
        }
        Err(other) => panic!("not a model-file error: {other}"),
    }
}

/// Line and column (1-based, in characters) of the first `needle` in `text`, shifted by
/// `offset` characters.
fn position(text: &str, needle: &str, offset: usize) -> (usize, usize) {
    let at = text.find(needle).unwrap_or_else(|| panic!("{needle:?} not found"));
    let line = text[..at].matches('\n').count() + 1;
    let start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    (line, text[start..at].chars().count() + 1 + offset)
}

#[test]
fn every_mistake_is_refused_where_it_is_with_what_to_change() {
    // (file, where the message must point, what it must say)
    let cases: Vec<(String, (&str, usize), &str)> = vec![
        (edit("stiffness = 150000", "stiffness = 150000 +"), ("150000 +", 0), "expected"),
        (edit("[rayleigh]", "[rayleigh]\ngamma = 1"), ("gamma", 0), "unknown field `gamma`"),
        (
            edit("\"wheel.z\" = -1 }", "\"wheel.z\" = \"-1 / wheel.radius\" }"),
            ("wheel.radius", 0),
            "unknown parameter \"wheel.radius\" (parameters: body.mass, wheel.mass",
        ),
        (
            edit("name = \"tire\"", "name = \"suspension\""),
            ("name = \"suspension\"\nkind = \"tire\"", 7),
            "variable name suspension.stiffness is given twice",
        ),
        (edit("body = \"wheel\"", "body = \"front wheel\""), ("\"front wheel\"", 0), "not a valid variable name"),
        (edit("road = \"road\"\n", ""), ("name = \"tire\"", 7), "tire tire rests on no road"),
        (edit("road = \"road\"\n", "road = \"ground\"\n"), ("\"ground\"", 0), "road \"ground\" is not defined (roads: road)"),
        (
            edit("inertia = { name = \"wheel.mass\", default = 40 }", "inertia = { name = \"wheel.mass\", default = 0 }"),
            ("0 }", 0),
            "singular",
        ),
        (edit("stiffness = 10000", "stiffness = -10000"), ("-10000", 0), "must be finite and >= 0"),
        (
            edit("geometry = { \"body.z\" = 1, \"wheel.z\" = -1 }", "geometry = { \"wheel.z\" = -1 }"),
            ("body = \"body\"", 7),
            "no element acts on body.z",
        ),
        (
            edit("\"wheel.z\" = -1 }", "\"axle.z\" = -1 }"),
            ("\"axle.z\"", 0),
            "\"axle.z\" is not a coordinate of this model (coordinates: body.z, wheel.z)",
        ),
        (edit("motion = \"bounce\"", "motion = \"yaw\""), ("\"yaw\"", 0), "use bounce, pitch or roll"),
        (edit("kind = \"tire\"", "kind = \"wheel\""), ("\"wheel\"\ngeometry", 0), "use suspension, tire, anti-roll, spring or bumpstop"),
        (edit("name = \"road\"", "name = \"start.road\""), ("\"start.road\"", 0), "the FMU's own"),
        (edit("name = \"QuarterCar2DOF\"", "name = \"2DOF car\""), ("\"2DOF car\"", 0), "must be an identifier"),
        (
            edit("\"wheel.z\" = -1 }", "\"wheel.z\" = \"1 / (body.mass - body.mass)\" }"),
            ("\"1 / (body.mass", 0),
            "suspension's coefficient of wheel.z is inf at the default parameters: a division by zero?",
        ),
        (edit("\"wheel.z\" = -1 }", "\"wheel.z\" = \"-2^2\" }"), ("^2", 0), "'^' is not an operator of the expressions"),
        (
            edit("geometry = { \"wheel.z\" = 1 }", "geometry = { \"wheel.z\" = 0 }"),
            ("{ \"wheel.z\" = 0 }", 0),
            "every coefficient of tire's geometry is 0, so it acts on nothing",
        ),
        (
            edit("body = \"wheel\"", "body = \"body\""),
            ("body = \"body\"\nmotion = \"bounce\"\ninertia = { name = \"wheel", 7),
            "body.z is given twice ([[coordinates]] 1 and 2)",
        ),
        (edit("\"wheel.z\" = -1 }", "\"wheel.z\" = \"(body.mass\" }"), ("(body.mass", 0), "not closed"),
        (
            format!("{TWO_DOF}\n[[parameters]]\nname = \"seat.x\"\ndefault = 1\nunit = \"furlong\"\n"),
            ("\"furlong\"", 0),
            "unit \"furlong\" is unknown (known: m, m/s",
        ),
    ];
    for (text, (needle, offset), message) in cases {
        let (line, column, said) = refusal(&text);
        assert!(said.contains(message), "said {said:?}, expected {message:?}");
        assert_eq!((line, column), position(&text, needle, offset), "{said}");
    }
}

#[test]
fn the_diagnostic_shows_the_line_and_a_caret() {
    let text = edit("\"wheel.z\" = -1 }", "\"wheel.z\" = \"-wheel.radius\" }");
    let shown = file::parse("car.toml", &text).err().unwrap().to_string();
    let (line, column) = position(&text, "wheel.radius", 0);
    let lines: Vec<&str> = shown.lines().collect();
    assert!(lines[0].starts_with(&format!("car.toml:{line}:{column}: unknown parameter")), "{shown}");
    assert_eq!(lines[1].trim(), text.lines().nth(line - 1).unwrap().trim());
    assert_eq!(lines[2].find('^').unwrap() - 4, column - 1);
}

#[test]
fn rigid_modes_are_reported_not_refused() {
    let loaded = file::parse("car.toml", &edit("stiffness = 150000", "stiffness = 0")).unwrap();
    assert_eq!(loaded.notes.len(), 1);
    assert!(loaded.notes[0].contains("1 rigid-body mode"), "{:?}", loaded.notes);
}

#[test]
fn package_refuses_a_bad_file_and_writes_nothing() {
    let dir = common::scratch_dir("bad-model");
    let bad = dir.join("car.toml");
    std::fs::write(&bad, edit("stiffness = 10000", "stiffness = -1")).unwrap();
    let out = dir.join("out");
    let done = Command::new(env!("CARGO_BIN_EXE_ridefmu")).args(["package", "--out"]).arg(&out).arg("--model").arg(&bad).output().unwrap();
    assert!(!done.status.success());
    let stderr = String::from_utf8_lossy(&done.stderr);
    assert!(stderr.contains("car.toml:") && stderr.contains("suspension.stiffness = -1 is not physical"), "{stderr}");
    assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(), "something was written");
    // The same file, corrected, packages.
    std::fs::write(&bad, edit("name = \"QuarterCar2DOF\"", "name = \"MyCar\"")).unwrap();
    let done = Command::new(env!("CARGO_BIN_EXE_ridefmu")).args(["package", "--out"]).arg(&out).arg("--model").arg(&bad).output().unwrap();
    assert!(done.status.success(), "{}", String::from_utf8_lossy(&done.stderr));
    assert!(out.join("MyCar.fmu").is_file());
}

/// Instantiates the QuarterCar2DOF binary with `guid` and resources in `folder`.
fn instantiate_with(name: &str, guid: &str, folder: Option<&std::path::Path>) -> sys::fmi2Component {
    capture_logs();
    let lib = unsafe { sys::Fmi2Binding::new(binary("QuarterCar2DOF")) }.unwrap();
    let callbacks = callbacks();
    let location = folder.map(|f| CString::new(url::Url::from_directory_path(f).unwrap().as_str()).unwrap());
    let (name, guid) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
    let c = unsafe {
        lib.fmi2Instantiate(
            name.as_ptr(),
            sys::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            location.as_ref().map_or(std::ptr::null(), |l| l.as_ptr()),
            &*callbacks,
            0,
            0,
        )
    };
    if !c.is_null() {
        unsafe { lib.fmi2FreeInstance(c) };
    }
    c
}

#[test]
fn instantiation_refuses_a_missing_or_altered_resource_file() {
    let guid = guid("QuarterCar2DOF");
    let dir = common::scratch_dir("resources");
    assert!(instantiate_with("no-location", &guid, None).is_null());
    assert!(last_message("no-location").contains("fmuResourceLocation is NULL"));
    assert!(instantiate_with("no-file", &guid, Some(&dir)).is_null());
    assert!(last_message("no-file").contains("cannot read") && last_message("no-file").contains("model.toml"));
    std::fs::write(dir.join("model.toml"), edit("stiffness = 10000", "stiffness = 12000")).unwrap();
    assert!(instantiate_with("altered", &guid, Some(&dir)).is_null());
    assert!(last_message("altered").contains("does not match QuarterCar2DOF"), "{}", last_message("altered"));
    std::fs::write(dir.join("model.toml"), "name = [").unwrap();
    assert!(instantiate_with("broken", &guid, Some(&dir)).is_null());
    assert!(last_message("broken").contains("model.toml:1:"), "{}", last_message("broken"));
    std::fs::write(dir.join("model.toml"), TWO_DOF).unwrap();
    assert!(!instantiate_with("intact", &guid, Some(&dir)).is_null());
}

/// A small deterministic mutation of a model file: the kinds of slip a person makes.
fn mutate(text: &str, rng: &mut Lcg) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let mut lines: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    let pick = |rng: &mut Lcg, n: usize| rng.below(n as u64) as usize;
    for _ in 0..1 + rng.below(3) {
        let i = pick(rng, lines.len());
        match rng.below(9) {
            0 => {
                lines.remove(i);
            }
            1 => {
                let copy = lines[i].clone();
                lines.insert(i, copy);
            }
            2 => {
                let j = pick(rng, lines.len());
                lines.swap(i, j);
            }
            // A number changed: sign, magnitude, zero.
            3..=5 => {
                let line = &lines[i];
                if let Some(at) = line.find(|c: char| c.is_ascii_digit()) {
                    let end = line[at..].find(|c: char| !(c.is_ascii_digit() || c == '.')).map_or(line.len(), |e| at + e);
                    let replacement = ["0", "-1", "1e9", "1e-300", "3", "nan", "\"x\""][pick(rng, 7)];
                    lines[i] = format!("{}{replacement}{}", &line[..at], &line[end..]);
                }
            }
            // A name changed to another name of the file.
            6 | 7 => {
                let names = ["body.z", "wheel.z", "road", "tire", "suspension", "body.mass", "wheel", "body", "start", "x y"];
                let line = &lines[i];
                if let (Some(a), Some(b)) = (line.find('"'), line.rfind('"'))
                    && b > a
                {
                    lines[i] = format!("{}\"{}\"{}", &line[..a], names[pick(rng, names.len())], &line[b + 1..]);
                }
            }
            // A character dropped.
            _ => {
                let line = &lines[i];
                if !line.is_empty() {
                    let k = line.char_indices().nth(pick(rng, line.chars().count())).unwrap().0;
                    let mut l = line.clone();
                    l.remove(k);
                    lines[i] = l;
                }
            }
        }
    }
    lines.join("\n")
}

/// Runs a definition through what an FMU does: its modelDescription, an instance with its
/// parameters read back, a few steps under a moving road.
fn exercise(definition: &Definition) {
    let xml = model_description(definition);
    quick_xml::Reader::from_str(&xml).read_event().expect("well-formed XML");
    let table = &definition.table;
    let mut unit = definition.instantiate();
    for (v, slot) in table.slots.iter().enumerate() {
        if let Role::Parameter(_) = slot.role {
            let value = unit.real(slot.role);
            assert!(value.is_finite(), "{} = {value}", table.variables[v].name);
        }
    }
    let inputs = table.variables.iter().filter(|v| matches!(v.role, Role::Input(_))).count();
    for k in 0..20 {
        let changes: Vec<(Role, f64)> = (0..inputs).map(|i| (Role::Input(i), 0.01 * (k as f64 * 0.3 + i as f64).sin())).collect();
        unit.set_reals(&changes).expect("finite inputs");
        match unit.step(k as f64 * 0.01, 0.01) {
            Ok(()) => {}
            // Extreme mutated values may give a step the engine refuses: that must be an error.
            Err(e) => assert!(!e.to_string().is_empty()),
        }
    }
}

#[test]
fn mutated_model_files_become_fmus_or_refusals_never_panics() {
    let sources: Vec<String> = all_models()
        .into_iter()
        .map(|(_, m)| m.name)
        .map(|n| {
            ridefmu_core::models::text(&n)
                .map(str::to_string)
                .unwrap_or_else(|| std::fs::read_to_string(format!("{}/examples/models/{n}.toml", env!("CARGO_MANIFEST_DIR"))).unwrap())
        })
        .collect();
    // The mutants in order from one seed, then packaged and run on every core: the counts
    // are the same as one by one.
    let mut rng = Lcg(8_000_000_001);
    let mutants: Vec<String> = (0..10_000).map(|case| mutate(&sources[case % sources.len()], &mut rng)).collect();
    let outcomes: Vec<bool> = mutants
        .par_iter()
        .enumerate()
        .map(|(case, text)| {
            let outcome = catch_unwind(AssertUnwindSafe(|| match Definition::from_resource("mutant.toml", text) {
                Ok(definition) => {
                    exercise(&definition);
                    true
                }
                Err(Error::ModelFile(d)) => {
                    assert!(!d.message.is_empty() && d.line >= 1 && d.line <= text.lines().count().max(1) + 1, "{d:?}");
                    false
                }
                Err(other) => panic!("a refusal without a place: {other}"),
            }));
            outcome.unwrap_or_else(|_| panic!("case {case} panicked on:\n{text}"))
        })
        .collect();
    let accepted = outcomes.iter().filter(|&&a| a).count();
    let refused = outcomes.len() - accepted;
    println!("10000 mutated model files: {accepted} packaged and run, {refused} refused with a message");
    assert!(accepted > 500 && refused > 500, "the mutations should exercise both ways: {accepted} accepted, {refused} refused");
}
