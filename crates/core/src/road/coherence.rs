//! Coherence of two parallel tracks `B` apart on an isotropic road surface.
//!
//! On an isotropic surface the elevation's two-dimensional spectrum depends only on the
//! magnitude of the wavenumber, `S(κ)`. A profile along the road then has the spectrum
//! `G(n) = ∫ S(√(n² + m²)) dm` and two tracks `B` apart the cross spectrum
//! `G_B(n) = ∫ S(√(n² + m²)) cos(2π m B) dm` (Kamash and Robson, "The application of isotropy in
//! road surface modelling", J. Sound Vib. 57 (1978) 89–100). For the ISO 8608 profile
//! `G(n) ∝ n^-w` the surface is `S(κ) ∝ κ^-(w+1)`; with `m = n u` and the integrals
//! `∫ (1 + u²)^-(ν+½) cos(x u) du = 2√π / Γ(ν + ½) · (x/2)^ν K_ν(x)` (Gradshteyn and Ryzhik
//! 3.771.2) and `∫ (1 + u²)^-(ν+½) du = √π Γ(ν) / Γ(ν + ½)`, both over the real line,
//!
//! `ρ(n) = G_B(n) / G(n) = 2 / Γ(ν) · (x/2)^ν · K_ν(x)`, `x = 2π n B`, `ν = w / 2`,
//!
//! real (the tracks are in phase on average) and falling from 1 at `x = 0`. For waviness 2 it
//! is the well-known `ρ = x K₁(x)`. A band limit along the road keeps `ρ` per spatial frequency.

use std::f64::consts::PI;

/// `ρ(n)` for tracks `width` apart on an isotropic surface whose profiles have waviness `w`.
/// Every function here is the pure-Rust `libm`'s, so that each platform's library draws the
/// same right track to the bit (the platform's C library, which `f64::powf` and the special
/// function crates call, rounds differently on Windows).
pub fn isotropic(n: f64, width: f64, waviness: f64) -> f64 {
    let x = 2.0 * PI * n.abs() * width;
    let nu = 0.5 * waviness;
    if x == 0.0 {
        return 1.0;
    }
    // x^ν K_ν(x) ~ √(π/2) x^(ν-½) e^-x: below 1e-250 here, and K_ν would underflow.
    if x > 600.0 {
        return 0.0;
    }
    2.0 / libm::tgamma(nu) * libm::pow(0.5 * x, nu) * libm::exp(-x) * scaled_bessel_k(nu, x)
}

/// `ρ(n)` for waviness 2, `x K₁(x)`, at a small fixed cost, for analyses that take it at every
/// quadrature node. Up to `x = 2` by its power series (Abramowitz and Stegun 9.6.11: `x K₁(x)
/// = 1 + q (2 ln(x/2) Σ t_k − Σ (ψ(k+1) + ψ(k+2)) t_k)`, `q = x²/4`, `t_k = q^k / (k! (k+1)!)`,
/// whose terms at most halve the sum); beyond, `√x eˣ K₁(x)` as a Chebyshev interpolant in
/// `2/x` through [`scaled_bessel_k`] at 32 nodes, once (its coefficients fall below 1e-19 of
/// the first by the 28th, so the interpolant is as accurate as the integral it passes
/// through, to the roundoff of its coefficients). The road generator keeps [`isotropic`],
/// whose bits its right track is drawn from; a test holds the two within 32 ε of each other.
pub fn waviness_two(n: f64, width: f64) -> f64 {
    let x = 2.0 * PI * n.abs() * width;
    if x == 0.0 {
        return 1.0;
    }
    if x > 600.0 {
        return 0.0;
    }
    if x <= 2.0 {
        const EULER: f64 = 0.577_215_664_901_532_9;
        let q = 0.25 * x * x;
        let (mut term, mut harmonic, mut plain, mut weighted) = (1.0, 0.0, 0.0, 0.0);
        for k in 0..40 {
            let next = harmonic + 1.0 / (k + 1) as f64;
            plain += term;
            weighted += (harmonic + next - 2.0 * EULER) * term;
            harmonic = next;
            term *= q / ((k + 1) * (k + 2)) as f64;
            if term < f64::EPSILON * 1e-3 * plain {
                break;
            }
        }
        return 1.0 + q * (2.0 * libm::log(0.5 * x) * plain - weighted);
    }
    let coefficients = far_coefficients();
    // Clenshaw's recurrence at t = 2 (2/x) − 1 ∈ [−1, 1).
    let t = 4.0 / x - 1.0;
    let (mut b1, mut b2) = (0.0, 0.0);
    for &c in coefficients.iter().skip(1).rev() {
        (b1, b2) = (2.0 * t * b1 - b2 + c, b1);
    }
    let scaled = t * b1 - b2 + 0.5 * coefficients[0];
    libm::sqrt(x) * libm::exp(-x) * scaled
}

