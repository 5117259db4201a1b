//! What FMI calls do to a unit by value reference, whatever the FMI version: typed gets and
//! all-or-nothing sets, output derivatives, the knowns and unknowns of partial derivatives,
//! the Model Exchange vectors, and the checks of an experiment and of a communication step.
//! The FMI layers decide what their calling sequences allow and pass it in.

use std::sync::Arc;

use super::{AnyUnit, Input, Known, NONE, Role, Slot, Table, Type, Unknown};
use ridefmu_core::error::{Error, Result};

/// How a set reaches the unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Settable {
    /// As a value of its role.
    Value,
    /// As continuous state `j` (FMI 3.0 Model Exchange sets states by value reference too).
    State(usize),
}

/// A layer's rule for sets in its present state, given the table: how the variable is set, or
/// why it cannot be (a phrase such as "in state X: it is an output").
pub type Rule<'a> = &'a dyn Fn(&Table, u32, Slot) -> std::result::Result<Settable, String>;

/// A unit driven by value reference. `names` are the layer's names of [`Type`]'s variants
/// (FMI 2.0 Real, Integer, String; FMI 3.0 Float64, Int32, String).
pub struct Access {
    pub unit: AnyUnit,
    /// The unit's table (a unit restored from an FMU state has the same), held apart so that
    /// the hot paths read it while they drive the unit.
    table: Arc<Table>,
    names: [&'static str; 3],
}

impl Access {
    pub fn new(unit: AnyUnit, names: [&'static str; 3]) -> Access {
        Access { table: unit.table().clone(), unit, names }
    }

    pub fn table(&self) -> &Table {
        &self.table
    }

    pub fn type_name(&self, ty: Type) -> &'static str {
        self.names[ty as usize]
    }

    /// The slot of a value reference: what the hot paths need, without names.
    #[inline]
    pub fn slot(&self, vr: u32) -> Result<Slot> {
        match self.table().slots.get(vr as usize) {
            Some(slot) => Ok(*slot),
            None => Err(self.unknown_reference(vr)),
        }
    }

    #[cold]
    fn unknown_reference(&self, vr: u32) -> Error {
        Error::Invalid(format!("value reference {vr} is unknown (this model has value references 0 to {})", self.table().slots.len() - 1))
    }

    pub fn name(&self, vr: u32) -> &str {
        &self.table().variables[vr as usize].name
    }

    /// The slot of a value reference of type `ty`.
    pub fn typed(&self, vr: u32, ty: Type) -> Result<Slot> {
        let slot = self.slot(vr)?;
        if slot.ty == ty {
            Ok(slot)
        } else {
            Err(Error::Invalid(format!(
                "{} (vr {vr}) is not a {} variable (it is {})",
                self.name(vr),
                self.type_name(ty),
                self.type_name(slot.ty)
            )))
        }
    }

    #[inline]
    pub fn get_reals(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        if self.get_outputs(vrs, values) { Ok(()) } else { self.get_reals_one_by_one(vrs, values) }
    }

    /// A master's per-step call: outputs only, read together where the unit has them at hand
    /// (see [`super::Unit::read_outputs`]); `false` for anything else (which sends the whole
    /// call to the general path).
    #[inline(always)]
    pub fn get_outputs(&mut self, vrs: &[u32], values: &mut [f64]) -> bool {
        self.unit.read_outputs(vrs, values)
    }

