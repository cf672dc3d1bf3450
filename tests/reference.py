"""A deliberately plain, per-pose reference implementation, written from the textbook.

It shares no code with hexadyn's kernels: rotations come from scipy, the Euler-rate map is
written out again from the paper's Eq. 10, and the leg forces come from numpy's dense
solver.  The tests compare the compiled batch kernels against it.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation


def rot(angles):
    # extrinsic x, then y, then z == Rz @ Ry @ Rx
    return Rotation.from_euler("xyz", angles).as_matrix()


def omega_body(angles, rates):
    phi, theta, _ = angles
    dphi, dtheta, dpsi = rates
    return np.array(
        [
            dphi - dpsi * np.sin(theta),
            dtheta * np.cos(phi) + dpsi * np.cos(theta) * np.sin(phi),
            -dtheta * np.sin(phi) + dpsi * np.cos(theta) * np.cos(phi),
        ]
    )


def alpha_body(angles, rates, accels, h=1e-6):
    """d(omega_b)/dt by the chain rule, with the partial derivatives taken numerically-free.

    omega_b is linear in the rates: omega_b = E(angles) rates, so
    alpha_b = E accels + (dE/dangles . rates) rates; dE/dangles by complex-step.
    """
    angles = np.asarray(angles, float)
    rates = np.asarray(rates, float)
    E = np.column_stack([omega_body(angles, e) for e in np.eye(3)])
    dE = np.zeros((3, 3))
    for k in range(3):
        step = np.zeros(3, complex)
        step[k] = 1j * 1e-30
        Ek = np.column_stack([omega_body(angles + step, e) for e in np.eye(3)])
        dE += Ek.imag / 1e-30 * rates[k]
    return E @ accels + dE @ rates


def leg_forces(hexapod, pose, rate, accel, gravity=9.80665, loads=()):
    """Per-pose Newton-Euler about the centre of mass; returns (forces (6,), wrench (6,))."""
    body = hexapod.moving_body
    p, ang = pose[:3], pose[3:]
    R = rot(ang)
    wb = omega_body(ang, rate[3:])
    ab = alpha_body(ang, rate[3:], accel[3:])
    w, al = R @ wb, R @ ab
    g = np.array([0, 0, -gravity]) if np.ndim(gravity) == 0 else np.asarray(gravity)
    rho = R @ body.com
    a_c = accel[:3] + np.cross(al, rho) + np.cross(w, np.cross(w, rho))
    # sum of external forces and moments about the COM
    f_ext = np.zeros(3)
    n_ext_c = np.zeros(3)
    for load in loads:
        f = load.force[0]
        m = load.moment[0]
        if load.frame == "platform":
            f, m = R @ f, R @ m
        f_ext += f
        n_ext_c += np.cross(R @ load.point - rho, f) + m
    I_w = R @ body.inertia @ R.T
    # legs: sum f_i = m a_c - m g - f_ext ; sum (r_i - rho) x f_i = I a + w x I w - n_ext_c
    f_legs = body.mass * a_c - body.mass * g - f_ext
    n_legs_c = I_w @ al + np.cross(w, I_w @ w) - n_ext_c
    r = (R @ hexapod.platform_joints.T).T
    l = p + r - hexapod.base_joints
    u = l / np.linalg.norm(l, axis=1)[:, None]
    A = np.vstack([u.T, np.cross(r - rho, u).T])  # 6 x 6, columns = legs
    F = np.linalg.solve(A, np.concatenate([f_legs, n_legs_c]))
    wrench_O = np.concatenate([f_legs, n_legs_c + np.cross(rho, f_legs)])
    return F, wrench_O


def platform_energy(hexapod, motion, g):
    """Kinetic plus potential energy of the moving body per sample, from exact rates (Eq. 10)."""
    body = hexapod.moving_body
    E = np.empty(len(motion))
    for n in range(len(motion)):
        q, qd = motion.pose[n], motion.pose_rate[n]
        R = rot(q[3:])
        wb = omega_body(q[3:], qd[3:])
        rho = R @ body.com
        v_c = qd[:3] + np.cross(R @ wb, rho)
        E[n] = 0.5 * body.mass * v_c @ v_c + 0.5 * wb @ body.inertia @ wb - body.mass * g @ (q[:3] + rho)
    return E
