"""The one 6 x 6 elimination (``_kernels.linalg``): inverse, solve, determinant, condition."""

from __future__ import annotations

import numpy as np
import pytest

from hexadyn import _kernels


def random_matrices(n, seed=0):
    rng = np.random.default_rng(seed)
    return rng.normal(size=(n, 6, 6))


def test_inverse_and_determinant_match_numpy():
    for A in random_matrices(50):
        M = np.hstack([A, np.eye(6)])
        det = _kernels.gauss_jordan(M, 12, 0.0)
        assert det == pytest.approx(np.linalg.det(A), rel=1e-12)
        np.testing.assert_allclose(M[:, :6], np.eye(6), atol=1e-12)
        np.testing.assert_allclose(M[:, 6:], np.linalg.inv(A), rtol=1e-10, atol=1e-12)


def test_solve_determinant_and_cond1_match_numpy():
    rng = np.random.default_rng(1)
    for A in random_matrices(50, seed=2):
        rhs = rng.normal(size=6)
        x = np.full(6, np.nan)
        det = _kernels.solve(A, rhs, x, np.empty((6, 7)), 1e-13)
        assert det == pytest.approx(np.linalg.det(A), rel=1e-12)
        np.testing.assert_allclose(A @ x, rhs, atol=1e-10)
        assert _kernels.determinant(A, np.empty((6, 6)), 0.0) == pytest.approx(np.linalg.det(A), rel=1e-12)
        assert _kernels.cond1(A, np.empty((6, 12))) == pytest.approx(np.linalg.cond(A, 1), rel=1e-10)


def test_a_row_swap_flips_the_sign():
    A = random_matrices(1, seed=3)[0]
    d = _kernels.determinant(A, np.empty((6, 6)), 0.0)
    assert _kernels.determinant(A[[1, 0, 2, 3, 4, 5]].copy(), np.empty((6, 6)), 0.0) == pytest.approx(-d, rel=1e-13)


def test_singular_matrices_give_zero_and_inf():
    A = random_matrices(1, seed=4)[0]
    A[5] = A[0] + A[1]  # rank 5
    x = np.full(6, 7.0)
    # exact elimination may leave a round-off pivot; the relative threshold catches it
    assert _kernels.solve(A, np.ones(6), x, np.empty((6, 7)), 1e-13) == 0.0
    np.testing.assert_array_equal(x, 7.0)  # untouched
    Z = np.zeros((6, 6))
    assert _kernels.determinant(Z, np.empty((6, 6)), 0.0) == 0.0
    assert _kernels.cond1(Z, np.empty((6, 12))) == np.inf
    N = np.eye(6)
    N[2, 2] = np.nan
    assert _kernels.determinant(N, np.empty((6, 6)), 0.0) == 0.0


def test_lu_solve_and_det_cond1_agree_with_solve_determinant_and_numpy():
    # lu_solve (from stored factors) does the same operations as solve (right-hand side carried
    # along the LU): bit-identical; det_cond1 is determinant and cond1 from one LU
    from hexadyn._kernels.linalg import _load, det_cond1, lu, lu_solve

    rng = np.random.default_rng(5)
    for A in random_matrices(50, seed=6):
        rhs = rng.normal(size=6)
        x = np.empty(6)
        det = _kernels.solve(A, rhs, x, np.empty((6, 7)), 1e-13)
        F = np.empty((6, 6))
        det_f, perm = lu(F, F[0], False, _load(A, F, 1e-13))
        y = np.empty(6)
        lu_solve(F, perm, rhs, y)
        assert det_f == det
        np.testing.assert_array_equal(y, x)
        d, c = det_cond1(A, np.empty((6, 12)), 1e-13)
        assert d == _kernels.determinant(A, np.empty((6, 6)), 1e-13)
        assert c == _kernels.cond1(A, np.empty((6, 12)))
        assert c == pytest.approx(np.linalg.cond(A, 1), rel=1e-10)


def test_det_cond1_threshold_is_the_determinants():
    # a pivot below rtol * max|J| zeroes det (as determinant does), the condition number stays
    # exact (the matrix is only nearly singular)
    from hexadyn._kernels.linalg import det_cond1

    A = random_matrices(1, seed=8)[0]
    A[5] = A[0] + A[1] + 1e-9 * np.random.default_rng(9).normal(size=6)  # cond ~1e9
    d, c = det_cond1(A, np.empty((6, 12)), 1e-8)
    assert d == 0.0 == _kernels.determinant(A, np.empty((6, 6)), 1e-8)
    assert np.isfinite(c) and c == pytest.approx(np.linalg.cond(A, 1), rel=1e-5)
    d, c = det_cond1(A, np.empty((6, 12)), 0.0)
    assert d == pytest.approx(np.linalg.det(A), rel=1e-5) and d != 0.0
