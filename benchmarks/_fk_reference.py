"""The forward-kinematics kernel as it was before issue 13 (commit 9673be8), frozen here as the
benchmark's baseline: the Newton loop of ``_kernels.forward._fk_batch`` on the general
``gauss_jordan`` (runtime column count and sweep).  Not used by the package; do not edit.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from hexadyn._kernels._jit import JIT
from hexadyn._kernels.geometry import leg_row, rotation


# ---- linalg.py at 9673be8 ----

@njit(**JIT)
def gauss_jordan(M, ncols, tiny, full=True):
    """Gaussian elimination with partial pivoting of M (6, ncols), in place.

    The pivoting (and so the determinant and the singularity test) is shared by two sweeps:
    ``full`` (Gauss-Jordan) divides each pivot row by its pivot and clears the pivot column
    from all other rows, so the left 6 x 6 block ends as the identity and columns
    6 .. ncols - 1 hold ``A^-1 @ M[:, 6:]`` (with the identity there, the inverse);
    ``full=False`` clears it only below the diagonal, leaving the upper triangle (pivots on
    the diagonal), half the work for one right-hand side, which :func:`solve` back-substitutes.

    Parameters
    ----------
    M : ndarray, shape (6, ncols), float64
        ``[A | B]``, overwritten.
    ncols : int
        Number of columns of M used (6: determinant only; 7: one right-hand side; 12: inverse).
    tiny : float
        Absolute pivot threshold: a pivot whose magnitude is <= ``tiny`` (or not finite) counts
        as zero.  ``0.0`` stops only at exactly singular matrices.
    full : bool
        Clear the pivot columns above the diagonal too (Gauss-Jordan).

    Returns
    -------
    float
        ``det A`` (the product of the pivots, sign from the row swaps), or exactly 0.0 if a
        pivot was <= ``tiny``; M is then left part-reduced.  For the package's leg Jacobians
        (entries ~1 and ~hexapod size) six pivots above ``tiny`` do not underflow.

    Every loop has a fixed trip count, which lets the compiler unroll it; for several
    right-hand sides this is faster than LU with separate substitutions.
    """
    det = 1.0
    for k in range(6):
        p = k
        big = abs(M[k, k])
        for i in range(k + 1, 6):
            if abs(M[i, k]) > big:
                big = abs(M[i, k])
                p = i
        if big <= tiny or not math.isfinite(big):
            return 0.0
        if p != k:
            det = -det
            for j in range(ncols):
                tmp = M[k, j]
                M[k, j] = M[p, j]
                M[p, j] = tmp
        det *= M[k, k]
        inv = 1.0 / M[k, k]
        if full:
            for j in range(ncols):
                M[k, j] *= inv
            for i in range(6):
                if i != k:
                    f = M[i, k]
                    if f != 0.0:
                        for j in range(ncols):
                            M[i, j] -= f * M[k, j]
        else:
            for i in range(k + 1, 6):
                f = M[i, k] * inv
                if f != 0.0:
                    for j in range(k, ncols):
                        M[i, j] -= f * M[k, j]
    return det


@njit(**JIT)
def _inverse_cond1(norm, M):
    """1-norm condition number from a matrix's 1-norm and its inverse in M[:, 6:]."""
    inv_norm = 0.0
    for j in range(6):
        col = 0.0
        for i in range(6):
            col += abs(M[i, 6 + j])
        if col > inv_norm:
            inv_norm = col
    return norm * inv_norm


@njit(**JIT)
def cond1(J, M):
    """1-norm condition number of a 6 x 6 matrix J (exact, by inversion); M (6, 12) scratch.

    inf if J is exactly singular.
    """
    norm = 0.0
    for j in range(6):
        col = 0.0
        for i in range(6):
            col += abs(J[i, j])
            M[i, j] = J[i, j]
            M[i, 6 + j] = 1.0 if i == j else 0.0
        if col > norm:
            norm = col
    if gauss_jordan(M, 12, 0.0) == 0.0:
        return np.inf
    return _inverse_cond1(norm, M)


@njit(**JIT)
def _load(J, A, rtol):
    """Copy J (6, 6) into A[:, :6]; return the absolute pivot threshold rtol * max |J_ij|."""
    big = 0.0
    for i in range(6):
        for j in range(6):
            A[i, j] = J[i, j]
            if abs(J[i, j]) > big:
                big = abs(J[i, j])
    return rtol * big


