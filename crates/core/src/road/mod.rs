//! Road profiles as functions of distance along the road, for the two wheel tracks of a car:
//! flat, harmonic, a half-sine bump, an ISO 8608 random road ([`iso8608`]) and a measured
//! profile ([`measured`]). It knows nothing of FMI; the road unit serves it.
//!
//! A profile is evaluated as `z(s)` and its first three derivatives with respect to distance.
//! Sampled profiles (random and measured) are piecewise linear between their samples: the
//! slope is the exact derivative of the elevation, piecewise constant, and taken from the
//! segment ahead at a sample, so that a master stepping from sample to sample passes the car an
//! input that is linear over each step.

pub mod coherence;
pub mod iso8608;
pub mod measured;

use std::f64::consts::PI;
use std::sync::Arc;

/// The distance between a car's left and right tracks where its model gives none, m: the Road
/// unit's default `track`.
pub const DEFAULT_TRACK_WIDTH: f64 = 1.45;

/// A wheel track: the left one, or the right one `track` to its right.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// How the right track's profile relates to the left one's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tracks {
    /// Both tracks carry the same profile.
    Identical,
    /// Uncorrelated profiles of the same spectrum.
    Independent,
    /// Two parallel lines `width` apart on an isotropic surface ([`coherence::isotropic`]).
    Isotropic { width: f64 },
}

/// Elevation and its first three derivatives with respect to distance.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point {
    pub z: f64,
    pub slope: f64,
    pub curvature: f64,
    pub third: f64,
}

/// A profile sampled at increasing distances, linear in between and level beyond the ends
/// (or repeated, if periodic).
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    pub distances: Grid,
    pub values: Vec<f64>,
    /// The samples repeat with period `len × spacing` (a uniform grid only).
    pub periodic: bool,
}

/// Where samples are.
#[derive(Clone, Debug, PartialEq)]
pub enum Grid {
    Uniform { start: f64, spacing: f64 },
    Listed(Vec<f64>),
}

impl Samples {
    /// Elevation and slope at `s` (the slope of the segment that starts at or before `s`).
    pub fn at(&self, s: f64) -> Point {
        let n = self.values.len();
        let linear = |k: usize, fraction: f64, width: f64, next: f64| {
            let slope = (next - self.values[k]) / width;
            Point { z: self.values[k] + slope * fraction * width, slope, ..Point::default() }
        };
        let level = |v: f64| Point { z: v, ..Point::default() };
        match &self.distances {
            Grid::Uniform { start, spacing } => {
                let x = (s - start) / spacing;
                if self.periodic {
                    let x = x.rem_euclid(n as f64);
                    let k = (x.floor() as usize).min(n - 1);
                    return linear(k, x - k as f64, *spacing, self.values[(k + 1) % n]);
                }
                if x < 0.0 {
                    return level(self.values[0]);
                }
                // Compared as a float: beyond usize's range the index would saturate.
                if x >= (n - 1) as f64 {
                    return level(self.values[n - 1]);
                }
                let k = x.floor() as usize;
                linear(k, x - k as f64, *spacing, self.values[k + 1])
            }
            Grid::Listed(d) => {
                // The last sample at or before s.
                let k = d.partition_point(|&x| x <= s);
                if k == 0 {
                    return level(self.values[0]);
                }
                if k == n {
                    return level(self.values[n - 1]);
                }
                let width = d[k] - d[k - 1];
                linear(k - 1, (s - d[k - 1]) / width, width, self.values[k])
            }
        }
    }
}

/// A road surface: an elevation for each track as a function of distance.
#[derive(Clone, Debug, PartialEq)]
pub enum Profile {
    Flat,
    /// `z = amplitude · sin(2π s / wavelength)` on both tracks.
    Harmonic {
        amplitude: f64,
        wavelength: f64,
    },
    /// `z = height · sin(π (s − start) / length)` for `start ≤ s ≤ start + length`, on both
    /// tracks, level elsewhere.
    Bump {
        height: f64,
        length: f64,
        start: f64,
    },
    /// Sampled profiles of the left and right tracks (shared when they are the same).
    Sampled {
        left: Arc<Samples>,
        right: Arc<Samples>,
    },
}

