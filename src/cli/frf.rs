//! `ridefmu frf`: the frequency response `G(iω) = C (iω I - A)⁻¹ B + D` of any model between
//! named inputs and outputs, magnitude and phase over a logarithmic grid of frequencies.

use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

use crate::args;
use crate::output::{print_json, sci, write_atomically};
use clap::Args;
use nalgebra::{Complex, DVector};
use ridefmu_core::analysis::harmonic::transfer;
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{InputKind, Model};
use serde_json::{Value, json};

use super::plot::{self, Series};
use super::shared::{Common, ModelArgs};

/// Most frequencies one call computes: a grid finer than this says nothing more.
const MOST_POINTS: usize = 100_000;

#[derive(Args)]
pub struct FrfArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Inputs, comma-separated: an FMU input (`road.z`, `road.v`, `suspension.force`), or a
    /// road's name for its profile, the elevation with its own velocity (`v = iω z`) [default:
    /// every road's profile]
    #[arg(long, value_delimiter = ',')]
    inputs: Vec<String>,
    /// Outputs, comma-separated [default: every output]
    #[arg(long, value_delimiter = ',')]
    outputs: Vec<String>,
    /// Lowest frequency, Hz.
    #[arg(long, default_value_t = 0.1)]
    from: f64,
    /// Highest frequency, Hz.
    #[arg(long, default_value_t = 30.0)]
    to: f64,
    /// Frequencies, spaced logarithmically from --from to --to.
    #[arg(long, default_value_t = 300)]
    points: usize,
    /// The frequencies themselves, Hz, comma-separated, instead of the grid of --from, --to and
    /// --points.
    #[arg(long, value_delimiter = ',', conflicts_with_all = ["from", "to", "points"])]
    frequencies: Vec<f64>,
    /// Write magnitude and phase of every pair at every frequency to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    out: Option<PathBuf>,
    /// Draw the magnitudes as an SVG figure (log–log).
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    #[command(flatten)]
    common: Common,
}

/// What drives the model: one FMU input, or a road's profile (its elevation and velocity).
enum Excitation {
    Input(usize),
    Road(usize),
}

impl Excitation {
    fn vector(&self, model: &Model, omega: f64) -> DVector<Complex<f64>> {
        let mut u = DVector::zeros(model.inputs.len());
        match *self {
            Excitation::Input(i) => u[i] = Complex::new(1.0, 0.0),
            Excitation::Road(r) => {
                u[model.input(InputKind::RoadElevation(r))] = Complex::new(1.0, 0.0);
                u[model.input(InputKind::RoadVelocity(r))] = Complex::new(0.0, omega);
            }
        }
        u
    }
}

/// The response over the grid: per frequency, per output, per input.
struct Response {
    frequencies: Vec<f64>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    values: Vec<Vec<Vec<Complex<f64>>>>,
}

impl FrfArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.chosen()?;
        let model = &chosen.model;
        let parameters = self.common.parameters(model)?;
        let frequencies = if self.frequencies.is_empty() { grid(self.from, self.to, self.points)? } else { listed(self.frequencies)? };
        let (inputs, excitations) = excitations(model, &self.inputs)?;
        let outputs = outputs(model, &self.outputs)?;
        let ss = StateSpace::new(model, &parameters);
        let mut values = Vec::with_capacity(frequencies.len());
        for &f in &frequencies {
            let omega = TAU * f;
            let columns: Vec<_> = excitations.iter().map(|e| e.vector(model, omega)).collect();
            let g = transfer(&ss, omega, &columns).map_err(|e| Error::NoSolution(format!("at {f} Hz: {e}")))?;
            values.push(outputs.iter().map(|&o| (0..columns.len()).map(|i| g[(o, i)]).collect()).collect());
        }
        let response = Response { frequencies, inputs, outputs: outputs.iter().map(|&o| model.outputs[o].name.clone()).collect(), values };
        if let Some(path) = &self.out {
            write_atomically(path, |partial| write_csv(partial, &response))?;
        }
        if let Some(path) = &self.plot {
            write_atomically(path, |partial| Ok(draw(partial, model, &response)?))?;
        }
        let note = args::linearization(model, "the response below", "`ridefmu simulate` runs the model itself");
        if self.common.json {
            print_json(&to_json(model, &response));
        } else {
            print_table(model, &response, note);
        }
        Ok(())
    }
}

/// `points` frequencies from `from` to `to` Hz, spaced logarithmically.
fn grid(from: f64, to: f64, points: usize) -> Result<Vec<f64>> {
    if !(from > 0.0 && to.is_finite()) {
        return Err(Error::Invalid(format!("--from {from} and --to {to}: frequencies must be finite and positive")));
    }
    if to < from || (to > from && points < 2) || points == 0 || points > MOST_POINTS {
        return Err(Error::Invalid(format!(
            "--from {from} --to {to} --points {points}: give --from ≤ --to and 2 to {MOST_POINTS} points (1 where they are equal)"
        )));
    }
    if points == 1 {
        return Ok(vec![from]);
    }
    let ratio = (to / from).ln() / (points - 1) as f64;
    // The ends exactly as given.
    Ok((0..points).map(|k| if k + 1 == points { to } else { from * (ratio * k as f64).exp() }).collect())
}

/// Frequencies given one by one: finite, positive and at most [`MOST_POINTS`] of them.
fn listed(frequencies: Vec<f64>) -> Result<Vec<f64>> {
    if frequencies.len() > MOST_POINTS {
        return Err(Error::Invalid(format!("--frequencies: {} frequencies, more than {MOST_POINTS}", frequencies.len())));
    }
    match frequencies.iter().find(|f| !(**f > 0.0 && f.is_finite())) {
        Some(f) => Err(Error::Invalid(format!("--frequencies: {f} Hz is not a finite positive frequency"))),
        None => Ok(frequencies),
    }
}

