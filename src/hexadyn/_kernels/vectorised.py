"""Numpy twins of six batch kernels: whole-batch array expressions, no numba.

A numba kernel costs nothing to call once compiled, but a process that has not compiled it
pays numba's start (about 0.5 s) and, on the first run after install, its compilation (9-11 s
for the six kernels below).  For a small batch in a short-lived process (``hexadyn
reproduce``: four motions of 401 samples; a hexapod's neutral-pose check: one pose) numpy
evaluates the same formulas in a few milliseconds.  These functions take the arguments of
their namesakes (:mod:`.geometry`, :mod:`.dynamics`, :mod:`.plausibility`,
:mod:`.singular`) and fill the same outputs:

* ``lengths_batch``, ``kinematics_batch`` (geometry);
* ``inverse_dynamics_batch`` (dynamics; legs with mass are handed to the numba kernel);
* ``plausibility_batch`` (plausibility);
* ``det_batch``, ``det_cond_batch`` (singular).

Every expression is written in the numba kernel's order of operations, and the eliminations
use the same partial pivoting, so the results agree to rounding; most are identical bit for
bit (``tests/kernels/test_vectorised.py`` holds them to it).  The code is a translation of
the numba kernels, one statement per statement: a change to a kernel's formula must be made
here too, and the twin test fails until it is.

Selected by :func:`hexadyn._kernels.numpy_kernels` (a context), or called directly.  May import
numpy only.
"""

from __future__ import annotations

import numpy as np

__all__ = ["lengths_batch", "kinematics_batch", "inverse_dynamics_batch", "plausibility_batch",
           "det_batch", "det_cond_batch"]


# -- geometry -------------------------------------------------------------------------------
def _rotation(phi, theta, psi):
    """The nine entries (row-major) of Rz(psi) Ry(theta) Rx(phi), as geometry.rotation."""
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    cp, sp = np.cos(psi), np.sin(psi)
    return (cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
            sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
            -st, ct * sf, ct * cf)


def _body_rates(phi, theta, dphi, dtheta, dpsi, ddphi, ddtheta, ddpsi):
    """geometry.body_rates: body omega and alpha (platform frame) from Euler-angle rates."""
    cf, sf = np.cos(phi), np.sin(phi)
    ct, st = np.cos(theta), np.sin(theta)
    w0 = dphi - dpsi * st
    w1 = dtheta * cf + dpsi * ct * sf
    w2 = -dtheta * sf + dpsi * ct * cf
    a0 = ddphi - ddpsi * st - dpsi * ct * dtheta
    a1 = ddtheta * cf + ddpsi * ct * sf - dtheta * sf * dphi + dpsi * (cf * ct * dphi - sf * st * dtheta)
    a2 = -ddtheta * sf + ddpsi * ct * cf - dtheta * cf * dphi - dpsi * (sf * ct * dphi + cf * st * dtheta)
    return w0, w1, w2, a0, a1, a2


def _load_sample(pose, rate, accel, euler):
    """geometry._load_sample for all samples: p (3), R (9, row-major), tw, twa (6), each (N,)."""
    p = (pose[:, 0], pose[:, 1], pose[:, 2])
    if euler:
        R = _rotation(pose[:, 3], pose[:, 4], pose[:, 5])
        w0, w1, w2, a0, a1, a2 = _body_rates(pose[:, 3], pose[:, 4], rate[:, 3], rate[:, 4], rate[:, 5],
                                             accel[:, 3], accel[:, 4], accel[:, 5])
        tw = tuple(rate[:, i] for i in range(3)) + tuple(
            R[3 * i] * w0 + R[3 * i + 1] * w1 + R[3 * i + 2] * w2 for i in range(3))
        twa = tuple(accel[:, i] for i in range(3)) + tuple(
            R[3 * i] * a0 + R[3 * i + 1] * a1 + R[3 * i + 2] * a2 for i in range(3))
    else:
        R = tuple(pose[:, 3 + k] for k in range(9))
        tw = tuple(rate[:, i] for i in range(6))
        twa = tuple(accel[:, i] for i in range(6))
    return p, R, tw, twa


def _col(v):
    return v[:, None]


