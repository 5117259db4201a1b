//! A ride model as an FMU: its variable table and the unit that runs it on a [`Simulator`].

use std::sync::Arc;

use super::access;
use super::state::{Reader, Writer};
use super::{Capabilities, Known, NONE, Role, Start, Table, Type, Unit, Unknown, Usage, Variable};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{Bound, Model, Quantity};
use ridefmu_core::piecewise::Piecewise;
use ridefmu_core::si::Unit as SiUnit;
use ridefmu_core::simulator::{Simulator, Snapshot};

/// The highest output derivative order served: exact from the state space.
pub const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 3;

const CAPABILITIES: Capabilities = Capabilities {
    can_interpolate_inputs: true,
    max_output_derivative_order: MAX_OUTPUT_DERIVATIVE_ORDER,
    provides_directional_derivative: true,
};

/// A Real variable of the model's unit.
fn real(name: impl Into<String>, description: impl Into<String>, usage: Usage, unit: SiUnit, role: Role) -> Variable {
    Variable::new(name, description, Type::Real, usage, Some(unit), role)
}

/// The variable table of a model: parameters, start values, inputs, outputs, modal results
/// and, last so that the Co-Simulation value references stay put, `der(...)` of every state
/// and a nonlinear model's event indicators.
pub fn table(model: &Arc<Model>, resource: String) -> Table {
    let mut vars = parameters(model);
    vars.extend(signals(model));
    vars.extend(modal_results(model));
    let derivatives = derivatives(model, &vars);
    vars.extend(derivatives);
    vars.extend(event_indicators(model));
    let description = if model.source.is_empty() { model.description.clone() } else { format!("{} ({})", model.description, model.source) };
    Table::new(model.name.clone(), description, vars, CAPABILITIES, resource)
}

fn parameters(model: &Model) -> Vec<Variable> {
    let mut vars = Vec::new();
    for (i, p) in model.parameters.iter().enumerate() {
        // FMI's min is inclusive: a strictly positive quantity gets no min, its description
        // states the bound.
        let (min, description) = match p.bound {
            Bound::NonNegative => (Some(0.0), p.description.clone()),
            Bound::Positive => (None, format!("{} (> 0)", p.description)),
            Bound::Finite => (None, p.description.clone()),
        };
        vars.push(Variable {
            start: Some(Start::Real(p.default)),
            min,
            ..real(p.name.clone(), description, Usage::TUNABLE_PARAMETER, p.unit, Role::Parameter(i))
        });
    }
    for (j, (name, unit)) in model.states.iter().enumerate() {
        vars.push(Variable {
            start: Some(Start::Real(0.0)),
            ..real(
                format!("start.{name}"),
                format!("Initial value of {name} (deviation from static equilibrium)"),
                Usage::FIXED_PARAMETER,
                *unit,
                Role::Start(j),
            )
        });
    }
    vars
}

/// The inputs, then the outputs.
fn signals(model: &Model) -> Vec<Variable> {
    let inputs = model.inputs.iter().enumerate().map(|(i, input)| Variable {
        start: Some(Start::Real(0.0)),
        ..real(input.name.clone(), input.description.clone(), Usage::INPUT, input.unit, Role::Input(i))
    });
    let outputs = model
        .outputs
        .iter()
        .enumerate()
        .map(|(o, output)| real(output.name.clone(), output.description.clone(), Usage::OUTPUT, output.unit, Role::Output(o)));
    inputs.chain(outputs).collect()
}

/// The natural frequencies, then the modal damping ratios.
fn modal_results(model: &Model) -> Vec<Variable> {
    let n = model.dof();
    let omegas = (0..n).map(|k| {
        real(
            format!("modal.omega[{}]", k + 1),
            format!("Undamped natural frequency {} (ascending), from det(K - omega^2 M) = 0", k + 1),
            Usage::CALCULATED_PARAMETER,
            SiUnit::RadPerS,
            Role::Calculated(k),
        )
    });
    let zetas = (0..n).map(|k| {
        real(
            format!("modal.zeta[{}]", k + 1),
            format!(
                "Modal damping ratio of mode {}: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)",
                k + 1
            ),
            Usage::CALCULATED_PARAMETER,
            SiUnit::One,
            Role::Calculated(n + k),
        )
    });
    omegas.chain(zetas).collect()
}

