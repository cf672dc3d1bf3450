"""The per-sample formulas of the kernels, written once for numbers and for arrays.

Each function here is arithmetic only (numpy's ``np.sin``, ``np.cos``, ``np.sqrt`` and the
operators), with its vector and matrix arguments indexed component first (``R[i, j]``,
``tw[k]``).  Two things evaluate them:

* the numba kernels (:mod:`.geometry`, :mod:`.dynamics`, :mod:`.plausibility`) compile them
  with ``njit`` and call them on the numbers of one sample: ``R`` a (3, 3) array, ``tw`` a
  (6,) array;
* the numpy twins (:mod:`.vectorised`) call them on whole batches: ``R`` a (3, 3, N, ...)
  array, ``tw`` a (6, N, ...) array, so that every operation is one numpy operation over
  the batch, in the same order as the compiled code (hence the same results, bit for bit).

May import numpy only (no numba: :mod:`.vectorised` must not load it).
"""

from __future__ import annotations

import numpy as np


def rotation_entries(phi, theta, psi):
    """The nine entries (row-major) of ``R = Rz(psi) Ry(theta) Rx(phi)`` (paper Eq. 2 transposed)."""
    cf = np.cos(phi)
    sf = np.sin(phi)
    ct = np.cos(theta)
    st = np.sin(theta)
    cp = np.cos(psi)
    sp = np.sin(psi)
    return (cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf,
            sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf,
            -st, ct * sf, ct * cf)


def body_rates(phi, theta, dphi, dtheta, dpsi, ddphi, ddtheta, ddpsi):
    """Body angular velocity (paper Eq. 10) and its time derivative, platform frame.

    Returns ``(w0, w1, w2, a0, a1, a2)``: omega_b and alpha_b = E ddq + dE/dt dq.
    """
    cf = np.cos(phi)
    sf = np.sin(phi)
    ct = np.cos(theta)
    st = np.sin(theta)
    w0 = dphi - dpsi * st
    w1 = dtheta * cf + dpsi * ct * sf
    w2 = -dtheta * sf + dpsi * ct * cf
    a0 = ddphi - ddpsi * st - dpsi * ct * dtheta
    a1 = ddtheta * cf + ddpsi * ct * sf - dtheta * sf * dphi + dpsi * (cf * ct * dphi - sf * st * dtheta)
    a2 = -ddtheta * sf + ddpsi * ct * cf - dtheta * cf * dphi - dpsi * (sf * ct * dphi + cf * st * dtheta)
    return w0, w1, w2, a0, a1, a2


def leg_geometry(p0, p1, p2, R, ax, ay, az, bx, by, bz):
    """One leg of the pose (p, R) with joints a (platform frame) and b (base frame).

    Returns ``(length, ux, uy, uz, rx, ry, rz, j3, j4, j5)``: ``r = R a``, ``l = p + r - b``
    (paper Eq. 1), its length and unit vector u, and the moment part ``r x u`` of the
    twist-Jacobian row ``[u, r x u]``.
    """
    rx = R[0, 0] * ax + R[0, 1] * ay + R[0, 2] * az
    ry = R[1, 0] * ax + R[1, 1] * ay + R[1, 2] * az
    rz = R[2, 0] * ax + R[2, 1] * ay + R[2, 2] * az
    lx = p0 + rx - bx
    ly = p1 + ry - by
    lz = p2 + rz - bz
    length = np.sqrt(lx * lx + ly * ly + lz * lz)
    inv = 1.0 / length
    ux = lx * inv
    uy = ly * inv
    uz = lz * inv
    return length, ux, uy, uz, rx, ry, rz, ry * uz - rz * uy, rz * ux - rx * uz, rx * uy - ry * ux


def joint_motion(tw, twa, length, ux, uy, uz, rx, ry, rz):
    """Velocity and acceleration of a platform joint A (at r = R a from O') and the leg's rates.

    tw, twa: twist and twist acceleration of O' (base frame).  Returns
    ``(vx, vy, vz, speed, ax, ay, az, accel)``: ``v_A = v + w x r``, ``L' = u . v_A``,
    ``a_A = a + alpha x r + w x (w x r)``, ``L'' = u . a_A + (|v_A|^2 - L'^2) / L``.
    """
    wx, wy, wz = tw[3], tw[4], tw[5]
    bx, by, bz = twa[3], twa[4], twa[5]
    inv = 1.0 / length
    tx = wy * rz - wz * ry
    ty = wz * rx - wx * rz
    tz = wx * ry - wy * rx
    vx = tw[0] + tx
    vy = tw[1] + ty
    vz = tw[2] + tz
    speed = ux * vx + uy * vy + uz * vz
    ax = twa[0] + (by * rz - bz * ry) + (wy * tz - wz * ty)
    ay = twa[1] + (bz * rx - bx * rz) + (wz * tx - wx * tz)
    az = twa[2] + (bx * ry - by * rx) + (wx * ty - wy * tx)
    accel = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - speed * speed) * inv
    return vx, vy, vz, speed, ax, ay, az, accel


