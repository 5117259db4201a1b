//! Nonlinear models, stepped exactly. Every characteristic is piecewise linear, so the model is
//! linear (affine) in each region of the state space that fixes every characteristic's segment
//! and every lift-off tire's contact: there the exact discretization applies. A step is covered
//! by dyadic pieces `h / 2^l`: a piece is taken whole where a bound proves that no switching
//! function (the distance to a region's boundary) reaches zero inside it, else it is halved,
//! down to pieces of `h / 2^52`, at whose end a switching function below zero is a crossing,
//! located to double precision; the region then changes and the rest of the step goes on in the
//! new one. No crossing is missed: an excursion that is not found lasts less than the smallest
//! piece and reaches no deeper than its bound. Pieces below the step's own that are short
//! against the region's time scale go by the trajectory's Taylor series (see `SERIES_BOUND`),
//! so that entering a region costs one exponential, not one per level. A switching function
//! within its roundoff of zero, the state's carried from the piece included, is on the
//! boundary: its sign there is not a crossing.
//!
//! The bound: along an exact trajectory with first-order-hold inputs, `ẍ(t) = e^{A t} ẍ(0)`
//! (the inputs' second derivative is zero), so a switching function `s = w·x + v·u + s₀` has
//! `s''(t) = w·ẍ(0) + w·(e^{A t} - 1) ẍ(0)`, and `|s''| ≤ |w·ẍ(0)| + ‖D w‖ (e^{ν t} - 1)
//! ‖D⁻¹ ẍ(0)‖` over a piece, `D` the balancing diagonal of `A` and `ν` the Frobenius norm of
//! `D⁻¹ A D`; `s` then lies above its chord minus `|s''|max τ(δ-τ)/2`. The first term keeps the
//! bound as small as `s''` itself where a trajectory leaves a boundary tangentially (from rest
//! on a breakpoint, `s` growing as `t³`): pieces then grow with the distance from the boundary
//! instead of shrinking without end.

use std::collections::BTreeMap;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use crate::assembly::element_values;
use crate::engine::{Discrete, LANES, panels_for};
use crate::error::{Error, Result};
use crate::model::{Model, Quantity};
use crate::simulator::{Known, Unknown, partial_entry};
use regions::{Law, Part, Switch, System, Terms, argument_rows, carried};
use whole::{Packed, Sizes, WholeStep};

mod coarse;
mod indicators;
mod regions;
mod whole;

/// Per law: the stiffness segment, the damping segment, and 1 in contact (0 lifted off).
pub type Region = Vec<u16>;

/// The deepest halving: pieces of `h / 2^52` locate a crossing to the last bit of `h`.
const DEEPEST: u32 = 52;
/// A switching function is computed to within this many times `ε Σ |row_i w_i|`.
const ROUNDOFF: f64 = 64.0 * f64::EPSILON;
/// More pieces than this in one step: a trajectory that hugs a boundary, refused.
const MOST_PIECES: usize = 1_000_000;
/// More crossings than this in one step is a chattering model, refused.
const MOST_CROSSINGS: usize = 10_000;
/// Regions kept; beyond, the least recently built go (with their discretizations).
const MOST_REGIONS: usize = 256;
/// Discretizations kept (pieces of every region and step size); beyond, all are made afresh.
const MOST_PIECES_KEPT: usize = 4096;
/// Pieces below the top level with `ν δ` up to this go by the trajectory's Taylor series
/// ([`System::advance_by_series`]): its terms shrink at least fourfold each, so a dozen reach
/// the last bit, and they cancel by at most `e^{1/4} / e^{-1/4}`.
const SERIES_BOUND: f64 = 0.25;

/// The present region's system and its whole-step piece for the most recent step size.
#[derive(Clone, Debug)]
struct Recent {
    /// The step size's bits.
    key: u64,
    system: Arc<System>,
    piece: Arc<Piece>,
}

/// What the bound says of a piece.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Verdict {
    Proved,
    /// Not proved; halves can tell more.
    Halve,
    /// Not proved, and below what halving resolves.
    Unresolved,
}

