//! `ridefmu sweep`: the ride metrics of many designs of one model, in parallel, as CSV, Parquet
//! and JSON, with a carpet plot and the Pareto front.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::args;
use clap::Args;
use ridefmu_core::analysis::ride::{Metric, Rms, with_driver};
use ridefmu_core::analysis::sweep::{self, Outcome, Sampling, Vary};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use serde_json::{Map, Value, json};

use super::plot;
use super::ride::Road;
use super::shared::{ModelArgs, RoadArgs};
use super::table::{self, Cells, Column};
use crate::output::sci;

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    road: RoadArgs,
    /// The driver's position on the body, m ahead of and m left of the centre of gravity.
    #[arg(long, value_name = "X,Y", default_value = "0.4,0.35")]
    seat: String,
    /// Vary a parameter over a range (repeatable): --vary suspension.stiffness=8000..20000
    #[arg(long, value_name = "NAME=LOW..HIGH")]
    vary: Vec<String>,
    /// N evenly spaced values of each varied parameter, every combination.
    #[arg(long, value_name = "N")]
    grid: Option<usize>,
    /// N designs drawn uniformly from the ranges.
    #[arg(long, value_name = "N")]
    random: Option<usize>,
    /// N designs of a Latin hypercube over the ranges.
    #[arg(long, value_name = "N")]
    lhs: Option<usize>,
    /// A CSV of designs: a header of parameter names, one row per design.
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
        let (x, y) = args::point("--seat", &self.seat)?;
        let model = with_driver(&chosen.model, x, y)?;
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
        let (vary, designs, seed, out, parquet, json, plot, quiet) =
            (self.vary, self.designs, self.seed, self.out, self.parquet, self.json, self.plot, self.quiet);
        run(&model, &parameters, &road, &Options { vary, sampling, designs, seed, out, parquet, json, plot, quiet })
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
    pub seed: u64,
    pub out: Option<PathBuf>,
    pub parquet: Option<PathBuf>,
    pub json: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    /// Print nothing (the files asked for are the results).
    pub quiet: bool,
}

/// `NAME=LOW..HIGH`.
fn range(model: &Model, text: &str) -> Result<(String, Vary)> {
    let bad = || Error::Invalid(format!("--vary {text:?}: expected NAME=LOW..HIGH, such as suspension.stiffness=8000..20000"));
    let (name, span) = text.split_once('=').ok_or_else(bad)?;
    let (low, high) = span.split_once("..").ok_or_else(bad)?;
    let (low, high): (f64, f64) = (low.trim().parse().map_err(|_| bad())?, high.trim().parse().map_err(|_| bad())?);
    if !(low.is_finite() && high.is_finite() && low <= high) {
        return Err(Error::Invalid(format!("--vary {text:?}: LOW and HIGH must be finite numbers, LOW ≤ HIGH")));
    }
    let name = name.trim().to_string();
    let parameter = sweep::parameter_indices(model, std::slice::from_ref(&name))?[0];
    Ok((name, Vary { parameter, low, high }))
}

/// Parameter names, one row of values per design, and per design the reason it is bad.
type Designs = (Vec<String>, Vec<Vec<f64>>, Vec<Option<String>>);

