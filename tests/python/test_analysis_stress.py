"""The analyses on the stress set of stress.py (every model; masses 1e-3 to 1e6 kg, stiffnesses to
1e9, zero and huge damping, a wheel hop 1000 times the body mode, near-undamped modes) against
independent oracles: `modes` (omega, zeta, shapes) against mpmath's symmetric eigensolver at 40
digits; `random`'s exact mean squares against the Lyapunov equation solved in ball arithmetic,
each with its 1-ulp sensitivity; `ride` against scipy's quadrature of the same spectrum; and
the rigid-body conventions on a body held by a damper only."""

import json

import flint
import mpmath
import numpy as np
import pytest

import cli
import fmus
import oracle
import stress
from oracle import LINEAR as MODELS

CASES = [pytest.param(model, label, overrides, id=f"{model}-{label}")
         for model in MODELS for label, overrides in stress.cases(model)]


def exact_modes(model, p):
    """Ascending omega, zeta (the rigid-mode convention included), mass-normalized shapes and
    modal damping c_r, from M^-1/2 K M^-1/2 at 40 digits."""
    with mpmath.workdps(stress.DIGITS):
        m = oracle.Model(model, {k: mpmath.mpf(v) for k, v in p.items()})
        s = [1 / mpmath.sqrt(m.M[i, i]) for i in range(m.n)]
        S = mpmath.matrix(m.n, m.n)
        for i in range(m.n):
            for j in range(m.n):
                S[i, j] = s[i] * m.K[i, j] * s[j]
        E, Q = mpmath.eigsy(S)
        order = sorted(range(m.n), key=lambda k: E[k])
        top = max(abs(E[k]) for k in order)
        omega, zeta, damping, shapes = [], [], [], []
        for k in order:
            u = [s[i] * Q[i, k] for i in range(m.n)]
            if max(u, key=abs) < 0:
                u = [-x for x in u]
            c = sum(u[i] * m.C[i, j] * u[j] for i in range(m.n) for j in range(m.n))
            # A rigid mode's eigenvalue is 0 but for the 40 digits' roundoff.
            w = mpmath.sqrt(E[k]) if E[k] > mpmath.mpf(10) ** (10 - stress.DIGITS) * top else mpmath.mpf(0)
            omega.append(float(w))
            damping.append(float(c))
            zeta.append(float(c / (2 * w)) if w > 0 else (1.0 if c > 0 else 0.0))
            shapes.append([float(x) for x in u])
    return np.array(omega), np.array(zeta), np.array(shapes).T, np.array(damping)


def undamped(model, p):
    """Whether the exact system has a free motion no damper reaches: a mode whose shape C maps
    to 0 (none of the stress cases has an exactly repeated frequency)."""
    _, _, _, damping = exact_modes(model, p)
    return bool((np.abs(damping) == 0).any())


def shape_tolerance(omega):
    """How far a computed mode shape may be from the exact one, relative to its largest
    component: the SVD's backward error n eps sigma_max over the gap to the nearest other
    singular value (Wedin's bound), or RELATIVE."""
    n = len(omega)
    gaps = [min([abs(omega[k] - omega[j]) for j in range(n) if j != k] or [np.inf]) for k in range(n)]
    return np.array([max(stress.RELATIVE, 8 * n * stress.EPS * omega.max() / g) if g > 0 else np.inf for g in gaps])


@pytest.mark.parametrize("model, label, overrides", CASES)
def test_modes_are_exact_on_the_stress_set(model, label, overrides):
    p = stress.parameters(model, overrides)
    out = cli.json_of("modes", *cli.model(model), *cli.sets(p))
    omega, zeta, shapes, damping = exact_modes(model, p)
    got_omega, got_zeta, got_shapes = np.array(out["omega"]), np.array(out["zeta"]), np.array(out["shapes"]).T
    rigid = omega == 0
    assert (np.array(got_omega) == 0).tolist() == rigid.tolist(), (got_omega, omega)
    np.testing.assert_allclose(got_omega[~rigid], omega[~rigid], rtol=stress.RELATIVE, atol=0)
    tolerance = shape_tolerance(omega)
    for k in range(len(omega)):
        scale = np.abs(shapes[:, k]).max()
        assert np.abs(got_shapes[:, k] - shapes[:, k]).max() <= tolerance[k] * scale, (k, got_shapes[:, k], shapes[:, k])
    # zeta = c / (2 omega), c = u' C u: a shape error of t |u| moves c by 2 t |u|' |C| |u|.
    m = oracle.Model(model, p)
    magnitude = np.array([np.abs(shapes[:, k]) @ np.abs(m.C) @ np.abs(shapes[:, k]) for k in range(len(omega))])
    c_tolerance = stress.RELATIVE * np.abs(damping) + 2 * np.minimum(tolerance, 1.0) * magnitude
    assert (np.abs(np.array(out["modal_damping"]) - damping) <= c_tolerance).all(), (out["modal_damping"], damping)
    flexible = ~rigid
    zeta_tolerance = stress.RELATIVE * zeta[flexible] + c_tolerance[flexible] / (2 * omega[flexible])
    assert (np.abs(got_zeta[flexible] - zeta[flexible]) <= zeta_tolerance).all(), (got_zeta, zeta)
    assert got_zeta[rigid].tolist() == zeta[rigid].tolist()


