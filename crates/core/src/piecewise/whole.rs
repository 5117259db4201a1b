//! The step in one piece where the coarse bound proves it crosses nothing: what most steps
//! are. Its code is chosen once per model, for the model's sizes: where they are those of an
//! example model, every length is a constant, the loops unrolled and the checks gone (the
//! test costs about as much as the step's own product); any other model runs the same code
//! with its lengths read, with the same results.

use super::Piecewise;
use super::regions::System;
use crate::engine::{Discrete, LANES, Then, fixed_step};

/// The lengths the whole step works with: constants in its fixed-size code.
#[derive(Clone, Copy, Debug)]
pub(super) struct Sizes {
    pub(super) states: usize,
    pub(super) inputs: usize,
    /// Coordinates: the accelerations among the products.
    pub(super) dof: usize,
    /// The switches' arguments.
    pub(super) arguments: usize,
    /// Those of them whose laws read an input.
    pub(super) reading: usize,
}

/// What the coarse test reads of a region at a step size, in two runs (see [`Packed::parts`]):
/// one length check each, where the data spread over the region's system and piece would
/// take a pointer, a length and a check per part.
#[derive(Clone, Debug)]
pub(super) struct Packed {
    floats: Vec<f64>,
    indices: Vec<usize>,
}

/// [`Packed`]'s parts, each as long as `sizes` says.
#[derive(Clone, Copy)]
pub(super) struct Parts<'a> {
    /// Per argument `a`: its switches are `a - low` and `high - a`.
    low: &'a [f64],
    high: &'a [f64],
    /// Per argument (for both its switches), `r_i` such that `min(s_i(0), s_i(δ)) ≥ r_i J`,
    /// for any `J ≥ ‖D⁻¹ ẍ(0)‖`, proves that `s_i` stays at or above zero over the piece: the
    /// bound of the module's documentation with `|w·ẍ(0)| ≤ ‖D w‖ ‖D⁻¹ ẍ(0)‖`, coarser than
    /// the full one and cheap enough for every step.
    reach: &'a [f64],
    /// Per coordinate's velocity and then acceleration, `1 / d`.
    inverse_scale: &'a [f64],
    /// `‖D⁻¹ B_j‖` per input.
    slopes: &'a [f64],
    /// The arguments that read inputs: their rows over `z = [x, u]`, one after another.
    reading_rows: &'a [f64],
    lipschitz: f64,
    rounding: f64,
    /// Per argument, where the products hold it.
    cells: &'a [usize],
    /// Per coordinate, where the products hold its acceleration.
    accelerations: &'a [usize],
    /// Which arguments read inputs.
    reading: &'a [usize],
}

impl Packed {
    pub(super) fn new(system: &System, reach: &[f64], cells: &[usize], accelerations: &[usize], sizes: Sizes) -> Packed {
        let (arguments, coarse) = (&system.arguments, &system.coarse);
        let (low, high): (Vec<f64>, Vec<f64>) = arguments.bounds.iter().copied().unzip();
        let floats = [
            &low,
            &high,
            reach,
            &coarse.inverse_scale[..2 * sizes.dof],
            &coarse.slopes,
            &arguments.reading_rows,
            &[coarse.lipschitz, coarse.rounding],
        ]
        .concat();
        let indices = [cells, accelerations, &arguments.reading].concat();
        let packed = Packed { floats, indices };
        debug_assert_eq!(packed.parts(sizes).reading.len(), sizes.reading);
        packed
    }

    /// The parts for `sizes`: with constant sizes, their lengths and places are constants.
    #[inline(always)]
    pub(super) fn parts(&self, sizes: Sizes) -> Parts<'_> {
        let Sizes { states, inputs, dof, arguments: k, reading } = sizes;
        let floats = &self.floats[..3 * k + 2 * dof + inputs + reading * (states + inputs) + 2];
        let (low, floats) = floats.split_at(k);
        let (high, floats) = floats.split_at(k);
        let (reach, floats) = floats.split_at(k);
        let (inverse_scale, floats) = floats.split_at(2 * dof);
        let (slopes, floats) = floats.split_at(inputs);
        let (reading_rows, last) = floats.split_at(reading * (states + inputs));
        let indices = &self.indices[..k + dof + reading];
        let (cells, indices) = indices.split_at(k);
        let (accelerations, reading) = indices.split_at(dof);
        Parts {
            low,
            high,
            reach,
            inverse_scale,
            slopes,
            reading_rows,
            lipschitz: last[0],
            rounding: last[1],
            cells,
            accelerations,
            reading,
        }
    }
}

