"""The command-line analyses against the thesis' tables, scipy and closed forms."""

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.special

import cli
import oracle
from oracle import LINEAR as MODELS

G = 9.80665


@pytest.mark.parametrize("model", MODELS)
def test_modes_equal_scipy(model):
    rng = np.random.default_rng(5)
    p = oracle.random_parameters(model, rng)
    out = cli.json_of("modes", *cli.model(model), *cli.sets(p))
    m = oracle.Model(model, p)
    omega, zeta, U = m.modes()
    np.testing.assert_allclose(out["omega"], omega, rtol=1e-9)
    np.testing.assert_allclose(out["zeta"], zeta, rtol=1e-9)
    shapes = np.array(out["shapes"]).T
    # Mass-normalized and equal to scipy's up to each mode's sign.
    np.testing.assert_allclose(shapes.T @ m.M @ shapes, np.eye(m.n), atol=1e-10)
    for k in range(m.n):
        sign = np.sign(shapes[:, k] @ U[:, k])
        np.testing.assert_allclose(shapes[:, k], sign * U[:, k], atol=1e-9 * np.abs(U[:, k]).max())
    assert out["coordinates"] == [c[0] for c in oracle.coordinates(model)]


@pytest.mark.parametrize("model", MODELS)
def test_random_exact_equals_scipy(model):
    s0 = 3.0
    overrides = oracle.random_parameters(model, np.random.default_rng(33))
    out = cli.json_of("random", *cli.model(model), "--s0", s0, *cli.sets(overrides))
    names = [c[0] for c in oracle.coordinates(model)]
    m = oracle.Model(model, oracle.parameters(model, **overrides))
    A, B = m.state_space()
    BF = np.column_stack([B[:, 2 * i] / m.elements[t][2] for i, t in enumerate(oracle.road_elements(model))])
    P = scipy.linalg.solve_continuous_lyapunov(A, -s0 * BF @ BF.T)
    np.testing.assert_allclose([out["coordinates"][n]["exact"] for n in names], np.diag(P)[:m.n], rtol=1e-9)


def closed_forms(ms, mu, ks, kt, cs, q):
    """validation.md: quarter car, no tire damping, Rayleigh off, white road velocity q."""
    travel = q * (ms + mu) / (2 * cs)
    accel = q / (2 * ms**2) * (kt * cs + ks**2 * (ms + mu) / cs)
    load = q / (2 * cs * ms**2) * (cs**2 * kt * (ms + mu)**2 + ks**2 * (ms + mu)**3
                                    - 2 * ks * kt * ms * mu * (ms + mu) + kt**2 * ms**2 * mu)
    return travel, accel, load


GD = dict(zip("ABCDEFGH", [16e-6 * 4**k for k in range(8)]))


def test_ride_equals_the_quarter_car_closed_forms():
    rng = np.random.default_rng(8608)
    for _ in range(12):
        ms, mu = rng.uniform(150, 600), rng.uniform(20, 80)
        ks, kt, cs = rng.uniform(5e3, 4e4), rng.uniform(1e5, 4e5), rng.uniform(300, 5000)
        cls = "ABCDEFGH"[rng.integers(8)]
        speed = rng.uniform(3, 45)
        p = {"body.mass": ms, "wheel.mass": mu, "suspension.stiffness": ks, "tire.stiffness": kt,
             "suspension.damping": cs, "tire.damping": 0.0, "rayleigh.alpha": 0.0, "rayleigh.beta": 0.0}
        out = cli.json_of("ride", "QuarterCar2DOF", "--road-class", cls, "--speed", speed, "--white", *cli.sets(p))
        q = 2 * math.pi**2 * 0.1**2 * GD[cls] * speed
        travel, accel, load = closed_forms(ms, mu, ks, kt, cs, q)
        metrics = out["metrics"]
        # The integration reports its own error bound on each RMS; a variance doubles it.
        bound = 2 * out["integration"]["largest_estimated_relative_error"] + 1e-12
        assert bound < 1e-3  # the accuracy the closed forms are asked to meet
        assert metrics["suspension.deflection"]["rms"] ** 2 == pytest.approx(travel, rel=bound)
        assert metrics["body.a"]["rms"] ** 2 == pytest.approx(accel, rel=bound)
        assert metrics["tire.force"]["rms"] ** 2 == pytest.approx(load, rel=bound)
        # P = erfc(N / (sigma sqrt 2)) / 2: a relative error e in sigma moves P by about
        # (N / sigma)^2 e relative, in its far tail.
        static, sigma = (ms + mu) * G, math.sqrt(load)
        expected = 0.5 * scipy.special.erfc(static / (sigma * math.sqrt(2)))
        amplification = max(1.0, (static / sigma) ** 2)
        assert metrics["tire.force"]["liftoff_probability"] == pytest.approx(expected, rel=amplification * bound + 1e-12)


