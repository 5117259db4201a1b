"""The full car against oracles written here from the interface contract: its limits (a
symmetric car's roll decouples and its bounce and pitch are the bicycle car's with doubled
corners; with a rigid pitch and equal axles it is the half car with doubled corners), and its
ride on an ISO 8608 road with four correlated inputs integrated by scipy from the transfer
functions, the wheelbase delay and the track coherence."""

import math

import numpy as np
import pytest
import scipy.integrate

import cli
import fmus
import oracle
from test_simulate import wk

CORNERS = ["front.left", "front.right", "rear.left", "rear.right"]


def omegas(model, p):
    slave = fmus.Slave(model, p)
    slave.initialize()
    n = len(oracle.coordinates(model))
    omega = slave.get([f"modal.omega[{k}]" for k in range(1, n + 1)])
    slave.close()
    return np.array(omega)


def symmetric_full_car():
    """Jazar's car made left–right symmetric, without anti-roll bars."""
    p = oracle.parameters("FullCar")
    p.update({"left.distance": 0.72, "right.distance": 0.72, "front.antiroll.stiffness": 0.0})
    return p


def test_a_symmetric_car_decouples_roll_and_bounces_and_pitches_like_the_bicycle_car():
    p = symmetric_full_car()
    full = oracle.Model("FullCar", p)
    w, _, U = full.modes()
    names = [c[0] for c in oracle.coordinates("FullCar")]
    index = {n: i for i, n in enumerate(names)}
    # Every mode is either symmetric (no roll, left wheel = right wheel) or antisymmetric.
    for k in range(full.n):
        u = U[:, k] / np.abs(U[:, k]).max()
        symmetric = abs(u[index["body.roll"]]) < 1e-9 and all(
            abs(u[index[f"{a}.left.wheel.z"]] - u[index[f"{a}.right.wheel.z"]]) < 1e-9 for a in ("front", "rear"))
        antisymmetric = abs(u[index["body.z"]]) < 1e-9 and abs(u[index["body.pitch"]]) < 1e-9 and all(
            abs(u[index[f"{a}.left.wheel.z"]] + u[index[f"{a}.right.wheel.z"]]) < 1e-9 for a in ("front", "rear"))
        assert symmetric or antisymmetric, f"mode {k + 1} mixes roll with bounce or pitch: {u}"
    # The symmetric modes are the bicycle car's with each axle's two corners as one.
    bicycle = {
        "body.mass": p["body.mass"], "body.pitchInertia": p["body.pitchInertia"],
        "front.distance": p["front.distance"], "rear.distance": p["rear.distance"],
        "front.wheel.mass": 2 * p["front.left.wheel.mass"], "rear.wheel.mass": 2 * p["rear.left.wheel.mass"],
        "front.suspension.stiffness": 2 * p["front.left.suspension.stiffness"],
        "rear.suspension.stiffness": 2 * p["rear.left.suspension.stiffness"],
        "front.tire.stiffness": 2 * p["front.left.tire.stiffness"], "rear.tire.stiffness": 2 * p["rear.left.tire.stiffness"],
        "rayleigh.beta": 0.0,
    }
    from_bicycle = omegas("BicycleCar", bicycle)
    from_full = omegas("FullCar", p)
    # Both FMUs' eigenvalue solvers: a few ulp of the largest eigenvalue each.
    for w_b in from_bicycle:
        assert np.min(np.abs(from_full - w_b)) <= 1e-12 * from_full.max() ** 2 / w_b, (w_b, from_full)


def test_with_a_rigid_pitch_and_equal_axles_the_full_car_holds_the_half_car():
    p = oracle.parameters("FullCar")
    rigid = 1e15
    for c in CORNERS:
        p[f"{c}.wheel.mass"] = 60.0
        p[f"{c}.suspension.stiffness"] = 12000.0
    p.update({"body.pitchInertia": rigid, "front.antiroll.stiffness": 0.0})
    half = {
        "body.mass": p["body.mass"], "body.rollInertia": p["body.rollInertia"],
        "left.distance": p["left.distance"], "right.distance": p["right.distance"],
        "left.wheel.mass": 120.0, "right.wheel.mass": 120.0,
        "left.suspension.stiffness": 24000.0, "right.suspension.stiffness": 24000.0,
        "left.tire.stiffness": 2 * p["front.left.tire.stiffness"], "right.tire.stiffness": 2 * p["front.left.tire.stiffness"],
        "rayleigh.beta": 0.0,
    }
    from_half, from_full = omegas("HalfCar", half), omegas("FullCar", p)
    # The pitch moves the front and rear apart by about k a^2 / I_pitch relative to the
    # other stiffnesses: 1e-10 here, so each half-car frequency is in the full car to 1e-9.
    for w_h in from_half:
        assert np.min(np.abs(from_full - w_h) / w_h) <= 1e-9, (w_h, from_full)


