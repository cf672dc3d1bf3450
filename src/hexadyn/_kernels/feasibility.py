"""Design kernels: feasibility of poses (leg lengths, joint angles, leg clearance) and the
scaled condition number of a batch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT
from .geometry import _legs, rotation
from .linalg import _invert_transpose


@njit(**JIT)
def _segment_distance(p1x, p1y, p1z, q1x, q1y, q1z, p2x, p2y, p2z, q2x, q2y, q2z):
    """Shortest distance between segments p1-q1 and p2-q2 (clamped closest points)."""
    d1x, d1y, d1z = q1x - p1x, q1y - p1y, q1z - p1z
    d2x, d2y, d2z = q2x - p2x, q2y - p2y, q2z - p2z
    rx, ry, rz = p1x - p2x, p1y - p2y, p1z - p2z
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    c = d1x * rx + d1y * ry + d1z * rz
    b = d1x * d2x + d1y * d2y + d1z * d2z
    denom = a * e - b * b
    s = 0.0
    if denom > 1e-300:
        s = min(max((b * f - c * e) / denom, 0.0), 1.0)
    t = (b * s + f) / e
    if t < 0.0:
        t = 0.0
        s = min(max(-c / a, 0.0), 1.0)
    elif t > 1.0:
        t = 1.0
        s = min(max((b - c) / a, 0.0), 1.0)
    dx = rx + d1x * s - d2x * t
    dy = ry + d1y * s - d2y * t
    dz = rz + d1z * s - d2z * t
    return math.sqrt(dx * dx + dy * dy + dz * dz)


@njit(**JIT)
def feasibility_batch(pose, a, b, lmin, lmax, base_axes, base_cos, plat_axes, plat_cos, diameter, code, leg):
    """Check N poses against the limits; code (N,) int8 and leg (N,) int8 are filled.

    code: 0 feasible, 1 leg too short, 2 leg too long, 3 base joint angle, 4 platform joint
    angle, 5 two legs closer than ``diameter``; ``leg`` is the (0-based) leg, or for code 5
    the first leg of the pair times 8 plus the second.  Checks run in this order and stop at
    the first violation.  A joint check is skipped where its cos limit is <= -1, the clearance
    check where ``diameter`` <= 0.
    """
    R = np.empty((3, 3))
    A = np.empty((6, 3))
    U = np.empty((6, 3))
    check_base = False
    check_plat = False
    for i in range(6):
        if base_cos[i] > -1.0:
            check_base = True
        if plat_cos[i] > -1.0:
            check_plat = True
    for n in range(pose.shape[0]):
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        c = 0
        k = 0
        for i in range(6):
            ax = pose[n, 0] + R[0, 0] * a[i, 0] + R[0, 1] * a[i, 1] + R[0, 2] * a[i, 2]
            ay = pose[n, 1] + R[1, 0] * a[i, 0] + R[1, 1] * a[i, 1] + R[1, 2] * a[i, 2]
            az = pose[n, 2] + R[2, 0] * a[i, 0] + R[2, 1] * a[i, 1] + R[2, 2] * a[i, 2]
            A[i, 0], A[i, 1], A[i, 2] = ax, ay, az
            lx, ly, lz = ax - b[i, 0], ay - b[i, 1], az - b[i, 2]
            length = math.sqrt(lx * lx + ly * ly + lz * lz)
            if length < lmin[i]:
                c, k = 1, i
                break
            if length > lmax[i]:
                c, k = 2, i
                break
            U[i, 0], U[i, 1], U[i, 2] = lx / length, ly / length, lz / length
        if c == 0 and check_base:
            for i in range(6):
                cosang = U[i, 0] * base_axes[i, 0] + U[i, 1] * base_axes[i, 1] + U[i, 2] * base_axes[i, 2]
                if cosang < base_cos[i]:
                    c, k = 3, i
                    break
        if c == 0 and check_plat:
            for i in range(6):
                # the leg leaves the platform joint along -u; the mounting axis turns with the platform
                nx = R[0, 0] * plat_axes[i, 0] + R[0, 1] * plat_axes[i, 1] + R[0, 2] * plat_axes[i, 2]
                ny = R[1, 0] * plat_axes[i, 0] + R[1, 1] * plat_axes[i, 1] + R[1, 2] * plat_axes[i, 2]
                nz = R[2, 0] * plat_axes[i, 0] + R[2, 1] * plat_axes[i, 1] + R[2, 2] * plat_axes[i, 2]
                cosang = -(U[i, 0] * nx + U[i, 1] * ny + U[i, 2] * nz)
                if cosang < plat_cos[i]:
                    c, k = 4, i
                    break
        if c == 0 and diameter > 0.0:
            for i in range(6):
                for j in range(i + 1, 6):
                    d = _segment_distance(b[i, 0], b[i, 1], b[i, 2], A[i, 0], A[i, 1], A[i, 2],
                                          b[j, 0], b[j, 1], b[j, 2], A[j, 0], A[j, 1], A[j, 2])
                    if d < diameter:
                        c, k = 5, i * 8 + j
                        break
                if c:
                    break
        code[n] = c
        leg[n] = k


@njit(**JIT)
def scaled_cond1_batch(pose, a, b, length_scale, out):
    """1-norm condition number of J^T for N poses, rotation columns of J divided by length_scale.

    Exact (from the Gauss-Jordan inverse); inf where J is singular.  For 6 x 6 matrices
    cond_2 <= 6 cond_1, so this screens the 2-norm condition number cheaply.
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    tw = np.zeros(6)
    twa = np.zeros(6)
    vA = np.empty((6, 3))
    aA = np.empty((6, 3))
    L = np.empty((1, 6))
    Ld = np.empty((1, 6))
    Ldd = np.empty((1, 6))
    J = np.empty((1, 6, 6))
    M = np.empty((6, 12))
    inv = 1.0 / length_scale
    for n in range(pose.shape[0]):
        p[0], p[1], p[2] = pose[n, 0], pose[n, 1], pose[n, 2]
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        _legs(p, R, tw, twa, 0, a, b, L, Ld, Ldd, J, vA, aA)
        for i in range(6):
            for k in range(3, 6):
                J[0, i, k] *= inv
        out[n] = _invert_transpose(J, 0, M)