def test_ride_defaults_to_the_iso_8608_band_and_white_leaves_the_tire_load_unbounded():
    """The thesis' car (rayleigh.beta = 0.08 puts a damper on the road): over ISO 8608's band,
    0.011 to 2.83 cycles/m at 50 km/h, every metric is finite and equals the quadrature oracle
    over the same band; the header and the JSON name the band; --white feeds white road
    velocity through the tire's damper, and the tire load is unbounded."""
    speed = 50 / 3.6
    args = ("ride", "QuarterCar2DOF", "--road-class", "C", "--speed", "50km/h")
    out = cli.json_of(*args)
    assert (out["min_frequency"], out["max_frequency"]) == pytest.approx((0.011 * speed, 2.83 * speed), rel=1e-15)
    assert "ISO 8608's band, 0.011 to 2.83 cycles/m" in out["band"]
    names = list(out["metrics"])
    expected, error = oracle.ride("QuarterCar2DOF", oracle.parameters("QuarterCar2DOF"), "C", speed, names,
                                  f_min=0.011 * speed, f_max=2.83 * speed)
    ours = out["integration"]["largest_estimated_relative_error"]
    for name in names:
        assert out["metrics"][name]["rms"] == pytest.approx(expected[name], rel=2 * ours + 2 * error[name]), name
    assert out["metrics"]["tire.force"]["liftoff_probability"] > 0
    text = cli.run(*args).stdout.splitlines()
    assert text[1] == "RMS over ISO 8608's band, 0.011 to 2.83 cycles/m: 0.1528 to 39.31 Hz at this speed", text
    white = cli.json_of(*args, "--white")
    assert white["metrics"]["tire.force"]["rms"] is None and white["metrics"]["tire.force"]["unbounded"] is True
    assert white["band"] == "white road velocity, 0 Hz to infinity"
    assert cli.run(*args, "--white").stdout.splitlines()[1] == "RMS over white road velocity, 0 Hz to infinity"
    # --max-frequency alone moves the band's top end and keeps ISO 8608's lower one.
    limited = cli.json_of(*args, "--max-frequency", "20")
    assert (limited["min_frequency"], limited["max_frequency"]) == pytest.approx((0.011 * speed, 20.0), rel=1e-15)


def test_half_car_tracks_coherent_or_not():
    # A symmetric half car: left and right transfer functions are mirror images.
    kw = ("--road-class", "D", "--speed", "20", "--set", "right.distance=0.7")
    independent = cli.json_of("ride", "HalfCar", *kw, "--tracks", "independent")["metrics"]
    coherent = cli.json_of("ride", "HalfCar", *kw, "--coherent")["metrics"]
    # The same profile under both wheels cannot roll it; only roundoff is left.
    assert coherent["body.rollAcc"]["rms"] < 1e-6 * independent["body.rollAcc"]["rms"]
    # Bounce sees both tracks: |H + H|^2 = 4 |H|^2 coherent against 2 |H|^2 independent.
    assert coherent["body.a"]["rms"] ** 2 == pytest.approx(2 * independent["body.a"]["rms"] ** 2, rel=1e-8)
    # The default, an isotropic surface, has the tracks' coherence 0 < x K1(x) < 1 between: it
    # rolls the car less and heaves it more than independent tracks, and says so.
    default = cli.run("ride", "HalfCar", *kw)
    isotropic = cli.json_of("ride", "HalfCar", *kw)
    assert (isotropic["tracks"], isotropic["track_width"]) == ("isotropic", 1.4), isotropic
    assert "tracks 1.4 m apart on an isotropic surface" in default.stdout.splitlines()[0], default.stdout
    metrics = isotropic["metrics"]
    assert coherent["body.rollAcc"]["rms"] < metrics["body.rollAcc"]["rms"] < 0.99 * independent["body.rollAcc"]["rms"]
    assert 1.01 * independent["body.a"]["rms"] < metrics["body.a"]["rms"] < coherent["body.a"]["rms"]


