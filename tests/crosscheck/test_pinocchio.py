"""hexadyn's inverse dynamics against Pinocchio's RNEA on a free-flyer model, to ~1e-9.

Pinocchio is fed from an independent derivation (scipy rotations, a separate angular-rate
construction, its own inertia sums, its own leg Jacobian), see
:mod:`hexadyn.crosscheck.pinocchio_model`.  All randomness is seeded.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

pin = pytest.importorskip(
    "pinocchio",
    reason="Pinocchio (PyPI 'pin') is needed for the cross-check: pip install -e '.[test]' (hexadyn[test])",
)

import hexadyn  # noqa: E402
from hexadyn import ExternalLoad, Hexapod, Motion, inverse_dynamics, presets  # noqa: E402
from hexadyn.crosscheck import pinocchio_model as pm  # noqa: E402
from crosscheck_random import random_body, random_gravity, random_symmetric, with_random_payloads  # noqa: E402

pytestmark = pytest.mark.crosscheck

RTOL = 1e-9
G0 = 9.80665


# -- random inputs -------------------------------------------------------------------------


def random_poses(rng, hexapod: Hexapod, n: int) -> np.ndarray:
    offset = np.column_stack(
        [rng.uniform(-0.06, 0.06, (n, 3)), np.deg2rad(rng.uniform(-20.0, 20.0, (n, 3)))]
    )
    return hexapod.neutral_pose + offset


def random_motion(rng, hexapod: Hexapod, n: int) -> Motion:
    """Random poses with rates and accelerations spanning 1e-2 ... 1e2 times a typical value."""
    pose = random_poses(rng, hexapod, n)
    scale = 10.0 ** rng.uniform(-2.0, 2.0, (n, 1))
    rate = scale * np.column_stack([rng.normal(0.0, 0.3, (n, 3)), rng.normal(0.0, 1.0, (n, 3))])
    scale = 10.0 ** rng.uniform(-2.0, 2.0, (n, 1))
    accel = scale * np.column_stack([rng.normal(0.0, 5.0, (n, 3)), rng.normal(0.0, 20.0, (n, 3))])
    return Motion(np.arange(n, dtype=float), pose, rate, accel)


def random_loads(rng, n: int, k: int | None = None) -> list[ExternalLoad]:
    k = int(rng.integers(1, 4)) if k is None else k
    loads = []
    for j in range(k):
        rows = n if rng.random() < 0.5 else None
        force = rng.normal(0.0, 100.0, (3,) if rows is None else (rows, 3))
        moment = rng.normal(0.0, 20.0, (3,) if rng.random() < 0.5 else (n, 3))
        point = rng.uniform(-0.6, 0.6, 3)
        frame = ("base", "platform")[j % 2] if k > 1 else str(rng.choice(["base", "platform"]))
        loads.append(ExternalLoad(force=force, moment=moment, point=point, frame=frame, name=f"load {j}"))
    return loads


# -- comparisons -----------------------------------------------------------------------------


def _max_rel(actual, expected, scale):
    return float(np.max(np.abs(actual - expected)) / scale)


def assert_wrench_close(actual, expected, length: float, rtol: float = RTOL):
    """Forces to rtol * max|force|-equivalent, moments to the same times ``length`` [m]."""
    actual, expected = np.asarray(actual), np.asarray(expected)
    scale = max(
        float(np.max(np.linalg.norm(expected[:, :3], axis=1))),
        float(np.max(np.linalg.norm(expected[:, 3:], axis=1))) / length,
        1e-300,
    )
    np.testing.assert_allclose(actual[:, :3], expected[:, :3], rtol=rtol, atol=rtol * scale, err_msg="force")
    np.testing.assert_allclose(actual[:, 3:], expected[:, 3:], rtol=rtol, atol=rtol * scale * length, err_msg="moment")
    return max(_max_rel(actual[:, :3], expected[:, :3], scale), _max_rel(actual[:, 3:], expected[:, 3:], scale * length))


def assert_forces_close(actual, expected, rtol: float = RTOL):
    scale = max(float(np.max(np.abs(expected))), 1e-300)
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=rtol * scale, err_msg="leg forces")
    return _max_rel(actual, expected, scale)


def crosscheck(hexapod, motion, loads, gravity):
    """Run both sides and compare the wrench (about O', base axes) and the leg forces."""
    result = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity)
    wrench = pm.platform_wrench(hexapod, motion, loads, gravity)
    forces = pm.leg_forces(hexapod, motion, loads, gravity)
    assert wrench.shape == forces.shape == (len(motion), 6)
    assert_wrench_close(result.platform_wrench, wrench, hexapod.size)
    assert_forces_close(result.leg_forces, forces)
    return result, wrench, forces


