//! Ride on an ISO 8608 road: a profile of waviness 2, so at constant speed the road velocity
//! under a wheel is white. Wheels on one track see the same profile, each delayed by its
//! distance behind the foremost wheel; different tracks are uncorrelated, identical, or two
//! lines of an isotropic surface ([`crate::road::Tracks`]).
//!
//! Under white road velocity on independent or identical tracks the car is a finite linear
//! system driven by white noise and its delayed copies, and mean squares are its exact
//! stationary covariance ([`super::covariance`]: Lyapunov solutions, the delays' cross terms
//! carried by `e^{Aτ}`), the Wk filter appended as states. Otherwise (a band, partial
//! coherence) they are integrals of the output spectrum over frequency, computed by adaptive
//! Gauss–Kronrod quadrature on panels between the natural frequencies and a mapped tail to
//! infinity, refined until the estimated error is below `RELATIVE_TOLERANCE` of the value.

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix, DVector};

use super::covariance::Covariance;
use super::inter_track::InterTrack;
use super::quadrature::{self, Integral};
use super::resolvent::Resolvent;
use super::weighting;
use crate::assembly::{ElementValues, Mechanics, Modes, StateSpace, element_values};
use crate::error::{Error, Result};
use crate::model::{ElementKind, Expr, InputKind, Model, Motion, Point, Quantity};
use crate::road::{Tracks, coherence};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.80665;
/// ISO 8608 reference spatial frequency, cycles/m.
pub const N0: f64 = 0.1;
/// ISO 8608's band of spatial frequencies, cycles/m: the spectrum its classes are defined on.
pub const ISO_8608_BAND: (f64, f64) = (0.011, 2.83);
pub const RELATIVE_TOLERANCE: f64 = 1e-9;
const MAX_PANELS: usize = 40_000;

/// ISO 8608 road classes A–H: geometric mean of `Gd(n0)`, m³.
pub const ROAD_CLASSES: [(char, f64); 8] =
    [('A', 16e-6), ('B', 64e-6), ('C', 256e-6), ('D', 1024e-6), ('E', 4096e-6), ('F', 16384e-6), ('G', 65536e-6), ('H', 262144e-6)];

pub fn road_class(name: &str) -> Result<f64> {
    let mut chars = name.chars();
    match (chars.next().map(|c| c.to_ascii_uppercase()), chars.next()) {
        (Some(c), None) => ROAD_CLASSES.iter().find(|(k, _)| *k == c).map(|(_, g)| *g),
        _ => None,
    }
    .ok_or_else(|| Error::Invalid(format!("unknown road class {name:?}: ISO 8608 classes are A to H")))
}

/// Intensity `q` of the white road velocity, `E[v(t) v(t+τ)] = q δ(τ)`, at `speed` (m/s):
/// `q = 2π² n0² Gd(n0) v`.
pub fn velocity_intensity(gd: f64, speed: f64) -> f64 {
    2.0 * PI * PI * N0 * N0 * gd * speed
}

/// ISO 8608's band as temporal frequencies at `speed` (m/s), Hz.
pub fn iso_band(speed: f64) -> (f64, f64) {
    (ISO_8608_BAND.0 * speed, ISO_8608_BAND.1 * speed)
}

/// A model running over a road.
pub struct Ride {
    state_space: StateSpace,
    /// Input columns of each road's elevation and velocity.
    road_inputs: Vec<(usize, usize)>,
    intensity: f64,
    /// Groups of roads that see one profile at one delay (one track, or identical tracks):
    /// their delay, track and members. Summing each group's transfer functions before
    /// squaring keeps the spectrum non-negative where they cancel (a roll under one profile).
    clusters: Vec<(f64, usize, Vec<usize>)>,
    /// The pairs of clusters that correlate, at one delay and at different ones.
    aligned: Vec<ClusterPair>,
    oscillating: Vec<ClusterPair>,
    tracks: Tracks,
    speed: f64,
    /// Per output: whether its spectrum has a pole at ω = 0 (see [`drifts`]).
    drifts: Vec<bool>,
    /// Band limit of the road spectrum, rad/s (`None`: the whole white spectrum).
    max_omega: Option<f64>,
    /// The quadrature's panels; empty where `covariance` answers alone.
    breakpoints: Vec<f64>,
    /// What the quadrature's panels are built from: the band in rad/s and the natural frequencies.
    band_omega: (Option<f64>, Option<f64>),
    natural: Vec<f64>,
    covariance: Option<Covariance>,
    /// Each cluster's transfer functions, for the quadrature.
    resolvent: Resolvent,
    /// With `covariance` of each track alone, the isotropic tracks' cross terms, and per
    /// output whether it drifts under one track alone (a roll that the tracks' elevations
    /// cancel only together: the whole spectrum is integrated for it).
    inter_track: Option<(InterTrack, Vec<bool>)>,
}

