//! A region's affine system: the laws' segments and contacts it fixes, its matrices and the
//! switching functions of its boundaries.

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};

use super::coarse::{Arguments, Coarse};
use super::{MOST_REGIONS, Piecewise, Region, dot};
use crate::assembly::{ElementValues, StateSpace, element_values};
use crate::engine::Panels;
use crate::engine::balancing::balance;
use crate::error::{Error, Result};
use crate::model::{Curve, InputKind, Model, Quantity};

/// Which part of a law a switching function moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Part {
    Stiffness,
    Damping,
    Contact,
}

/// A nonlinear element at the present parameters: its curves, static load and where its
/// extension and extension rate are, as rows over `w = [x, u, 1]`.
#[derive(Clone, Debug)]
pub(super) struct Law {
    pub(super) element: usize,
    pub(super) stiffness: Curve,
    pub(super) damping: Option<Curve>,
    /// `rayleigh.beta` times the linearized stiffness: a viscous term inside the element.
    pub(super) rayleigh: f64,
    pub(super) static_load: Option<f64>,
    pub(super) extension: Vec<f64>,
    pub(super) rate: Vec<f64>,
}

/// A boundary of a region: `s = row · w ≥ 0` inside, and the region across it.
#[derive(Clone, Debug)]
pub(super) struct Switch {
    pub(super) row: Vec<f64>,
    /// The state part of `row` times `D`: with `D⁻¹ ẍ(0)`, `s''(0)`.
    pub(super) scaled: Vec<f64>,
    /// `‖D w‖` of the state part of `row`, for the bound of `s''`.
    pub(super) weight: f64,
    /// `|w|ᵀ [|A|, |B̃|, |B|]` for the state part `w` of `row`, over `[x, u, 1, u̇]`: what a
    /// short piece's roundoff in the state can move `s` by, per unit of its length (see
    /// [`Piecewise::verdict`]).
    pub(super) drift: Vec<f64>,
    pub(super) law: usize,
    pub(super) part: Part,
    pub(super) to: u16,
}

/// A region's affine system `ẋ = A x + B u + a` over `w = [x, u, 1]` (`a` the last column of
/// `B̃ = [B | a]`), its outputs `y = [C | D̃] w`, its boundaries and the bound's data.
#[derive(Debug)]
pub(super) struct System {
    /// Which region's system it is among those built (never reused), for the pieces' keys.
    pub(super) id: u64,
    pub(super) a: DMatrix<f64>,
    pub(super) b: DMatrix<f64>,
    pub(super) outputs: DMatrix<f64>,
    pub(super) switches: Vec<Switch>,
    /// Over `[x, u, 1, u̇]`: `D⁻¹ [A², A B̃, B]`, whose product is `D⁻¹ ẍ` (the full bound's).
    pub(super) start: Panels,
    /// Over `[x, u, 1]`: the outputs that are not states, in the order of a simulator's
    /// products: what a step writes at its end.
    pub(super) ends: Panels,
    /// The Frobenius norm of `D⁻¹ A D`: the growth rate of `‖D⁻¹ ẍ‖` along a trajectory.
    pub(super) nu: f64,
    /// What the switches are functions of.
    pub(super) arguments: Arguments,
    /// What the coarse test's bound needs (see [`super::whole::Parts::bound`]).
    pub(super) coarse: Coarse,
}

/// The work space of [`System::advance_by_series`].
#[derive(Clone, Debug)]
pub(super) struct Terms {
    term: Vec<f64>,
    next: Vec<f64>,
    change: Vec<f64>,
}

impl Terms {
    pub(super) fn new(states: usize) -> Terms {
        Terms { term: vec![0.0; states], next: vec![0.0; states], change: vec![0.0; states] }
    }
}

/// Most terms [`System::advance_by_series`] sums: `(1/4)^k / k!` is below `1e-40` by then,
/// so only an entry that cancels to about zero could still be moving.
const MOST_TERMS: usize = 40;

