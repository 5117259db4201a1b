//! Steady state under harmonic road input `z_j = ± Y sin(ω t - ω τ_j)`, `v_j = ż_j`, from the
//! transfer function `G(iω) = C (iω I - A)⁻¹ B + D`.

use nalgebra::{Complex, DMatrix, DVector};

use crate::assembly::StateSpace;
use crate::error::{Error, Result};
use crate::model::{InputKind, Model};

/// Amplitude and phase (rad, relative to `Y sin ω t`) of one output.
#[derive(Clone, Copy, Debug)]
pub struct SteadyState {
    pub amplitude: f64,
    pub phase: f64,
}

/// How the road reaches each wheel: road `j` lags by `delay` s and is multiplied by `sign`
/// (−1 for a track out of phase with the first).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wheel {
    pub delay: f64,
    pub sign: f64,
}

/// Complex amplitudes of every output per unit road amplitude, each 0 where it is within its
/// own roundoff of 0 (a symmetric car's roll under a road in phase on both tracks).
///
/// The solve of `(iω I − A) x = B u` is backward stable: `x` solves a system whose residual is
/// within `r = p(n) ε (|iω I − A| |x| + |B u|)` entry by entry, `p(n) = n²` a safe polynomial,
/// so an output `y = C x + D u` is within `|C (iω I − A)⁻¹| r + p(n) ε |D| |u|` of its exact
/// value: an amplitude no larger is roundoff, and its phase means nothing.
pub fn response(model: &Model, ss: &StateSpace, omega: f64, wheels: &[Wheel]) -> Result<Vec<Complex<f64>>> {
    let mut u = DVector::<Complex<f64>>::zeros(ss.b.ncols());
    for (j, w) in wheels.iter().enumerate() {
        let z = Complex::from_polar(w.sign, -omega * w.delay);
        u[model.input(InputKind::RoadElevation(j))] = z;
        u[model.input(InputKind::RoadVelocity(j))] = z * Complex::new(0.0, omega);
    }
    let n = ss.a.nrows();
    let shifted = shifted(ss, omega);
    let bu = ss.b.map(|x| Complex::new(x, 0.0)) * &u;
    let x = shifted.clone().lu().solve(&bu).ok_or_else(|| undamped(omega))?;
    let y = ss.c.map(|v| Complex::new(v, 0.0)) * &x + ss.d.map(|v| Complex::new(v, 0.0)) * &u;
    let p = (n * n).max(1) as f64 * f64::EPSILON;
    let residual = (shifted.map(|z| z.norm()) * x.map(|z| z.norm()) + bu.map(|z| z.norm())) * p;
    // Rows of C (iω I − A)⁻¹ from the transposed system.
    let adjoint = shifted.transpose().lu().solve(&ss.c.transpose().map(|v| Complex::new(v, 0.0))).ok_or_else(|| undamped(omega))?;
    let through = ss.d.abs() * u.map(|z| z.norm()) * p;
    let bound = adjoint.map(|z| z.norm()).transpose() * residual + through;
    Ok(y.iter().zip(bound.iter()).map(|(y, b)| if y.norm() <= *b { Complex::new(0.0, 0.0) } else { *y }).collect())
}

fn shifted(ss: &StateSpace, omega: f64) -> DMatrix<Complex<f64>> {
    let n = ss.a.nrows();
    DMatrix::from_fn(n, n, |i, j| Complex::new(-ss.a[(i, j)], if i == j { omega } else { 0.0 }))
}

fn undamped(omega: f64) -> Error {
    Error::NoSolution(format!("no steady state: {omega} rad/s is a natural frequency of the undamped model"))
}

/// `G(iω) u` for each input vector `u` of `excitations` (a column of the result each, every
/// output a row): one factorization of `iω I - A` for all of them.
pub fn transfer(ss: &StateSpace, omega: f64, excitations: &[DVector<Complex<f64>>]) -> Result<DMatrix<Complex<f64>>> {
    let u = DMatrix::from_columns(excitations);
    let bu = ss.b.map(|x| Complex::new(x, 0.0)) * &u;
    let x = shifted(ss, omega).lu().solve(&bu).ok_or_else(|| undamped(omega))?;
    Ok(ss.c.map(|v| Complex::new(v, 0.0)) * x + ss.d.map(|v| Complex::new(v, 0.0)) * u)
}

pub fn steady_state(model: &Model, ss: &StateSpace, omega: f64, amplitude: f64, wheels: &[Wheel]) -> Result<Vec<SteadyState>> {
    Ok(response(model, ss, omega, wheels)?.into_iter().map(|g| SteadyState { amplitude: g.norm() * amplitude, phase: g.arg() }).collect())
}
