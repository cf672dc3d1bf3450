"""The lane kernels of the batched forward kinematics (``_kernels.fk_lanes``): bit for bit the
scalar kernel ``_kernels.forward._fk_batch`` (poses, rotations, statuses, iterations,
residuals, condition numbers) on presets, symmetric and random 6-6 geometries, with one guess
and a guess per sample, leg limits, unreachable and near-singular lengths, branch changes and
small iteration limits; and the public ``forward_kinematics`` unchanged by the switch."""

from __future__ import annotations

import zlib

import numpy as np
import pytest

import hexadyn
from hexadyn import _kernels, leg_lengths
from hexadyn._kernels import _fk_lanes_gen, fk_lanes
from hexadyn._kernels.forward import _fk_batch
from hexadyn.kinematics import forward as fk_module
from hexadyn.kinematics.forward import FKStatus, forward_kinematics

from conftest import random_hexapod, symmetric_hexapod

NAMES = ("pos", "rotation", "status", "iterations", "residual", "cond1")


def test_generated_lanes_are_current():
    assert _fk_lanes_gen.current(), "run python -m hexadyn._kernels._fk_lanes_gen"
    assert (fk_lanes.W, fk_lanes.N_ROWS, fk_lanes.N_CONSTANTS) == (
        _fk_lanes_gen.W, len(_fk_lanes_gen.ROWS), len(_fk_lanes_gen.CONSTANTS))


def _solve(kernel, hexapod, L, guess, max_iter=50, outside=None):
    """Call a kernel as forward_kinematics does; returns (outputs, kernel's return value)."""
    n = L.shape[0]
    if outside is None:
        outside = np.zeros(n, dtype=np.bool_)
        if hexapod.leg_limits is not None:
            lo, hi = hexapod.leg_limits[:, 0], hexapod.leg_limits[:, 1]
            outside = np.any((L < lo) | (L > hi), axis=1)
    out = (np.empty((n, 3)), np.empty((n, 3, 3)), np.empty(n, dtype=np.int8), np.empty(n, dtype=np.int64),
           np.empty(n), np.empty(n))
    size = hexapod.size
    args = (outside, hexapod.platform_joints, hexapod.base_joints, 1e-12, max_iter, 0.25 * size, 0.5,
            1e-6 * size) + out
    if kernel is _fk_batch:
        ret = kernel(np.ascontiguousarray(L), guess, False, *args)
    else:
        ret = kernel(np.ascontiguousarray(L), guess, *args)
    return out, ret


def _geometries():
    rng = np.random.default_rng(20261215)
    geoms = [("tanaka2015", hexadyn.presets.tanaka2015()), ("symmetric", symmetric_hexapod()),
             ("symmetric, wide base", symmetric_hexapod(base_radius=0.4, base_spacing=0.2)),
             ("symmetric, tall", symmetric_hexapod(neutral_height=0.6, platform_spacing=0.6))]
    geoms += [(f"random 6-6 #{k}", random_hexapod(rng)) for k in range(14)]
    return geoms


GEOMETRIES = _geometries()


def _cases(hexapod, rng):
    """Lengths and guesses that reach every status: wide and near poses, random lengths (no
    solution, iteration limit), leg limits, a yaw sweep through singular poses, perturbed
    guesses per sample (branch changes), lengths nothing can reach."""
    n = 300
    off = np.column_stack([rng.uniform(-0.09, 0.09, (n, 2)), rng.uniform(-0.05, 0.05, n),
                           rng.uniform(-0.31, 0.31, (n, 2)), rng.uniform(-0.52, 0.52, n)]) * 2.5
    wide = leg_lengths(hexapod, hexapod.neutral_pose + off)
    near = leg_lengths(hexapod, hexapod.neutral_pose + off / 10)
    L0 = hexapod.neutral_leg_lengths
    random = L0 * rng.uniform(0.7, 1.3, (n, 6))
    yaw = np.linspace(-np.pi, np.pi, 361)
    sweep = leg_lengths(hexapod, hexapod.neutral_pose + np.column_stack([np.zeros((361, 5)), yaw]))
    mixed = np.vstack([wide, near, random, sweep, np.full((3, 6), 0.05 * hexapod.size)])
    neutral = hexapod.neutral_pose[None].copy()
    per = hexapod.neutral_pose + rng.normal(0, 1, (mixed.shape[0], 6)) * [0.03, 0.03, 0.03, 0.3, 0.3, 0.6]
    turned = hexapod.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]
    small = np.column_stack([np.zeros((40, 3)), np.zeros((40, 2)), np.geomspace(1e-12, 1e-2, 40)])
    small[::2, 0] = 1e-3
    limited = hexapod.with_leg_limits((L0.min() - 0.03, L0.max() + 0.03))
    return {
        "one guess": (hexapod, mixed, neutral, {}),
        "a guess per sample": (hexapod, mixed, per, {}),
        "one perturbed guess": (hexapod, mixed, per[:1].copy(), {}),
        "max_iter=1": (hexapod, mixed, neutral, dict(max_iter=1)),
        "max_iter=2": (hexapod, mixed, neutral, dict(max_iter=2)),
        "max_iter=4, a guess per sample": (hexapod, mixed, per, dict(max_iter=4)),
        "leg limits": (limited, mixed, neutral, {}),
        "sweep, yaw +-90 deg guess": (hexapod, sweep, (hexapod.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2 - 0.05])[None],
                                      {}),
        # out of iterations far from any pose: MAX_ITERATIONS, or NO_SOLUTION where J^T f ~ 0
        "unreachable, max_iter=10": (hexapod, L0 * rng.uniform(0.3, 3.0, (600, 6)), neutral, dict(max_iter=10)),
        # yaw 90 deg is singular on the symmetric geometries: a singular start
        "from yaw 90 deg": (hexapod, leg_lengths(hexapod, turned + small), turned[None], {}),
    }


