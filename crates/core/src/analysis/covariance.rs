//! The exact stationary variance of a car's outputs under white road velocity, wheelbase
//! delays included, without quadrature.
//!
//! Each source of road profile (a track, or both where they are identical) is one white noise
//! `w` of unit intensity; the roads on it form clusters at delays `τ_k`. With `B̃_k = A⁻¹ B_z +
//! B_v` and the static gain `g_k = D_z − C A⁻¹ B_z` of a cluster's roads, the state `x' = x +
//! A⁻¹ B_z z` obeys `ẋ' = A x' + Σ_k B̃_k w(t − τ_k)` and an output is `y = c x' + Σ_k (g_k
//! W(t − τ_k) + d_k w(t − τ_k))`, `W` the road's elevation (the integral of `w`). Its impulse
//! response from `w` is `h(σ) = Σ_k 1(σ ≥ τ_k) (c e^{A (σ − τ_k)} B̃_k + g_k) + d_k δ(σ − τ_k)`,
//! and its variance `∫ h²`. Where `Σ_k g_k = 0` (the outputs that do not drift) the steps
//! `g_k 1(σ ≥ τ_k)` sum to `Σ_k g_k 1(τ_k ≤ σ < T)`, `T` the last delay: a finite support. So:
//!
//! - the dynamic part gives `c X_kl e^{Aᵀ (τ_k − τ_l)} cᵀ` per pair with `τ_k ≥ τ_l`, `A X_kl +
//!   X_kl Aᵀ + B̃_k B̃_lᵀ = 0`: a Lyapunov solution and a cross term carried by the exponential of
//!   the delay;
//! - the dynamic part against the steps gives `c A⁻¹ (e^{A (T − τ_k)} − e^{A (max(τ_k, τ_l) − τ_k)})
//!   B̃_k g_l`, the steps against themselves `g_k g_l (T − max(τ_k, τ_l))`;
//! - `d_k` makes the variance infinite, unless weighted.
//!
//! Wk-weighted, the filter `(A_w, b_w, c_w)` is appended: the state `[x', x_w]` with `A_a =
//! [[A, 0], [b_w c, A_w]]` and per cluster the input `[B̃_k; b_w d_k + A_w⁻¹ b_w g_k]` (`Wk(s) /
//! s = c_w (s − A_w)⁻¹ A_w⁻¹ b_w`, as `Wk(0) = 0`), seen through `c_a = [0, c_w]`, and the same
//! pairs with `A_a` for `A`. The car's block of each `X_kl` is shared by every output; the
//! blocks against the filter are Sylvester solves of the car's size times the filter's.

use std::sync::OnceLock;

use nalgebra::{Complex, DMatrix};

use super::weighting;
use crate::assembly::StateSpace;
use crate::engine::lyapunov::{self, Sylvester};

/// Wk as a balanced state space `(A_w, b_w, c_w)` (its `D` is 0: the low pass is strictly
/// proper), `A_w⁻¹ b_w`, its observability Gramian `W_o` (`A_wᵀ W_o + W_o A_w + c_wᵀ c_w = 0`:
/// for any `A_w Y + Y A_wᵀ + R = 0`, `c_w Y c_wᵀ = tr(W_o R)`) and the operator `A_w Y + Y
/// A_wᵀ` for the filter's block of a cross term.
struct Wk {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    integral: DMatrix<f64>,
    gramian: DMatrix<f64>,
    filter: Sylvester,
}

fn wk() -> &'static Wk {
    static WK: OnceLock<Wk> = OnceLock::new();
    WK.get_or_init(|| {
        let (a, b, c, d) = weighting::wk_state_space();
        assert_eq!(d, 0.0, "Wk is strictly proper");
        let (a, scale) = crate::engine::balancing::balance(&a);
        let b = DMatrix::from_fn(b.nrows(), 1, |i, _| b[(i, 0)] / scale[i]);
        let c = DMatrix::from_fn(1, c.ncols(), |_, j| c[(0, j)] * scale[j]);
        let gramian = lyapunov::continuous(&a.transpose(), &(c.transpose() * &c)).expect("a stable filter");
        let filter = Sylvester::new(&a, &a);
        // A_w⁻¹ b_w as A_w X − b_w = 0.
        let integral = Sylvester::new(&a, &DMatrix::zeros(1, 1)).solve(&-&b).expect("a stable filter");
        Wk { a, b, c, integral, gramian, filter }
    })
}

/// One pair of clusters of a source, `later` behind `earlier` by `delay`.
struct Pair {
    later: usize,
    earlier: usize,
    delay: f64,
    /// `A X + X Aᵀ + B̃_later B̃_earlierᵀ = 0`.
    x: DMatrix<f64>,
}

