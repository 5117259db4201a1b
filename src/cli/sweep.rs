//! `ridefmu sweep`: the ride metrics of many designs of one model, in parallel, as CSV, Parquet
//! and JSON, with a carpet plot and the Pareto front.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::args;
use clap::Args;
use ridefmu_core::analysis::ride::{Metric, Rms};
use ridefmu_core::analysis::sweep::{self, OBJECTIVES, Outcome, Sampling, Setting, Vary};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use serde_json::{Map, Value, json};

use super::plot;
use super::ride::Road;
use super::shared::{ModelArgs, RoadArgs, SeatArg};
use super::table::{self, Cells, Column};
use crate::output::sci;

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    road: RoadArgs,
    #[command(flatten)]
    seat: SeatArg,
    /// Vary a parameter over a range (repeatable): --vary suspension.stiffness=8000..20000; a
    /// `*` in the name ties every parameter it matches (--vary '*.suspension.damping=1000..4000'
    /// moves all dampers together), and `speed` varies the speed (--vary speed=10..30, m/s, or
    /// 40km/h..100km/h). With several --road-class values (C,D) every design runs on each.
    #[arg(long, value_name = "NAME=LOW..HIGH")]
    vary: Vec<String>,
    /// The objectives the Pareto front weighs, among comfort, holding and travel.
    #[arg(long, value_name = "LIST", default_value = "comfort,holding,travel")]
    objectives: String,
    /// N evenly spaced values of each varied parameter, every combination.
    #[arg(long, value_name = "N")]
    grid: Option<usize>,
    /// N designs drawn uniformly from the ranges.
    #[arg(long, value_name = "N")]
    random: Option<usize>,
    /// N designs of a Latin hypercube over the ranges.
    #[arg(long, value_name = "N")]
    lhs: Option<usize>,
    /// A CSV of designs: a header of parameter names (or `speed`, or a pattern with `*` that
    /// ties the parameters it matches), one row per design.
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["grid", "random", "lhs", "vary"])]
    designs: Option<PathBuf>,
    /// Seed of the random and Latin-hypercube samples.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Write every design's metrics to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Write the CSV's columns to this Parquet file (typed: INT64, DOUBLE, BOOLEAN, UTF-8;
    /// null where the CSV cell is empty).
    #[arg(long, value_name = "FILE.parquet")]
    parquet: Option<PathBuf>,
    /// Write every design's metrics and the Pareto front to this JSON file.
    #[arg(long, value_name = "FILE.json")]
    json: Option<PathBuf>,
    /// Draw the carpet plot (comfort, road holding, suspension travel) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// Set a parameter of every design (repeatable): --set rayleigh.beta=0
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Print nothing: the files asked for are the results.
    #[arg(long)]
    quiet: bool,
}

impl SweepArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.on_road("sweep")?;
        let parameters = args::parameters(&chosen.model, &args::assignments(&chosen.model, &self.set)?, false)?;
        // The track width of the base design: a design that moves the wheels keeps it.
        let road = self.road.road(chosen.model.track_width(&parameters))?;
        let model = self.seat.on(&chosen.model)?;
        for (flag, n) in [("--grid", self.grid), ("--random", self.random), ("--lhs", self.lhs)] {
            if n == Some(0) {
                let what = if flag == "--grid" { "values of each varied parameter (2 or more span its range)" } else { "designs" };
                return Err(Error::Invalid(format!("{flag} 0 gives no design: give 1 or more {what}")));
            }
        }
        let sampling = match (self.grid, self.random, self.lhs) {
            (Some(n), None, None) => Some(Sampling::Grid(n)),
            (None, Some(n), None) => Some(Sampling::Random(n)),
            (None, None, Some(n)) => Some(Sampling::LatinHypercube(n)),
            (None, None, None) => None,
            _ => return Err(Error::Invalid("give one of --grid, --random and --lhs".into())),
        };
        let objectives = chosen_objectives(&self.objectives)?;
        let (vary, designs, seed, out, parquet, json, plot, quiet) =
            (self.vary, self.designs, self.seed, self.out, self.parquet, self.json, self.plot, self.quiet);
        run(&model, &parameters, &road, &Options { vary, sampling, designs, objectives, seed, out, parquet, json, plot, quiet })
    }
}

