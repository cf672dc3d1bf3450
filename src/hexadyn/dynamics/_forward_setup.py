"""Setting up a forward-dynamics run: the packed model, the initial state, the start checks.

:class:`_Model` packs once what the right-hand side needs (mass properties, joints, external
loads as arrays, work buffers); :func:`_initial_state` turns a pose and its rates (or twist)
into the 13-number state ``(p, q, v, omega)`` of :mod:`hexadyn.dynamics.forward`;
:func:`_check_start` refuses a start outside the leg limits or at a singular pose;
:func:`_force_table` tabulates sampled leg forces for the compiled interpolation.  Used by
:mod:`hexadyn.dynamics.forward` and :mod:`hexadyn.dynamics.control`.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch
from ..errors import ArgumentError, ArgumentTypeError, SingularPoseError, UnreachablePoseError
from ..model.hexapod import Hexapod
from ..units import si_pose
from ..kinematics.rotation import euler_rate_matrix, rpy_matrix


# -- quaternions -------------------------------------------------------------------------


def rotation_to_quaternion(rotation: ArrayLike) -> np.ndarray:
    """Unit quaternions ``(w, x, y, z)``, w >= 0, of rotation matrices (3, 3) or (N, 3, 3)."""
    from scipy.spatial.transform import Rotation

    R, single = as_batch(rotation, (3, 3), "rotation")
    q = Rotation.from_matrix(R).as_quat()[:, [3, 0, 1, 2]]
    q *= np.where(q[:, :1] < 0, -1.0, 1.0)
    return q[0] if single else q


def quaternion_to_rotation(quaternion: ArrayLike) -> np.ndarray:
    """Rotation matrices of quaternions ``(w, x, y, z)`` (normalised first), (3, 3) or (N, 3, 3)."""
    from ._platform_kernels import _quat_matrix

    q, single = as_batch(quaternion, (4,), "quaternion")
    R = np.empty((q.shape[0], 3, 3))
    for n in range(q.shape[0]):
        _quat_matrix(q[n], R[n])
    return R[0] if single else R


# -- the packed model ------------------------------------------------------------------


def _pack_loads(timed: Sequence):
    """Force, moment, point (K, 3) and platform-frame flags (K,) of K TimedLoads."""
    k = len(timed)
    force = np.zeros((k, 3))
    moment = np.zeros((k, 3))
    point = np.zeros((k, 3))
    plat = np.zeros(k, dtype=np.bool_)
    for j, tl in enumerate(timed):
        force[j] = tl.load.force[0]
        moment[j] = tl.load.moment[0]
        point[j] = tl.load.point
        plat[j] = tl.load.frame == "platform"
    return force, moment, point, plat


class _Model:
    """Everything the right-hand side needs, packed once.

    ``timed`` is the tuple of :class:`~hexadyn.dynamics.forward.TimedLoad` acting on the
    platform, ``g`` the gravity vector (3,) [m/s^2].  ``R``, ``J``, ``L``, ``Ld`` are work
    buffers that :func:`_legs_state` fills for the state at hand.
    """

    def __init__(self, hexapod: Hexapod, timed: tuple, g: np.ndarray):
        from ._platform_kernels import _legs_state, _massless_rhs  # numba loads here, not at import

        self._legs_state, self._massless_rhs = _legs_state, _massless_rhs
        self.hexapod = hexapod
        body = hexapod.moving_body
        self.mass = body.mass
        self.cb = np.ascontiguousarray(body.com)
        self.Ib = np.ascontiguousarray(body.inertia)
        self.Ibinv = np.ascontiguousarray(np.linalg.inv(body.inertia))
        self.g = g
        self.a = hexapod.platform_joints
        self.b = hexapod.base_joints
        self.timed = timed
        self.lf, self.lm, self.lp, self.lplat = _pack_loads(timed)
        self.massless = hexapod.legs is None
        self.R = np.empty((3, 3))
        self.J = np.empty((6, 6))
        self.L = np.empty(6)
        self.Ld = np.empty(6)

    def active(self, t: float) -> np.ndarray:
        return np.array([tl.active(t) for tl in self.timed], dtype=np.bool_)

    def accel(self, y, F, active, ydot):
        """Fill ydot (13,) given that _legs_state has filled R, J for y."""
        if self.massless:
            self._massless_rhs(y, F, self.mass, self.cb, self.Ib, self.Ibinv, self.g, self.lf, self.lm, self.lp,
                               self.lplat, active, self.R, self.J, ydot)
            return
        from .inverse import task_space_dynamics

        loads = [tl.load for tl, on in zip(self.timed, active) if on]
        M, h, J = task_space_dynamics(self.hexapod, y[:3], self.R, y[7:], loads=loads, gravity=self.g,
                                      max_condition=np.inf)
        w = y[10:13]
        q = y[3:7]
        ydot[:3] = y[7:10]
        ydot[3] = 0.5 * (-w @ q[1:])
        ydot[4:7] = 0.5 * (w * q[0] + np.cross(w, q[1:]))
        ydot[7:] = np.linalg.solve(M, J.T @ F - h)

    def ydot(self, y, F, active, ydot):
        """Fill ydot (13,) of state y under leg forces F (6,), the loads ``active`` (K,) on."""
        self._legs_state(y, self.a, self.b, self.R, self.L, self.Ld, self.J)
        self.accel(y, F, active, ydot)


def _initial_state(hexapod, initial_pose, initial_velocity, initial_twist, *, pose_name="initial_pose"):
    """The state (13,) ``(p, q, v, omega)`` of a pose (6,) [m, rad] and its pose rates (6,)
    [m/s, rad/s] or twist (6,) [m/s, rad/s] (zero if neither is given).

    Each may be given as six pint Quantities (a pose mixes lengths and angles:
    :func:`~hexadyn.units.si_pose`); plain numbers are SI.  Errors name the argument
    (``pose_name`` for the pose).
    """
    pose = as_array(si_pose(initial_pose, pose_name, error=ArgumentError), (6,), pose_name)
    R = rpy_matrix(pose[3:])
    if initial_velocity is not None and initial_twist is not None:
        raise ArgumentTypeError("give initial_velocity (pose rates) or initial_twist, not both")
    if initial_twist is not None:
        twist = as_array(si_pose(initial_twist, "initial_twist", "rate", error=ArgumentError), (6,), "initial_twist")
    elif initial_velocity is not None:
        rate = as_array(si_pose(initial_velocity, "initial_velocity", "rate", error=ArgumentError), (6,),
                        "initial_velocity")
        twist = np.concatenate([rate[:3], R @ euler_rate_matrix(pose[3:]) @ rate[3:]])
    else:
        twist = np.zeros(6)
    return np.concatenate([pose[:3], rotation_to_quaternion(R), twist])


def _check_start(hexapod, y0, max_condition):
    from ..kinematics.inverse import cond2
    from ._platform_kernels import _legs_state

    R, J, L, Ld = np.empty((3, 3)), np.empty((6, 6)), np.empty(6), np.empty(6)
    _legs_state(y0, hexapod.platform_joints, hexapod.base_joints, R, L, Ld, J)
    if hexapod.leg_limits is not None:
        lo, hi = hexapod.leg_limits[:, 0], hexapod.leg_limits[:, 1]
        bad = np.flatnonzero((L < lo) | (L > hi))
        if bad.size:
            i = int(bad[0])
            raise UnreachablePoseError(
                f"initial_pose: leg {i + 1} needs length {L[i]:.6g} m, outside its limits [{lo[i]:.6g}, {hi[i]:.6g}] m",
                sample=0, leg=i + 1, length=L[i], limits=(lo[i], hi[i]))
    if max_condition is not None and np.isfinite(max_condition):
        c = float(cond2(J[None])[0])
        if not c <= max_condition:
            raise SingularPoseError(f"initial_pose: the leg Jacobian is singular there (condition number {c:.3g} > "
                                    f"{max_condition:.3g})", samples=[0], condition=[c])


def _force_table(times, forces, interpolation):
    """Piecewise-cubic coefficients (4, M-1, 6) of the sampled forces, scipy PPoly layout."""
    m = times.shape[0]
    if m == 1:
        coef = np.zeros((4, 1, 6))
        coef[0, 0] = forces[0]
        return coef, 0
    coef = np.zeros((4, m - 1, 6))
    if interpolation == "previous":  # the slope only serves the value after the last sample
        coef[2] = np.diff(forces, axis=0) / np.diff(times)[:, None]
        coef[3] = forces[:-1]
        return coef, 0
    if interpolation == "linear":
        coef[2] = np.diff(forces, axis=0) / np.diff(times)[:, None]
        coef[3] = forces[:-1]
        return coef, 1
    if interpolation == "cubic":
        from scipy.interpolate import CubicSpline

        if m < 4:
            raise ArgumentError(f"interpolation='cubic' needs at least 4 force samples, got {m}")
        return np.ascontiguousarray(CubicSpline(times, forces, axis=0).c), 3
    raise ArgumentError(f"interpolation: expected 'previous', 'linear' or 'cubic', got {interpolation!r}")

