"""The stress set (extreme masses, stiffnesses, dampings, step sizes and input magnitudes) and an
exact reference for it: every model's matrices built from the oracle's formulas in 40-digit
mpmath arithmetic from the double parameters, and the one-step response from mpmath's matrix
exponential of the same augmented generator the FMUs discretize. Nothing here comes from the
project's Rust code.

Accuracy is judged per output: its error relative to its own magnitude (RELATIVE); or, where
the problem itself cannot determine it to that, relative to its conditioning: how far the exact
output moves when each datum the FMU is given (parameters, step size, start state, inputs and
slopes), each entry of A and B it builds from them, and each state it stores moves by one
rounding; or, for a value that is ~0 at the end of the step (a velocity come to rest), relative
to the output's largest magnitude over the step.

The conditioning and the envelope are tolerances, computed in ball arithmetic (python-flint's
Arb, which bounds its own rounding) at a precision raised until every ball is narrow; the same
balls check mpmath's reference values. Computing them takes minutes per model, so
tools/stress-references.py stores them with the references in tests/reference/stress/, keyed by
a hash of everything they follow from (KEY)."""

import hashlib
import json
import math
import pathlib
import zlib

import flint
import mpmath
import numpy as np

import fmus
import oracle

DIGITS = 40
EPS = 2.0 ** -53  # unit roundoff: half an ulp of 1, the relative size of one rounding
RELATIVE = 1e-10  # the bound on an output's error relative to its own magnitude
# An output's error may also reach this many of its 1-ulp sensitivities: the FMU rounds each
# matrix entry it builds from the parameters once or twice (k / m, c + beta k) and stores the
# state it computed, so it cannot be closer to the exact answer than a few roundings of every
# datum allow.
ULPS = 4.0

STEPS = [1e-9, 1e-6, 1e-3, 1.0, 1e3]
# Each experiment excites one part of the discretization: Phi (start state), Gamma (held
# inputs), S (input slopes, first-order hold).
EXPERIMENTS = ("state", "inputs", "slopes")

REFERENCES = pathlib.Path(__file__).resolve().parents[1] / "reference" / "stress"


def _keys(model, suffix):
    return [k for k in oracle.file(model).defaults if k.endswith(suffix)]


def cases(model):
    """(label, parameter overrides) spanning masses 1e-3 to 1e6 kg, stiffnesses up to 1e9,
    zero and huge damping, and a wheel hop 1000 times the body mode."""
    masses = _keys(model, "mass") + _keys(model, "Inertia")
    stiffnesses = _keys(model, "stiffness")
    dampings = _keys(model, ".damping")
    body = [k for k in masses if k.startswith("body.")]
    wheels = [k for k in masses if "wheel" in k]
    tires = [k for k in stiffnesses if "tire" in k]
    suspensions = [k for k in stiffnesses if "suspension" in k]
    undamped = {"rayleigh.alpha": 0.0, "rayleigh.beta": 0.0}
    out = [
        ("defaults", {}),
        ("light body 1e-3", {k: 1e-3 for k in body}),
        ("light, undamped", {**{k: 1e-3 for k in body}, **undamped}),
        ("heavy 1e6", {k: 1e6 for k in masses}),
        ("stiff 1e9", {k: 1e9 for k in stiffnesses}),
        ("huge damping 1e9", {**{k: 1e9 for k in dampings}, "rayleigh.beta": 0.0}),
    ]
    if wheels:
        # Body mode 0.3 rad/s, wheel hop 316 rad/s, lightly damped.
        out.append(("separated 1000x", {**{k: 1e4 for k in body}, **{k: 0.1 for k in wheels},
                                        **{k: 1e3 for k in suspensions}, **{k: 1e4 for k in tires},
                                        "rayleigh.beta": 1e-6}))
    else:
        out.append(("rigid (no spring)", {"suspension.stiffness": 0.0, "suspension.damping": 300.0,
                                          "rayleigh.beta": 0.0}))
    return out


def parameters(model, overrides):
    return oracle.parameters(model, **overrides)