/// The designs from a CSV file: the header names the parameters; a value that is not a
/// number makes its row a bad design, reported with the others.
fn read_designs(model: &Model, path: &Path) -> Result<Designs> {
    let mut reader =
        csv::ReaderBuilder::new().trim(csv::Trim::All).from_path(path).map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
    let names: Vec<String> =
        reader.headers().map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?.iter().map(String::from).collect();
    sweep::parameter_indices(model, &names).map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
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

pub fn run(model: &Model, base: &[f64], road: &Road, options: &Options) -> Result<()> {
    let (names, designs, parse_errors) = match (&options.designs, options.sampling) {
        (Some(path), None) => read_designs(model, path)?,
        (None, Some(sampling)) => {
            if options.vary.is_empty() {
                return Err(Error::Invalid("name what to vary: --vary NAME=LOW..HIGH (repeatable)".into()));
            }
            let ranges = options.vary.iter().map(|v| range(model, v)).collect::<Result<Vec<_>>>()?;
            let vary: Vec<Vary> = ranges.iter().map(|(_, v)| v.clone()).collect();
            let count = match sampling {
                Sampling::Grid(n) => n.checked_pow(vary.len() as u32),
                Sampling::Random(n) | Sampling::LatinHypercube(n) => Some(n),
            };
            if count.is_none_or(|count| count > MAX_DESIGNS) {
                return Err(Error::Invalid(format!(
                    "{} designs exceed one sweep's {MAX_DESIGNS} (each design's metrics are held until the Pareto front is found, about 750 bytes each): split the sweep",
                    count.map_or_else(|| "more than 2^64".to_string(), |c| c.to_string())
                )));
            }
            let designs = sweep::sample(&vary, sampling, options.seed);
            let n = designs.len();
            (ranges.into_iter().map(|(n, _)| n).collect(), designs, vec![None; n])
        }
        _ => return Err(Error::Invalid("give one of --grid N, --random N, --lhs N (with --vary) or --designs FILE.csv".into())),
    };
    let parameters = sweep::parameter_indices(model, &names)?;
    let gd = ridefmu_core::analysis::ride::road_class(&road.class)?;
    let sweep_road = sweep::Road { gd, speed: road.speed, tracks: road.tracks, band: (road.min_frequency, road.max_frequency) };
    let bar = indicatif::ProgressBar::new(designs.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} designs, {per_sec}, {eta} left").expect("a valid template"),
    );
    let started = Instant::now();
    let mut outcomes = sweep::run(model, base, &parameters, &designs, sweep_road, &|done| bar.inc(done));
    let elapsed = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    for (outcome, error) in outcomes.iter_mut().zip(&parse_errors) {
        if let Some(error) = error {
            *outcome = Err(error.clone());
        }
    }
    let objectives: Vec<Option<[f64; 3]>> = outcomes.iter().map(|o| o.as_ref().ok().map(|m| sweep::objectives(m))).collect();
    let front = sweep::pareto_front(&objectives);
    let Some(reference) = outcomes.iter().find_map(|o| o.as_ref().ok()) else {
        report_bad(&outcomes);
        return Err(Error::Invalid(format!("none of the {} designs is physical", outcomes.len())));
    };
    let metric_columns = columns(reference);
    let mut on_front = vec![false; outcomes.len()];
    front.iter().for_each(|&i| on_front[i] = true);

    if !options.quiet {
        print_summary(model, road, (&names, &designs), &outcomes, &objectives, &front, elapsed);
    }
    if options.out.is_some() || options.parquet.is_some() {
        let columns = table(&names, &designs, &outcomes, &objectives, &on_front, &metric_columns);
        if let Some(path) = &options.out {
            table::write_csv(path, &columns)?;
        }
        if let Some(path) = &options.parquet {
            table::write_parquet(path, &columns)?;
        }
    }
    if let Some(path) = &options.json {
        write_json(path, model, road, &names, &designs, &outcomes, &front, elapsed)?;
    }
    if let Some(path) = &options.plot {
        plot::carpet(path, &format!("{}: {} designs, the Pareto front marked", model.name, outcomes.len()), &objectives, &on_front)?;
    }
    Ok(())
}

