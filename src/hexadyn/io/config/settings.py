"""What a loaded config gives: :class:`Config`, :class:`DesignSettings`, :class:`SimulationSettings`.

Plain frozen dataclasses of library objects in SI, built by :mod:`.build` and
:mod:`.simulation` from a validated :class:`~.schema.ConfigSpec`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np

from ..._arrays import check_memory
from ...errors import MemoryBudgetError
from ...kinematics.motion import MOTION_BYTES_PER_SAMPLE
from .errors import ConfigError
from .schema import _AXIS_KEYS, ConfigSpec

_AXES = ("x", "y", "z", "roll", "pitch", "yaw")
_SI = {"length": "m", "angle": "rad"}

__all__ = ["Config", "DesignSettings", "SimulationSettings"]


@dataclass(frozen=True, eq=False)
class Config:
    """A validated config: library objects in SI, plus where they came from.

    Attributes
    ----------
    path : Path or None
    hexapod : Hexapod
        Including payloads.
    motion : Motion or None
        None if the file has no ``[motion]`` table.
    loads : tuple of ExternalLoad
    gravity : ndarray, shape (3,), [m/s^2]
    max_condition : float
    spec : ConfigSpec
        The validated file contents (SI floats).
    design : DesignSettings
        The ``[design]`` table.
    simulation : SimulationSettings or None
        The ``[simulation]`` table (``hexadyn simulate``); None if absent.
    """

    path: Path | None
    hexapod: Any
    _motion: Any  # a Motion, None, or a _SinusoidalMotion built on first use
    loads: tuple
    gravity: np.ndarray
    max_condition: float
    spec: ConfigSpec = field(repr=False)
    design: Any = field(default=None, repr=False)
    simulation: Any = field(default=None, repr=False)
    source: str = field(default="", repr=False)

    def explain_pose(self, pose) -> str:
        """Which ``[motion]`` keys drive ``pose`` (6,) away from the neutral pose, with their values.

        For a refused pose: ``"driven by motion.z: amplitude = '300 mm', frequency = '1 Hz'"``, and
        for a bare number read as SI that is implausibly large, the hint ``"motion.x.amplitude =
        90 is read as 90 m; did you mean '90 mm'?"``.  Empty if there is no [motion].
        """
        m = self.spec.motion
        if m is None:
            return ""
        if m.file is not None:
            return f"the poses come from motion.file = {m.file!r}; check its values and the units of its columns"
        import tomllib

        try:
            raw = tomllib.loads(self.source).get("motion", {}) if self.source else {}
        except tomllib.TOMLDecodeError:
            raw = {}
        units = (self.spec.units.model_dump() if self.spec.units is not None else {})
        moved = {j for j in range(6) if abs(pose[j] - self.hexapod.neutral_pose[j]) > 1e-12}
        parts, hints = [], []
        for key, axis in _AXIS_KEYS.items():
            terms = getattr(m, key) or ()
            if not terms or _AXES.index(axis) not in moved:
                continue
            written = raw.get(key, {})
            written = written if isinstance(written, list) else [written]
            dim = "length" if axis in ("x", "y", "z") else "angle"
            for k, term in enumerate(terms):
                w = written[k] if k < len(written) and isinstance(written[k], dict) else {}
                at = f"motion.{key}" + (f"[{k}]" if len(terms) > 1 else "")
                shown = [f"{name} = {w[name]!r}" if name in w else f"{name} = {getattr(term, name):.6g} {_SI[dim]}"
                         for name in ("amplitude", "offset") if name in w or getattr(term, name)]
                parts.append(f"{at}: " + ", ".join(shown + [f"frequency = {w.get('frequency', term.frequency)!r}"]))
                for name in ("amplitude", "offset"):
                    value = w.get(name)
                    if isinstance(value, (int, float)) and not isinstance(value, bool) and units.get(dim) is None:
                        big = abs(value) >= 1.0 if dim == "length" else abs(value) > 2 * math.pi
                        if big:
                            hints.append(f"{at}.{name} = {value:g} is read as {value:g} {_SI[dim]}; "
                                         f"did you mean '{value:g} {'mm' if dim == 'length' else 'deg'}'?")
        text = ("driven by " + "; ".join(parts)) if parts else ""
        return "; ".join([t for t in [text, *hints] if t])

    @property
    def motion(self):
        """The :class:`~hexadyn.Motion` (None without ``[motion]``); a sinusoidal motion is built
        on first use, so that ``hexadyn check`` can stream it in chunks instead."""
        m = self._motion
        if isinstance(m, _SinusoidalMotion):
            m = m.build()
            object.__setattr__(self, "_motion", m)
        return m

    @property
    def motion_samples(self) -> int:
        """Number of samples of the motion (0 without one), without building it."""
        m = self._motion
        if m is None:
            return 0
        return m.n if isinstance(m, _SinusoidalMotion) else m.n_samples

    @property
    def continuous_motion(self):
        """The motion as an :class:`~hexadyn.dynamics.inverse.Analysis` needs it (evaluable at
        any time of its span, with its sample grid's span and step), without building all its
        samples where it can: a sinusoidal motion without loads given per sample."""
        m = self._motion
        if isinstance(m, _SinusoidalMotion) and all(ld.samples == 1 for ld in self.loads):
            return m
        return self.motion

    def motion_slice(self, start: int, stop: int):
        """Samples ``start:stop`` of the motion as a Motion, built alone for a sinusoidal one."""
        m = self._motion
        return m.build(start, stop) if isinstance(m, _SinusoidalMotion) else m[start:stop]

    def motion_chunks(self, size: int):
        """The motion in consecutive pieces of at most ``size`` samples (Motion objects whose
        samples are those of :attr:`motion`), built one at a time for a sinusoidal motion."""
        m = self._motion
        if isinstance(m, _SinusoidalMotion):
            for start in range(0, m.n, size):
                yield m.build(start, min(start + size, m.n))
            return
        for start in range(0, m.n_samples, size):
            yield m[start:start + size]

    def describe_motion(self) -> str:
        """One line saying what the motion is."""
        m = self.spec.motion
        if m is None:
            return "none"
        if m.file is not None:
            return f"sampled poses from {m.file} ({self.motion_samples} samples, {m.method} spline)"
        parts = []
        for key in _AXIS_KEYS:
            for term in getattr(m, key) or ():
                angular = _AXIS_KEYS[key] in ("roll", "pitch", "yaw")
                amp = f"{np.rad2deg(term.amplitude):.6g} deg" if angular else f"{term.amplitude * 1e3:.6g} mm"
                parts.append(f"{key} {amp} at {term.frequency:.6g} Hz")
        return (f"{' + '.join(parts)}; {m.duration:.6g} s at {m.sample_rate:.6g} Hz "
                f"({self.motion_samples} samples)" + (f", fade-in {m.fade_in:.6g} s" if m.fade_in else ""))


@dataclass(frozen=True, eq=False)
class _SinusoidalMotion:
    """What a sinusoidal ``[motion]`` needs to build itself, whole or a slice of its samples."""

    neutral: np.ndarray
    components: dict
    sample_rate: float
    n: int
    fade_in: float
    #: ``FILE: motion (line N): ``, where a refusal to build the motion points.
    located: str = ""

    def check_memory(self, count: int) -> None:
        """Refuse (a :class:`ConfigError` located at [motion]) to build ``count`` samples at
        once past the memory budget."""
        try:
            check_memory(count * MOTION_BYTES_PER_SAMPLE,
                         f"{count:.3g} samples (motion.duration = {(self.n - 1) / self.sample_rate:g} s, "
                         f"motion.sample_rate = {self.sample_rate:g} Hz) at once",
                         "lower motion.sample_rate or motion.duration (hexadyn run and check stream the motion "
                         "in chunks: their memory does not grow with it)")
        except MemoryBudgetError as exc:
            raise ConfigError(self.located + str(exc)) from None

    @property
    def time(self) -> np.ndarray:
        """The sample times ``0, 1/sample_rate, ...`` [s] (what the whole motion has; 8 bytes a
        sample, built on each read: streamed code reads slices, :meth:`build`)."""
        t = np.arange(self.n, dtype=float)  # the same values as np.arange(n) / rate, without an int copy
        t /= self.sample_rate
        return t

    def build(self, start: int = 0, stop: int | None = None):
        from ...kinematics.motion import Motion

        stop = self.n if stop is None else stop
        self.check_memory(stop - start)
        t = np.arange(start, stop) / self.sample_rate
        return Motion.sinusoidal(self.neutral, self.components, time=t, fade_in=self.fade_in)

    # what an Analysis and the sampling checks read of a motion, without its samples
    is_continuous = True

    @property
    def n_samples(self) -> int:
        return self.n

    @property
    def span(self) -> tuple[float, float]:
        return 0.0, (self.n - 1) / self.sample_rate

    @property
    def max_step(self) -> float:
        return 1.0 / self.sample_rate if self.n > 1 else 0.0

    @cached_property
    def max_frequency(self) -> float:
        return self.build(0, 1).max_frequency

    def at(self, time):
        """The motion at any times of its span, as a :class:`~hexadyn.Motion` (see Motion.at)."""
        from ...kinematics.motion import Motion

        ends = np.unique([0.0, self.span[1]])
        return Motion.sinusoidal(self.neutral, self.components, time=ends, fade_in=self.fade_in).at(time)


@dataclass(frozen=True, eq=False)
class DesignSettings:
    """The ``[design]`` table as library objects: what the design analyses take (SI).

    ``limits`` (ActuatorLimits: stroke, speed, force; from ``[design]``, else
    ``[actuator.limits]``), ``joints`` (JointLimits), ``clearance`` [m], ``max_condition``
    (scaled; None: unchecked), ``frequencies`` [Hz] and ``axes`` of the envelope,
    ``workspace_samples``, ``orientation`` (3,) [rad] of the workspace.
    """

    limits: Any
    joints: Any
    clearance: float
    max_condition: float | None
    frequencies: tuple
    axes: tuple
    workspace_samples: int
    orientation: tuple

    def options(self) -> dict:
        """Keyword arguments common to the design analyses: joints, clearance, max_condition."""
        return {"joints": self.joints, "clearance": self.clearance, "max_condition": self.max_condition}


@dataclass(frozen=True, eq=False)
class SimulationSettings:
    """The ``[simulation]`` table as library objects (SI), for ``hexadyn simulate``.

    ``kind`` is ``"tracking"`` (:func:`hexadyn.simulate_tracking` of the config's motion) or
    ``"forward"`` (:func:`hexadyn.forward_dynamics`).  Tracking: ``controller``
    (PIDController), ``servo`` (ServoActuator), ``disturbances`` (TimedLoad),
    ``length_noise`` [m], ``velocity_noise`` [m/s], ``seed``, ``substeps``.  Forward:
    ``t_span`` (t0, t1) [s], ``sample_rate`` [Hz] (None: the motion's samples),
    ``leg_forces`` ("inverse_dynamics", (6,) or (M, 6) [N]) with ``force_times`` (M,) [s],
    ``interpolation``, ``initial_velocity`` (6,) or None, ``method``, ``rtol``, ``atol``,
    ``max_step``.  Both: ``initial_offset`` (6,) [m, rad] added to the start pose (the
    motion's first pose, else the neutral pose), or None.
    """

    kind: str
    initial_offset: tuple | None = None
    controller: Any = None
    servo: Any = None
    disturbances: tuple = ()
    length_noise: float = 0.0
    velocity_noise: float = 0.0
    seed: int | None = 0
    substeps: int = 4
    t_span: tuple | None = None
    sample_rate: float | None = None
    leg_forces: Any = None
    force_times: Any = None
    interpolation: str = "cubic"
    initial_velocity: tuple | None = None
    method: str = "DOP853"
    rtol: float = 1e-8
    atol: float = 1e-10
    max_step: float = math.inf

    def tracking_options(self) -> dict:
        """Keyword arguments of :func:`hexadyn.simulate_tracking` set by the table (not loads, gravity)."""
        return {"controller": self.controller, "actuator": self.servo, "disturbances": self.disturbances,
                "length_noise": self.length_noise, "velocity_noise": self.velocity_noise, "seed": self.seed,
                "substeps": self.substeps}
