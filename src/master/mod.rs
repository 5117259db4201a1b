//! The native co-simulation master: a car on a road, run through the packaged road and car FMUs'
//! C API, with one SuspensionController per corner if asked. The road depends on nothing the
//! car does, so each communication step first advances the road, then passes the car the
//! road's elevations and velocities at the step's start with the slopes to their values at its
//! end: the car's first-order hold then follows a road that is linear over the step exactly (a
//! random road, stepped from sample to sample, is), and any road to second order in the step.
//!
//! [`run`] does a whole run as `simulate`, `compare` and `report` need it; [`Fmus`],
//! [`Master`] and [`Recorder`] are its parts for a caller that steps a run itself.

mod settings;
mod summary;

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use ridefmu_core::control::{self, Law};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use serde_json::Value;

use crate::args;
use crate::loader::{Fmu, Instance};
use crate::ssp::{controller_name, wheelbase, wiring};
pub use settings::RoadRecord;
use settings::{Setting, Target, assign, parse_set, road_settings};
pub use summary::Summary;

/// The outputs a run's [`Traces`] keep when none are named: a road's, the body's.
pub const DEFAULT_TRACES: [&str; 3] = ["front.left.z", "body.z", "body.a"];

/// What to run.
pub struct Options {
    /// `iso8608:CLASS`, `harmonic`, `bump`, `flat` or `file:PATH`.
    pub road: String,
    /// Vehicle speed, m/s.
    pub speed: f64,
    /// Simulated time, s.
    pub duration: f64,
    /// Communication step, s; by default one road sample on a random road, else 1 ms.
    pub step: Option<f64>,
    /// The summary leaves out the samples before this time, s.
    pub settle: f64,
    /// `NAME=VALUE` for the car, the road or (as `controller.NAME`) the controllers.
    pub sets: Vec<String>,
    /// The outputs, road or car, whose time histories [`Traces`] keeps (by default those of
    /// [`DEFAULT_TRACES`] the car has), and, when given, the only ones the CSV has.
    pub outputs: Option<Vec<String>>,
    /// The CSV has a row every this many steps (1: every step).
    pub every: usize,
    /// Folder with the packaged FMUs.
    pub fmu_dir: PathBuf,
    /// The car's FMU when it is not `fmu_dir`'s (a model file packaged for the run).
    pub car_fmu: Option<PathBuf>,
    /// One SuspensionController per corner running this law, if any.
    pub controller: Option<Law>,
    /// Write every road and car output at every step to this CSV file.
    pub csv: Option<PathBuf>,
}

impl Options {
    /// A run of `duration` s on `road` at `speed` with the FMUs of `fmu_dir`, nothing else set.
    pub fn new(road: String, speed: f64, duration: f64, fmu_dir: PathBuf) -> Options {
        Options {
            road,
            speed,
            duration,
            step: None,
            settle: 0.0,
            sets: Vec::new(),
            outputs: None,
            every: 1,
            fmu_dir,
            car_fmu: None,
            controller: None,
            csv: None,
        }
    }
}

/// `path` if it is a file; else an error that says how to build the FMUs.
pub fn existing_fmu(path: PathBuf) -> Result<PathBuf> {
    if path.is_file() {
        Ok(path)
    } else {
        Err(Error::Invalid(format!("{} is missing: build the FMUs with `cargo run --release`", path.display())))
    }
}

/// The packaged FMU of the unit `name` in `fmu_dir`.
pub fn fmu_path(fmu_dir: &Path, name: &str) -> Result<PathBuf> {
    existing_fmu(fmu_dir.join(format!("{name}.fmu")))
}

/// The FMUs a run drives, loaded.
pub struct Fmus {
    road: Fmu,
    car: Fmu,
    controller: Option<Fmu>,
}

impl Fmus {
    pub fn open(model: &Model, options: &Options) -> Result<Fmus> {
        let road = shipped(&options.fmu_dir, "Road")?;
        let car = match &options.car_fmu {
            Some(path) => Fmu::open(path)?,
            None => shipped(&options.fmu_dir, &model.name)?,
        };
        let controller = options.controller.map(|_| shipped(&options.fmu_dir, "SuspensionController")).transpose()?;
        Ok(Fmus { road, car, controller })
    }
}

