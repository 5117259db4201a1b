"""The nonlinear quarter car (examples/models/QuarterCarNonlinear.toml) as an FMU,
against an oracle written here from the model file's numbers alone: the equations of motion
of body and wheel with the damper and bump-stop tables and the lift-off tire, integrated by
scipy's DOP853 and stopped at every kink by its event location, so that no step of the
integrator straddles one. The car drives up a 10 cm kerb and off it again: the bump stop
engages, the wheel leaves the road, kinks are crossed many times."""

import ctypes
import functools
import subprocess

import fmpy
import mpmath
import numpy as np
import pytest
from fmpy.fmi3 import FMU3Slave
from scipy.optimize import brentq

import fmus
from event_located import integrate, table
from cli import BINARY, ROOT

MODEL = "QuarterCarNonlinear"
FILE = ROOT / "examples" / "models" / f"{MODEL}.toml"

# The model file's numbers.
BODY, WHEEL = 248.7, 38.0
SPRING = 25000.0
DAMPER = ([-1.6, -0.8, -0.4, -0.2, -0.1, 0.0, 0.1, 0.2, 0.4, 0.8, 1.6],
          [-966.0, -756.0, -588.0, -462.0, -294.0, 0.0, 420.0, 840.0, 1860.0, 2340.0, 3300.0])
CLEARANCE = 0.08
# The bump stop's force against its extension from contact.
STOP = ([-0.030, -0.027, -0.025, -0.023, -0.021, -0.019, -0.017, -0.015, -0.012, -0.010, -0.008, -0.006, -0.004,
         -0.002, 0.0],
        [-108691.0, -78083.0, -52427.0, -31862.0, -16527.0, -6559.0, -2098.0, -1085.0, -596.0, -393.0, -269.0,
         -167.0, -88.0, -32.0, 0.0])
TIRE = 150000.0
# The tire's static load: it carries both masses (gravity's standard value, the default).
STATIC_LOAD = (BODY + WHEEL) * 9.80665

KERB, UP, DOWN, END = 0.10, 0.1, 1.0, 2.0
STEP_SIZES = [1e-4, 1e-3, 0.01, 0.05]


def forces(y, road):
    """The element laws' f (each element exerts -f along its geometry): the suspension's
    (spring, damper, bump stop), the tire's, and the bump stop's alone."""
    z1, z2, v1, v2 = y
    e, rate = z1 - z2, v1 - v2
    stop = table(*STOP, e + CLEARANCE) if e < -CLEARANCE else 0.0
    suspension = SPRING * e + table(*DAMPER, rate) + stop
    tire = min(TIRE * (z2 - road), STATIC_LOAD)
    return suspension, tire, stop


def rhs(t, y, road):
    suspension, tire, _ = forces(y, road)
    return [y[2], y[3], -suspension / BODY, (suspension - tire) / WHEEL]


def kinks(road):
    """Every switching function: extension and rate minus each breakpoint, the bump stop's
    contact, the tire's load."""
    def extension(b):
        return lambda t, y, _: y[0] - y[1] - b

    def rate(b):
        return lambda t, y, _: y[2] - y[3] - b

    events = [extension(b - CLEARANCE) for b in STOP[0][1:]] + [rate(b) for b in DAMPER[0][1:-1]]
    events += [lambda t, y, _: STATIC_LOAD - TIRE * (y[1] - road)]
    for event in events:
        event.terminal = True
    return events


def road_at(t):
    return KERB if UP <= t < DOWN else 0.0


def run_oracle(segments, rtol):
    """The pieces of a run from rest whose road stands at `road` over each `(t0, t1, road)`."""
    pieces, y = [], np.zeros(4)
    for t0, t1, road in segments:
        if t1 <= t0:
            continue
        if road == 0.0 and not y.any():
            # At rest on the flat: the static equilibrium, on the breakpoints at zero.
            pieces.append((t0, t1, lambda t: np.zeros(4), 0.0))
            continue
        segment = integrate(rhs, kinks(road), road, t0, t1, y, rtol)
        pieces += [(a, b, sol, road) for a, b, sol in segment]
        y = segment[-1][2](t1)
    return pieces


@functools.cache
def oracle(rtol, kerb=KERB, end=END):
    """The pieces of the kerb run: the road steps up at UP and down at DOWN."""
    return run_oracle([(0.0, UP, 0.0), (UP, min(DOWN, end), kerb), (min(DOWN, end), end, 0.0)], rtol)


