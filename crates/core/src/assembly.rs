//! Generic assembly of a model's matrices from its elements, the state-space form, and the
//! undamped modes.

use nalgebra::{DMatrix, DVector};

use crate::error::{Error, Result};
use crate::model::Geometry;

use crate::model::{InputKind, Model, Quantity};

/// `M q̈ + (C + C_f) q̇ + K q = K_r z_road + C_r v_road`, with `M` diagonal and `C_f` the
/// feedback's.
#[derive(Clone, Debug)]
pub struct Mechanics {
    pub mass: DVector<f64>,
    pub damping: DMatrix<f64>,
    pub stiffness: DMatrix<f64>,
    /// `K_r` (dof × roads): how road elevations push the coordinates.
    pub road_stiffness: DMatrix<f64>,
    /// `C_r` (dof × roads): how road velocities push the coordinates.
    pub road_damping: DMatrix<f64>,
    /// `F` (elements × dof), rows `√k gᵀ`: `K = Fᵀ F`.
    pub stiffness_factor: DMatrix<f64>,
    /// What the model's feedback adds to `C`, `Σ gain g_e hᵀ` (not symmetric, so kept apart
    /// from the passive `damping` the modes are of).
    pub feedback: DMatrix<f64>,
}

/// Each element's stiffness `k`, effective damping `c + β k` and geometry vector `g`; of a
/// nonlinear element, its linearization about the static equilibrium (each characteristic's
/// slope at 0, see [`crate::model::Curve::slope_at_zero`]).
#[derive(Clone, Debug)]
pub struct ElementValues {
    pub stiffness: f64,
    pub damping: f64,
    pub geometry: DVector<f64>,
}

pub fn element_values(model: &Model, parameters: &[f64]) -> Vec<ElementValues> {
    let beta = parameters[model.beta];
    model
        .elements
        .iter()
        .map(|e| {
            let k = e.stiffness.curve(parameters).slope_at_zero();
            let c = e.damping.as_ref().map_or(0.0, |d| d.curve(parameters).slope_at_zero());
            ElementValues { stiffness: k, damping: c + beta * k, geometry: geometry_vector(model, &e.geometry, parameters) }
        })
        .collect()
}

/// A geometry as a dense vector over the coordinates.
pub fn geometry_vector(model: &Model, geometry: &Geometry, parameters: &[f64]) -> DVector<f64> {
    let mut g = DVector::zeros(model.dof());
    for (i, coefficient) in geometry {
        g[*i] += coefficient.value(parameters);
    }
    g
}

impl Mechanics {
    /// `K = Σ k g gᵀ`, `C = Σ (c + β k) g gᵀ + α M`, and the road terms of the elements that
    /// rest on a road (`e = g·q - z_road`).
    pub fn assemble(model: &Model, parameters: &[f64]) -> Mechanics {
        Mechanics::with_values(model, parameters, &element_values(model, parameters))
    }

    /// [`Mechanics::assemble`] with the elements' values given (a nonlinear model's in one of
    /// its regions).
    pub fn with_values(model: &Model, parameters: &[f64], values: &[ElementValues]) -> Mechanics {
        let n = model.dof();
        let roads = model.roads.len();
        let mass = DVector::from_iterator(n, model.coordinates.iter().map(|c| parameters[c.inertia]));
        let mut stiffness = DMatrix::zeros(n, n);
        let mut damping = DMatrix::from_diagonal(&(&mass * parameters[model.alpha]));
        let mut road_stiffness = DMatrix::zeros(n, roads);
        let mut road_damping = DMatrix::zeros(n, roads);
        let mut stiffness_factor = DMatrix::zeros(model.elements.len(), n);
        for (row, (e, v)) in model.elements.iter().zip(values).enumerate() {
            stiffness_factor.row_mut(row).copy_from(&(v.geometry.transpose() * v.stiffness.sqrt()));
            // Over the geometry's nonzero entries only: an element spans a few of a large
            // model's coordinates, and the zeros' products would add nothing (bit for bit, the
            // same sums as the dense outer product).
            let spanned: Vec<(usize, f64)> = v.geometry.iter().copied().enumerate().filter(|(_, g)| *g != 0.0).collect();
            for &(i, gi) in &spanned {
                for &(j, gj) in &spanned {
                    stiffness[(i, j)] += gi * gj * v.stiffness;
                    damping[(i, j)] += gi * gj * v.damping;
                }
            }
            if let Some(r) = e.road {
                road_stiffness.column_mut(r).axpy(v.stiffness, &v.geometry, 1.0);
                road_damping.column_mut(r).axpy(v.damping, &v.geometry, 1.0);
            }
        }
        let mut feedback = DMatrix::zeros(n, n);
        for f in &model.feedback {
            feedback += &values[f.element].geometry * geometry_vector(model, &f.geometry, parameters).transpose() * parameters[f.gain];
        }
        Mechanics { mass, damping, stiffness, road_stiffness, road_damping, stiffness_factor, feedback }
    }
}

