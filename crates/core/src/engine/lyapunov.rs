//! The continuous Lyapunov equation `A P + P Aᵀ + Q = 0` and the Sylvester equation
//! `A X + X Bᵀ + C = 0` it is a case of, solved as the linear system
//! `(I ⊗ A + B ⊗ I) vec(X) = -vec(C)`: for the models' few states (196 unknowns for 14) a
//! direct solve, exact to roundoff relative to the operator, made exact relative to `X` by
//! balancing and iterative refinement. Past `MOST_DIRECT` unknowns the operator's `(nm)²`
//! entries would not fit in memory (a chain of 200 masses: 204 GB), and the equation is solved
//! by Bartels and Stewart's method instead: `A` and `Bᵀ` in complex Schur form, one triangular
//! solve per column, `O(n³ + m³ + n²m + nm²)`, refined the same way.

use nalgebra::linalg::{LU, Schur};
use nalgebra::{Complex, DMatrix};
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
    operator: Operator,
    /// The nonzeros of `Ã` by rows and of `B̃ᵀ` by columns, in double-double, for the
    /// residuals: a model's matrices are sparse (a chain's is banded), and the residual's
    /// products then cost their nonzeros, not `n²m + nm²`.
    a_rows: Vec<Vec<(usize, TwoFloat)>>,
    b_columns: Vec<Vec<(usize, TwoFloat)>>,
}

/// The nonzero entries of each row of `m`, ascending.
fn nonzero_rows(m: &DMatrix<f64>) -> Vec<Vec<(usize, TwoFloat)>> {
    m.row_iter().map(|row| row.iter().enumerate().filter(|(_, v)| **v != 0.0).map(|(j, &v)| (j, TwoFloat::from(v))).collect()).collect()
}

