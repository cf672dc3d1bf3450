"""The fast path (inverse_dynamics(..., outputs=...)), its threads, and FeedForward.

Each agrees with the default inverse_dynamics to 1e-12 relative (per sample, against the
largest leg force) on random hexapods, payloads, loads, gravity vectors and leg models, and
reports singular and unreachable samples with the same messages.  No wall-clock checks.
"""

import numpy as np
import pytest
from numba import njit

from conftest import random_body, random_hexapod, random_poses, symmetric_hexapod
from hexadyn import (
    ExternalLoad,
    FeedForward,
    Hexapod,
    LegForceResult,
    LegModel,
    ModelError,
    Motion,
    MotionError,
    ShapeError,
    SingularPoseError,
    UnreachablePoseError,
    inverse_dynamics,
    leg_forces,
)
from hexadyn._kernels import _lanes_gen, lean

FULL = ("leg_forces", "leg_lengths", "leg_velocities")
RTOL = 1e-12


def _close(fast, ref):
    """|fast - ref| <= RTOL * max|ref| in every sample (NaN where ref is NaN)."""
    assert fast.shape == ref.shape
    np.testing.assert_array_equal(np.isnan(fast), np.isnan(ref))
    ok = ~np.isnan(ref).any(axis=1)
    err = np.abs(fast[ok] - ref[ok]).max(axis=1)
    scale = np.abs(ref[ok]).max(axis=1)
    assert np.all(err <= RTOL * scale), f"worst relative error {np.max(err / scale):.3g}"


def _random_loads(rng, n, per_sample):
    loads = [
        ExternalLoad(force=rng.normal(0, 30, 3), moment=rng.normal(0, 3, 3), point=rng.uniform(-0.1, 0.1, 3)),
        ExternalLoad(force=rng.normal(0, 30, 3), moment=rng.normal(0, 3, 3), point=rng.uniform(-0.1, 0.1, 3),
                     frame="platform"),
    ]
    if per_sample:
        loads += [
            ExternalLoad(force=rng.normal(0, 30, (n, 3)), point=rng.uniform(-0.1, 0.1, 3)),
            ExternalLoad(force=rng.normal(0, 30, (n, 3)), moment=rng.normal(0, 3, (n, 3)), frame="platform"),
        ]
    return loads


def _random_case(rng, n, per_sample=False):
    hexapod = random_hexapod(rng)
    q = random_poses(rng, hexapod, n)
    motion = Motion(np.arange(n) * 1e-3, q, rng.normal(0, 1.0, (n, 6)), rng.normal(0, 10.0, (n, 6)))
    gravity = rng.normal(0, 9.81, 3) if rng.random() < 0.5 else rng.uniform(0, 20)
    return hexapod, motion, _random_loads(rng, n, per_sample), gravity


def test_generated_lanes_are_current():
    assert _lanes_gen.current(), "run python -m hexadyn._kernels._lanes_gen"
    assert (lean.W, lean.N_IN, lean.N_OUT) == (_lanes_gen.W, len(_lanes_gen.IN_ROWS), len(_lanes_gen.OUT_ROWS))
    assert lean.N_CONSTANTS == len(_lanes_gen.CONSTANTS)
    codes = ("OK", "BAD_SHAPE", "NOT_FINITE", "UNREACHABLE", "SINGULAR", "IMPLAUSIBLE")
    assert [getattr(FeedForward, c) for c in codes] == [getattr(lean, c) for c in codes]


@pytest.mark.parametrize("per_sample", [False, True])
@pytest.mark.parametrize("seed", range(6))
def test_fast_path_agrees_with_inverse_dynamics(seed, per_sample):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 300))  # not a multiple of the block: partial blocks too
    hexapod, motion, loads, gravity = _random_case(rng, n, per_sample)
    ref = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, on_singular="nan")
    fast = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, on_singular="nan", outputs=FULL)
    assert isinstance(fast, LegForceResult) and len(fast) == n
    _close(fast.leg_forces, ref.leg_forces)
    np.testing.assert_allclose(fast.leg_lengths, ref.leg_lengths, rtol=1e-14, atol=0)
    np.testing.assert_allclose(fast.leg_velocities, ref.leg_velocities, rtol=0, atol=1e-13)
    np.testing.assert_array_equal(fast.singular, ref.singular)
    np.testing.assert_array_equal(fast.gravity, ref.gravity)
    only = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, outputs=("leg_forces",))
    np.testing.assert_array_equal(only.leg_forces, fast.leg_forces)
    assert only.leg_lengths is None and only.leg_velocities is None