/// What every output's variance is formed from (see the module's documentation).
pub(super) struct Covariance {
    a: DMatrix<f64>,
    /// Per cluster, `B̃_k` (columns).
    b: DMatrix<f64>,
    /// Per output and cluster, the road-velocity feedthrough `d_k` and the static gain `g_k`.
    d: DMatrix<f64>,
    g: DMatrix<f64>,
    /// The sources' clusters.
    sources: Vec<Vec<usize>>,
    /// Per source, `Σ_k X_kk`.
    own: Vec<DMatrix<f64>>,
    pairs: Vec<Pair>,
    /// Unweighted, `σ² = c P cᵀ + 2 c E gᵀ + g F gᵀ`: `P` sums the dynamic parts of every
    /// source, `E` (per cluster `l`) and `F` (per pair of clusters) the steps'.
    p: DMatrix<f64>,
    e: DMatrix<f64>,
    f: DMatrix<f64>,
    /// `|·|` of the terms that `P` sums, for the roundoff estimate.
    p_size: DMatrix<f64>,
    /// `A X + X A_wᵀ + R = 0`, the cross blocks of the car's and Wk's states.
    cross: Sylvester,
    /// `max |λi + λj| / min |λi + λj|` over the eigenvalues of `A` and `A_w`: the condition
    /// number of the Lyapunov and Sylvester operators, by which their solutions' roundoff
    /// may grow (a stiff tire, a huge damper: measured up to 1e-5 on the stress set).
    conditioning: f64,
}

/// `e^{M t}`, to roundoff relative to each coordinate's own scale: nalgebra's scaling and
/// squaring of `M t` balanced by an exact diagonal similarity of powers of two (the stepping
/// engine's exponential, accurate to each entry, costs double-double squarings that a
/// variance does not need).
fn exponential(m: &DMatrix<f64>, t: f64) -> Option<DMatrix<f64>> {
    let (balanced, scale) = crate::engine::balancing::balance(&(m * t));
    let e = balanced.exp();
    let unscaled = DMatrix::from_fn(e.nrows(), e.ncols(), |i, j| e[(i, j)] * scale[i] / scale[j]);
    unscaled.iter().all(|v| v.is_finite()).then_some(unscaled)
}

impl Covariance {
    /// `clusters` as `(delay, roads)`, each road's `(elevation, velocity)` input columns in
    /// `road_inputs`; `sources` groups the clusters that see one profile. `None` where a
    /// Lyapunov or Sylvester operator is singular (`A` not stable).
    pub(super) fn new(
        ss: &StateSpace,
        road_inputs: &[(usize, usize)],
        clusters: &[(f64, Vec<usize>)],
        sources: Vec<Vec<usize>>,
    ) -> Option<Covariance> {
        let n = ss.a.nrows();
        // A⁻¹ B_z as A X − B_z = 0, balanced and refined: a stiff tire or a huge damper
        // leaves A ill-conditioned, and a plain solve would lose digits to it.
        let inverse = Sylvester::new(&ss.a, &DMatrix::zeros(1, 1));
        let (mut b, mut d, mut g) =
            (DMatrix::zeros(n, clusters.len()), DMatrix::zeros(ss.d.nrows(), clusters.len()), DMatrix::zeros(ss.d.nrows(), clusters.len()));
        for (k, (_, roads)) in clusters.iter().enumerate() {
            for &j in roads {
                let (z, v) = road_inputs[j];
                let lifted = inverse.solve(&-ss.b.columns(z, 1))?;
                let mut bk = b.column_mut(k);
                bk += &lifted + ss.b.column(v);
                let mut dk = d.column_mut(k);
                dk += ss.d.column(v);
                let mut gk = g.column_mut(k);
                gk += ss.d.column(z) - &ss.c * &lifted;
            }
        }
        let delays: Vec<f64> = clusters.iter().map(|c| c.0).collect();
        let lyapunov = Sylvester::new(&ss.a, &ss.a);
        let product = |k: usize, l: usize| b.column(k) * b.column(l).transpose();
        let mut own = Vec::new();
        let mut pairs = Vec::new();
        for source in &sources {
            let sum = source.iter().fold(DMatrix::zeros(n, n), |s, &k| s + product(k, k));
            let x = lyapunov.solve(&sum)?;
            own.push((&x + x.transpose()) * 0.5);
            for (i, &k) in source.iter().enumerate() {
                for &l in &source[i + 1..] {
                    let (later, earlier) = if delays[k] >= delays[l] { (k, l) } else { (l, k) };
                    let x = lyapunov.solve(&product(later, earlier))?;
                    pairs.push(Pair { later, earlier, delay: delays[later] - delays[earlier], x });
                }
            }
        }
        let mut p = own.iter().fold(DMatrix::zeros(n, n), |s, x| s + x);
        let mut p_size = own.iter().fold(DMatrix::zeros(n, n), |s, x| s + x.abs());
        for pair in &pairs {
            let carried = &pair.x * exponential(&ss.a, pair.delay)?.transpose();
            p += &carried + carried.transpose();
            p_size += &carried.abs() + carried.transpose().abs();
        }
        // The steps of each source end at its last delay T.
        let (mut e, mut f) = (DMatrix::zeros(n, clusters.len()), DMatrix::zeros(clusters.len(), clusters.len()));
        for source in &sources {
            let last = source.iter().map(|&k| delays[k]).fold(f64::NEG_INFINITY, f64::max);
            for &k in source {
                let to_end = exponential(&ss.a, last - delays[k])?;
                for &l in source {
                    let start = exponential(&ss.a, delays[k].max(delays[l]) - delays[k])?;
                    // A⁻¹ v as A X − v = 0.
                    let integral = inverse.solve(&-((&to_end - start) * b.columns(k, 1)))?;
                    let mut el = e.column_mut(l);
                    el += integral;
                    f[(k, l)] = last - delays[k].max(delays[l]);
                }
            }
        }
        let cross = Sylvester::new(&ss.a, &wk().a);
        let eigenvalues: Vec<Complex<f64>> =
            ss.a.complex_eigenvalues().iter().chain(wk().a.complex_eigenvalues().iter()).copied().collect();
        let sums = eigenvalues.iter().flat_map(|a| eigenvalues.iter().map(move |b| (a + b).norm()));
        let (low, high) = sums.fold((f64::INFINITY, 0.0_f64), |(lo, hi), s| (lo.min(s), hi.max(s)));
        Some(Covariance { a: ss.a.clone(), b, d, g, sources, own, pairs, p, e, f, p_size, cross, conditioning: high / low })
    }

