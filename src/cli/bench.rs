//! `ridefmu bench`: what a co-simulation step costs through the C ABI of the packaged FMUs,
//! beside the floor of the same recursion as a fixed-size kernel and the cost of bare calls;
//! what accuracy costs against RK4 and forward Euler; what retuning costs; and where an fmpy
//! run's time goes. Prints a table and writes JSON with the machine description. Nothing here
//! asserts a time.

use std::f64::consts::PI;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;
use std::time::Instant;

use crate::args;
use crate::loader::{Fmu, Functions, Instance};
use crate::master;
use crate::output::sci;
use crate::shipped;
use clap::Args;
use nalgebra::{DMatrix, DVector};
use ridefmu_core::analysis::harmonic::{Wheel, response};
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::engine::Discrete;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{InputKind, Model};
use ridefmu_core::models;
use ridefmu_core::simulator::Simulator;
use ridefmu_runtime::fmi2::{fmi2OK, fmi2Status, fmi2ValueReference};
use ridefmu_runtime::fmu::RESOURCE_FILE;
use serde_json::{Value, json};

mod nonlinear;
mod timing;

use timing::{Stats, interleaved, time_per_iteration};

#[derive(Args)]
pub struct BenchArgs {
    /// Folder with the packaged FMUs (default: ./fmu, else the FMUs shipped with ridefmu).
    #[arg(long)]
    fmu_dir: Option<PathBuf>,
    #[arg(long, default_value = "bench.json")]
    out: PathBuf,
    /// Python with fmpy, for the fmpy timings.
    #[arg(long, default_value = ".venv/bin/python")]
    python: PathBuf,
    /// Few, short repetitions: checks that the benchmark runs, measures nothing reliable.
    #[arg(long)]
    quick: bool,
    /// Runs of the cycle benchmark (medians and spreads are over these).
    #[arg(long, default_value_t = 21)]
    repetitions: usize,
    /// A model file whose FMU (packaged into --fmu-dir) is timed too; repeatable.
    #[arg(long = "model")]
    models: Vec<PathBuf>,
    /// Only the cycle benchmark (section 1).
    #[arg(long)]
    cycle_only: bool,
}

/// What section 1 measured, per model: the cycle rows, and what sections 3 and 4 need.
#[derive(Default)]
struct Cycles {
    rows: Vec<Value>,
    /// Model, retuning cost, plain cycle cost (ns).
    retunes: Vec<(Arc<Model>, Stats, f64)>,
    /// Model, fmpy wall time, plain cycle cost (ns), stop time (s).
    fmpy: Vec<(String, Result<f64>, f64, f64)>,
}

fn check(status: fmi2Status, what: &str) {
    assert_eq!(status, fmi2OK, "{what} failed during the benchmark");
}

/// A short cycle of road values, so inputs change every step.
fn road_table(inputs: usize) -> Vec<Vec<f64>> {
    (0..64).map(|k| (0..inputs).map(|i| 0.01 * ((k * 7 + i * 3) as f64 * 0.1).sin()).collect()).collect()
}

/// The communication step of the cycle benchmark.
const STEP: f64 = 0.001;

/// A Co-Simulation instance of a loaded FMU ready to step, with the value references of the
/// model's inputs and outputs in the model's order.
struct Stepping<'a> {
    instance: Instance<'a>,
    functions: &'a Functions,
    inputs: Vec<fmi2ValueReference>,
    outputs: Vec<fmi2ValueReference>,
    y: Vec<f64>,
    steps: usize,
}

/// One cycle of a recursion on input `u`, and the outputs it left.
trait Recursion {
    fn cycle(&mut self, u: &[f64]);
    fn outputs(&self) -> &[f64];
}

/// A timed work: one cycle of `r` per iteration, on the road table's values in turn.
fn timed<'a, R: Recursion>(r: &'a mut R, table: &'a [Vec<f64>]) -> impl FnMut(usize) + 'a {
    move |k| {
        r.cycle(&table[k % table.len()]);
        black_box(r.outputs());
    }
}