def outputs_at(pieces, t):
    """States, accelerations and forces at `t`, as a Co-Simulation master reads them after the
    step that ends at `t`: the road still at its value over that step."""
    a, b, sol, road = next(p for p in pieces if p[0] < t <= p[1])
    y = sol(t)
    suspension, tire, stop = forces(y, road)
    z1, z2, v1, v2 = y
    return {"body.z": z1, "wheel.z": z2, "body.v": v1, "wheel.v": v2, "body.a": -suspension / BODY,
            "wheel.a": (suspension - tire) / WHEEL, "suspension.deflection": z1 - z2,
            "bumpstop.force": -stop, "tire.force": -tire, "tire.contact": float(TIRE * (z2 - road) < STATIC_LOAD)}


def oracle_outputs(t, rtol):
    return outputs_at(oracle(rtol), t)


NAMES = ["body.z", "wheel.z", "body.v", "wheel.v", "body.a", "wheel.a", "suspension.deflection", "bumpstop.force",
         "tire.force", "tire.contact"]


@functools.cache
def packaged():
    out = ROOT / "target" / "nonlinear-fmus"
    subprocess.run([str(BINARY), "package", "--model", str(FILE), "--out", str(out)], check=True, capture_output=True)
    fmus.register(MODEL, out / f"{MODEL}.fmu")
    return out


def co_simulation(h, road=road_at, end=END):
    packaged()
    slave = fmus.Slave(MODEL)
    slave.initialize()
    rows = []
    for k in range(round(end / h)):
        t = k * h
        slave.set({"road.z": road(t + 1e-12)})
        slave.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(((k + 1) * h, slave.get(NAMES)))
    slave.close()
    return rows


def assert_within(rows, expected_at, tolerance, what):
    """Every output of `rows` (time, values) within `tolerance` of its range from the oracle's
    (the contact flag may differ only where the load is within roundoff of the static load)."""
    got = np.array([r[1] for r in rows])
    expected = np.array([[expected_at(t)[n] for n in NAMES] for t, _ in rows])
    for j, name in enumerate(NAMES):
        span = np.ptp(expected[:, j])
        if name == "tire.contact":
            assert np.mean(got[:, j] != expected[:, j]) < 1e-3, name
            continue
        error = np.max(np.abs(got[:, j] - expected[:, j]))
        assert error <= tolerance * span, f"{what}: {name} off by {error:.3e} of a range {span:.3e}"


def test_the_oracle_has_converged():
    """At a tolerance 100 times looser the oracle still meets the FMU test's 1e-9 of range, so
    at the tolerance used its own error is some 100 times below it."""
    grid = np.linspace(0.01, END, 200)
    for name in NAMES:
        fine = np.array([oracle_outputs(t, 1e-13)[name] for t in grid])
        coarse = np.array([oracle_outputs(t, 1e-11)[name] for t in grid])
        span = np.ptp(fine)
        assert span > 0, f"{name} never moves"
        assert np.max(np.abs(fine - coarse)) <= 1e-9 * span, name


def test_the_run_crosses_every_kind_of_kink():
    """The bump stop engages past several of its kinks, the tire lifts off, the damper's kinks
    on both sides of zero are passed: else the comparison below would prove less than it says."""
    grid = np.linspace(0.0005, END, 4000)
    values = [oracle_outputs(t, 1e-13) for t in grid]
    deflection = np.array([v["suspension.deflection"] for v in values])
    assert deflection.min() < -CLEARANCE + STOP[0][-4] and deflection.max() > 0.0
    assert min(v["tire.contact"] for v in values) == 0.0
    rates = np.array([v["body.v"] - v["wheel.v"] for v in values])
    assert rates.min() < DAMPER[0][3] and rates.max() > DAMPER[0][-3]


@pytest.mark.parametrize("h", STEP_SIZES)
def test_co_simulation_equals_the_event_located_oracle(h):
    """Every output at every communication point within 1e-9 of its range: the FMU steps the
    exact solution, split at each kink, whatever the step size."""
    assert_within(co_simulation(h), lambda t: oracle_outputs(t, 1e-13), 1e-9, f"h = {h}")


