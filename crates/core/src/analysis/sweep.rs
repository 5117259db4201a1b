//! Design sweeps: the ride metrics of many variants of one model, in parallel, and the Pareto
//! front of comfort, road holding and suspension travel among them.

use std::collections::BTreeMap;

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::ride::{self, Metric, Ride, Rms};
use crate::error::{Error, Result};
use crate::model::Model;
use crate::road::Tracks;

/// A column varied over `[low, high]`.
#[derive(Clone, Debug)]
pub struct Vary {
    pub low: f64,
    pub high: f64,
}

/// How the designs are drawn from the ranges.
#[derive(Clone, Copy, Debug)]
pub enum Sampling {
    /// `n` evenly spaced values of each parameter, every combination.
    Grid(usize),
    /// `n` designs uniform in the box.
    Random(usize),
    /// `n` designs, each parameter's range cut into `n` strata, each stratum used once.
    LatinHypercube(usize),
}

/// The designs as rows of the varied parameters' values.
pub fn sample(vary: &[Vary], sampling: Sampling, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let at = |v: &Vary, u: f64| v.low + (v.high - v.low) * u;
    match sampling {
        Sampling::Grid(n) => {
            let step = |i: usize| if n > 1 { i as f64 / (n - 1) as f64 } else { 0.5 };
            let total = n.checked_pow(vary.len() as u32).unwrap_or(usize::MAX);
            (0..total)
                .map(|mut k| {
                    // The last parameter varies fastest, as nested loops would.
                    let mut row = vec![0.0; vary.len()];
                    for (j, v) in vary.iter().enumerate().rev() {
                        row[j] = at(v, step(k % n));
                        k /= n;
                    }
                    row
                })
                .collect()
        }
        Sampling::Random(n) => (0..n).map(|_| vary.iter().map(|v| at(v, rng.random::<f64>())).collect()).collect(),
        Sampling::LatinHypercube(n) => {
            let mut rows = vec![vec![0.0; vary.len()]; n];
            for (j, v) in vary.iter().enumerate() {
                let mut strata: Vec<usize> = (0..n).collect();
                strata.shuffle(&mut rng);
                for (row, stratum) in rows.iter_mut().zip(strata) {
                    row[j] = at(v, (stratum as f64 + rng.random::<f64>()) / n as f64);
                }
            }
            rows
        }
    }
}

/// The road every design drives on.
#[derive(Clone, Copy, Debug)]
pub struct Road {
    pub gd: f64,
    pub speed: f64,
    pub tracks: Tracks,
    /// The road spectrum's ends, Hz (none: 0 or infinity).
    pub band: (Option<f64>, Option<f64>),
    /// Which ends are ISO 8608's, in cycles/m: at a design's own speed they move with it.
    pub iso_ends: (bool, bool),
}

impl Road {
    /// This road driven at `speed`.
    fn at(self, speed: f64) -> Road {
        let iso = ride::iso_band(speed);
        let end = |iso_end: bool, given: Option<f64>, iso: f64| if iso_end { Some(iso) } else { given };
        Road { speed, band: (end(self.iso_ends.0, self.band.0, iso.0), end(self.iso_ends.1, self.band.1, iso.1)), ..self }
    }
}

/// The slowest and the fastest speed, m/s: beyond them the road's spectrum and delays leave
/// double precision's range.
pub const SPEEDS: (f64, f64) = (1e-3, 1e3);

/// What a column of the designs sets: parameters (several where they are tied, all to the
/// column's value), or the speed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Setting {
    Parameters(Vec<usize>),
    Speed,
}

/// One design's metrics, or why it has none.
pub type Outcome = std::result::Result<Vec<Metric>, String>;

/// The ride metrics of every design: `base` with each row's values set as `settings` say. A
/// design that is not physical (a bound broken, a singular or undamped system) gets its
/// reason, and the others go on. `progress` is called now and then with the number of designs
/// done since.
pub fn run(
    model: &Model,
    base: &[f64],
    settings: &[Setting],
    designs: &[Vec<f64>],
    road: Road,
    progress: &(dyn Fn(u64) + Sync),
) -> Vec<Outcome> {
    // Chunks small enough that every thread gets work on a short sweep (a few hundred full-car
    // designs), large enough to keep the progress calls rare on a long one.
    let chunk = (designs.len() / (4 * rayon::current_num_threads())).clamp(1, 256);
    designs
        .par_chunks(chunk)
        .flat_map_iter(|chunk| {
            let mut p = base.to_vec();
            let out: Vec<Outcome> = chunk.iter().map(|row| evaluate(model, &mut p, settings, row, road)).collect();
            progress(chunk.len() as u64);
            out
        })
        .collect()
}

