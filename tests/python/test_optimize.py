"""`ridefmu optimize`: the design it finds is at least as good as the best of a fine grid over the
same box that keeps the same limits, no worse than the grid's spacing allows, each of its numbers
is `ride` of that design bit for bit, and an unreachable limit is said to be one."""

import csv

import numpy as np

import cli

ROAD = ("--road-class", "C", "--speed", "80km/h")
BOX = ("--vary", "suspension.damping=300..6000", "--vary", "suspension.stiffness=8000..40000")
GRID = 61


def grid(tmp_path):
    out = tmp_path / "grid.csv"
    done = cli.run("sweep", "QuarterCar2DOF", *ROAD, *BOX, "--grid", GRID, "--out", out, "--quiet")
    assert done.returncode == 0, done.stderr
    with open(out, newline="") as f:
        table = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in table]).reshape(GRID, GRID)
            for k in ("comfort", "road_holding", "suspension_travel", "suspension.damping", "suspension.stiffness")}


def test_the_optimum_beats_a_fine_grid_within_its_limits_and_is_the_ride_of_its_design(tmp_path):
    g = grid(tmp_path)
    # The grid's best can be worse than the optimum by what comfort changes over one cell.
    cell = max(np.abs(np.diff(g["comfort"], axis=a)).max() for a in (0, 1))
    for holding, travel in [(2400, 0.012), (2600, 0.012), (3000, 0.02)]:
        found = cli.json_of("optimize", "QuarterCar2DOF", *ROAD, *BOX, "--minimize", "comfort",
                            "--subject-to", f"holding<={holding}", "--subject-to", f"travel<={travel}")
        assert found["feasible"], found
        feasible = (g["road_holding"] <= holding) & (g["suspension_travel"] <= travel)
        best = g["comfort"][feasible].min()
        assert found["objective"] <= best <= found["objective"] + cell, (holding, travel, found["objective"], best, cell)
        for limit in found["limits"]:
            assert limit["value"] <= limit["limit"] * (1 + 1e-6), limit
        design = found["design"]
        single = cli.json_of("ride", "QuarterCar2DOF", *ROAD, "--set", f"suspension.damping={design['suspension.damping']!r}",
                             "--set", f"suspension.stiffness={design['suspension.stiffness']!r}")
        assert found["objective"] == single["metrics"]["driver.a"]["rms_wk"]
        assert found["limits"][0]["value"] == single["metrics"]["tire.force"]["rms"]
        assert found["limits"][1]["value"] == single["metrics"]["suspension.deflection"]["rms"]


def test_an_unreachable_limit_is_said_to_be_one_at_the_least_violation(tmp_path):
    g = grid(tmp_path)
    args = ("optimize", "QuarterCar2DOF", *ROAD, *BOX, "--subject-to", "holding<=1500")
    found = cli.json_of(*args)
    assert not found["feasible"]
    assert found["limits"][0]["value"] <= g["road_holding"].min() * (1 + 1e-3)
    done = cli.run(*args)
    assert done.returncode == 0 and "NO design found within the limits" in done.stdout and "(broken)" in done.stdout


def test_mistakes_are_refused_by_name():
    for extra, message in [
        (("--subject-to", "grip<=3"), '"grip" is not a criterion: comfort, holding, travel, or one of'),
        (("--subject-to", "holding<=-3"), "the limit of an RMS or a probability is a positive number"),
        (("--subject-to", "holding=3"), "expected CRITERION<=LIMIT"),
        (("--minimize", "body.a.peak"), '"body.a.peak" is not a criterion'),
        (("--vary", "speed=10..30"), "optimize varies the car's parameters"),
        (("--vary", "suspension.damping=-10..300"), "suspension.damping = -10 is outside"),
    ]:
        done = cli.run("optimize", "QuarterCar2DOF", *ROAD, *BOX, *extra)
        assert done.returncode != 0 and message in done.stderr, (extra, done.stderr)
    done = cli.run("optimize", "QuarterCar2DOF", "--road-class", "C,D", "--speed", 20, *BOX)
    assert done.returncode != 0 and "optimize drives one road class" in done.stderr
    # A criterion the model has no output for: the one-mass car has no tire.
    done = cli.run("optimize", "QuarterCar1DOF", *ROAD, "--minimize", "holding", "--vary", "suspension.damping=300..6000")
    assert done.returncode != 0 and "holding: the model has no output it reads" in done.stderr, done.stderr
