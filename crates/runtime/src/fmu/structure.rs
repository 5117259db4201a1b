//! Which variables an output, state derivative or calculated parameter depends on, found by
//! evaluating the unit at generic parameter values (distinct, irregular, admissible), where a
//! zero is a structural zero: the same arithmetic runs with and without a perturbation of an
//! unrelated known, so the result is bit-identical exactly when there is no dependency. A car's
//! parameters are tried on the matrices its unknowns are read from (see `CarMatrices`).
//! Integer parameters select among behaviours (a road's profile, say): the analysis is repeated
//! with each of them at every other admissible value, and the dependencies are the union.

use ridefmu_core::error::{Error, Result};

use ridefmu_core::assembly::{Mechanics, StateSpace};
use ridefmu_core::model::Model;

use super::{AnyUnit, Causality, Definition, Known, Role, Start, Table, Type, Unknown};

/// How an output's direct dependency on an input behaves (FMI `dependenciesKind`), from the
/// most to the least particular.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Kind {
    /// The coefficient is a constant (e.g. a deflection's `-1` on its road elevation).
    Constant,
    /// The coefficient changes with tunable parameters.
    Tunable,
    /// The coefficient changes with the states or inputs: a nonlinear dependency.
    Dependent,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Constant => "constant",
            Kind::Tunable => "tunable",
            Kind::Dependent => "dependent",
        }
    }
}

/// The generic value sets the dependencies on parameters and start values are found at: a
/// law that switches (a semi-active damper, a bump stop) shows each of its regions at one of
/// them.
const GENERIC_SETS: [usize; 4] = [2, 5, 6, 7];

/// The generic sets `definition` is probed at: a linear car has one region, and each of its
/// unknowns is a rational function of the parameters (model files' expressions have no
/// branches) or an eigenvalue of such matrices, so one generic set shows every dependency
/// there is; the others are probed at all of [`GENERIC_SETS`].
fn generic_sets(definition: &Definition) -> &'static [usize] {
    match definition.model() {
        Some(model) if model.is_linear() => &GENERIC_SETS[..1],
        _ => &GENERIC_SETS,
    }
}

/// Every pass of a probe: each setting of the Integer parameters at each generic set.
fn passes(definition: &Definition) -> impl Iterator<Item = (Vec<(Role, i32)>, usize)> + use<> {
    let sets = generic_sets(definition);
    integer_settings(definition).into_iter().flat_map(move |i| sets.iter().map(move |&set| (i.clone(), set)))
}

/// Generic value number `i` of a set: positive, irregular, different for each `(i, set)`.
fn generic(i: usize, set: usize) -> f64 {
    let golden = 0.618_033_988_749_895;
    0.5 + ((i as f64 + 1.0) * golden + set as f64 * 0.414_213_562_373_095).fract()
}

/// Integer parameter values to evaluate at: none changed (the defaults), then each Integer
/// parameter alone at each other value of its range, or at one other value where it has none.
fn integer_settings(definition: &Definition) -> Vec<Vec<(Role, i32)>> {
    let mut settings = vec![Vec::new()];
    for v in definition.table.variables.iter().filter(|v| v.ty == Type::Integer && v.causality == Causality::Parameter) {
        let Some(Start::Integer(default)) = v.start else { continue };
        let values: Vec<i32> = match (v.min, v.max) {
            (Some(lo), Some(hi)) => (lo as i32..=hi as i32).filter(|&k| k != default).collect(),
            _ => vec![default.wrapping_add(1)],
        };
        settings.extend(values.into_iter().map(|k| vec![(v.role, k)]));
    }
    settings
}

/// Why a model cannot be probed at generic values: a model file's car that is not physical
/// there (its expressions overflow, say), though it is at its defaults.
fn unprobed(error: Error) -> Error {
    Error::Invalid(format!(
        "packaging evaluates the model with every parameter between 0.5 and 1.9 (in its unit) to find which variables depend on which, and there it fails: {error}; make the model physical for such values too (a parameter's expression that overflows or divides by zero)"
    ))
}

