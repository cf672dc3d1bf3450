"""Inverse dynamics with massive legs recomputed with Pinocchio on the closed kinematic chain.

The whole mechanism is modelled as a Pinocchio kinematic *tree* plus six loop closures:

* the moving body (platform and payloads) on a free-flyer joint whose frame is the platform
  frame O' (:func:`hexadyn.crosscheck.pinocchio_model.build_model`);
* per leg i, a chain from the universe: a universal joint at B_i made of two revolute joints
  (``JointModelRX`` then ``JointModelRY``) in a frame whose z axis is the leg axis at the
  reference pose (the neutral pose), the cylinder body, a prismatic joint along the local z
  axis (``JointModelPZ``, the actuator: its coordinate is the leg length L_i, so the
  prismatic joint's origin is the piston tip), and the piston body;
* the six spherical joints at A_i are *not* in the tree: they are the holonomic constraints
  "piston tip i = platform point A_i" (3 each, 18 in all).

Body inertias are ``pin.Inertia(m, (0, 0, e), diag(I_t, I_t, 0))`` in frames whose z axis is
the leg axis: the cylinder's COM at ``e = cylinder_com`` from B_i, the piston's at
``e = -piston_com`` from the tip; the moment of inertia about the leg axis is exactly zero
(Pinocchio's RNEA does not need an invertible inertia, and zero masses are accepted too).

For each motion sample the tree's state is built from the platform's state alone: the
free-flyer ``q, v, a`` come from :func:`~hexadyn.crosscheck.pinocchio_model.pinocchio_state`;
the leg angles and lengths are solved in closed form from the platform points A_i that
Pinocchio itself places; the leg joint velocities solve ``Jc v = 0`` and the accelerations
``Jc a + drift = 0``, where ``Jc`` is Pinocchio's constraint Jacobian (tip minus platform
point, linear rows, ``LOCAL_WORLD_ALIGNED``) and ``drift`` the difference of the two points'
classical accelerations at zero leg acceleration (:func:`pinocchio.getFrameClassicalAcceleration`).
The residuals of the three constraint levels are returned (they are at rounding level).

Then ``tau = pin.rnea(q, v, a, fext)`` (gravity set explicitly, external loads on the free
flyer) and the 24 x 24 system

    tau = S^T F + Jc^T lambda

gives the six actuator forces ``F`` (prismatic joints) and the 18 closure forces ``lambda``
(the force the platform exerts on piston i at A_i, base components); the universal joints and
the free flyer are unactuated.  A second RNEA with the closure forces applied as external
forces on the pistons and the platform must then give exactly ``S^T F`` (checked, returned as
``tau_residual``), and its transmitted joint forces ``data.f`` give the force the base exerts
on each leg through its universal joint, and the moment there (zero with no axial inertia).

Pinocchio is optional: ``pip install hexadyn[crosscheck]``.  It is imported inside the
functions that need it.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .pinocchio_model import (
    STANDARD_GRAVITY,
    _local_loads,
    _pinocchio,
    build_model,
    pinocchio_state,
    rotation_matrices,
)

__all__ = [
    "ClosedChainModel",
    "ClosedChainResult",
    "build_closed_chain_model",
    "closed_chain_state",
    "closed_chain_dynamics",
]

_FREE_FLYER_JOINT = 1


@dataclass(frozen=True, eq=False)
class ClosedChainModel:
    """A Pinocchio tree of the hexapod with the bookkeeping of its six loop closures.

    Attributes
    ----------
    model : pinocchio.Model
        nq = 7 + 18, nv = 6 + 18: the free flyer (joint 1), then per leg RX, RY, PZ.
    universal : ndarray of int, shape (6, 2)
        Joint ids of the two revolute joints of each universal joint (RX, RY).
    prismatic : ndarray of int, shape (6,)
        Joint id of each leg's prismatic joint (origin = piston tip).
    tip_frames, anchor_frames : ndarray of int, shape (6,)
        Frame ids of the piston tips and of the platform points A_i (on the free flyer).
    leg_q, leg_v : ndarray of int, shape (6, 3)
        Indices in q and in v of (RX, RY, PZ) of each leg.
    reference : ndarray, shape (6, 3, 3)
        Rotation (base components) of each universal joint's frame at zero angles; its z
        column is the leg axis at the reference pose.
    base_joints, platform_joints : ndarray, shape (6, 3), [m]
        b_i (base frame) and a_i (platform frame).
    """

    model: Any
    universal: np.ndarray
    prismatic: np.ndarray
    tip_frames: np.ndarray
    anchor_frames: np.ndarray
    leg_q: np.ndarray
    leg_v: np.ndarray
    reference: np.ndarray
    base_joints: np.ndarray
    platform_joints: np.ndarray

    @property
    def actuated_v(self) -> np.ndarray:
        """Indices in v of the six prismatic joints."""
        return self.leg_v[:, 2]


@dataclass(frozen=True, eq=False)
class ClosedChainResult:
    """Pinocchio's closed-chain inverse dynamics for N samples (base components, SI).

    Attributes
    ----------
    leg_forces : ndarray, shape (N, 6), [N]
        Actuator (prismatic joint) forces, positive pushing the piston (and the platform)
        away from the base.
    platform_joint_forces : ndarray, shape (N, 6, 3), [N]
        Force each leg exerts on the platform at A_i (minus the closure force lambda_i).
    base_joint_forces : ndarray, shape (N, 6, 3), [N]
        Force the base exerts on each leg at B_i (transmitted through the universal joint).
    base_joint_moments : ndarray, shape (N, 6, 3), [N m]
        Moment about B_i the base exerts on each leg (zero, up to rounding, when the legs have
        no inertia about their axes).
    joint_state : tuple of ndarray
        ``(q, v, a)`` of the tree, shapes (N, 25), (N, 24), (N, 24).
    constraint_residuals : ndarray, shape (N, 3)
        Max over the legs of ``|tip - A_i|`` [m], ``|v_tip - v_A|`` [m/s] and
        ``|a_tip - a_A|`` [m/s^2] (classical accelerations).
    tau_residual : ndarray, shape (N,)
        ``max |rnea(q, v, a, fext + closure forces) - S^T F|`` divided by ``max |tau|``.
    """

    leg_forces: np.ndarray
    platform_joint_forces: np.ndarray
    base_joint_forces: np.ndarray
    base_joint_moments: np.ndarray
    joint_state: tuple[np.ndarray, np.ndarray, np.ndarray]
    constraint_residuals: np.ndarray
    tau_residual: np.ndarray


def _leg_table(hexapod) -> np.ndarray:
    """Rows = legs, columns (m_c, e_c, I_c, m_p, e_p, I_p); zeros for massless legs."""
    legs = getattr(hexapod, "legs", None)
    return np.zeros((6, 6)) if legs is None else np.asarray(legs.as_array(), dtype=np.float64)


def _frame_with_z(z: np.ndarray) -> np.ndarray:
    """A rotation matrix whose third column is the unit vector ``z``."""
    z = z / np.linalg.norm(z)
    helper = np.eye(3)[int(np.argmin(np.abs(z)))]
    x = helper - (helper @ z) * z
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def build_closed_chain_model(
    hexapod,
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    reference_pose: ArrayLike | None = None,
) -> ClosedChainModel:
    """The Pinocchio tree of the whole hexapod (platform + six two-body legs).

    Parameters
    ----------
    hexapod : hexadyn.Hexapod
        Geometry, moving body and ``legs`` (a :class:`hexadyn.LegModel`, or None: massless).
    gravity : float or array_like, shape (3,), [m/s^2]
        Magnitude along -z, or a base-frame vector; written into ``model.gravity``.
    reference_pose : array_like, shape (6,), optional
        Pose at which the universal joints' frames have z along the legs (default: the
        hexapod's neutral pose).  Any pose away from the universal joints' singularity
        (leg perpendicular to its reference axis) works equally.

    Returns
    -------
    ClosedChainModel
    """
    pin = _pinocchio()
    model = build_model(hexapod, gravity)  # free flyer = joint 1, platform and payloads on it
    b = np.array(hexapod.base_joints, dtype=np.float64)
    a = np.array(hexapod.platform_joints, dtype=np.float64)
    legs = _leg_table(hexapod)
    pose = np.asarray(hexapod.neutral_pose if reference_pose is None else reference_pose, dtype=np.float64)
    R0 = rotation_matrices(pose[3:])[0]
    reference = np.empty((6, 3, 3))
    universal = np.empty((6, 2), dtype=int)
    prismatic = np.empty(6, dtype=int)
    tips = np.empty(6, dtype=int)
    anchors = np.empty(6, dtype=int)
    identity = pin.SE3.Identity()
    op_frame = pin.FrameType.OP_FRAME
    for i in range(6):
        mc, ec, ic, mp, ep, ip = (float(x) for x in legs[i])
        name = f"leg{i + 1}"
        reference[i] = _frame_with_z(pose[:3] + R0 @ a[i] - b[i])
        # universal joint at B_i: RX then RY, z = leg axis at the reference pose
        j1 = model.addJoint(0, pin.JointModelRX(), pin.SE3(reference[i], b[i].copy()), f"{name}_universal_x")
        j2 = model.addJoint(j1, pin.JointModelRY(), identity, f"{name}_universal_y")
        cylinder = pin.Inertia(mc, np.array([0.0, 0.0, ec]), np.diag([ic, ic, 0.0]))
        model.appendBodyToJoint(j2, cylinder, identity)
        # prismatic actuator along the leg axis; q = L_i puts its origin at the piston tip
        j3 = model.addJoint(j2, pin.JointModelPZ(), identity, f"{name}_prismatic")
        piston = pin.Inertia(mp, np.array([0.0, 0.0, -ep]), np.diag([ip, ip, 0.0]))
        model.appendBodyToJoint(j3, piston, identity)
        universal[i] = (j1, j2)
        prismatic[i] = j3
        tips[i] = model.addFrame(pin.Frame(f"{name}_tip", j3, identity, op_frame))
        anchor = pin.SE3(np.eye(3), a[i].copy())
        anchors[i] = model.addFrame(pin.Frame(f"platform_joint_{i + 1}", _FREE_FLYER_JOINT, anchor, op_frame))
    chain_joints = np.column_stack([universal, prismatic])
    leg_q = np.vectorize(lambda j: model.joints[int(j)].idx_q)(chain_joints)
    leg_v = np.vectorize(lambda j: model.joints[int(j)].idx_v)(chain_joints)
    return ClosedChainModel(model, universal, prismatic, tips, anchors, leg_q, leg_v, reference, b, a)


def _constraint_jacobian(pin, chain: ClosedChainModel, data) -> np.ndarray:
    """(18, nv): linear rows of J_tip - J_anchor, LOCAL_WORLD_ALIGNED (needs computeJointJacobians)."""
    lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    rows = []
    for i in range(6):
        jt = pin.getFrameJacobian(chain.model, data, int(chain.tip_frames[i]), lwa)[:3]
        ja = pin.getFrameJacobian(chain.model, data, int(chain.anchor_frames[i]), lwa)[:3]
        rows.append(jt - ja)
    return np.vstack(rows)


def _point_mismatch(pin, chain: ClosedChainModel, data) -> tuple[float, np.ndarray, np.ndarray]:
    """After forwardKinematics(q, v, a): position, velocity and classical-acceleration gaps."""
    lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    model = chain.model
    pin.updateFramePlacements(model, data)
    dp = dv = 0.0
    da = np.empty((6, 3))
    for i in range(6):
        t, k = int(chain.tip_frames[i]), int(chain.anchor_frames[i])
        dp = max(dp, float(np.linalg.norm(data.oMf[t].translation - data.oMf[k].translation)))
        vel = (
            pin.getFrameVelocity(model, data, t, lwa).linear
            - pin.getFrameVelocity(model, data, k, lwa).linear
        )
        dv = max(dv, float(np.linalg.norm(vel)))
        da[i] = (
            pin.getFrameClassicalAcceleration(model, data, t, lwa).linear
            - pin.getFrameClassicalAcceleration(model, data, k, lwa).linear
        )
    return dp, np.array(dv), da


def closed_chain_state(
    chain: ClosedChainModel,
    q_ff: ArrayLike,
    v_ff: ArrayLike,
    a_ff: ArrayLike,
    data=None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The tree's q, v, a that keep every piston tip on its platform point.

    Parameters
    ----------
    chain : ClosedChainModel
    q_ff, v_ff, a_ff : array_like, shapes (7,), (6,), (6,)
        Free-flyer configuration, velocity and acceleration (as
        :func:`~hexadyn.crosscheck.pinocchio_model.pinocchio_state` gives them).
    data : pinocchio.Data, optional
        Scratch data of ``chain.model``.

    Returns
    -------
    q, v, a : ndarray, shapes (nq,), (nv,), (nv,)
    Jc : ndarray, shape (18, nv)
        Constraint Jacobian (tip minus platform point, linear, base components) at q.
    residuals : ndarray, shape (3,)
        Max over legs of the position [m], velocity [m/s] and acceleration [m/s^2] gaps.

    Notes
    -----
    With the universal frame rotation ``Rref`` and ``d = Rref^T (A_i - B_i) / L_i``, the axis
    after ``Rx(alpha) Ry(beta)`` is ``(sin beta, -sin alpha cos beta, cos alpha cos beta)``,
    so ``beta = asin(d_x)``, ``alpha = atan2(-d_y, d_z)`` and the prismatic coordinate is
    ``L_i``.
    """
    pin = _pinocchio()
    model = chain.model
    data = model.createData() if data is None else data
    ff = slice(0, 6)
    q = pin.neutral(model)
    q[:7] = np.asarray(q_ff, dtype=np.float64)
    # platform points A_i as Pinocchio places them
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    for i in range(6):
        l = data.oMf[int(chain.anchor_frames[i])].translation - chain.base_joints[i]
        length = float(np.linalg.norm(l))
        d = chain.reference[i].T @ l / length
        q[chain.leg_q[i]] = (np.arctan2(-d[1], d[2]), np.arcsin(np.clip(d[0], -1.0, 1.0)), length)
    # velocities: Jc v = 0 with the free-flyer part given
    pin.computeJointJacobians(model, data, q)
    Jc = _constraint_jacobian(pin, chain, data)
    legs_v = chain.leg_v.ravel()
    v = np.zeros(model.nv)
    v[ff] = np.asarray(v_ff, dtype=np.float64)
    v[legs_v] = np.linalg.solve(Jc[:, legs_v], -Jc[:, ff] @ v[ff])
    # accelerations: Jc a + drift = 0, drift = gap of classical accelerations at zero leg accel
    a = np.zeros(model.nv)
    a[ff] = np.asarray(a_ff, dtype=np.float64)
    pin.forwardKinematics(model, data, q, v, a)
    _, _, drift = _point_mismatch(pin, chain, data)
    a[legs_v] = np.linalg.solve(Jc[:, legs_v], -drift.ravel())
    pin.forwardKinematics(model, data, q, v, a)
    dp, dv, da = _point_mismatch(pin, chain, data)
    residuals = np.array([dp, float(dv), float(np.max(np.linalg.norm(da, axis=1)))])
    return q, v, a, Jc, residuals


