//! `ridefmu simulate`: a car on a road, the native co-simulation master. It runs the packaged
//! road and car FMUs through their C API. The road depends on nothing the car does, so each
//! communication step first advances the road, then passes the car the road's elevations and
//! velocities at the step's start with the slopes to their values at its end: the car's
//! first-order hold then follows a road that is linear over the step exactly (a random road,
//! stepped from sample to sample, is), and any road to second order in the step. Rows are
//! written to the CSV as they come; Ctrl-C stops after the current step with everything so far
//! written and summarized.

use std::io::Write;
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use nalgebra::DMatrix;
use ridefmu::loader::{Fmu, Instance};
use ridefmu::ssp::{controller_name, wheelbase, wiring};
use ridefmu_core::analysis::ride::{self, static_loads};
use ridefmu_core::analysis::weighting::wk_state_space;
use ridefmu_core::control::{self, Law};
use ridefmu_core::engine::{Discrete, LANES, panels_for};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{ElementKind, Model, Quantity};
use serde_json::{Map, Value, json};

use super::plot::{self, Panel, Series};
use super::{args, sci};

/// What to run.
pub struct Options {
    pub road: String,
    pub speed: f64,
    pub duration: f64,
    pub step: Option<f64>,
    pub settle: f64,
    pub sets: Vec<String>,
    pub out: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    pub outputs: Vec<String>,
    pub fmu_dir: PathBuf,
    /// The car's FMU when it is not `fmu_dir`'s (a model file packaged for the run).
    pub car_fmu: Option<PathBuf>,
    pub json: bool,
    /// One SuspensionController per corner running this law, if any.
    pub controller: Option<Law>,
}

/// Which FMU a setting is for: the road, the car, or every corner's controller.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Target {
    Road,
    Car,
    Controller,
}

/// A value for a variable of either FMU, typed as its modelDescription declares it.
enum Setting {
    Real(f64),
    Integer(i32),
    Text(String),
}

/// The road settings a `--road` choice stands for.
fn road_settings(road: &str) -> Result<Vec<(String, Setting)>> {
    let profile = |k| ("profile".to_string(), Setting::Integer(k));
    let (kind, argument) = road.split_once(':').map_or((road, None), |(k, a)| (k, Some(a)));
    Ok(match (kind, argument) {
        ("flat", None) => vec![profile(0)],
        ("harmonic", None) => vec![profile(1)],
        ("bump", None) => vec![profile(3)],
        ("iso8608", Some(class)) => {
            let index = ride::ROAD_CLASSES.iter().position(|(c, _)| class.eq_ignore_ascii_case(&c.to_string()));
            let index = index.ok_or_else(|| Error::Invalid(format!("--road {road}: unknown ISO 8608 class {class:?} (A to H)")))?;
            vec![profile(2), ("iso8608.class".into(), Setting::Integer(index as i32 + 1))]
        }
        ("file", Some(path)) => {
            let path = std::fs::canonicalize(path).map_err(|e| Error::io(path, e))?;
            vec![profile(4), ("file".into(), Setting::Text(path.display().to_string()))]
        }
        _ => return Err(Error::Invalid(format!("--road {road:?}: expected iso8608:CLASS, harmonic, bump, flat or file:PATH"))),
    })
}

/// Applies `name = value` to whichever FMU has the variable.
fn assign(fmu: &Fmu, instance: &Instance, name: &str, value: &Setting) -> Result<()> {
    let vr = [fmu.value_reference(name)?];
    match value {
        Setting::Real(x) => instance.set_real(&vr, &[*x]),
        Setting::Integer(k) => instance.set_integer(&vr, &[*k]),
        Setting::Text(s) => instance.set_string(&vr, &[s]),
    }
}

