//! `ridefmu harmonic`: the response to a sinusoidal road `y = Y sin(2π v t / L)` from rest,
//! run through the packaged FMU's C API, beside the analytic steady state of every output. The
//! run passes the road's slope over each step (first-order hold), as the FMU declares it can
//! take, unless `--hold` asks for what a zero-order-hold master sees.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use clap::Args;

use crate::loader::{Fmu, Instance};
use crate::shipped;
use nalgebra::{Matrix3, Vector3};
use ridefmu_core::analysis::harmonic::{SteadyState, Wheel, steady_state};
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{InputKind, Model};
use serde_json::{Map, json};

use super::plot::{self, Panel, Series};
use crate::args;
use crate::master::existing_fmu;
use crate::output::{sci, write_atomically};

use super::package::PackagedForRun;
use super::shared::{Common, ModelArgs, SpeedArg};

#[derive(Args)]
pub struct HarmonicArgs {
    #[command(flatten)]
    model: ModelArgs,
    /// Road wavelength L in m.
    #[arg(long)]
    wavelength: f64,
    #[command(flatten)]
    speed: SpeedArg,
    /// Road amplitude Y in m.
    #[arg(long, default_value_t = 0.01)]
    amplitude: f64,
    /// Simulated time in s.
    #[arg(long, default_value_t = 10.0)]
    duration: f64,
    /// Communication step in s.
    #[arg(long, default_value_t = 0.001)]
    step: f64,
    /// Delay each wheel by its distance behind the foremost one (BicycleCar, FullCar:
    /// (a1 + a2) / v).
    #[arg(long)]
    wheelbase_delay: bool,
    /// Drive the right track out of phase with the left (HalfCar, FullCar: roll).
    #[arg(long)]
    anti_phase: bool,
    /// Hold each input over its step, as a zero-order-hold master does, instead of passing
    /// the road's slope (first-order hold).
    #[arg(long)]
    hold: bool,
    /// Write the input and the body and wheel responses as an SVG figure.
    #[arg(long, value_name = "FILE.svg")]
    plot: Option<PathBuf>,
    /// The FMU to run (default: fmu/<MODEL>.fmu for a shipped model; a model file is
    /// packaged into a temporary folder first).
    #[arg(long)]
    fmu: Option<PathBuf>,
    #[command(flatten)]
    common: Common,
}

impl HarmonicArgs {
    pub fn run(self) -> Result<()> {
        let chosen = self.model.on_road("harmonic")?;
        let model = &chosen.model;
        let assignments = args::assignments(model, &self.common.set)?;
        let excitation = Excitation {
            wavelength: args::positive("--wavelength", self.wavelength)?,
            speed: self.speed.value()?,
            amplitude: args::positive("--amplitude", self.amplitude)?,
            duration: args::positive("--duration", self.duration)?,
            step: args::positive("--step", self.step)?,
            wheelbase_delay: self.wheelbase_delay,
            anti_phase: self.anti_phase,
            hold: self.hold,
        };
        let packaged = if self.fmu.is_none() { PackagedForRun::new(&chosen, "harmonic")? } else { None };
        let fmu = existing_fmu(match (self.fmu, &packaged) {
            (Some(path), _) => path,
            (None, Some(packaged)) => packaged.fmu.clone(),
            (None, None) => shipped::fmu_folder(None)?.join(format!("{}.fmu", model.name)),
        })?;
        let response = simulate(model, &fmu, &assignments, &excitation)?;
        if let Some(path) = self.plot {
            let title = format!(
                "{}: L = {} m, v = {:.1} km/h, Y = {} m",
                model.name,
                excitation.wavelength,
                excitation.speed * 3.6,
                excitation.amplitude
            );
            write_atomically(&path, |partial| plot(partial, &title, &response))?;
        }
        if self.common.json {
            crate::output::print_json(&to_json(model, &excitation, &response));
        } else {
            print(model, &excitation, &response);
        }
        Ok(())
    }
}