impl Parts<'_> {
    /// The arguments at a step's start into `start` where `products` hold this region's
    /// products at a `z = [x, u]` of the same state and other inputs: an argument of the
    /// state alone is its cell there (the same sum in the same order as
    /// [`super::coarse::Arguments::evaluate`], so the same value: the zeros add nothing), the
    /// others are summed over `z`.
    #[inline(always)]
    pub(super) fn arguments_beside(&self, z: &[f64], products: &[f64], start: &mut [f64]) {
        for (value, &cell) in start.iter_mut().zip(self.cells) {
            *value = products[cell];
        }
        for (&k, row) in self.reading.iter().zip(self.reading_rows.chunks_exact(z.len())) {
            start[k] = row.iter().zip(z).map(|(r, x)| r * x).sum();
        }
    }

    /// `J`, a bound of `‖D⁻¹ ẍ‖` anywhere on a whole step in this region, from its end: `ẍ(t)
    /// = e^{A (t - h)} ẍ(h)` (the inputs' second derivative is zero), so `‖D⁻¹ ẍ(t)‖ ≤ e^{ν (h
    /// - t)} ‖D⁻¹ ẍ(h)‖`, the bound of the module's documentation run backwards from the end;
    /// and `ẍ = A ẋ + B u̇` makes `‖D⁻¹ ẍ(h)‖ ≤ L ‖D⁻¹ ẋ(h)‖ + Σ_j ‖D⁻¹ B_j‖ |u̇_j|`. `ẋ(h)` is
    /// the end's velocities, `x[dof..]`, and its accelerations, which the step's products
    /// `ends` hold (to within their rounding, as every product here).
    #[inline(always)]
    pub(super) fn bound(&self, x: &[f64], ends: &[f64], du: Option<&[f64]>) -> f64 {
        let dof = self.accelerations.len();
        let (low, high) = self.inverse_scale.split_at(dof);
        let velocities = x[dof..2 * dof].iter().zip(low).map(|(v, d)| (v * d) * (v * d));
        let accelerations = self.accelerations.iter().zip(high).map(|(&k, d)| (ends[k] * d) * (ends[k] * d));
        let squares = velocities.chain(accelerations).sum::<f64>();
        let slopes = du.map_or(0.0, |du| self.slopes.iter().zip(du).map(|(c, d)| c * d.abs()).sum::<f64>());
        (self.lipschitz * squares.sqrt() + slopes) * self.rounding
    }

    /// The coarse test: whether every switch, of an argument `a` with its values `start` at
    /// a piece's start and in `ends` at its end, is at least its reach `r` times `j` (see
    /// [`Parts::bound`]) at both.
    #[inline(always)]
    pub(super) fn inside(&self, start: &[f64], ends: &[f64], j: f64) -> bool {
        let data = self.low.iter().zip(self.high).zip(self.reach).zip(start).zip(self.cells);
        data.fold(true, |inside, ((((&low, &high), &r), &a0), &cell)| {
            let a1 = ends[cell];
            // The lesser and the greater, a NaN in either place (a comparison with it is
            // false), where a test below fails it.
            let (least, most) = if a0 < a1 { (a0, a1) } else { (a1, a0) };
            let need = r * j;
            inside & (least - low >= need) & (high - most >= need)
        })
    }
}

/// [`Piecewise::whole_step`] after its step size was found to be the recent one's.
pub(super) type WholeStep = fn(&mut Piecewise, &mut [f64], Option<&[f64]>, f64, &mut [[f64; LANES]]) -> bool;