# -- the reference itself ------------------------------------------------------------------


def test_reference_kinematics_match_finite_differences():
    """The independent omega_b, alpha_b agree with differences of scipy's rotation matrices."""
    rng = np.random.default_rng(101)
    n, h = 30, 1e-5
    ang0 = np.deg2rad(rng.uniform(-25.0, 25.0, (n, 3)))
    rate = rng.normal(0.0, 2.0, (n, 3))
    acc = rng.normal(0.0, 20.0, (n, 3))

    def angles(t):
        return ang0 + rate * t + 0.5 * acc * t**2

    R = pm.rotation_matrices(angles(0.0))
    Rdot = (pm.rotation_matrices(angles(h)) - pm.rotation_matrices(angles(-h))) / (2 * h)
    W = np.einsum("nji,njk->nik", R, Rdot)  # [omega_b]x = R^T Rdot
    omega_fd = np.column_stack([W[:, 2, 1], W[:, 0, 2], W[:, 1, 0]])
    omega, alpha = pm.body_rates(angles(0.0), rate, acc)
    np.testing.assert_allclose(omega, omega_fd, rtol=0, atol=1e-8 * np.abs(omega).max())
    w_plus, _ = pm.body_rates(angles(h), rate + acc * h, acc)
    w_minus, _ = pm.body_rates(angles(-h), rate - acc * h, acc)
    np.testing.assert_allclose(alpha, (w_plus - w_minus) / (2 * h), rtol=0, atol=1e-7 * np.abs(alpha).max())
    # the stated closed form (paper Eq. 10)
    phi, theta = ang0[:, 0], ang0[:, 1]
    dphi, dtheta, dpsi = rate.T
    eq10 = np.column_stack(
        [
            dphi - dpsi * np.sin(theta),
            dtheta * np.cos(phi) + dpsi * np.cos(theta) * np.sin(phi),
            -dtheta * np.sin(phi) + dpsi * np.cos(theta) * np.cos(phi),
        ]
    )
    np.testing.assert_allclose(omega, eq10, rtol=1e-13, atol=1e-13)


