//! ISO 2631-1 frequency weighting `Wk` (vertical whole-body vibration) and the comfort bands
//! of its Annex C.

use std::f64::consts::{PI, SQRT_2};

use nalgebra::Complex;

/// `Wk(i 2π f)`: band limiting (high pass 0.4 Hz, low pass 100 Hz, Q = 1/√2),
/// acceleration–velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and upward step
/// (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91).
pub fn wk(f: f64) -> Complex<f64> {
    let s = Complex::new(0.0, 2.0 * PI * f);
    let w = |hz: f64| 2.0 * PI * hz;
    let second_order = |wn: f64, q: f64| Complex::new(1.0, 0.0) + s / (q * wn) + s * s / (wn * wn);
    let (w1, w2, w3, w4, w5, w6) = (w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35));
    let high_pass = s * s / (w1 * w1) / second_order(w1, 1.0 / SQRT_2);
    let low_pass = Complex::new(1.0, 0.0) / second_order(w2, 1.0 / SQRT_2);
    let transition = (Complex::new(1.0, 0.0) + s / w3) / second_order(w4, 0.63);
    let step = second_order(w5, 0.91) / second_order(w6, 0.91) * (w5 * w5 / (w6 * w6));
    high_pass * low_pass * transition * step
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