def log_uniform(rng, size, low=1e-12, high=1e3):
    """Random signs and magnitudes spread evenly in log between low and high. The power is
    taken in mpmath and rounded once: numpy's exp differs in the last bit between processors
    (its SIMD editions), which would make the data, and the references' key, machine-dependent."""
    signs = rng.choice([-1.0, 1.0], size)
    with mpmath.workdps(30):
        exponents = rng.uniform(float(mpmath.log(low)), float(mpmath.log(high)), size)
        magnitudes = [float(mpmath.exp(mpmath.mpf(float(e)))) for e in exponents]
    return signs * np.array(magnitudes)


def data(model, experiment, rng):
    """Start state x, inputs u and slopes du of one experiment: the excited part log-uniform
    from 1e-12 to 1e3, the rest zero."""
    n = 2 * len(oracle.coordinates(model))
    k = len(oracle.inputs(model))
    x, u, du = np.zeros(n), np.zeros(k), np.zeros(k)
    {"state": x, "inputs": u, "slopes": du}[experiment][:] = log_uniform(rng, {"state": n}.get(experiment, k))
    return x, u, du


def cells(model):
    """Every (case label, overrides, h, experiment, x, u, du) of the stress set, the data drawn
    from a generator seeded by the model, case and step."""
    out = []
    for label, overrides in cases(model):
        for h in STEPS:
            rng = np.random.default_rng(zlib.crc32(f"{model}/{label}/{h!r}".encode()))
            for experiment in EXPERIMENTS:
                out.append((label, overrides, h, experiment, *data(model, experiment, rng)))
    return out


def outputs(model):
    return fmus.Slave(model).outputs


def key(model):
    """A hash of everything the stored references follow from: the model file, the cases, the
    data, the outputs and the constants of the judgement."""
    content = {
        "model file": fmus.resource(model),
        "cells": [[label, sorted(overrides.items()), h, experiment, list(x), list(u), list(du)]
                  for label, overrides, h, experiment, x, u, du in cells(model)],
        "outputs": outputs(model),
        "digits": DIGITS, "eps": EPS, "ulps": ULPS, "relative": RELATIVE,
    }
    return hashlib.sha256(json.dumps(content, sort_keys=True).encode()).hexdigest()


def path(model):
    return REFERENCES / f"{model}.json"


def exact_model(model, p, relative=None):
    """A, B, and the model, as 40-digit matrices; `relative` = (name, factor) scales one
    parameter first (for the sensitivities)."""
    with mpmath.workdps(DIGITS):
        q = {k: mpmath.mpf(v) for k, v in p.items()}
        if relative is not None:
            name, factor = relative
            q[name] = q[name] * factor
        m = oracle.Model(model, q)
        A, B = m.state_space()
        return m, mpmath.matrix(A.tolist()), mpmath.matrix(B.tolist())


def generator(A, B, h, zero, one):
    """[[A h, B h, 0], [0, 0, I], [0, 0, 0]] as a list of rows, whose exponential is
    [[Phi, Gamma, S / h], [0, I, I], [0, 0, I]]."""
    n, k = len(A), len(B[0])
    G = [[zero] * (n + 2 * k) for _ in range(n + 2 * k)]
    for i in range(n):
        for j in range(n):
            G[i][j] = A[i][j] * h
        for j in range(k):
            G[i][n + j] = B[i][j] * h
    for j in range(k):
        G[n + j][n + k + j] = one
    return G


def rows(M):
    return [[M[i, j] for j in range(M.cols)] for i in range(M.rows)]