/// The named inputs (every road's profile where none is named), with the names they go by.
fn excitations(model: &Model, names: &[String]) -> Result<(Vec<String>, Vec<Excitation>)> {
    if names.is_empty() {
        if model.roads.is_empty() {
            let inputs: Vec<&str> = model.inputs.iter().map(|i| i.name.as_str()).collect();
            return Err(Error::Invalid(format!(
                "{} has no roads, whose profiles frf excites by default: name an input with --inputs ({})",
                model.name,
                if inputs.is_empty() { "it has none".to_string() } else { inputs.join(", ") }
            )));
        }
        return Ok((model.roads.iter().map(|r| r.name.clone()).collect(), (0..model.roads.len()).map(Excitation::Road).collect()));
    }
    let found = names.iter().map(|name| {
        if let Some(i) = model.inputs.iter().position(|input| &input.name == name) {
            Ok(Excitation::Input(i))
        } else if let Some(r) = model.roads.iter().position(|road| &road.name == name) {
            Ok(Excitation::Road(r))
        } else {
            let inputs: Vec<&str> = model.inputs.iter().map(|i| i.name.as_str()).collect();
            let roads: Vec<&str> = model.roads.iter().map(|r| r.name.as_str()).collect();
            Err(Error::Invalid(format!(
                "{} has no input {name}: its inputs are {}, its roads {}",
                model.name,
                inputs.join(", "),
                roads.join(", ")
            )))
        }
    });
    Ok((names.to_vec(), found.collect::<Result<_>>()?))
}

/// The named outputs' indices (every output where none is named).
fn outputs(model: &Model, names: &[String]) -> Result<Vec<usize>> {
    if names.is_empty() {
        return Ok((0..model.outputs.len()).collect());
    }
    names
        .iter()
        .map(|name| {
            model.outputs.iter().position(|o| &o.name == name).ok_or_else(|| {
                let all: Vec<&str> = model.outputs.iter().map(|o| o.name.as_str()).collect();
                Error::Invalid(format!("{} has no output {name}: its outputs are {}", model.name, all.join(", ")))
            })
        })
        .collect()
}

/// The phase in degrees, in (-180, 180].
fn degrees(g: Complex<f64>) -> f64 {
    g.arg().to_degrees()
}

fn write_csv(path: &Path, r: &Response) -> Result<()> {
    let mut text = String::from("frequency_hz");
    for o in &r.outputs {
        for i in &r.inputs {
            text += &format!(",|{o}/{i}|,phase({o}/{i})_deg");
        }
    }
    text.push('\n');
    for (f, rows) in r.frequencies.iter().zip(&r.values) {
        text += &format!("{f:e}");
        for g in rows.iter().flatten() {
            text += &format!(",{:e},{:e}", g.norm(), degrees(*g));
        }
        text.push('\n');
    }
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

fn draw(path: &Path, model: &Model, r: &Response) -> std::result::Result<(), String> {
    let mut series = Vec::new();
    for (o, output) in r.outputs.iter().enumerate() {
        for (i, input) in r.inputs.iter().enumerate() {
            let points = r.frequencies.iter().zip(&r.values).map(|(f, rows)| (*f, rows[o][i].norm())).collect();
            series.push(Series { label: format!("{output} / {input}"), points });
        }
    }
    plot::transmissibility(path, &format!("{}: frequency response", model.name), "frequency (Hz)", &series, &[])
}

fn to_json(model: &Model, r: &Response) -> Value {
    let part = |f: fn(Complex<f64>) -> f64| -> Vec<Vec<Vec<f64>>> {
        r.values.iter().map(|rows| rows.iter().map(|row| row.iter().map(|g| f(*g)).collect()).collect()).collect()
    };
    json!({
        "model": model.name,
        "linearized": !model.is_linear(),
        "frequencies_hz": r.frequencies,
        "inputs": r.inputs,
        "outputs": r.outputs,
        "real": part(|g| g.re),
        "imag": part(|g| g.im),
        "magnitude": part(|g| g.norm()),
        "phase_deg": part(degrees),
    })
}

/// Each pair's peak magnitude and its frequency: the table a terminal can show.
fn print_table(model: &Model, r: &Response, note: Option<String>) {
    if let Some(note) = note {
        println!("{note}");
    }
    let (first, last) = (r.frequencies[0], r.frequencies[r.frequencies.len() - 1]);
    println!("{}: frequency response at {} frequencies from {first} to {last} Hz (--out for every value)", model.name, r.frequencies.len());
    let widths = |names: &[String], least: usize| names.iter().map(String::len).max().unwrap_or(0).max(least);
    let (wo, wi) = (widths(&r.outputs, 6), widths(&r.inputs, 5));
    println!("{:<wo$} {:<wi$} {:>12} {:>10} {:>12} {:>12}", "output", "input", "peak |G|", "at Hz", "|G| first", "|G| last");
    for (o, output) in r.outputs.iter().enumerate() {
        for (i, input) in r.inputs.iter().enumerate() {
            let magnitudes: Vec<f64> = r.values.iter().map(|rows| rows[o][i].norm()).collect();
            let (k, peak) =
                magnitudes.iter().enumerate().fold((0, f64::NEG_INFINITY), |best, (k, &m)| if m > best.1 { (k, m) } else { best });
            println!(
                "{:<wo$} {:<wi$} {:>12} {:>10.4} {:>12} {:>12}",
                output,
                input,
                sci(peak, 4),
                r.frequencies[k],
                sci(magnitudes[0], 4),
                sci(magnitudes[magnitudes.len() - 1], 4)
            );
        }
    }
}
