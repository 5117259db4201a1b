//! The diagonal balancing that the matrix exponential, the Lyapunov solver and the ride's
//! Gramian share: an exact similarity that puts every coordinate in its natural units.

use nalgebra::DMatrix;

/// `(D⁻¹ G D, diag D)` with `D` a diagonal of powers of two that makes each coordinate's
/// off-diagonal row and column 1-norms nearly equal (Parlett and Reinsch's iteration, the
/// scaling step of LAPACK's `gebal`). Coordinates with an empty row or column (the slope block
/// of the augmented matrix) keep their scale.
pub(crate) fn balance(g: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = g.nrows();
    let mut b = g.clone();
    let mut scale = vec![1.0; n];
    // Each pass that changes something reduces Σ (row + column norms) by 5 %, so this ends;
    // the cap only guards against pathological inputs.
    for _ in 0..64 {
        let mut changed = false;
        for i in 0..n {
            let column: f64 = (0..n).filter(|&k| k != i).map(|k| b[(k, i)].abs()).sum();
            let row: f64 = (0..n).filter(|&k| k != i).map(|k| b[(i, k)].abs()).sum();
            // An overflowed norm has no scale to even out (and would never halve).
            if column == 0.0 || row == 0.0 || !column.is_finite() || !row.is_finite() {
                continue;
            }
            let (mut c, mut r, mut f) = (column, row, 1.0);
            while c < r / 2.0 {
                c *= 2.0;
                r /= 2.0;
                f *= 2.0;
            }
            while c >= 2.0 * r {
                c /= 2.0;
                r *= 2.0;
                f /= 2.0;
            }
            if c + r < 0.95 * (column + row) {
                changed = true;
                scale[i] *= f;
                for k in 0..n {
                    b[(k, i)] *= f;
                    b[(i, k)] /= f;
                }
            }
        }
        if !changed {
            break;
        }
    }
    (b, scale)
}
