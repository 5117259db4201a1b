//! `ridefmu report`: the thesis' chapter 3 on one page — natural frequencies and harmonic
//! responses from the packaged FMUs, the §3.3 mean squares (modal-diagonal and exact),
//! transmissibilities, and ride on ISO 8608 roads. Everything is built in a temporary folder
//! that replaces the output folder only when complete.

mod full_car;
mod harmonic;
mod nonlinear;
mod ride;
mod road;
mod thesis;

use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::args;
use crate::documentation::escape;
use crate::output::write_folder_atomically;
use crate::shipped;
use clap::Args;
use ridefmu_core::analysis::ride::ROAD_CLASSES;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;

#[derive(Args)]
pub struct ReportArgs {
    #[arg(long, default_value = "report")]
    out: PathBuf,
    /// Folder with the packaged FMUs (default: ./fmu, else the FMUs shipped with ridefmu).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
}

impl ReportArgs {
    pub fn run(self) -> Result<()> {
        build(&self.out, &shipped::fmu_folder(self.fmu_dir.as_deref())?)
    }
}

const SPEED: f64 = 50.0 / 3.6;
const AMPLITUDE: f64 = 0.01;
/// The classes the report tabulates, A–E.
const FIVE_CLASSES: &[(char, f64)] = ROAD_CLASSES.split_at(5).0;

/// A thesis case: model, description, parameter overrides.
pub struct Case {
    model: &'static str,
    label: &'static str,
    overrides: &'static [(&'static str, f64)],
}

const QUARTER: Case = Case { model: "QuarterCar2DOF", label: "defaults", overrides: &[] };
const BICYCLE_8000: Case = Case { model: "BicycleCar", label: "k2 = 8000 N/m", overrides: &[("rear.suspension.stiffness", 8000.0)] };
const BICYCLE_10000: Case = Case { model: "BicycleCar", label: "k2 = 10000 N/m", overrides: &[] };
const HALF_0: Case = Case { model: "HalfCar", label: "k_R = 0", overrides: &[] };
const HALF_10000: Case = Case { model: "HalfCar", label: "k_R = 10000 N.m/rad", overrides: &[("antiroll.stiffness", 10000.0)] };

/// The models of the thesis' chapter 3.
const THESIS_MODELS: [&str; 4] = ["QuarterCar1DOF", "QuarterCar2DOF", "BicycleCar", "HalfCar"];

/// Thesis §3.2 natural frequencies (rad/s), with k_R = 10000 N.m/rad (its misprint 3 fixed).
const THESIS_FREQUENCIES: [(&Case, &[f64]); 5] = [
    (&QUARTER, &[5.877, 63.264]),
    (&BICYCLE_8000, &[5.376, 5.829, 62.861, 63.264]),
    (&BICYCLE_10000, &[5.825, 5.976, 63.264, 63.265]),
    (&HALF_0, &[3.465, 5.879, 63.252, 63.264]),
    (&HALF_10000, &[4.917, 5.881, 63.252, 63.264]),
];

/// Thesis §3.3 mean squares as coefficients of S0/β (body, pitch/roll, wheel 1, wheel 2), with
/// its misprint 5 (swapped quarter-car labels) fixed.
const THESIS_MEAN_SQUARES: [(&Case, &[f64]); 5] = [
    (&QUARTER, &[2.26125e-11, 1.95756e-11]),
    (&BICYCLE_8000, &[1.11877e-11, 5.53626e-12, 1.95762e-11, 2.00560e-11]),
    (&BICYCLE_10000, &[1.13129e-11, 5.49204e-12, 1.95763e-11, 1.95742e-11]),
    (&HALF_0, &[1.13195e-11, 2.12666e-11, 1.95900e-11, 1.95890e-11]),
    (&HALF_10000, &[1.12579e-11, 5.30603e-12, 1.95551e-11, 1.95577e-11]),
];

/// The harmonic cases the thesis plots (figures 3.1–3.27).
const HARMONIC_CASES: [(&Case, f64, &str); 11] = [
    (&QUARTER, 6.0, "3.1"),
    (&QUARTER, 18.0, "3.2"),
    (&QUARTER, 14.85, "3.3"),
    (&BICYCLE_8000, 6.0, "3.4–3.6"),
    (&BICYCLE_10000, 6.0, "3.7–3.9"),
    (&BICYCLE_8000, 15.0, "3.10–3.12"),
    (&BICYCLE_10000, 15.0, "3.13–3.15"),
    (&HALF_0, 6.0, "3.16–3.18"),
    (&HALF_10000, 6.0, "3.19–3.21"),
    (&HALF_0, 15.0, "3.22–3.24"),
    (&HALF_10000, 15.0, "3.25–3.27"),
];

