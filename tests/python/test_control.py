"""Closed loops: the car FMU with one SuspensionController FMU per corner, against an oracle built
here from the model file (scipy). The co-simulated ideal skyhook converges to the continuous
closed loop at order 1 in the communication step; `ridefmu ride --controller` gives the closed
loop's exact spectral RMS values; semi-active laws never push (force x damper velocity <= 0 at
every sample); and the eFMI M06 quarter vehicle is compared passive against skyhook."""

import csv
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import scipy.integrate
import scipy.linalg

import cli
import fmus
import oracle

C_SKY, C_GROUND = 2500.0, 1000.0


def closed_loop(model, p, law, gain):
    """A + B_F K of the ideal law at every corner (skyhook F = -c v_body above the corner,
    groundhook F = c v_wheel, each actuator along its own suspension), B, and K with the
    actuator inputs' indices."""
    m = oracle.Model(model, p)
    A, B = m.state_space()
    forces = [m.input_names.index(f"{s}.force") for s in oracle.file(model).actuated()]
    K = np.zeros((len(forces), A.shape[0]))
    for k, suspension in enumerate(oracle.file(model).actuated()):
        prefix = suspension.removesuffix("suspension")
        measured = f"{prefix}body.v" if law == "skyhook" else f"{prefix}wheel.v"
        c, _ = m.output_matrices([measured])
        K[k] = (-1.0 if law == "skyhook" else 1.0) * gain * c[0]
    return A + B[:, forces] @ K, B, (K, forces)


class Controller:
    """One SuspensionController instance (Co-Simulation) with named access."""

    def __init__(self, law, name, **coefficients):
        self.slave = fmus.Slave("SuspensionController", coefficients, name=name)
        self.slave.fmu.setInteger([self.slave.vr["law"]], [law])
        self.slave.initialize()

    def force(self, measured):
        self.slave.set(measured)
        return self.slave.get(["force"])[0]


def cosimulate_skyhook(h, stop):
    """QuarterCar2DOF from a displaced body, flat road, closed by an ideal skyhook FMU: the
    force from the outputs at each communication point, held over the step."""
    car = fmus.Slave("QuarterCar2DOF", {"start.body.z": 0.05})
    car.initialize()
    controller = Controller(1, f"skyhook-{h}")
    for _ in range(round(stop / h)):
        body_v, wheel_v, velocity = car.get(["body.v", "wheel.v", "suspension.velocity"])
        car.set({"suspension.force": controller.force({"body.v": body_v, "wheel.v": wheel_v, "suspension.velocity": velocity})})
        car.step(h)
    state = np.array(car.get(["body.z", "wheel.z", "body.v", "wheel.v"]))
    car.close()
    controller.slave.close()
    return state


def test_the_cosimulated_skyhook_converges_to_the_closed_loop_at_order_one():
    model, stop = "QuarterCar2DOF", 1.0
    p = oracle.parameters(model)
    A, _, _ = closed_loop(model, p, "skyhook", C_SKY)
    exact = scipy.linalg.expm(A * stop) @ np.array([0.05, 0.0, 0.0, 0.0])
    steps = [stop / n for n in (100, 200, 400, 800, 1600)]
    errors = [cosimulate_skyhook(h, stop) - exact for h in steps]
    # The sample-and-hold loop errs by e(h) = c1 h + c2 h^2 + ..., c1 a vector: its component
    # along the finest error is a signed scalar with the same expansion.
    direction = errors[-1] / np.linalg.norm(errors[-1])
    e = np.array([err @ direction for err in errors])
    h = np.array(steps)
    order = np.polyfit(np.log(h), np.log(np.abs(e)), 1)[0]
    # The local slope of log|e| over log h is 1 + (c2/c1) h / (1 + (c2/c1) h): the fit over
    # h <= h0 departs from 1 by at most |c2/c1| h0 / (1 - |c2/c1| h0). Richardson on the two
    # coarsest steps gives c2 = 2 (e0 - 2 e1) / h0^2 and c1 = e0 / h0 - c2 h0, to O(h0) of
    # themselves: twice the bound allows for that.
    c2 = 2 * (e[0] - 2 * e[1]) / h[0] ** 2
    c1 = e[0] / h[0] - c2 * h[0]
    rho = abs(c2 / c1) * h[0]
    tolerance = 2 * rho / (1 - rho)
    print(f"skyhook co-simulation: errors {np.abs(e)}, fitted order {order:.4f}, tolerance {tolerance:.4f}")
    assert tolerance < 0.25, "the steps are too coarse to tell the order"
    assert abs(order - 1) <= tolerance
    # Every other component is smaller than the leading one's bound at the finest step.
    assert np.linalg.norm(errors[-1] - e[-1] * direction) <= 1e-9 * np.linalg.norm(errors[-1])


