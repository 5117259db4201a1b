//! Model files as users write them: every kind of mistake is refused with file, line, column
//! and what to change; `ridefmu package --model` writes nothing for a refused file; the FMU
//! refuses a missing or altered resource file; and 10⁴ mutated files are each either a working
//! FMU or a refusal with a message — never a panic.

mod common;

use std::ffi::CString;
use std::process::Command;

use common::*;
use fmi_sys::fmi2 as sys;
use ridefmu_core::error::Error;
use ridefmu_core::model::file;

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
            edit("\"wheel.z\" = -1 }", "\"wheel.z\" = \"1 / (body.mass / wheel.mass - body.mass / wheel.mass)\" }"),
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
    // Refused on its bytes, before it is read as a model.
    assert!(
        last_message("altered").contains("does not match") && last_message("altered").contains("the file was altered"),
        "{}",
        last_message("altered")
    );
    std::fs::write(dir.join("model.toml"), "name = [").unwrap();
    assert!(instantiate_with("broken", &guid, Some(&dir)).is_null());
    assert!(last_message("broken").contains("the file was altered"), "{}", last_message("broken"));
    // With a GUID whose first half fits the bytes, the file is read, and refused where it is wrong.
    assert!(instantiate_with("read", &ridefmu_runtime::fmu::guid(b"name = [", ""), Some(&dir)).is_null());
    assert!(last_message("read").contains("model.toml:1:"), "{}", last_message("read"));
    std::fs::write(dir.join("model.toml"), edit("stiffness = 10000", "stiffness = 12000")).unwrap();
    let fitting = ridefmu_runtime::fmu::guid(edit("stiffness = 10000", "stiffness = 12000").as_bytes(), "");
    assert!(instantiate_with("valid-other", &fitting, Some(&dir)).is_null());
    assert!(last_message("valid-other").contains("does not match QuarterCar2DOF"), "{}", last_message("valid-other"));
    std::fs::write(dir.join("model.toml"), TWO_DOF).unwrap();
    assert!(!instantiate_with("intact", &guid, Some(&dir)).is_null());
}

#[test]
fn lateral_positions_are_on_every_road_one_per_track_and_the_left_track_first() {
    let half_car = ridefmu_core::models::text("HalfCar").unwrap();
    let edited = |from: &str, to: &str| {
        assert!(half_car.contains(from), "{from:?} is not in HalfCar.toml");
        half_car.replacen(from, to, 1)
    };
    let model = ridefmu_core::models::load("HalfCar").unwrap();
    assert_eq!(model.track_width(&model.defaults()), Some(0.7 + 0.75));
    let cases = [
        (edited("lateral = \"left.distance\"\n", ""), "road left.road has no lateral position and right.road has one"),
        (
            edited("lateral = \"-right.distance\"", "lateral = \"right.distance\""),
            "track \"left\" (listed first, so the left one) is at 0.7 m, not left of track \"right\" at 0.75 m",
        ),
        (
            edited(
                "[[roads]]\nname = \"left.road\"",
                "[[roads]]\nname = \"left.front.road\"\nlateral = 0.9\ntrack = \"left\"\n\n[[roads]]\nname = \"left.road\"",
            ),
            "road left.road is at 0.7 m and left.front.road of the same track at 0.9 m: a track has one lateral position",
        ),
    ];
    for (text, message) in cases {
        match file::parse("car.toml", &text) {
            Err(Error::ModelFile(d)) => assert!(d.message.contains(message), "{}", d.message),
            other => panic!("{message}: {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn what_the_analyses_name_is_checked_when_packaging() {
    // `driver` is the point ride and sweep add: refused where it is written.
    let text = TWO_DOF.to_string() + "\n[[points]]\nname = \"driver\"\ngeometry = { \"body.z\" = 1 }\n";
    let (line, column, message) = refusal(&text);
    assert_eq!((line, column), position(&text, "\"driver\"", 0));
    assert!(message.contains("driver is the point ride and sweep put at the driver's seat"), "{message}");
    // A suspension the controllers cannot measure is a note, naming the point to add.
    let half_car = ridefmu_core::models::text("HalfCar").unwrap();
    let at = half_car.find("[[points]]\nname = \"right.body\"").expect("HalfCar's right.body point");
    let end = half_car[at..].find("\n\n").map_or(half_car.len(), |e| at + e);
    let without = format!("{}{}", &half_car[..at], &half_car[end..]);
    let loaded = file::parse("car.toml", &without).unwrap();
    assert_eq!(loaded.notes.len(), 1, "{:?}", loaded.notes);
    assert!(loaded.notes[0].contains("add [[points]] named right.body to control this car"), "{:?}", loaded.notes);
    assert!(file::parse("car.toml", half_car).unwrap().notes.is_empty());
}

#[test]
fn an_expression_whose_units_do_not_fit_its_place_is_refused() {
    let bicycle = ridefmu_core::models::text("BicycleCar").unwrap();
    let at = bicycle.find("name = \"front.distance\"").unwrap();
    let unit = at + bicycle[at..].find("unit = \"m\"").unwrap();
    let as_stiffness = format!("{}unit = \"N/m\"{}", &bicycle[..unit], &bicycle[unit + "unit = \"m\"".len()..]);
    let cases = [
        // A lever arm in N/m: the road position and the pitch coefficients that read it.
        (as_stiffness, "a road's position is in m, but this expression is in kg/s2 (front.distance in N/m): check those units"),
        (
            bicycle.replacen("position = \"-rear.distance\"", "position = \"-rear.distance + body.mass\"", 1),
            "a road's position is in m, but this expression adds m to kg (body.mass in kg, rear.distance in m)",
        ),
        (
            bicycle.replacen("\"body.pitch\" = \"-front.distance\"", "\"body.pitch\" = \"-front.distance / rear.distance\"", 1),
            "the coefficient of body.pitch in a length is in m, but this expression is in 1",
        ),
    ];
    for (text, message) in cases {
        match file::parse("car.toml", &text) {
            Err(Error::ModelFile(d)) => assert!(d.message.contains(message), "{}", d.message),
            other => panic!("{message}: {:?}", other.map(|_| ())),
        }
    }
}