/// What the bound of the module's documentation needs of a piece of size `δ`.
#[derive(Clone, Copy, Debug)]
struct Bound {
    /// `e^{ν δ} - 1` with a margin for its roundoff.
    growth: f64,
    /// `δ² / 2`.
    half_square: f64,
}

impl Bound {
    fn of(system: &System, delta: f64) -> Bound {
        Bound { growth: (system.nu * delta).exp_m1() * (1.0 + 1e-9), half_square: 0.5 * delta * delta }
    }
}

/// What a piece's roundoff in the state can move a switching function by.
#[derive(Clone, Copy, Debug)]
enum Carry<'a> {
    /// A discretization's, per switch ([`Piece::carry`]).
    Rows(&'a [Vec<f64>]),
    /// The series' over a piece of length `delta`, whose terms sum to at most `factor` times
    /// the first ([`Switch::drift`]).
    Series { delta: f64, factor: f64 },
}

/// A step size's discretization in one region.
#[derive(Clone, Debug)]
struct Piece {
    discrete: Discrete,
    bound: Bound,
    /// Per switch of the system: `|w|ᵀ |[Φ Γ S]|` over `[x, u, 1, u̇]` for the state part `w`
    /// of its row, what the piece's roundoff in the state can move it by (see
    /// [`Piecewise::verdict`]).
    carry: Vec<Vec<f64>>,
    /// The coarse test's data, for a whole step's piece (level 0).
    packed: Option<Packed>,
}

/// The nonlinear part of a running model: its laws, present region and the regions' systems.
#[derive(Clone, Debug)]
pub struct Piecewise {
    model: Arc<Model>,
    parameters: Vec<f64>,
    laws: Vec<Law>,
    states: usize,
    inputs: usize,
    /// The model's outputs that are not states, in the order of a simulator's products.
    products: Vec<usize>,
    /// Per coordinate, where its acceleration output is in the products.
    accelerations: Vec<usize>,
    /// The switches' arguments (see [`coarse::Arguments`]) that no output gives: rows of the
    /// products after the outputs.
    hidden_arguments: Vec<usize>,
    /// Per argument, where it is in the products.
    argument_cells: Vec<usize>,
    /// The arguments at the start of a step.
    arguments_at_start: Vec<f64>,
    /// Whether the products a step was handed last hold the present region's products at `w`,
    /// whose state is the present one: cleared where anything else moves it.
    ends_at_w: bool,
    /// How many cells the products take (see [`Piecewise::ends_len`]).
    ends_len: usize,
    region: Region,
    recent: Option<Recent>,
    systems: BTreeMap<Region, Arc<System>>,
    /// Regions by when they were built, for the bound on how many are kept.
    built: Vec<Region>,
    /// Pieces by their system's id, step size (its bits) and level.
    pieces: BTreeMap<(u64, u64, u32), Arc<Piece>>,
    /// The next system's id.
    serial: u64,
    /// `w = [x, u, 1, u̇]` during a step (the products over `[x, u, 1]` take its head), and
    /// where a piece takes it.
    w: Vec<f64>,
    next: Vec<f64>,
    /// The inputs' slopes and the affine column's zero.
    slopes: Vec<f64>,
    /// `start` at the start of a step.
    at_start: Vec<[f64; LANES]>,
    scratch: Vec<[f64; LANES]>,
    /// The ends of a piece in [`Piecewise::cover`]'s whole-step test.
    ends_scratch: Vec<[f64; LANES]>,
    terms: Terms,
    sizes: Sizes,
    /// [`Piecewise::whole_step`]'s code for [`Piecewise::sizes`].
    whole: WholeStep,
}

