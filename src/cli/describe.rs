//! `ridefmu describe`: what a model is made of — its parameters at the values given, its
//! states, inputs and outputs with their units, and its state space (a nonlinear model's
//! linearization about the static equilibrium).

use clap::Args;
use nalgebra::DMatrix;
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use serde_json::{Value, json};

use super::shared::{Common, ModelArgs};
use crate::args;
use crate::output::print_json;

#[derive(Args)]
pub struct DescribeArgs {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    common: Common,
}

impl DescribeArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.chosen()?;
        let model = &chosen.model;
        let parameters = self.common.parameters(model)?;
        let ss = StateSpace::new(model, &parameters);
        if self.common.json {
            print_json(&to_json(model, &parameters, &ss));
            return Ok(());
        }
        println!("{}: {}", model.name, model.description);
        if let Some(note) = args::linearization(model, "the state space", "`ridefmu simulate` runs the model itself") {
            println!("{note}");
        }
        let width = model.parameters.iter().map(|p| p.name.chars().count()).fold(34, usize::max);
        println!("{:<width$} {:>14} {:>14}  unit", "parameter", "value", "default");
        for (p, value) in model.parameters.iter().zip(&parameters) {
            println!("{:<width$} {:>14} {:>14}  {}", p.name, value, p.default, p.unit.name());
        }
        let names = |list: Vec<(&str, &str)>| list.iter().map(|(n, u)| format!("{n} ({u})")).collect::<Vec<_>>().join(", ");
        println!("states:  {}", names(model.states.iter().map(|(n, u)| (n.as_str(), u.name())).collect()));
        println!("inputs:  {}", names(model.inputs.iter().map(|i| (i.name.as_str(), i.unit.name())).collect()));
        println!("outputs: {}", names(model.outputs.iter().map(|o| (o.name.as_str(), o.unit.name())).collect()));
        println!("state space: {} states, {} inputs, {} outputs (--json prints A, B, C and D)", ss.a.nrows(), ss.b.ncols(), ss.c.nrows());
        Ok(())
    }
}

/// The rows of a matrix.
fn rows(m: &DMatrix<f64>) -> Value {
    json!((0..m.nrows()).map(|i| m.row(i).iter().copied().collect::<Vec<f64>>()).collect::<Vec<_>>())
}

fn to_json(model: &Model, parameters: &[f64], ss: &StateSpace) -> Value {
    let named = |list: Vec<(&str, &str)>| json!(list.iter().map(|(n, u)| json!({"name": n, "unit": u})).collect::<Vec<_>>());
    json!({
        "model": model.name,
        "description": model.description,
        "linear": model.is_linear(),
        "linearized": !model.is_linear(),
        "parameters": model.parameters.iter().zip(parameters).map(|(p, value)| json!({
            "name": p.name, "unit": p.unit.name(), "value": value, "default": p.default, "description": p.description,
        })).collect::<Vec<_>>(),
        "states": named(model.states.iter().map(|(n, u)| (n.as_str(), u.name())).collect()),
        "inputs": named(model.inputs.iter().map(|i| (i.name.as_str(), i.unit.name())).collect()),
        "outputs": named(model.outputs.iter().map(|o| (o.name.as_str(), o.unit.name())).collect()),
        "state_space": {"A": rows(&ss.a), "B": rows(&ss.b), "C": rows(&ss.c), "D": rows(&ss.d)},
    })
}