/// The RMS of an output, or why it has none.
#[derive(Clone, Copy, Debug)]
pub enum Rms {
    Finite {
        rms: f64,
        relative_error: f64,
    },
    /// The output feeds through road velocity directly (a damper on the road), so its
    /// spectrum does not decay, or it follows the road's elevation or a rigid-body mode's
    /// drift, so its spectrum has a pole at ω = 0: the white road gives it infinite variance.
    Unbounded,
}

impl Rms {
    pub fn value(self) -> Option<f64> {
        match self {
            Rms::Finite { rms, .. } => Some(rms),
            Rms::Unbounded => None,
        }
    }
}

/// The `(output, weighted)` pairs a quadrature integrates, with their distinct outputs (each
/// cluster's transfer functions are formed once per output) and each pair's row among them:
/// found once, used at every frequency.
struct Requests {
    list: Vec<(usize, bool)>,
    outputs: Vec<usize>,
    rows: Vec<usize>,
}

impl Requests {
    fn new(list: Vec<(usize, bool)>) -> Requests {
        let mut outputs: Vec<usize> = list.iter().map(|r| r.0).collect();
        outputs.sort_unstable();
        outputs.dedup();
        let rows = list.iter().map(|r| outputs.partition_point(|&o| o < r.0)).collect();
        Requests { list, outputs, rows }
    }
}

/// Two clusters whose profiles correlate: on one profile (one track, or identical tracks),
/// or on two isotropic tracks (`across`, weighed by their coherence); `a`'s delay less `b`'s.
struct ClusterPair {
    a: usize,
    b: usize,
    across: bool,
    delay: f64,
}

impl Ride {
    /// `tracks` says how the profiles of different tracks relate; the road spectrum spans
    /// `band` = (lowest, highest) frequency in Hz, 0 and ∞ where `None`. A model whose free
    /// motion that no damper reaches has no stationary response and is refused; one with
    /// damped rigid-body modes has one for the outputs that do not drift with them.
    pub fn new(model: &Model, parameters: &[f64], gd: f64, speed: f64, tracks: Tracks, band: (Option<f64>, Option<f64>)) -> Result<Ride> {
        Ride::with_values(model, parameters, &element_values(model, parameters), gd, speed, tracks, band)
    }