@pytest.mark.parametrize("model", MODELS)
def test_frf_equals_the_transfer_function_from_numpy(model):
    """`ridefmu frf` between every output and each road's profile (z with v = iω z) and each
    actuator force, at random parameters, against `C (iω I - A)⁻¹ B u + D u` solved by numpy
    from the oracle's own matrices: within what two backward-stable solves may differ by,
    `4 n ε κ(iω I - A) (‖C_i‖₁ ‖x‖∞ + |D_i| |u|)` for each output `i` and input (a displacement
    filtered to 1e-5 of the wheel's at 40 Hz carries the roundoff of the largest state);
    magnitude and phase are those of the complex value."""
    p = oracle.random_parameters(model, np.random.default_rng(8))
    m = oracle.Model(model, p)
    f = oracle.file(model)
    inputs = [r for r, _, _ in f.roads] + [f"{e}.force" for e in f.actuated()]
    out = cli.json_of("frf", *cli.model(model), "--inputs", ",".join(inputs), "--from", 0.2, "--to", 40, "--points", 60,
                      *cli.sets(p))
    assert out["inputs"] == inputs and out["linearized"] is False
    A, B = m.state_space()
    C, D = m.output_matrices(out["outputs"])
    names = m.input_names
    for k, hz in enumerate(out["frequencies_hz"]):
        w = 2 * np.pi * hz
        U = np.zeros((len(names), len(inputs)), complex)
        for j, name in enumerate(inputs):
            if name.endswith(".force"):
                U[names.index(name), j] = 1.0
            else:
                U[names.index(f"{name}.z"), j], U[names.index(f"{name}.v"), j] = 1.0, 1j * w
        shifted = 1j * w * np.eye(A.shape[0]) - A
        X = np.linalg.solve(shifted, B @ U)
        expected = C @ X + D @ U
        got = np.array(out["real"][k]) + 1j * np.array(out["imag"][k])
        size = np.abs(C).sum(axis=1, keepdims=True) * np.abs(X).max(axis=0, keepdims=True) + np.abs(D) @ np.abs(U)
        bound = 4 * A.shape[0] * np.finfo(float).eps * np.linalg.cond(shifted) * size
        assert np.all(np.abs(got - expected) <= bound), (hz, np.max(np.abs(got - expected) / bound))
        np.testing.assert_allclose(out["magnitude"][k], np.abs(got), rtol=1e-15)
        np.testing.assert_allclose(out["phase_deg"][k], np.degrees(np.angle(got)), atol=1e-12)
    assert out["frequencies_hz"][0] == 0.2 and out["frequencies_hz"][-1] == 40


def test_frf_says_what_is_wrong():
    bad = [(["--inputs", "road.w"], "has no input road.w: its inputs are road.z, road.v"),
           (["--outputs", "body.q"], "has no output body.q"),
           (["--from", "0"], "must be finite and positive"),
           (["--from", "5", "--to", "1"], "give --from ≤ --to")]
    for args, message in bad:
        done = cli.run("frf", "QuarterCar2DOF", *args)
        assert done.returncode != 0 and message in done.stderr, (args, done.stderr)


def test_frf_of_a_nonlinear_model_is_its_linearization_and_says_so():
    """The nonlinear example's response is its linear twin's (the file of its slopes at 0) to
    the last digit, and both its header and its JSON say it is a linearization."""
    files = [cli.ROOT / "examples" / "models" / f"{n}.toml" for n in ("QuarterCarNonlinear", "QuarterCarLinearized")]
    nonlinear, linear = (cli.json_of("frf", "--model", f, "--outputs", "body.a,suspension.deflection") for f in files)
    assert nonlinear["linearized"] is True and linear["linearized"] is False
    np.testing.assert_allclose(nonlinear["real"], linear["real"], rtol=1e-12, atol=0)
    text = cli.run("frf", "--model", files[0]).stdout
    assert text.startswith("the response below linearized about the static equilibrium")


CHAIN = """name = "Chain"
description = "Two masses on a spring and a tire, none of them named body"

[[coordinates]]
body = "{top}"
motion = "bounce"
inertia = {{ name = "{top}.mass", default = 300 }}

[[coordinates]]
body = "axle"
motion = "bounce"
inertia = {{ name = "axle.mass", default = 40 }}

[[roads]]
name = "road"
label = "ground"

[[elements]]
name = "spring"
kind = "suspension"
geometry = {{ "{top}.z" = 1, "axle.z" = -1 }}
stiffness = 20000
damping = 1500

[[elements]]
name = "tire"
kind = "tire"
geometry = {{ "axle.z" = 1 }}
road = "road"
stiffness = 150000
"""


def test_ride_on_a_model_without_a_body_has_no_driver_and_the_same_numbers(tmp_path):
    """A model whose masses have names of their own has no body.z to seat a driver on: ride
    runs without driver.a, and every other metric is the one the same model gives with its
    top mass named body."""
    metrics = {}
    for top in ["frame", "body"]:
        path = tmp_path / f"{top}.toml"
        path.write_text(CHAIN.format(top=top))
        metrics[top] = cli.json_of("ride", "--model", path, "--road-class", "C", "--speed", "20", "--white")["metrics"]
    assert "driver.a" not in metrics["frame"] and "driver.a" in metrics["body"]
    for name, values in metrics["frame"].items():
        assert values == metrics["body"][name.replace("frame.", "body.")], name


def test_a_speed_is_positive_and_may_carry_its_unit():
    """--speed -10 once met clap's "unexpected argument"; it and a word now say what a speed
    is, and mph is a unit like km/h (0.44704 m/s exactly)."""
    for text, message in [("-10", "the car drives forward along the road"), ("0", "the car drives forward"),
                          ("fast", "a speed is a positive number in m/s, or with its unit")]:
        done = cli.run("ride", "QuarterCar2DOF", "--road-class", "C", "--speed", text)
        assert done.returncode != 0 and message in done.stderr, (text, done.stderr)
    mph = cli.json_of("ride", "QuarterCar2DOF", "--road-class", "C", "--speed", "50mph")
    assert mph["speed"] == pytest.approx(22.352, rel=1e-15)
    metres = cli.json_of("ride", "QuarterCar2DOF", "--road-class", "C", "--speed", repr(mph["speed"]))
    assert mph["metrics"] == metres["metrics"]
