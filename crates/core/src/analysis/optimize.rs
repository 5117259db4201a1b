//! The best design within bounds: one ride criterion minimized subject to upper limits on
//! others, over ranges of parameters. A Latin hypercube over the box finds where to start (the
//! design best by the limits, then by the criterion), and COBYLA (Powell's constrained
//! optimization by linear approximation, from the `cobyla` crate) goes from there, in the box
//! scaled to the unit cube, each limit as `1 - value / limit ≥ 0`.

use cobyla::{RhoBeg, StopTols};

use super::ride::{Metric, Rms};
use super::sweep::{self, OBJECTIVES, Outcome, Road, Sampling, Setting, Vary};
use crate::error::{Error, Result};
use crate::model::Model;

/// What a criterion reads of a design's metrics.
#[derive(Clone, Debug, PartialEq)]
pub enum Criterion {
    /// One of [`sweep::objectives`]: comfort, road holding, travel.
    Objective(usize),
    /// A metric's RMS, Wk-weighted RMS or lift-off probability, by its sweep column's name.
    Column(String),
}

impl Criterion {
    /// The criterion a name gives, where `metrics` (a design's) have it.
    pub fn named(name: &str, metrics: &[Metric]) -> Result<Criterion> {
        let criterion = match OBJECTIVES.iter().position(|o| *o == name) {
            Some(k) => Criterion::Objective(k),
            None => Criterion::Column(name.to_string()),
        };
        if criterion.of(metrics).is_some() {
            return Ok(criterion);
        }
        let columns: Vec<String> = metrics.iter().flat_map(columns_of).collect();
        if matches!(criterion, Criterion::Objective(_)) {
            // Road holding without a tire, travel without a suspension.
            return Err(Error::Invalid(format!("{name}: the model has no output it reads (criteria: {})", columns.join(", "))));
        }
        Err(Error::Invalid(format!("{name:?} is not a criterion: comfort, holding, travel, or one of {}", columns.join(", "))))
    }

    /// Its value for a design (∞ where unbounded), `None` where the metrics lack it.
    pub fn of(&self, metrics: &[Metric]) -> Option<f64> {
        let value = |r: Rms| r.value().unwrap_or(f64::INFINITY);
        match self {
            Criterion::Objective(k) => Some(sweep::objectives(metrics)[*k]).filter(|v| !v.is_nan()),
            Criterion::Column(name) => metrics.iter().find_map(|m| {
                let rest = name.strip_prefix(m.name.as_str())?;
                match rest {
                    ".rms" => Some(value(m.rms)),
                    ".rms_wk" => m.rms_wk.map(value),
                    ".liftoff_probability" => m.liftoff_probability,
                    _ => None,
                }
            }),
        }
    }
}

/// A metric's columns, as a sweep names them.
fn columns_of(m: &Metric) -> Vec<String> {
    let mut out = vec![format!("{}.rms", m.name)];
    if m.rms_wk.is_some() {
        out.push(format!("{}.rms_wk", m.name));
    }
    if m.liftoff_probability.is_some() {
        out.push(format!("{}.liftoff_probability", m.name));
    }
    out
}

/// An optimization: minimize `objective` subject to each limit's criterion at most its value,
/// over `ranges` of the columns `settings` set.
pub struct Problem<'a> {
    pub model: &'a Model,
    pub base: &'a [f64],
    pub settings: Vec<Setting>,
    pub ranges: Vec<Vary>,
    pub road: Road,
    pub objective: Criterion,
    pub limits: Vec<(Criterion, f64)>,
    pub most_evaluations: usize,
}

/// What the optimization found.
#[derive(Clone, Debug)]
pub struct Optimum {
    /// The columns' values.
    pub design: Vec<f64>,
    pub metrics: Vec<Metric>,
    pub objective: f64,
    /// Each limit's criterion at the optimum.
    pub limited: Vec<f64>,
    /// Whether every limit holds (to within `TOLERANCE` of it).
    pub feasible: bool,
    /// Designs evaluated: the start's sample and COBYLA's.
    pub evaluations: usize,
    /// Why COBYLA stopped.
    pub status: String,
}

/// A limit holds to within this share of itself: COBYLA ends on an active limit to within its
/// last trust region, which this bounds.
pub const TOLERANCE: f64 = 1e-6;
/// The trust region's last radius in the unit cube: the design to about 1e-9 of each range.
const LAST_RADIUS: f64 = 1e-9;
/// A design that cannot be evaluated (a singular system) or whose criterion is unbounded:
/// COBYLA's linear models need numbers.
const PENALTY: f64 = 1e30;

