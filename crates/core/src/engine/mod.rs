//! Exact discretization of a linear state-space system by the matrix exponential, and the
//! per-step-size cache that keeps it off the stepping path; the numerics it rests on (the
//! exponential, balancing, the Lyapunov equation) are in the submodules.

use nalgebra::DMatrix;

use crate::error::{Error, Result};
use exponential::exponential;

pub(crate) mod balancing;
mod exponential;
pub mod lyapunov;

/// Rows are handled four at a time: two SSE2 registers per broadcast of a vector entry (with
/// panels of two, the width of one register, each entry is broadcast twice as often).
pub const LANES: usize = 4;

/// A dense matrix in panels of [`LANES`] rows, each panel stored column by column: `M v` is then
/// a run of independent four-wide multiply-adds over the columns, with no bookkeeping inside,
/// which the compiler vectorizes for any size (a row-by-row dot product would be a serial
/// chain, and generic loops over a handful of rows cost more in overhead than in arithmetic).
#[derive(Clone, Debug)]
pub struct Panels {
    rows: usize,
    columns: usize,
    /// `data[p * columns + j]` holds rows `4p .. 4p + 4` of column `j`, zero-padded.
    data: Vec<[f64; LANES]>,
    /// The product for this size, chosen once: a fixed-size one where the size is one the
    /// models have, else the generic one.
    kernel: Kernel,
    #[cfg(test)]
    fixed: bool,
}

/// `out = M v` (with `add`, `out += M v`) for the panels of `M`.
type Kernel = fn(&Panels, &[f64], &mut [[f64; LANES]], bool);

/// Panels needed for `rows` rows.
pub fn panels_for(rows: usize) -> usize {
    rows.div_ceil(LANES)
}

/// One panel's share of `M v` in its first `W` rows (`W` = [`LANES`], or 2 where the rest is
/// padding: one SSE2 register instead of two): every kernel's arithmetic, in the same order,
/// so that the fixed-size kernels give the generic one's results bit for bit. The sum starts
/// from the first column's term, not from zero: `0 + t` is an addition in the dependency chain.
#[inline(always)]
fn panel_product<const W: usize>(panel: &[[f64; LANES]], v: &[f64], accumulator: &mut [f64; LANES], add: bool) {
    let head = |column: &[f64; LANES]| -> [f64; W] { std::array::from_fn(|r| column[r]) };
    let mut terms = panel.iter().zip(v).map(|(column, &vj)| head(column).map(|m| m * vj));
    let mut sum = match (add, terms.next()) {
        (true, Some(first)) => std::array::from_fn(|r| accumulator[r] + first[r]),
        (true, None) => head(accumulator),
        (false, first) => first.unwrap_or([0.0; W]),
    };
    for term in terms {
        for r in 0..W {
            sum[r] += term[r];
        }
    }
    accumulator[..W].copy_from_slice(&sum);
}

fn generic_kernel(m: &Panels, v: &[f64], out: &mut [[f64; LANES]], add: bool) {
    let v = &v[..m.columns];
    // Panel by index, not by chunks_exact: that would divide to count the chunks.
    for (p, accumulator) in out.iter_mut().enumerate().take(panels_for(m.rows)) {
        panel_product::<LANES>(&m.data[p * m.columns..(p + 1) * m.columns], v, accumulator, add);
    }
}

/// The kernel for `ROWS` rows in `P` panels over `C` columns: the loops unrolled, the lengths
/// checked once, two padding rows of the last panel skipped.
fn fixed_kernel<const P: usize, const ROWS: usize, const C: usize>(m: &Panels, v: &[f64], out: &mut [[f64; LANES]], add: bool) {
    let Some(out) = out.first_chunk_mut::<P>() else { unreachable!("a kernel is called with the outputs of its matrix's size") };
    fixed_product::<P, ROWS, C>(m, v, out, add);
}

