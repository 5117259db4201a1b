"""`ridefmu sweep`: each row is the `ride` of its design, bad designs are reported per row, the
Pareto front is the set of designs no other dominates, and the Parquet file is the CSV, typed."""

import csv
import json
import math
import struct

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

import cli

ROAD = ("--road-class", "C", "--speed", "50km/h")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("road", [("--white", "--set", "rayleigh.beta=0"), ()], ids=["white (covariance)", "ISO band (quadrature)"])
def test_a_sweep_row_is_the_ride_of_its_design(tmp_path, road):
    out = tmp_path / "sweep.csv"
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, *road, "--vary", "suspension.stiffness=8000..20000",
                   "--vary", "suspension.damping=500..3000", "--lhs", 6, "--seed", 3, "--out", out, "--json", tmp_path / "s.json")
    assert done.returncode == 0, done.stderr
    table = rows(out)
    assert len(table) == 6
    document = json.loads((tmp_path / "s.json").read_text())
    for row, entry in zip(table[:3], document["designs"]):
        sets = [f"{name}={row[name]}" for name in ("suspension.stiffness", "suspension.damping")]
        single = cli.json_of("ride", "QuarterCar2DOF", *ROAD, *road, *sum((["--set", s] for s in sets), []))
        for name, metric in single["metrics"].items():
            # Shortest round-trip decimals in the CSV: the same numbers, bit for bit.
            assert float(row[f"{name}.rms"]) == metric["rms"], name
            assert entry["metrics"][name]["rms"] == metric["rms"], name
            if "rms_wk" in metric:
                assert float(row[f"{name}.rms_wk"]) == metric["rms_wk"], name
        assert float(row["tire.force.liftoff_probability"]) == single["metrics"]["tire.force"]["liftoff_probability"]


def test_bad_designs_are_reported_per_row_and_the_rest_go_on(tmp_path):
    designs = tmp_path / "designs.csv"
    designs.write_text("body.mass,suspension.damping\n300,1500\n-5,1500\n300,abc\n400,0\n250,1000\n")
    out = tmp_path / "sweep.csv"
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, "--designs", designs, "--out", out)
    assert done.returncode == 0, done.stderr
    assert "2 bad designs" in done.stdout, done.stdout
    errors = [r["error"] for r in rows(out)]
    assert "body.mass = -5" in errors[1]
    assert "\"abc\" is not a number" in errors[2]
    # Without a suspension damper the thesis' Rayleigh damping (beta K) still damps every mode.
    assert errors[0] == errors[3] == errors[4] == ""
    undamped = tmp_path / "undamped.csv"
    undamped.write_text("suspension.damping,rayleigh.beta\n0,0\n1500,0\n")
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, "--designs", undamped, "--out", out)
    assert done.returncode == 0, done.stderr
    table = rows(out)
    assert "no damper reaches" in table[0]["error"] and table[1]["error"] == ""
    assert float(table[1]["body.a.rms"]) > 0


def test_the_parquet_file_is_the_csv_typed(tmp_path):
    designs = tmp_path / "designs.csv"
    designs.write_text("body.mass,suspension.damping\n300,1500\n-5,1500\n300,abc\n400,800\n")
    out, parquet = tmp_path / "sweep.csv", tmp_path / "sweep.parquet"
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, "--white", "--set", "rayleigh.beta=0", "--designs", designs,
                   "--out", out, "--parquet", parquet)
    assert done.returncode == 0, done.stderr
    table, parsed = rows(out), pq.read_table(parquet)
    assert parsed.column_names == list(table[0])
    fixed = {"design": (pa.int64(), False), "body.mass": (pa.float64(), False), "suspension.damping": (pa.float64(), False),
             "pareto": (pa.bool_(), False), "error": (pa.string(), True)}
    for field in parsed.schema:
        # Metrics and objectives are doubles, null for a bad design.
        assert (field.type, field.nullable) == fixed.get(field.name, (pa.float64(), True)), field
    bits = lambda x: struct.pack("<d", x)
    for name in parsed.column_names:
        for i, (value, row) in enumerate(zip(parsed.column(name).to_pylist(), table)):
            cell, at = row[name], (i, name, row[name])
            if value is None:
                assert cell == "", at
            elif isinstance(value, bool):
                assert cell == ("1" if value else "0"), at
            elif isinstance(value, float):
                # Shortest round-trip decimals (or NaN, inf) in the CSV: the same bits back.
                assert bits(value) == bits(float(cell)) or (math.isnan(value) and math.isnan(float(cell))), at
            elif isinstance(value, int):
                assert value == int(cell), at
            else:
                assert value == cell != "", at
    errors = parsed.column("error").to_pylist()
    assert "body.mass = -5" in errors[1] and "\"abc\" is not a number" in errors[2] and errors[0] is None
    assert parsed.column("comfort").null_count == 2 and math.isnan(parsed.column("suspension.damping")[2].as_py())


def test_unknown_names_and_ranges_are_one_clear_line():
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, "--vary", "spring.stiffness=1..2", "--grid", 3)
    assert done.returncode != 0 and "spring.stiffness" in done.stderr and "suspension.stiffness" in done.stderr
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, "--vary", "suspension.stiffness=9..2", "--grid", 3)
    assert done.returncode != 0 and "LOW" in done.stderr