/// `der(...)` of every state, each linked to the output that is its state among `vars`.
fn derivatives(model: &Model, vars: &[Variable]) -> Vec<Variable> {
    let n = model.dof();
    let state_variable = |j: usize| {
        let quantity = if j < n { Quantity::Displacement(j) } else { Quantity::Velocity(j - n) };
        let o = model.outputs.iter().position(|o| o.quantity == quantity).expect("every state is an output");
        vars.iter().position(|v| v.role == Role::Output(o)).expect("every output is a variable")
    };
    model
        .states
        .iter()
        .enumerate()
        .map(|(j, (name, _))| {
            let unit = model.coordinates[j % n].motion.units()[j / n + 1];
            Variable {
                derivative: Some(state_variable(j)),
                ..real(format!("der({name})"), format!("Time derivative of {name}"), Usage::CALCULATED_LOCAL, unit, Role::Derivative(j))
            }
        })
        .collect()
}

/// A nonlinear model's event indicators: local variables, so that FMI 3.0's ModelStructure
/// can name them.
fn event_indicators(model: &Arc<Model>) -> Vec<Variable> {
    let piecewise = Piecewise::new(model, &model.defaults());
    let names = piecewise.map_or_else(Vec::new, |p| p.indicator_names());
    names
        .into_iter()
        .enumerate()
        .map(|(k, (name, description, unit))| real(name, description, Usage::CALCULATED_LOCAL, unit, Role::EventIndicator(k)))
        .collect()
}

/// A ride model running behind an FMU instance.
#[derive(Clone)]
pub struct Car {
    table: Arc<Table>,
    sim: Simulator,
    /// Whether initialization has ended: before, a characteristic's forces may pass through
    /// disorder while an importer sets them one by one, and are checked as a whole when it
    /// ends; after, every set keeps them in order.
    initialized: bool,
    /// Where the output with each value reference is in the simulator's cells ([`NONE`] for
    /// any other variable): fixed by the model.
    cell_of: Arc<[u32]>,
}

impl Car {
    pub fn new(table: Arc<Table>, model: Arc<Model>) -> Car {
        Car::on(table, Simulator::new(model))
    }

    /// A fresh instance with `changes` set, its matrices formed once (see
    /// [`Simulator::with_parameters_in_any_order`]).
    pub fn with(table: Arc<Table>, model: Arc<Model>, changes: &[(Role, f64)]) -> Result<Car> {
        finite_changes(&table, changes)?;
        let sim = Simulator::with_parameters_in_any_order(model, &parameter_changes(changes))?;
        let mut car = Car::on(table, sim);
        car.set_starts_and_inputs(changes)?;
        Ok(car)
    }

    fn on(table: Arc<Table>, sim: Simulator) -> Car {
        let sources = sim.output_sources();
        let cell_of = table.output_of.iter().map(|&o| if o == NONE { NONE } else { sources[o as usize] }).collect();
        Car { table, sim, initialized: false, cell_of }
    }

    /// The start values and inputs among `changes`, checked finite.
    fn set_starts_and_inputs(&mut self, changes: &[(Role, f64)]) -> Result<()> {
        for &(role, value) in changes {
            match role {
                Role::Start(j) => self.sim.set_start(j, value)?,
                Role::Input(i) => self.sim.set_input(i, value)?,
                _ => {}
            }
        }
        Ok(())
    }

    fn model(&self) -> &Model {
        self.sim.model()
    }
}

/// Refuses a change to a value that is not finite, naming its variable.
fn finite_changes(table: &Table, changes: &[(Role, f64)]) -> Result<()> {
    match changes.iter().find(|(_, value)| !value.is_finite()) {
        Some(&(role, value)) => {
            let name = &table.variables[table.with_role(role).expect("a role of the table")].name;
            Err(Error::NotFinite { what: name.clone(), value })
        }
        None => Ok(()),
    }
}

/// The parameters among `changes`, by their index in the model.
fn parameter_changes(changes: &[(Role, f64)]) -> Vec<(usize, f64)> {
    changes.iter().filter_map(|&(role, v)| if let Role::Parameter(i) = role { Some((i, v)) } else { None }).collect()
}