impl Profile {
    pub fn at(&self, side: Side, s: f64) -> Point {
        match self {
            Profile::Flat => Point::default(),
            Profile::Harmonic { amplitude, wavelength } => {
                let k = 2.0 * PI / wavelength;
                let (sin, cos) = libm::sincos(k * s);
                Point {
                    z: amplitude * sin,
                    slope: amplitude * k * cos,
                    curvature: -amplitude * k * k * sin,
                    third: -amplitude * k.powi(3) * cos,
                }
            }
            Profile::Bump { height, length, start } => {
                if s < *start || s > start + length {
                    return Point::default();
                }
                let k = PI / length;
                let (sin, cos) = libm::sincos(k * (s - start));
                Point { z: height * sin, slope: height * k * cos, curvature: -height * k * k * sin, third: -height * k.powi(3) * cos }
            }
            Profile::Sampled { left, right } => match side {
                Side::Left => left.at(s),
                Side::Right => right.at(s),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn samples_are_linear_between_and_level_beyond_or_periodic() {
        let listed = Samples { distances: Grid::Listed(vec![0.0, 1.0, 3.0]), values: vec![0.0, 2.0, 1.0], periodic: false };
        assert_eq!(listed.at(0.5), Point { z: 1.0, slope: 2.0, ..Point::default() });
        // At a sample: the segment ahead.
        assert_eq!(listed.at(1.0), Point { z: 2.0, slope: -0.5, ..Point::default() });
        assert_eq!(listed.at(-1.0), Point { z: 0.0, ..Point::default() });
        assert_eq!(listed.at(7.0), Point { z: 1.0, ..Point::default() });
        let periodic = Samples { distances: Grid::Uniform { start: 0.0, spacing: 0.5 }, values: vec![0.0, 1.0, 0.0, -1.0], periodic: true };
        assert_eq!(periodic.at(0.25).z, 0.5);
        // The last sample joins the first.
        assert_eq!(periodic.at(1.75), Point { z: -0.5, slope: 2.0, ..Point::default() });
        assert_eq!(periodic.at(2.25).z, periodic.at(0.25).z);
        assert_eq!(periodic.at(-0.25).z, periodic.at(1.75).z);
        // Beyond usize's range of samples (a spacing of 1e-30 m read at 1 m): level.
        let fine = Samples { distances: Grid::Uniform { start: 0.0, spacing: 1e-30 }, values: vec![0.01, 0.02], periodic: false };
        assert_eq!(fine.at(1.0), Point { z: 0.02, ..Point::default() });
    }

    #[test]
    fn the_bump_and_the_harmonic_road_have_their_derivatives() {
        let bump = Profile::Bump { height: 0.1, length: 2.0, start: 1.0 };
        let p = bump.at(Side::Right, 2.0);
        assert!((p.z - 0.1).abs() < 1e-15 && p.slope.abs() < 1e-15);
        assert!((p.curvature + 0.1 * (PI / 2.0).powi(2)).abs() < 1e-15);
        assert_eq!(bump.at(Side::Left, 3.5), Point::default());
        let harmonic = Profile::Harmonic { amplitude: 0.01, wavelength: 4.0 };
        let (s, h) = (0.7, 1e-5);
        let (a, b) = (harmonic.at(Side::Left, s - h), harmonic.at(Side::Left, s + h));
        let p = harmonic.at(Side::Left, s);
        for (derivative, (lower, upper)) in
            [(p.slope, (a.z, b.z)), (p.curvature, (a.slope, b.slope)), (p.third, (a.curvature, b.curvature))]
        {
            assert!((derivative - (upper - lower) / (2.0 * h)).abs() < 1e-8, "{derivative}");
        }
    }
}