/// The Chebyshev coefficients of `u ↦ √x eˣ K₁(x)`, `x = 2/u`, `u = (1 + t)/2`, over `t ∈ [−1,
/// 1]`, from its values at the 32 Chebyshev points of the first kind.
fn far_coefficients() -> &'static [f64; 32] {
    static COEFFICIENTS: std::sync::OnceLock<[f64; 32]> = std::sync::OnceLock::new();
    COEFFICIENTS.get_or_init(|| {
        const N: usize = 32;
        let angle = |k: usize, j: usize| PI * k as f64 * (j as f64 + 0.5) / N as f64;
        let values: Vec<f64> = (0..N)
            .map(|j| {
                let x = 2.0 / (0.5 * (1.0 + libm::cos(angle(1, j))));
                libm::sqrt(x) * scaled_bessel_k(1.0, x)
            })
            .collect();
        std::array::from_fn(|k| 2.0 / N as f64 * values.iter().enumerate().map(|(j, v)| v * libm::cos(angle(k, j))).sum::<f64>())
    })
}

/// `e^x K_ν(x) = ∫₀^∞ e^{-x (cosh t - 1)} cosh(ν t) dt` for `x > 0`, by the trapezoidal rule,
/// which for this integrand, even and analytic in the strip `|Im t| < π/2`, converges
/// geometrically in `1/h`: with `h ≤ 0.2` the error is below `e^{-2π·1.4/h} ≈ 1e-19` of the
/// value where `x` is small, and with `h ≤ 0.6/√x` below `e^{-2π²/(h² x)} ≈ 1e-24` where the
/// integrand narrows to a Gaussian of width `1/√x`. `cosh t - 1` is `2 sinh²(t/2)`, without
/// cancellation. The sum stops past the integrand's peak (`x sinh t = ν`) once a term no longer
/// moves it.
fn scaled_bessel_k(nu: f64, x: f64) -> f64 {
    let h = 0.2f64.min(0.6 / x.sqrt());
    let integrand = |t: f64| {
        let s = libm::sinh(0.5 * t);
        libm::exp(-2.0 * x * s * s) * libm::cosh(nu * t)
    };
    let mut sum = 0.5 * integrand(0.0);
    for k in 1.. {
        let t = k as f64 * h;
        let term = integrand(t);
        sum += term;
        if x * libm::sinh(t) > nu && term <= sum * f64::EPSILON * 1e-3 {
            break;
        }
    }
    h * sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::quadrature;

    /// The defining ratio of integrals, by quadrature: `∫₀^U (1+u²)^-(ν+½) cos(x u) du` over
    /// `∫₀^U (1+u²)^-(ν+½) du`, the tails beyond `U` bounded by `U^-2ν / 2ν`.
    fn by_quadrature(x: f64, nu: f64) -> (f64, f64) {
        let upper = 2000.0;
        let kernel = |u: f64| (1.0 + u * u).powf(-(nu + 0.5));
        let panels: Vec<f64> = (0..=40_000).map(|k| upper * k as f64 / 40_000.0).collect();
        let num = quadrature::integrate(|u| kernel(u) * (x * u).cos(), &panels, 1e-13, 1e-15, 200_000);
        let den = quadrature::integrate(kernel, &panels, 1e-13, 1e-15, 200_000);
        let tail = upper.powf(-2.0 * nu) / (2.0 * nu);
        (num.value / den.value, 2.0 * tail / den.value + num.error + den.error)
    }

    #[test]
    fn matches_the_defining_integrals() {
        for nu in [0.75, 1.0, 1.25, 1.5] {
            for x in [0.01, 0.3, 1.0, 2.5, 6.0] {
                let (expected, bound) = by_quadrature(x, nu);
                let n = x / (2.0 * PI * 1.45);
                let got = isotropic(n, 1.45, 2.0 * nu);
                assert!((got - expected).abs() <= bound + 1e-12, "nu {nu}, x {x}: {got} vs {expected} ± {bound}");
            }
        }
    }

    /// Far out, `e^x K_ν(x)` is its asymptotic series `√(π/2x) Σ a_k(ν) / x^k` (Abramowitz and
    /// Stegun 9.7.2), whose terms at `x ≥ 100` fall below 1e-17 within eight.
    #[test]
    fn far_out_the_integral_is_the_asymptotic_series() {
        for nu in [0.5, 1.0, 1.25, 2.5] {
            for x in [100.0, 250.0, 599.0] {
                let mu = 4.0 * nu * nu;
                let (mut term, mut series) = (1.0, 1.0);
                for k in 1..=8 {
                    let odd = (2 * k - 1) as f64;
                    term *= (mu - odd * odd) / (k as f64 * 8.0 * x);
                    series += term;
                }
                let expected = (PI / (2.0 * x)).sqrt() * series;
                let got = scaled_bessel_k(nu, x);
                assert!((got / expected - 1.0).abs() < 4e-15, "nu {nu}, x {x}: {got} vs {expected}");
            }
        }
    }

    /// The fixed-cost `x K₁(x)` against the integral, from the series' range through the
    /// interpolant's: the integral is accurate to a few ε; the interpolant's coefficients
    /// carry the cosine sums' roundoff, about ε √32 of the first each, and its Lebesgue
    /// constant at 32 points is about 3.2.
    #[test]
    fn the_fixed_cost_form_is_the_integral() {
        for i in 1..=3000 {
            let x = 600.0 * (i as f64 / 3000.0).powi(3);
            let n = x / (2.0 * PI * 1.45);
            let (fast, integral) = (waviness_two(n, 1.45), isotropic(n, 1.45, 2.0));
            assert!((fast - integral).abs() <= 32.0 * f64::EPSILON * integral, "x {x}: {fast} vs {integral}");
        }
        let n = 1.0 / (2.0 * PI * 1.45);
        assert!((waviness_two(n, 1.45) - 0.601_907_230_197_235).abs() < 1e-13);
        assert_eq!(waviness_two(0.0, 1.45), 1.0);
        assert_eq!(waviness_two(1e3, 1.45), 0.0);
    }

    #[test]
    fn waviness_two_is_x_k1_and_limits_hold() {
        assert_eq!(isotropic(0.0, 1.45, 2.0), 1.0);
        assert!(isotropic(1e-9, 1.45, 2.0) > 1.0 - 1e-12);
        assert_eq!(isotropic(1e3, 1.45, 2.0), 0.0);
        // x K1(x) at x = 1: K1(1) = 0.601907230197235 (Abramowitz and Stegun, table 9.8).
        let n = 1.0 / (2.0 * PI * 1.45);
        assert!((isotropic(n, 1.45, 2.0) - 0.601_907_230_197_235).abs() < 1e-13);
    }
}
