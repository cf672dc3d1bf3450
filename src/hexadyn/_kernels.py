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
def body_rates(phi, theta, dphi, dtheta, dpsi, ddphi, ddtheta, ddpsi, wb, ab):
    """Body angular velocity (paper Eq. 10) and its time derivative, platform frame."""
    cf = math.cos(phi)
    sf = math.sin(phi)
    ct = math.cos(theta)
    st = math.sin(theta)
    wb[0] = dphi - dpsi * st
    wb[1] = dtheta * cf + dpsi * ct * sf
    wb[2] = -dtheta * sf + dpsi * ct * cf
    ab[0] = ddphi - ddpsi * st - dpsi * ct * dtheta
    ab[1] = ddtheta * cf + ddpsi * ct * sf - dtheta * sf * dphi + dpsi * (cf * ct * dphi - sf * st * dtheta)
    ab[2] = -ddtheta * sf + ddpsi * ct * cf - dtheta * cf * dphi - dpsi * (sf * ct * dphi + cf * st * dtheta)


@njit(**_JIT)
def _matvec(R, x, out):
    for i in range(3):
        out[i] = R[i, 0] * x[0] + R[i, 1] * x[1] + R[i, 2] * x[2]


@njit(**_JIT)
def _cross(x, y, out):
    out[0] = x[1] * y[2] - x[2] * y[1]
    out[1] = x[2] * y[0] - x[0] * y[2]
    out[2] = x[0] * y[1] - x[1] * y[0]


@njit(**_JIT)
def _sample_kinematics(q, qd, qdd, a, b, R, wb, ab, w, al, lengths, speeds, accels, J):
    """Leg lengths, rates, accelerations and Jacobian rows of one pose; fills R, w, al too."""
    rotation(q[3], q[4], q[5], R)
    body_rates(q[3], q[4], qd[3], qd[4], qd[5], qdd[3], qdd[4], qdd[5], wb, ab)
    _matvec(R, wb, w)
    _matvec(R, ab, al)
    r = np.empty(3)
    t = np.empty(3)
    s = np.empty(3)
    for i in range(6):
        _matvec(R, a[i], r)
        lx = q[0] + r[0] - b[i, 0]
        ly = q[1] + r[1] - b[i, 1]
        lz = q[2] + r[2] - b[i, 2]
        length = math.sqrt(lx * lx + ly * ly + lz * lz)
        ux = lx / length
        uy = ly / length
        uz = lz / length
        J[i, 0] = ux
        J[i, 1] = uy
        J[i, 2] = uz
        J[i, 3] = r[1] * uz - r[2] * uy
        J[i, 4] = r[2] * ux - r[0] * uz
        J[i, 5] = r[0] * uy - r[1] * ux
        # velocity of joint A_i: v + w x r
        _cross(w, r, t)
        vx = qd[0] + t[0]
        vy = qd[1] + t[1]
        vz = qd[2] + t[2]
        speed = ux * vx + uy * vy + uz * vz
        # acceleration of A_i: a + al x r + w x (w x r)
        _cross(w, t, s)
        _cross(al, r, t)
        ax = qdd[0] + t[0] + s[0]
        ay = qdd[1] + t[1] + s[1]
        az = qdd[2] + t[2] + s[2]
        lengths[i] = length
        speeds[i] = speed
        accels[i] = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - speed * speed) / length


@njit(**_JIT)
def rotation_batch(angles, out):
    """angles (N, 3) roll, pitch, yaw -> out (N, 3, 3)."""
    for n in range(angles.shape[0]):
        rotation(angles[n, 0], angles[n, 1], angles[n, 2], out[n])


@njit(**_JIT)
def body_rates_batch(angles, rates, accels, wb, ab):
    """Euler angles, rates, accelerations (N, 3) -> body omega, alpha (N, 3)."""
    for n in range(angles.shape[0]):
        body_rates(
            angles[n, 0], angles[n, 1], rates[n, 0], rates[n, 1], rates[n, 2],
            accels[n, 0], accels[n, 1], accels[n, 2], wb[n], ab[n],
        )


@njit(**_JIT)
def lengths_batch(pose, a, b, lengths):
    """Leg lengths only (N, 6): the cheap path for feasibility checks and sweeps."""
    R = np.empty((3, 3))
    r = np.empty(3)
    for n in range(pose.shape[0]):
        q = pose[n]
        rotation(q[3], q[4], q[5], R)
        for i in range(6):
            _matvec(R, a[i], r)
            lx = q[0] + r[0] - b[i, 0]
            ly = q[1] + r[1] - b[i, 1]
            lz = q[2] + r[2] - b[i, 2]
            lengths[n, i] = math.sqrt(lx * lx + ly * ly + lz * lz)


@njit(**_JIT)
def kinematics_batch(pose, rate, accel, a, b, lengths, speeds, accels, J):
    """Full leg kinematics for N poses: (N, 6) lengths, speeds, accelerations; J (N, 6, 6)."""
    R = np.empty((3, 3))
    wb = np.empty(3)
    ab = np.empty(3)
    w = np.empty(3)
    al = np.empty(3)
    for n in range(pose.shape[0]):
        _sample_kinematics(
            pose[n], rate[n], accel[n], a, b, R, wb, ab, w, al, lengths[n], speeds[n], accels[n], J[n]
        )