    /// [`Ride::new`] with the elements' values given (a nonlinear model's equivalent
    /// linearization).
    pub fn with_values(
        model: &Model,
        parameters: &[f64],
        values: &[ElementValues],
        gd: f64,
        speed: f64,
        tracks: Tracks,
        band: (Option<f64>, Option<f64>),
    ) -> Result<Ride> {
        let state_space = StateSpace::with_values(model, parameters, values);
        let mech = Mechanics::with_values(model, parameters, values);
        let modes = Modes::new(&mech);
        if !modes.all_damped(&mech) {
            return Err(super::random::undamped(model));
        }
        let delays = model.road_delays(parameters, speed);
        let mut clusters: Vec<(f64, usize, Vec<usize>)> = Vec::new();
        for (j, (road, delay)) in model.roads.iter().zip(delays).enumerate() {
            let same = |&&mut (d, k, _): &&mut (f64, usize, Vec<usize>)| d == delay && (k == road.track || tracks == Tracks::Identical);
            match clusters.iter_mut().find(same) {
                Some(cluster) => cluster.2.push(j),
                None => clusters.push((delay, road.track, vec![j])),
            }
        }
        let (min_frequency, max_frequency) = band;
        let rigid = (0..model.dof()).filter(|&r| modes.is_rigid(r)).count();
        let max_omega = max_frequency.map(|f| 2.0 * PI * f);
        let road_inputs: Vec<(usize, usize)> =
            (0..model.roads.len()).map(|r| (model.input(InputKind::RoadElevation(r)), model.input(InputKind::RoadVelocity(r)))).collect();
        // At ω = 0 every coherence is 1 but that of independent tracks: those are the groups
        // whose residues add. A band above 0 leaves the pole out.
        let drifts = match min_frequency {
            Some(f) if f > 0.0 => vec![false; state_space.c.nrows()],
            _ => {
                let groups: Vec<Vec<usize>> = match tracks {
                    Tracks::Independent => {
                        let mut keys: Vec<usize> = model.roads.iter().map(|r| r.track).collect();
                        keys.sort_unstable();
                        keys.dedup();
                        keys.iter().map(|&k| (0..model.roads.len()).filter(|&j| model.roads[j].track == k).collect()).collect()
                    }
                    Tracks::Identical | Tracks::Isotropic { .. } => vec![(0..model.roads.len()).collect()],
                };
                drifts(&state_space, &road_inputs, &groups, rigid)
            }
        };
        // White road velocity makes the car a finite system driven by white noise where any two
        // clusters see one profile or uncorrelated ones: then each source of profile (a track,
        // or both where they are identical) is one noise, and its clusters its delayed copies.
        // Isotropic tracks are each such a source too, their cross terms added by quadrature.
        let sources: Vec<Vec<usize>> = match tracks {
            Tracks::Identical => vec![(0..clusters.len()).collect()],
            Tracks::Independent | Tracks::Isotropic { .. } => {
                let mut keys: Vec<usize> = clusters.iter().map(|c| c.1).collect();
                keys.sort_unstable();
                keys.dedup();
                keys.iter().map(|&t| (0..clusters.len()).filter(|&k| clusters[k].1 == t).collect()).collect()
            }
        };
        let covariance = if band == (None, None) && rigid == 0 {
            let delayed: Vec<(f64, Vec<usize>)> = clusters.iter().map(|(delay, _, roads)| (*delay, roads.clone())).collect();
            Covariance::new(&state_space, &road_inputs, &delayed, sources.clone())
        } else {
            None
        };
        let band_omega = (min_frequency.map(|f| 2.0 * PI * f), max_omega);
        let inter_track = match (tracks, &covariance) {
            (Tracks::Isotropic { width }, Some(_)) => {
                let fastest = state_space.a.complex_eigenvalues().iter().map(|l| l.norm()).fold(0.0, f64::max);
                InterTrack::new(&clusters, width, speed, fastest, |limit| breakpoints(&state_space, &modes.omega, (None, Some(limit)))).map(
                    |cross| {
                        let groups: Vec<Vec<usize>> =
                            sources.iter().map(|source| source.iter().flat_map(|&k| clusters[k].2.iter().copied()).collect()).collect();
                        (cross, self::drifts(&state_space, &road_inputs, &groups, rigid))
                    },
                )
            }
            _ => None,
        };
        let breakpoints =
            if covariance.is_some() && inter_track.is_none() { Vec::new() } else { breakpoints(&state_space, &modes.omega, band_omega) };
        let intensity = velocity_intensity(gd, speed);
        let natural = modes.omega;
        let columns: Vec<Vec<(usize, usize)>> =
            clusters.iter().map(|(_, _, roads)| roads.iter().map(|&j| road_inputs[j]).collect()).collect();
        let resolvent = Resolvent::new(&state_space, &columns);
        let (aligned, oscillating) = (0..clusters.len())
            .flat_map(|a| (a + 1..clusters.len()).map(move |b| (a, b)))
            .filter_map(|(a, b)| {
                let across = clusters[a].1 != clusters[b].1 && tracks != Tracks::Identical;
                (!across || tracks != Tracks::Independent).then_some(ClusterPair { a, b, across, delay: clusters[a].0 - clusters[b].0 })
            })
            .partition(|pair| pair.delay == 0.0);
        Ok(Ride {
            resolvent,
            aligned,
            oscillating,
            state_space,
            road_inputs,
            intensity,
            clusters,
            tracks,
            speed,
            max_omega,
            breakpoints,
            band_omega,
            natural,
            covariance,
            inter_track,
            drifts,
        })
    }

    /// The same ride computed by quadrature even where the covariance is exact: for checking
    /// one against the other.
    pub fn by_quadrature(mut self) -> Ride {
        if self.covariance.take().is_some() {
            self.breakpoints = breakpoints(&self.state_space, &self.natural, self.band_omega);
        }
        self.inter_track = None;
        self
    }