def _legs(p, R, tw, twa, a, b, lengths, speeds, accels, J):
    """geometry._legs (with leg_row) for all samples: fills lengths, speeds, accels (N, 6) and
    J (N, 6, 6); returns r = R a_i and the joint velocities and accelerations, each (N, 6)."""
    R00, R01, R02, R10, R11, R12, R20, R21, R22 = (_col(v) for v in R)
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    rx = R00 * a0 + R01 * a1 + R02 * a2
    ry = R10 * a0 + R11 * a1 + R12 * a2
    rz = R20 * a0 + R21 * a1 + R22 * a2
    lx = _col(p[0]) + rx - b[:, 0]
    ly = _col(p[1]) + ry - b[:, 1]
    lz = _col(p[2]) + rz - b[:, 2]
    length = np.sqrt(lx * lx + ly * ly + lz * lz)
    inv = 1.0 / length
    ux, uy, uz = lx * inv, ly * inv, lz * inv
    J[:, :, 0], J[:, :, 1], J[:, :, 2] = ux, uy, uz
    J[:, :, 3] = ry * uz - rz * uy
    J[:, :, 4] = rz * ux - rx * uz
    J[:, :, 5] = rx * uy - ry * ux
    wx, wy, wz = (_col(v) for v in tw[3:])
    bx, by, bz = (_col(v) for v in twa[3:])
    tx = wy * rz - wz * ry
    ty = wz * rx - wx * rz
    tz = wx * ry - wy * rx
    vx = _col(tw[0]) + tx
    vy = _col(tw[1]) + ty
    vz = _col(tw[2]) + tz
    speed = ux * vx + uy * vy + uz * vz
    ax = _col(twa[0]) + (by * rz - bz * ry) + (wy * tz - wz * ty)
    ay = _col(twa[1]) + (bz * rx - bx * rz) + (wz * tx - wx * tz)
    az = _col(twa[2]) + (bx * ry - by * rx) + (wx * ty - wy * tx)
    lengths[:] = length
    speeds[:] = speed
    accels[:] = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - speed * speed) * inv


def lengths_batch(pose, a, b, lengths):
    """geometry.lengths_batch: leg lengths (N, 6) of poses (N, 6)."""
    R00, R01, R02, R10, R11, R12, R20, R21, R22 = (_col(v) for v in _rotation(pose[:, 3], pose[:, 4], pose[:, 5]))
    a0, a1, a2 = a[:, 0], a[:, 1], a[:, 2]
    lx = _col(pose[:, 0]) + R00 * a0 + R01 * a1 + R02 * a2 - b[:, 0]
    ly = _col(pose[:, 1]) + R10 * a0 + R11 * a1 + R12 * a2 - b[:, 1]
    lz = _col(pose[:, 2]) + R20 * a0 + R21 * a1 + R22 * a2 - b[:, 2]
    lengths[:] = np.sqrt(lx * lx + ly * ly + lz * lz)


def kinematics_batch(pose, rate, accel, euler, a, b, lengths, speeds, accels, J):
    """geometry.kinematics_batch: leg lengths, speeds, accelerations (N, 6) and J (N, 6, 6)."""
    with np.errstate(all="ignore"):
        _legs(*_load_sample(pose, rate, accel, euler), a, b, lengths, speeds, accels, J)