pub struct Excitation {
    pub wavelength: f64,
    pub speed: f64,
    pub amplitude: f64,
    pub duration: f64,
    pub step: f64,
    /// Delay each wheel by its distance behind the foremost one (the bicycle car's rear wheel
    /// by `(a1 + a2) / v`); otherwise every wheel sees the road in phase.
    pub wheelbase_delay: bool,
    /// The right track (every track after the first) out of phase with the left.
    pub anti_phase: bool,
    /// Hold each input over its step instead of passing its slope.
    pub hold: bool,
}

impl Excitation {
    pub fn omega(&self) -> f64 {
        2.0 * PI * self.speed / self.wavelength
    }
}

/// A time response of every output with its analytic steady state.
pub struct Response {
    pub time: Vec<f64>,
    /// Road inputs at each time, each held over the step that starts there.
    pub inputs: Vec<(String, Vec<f64>)>,
    pub outputs: Vec<Trace>,
    pub wheels: Vec<Wheel>,
}

pub struct Trace {
    pub name: String,
    pub values: Vec<f64>,
    pub steady: SteadyState,
    /// Amplitude fitted to the last whole periods of the run's final quarter.
    pub tail_amplitude: Option<f64>,
}

/// Road elevation and velocity under a wheel, zero before the road reaches it.
fn road(e: &Excitation, t: f64, wheel: Wheel) -> (f64, f64) {
    if t < wheel.delay {
        return (0.0, 0.0);
    }
    let phase = e.omega() * (t - wheel.delay);
    let y = wheel.sign * e.amplitude;
    (y * phase.sin(), y * e.omega() * phase.cos())
}

/// How the road reaches each wheel under the excitation.
pub fn wheels(model: &Model, parameters: &[f64], e: &Excitation) -> Vec<Wheel> {
    let delays = if e.wheelbase_delay { model.road_delays(parameters, e.speed) } else { vec![0.0; model.roads.len()] };
    let first = model.roads.first().map_or(0, |r| r.track);
    model
        .roads
        .iter()
        .zip(delays)
        .map(|(r, delay)| Wheel { delay, sign: if e.anti_phase && r.track != first { -1.0 } else { 1.0 } })
        .collect()
}