pub struct Table {
    caption: String,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn html(&self) -> String {
        let mut s = format!("<table>\n<caption>{}</caption>\n<tr>", escape(&self.caption));
        for h in &self.header {
            let _ = write!(s, "<th>{}</th>", escape(h));
        }
        s += "</tr>\n";
        for row in &self.rows {
            s += "<tr>";
            for cell in row {
                let _ = write!(s, "<td>{}</td>", escape(cell));
            }
            s += "</tr>\n";
        }
        s + "</table>\n"
    }

    fn markdown(&self) -> String {
        let mut s = format!("*{}*\n\n| {} |\n|{}\n", self.caption, self.header.join(" | "), "---|".repeat(self.header.len()));
        for row in &self.rows {
            let _ = writeln!(s, "| {} |", row.join(" | "));
        }
        s + "\n"
    }
}

pub struct Section {
    title: String,
    text: String,
    tables: Vec<Table>,
    figures: Vec<Figure>,
}

/// A figure: its file name under `figures/` and its caption.
type Figure = (String, String);

/// The rows of a [`Table`].
type Rows = Vec<Vec<String>>;

/// A case's model, its overrides as `--set` assignments, and its full parameter vector.
type CaseParameters = (Arc<Model>, Vec<(String, f64)>, Vec<f64>);

fn parameters(case: &Case) -> Result<CaseParameters> {
    let model = args::model(Some(case.model), None)?.model;
    let assignments: Vec<(String, f64)> = case.overrides.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    let parameters = args::parameters(&model, &assignments, false)?;
    Ok((model, assignments, parameters))
}

fn html(sections: &[Section]) -> String {
    let mut s = String::from(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Random vibration of a road vehicle — reproduced</title>
<style>
body { font-family: system-ui, sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; line-height: 1.45; color: #222; }
table { border-collapse: collapse; margin: 0.8em 0 1.8em; font-size: 0.92em; }
caption { text-align: left; font-weight: 600; padding-bottom: 0.3em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0 2em; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; }
</style></head><body>
<h1>Random vibration of a road vehicle — chapter 3 reproduced</h1>
<p>Generated by ridefmu from the packaged FMUs and the models' state space.</p>
"#,
    );
    for section in sections {
        let _ = write!(s, "<h2>{}</h2>\n<p>{}</p>\n", escape(&section.title), escape(&section.text));
        for t in &section.tables {
            s += &t.html();
        }
        for (file, caption) in &section.figures {
            let _ = writeln!(
                s,
                "<figure><img src=\"figures/{file}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                escape(caption),
                escape(caption)
            );
        }
    }
    s + "</body></html>\n"
}

fn markdown(sections: &[Section]) -> String {
    let mut s = String::from("# Random vibration of a road vehicle — chapter 3 reproduced\n\n");
    for section in sections {
        let _ = write!(s, "## {}\n\n{}\n\n", section.title, section.text);
        for t in &section.tables {
            s += &t.markdown();
        }
        for (file, caption) in &section.figures {
            let _ = write!(s, "![{caption}](figures/{file})\n\n");
        }
    }
    s
}
/// Builds the report in a staging folder that replaces `out` only when complete.
fn build(out: &Path, fmu_dir: &Path) -> Result<()> {
    write_folder_atomically(out, |staging| {
        let figures = staging.join("figures");
        std::fs::create_dir_all(&figures).map_err(|e| Error::io(&figures, e))?;
        let sections = vec![
            thesis::frequencies_section(fmu_dir)?,
            thesis::mean_square_section()?,
            harmonic::harmonic_section(fmu_dir, &figures)?,
            harmonic::transmissibility_section(&figures)?,
            ride::ride_section()?,
            full_car::full_car_section(&figures)?,
            road::road_section(fmu_dir, &figures)?,
            nonlinear::nonlinear_section(fmu_dir, &figures)?,
        ];
        let write = |file: &str, text: String| std::fs::write(staging.join(file), text).map_err(|e| Error::io(file, e));
        write("index.html", html(&sections))?;
        write("report.md", markdown(&sections))
    })?;
    println!("{}", out.join("index.html").display());
    Ok(())
}