def platform_wrenches(R, tw, twa, mass, com, inertia, gx, gy, gz):
    """Newton-Euler of the rigid platform: the wrenches the legs must apply at O' (force;
    moment about O', base components), inertial and gravity parts.

    R (3, 3); tw, twa (6,) base-frame twist and twist acceleration of O'; mass; com (3,)
    platform frame; inertia (3, 3) about the COM in platform axes; g = (gx, gy, gz).
    Returns 12 numbers: the inertial wrench, then the gravity wrench.
    """
    cx, cy, cz = com[0], com[1], com[2]
    I = inertia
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
    # gravity: the legs must supply -m g at the COM
    gfx = -mass * gx
    gfy = -mass * gy
    gfz = -mass * gz
    return (fx, fy, fz,
            R00 * h0 + R01 * h1 + R02 * h2 + (ry * fz - rz * fy),
            R10 * h0 + R11 * h1 + R12 * h2 + (rz * fx - rx * fz),
            R20 * h0 + R21 * h1 + R22 * h2 + (rx * fy - ry * fx),
            gfx, gfy, gfz, ry * gfz - rz * gfy, rz * gfx - rx * gfz, rx * gfy - ry * gfx)


def load_resultant(R, f0, f1, f2, m0, m1, m2, p0, p1, p2, in_platform):
    """One external load at the point p fixed on the platform (platform frame): its force and
    its moment about O', base components.  ``in_platform``: the components f, m turn with
    the platform (else they are base-frame components)."""
    if in_platform:
        f0, f1, f2 = (R[0, 0] * f0 + R[0, 1] * f1 + R[0, 2] * f2,
                      R[1, 0] * f0 + R[1, 1] * f1 + R[1, 2] * f2,
                      R[2, 0] * f0 + R[2, 1] * f1 + R[2, 2] * f2)
        m0, m1, m2 = (R[0, 0] * m0 + R[0, 1] * m1 + R[0, 2] * m2,
                      R[1, 0] * m0 + R[1, 1] * m1 + R[1, 2] * m2,
                      R[2, 0] * m0 + R[2, 1] * m1 + R[2, 2] * m2)
    qx = R[0, 0] * p0 + R[0, 1] * p1 + R[0, 2] * p2
    qy = R[1, 0] * p0 + R[1, 1] * p1 + R[1, 2] * p2
    qz = R[2, 0] * p0 + R[2, 1] * p1 + R[2, 2] * p2
    return f0, f1, f2, qy * f2 - qz * f1 + m0, qz * f0 - qx * f2 + m1, qx * f1 - qy * f0 + m2


def leg_pair(lix, liy, liz, ljx, ljy, ljz, dx, dy, dz, margin):
    """Two legs' lines (leg vectors l_i, l_j from their base joints, d = B_j - B_i).

    Returns ``(cx, cy, cz, side, inside, size)``: the common normal ``c = l_i x l_j``, the
    signed volume ``side = d . c``, whether the lines' closest points lie on both legs at
    least ``margin`` (a fraction of the leg) from either end, and the scale
    ``|l_i| |l_j| |d|`` of ``side``.  Parallel lines are not inside.
    """
    cx, cy, cz = liy * ljz - liz * ljy, liz * ljx - lix * ljz, lix * ljy - liy * ljx
    side = dx * cx + dy * cy + dz * cz
    aa = lix * lix + liy * liy + liz * liz
    bb = lix * ljx + liy * ljy + liz * ljz
    cc = ljx * ljx + ljy * ljy + ljz * ljz
    dd = lix * dx + liy * dy + liz * dz
    ee = ljx * dx + ljy * dy + ljz * dz
    den = aa * cc - bb * bb
    s = (dd * cc - bb * ee) / den
    t = (bb * dd - aa * ee) / den
    inside = (den > 0.0) & (margin <= s) & (s <= 1.0 - margin) & (margin <= t) & (t <= 1.0 - margin)
    size = np.sqrt(aa * cc * (dx * dx + dy * dy + dz * dz))
    return cx, cy, cz, side, inside, size
