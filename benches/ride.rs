//! `cargo bench --bench ride`: `ride` under white road velocity by the exact covariance
//! (wheelbase delays included; isotropic tracks' cross terms by quadrature) against the same
//! ride by quadrature, per model and tracks (time per full set of metrics, and the largest
//! disagreement beside the two error estimates); then one design over ISO 8608's band, per
//! model and tracks, against the quarter car's, and what a million such designs take on this
//! machine's cores.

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
    white();
    band();
}

fn white() {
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
        let tracks = tracks_name(tracks);
        println!(
            "{name:<16} {tracks:<12} {exact:>12.3e} {quadrature:>12.3e} {:>8.0}x {worst:>12.2e} {estimate:>12.2e}",
            quadrature / exact
        );
    }
}

/// One design's full set of metrics over ISO 8608's band at 80 km/h on class C (the sweep's
/// work per design), its cost against the quarter car's, and the largest error estimate.
fn band() {
    let speed = 80.0 / 3.6;
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("\nISO 8608's band at {speed:.2} m/s, one design (Ride::new and every metric), {cores} cores");
    println!("{:<16} {:<12} {:>12} {:>12} {:>16} {:>12}", "model", "tracks", "design (s)", "x quarter", "1e6 designs (min)", "max est.");
    let cases = [
        ("QuarterCar2DOF", Tracks::Independent),
        ("BicycleCar", Tracks::Independent),
        ("HalfCar", Tracks::Isotropic { width: 1.45 }),
        ("FullCar", Tracks::Independent),
        ("FullCar", Tracks::Identical),
        ("FullCar", Tracks::Isotropic { width: 1.45 }),
    ];
    let mut quarter = None;
    for (name, tracks) in cases {
        let model = &ride::with_driver(&models::load(name).unwrap(), 0.4, 0.35).unwrap();
        let p = model.defaults();
        let band = ride::iso_band(speed);
        let design = || ride::metrics(model, &p, &Ride::new(model, &p, 256e-6, speed, tracks, (Some(band.0), Some(band.1))).unwrap());
        let seconds = time(51, || drop(design()));
        let quarter = *quarter.get_or_insert(seconds);
        let estimate = design()
            .iter()
            .flat_map(|m| [Some(m.rms), m.rms_wk])
            .filter_map(|r| match r {
                Some(Rms::Finite { relative_error, .. }) => Some(relative_error),
                _ => None,
            })
            .fold(0.0, f64::max);
        let tracks = tracks_name(tracks);
        println!(
            "{name:<16} {tracks:<12} {seconds:>12.3e} {:>12.1} {:>16.1} {estimate:>12.2e}",
            seconds / quarter,
            seconds * 1e6 / cores as f64 / 60.0
        );
    }
}

fn tracks_name(tracks: Tracks) -> &'static str {
    match tracks {
        Tracks::Independent => "independent",
        Tracks::Identical => "identical",
        Tracks::Isotropic { .. } => "isotropic",
    }
}