#[inline(always)]
fn fixed_product<const P: usize, const ROWS: usize, const C: usize>(m: &Panels, v: &[f64], out: &mut [[f64; LANES]; P], add: bool) {
    let (data, _) = m.data.as_chunks::<C>();
    let (Ok(data), Some(v)) = (<&[[[f64; LANES]; C]; P]>::try_from(data), v.first_chunk::<C>()) else {
        unreachable!("a kernel is chosen for its matrix's size and called with vectors of that size")
    };
    let (last, full) = out.split_last_mut().expect("a matrix has rows");
    for (panel, accumulator) in data.iter().zip(full) {
        panel_product::<LANES>(panel, v, accumulator, add);
    }
    if ROWS - LANES * (P - 1) <= 2 {
        panel_product::<2>(&data[P - 1], v, last, add);
    } else {
        panel_product::<LANES>(&data[P - 1], v, last, add);
    }
}

/// The kernel for `rows` rows of `columns` columns, and whether it is a fixed-size one. The
/// fixed sizes are those of the shipped and example models' `[Φ | Γ]`, `[A | B]`, `S` and
/// output rows over `z = [x, u]` (a test keeps the list complete); any other model file gets
/// the generic kernel, with the same results.
fn kernel(rows: usize, columns: usize) -> (Kernel, bool) {
    macro_rules! fixed {
        ($(($p:literal, $r:literal, $c:literal)),*) => {
            match (rows, columns) {
                $(($r, $c) => (fixed_kernel::<$p, $r, $c>, true),)*
                _ => (generic_kernel, false),
            }
        };
    }
    fixed!(
        (1, 2, 3),
        (1, 2, 5),
        (1, 3, 5),
        (1, 4, 3),
        (1, 4, 4),
        (1, 4, 7),
        (1, 4, 8),
        (1, 4, 11),
        (2, 6, 3),
        (2, 6, 7),
        (2, 6, 9),
        (2, 7, 7),
        (2, 8, 6),
        (2, 8, 9),
        (2, 8, 14),
        (3, 10, 8),
        (3, 10, 9),
        (3, 10, 19),
        (4, 14, 12),
        (4, 14, 13),
        (4, 14, 26),
        (4, 14, 27),
        (4, 14, 39),
        (5, 18, 14),
        (5, 20, 19),
        (9, 35, 26),
        (11, 43, 27)
    )
}

impl Panels {
    pub fn new(m: nalgebra::DMatrixView<f64>) -> Panels {
        let (rows, columns) = m.shape();
        // Panel by panel, each column's LANES rows in one piece (a large model's outputs are
        // hundreds of rows over hundreds of columns, packed at every change of parameters).
        let mut data = Vec::with_capacity(panels_for(rows) * columns);
        for p in 0..panels_for(rows) {
            let (first, count) = (LANES * p, LANES.min(rows - LANES * p));
            for j in 0..columns {
                let mut lanes = [0.0; LANES];
                lanes[..count].iter_mut().zip(m.column(j).rows(first, count).iter()).for_each(|(l, v)| *l = *v);
                data.push(lanes);
            }
        }
        let (kernel, _fixed) = kernel(rows, columns);
        Panels {
            rows,
            columns,
            data,
            kernel,
            #[cfg(test)]
            fixed: _fixed,
        }
    }

    /// `out = M v` (with `add`, `out += M v`), `out` holding the rows in panels.
    #[inline(always)]
    pub fn multiply(&self, v: &[f64], out: &mut [[f64; LANES]], add: bool) {
        (self.kernel)(self, v, out, add);
    }

    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The same matrix with the generic kernel, to check the fixed-size ones against.
    #[cfg(test)]
    pub(crate) fn with_generic_kernel(&self) -> Panels {
        Panels { kernel: generic_kernel, fixed: false, ..self.clone() }
    }

    /// Whether the product runs a fixed-size kernel.
    #[cfg(test)]
    pub(crate) fn is_fixed_size(&self) -> bool {
        self.fixed
    }

    pub fn to_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_fn(self.rows, self.columns, |i, j| self.data[(i / LANES) * self.columns + j][i % LANES])
    }
}

/// The layout of the vector `z = [x, u]` that the products act on, so that one pass over `z`
/// serves both blocks of `[L | R]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub states: usize,
    pub inputs: usize,
}

