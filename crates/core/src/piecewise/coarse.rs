//! What the coarse test of a whole step (see [`super::whole`]) is made of: the switches'
//! arguments, the intervals a region keeps them in, and what its bound of `‖D⁻¹ ẍ‖` over the
//! step needs of a region's system.

use nalgebra::DMatrix;

use super::ROUNDOFF;
use super::regions::{Law, Part};
use crate::model::Curve;

/// The switching functions' arguments (a law's extension, extension rate or contact force,
/// without its constant) and the intervals the region keeps them in: the coarse test's data.
/// At a step's end the products hold the arguments (see [`Piecewise::argument_cells`]); at
/// its start they are summed from their rows' nonzero entries: a law reads a few coordinates,
/// so that costs a fraction of a product of their rows.
#[derive(Debug, Default)]
pub(super) struct Arguments {
    /// `(index into w, entry)`, argument by argument, in the order of `w = [x, u, 1]`.
    entries: Vec<(usize, f64)>,
    /// Where each argument's entries end.
    ends: Vec<usize>,
    /// The arguments whose laws read an input (the same in every region): the others are the
    /// state's alone.
    pub(super) reading: Vec<usize>,
    /// Their rows over `z = [x, u]`, one after another: the whole step's sums (see
    /// [`super::whole::Packed`]), whose lengths do not hang on the entries (the zeros add
    /// nothing).
    pub(super) reading_rows: Vec<f64>,
    /// Per argument `a`: `[low, high]` such that its switches are `a - low` and `high - a`
    /// (the same values as their rows' products), infinite where no switch bounds it.
    pub(super) bounds: Vec<(f64, f64)>,
    /// Per argument: `‖D g‖` for the state part `g` of its row, both its switches' weight.
    pub(super) weights: Vec<f64>,
}

impl Arguments {
    /// Adds an argument with `row` over `w = [x, u, 1]`, of a law that reads the inputs if
    /// `reads` (then `row` is zero from `columns` on), its interval unbounded, its weight
    /// `weight`.
    pub(super) fn push(&mut self, row: &[f64], reads: Option<usize>, weight: f64) {
        if let Some(columns) = reads {
            self.reading.push(self.ends.len());
            self.reading_rows.extend_from_slice(&row[..columns]);
        }
        self.entries.extend(row.iter().copied().enumerate().filter(|(_, x)| *x != 0.0));
        self.ends.push(self.entries.len());
        self.bounds.push((f64::NEG_INFINITY, f64::INFINITY));
        self.weights.push(weight);
    }

    /// Each argument at `w` into `values`: the dense row's sum, the zeros apart.
    #[inline]
    pub(super) fn evaluate(&self, w: &[f64], values: &mut [f64]) {
        let mut start = 0;
        for (value, &end) in values.iter_mut().zip(&self.ends) {
            *value = self.entries[start..end].iter().map(|&(j, x)| x * w[j]).sum();
            start = end;
        }
    }

    /// Argument `k`'s row, `columns` long.
    #[cfg(test)]
    fn row(&self, k: usize, columns: usize) -> Vec<f64> {
        let start = if k == 0 { 0 } else { self.ends[k - 1] };
        let mut row = vec![0.0; columns];
        self.entries[start..self.ends[k]].iter().for_each(|&(j, x)| row[j] = x);
        row
    }
}

/// What the coarse bound needs of a region's system.
#[derive(Debug)]
pub(super) struct Coarse {
    /// `1 / d_i` per state.
    pub(super) inverse_scale: Vec<f64>,
    /// `L ≥ ‖D⁻¹ A D‖₂`.
    pub(super) lipschitz: f64,
    /// `‖D⁻¹ B_j‖` per input.
    pub(super) slopes: Vec<f64>,
    /// `1 +` a bound of the relative roundoff of [`super::whole::Parts::bound`]'s sums,
    /// square root and products.
    pub(super) rounding: f64,
}

impl Coarse {
    pub(super) fn new(balanced: &DMatrix<f64>, b: &DMatrix<f64>, scale: &[f64]) -> Coarse {
        let (n, m) = (b.nrows(), b.ncols() - 1);
        // The largest singular value is computed to within a few ε ‖·‖_F; the Frobenius norm
        // bounds it where the SVD does not converge.
        let frobenius = balanced.norm();
        let spectral = balanced
            .clone()
            .try_svd(false, false, f64::EPSILON, 1000)
            .map(|svd| svd.singular_values.max() + 64.0 * n as f64 * f64::EPSILON * frobenius);
        let lipschitz = spectral.map_or(frobenius, |s| s.min(frobenius)) * (1.0 + 1e-12);
        let slopes = (0..m).map(|j| (0..n).map(|i| (b[(i, j)] / scale[i]).powi(2)).sum::<f64>().sqrt() * (1.0 + 1e-12)).collect();
        let rounding = 1.0 + ROUNDOFF * (n + m + 4) as f64;
        Coarse { inverse_scale: scale.iter().map(|d| 1.0 / d).collect(), lipschitz, slopes, rounding }
    }
}

