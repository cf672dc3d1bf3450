"""FeedForward: the leg forces of one pose at a time, for real-time feed-forward loops.

Binds a hexapod, gravity and constant loads once (the constants the lean kernel needs, packed
in one array), then each call validates and solves in compiled code
(:func:`hexadyn._kernels.lean.one_pose`); its ``kernel`` is callable from a user's numba code.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import _given, _real_array
from ..errors import ArgumentTypeError, HexadynError, ModelError, MotionError, ShapeError
from ..kinematics.inverse import raise_singular, unreachable_error
from ..model.hexapod import MAX_CONDITION, Hexapod, check_max_condition
from ..model.loads import ExternalLoad, as_loads
from .fast import pack_constants, pack_loads, pack_plausibility
from .inverse import STANDARD_GRAVITY, gravity_vector, leg_forces

__all__ = ["FeedForward"]


_F8 = np.dtype(np.float64)


def _vector(x, name: str) -> np.ndarray:
    """x as a C-contiguous float64 vector (the kernel's only signature; no copy if it is one).

    Anything else goes through the shared conversion (:mod:`hexadyn._arrays`: real numbers
    only, no complex, strings or huge integers); the kernel checks the length and finiteness.
    """
    if type(x) is np.ndarray and x.dtype is _F8 and x.ndim == 1 and x.flags.c_contiguous:
        return x
    arr = _real_array(x, name, "6 numbers", MotionError, None)
    if arr.ndim != 1:
        raise MotionError(f"{name}: expected shape (6,), got {arr.shape}; FeedForward takes one pose per call")
    return np.ascontiguousarray(arr)


class FeedForward:
    """Leg forces of one pose at a time, everything constant bound once: the real-time call.

    Parameters
    ----------
    hexapod : Hexapod
        With massless legs (the default model); leg limits, if any, are checked.
    gravity : float or array_like, shape (3,), [m/s^2]
        As for :func:`~hexadyn.inverse_dynamics`.
    loads : sequence of ExternalLoad
        Constant loads only (one row each).
    max_condition : float
        Poses whose twist-Jacobian 2-norm condition number exceeds this are singular.

    Notes
    -----
    ``ff(pose, pose_rate=None, pose_accel=None, out=None)`` returns the six leg forces [N] of
    one pose (6,) (rates and accelerations zero if omitted), equal to
    :func:`~hexadyn.leg_forces` to 1e-12 relative; with ``out`` (6,) float64 it writes there
    and allocates nothing.  It validates in compiled code and raises :class:`MotionError`
    (shape, non-finite input), :class:`UnreachablePoseError` or :class:`SingularPoseError`
    as ``leg_forces`` does.  The condition number is screened by a cheap bound and computed
    exactly (SVD) only near ``max_condition``.  Without leg limits, every pose is screened for
    plausibility (the checks of ``leg_forces``: the platform through the base plane, legs
    crossing, absurd lengths); a pose the cheap screen does not clear is decided by
    ``leg_forces`` itself (the same error, or its forces).

    From numba code, call ``ff.kernel(ff.state, pose, pose_rate, pose_accel, out)``: it fills
    ``out`` and returns a status, ``FeedForward.OK`` (0) or one of ``BAD_SHAPE``,
    ``NOT_FINITE``, ``UNREACHABLE``, ``SINGULAR`` (out is NaN), ``IMPLAUSIBLE`` (the screen did
    not clear the pose: do not use ``out`` before ``ff.describe`` says None);
    ``ff.describe(status, ...)`` gives the error for a status.  ``ff.state`` holds a scratch buffer: use one
    FeedForward per thread.

    Examples
    --------
    >>> import numpy as np
    >>> from hexadyn import presets
    >>> hexapod = presets.tanaka2015()
    >>> ff = FeedForward(hexapod)
    >>> out = np.empty(6)
    >>> f = ff(hexapod.neutral_pose, out=out)
    >>> round(float(f.sum()), 1)
    54.3
    """

    #: Status codes of ``kernel`` (those of :func:`hexadyn._kernels.lean.one_pose`).
    OK, BAD_SHAPE, NOT_FINITE, UNREACHABLE, SINGULAR, IMPLAUSIBLE = 0, 1, 2, 3, 4, 5

    def __init__(self, hexapod: Hexapod, *, gravity: float | ArrayLike = STANDARD_GRAVITY, loads: Sequence[ExternalLoad] = (),
                 max_condition: float = MAX_CONDITION):
        if not isinstance(hexapod, Hexapod):
            raise ArgumentTypeError(f"hexapod: expected a hexadyn.Hexapod, got {type(hexapod).__name__}")
        if hexapod.legs is not None:
            raise ModelError("FeedForward: the hexapod has legs with mass; FeedForward covers massless legs, "
                             "use hexadyn.leg_forces for legs with inertia")
        loads = as_loads(loads)
        if any(ld.samples > 1 for ld in loads):
            raise ModelError("FeedForward: loads must be constant (one row each); per-sample loads need "
                             "inverse_dynamics over the motion")
        max_condition = check_max_condition(max_condition)
        self.hexapod = hexapod
        self._loads = loads
        self.gravity = gravity_vector(gravity)
        self.max_condition = max_condition
        limits = hexapod.leg_limits
        lo, hi = (np.empty(0), np.empty(0)) if limits is None else (limits[:, 0], limits[:, 1])
        from .._kernels import lean  # here: numba loads with the first FeedForward, not at import

        self._lean = lean
        P = pack_plausibility(hexapod) if limits is None else np.empty(0)
        st = lean.new_state(pack_constants(hexapod, self.gravity), pack_loads(loads, 1)[0], lo, hi,
                            lean.SCREEN * max_condition, max_condition, P)
        #: The kernel's state: constants, settings, info slots and scratch (see _kernels.lean).
        self.state = st
        #: ``kernel(state, pose, pose_rate, pose_accel, out) -> status``, a numba function.
        self.kernel = lean.one_pose
        self._zeros = np.zeros(6)
        self._zeros.flags.writeable = False

    def __call__(self, pose: ArrayLike, pose_rate: ArrayLike | None = None, pose_accel: ArrayLike | None = None,
                 out: np.ndarray | None = None) -> np.ndarray:
        q = _vector(pose, "pose")
        qd = self._zeros if pose_rate is None else _vector(pose_rate, "pose_rate")
        qdd = self._zeros if pose_accel is None else _vector(pose_accel, "pose_accel")
        if out is None:
            out = np.empty(6)
        elif not (type(out) is np.ndarray and out.dtype is _F8 and out.ndim == 1 and out.flags.c_contiguous
                  and out.flags.writeable):
            raise ShapeError(f"out: expected a writeable C-contiguous float64 array of shape (6,), got {_given(out)}")
        status = self.kernel(self.state, q, qd, qdd, out)
        if status == self.IMPLAUSIBLE:  # the exact check decides: leg_forces raises, or these are the forces
            out[:] = self._full_path(q, qd, qdd)
        elif status:
            raise self.describe(status, q, qd, qdd, out)
        return out

    def _full_path(self, pose, pose_rate, pose_accel) -> np.ndarray:
        return leg_forces(self.hexapod, pose, pose_rate, pose_accel, loads=self._loads, gravity=self.gravity,
                          max_condition=self.max_condition)

    def describe(self, status: int, pose=None, pose_rate=None, pose_accel=None, out=None) -> Exception | None:
        """The hexadyn error matching a kernel status (after the call that returned it).

        For ``IMPLAUSIBLE`` it runs :func:`~hexadyn.leg_forces` on the pose: its error, or None
        if the exact check accepts the pose (``out`` then holds the forces).
        """
        lean = self._lean
        if status == lean.IMPLAUSIBLE:
            try:
                self._full_path(pose, self._zeros if pose_rate is None else pose_rate,
                                self._zeros if pose_accel is None else pose_accel)
            except HexadynError as exc:  # the full path's error, handed back
                return exc
            return None
        info = self.state[lean.ST_INFO:lean.ST_INFO + 2]
        if status == lean.BAD_SHAPE:
            shapes = ", ".join(str(np.shape(a)) for a in (pose, pose_rate, pose_accel, out))
            return MotionError(f"FeedForward: pose, pose_rate, pose_accel and out must have shape (6,), got {shapes}")
        if status == lean.NOT_FINITE:
            k = int(info[0])
            name, arr = (("pose", pose), ("pose_rate", pose_rate), ("pose_accel", pose_accel))[k // 6]
            value = arr[k % 6] if arr is not None else "not finite"
            return MotionError(f"{name}: every value must be finite; {name}[{k % 6}] is {value}")
        if status == lean.UNREACHABLE:
            return unreachable_error(self.hexapod, 0, int(info[0]), float(info[1]), 1, 1, None)
        if status == lean.SINGULAR:
            try:
                raise_singular(np.array([0]), np.array([info[1]]), 1, self.max_condition)
            except Exception as exc:  # raise_singular raises; hand the error back
                return exc
        return RuntimeError(f"FeedForward: unknown kernel status {status!r}")
