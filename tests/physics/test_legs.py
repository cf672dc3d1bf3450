"""Leg inertia (cylinder + piston): exact limits, statics by virtual work, power balance."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import reference
from conftest import random_body, random_poses
from hexadyn import ExternalLoad, LegModel, ModelError, Motion, STANDARD_GRAVITY, Sinusoid, inverse_dynamics

LEGS = LegModel(cylinder_mass=1.4, cylinder_com=0.07, cylinder_inertia=3e-3,
                piston_mass=0.6, piston_com=0.09, piston_inertia=1.5e-3)


def _random_legs(rng):
    return LegModel(
        cylinder_mass=rng.uniform(0.2, 2.0, 6), cylinder_com=rng.uniform(-0.02, 0.1, 6),
        cylinder_inertia=rng.uniform(0, 5e-3, 6), piston_mass=rng.uniform(0.1, 1.0, 6),
        piston_com=rng.uniform(0.0, 0.12, 6), piston_inertia=rng.uniform(0, 3e-3, 6),
    )


def _motion(hexapod, t):
    comps = {"x": Sinusoid(0.03, 0.9, 0.3), "y": Sinusoid(0.02, 1.3), "z": Sinusoid(0.015, 1.7, 1.0),
             "roll": Sinusoid(0.1, 1.1), "pitch": Sinusoid(0.08, 0.7, 2.0), "yaw": Sinusoid(0.2, 0.5)}
    return Motion.sinusoidal(hexapod, comps, time=t)


def test_massless_leg_model_is_the_default_exactly(tanaka, rng):
    zero = tanaka.with_legs(LegModel())
    assert zero.legs is None and zero == tanaka
    q = random_poses(rng, tanaka, 20)
    m = Motion(np.arange(20.0), q, rng.normal(size=(20, 6)), rng.normal(size=(20, 6)))
    np.testing.assert_array_equal(inverse_dynamics(zero, m).leg_forces, inverse_dynamics(tanaka, m).leg_forces)


# 21 samples in 2 s are under 20 per period of the 1.7 Hz heave: hexadyn says so
# (SamplingWarning); the forces at those samples are what is compared here
@pytest.mark.filterwarnings("ignore::hexadyn.errors.SamplingWarning")
def test_mass_at_the_base_joint_changes_nothing_dynamic(tanaka, rng):
    # a cylinder whose mass sits at B_i (no inertia, no piston) never moves its centre of mass
    heavy = tanaka.with_legs(LegModel(cylinder_mass=5.0, cylinder_com=0.0))
    m = _motion(tanaka, np.linspace(0, 2, 21))
    a, b = inverse_dynamics(tanaka, m), inverse_dynamics(heavy, m)
    np.testing.assert_allclose(b.leg_forces, a.leg_forces, rtol=1e-13, atol=1e-12)
    # ... but the base joints carry its weight
    np.testing.assert_allclose(b.base_joint_forces - a.base_joint_forces, np.broadcast_to([0, 0, 5.0 * STANDARD_GRAVITY], (21, 6, 3)), atol=1e-11)


def _potential(hexapod, pose, legs, g):
    """Potential energy from positions only: platform COM and the legs' COMs."""
    R = Rotation.from_euler("xyz", pose[3:]).as_matrix()
    body = hexapod.moving_body
    A = pose[:3] + hexapod.platform_joints @ R.T
    u = A - hexapod.base_joints
    L = np.linalg.norm(u, axis=1)
    u /= L[:, None]
    x_c = hexapod.base_joints + legs.cylinder_com[:, None] * u
    x_p = A - legs.piston_com[:, None] * u
    V = -body.mass * g @ (pose[:3] + R @ body.com)
    V -= (legs.cylinder_mass[:, None] * x_c).sum(0) @ g + (legs.piston_mass[:, None] * x_p).sum(0) @ g
    return V


def test_static_forces_by_virtual_work(tanaka, rng):
    """J^T F = dV/dx: the actuator forces hold the potential energy's gradient (twist coords)."""
    legs = _random_legs(rng)
    hexapod = tanaka.with_payload(random_body(rng)).with_legs(legs)
    g = np.array([0.0, 0.0, -STANDARD_GRAVITY])
    h = 1e-6
    for q in random_poses(rng, hexapod, 5):
        r = inverse_dynamics(hexapod, Motion.at_rest(q))
        R0 = Rotation.from_euler("xyz", q[3:])
        grad = np.empty(6)
        for k in range(6):
            def moved(s):
                d = np.zeros(6)
                d[k] = s
                return np.concatenate([q[:3] + d[:3], (Rotation.from_rotvec(d[3:]) * R0).as_euler("xyz")])
            grad[k] = (_potential(hexapod, moved(h), legs, g) - _potential(hexapod, moved(-h), legs, g)) / (2 * h)
        np.testing.assert_allclose(r.jacobian[0].T @ r.leg_forces[0], grad, atol=1e-7)


def test_static_joint_forces_balance_each_leg_and_the_platform(tanaka, rng):
    legs = _random_legs(rng)
    hexapod = tanaka.with_legs(legs)
    q = random_poses(rng, hexapod, 4)
    r = inverse_dynamics(hexapod, Motion.at_rest(q))
    g = np.array([0, 0, -STANDARD_GRAVITY])
    leg_weight = legs.total_mass[:, None] * g
    # each leg at rest: base force + weight - force on the platform (reaction) = 0
    np.testing.assert_allclose(r.base_joint_forces + leg_weight - r.platform_joint_forces, 0, atol=1e-12)
    # the platform at rest: joint forces + weight = 0
    np.testing.assert_allclose(r.platform_joint_forces.sum(axis=1) + hexapod.moving_body.mass * g, 0, atol=1e-12)
    # the whole machine: the base carries everything
    total = hexapod.moving_body.mass + legs.total_mass.sum()
    np.testing.assert_allclose(r.base_joint_forces.sum(axis=1), -total * np.broadcast_to(g, (4, 3)), rtol=1e-12, atol=1e-12)


