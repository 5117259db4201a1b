//! Exact discretization of a linear state-space system by the matrix exponential, and the
//! per-step-size cache that keeps it off the stepping path.

use nalgebra::DMatrix;

/// `x⁺ = Φ x + Γ u`, exact for inputs held constant over the step (zero-order hold).
#[derive(Clone, Debug)]
pub struct Discrete {
    states: usize,
    /// Row-major `[Φ | Γ]`, `states × (states + inputs)`, so that a row times `[x, u]` is the
    /// new state component.
    transition: Vec<f64>,
}

impl Discrete {
    /// Van Loan's augmented-matrix method: `exp([[A, B], [0, 0]] h) = [[Φ, Γ], [0, I]]`.
    pub fn zero_order_hold(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Discrete {
        let n = a.nrows();
        let m = b.ncols();
        let mut augmented = DMatrix::zeros(n + m, n + m);
        augmented.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        augmented.view_mut((0, n), (n, m)).copy_from(&(b * h));
        let e = augmented.exp();
        let transition = (0..n).flat_map(|i| (0..n + m).map(move |j| (i, j))).map(|ij| e[ij]).collect();
        Discrete { states: n, transition }
    }

    pub fn is_finite(&self) -> bool {
        self.transition.iter().all(|x| x.is_finite())
    }

    /// `Φ` and `Γ` as matrices, for analysis.
    pub fn matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.states;
        let width = self.transition.len() / n;
        let t = DMatrix::from_row_slice(n, width, &self.transition);
        (t.columns(0, n).into_owned(), t.columns(n, width - n).into_owned())
    }

    /// Writes `Φ x + Γ u` into `next`, where `xu = [x, u]`.
    pub fn step(&self, xu: &[f64], next: &mut [f64]) {
        let width = xu.len();
        for (row, out) in self.transition.chunks_exact(width).zip(next.iter_mut()) {
            *out = dot(row, xu);
        }
    }
}

pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Discretizations for the step sizes in use, most recent first. A master that alternates a
/// few step sizes (variable steps, a shortened last step) never recomputes an exponential.
#[derive(Clone, Debug, Default)]
pub struct StepCache {
    entries: Vec<(u64, Discrete)>,
}

impl StepCache {
    const CAPACITY: usize = 8;

    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// The discretization for step `h`, computed with `make` if it is not cached.
    pub fn get(&mut self, h: f64, make: impl FnOnce() -> Discrete) -> &Discrete {
        let key = h.to_bits();
        match self.entries.iter().position(|(k, _)| *k == key) {
            Some(0) => {}
            Some(i) => self.entries[..=i].rotate_right(1),
            None => {
                self.entries.truncate(Self::CAPACITY - 1);
                self.entries.insert(0, (key, make()));
            }
        }
        &self.entries[0].1
    }
}
