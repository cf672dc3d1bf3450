"""The forward-kinematics kernel (issue 13's faster one): agreement with independent solves on
random 6-6 geometries, the shared-start shortcut, and the statuses of the kernel before it."""

from __future__ import annotations

import numpy as np
import pytest

import hexadyn
from hexadyn import leg_lengths
from hexadyn.kinematics.forward import FKStatus, forward_kinematics

from conftest import random_hexapod, random_poses


@pytest.mark.parametrize("seed", range(6))
def test_round_trip_on_random_geometries(seed):
    rng = np.random.default_rng(1000 + seed)
    hexapod = random_hexapod(rng)
    pose = random_poses(rng, hexapod, 2000, trans=0.03, rot=np.deg2rad(5))
    L = leg_lengths(hexapod, pose)
    fk = forward_kinematics(hexapod, L)
    good = (fk.status == FKStatus.CONVERGED) | (fk.status == FKStatus.BRANCH_CHANGED)
    assert good.mean() > 0.95, fk.counts()
    np.testing.assert_allclose(leg_lengths(hexapod, fk.pose[good]), L[good], rtol=0, atol=1e-10)
    assert np.all(fk.residual[good] <= 1e-12)
    # in the neutral pose's assembly mode the solution is the pose the lengths came from
    conv = fk.status == FKStatus.CONVERGED
    same = conv & (np.sign(np.linalg.det(hexadyn.jacobian(hexapod, pose)))
                   == np.sign(np.linalg.det(hexapod.neutral_jacobian)))
    assert same.mean() > 0.9
    np.testing.assert_allclose(fk.pose[same], pose[same], rtol=0, atol=1e-9)


def test_agrees_with_scipy_least_squares():
    from scipy.optimize import least_squares

    rng = np.random.default_rng(7)
    for _ in range(3):
        hexapod = random_hexapod(rng)
        pose = random_poses(rng, hexapod, 5, trans=0.03, rot=np.deg2rad(5))
        L = leg_lengths(hexapod, pose)
        fk = forward_kinematics(hexapod, L).check()
        for k in range(pose.shape[0]):
            ls = least_squares(lambda q: leg_lengths(hexapod, q) - L[k], hexapod.neutral_pose,
                               xtol=1e-15, ftol=1e-15, gtol=1e-15)
            np.testing.assert_allclose(fk.pose[k], ls.x, rtol=0, atol=1e-9)


@pytest.mark.parametrize("sequential", [False, True])
def test_one_guess_is_the_same_as_that_guess_per_sample(tanaka, sequential):
    # one guess for all samples: its Jacobian and LU are computed once (a shortcut); a guess per
    # sample takes the general path.  Same operations, so bit-identical results.
    rng = np.random.default_rng(3)
    pose = random_poses(rng, tanaka, 300, trans=0.08, rot=np.deg2rad(20))
    random = tanaka.neutral_leg_lengths * rng.uniform(0.7, 1.3, (50, 6))
    L = np.vstack([leg_lengths(tanaka, pose), random])
    guess = tanaka.neutral_pose + [0.01, -0.01, 0.005, 0.02, -0.01, 0.03]
    one = forward_kinematics(tanaka, L, guess=guess, sequential=sequential)
    each = forward_kinematics(tanaka, L, guess=np.tile(guess, (L.shape[0], 1)),
                              sequential=sequential)
    assert len(one.counts()) > 1  # more than one status among them
    for name in ("pose", "rotation", "status", "iterations", "residual", "condition_estimate"):
        np.testing.assert_array_equal(getattr(one, name), getattr(each, name), err_msg=name)


def _cases(hexapod, rng):
    n = 400
    off = np.column_stack([rng.uniform(-0.09, 0.09, (n, 2)), rng.uniform(-0.05, 0.05, n),
                           rng.uniform(-0.31, 0.31, (n, 2)), rng.uniform(-0.52, 0.52, n)]) * 2.5
    wide = leg_lengths(hexapod, hexapod.neutral_pose + off)
    random = hexapod.neutral_leg_lengths * rng.uniform(0.7, 1.3, (n, 6))
    L0 = hexapod.neutral_leg_lengths
    yaw = np.linspace(-np.pi, np.pi, 361)
    sweep = leg_lengths(hexapod,
                        hexapod.neutral_pose + np.column_stack([np.zeros((361, 5)), yaw]))
    return {
        "wide poses": (hexapod, wide, {}),
        "wide poses, max_iter=4": (hexapod, wide, dict(max_iter=4)),
        "wide poses, sequential": (hexapod, wide, dict(sequential=True)),
        "random lengths": (hexapod, random, {}),
        "limits": (hexapod.with_leg_limits((L0.min() - 0.03, L0.max() + 0.03)), random, {}),
        "yaw sweep, sequential": (hexapod, sweep, dict(sequential=True)),
        "yaw sweep, one guess": (hexapod, sweep, {}),
    }


#: Status counts and total iterations of the kernel before issue 13 (commit 9673be8) on the
#: cases of _cases(tanaka2015, default_rng(20261215)): the faster kernel must take the same
#: iteration path (every status occurs).
BEFORE = {
    "wide poses": (
        {"converged": 388, "max_iterations": 2, "no_solution": 9, "branch_changed": 1}, 3808),
    "wide poses, max_iter=4": ({"converged": 1, "max_iterations": 399}, 1600),
    "wide poses, sequential": (
        {"converged": 226, "max_iterations": 26, "no_solution": 112, "branch_changed": 36}, 6762),
    "random lengths": ({"converged": 398, "max_iterations": 1, "no_solution": 1}, 1888),
    "limits": ({"converged": 7, "outside_limits": 393}, 28),
    "yaw sweep, sequential": ({"converged": 359, "singular": 2}, 1144),
    "yaw sweep, one guess": ({"converged": 359, "singular": 2}, 2438),
}


def test_statuses_and_iterations_as_before():
    cases = _cases(hexadyn.presets.tanaka2015(), np.random.default_rng(20261215))
    for name, (hexapod, L, kw) in cases.items():
        fk = forward_kinematics(hexapod, L, **kw)
        assert (fk.counts(), int(fk.iterations.sum())) == BEFORE[name], name


def test_each_status_on_a_clear_case(tanaka):
    L0 = tanaka.neutral_leg_lengths
    pose = tanaka.neutral_pose + [0.05, 0.05, 0.03, 0.2, 0.2, 0.4]
    singular = tanaka.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]
    limited = tanaka.with_leg_limits((L0.min() - 0.02, L0.max() + 0.02))
    assert forward_kinematics(tanaka, leg_lengths(tanaka, pose)).status is FKStatus.CONVERGED
    fk = forward_kinematics(tanaka, leg_lengths(tanaka, pose), max_iter=1)
    assert fk.status is FKStatus.MAX_ITERATIONS
    assert forward_kinematics(tanaka, [0.05] * 6).status is FKStatus.NO_SOLUTION
    assert forward_kinematics(limited, L0 + [0, 0, 0.05, 0, 0, 0]).status is FKStatus.OUTSIDE_LIMITS
    fk = forward_kinematics(tanaka, leg_lengths(tanaka, singular),
                            guess=singular + [0, 0, 0, 0, 0, 0.05])
    assert fk.status is FKStatus.SINGULAR
