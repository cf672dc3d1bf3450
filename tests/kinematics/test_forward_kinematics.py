"""Forward kinematics: round trips with inverse kinematics, statuses, branches, trajectories."""

from __future__ import annotations

import numpy as np
import pytest

import hexadyn
from hexadyn import leg_lengths
from hexadyn.errors import ShapeError
from hexadyn.kinematics.forward import FKStatus, ForwardKinematicsError, forward_kinematics
from hexadyn.kinematics.rotation import rpy_matrix

from conftest import symmetric_hexapod


def reachable_poses(hexapod, n, rng, scale=1.0):
    """Random poses within Table 1's ranges, in the neutral pose's assembly mode (same sign
    of det J, well conditioned): the poses reachable without crossing a singularity."""
    off = np.column_stack([
        rng.uniform(-0.09, 0.09, (n, 2)), rng.uniform(-0.05, 0.05, n),
        rng.uniform(-0.31, 0.31, (n, 2)), rng.uniform(-0.52, 0.52, n),
    ]) * scale
    pose = hexapod.neutral_pose + off
    J = hexadyn.jacobian(hexapod, pose)
    keep = (np.sign(np.linalg.det(J)) == np.sign(np.linalg.det(hexapod.neutral_jacobian)))
    keep &= hexadyn.condition_number(hexapod, pose) < 1e3
    return pose[keep]


@pytest.mark.parametrize("make", [hexadyn.presets.tanaka2015, symmetric_hexapod], ids=["tanaka2015", "symmetric"])
def test_round_trip_random_reachable_poses(make):
    hexapod = make()
    rng = np.random.default_rng(123)
    pose = reachable_poses(hexapod, 20_000, rng)
    assert pose.shape[0] > 19_000
    fk = forward_kinematics(hexapod, leg_lengths(hexapod, pose))
    assert fk.ok, fk.counts()
    err = np.abs(fk.pose - pose)
    assert err[:, :3].max() < 1e-10  # m
    assert err[:, 3:].max() < 1e-10  # rad
    assert fk.residual.max() <= 1e-12
    np.testing.assert_allclose(fk.rotation, rpy_matrix(pose[:, 3:]), atol=1e-10)
    assert fk.iterations.max() < 20


def test_single_in_single_out(tanaka):
    pose = tanaka.neutral_pose + [0.01, 0.02, -0.01, 0.1, -0.05, 0.3]
    fk = forward_kinematics(tanaka, leg_lengths(tanaka, pose))
    assert fk.pose.shape == (6,) and fk.rotation.shape == (3, 3)
    assert fk.status is FKStatus.CONVERGED and isinstance(fk.iterations, int)
    np.testing.assert_allclose(fk.pose, pose, atol=1e-12)
    assert fk.condition_number == pytest.approx(hexadyn.condition_number(tanaka, pose))
    assert list(fk.to_dataframe().columns)[:6] == ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"]


def test_batch_equals_loop(tanaka):
    pose = reachable_poses(tanaka, 50, np.random.default_rng(1))
    L = leg_lengths(tanaka, pose)
    batch = forward_kinematics(tanaka, L)
    for k in range(pose.shape[0]):
        one = forward_kinematics(tanaka, L[k])
        np.testing.assert_array_equal(one.pose, batch.pose[k])
        assert one.iterations == batch.iterations[k]


def test_pitch_at_90_degrees_is_no_problem_for_the_solver(tanaka):
    # a platform tilted 90 deg about y: Euler angles are at gimbal lock, the rotation is fine
    hexapod = symmetric_hexapod(neutral_height=0.5)
    R = rpy_matrix([0.0, np.pi / 2, 0.0])
    pose = np.array([0.05, 0.0, 0.5, 0.0, np.pi / 2, 0.0])
    L = leg_lengths(hexapod, pose)
    guess = pose + [0.01, -0.01, 0.01, 0.05, -0.05, 0.05]
    fk = forward_kinematics(hexapod, L, guess=guess, max_condition=np.inf)
    assert fk.residual <= 1e-12
    np.testing.assert_allclose(fk.rotation, R, atol=1e-10)
    np.testing.assert_allclose(fk.pose[:3], pose[:3], atol=1e-10)


def test_trajectory_through_a_singularity_stays_on_its_branch(tanaka):
    # yaw swings to 170 deg, across the yaw singularity (90 deg) and back.  Past it the true
    # poses are in the other assembly mode; the sequential solver must not jump there silently:
    # every CONVERGED sample is in the starting assembly mode, and matches the motion wherever
    # the motion is in that mode too.
    t = np.linspace(0, 2, 401)
    motion = hexadyn.Motion.sinusoidal(tanaka, {"yaw": hexadyn.Sinusoid(np.deg2rad(170), 0.5),
                                                "x": hexadyn.Sinusoid(0.03, 1.0)}, time=t)
    fk = forward_kinematics(tanaka, leg_lengths(tanaka, motion.pose), sequential=True)
    sign0 = np.sign(np.linalg.det(tanaka.neutral_jacobian))
    good = fk.status == FKStatus.CONVERGED
    assert good.all()  # the mirror poses exist: all converge, in the starting mode
    assert np.all(np.sign(np.linalg.det(hexadyn.jacobian(tanaka, fk.pose[good]))) == sign0)
    true_sign = np.sign(np.linalg.det(hexadyn.jacobian(tanaka, motion.pose)))
    same = good & (true_sign == sign0) & (hexadyn.condition_number(tanaka, motion.pose) < 1e4)
    first_cross = np.argmax(true_sign != sign0)
    same[first_cross:] = False  # after the crossing the branch followed is a matter of path
    assert same.sum() > 20
    np.testing.assert_allclose(fk.pose[same], motion.pose[same], atol=1e-9)