    /// Each cluster's response to its source's unit white velocity at `omega` rad/s, delay
    /// included, for each output row of `c`: `e^{-iωτ_k} (c (iω − A)⁻¹ B̃_k + d_k) + g_k
    /// (e^{-iωτ_k} − e^{-iωT}) / (iω)`, `T` the last delay of the cluster's source. The second
    /// term's `e^{-iωT}` sums to 0 over a source whose steps do (an output that does not
    /// drift), and with it the steps' `1/(iω)` is `(T − τ_k) e^{-iω(τ_k + T)/2} sinc(ω(T −
    /// τ_k)/2)`, without cancellation as `ω → 0`. `delays` and `ends` (`T`) per cluster.
    pub(super) fn responses(&self, c: &DMatrix<f64>, outputs: &[usize], omega: f64, delays: &[f64], ends: &[f64]) -> DMatrix<Complex<f64>> {
        let n = self.a.nrows();
        let s = Complex::new(0.0, omega);
        let shifted = DMatrix::from_fn(n, n, |i, j| if i == j { s } else { Complex::new(0.0, 0.0) } - self.a[(i, j)]);
        let x = shifted
            .lu()
            .solve(&self.b.map(|v| Complex::new(v, 0.0)))
            .unwrap_or_else(|| DMatrix::from_element(n, self.b.ncols(), Complex::new(f64::NAN, 0.0)));
        let dynamic = c.map(|v| Complex::new(v, 0.0)) * x;
        DMatrix::from_fn(outputs.len(), self.b.ncols(), |i, k| {
            let span = ends[k] - delays[k];
            let half = 0.5 * omega * span;
            let sinc = if half == 0.0 { 1.0 } else { half.sin() / half };
            let steps = Complex::from_polar(span * sinc, -0.5 * omega * (delays[k] + ends[k]));
            Complex::from_polar(1.0, -omega * delays[k]) * (dynamic[(i, k)] + self.d[(outputs[i], k)]) + steps * self.g[(outputs[i], k)]
        })
    }

