"""Independent oracle: reads the same model files as the FMUs (TOML, with tomllib, from each
packaged FMU's resources/model.toml) and assembles M, C, K, the road and output matrices itself,
from the interface contract (shared/spec/fmu-interface.md), in numpy. Nothing here comes from
the project's Rust code: the model-file format is read and its expressions evaluated here.

The list of models is the list of packaged car FMUs (fmus.UNITS): the shipped ones and the
examples; each has its reference data (thesis matrices, published frequencies) in
tests/reference/<name>.toml, checked by test_reference.py."""

import ast
import re
import tomllib

import numpy as np
import scipy.linalg
import scipy.special

import fmus

# Car units are ride models; other units name themselves with a top-level `unit` key.
MODELS = [name for name in fmus.UNITS if "unit" not in tomllib.loads(fmus.resource(name))]
SHIPPED = [name for name in MODELS if name in fmus.SHIPPED]
# The shipped units that are not cars (the road, the controller).
OTHER_UNITS = [name for name in fmus.SHIPPED if name not in MODELS]

_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_.]*(?:\[[0-9]+\])?")
OPERATORS = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b,
             ast.Mult: lambda a, b: a * b, ast.Div: lambda a, b: a / b}


def evaluate(expression, p):
    """A model-file expression (a number, or arithmetic over parameter names) at parameters p."""
    if not isinstance(expression, str):
        return float(expression)
    names = {}

    def placeholder(match):
        names[f"_{len(names)}"] = p[match.group(0)]
        return f"_{len(names) - 1}"

    tree = ast.parse(_NAME.sub(placeholder, expression), mode="eval")

    def value(node):
        if isinstance(node, ast.Expression):
            return value(node.body)
        if isinstance(node, ast.Constant):
            return float(node.value)
        if isinstance(node, ast.Name):
            return names[node.id]
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            return -value(node.operand) if isinstance(node.op, ast.USub) else value(node.operand)
        if isinstance(node, ast.BinOp) and type(node.op) in OPERATORS:
            return OPERATORS[type(node.op)](value(node.left), value(node.right))
        raise ValueError(f"not a model-file expression: {expression}")

    return value(tree)


class File:
    """A model file as the format defines it: coordinates, parameters with defaults, roads,
    elements and points, and the names the FMU gives its variables."""

    SUFFIXES = {"bounce": ("z", "v", "a"), "pitch": ("pitch", "pitchRate", "pitchAcc"),
                "roll": ("roll", "rollRate", "rollAcc")}
    INERTIA = {"bounce": "mass", "pitch": "pitchInertia", "roll": "rollInertia"}

    def __init__(self, text):
        d = tomllib.loads(text)
        self.name = d["name"]
        self.coordinates = []   # (displacement, velocity, acceleration names), inertia parameter
        self.defaults = {}
        for c in d.get("coordinates", []):
            names = tuple(f"{c['body']}.{s}" for s in self.SUFFIXES[c["motion"]])
            inertia = c["inertia"].get("name", f"{c['body']}.{self.INERTIA[c['motion']]}")
            self.defaults[inertia] = float(c["inertia"]["default"])
            self.coordinates.append((names, inertia))
        for p in d.get("parameters", []):
            self.defaults[p["name"]] = float(p["default"])
        self.elements = []      # name, kind, geometry {coordinate: expression}, road
        self.linear = True
        for e in d.get("elements", []):
            # An anti-roll bar has no damper, a bump stop none unless it declares one.
            undamped = e["kind"] == "anti-roll" or (e["kind"] == "bumpstop" and "damping" not in e)
            law = {"stiffness": e["stiffness"]} | ({} if undamped else {"damping": e.get("damping", 0.0)})
            for part, value in law.items():
                self.characteristic(e, part, value)
            self.linear &= e["kind"] != "bumpstop" and not e.get("liftoff", False) and not any(isinstance(v, dict) for v in law.values())
            self.elements.append((e["name"], e["kind"], e["geometry"], e.get("road")))
        rayleigh = d.get("rayleigh", {})
        self.defaults["rayleigh.alpha"] = float(rayleigh.get("alpha", 0.0))
        self.defaults["rayleigh.beta"] = float(rayleigh.get("beta", 0.0))
        self.roads = [(r["name"], r.get("track", ""), r.get("position", 0.0)) for r in d.get("roads", [])]
        self.lateral = {r.get("track", ""): r["lateral"] for r in reversed(d.get("roads", [])) if "lateral" in r}
        self.points = [(q["name"], q["geometry"]) for q in d.get("points", [])]

    def characteristic(self, element, part, value):
        """A number's default; of a characteristic, none (the format's linearization is not a
        parameter), but a table's forces are parameters `<name>.<part>.force[k]`, numbered by
        position, the origin not among them, and a bump stop's clearance one too."""
        if element["kind"] == "bumpstop":
            self.defaults[f"{element['name']}.clearance"] = float(element["clearance"])
        if isinstance(value, dict):
            if "force" in value:
                self.table(element, part, value)
            return
        self.defaults[f"{element['name']}.{part}"] = float(value)

    def table(self, element, part, value):
        xs = [float(x) for x in value.get("velocity", value.get("extension"))]
        for k, (x, f) in enumerate(zip(xs, value["force"]), start=1):
            if x != 0.0:
                self.defaults[f"{element['name']}.{part}.force[{k}]"] = float(f)

    def actuated(self):
        """The suspensions, each with an actuator force input and a damper-velocity output."""
        return [name for name, kind, _, _ in self.elements if kind == "suspension"]

    def inputs(self):
        """Road elevation and velocity wheel by wheel, then the actuator forces."""
        return [f"{r}.{s}" for r, _, _ in self.roads for s in ("z", "v")] + [f"{e}.force" for e in self.actuated()]


