//! `cargo bench --bench ride`: `ride` under white road velocity by the exact covariance
//! (wheelbase delays included; isotropic tracks' cross terms by quadrature) against the same ride by quadrature, per model and tracks
//! (time per full set of metrics, and the largest disagreement beside the two error
//! estimates).

use std::time::Instant;

use ridefmu_core::analysis::ride::{self, Ride, Rms};
use ridefmu_core::models;
use ridefmu_core::road::Tracks;

/// Median seconds of `runs` calls.
fn time(runs: usize, mut f: impl FnMut()) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn main() {
    println!(
        "{:<16} {:<12} {:>12} {:>12} {:>9} {:>12} {:>12}",
        "model", "tracks", "exact (s)", "quadr. (s)", "speed-up", "max |Δ|/rms", "max est."
    );
    let cases = [
        ("QuarterCar1DOF", Tracks::Independent),
        ("QuarterCar2DOF", Tracks::Independent),
        ("HalfCar", Tracks::Independent),
        ("BicycleCar", Tracks::Independent),
        ("FullCar", Tracks::Independent),
        ("FullCar", Tracks::Identical),
        ("HalfCar", Tracks::Isotropic { width: 1.45 }),
        ("FullCar", Tracks::Isotropic { width: 1.45 }),
    ];
    for (name, tracks) in cases {
        let model = &ride::with_driver(&models::load(name).unwrap(), 0.4, 0.35).unwrap();
        let p = model.defaults();
        let new = || Ride::new(model, &p, 256e-6, 20.0, tracks, (None, None)).unwrap();
        let exact = time(21, || drop(ride::metrics(model, &p, &new())));
        let quadrature = time(5, || drop(ride::metrics(model, &p, &new().by_quadrature())));
        let (a, b) = (ride::metrics(model, &p, &new()), ride::metrics(model, &p, &new().by_quadrature()));
        let (mut worst, mut estimate) = (0.0_f64, 0.0_f64);
        for (x, y) in a.iter().zip(&b) {
            for (x, y) in [(Some(x.rms), Some(y.rms)), (x.rms_wk, y.rms_wk)] {
                if let (Some(Rms::Finite { rms: x, relative_error: ex }), Some(Rms::Finite { rms: y, relative_error: ey })) = (x, y) {
                    worst = worst.max((x / y - 1.0).abs());
                    estimate = estimate.max(ex + ey);
                }
            }
        }
        let tracks = match tracks {
            Tracks::Independent => "independent",
            Tracks::Identical => "identical",
            Tracks::Isotropic { .. } => "isotropic",
        };
        println!(
            "{name:<16} {tracks:<12} {exact:>12.3e} {quadrature:>12.3e} {:>8.0}x {worst:>12.2e} {estimate:>12.2e}",
            quadrature / exact
        );
    }
}