@pytest.mark.parametrize("name, hexapod", GEOMETRIES, ids=[g[0] for g in GEOMETRIES])
def test_lanes_are_the_scalar_kernel_bit_for_bit(name, hexapod):
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    for case, (h, L, guess, kw) in _cases(hexapod, rng).items():
        (lane, (n_scalar, _, handed)), (ref, _) = (_solve(fk_lanes.fk_lanes_batch, h, L, guess, **kw),
                                                   _solve(_fk_batch, h, L, guess, **kw))
        for what, x, y in zip(NAMES, lane, ref):
            np.testing.assert_array_equal(x, y, err_msg=f"{name}, {case}: {what}")
        assert 0 <= handed <= n_scalar <= L.shape[0]


def test_every_status_and_every_path_is_exercised():
    # the kernel statuses (SINGULAR from a singular start), samples solved in the lanes and by
    # the scalar kernel, halved steps tried in the lanes, running samples handed over
    seen = set()
    totals = np.zeros(4, dtype=np.int64)
    for name, hexapod in GEOMETRIES[:6]:
        rng = np.random.default_rng(zlib.crc32(name.encode()))
        for case, (h, L, guess, kw) in _cases(hexapod, rng).items():
            out, stats = _solve(fk_lanes.fk_lanes_batch, h, L, guess, **kw)
            seen |= set(np.unique(out[2]).tolist())
            totals += (np.count_nonzero(out[2] != FKStatus.OUTSIDE_LIMITS) - stats[0],) + stats
    assert seen == set(range(6))
    assert np.all(totals > 0), totals


def test_common_case_stays_in_the_lanes(tanaka):
    rng = np.random.default_rng(0)
    n = 1000
    off = np.column_stack([rng.uniform(-0.03, 0.03, (n, 3)), rng.uniform(-0.09, 0.09, (n, 3))])
    L = leg_lengths(tanaka, tanaka.neutral_pose + off)
    (out, (n_scalar, _, _)), (ref, _) = _solve(fk_lanes.fk_lanes_batch, tanaka, L, tanaka.neutral_pose[None]), \
        _solve(_fk_batch, tanaka, L, tanaka.neutral_pose[None])
    assert n_scalar == 0
    for what, x, y in zip(NAMES, out, ref):
        np.testing.assert_array_equal(x, y, err_msg=what)


@pytest.mark.parametrize("n", [1, 2, 63, 64, 65, 130])
def test_block_edges(tanaka, n):
    rng = np.random.default_rng(n)
    off = np.column_stack([rng.uniform(-0.1, 0.1, (n, 3)), rng.uniform(-0.5, 0.5, (n, 3))])
    L = leg_lengths(tanaka, tanaka.neutral_pose + off)
    guess = tanaka.neutral_pose + rng.normal(0, 0.05, (n, 6))
    for g in (guess, guess[:1].copy()):
        outside = rng.random(n) < 0.2
        lane, _ = _solve(fk_lanes.fk_lanes_batch, tanaka, L, g, outside=outside)
        ref, _ = _solve(_fk_batch, tanaka, L, g, outside=outside)
        for what, x, y in zip(NAMES, lane, ref):
            np.testing.assert_array_equal(x, y, err_msg=what)


