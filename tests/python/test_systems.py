"""fmu/systems/<Model>OnRoad.ssp and <Model>Skyhook.ssp, unmodified, in libcosim (libcosimpy), ecos (ecospy) and fmpy's
SSP runner: each run gives, at every communication point, the car outputs of the same Jacobi
co-simulation driven here step by step through fmpy (both FMUs stepped together, the car's
road inputs held at the road's outputs of the step's start), so every wheel is connected and
every SSV value applied. A copy with an edited SSV shows the bindings are read."""

import ctypes
import io
import pathlib
import re
import zipfile

import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave

import fmus
import oracle

# 2 s in steps whose samples stay off the road's sample grid (its slope jumps there, and which
# side a sample lands on would depend on how each importer sums time): with v h / Δs =
# 11111/8000 the first to land on it is the 8000th.
STEP, STEPS = 0.00099999, 2000
NS = 1_000_000_000


def wiring(model):
    """(road output, car road) pairs: the foremost axle's wheels on the road's front, the
    others on its rear; a right track on its right, any other on its left."""
    p = oracle.parameters(model)
    roads = oracle.file(model).roads
    front = max(oracle.evaluate(x, p) for _, _, x in roads)
    return [(f"{'front' if oracle.evaluate(x, p) == front else 'rear'}.{'right' if track == 'right' else 'left'}", name)
            for name, track, x in roads]


def system(model, kind="OnRoad"):
    path = fmus.FMU_DIR / "systems" / f"{model}{kind}.ssp"
    assert path.is_file(), f"{path} is missing: `cargo run --release` writes it"
    return path


def bindings(path):
    """The SSV values of each component, read from the archive."""
    values = {}
    with zipfile.ZipFile(path) as archive:
        for component in ["road", "car"]:
            text = archive.read(f"resources/{component}.ssv").decode()
            for name, kind, value in re.findall(r'<ssv:Parameter name="([^"]+)">\s*<ssv:(Real|Integer|String) value="([^"]*)"', text):
                values[(component, name)] = {"Real": float, "Integer": int, "String": str}[kind](value)
    return values


def slave(model, name, values):
    path = fmus.path(model)
    md = fmus.description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmus.unzipped(path), modelIdentifier=model, instanceName=name)
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    variables = {v.name: v for v in md.modelVariables}
    for (component, key), value in values.items():
        if component == name:
            v = variables[key]
            {"Integer": fmu.setInteger, "String": fmu.setString}.get(v.type, fmu.setReal)([v.valueReference], [value])
    return fmu, {k: v.valueReference for k, v in variables.items()}


def reference(model, values, first_inputs_zero, read_after_transfer):
    """Car outputs at 0, h, ..., of the Jacobi co-simulation, read before the road's new
    outputs reach the car's inputs or (`read_after_transfer`) after: the outputs that feed
    through the road inputs differ."""
    road, rv = slave("Road", "road", values)
    car, cv = slave(model, "car", values)
    for fmu in (road, car):
        fmu.enterInitializationMode()
    for fmu in (road, car):
        fmu.exitInitializationMode()
    outputs = fmus.outputs(model)
    road_out = [rv[f"{w}.{s}"] for w, _ in wiring(model) for s in "zv"]
    car_in = [cv[f"{r}.{s}"] for _, r in wiring(model) for s in "zv"]
    u = [0.0] * len(car_in) if first_inputs_zero else road.getReal(road_out)
    car.setReal(car_in, u)
    rows = [car.getReal([cv[o] for o in outputs])]
    for k in range(STEPS):
        car.setReal(car_in, u)
        for fmu in (road, car):
            fmu.doStep(currentCommunicationPoint=k * STEP, communicationStepSize=STEP)
        u = road.getReal(road_out)
        if read_after_transfer:
            car.setReal(car_in, u)
        rows.append(car.getReal([cv[o] for o in outputs]))
    for fmu in (road, car):
        fmu.terminate()
        fmu.freeInstance()
    return outputs, np.array(rows)


def libcosim(path, outputs, component="car"):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy._internal import libcosimc

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(ssp_path=str(path), step_size=round(STEP * NS))
    car = next(s.index for s in execution.slave_infos() if s.name.decode() == component)
    vr = {v.name.decode(): v.reference for v in execution.slave_variables(car)}
    observer = CosimObserver.create_time_series()
    execution.add_observer(observer)
    for name in outputs:
        observer.start_time_series(car, vr[name], CosimVariableType.REAL)
    assert execution.simulate_until(target_time=round(STEPS * STEP * NS))
    # As in test_importers: libcosimpy's sample reader drops the last sample; the C one does not.
    get = libcosimc().cosim_observer_slave_get_real_samples
    get.restype = ctypes.c_int64
    columns = []
    for name in outputs:
        n = STEPS + 10
        values, steps, times = (ctypes.c_double * n)(), (ctypes.c_int64 * n)(), (ctypes.c_int64 * n)()
        count = get(observer.ptr(), car, vr[name], ctypes.c_int64(0), n, values, steps, times)
        columns.append(values[:count])
    return np.array(columns).T


def ecos(path, outputs, component="car"):
    with fmus.ecos_scratch():
        from ecospy import EcosLib, EcosSimulation, SimulationListener

        EcosLib.set_log_level("warn")
        simulation = EcosSimulation(ssp_path=str(path), step_size=STEP)
        rows = []

        def record():
            rows.append([simulation.get_real(f"{component}::{n}") for n in outputs])

        class Recorder(SimulationListener):
            def post(self, info):
                record()

        simulation.add_listener("recorder", Recorder())
        # ecos applies parameter sets by name: the one both components' SSV files hold.
        simulation.init(0.0, "default")
        record()  # as in test_importers: the listener is not called after init
        simulation.step(STEPS)
        simulation.terminate()
        simulation.free()
        return np.array(rows)


