//! Globally adaptive Gauss–Kronrod (7/15-point) quadrature on finite panels and on `[a, ∞)`.
//! Written here because the Rust crates for it are unmaintained or pre-release; the rule and
//! its constants are QUADPACK's.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Weights of the 7-point Gauss rule on the odd Kronrod nodes `XGK[1], XGK[3], XGK[5], XGK[7]`.
const WG: [f64; 4] = [0.129_484_966_168_869_7, 0.279_705_391_489_276_7, 0.381_830_050_505_118_9, 0.417_959_183_673_469_4];

/// An integral with the estimate of its absolute error.
#[derive(Clone, Copy, Debug)]
pub struct Integral {
    pub value: f64,
    pub error: f64,
}

struct Panel {
    a: f64,
    b: f64,
    value: f64,
    error: f64,
}

impl PartialEq for Panel {
    fn eq(&self, other: &Self) -> bool {
        self.error == other.error
    }
}
impl Eq for Panel {}
impl PartialOrd for Panel {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Panel {
    fn cmp(&self, other: &Self) -> Ordering {
        self.error.total_cmp(&other.error)
    }
}

fn kronrod(f: &impl Fn(f64) -> f64, a: f64, b: f64) -> Panel {
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let f0 = f(centre);
    let mut kronrod = WGK[7] * f0;
    let mut gauss = WG[3] * f0;
    for (i, (&x, &w)) in XGK.iter().zip(&WGK).take(7).enumerate() {
        let pair = f(centre - half * x) + f(centre + half * x);
        kronrod += w * pair;
        if i % 2 == 1 {
            gauss += WG[i / 2] * pair;
        }
    }
    Panel { a, b, value: kronrod * half, error: ((kronrod - gauss) * half).abs() }
}

/// `∫ f` over the panels between consecutive `breakpoints`, refining the panel with the largest
/// error estimate until the total estimate is below `relative × |∫ f|` (or `absolute`), or
/// `max_panels` is reached.
pub fn integrate(
    f: impl Fn(f64) -> f64,
    breakpoints: &[f64],
    relative: f64,
    absolute: f64,
    max_panels: usize,
) -> Integral {
    let mut heap: BinaryHeap<Panel> = breakpoints.windows(2).map(|w| kronrod(&f, w[0], w[1])).collect();
    let (mut value, mut error): (f64, f64) = heap.iter().fold((0.0, 0.0), |(v, e), p| (v + p.value, e + p.error));
    while error > absolute.max(relative * value.abs()) && heap.len() < max_panels {
        let worst = heap.pop().expect("at least one panel");
        let middle = 0.5 * (worst.a + worst.b);
        let (left, right) = (kronrod(&f, worst.a, middle), kronrod(&f, middle, worst.b));
        value += left.value + right.value - worst.value;
        error += left.error + right.error - worst.error;
        heap.push(left);
        heap.push(right);
    }
    // Sum afresh: the running totals drift by roundoff over many refinements.
    let (value, error) = heap.iter().fold((0.0, 0.0), |(v, e), p| (v + p.value, e + p.error));
    Integral { value, error }
}

/// `∫_a^∞ f` for `a > 0`, through `x = a / t`, `t ∈ (0, 1]`.
pub fn integrate_to_infinity(f: impl Fn(f64) -> f64, a: f64, relative: f64, absolute: f64, max_panels: usize) -> Integral {
    let mapped = |t: f64| if t <= 0.0 { 0.0 } else { f(a / t) * a / (t * t) };
    integrate(mapped, &[0.0, 1.0], relative, absolute, max_panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_known_integrals() {
        let sine = integrate(f64::sin, &[0.0, std::f64::consts::PI], 1e-12, 0.0, 1000);
        assert!((sine.value - 2.0).abs() < 1e-13);
        // ∫_1^∞ x^-2 = 1, and a narrow peak: ∫_0^10 1/(1 + (x-5)²/ε²) = 2 ε atan(5/ε).
        let tail = integrate_to_infinity(|x| 1.0 / (x * x), 1.0, 1e-12, 0.0, 1000);
        assert!((tail.value - 1.0).abs() < 1e-12);
        let eps = 1e-3;
        let peak = integrate(|x| 1.0 / (1.0 + ((x - 5.0) / eps).powi(2)), &[0.0, 10.0], 1e-10, 0.0, 10000);
        let exact = 2.0 * eps * (5.0 / eps).atan();
        assert!((peak.value - exact).abs() <= 1e-9 * exact, "{} vs {exact}", peak.value);
    }
}
