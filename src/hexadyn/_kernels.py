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
def leg_row(p, R, a, b, i, J, n):
    """Leg i of the pose (p, R): writes its twist-Jacobian row [u, r x u] into J[n, i].

    Returns ``(length, ux, uy, uz, rx, ry, rz)`` with ``r = R a_i`` (paper Eq. 1:
    ``l_i = p + R a_i - b_i``).  The one place the leg geometry is computed.
    """
    rx = R[0, 0] * a[i, 0] + R[0, 1] * a[i, 1] + R[0, 2] * a[i, 2]
    ry = R[1, 0] * a[i, 0] + R[1, 1] * a[i, 1] + R[1, 2] * a[i, 2]
    rz = R[2, 0] * a[i, 0] + R[2, 1] * a[i, 1] + R[2, 2] * a[i, 2]
    lx = p[0] + rx - b[i, 0]
    ly = p[1] + ry - b[i, 1]
    lz = p[2] + rz - b[i, 2]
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
    return length, ux, uy, uz, rx, ry, rz


@njit(**_JIT)
def _load_sample(pose, rate, accel, n, euler, p, R, tw, twa):
    """Fill the per-sample scratch p, R, tw, twa from sample n of the inputs.

    ``euler`` True: pose (N, 6) with Euler-angle rate and acceleration rows (N, 6).  False:
    ``pose`` is (N, 12) = position (3) and rotation matrix (9, row-major), ``rate`` and
    ``accel`` the base-frame twist and twist acceleration (N, 6).
    """
    p[0], p[1], p[2] = pose[n, 0], pose[n, 1], pose[n, 2]
    if euler:
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        w0, w1, w2, a0, a1, a2 = body_rates(
            pose[n, 3], pose[n, 4], rate[n, 3], rate[n, 4], rate[n, 5], accel[n, 3], accel[n, 4], accel[n, 5]
        )
        for i in range(3):
            tw[i] = rate[n, i]
            twa[i] = accel[n, i]
            tw[3 + i] = R[i, 0] * w0 + R[i, 1] * w1 + R[i, 2] * w2
            twa[3 + i] = R[i, 0] * a0 + R[i, 1] * a1 + R[i, 2] * a2
    else:
        for i in range(3):
            for j in range(3):
                R[i, j] = pose[n, 3 + 3 * i + j]
        for i in range(6):
            tw[i] = rate[n, i]
            twa[i] = accel[n, i]