    #[inline(never)]
    fn get_reals_one_by_one(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<()> {
        for (&vr, value) in vrs.iter().zip(values) {
            match self.table().output_of.get(vr as usize) {
                Some(&o) if o != NONE => *value = self.unit.output(o as usize),
                _ => {
                    let role = self.typed(vr, Type::Real)?.role;
                    *value = self.unit.real(role);
                }
            }
        }
        Ok(())
    }

    /// Sets all values or, if one is refused, none.
    #[inline]
    pub fn set_reals(&mut self, vrs: &[u32], values: &[f64], rule: Rule) -> Result<()> {
        if self.set_inputs(vrs, values) { Ok(()) } else { self.set_reals_checked(vrs, values, rule) }
    }

    /// A master's per-step call: inputs only (settable wherever a layer allows sets at all),
    /// each value admissible, one check each; `false`, changing nothing, for anything else.
    #[inline(always)]
    pub fn set_inputs(&mut self, vrs: &[u32], values: &[f64]) -> bool {
        let input_of: &[Input] = &self.table.input_of;
        if !vrs.iter().zip(values).all(|(&vr, &v)| input_of.get(vr as usize).is_some_and(|input| input.admits(v))) {
            return false;
        }
        // Checked already, the references are looked up with `get` all the same: the hot path
        // then has no panic to unwind.
        let cells = self.unit.inputs_mut();
        for (&vr, &v) in vrs.iter().zip(values) {
            if let Some(cell) = input_of.get(vr as usize).and_then(|input| cells.get_mut(input.index as usize)) {
                *cell = v;
            }
        }
        true
    }

    #[inline(never)]
    fn set_reals_checked(&mut self, vrs: &[u32], values: &[f64], rule: Rule) -> Result<()> {
        let mut changes = Vec::with_capacity(vrs.len());
        let mut states = Vec::new();
        for (&vr, &value) in vrs.iter().zip(values) {
            let slot = self.typed(vr, Type::Real)?;
            let how = rule(&self.table, vr, slot).map_err(|why| self.not_settable(vr, &why))?;
            if !value.is_finite() {
                return Err(Error::Invalid(format!("{} (vr {vr}) = {value} is not finite", self.name(vr))));
            }
            match how {
                Settable::Value => changes.push((slot.role, value)),
                Settable::State(j) => states.push((j, value)),
            }
        }
        self.unit.set_reals(&changes)?;
        // Everything is checked: the states are finite and of this unit.
        if !states.is_empty() {
            let mut x = self.unit.states().to_vec();
            for (j, value) in states {
                x[j] = value;
            }
            self.unit.set_states(&x)?;
        }
        Ok(())
    }

    #[cold]
    fn not_settable(&self, vr: u32, why: &str) -> Error {
        Error::Invalid(format!("{} (vr {vr}) cannot be set {why}", self.name(vr)))
    }

    pub fn get_integers(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<()> {
        for (&vr, value) in vrs.iter().zip(values) {
            let role = self.typed(vr, Type::Integer)?.role;
            *value = self.unit.integer(role);
        }
        Ok(())
    }

    pub fn set_integers(&mut self, vrs: &[u32], values: &[i32], rule: Rule) -> Result<()> {
        let mut changes = Vec::with_capacity(vrs.len());
        for (&vr, &value) in vrs.iter().zip(values) {
            let slot = self.typed(vr, Type::Integer)?;
            rule(&self.table, vr, slot).map_err(|why| self.not_settable(vr, &why))?;
            changes.push((slot.role, value));
        }
        self.unit.set_integers(&changes)
    }

    /// The strings of `vrs`, borrowed from the unit until its next call.
    pub fn get_strings(&mut self, vrs: &[u32]) -> Result<Vec<&std::ffi::CStr>> {
        let roles = vrs.iter().map(|&vr| Ok(self.typed(vr, Type::String)?.role)).collect::<Result<Vec<_>>>()?;
        Ok(roles.into_iter().map(|role| self.unit.string(role)).collect())
    }

    pub fn set_strings(&mut self, vrs: &[u32], values: &[Option<&str>], rule: Rule) -> Result<()> {
        let mut changes = Vec::with_capacity(vrs.len());
        for (&vr, value) in vrs.iter().zip(values) {
            let slot = self.typed(vr, Type::String)?;
            rule(&self.table, vr, slot).map_err(|why| self.not_settable(vr, &why))?;
            let value = value.ok_or_else(|| Error::Invalid(format!("the value for {} (vr {vr}) is NULL", self.name(vr))))?;
            changes.push((slot.role, value));
        }
        self.unit.set_strings(&changes)
    }

    /// Refuses any value reference for a type (`name`) the units never have.
    pub fn none_of(&self, vrs: &[u32], name: &str) -> Result<()> {
        let Some(&vr) = vrs.first() else { return Ok(()) };
        let mut present: Vec<&str> = self.table().slots.iter().map(|s| self.type_name(s.ty)).collect();
        present.sort();
        present.dedup();
        let has = if present.len() == 1 { format!("only {} variables", present[0]) } else { format!("no {name} variables") };
        Err(Error::Invalid(format!("value reference {vr} is not a {name} variable: this model has {has}")))
    }

    /// The time derivatives of outputs, orders 1 to the table's maximum.
    pub fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &mut [f64]) -> Result<()> {
        let max = self.table().capabilities.max_output_derivative_order;
        for ((&vr, &order), value) in vrs.iter().zip(orders).zip(values) {
            let Role::Output(o) = self.typed(vr, Type::Real)?.role else {
                return Err(format!("{} (vr {vr}) is not an output", self.name(vr)).into());
            };
            if !(1..=max as i32).contains(&order) {
                return Err(format!("order {order} for {}: orders 1 to {max} are provided", self.name(vr)).into());
            }
            *value = self.unit.output_derivative(o, order as u32);
        }
        Ok(())
    }

    /// The known of a partial derivative that a value reference stands for.
    fn known(&self, vr: u32) -> Result<Known> {
        let slot = self.slot(vr)?;
        match (slot.ty, slot.role) {
            (Type::Real, Role::Input(i)) => Ok(Known::Input(i)),
            _ => match self.table().state_of_variable(vr as usize) {
                Some(j) => Ok(Known::State(j)),
                None => Err(format!(
                    "{} (vr {vr}) is not a known of a directional derivative: those are the inputs and the continuous states",
                    self.name(vr)
                )
                .into()),
            },
        }
    }

    fn unknown(&self, vr: u32) -> Result<Unknown> {
        match self.slot(vr)?.role {
            Role::Output(o) => Ok(Unknown::Output(o)),
            Role::Derivative(j) => Ok(Unknown::Derivative(j)),
            _ => Err(format!(
                "{} (vr {vr}) is not an unknown of a directional derivative: those are outputs and state derivatives",
                self.name(vr)
            )
            .into()),
        }
    }

    /// The exact Jacobian of `unknowns` with respect to `knowns` (rows by columns), with the
    /// seed values checked against it.
    fn jacobian(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64]) -> Result<Vec<Vec<f64>>> {
        if !self.table().capabilities.provides_directional_derivative {
            return Err("this FMU provides no directional derivatives".into());
        }
        let knowns = knowns.iter().map(|&vr| self.known(vr)).collect::<Result<Vec<_>>>()?;
        if let Some(v) = seed.iter().find(|v| !v.is_finite()) {
            return Err(format!("a seed value {v} is not finite").into());
        }
        let rows = unknowns.iter().map(|&vr| self.unknown(vr)).collect::<Result<Vec<_>>>()?;
        Ok(rows.into_iter().map(|row| knowns.iter().map(|&k| self.unit.partial(row, k)).collect()).collect())
    }

