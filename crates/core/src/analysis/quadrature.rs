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

/// A panel with the Kronrod estimate and error of each integrand.
struct Panel {
    a: f64,
    b: f64,
    value: Vec<f64>,
    error: Vec<f64>,
    /// The largest error relative to its integrand's tolerance: which panel to halve next.
    priority: f64,
}

impl PartialEq for Panel {
    fn eq(&self, other: &Self) -> bool {
        self.priority == other.priority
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
        self.priority.total_cmp(&other.priority)
    }
}

fn kronrod(f: &impl Fn(f64) -> Vec<f64>, a: f64, b: f64, tolerance: &[f64]) -> Panel {
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let f0 = f(centre);
    let mut kronrod: Vec<f64> = f0.iter().map(|v| WGK[7] * v).collect();
    let mut gauss: Vec<f64> = f0.iter().map(|v| WG[3] * v).collect();
    for (i, (&x, &w)) in XGK.iter().zip(&WGK).take(7).enumerate() {
        let (left, right) = (f(centre - half * x), f(centre + half * x));
        for k in 0..kronrod.len() {
            let pair = left[k] + right[k];
            kronrod[k] += w * pair;
            if i % 2 == 1 {
                gauss[k] += WG[i / 2] * pair;
            }
        }
    }
    let error: Vec<f64> = kronrod.iter().zip(&gauss).map(|(k, g)| ((k - g) * half).abs()).collect();
    let priority = priority(&error, tolerance);
    Panel { a, b, value: kronrod.iter().map(|k| k * half).collect(), error, priority }
}

/// `∫ f` over the panels between consecutive `breakpoints`, refining the panel with the largest
/// error estimate until the total estimate is below `relative × |∫ f|` (or `absolute`), or
/// `max_panels` is reached.
pub fn integrate(f: impl Fn(f64) -> f64, breakpoints: &[f64], relative: f64, absolute: f64, max_panels: usize) -> Integral {
    integrate_many(|x| vec![f(x)], breakpoints, relative, &[absolute], max_panels)[0]
}

/// [`integrate`] for several integrands at once, evaluated together (they may share work at
/// each point): panels are halved until every integrand meets its tolerance, `absolute[k]` or
/// `relative × |∫ f_k|`, the panel halved next being the one with the largest error relative to
/// its integrand's tolerance.
pub fn integrate_many(
    f: impl Fn(f64) -> Vec<f64>,
    breakpoints: &[f64],
    relative: f64,
    absolute: &[f64],
    max_panels: usize,
) -> Vec<Integral> {
    let totals = |heap: &BinaryHeap<Panel>| {
        let mut sums = vec![(0.0, 0.0); absolute.len()];
        for p in heap {
            for (k, s) in sums.iter_mut().enumerate() {
                *s = (s.0 + p.value[k], s.1 + p.error[k]);
            }
        }
        sums
    };
    let tolerance = |sums: &[(f64, f64)]| -> Vec<f64> {
        sums.iter().zip(absolute).map(|(&(v, _), &a)| a.max(relative * v.abs()).max(f64::MIN_POSITIVE)).collect()
    };
    // A first pass with unit tolerances sets the totals the priorities are measured against;
    // they are measured afresh each time the panels double.
    let unit = vec![1.0; absolute.len()];
    let mut heap: BinaryHeap<Panel> = breakpoints.windows(2).map(|w| kronrod(&f, w[0], w[1], &unit)).collect();
    let mut sums = totals(&heap);
    let mut tol = tolerance(&sums);
    heap = heap.into_iter().map(|p| Panel { priority: priority(&p.error, &tol), ..p }).collect();
    let mut rescale_at = 2 * heap.len();
    while sums.iter().zip(&tol).any(|(&(_, e), &t)| e > t) && heap.len() < max_panels {
        let worst = heap.pop().expect("at least one panel");
        let middle = 0.5 * (worst.a + worst.b);
        let (left, right) = (kronrod(&f, worst.a, middle, &tol), kronrod(&f, middle, worst.b, &tol));
        for (k, s) in sums.iter_mut().enumerate() {
            *s = (s.0 + left.value[k] + right.value[k] - worst.value[k], s.1 + left.error[k] + right.error[k] - worst.error[k]);
        }
        heap.push(left);
        heap.push(right);
        tol = tolerance(&sums);
        if heap.len() >= rescale_at {
            heap = heap.into_iter().map(|p| Panel { priority: priority(&p.error, &tol), ..p }).collect();
            rescale_at *= 2;
        }
    }
    // Sum afresh: the running totals drift by roundoff over many refinements.
    totals(&heap).into_iter().map(|(value, error)| Integral { value, error }).collect()
}

fn priority(error: &[f64], tolerance: &[f64]) -> f64 {
    error.iter().zip(tolerance).map(|(e, t)| e / t).fold(0.0, f64::max)
}

/// `∫_a^∞ f` for `a > 0`, through `x = a / t`, `t ∈ (0, 1]`.
pub fn integrate_to_infinity(f: impl Fn(f64) -> f64, a: f64, relative: f64, absolute: f64, max_panels: usize) -> Integral {
    integrate_to_infinity_many(|x| vec![f(x)], a, relative, &[absolute], max_panels)[0]
}

/// [`integrate_to_infinity`] for several integrands at once, as [`integrate_many`].
pub fn integrate_to_infinity_many(
    f: impl Fn(f64) -> Vec<f64>,
    a: f64,
    relative: f64,
    absolute: &[f64],
    max_panels: usize,
) -> Vec<Integral> {
    let mapped = |t: f64| {
        if t <= 0.0 { vec![0.0; absolute.len()] } else { f(a / t).into_iter().map(|v| v * a / (t * t)).collect() }
    };
    integrate_many(mapped, &[0.0, 1.0], relative, absolute, max_panels)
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
