//! The matrix-exponential discretization (held and linearly moving inputs) against references
//! computed independently here: a Taylor series for short steps, Richardson-checked RK4 on the
//! augmented system for long ones, the closed-form free vibration of the one-degree-of-freedom
//! quarter car, and its closed-form response to a ramp.

mod common;

use common::Lcg;
use nalgebra::DMatrix;
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::engine::Discrete;
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::simulator::Simulator;

/// Defaults scaled by random factors in [0.5, 2), physical dampers and Rayleigh damping on.
fn random_parameters(spec: &Model, rng: &mut Lcg) -> Vec<f64> {
    spec.parameters
        .iter()
        .map(|p| {
            let base = if p.name.ends_with(".damping") {
                500.0
            } else if p.name == "rayleigh.alpha" {
                0.5
            } else if p.name == "antiroll.stiffness" {
                8000.0
            } else {
                p.default
            };
            base * rng.between(0.5, 2.0)
        })
        .collect()
}

/// The generator of `[x, u, u̇]` under `ẋ = A x + B u`, `d/dt u = u̇`, `d/dt u̇ = 0`: its
/// exponential holds `Φ`, `Γ` and the slope response `S`, computed here independently.
fn augmented(ss: &StateSpace) -> DMatrix<f64> {
    let (n, m) = (ss.a.nrows(), ss.b.ncols());
    let mut g = DMatrix::zeros(n + 2 * m, n + 2 * m);
    g.view_mut((0, 0), (n, n)).copy_from(&ss.a);
    g.view_mut((0, n), (n, m)).copy_from(&ss.b);
    g.view_mut((n, n + m), (m, m)).fill_with_identity();
    g
}

/// `Φ`, `Γ` and `S` out of the exponential of [`augmented`].
fn split(e: &DMatrix<f64>, n: usize, m: usize) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    (e.view((0, 0), (n, n)).into_owned(), e.view((0, n), (n, m)).into_owned(), e.view((0, n + m), (n, m)).into_owned())
}

fn max_error(exact: &Discrete, phi: &DMatrix<f64>, gamma: &DMatrix<f64>, slope: &DMatrix<f64>) -> (f64, f64) {
    let (p, g) = exact.matrices();
    let s = exact.slope_matrix();
    let err = (&p - phi).amax().max((&g - gamma).amax()).max((&s - slope).amax());
    (err, phi.amax().max(gamma.amax()).max(slope.amax()))
}

fn taylor(g: &DMatrix<f64>, h: f64, terms: usize) -> DMatrix<f64> {
    let mut sum = DMatrix::identity(g.nrows(), g.ncols());
    let mut term = sum.clone();
    for k in 1..terms {
        term = &term * g * (h / k as f64);
        sum += &term;
    }
    sum
}

/// `substeps` classical RK4 steps of `Ẏ = G Y` from `Y = I`. On a linear system one step is
/// the fixed matrix `R = I + A + A²/2 + A³/6 + A⁴/24` with `A = G dt` (k1 = G Y,
/// k2 = G (I + A/2) Y, …), so the whole run is `R^substeps`, taken by repeated squaring.
fn rk4(g: &DMatrix<f64>, h: f64, substeps: usize) -> DMatrix<f64> {
    let identity = DMatrix::identity(g.nrows(), g.ncols());
    let a = g * (h / substeps as f64);
    let step = &identity + &a * (&identity + &a * (&identity + &a * (&identity + &a / 4.0) / 3.0) / 2.0);
    let (mut power, mut base, mut n) = (identity, step, substeps);
    while n > 0 {
        if n & 1 == 1 {
            power = &power * &base;
        }
        base = &base * &base;
        n >>= 1;
    }
    power
}