/// `--set NAME=VALUE`, parsed for the type of the variable in the FMU that has it;
/// `controller.NAME` is the controllers' `NAME`.
fn parse_set(road: &Fmu, car: &Fmu, controller: Option<&Fmu>, set: &str) -> Result<(Target, String, Setting)> {
    let (name, text) = set.split_once('=').ok_or_else(|| Error::Invalid(format!("--set {set:?}: expected NAME=VALUE")))?;
    let name = name.trim();
    let on_controller = name.strip_prefix("controller.").and_then(|n| controller.and_then(|c| c.variable(n)).map(|v| (n, v)));
    let (target, name, variable) = match (on_controller, car.variable(name), road.variable(name)) {
        (Some((n, v)), _, _) => (Target::Controller, n, v),
        (None, Some(v), _) => (Target::Car, name, v),
        (None, None, Some(v)) => (Target::Road, name, v),
        (None, None, None) => {
            let controllers = if controller.is_some() { ", the controllers (controller.NAME)" } else { "" };
            return Err(Error::Invalid(format!(
                "--set {set}: neither {}{controllers} nor the road has a variable {name:?}",
                car.model_name
            )));
        }
    };
    let bad = || Error::Invalid(format!("--set {set}: {text:?} is not a {} value", variable.ty));
    let value = match variable.ty.as_str() {
        "Integer" => Setting::Integer(text.trim().parse().map_err(|_| bad())?),
        "String" => Setting::Text(text.to_string()),
        _ => Setting::Real(text.trim().parse().map_err(|_| bad())?),
    };
    Ok((target, name.to_string(), value))
}

/// Running statistics of one output from the settling time on.
#[derive(Default)]
struct Moments {
    count: usize,
    sum_squares: f64,
    peak: f64,
}

impl Moments {
    fn add(&mut self, y: f64) {
        self.count += 1;
        self.sum_squares += y * y;
        self.peak = self.peak.max(y.abs());
    }

    fn rms(&self) -> f64 {
        (self.sum_squares / self.count.max(1) as f64).sqrt()
    }
}

/// ISO 2631-1 `Wk` applied to a sampled signal, exactly for the signal linear between samples.
struct Weighting {
    discrete: Discrete,
    c: DMatrix<f64>,
    d: f64,
    h: f64,
    /// `[x, u]` as the engine steps it: the state, then the last sample.
    z: Vec<f64>,
    scratch: Vec<[f64; LANES]>,
}

impl Weighting {
    fn new(h: f64) -> Weighting {
        let (a, b, c, d) = wk_state_space();
        let states = a.nrows();
        Weighting { discrete: Discrete::new(&a, &b, h), c, d, h, z: vec![0.0; states + 1], scratch: vec![[0.0; LANES]; panels_for(states)] }
    }

    /// Advances from the previous sample to `u` and returns the weighted value at `u`.
    fn push(&mut self, u: f64) -> f64 {
        let input = self.z.len() - 1;
        let slope = [(u - self.z[input]) / self.h];
        // A finite sample keeps the stable filter's state finite.
        assert!(self.discrete.advance(&mut self.z, Some(&slope), &mut self.scratch, None), "the Wk filter's state stays finite");
        self.z[input] = u;
        (0..input).map(|k| self.c[(0, k)] * self.z[k]).sum::<f64>() + self.d * u
    }
}

/// The ride summary of a run.
struct Summary {
    body: Moments,
    weighted: Moments,
    fourth_power: f64,
    weighting: Weighting,
    /// `(output index, name, moments)` of suspension deflections and tire forces.
    outputs: Vec<(usize, String, Moments)>,
    /// Static load and lift-off events of each tire force, by position in `outputs`.
    liftoff: Vec<(usize, f64, usize, bool)>,
    h: f64,
    body_index: usize,
}

impl Summary {
    fn new(model: &Model, names: &[String], parameters: &[f64], h: f64) -> Result<Summary> {
        let index = |name: &str| names.iter().position(|n| n == name);
        let body_index = index("body.a").ok_or_else(|| Error::Invalid(format!("{} has no body.a output", model.name)))?;
        let loads = static_loads(model, parameters);
        let (mut outputs, mut liftoff) = (Vec::new(), Vec::new());
        for output in &model.outputs {
            let tire = match output.quantity {
                Quantity::Deflection(e) if model.elements[e].kind == ElementKind::Suspension => None,
                Quantity::TireForce(e) => Some(loads.iter().find(|(i, _)| *i == e).map_or(f64::INFINITY, |l| l.1)),
                _ => continue,
            };
            if let Some(load) = tire {
                liftoff.push((outputs.len(), load, 0, false));
            }
            outputs.push((index(&output.name).expect("every output is read"), output.name.clone(), Moments::default()));
        }
        Ok(Summary {
            body: Moments::default(),
            weighted: Moments::default(),
            fourth_power: 0.0,
            weighting: Weighting::new(h),
            outputs,
            liftoff,
            h,
            body_index,
        })
    }

