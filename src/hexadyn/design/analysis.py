"""Design support: feasibility, workspace, dexterity, motion envelope, payload capacity, sizing.

Every analysis takes the hexapod and the limits it must respect:

* leg stroke, speed and force ratings: :class:`~hexadyn.ActuatorLimits` (``stroke`` falls
  back on the hexapod's ``leg_limits``);
* joint angles: :class:`JointLimits`, the largest angle between each leg and its joint's
  mounting axis, at the base and at the platform;
* leg-to-leg clearance: legs as capsules (segments B_i-A_i) of a diameter, which must not
  overlap;
* singularity: the condition number of the dimensionally scaled Jacobian (see
  :func:`scaled_condition_number`) must stay below ``max_condition``.

All are batched over poses (numba kernels) so that millions of poses cost seconds.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from .. import _kernels
from .._arrays import as_batch
from ..model.actuators import ActuatorLimits
from ..dynamics.inverse import STANDARD_GRAVITY, inverse_dynamics
from ..errors import HexadynError, ModelError
from ..model.hexapod import Hexapod
from ..model.rigid_body import RigidBody
from ..kinematics.inverse import _cond2, jacobian
from ..kinematics.motion import AXES, Motion, Sinusoid, axis_index
from .stiffness import stiffness_violation

__all__ = [
    "JointLimits",
    "Feasibility",
    "feasible",
    "check_motion",
    "MotionCheck",
    "scaled_condition_number",
    "nearest_singularity",
    "WorkspaceResult",
    "workspace_volume",
    "orientation_workspace",
    "travel_ranges",
    "inscribed_sphere",
    "inscribed_box",
    "EnvelopeResult",
    "motion_envelope",
    "CapacityResult",
    "payload_capacity",
    "SizingResult",
    "size_actuators",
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
            axes = np.array(getattr(self, name), dtype=float)
            if axes.shape == (3,):
                axes = np.tile(axes, (6, 1))
            if axes.shape != (6, 3) or not np.all(np.isfinite(axes)):
                raise ModelError(f"JointLimits.{name}: expected (3,) or (6, 3) finite, got shape {axes.shape}")
            norm = np.linalg.norm(axes, axis=1)
            if np.any(norm == 0):
                raise ModelError(f"JointLimits.{name}: leg {int(np.argmin(norm)) + 1} has a zero axis")
            object.__setattr__(self, name, axes / norm[:, None])
        for name in ("base_max_angle", "platform_max_angle"):
            value = getattr(self, name)
            if value is None:
                continue
            arr = np.broadcast_to(np.array(value, dtype=float), (6,)).copy()
            if not np.all((arr > 0) & (arr <= np.pi)):
                raise ModelError(f"JointLimits.{name}: every angle must be in (0, pi] rad, got {arr.tolist()}")
            object.__setattr__(self, name, arr)

    def cosines(self) -> tuple[np.ndarray, np.ndarray]:
        """cos of the largest angles (-2 where unchecked), base and platform, (6,) each."""
        base = np.full(6, -2.0) if self.base_max_angle is None else np.cos(self.base_max_angle)
        plat = np.full(6, -2.0) if self.platform_max_angle is None else np.cos(self.platform_max_angle)
        return base, plat

    def angles(self, hexapod: Hexapod, pose: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
        """Base and platform joint angles [rad] of poses (N, 6) -> two (N, 6) arrays."""
        from ..kinematics.inverse import leg_vectors
        from ..kinematics.rotation import rpy_matrix

        q, _ = as_batch(pose, (6,), "pose")
        l = leg_vectors(hexapod, q)
        u = l / np.linalg.norm(l, axis=2, keepdims=True)
        base = np.arccos(np.clip(np.einsum("nij,ij->ni", u, self.base_axes), -1, 1))
        n_plat = np.einsum("nab,ib->nia", rpy_matrix(q[:, 3:]), self.platform_axes)
        plat = np.arccos(np.clip(-np.einsum("nij,nij->ni", u, n_plat), -1, 1))
        return base, plat


def _stroke(hexapod: Hexapod, limits: ActuatorLimits | None) -> tuple[np.ndarray, np.ndarray]:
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
    q, _ = as_batch(pose, (6,), "pose")
    lmin, lmax = _stroke(hexapod, limits)
    joints = joints or JointLimits()
    bc, pc = joints.cosines()
    n = q.shape[0]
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
    q, single = as_batch(pose, (6,), "pose")
    Lc = _length_scale(hexapod, length_scale)
    J = jacobian(hexapod, q)
    J[:, :, 3:] /= Lc
    c = _cond2(J)
    return float(c[0]) if single else c


def _length_scale(hexapod: Hexapod, length_scale: float | None) -> float:
    Lc = float(np.linalg.norm(hexapod.platform_joints, axis=1).mean()) if length_scale is None else float(length_scale)
    if not Lc > 0:
        raise ValueError(f"length_scale: must be > 0 m, got {length_scale!r}")
    return Lc


def nearest_singularity(hexapod: Hexapod, motion: Motion, *, length_scale: float | None = None) -> dict:
    """The sample of a motion closest to a singularity (largest scaled condition number)."""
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
    limits first), its leg, the limit, the value and the bound.
    """
    feas = feasible(hexapod, motion.pose, limits, joints=joints, clearance=clearance, max_condition=max_condition)
    first = {}
    if not feas.ok.all():
        n = int(np.argmax(~feas.ok))
        first["geometry"] = n
    speed_force = None
    if limits is not None and (limits.speed is not None or limits.force is not None):
        upto = first.get("geometry", len(motion))
        if upto > 0:
            res = inverse_dynamics(hexapod, motion[:upto], loads=_slice_loads(loads, upto), gravity=gravity, on_singular="nan")
            F = res.actuation.force if res.actuation is not None else res.leg_forces
            checks = []
            if limits.speed is not None:
                checks.append(("speed", np.abs(res.leg_velocities), limits.speed, "m/s"))
            if limits.force is not None:
                checks.append(("force", np.where(np.isnan(F), np.inf, np.abs(F)), limits.force, "N"))
            for name, value, bound, unit in checks:
                bad = value > bound
                if bad.any():
                    n, i = np.argwhere(bad)[0]
                    if speed_force is None or n < speed_force[0]:
                        speed_force = (int(n), int(i), name, float(value[n, i]), float(bound), unit)
    candidates = []
    if "geometry" in first:
        n = first["geometry"]
        candidates.append((n, 0, feas))
    if speed_force is not None:
        candidates.append((speed_force[0], 1, speed_force))
    if not candidates:
        return MotionCheck(True)
    n, kind, info = min(candidates, key=lambda c: (c[0], c[1]))
    t = float(motion.time[n])
    if kind == 0:
        lmin, lmax = _stroke(hexapod, limits)
        leg = int(feas.leg[n])
        name = VIOLATIONS[int(feas.code[n])]
        value = bound = None
        if feas.code[n] in (1, 2):
            from ..kinematics.inverse import leg_lengths

            value = float(leg_lengths(hexapod, motion.pose[n])[leg - 1])
            bound = float(lmin[leg - 1] if feas.code[n] == 1 else lmax[leg - 1])
        msg = f"sample {n} (t = {t:.6g} s): {feas.describe(n)}" + (f" ({value:.6g} m, limit {bound:.6g} m)" if value is not None else "")
        return MotionCheck(False, n, t, leg, name, value, bound, msg)
    n, i, name, value, bound, unit = info
    msg = f"sample {n} (t = {t:.6g} s): leg {i + 1} {name} {value:.6g} {unit} exceeds the rating {bound:.6g} {unit}"
    return MotionCheck(False, n, t, i + 1, name, value, bound, msg)


