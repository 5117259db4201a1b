"""fmpy itself, in a Windows CPython under wine (tools/wine-python.sh), on the win64 binaries:
the same Co-Simulation runs as fmpy on Linux with the linux64 binaries, and the same outputs
bit for bit."""

import json
import os
import pathlib
import subprocess

import cli
import fmpy_run
import fmus
from oracle import MODELS

WINE_PYTHON = pathlib.Path(os.environ.get("RIDEFMU_WINE_PYTHON", cli.ROOT / "target" / "wine-python")) / "python.exe"
WINEPREFIX = os.environ.get("WINEPREFIX", str(cli.ROOT / "target" / "wine"))


def windows_path(path):
    """`Z:` is the Unix root in a wine prefix."""
    return "Z:" + str(path).replace("/", "\\")


def test_fmpy_under_wine_on_win64_matches_fmpy_on_linux64_bit_for_bit():
    assert WINE_PYTHON.is_file(), f"{WINE_PYTHON} is missing: run tools/wine-python.sh"
    paths = [fmus.path(m) for m in MODELS]
    env = {**os.environ, "WINEPREFIX": WINEPREFIX, "WINEDEBUG": "-all", "WINEDLLOVERRIDES": "mscoree=;mshtml="}
    command = ["wine", str(WINE_PYTHON), windows_path(fmpy_run.__file__), *map(windows_path, paths)]
    # A hang guard only: the runs take seconds.
    done = subprocess.run(command, env=env, capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    windows = json.loads(done.stdout)
    assert sorted(windows) == sorted(MODELS)
    for model, path in zip(MODELS, paths):
        name, linux = fmpy_run.run(path)
        assert name == model
        assert (linux["platform"], windows[model]["platform"]) == ("linux64", "win64")
        assert linux["columns"].keys() == windows[model]["columns"].keys()
        for column, values in linux["columns"].items():
            other = windows[model]["columns"][column]
            assert len(values) == len(other) == 1001, (model, column)
            first = next((i for i, (a, b) in enumerate(zip(values, other)) if a != b), None)
            assert first is None, f"{model} {column}[{first}]: linux64 {values[first]}, win64 {other[first]}"
        # Free vibration: the body moves, so equal columns are not equal constants.
        assert len(set(linux["columns"]["body.z"])) > 500, model