@pytest.mark.parametrize("seed", range(3))
def test_parallel_path_equals_serial_bit_for_bit(seed):
    rng = np.random.default_rng(100 + seed)
    hexapod, motion, loads, gravity = _random_case(rng, 1000 + 37 * seed, per_sample=seed == 1)
    serial = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, outputs=FULL, parallel=False)
    threads = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, outputs=FULL, parallel=True)
    for name in FULL:
        np.testing.assert_array_equal(getattr(threads, name), getattr(serial, name))
    _close(threads.leg_forces, inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity).leg_forces)


def _random_legs(rng):
    per_leg = rng.random() < 0.5
    draw = (lambda lo, hi: rng.uniform(lo, hi, 6)) if per_leg else (lambda lo, hi: float(rng.uniform(lo, hi)))
    return LegModel(cylinder_mass=draw(0.1, 2.0), cylinder_com=draw(0.02, 0.1), cylinder_inertia=draw(0, 5e-3),
                    piston_mass=draw(0.05, 1.0), piston_com=draw(0.02, 0.1), piston_inertia=draw(0, 3e-3))


@pytest.mark.parametrize("per_sample", [False, True])
@pytest.mark.parametrize("seed", range(5))
def test_massive_legs_agree_with_the_full_path(seed, per_sample):
    """Legs with mass (issue 13): the lean kernel with the legs' wrench per sample."""
    rng = np.random.default_rng(500 + seed)
    n = int(rng.integers(1, 300))
    hexapod, motion, loads, gravity = _random_case(rng, n, per_sample)
    hexapod = hexapod.with_legs(_random_legs(rng))
    ref = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, on_singular="nan")
    for parallel in (False, True):
        fast = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, on_singular="nan", outputs=FULL,
                                parallel=parallel)
        _close(fast.leg_forces, ref.leg_forces)
        np.testing.assert_allclose(fast.leg_lengths, ref.leg_lengths, rtol=1e-14, atol=0)
        np.testing.assert_allclose(fast.leg_velocities, ref.leg_velocities, rtol=0, atol=1e-13)
        np.testing.assert_array_equal(fast.singular, ref.singular)


def test_massive_legs_report_as_the_full_path(tanaka):
    legs = LegModel(cylinder_mass=1.5, cylinder_com=0.06, cylinder_inertia=3e-3, piston_mass=0.7, piston_com=0.08,
                    piston_inertia=1.5e-3)
    heavy = tanaka.with_legs(legs).with_leg_limits((0.01, 1.0))
    motion = _singular_motion(heavy)
    with pytest.raises(SingularPoseError) as today:
        inverse_dynamics(heavy, motion)
    with pytest.raises(SingularPoseError) as fast:
        inverse_dynamics(heavy, motion, outputs=("leg_forces",))
    assert str(fast.value) == str(today.value)
    low = Motion.at_rest(np.tile(tanaka.neutral_pose + [0, 0, -0.2, 0, 0, 0], (3, 1)))
    with pytest.raises(UnreachablePoseError) as today:
        inverse_dynamics(tanaka.with_legs(legs), low)
    with pytest.raises(UnreachablePoseError) as fast:
        inverse_dynamics(tanaka.with_legs(legs), low, outputs=("leg_forces",))
    assert str(fast.value) == str(today.value)


def _singular_motion(tanaka):
    q = np.tile(tanaka.neutral_pose, (130, 1))
    q[:, 0] += np.linspace(-0.01, 0.01, 130)
    q[[3, 70, 129], 5] = np.pi / 2  # the paper's platform is singular at yaw = 90 deg
    q[71, 5] = np.pi / 2 - 1e-7  # nearly so: exact condition number above 1e6
    q[72, 5] = np.pi / 2 - 1e-3  # ill-conditioned but below 1e6
    return Motion(np.arange(130) * 0.1, q, np.zeros((130, 6)), np.zeros((130, 6)))


