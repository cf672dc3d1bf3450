"""Is a motion's sample grid fine enough to show it, and which grid does show it.

An analytic motion (:meth:`~hexadyn.Motion.sinusoidal`) is known at every time; its output
grid may still be too coarse to show it (1 sample per second of a 0.5 Hz sinusoid sees only
its zeros).  :func:`samples_per_period` measures the grid against the motion's fastest
component; :func:`scan_times` gives the grid the continuous-time answers are searched on: the
motion's own samples when they resolve it (at least :data:`RESOLVED` per period), else a
uniform grid of :data:`SCAN_DENSITY` samples per period.  Sampled motions (splines) are
defined by their samples, so their own grid is the scan grid.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..errors import SamplingWarning
from .motion import Motion

__all__ = ["RESOLVED", "SCAN_DENSITY", "samples_per_period", "resolves", "scan_times", "undersampling_message", "warn_if_undersampled"]

#: Fewest samples per period of the fastest component for a grid to show a motion.
RESOLVED = 20.0
#: Samples per period of the fastest component of the scan grid of an undersampled motion.
SCAN_DENSITY = 32.0


def samples_per_period(motion: Motion) -> float | None:
    """Samples per period of the motion's fastest component on its coarsest step (None if
    the motion has no known frequency, inf if it is constant or has one sample)."""
    f = motion.max_frequency
    if f is None:
        return None
    if f <= 0 or motion.n_samples < 2:
        return math.inf
    return float(1.0 / (f * motion.max_step))


def resolves(motion: Motion) -> bool:
    """True unless the motion is analytic and its grid has fewer than RESOLVED samples per period."""
    s = samples_per_period(motion)
    return s is None or s >= RESOLVED * (1.0 - 1e-9)


def scan_times(motion: Motion) -> np.ndarray | None:
    """The grid to search a continuous-time answer on, or None if the motion's own samples do.

    For an undersampled analytic motion: ``SCAN_DENSITY`` samples per period of its fastest
    component, uniform over ``[time[0], time[-1]]``.
    """
    if resolves(motion):
        return None
    t0, t1 = motion.span
    n = int(math.ceil((t1 - t0) * motion.max_frequency * SCAN_DENSITY)) + 1
    return np.linspace(t0, t1, n)


def undersampling_message(motion: Motion) -> str | None:
    """What is wrong with a grid too coarse for its analytic motion, or None if it is fine."""
    if resolves(motion):
        return None
    s = samples_per_period(motion)
    f = motion.max_frequency
    return (f"the motion's sample grid has {s:.3g} samples per period of its fastest component "
            f"({f:.6g} Hz), fewer than {RESOLVED:.0f}: the samples do not show the motion. Peaks, RMS "
            f"and singularity checks are computed in continuous time; raise the sample rate to "
            f"at least {RESOLVED * f:.6g} Hz to see it in the time series")


def warn_if_undersampled(motion: Motion, stacklevel: int = 3) -> str | None:
    """Warn (:class:`~hexadyn.errors.SamplingWarning`) if the grid cannot show the motion.

    Returns the message (None if the grid is fine).
    """
    message = undersampling_message(motion)
    if message is not None:
        warnings.warn(message, SamplingWarning, stacklevel=stacklevel)
    return message
