"""The nonlinear full car (examples/models/FullCarNonlinear.toml) as an FMU, against an oracle
built here from the model file as the format defines it: `M q'' = -Σ g f(g·q - z, g·q' - v)`
over its elements, each characteristic read from the file (a number, a table with its end
slopes continued, a bump stop's clearance), integrated by scipy's DOP853 and restarted at every
kink of every element (each one a terminal event), so that no step of the integrator straddles
one. The left wheels drive up a 10 cm kerb and off it again, the rear one later: the car
pitches and rolls, the bump stops engage, the dampers pass their kinks on both sides."""

import bisect
import functools
import subprocess
import tomllib

import numpy as np
import pytest

import fmus
from event_located import integrate, table
import oracle
from cli import BINARY, ROOT

MODEL = "FullCarNonlinear"
FILE = ROOT / "examples" / "models" / f"{MODEL}.toml"
SPEC = tomllib.loads(FILE.read_text())
FORMAT = oracle.File(FILE.read_text())
DEFAULTS = FORMAT.defaults

# The front left wheel meets the kerb at UP, the rear left one LAG later (the wheelbase at
# 69 km/h; on the grid of every step size), and both leave it DOWN - UP after.
KERB, UP, DOWN, LAG, END = 0.10, 0.1, 0.8, 0.15, 1.5
KERBED = {"front.left.road": 0.0, "rear.left.road": LAG}
STEP_SIZES = [1e-4, 1e-3, 0.01, 0.05]


def characteristic(value):
    """A characteristic as the format defines it: its function and its kinks."""
    if isinstance(value, (int, float)):
        return (lambda x: value * x), []
    if "rebound" in value:
        return (lambda x: (value["rebound"] if x > 0 else value["compression"]) * x), [0.0]
    xs = [float(x) for x in value.get("velocity", value.get("extension"))]
    fs = [float(f) for f in value["force"]]
    return (lambda x: table(xs, fs, x)), xs[1:-1]


class Element:
    def __init__(self, spec):
        self.name, self.kind = spec["name"], spec["kind"]
        assert not spec.get("liftoff"), "tests/python/test_nonlinear.py covers lift-off"
        index = {names[0]: i for i, (names, _) in enumerate(FORMAT.coordinates)}
        self.g = np.zeros(len(index))
        for coordinate, expression in spec["geometry"].items():
            self.g[index[coordinate]] += oracle.evaluate(expression, DEFAULTS)
        self.road = spec.get("road")
        stiffness, self.extension_kinks = characteristic(spec["stiffness"])
        if self.kind == "bumpstop":
            # A spring beyond its clearance in compression, its table starting at contact.
            clearance = spec["clearance"]
            self.stiffness = lambda e: stiffness(e + clearance) if e < -clearance else 0.0
            self.extension_kinks = [x - clearance for x in self.extension_kinks] + [-clearance]
        else:
            self.stiffness = stiffness
        undamped = self.kind == "anti-roll" or (self.kind == "bumpstop" and "damping" not in spec)
        self.damping, self.rate_kinks = characteristic(0.0 if undamped else spec.get("damping", 0.0))

    def arguments(self, y, road):
        n = len(self.g)
        z, v = road.get(self.road, (0.0, 0.0))
        return self.g @ y[:n] - z, self.g @ y[n:] - v

    def force(self, y, road):
        e, rate = self.arguments(y, road)
        return self.stiffness(e) + self.damping(rate)


assert "rayleigh" not in SPEC, "the oracle has no Rayleigh damping"
ELEMENTS = [Element(e) for e in SPEC["elements"]]
POINTS = {name: Element({"name": name, "kind": "point", "geometry": geometry, "stiffness": 0.0}).g
          for name, geometry in FORMAT.points}
MASSES = np.array([DEFAULTS[inertia] for _, inertia in FORMAT.coordinates])
N = len(MASSES)


def accelerations(y, road):
    return -sum(e.g * e.force(y, road) for e in ELEMENTS) / MASSES


def rhs(t, y, road):
    return np.concatenate([y[N:], accelerations(y, road)])


def kinks(road):
    """Every element's extension and rate minus each of its kinks."""
    def crossing(element, part, b):
        return lambda t, y, _: element.arguments(y, road)[part] - b

    events = [crossing(e, 0, b) for e in ELEMENTS for b in e.extension_kinks]
    events += [crossing(e, 1, b) for e in ELEMENTS for b in e.rate_kinks]
    for event in events:
        event.terminal = True
    return events


def road_at(t):
    """Each road's (elevation, velocity) at t; the ones not named stay flat."""
    return {r: (KERB if UP + lag <= t < DOWN + lag else 0.0, 0.0) for r, lag in KERBED.items()}