@pytest.mark.parametrize("room", [1024, 1])  # 1: the candidates overflow their room
@pytest.mark.parametrize("parallel", [False, True])
def test_singular_samples_reported_as_today(tanaka, parallel, room, monkeypatch):
    import hexadyn.dynamics.fast

    monkeypatch.setattr(hexadyn.dynamics.fast, "CANDIDATE_ROOM", room)
    motion = _singular_motion(tanaka)
    with pytest.raises(SingularPoseError) as today:
        inverse_dynamics(tanaka, motion)
    with pytest.raises(SingularPoseError) as fast:
        inverse_dynamics(tanaka, motion, outputs=("leg_forces",), parallel=parallel)
    assert str(fast.value) == str(today.value)
    np.testing.assert_array_equal(fast.value.samples, today.value.samples)
    np.testing.assert_array_equal(fast.value.condition, today.value.condition)
    ref = inverse_dynamics(tanaka, motion, on_singular="nan")
    got = inverse_dynamics(tanaka, motion, on_singular="nan", outputs=("leg_forces",), parallel=parallel)
    np.testing.assert_array_equal(got.singular, ref.singular)
    assert got.singular.sum() == 4
    _close(got.leg_forces, ref.leg_forces)


def test_condition_bound_is_conservative(tanaka):
    """The screen's bound is >= the exact 2-norm condition number, also near singularity."""
    rng = np.random.default_rng(7)
    tanaka = tanaka.with_leg_limits((0.01, 1.0))  # yaw near 90 deg: legs cross, implausible without limits
    q = random_poses(rng, tanaka, 400, trans=0.05, rot=np.deg2rad(30))
    q[:200, 5] = np.pi / 2 + rng.normal(0, 1e-2, 200) * np.logspace(-8, 0, 200)
    motion = Motion.at_rest(q)
    from hexadyn.dynamics.fast import pack_constants, pack_loads

    n = q.shape[0]
    C = pack_constants(tanaka, np.array([0, 0, -9.81]))
    F, bound = np.empty((n, 6)), np.empty(n)
    cand = np.empty(n, dtype=np.int64)
    count = lean.lean_batch(q, motion.pose_rate, motion.pose_accel, C, pack_loads((), n), np.empty(0), np.empty(0), np.empty(0),
                            np.empty(0), F, F, F, bound, cand, 4, 1e4)[0]
    np.testing.assert_array_equal(cand[:count], np.flatnonzero(~(bound < 1e4)))
    exact = inverse_dynamics(tanaka, motion, on_singular="nan").condition_number
    finite = np.isfinite(exact)
    assert np.all(bound[finite] >= exact[finite])
    assert np.all(~(bound[~finite] < np.inf))


def test_unreachable_reported_as_today(tanaka, rng):
    hexapod = tanaka.with_leg_limits((0.18, 0.21))
    motion = Motion.at_rest(random_poses(rng, hexapod, 300), time=np.arange(300) * 0.01)
    with pytest.raises(UnreachablePoseError) as today:
        inverse_dynamics(hexapod, motion)
    for parallel in (False, True):
        with pytest.raises(UnreachablePoseError) as fast:
            inverse_dynamics(hexapod, motion, outputs=("leg_forces",), parallel=parallel)
        assert str(fast.value) == str(today.value)
        for attr in ("sample", "leg", "limits"):
            assert getattr(fast.value, attr) == getattr(today.value, attr)
        assert fast.value.length == pytest.approx(today.value.length, rel=1e-14)


def test_out_buffers_are_filled_in_place(tanaka, rng):
    motion = Motion.at_rest(random_poses(rng, tanaka, 70))
    buffers = {name: np.full((70, 6), -1.0) for name in FULL}
    got = inverse_dynamics(tanaka, motion, outputs=FULL, out=buffers)
    for name in FULL:
        assert getattr(got, name) is buffers[name]
    _close(buffers["leg_forces"], inverse_dynamics(tanaka, motion).leg_forces)
    with pytest.raises(ShapeError, match=r"out\['leg_forces'\]: expected a writeable C-contiguous float64 array of shape \(70, 6\)"):
        inverse_dynamics(tanaka, motion, outputs=FULL, out={"leg_forces": np.empty((70, 6), dtype=np.float32)})
    with pytest.raises(ValueError, match="out: 'speeds' is not one of the requested outputs"):
        inverse_dynamics(tanaka, motion, outputs=FULL, out={"speeds": np.empty((70, 6))})