fn spectral_bound(g: &DMatrix<f64>) -> f64 {
    // The infinity norm bounds the spectral radius.
    g.row_iter().map(|r| r.iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
}

#[test]
fn short_steps_match_a_taylor_series() {
    let mut rng = Lcg(7);
    for spec in &models::all() {
        for _ in 0..5 {
            let p = random_parameters(spec, &mut rng);
            let ss = StateSpace::new(spec, &p);
            let g = augmented(&ss);
            // Keep ‖G h‖ ≤ 0.5 so that 40 terms leave a remainder far below roundoff.
            let h = 0.5 / spectral_bound(&g);
            let (phi, gamma, slope) = split(&taylor(&g, h, 40), ss.a.nrows(), ss.b.ncols());
            let (err, scale) = max_error(&Discrete::new(&ss.a, &ss.b, h), &phi, &gamma, &slope);
            assert!(err <= 1e-14 * 40.0 * scale, "{}: Φ, Γ or S differs by {err:e}", spec.name);
        }
    }
}

#[test]
fn long_steps_match_fine_rk4() {
    let mut rng = Lcg(11);
    for spec in &models::all() {
        let p = random_parameters(spec, &mut rng);
        let ss = StateSpace::new(spec, &p);
        let g = augmented(&ss);
        for h in [0.001, 0.01, 0.1, 1.0] {
            // RK4 sub-steps with ‖G‖ dt ≤ 0.05: local error ~ (0.05)^5 / 120 per sub-step.
            let n = ((spectral_bound(&g) * h / 0.05).ceil() as usize).max(8);
            let coarse = rk4(&g, h, n);
            let fine = rk4(&g, h, 2 * n);
            // Richardson: the error of the fine solution is about |fine - coarse| / 15.
            let estimate = (&fine - &coarse).amax() / 15.0;
            let (phi, gamma, slope) = split(&fine, ss.a.nrows(), ss.b.ncols());
            let (err, scale) = max_error(&Discrete::new(&ss.a, &ss.b, h), &phi, &gamma, &slope);
            // Truncation (Richardson) plus roundoff: squaring doubles the relative error of the
            // power each time, so 2n sub-steps' worth stays a few ulp per sub-step.
            let tol = 4.0 * estimate + (2 * n) as f64 * 4.0 * f64::EPSILON * scale;
            assert!(err <= tol, "{} h={h}: |exp - RK4| = {err:e} > {tol:e}", spec.name);
        }
    }
}

#[test]
fn one_dof_free_vibration_is_the_damped_oscillator() {
    let spec = &models::load("QuarterCar1DOF").unwrap();
    let mut sim = Simulator::new(std::sync::Arc::new(spec.clone()));
    let (m, k, c): (f64, f64, f64) = (271.25, 10000.0, 400.0);
    let changes = [(spec.parameter("suspension.damping").unwrap(), c), (spec.parameter("rayleigh.beta").unwrap(), 0.0)];
    sim.set_parameters(&changes).unwrap();
    let x0 = 0.01;
    sim.set_start(0, x0).unwrap();
    let omega = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let omega_d = omega * (1.0 - zeta * zeta).sqrt();
    let body_z = spec.output("body.z").unwrap();
    let h = 0.0123;
    for step in 1..=800 {
        sim.step(h).unwrap();
        let t = step as f64 * h;
        let exact = x0 * (-zeta * omega * t).exp() * ((omega_d * t).cos() + zeta * omega / omega_d * (omega_d * t).sin());
        // Each step rounds Φ (to ~1 ulp) and its 3-term product (~3 ulp): the error may grow
        // by 4 ε x0 per step; the closed form itself is good to a few ulp.
        let tol = 4.0 * f64::EPSILON * x0 * (step as f64 + 4.0);
        let got = sim.output(body_z);
        assert!((got - exact).abs() <= tol, "t={t}: {got} vs {exact}, tol {tol:e}");
    }
}

#[test]
fn variable_steps_compose_like_one_step() {
    // Φ(a + b) = Φ(b) Φ(a): splitting a step anywhere gives the same state to roundoff.
    let mut rng = Lcg(3);
    for spec in &models::all() {
        let p = random_parameters(spec, &mut rng);
        let changes: Vec<(usize, f64)> = p.iter().copied().enumerate().collect();
        let mut whole = Simulator::new(std::sync::Arc::new(spec.clone()));
        let mut parts = Simulator::new(std::sync::Arc::new(spec.clone()));
        for sim in [&mut whole, &mut parts] {
            sim.set_parameters(&changes).unwrap();
            sim.set_start(0, 0.01).unwrap();
            for i in 0..spec.inputs.len() {
                sim.set_input(i, 0.003 * (i as f64 + 1.0)).unwrap();
            }
        }
        whole.step(0.25).unwrap();
        for h in [0.01, 0.04, 0.003, 0.117, 0.08] {
            parts.step(h).unwrap();
        }
        let scale = whole.state().iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        for (a, b) in whole.state().iter().zip(parts.state()) {
            assert!((a - b).abs() <= 1e-12 * scale, "{}: {a} vs {b}", spec.name);
        }
        assert!((whole.time() - parts.time()).abs() < 1e-15);
    }
}

#[test]
fn a_ramp_input_is_followed_exactly() {
    // m ẍ + c ẋ + k x = k r + c ṙ with the road r = s t: the particular solution is
    // x = s t (the car follows the road, the damper carries no force), and from rest the error
    // e = x - s t solves m ë + c ė + k e = 0 with e(0) = 0, ė(0) = -s.
    let spec = &models::load("QuarterCar1DOF").unwrap();
    let mut sim = Simulator::new(std::sync::Arc::new(spec.clone()));
    let (m, k, c): (f64, f64, f64) = (271.25, 10000.0, 500.0);
    sim.set_parameters(&[(spec.parameter("suspension.damping").unwrap(), c), (spec.parameter("rayleigh.beta").unwrap(), 0.0)]).unwrap();
    let slope = 0.02;
    let (omega, zeta) = ((k / m).sqrt(), c / (2.0 * (k * m).sqrt()));
    let omega_d = omega * (1.0 - zeta * zeta).sqrt();
    let body_z = spec.output("body.z").unwrap();
    let h = 0.037;
    for step in 1..=300 {
        let t0 = (step - 1) as f64 * h;
        // Each step: the road elevation at its start and its slope over it (road.z, road.v).
        sim.set_input(0, slope * t0).unwrap();
        sim.set_input(1, slope).unwrap();
        sim.set_input_slope(0, slope).unwrap();
        sim.step(h).unwrap();
        let t = step as f64 * h;
        let e = -slope / omega_d * (-zeta * omega * t).exp() * (omega_d * t).sin();
        let exact = slope * t + e;
        // As in the free vibration: about 4 ulp per step, of the largest value involved.
        let tol = 4.0 * f64::EPSILON * (slope * t).max(1e-3) * (step as f64 + 4.0);
        assert!((sim.output(body_z) - exact).abs() <= tol, "t={t}: {} vs {exact}", sim.output(body_z));
        // The slope is spent: the input stands at its value at the new time.
        assert_eq!(sim.input_slope(0), 0.0);
        assert!((sim.input(0) - slope * t).abs() <= 1e-15 * t);
    }
}
