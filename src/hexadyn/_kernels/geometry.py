"""Geometry kernels: the rotation matrix and its Euler angles, body rates, leg rows, and the
leg lengths and kinematics of a batch.

Notation (docs/conventions.md, docs/theory.md): pose = (x, y, z, roll phi, pitch theta,
yaw psi); ``R = Rz(psi) Ry(theta) Rx(phi)`` maps platform to base components; ``a_i``
platform joints (platform frame), ``b_i`` base joints (base frame); ``r_i = R a_i``;
``l_i = p + r_i - b_i``; ``u_i = l_i / |l_i|``; the leg Jacobian row is ``[u_i, r_i x u_i]``
so that leg rates = J @ [v_O', omega] (base-frame components).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import formulas
from ._jit import JIT

_rotation_entries = njit(**JIT)(formulas.rotation_entries)
_leg_geometry = njit(inline="always", **JIT)(formulas.leg_geometry)
_joint_motion = njit(inline="always", **JIT)(formulas.joint_motion)

#: Body angular velocity and acceleration from Euler-angle rates: :func:`.formulas.body_rates`.
body_rates = njit(**JIT)(formulas.body_rates)


@njit(**JIT)
def rotation(phi, theta, psi, R):
    """Fill R (3, 3) with Rz(psi) @ Ry(theta) @ Rx(phi) (:func:`.formulas.rotation_entries`)."""
    (R[0, 0], R[0, 1], R[0, 2], R[1, 0], R[1, 1], R[1, 2],
     R[2, 0], R[2, 1], R[2, 2]) = _rotation_entries(phi, theta, psi)


@njit(**JIT)
def matrix_rpy(R):
    """Roll, pitch, yaw of one rotation matrix R (3, 3): the inverse of :func:`rotation`.

    Returns ``(phi, theta, psi)``: pitch ``theta = atan2(-R20, hypot(R00, R10))`` in
    [-pi/2, pi/2] (accurate also near +-90 deg), roll and yaw by atan2 in [-pi, pi].  At
    gimbal lock (``hypot(R00, R10) <= 1e-12``, pitch = +-90 deg) only roll -+ yaw is defined;
    the choice is roll = 0, the whole rotation about the vertical goes to yaw,
    ``psi = atan2(-R01, R11)``.
    """
    c = math.sqrt(R[0, 0] ** 2 + R[1, 0] ** 2)
    theta = math.atan2(-R[2, 0], c)
    if c > 1e-12:
        phi = math.atan2(R[2, 1], R[2, 2])
        psi = math.atan2(R[1, 0], R[0, 0])
    else:
        phi = 0.0
        psi = math.atan2(-R[0, 1], R[1, 1])
    return phi, theta, psi


@njit(**JIT)
def rpy_batch(R, out):
    """Rotation matrices R (N, 3, 3) -> roll, pitch, yaw out (N, 3); see :func:`matrix_rpy`."""
    for n in range(R.shape[0]):
        out[n, 0], out[n, 1], out[n, 2] = matrix_rpy(R[n])


@njit(**JIT)
def leg_row(p, R, a, b, i, J, n):
    """Leg i of the pose (p, R): writes its twist-Jacobian row [u, r x u] into J[n, i].

    Returns ``(length, ux, uy, uz, rx, ry, rz)`` with ``r = R a_i`` (paper Eq. 1:
    ``l_i = p + R a_i - b_i``; :func:`.formulas.leg_geometry`).
    """
    length, ux, uy, uz, rx, ry, rz, j3, j4, j5 = _leg_geometry(p[0], p[1], p[2], R, a[i, 0], a[i, 1], a[i, 2],
                                                               b[i, 0], b[i, 1], b[i, 2])
    J[n, i, 0] = ux
    J[n, i, 1] = uy
    J[n, i, 2] = uz
    J[n, i, 3] = j3
    J[n, i, 4] = j4
    J[n, i, 5] = j5
    return length, ux, uy, uz, rx, ry, rz


@njit(**JIT)
def _load_sample(pose, rate, accel, n, euler, p, R, tw, twa):
    """Fill the per-sample scratch p, R, tw, twa from sample n of the inputs.

    ``euler`` True: pose (N, 6) with Euler-angle rate and acceleration rows (N, 6).  False:
    ``pose`` is (N, 12) = position (3) and rotation matrix (9, row-major), ``rate`` and
    ``accel`` the base-frame twist and twist acceleration (N, 6).
    """
    p[0], p[1], p[2] = pose[n, 0], pose[n, 1], pose[n, 2]
    if euler:
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        w0, w1, w2, a0, a1, a2 = body_rates(
            pose[n, 3], pose[n, 4], rate[n, 3], rate[n, 4], rate[n, 5], accel[n, 3], accel[n, 4], accel[n, 5]
        )
        for i in range(3):
            tw[i] = rate[n, i]
            twa[i] = accel[n, i]
            tw[3 + i] = R[i, 0] * w0 + R[i, 1] * w1 + R[i, 2] * w2
            twa[3 + i] = R[i, 0] * a0 + R[i, 1] * a1 + R[i, 2] * a2
    else:
        for i in range(3):
            for j in range(3):
                R[i, j] = pose[n, 3 + 3 * i + j]
        for i in range(6):
            tw[i] = rate[n, i]
            twa[i] = accel[n, i]


@njit(**JIT)
def _legs(p, R, tw, twa, n, a, b, lengths, speeds, accels, J, vA, aA):
    """Leg lengths, rates, accelerations and Jacobian rows of one sample, written at [n].

    p (3,), R (3, 3), tw, twa (6,): position, rotation, twist and twist acceleration of the
    sample.  Also fills vA, aA (6, 3): velocity and acceleration of each platform joint A_i.
    """
    for i in range(6):
        length, ux, uy, uz, rx, ry, rz = leg_row(p, R, a, b, i, J, n)
        vx, vy, vz, speed, ax, ay, az, accel = _joint_motion(tw, twa, length, ux, uy, uz, rx, ry, rz)
        lengths[n, i] = length
        speeds[n, i] = speed
        accels[n, i] = accel
        vA[i, 0], vA[i, 1], vA[i, 2] = vx, vy, vz
        aA[i, 0], aA[i, 1], aA[i, 2] = ax, ay, az


@njit(**JIT)
def rotation_batch(angles, out):
    """angles (N, 3) roll, pitch, yaw -> out (N, 3, 3)."""
    for n in range(angles.shape[0]):
        rotation(angles[n, 0], angles[n, 1], angles[n, 2], out[n])


@njit(**JIT)
def body_rates_batch(angles, rates, accels, wb, ab):
    """Euler angles, rates, accelerations (N, 3) -> body omega, alpha (N, 3)."""
    for n in range(angles.shape[0]):
        w0, w1, w2, a0, a1, a2 = body_rates(
            angles[n, 0], angles[n, 1], rates[n, 0], rates[n, 1], rates[n, 2], accels[n, 0], accels[n, 1], accels[n, 2]
        )
        wb[n, 0], wb[n, 1], wb[n, 2] = w0, w1, w2
        ab[n, 0], ab[n, 1], ab[n, 2] = a0, a1, a2


@njit(**JIT)
def lengths_batch(pose, a, b, lengths):
    """Leg lengths only (N, 6): the cheap path for feasibility checks and sweeps."""
    R = np.empty((3, 3))
    for n in range(pose.shape[0]):
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        for i in range(6):
            lengths[n, i] = _leg_geometry(pose[n, 0], pose[n, 1], pose[n, 2], R, a[i, 0], a[i, 1], a[i, 2],
                                          b[i, 0], b[i, 1], b[i, 2])[0]


@njit(**JIT)
def kinematics_batch(pose, rate, accel, euler, a, b, lengths, speeds, accels, J):
    """Full leg kinematics for N samples: (N, 6) lengths, speeds, accelerations; J (N, 6, 6).

    Inputs as for :func:`_load_sample` (Euler form or twist form).
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    tw = np.empty(6)
    twa = np.empty(6)
    vA = np.empty((6, 3))
    aA = np.empty((6, 3))
    for n in range(pose.shape[0]):
        _load_sample(pose, rate, accel, n, euler, p, R, tw, twa)
        _legs(p, R, tw, twa, n, a, b, lengths, speeds, accels, J, vA, aA)
