//! Response to white-noise forces of level `S0` (two-sided, rad/s) on the wheels, uncorrelated
//! between wheels — the thesis' §3.3 case. Two answers: the thesis' modal approximation that
//! keeps only the diagonal of `uᵀ S_F u`, and the exact stationary covariance.

use nalgebra::DMatrix;

use crate::assembly::{Mechanics, Modes, StateSpace, element_values};
use crate::engine::lyapunov;
use crate::error::{Error, Result};
use crate::model::Model;

/// Mean square of one coordinate; `None` where it has none: a coordinate that moves with a
/// rigid-body mode wanders off as a random walk.
#[derive(Clone, Debug)]
pub struct MeanSquare {
    pub coordinate: String,
    /// `Σ_r u_ir² (S_f)_rr ω_r / (4 ζ_r)` with `S_f = Ω⁻² uᵀ S_F u Ω⁻²`.
    pub modal_diagonal: Option<f64>,
    /// `P_ii` of `A P + P Aᵀ + B_F S0 B_Fᵀ = 0`.
    pub exact: Option<f64>,
}

/// Directions in which the road forces act: the geometry vector of each element that rests on
/// a road (the tire on its wheel; for the one-DOF car, the suspension on the body).
pub fn force_directions(model: &Model, parameters: &[f64]) -> Vec<nalgebra::DVector<f64>> {
    model.elements.iter().zip(element_values(model, parameters)).filter(|(e, _)| e.road.is_some()).map(|(_, v)| v.geometry).collect()
}

pub fn wheel_force_response(model: &Model, parameters: &[f64], s0: f64) -> Result<Vec<MeanSquare>> {
    let mech = Mechanics::assemble(model, parameters);
    let modes = Modes::new(&mech);
    if !modes.all_damped(&mech) {
        return Err(undamped(model));
    }
    let n = model.dof();
    let forces = force_directions(model, parameters);
    let mut force_density = DMatrix::zeros(n, n);
    for g in &forces {
        force_density += g * g.transpose() * s0;
    }
    let u = &modes.shapes;
    let inverse_square = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(n, modes.omega.iter().map(|w| 1.0 / (w * w))));
    let modal_forces = &inverse_square * u.transpose() * &force_density * u * &inverse_square;

    // The state without the rigid-body displacements, which are random walks: [η, q̇] with
    // q = U_f η + (rigid), η̇ = U_fᵀ M q̇ over the flexible shapes U_f, and K q = K U_f η since
    // K has the rigid shapes as its kernel. Without rigid modes that is x = [q, q̇] itself.
    let flexible: Vec<usize> = (0..n).filter(|&r| !modes.is_rigid(r)).collect();
    let (a, to_q) = if flexible.len() == n {
        (StateSpace::new(model, parameters).a, DMatrix::identity(n, n))
    } else {
        let shapes = u.select_columns(&flexible);
        let f = flexible.len();
        let mut a = DMatrix::zeros(f + n, f + n);
        a.view_mut((0, f), (f, n)).copy_from(&(shapes.transpose() * DMatrix::from_diagonal(&mech.mass)));
        for i in 0..n {
            for j in 0..f {
                a[(f + i, j)] = -(mech.stiffness.row(i) * shapes.column(j))[0] / mech.mass[i];
            }
            for j in 0..n {
                a[(f + i, f + j)] = -mech.damping[(i, j)] / mech.mass[i];
            }
        }
        (a, shapes)
    };
    let states = a.nrows();
    let mut bf = DMatrix::zeros(states, forces.len());
    for (j, g) in forces.iter().enumerate() {
        for i in 0..n {
            bf[(states - n + i, j)] = g[i] / mech.mass[i];
        }
    }
    let p = lyapunov::continuous(&a, &(&bf * bf.transpose() * s0)).ok_or_else(|| undamped(model))?;
    let f = to_q.ncols();
    let displacements = &to_q * p.view((0, 0), (f, f)) * to_q.transpose();
    Ok((0..n)
        .map(|i| {
            let free = modes.moves_rigidly(i);
            MeanSquare {
                coordinate: model.states[i].0.clone(),
                modal_diagonal: (!free).then(|| {
                    (0..n)
                        .filter(|&r| !modes.is_rigid(r))
                        .map(|r| u[(i, r)].powi(2) * modal_forces[(r, r)] * modes.omega[r] / (4.0 * modes.zeta[r]))
                        .sum()
                }),
                exact: (!free).then(|| displacements[(i, i)]),
            }
        })
        .collect())
}

/// Why a random response has no stationary value.
pub fn undamped(model: &Model) -> Error {
    Error::NoSolution(format!(
        "{} has a free motion that no damper reaches (an undamped mode, or an undamped rigid-body mode): its \
         response to white noise grows without bound",
        model.name
    ))
}