def mpmath_step(y0, h, digits=40):
    """The exact state after `h` from `y0` (the road at rest, the tire in contact, the bump stop
    open, the damper's rate starting in compression within 0.1 m/s of zero), to `digits`
    digits: the car is linear on each side of the damper's kink at zero, e^{A t} there, and the
    crossing is the root of the rate along the first side's exact trajectory."""
    with mpmath.workdps(digits):
        slopes = [mpmath.mpf(DAMPER[1][i + 1] - DAMPER[1][i]) / (mpmath.mpf(DAMPER[0][i + 1]) - DAMPER[0][i]) for i in (4, 5)]

        def system(c):
            k, kt, m1, m2 = mpmath.mpf(SPRING), mpmath.mpf(TIRE), mpmath.mpf(BODY), mpmath.mpf(WHEEL)
            return mpmath.matrix([[0, 0, 1, 0], [0, 0, 0, 1], [-k / m1, k / m1, -c / m1, c / m1],
                                  [k / m2, -(k + kt) / m2, c / m2, -c / m2]])

        compression, rebound = system(slopes[0]), system(slopes[1])
        x0 = mpmath.matrix([mpmath.mpf(v) for v in y0])

        def along(t):
            return mpmath.expm(compression * t) * x0

        crossing = mpmath.findroot(lambda t: along(t)[2] - along(t)[3], (mpmath.mpf(0), mpmath.mpf(h)), solver="illinois")
        assert 0 < crossing < h
        after = along(crossing)
        # Nothing else is crossed: the rate within the kinks at ±0.1 m/s on both sides, the
        # tire on the road, the bump stop open.
        for t in np.linspace(0.0, h, 51):
            x = along(t) if t <= crossing else mpmath.expm(rebound * (t - crossing)) * after
            assert abs(x[2] - x[3]) < 0.1 and TIRE * x[1] < STATIC_LOAD and x[0] - x[1] > -CLEARANCE
        return [float(v) for v in mpmath.expm(rebound * (h - crossing)) * after], float(crossing)


def test_a_step_across_a_kink_is_the_40_digit_solution():
    """From a state whose damper rate is in compression, one step of 50 ms that crosses the
    kink at zero, and the same 50 ms in five steps: the states are mpmath's 40-digit exact
    solution (e^{A t} on each side, the crossing located by its root) to within 1e-13 of their
    size, where a double-precision exponential and crossing time leave a few ulps."""
    packaged()
    y0 = [0.002, -0.001, 0.0, 0.06]
    expected, crossing = mpmath_step(y0, 0.05)
    assert 0.005 < crossing < 0.045
    names = ["body.z", "wheel.z", "body.v", "wheel.v"]
    starts = {f"start.{n}": v for n, v in zip(names, y0)}
    for steps in (1, 5):
        slave = fmus.Slave(MODEL, parameters=starts)
        slave.initialize()
        for _ in range(steps):
            slave.step(0.05 / steps)
        got = slave.get(names)
        slave.close()
        scale = max(abs(v) for v in expected)
        for name, a, b in zip(names, got, expected):
            assert abs(a - b) <= 1e-13 * scale, f"{steps} steps: {name} {a!r} against {b!r}"


def deepest(kerb):
    """The least suspension extension after the car drives from rest up a kerb of `kerb` m: at
    the first zero of the extension rate, a damper breakpoint, where the oracle stops."""
    pieces = integrate(rhs, kinks(kerb), kerb, 0.0, 0.4, np.zeros(4), 1e-13)
    return min(sol(b)[0] - sol(b)[1] for a, b, sol in pieces)


def test_a_grazing_contact_is_stepped_as_the_oracle():
    """A kerb whose first compression just touches the bump stop (its switching function
    reaches zero and turns back, to 1e-15 m): the step that grazes it is proved or located like
    any other, and every output stays within 1e-9 of its range at steps from 0.1 ms to 50 ms."""
    kerb = brentq(lambda k: deepest(k) + CLEARANCE, 0.03, KERB, xtol=1e-16, rtol=4 * np.finfo(float).eps)
    pieces = oracle(1e-13, kerb, 0.61)
    assert abs(deepest(kerb) + CLEARANCE) < 1e-12
    for h in STEP_SIZES:
        rows = co_simulation(h, road=lambda t: kerb if UP <= t < DOWN else 0.0, end=0.6)
        assert_within(rows, lambda t: outputs_at(pieces, t), 1e-9, f"grazing, h = {h}")
        assert max(r[1][NAMES.index("bumpstop.force")] for r in rows) < 1e-6


