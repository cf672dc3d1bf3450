"""Numpy twins of six batch kernels: whole-batch array expressions, no numba.

A numba kernel costs nothing to call once compiled, but a process that has not compiled it
pays numba's start (about 0.5 s) and, on the first run after install, its compilation (8-11 s
for the six kernels below).  For a small batch in a short-lived process (``hexadyn
reproduce``: four motions of 401 samples; a hexapod's neutral-pose check: one pose) numpy
evaluates the same formulas in a few milliseconds.  These functions take the arguments of
their namesakes (:mod:`.geometry`, :mod:`.dynamics`, :mod:`.plausibility`,
:mod:`.singular`) and fill the same outputs:

* ``lengths_batch``, ``kinematics_batch`` (geometry);
* ``inverse_dynamics_batch`` (dynamics; legs with mass are handed to the numba kernel);
* ``plausibility_batch`` (plausibility);
* ``det_batch``, ``det_cond_batch`` (singular).

The per-sample formulas are not written here: these functions evaluate the very functions
the kernels compile (:mod:`.formulas`) on whole arrays.  What is written here is the part
that a batch changes: the loops over samples (the plausibility screen's passes through each
other become a cumulative count) and the 6 x 6 eliminations, with the kernels' partial
pivoting and order of operations.  The results are the kernels', bit for bit
(``tests/kernels/test_vectorised.py`` holds them to it).

Selected by :func:`hexadyn._kernels.numpy_kernels` (a context), or called directly.  Imports
numpy and :mod:`.formulas`; a numba kernel only when a batch is handed to it (legs with mass,
more than :data:`MAX_SAMPLES` samples).
"""

from __future__ import annotations

import functools
import importlib

import numpy as np

from . import formulas

__all__ = ["lengths_batch", "kinematics_batch", "inverse_dynamics_batch", "plausibility_batch",
           "det_batch", "det_cond_batch"]


#: Batches of more samples than this go to the compiled kernel (the same results): numpy's
#: temporaries grow with the batch (about 1.5 kB per sample in the inverse dynamics), and at
#: this size the kernel's compilation is the smaller cost.
MAX_SAMPLES = 20_000


def _twin(module: str):
    """Mark the numpy twin of the kernel of the same name in ``module``: batches (the first
    argument's first axis) of more than :data:`MAX_SAMPLES` samples are handed to that kernel."""
    def wrap(fn):
        @functools.wraps(fn)
        def run(*args):
            if args[0].shape[0] > MAX_SAMPLES:
                return getattr(importlib.import_module(f".{module}", __package__), fn.__name__)(*args)
            return fn(*args)
        return run
    return wrap


# -- geometry -------------------------------------------------------------------------------
def _load_sample(pose, rate, accel, euler):
    """geometry._load_sample for all samples: p (3, N), R (3, 3, N), tw and twa (6, N)."""
    n = pose.shape[0]
    p = pose[:, :3].T
    if euler:
        phi, theta = pose[:, 3], pose[:, 4]
        R = np.array(formulas.rotation_entries(phi, theta, pose[:, 5])).reshape(3, 3, n)
        w = formulas.body_rates(phi, theta, rate[:, 3], rate[:, 4], rate[:, 5], accel[:, 3], accel[:, 4], accel[:, 5])
        tw = np.concatenate([rate[:, :3].T, [R[i, 0] * w[0] + R[i, 1] * w[1] + R[i, 2] * w[2] for i in range(3)]])
        twa = np.concatenate([accel[:, :3].T, [R[i, 0] * w[3] + R[i, 1] * w[4] + R[i, 2] * w[5] for i in range(3)]])
    else:
        R = pose[:, 3:12].T.reshape(3, 3, n)
        tw, twa = rate.T, accel.T
    return p, R, tw, twa


def _legs(p, R, tw, twa, a, b, lengths, speeds, accels, J):
    """geometry._legs for all samples (N along axis 0, the six legs along axis 1): fills
    lengths, speeds, accels (N, 6) and J (N, 6, 6)."""
    geo = formulas.leg_geometry(p[0][:, None], p[1][:, None], p[2][:, None], R[..., None], a[:, 0], a[:, 1],
                                a[:, 2], b[:, 0], b[:, 1], b[:, 2])
    length, ux, uy, uz, rx, ry, rz = geo[:7]
    for c, v in enumerate((ux, uy, uz) + geo[7:]):
        J[:, :, c] = v
    motion = formulas.joint_motion(tw[..., None], twa[..., None], length, ux, uy, uz, rx, ry, rz)
    lengths[:] = length
    speeds[:] = motion[3]
    accels[:] = motion[7]


