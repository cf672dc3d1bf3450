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
from .motion import Motion
from .rotation import euler_rate_matrix, rpy_matrix

__all__ = [
    "LegKinematics",
    "leg_vectors",
    "leg_lengths",
    "leg_kinematics",
    "jacobian",
    "condition_number",
]


def _poses(pose: ArrayLike, name: str = "pose") -> tuple[np.ndarray, bool]:
    return as_batch(pose, (6,), name)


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


@dataclass(frozen=True, eq=False)
class LegKinematics:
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
        qd = np.zeros_like(q) if pose_rate is None else _poses(pose_rate, "pose_rate")[0]
        qdd = np.zeros_like(q) if pose_accel is None else _poses(pose_accel, "pose_accel")[0]
    except HexadynError as exc:
        raise rewrap(exc, MotionError) from None
    if not (q.shape == qd.shape == qdd.shape):
        raise MotionError(f"pose, pose_rate and pose_accel must have the same shape, got {q.shape}, {qd.shape}, {qdd.shape}")
    return q, qd, qdd


def check_reachable(hexapod: Hexapod, lengths: np.ndarray, time: np.ndarray | None = None) -> None:
    """Raise :class:`UnreachablePoseError` at the first sample needing a length off the limits."""
    if hexapod.leg_limits is None:
        return
    lo, hi = hexapod.leg_limits[:, 0], hexapod.leg_limits[:, 1]
    bad = (lengths < lo) | (lengths > hi)
    if not bad.any():
        return
    n, i = np.argwhere(bad)[0]
    when = f" (t = {time[n]:.6g} s)" if time is not None else ""
    count = int(bad.any(axis=1).sum())
    raise UnreachablePoseError(
        f"sample {n}{when}: leg {i + 1} needs length {lengths[n, i]:.6g} m, outside its limits "
        f"[{lo[i]:.6g}, {hi[i]:.6g}] m ({count} of {lengths.shape[0]} samples are unreachable)",
        sample=n,
        leg=i + 1,
        length=lengths[n, i],
        limits=(lo[i], hi[i]),
    )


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

