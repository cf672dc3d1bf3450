"""Forward dynamics: the platform's motion under given leg forces.

State and orientation
---------------------
The state is ``y = (p, q, v, omega)`` (13 numbers): the position ``p`` of O' [m], the unit
quaternion ``q = (w, x, y, z)`` (scalar first) of the platform-to-base rotation, the velocity
``v`` of O' [m/s] and the angular velocity ``omega`` [rad/s], both in base components (the
twist of :func:`hexadyn.task_space_dynamics`).  Quaternions do not break at pitch = +-90 deg;
results report roll-pitch-yaw angles (:mod:`hexadyn.rotation`), unwrapped along time.

Equations
---------
With the twist Jacobian ``J`` (rows ``[u_i, r_i x u_i]``) and the task-space mass matrix and
bias wrench of :func:`hexadyn.task_space_dynamics`, ``J.T F = M dtwist/dt + h``, so

    dp/dt = v,   dq/dt = 1/2 (0, omega) * q,   dtwist/dt = M^-1 (J.T F - h).

For massless legs (the paper's model) the right-hand side is a compiled Newton-Euler
evaluation (no 6 x 6 solve: Euler's equation about the centre of mass gives the angular
acceleration, then ``m a_c`` the linear one); with leg inertia (``hexapod.legs``) each
evaluation calls :func:`hexadyn.task_space_dynamics` (slower, about 30 us).

Integration
-----------
:func:`scipy.integrate.solve_ivp`, by default ``method="DOP853"`` (explicit Runge-Kutta of
order 8) with ``rtol=1e-8``, ``atol=1e-10``; the quaternion is normalised inside the
right-hand side and at every output sample.  The run stops early, with a status, when a leg
leaves its length limits (``hexapod.leg_limits``) or the pose becomes singular (2-norm
condition number of ``J`` above ``max_condition``), located by solve_ivp's event search.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from enum import Enum
from functools import cached_property
from os import PathLike
from typing import Literal

import numpy as np
from numba import njit
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch
from .inverse import STANDARD_GRAVITY, gravity_vector
from ..errors import HexadynError, ModelError, SingularPoseError, UnreachablePoseError
from .._kernels import cond1 as _cond1
from .._kernels import determinant as _determinant
from .._kernels import leg_row
from .._kernels import rpy_batch as _rpy_batch
from ..model.hexapod import MAX_CONDITION, Hexapod
from ..model.loads import ExternalLoad
from ..kinematics.motion import POSE_COLUMNS
from ..kinematics.rotation import euler_rate_matrix, rpy_matrix

__all__ = [
    "SimulationStatus",
    "TimedLoad",
    "PlatformState",
    "ForwardDynamicsResult",
    "forward_dynamics",
    "plot_forward_dynamics",
    "rotation_to_quaternion",
    "quaternion_to_rotation",
]

_JIT = dict(cache=True, error_model="numpy", nogil=True)


class SimulationStatus(str, Enum):
    """How a simulation ended."""

    #: Reached the end of ``t_span``.
    COMPLETED = "completed"
    #: A leg reached one of its length limits (``event_leg`` says which).
    LEG_LIMIT = "leg_limit"
    #: The leg Jacobian's condition number reached ``max_condition``.
    SINGULAR = "singular"
    #: The integrator failed (``message`` says why).
    FAILED = "failed"


@dataclass(frozen=True, eq=False)
class TimedLoad:
    """An :class:`~hexadyn.ExternalLoad` acting from ``start`` until ``stop`` [s] (a step).

    For example a tool force switched on at 1 s: ``TimedLoad(ExternalLoad(force=(0, 0, -50),
    frame="platform"), start=1.0)``.  The load's force and moment must be constant (3,).
    """

    load: ExternalLoad
    start: float = -np.inf
    stop: float = np.inf

    def __post_init__(self):
        if not isinstance(self.load, ExternalLoad):
            raise ModelError(f"TimedLoad.load: expected an ExternalLoad, got {type(self.load).__name__}")
        if self.load.samples != 1:
            raise ModelError("TimedLoad.load: force and moment must be constant (3,) in a simulation")
        start, stop = float(self.start), float(self.stop)
        if not stop > start:
            raise ModelError(f"TimedLoad: stop ({stop!r} s) must come after start ({start!r} s)")
        object.__setattr__(self, "start", start)
        object.__setattr__(self, "stop", stop)

    def active(self, t: float) -> bool:
        """True if the load acts at time ``t``."""
        return self.start <= t < self.stop


def _timed(loads) -> tuple[TimedLoad, ...]:
    out = []
    for k, ld in enumerate(tuple(loads)):
        if isinstance(ld, TimedLoad):
            out.append(ld)
        elif isinstance(ld, ExternalLoad):
            try:
                out.append(TimedLoad(ld))
            except ModelError as exc:
                raise ModelError(f"loads[{k}]: {exc}") from None
        else:
            raise ModelError(f"loads[{k}]: expected an ExternalLoad or TimedLoad, got {type(ld).__name__}")
    return tuple(out)


def _pack_loads(timed: Sequence[TimedLoad]):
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
    q, single = as_batch(quaternion, (4,), "quaternion")
    R = np.empty((q.shape[0], 3, 3))
    for n in range(q.shape[0]):
        _quat_matrix(q[n], R[n])
    return R[0] if single else R


@njit(**_JIT)
def _quat_matrix(q, R):
    """R (3, 3) of the quaternion q (4,) = (w, x, y, z), normalised here; returns |q|."""
    nq = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    w, x, y, z = q[0] / nq, q[1] / nq, q[2] / nq, q[3] / nq
    R[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    R[0, 1] = 2.0 * (x * y - w * z)
    R[0, 2] = 2.0 * (x * z + w * y)
    R[1, 0] = 2.0 * (x * y + w * z)
    R[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    R[1, 2] = 2.0 * (y * z - w * x)
    R[2, 0] = 2.0 * (x * z - w * y)
    R[2, 1] = 2.0 * (y * z + w * x)
    R[2, 2] = 1.0 - 2.0 * (x * x + y * y)
    return nq


# -- compiled right-hand side (massless legs) --------------------------------------------


@njit(**_JIT)
def _legs_state(y, a, b, R, L, Ld, J):
    """Rotation, leg lengths, rates and twist Jacobian of state y; returns |q|."""
    nq = _quat_matrix(y[3:7], R)
    vx, vy, vz, wx, wy, wz = y[7], y[8], y[9], y[10], y[11], y[12]
    J3 = J.reshape((1, 6, 6))
    for i in range(6):
        length, ux, uy, uz, rx, ry, rz = leg_row(y, R, a, b, i, J3, 0)
        L[i] = length
        Ld[i] = ux * (vx + wy * rz - wz * ry) + uy * (vy + wz * rx - wx * rz) + uz * (vz + wx * ry - wy * rx)
    return nq


@njit(**_JIT)
def _massless_rhs(y, F, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active, R, J, ydot):
    """ydot (13,) for massless legs, given R and J of y (from :func:`_legs_state`) and leg
    forces F (6,).  Newton-Euler about the centre of mass (see the module notes)."""
    # total force and moment about O' (base components)
    fx = fy = fz = 0.0
    nx = ny = nz = 0.0
    for i in range(6):
        fx += F[i] * J[i, 0]
        fy += F[i] * J[i, 1]
        fz += F[i] * J[i, 2]
        nx += F[i] * J[i, 3]
        ny += F[i] * J[i, 4]
        nz += F[i] * J[i, 5]
    for k in range(lf.shape[0]):
        if not active[k]:
            continue
        f0, f1, f2 = lf[k, 0], lf[k, 1], lf[k, 2]
        m0, m1, m2 = lm[k, 0], lm[k, 1], lm[k, 2]
        if lplat[k]:
            f0, f1, f2 = (R[0, 0] * f0 + R[0, 1] * f1 + R[0, 2] * f2,
                          R[1, 0] * f0 + R[1, 1] * f1 + R[1, 2] * f2,
                          R[2, 0] * f0 + R[2, 1] * f1 + R[2, 2] * f2)
            m0, m1, m2 = (R[0, 0] * m0 + R[0, 1] * m1 + R[0, 2] * m2,
                          R[1, 0] * m0 + R[1, 1] * m1 + R[1, 2] * m2,
                          R[2, 0] * m0 + R[2, 1] * m1 + R[2, 2] * m2)
        qx = R[0, 0] * lp[k, 0] + R[0, 1] * lp[k, 1] + R[0, 2] * lp[k, 2]
        qy = R[1, 0] * lp[k, 0] + R[1, 1] * lp[k, 1] + R[1, 2] * lp[k, 2]
        qz = R[2, 0] * lp[k, 0] + R[2, 1] * lp[k, 1] + R[2, 2] * lp[k, 2]
        fx += f0
        fy += f1
        fz += f2
        nx += qy * f2 - qz * f1 + m0
        ny += qz * f0 - qx * f2 + m1
        nz += qx * f1 - qy * f0 + m2
    # gravity at the centre of mass c = p + rho
    rx = R[0, 0] * cb[0] + R[0, 1] * cb[1] + R[0, 2] * cb[2]
    ry = R[1, 0] * cb[0] + R[1, 1] * cb[1] + R[1, 2] * cb[2]
    rz = R[2, 0] * cb[0] + R[2, 1] * cb[1] + R[2, 2] * cb[2]
    gx, gy, gz = mass * g[0], mass * g[1], mass * g[2]
    fx += gx
    fy += gy
    fz += gz
    nx += ry * gz - rz * gy
    ny += rz * gx - rx * gz
    nz += rx * gy - ry * gx
    # moment about the centre of mass, in body components
    ncx = nx - (ry * fz - rz * fy)
    ncy = ny - (rz * fx - rx * fz)
    ncz = nz - (rx * fy - ry * fx)
    wx, wy, wz = y[10], y[11], y[12]
    b0 = R[0, 0] * ncx + R[1, 0] * ncy + R[2, 0] * ncz
    b1 = R[0, 1] * ncx + R[1, 1] * ncy + R[2, 1] * ncz
    b2 = R[0, 2] * ncx + R[1, 2] * ncy + R[2, 2] * ncz
    w0 = R[0, 0] * wx + R[1, 0] * wy + R[2, 0] * wz
    w1 = R[0, 1] * wx + R[1, 1] * wy + R[2, 1] * wz
    w2 = R[0, 2] * wx + R[1, 2] * wy + R[2, 2] * wz
    iw0 = Ib[0, 0] * w0 + Ib[0, 1] * w1 + Ib[0, 2] * w2
    iw1 = Ib[1, 0] * w0 + Ib[1, 1] * w1 + Ib[1, 2] * w2
    iw2 = Ib[2, 0] * w0 + Ib[2, 1] * w1 + Ib[2, 2] * w2
    # Euler: I alpha_b = n_c,b - w_b x I w_b
    e0 = b0 - (w1 * iw2 - w2 * iw1)
    e1 = b1 - (w2 * iw0 - w0 * iw2)
    e2 = b2 - (w0 * iw1 - w1 * iw0)
    a0 = Ibinv[0, 0] * e0 + Ibinv[0, 1] * e1 + Ibinv[0, 2] * e2
    a1 = Ibinv[1, 0] * e0 + Ibinv[1, 1] * e1 + Ibinv[1, 2] * e2
    a2 = Ibinv[2, 0] * e0 + Ibinv[2, 1] * e1 + Ibinv[2, 2] * e2
    ax = R[0, 0] * a0 + R[0, 1] * a1 + R[0, 2] * a2
    ay = R[1, 0] * a0 + R[1, 1] * a1 + R[1, 2] * a2
    az = R[2, 0] * a0 + R[2, 1] * a1 + R[2, 2] * a2
    # acceleration of O': a = a_c - alpha x rho - w x (w x rho)
    tx = wy * rz - wz * ry
    ty = wz * rx - wx * rz
    tz = wx * ry - wy * rx
    ydot[0], ydot[1], ydot[2] = y[7], y[8], y[9]
    qw, qx_, qy_, qz_ = y[3], y[4], y[5], y[6]
    ydot[3] = 0.5 * (-wx * qx_ - wy * qy_ - wz * qz_)
    ydot[4] = 0.5 * (wx * qw + wy * qz_ - wz * qy_)
    ydot[5] = 0.5 * (wy * qw + wz * qx_ - wx * qz_)
    ydot[6] = 0.5 * (wz * qw + wx * qy_ - wy * qx_)
    ydot[7] = fx / mass - (ay * rz - az * ry) - (wy * tz - wz * ty)
    ydot[8] = fy / mass - (az * rx - ax * rz) - (wz * tx - wx * tz)
    ydot[9] = fz / mass - (ax * ry - ay * rx) - (wx * ty - wy * tx)
    ydot[10], ydot[11], ydot[12] = ax, ay, az


@njit(**_JIT)
def _interp_forces(t, times, coef, kind, out):
    """Leg forces at t from samples: kind 0 previous (zero-order hold), 1 linear, 3 cubic
    (coef (4, M-1, 6), scipy CubicSpline layout); held constant outside the samples."""
    m = times.shape[0]
    if t <= times[0] or m == 1:
        for i in range(6):
            out[i] = coef[3, 0, i] if m > 1 else coef[0, 0, i]
        return
    if t >= times[m - 1]:
        j = m - 2
        h = times[m - 1] - times[j]
        for i in range(6):
            out[i] = ((coef[0, j, i] * h + coef[1, j, i]) * h + coef[2, j, i]) * h + coef[3, j, i]
        return
    lo, hi = 0, m - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    h = t - times[lo]
    if kind == 0:
        h = 0.0
    for i in range(6):
        out[i] = ((coef[0, lo, i] * h + coef[1, lo, i]) * h + coef[2, lo, i]) * h + coef[3, lo, i]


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
            raise ValueError(f"interpolation='cubic' needs at least 4 force samples, got {m}")
        return np.ascontiguousarray(CubicSpline(times, forces, axis=0).c), 3
    raise ValueError(f"interpolation: expected 'previous', 'linear' or 'cubic', got {interpolation!r}")


@njit(**_JIT)
def _rhs_sampled(t, y, a, b, times, coef, kind, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active):
    """The whole right-hand side for sampled forces and massless legs: one compiled call."""
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    F = np.empty(6)
    ydot = np.empty(13)
    _legs_state(y, a, b, R, L, Ld, J)
    _interp_forces(t, times, coef, kind, F)
    _massless_rhs(y, F, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active, R, J, ydot)
    return ydot


@njit(**_JIT)
def _leg_margin(y, a, b, lo, hi):
    """Smallest distance of a leg length from its limits [m] (negative outside)."""
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    _legs_state(y, a, b, R, L, Ld, J)
    m = np.inf
    for i in range(6):
        m = min(m, L[i] - lo[i], hi[i] - L[i])
    return m


@njit(**_JIT)
def _cond_margin(y, a, b, logmax):
    """Positive while cond_2 J < max_condition = exp(logmax), negative beyond.

    ``log(max) - log(cond_2 J)`` where it matters; far from the threshold, the cheap 1-norm
    condition number (``cond_2 <= 6 cond_1``) proves the pose regular and the value returned is
    ``1 + log(max / 6) - log(cond_1)`` (> 1), without an SVD.
    """
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    M = np.empty((6, 12))
    _legs_state(y, a, b, R, L, Ld, J)
    c1 = _cond1(J, M)
    screen = logmax - math.log(6.0)
    if c1 < 1e300 and math.log(c1) < screen:
        return 1.0 + screen - math.log(c1)
    return logmax - _log_cond2(J)


@njit(**_JIT)
def _det_state(y, a, b):
    """det J at state y (the one 6 x 6 elimination, :func:`hexadyn._kernels.determinant`)."""
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    _legs_state(y, a, b, R, L, Ld, J)
    return _determinant(J, np.empty((6, 6)), 0.0)


@njit(**_JIT)
def _singular_margin(y, a, b, logmax, det0):
    return min(_cond_margin(y, a, b, logmax), _det_state(y, a, b) / det0)


@njit(**_JIT)
def _outputs(Y, a, b, R, L, Ld):
    """Rotation, leg lengths and rates of every row of Y (N, 13)."""
    J = np.empty((6, 6))
    for n in range(Y.shape[0]):
        _legs_state(Y[n], a, b, R[n], L[n], Ld[n], J)


@njit(**_JIT)
def _interp_batch(ts, times, coef, kind, out):
    for n in range(ts.shape[0]):
        _interp_forces(ts[n], times, coef, kind, out[n])


# -- state for callables -----------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class PlatformState:
    """The state handed to a leg-force function ``leg_forces(t, state)``.

    Attributes
    ----------
    position : ndarray (3,), [m]; rotation : ndarray (3, 3); pose : ndarray (6,), [m, rad]
    twist : ndarray (6,), [m/s, rad/s]  (velocity of O', angular velocity; base components)
    leg_lengths : ndarray (6,), [m]; leg_velocities : ndarray (6,), [m/s]
    """

    position: np.ndarray
    rotation: np.ndarray
    twist: np.ndarray
    leg_lengths: np.ndarray
    leg_velocities: np.ndarray

    @cached_property
    def pose(self) -> np.ndarray:
        out = np.empty((1, 3))
        _rpy_batch(self.rotation[None], out)
        return np.concatenate([self.position, out[0]])


# -- result ------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ForwardDynamicsResult:
    """A simulated platform motion, N output samples.

    Attributes
    ----------
    time : ndarray (N,), [s]
    pose : ndarray (N, 6), [m, rad]
        Roll, pitch, yaw unwrapped along time (gimbal lock at pitch = +-90 deg affects only
        this report, not the simulation).
    quaternion : ndarray (N, 4)
        Orientation ``(w, x, y, z)``, unit norm, sign continuous along time.
    twist : ndarray (N, 6), [m/s, rad/s]
        Velocity of O' and angular velocity, base components.
    leg_lengths, leg_velocities : ndarray (N, 6), [m], [m/s]
    leg_forces : ndarray (N, 6), [N]
        The leg forces applied at the output samples.
    status : SimulationStatus
    message : str
    event_time : float or None, [s]
        When a leg limit or the singularity was reached.
    event_leg : int or None
        The leg (1-based) that reached its limit.
    nfev : int
        Right-hand-side evaluations.
    method, rtol, atol : the integrator settings used.
    """

    time: np.ndarray
    pose: np.ndarray
    quaternion: np.ndarray
    twist: np.ndarray
    leg_lengths: np.ndarray
    leg_velocities: np.ndarray
    leg_forces: np.ndarray
    status: SimulationStatus
    message: str
    event_time: float | None
    event_leg: int | None
    nfev: int
    method: str
    rtol: float
    atol: float

    def __len__(self) -> int:
        return self.time.shape[0]

    @property
    def completed(self) -> bool:
        return self.status is SimulationStatus.COMPLETED

    @cached_property
    def rotation(self) -> np.ndarray:
        """Platform-to-base rotation matrices (N, 3, 3)."""
        return quaternion_to_rotation(self.quaternion)

    def to_dataframe(self):
        """Columns ``time_s``, the pose, the twist (``vx_m_per_s`` ... ``wz_rad_per_s``),
        ``qw`` ... ``qz``, and per leg ``length_i_m``, ``speed_i_m_per_s``, ``force_i_N``."""
        import pandas as pd

        cols = {"time_s": self.time}
        cols.update({name: self.pose[:, j] for j, name in enumerate(POSE_COLUMNS)})
        for j, name in enumerate(("vx_m_per_s", "vy_m_per_s", "vz_m_per_s", "wx_rad_per_s", "wy_rad_per_s", "wz_rad_per_s")):
            cols[name] = self.twist[:, j]
        for j, name in enumerate(("qw", "qx", "qy", "qz")):
            cols[name] = self.quaternion[:, j]
        for stem, unit, data in (("length", "m", self.leg_lengths), ("speed", "m_per_s", self.leg_velocities),
                                 ("force", "N", self.leg_forces)):
            cols.update({f"{stem}_{i + 1}_{unit}": data[:, i] for i in range(6)})
        return pd.DataFrame(cols)

    def to_csv(self, path: str | PathLike, **kwargs) -> None:
        """Write :meth:`to_dataframe` atomically."""
        from .._files import write_dataframe

        write_dataframe(self.to_dataframe(), path, **kwargs)


# -- the integrator ----------------------------------------------------------------------


class _Model:
    """Everything the right-hand side needs, packed once."""

    def __init__(self, hexapod: Hexapod, timed: tuple[TimedLoad, ...], g: np.ndarray):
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
            _massless_rhs(y, F, self.mass, self.cb, self.Ib, self.Ibinv, self.g, self.lf, self.lm, self.lp,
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


def _initial_state(hexapod, initial_pose, initial_velocity, initial_twist):
    pose = as_array(initial_pose, (6,), "initial_pose")
    R = rpy_matrix(pose[3:])
    if initial_velocity is not None and initial_twist is not None:
        raise TypeError("give initial_velocity (pose rates) or initial_twist, not both")
    if initial_twist is not None:
        twist = as_array(initial_twist, (6,), "initial_twist")
    elif initial_velocity is not None:
        rate = as_array(initial_velocity, (6,), "initial_velocity")
        twist = np.concatenate([rate[:3], R @ euler_rate_matrix(pose[3:]) @ rate[3:]])
    else:
        twist = np.zeros(6)
    return np.concatenate([pose[:3], rotation_to_quaternion(R), twist])


def _check_start(hexapod, y0, max_condition):
    from ..kinematics.inverse import cond2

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


def forward_dynamics(
    hexapod: Hexapod,
    leg_forces: ArrayLike | Callable,
    *,
    initial_pose: ArrayLike,
    t_span: tuple[float, float],
    initial_velocity: ArrayLike | None = None,
    initial_twist: ArrayLike | None = None,
    force_times: ArrayLike | None = None,
    interpolation: Literal["previous", "linear", "cubic"] = "cubic",
    loads: Sequence[ExternalLoad | TimedLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    t_eval: ArrayLike | None = None,
    sample_rate: float = 1000.0,
    method: str = "DOP853",
    rtol: float = 1e-8,
    atol: float = 1e-10,
    max_step: float = np.inf,
    max_condition: float | None = MAX_CONDITION,
) -> ForwardDynamicsResult:
    """Integrate the platform's motion under prescribed leg forces.

    Parameters
    ----------
    hexapod : Hexapod
        Massless legs (fast compiled path) or with leg inertia (``hexapod.legs``).
    leg_forces : callable or array_like, shape (6,) or (M, 6), [N]
        Actuator force of each leg (positive pushes the platform away from the base): a
        function ``leg_forces(t, state) -> (6,)`` of time [s] and a :class:`PlatformState`;
        or samples at ``force_times`` (M,), interpolated by ``interpolation`` and held
        constant outside them; or one constant (6,).
    initial_pose : array_like (6,), [m, rad]
    t_span : (t0, t1), [s]
    initial_velocity : array_like (6,), optional
        Pose rates at t0 (m/s and Euler-angle rates rad/s, as in :class:`~hexadyn.Motion`);
        or give ``initial_twist`` (velocity of O', angular velocity, base components).  Zero
        if neither is given.
    interpolation : {"previous", "linear", "cubic"}
        For sampled forces: zero-order hold, linear, or a not-a-knot cubic spline (default;
        smooth forces from an inverse-dynamics run are reproduced to O(h^4)).
    loads : sequence of ExternalLoad or TimedLoad
        Constant external loads, or loads switched on and off at given times (the integration
        restarts at each switching time).
    gravity : float or (3,), [m/s^2]
    t_eval : array_like, optional
        Output times; default ``t0, t0 + 1/sample_rate, ..., t1``.
    method, rtol, atol, max_step
        Passed to :func:`scipy.integrate.solve_ivp`.
    max_condition : float or None
        Stop with status SINGULAR when the twist Jacobian's 2-norm condition number reaches
        this; None disables the check (a free body needs none).

    Returns
    -------
    ForwardDynamicsResult
        Stops early (status LEG_LIMIT or SINGULAR, output up to that time) if a leg leaves its
        limits or the pose becomes singular.

    Raises
    ------
    UnreachablePoseError, SingularPoseError
        If the initial pose is already outside the limits or singular.
    """
    from scipy.integrate import solve_ivp

    t0, t1 = (float(v) for v in t_span)
    if not (np.isfinite(t0) and np.isfinite(t1) and t1 > t0):
        raise ValueError(f"t_span: expected (t0, t1) with t1 > t0, got {t_span!r}")
    g = gravity_vector(gravity)
    timed = _timed(loads)
    model = _Model(hexapod, timed, g)
    y0 = _initial_state(hexapod, initial_pose, initial_velocity, initial_twist)
    _check_start(hexapod, y0, max_condition)

    # leg forces
    Fbuf = np.empty(6)
    if callable(leg_forces):
        fn = leg_forces

        def forces(t, y):
            state = PlatformState(y[:3].copy(), model.R.copy(), y[7:].copy(), model.L.copy(), model.Ld.copy())
            F = np.asarray(fn(t, state), dtype=float)
            if F.shape != (6,) or not np.all(np.isfinite(F)):
                raise ValueError(f"leg_forces(t={t:.6g}, state) must return 6 finite forces [N], got {F!r}")
            return F
    else:
        arr = np.asarray(leg_forces, dtype=float)
        if arr.shape == (6,):
            ftimes = np.array([t0])
            arr = arr[None]
        else:
            arr = as_array(arr, (arr.shape[0] if arr.ndim == 2 else -1, 6), "leg_forces")
            if force_times is None:
                raise TypeError("leg_forces: sampled forces (M, 6) need force_times (M,) [s]")
            ftimes = as_array(force_times, (arr.shape[0],), "force_times")
            if np.any(np.diff(ftimes) <= 0):
                raise ValueError("force_times: must be strictly increasing")
        coef, kind = _force_table(ftimes, arr, interpolation)

        def forces(t, y):
            _interp_forces(t, ftimes, coef, kind, Fbuf)
            return Fbuf

    fused = model.massless and not callable(leg_forces)

    def make_rhs(active):
        if fused:
            args = (model.a, model.b, ftimes, coef, kind, model.mass, model.cb, model.Ib, model.Ibinv, model.g,
                    model.lf, model.lm, model.lp, model.lplat, active)
            return lambda t, y: _rhs_sampled(t, y, *args)

        def rhs(t, y):
            _legs_state(y, model.a, model.b, model.R, model.L, model.Ld, model.J)
            F = forces(t, y)
            ydot = np.empty(13)
            model.accel(y, F, active, ydot)
            return ydot

        return rhs

    events = []
    limits = hexapod.leg_limits
    if limits is not None:
        lo, hi = np.ascontiguousarray(limits[:, 0]), np.ascontiguousarray(limits[:, 1])

        def leg_limit(t, y):
            return _leg_margin(y, model.a, model.b, lo, hi)

        leg_limit.terminal = True
        leg_limit.direction = -1
        events.append(leg_limit)
    if max_condition is not None and np.isfinite(max_condition):
        logmax = math.log(max_condition)

        # min of the condition margin and of det J / det J(t0): a fast motion may cross the
        # singularity within one step, between two samples of the condition number, but det J
        # changes sign there, which cannot be missed
        det0 = _det_state(y0, model.a, model.b)

        def singular(t, y):
            return _singular_margin(y, model.a, model.b, logmax, det0)

        singular.terminal = True
        singular.direction = -1
        events.append(singular)

    # integrate segment by segment between load switching times
    cuts = sorted({t for tl in timed for t in (tl.start, tl.stop) if t0 < t < t1})
    bounds = [t0, *cuts, t1]
    if t_eval is None:
        n_out = int(math.floor((t1 - t0) * float(sample_rate) * (1 + 1e-12))) + 1
        out_t = t0 + np.arange(n_out) / float(sample_rate)
        if out_t[-1] < t1 - 1e-12 * max(1.0, abs(t1)):
            out_t = np.append(out_t, t1)
    else:
        out_t = np.asarray(t_eval, dtype=float)
        if out_t.ndim != 1 or np.any(np.diff(out_t) < 0) or out_t[0] < t0 or out_t[-1] > t1:
            raise ValueError("t_eval: must be sorted and within t_span")
    ts, ys, Fs = [], [], []
    status, message, event_time, event_leg, nfev = SimulationStatus.COMPLETED, "reached the end of t_span", None, None, 0
    y = y0
    for k in range(len(bounds) - 1):
        a_, b_ = bounds[k], bounds[k + 1]
        active_now = model.active(a_)
        rhs = make_rhs(active_now)
        last = k == len(bounds) - 2
        sel = (out_t >= a_) & ((out_t < b_) | (last & (out_t <= b_)))
        sol = solve_ivp(rhs, (a_, b_), y, method=method, rtol=rtol, atol=atol, max_step=max_step,
                        events=events or None, dense_output=True)
        nfev += sol.nfev
        if sol.status == -1:
            status, message = SimulationStatus.FAILED, f"integrator failed at t = {sol.t[-1]:.6g} s: {sol.message}"
        elif sol.status == 1:
            which = [i for i, te in enumerate(sol.t_events) if te.size]
            ev = events[which[0]]
            event_time = float(sol.t_events[which[0]][0])
            ye = sol.y_events[which[0]][0]
            if ev.__name__ == "leg_limit":
                Lbuf, Ldbuf, Rbuf, Jbuf = np.empty(6), np.empty(6), np.empty((3, 3)), np.empty((6, 6))
                _legs_state(ye, model.a, model.b, Rbuf, Lbuf, Ldbuf, Jbuf)
                margin = np.minimum(Lbuf - lo, hi - Lbuf)
                event_leg = int(np.argmin(margin)) + 1
                side = "minimum" if (Lbuf - lo)[event_leg - 1] < (hi - Lbuf)[event_leg - 1] else "maximum"
                status = SimulationStatus.LEG_LIMIT
                message = f"leg {event_leg} reached its {side} length {Lbuf[event_leg - 1]:.6g} m at t = {event_time:.6g} s"
            else:
                if _cond_margin(np.ascontiguousarray(ye), model.a, model.b, logmax) > 1e-9:
                    # det J changed sign: go back to where the condition number hit the limit
                    from scipy.optimize import brentq

                    def margin(t):
                        return _cond_margin(np.ascontiguousarray(sol.sol(t)), model.a, model.b, logmax)

                    ta = sol.t[-2] if sol.t.size > 1 else a_
                    if margin(ta) > 0:
                        event_time = brentq(margin, ta, event_time, xtol=1e-12)
                        ye = sol.sol(event_time)
                status = SimulationStatus.SINGULAR
                message = (f"the pose became singular (condition number {max_condition:.3g}) at t = "
                           f"{event_time:.6g} s")
        tk = out_t[sel]
        if sol.status != 0:
            tk = tk[tk <= sol.t[-1]]
        if tk.size:
            ts.append(tk)
            ys.append(sol.sol(tk).T)
            if callable(leg_forces):
                Fs.append(np.array([_call_forces(forces, model, t, yy) for t, yy in zip(tk, ys[-1])]))
            else:
                Fk = np.empty((tk.size, 6))
                _interp_batch(np.ascontiguousarray(tk), ftimes, coef, kind, Fk)
                Fs.append(Fk)
        if sol.status != 0:
            if event_time is not None and (not ts or ts[-1][-1] < event_time):
                ts.append(np.array([event_time]))
                ys.append(ye[None])
                Fs.append(_call_forces(forces, model, event_time, ye)[None])
            break
        y = sol.y[:, -1]
    return _result(model, ts, ys, Fs, status, message, event_time, event_leg, nfev, method, rtol, atol)


def _call_forces(forces, model, t, y):
    _legs_state(y, model.a, model.b, model.R, model.L, model.Ld, model.J)
    return np.array(forces(t, y), dtype=float)


def _result(model, ts, ys, Fs, status, message, event_time, event_leg, nfev, method, rtol, atol):
    time = np.concatenate(ts) if ts else np.empty(0)
    Y = np.concatenate(ys) if ys else np.empty((0, 13))
    F = np.concatenate(Fs) if Fs else np.empty((0, 6))
    return _package(model.hexapod, time, Y, F, status, message, event_time, event_leg, nfev, method, rtol, atol)


def _package(hexapod, time, Y, F, status, message, event_time, event_leg, nfev, method, rtol, atol):
    n = time.shape[0]
    quat = Y[:, 3:7] / np.linalg.norm(Y[:, 3:7], axis=1, keepdims=True)
    if n > 1:  # continuous sign
        flip = np.cumprod(np.where(np.sum(quat[1:] * quat[:-1], axis=1) < 0, -1.0, 1.0))
        quat[1:] *= flip[:, None]
    R = np.empty((n, 3, 3))
    L = np.empty((n, 6))
    Ld = np.empty((n, 6))
    _outputs(np.ascontiguousarray(Y), hexapod.platform_joints, hexapod.base_joints, R, L, Ld)
    pose = np.empty((n, 6))
    pose[:, :3] = Y[:, :3]
    _rpy_batch(R, pose[:, 3:])
    if n > 1:
        pose[:, 3:] = np.unwrap(pose[:, 3:], axis=0)
    return ForwardDynamicsResult(time, pose, quat, Y[:, 7:].copy(), L, Ld, F, status, message, event_time, event_leg,
                                 int(nfev), method, float(rtol), float(atol))


@njit(**_JIT)
def _log_cond2(J):
    s = np.linalg.svd(J)[1]
    if s[5] <= 0.0:
        return np.inf
    return math.log(s[0] / s[5])


# -- plots -------------------------------------------------------------------------------


def plot_forward_dynamics(result: ForwardDynamicsResult, *, axes=None, title: str | None = None):
    """Pose (mm, deg) and leg forces (N) against time, two panels; returns a PlotHandle."""
    from ..viz.legs import LEG_STYLES, PlotHandle, new_figure

    if axes is None:
        fig, ax = new_figure(2, 1, height=3.2)
        axes = ax[:, 0]
    lines = []
    ax0, ax1 = axes
    for j, (name, f, unit) in enumerate((("x", 1e3, "mm"), ("y", 1e3, "mm"), ("z", 1e3, "mm"),
                                         ("roll", np.degrees(1), "deg"), ("pitch", np.degrees(1), "deg"),
                                         ("yaw", np.degrees(1), "deg"))):
        base = result.pose[0, j] if len(result) else 0.0
        (line,) = ax0.plot(result.time, (result.pose[:, j] - base) * f, label=f"{name} - {name}(0) [{unit}]")
        lines.append(line)
    ax0.set_ylabel("pose change [mm, deg]")
    ax0.grid(True, alpha=0.3)
    ax0.legend(fontsize="small", ncols=3)
    for i in range(6):
        color, style = LEG_STYLES[i]
        (line,) = ax1.plot(result.time, result.leg_forces[:, i], color=color, linestyle=style, label=f"Cylinder {i + 1}")
        lines.append(line)
    ax1.set_xlabel("Time t [s]")
    ax1.set_ylabel("Cylinder force [N]")
    ax1.grid(True, alpha=0.3)
    leg = ax1.legend(fontsize="small", ncols=3)
    if title:
        ax0.set_title(title)
    return PlotHandle(ax0.figure, axes, lines, leg)