impl<'a> Stepping<'a> {
    fn new(fmu: &'a Fmu, model: &Model) -> Result<Stepping<'a>> {
        let instance = Instance::new(fmu, "bench")?;
        instance.setup(0.0, None)?;
        instance.enter_initialization_mode()?;
        instance.exit_initialization_mode()?;
        let inputs = model.inputs.iter().map(|i| fmu.value_reference(&i.name)).collect::<Result<_>>()?;
        let outputs: Vec<_> = model.outputs.iter().map(|o| fmu.value_reference(&o.name)).collect::<Result<_>>()?;
        let y = vec![0.0; outputs.len()];
        Ok(Stepping { instance, functions: fmu.functions(), inputs, outputs, y, steps: 0 })
    }
}

impl Recursion for Stepping<'_> {
    /// The master's cycle: set every input, step, get every output.
    #[inline(always)]
    fn cycle(&mut self, u: &[f64]) {
        let (f, c) = (self.functions, self.instance.component());
        // SAFETY: the arrays are as long as the counts passed with them, and `c` is live.
        unsafe {
            check((f.set_real)(c, self.inputs.as_ptr(), self.inputs.len(), u.as_ptr()), "fmi2SetReal");
            check((f.do_step)(c, self.steps as f64 * STEP, STEP, 1), "fmi2DoStep");
            check((f.get_real)(c, self.outputs.as_ptr(), self.outputs.len(), self.y.as_mut_ptr()), "fmi2GetReal");
        }
        self.steps += 1;
    }

    fn outputs(&self) -> &[f64] {
        &self.y
    }
}

/// The floor: the same recursion `x⁺ = Φ x + Γ u`, `y = C x + D u` with the FMU's matrices as
/// a fixed-size kernel, as a compiler sees it for a model known at compile time: `N` states,
/// `M` inputs, `K = N + M`, `[Φ | Γ]` in `R` panels of `T` rows and `[C | D]` in `Q` panels
/// of `O` rows, each panel column by column, zero-padded. One panel of all rows is a loop of
/// column multiply-adds; panels of four rows are independent four-wide multiply-adds. Each
/// sum starts from its first term (as the FMU's do) or, with `FROM_ZERO`, from zero: the same
/// values but for the sign of a zero, one addition more, and at some sizes compiled into
/// faster code. Which form is fastest depends on the size and the compiler's mood (by up to
/// 2.5× here), so all four run and the fastest counts.
struct Floor<
    const N: usize,
    const M: usize,
    const K: usize,
    const T: usize,
    const R: usize,
    const O: usize,
    const Q: usize,
    const FROM_ZERO: bool,
> {
    transition: [[[f64; T]; K]; R],
    output: [[[f64; O]; K]; Q],
    xu: [f64; K],
    /// The outputs, in panels.
    y: [[f64; O]; Q],
}

/// `m` in panels of `H` rows, zero-padded.
fn panels<const H: usize, const K: usize, const R: usize>(m: &DMatrix<f64>) -> [[[f64; H]; K]; R] {
    std::array::from_fn(|p| std::array::from_fn(|j| std::array::from_fn(|r| if H * p + r < m.nrows() { m[(H * p + r, j)] } else { 0.0 })))
}

/// `m v`, rows in panels, each row's sum from its first term or from zero.
#[inline(always)]
fn apply<const H: usize, const K: usize, const R: usize, const FROM_ZERO: bool>(m: &[[[f64; H]; K]; R], v: &[f64; K]) -> [[f64; H]; R] {
    std::array::from_fn(|p| {
        let mut columns = m[p].iter().zip(v);
        let mut sum = [0.0; H];
        if !FROM_ZERO && let Some((column, &vj)) = columns.next() {
            sum = column.map(|c| c * vj);
        }
        for (column, &vj) in columns {
            for r in 0..H {
                sum[r] += column[r] * vj;
            }
        }
        sum
    })
}