impl System {
    /// Advances the state in `w = [x, u, 1, u̇]` by `delta` along the exact trajectory (the
    /// inputs sloped by `u̇` if `sloped`, else held), by its Taylor series: `x(δ) = x + Σ_k
    /// δᵏ/k! x⁽ᵏ⁾` with `x' = A x + B̃ [u; 1]`, `x'' = A x' + B u̇` and `x⁽ᵏ⁾ = A x⁽ᵏ⁻¹⁾`
    /// beyond. For `ν δ` up to [`super::SERIES_BOUND`]. The change is summed apart from `x`, so
    /// it keeps its own relative accuracy, and the sum stops when two terms in a row change no
    /// entry of `x(δ)`. Whether the new state is finite (else `w` is unchanged).
    pub(super) fn advance_by_series(&self, w: &mut [f64], delta: f64, sloped: bool, terms: &mut Terms) -> bool {
        let n = self.a.nrows();
        let m = self.b.ncols() - 1;
        let Terms { term, next, change } = terms;
        let (x, rest) = w.split_at_mut(n);
        multiply(&self.a, x, term, false);
        multiply(&self.b, &rest[..=m], term, true);
        term.iter_mut().for_each(|t| *t *= delta);
        change.copy_from_slice(term);
        let mut quiet = 0;
        for k in 2..=MOST_TERMS {
            multiply(&self.a, term, next, false);
            if k == 2 && sloped {
                for (j, column) in self.b.column_iter().take(m).enumerate() {
                    let rate = delta * rest[m + 1 + j];
                    next.iter_mut().zip(column.iter()).for_each(|(v, b)| *v += b * rate);
                }
            }
            let factor = delta / k as f64;
            let mut negligible = true;
            for i in 0..n {
                term[i] = next[i] * factor;
                negligible &= term[i].abs() <= f64::EPSILON / 4.0 * (x[i] + change[i]).abs();
                change[i] += term[i];
            }
            quiet = if negligible { quiet + 1 } else { 0 };
            if quiet == 2 {
                break;
            }
        }
        if !change.iter().zip(x.iter()).all(|(c, x)| (x + c).is_finite()) {
            return false;
        }
        x.iter_mut().zip(change.iter()).for_each(|(x, c)| *x += c);
        true
    }
}

/// `out = M v` (or `out += M v` with `add`), `M` with as many columns as `v` has entries.
fn multiply(matrix: &DMatrix<f64>, v: &[f64], out: &mut [f64], add: bool) {
    if !add {
        out.fill(0.0);
    }
    for (column, x) in matrix.column_iter().zip(v) {
        out.iter_mut().zip(column.iter()).for_each(|(o, a)| *o += a * x);
    }
}

impl Piecewise {
    /// The region that `w` lies in (at a boundary, the one above it: both give the same forces).
    pub(super) fn region_at(&self, w: &[f64]) -> Region {
        let mut region = Vec::with_capacity(3 * self.laws.len());
        for law in &self.laws {
            let (e, v) = (dot(&law.extension, w), dot(&law.rate, w));
            region.push(law.stiffness.segment(e) as u16);
            region.push(law.damping.as_ref().map_or(0, |d| d.segment(v)) as u16);
            region.push(law.static_load.is_none_or(|load| law.force(e, v) <= load) as u16);
        }
        region
    }

    /// The system of `region`, built on first use.
    pub(super) fn system(&mut self, region: &Region) -> Result<Arc<System>> {
        if let Some(system) = self.systems.get(region) {
            return Ok(system.clone());
        }
        let system = Arc::new(System { id: self.serial, ..self.build(region)? });
        self.serial += 1;
        if self.built.len() == MOST_REGIONS {
            let oldest = self.built.remove(0);
            if let Some(gone) = self.systems.remove(&oldest) {
                self.pieces.retain(|(id, _, _), _| *id != gone.id);
            }
        }
        self.built.push(region.clone());
        self.systems.insert(region.clone(), system.clone());
        Ok(system)
    }

    /// The system of the present region.
    pub(super) fn here(&mut self) -> Result<Arc<System>> {
        match self.systems.get(&self.region) {
            Some(system) => Ok(system.clone()),
            None => self.system(&self.region.clone()),
        }
    }