def test_the_pareto_front_is_the_set_no_design_dominates(tmp_path):
    out, plot = tmp_path / "sweep.csv", tmp_path / "carpet.svg"
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, "--white", "--set", "rayleigh.beta=0",
                   "--vary", "suspension.stiffness=5000..40000", "--vary", "suspension.damping=200..6000",
                   "--vary", "tire.stiffness=1e5..4e5", "--random", 400, "--out", out, "--plot", plot)
    assert done.returncode == 0, done.stderr
    table = rows(out)
    points = np.array([[float(r[k]) for k in ("comfort", "road_holding", "suspension_travel")] for r in table])
    dominated = [any(np.all(q <= p) and np.any(q < p) for q in points) for p in points]
    assert [r["pareto"] == "1" for r in table] == [not d for d in dominated]
    assert 0 < sum(not d for d in dominated) < len(table)
    assert plot.read_text().lstrip().startswith("<svg")


def test_a_sweep_of_no_design_is_refused():
    """--grid 0 (and --random 0, --lhs 0) once ran a sweep of nothing."""
    for flag, message in [("--grid", "--grid 0 gives no design: give 1 or more values"), ("--random", "--random 0 gives no design"),
                          ("--lhs", "--lhs 0 gives no design")]:
        done = cli.run("sweep", "QuarterCar2DOF", "--road-class", "C", "--speed", 20, "--vary", "suspension.damping=1000..2000", flag, 0)
        assert done.returncode != 0 and message in done.stderr, (flag, done.stderr)


@pytest.mark.parametrize("road", [("--white",), ()], ids=["white", "ISO band"])
def test_speed_classes_and_tied_parameters_are_the_rides_of_their_designs(tmp_path, road):
    """`--vary speed=…` drives each design at its own speed (ISO 8608's band in cycles/m moving with
    it), several --road-class values run every design on each, and a `*` ties every parameter it
    matches: each row is `ride` with those settings, bit for bit; the best design per objective is
    each class's least value of it."""
    out, document = tmp_path / "sweep.csv", tmp_path / "sweep.json"
    done = cli.run("sweep", "HalfCar", "--road-class", "B,D", "--speed", 20, *road, "--vary", "*.suspension.damping=500..3000",
                   "--vary", "speed=40km/h..25", "--grid", 3, "--out", out, "--json", document)
    assert done.returncode == 0, done.stderr
    table, found = rows(out), json.loads(document.read_text())
    assert len(table) == 18 and [r["road_class"] for r in table] == ["B"] * 9 + ["D"] * 9
    assert sorted({float(r["speed"]) for r in table}) == pytest.approx([40 / 3.6, (40 / 3.6 + 25) / 2, 25.0], rel=1e-15)
    for r in table[:3] + table[-3:]:
        damping = r["*.suspension.damping"]
        single = cli.json_of("ride", "HalfCar", "--road-class", r["road_class"], "--speed", r["speed"], *road,
                             "--set", f"left.suspension.damping={damping}", "--set", f"right.suspension.damping={damping}")
        for name, metric in single["metrics"].items():
            # An unbounded RMS (a tire force under white road velocity) is JSON's null.
            assert float(r[f"{name}.rms"]) == (math.inf if metric["rms"] is None else metric["rms"]), (name, r)
    for best in found["best"]:
        of_class = [(i, r) for i, r in enumerate(table) if r["road_class"] == best["road_class"]]
        for objective, column in [("comfort", "comfort"), ("holding", "road_holding"), ("travel", "suspension_travel")]:
            assert best[objective] == min(of_class, key=lambda ir: float(ir[1][column]))[0], (best, objective)
    assert "Best in each objective on class D" in cli.run("sweep", "HalfCar", "--road-class", "B,D", "--speed", 20, *road,
                                                         "--vary", "*.damping=500..3000", "--grid", 2).stdout


def test_the_objectives_weighed_make_the_front(tmp_path):
    """A one-parameter sweep under three objectives has nearly every design on its front (travel
    falls with damping as comfort rises), and says so; with two it is the designs between the two
    optima, no other dominating them in those two."""
    out = tmp_path / "sweep.csv"
    args = ("sweep", "QuarterCar2DOF", *ROAD, "--vary", "suspension.damping=200..6000", "--grid", 40, "--out", out)
    done = cli.run(*args)
    assert done.returncode == 0 and "a design better in any one is on the front" in done.stdout, done.stdout
    done = cli.run(*args, "--objectives", "comfort,holding")
    assert done.returncode == 0, done.stderr
    table = rows(out)
    points = np.array([[float(r[k]) for k in ("comfort", "road_holding")] for r in table])
    dominated = [any(np.all(q <= p) and np.any(q < p) for q in points) for p in points]
    assert [r["pareto"] == "1" for r in table] == [not d for d in dominated]
    marked = [i for i, r in enumerate(table) if r["pareto"] == "1"]
    assert marked == list(range(marked[0], marked[-1] + 1)) and 2 < len(marked) < 30
    assert int(np.argmin(points[:, 0])) == marked[0] and int(np.argmin(points[:, 1])) == marked[-1]
    done = cli.run(*args, "--objectives", "comfort,speed")
    assert done.returncode != 0 and '"speed" is not one of comfort, holding and travel' in done.stderr