impl<const N: usize, const M: usize, const K: usize, const T: usize, const R: usize, const O: usize, const Q: usize, const FROM_ZERO: bool>
    Floor<N, M, K, T, R, O, Q, FROM_ZERO>
{
    fn new(transition: &DMatrix<f64>, output: &DMatrix<f64>) -> Self {
        Floor { transition: panels(transition), output: panels(output), xu: [0.0; K], y: [[0.0; O]; Q] }
    }
}

impl<const N: usize, const M: usize, const K: usize, const T: usize, const R: usize, const O: usize, const Q: usize, const FROM_ZERO: bool>
    Recursion for Floor<N, M, K, T, R, O, Q, FROM_ZERO>
{
    #[inline(always)]
    fn cycle(&mut self, u: &[f64]) {
        self.xu[N..].copy_from_slice(&u[..M]);
        let next = apply::<T, K, R, FROM_ZERO>(&self.transition, &self.xu);
        self.xu[..N].copy_from_slice(&next.as_flattened()[..N]);
        self.y = apply::<O, K, Q, FROM_ZERO>(&self.output, &self.xu);
    }

    /// The outputs in order (and the panels' zero padding after them).
    fn outputs(&self) -> &[f64] {
        self.y.as_flattened()
    }
}

/// `[A | B]`.
fn beside(a: &DMatrix<f64>, b: &DMatrix<f64>) -> DMatrix<f64> {
    DMatrix::from_fn(a.nrows(), a.ncols() + b.ncols(), |i, j| if j < a.ncols() { a[(i, j)] } else { b[(i, j - a.ncols())] })
}

/// Per-cycle times of the FMU, of its floor (the fastest form in each run) and of one bare
/// call into the library, measured in turn, and the largest difference between the FMU's and
/// the floor's outputs over the first steps relative to the largest output.
struct Cycle {
    fmu: Vec<f64>,
    floor: Vec<f64>,
    bare: Vec<f64>,
    deviation: f64,
}

/// Runs the FMU's cycle and its fixed-size floors (`P` outputs, `R`, `Q` as [`Floor`]'s for
/// panels of four) side by side.
fn cycle_against_floor<const N: usize, const M: usize, const K: usize, const P: usize, const R: usize, const Q: usize>(
    fmu: &Fmu,
    model: &Model,
    repetitions: usize,
    iterations: usize,
) -> Result<Cycle> {
    let ss = StateSpace::new(model, &model.defaults());
    let (phi, gamma) = Discrete::new(&ss.a, &ss.b, STEP).matrices();
    let (transition, output) = (beside(&phi, &gamma), beside(&ss.c, &ss.d));
    let mut columns = Floor::<N, M, K, N, 1, P, 1, false>::new(&transition, &output);
    let mut fours = Floor::<N, M, K, 4, R, 4, Q, false>::new(&transition, &output);
    let mut columns_from_zero = Floor::<N, M, K, N, 1, P, 1, true>::new(&transition, &output);
    let mut fours_from_zero = Floor::<N, M, K, 4, R, 4, Q, true>::new(&transition, &output);
    let table = road_table(M);
    // From rest on the same inputs: the floors must reproduce the FMU's outputs.
    let mut check_fmu = Stepping::new(fmu, model)?;
    let (mut deviation, mut largest) = (0.0f64, 0.0f64);
    for u in table.iter().cycle().take(1000) {
        check_fmu.cycle(u);
        let floors: [&mut dyn Recursion; 4] = [&mut columns, &mut fours, &mut columns_from_zero, &mut fours_from_zero];
        for floor in floors {
            floor.cycle(u);
            for (a, b) in check_fmu.outputs().iter().zip(floor.outputs()) {
                deviation = deviation.max((a - b).abs());
                largest = largest.max(a.abs());
            }
        }
    }
    let mut stepping = Stepping::new(fmu, model)?;
    let empty = fmu.functions().get_version;
    let runs = interleaved(
        repetitions,
        iterations,
        &mut [
            &mut timed(&mut stepping, &table),
            &mut timed(&mut columns, &table),
            &mut timed(&mut fours, &table),
            &mut timed(&mut columns_from_zero, &table),
            &mut timed(&mut fours_from_zero, &table),
            // SAFETY: fmi2GetVersion takes nothing and returns a static string.
            &mut |_| {
                black_box(unsafe { empty() });
            },
        ],
    );
    let [fmu, floors @ .., bare] = <[Vec<f64>; 6]>::try_from(runs).expect("six works");
    let floor = (0..repetitions).map(|r| floors.iter().map(|f| f[r]).fold(f64::INFINITY, f64::min)).collect();
    Ok(Cycle { fmu, floor, bare, deviation: deviation / largest })
}

