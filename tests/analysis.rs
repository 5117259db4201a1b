//! The analyses against independent references: ISO 2631-1's tabulated Wk weighting, the
//! wheelbase-filter zeros of a symmetric bicycle car, the statics of the wheel loads, and which
//! outputs a road of waviness 2 leaves without an RMS.

use ridefmu_core::analysis::ride::{self, GRAVITY, Ride, Rms};
use ridefmu_core::analysis::weighting::{comfort, wk};
use ridefmu_core::model::Model;
use ridefmu_core::models;

/// ISO 2631-1:1997 Table 3, Wk weighting factors at the one-third-octave band centres.
const TABLE_3: [(f64, f64); 23] = [
    (0.5, 0.418),
    (0.63, 0.459),
    (0.8, 0.477),
    (1.0, 0.482),
    (1.25, 0.484),
    (1.6, 0.494),
    (2.0, 0.531),
    (2.5, 0.631),
    (3.15, 0.804),
    (4.0, 0.967),
    (5.0, 1.039),
    (6.3, 1.054),
    (8.0, 1.036),
    (10.0, 0.988),
    (12.5, 0.902),
    (16.0, 0.768),
    (20.0, 0.636),
    (25.0, 0.513),
    (31.5, 0.405),
    (40.0, 0.314),
    (50.0, 0.246),
    (63.0, 0.186),
    (80.0, 0.132),
];

#[test]
fn wk_matches_iso_2631_table_3() {
    for (f, factor) in TABLE_3 {
        // The table prints three decimals at the nominal band centres; two of its entries
        // (1.25 and 16 Hz) are one unit in the last digit below the rounded filter value, so
        // the bound is one unit in that digit.
        let gain = wk(f).norm();
        assert!((gain - factor).abs() < 0.001, "Wk({f} Hz) = {gain:.5}, table {factor}");
    }
}

#[test]
fn comfort_bands_follow_annex_c() {
    assert_eq!(comfort(0.2), "not uncomfortable");
    assert_eq!(comfort(0.4), "a little uncomfortable");
    assert_eq!(comfort(0.55), "a little uncomfortable to fairly uncomfortable");
    assert_eq!(comfort(1.4), "uncomfortable to very uncomfortable");
    assert_eq!(comfort(3.0), "extremely uncomfortable");
}

fn symmetric_bicycle() -> (Model, Vec<f64>) {
    let spec = models::load("BicycleCar").unwrap();
    let mut p = spec.defaults();
    p[spec.parameter("rear.distance").unwrap()] = 1.4;
    p[spec.parameter("body.pitchInertia").unwrap()] = 1000.0;
    (spec, p)
}

#[test]
fn wheelbase_filter_zeros_of_a_symmetric_bicycle_car() {
    let (spec, p) = symmetric_bicycle();
    let spec = &spec;
    let speed = 20.0;
    let l = 2.8;
    let ride = Ride::new(spec, &p, 256e-6, speed, ridefmu_core::road::Tracks::Independent, (None, None)).unwrap();
    let output = |name: &str| spec.outputs.iter().position(|o| o.name == name).unwrap();
    let (bounce, pitch) = (output("body.a"), output("body.pitchAcc"));
    // Bounce sees (front + rear) / 2: zero where the delay l/v is half a period; pitch sees
    // the difference: zero where it is a whole period.
    for k in 0..4 {
        for (o, f) in [(bounce, (2 * k + 1) as f64 * speed / (2.0 * l)), (pitch, (k + 1) as f64 * speed / l)] {
            // 5 % away the wheelbase filter alone is |1 ± e^{-i 0.05 π}|² ≈ 0.025 of its peak;
            // at the zero only the roundoff of the two wheels' transfer functions is left.
            let at = ride.psd(o, f, false);
            let near = ride.psd(o, f * 1.05, false).max(ride.psd(o, f * 0.95, false));
            assert!(at <= 1e-10 * near, "{} at {f:.4} Hz: {at:e} vs {near:e} nearby", spec.outputs[o].name);
        }
        // And not at the other family: there the two wheels add up.
        let f = (k + 1) as f64 * speed / l;
        assert!(ride.psd(bounce, f, false) > 1e-6 * ride.psd(bounce, f * 1.05, false));
    }
}

#[test]
fn static_wheel_loads_follow_the_lever_rule() {
    let qc = &models::load("QuarterCar2DOF").unwrap();
    let loads = ride::static_loads(qc, &qc.defaults());
    assert_eq!(loads.len(), 1);
    assert!((loads[0].1 - (271.25 + 40.0) * GRAVITY).abs() < 1e-9);
    let bc = &models::load("BicycleCar").unwrap();
    let loads = ride::static_loads(bc, &bc.defaults());
    let (m, a1, a2) = (542.5, 1.4, 1.47);
    assert!((loads[0].1 - (m * a2 / (a1 + a2) + 40.0) * GRAVITY).abs() < 1e-8);
    assert!((loads[1].1 - (m * a1 / (a1 + a2) + 40.0) * GRAVITY).abs() < 1e-8);
    let hc = &models::load("HalfCar").unwrap();
    let loads = ride::static_loads(hc, &hc.defaults());
    let (b1, b2) = (0.7, 0.75);
    assert!((loads[0].1 - (m * b2 / (b1 + b2) + 40.0) * GRAVITY).abs() < 1e-8);
    assert!((loads[1].1 - (m * b1 / (b1 + b2) + 40.0) * GRAVITY).abs() < 1e-8);
    // The thesis' anti-roll bar is a torsional spring from the body to the ground: it takes
    // a share of the static moment, but the wheels still carry the whole weight.
    let mut p = hc.defaults();
    p[hc.parameter("antiroll.stiffness").unwrap()] = 10000.0;
    let total: f64 = ride::static_loads(hc, &p).iter().map(|l| l.1).sum();
    assert!((total - (m + 80.0) * GRAVITY).abs() < 1e-8);
}