    /// One sample of the car's outputs; `counted` once past the settling time.
    fn add(&mut self, y: &[f64], counted: bool) {
        let a = y[self.body_index];
        let aw = self.weighting.push(a);
        if !counted {
            return;
        }
        self.body.add(a);
        self.weighted.add(aw);
        self.fourth_power += aw.powi(4) * self.h;
        for (index, _, moments) in &mut self.outputs {
            moments.add(y[*index]);
        }
        for (k, load, events, lifted) in &mut self.liftoff {
            // Lift-off: the dynamic load takes away more than the static load.
            let off = y[self.outputs[*k].0] < -*load;
            if off && !*lifted {
                *events += 1;
            }
            *lifted = off;
        }
    }

    fn to_json(&self) -> Value {
        let mut map = Map::new();
        map.insert(
            "body.a".into(),
            json!({"rms": self.body.rms(), "rms_wk": self.weighted.rms(), "peak": self.body.peak, "vdv": self.fourth_power.powf(0.25)}),
        );
        for (k, (_, name, moments)) in self.outputs.iter().enumerate() {
            let mut entry = Map::new();
            entry.insert("rms".into(), moments.rms().into());
            entry.insert("peak".into(), moments.peak.into());
            if let Some((_, load, events, _)) = self.liftoff.iter().find(|l| l.0 == k) {
                entry.insert("static_load".into(), (*load).into());
                entry.insert("liftoff_count".into(), (*events).into());
            }
            map.insert(name.clone(), Value::Object(entry));
        }
        Value::Object(map)
    }

    fn print(&self) {
        println!("{:<30} {:>12} {:>12} {:>12} {:>12}", "output", "RMS", "Wk RMS", "peak", "VDV / lift-offs");
        let b = &self.body;
        println!(
            "{:<30} {:>12} {:>12} {:>12} {:>12}",
            "body.a (m/s2)",
            sci(b.rms(), 4),
            sci(self.weighted.rms(), 4),
            sci(b.peak, 4),
            sci(self.fourth_power.powf(0.25), 4)
        );
        for (k, (_, name, m)) in self.outputs.iter().enumerate() {
            let events = self.liftoff.iter().find(|l| l.0 == k).map_or(String::new(), |l| l.2.to_string());
            println!("{:<30} {:>12} {:>12} {:>12} {:>12}", name, sci(m.rms(), 4), "", sci(m.peak, 4), events);
        }
    }
}

/// Every `stride`-th sample of the outputs to draw.
pub struct Traces {
    pub names: Vec<String>,
    columns: Vec<usize>,
    stride: usize,
    pub points: Vec<Vec<(f64, f64)>>,
}

/// A finished (or stopped) run.
pub struct Run {
    pub step: f64,
    pub steps: usize,
    pub stopped: bool,
    summary: Summary,
    pub traces: Traces,
}

impl Run {
    /// The ride summary as JSON: `{"body.a": {"rms", "rms_wk", "peak", "vdv"}, ...}`.
    pub fn summary(&self) -> Value {
        self.summary.to_json()
    }

    /// The drawn outputs as stacked panels.
    pub fn panels(&self) -> Vec<Panel> {
        self.traces
            .names
            .iter()
            .zip(&self.traces.points)
            .map(|(name, points)| Panel { y_label: name.clone(), series: vec![Series { label: name.clone(), points: points.clone() }] })
            .collect()
    }
}

/// One corner's controller in the loop: the car outputs it measures (indices in the row), its
/// input and output value references, the car's force input, and the row column of its force
/// (its damping follows).
struct Loop<'a> {
    instance: &'a Instance<'a>,
    measured: Vec<usize>,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    force: u32,
    column: usize,
}

