//! The continuous Lyapunov equation `A P + P Aᵀ + Q = 0`, solved as the linear system
//! `(I ⊗ A + A ⊗ I) vec(P) = -vec(Q)`. For the models' at most 8 states that is a 64 × 64 solve,
//! which is exact to roundoff and needs no iterative method.

use nalgebra::DMatrix;

/// The stationary covariance `P` of `ẋ = A x + B w` with white `w` of intensity `W`, for
/// `Q = B W Bᵀ`; `None` if `A` has eigenvalues `λi + λj = 0` (no stationary solution).
pub fn continuous(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let identity = DMatrix::<f64>::identity(n, n);
    let operator = identity.kronecker(a) + a.kronecker(&identity);
    let rhs = -DMatrix::from_column_slice(n * n, 1, q.as_slice());
    let p = operator.lu().solve(&rhs)?;
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    // Symmetric by construction; average out the roundoff.
    Some((&p + p.transpose()) * 0.5)
}
