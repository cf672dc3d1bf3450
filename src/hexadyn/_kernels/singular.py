"""Singularity screen of a batch of leg Jacobians: det J and the 1-norm condition number.

Read by the crossing guard (:mod:`hexadyn.kinematics.singular`): a sign change of det J
between two poses of a continuous motion means the motion crossed a singular pose.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ._jit import JIT
from .linalg import cond1, determinant


@njit(**JIT)
def det_cond_batch(J, det, cond):
    """det J[n] and the 1-norm condition number of J[n] (inf if exactly singular).

    J (N, 6, 6); det and cond (N,) are filled.  One elimination for det, one inversion for
    the condition number, per matrix.
    """
    A = np.empty((6, 12))
    for n in range(J.shape[0]):
        det[n] = determinant(J[n], A, 0.0)
        cond[n] = cond1(J[n], A)


@njit(**JIT)
def det_batch(J, det):
    """det J[n] for J (N, 6, 6); det (N,) is filled."""
    A = np.empty((6, 6))
    for n in range(J.shape[0]):
        det[n] = determinant(J[n], A, 0.0)