# -- dynamics -------------------------------------------------------------------------------
def _platform_wrenches(R, tw, twa, mass, com, inertia, g, wp):
    """dynamics._platform_wrenches for all samples: fills wp[0] (inertial), wp[1] (gravity)."""
    cx, cy, cz = com[0], com[1], com[2]
    I = inertia
    R00, R01, R02, R10, R11, R12, R20, R21, R22 = R
    wx, wy, wz = tw[3:]
    bx, by, bz = twa[3:]
    w0 = R00 * wx + R10 * wy + R20 * wz
    w1 = R01 * wx + R11 * wy + R21 * wz
    w2 = R02 * wx + R12 * wy + R22 * wz
    a0 = R00 * bx + R10 * by + R20 * bz
    a1 = R01 * bx + R11 * by + R21 * bz
    a2 = R02 * bx + R12 * by + R22 * bz
    rx = R00 * cx + R01 * cy + R02 * cz
    ry = R10 * cx + R11 * cy + R12 * cz
    rz = R20 * cx + R21 * cy + R22 * cz
    tx = wy * rz - wz * ry
    ty = wz * rx - wx * rz
    tz = wx * ry - wy * rx
    fx = mass * (twa[0] + (by * rz - bz * ry) + (wy * tz - wz * ty))
    fy = mass * (twa[1] + (bz * rx - bx * rz) + (wz * tx - wx * tz))
    fz = mass * (twa[2] + (bx * ry - by * rx) + (wx * ty - wy * tx))
    iw0 = I[0, 0] * w0 + I[0, 1] * w1 + I[0, 2] * w2
    iw1 = I[1, 0] * w0 + I[1, 1] * w1 + I[1, 2] * w2
    iw2 = I[2, 0] * w0 + I[2, 1] * w1 + I[2, 2] * w2
    h0 = I[0, 0] * a0 + I[0, 1] * a1 + I[0, 2] * a2 + (w1 * iw2 - w2 * iw1)
    h1 = I[1, 0] * a0 + I[1, 1] * a1 + I[1, 2] * a2 + (w2 * iw0 - w0 * iw2)
    h2 = I[2, 0] * a0 + I[2, 1] * a1 + I[2, 2] * a2 + (w0 * iw1 - w1 * iw0)
    wp[0, :, 0], wp[0, :, 1], wp[0, :, 2] = fx, fy, fz
    wp[0, :, 3] = R00 * h0 + R01 * h1 + R02 * h2 + (ry * fz - rz * fy)
    wp[0, :, 4] = R10 * h0 + R11 * h1 + R12 * h2 + (rz * fx - rx * fz)
    wp[0, :, 5] = R20 * h0 + R21 * h1 + R22 * h2 + (rx * fy - ry * fx)
    fx, fy, fz = -mass * g[0], -mass * g[1], -mass * g[2]
    wp[1, :, 0], wp[1, :, 1], wp[1, :, 2] = fx, fy, fz
    wp[1, :, 3] = ry * fz - rz * fy
    wp[1, :, 4] = rz * fx - rx * fz
    wp[1, :, 5] = rx * fy - ry * fx


def _load_wrench(R, load_force, load_moment, load_point, load_in_platform, wp):
    """dynamics._load_wrench for all samples: fills wp[2] (minus the loads' resultant at O')."""
    R00, R01, R02, R10, R11, R12, R20, R21, R22 = R
    ex = ey = ez = mx = my = mz = 0.0
    for k in range(load_force.shape[0]):
        f0, f1, f2 = load_force[k, :, 0], load_force[k, :, 1], load_force[k, :, 2]
        m0, m1, m2 = load_moment[k, :, 0], load_moment[k, :, 1], load_moment[k, :, 2]
        if load_in_platform[k]:
            f0, f1, f2 = (R00 * f0 + R01 * f1 + R02 * f2, R10 * f0 + R11 * f1 + R12 * f2,
                          R20 * f0 + R21 * f1 + R22 * f2)
            m0, m1, m2 = (R00 * m0 + R01 * m1 + R02 * m2, R10 * m0 + R11 * m1 + R12 * m2,
                          R20 * m0 + R21 * m1 + R22 * m2)
        p0, p1, p2 = load_point[k, 0], load_point[k, 1], load_point[k, 2]
        qx = R00 * p0 + R01 * p1 + R02 * p2
        qy = R10 * p0 + R11 * p1 + R12 * p2
        qz = R20 * p0 + R21 * p1 + R22 * p2
        ex = ex + f0
        ey = ey + f1
        ez = ez + f2
        mx = mx + (qy * f2 - qz * f1 + m0)
        my = my + (qz * f0 - qx * f2 + m1)
        mz = mz + (qx * f1 - qy * f0 + m2)
    for c, v in enumerate((ex, ey, ez, mx, my, mz)):
        wp[2, :, c] = -v


def _first_max(col):
    """Row of the first largest entry of col (N, m), NaN never chosen (the kernels' ``>`` scan)."""
    return np.argmax(np.where(np.isnan(col), -np.inf, col), axis=1)


def _gauss_jordan(M, ncols):
    """linalg.gauss_jordan (tiny = 0) of a batch M (N, 6, ncols), in place; det (N,), 0 if singular."""
    n = M.shape[0]
    idx = np.arange(n)
    det = np.ones(n)
    ok = np.ones(n, dtype=bool)
    for k in range(6):
        col = np.abs(M[:, k:, k])
        p = k + _first_max(col)
        big = np.where(np.isnan(col[:, 0]), np.nan, col[idx, p - k])
        ok &= (big > 0.0) & np.isfinite(big)
        swap = p != k
        det = np.where(swap, -det, det)
        rk, rp = M[idx, k].copy(), M[idx, p].copy()
        M[idx, p] = rk
        M[idx, k] = rp
        det = det * M[:, k, k]
        inv = 1.0 / M[:, k, k]
        M[:, k, :ncols] *= inv[:, None]
        for i in range(6):
            if i != k:
                f = M[:, i, k].copy()
                upd = M[:, i, :ncols] - f[:, None] * M[:, k, :ncols]
                M[:, i, :ncols] = np.where((f != 0.0)[:, None], upd, M[:, i, :ncols])
    return np.where(ok, det, 0.0)


