"""Forward dynamics: agreement with task_space_dynamics, the inverse dynamics closed loop,
conservation laws, equilibrium, events."""

from __future__ import annotations

import numpy as np
import pytest

import hexadyn
from hexadyn import ExternalLoad, LegModel, Motion, RigidBody, Sinusoid, inverse_dynamics, task_space_dynamics
from hexadyn.dynamics._forward_setup import _initial_state, _Model, quaternion_to_rotation
from hexadyn.dynamics._platform_kernels import _legs_state
from hexadyn.dynamics.forward import SimulationStatus, TimedLoad, forward_dynamics

UP = hexadyn.STANDARD_GRAVITY
HANGING = [0.0, 0.0, UP]  # gravity pulls the platform away from the base: legs in tension


def payload_hexapod():
    return hexadyn.presets.tanaka2015().with_payload(RigidBody(1.5, [0.02, -0.01, 0.04], [[0.01, 0.001, 0], [0.001, 0.012, 0.002], [0, 0.002, 0.015]]))


@pytest.mark.parametrize("legs", [None, LegModel(cylinder_mass=0.8, cylinder_com=0.05, cylinder_inertia=2e-3,
                                                 piston_mass=0.3, piston_com=0.06, piston_inertia=8e-4)])
def test_rhs_matches_task_space_dynamics(legs):
    hexapod = payload_hexapod().with_legs(legs)
    loads = (ExternalLoad(force=[3.0, -2.0, 5.0], moment=[0.1, 0.0, -0.2], point=[0.05, 0.0, 0.02], frame="platform"),
             ExternalLoad(force=[0.0, 1.0, -4.0], point=[-0.03, 0.02, 0.0]))
    model = _Model(hexapod, tuple(TimedLoad(ld) for ld in loads), np.array([0.3, -0.2, -9.8]))
    rng = np.random.default_rng(5)
    for _ in range(5):
        y = _initial_state(hexapod, hexapod.neutral_pose + rng.uniform(-0.05, 0.05, 6), None, rng.normal(0, 1, 6))
        F = rng.normal(0, 20, 6)
        _legs_state(y, model.a, model.b, model.R, model.L, model.Ld, model.J)
        ydot = np.empty(13)
        model.accel(y, F, np.ones(2, bool), ydot)
        M, h, J = task_space_dynamics(hexapod, y[:3], model.R, y[7:], loads=loads, gravity=model.g)
        np.testing.assert_allclose(ydot[7:], np.linalg.solve(M, J.T @ F - h), rtol=1e-10, atol=1e-10)
        np.testing.assert_allclose(ydot[:3], y[7:10])


def _surge(hexapod, duration=2.0, gravity=UP):
    m = Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 1.0)}, duration=duration, sample_rate=1000)
    return m, inverse_dynamics(hexapod, m, gravity=gravity).leg_forces


def test_closed_loop_computed_force_reproduces_motion():
    # forces from the inverse dynamics evaluated at the simulated state (no feedback): the
    # forward dynamics must then follow the motion up to the integration error alone
    hexapod = hexadyn.presets.tanaka2015()
    w = 2 * np.pi
    errors = []
    for rtol in (1e-7, 1e-9, 1e-11):
        def forces(t, s):
            M, h, J = task_space_dynamics(hexapod, s.position, s.rotation, s.twist)
            accel = np.array([-0.09 * w * w * np.sin(w * t), 0, 0, 0, 0, 0])
            return np.linalg.solve(J.T, M @ accel + h)

        m = Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 1.0)}, duration=2.0, sample_rate=100)
        r = forward_dynamics(hexapod, forces, initial_pose=m.pose[0], initial_velocity=m.pose_rate[0],
                             t_span=(0, 2), t_eval=m.time, rtol=rtol, atol=rtol * 1e-3)
        assert r.completed
        errors.append(np.abs(r.pose - m.pose).max())
    assert errors[-1] < 1e-6
    assert errors[0] > errors[1] > errors[2] or errors[-1] < 1e-10, errors