/// The whole step for the sizes of `sizes` and a step whose products have `rows` rows, and
/// whether it is a fixed-size one: for the example models' sizes (a test keeps the list
/// complete), else the one that reads them.
pub(super) fn chosen(sizes: Sizes, rows: usize) -> (WholeStep, bool) {
    macro_rules! fixed {
        ($(($n:literal, $m:literal, $d:literal, $k:literal, $r:literal; $p:literal, $c:literal, $q:literal, $e:literal)),*) => {
            match (sizes.states, sizes.inputs, sizes.dof, sizes.arguments, sizes.reading, rows) {
                $(($n, $m, $d, $k, $r, $e) => (fixed::<$n, $m, $d, $k, $r, $p, $c, $q, $e>, true),)*
                _ => (read, false),
            }
        };
    }
    fixed!((4, 3, 2, 3, 1; 1, 8, 3, 10), (14, 12, 7, 8, 0; 4, 27, 11, 43))
}

/// The whole step for `N` states, `M` inputs, `D` coordinates, `K` arguments of which `R` read
/// inputs, with the step of [`fixed_step`] in `P` panels over `C` columns, then `E` rows in
/// `Q` panels.
fn fixed<
    const N: usize,
    const M: usize,
    const D: usize,
    const K: usize,
    const R: usize,
    const P: usize,
    const C: usize,
    const Q: usize,
    const E: usize,
>(
    p: &mut Piecewise,
    z: &mut [f64],
    du: Option<&[f64]>,
    h: f64,
    ends: &mut [[f64; LANES]],
) -> bool {
    let sizes = Sizes { states: N, inputs: M, dof: D, arguments: K, reading: R };
    take(p, z, du, h, ends, sizes, |d, w, slopes, _, then| fixed_step::<P, N, C, Q, E>(d, w, slopes, then))
}

fn read(p: &mut Piecewise, z: &mut [f64], du: Option<&[f64]>, h: f64, ends: &mut [[f64; LANES]]) -> bool {
    let sizes = p.sizes;
    take(p, z, du, h, ends, sizes, Discrete::advance)
}

