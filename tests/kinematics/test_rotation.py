import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from hexadyn.kinematics.rotation import (
    body_angular_acceleration,
    body_angular_velocity,
    euler_rate_matrix,
    euler_rates_from_body_velocity,
    matrix_to_rpy,
    rpy_matrix,
)

angle = st.floats(-3.0, 3.0)
pitch = st.floats(-1.4, 1.4)


def paper_T(phi, theta, psi):
    """The paper's Eq. 2, literally: the passive matrix product (row-vector convention)."""
    X = np.array([[1, 0, 0], [0, np.cos(phi), np.sin(phi)], [0, -np.sin(phi), np.cos(phi)]])
    Y = np.array([[np.cos(theta), 0, -np.sin(theta)], [0, 1, 0], [np.sin(theta), 0, np.cos(theta)]])
    Z = np.array([[np.cos(psi), np.sin(psi), 0], [-np.sin(psi), np.cos(psi), 0], [0, 0, 1]])
    return X @ Y @ Z


@given(angle, pitch, angle)
def test_rotation_is_transpose_of_papers_T(phi, theta, psi):
    np.testing.assert_allclose(rpy_matrix([phi, theta, psi]), paper_T(phi, theta, psi).T, atol=1e-14)


@given(angle, pitch, angle)
def test_rotation_matches_scipy_intrinsic_zyx(phi, theta, psi):
    ref = Rotation.from_euler("ZYX", [psi, theta, phi]).as_matrix()
    np.testing.assert_allclose(rpy_matrix([phi, theta, psi]), ref, atol=1e-14)


def test_batch_and_single_shapes():
    rng = np.random.default_rng(1)
    a = rng.uniform(-1, 1, (7, 3))
    R = rpy_matrix(a)
    assert R.shape == (7, 3, 3)
    assert rpy_matrix(a[0]).shape == (3, 3)
    np.testing.assert_array_equal(R[3], rpy_matrix(a[3]))
    np.testing.assert_allclose(matrix_to_rpy(R), a, atol=1e-12)
    assert matrix_to_rpy(R[0]).shape == (3,)


def test_yaw_quarter_turn_maps_x_to_y():
    np.testing.assert_allclose(rpy_matrix([0, 0, np.pi / 2]) @ [1, 0, 0], [0, 1, 0], atol=1e-15)


def _numeric_omega_body(angles, rates, h=1e-6):
    Rp = rpy_matrix(angles + h * rates)
    Rm = rpy_matrix(angles - h * rates)
    Rdot = (Rp - Rm) / (2 * h)
    W = rpy_matrix(angles).T @ Rdot  # [omega_b]x
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


@given(angle, pitch, angle, st.lists(st.floats(-5, 5), min_size=3, max_size=3))
def test_body_angular_velocity_matches_rotation_derivative(phi, theta, psi, rates):
    angles = np.array([phi, theta, psi])
    rates = np.array(rates)
    np.testing.assert_allclose(
        body_angular_velocity(angles, rates), _numeric_omega_body(angles, rates), atol=1e-7 * (1 + np.abs(rates).max())
    )


@settings(max_examples=50)
@given(
    st.lists(st.floats(-1.2, 1.2), min_size=3, max_size=3),
    st.lists(st.floats(-3, 3), min_size=3, max_size=3),
    st.lists(st.floats(-10, 10), min_size=3, max_size=3),
)
def test_body_angular_acceleration_is_derivative_of_velocity(angles, rates, accels):
    a0, r0, c0 = map(np.array, (angles, rates, accels))
    h = 1e-5

    def omega(t):  # along the quadratic path angles(t) = a0 + r0 t + c0 t^2 / 2
        return body_angular_velocity(a0 + r0 * t + 0.5 * c0 * t * t, r0 + c0 * t)

    numeric = (omega(h) - omega(-h)) / (2 * h)
    np.testing.assert_allclose(body_angular_acceleration(a0, r0, c0), numeric, atol=1e-6 * (1 + np.abs(c0).max() + np.abs(r0).max() ** 2))


def test_euler_rate_matrix_consistent_with_velocity():
    rng = np.random.default_rng(2)
    a, r = rng.uniform(-1, 1, (5, 3)), rng.uniform(-1, 1, (5, 3))
    np.testing.assert_allclose(np.einsum("nij,nj->ni", euler_rate_matrix(a), r), body_angular_velocity(a, r), atol=1e-15)
    np.testing.assert_allclose(euler_rates_from_body_velocity(a, body_angular_velocity(a, r)), r, atol=1e-13)


def test_euler_rates_undefined_at_gimbal_lock():
    with pytest.raises(ValueError, match=r"pitch = 1.5708 rad is \+-pi/2"):
        euler_rates_from_body_velocity([0.1, np.pi / 2, 0.0], [1.0, 0.0, 0.0])


def test_bad_shapes_are_named():
    with pytest.raises(ValueError, match=r"angles: expected shape \(3,\) or \(N, 3\)"):
        rpy_matrix([1.0, 2.0])
    with pytest.raises(ValueError, match=r"angles: every value must be finite; angles\[1\] is nan"):
        rpy_matrix([0.0, np.nan, 0.0])
