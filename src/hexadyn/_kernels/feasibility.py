"""Design kernels: feasibility of poses (leg lengths, joint angles, leg clearance) and the
scaled condition number of a batch.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT
from .geometry import _legs, rotation
from .lean import TRIG_LIMIT, sincos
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


# -- the lean common path: stroke and joint angles, one pose per SIMD lane --------------------
#: Lanes per block and the rows of the block buffer (row r of lane k at F[r * FW + k]): the
#: position, the rotation R (9 rows), then per lane the first stroke violation (code, leg),
#: the first base- and platform-angle violation (leg, -1 if none), the near-bound flag, the
#: three Euler angles.
FW = 64
_FR = 3
_FS_CODE, _FS_LEG, _FB_LEG, _FP_LEG, _FNEAR = 12, 13, 14, 15, 16
_FANG = 17  # three rows: the Euler angles
_F_ROWS = 20
#: A length within this relative distance of a bound, or a joint-angle cosine within this of
#: its limit, is decided again by :func:`feasibility_batch`'s own arithmetic (the lean pass
#: computes the rotation with its own sine and cosine, a few ulp off libm's).
NEAR = 1e-10


@njit(**JIT)
def _fill_rotation(pose, n0, m, F):
    """Position and rotation rows of poses [n0, n0 + m); the violation rows reset.

    Returns how many of the 6 m values are not finite (the caller's validation).
    """
    over = 0
    bad = 0
    for k in range(m):
        F[k] = pose[n0 + k, 0]
        F[FW + k] = pose[n0 + k, 1]
        F[2 * FW + k] = pose[n0 + k, 2]
        for j in range(3):
            v = pose[n0 + k, j]
            bad += 0 if v - v == 0.0 else 1
            v = pose[n0 + k, 3 + j]
            bad += 0 if v - v == 0.0 else 1
            F[(_FANG + j) * FW + k] = v
            over += 1 if abs(v) > TRIG_LIMIT else 0
        F[_FS_CODE * FW + k] = 0.0
        F[_FS_LEG * FW + k] = 0.0
        F[_FB_LEG * FW + k] = -1.0
        F[_FP_LEG * FW + k] = -1.0
        F[_FNEAR * FW + k] = 0.0
    if over:  # huge angles: libm's full range reduction
        for k in range(m):
            ang0, ang1, ang2 = F[_FANG * FW + k], F[(_FANG + 1) * FW + k], F[(_FANG + 2) * FW + k]
            _rotation_rows(F, k, math.sin(ang0), math.cos(ang0), math.sin(ang1), math.cos(ang1), math.sin(ang2),
                           math.cos(ang2))
    else:  # (a loop on the rows of F alone: it vectorises)
        for k in range(m):
            sf, cf = sincos(F[_FANG * FW + k])
            st, ct = sincos(F[(_FANG + 1) * FW + k])
            sp, cp = sincos(F[(_FANG + 2) * FW + k])
            _rotation_rows(F, k, sf, cf, st, ct, sp, cp)
    return bad


@njit(inline="always", **JIT)
def _rotation_rows(F, k, sf, cf, st, ct, sp, cp):
    F[(_FR + 0) * FW + k] = cp * ct
    F[(_FR + 1) * FW + k] = cp * st * sf - sp * cf
    F[(_FR + 2) * FW + k] = cp * st * cf + sp * sf
    F[(_FR + 3) * FW + k] = sp * ct
    F[(_FR + 4) * FW + k] = sp * st * sf + cp * cf
    F[(_FR + 5) * FW + k] = sp * st * cf - cp * sf
    F[(_FR + 6) * FW + k] = -st
    F[(_FR + 7) * FW + k] = ct * sf
    F[(_FR + 8) * FW + k] = ct * cf


@njit(**JIT)
def _lanes_leg(F, m, i, a0, a1, a2, b0, b1, b2, lo, hi, bx, by, bz, bc, px, py, pz, pc, check_base, check_plat):
    """Leg i of every lane: stroke, base and platform angle; legs run from 5 down to 0, so the
    first violating leg of each kind is the one left in its row."""
    fi = float(i)
    for k in range(m):
        R00, R01, R02 = F[(_FR + 0) * FW + k], F[(_FR + 1) * FW + k], F[(_FR + 2) * FW + k]
        R10, R11, R12 = F[(_FR + 3) * FW + k], F[(_FR + 4) * FW + k], F[(_FR + 5) * FW + k]
        R20, R21, R22 = F[(_FR + 6) * FW + k], F[(_FR + 7) * FW + k], F[(_FR + 8) * FW + k]
        lx = F[k] + R00 * a0 + R01 * a1 + R02 * a2 - b0
        ly = F[FW + k] + R10 * a0 + R11 * a1 + R12 * a2 - b1
        lz = F[2 * FW + k] + R20 * a0 + R21 * a1 + R22 * a2 - b2
        length = math.sqrt(lx * lx + ly * ly + lz * lz)
        inv = 1.0 / length
        ux, uy, uz = lx * inv, ly * inv, lz * inv
        # (bitwise & and |, not `and` / `or`: no branches, so that the lane loop vectorises)
        near = (abs(length - lo) <= NEAR * lo) | (abs(length - hi) <= NEAR * hi)
        short = length < lo
        bad_s = short | (length > hi)
        sc = F[_FS_CODE * FW + k]
        sl = F[_FS_LEG * FW + k]
        F[_FS_CODE * FW + k] = (1.0 if short else 2.0) if bad_s else sc
        F[_FS_LEG * FW + k] = fi if bad_s else sl
        cb = ux * bx + uy * by + uz * bz
        bad_b = (cb < bc) & check_base
        near = near | ((abs(cb - bc) <= NEAR) & check_base)
        bl = F[_FB_LEG * FW + k]
        F[_FB_LEG * FW + k] = fi if bad_b else bl
        nx = R00 * px + R01 * py + R02 * pz
        ny = R10 * px + R11 * py + R12 * pz
        nz = R20 * px + R21 * py + R22 * pz
        cp = -(ux * nx + uy * ny + uz * nz)
        bad_p = (cp < pc) & check_plat
        near = near | ((abs(cp - pc) <= NEAR) & check_plat)
        pl = F[_FP_LEG * FW + k]
        F[_FP_LEG * FW + k] = fi if bad_p else pl
        nr = F[_FNEAR * FW + k]
        F[_FNEAR * FW + k] = 1.0 if near else nr


@njit(**JIT)
def feasibility_lean(pose, a, b, lmin, lmax, base_axes, base_cos, plat_axes, plat_cos, code, leg, other):
    """As :func:`feasibility_batch` without the clearance check, in blocks of FW poses per SIMD
    lane; fills code (N,) and the 1-based leg (N,) (0 where feasible), other (N,) zeros.

    The same codes as :func:`feasibility_batch`: a pose with a length or angle cosine within
    :data:`NEAR` of a bound is checked again by its exact code.  Returns the number of values
    of ``pose`` that are not finite (their codes are meaningless).
    """
    check_base = False
    check_plat = False
    for i in range(6):
        if base_cos[i] > -1.0:
            check_base = True
        if plat_cos[i] > -1.0:
            check_plat = True
    F = np.empty(_F_ROWS * FW)
    c1 = np.empty(1, np.int8)
    k1 = np.empty(1, np.int8)
    n = pose.shape[0]
    bad = 0
    for n0 in range(0, n, FW):
        m = min(FW, n - n0)
        bad += _fill_rotation(pose, n0, m, F)
        for i in range(5, -1, -1):
            _lanes_leg(F, m, i, a[i, 0], a[i, 1], a[i, 2], b[i, 0], b[i, 1], b[i, 2], lmin[i], lmax[i],
                       base_axes[i, 0], base_axes[i, 1], base_axes[i, 2], base_cos[i],
                       plat_axes[i, 0], plat_axes[i, 1], plat_axes[i, 2], plat_cos[i], check_base, check_plat)
        for k in range(m):
            other[n0 + k] = 0
            if F[_FNEAR * FW + k] != 0.0:
                feasibility_batch(pose[n0 + k:n0 + k + 1], a, b, lmin, lmax, base_axes, base_cos, plat_axes,
                                  plat_cos, 0.0, c1, k1)
                c, i = int(c1[0]), int(k1[0])
            elif F[_FS_CODE * FW + k] != 0.0:
                c, i = int(F[_FS_CODE * FW + k]), int(F[_FS_LEG * FW + k])
            elif F[_FB_LEG * FW + k] >= 0.0:
                c, i = 3, int(F[_FB_LEG * FW + k])
            elif F[_FP_LEG * FW + k] >= 0.0:
                c, i = 4, int(F[_FP_LEG * FW + k])
            else:
                c, i = 0, -1
            code[n0 + k] = c
            leg[n0 + k] = i + 1 if c else 0
    return bad