/// The most designs one sweep runs: 10^7, some 7.5 GB of metrics held at once.
const MAX_DESIGNS: usize = 10_000_000;

pub struct Options {
    /// `NAME=LOW..HIGH` each.
    pub vary: Vec<String>,
    pub sampling: Option<Sampling>,
    /// A CSV of designs: a header of parameter names, a row a design.
    pub designs: Option<PathBuf>,
    /// Which of comfort, road holding and travel the Pareto front weighs.
    pub objectives: [bool; 3],
    pub seed: u64,
    pub out: Option<PathBuf>,
    pub parquet: Option<PathBuf>,
    pub json: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    /// Print nothing (the files asked for are the results).
    pub quiet: bool,
}

/// Which objectives a comma-separated list names.
fn chosen_objectives(list: &str) -> Result<[bool; 3]> {
    let mut chosen = [false; 3];
    for name in list.split(',').map(str::trim) {
        let k = OBJECTIVES
            .iter()
            .position(|o| *o == name)
            .ok_or_else(|| Error::Invalid(format!("--objectives {list:?}: {name:?} is not one of comfort, holding and travel")))?;
        chosen[k] = true;
    }
    Ok(chosen)
}

/// `NAME=LOW..HIGH`: what the column sets and its range.
pub fn range(model: &Model, text: &str) -> Result<(String, Setting, Vary)> {
    let bad = || Error::Invalid(format!("--vary {text:?}: expected NAME=LOW..HIGH, such as suspension.stiffness=8000..20000"));
    let (name, span) = text.split_once('=').ok_or_else(bad)?;
    let (low, high) = span.split_once("..").ok_or_else(bad)?;
    let name = name.trim().to_string();
    let setting = sweep::setting(model, &name)?;
    let (low, high): (f64, f64) = if setting == Setting::Speed {
        let speed = |end: &str| {
            args::speed(end).map_err(|_| {
                Error::Invalid(format!(
                    "--vary {text:?}: {end:?} is not a speed: between 1e-3 and 1e3 m/s, in m/s or with its unit (40km/h, 25mph)"
                ))
            })
        };
        (speed(low)?, speed(high)?)
    } else {
        (low.trim().parse().map_err(|_| bad())?, high.trim().parse().map_err(|_| bad())?)
    };
    if !(low.is_finite() && high.is_finite() && low <= high) {
        return Err(Error::Invalid(format!("--vary {text:?}: LOW and HIGH must be finite numbers, LOW ≤ HIGH")));
    }
    Ok((name, setting, Vary { low, high }))
}

/// Column names, one row of values per design, and per design the reason it is bad.
type Designs = (Vec<String>, Vec<Vec<f64>>, Vec<Option<String>>);

/// The designs from a CSV file: the header names the parameters; a value that is not a
/// number makes its row a bad design, reported with the others.
fn read_designs(model: &Model, path: &Path) -> Result<Designs> {
    let mut reader =
        csv::ReaderBuilder::new().trim(csv::Trim::All).from_path(path).map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
    let names: Vec<String> =
        reader.headers().map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?.iter().map(String::from).collect();
    for name in &names {
        sweep::setting(model, name).map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
    }
    let (mut rows, mut errors) = (Vec::new(), Vec::new());
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
        let values: Vec<std::result::Result<f64, String>> =
            record.iter().zip(&names).map(|(v, name)| v.parse::<f64>().map_err(|_| format!("{name} = {v:?} is not a number"))).collect();
        errors.push(values.iter().find_map(|v| v.clone().err()).map(|e| format!("row {}: {e}", k + 1)));
        rows.push(values.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect());
    }
    Ok((names, rows, errors))
}

