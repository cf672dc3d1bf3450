"""Cartesian stiffness of the platform: elastic legs plus the geometric (preload) term.

Each leg i exerts on the platform, at its joint A_i, the force ``f_i = F_i u_i + g_i``: the
axial leg force ``F_i`` and, with leg inertia (:class:`~hexadyn.LegModel`), the part of the
legs' weight carried by the platform joint, ``g_i = (kappa_i / L_i) P_i g + m_p,i g`` with
``kappa = m_c e_c - m_p e_p`` and ``P = I - u u^T`` (the gradient of the leg's potential
energy ``-g . (kappa u + m_p l)``; see docs/stiffness.md).  About an equilibrium pose the leg
force is ``F_i = F_hold,i - k_i (L_i - L_i0)``, the holding force of the static load
(gravity, payloads, constant loads; :func:`hexadyn.leg_forces`) minus the leg's spring.

For a small twist displacement ``xi = (dp, dtheta)`` of the platform (``p -> p + dp``,
``Rot -> exp([dtheta]x) Rot``, base components) the restoring wrench about O' changes by
``-K xi`` with

    K = J^T diag(k) J  +  K_g,
    K_g = -sum_i [[G_i, -G_i [r_i]], [[r_i] G_i, [f_i][r_i] - [r_i] G_i [r_i]]]  -  K_loads

where ``[a]`` is the cross-product matrix, ``r_i = Rot a_i``, ``G_i = d f_i / d l_i`` at
constant ``F_i`` (``F_i P_i / L_i`` plus the leg-weight term), the gravity of the moving body
adds ``[m g][rho]`` to the rotational block of ``K_loads`` and each external load adds its
own term (below).  ``K`` is symmetric at an equilibrium under conservative loads (gravity,
base-frame forces): then it is the Hessian of the potential energy.  It is **not**
symmetric under non-conservative loads: forces or couples that turn with the platform
(``frame="platform"``, follower loads) and constant couples.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_batch, as_bool
from ..errors import ModelError
from ..kinematics.inverse import kinematics_arrays
from ..kinematics.rotation import rpy_matrix
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod
from ..model.loads import ExternalLoad, stack_loads
from .inverse import STANDARD_GRAVITY, gravity_vector, leg_forces

__all__ = ["stiffness_matrix", "leg_stiffness", "leg_damping", "skew"]


def skew(v: np.ndarray) -> np.ndarray:
    """Cross-product matrices ``[v]`` (..., 3, 3) of vectors (..., 3): ``[v] w = v x w``."""
    v = np.asarray(v, dtype=np.float64)
    out = np.zeros(v.shape + (3,))
    out[..., 0, 1], out[..., 0, 2] = -v[..., 2], v[..., 1]
    out[..., 1, 0], out[..., 1, 2] = v[..., 2], -v[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -v[..., 1], v[..., 0]
    return out


def leg_stiffness(hexapod: Hexapod, lengths: np.ndarray) -> np.ndarray:
    """Axial stiffness of each leg [N/m], shape as ``lengths``; zeros without compliance.

    See :meth:`hexadyn.Actuator.leg_stiffness` (strut and oil column in series).
    """
    act = hexapod.actuator
    if act is None or not act.compliant:
        return np.zeros(np.shape(lengths))
    return act.leg_stiffness(lengths, hexapod.leg_limits)


def leg_damping(hexapod: Hexapod) -> np.ndarray:
    """Axial damping of each leg, (6,) [N s/m] (:attr:`hexadyn.Actuator.damping`; zeros if none)."""
    act = hexapod.actuator
    return np.zeros(6) if act is None else act.leg_damping


def _point_force_block(G: np.ndarray, f: np.ndarray, r: np.ndarray) -> np.ndarray:
    """d(wrench)/d(twist displacement) (..., 6, 6) of forces f (..., 3) at platform points
    r (..., 3) whose value changes by ``G (dp + dtheta x r)`` (G (..., 3, 3))."""
    S = skew(r)
    out = np.empty(G.shape[:-2] + (6, 6))
    out[..., :3, :3] = G
    out[..., :3, 3:] = -G @ S
    out[..., 3:, :3] = S @ G
    out[..., 3:, 3:] = skew(f) @ S - S @ G @ S
    return out


def _leg_weight(hexapod: Hexapod, u: np.ndarray, L: np.ndarray, g: np.ndarray):
    """Leg weight carried at A_i (N, 6, 3) and its gradient d/dl (N, 6, 3, 3)."""
    legs = hexapod.legs
    n = u.shape[0]
    if legs is None:
        return np.zeros((n, 6, 3)), np.zeros((n, 6, 3, 3))
    kappa = legs.cylinder_mass * legs.cylinder_com - legs.piston_mass * legs.piston_com  # (6,)
    ug = u @ g  # (N, 6)
    P = np.eye(3) - u[..., :, None] * u[..., None, :]
    f = (kappa / L)[..., None] * (P @ g) + legs.piston_mass[:, None] * g
    eye = np.eye(3)
    uu = u[..., :, None] * u[..., None, :]
    gu = g[:, None] * u[..., None, :]
    H = (kappa / L**2)[..., None, None] * (3.0 * ug[..., None, None] * uu - ug[..., None, None] * eye - gu - np.swapaxes(gu, -1, -2))
    return f, H


def _load_blocks(loads: Sequence[ExternalLoad], R: np.ndarray) -> np.ndarray:
    """d(load wrench about O')/d(twist displacement), (N, 6, 6)."""
    n = R.shape[0]
    out = np.zeros((n, 6, 6))
    lf, lm, lp, lplat = stack_loads(loads, n)
    for k in range(lf.shape[0]):
        f = np.broadcast_to(lf[k], (n, 3))
        m = np.broadcast_to(lm[k], (n, 3))
        r = R @ lp[k]
        if lplat[k]:  # follower load: its components turn with the platform
            f = np.einsum("nij,nj->ni", R, f)
            m = np.einsum("nij,nj->ni", R, m)
            Sf = skew(f)
            out[:, :3, 3:] -= Sf
            out[:, 3:, 3:] += Sf @ skew(r) - skew(r) @ Sf - skew(m)
        else:  # dead load: only its point of application turns
            out[:, 3:, 3:] += skew(f) @ skew(r)
    return out


def _stiffness_parts(hexapod, q, loads, g, max_condition):
    """Elastic and geometric stiffness (N, 6, 6), J, holding forces, leg stiffness (N, 6)."""
    L, _, _, J = kinematics_arrays(hexapod, q)
    k = leg_stiffness(hexapod, L)
    if not np.all(np.isfinite(k)):
        n, i = (int(v) for v in np.argwhere(~np.isfinite(k))[0])
        raise ModelError(f"actuator: the stiffness of leg {i + 1} is {k[n, i]} N/m at pose sample {n} (overflow); "
                         "check the actuator's stiffness, bulk_modulus, bore, rod and dead volumes")
    K_e = np.einsum("nki,nk,nkj->nij", J, k, J)
    F = leg_forces(hexapod, q, loads=loads, gravity=g, max_condition=max_condition)
    R = rpy_matrix(q[:, 3:])
    r = np.einsum("nij,kj->nki", R, hexapod.platform_joints)
    u = J[:, :, :3]
    P = np.eye(3) - u[..., :, None] * u[..., None, :]
    f_w, H = _leg_weight(hexapod, u, L, g)
    f = F[..., None] * u + f_w
    G = (F / L)[..., None, None] * P + H
    dW = _point_force_block(G, f, r).sum(axis=1)
    body = hexapod.moving_body
    rho = R @ body.com
    dW[:, 3:, 3:] += skew(body.mass * g) @ skew(rho)
    dW += _load_blocks(tuple(loads), R)
    return K_e, -dW, J, F, k


def stiffness_matrix(
    hexapod: Hexapod,
    pose: ArrayLike,
    *,
    geometric: bool = True,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
) -> np.ndarray:
    """Stiffness of the platform at O', in base axes and twist coordinates.

    Parameters
    ----------
    hexapod : Hexapod
        Its ``actuator`` gives the legs' stiffness (:meth:`hexadyn.Actuator.leg_stiffness`:
        the strut and the oil column in series); legs without either have none.
    pose : array_like, shape (6,) or (N, 6), [m, rad]
    geometric : bool
        Add the term from the leg forces that hold the static load (gravity of the platform,
        payloads and legs, and ``loads``).  False: ``J^T diag(k) J`` only.
    loads : sequence of ExternalLoad
        Constant (or one row per pose) loads held at the pose.
    gravity : float or (3,), [m/s^2]
    max_condition : float
        Poses whose Jacobian's condition number exceeds it raise
        :class:`~hexadyn.errors.SingularPoseError` (the holding forces are undefined there).

    Returns
    -------
    ndarray, shape (6, 6) or (N, 6, 6)
        ``K`` with ``d(restoring wrench) = -K (dp, dtheta)``: rows and columns (x, y, z,
        rotation about base x, y, z); blocks in N/m, N/rad (and N m/m), N m/rad.  Symmetric
        at equilibrium under conservative loads; see the module notes for when it is not.

    Raises
    ------
    UnreachablePoseError, SingularPoseError
        As :func:`hexadyn.leg_forces`.
    """
    hexapod = as_hexapod(hexapod)
    q, single = as_batch(pose, (6,), "pose")
    geometric = as_bool(geometric, "geometric")
    g = gravity_vector(gravity)
    K_e, K_g, *_ = _stiffness_parts(hexapod, q, loads, g, max_condition)
    K = K_e + K_g if geometric else K_e
    return K[0] if single else K
