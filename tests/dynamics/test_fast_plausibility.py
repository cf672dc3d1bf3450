"""The fast path's in-kernel plausibility screen (hexapods without leg limits, issue 13).

The lean kernel screens every pose; only if one fails the screen does the exact check of
issue 11 run.  So: the screen must never pass an implausible pose (soundness, per pose and
per batch), the errors must be the exact check's (same type, message, sample, leg), and the
forces must not depend on the screen at all (bit for bit).  No wall-clock checks.
"""

import numpy as np
import pytest

import hexadyn.dynamics.fast as fast
from conftest import random_hexapod, random_poses, symmetric_hexapod
from hexadyn import Motion, Sinusoid, UnreachablePoseError, inverse_dynamics, leg_forces
from hexadyn._kernels import lean
from hexadyn.kinematics.inverse import implausible, kinematics_arrays


def _hexapods(rng):
    yield symmetric_hexapod()  # coplanar leg pairs at the neutral pose: the screen's hard case
    for _ in range(3):
        yield random_hexapod(rng)


def _margins(hexapod, q, split=False, modes=None):
    margin = np.empty(q.shape[0])
    C = fast.pack_constants(hexapod, np.zeros(3))
    P = fast.pack_plausibility(hexapod).copy()
    if modes is not None:
        P[-15:] = modes
    lean.plausibility_margins(np.ascontiguousarray(q), C, P, margin, split)
    return margin


def _wild_poses(rng, hexapod, n):
    """Poses from plausible to absurd: large translations and rotations, through the base."""
    L0 = hexapod.neutral_leg_lengths.max()
    q = hexapod.neutral_pose + np.column_stack([
        rng.normal(0, 0.6 * L0, (n, 3)) * rng.choice([0.1, 1.0, 5.0], (n, 1)),
        rng.normal(0, 0.8, (n, 3)) * rng.choice([0.1, 1.0, 3.0], (n, 1)),
    ])
    return q


@pytest.mark.parametrize("seed", range(3))
def test_screen_never_passes_an_implausible_pose(seed):
    rng = np.random.default_rng(seed)
    for hexapod in _hexapods(rng):
        q = np.concatenate([_wild_poses(rng, hexapod, 600), random_poses(rng, hexapod, 200)])
        margin = _margins(hexapod, q)
        L, _, _, J = kinematics_arrays(hexapod, q)
        bad = np.array([implausible(hexapod, L[k:k + 1], J[k:k + 1]) is not None for k in range(q.shape[0])])
        assert bad.any() and (~bad).any()  # both kinds are exercised
        assert np.all(margin[bad] <= 0.0), "the screen passed an implausible pose"
        assert np.mean(margin[~bad] > 0.0) > 0.5  # and it is not trivially "all suspect"


@pytest.mark.parametrize("seed", range(3))
def test_split_screen_decides_as_the_whole_screen(seed):
    """The batches run the split screen (one test per pair first, both only where it fails in
    a block of lanes): it clears exactly the poses the whole screen clears, whatever the
    pair modes (each test's margin is at most the pair's), so also with random modes.

    Blocks mix plausible and wild poses so that both the cheap test alone and its fallback
    to both tests run.
    """
    rng = np.random.default_rng(70 + seed)
    for hexapod in list(_hexapods(rng)) + [random_hexapod(rng) for _ in range(2)]:
        mixed = np.concatenate([random_poses(rng, hexapod, 600), _wild_poses(rng, hexapod, 600)])
        q = np.concatenate([random_poses(rng, hexapod, 640), mixed[rng.permutation(mixed.shape[0])]])
        whole = _margins(hexapod, q)
        assert (whole > 0).any() and (whole <= 0).any()
        np.testing.assert_array_equal(_margins(hexapod, q, split=True) > 0, whole > 0)
        modes = rng.choice([lean.SIDE_FIRST, lean.CLOSEST_FIRST, lean.BOTH], 15)
        np.testing.assert_array_equal(_margins(hexapod, q, split=True, modes=modes) > 0, whole > 0)


@pytest.mark.parametrize("seed", range(2))
def test_feedforward_screen_decides_as_the_whole_screen(seed):
    """FeedForward's scalar one-pose screen flags (IMPLAUSIBLE) exactly the poses the whole
    screen does not clear, checked before the condition number."""
    from hexadyn import FeedForward

    rng = np.random.default_rng(90 + seed)
    for hexapod in _hexapods(rng):
        q = np.concatenate([random_poses(rng, hexapod, 100), _wild_poses(rng, hexapod, 300)])
        whole = _margins(hexapod, q)
        ff = FeedForward(hexapod, max_condition=1e300)
        out, zero = np.empty(6), np.zeros(6)
        status = np.array([ff.kernel(ff.state, np.ascontiguousarray(p), zero, zero, out) for p in q])
        assert (status == FeedForward.IMPLAUSIBLE).any() and (status == FeedForward.OK).any()
        np.testing.assert_array_equal(status == FeedForward.IMPLAUSIBLE, ~(whole > 0))


