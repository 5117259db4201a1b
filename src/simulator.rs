//! One running model: parameters, state, inputs (with slopes) and time, advanced exactly. The
//! FMI layer and the command-line tools both drive this; it knows nothing of FMI call
//! sequences.

use nalgebra::{DMatrix, DVector};

use crate::engine::{Discrete, StepCache, dot};
use crate::spec::Spec;
use crate::system::{Mechanics, Modes, StateSpace};

/// Matrices that follow from the parameters; rebuilt on demand after a parameter change.
#[derive(Clone, Debug)]
struct Derived {
    state_space: StateSpace,
    /// Row-major `[C | D]`, one row per output.
    output: Vec<f64>,
    /// Row-major `[A | B]`, one row per state: the state derivatives.
    dynamics: Vec<f64>,
}

impl Derived {
    fn new(state_space: StateSpace) -> Derived {
        let rows = |left: &DMatrix<f64>, right: &DMatrix<f64>| -> Vec<f64> {
            (0..left.nrows()).flat_map(|r| left.row(r).iter().chain(right.row(r).iter()).copied().collect::<Vec<_>>()).collect()
        };
        let output = rows(&state_space.c, &state_space.d);
        let dynamics = rows(&state_space.a, &state_space.b);
        Derived { state_space, output, dynamics }
    }

    /// The derived matrices of the present parameters, built if a change dropped them.
    fn of<'a>(slot: &'a mut Option<Derived>, spec: &Spec, parameters: &[f64]) -> &'a Derived {
        slot.get_or_insert_with(|| Derived::new(StateSpace::new(spec, parameters)))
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
}

#[derive(Clone, Debug)]
pub struct Simulator {
    spec: &'static Spec,
    parameters: Vec<f64>,
    start: Vec<f64>,
    /// The state followed by the inputs, so that one row of `[Φ | Γ]` or `[C | D]` times this
    /// vector is one new state or one output.
    xu: Vec<f64>,
    /// Input slopes `u̇` over the coming step (first-order hold); zero after each step.
    du: Vec<f64>,
    sloped: bool,
    next: Vec<f64>,
    time: f64,
    derived: Option<Derived>,
    modes: Option<Modes>,
    steps: StepCache,
}

impl Simulator {
    pub fn new(spec: &'static Spec) -> Simulator {
        let n = spec.states.len();
        let m = spec.inputs.len();
        Simulator {
            spec,
            parameters: spec.defaults(),
            start: vec![0.0; n],
            xu: vec![0.0; n + m],
            du: vec![0.0; m],
            sloped: false,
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

    /// Replaces the whole state vector (Model Exchange's fmi2SetContinuousStates).
    pub fn set_state(&mut self, x: &[f64]) -> Result<(), String> {
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(format!("state {} ({}) = {} is not finite", i, self.spec.states[i].0, x[i]));
        }
        self.xu[..x.len()].copy_from_slice(x);
        Ok(())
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

    pub fn input_slope(&self, i: usize) -> f64 {
        self.du[i]
    }

    /// Sets the slope of input `i` over the coming step.
    pub fn set_input_slope(&mut self, i: usize, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("the derivative of {} = {value} is not finite", self.spec.inputs[i].0));
        }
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

    pub fn state_space(&mut self) -> &StateSpace {
        &Derived::of(&mut self.derived, self.spec, &self.parameters).state_space
    }

    /// `y_i = C_i x + D_i u` at the present state and inputs.
    pub fn output(&mut self, i: usize) -> f64 {
        let width = self.xu.len();
        let derived = Derived::of(&mut self.derived, self.spec, &self.parameters);
        dot(&derived.output[i * width..(i + 1) * width], &self.xu)
    }

    /// `ẋ_j = A_j x + B_j u`.
    pub fn state_derivative(&mut self, j: usize) -> f64 {
        let width = self.xu.len();
        let derived = Derived::of(&mut self.derived, self.spec, &self.parameters);
        dot(&derived.dynamics[j * width..(j + 1) * width], &self.xu)
    }

    /// The `order`-th time derivative of output `i` now, with the inputs moving at their set
    /// slopes: `y⁽ᵏ⁾ = C Aᵏ x + C Aᵏ⁻¹ B u + C Aᵏ⁻² B u̇ + D u⁽ᵏ⁾` (`u⁽ᵏ⁾ = 0` for `k ≥ 2`).
    pub fn output_derivative(&mut self, i: usize, order: u32) -> f64 {
        let n = self.spec.states.len();
        let x = DVector::from_column_slice(&self.xu[..n]);
        let u = DVector::from_column_slice(&self.xu[n..]);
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
        let (spec, parameters) = (self.spec, &self.parameters);
        self.modes.get_or_insert_with(|| Modes::new(&Mechanics::assemble(spec, parameters)))
    }

    /// Advances state and time by `h`, the inputs held or, where slopes are set, moving
    /// linearly; afterwards the inputs stand at their values at the new time and the slopes
    /// are zero. On error nothing changes.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("the step size {h} is not a finite positive number"));
        }
        let ss = &Derived::of(&mut self.derived, self.spec, &self.parameters).state_space;
        let discrete = self.steps.get(h, || Discrete::new(&ss.a, &ss.b, h));
        discrete.step(&self.xu, self.sloped.then_some(self.du.as_slice()), &mut self.next);
        if !self.next.iter().all(|x| x.is_finite()) {
            return Err(format!("the state after a step of {h} s is not finite"));
        }
        let n = self.next.len();
        self.xu[..n].copy_from_slice(&self.next);
        if self.sloped {
            for (u, du) in self.xu[n..].iter_mut().zip(self.du.iter_mut()) {
                *u += *du * h;
                *du = 0.0;
            }
            self.sloped = false;
        }
        self.time += h;
        Ok(())
    }

    pub fn snapshot(&self) -> Snapshot {
        let n = self.spec.states.len();
        Snapshot {
            parameters: self.parameters.clone(),
            start: self.start.clone(),
            state: self.xu[..n].to_vec(),
            inputs: self.xu[n..].to_vec(),
            input_slopes: self.du.clone(),
            time: self.time,
        }
    }

    /// A simulator in the saved condition, after checking the snapshot fits this model and
    /// holds physical values.
    pub fn restore(spec: &'static Spec, s: &Snapshot) -> Result<Simulator, String> {
        let fits = s.parameters.len() == spec.parameters.len()
            && s.start.len() == spec.states.len()
            && s.state.len() == spec.states.len()
            && s.inputs.len() == spec.inputs.len()
            && s.input_slopes.len() == spec.inputs.len();
        if !fits {
            return Err(format!("the saved sizes do not fit {}", spec.def.name));
        }
        let all_finite = [&s.start, &s.state, &s.inputs, &s.input_slopes].iter().all(|v| v.iter().all(|x| x.is_finite()));
        if !all_finite || !s.time.is_finite() {
            return Err("the saved state holds a value that is not finite".into());
        }
        let mut sim = Simulator::new(spec);
        let changes: Vec<(usize, f64)> = s.parameters.iter().copied().enumerate().collect();
        sim.set_parameters(&changes)?;
        let n = spec.states.len();
        sim.start.copy_from_slice(&s.start);
        sim.xu[..n].copy_from_slice(&s.state);
        sim.xu[n..].copy_from_slice(&s.inputs);
        sim.du.copy_from_slice(&s.input_slopes);
        sim.sloped = sim.du.iter().any(|d| *d != 0.0);
        sim.time = s.time;
        Ok(sim)
    }
}
