"""Road.fmu through fmpy: the ISO 8608 spectrum and the isotropic-surface coherence of the
synthesized tracks (Welch estimates against Gd(n) and x K1(x), within the estimates' own
statistical bounds), the wheelbase delay, velocities that are the exact derivative of the
elevations, output derivatives, measured profiles (CSV, and OpenCRG files written and evaluated
by pyopencrg), and bad parameters refused with a message."""

import math

import numpy as np
import pytest
import scipy.signal
import scipy.special
from fmpy.fmi2 import FMU2Slave

import fmus

N0 = 0.1
CLASS_C = 256e-6
SPACING = 0.01
WHEELS = ["front.left", "front.right", "rear.left", "rear.right"]


class Road:
    """One Co-Simulation instance of Road.fmu with typed access by name."""

    def __init__(self, **values):
        path = fmus.path("Road")
        md = fmus.description(path)
        self.variables = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmus.unzipped(path), modelIdentifier="Road", instanceName="road")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.set(**values)

    def set(self, **values):
        for name, value in values.items():
            v = self.variables[name]
            if v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [value])
            elif v.type == "String":
                self.fmu.setString([v.valueReference], [value])
            else:
                self.fmu.setReal([v.valueReference], [value])

    def get(self, names):
        return np.array(self.fmu.getReal([self.variables[n].valueReference for n in names]))

    def initialize(self):
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def run(self, names, h, steps):
        """The named outputs at 0, h, ..., steps h."""
        rows = [self.get(names)]
        for k in range(steps):
            self.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
            rows.append(self.get(names))
        return np.array(rows)


def sampled(tracks, n_samples, **values):
    """Left and right front profiles at every grid point (one sample per step)."""
    road = Road(**{"vehicle.speed": SPACING, "tracks": tracks, **values})
    road.initialize()
    rows = road.run(["front.left.z", "front.right.z"], 1.0, n_samples - 1)
    return rows[:, 0], rows[:, 1]


SEGMENT = 16384


def welch(x, y=None):
    """One-sided (cross) spectral density per cycle/m from non-overlapping Hann segments."""
    kw = dict(fs=1 / SPACING, window="hann", nperseg=SEGMENT, noverlap=0, detrend=False)
    return scipy.signal.welch(x, **kw) if y is None else scipy.signal.csd(x, y, **kw)


def bin_correlation():
    """1 + 2 Σ c_m²: how much the correlation of neighbouring Hann-window bins widens the
    variance of a mean over many bins (c_m: correlation of DFT ordinates m bins apart)."""
    w2 = np.hanning(SEGMENT + 1)[:-1] ** 2
    j = np.arange(SEGMENT)
    c = [abs(np.sum(w2 * np.exp(-2j * np.pi * m * j / SEGMENT))) / w2.sum() for m in range(1, 6)]
    return 1 + 2 * sum(ck ** 2 for ck in c)


OCTAVES = [(0.05, 0.1), (0.1, 0.2), (0.2, 0.4), (0.4, 0.8), (0.8, 1.6), (1.6, 2.6)]


@pytest.fixture(scope="module")
def isotropic_road():
    return sampled(3, 1 << 18)


def test_welch_psd_matches_gd_over_the_band(isotropic_road):
    segments = len(isotropic_road[0]) // SEGMENT
    inflation = bin_correlation()
    for track in isotropic_road:
        n, psd = welch(track)
        n, psd = n[1:], psd[1:]
        gd = CLASS_C * (n / N0) ** -2.0
        for lo, hi in OCTAVES:
            band = (n >= lo) & (n < hi)
            ratio = np.mean(psd[band] / gd[band])
            # Each bin: a mean over the segments of χ²₂/2 ordinates, relative variance
            # 1/segments; the mean over the octave's bins, widened by their correlation. The
            # samples are the grid points themselves, so the interpolation adds nothing.
            se = math.sqrt(inflation / (segments * band.sum()))
            assert abs(ratio - 1) <= 4.5 * se, f"{lo}-{hi} cycles/m: {ratio:.4f} (± {se:.4f})"