def test_random_call_sequences_with_saved_states_follow_the_oracle():
    """Steps of random sizes from 1 ms to 50 ms under a road that jumps between random heights
    up to 12 cm (bump stop and lift-off), FMU states saved at random points and the steps after
    them taken again from the restored state: every replay is the first run bit for bit, and
    every output at every communication point within 1e-9 of its range from the oracle."""
    packaged()
    rng = np.random.default_rng(2412)
    segments, t, road = [], 0.0, 0.0
    while t < 1.5:
        h = float(rng.choice([1e-3, 4e-3, 0.01, 0.03, 0.05]))
        if rng.random() < 0.25:
            road = float(rng.choice([0.0, 0.03, 0.06, 0.1, 0.12]))
        segments.append((t, t + h, road))
        t += h
    slave = fmus.Slave(MODEL)
    slave.initialize()
    rows, k = [], 0
    while k < len(segments):
        if rng.random() < 0.1:
            state = slave.fmu.getFMUstate()
            ahead = segments[k:k + 5]
            first = []
            for t0, t1, road in ahead:
                slave.set({"road.z": road})
                slave.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
                first.append(slave.get(NAMES))
            slave.fmu.setFMUstate(state)
            slave.fmu.freeFMUstate(state)
        else:
            ahead, first = segments[k:k + 1], None
        for i, (t0, t1, road) in enumerate(ahead):
            slave.set({"road.z": road})
            slave.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
            values = slave.get(NAMES)
            assert first is None or values == first[i], f"the replay after a restore differs at {t1}"
            rows.append((t1, values))
        k += len(ahead)
    slave.close()
    pieces = run_oracle(segments, 1e-13)
    assert min(r[1][NAMES.index("tire.contact")] for r in rows) == 0.0
    assert max(r[1][NAMES.index("bumpstop.force")] for r in rows) > 0.0
    assert_within(rows, lambda t: outputs_at(pieces, t), 1e-9, "random sequence")


def road_signal():
    """The kerb as fmpy's input: repeated times make its steps, which fmpy's Model Exchange
    loop takes as time events."""
    signal = np.array([(0.0, 0.0), (UP, 0.0), (UP, KERB), (DOWN, KERB), (DOWN, 0.0), (END, 0.0)],
                      dtype=[("time", float), ("road.z", float)])
    return signal


@pytest.mark.parametrize("edition", ["FMI 2.0", "FMI 3.0"])
def test_model_exchange_under_cvode_agrees_with_the_oracle(edition):
    """fmpy's CVode on the piecewise-linear right-hand side, stopping at each event indicator's
    zero: within 1e-5 of each output's range at a relative tolerance of 1e-9 — global error of
    the integrator, which its tolerance bounds per step only, over some 2000 steps and events."""
    packaged()
    path = fmus.path(MODEL) if edition == "FMI 2.0" else fmus.path3(MODEL)
    result = fmpy.simulate_fmu(path, fmi_type="ModelExchange", stop_time=END, output_interval=0.001,
                               relative_tolerance=1e-9, input=road_signal(), output=NAMES)
    # Away from the road's steps, where fmpy records both sides at one time.
    rows = [r for r in result if 0.0 < r["time"] and min(abs(r["time"] - UP), abs(r["time"] - DOWN)) > 1e-9]
    expected = {n: np.array([oracle_outputs(r["time"], 1e-13)[n] for r in rows]) for n in NAMES}
    for name in NAMES:
        if name == "tire.contact":
            continue
        got = np.array([r[name] for r in rows])
        error, span = np.max(np.abs(got - expected[name])), np.ptp(expected[name])
        assert error <= 1e-5 * span, f"{edition}: {name} off by {error:.3e} of a range {span:.3e}"


def test_event_indicators_cross_zero_at_the_kinks():
    """Each indicator is its argument minus its breakpoint, or the tire's load margin, in the
    model's order: read through fmpy's Model Exchange instance at states set by hand."""
    packaged()
    md = fmus.description(fmus.path(MODEL))
    count = len(DAMPER[0]) - 2 + len(STOP[0]) - 1 + 1
    assert md.numberOfEventIndicators == count
    fmu = fmpy.instantiate_fmu(fmus.unzipped(fmus.path(MODEL)), md, fmi_type="ModelExchange")
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    road = 0.01
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setReal([vr["road.z"]], [road])
    for y in ([0.01, -0.02, 0.3, -0.2], [-0.05, 0.01, -0.4, 0.5], [0.0, 0.2, 0.0, 0.0]):
        fmu.setContinuousStates((ctypes.c_double * 4)(*y), 4)
        indicators = (ctypes.c_double * count)()
        fmu.getEventIndicators(indicators, count)
        got = np.array(indicators)
        e, rate = y[0] - y[1], y[2] - y[3]
        expected = [rate - b for b in DAMPER[0][1:-1]] + [e - (b - CLEARANCE) for b in STOP[0][1:]]
        expected += [STATIC_LOAD - TIRE * (y[1] - road)]
        assert np.allclose(got, expected, rtol=1e-14, atol=1e-12), (y, got, expected)
    fmu.terminate()
    fmu.freeInstance()


