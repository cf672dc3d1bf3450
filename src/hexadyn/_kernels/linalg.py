"""The one 6 x 6 elimination: inverse or solve, determinant and 1-norm condition number.

Every 6 x 6 linear system of the package (the inverse dynamics' ``J^T F = w``, the forward
kinematics' Newton step ``J dx = -f``, the forward dynamics' ``det J`` singularity event, the
condition-number screens) is reduced by :func:`gauss_jordan`; the functions below only load
the matrix into the scratch array and read the answer back.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT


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
def _invert_transpose(J, n, M):
    """Invert J[n]^T into M[:, 6:] (J (N, 6, 6); M (6, 12) scratch).

    Returns the 1-norm condition number of J[n]^T (exact, from the inverse itself), or inf if
    it is exactly singular.
    """
    norm = 0.0
    for i in range(6):
        srow = 0.0  # 1-norm of J^T = max row sum of |J|
        for j in range(6):
            M[i, j] = J[n, j, i]
            M[i, 6 + j] = 1.0 if i == j else 0.0
            srow += abs(J[n, i, j])
        if srow > norm:
            norm = srow
    if gauss_jordan(M, 12, 0.0) == 0.0:
        return np.inf
    return _inverse_cond1(norm, M)


@njit(**JIT)
def _solve_wrenches(J, n, M, rhs, force_parts):
    """Solve J[n]^T F = rhs[k] for the three wrench parts k of sample n.

    rhs (3, 6); force_parts (3, N, 6) is filled at [:, n].  Returns the 1-norm condition
    number of J[n]^T, or inf (forces NaN) if J[n] is exactly singular.
    """
    cond = _invert_transpose(J, n, M)
    if not math.isfinite(cond):
        for k in range(3):
            for i in range(6):
                force_parts[k, n, i] = np.nan
        return np.inf
    for k in range(3):
        for i in range(6):
            acc = 0.0
            for j in range(6):
                acc += M[i, 6 + j] * rhs[k, j]
            force_parts[k, n, i] = acc
    return cond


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
