"""Shared cases for the stiffness, modal and linear-model tests (seeded generators only)."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

import hexadyn
from hexadyn import Actuator, ExternalLoad, Hexapod, LegModel, RigidBody
from hexadyn.kinematics.rotation import matrix_to_rpy, rpy_matrix


def random_inertia(rng, scale):
    s = rng.uniform(0.05, 1.0, 3) * scale
    principal = np.array([s[1] + s[2], s[0] + s[2], s[0] + s[1]])
    R = Rotation.random(random_state=rng).as_matrix()
    return 0.5 * (R @ np.diag(principal) @ R.T + (R @ np.diag(principal) @ R.T).T)


def random_body(rng, name="", mass=(0.5, 20.0)):
    m = rng.uniform(*mass)
    com = np.array([rng.uniform(-0.15, 0.15), rng.uniform(-0.15, 0.15), rng.uniform(-0.1, 0.25)])
    return RigidBody(mass=m, com=com, inertia=random_inertia(rng, m * 0.02), name=name)


def random_legs(rng):
    return LegModel(
        cylinder_mass=rng.uniform(0.1, 3.0, 6), cylinder_com=rng.uniform(-0.08, 0.25, 6),
        cylinder_inertia=rng.uniform(0.0, 0.03, 6), piston_mass=rng.uniform(0.05, 2.0, 6),
        piston_com=rng.uniform(-0.05, 0.25, 6), piston_inertia=rng.uniform(0.0, 0.02, 6),
    )


def random_hexapod(rng, *, legs=True, payload=True, damping=True):
    """A random well-conditioned symmetric-pattern hexapod with compliant legs (per-leg k, c)."""
    while True:
        try:
            hexapod = Hexapod.symmetric(
                base_radius=rng.uniform(0.25, 0.6), platform_radius=rng.uniform(0.12, 0.4),
                base_spacing=np.deg2rad(rng.uniform(8.0, 50.0)), platform_spacing=np.deg2rad(rng.uniform(8.0, 50.0)),
                neutral_height=rng.uniform(0.35, 0.8), platform=random_body(rng, "platform"),
                base_z=rng.uniform(-0.05, 0.05), platform_z=rng.uniform(-0.08, 0.02),
            )
        except hexadyn.ModelError:
            continue
        if np.linalg.cond(hexapod.neutral_jacobian) < 30.0:
            break
    if payload:
        hexapod = hexapod.with_payload(random_body(rng, "payload", mass=(0.5, 10.0)))
    if legs:
        hexapod = hexapod.with_legs(random_legs(rng))
    act = Actuator(stiffness=rng.uniform(2e5, 2e6, 6), damping=rng.uniform(10.0, 200.0, 6) if damping else None)
    return hexapod.with_actuator(act)


def random_pose(rng, hexapod, trans=0.03, rot=np.deg2rad(8)):
    return hexapod.neutral_pose + np.concatenate([rng.uniform(-trans, trans, 3), rng.uniform(-rot, rot, 3)])


def random_loads(rng, *, follower=False):
    loads = [ExternalLoad(force=rng.normal(size=3) * 20, point=rng.uniform(-0.1, 0.1, 3))]
    if follower:
        loads.append(ExternalLoad(force=rng.normal(size=3) * 20, moment=rng.normal(size=3) * 2,
                                  point=rng.uniform(-0.1, 0.1, 3), frame="platform"))
    return loads


def displaced(pose, xi):
    """The pose moved by the twist displacement xi = (dp, dtheta): p + dp, exp([dtheta]) Rot."""
    R = Rotation.from_rotvec(xi[3:]).as_matrix() @ rpy_matrix(pose[3:])
    return np.concatenate([pose[:3] + xi[:3], matrix_to_rpy(R)])


def restoring_wrench(hexapod, pose0, xi, *, loads=(), gravity=9.80665, geometric=True):
    """Net static wrench on the platform at pose0 displaced by xi (legs: holding force minus spring).

    Independent of stiffness_matrix: leg lengths and Jacobian from the kinematics, the static
    load from task_space_dynamics (its bias wrench at zero twist).
    """
    pose = displaced(pose0, xi)
    L0 = hexadyn.leg_lengths(hexapod, pose0)
    k0 = hexapod.actuator.leg_stiffness(L0, hexapod.leg_limits)
    L = hexadyn.leg_lengths(hexapod, pose)
    J = hexadyn.jacobian(hexapod, pose)
    if not geometric:
        return J.T @ (-k0 * (L - L0))
    F_hold = hexadyn.leg_forces(hexapod, pose0, loads=loads, gravity=gravity)
    _, h, _ = hexadyn.task_space_dynamics(hexapod, pose[:3], rpy_matrix(pose[3:]), np.zeros(6), loads=loads, gravity=gravity)
    return J.T @ (F_hold - k0 * (L - L0)) - h


def fd_stiffness(hexapod, pose, step=1e-6, **kw):
    """-d(restoring wrench)/d(xi) by central differences (steps in m and rad)."""
    K = np.empty((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = step
        K[:, j] = -(restoring_wrench(hexapod, pose, e, **kw) - restoring_wrench(hexapod, pose, -e, **kw)) / (2 * step)
    return K