@_twin("geometry")
def lengths_batch(pose, a, b, lengths):
    """geometry.lengths_batch: leg lengths (N, 6) of poses (N, 6)."""
    n = pose.shape[0]
    R = np.array(formulas.rotation_entries(pose[:, 3], pose[:, 4], pose[:, 5])).reshape(3, 3, n, 1)
    lengths[:] = formulas.leg_geometry(pose[:, 0, None], pose[:, 1, None], pose[:, 2, None], R, a[:, 0], a[:, 1],
                                       a[:, 2], b[:, 0], b[:, 1], b[:, 2])[0]


@_twin("geometry")
def kinematics_batch(pose, rate, accel, euler, a, b, lengths, speeds, accels, J):
    """geometry.kinematics_batch: leg lengths, speeds, accelerations (N, 6) and J (N, 6, 6)."""
    with np.errstate(all="ignore"):
        _legs(*_load_sample(pose, rate, accel, euler), a, b, lengths, speeds, accels, J)


# -- dynamics -------------------------------------------------------------------------------
def _load_wrench(R, load_force, load_moment, load_point, load_in_platform, wp):
    """dynamics._load_wrench for all samples: fills wp[2] (minus the loads' resultant at O')."""
    total = [0.0] * 6
    for k in range(load_force.shape[0]):
        terms = formulas.load_resultant(R, *load_force[k].T, *load_moment[k].T, *load_point[k],
                                        load_in_platform[k])
        total = [acc + t for acc, t in zip(total, terms)]
    for c, v in enumerate(total):
        wp[2, :, c] = -v


def _first_max(col):
    """Row of the first largest entry of col (N, m), NaN never chosen (the kernels' ``>`` scan)."""
    return np.argmax(np.where(np.isnan(col), -np.inf, col), axis=1)


def _pivot(M, k, idx, det, ok):
    """Step k's partial pivoting of a batch M (N, 6, m), as linalg._pivot_row and _swap_rows:
    the first row >= k of largest |M[:, i, k]| is swapped into row k.  Returns det times the
    swap's sign and the pivot, and ok cleared where the pivot is zero or not finite."""
    col = np.abs(M[:, k:, k])
    p = k + _first_max(col)
    big = np.where(np.isnan(col[:, 0]), np.nan, col[idx, p - k])
    ok = ok & (big > 0.0) & np.isfinite(big)
    rk, rp = M[idx, k].copy(), M[idx, p].copy()
    M[idx, p] = rk
    M[idx, k] = rp
    return np.where(p != k, -det, det) * M[:, k, k], ok


def _gauss_jordan(M, ncols):
    """linalg.gauss_jordan (tiny = 0) of a batch M (N, 6, ncols), in place; det (N,), 0 if singular."""
    n = M.shape[0]
    idx = np.arange(n)
    det = np.ones(n)
    ok = np.ones(n, dtype=bool)
    for k in range(6):
        det, ok = _pivot(M, k, idx, det, ok)
        inv = 1.0 / M[:, k, k]
        M[:, k, :ncols] *= inv[:, None]
        rows = [i for i in range(6) if i != k]  # all other rows at once (each entry: one multiply-subtract)
        f = M[:, rows, k, None]
        M[:, rows, :ncols] = np.where(f != 0.0, M[:, rows, :ncols] - f * M[:, k, None, :ncols], M[:, rows, :ncols])
    return np.where(ok, det, 0.0)


def _col_sum_max(A, rows, cols, by_rows):
    """The largest over columns ``cols`` (by_rows: over rows) of the sum of |A| over ``rows``
    (by_rows: over columns), as the kernels' loops: the terms summed in order from 0, NaN
    sums never the largest."""
    total = 0.0
    for i in rows:
        total = total + np.abs(A[:, cols, i] if by_rows else A[:, i, cols])
    return np.fmax.reduce(total, axis=1, initial=0.0)