/// `ẋ = A x + B u`, `y = C x + D u` with `x = [q, q̇]` and `u` the model's inputs (road
/// elevations and velocities).
#[derive(Clone, Debug)]
pub struct StateSpace {
    pub a: DMatrix<f64>,
    pub b: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub d: DMatrix<f64>,
}

impl StateSpace {
    pub fn new(model: &Model, parameters: &[f64]) -> StateSpace {
        StateSpace::with_values(model, parameters, &element_values(model, parameters))
    }

    /// [`StateSpace::new`] with the elements' values given (a nonlinear model's in one of its
    /// regions, the constant forces there apart).
    pub fn with_values(model: &Model, parameters: &[f64], elements: &[ElementValues]) -> StateSpace {
        let mech = Mechanics::with_values(model, parameters, elements);
        let n = model.dof();
        let m = model.inputs.len();
        let inv_mass = mech.mass.map(|x| 1.0 / x);
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        let mut b = DMatrix::zeros(2 * n, m);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -mech.stiffness[(i, j)] * inv_mass[i];
                a[(n + i, n + j)] = -(mech.damping[(i, j)] + mech.feedback[(i, j)]) * inv_mass[i];
            }
            for (column, input) in model.inputs.iter().enumerate() {
                b[(n + i, column)] = match input.kind {
                    InputKind::RoadElevation(r) => mech.road_stiffness[(i, r)],
                    InputKind::RoadVelocity(r) => mech.road_damping[(i, r)],
                    InputKind::Force(e) => elements[e].geometry[i],
                } * inv_mass[i];
            }
        }
        let elevation = |r: usize| model.input(InputKind::RoadElevation(r));
        let velocity = |r: usize| model.input(InputKind::RoadVelocity(r));
        let p = model.outputs.len();
        let mut c = DMatrix::zeros(p, 2 * n);
        let mut d = DMatrix::zeros(p, m);
        for (row, output) in model.outputs.iter().enumerate() {
            if let Some(j) = output.quantity.state(n) {
                c[(row, j)] = 1.0;
                continue;
            }
            match output.quantity {
                Quantity::Displacement(_) | Quantity::Velocity(_) => unreachable!("a state, set above"),
                Quantity::Acceleration(i) => {
                    c.row_mut(row).copy_from(&a.row(n + i));
                    d.row_mut(row).copy_from(&b.row(n + i));
                }
                Quantity::Deflection(e) => {
                    c.view_mut((row, 0), (1, n)).copy_from(&elements[e].geometry.transpose());
                    if let Some(r) = model.elements[e].road {
                        d[(row, elevation(r))] = -1.0;
                    }
                }
                Quantity::DeflectionRate(e) => {
                    c.view_mut((row, n), (1, n)).copy_from(&elements[e].geometry.transpose());
                    if let Some(r) = model.elements[e].road {
                        d[(row, velocity(r))] = -1.0;
                    }
                }
                Quantity::Contact(_) => {}
                Quantity::TireForce(e) => {
                    let v = &elements[e];
                    c.view_mut((row, 0), (1, n)).copy_from(&(v.geometry.transpose() * -v.stiffness));
                    c.view_mut((row, n), (1, n)).copy_from(&(v.geometry.transpose() * -v.damping));
                    if let Some(r) = model.elements[e].road {
                        d[(row, elevation(r))] = v.stiffness;
                        d[(row, velocity(r))] = v.damping;
                    }
                }
                Quantity::Point(k, order) => {
                    let g = geometry_vector(model, &model.points[k].geometry, parameters);
                    match order {
                        0 => c.view_mut((row, 0), (1, n)).copy_from(&g.transpose()),
                        1 => c.view_mut((row, n), (1, n)).copy_from(&g.transpose()),
                        _ => {
                            let lower = a.rows(n, n);
                            c.row_mut(row).copy_from(&(g.transpose() * lower));
                            d.row_mut(row).copy_from(&(g.transpose() * b.rows(n, n)));
                        }
                    }
                }
            }
        }
        StateSpace { a, b, c, d }
    }

    /// `parameters` with `changes` made, and their state space: every value within its bound,
    /// the characteristics in order where `order`, the matrices finite.
    pub fn checked(model: &Model, mut parameters: Vec<f64>, changes: &[(usize, f64)], order: bool) -> Result<(Vec<f64>, StateSpace)> {
        for &(i, value) in changes {
            let p = &model.parameters[i];
            if !p.bound.admits(value) {
                return Err(Error::NotPhysical { name: p.name.clone(), value, bound: p.bound.describe() });
            }
            parameters[i] = value;
        }
        if order {
            model.check_characteristics(&parameters)?;
        }
        let state_space = StateSpace::new(model, &parameters);
        if !state_space.is_finite() {
            let names: Vec<String> = changes.iter().map(|&(i, v)| format!("{} = {v}", model.parameters[i].name)).collect();
            return Err(Error::SingularSystem(names.join(", ")));
        }
        Ok((parameters, state_space))
    }

    pub fn is_finite(&self) -> bool {
        // Without an early exit, which would keep the test from being vectorized.
        [&self.a, &self.b, &self.c, &self.d].iter().all(|m| m.iter().fold(true, |finite, x| finite & x.is_finite()))
    }
}

