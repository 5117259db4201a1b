//! The road's transfer functions at many frequencies, each in O(n²): `A` balanced (an exact
//! diagonal similarity by powers of two) and reduced once to Hessenberg form `A = Q H Qᵀ`, so
//! that `(iω − H) X = Qᵀ B` is one elimination down a single subdiagonal and one triangular
//! solve per column, in place of a dense LU of `iω − A` (Laub, "Efficient multivariable
//! frequency response computations", IEEE Trans. Automatic Control 26 (1981) 407–408). The
//! orthogonal reduction and the partially pivoted elimination are backward stable, as the
//! dense LU is.

use nalgebra::{Complex, DMatrix};

use crate::assembly::StateSpace;
use crate::engine::balancing::balance;

pub(super) struct Resolvent {
    /// `Q D⁻¹ A D Qᵀ`, upper Hessenberg, row-major.
    h: Vec<f64>,
    n: usize,
    /// Per column (a group of roads summed), `Qᵀ D⁻¹ B_z` and `Qᵀ D⁻¹ B_v`, row-major `n ×
    /// width`, the `k` columns padded with zeros to whole lanes.
    bz: Vec<f64>,
    bv: Vec<f64>,
    k: usize,
    width: usize,
    /// `C D Q` row-major, and the feedthroughs `D_z`, `D_v` per column.
    c: Vec<f64>,
    dz: DMatrix<f64>,
    dv: DMatrix<f64>,
}

impl Resolvent {
    /// `columns` lists, per column, the `(elevation, velocity)` input pairs whose sum it is.
    pub(super) fn new(ss: &StateSpace, columns: &[Vec<(usize, usize)>]) -> Resolvent {
        let n = ss.a.nrows();
        let k = columns.len();
        let (balanced, scale) = balance(&ss.a);
        let (q, h) = balanced.hessenberg().unpack();
        let (mut bz, mut bv) = (DMatrix::zeros(n, k), DMatrix::zeros(n, k));
        let (mut dz, mut dv) = (DMatrix::zeros(ss.c.nrows(), k), DMatrix::zeros(ss.c.nrows(), k));
        for (column, inputs) in columns.iter().enumerate() {
            for &(z, v) in inputs {
                for i in 0..n {
                    bz[(i, column)] += ss.b[(i, z)] / scale[i];
                    bv[(i, column)] += ss.b[(i, v)] / scale[i];
                }
                let mut dzk = dz.column_mut(column);
                dzk += ss.d.column(z);
                let mut dvk = dv.column_mut(column);
                dvk += ss.d.column(v);
            }
        }
        let row_major = |m: &DMatrix<f64>| m.transpose().as_slice().to_vec();
        let c = DMatrix::from_fn(ss.c.nrows(), n, |i, j| ss.c[(i, j)] * scale[j]) * &q;
        let width = k.div_ceil(LANES) * LANES;
        let padded = |m: DMatrix<f64>| row_major(&m.resize_horizontally(width, 0.0));
        let (bz, bv) = (padded(q.transpose() * bz), padded(q.transpose() * bv));
        Resolvent { h: row_major(&h), n, bz, bv, k, width, c: row_major(&c), dz, dv }
    }