def test_split_screen_modes_follow_the_neutral_pose(tanaka):
    """Tanaka's symmetric leg pairs meet at the neutral pose: their closest points decide."""
    from hexadyn.kinematics.inverse import _plausible_data

    data = _plausible_data(tanaka)
    modes = fast.pack_plausibility(tanaka)[-15:]
    assert lean.PLAUS_SIZE == fast.pack_plausibility(tanaka).shape[0]
    np.testing.assert_array_equal(modes == lean.SIDE_FIRST, data.clear0 | ~data.valid)
    assert (modes == lean.CLOSEST_FIRST).sum() == 9 and (modes == lean.SIDE_FIRST).sum() == 6


@pytest.mark.parametrize("seed", range(4))
def test_screen_never_passes_a_crossing_batch(seed):
    """Smooth motions whose poses all pass the screen pass the exact (stateful) check too."""
    rng = np.random.default_rng(100 + seed)
    passed = failed = 0
    for hexapod in _hexapods(rng):
        for _ in range(6):
            amp = {"x": rng.uniform(0, 0.3), "yaw": rng.uniform(0, 3.0), "roll": rng.uniform(0, 1.0)}
            m = Motion.sinusoidal(hexapod, {k: Sinusoid(v, rng.uniform(0.2, 1.0)) for k, v in amp.items()},
                                  duration=2.0, sample_rate=200)
            L, _, _, J = kinematics_arrays(hexapod, m.pose)
            exact = implausible(hexapod, L, J)
            if np.all(_margins(hexapod, m.pose) > 0.0):
                assert exact is None
                passed += 1
            else:
                failed += 1
    assert passed and failed


def _errors(hexapod, motion, **kw):
    with pytest.raises(UnreachablePoseError) as slow:
        inverse_dynamics(hexapod, motion, on_singular="nan")
    with pytest.raises(UnreachablePoseError) as quick:
        inverse_dynamics(hexapod, motion, on_singular="nan", outputs=("leg_forces",), **kw)
    return slow.value, quick.value


def _same(a, b):
    assert str(a) == str(b)
    assert (a.sample, a.leg, a.length, a.limits) == (b.sample, b.leg, b.length, b.limits)
    np.testing.assert_array_equal(a.pose, b.pose)


@pytest.mark.parametrize("parallel", [False, True])
@pytest.mark.parametrize("case", ["heave", "surge", "yaw", "yaw+heave"])
def test_implausible_errors_are_the_full_paths(tanaka, case, parallel):
    axes = {"heave": {"z": Sinusoid(0.3, 1.0)}, "surge": {"x": Sinusoid(90.0, 1.0)},
            "yaw": {"yaw": Sinusoid(np.deg2rad(160), 0.5)},
            "yaw+heave": {"yaw": Sinusoid(np.deg2rad(95), 0.5), "z": Sinusoid(0.3, 0.7)}}[case]
    m = Motion.sinusoidal(tanaka, axes, duration=1.0, sample_rate=400)
    _same(*_errors(tanaka, m, parallel=parallel))


@pytest.mark.parametrize("seed", range(4))
def test_implausible_errors_random(seed):
    rng = np.random.default_rng(200 + seed)
    hexapod = random_hexapod(rng)
    n = int(rng.integers(50, 400))
    q = random_poses(rng, hexapod, n)
    bad = rng.choice(n, int(rng.integers(1, 4)), replace=False)
    q[bad] = _wild_poses(rng, hexapod, bad.size) * [1, 1, 1, 3, 3, 3]
    q[bad, 2] = -np.abs(q[bad, 2]) - 1.0  # below the base: implausible whatever else
    m = Motion(np.arange(n) * 1e-2, q, rng.normal(0, 1, (n, 6)), rng.normal(0, 5, (n, 6)))
    _same(*_errors(hexapod, m, parallel=bool(seed % 2)))
    with pytest.raises(UnreachablePoseError) as slow:
        hexadyn_leg_forces_slow(hexapod, q)
    with pytest.raises(UnreachablePoseError) as quick:
        leg_forces(hexapod, q)
    _same(slow.value, quick.value)


def hexadyn_leg_forces_slow(hexapod, q):
    """leg_forces as the full path computes it (the reference of the messages)."""
    from hexadyn.dynamics.inverse import STANDARD_GRAVITY, _solve, gravity_vector

    z = np.zeros_like(q)
    return _solve(hexapod, q, z, z, (), gravity_vector(STANDARD_GRAVITY), 1e8, "raise", None, "pose")[6]