#[test]
fn outputs_that_follow_a_road_of_waviness_two_have_no_rms() {
    let output = |model: &Model, name: &str| model.outputs.iter().position(|o| o.name == name).unwrap();
    let qc = &models::load("QuarterCar2DOF").unwrap();
    let ride = Ride::new(qc, &qc.defaults(), 256e-6, 20.0, ridefmu_core::road::Tracks::Independent, (None, None)).unwrap();
    // The body follows the road's elevation, a random walk along a road of waviness 2; the
    // suspension's deflection does not.
    assert!(matches!(ride.rms(output(qc, "body.z"), false), Rms::Unbounded));
    assert!(matches!(ride.rms(output(qc, "suspension.deflection"), false), Rms::Finite { .. }));
    // The thesis' anti-roll bar holds the half car's roll to the ground: a rise of one track
    // alone rolls the body against it and deflects the suspensions, so on independent tracks
    // the deflections follow the road; on one coherent profile nothing rolls.
    let hc = &models::load("HalfCar").unwrap();
    let mut p = hc.defaults();
    p[hc.parameter("antiroll.stiffness").unwrap()] = 10000.0;
    let deflection = output(hc, "left.suspension.deflection");
    let independent = Ride::new(hc, &p, 256e-6, 20.0, ridefmu_core::road::Tracks::Independent, (None, None)).unwrap();
    assert!(matches!(independent.rms(deflection, false), Rms::Unbounded));
    let coherent = Ride::new(hc, &p, 256e-6, 20.0, ridefmu_core::road::Tracks::Identical, (None, None)).unwrap();
    assert!(matches!(coherent.rms(deflection, false), Rms::Finite { .. }));
}

/// Under white road velocity every car on independent or identical tracks is a finite system
/// driven by white noise and its delayed copies (the bicycle and full cars' rear wheels), and
/// `ride` takes its exact covariance, Wk's states appended; on isotropic tracks, each track's,
/// their cross terms by quadrature. (The full car is checked against
/// scipy's integral of its cross spectra in tests/python/test_full_car.py instead: there the
/// quadrature misses its own estimate, by 2.5e-8 against 2.6e-9 on a suspension's warp, where
/// the closed form and scipy agree to 1e-15.) The same ride by quadrature must agree with it
/// within the two error estimates (each doubled, an estimate being an estimate), on every
/// metric, at the defaults and at parameters scaled by factors in [0.5, 2).
#[test]
fn the_exact_covariance_agrees_with_quadrature() {
    use ridefmu_core::road::Tracks;
    let mut state: u64 = 2631;
    let mut factor = || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        0.5 + 1.5 * ((state >> 11) as f64 / (1u64 << 53) as f64)
    };
    for (name, tracks) in [
        ("QuarterCar1DOF", Tracks::Independent),
        ("QuarterCar2DOF", Tracks::Independent),
        ("HalfCar", Tracks::Independent),
        ("HalfCar", Tracks::Identical),
        ("HalfCar", Tracks::Isotropic { width: 1.45 }),
        ("BicycleCar", Tracks::Independent),
    ] {
        let model = &ride::with_driver(&models::load(name).unwrap(), 0.4, 0.35).unwrap();
        for case in 0..3 {
            let mut p = model.defaults();
            if case > 0 {
                p.iter_mut().filter(|v| **v > 0.0).for_each(|v| *v *= factor());
            }
            let exact = Ride::new(model, &p, 256e-6, 20.0, tracks, (None, None)).unwrap();
            assert!(exact.method().starts_with("exact"), "{name}");
            let quadrature = Ride::new(model, &p, 256e-6, 20.0, tracks, (None, None)).unwrap().by_quadrature();
            assert!(quadrature.method().starts_with("adaptive"), "{name}");
            for (a, b) in ride::metrics(model, &p, &exact).iter().zip(ride::metrics(model, &p, &quadrature)) {
                for (x, y) in [(Some(a.rms), Some(b.rms)), (a.rms_wk, b.rms_wk)] {
                    match (x, y) {
                        (Some(Rms::Finite { rms: x, relative_error: ex }), Some(Rms::Finite { rms: y, relative_error: ey })) => {
                            let agree = (x / y - 1.0).abs() <= 2.0 * (ex + ey);
                            assert!(agree, "{name} case {case} {}: {x} exact, {y} by quadrature (±{ey})", a.name);
                        }
                        (Some(Rms::Unbounded), Some(Rms::Unbounded)) | (None, None) => {}
                        other => panic!("{name} {}: {other:?}", a.name),
                    }
                }
            }
        }
    }
    // A band leaves the quadrature; tracks partly coherent the cross terms to it.
    let method = |m: &Model, tracks, band| Ride::new(m, &m.defaults(), 256e-6, 20.0, tracks, band).unwrap().method();
    assert!(method(&models::load("QuarterCar2DOF").unwrap(), Tracks::Independent, (None, Some(40.0))).starts_with("adaptive"));
    let full = &models::load("FullCar").unwrap();
    assert!(method(full, Tracks::Isotropic { width: 1.45 }, (None, None)).contains("the isotropic tracks' cross terms by adaptive"));
    assert!(method(full, Tracks::Isotropic { width: 1.45 }, (None, Some(40.0))).starts_with("adaptive"));
}
