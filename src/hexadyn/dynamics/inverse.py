"""Inverse dynamics with massless legs: the leg forces a prescribed motion needs.

Newton-Euler for the moving body (platform plus payloads; mass m, centre of mass c = p + Rot
c_b, inertia I_c about c in platform axes), paper Section 4 with its slips corrected (see
docs/theory.md).  With the wrench the legs must supply written at O' in base components,

    f   = m (a_c - g) - f_ext
    n_O = Rot (I_c alpha_b + omega_b x I_c omega_b) + rho x m (a_c - g) - sum(r_P x f_k + m_k)

where ``rho = Rot c_b``, ``a_c = a + alpha x rho + omega x (omega x rho)`` and each external
load k acts at the platform point ``r_P = Rot p_k``.  The leg forces solve ``J.T @ F = (f, n_O)``
(J the twist Jacobian, :mod:`hexadyn.kinematics`); F_i > 0 pushes the platform away from
the base.  The wrench and the forces are split into inertial, gravity and external parts
(they add up, since the equations are linear in the wrench).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from os import PathLike
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .. import _kernels
from .._arrays import as_array, as_batch, as_choice, as_float, check_memory
from ..errors import ArgumentError, ModelError, MotionTypeError, ShapeError, optional_import
from ..model.actuators import Actuator
from .actuation import ActuatorResult, actuator_demand
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod, check_max_condition
from ..kinematics.inverse import LegKinematics, _motion_arrays, check_reachable, raise_singular, singular_samples
from ..model.loads import ExternalLoad, as_loads, stack_loads
from .fast import LegForceResult, check_outputs, one_pose_forces, solve_lean
from ..kinematics.motion import POSE_COLUMNS, Motion
from ..kinematics.sampling import warn_if_undersampled
from ..kinematics.singular import find_crossing, check_crossings
from . import _display
from ..model._display import Displayed

__all__ = [
    "STANDARD_GRAVITY",
    "InverseDynamicsResult",
    "LegForceResult",
    "inverse_dynamics",
    "leg_forces",
    "task_space_dynamics",
    "gravity_vector",
]

#: Standard gravity [m/s^2] (ISO 80000-3); Pinocchio and MuJoCo default to 9.81 instead.
STANDARD_GRAVITY = 9.80665

_PARTS = ("inertial", "gravity", "external")
_WRENCH_COLUMNS = ("fx_N", "fy_N", "fz_N", "mx_N_m", "my_N_m", "mz_N_m")


def gravity_vector(gravity: float | ArrayLike) -> np.ndarray:
    """Gravity acceleration in base components [m/s^2]: a magnitude points along -z."""
    if np.ndim(gravity) == 0 and not isinstance(gravity, (str, bytes)):
        return np.array([0.0, 0.0, -as_float(gravity, "gravity", dim="acceleration", error=ModelError)])
    return as_array(gravity, (3,), "gravity", dim="acceleration", error=ModelError)


@dataclass(frozen=True, eq=False, repr=False)
class InverseDynamicsResult(Displayed):
    """Leg forces and where they come from, for N time samples.

    Attributes
    ----------
    time : ndarray, shape (N,), [s]
    pose, pose_rate, pose_accel : ndarray, shape (N, 6)
        The motion analysed [m, rad; m/s, rad/s; m/s^2, rad/s^2].
    kinematics : LegKinematics
        Leg lengths, stretch, velocities, accelerations and Jacobians.
    leg_forces : ndarray, shape (N, 6), [N]
        Actuator force of each leg, along its axis (the force of the prismatic joint);
        positive pushes the platform away from the base.  With massless legs it is also the
        force the leg exerts on the platform.
    leg_force_parts : ndarray, shape (3, N, 6), [N]
        ``leg_forces`` split into the inertial, gravity and external parts (sum = total);
        with massive legs the legs' own inertia and weight are in the first two.
    wrench_parts : ndarray, shape (3, N, 6), [N, N m]
        The wrench the legs must apply to the platform, (force; moment about O') in base
        components, split the same way.
    leg_terms : ndarray, shape (3, N, 6, 3), [N], or None
        With massive legs: per leg, the inertial and gravity parts of the force the leg needs
        beyond its actuator force at the platform joint, and the sum of m_k (a_k - g) over its
        bodies (see docs/theory.md); None for massless legs.
    actuator : Actuator or None
        The hexapod's actuator models, if any (see :attr:`actuation`).
    singular : ndarray of bool, shape (N,)
        Samples flagged singular (their forces are NaN); all False unless
        ``on_singular="nan"`` was asked for.
    gravity : ndarray, shape (3,), [m/s^2]
    max_condition : float
        Threshold used for the singularity check.
    """

    time: np.ndarray
    pose: np.ndarray
    pose_rate: np.ndarray
    pose_accel: np.ndarray
    kinematics: LegKinematics
    leg_forces: np.ndarray
    leg_force_parts: np.ndarray
    wrench_parts: np.ndarray
    singular: np.ndarray
    gravity: np.ndarray
    max_condition: float
    leg_terms: np.ndarray | None = None
    actuator: Actuator | None = None
    #: The same analysis at any time of a continuous motion (an :class:`Analysis`), or None
    #: for a motion given by its samples only; summaries use it for continuous-time peaks.
    analysis: "Analysis | None" = field(default=None, repr=False)

    # -- views -----------------------------------------------------------------------------
    @property
    def leg_lengths(self) -> np.ndarray:
        """Leg lengths (N, 6) [m]."""
        return self.kinematics.lengths

    def _summary(self):
        return _display.inverse_summary(self)

    def _leg_table(self):
        return _display.inverse_legs(self)

    def _xarray(self):
        return _display.inverse_xarray(self)

    @property
    def leg_stretch(self) -> np.ndarray:
        """Leg length minus neutral length (N, 6) [m]."""
        return self.kinematics.stretch

    @property
    def leg_velocities(self) -> np.ndarray:
        """Leg extension rates (N, 6) [m/s]."""
        return self.kinematics.velocities

    @property
    def leg_accelerations(self) -> np.ndarray:
        """Leg extension accelerations (N, 6) [m/s^2]."""
        return self.kinematics.accelerations

    @property
    def jacobian(self) -> np.ndarray:
        """Twist Jacobians (N, 6, 6)."""
        return self.kinematics.jacobian

    @property
    def condition_number(self) -> np.ndarray:
        """2-norm condition number of the twist Jacobian (N,) (computed on first use)."""
        return self.kinematics.condition_number

    @property
    def platform_wrench(self) -> np.ndarray:
        """Total wrench the legs apply to the platform (N, 6): force [N], moment about O' [N m]."""
        return self.wrench_parts.sum(axis=0)

    @cached_property
    def actuation(self) -> ActuatorResult | None:
        """Actuator force with friction, pressure, flow, torque, power (None without models)."""
        if self.actuator is None:
            return None
        return actuator_demand(self.actuator, self.time, self.leg_forces, self.leg_velocities, self.leg_accelerations)

    @cached_property
    def platform_joint_forces(self) -> np.ndarray:
        """Force each leg exerts on the platform at its joint A_i, (N, 6, 3) [N], base frame."""
        f = self.leg_forces[..., None] * self.kinematics.unit_vectors
        if self.leg_terms is not None:
            f = f - self.leg_terms[0] - self.leg_terms[1]
        return f

    @cached_property
    def base_joint_forces(self) -> np.ndarray:
        """Force the base exerts on each leg at its joint B_i, (N, 6, 3) [N], base frame."""
        if self.leg_terms is None:
            return self.platform_joint_forces
        return self.leg_terms[2] + self.platform_joint_forces

    def __len__(self) -> int:
        return self.time.shape[0]

    # -- tables ----------------------------------------------------------------------------
    def to_dataframe(self):
        """All results as a :class:`pandas.DataFrame`, units in the column names.

        Columns: ``time_s``; the pose (``x_m`` ... ``yaw_rad``); per leg i = 1..6
        ``length_i_m``, ``stretch_i_m``, ``speed_i_m_per_s``, ``accel_i_m_per_s2``,
        ``force_i_N`` and its parts ``force_inertial_i_N``, ``force_gravity_i_N``,
        ``force_external_i_N``; the leg wrench ``wrench_fx_N`` ... ``wrench_mz_N_m``
        (about O', base frame); ``condition_number``; ``singular``; and with actuator models
        ``actuator_force_i_N``, ``friction_i_N``, ``pressure_i_bar``, ``flow_i_L_per_min``,
        ``hydraulic_power_i_W``, ``motor_speed_i_rpm``, ``motor_torque_i_N_m``,
        ``mechanical_power_i_W``, ``electrical_power_i_W`` as they apply.
        """
        pd = optional_import("pandas", "to_dataframe()")
        return pd.DataFrame(self._columns())

    def _columns(self) -> dict[str, np.ndarray]:
        """The columns of :meth:`to_dataframe`, name -> (N,) array."""
        cols: dict[str, np.ndarray] = {"time_s": self.time}
        cols.update({name: self.pose[:, j] for j, name in enumerate(POSE_COLUMNS)})
        per_leg = [
            ("length", "m", self.leg_lengths),
            ("stretch", "m", self.leg_stretch),
            ("speed", "m_per_s", self.leg_velocities),
            ("accel", "m_per_s2", self.leg_accelerations),
            ("force", "N", self.leg_forces),
        ] + [(f"force_{part}", "N", self.leg_force_parts[k]) for k, part in enumerate(_PARTS)]
        for stem, unit, data in per_leg:
            cols.update({f"{stem}_{i + 1}_{unit}": data[:, i] for i in range(6)})
        wrench = self.platform_wrench
        cols.update({f"wrench_{name}": wrench[:, j] for j, name in enumerate(_WRENCH_COLUMNS)})
        cols["condition_number"] = self.condition_number
        cols["singular"] = self.singular
        if self.actuation is not None:
            cols.update(self.actuation.columns())
        return cols

    def to_csv(self, path: str | PathLike, **kwargs) -> None:
        """Write :meth:`to_dataframe` to ``path`` atomically (a failed write leaves no file).

        ``kwargs`` go to :meth:`pandas.DataFrame.to_csv`; without them the file is written
        without pandas (the same bytes).
        """
        from .._files import write_columns_csv, write_dataframe

        if kwargs:
            write_dataframe(self.to_dataframe(), path, **kwargs)
        else:
            write_columns_csv(self._columns(), path)


def inverse_dynamics(
    hexapod: Hexapod,
    motion: Motion,
    *,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
    on_singular: Literal["raise", "nan"] = "raise",
    outputs: Sequence[str] | None = None,
    out: Mapping[str, np.ndarray] | np.ndarray | None = None,
    parallel: bool | None = None,
) -> InverseDynamicsResult | LegForceResult:
    """Leg forces for a prescribed motion, massless legs (paper Sections 3-4, corrected).

    Parameters
    ----------
    hexapod : Hexapod
        Geometry and moving body (platform plus payloads).
    motion : Motion
        Poses and their derivatives, N samples.
    loads : sequence of ExternalLoad
        External forces and moments on the platform, constant or one row per sample.
    gravity : float or array_like, shape (3,), [m/s^2]
        Magnitude (pointing along -z of the base frame) or vector in base components.
    max_condition : float
        Samples whose twist-Jacobian 2-norm condition number exceeds this are singular.
    on_singular : {"raise", "nan"}
        ``"raise"``: raise :class:`~hexadyn.errors.SingularPoseError` naming the first such
        sample and its condition number.  ``"nan"``: return NaN forces there and flag them in
        ``result.singular``.
    outputs : sequence of str, optional
        The fast path: compute only these, from ``"leg_forces"`` (required),
        ``"leg_lengths"``, ``"leg_velocities"``, and return a :class:`LegForceResult`.  The
        forces equal the full result's to 1e-12 relative (LU with one right-hand side, one
        pose per SIMD lane); singular and unreachable samples are reported identically (a
        cheap upper bound of the condition number screens, the SVD decides near
        ``max_condition``).  Legs with mass add their inertia and weight per sample.
    out : mapping of str to ndarray, or ndarray, optional
        With ``outputs``: caller-owned (N, 6) float64 C-contiguous buffers to fill, by output
        name (an array alone is ``leg_forces``).  Nothing else of size N is allocated but a
        (N,) scratch array.
    parallel : bool, optional
        With ``outputs``: run on all of numba's threads (True), on one (False), or on all from
        :data:`~hexadyn.dynamics.fast.PARALLEL_MIN_POSES` samples on (None, the default).
        The result does not depend on it, bit for bit.

    Returns
    -------
    InverseDynamicsResult, or LegForceResult with ``outputs``

    Raises
    ------
    UnreachablePoseError
        If the hexapod has leg limits and a sample needs a length outside them.
    SingularPoseError
        See ``on_singular``.  A continuous motion (:meth:`Motion.sinusoidal`,
        :meth:`Motion.from_samples`) is also checked between its samples: a singular pose it
        passes between two samples raises too, naming the interval (with ``"nan"``, the two
        samples around it are flagged instead).

    Warns
    -----
    SamplingWarning
        If the motion is analytic and its grid has fewer than 20 samples per period of its
        fastest component (the forces are still those at the samples asked for).

    Examples
    --------
    Static leg forces of the paper's platform at its neutral pose:

    >>> from hexadyn import Motion, leg_vectors, presets
    >>> hexapod = presets.tanaka2015()
    >>> result = inverse_dynamics(hexapod, Motion.at_rest(hexapod.neutral_pose))
    >>> result.leg_forces.shape
    (1, 6)
    >>> forces = result.leg_forces[0]
    >>> round(float(forces.sum()), 1)  # 4 kg * g shared by six inclined legs: more than 39.2 N
    54.3

    Static balance: the legs' vertical components carry the weight, 4 kg * 9.80665 m/s^2:

    >>> import numpy as np
    >>> legs = leg_vectors(hexapod, hexapod.neutral_pose)
    >>> vertical = legs[:, 2] / np.linalg.norm(legs, axis=1)
    >>> round(float(forces @ vertical), 4)
    39.2266
    """
    hexapod = as_hexapod(hexapod)
    if not isinstance(motion, Motion):
        raise MotionTypeError(f"motion: expected a hexadyn.Motion, got {type(motion).__name__}; see Motion.at_rest for poses")
    on_singular = as_choice(on_singular, "on_singular", ("raise", "nan"))
    max_condition = check_max_condition(max_condition)
    warn_if_undersampled(motion)
    if outputs is not None:
        result = _fast(hexapod, motion, loads, gravity_vector(gravity), max_condition, on_singular, outputs, out,
                       parallel)
        if on_singular == "raise" and motion.is_continuous:
            check_crossings(hexapod, motion, max_condition)
        return result
    if out is not None or parallel is not None:
        name = "out" if out is not None else "parallel"
        raise ArgumentError(f"{name}: needs outputs= (out= and parallel= belong to the fast path)")
    return _inverse_dynamics(hexapod, motion, loads, gravity, max_condition, on_singular, guard=True)


def _inverse_dynamics(hexapod, motion, loads, gravity, max_condition, on_singular, guard):
    """:func:`inverse_dynamics` without the checks of its arguments; ``guard`` runs the
    singularity-crossing guard (:mod:`hexadyn.kinematics.singular`) after the samples' check."""
    g = gravity_vector(gravity)
    q, qd, qdd = motion.pose, motion.pose_rate, motion.pose_accel
    L, Ld, Ldd, J, wrench, parts, forces, singular, leg_q, cond1 = _solve(
        hexapod, q, qd, qdd, loads, g, max_condition, on_singular, motion.time
    )
    if guard and motion.is_continuous:
        if on_singular == "raise":
            check_crossings(hexapod, motion, max_condition, screen=(J, cond1))
        elif (hit := find_crossing(hexapod, motion, max_condition, screen=(J, cond1))) is not None:
            i = min(max(int(np.searchsorted(motion.time, hit[0], side="right")) - 1, 0), len(motion) - 2)
            j = max(min(int(np.searchsorted(motion.time, hit[1], side="left")), len(motion) - 1), i + 1)
            singular[[i, j]] = True
            forces[[i, j]] = np.nan
            parts[:, [i, j]] = np.nan
    kin = LegKinematics(q, L, Ld, Ldd, J, hexapod.neutral_leg_lengths)
    return InverseDynamicsResult(
        time=motion.time,
        pose=q,
        pose_rate=qd,
        pose_accel=qdd,
        kinematics=kin,
        leg_forces=forces,
        leg_force_parts=parts,
        wrench_parts=wrench,
        singular=singular,
        gravity=g,
        max_condition=float(max_condition),
        leg_terms=leg_q,
        actuator=hexapod.actuator,
        analysis=Analysis(hexapod, motion, tuple(loads), g, float(max_condition)) if motion.is_continuous else None,
    )


def _fast(hexapod, motion, loads, g, max_condition, on_singular, outputs, out, parallel) -> LegForceResult:
    """The fast path of :func:`inverse_dynamics` (``outputs`` given)."""
    names, out = check_outputs(outputs, out)
    q, qd, qdd = motion.pose, motion.pose_rate, motion.pose_accel
    loads = as_loads(loads)
    # the lean kernel checks leg limits or plausibility in its pass; legs with mass add their
    # wrench per sample (dynamics.fast.solve_lean)
    forces, lengths, speeds, singular = solve_lean(
        hexapod, q, qd, qdd, loads, g, max_condition, on_singular, motion.time, names, out, parallel
    )
    return LegForceResult(motion.time, forces, lengths, speeds, singular, g, float(max_condition))


class Analysis:
    """An inverse-dynamics analysis of a continuous motion, evaluable at any time of its span.

    ``analysis(times)`` is the :class:`InverseDynamicsResult` at those times (strictly
    increasing, within the motion's span): the motion from :meth:`Motion.at`, loads given per
    sample interpolated linearly between the motion's samples, singular poses NaN.

    Parameters
    ----------
    hexapod : Hexapod
    motion : Motion
        A continuous motion (``motion.is_continuous``).
    loads : tuple of ExternalLoad
    gravity : ndarray, shape (3,), [m/s^2]
    max_condition : float
    """

    def __init__(self, hexapod, motion: Motion, loads: tuple, gravity: np.ndarray, max_condition: float):
        self.hexapod = hexapod
        self.motion = motion
        self.loads = loads
        self.gravity = gravity
        self.max_condition = max_condition

    @property
    def span(self) -> tuple[float, float]:
        """First and last time of the motion [s]."""
        return self.motion.span

    def __call__(self, times) -> InverseDynamicsResult:
        m = self.motion.at(times)
        return _inverse_dynamics(self.hexapod, m, self._loads_at(m.time), self.gravity, self.max_condition, "nan",
                                 guard=False)

    def _loads_at(self, t):
        out = []
        for ld in self.loads:
            if ld.samples == 1:
                out.append(ld)
                continue
            mt = self.motion.time  # only loads given per sample need the motion's sample times

            def interp(arr):
                if arr.shape[0] == 1:
                    return arr
                return np.column_stack([np.interp(t, mt, arr[:, k]) for k in range(arr.shape[1])])

            out.append(ExternalLoad(interp(ld.force), interp(ld.moment), ld.point, ld.frame, ld.name))
        return out


def _solve(hexapod, q, qd, qdd, loads, g, max_condition, on_singular, time, name="motion"):
    """Inverse dynamics of validated pose arrays (Euler-angle rates)."""
    return _solve_kernel(hexapod, q, qd, qdd, True, stack_loads(loads, q.shape[0]), g, max_condition, on_singular,
                         time, name)


#: Bytes the kernel's outputs take per sample: L, L', L'', J, wrench and force parts, forces,
#: condition numbers (97 floats), and with massive legs their 54 leg terms.
_BYTES_PER_SAMPLE = {False: 8 * 97, True: 8 * (97 + 54)}


def _solve_kernel(hexapod, pose, rate, accel, euler, packed_loads, g, max_condition, on_singular, time, name):
    """Run the kernel on validated arrays, then the reachability and singularity checks.

    Returns L, Ld, Ldd, J, wrench, parts, forces, singular, leg terms (or None) and the
    1-norm condition numbers of J^T (N,).

    ``euler`` selects the input form (see ``_kernels._load_sample``); ``packed_loads`` is
    :func:`~hexadyn.model.loads.stack_loads` output.
    """
    max_condition = check_max_condition(max_condition)
    n = pose.shape[0]
    lf, lm, lp, lplat = packed_loads
    body = hexapod.moving_body
    has_legs = hexapod.legs is not None
    check_memory(n * _BYTES_PER_SAMPLE[has_legs], f"the inverse dynamics of {n} samples",
                 "stream it in chunks (hexadyn.inverse_dynamics_chunks(hexapod, motion.chunks(n))), "
                 "or lower its sample rate")
    legs = hexapod.legs.as_array() if has_legs else np.zeros((6, 6))
    leg_q = np.empty((3, n if has_legs else 0, 6, 3))
    L, Ld, Ldd, J = np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6, 6))
    wrench = np.empty((3, n, 6))
    parts = np.empty((3, n, 6))
    forces = np.empty((n, 6))
    cond1 = np.empty(n)
    _kernels.inverse_dynamics_batch(
        pose, rate, accel, euler, hexapod.platform_joints, hexapod.base_joints,
        body.mass, body.com, body.inertia, g, lf, lm, lp, lplat, legs, has_legs,
        L, Ld, Ldd, J, wrench, parts, forces, cond1, leg_q,
    )
    check_reachable(hexapod, L, time, pose, jacobian=J, euler=euler, name=name)
    bad, cond = singular_samples(J, cond1, max_condition)
    singular = np.zeros(n, dtype=bool)
    if bad.size:
        if on_singular == "raise":
            raise_singular(bad, cond, n, max_condition, time)
        singular[bad] = True
        forces[bad] = np.nan
        parts[:, bad] = np.nan
    return L, Ld, Ldd, J, wrench, parts, forces, singular, (leg_q if has_legs else None), cond1


