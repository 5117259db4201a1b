"""modal.omega[k] and modal.zeta[k] against the thesis' table (shared/spec/validation.md) and a
scipy generalized-eigenvalue oracle."""

import numpy as np
import pytest

import fmus
import oracle
from oracle import MODELS

# Natural frequencies in rad/s printed in the thesis, §3.2 (k_R = 10000 N.m/rad: misprint 3).
THESIS = [
    ("QuarterCar2DOF", {}, [5.877, 63.264]),
    ("BicycleCar", {"rear.suspension.stiffness": 8000.0}, [5.376, 5.829, 62.861, 63.264]),
    ("BicycleCar", {}, [5.825, 5.976, 63.264, 63.265]),
    ("HalfCar", {}, [3.465, 5.879, 63.252, 63.264]),
    ("HalfCar", {"antiroll.stiffness": 10000.0}, [4.917, 5.881, 63.252, 63.264]),
]


def modal(model, parameters):
    slave = fmus.Slave(model, parameters)
    slave.initialize()
    n = len(oracle.COORDINATES[model])
    omega = slave.get([f"modal.omega[{k}]" for k in range(1, n + 1)])
    zeta = slave.get([f"modal.zeta[{k}]" for k in range(1, n + 1)])
    slave.close()
    return np.array(omega), np.array(zeta)


@pytest.mark.parametrize("model, parameters, expected", THESIS)
def test_natural_frequencies_equal_the_thesis_to_three_decimals(model, parameters, expected):
    omega, _ = modal(model, parameters)
    assert np.round(omega, 3).tolist() == expected


@pytest.mark.parametrize("model", MODELS)
def test_modes_equal_a_generalized_eigenvalue_oracle(model):
    rng = np.random.default_rng(42)
    for _ in range(10):
        p = oracle.random_parameters(model, rng)
        omega, zeta = modal(model, p)
        w, z, _ = oracle.Model(model, p).modes()
        np.testing.assert_allclose(omega, w, rtol=1e-9)
        np.testing.assert_allclose(zeta, z, rtol=1e-9)


def test_quarter_car_one_dof_is_sqrt_k_over_m():
    omega, zeta = modal("QuarterCar1DOF", {"suspension.damping": 700.0})
    m, k = 271.25, 10000.0
    assert omega[0] == pytest.approx(np.sqrt(k / m), rel=1e-12)
    # c_eff = c + beta k over the critical 2 sqrt(k m)
    assert zeta[0] == pytest.approx((700.0 + 0.08 * k) / (2 * np.sqrt(k * m)), rel=1e-12)
