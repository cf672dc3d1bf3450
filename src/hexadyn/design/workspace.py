"""Workspace: the positions and orientations the limits allow, and the travel along each axis.

* :func:`workspace_volume`: the constant-orientation workspace (positions of O'), its
  volume by randomised quasi-Monte Carlo with an error estimate;
* :func:`orientation_workspace`: the reachable roll-pitch-yaw set at a fixed position;
* :func:`travel_ranges`: the single-axis travel from the neutral pose (vendors' "travel
  ranges");
* :func:`inscribed_sphere`, :func:`inscribed_box`: the largest ball or box of positions
  about the neutral one.

"The limits" are those of :func:`~hexadyn.design.feasible`: stroke, joint angles, leg
clearance and, optionally, singularity.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_float, as_int, as_names, check_memory
from ..errors import ArgumentError, ModelError
from ..kinematics.motion import AXES, AXIS_ALIASES, axis_index
from ..kinematics.rotation import rpy_matrix
from ..model.actuators import ActuatorLimits
from ..model.hexapod import Hexapod
from .bisection import bisect_limit, failing
from .feasibility import JointLimits, design_args, feasible, stroke_bounds
from . import _display
from ..model._display import Displayed

__all__ = [
    "WorkspaceResult",
    "workspace_volume",
    "orientation_workspace",
    "travel_ranges",
    "inscribed_sphere",
    "inscribed_box",
]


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
    c = hexapod.base_joints - hexapod.platform_joints @ rpy_matrix(orientation).T
    lo = (c - lmax[:, None]).max(axis=0)
    hi = (c + lmax[:, None]).min(axis=0)
    up = hexapod.neutral_jacobian[:, 2]  # z components of the legs' unit vectors
    if np.all(up > 0):
        lo[2] = max(lo[2], float(c[:, 2].max()))
    elif np.all(up < 0):
        hi[2] = min(hi[2], float(c[:, 2].min()))
    return lo, hi


@dataclass(frozen=True, eq=False, repr=False)
class WorkspaceResult(Displayed):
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

    def _summary(self):
        return _display.workspace_summary(self)

    def _xarray(self):
        return _display.workspace_xarray(self)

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


#: Working memory of one tested pose (poses, leg vectors, Jacobian, feasibility) [bytes], a
#: generous estimate for the memory budget.
_BYTES_PER_POINT = 1024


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

    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    replicates = as_int(replicates, "replicates", ge=2, le=10**6)
    samples = as_int(samples, "samples", ge=replicates, le=2**40)
    check_memory(samples * 8 * 24, f"a workspace estimate of {samples} sample points", "lower samples")
    seed = as_int(seed, "seed", ge=0)
    keep_points = as_int(keep_points, "keep_points", ge=0)
    rpy = as_array(orientation, (3,), "orientation", dim="angle")
    lmin, lmax = stroke_bounds(hexapod, limits)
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

    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    p = hexapod.neutral_pose[:3] if position is None else as_array(position, (3,), "position", dim="length")
    b = as_array(bounds, (3,), "bounds", dim="angle", gt=0.0, le=np.pi)
    samples = as_int(samples, "samples", ge=1, le=2**40)
    m = int(np.ceil(np.log2(samples)))
    check_memory(2**m * _BYTES_PER_POINT, f"an orientation workspace of {samples} sample orientations", "lower samples")
    seed = as_int(seed, "seed", ge=0)
    u = qmc.Sobol(d=3, scramble=True, seed=seed).random_base2(m)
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
    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    axes = as_names(axes, "axes", AXES + tuple(AXIS_ALIASES), unique=False, fold_case=True)
    q0 = hexapod.neutral_pose if start is None else as_array(start, (6,), "start")
    span = None if span is None else as_float(span, "span", positive=True)
    steps = as_int(steps, "steps", ge=1, le=10**8)
    check_memory((steps + 1) * _BYTES_PER_POINT, f"a travel scan of {steps} steps", "lower steps")
    tol = as_float(tol, "tol", positive=True)
    lmin, lmax = stroke_bounds(hexapod, limits)

    def check(poses):
        return feasible(hexapod, poses, limits, joints=joints, clearance=clearance, max_condition=max_condition).ok

    out = {}
    for axis in axes:
        j = axis_index(axis)
        reach = span if span is not None else (np.pi if j >= 3 else 2.0 * float(np.max(np.where(np.isfinite(lmax), lmax, hexapod.neutral_leg_lengths * 4))))
        ends = [_travel_end(check, q0, j, sign, reach, steps, tol) for sign in (-1.0, 1.0)]
        out[AXES[j]] = (float(ends[0]), float(ends[1]))
    return out


def _travel_end(check: Callable, q0: np.ndarray, j: int, sign: float, reach: float, steps: int, tol: float) -> float:
    """``sign x`` for the largest x in [0, reach] with every pose ``q0 + sign x e_j`` up to it feasible.

    ``check(poses (N, 6)) -> ok (N,)``.  A scan in ``steps`` steps finds the first infeasible
    pose; bisection between it and the pose before refines the crossing to ``tol``.  0.0
    (unsigned) if ``q0`` itself is infeasible.
    """
    s = np.linspace(0.0, reach, steps + 1)
    poses = np.tile(q0, (s.size, 1))
    poses[:, j] += sign * s
    ok = check(poses)
    if not ok[0]:
        return 0.0
    bad = np.flatnonzero(~ok)
    if bad.size == 0:
        return sign * reach

    def passes(x):
        pose = q0.copy()
        pose[j] += sign * x
        return check(pose)[0]

    x, _ = bisect_limit(failing(passes), s[bad[0] - 1], s[bad[0]], atol=tol)
    return sign * x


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


def _largest_about_neutral(hexapod: Hexapod, limits, kw: dict, shape_points: np.ndarray, upper: float, tol: float) -> float:
    """Largest scale r in [0, upper] with every position ``neutral + r * shape_points`` feasible.

    The orientation stays the neutral one; ``kw`` holds :func:`feasible`'s keywords.
    Bisection on r to ``tol``.
    """
    q0 = hexapod.neutral_pose

    def passes(r):
        p = shape_points * r
        poses = np.tile(q0, (p.shape[0], 1))
        poses[:, :3] += p
        return feasible(hexapod, poses, limits, **kw).ok.all()

    if not passes(0.0):
        return 0.0
    if passes(upper):
        return upper
    r, _ = bisect_limit(failing(passes), 0.0, upper, atol=tol)
    return r


def _translation_reach(hexapod: Hexapod, limits, kw: dict) -> float:
    """The smallest single-axis travel along x, y and z [m]: no inscribed shape is wider."""
    ranges = travel_ranges(hexapod, limits, axes=("x", "y", "z"), **kw)
    return min(abs(v) for pair in ranges.values() for v in pair)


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
    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    points = as_int(points, "points", ge=4, le=2**40)
    check_memory(2 * points * _BYTES_PER_POINT, f"an inscribed sphere tested on {points} points", "lower points")
    tol = as_float(tol, "tol", dim="length", positive=True)
    seed = as_int(seed, "seed", ge=0)
    kw = dict(joints=joints, clearance=clearance, max_condition=max_condition)
    return _largest_about_neutral(hexapod, limits, kw, _ball_points(points, seed), _translation_reach(hexapod, limits, kw), tol)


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
    hexapod, limits, joints, clearance, max_condition = design_args(hexapod, limits, joints, clearance, max_condition)
    aspect = as_array(aspect, (3,), "aspect", gt=0.0)
    resolution = as_int(resolution, "resolution", ge=2, le=10**4)
    check_memory(resolution**3 * _BYTES_PER_POINT, f"an inscribed box tested on {resolution}^3 points", "lower resolution")
    tol = as_float(tol, "tol", dim="length", positive=True)
    g = np.linspace(-1, 1, resolution)
    pts = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(-1, 3) * aspect
    kw = dict(joints=joints, clearance=clearance, max_condition=max_condition)
    upper = _translation_reach(hexapod, limits, kw) / float(np.max(aspect))
    s = _largest_about_neutral(hexapod, limits, kw, pts, upper, tol)
    return s * aspect