class Reference:
    """Exact one-step responses of one model and parameter set, in mpmath (the reference), and
    their conditioning and envelope in ball arithmetic (the tolerances)."""

    def __init__(self, model, p, names):
        self.model, self.p, self.outputs = model, p, names
        self.m, self.A, self.B = exact_model(model, p)
        with mpmath.workdps(DIGITS):
            Cy, Dy = self.m.output_matrices(names)
            self.C, self.D = mpmath.matrix(Cy.tolist()), mpmath.matrix(Dy.tolist())
        self.n, self.k = self.A.rows, self.B.cols
        self._exp = {}
        self._balls = {}

    def exponential(self, h, digits=DIGITS):
        if (h, digits) not in self._exp:
            with mpmath.workdps(digits):
                G = mpmath.matrix(generator(rows(self.A), rows(self.B), mpmath.mpf(h), 0, 1))
                self._exp[h, digits] = mpmath.expm(G)
        return self._exp[h, digits]

    def step(self, x, u, du, h, digits=DIGITS):
        """The exact outputs after a step of h from x with inputs u moving at slopes du (inputs
        then at u + du h)."""
        with mpmath.workdps(digits):
            hh = mpmath.mpf(h)
            z = mpmath.matrix([mpmath.mpf(v) for v in x] + [mpmath.mpf(v) for v in u]
                              + [mpmath.mpf(v) * hh for v in du])
            full = self.exponential(h, digits) * z
            xs = mpmath.matrix([full[i] for i in range(self.n)])
            un = mpmath.matrix([mpmath.mpf(a) + mpmath.mpf(b) * hh for a, b in zip(u, du)])
            return list(self.C * xs + self.D * un)

    def verified(self, x, u, du, h):
        """(exact outputs, sensitivity, envelope). mpmath's expm is exact to its digits
        relative to the whole exponential, not entry by entry: where an output rests on an
        entry so small that 40 digits of the whole do not give it far below one rounding (the
        slope response over 1e-9 s is ~h³), the digits are raised until the balls agree."""
        prec = 256
        digits = DIGITS
        while True:
            if (h, prec) not in self._balls:
                self._balls[h, prec] = Balls(self, h, prec)
            exact = self.step(x, u, du, h, digits)
            result = self._balls[h, prec].tolerances(x, u, du, exact)
            if result == "reference":
                digits *= 2
            elif result is None:
                prec *= 2
            else:
                return (exact, *result)
            assert prec <= 8192 and digits <= 640, f"{self.model}: no agreement at h={h}"


def _ball(v):
    """An mpmath number or a double as an exact ball (at a precision above mpmath's)."""
    if isinstance(v, mpmath.mpf):
        sign, man, exp, _ = v._mpf_
        return flint.arb((-man if sign else man, exp))
    return flint.arb(float(v))


def _balls(M):
    return [[_ball(v) for v in row] for row in M]


def _narrow(b, scale):
    """Whether ball b is known to within a thousandth of scale (or exactly)."""
    return b.rad() <= 1e-3 * scale