@functools.cache
def run(rtol):
    """The pieces of the kerb run from rest, with the roads held over each."""
    changes = sorted({0.0, END} | {t + lag for lag in KERBED.values() for t in (UP, DOWN)})
    pieces, y = [], np.zeros(2 * N)
    for t0, t1 in zip(changes, changes[1:]):
        road = road_at(t0)
        if not y.any() and not any(z for z, _ in road.values()):
            # At rest on the flat: the static equilibrium, on the dampers' kinks at zero.
            pieces.append((t0, t1, lambda t: np.zeros(2 * N), road))
            continue
        segment = integrate(rhs, kinks(road), road, t0, t1, y, rtol)
        pieces += [(a, b, sol, road) for a, b, sol in segment]
        y = segment[-1][2](t1)
    return pieces


def outputs_at(t, rtol):
    """The outputs at `t`, as a Co-Simulation master reads them after the step that ends at
    `t`: the roads still at their values over that step."""
    pieces = run(rtol)
    _, _, sol, road = pieces[bisect.bisect_left([p[1] for p in pieces], t)]
    return outputs(sol(t), road)


def outputs(y, road):
    """The outputs at the state `y` with the roads at `road`."""
    q, v, a = y[:N], y[N:], accelerations(y, road)
    out = {}
    for i, (names, _) in enumerate(FORMAT.coordinates):
        out.update(zip(names, (q[i], v[i], a[i])))
    for e in ELEMENTS:
        extension, rate = e.arguments(y, road)
        if e.kind == "suspension":
            out[f"{e.name}.deflection"], out[f"{e.name}.velocity"] = extension, rate
        elif e.kind == "tire":
            out[f"{e.name}.force"] = -e.force(y, road)
        elif e.kind == "bumpstop":
            out[f"{e.name}.force"] = -e.force(y, road)
    for name, g in POINTS.items():
        out.update({f"{name}.z": g @ q, f"{name}.v": g @ v, f"{name}.a": g @ a})
    return out


NAMES = list(outputs(np.zeros(2 * N), road_at(0.0)))


def expected_at(times, rtol):
    """The outputs in NAMES' order, a row per time."""
    return np.array([list(outputs_at(t, rtol).values()) for t in times])


@functools.cache
def packaged():
    out = ROOT / "target" / "nonlinear-fmus"
    subprocess.run([str(BINARY), "package", "--model", str(FILE), "--out", str(out)], check=True, capture_output=True)
    fmus.register(MODEL, out / f"{MODEL}.fmu")
    return out


def co_simulation(h):
    packaged()
    slave = fmus.Slave(MODEL)
    slave.initialize()
    rows = []
    for k in range(round(END / h)):
        t = k * h
        slave.set({f"{r}.z": z for r, (z, _) in road_at(t + 1e-12).items()})
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(((k + 1) * h, slave.get(NAMES)))
    slave.close()
    return rows


def test_the_oracle_has_converged():
    """With its tolerance three times looser or tighter, the oracle the FMU is compared with
    moves by less than a fifth of the FMU test's 1e-9 of range: its own error leaves the
    comparison most of its margin. (Ten times looser is no gauge here: at 1e-12 the bump
    stops' stiff segments already cost 2e-9; nor is 100 ε, where DOP853's roundoff shows.)
    The right bump stops never engage."""
    grid = np.linspace(0.01, END, 150)
    used = expected_at(grid, 1e-13)
    for rtol in (3e-13, 3e-14):
        other = expected_at(grid, rtol)
        for j, name in enumerate(NAMES):
            span = np.ptp(used[:, j])
            if name.endswith("right.bumpstop.force"):
                assert span == 0 and not used[:, j].any() and not other[:, j].any(), name
                continue
            assert span > 0, f"{name} never moves"
            assert np.max(np.abs(used[:, j] - other[:, j])) <= 2e-10 * span, f"{name} at rtol {rtol}"


def test_the_run_crosses_every_kind_of_kink():
    """Both left bump stops engage past several of their kinks, and every damper passes kinks
    on both sides of zero: else the comparison below would prove less than it says."""
    grid = np.linspace(0.0005, END, 3000)
    values = [outputs_at(t, 1e-13) for t in grid]
    stops = [e for e in ELEMENTS if e.kind == "bumpstop"]
    for stop in stops[::2]:
        assert "left" in stop.name
        deflection = min(v[stop.name.replace("bumpstop", "suspension") + ".deflection"] for v in values)
        assert deflection < stop.extension_kinks[-4], stop.name
    for damper in (e for e in ELEMENTS if e.rate_kinks):
        rates = [v[f"{damper.name}.velocity"] for v in values]
        assert min(rates) < damper.rate_kinks[2] and max(rates) > damper.rate_kinks[-3], damper.name


@pytest.mark.parametrize("h", STEP_SIZES)
def test_co_simulation_equals_the_event_located_oracle(h):
    """Every output at every communication point within 1e-9 of its range: the FMU steps the
    exact solution, split at each kink, whatever the step size."""
    rows = co_simulation(h)
    got = np.array([r[1] for r in rows])
    expected = expected_at([t for t, _ in rows], 1e-13)
    for j, name in enumerate(NAMES):
        span = np.ptp(expected[:, j])
        error = np.max(np.abs(got[:, j] - expected[:, j]))
        assert error <= 1e-9 * span, f"h = {h}: {name} off by {error:.3e} of a range {span:.3e}"
