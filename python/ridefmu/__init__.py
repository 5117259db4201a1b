"""ridefmu: road-vehicle ride models as exact FMI 2.0 and 3.0 FMUs, and their analyses.

Every analysis runs the same Rust code as the ``ridefmu`` command, in this process, and returns
its numbers bit for bit as numpy arrays, pandas frames and dicts:

>>> import ridefmu
>>> car = ridefmu.Model("QuarterCar2DOF").with_parameters({"suspension.damping": 1500})
>>> car.modes()["frequency"]            # doctest: +SKIP
array([ 1.0..., 10.3...])
>>> car.ride(road_class="C", speed=80 / 3.6)["metrics"]["body.a"]   # doctest: +SKIP

A mistake in a model file raises :class:`ModelError` with its ``file``, ``line`` and ``column``;
a refused argument raises :class:`ValueError`. Plots are in :mod:`ridefmu.plots` (matplotlib).
"""

from __future__ import annotations

import json
import os
import pathlib
import shutil
import tempfile
import weakref
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import pandas as pd

from . import _native
from ._native import ModelError

__all__ = ["Model", "ModelError", "models", "fmu_path", "system_path", "sweep", "FMU_FOLDER"]
__version__ = "0.1.0"

#: The shipped FMUs (FMI 2.0; FMI 3.0 in ``fmi3/``, SSP systems in ``systems/``) that come with
#: the package. Their binaries are also the runtime library :meth:`Model.package` writes into
#: new FMUs, so packaging needs no compiler.
FMU_FOLDER = pathlib.Path(__file__).resolve().parent / "fmu"
_native.set_fmu_folder(str(FMU_FOLDER))

PathLike = Union[str, "os.PathLike[str]"]


def _shipped_folder() -> pathlib.Path:
    if not (FMU_FOLDER / "fmi3").is_dir():
        raise RuntimeError(
            f"this ridefmu has no shipped FMUs in {FMU_FOLDER}: it was built before them; "
            "run `cargo run --release` in the checkout, then `pip install .` again"
        )
    return FMU_FOLDER


def _run(argv: Sequence[str]) -> List[Any]:
    """The JSON values of one command line, decoded."""
    return [json.loads(text) for text in _native.run([str(a) for a in argv])]


def _one(argv: Sequence[str]) -> Dict[str, Any]:
    values = _run(argv)
    if len(values) != 1:
        raise RuntimeError(f"ridefmu {argv[0]} gave {len(values)} results, not one")
    return values[0]


def _number(x: float) -> str:
    """A number as the command line reads it back to the same bits."""
    return repr(float(x))


def _plain(value: Any) -> Any:
    """numpy scalars and arrays in a model-file structure as the Python numbers and lists JSON
    knows."""
    if isinstance(value, (np.generic, np.ndarray)):
        return value.tolist()
    raise TypeError(f"{value!r} ({type(value).__name__}) has no place in a model file")


def _options(options: Mapping[str, Any]) -> List[str]:
    """Keyword arguments as the command's options: ``road_class="C"`` is ``--road-class C``, a
    true flag is the bare option, a sequence is comma-separated, None and False are left out."""
    argv: List[str] = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        option = "--" + key.replace("_", "-")
        # `--option=value`: a value that starts with a minus sign is then not taken for an option.
        if value is True:
            argv.append(option)
        elif isinstance(value, (list, tuple)):
            argv.append(f"{option}=" + ",".join(_number(v) if isinstance(v, float) else str(v) for v in value))
        elif isinstance(value, float):
            argv.append(f"{option}={_number(value)}")
        else:
            argv.append(f"{option}={value}")
    return argv


def _read_csv(path: pathlib.Path, **options: Any) -> pd.DataFrame:
    """A CSV the command line wrote, every number to the bit it printed: pandas 3 parses
    round-trip by default; earlier pandas only when asked."""
    if int(pd.__version__.split(".")[0]) < 3:
        options["float_precision"] = "round_trip"
    return pd.read_csv(path, **options)