/// Reads the outputs with value references `vrs` from the simulator's `cells` through
/// `cell_of`; `false` when one of them is no output (a cell past the end, [`NONE`]).
#[inline(always)]
fn read(cells: &[f64], cell_of: &[u32], vrs: &[u32], values: &mut [f64]) -> bool {
    vrs.iter().zip(values).all(|(&vr, value)| match cell_of.get(vr as usize).and_then(|&cell| cells.get(cell as usize)) {
        Some(&y) => {
            *value = y;
            true
        }
        None => false,
    })
}

impl Unit for Car {
    fn table(&self) -> &Arc<Table> {
        &self.table
    }

    fn reset(&mut self) {
        self.sim = Simulator::new(self.sim.model().clone());
        self.initialized = false;
    }

    /// The characteristics' order, as a whole: set one by one, their forces could not be.
    fn initialize(&mut self) -> Result<()> {
        self.sim.check_characteristics()?;
        self.initialized = true;
        Ok(())
    }

    fn real(&mut self, role: Role) -> f64 {
        let n = self.model().dof();
        match role {
            Role::Parameter(i) => self.sim.parameter(i),
            Role::Start(j) => self.sim.start(j),
            Role::Input(i) => self.sim.input(i),
            Role::Output(o) => self.sim.output(o),
            Role::Calculated(k) if k < n => self.sim.modes().omega[k],
            Role::Calculated(k) => self.sim.modes().zeta[k - n],
            Role::Derivative(j) => self.sim.state_derivative(j),
            Role::EventIndicator(k) => {
                let mut all = vec![0.0; self.table.event_indicators()];
                self.sim.indicators(&mut all);
                all[k]
            }
        }
    }

    #[inline]
    fn output(&mut self, o: usize) -> f64 {
        self.sim.output(o)
    }

    fn set_reals(&mut self, changes: &[(Role, f64)]) -> Result<()> {
        finite_changes(&self.table, changes)?;
        let parameters = parameter_changes(changes);
        match parameters.is_empty() {
            true => {}
            false if self.initialized => self.sim.set_parameters(&parameters)?,
            false => self.sim.set_parameters_in_any_order(&parameters)?,
        }
        // Everything is checked: nothing below can fail.
        self.set_starts_and_inputs(changes)
    }

    #[inline(always)]
    fn read_outputs(&mut self, vrs: &[u32], values: &mut [f64]) -> bool {
        // A step leaves them fresh; where they are not (inputs set since), computing them is a
        // call, left to the caller's general path so that this one makes none.
        self.sim.fresh_outputs().is_some_and(|cells| read(cells, &self.cell_of, vrs, values))
    }

    #[inline(always)]
    fn inputs_mut(&mut self) -> &mut [f64] {
        self.sim.inputs_mut()
    }

    fn time(&self) -> f64 {
        self.sim.time()
    }

    fn set_time(&mut self, time: f64) {
        self.sim.set_time(time);
    }

    #[inline(always)]
    fn step(&mut self, start: f64, h: f64) -> Result<()> {
        self.sim.step_from(start, h)
    }

    /// The common case only, without a call: see [`Simulator::try_step_from`].
    #[inline(always)]
    fn try_step(&mut self, current: f64, h: f64, stop: Option<f64>) -> bool {
        access::step_admitted(current, h, self.sim.time(), stop) && self.sim.try_step_from(current, h)
    }

    fn set_input_slopes(&mut self, slopes: &[(usize, f64)]) {
        for &(i, slope) in slopes {
            self.sim.set_input_slope(i, slope).expect("the FMI layer passes finite slopes");
        }
    }

    fn output_derivative(&mut self, o: usize, order: u32) -> f64 {
        self.sim.output_derivative(o, order)
    }

    fn states(&self) -> &[f64] {
        self.sim.state()
    }

    fn set_states(&mut self, x: &[f64]) -> Result<()> {
        self.sim.set_state(x)
    }

    fn derivative(&mut self, j: usize) -> f64 {
        self.sim.state_derivative(j)
    }

    fn event_indicators(&mut self, out: &mut [f64]) {
        self.sim.indicators(out);
    }

    fn partial(&mut self, unknown: Unknown, known: Known) -> f64 {
        self.sim.partial(unknown, known)
    }

