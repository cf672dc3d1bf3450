"""Forward-kinematics kernel: damped Newton-Raphson on the rotation group, one sample at a
time (see :mod:`hexadyn.kinematics.forward` for the method, the branch rules and the status
codes, which are those of ``FKStatus``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT
from .geometry import leg_row, rotation
from .linalg import _load, det_cond1, lu, lu_solve, solve

#: Pivots below this fraction of the largest Jacobian entry make the Newton step singular.
PIVOT_RTOL = 1e-13


@njit(**JIT)
def _residual(p, R, a, b, target, f, J):
    """Fill f (6,) = lengths - target and the twist Jacobian J[0] (J (1, 6, 6)); return sum f^2.

    J is three-dimensional because :func:`leg_row` writes into a batch: reshaping a (6, 6)
    array here would cost a library call per evaluation (4x the evaluation itself).
    """
    s = 0.0
    for i in range(6):
        L = leg_row(p, R, a, b, i, J, 0)[0]
        f[i] = L - target[i]
        s += f[i] * f[i]
    return s


@njit(inline="always", **JIT)
def _rotate(dx, dy, dz, alpha, R, out):
    """out = exp(alpha [d]x) @ R (Rodrigues)."""
    wx, wy, wz = alpha * dx, alpha * dy, alpha * dz
    th = math.sqrt(wx * wx + wy * wy + wz * wz)
    if th < 1e-8:
        s = 1.0 - th * th / 6.0
        c = 0.5 - th * th / 24.0
    else:
        s = math.sin(th) / th
        c = (1.0 - math.cos(th)) / (th * th)
    E00 = 1.0 - c * (wy * wy + wz * wz)
    E11 = 1.0 - c * (wx * wx + wz * wz)
    E22 = 1.0 - c * (wx * wx + wy * wy)
    E01 = -s * wz + c * wx * wy
    E10 = s * wz + c * wx * wy
    E02 = s * wy + c * wx * wz
    E20 = -s * wy + c * wx * wz
    E12 = -s * wx + c * wy * wz
    E21 = s * wx + c * wy * wz
    for j in range(3):
        r0, r1, r2 = R[0, j], R[1, j], R[2, j]
        out[0, j] = E00 * r0 + E01 * r1 + E02 * r2
        out[1, j] = E10 * r0 + E11 * r1 + E12 * r2
        out[2, j] = E20 * r0 + E21 * r1 + E22 * r2


@njit(**JIT)
def _orthonormalise(R):
    """Gram-Schmidt on the columns of R, in place (removes round-off drift)."""
    n0 = math.sqrt(R[0, 0] ** 2 + R[1, 0] ** 2 + R[2, 0] ** 2)
    for i in range(3):
        R[i, 0] /= n0
    d = R[0, 0] * R[0, 1] + R[1, 0] * R[1, 1] + R[2, 0] * R[2, 1]
    for i in range(3):
        R[i, 1] -= d * R[i, 0]
    n1 = math.sqrt(R[0, 1] ** 2 + R[1, 1] ** 2 + R[2, 1] ** 2)
    for i in range(3):
        R[i, 1] /= n1
    R[0, 2] = R[1, 0] * R[2, 1] - R[2, 0] * R[1, 1]
    R[1, 2] = R[2, 0] * R[0, 1] - R[0, 0] * R[2, 1]
    R[2, 2] = R[0, 0] * R[1, 1] - R[1, 0] * R[0, 1]


@njit(inline="always", **JIT)
def _max_abs(f):
    """max_i |f_i| of f (6,)."""
    fmax = 0.0
    for i in range(6):
        if abs(f[i]) > fmax:
            fmax = abs(f[i])
    return fmax


@njit(inline="always", **JIT)
def _step_scale(dx, max_dp, max_dr):
    """The step length alpha <= 1 that limits the Newton step dx (6,) to max_dp in position
    and max_dr in rotation."""
    dp = math.sqrt(dx[0] ** 2 + dx[1] ** 2 + dx[2] ** 2)
    dr = math.sqrt(dx[3] ** 2 + dx[4] ** 2 + dx[5] ** 2)
    alpha = 1.0
    if dp > max_dp:
        alpha = max_dp / dp
    if dr * alpha > max_dr:
        alpha = max_dr / dr
    return alpha


@njit(inline="always", **JIT)
def _final_status(code, fmax, near, c1, det, sign0, J, f):
    """The status of a finished Newton run (code from the loop in :func:`_fk_batch`, fmax =
    max |f|, c1 the 1-norm condition number and det the determinant (0.0 below the pivot
    threshold) at the last iterate)."""
    if code == 1 and fmax > near:
        # out of iterations far from a solution: at a stationary point of |f| (J^T f ~ 0,
        # which needs a singular J) there is no pose with these lengths nearby
        gn = 0.0
        jn = 0.0
        fn = 0.0
        for j in range(6):
            g = 0.0
            for i in range(6):
                g += J[i, j] * f[i]
                jn += J[i, j] * J[i, j]
            gn += g * g
            fn += f[j] * f[j]
        if math.sqrt(gn) <= 1e-6 * math.sqrt(jn * fn):
            return 3
    if code == 0:
        if not (c1 < 1e300):
            return 2
        if sign0 != 0:
            if det != 0.0 and (1 if det > 0.0 else -1) != sign0:
                return 4
    return code


@njit(inline="always", **JIT)
def _start(n, guess, sequential, have_prev, prevp, prevR, p, R):
    """The starting iterate (p, R) of sample n: the previous solution (sequential), else the
    guess (one for all samples, or one per sample)."""
    if sequential and have_prev:
        for i in range(3):
            p[i] = prevp[i]
            for j in range(3):
                R[i, j] = prevR[i, j]
        _orthonormalise(R)
    else:
        gi = n if guess.shape[0] > 1 else 0
        for i in range(3):
            p[i] = guess[gi, i]
        rotation(guess[gi, 3], guess[gi, 4], guess[gi, 5], R)


@njit(**JIT)
def _shared_start(guess, a, b, p, R, L, J, A):
    """The start shared by every sample that starts from the one guess (1, 6): its pose
    (p, R), leg lengths L (6,) and Jacobian J[0] (J (1, 6, 6)), and the LU factors of J[0] in
    A.  Returns ``(det J, perm)`` as :func:`lu` (det 0.0 if J is singular at the pivot
    threshold)."""
    rotation(guess[0, 3], guess[0, 4], guess[0, 5], R)
    for i in range(3):
        p[i] = guess[0, i]
    zero = np.zeros(6)
    _residual(p, R, a, b, zero, L, J)
    return lu(A, L, False, _load(J[0], A, PIVOT_RTOL))


@njit(inline="always", **JIT)
def _mark_outside(n, status, iters, resid, cond1_out, pos, Rout):
    """Sample n's outputs when its lengths are outside the leg limits (status 5, no pose)."""
    status[n] = 5
    iters[n] = 0
    resid[n] = np.nan
    cond1_out[n] = np.nan
    for i in range(3):
        pos[n, i] = np.nan
        for j in range(3):
            Rout[n, i, j] = np.nan