@njit(**JIT)
def solve(J, rhs, x, A, rtol):
    """Solve J x = rhs (J (6, 6), rhs and x (6,)); A (6, 7) scratch.

    A pivot below ``rtol`` times the largest entry of J counts as zero.  Returns ``det J``, or
    0.0 (x untouched) if J is singular in that sense.
    """
    tiny = _load(J, A, rtol)
    for i in range(6):
        A[i, 6] = rhs[i]
    det = gauss_jordan(A, 7, tiny, False)
    if det != 0.0:
        for i in range(5, -1, -1):
            acc = A[i, 6]
            for j in range(i + 1, 6):
                acc -= A[i, j] * x[j]
            x[i] = acc / A[i, i]
    return det


@njit(**JIT)
def determinant(J, A, rtol):
    """det J (J (6, 6); A (6, >= 6) scratch); 0.0 if a pivot is below rtol * max |J_ij|."""
    return gauss_jordan(A, 6, _load(J, A, rtol), False)


# ---- forward.py at 9673be8 ----

#: Pivots below this fraction of the largest Jacobian entry make the Newton step singular.
PIVOT_RTOL = 1e-13


@njit(**JIT)
def _residual(p, R, a, b, target, f, J):
    """Fill f (6,) = lengths - target and the twist Jacobian J (6, 6); return sum f^2."""
    s = 0.0
    J3 = J.reshape((1, 6, 6))
    for i in range(6):
        L = leg_row(p, R, a, b, i, J3, 0)[0]
        f[i] = L - target[i]
        s += f[i] * f[i]
    return s


@njit(**JIT)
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
def _accept(p, R, f, J, pt, Rt, ft, Jt):
    """Make the trial iterate (pt, Rt, ft, Jt) the current one (p, R, f, J)."""
    for i in range(3):
        p[i] = pt[i]
        for j in range(3):
            R[i, j] = Rt[i, j]
    for i in range(6):
        f[i] = ft[i]
        for j in range(6):
            J[i, j] = Jt[i, j]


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


@njit(**JIT)
def _final_status(code, fmax, near, c1, sign0, J, f, A):
    """The status of a finished Newton run (code from :func:`_newton`, fmax = max |f|, c1 the
    1-norm condition number at the last iterate)."""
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
            det = determinant(J, A, PIVOT_RTOL)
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
def _fk_batch(target, guess, sequential, outside, a, b, tol, max_iter, max_dp, max_dr, near,
              pos, Rout, status, iters, resid, cond1_out):
    """Damped Newton per sample; see :func:`hexadyn.forward_kinematics`.  Status codes = FKStatus.

    target (N, 6) lengths; guess (1 or N, 6) poses; outside (N,) bool: skip (status 5).
    Fills pos (N, 3), Rout (N, 3, 3), status (N,) int8, iters (N,), resid (N,) = max |f|,
    cond1_out (N,) the 1-norm condition number of J at the last iterate.  The Newton loop
    stays in this function: its scratch arrays are then local, which the compiler exploits.
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    pt = np.empty(3)
    Rt = np.empty((3, 3))
    f = np.empty(6)
    ft = np.empty(6)
    J = np.empty((6, 6))
    Jt = np.empty((6, 6))
    rhs = np.empty(6)
    dx = np.empty(6)
    A = np.empty((6, 7))
    M = np.empty((6, 12))
    have_prev = False
    prevp = np.empty(3)
    prevR = np.empty((3, 3))
    tol2 = tol * tol
    for n in range(target.shape[0]):
        if outside[n]:
            status[n] = 5
            iters[n] = 0
            resid[n] = np.nan
            cond1_out[n] = np.nan
            for i in range(3):
                pos[n, i] = np.nan
                for j in range(3):
                    Rout[n, i, j] = np.nan
            continue
        _start(n, guess, sequential, have_prev, prevp, prevR, p, R)
        tgt = target[n]
        s = _residual(p, R, a, b, tgt, f, J)
        for i in range(6):
            rhs[i] = -f[i]
        det0 = solve(J, rhs, dx, A, PIVOT_RTOL)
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
            for i in range(6):
                rhs[i] = -f[i]
            if solve(J, rhs, dx, A, PIVOT_RTOL) == 0.0:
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
                    for i in range(6):
                        f[i] = ft[i]
                        for j in range(6):
                            J[i, j] = Jt[i, j]
                    break
            else:
                stall = 0
            s = st
            _accept(p, R, f, J, pt, Rt, ft, Jt)
        fmax = _max_abs(f)
        c1 = cond1(J, M)
        code = _final_status(code, fmax, near, c1, sign0, J, f, A)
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