def _leg_energy(hexapod, motion, legs, g):
    """Kinetic + potential energy of the legs, from joint positions and velocities."""
    E = np.zeros(len(motion))
    for n in range(len(motion)):
        q, qd = motion.pose[n], motion.pose_rate[n]
        R = reference.rot(q[3:])
        w = R @ reference.omega_body(q[3:], qd[3:])
        r = hexapod.platform_joints @ R.T
        A = q[:3] + r
        vA = qd[:3] + np.cross(w, r)
        l = A - hexapod.base_joints
        L = np.linalg.norm(l, axis=1)
        u = l / L[:, None]
        Ld = (u * vA).sum(1)
        ud = (vA - Ld[:, None] * u) / L[:, None]
        v_c = legs.cylinder_com[:, None] * ud
        v_p = vA - legs.piston_com[:, None] * ud
        w_leg = np.cross(u, ud)
        x_c = hexapod.base_joints + legs.cylinder_com[:, None] * u
        x_p = A - legs.piston_com[:, None] * u
        E[n] = (0.5 * legs.cylinder_mass * (v_c**2).sum(1) + 0.5 * legs.piston_mass * (v_p**2).sum(1)
                + 0.5 * (legs.cylinder_inertia + legs.piston_inertia) * (w_leg**2).sum(1)).sum()
        E[n] -= (legs.cylinder_mass * (x_c @ g)).sum() + (legs.piston_mass * (x_p @ g)).sum()
    return E


@pytest.mark.parametrize("seed", range(3))
def test_power_balance_with_leg_inertia(tanaka, seed):
    rng = np.random.default_rng(100 + seed)
    legs = _random_legs(rng)
    hexapod = tanaka.with_payload(random_body(rng, mass_range=(1, 5), com_scale=0.05)).with_legs(legs)
    g = np.array([0.2, 0.1, -STANDARD_GRAVITY])
    load = ExternalLoad(force=rng.normal(0, 10, 3), moment=rng.normal(0, 1, 3), point=rng.uniform(-0.1, 0.1, 3), frame="platform")
    t = np.linspace(0.0, 2.0, 201)
    r = inverse_dynamics(hexapod, _motion(hexapod, t), loads=[load], gravity=g)
    p_act = (r.leg_forces * r.leg_velocities).sum(axis=1)
    h = 2e-4
    E = {k: _leg_energy(hexapod, _motion(hexapod, t + k * h), legs, g) + reference.platform_energy(hexapod, _motion(hexapod, t + k * h), g) for k in (-2, -1, 1, 2)}
    dE = (E[-2] - 8 * E[-1] + 8 * E[1] - E[2]) / (12 * h)
    # external power of the tool load
    m = _motion(hexapod, t)
    p_ext = np.empty(len(t))
    for n in range(len(t)):
        R = reference.rot(m.pose[n, 3:])
        w = R @ reference.omega_body(m.pose[n, 3:], m.pose_rate[n, 3:])
        p_ext[n] = (R @ load.force[0]) @ (m.pose_rate[n, :3] + np.cross(w, R @ load.point)) + (R @ load.moment[0]) @ w
    scale = np.abs(p_act).max()
    np.testing.assert_allclose(p_act, dE - p_ext, rtol=0, atol=1e-8 * scale)
    # and the legs matter here: without them the balance is far off
    bare = inverse_dynamics(hexapod.with_legs(None), m, loads=[load], gravity=g)
    assert np.abs((bare.leg_forces * bare.leg_velocities).sum(axis=1) - (dE - p_ext)).max() > 1e-3 * scale


def test_leg_model_validation_and_per_leg():
    with pytest.raises(ModelError, match=r"LegModel.piston_mass: leg 3 is -1.0 kg; must be >= 0"):
        LegModel(piston_mass=[1, 1, -1, 1, 1, 1])
    with pytest.raises(ModelError, match=r"LegModel.cylinder_com: expected one value or one per leg \(6,\), got shape \(2,\)"):
        LegModel(cylinder_com=[0.1, 0.2])
    with pytest.raises(ModelError, match="LegModel.cylinder_inertia: leg 1 is nan"):
        LegModel(cylinder_inertia=np.nan)
    per = LegModel.per_leg([LegModel(cylinder_mass=float(i)) for i in range(1, 7)])
    np.testing.assert_array_equal(per.cylinder_mass, [1, 2, 3, 4, 5, 6])
    assert not per.massless and LegModel().massless


def test_batch_equals_loop_with_legs(tanaka, rng):
    hexapod = tanaka.with_legs(_random_legs(rng))
    q = random_poses(rng, hexapod, 12)
    m = Motion(np.arange(12.0), q, rng.normal(size=(12, 6)), rng.normal(size=(12, 6)))
    batch = inverse_dynamics(hexapod, m)
    for i in range(12):
        one = inverse_dynamics(hexapod, m[i])
        np.testing.assert_array_equal(one.leg_forces[0], batch.leg_forces[i])
        np.testing.assert_array_equal(one.base_joint_forces[0], batch.base_joint_forces[i])