def _col_sum_max(A, rows, cols, by_rows):
    """max over columns (by_rows: rows) of the sum of |A| along the other index, in index order."""
    best = 0.0
    for j in cols:
        s = 0.0
        for i in rows:
            s = s + np.abs(A[:, j, i] if by_rows else A[:, i, j])
        best = np.where(s > best, s, best)
    return best


def inverse_dynamics_batch(
    pose, rate, accel, euler, a, b, mass, com, inertia, gravity,
    load_force, load_moment, load_point, load_in_platform, legs, has_legs,
    lengths, speeds, accels, J, wrench_parts, force_parts, forces, cond1, leg_q,
):
    """dynamics.inverse_dynamics_batch (same arguments and outputs).  Legs with mass are
    handed to the numba kernel (their Newton-Euler has no twin here)."""
    if has_legs:
        from .dynamics import inverse_dynamics_batch as kernel

        return kernel(pose, rate, accel, euler, a, b, mass, com, inertia, gravity, load_force, load_moment,
                      load_point, load_in_platform, legs, has_legs, lengths, speeds, accels, J, wrench_parts,
                      force_parts, forces, cond1, leg_q)
    n = pose.shape[0]
    with np.errstate(all="ignore"):
        p, R, tw, twa = _load_sample(pose, rate, accel, euler)
        _legs(p, R, tw, twa, a, b, lengths, speeds, accels, J)
        _platform_wrenches(R, tw, twa, mass, com, inertia, gravity, wrench_parts)
        _load_wrench(R, load_force, load_moment, load_point, load_in_platform, wrench_parts)
        # linalg._solve_wrenches: Gauss-Jordan of [J^T | I], then F = (J^T)^-1 w per part
        M = np.zeros((n, 6, 12))
        M[:, :, :6] = J.transpose(0, 2, 1)
        M[:, range(6), range(6, 12)] = 1.0
        norm = _col_sum_max(J, range(6), range(6), by_rows=True)  # 1-norm of J^T: max row sum of |J|
        ok = _gauss_jordan(M, 12) != 0.0
        inv_norm = _col_sum_max(M, range(6), range(6, 12), by_rows=False)
        cond1[:] = np.where(ok, norm * inv_norm, np.inf)
        for k in range(3):
            acc = 0.0
            for j in range(6):
                acc = acc + M[:, :, 6 + j] * wrench_parts[k, :, j, None]
            force_parts[k] = np.where(ok[:, None], acc, np.nan)
        forces[:] = force_parts[0] + force_parts[1] + force_parts[2]


# -- singular -------------------------------------------------------------------------------
def _lu(A):
    """linalg.lu (tiny = 0, no right-hand side) of a batch A (N, 6, 6), in place; det (N,)."""
    n = A.shape[0]
    idx = np.arange(n)
    det = np.ones(n)
    ok = np.ones(n, dtype=bool)
    for k in range(6):
        col = np.abs(A[:, k:, k])
        p = k + _first_max(col)
        big = np.where(np.isnan(col[:, 0]), np.nan, col[idx, p - k])
        ok &= (big > 0.0) & np.isfinite(big)
        det = np.where(p != k, -det, det)
        rk, rp = A[idx, k].copy(), A[idx, p].copy()
        A[idx, p] = rk
        A[idx, k] = rp
        det = det * A[:, k, k]
        inv = 1.0 / A[:, k, k]
        for i in range(k + 1, 6):
            f = A[:, i, k] * inv
            A[:, i, k] = f
            upd = A[:, i, k + 1:] - f[:, None] * A[:, k, k + 1:]
            A[:, i, k + 1:] = np.where((f != 0.0)[:, None], upd, A[:, i, k + 1:])
    return np.where(ok, det, 0.0)


