"""Natural frequencies and mode shapes of the platform on its compliant legs.

About an equilibrium pose (zero velocity, the legs holding the static load) the platform's
small motion ``xi = (dp, dtheta)`` (twist coordinates at O', base axes) obeys

    M xi'' + C xi' + K xi = 0

with ``M`` the task-space mass matrix of platform, payloads and legs
(:func:`hexadyn.task_space_dynamics` at zero twist: the inverse dynamics' own inertia, leg
cylinders and pistons included), ``K`` from :func:`hexadyn.stiffness_matrix` and
``C = J^T diag(c) J`` from the legs' axial damping.  The undamped modes solve
``K phi = omega^2 M phi``; shapes are mass-normalised (``phi^T M phi = 1``), and each mode's
damping ratio is the modal one, ``zeta = phi^T C phi / (2 omega)`` (exact when ``C`` is
proportional to ``K`` and ``M``; :func:`hexadyn.linearize` gives the exact damped poles).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
import html
from os import PathLike

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_batch, as_bool
from ..errors import ModelError
from ..kinematics.rotation import rpy_matrix
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod
from ..model._display import Displayed, span_text
from ..model.loads import ExternalLoad
from .inverse import STANDARD_GRAVITY, gravity_vector, task_space_dynamics
from .stiffness import _stiffness_parts, leg_damping

__all__ = ["ModalResult", "modes", "mass_matrix", "natural_frequencies", "MOTION_NAMES", "SHAPE_COLUMNS"]

#: Readable names of the six twist coordinates (rotations about the base axes x, y, z).
MOTION_NAMES = ("x translation", "y translation", "z translation", "roll", "pitch", "yaw")
#: Column names (with units) of the six twist coordinates of a mode shape.
SHAPE_COLUMNS = ("x_m", "y_m", "z_m", "rx_rad", "ry_rad", "rz_rad")


@dataclass(frozen=True, eq=False, repr=False)
class ModalResult(Displayed):
    """Modes of the platform at one pose or N poses (single-pose arrays drop the N axis).

    Attributes
    ----------
    pose : (6,) or (N, 6), [m, rad]
    frequencies : (6,) or (N, 6), [Hz]
        Undamped natural frequencies, ascending; NaN for a mode with ``omega^2 < 0`` (the pose
        is statically unstable: the load buckles the legs).
    damping_ratios : (6,) or (N, 6)
        Modal damping ratios ``phi^T C phi / (2 omega)`` [-].
    shapes : (6, 6) or (N, 6, 6)
        Column j is mode j: ``(dx, dy, dz, drx, dry, drz)`` [m, rad] of the twist coordinates
        (rotations about the base axes), mass-normalised; its largest-energy component is
        positive.
    labels : tuple of str, or tuple of N such tuples
        The dominant motion of each mode, e.g. ``"x translation + pitch"``: the coordinates
        holding at least a quarter of the largest share of the mode's kinetic energy
        ``phi_i^2 M_ii``, largest first.
    eigenvalues : (6,) or (N, 6), [rad^2/s^2]
        ``omega^2``, ascending (the real parts if ``K`` is not symmetric).
    mass_matrix, stiffness_matrix, damping_matrix : (6, 6) or (N, 6, 6)
        ``M`` [kg, kg m, kg m^2], ``K`` [N/m, N/rad, N m/rad], ``C`` [N s/m, ...].
    """

    pose: np.ndarray
    frequencies: np.ndarray
    damping_ratios: np.ndarray
    shapes: np.ndarray
    labels: tuple
    eigenvalues: np.ndarray
    mass_matrix: np.ndarray
    stiffness_matrix: np.ndarray
    damping_matrix: np.ndarray

    @property
    def single(self) -> bool:
        return self.pose.ndim == 1

    def _summary(self) -> list[tuple[str, str]]:
        if self.single:
            f = ", ".join("unstable" if not np.isfinite(x) else f"{x:.4g}" for x in self.frequencies)
            return [("frequencies", f"{f} Hz"), ("lowest", f"{self.labels[0]}")]
        return [("N", str(self.pose.shape[0])),
                ("lowest frequency", span_text(self.frequencies[:, 0], "Hz")),
                ("highest frequency", span_text(self.frequencies[:, -1], "Hz"))]

    def _html_extra(self) -> str:
        if not self.single:
            return ""
        rows = "".join(
            f"<tr><td>{j + 1}</td><td>{'unstable' if not np.isfinite(f) else f'{f:.4g}'}</td>"
            f"<td>{z:.3g}</td><td>{html.escape(str(lab))}</td></tr>"
            for j, (f, z, lab) in enumerate(zip(self.frequencies, self.damping_ratios, self.labels)))
        return ("<table><tr><th>mode</th><th>frequency [Hz]</th><th>damping ratio [-]</th>"
                f"<th>dominant motion</th></tr>{rows}</table>")

    @property
    def lowest_frequency(self):
        """The lowest natural frequency [Hz], a float or (N,)."""
        f = self.frequencies[..., 0]
        return float(f) if self.single else f

    def to_dataframe(self):
        """One row per pose and mode: ``pose_index``, ``mode`` (1-6), ``frequency_Hz``,
        ``damping_ratio``, ``label`` and the shape ``x_m`` ... ``rz_rad``."""
        import pandas as pd

        f = np.atleast_2d(self.frequencies)
        z = np.atleast_2d(self.damping_ratios)
        S = self.shapes[None] if self.single else self.shapes
        labels = (self.labels,) if self.single else self.labels
        n = f.shape[0]
        cols = {
            "pose_index": np.repeat(np.arange(n), 6),
            "mode": np.tile(np.arange(1, 7), n),
            "frequency_Hz": f.ravel(),
            "damping_ratio": z.ravel(),
            "label": [lab for row in labels for lab in row],
        }
        for i, name in enumerate(SHAPE_COLUMNS):
            cols[name] = S[:, i, :].ravel()
        return pd.DataFrame(cols)

    def to_csv(self, path: str | PathLike, **kwargs) -> None:
        """Write :meth:`to_dataframe` atomically."""
        from .._files import write_dataframe

        write_dataframe(self.to_dataframe(), path, **kwargs)


def mass_matrix(hexapod: Hexapod, pose: ArrayLike, *, max_condition: float = MAX_CONDITION) -> np.ndarray:
    """Task-space mass matrix at rest, (6, 6) or (N, 6, 6): platform, payloads and legs.

    The inertial part of the inverse dynamics for unit twist accelerations at zero twist
    (:func:`hexadyn.task_space_dynamics`), so the modes use exactly the inverse dynamics'
    inertia.
    """
    hexapod = as_hexapod(hexapod)
    q, single = as_batch(pose, (6,), "pose")
    R = rpy_matrix(q[:, 3:])
    M, _, _ = task_space_dynamics(hexapod, q[:, :3], R, np.zeros((q.shape[0], 6)), gravity=0.0, max_condition=max_condition)
    return M[0] if single else M


def modes(
    hexapod: Hexapod,
    pose: ArrayLike,
    *,
    geometric: bool = True,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
) -> ModalResult:
    """Natural frequencies, damping ratios and mode shapes of the platform at a pose.

    Parameters
    ----------
    hexapod : Hexapod
        With compliant legs: ``Actuator(stiffness=...)`` and/or a hydraulic cylinder with a
        ``bulk_modulus`` (and ``Actuator(damping=...)`` for damping ratios); leg inertia from
        ``hexapod.legs``.
    pose : array_like, (6,) or (N, 6), [m, rad]
    geometric, loads, gravity, max_condition
        As :func:`hexadyn.stiffness_matrix` (the static load the legs hold).

    Returns
    -------
    ModalResult

    Raises
    ------
    ModelError
        If the legs have no stiffness (the platform on force-source legs has no modes).
    """
    hexapod = as_hexapod(hexapod)
    if hexapod.actuator is None or not hexapod.actuator.compliant:
        raise ModelError("actuator: modes need leg stiffness: give Actuator(stiffness=...) or a "
                         "HydraulicCylinder(bulk_modulus=...)")
    q, single = as_batch(pose, (6,), "pose")
    geometric = as_bool(geometric, "geometric")
    g = gravity_vector(gravity)
    K_e, K_g, J, _, _ = _stiffness_parts(hexapod, q, loads, g, max_condition)
    K = K_e + K_g if geometric else K_e
    M = mass_matrix(hexapod, q, max_condition=max_condition)
    C = np.einsum("nki,k,nkj->nij", J, leg_damping(hexapod), J)
    lam, phi = _solve_modes(K, M)
    omega = np.sqrt(np.where(lam > 0, lam, np.nan))
    zeta = np.einsum("nij,nik,nkj->nj", phi, C, phi) / (2.0 * omega)
    labels = _labels(phi, M)
    out = dict(pose=q, frequencies=omega / (2 * np.pi), damping_ratios=zeta, shapes=phi, eigenvalues=lam,
               mass_matrix=M, stiffness_matrix=K, damping_matrix=C)
    if single:
        out = {key: value[0] for key, value in out.items()}
        return ModalResult(labels=labels[0], **out)
    return ModalResult(labels=labels, **out)


def _solve_modes(K: np.ndarray, M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (N, 6) ascending and mass-normalised shapes (N, 6, 6) of K phi = lam M phi."""
    from scipy.linalg import eig, eigh

    n = K.shape[0]
    lam = np.empty((n, 6))
    phi = np.empty((n, 6, 6))
    for k in range(n):
        Kk = K[k]
        scale = np.max(np.abs(Kk))
        if np.max(np.abs(Kk - Kk.T)) <= 1e-10 * scale:
            w, v = eigh(0.5 * (Kk + Kk.T), M[k])
        else:  # non-conservative loads: real parts of the (nearly real) eigenpairs
            w, v = eig(Kk, M[k])
            order = np.argsort(w.real)
            w, v = w.real[order], v.real[:, order]
            v = v / np.sqrt(np.einsum("ij,ik,kj->j", v, M[k], v))
        energy = v**2 * np.diag(M[k])[:, None]
        big = np.argmax(energy, axis=0)
        v = v * np.sign(v[big, np.arange(6)])
        lam[k], phi[k] = w, v
    return lam, phi