    /// `sensitivity = J seed`, the directional derivative.
    pub fn directional(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        let j = self.jacobian(unknowns, knowns, seed)?;
        for (row, out) in j.iter().zip(sensitivity) {
            *out = row.iter().zip(seed).map(|(a, s)| a * s).sum();
        }
        Ok(())
    }

    /// `sensitivityᵀ = seedᵀ J`, the adjoint derivative.
    pub fn adjoint(&mut self, unknowns: &[u32], knowns: &[u32], seed: &[f64], sensitivity: &mut [f64]) -> Result<()> {
        let j = self.jacobian(unknowns, knowns, seed)?;
        for (k, out) in sensitivity.iter_mut().enumerate() {
            *out = j.iter().zip(seed).map(|(row, s)| s * row[k]).sum();
        }
        Ok(())
    }

    // ---- Model Exchange ---------------------------------------------------------------

    pub fn check_states(&self, n: usize) -> Result<()> {
        let expected = self.table().states.len();
        if n == expected { Ok(()) } else { Err(format!("nx = {n}, but the model has {expected} continuous states").into()) }
    }

    pub fn set_states(&mut self, x: &[f64]) -> Result<()> {
        self.check_states(x.len())?;
        self.unit.set_states(x)
    }

    pub fn get_states(&self, x: &mut [f64]) -> Result<()> {
        self.check_states(x.len())?;
        x.copy_from_slice(self.unit.states());
        Ok(())
    }

