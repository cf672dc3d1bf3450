"""Feasibility: which poses respect the limits, and how close they come to a singularity.

The limits a pose must respect:

* leg stroke: :class:`~hexadyn.ActuatorLimits` ``stroke``, falling back on the hexapod's
  ``leg_limits`` (:func:`stroke_bounds`);
* joint angles: :class:`JointLimits`, the largest angle between each leg and its joint's
  mounting axis, at the base and at the platform;
* leg-to-leg clearance: legs as capsules (segments B_i-A_i) of a diameter, which must not
  overlap;
* singularity: the condition number of the dimensionally scaled Jacobian (see
  :func:`scaled_condition_number`) must stay below ``max_condition``.

:func:`feasible` checks them batched over poses (numba kernels), so that millions of poses
cost seconds; :func:`check_motion` adds the speed and force ratings over a motion and names
the first sample that breaks a limit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .. import _kernels
from .._arrays import as_batch, as_float, as_instance, per_leg
from ..dynamics.inverse import STANDARD_GRAVITY, inverse_dynamics
from ..dynamics.summary import LegSummary
from ..errors import ModelError, MotionError
from ..kinematics.inverse import cond2, implausible, jacobian, leg_lengths, leg_vectors
from ..kinematics.motion import Motion
from ..kinematics.rotation import rpy_matrix
from ..kinematics.singular import find_crossing
from ..model.actuators import ActuatorLimits
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod, check_max_condition
from ..units import si_pose
from ..model.loads import ExternalLoad

__all__ = [
    "JointLimits",
    "Feasibility",
    "feasible",
    "check_motion",
    "MotionCheck",
    "scaled_condition_number",
    "nearest_singularity",
]

#: What each feasibility code means (index = code).
VIOLATIONS = ("ok", "leg too short", "leg too long", "base joint angle", "platform joint angle", "leg clearance", "singular")


@dataclass(frozen=True, eq=False)
class JointLimits:
    """Largest angle between each leg and its joint's mounting axis.

    Parameters
    ----------
    base_max_angle, platform_max_angle : float or (6,), [rad], optional
        None leaves that joint unchecked.
    base_axes : (3,) or (6, 3)
        Mounting axis of each base joint, base frame (default +z: the joint points up).
    platform_axes : (3,) or (6, 3)
        Mounting axis of each platform joint, platform frame (default -z: points down,
        towards the base).  The angle is measured between this axis and the leg as seen from
        the platform joint (pointing to the base).
    """

    base_max_angle: ArrayLike | None = None
    platform_max_angle: ArrayLike | None = None
    base_axes: ArrayLike = (0.0, 0.0, 1.0)
    platform_axes: ArrayLike = (0.0, 0.0, -1.0)

    def __post_init__(self):
        for name in ("base_axes", "platform_axes"):
            axes, single = as_batch(getattr(self, name), (3,), f"JointLimits.{name}", error=ModelError)
            if single:
                axes = np.tile(axes, (6, 1))
            if axes.shape != (6, 3):
                raise ModelError(f"JointLimits.{name}: expected (3,) or (6, 3) finite, got shape {axes.shape}")
            norm = np.linalg.norm(axes, axis=1)
            if np.any(norm == 0):
                raise ModelError(f"JointLimits.{name}: leg {int(np.argmin(norm)) + 1} has a zero axis")
            object.__setattr__(self, name, axes / norm[:, None])
        for name in ("base_max_angle", "platform_max_angle"):
            value = getattr(self, name)
            if value is None:
                continue
            arr = per_leg("JointLimits", name, value, "rad", positive=True, at_most=np.pi, dim="angle").copy()
            object.__setattr__(self, name, arr)

    def cosines(self) -> tuple[np.ndarray, np.ndarray]:
        """cos of the largest angles (-2 where unchecked), base and platform, (6,) each."""
        base = np.full(6, -2.0) if self.base_max_angle is None else np.cos(self.base_max_angle)
        plat = np.full(6, -2.0) if self.platform_max_angle is None else np.cos(self.platform_max_angle)
        return base, plat

    def angles(self, hexapod: Hexapod, pose: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Base and platform joint angles [rad] of poses (N, 6) -> two (N, 6) arrays."""
        q, _ = as_batch(pose, (6,), "pose")
        l = leg_vectors(hexapod, q)
        u = l / np.linalg.norm(l, axis=2, keepdims=True)
        base = np.arccos(np.clip(np.einsum("nij,ij->ni", u, self.base_axes), -1, 1))
        n_plat = np.einsum("nab,ib->nia", rpy_matrix(q[:, 3:]), self.platform_axes)
        plat = np.arccos(np.clip(-np.einsum("nij,nij->ni", u, n_plat), -1, 1))
        return base, plat