def ride_oracle(model, p, cls, speed, f_max, outputs, coherent=False):
    """RMS of every output on an ISO 8608 road: white road velocity of intensity
    q = 2 pi^2 n0^2 Gd v up to f_max, the wheels on a track seeing one profile, each delayed
    by its distance behind the foremost; tracks uncorrelated unless coherent."""
    m = oracle.Model(model, p)
    A, B = m.state_space()
    f = oracle.file(model)
    # The driver's position, 0.4 m ahead and 0.35 m left of the centre of gravity (the CLI's
    # default --seat): z - 0.4 pitch + 0.35 roll.
    driver = {"body.a": 1.0, "body.pitchAcc": -0.4, "body.rollAcc": 0.35}
    rows = [m.output_matrices(list(driver) if n == "driver.a" else [n]) for n in outputs]
    Cy = np.array([c.T @ np.array(list(driver.values())) if n == "driver.a" else c[0] for n, (c, _) in zip(outputs, rows)])
    Dy = np.array([d.T @ np.array(list(driver.values())) if n == "driver.a" else d[0] for n, (_, d) in zip(outputs, rows)])
    gd = 16e-6 * 4 ** "ABCDEFGH".index(cls)
    q = 2 * math.pi ** 2 * 0.1 ** 2 * gd * speed
    positions = [oracle.evaluate(pos, p) for _, _, pos in f.roads]
    delays = [(max(positions) - x) / speed for x in positions]
    tracks = [0 if coherent else sorted({t for _, t, _ in f.roads}).index(t) for _, t, _ in f.roads]

    def spectrum(w):
        x = np.linalg.solve(1j * w * np.eye(2 * m.n) - A, B)
        g = Cy @ x + Dy
        r = 2 * m.roads
        h = g[:, 0:r:2] / (1j * w) + g[:, 1:r:2]          # per unit road velocity
        total = np.zeros(len(outputs))
        for t in set(tracks):
            s = sum(h[:, j] * np.exp(-1j * w * delays[j]) for j in range(m.roads) if tracks[j] == t)
            total += np.abs(s) ** 2
        return total

    w_max = 2 * math.pi * f_max
    breaks = sorted(set(np.concatenate([m.modes()[0], np.geomspace(0.05, w_max, 60)])))
    breaks = [b for b in breaks if b < w_max] + [w_max]
    # A first estimate on a fine grid sets each integral's absolute tolerance: a spectrum made
    # small by cancellation (roll under one profile) need not be resolved beyond 1e-10 of it.
    grid = np.geomspace(1e-6, w_max, 4000)
    rough = np.trapezoid(np.array([spectrum(w) for w in grid]), grid, axis=0)
    variance = np.zeros(len(outputs))
    lo = 1e-9
    for hi in breaks:
        for i in range(len(outputs)):
            variance[i] += scipy.integrate.quad(lambda w: spectrum(w)[i], lo, hi, limit=200,
                                                epsabs=1e-12 * rough[i] / len(breaks), epsrel=1e-11)[0]
        lo = hi
    return dict(zip(outputs, np.sqrt(q / math.pi * variance)))


@pytest.mark.parametrize("coherent", [False, True], ids=["tracks independent", "tracks identical"])
def test_full_car_ride_equals_the_cross_spectral_oracle(coherent):
    p = oracle.parameters("FullCar")
    speed, f_max = 60 / 3.6, 25.0
    out = cli.json_of("ride", "FullCar", "--road-class", "C", "--speed", speed, "--white", "--max-frequency", f_max,
                      *(["--coherent"] if coherent else ["--tracks", "independent"]))
    names = list(out["metrics"])
    assert "driver.a" in names
    expected = ride_oracle("FullCar", p, "C", speed, f_max, names, coherent)
    bound = 2 * out["integration"]["largest_estimated_relative_error"] + 1e-8
    for name in names:
        assert out["metrics"][name]["rms"] == pytest.approx(expected[name], rel=bound), name
    # The coherent road cannot roll a car whose tracks are one profile, but for b1 != b2.
    if coherent:
        assert out["metrics"]["body.rollAcc"]["rms"] < 0.2 * out["metrics"]["body.pitchAcc"]["rms"]


@pytest.mark.parametrize("model, tracks, speed", [
    ("FullCar", "independent", 80 / 3.6),
    ("FullCar", "identical", 30 / 3.6),
    ("BicycleCar", "independent", 10.0),
    ("FullCar", "isotropic", 80 / 3.6),
    ("FullCar", "isotropic", 5.0),
    ("HalfCar", "isotropic", 20.0),
])
def test_white_ride_with_wheelbase_delays_equals_the_spectral_oracle(model, tracks, speed):
    """White road velocity to infinity, the rear wheels the front ones' delayed copies: ride
    takes it in closed form (Lyapunov solutions and cross terms carried by e^{A tau}), which
    must equal scipy's integral of the cross spectra from 0 to infinity, Wk-weighted too,
    within the two error estimates (each doubled) on every metric. The oracle keeps each
    wheel's static response to its track's elevation, which the delay leaves in a
    suspension's warp and a tire's load. Isotropic tracks (the default) add their cross
    spectrum weighed by x K1(x), the car's track width apart."""
    out = cli.json_of("ride", model, "--road-class", "C", "--speed", speed, "--white", "--tracks", tracks)
    assert out["integration"]["method"].startswith("exact"), out["integration"]
    reported = out["integration"]["largest_estimated_relative_error"]
    p = oracle.parameters(model)
    # A tire's damping on the road feeds its velocity through: no finite RMS unweighted.
    names = [n for n in out["metrics"] if out["metrics"][n]["rms"] is not None]
    coherent = tracks == "identical"
    width = oracle.track_width(model, p) if tracks == "isotropic" else None
    assert (out["tracks"], out["track_width"]) == (tracks, width), out
    plain, plain_error = oracle.ride(model, p, "C", speed, names, coherent=coherent, width=width)
    weighted_names = [n for n in out["metrics"] if out["metrics"][n].get("rms_wk") is not None]
    assert "driver.a" in weighted_names
    weighted, weighted_error = oracle.ride(model, p, "C", speed, weighted_names, coherent=coherent, weight=wk, width=width)
    for name in names:
        bound = 2 * (reported + plain_error[name]) + 1e-14
        assert out["metrics"][name]["rms"] == pytest.approx(plain[name], rel=bound), name
    for name in weighted_names:
        bound = 2 * (reported + weighted_error[name]) + 1e-14
        assert out["metrics"][name]["rms_wk"] == pytest.approx(weighted[name], rel=bound), name
