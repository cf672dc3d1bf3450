"""Motion envelope: the largest sinusoidal amplitude per axis and frequency that the limits allow.

The motion-platform chart: for each axis and frequency, a sinusoid about the neutral pose
is checked against the geometric limits of :func:`~hexadyn.design.feasible` and, through
the inverse dynamics, against the speed and force ratings (the motion's continuous-time
peaks, refined between samples); bisection finds the largest amplitude and names the limit
that binds.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from numbers import Real
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_float, as_int, check_memory
from ..errors import ArgumentError, optional_import
from ..units import si
from ..dynamics.inverse import STANDARD_GRAVITY, inverse_dynamics
from ..dynamics.summary import LegSummary, peak_estimate
from ..errors import SamplingWarning, UnreachablePoseError
from ..kinematics.motion import AXES, Motion, Sinusoid, axis_index
from ..kinematics.sampling import resolves
from ..kinematics.singular import find_crossing
from ..model.actuators import ActuatorLimits
from ..model.hexapod import MAX_CONDITION, Hexapod
from .bisection import bisect_limit
from .feasibility import JointLimits, feasible
from .stiffness import stiffness_violation
from .workspace import travel_ranges
from . import _display
from ..model._display import Displayed

__all__ = ["EnvelopeResult", "motion_envelope"]


@dataclass(frozen=True, eq=False, repr=False)
class EnvelopeResult(Displayed):
    """Largest sinusoidal amplitude per axis and frequency, and the limit that binds.

    ``table`` is a pandas DataFrame with columns ``axis``, ``frequency_Hz``, ``amplitude``
    (m or rad), ``amplitude_unit``, ``peak_velocity`` (m/s or rad/s), ``peak_acceleration``
    (m/s^2 or rad/s^2) and ``binding`` (stroke, joint, clearance, singular, frequency, stiffness,
    speed, force).
    """

    table: object

    def _summary(self):
        return _display.envelope_summary(self)

    def amplitude(self, axis: str, frequency: float) -> float:
        t = self.table
        row = t[(t.axis == AXES[axis_index(axis)]) & np.isclose(t.frequency_Hz, frequency)]
        return float(row.amplitude.iloc[0])


def _sinusoid_motion(hexapod, axis, amplitude, frequency, samples):
    t = np.arange(samples) / (samples * frequency)
    return Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, frequency)}, time=t)


def _envelope_violation(hexapod, limits, motion, geometric: dict, loads, gravity) -> str | None:
    """The limit ``motion`` breaks (stroke, joint, clearance, singular, frequency, stiffness,
    speed, force), or None.

    ``geometric`` holds the keywords of :func:`feasible` (joints, clearance, max_condition).
    """
    feas = feasible(hexapod, motion.pose, limits, **geometric)
    if not feas.ok.all():
        code = int(feas.code[np.argmax(~feas.ok)])
        return {1: "stroke", 2: "stroke", 3: "joint", 4: "joint", 5: "clearance", 6: "singular"}[code]
    if find_crossing(hexapod, motion, MAX_CONDITION) is not None:  # a singular pose between samples
        return "singular"
    binding = stiffness_violation(hexapod, limits, motion.pose, loads=loads, gravity=gravity)
    if binding is not None:
        return binding
    if limits is None or (limits.speed is None and limits.force is None):
        return None
    try:
        with warnings.catch_warnings():  # the grid is the envelope's own; its ratings' peaks are continuous
            warnings.simplefilter("ignore", SamplingWarning)
            res = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, on_singular="nan")
    except UnreachablePoseError:  # without leg limits: through the base plane, legs crossing
        return "implausible"
    if res.singular.any():
        return "singular"
    speed, force = _peaks(res, limits)
    if limits.speed is not None and speed > limits.speed:
        return "speed"
    if limits.force is not None and force > limits.force:
        return "force"
    return None


#: Limits checked on the motion's continuous-time peaks (the others at the samples).
_RATINGS = ("speed", "force")

#: Below its rating by more than this fraction of its range at the samples, a quantity's
#: parabolic peak estimate is trusted (no refinement between samples; as LegSummary does).
_CLEAR = 0.02


def _peaks(res, limits) -> tuple[float, float]:
    """Peak leg speed [m/s] and peak actuator force [N] (the leg force without an actuator
    model) over all legs: for a continuous motion the motion's, in continuous time
    (:class:`~hexadyn.dynamics.summary.LegSummary`), unless a resolving grid's parabolic
    estimates clear both ratings by :data:`_CLEAR` of their range (then the samples')."""
    F = res.actuation.force if res.actuation is not None else res.leg_forces
    v, F = np.abs(res.leg_velocities), np.abs(F)
    sampled = (float(v.max()), float(F.max()))
    if res.analysis is None or (limits.speed is not None and sampled[0] > limits.speed) or (
            limits.force is not None and sampled[1] > limits.force):
        return sampled
    if resolves(res.analysis.motion) and all(
            rating is None or peak_estimate(x) < rating - _CLEAR * float(np.ptp(x))
            for x, rating in ((v, limits.speed), (F, limits.force))):
        return sampled
    summary = LegSummary()
    summary.add(res)
    d = summary.as_dict()
    speed = max(leg["peak_speed_m_per_s"] for leg in d["legs"])
    if "actuators" in d:
        return speed, max(leg["peak_actuator_force_N"] for leg in d["actuators"]["legs"])
    return speed, max(leg["peak_force_N"] for leg in d["legs"])


def _bisect_amplitude(violation, top: float, rtol: float, start: float = 0.0) -> tuple[float, str]:
    """Largest amplitude in [start, top] with no violation, and the limit broken just above.

    ``violation(A)`` names the limit amplitude ``A`` breaks, or is None.  ``start`` is a
    guess known to pass (checked; 0 if it fails); bisection to ``rtol`` relative.
    """
    binding = violation(top) if top > 0 else "stroke"
    if binding is None:
        # the single-axis travel range binds: name the limit just beyond it
        return top, violation(top * (1.0 + 10 * rtol) + 1e-9) or "stroke"
    lo = start
    if lo > 0 and violation(lo) is not None:
        lo = 0.0
    amplitude, reason = bisect_limit(violation, lo, top, rtol=rtol)
    return amplitude, reason or binding


def motion_envelope(
    hexapod: Hexapod,
    limits: ActuatorLimits | None = None,
    frequencies: ArrayLike = (0.1, 0.2, 0.5, 1.0, 2.0, 5.0),
    *,
    axes: Sequence[str] = AXES,
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    loads=(),
    gravity=STANDARD_GRAVITY,
    samples_per_period: int = 256,
    rtol: float = 1e-4,
) -> EnvelopeResult:
    """The motion-platform chart: largest amplitude per axis and frequency that the limits allow.

    For each axis and frequency, the sinusoid ``amplitude sin(2 pi f t)`` about the neutral
    pose (one period, ``samples_per_period`` samples) is checked against stroke, joint,
    clearance and singularity limits and, through the inverse dynamics (payloads, leg
    inertia, friction and loads included), against the speed and force ratings: the
    sinusoid's peaks in continuous time, refined between samples
    (:class:`~hexadyn.dynamics.summary.LegSummary`), not those of its samples.  Bisection
    on the amplitude to ``rtol`` (relative), then again on a 16 times finer time grid near
    the result; the reported amplitude keeps a margin of ``2 (pi / n)^2`` (relative, n the
    fine grid's samples per period) for the geometric limits, which are checked at the
    samples (the stroke peaking between them), unless a rating binds within that margin.
    ``binding`` names the limit broken just above it.

    Notes
    -----
    Bisection assumes that a larger amplitude never becomes feasible again, true for stroke,
    speed and (in practice) force limits.  The upper end of the search is the single-axis
    travel range.
    """
    pd = optional_import("pandas", "the motion envelope table")
    freqs = si(frequencies, "frequency", "frequencies", error=ArgumentError)
    single = isinstance(freqs, Real) and not isinstance(freqs, (bool, np.bool_))
    freqs = as_array([freqs] if single else freqs, (None,), "frequencies", gt=0)
    rtol = as_float(rtol, "rtol", positive=True, lt=1)
    samples_per_period = as_int(samples_per_period, "samples_per_period", ge=2, le=1_000_000)
    # each bisection step holds one fine period (16 x samples_per_period) of inverse dynamics
    check_memory(16 * samples_per_period * 8 * 200, f"the envelope's fine grid of {16 * samples_per_period} samples "
                 "per period (samples_per_period)", "lower samples_per_period")

    rows = []
    geometric = dict(joints=joints, clearance=clearance, max_condition=max_condition)
    ranges = travel_ranges(hexapod, limits, axes=axes, **geometric)
    for axis in axes:
        name = AXES[axis_index(axis)]
        neg, pos = ranges[name]
        top = min(-neg, pos)
        for f in freqs:
            amp, binding = _largest_amplitude(hexapod, limits, name, f, top, geometric, loads, gravity, samples_per_period, rtol)
            w = 2 * np.pi * f
            rows.append({"axis": name, "frequency_Hz": float(f), "amplitude": amp,
                         "amplitude_unit": "rad" if name in ("roll", "pitch", "yaw") else "m",
                         "peak_velocity": amp * w, "peak_acceleration": amp * w * w, "binding": binding})
    return EnvelopeResult(pd.DataFrame(rows))


def _largest_amplitude(hexapod, limits, axis, f, top, geometric, loads, gravity, samples_per_period, rtol):
    """Amplitude and binding limit of one point of the chart: axis ``axis`` at ``f`` [Hz].

    ``top`` is the axis's single-axis travel, ``geometric`` the keywords of :func:`feasible`.
    """
    def violation_on(samples):
        def violation(A):
            return _envelope_violation(hexapod, limits, _sinusoid_motion(hexapod, axis, A, f, samples),
                                       geometric, loads, gravity)
        return violation

    amp, binding = _bisect_amplitude(violation_on(samples_per_period), top, rtol)
    if amp > 0:
        # the geometric limits are checked at the samples, whose peak falls short of the true
        # peak by up to about (pi / n)^2 / 2 relative: refine on a grid 16 times finer, then
        # keep that margin unless the amplitude that much larger breaks a rating first (the
        # ratings are checked on the continuous-time peaks: no margin needed for them)
        fine = 16 * samples_per_period
        amp, binding_fine = _bisect_amplitude(violation_on(fine), min(top, amp * (1 + 100 * rtol)), rtol,
                                              start=amp * (1 - 100 * rtol))
        binding = binding_fine or binding
        margin = 1.0 + 2.0 * (np.pi / fine) ** 2
        if violation_on(fine)(amp * margin) not in _RATINGS:
            amp /= margin
    return amp, binding