@njit(**_JIT)
def _legs(p, R, tw, twa, n, a, b, lengths, speeds, accels, J, vA, aA):
    """Leg lengths, rates, accelerations and Jacobian rows of one sample, written at [n].

    p (3,), R (3, 3), tw, twa (6,): position, rotation, twist and twist acceleration of the
    sample.  Also fills vA, aA (6, 3): velocity and acceleration of each platform joint A_i.
    """
    wx, wy, wz = tw[3], tw[4], tw[5]
    bx, by, bz = twa[3], twa[4], twa[5]
    for i in range(6):
        length, ux, uy, uz, rx, ry, rz = leg_row(p, R, a, b, i, J, n)
        inv = 1.0 / length
        # velocity of joint A_i: v + w x r
        tx = wy * rz - wz * ry
        ty = wz * rx - wx * rz
        tz = wx * ry - wy * rx
        vx = tw[0] + tx
        vy = tw[1] + ty
        vz = tw[2] + tz
        speed = ux * vx + uy * vy + uz * vz
        # acceleration of A_i: a + al x r + w x (w x r)
        ax = twa[0] + (by * rz - bz * ry) + (wy * tz - wz * ty)
        ay = twa[1] + (bz * rx - bx * rz) + (wz * tx - wx * tz)
        az = twa[2] + (bx * ry - by * rx) + (wx * ty - wy * tx)
        lengths[n, i] = length
        speeds[n, i] = speed
        accels[n, i] = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - speed * speed) * inv
        vA[i, 0], vA[i, 1], vA[i, 2] = vx, vy, vz
        aA[i, 0], aA[i, 1], aA[i, 2] = ax, ay, az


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
def kinematics_batch(pose, rate, accel, euler, a, b, lengths, speeds, accels, J):
    """Full leg kinematics for N samples: (N, 6) lengths, speeds, accelerations; J (N, 6, 6).

    Inputs as for :func:`_load_sample` (Euler form or twist form).
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    tw = np.empty(6)
    twa = np.empty(6)
    vA = np.empty((6, 3))
    aA = np.empty((6, 3))
    for n in range(pose.shape[0]):
        _load_sample(pose, rate, accel, n, euler, p, R, tw, twa)
        _legs(p, R, tw, twa, n, a, b, lengths, speeds, accels, J, vA, aA)


@njit(**_JIT)
def _leg_dynamics(n, R, a, lengths, speeds, accels, J, vA, aA, legs, gx, gy, gz, q, leg_inertial, leg_gravity):
    """Inertia of the six legs at sample n (Newton-Euler per leg, axial inertia neglected).

    Each leg is a cylinder turning about its base joint B_i (mass m_c, COM e_c from B_i along
    the axis, transverse inertia I_c about its COM) and a piston sliding in it (m_p, COM e_p
    from the platform joint A_i, I_p).  With u the leg axis, L its length and
    u' = (v_A - L' u) / L, u'' = (a_A - L'' u - 2 L' u') / L:

        a_cyl = e_c u'',  a_pis = L'' u + 2 L' u' + (L - e_p) u''
        S = e_c m_c u x (a_cyl - g) + (L - e_p) m_p u x (a_pis - g) + (I_c + I_p) u x u''

    S is the moment about B_i the platform joint force must supply (apart from the axial part,
    which the universal joint takes), so the joint force on the leg has the perpendicular part
    f_perp = (S / L) x u, and the piston's axial balance adds m_p (a_pis - g).u along u.  The
    platform sees the actuator force F u minus q = f_perp + m_p ((a_pis - g).u) u.

    Fills ``q[0, n]`` (inertial) and ``q[1, n]`` (gravity) parts of q (each (6, 3)), and, for
    the joint forces, ``q[2, n]`` = sum over the leg's bodies of m_k (a_k - g).  Sets
    leg_inertial / leg_gravity (6,) to the sums of each part's wrench ``(q, r_i x q)``.
    """
    for k in range(6):
        leg_inertial[k] = 0.0
        leg_gravity[k] = 0.0
    for i in range(6):
        mc, ec, ic, mp, ep, ip = legs[i, 0], legs[i, 1], legs[i, 2], legs[i, 3], legs[i, 4], legs[i, 5]
        L = lengths[n, i]
        Ld = speeds[n, i]
        Ldd = accels[n, i]
        ux, uy, uz = J[n, i, 0], J[n, i, 1], J[n, i, 2]
        inv = 1.0 / L
        udx = (vA[i, 0] - Ld * ux) * inv
        udy = (vA[i, 1] - Ld * uy) * inv
        udz = (vA[i, 2] - Ld * uz) * inv
        uddx = (aA[i, 0] - Ldd * ux - 2.0 * Ld * udx) * inv
        uddy = (aA[i, 1] - Ldd * uy - 2.0 * Ld * udy) * inv
        uddz = (aA[i, 2] - Ldd * uz - 2.0 * Ld * udz) * inv
        # COM accelerations of cylinder and piston
        acx, acy, acz = ec * uddx, ec * uddy, ec * uddz
        sp = L - ep
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        # inertial part: X = e_c m_c a_cyl + (L - e_p) m_p a_pis + (I_c + I_p) u''; S = u x X
        it = ic + ip
        Xx = ec * mc * acx + sp * mp * apx + it * uddx
        Xy = ec * mc * acy + sp * mp * apy + it * uddy
        Xz = ec * mc * acz + sp * mp * apz + it * uddz
        # gravity part: X_g = -(e_c m_c + (L - e_p) m_p) g
        mg = ec * mc + sp * mp
        # r_i = R a_i, the moment arm of the platform joint about O'
        rx = R[0, 0] * a[i, 0] + R[0, 1] * a[i, 1] + R[0, 2] * a[i, 2]
        ry = R[1, 0] * a[i, 0] + R[1, 1] * a[i, 1] + R[1, 2] * a[i, 2]
        rz = R[2, 0] * a[i, 0] + R[2, 1] * a[i, 1] + R[2, 2] * a[i, 2]
        for part in range(2):
            if part == 0:
                x0, x1, x2 = Xx, Xy, Xz
                axial = mp * (apx * ux + apy * uy + apz * uz)
                out = leg_inertial
            else:
                x0, x1, x2 = -mg * gx, -mg * gy, -mg * gz
                axial = -mp * (gx * ux + gy * uy + gz * uz)
                out = leg_gravity
            # f_perp = ((u x X) / L) x u = (X - (X.u) u) / L
            xu = x0 * ux + x1 * uy + x2 * uz
            qx = (x0 - xu * ux) * inv + axial * ux
            qy = (x1 - xu * uy) * inv + axial * uy
            qz = (x2 - xu * uz) * inv + axial * uz
            q[part, n, i, 0], q[part, n, i, 1], q[part, n, i, 2] = qx, qy, qz
            out[0] += qx
            out[1] += qy
            out[2] += qz
            out[3] += ry * qz - rz * qy
            out[4] += rz * qx - rx * qz
            out[5] += rx * qy - ry * qx
        # sum of m_k (a_k - g) over the leg's two bodies (for the base joint force)
        q[2, n, i, 0] = mc * (acx - gx) + mp * (apx - gx)
        q[2, n, i, 1] = mc * (acy - gy) + mp * (apy - gy)
        q[2, n, i, 2] = mc * (acz - gz) + mp * (apz - gz)


@njit(**_JIT)
def _gauss_jordan(M):
    """Invert the left half of M (6, 12) in place, partial pivoting; the right half must hold
    the identity and ends up holding the inverse.  Returns False if exactly singular.

    Every loop has a fixed trip count, which lets the compiler unroll it; this is faster than
    LU with separate substitutions for several right-hand sides.
    """
    for k in range(6):
        p = k
        big = abs(M[k, k])
        for i in range(k + 1, 6):
            if abs(M[i, k]) > big:
                big = abs(M[i, k])
                p = i
        if big == 0.0 or not math.isfinite(big):
            return False
        if p != k:
            for j in range(12):
                tmp = M[k, j]
                M[k, j] = M[p, j]
                M[p, j] = tmp
        inv = 1.0 / M[k, k]
        for j in range(12):
            M[k, j] *= inv
        for i in range(6):
            if i != k:
                f = M[i, k]
                if f != 0.0:
                    for j in range(12):
                        M[i, j] -= f * M[k, j]
    return True


@njit(**_JIT)
def _inverse_cond1(norm, M):
    """1-norm condition number from a matrix's 1-norm and its inverse in M[:, 6:]."""
    inv_norm = 0.0
    for j in range(6):
        col = 0.0
        for i in range(6):
            col += abs(M[i, 6 + j])
        if col > inv_norm:
            inv_norm = col
    return norm * inv_norm