def _inverse_norm1(A):
    """linalg._inverse_norm1: 1-norm of A^-1 from the LU factors in A (N, 6, 6)."""
    n = A.shape[0]
    X = np.zeros((n, 6, 6))
    for i in range(6):  # L^-1
        X[:, i, i] = 1.0
        for k in range(i):
            f = A[:, i, k]
            for j in range(k + 1):
                X[:, i, j] = X[:, i, j] - f * X[:, k, j]
    for i in range(5, -1, -1):  # U^-1 L^-1
        for k in range(i + 1, 6):
            u = A[:, i, k, None]
            X[:, i, :] = X[:, i, :] - u * X[:, k, :]
        X[:, i, :] *= (1.0 / A[:, i, i])[:, None]
    return _col_sum_max(X, range(6), range(6), by_rows=False)


def det_batch(J, det):
    """singular.det_batch: det J (N,) of J (N, 6, 6)."""
    with np.errstate(all="ignore"):
        det[:] = _lu(J.copy())


def det_cond_batch(J, det, cond):
    """singular.det_cond_batch: det J and the 1-norm condition number of J (inf if singular)."""
    with np.errstate(all="ignore"):
        norm = _col_sum_max(J, range(6), range(6), by_rows=False)
        A = J.copy()
        d = _lu(A)
        singular = d == 0.0
        det[:] = d
        cond[:] = np.where(singular, np.inf, norm * _inverse_norm1(A))


# -- plausibility ---------------------------------------------------------------------------
def _after(start, now):
    """The previous sample's values of now (N, P): start (P,) before sample 0."""
    return np.concatenate([start[None], now[:-1]])


def plausibility_batch(L, J, short, long, has_plane, normal, base_height, pair_i, pair_j, d, side0, cross0,
                       inside0, clear0, valid, margin, code, which):
    """plausibility.plausibility_batch (same arguments; fills code and which (N,))."""
    n = L.shape[0]
    code[:] = 0
    which[:] = -1
    if n == 0:
        return
    rows = np.arange(n)
    with np.errstate(all="ignore"):
        if has_plane:
            h = base_height + L * (J[:, :, 0] * normal[0] + J[:, :, 1] * normal[1] + J[:, :, 2] * normal[2])
            h = np.where(np.isnan(h), np.inf, h)
            arg = np.argmin(h, axis=1)
            hit = h[rows, arg] <= 0.0
            code[hit] = 1
            which[hit] = arg[hit]
        pairs = np.flatnonzero(valid)
        i, j = pair_i[pairs], pair_j[pairs]
        lix, liy, liz = (L[:, i] * J[:, i, c] for c in range(3))
        ljx, ljy, ljz = (L[:, j] * J[:, j, c] for c in range(3))
        dx, dy, dz = d[pairs, 0], d[pairs, 1], d[pairs, 2]
        cx, cy, cz = liy * ljz - liz * ljy, liz * ljx - lix * ljz, lix * ljy - liy * ljx
        side = dx * cx + dy * cy + dz * cz
        pcx, pcy, pcz = (_after(cross0[pairs, c], v) for c, v in enumerate((cx, cy, cz)))
        same_normal = cx * pcx + cy * pcy + cz * pcz > 0.0
        aa = lix * lix + liy * liy + liz * liz
        bb = lix * ljx + liy * ljy + liz * ljz
        cc = ljx * ljx + ljy * ljy + ljz * ljz
        dd = lix * dx + liy * dy + liz * dz
        ee = ljx * dx + ljy * dy + ljz * dz
        den = aa * cc - bb * bb
        s = (dd * cc - bb * ee) / den
        t = (bb * dd - aa * ee) / den
        inside = (den > 0.0) & (margin <= s) & (s <= 1.0 - margin) & (margin <= t) & (t <= 1.0 - margin)
        trusted = np.ones_like(inside)
        trusted[0] = clear0[pairs]
        flip = inside & _after(inside0[pairs], inside) & trusted & same_normal & (side * _after(side0[pairs], side) < 0.0)
        state = (np.cumsum(flip, axis=0) % 2).astype(bool)
        size = np.sqrt(aa * cc * (dx * dx + dy * dy + dz * dz))
        touching = inside & (np.abs(side) <= 1e-12 * size)
        bad = state | touching
        crossed = (code == 0) & bad.any(axis=1)
        code[crossed] = 2
        which[crossed] = pairs[np.argmax(bad[crossed], axis=1)]
        out = (L < short) | (L > long)
        off = (code == 0) & out.any(axis=1)
        code[off] = 3
        which[off] = np.argmax(out[off], axis=1)