def closed_chain_dynamics(
    hexapod,
    motion,
    loads: Sequence = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    chain: ClosedChainModel | None = None,
) -> ClosedChainResult:
    """Actuator forces and joint reactions of the closed-chain hexapod, by Pinocchio.

    Parameters
    ----------
    hexapod : hexadyn.Hexapod
        Geometry, moving body and leg mass properties (``hexapod.legs``; None = massless).
    motion : hexadyn.Motion
        ``pose``, ``pose_rate``, ``pose_accel``, each (N, 6) (Euler-angle rates).
    loads : sequence of hexadyn.ExternalLoad
        Loads on the platform (``"base"`` or ``"platform"`` components, point in platform
        coordinates), constant or one row per sample.
    gravity : float or array_like, shape (3,), [m/s^2]
        Magnitude along -z, or a base-frame vector.
    chain : ClosedChainModel, optional
        A prebuilt model (its gravity is used as is); built from ``hexapod`` if omitted.

    Returns
    -------
    ClosedChainResult
    """
    pin = _pinocchio()
    chain = build_closed_chain_model(hexapod, gravity) if chain is None else chain
    model = chain.model
    data = model.createData()
    config, velocity, accel, R = pinocchio_state(motion)
    n = config.shape[0]
    f_local = _local_loads(loads, R)
    nv = model.nv
    act = chain.actuated_v
    S_T = np.zeros((nv, 6))
    S_T[act, np.arange(6)] = 1.0
    out_F = np.empty((n, 6))
    out_plat = np.empty((n, 6, 3))
    out_base = np.empty((n, 6, 3))
    out_moment = np.empty((n, 6, 3))
    out_res = np.empty((n, 3))
    out_tau = np.empty(n)
    qs = np.empty((n, model.nq))
    vs = np.empty((n, nv))
    as_ = np.empty((n, nv))
    zero = [pin.Force.Zero() for _ in range(model.njoints)]
    for k in range(n):
        q, v, a, Jc, res = closed_chain_state(chain, config[k], velocity[k], accel[k], data)
        qs[k], vs[k], as_[k], out_res[k] = q, v, a, res
        fext = pin.StdVec_Force()
        for f in zero:
            fext.append(f)
        fext[_FREE_FLYER_JOINT] = pin.Force(f_local[k, :3].copy(), f_local[k, 3:].copy())
        tau = np.array(pin.rnea(model, data, q, v, a, fext))
        x = np.linalg.solve(np.hstack([S_T, Jc.T]), tau)
        F = x[:6]
        lam = x[6:].reshape(6, 3)  # force of the platform on piston i at A_i, base components
        out_F[k] = F
        out_plat[k] = -lam
        # second pass: closure forces as external forces; data.f are then the joint reactions
        Rk = R[k]
        wrench = f_local[k].copy()
        for i in range(6):
            j3 = int(chain.prismatic[i])
            fext[j3] = pin.Force(data.oMi[j3].rotation.T @ lam[i], np.zeros(3))
            f_on_platform = Rk.T @ (-lam[i])
            wrench[:3] += f_on_platform
            wrench[3:] += np.cross(chain.platform_joints[i], f_on_platform)
        fext[_FREE_FLYER_JOINT] = pin.Force(wrench[:3].copy(), wrench[3:].copy())
        tau2 = np.array(pin.rnea(model, data, q, v, a, fext))
        out_tau[k] = float(np.max(np.abs(tau2 - S_T @ F)) / max(float(np.max(np.abs(tau))), 1e-300))
        for i in range(6):
            j1 = int(chain.universal[i, 0])
            rot = data.oMi[j1].rotation
            out_base[k, i] = rot @ data.f[j1].linear
            out_moment[k, i] = rot @ data.f[j1].angular
    return ClosedChainResult(
        leg_forces=out_F,
        platform_joint_forces=out_plat,
        base_joint_forces=out_base,
        base_joint_moments=out_moment,
        joint_state=(qs, vs, as_),
        constraint_residuals=out_res,
        tau_residual=out_tau,
    )