/// One design's metrics: `base` with `row` set as `settings` say (see [`run`]).
pub fn evaluate_one(model: &Model, base: &[f64], settings: &[Setting], row: &[f64], road: Road) -> Outcome {
    evaluate(model, &mut base.to_vec(), settings, row, road)
}

fn evaluate(model: &Model, p: &mut [f64], settings: &[Setting], row: &[f64], mut road: Road) -> Outcome {
    for (setting, &value) in settings.iter().zip(row) {
        match setting {
            Setting::Parameters(indices) => {
                for &i in indices {
                    let parameter = &model.parameters[i];
                    if !parameter.bound.admits(value) {
                        return Err(
                            Error::NotPhysical { name: parameter.name.clone(), value, bound: parameter.bound.describe() }.to_string()
                        );
                    }
                    p[i] = value;
                }
            }
            Setting::Speed if (SPEEDS.0..=SPEEDS.1).contains(&value) => road = road.at(value),
            Setting::Speed => return Err(format!("speed = {value} m/s: a road vehicle's speed is between 1e-3 and 1e3 m/s")),
        }
    }
    let ride = Ride::new(model, p, road.gd, road.speed, road.tracks, road.band).map_err(|e| e.to_string())?;
    let metrics = ride::metrics(model, p, &ride);
    let broken = metrics
        .iter()
        .find(|m| m.rms.value().is_some_and(|v| !v.is_finite()) || m.rms_wk.and_then(Rms::value).is_some_and(|v| !v.is_finite()));
    match broken {
        Some(m) => Err(format!("{} is not finite: the design's system is singular", m.name)),
        None => Ok(metrics),
    }
}

/// The names of [`objectives`]' three, in their order.
pub const OBJECTIVES: [&str; 3] = ["comfort", "holding", "travel"];

/// The three objectives of a design, each to be made small: comfort (the Wk-weighted RMS of
/// the driver's acceleration, else of body.a), road holding (the largest dynamic tire load RMS)
/// and suspension travel (the largest suspension deflection RMS); ∞ where unbounded, NaN
/// where the model has no such output.
pub fn objectives(metrics: &[Metric]) -> [f64; 3] {
    let value = |r: Rms| r.value().unwrap_or(f64::INFINITY);
    let comfort = [format!("{}.a", ride::DRIVER), "body.a".to_string()]
        .iter()
        .find_map(|name| metrics.iter().find(|m| &m.name == name).and_then(|m| m.rms_wk))
        .map_or(f64::NAN, value);
    let largest =
        |suffix: &str| metrics.iter().filter(|m| m.name.ends_with(suffix)).map(|m| value(m.rms)).reduce(f64::max).unwrap_or(f64::NAN);
    [comfort, largest("tire.force"), largest("suspension.deflection")]
}

/// Indices of the designs no other design dominates (no worse in every objective, better in
/// one); objectives that are NaN for the first design (outputs the model lacks) are left out,
/// designs with `None` out of the front.
///
/// In lexicographic order every dominator of a design comes before it, so a sweep in that
/// order needs only whether some earlier design is no worse in the last two objectives: the
/// earlier designs' two-objective staircase (second objective rising, third falling) answers
/// that from the entry just at or below the design's second objective. O(n log n), where
/// comparing with the front found so far would be quadratic in the front, most of a sweep.
pub fn pareto_front(points: &[Option<[f64; 3]>]) -> Vec<usize> {
    let used: Vec<bool> = match points.iter().flatten().next() {
        Some(first) => first.iter().map(|v| !v.is_nan()).collect(),
        None => return Vec::new(),
    };
    let key = |p: &[f64; 3]| -> [f64; 3] { std::array::from_fn(|k| if used[k] { p[k] } else { 0.0 }) };
    let mut order: Vec<([f64; 3], usize)> = points.iter().enumerate().filter_map(|(i, p)| p.as_ref().map(|p| (key(p), i))).collect();
    order.sort_by(|a, b| a.0.iter().zip(&b.0).map(|(x, y)| x.total_cmp(y)).find(|o| o.is_ne()).unwrap_or(std::cmp::Ordering::Equal));
    // Second objective (as ordered bits) -> (third, first) of the earliest design there.
    let mut staircase: BTreeMap<i64, (f64, f64)> = BTreeMap::new();
    let mut front = Vec::new();
    for ([first, second, third], i) in order {
        let below = staircase.range(..=ordered(second)).next_back().map(|(&k, &v)| (k, v));
        let dominated = match below {
            Some((k, (t, f))) => t < third || (t == third && (k < ordered(second) || f < first)),
            None => false,
        };
        if !dominated {
            front.push(i);
        }
        if below.is_some_and(|(_, (t, _))| t <= third) {
            continue;
        }
        let covered: Vec<i64> = staircase.range(ordered(second)..).take_while(|(_, (t, _))| *t >= third).map(|(&k, _)| k).collect();
        for k in covered {
            staircase.remove(&k);
        }
        staircase.insert(ordered(second), (third, first));
    }
    front.sort_unstable();
    front
}

