"""What a report shows: its sections, the extra per-leg series, the pose axes and the frames.

:class:`ReportSection` is one analysed motion; :class:`LegSeries` one extra per-leg time
series (pressures, flows, motor torques, ...), found on the result's actuator model
(:data:`OPTIONAL_SERIES`, :func:`actuator_series`) or given by the caller.  The pose axes'
display (label, SI-to-display factor, unit), :func:`moved_axes` and :func:`frame_indices`
(the samples the 3D animation shows) are shared by the figures, the tables and the page.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...errors import ArgumentError

__all__ = ["LegSeries", "OPTIONAL_SERIES", "actuator_series", "ReportSection", "frame_indices", "moved_axes",
           "sampling_notice"]

#: Display of the pose axes: (label, SI-to-display factor, unit).
_AXIS_DISPLAY = {
    "x": ("Surge x", 1e3, "mm"),
    "y": ("Sway y", 1e3, "mm"),
    "z": ("Heave z", 1e3, "mm"),
    "roll": ("Roll \u03c6", float(np.degrees(1.0)), "deg"),
    "pitch": ("Pitch \u03b8", float(np.degrees(1.0)), "deg"),
    "yaw": ("Yaw \u03c8", float(np.degrees(1.0)), "deg"),
}
_AXES = tuple(_AXIS_DISPLAY)


@dataclass(frozen=True, eq=False)
class LegSeries:
    """One extra per-leg time series to plot (pressures, flows, motor torques, ...).

    Parameters
    ----------
    key : str
        Identifier (``"pressure"``).
    label : str
        Axis label without unit (``"Pressure"``).
    unit : str
        Display unit (``"bar"``).
    values : array_like, shape (N, 6)
        In SI, one column per leg, at the result's time samples.
    scale : float
        SI-to-display factor (1e-5 for Pa -> bar).
    limit : float or array_like, shape (6,), optional
        Largest allowed absolute value, SI; the summary table shows the margin.
    total_limit : float, optional
        Largest allowed sum over the six legs at any instant, SI (a pump's total flow); the
        summary table states the peak total and its margin.
    source : str, optional
        The :class:`~hexadyn.dynamics.actuation.ActuatorResult` attribute ``values`` are
        (set by :func:`actuator_series`): the summary table then takes its peaks from the
        result's continuous-time summary (:class:`~hexadyn.dynamics.summary.LegSummary`).
        None: a series known at its samples only, whose peaks the table labels "at the
        samples".
    """

    key: str
    label: str
    unit: str
    values: np.ndarray
    scale: float = 1.0
    limit: float | np.ndarray | None = None
    total_limit: float | None = None
    source: str | None = None

    def __post_init__(self):
        arr = np.asarray(self.values, dtype=np.float64)
        if arr.ndim != 2 or arr.shape[1] != 6:
            raise ArgumentError(f"LegSeries {self.key!r}: values must have shape (N, 6), got {arr.shape}")
        object.__setattr__(self, "values", arr)


#: Series of an actuator model drawn automatically when present (``result.actuation``, see
#: :mod:`hexadyn.model.actuators`): (attribute, key, label, display unit, SI-to-display factor,
#: name of the matching per-leg ``ActuatorLimits`` field or None).  The flow rating is a total
#: over the six legs (:data:`TOTAL_LIMITS`).
OPTIONAL_SERIES = (
    ("force", "actuator_force", "Actuator force (with friction)", "N", 1.0, "force"),
    ("pressure", "pressure", "Pressure", "bar", 1e-5, "pressure"),
    ("flow", "flow", "Flow", "L/min", 6e4, None),
    ("motor_torque", "motor_torque", "Motor torque", "N m", 1.0, "torque"),
    ("motor_speed", "motor_speed", "Motor speed", "rpm", 60.0 / (2 * np.pi), "motor_speed"),
)


#: Series whose ``ActuatorLimits`` rating bounds the six legs' sum: key -> limit field.
TOTAL_LIMITS = {"flow": "flow"}


def actuator_series(result) -> list[LegSeries]:
    """The actuator model's per-leg series of ``result`` (none without a model)."""
    act = getattr(result, "actuation", None)
    if act is None:
        return []
    limits = getattr(act, "limits", None)
    out = []
    for attr, key, label, unit, scale, limit in OPTIONAL_SERIES:
        values = getattr(act, attr, None)
        if values is not None:
            lim = None if limits is None or limit is None else getattr(limits, limit, None)
            total = None if limits is None or key not in TOTAL_LIMITS else getattr(limits, TOTAL_LIMITS[key], None)
            out.append(LegSeries(key, label, unit, values, scale, lim, total, source=attr))
    return out


@dataclass(frozen=True, eq=False)
class ReportSection:
    """One analysed motion in a report.

    Parameters
    ----------
    title : str
    result : InverseDynamicsResult
    axes : tuple of str
        Pose axes moved by sinusoids ("x", ..., "yaw"): each gets the paper-style plots of
        stretch and force against it.
    description : str
        What the motion is (one line).
    extra_series : tuple of LegSeries
        Further per-leg series (added to those found on the result, see
        :data:`OPTIONAL_SERIES`).
    warnings : tuple of str
        What the reader must know about this analysis, shown at the top of the section (a
        grid too coarse for its motion is found on the result itself: see
        :meth:`notices`).
    """

    title: str
    result: object
    axes: tuple[str, ...] = ()
    description: str = ""
    extra_series: tuple[LegSeries, ...] = field(default_factory=tuple)
    warnings: tuple[str, ...] = field(default_factory=tuple)

    def series(self) -> list[LegSeries]:
        """Every extra series: those found on the result, then ``extra_series``."""
        return actuator_series(self.result) + list(self.extra_series)

    def notices(self) -> list[str]:
        """``warnings``, and that the result's sample grid cannot show its motion if so
        (:func:`~hexadyn.kinematics.sampling.undersampling_message`), each once."""
        from ...kinematics.sampling import undersampling_message

        out = list(dict.fromkeys(self.warnings))
        analysis = getattr(self.result, "analysis", None)
        message = None if analysis is None else undersampling_message(analysis.motion)
        if message is not None and not any(message in w for w in out):
            out.append(sampling_notice(message))
        return out


def sampling_notice(message: str) -> str:
    """The report's note for a grid too coarse for its motion (``message`` says why)."""
    return (f"Sampling: {message}. The plots show the samples; the summary table gives the motion's values in "
            "continuous time.")


def frame_indices(n: int, max_frames: int) -> np.ndarray:
    """Samples shown by the animation: at most ``max_frames``, evenly spread, both ends."""
    if n <= max_frames:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, max_frames).round().astype(int))


def moved_axes(pose: np.ndarray) -> tuple[str, ...]:
    """Pose axes that change over the motion (by more than 1e-9 m or rad)."""
    pose = np.asarray(pose)
    return tuple(a for j, a in enumerate(_AXES) if np.ptp(pose[:, j]) > 1e-9)
