"""Inverse dynamics of the hexapod's moving body recomputed with Pinocchio.

The moving body (platform plus payloads) is modelled as one free-flyer joint whose frame is
the platform frame O'; Pinocchio's recursive Newton-Euler algorithm (:func:`pinocchio.rnea`)
then gives the wrench the legs must apply to it.  Everything Pinocchio is fed is derived here
without hexadyn's own kinematics: the rotation and quaternion come from
:mod:`scipy.spatial.transform`, the body angular velocity and acceleration from a separate
construction (sum of the three elementary rotation rates about their current axes, see
:func:`body_rates`), the leg Jacobian from the joint coordinates (:func:`leg_jacobian`), and
the platform's and payloads' inertias are added up by Pinocchio itself.  Only the data
containers (:class:`~hexadyn.Hexapod`, :class:`~hexadyn.Motion`,
:class:`~hexadyn.ExternalLoad`) are shared with hexadyn.

Conventions (as hexadyn's): pose = (x, y, z, roll, pitch, yaw) [m, rad];
``Rot = Rz(yaw) Ry(pitch) Rx(roll)`` maps platform to base components; wrenches are
(force [N]; moment about O' [N m]) in base components; a positive leg force pushes the
platform away from the base.

Pinocchio is optional: ``pip install hexadyn[crosscheck]``.  It is imported inside the
functions that need it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation

from .._arrays import as_array, as_float
from ..errors import ModelError, ShapeError, optional_import

__all__ = [
    "STANDARD_GRAVITY",
    "build_model",
    "platform_wrench",
    "leg_forces",
    "leg_jacobian",
    "rotation_matrices",
    "body_rates",
    "pinocchio_state",
]

#: Standard gravity [m/s^2]; Pinocchio's own default is 9.81, so it is always set explicitly.
STANDARD_GRAVITY = 9.80665

_FREE_FLYER = "platform"


def _pinocchio():
    """Import Pinocchio, or raise an ImportError saying how to install it."""
    return optional_import("pinocchio", "hexadyn.crosscheck (Pinocchio, PyPI package 'pin')")


def _gravity(gravity: float | ArrayLike) -> np.ndarray:
    """Gravity in base components [m/s^2], shape (3,): a scalar points along -z."""
    if np.ndim(gravity) == 0 and not isinstance(gravity, (str, bytes)):
        return np.array([0.0, 0.0, -as_float(gravity, "gravity", dim="acceleration")])
    return as_array(gravity, (3,), "gravity", dim="acceleration")


def _motion_arrays(motion) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    q = np.atleast_2d(np.asarray(motion.pose, dtype=np.float64))
    qd = np.atleast_2d(np.asarray(motion.pose_rate, dtype=np.float64))
    qdd = np.atleast_2d(np.asarray(motion.pose_accel, dtype=np.float64))
    if not (q.shape == qd.shape == qdd.shape and q.shape[1:] == (6,)):
        raise ShapeError(
            f"motion: pose, pose_rate, pose_accel must be (N, 6), got {q.shape}, {qd.shape}, {qdd.shape}"
        )
    return q, qd, qdd


# -- kinematics, derived independently of hexadyn.kinematics.rotation / hexadyn._kernels --------------


def rotation_matrices(angles: ArrayLike) -> np.ndarray:
    """Platform -> base rotation matrices from roll, pitch, yaw, via scipy.

    Parameters
    ----------
    angles : array_like, shape (N, 3), [rad]
        Roll, pitch, yaw.

    Returns
    -------
    ndarray, shape (N, 3, 3)
        ``Rz(yaw) @ Ry(pitch) @ Rx(roll)`` (scipy's extrinsic ``"xyz"`` sequence).
    """
    return Rotation.from_euler("xyz", np.atleast_2d(angles)).as_matrix()


def body_rates(
    angles: ArrayLike, rates: ArrayLike, accels: ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """Body-frame angular velocity and acceleration from Euler angles and their derivatives.

    Built from the rotation sequence rather than from a rate matrix: with
    ``Rot = Rz(psi) Ry(theta) Rx(phi)``, the base-frame angular velocity is
    ``omega = psi' z + theta' e_y + phi' e_x`` where ``e_y = Rz y`` and ``e_x = Rz Ry x`` are
    the current intermediate axes.  They turn with ``w_y = psi' z`` and
    ``w_x = psi' z + theta' e_y`` respectively, so
    ``alpha = psi'' z + theta'' e_y + theta' w_y x e_y + phi'' e_x + phi' w_x x e_x``.
    Body components are ``Rot.T @ omega`` and ``Rot.T @ alpha`` (the derivative of a vector's
    body components differs from the body components of its derivative by
    ``omega_b x omega_b = 0``).

    Parameters
    ----------
    angles, rates, accels : array_like, shape (N, 3)
        Roll, pitch, yaw [rad], their rates [rad/s] and second derivatives [rad/s^2].

    Returns
    -------
    omega_b, alpha_b : ndarray, shape (N, 3)
        Angular velocity [rad/s] and angular acceleration [rad/s^2], platform components.
    """
    ang = np.atleast_2d(np.asarray(angles, dtype=np.float64))
    rd = np.atleast_2d(np.asarray(rates, dtype=np.float64))
    rdd = np.atleast_2d(np.asarray(accels, dtype=np.float64))
    phi_d, theta_d, psi_d = rd.T
    phi_dd, theta_dd, psi_dd = rdd.T
    n = ang.shape[0]
    z = np.tile([0.0, 0.0, 1.0], (n, 1))
    Rz = Rotation.from_euler("z", ang[:, 2:3]).as_matrix()
    Rzy = Rotation.from_euler("xyz", np.column_stack([np.zeros(n), ang[:, 1:3]])).as_matrix()
    e_y = Rz[:, :, 1]
    e_x = Rzy[:, :, 0]
    w_y = psi_d[:, None] * z
    w_x = w_y + theta_d[:, None] * e_y
    omega = psi_d[:, None] * z + theta_d[:, None] * e_y + phi_d[:, None] * e_x
    alpha = (
        psi_dd[:, None] * z
        + theta_dd[:, None] * e_y
        + theta_d[:, None] * np.cross(w_y, e_y)
        + phi_dd[:, None] * e_x
        + phi_d[:, None] * np.cross(w_x, e_x)
    )
    R = rotation_matrices(ang)
    omega_b = np.einsum("nji,nj->ni", R, omega)
    alpha_b = np.einsum("nji,nj->ni", R, alpha)
    return omega_b, alpha_b


def leg_jacobian(hexapod, pose: ArrayLike) -> np.ndarray:
    """Twist Jacobian built from the joint coordinates, rows ``[u_i, r_i x u_i]``.

    Parameters
    ----------
    hexapod : hexadyn.Hexapod
        Uses ``base_joints`` b_i (base frame) and ``platform_joints`` a_i (platform frame) [m].
    pose : array_like, shape (N, 6), [m, rad]

    Returns
    -------
    ndarray, shape (N, 6, 6)
        ``r_i = Rot a_i``, ``u_i = (p + r_i - b_i) / |p + r_i - b_i|`` (base frame); leg
        rates are ``J @ (v_O', omega)`` and ``J.T @ F`` is the leg wrench about O'.
    """
    q = np.atleast_2d(np.asarray(pose, dtype=np.float64))
    R = rotation_matrices(q[:, 3:])
    r = np.einsum("nij,kj->nki", R, np.asarray(hexapod.platform_joints))
    legs = q[:, None, :3] + r - np.asarray(hexapod.base_joints)[None]
    u = legs / np.linalg.norm(legs, axis=-1, keepdims=True)
    return np.concatenate([u, np.cross(r, u)], axis=-1)


# -- Pinocchio model ----------------------------------------------------------------------


def build_model(hexapod, gravity: float | ArrayLike = STANDARD_GRAVITY):
    """A Pinocchio model of the moving body on one free-flyer joint.

    The joint frame is the platform frame O' (joint placement = identity in the world = base
    frame O).  The platform and each payload are appended to the joint as separate bodies,
    ``pin.Inertia(mass, com, inertia about the COM)`` each, so that Pinocchio adds them up
    itself; the total equals ``pin.Inertia`` of ``hexapod.moving_body``.

    Parameters
    ----------
    hexapod : hexadyn.Hexapod
        Masses [kg], COMs [m] (platform frame) and inertias about the COMs [kg m^2]
        (platform axes) of ``hexapod.platform`` and ``hexapod.payloads``.
    gravity : float or array_like, shape (3,), [m/s^2]
        Magnitude along -z of the base frame, or a vector in base components.  Always written
        into ``model.gravity`` (Pinocchio's default is 9.81 m/s^2).

    Returns
    -------
    pinocchio.Model
        ``nq = 7`` (position, quaternion x, y, z, w), ``nv = 6``; joint 1 is the free flyer.

    Raises
    ------
    ImportError
        If Pinocchio is not installed ("install hexadyn[crosscheck]").
    """
    pin = _pinocchio()
    model = pin.Model()
    model.name = f"hexadyn-{getattr(hexapod, 'name', 'hexapod')}"
    joint = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), _FREE_FLYER)
    for body in (hexapod.platform, *hexapod.payloads):
        inertia = pin.Inertia(
            float(body.mass),
            np.array(body.com, dtype=np.float64),
            np.array(body.inertia, dtype=np.float64),
        )
        model.appendBodyToJoint(joint, inertia, pin.SE3.Identity())
    model.gravity.linear = _gravity(gravity)
    return model


def pinocchio_state(motion) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Free-flyer configuration, velocity and acceleration of a hexadyn motion.

    Parameters
    ----------
    motion : hexadyn.Motion
        ``pose``, ``pose_rate``, ``pose_accel``, each (N, 6) [m, rad; m/s, rad/s; m/s^2,
        rad/s^2].

    Returns
    -------
    q : ndarray, shape (N, 7)
        ``[p (m), quaternion (x, y, z, w)]`` of ``Rot``.
    v : ndarray, shape (N, 6)
        ``[Rot.T p_dot (m/s), omega_b (rad/s)]``: the spatial velocity of O', local frame.
    a : ndarray, shape (N, 6)
        ``[Rot.T p_ddot - omega_b x (Rot.T p_dot) (m/s^2), alpha_b (rad/s^2)]``: the time
        derivative of ``v``, which is what Pinocchio's free flyer takes as acceleration (its
        linear part is not the classical acceleration of O').
    R : ndarray, shape (N, 3, 3)
        ``Rot``, platform -> base.
    """
    q, qd, qdd = _motion_arrays(motion)
    R = rotation_matrices(q[:, 3:])
    quat = Rotation.from_matrix(R).as_quat()  # scalar last (x, y, z, w), as Pinocchio's q
    omega_b, alpha_b = body_rates(q[:, 3:], qd[:, 3:], qdd[:, 3:])
    v_lin = np.einsum("nji,nj->ni", R, qd[:, :3])
    a_lin = np.einsum("nji,nj->ni", R, qdd[:, :3]) - np.cross(omega_b, v_lin)
    return (
        np.concatenate([q[:, :3], quat], axis=1),
        np.concatenate([v_lin, omega_b], axis=1),
        np.concatenate([a_lin, alpha_b], axis=1),
        R,
    )


def _load_rows(array: np.ndarray, n: int, what: str) -> np.ndarray:
    arr = np.atleast_2d(np.asarray(array, dtype=np.float64))
    if arr.shape[0] == 1:
        return np.broadcast_to(arr, (n, 3))
    if arr.shape != (n, 3):
        raise ShapeError(f"{what}: expected (3,), (1, 3) or ({n}, 3), got {arr.shape}")
    return arr


def _local_loads(loads: Sequence, R: np.ndarray) -> np.ndarray:
    """Sum of the external loads as (force; moment about O') in platform axes, (N, 6)."""
    n = R.shape[0]
    out = np.zeros((n, 6))
    for load in loads:
        f = _load_rows(load.force, n, "load force")
        m = _load_rows(load.moment, n, "load moment")
        if load.frame == "base":  # base components -> platform components
            f = np.einsum("nji,nj->ni", R, f)
            m = np.einsum("nji,nj->ni", R, m)
        elif load.frame != "platform":
            raise ModelError(f"load frame: expected 'base' or 'platform', got {load.frame!r}")
        point = np.asarray(load.point, dtype=np.float64)
        out[:, :3] += f
        out[:, 3:] += m + np.cross(point, f)
    return out


def platform_wrench(
    hexapod,
    motion,
    loads: Sequence = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
) -> np.ndarray:
    """The wrench the legs must apply to the platform, by Pinocchio's RNEA.

    For each sample, ``tau = pin.rnea(model, data, q, v, a, fext)`` on the free flyer with

    * ``q = [p, quaternion (x, y, z, w)]`` of ``Rot``;
    * ``v = [Rot.T p_dot, omega_b]``: the spatial velocity of O' in the local frame;
    * ``a = [Rot.T p_ddot - omega_b x (Rot.T p_dot), alpha_b]``: the time derivative of
      ``v`` (Pinocchio's free-flyer acceleration is not the classical acceleration of O');
    * ``fext[1]``: the external loads as one ``pin.Force`` in the local frame, about O'.

    ``tau`` is then the generalized force of the free flyer, i.e. (force; moment about O') in
    platform axes that the legs supply; it is returned in base components.

    Parameters
    ----------
    hexapod : hexadyn.Hexapod
    motion : hexadyn.Motion
        ``pose``, ``pose_rate``, ``pose_accel``, each (N, 6) [m, rad; m/s, rad/s; m/s^2,
        rad/s^2] (Euler-angle rates for the angles).
    loads : sequence of hexadyn.ExternalLoad
        Force [N] and moment [N m] on the platform, (3,) or (N, 3), at ``point`` [m]
        (platform coordinates), components in the ``"base"`` or ``"platform"`` frame.
    gravity : float or array_like, shape (3,), [m/s^2]
        Magnitude along -z, or a vector in base components.

    Returns
    -------
    ndarray, shape (N, 6)
        Force [N] and moment about O' [N m], base components.
    """
    pin = _pinocchio()
    config, velocity, accel, R = pinocchio_state(motion)
    n = config.shape[0]
    model = build_model(hexapod, gravity)
    data = model.createData()
    f_local = _local_loads(loads, R)
    out = np.empty((n, 6))
    fext = pin.StdVec_Force()
    for _ in range(model.njoints):
        fext.append(pin.Force.Zero())
    for k in range(n):
        fext[1] = pin.Force(f_local[k, :3].copy(), f_local[k, 3:].copy())
        tau = np.array(pin.rnea(model, data, config[k], velocity[k], accel[k], fext))
        out[k, :3] = R[k] @ tau[:3]
        out[k, 3:] = R[k] @ tau[3:]
    return out


def leg_forces(
    hexapod,
    motion,
    loads: Sequence = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
) -> np.ndarray:
    """Leg forces from Pinocchio's platform wrench: solve ``J.T @ F = wrench`` per sample.

    ``J`` is built here from the joint coordinates (:func:`leg_jacobian`), not taken from
    hexadyn.

    Parameters
    ----------
    hexapod, motion, loads, gravity
        As for :func:`platform_wrench`.

    Returns
    -------
    ndarray, shape (N, 6), [N]
        Axial leg forces; positive pushes the platform away from the base.
    """
    wrench = platform_wrench(hexapod, motion, loads, gravity)
    q, _, _ = _motion_arrays(motion)
    J = leg_jacobian(hexapod, q)
    return np.linalg.solve(np.swapaxes(J, 1, 2), wrench[..., None])[..., 0]
