"""Building the ``[simulation]`` table (``hexadyn simulate``): tracking or forward settings.

``kind = "tracking"`` gives the controller, servo and disturbances of
:func:`hexadyn.simulate_tracking`; ``kind = "forward"`` the integrator, time span and leg
forces of :func:`hexadyn.forward_dynamics`.  Keys of the other kind are refused.
"""

from __future__ import annotations

import difflib
import math

import numpy as np

from ...errors import HexadynError
from .columns import _read_columns
from .errors import ConfigError, _located, _strip_owner, _wrap
from .schema import _FORWARD_KEYS, _SIM_METHODS, _TRACKING_KEYS, ControllerSpec, ServoSpec, SimulationSpec
from .settings import SimulationSettings


def _build_simulation(s: SimulationSpec | None, motion, loads, where, lines, base) -> SimulationSettings | None:
    """The :class:`SimulationSettings` of the ``[simulation]`` table, or None without one."""
    if s is None:
        return None

    def fail(key, msg):
        return ConfigError(_located(where, key, lines, msg))

    other = _FORWARD_KEYS if s.kind == "tracking" else _TRACKING_KEYS
    for key in other:
        if key in s.model_fields_set:
            raise fail(f"simulation.{key}", f"only used with kind = {'forward' if s.kind == 'tracking' else 'tracking'!r}; "
                                            f"this is kind = {s.kind!r}")
    varying = [k for k, ld in enumerate(loads) if ld.samples != 1]
    if varying:
        raise fail(f"load[{varying[0]}].file", "a simulation takes constant loads only; use [[simulation.disturbance]] "
                                              "for a load switched on and off")
    if motion is None and (s.kind == "tracking" or s.leg_forces in (None, "inverse_dynamics") and s.leg_forces_file is None):
        need = "the desired motion" if s.kind == "tracking" else "leg_forces = \"inverse_dynamics\" (the default)"
        raise ConfigError(f"{where}: motion: missing; [simulation] kind = {s.kind!r} needs a [motion] table ({need})")
    if s.kind == "tracking":
        return _build_tracking(s, where, lines, fail)
    return _build_forward(s, motion, where, lines, base, fail)


def _build_tracking(s: SimulationSpec, where, lines, fail) -> SimulationSettings:
    """kind = "tracking": PID controller, servo, timed disturbances, sensor noise."""
    from ...dynamics.control import PIDController, ServoActuator

    ctl = s.controller or ControllerSpec()
    try:
        controller = PIDController(ctl.kp, ctl.kd, ctl.ki, ctl.feedforward)
    except HexadynError as exc:
        raise _wrap(where, lines, "simulation.controller", _strip_owner(exc, "PIDController")) from None
    sv = s.servo or ServoSpec()
    try:
        servo = ServoActuator(sv.force_limit, sv.speed_limit, sv.bandwidth)
    except HexadynError as exc:
        raise _wrap(where, lines, "simulation.servo", _strip_owner(exc, "ServoActuator")) from None
    for key in ("length_noise", "velocity_noise"):
        if getattr(s, key) < 0:
            raise fail(f"simulation.{key}", f"must be >= 0, got {getattr(s, key)!r}")
    if s.substeps < 1:
        raise fail("simulation.substeps", f"must be >= 1, got {s.substeps}")
    return SimulationSettings(kind="tracking", initial_offset=s.initial_offset, controller=controller, servo=servo,
                              disturbances=_disturbances(s, where, lines, fail), length_noise=s.length_noise,
                              velocity_noise=s.velocity_noise, seed=s.seed, substeps=s.substeps)


def _disturbances(s: SimulationSpec, where, lines, fail) -> tuple:
    """The ``[[simulation.disturbance]]`` tables as TimedLoads."""
    from ...dynamics.forward import TimedLoad
    from ...model.loads import ExternalLoad

    out = []
    for k, d in enumerate(s.disturbance):
        key = f"simulation.disturbance[{k}]"
        if d.force is None and d.moment is None:
            raise fail(key, "give force and/or moment")
        stop = math.inf if d.stop is None else d.stop
        if not stop > d.start:
            raise fail(f"{key}.stop", f"must come after start ({d.start:.6g} s), got {stop:.6g} s")
        try:
            ld = ExternalLoad(force=d.force or (0.0, 0.0, 0.0), moment=d.moment or (0.0, 0.0, 0.0),
                              point=d.point, frame=d.frame, name=d.name)
            out.append(TimedLoad(ld, start=d.start, stop=stop))
        except HexadynError as exc:
            raise _wrap(where, lines, key, exc) from None
    return tuple(out)