/// Every controller's force and damping from the car outputs in `row`, written into it.
fn command(loops: &[Loop], row: &mut [f64]) -> Result<()> {
    for l in loops {
        let measured: Vec<f64> = l.measured.iter().map(|&k| row[k]).collect();
        l.instance.set_real(&l.inputs, &measured)?;
        l.instance.get_real(&l.outputs, &mut row[l.column..l.column + 2])?;
    }
    Ok(())
}

/// Runs the car on the road as `options` say, writing the CSV if asked.
pub fn execute(model: &Arc<Model>, options: &Options) -> Result<Run> {
    let fmu_path = |name: &str| {
        let path = options.fmu_dir.join(format!("{name}.fmu"));
        if path.is_file() {
            Ok(path)
        } else {
            Err(Error::Invalid(format!("{} is missing: build the FMUs with `cargo run --release`", path.display())))
        }
    };
    let road_fmu = Fmu::open(&fmu_path("Road")?)?;
    let car_fmu = Fmu::open(&match &options.car_fmu {
        Some(path) => path.clone(),
        None => fmu_path(&model.name)?,
    })?;
    let controller_fmu = options.controller.map(|_| fmu_path("SuspensionController").and_then(|p| Fmu::open(&p))).transpose()?;
    let mut settings: Vec<(Target, String, Setting)> =
        road_settings(&options.road)?.into_iter().map(|(n, v)| (Target::Road, n, v)).collect();
    settings.push((Target::Road, "vehicle.speed".into(), Setting::Real(options.speed)));
    if let Some(law) = options.controller {
        settings.push((Target::Controller, "law".into(), Setting::Integer(law as i32)));
    }
    let sets = options.sets.iter().map(|s| parse_set(&road_fmu, &car_fmu, controller_fmu.as_ref(), s)).collect::<Result<Vec<_>>>()?;
    let car_assignments: Vec<(String, f64)> = sets
        .iter()
        .filter_map(|(target, n, v)| match (target, v) {
            (Target::Car, Setting::Real(x)) => Some((n.clone(), *x)),
            _ => None,
        })
        .collect();
    let parameters = args::parameters(model, &car_assignments, true)?;
    if let Some(b) = wheelbase(model, &parameters) {
        settings.push((Target::Road, "wheelbase".into(), Setting::Real(b)));
    }
    settings.extend(sets);
    let spacing = settings.iter().rev().find_map(|(target, n, v)| match (target, n.as_str(), v) {
        (Target::Road, "iso8608.spacing", Setting::Real(x)) => Some(*x),
        _ => None,
    });
    let random = settings.iter().any(|(_, n, v)| n == "profile" && matches!(v, Setting::Integer(2)));
    // On a random road the default step crosses one road sample, so that the road is linear
    // over every step and the coupled step exact.
    let h = match options.step {
        Some(h) => args::positive("--step", h)?,
        None if random && options.speed > 0.0 => spacing.unwrap_or(0.01) / options.speed,
        None => 0.001,
    };
    let steps = (args::positive("--duration", options.duration)? / h).round().max(1.0) as usize;
    let stop = steps as f64 * h;

    let road = Instance::new(&road_fmu, "road")?;
    let car = Instance::new(&car_fmu, "car")?;
    let corners = if controller_fmu.is_some() { control::corners(model)? } else { Vec::new() };
    let controllers = match &controller_fmu {
        Some(fmu) => corners.iter().map(|c| Instance::new(fmu, &controller_name(&c.prefix))).collect::<Result<Vec<_>>>()?,
        None => Vec::new(),
    };
    let instances = || [&road, &car].into_iter().chain(&controllers);
    for instance in instances() {
        instance.setup(0.0, Some(stop))?;
    }
    for (target, name, value) in &settings {
        match target {
            Target::Road => assign(&road_fmu, &road, name, value)?,
            Target::Car => assign(&car_fmu, &car, name, value)?,
            Target::Controller => {
                for c in &controllers {
                    assign(controller_fmu.as_ref().expect("controllers"), c, name, value)?;
                }
            }
        }
    }
    for instance in instances() {
        instance.enter_initialization_mode()?;
    }
    road.exit_initialization_mode()?;
    for c in &controllers {
        c.exit_initialization_mode()?;
    }

    let pairs = wiring(model)?;
    let vrs = |fmu: &Fmu, names: &[String]| names.iter().map(|n| fmu.value_reference(n)).collect::<Result<Vec<_>>>();
    let road_names: Vec<String> = pairs.iter().flat_map(|(w, _)| [format!("{w}.z"), format!("{w}.v")]).collect();
    let input_names: Vec<String> = pairs.iter().flat_map(|(_, r)| [format!("{r}.z"), format!("{r}.v")]).collect();
    let road_all = road_fmu.names_with_causality("output");
    let car_outputs = car_fmu.names_with_causality("output");
    let (road_vrs, input_vrs, road_all_vrs, car_vrs) =
        (vrs(&road_fmu, &road_names)?, vrs(&car_fmu, &input_names)?, vrs(&road_fmu, &road_all)?, vrs(&car_fmu, &car_outputs)?);
    // The controllers' force and damping follow the car's outputs in the rows.
    let mut car_all = car_outputs.clone();
    let mut loops = Vec::new();
    for (corner, instance) in corners.iter().zip(&controllers) {
        let fmu = controller_fmu.as_ref().expect("controllers");
        let measured: Vec<usize> =
            corner.measured.iter().map(|(_, o)| car_outputs.iter().position(|n| n == o).expect("a car output")).collect();
        let inputs = vrs(fmu, &corner.measured.iter().map(|(i, _)| i.to_string()).collect::<Vec<_>>())?;
        let force = car_fmu.value_reference(&format!("{}suspension.force", corner.prefix))?;
        loops.push(Loop {
            instance,
            measured,
            inputs,
            outputs: vrs(fmu, &["force".to_string(), "damping".to_string()])?,
            force,
            column: car_all.len(),
        });
        car_all.extend(["force", "damping"].map(|o| format!("{}.{o}", controller_name(&corner.prefix))));
    }
    let (mut u, mut next, mut du) = (vec![0.0; road_vrs.len()], vec![0.0; road_vrs.len()], vec![0.0; road_vrs.len()]);
    let (mut r, mut y) = (vec![0.0; road_all.len()], vec![0.0; car_all.len()]);
    road.get_real(&road_vrs, &mut u)?;
    car.set_real(&input_vrs, &u)?;
    car.exit_initialization_mode()?;
    let ncar = car_outputs.len();

    let mut csv = match &options.out {
        Some(path) => {
            let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
            let mut w = ::csv::Writer::from_writer(std::io::BufWriter::new(file));
            let header =
                ["time".to_string()].into_iter().chain(road_all.iter().map(|n| format!("road.{n}"))).chain(car_all.iter().cloned());
            w.write_record(header).map_err(|e| Error::io(path, e))?;
            Some((w, path.clone()))
        }
        None => None,
    };
    let mut traces = Traces { names: Vec::new(), columns: Vec::new(), stride: steps.div_ceil(4000).max(1), points: Vec::new() };
    for name in &options.outputs {
        let column = road_all.iter().position(|n| n == name).or_else(|| car_all.iter().position(|n| n == name).map(|k| road_all.len() + k));
        traces
            .columns
            .push(column.ok_or_else(|| Error::Invalid(format!("--outputs: {name:?} is neither a road nor a {} output", model.name)))?);
        traces.names.push(name.clone());
        traces.points.push(Vec::new());
    }
    let mut summary = Summary::new(model, &car_all, &parameters, h)?;
    let stop_requested = Arc::new(AtomicBool::new(false));
    let flag = stop_requested.clone();
    // A second handler cannot be installed (only when run twice in one process): then Ctrl-C
    // keeps its default meaning.
    let _ = ctrlc::set_handler(move || flag.store(true, Ordering::SeqCst));
    let progress = indicatif::ProgressBar::with_draw_target(Some(steps as u64), indicatif::ProgressDrawTarget::hidden());
    let started = Instant::now();
    let mut record = |k: usize, r: &[f64], y: &[f64], summary: &mut Summary, traces: &mut Traces| -> Result<()> {
        let t = k as f64 * h;
        summary.add(y, t >= options.settle);
        if let Some((w, path)) = &mut csv {
            let row = std::iter::once(t).chain(r.iter().copied()).chain(y.iter().copied()).map(|v| format!("{v:e}"));
            w.write_record(row).map_err(|e| Error::io(path.as_path(), e))?;
        }
        if k.is_multiple_of(traces.stride) {
            for (points, &c) in traces.points.iter_mut().zip(&traces.columns) {
                points.push((t, if c < r.len() { r[c] } else { y[c - r.len()] }));
            }
        }
        Ok(())
    };
    road.get_real(&road_all_vrs, &mut r)?;
    car.get_real(&car_vrs, &mut y[..ncar])?;
    command(&loops, &mut y)?;
    record(0, &r, &y, &mut summary, &mut traces)?;
    let mut done = 0;
    for k in 0..steps {
        if stop_requested.load(Ordering::SeqCst) {
            break;
        }
        let t = k as f64 * h;
        road.do_step(t, h)?;
        road.get_real(&road_vrs, &mut next)?;
        for ((d, a), b) in du.iter_mut().zip(&u).zip(&next) {
            *d = (b - a) / h;
        }
        car.set_real(&input_vrs, &u)?;
        car.set_input_slopes(&input_vrs, &du)?;
        // The controllers' forces from the outputs at the step's start, held over it: the
        // sampled loop a co-simulation makes, O(h) from the continuous one.
        for l in &loops {
            car.set_real(&[l.force], &y[l.column..=l.column])?;
            l.instance.do_step(t, h)?;
        }
        car.do_step(t, h)?;
        std::mem::swap(&mut u, &mut next);
        road.get_real(&road_all_vrs, &mut r)?;
        car.get_real(&car_vrs, &mut y[..ncar])?;
        command(&loops, &mut y)?;
        record(k + 1, &r, &y, &mut summary, &mut traces)?;
        done = k + 1;
        if k % 1024 == 0 {
            if progress.is_hidden() && started.elapsed() > Duration::from_secs(1) {
                progress.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            }
            progress.set_position(done as u64);
        }
    }
    progress.finish_and_clear();
    if let Some((mut w, path)) = csv {
        w.flush().map_err(|e| Error::io(&path, e))?;
    }
    for instance in instances() {
        instance.terminate()?;
    }
    Ok(Run { step: h, steps: done, stopped: done < steps, summary, traces })
}

