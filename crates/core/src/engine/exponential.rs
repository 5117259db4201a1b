//! The matrix exponential `e^G`, to the accuracy of each entry rather than of the largest.

use nalgebra::DMatrix;
use twofloat::TwoFloat;

use super::balancing::balance;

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
pub(super) fn exponential(g: &DMatrix<f64>) -> Result<DMatrix<f64>, &'static str> {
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