/// [`cycle_against_floor`] at the model's sizes, for the sizes of the shipped and example
/// models (a floor must be compiled for its size); `None` for any other size.
fn cycle_and_floor(fmu: &Fmu, model: &Model, repetitions: usize, iterations: usize) -> Option<Result<Cycle>> {
    macro_rules! sizes {
        ($(($n:literal, $m:literal, $p:literal)),*) => {
            match (model.states.len(), model.inputs.len(), model.outputs.len()) {
                $(($n, $m, $p) => {
                    let run = cycle_against_floor::<$n, $m, { $n + $m }, $p, { ($n as usize).div_ceil(4) }, { ($p as usize).div_ceil(4) }>;
                    Some(run(fmu, model, repetitions, iterations))
                })*
                _ => None,
            }
        };
    }
    sizes!((2, 3, 5), (4, 3, 10), (4, 3, 11), (6, 3, 14), (8, 6, 26), (10, 9, 30), (14, 12, 49))
}

/// The cost of changing a tunable parameter before a step (a new Φ and Γ), per cycle.
fn retune_cost(fmu: &Fmu, model: &Model, repetitions: usize, iterations: usize) -> Result<Stats> {
    let instance = Instance::new(fmu, "retune")?;
    instance.setup(0.0, None)?;
    instance.enter_initialization_mode()?;
    instance.exit_initialization_mode()?;
    let damping = model.parameters.iter().find(|p| p.name.ends_with("suspension.damping")).ok_or_else(|| {
        Error::Invalid(format!("bench retunes a suspension's damping, and {} has no parameter named *suspension.damping", model.name))
    })?;
    let vr = [fmu.value_reference(&damping.name)?];
    let f = fmu.functions();
    let c = instance.component();
    let h = 0.001;
    let mut step = 0usize;
    Ok(time_per_iteration(repetitions, iterations, |k| unsafe {
        check((f.set_real)(c, vr.as_ptr(), 1, [1000.0 + (k % 2) as f64].as_ptr()), "fmi2SetReal");
        check((f.do_step)(c, step as f64 * h, h, 1), "fmi2DoStep");
        step += 1;
    }))
}

/// Harmonic road input `z = Y sin ω t` on every wheel, from rest.
struct Harmonic {
    model: Arc<Model>,
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    omega: f64,
    amplitude: f64,
}

impl Harmonic {
    fn input(&self, t: f64) -> DVector<f64> {
        let (z, v) = (self.amplitude * (self.omega * t).sin(), self.amplitude * self.omega * (self.omega * t).cos());
        DVector::from_iterator(
            self.b.ncols(),
            self.model.inputs.iter().map(|i| match i.kind {
                InputKind::RoadElevation(_) => z,
                InputKind::RoadVelocity(_) => v,
                InputKind::Force(_) => 0.0,
            }),
        )
    }

    /// The analytic state at `t`: the steady state plus the decaying free response that
    /// starts the system from rest, `x = x_ss(t) + e^{At} (0 - x_ss(0))`.
    fn exact(&self, ss: &StateSpace, t: f64) -> DVector<f64> {
        let n = self.a.nrows();
        let identity = StateSpace { c: DMatrix::identity(n, n), d: DMatrix::zeros(n, self.b.ncols()), ..ss.clone() };
        let g =
            response(&self.model, &identity, self.omega, &vec![Wheel { delay: 0.0, sign: 1.0 }; self.model.roads.len()]).expect("damped");
        let steady = |t: f64| {
            DVector::from_iterator(n, g.iter().map(|c| self.amplitude * (c * nalgebra::Complex::from_polar(1.0, self.omega * t)).im))
        };
        steady(t) - (&self.a * t).exp() * steady(0.0)
    }

