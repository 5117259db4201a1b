//! One running model: parameters, state, inputs (with slopes) and time, advanced exactly. The
//! FMI layer and the command-line tools both drive this; it knows nothing of FMI.

use std::sync::Arc;

use nalgebra::{DMatrixView, DVector};

use crate::assembly::{Mechanics, Modes, StateSpace};
use crate::engine::{Discrete, LANES, Layout, Panels, Product, StepCache, panels_for};
use crate::error::{Error, Result};
use crate::model::Model;
use crate::piecewise::{Piecewise, Region};

/// `y = C x + D u`: an output that is a state (a mass's displacement or velocity) is read from
/// it, the others are multiplied, all at once, into the cells after `z` (see [`Simulator`]):
/// by a step that holds the inputs, with it (a master reads them next), else when one is first
/// asked for after a change.
#[derive(Clone, Debug)]
struct Outputs {
    /// `[C | D]` of the outputs that are not states, over `z`.
    rows: Panels,
    fresh: bool,
}

/// Where each output of `model` is in a simulator's cells: state `j` at `j`, the `k`-th of the
/// others at `z.len() + k`. The same for every parameter value.
fn output_sources(model: &Model) -> Vec<u32> {
    let layout = Layout { states: model.states.len(), inputs: model.inputs.len() };
    let mut others = layout.len()..;
    let mut source = |o: &crate::model::Output| o.quantity.state(model.dof()).unwrap_or_else(|| others.next().expect("unbounded"));
    model.outputs.iter().map(|o| u32::try_from(source(o)).expect("a model's sizes fit u32")).collect()
}

impl Outputs {
    fn new(layout: Layout, state_space: &StateSpace, sources: &[u32]) -> Outputs {
        let others: Vec<usize> = (0..sources.len()).filter(|&o| sources[o] as usize >= layout.len()).collect();
        let (c, d) = (state_space.c.select_rows(&others), state_space.d.select_rows(&others));
        Outputs { rows: Panels::new(layout.widen(&c, &d).as_view()), fresh: false }
    }

    /// How many cells the products take after `z`.
    fn cells(&self) -> usize {
        LANES * panels_for(self.rows.rows())
    }

    /// Out of line: a step leaves the outputs fresh, so this runs after sets and restores.
    #[inline(never)]
    fn refresh(&mut self, cells: &mut [f64], layout: Layout) {
        let (z, products) = cells.split_at_mut(layout.len());
        self.rows.multiply(z, products.as_chunks_mut::<LANES>().0, false);
        self.fresh = true;
    }
}

/// Matrices that follow from the parameters, rebuilt whenever they change.
#[derive(Clone, Debug)]
struct Derived {
    state_space: StateSpace,
    outputs: Outputs,
    /// `ẋ = A x + B u`.
    rates: Product,
}

impl Derived {
    fn new(state_space: StateSpace, sources: &[u32]) -> Derived {
        let layout = Layout { states: state_space.a.nrows(), inputs: state_space.b.ncols() };
        let outputs = Outputs::new(layout, &state_space, sources);
        let rates = Product::new(layout, &state_space.a, &state_space.b);
        Derived { state_space, outputs, rates }
    }

    /// The state or the inputs changed.
    fn moved(&mut self) {
        self.stepped(false);
    }

    /// The state advanced, with the outputs computed at the new state where `outputs_computed`.
    fn stepped(&mut self, outputs_computed: bool) {
        self.outputs.fresh = outputs_computed;
        self.rates.invalidate();
    }
}

/// A known of a partial derivative.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Known {
    State(usize),
    Input(usize),
}

/// An unknown of a partial derivative.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unknown {
    Output(usize),
    Derivative(usize),
}

/// `∂unknown/∂known` from a state space's `[A, B, C, D]`.
pub(crate) fn partial_entry(unknown: Unknown, known: Known, [a, b, c, d]: [DMatrixView<f64>; 4]) -> f64 {
    match (unknown, known) {
        (Unknown::Output(o), Known::State(j)) => c[(o, j)],
        (Unknown::Output(o), Known::Input(i)) => d[(o, i)],
        (Unknown::Derivative(r), Known::State(j)) => a[(r, j)],
        (Unknown::Derivative(r), Known::Input(i)) => b[(r, i)],
    }
}