impl Piecewise {
    /// The nonlinear part of `model` at `parameters`, or `None` for a linear model.
    pub fn new(model: &Arc<Model>, parameters: &[f64]) -> Option<Piecewise> {
        if model.is_linear() {
            return None;
        }
        let (n, m) = (model.states.len(), model.inputs.len());
        let values = element_values(model, parameters);
        let beta = parameters[model.beta];
        let laws: Vec<Law> = model
            .elements
            .iter()
            .enumerate()
            .filter(|(_, e)| !e.is_linear())
            .map(|(k, e)| {
                let (extension, rate) = argument_rows(model, k, &values[k], n, m);
                Law {
                    element: k,
                    stiffness: e.stiffness.curve(parameters),
                    damping: e.damping.as_ref().map(|d| d.curve(parameters)),
                    rayleigh: beta * values[k].stiffness,
                    static_load: e.liftoff.map(|p| parameters[p]),
                    extension,
                    rate,
                }
            })
            .collect();
        let dof = model.dof();
        let products: Vec<usize> = (0..model.outputs.len()).filter(|&o| model.outputs[o].quantity.state(dof).is_none()).collect();
        let output_of = |quantity: Quantity| products.iter().position(|&o| model.outputs[o].quantity == quantity);
        // A model outputs every coordinate's acceleration (see `Model::outputs`).
        let accelerations = (0..dof).map(|i| output_of(Quantity::Acceleration(i)).expect("an acceleration output")).collect();
        // An extension or extension rate is the element's deflection or deflection rate, row
        // for row, where the model outputs it.
        let argument_outputs: Vec<Option<usize>> = coarse::argument_parts(&laws)
            .map(|(l, part)| match part {
                Part::Stiffness => output_of(Quantity::Deflection(laws[l].element)),
                Part::Damping => output_of(Quantity::DeflectionRate(laws[l].element)),
                Part::Contact => None,
            })
            .collect();
        let (argument_cells, hidden_arguments) = coarse::cells(&argument_outputs, products.len());
        let reading = coarse::argument_parts(&laws).filter(|&(l, part)| laws[l].reads_inputs(part, n..n + m)).count();
        let sizes = Sizes { states: n, inputs: m, dof, arguments: argument_outputs.len(), reading };
        let (whole, _fixed) = whole::chosen(sizes, products.len() + hidden_arguments.len());
        let ends_len = LANES * panels_for(products.len() + hidden_arguments.len());
        let mut piecewise = Piecewise {
            model: model.clone(),
            parameters: parameters.to_vec(),
            region: Vec::new(),
            recent: None,
            laws,
            states: n,
            inputs: m,
            products,
            accelerations,
            arguments_at_start: vec![0.0; argument_outputs.len()],
            ends_at_w: false,
            hidden_arguments,
            argument_cells,
            systems: BTreeMap::new(),
            built: Vec::new(),
            pieces: BTreeMap::new(),
            serial: 0,
            w: vec![0.0; n + 2 * m + 1],
            next: vec![0.0; n + 2 * m + 1],
            slopes: vec![0.0; m + 1],
            at_start: vec![[0.0; LANES]; panels_for(n)],
            scratch: vec![[0.0; LANES]; panels_for(n)],
            ends_scratch: vec![[0.0; LANES]; ends_len / LANES],
            ends_len,
            terms: Terms::new(n),
            sizes,
            whole,
        };
        piecewise.w[n + m] = 1.0;
        piecewise.region = piecewise.region_at(&piecewise.w.clone());
        Some(piecewise)
    }

    /// The present region, as a saved state keeps it.
    pub fn region(&self) -> &Region {
        &self.region
    }

    /// Puts the model in `region` (as restored from a saved state, after [`Piecewise::admits`]).
    pub fn set_region(&mut self, region: Region) {
        self.move_to(region);
    }

    fn move_to(&mut self, region: Region) {
        if region != self.region {
            self.region = region;
            self.recent = None;
            self.ends_at_w = false;
        }
    }

    /// The state was set from outside (not stepped): the products no longer hold the
    /// arguments at the state [`Piecewise::whole_step`] would read them for.
    pub fn state_set(&mut self) {
        self.ends_at_w = false;
    }

    /// Whether `region` is one of this model's (as restored from a saved state).
    pub fn admits(&self, region: &Region) -> bool {
        region.len() == 3 * self.laws.len()
            && self.laws.iter().enumerate().all(|(l, law)| {
                let [k, c, touching] = [region[3 * l], region[3 * l + 1], region[3 * l + 2]].map(usize::from);
                k <= law.stiffness.breakpoints.len()
                    && c <= law.damping.as_ref().map_or(0, |d| d.breakpoints.len())
                    && touching <= 1
                    && (touching == 1 || law.static_load.is_some())
            })
    }