    /// Per row of `rows` (outputs) and column, `C (iω − A)⁻¹ (B_z / (iω) + B_v) + D_z / (iω) +
    /// D_v` at `omega > 0`: the response to the columns' road velocity, whose integral is the
    /// elevation. Row-major, `rows.len() × k`; NaN where `iω − A` is singular.
    pub(super) fn at(&self, rows: &[usize], omega: f64) -> Vec<Complex<f64>> {
        let (n, k, width) = (self.n, self.k, self.width);
        // iω − H row-major, real and imaginary parts apart; below the subdiagonal stays zero.
        // The right-hand sides row-major too, `width` columns (k padded with zeros to lanes of
        // LANES): every inner loop is then a fixed run of LANES reals, which the compiler
        // vectorizes.
        let mut mr: Vec<f64> = self.h.iter().map(|h| -h).collect();
        let mut mi = vec![0.0; n * n];
        (0..n).for_each(|i| mi[i * n + i] = omega);
        // B_z / (iω) + B_v.
        let mut xr = self.bv.clone();
        let mut xi: Vec<f64> = self.bz.iter().map(|z| -z / omega).collect();
        for j in 0..n.saturating_sub(1) {
            let (mut pivot, mut below) = ((mr[j * n + j], mi[j * n + j]), (mr[(j + 1) * n + j], mi[(j + 1) * n + j]));
            if below.0 * below.0 + below.1 * below.1 > pivot.0 * pivot.0 + pivot.1 * pivot.1 {
                swap_rows(&mut mr, n, j, j);
                swap_rows(&mut mi, n, j, j);
                swap_rows(&mut xr, width, j, 0);
                swap_rows(&mut xi, width, j, 0);
                (pivot, below) = (below, pivot);
            }
            let ((pr, pi), (qr, qi)) = (pivot, below);
            if qr == 0.0 && qi == 0.0 {
                continue;
            }
            let factor = divide(qr, qi, pr, pi);
            mr[(j + 1) * n + j] = 0.0;
            mi[(j + 1) * n + j] = 0.0;
            subtract_multiple(&mut mr, &mut mi, n, j, j + 1, factor);
            subtract_multiple(&mut xr, &mut xi, width, j, 0, factor);
        }
        for i in (0..n).rev() {
            let (head_r, solved_r) = xr.split_at_mut((i + 1) * width);
            let (head_i, solved_i) = xi.split_at_mut((i + 1) * width);
            let (pr, pi) = (mr[i * n + i], mi[i * n + i]);
            let (rr, ri) = if pr == 0.0 && pi == 0.0 { (f64::NAN, f64::NAN) } else { divide(1.0, 0.0, pr, pi) };
            for (block, (sr, si)) in
                head_r[i * width..].chunks_exact_mut(LANES).zip(head_i[i * width..].chunks_exact_mut(LANES)).enumerate()
            {
                let (mut accr, mut acci) = (lanes(sr), lanes(si));
                for (j, (yr, yi)) in (i + 1..n).zip(solved_r.chunks_exact(width).zip(solved_i.chunks_exact(width))) {
                    let (ar, ai) = (mr[i * n + j], mi[i * n + j]);
                    let (yr, yi) = (lanes(&yr[block * LANES..]), lanes(&yi[block * LANES..]));
                    for l in 0..LANES {
                        accr[l] -= ar * yr[l] - ai * yi[l];
                        acci[l] -= ar * yi[l] + ai * yr[l];
                    }
                }
                for l in 0..LANES {
                    sr[l] = accr[l] * rr - acci[l] * ri;
                    si[l] = accr[l] * ri + acci[l] * rr;
                }
            }
        }
        let mut out = Vec::with_capacity(rows.len() * k);
        for &row in rows {
            let c = &self.c[row * n..(row + 1) * n];
            for block in 0..width / LANES {
                let (mut yr, mut yi) = ([0.0; LANES], [0.0; LANES]);
                for (i, &ci) in c.iter().enumerate() {
                    let at = i * width + block * LANES;
                    let (sr, si) = (lanes(&xr[at..]), lanes(&xi[at..]));
                    for l in 0..LANES {
                        yr[l] += ci * sr[l];
                        yi[l] += ci * si[l];
                    }
                }
                for l in 0..LANES.min(k - block * LANES) {
                    let column = block * LANES + l;
                    // D_z / (iω) + D_v.
                    out.push(Complex::new(yr[l] + self.dv[(row, column)], yi[l] - self.dz[(row, column)] / omega));
                }
            }
        }
        out
    }
}

/// The run of reals the inner loops work on.
const LANES: usize = 4;

#[inline]
fn lanes(run: &[f64]) -> [f64; LANES] {
    run[..LANES].try_into().expect("a run of LANES")
}

/// Rows `j` and `j + 1` of a row-major matrix with `width` columns swapped from column `from`
/// on (before it both are zero).
#[inline]
fn swap_rows(m: &mut [f64], width: usize, j: usize, from: usize) {
    let (top, below) = m[j * width..(j + 2) * width].split_at_mut(width);
    top[from..].swap_with_slice(&mut below[from..]);
}

