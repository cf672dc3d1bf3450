"""Compiled per-pose kernels (numba), batched over the first axis.

These are the only place where the physics is evaluated number by number; the public modules
(:mod:`hexadyn.kinematics`, :mod:`hexadyn.dynamics`, :mod:`hexadyn.design`) validate their
input, allocate the outputs and call in here.  Kernels hold no Python objects and validate
nothing: they trust their input (float64, C-contiguous, shapes as documented), and every
output array is passed in and filled in place.  Each module is compiled with ``cache=True``
(:data:`._jit.JIT`), so its machine code is cached on disk in its own ``__pycache__``.

Modules, bottom first:

* ``linalg``: the 6 x 6 eliminations, an LU with one right-hand side (:func:`linalg.lu`:
  solve, determinant, 1-norm condition number) and Gauss-Jordan for the inverse
  (:func:`linalg.gauss_jordan`);
* ``geometry``: rotation matrix and its roll-pitch-yaw angles, body rates, leg rows, leg
  lengths and kinematics of a batch;
* ``dynamics``: inverse dynamics of a batch (platform Newton-Euler, legs' inertia);
* ``lean``: the fast path of the massless inverse dynamics (forces, lengths, speeds only;
  one pose per SIMD lane; generated straight-line lane kernels, see ``_lanes_gen``) and its
  one-pose form for FeedForward; imported by its users, not here;
* ``forward``: the forward-kinematics Newton kernel;
* ``fk_lanes``: the same Newton iteration for independent samples, one per SIMD lane
  (generated straight-line lane kernels, see ``_fk_lanes_gen``), falling back to ``forward``
  for the samples that leave the common path;
* ``feasibility``: feasibility of poses and the scaled condition number (design);
* ``singular``: det J and the condition number of a batch (the singularity-crossing guard);
* ``plausibility``: poses that are physically impossible without leg limits.

May import: numpy, numba, and each other; nothing else of hexadyn (not even ``errors``).
The names above are re-exported lazily: a kernel module (and numba) loads when one of its
names is first used, not at ``import hexadyn``.
"""

import importlib

# Submodules load on first use of one of their names (PEP 562), so that ``import hexadyn``
# does not import numba (0.15-0.4 s): only the first computation does.
_WHERE = {
    "_leg_dynamics": "dynamics",
    "inverse_dynamics_batch": "dynamics",
    "_segment_distance": "feasibility",
    "feasibility_batch": "feasibility",
    "feasibility_lean": "feasibility",
    "scaled_cond1_batch": "feasibility",
    "_fk_batch": "forward",
    "fk_lanes_batch": "fk_lanes",
    "det_batch": "singular",
    "det_cond_batch": "singular",
    "plausibility_batch": "plausibility",
    "_load_sample": "geometry",
    "_legs": "geometry",
    "body_rates": "geometry",
    "body_rates_batch": "geometry",
    "kinematics_batch": "geometry",
    "leg_row": "geometry",
    "lengths_batch": "geometry",
    "matrix_rpy": "geometry",
    "rotation": "geometry",
    "rotation_batch": "geometry",
    "rpy_batch": "geometry",
    "_invert_transpose": "linalg",
    "_solve_wrenches": "linalg",
    "cond1": "linalg",
    "determinant": "linalg",
    "gauss_jordan": "linalg",
    "solve": "linalg",
}


def __getattr__(name: str):
    if name in _WHERE:
        value = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
        globals()[name] = value  # later look-ups skip this function
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_WHERE))


__all__ = [
    "body_rates",
    "body_rates_batch",
    "cond1",
    "determinant",
    "feasibility_batch",
    "feasibility_lean",
    "fk_lanes_batch",
    "gauss_jordan",
    "inverse_dynamics_batch",
    "det_batch",
    "det_cond_batch",
    "kinematics_batch",
    "leg_row",
    "lengths_batch",
    "matrix_rpy",
    "plausibility_batch",
    "rotation",
    "rotation_batch",
    "rpy_batch",
    "scaled_cond1_batch",
    "solve",
]
