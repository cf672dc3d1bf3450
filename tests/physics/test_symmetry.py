"""The paper's symmetries (Section 5): surge pairs legs, yaw groups legs 1,3,5 and 2,4,6."""

import numpy as np
import pytest

from hexadyn import Motion, Sinusoid, inverse_dynamics

PAIRS = [(0, 5), (1, 4), (2, 3)]  # legs (1, 6), (2, 5), (3, 4)


def _run(hexapod, axis, amplitude, frequency, n=401):
    period = 1.0 / frequency
    motion = Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, frequency)}, time=np.linspace(0, period, n))
    return inverse_dynamics(hexapod, motion)


@pytest.mark.parametrize("frequency", [0.5, 1.0])
def test_surge_pairs_legs_by_mirror_symmetry(tanaka, frequency):
    F = _run(tanaka, "surge", 0.09, frequency).leg_forces
    # Table 1 is mirror-symmetric in y exactly, so this holds to rounding of the arithmetic
    for i, j in PAIRS:
        np.testing.assert_allclose(F[:, i], F[:, j], rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("frequency", [0.5, 1.0])
def test_yaw_groups_legs_135_and_246(tanaka, symmetric, frequency):
    F = _run(tanaka, "yaw", np.deg2rad(30), frequency).leg_forces
    # Table 1 rounds the joints to 0.1 mm: the three-fold symmetry holds to about 1e-2 N
    for group in ([0, 2, 4], [1, 3, 5]):
        assert np.abs(F[:, group] - F[:, group].mean(axis=1, keepdims=True)).max() < 1.5e-2
    F = _run(symmetric, "yaw", np.deg2rad(30), frequency).leg_forces
    for group in ([0, 2, 4], [1, 3, 5]):
        np.testing.assert_allclose(F[:, group], F[:, group[:1]].repeat(3, axis=1), rtol=1e-11, atol=1e-11)


def test_heave_loads_all_legs_equally_on_the_symmetric_platform(symmetric):
    F = _run(symmetric, "heave", 0.04, 1.0).leg_forces
    np.testing.assert_allclose(F, F[:, :1].repeat(6, axis=1), rtol=1e-11)


@pytest.mark.parametrize("axis, amplitude", [("surge", 0.09), ("yaw", np.deg2rad(30))])
def test_force_against_position_is_single_valued(tanaka, axis, amplitude):
    # x(t) = x(T/2 - t) for a sine: with massless legs the force (even in velocity) must match
    F = _run(tanaka, axis, amplitude, 0.5, n=401).leg_forces
    np.testing.assert_allclose(F[:201], F[200::-1], rtol=1e-10, atol=1e-10)


def test_faster_motion_needs_larger_forces_by_f_squared(tanaka):
    # surge is pure translation: the inertial leg force scales exactly with f^2 (Fig. 7a vs 5b)
    slow = _run(tanaka, "surge", 0.09, 0.5)
    fast = _run(tanaka, "surge", 0.09, 1.0)
    np.testing.assert_allclose(slow.pose, fast.pose, atol=1e-15)  # same positions, same samples
    np.testing.assert_allclose(fast.leg_force_parts[0], 4 * slow.leg_force_parts[0], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(fast.leg_force_parts[1], slow.leg_force_parts[1], rtol=1e-14)
    assert np.abs(fast.leg_forces).max() > np.abs(slow.leg_forces).max()