_files = {}


def file(model):
    if model not in _files:
        _files[model] = File(fmus.resource(model))
    return _files[model]


# The linear car units: the ones the oracle's state space is the model itself of (a nonlinear
# one's is its linearization at the static position; tests/python/test_nonlinear.py has its own).
LINEAR = [name for name in MODELS if file(name).linear]


def parameters(model, **overrides):
    p = dict(file(model).defaults)
    for name, value in overrides.items():
        assert name in p, name
        p[name] = value
    return p


def coordinates(model):
    return [names for names, _ in file(model).coordinates]


def inputs(model):
    return file(model).inputs()


def track_width(model, p):
    """The distance from the first track's roads to the second's, from their lateral positions."""
    lateral = file(model).lateral
    first, second = dict.fromkeys(t for _, t, _ in file(model).roads)
    return evaluate(lateral[first], p) - evaluate(lateral[second], p)


def road_elements(model):
    """The elements that rest on a road, in road order (tires; the 1-DOF car's suspension)."""
    f = file(model)
    return [next(e[0] for e in f.elements if e[3] == r) for r, _, _ in f.roads]


class Model:
    """M q'' + C q' + K q = Kr z_road + Cr v_road, and the outputs, for one parameter set."""

    def __init__(self, model, p):
        f = file(model)
        self.model, self.p = model, p
        self.n = len(f.coordinates)
        self.roads = len(f.roads)
        self.input_names = f.inputs()
        index = {names[0]: i for i, (names, _) in enumerate(f.coordinates)}
        # Parameters given as mpmath numbers (the stress test's 40-digit reference) give exact
        # object arrays throughout.
        dtype = float if all(isinstance(v, float) for v in p.values()) else object

        def vector(geometry):
            g = np.zeros(self.n, dtype=dtype)
            for coordinate, expression in geometry.items():
                g[index[coordinate]] += evaluate(expression, p)
            return g

        M = np.diag(np.array([p[inertia] for _, inertia in f.coordinates], dtype=dtype))
        K, C = np.zeros((self.n, self.n), dtype=dtype), np.zeros((self.n, self.n), dtype=dtype)
        Kr, Cr = np.zeros((self.n, self.roads), dtype=dtype), np.zeros((self.n, self.roads), dtype=dtype)
        road_index = {r: j for j, (r, _, _) in enumerate(f.roads)}
        beta = p["rayleigh.beta"]
        # name: (geometry g over q, road index or None, stiffness, effective damping c + beta k)
        self.elements = {}
        for name, kind, geometry, road in f.elements:
            g = vector(geometry)
            k = p[f"{name}.stiffness"]
            c = (p[f"{name}.damping"] if kind != "anti-roll" else 0 * k) + beta * k
            K += k * np.outer(g, g)
            C += c * np.outer(g, g)
            j = road_index[road] if road is not None else None
            if j is not None:
                Kr[:, j] += k * g
                Cr[:, j] += c * g
            self.elements[name] = (g, j, k, c, kind)
        self.points = {name: vector(geometry) for name, geometry in f.points}
        self.M, self.K = M, K
        self.C = C + p["rayleigh.alpha"] * M
        self.Kr, self.Cr = Kr, Cr

    def state_space(self):
        """A, B with x = [q, q'] and u = [z1, v1, z2, v2, ..., F1, F2, ...]: an actuator's force F
        acts along its suspension's g. Parameters given as mpmath numbers give exact object
        arrays (M is diagonal, so no inverse is needed)."""
        n, r = self.n, self.roads
        Minv = np.diag(1 / np.diag(self.M))
        A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ self.K, -Minv @ self.C]])
        B = np.zeros((2 * n, len(self.input_names)), dtype=A.dtype)
        B[n:, 0:2 * r:2] = Minv @ self.Kr
        B[n:, 1:2 * r:2] = Minv @ self.Cr
        for k, name in enumerate(file(self.model).actuated()):
            B[n:, 2 * r + k] = Minv @ self.elements[name][0]
        return A, B

    def road_vector(self, z, v):
        """An input vector with every road at elevation z and velocity v, no actuator force."""
        u = np.zeros(len(self.input_names), dtype=np.result_type(z, v))
        u[0:2 * self.roads:2], u[1:2 * self.roads:2] = z, v
        return u

    def output_matrices(self, names):
        """Rows of C and D for the named outputs."""
        A, B = self.state_space()
        n, m = self.n, len(self.input_names)
        Crows, Drows = [], []
        for name in names:
            c, d = np.zeros(2 * n, dtype=A.dtype), np.zeros(m, dtype=A.dtype)
            found = False
            for i, (z, v, acc) in enumerate(coordinates(self.model)):
                if name == z:
                    c[i], found = 1.0, True
                elif name == v:
                    c[n + i], found = 1.0, True
                elif name == acc:
                    c, d, found = A[n + i].copy(), B[n + i].copy(), True
            for element, (g, road, k, ceff, kind) in self.elements.items():
                if name == f"{element}.deflection" and kind != "anti-roll":
                    c[:n], found = g, True
                    if road is not None:
                        d[2 * road] = -1.0
                elif name == f"{element}.force" and kind == "tire":
                    c[:n], c[n:], found = -k * g, -ceff * g, True
                    d[2 * road], d[2 * road + 1] = k, ceff
                elif name == f"{element}.velocity" and kind == "suspension":
                    c[n:], found = g, True
                    if road is not None:
                        d[2 * road + 1] = -1.0
            for point, g in self.points.items():
                if name == f"{point}.z":
                    c[:n], found = g, True
                elif name == f"{point}.v":
                    c[n:], found = g, True
                elif name == f"{point}.a":
                    c, d, found = g @ A[n:], g @ B[n:], True
            assert found, name
            Crows.append(c)
            Drows.append(d)
        return np.array(Crows), np.array(Drows)

    def modes(self):
        """Ascending undamped natural frequencies, modal damping ratios, mass-normalized shapes."""
        w2, U = scipy.linalg.eigh(self.K, self.M)
        omega = np.sqrt(w2)
        zeta = np.diag(U.T @ self.C @ U) / (2 * omega)
        return omega, zeta, U

    def discrete(self, h):
        """Zero-order-hold Phi, Gamma by scipy's matrix exponential of the augmented matrix."""
        A, B = self.state_space()
        n2, m = A.shape[0], B.shape[1]
        G = np.zeros((n2 + m, n2 + m))
        G[:n2, :n2], G[:n2, n2:] = A * h, B * h
        E = scipy.linalg.expm(G)
        return E[:n2, :n2], E[:n2, n2:]

    def frequency_response(self, names, omega):
        """Complex output amplitude per unit road amplitude, all wheels in phase:
        z = e^{i w t}, v = i w e^{i w t}."""
        A, B = self.state_space()
        Cy, Dy = self.output_matrices(names)
        u = self.road_vector(1.0 + 0j, 1j * omega)
        x = np.linalg.solve(1j * omega * np.eye(A.shape[0]) - A, B @ u)
        return Cy @ x + Dy @ u