/// Everything that makes up a run, as saved and restored by FMU states.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub parameters: Vec<f64>,
    pub start: Vec<f64>,
    pub state: Vec<f64>,
    pub inputs: Vec<f64>,
    pub input_slopes: Vec<f64>,
    pub time: f64,
    /// A nonlinear model's region (see [`Piecewise`]); empty for a linear one.
    pub region: Region,
}

#[derive(Clone, Debug)]
pub struct Simulator {
    model: Arc<Model>,
    parameters: Vec<f64>,
    start: Vec<f64>,
    /// `z = [x, u]` (see [`Layout`]), then the outputs' products (see [`Outputs`]): one
    /// buffer, so that every output is one read from it.
    cells: Vec<f64>,
    layout: Layout,
    /// Input slopes `u̇` over the coming step (first-order hold); zero after each step.
    du: Vec<f64>,
    /// Whether a slope is set.
    sloped: bool,
    /// Where each output is in `cells` (see [`output_sources`]).
    sources: Vec<u32>,
    /// The next state's panels, for sizes without a fixed-size step.
    scratch: Vec<[f64; LANES]>,
    time: f64,
    derived: Derived,
    modes: Option<Modes>,
    steps: StepCache,
    /// A nonlinear model's regions and their systems; `None` for a linear model, whose steps
    /// go through `steps` alone.
    piecewise: Option<Box<Piecewise>>,
}

impl Simulator {
    pub fn new(model: Arc<Model>) -> Simulator {
        let parameters = model.defaults();
        let state_space = StateSpace::new(&model, &parameters);
        Simulator::build(model, parameters, state_space)
    }

    /// A fresh simulator with `changes` made to the defaults, as [`Simulator::new`] then
    /// [`Simulator::set_parameters_in_any_order`] leave it, its matrices formed once: what a
    /// probe of the model's structure makes by the thousand.
    pub fn with_parameters_in_any_order(model: Arc<Model>, changes: &[(usize, f64)]) -> Result<Simulator> {
        Simulator::with_parameters_checking(model, changes, false)
    }

    fn with_parameters_checking(model: Arc<Model>, changes: &[(usize, f64)], order: bool) -> Result<Simulator> {
        let (parameters, state_space) = StateSpace::checked(&model, model.defaults(), changes, order)?;
        let mut sim = Simulator::build(model, parameters, state_space);
        if let Some(p) = &mut sim.piecewise {
            p.locate(&sim.cells[..sim.layout.len()])?;
        }
        Ok(sim)
    }

    /// At rest, at `parameters` and their `state_space`.
    fn build(model: Arc<Model>, parameters: Vec<f64>, state_space: StateSpace) -> Simulator {
        let n = model.states.len();
        let m = model.inputs.len();
        let sources = output_sources(&model);
        let derived = Derived::new(state_space, &sources);
        let layout = Layout { states: n, inputs: m };
        let piecewise = Piecewise::new(&model, &parameters).map(Box::new);
        // A nonlinear model's steps write its switching functions after the products.
        let ends = piecewise.as_ref().map_or(derived.outputs.cells(), |p| p.ends_len());
        Simulator {
            cells: vec![0.0; layout.len() + ends],
            derived,
            parameters,
            start: vec![0.0; n],
            layout,
            du: vec![0.0; m],
            sloped: false,
            sources,
            scratch: vec![[0.0; LANES]; panels_for(n)],
            time: 0.0,
            modes: None,
            steps: StepCache::default(),
            piecewise,
            model,
        }
    }

    pub fn model(&self) -> &Arc<Model> {
        &self.model
    }

    pub fn parameters(&self) -> &[f64] {
        &self.parameters
    }

    pub fn parameter(&self, i: usize) -> f64 {
        self.parameters[i]
    }

    /// Sets several parameters at once: all of them, or none if one is not physical.
    pub fn set_parameters(&mut self, changes: &[(usize, f64)]) -> Result<()> {
        self.set_parameters_checking(changes, true)
    }