def ball(v):
    return flint.arb(float(v))


def lyapunov(A, Q):
    """P of A P + P A' + Q = 0 and, for each diagonal entry, the adjoint Y_i of
    A' Y + Y A + e_i e_i' = 0, by the Kronecker system in ball arithmetic (A, Q exact balls)."""
    N = A.nrows()
    K = flint.arb_mat(N * N, N * N)
    for a in range(N):
        for b in range(N):
            for c in range(N):
                K[b * N + a, b * N + c] += A[a, c]
                K[b * N + a, c * N + a] += A[b, c]
    inverse = K.inv()
    vec = lambda M: flint.arb_mat([[M[a, b]] for b in range(N) for a in range(N)])  # noqa: E731
    unvec = lambda v: flint.arb_mat([[v[b * N + a, 0] for b in range(N)] for a in range(N)])  # noqa: E731
    P = unvec(inverse * vec(-Q))
    adjoint = inverse.transpose()
    Y = []
    for i in range(N):
        E = flint.arb_mat(N, N)
        E[i, i] = -1
        Y.append(unvec(adjoint * vec(E)))
    return P, Y


def random_reference(model, p, s0):
    """Exact mean squares of the coordinates under white forces of level s0 on the road-resting
    elements, and each one's 1-ulp sensitivity: dP_ii = trace(Y_i (dA P + P dA' + dQ)), so one
    rounding of each entry of A and Q moves it by eps (sum |2 (Y_i P)_rc A_rc| + |Y_i,rc Q_rc|)."""
    m = oracle.Model(model, p)
    A, B = m.state_space()
    BF = np.column_stack([B[:, 2 * i] / m.elements[t][2] for i, t in enumerate(oracle.road_elements(model))])
    with flint.ctx.workprec(512):
        Ab = flint.arb_mat([[ball(v) for v in row] for row in A])
        Fb = flint.arb_mat([[ball(v) for v in row] for row in BF])
        Q = Fb * Fb.transpose() * ball(s0)
        P, Y = lyapunov(Ab, Q)
        N = A.shape[0]
        values, sensitivities = [], []
        for i in range(m.n):
            YP = Y[i] * P
            total = sum((abs(2 * YP[r, c] * Ab[r, c]) + abs(Y[i][r, c] * Q[r, c]) for r in range(N) for c in range(N)), flint.arb(0))
            values.append(float(P[i, i].mid()))
            sensitivities.append(float((total * stress.EPS).mid()))
    return np.array(values), np.array(sensitivities)


# The random and ride oracles need B's road-elevation columns to be the forces' directions,
# which holds where every road-resting element has a stiffness.
def random_cases():
    out = []
    for param in CASES:
        model, label, overrides = param.values
        p = stress.parameters(model, overrides)
        if all(p[f"{t}.stiffness"] > 0 for t in oracle.road_elements(model)):
            out.append(param)
    return out


@pytest.mark.parametrize("model, label, overrides", random_cases())
def test_random_is_exact_on_the_stress_set_or_refused_where_undamped(model, label, overrides):
    p = stress.parameters(model, overrides)
    s0 = 1.0
    done = cli.run("random", *cli.model(model), *cli.sets(p), "--s0", s0, "--json")
    if undamped(model, p):
        assert done.returncode != 0 and "no damper reaches" in done.stderr, done.stderr
        return
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    exact, sensitivity = random_reference(model, p, s0)
    names = [c[0] for c in oracle.coordinates(model)]
    got = np.array([out["coordinates"][n]["exact"] for n in names])
    allowed = np.maximum(stress.RELATIVE * np.abs(exact), stress.ULPS * sensitivity)
    assert (np.abs(got - exact) <= allowed).all(), (label, got, exact, np.abs(got - exact) / allowed)


def feeds_through(model, p, name):
    """Whether a damper on the road passes the road velocity straight into the output."""
    m = oracle.Model(model, p)
    _, D = m.output_matrices(["body.a" if name == "driver.a" else name])
    return bool((D[0, 1:2 * m.roads:2] != 0).any())


