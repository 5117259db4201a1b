//! Exact discretization of a linear state-space system by the matrix exponential, and the
//! per-step-size cache that keeps it off the stepping path.

use nalgebra::DMatrix;
use twofloat::TwoFloat;

use crate::error::{Error, Result};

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
        (1, 4, 7),
        (2, 6, 3),
        (2, 6, 7),
        (2, 6, 9),
        (2, 8, 6),
        (2, 8, 9),
        (2, 8, 14),
        (3, 10, 9),
        (3, 10, 19),
        (4, 14, 12),
        (4, 14, 26),
        (5, 18, 14),
        (5, 20, 19),
        (9, 35, 26)
    )
}

impl Panels {
    pub fn new(m: nalgebra::DMatrixView<f64>) -> Panels {
        let (rows, columns) = m.shape();
        let data = (0..panels_for(rows))
            .flat_map(|p| {
                (0..columns).map(move |j| std::array::from_fn(|r| if LANES * p + r < rows { m[(LANES * p + r, j)] } else { 0.0 }))
            })
            .collect();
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
    fixed!((1, 2, 5, 1, 3), (1, 4, 7, 2, 6), (2, 6, 9, 2, 8), (2, 8, 14, 5, 18), (3, 10, 19, 5, 20), (4, 14, 26, 9, 35))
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

/// `e^G` by Al-Mohy and Higham's choice of degree and scaling ("A new scaling and squaring
/// algorithm for the matrix exponential", SIAM J. Matrix Anal. Appl. 31, 2009) from exact norms
/// of powers, with three changes against nalgebra's `exp`, whose losses issue 14 measured:
///
/// - `G` is first balanced by an exact diagonal similarity `D⁻¹ G D` of powers of two, which
///   puts every coordinate in its natural units (a velocity row of a stiff mode weighs `ω` times
///   its displacement row): the algorithm's errors are relative to the largest entry, so
///   without it a small cross-coupling entry (a wheel's response to the body, a slope response
///   of order `h⁵`) carries the error of the largest one. Powers of two make the scaling and
///   the unscaling exact.
/// - Where no squaring is needed, the approximant is `r = I + 2 (V - U)⁻¹ U` rather than
///   `(V - U)⁻¹ (V + U)`: both are `p(G) / p(-G)`, but the second solves for `I + O(G)` and so
///   loses the small entries of `r - I` to the identity; the first solves for `O(G)` alone.
/// - Where squarings are needed, they run in double-double arithmetic ([`squared`]).
fn exponential(g: &DMatrix<f64>) -> Result<DMatrix<f64>, &'static str> {
    let (balanced, scale) = balance(g);
    let (degree, squarings) = degree_and_scaling(&balanced);
    let r = if squarings > 0 {
        squared(&balanced)?
    } else if degree <= 5 {
        taylor(&balanced)
    } else {
        let (u, v) = pade(&balanced, degree);
        let mut r = (&v - &u).lu().solve(&u).ok_or("meets a singular Padé denominator")? * 2.0;
        for i in 0..r.nrows() {
            r[(i, i)] += 1.0;
        }
        r
    };
    if !r.iter().all(|x| x.is_finite()) {
        return Err("overflows double precision");
    }
    Ok(DMatrix::from_fn(r.nrows(), r.ncols(), |i, j| r[(i, j)] * scale[i] / scale[j]))
}

/// `e^G` for a `G` too large to approximate unscaled: `e^{G / 2^s}` by the Taylor series with
/// `2^-s G` inside the bound of [`taylor`], then `s` squarings, all in double-double
/// arithmetic (106 bits), rounded to double at the end. In double precision each squaring's
/// roundoff, and the approximant's, is multiplied by up to `2^s` by the squarings that follow:
/// with `2^s ≈ ω h` the amplitude of an undamped mode drifts by `ω h` roundings, a slow
/// mode of a stiff system has lost to the fast ones the digits of its distance from 1, and a
/// coordinate the step barely moves (a front wheel when the rear road moves) has taken
/// roundoff from the large ones, none of which a change of the data by one rounding could
/// cause. With 53 more bits these stay below one final rounding for any `2^s` up to `2^50`.
/// The squarings keep `W = e^{X} - I` rather than `e^{X}` (as `(I + W)² - I = 2 W + W²`), so
/// that a slow mode, within `2^-s` of the identity, keeps its distance from it to full
/// precision.
fn squared(g: &DMatrix<f64>) -> Result<DMatrix<f64>, &'static str> {
    let g2 = g * g;
    let g4 = &g2 * &g2;
    let g6 = &g4 * &g2;
    let eta = libm::pow(one_norm(&g4), 0.25).max(libm::pow(one_norm(&g6), 1.0 / 6.0));
    let s = libm::log2(eta / TAYLOR_BOUND).ceil().max(0.0);
    // An overflowing norm makes `s` infinite or NaN.
    if s.is_nan() || s > MAX_SQUARINGS as f64 {
        return Err("needs more squarings than double precision can scale for");
    }
    let s = s as i32;
    // Scaling by a power of two is exact, and so is the conversion.
    let x = g.map(|v| TwoFloat::from(v * 2f64.powi(-s)));
    let n = g.nrows();
    let mut w = DMatrix::<TwoFloat>::zeros(n, n);
    let mut term = DMatrix::<TwoFloat>::identity(n, n);
    let mut quiet = 0;
    for k in 1..=TAYLOR_TERMS {
        term = &term * &x / TwoFloat::from(k as f64);
        let negligible = term.iter().zip(w.iter()).enumerate().all(|(index, (t, w))| {
            let sum = if index % (n + 1) == 0 { *w + 1.0 } else { *w };
            t.abs() <= sum.abs() * DOUBLE_DOUBLE_EPSILON / 4.0
        });
        w += &term;
        quiet = if negligible { quiet + 1 } else { 0 };
        if quiet == 2 {
            break;
        }
    }
    for _ in 0..s {
        w = &w * &w + &w * TwoFloat::from(2.0);
    }
    Ok(DMatrix::from_fn(n, n, |i, j| if i == j { f64::from(w[(i, j)] + 1.0) } else { f64::from(w[(i, j)]) }))
}

