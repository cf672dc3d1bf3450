"""The hexapod model: joint geometry, moving mass, neutral pose and leg limits."""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike

from .._kernels import vectorised  # numpy: a neutral-pose check compiles nothing
from .._arrays import as_array, as_float, as_instance, as_limits
from ..errors import ModelError, _plain
from ..units import si, si_pose
from .rigid_body import RigidBody
from .legs import LegModel
from .actuators import Actuator

__all__ = ["Hexapod", "MAX_CONDITION", "as_hexapod", "check_max_condition"]

#: Default largest 2-norm condition number of the leg Jacobian accepted as non-singular.
MAX_CONDITION = 1e6


def check_max_condition(value, name: str = "max_condition", *, optional: bool = False) -> float | None:
    """``value`` as a float > 1 (a condition number is never below 1), or None if ``optional``.

    ``inf`` is allowed (nothing is singular but exact singularities).  Raises
    :class:`~hexadyn.errors.ModelError` naming ``name``.
    """
    if value is None and optional:
        return None
    nan = isinstance(value, float) and value != value  # refused below, as not > 1
    x = math.nan if nan else as_float(value, name, error=ModelError, allow_inf=True)
    if not x > 1.0:
        raise ModelError(f"{name}: must be > 1 (a condition number is at least 1; the default is {MAX_CONDITION:g}), "
                         f"got {_plain(value)}")
    return x

_POSE_NAMES = ("x", "y", "z", "roll", "pitch", "yaw")