    /// `ẋ` with the input as a co-simulation master passes it: its value at the step's start
    /// `t0` and its slope over the step (first-order hold), whatever the method.
    fn derivative(&self, x: &DVector<f64>, t0: f64, h: f64, s: f64) -> DVector<f64> {
        let (u0, u1) = (self.input(t0), self.input(t0 + h));
        let u = &u0 + (u1 - &u0) * (s / h);
        &self.a * x + &self.b * u
    }
}

/// Integrates to `end` with `steps` steps of a method; returns the final state.
fn integrate(method: &str, problem: &Harmonic, model: &Arc<Model>, end: f64, steps: usize) -> DVector<f64> {
    let h = end / steps as f64;
    let n = problem.a.nrows();
    let mut x = DVector::zeros(n);
    let mut sim = Simulator::new(model.clone());
    for k in 0..steps {
        let t = k as f64 * h;
        x = match method {
            "Euler" => &x + problem.derivative(&x, t, h, 0.0) * h,
            "RK4" => {
                let k1 = problem.derivative(&x, t, h, 0.0);
                let k2 = problem.derivative(&(&x + &k1 * (h / 2.0)), t, h, h / 2.0);
                let k3 = problem.derivative(&(&x + &k2 * (h / 2.0)), t, h, h / 2.0);
                let k4 = problem.derivative(&(&x + &k3 * h), t, h, h);
                &x + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
            }
            // The FMU's stepping with the input's slope over each step (first-order hold).
            _ => {
                let (u0, u1) = (problem.input(t), problem.input(t + h));
                for (i, (a, b)) in u0.iter().zip(u1.iter()).enumerate() {
                    sim.set_input(i, *a).expect("finite");
                    sim.set_input_slope(i, (b - a) / h).expect("finite");
                }
                sim.step(h).expect("a finite step");
                DVector::from_column_slice(sim.state())
            }
        };
    }
    x
}

/// Relative error at `end` and the steps needed for 1e-6 for each method, with wall time.
fn accuracy(model: &Arc<Model>, quick: bool) -> Vec<Value> {
    let ss = StateSpace::new(model, &model.defaults());
    let problem =
        Harmonic { model: model.clone(), a: ss.a.clone(), b: ss.b.clone(), omega: 2.0 * PI * (50.0 / 3.6) / 6.0, amplitude: 0.01 };
    let end = 2.0;
    let exact = problem.exact(&ss, end);
    let scale = exact.amax();
    let mut rows = Vec::new();
    for method in ["exact (first-order hold)", "RK4", "Euler"] {
        let mut errors = Vec::new();
        let mut reached = None;
        let mut steps = 25usize;
        let limit = if quick { 20_000 } else { 1 << 23 };
        while steps <= limit {
            let h = end / steps as f64;
            let x = integrate(method, &problem, model, end, steps);
            let error = (&x - &exact).amax() / scale;
            errors.push(json!({"steps": steps, "h": h, "relative_error": if error.is_finite() { error } else { f64::INFINITY }}));
            if reached.is_none() && error <= 1e-6 {
                let start = Instant::now();
                black_box(integrate(method, &problem, model, end, steps));
                reached = Some((steps, h, start.elapsed().as_secs_f64()));
                break;
            }
            steps *= 2;
        }
        rows.push(json!({
            "model": model.name,
            "method": method,
            "errors": errors,
            "to_1e-6": reached.map(|(steps, h, seconds)| json!({"steps": steps, "h": h, "seconds": seconds})),
        }));
    }
    rows
}

