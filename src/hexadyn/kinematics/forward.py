"""Forward kinematics: the pose of the platform from its six leg lengths.

Solves the six leg-length equations (paper Eq. 1)

    f_i(p, Rot) = |p + Rot a_i - b_i| - L_i = 0,   i = 1..6

by damped Newton-Raphson.  The unknowns are updated on the rotation group, not in Euler
angles, so the iteration does not break at pitch = +-90 deg: with the twist Jacobian ``J``
(rows ``[u_i, r_i x u_i]``, :func:`hexadyn.jacobian`) the Newton step ``(dp, dtheta)``
solves ``J (dp, dtheta) = -f`` and is applied as ``p += dp``, ``Rot = exp([dtheta]x) Rot``
(a rotation by ``dtheta`` about base axes, Rodrigues' formula).  Each step is limited in size
and shortened by halving until the residual norm decreases (Armijo backtracking).

Independent samples (not ``sequential``) of a batch of at least :data:`LANES_MIN_SAMPLES`
are solved 64 at a time, one per SIMD lane (:mod:`hexadyn._kernels.fk_lanes`), by exactly
the operations of the per-sample iteration: a sample's result, bit for bit, does not depend
on the batch it is in.  (The lane kernels take about a minute to compile, once: numba caches
them on disk; smaller batches do not wait for that.)

Which solution (branch)
-----------------------
A 6-6 platform has up to 40 poses with the same leg lengths (assembly modes).  Newton's
method converges to the one near its starting guess, so the guess chooses the branch:

* ``guess=None``: every sample starts from the hexapod's neutral pose;
* ``guess`` of shape (6,) or (N, 6): those starting poses;
* ``sequential=True`` (a trajectory): sample n starts from the solution of sample n - 1 (the
  last converged one), sample 0 from the guess.

Never a silent wrong branch: the sign of ``det J`` separates the assembly modes of a
connected, singularity-free region; a solution whose ``det J`` has the other sign than at its
starting pose is flagged :attr:`FKStatus.BRANCH_CHANGED` (it satisfies the lengths, but lies
across a singularity from the guess, so it is probably not the pose you mean).
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch, as_bool, as_float, as_int
from .. import _kernels
from ..errors import ArgumentError, HexadynError, ShapeError, _plain, optional_import
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod, check_max_condition
from .motion import POSE_COLUMNS
from . import _display
from ..model._display import Displayed

__all__ = ["FKStatus", "ForwardKinematicsResult", "ForwardKinematicsError", "forward_kinematics"]


class FKStatus(IntEnum):
    """Outcome of the forward kinematics of one sample."""

    #: The residual reached ``tol``; the pose is non-singular and on the guess's branch.
    CONVERGED = 0
    #: ``max_iter`` iterations without reaching ``tol``, still making progress (pose NaN).
    MAX_ITERATIONS = 1
    #: The lengths are met (to ``tol``, or to 1e-6 of the hexapod size where Newton stalls on
    #: a singular Jacobian) at a pose whose condition number exceeds ``max_condition``; the
    #: pose is returned, but its neighbourhood is not unique.
    SINGULAR = 2
    #: The residual cannot be reduced and is not small (the line search fails, the residual
    #: stalls for 5 iterations, or the iteration ends where ``J.T f ~ 0``, a stationary point of
    #: the residual): no pose has these lengths near the guess.  Pose NaN.
    NO_SOLUTION = 3
    #: Converged, but ``det J`` changed sign from the starting pose: another assembly mode.
    BRANCH_CHANGED = 4
    #: A length is outside the hexapod's ``leg_limits``; not solved (pose NaN).
    OUTSIDE_LIMITS = 5


#: Most Newton iterations a sample may be given (each takes microseconds; a million is minutes).
MAX_ITERATIONS = 1_000_000


class ForwardKinematicsError(ArgumentError, ArithmeticError):
    """Raised by :meth:`ForwardKinematicsResult.check` when a sample did not converge.

    Attributes
    ----------
    samples : tuple of int
        Indices of every sample whose status is not CONVERGED.
    status : tuple of FKStatus
        Their statuses.
    """

    def __init__(self, message: str, samples=(), status=()):
        super().__init__(message)
        self.samples = tuple(int(s) for s in samples)
        self.status = tuple(FKStatus(int(s)) for s in status)


@dataclass(frozen=True, eq=False, repr=False)
class ForwardKinematicsResult(Displayed):
    """Poses solved from leg lengths, N samples (or one, if a single length set was given).

    Attributes
    ----------
    pose : ndarray, shape (N, 6) or (6,), [m, m, m, rad, rad, rad]
        (x, y, z, roll, pitch, yaw); NaN where no pose was found (MAX_ITERATIONS,
        NO_SOLUTION, OUTSIDE_LIMITS).  With ``sequential=True`` the angles are unwrapped along
        the samples; otherwise roll, yaw in (-pi, pi], pitch in [-pi/2, pi/2].
    rotation : ndarray, shape (N, 3, 3) or (3, 3)
        Platform-to-base rotation matrices (exact also at pitch = +-90 deg).
    status : ndarray of int8, shape (N,), or FKStatus
        :class:`FKStatus` value per sample.
    iterations : ndarray of int, shape (N,), or int
        Newton iterations used.
    residual : ndarray, shape (N,), or float, [m]
        Largest leg-length error ``max_i |L_i(pose) - L_i|`` at the returned pose (at the last
        iterate where the pose is NaN).
    leg_lengths : ndarray, shape (N, 6) or (6,), [m]
        The lengths solved for.
    condition_estimate : ndarray, shape (N,), or float
        1-norm condition number of the twist Jacobian at the last iterate (within a factor 6
        of the 2-norm one; see :attr:`condition_number`).
    """

    pose: np.ndarray
    rotation: np.ndarray
    status: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    leg_lengths: np.ndarray
    condition_estimate: np.ndarray
    hexapod: Hexapod

    def _summary(self):
        return _display.fk_summary(self)

    def _xarray(self):
        return _display.fk_xarray(self, FKStatus)

    @property
    def converged(self) -> np.ndarray | bool:
        """True where the status is CONVERGED."""
        return self.status == FKStatus.CONVERGED

    @property
    def ok(self) -> bool:
        """True if every sample converged."""
        return bool(np.all(self.converged))

    @cached_property
    def condition_number(self) -> np.ndarray | float:
        """Exact 2-norm condition number of the twist Jacobian at the returned poses (NaN where none)."""
        from .inverse import condition_number

        pose = np.atleast_2d(self.pose)
        out = np.full(pose.shape[0], np.nan)
        good = np.all(np.isfinite(pose), axis=1)
        if good.any():
            out[good] = condition_number(self.hexapod, pose[good])
        return float(out[0]) if np.ndim(self.pose) == 1 else out

    def __len__(self) -> int:
        return 1 if np.ndim(self.pose) == 1 else self.pose.shape[0]

    def counts(self) -> dict[str, int]:
        """Number of samples per status name (only statuses that occur)."""
        values, counts = np.unique(np.atleast_1d(self.status), return_counts=True)
        return {FKStatus(int(v)).name.lower(): int(c) for v, c in zip(values, counts)}

    def check(self) -> "ForwardKinematicsResult":
        """Return self if every sample converged, else raise :class:`ForwardKinematicsError`."""
        status = np.atleast_1d(self.status)
        bad = np.flatnonzero(status != FKStatus.CONVERGED)
        if bad.size:
            n = int(bad[0])
            raise ForwardKinematicsError(
                f"forward kinematics: sample {n}: {FKStatus(int(status[n])).name.lower()} "
                f"(residual {np.atleast_1d(self.residual)[n]:.3g} m after {np.atleast_1d(self.iterations)[n]} "
                f"iterations); {bad.size} of {status.size} samples did not converge ({self.counts()})",
                samples=bad,
                status=status[bad],
            )
        return self

    def to_dataframe(self):
        """A :class:`pandas.DataFrame`: the pose (``x_m`` ... ``yaw_rad``), ``status`` (name),
        ``iterations``, ``residual_m``, and the lengths ``length_i_m``."""
        pd = optional_import("pandas", "to_dataframe()")

        pose = np.atleast_2d(self.pose)
        cols = {name: pose[:, j] for j, name in enumerate(POSE_COLUMNS)}
        cols["status"] = [FKStatus(int(s)).name.lower() for s in np.atleast_1d(self.status)]
        cols["iterations"] = np.atleast_1d(self.iterations)
        cols["residual_m"] = np.atleast_1d(self.residual)
        lengths = np.atleast_2d(self.leg_lengths)
        cols.update({f"length_{i + 1}_m": lengths[:, i] for i in range(6)})
        return pd.DataFrame(cols)


#: Batches from which independent samples run in SIMD lanes (the same results, 2-3x the
#: speed; their kernels compile once, about a minute, so small calls do not wait for them).
LANES_MIN_SAMPLES = 4096


def forward_kinematics(
    hexapod: Hexapod,
    leg_lengths: ArrayLike,
    *,
    guess: ArrayLike | None = None,
    sequential: bool = False,
    tol: float = 1e-12,
    max_iter: int = 50,
    max_condition: float = MAX_CONDITION,
) -> ForwardKinematicsResult:
    """Platform pose(s) with the given leg lengths (damped Newton-Raphson, batched).

    Parameters
    ----------
    hexapod : Hexapod
    leg_lengths : array_like, shape (6,) or (N, 6), [m]
        Target lengths ``|A_i B_i|``, positive.
    guess : array_like, shape (6,) or (N, 6), [m, rad], optional
        Starting pose(s); default the hexapod's neutral pose.  The guess chooses the branch
        (see the module notes).
    sequential : bool
        True for a trajectory: each sample starts from the previous sample's solution (the
        last converged one; the first from ``guess``), and the angles are unwrapped.
    tol : float, [m]
        Convergence when every leg-length error is at most ``tol``.
    max_iter : int
        Newton iterations per sample.
    max_condition : float
        Converged poses whose twist-Jacobian 2-norm condition number exceeds this are SINGULAR.

    Returns
    -------
    ForwardKinematicsResult
        Poses, per-sample :class:`FKStatus`, iterations, residuals.  Nothing is raised for
        samples that fail; call ``.check()`` to raise on any.

    Examples
    --------
    >>> import numpy as np
    >>> from hexadyn import presets, leg_lengths
    >>> hexapod = presets.tanaka2015()
    >>> pose = hexapod.neutral_pose + [0.02, -0.01, 0.01, 0.05, -0.1, 0.2]
    >>> fk = forward_kinematics(hexapod, leg_lengths(hexapod, pose))
    >>> fk.status.name, bool(np.allclose(fk.pose, pose, atol=1e-12))
    ('CONVERGED', True)
    """
    hexapod = as_hexapod(hexapod)
    lengths, single = as_batch(leg_lengths, (6,), "leg_lengths", dim="length")
    n = lengths.shape[0]
    if np.any(lengths <= 0):
        k, i = np.argwhere(lengths <= 0)[0]
        raise ShapeError(f"leg_lengths: sample {k}, leg {i + 1}: must be > 0 m, got {_plain(lengths[k, i])}")
    if guess is None:
        g = hexapod.neutral_pose[None].copy()
    else:
        g, _ = as_batch(guess, (6,), "guess")
        if g.shape[0] not in (1, n):
            raise ShapeError(f"guess: expected shape (6,) or ({n}, 6) (one per sample), got {np.shape(guess)}")
    tol = as_float(tol, "tol", dim="length", gt=0)
    max_iter = as_int(max_iter, "max_iter", ge=1, le=MAX_ITERATIONS)
    max_condition = check_max_condition(max_condition)
    sequential = as_bool(sequential, "sequential")
    size = hexapod.size
    pos = np.empty((n, 3))
    R = np.empty((n, 3, 3))
    status = np.empty(n, dtype=np.int8)
    iters = np.empty(n, dtype=np.int64)
    resid = np.empty(n)
    cond1 = np.empty(n)
    if hexapod.leg_limits is not None:
        lo, hi = hexapod.leg_limits[:, 0], hexapod.leg_limits[:, 1]
        outside = np.any((lengths < lo) | (lengths > hi), axis=1)
    else:
        outside = np.zeros(n, dtype=np.bool_)
    args = (outside, hexapod.platform_joints, hexapod.base_joints, tol, max_iter, 0.25 * size, 0.5, 1e-6 * size,
            pos, R, status, iters, resid, cond1)
    if sequential or n < LANES_MIN_SAMPLES:
        _kernels._fk_batch(lengths, g, bool(sequential), *args)
    else:  # one sample per SIMD lane, the same iteration bit for bit
        _kernels.fk_lanes_batch(lengths, g, *args)
    # exact 2-norm condition number where the cheap 1-norm bound cannot rule out singularity
    cand = np.flatnonzero(((status == FKStatus.CONVERGED) | (status == FKStatus.BRANCH_CHANGED))
                          & ~(cond1 < max_condition / 6.0))
    if cand.size:
        from .inverse import cond2

        c2 = cond2(_jacobians(hexapod, pos[cand], R[cand]))
        status[cand[~(c2 <= max_condition)]] = FKStatus.SINGULAR
    pose = np.empty((n, 6))
    pose[:, :3] = pos
    _kernels.rpy_batch(R, pose[:, 3:])
    failed = (status == FKStatus.MAX_ITERATIONS) | (status == FKStatus.NO_SOLUTION) | (status == FKStatus.OUTSIDE_LIMITS)
    pose[failed] = np.nan
    R[failed] = np.nan
    if sequential and n > 1:
        good = ~failed
        if good.sum() > 1:
            ang = pose[good, 3:]
            pose[good, 3:] = np.unwrap(ang, axis=0)
    if single:
        return ForwardKinematicsResult(pose[0], R[0], FKStatus(int(status[0])), int(iters[0]), float(resid[0]),
                                       lengths[0], float(cond1[0]), hexapod)
    return ForwardKinematicsResult(pose, R, status, iters, resid, lengths, cond1, hexapod)


def _jacobians(hexapod: Hexapod, pos: np.ndarray, R: np.ndarray) -> np.ndarray:
    r = np.einsum("nij,kj->nki", R, hexapod.platform_joints)
    l = pos[:, None, :] + r - hexapod.base_joints
    u = l / np.linalg.norm(l, axis=2, keepdims=True)
    return np.concatenate([u, np.cross(r, u)], axis=2)