/// What the command prints: how many designs in what time, the bad ones, and the first of the
/// Pareto front.
fn print_summary(
    model: &Model,
    road: &Road,
    (names, designs): (&[String], &[Vec<f64>]),
    outcomes: &[Outcome],
    objectives: &[Option<[f64; 3]>],
    front: &[usize],
    elapsed: f64,
) {
    if let Some(note) = args::linearization(model, "every design", "`ridefmu simulate` runs the model itself") {
        println!("{note}");
    }
    println!(
        "{} designs of {} in {elapsed:.2} s ({:.0} designs/s on {} threads), RMS over {}{}",
        outcomes.len(),
        model.name,
        outcomes.len() as f64 / elapsed,
        rayon::current_num_threads(),
        road.band(),
        road.tracks_phrase(model)
    );
    report_bad(outcomes);
    println!("Pareto front (comfort: Wk RMS m/s2, road holding: tire load RMS N, suspension travel: RMS m): {} designs", front.len());
    println!(
        "{:>9} {}  {:>11} {:>11} {:>11}",
        "design",
        names.iter().map(|n| format!("{n:>22}")).collect::<String>(),
        "comfort",
        "holding",
        "travel"
    );
    for &i in front.iter().take(12) {
        let [c, h, t] = objectives[i].expect("on the front");
        let row: String = designs[i].iter().map(|v| format!("{:>22}", sci(*v, 4))).collect();
        println!("{i:>9} {row}  {:>11} {:>11} {:>11}", sci(c, 3), sci(h, 3), sci(t, 3));
    }
    if front.len() > 12 {
        println!("… {} more on the front (see the CSV's pareto column)", front.len() - 12);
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

/// The table the CSV and the Parquet file hold: a row a design, its index, the varied
/// parameters, the metrics and objectives (none for a bad design), the Pareto flag and the
/// reason a design is bad.
fn table(
    names: &[String],
    designs: &[Vec<f64>],
    outcomes: &[Outcome],
    objectives: &[Option<[f64; 3]>],
    on_front: &[bool],
    metric_columns: &[String],
) -> Vec<Column> {
    let metrics: Vec<Option<Vec<f64>>> = outcomes.iter().map(|o| o.as_ref().ok().map(|m| values(m))).collect();
    let mut columns = vec![Column::new("design", Cells::Index((0..designs.len() as i64).collect()))];
    columns.extend(names.iter().enumerate().map(|(j, name)| Column::new(name, Cells::Number(designs.iter().map(|row| row[j]).collect()))));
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
            .map(|(k, name)| Column::new(name, Cells::MaybeNumber(objectives.iter().map(|o| o.map(|o| o[k])).collect()))),
    );
    columns.push(Column::new("pareto", Cells::Flag(on_front.to_vec())));
    columns.push(Column::new("error", Cells::MaybeText(outcomes.iter().map(|o| o.as_ref().err().cloned()).collect())));
    columns
}

#[allow(clippy::too_many_arguments)]
fn write_json(
    path: &Path,
    model: &Model,
    road: &Road,
    names: &[String],
    designs: &[Vec<f64>],
    outcomes: &[Outcome],
    front: &[usize],
    elapsed: f64,
) -> Result<()> {
    let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
    let mut w = std::io::BufWriter::new(file);
    let number = |v: f64| if v.is_finite() { Value::from(v) } else { Value::Null };
    let rows: Vec<Value> = designs
        .iter()
        .zip(outcomes)
        .enumerate()
        .map(|(i, (row, outcome))| {
            let parameters: Map<String, Value> = names.iter().cloned().zip(row.iter().map(|v| number(*v))).collect();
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
                    json!({"design": i, "parameters": parameters, "metrics": metrics})
                }
                Err(e) => json!({"design": i, "parameters": parameters, "error": e}),
            }
        })
        .collect();
    let document = json!({
        "model": model.name,
        "linearized": !model.is_linear(),
        "road_class": road.class.to_ascii_uppercase(),
        "speed": road.speed,
        "band": road.band(),
        "min_frequency": road.min_frequency,
        "max_frequency": road.max_frequency,
        "varied": names,
        "seconds": elapsed,
        "bad_designs": outcomes.iter().filter(|o| o.is_err()).count(),
        "pareto_front": front,
        "designs": rows,
    });
    serde_json::to_writer(&mut w, &document).map_err(|e| Error::Invalid(format!("{}: {e}", path.display())))?;
    w.flush().map_err(|e| Error::io(path, e))
}