/// Wall time of `fmpy.simulate_fmu` for 100 s at 1 ms, measured by the venv's Python.
fn fmpy_run(python: &Path, fmu: &Path, stop: f64) -> Result<f64> {
    let script = format!(
        "import time, fmpy\nt = time.perf_counter()\nfmpy.simulate_fmu({:?}, stop_time={stop}, output_interval=0.001)\nprint(time.perf_counter() - t)",
        fmu.display().to_string()
    );
    let output = Command::new(python).args(["-c", &script]).output().map_err(|e| format!("{}: {e}", python.display()))?;
    if !output.status.success() {
        return Err(String::from_utf8_lossy(&output.stderr).lines().last().unwrap_or("").to_string().into());
    }
    String::from_utf8_lossy(&output.stdout).trim().parse().map_err(|_| "no time printed".into())
}

fn machine() -> Value {
    let cpuinfo = std::fs::read_to_string("/proc/cpuinfo").unwrap_or_default();
    let cpu = cpuinfo.lines().find_map(|l| l.strip_prefix("model name")).map(|l| l.trim_start_matches([' ', '\t', ':']).to_string());
    let rustc = Command::new("rustc").arg("--version").output().ok().map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    let kernel = std::fs::read_to_string("/proc/sys/kernel/osrelease").ok().map(|s| s.trim().to_string());
    json!({
        "cpu": cpu,
        "cores": std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1),
        "os": std::env::consts::OS,
        "arch": std::env::consts::ARCH,
        "kernel": kernel,
        "rustc": rustc,
        "ridefmu": env!("CARGO_PKG_VERSION"),
    })
}

impl BenchArgs {
    pub fn run(self) -> Result<()> {
        let this = BenchArgs { fmu_dir: Some(shipped::fmu_folder(self.fmu_dir.as_deref())?), ..self };
        this.run_resolved()
    }

    /// The folder of packaged FMUs, once [`BenchArgs::run`] has resolved it.
    fn fmus(&self) -> &Path {
        self.fmu_dir.as_deref().unwrap_or(Path::new("fmu"))
    }

    fn run_resolved(self) -> Result<()> {
        let (repetitions, iterations) = if self.quick { (3, 2_000) } else { (self.repetitions, 200_000) };
        let machine = machine();
        println!("machine: {} ({} cores)", machine["cpu"].as_str().unwrap_or("unknown CPU"), machine["cores"]);
        let cycles = self.cycles(repetitions, iterations)?;
        let files = self.models.iter().map(|f| Ok(args::model(None, Some(f))?.model.name.clone()));
        // The shipped models too: a model file's linear twin may be one (FullCar is FullCarNonlinear's).
        let shipped = models::FILES.iter().map(|(name, _)| Ok(name.to_string()));
        let names: Vec<String> = files.chain(shipped).collect::<Result<_>>()?;
        let nonlinear = nonlinear::section(self.fmus(), &names, repetitions, iterations)?;
        if self.cycle_only {
            return self.write(json!({"machine": machine, "repetitions": repetitions, "iterations": iterations, "cycles": cycles.rows, "nonlinear": nonlinear}));
        }
        let report = json!({
            "machine": machine,
            "repetitions": repetitions,
            "iterations": iterations,
            "cycles": cycles.rows,
            "accuracy": self.accuracy_section(),
            "retune": retune_section(&cycles.retunes),
            "fmpy": fmpy_section(&cycles.fmpy),
            "master": self.master_section(&cycles, repetitions, iterations / 20)?,
            "nonlinear": nonlinear,
        });
        self.write(report)
    }