    fn widened(&self, z: &[f64]) -> Vec<f64> {
        let mut w = z[..self.states + self.inputs].to_vec();
        w.push(1.0);
        w
    }

    /// How many cells after `z` a step writes (see [`System::ends`]): the outputs that are
    /// not states.
    pub fn ends_len(&self) -> usize {
        self.ends_len
    }

    /// Advances `z = [x, u]` by `h` with the inputs' slopes `du`, exactly across every crossing,
    /// and writes the ends at the new state into `ends` (see [`System::ends`]: the outputs
    /// that are not states first); afterwards the inputs stand at their values at the new
    /// time. On error `z` and the region are unchanged. The caller tries
    /// [`Piecewise::whole_step`] first: this is the step it did not take.
    pub fn step(&mut self, z: &mut [f64], du: &[f64], h: f64, ends: &mut [[f64; LANES]]) -> Result<()> {
        let (n, m) = (self.states, self.inputs);
        self.ends_at_w = false;
        self.w[..n + m].copy_from_slice(&z[..n + m]);
        self.w[n + m + 1..].copy_from_slice(du);
        self.slopes[..m].copy_from_slice(du);
        let saved = (self.region.clone(), self.recent.clone());
        if let Err(e) = self.cover(h).and_then(|()| self.prepare(h)) {
            (self.region, self.recent) = saved;
            return Err(e);
        }
        z[..n].copy_from_slice(&self.w[..n]);
        for i in 0..m {
            z[n + i] += du[i] * h;
        }
        self.w[n..n + m].copy_from_slice(&z[n..n + m]);
        self.here()?.ends.multiply(&self.w, ends, false);
        self.ends_at_w = true;
        Ok(())
    }

    /// The step in one piece where the coarse bound of [`whole::Parts::inside`] proves it crosses
    /// nothing: what most steps are, with no search and nothing allocated. `du` holds the
    /// inputs' slopes where any is not zero. Whether it was taken (else `z` is unchanged, and
    /// `ends` may have been written); it gives what [`Piecewise::cover`] gives, whose first
    /// piece takes the same test first.
    #[inline]
    pub fn whole_step(&mut self, z: &mut [f64], du: Option<&[f64]>, h: f64, ends: &mut [[f64; LANES]]) -> bool {
        match &self.recent {
            Some(recent) if recent.key == h.to_bits() => (self.whole)(self, z, du, h, ends),
            _ => false,
        }
    }

    /// Makes the whole-step piece of the present region for `h` the recent one.
    fn prepare(&mut self, h: f64) -> Result<()> {
        if self.recent.as_ref().is_none_or(|r| r.key != h.to_bits()) {
            let system = self.here()?;
            let piece = self.piece(&system, h, 0)?;
            self.recent = Some(Recent { key: h.to_bits(), system, piece });
        }
        Ok(())
    }