/// A fresh instance with the Integer parameters of `integers` and every Real parameter at its
/// generic value of `set`.
fn generic_unit(definition: &Definition, probe: &AnyUnit, set: usize, integers: &[(Role, i32)]) -> Result<AnyUnit> {
    let changes: Vec<(Role, f64)> = definition
        .table
        .slots
        .iter()
        .filter_map(|s| match (s.ty, s.role) {
            (Type::Real, Role::Parameter(i)) => Some((s.role, probe.generic(s.role, generic(i, set)))),
            _ => None,
        })
        .collect();
    definition.instantiate_with(integers, &changes).map_err(unprobed)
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
/// `(variable index, kind)` in ascending variable order. The partials are taken at two generic
/// parameter sets and, for the first, at two generic states and inputs: a partial that moves
/// with the state or inputs is a nonlinear dependency.
pub fn linear_dependencies(definition: &Definition, rows: Rows) -> Result<LinearDependencies> {
    let table = &definition.table;
    let knowns: Vec<(usize, Known)> = (0..table.states.len())
        .map(|j| (table.states[j], Known::State(j)))
        .chain(table.slots.iter().enumerate().filter_map(|(v, s)| match (s.ty, s.role) {
            (Type::Real, Role::Input(i)) => Some((v, Known::Input(i))),
            _ => None,
        }))
        .collect();
    let unknowns: Vec<Unknown> = match rows {
        Rows::Outputs => (0..table.count(Causality::Output)).map(Unknown::Output).collect(),
        Rows::Derivatives => (0..table.states.len()).map(Unknown::Derivative).collect(),
    };
    let probe = definition.instantiate();
    // A unit at generic states and inputs of set `at`.
    let unit_at = |set: usize, at: usize, integers: &[(Role, i32)]| {
        let mut unit = generic_unit(definition, &probe, set, integers)?;
        let x: Vec<f64> = (0..table.states.len()).map(|j| generic(j, at)).collect();
        unit.set_states(&x).map_err(unprobed)?;
        let inputs: Vec<(Role, f64)> =
            (0..table.count(Causality::Input)).map(|i| (Role::Input(i), unit.generic(Role::Input(i), generic(i, at)))).collect();
        unit.set_reals(&inputs).map_err(unprobed)?;
        Ok::<_, Error>(unit)
    };
    let matrix = |set: usize, at: usize, integers: &[(Role, i32)]| -> Result<Vec<Vec<f64>>> {
        let mut unit = unit_at(set, at, integers)?;
        Ok(unknowns.iter().map(|&u| knowns.iter().map(|&(_, k)| unit.partial(u, k)).collect::<Vec<f64>>()).collect())
    };
    // Whether moving one input alone moves an output: a law that switches on an input's sign
    // (a semi-active damper) depends on it where its partial is 0 on both sides. Each input is
    // moved to its value of the next set on one unit, and set back.
    let jumps = |integers: &[(Role, i32)]| -> Result<Vec<Vec<bool>>> {
        let outputs = |unit: &mut AnyUnit| -> Vec<u64> { (0..unknowns.len()).map(|o| unit.output(o).to_bits()).collect() };
        let mut unit = unit_at(0, 3, integers)?;
        let base = outputs(&mut unit);
        let moved: Vec<Option<Vec<u64>>> = knowns
            .iter()
            .map(|&(_, k)| match k {
                Known::Input(i) => {
                    let role = Role::Input(i);
                    let (was, moved) = (unit.real(role), unit.generic(role, generic(i, 4)));
                    moved_and_back(&mut unit, role, moved, was, |unit| Ok(outputs(unit))).map(Some)
                }
                Known::State(_) => Ok(None),
            })
            .collect::<Result<_>>()?;
        Ok((0..unknowns.len()).map(|r| moved.iter().map(|m| m.as_ref().is_some_and(|m| m[r] != base[r])).collect()).collect())
    };
    let mut found: Vec<Vec<Option<Kind>>> = vec![vec![None; knowns.len()]; unknowns.len()];
    for integers in integer_settings(definition) {
        let (base, moved, other) = (matrix(0, 3, &integers)?, matrix(0, 4, &integers)?, matrix(1, 3, &integers)?);
        let jumped = match rows {
            Rows::Outputs => jumps(&integers)?,
            Rows::Derivatives => vec![vec![false; knowns.len()]; unknowns.len()],
        };
        for (r, row) in found.iter_mut().enumerate() {
            for (k, kind) in row.iter_mut().enumerate() {
                let (a, b, c) = (base[r][k], moved[r][k], other[r][k]);
                if a == 0.0 && b == 0.0 && c == 0.0 && !jumped[r][k] {
                    continue;
                }
                let here = if a != b || jumped[r][k] && a == 0.0 && b == 0.0 {
                    Kind::Dependent
                } else if a != c {
                    Kind::Tunable
                } else {
                    Kind::Constant
                };
                *kind = Some(kind.map_or(here, |k| k.max(here)));
            }
        }
    }
    Ok(found
        .into_iter()
        .map(|row| {
            let mut deps: Vec<(usize, Kind)> = knowns.iter().zip(row).filter_map(|(&(v, _), kind)| kind.map(|k| (v, k))).collect();
            deps.sort_by_key(|d| d.0);
            deps
        })
        .collect())
}

/// The knowns whose value, not only their Jacobian entry, moves an output or state derivative
/// at generic states and inputs: the Real parameters it depends on (in variable order), and
/// whether it depends on time itself. FMI 3.0 lists these among the dependencies too.
pub fn value_dependencies(definition: &Definition, rows: Rows) -> Result<&ValueDependencies> {
    let found = found(definition, &|| {})?;
    Ok(match rows {
        Rows::Outputs => &found.outputs,
        Rows::Derivatives => &found.derivatives,
    })
}

/// The knowns each initial unknown (in variable order) depends on: parameters, start values
/// and inputs, as variable indices. A String parameter (a file name) has no generic value to
/// try; it is listed for every initial unknown that depends on another parameter — a superset,
/// which is what the standard asks of a dependency list.
pub fn initial_dependencies(definition: &Definition) -> Result<&Dependencies> {
    Ok(&found(definition, &|| {})?.initial)
}

/// How many steps [`probe`] takes (an instance made, or a parameter's matrices formed): what a
/// progress bar counts.
pub fn probes(definition: &Definition) -> u64 {
    let table = &definition.table;
    let parameters = (0..table.variables.len())
        .filter(|&v| table.slots[v].ty == Type::Real && matches!(table.slots[v].role, Role::Parameter(_)))
        .count();
    // Per pass: the instance everything but the parameters is tried on, one step per
    // parameter, and where an Integer parameter is moved the initial unknowns' reference
    // without it.
    passes(definition).map(|(integers, _)| 1 + parameters + usize::from(!integers.is_empty())).sum::<usize>() as u64
}

/// Finds the dependencies every description lists ([`initial_dependencies`] and
/// [`value_dependencies`]) ahead of writing them, calling `probed` after each step it takes
/// ([`probes`] of them): the one part of packaging that grows with a model's size, to
/// show progress on.
pub fn probe(definition: &Definition, probed: &dyn Fn()) {
    let _ = found(definition, probed);
}

/// What the probes found, once per definition for every description.
pub struct Found {
    initial: Dependencies,
    outputs: ValueDependencies,
    derivatives: ValueDependencies,
}

fn found<'a>(definition: &'a Definition, probed: &dyn Fn()) -> Result<&'a Found> {
    definition.found.get_or_init(|| probe_dependencies(definition, probed)).as_ref().map_err(Clone::clone)
}