    /// Section 1, and the retuning and fmpy measurements of each model for sections 3 and 4.
    fn cycles(&self, repetitions: usize, iterations: usize) -> Result<Cycles> {
        println!("\n1. Step cycle through the C ABI (fmi2SetReal all inputs, fmi2DoStep, fmi2GetReal all outputs) against the floor,");
        println!("   the same recursion as a fixed-size kernel with the FMU's matrices, plus 3 bare calls into the library; ns per cycle,");
        println!("   median [p10-p90] of {repetitions} runs of {iterations} cycles; ratio = cycle / (floor + 3 bare calls), per run");
        println!(
            "{:<16} {:>6} {:>7} {:>20} {:>20} {:>6} {:>9} {:>18} {:>9}",
            "model", "states", "outputs", "cycle", "floor", "bare", "floor+3", "ratio", "deviation"
        );
        let mut names: Vec<String> = models::FILES.iter().map(|(name, _)| name.to_string()).collect();
        for file in &self.models {
            names.push(args::model(None, Some(file))?.model.name.clone());
        }
        let mut cycles = Cycles::default();
        for name in names {
            let path = self.fmus().join(format!("{name}.fmu"));
            let fmu = Fmu::open(&path)?;
            // The model the FMU itself carries, so the floor has its matrices.
            let model = Arc::new(models::parse(RESOURCE_FILE, &fmu.resource(RESOURCE_FILE)?)?);
            let model = &model;
            if !model.is_linear() {
                println!("{name:<16} nonlinear: see section 6");
                continue;
            }
            let Some(cycle) = cycle_and_floor(&fmu, model, repetitions, iterations).transpose()? else {
                let (n, m, p) = (model.states.len(), model.inputs.len(), model.outputs.len());
                println!("{name:<16} no fixed-size floor for {n} states, {m} inputs, {p} outputs");
                continue;
            };
            let ratios: Vec<f64> = cycle.fmu.iter().zip(&cycle.floor).zip(&cycle.bare).map(|((c, f), b)| c / (f + 3.0 * b)).collect();
            let (fmu_ns, floor, bare, ratio) = (Stats::of(cycle.fmu), Stats::of(cycle.floor), Stats::of(cycle.bare), Stats::of(ratios));
            let outputs = model.outputs.len();
            println!(
                "{:<16} {:>6} {:>7} {:>6.1} [{:>5.1}-{:>5.1}] {:>6.1} [{:>5.1}-{:>5.1}] {:>6.1} {:>9.1} {:>5.2} [{:>4.2}-{:>4.2}] {:>9.1e}",
                model.name,
                model.states.len(),
                outputs,
                fmu_ns.median,
                fmu_ns.low,
                fmu_ns.high,
                floor.median,
                floor.low,
                floor.high,
                bare.median,
                floor.median + 3.0 * bare.median,
                ratio.median,
                ratio.low,
                ratio.high,
                cycle.deviation,
            );
            cycles.rows.push(json!({
                "model": model.name, "states": model.states.len(), "inputs": model.inputs.len(), "outputs": outputs,
                "cycle_ns": fmu_ns.json(), "floor_ns": floor.json(), "bare_call_ns": bare.json(), "ratio": ratio.json(),
                "floor_deviation": cycle.deviation,
            }));
            if self.cycle_only {
                continue;
            }
            let retune = retune_cost(&fmu, model, repetitions, iterations / 20)?;
            cycles.retunes.push((model.clone(), retune, fmu_ns.median));
            let stop = if self.quick { 1.0 } else { 100.0 };
            cycles.fmpy.push((model.name.clone(), fmpy_run(&self.python, &path, stop), fmu_ns.median, stop));
        }
        Ok(cycles)
    }

    /// Section 2: the price of accuracy.
    fn accuracy_section(&self) -> Vec<Value> {
        println!("\n2. Price of accuracy: harmonic road (L = 6 m, 50 km/h), state at t = 2 s against the analytic solution;");
        println!("   every method gets the input as a master passes it: values and slopes at the communication points");
        let mut rows = Vec::new();
        for name in ["QuarterCar2DOF", "HalfCar"] {
            let model = Arc::new(models::load(name).expect("a shipped model"));
            for row in accuracy(&model, self.quick) {
                let errors: Vec<String> = row["errors"]
                    .as_array()
                    .expect("errors")
                    .iter()
                    .map(|e| format!("{}:{}", e["steps"], sci(e["relative_error"].as_f64().unwrap_or(f64::NAN), 1)))
                    .collect();
                let reached = match &row["to_1e-6"] {
                    Value::Null => "not reached".to_string(),
                    r => format!(
                        "{} steps (h = {}), {} s",
                        r["steps"],
                        sci(r["h"].as_f64().unwrap_or(0.0), 2),
                        sci(r["seconds"].as_f64().unwrap_or(0.0), 2)
                    ),
                };
                println!("{:<16} {:<26} to 1e-6: {reached}", name, row["method"].as_str().unwrap_or(""));
                println!("{:<16} {:<26} steps:error {}", "", "", errors.join(" "));
                rows.push(row);
            }
        }
        rows
    }

