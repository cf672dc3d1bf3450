"""The 6 x 6 eliminations: LU for one right-hand side, the determinant and the 1-norm condition
number; Gauss-Jordan for the inverse.

Every 6 x 6 linear system of the package is reduced here, by one of two eliminations with the
same partial pivoting:

* :func:`lu` (``P A = L U``, in place) for the forward kinematics' Newton step ``J dx = -f``
  (:func:`solve`, :func:`lu_solve`), the forward dynamics' ``det J`` singularity event and the
  crossing guard (:func:`determinant`), and the 1-norm condition numbers (:func:`cond1`,
  :func:`det_cond1`, from the inverse's columns by substitution);
* :func:`gauss_jordan` for the inverse itself (the inverse dynamics' ``J^T F = w`` for three
  right-hand sides, with its condition number).

The functions below only load the matrix into the scratch array and read the answer back.
Every loop has a fixed trip count (6), which lets the compiler unroll it.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from ._jit import JIT


@njit(inline="always", **JIT)
def _pivot_row(M, k):
    """Partial pivoting at step k: ``(p, |M[p, k]|)``, p the first row >= k of largest |M[i, k]|."""
    p = k
    big = abs(M[k, k])
    for i in range(k + 1, 6):
        if abs(M[i, k]) > big:
            big = abs(M[i, k])
            p = i
    return p, big


@njit(inline="always", **JIT)
def _swap_rows(M, k, p, ncols):
    """Swap rows k and p of M[:, :ncols]."""
    for j in range(ncols):
        tmp = M[k, j]
        M[k, j] = M[p, j]
        M[p, j] = tmp


@njit(**JIT)
def gauss_jordan(M, ncols, tiny):
    """Gauss-Jordan elimination with partial pivoting of M (6, ncols), in place.

    Divides each pivot row by its pivot and clears the pivot column from all other rows, so
    the left 6 x 6 block ends as the identity and columns 6 .. ncols - 1 hold
    ``A^-1 @ M[:, 6:]`` (with the identity there, the inverse).

    Parameters
    ----------
    M : ndarray, shape (6, ncols), float64
        ``[A | B]``, overwritten.
    ncols : int
        Number of columns of M used (12: the inverse).
    tiny : float
        Absolute pivot threshold: a pivot whose magnitude is <= ``tiny`` (or not finite) counts
        as zero.  ``0.0`` stops only at exactly singular matrices.

    Returns
    -------
    float
        ``det A`` (the product of the pivots, sign from the row swaps), or exactly 0.0 if a
        pivot was <= ``tiny``; M is then left part-reduced.  For the package's leg Jacobians
        (entries ~1 and ~hexapod size) six pivots above ``tiny`` do not underflow.
    """
    det = 1.0
    for k in range(6):
        p, big = _pivot_row(M, k)
        if big <= tiny or not math.isfinite(big):
            return 0.0
        if p != k:
            det = -det
            _swap_rows(M, k, p, ncols)
        det *= M[k, k]
        inv = 1.0 / M[k, k]
        for j in range(ncols):
            M[k, j] *= inv
        for i in range(6):
            if i != k:
                f = M[i, k]
                if f != 0.0:
                    for j in range(ncols):
                        M[i, j] -= f * M[k, j]
    return det


@njit(inline="always", **JIT)
def lu(A, y, carry, tiny):
    """LU factorisation with partial pivoting of A[:, :6] (A (6, >= 6)), in place: ``P A = L U``.

    Afterwards the upper triangle of A[:, :6] holds U (the pivots on the diagonal), the strict
    lower triangle the multipliers of the unit lower triangular L.  With ``carry`` the row
    operations are applied to y (6,) too (``y <- L^-1 P y``, the forward substitution of a
    solve, done in the same pass); else y is not touched (any (6,) array).

    Parameters
    ----------
    A : ndarray, shape (6, >= 6), float64
        Overwritten; only the first six columns are read or written.
    y : ndarray, shape (6,), float64
        Right-hand side, overwritten if ``carry``.
    carry : bool
        Apply the elimination to y (pass a constant: the branch then compiles away).
    tiny : float
        Absolute pivot threshold: a pivot whose magnitude is <= ``tiny`` (or not finite) counts
        as zero.  ``0.0`` stops only at exactly singular matrices.

    Returns
    -------
    det : float
        ``det A`` (the product of the pivots, sign from the row swaps), or exactly 0.0 if a
        pivot was <= ``tiny``; A (and y) are then left part-reduced.
    perm : int
        The row swaps: bits ``3k .. 3k + 2`` hold the row swapped with row k at step k
        (read by :func:`lu_solve`).

    Inlined into its callers (``inline="always"``): a call between compiled functions costs
    about as much as the elimination itself.
    """
    det = 1.0
    perm = 0
    for k in range(6):
        p, big = _pivot_row(A, k)
        if big <= tiny or not math.isfinite(big):
            return 0.0, perm
        perm |= p << (3 * k)
        if p != k:
            det = -det
            _swap_rows(A, k, p, 6)
            if carry:
                tmp = y[k]
                y[k] = y[p]
                y[p] = tmp
        det *= A[k, k]
        inv = 1.0 / A[k, k]
        for i in range(k + 1, 6):
            f = A[i, k] * inv
            A[i, k] = f
            if f != 0.0:
                for j in range(k + 1, 6):
                    A[i, j] -= f * A[k, j]
                if carry:
                    y[i] -= f * y[k]
    return det, perm


@njit(inline="always", **JIT)
def _back_substitute(A, x):
    """Solve U x = y in place (x (6,) holds y; U the upper triangle of A from :func:`lu`)."""
    for i in range(5, -1, -1):
        acc = x[i]
        for j in range(i + 1, 6):
            acc -= A[i, j] * x[j]
        x[i] = acc / A[i, i]


@njit(inline="always", **JIT)
def lu_solve(A, perm, rhs, x):
    """Solve ``A x = rhs`` from the factors of :func:`lu` (A (6, >= 6), perm); x, rhs (6,) may
    be the same array.  The same operations as a solve by :func:`lu` with ``carry``: only
    valid if :func:`lu` returned a nonzero determinant."""
    for i in range(6):
        x[i] = rhs[i]
    for k in range(6):
        p = (perm >> (3 * k)) & 7
        if p != k:
            tmp = x[k]
            x[k] = x[p]
            x[p] = tmp
    for k in range(6):  # all swaps first: L holds the multipliers in the final row order
        for i in range(k + 1, 6):
            f = A[i, k]
            if f != 0.0:
                x[i] -= f * x[k]
    _back_substitute(A, x)


@njit(inline="always", **JIT)
def _inverse_norm1(M):
    """1-norm of A^-1 from the factors of :func:`lu` in M[:, :6] (M (6, 12)).

    ``A^-1 = U^-1 L^-1 P``, and P only permutes the columns, which leaves the largest column
    sum alone: the norm is that of ``U^-1 L^-1``, formed in M[:, 6:] (L^-1 lower triangular,
    then the back substitution row by row).
    """
    for i in range(6):  # L^-1: row i = e_i - sum_k<i L_ik (row k), nonzero up to column i
        for j in range(6):
            M[i, 6 + j] = 1.0 if i == j else 0.0
        for k in range(i):
            f = M[i, k]
            for j in range(k + 1):
                M[i, 6 + j] -= f * M[k, 6 + j]
    for i in range(5, -1, -1):  # U^-1 L^-1
        for k in range(i + 1, 6):
            u = M[i, k]
            for j in range(6):
                M[i, 6 + j] -= u * M[k, 6 + j]
        inv = 1.0 / M[i, i]
        for j in range(6):
            M[i, 6 + j] *= inv
    inv_norm = 0.0
    for j in range(6):
        col = 0.0
        for i in range(6):
            col += abs(M[i, 6 + j])
        if col > inv_norm:
            inv_norm = col
    return inv_norm


@njit(inline="always", **JIT)
def det_cond1(J, M, rtol):
    """det J and the 1-norm condition number of J (6, 6) from one LU; M (6, 12) scratch.

    Returns ``(det, cond)``: det as :func:`determinant` with the same ``rtol`` (0.0 if a pivot
    is below ``rtol`` times the largest entry of J), cond as :func:`cond1` (exact, from the
    inverse; inf if J is exactly singular).
    """
    norm = 0.0
    big = 0.0
    for j in range(6):
        col = 0.0
        for i in range(6):
            v = abs(J[i, j])
            col += v
            M[i, j] = J[i, j]
            if v > big:
                big = v
        if col > norm:
            norm = col
    det, perm = lu(M, M[0], False, 0.0)
    if det == 0.0:
        return 0.0, np.inf
    tiny = rtol * big
    for k in range(6):
        if abs(M[k, k]) <= tiny:
            det = 0.0
    return det, norm * _inverse_norm1(M)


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
    """1-norm condition number of a 6 x 6 matrix J (exact, from the inverse); M (6, 12) scratch.

    inf if J is exactly singular.
    """
    return det_cond1(J, M, 0.0)[1]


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


@njit(inline="always", **JIT)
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
    """Solve J x = rhs (J (6, 6), rhs and x (6,)); A (6, >= 6) scratch (holds the LU factors).

    A pivot below ``rtol`` times the largest entry of J counts as zero.  Returns ``det J``, or
    0.0 (x untouched) if J is singular in that sense.
    """
    x0, x1, x2, x3, x4, x5 = x[0], x[1], x[2], x[3], x[4], x[5]
    tiny = _load(J, A, rtol)
    for i in range(6):
        x[i] = rhs[i]
    det = lu(A, x, True, tiny)[0]
    if det != 0.0:
        _back_substitute(A, x)
    else:
        x[0], x[1], x[2], x[3], x[4], x[5] = x0, x1, x2, x3, x4, x5
    return det


@njit(**JIT)
def determinant(J, A, rtol):
    """det J (J (6, 6); A (6, >= 6) scratch); 0.0 if a pivot is below rtol * max |J_ij|."""
    return lu(A, A[0], False, _load(J, A, rtol))[0]
