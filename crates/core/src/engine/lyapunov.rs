//! The continuous Lyapunov equation `A P + P Aᵀ + Q = 0` and the Sylvester equation
//! `A X + X Bᵀ + C = 0` it is a case of, solved as the linear system
//! `(I ⊗ A + B ⊗ I) vec(X) = -vec(C)`: for the models' few states (196 unknowns for 14) a
//! direct solve, exact to roundoff relative to the operator, made exact relative to `X` by
//! balancing and iterative refinement.

use nalgebra::DMatrix;
use nalgebra::linalg::LU;
use twofloat::TwoFloat;

use super::balancing::balance;

/// The stationary covariance `P` of `ẋ = A x + B w` with white `w` of intensity `W`, for
/// `Q = B W Bᵀ`; `None` if `A` has eigenvalues `λi + λj = 0` (no stationary solution).
///
/// The operator's condition number is `max |λi + λj| / min |λi + λj|`, 1e10 for a stiff tire
/// beside a slow body, while `P` itself moves by little more than one rounding when `A` or
/// `Q` do (issue 14 measured both). So `A` is first balanced by an exact power-of-two
/// similarity `Ã = D⁻¹ A D` (`P̃ = D⁻¹ P D⁻¹`), which leaves the operator only the conditioning
/// of the eigenvalues, and the solution refined with residuals `Q̃ + Ã P̃ + P̃ Ãᵀ` formed in
/// double-double arithmetic: each refinement gains the digits that the conditioning costs, so
/// it ends exact for the given `A` and `Q` to a rounding of each entry.
pub fn continuous(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let p = Sylvester::new(a, a).solve(q)?;
    // Symmetric by construction; average out the roundoff.
    Some((&p + p.transpose()) * 0.5)
}

/// `A X + X Bᵀ + C = 0` for fixed `A` and `B` and any number of `C`: the operator is balanced
/// and factored once.
pub struct Sylvester {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    /// The balancing `Ã = D⁻¹ A D`, `B̃ = E⁻¹ B E`, so `X̃ = D⁻¹ X E⁻¹`.
    scale_a: Vec<f64>,
    scale_b: Vec<f64>,
    lu: LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    /// `Ã` and `B̃ᵀ` in double-double, for the residuals.
    a_wide: DMatrix<TwoFloat>,
    b_wide: DMatrix<TwoFloat>,
}

impl Sylvester {
    pub fn new(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Sylvester {
        let same = a == b;
        let (a, scale_a) = balance(a);
        let (b, scale_b) = if same { (a.clone(), scale_a.clone()) } else { balance(b) };
        let lu = (DMatrix::<f64>::identity(b.nrows(), b.nrows()).kronecker(&a)
            + b.kronecker(&DMatrix::<f64>::identity(a.nrows(), a.nrows())))
        .lu();
        let (a_wide, b_wide) = (a.map(TwoFloat::from), b.transpose().map(TwoFloat::from));
        Sylvester { a, b, scale_a, scale_b, lu, a_wide, b_wide }
    }

    /// `X`, or `None` if `A` and `-B` share an eigenvalue.
    pub fn solve(&self, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let (n, m) = (self.a.nrows(), self.b.nrows());
        let c = DMatrix::from_fn(n, m, |i, j| c[(i, j)] / (self.scale_a[i] * self.scale_b[j]));
        let solve = |rhs: &DMatrix<f64>| {
            Some(DMatrix::from_column_slice(n, m, self.lu.solve(&-DMatrix::from_column_slice(n * m, 1, rhs.as_slice()))?.as_slice()))
        };
        let mut x = solve(&c)?;
        let c_wide = c.map(TwoFloat::from);
        for _ in 0..REFINEMENTS {
            let x_wide = x.map(TwoFloat::from);
            let residual = (&c_wide + &self.a_wide * &x_wide + &x_wide * &self.b_wide).map(f64::from);
            let correction = solve(&residual)?;
            // Done when the correction moves no entry by half an ulp, but for entries below ε²
            // of the largest: those that are 0 by symmetry (E[z ż]) keep moving by roundoff.
            let floor = f64::EPSILON * f64::EPSILON * x.amax();
            let done = correction.iter().zip(x.iter()).all(|(d, v)| d.abs() <= 0.5 * f64::EPSILON * v.abs() + floor);
            x += correction;
            if done {
                break;
            }
        }
        Some(DMatrix::from_fn(n, m, |i, j| x[(i, j)] * self.scale_a[i] * self.scale_b[j]))
    }
}

/// Each refinement gains at least the digits the operator's conditioning leaves, 6 at the
/// worst the models reach, so a few suffice.
const REFINEMENTS: usize = 8;
