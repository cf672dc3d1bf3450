import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import reference
from conftest import random_poses, symmetric_hexapod
from hexadyn import Motion, Sinusoid, condition_number, jacobian, leg_kinematics, leg_lengths, leg_vectors


def test_leg_vectors_from_definition(tanaka, rng):
    q = random_poses(rng, tanaka, 20)
    l = leg_vectors(tanaka, q)
    for n in range(20):
        R = reference.rot(q[n, 3:])
        expected = q[n, :3] + tanaka.platform_joints @ R.T - tanaka.base_joints
        np.testing.assert_allclose(l[n], expected, atol=1e-15)
    np.testing.assert_allclose(leg_lengths(tanaka, q), np.linalg.norm(l, axis=2), rtol=1e-15)
    assert leg_vectors(tanaka, q[0]).shape == (6, 3)
    assert leg_lengths(tanaka, q[0]).shape == (6,)


def test_neutral_lengths_and_stretch(tanaka):
    kin = leg_kinematics(tanaka, tanaka.neutral_pose)
    np.testing.assert_allclose(kin.lengths[0], tanaka.neutral_leg_lengths)
    np.testing.assert_allclose(kin.stretch, 0.0, atol=1e-16)
    # by hand for leg 1: A1 = (119.8, 127.5, 190) mm, B1 = (221.4, 40, 50) mm
    assert kin.lengths[0, 0] == pytest.approx(np.sqrt(101.6**2 + 87.5**2 + 140.0**2) * 1e-3, rel=1e-14)


def test_pose_jacobian_matches_finite_differences(tanaka, rng):
    h = 1e-6
    for q in random_poses(rng, tanaka, 10):
        J = jacobian(tanaka, q, wrt="pose")
        fd = np.column_stack([(leg_lengths(tanaka, q + h * e) - leg_lengths(tanaka, q - h * e)) / (2 * h) for e in np.eye(6)])
        np.testing.assert_allclose(J, fd, atol=1e-8)


def test_twist_jacobian_matches_finite_differences_of_small_base_frame_motions(tanaka, rng):
    h = 1e-6
    for q in random_poses(rng, tanaka, 10):
        J = jacobian(tanaka, q)
        R0 = Rotation.from_euler("xyz", q[3:])
        cols = []
        for k in range(6):
            def moved(s):
                d = np.zeros(6)
                d[k] = s
                # translate O' by d[:3]; rotate the platform by d[3:] about O' (base axes)
                R = Rotation.from_rotvec(d[3:]) * R0
                return np.concatenate([q[:3] + d[:3], R.as_euler("xyz")])
            cols.append((leg_lengths(tanaka, moved(h)) - leg_lengths(tanaka, moved(-h))) / (2 * h))
        np.testing.assert_allclose(J, np.column_stack(cols), atol=1e-8)


def test_leg_rates_match_finite_differences_along_a_motion(tanaka):
    comps = {"x": Sinusoid(0.03, 0.8, 0.2), "y": Sinusoid(0.02, 1.1), "z": Sinusoid(0.01, 1.7), "roll": Sinusoid(0.1, 0.9), "pitch": Sinusoid(0.12, 1.3, 1.0), "yaw": Sinusoid(0.3, 0.6)}
    t = np.linspace(0, 2, 41)
    h = 1e-5
    kin = leg_kinematics(tanaka, Motion.sinusoidal(tanaka, comps, time=t))
    plus = leg_kinematics(tanaka, Motion.sinusoidal(tanaka, comps, time=t + h))
    minus = leg_kinematics(tanaka, Motion.sinusoidal(tanaka, comps, time=t - h))
    np.testing.assert_allclose(kin.velocities, (plus.lengths - minus.lengths) / (2 * h), atol=1e-9)
    np.testing.assert_allclose(kin.accelerations, (plus.velocities - minus.velocities) / (2 * h), atol=1e-7)


def test_unit_vectors_and_condition_number(tanaka, rng):
    q = random_poses(rng, tanaka, 5)
    kin = leg_kinematics(tanaka, q)
    l = leg_vectors(tanaka, q)
    np.testing.assert_allclose(kin.unit_vectors, l / np.linalg.norm(l, axis=2, keepdims=True), atol=1e-15)
    np.testing.assert_allclose(kin.condition_number, np.linalg.cond(kin.jacobian), rtol=1e-10)
    np.testing.assert_allclose(condition_number(tanaka, q), kin.condition_number, rtol=1e-12)
    assert isinstance(condition_number(tanaka, q[0]), float)


@settings(max_examples=30, deadline=None)
@given(st.integers(1, 40), st.integers(0, 2**32 - 1))
def test_batch_equals_per_pose_loop(n, seed):
    rng = np.random.default_rng(seed)
    hexapod = symmetric_hexapod(base_radius=rng.uniform(0.2, 0.5), platform_radius=rng.uniform(0.1, 0.3))
    q = random_poses(rng, hexapod, n)
    qd = rng.normal(size=(n, 6))
    qdd = rng.normal(size=(n, 6))
    batch = leg_kinematics(hexapod, q, qd, qdd)
    for i in range(n):
        one = leg_kinematics(hexapod, q[i], qd[i], qdd[i])
        np.testing.assert_array_equal(one.lengths[0], batch.lengths[i])
        np.testing.assert_array_equal(one.velocities[0], batch.velocities[i])
        np.testing.assert_array_equal(one.accelerations[0], batch.accelerations[i])
        np.testing.assert_array_equal(one.jacobian[0], batch.jacobian[i])


def test_bad_inputs(tanaka):
    with pytest.raises(ValueError, match=r"pose: expected shape \(6,\) or \(N, 6\)"):
        leg_lengths(tanaka, [0, 0, 0.25])
    with pytest.raises(ValueError, match=r"pose, pose_rate and pose_accel must have the same shape"):
        leg_kinematics(tanaka, np.zeros((3, 6)) + tanaka.neutral_pose, np.zeros((2, 6)))
    with pytest.raises(ValueError, match="wrt: expected 'twist' or 'pose'"):
        jacobian(tanaka, tanaka.neutral_pose, wrt="euler")