def spectral_rms(model, p, loop, names, speed, gd0, band=None):
    """RMS of outputs on a white road velocity of intensity q = 2 pi^2 n0^2 Gd0 v (waviness 2,
    every wheel on one profile, no delay: the quarter car), by scipy's quadrature of
    q / pi * integral over omega (within `band`, rad/s, if given) of |H(i omega)|^2, the
    outputs closed by the loop's forces."""
    A, B, (K, forces) = loop
    m = oracle.Model(model, p)
    Cy, Dy = m.output_matrices(names)
    Cy = Cy + Dy[:, forces] @ K
    q = 2 * np.pi ** 2 * 0.1 ** 2 * gd0 * speed
    n2 = A.shape[0]
    z, v = m.input_names.index("road.z"), m.input_names.index("road.v")

    def spectrum(w, k):
        s = 1j * w
        x = np.linalg.solve(s * np.eye(n2) - A, B[:, z] / s + B[:, v])
        return abs(Cy[k] @ x + Dy[k, z] / s + Dy[k, v]) ** 2

    poles = sorted(abs(np.linalg.eigvals(A)))
    lo, hi = band or (1e-9, 1e3 * poles[-1])
    breaks = [lo] + [w for w in poles if lo < w < hi] + [hi]
    values = []
    for k in range(len(names)):
        total = sum(scipy.integrate.quad(spectrum, a, b, args=(k,), limit=400, epsabs=0, epsrel=1e-11)[0] for a, b in zip(breaks, breaks[1:]))
        if band is None:
            total += scipy.integrate.quad(spectrum, hi, np.inf, args=(k,), limit=400, epsabs=0, epsrel=1e-11)[0]
        values.append(np.sqrt(q / np.pi * total))
    return np.array(values)


# The eFMI test case M06 SkyhookGroundhook quarter vehicle (modelica/efmi-testcases,
# eFMI_TestCases/M06_SkyhookGroundhook/PlantModels/QuarterVehiclePlant.mo: m_b = 250 kg,
# m_w = 30 kg, c_b = 20 kN/m, c_w = 250 kN/m, d_w = 500 N.s/m, damper dMin = 200, dMax = 1000
# N.s/m), as the QuarterCar2DOF's parameters.
M06 = {"body.mass": 250.0, "wheel.mass": 30.0, "suspension.stiffness": 20000.0, "tire.stiffness": 250000.0,
       "tire.damping": 500.0, "rayleigh.beta": 0.0}
OUTPUTS = ["body.a", "suspension.deflection"]


@pytest.mark.parametrize("law,gain", [("skyhook", 1000.0), ("groundhook", 1000.0), ("skyhook", 4000.0)])
@pytest.mark.parametrize("damping", [200.0, 1000.0])
def test_ride_with_an_ideal_controller_gives_the_closed_loops_spectral_rms(law, gain, damping):
    model = "QuarterCar2DOF"
    p = oracle.parameters(model, **M06, **{"suspension.damping": damping})
    expected = spectral_rms(model, p, closed_loop(model, p, law, gain), OUTPUTS, 50 / 3.6, 256e-6)
    got = cli.json_of("ride", model, "--road-class", "C", "--speed", "50km/h", "--white", "--controller", law,
                      *cli.sets({**M06, "suspension.damping": damping, f"controller.{law}.damping": gain}))["metrics"]
    for name, value in zip(OUTPUTS, expected):
        # Both quadratures are converged to 1e-9 of the value or better.
        assert got[name]["rms"] == pytest.approx(value, rel=1e-8), (name, law, gain, damping)


def test_the_m06_quarter_vehicle_skyhook_beats_its_passive_damper_in_comfort():
    """On the M06 plant: the passive damper at either limit against the ideal skyhook of gain
    1000 N.s/m (the damper's upper limit) over a 200 N.s/m passive damper. The comparison is with
    the scipy closed loop above, not with published numbers (M06 ships reference trajectories of
    a bump, not ride statistics): the classic trade-off, skyhook below both passive settings in
    body acceleration."""
    model = "QuarterCar2DOF"
    rows = {}
    for label, damping, gain in [("passive 200", 200.0, 0.0), ("passive 1000", 1000.0, 0.0), ("skyhook 1000", 200.0, 1000.0)]:
        p = oracle.parameters(model, **M06, **{"suspension.damping": damping})
        rows[label] = spectral_rms(model, p, closed_loop(model, p, "skyhook", gain), OUTPUTS, 50 / 3.6, 256e-6)
    print({k: v.tolist() for k, v in rows.items()})
    assert rows["skyhook 1000"][0] < min(rows["passive 200"][0], rows["passive 1000"][0])