    /// How the mean squares are computed.
    pub fn method(&self) -> &'static str {
        match (&self.covariance, &self.inter_track) {
            (Some(_), Some(_)) => {
                "exact stationary covariance of each track (Lyapunov equations, balanced and refined; wheelbase delays by the exponential of A), Wk's states appended; the isotropic tracks' cross terms by adaptive Gauss-Kronrod 7/15 over frequency, to where their coherence falls below 2e-21"
            }
            (Some(_), None) => {
                "exact stationary covariance (Lyapunov equations, balanced and refined; wheelbase delays by the exponential of A), Wk's states appended"
            }
            (None, _) => "adaptive Gauss-Kronrod 7/15 over frequency, panels between the natural frequencies, mapped tail to infinity",
        }
    }

    /// One-sided power spectral density (per Hz) of output `output` at `f` Hz, optionally
    /// weighted: `G(f) = 2 q Σ_groups |Σ_j e^{-iωτ_j} H_j(ω)|² |W(f)|²`.
    pub fn psd(&self, output: usize, f: f64, weighted: bool) -> f64 {
        2.0 * self.intensity * self.spectra(&Requests::new(vec![(output, weighted)]), 2.0 * PI * f)[0]
    }

    /// `Σ_groups |Σ_j e^{-iωτ_j} H_j(ω)|² |W|²` at `omega` rad/s for each (output, weighted).
    fn spectra(&self, requests: &Requests, omega: f64) -> Vec<f64> {
        let (mut smooth, cross) = self.spectra_parts(requests, omega);
        let at = omega.max(1e-9);
        let phases: Vec<Complex<f64>> = self.oscillating.iter().map(|pair| Complex::from_polar(2.0, -at * pair.delay)).collect();
        for (value, cross) in smooth.iter_mut().zip(cross.chunks_exact(phases.len().max(1))) {
            *value += cross.iter().zip(&phases).map(|(p, phase)| (p * phase).re).sum::<f64>();
        }
        smooth
    }

    /// Each requested spectrum split into the terms that do not oscillate in ω (each cluster
    /// of roads with itself and with clusters of equal delay) and, for each pair of clusters
    /// in `oscillating` (delays differing by `Δτ`), the smooth factor `P = H_a conj(H_b) γ
    /// |W|²` of its cross term `2 Re(P e^{-iωΔτ})`, row-major per request. One resolvent
    /// and one coherence serve every request.
    fn spectra_parts(&self, requests: &Requests, omega: f64) -> (Vec<f64>, Vec<Complex<f64>>) {
        let omega = omega.max(1e-9);
        let h = self.resolvent.at(&requests.outputs, omega);
        let clusters = self.clusters.len();
        let weight = weighting::wk(omega / (2.0 * PI)).norm_sqr();
        // The coherence of two tracks at this spatial frequency (waviness 2); on one track 1.
        let across = match self.tracks {
            Tracks::Isotropic { width } => coherence::waviness_two(omega / (2.0 * PI * self.speed), width),
            Tracks::Identical | Tracks::Independent => 1.0,
        };
        let gamma = |pair: &ClusterPair| if pair.across { across } else { 1.0 };
        let mut smooth = Vec::with_capacity(requests.list.len());
        let mut cross = Vec::with_capacity(requests.list.len() * self.oscillating.len());
        for (&(_, weighted), &row) in requests.list.iter().zip(&requests.rows) {
            let w = if weighted { weight } else { 1.0 };
            let sums = &h[row * clusters..(row + 1) * clusters];
            let own: f64 = sums.iter().map(|s| s.norm_sqr()).sum::<f64>()
                + self.aligned.iter().map(|pair| 2.0 * (sums[pair.a] * sums[pair.b].conj()).re * gamma(pair)).sum::<f64>();
            smooth.push(own * w);
            cross.extend(self.oscillating.iter().map(|pair| sums[pair.a] * sums[pair.b].conj() * (w * gamma(pair))));
        }
        (smooth, cross)
    }

    /// RMS of an output: `σ² = (q / π) ∫_0^∞ spectrum dω`.
    pub fn rms(&self, output: usize, weighted: bool) -> Rms {
        self.rms_many(&[(output, weighted)])[0]
    }

    /// RMS of each (output, weighted), the quadratures sharing each frequency's resolvent.
    ///
    /// Beyond the last breakpoint `Ω` (512 times the highest natural frequency) the smooth
    /// part is integrated to infinity through a mapped interval, and each oscillating cross
    /// term by parts: `∫_Ω^∞ P e^{-iωΔ} dω = P(Ω) e^{-iΩΔ} / (iΔ) + R` with
    /// `|R| ≤ 2 |P'(Ω)| / Δ²` (second mean value theorem, `|P'|` decreasing that far out),
    /// which joins the error estimate.
    pub fn rms_many(&self, requests: &[(usize, bool)]) -> Vec<Rms> {
        let mut out = vec![Rms::Unbounded; requests.len()];
        let (mut asked, mut exact) = (Vec::new(), Vec::new());
        // Outputs with the same row of C and D (a driver over the quarter car's body) share one.
        let mut aliases = Vec::new();
        let same = |a: usize, b: usize| {
            self.state_space.c.row(a) == self.state_space.c.row(b) && self.state_space.d.row(a) == self.state_space.d.row(b)
        };
        for (i, &(output, weighted)) in requests.iter().enumerate() {
            let feeds_through = self.road_inputs.iter().any(|&(_, v)| self.state_space.d[(output, v)] != 0.0);
            // Wk's low pass makes a direct velocity feedthrough integrable; a band limit does too.
            // Wk's high pass does not make a pole at 0 integrable: it removes ω², the pole ω⁻².
            if (feeds_through && !weighted && self.max_omega.is_none()) || self.drifts[output] {
                continue;
            }
            if let Some(k) = (0..i).find(|&k| requests[k].1 == weighted && same(requests[k].0, output)) {
                aliases.push((i, k));
                continue;
            }
            let alone = self.inter_track.as_ref().is_some_and(|(_, drifts)| drifts[output]);
            match (&self.covariance, alone) {
                (Some(covariance), false) => {
                    let c = self.state_space.c.rows(output, 1).clone_owned();
                    match covariance.variance(&c, output, weighted) {
                        Some(found) => exact.push((i, found)),
                        None => asked.push(i),
                    }
                }
                _ => asked.push(i),
            }
        }
        self.add_exact(requests, &exact, &mut out);
        let copy = |mut out: Vec<Rms>| {
            aliases.iter().for_each(|&(i, k)| out[i] = out[k]);
            out
        };
        if asked.is_empty() {
            return copy(out);
        }
        let requested = Requests::new(asked.iter().map(|&i| requests[i]).collect());
        let n = requested.list.len();
        // Where the covariance answered for most, the panels are made for the rest here.
        let panels = if self.breakpoints.is_empty() {
            std::borrow::Cow::Owned(breakpoints(&self.state_space, &self.natural, self.band_omega))
        } else {
            std::borrow::Cow::Borrowed(&self.breakpoints)
        };
        let body = quadrature::integrate_many(|w| self.spectra(&requested, w), &panels, RELATIVE_TOLERANCE, &vec![0.0; n], MAX_PANELS);
        let tail = match self.max_omega {
            Some(_) => vec![Integral { value: 0.0, error: 0.0 }; n],
            None => {
                let last = *panels.last().expect("the panels start at 0");
                let smooth = |w: f64| self.spectra_parts(&requested, w).0;
                let absolute: Vec<f64> = body.iter().map(|b| RELATIVE_TOLERANCE * b.value.abs()).collect();
                let mut tail = quadrature::integrate_to_infinity_many(smooth, last, RELATIVE_TOLERANCE, &absolute, MAX_PANELS);
                let step = 1e-4 * last;
                let (at, above, below) = (
                    self.spectra_parts(&requested, last),
                    self.spectra_parts(&requested, last + step),
                    self.spectra_parts(&requested, last - step),
                );
                let pairs = self.oscillating.len();
                for (k, tail) in tail.iter_mut().enumerate() {
                    let row = k * pairs..(k + 1) * pairs;
                    for (((&p, &p_above), &p_below), pair) in
                        at.1[row.clone()].iter().zip(&above.1[row.clone()]).zip(&below.1[row]).zip(&self.oscillating)
                    {
                        let dt = pair.delay;
                        let leading = p * Complex::from_polar(1.0, -last * dt) / Complex::new(0.0, dt);
                        tail.value += 2.0 * leading.re;
                        let slope = (p_above - p_below).norm() / (2.0 * step);
                        tail.error += 2.0 * 2.0 * slope / (dt * dt);
                    }
                }
                tail
            }
        };
        for ((&i, body), tail) in asked.iter().zip(&body).zip(&tail) {
            let variance = self.intensity / PI * (body.value + tail.value);
            let error = self.intensity / PI * (body.error + tail.error);
            out[i] = Rms::Finite { rms: variance.sqrt(), relative_error: 0.5 * error / variance };
        }
        copy(out)
    }

    /// The RMS of each `(request, (variance, relative error))` the covariance gave, with the
    /// isotropic tracks' cross terms added where there are any.
    fn add_exact(&self, requests: &[(usize, bool)], exact: &[(usize, (f64, f64))], out: &mut [Rms]) {
        let cross = match (&self.inter_track, &self.covariance) {
            (Some((inter_track, _)), Some(covariance)) if !exact.is_empty() => {
                let asked: Vec<(usize, bool)> = exact.iter().map(|&(i, _)| requests[i]).collect();
                let own: Vec<f64> = exact.iter().map(|&(_, (variance, _))| variance).collect();
                inter_track.variances(covariance, &self.state_space, &asked, &own, RELATIVE_TOLERANCE, MAX_PANELS)
            }
            _ => vec![Integral { value: 0.0, error: 0.0 }; exact.len()],
        };
        for (&(i, (variance, relative)), cross) in exact.iter().zip(cross) {
            let total = variance + cross.value;
            let error = relative * variance.abs() + cross.error;
            out[i] = Rms::Finite { rms: (self.intensity * total).sqrt(), relative_error: 0.5 * error / total };
        }
    }
}

