"""Actuator models: friction, hydraulic cylinders, electric linear actuators, and limits.

The inverse dynamics gives each leg's axial force ``F`` (the force of the prismatic joint).
An :class:`Actuator` turns it into what the actuator itself must deliver:

* **friction** (viscous and Coulomb) opposes the leg's motion, so the actuator force is
  ``F_act = F + c v + F_c tanh(v / v_s)`` with ``v = dL/dt`` (the smooth ``tanh`` law
  replaces the discontinuous ``sign(v)``; ``v_s`` is the speed below which Coulomb friction
  fades out);
* a **hydraulic cylinder** (bore D, rod d) needs, when pushing (``F_act >= 0``), the pressure
  ``p = (F_act + p_back A_rod) / A_cap`` on the cap side, and when pulling the pressure
  ``p = (-F_act + p_back A_cap) / A_rod`` on the rod side, with ``A_cap = pi D^2 / 4`` and the
  annulus ``A_rod = pi (D^2 - d^2) / 4``; it draws the oil flow ``Q = A_cap v`` when extending
  and ``Q = A_rod |v|`` when retracting, into the *filling* chamber (cap side extending, rod
  side retracting).  The **hydraulic power** is what the supply (pump) must deliver,
  ``P_hyd = p_fill Q``, with ``p_fill`` the filling chamber's pressure: the driving pressure
  ``p`` when the filling side drives (``F_act`` and ``v`` of the same sign), else the back
  pressure ``p_back`` (the load drives the motion; the driving side is then the outflow
  side, and ``p Q`` would multiply one chamber's pressure by the other's flow).  The
  **mechanical power** ``F_act v`` is a separate quantity (negative where the load does work
  on the actuator); ``P_hyd - F_act v >= 0`` is lost across the valve and to the back pressure;
* an **electric linear actuator** (screw lead l per turn, gear ratio G motor turns per screw
  turn, screw efficiency eta, motor and screw inertia) turns at ``omega_m = 2 pi G v / l``
  and needs the torque ``tau = F_act l / (2 pi G eta) + J_eff domega_m/dt`` when driving the
  load (``F_act v >= 0``), ``tau = F_act l eta / (2 pi G) + J_eff domega_m/dt`` when the load
  drives it back, with ``J_eff = J_motor + J_screw / G^2``; mechanical power ``tau omega_m``,
  electrical power ``P_mech / eta_motor`` when motoring, ``P_mech eta_motor`` when generating.

Every parameter is one value for all legs or one per leg (shape (6,)), in SI units.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_float, as_limits, per_leg_pairs
from .._arrays import per_leg as _per_leg
from ..errors import ArgumentError, ModelError, _plain
from ..units import si

__all__ = [
    "Friction",
    "HydraulicCylinder",
    "ElectricActuator",
    "ActuatorLimits",
    "Actuator",
]


#: The dimension of each unit a per-leg field is declared in (pint Quantities are converted).
_DIM_OF_UNIT = {"m": "length", "N": "force", "N s/m": "damping", "m/s": "speed", "Pa": "pressure",
                "kg m^2": "inertia", "": "dimensionless", "N/m": "stiffness", "kg": "mass"}


class _PerLeg:
    """Mixin: validate and freeze per-leg fields; compare arrays in __eq__."""

    _spec: dict = {}

    def __post_init__(self):
        for name, (unit, rules) in self._spec.items():
            rules = dict(rules)
            value = getattr(self, name)
            if rules.pop("optional", False) and value is None:
                continue
            value = _per_leg(type(self).__name__, name, value, unit, dim=_DIM_OF_UNIT.get(unit), **rules)
            object.__setattr__(self, name, value)
        self._check()

    def _check(self):
        pass

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        return all(np.array_equal(getattr(self, f.name), getattr(other, f.name)) for f in fields(self))

    __hash__ = None


@dataclass(frozen=True, eq=False)
class Friction(_PerLeg):
    """Viscous and Coulomb friction of each leg's prismatic joint.

    Parameters
    ----------
    viscous : float or (6,), [N s/m]
    coulomb : float or (6,), [N]
        Magnitude of the Coulomb (dry) friction force.
    smoothing_speed : float or (6,), [m/s]
        ``v_s`` of the law ``F_c tanh(v / v_s)``; below it Coulomb friction fades smoothly to
        zero at rest, which keeps the force continuous in time.
    """

    viscous: ArrayLike = 0.0
    coulomb: ArrayLike = 0.0
    smoothing_speed: ArrayLike = 1e-3
    _spec = {"viscous": ("N s/m", dict(nonneg=True)), "coulomb": ("N", dict(nonneg=True)), "smoothing_speed": ("m/s", dict(positive=True))}

    def force(self, velocity: np.ndarray) -> np.ndarray:
        """Friction force the actuator must overcome, (N, 6) [N], for leg speeds (N, 6) [m/s]."""
        return self.viscous * velocity + self.coulomb * np.tanh(velocity / self.smoothing_speed)


@dataclass(frozen=True, eq=False)
class HydraulicCylinder(_PerLeg):
    """A double-acting hydraulic cylinder in each leg.

    Parameters
    ----------
    bore : float or (6,), [m]
        Piston diameter D.
    rod : float or (6,), [m]
        Rod diameter d, 0 <= d < D.
    back_pressure : float or (6,), [Pa]
        Pressure on the side that is not driving (return line / tank), >= 0.
    bulk_modulus : float or (6,), [Pa], optional
        Effective bulk modulus beta of the oil (with hose and entrained-air compliance), > 0.
        Given, the oil column is a spring of stiffness :meth:`stiffness` in series with the
        strut (:meth:`Actuator.leg_stiffness`); None (default): incompressible oil.
    dead_volume : float, (cap, rod), or (6, 2) rows of (cap, rod), [m^3]
        Oil volume of each chamber that the piston does not sweep (hoses, valve ports, the
        end clearance), >= 0: one value for both chambers of every leg, one (cap, rod) pair
        for every leg, or one pair per leg.
    stroke : float or (6,), [m], optional
        Piston travel from fully retracted to fully extended.  None (default): on a hexapod
        the stroke is the leg's length range (see :meth:`Actuator.leg_stiffness`).
    """

    bore: ArrayLike = 0.05
    rod: ArrayLike = 0.025
    back_pressure: ArrayLike = 0.0
    bulk_modulus: ArrayLike | None = None
    dead_volume: ArrayLike = 0.0
    stroke: ArrayLike | None = None
    _spec = {
        "bore": ("m", dict(positive=True)),
        "rod": ("m", dict(nonneg=True)),
        "back_pressure": ("Pa", dict(nonneg=True)),
        "bulk_modulus": ("Pa", dict(positive=True, optional=True)),
        "stroke": ("m", dict(positive=True, optional=True)),
    }

    def _check(self):
        bad = np.flatnonzero(self.rod >= self.bore)
        if bad.size:
            i = int(bad[0])
            raise ModelError(f"HydraulicCylinder.rod: leg {i + 1} rod {_plain(self.rod[i])} m must be smaller than the bore {_plain(self.bore[i])} m")
        object.__setattr__(self, "dead_volume", per_leg_pairs("HydraulicCylinder", "dead_volume", self.dead_volume, "m^3", ("cap", "rod")))

    @property
    def cap_area(self) -> np.ndarray:
        """Piston (cap-side) area pi D^2 / 4, (6,) [m^2]."""
        return np.pi * self.bore**2 / 4.0

    @property
    def rod_area(self) -> np.ndarray:
        """Annulus (rod-side) area pi (D^2 - d^2) / 4, (6,) [m^2]."""
        return np.pi * (self.bore**2 - self.rod**2) / 4.0

    def chamber_volumes(self, position: ArrayLike, stroke: ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Oil volumes ``(V_cap, V_rod)`` [m^3] at piston positions [m] from fully retracted.

        ``V_cap = V0_cap + A_cap x`` and ``V_rod = V0_rod + A_rod (stroke - x)``; shapes as
        :meth:`stiffness`.
        """
        x, s = self._position(position, stroke)
        return self.dead_volume[:, 0] + self.cap_area * x, self.dead_volume[:, 1] + self.rod_area * (s - x)

    def stiffness(self, position: ArrayLike, stroke: ArrayLike | None = None) -> np.ndarray:
        """Axial stiffness of the two oil columns [N/m] at a piston position.

        ``k = beta (A_cap^2 / V_cap + A_rod^2 / V_rod)``: both chambers are closed (a blocked
        valve, or a servo valve near null) and each acts as a spring on the piston.

        Parameters
        ----------
        position : float, (6,) or (N, 6), [m]
            Piston travel from fully retracted, ``0 <= x <= stroke``.
        stroke : float or (6,), [m], optional
            Overrides :attr:`stroke` (needed if that is None).

        Returns
        -------
        ndarray, shape (6,) or (N, 6), [N/m]

        Raises
        ------
        ModelError
            Without ``bulk_modulus`` or a stroke, or where a chamber volume would be zero.
        ValueError
            For a position outside ``[0, stroke]``.
        """
        if self.bulk_modulus is None:
            raise ModelError("HydraulicCylinder.bulk_modulus: needed for the oil-column stiffness (Pa); it is None")
        V_cap, V_rod = self.chamber_volumes(position, stroke)
        for name, V in (("cap", V_cap), ("rod", V_rod)):
            if np.any(V <= 0.0):
                raise ModelError(f"HydraulicCylinder.dead_volume: the {name}-side chamber is empty at the end of the "
                                 "stroke (infinite oil stiffness); give a positive dead volume")
        return self.bulk_modulus * (self.cap_area**2 / V_cap + self.rod_area**2 / V_rod)

    def _position(self, position, stroke):
        if stroke is None:
            if self.stroke is None:
                raise ModelError("HydraulicCylinder.stroke: needed for the rod-side volume (m); it is None "
                                 "(on a hexapod the leg length limits give it)")
            s = self.stroke
        else:
            s = _per_leg("HydraulicCylinder", "stroke", stroke, "m", positive=True)
        x = np.asarray(position, dtype=np.float64)
        if x.ndim == 0:
            x = np.full(6, float(x))
        if x.shape[-1:] != (6,) or x.ndim > 2:
            raise ArgumentError(f"position: expected a number, (6,) or (N, 6) [m], got shape {x.shape}")
        tol = 1e-9 * s
        if not np.all(np.isfinite(x)) or np.any(x < -tol) or np.any(x > s + tol):
            bad = np.argwhere(~((x >= -tol) & (x <= s + tol)))[0]
            leg = int(bad[-1])
            raise ArgumentError(f"position: leg {leg + 1} piston position {float(x[tuple(bad)]):.6g} m is outside the stroke "
                             f"[0, {float(s[leg]):.6g}] m")
        return np.clip(x, 0.0, s), s