/// Undamped modes of `K u = ω² M u`, ascending, mass-normalized (`uᵀ M u = I`), each shape
/// signed so that its largest component is positive, with the modal damping `c_r = (uᵀ C u)_rr`
/// and the damping ratio `ζ_r = c_r / (2 ω_r)`.
///
/// A rigid-body mode (`ω = 0`, nothing holds it) has no damping ratio in that sense: `ζ` is
/// 0 if it is undamped, and 1 if it is damped — it does not oscillate, as a mode with `ζ ≥ 1`
/// does not, and its free velocity decays at the rate `c_r`.
#[derive(Clone, Debug)]
pub struct Modes {
    pub omega: Vec<f64>,
    pub zeta: Vec<f64>,
    /// `c_r = 2 ζ_r ω_r` (1/s), also where `ω_r = 0`.
    pub modal_damping: Vec<f64>,
    /// Mode shapes as columns.
    pub shapes: DMatrix<f64>,
}

impl Modes {
    pub fn new(mech: &Mechanics) -> Modes {
        let n = mech.mass.len();
        let scale = mech.mass.map(|m| 1.0 / m.sqrt());
        // With K = Fᵀ F, the ω are the singular values of L = F M^-1/2 (S = M^-1/2 K M^-1/2 =
        // Lᵀ L): found to roundoff of the highest ω, where the eigenvalues ω² of S are found to
        // roundoff of the highest ω², which squares the relative loss of a low mode. Zero rows
        // make L square at least, so that the SVD gives a shape for every mode.
        let factor = &mech.stiffness_factor;
        let l = DMatrix::from_fn(factor.nrows().max(n), n, |e, j| if e < factor.nrows() { factor[(e, j)] * scale[j] } else { 0.0 });
        let svd = l.svd(false, true);
        let v_t = svd.v_t.expect("right singular vectors requested");
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
        let highest = svd.singular_values.max();
        // The SVD is backward stable: each σ is exact for a matrix within a small multiple of
        // ε ‖L‖ of L, so a σ below n ε σ_max cannot be told from 0: a rigid-body mode.
        let rigid = n as f64 * f64::EPSILON * highest;
        let omega: Vec<f64> = order.iter().map(|&k| if svd.singular_values[k] <= rigid { 0.0 } else { svd.singular_values[k] }).collect();
        let mut shapes = DMatrix::zeros(n, n);
        for (col, &k) in order.iter().enumerate() {
            let mut u = v_t.row(k).transpose().component_mul(&scale);
            let largest = u.iter().copied().fold(0.0_f64, |a, x| if x.abs() > a.abs() { x } else { a });
            if largest < 0.0 {
                u.neg_mut();
            }
            shapes.set_column(col, &u);
        }
        let modal = shapes.transpose() * &mech.damping * &shapes;
        let magnitude = shapes.abs().transpose() * mech.damping.abs() * shapes.abs();
        // c_r of an undamped rigid mode is roundoff of the |u|ᵀ |C| |u| it sums.
        let modal_damping: Vec<f64> =
            (0..n).map(|r| if modal[(r, r)].abs() <= n as f64 * f64::EPSILON * magnitude[(r, r)] { 0.0 } else { modal[(r, r)] }).collect();
        let zeta = (0..n)
            .map(|r| match (modal_damping[r], omega[r]) {
                (c, w) if w > 0.0 => c / (2.0 * w),
                (c, _) if c > 0.0 => 1.0,
                _ => 0.0,
            })
            .collect();
        Modes { omega, zeta, modal_damping, shapes }
    }