    /// Covers the step from `w` with the slopes `slopes` by dyadic pieces (see the module's
    /// documentation), leaving `w` at its end.
    fn cover(&mut self, h: f64) -> Result<()> {
        let (n, m) = (self.states, self.inputs);
        let mut system = self.here()?;
        if system.switches.iter().any(|s| dot(&s.row, &self.w) < 0.0) {
            let region = self.region_at(&self.w);
            self.move_to(region);
            system = self.here()?;
        }
        let sloped = self.slopes.iter().any(|d| *d != 0.0);
        let mut pending = vec![0u32];
        let mut crossings = 0;
        let mut pieces = 0;
        while let Some(level) = pending.pop() {
            pieces += 1;
            if pieces > MOST_PIECES {
                return Err(Error::Step(format!(
                    "a step of {h} s needs more than {MOST_PIECES} pieces: the trajectory runs along a breakpoint"
                )));
            }
            let delta = piece_size(h, level);
            self.next.copy_from_slice(&self.w);
            // Short pieces go by the trajectory's series: a region entered at a crossing
            // needs pieces of every level down to the deepest, and their exponentials would
            // cost far more than the few products each series takes.
            let piece = if level > 0 && system.nu * delta <= SERIES_BOUND { None } else { Some(self.piece(&system, h, level)?) };
            let (advanced, bound, carry) = match &piece {
                None => {
                    let bound = Bound::of(&system, delta);
                    let advanced = system.advance_by_series(&mut self.next, delta, sloped, &mut self.terms);
                    (advanced, bound, Carry::Series { delta, factor: 1.0 + bound.growth })
                }
                Some(piece) => {
                    let advanced = piece.discrete.advance(&mut self.next, sloped.then_some(&self.slopes), &mut self.scratch, None);
                    (advanced, piece.bound, Carry::Rows(&piece.carry))
                }
            };
            if !advanced {
                return Err(Error::Step(format!("the state after a step of {h} s is not finite")));
            }
            if sloped {
                for i in 0..m {
                    self.next[n + i] = self.w[n + i] + self.slopes[i] * delta;
                }
            }
            // The whole step's first test is the fast path's, so that both take the same pieces.
            let verdict = match &piece {
                Some(piece) if level == 0 && self.proved_whole(&system, piece, sloped) => Verdict::Proved,
                _ => self.verdict(&system, bound, carry),
            };
            if verdict == Verdict::Halve && level < DEEPEST {
                pending.push(level + 1);
                pending.push(level + 1);
                continue;
            }
            if verdict != Verdict::Proved {
                // As small a piece as tells anything: a switching function below zero at its
                // end, by more than its roundoff, has crossed.
                let mut region = self.region.clone();
                let mut crossed = false;
                let (w, next) = (&self.w, &self.next);
                let below = |(i, s): &(usize, &Switch)| dot(&s.row, next) < -self.noise(s, *i, carry, w, next);
                for (_, s) in system.switches.iter().enumerate().filter(below) {
                    let slot = match s.part {
                        Part::Stiffness => 0,
                        Part::Damping => 1,
                        Part::Contact => 2,
                    };
                    region[3 * s.law + slot] = s.to;
                    crossed = true;
                }
                if crossed {
                    crossings += 1;
                    if crossings > MOST_CROSSINGS {
                        return Err(Error::Step(format!(
                            "more than {MOST_CROSSINGS} crossings of a breakpoint in one step of {h} s: the model chatters"
                        )));
                    }
                    self.w.copy_from_slice(&self.next);
                    self.move_to(region);
                    system = self.here()?;
                    continue;
                }
            }
            self.w.copy_from_slice(&self.next);
        }
        Ok(())
    }

    /// [`Piecewise::whole_step`]'s test of the piece from `self.w` to `self.next`.
    fn proved_whole(&mut self, system: &System, piece: &Piece, sloped: bool) -> bool {
        let Some(packed) = &piece.packed else { return false };
        let parts = packed.parts(self.sizes);
        system.arguments.evaluate(&self.w, &mut self.arguments_at_start);
        system.ends.multiply(&self.next, &mut self.ends_scratch, false);
        let ends = self.ends_scratch.as_flattened();
        let du = sloped.then_some(&self.slopes[..self.inputs]);
        parts.inside(&self.arguments_at_start, ends, parts.bound(&self.next, ends, du))
    }

