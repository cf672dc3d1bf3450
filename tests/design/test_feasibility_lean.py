"""design.feasible's lean path (issue 13): the same codes as the full kernel, always.

The lean path (stroke and joint angles, one pose per SIMD lane, its own sine and cosine)
re-decides poses near a bound with the full kernel's arithmetic; these tests compare it with
``_kernels.feasibility_batch`` (what ``feasible`` ran before) on random hexapods, random and
exactly-on-the-bound poses.  No wall-clock checks.
"""

import numpy as np
import pytest

from conftest import random_hexapod
from hexadyn import ActuatorLimits, MotionError, ShapeError, _kernels, design, leg_lengths
from hexadyn.design.feasibility import stroke_bounds
from hexadyn.errors import HexadynError


def _full(h, q, limits, joints):
    lmin, lmax = stroke_bounds(h, limits)
    bc, pc = joints.cosines()
    n = q.shape[0]
    code, leg = np.empty(n, np.int8), np.empty(n, np.int8)
    _kernels.feasibility_batch(q, h.platform_joints, h.base_joints, lmin, lmax, joints.base_axes, bc,
                               joints.platform_axes, pc, 0.0, code, leg)
    code = code.astype(np.int64)
    leg = np.where(code > 0, leg.astype(np.int64) + 1, 0)
    return code, leg


def _check(h, q, limits, joints):
    res = design.feasible(h, q, limits, joints=joints)
    code, leg = _full(h, q, limits, joints)
    np.testing.assert_array_equal(res.code, code)
    np.testing.assert_array_equal(res.leg, leg)
    np.testing.assert_array_equal(res.other_leg, 0)
    np.testing.assert_array_equal(res.ok, code == 0)
    return res


@pytest.mark.parametrize("seed", range(6))
def test_lean_codes_equal_the_full_kernels(seed):
    rng = np.random.default_rng(seed)
    h = random_hexapod(rng)
    n = int(rng.integers(1, 700))
    L0 = h.neutral_leg_lengths
    q = h.neutral_pose + np.column_stack([rng.normal(0, 0.02, (n, 3)), rng.normal(0, 0.12, (n, 3))])
    limits = ActuatorLimits(stroke=np.column_stack([L0 * rng.uniform(0.8, 0.97, 6), L0 * rng.uniform(1.03, 1.2, 6)]),
                            speed=1.0, force=100.0)
    angles = [None, rng.uniform(0.2, 0.8, 6)]
    seen = set()
    for base in angles:
        for plat in angles:
            joints = design.JointLimits(base_max_angle=base, platform_max_angle=plat)
            seen |= set(_check(h, q, limits, joints).code.tolist())
            _check(h, q, None, joints)
    assert len(seen) >= 2 or n < 50  # feasible and infeasible poses both


def test_poses_exactly_on_the_bounds(rng):
    """Limits equal to the lengths and angles of some poses: the near-bound re-check decides."""
    h = random_hexapod(rng)
    n = 400
    q = h.neutral_pose + np.column_stack([rng.normal(0, 0.03, (n, 3)), rng.normal(0, 0.1, (n, 3))])
    L = leg_lengths(h, q)
    lo, hi = L.min(axis=0), L.max(axis=0)  # every bound is met exactly by some pose
    limits = ActuatorLimits(stroke=np.column_stack([lo, hi]), speed=1.0, force=100.0)
    res = _check(h, q, limits, design.JointLimits())
    assert res.ok.sum() >= n - 12  # the poses on the bounds are feasible (not beyond them)
    shifted = ActuatorLimits(stroke=np.column_stack([np.nextafter(lo, np.inf), np.nextafter(hi, -np.inf)]),
                             speed=1.0, force=100.0)
    res = _check(h, q, shifted, design.JointLimits())
    assert (~res.ok).sum() >= 2
    # joint-angle limits that some poses reach
    joints = design.JointLimits(base_max_angle=np.full(6, 0.35), platform_max_angle=np.full(6, 0.4))
    _check(h, q, limits, joints)


def test_huge_angles_and_one_pose(rng):
    h = random_hexapod(rng)
    q = h.neutral_pose + np.column_stack([rng.normal(0, 0.02, (70, 3)), rng.normal(0, 0.1, (70, 3))])
    q[5, 3] += 2e6 * np.pi  # past the branch-free sine's range: libm for that block
    limits = ActuatorLimits(stroke=(0.05, 5.0), speed=1.0, force=100.0)
    _check(h, q, limits, design.JointLimits(base_max_angle=0.6))
    one = design.feasible(h, q[7], limits)
    assert one.code.shape == (1,) and one.code[0] == _full(h, q[7:8], limits, design.JointLimits())[0][0]


def test_validation_errors_are_unchanged(rng):
    h = random_hexapod(rng)
    q = np.tile(h.neutral_pose, (100, 1))
    q[37, 4] = np.nan
    with pytest.raises(HexadynError) as lean:
        design.feasible(h, q, None)
    with pytest.raises(HexadynError) as full:
        design.feasible(h, q.tolist(), None)  # a list: validated first, as before
    assert type(lean.value) is type(full.value) and str(lean.value) == str(full.value)
    with pytest.raises((ShapeError, MotionError, HexadynError)):
        design.feasible(h, np.zeros((0, 6)), None)
