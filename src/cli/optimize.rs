//! `ridefmu optimize`: the design that minimizes one ride criterion with others held under
//! limits, over ranges of parameters.

use std::time::Instant;

use crate::args;
use crate::output::{print_json, sci};
use clap::Args;
use ridefmu_core::analysis::optimize::{self, Criterion, Problem, TOLERANCE};
use ridefmu_core::analysis::ride;
use ridefmu_core::analysis::sweep::{self, Setting};
use ridefmu_core::error::{Error, Result};
use serde_json::{Map, Value, json};

use super::shared::{Common, ModelArgs, RoadArgs, SeatArg};
use super::sweep::range;

#[derive(Args)]
pub struct OptimizeArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    seat: SeatArg,
    /// The criterion to minimize: comfort (Wk RMS at the driver), holding (the largest tire
    /// load RMS), travel (the largest suspension deflection RMS), or a metric column of
    /// `sweep --out` (driver.a.rms_wk, front.left.tire.force.rms, tire.force.liftoff_probability…).
    #[arg(long, value_name = "CRITERION", default_value = "comfort")]
    minimize: String,
    /// An upper limit on a criterion (repeatable): --subject-to holding<=800 --subject-to travel<=0.012.
    #[arg(long = "subject-to", value_name = "CRITERION<=LIMIT")]
    subject_to: Vec<String>,
    /// A parameter and its range (repeatable, at least one), as sweep's --vary: a `*` ties every
    /// parameter it matches.
    #[arg(long, value_name = "NAME=LOW..HIGH", required = true)]
    vary: Vec<String>,
    /// The most designs COBYLA evaluates after the starting sample.
    #[arg(long, default_value_t = 2000)]
    max_evaluations: usize,
    /// Seed of the starting sample (a Latin hypercube of 16 designs per range).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    #[command(flatten)]
    common: Common,
}

impl OptimizeArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.on_road("optimize")?;
        let parameters = self.common.parameters(&chosen.model)?;
        let road = self.road.road(chosen.model.track_width(&parameters))?;
        let model = self.seat.on(&chosen.model)?;
        let gd = ride::road_class(&road.class)
            .map_err(|e| Error::Invalid(format!("{e} (optimize drives one road class; sweep takes several)")))?;
        let mut names = Vec::new();
        let (mut settings, mut ranges) = (Vec::new(), Vec::new());
        for text in &self.vary {
            let (name, setting, vary) = range(&model, text)?;
            let Setting::Parameters(indices) = &setting else {
                return Err(Error::Invalid(format!("--vary {text:?}: optimize varies the car's parameters; give the speed with --speed")));
            };
            for &i in indices {
                let p = &model.parameters[i];
                if let Some(end) = [vary.low, vary.high].into_iter().find(|v| !p.bound.admits(*v)) {
                    return Err(Error::Invalid(format!("--vary {text:?}: {} = {end} is outside {}", p.name, p.bound.describe())));
                }
            }
            names.push(name);
            settings.push(setting);
            ranges.push(vary);
        }
        let band = (road.min_frequency, road.max_frequency);
        let on = sweep::Road { gd, speed: road.speed, tracks: road.tracks, band, iso_ends: road.iso_ends };
        // The base design's metrics name the criteria there are.
        let base = sweep::evaluate_one(&model, &parameters, &[], &[], on)?;
        let objective = Criterion::named(&self.minimize, &base)?;
        let limits = self.subject_to.iter().map(|text| limit(text, &base)).collect::<Result<Vec<_>>>()?;
        let problem = Problem {
            model: &model,
            base: &parameters,
            settings,
            ranges,
            road: on,
            objective,
            limits,
            most_evaluations: self.max_evaluations,
        };
        let started = Instant::now();
        let optimum = optimize::optimize(&problem, self.seed)?;
        let elapsed = started.elapsed().as_secs_f64();
        if self.common.json {
            print_json(&to_json(&names, (&self.minimize, &self.subject_to), &problem, &optimum, elapsed));
            return Ok(());
        }
        if let Some(note) = args::linearization(&model, "every design", "`ridefmu simulate` runs the model itself") {
            println!("{note}");
        }
        let limits: Vec<String> = self.subject_to.iter().map(|t| t.replace(' ', "")).collect();
        let subject = if limits.is_empty() { String::new() } else { format!(" subject to {}", limits.join(", ")) };
        println!("{} of {} minimized{subject}, over {}{}", self.minimize, model.name, road.band(), road.tracks_phrase(&model));
        let verdict = if optimum.feasible { "every limit holds" } else { "NO design found within the limits: the least violation" };
        println!("{verdict}; {} designs evaluated in {elapsed:.2} s (COBYLA: {})", optimum.evaluations, optimum.status);
        for (name, value) in names.iter().zip(&optimum.design) {
            println!("  {name:<32} {}", sci(*value, 6));
        }
        println!("  {:<32} {}  (minimized)", self.minimize, sci(optimum.objective, 6));
        for ((text, (_, limit)), value) in self.subject_to.iter().zip(&problem.limits).zip(&optimum.limited) {
            let name = text.split_once("<=").map_or(text.as_str(), |(n, _)| n.trim());
            let state = if *value > limit * (1.0 + TOLERANCE) {
                "broken"
            } else if *value >= limit * (1.0 - 1e3 * TOLERANCE) {
                "active"
            } else {
                "holds"
            };
            println!("  {name:<32} {}  ≤ {} ({state})", sci(*value, 6), sci(*limit, 6));
        }
        Ok(())
    }
}

/// `CRITERION<=LIMIT`, the limit positive (every criterion is an RMS or a probability).
fn limit(text: &str, metrics: &[ride::Metric]) -> Result<(Criterion, f64)> {
    let bad = || Error::Invalid(format!("--subject-to {text:?}: expected CRITERION<=LIMIT, such as holding<=800"));
    let (name, value) = text.split_once("<=").ok_or_else(bad)?;
    let value: f64 = value.trim().parse().map_err(|_| bad())?;
    if !(value.is_finite() && value > 0.0) {
        return Err(Error::Invalid(format!("--subject-to {text:?}: the limit of an RMS or a probability is a positive number")));
    }
    Ok((Criterion::named(name.trim(), metrics)?, value))
}

fn to_json(
    names: &[String],
    (minimize, subject_to): (&str, &[String]),
    problem: &Problem,
    optimum: &optimize::Optimum,
    elapsed: f64,
) -> Value {
    let design: Map<String, Value> = names.iter().cloned().zip(optimum.design.iter().map(|v| Value::from(*v))).collect();
    let limits: Vec<Value> = subject_to
        .iter()
        .zip(&problem.limits)
        .zip(&optimum.limited)
        .map(|((text, (_, limit)), value)| json!({"criterion": text.split_once("<=").map_or("", |(n, _)| n.trim()), "limit": limit, "value": value}))
        .collect();
    let number = |v: f64| if v.is_finite() { Value::from(v) } else { Value::Null };
    let metrics: Map<String, Value> = optimum
        .metrics
        .iter()
        .map(|m| {
            (
                m.name.clone(),
                json!({"rms": m.rms.value().map_or(Value::Null, number), "rms_wk": m.rms_wk.and_then(|r| r.value()).map(number)}),
            )
        })
        .collect();
    json!({
        "model": problem.model.name,
        "minimized": minimize,
        "objective": number(optimum.objective),
        "design": design,
        "limits": limits,
        "feasible": optimum.feasible,
        "evaluations": optimum.evaluations,
        "status": optimum.status,
        "seconds": elapsed,
        "metrics": metrics,
    })
}
