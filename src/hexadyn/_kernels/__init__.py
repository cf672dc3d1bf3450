"""Compiled per-pose kernels (numba), batched over the first axis.

These are the only place where the physics is evaluated number by number; the public modules
(:mod:`hexadyn.kinematics`, :mod:`hexadyn.dynamics`, :mod:`hexadyn.design`) validate their
input, allocate the outputs and call in here.  Kernels hold no Python objects and validate
nothing: they trust their input (float64, C-contiguous, shapes as documented), and every
output array is passed in and filled in place.  Each module is compiled with ``cache=True``
(:data:`._jit.JIT`), so its machine code is cached on disk in its own ``__pycache__``.

Modules, bottom first:

* ``linalg``: the one 6 x 6 elimination (:func:`linalg.gauss_jordan`) and what is read from
  it: inverse, solve, determinant, 1-norm condition number;
* ``geometry``: rotation matrix and its roll-pitch-yaw angles, body rates, leg rows, leg
  lengths and kinematics of a batch;
* ``dynamics``: inverse dynamics of a batch (platform Newton-Euler, legs' inertia);
* ``forward``: the forward-kinematics Newton kernel;
* ``feasibility``: feasibility of poses and the scaled condition number (design).

May import: numpy, numba, and each other; nothing else of hexadyn (not even ``errors``).
"""

from .dynamics import _leg_dynamics, inverse_dynamics_batch
from .feasibility import _segment_distance, feasibility_batch, scaled_cond1_batch
from .forward import _fk_batch
from .geometry import (
    _load_sample,
    _legs,
    body_rates,
    body_rates_batch,
    kinematics_batch,
    leg_row,
    lengths_batch,
    matrix_rpy,
    rotation,
    rotation_batch,
    rpy_batch,
)
from .linalg import _invert_transpose, _solve_wrenches, cond1, determinant, gauss_jordan, solve

__all__ = [
    "body_rates",
    "body_rates_batch",
    "cond1",
    "determinant",
    "feasibility_batch",
    "gauss_jordan",
    "inverse_dynamics_batch",
    "kinematics_batch",
    "leg_row",
    "lengths_batch",
    "matrix_rpy",
    "rotation",
    "rotation_batch",
    "rpy_batch",
    "scaled_cond1_batch",
    "solve",
]