@dataclass(frozen=True, eq=False)
class ElectricActuator(_PerLeg):
    """An electric linear actuator (motor, optional gearbox, ball or roller screw) per leg.

    Parameters
    ----------
    lead : float or (6,), [m]
        Screw travel per screw revolution.
    gear_ratio : float or (6,)
        Motor revolutions per screw revolution (1 = direct drive), > 0.
    efficiency : float or (6,)
        Mechanical efficiency of screw and gearbox, in (0, 1].
    motor_inertia : float or (6,), [kg m^2]
        Rotor inertia (and anything on the motor shaft).
    screw_inertia : float or (6,), [kg m^2]
        Screw inertia (on the screw shaft; reflected to the motor by 1 / G^2).
    motor_efficiency : float or (6,)
        Electrical-to-mechanical efficiency of the motor and drive, in (0, 1].
    """

    lead: ArrayLike = 0.005
    gear_ratio: ArrayLike = 1.0
    efficiency: ArrayLike = 0.9
    motor_inertia: ArrayLike = 0.0
    screw_inertia: ArrayLike = 0.0
    motor_efficiency: ArrayLike = 1.0
    _spec = {
        "lead": ("m", dict(positive=True)),
        "gear_ratio": ("", dict(positive=True)),
        "efficiency": ("", dict(positive=True, at_most=1.0)),
        "motor_inertia": ("kg m^2", dict(nonneg=True)),
        "screw_inertia": ("kg m^2", dict(nonneg=True)),
        "motor_efficiency": ("", dict(positive=True, at_most=1.0)),
    }


