//! Nonlinear elements in model files: the forms the contract gives are read into their
//! parameters, and every mistake is refused at its place with what to change.

use ridefmu_core::error::Error;
use ridefmu_core::models::parse;

mod common;

const TIRE: &str = r#"
[[elements]]
name = "tire"
kind = "tire"
geometry = { "wheel.z" = 1 }
road = "road"
stiffness = 160000
"#;

fn with(elements: &str) -> String {
    format!("{}{TIRE}{elements}", common::quarter_car("Q"))
}

fn suspension(stiffness: &str, damping: &str) -> String {
    with(&format!(
        "[[elements]]\nname = \"suspension\"\nkind = \"suspension\"\ngeometry = {{ \"body.z\" = 1, \"wheel.z\" = -1 }}\nstiffness = {stiffness}\ndamping = {damping}\n"
    ))
}

/// The message of the refusal, with its line and column.
fn refused(text: &str) -> (String, usize, usize) {
    match parse("q.toml", text) {
        Err(Error::ModelFile(d)) => (d.message.clone(), d.line, d.column),
        Err(other) => panic!("not a diagnostic: {other}"),
        Ok(_) => panic!("accepted:\n{text}"),
    }
}

#[test]
fn the_contracts_forms_become_parameters() {
    let model = parse(
        "q.toml",
        &suspension("{ extension = [-0.08, 0.0, 0.08], force = [-2400, 0, 1600] }", "{ rebound = 3000, compression = 1000 }"),
    )
    .unwrap();
    for name in
        ["suspension.stiffness.force[1]", "suspension.stiffness.force[3]", "suspension.damping.rebound", "suspension.damping.compression"]
    {
        assert!(model.parameter(name).is_some(), "{name} missing");
    }
    assert!(model.parameter("suspension.stiffness.force[2]").is_none(), "the origin is no parameter");
    assert!(!model.is_linear());
    let table =
        parse("q.toml", &suspension("20000", "{ velocity = [-1.0, -0.1, 0.0, 0.1, 1.0], force = [-1500, -600, 0, 1500, 3500] }")).unwrap();
    assert_eq!(table.parameters[table.parameter("suspension.damping.force[5]").unwrap()].default, 3500.0);
}

#[test]
fn a_lift_off_tire_carries_its_share_of_the_weight() {
    let text = suspension("20000", "1500").replace("stiffness = 160000\n", "stiffness = 160000\nliftoff = true\n");
    let model = parse("q.toml", &text).unwrap();
    let load = model.parameters[model.parameter("tire.staticLoad").unwrap()].default;
    // One tire under both masses: all of the weight.
    let weight = 340.0 * 9.80665;
    assert!((load - weight).abs() <= 1e-9 * weight, "{load} vs {weight}");
    assert!(model.output("tire.contact").is_some());
}

#[test]
fn mistakes_are_refused_where_they_are() {
    let cases = [
        (suspension("20000", "{ velocity = [-1.0, 0.0, 1.0], force = [100, 0, 50] }"), "nondecreasing"),
        (suspension("{ extension = [-0.1, 0.0, 0.1], force = [-10, 5, 20] }", "0"), "must be 0"),
        (suspension("{ extension = [-0.1, 0.1], force = [-10, 20] }", "0"), "no point at extension 0"),
        (suspension("{ extension = [0.0, -0.1, 0.1], force = [0, -10, 20] }", "0"), "not strictly increasing"),
        (suspension("{ extension = [-0.1, 0.0, 0.1], force = [-10, 0, 0] }", "0"), "strictly increasing"),
        (suspension("20000", "{ rebound = 3000 }"), "not a characteristic"),
        (suspension("20000", "\"soft\""), "expected a number (N.s/m)"),
        (
            with(
                "[[elements]]\nname = \"stop\"\nkind = \"bumpstop\"\ngeometry = { \"body.z\" = 1, \"wheel.z\" = -1 }\nclearance = -0.01\nstiffness = 1e5\n",
            ),
            "not physical",
        ),
        (
            with(
                "[[elements]]\nname = \"s\"\nkind = \"suspension\"\ngeometry = { \"body.z\" = 1, \"wheel.z\" = -1 }\nstiffness = 1e4\nliftoff = true\n",
            ),
            "only a tire can leave the road",
        ),
        (
            with("[[elements]]\nname = \"stop\"\nkind = \"bumpstop\"\ngeometry = { \"body.z\" = 1, \"wheel.z\" = -1 }\nstiffness = 1e5\n"),
            "has no clearance",
        ),
    ];
    for (text, expected) in cases {
        let (message, line, column) = refused(&text);
        assert!(message.contains(expected), "{message:?} lacks {expected:?}");
        assert!(line > 18 && column > 0, "{message}: at {line}:{column}");
    }
}

#[test]
fn run_time_changes_that_break_a_table_are_refused_and_change_nothing() {
    use std::sync::Arc;
    let model = parse("q.toml", &suspension("20000", "{ velocity = [-1.0, 0.0, 1.0], force = [-1000, 0, 3000] }")).unwrap();
    let p = model.parameter("suspension.damping.force[1]").unwrap();
    let mut sim = ridefmu_core::simulator::Simulator::new(Arc::new(model));
    let message = sim.set_parameters(&[(p, 500.0)]).unwrap_err().to_string();
    assert!(message.contains("suspension.damping.force[1] = 500") && message.contains("nondecreasing"), "{message}");
    assert_eq!(sim.parameter(p), -1000.0);
}