def test_sequential_smooth_trajectory(tanaka):
    motion = hexadyn.Motion.sinusoidal(tanaka, {"surge": hexadyn.Sinusoid(0.09, 1.0), "yaw": hexadyn.Sinusoid(0.5, 0.5)},
                                       duration=2.0, sample_rate=500)
    L = leg_lengths(tanaka, motion.pose)
    fk = forward_kinematics(tanaka, L, sequential=True)
    assert fk.ok
    np.testing.assert_allclose(fk.pose, motion.pose, atol=1e-10)
    assert fk.iterations.mean() < forward_kinematics(tanaka, L).iterations.mean()


@pytest.mark.parametrize("lengths", [[0.05] * 6, [0.1, 0.5, 0.1, 0.5, 0.1, 0.5], [0.01, 0.3, 0.3, 0.3, 0.3, 0.3]])
def test_unreachable_lengths_have_no_solution(tanaka, lengths):
    fk = forward_kinematics(tanaka, lengths)
    assert fk.status is FKStatus.NO_SOLUTION
    assert np.isnan(fk.pose).all()
    assert fk.residual > 1e-3
    with pytest.raises(ForwardKinematicsError, match="sample 0: no_solution"):
        fk.check()


def test_lengths_outside_limits(tanaka):
    L0 = tanaka.neutral_leg_lengths
    hexapod = tanaka.with_leg_limits((L0.min() - 0.02, L0.max() + 0.02))
    L = np.tile(L0, (3, 1))
    L[1, 2] = L0.max() + 0.05
    fk = forward_kinematics(hexapod, L)
    assert fk.status.tolist() == [FKStatus.CONVERGED, FKStatus.OUTSIDE_LIMITS, FKStatus.CONVERGED]
    assert np.isnan(fk.pose[1]).all() and fk.counts() == {"converged": 2, "outside_limits": 1}


def test_singular_lengths(tanaka):
    # yaw = 90 deg about the neutral pose is a singular pose of this platform
    pose = tanaka.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]
    assert hexadyn.condition_number(tanaka, pose) > 1e12
    L = leg_lengths(tanaka, pose)
    for dy in (-0.05, 0.05):
        fk = forward_kinematics(tanaka, L, guess=pose + [0, 0, 0, 0, 0, dy])
        assert fk.status is FKStatus.SINGULAR
        assert fk.residual < 1e-9
        np.testing.assert_allclose(fk.pose[5], np.pi / 2, atol=1e-4)


def test_max_iterations(tanaka):
    pose = tanaka.neutral_pose + [0.05, 0.05, 0.03, 0.2, 0.2, 0.4]
    fk = forward_kinematics(tanaka, leg_lengths(tanaka, pose), max_iter=1)
    assert fk.status is FKStatus.MAX_ITERATIONS and fk.iterations == 1 and np.isnan(fk.pose).all()


def test_never_a_silent_branch_change(tanaka):
    # lengths of a pose just inside the yaw singularity, guesses on both sides of it: every
    # converged answer lies in its guess's assembly mode (sign of det J)
    pose = tanaka.neutral_pose + [0.01, 0, 0, 0, 0, np.pi / 2 - 0.05]
    yaw = np.pi / 2 + np.linspace(-0.3, 0.3, 40)
    guesses = tanaka.neutral_pose + np.column_stack([np.zeros((40, 5)), yaw])
    fk = forward_kinematics(tanaka, np.tile(leg_lengths(tanaka, pose), (40, 1)), guess=guesses)
    conv = fk.status == FKStatus.CONVERGED
    assert conv.sum() >= 35
    det_guess = np.sign(np.linalg.det(hexadyn.jacobian(tanaka, guesses[conv])))
    det_sol = np.sign(np.linalg.det(hexadyn.jacobian(tanaka, fk.pose[conv])))
    np.testing.assert_array_equal(det_guess, det_sol)
    # guesses across the singularity find the mirror pose, not the one the lengths came from
    across = conv & (yaw > np.pi / 2)
    assert np.all(np.abs(fk.pose[across, 5] - pose[5]) > 0.05)
    # branch changes are flagged: any solution whose det sign differs from the guess's
    flagged = fk.status == FKStatus.BRANCH_CHANGED
    if flagged.any():
        s_g = np.sign(np.linalg.det(hexadyn.jacobian(tanaka, guesses[flagged])))
        s_s = np.sign(np.linalg.det(hexadyn.jacobian(tanaka, fk.pose[flagged])))
        assert np.all(s_g != s_s)


def test_bad_input(tanaka):
    with pytest.raises(ShapeError, match="leg_lengths"):
        forward_kinematics(tanaka, [0.3] * 5)
    with pytest.raises(ShapeError, match="leg 2: must be > 0"):
        forward_kinematics(tanaka, [0.3, -0.1, 0.3, 0.3, 0.3, 0.3])
    with pytest.raises(ShapeError, match="guess"):
        forward_kinematics(tanaka, np.full((3, 6), 0.3), guess=np.zeros((2, 6)))
    with pytest.raises(ValueError, match="tol"):
        forward_kinematics(tanaka, [0.3] * 6, tol=0)