    /// The variance per unit intensity of output `output` (`c` its row of `C`), Wk-weighted or
    /// not, and an estimate of its relative roundoff: `N² ε κ S / σ²` over the `N` states, `κ`
    /// the operators' conditioning and `S` the sum of the terms' magnitudes (the bound of an
    /// unrefined solve; the refinement usually does far better, but not on every stiff case).
    /// `None` where a cross term's exponential cannot be formed.
    pub(super) fn variance(&self, c: &DMatrix<f64>, output: usize, weighted: bool) -> Option<(f64, f64)> {
        let g = self.g.rows(output, 1).clone_owned();
        let (variance, size, states) = if weighted {
            let (variance, size) = self.weighted(c, output, &g)?;
            (variance, size, self.a.nrows() + wk().a.nrows())
        } else {
            let terms = [
                (c * &self.p * c.transpose())[(0, 0)],
                2.0 * (c * &self.e * g.transpose())[(0, 0)],
                (&g * &self.f * g.transpose())[(0, 0)],
            ];
            let size = (c.abs() * &self.p_size * c.abs().transpose())[(0, 0)]
                + 2.0 * (c.abs() * self.e.abs() * g.abs().transpose())[(0, 0)]
                + (g.abs() * self.f.abs() * g.abs().transpose())[(0, 0)];
            (terms.iter().sum(), size, self.a.nrows())
        };
        Some((variance, (states * states) as f64 * f64::EPSILON * self.conditioning * size / variance))
    }

    /// [`Covariance::variance`] weighted: per source, the filter's block of `Σ_k X_kk` by the
    /// Gramian, and per pair `2 c_a X_a e^{A_aᵀ Δ} c_aᵀ`; with its terms' magnitudes.
    fn weighted(&self, c: &DMatrix<f64>, output: usize, g: &DMatrix<f64>) -> Option<(f64, f64)> {
        let wk = wk();
        let (n, nw) = (self.a.nrows(), wk.a.nrows());
        let link = &wk.b * c;
        // The filter's input per cluster: b_w d_k + A_w⁻¹ b_w g_k.
        let beta = |k: usize| &wk.b * self.d[(output, k)] + &wk.integral * g[(0, k)];
        let (mut variance, mut size) = (0.0, 0.0);
        for (source, own) in self.sources.iter().zip(&self.own) {
            // The cross block Y12 of the source's own covariance: A Y12 + Y12 A_wᵀ + P_s (b_w c)ᵀ
            // + Σ_k B̃_k β_kᵀ = 0; its filter block's c_w Y22 c_wᵀ = tr(W_o R), R = b_w c Y12 +
            // (b_w c Y12)ᵀ + Σ_k β_k β_kᵀ.
            let mut rhs = own * link.transpose();
            let mut feed = 0.0;
            for &k in source {
                let bk = beta(k);
                rhs += self.b.column(k) * bk.transpose();
                feed += (bk.transpose() * &wk.gramian * &bk)[(0, 0)];
            }
            let y12 = self.cross.solve(&rhs)?;
            let through = (c * &y12 * &wk.gramian * &wk.b)[(0, 0)];
            variance += 2.0 * through + feed;
            size += 2.0 * (c.abs() * y12.abs() * (wk.gramian.abs() * wk.b.abs()))[(0, 0)] + feed.abs();
        }
        let mut augmented = DMatrix::zeros(n + nw, n + nw);
        augmented.view_mut((0, 0), (n, n)).copy_from(&self.a);
        augmented.view_mut((n, 0), (nw, n)).copy_from(&link);
        augmented.view_mut((n, n), (nw, nw)).copy_from(&wk.a);
        for pair in &self.pairs {
            let (bk, bl) = (self.b.column(pair.later), self.b.column(pair.earlier));
            let (beta_k, beta_l) = (beta(pair.later), beta(pair.earlier));
            // The blocks of A_a Y + Y A_aᵀ + [B̃_k; β_k] [B̃_l; β_l]ᵀ = 0 below the car's X.
            let y12 = self.cross.solve(&(&pair.x * link.transpose() + bk * beta_l.transpose()))?;
            let y21 = self.cross.solve(&(pair.x.transpose() * link.transpose() + bl * beta_k.transpose()))?.transpose();
            let y22 = wk.filter.solve(&(&link * &y12 + &y21 * link.transpose() + &beta_k * beta_l.transpose()))?;
            let row = {
                let mut row = DMatrix::zeros(1, n + nw);
                row.view_mut((0, 0), (1, n)).copy_from(&(&wk.c * &y21));
                row.view_mut((0, n), (1, nw)).copy_from(&(&wk.c * &y22));
                row
            };
            let carried = exponential(&augmented.transpose(), pair.delay)?.view((0, n), (n + nw, nw)) * wk.c.transpose();
            variance += 2.0 * (&row * &carried)[(0, 0)];
            size += 2.0 * (row.abs() * carried.abs())[(0, 0)];
        }
        Some((variance, size))
    }
}
