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
    let (_, k, _, _) = puruspe::besselik(nu, x);
    2.0 / puruspe::gamma(nu) * (0.5 * x).powf(nu) * k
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
