"""Prescribed platform motions: poses and their first two time derivatives.

A :class:`Motion` holds absolute poses (not offsets from the neutral pose) and the time
derivatives of the pose *vector*: for the angles these are Euler-angle rates, not angular
velocities (:mod:`hexadyn.kinematics.rotation` converts).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from os import PathLike

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch, as_choice, as_float, as_instance, check_memory, sample_count
from ..errors import MotionError, MotionTypeError

__all__ = ["Motion", "Sinusoid", "AXES", "AXIS_ALIASES", "POSE_COLUMNS", "POSE_UNITS"]

#: Pose vector components, in order.
AXES = ("x", "y", "z", "roll", "pitch", "yaw")
#: SI unit of each pose component.
POSE_UNITS = ("m", "m", "m", "rad", "rad", "rad")
#: Column names of the pose in tables and CSV files.
POSE_COLUMNS = tuple(f"{a}_{u}" for a, u in zip(AXES, POSE_UNITS))
#: Motion-simulator names for the axes.
AXIS_ALIASES = {"surge": "x", "sway": "y", "heave": "z", "phi": "roll", "theta": "pitch", "psi": "yaw"}


def axis_index(name: str) -> int:
    """Index 0-5 of a pose axis given by name or alias (``"surge"`` -> 0)."""
    key = AXIS_ALIASES.get(str(name).lower(), str(name).lower())
    if key not in AXES:
        valid = ", ".join(AXES + tuple(AXIS_ALIASES))
        raise MotionError(f"unknown axis {name!r}; valid axes: {valid}")
    return AXES.index(key)


@dataclass(frozen=True)
class Sinusoid:
    """One term ``offset + amplitude * sin(2 pi frequency t + phase)`` of an axis motion.

    Parameters
    ----------
    amplitude : float, [m] or [rad]
    frequency : float, [Hz]
        Non-negative.
    phase : float, [rad]
    offset : float, [m] or [rad]
        Constant added to the axis (not faded in).
    """

    amplitude: float
    frequency: float
    phase: float = 0.0
    offset: float = 0.0

    def __post_init__(self):
        # amplitude and offset are a length or an angle, depending on the axis: plain SI numbers
        for name, dim, low in (("amplitude", None, None), ("frequency", "frequency", 0.0), ("phase", "angle", None),
                               ("offset", None, None)):
            value = as_float(getattr(self, name), f"Sinusoid.{name}", dim=dim, error=MotionError, ge=low)
            object.__setattr__(self, name, value)


@dataclass(frozen=True, eq=False)
class Motion:
    """A sampled platform motion.

    Parameters
    ----------
    time : array_like, shape (N,), [s]
        Strictly increasing.
    pose : array_like, shape (N, 6), [m, m, m, rad, rad, rad]
        Absolute poses (x, y, z, roll, pitch, yaw) of the platform frame O' in the base frame.
    pose_rate : array_like, shape (N, 6), [m/s, rad/s]
        Time derivative of ``pose`` (Euler-angle rates for the angles).
    pose_accel : array_like, shape (N, 6), [m/s^2, rad/s^2]
        Second time derivative of ``pose``.

    Examples
    --------
    The paper's surge case (Fig. 5), 90 mm at 0.5 Hz about the neutral pose:

    >>> from hexadyn import presets
    >>> hexapod = presets.tanaka2015()
    >>> m = Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=100)
    >>> m.pose.shape
    (201, 6)
    """

    time: np.ndarray
    pose: np.ndarray
    pose_rate: np.ndarray
    pose_accel: np.ndarray

    def __post_init__(self):
        time = as_array(self.time, (None,), "time", dim="time", error=MotionError)
        n = time.size
        pose = as_array(self.pose, (n, 6), "pose", error=MotionError)
        rate = as_array(self.pose_rate, (n, 6), "pose_rate", error=MotionError)
        accel = as_array(self.pose_accel, (n, 6), "pose_accel", error=MotionError)
        if n > 1:
            dt = np.diff(time)
            if np.any(dt <= 0):
                i = int(np.argmax(dt <= 0)) + 1
                raise MotionError(
                    f"time: must be strictly increasing; sample {i} (t = {time[i]!r} s) "
                    f"does not come after sample {i - 1} (t = {time[i - 1]!r} s)"
                )
        for arr in (time, pose, rate, accel):
            arr.flags.writeable = False
        object.__setattr__(self, "time", time)
        object.__setattr__(self, "pose", pose)
        object.__setattr__(self, "pose_rate", rate)
        object.__setattr__(self, "pose_accel", accel)

    def __len__(self) -> int:
        return self.time.shape[0]

    @property
    def n_samples(self) -> int:
        """Number of time samples N."""
        return self.time.shape[0]

    def __getitem__(self, index) -> "Motion":
        """The samples selected by a slice, an index array or a boolean mask, as a Motion."""
        if isinstance(index, (int, np.integer)):
            index = slice(index, index + 1 if index != -1 else None)
        return Motion(self.time[index], self.pose[index], self.pose_rate[index], self.pose_accel[index])

    # -- constructors ----------------------------------------------------------------------
    @classmethod
    def at_rest(cls, pose: ArrayLike, time: ArrayLike | None = None) -> "Motion":
        """Poses held still (zero rates and accelerations): the static case.

        ``pose`` is (6,) or (N, 6); ``time`` defaults to 0, 1, 2, ... s.
        """
        batch, _ = as_batch(pose, (6,), "pose", error=MotionError)
        t = np.arange(batch.shape[0], dtype=float) if time is None else time
        zeros = np.zeros_like(batch)
        return cls(t, batch, zeros, zeros)

    @classmethod
    def sinusoidal(
        cls,
        neutral,
        components: Mapping[str, Sinusoid | Sequence[Sinusoid]],
        *,
        duration: float | None = None,
        sample_rate: float | None = None,
        time: ArrayLike | None = None,
        fade_in: float = 0.0,
    ) -> "Motion":
        """Sums of sinusoids per axis about the neutral pose, with exact derivatives.

        Parameters
        ----------
        neutral : Hexapod or array_like, shape (6,)
            The pose the motion is about (a hexapod's ``neutral_pose``).
        components : mapping
            Axis name (``x``... ``yaw`` or ``surge``, ``sway``, ``heave``) -> one
            :class:`Sinusoid` or a sequence of them, summed.
        duration, sample_rate : float, [s], [Hz]
            Sample ``t = 0, 1/sample_rate, ..., duration`` (both ends included).
        time : array_like, shape (N,), [s], optional
            Explicit sample times instead of ``duration`` and ``sample_rate``.
        fade_in : float, [s]
            If positive, the oscillating part is multiplied by the quintic smoothstep
            ``w(s) = 10 s^3 - 15 s^4 + 6 s^5``, ``s = t / fade_in`` (clipped to [0, 1]), so the
            motion starts at rest (zero velocity and acceleration) and the derivatives stay
            continuous; the offsets are not faded.
        """
        base = as_array(getattr(neutral, "neutral_pose", neutral), (6,), "neutral", error=MotionError)
        if not isinstance(components, Mapping):
            as_instance(components, "components", Mapping, error=MotionError,
                        hint="a mapping such as {'surge': Sinusoid(0.09, 0.5)}")
        terms_of = {}
        for axis, terms in components.items():
            j = axis_index(axis)
            terms = (terms,) if isinstance(terms, Sinusoid) else terms
            if isinstance(terms, (str, bytes)) or not isinstance(terms, (tuple, list)):
                as_instance(terms, f"components[{axis!r}]", (Sinusoid, list, tuple), error=MotionError,
                            hint="one Sinusoid or a sequence of them")
            for term in terms:
                if not isinstance(term, Sinusoid):
                    raise MotionTypeError(f"components[{axis!r}]: expected Sinusoid terms, got {term!r:.60}")
            terms_of[axis] = (j, tuple(terms))
        fade_in = as_float(fade_in, "fade_in", dim="time", error=MotionError, ge=0)
        t = _time_grid(duration, sample_rate, time)
        n = t.size
        y = np.zeros((n, 6))
        yd = np.zeros((n, 6))
        ydd = np.zeros((n, 6))
        offset = np.zeros(6)
        with np.errstate(over="ignore", invalid="ignore"):  # huge inputs: refused below, by name
            for axis, (j, terms) in terms_of.items():
                for term in terms:
                    w = 2.0 * np.pi * term.frequency
                    arg = w * t + term.phase
                    y[:, j] += term.amplitude * np.sin(arg)
                    yd[:, j] += term.amplitude * w * np.cos(arg)
                    ydd[:, j] -= term.amplitude * w * w * np.sin(arg)
                    offset[j] += term.offset
            if fade_in > 0:
                s = np.clip(t / fade_in, 0.0, 1.0)[:, None]
                inside = (t < fade_in)[:, None]
                g = s**3 * (10.0 - 15.0 * s + 6.0 * s**2)
                gd = np.where(inside, 30.0 * s**2 * (1.0 - s) ** 2 / fade_in, 0.0)
                gdd = np.where(inside, 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / fade_in / fade_in, 0.0)
                y, yd, ydd = g * y, gd * y + g * yd, gdd * y + 2.0 * gd * yd + g * ydd
            pose = base + offset + y
        for axis, (j, terms) in terms_of.items():
            for arr, what in ((pose, "pose"), (yd, "rate"), (ydd, "acceleration")):
                if not np.all(np.isfinite(arr[:, j])):
                    raise MotionError(
                        f"components[{axis!r}]: the {what} overflows (not finite) with "
                        + ", ".join(f"amplitude {term.amplitude:g}, frequency {term.frequency:g} Hz" for term in terms)
                        + "; check the values and their units")
        return cls(t, pose, yd, ydd)

    @classmethod
    def from_samples(
        cls,
        time: ArrayLike,
        pose: ArrayLike,
        *,
        method: str = "quintic",
        smoothing: float | None = None,
    ) -> "Motion":
        """A motion from sampled poses, differentiated with a spline from scipy.

        Parameters
        ----------
        time : array_like, shape (N,), [s]
            Strictly increasing sample times.
        pose : array_like, shape (N, 6), [m, rad]
            Absolute poses. Angle columns are unwrapped (``numpy.unwrap``) first, so a yaw
            that crosses +-pi stays continuous.
        method : {"quintic", "cubic", "smoothing"}
            ``"quintic"`` (default): the interpolating B-spline of degree 5 through every sample
            (:func:`scipy.interpolate.make_interp_spline`, not-a-knot ends; needs N >= 6); its
            derivatives are continuous to the fourth and exact for polynomial motions up to
            degree 5.  ``"cubic"``: the interpolating cubic (N >= 4).  ``"smoothing"``: a cubic
            smoothing spline (:func:`scipy.interpolate.make_smoothing_spline`) for noisy
            measurements, which no longer passes through the samples; ``smoothing`` is its
            ``lam`` (None: chosen by generalised cross-validation).
        smoothing : float, optional
            Only with ``method="smoothing"``.

        Notes
        -----
        The returned motion keeps the given sample times; its poses are the spline's values
        there (equal to the samples unless ``method="smoothing"``).
        """
        from scipy.interpolate import make_interp_spline, make_smoothing_spline

        t = as_array(time, (None,), "time", dim="time", error=MotionError)
        q = as_array(pose, (t.size, 6), "pose", error=MotionError)
        method = as_choice(method, "method", ("quintic", "cubic", "smoothing"), error=MotionError)
        if smoothing is not None:
            if method != "smoothing":
                raise MotionError(f"smoothing is only used with method='smoothing', not {method!r}")
            smoothing = as_float(smoothing, "smoothing", error=MotionError, ge=0)
        if t.size > 1 and np.any(np.diff(t) <= 0):
            i = int(np.argmax(np.diff(t) <= 0)) + 1
            raise MotionError(f"time: must be strictly increasing; sample {i} (t = {t[i]!r} s) does not come after sample {i - 1}")
        q[:, 3:] = np.unwrap(q[:, 3:], axis=0)
        if method in ("quintic", "cubic"):
            k = 5 if method == "quintic" else 3
            if t.size < k + 1:
                raise MotionError(f"method={method!r} needs at least {k + 1} samples, got {t.size}")
            try:
                spline = make_interp_spline(t, q, k=k, axis=0)
            except (ValueError, np.linalg.LinAlgError) as exc:
                raise MotionError(f"method={method!r}: no interpolating spline through these samples ({exc})") from None
            return cls(t, spline(t), spline.derivative(1)(t), spline.derivative(2)(t))
        if method == "smoothing":
            if t.size < 5:
                raise MotionError(f"method='smoothing' needs at least 5 samples, got {t.size}")
            out = np.empty((3, t.size, 6))
            for j in range(6):
                try:
                    spline = make_smoothing_spline(t, q[:, j], lam=smoothing)
                except (ValueError, np.linalg.LinAlgError) as exc:
                    raise MotionError(f"method='smoothing', smoothing={smoothing!r}: no smoothing spline through "
                                      f"column {AXES[j]} ({exc})") from None
                out[0, :, j] = spline(t)
                out[1, :, j] = spline.derivative(1)(t)
                out[2, :, j] = spline.derivative(2)(t)
            return cls(t, out[0], out[1], out[2])
        raise MotionError(f"method: expected 'quintic', 'cubic' or 'smoothing', got {method!r}")

    @classmethod
    def from_csv(
        cls,
        path: str | PathLike,
        *,
        method: str = "quintic",
        smoothing: float | None = None,
    ) -> "Motion":
        """Read sampled poses from a CSV file and differentiate them (see :meth:`from_samples`).

        The header must name a time column and the six pose columns, each with its unit after
        an underscore or in brackets: ``time_s, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad``
        (SI), or for example ``t [ms], x_mm, y_mm, z_mm, roll_deg, pitch_deg, yaw_deg``.
        Aliases ``surge``/``sway``/``heave`` are accepted; units are converted with pint.
        """
        from ..units import ColumnError, read_columns

        dims = {"time": "time", **{a: ("length" if a in ("x", "y", "z") else "angle") for a in AXES}}
        try:
            values = read_columns(path, dims, aliases={"t": "time", **AXIS_ALIASES}, required=tuple(dims),
                                  expected="time_s, x_m, y_m, z_m, roll_rad, pitch_rad, yaw_rad (any units, e.g. x_mm, yaw_deg)")
        except ColumnError as exc:
            raise MotionError(str(exc)) from None
        pose = np.column_stack([values[a] for a in AXES])
        try:
            return cls.from_samples(values["time"], pose, method=method, smoothing=smoothing)
        except MotionError as exc:
            raise MotionError(f"{path}: {exc}") from None


#: Bytes per sample that building a motion takes: time, pose, rate and acceleration, and the
#: temporaries of their computation (about as much again).
MOTION_BYTES_PER_SAMPLE = 8 * (1 + 18) * 2


def _time_grid(duration, sample_rate, time) -> np.ndarray:
    if time is not None:
        if duration is not None or sample_rate is not None:
            raise MotionError("give either time, or duration and sample_rate, not both")
        t = as_array(time, (None,), "time", dim="time", error=MotionError)
        check_memory(t.size * MOTION_BYTES_PER_SAMPLE, f"a motion of {t.size} samples (time)",
                     "build it in chunks of time, or sample it more coarsely")
        return t
    if duration is None or sample_rate is None:
        raise MotionError("give duration [s] and sample_rate [Hz] (or explicit time samples)")
    n = sample_count(duration, sample_rate, bytes_per_sample=MOTION_BYTES_PER_SAMPLE, error=MotionError,
                     hint="lower the sample rate or the duration, or build the motion in chunks of time "
                          "(Motion.sinusoidal(..., time=...))")
    rate = float(sample_rate)
    return np.arange(n) / rate
