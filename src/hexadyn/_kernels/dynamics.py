"""Dynamics kernels: the inverse dynamics of a batch (Newton-Euler of the platform, the
legs' inertia, the actuator forces from ``J^T F = w``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from . import formulas, lean
from ._jit import JIT
from .geometry import _legs, _load_sample
from .linalg import _solve_wrenches

#: The per-sample pieces of :func:`inverse_dynamics_batch` are inlined by numba (as calls they
#: cost ~10 % of the batch: the compiler loses sight of the caller's local scratch arrays).
_INLINE = dict(inline="always", **JIT)


@njit(**JIT)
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


_platform = njit(**_INLINE)(formulas.platform_wrenches)
_load_resultant = njit(**_INLINE)(formulas.load_resultant)


@njit(**_INLINE)
def _platform_wrenches(R, tw, twa, mass, com, inertia, gx, gy, gz, wp, n):
    """Newton-Euler of the rigid platform at sample n (:func:`.formulas.platform_wrenches`):
    fills wp[0, n] (inertial) and wp[1, n] (gravity), the wrenches (force; moment about O',
    base components) the legs must apply."""
    (wp[0, n, 0], wp[0, n, 1], wp[0, n, 2], wp[0, n, 3], wp[0, n, 4], wp[0, n, 5],
     wp[1, n, 0], wp[1, n, 1], wp[1, n, 2], wp[1, n, 3], wp[1, n, 4], wp[1, n, 5]) = _platform(
        R, tw, twa, mass, com, inertia, gx, gy, gz)


@njit(**_INLINE)
def _load_wrench(R, load_force, load_moment, load_point, load_in_platform, j, wp, n):
    """External loads at points fixed on the platform, row j of the load arrays: fills
    wp[2, n] with the wrench the legs must apply to cancel them (minus their resultant about
    O', base components; :func:`.formulas.load_resultant`).  Shapes as in
    :func:`inverse_dynamics_batch`."""
    ex = ey = ez = 0.0
    mx = my = mz = 0.0
    for k in range(load_force.shape[0]):
        f0, f1, f2, t0, t1, t2 = _load_resultant(
            R, load_force[k, j, 0], load_force[k, j, 1], load_force[k, j, 2], load_moment[k, j, 0],
            load_moment[k, j, 1], load_moment[k, j, 2], load_point[k, 0], load_point[k, 1], load_point[k, 2],
            load_in_platform[k])
        ex += f0
        ey += f1
        ez += f2
        mx += t0
        my += t1
        mz += t2
    wp[2, n, 0] = -ex
    wp[2, n, 1] = -ey
    wp[2, n, 2] = -ez
    wp[2, n, 3] = -mx
    wp[2, n, 4] = -my
    wp[2, n, 5] = -mz


@njit(**JIT)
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
    gx, gy, gz = gravity[0], gravity[1], gravity[2]
    per_sample = load_force.shape[1] > 1
    for n in range(pose.shape[0]):
        _load_sample(pose, rate, accel, n, euler, p, R, tw, twa)
        _legs(p, R, tw, twa, n, a, b, lengths, speeds, accels, J, vA, aA)
        _platform_wrenches(R, tw, twa, mass, com, inertia, gx, gy, gz, wrench_parts, n)
        _load_wrench(R, load_force, load_moment, load_point, load_in_platform, n if per_sample else 0,
                     wrench_parts, n)
        for k in range(3):
            for i in range(6):
                rhs[k, i] = wrench_parts[k, n, i]
        if has_legs:
            _leg_dynamics(n, R, a, lengths, speeds, accels, J, vA, aA, legs, gx, gy, gz, leg_q, leg_in, leg_g)
            for i in range(6):
                rhs[0, i] += leg_in[i]
                rhs[1, i] += leg_g[i]
        cond1[n] = _solve_wrenches(J, n, M, rhs, force_parts)
        for i in range(6):
            forces[n, i] = force_parts[0, n, i] + force_parts[1, n, i] + force_parts[2, n, i]


# -- one pose, pre-bound (leg_forces) ---------------------------------------------------------
#: Layout of a one-pose state (see ``dynamics.inverse._one_pose_state``): joints a, b (6, 3);
#: mass, COM (3,), inertia (3, 3), gravity (3,); legs (6, 6) and has_legs; leg limits (flag,
#: lo, hi); the condition screen max_condition / 6; the plausibility flag and the lean
#: kernel's plausibility table P (lean.PLAUS_SIZE,).
OP_A, OP_B, OP_MASS, OP_COM, OP_I, OP_G = 0, 18, 36, 37, 40, 49
OP_LEGS, OP_HAS_LEGS, OP_LIMITS, OP_LO, OP_HI, OP_SCREEN, OP_PLAUS, OP_P = 52, 88, 89, 90, 96, 102, 103, 104
OP_SIZE = OP_P + lean.PLAUS_SIZE
#: Scratch floats of :func:`one_pose_forces`, before the lean block buffer.
_OP_SCRATCH = 6 * 3 + 36 + 2 * 18 + 6 + 54 + 3 + 9 + 12 + 72 + 36 + 18 + 12 + 24


@njit(**JIT)
def one_pose_forces(state, pose, rate, accel, out):
    """Leg forces of one pose (6,) into out (6,), exactly as :func:`inverse_dynamics_batch`.

    The same per-sample steps on views of one scratch allocation (so the forces are the
    batch kernel's, bit for bit).  Returns 0 if the pose is finite, within the leg limits (or
    passes the lean plausibility screen, hexapods without limits) and clearly non-singular
    (1-norm condition number of J^T below ``max_condition / 6``); else 1 and the caller takes
    the full path, which raises or flags exactly as before.
    """
    for j in range(6):
        if not (math.isfinite(pose[j]) and math.isfinite(rate[j]) and math.isfinite(accel[j])):
            return 1
    has_legs = state[OP_HAS_LEGS] != 0.0
    s = np.empty(_OP_SCRATCH + (lean.N_IN + lean.N_OUT) * lean.W)
    o = 0
    lengths = s[o:o + 6].reshape((1, 6))
    speeds = s[o + 6:o + 12].reshape((1, 6))
    accels = s[o + 12:o + 18].reshape((1, 6))
    o += 18
    J = s[o:o + 36].reshape((1, 6, 6))
    o += 36
    wrench = s[o:o + 18].reshape((3, 1, 6))
    parts = s[o + 18:o + 36].reshape((3, 1, 6))
    o += 36
    cond1 = s[o:o + 1]
    o += 6
    leg_q = s[o:o + 54].reshape((3, 1, 6, 3))
    o += 54
    p = s[o:o + 3]
    R = s[o + 3:o + 12].reshape((3, 3))
    tw = s[o + 12:o + 18]
    twa = s[o + 18:o + 24]
    o += 24
    M = s[o:o + 72].reshape((6, 12))
    o += 72
    vA = s[o:o + 18].reshape((6, 3))
    aA = s[o + 18:o + 36].reshape((6, 3))
    o += 36
    rhs = s[o:o + 18].reshape((3, 6))
    o += 18
    leg_in = s[o:o + 6]
    leg_g = s[o + 6:o + 12]
    o += 12
    legs_l = s[o:o + 24]  # the plausibility screen's leg vectors
    o += 24
    a = state[OP_A:OP_A + 18].reshape((6, 3))
    b = state[OP_B:OP_B + 18].reshape((6, 3))
    com = state[OP_COM:OP_COM + 3]
    inertia = state[OP_I:OP_I + 9].reshape((3, 3))
    legs = state[OP_LEGS:OP_LEGS + 36].reshape((6, 6))
    gx, gy, gz = state[OP_G], state[OP_G + 1], state[OP_G + 2]
    q2, qd2, qdd2 = pose.reshape((1, 6)), rate.reshape((1, 6)), accel.reshape((1, 6))
    no_force = state[0:0].reshape((0, 1, 3))
    _load_sample(q2, qd2, qdd2, 0, True, p, R, tw, twa)
    _legs(p, R, tw, twa, 0, a, b, lengths, speeds, accels, J, vA, aA)
    _platform_wrenches(R, tw, twa, state[OP_MASS], com, inertia, gx, gy, gz, wrench, 0)
    _load_wrench(R, no_force, no_force, state[0:0].reshape((0, 3)), np.zeros(0, dtype=np.bool_), 0, wrench, 0)
    for k in range(3):
        for i in range(6):
            rhs[k, i] = wrench[k, 0, i]
    if has_legs:
        for k in range(6):
            leg_in[k] = 0.0
            leg_g[k] = 0.0
        _leg_dynamics(0, R, a, lengths, speeds, accels, J, vA, aA, legs, gx, gy, gz, leg_q, leg_in, leg_g)
        for i in range(6):
            rhs[0, i] += leg_in[i]
            rhs[1, i] += leg_g[i]
    cond1[0] = _solve_wrenches(J, 0, M, rhs, parts)
    for i in range(6):
        out[i] = parts[0, 0, i] + parts[1, 0, i] + parts[2, 0, i]
    if state[OP_LIMITS] != 0.0:
        for i in range(6):
            if lengths[0, i] < state[OP_LO + i] or lengths[0, i] > state[OP_HI + i]:
                return 1
    if state[OP_PLAUS] != 0.0:
        B = s[_OP_SCRATCH:]
        for r in range(3):
            B[r * lean.W] = pose[r]
        for j in range(3):
            sn, cs = lean.sincos(pose[3 + j]) if abs(pose[3 + j]) <= lean.TRIG_LIMIT else (
                math.sin(pose[3 + j]), math.cos(pose[3 + j]))
            B[(3 + 2 * j) * lean.W] = cs
            B[(4 + 2 * j) * lean.W] = sn
        if not lean._plausible_one(pose, state[OP_A:OP_A + 36], state[OP_P:OP_P + lean.PLAUS_SIZE], B, legs_l):
            return 1
    if not cond1[0] < state[OP_SCREEN]:
        return 1
    return 0
