"""Forward dynamics: the platform's motion under given leg forces.

State and orientation
---------------------
The state is ``y = (p, q, v, omega)`` (13 numbers): the position ``p`` of O' [m], the unit
quaternion ``q = (w, x, y, z)`` (scalar first) of the platform-to-base rotation, the velocity
``v`` of O' [m/s] and the angular velocity ``omega`` [rad/s], both in base components (the
twist of :func:`hexadyn.task_space_dynamics`).  Quaternions do not break at pitch = +-90 deg;
results report roll-pitch-yaw angles (:mod:`hexadyn.kinematics.rotation`), unwrapped along time.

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

The compiled kernels (right-hand side, margins, outputs) live in
:mod:`hexadyn.dynamics._platform_kernels`, the packed model, initial state and start checks in
:mod:`hexadyn.dynamics._forward_setup`, the figure in :mod:`hexadyn.viz.simulation`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cached_property
from os import PathLike
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from ._forward_setup import (
    _check_start,
    _force_table,
    _initial_state,
    _Model,
    quaternion_to_rotation,
    rotation_to_quaternion,
)
from ._forward_events import SimulationStatus, _StopEvents
from .inverse import STANDARD_GRAVITY, gravity_vector
from .._arrays import as_array, as_batch, as_choice, as_float, as_instance, sample_count
from ..errors import ArgumentError, ArgumentTypeError, HexadynError, ModelError, _plain, optional_import
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod, check_max_condition
from ..model.loads import ExternalLoad
from ..kinematics.motion import POSE_COLUMNS
from . import _display
from ..model._display import Displayed

__all__ = [
    "SimulationStatus",
    "TimedLoad",
    "PlatformState",
    "ForwardDynamicsResult",
    "forward_dynamics",
    "rotation_to_quaternion",
    "quaternion_to_rotation",
]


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
        start = as_float(self.start, "TimedLoad.start", dim="time", error=ModelError, allow_inf=True)
        stop = as_float(self.stop, "TimedLoad.stop", dim="time", error=ModelError, allow_inf=True)
        if not stop > start:
            raise ModelError(f"TimedLoad: stop ({_plain(stop)} s) must come after start ({_plain(start)} s)")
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
        from .._kernels import rpy_batch as _rpy_batch

        out = np.empty((1, 3))
        _rpy_batch(self.rotation[None], out)
        return np.concatenate([self.position, out[0]])


# -- result ------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False, repr=False)
class ForwardDynamicsResult(Displayed):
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

    def _summary(self):
        return _display.forward_summary(self)

    def _leg_table(self):
        return _display.forward_legs(self)

    def _xarray(self):
        return _display.forward_xarray(self)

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
        pd = optional_import("pandas", "to_dataframe()")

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


# -- leg forces --------------------------------------------------------------------------


class _SampledForces:
    """Leg forces interpolated from samples at ``times`` (M,) (compiled interpolation)."""

    def __init__(self, times: np.ndarray, forces: np.ndarray, interpolation: str):
        from ._platform_kernels import _interp_batch, _interp_forces, _rhs_sampled

        self.times = times
        self.coef, self.kind = _force_table(times, forces, interpolation)
        self._buf = np.empty(6)
        self._interp_forces, self._interp_batch, self._rhs_sampled = _interp_forces, _interp_batch, _rhs_sampled

    def __call__(self, t, y):
        self._interp_forces(t, self.times, self.coef, self.kind, self._buf)
        return self._buf

    def rhs(self, model: _Model, active: np.ndarray):
        """The right-hand side ``f(t, y)``: one compiled call for massless legs."""
        if not model.massless:
            return _python_rhs(model, self, active)
        args = (model.a, model.b, self.times, self.coef, self.kind, model.mass, model.cb, model.Ib, model.Ibinv,
                model.g, model.lf, model.lm, model.lp, model.lplat, active)
        rhs_sampled = self._rhs_sampled
        return lambda t, y: rhs_sampled(t, y, *args)

    def at(self, model: _Model, times: np.ndarray, Y: np.ndarray) -> np.ndarray:
        """The forces (N, 6) [N] at the output samples."""
        out = np.empty((times.size, 6))
        self._interp_batch(np.ascontiguousarray(times), self.times, self.coef, self.kind, out)
        return out


class _FunctionForces:
    """Leg forces of a user function ``fn(t, state) -> (6,)``, checked at every call."""

    def __init__(self, fn: Callable, model: _Model):
        self.fn = fn
        self.model = model

    def __call__(self, t, y):
        m = self.model  # _legs_state has just filled its buffers for y
        state = PlatformState(y[:3].copy(), m.R.copy(), y[7:].copy(), m.L.copy(), m.Ld.copy())
        F = np.asarray(self.fn(t, state), dtype=float)
        if F.shape != (6,) or not np.all(np.isfinite(F)):
            raise ArgumentError(f"leg_forces(t={t:.6g}, state) must return 6 finite forces [N], got {_plain(F)}")
        return F

    def rhs(self, model: _Model, active: np.ndarray):
        return _python_rhs(model, self, active)

    def at(self, model: _Model, times: np.ndarray, Y: np.ndarray) -> np.ndarray:
        return np.array([_call_forces(self, model, t, yy) for t, yy in zip(times, Y)])


def _leg_force_source(leg_forces, force_times, interpolation, t0, model):
    """The leg forces argument of :func:`forward_dynamics`, checked: a function or samples."""
    if callable(leg_forces):
        return _FunctionForces(leg_forces, model)
    arr, single = as_batch(leg_forces, (6,), "leg_forces", dim="force")
    if single:
        ftimes = np.array([t0])
    else:
        if force_times is None:
            raise ArgumentTypeError("leg_forces: sampled forces (M, 6) need force_times (M,) [s]")
        ftimes = as_array(force_times, (arr.shape[0],), "force_times", dim="time")
        if np.any(np.diff(ftimes) <= 0):
            raise ArgumentError("force_times: must be strictly increasing")
    return _SampledForces(ftimes, arr, interpolation)


def _python_rhs(model, forces, active):
    from ._platform_kernels import _legs_state

    def rhs(t, y):
        _legs_state(y, model.a, model.b, model.R, model.L, model.Ld, model.J)
        F = forces(t, y)
        ydot = np.empty(13)
        model.accel(y, F, active, ydot)
        return ydot

    return rhs


def _call_forces(forces, model, t, y):
    from ._platform_kernels import _legs_state

    _legs_state(y, model.a, model.b, model.R, model.L, model.Ld, model.J)
    return np.array(forces(t, y), dtype=float)


# -- the integrator ----------------------------------------------------------------------


#: Smallest relative tolerance scipy's integrators accept (100 machine epsilons).
MIN_RTOL = 100 * np.finfo(float).eps
#: Most integration steps ``max_step`` may force over ``t_span``.
MAX_STEPS = 1e8
#: Bytes per output time of a simulation: state (13), pose, rates, leg lengths and speeds,
#: forces and their parts, with a margin.
_BYTES_PER_OUTPUT = 8 * 64


def _output_times(t0: float, t1: float, t_eval, sample_rate: float) -> np.ndarray:
    """``t_eval`` checked, or ``t0, t0 + 1/sample_rate, ..., t1`` [s]."""
    if t_eval is None:
        sample_count(t1 - t0, sample_rate, bytes_per_sample=_BYTES_PER_OUTPUT, names=("t_span", "sample_rate"),
                     hint="lower sample_rate, or pass t_eval")
        n_out = int(math.floor((t1 - t0) * float(sample_rate) * (1 + 1e-12))) + 1
        out_t = t0 + np.arange(n_out) / float(sample_rate)
        if out_t[-1] < t1 - 1e-12 * max(1.0, abs(t1)):
            out_t = np.append(out_t, t1)
        return out_t
    out_t = as_array(t_eval, (None,), "t_eval", dim="time")
    if out_t.ndim != 1 or np.any(np.diff(out_t) < 0) or out_t[0] < t0 or out_t[-1] > t1:
        raise ArgumentError("t_eval: must be sorted and within t_span")
    return out_t


def _integrate(model, forces, events, y0, bounds, out_t, solver):
    """Integrate segment by segment between ``bounds`` (load switching times), stopping at the
    first event; returns the outputs (times, states, forces: lists of arrays) and the outcome
    ``(status, message, event_time, event_leg, nfev)``."""
    from scipy.integrate import solve_ivp

    ts, ys, Fs = [], [], []
    status, message, event_time, event_leg, nfev = SimulationStatus.COMPLETED, "reached the end of t_span", None, None, 0
    y = y0
    for k in range(len(bounds) - 1):
        a_, b_ = bounds[k], bounds[k + 1]
        rhs = forces.rhs(model, model.active(a_))
        last = k == len(bounds) - 2
        sel = (out_t >= a_) & ((out_t < b_) | (last & (out_t <= b_)))
        sol = solve_ivp(rhs, (a_, b_), y, events=events.functions or None, dense_output=True, **solver)
        nfev += sol.nfev
        if sol.status == -1:
            status, message = SimulationStatus.FAILED, f"integrator failed at t = {sol.t[-1]:.6g} s: {sol.message}"
        elif sol.status == 1:
            status, message, event_time, event_leg, ye = events.located(sol, a_)
        tk = out_t[sel]
        if sol.status != 0:
            tk = tk[tk <= sol.t[-1]]
        if tk.size:
            ts.append(tk)
            ys.append(sol.sol(tk).T)
            Fs.append(forces.at(model, tk, ys[-1]))
        if sol.status != 0:
            if event_time is not None and (not ts or ts[-1][-1] < event_time):
                ts.append(np.array([event_time]))
                ys.append(ye[None])
                Fs.append(_call_forces(forces, model, event_time, ye)[None])
            break
        y = sol.y[:, -1]
    return (ts, ys, Fs), (status, message, event_time, event_leg, nfev)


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
        SI numbers, or six pint Quantities (``[Q(0, "mm"), ..., Q(10, "deg")]``; a pose
        mixes lengths and angles, so one Quantity cannot carry it).
    t_span : (t0, t1), [s]
    initial_velocity : array_like (6,), optional
        Pose rates at t0 (m/s and Euler-angle rates rad/s, as in :class:`~hexadyn.Motion`);
        or give ``initial_twist`` (velocity of O', angular velocity, base components).  Zero
        if neither is given.  Either as SI numbers or six Quantities, like ``initial_pose``;
        a wrong dimension is an :class:`~hexadyn.errors.ArgumentError` naming the argument.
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
    hexapod = as_hexapod(hexapod)
    t0, t1 = (float(v) for v in as_array(t_span, (2,), "t_span", dim="time"))
    if not t1 > t0:
        raise ArgumentError(f"t_span: expected (t0, t1) with t1 > t0, got {_plain(t_span)}")
    interpolation = as_choice(interpolation, "interpolation", ("previous", "linear", "cubic"))
    rtol = as_float(rtol, "rtol", ge=MIN_RTOL)
    atol = as_float(atol, "atol", ge=1e-200)
    max_step = as_float(max_step, "max_step", dim="time", ge=(t1 - t0) / MAX_STEPS, allow_inf=True)
    sample_rate = as_float(sample_rate, "sample_rate", dim="frequency", positive=True)
    max_condition = check_max_condition(max_condition, optional=True)
    if not isinstance(method, str):
        as_instance(method, "method", str, hint="a scipy.integrate.solve_ivp method name such as 'DOP853'")
    g = gravity_vector(gravity)
    timed = _timed(loads)
    model = _Model(hexapod, timed, g)
    y0 = _initial_state(hexapod, initial_pose, initial_velocity, initial_twist)
    max_condition = check_max_condition(max_condition, optional=True)
    _check_start(hexapod, y0, max_condition)
    forces = _leg_force_source(leg_forces, force_times, interpolation, t0, model)
    events = _StopEvents(hexapod, model, y0, max_condition)
    cuts = sorted({t for tl in timed for t in (tl.start, tl.stop) if t0 < t < t1})
    out_t = _output_times(t0, t1, t_eval, sample_rate)
    solver = dict(method=method, rtol=rtol, atol=atol, max_step=max_step)
    try:
        outputs, outcome = _integrate(model, forces, events, y0, [t0, *cuts, t1], out_t, solver)
    except HexadynError:
        raise
    except (ValueError, ArithmeticError) as exc:  # scipy's integrator or its event search gave up
        raise ArgumentError(f"leg_forces: the integration failed ({' '.join(str(exc).split())}); check the "
                            "forces, their units and rtol/atol/max_step") from None
    return _result(model, *outputs, *outcome, method, rtol, atol)


def _result(model, ts, ys, Fs, status, message, event_time, event_leg, nfev, method, rtol, atol):
    time = np.concatenate(ts) if ts else np.empty(0)
    Y = np.concatenate(ys) if ys else np.empty((0, 13))
    F = np.concatenate(Fs) if Fs else np.empty((0, 6))
    return _package(model.hexapod, time, Y, F, status, message, event_time, event_leg, nfev, method, rtol, atol)


def _package(hexapod, time, Y, F, status, message, event_time, event_leg, nfev, method, rtol, atol):
    from .._kernels import rpy_batch as _rpy_batch
    from ._platform_kernels import _outputs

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