def test_fmu_states_carry_the_run_across_kinks():
    """Saved mid-run (bump stop engaged), serialized, restored into a fresh instance: the rest
    of the run is the same bit for bit as the run that went on."""
    packaged()
    h = 0.01

    def run(slave, k0, k1):
        rows = []
        for k in range(k0, k1):
            slave.set({"road.z": road_at(k * h + 1e-12)})
            slave.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            rows.append(slave.get(NAMES))
        return rows

    first = fmus.Slave(MODEL)
    first.initialize()
    run(first, 0, 13)
    assert first.get(["bumpstop.force"])[0] > 0, "the save point should be in contact"
    state = first.fmu.getFMUstate()
    blob = first.fmu.serializeFMUstate(state)
    went_on = run(first, 13, 150)
    second = fmus.Slave(MODEL, name="restored")
    second.initialize()
    second.fmu.setFMUstate(second.fmu.deSerializeFMUstate(blob))
    assert run(second, 13, 150) == went_on
    first.close()
    second.close()


def test_a_table_out_of_order_at_run_time_is_refused_and_changes_nothing():
    """A damper force set below its neighbour (a damper that pushes) and a bump-stop force not
    increasing are fmi2Error with the parameter named; the run goes on as if never asked."""
    packaged()
    messages = []
    fmu, vr = fmus.instantiate_logged(MODEL, messages)
    twin = fmus.Slave(MODEL, name="twin")
    fmu.setupExperiment(startTime=0.0)
    for f in (fmu, twin.fmu):
        f.enterInitializationMode()
        f.exitInitializationMode()
    for name, value in [("suspension.damping.force[2]", -1600.0), ("bumpstop.stiffness.force[4]", -100000.0)]:
        with pytest.raises(fmpy.fmi1.FMICallException):
            fmu.setReal([vr[name]], [value])
        assert name in messages[-1], messages[-1]
    for k in range(40):
        t = k * 0.01
        for f in (fmu, twin.fmu):
            f.setReal([vr["road.z"]], [road_at(t + UP)])
            f.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
    assert fmu.getReal([vr[n] for n in NAMES]) == twin.get(NAMES)
    fmu.terminate()
    fmu.freeInstance()
    twin.close()


def test_a_table_set_force_by_force_before_the_run_is_checked_as_a_whole():
    """Before initialization ends an importer sets a table's forces one at a time (fmpy's start
    values do), through orders that are not yet the table's: each set is taken, and the table
    is checked when initialization ends. Left out of order there, fmi2ExitInitializationMode
    is fmi2Error naming the forces, and the instance can be put right and initialized."""
    packaged()
    messages = []
    fmu, vr = fmus.instantiate_logged(MODEL, messages)
    fmu.setupExperiment(startTime=0.0)
    # Rebound at 0.4 m/s raised above 0.8 m/s's, then 0.8 m/s's raised above it.
    forces = [f"suspension.damping.force[{k}]" for k in (9, 10)]
    raised = [DAMPER[1][9] + 60.0, DAMPER[1][9] + 160.0]
    fmu.setReal([vr[forces[0]]], [raised[0]])
    fmu.enterInitializationMode()
    with pytest.raises(fmpy.fmi1.FMICallException):
        fmu.exitInitializationMode()
    assert forces[0] in messages[-1] and forces[1] in messages[-1], messages[-1]
    fmu.setReal([vr[forces[1]]], [raised[1]])
    fmu.exitInitializationMode()
    assert fmu.getReal([vr[f] for f in forces]) == raised
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    fmu.terminate()
    fmu.freeInstance()


def test_the_fmi3_edition_steps_as_the_fmi2_one_and_refuses_the_same():
    """FMI 3.0 Co-Simulation over the kerb: every output the FMI 2.0 edition's, bit for bit;
    a table force out of order is fmi3Error there too (after which FMI 3.0 allows no step, so
    that instance is a separate one)."""
    packaged()
    path = fmus.path3(MODEL)
    md = fmus.description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}

    def started(name):
        fmu = FMU3Slave(guid=md.guid, unzipDirectory=fmus.unzipped(path),
                        modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        fmu.instantiate()
        fmu.enterInitializationMode(startTime=0.0)
        fmu.exitInitializationMode()
        return fmu

    refusing = started("refusing")
    with pytest.raises(fmpy.fmi1.FMICallException):
        refusing.setFloat64([vr["suspension.damping.force[2]"]], [-1600.0])
    refusing.freeInstance()
    fmu3 = started("fmi3")
    h, rows3 = 0.01, []
    for k in range(round(END / h)):
        fmu3.setFloat64([vr["road.z"]], [road_at(k * h + 1e-12)])
        fmu3.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        rows3.append(fmu3.getFloat64([vr[n] for n in NAMES]))
    fmu3.terminate()
    fmu3.freeInstance()
    assert rows3 == [r[1] for r in co_simulation(h)]
