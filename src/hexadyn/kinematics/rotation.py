"""Roll-pitch-yaw orientation and the rate maps of the paper (Eq. 2 and Eq. 10).

Orientation is ``(roll, pitch, yaw) = (phi, theta, psi)`` in rad and

    Rot = Rz(psi) @ Ry(theta) @ Rx(phi)

maps platform-frame components to base-frame components (intrinsic Z-Y'-X''; the paper's
passive matrix T is ``Rot.T``).  The body angular velocity (platform frame) is

    omega_b = E(phi, theta) @ (phi_dot, theta_dot, psi_dot)                (paper Eq. 10)

and its derivative ``alpha_b = E @ angles_ddot + E_dot @ angles_dot``, which the paper does
not print.  Base-frame components are ``Rot @ omega_b`` and ``Rot @ alpha_b``.

Every function takes one sample (shape (3,)) or a batch (N, 3) and answers in kind.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..errors import ArgumentError
from .. import _kernels
from .._arrays import as_batch

__all__ = [
    "rpy_matrix",
    "matrix_to_rpy",
    "euler_rate_matrix",
    "body_angular_velocity",
    "body_angular_acceleration",
    "euler_rates_from_body_velocity",
]


def rpy_matrix(angles: ArrayLike) -> np.ndarray:
    """Rotation matrix platform -> base from roll, pitch, yaw.

    Parameters
    ----------
    angles : array_like, shape (3,) or (N, 3), [rad]
        Roll phi, pitch theta, yaw psi.

    Returns
    -------
    ndarray, shape (3, 3) or (N, 3, 3)
        ``Rz(psi) @ Ry(theta) @ Rx(phi)``.

    Examples
    --------
    >>> rpy_matrix([0.0, 0.0, np.pi / 2]).round(12)[0]
    array([ 0., -1.,  0.])
    """
    batch, single = as_batch(angles, (3,), "angles")
    out = np.empty((batch.shape[0], 3, 3))
    _kernels.rotation_batch(batch, out)
    return out[0] if single else out


def matrix_to_rpy(matrix: ArrayLike) -> np.ndarray:
    """Roll, pitch, yaw [rad] of rotation matrices (inverse of :func:`rpy_matrix`).

    Parameters
    ----------
    matrix : array_like, shape (3, 3) or (N, 3, 3)
        Platform-to-base rotation matrices (orthonormal to 1e-6, determinant +1).

    Returns
    -------
    ndarray, shape (3,) or (N, 3), [rad]
        Pitch in [-pi/2, pi/2] (by atan2, accurate also near +-90 deg), roll and yaw in
        [-pi, pi].  At pitch = +-pi/2 (gimbal lock) only roll -+ yaw is defined; roll = 0 is
        returned and the whole turn about the vertical goes to yaw.  The same kernel
        (``_kernels.matrix_rpy``) gives the angles of the forward kinematics and dynamics.

    Raises
    ------
    ValueError
        If a matrix is not a rotation (``R^T R`` off the identity by more than 1e-6, or
        ``det R < 0``), naming the sample.
    """
    batch, single = as_batch(matrix, (3, 3), "matrix")
    err = np.abs(np.einsum("nki,nkj->nij", batch, batch) - np.eye(3)).max(axis=(1, 2), initial=0.0)
    bad = ~(err <= 1e-6) | (np.linalg.det(batch) < 0) if batch.shape[0] else np.zeros(0, dtype=bool)
    if np.any(bad):
        k = int(np.argmax(bad))
        raise ArgumentError(f"matrix: sample {k} is not a rotation matrix (|R^T R - I| = {err[k]:.3g}, "
                         f"det = {np.linalg.det(batch[k]):.6g})")
    out = np.empty((batch.shape[0], 3))
    _kernels.rpy_batch(batch, out)
    return out[0] if single else out


def euler_rate_matrix(angles: ArrayLike) -> np.ndarray:
    """E(phi, theta) of paper Eq. 10: omega_b = E @ (phi_dot, theta_dot, psi_dot).

    Returns shape (3, 3) or (N, 3, 3); singular at pitch = +-pi/2.
    """
    batch, single = as_batch(angles, (3,), "angles")
    cf, sf = np.cos(batch[:, 0]), np.sin(batch[:, 0])
    ct, st = np.cos(batch[:, 1]), np.sin(batch[:, 1])
    E = np.zeros((batch.shape[0], 3, 3))
    E[:, 0, 0] = 1.0
    E[:, 0, 2] = -st
    E[:, 1, 1] = cf
    E[:, 1, 2] = sf * ct
    E[:, 2, 1] = -sf
    E[:, 2, 2] = cf * ct
    return E[0] if single else E


def _rates(angles, rates, accels):
    a, single = as_batch(angles, (3,), "angles")
    r, _ = as_batch(rates, (3,), "rates")
    c, _ = as_batch(np.zeros_like(r) if accels is None else accels, (3,), "accels")
    if not (a.shape == r.shape == c.shape):
        raise ArgumentError(f"angles, rates and accels must have the same shape, got {a.shape}, {r.shape}, {c.shape}")
    wb = np.empty_like(a)
    ab = np.empty_like(a)
    _kernels.body_rates_batch(a, r, c, wb, ab)
    return wb, ab, single


def body_angular_velocity(angles: ArrayLike, rates: ArrayLike) -> np.ndarray:
    """Platform-frame angular velocity omega_b [rad/s] from Euler angles and their rates.

    Parameters
    ----------
    angles : array_like, shape (3,) or (N, 3), [rad]
    rates : array_like, same shape, [rad/s]
    """
    wb, _, single = _rates(angles, rates, None)
    return wb[0] if single else wb


def body_angular_acceleration(angles: ArrayLike, rates: ArrayLike, accels: ArrayLike) -> np.ndarray:
    """Platform-frame angular acceleration d(omega_b)/dt [rad/s^2].

    ``alpha_b = E(angles) @ accels + dE/dt @ rates``; the base-frame angular acceleration is
    ``Rot @ alpha_b`` (the derivative of ``Rot`` contributes ``omega x omega = 0``).
    """
    _, ab, single = _rates(angles, rates, accels)
    return ab[0] if single else ab


def euler_rates_from_body_velocity(angles: ArrayLike, omega_body: ArrayLike) -> np.ndarray:
    """Invert Eq. 10: Euler-angle rates [rad/s] from the body angular velocity.

    Raises
    ------
    ValueError
        At pitch = +-pi/2, where the roll-pitch-yaw rates are undefined.
    """
    a, single = as_batch(angles, (3,), "angles")
    w, _ = as_batch(omega_body, (3,), "omega_body")
    ct = np.cos(a[:, 1])
    if np.any(np.abs(ct) < 1e-12):
        i = int(np.argmax(np.abs(ct) < 1e-12))
        raise ArgumentError(f"sample {i}: pitch = {a[i, 1]:.6g} rad is +-pi/2; Euler rates are undefined there")
    E = euler_rate_matrix(a)
    out = np.linalg.solve(E, w[..., None])[..., 0]
    return out[0] if single else out
