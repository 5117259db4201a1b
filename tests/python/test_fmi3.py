"""The FMI 3.0 editions against the FMI 2.0 ones. Where the same importer makes the same calls
on both, the results are equal bit for bit: fmpy Co-Simulation (also with the first-order hold,
by intermediate update in FMI 3.0 and input derivatives in FMI 2.0) and Model Exchange, and
fmi-sim Co-Simulation and Model Exchange; ecos runs the FMI 3.0 editions and agrees with fmpy's
FMI 2.0 run to 1e-12 of each output's range, as the FMI 2.0 importer tests do. fmpy's validator
and fmu-manipulation-toolbox's checker find nothing. (libcosim runs FMI 2.0 only.)"""

import csv
import ctypes
import pathlib
import subprocess
import zlib

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Model, FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.validation import validate_fmu

import fmus
import oracle
from oracle import MODELS

def seeded(name):
    return np.random.default_rng(zlib.crc32(name.encode()))


def bits(a):
    return np.asarray(a, dtype=np.float64).view(np.uint64)


def assert_same_bits(a, b, what):
    for name in b.dtype.names:
        assert (bits(a[name]) == bits(b[name])).all(), f"{what}: {name} differs by {np.abs(a[name] - b[name]).max()}"


@pytest.mark.parametrize("model", MODELS + oracle.OTHER_UNITS)
def test_fmpy_validation_finds_nothing(model):
    assert validate_fmu(fmus.path3(model)) == []


@pytest.mark.parametrize("model", MODELS + oracle.OTHER_UNITS)
def test_fmu_manipulation_toolbox_finds_no_error(model, assert_fmutool_finds_nothing):
    assert_fmutool_finds_nothing(fmus.path3(model), "3")


@pytest.mark.parametrize("model", MODELS)
def test_same_variables_units_and_defaults(model):
    md2, md3 = fmus.description(fmus.path(model)), fmus.description(fmus.path3(model))
    assert md3.guid == md2.guid
    v3 = {v.name: v for v in md3.modelVariables}
    time = v3.pop("time")
    assert (time.causality, time.variability, time.declaredType.unit) == ("independent", "continuous", "s")
    assert list(v3) == [v.name for v in md2.modelVariables]
    for v in md2.modelVariables:
        w = v3[v.name]
        assert (w.valueReference, w.causality, w.variability, w.initial, w.start) == (v.valueReference, v.causality, v.variability, v.initial, v.start), v.name
        assert w.type == {"Real": "Float64", "Integer": "Int32", "String": "String"}[v.type], v.name
        assert w.declaredType.unit == v.unit, v.name
        assert (w.derivative and w.derivative.name) == (v.derivative and v.derivative.name), v.name
    assert [u.variable.name for u in md3.outputs] == [u.variable.name for u in md2.outputs]
    assert [u.variable.name for u in md3.derivatives] == [u.variable.name for u in md2.derivatives]
    assert md3.coSimulation.maxOutputDerivativeOrder == md2.coSimulation.maxOutputDerivativeOrder


def road_signal(model, rng, stop, h):
    t = np.arange(0.0, stop + h / 2, h)
    names = oracle.inputs(model)
    signal = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in names])
    signal["time"] = t
    for n in names:
        signal[n] = rng.uniform(-0.02, 0.02, len(t))
    return signal


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_co_simulation_is_the_fmi2_run_bit_for_bit(model):
    rng = seeded("cs3/" + model)
    p = oracle.random_parameters(model, rng)
    starts = {f"start.{c[0]}": rng.uniform(-0.02, 0.02) for c in oracle.coordinates(model)}
    signal = road_signal(model, rng, 1.0, 0.001)
    outputs = [v.name for v in fmus.description(fmus.path(model)).modelVariables if v.causality in ("output", "calculatedParameter")]
    runs = [fmpy.simulate_fmu(path, start_values={**p, **starts}, stop_time=1.0, output_interval=0.001, input=signal, output=outputs)
            for path in (fmus.path(model), fmus.path3(model))]
    assert_same_bits(runs[1], runs[0], model)