/// The columns a metric gives: its RMS, its Wk RMS if weighted, its lift-off probability if a
/// tire load.
fn columns(metrics: &[Metric]) -> Vec<String> {
    let mut out = Vec::new();
    for m in metrics {
        out.push(format!("{}.rms", m.name));
        if m.rms_wk.is_some() {
            out.push(format!("{}.rms_wk", m.name));
        }
        if m.static_load.is_some() {
            out.push(format!("{}.liftoff_probability", m.name));
        }
    }
    out
}

fn values(metrics: &[Metric]) -> Vec<f64> {
    let value = |r: Rms| r.value().unwrap_or(f64::INFINITY);
    let mut out = Vec::new();
    for m in metrics {
        out.push(value(m.rms));
        out.extend(m.rms_wk.map(value));
        if m.static_load.is_some() {
            out.push(m.liftoff_probability.unwrap_or(f64::NAN));
        }
    }
    out
}

/// The designs and their columns' names, drawn from the ranges or read from the CSV.
fn designs(model: &Model, options: &Options, classes: usize) -> Result<Designs> {
    match (&options.designs, options.sampling) {
        (Some(path), None) => read_designs(model, path),
        (None, Some(sampling)) => {
            if options.vary.is_empty() {
                return Err(Error::Invalid("name what to vary: --vary NAME=LOW..HIGH (repeatable)".into()));
            }
            let ranges = options.vary.iter().map(|v| range(model, v)).collect::<Result<Vec<_>>>()?;
            let vary: Vec<Vary> = ranges.iter().map(|(_, _, v)| v.clone()).collect();
            let count = match sampling {
                Sampling::Grid(n) => n.checked_pow(vary.len() as u32),
                Sampling::Random(n) | Sampling::LatinHypercube(n) => Some(n),
            }
            .and_then(|n| n.checked_mul(classes));
            if count.is_none_or(|count| count > MAX_DESIGNS) {
                return Err(Error::Invalid(format!(
                    "{} designs exceed one sweep's {MAX_DESIGNS} (each design's metrics are held until the Pareto front is found, about 750 bytes each): split the sweep",
                    count.map_or_else(|| "more than 2^64".to_string(), |c| c.to_string())
                )));
            }
            let designs = sweep::sample(&vary, sampling, options.seed);
            let n = designs.len();
            Ok((ranges.into_iter().map(|(n, _, _)| n).collect(), designs, vec![None; n]))
        }
        _ => Err(Error::Invalid("give one of --grid N, --random N, --lhs N (with --vary) or --designs FILE.csv".into())),
    }
}

/// The road classes a comma-separated `--road-class` names, with their `Gd(n0)`.
fn classes(list: &str) -> Result<Vec<(String, f64)>> {
    list.split(',').map(|c| ridefmu_core::analysis::ride::road_class(c.trim()).map(|gd| (c.trim().to_ascii_uppercase(), gd))).collect()
}

/// A sweep's rows, class by class (each design on each road class), and what was found of them.
struct Rows<'a> {
    names: &'a [String],
    designs: &'a [Vec<f64>],
    classes: &'a [(String, f64)],
    outcomes: Vec<Outcome>,
    objectives: Vec<Option<[f64; 3]>>,
    /// The Pareto front of each class's rows (row indices).
    front: Vec<usize>,
    /// Per class, the row best in each objective (none where no design has a value).
    best: Vec<[Option<usize>; 3]>,
}

impl Rows<'_> {
    /// The design row `r` is of, and its road class.
    fn of(&self, r: usize) -> (usize, &str) {
        (r % self.designs.len(), &self.classes[r / self.designs.len()].0)
    }
}