def fmpy_ssp(path, outputs, element="car"):
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import find_components, read_ssd

    # fmpy reads the components' parameter bindings but applies only the parameter set it is
    # given, with names prefixed by the component: pass it the archive's own.
    class Parameters:
        parameters = []

    for component in find_components(read_ssd(str(path)).system):
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    p.name = f"{component.name}.{p.name}"
                    Parameters.parameters.append(p)
    result = simulate_ssp(str(path), stop_time=STEPS * STEP - STEP / 2, step_size=STEP, parameter_set=Parameters)
    # Its rows hold the values after the step from their time, and there is none for t = 0.
    return np.array([result[f"{element}.{n}"] for n in outputs]).T


IMPORTERS = {
    # name: runner, whether the car's first inputs are 0 (fmpy starts its connectors at 0.0
    # instead of the road's initial outputs), whether outputs are read after the transfer of
    # the road's outputs (ecos), rows to skip in the reference.
    "libcosim": (libcosim, False, False, 0),
    "ecos": (ecos, False, True, 0),
    "fmpy": (fmpy_ssp, True, False, 1),
}


def assert_matches(rows, expected, outputs, what):
    """Equal but for the importers' time arithmetic: a step size off by a few ulp of the time
    moves the road by at most v N 4ε t_end ≈ 1e-11 m over the run, 1e-9 of the road's range."""
    assert rows.shape == expected.shape, (what, rows.shape, expected.shape)
    for k, name in enumerate(outputs):
        scale = np.ptp(expected[:, k]) or 1.0
        assert np.abs(rows[:, k] - expected[:, k]).max() <= 1e-9 * scale, f"{what}: {name}"


@pytest.mark.parametrize("importer", IMPORTERS)
@pytest.mark.parametrize("model", oracle.SHIPPED)
def test_system_runs_unmodified(model, importer):
    path = system(model)
    run, zero_first, after, skip = IMPORTERS[importer]
    outputs, expected = reference(model, bindings(path), zero_first, after)
    rows = run(path, outputs)
    assert np.ptp(expected[:, outputs.index("body.a")]) > 0.1
    assert_matches(rows, expected[skip:], outputs, f"{model} in {importer}")


@pytest.mark.parametrize("importer", IMPORTERS)
def test_edited_parameter_values_are_applied(importer, tmp_path):
    model, path = "BicycleCar", system("BicycleCar")
    edited = tmp_path / "BicycleCarOnEditedRoad.ssp"
    with zipfile.ZipFile(path) as source, zipfile.ZipFile(edited, "w") as target:
        for item in source.infolist():
            data = source.read(item)
            if item.filename == "resources/car.ssv":
                data = data.replace(b'name="body.mass">\n      <ssv:Real value="542.5"', b'name="body.mass">\n      <ssv:Real value="700.0"')
            if item.filename == "resources/road.ssv":
                data = data.replace(b'name="seed">\n      <ssv:Integer value="1"', b'name="seed">\n      <ssv:Integer value="5"')
            target.writestr(item, data)
    values = bindings(edited)
    assert values[("car", "body.mass")] == 700.0 and values[("road", "seed")] == 5
    run, zero_first, after, skip = IMPORTERS[importer]
    outputs, expected = reference(model, values, zero_first, after)
    _, defaults = reference(model, bindings(path), zero_first, after)
    assert np.abs(expected - defaults).max() > 0.01
    assert_matches(run(edited, outputs), expected[skip:], outputs, f"edited {model} in {importer}")


@pytest.mark.parametrize("importer", IMPORTERS)
@pytest.mark.parametrize("model", ["QuarterCar2DOF", "FullCar"])
def test_closed_loop_system_runs_unmodified(model, importer):
    """<Model>Skyhook.ssp: every corner's controller runs the ideal skyhook it is bound to on
    the body point above its corner (its force is -c_sky times that point's velocity at one
    fixed lag of the importer's own, 0 to 2 steps), and its force reaches the car (the run
    leaves the open-loop one)."""
    run = IMPORTERS[importer][0]
    path = system(model, "Skyhook")
    values = bindings_of(path)
    corners = [s.removesuffix("suspension") for s in oracle.file(model).actuated()]
    names = [f"{c}body.v" for c in corners] + ["body.a"]
    car = run(path, names)
    open_loop = run(system(model), names)
    assert np.abs(car[:, -1] - open_loop[:, -1]).max() > 0.05 * np.ptp(open_loop[:, -1])
    for k, corner in enumerate(corners):
        controller = "controller" if not corner else "controller_" + corner.rstrip(".").replace(".", "_")
        assert values[(controller, "law")] == 1
        force = run(path, ["force"], controller)[:, 0]
        law = -values[(controller, "skyhook.damping")] * car[:, k]
        lags = [lag for lag in range(3) if np.abs(force[lag + 5:] - law[5:len(law) - lag]).max() <= 1e-9 * np.abs(law).max()]
        assert lags, f"{model} {corner} in {importer}: the force is not the skyhook's at any lag"


def bindings_of(path):
    """The SSV values of every component, read from the archive."""
    values = {}
    with zipfile.ZipFile(path) as archive:
        for entry in archive.namelist():
            if entry.endswith(".ssv"):
                component = entry.removeprefix("resources/").removesuffix(".ssv")
                text = archive.read(entry).decode()
                for name, kind, value in re.findall(r'<ssv:Parameter name="([^"]+)">\s*<ssv:(Real|Integer|String) value="([^"]*)"', text):
                    values[(component, name)] = {"Real": float, "Integer": int, "String": str}[kind](value)
    return values
