//! `cargo bench --bench structure`: what packaging a large model costs besides its build and
//! its archive — finding which variables depend on which, and writing both editions'
//! modelDescriptions — for chains of masses (`ridefmu_core::models::chain`) and the example
//! nonlinear full car, with the number of probing steps (an instance made, or one parameter's
//! matrices formed), as the tool keeps freed memory (`cli::keep_freed_memory`).

use std::time::Instant;

use ridefmu_runtime::fmu::Definition;
use ridefmu_runtime::fmu::structure;
use ridefmu_runtime::{fmi2, fmi3};

/// Median seconds of `runs` runs, each on a fresh definition (which keeps what it found).
fn time(runs: usize, file: &str, text: &str) -> f64 {
    let mut times: Vec<f64> = (0..runs)
        .map(|_| {
            let start = Instant::now();
            let definition = Definition::from_resource(file, text).expect("a valid model file");
            fmi2::description::model_description(&definition).expect("described");
            fmi3::description::model_description(&definition).expect("described");
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[runs / 2]
}

fn main() {
    // As the tool runs them (see the function).
    ridefmu::cli::keep_freed_memory();
    let full_car = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/models/FullCarNonlinear.toml"))
        .expect("the example model file");
    let mut cases: Vec<(String, String)> = [50, 100, 200].map(|n| (format!("chain of {n} masses"), ridefmu_core::models::chain(n))).into();
    cases.push(("FullCarNonlinear".into(), full_car));
    println!("{:<22} {:>10} {:>8} {:>12}", "model", "parameters", "steps", "described (s)");
    for (name, text) in &cases {
        let definition = Definition::from_resource("bench.toml", text).expect("a valid model file");
        let parameters = definition.model().map_or(0, |m| m.parameters.len());
        println!("{name:<22} {parameters:>10} {:>8} {:>12.3}", structure::probes(&definition), time(3, "bench.toml", text));
    }
}