def follows_the_road(model, p, name):
    """Whether the output's static response to a track's elevation is not 0 (a ground spring
    beside a suspension makes one side's rise deflect it): on a road of waviness 2 the
    elevation is a random walk, and so is the output. Exact, in 40-digit arithmetic."""
    with mpmath.workdps(stress.DIGITS):
        m = oracle.Model(model, {k: mpmath.mpf(v) for k, v in p.items()})
        A, B = m.state_space()
        C, D = m.output_matrices(["body.a" if name == "driver.a" else name])
        A = mpmath.matrix(A.tolist())
        gain = [sum(C[0, i] * x for i, x in enumerate(mpmath.lu_solve(A, -mpmath.matrix(B[:, 2 * j].tolist())))) + D[0, 2 * j]
                for j in range(m.roads)]
        scale = max(abs(v) for v in C.ravel()) + max(abs(v) for v in D.ravel())
        tracks = [t for _, t, _ in oracle.file(model).roads]
        return any(abs(sum(gain[j] for j in range(m.roads) if tracks[j] == t)) > mpmath.mpf(10) ** -25 * scale
                   for t in set(tracks))


def one_road_per_track(model):
    tracks = [t for _, t, _ in oracle.file(model).roads]
    return len(tracks) == len(set(tracks))


# Models with wheels one behind the other on a track have spectra with cross terms that
# oscillate at the wheelbase delay; on the stress cases with poles far above v / L their
# quadrature is not resolved within ride's panel budget (open, see the README).
# The rigid case (a body on a damper) has its closed form below.
RIDE_CASES = [c for c in CASES if one_road_per_track(c.values[0]) and c.values[1] != "rigid (no spring)"]


@pytest.mark.parametrize("model, label, overrides", RIDE_CASES)
def test_ride_equals_a_quadrature_oracle_on_the_stress_set(model, label, overrides):
    """Every metric on a class C road at 20 m/s: finite ones equal to the oracle within both
    quadratures' error estimates (each doubled, estimates being estimates), unbounded ones
    exactly those that a damper on the road feeds the white road velocity."""
    p = stress.parameters(model, overrides)
    # The oracle's tracks are independent, as are the unbounded outputs' random walks here.
    done = cli.run("ride", *cli.model(model), *cli.sets(p), "--road-class", "C", "--speed", 20, "--white", "--json",
                   "--tracks", "independent")
    if undamped(model, p):
        assert done.returncode != 0 and "no damper reaches" in done.stderr, done.stderr
        return
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    metrics = out["metrics"]
    unbounded = {n for n in metrics if feeds_through(model, p, n) or follows_the_road(model, p, n)}
    assert {n for n, v in metrics.items() if v["rms"] is None} == unbounded
    finite = [n for n, v in metrics.items() if v["rms"] is not None]
    expected, error = oracle.ride(model, p, "C", 20.0, finite)
    ours = out["integration"]["largest_estimated_relative_error"]
    for name in finite:
        bound = 2 * ours + 2 * error[name]
        assert abs(metrics[name]["rms"] / expected[name] - 1) <= bound, (name, metrics[name]["rms"], expected[name], bound)


RIGID_1DOF = {"suspension.stiffness": 0.0, "suspension.damping": 300.0, "rayleigh.beta": 0.0}
# Free-free: body and wheel on the suspension, the pair on a tire damper only.
FREE_FREE = {"tire.stiffness": 0.0, "tire.damping": 300.0, "rayleigh.beta": 0.0}


def test_a_body_on_a_damper_is_a_damped_rigid_mode_with_bounded_deflection():
    """The one-DOF car on a damper c alone: omega = 0, zeta = 1 (damped, does not oscillate),
    modal damping c / m; random leaves the free body's displacement unbounded; on the road,
    the deflection z - z_road = -m v / (m s + c) has the variance q m / (2 c) (the integral of
    m^2 / (m^2 w^2 + c^2) over w > 0 is pi m / (2 c)), and body.a = c (v - z') / m feeds the
    road velocity through the damper, so only its Wk-weighted RMS is finite."""
    p = oracle.parameters("QuarterCar1DOF", **RIGID_1DOF)
    m, c = p["body.mass"], p["suspension.damping"]
    out = cli.json_of("modes", "QuarterCar1DOF", *cli.sets(RIGID_1DOF))
    assert out["omega"] == [0.0] and out["zeta"] == [1.0]
    assert out["modal_damping"][0] == pytest.approx(c / m, rel=1e-15)
    slave = fmus.Slave("QuarterCar1DOF", RIGID_1DOF)
    slave.initialize()
    assert slave.get(["modal.omega[1]", "modal.zeta[1]"]) == [0.0, 1.0]
    slave.close()
    random = cli.json_of("random", "QuarterCar1DOF", *cli.sets(RIGID_1DOF))
    assert random["coordinates"]["body.z"] == {"modal_diagonal": None, "exact": None, "unbounded": True}
    ride = cli.json_of("ride", "QuarterCar1DOF", *cli.sets(RIGID_1DOF), "--road-class", "C", "--speed", 20, "--white")
    q = 2 * np.pi ** 2 * 0.1 ** 2 * 256e-6 * 20
    deflection = ride["metrics"]["suspension.deflection"]["rms"]
    assert deflection == pytest.approx(np.sqrt(q * m / (2 * c)), rel=2 * ride["integration"]["largest_estimated_relative_error"])
    assert ride["metrics"]["body.a"]["rms"] is None and ride["metrics"]["body.a"]["rms_wk"] > 0