@njit(**_JIT)
def cond1(J, M):
    """1-norm condition number of a 6 x 6 matrix J (exact, by inversion); M (6, 12) scratch."""
    norm = 0.0
    for j in range(6):
        col = 0.0
        for i in range(6):
            col += abs(J[i, j])
            M[i, j] = J[i, j]
            M[i, 6 + j] = 1.0 if i == j else 0.0
        if col > norm:
            norm = col
    if not _gauss_jordan(M):
        return np.inf
    return _inverse_cond1(norm, M)


@njit(**_JIT)
def _invert_transpose(J, n, M):
    """Invert J[n]^T into M[:, 6:] (M (6, 12) scratch).

    Returns the 1-norm condition number of J[n]^T (exact, from the inverse itself), or inf if
    it is exactly singular.
    """
    norm = 0.0
    for i in range(6):
        srow = 0.0  # 1-norm of J^T = max row sum of |J|
        for j in range(6):
            M[i, j] = J[n, j, i]
            M[i, 6 + j] = 1.0 if i == j else 0.0
            srow += abs(J[n, i, j])
        if srow > norm:
            norm = srow
    if not _gauss_jordan(M):
        return np.inf
    return _inverse_cond1(norm, M)


@njit(**_JIT)
def _solve_wrenches(J, n, M, rhs, force_parts):
    """Solve J[n]^T F = rhs[k] for the three wrench parts k of sample n.

    Returns the 1-norm condition number of J[n]^T, or inf (forces NaN) if J[n] is exactly
    singular.
    """
    cond = _invert_transpose(J, n, M)
    if not math.isfinite(cond):
        for k in range(3):
            for i in range(6):
                force_parts[k, n, i] = np.nan
        return np.inf
    for k in range(3):
        for i in range(6):
            acc = 0.0
            for j in range(6):
                acc += M[i, 6 + j] * rhs[k, j]
            force_parts[k, n, i] = acc
    return cond