    pub fn derivatives(&mut self, dx: &mut [f64]) -> Result<()> {
        self.check_states(dx.len())?;
        for (j, d) in dx.iter_mut().enumerate() {
            *d = self.unit.derivative(j);
        }
        Ok(())
    }

    pub fn nominals(&self, nominals: &mut [f64]) -> Result<()> {
        self.check_states(nominals.len())?;
        self.unit.nominals(nominals);
        Ok(())
    }

    pub fn event_indicators(&mut self, out: &mut [f64]) -> Result<()> {
        let count = self.table().event_indicators();
        if out.len() != count {
            return Err(format!("{} event indicators asked for, but the model has {count}", out.len()).into());
        }
        self.unit.event_indicators(out);
        Ok(())
    }

    pub fn set_time(&mut self, time: f64) -> Result<()> {
        if !time.is_finite() {
            return Err(format!("time = {time} is not finite").into());
        }
        self.unit.set_time(time);
        Ok(())
    }

    // ---- Experiment and stepping ------------------------------------------------------

    /// Checks a start and optional stop time and moves the unit to the start.
    pub fn start(&mut self, start: f64, stop: Option<f64>) -> Result<()> {
        if !start.is_finite() {
            return Err(format!("startTime = {start} is not finite").into());
        }
        if let Some(stop) = stop
            && !(stop.is_finite() && stop >= start)
        {
            return Err(format!("stopTime = {stop} must be finite and >= startTime = {start}").into());
        }
        self.unit.set_time(start);
        Ok(())
    }

    /// A communication step where it is admitted and succeeds: whether it was taken (else
    /// nothing changed), without saying why not.
    #[inline(always)]
    pub fn try_step(&mut self, current: f64, h: f64, stop: Option<f64>) -> bool {
        self.unit.try_step(current, h, stop)
    }

    /// Checks a communication step from `current` by `h` against the instance time and the
    /// stop time.
    #[inline]
    pub fn check_step(&self, current: f64, h: f64, stop: Option<f64>) -> Result<()> {
        let time = self.unit.time();
        if step_admitted(current, h, time, stop) { Ok(()) } else { Err(refused_step(current, h, time, stop)) }
    }
}

/// Whether a communication step from `current` by `h` may be taken at the instance's `time`:
/// `h` finite and positive (comparisons that NaN fails), `current` within roundoff of `time`
/// (masters compute communication points in their own way, t0 + n h or by summing), and the
/// step's end not past the stop time.
#[inline(always)]
pub(super) fn step_admitted(current: f64, h: f64, time: f64, stop: Option<f64>) -> bool {
    // The larger of two finite magnitudes (f64::max also handles NaN, which cannot occur here).
    let larger = |a: f64, b: f64| if a > b { a } else { b };
    h > 0.0
        && h <= f64::MAX
        && (current - time).abs() <= 1e-9 * larger(time.abs(), h)
        && stop.is_none_or(|stop| current + h <= stop + 1e-9 * larger(stop.abs(), h))
}

/// Off the hot path: why [`step_admitted`] refused a step.
#[cold]
#[inline(never)]
fn refused_step(current: f64, h: f64, time: f64, stop: Option<f64>) -> Error {
    let why = if !(h > 0.0 && h <= f64::MAX) {
        format!("communicationStepSize = {h} must be finite and > 0")
    } else if step_admitted(current, h, time, None) {
        format!("a step from {current} by {h} ends past stopTime = {}", stop.unwrap_or(f64::NAN))
    } else {
        format!("currentCommunicationPoint = {current} differs from the instance time {time}")
    };
    Error::Invalid(why)
}