/// The relative size of one rounding in double-double arithmetic.
const DOUBLE_DOUBLE_EPSILON: f64 = f64::EPSILON * f64::EPSILON;

/// The norm bound `‖G^k‖^(1/k)` within which [`taylor`] is used: Padé degree 5's `θ₅`.
const TAYLOR_BOUND: f64 = 0.254;

/// `e^G` for the `G` that Padé degree 5 or less admits unscaled (`‖G^k‖^(1/k) ≤ 0.254`), by its
/// Taylor series summed to convergence entry by entry. A product of matrices is exact to
/// roundoff in each entry relative to the same product of their absolute values, so every
/// entry of `G^k / k!` — a coupling of order `hᵏ` along a chain of coordinates, say — is
/// found to its own relative accuracy, where the solve of a Padé approximant would spread the
/// error of the largest entry. The terms shrink by at least 0.254 / k each, so the sum has no
/// cancellation to speak of; it stops when two successive terms change no entry.
fn taylor(g: &DMatrix<f64>) -> DMatrix<f64> {
    let n = g.nrows();
    let mut sum = DMatrix::<f64>::identity(n, n);
    let mut term = sum.clone();
    let mut quiet = 0;
    for k in 1..=TAYLOR_TERMS {
        term = &term * g / k as f64;
        let negligible = term.iter().zip(sum.iter()).all(|(t, s)| t.abs() <= f64::EPSILON / 4.0 * s.abs());
        sum += &term;
        quiet = if negligible { quiet + 1 } else { 0 };
        if quiet == 2 {
            break;
        }
    }
    sum
}

/// Enough terms for any `G` that [`taylor`] or [`squared`] sums: `0.254^k / k!` is below
/// `1e-40` by then, so only an entry whose exact value is ~0 by cancellation could still be
/// moving.
const TAYLOR_TERMS: usize = 40;

/// Scaling `2^-s` stays a normal number, and `e^G` of a system whose rates need more is far
/// beyond what a double holds anyway.
const MAX_SQUARINGS: u32 = 1000;

