//! White road velocity on two tracks of an isotropic surface: the exact covariance of each
//! track alone ([`super::covariance`]) plus the tracks' cross terms, which their coherence
//! `γ(n) = x K₁(x)`, `x = 2π n b` (waviness 2, tracks `b` apart), weighs. `γ` is not rational,
//! so no finite state space carries it, but it falls as `√(πx/2) e^{-x}`: the cross terms'
//! integrand over frequency is smooth, and negligible beyond `x = X_END`, where quadrature
//! on a finite band ends.

use std::f64::consts::PI;

use nalgebra::DMatrix;

use super::covariance::Covariance;
use super::quadrature::{self, Integral};
use super::weighting;
use crate::assembly::StateSpace;
use crate::road::coherence;

/// Where the cross terms' quadrature ends, in `x = ω b / v`: `γ(50) = 1.7e-21`.
const X_END: f64 = 50.0;

/// The cross terms between clusters of roads on different tracks.
pub(super) struct InterTrack {
    width: f64,
    speed: f64,
    /// Per cluster, its delay and its track's last delay.
    delays: Vec<f64>,
    ends: Vec<f64>,
    /// The clusters on different tracks, by pairs.
    pairs: Vec<(usize, usize)>,
    /// The quadrature's panels, up to `limit` rad/s.
    breakpoints: Vec<f64>,
    limit: f64,
}

impl InterTrack {
    /// `clusters` as the ride groups its roads (delay, track, roads); `None` where they are
    /// all on one track. `panels(limit)` gives the panels up to `limit` rad/s; the quadrature
    /// ends at `X_END` or at four times the fastest pole `fastest`, whichever is higher, so that
    /// beyond it the transfer functions fall (or stay, through a feedthrough) as ω grows.
    pub(super) fn new(
        clusters: &[(f64, usize, Vec<usize>)],
        width: f64,
        speed: f64,
        fastest: f64,
        panels: impl Fn(f64) -> Vec<f64>,
    ) -> Option<InterTrack> {
        let pairs: Vec<(usize, usize)> = (0..clusters.len())
            .flat_map(|a| (a + 1..clusters.len()).map(move |b| (a, b)))
            .filter(|&(a, b)| clusters[a].1 != clusters[b].1)
            .collect();
        if pairs.is_empty() {
            return None;
        }
        let delays: Vec<f64> = clusters.iter().map(|c| c.0).collect();
        let ends = clusters
            .iter()
            .map(|&(_, track, _)| clusters.iter().filter(|c| c.1 == track).map(|c| c.0).fold(f64::NEG_INFINITY, f64::max))
            .collect();
        let limit = (X_END * speed / width).max(4.0 * fastest);
        Some(InterTrack { width, speed, delays, ends, pairs, breakpoints: panels(limit), limit })
    }

    /// `Σ_pairs 2 Re(S_a conj(S_b)) γ |W|²` at `omega` for each (output, weighted), and the
    /// same sum of `2 |S_a| |S_b| |W|²` without `γ` (what bounds the integrand beyond).
    fn spectra(&self, covariance: &Covariance, c: &DMatrix<f64>, requests: &[(usize, bool)], omega: f64) -> Vec<(f64, f64)> {
        let outputs: Vec<usize> = requests.iter().map(|r| r.0).collect();
        let s = covariance.responses(c, &outputs, omega, &self.delays, &self.ends);
        let gamma = coherence::waviness_two(omega / (2.0 * PI * self.speed), self.width);
        let weight = weighting::wk(omega / (2.0 * PI)).norm_sqr();
        requests
            .iter()
            .enumerate()
            .map(|(i, &(_, weighted))| {
                let w = if weighted { weight } else { 1.0 };
                let (mut sum, mut size) = (0.0, 0.0);
                for &(a, b) in &self.pairs {
                    let (sa, sb) = (s[(i, a)], s[(i, b)]);
                    sum += 2.0 * (sa * sb.conj()).re;
                    size += 2.0 * sa.norm() * sb.norm();
                }
                (sum * gamma * w, size * w)
            })
            .collect()
    }

    /// Per (output, weighted), the cross terms' share of the variance per unit intensity,
    /// `(1/π) ∫ Σ_pairs 2 Re(S_a conj(S_b)) γ |W|² dω`, to within `relative` of the tracks'
    /// own variances `own`. Beyond the limit `Ω` the integrand is at most its size `M(Ω)`
    /// there times `γ`, and `∫_x^∞ γ < 2 γ(x)` (it falls faster than `e^{-x/2}` for `x ≥ 1`),
    /// which joins the error estimate.
    pub(super) fn variances(
        &self,
        covariance: &Covariance,
        ss: &StateSpace,
        requests: &[(usize, bool)],
        own: &[f64],
        relative: f64,
        max_panels: usize,
    ) -> Vec<Integral> {
        let outputs: Vec<usize> = requests.iter().map(|r| r.0).collect();
        let c = ss.c.select_rows(&outputs);
        let absolute: Vec<f64> = own.iter().map(|v| relative * PI * v.abs()).collect();
        let integrand = |w: f64| self.spectra(covariance, &c, requests, w).into_iter().map(|(v, _)| v).collect();
        let body = quadrature::integrate_many(integrand, &self.breakpoints, relative, &absolute, max_panels);
        let beyond = 2.0 * coherence::waviness_two(self.limit / (2.0 * PI * self.speed), self.width) * self.speed / self.width;
        body.iter()
            .zip(self.spectra(covariance, &c, requests, self.limit))
            .map(|(b, (_, size))| Integral { value: b.value / PI, error: (b.error + size * beyond) / PI })
            .collect()
    }
}
