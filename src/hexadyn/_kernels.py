"""Compiled per-pose kernels (numba), batched over the first axis.

These are the only place where the physics is evaluated number by number; the public modules
(:mod:`hexadyn.rotation`, :mod:`hexadyn.kinematics`, :mod:`hexadyn.dynamics`) validate
their input, allocate the outputs and call in here.  Kernels trust their input: float64,
C-contiguous, shapes as documented.  Every output array is passed in and filled in place.

Notation (docs/conventions.md, docs/theory.md): pose = (x, y, z, roll phi, pitch theta,
yaw psi); ``R = Rz(psi) Ry(theta) Rx(phi)`` maps platform to base components; ``a_i``
platform joints (platform frame), ``b_i`` base joints (base frame); ``r_i = R a_i``;
``l_i = p + r_i - b_i``; ``u_i = l_i / |l_i|``; the leg Jacobian row is ``[u_i, r_i x u_i]``
so that leg rates = J @ [v_O', omega] (base-frame components).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(**_JIT)
def rotation(phi, theta, psi, R):
    """Fill R (3, 3) with Rz(psi) @ Ry(theta) @ Rx(phi) (paper Eq. 2 transposed)."""
    cf = math.cos(phi)
    sf = math.sin(phi)
    ct = math.cos(theta)
    st = math.sin(theta)
    cp = math.cos(psi)
    sp = math.sin(psi)
    R[0, 0] = cp * ct
    R[0, 1] = cp * st * sf - sp * cf
    R[0, 2] = cp * st * cf + sp * sf
    R[1, 0] = sp * ct
    R[1, 1] = sp * st * sf + cp * cf
    R[1, 2] = sp * st * cf - cp * sf
    R[2, 0] = -st
    R[2, 1] = ct * sf
    R[2, 2] = ct * cf


@njit(**_JIT)
def body_rates(phi, theta, dphi, dtheta, dpsi, ddphi, ddtheta, ddpsi):
    """Body angular velocity (paper Eq. 10) and its time derivative, platform frame.

    Returns ``(w0, w1, w2, a0, a1, a2)``: omega_b and alpha_b = E ddq + dE/dt dq.
    """
    cf = math.cos(phi)
    sf = math.sin(phi)
    ct = math.cos(theta)
    st = math.sin(theta)
    w0 = dphi - dpsi * st
    w1 = dtheta * cf + dpsi * ct * sf
    w2 = -dtheta * sf + dpsi * ct * cf
    a0 = ddphi - ddpsi * st - dpsi * ct * dtheta
    a1 = ddtheta * cf + ddpsi * ct * sf - dtheta * sf * dphi + dpsi * (cf * ct * dphi - sf * st * dtheta)
    a2 = -ddtheta * sf + ddpsi * ct * cf - dtheta * cf * dphi - dpsi * (sf * ct * dphi + cf * st * dtheta)
    return w0, w1, w2, a0, a1, a2


@njit(**_JIT)
def _frame(pose, rate, accel, n, R):
    """Fill R for sample n; return base-frame (omega, alpha) and body-frame (omega_b, alpha_b)."""
    rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
    w0, w1, w2, a0, a1, a2 = body_rates(
        pose[n, 3], pose[n, 4], rate[n, 3], rate[n, 4], rate[n, 5], accel[n, 3], accel[n, 4], accel[n, 5]
    )
    wx = R[0, 0] * w0 + R[0, 1] * w1 + R[0, 2] * w2
    wy = R[1, 0] * w0 + R[1, 1] * w1 + R[1, 2] * w2
    wz = R[2, 0] * w0 + R[2, 1] * w1 + R[2, 2] * w2
    bx = R[0, 0] * a0 + R[0, 1] * a1 + R[0, 2] * a2
    by = R[1, 0] * a0 + R[1, 1] * a1 + R[1, 2] * a2
    bz = R[2, 0] * a0 + R[2, 1] * a1 + R[2, 2] * a2
    return wx, wy, wz, bx, by, bz, w0, w1, w2, a0, a1, a2


@njit(**_JIT)
def _legs(pose, rate, accel, n, a, b, R, wx, wy, wz, bx, by, bz, lengths, speeds, accels, J):
    """Leg lengths, rates, accelerations and Jacobian rows of sample n (written at [n])."""
    px = pose[n, 0]
    py = pose[n, 1]
    pz = pose[n, 2]
    vx0 = rate[n, 0]
    vy0 = rate[n, 1]
    vz0 = rate[n, 2]
    ax0 = accel[n, 0]
    ay0 = accel[n, 1]
    az0 = accel[n, 2]
    for i in range(6):
        # r = R a_i (base components of the platform joint offset)
        rx = R[0, 0] * a[i, 0] + R[0, 1] * a[i, 1] + R[0, 2] * a[i, 2]
        ry = R[1, 0] * a[i, 0] + R[1, 1] * a[i, 1] + R[1, 2] * a[i, 2]
        rz = R[2, 0] * a[i, 0] + R[2, 1] * a[i, 1] + R[2, 2] * a[i, 2]
        lx = px + rx - b[i, 0]
        ly = py + ry - b[i, 1]
        lz = pz + rz - b[i, 2]
        length = math.sqrt(lx * lx + ly * ly + lz * lz)
        inv = 1.0 / length
        ux = lx * inv
        uy = ly * inv
        uz = lz * inv
        J[n, i, 0] = ux
        J[n, i, 1] = uy
        J[n, i, 2] = uz
        J[n, i, 3] = ry * uz - rz * uy
        J[n, i, 4] = rz * ux - rx * uz
        J[n, i, 5] = rx * uy - ry * ux
        # velocity of joint A_i: v + w x r
        tx = wy * rz - wz * ry
        ty = wz * rx - wx * rz
        tz = wx * ry - wy * rx
        vx = vx0 + tx
        vy = vy0 + ty
        vz = vz0 + tz
        speed = ux * vx + uy * vy + uz * vz
        # acceleration of A_i: a + al x r + w x (w x r)
        ax = ax0 + (by * rz - bz * ry) + (wy * tz - wz * ty)
        ay = ay0 + (bz * rx - bx * rz) + (wz * tx - wx * tz)
        az = az0 + (bx * ry - by * rx) + (wx * ty - wy * tx)
        lengths[n, i] = length
        speeds[n, i] = speed
        accels[n, i] = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - speed * speed) * inv


@njit(**_JIT)
def rotation_batch(angles, out):
    """angles (N, 3) roll, pitch, yaw -> out (N, 3, 3)."""
    for n in range(angles.shape[0]):
        rotation(angles[n, 0], angles[n, 1], angles[n, 2], out[n])


@njit(**_JIT)
def body_rates_batch(angles, rates, accels, wb, ab):
    """Euler angles, rates, accelerations (N, 3) -> body omega, alpha (N, 3)."""
    for n in range(angles.shape[0]):
        w0, w1, w2, a0, a1, a2 = body_rates(
            angles[n, 0], angles[n, 1], rates[n, 0], rates[n, 1], rates[n, 2], accels[n, 0], accels[n, 1], accels[n, 2]
        )
        wb[n, 0], wb[n, 1], wb[n, 2] = w0, w1, w2
        ab[n, 0], ab[n, 1], ab[n, 2] = a0, a1, a2


@njit(**_JIT)
def lengths_batch(pose, a, b, lengths):
    """Leg lengths only (N, 6): the cheap path for feasibility checks and sweeps."""
    R = np.empty((3, 3))
    for n in range(pose.shape[0]):
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        for i in range(6):
            lx = pose[n, 0] + R[0, 0] * a[i, 0] + R[0, 1] * a[i, 1] + R[0, 2] * a[i, 2] - b[i, 0]
            ly = pose[n, 1] + R[1, 0] * a[i, 0] + R[1, 1] * a[i, 1] + R[1, 2] * a[i, 2] - b[i, 1]
            lz = pose[n, 2] + R[2, 0] * a[i, 0] + R[2, 1] * a[i, 1] + R[2, 2] * a[i, 2] - b[i, 2]
            lengths[n, i] = math.sqrt(lx * lx + ly * ly + lz * lz)


@njit(**_JIT)
def kinematics_batch(pose, rate, accel, a, b, lengths, speeds, accels, J):
    """Full leg kinematics for N poses: (N, 6) lengths, speeds, accelerations; J (N, 6, 6)."""
    R = np.empty((3, 3))
    for n in range(pose.shape[0]):
        wx, wy, wz, bx, by, bz, _, _, _, _, _, _ = _frame(pose, rate, accel, n, R)
        _legs(pose, rate, accel, n, a, b, R, wx, wy, wz, bx, by, bz, lengths, speeds, accels, J)


@njit(**_JIT)
def _lu_factor(A, piv, dinv):
    """In-place LU with partial pivoting of a 6x6 matrix; returns False if exactly singular.

    ``dinv`` receives the reciprocals of U's diagonal (multiplications are cheaper than
    divisions in the substitutions).
    """
    for k in range(6):
        p = k
        big = abs(A[k, k])
        for i in range(k + 1, 6):
            if abs(A[i, k]) > big:
                big = abs(A[i, k])
                p = i
        piv[k] = p
        if big == 0.0 or not math.isfinite(big):
            return False
        if p != k:
            for j in range(6):
                tmp = A[k, j]
                A[k, j] = A[p, j]
                A[p, j] = tmp
        inv = 1.0 / A[k, k]
        dinv[k] = inv
        for i in range(k + 1, 6):
            f = A[i, k] * inv
            A[i, k] = f
            if f != 0.0:
                for j in range(k + 1, 6):
                    A[i, j] -= f * A[k, j]
    return True


@njit(**_JIT)
def _lu_solve(LU, piv, dinv, X):
    """Solve in place LU X = rhs for every column of X (6, m) at once.

    The columns are independent, so the innermost loop over them keeps the CPU busy while
    each column's substitution waits on its previous rows.
    """
    m = 9  # compile-time constant: three wrench parts + six identity columns
    for k in range(6):
        p = piv[k]
        if p != k:
            for c in range(m):
                tmp = X[k, c]
                X[k, c] = X[p, c]
                X[p, c] = tmp
    for i in range(1, 6):
        for j in range(i):
            f = LU[i, j]
            for c in range(m):
                X[i, c] -= f * X[j, c]
    for i in range(5, -1, -1):
        for j in range(i + 1, 6):
            f = LU[i, j]
            for c in range(m):
                X[i, c] -= f * X[j, c]
        d = dinv[i]
        for c in range(m):
            X[i, c] *= d


@njit(**_JIT)
def _solve_wrenches(J, n, A, piv, dinv, X, wrench_parts, force_parts):
    """Solve J[n]^T F = wrench for the three wrench parts of sample n.

    Returns the 1-norm condition number of J[n]^T (exact: the inverse comes from the same
    LU factors, solved alongside), or inf (forces NaN) if J[n] is exactly singular.
    """
    norm = 0.0
    for j in range(6):  # 1-norm of J^T = max row sum of |J|
        srow = 0.0
        for i in range(6):
            A[i, j] = J[n, j, i]
            srow += abs(J[n, j, i])
        if srow > norm:
            norm = srow
    if not _lu_factor(A, piv, dinv):
        for k in range(3):
            for i in range(6):
                force_parts[k, n, i] = np.nan
        return np.inf
    # right-hand sides: the three wrench parts, then the identity (for the inverse's norm)
    for i in range(6):
        for k in range(3):
            X[i, k] = wrench_parts[k, n, i]
        for c in range(6):
            X[i, 3 + c] = 1.0 if c == i else 0.0
    _lu_solve(A, piv, dinv, X)
    for k in range(3):
        for i in range(6):
            force_parts[k, n, i] = X[i, k]
    inv_norm = 0.0
    for c in range(6):
        col = 0.0
        for i in range(6):
            col += abs(X[i, 3 + c])
        if col > inv_norm:
            inv_norm = col
    return norm * inv_norm


@njit(**_JIT)
def inverse_dynamics_batch(
    pose, rate, accel, a, b, mass, com, inertia, gravity,
    load_force, load_moment, load_point, load_in_platform,
    lengths, speeds, accels, J, wrench_parts, force_parts, forces, cond1,
):
    """Massless-leg inverse dynamics for N samples (Newton-Euler of the platform).

    Parameters (shapes): pose, rate, accel (N, 6); a, b (6, 3); mass scalar; com (3,) in the
    platform frame; inertia (3, 3) about the COM, platform axes; gravity (3,) base frame;
    load_force, load_moment (K, M, 3) with M = 1 (constant) or N; load_point (K, 3) platform
    frame; load_in_platform (K,) bool, True if the load components turn with the platform.

    Outputs (filled): lengths, speeds, accels (N, 6); J (N, 6, 6); wrench_parts (3, N, 6)
    = the wrench the legs must apply at O' (force; moment about O', base components) split
    into inertial, gravity and external parts; force_parts (3, N, 6) the leg forces of each
    part; forces (N, 6) their sum; cond1 (N,) the 1-norm condition number of J^T.
    """
    R = np.empty((3, 3))
    A = np.empty((6, 6))
    piv = np.empty(6, np.int64)
    dinv = np.empty(6)
    X = np.empty((6, 9))
    cx, cy, cz = com[0], com[1], com[2]
    gx, gy, gz = gravity[0], gravity[1], gravity[2]
    I = inertia
    n_loads = load_force.shape[0]
    per_sample = load_force.shape[1] > 1
    for n in range(pose.shape[0]):
        wx, wy, wz, bx, by, bz, w0, w1, w2, a0, a1, a2 = _frame(pose, rate, accel, n, R)
        _legs(pose, rate, accel, n, a, b, R, wx, wy, wz, bx, by, bz, lengths, speeds, accels, J)
        # rho = R c_b; centre of mass acceleration a_c = a + al x rho + w x (w x rho)
        rx = R[0, 0] * cx + R[0, 1] * cy + R[0, 2] * cz
        ry = R[1, 0] * cx + R[1, 1] * cy + R[1, 2] * cz
        rz = R[2, 0] * cx + R[2, 1] * cy + R[2, 2] * cz
        tx = wy * rz - wz * ry
        ty = wz * rx - wx * rz
        tz = wx * ry - wy * rx
        fx = mass * (accel[n, 0] + (by * rz - bz * ry) + (wy * tz - wz * ty))
        fy = mass * (accel[n, 1] + (bz * rx - bx * rz) + (wz * tx - wx * tz))
        fz = mass * (accel[n, 2] + (bx * ry - by * rx) + (wx * ty - wy * tx))
        # rate of angular momentum about the COM in body axes: I alpha_b + w_b x I w_b
        iw0 = I[0, 0] * w0 + I[0, 1] * w1 + I[0, 2] * w2
        iw1 = I[1, 0] * w0 + I[1, 1] * w1 + I[1, 2] * w2
        iw2 = I[2, 0] * w0 + I[2, 1] * w1 + I[2, 2] * w2
        h0 = I[0, 0] * a0 + I[0, 1] * a1 + I[0, 2] * a2 + (w1 * iw2 - w2 * iw1)
        h1 = I[1, 0] * a0 + I[1, 1] * a1 + I[1, 2] * a2 + (w2 * iw0 - w0 * iw2)
        h2 = I[2, 0] * a0 + I[2, 1] * a1 + I[2, 2] * a2 + (w0 * iw1 - w1 * iw0)
        wp = wrench_parts
        wp[0, n, 0] = fx
        wp[0, n, 1] = fy
        wp[0, n, 2] = fz
        wp[0, n, 3] = R[0, 0] * h0 + R[0, 1] * h1 + R[0, 2] * h2 + (ry * fz - rz * fy)
        wp[0, n, 4] = R[1, 0] * h0 + R[1, 1] * h1 + R[1, 2] * h2 + (rz * fx - rx * fz)
        wp[0, n, 5] = R[2, 0] * h0 + R[2, 1] * h1 + R[2, 2] * h2 + (rx * fy - ry * fx)
        # gravity: the legs must supply -m g at the COM
        fx = -mass * gx
        fy = -mass * gy
        fz = -mass * gz
        wp[1, n, 0] = fx
        wp[1, n, 1] = fy
        wp[1, n, 2] = fz
        wp[1, n, 3] = ry * fz - rz * fy
        wp[1, n, 4] = rz * fx - rx * fz
        wp[1, n, 5] = rx * fy - ry * fx
        # external loads at points fixed on the platform; the legs must cancel them
        ex = ey = ez = 0.0
        mx = my = mz = 0.0
        j = n if per_sample else 0
        for k in range(n_loads):
            f0, f1, f2 = load_force[k, j, 0], load_force[k, j, 1], load_force[k, j, 2]
            m0, m1, m2 = load_moment[k, j, 0], load_moment[k, j, 1], load_moment[k, j, 2]
            if load_in_platform[k]:
                f0, f1, f2 = (
                    R[0, 0] * f0 + R[0, 1] * f1 + R[0, 2] * f2,
                    R[1, 0] * f0 + R[1, 1] * f1 + R[1, 2] * f2,
                    R[2, 0] * f0 + R[2, 1] * f1 + R[2, 2] * f2,
                )
                m0, m1, m2 = (
                    R[0, 0] * m0 + R[0, 1] * m1 + R[0, 2] * m2,
                    R[1, 0] * m0 + R[1, 1] * m1 + R[1, 2] * m2,
                    R[2, 0] * m0 + R[2, 1] * m1 + R[2, 2] * m2,
                )
            p0, p1, p2 = load_point[k, 0], load_point[k, 1], load_point[k, 2]
            qx = R[0, 0] * p0 + R[0, 1] * p1 + R[0, 2] * p2
            qy = R[1, 0] * p0 + R[1, 1] * p1 + R[1, 2] * p2
            qz = R[2, 0] * p0 + R[2, 1] * p1 + R[2, 2] * p2
            ex += f0
            ey += f1
            ez += f2
            mx += qy * f2 - qz * f1 + m0
            my += qz * f0 - qx * f2 + m1
            mz += qx * f1 - qy * f0 + m2
        wp[2, n, 0] = -ex
        wp[2, n, 1] = -ey
        wp[2, n, 2] = -ez
        wp[2, n, 3] = -mx
        wp[2, n, 4] = -my
        wp[2, n, 5] = -mz
        cond1[n] = _solve_wrenches(J, n, A, piv, dinv, X, wrench_parts, force_parts)
        for i in range(6):
            forces[n, i] = force_parts[0, n, i] + force_parts[1, n, i] + force_parts[2, n, i]