@njit(**_JIT)
def _lu_factor(A, piv):
    """In-place LU with partial pivoting of a 6x6 matrix; returns False if exactly singular."""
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
        for i in range(k + 1, 6):
            f = A[i, k] * inv
            A[i, k] = f
            if f != 0.0:
                for j in range(k + 1, 6):
                    A[i, j] -= f * A[k, j]
    return True


@njit(**_JIT)
def _lu_solve(LU, piv, x):
    """Solve in place LU x = rhs (x holds rhs on entry)."""
    for k in range(6):
        p = piv[k]
        if p != k:
            tmp = x[k]
            x[k] = x[p]
            x[p] = tmp
    for i in range(1, 6):
        acc = x[i]
        for j in range(i):
            acc -= LU[i, j] * x[j]
        x[i] = acc
    for i in range(5, -1, -1):
        acc = x[i]
        for j in range(i + 1, 6):
            acc -= LU[i, j] * x[j]
        x[i] = acc / LU[i, i]


@njit(**_JIT)
def _transpose_solve_cond(J, A, piv, rhs, out, e):
    """Solve J^T out[k] = rhs[k] for the rows of rhs; return the 1-norm condition of J^T.

    Returns inf (and leaves ``out`` as NaN) if J is exactly singular.
    """
    norm = 0.0
    for j in range(6):  # 1-norm of J^T = max row sum of |J|
        srow = 0.0
        for i in range(6):
            A[i, j] = J[j, i]
            srow += abs(J[j, i])
        if srow > norm:
            norm = srow
    if not _lu_factor(A, piv):
        for k in range(rhs.shape[0]):
            for i in range(6):
                out[k, i] = np.nan
        return np.inf
    for k in range(rhs.shape[0]):
        for i in range(6):
            out[k, i] = rhs[k, i]
        _lu_solve(A, piv, out[k])
    inv_norm = 0.0
    for j in range(6):
        for i in range(6):
            e[i] = 0.0
        e[j] = 1.0
        _lu_solve(A, piv, e)
        col = 0.0
        for i in range(6):
            col += abs(e[i])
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
    wb = np.empty(3)
    ab = np.empty(3)
    w = np.empty(3)
    al = np.empty(3)
    rho = np.empty(3)
    t1 = np.empty(3)
    t2 = np.empty(3)
    ac = np.empty(3)
    hb = np.empty(3)
    h = np.empty(3)
    fe = np.empty(3)
    ne = np.empty(3)
    f = np.empty(3)
    m = np.empty(3)
    r = np.empty(3)
    A = np.empty((6, 6))
    piv = np.empty(6, np.int64)
    rhs = np.empty((3, 6))
    sol = np.empty((3, 6))
    e = np.empty(6)
    n_loads = load_force.shape[0]
    for n in range(pose.shape[0]):
        _sample_kinematics(
            pose[n], rate[n], accel[n], a, b, R, wb, ab, w, al, lengths[n], speeds[n], accels[n], J[n]
        )
        # centre of mass acceleration: a_c = a_O' + al x rho + w x (w x rho)
        _matvec(R, com, rho)
        _cross(w, rho, t1)
        _cross(w, t1, t2)
        _cross(al, rho, t1)
        for i in range(3):
            ac[i] = mass * (accel[n, i] + t1[i] + t2[i])  # m a_c
        # rate of angular momentum about the COM, in body axes, then in base axes
        _matvec(inertia, wb, t1)
        _cross(wb, t1, t2)
        _matvec(inertia, ab, t1)
        for i in range(3):
            hb[i] = t1[i] + t2[i]
        _matvec(R, hb, h)
        _cross(rho, ac, t1)
        for i in range(3):
            rhs[0, i] = ac[i]
            rhs[0, 3 + i] = h[i] + t1[i]
        # gravity: the legs must supply -m g at the COM
        for i in range(3):
            t2[i] = -mass * gravity[i]
        _cross(rho, t2, t1)
        for i in range(3):
            rhs[1, i] = t2[i]
            rhs[1, 3 + i] = t1[i]
        # external loads, applied at points fixed on the platform
        for i in range(3):
            fe[i] = 0.0
            ne[i] = 0.0
        for k in range(n_loads):
            j = n if load_force.shape[1] > 1 else 0
            if load_in_platform[k]:
                _matvec(R, load_force[k, j], f)
                _matvec(R, load_moment[k, j], m)
            else:
                for i in range(3):
                    f[i] = load_force[k, j, i]
                    m[i] = load_moment[k, j, i]
            _matvec(R, load_point[k], r)
            _cross(r, f, t1)
            for i in range(3):
                fe[i] += f[i]
                ne[i] += t1[i] + m[i]
        for i in range(3):
            rhs[2, i] = -fe[i]
            rhs[2, 3 + i] = -ne[i]
        cond1[n] = _transpose_solve_cond(J[n], A, piv, rhs, sol, e)
        for i in range(6):
            total = 0.0
            for k in range(3):
                wrench_parts[k, n, i] = rhs[k, i]
                force_parts[k, n, i] = sol[k, i]
                total += sol[k, i]
            forces[n, i] = total