def test_tracks_have_the_coherence_of_an_isotropic_surface(isotropic_road):
    left, right = isotropic_road
    segments = len(left) // SEGMENT
    n, cross = welch(left, right)
    _, auto = welch(left)
    inflation = bin_correlation()
    x = 2 * np.pi * n * 1.45
    with np.errstate(invalid="ignore"):
        rho = x * scipy.special.kv(1, x)  # waviness 2 (Kamash and Robson 1978)
    for lo, hi in [(0.02, 0.05), (0.05, 0.1), (0.1, 0.2), (0.2, 0.4), (0.4, 0.8)]:
        band = (n >= lo) & (n < hi)
        estimate = np.mean(np.real(cross[band]) / auto[band])
        # The regression of one complex Gaussian on another: each part of the coefficient has
        # variance (1 - ρ²) / (2 K) over K segments.
        se = math.sqrt(inflation * np.mean(1 - rho[band] ** 2) / (2 * segments * band.sum()))
        assert abs(estimate - np.mean(rho[band])) <= 4.5 * se, f"{lo}-{hi}: {estimate:.4f} vs {np.mean(rho[band]):.4f} ± {se:.4f}"


def test_identical_and_independent_tracks():
    left, right = sampled(1, 1 << 12)
    assert np.array_equal(left, right)
    left2, right2 = sampled(2, 1 << 12)
    # The left track does not depend on what the right one does.
    assert np.array_equal(left, left2)
    assert not np.array_equal(left2, right2)


def test_same_seed_same_road_other_seed_other_road():
    a, _ = sampled(3, 1 << 10)
    b, _ = sampled(3, 1 << 10)
    c, _ = sampled(3, 1 << 10, seed=2)
    assert np.array_equal(a, b) and not np.array_equal(a, c)


@pytest.mark.parametrize("profile", [1, 2, 3])
def test_rear_wheels_see_the_front_profile_a_wheelbase_later(profile):
    h, delay_steps, speed = 0.001, 250, 50 / 3.6
    road = Road(**{"profile": profile, "vehicle.speed": speed, "wheelbase": delay_steps * speed * h, "bump.distance": 3.0,
                   "start.distance": 2.0})
    road.initialize()
    rows = road.run([f"{w}.{s}" for w in WHEELS for s in "zv"] + ["distance"], h, 2000)
    front, rear = rows[:-delay_steps, :4], rows[delay_steps:, 4:8]
    assert np.abs(front).max() > 0
    # Velocities jump where the slope does (the random road's samples, the bump's ends); there
    # roundoff of the distance may pick either side, so they are compared away from them.
    s = rows[:-delay_steps, 8]
    if profile == 2:
        away = np.abs(np.remainder(s / SPACING + 0.5, 1.0) - 0.5) > 1e-6
    else:
        away = (np.abs(s - 3.0) > 1e-9) & (np.abs(s - 3.5) > 1e-9)
    assert away.sum() > 1500
    for column in range(4):
        compared = slice(None) if column % 2 == 0 else away
        assert np.abs(rear[compared, column] - front[compared, column]).max() <= 1e-12 * np.abs(front).max()


def test_velocity_is_the_time_derivative_of_the_elevation():
    # Random road: linear between samples, so over a step inside one segment z moves by v h.
    speed, h = 12.5, 1e-4
    road = Road(**{"vehicle.speed": speed})
    road.initialize()
    z, v, s = road.run(["front.left.z", "front.left.v", "distance"], h, 4000).T
    segment = np.floor(s / SPACING)
    near = np.abs(np.remainder(s / SPACING + 0.5, 1.0) - 0.5) < 1e-6
    inside = (segment[:-1] == segment[1:]) & ~near[:-1] & ~near[1:]
    assert inside.sum() > 2000
    assert np.abs(np.diff(z)[inside] - v[:-1][inside] * h).max() <= 1e-9 * np.abs(v).max() * h
    # Harmonic road: central differences, within their truncation h² |z'''| / 6.
    amplitude, wavelength = 0.01, 6.0
    road = Road(**{"profile": 1, "vehicle.speed": speed})
    road.initialize()
    z, v = road.run(["front.left.z", "front.left.v"], h, 2000).T
    omega = 2 * np.pi * speed / wavelength
    bound = h ** 2 * amplitude * omega ** 3 / 6 + 1e-12
    assert np.abs((z[2:] - z[:-2]) / (2 * h) - v[1:-1]).max() <= bound


