"""Exceptions raised by hexadyn.

Every exception derives from :class:`HexadynError`, so a caller (the command-line tool,
for one) can catch everything hexadyn raises on purpose with a single ``except``.  Where a
built-in exception already carries the meaning (a bad value is a :class:`ValueError`), the
hexadyn class derives from it as well, so ordinary Python code keeps working.

Messages say *where* (argument, leg, time sample) and *what would be valid*.
"""

from __future__ import annotations

__all__ = [
    "HexadynError",
    "ModelError",
    "ShapeError",
    "MotionError",
    "SingularPoseError",
    "UnreachablePoseError",
    "SamplingWarning",
]


class HexadynError(Exception):
    """Base class of every error hexadyn raises on purpose."""


class ModelError(HexadynError, ValueError):
    """A hexapod, rigid body, load or leg description is invalid (names the field)."""


class ShapeError(HexadynError, ValueError):
    """An array argument has the wrong shape, or holds non-finite values."""


class MotionError(HexadynError, ValueError):
    """A motion (time base, poses or their derivatives) is invalid."""


class SingularPoseError(HexadynError, ArithmeticError):
    """The leg Jacobian is singular, or too ill-conditioned to trust, at some samples.

    Attributes
    ----------
    samples : tuple of int
        Indices of every offending time sample (0-based).
    condition : tuple of float
        2-norm condition number of the leg Jacobian at those samples (``inf`` if exactly
        singular).
    interval : tuple of float or None
        For a singular pose crossed between samples: the time interval ``(t_a, t_b)`` [s]
        that contains it (then ``samples`` are the samples around it and ``condition`` the
        condition number found in the interval); None otherwise.
    """

    def __init__(self, message: str, samples=(), condition=(), interval=None):
        super().__init__(message)
        self.samples = tuple(int(s) for s in samples)
        self.condition = tuple(float(c) for c in condition)
        self.interval = None if interval is None else (float(interval[0]), float(interval[1]))


class UnreachablePoseError(HexadynError, ValueError):
    """A pose needs a leg length outside the leg's limits.

    Attributes
    ----------
    sample : int
        Index of the first offending time sample (0-based).
    leg : int
        Leg number, 1-based as in the paper's Table 1.
    length : float
        Leg length the pose needs [m].
    limits : tuple of float
        ``(min_length, max_length)`` of that leg [m].
    """

    def __init__(self, message: str, sample: int, leg: int, length: float, limits):
        super().__init__(message)
        self.sample = int(sample)
        self.leg = int(leg)
        self.length = float(length)
        self.limits = (float(limits[0]), float(limits[1]))


class SamplingWarning(UserWarning):
    """A motion's sample grid is too coarse to show it (fewer than about 20 samples per period
    of its fastest component): the time series miss its peaks.  Reported peaks, RMS values
    and singularity checks are still those of the motion in continuous time."""


def _plain(value) -> str:
    """A value as a message shows it: numbers plainly (``0.1``, not ``np.float64(0.1)``),
    arrays and sequences as lists of plain numbers, anything else by its ``repr``."""
    import numbers

    if isinstance(value, bool) or value is None or isinstance(value, str):
        return repr(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if hasattr(value, "tolist") and not isinstance(value, numbers.Number):
        value = value.tolist()
        if not isinstance(value, (list, tuple)):
            return _plain(value)
    if isinstance(value, (list, tuple)):
        inner = ", ".join(_plain(v) for v in value)
        return f"[{inner}]" if isinstance(value, list) else f"({inner}{',' if len(value) == 1 else ''})"
    return repr(value)