    /// Section 5: a whole communication step of the co-simulation master (Road FMU, then the
    /// car FMU fed the road's values and slopes), beside the car's own cycle of section 1.
    fn master_section(&self, cycles: &Cycles, repetitions: usize, iterations: usize) -> Result<Vec<Value>> {
        println!(
            "\n5. Co-simulation master step (Road FMU step, car FMU inputs, step and outputs) on a harmonic road, h = 1 ms, ns per step"
        );
        let mut rows = Vec::new();
        for (model, _, car_cycle) in &cycles.retunes {
            let name = &model.name;
            let h = 1e-3;
            let duration = ((repetitions + 1) * iterations + 1) as f64 * h;
            let mut options = master::Options::new("harmonic".into(), 50.0 / 3.6, duration, self.fmus().to_path_buf());
            options.step = Some(h);
            let fmus = master::Fmus::open(model, &options)?;
            let mut run = master::Master::new(model, &fmus, &options)?;
            let mut failure = None;
            let step = time_per_iteration(repetitions, iterations, |_| {
                if failure.is_none() {
                    failure = run.step().err();
                }
            });
            if let Some(e) = failure {
                return Err(e);
            }
            println!(
                "{:<16} {:>8.1} [{:.1}-{:.1}]  (the car's cycle: {:.1}, {:.2} times)",
                name,
                step.median,
                step.low,
                step.high,
                car_cycle,
                step.median / car_cycle
            );
            rows.push(json!({"model": name, "step_ns": step.json(), "car_cycle_ns": car_cycle}));
        }
        Ok(rows)
    }

    fn write(&self, report: Value) -> Result<()> {
        std::fs::write(&self.out, serde_json::to_string_pretty(&report).expect("JSON")).map_err(|e| Error::io(&self.out, e))?;
        println!("\n{}", self.out.display());
        Ok(())
    }
}

/// Section 3: what retuning costs.
fn retune_section(retunes: &[(Arc<Model>, Stats, f64)]) -> Vec<Value> {
    println!("\n3. Retuning: fmi2SetReal of a damping plus fmi2DoStep (new Φ, Γ, S by the matrix exponential), ns per cycle");
    let mut rows = Vec::new();
    for (model, retune, cycle) in retunes {
        let name = &model.name;
        println!(
            "{:<16} {:>10.0} [{:.0}-{:.0}]  ({:.0} times a plain cycle)",
            name,
            retune.median,
            retune.low,
            retune.high,
            retune.median / cycle
        );
        rows.push(json!({"model": name, "retune_ns": retune.json()}));
    }
    rows
}

/// Section 4: where an fmpy run's time goes.
fn fmpy_section(fmpy: &[(String, Result<f64>, f64, f64)]) -> Vec<Value> {
    println!(
        "\n4. fmpy.simulate_fmu, {} s at h = 1 ms: wall time and the share spent inside the FMU (cycle cost × steps)",
        fmpy.first().map_or(0.0, |f| f.3)
    );
    let mut rows = Vec::new();
    for (name, wall, cycle, stop) in fmpy {
        let inside = cycle * 1e-9 * stop / 0.001;
        match wall {
            Ok(wall) => {
                println!("{:<16} {:>8.3} s wall, {:>8.4} s in the FMU ({:.2} %)", name, wall, inside, 100.0 * inside / wall);
                rows.push(json!({"model": name, "stop_time": stop, "wall_s": wall, "inside_fmu_s": inside, "share": inside / wall}));
            }
            Err(e) => {
                println!("{name:<16} skipped: {e}");
                rows.push(json!({"model": name, "skipped": e.to_string()}));
            }
        }
    }
    rows
}