/// Geometric panels from well below the lowest to well above the highest pole, with the poles
/// as extra breakpoints, cut to the band (rad/s). The spectrum's features sit at the poles'
/// magnitudes: the natural frequencies, and for overdamped modes the eigenvalues of A far from
/// them (a slow creep under a huge damper, a fast one beside it).
fn breakpoints(ss: &StateSpace, natural: &[f64], (min_omega, max_omega): (Option<f64>, Option<f64>)) -> Vec<f64> {
    let poles: Vec<f64> = ss.a.complex_eigenvalues().iter().map(|l| l.norm()).chain(natural.iter().copied()).filter(|w| *w > 0.0).collect();
    let lowest = poles.iter().copied().fold(1.0, f64::min);
    let highest = poles.iter().copied().fold(1.0, f64::max);
    let mut breakpoints = vec![0.0];
    let mut w = lowest / 64.0;
    while w < 512.0 * highest {
        breakpoints.push(w);
        w *= 2.0_f64.sqrt();
    }
    breakpoints.extend(poles.iter().copied());
    if let Some(limit) = max_omega {
        breakpoints.retain(|w| *w < limit);
        breakpoints.push(limit);
    }
    if let Some(limit) = min_omega {
        breakpoints.retain(|w| *w > limit);
        breakpoints.push(limit);
    }
    breakpoints.sort_by(f64::total_cmp);
    breakpoints.dedup();
    breakpoints
}