def task_space_dynamics(
    hexapod: Hexapod,
    position: ArrayLike,
    rotation: ArrayLike,
    twist: ArrayLike,
    *,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
):
    """Mass matrix and bias wrench in task space: ``J.T @ F = M @ twist_accel + h``.

    Written with twists, not Euler-angle rates, so that it holds at any orientation (no
    gimbal lock): the basis of forward dynamics.

    Parameters
    ----------
    position : array_like, shape (3,) or (N, 3), [m]
        Position of O' in the base frame.
    rotation : array_like, shape (3, 3) or (N, 3, 3)
        Platform-to-base rotation matrices.
    twist : array_like, shape (6,) or (N, 6), [m/s, rad/s]
        Velocity of O' and angular velocity, base components.

    Returns
    -------
    M : ndarray, shape (N, 6, 6)  (or (6, 6) for one sample)
        Task-space mass matrix (platform, payloads and legs), symmetric positive definite.
    h : ndarray, shape (N, 6)  (or (6,))
        Bias wrench: velocity terms, gravity and external loads (the actuator wrench needed
        at zero twist acceleration).
    J : ndarray, shape (N, 6, 6)  (or (6, 6))
        Twist Jacobian; the actuator forces F give the wrench ``J.T @ F``.

    Notes
    -----
    ``M @ e_k`` is the actuator wrench for the unit twist acceleration ``e_k`` at zero twist
    and without gravity or loads; ``h`` the wrench at the given twist and zero acceleration.
    All 7 N evaluations run in one batched kernel call.
    """
    hexapod = as_hexapod(hexapod)
    pos, single = as_batch(position, (3,), "position", dim="length")
    Rm, _ = as_batch(rotation, (3, 3), "rotation")
    tw, _ = as_batch(twist, (6,), "twist")
    n = pos.shape[0]
    if not (Rm.shape[0] == tw.shape[0] == n):
        raise ShapeError(f"position, rotation and twist must have the same N, got {n}, {Rm.shape[0]}, {tw.shape[0]}")
    max_condition = check_max_condition(max_condition)
    g = gravity_vector(gravity)
    # samples [0, n): the bias; [n (k + 1), n (k + 2)): unit acceleration e_k, zero twist
    pose7 = np.tile(np.concatenate([pos, Rm.reshape(n, 9)], axis=1), (7, 1))
    tw7 = np.zeros((7 * n, 6))
    tw7[:n] = tw
    twa7 = np.zeros((7 * n, 6))
    for k in range(6):
        twa7[n * (k + 1):n * (k + 2), k] = 1.0
    lf, lm, lp, lplat = stack_loads(loads, n)
    if lf.shape[1] > 1:  # per-sample loads apply to the bias samples only
        lf = np.concatenate([lf, np.zeros((lf.shape[0], 6 * n, 3))], axis=1)
        lm = np.concatenate([lm, np.zeros((lm.shape[0], 6 * n, 3))], axis=1)
    _, _, _, J, _, parts, forces, _, _, _ = _solve_kernel(
        hexapod, pose7, tw7, twa7, False, (lf, lm, lp, lplat), g, max_condition, "raise", None,
        "position, rotation"
    )
    Jn = J[:n]
    # bias: everything at zero acceleration; mass matrix: inertial part of the unit cases
    W = np.einsum("nji,nj->ni", J, np.where(np.arange(7 * n)[:, None] < n, forces, parts[0]))
    h = W[:n]
    M = W[n:].reshape(6, n, 6).transpose(1, 2, 0)
    M = 0.5 * (M + M.transpose(0, 2, 1))
    return (M[0], h[0], Jn[0]) if single else (M, h, Jn)