def test_output_derivatives_are_exact_for_the_harmonic_road():
    speed, acceleration, amplitude, wavelength, s0 = 10.0, 2.0, 0.01, 6.0, 1.3
    road = Road(**{"profile": 1, "vehicle.speed": speed, "start.distance": s0})
    road.initialize()
    vr = {n: road.variables[n].valueReference for n in ["front.left.z", "front.left.v"]}
    road.fmu.setRealInputDerivatives([road.variables["vehicle.speed"].valueReference], [1], [acceleration])
    k = 2 * np.pi / wavelength
    sin, cos = np.sin(k * s0), np.cos(k * s0)
    # z = A sin(k s(t)), s' = V, s'' = a.
    z1 = amplitude * k * cos * speed
    z2 = -amplitude * k ** 2 * sin * speed ** 2 + amplitude * k * cos * acceleration
    z3 = -amplitude * k ** 3 * cos * speed ** 3 - 3 * amplitude * k ** 2 * sin * speed * acceleration
    np.testing.assert_allclose(road.fmu.getRealOutputDerivatives([vr["front.left.z"]] * 2, [1, 2]), [z1, z2], rtol=1e-12)
    np.testing.assert_allclose(road.fmu.getRealOutputDerivatives([vr["front.left.v"]] * 2, [1, 2]), [z2, z3], rtol=1e-12)
    # The step follows the speed's slope: s = s0 + V h + a h² / 2.
    road.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.5)
    assert road.get(["distance"])[0] == pytest.approx(s0 + speed * 0.5 + acceleration * 0.125, rel=1e-15)


def test_bump_is_a_half_sine():
    road = Road(**{"profile": 3, "vehicle.speed": 1.0, "wheelbase": 0.0})
    road.initialize()
    z = road.run(["front.left.z", "front.right.z"], 0.01, 1200)
    s = np.arange(len(z)) * 0.01
    on = (s >= 10) & (s <= 10.5)
    np.testing.assert_allclose(z[:, 0], np.where(on, 0.08 * np.sin(np.pi * (s - 10) / 0.5), 0.0), atol=1e-12)
    np.testing.assert_array_equal(z[:, 0], z[:, 1])


