"""`ridefmu simulate`: the time domain against the frequency domain on an ISO 8608 road, a
bump response against scipy's lsim of the oracle's state space, and the command's outputs,
errors and Ctrl-C."""

import csv
import json
import math
import signal
import subprocess
import time
import xml.etree.ElementTree as ET

import numpy as np
import pytest
import scipy.signal
import scipy.special

import cli
import oracle

SPEED = 50 / 3.6
N0, GD_C, N_MIN, N_MAX, SPACING, TRACK = 0.1, 256e-6, 0.011, 2.83, 0.01, 1.45
DURATION, SETTLE = 2400.0, 30.0
# 2^22 samples, 41943 m: the run's 33.7 km never meets the road's repetition.
LENGTH = 40000.0


def wk(f):
    """ISO 2631-1:1997 Wk, from the standard's band-limiting, a-v transition and upward step."""
    s = 2j * np.pi * f
    w = lambda hz: 2 * np.pi * hz
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100.0), w(12.5), w(12.5), w(2.37), w(3.35)
    q1, q2, q4, q5, q6 = 1 / math.sqrt(2), 1 / math.sqrt(2), 0.63, 0.91, 0.91
    hh = 1 / (1 + w1 / (q1 * s) + (w1 / s) ** 2)
    hl = 1 / (1 + s / (q2 * w2) + (s / w2) ** 2)
    ht = (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2)
    hs = (1 + s / (q5 * w5) + (s / w5) ** 2) / (1 + s / (q6 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2
    return hh * hl * ht * hs


def spectra(model, names, f):
    """One-sided PSD of each named output (and of body.a Wk-weighted, as "body.a/wk") on the
    road of the test: white road velocity of level (2π n0)² Gd V between V n_min and V n_max,
    the rear axle a wheelbase behind, the two tracks those of an isotropic surface."""
    m = oracle.Model(model, oracle.parameters(model))
    A, B = m.state_space()
    Cy, Dy = m.output_matrices(names)
    omega = 2 * np.pi * f
    roads = oracle.file(model).roads
    position = [oracle.evaluate(x, m.p) for _, _, x in roads]
    delays = [(max(position) - x) / SPEED for x in position]
    side = [track for _, track, _ in roads]
    x = 2 * np.pi * (f / SPEED) * TRACK
    rho = x * scipy.special.kv(1, x)
    level = (2 * np.pi * N0) ** 2 * GD_C * SPEED
    n = A.shape[0]
    out = np.zeros((len(names), len(f)))
    for i, w in enumerate(omega):
        g = Cy @ np.linalg.solve(1j * w * np.eye(n) - A, B) + Dy
        # Per road: elevation is the integral of the velocity.
        h = np.array([g[:, 2 * j] / (1j * w) + g[:, 2 * j + 1] for j in range(len(roads))])
        total = np.zeros(len(names))
        for a in range(len(roads)):
            for b in range(len(roads)):
                coherence = 1.0 if side[a] == side[b] else rho[i]
                total += np.real(coherence * h[a] * np.conj(h[b]) * np.exp(-1j * w * (delays[a] - delays[b])))
        out[:, i] = level * total
    result = dict(zip(names, out))
    result["body.a/wk"] = result["body.a"] * np.abs(wk(f)) ** 2
    return result


def ride_outputs(model):
    """Body acceleration, every suspension's deflection and every tire's force."""
    elements = oracle.file(model).elements
    return ["body.a"] + [f"{name}.{output}" for kind, output in [("suspension", "deflection"), ("tire", "force")]
                         for name, k, _, _ in elements if k == kind]


AGREEMENT = {}


def road_unit_carries(model):
    """The Road unit gives two axles (front, rear) on two tracks (left, right)."""
    p = oracle.parameters(model)
    roads = oracle.file(model).roads
    return len({oracle.evaluate(x, p) for _, _, x in roads}) <= 2 and len({t for _, t, _ in roads}) <= 2


@pytest.mark.parametrize("model", oracle.LINEAR)
def test_time_and_frequency_domain_agree_on_a_class_c_road(model):
    f_min, f_max = SPEED * N_MIN, SPEED * N_MAX
    if not road_unit_carries(model):
        done = cli.run("simulate", *cli.model(model), "--duration", 1)
        assert done.returncode != 0 and "the road unit carries two axles (front, rear) and two tracks" in done.stderr, done.stderr
        return
    run = cli.json_of("simulate", *cli.model(model), "--road", "iso8608:C", "--speed", "50km/h", "--duration", DURATION + SETTLE,
                      "--settle", SETTLE, "--set", f"iso8608.length={LENGTH}")
    assert not run["stopped"] and run["step"] == pytest.approx(SPACING / SPEED, rel=1e-15)
    ride = cli.json_of("ride", *cli.model(model), "--road-class", "C", "--speed", "50km/h", "--min-frequency", f_min,
                       "--max-frequency", f_max, "--tracks", "isotropic", "--track-width", TRACK)["metrics"]
    names = ride_outputs(model)
    f = np.linspace(f_min, f_max, 40001)
    psd = spectra(model, names, f)
    # The linear interpolation between road samples changes the spectra by at most
    # β = (π n_max Δs)² of the mean square (sinc⁴ in band, images above it); the Wk filter's
    # linear interpolation of body.a samples, one road sample apart, once more.
    beta = (math.pi * N_MAX * SPACING) ** 2
    T = run["duration"] - SETTLE
    rows = []
    for name in names + ["body.a/wk"]:
        base = name.split("/")[0]
        G = psd[name]
        variance = np.trapezoid(G, f)
        # Standard error of a mean square over T for a Gaussian process: sqrt(∫G² df / T)
        # (one-sided G), i.e. sqrt(2 T_c / T) with T_c its integral correlation time.
        se = math.sqrt(np.trapezoid(G ** 2, f) / T)
        sigma = math.sqrt(variance)
        key = "rms_wk" if name.endswith("/wk") else "rms"
        time_rms, freq_rms = run["summary"][base][key], ride[base][key]
        # The frequency-domain command and the oracle agree to quadrature accuracy.
        assert freq_rms == pytest.approx(sigma, rel=1e-5), name
        bias = (2 if name.endswith("/wk") else 1) * beta
        bound = 0.5 * bias + 4.5 * 0.5 * se / variance
        rows.append((name, time_rms, freq_rms, time_rms / freq_rms - 1, 0.5 * se / variance, bound))
        assert abs(time_rms / freq_rms - 1) <= bound, f"{name}: {time_rms} vs {freq_rms} (bound {bound:.4f})"
    AGREEMENT[model] = rows
    print(f"\n{model}: output, time RMS, frequency RMS, relative difference, standard error, bound")
    for row in rows:
        print(f"  {row[0]:<28} {row[1]:.5e} {row[2]:.5e} {row[3]:+.4f} {row[4]:.4f} {row[5]:.4f}")


@pytest.mark.parametrize("model", ["QuarterCar2DOF", "BicycleCar"])
def test_bump_response_equals_lsim_of_the_state_space(model, tmp_path):
    # The bump placed so that no sample falls on its ends, where the slope jumps.
    h, duration, height, length, start = 0.001, 3.0, 0.08, 0.5, 10.004
    out = tmp_path / "bump.csv"
    done = cli.run("simulate", model, "--road", "bump", "--duration", duration, "--step", h, "--out", out, "--set", f"bump.distance={start}")
    assert done.returncode == 0, done.stderr
    with open(out) as file:
        reader = csv.reader(file)
        header = next(reader)
        data = np.array([[float(x) for x in row] for row in reader])
    column = {name: k for k, name in enumerate(header)}
    t = np.arange(round(duration / h) + 1) * h
    np.testing.assert_allclose(data[:, 0], t, rtol=0, atol=1e-12)
    # The road, from the bump's own formula: the front axle at V t, the rear a wheelbase behind.
    m = oracle.Model(model, oracle.parameters(model))
    position = [oracle.evaluate(x, m.p) for _, _, x in oracle.file(model).roads]
    u = []
    for x in position:
        s = SPEED * t - (max(position) - x)
        on = (s >= start) & (s <= start + length)
        k = math.pi / length
        u += [np.where(on, height * np.sin(k * (s - start)), 0.0), np.where(on, height * k * SPEED * np.cos(k * (s - start)), 0.0)]
    u = np.array(u + [np.zeros_like(t)] * len(oracle.file(model).actuated())).T
    names = [n for n in header[1:] if not n.startswith("road.")]
    A, B = m.state_space()
    Cy, Dy = m.output_matrices(names)
    # lsim joins the input samples linearly: what the master's slopes give the car.
    _, y, _ = scipy.signal.lsim((A, B, Cy, Dy), u, t, interp=True)
    for k, name in enumerate(names):
        got = data[:, column[name]]
        scale = np.ptp(y[:, k]) or 1.0
        assert np.abs(got - y[:, k]).max() <= 1e-9 * scale, name


def test_csv_plot_and_summary(tmp_path):
    out, figure = tmp_path / "run.csv", tmp_path / "run.svg"
    done = cli.run("simulate", "HalfCar", "--road", "harmonic", "--duration", 2, "--out", out, "--plot", figure)
    assert done.returncode == 0, done.stderr
    with open(out) as file:
        rows = list(csv.DictReader(file))
    assert len(rows) == 2001 and float(rows[-1]["time"]) == pytest.approx(2.0)
    assert {"road.front.left.z", "road.front.right.v", "road.distance", "body.roll", "right.tire.force"} <= set(rows[0])
    assert ET.parse(figure).getroot().tag.endswith("svg")
    for word in ["body.a", "Wk RMS", "VDV", "left.suspension.deflection", "right.tire.force"]:
        assert word in done.stdout
    summary = cli.json_of("simulate", "HalfCar", "--road", "harmonic", "--duration", 2)["summary"]
    series = np.array([float(r["body.a"]) for r in rows])
    assert summary["body.a"]["rms"] == pytest.approx(math.sqrt(np.mean(series ** 2)), rel=1e-12)
    assert summary["body.a"]["peak"] == pytest.approx(np.abs(series).max(), rel=1e-15)
    assert summary["left.tire.force"]["static_load"] > 0


def test_bad_arguments_are_errors():
    for args, message in [
        (["--road", "iso8608:Z"], "unknown ISO 8608 class"),
        (["--road", "gravel"], "expected iso8608:CLASS"),
        (["--road", "file:/no/such/road.csv"], "/no/such/road.csv"),
        (["--set", "nosuch=1"], "neither QuarterCar2DOF nor the road has a variable"),
        (["--set", "iso8608.class=9"], "iso8608.class = 9 is not one of 1 to 8"),
        (["--speed=-3"], "the car drives forward along the road, so a speed is a positive number"),
    ]:
        done = cli.run("simulate", "QuarterCar2DOF", "--duration", 0.1, *args)
        assert done.returncode != 0 and message in done.stderr, (args, done.stderr)


def test_ctrl_c_stops_cleanly_and_keeps_what_was_written(tmp_path):
    out = tmp_path / "long.csv"
    process = subprocess.Popen([str(cli.BINARY), "simulate", "QuarterCar2DOF", "--duration", "100000", "--out", str(out)],
                               cwd=cli.ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    # Wait for rows, not for a time: the run has started writing.
    while not (out.exists() and out.stat().st_size > 100_000):
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    stdout, stderr = process.communicate(timeout=60)
    assert process.returncode == 0, stderr
    assert "stopped by Ctrl-C" in stdout
    with open(out) as file:
        rows = list(csv.reader(file))
    # Every row whole, times in order, and the summary counted the same steps.
    assert all(len(r) == len(rows[0]) for r in rows)
    times = np.array([float(r[0]) for r in rows[1:]])
    assert (np.diff(times) > 0).all()
    steps = int(stdout.split(" in ")[1].split(" steps")[0])
    assert len(rows) - 1 == steps + 1


def _road_file(path, scale):
    """A 200 m two-track profile sampled every 0.1 m, its roughness of a class C-D road, its
    elevations multiplied by `scale` (1000: the same road written in mm)."""
    rng = np.random.default_rng(1)
    x = np.arange(0.0, 200.0, 0.1)
    z = np.cumsum(rng.normal(0.0, 0.002, len(x)))
    z -= np.linspace(z[0], z[-1], len(x))
    path.write_text("distance,left,right\n" + "\n".join(f"{a:.2f},{scale * b:.12e},{scale * b:.12e}" for a, b in zip(x, z)))
    return path


def test_simulate_refuses_runs_it_would_summarize_wrongly(tmp_path):
    """Each case once printed plausible numbers: a road file shorter than the run (level
    beyond its end), a settle that leaves no time, a step longer than the run; each is now a
    refusal that says what to change."""
    road = f"file:{_road_file(tmp_path / 'road.csv', 1.0)}"
    cases = [
        (["--road", road, "--speed", "10", "--duration", 20], "the profile ends at 199.9 m, but the front wheels reach 200 m"),
        (["--road", road, "--speed", "10", "--duration", 20], "give --duration 19.99 or less"),
        (["--duration", 2, "--settle", 2], "--settle 2 s leaves nothing of the 2 s run"),
        (["--duration", 2, "--settle=-1"], "0 or more"),
        (["--duration", 0.5, "--step", 1], "--step 1 s is longer than --duration 0.5 s"),
    ]
    for args, message in cases:
        done = cli.run("simulate", "QuarterCar2DOF", *args)
        assert done.returncode != 0 and message in done.stderr, (args, done.stderr)
    assert cli.run("simulate", "QuarterCar2DOF", "--road", road, "--speed", "10", "--duration", 19.99).returncode == 0


def test_simulate_warns_of_a_road_file_in_millimetres(tmp_path):
    """The same profile in m and in mm: only the second is steeper than any road ISO 8608
    classes, and simulate says so (in the JSON too) while running it as given."""
    runs = {}
    for scale in [1.0, 1000.0]:
        road = f"file:{_road_file(tmp_path / f'road{scale:g}.csv', scale)}"
        done = cli.run("simulate", "QuarterCar2DOF", "--road", road, "--speed", "10", "--duration", 5, "--json")
        assert done.returncode == 0, done.stderr
        runs[scale] = (done.stderr, json.loads(done.stdout))
    assert "are they in mm" not in runs[1.0][0] and runs[1.0][1]["warnings"] == []
    assert "are they in mm" in runs[1000.0][0] and "are they in mm" in runs[1000.0][1]["warnings"][0]
    # Linear: the same run, 1000 times larger.
    ratio = runs[1000.0][1]["summary"]["body.a"]["rms"] / runs[1.0][1]["summary"]["body.a"]["rms"]
    assert ratio == pytest.approx(1000.0, rel=1e-9)


def test_a_setting_of_the_wrong_type_names_what_to_give():
    """--set seed=2.5 on the road's Integer seed, and a word for a Real parameter."""
    for setting, message in [("seed=2.5", 'seed is an Integer variable: give a whole number, not "2.5"'),
                             ("body.mass=heavy", 'body.mass is a Real variable: give a number, not "heavy"')]:
        done = cli.run("simulate", "QuarterCar2DOF", "--duration", 0.1, "--set", setting)
        assert done.returncode != 0 and message in done.stderr, (setting, done.stderr)


def _pickup(path):
    """FullCar's model file made a pickup: 1.6 m between its tracks (lateral positions from its
    left and right distances of 0.8 m) and 3.2 m between its axles."""
    text = (cli.ROOT / "crates/core/src/models/FullCar.toml").read_text().replace('name = "FullCar"', 'name = "Pickup"')
    for name, value in [("left.distance", 0.8), ("right.distance", 0.8), ("front.distance", 1.5), ("rear.distance", 1.7)]:
        at = text.index(f'name = "{name}"')
        start = text.index("default = ", at)
        text = text[:start] + f"default = {value}" + text[text.index("\n", start):]
    path.write_text(text)
    return path


def test_the_road_unit_takes_the_cars_track_width_and_wheelbase(tmp_path):
    """The Road unit runs on the car's own geometry, and simulate's header and JSON say what
    road it was: profile, class, seed, coherence, track width, wheelbase."""
    pickup = _pickup(tmp_path / "pickup.toml")
    done = cli.run("simulate", "--model", pickup, "--road", "iso8608:D", "--speed", 15, "--duration", 1)
    assert done.returncode == 0, done.stderr
    assert "road: ISO 8608 class D random, seed 1, isotropic tracks; track width 1.6 m, wheelbase 3.2 m" in done.stdout
    road = cli.json_of("simulate", "--model", pickup, "--road", "iso8608:D", "--speed", 15, "--duration", 1, "--set", "seed=7")["road_unit"]
    assert road == {"profile": "iso8608", "class": "D", "Gd0": None, "seed": 7, "tracks": "isotropic",
                    "track_width": 1.6, "wheelbase": 3.2, "file": None}
    # A --set of the road's own geometry still wins.
    road = cli.json_of("simulate", "--model", pickup, "--duration", 1, "--set", "track=1.7")["road_unit"]
    assert road["track_width"] == 1.7


def test_ride_on_an_isotropic_surface_takes_the_cars_track_width(tmp_path):
    """`ride --tracks isotropic` puts the tracks the car's width apart unless told otherwise,
    and is ride's default, as it is simulate's: the header says so."""
    pickup = _pickup(tmp_path / "pickup.toml")
    ride = lambda *extra: cli.json_of("ride", "--model", pickup, "--road-class", "C", "--speed", 20, "--tracks", "isotropic", *extra)
    own, told, default = ride(), ride("--track-width", 1.6), ride("--track-width", 1.45)
    assert own["metrics"] == told["metrics"]
    assert own["metrics"]["body.rollAcc"]["rms"] != default["metrics"]["body.rollAcc"]["rms"]
    bare = cli.run("ride", "--model", pickup, "--road-class", "C", "--speed", 20)
    assert bare.returncode == 0, bare.stderr
    assert bare.stdout.splitlines()[0].endswith("tracks 1.6 m apart on an isotropic surface"), bare.stdout
    as_json = cli.json_of("ride", "--model", pickup, "--road-class", "C", "--speed", 20)
    assert (as_json["tracks"], as_json["track_width"], as_json["metrics"]) == ("isotropic", 1.6, own["metrics"])


def _csv_columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def test_the_summary_covers_every_acceleration_the_model_has(tmp_path):
    """Every vertical acceleration a person may sit on (the body's, every body point's) has RMS,
    Wk RMS, peak and VDV; pitch, roll and wheel accelerations have RMS and peak: each equal to
    the statistics of its column of the run's own CSV."""
    out = tmp_path / "run.csv"
    done = cli.json_of("simulate", "FullCar", "--duration", 2, "--out", out)
    summary = done["summary"]
    header, rows = _csv_columns(out)
    points = [n for n in header if n.endswith(".body.a") or n == "driver.a"]
    assert points, header
    for name in ["body.a", *points]:
        assert set(summary[name]) == {"rms", "rms_wk", "peak", "vdv"}, name
    for name in ["body.pitchAcc", "body.rollAcc", "front.left.wheel.a"]:
        assert set(summary[name]) == {"rms", "peak"}, name
    for name in ["body.a", *points, "body.pitchAcc", "body.rollAcc", "front.left.wheel.a"]:
        column = rows[:, header.index(name)]
        # The CSV holds each value in its shortest exact form: the numbers the summary saw.
        assert summary[name]["rms"] == pytest.approx(np.sqrt(np.mean(column ** 2)), rel=1e-13), name
        assert summary[name]["peak"] == pytest.approx(np.abs(column).max(), rel=1e-15), name
    text = cli.run("simulate", "FullCar", "--duration", 2).stdout
    assert "body.pitchAcc (rad/s2)" in text and "front.left.body.a (m/s2)" in text


def test_a_point_on_the_body_has_the_bodys_exposure(tmp_path):
    """A point whose geometry is the body's bounce alone is the body's acceleration: its Wk RMS
    and VDV are the body's to the last digit (one filter each, the same samples)."""
    text = (cli.ROOT / "crates/core/src/models/QuarterCar2DOF.toml").read_text()
    model = tmp_path / "point.toml"
    model.write_text(text.replace('name = "QuarterCar2DOF"', 'name = "WithPoint"')
                     + '\n[[points]]\nname = "seat"\ngeometry = { "body.z" = 1 }\n')
    summary = cli.json_of("simulate", "--model", model, "--duration", 3)["summary"]
    assert summary["seat.a"] == summary["body.a"]


def test_outputs_choose_the_csv_columns_and_every_thins_its_rows(tmp_path):
    full, chosen = tmp_path / "full.csv", tmp_path / "chosen.csv"
    assert cli.run("simulate", "QuarterCar2DOF", "--duration", 1, "--out", full).returncode == 0
    done = cli.run("simulate", "QuarterCar2DOF", "--duration", 1, "--out", chosen, "--outputs", "body.a,front.left.z", "--every", 10)
    assert done.returncode == 0, done.stderr
    header, rows = _csv_columns(full)
    chosen_header, chosen_rows = _csv_columns(chosen)
    assert chosen_header == ["time", "body.a", "road.front.left.z"]
    expected = rows[::10][:, [header.index(n) for n in chosen_header]]
    assert np.array_equal(chosen_rows, expected)
    done = cli.run("simulate", "QuarterCar2DOF", "--duration", 1, "--out", chosen, "--every", 0)
    assert done.returncode != 0 and "--every 0 writes no row" in done.stderr


def test_a_model_without_a_body_simulates(tmp_path):
    """The figure's default outputs are those the model has: a car whose top mass is not called
    body runs, its own bounce in the summary."""
    text = (cli.ROOT / "crates/core/src/models/QuarterCar2DOF.toml").read_text()
    model = tmp_path / "chassis.toml"
    model.write_text(text.replace('name = "QuarterCar2DOF"', 'name = "Chassis"').replace('"body', '"chassis'))
    summary = cli.json_of("simulate", "--model", model, "--duration", 1, "--plot", tmp_path / "f.svg")["summary"]
    assert set(summary["chassis.a"]) == {"rms", "rms_wk", "peak", "vdv"} and "body.a" not in summary