impl Layout {
    #[allow(clippy::len_without_is_empty)]
    pub fn len(self) -> usize {
        self.states + self.inputs
    }

    /// `[L | R]`.
    pub fn widen(self, left: &DMatrix<f64>, right: &DMatrix<f64>) -> DMatrix<f64> {
        let mut wide = DMatrix::zeros(left.nrows(), self.len());
        wide.columns_mut(0, self.states).copy_from(left);
        wide.columns_mut(self.states, self.inputs).copy_from(right);
        wide
    }
}

/// `[L | R] z` for every row, computed for all rows at once when first asked for after `z` or
/// the matrices changed.
#[derive(Clone, Debug)]
pub struct Product {
    pub(crate) matrix: Panels,
    values: Vec<[f64; LANES]>,
    fresh: bool,
}

impl Product {
    pub fn new(layout: Layout, left: &DMatrix<f64>, right: &DMatrix<f64>) -> Product {
        Product {
            matrix: Panels::new(layout.widen(left, right).as_view()),
            values: vec![[0.0; LANES]; panels_for(left.nrows())],
            fresh: false,
        }
    }

    pub fn invalidate(&mut self) {
        self.fresh = false;
    }

    /// Row `i` of `[L | R] z`.
    #[inline(always)]
    pub fn row(&mut self, i: usize, z: &[f64]) -> f64 {
        if !self.fresh {
            self.refresh(z);
        }
        self.values[i / LANES][i % LANES]
    }

    #[inline(never)]
    fn refresh(&mut self, z: &[f64]) {
        self.matrix.multiply(z, &mut self.values, false);
        self.fresh = true;
    }
}

/// `x⁺ = Φ x + Γ u + S u̇`, exact for inputs that are constant (`u̇ = 0`, zero-order hold) or
/// linear (first-order hold) over the step.
#[derive(Clone, Debug)]
pub struct Discrete {
    /// `[Φ | Γ]` over `z` (see [`Layout`]).
    transition: Panels,
    /// `S = ∫₀ʰ e^{A(h-s)} B s ds`: the response to input slopes.
    slope: Panels,
    layout: Layout,
    /// The steps for this size, inputs held and sloped, chosen once (see
    /// [`Discrete::advance`]).
    advance: [Advance; 2],
    #[cfg(test)]
    fixed: bool,
}

/// Rows to multiply by `z` once the state has advanced, and where their products go.
pub type Then<'a> = (&'a Panels, &'a mut [[f64; LANES]]);

/// [`Discrete::advance`]'s work, with a scratch of the state's panels.
type Advance = fn(&Discrete, &mut [f64], Option<&[f64]>, &mut [[f64; LANES]], Option<Then>) -> bool;

fn generic_advance(d: &Discrete, z: &mut [f64], slopes: Option<&[f64]>, next: &mut [[f64; LANES]], then: Option<Then>) -> bool {
    d.transition.multiply(z, next, false);
    if let Some(du) = slopes {
        d.slope.multiply(du, next, true);
    }
    let next = &next.as_flattened()[..d.layout.states];
    let finite = next.iter().all(|x| x.is_finite());
    if finite {
        z[..next.len()].copy_from_slice(next);
        if let Some((rows, out)) = then {
            rows.multiply(z, out, false);
        }
    }
    finite
}