def _build_forward(s: SimulationSpec, motion, where, lines, base, fail) -> SimulationSettings:
    """kind = "forward": integrator, leg forces and the time span they cover."""
    method = {m.lower(): m for m in _SIM_METHODS}.get(s.method.lower())
    if method is None:
        close = difflib.get_close_matches(s.method, _SIM_METHODS, n=1)
        raise fail("simulation.method", f"unknown integrator {s.method!r}; {f'did you mean {close[0]!r}? ' if close else ''}"
                                        f"valid: {', '.join(_SIM_METHODS)}")
    for key in ("rtol", "atol", "max_step", "sample_rate"):
        v = getattr(s, key)
        if v is not None and not v > 0:
            raise fail(f"simulation.{key}", f"must be > 0, got {v!r}")
    if s.leg_forces is not None and s.leg_forces_file is not None:
        raise fail("simulation.leg_forces", "give leg_forces or leg_forces_file, not both")
    if s.units is not None and s.leg_forces_file is None:
        raise fail("simulation.units", "only used with leg_forces_file")
    if s.t_span is not None and s.duration is not None:
        raise fail("simulation.duration", "give t_span or duration, not both")
    forces, force_times, span = _leg_forces(s, motion, where, lines, base, fail)
    t_span = _time_span(s, span, fail)
    if isinstance(forces, str) and (t_span[0] < motion.time[0] - 1e-12 or t_span[1] > motion.time[-1] + 1e-9):
        raise fail("simulation.t_span" if s.t_span is not None else "simulation.duration",
                   f"leg_forces = \"inverse_dynamics\" covers the motion's t = {motion.time[0]:.6g}..{motion.time[-1]:.6g} s, "
                   f"not {t_span[0]:.6g}..{t_span[1]:.6g} s")
    return SimulationSettings(kind="forward", initial_offset=s.initial_offset, t_span=t_span, sample_rate=s.sample_rate,
                              leg_forces=forces, force_times=force_times, interpolation=s.interpolation,
                              initial_velocity=s.initial_velocity, method=method, rtol=s.rtol, atol=s.atol,
                              max_step=math.inf if s.max_step is None else s.max_step)


def _leg_forces(s: SimulationSpec, motion, where, lines, base, fail):
    """(forces, force_times, span): from leg_forces_file, "inverse_dynamics" or constant forces.

    ``span`` (t0, t1) [s] is what the forces cover (None: constant forces without a motion).
    """
    if s.leg_forces_file is not None:
        dims = {"time": "time", **{f"f{i}": "force" for i in range(1, 7)}}
        key = "simulation.leg_forces_file"
        cols = _read_columns(s.leg_forces_file, s.units, dims, where, lines, "simulation", base, key=key,
                             required=tuple(dims), expected="time_s, f1_N, ..., f6_N")
        force_times = cols["time"]
        if force_times.size < 2 or np.any(np.diff(force_times) <= 0):
            raise fail(key, f"{s.leg_forces_file}: time column must be strictly increasing, with at least 2 rows")
        forces = np.column_stack([cols[f"f{i}"] for i in range(1, 7)])
        return forces, force_times, (float(force_times[0]), float(force_times[-1]))
    if s.leg_forces is None or s.leg_forces == "inverse_dynamics":
        return "inverse_dynamics", None, (float(motion.time[0]), float(motion.time[-1]))
    span = (float(motion.time[0]), float(motion.time[-1])) if motion is not None else None
    return np.array(s.leg_forces, dtype=float), None, span


def _time_span(s: SimulationSpec, span, fail) -> tuple:
    """(t0, t1) [s] of a forward simulation: t_span, else duration from the start of ``span``, else ``span``."""
    if s.t_span is not None:
        t_span = tuple(s.t_span)
        if not t_span[1] > t_span[0]:
            raise fail("simulation.t_span", f"t1 must come after t0, got [{t_span[0]:.6g}, {t_span[1]:.6g}] s")
        return t_span
    if s.duration is not None:
        if not s.duration > 0:
            raise fail("simulation.duration", f"must be > 0, got {s.duration!r}")
        return ((span or (0.0, 0.0))[0], (span or (0.0, 0.0))[0] + s.duration)
    if span is not None:
        return span
    raise fail("simulation", "give duration (or t_span): constant leg forces and no [motion] give no end time")