/// Per unknown (a variable index), the knowns it depends on.
pub type Dependencies = Vec<(usize, Vec<usize>)>;

/// Per output or state derivative, its `(known, kind)` dependencies ([`linear_dependencies`]).
pub type LinearDependencies = Vec<Vec<(usize, Kind)>>;

/// Per output or state derivative, the parameters it depends on and whether on time
/// ([`value_dependencies`]).
pub type ValueDependencies = Vec<(Vec<usize>, bool)>;

/// Whether a variable is an initial unknown: an output, a calculated parameter or a state
/// derivative.
pub fn is_initial_unknown(role: Role) -> bool {
    matches!(role, Role::Output(_) | Role::Calculated(_) | Role::Derivative(_))
}

/// What `read` reads of `unit` with the Real of `role` (a start value or an input, which
/// changes no matrix) set to `moved`, the value then set back to `was`.
fn moved_and_back<T>(unit: &mut AnyUnit, role: Role, moved: f64, was: f64, read: impl FnOnce(&mut AnyUnit) -> Result<T>) -> Result<T> {
    unit.set_reals(&[(role, moved)]).map_err(unprobed)?;
    let read = read(unit)?;
    unit.set_reals(&[(role, was)]).map_err(unprobed)?;
    Ok(read)
}

/// Adds `known` to the dependencies of every unknown `u` where `moved(u)`.
fn add_where(deps: &mut [Vec<usize>], moved: impl Fn(usize) -> bool, known: usize) {
    for (u, deps) in deps.iter_mut().enumerate() {
        if moved(u) && !deps.contains(&known) {
            deps.push(known);
        }
    }
}