def test_closed_loop_sampled_forces_hanging_platform():
    # the inverse dynamics' sampled forces of the paper's surge at 1 Hz, forward simulated;
    # a hanging platform (legs in tension) is stable under prescribed forces
    hexapod = hexadyn.presets.tanaka2015()
    m, F = _surge(hexapod, gravity=HANGING)
    errs = []
    for rtol in (1e-5, 1e-7, 1e-9):
        r = forward_dynamics(hexapod, F, force_times=m.time, initial_pose=m.pose[0], initial_velocity=m.pose_rate[0],
                             t_span=(0, 2), t_eval=m.time, gravity=HANGING, rtol=rtol, atol=rtol * 1e-3)
        assert r.completed
        errs.append(np.abs(r.pose - m.pose).max())
        np.testing.assert_allclose(r.leg_forces, F, atol=1e-9)
    assert max(errs) < 1e-6
    assert errs[-1] < 1e-9


def test_closed_loop_sampled_forces_upright_short_horizon():
    # upright, the legs push (compression): under prescribed forces the platform is an
    # unstable equilibrium (like an inverted pendulum), errors grow ~e^(11 t); over 0.4 s the
    # integration error still shrinks with the tolerance
    hexapod = hexadyn.presets.tanaka2015()
    m, F = _surge(hexapod, duration=0.4, gravity=UP)
    errs = []
    for rtol in (1e-6, 1e-8, 1e-10):
        r = forward_dynamics(hexapod, F, force_times=m.time, initial_pose=m.pose[0], initial_velocity=m.pose_rate[0],
                             t_span=(0, 0.4), t_eval=m.time, rtol=rtol, atol=rtol * 1e-3)
        errs.append(np.abs(r.pose - m.pose).max())
    assert errs[0] > errs[2] and errs[2] < 1e-8, errs


def test_free_tumbling_conserves_energy_and_momentum():
    hexapod = payload_hexapod()
    body = hexapod.moving_body
    r = forward_dynamics(hexapod, np.zeros(6), initial_pose=hexapod.neutral_pose, initial_twist=[0.1, -0.05, 0.02, 3.0, -1.0, 2.0],
                         t_span=(0, 2), gravity=0.0, max_condition=None, rtol=1e-10, atol=1e-13, sample_rate=200)
    assert r.completed
    R = r.rotation
    rho = np.einsum("nij,j->ni", R, body.com)
    v, w = r.twist[:, :3], r.twist[:, 3:]
    vc = v + np.cross(w, rho)
    wb = np.einsum("nji,nj->ni", R, w)
    ke = 0.5 * body.mass * np.sum(vc**2, axis=1) + 0.5 * np.einsum("ni,ij,nj->n", wb, body.inertia, wb)
    c = r.pose[:, :3] + rho
    H = body.mass * np.cross(c, vc) + np.einsum("nij,jk,nk->ni", R, body.inertia, wb)
    assert np.ptp(ke) / ke[0] < 1e-8
    assert np.abs(H - H[0]).max() / np.linalg.norm(H[0]) < 1e-8
    # the centre of mass moves uniformly
    np.testing.assert_allclose(vc, np.broadcast_to(vc[0], vc.shape), atol=1e-9)
    # it tumbled through all orientations, pitch +-90 deg included, without trouble
    assert np.abs(r.pose[:, 4]).max() > 1.2
    np.testing.assert_allclose(np.linalg.norm(r.quaternion, axis=1), 1.0, atol=1e-14)


def test_equilibrium_under_static_forces_stays_put():
    hexapod = payload_hexapod()
    pose = hexapod.neutral_pose + [0.01, -0.02, 0.01, 0.05, -0.03, 0.1]
    F0 = hexadyn.leg_forces(hexapod, pose)
    for g, tol in ((UP, 1e-7), (HANGING, 1e-11)):
        F0 = hexadyn.leg_forces(hexapod, pose, gravity=g)
        r = forward_dynamics(hexapod, F0, initial_pose=pose, t_span=(0, 1), gravity=g, rtol=1e-10, atol=1e-13)
        assert np.abs(r.pose - pose).max() < tol
        assert np.abs(r.twist).max() < 10 * tol