@pytest.mark.parametrize("seed", range(3))
def test_forces_do_not_depend_on_the_screen(seed, monkeypatch):
    """Screened, unscreened (wide leg limits) and sent to the exact check: the same bits."""
    rng = np.random.default_rng(300 + seed)
    hexapod = random_hexapod(rng)
    n = 500
    m = Motion(np.arange(n) * 1e-3, random_poses(rng, hexapod, n), rng.normal(0, 1, (n, 6)), rng.normal(0, 9, (n, 6)))
    screened = inverse_dynamics(hexapod, m, outputs=("leg_forces",), on_singular="nan").leg_forces
    wide = hexapod.with_leg_limits((1e-6, 1e6))
    unscreened = inverse_dynamics(wide, m, outputs=("leg_forces",), on_singular="nan").leg_forces
    np.testing.assert_array_equal(screened, unscreened)
    monkeypatch.setattr(fast, "_SIDE_TOL", 1e6)  # every pose suspect: the exact check runs, and passes
    fresh = random_hexapod(np.random.default_rng(300 + seed))
    assert np.all(_margins(fresh, m.pose) <= 0.0)
    checked = inverse_dynamics(fresh, m, outputs=("leg_forces",), on_singular="nan").leg_forces
    np.testing.assert_array_equal(screened, checked)


# -- leg_forces of one pose: the pre-bound call ------------------------------------------------
def _leg_model(rng):
    from hexadyn import LegModel

    return LegModel(cylinder_mass=rng.uniform(0.1, 1.0), cylinder_com=rng.uniform(0.02, 0.1),
                    piston_mass=rng.uniform(0.05, 0.5), piston_com=rng.uniform(0.02, 0.1))


@pytest.mark.parametrize("seed", range(4))
def test_one_pose_leg_forces_are_the_full_paths_bit_for_bit(seed):
    rng = np.random.default_rng(400 + seed)
    hexapod = random_hexapod(rng)
    variants = [hexapod, hexapod.with_leg_limits((1e-3, 10.0)), hexapod.with_legs(_leg_model(rng))]
    for h in variants:
        q = random_poses(rng, h, 20)
        qd, qdd = rng.normal(0, 1, (20, 6)), rng.normal(0, 9, (20, 6))
        gravity = float(rng.uniform(0, 20))
        full = leg_forces(h, q, qd, qdd, gravity=gravity)  # the batch form: the full path
        for k in range(20):
            np.testing.assert_array_equal(leg_forces(h, q[k], qd[k], qdd[k], gravity=gravity), full[k])
        np.testing.assert_array_equal(leg_forces(h, q[0]), leg_forces(h, q[:1])[0])


def _same_error(fn_one, fn_full, kind):
    with pytest.raises(kind) as one:
        fn_one()
    with pytest.raises(kind) as full:
        fn_full()
    assert type(one.value) is type(full.value)
    assert str(one.value) == str(full.value)


def test_one_pose_leg_forces_errors_are_the_full_paths(tanaka):
    """The reference: the same call with lists (not float64 arrays), which takes the full path."""
    from hexadyn import ModelError, MotionError, SingularPoseError

    def both(h, pose, rate=None, kind=UnreachablePoseError, **kw):
        _same_error(lambda: leg_forces(h, pose, rate, **kw),
                    lambda: leg_forces(h, pose.tolist(), None if rate is None else rate.tolist(), **kw), kind)

    bad = tanaka.neutral_pose.copy()
    bad[2] = np.nan
    both(tanaka, bad, kind=MotionError)
    rate = np.zeros(6)
    rate[4] = np.inf
    both(tanaka, tanaka.neutral_pose, rate, kind=MotionError)
    both(tanaka, tanaka.neutral_pose + [0, 0, -0.2, 0, 0, 0])  # through the base plane
    both(tanaka, tanaka.neutral_pose + [11 * tanaka.neutral_leg_lengths.max(), 0, 0, 0, 0, 0])  # too long
    both(tanaka.with_leg_limits((0.18, 0.21)), tanaka.neutral_pose + [0, 0, 0.05, 0, 0, 0])
    both(tanaka, tanaka.neutral_pose, kind=ModelError, max_condition=0.5)
    both(tanaka, tanaka.neutral_pose, kind=ModelError, gravity=float("nan"))
    wide = tanaka.with_leg_limits((0.01, 1.0))  # yaw 90 deg: singular (implausible without limits)
    sing = wide.neutral_pose.copy()
    sing[5] = np.pi / 2
    both(wide, sing, kind=SingularPoseError)
    both(tanaka, sing, kind=SingularPoseError)
