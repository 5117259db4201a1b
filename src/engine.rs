//! Exact discretization of a linear state-space system by the matrix exponential, and the
//! per-step-size cache that keeps it off the stepping path.

use nalgebra::DMatrix;

/// `x⁺ = Φ x + Γ u + S u̇`, exact for inputs that are constant (`u̇ = 0`, zero-order hold) or
/// linear (first-order hold) over the step.
#[derive(Clone, Debug)]
pub struct Discrete {
    states: usize,
    /// Row-major `[Φ | Γ]`, `states × (states + inputs)`, so that a row times `[x, u]` is the
    /// new state component.
    transition: Vec<f64>,
    /// Row-major `S = ∫₀ʰ e^{A(h-s)} B s ds`, `states × inputs`: the response to input slopes.
    slope: Vec<f64>,
}

impl Discrete {
    /// Van Loan's augmented-matrix method, with the input and its slope as extra states over
    /// the normalized step `τ = t / h`:
    /// `exp([[A h, B h, 0], [0, 0, I], [0, 0, 0]]) = [[Φ, Γ, S / h], [0, I, I], [0, 0, I]]`.
    pub fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Discrete {
        let n = a.nrows();
        let m = b.ncols();
        let mut augmented = DMatrix::zeros(n + 2 * m, n + 2 * m);
        augmented.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        augmented.view_mut((0, n), (n, m)).copy_from(&(b * h));
        augmented.view_mut((n, n + m), (m, m)).fill_with_identity();
        let e = augmented.exp();
        let transition = (0..n).flat_map(|i| (0..n + m).map(move |j| (i, j))).map(|ij| e[ij]).collect();
        let slope = (0..n).flat_map(|i| (0..m).map(move |j| (i, n + m + j))).map(|ij| e[ij] * h).collect();
        Discrete { states: n, transition, slope }
    }

    /// `Φ` and `Γ` as matrices, for analysis.
    pub fn matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.states;
        let width = self.transition.len() / n;
        let t = DMatrix::from_row_slice(n, width, &self.transition);
        (t.columns(0, n).into_owned(), t.columns(n, width - n).into_owned())
    }

    /// `S` as a matrix, for analysis.
    pub fn slope_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_row_slice(self.states, self.slope.len() / self.states, &self.slope)
    }

    /// Writes `Φ x + Γ u` into `next`, where `xu = [x, u]`, plus `S u̇` when inputs have slopes.
    pub fn step(&self, xu: &[f64], slopes: Option<&[f64]>, next: &mut [f64]) {
        let width = xu.len();
        for (row, out) in self.transition.chunks_exact(width).zip(next.iter_mut()) {
            *out = dot(row, xu);
        }
        if let Some(du) = slopes {
            for (row, out) in self.slope.chunks_exact(du.len()).zip(next.iter_mut()) {
                *out += dot(row, du);
            }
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