/// The shipped unit `name`'s FMU in `fmu_dir`, refused where it is another unit of that name
/// (a stale build, or a model file's car packaged under a shipped name): its numbers would
/// be that unit's.
fn shipped(fmu_dir: &Path, name: &str) -> Result<Fmu> {
    let path = fmu_path(fmu_dir, name)?;
    let fmu = Fmu::open(&path)?;
    match ridefmu_runtime::fmu::Definition::find(name) {
        Some(definition) if definition.table.guid != fmu.guid => Err(Error::Invalid(format!(
            "{} is not this ridefmu's {name} (its guid {} is not {}): package the FMUs again (`cargo run --release`, or `ridefmu package {name}`), or point --fmu-dir at this version's",
            path.display(),
            fmu.guid,
            definition.table.guid
        ))),
        _ => Ok(fmu),
    }
}

/// Everything set before initialization, the car's parameters, and the step.
struct Plan {
    settings: Vec<(Target, String, Setting)>,
    parameters: Vec<f64>,
    h: f64,
    steps: usize,
    /// The measured road's file, the last one set.
    file: Option<String>,
    /// What the run does but doubts (a road file that looks like millimetres).
    warnings: Vec<String>,
}

impl Plan {
    fn new(model: &Arc<Model>, fmus: &Fmus, options: &Options) -> Result<Plan> {
        let mut settings: Vec<(Target, String, Setting)> =
            road_settings(&options.road)?.into_iter().map(|(n, v)| (Target::Road, n, v)).collect();
        settings.push((Target::Road, "vehicle.speed".into(), Setting::Real(options.speed)));
        if let Some(law) = options.controller {
            settings.push((Target::Controller, "law".into(), Setting::Integer(law as i32)));
        }
        let sets =
            options.sets.iter().map(|s| parse_set(&fmus.road, &fmus.car, fmus.controller.as_ref(), s)).collect::<Result<Vec<_>>>()?;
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
        if let Some(width) = model.track_width(&parameters) {
            settings.push((Target::Road, "track".into(), Setting::Real(width)));
        }
        settings.extend(sets);
        // The road's setting of `name` that takes effect: the last one given.
        let road = |name: &str| settings.iter().rev().find(|(target, n, _)| *target == Target::Road && n == name).map(|(_, _, v)| v);
        let spacing = match road("iso8608.spacing") {
            Some(Setting::Real(x)) => Some(*x),
            _ => None,
        };
        let random = settings.iter().any(|(_, n, v)| n == "profile" && matches!(v, Setting::Integer(2)));
        // On a random road the default step crosses one road sample, so that the road is linear
        // over every step and the coupled step exact.
        let h = match options.step {
            Some(h) => args::positive("--step", h)?,
            None if random && options.speed > 0.0 => spacing.unwrap_or(0.01) / options.speed,
            None => 0.001,
        };
        let duration = args::positive("--duration", options.duration)?;
        if h > duration {
            return Err(Error::Invalid(format!(
                "--step {h} s is longer than --duration {duration} s: give a step of at most the run's length"
            )));
        }
        if options.settle.is_nan() || options.settle < 0.0 {
            return Err(Error::Invalid(format!("--settle {} s: give the seconds to leave out of the summary, 0 or more", options.settle)));
        }
        if options.settle >= duration {
            return Err(Error::Invalid(format!(
                "--settle {} s leaves nothing of the {duration} s run to summarize: give a --settle less than --duration",
                options.settle
            )));
        }
        let steps = (duration / h).round().max(1.0) as usize;
        let start = match road("start.distance") {
            Some(Setting::Real(x)) => *x,
            _ => 0.0,
        };
        let file = match road("file") {
            Some(Setting::Text(path)) => Some(path.clone()),
            _ => None,
        };
        let warnings = match &file {
            Some(path) if !random => settings::measured_road(path, start, options.speed, steps as f64 * h)?,
            _ => None,
        };
        Ok(Plan { settings, parameters, h, steps, file, warnings: warnings.into_iter().collect() })
    }
}

