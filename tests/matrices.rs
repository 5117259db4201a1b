//! The generic assembly reproduces each model's reference matrices (tests/reference/<model>.toml:
//! the thesis' eq. 2.9–2.12, 2.18–2.20, 2.27–2.29, and the examples' equations written out by
//! hand), at random parameters with the Rayleigh term `α M + β K` on top of the physical
//! dampers and the tire's road term of eq. 2.12.

mod common;

use common::*;
use nalgebra::DMatrix;
use ridefmu_core::assembly::Mechanics;
use ridefmu_core::model::{Expr, Model};

/// A reference matrix (rows of expressions over parameter names) at parameters `p`.
fn matrix(model: &Model, reference: &toml::Table, key: &str, p: &[f64]) -> DMatrix<f64> {
    let rows = reference["matrices"][key].as_array().unwrap_or_else(|| panic!("{}: no matrix {key}", model.name));
    let values: Vec<Vec<f64>> = rows
        .iter()
        .map(|row| {
            row.as_array()
                .unwrap()
                .iter()
                .map(|cell| {
                    let text = cell.as_str().unwrap();
                    let expr = Expr::parse(text, &|n| model.parameter(n), &|n| format!("unknown parameter {n}"))
                        .unwrap_or_else(|e| panic!("{}: {key}: {text}: {}", model.name, e.message));
                    expr.value(p)
                })
                .collect()
        })
        .collect();
    DMatrix::from_fn(values.len(), values[0].len(), |i, j| values[i][j])
}

fn assert_close(what: &str, got: &DMatrix<f64>, expected: &DMatrix<f64>) {
    let scale = expected.amax().max(1.0);
    assert!((got - expected).amax() <= 1e-13 * scale, "{what}: assembled\n{got}differs from the reference\n{expected}");
}

#[test]
fn assembly_equals_every_models_reference_matrices() {
    let mut rng = Lcg(2009);
    for (name, model) in all_models() {
        let reference = reference(&name);
        for _ in 0..5 {
            // Defaults scaled by random factors, with every damper, Rayleigh and anti-roll bar on.
            let p: Vec<f64> = model
                .parameters
                .iter()
                .map(|q| {
                    let base = match q.name.as_str() {
                        n if n.ends_with(".damping") => 700.0,
                        "rayleigh.alpha" => 0.3,
                        n if n.ends_with(".stiffness") && q.default == 0.0 => 9000.0,
                        _ => q.default,
                    };
                    base * rng.between(0.5, 2.0)
                })
                .collect();
            let (alpha, beta) = (p[model.alpha], p[model.beta]);
            let mech = Mechanics::assemble(&model, &p);
            let m = matrix(&model, &reference, "mass", &p);
            let k = matrix(&model, &reference, "stiffness", &p);
            let road_k = matrix(&model, &reference, "road_stiffness", &p);
            assert_close(&format!("{name} M"), &DMatrix::from_diagonal(&mech.mass), &m);
            assert_close(&format!("{name} K"), &mech.stiffness, &k);
            assert_close(&format!("{name} C"), &mech.damping, &(matrix(&model, &reference, "damping", &p) + &m * alpha + &k * beta));
            assert_close(&format!("{name} K_r"), &mech.road_stiffness, &road_k);
            assert_close(&format!("{name} C_r"), &mech.road_damping, &(matrix(&model, &reference, "road_damping", &p) + road_k * beta));
        }
    }
}

#[test]
fn every_unit_has_reference_data() {
    for definition in ridefmu_runtime::fmu::Definition::shipped() {
        reference(definition.name());
    }
}

#[test]
fn defaults_are_the_thesis_numerical_examples() {
    let expect = |model: &str, values: &[(&str, f64)]| {
        let spec = &ridefmu_core::models::load(model).unwrap();
        for (name, value) in values {
            assert_eq!(spec.defaults()[spec.parameter(name).unwrap()], *value, "{model} {name}");
        }
    };
    expect(
        "QuarterCar2DOF",
        &[
            ("body.mass", 1085.0 / 4.0),
            ("wheel.mass", 40.0),
            ("suspension.stiffness", 10000.0),
            ("tire.stiffness", 150000.0),
            ("rayleigh.alpha", 0.0),
            ("rayleigh.beta", 0.08),
        ],
    );
    expect(
        "BicycleCar",
        &[
            ("body.mass", 1085.0 / 2.0),
            ("body.pitchInertia", 1100.0),
            ("front.distance", 1.4),
            ("rear.distance", 1.47),
            ("rear.suspension.stiffness", 10000.0),
            ("front.tire.stiffness", 150000.0),
        ],
    );
    // Jazar's full-car example (interface contract, "FullCar").
    expect(
        "FullCar",
        &[
            ("body.mass", 840.0),
            ("body.pitchInertia", 1100.0),
            ("body.rollInertia", 820.0),
            ("front.distance", 1.4),
            ("rear.distance", 1.47),
            ("left.distance", 0.7),
            ("right.distance", 0.75),
            ("front.left.wheel.mass", 53.0),
            ("rear.right.wheel.mass", 76.0),
            ("front.right.suspension.stiffness", 10000.0),
            ("rear.left.suspension.stiffness", 13000.0),
            ("rear.right.suspension.damping", 5000.0),
            ("front.left.tire.stiffness", 200000.0),
            ("rear.right.tire.damping", 0.0),
            ("front.antiroll.stiffness", 10000.0),
            ("rear.antiroll.stiffness", 0.0),
            ("rayleigh.alpha", 0.0),
            ("rayleigh.beta", 0.0),
        ],
    );
    expect(
        "HalfCar",
        &[
            ("body.mass", 1085.0 / 2.0),
            ("body.rollInertia", 820.0),
            ("left.distance", 0.7),
            ("right.distance", 0.75),
            ("antiroll.stiffness", 0.0),
            ("right.tire.stiffness", 150000.0),
        ],
    );
}