/// The step, where the coarse bound of [`Parts::reach`] proves it whole (else `z` is
/// unchanged, and `ends` may have been written): see [`Piecewise::whole_step`].
#[inline(always)]
fn take(
    p: &mut Piecewise,
    z: &mut [f64],
    du: Option<&[f64]>,
    h: f64,
    ends: &mut [[f64; LANES]],
    sizes: Sizes,
    advance: impl Fn(&Discrete, &mut [f64], Option<&[f64]>, &mut [[f64; LANES]], Option<Then>) -> bool,
) -> bool {
    let Some(recent) = &p.recent else { return false };
    let (n, m) = (sizes.states, sizes.inputs);
    let (system, piece) = (&*recent.system, &*recent.piece);
    let Some(packed) = &piece.packed else { return false };
    let parts = packed.parts(sizes);
    let z = &mut z[..n + m];
    let w = &mut p.w[..n + 2 * m + 1];
    let start = &mut p.arguments_at_start[..sizes.arguments];
    // After a step the products hold most of the arguments at its end, which is this
    // step's start where nothing but the inputs moved since (see [`Piecewise::state_set`]).
    let beside = std::mem::take(&mut p.ends_at_w);
    w[n..n + m].copy_from_slice(&z[n..]);
    if beside {
        parts.arguments_beside(z, ends.as_flattened(), start);
    } else {
        w[..n].copy_from_slice(&z[..n]);
        system.arguments.evaluate(w, start);
    }
    let slopes = &mut p.slopes[..m + 1];
    if let Some(du) = du {
        slopes[..m].copy_from_slice(&du[..m]);
    }
    // With the inputs held, the ends at the new state come with the step.
    let then = du.is_none().then_some((&system.ends, &mut *ends));
    if !advance(&piece.discrete, w, du.is_some().then_some(slopes), &mut p.scratch, then) {
        return false;
    }
    if let Some(du) = du {
        for i in 0..m {
            w[n + i] = z[n + i] + du[i] * h;
        }
        system.ends.multiply(w, ends, false);
    }
    let ends = ends.as_flattened();
    if !parts.inside(start, ends, parts.bound(w, ends, du)) {
        return false;
    }
    z[..n].copy_from_slice(&w[..n]);
    if du.is_some() {
        z[n..].copy_from_slice(&w[n..n + m]);
    }
    p.ends_at_w = true;
    true
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::{chosen, read};
    use crate::engine::LANES;
    use crate::model::Model;
    use crate::piecewise::Piecewise;

    fn examples() -> Vec<Arc<Model>> {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
        let mut models = Vec::new();
        for entry in std::fs::read_dir(folder).expect("the example models") {
            let path = entry.expect("an example model").path();
            let text = std::fs::read_to_string(&path).expect("an example model file");
            let name = path.file_stem().and_then(|s| s.to_str()).expect("a file name");
            let model = crate::models::parse(name, &text).expect("a valid model file");
            if !model.is_linear() {
                models.push(Arc::new(model));
            }
        }
        models
    }

    /// Every nonlinear example model's whole step is a fixed-size one: a size missing from
    /// [`chosen`]'s list would fall back to the code that reads its lengths (the same
    /// results, at several times the test's cost).
    #[test]
    fn the_example_models_take_whole_steps_with_fixed_size_code() {
        let models = examples();
        assert!(models.len() >= 2, "the nonlinear example models");
        for model in models {
            let p = Piecewise::new(&model, &model.defaults()).expect("a nonlinear model");
            let rows = p.products.len() + p.hidden_arguments.len();
            assert!(chosen(p.sizes, rows).1, "{}: no fixed-size whole step for {:?}, {rows} rows", model.name, p.sizes);
        }
    }

    /// The fixed-size whole step takes the steps the one that reads its lengths takes, with
    /// the same states and products bit for bit: over a kerb under every wheel (dampers, bump
    /// stops and contacts move), the road held and sloped in turn, and the state set from
    /// outside now and then (the arguments then summed afresh).
    #[test]
    fn the_fixed_size_whole_step_is_the_one_that_reads_its_lengths_bit_for_bit() {
        for model in examples() {
            let fixed = Piecewise::new(&model, &model.defaults()).expect("a nonlinear model");
            let mut reading = fixed.clone();
            reading.whole = read;
            let (n, m) = (fixed.states, fixed.inputs);
            let mut runs = [fixed, reading].map(|p| {
                let ends = vec![[0.0; LANES]; p.ends_len() / LANES];
                (p, vec![0.0; n + m], ends)
            });
            let mut whole = 0;
            for k in 0..600 {
                let rising = if (100..300).contains(&k) { 0.5 } else { 0.0 };
                let slope: Vec<f64> =
                    model.inputs.iter().map(|i| if i.name.ends_with("road.z") && k % 2 == 0 { rising } else { 0.0 }).collect();
                let sloped = slope.iter().any(|d| *d != 0.0);
                let mut taken = [false; 2];
                for ((p, z, ends), taken) in runs.iter_mut().zip(&mut taken) {
                    for (i, input) in model.inputs.iter().enumerate() {
                        if input.name.ends_with("road.v") {
                            z[n + i] = rising;
                        }
                    }
                    if k % 7 == 3 {
                        p.state_set();
                    }
                    *taken = p.whole_step(z, sloped.then_some(&slope), 1e-3, ends);
                    if !*taken {
                        p.step(z, &slope, 1e-3, ends).expect("a step");
                    }
                }
                let [(_, z0, e0), (_, z1, e1)] = &runs;
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(taken[0], taken[1], "{}: step {k} whole in one only", model.name);
                assert_eq!(bits(z0), bits(z1), "{}: the states after step {k}", model.name);
                assert_eq!(bits(e0.as_flattened()), bits(e1.as_flattened()), "{}: the products after step {k}", model.name);
                whole += usize::from(taken[0]);
            }
            assert!((100..590).contains(&whole), "{}: {whole} of 600 steps whole", model.name);
        }
    }
}