def design_args(hexapod, limits=None, joints=None, clearance=0.0, max_condition=None):
    """The arguments every design analysis shares, checked at its boundary (names each one).

    Returns ``(hexapod, limits, joints, clearance, max_condition)``; ``joints`` None becomes
    the default :class:`JointLimits`.
    """
    hexapod = as_hexapod(hexapod)
    if limits is not None:
        as_instance(limits, "limits", ActuatorLimits, error=ModelError, hint="or None")
    joints = JointLimits() if joints is None else as_instance(joints, "joints", JointLimits, error=ModelError)
    clearance = as_float(clearance, "clearance", dim="length", ge=0)
    max_condition = check_max_condition(max_condition, optional=True)
    return hexapod, limits, joints, clearance, max_condition


def stroke_bounds(hexapod: Hexapod, limits: ActuatorLimits | None) -> tuple[np.ndarray, np.ndarray]:
    """Shortest and longest leg lengths, (6,) each [m].

    From ``limits.stroke``, else the hexapod's ``leg_limits``, else 0 and inf (unchecked).
    """
    if limits is not None and limits.stroke is not None:
        arr = np.array(limits.stroke, dtype=float)
    elif hexapod.leg_limits is not None:
        arr = hexapod.leg_limits
    else:
        return np.zeros(6), np.full(6, np.inf)
    return np.ascontiguousarray(arr[:, 0]), np.ascontiguousarray(arr[:, 1])


@dataclass(frozen=True, eq=False)
class Feasibility:
    """Which poses respect every limit; for the others, the first limit broken.

    Attributes
    ----------
    ok : ndarray of bool, shape (N,)
    code : ndarray of int, shape (N,)
        Index into :data:`VIOLATIONS` (0 = feasible).
    leg : ndarray of int, shape (N,)
        The offending leg, 1-based (0 if feasible); for a clearance violation the first leg
        of the pair, with the second in ``other_leg``.
    other_leg : ndarray of int, shape (N,)
    """

    ok: np.ndarray
    code: np.ndarray
    leg: np.ndarray
    other_leg: np.ndarray

    def describe(self, sample: int) -> str:
        """What sample ``sample`` violates, in words."""
        c = int(self.code[sample])
        if c == 0:
            return "feasible"
        if c == 5:
            return f"legs {self.leg[sample]} and {self.other_leg[sample]} closer than the clearance diameter"
        if c == 6:
            return "singular (condition number above max_condition)"
        return f"leg {self.leg[sample]}: {VIOLATIONS[c]}"