def _labels(phi: np.ndarray, M: np.ndarray) -> tuple[tuple[str, ...], ...]:
    """Readable dominant motions of the mode shapes (columns of phi (N, 6, 6)), per pose."""
    energy = phi**2 * np.diagonal(M, axis1=1, axis2=2)[:, :, None]
    share = (energy / energy.max(axis=1, keepdims=True)).transpose(0, 2, 1).tolist()  # (N, mode, coord)
    order = np.argsort(-energy, axis=1, kind="stable").transpose(0, 2, 1).tolist()
    return tuple(tuple(" + ".join(MOTION_NAMES[i] for i in o if sh[i] >= 0.25) for o, sh in zip(orders, shares))
                 for orders, shares in zip(order, share))


def natural_frequencies(K: np.ndarray, M: np.ndarray) -> np.ndarray:
    """Undamped natural frequencies [Hz] (N, 6), ascending, of symmetric K and M (N, 6, 6).

    Batched: ``M = L L^T`` (Cholesky), eigenvalues of ``L^-1 K L^-T``; NaN where negative.
    """
    Linv = np.linalg.inv(np.linalg.cholesky(M))
    A = Linv @ K @ np.swapaxes(Linv, -1, -2)
    lam = np.linalg.eigvalsh(0.5 * (A + np.swapaxes(A, -1, -2)))
    return np.sqrt(np.where(lam > 0, lam, np.nan)) / (2 * np.pi)
