"""Stiffness and natural frequencies across a motion and over workspace slices.

Two design numbers per pose, from :func:`hexadyn.stiffness_matrix` and :func:`hexadyn.modes`
(the legs need a stiffness, see :class:`hexadyn.Actuator`):

* the **lowest natural frequency** [Hz] (NaN where the pose is statically unstable);
* the **smallest stiffness eigenvalue** [N/m]: the twist stiffness mixes N/m, N/rad and
  N m/rad, so its rotational rows and columns are divided by a length scale ``l``
  (``S K S``, ``S = diag(1, 1, 1, 1/l, 1/l, 1/l)``; by default ``l`` is the mean distance of
  the platform joints from O', as in :func:`~hexadyn.design.scaled_condition_number`): the
  eigenvalues are then stiffnesses felt at points at distance ``l``, all in N/m.  Of a
  non-symmetric ``K`` (follower loads) the symmetric part's eigenvalues are used (those of
  the potential energy's quadratic form).

:class:`~hexadyn.ActuatorLimits` ``min_frequency`` and ``min_stiffness`` bound them at every
pose of a motion; :func:`stiffness_violation` is the check the motion envelope uses.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_batch, as_choice, as_float, as_instance, as_int, check_memory
from ..dynamics.inverse import STANDARD_GRAVITY, gravity_vector
from ..dynamics.modes import mass_matrix, modes, natural_frequencies
from ..dynamics.stiffness import _stiffness_parts, stiffness_matrix
from ..errors import ArgumentError, ModelError
from ..kinematics.motion import Motion
from ..model.actuators import ActuatorLimits
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod
from ..model.loads import ExternalLoad, as_loads
from .workspace import WorkspaceResult

__all__ = ["stiffness_eigenvalues", "StiffnessTrace", "stiffness_along_motion", "StiffnessMap", "stiffness_map",
           "stiffness_violation"]


def _scale(hexapod: Hexapod, length_scale: float | None) -> float:
    if length_scale is None:
        return float(np.linalg.norm(hexapod.platform_joints, axis=1).mean())
    return as_float(length_scale, "length_scale", dim="length", positive=True)


def _scaled_eigenvalues(K: np.ndarray, ell: float) -> np.ndarray:
    s = np.array([1.0, 1.0, 1.0, 1.0 / ell, 1.0 / ell, 1.0 / ell])
    with np.errstate(over="ignore"):
        Ks = K * s[:, None] * s[None, :]
    if not np.all(np.isfinite(Ks)):
        raise ArgumentError(f"length_scale: {ell:g} m is too small; the scaled stiffness overflows (give a length "
                            "comparable to the platform's size, or None for the mean joint radius)")
    return np.linalg.eigvalsh(0.5 * (Ks + np.swapaxes(Ks, -1, -2)))


def stiffness_eigenvalues(
    hexapod: Hexapod,
    pose: ArrayLike,
    *,
    length_scale: float | None = None,
    geometric: bool = True,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
) -> np.ndarray:
    """Eigenvalues of the length-scaled stiffness ``S K S`` [N/m], ascending, (6,) or (N, 6)."""
    K = stiffness_matrix(hexapod, pose, geometric=geometric, loads=loads, gravity=gravity)
    return _scaled_eigenvalues(K, _scale(as_hexapod(hexapod), length_scale))


def _both(hexapod, poses, length_scale, loads, gravity, chunk=2048):
    """Lowest frequency [Hz] and smallest scaled stiffness eigenvalue [N/m], (N,) each."""
    hexapod = as_hexapod(hexapod)
    if hexapod.actuator is None or not hexapod.actuator.compliant:
        raise ModelError("actuator: the lowest natural frequency needs leg stiffness: give Actuator(stiffness=...) "
                         "or a HydraulicCylinder(bulk_modulus=...)")
    n = poses.shape[0]
    f = np.empty(n)
    s = np.empty(n)
    ell = _scale(hexapod, length_scale)
    loads = as_loads(loads)
    per_sample = any(ld.samples > 1 for ld in loads)
    g = gravity_vector(gravity)
    for a in range(0, n, chunk):
        b = min(a + chunk, n)
        part = [_rows(ld, a, b) for ld in loads] if per_sample else loads
        K_e, K_g, *_ = _stiffness_parts(hexapod, poses[a:b], part, g, MAX_CONDITION)
        K = K_e + K_g
        if np.all(np.abs(K - np.swapaxes(K, -1, -2)) <= 1e-10 * np.abs(K).max(axis=(1, 2), keepdims=True)):
            f[a:b] = natural_frequencies(K, mass_matrix(hexapod, poses[a:b]))[:, 0]
        else:  # non-conservative loads: the general eigenproblem, as modes() solves it
            f[a:b] = modes(hexapod, poses[a:b], loads=part, gravity=gravity).frequencies[:, 0]
        s[a:b] = _scaled_eigenvalues(K, ell)[:, 0]
    return f, s


def _rows(load: ExternalLoad, a: int, b: int) -> ExternalLoad:
    import dataclasses

    pick = (lambda arr: arr if arr.shape[0] == 1 else arr[a:b])
    return dataclasses.replace(load, force=pick(load.force), moment=pick(load.moment))


@dataclass(frozen=True, eq=False)
class StiffnessTrace:
    """Lowest natural frequency and smallest stiffness eigenvalue along a motion.

    Attributes
    ----------
    time : (N,), [s]
    lowest_frequency : (N,), [Hz]  (NaN where statically unstable)
    min_stiffness : (N,), [N/m]  (length-scaled, see the module notes)
    length_scale : float, [m]
    """

    time: np.ndarray
    lowest_frequency: np.ndarray
    min_stiffness: np.ndarray
    length_scale: float

    def minimum(self) -> dict:
        """The worst samples: ``{"lowest_frequency_Hz", "time_lowest_frequency_s",
        "min_stiffness_N_per_m", "time_min_stiffness_s"}`` (a NaN frequency is the worst)."""
        f = np.where(np.isnan(self.lowest_frequency), -np.inf, self.lowest_frequency)
        i, j = int(np.argmin(f)), int(np.argmin(self.min_stiffness))
        return {"lowest_frequency_Hz": float(self.lowest_frequency[i]), "time_lowest_frequency_s": float(self.time[i]),
                "min_stiffness_N_per_m": float(self.min_stiffness[j]), "time_min_stiffness_s": float(self.time[j])}

    def to_dataframe(self):
        """Columns ``time_s``, ``lowest_frequency_Hz``, ``min_stiffness_N_per_m``."""
        import pandas as pd

        return pd.DataFrame({"time_s": self.time, "lowest_frequency_Hz": self.lowest_frequency,
                             "min_stiffness_N_per_m": self.min_stiffness})


def stiffness_along_motion(
    hexapod: Hexapod,
    motion: Motion,
    *,
    length_scale: float | None = None,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
) -> StiffnessTrace:
    """Lowest natural frequency and smallest stiffness eigenvalue at every sample of a motion.

    Each sample is treated as an equilibrium holding the static load there (the modes of the
    platform stopped at that pose); ``loads`` may have one row per sample.
    """
    as_instance(motion, "motion", Motion)
    f, s = _both(hexapod, motion.pose, length_scale, loads, gravity)
    return StiffnessTrace(motion.time, f, s, _scale(hexapod, length_scale))


#: Working memory of one map point (its feasibility check, stiffness and modes) [bytes], a
#: generous estimate for the memory budget.
_BYTES_PER_POINT = 4096


@dataclass(frozen=True, eq=False)
class StiffnessMap:
    """Both numbers on a plane through the workspace (NaN outside it).

    ``u``, ``v`` (R,) [m] are the in-plane coordinates (``axis`` is the normal, at ``value``
    [m]); ``lowest_frequency`` [Hz] and ``min_stiffness`` [N/m] are (R, R), rows along ``v``.
    """

    axis: str
    value: float
    u: np.ndarray
    v: np.ndarray
    lowest_frequency: np.ndarray
    min_stiffness: np.ndarray


def stiffness_map(
    hexapod: Hexapod,
    workspace,
    *,
    axis: str = "z",
    value: float | None = None,
    resolution: int = 40,
    length_scale: float | None = None,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
) -> StiffnessMap:
    """The lowest frequency and smallest stiffness over a slice of a workspace.

    ``workspace`` is a :func:`~hexadyn.design.workspace_volume` result: its feasibility
    slice (:meth:`~hexadyn.design.WorkspaceResult.slice`) gives the plane's points, at the
    workspace's orientation; only feasible points are evaluated.
    """
    hexapod = as_hexapod(hexapod)
    as_instance(workspace, "workspace", WorkspaceResult, hint="the result of hexadyn.design.workspace_volume")
    if workspace._check is None:
        raise ArgumentError("workspace: it is empty (volume 0, no feasible position): there is no slice to map")
    axis = as_choice(axis, "axis", ("x", "y", "z"))
    value = None if value is None else as_float(value, "value", dim="length")
    resolution = as_int(resolution, "resolution", ge=2, le=10_000)
    check_memory(resolution**2 * _BYTES_PER_POINT, f"a stiffness map of {resolution} x {resolution} points",
                 "lower resolution")
    k = "xyz".index(axis)
    iu, iv = [j for j in range(3) if j != k]
    u, v, mask = workspace.slice(axis, value, resolution)
    at = float(workspace._check["neutral"][k] if value is None else value)
    U, V = np.meshgrid(u, v)
    f = np.full(U.shape, np.nan)
    s = np.full(U.shape, np.nan)
    if mask.any():
        pts = np.zeros((int(mask.sum()), 6))
        pts[:, iu], pts[:, iv], pts[:, k] = U[mask], V[mask], at
        pts[:, 3:] = workspace.orientation
        f[mask], s[mask] = _both(hexapod, pts, length_scale, loads, gravity)
    return StiffnessMap(axis, at, u, v, f, s)


def stiffness_violation(
    hexapod: Hexapod,
    limits: ActuatorLimits | None,
    pose: ArrayLike,
    *,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    length_scale: float | None = None,
) -> str | None:
    """``"frequency"`` or ``"stiffness"`` if a pose breaks ``limits.min_frequency`` /
    ``limits.min_stiffness`` (an unstable pose breaks both), else None."""
    hexapod = as_hexapod(hexapod)
    if limits is not None:
        as_instance(limits, "limits", ActuatorLimits)
    if limits is None or (limits.min_frequency is None and limits.min_stiffness is None):
        return None
    if hexapod.actuator is None or not hexapod.actuator.compliant:
        raise ModelError("ActuatorLimits.min_frequency/min_stiffness: the legs have no stiffness; give "
                         "Actuator(stiffness=...) or a HydraulicCylinder(bulk_modulus=...)")
    q, _ = as_batch(pose, (6,), "pose")
    f, s = _both(hexapod, q, length_scale, loads, gravity)
    if limits.min_frequency is not None and not np.all(f >= limits.min_frequency):
        return "frequency"
    if limits.min_stiffness is not None and not np.all(s >= limits.min_stiffness):
        return "stiffness"
    return None