_LIMIT_DIMS = {"force": "force", "speed": "speed", "pressure": "pressure", "flow": "flow", "torque": "moment",
               "motor_speed": "angular_speed", "min_frequency": "frequency", "min_stiffness": "stiffness"}


@dataclass(frozen=True)
class ActuatorLimits:
    """Ratings to check a motion against; None leaves a quantity unchecked.

    Parameters
    ----------
    stroke : (min_length, max_length), or six such rows, [m]
        Leg length range (of the whole leg, joint to joint); the design analyses use it where
        given, else the hexapod's ``leg_limits``.
    force : float, [N]
        Largest actuator force magnitude.
    speed : float, [m/s]
        Largest leg speed magnitude.
    pressure : float, [Pa]
        Largest pressure (supply pressure available).
    flow : float, [m^3/s]
        Largest total oil flow of all six legs (pump and valve capacity).
    torque : float, [N m]
        Largest motor torque magnitude.
    motor_speed : float, [rad/s]
        Largest motor speed magnitude.
    min_frequency, min_stiffness : float, [Hz], [N/m]
        Lowest natural frequency and smallest (length-scaled) stiffness eigenvalue allowed at
        any pose (:mod:`hexadyn.design.stiffness`; the legs need a stiffness).
    """

    stroke: tuple | None = None
    force: float | None = None
    speed: float | None = None
    pressure: float | None = None
    flow: float | None = None
    torque: float | None = None
    motor_speed: float | None = None
    min_frequency: float | None = None
    min_stiffness: float | None = None

    def __post_init__(self):
        if self.stroke is not None:
            try:
                rows = as_limits(si(self.stroke, "length", "ActuatorLimits.stroke"))
            except ModelError as exc:
                raise ModelError(f"ActuatorLimits.stroke: {str(exc).removeprefix('leg_limits: ')}") from None
            object.__setattr__(self, "stroke", tuple(tuple(float(x) for x in row) for row in rows))
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None or f.name == "stroke":
                continue
            value = as_float(value, f"ActuatorLimits.{f.name}", dim=_LIMIT_DIMS[f.name], error=ModelError, positive=True)
            object.__setattr__(self, f.name, value)