    /// Whether no switching function of `system` reaches zero over the piece from `self.w` to
    /// `next` (`Proved`), or else whether halving the piece can tell more: not where the piece
    /// changes every failing switching function by no more than its roundoff (the state barely
    /// moves over so short a time).
    fn verdict(&mut self, system: &System, bound: Bound, carry: Carry) -> Verdict {
        if system.switches.is_empty() {
            return Verdict::Proved;
        }
        system.start.multiply(&self.w, &mut self.at_start, false);
        let next = &self.next;
        let second = &self.at_start.as_flattened()[..self.states];
        let jerk = second.iter().map(|x| x * x).sum::<f64>().sqrt();
        let mut verdict = Verdict::Proved;
        for (i, s) in system.switches.iter().enumerate() {
            // Below the roundoff of s, its sign is noise: the regions on both sides give the
            // same forces there (the characteristics are continuous).
            let noise = self.noise(s, i, carry, &self.w, next);
            let (start, end) = (dot(&s.row, &self.w), dot(&s.row, next));
            let (s0, s1) = (start.max(0.0) + noise, end + noise);
            // |s''(0)| (with the roundoff of its sum) and how far s'' can move from it.
            let now = dot(&s.scaled, second).abs() + ROUNDOFF * magnitude(&s.scaled, second);
            let k = (now + s.weight * bound.growth * jerk) * bound.half_square;
            // The chord minus k p (1 - p) over p in [0, 1]: its least value (with k = 0, s is
            // its chord).
            let p = (s0 - s1 + k) / (2.0 * k);
            let proved = s1 >= 0.0
                && (k == 0.0 || s0.min(s1) > 0.25 * k || p <= 0.0 || p >= 1.0 || s0 * (1.0 - p) + s1 * p - k * p * (1.0 - p) > 0.0);
            if !proved {
                if (end - start).abs() > noise {
                    return Verdict::Halve;
                }
                verdict = Verdict::Unresolved;
            }
        }
        verdict
    }

    /// The roundoff of switch `s` (the `i`-th of its system) at the ends `w` and `next` of a
    /// piece: of its sums at both, and what the piece's roundoff in the state carries into it.
    /// At rest away from zero, that last is most of it: the state's accelerations then cancel
    /// to roundoff, so velocities at a damper's kink are roundoff, whose sign tells nothing.
    fn noise(&self, s: &Switch, i: usize, carry: Carry, w: &[f64], next: &[f64]) -> f64 {
        let carried = match carry {
            Carry::Rows(rows) => magnitude(&rows[i], w),
            Carry::Series { delta, factor } => {
                let held = self.states + self.inputs + 1;
                let (drift, slopes) = s.drift.split_at(held);
                delta * factor * (magnitude(drift, &w[..held]) + delta * magnitude(slopes, &w[held..]))
            }
        };
        ROUNDOFF * (magnitude(&s.row, w) + magnitude(&s.row, next) + carried)
    }

    /// The discretization of piece `level` of step `h` in the present region, whose system is
    /// `system`, made on first use.
    fn piece(&mut self, system: &System, h: f64, level: u32) -> Result<Arc<Piece>> {
        let key = (system.id, h.to_bits(), level);
        if let Some(piece) = self.pieces.get(&key) {
            return Ok(piece.clone());
        }
        let delta = piece_size(h, level);
        // A whole step computes the outputs with its last product.
        let rows = if level == 0 { system.ends.rows() } else { 0 };
        let discrete = Discrete::try_new(&system.a, &system.b, delta, rows)?;
        let bound = Bound::of(system, delta);
        // `|s''| ≤ ‖D w‖ ‖D⁻¹ ẍ(0)‖ (1 + growth)` (with its roundoff), and the chord's least
        // value less `|s''| δ² / 8`.
        let coarse = (1.0 + bound.growth) * (1.0 + 4.0 * ROUNDOFF) * bound.half_square / 4.0;
        let reach: Vec<f64> = system.arguments.weights.iter().map(|w| w * coarse).collect();
        let (n, m) = (self.states, self.inputs);
        let mut magnitudes = DMatrix::zeros(n, n + 2 * m + 1);
        let (phi, gamma) = discrete.matrices();
        magnitudes.columns_mut(0, n).copy_from(&phi.abs());
        magnitudes.columns_mut(n, m + 1).copy_from(&gamma.abs());
        magnitudes.columns_mut(n + m + 1, m).copy_from(&discrete.slope_matrix().columns(0, m).abs());
        let carry = system.switches.iter().map(|s| carried(&s.row[..n], &magnitudes)).collect();
        let packed = (level == 0).then(|| Packed::new(system, &reach, &self.argument_cells, &self.accelerations, self.sizes));
        let piece = Arc::new(Piece { discrete, bound, carry, packed });
        if self.pieces.len() == MOST_PIECES_KEPT {
            self.pieces.clear();
        }
        self.pieces.insert(key, piece.clone());
        Ok(piece)
    }