    /// [`Simulator::set_parameters`] leaving the order of a characteristic's forces to
    /// [`Simulator::check_characteristics`]: an importer that sets a table's forces one by one
    /// before a run passes through orders that are not yet the table's.
    pub fn set_parameters_in_any_order(&mut self, changes: &[(usize, f64)]) -> Result<()> {
        self.set_parameters_checking(changes, false)
    }

    /// Whether every characteristic is in order at the present parameters.
    pub fn check_characteristics(&self) -> Result<()> {
        self.model.check_characteristics(&self.parameters)
    }

    fn set_parameters_checking(&mut self, changes: &[(usize, f64)], order: bool) -> Result<()> {
        let (parameters, state_space) = StateSpace::checked(&self.model, self.parameters.clone(), changes, order)?;
        self.parameters = parameters;
        // The same outputs are products for every parameter value: the cells keep their size.
        self.derived = Derived::new(state_space, &self.sources);
        self.modes = None;
        self.steps.clear();
        if self.piecewise.is_some() {
            let mut piecewise = Piecewise::new(&self.model, &self.parameters).map(Box::new);
            if let Some(p) = &mut piecewise {
                p.locate(&self.cells[..self.layout.len()])?;
            }
            self.piecewise = piecewise;
        }
        Ok(())
    }

    /// Whether the model is nonlinear (stepped by [`Piecewise`]).
    pub fn is_nonlinear(&self) -> bool {
        self.piecewise.is_some()
    }

    /// How many event indicators the model has for Model Exchange (0 for a linear one).
    pub fn event_indicators(&self) -> usize {
        self.piecewise.as_ref().map_or(0, |p| p.event_indicators())
    }

    /// The event indicators at the present state and inputs (see [`Piecewise::indicators`]).
    pub fn indicators(&self, out: &mut [f64]) {
        if let Some(p) = &self.piecewise {
            p.indicators(&self.cells[..self.layout.len()], out);
        }
    }

    pub fn start(&self, i: usize) -> f64 {
        self.start[i]
    }

    /// Sets the start value of state `i` and the state itself (the model has not moved yet).
    pub fn set_start(&mut self, i: usize, value: f64) -> Result<()> {
        finite(value, || format!("start.{}", self.model.states[i].0))?;
        self.start[i] = value;
        self.cells[i] = value;
        self.state_set();
        Ok(())
    }

    pub fn state(&self) -> &[f64] {
        &self.cells[..self.layout.states]
    }

    /// Replaces the whole state vector (Model Exchange's fmi2SetContinuousStates).
    pub fn set_state(&mut self, x: &[f64]) -> Result<()> {
        for (i, &v) in x.iter().enumerate() {
            finite(v, || format!("state {i} ({})", self.model.states[i].0))?;
        }
        self.cells[..x.len()].copy_from_slice(x);
        self.state_set();
        Ok(())
    }

    /// After the state was written other than by a step.
    fn state_set(&mut self) {
        self.derived.moved();
        if let Some(p) = &mut self.piecewise {
            p.state_set();
        }
    }

    pub fn input(&self, i: usize) -> f64 {
        self.inputs()[i]
    }

    fn inputs(&self) -> &[f64] {
        &self.cells[self.layout.states..self.layout.len()]
    }

    pub fn set_input(&mut self, i: usize, value: f64) -> Result<()> {
        finite(value, || self.model.inputs[i].name.clone())?;
        self.inputs_mut()[i] = value;
        Ok(())
    }

    /// The inputs to write, unchecked: for a caller that has checked the values are finite.
    /// Taken with `get` (the layout always fits the cells): a master's per-step set then has
    /// no panic to unwind.
    #[inline]
    pub fn inputs_mut(&mut self) -> &mut [f64] {
        self.derived.moved();
        self.cells.get_mut(self.layout.states..self.layout.len()).unwrap_or_default()
    }

    pub fn input_slope(&self, i: usize) -> f64 {
        self.du[i]
    }