def test_a_free_free_pair_has_one_rigid_and_one_elastic_mode():
    """Body and wheel joined by the suspension, on a tire damper only: the pair moves as one
    rigid body (omega = 0, zeta = 1) and vibrates against itself at omega^2 = k (1/m_b + 1/m_w);
    both displacements are random walks under wheel forces, the suspension's deflection has a
    finite RMS on the road (against the quadrature oracle) and the tire load feeds the road
    velocity through its damper."""
    p = oracle.parameters("QuarterCar2DOF", **FREE_FREE)
    mb, mw, k = p["body.mass"], p["wheel.mass"], p["suspension.stiffness"]
    out = cli.json_of("modes", "QuarterCar2DOF", *cli.sets(FREE_FREE))
    assert out["omega"][0] == 0.0 and out["zeta"][0] == 1.0
    assert out["omega"][1] == pytest.approx(np.sqrt(k * (1 / mb + 1 / mw)), rel=1e-14)
    rigid = np.array(out["shapes"][0])
    assert rigid[0] == pytest.approx(rigid[1], rel=1e-14)
    random = cli.json_of("random", "QuarterCar2DOF", *cli.sets(FREE_FREE))
    assert all(v["unbounded"] for v in random["coordinates"].values())
    ride = cli.json_of("ride", "QuarterCar2DOF", *cli.sets(FREE_FREE), "--road-class", "C", "--speed", 20, "--white")
    assert ride["metrics"]["tire.force"]["rms"] is None
    finite = [n for n, v in ride["metrics"].items() if v["rms"] is not None]
    assert "suspension.deflection" in finite and "body.a" in finite
    expected, error = oracle.ride("QuarterCar2DOF", p, "C", 20.0, finite)
    ours = ride["integration"]["largest_estimated_relative_error"]
    for name in finite:
        assert ride["metrics"][name]["rms"] == pytest.approx(expected[name], rel=2 * ours + 2 * error[name]), name


def test_a_body_on_a_damper_over_the_wheel_leaves_the_wheel_bounded():
    """The quarter car without a suspension spring: the body is a damped rigid mode over the
    wheel, so under white wheel forces its displacement is a random walk while the wheel's
    mean square is finite: against (S0 / pi) times the integral of |H_w|^2, H_w the wheel's
    receptance to its force, by the quadrature oracle."""
    overrides = {"suspension.stiffness": 0.0, "suspension.damping": 1500.0, "rayleigh.beta": 0.0}
    p = oracle.parameters("QuarterCar2DOF", **overrides)
    out = cli.json_of("random", "QuarterCar2DOF", *cli.sets(overrides), "--s0", 1.0)
    assert out["coordinates"]["body.z"]["unbounded"]
    m = oracle.Model("QuarterCar2DOF", p)

    def receptance(w):
        dynamic = -w[:, None, None] ** 2 * m.M + 1j * w[:, None, None] * m.C + m.K
        force = np.zeros((len(w), m.n, 1))
        force[:, 1, 0] = 1.0
        return np.abs(np.linalg.solve(dynamic, force)[:, 1, :]) ** 2

    w_top = 1e4 * np.sqrt(p["tire.stiffness"] / p["wheel.mass"])
    breaks = np.concatenate([[0.0], np.geomspace(1e-3, w_top, 200)])
    value, error = oracle._adaptive(receptance, breaks)
    tail, tail_error = oracle._adaptive(lambda t: receptance(w_top / t) * (w_top / t ** 2)[:, None], np.array([0.0, 1.0]))
    exact = (value + tail)[0] / np.pi
    assert out["coordinates"]["wheel.z"]["exact"] == pytest.approx(exact, rel=2 * (error + tail_error)[0] / (value + tail)[0] + 1e-14)


def test_a_body_nothing_damps_is_refused_by_random_and_ride():
    overrides = {"suspension.stiffness": 0.0, "suspension.damping": 0.0, "rayleigh.beta": 0.0}
    out = cli.json_of("modes", "QuarterCar1DOF", *cli.sets(overrides))
    assert out["omega"] == [0.0] and out["zeta"] == [0.0]
    for analysis in (["random"], ["ride", "--road-class", "C", "--speed", 20]):
        done = cli.run(analysis[0], "QuarterCar1DOF", *cli.sets(overrides), *analysis[1:])
        assert done.returncode != 0 and "no damper reaches" in done.stderr, done.stderr
