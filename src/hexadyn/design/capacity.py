"""Payload capacity and actuator sizing: what the actuators must deliver, and what they can carry.

* :func:`payload_capacity`: the largest point-mass payload the force ratings hold, per
  sample of a motion (or set of poses) and overall, in closed form (forces are affine in
  the payload mass);
* :func:`size_actuators`: per-leg requirements over a duty cycle (lengths, speed, force and,
  with actuator models, pressure, torque, motor speed, flow) against the ratings.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..dynamics.inverse import STANDARD_GRAVITY, inverse_dynamics
from ..dynamics.summary import LegSummary, golden_maxima
from ..errors import ModelError, ModelTypeError, optional_import
from ..kinematics.motion import Motion
from ..kinematics.sampling import scan_times
from ..model.actuators import ActuatorLimits
from ..model.hexapod import Hexapod
from ..model.rigid_body import RigidBody
from .feasibility import design_args, stroke_bounds
from . import _display
from ..model._display import Displayed

__all__ = ["CapacityResult", "payload_capacity", "SizingResult", "size_actuators"]

_CHUNK = 100_000


@dataclass(frozen=True, eq=False, repr=False)
class CapacityResult(Displayed):
    """Largest payload mass per sample and overall, and where it binds.

    Attributes
    ----------
    mass : ndarray, shape (N,), [kg]
        Largest point-mass payload at ``com`` that keeps every actuator force within the
        rating at that sample (0 if even no payload exceeds it).
    leg : ndarray of int, shape (N,)
        The leg that reaches the rating first (1-based).
    capacity : float, [kg]
        The minimum over the samples (what the hexapod can carry over the whole motion or
        set of poses).
    sample : int
        The sample where ``mass`` is smallest.
    time : float, [s]
        Where ``capacity`` binds: the time of that sample, or for a continuous motion the
        time of its continuous-time minimum, which may lie between samples.
    """

    mass: np.ndarray
    leg: np.ndarray
    capacity: float
    sample: int
    time: float | None = None

    def _summary(self):
        return _display.capacity_summary(self)


def payload_capacity(
    hexapod: Hexapod,
    limits: ActuatorLimits,
    motion: Motion | None = None,
    *,
    com: ArrayLike = (0.0, 0.0, 0.0),
    loads=(),
    gravity=STANDARD_GRAVITY,
) -> CapacityResult:
    """Largest payload (a point mass at ``com``, platform frame) the actuators can hold.

    ``motion`` defaults to the neutral pose at rest; give ``Motion.at_rest(poses)`` for a set of
    poses (e.g. a workspace sample) or any motion for a dynamic capacity.  The actuator forces
    are affine in the payload mass m, ``F = F0 + m F1``, so the largest m with
    ``|F| <= limits.force`` for every leg and sample is found in closed form.

    For a continuous motion (:attr:`Motion.is_continuous`) ``capacity`` is that of the motion
    in continuous time, not of its samples: the per-sample capacity is scanned on the
    motion's scan grid (:func:`~hexadyn.kinematics.sampling.scan_times`: its own samples
    when they resolve it) and each local minimum refined by golden-section search between
    the grid points; ``time`` is where it is.  ``mass`` and ``leg`` stay per sample.
    """
    hexapod, limits, _, _, _ = design_args(hexapod, limits)
    if limits is None or limits.force is None:
        raise ModelError("payload_capacity: needs ActuatorLimits(force=...) as limits")
    motion = Motion.at_rest(hexapod.neutral_pose) if motion is None else motion
    loaded = hexapod.with_payload(RigidBody.point_mass(1.0, com))
    res0 = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity)
    res1 = inverse_dynamics(loaded, motion, loads=loads, gravity=gravity)
    mass, leg = _capacity(_force(res0), _force(res1), limits.force)
    k = int(np.argmin(mass))
    capacity, time = float(mass[k]), float(motion.time[k])
    if res0.analysis is not None and res1.analysis is not None:
        capacity, time = _continuous_capacity(res0.analysis, res1.analysis, limits.force, mass)
    return CapacityResult(mass=mass, leg=leg + 1, capacity=capacity, sample=k, time=time)


def _force(res):
    """What the force rating bounds: the actuator force (friction included), else the leg force."""
    return res.actuation.force if res.actuation is not None else res.leg_forces


def _capacity(F0: np.ndarray, F_loaded: np.ndarray, Fmax) -> tuple[np.ndarray, np.ndarray]:
    """Per sample the largest payload mass [kg] within the rating and its leg (0-based), (N,) each.

    ``F0`` and ``F_loaded`` (N, 6) [N] are the forces without and with a 1 kg payload.
    """
    F1 = F_loaded - F0
    with np.errstate(divide="ignore", invalid="ignore"):
        m_leg = np.where(F1 > 0, (Fmax - F0) / F1, np.where(F1 < 0, (-Fmax - F0) / F1, np.inf))
    m_leg = np.where(np.abs(F0) > Fmax, 0.0, m_leg)
    leg = np.argmin(m_leg, axis=1)
    return np.maximum(m_leg[np.arange(m_leg.shape[0]), leg], 0.0), leg


#: Local minima of the capacity refined between grid points, at most (the smallest first).
_KEEP = 64


def _continuous_capacity(empty, loaded, Fmax, sample_mass: np.ndarray) -> tuple[float, float]:
    """The capacity [kg] of a continuous motion and its time [s], from its two analyses.

    ``empty`` and ``loaded`` are the :class:`~hexadyn.dynamics.inverse.Analysis` of the motion
    without and with a 1 kg payload; ``sample_mass`` (N,) [kg] the capacity at its samples.
    """
    motion = empty.motion

    def mass_at(t):
        uniq, inv = np.unique(t, return_inverse=True)
        m = np.empty(uniq.size)
        for s in range(0, uniq.size, _CHUNK):
            sl = slice(s, s + _CHUNK)
            m[sl] = _capacity(_force(empty(uniq[sl])), _force(loaded(uniq[sl])), Fmax)[0]
        return m[inv]

    grid = scan_times(motion)
    t, m = (motion.time, sample_mass) if grid is None else (grid, mass_at(grid))
    k, j = int(np.argmin(m)), int(np.argmin(sample_mass))
    if m[k] < sample_mass[j]:
        capacity, time = float(m[k]), float(t[k])
    else:
        capacity, time = float(sample_mass[j]), float(motion.time[j])
    if t.size < 2 or capacity <= 0.0:
        return capacity, time
    left = np.concatenate([[np.inf], m[:-1]])
    right = np.concatenate([m[1:], [np.inf]])
    idx = np.flatnonzero((m <= left) & (m <= right) & np.isfinite(m))
    idx = idx[np.argsort(m[idx], kind="stable")[:_KEEP]]
    a = t[np.maximum(idx - 1, 0)]
    b = t[np.minimum(idx + 1, t.size - 1)]
    tt = golden_maxima(lambda x: -mass_at(x), a, b)
    mm = mass_at(tt)
    j = int(np.argmin(mm))
    if mm[j] < capacity:
        capacity, time = float(mm[j]), float(tt[j])
    return capacity, time


@dataclass(frozen=True, eq=False, repr=False)
class SizingResult(Displayed):
    """Per-leg requirements over a duty cycle, and a pass/fail table against the ratings.

    ``legs`` is the per-leg summary (min/max length, stroke used, peak speed, peak and RMS
    force, and the actuator quantities when the hexapod has actuator models), ``checks`` a
    pandas DataFrame with one row per (leg, quantity): ``required``, ``rating``, ``unit``,
    ``margin`` and ``passes``.
    """

    legs: list
    actuators: dict | None
    checks: object

    def _summary(self):
        return _display.sizing_summary(self)

    @property
    def passes(self) -> bool:
        return bool(self.checks.passes.all()) if len(self.checks) else True


def size_actuators(
    hexapod: Hexapod,
    duty_cycle: Sequence,
    limits: ActuatorLimits | None = None,
    *,
    loads=(),
    gravity=STANDARD_GRAVITY,
) -> SizingResult:
    """Size the actuators for a duty cycle: a list of motions, or of (motion, payload) pairs.

    Each payload (a :class:`~hexadyn.RigidBody` or None) is mounted for its motion only.
    RMS values are over every sample of the whole cycle.
    """
    pd = optional_import("pandas", "the sizing table")
    hexapod, limits, _, _, _ = design_args(hexapod, limits)
    if isinstance(duty_cycle, Motion) or not isinstance(duty_cycle, (list, tuple)) or not duty_cycle:
        raise ModelTypeError(f"duty_cycle: expected a non-empty list of motions or (motion, payload) pairs, got "
                             f"{type(duty_cycle).__name__}" + ("; pass [motion]" if isinstance(duty_cycle, Motion) else ""))

    summary = LegSummary()
    for k, item in enumerate(duty_cycle):
        pair = isinstance(item, (list, tuple)) and len(item) == 2
        motion, payload = (item, None) if isinstance(item, Motion) else (item if pair else (None, None))
        if not isinstance(motion, Motion) or not (payload is None or isinstance(payload, RigidBody)):
            raise ModelTypeError(f"duty_cycle[{k}]: expected a Motion or (Motion, RigidBody or None), got "
                                 f"{type(item).__name__}")
        h = hexapod if payload is None else hexapod.with_payload(payload)
        summary.add(inverse_dynamics(h, motion, loads=loads, gravity=gravity))
    d = summary.as_dict()
    act = d.get("actuators")
    lim = limits or (hexapod.actuator.limits if hexapod.actuator is not None else None) or ActuatorLimits()
    lmin, lmax = stroke_bounds(hexapod, lim)
    rows = []
    for i, leg in enumerate(d["legs"]):
        for name, required, rating, unit, sense in _requirements(leg, act["legs"][i] if act else {}, lim, lmin[i], lmax[i]):
            if rating is None:
                continue
            margin = (1.0 - required / rating) if sense > 0 else (required / rating - 1.0)
            rows.append({"leg": i + 1, "quantity": name, "required": float(required), "rating": float(rating),
                         "unit": unit, "margin": float(margin), "passes": bool(margin >= 0)})
    if act and "supply_flow_needed_L_per_min" in act and lim.flow is not None:
        required = act["supply_flow_needed_L_per_min"] / 6e4
        rows.append({"leg": 0, "quantity": "total flow", "required": required, "rating": lim.flow, "unit": "m^3/s",
                     "margin": 1.0 - required / lim.flow, "passes": bool(required <= lim.flow)})
    return SizingResult(legs=d["legs"], actuators=act, checks=pd.DataFrame(rows, columns=["leg", "quantity", "required", "rating", "unit", "margin", "passes"]))


def _requirements(leg: dict, a: dict, lim: ActuatorLimits, lmin: float, lmax: float) -> list[tuple]:
    """(quantity, required, rating or None, unit, sense) of one leg, SI.

    ``leg`` and ``a`` are the leg's entries of the summary and of its actuator summary
    (empty without actuator models); ``sense`` is +1 for an upper bound, -1 for a lower one.
    The length limits count only when the stroke is bounded.
    """
    force = a.get("peak_actuator_force_N", leg["peak_force_N"])
    wanted = [
        ("min length", leg["min_length_m"], lmin if np.isfinite(lmax) else None, "m", -1),
        ("max length", leg["max_length_m"], lmax if np.isfinite(lmax) else None, "m", 1),
        ("speed", leg["peak_speed_m_per_s"], lim.speed, "m/s", 1),
        ("force", force, lim.force, "N", 1),
    ]
    if "peak_pressure_bar" in a:
        wanted.append(("pressure", a["peak_pressure_bar"] * 1e5, lim.pressure, "Pa", 1))
    if "peak_motor_torque_N_m" in a:
        wanted.append(("torque", a["peak_motor_torque_N_m"], lim.torque, "N m", 1))
        wanted.append(("motor speed", a["peak_motor_speed_rpm"] * 2 * np.pi / 60, lim.motor_speed, "rad/s", 1))
    return wanted