/// Adds `known` to the dependencies of every unknown whose bits differ between `reference` and
/// `changed`.
fn add_where_changed(deps: &mut [Vec<usize>], reference: &[u64], changed: &[u64], known: usize) {
    add_where(deps, |u| reference[u] != changed[u], known);
}

/// The matrices a car's unknowns are read from, at one set of parameter values: `M`, `K`'s
/// factor `F` and `C`, which its modes are of (`K u = ω² M u`; `ζ` from `C` too), and for a
/// linear car `[A B; C D]`, whose rows are its state derivatives and outputs.
///
/// A parameter moves an unknown where it moves an entry of these: the entries are sums of a
/// few products, which move wherever the parameter enters. The unknowns themselves can move by
/// less than their roundoff (a mode of a long chain, where the parameter acts far from where
/// the mode lives), so that probing them would miss dependencies there are.
struct CarMatrices {
    modes: [Vec<f64>; 3],
    state_space: Option<StateSpace>,
}

/// Which of a car's unknowns a parameter moved (see [`CarMatrices`]): `ω`, `ζ`, and for a
/// linear car each output and state derivative.
struct Moved {
    omega: bool,
    zeta: bool,
    outputs: Vec<bool>,
    derivatives: Vec<bool>,
}

impl Moved {
    /// Whether the unknown with `role` moved, in a car of `dof` coordinates.
    fn moves(&self, role: Role, dof: usize) -> bool {
        match role {
            Role::Calculated(c) if c < dof => self.omega,
            Role::Calculated(_) => self.zeta,
            Role::Output(o) => self.outputs.get(o) == Some(&true),
            Role::Derivative(j) => self.derivatives.get(j) == Some(&true),
            _ => false,
        }
    }
}

impl CarMatrices {
    /// At the reals (`reals`, as in [`probe_dependencies`]) with the values `values`, the state
    /// space where `linear`.
    fn new(model: &Model, table: &Table, reals: &[usize], values: &[f64], linear: bool) -> Result<CarMatrices> {
        let changes: Vec<(usize, f64)> = reals
            .iter()
            .zip(values)
            .filter_map(|(&v, &x)| if let Role::Parameter(i) = table.slots[v].role { Some((i, x)) } else { None })
            .collect();
        let (parameters, state_space) = StateSpace::checked(model, model.defaults(), &changes, false).map_err(unprobed)?;
        let mechanics = Mechanics::assemble(model, &parameters);
        let modes = [mechanics.mass.as_slice(), mechanics.stiffness_factor.as_slice(), mechanics.damping.as_slice()].map(<[f64]>::to_vec);
        Ok(CarMatrices { modes, state_space: linear.then_some(state_space) })
    }