pub fn run(model: &Model, base: &[f64], road: &Road, options: &Options) -> Result<()> {
    let classes = classes(&road.class)?;
    let (names, designs, parse_errors) = designs(model, options, classes.len())?;
    let settings = names.iter().map(|name| sweep::setting(model, name)).collect::<Result<Vec<_>>>()?;
    let bar = indicatif::ProgressBar::new((designs.len() * classes.len()) as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} designs, {per_sec}, {eta} left").expect("a valid template"),
    );
    let started = Instant::now();
    let mut outcomes = Vec::with_capacity(designs.len() * classes.len());
    for &(_, gd) in &classes {
        let band = (road.min_frequency, road.max_frequency);
        let on = sweep::Road { gd, speed: road.speed, tracks: road.tracks, band, iso_ends: road.iso_ends };
        let mut found = sweep::run(model, base, &settings, &designs, on, &|done| bar.inc(done));
        for (outcome, error) in found.iter_mut().zip(&parse_errors) {
            if let Some(error) = error {
                *outcome = Err(error.clone());
            }
        }
        outcomes.extend(found);
    }
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    let objectives: Vec<Option<[f64; 3]>> = outcomes.iter().map(|o| o.as_ref().ok().map(|m| sweep::objectives(m))).collect();
    let (mut front, mut best) = (Vec::new(), Vec::new());
    for (c, rows) in objectives.chunks(designs.len()).enumerate() {
        // The objectives left out are NaN, which the front leaves out.
        let weighed: Vec<Option<[f64; 3]>> =
            rows.iter().map(|o| o.map(|o| std::array::from_fn(|k| if options.objectives[k] { o[k] } else { f64::NAN }))).collect();
        front.extend(sweep::pareto_front(&weighed).into_iter().map(|i| c * designs.len() + i));
        best.push(std::array::from_fn(|k| {
            let valued = rows.iter().enumerate().filter_map(|(i, o)| o.map(|o| (i, o[k]))).filter(|(_, v)| !v.is_nan());
            valued.min_by(|a, b| a.1.total_cmp(&b.1)).map(|(i, _)| c * designs.len() + i)
        }));
    }
    let rows = Rows { names: &names, designs: &designs, classes: &classes, outcomes, objectives, front, best };
    let Some(reference) = rows.outcomes.iter().find_map(|o| o.as_ref().ok()) else {
        report_bad(&rows.outcomes);
        return Err(Error::Invalid(format!("none of the {} designs is physical", rows.outcomes.len())));
    };
    let metric_columns = columns(reference);
    let mut on_front = vec![false; rows.outcomes.len()];
    rows.front.iter().for_each(|&i| on_front[i] = true);

    if !options.quiet {
        print_summary(model, road, &rows, options.objectives, elapsed);
    }
    if options.out.is_some() || options.parquet.is_some() {
        let columns = table(&rows, &on_front, &metric_columns);
        if let Some(path) = &options.out {
            table::write_csv(path, &columns)?;
        }
        if let Some(path) = &options.parquet {
            table::write_parquet(path, &columns)?;
        }
    }
    if let Some(path) = &options.json {
        write_json(path, model, road, &rows, options.objectives, elapsed)?;
    }
    if let Some(path) = &options.plot {
        let on = classes.iter().map(|(c, _)| c.as_str()).collect::<Vec<_>>().join(", ");
        let title = format!("{}: {} designs on class {on}, the Pareto front marked", model.name, rows.outcomes.len());
        plot::carpet(path, &title, &rows.objectives, &on_front, &weighed_names(options.objectives))?;
    }
    Ok(())
}

/// The objectives weighed, in words.
fn weighed_names(chosen: [bool; 3]) -> String {
    let names = ["comfort", "road holding", "travel"];
    names.iter().zip(chosen).filter(|(_, c)| *c).map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}