/// Row `j + 1` less `f` times row `j` from column `from` on, of the complex matrix `(re, im)`
/// with `width` columns.
#[inline]
fn subtract_multiple(re: &mut [f64], im: &mut [f64], width: usize, j: usize, from: usize, (fr, fi): (f64, f64)) {
    let (top_r, below_r) = re[j * width..(j + 2) * width].split_at_mut(width);
    let (top_i, below_i) = im[j * width..(j + 2) * width].split_at_mut(width);
    for (((br, bi), &tr), &ti) in below_r[from..].iter_mut().zip(&mut below_i[from..]).zip(&top_r[from..]).zip(&top_i[from..]) {
        *br -= fr * tr - fi * ti;
        *bi -= fr * ti + fi * tr;
    }
}

/// `(a + ib) / (c + id)`, as `num_complex` divides (Smith's scaling is not needed: the
/// matrices are balanced).
#[inline]
fn divide(a: f64, b: f64, c: f64, d: f64) -> (f64, f64) {
    let q = Complex::new(a, b) / Complex::new(c, d);
    (q.re, q.im)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::InputKind;

    /// Against the dense LU of `iω − A` in complex arithmetic, on every shipped model, each
    /// road a column, from far below to far above its modes. Both solves are backward stable,
    /// so they differ by at most a few `n ε κ` of the size of the terms summed (`‖c‖ ‖x‖`:
    /// the orthogonal reduction sums in other coordinates), `κ` the condition number of `iω −
    /// A` (from its singular values).
    #[test]
    fn the_hessenberg_solve_is_the_dense_solve() {
        for model in crate::models::all() {
            let parameters = model.defaults();
            let ss = StateSpace::new(&model, &parameters);
            let n = ss.a.nrows();
            let roads: Vec<(usize, usize)> = (0..model.roads.len())
                .map(|r| (model.input(InputKind::RoadElevation(r)), model.input(InputKind::RoadVelocity(r))))
                .collect();
            let columns: Vec<Vec<(usize, usize)>> = roads.iter().map(|&road| vec![road]).collect();
            let resolvent = Resolvent::new(&ss, &columns);
            let outputs: Vec<usize> = (0..ss.c.nrows()).collect();
            for omega in [1e-3, 0.3, 2.0, 7.5, 40.0, 300.0, 1e4] {
                let s = Complex::new(0.0, omega);
                let shifted = DMatrix::from_fn(n, n, |i, j| if i == j { s } else { Complex::new(0.0, 0.0) } - ss.a[(i, j)]);
                let singular = shifted.clone().svd(false, false).singular_values;
                let kappa = singular.max() / singular.min();
                let rhs = DMatrix::from_fn(n, roads.len(), |i, r| ss.b[(i, roads[r].0)] / s + ss.b[(i, roads[r].1)]);
                let x = shifted.lu().solve(&rhs).expect("iω − A is regular off the axis' poles");
                let dense = ss.c.map(|v| Complex::new(v, 0.0)) * &x;
                let fast = resolvent.at(&outputs, omega);
                for (o, &output) in outputs.iter().enumerate() {
                    let expected: Vec<Complex<f64>> = (0..roads.len())
                        .map(|r| dense[(output, r)] + ss.d[(output, roads[r].0)] / s + ss.d[(output, roads[r].1)])
                        .collect();
                    // The terms summed, whose roundoff both keep: the elevation's 1/(iω) and
                    // its feedthrough cancel where an output follows the road slowly.
                    let size = (0..roads.len())
                        .map(|r| {
                            let through = ss.d[(output, roads[r].0)].abs() / omega + ss.d[(output, roads[r].1)].abs();
                            through + ss.c.row(output).norm() * x.column(r).norm()
                        })
                        .fold(0.0, f64::max);
                    for (r, e) in expected.iter().enumerate() {
                        let got = fast[o * roads.len() + r];
                        let bound = 8.0 * n as f64 * f64::EPSILON * kappa * size;
                        assert!((got - e).norm() <= bound, "{} at {omega} rad/s, output {output}, road {r}: {got} vs {e}", model.name);
                    }
                }
            }
        }
    }
}
