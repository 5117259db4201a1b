"""Harmonic base excitation (thesis §3.2) through fmpy.simulate_fmu with an input signal:
y = Y sin(w t), w = 2 pi v / L, every wheel in phase. After the transient, the body and wheel
displacement amplitudes equal |G(i w)| Y of the oracle's transfer function within 0.5 %.

fmpy holds each input sample over its step, so the FMU sees a staircase: its exact response is
that of the sampled system, x_k+1 = Phi x_k + Gamma u_k, recorded as y = C x_k+1 + D u_k (fmpy
reads outputs after the step, before the next input). Every output is checked against it
tightly. Outputs with direct feedthrough (wheel acceleration, tire force) differ from the
continuous G by the staircase's half-step lag times their large D term, which is why the
continuous comparison is made on the displacements, where that lag costs (w h)^2/24."""

import math

import fmpy
import numpy as np
import pytest

import cli
import fmus
import oracle
from oracle import LINEAR as MODELS

Y = 0.01                 # m
SPEED = 50 / 3.6         # 50 km/h in m/s
WAVELENGTHS = [6.0, 14.85, 18.0]
H = 0.001                # s, the default experiment's step
STOP = 40.0              # s
SETTLED = 25.0           # s; the slowest mode (half-car roll, zeta w = 0.48/s) has decayed by e^-12


def steady_amplitude(t, y, omega):
    """Amplitude of the w-component of y over whole periods after SETTLED, by least squares."""
    periods = math.floor((t[-1] - SETTLED) * omega / (2 * math.pi))
    keep = t >= t[-1] - periods * 2 * math.pi / omega
    basis = np.column_stack([np.sin(omega * t[keep]), np.cos(omega * t[keep]), np.ones(keep.sum())])
    (a, b, _), *_ = np.linalg.lstsq(basis, y[keep], rcond=None)
    return math.hypot(a, b)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("wavelength", WAVELENGTHS)
def test_steady_state_amplitudes_equal_the_transfer_function(model, wavelength):
    omega = 2 * math.pi * SPEED / wavelength
    names = oracle.inputs(model)
    t = np.arange(0.0, STOP + H / 2, H)
    signal = np.zeros(len(t), dtype=[("time", float)] + [(n, float) for n in names])
    signal["time"] = t
    for n in names:
        # Road elevation and velocity under every wheel; the actuators stay off.
        signal[n] = Y * np.sin(omega * t) if n.endswith("road.z") else Y * omega * np.cos(omega * t) if n.endswith("road.v") else 0.0
    result = fmpy.simulate_fmu(fmus.path(model), stop_time=STOP, output_interval=H, input=signal)
    outputs = [n for n in result.dtype.names if n != "time"]
    m = oracle.Model(model, oracle.parameters(model))
    sampled = np.abs(sampled_response(m, outputs, omega)) * Y
    continuous = np.abs(m.frequency_response(outputs, omega)) * Y
    for name, exact, smooth in zip(outputs, sampled, continuous):
        got = steady_amplitude(result["time"], result[name], omega)
        # The fit leaves the e^-12 transient and roundoff: 1e-4 is far above both.
        assert got == pytest.approx(exact, rel=1e-4), f"{name}: {got} vs sampled-system {exact}"
        if name == "body.z" or name.endswith("wheel.z"):
            # The staircase's fundamental is sinc(w h / 2) = 1 - (w h)^2 / 24 of the sine; the
            # fit adds the decayed transient and roundoff (1e-5). Far inside the 0.5 % asked.
            bound = (omega * H) ** 2 / 24 + 1e-5
            assert got == pytest.approx(smooth, rel=bound), f"{name}: {got} vs |G| Y = {smooth}"


def sampled_response(m, names, omega):
    """Steady-state complex amplitude of the zero-order-hold system fed u_k = U e^{i w k h}, as
    fmpy records it: after the step to t_k+1, before the next input, y = C x_k+1 + D u_k."""
    Phi, Gamma = m.discrete(H)
    Cy, Dy = m.output_matrices(names)
    u = m.road_vector(1.0 + 0j, 1j * omega)
    x = np.linalg.solve(np.exp(1j * omega * H) * np.eye(Phi.shape[0]) - Phi, Gamma @ u)
    return Cy @ x + Dy @ u * np.exp(-1j * omega * H)


def test_an_output_that_does_not_move_has_amplitude_zero_and_no_phase():
    """A left-right symmetric half car on a road in phase on both tracks does not roll: its
    roll's steady state was printed as 1e-17 with a phase; it is 0 (the solve's roundoff bound
    covers it), shown without a phase, while the asymmetric car's roll is not."""
    args = ["harmonic", "HalfCar", "--wavelength", 9, "--speed", "50km/h"]
    symmetric = ["--set", "left.distance=0.75", "--set", "right.distance=0.75"]
    still = cli.json_of(*args, *symmetric)["outputs"]
    for name in ["body.roll", "body.rollRate", "body.rollAcc"]:
        assert still[name]["amplitude"] == 0.0, name
    assert still["body.z"]["amplitude"] > 1e-3
    assert cli.json_of(*args)["outputs"]["body.roll"]["amplitude"] > 1e-5
    row = next(line for line in cli.run(*args, *symmetric).stdout.splitlines() if line.startswith("body.roll "))
    assert row.split()[1:3] == ["0", "-"], row