/// Per output, whether its spectrum per unit road velocity has a pole at ω = 0: a non-zero
/// residue `Σ_j Res_j` over a group of coherent roads (their delays vanish at ω = 0). With
/// the road elevations as integrator states, `x̂ = [x, z]`, `Â = [[A, B_z], [0, 0]]`,
/// `B̂_j = [B_v e_j, e_j]`, `Ĉ = [C, D_z]`, `H_j(s) = Ĉ (s - Â)⁻¹ B̂_j + D_v e_j`, and the residue is
/// `Ĉ P₀ B̂_j` with `P₀ = V (Wᵀ V)⁻¹ Wᵀ` the projector on the kernel of `Â` along its range, `V`
/// and `W` its right and left kernels: the road integrators and the rigid-body displacements,
/// so `rigid + roads` dimensions (damped rigid modes make 0 a semisimple eigenvalue). An
/// output that follows the road's elevation (a displacement) or a rigid body's drift has one.
/// The kernels are found by an SVD of the balanced `Â`, backward stable to `p(n) ε σ_max`
/// (`p(n) = n²` here, a safe polynomial), so to within `p(n) ε σ_max / σ_gap` in angle,
/// `σ_gap` the smallest singular value outside them: that bounds the roundoff of a zero
/// residue relative to the products it sums.
fn drifts(ss: &StateSpace, road_inputs: &[(usize, usize)], groups: &[Vec<usize>], rigid: usize) -> Vec<bool> {
    let (n, roads) = (ss.a.nrows(), road_inputs.len());
    let size = n + roads;
    let mut a = DMatrix::zeros(size, size);
    a.view_mut((0, 0), (n, n)).copy_from(&ss.a);
    let mut b = DMatrix::zeros(size, roads);
    let mut c = DMatrix::zeros(ss.c.nrows(), size);
    c.view_mut((0, 0), (ss.c.nrows(), n)).copy_from(&ss.c);
    for (j, &(z, v)) in road_inputs.iter().enumerate() {
        a.view_mut((0, n + j), (n, 1)).copy_from(&ss.b.column(z));
        b.view_mut((0, j), (n, 1)).copy_from(&ss.b.column(v));
        b[(n + j, j)] = 1.0;
        c.column_mut(n + j).copy_from(&ss.d.column(z));
    }
    let (a, scale) = crate::engine::balancing::balance(&a);
    let b = DMatrix::from_fn(size, roads, |i, j| b[(i, j)] / scale[i]);
    let c = DMatrix::from_fn(c.nrows(), size, |i, j| c[(i, j)] * scale[j]);
    let svd = a.svd(true, true);
    let mut order: Vec<usize> = (0..size).collect();
    order.sort_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]));
    let kernel = rigid + roads;
    let (u, v_t) = (svd.u.expect("requested"), svd.v_t.expect("requested"));
    let right = DMatrix::from_fn(size, kernel, |i, k| v_t[(order[k], i)]);
    let left = DMatrix::from_fn(size, kernel, |i, k| u[(i, order[k])]);
    let Some(inverse) = (left.transpose() * &right).try_inverse() else {
        return vec![true; c.nrows()];
    };
    let projector = &right * inverse * left.transpose();
    let residues = &c * &projector * &b;
    let magnitude = c.abs() * projector.abs() * b.abs();
    let gap = svd.singular_values[order[kernel.min(size - 1)]];
    let angle = (size * size) as f64 * f64::EPSILON * svd.singular_values.max() / gap;
    (0..c.nrows())
        .map(|o| {
            groups.iter().any(|group| {
                let sum: f64 = group.iter().map(|&j| residues[(o, j)]).sum();
                let bound: f64 = group.iter().map(|&j| magnitude[(o, j)]).sum::<f64>() * angle;
                sum.abs() > bound
            })
        })
        .collect()
}