def test_outputs_are_validated(tanaka):
    motion = Motion.at_rest(tanaka.neutral_pose)
    with pytest.raises(ValueError, match=r"outputs: unknown 'forces'; expected one of 'leg_forces', 'leg_lengths', 'leg_velocities'"):
        inverse_dynamics(tanaka, motion, outputs=("forces",))
    with pytest.raises(ValueError, match="outputs: must include 'leg_forces'"):
        inverse_dynamics(tanaka, motion, outputs=("leg_lengths",))
    with pytest.raises(ValueError, match="out: needs outputs="):
        inverse_dynamics(tanaka, motion, out={"leg_forces": np.empty((1, 6))})
    with pytest.raises(ValueError, match="parallel: needs outputs="):
        inverse_dynamics(tanaka, motion, parallel=True)


def test_huge_angles_use_the_full_range_reduction(tanaka, rng):
    q = random_poses(rng, tanaka, 100)
    q[::3, 3:] += 2 * np.pi * 1e6  # the same orientation, far outside the polynomial range
    motion = Motion(np.arange(100.0), q, rng.normal(size=(100, 6)), rng.normal(size=(100, 6)))
    _close(inverse_dynamics(tanaka, motion, outputs=("leg_forces",)).leg_forces, inverse_dynamics(tanaka, motion).leg_forces)


def test_branch_free_sincos_is_within_two_ulp():
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.uniform(-s, s, 20000) for s in (1e-8, 0.1, 1.0, 10.0, 1e3, lean.TRIG_LIMIT)]
                       + [np.array([0.0, -0.0, np.pi / 2, np.pi, -np.pi / 4, lean.TRIG_LIMIT])])
    s, c = np.empty_like(x), np.empty_like(x)
    lean.sincos_batch(x, s, c)
    for got, want in ((s, np.sin(x)), (c, np.cos(x))):
        assert np.all(np.abs(got - want) <= 2 * np.spacing(np.maximum(np.abs(want), 1e-300)) + 2.3e-16 * (np.abs(want) < 1e-3))


# -- FeedForward ------------------------------------------------------------------------------
@pytest.mark.parametrize("seed", range(4))
def test_feedforward_agrees_with_leg_forces(seed):
    rng = np.random.default_rng(200 + seed)
    hexapod, motion, loads, gravity = _random_case(rng, 40)
    ff = FeedForward(hexapod, gravity=gravity, loads=loads)
    out = np.empty(6)
    ref = leg_forces(hexapod, motion.pose, motion.pose_rate, motion.pose_accel, loads=loads, gravity=gravity)
    got = np.array([ff(motion.pose[i], motion.pose_rate[i], motion.pose_accel[i]) for i in range(40)])
    _close(got, ref)
    assert ff(motion.pose[0], motion.pose_rate[0], motion.pose_accel[0], out=out) is out
    np.testing.assert_array_equal(out, got[0])
    statics = leg_forces(hexapod, motion.pose[1], loads=loads, gravity=gravity)
    _close(ff(list(motion.pose[1]))[None], statics[None])


def test_feedforward_kernel_runs_inside_user_numba_code(tanaka, rng):
    ff = FeedForward(tanaka)
    q = random_poses(rng, tanaka, 50)
    qd, qdd = rng.normal(size=(50, 6)), rng.normal(size=(50, 6))
    kernel = ff.kernel

    @njit
    def loop(state, q, qd, qdd, out):
        worst = 0
        for i in range(q.shape[0]):
            worst = max(worst, kernel(state, q[i], qd[i], qdd[i], out[i]))
        return worst

    out = np.empty((50, 6))
    assert loop(ff.state, q, qd, qdd, out) == FeedForward.OK
    np.testing.assert_array_equal(out, np.array([ff(q[i], qd[i], qdd[i]) for i in range(50)]))
    q[7] = tanaka.neutral_pose
    q[7, 5] = np.pi / 2  # singular; without leg limits not cleared by the plausibility screen
    assert loop(ff.state, q, qd, qdd, out) == FeedForward.IMPLAUSIBLE
    assert isinstance(ff.describe(FeedForward.IMPLAUSIBLE, q[7], qd[7], qdd[7]), SingularPoseError)
    limited = FeedForward(tanaka.with_leg_limits((0.01, 1.0)))  # limits: no screen
    assert loop(limited.state, q, qd, qdd, out) == FeedForward.SINGULAR
    assert np.isnan(out[7]).all()