def test_pinocchio_state_is_the_intended_motion():
    """q, v, a as built by the reference give Pinocchio the pose, twist and classical acceleration."""
    rng = np.random.default_rng(102)
    hexapod = presets.tanaka2015()
    motion = random_motion(rng, hexapod, 25)
    model = pm.build_model(hexapod)
    data = model.createData()
    q, qd, qdd = motion.pose, motion.pose_rate, motion.pose_accel
    config, velocity, accel, R_state = pm.pinocchio_state(motion)
    assert config.shape == (25, 7) and velocity.shape == accel.shape == (25, 6)
    R = Rotation.from_euler("xyz", q[:, 3:]).as_matrix()
    np.testing.assert_allclose(R_state, R, rtol=0, atol=1e-15)
    omega_b, alpha_b = pm.body_rates(q[:, 3:], qd[:, 3:], qdd[:, 3:])
    for k in range(len(motion)):
        pin.forwardKinematics(model, data, config[k], velocity[k], accel[k])
        placement = data.oMi[1]
        np.testing.assert_allclose(placement.rotation, R[k], atol=1e-14)
        np.testing.assert_allclose(placement.translation, q[k, :3], atol=1e-14)
        twist = pin.getVelocity(model, data, 1, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        np.testing.assert_allclose(twist.linear, qd[k, :3], rtol=1e-12, atol=1e-12 * np.abs(qd[k]).max())
        np.testing.assert_allclose(twist.angular, R[k] @ omega_b[k], rtol=1e-12, atol=1e-14)
        acc = pin.getClassicalAcceleration(model, data, 1, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
        scale = np.abs(qdd[k, :3]).max() + np.abs(qd[k, :3]).max() * np.abs(omega_b[k]).max()
        np.testing.assert_allclose(acc.linear, qdd[k, :3], rtol=1e-12, atol=1e-12 * scale)
        np.testing.assert_allclose(acc.angular, R[k] @ alpha_b[k], rtol=1e-12, atol=1e-12 * np.abs(alpha_b[k]).max())


def test_model_mass_properties_and_gravity():
    """Pinocchio's sum of platform and payloads equals hexadyn's moving body; gravity is set."""
    rng = np.random.default_rng(103)
    hexapod = with_random_payloads(rng, presets.tanaka2015().with_payload(random_body(rng)), 3)
    model = pm.build_model(hexapod)
    body = hexapod.moving_body
    total = model.inertias[1]
    assert total.mass == pytest.approx(body.mass, rel=1e-14)
    np.testing.assert_allclose(total.lever, body.com, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(total.inertia, body.inertia, rtol=1e-12, atol=1e-12 * np.abs(body.inertia).max())
    np.testing.assert_allclose(model.gravity.linear, [0.0, 0.0, -G0], rtol=0, atol=0)
    np.testing.assert_allclose(pm.build_model(hexapod, [1.0, -2.0, 3.0]).gravity.linear, [1.0, -2.0, 3.0])


# -- full inverse dynamics -------------------------------------------------------------------


def test_tanaka2015_random_motion_payloads_gravity_loads():
    rng = np.random.default_rng(201)
    base = presets.tanaka2015()
    worst = 0.0
    for trial in range(12):
        hexapod = base if trial == 0 else with_random_payloads(rng, base)
        motion = random_motion(rng, hexapod, 100)
        loads = [] if trial == 0 else random_loads(rng, len(motion))
        gravity = G0 if trial == 0 else random_gravity(rng)
        result, wrench, forces = crosscheck(hexapod, motion, loads, gravity)
        worst = max(worst, assert_forces_close(result.leg_forces, forces))
    assert worst < RTOL


def test_random_symmetric_geometries():
    rng = np.random.default_rng(202)
    for _ in range(16):
        hexapod = with_random_payloads(rng, random_symmetric(rng), 2)
        motion = random_motion(rng, hexapod, 60)
        crosscheck(hexapod, motion, random_loads(rng, len(motion)), random_gravity(rng))


def test_leg_jacobians_agree():
    """hexadyn's twist Jacobian equals the one built from the joint coordinates."""
    rng = np.random.default_rng(203)
    for hexapod in (presets.tanaka2015(), random_symmetric(rng)):
        pose = random_poses(rng, hexapod, 50)
        np.testing.assert_allclose(hexadyn.jacobian(hexapod, pose), pm.leg_jacobian(hexapod, pose), rtol=0, atol=1e-14)


def test_gravity_part_alone():
    """Zero motion, no loads: the gravity part is all there is, and it matches."""
    rng = np.random.default_rng(301)
    for hexapod in (presets.tanaka2015(), with_random_payloads(rng, presets.tanaka2015()), with_random_payloads(rng, random_symmetric(rng))):
        motion = Motion.at_rest(random_poses(rng, hexapod, 30))
        for gravity in (G0, random_gravity(rng), rng.normal(size=3) * 9.0):
            result = inverse_dynamics(hexapod, motion, gravity=gravity)
            wrench = pm.platform_wrench(hexapod, motion, (), gravity)
            assert_wrench_close(result.wrench_parts[1], wrench, hexapod.size)
            assert_wrench_close(result.platform_wrench, wrench, hexapod.size)
            np.testing.assert_array_equal(result.wrench_parts[[0, 2]], 0.0)
            assert_forces_close(result.leg_force_parts[1], pm.leg_forces(hexapod, motion, (), gravity))


def test_external_part_alone():
    """Zero motion, zero gravity: the external part is all there is, and it matches."""
    rng = np.random.default_rng(302)
    for hexapod in (presets.tanaka2015(), with_random_payloads(rng, random_symmetric(rng))):
        motion = Motion.at_rest(random_poses(rng, hexapod, 30))
        for _ in range(4):
            loads = random_loads(rng, len(motion))
            result = inverse_dynamics(hexapod, motion, loads=loads, gravity=0.0)
            wrench = pm.platform_wrench(hexapod, motion, loads, 0.0)
            assert_wrench_close(result.wrench_parts[2], wrench, hexapod.size)
            np.testing.assert_array_equal(result.wrench_parts[[0, 1]], 0.0)
            assert_forces_close(result.leg_force_parts[2], pm.leg_forces(hexapod, motion, loads, 0.0))


def test_inertial_part_alone():
    """Zero gravity, no loads: the inertial part (large rates and accelerations) matches."""
    rng = np.random.default_rng(303)
    for hexapod in (with_random_payloads(rng, presets.tanaka2015()), with_random_payloads(rng, random_symmetric(rng))):
        motion = random_motion(rng, hexapod, 50)
        result = inverse_dynamics(hexapod, motion, gravity=0.0)
        wrench = pm.platform_wrench(hexapod, motion, (), 0.0)
        assert_wrench_close(result.wrench_parts[0], wrench, hexapod.size)
        assert_forces_close(result.leg_force_parts[0], pm.leg_forces(hexapod, motion, (), 0.0))


@pytest.mark.parametrize("frame", ["platform", "base"])
def test_external_moment_sign_far_off_centre(frame):
    """A force far off-centre at a rotated pose: its moment r x f dominates and must match.

    A sign error in the moment of the load (f x r instead of r x f, or p x f with p not
    rotated, or the platform-frame components not rotated) changes the wrench by far more
    than the tolerance; the guard below checks that this is so for the chosen numbers.
    """
    hexapod = presets.tanaka2015()
    pose = hexapod.neutral_pose + np.array([0.03, -0.02, 0.01, *np.deg2rad([15.0, -10.0, 25.0])])
    motion = Motion.at_rest(pose)
    point = np.array([1.5, -0.8, 0.4])
    force = np.array([30.0, 45.0, -120.0])
    load = ExternalLoad(force=force, point=point, frame=frame)
    result = inverse_dynamics(hexapod, motion, loads=[load], gravity=0.0)
    wrench = pm.platform_wrench(hexapod, motion, [load], 0.0)
    assert_wrench_close(result.platform_wrench, wrench, hexapod.size)
    assert_forces_close(result.leg_forces, pm.leg_forces(hexapod, motion, [load], 0.0))
    # by hand: legs must cancel the load, moment about O' = -(Rot p) x f_base
    R = Rotation.from_euler("xyz", pose[3:]).as_matrix()
    f_base = R @ force if frame == "platform" else force
    expected = np.r_[-f_base, -np.cross(R @ point, f_base)]
    assert_wrench_close(result.platform_wrench, expected[None], hexapod.size)
    # guard: the moment is large, and wrong variants are far outside the tolerance
    moment = expected[3:]
    f_wrong_frame = force if frame == "platform" else R @ force  # components in the other frame
    for wrong in (np.cross(R @ point, f_base), -np.cross(point, f_base), -np.cross(R @ point, f_wrong_frame)):
        assert np.linalg.norm(wrong - moment) > 1e-2 * np.linalg.norm(moment)


def test_external_pure_moment_platform_frame_at_rotated_pose():
    """A pure couple with platform-frame components turns with the platform."""
    hexapod = presets.tanaka2015()
    pose = hexapod.neutral_pose + np.array([0.0, 0.0, 0.0, *np.deg2rad([-18.0, 12.0, 30.0])])
    motion = Motion.at_rest(pose)
    load = ExternalLoad(force=(0.0, 0.0, 0.0), moment=(4.0, -7.0, 2.5), point=(0.9, 0.9, -0.5), frame="platform")
    result = inverse_dynamics(hexapod, motion, loads=[load], gravity=0.0)
    wrench = pm.platform_wrench(hexapod, motion, [load], 0.0)
    assert_wrench_close(result.platform_wrench, wrench, hexapod.size)
    R = Rotation.from_euler("xyz", pose[3:]).as_matrix()
    np.testing.assert_allclose(wrench[0, 3:], -R @ load.moment[0], rtol=1e-12, atol=1e-12)


def test_time_varying_loads_and_gravity_vector():
    """Loads given per sample (N, 3) in both frames, with every other effect switched on."""
    rng = np.random.default_rng(401)
    hexapod = with_random_payloads(rng, presets.tanaka2015(), 2)
    n = 80
    motion = random_motion(rng, hexapod, n)
    loads = [
        ExternalLoad(force=rng.normal(0, 80, (n, 3)), moment=rng.normal(0, 10, (n, 3)), point=(0.4, -0.3, 0.2), frame="platform"),
        ExternalLoad(force=rng.normal(0, 80, (n, 3)), moment=(1.0, 2.0, -3.0), point=(-0.5, 0.1, -0.2), frame="base"),
    ]
    crosscheck(hexapod, motion, loads, np.array([1.5, -2.0, -9.5]))


def test_missing_pinocchio_gives_install_hint(monkeypatch):
    monkeypatch.setitem(sys.modules, "pinocchio", None)  # makes `import pinocchio` fail
    with pytest.raises(ImportError, match=r"install \"hexadyn\[crosscheck\]\""):
        pm.build_model(presets.tanaka2015())
