//! `ridefmu random`: the thesis' §3.3 white-noise wheel forces, modal-diagonal and exact.

use crate::args;
use clap::Args;
use ridefmu_core::analysis::random::wheel_force_response;
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use serde_json::{Map, json};

use crate::output::{print_json, sci};

use super::shared::{Common, ModelArgs};

#[derive(Args)]
pub struct RandomArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Force level S0 (two-sided spectral density, N² s/rad) on every wheel.
    #[arg(long, default_value_t = 1.0)]
    s0: f64,
    #[command(flatten)]
    common: Common,
}

impl RandomArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.chosen()?;
        let parameters = self.common.parameters(&chosen.model)?;
        run(&chosen.model, &parameters, args::positive("--s0", self.s0)?, self.common.json)
    }
}

pub fn run(model: &Model, parameters: &[f64], s0: f64, as_json: bool) -> Result<()> {
    let rows = wheel_force_response(model, parameters, s0)?;
    let beta = parameters[model.beta];
    if as_json {
        let mut coordinates = Map::new();
        for r in &rows {
            let entry = match (r.modal_diagonal, r.exact) {
                (Some(modal), Some(exact)) => json!({"modal_diagonal": modal, "exact": exact, "approximation_error": modal / exact - 1.0}),
                _ => json!({"modal_diagonal": null, "exact": null, "unbounded": true}),
            };
            coordinates.insert(r.coordinate.clone(), entry);
        }
        let out = json!({"model": model.name, "linearized": !model.is_linear(), "s0": s0, "beta": beta, "coordinates": coordinates});
        print_json(&out);
        return Ok(());
    }
    if let Some(note) = args::linearization(model, "everything below", "`ridefmu simulate` runs the model itself") {
        println!("{note}");
    }
    println!("{}: white-noise force of level S0 = {s0} N^2 s/rad on every wheel (two-sided, uncorrelated), beta = {beta} s", model.name);
    let width = rows.iter().map(|r| r.coordinate.chars().count()).fold(16, usize::max);
    println!("{:<width$} {:>14} {:>14} {:>18} {:>10}", "coordinate", "modal-diagonal", "exact", "modal x beta/S0", "error");
    for r in &rows {
        match (r.modal_diagonal, r.exact) {
            (Some(modal), Some(exact)) => println!(
                "{:<width$} {:>14} {:>14} {:>18} {:>9.3}%",
                r.coordinate,
                sci(modal, 6),
                sci(exact, 6),
                sci(modal * beta / s0, 5),
                100.0 * (modal / exact - 1.0)
            ),
            _ => println!("{:<width$} {:>14} {:>14}", r.coordinate, "unbounded", "unbounded"),
        }
    }
    if rows.iter().any(|r| r.exact.is_none()) {
        println!("unbounded: the coordinate moves with a rigid-body mode, which white noise drives as a random walk");
    }
    Ok(())
}