@_twin("dynamics")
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
        w = formulas.platform_wrenches(R, tw, twa, mass, com, inertia, gravity[0], gravity[1], gravity[2])
        for c in range(6):
            wrench_parts[0, :, c] = w[c]
            wrench_parts[1, :, c] = w[6 + c]
        _load_wrench(R, load_force, load_moment, load_point, load_in_platform, wrench_parts)
        # linalg._solve_wrenches: Gauss-Jordan of [J^T | I], then F = (J^T)^-1 w per part
        M = np.zeros((n, 6, 12))
        M[:, :, :6] = J.transpose(0, 2, 1)
        M[:, range(6), range(6, 12)] = 1.0
        norm = _col_sum_max(J, range(6), slice(0, 6), by_rows=True)  # 1-norm of J^T: max row sum of |J|
        ok = _gauss_jordan(M, 12) != 0.0
        inv_norm = _col_sum_max(M, range(6), slice(6, 12), by_rows=False)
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
        det, ok = _pivot(A, k, idx, det, ok)
        inv = 1.0 / A[:, k, k]
        f = A[:, k + 1:, k, None] * inv[:, None, None]  # the rows below at once
        A[:, k + 1:, k] = f[:, :, 0]
        A[:, k + 1:, k + 1:] = np.where(f != 0.0, A[:, k + 1:, k + 1:] - f * A[:, k, None, k + 1:], A[:, k + 1:, k + 1:])
    return np.where(ok, det, 0.0)


def _inverse_norm1(A):
    """linalg._inverse_norm1: 1-norm of A^-1 from the LU factors in A (N, 6, 6)."""
    n = A.shape[0]
    X = np.zeros((n, 6, 6))
    for i in range(6):  # L^-1
        X[:, i, i] = 1.0
        for k in range(i):
            X[:, i, :k + 1] = X[:, i, :k + 1] - A[:, i, k, None] * X[:, k, :k + 1]
    for i in range(5, -1, -1):  # U^-1 L^-1
        for k in range(i + 1, 6):
            u = A[:, i, k, None]
            X[:, i, :] = X[:, i, :] - u * X[:, k, :]
        X[:, i, :] *= (1.0 / A[:, i, i])[:, None]
    return _col_sum_max(X, range(6), slice(0, 6), by_rows=False)


@_twin("singular")
def det_batch(J, det):
    """singular.det_batch: det J (N,) of J (N, 6, 6)."""
    with np.errstate(all="ignore"):
        det[:] = _lu(J.copy())


@_twin("singular")
def det_cond_batch(J, det, cond):
    """singular.det_cond_batch: det J and the 1-norm condition number of J (inf if singular)."""
    with np.errstate(all="ignore"):
        norm = _col_sum_max(J, range(6), slice(0, 6), by_rows=False)
        A = J.copy()
        d = _lu(A)
        singular = d == 0.0
        det[:] = d
        cond[:] = np.where(singular, np.inf, norm * _inverse_norm1(A))


# -- plausibility ---------------------------------------------------------------------------
def _after(start, now):
    """The previous sample's values of now (N, P): start (P,) before sample 0."""
    return np.concatenate([start[None], now[:-1]])


@_twin("plausibility")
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
        li = [L[:, i] * J[:, i, c] for c in range(3)]
        lj = [L[:, j] * J[:, j, c] for c in range(3)]
        cx, cy, cz, side, inside, size = formulas.leg_pair(*li, *lj, d[pairs, 0], d[pairs, 1], d[pairs, 2], margin)
        pcx, pcy, pcz = (_after(cross0[pairs, c], v) for c, v in enumerate((cx, cy, cz)))
        same_normal = cx * pcx + cy * pcy + cz * pcz > 0.0
        trusted = np.ones_like(inside)
        trusted[0] = clear0[pairs]
        flip = inside & _after(inside0[pairs], inside) & trusted & same_normal & (side * _after(side0[pairs], side) < 0.0)
        state = (np.cumsum(flip, axis=0) % 2).astype(bool)
        touching = inside & (np.abs(side) <= 1e-12 * size)
        bad = state | touching
        crossed = (code == 0) & bad.any(axis=1)
        code[crossed] = 2
        which[crossed] = pairs[np.argmax(bad[crossed], axis=1)]
        out = (L < short) | (L > long)
        off = (code == 0) & out.any(axis=1)
        code[off] = 3
        which[off] = np.argmax(out[off], axis=1)
