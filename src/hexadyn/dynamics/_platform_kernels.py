"""Compiled kernels of the platform's forward dynamics (numba; no validation here).

The state is ``y = (p, q, v, omega)`` (13,), as in :mod:`hexadyn.dynamics.forward`: the
position of O' [m], the unit quaternion ``(w, x, y, z)`` of the platform-to-base rotation, the
velocity of O' [m/s] and the angular velocity [rad/s], base components.  Here live the
quaternion-to-matrix conversion, the leg lengths, rates and twist Jacobian of a state, the
Newton-Euler right-hand side for massless legs, the interpolation of sampled leg forces, the
event margins (leg limits, singular pose), the output evaluation, and the fixed-step RK4 of one
control period (:mod:`hexadyn.dynamics.control`).  Callers check shapes and units.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .._kernels import cond1 as _cond1
from .._kernels import determinant as _determinant
from .._kernels import leg_row
from .._kernels.dynamics import _load_resultant


_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(**_JIT)
def _quat_matrix(q, R):
    """R (3, 3) of the quaternion q (4,) = (w, x, y, z), normalised here; returns |q|."""
    nq = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    w, x, y, z = q[0] / nq, q[1] / nq, q[2] / nq, q[3] / nq
    R[0, 0] = 1.0 - 2.0 * (y * y + z * z)
    R[0, 1] = 2.0 * (x * y - w * z)
    R[0, 2] = 2.0 * (x * z + w * y)
    R[1, 0] = 2.0 * (x * y + w * z)
    R[1, 1] = 1.0 - 2.0 * (x * x + z * z)
    R[1, 2] = 2.0 * (y * z - w * x)
    R[2, 0] = 2.0 * (x * z - w * y)
    R[2, 1] = 2.0 * (y * z + w * x)
    R[2, 2] = 1.0 - 2.0 * (x * x + y * y)
    return nq


# -- compiled right-hand side (massless legs) --------------------------------------------


@njit(**_JIT)
def _legs_state(y, a, b, R, L, Ld, J):
    """Rotation, leg lengths, rates and twist Jacobian of state y; returns |q|."""
    nq = _quat_matrix(y[3:7], R)
    vx, vy, vz, wx, wy, wz = y[7], y[8], y[9], y[10], y[11], y[12]
    J3 = J.reshape((1, 6, 6))
    for i in range(6):
        length, ux, uy, uz, rx, ry, rz = leg_row(y, R, a, b, i, J3, 0)
        L[i] = length
        Ld[i] = ux * (vx + wy * rz - wz * ry) + uy * (vy + wz * rx - wx * rz) + uz * (vz + wx * ry - wy * rx)
    return nq


@njit(**_JIT)
def _massless_rhs(y, F, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active, R, J, ydot):
    """ydot (13,) for massless legs, given R and J of y (from :func:`_legs_state`) and leg
    forces F (6,).  Newton-Euler about the centre of mass (see the module notes)."""
    # total force and moment about O' (base components)
    fx = fy = fz = 0.0
    nx = ny = nz = 0.0
    for i in range(6):
        fx += F[i] * J[i, 0]
        fy += F[i] * J[i, 1]
        fz += F[i] * J[i, 2]
        nx += F[i] * J[i, 3]
        ny += F[i] * J[i, 4]
        nz += F[i] * J[i, 5]
    for k in range(lf.shape[0]):
        if not active[k]:
            continue
        f0, f1, f2, t0, t1, t2 = _load_resultant(R, lf[k, 0], lf[k, 1], lf[k, 2], lm[k, 0], lm[k, 1], lm[k, 2],
                                                 lp[k, 0], lp[k, 1], lp[k, 2], lplat[k])
        fx += f0
        fy += f1
        fz += f2
        nx += t0
        ny += t1
        nz += t2
    # gravity at the centre of mass c = p + rho
    rx = R[0, 0] * cb[0] + R[0, 1] * cb[1] + R[0, 2] * cb[2]
    ry = R[1, 0] * cb[0] + R[1, 1] * cb[1] + R[1, 2] * cb[2]
    rz = R[2, 0] * cb[0] + R[2, 1] * cb[1] + R[2, 2] * cb[2]
    gx, gy, gz = mass * g[0], mass * g[1], mass * g[2]
    fx += gx
    fy += gy
    fz += gz
    nx += ry * gz - rz * gy
    ny += rz * gx - rx * gz
    nz += rx * gy - ry * gx
    # moment about the centre of mass, in body components
    ncx = nx - (ry * fz - rz * fy)
    ncy = ny - (rz * fx - rx * fz)
    ncz = nz - (rx * fy - ry * fx)
    wx, wy, wz = y[10], y[11], y[12]
    b0 = R[0, 0] * ncx + R[1, 0] * ncy + R[2, 0] * ncz
    b1 = R[0, 1] * ncx + R[1, 1] * ncy + R[2, 1] * ncz
    b2 = R[0, 2] * ncx + R[1, 2] * ncy + R[2, 2] * ncz
    w0 = R[0, 0] * wx + R[1, 0] * wy + R[2, 0] * wz
    w1 = R[0, 1] * wx + R[1, 1] * wy + R[2, 1] * wz
    w2 = R[0, 2] * wx + R[1, 2] * wy + R[2, 2] * wz
    iw0 = Ib[0, 0] * w0 + Ib[0, 1] * w1 + Ib[0, 2] * w2
    iw1 = Ib[1, 0] * w0 + Ib[1, 1] * w1 + Ib[1, 2] * w2
    iw2 = Ib[2, 0] * w0 + Ib[2, 1] * w1 + Ib[2, 2] * w2
    # Euler: I alpha_b = n_c,b - w_b x I w_b
    e0 = b0 - (w1 * iw2 - w2 * iw1)
    e1 = b1 - (w2 * iw0 - w0 * iw2)
    e2 = b2 - (w0 * iw1 - w1 * iw0)
    a0 = Ibinv[0, 0] * e0 + Ibinv[0, 1] * e1 + Ibinv[0, 2] * e2
    a1 = Ibinv[1, 0] * e0 + Ibinv[1, 1] * e1 + Ibinv[1, 2] * e2
    a2 = Ibinv[2, 0] * e0 + Ibinv[2, 1] * e1 + Ibinv[2, 2] * e2
    ax = R[0, 0] * a0 + R[0, 1] * a1 + R[0, 2] * a2
    ay = R[1, 0] * a0 + R[1, 1] * a1 + R[1, 2] * a2
    az = R[2, 0] * a0 + R[2, 1] * a1 + R[2, 2] * a2
    # acceleration of O': a = a_c - alpha x rho - w x (w x rho)
    tx = wy * rz - wz * ry
    ty = wz * rx - wx * rz
    tz = wx * ry - wy * rx
    ydot[0], ydot[1], ydot[2] = y[7], y[8], y[9]
    qw, qx_, qy_, qz_ = y[3], y[4], y[5], y[6]
    ydot[3] = 0.5 * (-wx * qx_ - wy * qy_ - wz * qz_)
    ydot[4] = 0.5 * (wx * qw + wy * qz_ - wz * qy_)
    ydot[5] = 0.5 * (wy * qw + wz * qx_ - wx * qz_)
    ydot[6] = 0.5 * (wz * qw + wx * qy_ - wy * qx_)
    ydot[7] = fx / mass - (ay * rz - az * ry) - (wy * tz - wz * ty)
    ydot[8] = fy / mass - (az * rx - ax * rz) - (wz * tx - wx * tz)
    ydot[9] = fz / mass - (ax * ry - ay * rx) - (wx * ty - wy * tx)
    ydot[10], ydot[11], ydot[12] = ax, ay, az


@njit(**_JIT)
def _interp_forces(t, times, coef, kind, out):
    """Leg forces at t from samples: kind 0 previous (zero-order hold), 1 linear, 3 cubic
    (coef (4, M-1, 6), scipy CubicSpline layout); held constant outside the samples."""
    m = times.shape[0]
    if t <= times[0] or m == 1:
        for i in range(6):
            out[i] = coef[3, 0, i] if m > 1 else coef[0, 0, i]
        return
    if t >= times[m - 1]:
        j = m - 2
        h = times[m - 1] - times[j]
        for i in range(6):
            out[i] = ((coef[0, j, i] * h + coef[1, j, i]) * h + coef[2, j, i]) * h + coef[3, j, i]
        return
    lo, hi = 0, m - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    h = t - times[lo]
    if kind == 0:
        h = 0.0
    for i in range(6):
        out[i] = ((coef[0, lo, i] * h + coef[1, lo, i]) * h + coef[2, lo, i]) * h + coef[3, lo, i]


@njit(**_JIT)
def _rhs_sampled(t, y, a, b, times, coef, kind, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active):
    """The whole right-hand side for sampled forces and massless legs: one compiled call."""
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    F = np.empty(6)
    ydot = np.empty(13)
    _legs_state(y, a, b, R, L, Ld, J)
    _interp_forces(t, times, coef, kind, F)
    _massless_rhs(y, F, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active, R, J, ydot)
    return ydot


@njit(**_JIT)
def _leg_margin(y, a, b, lo, hi):
    """Smallest distance of a leg length from its limits [m] (negative outside)."""
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    _legs_state(y, a, b, R, L, Ld, J)
    m = np.inf
    for i in range(6):
        m = min(m, L[i] - lo[i], hi[i] - L[i])
    return m


@njit(**_JIT)
def _cond_margin(y, a, b, logmax):
    """Positive while cond_2 J < max_condition = exp(logmax), negative beyond.

    ``log(max) - log(cond_2 J)`` where it matters; far from the threshold, the cheap 1-norm
    condition number (``cond_2 <= 6 cond_1``) proves the pose regular and the value returned is
    ``1 + log(max / 6) - log(cond_1)`` (> 1), without an SVD.
    """
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    M = np.empty((6, 12))
    _legs_state(y, a, b, R, L, Ld, J)
    c1 = _cond1(J, M)
    screen = logmax - math.log(6.0)
    if c1 < 1e300 and math.log(c1) < screen:
        return 1.0 + screen - math.log(c1)
    return logmax - _log_cond2(J)


@njit(**_JIT)
def _det_state(y, a, b):
    """det J at state y (the one 6 x 6 elimination, :func:`hexadyn._kernels.determinant`)."""
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    _legs_state(y, a, b, R, L, Ld, J)
    return _determinant(J, np.empty((6, 6)), 0.0)


@njit(**_JIT)
def _singular_margin(y, a, b, logmax, det0):
    return min(_cond_margin(y, a, b, logmax), _det_state(y, a, b) / det0)


@njit(**_JIT)
def _outputs(Y, a, b, R, L, Ld):
    """Rotation, leg lengths and rates of every row of Y (N, 13)."""
    J = np.empty((6, 6))
    for n in range(Y.shape[0]):
        _legs_state(Y[n], a, b, R[n], L[n], Ld[n], J)


@njit(**_JIT)
def _interp_batch(ts, times, coef, kind, out):
    for n in range(ts.shape[0]):
        _interp_forces(ts[n], times, coef, kind, out[n])


@njit(**_JIT)
def _log_cond2(J):
    s = np.linalg.svd(J)[1]
    if s[5] <= 0.0:
        return np.inf
    return math.log(s[0] / s[5])


# -- one control period: classical Runge-Kutta, 4th order -----------------------------------


@njit(**_JIT)
def _rk4_period(y, Fcmd, F0, tau, dt, substeps, a, b, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active, model):
    """Integrate one control period dt [s] in ``substeps`` RK4 steps; returns (y_end, F_end).

    The actuator force relaxes from F0 (6,) towards the held command Fcmd (6,) with time
    constant tau [s] (0: at once), solved exactly inside the period; the quaternion is
    normalised after every step.  ``a .. active`` are the packed platform of
    :class:`~hexadyn.dynamics._forward_setup._Model`.  Call it compiled with ``model=None`` for
    massless legs (:func:`_massless_rhs`), or run it by Python as ``_rk4_period.py_func`` with
    the ``model``, whose ``ydot`` is the right-hand side (leg inertia: it calls
    :func:`hexadyn.task_space_dynamics`).  Both paths share these lines, so they step alike.
    """
    R = np.empty((3, 3))
    J = np.empty((6, 6))
    L = np.empty(6)
    Ld = np.empty(6)
    F = np.empty(6)
    k1 = np.empty(13)
    k2 = np.empty(13)
    k3 = np.empty(13)
    k4 = np.empty(13)
    tmp = np.empty(13)
    h = dt / substeps
    y = y.copy()
    for s in range(substeps):
        t0 = s * h
        for stage in range(4):
            tt = t0 if stage == 0 else (t0 + 0.5 * h if stage < 3 else t0 + h)
            decay = math.exp(-tt / tau) if tau > 0 else 0.0
            for i in range(6):
                F[i] = Fcmd[i] + (F0[i] - Fcmd[i]) * decay
            if stage == 0:
                src = y
            else:
                c = 0.5 * h if stage < 3 else h
                kk = k1 if stage == 1 else (k2 if stage == 2 else k3)
                for j in range(13):
                    tmp[j] = y[j] + c * kk[j]
                src = tmp
            out = k1 if stage == 0 else (k2 if stage == 1 else (k3 if stage == 2 else k4))
            if model is None:  # compiled: massless legs (numba prunes the other branch)
                _legs_state(src, a, b, R, L, Ld, J)
                _massless_rhs(src, F, mass, cb, Ib, Ibinv, g, lf, lm, lp, lplat, active, R, J, out)
            else:  # run by Python: the model's right-hand side (leg inertia)
                model.ydot(src, F, active, out)
        for j in range(13):
            y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        nq = math.sqrt(y[3] ** 2 + y[4] ** 2 + y[5] ** 2 + y[6] ** 2)
        for j in range(3, 7):
            y[j] /= nq
    decay = math.exp(-dt / tau) if tau > 0 else 0.0
    Fend = np.empty(6)
    for i in range(6):
        Fend[i] = Fcmd[i] + (F0[i] - Fcmd[i]) * decay
    return y, Fend