    /// Whether mode `r` is a rigid-body mode.
    pub fn is_rigid(&self, r: usize) -> bool {
        self.omega[r] == 0.0
    }

    /// Whether every velocity decays: no free motion that no damper reaches. With `M > 0` and
    /// `C`, `K ≥ 0` that is the case unless some `u` of one eigenspace of `K u = ω² M u` has
    /// `C u = 0`, i.e. unless the block of `uᵀ C u` over an eigenspace is singular; modes whose
    /// `ω` differ by less than `ω`'s roundoff count as one eigenspace, the rigid ones as one.
    /// Then every displacement decays too but those of the rigid-body modes.
    pub fn all_damped(&self, mech: &Mechanics) -> bool {
        let n = self.omega.len();
        let highest = self.omega.iter().copied().fold(0.0, f64::max);
        let modal = self.shapes.transpose() * &mech.damping * &self.shapes;
        let magnitude = self.shapes.abs().transpose() * mech.damping.abs() * self.shapes.abs();
        let mut start = 0;
        while start < n {
            let mut end = start + 1;
            while end < n && self.omega[end] - self.omega[end - 1] <= n as f64 * f64::EPSILON * highest {
                end += 1;
            }
            let block = modal.view((start, start), (end - start, end - start)).into_owned();
            let scale = magnitude.view((start, start), (end - start, end - start)).iter().copied().fold(0.0, f64::max);
            if block.symmetric_eigenvalues().min() <= n as f64 * f64::EPSILON * scale {
                return false;
            }
            start = end;
        }
        true
    }

    /// Whether coordinate `i` moves with a rigid-body mode: its component in a rigid shape is
    /// beyond the roundoff of that shape.
    pub fn moves_rigidly(&self, i: usize) -> bool {
        let n = self.omega.len();
        let rigid = self.shapes.column_iter().zip(&self.omega).filter(|(_, w)| **w == 0.0);
        rigid.map(|(u, _)| u).any(|u| u[i].abs() > n as f64 * f64::EPSILON * u.amax())
    }
}
