//! `ridefmu modes`: natural frequencies, modal damping and mass-normalized mode shapes.

use crate::args;
use crate::output::print_json;
use clap::Args;
use ridefmu_core::assembly::{Mechanics, Modes};
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use serde_json::json;

use super::shared::{Common, ModelArgs};

#[derive(Args)]
pub struct ModesArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    common: Common,
}

impl ModesArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.chosen()?;
        run(&chosen.model, &self.common.parameters(&chosen.model)?, self.common.json)
    }
}

pub fn run(model: &Model, parameters: &[f64], as_json: bool) -> Result<()> {
    let modes = Modes::new(&Mechanics::assemble(model, parameters));
    let n = model.dof();
    let coordinates: Vec<&str> = model.states[..n].iter().map(|s| s.0.as_str()).collect();
    let shapes: Vec<Vec<f64>> = (0..n).map(|k| modes.shapes.column(k).iter().copied().collect()).collect();
    if as_json {
        let out = json!({
            "model": model.name,
            "linearized": !model.is_linear(),
            "omega": modes.omega,
            "zeta": modes.zeta,
            "modal_damping": modes.modal_damping,
            "shapes": shapes,
            "coordinates": coordinates,
        });
        print_json(&out);
        return Ok(());
    }
    if let Some(note) = args::linearization(model, "everything below", "`ridefmu simulate` runs the model itself") {
        println!("{note}");
    }
    println!("{}: undamped modes (shapes mass-normalized, u^T M u = I)", model.name);
    print!("{:>4} {:>12} {:>10} {:>8}", "mode", "omega rad/s", "f Hz", "zeta");
    for c in &coordinates {
        print!(" {c:>14}");
    }
    println!();
    for (k, shape) in shapes.iter().enumerate() {
        print!("{:>4} {:>12.4} {:>10.4} {:>8.4}", k + 1, modes.omega[k], modes.omega[k] / std::f64::consts::TAU, modes.zeta[k]);
        for x in shape {
            print!(" {x:>14.6}");
        }
        println!();
    }
    Ok(())
}