/// Runs the FMU at `fmu_path` from rest under the excitation as a co-simulation master does:
/// inputs set at the start of each step with their slope over it (unless held), outputs read
/// after it.
pub fn simulate(model: &Arc<Model>, fmu_path: &Path, assignments: &[(String, f64)], e: &Excitation) -> Result<Response> {
    let parameters = args::parameters(model, assignments, true)?;
    let wheels = wheels(model, &parameters, e);
    let fmu = Fmu::open(fmu_path)?;
    if fmu.model_name != model.name {
        return Err(Error::Invalid(format!("{} holds {}, not {}", fmu_path.display(), fmu.model_name, model.name)));
    }
    let instance = Instance::new(&fmu, "harmonic")?;
    let steps = (e.duration / e.step).round() as usize;
    instance.setup(0.0, Some(steps as f64 * e.step))?;
    for (name, value) in assignments {
        instance.set_real(&[fmu.value_reference(name)?], &[*value])?;
    }
    let input_names: Vec<String> = model.inputs.iter().map(|i| i.name.clone()).collect();
    let input_vrs = input_names.iter().map(|n| fmu.value_reference(n)).collect::<Result<Vec<_>, _>>()?;
    let output_names = fmu.names_with_causality("output");
    let output_vrs = output_names.iter().map(|n| fmu.value_reference(n)).collect::<Result<Vec<_>, _>>()?;
    let inputs_at = |t: f64| -> Vec<f64> {
        model
            .inputs
            .iter()
            .map(|i| match i.kind {
                InputKind::RoadElevation(r) => road(e, t, wheels[r]).0,
                InputKind::RoadVelocity(r) => road(e, t, wheels[r]).1,
                InputKind::Force(_) => 0.0,
            })
            .collect()
    };

    // Sample k holds the time t_k, the road at t_k (applied over the step that starts there)
    // and the outputs read at t_k (after the step that ends there, before the next input).
    let mut time = Vec::with_capacity(steps + 1);
    let mut inputs: Vec<Vec<f64>> = vec![Vec::with_capacity(steps + 1); input_vrs.len()];
    let mut outputs: Vec<Vec<f64>> = vec![Vec::with_capacity(steps + 1); output_vrs.len()];
    let mut y = vec![0.0; output_vrs.len()];
    instance.enter_initialization_mode()?;
    instance.set_real(&input_vrs, &inputs_at(0.0))?;
    instance.exit_initialization_mode()?;
    for k in 0..=steps {
        let t = k as f64 * e.step;
        if k > 0 {
            instance.do_step((k - 1) as f64 * e.step, e.step)?;
        }
        instance.get_real(&output_vrs, &mut y)?;
        let u = inputs_at(t);
        if k < steps {
            instance.set_real(&input_vrs, &u)?;
            if !e.hold {
                // The chord over the step: the FMU then follows the road's piecewise-linear
                // interpolant exactly, continuous from step to step.
                let slopes: Vec<f64> = inputs_at(t + e.step).iter().zip(&u).map(|(next, now)| (next - now) / e.step).collect();
                instance.set_input_slopes(&input_vrs, &slopes)?;
            }
        }
        time.push(t);
        inputs.iter_mut().zip(&u).for_each(|(series, v)| series.push(*v));
        outputs.iter_mut().zip(&y).for_each(|(series, v)| series.push(*v));
    }
    instance.terminate()?;

    let ss = StateSpace::new(model, &parameters);
    let steady = steady_state(model, &ss, e.omega(), e.amplitude, &wheels)?;
    let traces = output_names
        .into_iter()
        .zip(outputs)
        .map(|(name, values)| {
            let o = model.output(&name).ok_or_else(|| Error::Invalid(format!("{name} is not an output of {}", model.name)))?;
            let tail_amplitude = tail_amplitude(&time, &values, e.omega());
            Ok(Trace { name, values, steady: steady[o], tail_amplitude })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Response { time, inputs: input_names.into_iter().zip(inputs).collect(), outputs: traces, wheels })
}

/// Least-squares amplitude of `a sin ωt + b cos ωt + c` over the whole periods that fit in
/// the final quarter of the run.
fn tail_amplitude(time: &[f64], values: &[f64], omega: f64) -> Option<f64> {
    let end = *time.last()?;
    let period = 2.0 * PI / omega;
    let periods = (0.25 * end / period).floor();
    if periods < 1.0 {
        return None;
    }
    let start = end - periods * period;
    let (mut normal, mut rhs) = (Matrix3::<f64>::zeros(), Vector3::<f64>::zeros());
    for (&t, &y) in time.iter().zip(values).filter(|(t, _)| **t >= start) {
        let basis = Vector3::new((omega * t).sin(), (omega * t).cos(), 1.0);
        normal += basis * basis.transpose();
        rhs += basis * y;
    }
    let coefficients = normal.lu().solve(&rhs)?;
    Some(coefficients[0].hypot(coefficients[1]))
}

fn degrees(rad: f64) -> f64 {
    rad.to_degrees()
}

pub fn to_json(model: &Model, e: &Excitation, r: &Response) -> serde_json::Value {
    let mut outputs = Map::new();
    for t in &r.outputs {
        outputs.insert(
            t.name.clone(),
            json!({
                "amplitude": t.steady.amplitude,
                "phase": t.steady.phase,
                "tail_amplitude": t.tail_amplitude,
                "series": t.values,
            }),
        );
    }
    let inputs: Map<String, serde_json::Value> = r.inputs.iter().map(|(n, v)| (n.clone(), json!(v))).collect();
    json!({
        "model": model.name,
        // The steady state's; the run is the model itself.
        "linearized": !model.is_linear(),
        "wavelength": e.wavelength,
        "speed": e.speed,
        "amplitude": e.amplitude,
        "omega": e.omega(),
        "step": e.step,
        "duration": e.duration,
        "delays": r.wheels.iter().map(|w| w.delay).collect::<Vec<_>>(),
        "signs": r.wheels.iter().map(|w| w.sign).collect::<Vec<_>>(),
        "hold": e.hold,
        "largest_tail_deviation": largest_tail_deviation(r),
        "time": r.time,
        "inputs": inputs,
        "outputs": outputs,
    })
}

/// The figure of a run: road input, body and wheel displacements, and the body's rotation.
pub fn plot(path: &Path, title: &str, r: &Response) -> Result<()> {
    let series = |name: &str, values: &[f64]| Series {
        label: name.to_string(),
        points: r.time.iter().copied().zip(values.iter().copied()).collect(),
    };
    let mut panels = vec![Panel {
        y_label: "road z (m)".into(),
        series: r.inputs.iter().filter(|(n, _)| n.ends_with(".z")).map(|(n, v)| series(n, v)).collect(),
    }];
    let pick = |f: &dyn Fn(&str) -> bool| r.outputs.iter().filter(|t| f(&t.name)).map(|t| series(&t.name, &t.values)).collect::<Vec<_>>();
    panels.push(Panel { y_label: "body z (m)".into(), series: pick(&|n| n == "body.z") });
    let rotation = pick(&|n| n == "body.pitch" || n == "body.roll");
    if !rotation.is_empty() {
        panels.push(Panel { y_label: "body angle (rad)".into(), series: rotation });
    }
    panels.push(Panel { y_label: "wheel z (m)".into(), series: pick(&|n| n.ends_with("wheel.z")) });
    Ok(plot::time_histories(path, title, &panels)?)
}

pub fn print(model: &Model, e: &Excitation, r: &Response) {
    if let Some(note) = args::linearization(model, "the steady state", "the run tail is the model itself") {
        println!("{note}");
    }
    println!(
        "{}: road Y sin(2 pi v t / L), Y = {} m, L = {} m, v = {:.3} m/s: omega = {:.4} rad/s ({:.4} Hz); {} s from rest in steps of {} s through the FMU",
        model.name,
        e.amplitude,
        e.wavelength,
        e.speed,
        e.omega(),
        e.omega() / (2.0 * PI),
        e.duration,
        e.step
    );
    if r.wheels.iter().any(|w| w.delay > 0.0 || w.sign < 0.0) {
        let wheels: Vec<String> = model
            .roads
            .iter()
            .zip(&r.wheels)
            .map(|(road, w)| format!("{} {}{:.4} s", road.name, if w.sign < 0.0 { "opposite, " } else { "" }, w.delay))
            .collect();
        println!("road at each wheel: {}", wheels.join(", "));
    }
    let width = r.outputs.iter().map(|t| t.name.chars().count()).fold(30, usize::max);
    println!("{:<width$} {:>14} {:>10} {:>14}", "output", "steady ampl.", "phase deg", "run tail ampl.");
    for t in &r.outputs {
        let tail = t.tail_amplitude.map_or("-".to_string(), |a| sci(a, 6));
        // An output that does not move has no phase (its amplitude is 0 to roundoff).
        let (amplitude, phase) = match t.steady.amplitude {
            0.0 => ("0".to_string(), "-".to_string()),
            a => (sci(a, 6), format!("{:.2}", degrees(t.steady.phase))),
        };
        println!("{:<width$} {amplitude:>14} {phase:>10} {tail:>14}", t.name);
    }
    let deviation = largest_tail_deviation(r).map_or("-".to_string(), |d| format!("{:.2e}", d));
    if e.hold {
        println!(
            "The run holds each input over its step (--hold), as a zero-order-hold master such as fmpy's default \
             does: outputs that the road drives directly (wheel accelerations, tire deflections and loads) lag by half \
             a step in that term; the run tail misses the steady state by up to {deviation} of its amplitude. Without \
             --hold the run passes each step's road slope and follows the road exactly."
        );
    } else {
        println!(
            "The run passes each step's road slope (fmi2SetRealInputDerivatives, first-order hold), so the FMU follows \
             the road's piecewise-linear interpolant exactly: the run tail meets the steady state to O((omega h)^2), here \
             within {deviation} of each amplitude. --hold shows what a zero-order-hold master sees instead."
        );
    }
}

/// The largest relative difference between a run's tail amplitude and the steady state, over
/// the outputs with a steady amplitude above roundoff.
pub fn largest_tail_deviation(r: &Response) -> Option<f64> {
    let scale = r.outputs.iter().map(|t| t.steady.amplitude).fold(0.0, f64::max);
    r.outputs
        .iter()
        .filter(|t| t.steady.amplitude > 1e-9 * scale)
        .filter_map(|t| Some((t.tail_amplitude? - t.steady.amplitude).abs() / t.steady.amplitude))
        .reduce(f64::max)
}