/// One corner's controller in the loop: the car outputs it measures (indices in the row), its
/// input and output value references, the car's force input, and the row column of its force
/// (its damping follows).
struct Loop {
    measured: Vec<usize>,
    inputs: Vec<u32>,
    outputs: Vec<u32>,
    force: u32,
    column: usize,
}

/// The road's outputs to the car's inputs, wheel by wheel, and every output read after a step.
struct Wiring {
    road: Vec<u32>,
    car_inputs: Vec<u32>,
    road_outputs: Vec<u32>,
    car_outputs: Vec<u32>,
    road_names: Vec<String>,
    /// The car's outputs, then each controller's force and damping.
    car_names: Vec<String>,
    loops: Vec<Loop>,
}

impl Wiring {
    fn new(model: &Model, fmus: &Fmus, corners: &[control::Corner]) -> Result<Wiring> {
        let pairs = wiring(model)?;
        let vrs = |fmu: &Fmu, names: &[String]| names.iter().map(|n| fmu.value_reference(n)).collect::<Result<Vec<_>>>();
        let road_names: Vec<String> = pairs.iter().flat_map(|(w, _)| [format!("{w}.z"), format!("{w}.v")]).collect();
        let input_names: Vec<String> = pairs.iter().flat_map(|(_, r)| [format!("{r}.z"), format!("{r}.v")]).collect();
        let road_all = fmus.road.names_with_causality("output");
        let car_outputs = fmus.car.names_with_causality("output");
        let (road, car_inputs, road_outputs, car_vrs) =
            (vrs(&fmus.road, &road_names)?, vrs(&fmus.car, &input_names)?, vrs(&fmus.road, &road_all)?, vrs(&fmus.car, &car_outputs)?);
        // The controllers' force and damping follow the car's outputs in the rows.
        let mut car_all = car_outputs.clone();
        let mut loops = Vec::new();
        if let Some(fmu) = &fmus.controller {
            for corner in corners {
                let measured: Vec<usize> =
                    corner.measured.iter().map(|(_, o)| car_outputs.iter().position(|n| n == o).expect("a car output")).collect();
                let inputs = vrs(fmu, &corner.measured.iter().map(|(i, _)| i.to_string()).collect::<Vec<_>>())?;
                let force = fmus.car.value_reference(&format!("{}suspension.force", corner.prefix))?;
                loops.push(Loop {
                    measured,
                    inputs,
                    outputs: vrs(fmu, &["force".to_string(), "damping".to_string()])?,
                    force,
                    column: car_all.len(),
                });
                car_all.extend(["force", "damping"].map(|o| format!("{}.{o}", controller_name(&corner.prefix))));
            }
        }
        Ok(Wiring { road, car_inputs, road_outputs, car_outputs: car_vrs, road_names: road_all, car_names: car_all, loops })
    }
}

/// A run set up and initialized, stepped one communication step at a time.
pub struct Master<'a> {
    road: Instance<'a>,
    car: Instance<'a>,
    controllers: Vec<Instance<'a>>,
    wiring: Wiring,
    plan: Plan,
    road_record: RoadRecord,
    /// The road's values at the step's start, at its end, and their slopes.
    u: Vec<f64>,
    next: Vec<f64>,
    du: Vec<f64>,
    /// The last values of every road output and of every car and controller output.
    r: Vec<f64>,
    y: Vec<f64>,
    done: usize,
}