/// The name of the point [`with_driver`] adds.
pub const DRIVER: &str = "driver";

/// The model with the driver's position on the body as a point: `x` ahead of and `y` left of
/// the centre of gravity, moving by `z − x θ + y φ` for the rotations the body has; its
/// acceleration is `driver.a`, the seat input that ISO 2631-1's comfort value weighs. A model
/// with no `body.z` (a truck's frame of its own names, a chain) has no driver: it is returned
/// as it is, and its ride has no `driver.a`.
pub fn with_driver(model: &Model, x: f64, y: f64) -> Result<Model> {
    let body = |motion| model.coordinates.iter().position(|c| c.body == "body" && c.motion == motion);
    let Some(bounce) = body(Motion::Bounce) else { return Ok(model.clone()) };
    let mut geometry = vec![(bounce, Expr::Number(1.0))];
    geometry.extend(body(Motion::Pitch).map(|i| (i, Expr::Number(-x))));
    geometry.extend(body(Motion::Roll).map(|i| (i, Expr::Number(y))));
    geometry.sort_by_key(|(i, _)| *i);
    if model.outputs.iter().any(|o| o.name.starts_with(&format!("{DRIVER}."))) {
        return Err(Error::Invalid(format!("{} already has {DRIVER}.* variables", model.name)));
    }
    let mut with = model.clone();
    with.points.push(Point {
        name: DRIVER.into(),
        label: format!("driver's position, {x} m ahead and {y} m left of the centre of gravity"),
        geometry,
    });
    with.derive_signals();
    Ok(with)
}

/// Static load of each road-resting element (tire, or the one-DOF car's suspension), N:
/// from the statics `K q = -M g` on the bounce coordinates (gravity acts at the centres of
/// gravity, so it has no moment).
pub fn static_loads(model: &Model, parameters: &[f64]) -> Vec<(usize, f64)> {
    let mech = Mechanics::assemble(model, parameters);
    let n = model.dof();
    let weight = DVector::from_fn(n, |i, _| match model.coordinates[i].motion {
        Motion::Bounce => -mech.mass[i] * GRAVITY,
        Motion::Pitch | Motion::Roll => 0.0,
    });
    let q = mech.stiffness.clone().lu().solve(&weight).unwrap_or_else(|| DVector::from_element(n, f64::NAN));
    model
        .elements
        .iter()
        .zip(element_values(model, parameters))
        .enumerate()
        .filter(|(_, (e, _))| e.road.is_some())
        .map(|(i, (_, v))| (i, -v.stiffness * v.geometry.dot(&q)))
        .collect()
}