/// `ridefmu simulate`: the run, its figure, and the summary as a table or JSON.
pub fn run(model: &Arc<Model>, options: &Options) -> Result<()> {
    let run = execute(model, options)?;
    let (h, done, stopped) = (run.step, run.steps, run.stopped);
    if let Some(path) = &options.plot {
        let title = format!("{} on {} at {:.1} km/h", model.name, options.road, options.speed * 3.6);
        super::report::write_atomically(path, |partial| Ok(plot::time_histories(partial, &title, &run.panels())?))?;
    }
    if options.json {
        let out = json!({
            "model": model.name,
            "road": options.road,
            "speed": options.speed,
            "step": h,
            "steps": done,
            "duration": done as f64 * h,
            "settle": options.settle,
            "controller": options.controller.map(|l| l.short_name()),
            "stopped": stopped,
            "summary": run.summary(),
        });
        println!("{}", serde_json::to_string_pretty(&out).expect("JSON"));
    } else {
        println!(
            "{} on {} at {:.2} m/s ({:.1} km/h): {:.3} s in {done} steps of {} s{}",
            model.name,
            options.road,
            options.speed,
            options.speed * 3.6,
            done as f64 * h,
            sci(h, 4),
            if stopped { ", stopped by Ctrl-C" } else { "" }
        );
        if let Some(law) = options.controller {
            println!("every corner closed by a SuspensionController running the {} law", law.name());
        }
        if options.settle > 0.0 {
            println!("statistics from t = {} s on", options.settle);
        }
        run.summary.print();
    }
    let _ = std::io::stdout().flush();
    Ok(())
}
