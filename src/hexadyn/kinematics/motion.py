"""Prescribed platform motions: poses and their first two time derivatives.

A :class:`Motion` holds absolute poses (not offsets from the neutral pose) and the time
derivatives of the pose *vector*: for the angles these are Euler-angle rates, not angular
velocities (:mod:`hexadyn.kinematics.rotation` converts).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from os import PathLike

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch, as_choice, as_float, as_instance, as_int, check_memory, sample_count
from ..errors import MotionError, MotionTypeError, _plain
from ..units import _a, _is_quantity, si, si_pose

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


def _sinusoid_si(value, name):
    """(SI value, kind) of a Sinusoid field: a Quantity converted, its kind ('length', 'angle') noted."""
    if not _is_quantity(value):
        return value, None
    if name == "frequency":
        return si(value, "frequency", "Sinusoid.frequency", error=MotionError), None
    if name == "phase":
        return si(value, "angle", "Sinusoid.phase", error=MotionError), "angle"
    if value.check("[length]"):
        return si(value, "length", f"Sinusoid.{name}", error=MotionError), "length"
    try:
        return si(value, "angle", f"Sinusoid.{name}", error=MotionError), "angle"
    except MotionError:
        raise MotionError(f"Sinusoid.{name}: unit {value.units:~} is neither a length nor an angle") from None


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
        # amplitude and offset are a length or an angle, depending on the axis (checked by
        # check_axis once the axis is known); a Quantity's kind is noted here
        kinds = {}
        for name, low in (("amplitude", None), ("frequency", 0.0), ("phase", None), ("offset", None)):
            value, kinds[name] = _sinusoid_si(getattr(self, name), name)
            value = as_float(value, f"Sinusoid.{name}", unit="Hz" if name == "frequency" else None,
                             error=MotionError, ge=low)
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_kinds", kinds)

    def check_axis(self, axis: str) -> None:
        """Refuse a Quantity amplitude or offset of the wrong kind for ``axis`` (a length on roll)."""
        want = "length" if axis_index(axis) < 3 else "angle"
        for name in ("amplitude", "offset"):
            kind = self._kinds.get(name)
            if kind is not None and kind != want:
                raise MotionError(f"components[{axis!r}]: Sinusoid.{name} is {_a(kind)} but the {axis} axis needs {_a(want)}")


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
    #: How to evaluate the motion at any time of its span (set by :meth:`sinusoidal` and
    #: :meth:`from_samples`); None for a motion given only by its samples.
    definition: object = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        time = as_array(self.time, (None,), "time", dim="time", error=MotionError)
        n = time.size
        pose = as_array(si_pose(self.pose, "pose", error=MotionError), (n, 6), "pose", error=MotionError)
        rate = as_array(si_pose(self.pose_rate, "pose_rate", "rate", error=MotionError), (n, 6), "pose_rate",
                        error=MotionError)
        accel = as_array(si_pose(self.pose_accel, "pose_accel", "accel", error=MotionError), (n, 6), "pose_accel",
                         error=MotionError)
        if n > 1:
            dt = np.diff(time)
            if np.any(dt <= 0):
                i = int(np.argmax(dt <= 0)) + 1
                raise MotionError(
                    f"time: must be strictly increasing; sample {i} (t = {_plain(time[i])} s) "
                    f"does not come after sample {i - 1} (t = {_plain(time[i - 1])} s)"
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

    def chunks(self, size: int):
        """The motion in consecutive pieces of ``size`` samples (the last may be shorter).

        A generator of :class:`Motion`; feed it to :func:`~hexadyn.inverse_dynamics_chunks`.
        """
        size = as_int(size, "size", ge=1)
        return (self[start:start + size] for start in range(0, len(self), size))

    def __getitem__(self, index) -> "Motion":
        """The samples selected by a slice, an index array or a boolean mask, as a Motion."""
        if isinstance(index, (int, np.integer)):
            index = slice(index, index + 1 if index != -1 else None)
        return Motion(self.time[index], self.pose[index], self.pose_rate[index], self.pose_accel[index],
                      definition=self.definition)

    # -- continuous time -------------------------------------------------------------------
    @property
    def span(self) -> tuple[float, float]:
        """First and last sample time [s]."""
        return float(self.time[0]), float(self.time[-1])

    @property
    def max_step(self) -> float:
        """Longest step between consecutive samples [s] (0 for a single sample)."""
        return float(np.diff(self.time).max()) if self.time.size > 1 else 0.0

    @property
    def is_continuous(self) -> bool:
        """True if the motion is defined between its samples (:meth:`at` works)."""
        return self.definition is not None

    @property
    def max_frequency(self) -> float | None:
        """Highest frequency [Hz] of an analytic motion (its fastest sinusoid, or the fade-in's
        ``1 / (2 fade_in)`` if faster); None for a spline or a motion given by samples only."""
        return getattr(self.definition, "max_frequency", None)

    def at(self, time: ArrayLike) -> "Motion":
        """The same motion evaluated at other times (strictly increasing, within its span).

        Analytic motions (:meth:`sinusoidal`) are evaluated exactly, sampled ones
        (:meth:`from_samples`) on the spline that defines them.

        Raises
        ------
        MotionError
            If the motion has no definition between samples (built from arrays, or
            :meth:`at_rest`), or a time lies outside ``[time[0], time[-1]]``.
        """
        if self.definition is None:
            raise MotionError("Motion.at: this motion is given by its samples only (no analytic or spline definition)")
        t, _ = as_batch(time, (), "time", dim="time", error=MotionError)
        t0, t1 = float(self.time[0]), float(self.time[-1])
        tol = 1e-9 * max(1.0, abs(t0), abs(t1))
        if t.min() < t0 - tol or t.max() > t1 + tol:
            raise MotionError(f"Motion.at: times must lie in the motion's span [{t0:.6g}, {t1:.6g}] s, "
                              f"got {t.min():.6g} .. {t.max():.6g} s")
        q, qd, qdd = self.definition.evaluate(np.clip(t, t0, t1))
        return Motion(t, q, qd, qdd, definition=self.definition)

    # -- constructors ----------------------------------------------------------------------
    @classmethod
    def at_rest(cls, pose: ArrayLike, time: ArrayLike | None = None) -> "Motion":
        """Poses held still (zero rates and accelerations): the static case.

        ``pose`` is (6,) or (N, 6); ``time`` defaults to 0, 1, 2, ... s.
        """
        batch, _ = as_batch(si_pose(pose, "pose", error=MotionError), (6,), "pose", error=MotionError)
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
        terms = []
        for axis, axis_terms in components.items():
            j = axis_index(axis)
            axis_terms = (axis_terms,) if isinstance(axis_terms, Sinusoid) else axis_terms
            if isinstance(axis_terms, (str, bytes)) or not isinstance(axis_terms, (tuple, list)):
                as_instance(axis_terms, f"components[{axis!r}]", (Sinusoid, list, tuple), error=MotionError,
                            hint="one Sinusoid or a sequence of them")
            for term in axis_terms:
                if not isinstance(term, Sinusoid):
                    raise MotionTypeError(f"components[{axis!r}]: expected Sinusoid terms, got {term!r:.60}")
                term.check_axis(axis)
                terms.append((j, term))
        fade_in = as_float(fade_in, "fade_in", dim="time", error=MotionError, ge=0)
        t = _time_grid(duration, sample_rate, time)
        definition = _Sinusoids(base, tuple(terms), fade_in)
        return cls(t, *definition.evaluate(t), definition=definition)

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
        q = as_array(si_pose(pose, "pose", error=MotionError), (t.size, 6), "pose", error=MotionError)
        method = as_choice(method, "method", ("quintic", "cubic", "smoothing"), error=MotionError)
        if smoothing is not None:
            if method != "smoothing":
                raise MotionError(f"smoothing is only used with method='smoothing', not {method!r}")
            smoothing = as_float(smoothing, "smoothing", error=MotionError, ge=0)
        if t.size > 1 and np.any(np.diff(t) <= 0):
            i = int(np.argmax(np.diff(t) <= 0)) + 1
            raise MotionError(f"time: must be strictly increasing; sample {i} (t = {_plain(t[i])} s) does not come after sample {i - 1}")
        q[:, 3:] = np.unwrap(q[:, 3:], axis=0)
        if method in ("quintic", "cubic"):
            k = 5 if method == "quintic" else 3
            if t.size < k + 1:
                raise MotionError(f"method={method!r} needs at least {k + 1} samples, got {t.size}")
            try:
                splines = (make_interp_spline(t, q, k=k, axis=0),)
            except (ValueError, np.linalg.LinAlgError) as exc:
                raise MotionError(f"method={method!r}: no interpolating spline through these samples ({exc})") from None
        else:  # "smoothing"
            if t.size < 5:
                raise MotionError(f"method='smoothing' needs at least 5 samples, got {t.size}")
            splines = []
            for j in range(6):
                try:
                    splines.append(make_smoothing_spline(t, q[:, j], lam=smoothing))
                except (ValueError, np.linalg.LinAlgError) as exc:
                    raise MotionError(f"method='smoothing', smoothing={smoothing!r}: no smoothing spline through "
                                      f"column {AXES[j]} ({exc})") from None
        definition = _Splines(tuple(splines))
        return cls(t, *definition.evaluate(t), definition=definition)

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
                     "build it in chunks of time and stream them (hexadyn.inverse_dynamics_chunks), "
                     "or sample it more coarsely")
        return t
    if duration is None or sample_rate is None:
        raise MotionError("give duration [s] and sample_rate [Hz] (or explicit time samples)")
    n = sample_count(duration, sample_rate, bytes_per_sample=MOTION_BYTES_PER_SAMPLE, error=MotionError,
                     hint="lower the sample rate or the duration, or build the motion in chunks of time "
                          "(Motion.sinusoidal(..., time=...)) streamed through hexadyn.inverse_dynamics_chunks")
    return np.arange(n) / as_float(sample_rate, "sample_rate", dim="frequency", error=MotionError)


class _Sinusoids:
    """Analytic definition of :meth:`Motion.sinusoidal`: base pose + faded sums of sinusoids."""

    def __init__(self, base: np.ndarray, terms: tuple, fade_in: float):
        self.base = base
        self.terms = terms  # ((axis index, Sinusoid), ...)
        self.fade_in = fade_in
        f = max((term.frequency for _, term in terms if term.amplitude != 0.0), default=0.0)
        if fade_in > 0 and f > 0:
            f = max(f, 0.5 / fade_in)
        #: Highest frequency [Hz] in the motion (0 for a constant pose).
        self.max_frequency = float(f)

    def evaluate(self, t: np.ndarray):
        """Pose, pose rate and pose acceleration (N, 6) at times t (N,) [s]."""
        n = t.size
        y = np.zeros((n, 6))
        yd = np.zeros((n, 6))
        ydd = np.zeros((n, 6))
        offset = np.zeros(6)
        with np.errstate(over="ignore", invalid="ignore"):  # huge inputs: refused below, by axis
            for j, term in self.terms:
                w = 2.0 * np.pi * term.frequency
                arg = w * t + term.phase
                y[:, j] += term.amplitude * np.sin(arg)
                yd[:, j] += term.amplitude * w * np.cos(arg)
                ydd[:, j] -= term.amplitude * w * w * np.sin(arg)
                offset[j] += term.offset
            fade_in = self.fade_in
            if fade_in > 0:
                s = np.clip(t / fade_in, 0.0, 1.0)[:, None]
                inside = (t < fade_in)[:, None]
                g = s**3 * (10.0 - 15.0 * s + 6.0 * s**2)
                gd = np.where(inside, 30.0 * s**2 * (1.0 - s) ** 2 / fade_in, 0.0)
                gdd = np.where(inside, 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / fade_in / fade_in, 0.0)
                y, yd, ydd = g * y, gd * y + g * yd, gdd * y + 2.0 * gd * yd + g * ydd
            pose = self.base + offset + y
        for arr, what in ((pose, "pose"), (yd, "rate"), (ydd, "acceleration")):
            bad = ~np.isfinite(arr).all(axis=0)
            if bad.any():
                j = int(np.argmax(bad))
                terms = [term for k, term in self.terms if k == j]
                raise MotionError(
                    f"components[{AXES[j]!r}]: the {what} overflows (not finite) with "
                    + ", ".join(f"amplitude {term.amplitude:g}, frequency {term.frequency:g} Hz" for term in terms)
                    + "; check the values and their units")
        return pose, yd, ydd


class _Splines:
    """Spline definition of :meth:`Motion.from_samples`: one (N, 6) spline or six (N,) ones."""

    max_frequency = None

    def __init__(self, splines: tuple):
        self.splines = splines

    def evaluate(self, t: np.ndarray):
        """Pose, pose rate and pose acceleration (N, 6) at times t (N,) [s]."""
        if len(self.splines) == 1:
            sp = self.splines[0]
            return sp(t), sp.derivative(1)(t), sp.derivative(2)(t)
        out = np.empty((3, t.size, 6))
        for j, sp in enumerate(self.splines):
            out[0, :, j] = sp(t)
            out[1, :, j] = sp.derivative(1)(t)
            out[2, :, j] = sp.derivative(2)(t)
        return out[0], out[1], out[2]
