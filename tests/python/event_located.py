"""What the nonlinear oracles share: piecewise-linear characteristics, and integration by
scipy's DOP853 restarted at every kink, so that no step of the integrator straddles one."""

import numpy as np
from scipy.integrate import solve_ivp


def table(xs, fs, x):
    """The piecewise-linear curve through (xs, fs), its end slopes continued."""
    i = min(max(np.searchsorted(xs, x) - 1, 0), len(xs) - 2)
    return fs[i] + (fs[i + 1] - fs[i]) / (xs[i + 1] - xs[i]) * (x - xs[i])


def integrate(rhs, events, road, t0, t1, y0, rtol):
    """Dense pieces of `y' = rhs(t, y, road)` from t0 to t1, restarted at each of the terminal
    `events`: the first 1e-9 s of each piece without event location, so that a kink it starts
    on (the one just passed, or the state at rest on a breakpoint) does not stop it again at
    once."""
    pieces, t, y = [], t0, np.array(y0, float)
    tolerances = dict(method="DOP853", rtol=rtol, atol=rtol * 1e-3, dense_output=True)
    while t < t1:
        nudge = min(t + 1e-9, t1)
        first = solve_ivp(rhs, (t, nudge), y, args=(road,), **tolerances)
        pieces.append((t, nudge, first.sol))
        t, y = nudge, first.y[:, -1]
        if t >= t1:
            break
        done = solve_ivp(rhs, (t, t1), y, args=(road,), events=events, **tolerances)
        assert done.success, done.message
        pieces.append((t, done.t[-1], done.sol))
        t, y = done.t[-1], done.y[:, -1]
    return pieces