    fn moved(&self, other: &CarMatrices) -> Moved {
        let differ = |a: &[f64], b: &[f64]| a.iter().zip(b).any(|(x, y)| x.to_bits() != y.to_bits());
        let [mass, factor, damping] = [0, 1, 2].map(|i| differ(&self.modes[i], &other.modes[i]));
        // The rows (of `rows`) whose entries differ in either matrix of a row block, each
        // stored by columns.
        let rows = |rows: usize, blocks: [(&[f64], &[f64]); 2]| {
            let mut moved = vec![false; rows];
            for (a, b) in blocks {
                for (a, b) in a.chunks(rows.max(1)).zip(b.chunks(rows.max(1))) {
                    for (moved, (x, y)) in moved.iter_mut().zip(a.iter().zip(b)) {
                        *moved |= x.to_bits() != y.to_bits();
                    }
                }
            }
            moved
        };
        let (outputs, derivatives) = match (&self.state_space, &other.state_space) {
            (Some(s), Some(o)) => (
                rows(s.c.nrows(), [(s.c.as_slice(), o.c.as_slice()), (s.d.as_slice(), o.d.as_slice())]),
                rows(s.a.nrows(), [(s.a.as_slice(), o.a.as_slice()), (s.b.as_slice(), o.b.as_slice())]),
            ),
            _ => (Vec::new(), Vec::new()),
        };
        Moved { omega: mass || factor, zeta: mass || factor || damping, outputs, derivatives }
    }
}

