"""Per-leg summaries of an analysis: extremes, stroke, peak speed, peak and RMS force.

:class:`LegSummary` accumulates over chunks of samples (so a long run need not hold every
sample at once) and reports a JSON-ready dict whose keys carry their units.
"""

from __future__ import annotations

import numpy as np

__all__ = ["LegSummary"]


class LegSummary:
    """Running per-leg statistics of lengths [m], speeds [m/s] and forces [N]."""

    def __init__(self):
        self.n = 0
        self.min_length = np.full(6, np.inf)
        self.max_length = np.full(6, -np.inf)
        self.peak_speed = np.zeros(6)
        self.min_force = np.full(6, np.inf)
        self.max_force = np.full(6, -np.inf)
        self.peak_force = np.zeros(6)
        self.peak_force_time = np.zeros(6)
        self.sum_sq_force = np.zeros(6)
        self.worst_condition = 0.0
        self.worst_condition_time = 0.0
        self.t0 = None
        self.t1 = None
        self.actuators = None

    def add(self, result) -> None:
        """Fold in an :class:`~hexadyn.InverseDynamicsResult` (a chunk of consecutive samples)."""
        L, v, F = result.leg_lengths, result.leg_velocities, result.leg_forces
        t = result.time
        self.n += t.size
        self.t0 = float(t[0]) if self.t0 is None else self.t0
        self.t1 = float(t[-1])
        self.min_length = np.minimum(self.min_length, L.min(axis=0))
        self.max_length = np.maximum(self.max_length, L.max(axis=0))
        self.peak_speed = np.maximum(self.peak_speed, np.abs(v).max(axis=0))
        self.min_force = np.minimum(self.min_force, F.min(axis=0))
        self.max_force = np.maximum(self.max_force, F.max(axis=0))
        absF = np.abs(F)
        k = absF.argmax(axis=0)
        better = absF[k, np.arange(6)] > self.peak_force
        self.peak_force = np.where(better, absF[k, np.arange(6)], self.peak_force)
        self.peak_force_time = np.where(better, t[k], self.peak_force_time)
        self.sum_sq_force += (F * F).sum(axis=0)
        if result.actuation is not None:
            from ..model.actuators import ActuatorSummary

            self.actuators = self.actuators or ActuatorSummary()
            self.actuators.add(result.actuation)
        c = result.condition_number
        j = int(np.argmax(c))
        if c[j] > self.worst_condition:
            self.worst_condition = float(c[j])
            self.worst_condition_time = float(t[j])

    def as_dict(self) -> dict:
        """JSON-ready summary; every key names its unit."""
        rms = np.sqrt(self.sum_sq_force / max(self.n, 1))
        legs = []
        for i in range(6):
            legs.append({
                "leg": i + 1,
                "min_length_m": float(self.min_length[i]),
                "max_length_m": float(self.max_length[i]),
                "stroke_used_m": float(self.max_length[i] - self.min_length[i]),
                "peak_speed_m_per_s": float(self.peak_speed[i]),
                "min_force_N": float(self.min_force[i]),
                "max_force_N": float(self.max_force[i]),
                "peak_force_N": float(self.peak_force[i]),
                "peak_force_time_s": float(self.peak_force_time[i]),
                "rms_force_N": float(rms[i]),
                "worst_condition_number": self.worst_condition,
            })
        out = {
            "samples": self.n,
            "time_span_s": [self.t0, self.t1],
            "worst_condition_number": self.worst_condition,
            "worst_condition_time_s": self.worst_condition_time,
            "legs": legs,
            "units": {"length": "m", "speed": "m/s", "force": "N", "time": "s",
                      "condition_number": "1 (2-norm of the twist Jacobian, shared by all legs)"},
        }
        if self.actuators is not None:
            out["actuators"] = self.actuators.as_dict()
        return out