/// The switches' arguments, in the order of every region's [`Arguments`]: per law, its
/// extension where its stiffness has breakpoints, its extension rate where its damping has,
/// its contact force where it can lift off.
pub(super) fn argument_parts(laws: &[Law]) -> impl Iterator<Item = (usize, Part)> + '_ {
    laws.iter().enumerate().flat_map(|(l, law)| {
        let kinked = |c: Option<&Curve>| c.is_some_and(|c| !c.breakpoints.is_empty());
        [
            kinked(Some(&law.stiffness)).then_some((l, Part::Stiffness)),
            kinked(law.damping.as_ref()).then_some((l, Part::Damping)),
            law.static_load.is_some().then_some((l, Part::Contact)),
        ]
        .into_iter()
        .flatten()
    })
}

/// Where each of the switches' arguments is in a step's products: at its output's place where
/// `outputs` has one, else in a row of its own from `first_own` on; and which of them have
/// rows of their own.
pub(super) fn cells(outputs: &[Option<usize>], first_own: usize) -> (Vec<usize>, Vec<usize>) {
    let own: Vec<usize> = (0..outputs.len()).filter(|&k| outputs[k].is_none()).collect();
    let mut own_row = first_own;
    let cells = outputs
        .iter()
        .map(|o| {
            o.unwrap_or_else(|| {
                own_row += 1;
                own_row - 1
            })
        })
        .collect();
    (cells, own)
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use crate::engine::LANES;
    use crate::piecewise::Piecewise;

    /// What the coarse test reads at a step's end, from an output or a row of its own, is each
    /// argument's row, entry for entry, in every region the example models step through.
    #[test]
    fn the_products_hold_the_arguments_row_for_row() {
        let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples/models");
        for name in ["QuarterCarNonlinear", "FullCarNonlinear"] {
            let text = std::fs::read_to_string(folder.join(format!("{name}.toml"))).expect("an example model file");
            let model = Arc::new(crate::models::parse(name, &text).expect("a valid model file"));
            let mut p = Piecewise::new(&model, &model.defaults()).expect("a nonlinear model");
            let (n, m) = (p.states, p.inputs);
            // A kerb under every wheel, rising over 0.2 s: dampers, bump stops and contacts move.
            let mut z = vec![0.0; n + m];
            let mut ends = vec![[0.0; LANES]; p.ends_len() / LANES];
            let mut regions = std::collections::BTreeSet::new();
            for k in 0..400 {
                let rising = if k < 200 { 0.5 } else { 0.0 };
                let slope: Vec<f64> = model.inputs.iter().map(|i| if i.name.ends_with("road.z") { rising } else { 0.0 }).collect();
                for (i, input) in model.inputs.iter().enumerate() {
                    if input.name.ends_with("road.v") {
                        z[n + i] = rising;
                    }
                }
                let sloped = slope.iter().any(|d| *d != 0.0);
                if !p.whole_step(&mut z, sloped.then_some(&slope), 1e-3, &mut ends) {
                    p.step(&mut z, &slope, 1e-3, &mut ends).expect("a step");
                }
                regions.insert(p.region().clone());
                let system = p.here().expect("the present region's system");
                let products = system.ends.to_matrix();
                for (k, &cell) in p.argument_cells.iter().enumerate() {
                    let row = system.arguments.row(k, products.ncols());
                    assert!(products.row(cell).iter().eq(&row), "{name}: argument {k} in region {:?}", p.region());
                }
                // The next step's start, the inputs moved: its arguments read beside the
                // products are the rows' sums, bit for bit.
                let mut w = p.w.clone();
                w[n..n + m].iter_mut().for_each(|u| *u += 0.37);
                let (mut beside, mut summed) = (vec![0.0; p.argument_cells.len()], vec![0.0; p.argument_cells.len()]);
                let packed = p.recent.as_ref().and_then(|r| r.piece.packed.as_ref()).expect("the recent piece's packed data");
                packed.parts(p.sizes).arguments_beside(&w[..n + m], ends.as_flattened(), &mut beside);
                system.arguments.evaluate(&w, &mut summed);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&beside), bits(&summed), "{name} in region {:?}", p.region());
            }
            assert!(regions.len() > 3, "{name}: the kerb moves the model through {} regions only", regions.len());
        }
    }
}