class Balls:
    """One Reference's one-step responses at one step size in ball arithmetic at `prec` bits:
    the exact problem, and the problem with each datum the FMU builds its matrices from moved
    by one rounding (a parameter, an entry of A or B, the step size)."""

    def __init__(self, reference, h, prec):
        self.r, self.h, self.prec = reference, h, prec
        with flint.ctx.workprec(prec):
            self.one = 1 + flint.arb(EPS)
            self.hb = _ball(h)
            A, B, C, D = self._model()
            self.exact = (self._exponential(A, B, self.hb), C, D, self.hb)
            self.moved = []
            for name in reference.p:
                if reference.p[name] != 0:
                    Ap, Bp, Cp, Dp = self._model((name, 1 + mpmath.mpf(EPS)))
                    self.moved.append((self._exponential(Ap, Bp, self.hb), Cp, Dp, self.hb))
            # The entries of A and B the FMU rounds when it builds them from the parameters.
            for which in ("A", "B"):
                M = A if which == "A" else B
                for i, row in enumerate(M):
                    for j, v in enumerate(row):
                        if not v.is_zero():
                            Mp = [list(r) for r in M]
                            Mp[i][j] = v * self.one
                            Ap, Bp = (Mp, B) if which == "A" else (A, Mp)
                            self.moved.append((self._exponential(Ap, Bp, self.hb), C, D, self.hb))
            self.moved.append((self._exponential(A, B, self.hb * self.one), C, D, self.hb * self.one))
            self.envelope = [self._exponential(A, B, t) for t in self._times(A, B)]
            self.C, self.D = C, D

    def _model(self, relative=None):
        m, A, B = exact_model(self.r.model, self.r.p, relative)
        with mpmath.workdps(DIGITS):
            Cy, Dy = m.output_matrices(self.r.outputs)
        return _balls(rows(A)), _balls(rows(B)), flint.arb_mat(_balls(Cy.tolist())), flint.arb_mat(_balls(Dy.tolist()))

    def _exponential(self, A, B, h):
        return flint.arb_mat(generator(A, B, h, flint.arb(0), flint.arb(1))).exp(), len(A), h

    def _times(self, A, B):
        """h / 2^j (j = 0, 1, ...) down to where the step is short against the fastest rate."""
        n = len(A)
        norm = max(sum(abs(float(A[i][j])) for i in range(n)) for j in range(n)) \
            + max(sum(abs(float(v)) for v in row) for row in B) + 1.0
        halvings = max(0, min(80, math.ceil(math.log2(norm * self.h)))) if norm * self.h > 1 else 0
        return [self.hb / 2 ** j for j in range(halvings + 1)]

    @staticmethod
    def _outputs(E, C, D, x, u, du):
        (E, n, h) = E
        z = flint.arb_mat([[v] for v in list(x) + list(u) + [d * h for d in du]])
        full = E * z
        xs = flint.arb_mat([[full[i, 0]] for i in range(n)])
        un = flint.arb_mat([[a + b * h] for a, b in zip(u, du)])
        y = C * xs + D * un
        return [y[i, 0] for i in range(y.nrows())], xs, un

    def tolerances(self, x, u, du, exact):
        """(sensitivity, envelope); None where a ball is too wide at this precision, and
        "reference" where the exact values are not within a thousandth of a rounding of the
        output's scale from the balls."""
        with flint.ctx.workprec(self.prec):
            return self._tolerances(x, u, du, exact)

    def _tolerances(self, x, u, du, exact):
        r = self.r
        x, u, du = [[_ball(v) for v in w] for w in (x, u, du)]
        E, C, D, _ = self.exact
        y, xs, un = self._outputs(E, C, D, x, u, du)
        total = [flint.arb(0)] * len(y)

        def add(moved):
            for i in range(len(total)):
                total[i] += abs(moved[i] - y[i])

        for Ep, Cp, Dp, _ in self.moved:
            add(self._outputs(Ep, Cp, Dp, x, u, du)[0])
        # The data: each start state, input and slope.
        for index, w in enumerate((x, u, du)):
            for j, v in enumerate(w):
                if not v.is_zero():
                    moved = [list(x), list(u), list(du)]
                    moved[index][j] = v * self.one
                    add(self._outputs(E, C, D, *moved)[0])
        # The stored state: |C_ij x_j| EPS for each component, and the inputs after the step.
        for i in range(len(total)):
            total[i] += sum((abs(C[i, j] * xs[j, 0]) for j in range(xs.nrows())), flint.arb(0)) * EPS
            total[i] += sum((abs(D[i, j] * un[j, 0]) for j in range(un.nrows())), flint.arb(0)) * EPS
        # The output's largest magnitude over the step.
        envelope = [flint.arb(0)] * len(y)
        for Et in self.envelope:
            envelope = [a.max(abs(b)) for a, b in zip(envelope, self._outputs(Et, C, D, x, u, du)[0])]
        scale = [max(float(e.abs_upper()), float(abs(m))) for e, m in zip(envelope, exact)]
        if not all(_narrow(t, max(float(t.mid()), EPS * s)) for t, s in zip(total, scale)):
            return None
        if not all(_narrow(e, s) for e, s in zip(envelope, scale)):
            return None
        # What the verdicts need of the reference: far below one rounding of the output's scale.
        if not all(float(abs(_ball(v) - b).lower()) <= 1e-3 * EPS * c for v, b, c in zip(exact, y, scale)):
            return "reference"
        return [float(t.mid()) for t in total], [float(e.mid()) for e in envelope]
