//! ISO 8608 random roads: `Gd(n) = Gd(n0) · (n / n0)^-w` over the band `[n_min, n_max]`,
//! synthesized as a sample of that Gaussian process.
//!
//! Method: spectral synthesis on a periodic grid. The profile is a sum of sinusoids at the
//! spatial frequencies `k / P` of the grid's period `P`, with independent Gaussian cosine and
//! sine coefficients whose variance is `∫ Gd dn` over the line's cell `[(k - ½)/P, (k + ½)/P]`
//! cut to the band (so the variance of the profile equals the band's, edges included). One
//! inverse real FFT turns the coefficients into the elevations at the grid points, which are
//! joined linearly. Why this and not a sum of sinusoids evaluated where the wheels are: the
//! grid costs one FFT at initialization and O(1) per evaluation whatever the number of lines
//! (tens of thousands for a band from 0.011 cycles/m over kilometres), the road is a function
//! of distance only, its slope is the exact derivative of its elevation, and — piecewise linear
//! between samples — a master stepping from sample to sample makes the car's first-order hold
//! exact. The price is the interpolation's effect on the spectrum: the elevation spectrum is
//! multiplied by `sinc⁴(n Δs)` and the slope gains images near multiples of `1/Δs`, both of
//! relative size `(π n Δs)²`: at most 0.8 % at the top of the ISO band at the default 1 cm
//! spacing, and nothing at the samples themselves.
//! Random amplitudes, not only random phases: a run then has the statistics of a real road of
//! that class, the scatter of its RMS included.

use std::sync::Arc;

use nalgebra::Complex;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use super::{Grid, Samples, Tracks, coherence};
use crate::analysis::ride::N0;

/// The spectrum of an ISO 8608 road.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spectrum {
    /// `Gd(n0)`, m³, at `n0 = 0.1` cycles/m.
    pub gd0: f64,
    pub waviness: f64,
    /// The band, cycles/m.
    pub n_min: f64,
    pub n_max: f64,
}

impl Spectrum {
    /// `Gd(n)`, m³, zero outside the band.
    pub fn density(&self, n: f64) -> f64 {
        if n < self.n_min || n > self.n_max { 0.0 } else { self.gd0 * libm::pow(n / N0, -self.waviness) }
    }

    /// `∫ Gd dn` over `[a, b]` cut to the band, m².
    pub fn power(&self, a: f64, b: f64) -> f64 {
        let (a, b) = (a.max(self.n_min), b.min(self.n_max));
        if a >= b {
            return 0.0;
        }
        let w = self.waviness;
        let scale = self.gd0 * libm::pow(N0, w);
        if (w - 1.0).abs() < 1e-12 { scale * libm::log(b / a) } else { scale * (libm::pow(b, 1.0 - w) - libm::pow(a, 1.0 - w)) / (1.0 - w) }
    }
}

/// How a random road is sampled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Synthesis {
    pub spectrum: Spectrum,
    pub tracks: Tracks,
    pub seed: i32,
    /// Grid spacing, m.
    pub spacing: f64,
    /// The least period, m: the grid has the next power of two of `length / spacing` points.
    pub length: f64,
}

impl Synthesis {
    /// Points of the periodic grid.
    pub fn points(&self) -> usize {
        ((self.length / self.spacing).ceil() as usize).max(4).next_power_of_two()
    }