impl Problem<'_> {
    /// The design at `u` in the unit cube.
    fn design(&self, u: &[f64]) -> Vec<f64> {
        self.ranges.iter().zip(u).map(|(r, &u)| r.low + (r.high - r.low) * u.clamp(0.0, 1.0)).collect()
    }

    fn evaluate(&self, designs: &[Vec<f64>]) -> Vec<Outcome> {
        sweep::run(self.model, self.base, &self.settings, designs, self.road, &|_| {})
    }

    fn evaluate_one(&self, design: &[f64]) -> Outcome {
        sweep::evaluate_one(self.model, self.base, &self.settings, design, self.road)
    }

    /// The objective and each limit's slack `1 - value / limit` of an outcome (penalized where
    /// it has none).
    fn scores(&self, outcome: &Outcome) -> (f64, Vec<f64>) {
        let finite = |v: Option<f64>| v.filter(|v| v.is_finite());
        match outcome {
            Ok(m) => (
                finite(self.objective.of(m)).unwrap_or(PENALTY),
                self.limits.iter().map(|(c, limit)| finite(c.of(m)).map_or(-PENALTY, |v| 1.0 - v / limit)).collect(),
            ),
            Err(_) => (PENALTY, vec![-PENALTY; self.limits.len()]),
        }
    }
}

/// The best design of `problem`.
pub fn optimize(problem: &Problem, seed: u64) -> Result<Optimum> {
    let k = problem.ranges.len();
    let unit: Vec<Vary> = vec![Vary { low: 0.0, high: 1.0 }; k];
    // The start: the least violation of the limits, then the least objective, of a sample.
    let sample = sweep::sample(&unit, Sampling::LatinHypercube(16 * k.max(1)), seed);
    let outcomes = problem.evaluate(&sample.iter().map(|u| problem.design(u)).collect::<Vec<_>>());
    let violation = |slack: &[f64]| slack.iter().map(|s| (-s).max(0.0)).sum::<f64>();
    let start = sample
        .iter()
        .zip(&outcomes)
        .map(|(u, o)| (u, problem.scores(o)))
        .min_by(|(_, (fa, sa)), (_, (fb, sb))| violation(sa).total_cmp(&violation(sb)).then(fa.total_cmp(fb)))
        .map(|(u, _)| u.clone())
        .ok_or_else(|| Error::Invalid("nothing to vary".into()))?;
    let evaluations = std::cell::Cell::new(sample.len());
    let one = |u: &[f64]| {
        evaluations.set(evaluations.get() + 1);
        problem.evaluate_one(&problem.design(u))
    };
    // COBYLA asks for the objective and then each constraint at the same point: one
    // evaluation serves them all.
    let last = std::cell::RefCell::new((Vec::<f64>::new(), (0.0, Vec::<f64>::new())));
    let scored = |u: &[f64]| {
        if last.borrow().0 != u {
            let scores = problem.scores(&one(u));
            *last.borrow_mut() = (u.to_vec(), scores);
        }
        last.borrow().1.clone()
    };
    let scored = &scored;
    let objective = |u: &[f64], _: &mut ()| scored(u).0;
    let constraints: Vec<_> = (0..problem.limits.len()).map(|i| move |u: &[f64], _: &mut ()| scored(u).1[i]).collect();
    let stop = StopTols { xtol_abs: vec![LAST_RADIUS; k], ..StopTols::default() };
    let bounds = vec![(0.0, 1.0); k];
    let (status, u) =
        match cobyla::minimize(objective, &start, &bounds, &constraints, (), problem.most_evaluations, RhoBeg::All(0.1), Some(stop)) {
            Ok((status, u, _)) => (format!("{status:?}"), u),
            Err((status, u, _)) => (format!("{status:?}"), u),
        };
    let design = problem.design(&u);
    let metrics = problem
        .evaluate_one(&design)
        .map_err(|e| Error::Invalid(format!("the optimizer ended on a design that cannot be evaluated: {e}")))?;
    let value = |c: &Criterion| c.of(&metrics).unwrap_or(f64::NAN);
    let limited: Vec<f64> = problem.limits.iter().map(|(c, _)| value(c)).collect();
    let feasible = problem.limits.iter().zip(&limited).all(|((_, limit), v)| *v <= limit * (1.0 + TOLERANCE));
    Ok(Optimum { design, objective: value(&problem.objective), limited, feasible, evaluations: evaluations.get() + 1, status, metrics })
}