/// The step for `N` states in `P` panels over `C` columns of `z`, then `R` rows in `Q` panels:
/// the product, the check, the copy and the rows' product in one function of fixed sizes,
/// the next state and the broadcast entries of `z` in registers throughout. Its `SLOPED`
/// edition is the one [`Discrete::advance`] calls with slopes: with them held, the step makes
/// no call and needs no frame.
#[inline(always)]
fn fixed_advance<const SLOPED: bool, const P: usize, const N: usize, const C: usize, const Q: usize, const R: usize>(
    d: &Discrete,
    z: &mut [f64],
    slopes: Option<&[f64]>,
    _: &mut [[f64; LANES]],
    then: Option<Then>,
) -> bool {
    let mut next = [[0.0; LANES]; P];
    fixed_product::<P, N, C>(&d.transition, z, &mut next, false);
    if SLOPED && let Some(du) = slopes {
        d.slope.multiply(du, &mut next, true);
    }
    let next: [f64; N] = std::array::from_fn(|i| next[i / LANES][i % LANES]);
    let Some(x) = z.first_chunk_mut::<N>() else { unreachable!("a step is chosen for its system's size") };
    // Finite: a comparison that NaN fails, on the registers (is_finite goes through integers).
    if !next.iter().all(|v| v.abs() <= f64::MAX) {
        return false;
    }
    *x = next;
    if let Some((rows, out)) = then {
        let Some(out) = out.first_chunk_mut::<Q>() else { unreachable!("a step is chosen for its rows' size") };
        fixed_product::<Q, R, C>(rows, z, out, false);
    }
    true
}

/// [`Discrete::advance`] for a discretization of the sizes of [`fixed_advance`], called where
/// the caller's own code is of fixed sizes: inlined there, with no call through a pointer.
#[inline(always)]
pub(crate) fn fixed_step<const P: usize, const N: usize, const C: usize, const Q: usize, const R: usize>(
    d: &Discrete,
    z: &mut [f64],
    slopes: Option<&[f64]>,
    then: Option<Then>,
) -> bool {
    match slopes {
        None => fixed_advance::<false, P, N, C, Q, R>(d, z, None, &mut [], then),
        Some(_) => fixed_advance::<true, P, N, C, Q, R>(d, z, slopes, &mut [], then),
    }
}

/// The steps (inputs held, inputs sloped) for `states` states over `columns` columns of `z`,
/// then `rows` rows, and whether they are fixed-size ones: for the shipped and example models'
/// sizes (a test keeps the list complete), else the generic one, with the same results.
fn advance(states: usize, columns: usize, rows: usize) -> ([Advance; 2], bool) {
    macro_rules! fixed {
        ($(($p:literal, $n:literal, $c:literal, $q:literal, $r:literal)),*) => {
            match (states, columns, rows) {
                $(($n, $c, $r) => ([fixed_advance::<false, $p, $n, $c, $q, $r>, fixed_advance::<true, $p, $n, $c, $q, $r>], true),)*
                _ => ([generic_advance; 2], false),
            }
        };
    }
    fixed!(
        (1, 2, 5, 1, 3),
        (1, 4, 7, 2, 6),
        (1, 4, 7, 2, 7),
        (1, 4, 8, 3, 10),
        (2, 6, 9, 2, 8),
        (2, 8, 14, 5, 18),
        (3, 10, 19, 5, 20),
        (4, 14, 26, 9, 35),
        (4, 14, 27, 11, 43)
    )
}

impl Discrete {
    /// Van Loan's augmented-matrix method, with the input and its slope as extra states over
    /// the normalized step `τ = t / h`:
    /// `exp([[A h, B h, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γ, S / h], [0, I, I], [0, 0, I]]`.
    /// Fails, saying why, for a step size that is not finite and positive and where the
    /// exponential cannot be computed in double precision.
    /// `rows` is the number of rows the steps multiply by `z` afterwards (see
    /// [`Discrete::advance`]), for the choice of the step's code.
    pub fn try_new(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64, rows: usize) -> Result<Discrete> {
        // Comparisons that NaN fails.
        if !(h > 0.0 && h <= f64::MAX) {
            return Err(Error::Step(format!("the step size {h} is not a finite positive number")));
        }
        let n = a.nrows();
        let m = b.ncols();
        let mut augmented = DMatrix::zeros(n + 2 * m, n + 2 * m);
        augmented.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        augmented.view_mut((0, n), (n, m)).copy_from(&(b * h));
        augmented.view_mut((n, n + m), (m, m)).fill_with_identity();
        if !augmented.iter().all(|x| x.is_finite()) {
            return Err(Error::Step(format!("a step of {h:e} s is too long for this system: A h is not finite in double precision")));
        }
        let e = exponential(&augmented).map_err(|why| Error::Step(format!("the matrix exponential over a step of {h:e} s {why}")))?;
        let layout = Layout { states: n, inputs: m };
        let (advance, _fixed) = advance(n, layout.len(), rows);
        let (phi, gamma) = (e.view((0, 0), (n, n)).into_owned(), e.view((0, n), (n, m)).into_owned());
        let slope = e.view((0, n + m), (n, m)) * h;
        if !slope.iter().all(|x| x.is_finite()) {
            return Err(Error::Step(format!("the response to input slopes over a step of {h:e} s overflows double precision")));
        }
        Ok(Discrete {
            transition: Panels::new(layout.widen(&phi, &gamma).as_view()),
            slope: Panels::new(slope.as_view()),
            layout,
            advance,
            #[cfg(test)]
            fixed: _fixed,
        })
    }

