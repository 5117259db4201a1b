"""The packaged FMUs, driven through fmpy: the shipped units (fmu/, built by `cargo run
--release`) and the example model files (examples/models/, packaged here once per change)."""

import contextlib
import fcntl
import functools
import os
import pathlib
import subprocess
import tempfile
import zipfile

import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from cli import BINARY, ROOT

FMU_DIR = pathlib.Path(os.environ.get("RIDEFMU_FMU_DIR", ROOT / "fmu"))
EXAMPLES = ROOT / "examples" / "models"
EXAMPLE_DIR = ROOT / "target" / "example-fmus"


def _package_examples():
    """Packages every example model file with the real `ridefmu package --model`, unless the
    FMUs there are newer than their files and the executable. Under a lock: pytest-xdist's
    workers each import this module, and one must not read an FMU the other is writing."""
    files = sorted(EXAMPLES.glob("*.toml"))
    fmus = [EXAMPLE_DIR / f"{f.stem}.fmu" for f in files]
    newest = max([BINARY.stat().st_mtime] + [f.stat().st_mtime for f in files])
    EXAMPLE_DIR.mkdir(parents=True, exist_ok=True)
    with open(EXAMPLE_DIR / ".lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if all(p.is_file() and p.stat().st_mtime >= newest for p in fmus):
            return
        arguments = [str(BINARY), "package", "--out", str(EXAMPLE_DIR)]
        for f in files:
            arguments += ["--model", str(f)]
        subprocess.run(arguments, check=True, capture_output=True)


_package_examples()
SHIPPED = sorted(p.stem for p in FMU_DIR.glob("*.fmu"))
_PATHS = {p.stem: p for p in FMU_DIR.glob("*.fmu")} | {p.stem: p for p in EXAMPLE_DIR.glob("*.fmu")}
# Shipped first, in packaging order of the modelDescription names, then the examples.
UNITS = sorted(_PATHS, key=lambda n: (n not in SHIPPED, n))


def register(model, fmu):
    """Makes an FMU packaged elsewhere (a test's own) known by its model name."""
    _PATHS[model] = pathlib.Path(fmu)


def path(model):
    p = _PATHS.get(model)
    assert p is not None and p.is_file(), f"{model}.fmu is missing: build the FMUs with `cargo run --release`"
    return str(p)


@functools.cache
def description(path):
    """The model description of the FMU at `path`, read once: many tests want its variables."""
    return read_model_description(str(path))


def outputs(model):
    """The names of the unit's outputs, in the model description's order."""
    return [v.name for v in description(path(model)).modelVariables if v.causality == "output"]


# Where unzipped() puts its folders: the Python suite's conftest.py points it into pytest's
# temporary folder for the session; None (a script's run) is the system's temporary folder.
UNZIP_ROOT = None


@functools.cache
def unzipped(path):
    """The FMU at `path` unzipped, once a process: fmpy's extract makes a new folder in the
    temporary folder each time it is called and leaves it there."""
    return extract(str(path), unzipdir=tempfile.mkdtemp(prefix=pathlib.Path(path).stem + "-", dir=UNZIP_ROOT))


def model_file(model):
    """The example model file a unit was packaged from, or None for a shipped unit."""
    p = EXAMPLES / f"{model}.toml"
    return p if model not in SHIPPED and p.is_file() else None


def resource(model):
    """The FMU's resources/model.toml: what it simulates."""
    with zipfile.ZipFile(path(model)) as z:
        return z.read("resources/model.toml").decode()


def path3(model):
    """The FMI 3.0 edition, packaged beside the FMI 2.0 one in its folder's fmi3/."""
    p = pathlib.Path(path(model)).parent / "fmi3" / f"{model}.fmu"
    assert p.is_file(), f"{p} is missing: build the FMUs with `cargo run --release`"
    return str(p)


# fmpy's C logging proxy keeps the last logger it was given in one process-wide pointer, which
# later instances with fmpy's default logger call through too: a logger freed after its test
# would make the next message logged anywhere jump into freed memory. So the callbacks given
# to instantiate_logged live as long as the process.
_KEPT_CALLBACKS = []


def instantiate_logged(model, messages):
    """A Co-Simulation instance through fmpy whose log messages are appended to `messages`;
    returns it and the value references by name."""
    def logger(component_environment, instance_name, status, category, message):
        messages.append(message.decode())

    md = description(path(model))
    fmu = fmpy.instantiate_fmu(unzipped(path(model)), md, fmi_type="CoSimulation", logger=logger)
    _KEPT_CALLBACKS.append(fmu.callbacks)
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


class Slave:
    """One Co-Simulation instance with named access to its variables."""

    def __init__(self, model, parameters=None, name="test"):
        md = description(path(model))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.variables = {v.name: v for v in md.modelVariables}
        self.outputs = outputs(model)
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped(path(model)),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        if parameters:
            self.set(parameters)
        self.time = 0.0

    def set(self, values):
        names = list(values)
        self.fmu.setReal([self.vr[n] for n in names], [float(values[n]) for n in names])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def initialize(self):
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


@contextlib.contextmanager
def ecos_scratch():
    """TMPDIR, for the block, a folder removed afterwards: ecos unpacks each system and FMU it
    loads into a temporary folder of its own that it leaves behind."""
    previous = os.environ.get("TMPDIR")
    with tempfile.TemporaryDirectory() as scratch:
        os.environ["TMPDIR"] = scratch
        try:
            yield
        finally:
            if previous is None:
                del os.environ["TMPDIR"]
            else:
                os.environ["TMPDIR"] = previous
