//! Section 6: what a nonlinear model's step costs through the C ABI, beside its linear twin
//! (the model made linear: a shipped model or `--model` file with the nonlinear one's
//! linearization as its state space): a step that crosses no breakpoint (the car at rest in its static position,
//! which takes the same path as any step that a bound proves whole), and the steps of a road
//! whose crossings are counted by a simulator of the same model run alongside.

use std::sync::Arc;

use crate::loader::Fmu;
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::simulator::Simulator;
use ridefmu_runtime::fmu::RESOURCE_FILE;
use serde_json::{Value, json};

use super::{STEP, Stats, Stepping, interleaved, road_table, timed};

/// A packaged FMU and the model it carries.
struct Packaged {
    fmu: Fmu,
    model: Arc<Model>,
}

impl Packaged {
    fn open(fmu_dir: &std::path::Path, name: &str) -> Result<Packaged> {
        let fmu = Fmu::open(&fmu_dir.join(format!("{name}.fmu")))?;
        let model = Arc::new(models::parse(RESOURCE_FILE, &fmu.resource(RESOURCE_FILE)?)?);
        Ok(Packaged { fmu, model })
    }
}

/// Whether `linear` is `nonlinear` made linear: the same `A` and `B` as its linearization.
fn twins(nonlinear: &Model, linear: &Model) -> bool {
    let (a, b) = (StateSpace::new(nonlinear, &nonlinear.defaults()), StateSpace::new(linear, &linear.defaults()));
    linear.is_linear() && a.a == b.a && a.b == b.b
}

/// The share of the road table's steps (cycled as the benchmark feeds it, from rest) that
/// cross a breakpoint: steps after which the region differs from where the step began.
fn crossing_share(model: &Arc<Model>, table: &[Vec<f64>], steps: usize) -> Result<f64> {
    let mut sim = Simulator::new(model.clone());
    let mut crossed = 0;
    for u in table.iter().cycle().take(steps) {
        for (i, v) in u.iter().enumerate() {
            sim.set_input(i, *v)?;
        }
        let before = sim.snapshot().region;
        sim.step(STEP)?;
        crossed += usize::from(sim.snapshot().region != before);
    }
    Ok(crossed as f64 / steps as f64)
}

/// Section 6 for the nonlinear models among `names`, each beside its twin among them.
pub(super) fn section(fmu_dir: &std::path::Path, names: &[String], repetitions: usize, iterations: usize) -> Result<Vec<Value>> {
    println!("\n6. Nonlinear stepping through the C ABI (the cycle of section 1), ns per cycle, beside the linear twin (the model");
    println!("   made linear, a shipped model or --model file): held at rest (no crossing: every step proved whole at once) and");
    println!("   on the road table of section 1, whose share of crossing steps a simulator of the model counts; per crossing");
    println!("   step, the excess");
    let packaged: Vec<Packaged> = names.iter().map(|n| Packaged::open(fmu_dir, n)).collect::<Result<_>>()?;
    let mut rows = Vec::new();
    for nonlinear in packaged.iter().filter(|p| !p.model.is_linear()) {
        let twin = packaged.iter().find(|p| twins(&nonlinear.model, &p.model));
        let m = nonlinear.model.inputs.len();
        let (rest, table) = (vec![vec![0.0; m]], road_table(m));
        let share = crossing_share(&nonlinear.model, &table, iterations)?;
        let mut at_rest = Stepping::new(&nonlinear.fmu, &nonlinear.model)?;
        let mut on_road = Stepping::new(&nonlinear.fmu, &nonlinear.model)?;
        let mut twin_stepping = twin.map(|t| Stepping::new(&t.fmu, &t.model)).transpose()?;
        let mut works: Vec<&mut dyn FnMut(usize)> = Vec::new();
        let mut rest_work = timed(&mut at_rest, &rest);
        let mut road_work = timed(&mut on_road, &table);
        works.push(&mut rest_work);
        works.push(&mut road_work);
        let mut twin_work = twin_stepping.as_mut().map(|t| timed(t, &table));
        if let Some(w) = twin_work.as_mut() {
            works.push(w);
        }
        let runs = interleaved(repetitions, iterations, &mut works);
        let [rest_ns, road_ns] = [Stats::of(runs[0].clone()), Stats::of(runs[1].clone())];
        let twin_ns = runs.get(2).map(|r| Stats::of(r.clone()));
        let per_crossing = (share > 0.0).then(|| (road_ns.median - (1.0 - share) * rest_ns.median) / share);
        let ratio = twin_ns.as_ref().map(|t| rest_ns.median / t.median);
        println!(
            "{:<20} at rest {:>7.1} [{:.1}-{:.1}]  road {:>7.1} [{:.1}-{:.1}] ({:.2} % crossing steps, {} per crossing step)",
            nonlinear.model.name,
            rest_ns.median,
            rest_ns.low,
            rest_ns.high,
            road_ns.median,
            road_ns.low,
            road_ns.high,
            100.0 * share,
            per_crossing.map_or("-".into(), |c| format!("{c:.0}")),
        );
        match (&twin, &twin_ns) {
            (Some(t), Some(ns)) => println!(
                "{:<20} twin {} {:>7.1} [{:.1}-{:.1}]: no crossing at {:.2} times the twin's cycle",
                "",
                t.model.name,
                ns.median,
                ns.low,
                ns.high,
                ratio.unwrap_or(f64::NAN)
            ),
            _ => println!("{:<20} no linear twin among the shipped models and --model files", ""),
        }
        rows.push(json!({
            "model": nonlinear.model.name,
            "twin": twin.map(|t| t.model.name.clone()),
            "at_rest_ns": rest_ns.json(),
            "road_ns": road_ns.json(),
            "twin_ns": twin_ns.as_ref().map(Stats::json),
            "crossing_share": share,
            "per_crossing_step_ns": per_crossing,
            "no_crossing_over_twin": ratio,
        }));
    }
    Ok(rows)
}