def models() -> List[str]:
    """The names of the shipped car models."""
    return list(_native.models())


def fmu_path(name: str, fmi: str = "2.0") -> pathlib.Path:
    """The path of a shipped unit's packaged FMU (a car, ``Road`` or ``SuspensionController``) in
    the installed package; ``fmi`` is ``"2.0"`` or ``"3.0"``."""
    folder = _shipped_folder() / {"2.0": "", "3.0": "fmi3"}[_edition(fmi)]
    path = folder / f"{name}.fmu"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in folder.glob("*.fmu")))
        raise ValueError(f"no shipped FMU {name!r} (shipped: {known})")
    return path


def system_path(name: str) -> pathlib.Path:
    """The path of a shipped SSP system (``QuarterCar2DOFOnRoad``, ``FullCarSkyhook``, …)."""
    folder = _shipped_folder() / "systems"
    path = folder / f"{name}.ssp"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in folder.glob("*.ssp")))
        raise ValueError(f"no shipped system {name!r} (shipped: {known})")
    return path


def _edition(fmi: str) -> str:
    if fmi not in ("2.0", "3.0"):
        raise ValueError(f"fmi={fmi!r}: FMI versions are '2.0' and '3.0'")
    return fmi


class Model:
    """A ride model: a shipped one by name, a model file, or the model-file structure as Python
    data, with parameter values. Its methods run the command line's analyses of it."""

    def __init__(self, name: str, *, _source: Optional[List[str]] = None, _sets: Optional[Dict[str, float]] = None,
                 _keep: Any = None) -> None:
        self._source = _source if _source is not None else [name]
        self._sets: Dict[str, float] = dict(_sets or {})
        # A folder that must live as long as the model (a dict's model file).
        self._keep = _keep
        self._description = _one(["describe", *self._source, *self._set_options(), "--json"])

    @classmethod
    def from_file(cls, path: PathLike) -> "Model":
        """The model of a model file (TOML, see the project's README)."""
        path = pathlib.Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such model file")
        return cls(str(path), _source=["--model", str(path.resolve())])

    @classmethod
    def from_dict(cls, structure: Mapping[str, Any]) -> "Model":
        """The model of the model-file structure as Python data (the tables of a model file as
        dicts and lists): written as a model file and read as one, with the same checks."""
        text = _native.toml_from_json(json.dumps(structure, default=_plain))
        name = str(structure.get("name", "model")) if isinstance(structure, Mapping) else "model"
        folder = tempfile.TemporaryDirectory(prefix="ridefmu-model-")
        path = pathlib.Path(folder.name) / f"{name}.toml"
        path.write_text(text)
        return cls(name, _source=["--model", str(path)], _keep=folder)

    def _set_options(self) -> List[str]:
        argv: List[str] = []
        for key, value in self._sets.items():
            argv += ["--set", f"{key}={_number(value)}"]
        return argv

    def _argv(self, command: str, *rest: str) -> List[str]:
        return [command, *self._source, *self._set_options(), *rest]

    @property
    def name(self) -> str:
        return self._description["model"]

    @property
    def linear(self) -> bool:
        """Whether every characteristic is linear (else the analyses but ``simulate`` use the
        linearization about the static equilibrium and say so with ``"linearized": True``)."""
        return bool(self._description["linear"])

    @property
    def parameters(self) -> Dict[str, float]:
        """Every parameter's value in this model (the defaults, but for those set)."""
        return {p["name"]: p["value"] for p in self._description["parameters"]}

    @property
    def units(self) -> Dict[str, str]:
        """The unit of every parameter, state, input and output, by name."""
        d = self._description
        return {x["name"]: x["unit"] for part in ("parameters", "states", "inputs", "outputs") for x in d[part]}

    @property
    def states(self) -> List[str]:
        return [s["name"] for s in self._description["states"]]

    @property
    def inputs(self) -> List[str]:
        return [s["name"] for s in self._description["inputs"]]

    @property
    def outputs(self) -> List[str]:
        return [s["name"] for s in self._description["outputs"]]

    def with_parameters(self, values: Mapping[str, float]) -> "Model":
        """A new model with these parameter values (checked now); this one is unchanged."""
        sets = {**self._sets, **{k: float(v) for k, v in values.items()}}
        return Model(self.name, _source=self._source, _sets=sets, _keep=self._keep)

    def __repr__(self) -> str:
        kind = "linear" if self.linear else "nonlinear"
        sets = f", {len(self._sets)} parameters set" if self._sets else ""
        return (f"<ridefmu.Model {self.name}: {kind}, {len(self.states)} states, {len(self.inputs)} inputs, "
                f"{len(self.outputs)} outputs{sets}>")

    def state_space(self) -> Dict[str, Any]:
        """``ẋ = A x + B u``, ``y = C x + D u``: the matrices as numpy arrays (a nonlinear model's
        linearization), and the names of the states, inputs and outputs."""
        ss = self._description["state_space"]
        n, m, p = len(self.states), len(self.inputs), len(self.outputs)
        shapes = {"A": (n, n), "B": (n, m), "C": (p, n), "D": (p, m)}
        out: Dict[str, Any] = {k: np.array(ss[k], dtype=float).reshape(shapes[k]) for k in shapes}
        out.update(states=self.states, inputs=self.inputs, outputs=self.outputs)
        return out

    def modes(self) -> Dict[str, Any]:
        """Undamped natural frequencies (``omega`` rad/s, ``frequency`` Hz), modal damping
        ratios ``zeta``, mass-normalized mode shapes (a column per mode) and the coordinates."""
        d = _one(self._argv("modes", "--json"))
        omega = np.array(d["omega"], dtype=float)
        return {
            "omega": omega,
            "frequency": omega / (2 * np.pi),
            "zeta": np.array(d["zeta"], dtype=float),
            "modal_damping": np.array(d["modal_damping"], dtype=float),
            "shapes": np.array(d["shapes"], dtype=float).T.reshape(len(d["coordinates"]), len(omega)),
            "coordinates": d["coordinates"],
            "linearized": d["linearized"],
        }

    def frequency_response(self, frequencies: Iterable[float], inputs: Optional[Sequence[str]] = None,
                           outputs: Optional[Sequence[str]] = None) -> np.ndarray:
        """``G(iω)`` at each frequency in Hz: a complex array ``[frequency, output, input]``.
        ``inputs`` are FMU inputs or a road's name for its profile (``v = iω z``; default every
        road's), ``outputs`` the model's (default all). :meth:`frequency_response_frame` gives
        the same values with their names."""
        d = self._frf(frequencies, inputs, outputs)
        return np.array(d["real"], dtype=float) + 1j * np.array(d["imag"], dtype=float)

    def frequency_response_frame(self, frequencies: Iterable[float], inputs: Optional[Sequence[str]] = None,
                                 outputs: Optional[Sequence[str]] = None) -> pd.DataFrame:
        """:meth:`frequency_response` as a frame: a row per frequency (Hz), a complex column per
        ``output/input`` pair."""
        d = self._frf(frequencies, inputs, outputs)
        g = np.array(d["real"], dtype=float) + 1j * np.array(d["imag"], dtype=float)
        columns = {f"{o}/{i}": g[:, k, j] for k, o in enumerate(d["outputs"]) for j, i in enumerate(d["inputs"])}
        frame = pd.DataFrame(columns, index=pd.Index(d["frequencies_hz"], name="frequency_hz"))
        frame.attrs["linearized"] = d["linearized"]
        return frame

    def _frf(self, frequencies: Iterable[float], inputs: Optional[Sequence[str]], outputs: Optional[Sequence[str]]) -> Dict[str, Any]:
        f = np.atleast_1d(np.asarray(frequencies, dtype=float))
        if f.ndim != 1 or f.size == 0:
            raise ValueError("frequencies: give a one-dimensional sequence of frequencies in Hz")
        options = {"frequencies": [float(x) for x in f], "inputs": list(inputs) if inputs else None,
                   "outputs": list(outputs) if outputs else None}
        return _one(self._argv("frf", *_options(options), "--json"))

    def random(self, s0: float = 1.0) -> Dict[str, Any]:
        """Mean squares under white-noise wheel forces of level ``s0`` (``ridefmu random``)."""
        return _one(self._argv("random", *_options({"s0": float(s0)}), "--json"))

    def ride(self, road_class: str = "C", speed: Union[float, str] = 13.89, white: bool = False, **options: Any) -> Dict[str, Any]:
        """Ride comfort and road holding on an ISO 8608 road (``ridefmu ride``): ``speed`` in
        m/s (or a string such as ``"80km/h"``); other options as the command's, e.g.
        ``seat=(0.4, 0.35)``, ``controller="skyhook"``, ``equivalent=True``."""
        opts = {"road_class": road_class, "speed": speed, "white": white, **options}
        return _one(self._argv("ride", *_options(opts), "--json"))

    def optimize(self, vary: Mapping[str, Tuple[float, float]], minimize: str = "comfort",
                 subject_to: Optional[Mapping[str, float]] = None, road_class: str = "C", speed: Union[float, str] = 13.89,
                 **options: Any) -> Dict[str, Any]:
        """The design that minimizes ``minimize`` with each criterion of ``subject_to`` at most
        its limit (``ridefmu optimize``): ``vary`` maps parameter names (a ``*`` ties every
        parameter it matches) to ``(low, high)``; criteria are comfort, holding, travel or a
        sweep's metric column. The command's JSON: the design, its criteria and metrics, whether
        every limit holds."""
        opts = {"road_class": road_class, "speed": speed, "minimize": minimize, **options}
        argv = self._argv("optimize", *_options(opts), "--json")
        for name, (low, high) in vary.items():
            argv += ["--vary", f"{name}={_number(low)}..{_number(high)}"]
        for name, limit in (subject_to or {}).items():
            argv += ["--subject-to", f"{name}<={_number(limit)}"]
        return _one(argv)

    def harmonic(self, wavelength: float, speed: Union[float, str], duration: float = 10.0, step: float = 0.001,
                 **options: Any) -> pd.DataFrame:
        """The response to a sinusoidal road from rest, run through the packaged FMU
        (``ridefmu harmonic``): a frame over time of the inputs and outputs; ``.attrs`` holds
        each output's analytic steady state and the run's settings."""
        opts = {"wavelength": float(wavelength), "speed": speed, "duration": float(duration), "step": float(step), **options}
        if len(self._source) == 1:
            opts.setdefault("fmu", str(fmu_path(self.name)))
        d = _one(self._argv("harmonic", *_options(opts), "--json"))
        columns = {**{k: v for k, v in d["inputs"].items()}, **{k: v["series"] for k, v in d["outputs"].items()}}
        frame = pd.DataFrame(columns, index=pd.Index(d["time"], name="time"))
        frame.attrs["steady_state"] = {k: {"amplitude": v["amplitude"], "phase": v["phase"], "tail_amplitude": v["tail_amplitude"]}
                                       for k, v in d["outputs"].items()}
        frame.attrs["run"] = {k: v for k, v in d.items() if k not in ("time", "inputs", "outputs")}
        return frame

    def simulate(self, road: str = "iso8608:C", speed: Union[float, str] = 13.89, duration: float = 60.0,
                 step: Optional[float] = None, seed: Optional[int] = None, outputs: Optional[Sequence[str]] = None,
                 **options: Any) -> pd.DataFrame:
        """Drives the car over a road, co-simulating the packaged Road and car FMUs
        (``ridefmu simulate``): a frame over time of every road and car output (or those named
        in ``outputs``); ``.attrs["summary"]`` is the ride summary, ``.attrs["run"]`` the rest
        of the command's JSON. ``road`` as the command's (``iso8608:C``, ``bump``, a file, …)."""
        opts = {"road": road, "speed": speed, "duration": float(duration), "step": step, "fmu_dir": str(_shipped_folder()), **options}
        seed_option = [] if seed is None else ["--set", f"seed={int(seed)}"]
        with tempfile.TemporaryDirectory(prefix="ridefmu-simulate-") as folder:
            csv = pathlib.Path(folder) / "run.csv"
            d = _one(self._argv("simulate", *_options({**opts, "out": str(csv)}), *seed_option, "--json"))
            frame = _read_csv(csv, index_col="time")
        if outputs is not None:
            missing = [o for o in outputs if o not in frame.columns]
            if missing:
                raise ValueError(f"outputs: {missing} are not among the run's columns {list(frame.columns)}")
            frame = frame[list(outputs)]
        frame.attrs["summary"] = d["summary"]
        frame.attrs["run"] = {k: v for k, v in d.items() if k != "summary"}
        return frame

    def package(self, out_dir: PathLike, fmi: Sequence[str] = ("2.0", "3.0")) -> List[pathlib.Path]:
        """Packages the model as FMUs into ``out_dir`` (each FMI version asked for; its
        parameters' defaults are the model file's, not those set here) and returns their paths.
        The binaries come from the shipped FMUs: no compiler is needed."""
        if isinstance(fmi, str):
            fmi = (fmi,)
        editions = {_edition(v) for v in fmi}
        if self._sets:
            raise ValueError("package: an FMU carries its model file's defaults; give a model without with_parameters "
                             "(its parameters stay settable in the FMU)")
        out = pathlib.Path(out_dir)
        with tempfile.TemporaryDirectory(prefix="ridefmu-package-") as folder:
            source = self._source if len(self._source) == 2 else [self.name]
            _run(["package", *source, "--out", folder, "--quiet"])
            written = []
            for version, sub in (("2.0", ""), ("3.0", "fmi3")):
                if version in editions:
                    target = out / sub
                    target.mkdir(parents=True, exist_ok=True)
                    path = target / f"{self.name}.fmu"
                    shutil.move(str(pathlib.Path(folder) / sub / f"{self.name}.fmu"), str(path))
                    written.append(path)
        return written