def feasible(
    hexapod: Hexapod,
    pose: ArrayLike,
    limits: ActuatorLimits | None = None,
    *,
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    length_scale: float | None = None,
) -> Feasibility:
    """Check poses (6,) or (N, 6) against stroke, joint-angle, clearance and singularity limits.

    ``clearance`` is the legs' capsule diameter [m] (0: unchecked); ``max_condition`` bounds
    :func:`scaled_condition_number` (None: unchecked; it is the costly part).
    """
    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    lean = not float(clearance) > 0.0  # the common path: stroke and joint angles, SIMD lanes
    # a plain float64 (N, 6) array goes to the lean kernel as it is (it checks finiteness)
    plain = lean and type(pose) is np.ndarray and pose.dtype == np.float64 and pose.ndim == 2 and \
        pose.shape[0] >= 1 and pose.shape[1] == 6 and pose.flags.c_contiguous
    q = pose if plain else as_batch(si_pose(pose, "pose"), (6,), "pose")[0]
    lmin, lmax = stroke_bounds(hexapod, limits)
    bc, pc = joints.cosines()
    n = q.shape[0]
    if lean:
        code, leg, other = np.empty(n, np.int64), np.empty(n, np.int64), np.empty(n, np.int64)
        if _kernels.feasibility_lean(q, hexapod.platform_joints, hexapod.base_joints, lmin, lmax, joints.base_axes, bc,
                                     joints.platform_axes, pc, code, leg, other):
            as_batch(q, (6,), "pose")  # not finite: raises the validation's error
    else:
        code = np.empty(n, np.int8)
        leg = np.empty(n, np.int8)
        _kernels.feasibility_batch(q, hexapod.platform_joints, hexapod.base_joints, lmin, lmax, joints.base_axes, bc,
                                   joints.platform_axes, pc, float(clearance), code, leg)
        code = code.astype(np.int64)
        leg = leg.astype(np.int64)
        other = np.where(code == 5, leg % 8 + 1, 0)
        leg = np.where(code == 5, leg // 8 + 1, np.where(code > 0, leg + 1, 0))
    if max_condition is not None:
        check = np.flatnonzero(code == 0)
        if check.size:
            # cheap exact 1-norm screen; the 2-norm decides where cond_1 >= max / 6
            c1 = np.empty(check.size)
            _kernels.scaled_cond1_batch(np.ascontiguousarray(q[check]), hexapod.platform_joints, hexapod.base_joints,
                                        _length_scale(hexapod, length_scale), c1)
            close = check[~(c1 < max_condition / 6.0)]
            if close.size:
                cond = scaled_condition_number(hexapod, q[close], length_scale=length_scale)
                code[close[~(cond <= max_condition)]] = 6
    return Feasibility(ok=code == 0, code=code, leg=leg, other_leg=other)


def scaled_condition_number(hexapod: Hexapod, pose: ArrayLike, *, length_scale: float | None = None) -> np.ndarray:
    """2-norm condition number of the dimensionally consistent Jacobian, (N,) or scalar.

    The twist Jacobian mixes m/m (translation) and m/rad (rotation) columns; multiplying the
    rotation columns by ``1 / length_scale`` makes every entry dimensionless, so the
    condition number no longer depends on the unit of length.  ``length_scale`` defaults to
    the platform's characteristic length: the mean distance of the platform joints from O'.
    """
    hexapod = as_hexapod(hexapod)
    q, single = as_batch(pose, (6,), "pose")
    Lc = _length_scale(hexapod, length_scale)
    J = jacobian(hexapod, q)
    J[:, :, 3:] /= Lc
    c = cond2(J)
    return float(c[0]) if single else c


def _length_scale(hexapod: Hexapod, length_scale: float | None) -> float:
    if length_scale is None:
        return float(np.linalg.norm(hexapod.platform_joints, axis=1).mean())
    return as_float(length_scale, "length_scale", dim="length", positive=True)


def nearest_singularity(hexapod: Hexapod, motion: Motion, *, length_scale: float | None = None) -> dict:
    """The sample of a motion closest to a singularity (largest scaled condition number)."""
    as_instance(motion, "motion", Motion)
    c = scaled_condition_number(hexapod, motion.pose, length_scale=length_scale)
    i = int(np.argmax(c))
    return {"sample": i, "time_s": float(motion.time[i]), "condition_number": float(c[i]), "pose": motion.pose[i].copy()}


@dataclass(frozen=True)
class MotionCheck:
    """Result of :func:`check_motion`: None fields when the motion is feasible."""

    feasible: bool
    sample: int | None = None
    time: float | None = None
    leg: int | None = None
    limit: str | None = None
    value: float | None = None
    bound: float | None = None
    message: str = "every sample respects every limit"


def check_motion(
    hexapod: Hexapod,
    motion: Motion,
    limits: ActuatorLimits | None = None,
    *,
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    loads=(),
    gravity=STANDARD_GRAVITY,
) -> MotionCheck:
    """Does a motion respect stroke, joint, clearance, singularity, speed and force limits?

    Returns the first violating sample (earliest in time; at equal times the geometric
    limits first), its leg, the limit, the value and the bound.  A continuous motion is
    checked between its samples too: a singular pose crossed between two samples (det J
    changes sign, or the unscaled condition number passes ``MAX_CONDITION``) is a
    "singular" violation at the sample before it, and the speed and force ratings are
    checked against the continuous-time peaks (:class:`~hexadyn.dynamics.summary.LegSummary`).
    """
    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    as_instance(motion, "motion", Motion, error=MotionError, hint="see Motion.at_rest for poses")
    feas = feasible(hexapod, motion.pose, limits, joints=joints, clearance=clearance, max_condition=max_condition)
    # the ratings are checked only before the first geometric violation: a rating broken
    # there is earlier, so it wins; otherwise the geometric violation is the first
    upto = len(motion) if feas.ok.all() else int(np.argmax(~feas.ok))
    odd = _implausible(hexapod, motion, limits)
    if odd is not None and odd[0] < upto:
        upto = odd[0]
    else:
        odd = None
    crossing = find_crossing(hexapod, motion, MAX_CONDITION) if motion.is_continuous else None
    cross_at = None
    if crossing is not None:
        cross_at = min(max(int(np.searchsorted(motion.time, crossing[0], side="right")) - 1, 0), len(motion) - 1)
        if cross_at >= upto:
            cross_at = None
        elif odd is not None and odd[0] <= cross_at + 1:
            cross_at = None  # the implausible pose right after it is the cause: report that
    rating = _first_rating_violation(hexapod, motion, limits, upto if cross_at is None else cross_at + 1, loads, gravity)
    if rating is not None:
        n, i, name, value, bound, unit = rating
        t = float(motion.time[n])
        msg = f"sample {n} (t = {t:.6g} s): leg {i + 1} {name} {value:.6g} {unit} exceeds the rating {bound:.6g} {unit}"
        return MotionCheck(False, n, t, i + 1, name, value, bound, msg)
    if cross_at is not None:
        a, b, c = crossing
        msg = (f"sample {cross_at} (t = {motion.time[cross_at]:.6g} s): the motion passes a singular pose between "
               f"t = {a:.12g} and {b:.12g} s (condition number {c:.3g})")
        return MotionCheck(False, cross_at, float(a), None, "singular", float(c), float(MAX_CONDITION), msg)
    if odd is not None:
        n, leg, what, _ = odd
        t = float(motion.time[n])
        return MotionCheck(False, n, t, leg, "implausible", message=f"sample {n} (t = {t:.6g} s): implausible pose "
                           f"(no stroke limits): {what}")
    if upto < len(motion):
        return _geometric_violation(hexapod, motion, limits, feas, upto)
    return MotionCheck(True)


def _implausible(hexapod, motion, limits):
    """Without stroke limits, the first physically implausible sample (see
    :func:`hexadyn.kinematics.inverse.check_reachable`) as (sample, leg, what, count), or None."""
    if hexapod.leg_limits is not None or (limits is not None and limits.stroke is not None):
        return None
    J = jacobian(hexapod, motion.pose)
    return implausible(hexapod, np.linalg.norm(leg_vectors(hexapod, motion.pose), axis=-1), J)


def _first_rating_violation(hexapod, motion, limits, upto, loads, gravity):
    """The earliest sample before ``upto`` over the speed or force rating, or None.

    Returns (sample, leg index 0-5, "speed" or "force", value, rating, unit); at the same
    sample the speed is reported first, and the lowest leg.
    """
    if limits is None or (limits.speed is None and limits.force is None) or upto == 0:
        return None
    res = inverse_dynamics(hexapod, motion[:upto], loads=_slice_loads(loads, upto), gravity=gravity, on_singular="nan")
    F = res.actuation.force if res.actuation is not None else res.leg_forces
    checks = []
    if limits.speed is not None:
        checks.append(("speed", np.abs(res.leg_velocities), limits.speed, "m/s"))
    if limits.force is not None:
        checks.append(("force", np.where(np.isnan(F), np.inf, np.abs(F)), limits.force, "N"))
    first = None
    for name, value, bound, unit in checks:
        bad = value > bound
        if bad.any():
            n, i = np.argwhere(bad)[0]
            if first is None or n < first[0]:
                first = (int(n), int(i), name, float(value[n, i]), float(bound), unit)
    if first is None and res.analysis is not None and not res.singular.any():
        first = _between_samples(res, checks)
    return first


def _between_samples(res, checks):
    """A rating broken between samples only (continuous-time peak over it), or None.

    Named at the sample nearest the peak (for the force: at the peak's time).
    """
    d = LegSummary()
    d.add(res)
    s = d.as_dict()
    act = {leg["leg"]: leg for leg in s.get("actuators", {}).get("legs", [])}
    for name, value, bound, unit in checks:
        for leg in s["legs"]:
            i = leg["leg"] - 1
            peak = leg["peak_speed_m_per_s"] if name == "speed" else act.get(i + 1, {}).get("peak_actuator_force_N", leg["peak_force_N"])
            if peak > bound:
                if name == "force" and i + 1 not in act:
                    n = int(np.argmin(np.abs(res.time - leg["peak_force_time_s"])))
                else:
                    n = int(np.argmax(value[:, i]))
                return (n, i, name, float(peak), float(bound), unit)
    return None


def _geometric_violation(hexapod, motion, limits, feas: Feasibility, n: int) -> MotionCheck:
    """The :class:`MotionCheck` of sample ``n``, which breaks a geometric limit."""
    t = float(motion.time[n])
    leg = int(feas.leg[n])
    name = VIOLATIONS[int(feas.code[n])]
    value = bound = None
    if feas.code[n] in (1, 2):
        lmin, lmax = stroke_bounds(hexapod, limits)
        value = float(leg_lengths(hexapod, motion.pose[n])[leg - 1])
        bound = float(lmin[leg - 1] if feas.code[n] == 1 else lmax[leg - 1])
    msg = f"sample {n} (t = {t:.6g} s): {feas.describe(n)}" + (f" ({value:.6g} m, limit {bound:.6g} m)" if value is not None else "")
    return MotionCheck(False, n, t, leg, name, value, bound, msg)


def _slice_loads(loads, n):
    out = []
    for ld in loads:
        if ld.samples == 1:
            out.append(ld)
        else:
            m = ld.moment if ld.moment.shape[0] == 1 else ld.moment[:n]
            out.append(ExternalLoad(ld.force[:n] if ld.force.shape[0] > 1 else ld.force, m, ld.point, ld.frame, ld.name))
    return out