def test_feedforward_errors_match_leg_forces(tanaka):
    ff = FeedForward(tanaka)
    pose = tanaka.neutral_pose.copy()
    pose[5] = np.pi / 2
    with pytest.raises(SingularPoseError) as today:
        leg_forces(tanaka, pose)
    with pytest.raises(SingularPoseError) as fast:
        ff(pose)
    assert str(fast.value) == str(today.value)
    limited = tanaka.with_leg_limits((0.18, 0.2))
    far = tanaka.neutral_pose + [0, 0, 0.05, 0, 0, 0]
    with pytest.raises(UnreachablePoseError) as today:
        leg_forces(limited, far)
    with pytest.raises(UnreachablePoseError) as fast:
        FeedForward(limited)(far)
    assert str(fast.value) == str(today.value)
    bad = tanaka.neutral_pose.copy()
    bad[3] = np.nan
    with pytest.raises(MotionError, match=r"pose: every value must be finite; pose\[3\] is nan"):
        ff(bad)
    with pytest.raises(MotionError, match=r"pose_accel: every value must be finite; pose_accel\[0\] is inf"):
        ff(tanaka.neutral_pose, None, [np.inf, 0, 0, 0, 0, 0])
    with pytest.raises(MotionError, match=r"FeedForward: pose, pose_rate, pose_accel and out must have shape \(6,\)"):
        ff(tanaka.neutral_pose[:5])
    with pytest.raises(MotionError, match=r"pose: expected shape \(6,\), got \(1, 6\); FeedForward takes one pose per call"):
        ff(tanaka.neutral_pose[None])
    with pytest.raises(MotionError, match="pose_rate: expected 6 numbers, got 'fast'"):
        ff(tanaka.neutral_pose, "fast")
    with pytest.raises(ShapeError, match="out: expected a writeable C-contiguous float64 array of shape"):
        ff(tanaka.neutral_pose, out=np.empty(6, dtype=np.float32))


def test_feedforward_refuses_implausible_poses_as_leg_forces(tanaka, rng):
    """Without leg limits FeedForward screens plausibility; what the screen does not clear,
    leg_forces decides (the mirror-image assembly, crossing legs, absurd lengths)."""
    ff = FeedForward(tanaka)
    mirror = tanaka.neutral_pose * [1, 1, -1, 1, 1, 1]  # the platform below the base
    long = tanaka.neutral_pose + [0, 0, 20 * tanaka.size, 0, 0, 0]
    for pose in (mirror, long):
        with pytest.raises(UnreachablePoseError) as today:
            leg_forces(tanaka, pose)
        with pytest.raises(UnreachablePoseError) as fast:
            ff(pose)
        assert str(fast.value) == str(today.value)
        out = np.empty(6)
        assert ff.kernel(ff.state, pose, np.zeros(6), np.zeros(6), out) == FeedForward.IMPLAUSIBLE
        assert str(ff.describe(FeedForward.IMPLAUSIBLE, pose)) == str(today.value)
    # yaw past 90 deg: pairs of legs change sides, which the screen does not clear, but a single
    # pose has no previous sample to cross from: leg_forces accepts it, and so does FeedForward
    turned = tanaka.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2 + 0.3]
    out = np.empty(6)
    assert ff.kernel(ff.state, turned, np.zeros(6), np.zeros(6), out) == FeedForward.IMPLAUSIBLE
    assert ff.describe(FeedForward.IMPLAUSIBLE, turned) is None
    np.testing.assert_array_equal(ff(turned), leg_forces(tanaka, turned))
    q = random_poses(rng, tanaka, 30)
    _close(np.array([ff(p) for p in q]), leg_forces(tanaka, q))
    out = np.empty(6)
    assert ff.kernel(ff.state, q[0], np.zeros(6), np.zeros(6), out) == FeedForward.OK


def test_feedforward_refuses_what_it_does_not_cover(tanaka):
    with pytest.raises(ModelError, match="FeedForward: the hexapod has legs with mass"):
        FeedForward(tanaka.with_legs(LegModel(cylinder_mass=1.0, cylinder_com=0.05, cylinder_inertia=1e-3,
                                              piston_mass=0.5, piston_com=0.05, piston_inertia=1e-3)))
    with pytest.raises(ModelError, match="FeedForward: loads must be constant"):
        FeedForward(tanaka, loads=[ExternalLoad(force=np.zeros((5, 3)))])
    with pytest.raises(TypeError, match="hexapod: expected a hexadyn.Hexapod"):
        FeedForward("tanaka")
