//! Which variables an output or calculated parameter depends on, found by evaluating the model
//! at generic parameter values (distinct, irregular, positive), where a zero is a structural
//! zero: the same arithmetic runs with and without a perturbation of an unrelated known, so
//! the result is bit-identical exactly when there is no dependency.

use crate::simulator::Simulator;
use crate::spec::{Causality, Role, Spec};

/// How an output's direct dependency on an input behaves (FMI `dependenciesKind`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The coefficient is a constant (e.g. a deflection's `-1` on its road elevation).
    Constant,
    /// The coefficient changes with tunable parameters.
    Tunable,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Constant => "constant",
            Kind::Tunable => "tunable",
        }
    }
}

/// Generic value number `i` of a set: positive, irregular, different for each `(i, set)`.
fn generic(i: usize, set: usize) -> f64 {
    let golden = 0.618_033_988_749_895;
    0.5 + ((i as f64 + 1.0) * golden + set as f64 * 0.414_213_562_373_095).fract()
}

fn generic_parameters(spec: &Spec, set: usize) -> Vec<f64> {
    (0..spec.parameters.len()).map(|i| generic(i, set)).collect()
}

/// Which rows of the linear model a dependency list is for.
#[derive(Clone, Copy)]
pub enum Rows {
    /// Outputs, `y = C x + D u`.
    Outputs,
    /// State derivatives, `ẋ = A x + B u`.
    Derivatives,
}

/// Dependencies of every output or state derivative on the continuous states and inputs, as
/// `(variable index, kind)` in ascending variable order.
pub fn linear_dependencies(spec: &'static Spec, rows: Rows) -> Vec<Vec<(usize, Kind)>> {
    let matrix = |set: usize| {
        let mut sim = Simulator::new(spec);
        set_all_parameters(&mut sim, &generic_parameters(spec, set));
        let ss = sim.state_space();
        let (left, right) = match rows {
            Rows::Outputs => (&ss.c, &ss.d),
            Rows::Derivatives => (&ss.a, &ss.b),
        };
        let mut m = left.clone().resize_horizontally(left.ncols() + right.ncols(), 0.0);
        m.columns_mut(left.ncols(), right.ncols()).copy_from(right);
        m
    };
    let (first, second) = (matrix(0), matrix(1));
    let states = spec.states.len();
    let variable = |z: usize| if z < states { spec.state_variable(z) } else { input_variable(spec, z - states) };
    (0..first.nrows())
        .map(|r| {
            let mut deps: Vec<(usize, Kind)> = (0..first.ncols())
                .filter(|&z| first[(r, z)] != 0.0)
                .map(|z| (variable(z), if first[(r, z)] == second[(r, z)] { Kind::Constant } else { Kind::Tunable }))
                .collect();
            deps.sort_by_key(|d| d.0);
            deps
        })
        .collect()
}

/// The knowns each initial unknown (outputs, calculated parameters and state derivatives, in
/// variable order) depends on: parameters, start values and inputs, as variable indices.
pub fn initial_dependencies(spec: &'static Spec) -> Vec<(usize, Vec<usize>)> {
    let knowns: Vec<usize> = (0..spec.variables.len())
        .filter(|&v| matches!(spec.variables[v].causality, Causality::Parameter | Causality::Input))
        .collect();
    let base: Vec<f64> = knowns.iter().map(|&v| generic(v, 2)).collect();
    let reference = initial_unknowns(spec, &knowns, &base);
    let mut dependencies: Vec<(usize, Vec<usize>)> = reference.iter().map(|&(v, _)| (v, Vec::new())).collect();
    for (k, &known) in knowns.iter().enumerate() {
        let mut perturbed = base.clone();
        perturbed[k] *= 1.25;
        for (deps, (&(_, a), (_, b))) in
            dependencies.iter_mut().zip(reference.iter().zip(initial_unknowns(spec, &knowns, &perturbed)))
        {
            if a.to_bits() != b.to_bits() {
                deps.1.push(known);
            }
        }
    }
    dependencies
}

fn set_all_parameters(sim: &mut Simulator, values: &[f64]) {
    let changes: Vec<(usize, f64)> = values.iter().copied().enumerate().collect();
    sim.set_parameters(&changes).expect("generic parameters are physical");
}

fn input_variable(spec: &Spec, input: usize) -> usize {
    spec.variables.iter().position(|v| v.role == Role::Input(input)).expect("every input is a variable")
}

/// Values of the initial unknowns when the knowns take `values`.
fn initial_unknowns(spec: &'static Spec, knowns: &[usize], values: &[f64]) -> Vec<(usize, f64)> {
    let mut sim = Simulator::new(spec);
    let mut parameters = Vec::new();
    for (&v, &value) in knowns.iter().zip(values) {
        match spec.variables[v].role {
            Role::Parameter(i) => parameters.push((i, value)),
            Role::Start(i) => sim.set_start(i, value).expect("finite"),
            Role::Input(i) => sim.set_input(i, value).expect("finite"),
            _ => unreachable!("knowns are parameters and inputs"),
        }
    }
    sim.set_parameters(&parameters).expect("generic parameters are physical");
    spec.variables
        .iter()
        .enumerate()
        .filter_map(|(v, var)| {
            let value = match var.role {
                Role::Output(i) => sim.output(i),
                Role::ModalOmega(k) => sim.modes().omega[k],
                Role::ModalZeta(k) => sim.modes().zeta[k],
                Role::Derivative(j) => sim.state_derivative(j),
                _ => return None,
            };
            Some((v, value))
        })
        .collect()
}
