//! ISO 2631-1 frequency weighting `Wk` (vertical whole-body vibration) and the comfort bands
//! of its Annex C.

use std::f64::consts::{PI, SQRT_2};

use nalgebra::{Complex, DMatrix};

/// `(b2 s² + b1 s + b0) / (s² + a1 s + a0)` as `([b2, b1, b0], [a1, a0])`.
type Biquad = ([f64; 3], [f64; 2]);

/// `Wk` as a cascade of four second-order sections: band limiting (high pass 0.4 Hz, low pass
/// 100 Hz, Q = 1/√2), acceleration–velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and
/// upward step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91).
fn sections() -> [Biquad; 4] {
    let w = |hz: f64| 2.0 * PI * hz;
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let (q1, q2, q4, q5, q6) = (1.0 / SQRT_2, 1.0 / SQRT_2, 0.63, 0.91, 0.91);
    [
        ([1.0, 0.0, 0.0], [w1 / q1, w1 * w1]),
        ([0.0, 0.0, w2 * w2], [w2 / q2, w2 * w2]),
        ([0.0, w4 * w4 / w3, w4 * w4], [w4 / q4, w4 * w4]),
        ([1.0, w5 / q5, w5 * w5], [w6 / q6, w6 * w6]),
    ]
}

/// `Wk(i 2π f)`.
pub fn wk(f: f64) -> Complex<f64> {
    let s = Complex::new(0.0, 2.0 * PI * f);
    sections().iter().map(|([b2, b1, b0], [a1, a0])| (s * s * *b2 + s * *b1 + *b0) / (s * s + s * *a1 + *a0)).product()
}

/// `Wk` as a state space `ẋ = A x + B u`, `y = C x + D u` (eight states, one input, one
/// output): each section in controllable canonical form, in series. It lets a covariance
/// analysis weigh an acceleration by appending these states.
pub fn wk_state_space() -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, f64) {
    let sections = sections();
    let n = 2 * sections.len();
    let (mut a, mut b, mut c, mut d) = (DMatrix::zeros(n, n), DMatrix::zeros(n, 1), DMatrix::zeros(1, n), 1.0);
    // The input of section k is the output of section k-1: y_{k-1} = c_prev x + d_prev u.
    for (k, ([b2, b1, b0], [a1, a0])) in sections.iter().enumerate() {
        let (i, j) = (2 * k, 2 * k + 1);
        a[(i, j)] = 1.0;
        a[(j, i)] = -a0;
        a[(j, j)] = -a1;
        // ẋ_j gets the section's input: the previous output.
        for col in 0..n {
            a[(j, col)] += c[(0, col)];
        }
        b[(j, 0)] = d;
        // This section's output: (b0 - b2 a0) x_i + (b1 - b2 a1) x_j + b2 · input.
        let mut output = c.clone() * *b2;
        output[(0, i)] += b0 - b2 * a0;
        output[(0, j)] += b1 - b2 * a1;
        c = output;
        d *= *b2;
    }
    (a, b, c, d)
}

/// ISO 2631-1 Annex C reactions to a weighted RMS acceleration (m/s²); neighbouring bands
/// overlap, so a value can fall in two.
const BANDS: [(f64, f64, &str); 6] = [
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, f64::INFINITY, "extremely uncomfortable"),
];

pub fn comfort(weighted_rms: f64) -> String {
    let names: Vec<&str> = BANDS.iter().filter(|(lo, hi, _)| weighted_rms >= *lo && weighted_rms < *hi).map(|b| b.2).collect();
    names.join(" to ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_space_is_the_weighting() {
        let (a, b, c, d) = wk_state_space();
        for k in 0..=120 {
            let f = 0.01 * 10f64.powf(k as f64 / 30.0);
            let s = Complex::new(0.0, 2.0 * PI * f);
            let shifted = DMatrix::from_fn(8, 8, |i, j| if i == j { s } else { Complex::new(0.0, 0.0) } - a[(i, j)]);
            let x = shifted.lu().solve(&b.map(|v| Complex::new(v, 0.0))).unwrap();
            let g = (c.map(|v| Complex::new(v, 0.0)) * x)[(0, 0)] + d;
            assert!((g - wk(f)).norm() <= 1e-10 * wk(f).norm(), "{f} Hz: {g} vs {}", wk(f));
        }
    }
}