@njit(**JIT)
def _fk_batch(target, guess, sequential, outside, a, b, tol, max_iter, max_dp, max_dr, near,
              pos, Rout, status, iters, resid, cond1_out):
    """Damped Newton per sample; see :func:`hexadyn.forward_kinematics`.  Status codes = FKStatus.

    target (N, 6) lengths; guess (1 or N, 6) poses; outside (N,) bool: skip (status 5).
    Fills pos (N, 3), Rout (N, 3, 3), status (N,) int8, iters (N,), resid (N,) = max |f|,
    cond1_out (N,) the 1-norm condition number of J at the last iterate.  The Newton loop
    stays in this function: its scratch arrays are then local, which the compiler exploits.

    Work saved without changing a single operation of the iteration: with one guess for all
    samples, its rotation, leg lengths, Jacobian and the Jacobian's LU factors are computed
    once (a sample only subtracts its target lengths and back-substitutes); the first Newton
    step is the solve that gives the sign of det J at the start (not solved twice); trial and
    current iterate swap buffers instead of being copied; det J and the condition number at
    the end come from one LU.
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    pt = np.empty(3)
    Rt = np.empty((3, 3))
    f = np.empty(6)
    ft = np.empty(6)
    J = np.empty((1, 6, 6))  # see _residual
    Jt = np.empty((1, 6, 6))
    rhs = np.empty(6)
    dx = np.empty(6)
    A = np.empty((6, 7))
    M = np.empty((6, 12))
    have_prev = False
    prevp = np.empty(3)
    prevR = np.empty((3, 3))
    tol2 = tol * tol
    shared = guess.shape[0] == 1
    pg = np.empty(3)
    Rg = np.empty((3, 3))
    Lg = np.empty(6)
    Jg = np.empty((1, 6, 6))
    Ag = np.empty((6, 6))
    det_g, perm_g = _shared_start(guess, a, b, pg, Rg, Lg, Jg, Ag) if shared else (0.0, 0)
    for n in range(target.shape[0]):
        if outside[n]:
            _mark_outside(n, status, iters, resid, cond1_out, pos, Rout)
            continue
        tgt = target[n]
        if shared and not (sequential and have_prev):
            s = 0.0
            for i in range(6):
                f[i] = Lg[i] - tgt[i]
                s += f[i] * f[i]
                rhs[i] = -f[i]
                for j in range(6):
                    J[0, i, j] = Jg[0, i, j]
            for i in range(3):
                p[i] = pg[i]
                for j in range(3):
                    R[i, j] = Rg[i, j]
            det0 = det_g
            if det0 != 0.0:
                lu_solve(Ag, perm_g, rhs, dx)
        else:
            _start(n, guess, sequential, have_prev, prevp, prevR, p, R)
            s = _residual(p, R, a, b, tgt, f, J)
            for i in range(6):
                rhs[i] = -f[i]
            det0 = solve(J[0], rhs, dx, A, PIVOT_RTOL)
        sign0 = 0 if det0 == 0.0 else (1 if det0 > 0.0 else -1)
        code = 1
        k = 0
        stall = 0
        while True:  # the Newton iteration of sample n
            fmax = _max_abs(f)
            if fmax <= tol:
                code = 0
                break
            if k >= max_iter:
                code = 1
                break
            if k == 0:
                det = det0  # dx is the starting solve's
            else:
                for i in range(6):
                    rhs[i] = -f[i]
                det = solve(J[0], rhs, dx, A, PIVOT_RTOL)
            if det == 0.0:
                code = 2 if fmax <= near else 3
                break
            alpha = _step_scale(dx, max_dp, max_dr)
            accepted = False
            for ls in range(30):  # Armijo backtracking
                for i in range(3):
                    pt[i] = p[i] + alpha * dx[i]
                _rotate(dx[3], dx[4], dx[5], alpha, R, Rt)
                st = _residual(pt, Rt, a, b, tgt, ft, Jt)
                if st <= (1.0 - 1e-4 * alpha) * s or st <= tol2:
                    accepted = True
                    break
                alpha *= 0.5
            k += 1
            if not accepted:
                code = 2 if fmax <= near else 3
                break
            # stagnation far from a solution: the residual barely moves any more
            if st > (1.0 - 1e-6) * s and fmax > near:
                stall += 1
                if stall >= 5:
                    code = 3
                    f, ft = ft, f
                    J, Jt = Jt, J
                    break
            else:
                stall = 0
            s = st
            # the trial iterate becomes the current one (swap the buffers)
            p, pt = pt, p
            R, Rt = Rt, R
            f, ft = ft, f
            J, Jt = Jt, J
        fmax = _max_abs(f)
        det, c1 = det_cond1(J[0], M, PIVOT_RTOL)
        code = _final_status(code, fmax, near, c1, det, sign0, J[0], f)
        status[n] = code
        iters[n] = k
        resid[n] = fmax
        cond1_out[n] = c1
        for i in range(3):
            pos[n, i] = p[i]
            for j in range(3):
                Rout[n, i, j] = R[i, j]
        if code == 0 or code == 4:
            have_prev = True
            for i in range(3):
                prevp[i] = p[i]
                for j in range(3):
                    prevR[i, j] = R[i, j]