impl<'a> Master<'a> {
    /// Instantiates and initializes every FMU as `options` say and reads the outputs at the start.
    pub fn new(model: &Arc<Model>, fmus: &'a Fmus, options: &Options) -> Result<Master<'a>> {
        let plan = Plan::new(model, fmus, options)?;
        let stop = plan.steps as f64 * plan.h;
        let road = Instance::new(&fmus.road, "road")?;
        let car = Instance::new(&fmus.car, "car")?;
        let corners = if fmus.controller.is_some() { control::corners(model)? } else { Vec::new() };
        let controllers = match &fmus.controller {
            Some(fmu) => corners.iter().map(|c| Instance::new(fmu, &controller_name(&c.prefix))).collect::<Result<Vec<_>>>()?,
            None => Vec::new(),
        };
        let instances = || [&road, &car].into_iter().chain(&controllers);
        for instance in instances() {
            instance.setup(0.0, Some(stop))?;
        }
        for (target, name, value) in &plan.settings {
            match target {
                Target::Road => assign(&fmus.road, &road, name, value)?,
                Target::Car => assign(&fmus.car, &car, name, value)?,
                Target::Controller => {
                    for c in &controllers {
                        assign(fmus.controller.as_ref().expect("controllers"), c, name, value)?;
                    }
                }
            }
        }
        for instance in instances() {
            instance.enter_initialization_mode()?;
        }
        road.exit_initialization_mode()?;
        let road_record = RoadRecord::read(&fmus.road, &road, plan.file.clone())?;
        for c in &controllers {
            c.exit_initialization_mode()?;
        }
        let wiring = Wiring::new(model, fmus, &corners)?;
        let n = wiring.road.len();
        let (mut u, next, du) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let (r, y) = (vec![0.0; wiring.road_names.len()], vec![0.0; wiring.car_names.len()]);
        road.get_real(&wiring.road, &mut u)?;
        car.set_real(&wiring.car_inputs, &u)?;
        car.exit_initialization_mode()?;
        let mut master = Master { road, car, controllers, wiring, plan, road_record, u, next, du, r, y, done: 0 };
        master.read()?;
        Ok(master)
    }

    /// The communication step, s.
    pub fn step_size(&self) -> f64 {
        self.plan.h
    }

    /// The steps the run's duration takes.
    pub fn planned_steps(&self) -> usize {
        self.plan.steps
    }

    /// The steps taken so far.
    pub fn steps_done(&self) -> usize {
        self.done
    }

    /// The car's physical parameters with the run's settings applied.
    pub fn parameters(&self) -> &[f64] {
        &self.plan.parameters
    }

    /// The road's output names, in the order of [`Master::road_values`].
    pub fn road_names(&self) -> &[String] {
        &self.wiring.road_names
    }

    /// The car's output names then each controller's force and damping, in the order of
    /// [`Master::car_values`].
    pub fn car_names(&self) -> &[String] {
        &self.wiring.car_names
    }

    /// The road as the Road unit has it after initialization.
    pub fn road_record(&self) -> &RoadRecord {
        &self.road_record
    }

    pub fn road_values(&self) -> &[f64] {
        &self.r
    }

    pub fn car_values(&self) -> &[f64] {
        &self.y
    }

    /// One communication step, then every output read.
    pub fn step(&mut self) -> Result<()> {
        let h = self.plan.h;
        let t = self.done as f64 * h;
        let w = &self.wiring;
        self.road.do_step(t, h)?;
        self.road.get_real(&w.road, &mut self.next)?;
        for ((d, a), b) in self.du.iter_mut().zip(&self.u).zip(&self.next) {
            *d = (b - a) / h;
        }
        self.car.set_real(&w.car_inputs, &self.u)?;
        self.car.set_input_slopes(&w.car_inputs, &self.du)?;
        // The controllers' forces from the outputs at the step's start, held over it: the
        // sampled loop a co-simulation makes, O(h) from the continuous one.
        for (l, instance) in w.loops.iter().zip(&self.controllers) {
            self.car.set_real(&[l.force], &self.y[l.column..=l.column])?;
            instance.do_step(t, h)?;
        }
        self.car.do_step(t, h)?;
        std::mem::swap(&mut self.u, &mut self.next);
        self.read()?;
        self.done += 1;
        Ok(())
    }

    /// Every road and car output, then each controller's force and damping from the car's.
    fn read(&mut self) -> Result<()> {
        let w = &self.wiring;
        self.road.get_real(&w.road_outputs, &mut self.r)?;
        self.car.get_real(&w.car_outputs, &mut self.y[..w.car_outputs.len()])?;
        for (l, instance) in w.loops.iter().zip(&self.controllers) {
            let measured: Vec<f64> = l.measured.iter().map(|&k| self.y[k]).collect();
            instance.set_real(&l.inputs, &measured)?;
            instance.get_real(&l.outputs, &mut self.y[l.column..l.column + 2])?;
        }
        Ok(())
    }

    /// Terminates every FMU.
    pub fn terminate(self) -> Result<()> {
        for instance in [&self.road, &self.car].into_iter().chain(&self.controllers) {
            instance.terminate()?;
        }
        Ok(())
    }
}

/// Every `stride`-th sample of the outputs to draw.
pub struct Traces {
    pub names: Vec<String>,
    columns: Vec<usize>,
    stride: usize,
    pub points: Vec<Vec<(f64, f64)>>,
}

/// What a run keeps of its steps: the CSV rows, the drawn outputs and the summary.
pub struct Recorder {
    csv: Option<(::csv::Writer<std::io::BufWriter<std::fs::File>>, PathBuf)>,
    /// The CSV's columns after time, in the row of road then car values; every how many steps.
    csv_columns: Vec<usize>,
    every: usize,
    traces: Traces,
    summary: Summary,
    h: f64,
    settle: f64,
}

impl Recorder {
    pub fn new(model: &Model, master: &Master, options: &Options) -> Result<Recorder> {
        let (road_all, car_all) = (master.road_names(), master.car_names());
        // A column of the row of road then car values, by either's output name.
        let column_of = |name: &str| {
            road_all.iter().position(|n| n == name).or_else(|| car_all.iter().position(|n| n == name).map(|k| road_all.len() + k))
        };
        let named = |names: &[String]| {
            names
                .iter()
                .map(|name| {
                    column_of(name)
                        .ok_or_else(|| Error::Invalid(format!("--outputs: {name:?} is neither a road nor a {} output", model.name)))
                })
                .collect::<Result<Vec<usize>>>()
        };
        let csv_columns = match &options.outputs {
            Some(names) => named(names)?,
            None => (0..road_all.len() + car_all.len()).collect(),
        };
        let csv = match &options.csv {
            Some(path) => {
                let file = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
                let mut w = ::csv::Writer::from_writer(std::io::BufWriter::new(file));
                let name =
                    |c: usize| if c < road_all.len() { format!("road.{}", road_all[c]) } else { car_all[c - road_all.len()].clone() };
                let header = ["time".to_string()].into_iter().chain(csv_columns.iter().map(|&c| name(c)));
                w.write_record(header).map_err(|e| Error::io(path, e))?;
                Some((w, path.clone()))
            }
            None => None,
        };
        let traced: Vec<String> = match &options.outputs {
            Some(names) => names.clone(),
            None => DEFAULT_TRACES.iter().filter(|n| column_of(n).is_some()).map(|n| n.to_string()).collect(),
        };
        let stride = master.planned_steps().div_ceil(4000).max(1);
        let columns = named(&traced)?;
        let points = vec![Vec::new(); traced.len()];
        let traces = Traces { names: traced, columns, stride, points };
        let summary = Summary::new(model, car_all, master.parameters(), master.step_size())?;
        if options.every == 0 {
            return Err(Error::Invalid("--every 0 writes no row: give 1 (every step) or more".into()));
        }
        Ok(Recorder { csv, csv_columns, every: options.every, traces, summary, h: master.step_size(), settle: options.settle })
    }