def _slice_loads(loads, n):
    from ..model.loads import ExternalLoad

    out = []
    for ld in loads:
        if ld.samples == 1:
            out.append(ld)
        else:
            m = ld.moment if ld.moment.shape[0] == 1 else ld.moment[:n]
            out.append(ExternalLoad(ld.force[:n] if ld.force.shape[0] > 1 else ld.force, m, ld.point, ld.frame, ld.name))
    return out


# -- workspace ---------------------------------------------------------------------------


def _position_box(hexapod: Hexapod, orientation: np.ndarray, lmax: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A box certainly containing every reachable position of O' at this orientation.

    Leg i reaches p only if |p + R a_i - b_i| <= Lmax_i: p lies in the ball of radius Lmax_i
    about c_i = b_i - R a_i; the box bounds the intersection of the balls.  The platform stays
    on its neutral side of the base: if every leg points up from its base joint at the neutral
    pose, every platform joint stays above its base joint (p_z > max_i c_i,z), and the mirror
    image of the workspace below the base, which the leg lengths alone would allow, is cut
    off (likewise for a hanging hexapod).
    """
    if not np.all(np.isfinite(lmax)):
        raise ModelError("workspace: needs a maximum leg length (ActuatorLimits.stroke or the hexapod's leg_limits)")
    from ..kinematics.rotation import rpy_matrix

    c = hexapod.base_joints - hexapod.platform_joints @ rpy_matrix(orientation).T
    lo = (c - lmax[:, None]).max(axis=0)
    hi = (c + lmax[:, None]).min(axis=0)
    up = hexapod.neutral_jacobian[:, 2]  # z components of the legs' unit vectors
    if np.all(up > 0):
        lo[2] = max(lo[2], float(c[:, 2].max()))
    elif np.all(up < 0):
        hi[2] = min(hi[2], float(c[:, 2].min()))
    return lo, hi


@dataclass(frozen=True, eq=False)
class WorkspaceResult:
    """Constant-orientation workspace: volume with its standard error, and a point sample.

    Attributes
    ----------
    volume : float, [m^3]
    standard_error : float, [m^3]
        From ``replicates`` independently scrambled Sobol point sets (randomised quasi-Monte
        Carlo): the standard deviation of their estimates over sqrt(replicates).
    box : (2, 3) ndarray, [m]
        The sampled box (lower and upper corner), which contains the whole workspace.
    points : (M, 3) ndarray, [m]
        Feasible sample points (for plotting).
    orientation : (3,) ndarray, [rad]
    """

    volume: float
    standard_error: float
    box: np.ndarray
    points: np.ndarray
    orientation: np.ndarray
    samples: int
    _check: object = field(repr=False, default=None)

    @property
    def relative_error(self) -> float:
        """standard_error / volume."""
        return self.standard_error / self.volume if self.volume > 0 else np.inf

    def slice(self, axis: str = "z", value: float | None = None, resolution: int = 200):
        """Feasibility on a plane through the workspace: (u, v, mask) for contour plots.

        ``axis`` is the normal ("x", "y" or "z"); ``value`` the plane's coordinate [m]
        (default: the neutral pose's).  Returns the two in-plane coordinate vectors [m] and a
        boolean (resolution, resolution) mask (rows = second coordinate).
        """
        k = "xyz".index(axis)
        others = [j for j in range(3) if j != k]
        u = np.linspace(self.box[0, others[0]], self.box[1, others[0]], resolution)
        v = np.linspace(self.box[0, others[1]], self.box[1, others[1]], resolution)
        U, V = np.meshgrid(u, v)
        pts = np.empty((U.size, 3))
        pts[:, others[0]] = U.ravel()
        pts[:, others[1]] = V.ravel()
        pts[:, k] = self._check["neutral"][k] if value is None else value
        mask = self._check["fn"](pts).reshape(U.shape)
        return u, v, mask


def workspace_volume(
    hexapod: Hexapod,
    limits: ActuatorLimits | None = None,
    orientation: ArrayLike = (0.0, 0.0, 0.0),
    *,
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    samples: int = 2**20,
    replicates: int = 8,
    seed: int = 0,
    keep_points: int = 20_000,
) -> WorkspaceResult:
    """Volume of the constant-orientation workspace (positions of O' where every limit holds).

    Only positions on the neutral side of the base count (every leg pointing up from its base
    joint for an upright hexapod): the leg lengths alone would also admit a mirror image of
    the workspace below the base, which no real platform reaches.

    Parameters
    ----------
    orientation : (3,), [rad]
        Roll, pitch, yaw held fixed.
    samples : int
        Total number of sample points (split over the replicates).
    replicates : int
        Independent scrambles of the Sobol sequence, for the error estimate (>= 2).

    Notes
    -----
    Randomised quasi-Monte Carlo over a box that provably contains the workspace (from the
    maximum leg lengths); its error falls faster than 1 / sqrt(samples) for smooth boundaries.
    """
    from scipy.stats import qmc

    if replicates < 2:
        raise ValueError(f"replicates: need at least 2 for an error estimate, got {replicates}")
    rpy = np.asarray(orientation, dtype=float)
    lmin, lmax = _stroke(hexapod, limits)
    lo, hi = _position_box(hexapod, rpy, lmax)
    if np.any(hi <= lo):
        return WorkspaceResult(0.0, 0.0, np.array([lo, hi]), np.empty((0, 3)), rpy, 0)
    box_volume = float(np.prod(hi - lo))

    def check(points):
        poses = np.concatenate([points, np.broadcast_to(rpy, (points.shape[0], 3))], axis=1)
        return feasible(hexapod, poses, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok

    per = max(1, int(samples) // replicates)
    m = int(np.ceil(np.log2(per)))
    estimates = []
    kept = []
    for r in range(replicates):
        u = qmc.Sobol(d=3, scramble=True, seed=np.random.default_rng([seed, r])).random_base2(m)
        pts = lo + u * (hi - lo)
        ok = check(pts)
        estimates.append(ok.mean() * box_volume)
        if sum(k.shape[0] for k in kept) < keep_points:
            kept.append(pts[ok][: keep_points // replicates + 1])
    est = np.array(estimates)
    return WorkspaceResult(
        volume=float(est.mean()),
        standard_error=float(est.std(ddof=1) / np.sqrt(replicates)),
        box=np.array([lo, hi]),
        points=np.concatenate(kept) if kept else np.empty((0, 3)),
        orientation=rpy,
        samples=replicates * 2**m,
        _check={"fn": check, "neutral": hexapod.neutral_pose[:3]},
    )


def orientation_workspace(
    hexapod: Hexapod,
    limits: ActuatorLimits | None = None,
    position: ArrayLike | None = None,
    *,
    bounds: ArrayLike = (np.pi / 2, np.pi / 2, np.pi),
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    samples: int = 2**18,
    seed: int = 0,
) -> dict:
    """Reachable roll-pitch-yaw set at a fixed position of O' (default: the neutral one).

    Samples the box ``|roll|, |pitch|, |yaw| <= bounds`` [rad] and returns the feasible
    fraction, its volume in roll-pitch-yaw coordinates [rad^3], the feasible sample
    orientations, and the single-axis ranges (largest rotation about each axis alone, from
    :func:`travel_ranges`).
    """
    from scipy.stats import qmc

    p = hexapod.neutral_pose[:3] if position is None else np.asarray(position, dtype=float)
    b = np.asarray(bounds, dtype=float)
    u = qmc.Sobol(d=3, scramble=True, seed=seed).random_base2(int(np.ceil(np.log2(samples))))
    rpy = (2 * u - 1) * b
    poses = np.concatenate([np.broadcast_to(p, (rpy.shape[0], 3)), rpy], axis=1)
    ok = feasible(hexapod, poses, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok
    start = np.concatenate([p, hexapod.neutral_pose[3:]])
    ranges = travel_ranges(hexapod, limits, joints=joints, clearance=clearance, max_condition=max_condition,
                           axes=("roll", "pitch", "yaw"), start=start)
    return {
        "position_m": p.tolist(),
        "fraction": float(ok.mean()),
        "volume_rad3": float(ok.mean() * np.prod(2 * b)),
        "orientations": rpy[ok],
        "ranges_rad": ranges,
    }


def travel_ranges(
    hexapod: Hexapod,
    limits: ActuatorLimits | None = None,
    *,
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    axes: Sequence[str] = AXES,
    start: ArrayLike | None = None,
    span: float | None = None,
    steps: int = 2000,
    tol: float = 1e-7,
) -> dict[str, tuple[float, float]]:
    """Single-axis travel from the neutral pose: what vendors quote as "travel ranges".

    For each axis, the largest negative and positive excursion [m or rad] such that every
    pose on the straight path from the neutral pose (or ``start``) is feasible, all other
    axes held.
    The path is scanned in ``steps`` steps up to ``span`` (default 2 x the largest leg length
    for translations, pi for rotations), then the first crossing is refined by bisection to
    ``tol``.
    """
    lmin, lmax = _stroke(hexapod, limits)
    q0 = hexapod.neutral_pose if start is None else np.asarray(start, dtype=float)
    out = {}
    for axis in axes:
        j = axis_index(axis)
        reach = span if span is not None else (np.pi if j >= 3 else 2.0 * float(np.max(np.where(np.isfinite(lmax), lmax, hexapod.neutral_leg_lengths * 4))))
        ends = []
        for sign in (-1.0, 1.0):
            s = np.linspace(0.0, reach, steps + 1)
            poses = np.tile(q0, (s.size, 1))
            poses[:, j] += sign * s
            ok = feasible(hexapod, poses, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok
            if not ok[0]:
                ends.append(0.0)
                continue
            bad = np.flatnonzero(~ok)
            if bad.size == 0:
                ends.append(sign * reach)
                continue
            a, b = s[bad[0] - 1], s[bad[0]]
            while b - a > tol:
                mid = 0.5 * (a + b)
                pose = q0.copy()
                pose[j] += sign * mid
                if feasible(hexapod, pose, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok[0]:
                    a = mid
                else:
                    b = mid
            ends.append(sign * a)
        out[AXES[j]] = (float(ends[0]), float(ends[1]))
    return out


def _ball_points(n: int, seed: int) -> np.ndarray:
    """Points filling the unit ball (Sobol, uniform in volume) plus a Fibonacci sphere."""
    from scipy.stats import qmc

    u = qmc.Sobol(d=3, scramble=True, seed=seed).random_base2(int(np.ceil(np.log2(n))))
    g = 2 * u - 1
    inside = g[(g**2).sum(1) <= 1.0]
    k = np.arange(n // 4) + 0.5
    phi = np.arccos(1 - 2 * k / k.size)
    theta = np.pi * (1 + 5**0.5) * k
    shell = np.column_stack([np.cos(theta) * np.sin(phi), np.sin(theta) * np.sin(phi), np.cos(phi)])
    return np.concatenate([inside, shell])


def _largest(check, shape_points: np.ndarray, upper: float, tol: float) -> float:
    """Largest scale r in [0, upper] with every point ``r * shape_points`` feasible (bisection)."""
    if not check(shape_points * 0.0).all():
        return 0.0
    a, b = 0.0, upper
    if check(shape_points * b).all():
        return b
    while b - a > tol:
        mid = 0.5 * (a + b)
        if check(shape_points * mid).all():
            a = mid
        else:
            b = mid
    return a


def inscribed_sphere(
    hexapod: Hexapod,
    limits: ActuatorLimits | None = None,
    *,
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    points: int = 8192,
    tol: float = 1e-6,
    seed: int = 0,
) -> float:
    """Radius [m] of the largest ball of positions about the neutral one, orientation fixed.

    Feasibility is tested on ``points`` sample points filling the ball and its surface;
    bisection on the radius to ``tol``.
    """
    pts = _ball_points(points, seed)
    q0 = hexapod.neutral_pose

    def check(p):
        poses = np.tile(q0, (p.shape[0], 1))
        poses[:, :3] += p
        return feasible(hexapod, poses, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok

    reach = min(abs(v) for pair in travel_ranges(hexapod, limits, joints=joints, clearance=clearance, max_condition=max_condition, axes=("x", "y", "z")).values() for v in pair)
    return _largest(check, pts, reach, tol)


def inscribed_box(
    hexapod: Hexapod,
    limits: ActuatorLimits | None = None,
    *,
    aspect: ArrayLike = (1.0, 1.0, 1.0),
    joints: JointLimits | None = None,
    clearance: float = 0.0,
    max_condition: float | None = None,
    resolution: int = 9,
    tol: float = 1e-6,
) -> np.ndarray:
    """Half-widths [m] of the largest box of positions centred on the neutral one.

    The box's half-widths are ``s * aspect``; ``s`` is found by bisection, testing a
    ``resolution``^3 grid through the box (faces, edges and corners included).
    """
    g = np.linspace(-1, 1, resolution)
    pts = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3) * np.asarray(aspect, dtype=float)
    q0 = hexapod.neutral_pose

    def check(p):
        poses = np.tile(q0, (p.shape[0], 1))
        poses[:, :3] += p
        return feasible(hexapod, poses, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok

    reach = min(abs(v) for pair in travel_ranges(hexapod, limits, joints=joints, clearance=clearance, max_condition=max_condition, axes=("x", "y", "z")).values() for v in pair)
    s = _largest(check, pts, reach / max(float(np.max(aspect)), 1e-12), tol)
    return s * np.asarray(aspect, dtype=float)


# -- motion envelope ---------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class EnvelopeResult:
    """Largest sinusoidal amplitude per axis and frequency, and the limit that binds.

    ``table`` is a pandas DataFrame with columns ``axis``, ``frequency_Hz``, ``amplitude``
    (m or rad), ``amplitude_unit``, ``peak_velocity`` (m/s or rad/s), ``peak_acceleration``
    (m/s^2 or rad/s^2) and ``binding`` (stroke, joint, clearance, singular, frequency, stiffness,
    speed, force).
    """

    table: object

    def amplitude(self, axis: str, frequency: float) -> float:
        t = self.table
        row = t[(t.axis == AXES[axis_index(axis)]) & np.isclose(t.frequency_Hz, frequency)]
        return float(row.amplitude.iloc[0])


def _sinusoid_motion(hexapod, axis, amplitude, frequency, samples):
    t = np.arange(samples) / (samples * frequency)
    return Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, frequency)}, time=t)


def _envelope_violation(hexapod, limits, motion, joints, clearance, max_condition, loads, gravity) -> str | None:
    feas = feasible(hexapod, motion.pose, limits, joints=joints, clearance=clearance, max_condition=max_condition)
    if not feas.ok.all():
        code = int(feas.code[np.argmax(~feas.ok)])
        return {1: "stroke", 2: "stroke", 3: "joint", 4: "joint", 5: "clearance", 6: "singular"}[code]
    binding = stiffness_violation(hexapod, limits, motion.pose, loads=loads, gravity=gravity)
    if binding is not None:
        return binding
    if limits is None or (limits.speed is None and limits.force is None):
        return None
    res = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity, on_singular="nan")
    if res.singular.any():
        return "singular"
    if limits.speed is not None and np.abs(res.leg_velocities).max() > limits.speed:
        return "speed"
    F = res.actuation.force if res.actuation is not None else res.leg_forces
    if limits.force is not None and np.abs(F).max() > limits.force:
        return "force"
    return None


def _bisect_amplitude(violation, top, rtol, samples, start=0.0):
    """Largest amplitude in [start, top] with no violation, and the limit broken just above."""
    binding = violation(top) if top > 0 else "stroke"
    if binding is None:
        # the single-axis travel range binds: name the limit just beyond it
        return top, violation(top * (1.0 + 10 * rtol) + 1e-9) or "stroke"
    lo, hi = start, top
    if lo > 0 and violation(lo) is not None:
        lo = 0.0
    while hi - lo > rtol * hi:
        mid = 0.5 * (lo + hi)
        v = violation(mid)
        if v is None:
            lo = mid
        else:
            hi, binding = mid, v
    return lo, binding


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
    inertia, friction and loads included), against the speed and force ratings.  Bisection
    on the amplitude to ``rtol`` (relative), then again on a 16 times finer time grid near
    the result; the reported amplitude keeps a margin of ``2 (pi / n)^2`` (relative, n the
    fine grid's samples per period) for peaks between samples.  ``binding`` names the limit
    broken just above it.

    Notes
    -----
    Bisection assumes that a larger amplitude never becomes feasible again, true for stroke,
    speed and (in practice) force limits.  The upper end of the search is the single-axis
    travel range.
    """
    import pandas as pd

    rows = []
    ranges = travel_ranges(hexapod, limits, joints=joints, clearance=clearance, max_condition=max_condition, axes=axes)
    for axis in axes:
        name = AXES[axis_index(axis)]
        neg, pos = ranges[name]
        top = min(-neg, pos)
        for f in np.atleast_1d(np.asarray(frequencies, dtype=float)):
            def violation(A):
                return _envelope_violation(hexapod, limits, _sinusoid_motion(hexapod, name, A, f, samples_per_period),
                                           joints, clearance, max_condition, loads, gravity)

            amp, binding = _bisect_amplitude(violation, top, rtol, samples_per_period)
            # the peak of a sampled sinusoid falls short of the true peak by up to about
            # (pi / n)^2 / 2 relative: refine on a grid 16 times finer, then keep that margin
            fine = 16 * samples_per_period

            def violation_fine(A):
                return _envelope_violation(hexapod, limits, _sinusoid_motion(hexapod, name, A, f, fine),
                                           joints, clearance, max_condition, loads, gravity)

            if amp > 0:
                amp, binding_fine = _bisect_amplitude(violation_fine, min(top, amp * (1 + 100 * rtol)), rtol, fine, start=amp * (1 - 100 * rtol))
                binding = binding_fine or binding
                amp /= 1.0 + 2.0 * (np.pi / fine) ** 2
            w = 2 * np.pi * f
            rows.append({"axis": name, "frequency_Hz": float(f), "amplitude": amp,
                         "amplitude_unit": "rad" if name in ("roll", "pitch", "yaw") else "m",
                         "peak_velocity": amp * w, "peak_acceleration": amp * w * w, "binding": binding})
    return EnvelopeResult(pd.DataFrame(rows))


# -- payload capacity and sizing ---------------------------------------------------------


@dataclass(frozen=True, eq=False)
class CapacityResult:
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
        Where that minimum is.
    """

    mass: np.ndarray
    leg: np.ndarray
    capacity: float
    sample: int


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
    """
    if limits is None or limits.force is None:
        raise ModelError("payload_capacity: needs ActuatorLimits(force=...)")
    motion = Motion.at_rest(hexapod.neutral_pose) if motion is None else motion
    F0 = _actuator_force(hexapod, motion, loads, gravity)
    F1 = _actuator_force(hexapod.with_payload(RigidBody.point_mass(1.0, com)), motion, loads, gravity) - F0
    Fmax = limits.force
    with np.errstate(divide="ignore", invalid="ignore"):
        m_leg = np.where(F1 > 0, (Fmax - F0) / F1, np.where(F1 < 0, (-Fmax - F0) / F1, np.inf))
    m_leg = np.where(np.abs(F0) > Fmax, 0.0, m_leg)
    leg = np.argmin(m_leg, axis=1)
    mass = np.maximum(m_leg[np.arange(m_leg.shape[0]), leg], 0.0)
    k = int(np.argmin(mass))
    return CapacityResult(mass=mass, leg=leg + 1, capacity=float(mass[k]), sample=k)


def _actuator_force(hexapod, motion, loads, gravity):
    res = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity)
    return res.actuation.force if res.actuation is not None else res.leg_forces


@dataclass(frozen=True, eq=False)
class SizingResult:
    """Per-leg requirements over a duty cycle, and a pass/fail table against the ratings.

    ``legs`` is the per-leg summary (min/max length, stroke used, peak speed, peak and RMS
    force, and the actuator quantities when the hexapod has actuator models), ``checks`` a
    pandas DataFrame with one row per (leg, quantity): ``required``, ``rating``, ``unit``,
    ``margin`` and ``passes``.
    """

    legs: list
    actuators: dict | None
    checks: object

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
    import pandas as pd

    from ..dynamics.summary import LegSummary

    summary = LegSummary()
    for k, item in enumerate(duty_cycle):
        motion, payload = (item, None) if isinstance(item, Motion) else item
        if not isinstance(motion, Motion):
            raise ModelError(f"duty_cycle[{k}]: expected a Motion or (Motion, RigidBody or None), got {type(item).__name__}")
        h = hexapod if payload is None else hexapod.with_payload(payload)
        summary.add(inverse_dynamics(h, motion, loads=loads, gravity=gravity))
    d = summary.as_dict()
    act = d.get("actuators")
    lim = limits or (hexapod.actuator.limits if hexapod.actuator is not None else None) or ActuatorLimits()
    lmin, lmax = _stroke(hexapod, lim)
    rows = []
    for i, leg in enumerate(d["legs"]):
        a = act["legs"][i] if act else {}
        force = a.get("peak_actuator_force_N", leg["peak_force_N"])
        wanted = [
            ("min length", leg["min_length_m"], lmin[i] if np.isfinite(lmax[i]) else None, "m", -1),
            ("max length", leg["max_length_m"], lmax[i] if np.isfinite(lmax[i]) else None, "m", 1),
            ("speed", leg["peak_speed_m_per_s"], lim.speed, "m/s", 1),
            ("force", force, lim.force, "N", 1),
        ]
        if "peak_pressure_bar" in a:
            wanted.append(("pressure", a["peak_pressure_bar"] * 1e5, lim.pressure, "Pa", 1))
        if "peak_motor_torque_N_m" in a:
            wanted.append(("torque", a["peak_motor_torque_N_m"], lim.torque, "N m", 1))
            wanted.append(("motor speed", a["peak_motor_speed_rpm"] * 2 * np.pi / 60, lim.motor_speed, "rad/s", 1))
        for name, required, rating, unit, sense in wanted:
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