@dataclass(frozen=True, eq=False)
class Actuator:
    """How the legs are driven: friction, a hydraulic or an electric drive, ratings, compliance.

    Give at most one of ``hydraulic`` and ``electric``.  Mounted on a hexapod with
    :meth:`hexadyn.Hexapod.with_actuator`; every inverse-dynamics result of that hexapod
    then carries :class:`~hexadyn.dynamics.actuation.ActuatorResult` as ``result.actuation``.

    Parameters
    ----------
    stiffness : float or (6,), [N/m], optional
        The strut's own axial stiffness (screw and nut, structure, the spring of an
        isolation strut), > 0; None (default): a rigid strut.
    damping : float or (6,), [N s/m], optional
        Axial damping of the whole leg, between its joints (in parallel with the spring
        chain), >= 0; None (default): none.

    Notes
    -----
    The leg's compliances act in series (:meth:`leg_stiffness`): the strut and, with a
    ``bulk_modulus``, the oil column of the hydraulic cylinder.  A leg with neither is a pure
    force source (stiffness 0), as in :func:`hexadyn.forward_dynamics`.
    """

    friction: Friction | None = None
    hydraulic: HydraulicCylinder | None = None
    electric: ElectricActuator | None = None
    limits: ActuatorLimits | None = None
    name: str = ""
    stiffness: ArrayLike | None = None
    damping: ArrayLike | None = None

    def __post_init__(self):
        for field_name, cls in (("friction", Friction), ("hydraulic", HydraulicCylinder), ("electric", ElectricActuator), ("limits", ActuatorLimits)):
            value = getattr(self, field_name)
            if value is not None and not isinstance(value, cls):
                raise ModelError(f"Actuator.{field_name}: expected a {cls.__name__}, got {type(value).__name__}")
        if self.hydraulic is not None and self.electric is not None:
            raise ModelError("Actuator: give either hydraulic or electric, not both")
        if self.stiffness is not None:
            object.__setattr__(self, "stiffness", _per_leg("Actuator", "stiffness", self.stiffness, "N/m", positive=True))
        if self.damping is not None:
            object.__setattr__(self, "damping", _per_leg("Actuator", "damping", self.damping, "N s/m", nonneg=True))

    @property
    def compliant(self) -> bool:
        """True if the legs have a stiffness (strut or oil column), else they are force sources."""
        return self.stiffness is not None or (self.hydraulic is not None and self.hydraulic.bulk_modulus is not None)

    @property
    def leg_damping(self) -> np.ndarray:
        """Axial damping of each leg, (6,) [N s/m] (zeros if none is given)."""
        return np.zeros(6) if self.damping is None else np.array(self.damping)

    def leg_stiffness(self, lengths: ArrayLike, leg_limits: ArrayLike | None = None) -> np.ndarray:
        """Axial stiffness of each leg [N/m] at leg lengths [m]: the compliances in series.

        ``1 / k = 1 / k_strut + 1 / k_oil``, each term present only if modelled
        (:attr:`stiffness`; :meth:`HydraulicCylinder.stiffness` with a ``bulk_modulus``);
        zeros if neither is (force-source legs).

        The oil-column term needs the piston's position: the leg is fully retracted at the
        lower end of its length range, so the piston travel is ``x = L - L_min``, and the
        stroke is :attr:`HydraulicCylinder.stroke`, or else ``L_max - L_min``.  The range is
        :attr:`ActuatorLimits.stroke` where given, else ``leg_limits`` (the hexapod's).

        Parameters
        ----------
        lengths : (6,) or (N, 6), [m]
        leg_limits : (2,) or (6, 2), [m], optional
            The hexapod's leg length limits (used when ``limits.stroke`` is not given).

        Returns
        -------
        ndarray, shape as ``lengths``, [N/m]
        """
        L = np.asarray(lengths, dtype=np.float64)
        compliance = np.zeros(L.shape)
        if self.stiffness is not None:
            compliance = compliance + 1.0 / self.stiffness
        hyd = self.hydraulic
        if hyd is not None and hyd.bulk_modulus is not None:
            rng = self.limits.stroke if self.limits is not None and self.limits.stroke is not None else leg_limits
            if rng is None:
                raise ModelError("Actuator.hydraulic: the oil-column stiffness needs the leg's retracted length: give the "
                                 "hexapod leg_limits (or ActuatorLimits.stroke); the lower limit is fully retracted")
            rng = as_limits(rng)
            stroke = hyd.stroke if hyd.stroke is not None else rng[:, 1] - rng[:, 0]
            try:
                compliance = compliance + 1.0 / hyd.stiffness(L - rng[:, 0], stroke)
            except ValueError as exc:
                raise ModelError(f"Actuator.hydraulic.stroke: the leg length puts the piston outside its stroke ({exc})") from None
        if not self.compliant:
            return np.zeros(L.shape)
        return 1.0 / compliance

    def __eq__(self, other):
        if not isinstance(other, Actuator):
            return NotImplemented
        for f in fields(self):
            a, b = getattr(self, f.name), getattr(other, f.name)
            if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
                if a is None or b is None or not np.array_equal(a, b):
                    return False
            elif a != b:
                return False
        return True

    __hash__ = None
