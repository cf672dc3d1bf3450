"""Mass and stiffness matrices of the closed-chain hexapod recomputed with Pinocchio.

* **Mass matrix.**  Pinocchio's composite-rigid-body algorithm (``pin.crba``) gives the
  tree's joint-space mass matrix ``M_tree`` (24 x 24: free flyer, and per leg two universal
  angles and the prismatic length) at the tree state that closes the loops
  (:func:`~hexadyn.crosscheck.pinocchio_legs.closed_chain_state`).  The loop closures
  ``Jc v = 0`` fix the leg rates from the free flyer's, ``v = T v_ff`` with
  ``T = [I; -Jc_legs^-1 Jc_ff]``, so the platform's mass matrix is ``T^T M_tree T``; the free
  flyer's velocity is the local one, ``(Rot^T v, Rot^T omega)``, and a congruence with
  ``blockdiag(Rot^T, Rot^T)`` turns it into twist coordinates (base axes).
* **Stiffness.**  ``K = J^T (diag(k) J + dF_static / dxi)``: the legs' springs plus the
  change of the actuator forces that hold the displaced pose statically, the latter by
  central differences of Pinocchio's closed-chain static forces
  (:func:`~hexadyn.crosscheck.pinocchio_legs.closed_chain_dynamics` at rest), ``J`` from
  :func:`~hexadyn.crosscheck.pinocchio_model.leg_jacobian`.

Pinocchio is optional (``pip install hexadyn[crosscheck]``) and imported when called.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.spatial.transform import Rotation

from .pinocchio_legs import build_closed_chain_model, closed_chain_dynamics, closed_chain_state
from .pinocchio_model import STANDARD_GRAVITY, _pinocchio, leg_jacobian, pinocchio_state, rotation_matrices

__all__ = ["closed_chain_mass_matrix", "closed_chain_stiffness", "closed_chain_frequencies"]


class _AtRest:
    """The minimal motion object pinocchio_state and closed_chain_dynamics read."""

    def __init__(self, pose):
        self.pose = np.atleast_2d(np.asarray(pose, dtype=np.float64))
        self.pose_rate = np.zeros_like(self.pose)
        self.pose_accel = np.zeros_like(self.pose)
        self.time = np.zeros(self.pose.shape[0])


def closed_chain_mass_matrix(hexapod, pose: ArrayLike, chain=None) -> np.ndarray:
    """Platform mass matrix (6, 6) in twist coordinates, from Pinocchio's CRBA and the loop closures."""
    pin = _pinocchio()
    chain = build_closed_chain_model(hexapod) if chain is None else chain
    model = chain.model
    data = model.createData()
    config, _, _, R = pinocchio_state(_AtRest(pose))
    q, _, _, Jc, _ = closed_chain_state(chain, config[0], np.zeros(6), np.zeros(6), data)
    M = np.array(pin.crba(model, data, q))
    M = np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle
    legs_v = chain.leg_v.ravel()
    T = np.zeros((model.nv, 6))
    T[:6] = np.eye(6)
    T[legs_v] = -np.linalg.solve(Jc[:, legs_v], Jc[:, :6])
    G = np.zeros((6, 6))
    G[:3, :3] = G[3:, 3:] = R[0].T  # local velocity of the free flyer from the twist
    return G.T @ (T.T @ M @ T) @ G


def _displaced(pose, xi):
    R = Rotation.from_rotvec(xi[3:]).as_matrix() @ rotation_matrices(pose[3:])[0]
    return np.concatenate([pose[:3] + xi[:3], Rotation.from_matrix(R).as_euler("xyz")])


def closed_chain_stiffness(hexapod, pose: ArrayLike, leg_stiffness: ArrayLike, *, loads: Sequence = (),
                           gravity: float | ArrayLike = STANDARD_GRAVITY, step: float = 1e-6) -> np.ndarray:
    """Stiffness (6, 6) at O' in twist coordinates: leg springs plus the static-force change.

    ``leg_stiffness`` (6,) [N/m]; the static forces come from Pinocchio's closed chain with
    ``gravity`` and ``loads``; ``step`` [m, rad] of the central differences.
    """
    pose = np.asarray(pose, dtype=np.float64)
    chain = build_closed_chain_model(hexapod, gravity)
    dF = np.empty((6, 6))
    for j in range(6):
        e = np.zeros(6)
        e[j] = step
        plus = closed_chain_dynamics(hexapod, _AtRest(_displaced(pose, e)), loads, gravity, chain).leg_forces[0]
        minus = closed_chain_dynamics(hexapod, _AtRest(_displaced(pose, -e)), loads, gravity, chain).leg_forces[0]
        dF[:, j] = (plus - minus) / (2 * step)
    J = leg_jacobian(hexapod, pose[None])[0]
    K = J.T @ (np.asarray(leg_stiffness, dtype=np.float64)[:, None] * J + dF)
    return K


def closed_chain_frequencies(hexapod, pose: ArrayLike, leg_stiffness: ArrayLike, **kw) -> np.ndarray:
    """Natural frequencies [Hz] (6,), ascending, of Pinocchio's mass and stiffness matrices."""
    from scipy.linalg import eigh

    K = closed_chain_stiffness(hexapod, pose, leg_stiffness, **kw)
    M = closed_chain_mass_matrix(hexapod, pose)
    lam = eigh(0.5 * (K + K.T), M, eigvals_only=True)
    return np.sqrt(lam) / (2 * np.pi)
