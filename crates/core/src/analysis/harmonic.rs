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

/// Complex amplitudes of every output per unit road amplitude.
pub fn response(model: &Model, ss: &StateSpace, omega: f64, wheels: &[Wheel]) -> Result<Vec<Complex<f64>>> {
    let mut u = DVector::<Complex<f64>>::zeros(ss.b.ncols());
    for (j, w) in wheels.iter().enumerate() {
        let z = Complex::from_polar(w.sign, -omega * w.delay);
        u[model.input(InputKind::RoadElevation(j))] = z;
        u[model.input(InputKind::RoadVelocity(j))] = z * Complex::new(0.0, omega);
    }
    Ok(transfer(ss, omega, &[u])?.column(0).iter().copied().collect())
}

/// `G(iω) u` for each input vector `u` of `excitations` (a column of the result each, every
/// output a row): one factorization of `iω I - A` for all of them.
pub fn transfer(ss: &StateSpace, omega: f64, excitations: &[DVector<Complex<f64>>]) -> Result<DMatrix<Complex<f64>>> {
    let n = ss.a.nrows();
    let u = DMatrix::from_columns(excitations);
    let shifted: DMatrix<Complex<f64>> = DMatrix::from_fn(n, n, |i, j| Complex::new(-ss.a[(i, j)], if i == j { omega } else { 0.0 }));
    let bu = ss.b.map(|x| Complex::new(x, 0.0)) * &u;
    let x = shifted
        .lu()
        .solve(&bu)
        .ok_or_else(|| Error::NoSolution(format!("no steady state: {omega} rad/s is a natural frequency of the undamped model")))?;
    Ok(ss.c.map(|v| Complex::new(v, 0.0)) * x + ss.d.map(|v| Complex::new(v, 0.0)) * u)
}

pub fn steady_state(model: &Model, ss: &StateSpace, omega: f64, amplitude: f64, wheels: &[Wheel]) -> Result<Vec<SteadyState>> {
    Ok(response(model, ss, omega, wheels)?.into_iter().map(|g| SteadyState { amplitude: g.norm() * amplitude, phase: g.arg() }).collect())
}