    /// A region's affine system: each law's slopes there and its constant force.
    pub(super) fn build(&self, region: &Region) -> Result<System> {
        let model = &self.model;
        let (n, m) = (self.states, self.inputs);
        let dof = model.dof();
        let mut values = element_values(model, &self.parameters);
        let mut forces = vec![0.0; model.elements.len()];
        let mut contact = vec![1.0; model.elements.len()];
        for (l, law) in self.laws.iter().enumerate() {
            let (stiffness, damping, touching) = (region[3 * l] as usize, region[3 * l + 1] as usize, region[3 * l + 2] == 1);
            let v = &mut values[law.element];
            if touching {
                let (c, c0) = law.damping.as_ref().map_or((0.0, 0.0), |d| (d.slopes[damping], d.offsets[damping]));
                v.stiffness = law.stiffness.slopes[stiffness];
                v.damping = c + law.rayleigh;
                forces[law.element] = law.stiffness.offsets[stiffness] + c0;
            } else {
                (v.stiffness, v.damping) = (0.0, 0.0);
                forces[law.element] = law.static_load.unwrap_or(0.0);
                contact[law.element] = 0.0;
            }
        }
        let ss = StateSpace::with_values(model, &self.parameters, &values);
        if !ss.is_finite() {
            return Err(Error::SingularSystem(format!("{} in region {region:?}", model.name)));
        }
        // The constant forces: each pushes along its geometry as -f g.
        let mut push = DVector::zeros(dof);
        for (v, f) in values.iter().zip(&forces) {
            push.axpy(-f, &v.geometry, 1.0);
        }
        let mass: Vec<f64> = model.coordinates.iter().map(|c| self.parameters[c.inertia]).collect();
        let mut offset = DVector::zeros(n);
        for i in 0..dof {
            offset[dof + i] = push[i] / mass[i];
        }
        let mut b = DMatrix::zeros(n, m + 1);
        b.columns_mut(0, m).copy_from(&ss.b);
        b.set_column(m, &offset);
        let mut outputs = DMatrix::zeros(model.outputs.len(), n + m + 1);
        outputs.columns_mut(0, n).copy_from(&ss.c);
        outputs.columns_mut(n, m).copy_from(&ss.d);
        for (row, output) in model.outputs.iter().enumerate() {
            outputs[(row, n + m)] = match output.quantity {
                Quantity::Acceleration(i) => offset[dof + i],
                Quantity::TireForce(e) => -forces[e],
                Quantity::Contact(e) => contact[e],
                Quantity::Point(p, 2) => {
                    let g = crate::assembly::geometry_vector(model, &model.points[p].geometry, &self.parameters);
                    g.dot(&offset.rows(dof, dof))
                }
                _ => 0.0,
            };
        }
        let (balanced, scale) = balance(&ss.a);
        let nu = balanced.norm();
        let (mut switches, arguments, argument_rows) = self.switches(region, &scale);
        let mut magnitudes = DMatrix::zeros(n, n + 2 * m + 1);
        magnitudes.columns_mut(0, n).copy_from(&ss.a.abs());
        magnitudes.columns_mut(n, m + 1).copy_from(&b.abs());
        magnitudes.columns_mut(n + m + 1, m).copy_from(&ss.b.abs());
        for s in &mut switches {
            s.drift = carried(&s.row[..n], &magnitudes);
        }
        // The switches' arguments the coarse test needs and no output gives, after the outputs.
        let arguments_hidden = self.hidden_arguments.iter().map(|&k| argument_rows[k].clone());
        let rows: Vec<Vec<f64>> = self.products.iter().map(|&o| outputs.row(o).iter().copied().collect()).chain(arguments_hidden).collect();
        let ends = DMatrix::from_fn(rows.len(), n + m + 1, |r, j| rows[r][j]);
        let a2 = &ss.a * &ss.a;
        let ab = &ss.a * &b;
        let mut start = DMatrix::zeros(n, n + 2 * m + 1);
        start.columns_mut(0, n).copy_from(&a2);
        start.columns_mut(n, m + 1).copy_from(&ab);
        start.columns_mut(n + m + 1, m).copy_from(&ss.b);
        for (i, s) in scale.iter().enumerate() {
            start.row_mut(i).scale_mut(1.0 / s);
        }
        // A finite A can still give products past f64 (A², a force over a tiny mass), which the
        // coarse test's SVD cannot take.
        if ![&b, &outputs, &start, &balanced].iter().all(|m| m.iter().all(|x| x.is_finite())) {
            return Err(Error::SingularSystem(format!("{} in region {region:?}", model.name)));
        }
        let coarse = Coarse::new(&balanced, &b, &scale);
        let (start, ends) = (Panels::new(start.as_view()), Panels::new(ends.as_view()));
        Ok(System { id: 0, a: ss.a, b, outputs, switches, start, ends, nu, arguments, coarse })
    }

