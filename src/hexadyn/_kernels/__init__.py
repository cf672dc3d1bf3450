"""Compiled per-pose kernels (numba), batched over the first axis.

These are the only place where the physics is evaluated number by number; the public modules
(:mod:`hexadyn.kinematics`, :mod:`hexadyn.dynamics`, :mod:`hexadyn.design`) validate their
input, allocate the outputs and call in here.  Kernels hold no Python objects and validate
nothing: they trust their input (float64, C-contiguous, shapes as documented), and every
output array is passed in and filled in place.  Each module is compiled with ``cache=True``
(:data:`._jit.JIT`), so its machine code is cached on disk in its own ``__pycache__``.

Modules, bottom first:

* ``formulas``: the per-sample formulas (rotation, body rates, leg geometry and rates, the
  platform's Newton-Euler, a load's resultant, a leg pair's lines), arithmetic only: the
  kernels compile them, :mod:`.vectorised` evaluates them on whole arrays;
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
* ``plausibility``: poses that are physically impossible without leg limits;
* ``vectorised``: numpy twins of six batch kernels (``lengths_batch``, ``kinematics_batch``,
  ``inverse_dynamics_batch``, ``plausibility_batch``, ``det_batch``, ``det_cond_batch``; the
  formulas on arrays, the eliminations batched), for small batches in short-lived processes:
  within :func:`numpy_kernels` those names resolve to them, so nothing is compiled and
  numba is not imported.

May import: numpy, numba, and each other; nothing else of hexadyn (not even ``errors``).
The names above are re-exported lazily: a kernel module (and numba) loads when one of its
names is first used, not at ``import hexadyn``.
"""

import importlib
from contextlib import contextmanager
from contextvars import ContextVar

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


#: The kernels that :mod:`.vectorised` has a numpy twin of.
_TWINS = frozenset({"lengths_batch", "kinematics_batch", "inverse_dynamics_batch", "plausibility_batch",
                    "det_batch", "det_cond_batch"})
_USE_NUMPY = ContextVar("hexadyn_numpy_kernels", default=False)
_compiled: dict = {}


@contextmanager
def numpy_kernels():
    """Within this context (this thread or task), the kernels with a numpy twin run as numpy.

    For small batches in a short-lived process: it skips numba's start (about 0.5 s) and, on a
    first run, the kernels' compilation.  The results agree with the compiled kernels to
    rounding (see :mod:`.vectorised`); the other kernels are compiled as usual.
    """
    token = _USE_NUMPY.set(True)
    try:
        yield
    finally:
        _USE_NUMPY.reset(token)


def __getattr__(name: str):
    if name in _TWINS:  # resolved at each look-up: the context decides
        if _USE_NUMPY.get():
            from . import vectorised

            return getattr(vectorised, name)
        if name not in _compiled:
            _compiled[name] = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
        return _compiled[name]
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
    "numpy_kernels",
    "plausibility_batch",
    "rotation",
    "rotation_batch",
    "rpy_batch",
    "scaled_cond1_batch",
    "solve",
]
