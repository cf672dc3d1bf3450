"""What a loaded config gives: :class:`Config`, :class:`DesignSettings`, :class:`SimulationSettings`.

Plain frozen dataclasses of library objects in SI, built by :mod:`.build` and
:mod:`.simulation` from a validated :class:`~.schema.ConfigSpec`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .schema import _AXIS_KEYS, ConfigSpec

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

    @property
    def time(self) -> np.ndarray:
        """The sample times ``0, 1/sample_rate, ...`` [s] (what the whole motion has)."""
        return np.arange(self.n) / self.sample_rate

    def build(self, start: int = 0, stop: int | None = None):
        from ...kinematics.motion import Motion

        stop = self.n if stop is None else stop
        t = np.arange(start, stop) / self.sample_rate
        return Motion.sinusoidal(self.neutral, self.components, time=t, fade_in=self.fade_in)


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
