//! One running model: parameters, state, inputs and time, advanced exactly. The FMI layer and
//! the command-line tools both drive this; it knows nothing of FMI call sequences.

use crate::engine::{Discrete, StepCache, dot};
use crate::spec::Spec;
use crate::system::{Mechanics, Modes, StateSpace};

/// Matrices that follow from the parameters; rebuilt on demand after a parameter change.
#[derive(Clone, Debug)]
struct Derived {
    state_space: StateSpace,
    /// Row-major `[C | D]`, one row per output.
    output: Vec<f64>,
}

#[derive(Clone, Debug)]
pub struct Simulator {
    spec: &'static Spec,
    parameters: Vec<f64>,
    start: Vec<f64>,
    /// The state followed by the inputs, so that one row of `[Φ | Γ]` or `[C | D]` times this
    /// vector is one new state or one output.
    xu: Vec<f64>,
    next: Vec<f64>,
    time: f64,
    derived: Option<Derived>,
    modes: Option<Modes>,
    steps: StepCache,
}

impl Simulator {
    pub fn new(spec: &'static Spec) -> Simulator {
        let n = spec.states.len();
        Simulator {
            spec,
            parameters: spec.defaults(),
            start: vec![0.0; n],
            xu: vec![0.0; n + spec.inputs.len()],
            next: vec![0.0; n],
            time: 0.0,
            derived: None,
            modes: None,
            steps: StepCache::default(),
        }
    }

    pub fn spec(&self) -> &'static Spec {
        self.spec
    }

    pub fn parameters(&self) -> &[f64] {
        &self.parameters
    }

    pub fn parameter(&self, i: usize) -> f64 {
        self.parameters[i]
    }

    /// Sets several parameters at once: all of them, or none if one is not physical.
    pub fn set_parameters(&mut self, changes: &[(usize, f64)]) -> Result<(), String> {
        let mut candidate = self.parameters.clone();
        for &(i, value) in changes {
            let p = &self.spec.parameters[i];
            if !value.is_finite() || !p.bound.admits(value) {
                return Err(format!("{} = {value} is not physical: it must be finite and {}", p.name, p.bound.describe()));
            }
            candidate[i] = value;
        }
        let state_space = StateSpace::new(self.spec, &candidate);
        if !state_space.is_finite() {
            let names: Vec<String> = changes.iter().map(|&(i, v)| format!("{} = {v}", self.spec.parameters[i].name)).collect();
            return Err(format!("{} gives a system matrix that is not finite", names.join(", ")));
        }
        self.parameters = candidate;
        self.derived = Some(Derived::new(state_space));
        self.modes = None;
        self.steps.clear();
        Ok(())
    }

    pub fn start(&self, i: usize) -> f64 {
        self.start[i]
    }

    /// Sets the start value of state `i` and the state itself (the model has not moved yet).
    pub fn set_start(&mut self, i: usize, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("start.{} = {value} is not finite", self.spec.states[i].0));
        }
        self.start[i] = value;
        self.xu[i] = value;
        Ok(())
    }

    pub fn state(&self) -> &[f64] {
        &self.xu[..self.spec.states.len()]
    }

    pub fn input(&self, i: usize) -> f64 {
        self.xu[self.spec.states.len() + i]
    }

    pub fn set_input(&mut self, i: usize, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("{} = {value} is not finite", self.spec.inputs[i].0));
        }
        self.xu[self.spec.states.len() + i] = value;
        Ok(())
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn set_time(&mut self, time: f64) {
        self.time = time;
    }

    pub fn state_space(&mut self) -> &StateSpace {
        &Derived::of(&mut self.derived, self.spec, &self.parameters).state_space
    }

    /// `y_i = C_i x + D_i u` at the present state and inputs.
    pub fn output(&mut self, i: usize) -> f64 {
        let width = self.xu.len();
        let derived = Derived::of(&mut self.derived, self.spec, &self.parameters);
        dot(&derived.output[i * width..(i + 1) * width], &self.xu)
    }

    pub fn modes(&mut self) -> &Modes {
        let (spec, parameters) = (self.spec, &self.parameters);
        self.modes.get_or_insert_with(|| Modes::new(&Mechanics::assemble(spec, parameters)))
    }

    /// Advances state and time by `h` with the inputs held; on error nothing changes.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("the step size {h} is not a finite positive number"));
        }
        let ss = &Derived::of(&mut self.derived, self.spec, &self.parameters).state_space;
        let discrete = self.steps.get(h, || Discrete::zero_order_hold(&ss.a, &ss.b, h));
        discrete.step(&self.xu, &mut self.next);
        if !self.next.iter().all(|x| x.is_finite()) {
            return Err(format!("the state after a step of {h} s is not finite"));
        }
        let n = self.next.len();
        self.xu[..n].copy_from_slice(&self.next);
        self.time += h;
        Ok(())
    }
}

impl Derived {
    fn new(state_space: StateSpace) -> Derived {
        let (c, d) = (&state_space.c, &state_space.d);
        let output = (0..c.nrows()).flat_map(|r| c.row(r).iter().chain(d.row(r).iter()).copied().collect::<Vec<_>>()).collect();
        Derived { state_space, output }
    }

    /// The derived matrices of the present parameters, built if a change dropped them.
    fn of<'a>(slot: &'a mut Option<Derived>, spec: &Spec, parameters: &[f64]) -> &'a Derived {
        slot.get_or_insert_with(|| Derived::new(StateSpace::new(spec, parameters)))
    }
}