def test_compare_gives_the_exact_rows_of_the_band_limited_road(fmu_dir):
    """compare's passive and ideal-law rows: the spectral RMS over the Road unit's band
    (0.011 to 2.83 cycles/m at the speed), here by scipy on the M06 vehicle."""
    model, speed = "QuarterCar2DOF", 50 / 3.6
    sets = {**M06, "suspension.damping": 1000.0, "controller.skyhook.damping": 2500.0, "controller.groundhook.damping": 1500.0}
    rows = {r["law"]: r for r in cli.json_of("compare", model, "--duration", "20", "--fmu-dir", fmu_dir, *cli.sets(sets))["laws"]}
    p = oracle.parameters(model, **M06, **{"suspension.damping": 1000.0})
    band = (2 * np.pi * speed * 0.011, 2 * np.pi * speed * 2.83)
    names = ["body.a", "suspension.deflection", "tire.force"]
    for label, law, gain in [("passive", "skyhook", 0.0), ("ideal skyhook", "skyhook", 2500.0), ("groundhook", "groundhook", 1500.0)]:
        expected = spectral_rms(model, p, closed_loop(model, p, law, gain), names, speed, 256e-6, band)
        got = [rows[label]["body.a"], rows[label]["suspension.deflection"], rows[label]["tire.force"]]
        np.testing.assert_allclose(got, expected, rtol=1e-8, err_msg=label)
    # The semi-active rows are runs (their laws are checked above): present and finite.
    for label in ["semi-active skyhook", "acceleration-driven damper"]:
        assert rows[label]["method"] == "simulated" and all(np.isfinite(rows[label][k]) for k in names)


def test_compare_carpet_plot_draws_the_json_carpet(tmp_path, fmu_dir):
    """compare's SVG carpet: one line per skyhook gain (over the passive dampings) and one per
    passive damping (over the gains), whose vertices are the JSON carpet's (Wk RMS, tire load
    RMS) pairs under one affine map of the axes, to the pixel the SVG rounds to."""
    figure = tmp_path / "carpet.svg"
    document = cli.json_of("compare", "QuarterCar2DOF", "--duration", "2", "--fmu-dir", fmu_dir, "--plot", figure)
    carpet = document["carpet"]
    gains = sorted({c["skyhook"] for c in carpet})
    dampings = sorted({c["passive"] for c in carpet})
    at = {(c["skyhook"], c["passive"]): (c["body.a_wk"], c["tire.force"]) for c in carpet}
    # The data series are the thick lines with a vertex per grid value (the axes and ticks
    # are one pixel wide, the legend's samples have two vertices).
    lines = [[tuple(map(float, p.split(","))) for p in e.get("points").split()]
             for e in ET.parse(figure).getroot().iter() if e.tag.endswith("polyline") and e.get("stroke-width") == "2"]
    lines = [line for line in lines if len(line) > 2]
    expected = [[at[(g, c)] for c in dampings] for g in gains] + [[at[(g, c)] for g in gains] for c in dampings]
    assert [len(line) for line in lines] == [len(e) for e in expected]
    pixels = np.array([p for line in lines for p in line])
    data = np.array([p for e in expected for p in e])
    for axis in range(2):
        fit = np.polyfit(data[:, axis], pixels[:, axis], 1)
        # Vertices are rounded to whole pixels: within half a pixel of the map, plus the fit's
        # own share of that rounding.
        assert np.abs(np.polyval(fit, data[:, axis]) - pixels[:, axis]).max() <= 1.0, axis
    assert np.polyfit(data[:, 1], pixels[:, 1], 1)[0] < 0, "tire load grows upwards"


def read_run(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


@pytest.mark.parametrize("model", ["QuarterCar2DOF", "FullCar"])
@pytest.mark.parametrize("law", ["semi-skyhook", "add"])
def test_semi_active_laws_never_push(model, law, tmp_path, fmu_dir):
    out = tmp_path / "run.csv"
    done = cli.run("simulate", model, "--controller", law, "--duration", "5", "--road", "iso8608:D",
                   "--set", "controller.damper.max=3000", "--out", out, "--fmu-dir", fmu_dir)
    assert done.returncode == 0, done.stderr
    run = read_run(out)
    for suspension in oracle.file(model).actuated():
        prefix = suspension.removesuffix("suspension")
        controller = "controller" if not prefix else "controller_" + prefix.rstrip(".").replace(".", "_")
        force, damping, velocity = run[f"{controller}.force"], run[f"{controller}.damping"], run[f"{suspension}.velocity"]
        assert np.all(force * velocity <= 0), (model, law, suspension)
        assert np.all((200.0 <= damping) & (damping <= 3000.0))
        # Both ends of the range are used, and the force is not trivially 0.
        assert damping.min() == 200.0 and damping.max() == 3000.0 and np.abs(force).max() > 100.0


def test_compare_takes_a_model_file_as_the_other_analyses_do(tmp_path, fmu_dir):
    """`compare --model FILE` packages the file's car for its co-simulated laws: the same file
    as the shipped QuarterCar2DOF under another name gives the same table, to the bit."""
    text = (cli.ROOT / "crates/core/src/models/QuarterCar2DOF.toml").read_text()
    model = tmp_path / "own.toml"
    model.write_text(text.replace('name = "QuarterCar2DOF"', 'name = "OwnQuarterCar"'))
    shipped = cli.json_of("compare", "QuarterCar2DOF", "--duration", "2", "--fmu-dir", fmu_dir)
    own = cli.json_of("compare", "--model", model, "--duration", "2", "--fmu-dir", fmu_dir)
    assert own["laws"] == shipped["laws"] and own["carpet"] == shipped["carpet"]