def test_public_forward_kinematics_is_unchanged_by_the_lanes(monkeypatch):
    # the same call with the scalar kernel in place of the lanes: every output bit-identical
    monkeypatch.setattr(fk_module, "LANES_MIN_SAMPLES", 1)  # the lanes for every batch here
    hexapod = GEOMETRIES[4][1]
    cases = _cases(hexapod, np.random.default_rng(5))
    fast = {c: forward_kinematics(h, L, guess=g[0] if g.shape[0] == 1 else g, **kw)
            for c, (h, L, g, kw) in cases.items()}

    def scalar(target, guess, *args):
        _fk_batch(target, guess, False, *args)

    monkeypatch.setattr(_kernels, "fk_lanes_batch", scalar)
    for c, (h, L, g, kw) in cases.items():
        ref = forward_kinematics(h, L, guess=g[0] if g.shape[0] == 1 else g, **kw)
        for what in ("pose", "rotation", "status", "iterations", "residual", "condition_estimate"):
            np.testing.assert_array_equal(getattr(fast[c], what), getattr(ref, what), err_msg=f"{c}: {what}")


def test_a_result_does_not_depend_on_its_batch(tanaka, monkeypatch):
    # lanes are independent: a sample solved alone, or in a shuffled batch, gives the same bits
    monkeypatch.setattr(fk_module, "LANES_MIN_SAMPLES", 1)
    rng = np.random.default_rng(11)
    h, L, guess, _ = _cases(tanaka, rng)["a guess per sample"]
    full = forward_kinematics(h, L, guess=guess)
    perm = rng.permutation(L.shape[0])
    shuffled = forward_kinematics(h, L[perm], guess=guess[perm])
    for what in ("pose", "rotation", "status", "iterations", "residual", "condition_estimate"):
        np.testing.assert_array_equal(getattr(shuffled, what), getattr(full, what)[perm], err_msg=what)
    for k in rng.choice(L.shape[0], 20, replace=False):
        one = forward_kinematics(h, L[k], guess=guess[k])
        assert (one.status, one.iterations) == (full.status[k], full.iterations[k])
        np.testing.assert_array_equal(one.pose, full.pose[k])
        np.testing.assert_array_equal(one.condition_estimate, full.condition_estimate[k])


def test_stationarity_test_of_the_final_lanes_is_the_scalar_one(symmetric):
    # out of iterations far from a pose, NO_SOLUTION iff J^T f ~ 0: lane_final's flag against
    # forward._final_status, at a singular pose (yaw 90 deg) with f along J's left null vector
    # (flag True) and along random directions (False), and at ordinary poses
    from hexadyn._kernels.forward import _final_status, _residual
    from hexadyn._kernels.geometry import rotation

    h = symmetric
    rng = np.random.default_rng(4)
    sing = h.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]
    left = np.linalg.svd(hexadyn.jacobian(h, sing))[0][:, -1]
    poses = np.vstack([np.tile(sing, (32, 1)), h.neutral_pose + rng.uniform(-0.05, 0.05, (32, 6))])
    dirs = np.vstack([np.tile(left, (16, 1)), rng.normal(size=(48, 6))])
    f = dirs / np.linalg.norm(dirs, axis=1, keepdims=True) * rng.uniform(1e-3, 3e-2, (64, 1))
    size = h.size
    C = fk_lanes._constants(h.platform_joints, h.base_joints, 1e-12, 50, 0.25 * size, 0.5, 1e-6 * size)
    B = np.zeros(fk_lanes.N_ROWS * fk_lanes.W)
    rows = B.reshape(fk_lanes.N_ROWS, fk_lanes.W)
    expect = []
    for k in range(64):
        R = np.empty((3, 3))
        rotation(*poses[k, 3:], R)
        target = leg_lengths(h, poses[k]) - f[k]
        rows[fk_lanes.ROW_T0:fk_lanes.ROW_T0 + 6, k] = target
        rows[fk_lanes.ROW_X:fk_lanes.ROW_X + 3, k] = poses[k, :3]
        rows[fk_lanes.ROW_R00:fk_lanes.ROW_R00 + 9, k] = R.ravel()
        fk, J = np.empty(6), np.empty((1, 6, 6))
        _residual(poses[k, :3].copy(), R, h.platform_joints, h.base_joints, target, fk, J)
        expect.append(_final_status(1, np.abs(fk).max(), 1e-6 * size, 1.0, 1.0, 0, J[0], fk))
    fk_lanes.lane_final(B, 64, C)
    got = np.where(rows[fk_lanes.ROW_GS] == 1.0, 3, 1)
    np.testing.assert_array_equal(got, expect)
    assert 0 < np.count_nonzero(got == 3) < 64