    /// [`Discrete::try_new`] for a step known to be representable, whose steps multiply no
    /// rows afterwards.
    pub fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Discrete {
        Discrete::try_new(a, b, h, 0).unwrap_or_else(|why| panic!("{why}"))
    }

    /// `Φ` and `Γ` as matrices, for analysis.
    pub fn matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let wide = self.transition.to_matrix();
        let l = self.layout;
        (wide.columns(0, l.states).into_owned(), wide.columns(l.states, l.inputs).into_owned())
    }

    /// The same discretization with generic code throughout, to check the fixed-size code
    /// against.
    #[cfg(test)]
    pub(crate) fn with_generic_code(&self) -> Discrete {
        Discrete {
            transition: self.transition.with_generic_kernel(),
            slope: self.slope.with_generic_kernel(),
            advance: [generic_advance; 2],
            fixed: false,
            ..self.clone()
        }
    }

    /// Whether the step and both of its products run fixed-size code.
    #[cfg(test)]
    pub(crate) fn is_fixed_size(&self) -> bool {
        self.fixed && self.transition.is_fixed_size() && self.slope.is_fixed_size()
    }

    /// `S` as a matrix, for analysis.
    pub fn slope_matrix(&self) -> DMatrix<f64> {
        self.slope.to_matrix()
    }

    /// Replaces the state in `z = [x, u]` (see [`Layout`]) by `Φ x + Γ u`, plus `S u̇` when
    /// inputs have slopes, if that is finite, and then writes `M z` for the rows `M` of `then`
    /// (with the rows the discretization was made for: see [`Discrete::try_new`]); returns
    /// whether it was finite (else nothing is written). `scratch` holds the state's panels
    /// for sizes without a fixed-size step.
    #[inline]
    pub fn advance(&self, z: &mut [f64], slopes: Option<&[f64]>, scratch: &mut [[f64; LANES]], then: Option<Then>) -> bool {
        self.advance[usize::from(slopes.is_some())](self, z, slopes, scratch, then)
    }
}

/// Discretizations for the step sizes in use, most recent first. A master that alternates a
/// few step sizes (variable steps, a shortened last step) never recomputes an exponential.
#[derive(Clone, Debug, Default)]
pub struct StepCache {
    entries: Vec<(u64, Discrete)>,
}

impl StepCache {
    const CAPACITY: usize = 8;

    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// The discretization for step `h` if it is the most recent one: what a master that keeps
    /// its step size asks for.
    #[inline(always)]
    pub fn recent(&self, h: f64) -> Option<&Discrete> {
        self.entries.first().filter(|(k, _)| *k == h.to_bits()).map(|(_, d)| d)
    }

    /// Makes the discretization for step `h` the most recent one, computed with `make` if it
    /// is not cached; a failure of `make` is passed on and caches nothing.
    #[inline(never)]
    pub fn prepare(&mut self, h: f64, make: impl FnOnce() -> Result<Discrete>) -> Result<()> {
        let key = h.to_bits();
        match self.entries.iter().position(|(k, _)| *k == key) {
            Some(0) => {}
            Some(i) => self.entries[..=i].rotate_right(1),
            None => {
                let discrete = make()?;
                self.entries.truncate(Self::CAPACITY - 1);
                self.entries.insert(0, (key, discrete));
            }
        }
        Ok(())
    }
}