    /// Sets the slope of input `i` over the coming step.
    pub fn set_input_slope(&mut self, i: usize, value: f64) -> Result<()> {
        finite(value, || format!("the derivative of {}", self.model.inputs[i].name))?;
        self.du[i] = value;
        self.sloped = self.du.iter().any(|d| *d != 0.0);
        Ok(())
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    pub fn state_space(&self) -> &StateSpace {
        &self.derived.state_space
    }

    /// `y_i = C_i x + D_i u` at the present state and inputs.
    pub fn output(&mut self, i: usize) -> f64 {
        let source = self.sources[i] as usize;
        self.outputs()[source]
    }

    /// The cells with `y = C x + D u` at the present state and inputs: output `i` is at
    /// [`Simulator::output_sources`]`[i]`.
    #[inline]
    pub fn outputs(&mut self) -> &[f64] {
        let outputs = &mut self.derived.outputs;
        if !outputs.fresh {
            match &mut self.piecewise {
                Some(p) => nonlinear_outputs(p, &mut self.cells, self.layout),
                None => outputs.refresh(&mut self.cells, self.layout),
            }
            outputs.fresh = true;
        }
        &self.cells
    }

    /// [`Simulator::outputs`] where they need no computing (as after a step), else `None`.
    #[inline]
    pub fn fresh_outputs(&self) -> Option<&[f64]> {
        self.derived.outputs.fresh.then_some(self.cells.as_slice())
    }

    /// Where each output is in [`Simulator::outputs`]: the same for every parameter value.
    pub fn output_sources(&self) -> &[u32] {
        &self.sources
    }

    /// `ẋ_j = A_j x + B_j u`.
    pub fn state_derivative(&mut self, j: usize) -> f64 {
        match &mut self.piecewise {
            // The region the state lies in: Model Exchange has no memory of one.
            Some(p) => p.derivatives(&self.cells[..self.layout.len()]).map_or(f64::NAN, |dx| dx[j]),
            None => self.derived.rates.row(j, &self.cells[..self.layout.len()]),
        }
    }

    /// `∂unknown/∂known` now: an entry of the state space, or for a nonlinear model of the
    /// region the state and inputs lie in.
    pub fn partial(&mut self, unknown: Unknown, known: Known) -> f64 {
        if let Some(p) = &mut self.piecewise {
            // A region's system is built before any step in it: only a singular one fails.
            return p.partial(&self.cells[..self.layout.len()], unknown, known).unwrap_or(f64::NAN);
        }
        let ss = self.state_space();
        partial_entry(unknown, known, [ss.a.as_view(), ss.b.as_view(), ss.c.as_view(), ss.d.as_view()])
    }

    /// The `order`-th time derivative of output `i` now, with the inputs moving at their set
    /// slopes: `y⁽ᵏ⁾ = C Aᵏ x + C Aᵏ⁻¹ B u + C Aᵏ⁻² B u̇ + D u⁽ᵏ⁾` (`u⁽ᵏ⁾ = 0` for `k ≥ 2`).
    pub fn output_derivative(&mut self, i: usize, order: u32) -> f64 {
        if let Some(p) = &mut self.piecewise {
            let z = &self.cells[..self.layout.len()];
            return p.locate(z).and_then(|()| p.output_derivative(z, &self.du, i, order)).unwrap_or(f64::NAN);
        }
        let n = self.model.states.len();
        let x = DVector::from_column_slice(self.state());
        let u = DVector::from_column_slice(self.inputs());
        let du = DVector::from_column_slice(&self.du);
        let ss = self.state_space();
        // d^k x / dt^k, from ẋ = A x + B u with u linear in time.
        let mut derivative = &ss.a * &x + &ss.b * &u;
        for k in 2..=order {
            derivative = &ss.a * derivative + if k == 2 { &ss.b * &du } else { DVector::zeros(n) };
        }
        let direct = if order == 1 { ss.d.row(i).dot(&du.transpose()) } else { 0.0 };
        ss.c.row(i).dot(&derivative.transpose()) + direct
    }

    pub fn modes(&mut self) -> &Modes {
        let (model, parameters) = (&self.model, &self.parameters);
        self.modes.get_or_insert_with(|| Modes::new(&Mechanics::assemble(model, parameters)))
    }

    /// Advances state and time by `h`, the inputs held or, where slopes are set, moving
    /// linearly; afterwards the inputs stand at their values at the new time and the slopes
    /// are zero. On error nothing changes.
    pub fn step(&mut self, h: f64) -> Result<()> {
        self.step_from(self.time, h)
    }

    /// [`Simulator::step`] from `start`, the master's communication point: equal to the
    /// present time but for roundoff, so that the time follows the master without drifting.
    #[inline(always)]
    pub fn step_from(&mut self, start: f64, h: f64) -> Result<()> {
        if self.try_step_from(start, h) { Ok(()) } else { self.step_otherwise(start, h) }
    }

    /// [`Simulator::step_from`] in the common case, the inputs held and the step size the
    /// most recent one, where the state stays finite: whether it was taken (else nothing
    /// changed).
    #[inline(always)]
    pub fn try_step_from(&mut self, start: f64, h: f64) -> bool {
        (!self.sloped && self.advance::<false>(start, h)) || self.try_whole_step(start, h)
    }

    /// A nonlinear model's step where it crosses nothing (see [`Piecewise::whole_step`]):
    /// whether it was taken (else nothing changed but the products, left stale).
    #[inline]
    fn try_whole_step(&mut self, start: f64, h: f64) -> bool {
        let Some(p) = &mut self.piecewise else { return false };
        let Some((z, ends)) = self.cells.split_at_mut_checked(self.layout.len()) else { return false };
        if !p.whole_step(z, self.sloped.then_some(&self.du), h, ends.as_chunks_mut::<LANES>().0) {
            self.derived.moved();
            return false;
        }
        self.stepped_nonlinear(start, h);
        true
    }

    /// After a nonlinear model's step: the slopes spent, the ends written with it.
    fn stepped_nonlinear(&mut self, start: f64, h: f64) {
        // Without slopes they are all zero already (`sloped` is whether any is not).
        if self.sloped {
            self.du.fill(0.0);
            self.sloped = false;
        }
        self.derived.stepped(true);
        self.time = start + h;
    }

    /// [`Simulator::step_from`] where [`Simulator::try_step_from`] did not take it: a new step
    /// size, moving inputs, or why it cannot be taken.
    #[inline(never)]
    fn step_otherwise(&mut self, start: f64, h: f64) -> Result<()> {
        if let Some(p) = &mut self.piecewise {
            if !(h > 0.0 && h <= f64::MAX) {
                return Err(Error::Step(format!("the step size {h} is not a finite positive number")));
            }
            let (z, products) = self.cells.split_at_mut(self.layout.len());
            if let Err(e) = p.step(z, &self.du, h, products.as_chunks_mut::<LANES>().0) {
                // A step that was not taken may have written the products.
                self.derived.moved();
                return Err(e);
            }
            self.stepped_nonlinear(start, h);
            return Ok(());
        }
        // The discretization checks the step size (a cached one has been checked).
        let (ss, outputs) = (&self.derived.state_space, &self.derived.outputs.rows);
        self.steps.prepare(h, || Discrete::try_new(&ss.a, &ss.b, h, outputs.rows()))?;
        let taken = if self.sloped { self.advance::<true>(start, h) } else { self.advance::<false>(start, h) };
        if taken { Ok(()) } else { Err(Error::Step(format!("the state after a step of {h} s is not finite"))) }
    }

    /// The step with the most recent discretization if it is for `h` (else `false`), with the
    /// inputs moving at their slopes when `SLOPED` (one branch on that on the way, instead of
    /// one before and one after the product); `false`, changing nothing, where the state would
    /// not be finite.
    #[inline(always)]
    fn advance<const SLOPED: bool>(&mut self, start: f64, h: f64) -> bool {
        let Some(discrete) = self.steps.recent(h) else { return false };
        let Some((z, products)) = self.cells.split_at_mut_checked(self.layout.len()) else { return false };
        // With the inputs held, the outputs at the new state come with the step (a master reads
        // them next); inputs that move change them after it.
        let then = (!SLOPED).then_some((&self.derived.outputs.rows, products.as_chunks_mut::<LANES>().0));
        if !discrete.advance(z, SLOPED.then_some(self.du.as_slice()), &mut self.scratch, then) {
            return false;
        }
        if SLOPED {
            for (u, du) in z[self.layout.states..].iter_mut().zip(self.du.iter_mut()) {
                *u += *du * h;
                *du = 0.0;
            }
            self.sloped = false;
        }
        self.derived.stepped(!SLOPED);
        self.time = start + h;
        true
    }

    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            parameters: self.parameters.clone(),
            start: self.start.clone(),
            state: self.state().to_vec(),
            inputs: self.inputs().to_vec(),
            input_slopes: self.du.clone(),
            time: self.time,
            region: self.piecewise.as_ref().map_or_else(Vec::new, |p| p.region().clone()),
        }
    }

    /// A simulator in the saved condition, after checking the snapshot fits this model and
    /// holds physical values.
    pub fn restore(model: Arc<Model>, s: &Snapshot) -> Result<Simulator> {
        let fits = s.parameters.len() == model.parameters.len()
            && s.start.len() == model.states.len()
            && s.state.len() == model.states.len()
            && s.inputs.len() == model.inputs.len()
            && s.input_slopes.len() == model.inputs.len();
        if !fits {
            return Err(Error::Invalid(format!("the saved sizes do not fit {}", model.name)));
        }
        let all_finite = [&s.start, &s.state, &s.inputs, &s.input_slopes].iter().all(|v| v.iter().all(|x| x.is_finite()));
        if !all_finite || !s.time.is_finite() {
            return Err(Error::Invalid("the saved state holds a value that is not finite".into()));
        }
        let changes: Vec<(usize, f64)> = s.parameters.iter().copied().enumerate().collect();
        let mut sim = Simulator::with_parameters_checking(model, &changes, true)?;
        sim.start.copy_from_slice(&s.start);
        sim.cells[..s.state.len()].copy_from_slice(&s.state);
        sim.inputs_mut().copy_from_slice(&s.inputs);
        sim.du.copy_from_slice(&s.input_slopes);
        sim.sloped = sim.du.iter().any(|d| *d != 0.0);
        sim.time = s.time;
        if let Some(p) = &mut sim.piecewise {
            if !p.admits(&s.region) {
                return Err(Error::Invalid(format!("the saved region does not fit {}", sim.model.name)));
            }
            p.set_region(s.region.clone());
        } else if !s.region.is_empty() {
            return Err(Error::Invalid(format!("the saved state has a region, and {} is linear", sim.model.name)));
        }
        Ok(sim)
    }
}