def leg_forces(
    hexapod: Hexapod,
    pose: ArrayLike,
    pose_rate: ArrayLike | None = None,
    pose_accel: ArrayLike | None = None,
    *,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
) -> np.ndarray:
    """Leg forces [N] only, for one pose (6,) or a batch (N, 6): the feed-forward call.

    Same physics and checks as :func:`inverse_dynamics` (it raises on singular or
    unreachable poses) without building the full result; rates and accelerations default to
    zero (statics).  One float64 pose (6,) without loads takes a pre-bound compiled call (the
    same computation, the constants bound once per hexapod, gravity and max_condition).
    """
    hexapod = as_hexapod(hexapod)
    if isinstance(loads, (tuple, list)) and not loads:  # one plain pose: pre-bound (None: not clearly fine)
        forces = one_pose_forces(hexapod, pose, pose_rate, pose_accel, gravity, max_condition, gravity_vector,
                                 check_max_condition)
        if forces is not None:
            return forces
    q, qd, qdd = _motion_arrays(pose, pose_rate, pose_accel)
    max_condition = check_max_condition(max_condition)
    forces = _solve(hexapod, q, qd, qdd, loads, gravity_vector(gravity), max_condition, "raise", None,
                    "pose")[6]
    return forces[0] if np.ndim(pose) == 1 else forces
