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


def test_matrix_to_rpy_exact_away_from_gimbal_lock():
    # the kernel's atan2 formulas recover the angles to a rounding error (scipy's quaternion
    # route, used before, was off by up to ~4e-15 here and ~2e-11 within 1e-5 rad of the lock)
    rng = np.random.default_rng(7)
    a = np.column_stack([rng.uniform(-3.1, 3.1, 20000), rng.uniform(-1.4, 1.4, 20000), rng.uniform(-3.1, 3.1, 20000)])
    out = matrix_to_rpy(rpy_matrix(a))
    np.testing.assert_allclose(out, a, rtol=0, atol=1e-15)
    ref = Rotation.from_matrix(rpy_matrix(a)).as_euler("xyz")
    np.testing.assert_allclose(out, ref, rtol=0, atol=1e-14)
    # near the lock pitch stays accurate (atan2, not asin)
    near = np.array([0.3, np.pi / 2 - 1e-7, -0.4])
    np.testing.assert_allclose(matrix_to_rpy(rpy_matrix(near)), near, rtol=0, atol=1e-8)


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_matrix_to_rpy_at_gimbal_lock_gives_roll_zero(sign):
    # pitch = +-90 deg: only psi - phi (pitch +90) or psi + phi (pitch -90) is defined; roll = 0
    phi, psi = 0.3, 0.5
    R = rpy_matrix([phi, sign * np.pi / 2, psi])
    out = matrix_to_rpy(R)
    np.testing.assert_allclose(out, [0.0, sign * np.pi / 2, psi - sign * phi], atol=1e-15)
    np.testing.assert_allclose(rpy_matrix(out), R, atol=1e-15)


def test_forward_kinematics_and_matrix_to_rpy_agree_at_gimbal_lock():
    # one kernel for both paths: the FK pose angles are matrix_to_rpy of the FK rotation
    from hexadyn import leg_lengths
    from hexadyn.kinematics.forward import forward_kinematics

    from conftest import symmetric_hexapod

    hexapod = symmetric_hexapod(neutral_height=0.5)
    pose = np.array([0.05, 0.0, 0.5, 0.3, np.pi / 2, 0.5])
    fk = forward_kinematics(hexapod, leg_lengths(hexapod, pose), guess=pose + 0.01, max_condition=np.inf)
    assert fk.residual <= 1e-12
    np.testing.assert_array_equal(fk.pose[3:], matrix_to_rpy(fk.rotation))
    exact = rpy_matrix(pose[3:])
    exact[2, 0] = -1.0  # exactly at the lock
    exact[0, 0] = exact[1, 0] = exact[2, 1] = exact[2, 2] = 0.0
    fk_pose = np.empty((1, 3))
    from hexadyn import _kernels

    _kernels.rpy_batch(exact[None], fk_pose)
    np.testing.assert_array_equal(fk_pose[0], matrix_to_rpy(exact))
    np.testing.assert_allclose(fk_pose[0], [0.0, np.pi / 2, 0.2], atol=1e-15)


def test_matrix_to_rpy_rejects_non_rotations():
    with pytest.raises(ValueError, match=r"matrix: sample 1 is not a rotation matrix"):
        matrix_to_rpy([np.eye(3), 1.1 * np.eye(3)])
    with pytest.raises(ValueError, match=r"matrix: sample 0 is not a rotation matrix.*det = -1"):
        matrix_to_rpy(np.diag([1.0, 1.0, -1.0]))