def random_parameters(model, rng):
    """Defaults scaled by factors in [0.5, 2), physical dampers and Rayleigh damping on, and a
    stiffness for every element whose default has none (an anti-roll bar); a table's forces all
    by one factor, so that they stay in order."""
    p, tables = {}, {}
    for name, value in file(model).defaults.items():
        base = value
        if name.endswith("]"):
            table = name.rsplit(".force[", 1)[0]
            p[name] = value * tables.setdefault(table, rng.uniform(0.5, 2.0))
            continue
        if name.endswith(".damping"):
            base = 500.0
        elif name == "rayleigh.alpha":
            base = 0.5
        elif name.endswith(".stiffness") and value == 0.0:
            base = 8000.0
        p[name] = base * rng.uniform(0.5, 2.0)
    return p


def ride(model, p, cls, speed, outputs, f_max=None, coherent=False, f_min=None, weight=None, width=None):
    """RMS of every output on an ISO 8608 road, and the relative error estimate of each:
    white road velocity of intensity q = 2 pi^2 n0^2 Gd v (from f_min up to f_max Hz if given), the
    wheels on a track seeing one profile, each delayed by its distance behind the foremost;
    tracks uncorrelated unless coherent, or, given their distance `width`, two lines on an
    isotropic surface, of coherence gamma = x K1(x) at x = w width / v; every output's static responses to each track's
    elevation must sum to 0 unless f_min is given (else its RMS is infinite). driver.a is the body point 0.4 m ahead and 0.35 m left
    of the centre of gravity (the CLI's default --seat). weight(f), if given, a frequency weighting
    (of f in Hz) whose squared magnitude multiplies every spectrum. The spectrum is integrated by adaptive
    Gauss-Legendre quadrature between the poles' magnitudes and to infinity."""
    m = Model(model, p)
    A, B = m.state_space()
    f = file(model)
    own = {name for z, v, a in coordinates(model) for name in (a,)}
    driver = {k: w for k, w in {"body.a": 1.0, "body.pitchAcc": -0.4, "body.rollAcc": 0.35}.items() if k in own}
    rows = [m.output_matrices(list(driver) if n == "driver.a" else [n]) for n in outputs]
    w_driver = np.array(list(driver.values()))
    Cy = np.array([c.T @ w_driver if n == "driver.a" else c[0] for n, (c, _) in zip(outputs, rows)])
    Dy = np.array([d.T @ w_driver if n == "driver.a" else d[0] for n, (_, d) in zip(outputs, rows)])
    gd = 16e-6 * 4 ** "ABCDEFGH".index(cls)
    q = 2 * np.pi ** 2 * 0.1 ** 2 * gd * speed
    positions = [evaluate(pos, p) for _, _, pos in f.roads]
    delays = [(max(positions) - x) / speed for x in positions]
    tracks = [0 if coherent else sorted({t for _, t, _ in f.roads}).index(t) for _, t, _ in f.roads]

    # Balanced (an exact diagonal similarity of powers of two), the resolvent of a stiff system
    # is solved to roundoff of each coordinate's own scale.
    Ab, T = scipy.linalg.matrix_balance(A, permute=False)
    Bb, Cb = B / np.diag(T)[:, None], Cy * np.diag(T)[None, :]
    # Per unit road velocity, H = (C (s - A)^-1 B_z + D_z) / s + C (s - A)^-1 B_v + D_v, and with
    # (s - A)^-1 / s = A^-1 (s - A)^-1 - A^-1 / s the elevation's part is the static gain
    # (D_z - C A^-1 B_z) / s plus C A^-1 (s - A)^-1 B_z: the gain is 0 for an output with a
    # finite RMS (the caller's to check), and the rest has no 1/s to cancel at low frequency.
    # (Without springs on the road there is no elevation part, and A may be singular.)
    r = 2 * m.roads  # the road inputs come first, the actuator forces after them
    CAb = np.linalg.solve(Ab.T, Cb.T).T if B[:, 0:r:2].any() else np.zeros_like(Cb)
    # The static gain's 1/s is kept: above f_min > 0 it is integrable; from 0, where a track's
    # gains sum to 0, its roads' terms sum to g_j (e^{-iw tau_j} - e^{-iw T}) / (iw) with T the
    # track's last delay, = g_j (T - tau_j) sinc e^{...}: 0 unless the track's wheels are at
    # different delays (a full car's warp and pitch under one track's profile).
    gain = Dy[:, 0:r:2] - CAb @ Bb[:, 0:r:2] if B[:, 0:r:2].any() else np.zeros_like(Dy[:, 0:r:2])
    last = {t: max(d for d, u in zip(delays, tracks) if u == t) for t in set(tracks)}

    def steps(w, j):
        """The elevation's 1/(iw) per road j, e^{-iw tau_j} / (iw), or from 0 its difference with
        the track's last wheel's, in a form without cancellation."""
        if f_min is not None:
            return np.exp(-1j * w * delays[j]) / (1j * w)
        span = last[tracks[j]] - delays[j]
        return np.exp(-1j * w * (delays[j] + last[tracks[j]]) / 2) * span * np.sinc(w * span / (2 * np.pi))

    def spectrum(w):
        """At an array of frequencies: shape (len(w), outputs)."""
        w = np.asarray(w, dtype=float)
        x = np.linalg.solve(1j * w[:, None, None] * np.eye(2 * m.n) - Ab, np.broadcast_to(Bb, (len(w),) + Bb.shape))
        h = CAb @ x[:, :, 0:r:2] + Cb @ x[:, :, 1:r:2] + Dy[:, 1:r:2]
        per_track = [sum(h[:, :, j] * np.exp(-1j * w * delays[j])[:, None] + gain[:, j] * steps(w, j)[:, None]
                         for j in range(m.roads) if tracks[j] == t) for t in sorted(set(tracks))]
        total = sum(np.abs(s) ** 2 for s in per_track)
        if width is not None:
            # x K1(x) is 1 at 0, and beyond x = 700 K1 underflows to 0, as gamma does in doubles.
            x = np.clip(w * width / speed, np.finfo(float).tiny, 700)
            gamma = np.where(w * width / speed > 700, 0.0, x * scipy.special.kv(1, x))
            total = total + 2 * (per_track[0] * per_track[1].conj()).real * gamma[:, None]
        if weight is not None:
            total *= np.abs(weight(w / (2 * np.pi))[:, None]) ** 2
        return total

    poles = np.abs(np.linalg.eigvals(A))
    poles = poles[poles > 0]
    lo, hi = min(poles.min(), 1.0) / 64, 512 * poles.max()
    top = hi if f_max is None else 2 * np.pi * f_max
    breaks = np.unique(np.concatenate([[0.0], np.geomspace(lo, hi, 200), poles]))
    breaks = np.append(breaks[breaks < top], top)
    if f_min is not None:
        breaks = np.insert(breaks[breaks > 2 * np.pi * f_min], 0, 2 * np.pi * f_min)
    variance, error = _adaptive(spectrum, breaks)
    if f_max is None:
        # The tail through w = top / t, t in (0, 1].
        tail, tail_error = _adaptive(lambda t: spectrum(top / t) * (top / t ** 2)[:, None], np.array([0.0, 1.0]))
        variance, error = variance + tail, error + tail_error
    return dict(zip(outputs, np.sqrt(q / np.pi * variance))), dict(zip(outputs, 0.5 * error / variance))


