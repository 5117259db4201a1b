"""Session fixtures of the Python suite: where the packaged FMUs and the other importers'
executables are, and one temporary folder for every FMU the tests unzip. (The models the tests
are parametrized over are module constants of oracle.py: parametrization needs them while the
tests are collected, before any fixture exists.)"""

import os
import pathlib
import subprocess

import pytest

import cli
import fmus


@pytest.fixture(scope="session", autouse=True)
def unzipped_fmus(tmp_path_factory):
    """fmus.unzipped's folders, in pytest's temporary folder for the session, which pytest
    removes with its old sessions, instead of one per FMU left in /tmp."""
    fmus.UNZIP_ROOT = tmp_path_factory.mktemp("unzipped")
    yield fmus.UNZIP_ROOT
    fmus.UNZIP_ROOT = None


@pytest.fixture(scope="session")
def fmu_dir():
    """The packaged FMUs (RIDEFMU_FMU_DIR): FMI 2.0 here, FMI 3.0 in fmi3/, SSP systems in systems/."""
    return fmus.FMU_DIR


@pytest.fixture(scope="session")
def venv():
    """The Python environment with the importers: the active one, else the project's .venv."""
    return pathlib.Path(os.environ.get("VIRTUAL_ENV", cli.ROOT / ".venv"))


@pytest.fixture(scope="session")
def fmi_sim():
    """fmi-sim, an independent Rust FMI importer, as tools/test.sh installs it."""
    path = pathlib.Path(os.environ.get("RIDEFMU_FMI_SIM", cli.ROOT / "target" / "tools" / "bin" / "fmi-sim"))
    assert path.is_file(), f"{path} is missing: tools/test.sh installs fmi-sim"
    return str(path)


@pytest.fixture(scope="session")
def assert_fmutool_finds_nothing(venv):
    """fmu-manipulation-toolbox's checker on the FMU at a path: the XSD and the semantic rules
    of FMI `version`."""
    fmutool = venv / "bin" / "fmutool"

    def check(path, version):
        done = subprocess.run([str(fmutool), "-input", path, "-check"], capture_output=True, text=True)
        text = done.stdout + done.stderr
        assert done.returncode == 0, text
        assert f"This FMU seems to be compliant with FMI-{version}.0" in text
        assert f"No semantic error against the FMI-{version} standard" in text
        assert "ERROR" not in text and "WARNING" not in text, text

    return check