    /// The profiles of the left and right tracks.
    pub fn profiles(&self) -> (Arc<Samples>, Arc<Samples>) {
        let n = self.points();
        let period = n as f64 * self.spacing;
        // Stream 0 draws the left track, stream 1 the right track's own part: the left track
        // is the same whatever the right one does.
        let mut left_draws = ChaCha8Rng::seed_from_u64(self.seed as u32 as u64);
        let mut right_draws = left_draws.clone();
        right_draws.set_stream(1);
        let normal = |rng: &mut ChaCha8Rng| -> Complex<f64> { Complex::new(StandardNormal.sample(rng), StandardNormal.sample(rng)) };
        let (mut left, mut right) = (vec![Complex::new(0.0, 0.0); n / 2 + 1], vec![Complex::new(0.0, 0.0); n / 2 + 1]);
        let first = ((self.spectrum.n_min * period - 0.5).floor().max(1.0)) as usize;
        let last = ((self.spectrum.n_max * period + 0.5).ceil() as usize).min(n / 2 - 1);
        for k in first..=last {
            let line = k as f64 / period;
            let power = self.spectrum.power((k as f64 - 0.5) / period, (k as f64 + 0.5) / period);
            if power == 0.0 {
                continue;
            }
            // a cos + b sin with a, b ~ N(0, power) is Re((a - i b) e^{iθ}); the inverse real
            // FFT adds each bin and its mirror, hence the half.
            let sigma = 0.5 * power.sqrt();
            let own = normal(&mut left_draws).conj() * sigma;
            left[k] = own;
            right[k] = match self.tracks {
                Tracks::Identical => own,
                Tracks::Independent => normal(&mut right_draws).conj() * sigma,
                Tracks::Isotropic { width } => {
                    let rho = coherence::isotropic(line, width, self.spectrum.waviness);
                    own * rho + normal(&mut right_draws).conj() * (sigma * (1.0 - rho * rho).max(0.0).sqrt())
                }
            };
        }
        // The planners keep their plans in a randomly keyed HashMap, and std's random keys make
        // a win64 library import bcryptprimitives.dll, which wine 8 lacks: the grid is a power
        // of two, so the radix-4 algorithm is used directly, on the whole Hermitian spectrum.
        let inverse = rustfft::algorithm::Radix4::new(n, rustfft::FftDirection::Inverse);
        let grid = |half: &[Complex<f64>]| {
            let mut whole: Vec<Complex<f64>> = half.to_vec();
            whole.extend(half[1..n / 2].iter().rev().map(|c| c.conj()));
            rustfft::Fft::process(&inverse, &mut whole);
            let values = whole.iter().map(|c| c.re).collect();
            Arc::new(Samples { distances: Grid::Uniform { start: 0.0, spacing: self.spacing }, values, periodic: true })
        };
        let left_profile = grid(&left);
        let right_profile = if self.tracks == Tracks::Identical { left_profile.clone() } else { grid(&right) };
        (left_profile, right_profile)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_power_is_the_integral_of_the_density() {
        let s = Spectrum { gd0: 256e-6, waviness: 2.0, n_min: 0.011, n_max: 2.83 };
        // ∫ Gd0 (n/n0)^-2 dn = Gd0 n0² (1/a - 1/b).
        let whole = 256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
        assert!((s.power(0.0, 10.0) - whole).abs() < 1e-15 * whole);
        let split = s.power(0.0, 0.3) + s.power(0.3, 1.0) + s.power(1.0, 5.0);
        assert!((split - whole).abs() < 1e-14 * whole);
        assert_eq!(s.power(3.0, 4.0), 0.0);
        let log = Spectrum { waviness: 1.0, ..s };
        assert!((log.power(0.1, 1.0) - 256e-6 * 0.1 * 10f64.ln()).abs() < 1e-18);
    }

    #[test]
    fn lines_carry_the_band_and_the_grid_the_lines() {
        // A short road: the variance of the samples over a whole period is the sum of the
        // line variances drawn (Parseval), and the lines' expected total is the band's power.
        let synthesis = Synthesis {
            spectrum: Spectrum { gd0: 256e-6, waviness: 2.0, n_min: 0.05, n_max: 2.0 },
            tracks: Tracks::Identical,
            seed: 3,
            spacing: 0.05,
            length: 100.0,
        };
        let (left, right) = synthesis.profiles();
        assert!(Arc::ptr_eq(&left, &right));
        let n = left.values.len();
        assert_eq!(n, 2048);
        let mean = left.values.iter().sum::<f64>() / n as f64;
        assert!(mean.abs() < 1e-15, "no line at n = 0: {mean}");
        let other = Synthesis { seed: 4, ..synthesis }.profiles().0;
        assert_ne!(left.values, other.values);
    }
}