/// Probability that a Gaussian dynamic load of RMS `sigma` unloads the wheel by more than its
/// static load `load`: `P(F < -load) = erfc(load / (σ √2)) / 2`.
pub fn liftoff_probability(load: f64, sigma: f64) -> f64 {
    0.5 * libm::erfc(load / (sigma * std::f64::consts::SQRT_2))
}

fn liftoff(static_load: Option<f64>, rms: Rms) -> Option<f64> {
    match (static_load, rms) {
        (Some(load), Rms::Finite { rms, .. }) => Some(liftoff_probability(load, rms)),
        _ => None,
    }
}

/// One ride metric.
#[derive(Clone, Debug)]
pub struct Metric {
    /// Output name, e.g. `body.a`, `front.suspension.deflection`, `rear.tire.force`.
    pub name: String,
    pub rms: Rms,
    /// ISO 2631-1 Wk-weighted RMS, for the body's vertical acceleration.
    pub rms_wk: Option<Rms>,
    /// Static wheel load and the probability that the dynamic load exceeds it (lift-off),
    /// for tire forces.
    pub static_load: Option<f64>,
    pub liftoff_probability: Option<f64>,
}

/// Body accelerations (vertical also Wk-weighted), suspension deflections and dynamic tire
/// loads with lift-off probabilities.
pub fn metrics(model: &Model, parameters: &[f64], ride: &Ride) -> Vec<Metric> {
    let loads = static_loads(model, parameters);
    // Per metric: its output, whether Wk applies, and for a tire force its static load.
    let mut chosen: Vec<(usize, bool, Option<Option<f64>>)> = Vec::new();
    for (o, output) in model.outputs.iter().enumerate() {
        match output.quantity {
            Quantity::Acceleration(i) if model.coordinates[i].body == "body" => {
                chosen.push((o, model.coordinates[i].motion == Motion::Bounce, None))
            }
            // A body point moves vertically: Wk applies.
            Quantity::Point(_, 2) => chosen.push((o, true, None)),
            Quantity::Deflection(e) if model.elements[e].kind == ElementKind::Suspension => chosen.push((o, false, None)),
            Quantity::TireForce(e) => chosen.push((o, false, Some(loads.iter().find(|(i, _)| *i == e).map(|(_, l)| *l)))),
            _ => {}
        }
    }
    let requests: Vec<(usize, bool)> =
        chosen.iter().flat_map(|&(o, wk, _)| std::iter::once((o, false)).chain(wk.then_some((o, true)))).collect();
    let mut values = ride.rms_many(&requests).into_iter();
    chosen
        .iter()
        .map(|&(o, wk, load)| {
            let rms = values.next().expect("one per request");
            let rms_wk = if wk { values.next() } else { None };
            let static_load = load.flatten();
            Metric { name: model.outputs[o].name.clone(), rms, rms_wk, static_load, liftoff_probability: liftoff(static_load, rms) }
        })
        .collect()
}

/// The metrics on roads of each `gds` (ISO 8608 `Gd(n0)`, m³) at one speed, band and track
/// relation: every mean square is proportional to `Gd`, so the ride is computed once, at the
/// first, and each RMS scaled by `√(Gd / Gd₀)`, each lift-off probability following.
pub fn metrics_by_class(
    model: &Model,
    parameters: &[f64],
    gds: &[f64],
    speed: f64,
    tracks: Tracks,
    band: (Option<f64>, Option<f64>),
) -> Result<Vec<Vec<Metric>>> {
    let Some(&first) = gds.first() else { return Ok(Vec::new()) };
    let base = metrics(model, parameters, &Ride::new(model, parameters, first, speed, tracks, band)?);
    let scale = |r: Rms, factor: f64| match r {
        Rms::Finite { rms, relative_error } => Rms::Finite { rms: rms * factor, relative_error },
        Rms::Unbounded => Rms::Unbounded,
    };
    Ok(gds
        .iter()
        .map(|gd| {
            let factor = (gd / first).sqrt();
            base.iter()
                .map(|m| {
                    let rms = scale(m.rms, factor);
                    let rms_wk = m.rms_wk.map(|r| scale(r, factor));
                    Metric {
                        name: m.name.clone(),
                        rms,
                        rms_wk,
                        static_load: m.static_load,
                        liftoff_probability: liftoff(m.static_load, rms),
                    }
                })
                .collect()
        })
        .collect())
}