def csv_road(tmp_path, text, name="road.csv"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_csv_profile_is_linear_between_rows_and_level_beyond(tmp_path):
    file = csv_road(tmp_path, "distance,left,right\n# a comment\n0,0,0.01\n1,0.02,0.01\n3,0.0,-0.02\n")
    road = Road(**{"profile": 4, "file": file, "vehicle.speed": 1.0, "wheelbase": 0.0})
    road.initialize()
    rows = road.run(["front.left.z", "front.left.v", "front.right.z"], 0.25, 16)
    s = np.arange(17) * 0.25
    np.testing.assert_allclose(rows[:, 0], np.interp(s, [0, 1, 3], [0, 0.02, 0.0]), atol=1e-15)
    np.testing.assert_allclose(rows[:, 2], np.interp(s, [0, 1, 3], [0.01, 0.01, -0.02]), atol=1e-15)
    # The slope of the segment ahead; level beyond the last row.
    np.testing.assert_allclose(rows[:, 1], np.where(s < 1, 0.02, np.where(s < 3, -0.01, 0.0)), atol=1e-15)


@pytest.mark.parametrize("fmt", ["LDFI", "LRFI"])
def test_opencrg_text_files_match_pyopencrg(tmp_path, fmt):
    import pyopencrg

    def surface(u, v):
        return 0.01 * np.sin(u) + 0.002 * v + 0.001 * u * v

    path = str(tmp_path / f"road.{fmt}.crg")
    pyopencrg.generate.from_function(surface, length=20.0, width=3.0, u_inc=0.1, v_inc=0.5).save(path, fmt=fmt)
    oracle = pyopencrg.read(path)
    track = 1.3
    road = Road(**{"profile": 4, "file": path, "vehicle.speed": 1.0, "wheelbase": 0.0, "track": track})
    road.initialize()
    rows = road.run(["front.left.z", "front.right.z"], 0.037, 500)
    u = np.arange(501) * 0.037
    # Both interpolate the same grid bilinearly. The FMU's distance is a sum of 500 steps: its
    # roundoff, at most 500 ε u, times the largest slope (0.012) bounds the difference.
    bound = 500 * np.finfo(float).eps * u[-1] * 0.012 + 4 * np.finfo(float).eps * 0.03
    for column, v in [(0, track / 2), (1, -track / 2)]:
        expected = oracle.uv_to_z(u, np.full_like(u, v))
        assert np.abs(rows[:, column] - expected).max() <= bound


@pytest.fixture
def logged_road():
    """A road instance whose log messages are kept."""
    messages = []
    fmu, vr = fmus.instantiate_logged("Road", messages)
    fmu.setupExperiment(startTime=0.0)
    yield fmu, vr, messages
    fmu.freeInstance()


def test_negative_speed_unknown_class_and_bad_band_are_errors(logged_road):
    fmu, vr, messages = logged_road
    with pytest.raises(Exception):
        fmu.setReal([vr["vehicle.speed"]], [-1.0])
    assert "vehicle.speed = -1 is not physical" in messages[-1]
    with pytest.raises(Exception):
        fmu.setInteger([vr["iso8608.class"]], [9])
    assert "iso8608.class = 9 is not one of 1 to 8" in messages[-1]
    with pytest.raises(Exception):
        fmu.setInteger([vr["profile"]], [7])
    assert "profile = 7" in messages[-1]
    fmu.setReal([vr["iso8608.nMin"]], [3.0])
    fmu.enterInitializationMode()
    with pytest.raises(Exception):
        fmu.exitInitializationMode()
    assert "iso8608.nMin = 3 must be below iso8608.nMax = 2.83" in messages[-1]


def test_missing_and_malformed_files_are_errors_with_the_line(logged_road, tmp_path):
    fmu, vr, messages = logged_road
    with pytest.raises(Exception):
        fmu.setString([vr["file"]], ["no-such-road.csv"])
    assert "no-such-road.csv" in messages[-1]
    bad = csv_road(tmp_path, "distance,left\n0,0\n1,0.01\n2,oops\n")
    with pytest.raises(Exception):
        fmu.setString([vr["file"]], [bad])
    assert f"{bad}:4:" in messages[-1] and "oops" in messages[-1]
    falling = csv_road(tmp_path, "0,0\n1,0.01\n0.5,0\n", "falling.csv")
    with pytest.raises(Exception):
        fmu.setString([vr["file"]], [falling])
    assert f"{falling}:3:" in messages[-1] and "distances must rise" in messages[-1]
    crg = tmp_path / "binary.crg"
    crg.write_text("$ROAD_CRG\nREFERENCE_LINE_INCREMENT = 0.1\n$\n$KD_Definition\n#:KRBI\nD:long section 1,m\n$\n$$$$\n")
    with pytest.raises(Exception):
        fmu.setString([vr["file"]], [str(crg)])
    assert f"{crg}:5:" in messages[-1] and "KRBI" in messages[-1]
    # None of it was taken: a measured profile still lacks its file.
    fmu.setInteger([vr["profile"]], [4])
    fmu.enterInitializationMode()
    with pytest.raises(Exception):
        fmu.exitInitializationMode()
    assert "profile = 4 (measured) needs a file" in messages[-1]