@njit(**_JIT)
def inverse_dynamics_batch(
    pose, rate, accel, euler, a, b, mass, com, inertia, gravity,
    load_force, load_moment, load_point, load_in_platform, legs, has_legs,
    lengths, speeds, accels, J, wrench_parts, force_parts, forces, cond1, leg_q,
):
    """Inverse dynamics for N samples: Newton-Euler of the platform, plus the legs' inertia.

    Parameters (shapes): pose, rate, accel, euler: the motion, in Euler form (pose (N, 6),
    Euler-angle rates) or twist form (position and rotation (N, 12), base-frame twist and
    twist acceleration (N, 6)), see :func:`_load_sample`; a, b (6, 3); mass scalar; com (3,) in the platform
    frame; inertia (3, 3) about the COM, platform axes; gravity (3,) base frame; load_force,
    load_moment (K, M, 3) with M = 1 (constant) or N; load_point (K, 3) platform frame;
    load_in_platform (K,) bool, True if the load components turn with the platform; legs
    (6, 6) rows (m_c, e_c, I_c, m_p, e_p, I_p) per leg; has_legs: False skips the legs.

    Outputs (filled): lengths, speeds, accels (N, 6); J (N, 6, 6); wrench_parts (3, N, 6)
    = the wrench the legs must apply to the platform at O' (force; moment about O', base
    components) split into inertial, gravity and external parts; force_parts (3, N, 6) the
    actuator forces of each part (with massive legs: the platform's wrench plus the legs'
    own); forces (N, 6) their sum; cond1 (N,) the 1-norm condition number of J^T; leg_q
    (3, N, 6, 3), only if has_legs: see :func:`_leg_dynamics`.
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    tw = np.empty(6)
    twa = np.empty(6)
    M = np.empty((6, 12))
    vA = np.empty((6, 3))
    aA = np.empty((6, 3))
    rhs = np.empty((3, 6))
    leg_in = np.zeros(6)
    leg_g = np.zeros(6)
    cx, cy, cz = com[0], com[1], com[2]
    gx, gy, gz = gravity[0], gravity[1], gravity[2]
    I = inertia
    n_loads = load_force.shape[0]
    per_sample = load_force.shape[1] > 1
    for n in range(pose.shape[0]):
        _load_sample(pose, rate, accel, n, euler, p, R, tw, twa)
        _legs(p, R, tw, twa, n, a, b, lengths, speeds, accels, J, vA, aA)
        R00, R01, R02 = R[0, 0], R[0, 1], R[0, 2]
        R10, R11, R12 = R[1, 0], R[1, 1], R[1, 2]
        R20, R21, R22 = R[2, 0], R[2, 1], R[2, 2]
        wx, wy, wz = tw[3], tw[4], tw[5]
        bx, by, bz = twa[3], twa[4], twa[5]
        # body-frame angular velocity and acceleration: R^T omega, R^T alpha
        w0 = R00 * wx + R10 * wy + R20 * wz
        w1 = R01 * wx + R11 * wy + R21 * wz
        w2 = R02 * wx + R12 * wy + R22 * wz
        a0 = R00 * bx + R10 * by + R20 * bz
        a1 = R01 * bx + R11 * by + R21 * bz
        a2 = R02 * bx + R12 * by + R22 * bz
        # rho = R c_b; centre of mass acceleration a_c = a + al x rho + w x (w x rho)
        rx = R00 * cx + R01 * cy + R02 * cz
        ry = R10 * cx + R11 * cy + R12 * cz
        rz = R20 * cx + R21 * cy + R22 * cz
        tx = wy * rz - wz * ry
        ty = wz * rx - wx * rz
        tz = wx * ry - wy * rx
        fx = mass * (twa[0] + (by * rz - bz * ry) + (wy * tz - wz * ty))
        fy = mass * (twa[1] + (bz * rx - bx * rz) + (wz * tx - wx * tz))
        fz = mass * (twa[2] + (bx * ry - by * rx) + (wx * ty - wy * tx))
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
        wp[0, n, 3] = R00 * h0 + R01 * h1 + R02 * h2 + (ry * fz - rz * fy)
        wp[0, n, 4] = R10 * h0 + R11 * h1 + R12 * h2 + (rz * fx - rx * fz)
        wp[0, n, 5] = R20 * h0 + R21 * h1 + R22 * h2 + (rx * fy - ry * fx)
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
                    R00 * f0 + R01 * f1 + R02 * f2,
                    R10 * f0 + R11 * f1 + R12 * f2,
                    R20 * f0 + R21 * f1 + R22 * f2,
                )
                m0, m1, m2 = (
                    R00 * m0 + R01 * m1 + R02 * m2,
                    R10 * m0 + R11 * m1 + R12 * m2,
                    R20 * m0 + R21 * m1 + R22 * m2,
                )
            p0, p1, p2 = load_point[k, 0], load_point[k, 1], load_point[k, 2]
            qx = R00 * p0 + R01 * p1 + R02 * p2
            qy = R10 * p0 + R11 * p1 + R12 * p2
            qz = R20 * p0 + R21 * p1 + R22 * p2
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
        for k in range(3):
            for i in range(6):
                rhs[k, i] = wp[k, n, i]
        if has_legs:
            _leg_dynamics(n, R, a, lengths, speeds, accels, J, vA, aA, legs, gx, gy, gz, leg_q, leg_in, leg_g)
            for i in range(6):
                rhs[0, i] += leg_in[i]
                rhs[1, i] += leg_g[i]
        cond1[n] = _solve_wrenches(J, n, M, rhs, force_parts)
        for i in range(6):
            forces[n, i] = force_parts[0, n, i] + force_parts[1, n, i] + force_parts[2, n, i]


@njit(**_JIT)
def _segment_distance(p1x, p1y, p1z, q1x, q1y, q1z, p2x, p2y, p2z, q2x, q2y, q2z):
    """Shortest distance between segments p1-q1 and p2-q2 (clamped closest points)."""
    d1x, d1y, d1z = q1x - p1x, q1y - p1y, q1z - p1z
    d2x, d2y, d2z = q2x - p2x, q2y - p2y, q2z - p2z
    rx, ry, rz = p1x - p2x, p1y - p2y, p1z - p2z
    a = d1x * d1x + d1y * d1y + d1z * d1z
    e = d2x * d2x + d2y * d2y + d2z * d2z
    f = d2x * rx + d2y * ry + d2z * rz
    c = d1x * rx + d1y * ry + d1z * rz
    b = d1x * d2x + d1y * d2y + d1z * d2z
    denom = a * e - b * b
    s = 0.0
    if denom > 1e-300:
        s = min(max((b * f - c * e) / denom, 0.0), 1.0)
    t = (b * s + f) / e
    if t < 0.0:
        t = 0.0
        s = min(max(-c / a, 0.0), 1.0)
    elif t > 1.0:
        t = 1.0
        s = min(max((b - c) / a, 0.0), 1.0)
    dx = rx + d1x * s - d2x * t
    dy = ry + d1y * s - d2y * t
    dz = rz + d1z * s - d2z * t
    return math.sqrt(dx * dx + dy * dy + dz * dz)


@njit(**_JIT)
def feasibility_batch(pose, a, b, lmin, lmax, base_axes, base_cos, plat_axes, plat_cos, diameter, code, leg):
    """Check N poses against the limits; code (N,) int8 and leg (N,) int8 are filled.

    code: 0 feasible, 1 leg too short, 2 leg too long, 3 base joint angle, 4 platform joint
    angle, 5 two legs closer than ``diameter``; ``leg`` is the (0-based) leg, or for code 5
    the first leg of the pair times 8 plus the second.  Checks run in this order and stop at
    the first violation.  A joint check is skipped where its cos limit is <= -1, the clearance
    check where ``diameter`` <= 0.
    """
    R = np.empty((3, 3))
    A = np.empty((6, 3))
    U = np.empty((6, 3))
    check_base = False
    check_plat = False
    for i in range(6):
        if base_cos[i] > -1.0:
            check_base = True
        if plat_cos[i] > -1.0:
            check_plat = True
    for n in range(pose.shape[0]):
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        c = 0
        k = 0
        for i in range(6):
            ax = pose[n, 0] + R[0, 0] * a[i, 0] + R[0, 1] * a[i, 1] + R[0, 2] * a[i, 2]
            ay = pose[n, 1] + R[1, 0] * a[i, 0] + R[1, 1] * a[i, 1] + R[1, 2] * a[i, 2]
            az = pose[n, 2] + R[2, 0] * a[i, 0] + R[2, 1] * a[i, 1] + R[2, 2] * a[i, 2]
            A[i, 0], A[i, 1], A[i, 2] = ax, ay, az
            lx, ly, lz = ax - b[i, 0], ay - b[i, 1], az - b[i, 2]
            length = math.sqrt(lx * lx + ly * ly + lz * lz)
            if length < lmin[i]:
                c, k = 1, i
                break
            if length > lmax[i]:
                c, k = 2, i
                break
            U[i, 0], U[i, 1], U[i, 2] = lx / length, ly / length, lz / length
        if c == 0 and check_base:
            for i in range(6):
                cosang = U[i, 0] * base_axes[i, 0] + U[i, 1] * base_axes[i, 1] + U[i, 2] * base_axes[i, 2]
                if cosang < base_cos[i]:
                    c, k = 3, i
                    break
        if c == 0 and check_plat:
            for i in range(6):
                # the leg leaves the platform joint along -u; the mounting axis turns with the platform
                nx = R[0, 0] * plat_axes[i, 0] + R[0, 1] * plat_axes[i, 1] + R[0, 2] * plat_axes[i, 2]
                ny = R[1, 0] * plat_axes[i, 0] + R[1, 1] * plat_axes[i, 1] + R[1, 2] * plat_axes[i, 2]
                nz = R[2, 0] * plat_axes[i, 0] + R[2, 1] * plat_axes[i, 1] + R[2, 2] * plat_axes[i, 2]
                cosang = -(U[i, 0] * nx + U[i, 1] * ny + U[i, 2] * nz)
                if cosang < plat_cos[i]:
                    c, k = 4, i
                    break
        if c == 0 and diameter > 0.0:
            for i in range(6):
                for j in range(i + 1, 6):
                    d = _segment_distance(b[i, 0], b[i, 1], b[i, 2], A[i, 0], A[i, 1], A[i, 2],
                                          b[j, 0], b[j, 1], b[j, 2], A[j, 0], A[j, 1], A[j, 2])
                    if d < diameter:
                        c, k = 5, i * 8 + j
                        break
                if c:
                    break
        code[n] = c
        leg[n] = k


@njit(**_JIT)
def scaled_cond1_batch(pose, a, b, length_scale, out):
    """1-norm condition number of J^T for N poses, rotation columns of J divided by length_scale.

    Exact (from the Gauss-Jordan inverse); inf where J is singular.  For 6 x 6 matrices
    cond_2 <= 6 cond_1, so this screens the 2-norm condition number cheaply.
    """
    p = np.empty(3)
    R = np.empty((3, 3))
    tw = np.zeros(6)
    twa = np.zeros(6)
    vA = np.empty((6, 3))
    aA = np.empty((6, 3))
    L = np.empty((1, 6))
    Ld = np.empty((1, 6))
    Ldd = np.empty((1, 6))
    J = np.empty((1, 6, 6))
    M = np.empty((6, 12))
    inv = 1.0 / length_scale
    for n in range(pose.shape[0]):
        p[0], p[1], p[2] = pose[n, 0], pose[n, 1], pose[n, 2]
        rotation(pose[n, 3], pose[n, 4], pose[n, 5], R)
        _legs(p, R, tw, twa, 0, a, b, L, Ld, Ldd, J, vA, aA)
        for i in range(6):
            for k in range(3, 6):
                J[0, i, k] *= inv
        out[n] = _invert_transpose(J, 0, M)
