//! Which variables an output, state derivative or calculated parameter depends on, found by
//! evaluating the unit at generic parameter values (distinct, irregular, admissible), where a
//! zero is a structural zero: the same arithmetic runs with and without a perturbation of an
//! unrelated known, so the result is bit-identical exactly when there is no dependency.
//! Integer parameters select among behaviours (a road's profile, say): the analysis is repeated
//! with each of them at every other admissible value, and the dependencies are the union.

use ridefmu_core::error::{Error, Result};

use super::{AnyUnit, Causality, Definition, Known, Role, Start, Type, Unknown};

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
/// law that switches (a semi-active damper) shows each of its regions at one of them.
const GENERIC_SETS: [usize; 4] = [2, 5, 6, 7];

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
fn generic_unit(definition: &Definition, set: usize, integers: &[(Role, i32)]) -> Result<AnyUnit> {
    let mut unit = definition.instantiate();
    if !integers.is_empty() {
        unit.set_integers(integers).expect("admissible Integer values");
    }
    let changes: Vec<(Role, f64)> = definition
        .table
        .slots
        .iter()
        .filter_map(|s| match (s.ty, s.role) {
            (Type::Real, Role::Parameter(i)) => Some((s.role, unit.generic(s.role, generic(i, set)))),
            _ => None,
        })
        .collect();
    unit.set_reals(&changes).map_err(unprobed)?;
    Ok(unit)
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
    // A unit at generic states and inputs of set `at`, input `moved` taken from set `at + 1`.
    let unit_at = |set: usize, at: usize, integers: &[(Role, i32)], moved: Option<usize>| {
        let mut unit = generic_unit(definition, set, integers)?;
        let x: Vec<f64> = (0..table.states.len()).map(|j| generic(j, at)).collect();
        unit.set_states(&x).map_err(unprobed)?;
        let inputs: Vec<(Role, f64)> = (0..table.count(Causality::Input))
            .map(|i| (Role::Input(i), unit.generic(Role::Input(i), generic(i, at + usize::from(moved == Some(i))))))
            .collect();
        unit.set_reals(&inputs).map_err(unprobed)?;
        Ok::<_, Error>(unit)
    };
    let matrix = |set: usize, at: usize, integers: &[(Role, i32)]| -> Result<Vec<Vec<f64>>> {
        let mut unit = unit_at(set, at, integers, None)?;
        Ok(unknowns.iter().map(|&u| knowns.iter().map(|&(_, k)| unit.partial(u, k)).collect::<Vec<f64>>()).collect())
    };
    // Whether moving one input alone moves an output: a law that switches on an input's sign
    // (a semi-active damper) depends on it where its partial is 0 on both sides.
    let jumps = |integers: &[(Role, i32)]| -> Result<Vec<Vec<bool>>> {
        let outputs = |unit: &mut AnyUnit| -> Vec<u64> { (0..unknowns.len()).map(|o| unit.output(o).to_bits()).collect() };
        let base = outputs(&mut unit_at(0, 3, integers, None)?);
        let moved: Vec<Option<Vec<u64>>> = knowns
            .iter()
            .map(|&(_, k)| match k {
                Known::Input(i) => unit_at(0, 3, integers, Some(i)).map(|mut unit| Some(outputs(&mut unit))),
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
/// whether it depends on time itself. FMI 3.0 lists these among the dependencies too. Found
/// once per definition, for the outputs and the derivatives together (one instance per
/// perturbation serves both).
pub fn value_dependencies(definition: &Definition, rows: Rows) -> Result<ValueDependencies> {
    let both = definition.values.get_or_init(|| probe_value_dependencies(definition, &|| {})).as_ref().map_err(Clone::clone)?;
    Ok(match rows {
        Rows::Outputs => both.0.clone(),
        Rows::Derivatives => both.1.clone(),
    })
}

/// [`value_dependencies`] of the outputs and of the derivatives, `probed` called after each
/// instance.
fn probe_value_dependencies(definition: &Definition, probed: &dyn Fn()) -> Result<(ValueDependencies, ValueDependencies)> {
    let table = &definition.table;
    let parameters: Vec<usize> = (0..table.variables.len())
        .filter(|&v| table.slots[v].ty == Type::Real && table.variables[v].causality == Causality::Parameter)
        .collect();
    let outputs = table.count(Causality::Output);
    let unknowns: Vec<Role> = (0..outputs).map(Role::Output).chain((0..table.states.len()).map(Role::Derivative)).collect();
    let probe = definition.instantiate();
    let inputs = |set: usize| -> Vec<(Role, f64)> {
        let inputs = table.slots.iter().filter(|s| s.ty == Type::Real && matches!(s.role, Role::Input(_)));
        inputs.enumerate().map(|(k, s)| (s.role, probe.generic(s.role, generic(k, set)))).collect()
    };
    let states: Vec<f64> = (0..table.states.len()).map(|j| generic(j, 4)).collect();
    let at = |g: &[f64]| -> Vec<f64> { parameters.iter().zip(g).map(|(&v, &g)| probe.generic(table.slots[v].role, g)).collect() };
    let values = |integers: &[(Role, i32)], values: &[f64], set: usize, time: f64| -> Result<Vec<u64>> {
        let mut unit = definition.instantiate();
        if !integers.is_empty() {
            unit.set_integers(integers).expect("admissible Integer values");
        }
        let changes: Vec<(Role, f64)> = parameters.iter().zip(values).map(|(&v, &x)| (table.slots[v].role, x)).chain(inputs(set)).collect();
        unit.set_reals(&changes).map_err(unprobed)?;
        unit.set_states(&states).map_err(unprobed)?;
        unit.set_time(time);
        probed();
        Ok(unknowns.iter().map(|&role| unit.real(role).to_bits()).collect())
    };
    let mut dependencies: Vec<(Vec<usize>, bool)> = vec![(Vec::new(), false); unknowns.len()];
    // The union over the behaviours the Integer parameters select, as for the linear ones.
    for (integers, set) in integer_settings(definition).into_iter().flat_map(|i| GENERIC_SETS.map(|set| (i.clone(), set))) {
        let numbers: Vec<f64> = parameters.iter().map(|&v| generic(v, set)).collect();
        let base = at(&numbers);
        let reference = values(&integers, &base, set + 1, 0.5)?;
        let later = values(&integers, &base, set + 1, 1.75)?;
        for (deps, (a, b)) in dependencies.iter_mut().zip(reference.iter().zip(&later)) {
            deps.1 |= a != b;
        }
        for (k, &parameter) in parameters.iter().enumerate() {
            let mut perturbed = numbers.clone();
            perturbed[k] *= 1.25;
            for (deps, (a, b)) in dependencies.iter_mut().zip(reference.iter().zip(values(&integers, &at(&perturbed), set + 1, 0.5)?)) {
                if *a != b && !deps.0.contains(&parameter) {
                    deps.0.push(parameter);
                }
            }
        }
    }
    for deps in &mut dependencies {
        deps.0.sort();
    }
    let derivatives = dependencies.split_off(outputs);
    Ok((dependencies, derivatives))
}

/// How many instances [`probe`] makes: what a progress bar counts.
pub fn probes(definition: &Definition, values: bool) -> u64 {
    let table = &definition.table;
    let reals = |keep: &dyn Fn(usize) -> bool| (0..table.variables.len()).filter(|&v| table.slots[v].ty == Type::Real && keep(v)).count();
    let passes = integer_settings(definition).len() * GENERIC_SETS.len();
    // Per pass: the initial unknowns' two references, the instance the inputs and start values
    // are tried on and one per parameter; the values' reference, later and one per parameter.
    let initial = 3 + reals(&|v| matches!(table.slots[v].role, Role::Parameter(_)) && table.variables[v].causality == Causality::Parameter);
    let value = 2 + reals(&|v| table.variables[v].causality == Causality::Parameter);
    (passes * (initial + if values { value } else { 0 })) as u64
}

/// Finds the dependencies every description lists ([`initial_dependencies`], and
/// [`value_dependencies`] for FMI 3.0 where `values`) ahead of writing them, calling `probed`
/// after each instance it makes ([`probes`] of them): the one part of packaging that grows
/// with a model's size, to show progress on.
pub fn probe(definition: &Definition, values: bool, probed: &dyn Fn()) {
    definition.initial.get_or_init(|| probe_initial_dependencies(definition, probed));
    if values {
        definition.values.get_or_init(|| probe_value_dependencies(definition, probed));
    }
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

/// The knowns each initial unknown (in variable order) depends on: parameters, start values
/// and inputs, as variable indices. A String parameter (a file name) has no generic value to
/// try; it is listed for every initial unknown that depends on another parameter — a superset,
/// which is what the standard asks of a dependency list.
pub fn initial_dependencies(definition: &Definition) -> Result<&Dependencies> {
    definition.initial.get_or_init(|| probe_initial_dependencies(definition, &|| {})).as_ref().map_err(Clone::clone)
}

/// [`initial_dependencies`], by trying each known's change on fresh instances, `probed`
/// called after each.
fn probe_initial_dependencies(definition: &Definition, probed: &dyn Fn()) -> Result<Dependencies> {
    let table = &definition.table;
    let is_known = |v: usize| matches!(table.variables[v].causality, Causality::Parameter | Causality::Input);
    let reals: Vec<usize> = (0..table.variables.len()).filter(|&v| table.slots[v].ty == Type::Real && is_known(v)).collect();
    let strings: Vec<usize> = (0..table.variables.len()).filter(|&v| table.slots[v].ty == Type::String && is_known(v)).collect();
    let probe = definition.instantiate();
    let at = |g: &[f64]| -> Vec<f64> { reals.iter().zip(g).map(|(&v, &g)| probe.generic(table.slots[v].role, g)).collect() };
    let unknowns: Vec<usize> = (0..table.variables.len()).filter(|&v| is_initial_unknown(table.slots[v].role)).collect();
    let instance = |integers: &[(Role, i32)], values: &[f64]| -> Result<AnyUnit> {
        let mut unit = definition.instantiate();
        if !integers.is_empty() {
            unit.set_integers(integers).expect("admissible Integer values");
        }
        let changes: Vec<(Role, f64)> = reals.iter().zip(values).map(|(&v, &x)| (table.slots[v].role, x)).collect();
        unit.set_reals(&changes).map_err(unprobed)?;
        probed();
        Ok(unit)
    };
    let read = |unit: &mut AnyUnit| -> Vec<f64> { unknowns.iter().map(|&v| unit.real(table.slots[v].role)).collect() };
    let values = |integers: &[(Role, i32)], values: &[f64]| instance(integers, values).map(|mut unit| read(&mut unit));
    let mut dependencies: Vec<(usize, Vec<usize>)> = unknowns.iter().map(|&v| (v, Vec::new())).collect();
    let add = |deps: &mut Vec<usize>, known: usize| {
        if !deps.contains(&known) {
            deps.push(known);
        }
    };
    for (integers, numbers) in integer_settings(definition)
        .into_iter()
        .flat_map(|i| GENERIC_SETS.map(|set| (i.clone(), reals.iter().map(|&v| generic(v, set)).collect::<Vec<f64>>())))
    {
        let base = at(&numbers);
        let reference = values(&[], &base)?;
        let here = values(&integers, &base)?;
        for (known, _) in &integers {
            let v = table.with_role_and_type(*known, Type::Integer).expect("an Integer parameter");
            for (deps, (a, b)) in dependencies.iter_mut().zip(reference.iter().zip(&here)) {
                if a.to_bits() != b.to_bits() {
                    add(&mut deps.1, v);
                }
            }
        }
        // An input or a start value changes no matrix: each is tried on one instance, set and
        // set back, where a parameter needs an instance of its own.
        let mut unit = instance(&integers, &base)?;
        for (k, &known) in reals.iter().enumerate() {
            let mut perturbed = numbers.clone();
            perturbed[k] *= 1.25;
            let role = table.slots[known].role;
            let changed = if matches!(role, Role::Parameter(_)) {
                values(&integers, &at(&perturbed))?
            } else {
                unit.set_reals(&[(role, probe.generic(role, perturbed[k]))]).map_err(unprobed)?;
                let changed = read(&mut unit);
                unit.set_reals(&[(role, base[k])]).map_err(unprobed)?;
                changed
            };
            for (deps, (a, b)) in dependencies.iter_mut().zip(here.iter().zip(changed)) {
                if a.to_bits() != b.to_bits() {
                    add(&mut deps.1, known);
                }
            }
        }
    }
    for (_, deps) in dependencies.iter_mut() {
        if deps.iter().any(|&v| matches!(table.slots[v].role, Role::Parameter(_))) {
            deps.extend(&strings);
        }
        deps.sort();
    }
    Ok(dependencies)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The progress bar's length is the number of instances the probes make, for every shipped
    /// unit, with and without FMI 3.0's value dependencies.
    #[test]
    fn probes_counts_the_instances() {
        for values in [false, true] {
            for definition in Definition::shipped() {
                let made = std::cell::Cell::new(0);
                probe(&definition, values, &|| made.set(made.get() + 1));
                assert_eq!(made.get(), probes(&definition, values), "{}", definition.name());
            }
        }
    }
}