_GAUSS = np.polynomial.legendre.leggauss(15)
_GAUSS_FINE = np.polynomial.legendre.leggauss(30)


def _adaptive(f, breaks, relative=1e-10, panels=20_000):
    """Integral of a vector-valued f (called on arrays of points) over breaks[0]..breaks[-1],
    and its error estimate per component: Gauss-Legendre 15 and 30 points on each panel, and
    the panels that carry the larger half of the summed differences (relative to each
    component's total) halved until that sum is below `relative` or the panels run out. Vectorized over panels,
    since the spectrum of a near-undamped mode needs thousands of them."""
    def rule(a, b):
        centre, half = (a + b) / 2, (b - a) / 2
        coarse = sum(w * f(centre + half * x) for x, w in zip(*_GAUSS)) * half[:, None]
        fine = sum(w * f(centre + half * x) for x, w in zip(*_GAUSS_FINE)) * half[:, None]
        return fine, np.abs(fine - coarse)

    a, b = breaks[:-1], breaks[1:]
    value, difference = rule(a, b)
    while True:
        total = np.abs(value.sum(axis=0))
        error = (difference / np.maximum(total, np.finfo(float).tiny)).max(axis=1)
        if error.sum() <= relative or len(a) > panels:
            return value.sum(axis=0), difference.sum(axis=0)
        order = np.argsort(error)[::-1]
        # At least 64 at a time: a peak the roundoff of a near-undamped pole blurs converges
        # no further, and should reach the panel budget in few passes.
        worst = order[: max(64, np.searchsorted(np.cumsum(error[order]), error.sum() / 2) + 1)]
        keep = np.ones(len(a), dtype=bool)
        keep[worst] = False
        middle = (a[worst] + b[worst]) / 2
        left, right = rule(a[worst], middle), rule(middle, b[worst])
        a, b = np.concatenate([a[keep], a[worst], middle]), np.concatenate([b[keep], middle, b[worst]])
        value = np.concatenate([value[keep], left[0], right[0]])
        difference = np.concatenate([difference[keep], left[1], right[1]])
