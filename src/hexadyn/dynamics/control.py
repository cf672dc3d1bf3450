"""Tracking control in simulation: leg-space PID with inverse-dynamics feed-forward.

The loop (one control period ``dt`` between consecutive samples of the desired motion):

1. measure the leg lengths ``L`` and rates ``dL/dt`` of the simulated platform, plus white
   Gaussian noise (``length_noise`` [m], ``velocity_noise`` [m/s]);
2. command, per leg, ``F_cmd = F_ff + kp (L_des - L) + kd (dL_des - dL) + ki int(L_des - L)``,
   where the feed-forward ``F_ff`` is ``"full"``: the leg forces of
   :func:`hexadyn.inverse_dynamics` for the desired motion ("computed force"), ``"gravity"``:
   the static forces at the desired pose, or ``"none"``;
3. saturate (:class:`ServoActuator`): ``|F| <= force_limit``, and a linear force-speed envelope for
   ``speed_limit`` (an actuator cannot push further in the direction it already moves at its
   no-load speed: ``F <= F_max (1 - dL/v_max)`` when extending, ``F >= -F_max (1 + dL/v_max)``
   when retracting); the integrator stops while saturated (anti-windup);
4. hold the command for the period; the actuator force follows it with a first-order lag of
   bandwidth ``f_b`` (``tau dF/dt = F_cmd - F``, ``tau = 1 / (2 pi f_b)``, solved exactly);
5. integrate the platform (the right-hand side of :mod:`hexadyn.dynamics.forward`, massless
   legs compiled, leg inertia through :func:`hexadyn.task_space_dynamics`) with classical
   Runge-Kutta, 4th order, ``substeps`` steps per period (one routine: compiled for massless
   legs, run by Python for leg inertia); external loads and timed disturbances act on it (the
   controller knows only ``loads``, for the feed-forward, not ``disturbances``).

The figures of a run: :func:`hexadyn.viz.simulation.plot_tracking`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from os import PathLike
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .inverse import STANDARD_GRAVITY, gravity_vector, inverse_dynamics, leg_forces
from .._arrays import as_float, as_instance, as_int, per_leg
from ..errors import ArgumentError, ArgumentTypeError, ModelError, _plain, optional_import
from ..model.hexapod import Hexapod, as_hexapod
from ..kinematics.inverse import leg_kinematics
from ..model.loads import ExternalLoad
from ..kinematics.motion import AXES, POSE_COLUMNS, Motion
from ._forward_setup import _initial_state, _Model
from .forward import TimedLoad, _package, _timed
from . import _display
from ..model._display import Displayed

__all__ = ["PIDController", "ServoActuator", "TrackingResult", "simulate_tracking", "tracking_study"]


def _per_leg(value, name, unit, dim, allow_none=True, positive=False):
    """A gain or limit per leg (6,), SI: a number, six, or pint Quantities of dimension ``dim``."""
    if value is None:
        if allow_none:
            return None
        raise ModelError(f"{name}: required ({unit})")
    owner, field = name.split(".", 1)
    return per_leg(owner, field, value, unit, positive=positive, nonneg=True, dim=dim)


@dataclass(frozen=True, eq=False)
class PIDController:
    """Leg-space PID on the leg lengths, with optional feed-forward.

    Parameters
    ----------
    kp : float or (6,), [N/m]
    kd : float or (6,), [N s/m]
    ki : float or (6,), [N/(m s)]
        Each a number or six in SI, or a pint Quantity (``Q(20, "N/mm")``); a wrong
        dimension is a :class:`~hexadyn.errors.ModelError` naming the gain.
    feedforward : {"full", "gravity", "none"}
        ``"full"``: inverse dynamics of the desired motion (computed force); ``"gravity"``:
        static leg forces at the desired pose; ``"none"``: PID alone.
    """

    kp: ArrayLike = 2.0e4
    kd: ArrayLike = 300.0
    ki: ArrayLike = 0.0
    feedforward: Literal["full", "gravity", "none"] = "full"

    def __post_init__(self):
        for name, unit, dim in (("kp", "N/m", "stiffness"), ("kd", "N s/m", "damping"), ("ki", "N/(m s)", "integral_gain")):
            object.__setattr__(self, name, _per_leg(getattr(self, name), f"PIDController.{name}", unit, dim, allow_none=False))
        if not (isinstance(self.feedforward, str) and self.feedforward in ("full", "gravity", "none")):
            raise ModelError(f"PIDController.feedforward: expected 'full', 'gravity' or 'none', got {self.feedforward!r}")


@dataclass(frozen=True, eq=False)
class ServoActuator:
    """Servo limits of the simulated actuators: peak force [N], no-load speed [m/s], force bandwidth [Hz] (None: ideal).

    Each may be a pint Quantity (converted to SI; a wrong dimension names the field).
    """

    force_limit: ArrayLike | None = None
    speed_limit: ArrayLike | None = None
    bandwidth: float | None = None

    def __post_init__(self):
        object.__setattr__(self, "force_limit", _per_leg(self.force_limit, "ServoActuator.force_limit", "N", "force", positive=True))
        object.__setattr__(self, "speed_limit", _per_leg(self.speed_limit, "ServoActuator.speed_limit", "m/s", "speed", positive=True))
        if self.speed_limit is not None and self.force_limit is None:
            raise ModelError("ServoActuator.speed_limit: needs force_limit too (the force-speed envelope starts at it)")
        if self.bandwidth is not None:
            bw = as_float(self.bandwidth, "ServoActuator.bandwidth", dim="frequency", error=ModelError, gt=0)
            object.__setattr__(self, "bandwidth", bw)

    @property
    def time_constant(self) -> float:
        """``1 / (2 pi bandwidth)`` [s]; 0 for an ideal actuator."""
        return 0.0 if self.bandwidth is None else 1.0 / (2.0 * np.pi * self.bandwidth)


@dataclass(frozen=True, eq=False, repr=False)
class TrackingResult(Displayed):
    """A simulated tracking run, N samples (the control instants).

    Attributes
    ----------
    time : (N,) [s]; desired_pose, pose : (N, 6) [m, rad]
    desired_lengths, leg_lengths : (N, 6) [m]
    leg_forces : (N, 6) [N]       actuator force at the sample instants
    command : (N, 6) [N]          saturated command held over the following period
    feedforward : (N, 6) [N]
    saturated : (N, 6) bool       the command was clipped
    simulation : ForwardDynamicsResult-like record of the plant (twist, quaternion, ...)
    status : "completed", or "diverged": the closed loop blew up (the plant's state became
        non-finite) and the result stops at the last finite control instant
    message : str                 what happened, in words
    """

    time: np.ndarray
    desired_pose: np.ndarray
    pose: np.ndarray
    desired_lengths: np.ndarray
    leg_lengths: np.ndarray
    leg_forces: np.ndarray
    command: np.ndarray
    feedforward: np.ndarray
    saturated: np.ndarray
    simulation: object
    controller: PIDController
    actuator: ServoActuator
    status: str = "completed"
    message: str = "simulated the whole motion"

    def _summary(self):
        return _display.tracking_summary(self)

    def _leg_table(self):
        return _display.tracking_legs(self)

    def _xarray(self):
        return _display.tracking_xarray(self)

    @cached_property
    def pose_error(self) -> np.ndarray:
        """Actual minus desired pose (N, 6) [m, rad], angles wrapped to (-pi, pi]."""
        e = self.pose - self.desired_pose
        e[:, 3:] = (e[:, 3:] + np.pi) % (2 * np.pi) - np.pi
        return e

    @cached_property
    def length_error(self) -> np.ndarray:
        """Actual minus desired leg lengths (N, 6) [m]."""
        return self.leg_lengths - self.desired_lengths

    def summary(self) -> dict:
        """RMS and peak tracking error per axis and per leg, control effort, saturation time."""
        dt = np.diff(self.time)
        duration = float(self.time[-1] - self.time[0])
        sat_time = (self.saturated[:-1] * dt[:, None]).sum(axis=0)
        axes = {}
        for j, a in enumerate(AXES):
            unit = "m" if j < 3 else "rad"
            axes[a] = {f"rms_error_{unit}": float(np.sqrt(np.mean(self.pose_error[:, j] ** 2))),
                       f"max_error_{unit}": float(np.abs(self.pose_error[:, j]).max())}
        legs = []
        for i in range(6):
            legs.append({
                "leg": i + 1,
                "rms_length_error_m": float(np.sqrt(np.mean(self.length_error[:, i] ** 2))),
                "max_length_error_m": float(np.abs(self.length_error[:, i]).max()),
                "rms_force_N": float(np.sqrt(np.mean(self.leg_forces[:, i] ** 2))),
                "peak_force_N": float(np.abs(self.leg_forces[:, i]).max()),
                "saturation_time_s": float(sat_time[i]),
            })
        return {
            "duration_s": duration,
            "feedforward": self.controller.feedforward,
            "axes": axes,
            "legs": legs,
            "rms_length_error_m": float(np.sqrt(np.mean(self.length_error ** 2))),
            "rms_force_N": float(np.sqrt(np.mean(self.leg_forces ** 2))),
            "saturation_fraction": float(sat_time.max() / duration) if duration > 0 else 0.0,
        }

    def to_dataframe(self):
        """``time_s``, the pose and its error (``error_x_m`` ...), per leg ``length_i_m``,
        ``length_error_i_m``, ``force_i_N``, ``command_i_N``, ``feedforward_i_N``, ``saturated_i``."""
        pd = optional_import("pandas", "to_dataframe()")

        cols = {"time_s": self.time}
        cols.update({name: self.pose[:, j] for j, name in enumerate(POSE_COLUMNS)})
        cols.update({f"error_{name}": self.pose_error[:, j] for j, name in enumerate(POSE_COLUMNS)})
        for stem, data in (("length_{}_m", self.leg_lengths), ("length_error_{}_m", self.length_error),
                           ("force_{}_N", self.leg_forces), ("command_{}_N", self.command),
                           ("feedforward_{}_N", self.feedforward), ("saturated_{}", self.saturated)):
            cols.update({stem.format(i + 1): data[:, i] for i in range(6)})
        return pd.DataFrame(cols)

    def to_csv(self, path: str | PathLike, **kwargs) -> None:
        from .._files import write_dataframe

        write_dataframe(self.to_dataframe(), path, **kwargs)


def simulate_tracking(
    hexapod: Hexapod,
    motion: Motion,
    *,
    controller: PIDController = PIDController(),
    actuator: ServoActuator = ServoActuator(),
    loads: Sequence[ExternalLoad] = (),
    disturbances: Sequence[TimedLoad | ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    length_noise: float = 0.0,
    velocity_noise: float = 0.0,
    seed: int | None = 0,
    substeps: int = 4,
    initial_pose: ArrayLike | None = None,
) -> TrackingResult:
    """Simulate a leg-space PID (plus feed-forward) tracking ``motion`` (see the module notes).

    Parameters
    ----------
    hexapod : Hexapod
    motion : Motion
        Desired motion; the controller runs at its sample instants (a uniform grid, e.g.
        ``sample_rate=1000`` for a 1 kHz controller).
    controller : PIDController
    actuator : ServoActuator
    loads : sequence of ExternalLoad
        Known constant loads: they act on the platform and enter the feed-forward.
    disturbances : sequence of TimedLoad or ExternalLoad
        Unknown loads acting on the platform only (switched at control instants).
    gravity : float or (3,), [m/s^2]
    length_noise, velocity_noise : float, [m], [m/s]
        Standard deviations of the measurement noise.
    seed : int or None
        Seed of the noise generator.
    substeps : int
        Runge-Kutta steps per control period.
    initial_pose : (6,), [m, rad], optional
        Initial pose of the platform (at rest then), SI numbers or six pint Quantities;
        default: the desired pose and velocity at the first sample (no initial error).

    Returns
    -------
    TrackingResult
        Up to the last control instant whose plant state is finite: if the closed loop
        diverges (gains too high for the substeps, an unstable servo model), the result
        stops there with ``status = "diverged"`` and says when.
    """
    from ._platform_kernels import _legs_state, _rk4_period  # numba loads here, not at import

    hexapod = as_hexapod(hexapod)
    as_instance(controller, "controller", PIDController, error=ModelError)
    as_instance(actuator, "actuator", ServoActuator, error=ModelError)
    if seed is not None:
        seed = as_int(seed, "seed", ge=0)
    substeps, length_noise, velocity_noise = _check_tracking(motion, substeps, length_noise, velocity_noise)
    g = gravity_vector(gravity)
    loads = tuple(loads)
    timed = tuple(TimedLoad(ld) for ld in loads) + _timed(disturbances)
    model = _Model(hexapod, timed, g)
    kin = leg_kinematics(hexapod, motion)
    n = motion.n_samples
    ff = _feedforward(hexapod, motion, controller.feedforward, loads, g)
    if initial_pose is None:
        y = _initial_state(hexapod, motion.pose[0], motion.pose_rate[0], None)
    else:
        y = _initial_state(hexapod, initial_pose, None, None)  # six Quantities or SI numbers
    rng = np.random.default_rng(seed)
    noise_L = rng.normal(0.0, 1.0, (n, 6)) * length_noise if length_noise else np.zeros((n, 6))
    noise_V = rng.normal(0.0, 1.0, (n, 6)) * velocity_noise if velocity_noise else np.zeros((n, 6))
    kp, kd, ki = controller.kp, controller.kd, controller.ki
    tau = actuator.time_constant
    Y = np.empty((n, 13))
    Fact = np.empty((n, 6))
    Cmd = np.empty((n, 6))
    Sat = np.zeros((n, 6), dtype=bool)
    integral = np.zeros(6)
    R, J, L, Ld = np.empty((3, 3)), np.empty((6, 6)), np.empty(6), np.empty(6)
    F = ff[0].copy() if tau > 0 else np.zeros(6)  # the actuator starts at the first feed-forward
    if actuator.force_limit is not None:
        F = np.clip(F, -actuator.force_limit, actuator.force_limit)
    t = motion.time
    status, message = "completed", "simulated the whole motion"
    for k in range(n):
        Y[k] = y
        _legs_state(y, model.a, model.b, R, L, Ld, J)
        e = kin.lengths[k] - (L + noise_L[k])
        ed = kin.velocities[k] - (Ld + noise_V[k])
        cmd, sat = _saturate(actuator, ff[k] + kp * e + kd * ed + ki * integral, Ld + noise_V[k])
        Cmd[k] = cmd
        Sat[k] = sat
        if tau == 0:
            F = cmd.copy()
        Fact[k] = F
        if k == n - 1:
            break
        dt = t[k + 1] - t[k]
        integral = integral + np.where(sat, 0.0, e) * dt
        active = model.active(t[k])
        # one RK4 for both: compiled for massless legs, run by Python for leg inertia
        rk4, plant = (_rk4_period, None) if model.massless else (_rk4_period.py_func, model)
        y, F = rk4(y, cmd, F, tau, dt, substeps, model.a, model.b, model.mass, model.cb, model.Ib, model.Ibinv,
                   model.g, model.lf, model.lm, model.lp, model.lplat, active, plant)
        if not (np.abs(y).max() < 1e150 and np.isfinite(F).all()):  # (beyond, squares overflow; NaN fails too)
            status = "diverged"
            message = (f"the closed loop diverged between t = {t[k]:.6g} s and {t[k + 1]:.6g} s (the plant's state "
                       f"overflowed): the result stops at sample {k} of {n}; lower the gains, raise the "
                       f"substeps or check the servo model")
            n = k + 1
            break
    t = t[:n].copy()
    sim = _package(hexapod, t, Y[:n], Fact[:n], None, "", None, None, n * substeps * 4, "RK4", 0.0, 0.0)
    return TrackingResult(t, motion.pose[:n].copy(), sim.pose, kin.lengths[:n].copy(), sim.leg_lengths, Fact[:n],
                          Cmd[:n], np.asarray(ff)[:n].copy(), Sat[:n], sim, controller, actuator, status, message)


def _check_tracking(motion, substeps, length_noise, velocity_noise) -> int:
    """The arguments of :func:`simulate_tracking` checked: ``(substeps, length_noise, velocity_noise)``."""
    if not isinstance(motion, Motion):
        raise ArgumentTypeError(f"motion: expected a hexadyn.Motion, got {type(motion).__name__}")
    if motion.n_samples < 2:
        raise ArgumentError("motion: needs at least 2 samples (the control instants)")
    substeps = as_int(substeps, "substeps", ge=1, le=MAX_SUBSTEPS)
    length_noise = as_float(length_noise, "length_noise", dim="length", ge=0)
    velocity_noise = as_float(velocity_noise, "velocity_noise", dim="speed", ge=0)
    return substeps, length_noise, velocity_noise


#: Most Runge-Kutta steps per control period (each costs a few microseconds per sample).
MAX_SUBSTEPS = 10_000


def _feedforward(hexapod, motion, mode, loads, g) -> np.ndarray:
    """The feed-forward leg forces (N, 6) [N] of ``mode`` ("full", "gravity", "none")."""
    if mode == "full":
        return inverse_dynamics(hexapod, motion, loads=loads, gravity=g).leg_forces
    if mode == "gravity":
        return leg_forces(hexapod, motion.pose, loads=loads, gravity=g)
    return np.zeros((motion.n_samples, 6))


def _saturate(actuator: ServoActuator, cmd: np.ndarray, speed: np.ndarray):
    """The command (6,) [N] clipped to the actuator's force-speed envelope at the measured leg
    ``speed`` (6,) [m/s], and which legs were clipped (6,) bool."""
    fmax, vmax = actuator.force_limit, actuator.speed_limit
    if fmax is None:
        return cmd, np.zeros(6, dtype=bool)
    hi = fmax.copy()
    lo = -fmax.copy()
    if vmax is not None:
        hi = fmax * np.clip(1.0 - speed / vmax, 0.0, 1.0)
        lo = -fmax * np.clip(1.0 + speed / vmax, 0.0, 1.0)
    sat = (cmd > hi) | (cmd < lo)
    return np.clip(cmd, lo, hi), sat


def tracking_study(
    hexapod: Hexapod | None = None,
    *,
    controller: PIDController = PIDController(),
    actuator: ServoActuator = ServoActuator(force_limit=200.0, speed_limit=1.0, bandwidth=50.0),
    cases: Sequence[tuple[str, float, float]] = (("surge", 0.090, 0.5), ("surge", 0.090, 1.0),
                                                  ("yaw", float(np.deg2rad(30.0)), 0.5),
                                                  ("yaw", float(np.deg2rad(30.0)), 1.0)),
    periods: float = 3.0,
    sample_rate: float = 1000.0,
    length_noise: float = 1e-5,
    gravity: float | ArrayLike = STANDARD_GRAVITY,
):
    """The paper's surge (90 mm) and yaw (30 deg) at 0.5 and 1 Hz: PID alone, PID plus
    gravity compensation, PID plus full feed-forward.

    Returns a :class:`pandas.DataFrame`, one row per case and feed-forward, with the RMS and
    peak error of the moving axis, the RMS leg-length error, the RMS force, the saturation
    fraction and ``error_ratio`` = RMS length error / that of PID alone.
    """
    pd = optional_import("pandas", "the tracking comparison table")

    from ..kinematics.motion import Sinusoid, axis_index
    from ..model.presets import tanaka2015

    hexapod = tanaka2015() if hexapod is None else hexapod
    rows = []
    for axis, amplitude, freq in cases:
        motion = Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, freq)}, duration=periods / freq,
                                   sample_rate=sample_rate)
        j = axis_index(axis)
        unit = "m" if j < 3 else "rad"
        base = None
        for ffmode in ("none", "gravity", "full"):
            ctl = PIDController(controller.kp, controller.kd, controller.ki, ffmode)
            res = simulate_tracking(hexapod, motion, controller=ctl, actuator=actuator, gravity=gravity,
                                    length_noise=length_noise)
            s = res.summary()
            rms_len = s["rms_length_error_m"]
            base = rms_len if base is None else base
            rows.append({
                "axis": axis, "frequency_Hz": freq, "amplitude": amplitude, "feedforward": ffmode,
                f"rms_axis_error_{unit}": s["axes"][AXES[j]][f"rms_error_{unit}"],
                f"max_axis_error_{unit}": s["axes"][AXES[j]][f"max_error_{unit}"],
                "rms_length_error_m": rms_len, "rms_force_N": s["rms_force_N"],
                "saturation_fraction": s["saturation_fraction"], "error_ratio": rms_len / base,
            })
    return pd.DataFrame(rows)