/// What the command prints: how many designs in what time, the bad ones, and per road class
/// the first of the Pareto front and the best design in each objective.
fn print_summary(model: &Model, road: &Road, rows: &Rows, chosen: [bool; 3], elapsed: f64) {
    if let Some(note) = args::linearization(model, "every design", "`ridefmu simulate` runs the model itself") {
        println!("{note}");
    }
    let count = rows.outcomes.len();
    let speed_varies = rows.names.iter().any(|n| n == "speed");
    let band = if speed_varies && road.iso_ends != (false, false) {
        "ISO 8608's band (in cycles/m) at each design's speed".to_string()
    } else {
        road.band()
    };
    println!(
        "{count} designs of {} in {elapsed:.2} s ({:.0} designs/s on {} threads), RMS over {band}{}",
        model.name,
        count as f64 / elapsed,
        rayon::current_num_threads(),
        road.tracks_phrase(model)
    );
    report_bad(&rows.outcomes);
    let header = format!(
        "{:>16} {}  {:>11} {:>11} {:>11}",
        "design",
        rows.names.iter().map(|n| format!("{n:>22}")).collect::<String>(),
        "comfort",
        "holding",
        "travel"
    );
    let line = |label: &str, r: usize| {
        let [c, h, t] = rows.objectives[r].expect("a design with metrics");
        let (d, _) = rows.of(r);
        let values: String = rows.designs[d].iter().map(|v| format!("{:>22}", sci(*v, 4))).collect();
        println!("{label:>16} {values}  {:>11} {:>11} {:>11}", sci(c, 3), sci(h, 3), sci(t, 3));
    };
    for (c, (class, _)) in rows.classes.iter().enumerate() {
        let front: Vec<usize> = rows.front.iter().copied().filter(|&r| rows.of(r).1 == class).collect();
        let on = if rows.classes.len() > 1 { format!(" on class {class}") } else { String::new() };
        println!(
            "Pareto front{on} of {} (comfort: Wk RMS m/s2, road holding: tire load RMS N, suspension travel: RMS m): {} of {} designs",
            weighed_names(chosen),
            front.len(),
            rows.designs.len()
        );
        println!("{header}");
        for &r in front.iter().take(12) {
            line(&rows.of(r).0.to_string(), r);
        }
        if front.len() > 12 {
            println!("… {} more on the front (see the CSV's pareto column)", front.len() - 12);
        }
        if chosen == [true; 3] && 2 * front.len() > rows.designs.len() {
            println!("(with three objectives a design better in any one is on the front: --objectives comfort,holding weighs two)");
        }
        println!("Best in each objective{on}:");
        for (k, name) in OBJECTIVES.iter().enumerate() {
            if let Some(r) = rows.best[c][k] {
                line(&format!("{name}: {}", rows.of(r).0), r);
            }
        }
    }
}

fn report_bad(outcomes: &[Outcome]) {
    let bad: Vec<(usize, &String)> = outcomes.iter().enumerate().filter_map(|(i, o)| o.as_ref().err().map(|e| (i, e))).collect();
    if bad.is_empty() {
        return;
    }
    println!("{} bad designs (left out; the CSV's error column has each):", bad.len());
    for (i, e) in bad.iter().take(5) {
        println!("  design {i}: {e}");
    }
}

/// The table the CSV and the Parquet file hold: a row a design (on each road class, the
/// class a column where there are several), its index, the varied columns, the metrics and
/// objectives (none for a bad design), the Pareto flag and the reason a design is bad.
fn table(rows: &Rows, on_front: &[bool], metric_columns: &[String]) -> Vec<Column> {
    let every = 0..rows.outcomes.len();
    let metrics: Vec<Option<Vec<f64>>> = rows.outcomes.iter().map(|o| o.as_ref().ok().map(|m| values(m))).collect();
    let mut columns = vec![Column::new("design", Cells::Index(every.clone().map(|r| rows.of(r).0 as i64).collect()))];
    if rows.classes.len() > 1 {
        columns.push(Column::new("road_class", Cells::MaybeText(every.clone().map(|r| Some(rows.of(r).1.to_string())).collect())));
    }
    columns.extend(
        rows.names
            .iter()
            .enumerate()
            .map(|(j, name)| Column::new(name, Cells::Number(every.clone().map(|r| rows.designs[rows.of(r).0][j]).collect()))),
    );
    columns.extend(
        metric_columns
            .iter()
            .enumerate()
            .map(|(j, name)| Column::new(name, Cells::MaybeNumber(metrics.iter().map(|m| m.as_ref().map(|m| m[j])).collect()))),
    );
    columns.extend(
        ["comfort", "road_holding", "suspension_travel"]
            .into_iter()
            .enumerate()
            .map(|(k, name)| Column::new(name, Cells::MaybeNumber(rows.objectives.iter().map(|o| o.map(|o| o[k])).collect()))),
    );
    columns.push(Column::new("pareto", Cells::Flag(on_front.to_vec())));
    columns.push(Column::new("error", Cells::MaybeText(rows.outcomes.iter().map(|o| o.as_ref().err().cloned()).collect())));
    columns
}