def test_pitch_90_deg_is_fine():
    hexapod = payload_hexapod()
    r = forward_dynamics(hexapod, np.zeros(6), initial_pose=hexapod.neutral_pose, initial_twist=[0, 0, 0, 0, 3.0, 0],
                         t_span=(0, 1), gravity=0.0, max_condition=None, sample_rate=100)
    theta = 3.0 * r.time  # spins about the base y axis (a principal axis of the payload? no: checked by angle)
    assert r.completed and np.abs(r.pose[:, 4]).max() > np.pi / 2 - 0.05
    assert np.all(np.isfinite(r.pose)) and theta[-1] == pytest.approx(3.0)


def test_stops_at_leg_limit():
    hexapod = hexadyn.presets.tanaka2015()
    L0 = hexapod.neutral_leg_lengths
    hexapod = hexapod.with_leg_limits((L0.min() - 0.03, L0.max() + 0.03))
    F = hexadyn.leg_forces(hexapod, hexapod.neutral_pose) + 5.0  # push up: the legs extend
    r = forward_dynamics(hexapod, F, initial_pose=hexapod.neutral_pose, t_span=(0, 2))
    assert r.status is SimulationStatus.LEG_LIMIT
    assert 0 < r.event_time < 2 and r.time[-1] == pytest.approx(r.event_time)
    assert r.leg_lengths[-1, r.event_leg - 1] == pytest.approx(L0.max() + 0.03, abs=1e-9)
    assert "maximum length" in r.message


def test_stops_at_singularity():
    hexapod = hexadyn.presets.tanaka2015()
    r = forward_dynamics(hexapod, np.zeros(6), initial_pose=hexapod.neutral_pose, initial_twist=[0, 0, 0, 0, 0, 2.0],
                         t_span=(0, 2), gravity=0.0, max_condition=1e6)
    assert r.status is SimulationStatus.SINGULAR
    assert r.event_time == pytest.approx(np.pi / 4, abs=1e-3)  # yaw 90 deg at 2 rad/s
    assert hexadyn.condition_number(hexapod, r.pose[-1]) == pytest.approx(1e6, rel=1e-3)


def test_timed_disturbance_and_callable():
    hexapod = hexadyn.presets.tanaka2015()
    F0 = hexadyn.leg_forces(hexapod, hexapod.neutral_pose, gravity=HANGING)
    kick = TimedLoad(ExternalLoad(force=[2.0, 0, 0]), start=0.1, stop=0.2)
    r = forward_dynamics(hexapod, lambda t, s: F0, initial_pose=hexapod.neutral_pose, t_span=(0, 0.3),
                         gravity=HANGING, loads=[kick], sample_rate=1000)
    i1, i2 = np.searchsorted(r.time, [0.1, 0.2])
    assert np.abs(r.pose[:i1] - hexapod.neutral_pose).max() < 1e-10
    assert r.twist[i2, 0] > 0.02
    df = r.to_dataframe()
    assert {"time_s", "x_m", "yaw_rad", "force_6_N", "speed_1_m_per_s", "qw"} <= set(df.columns)


def test_bad_input():
    hexapod = hexadyn.presets.tanaka2015()
    with pytest.raises(TypeError, match="force_times"):
        forward_dynamics(hexapod, np.zeros((5, 6)), initial_pose=hexapod.neutral_pose, t_span=(0, 1))
    with pytest.raises(ValueError, match="t_span"):
        forward_dynamics(hexapod, np.zeros(6), initial_pose=hexapod.neutral_pose, t_span=(1, 0))
    with pytest.raises(hexadyn.SingularPoseError, match="initial_pose"):
        forward_dynamics(hexapod, np.zeros(6), initial_pose=hexapod.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2], t_span=(0, 1))
    np.testing.assert_allclose(quaternion_to_rotation([2.0, 0, 0, 0]), np.eye(3))
