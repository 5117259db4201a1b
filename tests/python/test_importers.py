"""The same FMUs, inputs and outputs in other importers: libcosim (libcosimpy), ecos (ecospy),
fmi-sim from the command line, and fmu-manipulation-toolbox's checker. Each run holds the road
inputs from initialization on and steps by 1 ms for 1 s, as the fmpy run it is compared with;
where the step sequence is the same the results agree to 1e-12 of each output's range."""

import csv
import ctypes
import functools
import subprocess

import fmpy
import numpy as np
import pytest

import fmus
import oracle

STEP, STOP = 0.001, 1.0
STEPS = round(STOP / STEP)


def road(model):
    """A different constant elevation under each wheel."""
    return {n: 0.01 * (i + 1) for i, n in enumerate(oracle.inputs(model)) if n.endswith(".z")}


# Once a model: every importer's run of it, in FMI 2.0 and 3.0, is compared with this one.
@functools.cache
def reference(model):
    outputs = fmus.outputs(model)
    result = fmpy.simulate_fmu(fmus.path(model), stop_time=STOP, output_interval=STEP, start_values=road(model), output=outputs)
    return outputs, result


def assert_agrees(model, time, series):
    outputs, ref = reference(model)
    np.testing.assert_allclose(time, ref["time"], rtol=0, atol=1e-12)
    for name in outputs:
        values = np.asarray(series[name])
        assert len(values) == len(ref), name
        scale = np.ptp(ref[name]) or 1.0
        assert np.abs(values - ref[name]).max() <= 1e-12 * scale, name


@pytest.mark.parametrize("model", oracle.MODELS)
def test_libcosim(model):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    from libcosimpy._internal import libcosimc

    ns = 1_000_000_000  # libcosim counts time in nanoseconds
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=round(STEP * ns))
    slave = execution.add_local_slave(CosimLocalSlave(fmu_path=fmus.path(model), instance_name="car"))
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(slave)}
    # The inputs are connected as initial values: set in initialization mode, held all run.
    for name, value in road(model).items():
        execution.real_initial_value(slave, vr[name], value)
    observer = CosimObserver.create_time_series()
    execution.add_observer(observer)
    outputs, _ = reference(model)
    for name in outputs:
        observer.start_time_series(slave, vr[name], CosimVariableType.REAL)
    assert execution.simulate_until(target_time=round(STOP * ns))

    def samples(vref, n=STEPS + 10):
        # libcosimpy 0.0.6's time_series_real_samples trims as many samples as carry step
        # number 0, and the genuine t = 0 sample does: it drops the last one. The C function
        # returns the true count.
        get = libcosimc().cosim_observer_slave_get_real_samples
        get.restype = ctypes.c_int64
        values, steps, times = (ctypes.c_double * n)(), (ctypes.c_int64 * n)(), (ctypes.c_int64 * n)()
        count = get(observer.ptr(), slave, vref, ctypes.c_int64(0), n, values, steps, times)
        return np.array(times[:count]) / ns, np.array(values[:count])

    series = {name: samples(vr[name])[1] for name in outputs}
    assert_agrees(model, samples(vr[outputs[0]])[0], series)


@pytest.mark.parametrize("model", oracle.MODELS)
def test_ecos(model):
    run_ecos(model, fmus.path(model))


def run_ecos(model, path):
    """Runs the FMU at `path` (of `model`) in ecos and checks it against fmpy's FMI 2.0 run."""
    with fmus.ecos_scratch():
        from ecospy import EcosLib, EcosSimulation, EcosSimulationStructure, SimulationListener

        EcosLib.set_log_level("warn")
        structure = EcosSimulationStructure()
        structure.add_model("car", path)
        simulation = EcosSimulation(structure=structure, step_size=STEP)
        outputs, _ = reference(model)
        rows = []

        def record():
            rows.append([simulation.get_time()] + [simulation.get_real(f"car::{n}") for n in outputs])

        class Recorder(SimulationListener):
            def post(self, info):
                record()

        simulation.add_listener("recorder", Recorder())
        for name, value in road(model).items():
            simulation.set_real(f"car::{name}", value)  # applied in initialization mode
        simulation.init(0.0)
        record()  # the listener is not called after init
        # ecospy 0.7.2's step_until(T) and step_for(T) stop one step short of T: count steps.
        simulation.step(STEPS)
        simulation.terminate()
        simulation.free()
        structure.free()
    rows = np.array(rows)
    # ecos accumulates time by addition; the grid is k * STEP.
    time = np.round(rows[:, 0] / STEP) * STEP
    assert np.abs(time - rows[:, 0]).max() < 1e-12
    assert_agrees(model, time, {n: rows[:, i + 1] for i, n in enumerate(outputs)})


@pytest.mark.parametrize("model", oracle.MODELS)
def test_fmi_sim(model, tmp_path, fmi_sim):
    out = tmp_path / "out.csv"
    inits = [f"{name}={value!r}" for name, value in road(model).items()]
    done = subprocess.run([fmi_sim, "--model", fmus.path(model), "-o", str(out), "-q",
                           "co-simulation", "--step", str(STEP), "-f", str(STOP), "-n", "0",
                           *(arg for init in inits for arg in ("--init-values", init))],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(out) as f:
        rows = list(csv.DictReader(f))
    time = np.array([float(r["time"]) for r in rows])
    assert_agrees(model, time, {name: [float(r[name]) for r in rows] for name in rows[0] if name != "time"})


@pytest.mark.parametrize("model", oracle.MODELS + oracle.OTHER_UNITS)
def test_fmu_manipulation_toolbox_finds_no_error(model, assert_fmutool_finds_nothing):
    assert_fmutool_finds_nothing(fmus.path(model), "2")