    /// The boundaries of `region`: each segment's two ends and the contact's change, and what
    /// they are functions of.
    pub(super) fn switches(&self, region: &Region, scale: &[f64]) -> (Vec<Switch>, Arguments, Vec<Vec<f64>>) {
        let (n, m) = (self.states, self.inputs);
        let mut switches = Vec::new();
        let (mut arguments, mut rows) = (Arguments::default(), Vec::new());
        let weight_of = |row: &[f64]| row[..n].iter().zip(scale).map(|(w, d)| (w * d) * (w * d)).sum::<f64>().sqrt();
        // `row` is `sign` times the last argument plus its last entry: that argument's bound.
        // Its weight is its argument's: the same state part but for the sign.
        let mut add = |row: Vec<f64>, sign: f64, law: usize, part: Part, to: u16, arguments: &mut Arguments| {
            let scaled: Vec<f64> = row[..n].iter().zip(scale).map(|(w, d)| w * d).collect();
            let weight = *arguments.weights.last().expect("a switch's argument");
            let bound = arguments.bounds.last_mut().expect("a switch's argument");
            if sign > 0.0 {
                bound.0 = -row[n + m]
            } else {
                bound.1 = row[n + m]
            }
            switches.push(Switch { weight, scaled, row, law, part, to, drift: Vec::new() });
        };
        let mut argument = |row: &[f64], reads: bool, arguments: &mut Arguments| {
            let mut row = row.to_vec();
            row[n + m] = 0.0;
            arguments.push(&row, reads.then_some(n + m), weight_of(&row));
            rows.push(row);
        };
        for (l, law) in self.laws.iter().enumerate() {
            let segments = [region[3 * l] as usize, region[3 * l + 1] as usize];
            let curves = [Some(&law.stiffness), law.damping.as_ref()];
            for ((part, row), (curve, &i)) in
                [(Part::Stiffness, &law.extension), (Part::Damping, &law.rate)].into_iter().zip(curves.into_iter().zip(&segments))
            {
                let Some(curve) = curve.filter(|c| !c.breakpoints.is_empty()) else { continue };
                argument(row, law.reads_inputs(part, n..n + m), &mut arguments);
                if i > 0 {
                    add(shifted(row, 1.0, -curve.breakpoints[i - 1]), 1.0, l, part, (i - 1) as u16, &mut arguments);
                }
                if i < curve.breakpoints.len() {
                    add(shifted(row, -1.0, curve.breakpoints[i]), -1.0, l, part, (i + 1) as u16, &mut arguments);
                }
            }
            if let Some(load) = law.static_load {
                // s = ±(load - f_k(e) - f_c(ė)) with the segments' lines.
                let (k, k0) = (law.stiffness.slopes[segments[0]], law.stiffness.offsets[segments[0]]);
                let (c, c0) = law.damping.as_ref().map_or((0.0, 0.0), |d| (d.slopes[segments[1]], d.offsets[segments[1]]));
                let mut row: Vec<f64> = law.extension.iter().zip(&law.rate).map(|(e, v)| -(k * e + (c + law.rayleigh) * v)).collect();
                argument(&row, law.reads_inputs(Part::Contact, n..n + m), &mut arguments);
                row[n + m] += load - k0 - c0;
                let touching = region[3 * l + 2] == 1;
                if !touching {
                    row.iter_mut().for_each(|x| *x = -*x);
                }
                add(row, if touching { 1.0 } else { -1.0 }, l, Part::Contact, u16::from(!touching), &mut arguments);
            }
        }
        (switches, arguments, rows)
    }
}

impl Law {
    /// Whether the argument of `part` reads an input (`inputs` in its rows) in any region: the
    /// law's extension or extension rate does, or both for the contact.
    pub(super) fn reads_inputs(&self, part: Part, inputs: std::ops::Range<usize>) -> bool {
        let reads = |row: &[f64]| row[inputs.clone()].iter().any(|x| *x != 0.0);
        match part {
            Part::Stiffness => reads(&self.extension),
            Part::Damping => reads(&self.rate),
            Part::Contact => reads(&self.extension) || reads(&self.rate),
        }
    }

    /// `f_k(e) + f_c(ė)` with the element's Rayleigh term.
    pub(super) fn force(&self, e: f64, v: f64) -> f64 {
        self.stiffness.value(e) + self.damping.as_ref().map_or(0.0, |d| d.value(v)) + self.rayleigh * v
    }
}

/// The rows of element `k`'s extension `g·q - z_road` and rate `g·q̇ - v_road` over
/// `w = [x, u, 1]`.
pub(super) fn argument_rows(model: &Model, k: usize, values: &ElementValues, n: usize, m: usize) -> (Vec<f64>, Vec<f64>) {
    let dof = model.dof();
    let mut extension = vec![0.0; n + m + 1];
    let mut rate = vec![0.0; n + m + 1];
    for i in 0..dof {
        extension[i] = values.geometry[i];
        rate[dof + i] = values.geometry[i];
    }
    if let Some(r) = model.elements[k].road {
        extension[n + model.input(InputKind::RoadElevation(r))] = -1.0;
        rate[n + model.input(InputKind::RoadVelocity(r))] = -1.0;
    }
    (extension, rate)
}

/// `|w|ᵀ |M|` for the state part `w` of a switch's row and a matrix `M` of as many rows: the
/// most the rounding of `M v`, entry by entry relative to `|M| |v|`, moves the switching
/// function.
pub(super) fn carried(w: &[f64], magnitudes: &DMatrix<f64>) -> Vec<f64> {
    magnitudes.column_iter().map(|column| column.iter().zip(w).map(|(m, w)| m * w.abs()).sum()).collect()
}

/// `sign · argument + constant` as a row over `w` (the constant in the last entry).
pub(super) fn shifted(argument: &[f64], sign: f64, constant: f64) -> Vec<f64> {
    let mut row: Vec<f64> = argument.iter().map(|x| sign * x).collect();
    let last = row.len() - 1;
    row[last] += constant;
    row
}