    /// The outputs after `k` steps.
    pub fn record(&mut self, k: usize, r: &[f64], y: &[f64]) -> Result<()> {
        let t = k as f64 * self.h;
        self.summary.add(y, t, t >= self.settle)?;
        if let Some((w, path)) = &mut self.csv
            && k.is_multiple_of(self.every)
        {
            let value = |c: usize| if c < r.len() { r[c] } else { y[c - r.len()] };
            let row = std::iter::once(t).chain(self.csv_columns.iter().map(|&c| value(c))).map(|v| format!("{v:e}"));
            w.write_record(row).map_err(|e| Error::io(path.as_path(), e))?;
        }
        let traces = &mut self.traces;
        if k.is_multiple_of(traces.stride) {
            for (points, &c) in traces.points.iter_mut().zip(&traces.columns) {
                points.push((t, if c < r.len() { r[c] } else { y[c - r.len()] }));
            }
        }
        Ok(())
    }

    /// Flushes the CSV; the summary and the traces.
    pub fn finish(self) -> Result<(Summary, Traces)> {
        if let Some((mut w, path)) = self.csv {
            w.flush().map_err(|e| Error::io(&path, e))?;
        }
        self.summary.check_finite()?;
        Ok((self.summary, self.traces))
    }
}

/// A finished (or stopped) run.
pub struct Run {
    pub step: f64,
    pub steps: usize,
    pub stopped: bool,
    /// What the run did but doubts, for the user to read.
    pub warnings: Vec<String>,
    pub road: RoadRecord,
    pub summary: Summary,
    pub traces: Traces,
}

impl Run {
    /// The ride summary as JSON: `{"body.a": {"rms", "rms_wk", "peak", "vdv"}, ...}`.
    pub fn summary_json(&self) -> Value {
        self.summary.to_json()
    }
}

/// Set by Ctrl-C once a [`run`] has installed the handler.
static STOP_REQUESTED: AtomicBool = AtomicBool::new(false);
/// Whether a [`run`] installs the Ctrl-C handler (see [`stop_on_ctrl_c`]).
static STOPPABLE: AtomicBool = AtomicBool::new(false);

/// Makes Ctrl-C stop a [`run`] after its current step, with what it has so far written and
/// summarized, instead of ending the process: for the command line. The handler is installed
/// by the first run, so that Ctrl-C ends every other command as usual; a host that handles
/// Ctrl-C itself (the Python interpreter) keeps its own.
pub fn stop_on_ctrl_c() {
    STOPPABLE.store(true, Ordering::SeqCst);
}

/// Runs the car on the road as `options` say, writing the CSV if asked. Ctrl-C stops it after
/// the current step with everything so far written and summarized; a progress bar shows on
/// stderr once it has taken a second.
pub fn run(model: &Arc<Model>, options: &Options) -> Result<Run> {
    let fmus = Fmus::open(model, options)?;
    let mut master = Master::new(model, &fmus, options)?;
    let mut recorder = Recorder::new(model, &master, options)?;
    let steps = master.planned_steps();
    STOP_REQUESTED.store(false, Ordering::SeqCst);
    if STOPPABLE.swap(false, Ordering::SeqCst) {
        let _ = ctrlc::set_handler(|| STOP_REQUESTED.store(true, Ordering::SeqCst));
    }
    let progress = indicatif::ProgressBar::with_draw_target(Some(steps as u64), indicatif::ProgressDrawTarget::hidden());
    let started = Instant::now();
    recorder.record(0, master.road_values(), master.car_values())?;
    for k in 0..steps {
        if STOP_REQUESTED.load(Ordering::SeqCst) {
            break;
        }
        master.step()?;
        recorder.record(k + 1, master.road_values(), master.car_values())?;
        if k % 1024 == 0 {
            if progress.is_hidden() && started.elapsed() > Duration::from_secs(1) {
                progress.set_draw_target(indicatif::ProgressDrawTarget::stderr());
            }
            progress.set_position(master.steps_done() as u64);
        }
    }
    progress.finish_and_clear();
    let (summary, traces) = recorder.finish()?;
    let (step, done, warnings, road) = (master.step_size(), master.steps_done(), master.plan.warnings.clone(), master.road_record.clone());
    master.terminate()?;
    Ok(Run { step, steps: done, stopped: done < steps, warnings, road, summary, traces })
}
