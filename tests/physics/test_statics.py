"""Static balance: leg forces hold the platform's weight and the external loads."""

import numpy as np
import pytest

import reference
from conftest import random_body, random_poses
from hexadyn import ExternalLoad, Motion, RigidBody, STANDARD_GRAVITY, inverse_dynamics, leg_vectors


def _balance(hexapod, q, F, loads=(), g=STANDARD_GRAVITY):
    """Net force and net moment about O (base origin) on the platform: must vanish."""
    body = hexapod.moving_body
    R = reference.rot(q[3:])
    l = leg_vectors(hexapod, q)
    u = l / np.linalg.norm(l, axis=1)[:, None]
    A = q[:3] + hexapod.platform_joints @ R.T  # joint positions, base frame
    c = q[:3] + R @ body.com
    weight = np.array([0.0, 0.0, -body.mass * g])
    force = (F[:, None] * u).sum(axis=0) + weight
    moment = np.cross(A, F[:, None] * u).sum(axis=0) + np.cross(c, weight)
    for load in loads:
        f, m = load.force[0], load.moment[0]
        if load.frame == "platform":
            f, m = R @ f, R @ m
        force += f
        moment += np.cross(q[:3] + R @ load.point, f) + m
    return force, moment


def test_static_balance_at_many_poses_with_payload_and_loads(tanaka, rng):
    hexapod = tanaka.with_payload(random_body(rng))
    loads = (
        ExternalLoad(force=[3.0, -2.0, -15.0], point=[0.05, 0.02, 0.1]),
        ExternalLoad(force=[0.0, 5.0, 0.0], moment=[0.3, 0.0, -0.2], point=[-0.1, 0.0, 0.0], frame="platform"),
    )
    q = random_poses(rng, hexapod, 200)
    F = inverse_dynamics(hexapod, Motion.at_rest(q), loads=loads).leg_forces
    scale = hexapod.moving_body.mass * STANDARD_GRAVITY + 20.0
    for n in range(q.shape[0]):
        force, moment = _balance(hexapod, q[n], F[n], loads)
        np.testing.assert_allclose(force, 0.0, atol=1e-12 * scale)
        np.testing.assert_allclose(moment, 0.0, atol=1e-12 * scale)


def test_symmetric_closed_form_f_equals_m_g_L_over_6h(symmetric):
    # exact three-fold symmetry, COM on the axis: every leg carries m g L / (6 h)
    F = inverse_dynamics(symmetric, Motion.at_rest(symmetric.neutral_pose)).leg_forces[0]
    L = symmetric.neutral_leg_lengths
    h = symmetric.neutral_height + (-0.06) - 0.05  # joint-plane offsets of the fixture
    expected = symmetric.moving_body.mass * STANDARD_GRAVITY * L / (6 * h)
    np.testing.assert_allclose(F, expected, rtol=1e-13)


def test_tanaka_neutral_forces_close_to_closed_form(tanaka):
    F = inverse_dynamics(tanaka, Motion.at_rest(tanaka.neutral_pose)).leg_forces[0]
    L = tanaka.neutral_leg_lengths
    expected = 4.0 * STANDARD_GRAVITY * L / (6 * 0.14)
    np.testing.assert_allclose(F, expected, rtol=2e-3)  # Table 1 is rounded to 0.1 mm


def test_gravity_magnitude_and_vector_forms_agree(tanaka, rng):
    q = random_poses(rng, tanaka, 5)
    a = inverse_dynamics(tanaka, Motion.at_rest(q), gravity=9.81).leg_forces
    b = inverse_dynamics(tanaka, Motion.at_rest(q), gravity=[0, 0, -9.81]).leg_forces
    np.testing.assert_array_equal(a, b)
    zero = inverse_dynamics(tanaka, Motion.at_rest(q), gravity=0.0).leg_forces
    np.testing.assert_allclose(zero, 0.0, atol=1e-15)


def test_forces_scale_linearly_with_gravity_and_mass(tanaka, rng):
    q = random_poses(rng, tanaka, 5)
    a = inverse_dynamics(tanaka, Motion.at_rest(q), gravity=9.80665).leg_forces
    b = inverse_dynamics(tanaka, Motion.at_rest(q), gravity=2 * 9.80665).leg_forces
    np.testing.assert_allclose(b, 2 * a, rtol=1e-14)


def test_load_at_the_com_equals_extra_weight(tanaka, rng):
    q = random_poses(rng, tanaka, 5)
    heavier = inverse_dynamics(tanaka.with_payload(RigidBody.point_mass(1.5)), Motion.at_rest(q)).leg_forces
    loaded = inverse_dynamics(tanaka, Motion.at_rest(q), loads=[ExternalLoad(force=[0, 0, -1.5 * STANDARD_GRAVITY])]).leg_forces
    np.testing.assert_allclose(loaded, heavier, rtol=1e-9)


def test_platform_frame_load_turns_with_the_platform(tanaka):
    # a platform-frame force f is the base-frame force Rot f
    q = tanaka.neutral_pose + [0, 0, 0, 0.1, -0.05, 0.4]
    R = reference.rot(q[3:])
    tool = inverse_dynamics(tanaka, Motion.at_rest(q), loads=[ExternalLoad(force=[10, 0, 0], moment=[0, 1, 0], point=[0.0, 0.05, 0.02], frame="platform")], gravity=0.0)
    dead = inverse_dynamics(tanaka, Motion.at_rest(q), loads=[ExternalLoad(force=R @ [10, 0, 0], moment=R @ [0, 1, 0], point=[0.0, 0.05, 0.02], frame="base")], gravity=0.0)
    assert np.abs(tool.leg_forces).max() > 1.0
    np.testing.assert_allclose(tool.leg_forces, dead.leg_forces, atol=1e-12)


@pytest.mark.parametrize("frame", ["base", "platform"])
def test_moment_of_off_centre_load_matters(tanaka, frame):
    # the paper's Eq. 14 forgets the moment of L: a load off-centre must differ from one at O'
    q = Motion.at_rest(tanaka.neutral_pose + [0.01, 0, 0, 0.1, 0, 0.2])
    at_centre = inverse_dynamics(tanaka, q, loads=[ExternalLoad(force=[0, 0, -20], frame=frame)], gravity=0).leg_forces
    off = inverse_dynamics(tanaka, q, loads=[ExternalLoad(force=[0, 0, -20], point=[0.1, 0, 0], frame=frame)], gravity=0).leg_forces
    couple = inverse_dynamics(tanaka, q, loads=[ExternalLoad(force=[0, 0, -20], frame=frame), ExternalLoad(force=[0, 0, 0], moment=np.cross([0.1, 0, 0], [0, 0, -20]) if frame == "platform" else np.cross(reference.rot([0.1, 0, 0.2]) @ [0.1, 0, 0], [0, 0, -20]), frame=frame)], gravity=0).leg_forces
    assert np.abs(off - at_centre).max() > 1.0
    np.testing.assert_allclose(off, couple, atol=1e-12)


def test_time_varying_load_rows(tanaka):
    q = np.tile(tanaka.neutral_pose, (4, 1))
    f = np.array([[0, 0, -k] for k in range(4)], float)
    varying = inverse_dynamics(tanaka, Motion.at_rest(q), loads=[ExternalLoad(force=f)], gravity=0).leg_forces
    for k in range(4):
        const = inverse_dynamics(tanaka, Motion.at_rest(q[k]), loads=[ExternalLoad(force=f[k])], gravity=0).leg_forces[0]
        np.testing.assert_allclose(varying[k], const, atol=1e-14)