/// [`initial_dependencies`] and [`value_dependencies`], by trying each known's change, `probed`
/// called after each step: a start value or an input on one instance, set and set back; a
/// parameter on an instance of its own, or, for a car, on the matrices its unknowns are read
/// from ([`CarMatrices`]: a linear car's every unknown, a nonlinear one's modes). Each instance
/// serves both lists: the initial unknowns are read as it is made, at its start values and
/// inputs, then the outputs and state derivatives at generic states and other inputs, at two
/// times.
fn probe_dependencies(definition: &Definition, probed: &dyn Fn()) -> Result<Found> {
    let table = &definition.table;
    let is_known = |v: usize| matches!(table.variables[v].causality, Causality::Parameter | Causality::Input);
    let reals: Vec<usize> = (0..table.variables.len()).filter(|&v| table.slots[v].ty == Type::Real && is_known(v)).collect();
    let strings: Vec<usize> = (0..table.variables.len()).filter(|&v| table.slots[v].ty == Type::String && is_known(v)).collect();
    let probe = definition.instantiate();
    let at = |g: &[f64]| -> Vec<f64> { reals.iter().zip(g).map(|(&v, &g)| probe.generic(table.slots[v].role, g)).collect() };
    let initial_unknowns: Vec<usize> = (0..table.variables.len()).filter(|&v| is_initial_unknown(table.slots[v].role)).collect();
    let outputs = table.count(Causality::Output);
    let value_unknowns: Vec<Role> = (0..outputs).map(Role::Output).chain((0..table.states.len()).map(Role::Derivative)).collect();
    let states: Vec<f64> = (0..table.states.len()).map(|j| generic(j, 4)).collect();
    let value_inputs = |set: usize| -> Vec<(Role, f64)> {
        let inputs = table.slots.iter().filter(|s| s.ty == Type::Real && matches!(s.role, Role::Input(_)));
        inputs.enumerate().map(|(k, s)| (s.role, probe.generic(s.role, generic(k, set + 1)))).collect()
    };
    let instance = |integers: &[(Role, i32)], values: &[f64]| -> Result<AnyUnit> {
        let changes: Vec<(Role, f64)> = reals.iter().zip(values).map(|(&v, &x)| (table.slots[v].role, x)).collect();
        definition.instantiate_with(integers, &changes).map_err(unprobed)
    };
    let model = definition.model();
    let linear = model.is_some_and(|m| m.is_linear());
    // A car's modes, and a linear car's every unknown, are found from the matrices they are
    // read from (see [`CarMatrices`]).
    let read_initial = |unit: &mut AnyUnit| -> Vec<u64> {
        let mut read = |role: Role| if model.is_some() && matches!(role, Role::Calculated(_)) { 0 } else { unit.real(role).to_bits() };
        initial_unknowns.iter().map(|&v| read(table.slots[v].role)).collect()
    };
    // Leaves the unit at the generic states and the inputs of `set`.
    let read_values = |unit: &mut AnyUnit, set: usize, time: f64| -> Result<Vec<u64>> {
        unit.set_reals(&value_inputs(set)).map_err(unprobed)?;
        unit.set_states(&states).map_err(unprobed)?;
        unit.set_time(time);
        Ok(value_unknowns.iter().map(|&role| unit.real(role).to_bits()).collect())
    };
    let mut initial: Vec<Vec<usize>> = vec![Vec::new(); initial_unknowns.len()];
    let mut values: Vec<Vec<usize>> = vec![Vec::new(); value_unknowns.len()];
    let mut timed = vec![false; value_unknowns.len()];
    // The union over the behaviours the Integer parameters select, as for the linear ones.
    for (integers, set) in passes(definition) {
        let numbers: Vec<f64> = reals.iter().map(|&v| generic(v, set)).collect();
        let base = at(&numbers);
        let mut unit = instance(&integers, &base)?;
        probed();
        let here = read_initial(&mut unit);
        if !integers.is_empty() {
            let reference = read_initial(&mut instance(&[], &base)?);
            probed();
            for (known, _) in &integers {
                let v = table.with_role_and_type(*known, Type::Integer).expect("an Integer parameter");
                add_where_changed(&mut initial, &reference, &here, v);
            }
        }
        // An input or a start value changes no matrix: each is tried on one instance, set and
        // set back, where a parameter needs an instance of its own.
        let others: Vec<usize> = (0..reals.len()).filter(|&k| !matches!(table.slots[reals[k]].role, Role::Parameter(_))).collect();
        // The reals at `base` but the `k`-th, moved by a quarter of its generic number.
        let moved_value = |k: usize| probe.generic(table.slots[reals[k]].role, numbers[k] * 1.25);
        let perturbed = |k: usize| {
            let mut values = base.clone();
            values[k] = moved_value(k);
            values
        };
        for &k in &others {
            let changed = moved_and_back(&mut unit, table.slots[reals[k]].role, moved_value(k), base[k], |unit| Ok(read_initial(unit)))?;
            add_where_changed(&mut initial, &here, &changed, reals[k]);
        }
        let reference = read_values(&mut unit, set, 0.5)?;
        let later = read_values(&mut unit, set, 1.75)?;
        for (timed, (a, b)) in timed.iter_mut().zip(reference.iter().zip(&later)) {
            *timed |= a != b;
        }
        for &k in others.iter().filter(|&&k| table.variables[reals[k]].causality == Causality::Parameter) {
            let changed =
                moved_and_back(&mut unit, table.slots[reals[k]].role, moved_value(k), base[k], |unit| read_values(unit, set, 0.5))?;
            add_where_changed(&mut values, &reference, &changed, reals[k]);
        }
        let matrices = |values: &[f64]| model.map(|model| CarMatrices::new(model, table, &reals, values, linear)).transpose();
        let at_base = matrices(&base)?;
        for k in (0..reals.len()).filter(|&k| matches!(table.slots[reals[k]].role, Role::Parameter(_))) {
            let values_k = perturbed(k);
            if let (Some(model), Some(at_base), Some(at_k)) = (model, &at_base, matrices(&values_k)?) {
                let moved = at_base.moved(&at_k);
                add_where(&mut initial, |u| moved.moves(table.slots[initial_unknowns[u]].role, model.dof()), reals[k]);
                add_where(&mut values, |u| moved.moves(value_unknowns[u], model.dof()), reals[k]);
            }
            if !linear {
                let mut changed = instance(&integers, &values_k)?;
                add_where_changed(&mut initial, &here, &read_initial(&mut changed), reals[k]);
                add_where_changed(&mut values, &reference, &read_values(&mut changed, set, 0.5)?, reals[k]);
            }
            probed();
        }
    }
    for deps in &mut initial {
        if deps.iter().any(|&v| matches!(table.slots[v].role, Role::Parameter(_))) {
            deps.extend(&strings);
        }
    }
    for deps in initial.iter_mut().chain(&mut values) {
        deps.sort();
    }
    let mut values: ValueDependencies = values.into_iter().zip(timed).collect();
    let derivatives = values.split_off(outputs);
    Ok(Found { initial: initial_unknowns.into_iter().zip(initial).collect(), outputs: values, derivatives })
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeSet;

    use super::*;

    /// A long chain's dependencies are what its physics says. Every mode moves with every mass
    /// and spring (`dω²/dk = (u_i − u_j)²` and `dω²/dm_i = −ω² u_i²` vanish only where the
    /// mode has a node), and its damping ratio with every damper and both Rayleigh coefficients
    /// too. A mass's acceleration moves with its mass, the rate and damping of each element on
    /// it and the Rayleigh coefficients; the tire's force with its rate, its damping and the
    /// stiffness-proportional coefficient; a displacement, velocity or deflection with none.
    /// At 100 masses a mode far from a parameter moves by less than its roundoff, which probing
    /// the modes themselves missed.
    #[test]
    fn a_long_chain_depends_on_what_its_physics_says() {
        let n = 100;
        let definition = Definition::from_resource("chain.toml", &ridefmu_core::models::chain(n)).expect("a valid chain");
        let table = &definition.table;
        let names = |deps: &[usize]| -> BTreeSet<String> { deps.iter().map(|&v| table.variables[v].name.clone()).collect() };
        let set = |names: &[String]| -> BTreeSet<String> { names.iter().cloned().collect() };
        let body = |i: usize| if i == 0 { "body".to_string() } else { format!("m{i}") };
        let element = |e: usize| if e == n - 1 { "tire".to_string() } else { format!("s{e}") };
        let masses: Vec<String> = (0..n).map(|i| format!("{}.mass", body(i))).collect();
        let springs: Vec<String> = (0..n).map(|e| format!("{}.stiffness", element(e))).collect();
        let dampers: Vec<String> = (0..n).map(|e| format!("{}.damping", element(e))).collect();
        let rayleigh = ["rayleigh.alpha".to_string(), "rayleigh.beta".to_string()];
        let omega = set(&[masses.clone(), springs.clone()].concat());
        let zeta = set(&[masses, springs, dampers, rayleigh.to_vec()].concat());
        let mut modal = 0;
        for (v, deps) in initial_dependencies(&definition).expect("probed") {
            let name = &table.variables[*v].name;
            let expected = match name {
                _ if name.starts_with("modal.omega") => &omega,
                _ if name.starts_with("modal.zeta") => &zeta,
                _ => continue,
            };
            assert_eq!(&names(deps), expected, "{name}");
            modal += 1;
        }
        assert_eq!(modal, 2 * n);
        // Element `e` joins coordinates `e` and `e + 1`; the tire holds the last one.
        let acceleration = |i: usize| {
            let on: Vec<usize> = (0..n).filter(|&e| e == i || e + 1 == i && e < n - 1).collect();
            let mut expected = vec![format!("{}.mass", body(i))];
            expected.extend(on.iter().flat_map(|&e| [format!("{}.stiffness", element(e)), format!("{}.damping", element(e))]));
            set(&[expected, rayleigh.to_vec()].concat())
        };
        let tire_force = set(&["tire.stiffness".into(), "tire.damping".into(), "rayleigh.beta".into()]);
        let expected = |name: &str| match name.rsplit_once('.') {
            Some((b, "a")) => acceleration((0..n).find(|&i| body(i) == b).expect("a mass")),
            Some(("tire", "force")) => tire_force.clone(),
            _ => BTreeSet::new(),
        };
        for (rows, role) in [(Rows::Outputs, Role::Output as fn(usize) -> Role), (Rows::Derivatives, Role::Derivative)] {
            for (r, (deps, timed)) in value_dependencies(&definition, rows).expect("probed").iter().enumerate() {
                let name = &table.variables[table.with_role(role(r)).expect("a variable")].name;
                // A velocity's rate is its mass's acceleration.
                let of = match name.strip_prefix("der(").and_then(|d| d.strip_suffix(".v)")) {
                    Some(b) => format!("{b}.a"),
                    None if name.starts_with("der(") => String::new(),
                    None => name.clone(),
                };
                assert_eq!(names(deps), expected(&of), "{name}");
                assert!(!timed, "{name}");
            }
        }
    }

    /// The progress bar's length is the number of instances the probes make, for every shipped
    /// unit.
    #[test]
    fn probes_counts_the_instances() {
        for definition in Definition::shipped() {
            let made = std::cell::Cell::new(0);
            probe(&definition, &|| made.set(made.get() + 1));
            assert_eq!(made.get(), probes(&definition), "{}", definition.name());
        }
    }
}