def model_exchange(model, fmi3):
    path = fmus.path3(model) if fmi3 else fmus.path(model)
    md = fmus.description(path)
    cls = FMU3Model if fmi3 else FMU2Model
    fmu = cls(guid=md.guid, unzipDirectory=fmus.unzipped(path), modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    fmu.instantiate()
    if fmi3:
        fmu.enterInitializationMode()
    else:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    if fmi3:
        fmu.updateDiscreteStates()
    else:
        fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_model_exchange_is_the_fmi2_run_bit_for_bit(model):
    starts = {f"start.{oracle.coordinates(model)[0][0]}": 0.02, "rayleigh.beta": 0.02}
    runs = [fmpy.simulate_fmu(path, fmi_type="ModelExchange", start_values=starts, stop_time=2.0, output_interval=0.01, relative_tolerance=1e-10)
            for path in (fmus.path(model), fmus.path3(model))]
    assert_same_bits(runs[1], runs[0], model)


@pytest.mark.parametrize("model", MODELS)
def test_partial_derivatives_are_the_fmi2_ones_and_adjoints_their_transpose(model):
    rng = seeded("partials3/" + model)
    fmu2, vr = model_exchange(model, False)
    fmu3, _ = model_exchange(model, True)
    n = 2 * len(oracle.coordinates(model))
    x = rng.uniform(-0.02, 0.02, n)
    u = rng.uniform(-0.02, 0.02, len(oracle.inputs(model)))
    fmu2.setContinuousStates((ctypes.c_double * n)(*x), n)
    fmu3.setContinuousStates((ctypes.c_double * n)(*x), n)
    fmu2.setReal([vr[i] for i in oracle.inputs(model)], list(u))
    fmu3.setFloat64([vr[i] for i in oracle.inputs(model)], list(u))
    unknowns = [vr[o] for o in vr if o.startswith("der(")] + [vr[u.variable.name] for u in fmus.description(fmus.path(model)).outputs]
    knowns = [vr[c[0]] for c in oracle.coordinates(model)] + [vr[c[1]] for c in oracle.coordinates(model)] + [vr[i] for i in oracle.inputs(model)]
    columns = np.array([fmu3.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
    fmi2 = np.array([fmu2.getDirectionalDerivative(unknowns, [k], [1.0]) for k in knowns]).T
    # fmpy 0.3.30 sizes the sensitivity by the unknowns, as for a directional derivative; an
    # adjoint's has one value per known (and the FMU refuses any other size).
    rows = np.array([fmu3.getAdjointDerivative([w], knowns, [1.0], nSensitivity=len(knowns)) for w in unknowns])
    assert (bits(columns) == bits(fmi2)).all()
    assert (bits(rows) == bits(columns)).all()
    for fmu in (fmu2, fmu3):
        fmu.terminate()
        fmu.freeInstance()


def slave(model, fmi3, name, intermediate=None, required=()):
    path = fmus.path3(model) if fmi3 else fmus.path(model)
    md = fmus.description(path)
    cls = FMU3Slave if fmi3 else FMU2Slave
    fmu = cls(guid=md.guid, unzipDirectory=fmus.unzipped(path), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    if fmi3:
        fmu.instantiate(intermediateUpdate=intermediate, requiredIntermediateVariables=list(required))
        fmu.enterInitializationMode(startTime=0.0)
    else:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}, [v.valueReference for v in md.modelVariables if v.causality == "output"]


@pytest.mark.parametrize("model", MODELS)
def test_intermediate_update_is_fmi2s_first_order_hold_bit_for_bit(model):
    """An importer that evaluates its input polynomial at the step's end in the intermediate
    update gives the FMI 3.0 edition what FMI 2.0's input derivatives gave the FMI 2.0 one."""
    rng = seeded("foh3/" + model)
    names = oracle.inputs(model)
    h = 0.004
    ends = {}
    calls = []

    def update(env, time, set_requested, get_allowed, finished, can_return_early, early_requested, early_time):
        calls.append((time, set_requested, get_allowed))
        fmu3.setFloat64(vrs, ends["u"])

    fmu2, vr, outputs = slave(model, False, "foh2")
    vrs = [vr[n] for n in names]
    fmu3, _, _ = slave(model, True, "foh3", intermediate=update, required=vrs)
    t = 0.0
    for k in range(250):
        u, e = list(rng.uniform(-0.02, 0.02, len(names))), list(rng.uniform(-0.02, 0.02, len(names)))
        fmu2.setReal(vrs, u)
        fmu2.setRealInputDerivatives(vrs, [1] * len(vrs), [(b - a) / h for a, b in zip(u, e)])
        fmu2.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fmu2.setReal(vrs, e)  # FMI 2.0 ends at u + slope h; the FMI 3.0 input ends at e itself
        fmu3.setFloat64(vrs, u)
        ends["u"] = e
        fmu3.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        assert bits(fmu3.getFloat64(outputs)).tolist() == bits(fmu2.getReal(outputs)).tolist(), f"step {k}"
        assert fmu3.getFloat64(vrs) == e
    assert len(calls) == 250 and all(set_requested and not get_allowed for _, set_requested, get_allowed in calls)
    assert all(abs(time - (k + 1) * h) <= 1e-12 for k, (time, _, _) in enumerate(calls))
    for fmu in (fmu2, fmu3):
        fmu.terminate()
        fmu.freeInstance()


def test_output_derivatives_and_fmu_state_through_fmpy():
    model = "BicycleCar"
    fmu2, vr, outputs = slave(model, False, "state2")
    fmu3, _, _ = slave(model, True, "state3")
    road = [vr["front.road.z"], vr["rear.road.z"]]
    for k in range(10):
        fmu2.setReal(road, [0.01, -0.01])
        fmu3.setFloat64(road, [0.01, -0.01])
        fmu2.doStep(k * 0.01, 0.01)
        fmu3.doStep(k * 0.01, 0.01)
    for order in (1, 2, 3):
        assert fmu3.getOutputDerivatives(outputs, [order] * len(outputs)) == fmu2.getRealOutputDerivatives(outputs, [order] * len(outputs))
    state = fmu3.getFMUState()
    blob = fmu3.serializeFMUState(state)
    after = []
    for k in range(10, 15):
        fmu3.doStep(k * 0.01, 0.01)
        after.append(fmu3.getFloat64(outputs))
    fmu3.freeFMUState(state)
    fresh, _, _ = slave(model, True, "fresh3")
    restored = fresh.deserializeFMUState(blob)
    fresh.setFMUState(restored)
    again = []
    for k in range(10, 15):
        fresh.doStep(k * 0.01, 0.01)
        again.append(fresh.getFloat64(outputs))
    assert again == after
    fresh.freeFMUState(restored)
    for fmu in (fmu2, fmu3, fresh):
        fmu.terminate()
        fmu.freeInstance()


def run_fmi_sim(fmi_sim, path, interface, tmp_path, model):
    out = tmp_path / f"{interface}-{pathlib.Path(path).parent.name}.csv"
    inits = [f"{name}={0.01 * (i + 1)!r}" for i, name in enumerate(n for n in oracle.inputs(model) if n.endswith(".z"))]
    done = subprocess.run([fmi_sim, "--model", path, "-o", str(out), "-q", interface, "--step", "0.001", "-f", "1.0",
                           *(arg for init in inits for arg in ("--init-values", init))],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(out) as f:
        rows = list(csv.DictReader(f))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("interface", ["co-simulation", "model-exchange"])
def test_fmi_sim_runs_the_fmi3_edition_as_the_fmi2_one(model, interface, tmp_path, fmi_sim):
    """Model Exchange (fmi-sim's Euler loop is the same for both versions): bit for bit.
    Co-Simulation: fmi-sim 0.7.0 steps an FMI 2.0 FMU by the output interval and an FMI 3.0 one
    by the difference of its communication points t0 + n·interval, step sizes that differ in
    their last bits, so the exact steps do too: agreement to 1e-12 of each output's range, as
    across importers."""
    fmi2, fmi3 = (run_fmi_sim(fmi_sim, p, interface, tmp_path, model) for p in (fmus.path(model), fmus.path3(model)))
    assert list(fmi3) == list(fmi2)
    for name in fmi2:
        if interface == "model-exchange":
            assert (bits(fmi3[name]) == bits(fmi2[name])).all(), name
        else:
            assert np.abs(fmi3[name] - fmi2[name]).max() <= 1e-12 * (np.ptp(fmi2[name]) or 1.0), name


@pytest.mark.parametrize("model", ["QuarterCar2DOF", "HalfCar"])
def test_ecos_runs_the_fmi3_edition(model):
    import test_importers

    test_importers.run_ecos(model, fmus.path3(model))