def sweep(model: Model, vary: Optional[Mapping[str, Tuple[float, float]]] = None, grid: Optional[int] = None,
          road_class: str = "C", speed: Union[float, str] = 13.89, **options: Any) -> pd.DataFrame:
    """The ride metrics of many designs of ``model`` (``ridefmu sweep``): ``vary`` maps parameter
    names to ``(low, high)`` (a ``*`` ties every parameter it matches, ``"speed"`` varies the
    speed in m/s); ``grid``, or ``random=N`` or ``lhs=N``, samples them; ``road_class="B,C"``
    runs every design on each class, ``objectives="comfort,holding"`` chooses what the Pareto
    front weighs. A frame with the columns and values of the command's ``--out`` CSV, a row per
    design."""
    varied = [f"{name}={_number(lo)}..{_number(hi)}" for name, (lo, hi) in (vary or {}).items()]
    opts = {"grid": grid, "road_class": road_class, "speed": speed, **options}
    with tempfile.TemporaryDirectory(prefix="ridefmu-sweep-") as folder:
        csv = pathlib.Path(folder) / "sweep.csv"
        argv = model._argv("sweep", *_options({**opts, "out": str(csv), "quiet": True}))
        for v in varied:
            argv += ["--vary", v]
        _run(argv)
        return _read_csv(csv, keep_default_na=False, na_values=[""])
