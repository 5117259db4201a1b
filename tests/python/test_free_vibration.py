"""Free vibration from start.body.z (QuarterCar2DOF, damping light enough to oscillate): the
zero crossings of body.z are spaced by pi / w_d with w_d = w1 sqrt(1 - zeta1^2) from the FMU's
own modal.omega[1] and modal.zeta[1]."""

import math

import fmpy
import numpy as np
import pytest

import fmus
import oracle

H = 0.001
BETA = 0.005          # s: zeta1 = 0.015, zeta2 = 0.16, so the body mode rings for a minute
SKIP = 5.0            # s: mode 2 decays at zeta2 w2 = 10/s, to e^-50 of its start by then


def test_zero_crossings_give_the_damped_frequency_of_mode_one():
    result = fmpy.simulate_fmu(
        fmus.path("QuarterCar2DOF"), stop_time=60.0, output_interval=H,
        start_values={"start.body.z": 0.05, "rayleigh.beta": BETA},
        output=["body.z", "modal.omega[1]", "modal.zeta[1]"])
    omega, zeta = result["modal.omega[1]"][-1], result["modal.zeta[1]"][-1]
    expected = omega * math.sqrt(1 - zeta**2)
    t, z = result["time"], result["body.z"]
    keep = t >= SKIP
    t, z = t[keep], z[keep]
    sign_change = np.nonzero(np.sign(z[:-1]) != np.sign(z[1:]))[0]
    # Linear interpolation between the samples around each sign change.
    crossings = t[sign_change] - z[sign_change] * H / (z[sign_change + 1] - z[sign_change])
    spacing = np.diff(crossings)
    measured = math.pi * (len(crossings) - 1) / (crossings[-1] - crossings[0])
    # Interpolating a root of a damped sinusoid misplaces it by at most delta = h^2 |z''/z'| / 8,
    # with |z''/z'| <= w_d at a root: each spacing is good to 2 delta, their mean to 2 delta over
    # the span.
    delta = H**2 * expected / 8
    resolution = 2 * delta / (crossings[-1] - crossings[0])
    print(f"{len(crossings)} crossings: w_d = {measured:.9f} rad/s, "
          f"modal {expected:.9f} rad/s, relative difference {measured / expected - 1:.2e}, "
          f"resolution {resolution:.1e}")
    assert abs(measured / expected - 1) <= resolution
    assert np.ptp(spacing) <= 4 * delta
    # And the FMU's modal values are the independent eigenvalue oracle's.
    w, z, _ = oracle.Model("QuarterCar2DOF", oracle.parameters("QuarterCar2DOF", **{"rayleigh.beta": BETA})).modes()
    assert expected == pytest.approx(w[0] * math.sqrt(1 - z[0] ** 2), rel=1e-12)
