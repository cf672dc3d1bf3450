"""Inverse kinematics: leg vectors, lengths, rates, accelerations and the leg Jacobian.

For pose q = (p, roll, pitch, yaw), ``Rot = Rz(yaw) Ry(pitch) Rx(roll)`` and leg i:

    l_i = p + Rot a_i - b_i,   L_i = |l_i|,   u_i = l_i / L_i                  (paper Eq. 1)
    dL_i/dt   = u_i . v_Ai,    v_Ai = v + omega x r_i,  r_i = Rot a_i
    d2L_i/dt2 = u_i . a_Ai + (|v_Ai|^2 - (dL_i/dt)^2) / L_i,
                a_Ai = a + alpha x r_i + omega x (omega x r_i)

with v, a the velocity and acceleration of O' and omega, alpha the platform's angular velocity
and acceleration, all in base-frame components.  The leg Jacobian ``J`` (6 x 6) has rows
``[u_i, r_i x u_i]``: leg rates = ``J @ [v, omega]``, and leg forces ``F`` give the platform
the wrench ``J.T @ F`` (force, and moment about O', base components).

Functions take one pose (6,) or a batch (N, 6) and answer in kind.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .. import _kernels
from .._arrays import as_batch, as_choice, rewrap
from ..errors import HexadynError, MotionError, MotionTypeError, SingularPoseError, UnreachablePoseError
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod
from ..units import si_pose
from .motion import Motion
from .rotation import euler_rate_matrix, rpy_matrix
from . import _display
from ..model._display import Displayed

__all__ = [
    "LegKinematics",
    "leg_vectors",
    "leg_lengths",
    "leg_kinematics",
    "jacobian",
    "condition_number",
]


def _poses(pose: ArrayLike, name: str = "pose", kind: str = "pose") -> tuple[np.ndarray, bool]:
    return as_batch(si_pose(pose, name, kind, error=MotionError), (6,), name)


def leg_vectors(hexapod: Hexapod, pose: ArrayLike) -> np.ndarray:
    """Leg vectors ``l_i = p + Rot a_i - b_i`` [m], shape (6, 3) or (N, 6, 3), base frame."""
    hexapod = as_hexapod(hexapod)
    q, single = _poses(pose)
    R = rpy_matrix(q[:, 3:])
    l = q[:, None, :3] + np.einsum("nij,kj->nki", R, hexapod.platform_joints) - hexapod.base_joints
    return l[0] if single else l


def leg_lengths(hexapod: Hexapod, pose: ArrayLike) -> np.ndarray:
    """Leg lengths ``|l_i|`` [m], shape (6,) or (N, 6)."""
    hexapod = as_hexapod(hexapod)
    q, single = _poses(pose)
    out = np.empty((q.shape[0], 6))
    _kernels.lengths_batch(q, hexapod.platform_joints, hexapod.base_joints, out)
    return out[0] if single else out


def jacobian(hexapod: Hexapod, pose: ArrayLike, *, wrt: Literal["twist", "pose"] = "twist") -> np.ndarray:
    """Leg Jacobian, shape (6, 6) or (N, 6, 6).

    Parameters
    ----------
    wrt : {"twist", "pose"}
        ``"twist"`` (default): leg rates [m/s] = ``J @ (v, omega)``, with v [m/s] the velocity
        of O' and omega [rad/s] the angular velocity, both in base-frame components; rows
        ``[u_i, r_i x u_i]``; ``J.T`` maps leg forces to the platform wrench about O'.
        ``"pose"``: leg rates = ``J @ pose_rate`` (Euler-angle rates), i.e. the derivative
        of the leg lengths with respect to (x, y, z, roll, pitch, yaw); it is the twist
        Jacobian times ``blockdiag(I, Rot @ E)`` (E from paper Eq. 10).
    """
    hexapod = as_hexapod(hexapod)
    wrt = as_choice(wrt, "wrt", ("twist", "pose"))
    q, single = _poses(pose)
    J = kinematics_arrays(hexapod, q)[3]
    if wrt == "pose":
        RE = rpy_matrix(q[:, 3:]) @ euler_rate_matrix(q[:, 3:])
        J = np.concatenate([J[:, :, :3], J[:, :, 3:] @ RE], axis=2)
    return J[0] if single else J


def condition_number(hexapod: Hexapod, pose: ArrayLike) -> np.ndarray | float:
    """2-norm condition number of the twist Jacobian (SI units, unscaled), (N,) or scalar.

    ``inf`` where the pose is exactly singular.
    """
    hexapod = as_hexapod(hexapod)
    q, single = _poses(pose)
    c = cond2(jacobian(hexapod, q))
    return float(c[0]) if single else c


def cond2(J: np.ndarray) -> np.ndarray:
    """2-norm condition numbers of matrices J (N, m, m): largest over smallest singular value.

    ``inf`` where J is singular (or the ratio is not finite).  Shared within the package
    (forward kinematics and dynamics, design); not part of the public API.
    """
    s = np.linalg.svd(J, compute_uv=False)
    with np.errstate(divide="ignore", invalid="ignore"):
        c = s[:, 0] / s[:, -1]
    return np.where(np.isfinite(c), c, np.inf)


def kinematics_arrays(hexapod, q, qd=None, qdd=None):
    """Leg lengths, rates, accelerations (N, 6) and Jacobians (N, 6, 6) of validated arrays."""
    qd = np.zeros_like(q) if qd is None else qd
    qdd = np.zeros_like(q) if qdd is None else qdd
    n = q.shape[0]
    L, Ld, Ldd, J = np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6, 6))
    _kernels.kinematics_batch(q, qd, qdd, True, hexapod.platform_joints, hexapod.base_joints, L, Ld, Ldd, J)
    return L, Ld, Ldd, J


@dataclass(frozen=True, eq=False, repr=False)
class LegKinematics(Displayed):
    """Leg kinematics of N poses (all arrays batch-first).

    Attributes
    ----------
    pose : ndarray, shape (N, 6), [m, rad]
    lengths : ndarray, shape (N, 6), [m]
        Leg lengths ``L_i``.
    velocities : ndarray, shape (N, 6), [m/s]
        ``dL_i/dt`` (positive when the leg extends).
    accelerations : ndarray, shape (N, 6), [m/s^2]
        ``d2L_i/dt2``.
    jacobian : ndarray, shape (N, 6, 6)
        Twist Jacobian (see :func:`jacobian`).
    neutral_lengths : ndarray, shape (6,), [m]
        Leg lengths at the hexapod's neutral pose.
    """

    pose: np.ndarray
    lengths: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray
    jacobian: np.ndarray
    neutral_lengths: np.ndarray

    def _summary(self):
        return _display.leg_kinematics_summary(self)

    def _leg_table(self):
        return _display.leg_kinematics_legs(self)

    def _xarray(self):
        return _display.leg_kinematics_xarray(self)

    @cached_property
    def stretch(self) -> np.ndarray:
        """``L_i`` minus the leg's neutral length (the paper's "cylinder stretch"), (N, 6) [m]."""
        return self.lengths - self.neutral_lengths

    @property
    def unit_vectors(self) -> np.ndarray:
        """Leg directions ``u_i`` (N, 6, 3), base frame, pointing from B_i to A_i."""
        return self.jacobian[:, :, :3]

    @cached_property
    def condition_number(self) -> np.ndarray:
        """2-norm condition number of the twist Jacobian per pose, shape (N,)."""
        return cond2(self.jacobian)


def leg_kinematics(
    hexapod: Hexapod,
    motion: Motion | ArrayLike,
    pose_rate: ArrayLike | None = None,
    pose_accel: ArrayLike | None = None,
) -> LegKinematics:
    """Lengths, stretch, velocities, accelerations and Jacobians of the legs.

    Parameters
    ----------
    motion : Motion or array_like, shape (6,) or (N, 6)
        A :class:`~hexadyn.Motion`, or poses; then ``pose_rate`` and ``pose_accel`` (same
        shape; zero if omitted) give their derivatives.

    Returns
    -------
    LegKinematics
        Batch of N (a single pose gives N = 1).
    """
    hexapod = as_hexapod(hexapod)
    q, qd, qdd = _motion_arrays(motion, pose_rate, pose_accel)
    L, Ld, Ldd, J = kinematics_arrays(hexapod, q, qd, qdd)
    return LegKinematics(q, L, Ld, Ldd, J, hexapod.neutral_leg_lengths)


def _motion_arrays(motion, pose_rate=None, pose_accel=None):
    if isinstance(motion, Motion):
        if pose_rate is not None or pose_accel is not None:
            raise MotionTypeError("pose_rate and pose_accel come with the Motion; do not pass them too")
        return motion.pose, motion.pose_rate, motion.pose_accel
    try:
        q, _ = _poses(motion)
        qd = np.zeros_like(q) if pose_rate is None else _poses(pose_rate, "pose_rate", "rate")[0]
        qdd = np.zeros_like(q) if pose_accel is None else _poses(pose_accel, "pose_accel", "accel")[0]
    except HexadynError as exc:
        raise rewrap(exc, MotionError) from None
    if not (q.shape == qd.shape == qdd.shape):
        raise MotionError(f"pose, pose_rate and pose_accel must have the same shape, got {q.shape}, {qd.shape}, {qdd.shape}")
    return q, qd, qdd


#: Without leg limits, a leg length more than this factor from its neutral length (longer than
#: ``PLAUSIBLE_LENGTH_FACTOR * L0`` or shorter than ``L0 / PLAUSIBLE_LENGTH_FACTOR``) is refused
#: as physically implausible (see :func:`check_reachable`).
PLAUSIBLE_LENGTH_FACTOR = 10.0

_POSE_LABELS = (("x", "m"), ("y", "m"), ("z", "m"), ("roll", "rad"), ("pitch", "rad"), ("yaw", "rad"))


def check_reachable(hexapod: Hexapod, lengths: np.ndarray, time: np.ndarray | None = None,
                    pose: np.ndarray | None = None, *, jacobian: np.ndarray | None = None,
                    euler: bool = True, name: str = "motion") -> None:
    """Refuse poses the hexapod cannot take: off the leg limits, or physically implausible.

    With leg limits, a length outside them raises :class:`UnreachablePoseError`.  Without
    leg limits (and given ``pose`` and ``jacobian``), a pose is implausible, and raises the
    same error, if

    - the platform reaches or passes through the base plane (the best-fit plane of the base
      joints): some platform joint is on the plane or on the side opposite to the one all
      platform joints are on at the neutral pose (the mirror-image assembly);
    - two legs cross: the segments B_i A_i and B_j A_j intersect or have passed through each
      other (their lines' signed volume changed sign while the closest points lay on both
      segments, away from their ends; pairs that already touch at the neutral pose are a
      design choice and are not checked);
    - a leg is more than :data:`PLAUSIBLE_LENGTH_FACTOR` times longer or shorter than its
      neutral length.

    Parameters
    ----------
    lengths : ndarray, shape (N, 6), [m]
    time : ndarray, shape (N,), [s], optional
    pose : ndarray, shape (N, 6) (``euler``) or (N, 12) (position and rotation matrix rows)
        For the message (which pose coordinates moved).
    jacobian : ndarray, shape (N, 6, 6)
        Twist Jacobians of the poses: their first three columns are the leg directions.
    name : str
        The argument that carries the poses, for messages.
    """
    if hexapod.leg_limits is not None:
        _check_limits(hexapod, lengths, time)
    elif pose is not None and jacobian is not None:
        problem = implausible(hexapod, lengths, jacobian)
        if problem is not None:
            _raise_implausible(hexapod, lengths, pose, euler, time, name, *problem)


def _check_limits(hexapod, lengths, time):
    lo, hi = hexapod.leg_limits[:, 0], hexapod.leg_limits[:, 1]
    bad = (lengths < lo) | (lengths > hi)
    if not bad.any():
        return
    n, i = np.argwhere(bad)[0]
    raise unreachable_error(hexapod, n, i, lengths[n, i], int(bad.any(axis=1).sum()), lengths.shape[0], time)


def unreachable_error(hexapod: Hexapod, n, i, length, count: int, n_total: int, time=None) -> UnreachablePoseError:
    """The error for sample n whose leg i (0-based) needs ``length``; ``count`` of ``n_total`` bad."""
    lo, hi = hexapod.leg_limits[:, 0], hexapod.leg_limits[:, 1]
    when = f" (t = {time[n]:.6g} s)" if time is not None else ""
    return UnreachablePoseError(
        f"sample {n}{when}: leg {i + 1} needs length {length:.6g} m, outside its limits "
        f"[{lo[i]:.6g}, {hi[i]:.6g}] m ({count} of {n_total} samples are unreachable)",
        sample=n,
        leg=i + 1,
        length=length,
        limits=(lo[i], hi[i]),
    )


#: Crossings count only where the legs' closest points are this fraction of a leg or more
#: from either end (legs that meet near their joints, as a V pair does, are not crossing).
_CROSSING_MARGIN = 0.05

_PAIRS = tuple(np.ascontiguousarray(ix, dtype=np.int64) for ix in np.triu_indices(6, 1))


@dataclass(frozen=True)
class _Plausible:
    """What the plausibility check needs of a hexapod, computed once per hexapod."""

    short: np.ndarray   # (6,) shortest plausible leg length [m]
    long: np.ndarray    # (6,) longest plausible leg length [m]
    has_plane: bool     # the neutral platform joints are all on one side of the base plane
    normal: np.ndarray  # (3,) base plane normal, towards the neutral platform joints
    base_height: np.ndarray  # (6,) height of each base joint above the plane [m]
    d: np.ndarray       # (15, 3) B_j - B_i of each leg pair
    side0: np.ndarray   # (15,) signed volume of the pair's lines at the neutral pose
    cross0: np.ndarray  # (15, 3) their common normal l_i x l_j there
    inside0: np.ndarray  # (15,) closest points of the lines on both segments at neutral
    clear0: np.ndarray  # (15,) the neutral sign is clear-cut
    valid: np.ndarray   # (15,) checked: the pair does not touch at the neutral pose (a design choice)


def _plausible_data(hexapod: Hexapod) -> _Plausible:
    cached = hexapod.__dict__.get("_plausible")
    if cached is not None:
        return cached
    L0 = hexapod.neutral_leg_lengths
    b = hexapod.base_joints
    c = b.mean(axis=0)
    normal = np.linalg.svd(b - c)[2][-1]
    l0 = hexapod.neutral_jacobian[:, :3] * L0[:, None]
    if np.all((b - c) @ normal + l0 @ normal < 0):
        normal = -normal
    heights = (b - c) @ normal
    i, j = _PAIRS
    d = np.ascontiguousarray(b[j] - b[i])
    cross0 = np.ascontiguousarray(np.cross(l0[i], l0[j]))
    side0 = np.einsum("kc,kc->k", cross0, d)
    aa, bb, cc = (l0[i] ** 2).sum(-1), (l0[i] * l0[j]).sum(-1), (l0[j] ** 2).sum(-1)
    dd, ee = (l0[i] * d).sum(-1), (l0[j] * d).sum(-1)
    den = aa * cc - bb * bb
    with np.errstate(divide="ignore", invalid="ignore"):  # parallel legs (den = 0) are not "inside"
        s, t = (dd * cc - bb * ee) / den, (bb * dd - aa * ee) / den
    m = _CROSSING_MARGIN
    inside0 = (den > 0) & (s >= m) & (s <= 1 - m) & (t >= m) & (t <= 1 - m)
    size0 = L0[i] * L0[j] * np.linalg.norm(d, axis=1)
    data = _Plausible(L0 / PLAUSIBLE_LENGTH_FACTOR, L0 * PLAUSIBLE_LENGTH_FACTOR,
                      bool(np.all(heights + l0 @ normal > 0)), np.ascontiguousarray(normal), heights, d,
                      side0, cross0, inside0, np.abs(side0) > 1e-3 * size0, ~(inside0 & (np.abs(side0) <= 1e-9 * size0)))
    object.__setattr__(hexapod, "_plausible", data)
    return data


def implausible(hexapod: Hexapod, lengths: np.ndarray, jacobian: np.ndarray):
    """The first implausible sample of a batch (see :func:`check_reachable`), or None.

    Parameters
    ----------
    lengths : ndarray, shape (N, 6), [m]
    jacobian : ndarray, shape (N, 6, 6)
        Twist Jacobians (their first three columns are the unit leg vectors, base to platform).

    Returns
    -------
    tuple or None
        ``(sample, leg, what, count)``: index, 1-based leg, a phrase saying what is wrong,
        and how many samples are implausible.
    """
    data = _plausible_data(hexapod)
    n = lengths.shape[0]
    code, which = np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
    _kernels.plausibility_batch(np.ascontiguousarray(lengths), np.ascontiguousarray(jacobian), data.short,
                                data.long, data.has_plane, data.normal, data.base_height, _PAIRS[0], _PAIRS[1],
                                data.d, data.side0, data.cross0, data.inside0, data.clear0, data.valid, _CROSSING_MARGIN, code, which)
    bad = np.flatnonzero(code)
    if bad.size == 0:
        return None
    k = int(bad[0])
    w = int(which[k])
    if code[k] == 1:
        height = data.base_height[w] + lengths[k, w] * (jacobian[k, w, :3] @ data.normal)
        what = (f"the platform reaches or passes through the base plane (the platform joint of leg {w + 1} is "
                f"{-height:.6g} m beyond the plane of the base joints: the mirror-image assembly)")
        leg = w + 1
    elif code[k] == 2:
        i, j = int(_PAIRS[0][w]), int(_PAIRS[1][w])
        what = f"legs {i + 1} and {j + 1} cross (they intersect or have passed through each other)"
        leg = i + 1
    else:
        what = (f"leg {w + 1} needs {lengths[k, w]:.6g} m, more than {PLAUSIBLE_LENGTH_FACTOR:g} times off its "
                f"neutral length {hexapod.neutral_leg_lengths[w]:.6g} m")
        leg = w + 1
    return k, leg, what, int(bad.size)


def _raise_implausible(hexapod, lengths, pose, euler, time, name, k, leg, what, count):
    when = f" (t = {time[k]:.6g} s)" if time is not None else ""
    q = pose[k]
    neutral = hexapod.neutral_pose
    if euler:
        moved = [j for j in range(6) if abs(q[j] - neutral[j]) > 1e-12 * max(1.0, abs(neutral[j]))]
        show = lambda v, js: ", ".join(f"{_POSE_LABELS[j][0]} = {v[j]:.6g} {_POSE_LABELS[j][1]}" for j in js)
        at = f"; the pose there: {show(q, moved)} (neutral: {show(neutral, moved)})" if moved else ""
    else:
        at = f"; the platform's origin there: ({q[0]:.6g}, {q[1]:.6g}, {q[2]:.6g}) m"
    exc = UnreachablePoseError(
        f"{name}: sample {k}{when}: implausible pose (the hexapod has no leg limits): {what}{at}; "
        f"{count} of {lengths.shape[0]} samples are implausible. Check the motion's values and their "
        "units, or set leg_limits",
        sample=k,
        leg=leg,
        length=lengths[k, leg - 1],
        limits=(hexapod.neutral_leg_lengths[leg - 1] / PLAUSIBLE_LENGTH_FACTOR,
                hexapod.neutral_leg_lengths[leg - 1] * PLAUSIBLE_LENGTH_FACTOR),
    )
    exc.pose = np.array(q[:6] if euler else q[:3])
    raise exc


def singular_samples(J: np.ndarray, cond1: np.ndarray, max_condition: float) -> tuple[np.ndarray, np.ndarray]:
    """Indices of samples whose 2-norm condition number exceeds ``max_condition``, and those.

    ``cond1`` (the 1-norm condition number of J^T, computed cheaply by the kernel) screens:
    for 6 x 6 matrices ``cond2 <= 6 cond1``, so only samples with ``cond1 >= max / 6`` need the
    exact SVD.
    """
    candidates = np.flatnonzero(~(cond1 < max_condition / 6.0))
    if candidates.size == 0:
        return candidates, np.empty(0)
    c2 = cond2(J[candidates])
    over = ~(c2 <= max_condition)
    return candidates[over], c2[over]


def raise_singular(samples: np.ndarray, cond: np.ndarray, n_total: int, max_condition: float, time=None) -> None:
    """Raise :class:`SingularPoseError` describing the first singular sample and the count."""
    n = int(samples[0])
    when = f" (t = {time[n]:.6g} s)" if time is not None else ""
    raise SingularPoseError(
        f"sample {n}{when}: the leg Jacobian is singular or nearly so (condition number "
        f"{cond[0]:.3g} > {max_condition:.3g}); {samples.size} of {n_total} samples affected. "
        "Leg forces there would be meaningless; avoid the pose, or raise max_condition",
        samples=samples,
        condition=cond,
    )