/// A float as an integer of the same total order.
fn ordered(x: f64) -> i64 {
    let bits = x.to_bits() as i64;
    bits ^ (((bits >> 63) as u64) >> 1) as i64
}

/// What a column named `name` sets: `speed`, a parameter, or with `*` (any run of
/// characters) every parameter whose name it matches, tied (`*.suspension.damping` is every
/// suspension damper); the valid names where none is matched.
pub fn setting(model: &Model, name: &str) -> Result<Setting> {
    if name == "speed" {
        return Ok(Setting::Speed);
    }
    let indices: Vec<usize> = (0..model.parameters.len()).filter(|&i| matches(name, &model.parameters[i].name)).collect();
    if indices.is_empty() {
        let known: Vec<&str> = model.parameters.iter().map(|p| p.name.as_str()).collect();
        let what = if name.contains('*') { "matches no parameter" } else { "is not a parameter" };
        return Err(Error::Invalid(format!("{name:?} {what} of {} (speed, or parameters: {})", model.name, known.join(", "))));
    }
    Ok(Setting::Parameters(indices))
}

/// Whether `pattern` (`*` any run of characters, anything else itself) is all of `name`:
/// each piece between stars found at its earliest place after the last, which is where a
/// match can take it (the next star absorbs whatever lies between), the first piece at the
/// start and the last at the end.
fn matches(pattern: &str, name: &str) -> bool {
    let pieces: Vec<&str> = pattern.split('*').collect();
    let [first, middle @ .., last] = pieces.as_slice() else { return pattern == name };
    let Some(mut rest) = name.strip_prefix(first) else { return false };
    for piece in middle {
        match rest.find(piece) {
            Some(k) => rest = &rest[k + piece.len()..],
            None => return false,
        }
    }
    rest.ends_with(last)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pattern_matches_the_names_it_spells_out() {
        for (pattern, name, expected) in [
            ("*.suspension.damping", "front.left.suspension.damping", true),
            ("front.*.suspension.damping", "front.left.suspension.damping", true),
            ("front.*.suspension.damping", "rear.left.suspension.damping", false),
            ("*.damping", "front.left.tire.damping", true),
            ("*damping*", "damping", true),
            ("a*b*c", "abc", true),
            ("a*b*c", "acb", false),
            ("a*ab", "aab", true),
            ("ab*ba", "aba", false),
            ("body.mass", "body.mass", true),
            ("body.mass", "body.massive", false),
            ("*", "anything", true),
        ] {
            assert_eq!(matches(pattern, name), expected, "{pattern} on {name}");
        }
    }

    /// Against the definition, pair by pair, on points with many ties (small integers) and
    /// on continuous ones, some designs missing.
    #[test]
    fn the_pareto_front_is_the_set_no_design_dominates() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for levels in [3.0, 6.0, 0.0] {
            for _ in 0..50 {
                let n = rng.random_range(1..300);
                let points: Vec<Option<[f64; 3]>> = (0..n)
                    .map(|_| {
                        let mut draw = || if levels > 0.0 { (rng.random::<f64>() * levels).floor() } else { rng.random::<f64>() };
                        let p = [draw(), draw(), draw()];
                        (rng.random::<f64>() > 0.05).then_some(p)
                    })
                    .collect();
                let dominates = |a: &[f64; 3], b: &[f64; 3]| a.iter().zip(b).all(|(x, y)| x <= y) && a.iter().zip(b).any(|(x, y)| x < y);
                let brute: Vec<usize> =
                    (0..n).filter(|&i| points[i].is_some_and(|p| !points.iter().flatten().any(|q| dominates(q, &p)))).collect();
                assert_eq!(pareto_front(&points), brute);
            }
        }
    }
}