fn write_json(path: &Path, model: &Model, road: &Road, rows: &Rows, chosen: [bool; 3], elapsed: f64) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
    let mut w = std::io::BufWriter::new(file);
    let number = |v: f64| if v.is_finite() { Value::from(v) } else { Value::Null };
    let several = rows.classes.len() > 1;
    let entries: Vec<Value> = rows
        .outcomes
        .iter()
        .enumerate()
        .map(|(r, outcome)| {
            let (d, class) = rows.of(r);
            let parameters: Map<String, Value> = rows.names.iter().cloned().zip(rows.designs[d].iter().map(|v| number(*v))).collect();
            let mut entry = json!({"design": d, "parameters": parameters});
            if several {
                entry["road_class"] = Value::from(class);
            }
            match outcome {
                Ok(metrics) => {
                    let metrics: Map<String, Value> = metrics
                        .iter()
                        .map(|m| {
                            let mut entry = Map::new();
                            entry.insert("rms".into(), m.rms.value().map_or(Value::Null, number));
                            if let Some(wk) = m.rms_wk {
                                entry.insert("rms_wk".into(), wk.value().map_or(Value::Null, number));
                            }
                            if m.static_load.is_some() {
                                entry.insert("liftoff_probability".into(), m.liftoff_probability.map_or(Value::Null, number));
                            }
                            (m.name.clone(), Value::Object(entry))
                        })
                        .collect();
                    entry["metrics"] = Value::Object(metrics);
                }
                Err(e) => entry["error"] = Value::from(e.as_str()),
            }
            entry
        })
        .collect();
    let best: Vec<Value> = rows
        .classes
        .iter()
        .zip(&rows.best)
        .map(|((class, _), best)| {
            let mut entry: Map<String, Value> =
                OBJECTIVES.iter().zip(best).map(|(k, r)| (k.to_string(), r.map_or(Value::Null, Value::from))).collect();
            entry.insert("road_class".into(), Value::from(class.as_str()));
            Value::Object(entry)
        })
        .collect();
    let document = json!({
        "model": model.name,
        "linearized": !model.is_linear(),
        "road_class": rows.classes.iter().map(|(c, _)| c.as_str()).collect::<Vec<_>>().join(","),
        "road_classes": rows.classes.iter().map(|(c, _)| c.as_str()).collect::<Vec<_>>(),
        "speed": road.speed,
        "band": road.band(),
        "min_frequency": road.min_frequency,
        "max_frequency": road.max_frequency,
        "varied": rows.names,
        "objectives": OBJECTIVES.iter().zip(chosen).filter(|(_, c)| *c).map(|(n, _)| *n).collect::<Vec<_>>(),
        "seconds": elapsed,
        "bad_designs": rows.outcomes.iter().filter(|o| o.is_err()).count(),
        "pareto_front": rows.front,
        "best": best,
        "rows": "class by class, each design on each road class: row = class index × designs + design",
        "designs": entries,
    });
    serde_json::to_writer(&mut w, &document).map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
    w.flush().map_err(|e| Error::io(path, e))
}