@dataclass(frozen=True, eq=False)
class Hexapod:
    """A 6-6 Stewart-Gough platform: an immutable description, no state.

    Leg ``i`` (1-based, as in the paper's Table 1) joins the platform joint ``A_i`` to the base
    joint ``B_i``; row ``i - 1`` of the arrays below belongs to leg ``i``.

    Parameters
    ----------
    base_joints : array_like, shape (6, 3), [m]
        ``b_i``, the base joint centres in the base frame O (origin at the base centroid,
        z up).
    platform_joints : array_like, shape (6, 3), [m]
        ``a_i``, the platform joint centres in the platform frame O'.
    platform : RigidBody
        The platform's own mass, centre of mass (platform frame) and inertia about it.
    neutral_pose : array_like, shape (6,), [m, m, m, rad, rad, rad]
        Home pose (x, y, z, roll, pitch, yaw) about which motions are given; ``z`` is the
        neutral height of O' above O.  Must be non-singular.
    payloads : tuple of RigidBody
        Bodies fixed to the platform (see :meth:`with_payload`).
    leg_limits : array_like, shape (2,) or (6, 2), [m], optional
        ``(min_length, max_length)`` of every leg, or one row per leg.  Poses needing other
        lengths are unreachable.
    legs : LegModel, optional
        Mass properties of the legs (cylinder and piston); None (default) = massless legs,
        as in the paper.  See :meth:`with_legs`.
    actuator : Actuator, optional
        Friction and drive (hydraulic or electric) models and ratings; results then carry the
        actuator's force, pressure, flow, torque and power.  See :meth:`with_actuator`.
    name : str
        Short identifier used in reports.

    Notes
    -----
    Construction validates every field and raises :class:`~hexadyn.errors.ModelError`
    naming the field.  Use :func:`dataclasses.replace` or the ``with_*`` methods to derive
    a modified copy; the arrays are read-only.
    """

    base_joints: np.ndarray
    platform_joints: np.ndarray
    platform: RigidBody
    neutral_pose: np.ndarray
    payloads: tuple[RigidBody, ...] = ()
    leg_limits: np.ndarray | None = None
    legs: LegModel | None = None
    actuator: Actuator | None = None
    name: str = "custom"

    def __post_init__(self):
        b = as_array(self.base_joints, (6, 3), "base_joints", dim="length", error=ModelError)
        a = as_array(self.platform_joints, (6, 3), "platform_joints", dim="length", error=ModelError)
        pose = as_array(si_pose(self.neutral_pose, "neutral_pose"), (6,), "neutral_pose", error=ModelError)
        as_instance(self.platform, "platform", RigidBody, error=ModelError)
        if isinstance(self.payloads, RigidBody) or not isinstance(self.payloads, (tuple, list)):
            as_instance(self.payloads, "payloads", (tuple, list), error=ModelError, hint="a tuple of RigidBody")
        payloads = tuple(self.payloads)
        for k, body in enumerate(payloads):
            as_instance(body, f"payloads[{k}]", RigidBody, error=ModelError)
        _check_distinct(b, "base_joints")
        _check_distinct(a, "platform_joints")
        limits = None if self.leg_limits is None else as_limits(self.leg_limits)
        legs = self.legs
        if legs is not None and not isinstance(legs, LegModel):
            if isinstance(legs, (list, tuple)):
                legs = LegModel.per_leg(legs)
            else:
                as_instance(legs, "legs", LegModel, error=ModelError, hint="or six of them")
        if legs is not None and legs.massless:
            legs = None  # massless legs are the default model; store them one way only
        object.__setattr__(self, "legs", legs)
        if self.actuator is not None:
            as_instance(self.actuator, "actuator", Actuator, error=ModelError)
        for arr in (a, b, pose) + (() if limits is None else (limits,)):
            arr.flags.writeable = False
        object.__setattr__(self, "base_joints", b)
        object.__setattr__(self, "platform_joints", a)
        object.__setattr__(self, "neutral_pose", pose)
        object.__setattr__(self, "payloads", payloads)
        object.__setattr__(self, "leg_limits", limits)
        object.__setattr__(self, "name", str(self.name))
        self._check_neutral()

    def _check_neutral(self) -> None:
        lengths = self.neutral_leg_lengths
        if np.any(lengths <= 1e-9 * self.size):
            leg = int(np.argmin(lengths)) + 1
            raise ModelError(f"neutral_pose: leg {leg} has zero length at the neutral pose")
        J = self.neutral_jacobian
        cond = np.linalg.cond(J)
        if not np.isfinite(cond) or cond > MAX_CONDITION:
            raise ModelError(
                f"neutral_pose: the leg Jacobian is singular there (condition number {cond:.3g} "
                f"> {MAX_CONDITION:.0e}); check the joint positions and the neutral height"
            )
        if self.leg_limits is not None:
            lo, hi = self.leg_limits[:, 0], self.leg_limits[:, 1]
            bad = np.flatnonzero((lengths < lo) | (lengths > hi))
            if bad.size:
                i = int(bad[0])
                raise ModelError(
                    f"leg_limits: leg {i + 1} needs {lengths[i]:.6g} m at the neutral pose, "
                    f"outside its limits [{lo[i]:.6g}, {hi[i]:.6g}] m"
                )

    # -- derived quantities ----------------------------------------------------------------
    @cached_property
    def moving_body(self) -> RigidBody:
        """The platform and all payloads as one rigid body (what the dynamics uses)."""
        if not self.payloads:
            return self.platform
        return self.platform.combine(*self.payloads, name="platform+payloads")

    @property
    def neutral_height(self) -> float:
        """Height of O' above O at the neutral pose [m]."""
        return float(self.neutral_pose[2])

    @cached_property
    def neutral_leg_lengths(self) -> np.ndarray:
        """Leg lengths at the neutral pose, shape (6,) [m]."""
        out = np.empty((1, 6))
        vectorised.lengths_batch(self.neutral_pose[None], self.platform_joints, self.base_joints, out)
        out.flags.writeable = False
        return out[0]

    @cached_property
    def neutral_jacobian(self) -> np.ndarray:
        """Leg Jacobian at the neutral pose, shape (6, 6) (see :func:`hexadyn.jacobian`)."""
        q = self.neutral_pose[None]
        zero = np.zeros_like(q)
        L, J = np.empty((1, 6)), np.empty((1, 6, 6))
        vectorised.kinematics_batch(q, zero, zero, True, self.platform_joints, self.base_joints, L, L.copy(), L.copy(), J)
        J.flags.writeable = False
        return J[0]

    @cached_property
    def size(self) -> float:
        """Characteristic length: the mean distance of the joints from their frame origins [m]."""
        return float(
            0.5 * (np.linalg.norm(self.base_joints, axis=1).mean() + np.linalg.norm(self.platform_joints, axis=1).mean())
        )

    # -- derived copies --------------------------------------------------------------------
    def with_payload(self, body: RigidBody) -> "Hexapod":
        """A copy carrying ``body`` (mass, COM and inertia in the platform frame) as well."""
        as_instance(body, "payload", RigidBody, error=ModelError)
        return dataclasses.replace(self, payloads=(*self.payloads, body))

    def with_neutral_pose(self, pose: ArrayLike) -> "Hexapod":
        """A copy with another neutral pose (x, y, z, roll, pitch, yaw) [m, rad]."""
        return dataclasses.replace(self, neutral_pose=pose)

    def with_neutral_height(self, height: float) -> "Hexapod":
        """A copy whose neutral pose has O' at ``height`` [m] above O."""
        pose = self.neutral_pose.copy()
        pose[2] = as_float(height, "height", dim="length", error=ModelError)
        return dataclasses.replace(self, neutral_pose=pose)

    def with_legs(self, legs: LegModel | None) -> "Hexapod":
        """A copy whose legs have the given mass properties (None: massless legs)."""
        return dataclasses.replace(self, legs=legs)

    def with_actuator(self, actuator: Actuator | None) -> "Hexapod":
        """A copy driven by ``actuator`` (friction, hydraulic or electric drive, ratings)."""
        return dataclasses.replace(self, actuator=actuator)

    def with_leg_limits(self, limits: ArrayLike | None) -> "Hexapod":
        """A copy with leg length limits ``(min, max)`` [m], shape (2,) or (6, 2), or None."""
        return dataclasses.replace(self, leg_limits=limits)

    # -- constructors ----------------------------------------------------------------------
    @classmethod
    def symmetric(
        cls,
        *,
        base_radius: float,
        platform_radius: float,
        base_spacing: float,
        platform_spacing: float,
        neutral_height: float,
        platform: RigidBody,
        base_z: float = 0.0,
        platform_z: float = 0.0,
        leg_limits: ArrayLike | None = None,
        name: str = "symmetric",
    ) -> "Hexapod":
        """A hexapod with three-fold symmetry, numbered like the paper's Table 1.

        Base joints lie in pairs centred at 0, 120 and 240 deg on a circle of
        ``base_radius``, the two joints of a pair ``base_spacing`` [rad] apart; platform
        joints lie in pairs centred at 60, 180 and 300 deg, ``platform_spacing`` apart.  Leg
        ``2k+1`` runs from the base pair at ``120k`` deg to the platform pair at ``60 + 120k``
        deg, leg ``2k+2`` from the base pair at ``120(k+1)`` deg to the same platform pair.
        ``base_z`` and ``platform_z`` [m] offset the joint planes from O and O'.
        """
        base_radius = as_float(base_radius, "base_radius", dim="length", error=ModelError, positive=True)
        platform_radius = as_float(platform_radius, "platform_radius", dim="length", error=ModelError, positive=True)
        base_spacing = as_float(base_spacing, "base_spacing", dim="angle", error=ModelError)
        platform_spacing = as_float(platform_spacing, "platform_spacing", dim="angle", error=ModelError)
        neutral_height = as_float(neutral_height, "neutral_height", dim="length", error=ModelError)
        base_z = as_float(base_z, "base_z", dim="length", error=ModelError)
        platform_z = as_float(platform_z, "platform_z", dim="length", error=ModelError)
        k = np.arange(3)
        beta = np.empty(6)
        alpha = np.empty(6)
        beta[0::2] = np.deg2rad(120.0 * k) + base_spacing / 2
        beta[1::2] = np.deg2rad(120.0 * (k + 1)) - base_spacing / 2
        alpha[0::2] = np.deg2rad(60.0 + 120.0 * k) - platform_spacing / 2
        alpha[1::2] = np.deg2rad(60.0 + 120.0 * k) + platform_spacing / 2
        b = np.column_stack([base_radius * np.cos(beta), base_radius * np.sin(beta), np.full(6, base_z)])
        a = np.column_stack([platform_radius * np.cos(alpha), platform_radius * np.sin(alpha), np.full(6, platform_z)])
        return cls(
            base_joints=b,
            platform_joints=a,
            platform=platform,
            neutral_pose=[0.0, 0.0, neutral_height, 0.0, 0.0, 0.0],
            leg_limits=leg_limits,
            name=name,
        )

    # -- dunder ----------------------------------------------------------------------------
    def __eq__(self, other) -> bool:
        if not isinstance(other, Hexapod):
            return NotImplemented
        same_limits = (self.leg_limits is None and other.leg_limits is None) or (
            self.leg_limits is not None
            and other.leg_limits is not None
            and np.array_equal(self.leg_limits, other.leg_limits)
        )
        return (
            np.array_equal(self.base_joints, other.base_joints)
            and np.array_equal(self.platform_joints, other.platform_joints)
            and np.array_equal(self.neutral_pose, other.neutral_pose)
            and self.platform == other.platform
            and self.payloads == other.payloads
            and same_limits
            and self.legs == other.legs
            and self.actuator == other.actuator
            and self.name == other.name
        )

    __hash__ = None

    def _repr_html_(self) -> str:
        """A table of the joints and masses and a top view, for notebooks."""
        from ._display import hexapod_html

        return hexapod_html(self)

    def __repr__(self) -> str:
        body = self.moving_body
        return (
            f"Hexapod(name={self.name!r}, moving mass={body.mass:.6g} kg, "
            f"neutral height={self.neutral_height:.6g} m, payloads={len(self.payloads)}, "
            f"leg limits={'none' if self.leg_limits is None else 'set'}, "
            f"legs={'massless' if self.legs is None else 'with mass'})"
        )


def _check_distinct(joints: np.ndarray, name: str) -> None:
    scale = max(float(np.max(np.linalg.norm(joints, axis=1))), 1e-3)
    d = np.linalg.norm(joints[:, None, :] - joints[None, :, :], axis=-1)
    d[np.diag_indices(6)] = np.inf
    i, j = np.unravel_index(np.argmin(d), d.shape)
    if d[i, j] <= 1e-9 * scale:
        raise ModelError(f"{name}: joints of legs {min(i, j) + 1} and {max(i, j) + 1} coincide at {joints[i].tolist()} m")


def as_hexapod(value, name: str = "hexapod") -> Hexapod:
    """``value`` if it is a :class:`Hexapod`; else a TypeError-family error naming ``name``."""
    if isinstance(value, Hexapod):
        return value
    return as_instance(value, name, Hexapod, hint="build one with Hexapod(...), Hexapod.symmetric(...) or "
                                                   "hexadyn.presets")
