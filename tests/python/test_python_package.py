"""The Python package and the standalone tool as a user installs them. The wheel is built from
the checkout (`pip wheel .`), installed into a fresh venv outside it, and run from an empty
folder with no Rust toolchain on PATH; every API function's numbers must be the command line's
`--json` bit for bit (the same Rust code, so any difference is a defect of the binding), a
model file it packages must pass fmpy's validation and run, and a model-file mistake must raise
ModelError with its place. The ridefmu binary copied out of the checkout with the shipped FMUs
beside it must package with no toolchain and reproduce the shipped FMUs byte for byte."""

import fcntl
import json
import pathlib
import re
import shutil
import subprocess
import sys
import textwrap
import venv

import fmpy
import fmpy.validation
import numpy as np
import pandas as pd
import pytest

import cli
import fmus

# PATH without ~/.cargo/bin: no cargo, rustc or cross linker.
NO_TOOLCHAIN = "/usr/bin:/bin"
NONLINEAR = cli.ROOT / "examples" / "models" / "QuarterCarNonlinear.toml"


@pytest.fixture(scope="session")
def installed(tmp_path_factory):
    """The python of a fresh venv outside the checkout with the wheel installed: built once for
    all of the suite's worker processes (they share the base temporary folder's parent)."""
    shared = tmp_path_factory.getbasetemp().parent / "ridefmu-wheel"
    shared.mkdir(exist_ok=True)
    python = shared / "venv" / "bin" / "python"
    with open(shared / "lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not (shared / "installed").exists():
            wheels = shared / "wheels"
            done = subprocess.run([sys.executable, "-m", "pip", "wheel", str(cli.ROOT), "--no-deps", "-w", str(wheels)],
                                  capture_output=True, text=True)
            assert done.returncode == 0, done.stdout + done.stderr
            venv.create(shared / "venv", with_pip=True)
            # With what the notebook needs: the plot extra, and a kernel to run it in.
            wheel = next(wheels.glob("*.whl"))
            done = subprocess.run([str(python), "-m", "pip", "install", "-q", "--disable-pip-version-check",
                                   f"ridefmu[plot] @ {wheel.as_uri()}", "nbclient", "ipykernel"], capture_output=True, text=True)
            assert done.returncode == 0, done.stdout + done.stderr
            (shared / "installed").touch()
    return python


def in_empty_folder(python, tmp_path, script):
    """Runs `script` with the installed package from an empty folder with no toolchain on
    PATH; returns what it printed as JSON."""
    folder = tmp_path / "empty"
    folder.mkdir()
    env = {"PATH": f"{python.parent}:{NO_TOOLCHAIN}", "HOME": str(tmp_path)}
    done = subprocess.run([str(python), "-c", textwrap.dedent(script)], cwd=folder, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return json.loads(done.stdout)


def test_every_analysis_gives_the_command_lines_numbers_bit_for_bit(installed, tmp_path):
    got = in_empty_folder(installed, tmp_path, f"""
        import json, ridefmu
        car = ridefmu.Model("QuarterCar2DOF").with_parameters({{"suspension.damping": 1500.0}})
        nonlinear = ridefmu.Model.from_file({str(NONLINEAR)!r})
        modes = car.modes()
        ss = car.state_space()
        g = car.frequency_response([0.5, 1.25, 10.0], outputs=["body.a", "tire.force"])
        h = car.harmonic(wavelength=6, speed=13.89, duration=0.5)
        run = nonlinear.simulate(road="bump", speed=10.0, duration=1.0)
        designs = ridefmu.sweep(car, vary={{"suspension.damping": (500, 3000)}}, grid=4, road_class="C", speed=80 / 3.6)
        best = car.optimize(vary={{"suspension.stiffness": (8000, 40000)}}, subject_to={{"holding": 2400}}, road_class="C",
                            speed=80 / 3.6)
        print(json.dumps({{
            "models": ridefmu.models(),
            "parameters": car.parameters,
            "omega": modes["omega"].tolist(), "zeta": modes["zeta"].tolist(), "shapes": modes["shapes"].tolist(),
            "A": ss["A"].tolist(), "D": ss["D"].tolist(),
            "real": g.real.tolist(), "imag": g.imag.tolist(),
            "random": car.random(s0=2.0),
            "ride": car.ride(road_class="C", speed=80 / 3.6),
            "equivalent": nonlinear.ride(road_class="C", speed=80 / 3.6, equivalent=True),
            "harmonic_body_a": h["body.a"].tolist(), "harmonic_time": h.index.tolist(),
            "steady": h.attrs["steady_state"]["body.a"],
            "simulate_summary": run.attrs["summary"], "simulate_rows": len(run), "bumpstop": run["bumpstop.force"].max(),
            "sweep": designs.to_dict(orient="list"),
            "optimize": {{k: v for k, v in best.items() if k != "seconds"}},
        }}))
    """)
    damped = ["QuarterCar2DOF", "--set", "suspension.damping=1500.0"]
    assert got["models"] == ["QuarterCar1DOF", "QuarterCar2DOF", "BicycleCar", "HalfCar", "FullCar"]
    described = cli.json_of("describe", *damped)
    assert got["parameters"] == {p["name"]: p["value"] for p in described["parameters"]}
    assert got["A"] == described["state_space"]["A"] and got["D"] == described["state_space"]["D"]
    modes = cli.json_of("modes", *damped)
    assert got["omega"] == modes["omega"] and got["zeta"] == modes["zeta"]
    # The shapes a column a mode, as modes --json lists them a mode a row.
    assert np.array_equal(np.array(got["shapes"]).T, np.array(modes["shapes"]))
    frf = cli.json_of("frf", *damped, "--frequencies", "0.5,1.25,10.0", "--outputs", "body.a,tire.force")
    assert got["real"] == frf["real"] and got["imag"] == frf["imag"]
    assert got["random"] == cli.json_of("random", *damped, "--s0", "2.0")
    assert got["ride"] == cli.json_of("ride", *damped, "--road-class", "C", "--speed", repr(80 / 3.6))
    equivalent = cli.json_of("ride", "--model", NONLINEAR, "--road-class", "C", "--speed", repr(80 / 3.6), "--equivalent")
    assert got["equivalent"] == equivalent
    harmonic = cli.json_of("harmonic", *damped, "--wavelength", "6", "--speed", "13.89", "--duration", "0.5")
    assert got["harmonic_body_a"] == harmonic["outputs"]["body.a"]["series"] and got["harmonic_time"] == harmonic["time"]
    assert got["steady"]["amplitude"] == harmonic["outputs"]["body.a"]["amplitude"]
    simulated = cli.json_of("simulate", "--model", NONLINEAR, "--road", "bump", "--speed", "10.0", "--duration", "1.0")
    assert got["simulate_summary"] == simulated["summary"]
    assert got["simulate_rows"] == simulated["steps"] + 1 and got["bumpstop"] >= 0
    optimized = cli.json_of("optimize", *damped, "--vary", "suspension.stiffness=8000.0..40000.0", "--subject-to", "holding<=2400.0",
                            "--road-class", "C", "--speed", repr(80 / 3.6))
    assert got["optimize"] == {k: v for k, v in optimized.items() if k != "seconds"}
    csv = tmp_path / "sweep.csv"
    done = cli.run("sweep", *damped, "--vary", "suspension.damping=500.0..3000.0", "--grid", "4", "--road-class", "C",
                   "--speed", repr(80 / 3.6), "--out", csv)
    assert done.returncode == 0, done.stderr
    # pandas 3 parses numbers round-trip.
    expected = pd.read_csv(csv, keep_default_na=False, na_values=[""])
    assert list(got["sweep"]) == list(expected.columns)
    for column in expected.columns:
        assert [None if isinstance(v, float) and v != v else v for v in got["sweep"][column]] == \
            [None if isinstance(v, float) and v != v else v for v in expected[column].tolist()], column


def test_a_model_file_packaged_from_python_passes_fmpy_and_runs(installed, tmp_path):
    paths = in_empty_folder(installed, tmp_path, f"""
        import json, ridefmu
        paths = ridefmu.Model.from_file({str(NONLINEAR)!r}).package("out")
        print(json.dumps([str(p.resolve()) for p in paths]))
    """)
    assert [pathlib.Path(p).relative_to(tmp_path / "empty" / "out").as_posix() for p in paths] == \
        ["QuarterCarNonlinear.fmu", "fmi3/QuarterCarNonlinear.fmu"]
    for path in paths:
        assert fmpy.validation.validate_fmu(path) == [], path
    result = fmpy.simulate_fmu(paths[0], stop_time=0.5, output_interval=1e-3, output=["body.a"])
    assert len(result) == 501 and np.isfinite(result["body.a"]).all()


def test_a_model_file_mistake_raises_model_error_with_its_place(installed, tmp_path):
    lines = NONLINEAR.read_text().splitlines()
    broken = tmp_path / "broken.toml"
    broken.write_text("\n".join(lines[:3] + ["unknown_key = 1"] + lines[3:]) + "\n")
    got = in_empty_folder(installed, tmp_path, f"""
        import json, ridefmu
        try:
            ridefmu.Model.from_file({str(broken)!r})
        except ridefmu.ModelError as e:
            print(json.dumps({{"file": e.file, "line": e.line, "column": e.column, "is_value_error": isinstance(e, ValueError),
                              "message": str(e)}}))
    """)
    assert got["file"] == str(broken.resolve()) and (got["line"], got["column"]) == (4, 1) and got["is_value_error"]
    assert "unknown_key" in got["message"]


def test_bad_arguments_raise_value_error_with_the_command_lines_message(installed, tmp_path):
    got = in_empty_folder(installed, tmp_path, """
        import json, ridefmu
        out = []
        car = ridefmu.Model("QuarterCar2DOF")
        for call in (lambda: ridefmu.Model("NoSuchCar"), lambda: car.ride(road_class="Z"),
                     lambda: car.frequency_response([-1.0]), lambda: car.with_parameters({"body.mass": -1})):
            try:
                call()
                out.append("no error")
            except ValueError as e:
                out.append(type(e).__name__ + ": " + str(e))
        print(json.dumps(out))
    """)
    assert all(g.startswith("ValueError: ") for g in got), got
    assert "unknown model" in got[0] and "-1 Hz" in got[2] and "body.mass" in got[3]


def test_the_ridefmu_command_of_the_package_is_the_binarys(installed, tmp_path):
    command = installed.parent / "ridefmu"
    folder = tmp_path / "empty"
    folder.mkdir()
    env = {"PATH": f"{installed.parent}:{NO_TOOLCHAIN}", "HOME": str(tmp_path)}
    done = subprocess.run([str(command), "modes", "BicycleCar", "--json"], cwd=folder, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert json.loads(done.stdout) == cli.json_of("modes", "BicycleCar")
    bare = subprocess.run([str(command)], cwd=folder, env=env, capture_output=True, text=True)
    assert bare.returncode == 2 and "name a command" in bare.stderr and not any(folder.iterdir())


def test_the_binary_copied_out_of_the_checkout_packages_with_no_toolchain(tmp_path, fmu_dir):
    tool = tmp_path / "tool"
    tool.mkdir()
    shutil.copy2(cli.BINARY, tool / "ridefmu")
    shutil.copytree(fmu_dir, tool / "fmu")
    folder = tmp_path / "empty"
    folder.mkdir()
    env = {"PATH": NO_TOOLCHAIN, "HOME": str(tmp_path)}
    done = subprocess.run([str(tool / "ridefmu"), "package", "QuarterCar2DOF", "Road", "--model", str(NONLINEAR), "--out", "out"],
                          cwd=folder, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "from the FMUs shipped in" in done.stderr
    # Repackaged from the shipped FMUs' binaries, a shipped unit is the shipped FMU itself.
    for name in ["QuarterCar2DOF.fmu", "fmi3/QuarterCar2DOF.fmu", "Road.fmu", "systems/QuarterCar2DOFOnRoad.ssp"]:
        assert (folder / "out" / name).read_bytes() == (pathlib.Path(fmu_dir) / name).read_bytes(), name
    assert fmpy.validation.validate_fmu(str(folder / "out" / "QuarterCarNonlinear.fmu")) == []
    run = subprocess.run([str(tool / "ridefmu"), "simulate", "QuarterCar2DOF", "--duration", "1", "--json"],
                         cwd=folder, env=env, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert f"using the FMUs shipped with ridefmu in {tool / 'fmu'}" in run.stderr
    assert json.loads(run.stdout) == cli.json_of("simulate", "QuarterCar2DOF", "--duration", "1", "--fmu-dir", fmu_dir)


def test_the_binary_alone_says_what_it_lacks(tmp_path):
    tool = tmp_path / "tool"
    tool.mkdir()
    shutil.copy2(cli.BINARY, tool / "ridefmu")
    env = {"PATH": NO_TOOLCHAIN, "HOME": str(tmp_path)}
    done = subprocess.run([str(tool / "ridefmu"), "package", "--model", str(NONLINEAR), "--out", "out"],
                          cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 1 and "no runtime library to package with" in done.stderr and "pip install ." in done.stderr
    assert not (tmp_path / "out").exists()


def test_the_notebook_answers_its_design_question(installed, tmp_path):
    """examples/notebooks/ride_design.ipynb run as a user would, in the installed package's
    kernel: every cell without error, and the comfort optimum it finds is one: the closed form
    of `ridefmu ride` is larger on both sides of it, a step of its fine grid away."""
    notebook = cli.ROOT / "examples" / "notebooks" / "ride_design.ipynb"
    text = in_empty_folder(installed, tmp_path, f"""
        import json, nbclient, nbformat
        nb = nbformat.read({str(notebook)!r}, as_version=4)
        nbclient.NotebookClient(nb, timeout=600, kernel_name="python3").execute()
        print(json.dumps("".join(o.get("text", "") for c in nb.cells if c.cell_type == "code" for o in c.outputs)))
    """)
    found = re.search(r"comfort optimum: +c = +([0-9.]+) N s/m", text)
    assert found, text
    best = float(found.group(1))
    # The coarse grid's step is 2950 / 59 = 50 N s/m; the fine grid splits two of them in 80.
    step = 2 * 50 / 80

    def comfort(damping):
        metrics = cli.json_of("ride", "QuarterCar2DOF", "--set", "rayleigh.beta=0", "--set", f"suspension.damping={damping!r}",
                              "--road-class", "C", "--speed", repr(80 / 3.6))["metrics"]
        return metrics["body.a"]["rms_wk"]

    assert comfort(best) < comfort(best - step) and comfort(best) < comfort(best + step)
    assert "times the least dynamic tire load" in text and "simulated" in text


def test_a_model_from_a_dict_is_the_model_file_it_came_from(installed, tmp_path):
    """`Model.from_dict` of a model file read with tomllib (one number as a numpy scalar, as
    data often arrives) is that file's model: the same parameters, state space and modes."""
    files = [cli.ROOT / "examples" / "models" / name for name in ("ThreeAxleTruck.toml", "QuarterCarNonlinear.toml")]
    got = in_empty_folder(installed, tmp_path, f"""
        import json, tomllib
        import numpy as np
        import ridefmu
        out = []
        for path in {[str(f) for f in files]!r}:
            with open(path, "rb") as f:
                structure = tomllib.load(f)
            inertia = structure["coordinates"][0]["inertia"]
            inertia["default"] = np.float64(inertia["default"])
            a, b = ridefmu.Model.from_dict(structure), ridefmu.Model.from_file(path)
            same = lambda x, y: all(np.array_equal(x[k], y[k]) for k in ("A", "B", "C", "D"))
            out.append([a.name == b.name, a.parameters == b.parameters, same(a.state_space(), b.state_space()),
                        a.modes()["omega"].tolist() == b.modes()["omega"].tolist()])
        print(json.dumps(out))
    """)
    assert got == [[True] * 4] * len(files), got