impl Sylvester {
    pub fn new(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Sylvester {
        Sylvester::with(a, b, a.nrows() * b.nrows() <= MOST_DIRECT)
    }

    /// [`Sylvester::new`], solved directly where `direct`, else by Schur forms.
    fn with(a: &DMatrix<f64>, b: &DMatrix<f64>, direct: bool) -> Sylvester {
        let same = a == b;
        let (a, scale_a) = balance(a);
        let (b, scale_b) = if same { (a.clone(), scale_a.clone()) } else { balance(b) };
        let operator = if direct {
            Operator::Direct(
                (DMatrix::<f64>::identity(b.nrows(), b.nrows()).kronecker(&a)
                    + b.kronecker(&DMatrix::<f64>::identity(a.nrows(), a.nrows())))
                .lu(),
            )
        } else {
            Operator::schur(&a, &b)
        };
        // B̃ᵀ's columns are B̃'s rows.
        let (a_rows, b_columns) = (nonzero_rows(&a), nonzero_rows(&b));
        Sylvester { a, b, scale_a, scale_b, operator, a_rows, b_columns }
    }

    /// `X`, or `None` if `A` and `-B` share an eigenvalue.
    pub fn solve(&self, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let (n, m) = (self.a.nrows(), self.b.nrows());
        let c = DMatrix::from_fn(n, m, |i, j| c[(i, j)] / (self.scale_a[i] * self.scale_b[j]));
        let solve = |rhs: &DMatrix<f64>| self.operator.solve(rhs);
        let mut x = solve(&c)?;
        for _ in 0..REFINEMENTS {
            let residual = self.residual(&c, &x);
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

    /// `C̃ + Ã X + X B̃ᵀ` in double-double, rounded once.
    fn residual(&self, c: &DMatrix<f64>, x: &DMatrix<f64>) -> DMatrix<f64> {
        let zero = TwoFloat::from(0.0);
        DMatrix::from_fn(c.nrows(), c.ncols(), |i, j| {
            let left = self.a_rows[i].iter().fold(zero, |sum, &(l, a)| sum + a * x[(l, j)]);
            let right = self.b_columns[j].iter().fold(zero, |sum, &(l, b)| sum + TwoFloat::from(x[(i, l)]) * b);
            f64::from(TwoFloat::from(c[(i, j)]) + left + right)
        })
    }
}

/// The most unknowns `nm` solved directly: the operator then takes 8 MB.
const MOST_DIRECT: usize = 1024;

/// `X ↦ Ã X + X B̃ᵀ`, factored.
enum Operator {
    /// The LU factors of `I ⊗ Ã + B̃ ⊗ I`.
    Direct(LU<f64, nalgebra::Dyn, nalgebra::Dyn>),
    /// `Ã = U T U*` and `B̃ᵀ = W R W*`, `T` and `R` upper triangular: `T Y + Y R + U* C W = 0`
    /// for `Y = U* X W` is one triangular solve per column of `Y`, from the first.
    Schur { u: DMatrix<Complex<f64>>, t: DMatrix<Complex<f64>>, w: DMatrix<Complex<f64>>, r: DMatrix<Complex<f64>> },
}

impl Operator {
    fn schur(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Operator {
        let complex = |m: &DMatrix<f64>| m.map(|x| Complex::new(x, 0.0));
        // The QR iteration converges for any matrix; the limit only bounds a pathological one,
        // whose unconverged form then leaves the refinement to fail.
        let form = |m: DMatrix<Complex<f64>>| {
            let n = m.nrows();
            Schur::try_new(m, f64::EPSILON, 100 * n.max(10))
                .map_or_else(|| (DMatrix::identity(n, n), DMatrix::from_element(n, n, Complex::new(f64::NAN, 0.0))), Schur::unpack)
        };
        let ((u, t), (w, r)) = (form(complex(a)), form(complex(&b.transpose())));
        Operator::Schur { u, t, w, r }
    }

    /// `X` with `Ã X + X B̃ᵀ = -C`, or `None` where the operator is singular.
    fn solve(&self, c: &DMatrix<f64>) -> Option<DMatrix<f64>> {
        let (n, m) = (c.nrows(), c.ncols());
        match self {
            Operator::Direct(lu) => {
                Some(DMatrix::from_column_slice(n, m, lu.solve(&-DMatrix::from_column_slice(n * m, 1, c.as_slice()))?.as_slice()))
            }
            Operator::Schur { u, t, w, r } => {
                let mut y = -(u.adjoint() * c.map(|x| Complex::new(x, 0.0)) * w);
                for j in 0..m {
                    for k in 0..j {
                        let (done, mut column) = y.columns_range_pair_mut(k, j);
                        column.axpy(-r[(k, j)], &done, Complex::new(1.0, 0.0));
                    }
                    // (T + r_jj I) y_j = the rest, by back substitution.
                    for i in (0..n).rev() {
                        let mut sum = y[(i, j)];
                        for l in i + 1..n {
                            sum -= t[(i, l)] * y[(l, j)];
                        }
                        let diagonal = t[(i, i)] + r[(j, j)];
                        if diagonal == Complex::new(0.0, 0.0) || !diagonal.re.is_finite() {
                            return None;
                        }
                        y[(i, j)] = sum / diagonal;
                    }
                }
                let x = u * y * w.adjoint();
                Some(x.map(|z| z.re))
            }
        }
    }
}

/// Each refinement gains at least the digits the operator's conditioning leaves, 6 at the
/// worst the models reach, so a few suffice.
const REFINEMENTS: usize = 8;

#[cfg(test)]
mod tests {
    use super::*;

    /// Both ways to the same solution, to a few roundings of its largest entry, on a chain of
    /// masses (40 states, 1600 unknowns: both fit): the covariance of its white-noise response
    /// and a Sylvester equation against another matrix.
    #[test]
    fn the_schur_forms_solve_what_the_direct_solve_does() {
        let model = crate::models::parse("chain", &crate::models::chain(20)).expect("a valid model file");
        let ss = crate::assembly::StateSpace::new(&model, &model.defaults());
        let q = &ss.b * ss.b.transpose();
        let other = DMatrix::from_fn(7, 7, |i, j| {
            if i == j {
                -1.0 - i as f64
            } else if j == i + 1 {
                0.5
            } else {
                0.0
            }
        });
        let c = DMatrix::from_fn(ss.a.nrows(), 7, |i, j| ((i * 3 + j) % 5) as f64 - 2.0);
        for (b, rhs) in [(&ss.a, &q), (&other, &c)] {
            let (direct, schur) = (Sylvester::with(&ss.a, b, true).solve(rhs), Sylvester::with(&ss.a, b, false).solve(rhs));
            let (direct, schur) = (direct.expect("a stable system"), schur.expect("a stable system"));
            let largest = direct.amax();
            assert!((&direct - &schur).amax() <= 16.0 * f64::EPSILON * largest, "{:e} of {largest:e}", (&direct - &schur).amax());
        }
    }
}