    /// A table's forces stay at their defaults: independent generic values would put them out
    /// of order, and which variables depend on which does not hinge on them.
    fn generic(&self, role: Role, g: f64) -> f64 {
        match role {
            Role::Parameter(i) if self.model().is_table_force(i) => self.model().parameters[i].default,
            _ => g,
        }
    }

    fn save(&self, out: &mut Writer) {
        let s = self.sim.snapshot();
        for values in [&s.parameters, &s.start, &s.state, &s.inputs, &s.input_slopes] {
            out.f64s(values);
        }
        out.f64(s.time);
        // A linear model has no region: its states stay as they were.
        if self.sim.is_nonlinear() {
            out.u32(s.region.len() as u32);
            s.region.iter().for_each(|&r| out.u32(r.into()));
        }
    }

    fn load(&self, r: &mut Reader) -> Result<Car> {
        let mut snapshot = Snapshot {
            parameters: r.f64s()?,
            start: r.f64s()?,
            state: r.f64s()?,
            inputs: r.f64s()?,
            input_slopes: r.f64s()?,
            time: r.f64()?,
            region: Vec::new(),
        };
        if self.sim.is_nonlinear() {
            // `restore` checks the region fits the model; a length is checked before it is used.
            let len = r.u32()? as usize;
            if len > 3 * self.model().elements.len() {
                return Err(Error::Invalid(format!("the saved region's length {len} does not fit {}", self.model().name)));
            }
            for _ in 0..len {
                snapshot.region.push(u16::try_from(r.u32()?).map_err(|_| Error::Invalid("a saved region segment is out of range".into()))?);
            }
        }
        let sim = Simulator::restore(self.sim.model().clone(), &snapshot)?;
        Ok(Car { table: self.table.clone(), sim, initialized: self.initialized, cell_of: self.cell_of.clone() })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::{Definition, Unit};

    /// A car made with its parameters set ([`Car::with`], the matrices formed once) is the car
    /// made at its defaults and then set, bit for bit: its saved state, outputs and state
    /// derivatives, and after steps that hold and slope the inputs, for every shipped and
    /// example car.
    #[test]
    fn a_car_made_with_its_parameters_is_the_one_made_then_set() {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
        let examples = std::fs::read_dir(&folder).expect("the example model files").map(|entry| {
            let path = entry.expect("an example model file").path();
            Definition::from_resource(&path.display().to_string(), &std::fs::read_to_string(&path).expect("readable")).expect("valid")
        });
        for definition in Definition::shipped().into_iter().chain(examples) {
            let Some(model) = definition.model() else { continue };
            let table = &definition.table;
            let probe = Car::new(table.clone(), model.clone());
            // Every Real parameter, start value and input moved a little (a table's forces stay).
            let changes: Vec<(Role, f64)> = table
                .slots
                .iter()
                .filter(|s| s.ty == Type::Real && matches!(s.role, Role::Parameter(_) | Role::Start(_) | Role::Input(_)))
                .enumerate()
                .map(|(k, s)| (s.role, probe.generic(s.role, 0.7 + 0.01 * (k % 13) as f64)))
                .collect();
            let mut made = Car::with(table.clone(), model.clone(), &changes).expect("admissible values");
            let mut set = Car::new(table.clone(), model.clone());
            set.set_reals(&changes).expect("admissible values");
            let saved = |car: &Car| {
                let mut out = Writer::default();
                car.save(&mut out);
                out.bytes
            };
            let outputs = |car: &mut Car| -> Vec<u64> {
                let mut values: Vec<f64> = (0..model.outputs.len()).map(|o| car.output(o)).collect();
                values.extend((0..model.states.len()).map(|j| car.derivative(j)));
                values.into_iter().map(f64::to_bits).collect()
            };
            assert_eq!(saved(&made), saved(&set), "{}", model.name);
            assert_eq!(outputs(&mut made), outputs(&mut set), "{}", model.name);
            for step in 0..6 {
                let slopes: Vec<(usize, f64)> = (0..model.inputs.len()).map(|i| (i, if step % 2 == 1 { 0.3 } else { 0.0 })).collect();
                for car in [&mut made, &mut set] {
                    car.set_input_slopes(&slopes);
                    car.step(step as f64 * 0.01, 0.01).expect("a step");
                }
                assert_eq!(outputs(&mut made), outputs(&mut set), "{} after step {step}", model.name);
            }
        }
    }
}