/// A nonlinear model's outputs into the products after `z` in `cells` (see [`Simulator`]); not
/// a number where the region's system cannot be formed.
fn nonlinear_outputs(piecewise: &mut Piecewise, cells: &mut [f64], layout: Layout) {
    let (z, products) = cells.split_at_mut(layout.len());
    if piecewise.ends(z, products.as_chunks_mut::<LANES>().0).is_err() {
        products.fill(f64::NAN);
    }
}

/// `Ok` for a finite value, else an error naming what it was for.
fn finite(value: f64, what: impl FnOnce() -> String) -> Result<()> {
    if value.is_finite() { Ok(()) } else { Err(Error::NotFinite { what: what(), value }) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn shipped_and_example_models() -> Vec<Model> {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
        let files = std::fs::read_dir(&folder).expect("the example model files").map(|entry| entry.expect("an example model file").path());
        let examples = files.filter(|path| path.extension().is_some_and(|x| x == "toml")).map(|path| {
            let text = std::fs::read_to_string(&path).expect("an example model file");
            crate::models::parse(&path.display().to_string(), &text).expect("a valid example model file")
        });
        crate::models::all().into_iter().chain(examples).collect()
    }

    /// Named products.
    type Named = Vec<(&'static str, Panels)>;

    /// What a model's steps multiply: `A`, `B` (for a nonlinear model the present region's,
    /// with the affine column), the rows computed with a step, and the other products.
    fn stepped_products(sim: &mut Simulator) -> (DMatrix<f64>, DMatrix<f64>, Panels, Named) {
        match &mut sim.piecewise {
            Some(p) => {
                let (a, b, [(_, ends), start]) = p.present_products();
                (a, b, ends, vec![start])
            }
            None => {
                let d = &sim.derived;
                let others = vec![("rates", d.rates.matrix.clone())];
                (d.state_space.a.clone(), d.state_space.b.clone(), d.outputs.rows.clone(), others)
            }
        }
    }

    /// Every product and step of the shipped and example models runs fixed-size code: a size
    /// missing from the lists in `engine/mod.rs` would fall back to the generic loops (the same
    /// results, at up to twice the cost).
    #[test]
    fn shipped_and_example_models_step_with_fixed_size_code() {
        let mut missing = Vec::new();
        for model in shipped_and_example_models() {
            let name = model.name.clone();
            let mut sim = Simulator::new(Arc::new(model));
            let (a, b, rows, others) = stepped_products(&mut sim);
            for (what, panels) in others.iter().chain([&("outputs", rows.clone())]).filter(|(_, p)| !p.is_fixed_size()) {
                missing.push(format!("{name} {what}: {} rows, {} columns", panels.rows(), panels.to_matrix().ncols()));
            }
            let discrete = Discrete::try_new(&a, &b, 1e-3, rows.rows()).expect("a step");
            if !discrete.is_fixed_size() {
                missing.push(format!("{name} step: {} states, {} inputs, {} output rows", a.nrows(), b.ncols(), rows.rows()));
            }
        }
        assert!(missing.is_empty(), "sizes without fixed-size code: {missing:#?}");
    }

    /// The fixed-size step and products give the generic code's states and outputs bit for
    /// bit, and the outputs a step computes with it are those computed afresh afterwards,
    /// for every shipped and example model, with inputs held and with input slopes.
    #[test]
    fn fixed_size_steps_and_outputs_are_the_generic_ones_bit_for_bit() {
        for model in shipped_and_example_models() {
            let name = model.name.clone();
            let mut sim = Simulator::new(Arc::new(model));
            let (a, b, rows, others) = stepped_products(&mut sim);
            let layout = Layout { states: a.nrows(), inputs: b.ncols() };
            let fixed = Discrete::try_new(&a, &b, 1e-3, rows.rows()).expect("a step");
            let generic = fixed.with_generic_code();
            let mut scratch = vec![[0.0; LANES]; panels_for(layout.states)];
            let cells = layout.len() + LANES * panels_for(rows.rows());
            let mut runs = [vec![0.0; cells], vec![0.0; cells]];
            for k in 0..200 {
                let u: Vec<f64> = (0..layout.inputs).map(|i| 0.01 * ((3 * k + 7 * i) as f64 * 0.37).sin()).collect();
                let du: Vec<f64> = u.iter().map(|v| 5.0 * v).collect();
                let slopes = (k % 3 == 0).then_some(du.as_slice());
                for (run, discrete) in runs.iter_mut().zip([&fixed, &generic]) {
                    run[layout.states..layout.len()].copy_from_slice(&u);
                    let (z, products) = run.split_at_mut(layout.len());
                    let products = products.as_chunks_mut::<LANES>().0;
                    assert!(discrete.advance(z, slopes, &mut scratch, Some((&rows, products))), "{name}: a finite step");
                }
                let [a, b] = &runs;
                assert!(a.iter().zip(b).all(|(a, b)| a.to_bits() == b.to_bits()), "{name}: fixed and generic differ at step {k}");
                let mut afresh = vec![[0.0; LANES]; panels_for(rows.rows())];
                rows.with_generic_kernel().multiply(&a[..layout.len()], &mut afresh, false);
                let with_step = &a[layout.len()..layout.len() + rows.rows()];
                assert!(
                    with_step.iter().zip(afresh.as_flattened()).all(|(a, b)| a.to_bits() == b.to_bits()),
                    "{name}: the outputs of step {k} differ from those computed afresh"
                );
                // The other products, over a vector as long as each one's columns.
                for (what, panels) in &others {
                    let v: Vec<f64> = (0..panels.to_matrix().ncols()).map(|j| a[j % a.len()]).collect();
                    let [mut fast, mut slow] =
                        [vec![[0.0; LANES]; panels_for(panels.rows())], vec![[0.0; LANES]; panels_for(panels.rows())]];
                    panels.multiply(&v, &mut fast, false);
                    panels.with_generic_kernel().multiply(&v, &mut slow, false);
                    assert!(
                        fast.as_flattened().iter().zip(slow.as_flattened()).all(|(a, b)| a.to_bits() == b.to_bits()),
                        "{name}: {what} differ"
                    );
                }
            }
        }
    }
}