    /// The ends in the region `z = [x, u]` lies in (as [`Piecewise::step`] writes them).
    pub fn ends(&mut self, z: &[f64], ends: &mut [[f64; LANES]]) -> Result<()> {
        self.ends_at_w = false;
        self.locate(z)?;
        let (n, m) = (self.states, self.inputs);
        self.w[..n + m].copy_from_slice(&z[..n + m]);
        self.here()?.ends.multiply(&self.w, ends, false);
        self.ends_at_w = true;
        Ok(())
    }

    /// The present region's `A` and `B̃`, and its ends and start rows: what its steps
    /// multiply, to check the fixed-size code with.
    #[cfg(test)]
    pub(crate) fn present_products(&mut self) -> (DMatrix<f64>, DMatrix<f64>, [NamedPanels; 2]) {
        let system = self.here().expect("the present region's system");
        (system.a.clone(), system.b.clone(), [("ends", system.ends.clone()), ("start", system.start.clone())])
    }

    /// `ẋ` at `z = [x, u]`, in the region `z` lies in (the right-hand side is continuous).
    pub fn derivatives(&mut self, z: &[f64]) -> Result<Vec<f64>> {
        let w = self.widened(z);
        let region = self.region_at(&w);
        let system = self.system(&region)?;
        let (n, m) = (self.states, self.inputs);
        Ok((&system.a * DVector::from_column_slice(&w[..n]) + &system.b * DVector::from_column_slice(&w[n..n + m + 1]))
            .iter()
            .copied()
            .collect())
    }

    /// `∂unknown/∂known` at `z = [x, u]`, in the region `z` lies in (at a boundary, the one
    /// above it, as [`Piecewise::derivatives`]).
    pub fn partial(&mut self, z: &[f64], unknown: Unknown, known: Known) -> Result<f64> {
        let region = self.region_at(&self.widened(z));
        let system = self.system(&region)?;
        let (n, m) = (self.states, self.inputs);
        let matrices = [system.a.as_view(), system.b.columns(0, m), system.outputs.columns(0, n), system.outputs.columns(n, m)];
        Ok(partial_entry(unknown, known, matrices))
    }

    /// Re-derives the region from `z = [x, u]` where `z` is not in it (after the state or the
    /// inputs were set).
    pub fn locate(&mut self, z: &[f64]) -> Result<()> {
        let w = self.widened(z);
        if self.here()?.switches.iter().any(|s| dot(&s.row, &w) < 0.0) {
            let region = self.region_at(&w);
            self.move_to(region);
        }
        Ok(())
    }

    /// The `order`-th time derivative of output `i` at `z = [x, u]` with the inputs moving at
    /// `du`, in the present region: as the linear one, with the constant force in `ẋ`.
    pub fn output_derivative(&mut self, z: &[f64], du: &[f64], i: usize, order: u32) -> Result<f64> {
        let (n, m) = (self.states, self.inputs);
        let w = self.widened(z);
        let system = self.here()?;
        let mut derivative = &system.a * DVector::from_column_slice(&w[..n]) + &system.b * DVector::from_column_slice(&w[n..]);
        let input_slopes = DVector::from_column_slice(du);
        for k in 2..=order {
            derivative = &system.a * derivative + if k == 2 { system.b.columns(0, m) * &input_slopes } else { DVector::zeros(n) };
        }
        let row = system.outputs.row(i);
        let direct = if order == 1 { row.columns(n, m).dot(&input_slopes.transpose()) } else { 0.0 };
        Ok(row.columns(0, n).dot(&derivative.transpose()) + direct)
    }
}

/// A product and its name, for the tests of fixed-size code.
#[cfg(test)]
pub(crate) type NamedPanels = (&'static str, crate::engine::Panels);

/// `h / 2^level`, exactly.
fn piece_size(h: f64, level: u32) -> f64 {
    h / 2f64.powi(level as i32)
}

/// `Σ |a_i b_i|`.
fn magnitude(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| (a * b).abs()).sum()
}

pub(super) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}