/// `(D⁻¹ G D, diag D)` with `D` a diagonal of powers of two that makes each coordinate's
/// off-diagonal row and column 1-norms nearly equal (Parlett and Reinsch's iteration, the
/// scaling step of LAPACK's `gebal`). Coordinates with an empty row or column (the slope block
/// of the augmented matrix) keep their scale.
pub(crate) fn balance(g: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = g.nrows();
    let mut b = g.clone();
    let mut scale = vec![1.0; n];
    // Each pass that changes something reduces Σ (row + column norms) by 5 %, so this ends;
    // the cap only guards against pathological inputs.
    for _ in 0..64 {
        let mut changed = false;
        for i in 0..n {
            let column: f64 = (0..n).filter(|&k| k != i).map(|k| b[(k, i)].abs()).sum();
            let row: f64 = (0..n).filter(|&k| k != i).map(|k| b[(i, k)].abs()).sum();
            if column == 0.0 || row == 0.0 {
                continue;
            }
            let (mut c, mut r, mut f) = (column, row, 1.0);
            while c < r / 2.0 {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while c >= 2.0 * r {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if c + r < 0.95 * (column + row) {
                changed = true;
                scale[i] *= f;
                for k in 0..n {
                    b[(k, i)] *= f;
                    b[(i, k)] /= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
    (b, scale)
}

fn one_norm(a: &DMatrix<f64>) -> f64 {
    a.column_iter().map(|c| c.iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
}

/// Al-Mohy and Higham's `ℓ(A, m)`: how many extra squarings keep the relative backward error of
/// the degree-`m` approximant below the unit roundoff, from `‖ |A|^(2m+1) ‖₁` (computed exactly
/// by products with a vector of ones, `|A|` being nonnegative).
fn extra_squarings(a: &DMatrix<f64>, m: usize) -> u32 {
    let norm = one_norm(a);
    if norm == 0.0 {
        return 0;
    }
    let abs = a.abs().transpose();
    let mut v = nalgebra::DVector::from_element(a.nrows(), 1.0);
    for _ in 0..2 * m + 1 {
        v = &abs * v;
    }
    // |c_{2m+1}| = (m!)² / ((2m)! (2m+1)!), the leading coefficient of the approximant's error.
    let factorial = |k: usize| (1..=k).map(|i| i as f64).product::<f64>();
    let coefficient = factorial(m).powi(2) / (factorial(2 * m) * factorial(2 * m + 1));
    let alpha = coefficient * v.max() / norm;
    let unit_roundoff = f64::EPSILON / 2.0;
    (libm::log2(alpha / unit_roundoff) / (2 * m) as f64).ceil().max(0.0) as u32
}

/// The paper's Algorithm 5.1 with exact norms: the lowest degree in {3, 5, 7, 9, 13} whose
/// bound θ_m admits `G` unscaled, else degree 13 and `s` squarings.
fn degree_and_scaling(a: &DMatrix<f64>) -> (usize, u32) {
    const THETA: [(usize, f64); 4] =
        [(3, 1.495585217958292e-2), (5, 2.53939833006323e-1), (7, 9.504178996162932e-1), (9, 2.097847961257068e0)];
    const THETA_13: f64 = 4.25;
    let a2 = a * a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let a8 = &a4 * &a4;
    let a10 = &a6 * &a4;
    let d = |p: &DMatrix<f64>, k: i32| libm::pow(one_norm(p), 1.0 / k as f64);
    let (d4, d6, d8, d10) = (d(&a4, 4), d(&a6, 6), d(&a8, 8), d(&a10, 10));
    let eta = [d4.max(d6), d4.max(d6), d6.max(d8), d6.max(d8)];
    for (&(m, theta), eta) in THETA.iter().zip(eta) {
        if eta <= theta && extra_squarings(a, m) == 0 {
            return (m, 0);
        }
    }
    let eta = d6.max(d8).min(d8.max(d10));
    let s = if eta > THETA_13 { libm::log2(eta / THETA_13).ceil() as u32 } else { 0 };
    (13, s + extra_squarings(&(a * 2f64.powi(-(s.min(MAX_SQUARINGS + 1) as i32))), 13))
}

/// Numerator and denominator parts `U` (odd) and `V` (even) of the degree-`m` Padé
/// approximant `p(A) = V + U`, `q(A) = V - U`.
fn pade(a: &DMatrix<f64>, m: usize) -> (DMatrix<f64>, DMatrix<f64>) {
    let n = a.nrows();
    let identity = DMatrix::<f64>::identity(n, n);
    let b: &[f64] = match m {
        3 => &[120.0, 60.0, 12.0, 1.0],
        5 => &[30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0],
        7 => &[17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0],
        9 => &[17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0, 2162160.0, 110880.0, 3960.0, 90.0, 1.0],
        _ => &[
            64764752532480000.0,
            32382376266240000.0,
            7771770303897600.0,
            1187353796428800.0,
            129060195264000.0,
            10559470521600.0,
            670442572800.0,
            33522128640.0,
            1323241920.0,
            40840800.0,
            960960.0,
            16380.0,
            182.0,
            1.0,
        ],
    };
    let a2 = a * a;
    if m < 13 {
        // Even powers I, A², A⁴, …; U = A Σ b_{2k+1} A^{2k}, V = Σ b_{2k} A^{2k}.
        let mut power = identity.clone();
        let (mut odd, mut even) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        for k in 0..=m / 2 {
            odd += &power * b[2 * k + 1];
            even += &power * b[2 * k];
            power = &power * &a2;
        }
        return (a * odd, even);
    }
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u = a * (&a6 * (&a6 * b[13] + &a4 * b[11] + &a2 * b[9]) + &a6 * b[7] + &a4 * b[5] + &a2 * b[3] + &identity * b[1]);
    let v = &a6 * (&a6 * b[12] + &a4 * b[10] + &a2 * b[8]) + &a6 * b[6] + &a4 * b[4] + &a2 * b[2] + &identity * b[0];
    (u, v)
}
