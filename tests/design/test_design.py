"""Design analyses, each checked against an independent computation."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from conftest import symmetric_hexapod
from hexadyn import ActuatorLimits, Hexapod, LegModel, ModelError, Motion, RigidBody, Sinusoid, _kernels, design, inverse_dynamics

LIMITS = ActuatorLimits(stroke=(0.16, 0.26), speed=0.5, force=60.0)


def _lengths_numpy(hexapod, poses):
    R = Rotation.from_euler("xyz", poses[:, 3:]).as_matrix()
    A = poses[:, None, :3] + np.einsum("nij,kj->nki", R, hexapod.platform_joints)
    return np.linalg.norm(A - hexapod.base_joints, axis=2)


def test_stroke_feasibility_matches_numpy(tanaka, rng):
    q = tanaka.neutral_pose + np.concatenate([rng.uniform(-0.08, 0.08, (5000, 3)), rng.uniform(-0.4, 0.4, (5000, 3))], 1)
    f = design.feasible(tanaka, q, LIMITS)
    L = _lengths_numpy(tanaka, q)
    np.testing.assert_array_equal(f.ok, ((L >= 0.16) & (L <= 0.26)).all(axis=1))
    short = np.flatnonzero(f.code == 1)
    assert short.size and all(L[n, f.leg[n] - 1] < 0.16 for n in short)
    assert f.describe(int(short[0])).startswith(f"leg {f.leg[short[0]]}: leg too short")


def test_joint_angle_limits(tanaka, rng):
    q = tanaka.neutral_pose + np.concatenate([rng.uniform(-0.05, 0.05, (3000, 3)), rng.uniform(-0.3, 0.3, (3000, 3))], 1)
    joints = design.JointLimits(base_max_angle=np.deg2rad(55), platform_max_angle=np.deg2rad(50))
    f = design.feasible(tanaka, q, joints=joints)
    # independent: angle between the leg and +z at the base, and -leg and R(-z) at the platform
    R = Rotation.from_euler("xyz", q[:, 3:]).as_matrix()
    A = q[:, None, :3] + np.einsum("nij,kj->nki", R, tanaka.platform_joints)
    u = A - tanaka.base_joints
    u /= np.linalg.norm(u, axis=2, keepdims=True)
    base = np.degrees(np.arccos(u[..., 2]))
    plat = np.degrees(np.arccos(np.einsum("nkj,nj->nk", -u, -R[:, :, 2])))
    expect = (base <= 55).all(1) & (plat <= 50).all(1)
    np.testing.assert_array_equal(f.ok, expect)
    assert {3, 4} <= set(np.unique(f.code))


def test_segment_distance_against_dense_sampling(rng):
    s = np.linspace(0, 1, 801)
    for _ in range(30):
        p1, q1, p2, q2 = rng.normal(size=(4, 3))
        P = p1 + s[:, None] * (q1 - p1)
        Q = p2 + s[:, None] * (q2 - p2)
        brute = np.linalg.norm(P[:, None] - Q[None], axis=2).min()
        d = _kernels._segment_distance(*p1, *q1, *p2, *q2)
        assert d <= brute + 1e-12 and d >= brute - 5e-3
    # parallel segments 1 apart, and crossing segments
    assert _kernels._segment_distance(0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0) == pytest.approx(1.0)
    assert _kernels._segment_distance(-1, 0, 0, 1, 0, 0, 0, -1, 0.5, 0, 1, 0.5) == pytest.approx(0.5)


def test_clearance_check_flags_the_closest_pair(tanaka):
    # the joints of legs 1 and 2 are 80 mm apart on the platform: a 90 mm capsule collides there
    f = design.feasible(tanaka, tanaka.neutral_pose, clearance=0.09)
    assert f.code[0] == 5 and (f.leg[0], f.other_leg[0]) in ((1, 2), (3, 4), (5, 6), (1, 6), (2, 3), (4, 5))
    assert design.feasible(tanaka, tanaka.neutral_pose, clearance=0.02).ok[0]


def _grid_volume(hexapod, box, n, lo_len, hi_len):
    axes = [np.linspace(box[0, k], box[1, k], n, endpoint=False) + (box[1, k] - box[0, k]) / (2 * n) for k in range(3)]
    P = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    poses = np.concatenate([P, np.zeros_like(P)], axis=1)
    L = _lengths_numpy(hexapod, poses)
    inside = ((L >= lo_len) & (L <= hi_len)).all(axis=1)
    inside &= ((P[:, None, 2] + hexapod.platform_joints[:, 2]) > hexapod.base_joints[:, 2]).all(axis=1)  # above the base
    return inside.mean() * np.prod(box[1] - box[0])


def test_workspace_volume_against_an_independent_grid_with_convergence(tanaka):
    w = design.workspace_volume(tanaka, LIMITS, samples=2**18)
    c = tanaka.base_joints - tanaka.platform_joints  # independent box: every leg within 0.26 m
    box = np.array([(c - 0.26).max(axis=0), (c + 0.26).min(axis=0)])
    g1 = _grid_volume(tanaka, box, 50, 0.16, 0.26)
    g2 = _grid_volume(tanaka, box, 100, 0.16, 0.26)
    grid_err = abs(g2 - g1)  # the midpoint grid converges ~ h: the finer one is within this
    assert abs(w.volume - g2) < 4 * w.standard_error + grid_err
    assert w.relative_error < 5e-3
    # convergence of the randomised QMC estimate
    coarse = design.workspace_volume(tanaka, LIMITS, samples=2**13)
    assert w.standard_error < 0.5 * coarse.standard_error
    assert abs(coarse.volume - w.volume) < 4 * (coarse.standard_error + w.standard_error)


def test_workspace_points_respect_the_limits_and_box_contains_all(tanaka, rng):
    w = design.workspace_volume(tanaka, LIMITS, samples=2**15)
    poses = np.concatenate([w.points, np.zeros_like(w.points)], axis=1)
    L = _lengths_numpy(tanaka, poses)
    assert len(w.points) > 1000 and ((L >= 0.16) & (L <= 0.26)).all()
    # only the workspace above the base: every platform joint above its base joint
    A_z = w.points[:, None, 2] + tanaka.platform_joints[:, 2]
    assert (A_z > tanaka.base_joints[:, 2]).all()
    # no feasible point lies outside the box: sample a larger box
    big = w.box.mean(0) + (w.box - w.box.mean(0)) * 1.5
    P = big[0] + rng.uniform(size=(200000, 3)) * (big[1] - big[0])
    ok = design.feasible(tanaka, np.concatenate([P, np.zeros_like(P)], axis=1), LIMITS).ok
    ok &= ((P[:, None, 2] + tanaka.platform_joints[:, 2]) > tanaka.base_joints[:, 2]).all(axis=1)  # above the base
    inside = ((P >= w.box[0]) & (P <= w.box[1])).all(axis=1)
    assert ok.any() and not (ok & ~inside).any()


def test_orientation_zero_versus_rotated(tanaka):
    v0 = design.workspace_volume(tanaka, LIMITS, samples=2**16)
    plus = design.workspace_volume(tanaka, LIMITS, orientation=(0, 0, 0.2), samples=2**16)
    minus = design.workspace_volume(tanaka, LIMITS, orientation=(0, 0, -0.2), samples=2**16)
    # the platform is mirror-symmetric in y, which maps yaw to -yaw
    assert abs(plus.volume - minus.volume) < 4 * (plus.standard_error + minus.standard_error)
    assert plus.volume < v0.volume - 4 * (plus.standard_error + v0.standard_error)


def test_travel_ranges_are_tight(tanaka):
    r = design.travel_ranges(tanaka, LIMITS, tol=1e-9)
    for axis, (neg, pos) in r.items():
        j = "x y z roll pitch yaw".split().index(axis)
        for value, sign in ((neg, -1), (pos, 1)):
            q = tanaka.neutral_pose.copy()
            q[j] = tanaka.neutral_pose[j] + value
            assert design.feasible(tanaka, q, LIMITS).ok[0]
            q[j] += sign * 1e-6
            assert not design.feasible(tanaka, q, LIMITS).ok[0]


def test_inscribed_sphere_and_box(tanaka, rng):
    r = design.inscribed_sphere(tanaka, LIMITS)
    ranges = design.travel_ranges(tanaka, LIMITS)
    assert 0 < r <= min(abs(v) for k in "xyz" for v in ranges[k])
    d = rng.normal(size=(20000, 3))
    d *= (r * rng.uniform(size=(20000, 1)) ** (1 / 3)) / np.linalg.norm(d, axis=1, keepdims=True)
    inside = np.concatenate([tanaka.neutral_pose[:3] + d, np.zeros_like(d)], axis=1)
    assert design.feasible(tanaka, inside, LIMITS).ok.all()
    bigger = np.concatenate([tanaka.neutral_pose[:3] + d * 1.05 / np.linalg.norm(d, axis=1, keepdims=True) * r, np.zeros_like(d)], axis=1)
    assert not design.feasible(tanaka, bigger, LIMITS).ok.all()
    half = design.inscribed_box(tanaka, LIMITS)
    corners = np.array(np.meshgrid(*[[-1, 1]] * 3)).reshape(3, -1).T * half
    assert design.feasible(tanaka, np.concatenate([tanaka.neutral_pose[:3] + corners, np.zeros_like(corners)], axis=1), LIMITS).ok.all()


def test_scaled_condition_number_is_unit_free(symmetric):
    k = 1000.0  # the same hexapod in millimetres
    big = Hexapod(base_joints=symmetric.base_joints * k, platform_joints=symmetric.platform_joints * k,
                  platform=symmetric.platform, neutral_pose=symmetric.neutral_pose * [k, k, k, 1, 1, 1])
    q = symmetric.neutral_pose + [0.01, -0.02, 0.01, 0.1, -0.05, 0.2]
    q_big = q * [k, k, k, 1, 1, 1]
    assert design.scaled_condition_number(big, q_big) == pytest.approx(design.scaled_condition_number(symmetric, q), rel=1e-10)
    from hexadyn import condition_number

    assert abs(condition_number(big, q_big) / condition_number(symmetric, q) - 1) > 0.5  # unscaled is not


def test_singularity_guard(tanaka):
    q = tanaka.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]  # singular for the paper's platform
    f = design.feasible(tanaka, np.stack([tanaka.neutral_pose, q]), max_condition=1e4)
    assert f.code.tolist() == [0, 6]
    worst = design.nearest_singularity(tanaka, Motion.sinusoidal(tanaka, {"yaw": Sinusoid(np.pi / 2, 0.5)}, duration=1.0, sample_rate=400))
    assert worst["condition_number"] > 1e3 and worst["time_s"] == pytest.approx(0.5, abs=0.01)


def _fine_violations(hexapod, limits, axis, amplitude, f):
    t = np.linspace(0, 1 / f, 4097)
    m = Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, f)}, time=t)
    out = set()
    L = inverse_dynamics(hexapod, m, on_singular="nan")
    lo, hi = np.array(limits.stroke).T
    if ((L.leg_lengths < lo) | (L.leg_lengths > hi)).any():
        out.add("stroke")
    if np.abs(L.leg_velocities).max() > limits.speed:
        out.add("speed")
    if np.abs(L.leg_forces).max() > limits.force:
        out.add("force")
    return out


def test_motion_envelope_amplitudes_are_tight(tanaka):
    heavy = tanaka.with_payload(RigidBody.point_mass(8.0, (0, 0, 0.05))).with_legs(LegModel(cylinder_mass=1.0, cylinder_com=0.07, piston_mass=0.4, piston_com=0.09))
    limits = ActuatorLimits(stroke=(0.16, 0.26), speed=0.4, force=150.0)
    env = design.motion_envelope(heavy, limits, frequencies=[0.5, 3.0, 8.0], axes=("x", "yaw"), rtol=1e-5)
    t = env.table
    assert set(t.binding) >= {"stroke", "speed"} or set(t.binding) >= {"stroke", "force"}
    for row in t.itertuples():
        assert _fine_violations(heavy, limits, row.axis, row.amplitude, row.frequency_Hz) == set()
        assert row.binding in _fine_violations(heavy, limits, row.axis, row.amplitude * 1.01, row.frequency_Hz)
    assert env.amplitude("surge", 3.0) == pytest.approx(float(t[(t.axis == "x") & (t.frequency_Hz == 3.0)].amplitude.iloc[0]))


def test_payload_capacity_puts_the_worst_leg_exactly_at_its_rating(tanaka, rng):
    limits = ActuatorLimits(force=80.0)
    com = (0.03, -0.02, 0.1)
    poses = tanaka.neutral_pose + np.concatenate([rng.uniform(-0.03, 0.03, (20, 3)), rng.uniform(-0.1, 0.1, (20, 3))], 1)
    cap = design.payload_capacity(tanaka, limits, Motion.at_rest(poses), com=com)
    F = inverse_dynamics(tanaka.with_payload(RigidBody.point_mass(cap.capacity, com)), Motion.at_rest(poses)).leg_forces
    assert np.abs(F).max() == pytest.approx(80.0, rel=1e-9)
    assert np.abs(F[cap.sample, cap.leg[cap.sample] - 1]) == pytest.approx(80.0, rel=1e-9)
    # per pose too
    for n in range(3):
        Fn = inverse_dynamics(tanaka.with_payload(RigidBody.point_mass(cap.mass[n], com)), Motion.at_rest(poses[n])).leg_forces
        assert np.abs(Fn).max() == pytest.approx(80.0, rel=1e-9)
    with pytest.raises(ModelError, match="needs ActuatorLimits"):
        design.payload_capacity(tanaka, ActuatorLimits(speed=1.0))


def test_check_motion_names_first_violation(tanaka):
    m = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 1.0)}, duration=1.0, sample_rate=1000)
    res = design.check_motion(tanaka, m, ActuatorLimits(stroke=(0.16, 0.26)))
    L = _lengths_numpy(tanaka, m.pose)
    first = int(np.argmax(((L < 0.16) | (L > 0.26)).any(axis=1)))
    assert not res.feasible and res.sample == first and res.limit in ("leg too short", "leg too long")
    assert f"sample {first}" in res.message
    fast = design.check_motion(tanaka, m, ActuatorLimits(speed=0.3))
    v = inverse_dynamics(tanaka, m).leg_velocities
    n = int(np.argmax((np.abs(v) > 0.3).any(axis=1)))
    assert fast.limit == "speed" and fast.sample == n and abs(v[n, fast.leg - 1]) > 0.3
    assert design.check_motion(tanaka, m, ActuatorLimits(stroke=(0.1, 0.3), speed=5.0, force=1e3)).feasible


def test_sizing_over_a_duty_cycle(tanaka):
    cycle = [
        Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.05, 1.0)}, duration=1.0, sample_rate=200),
        (Motion.sinusoidal(tanaka, {"yaw": Sinusoid(0.3, 0.5)}, duration=2.0, sample_rate=200), RigidBody.point_mass(3.0)),
    ]
    res = design.size_actuators(tanaka, cycle, ActuatorLimits(stroke=(0.16, 0.26), speed=0.3, force=30.0))
    r1 = inverse_dynamics(tanaka, cycle[0])
    r2 = inverse_dynamics(tanaka.with_payload(RigidBody.point_mass(3.0)), cycle[1][0])
    F = np.concatenate([r1.leg_forces, r2.leg_forces])
    # RMS in continuous time: the time average over the whole cycle (trapezoid rule)
    energy = sum(np.trapezoid(r.leg_forces ** 2, r.time, axis=0) for r in (r1, r2))
    rms = np.sqrt(energy / (r1.time[-1] - r1.time[0] + r2.time[-1] - r2.time[0]))
    for i, leg in enumerate(res.legs):
        assert leg["peak_force_N"] >= np.abs(F[:, i]).max()
        assert leg["peak_force_N"] == pytest.approx(np.abs(F[:, i]).max(), rel=1e-4)  # 200 samples per second
        assert leg["rms_force_N"] == pytest.approx(rms[i])
    checks = res.checks
    force_rows = checks[checks.quantity == "force"]
    assert (force_rows.passes == (force_rows.required <= 30.0)).all()
    assert res.passes == bool(checks.passes.all())
