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
  and ``Q = A_rod |v|`` when retracting; hydraulic power ``p Q``;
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

from .._arrays import as_float, as_limits
from .._arrays import per_leg as _per_leg
from ..errors import ModelError

__all__ = [
    "Friction",
    "HydraulicCylinder",
    "ElectricActuator",
    "ActuatorLimits",
    "Actuator",
    "ActuatorResult",
    "ActuatorSummary",
    "actuator_demand",
]


class _PerLeg:
    """Mixin: validate and freeze per-leg fields; compare arrays in __eq__."""

    _spec: dict = {}

    def __post_init__(self):
        for name, (unit, rules) in self._spec.items():
            object.__setattr__(self, name, _per_leg(type(self).__name__, name, getattr(self, name), unit, **rules))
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
    """

    bore: ArrayLike = 0.05
    rod: ArrayLike = 0.025
    back_pressure: ArrayLike = 0.0
    _spec = {"bore": ("m", dict(positive=True)), "rod": ("m", dict(nonneg=True)), "back_pressure": ("Pa", dict(nonneg=True))}

    def _check(self):
        bad = np.flatnonzero(self.rod >= self.bore)
        if bad.size:
            i = int(bad[0])
            raise ModelError(f"HydraulicCylinder.rod: leg {i + 1} rod {float(self.rod[i])!r} m must be smaller than the bore {float(self.bore[i])!r} m")

    @property
    def cap_area(self) -> np.ndarray:
        """Piston (cap-side) area pi D^2 / 4, (6,) [m^2]."""
        return np.pi * self.bore**2 / 4.0

    @property
    def rod_area(self) -> np.ndarray:
        """Annulus (rod-side) area pi (D^2 - d^2) / 4, (6,) [m^2]."""
        return np.pi * (self.bore**2 - self.rod**2) / 4.0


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
    """

    stroke: tuple | None = None
    force: float | None = None
    speed: float | None = None
    pressure: float | None = None
    flow: float | None = None
    torque: float | None = None
    motor_speed: float | None = None

    def __post_init__(self):
        if self.stroke is not None:
            try:
                rows = as_limits(self.stroke)
            except ModelError as exc:
                raise ModelError(f"ActuatorLimits.stroke: {str(exc).removeprefix('leg_limits: ')}") from None
            object.__setattr__(self, "stroke", tuple(tuple(float(x) for x in row) for row in rows))
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None or f.name == "stroke":
                continue
            value = as_float(value, f"ActuatorLimits.{f.name}", error=ModelError, positive=True)
            object.__setattr__(self, f.name, value)


@dataclass(frozen=True, eq=False)
class Actuator:
    """How the legs are driven: friction, a hydraulic or an electric drive, and ratings.

    Give at most one of ``hydraulic`` and ``electric``.  Mounted on a hexapod with
    :meth:`hexadyn.Hexapod.with_actuator`; every inverse-dynamics result of that hexapod
    then carries :class:`ActuatorResult` as ``result.actuation``.
    """

    friction: Friction | None = None
    hydraulic: HydraulicCylinder | None = None
    electric: ElectricActuator | None = None
    limits: ActuatorLimits | None = None
    name: str = ""

    def __post_init__(self):
        for field_name, cls in (("friction", Friction), ("hydraulic", HydraulicCylinder), ("electric", ElectricActuator), ("limits", ActuatorLimits)):
            value = getattr(self, field_name)
            if value is not None and not isinstance(value, cls):
                raise ModelError(f"Actuator.{field_name}: expected a {cls.__name__}, got {type(value).__name__}")
        if self.hydraulic is not None and self.electric is not None:
            raise ModelError("Actuator: give either hydraulic or electric, not both")

    def __eq__(self, other):
        if not isinstance(other, Actuator):
            return NotImplemented
        return all(getattr(self, f.name) == getattr(other, f.name) for f in fields(self))

    __hash__ = None


@dataclass(frozen=True, eq=False)
class ActuatorResult:
    """What the actuators must deliver over a motion (arrays (N, 6), SI units).

    Attributes
    ----------
    force : actuator force, leg force plus friction [N]
    friction : friction force [N]
    pressure, flow, hydraulic_power : with a hydraulic drive: pressure of the driving side
        [Pa], oil flow drawn [m^3/s], power drawn from the supply [W]; else None
    cap_side : with a hydraulic drive: True where the cap side drives (pushing), bool (N, 6)
    motor_speed, motor_torque, electrical_power : with an electric drive [rad/s, N m, W]
    mechanical_power : actuator force times leg speed [W] (motor shaft power with an
        electric drive)
    """

    time: np.ndarray
    force: np.ndarray
    friction: np.ndarray
    mechanical_power: np.ndarray
    pressure: np.ndarray | None = None
    cap_side: np.ndarray | None = None
    flow: np.ndarray | None = None
    hydraulic_power: np.ndarray | None = None
    motor_speed: np.ndarray | None = None
    motor_torque: np.ndarray | None = None
    electrical_power: np.ndarray | None = None
    limits: ActuatorLimits | None = None
    speed: np.ndarray | None = None

    def columns(self) -> dict[str, np.ndarray]:
        """Table columns with units in the names (pressure in bar, flow in L/min, ...)."""
        out: dict[str, np.ndarray] = {}
        series = [
            ("actuator_force", "N", self.force, 1.0),
            ("friction", "N", self.friction, 1.0),
            ("pressure", "bar", self.pressure, 1e-5),
            ("flow", "L_per_min", self.flow, 6e4),
            ("hydraulic_power", "W", self.hydraulic_power, 1.0),
            ("motor_speed", "rpm", self.motor_speed, 60.0 / (2 * np.pi)),
            ("motor_torque", "N_m", self.motor_torque, 1.0),
            ("mechanical_power", "W", self.mechanical_power, 1.0),
            ("electrical_power", "W", self.electrical_power, 1.0),
        ]
        for stem, unit, data, factor in series:
            if data is not None:
                out.update({f"{stem}_{i + 1}_{unit}": data[:, i] * factor for i in range(6)})
        return out

    def summary(self) -> dict:
        """Per leg peak and RMS values, totals, and margins against the limits.

        See :class:`ActuatorSummary` (this is its result for this one batch of samples).
        """
        acc = ActuatorSummary()
        acc.add(self)
        return acc.as_dict()


class ActuatorSummary:
    """Running peak / RMS statistics of :class:`ActuatorResult` chunks, and margins.

    Margins are ``1 - peak / limit``: positive = headroom, negative = over the limit.
    """

    # (name in the output, attribute of ActuatorResult, unit factor, statistic)
    _SERIES = (
        ("actuator_force_N", "force", 1.0, "absmax"),
        ("friction_N", "friction", 1.0, "absmax"),
        ("mechanical_power_W", "mechanical_power", 1.0, "max"),
        ("pressure_bar", "pressure", 1e-5, "max"),
        ("flow_L_per_min", "flow", 6e4, "max"),
        ("hydraulic_power_W", "hydraulic_power", 1.0, "max"),
        ("motor_torque_N_m", "motor_torque", 1.0, "absmax"),
        ("motor_speed_rpm", "motor_speed", 60.0 / (2.0 * np.pi), "absmax"),
        ("electrical_power_W", "electrical_power", 1.0, "max"),
    )
    _RMS = {"force": "rms_actuator_force_N", "motor_torque": "rms_motor_torque_N_m"}
    # margin name -> (limit attribute, peak key, SI factor from the peak key's unit)
    _MARGINS = {
        "force": ("force", "peak_actuator_force_N", 1.0),
        "speed": ("speed", "peak_speed_m_per_s", 1.0),
        "pressure": ("pressure", "peak_pressure_bar", 1e5),
        "torque": ("torque", "peak_motor_torque_N_m", 1.0),
        "motor_speed": ("motor_speed", "peak_motor_speed_rpm", 2.0 * np.pi / 60.0),
    }

    def __init__(self):
        self.n = 0
        self.peak: dict[str, np.ndarray] = {}
        self.sum_sq: dict[str, np.ndarray] = {}
        self.totals = {"flow": 0.0, "hydraulic_power": 0.0, "electrical_power": 0.0}
        self.has = {"flow": False, "hydraulic_power": False, "electrical_power": False}
        self.limits: ActuatorLimits | None = None

    def add(self, result: ActuatorResult) -> None:
        """Fold in the next chunk of samples."""
        self.n += result.force.shape[0]
        self.limits = result.limits
        for key, attr, factor, stat in self._SERIES:
            data = getattr(result, attr)
            if data is None:
                continue
            x = (np.abs(data) if stat == "absmax" else data).max(axis=0) * factor
            self.peak[key] = np.maximum(self.peak.get(key, np.full(6, -np.inf)), x)
        if result.speed is not None:
            x = np.abs(result.speed).max(axis=0)
            self.peak["speed_m_per_s"] = np.maximum(self.peak.get("speed_m_per_s", np.zeros(6)), x)
        for attr in self._RMS:
            data = getattr(result, attr)
            if data is not None:
                self.sum_sq[attr] = self.sum_sq.get(attr, np.zeros(6)) + (data * data).sum(axis=0)
        for attr in self.totals:
            data = getattr(result, attr)
            if data is not None:
                self.has[attr] = True
                self.totals[attr] = max(self.totals[attr], float(data.sum(axis=1).max()))

    def as_dict(self) -> dict:
        """JSON-ready summary; every key names its unit."""
        lim = self.limits or ActuatorLimits()
        legs = []
        for i in range(6):
            leg: dict = {"leg": i + 1}
            for key, value in self.peak.items():
                leg[f"peak_{key}"] = float(value[i])
            for attr, key in self._RMS.items():
                if attr in self.sum_sq:
                    leg[key] = float(np.sqrt(self.sum_sq[attr][i] / max(self.n, 1)))
            margins = {}
            for name, (limit_attr, key, to_si) in self._MARGINS.items():
                limit = getattr(lim, limit_attr)
                if limit is not None and key in leg:
                    margins[name] = 1.0 - leg[key] * to_si / limit
            leg["margins"] = margins
            legs.append(leg)
        out: dict = {"legs": legs}
        if self.has["flow"]:
            out["supply_pressure_needed_bar"] = float(self.peak["pressure_bar"].max())
            out["supply_flow_needed_L_per_min"] = self.totals["flow"] * 6e4
            out["peak_total_hydraulic_power_W"] = self.totals["hydraulic_power"]
            if lim.flow is not None:
                out["flow_margin"] = 1.0 - self.totals["flow"] / lim.flow
        if self.has["electrical_power"]:
            out["peak_total_electrical_power_W"] = self.totals["electrical_power"]
        over = {k for leg in legs for k, m in leg["margins"].items() if m < 0}
        if out.get("flow_margin", 1.0) < 0:
            over.add("flow")
        out["over_limit"] = sorted(over)
        return out


def actuator_demand(actuator: Actuator, time: np.ndarray, leg_force: np.ndarray, speed: np.ndarray, accel: np.ndarray) -> ActuatorResult:
    """Evaluate the actuator models for leg forces, speeds and accelerations (N, 6), SI."""
    friction = actuator.friction.force(speed) if actuator.friction is not None else np.zeros_like(leg_force)
    force = leg_force + friction
    kw: dict = {}
    mech = force * speed
    hyd = actuator.hydraulic
    if hyd is not None:
        push = force >= 0.0
        A_cap, A_rod, pb = hyd.cap_area, hyd.rod_area, hyd.back_pressure
        pressure = np.where(push, (force + pb * A_rod) / A_cap, (-force + pb * A_cap) / A_rod)
        extending = speed >= 0.0
        flow = np.where(extending, A_cap * speed, -A_rod * speed)
        filling_drives = extending == push
        power = np.where(filling_drives, pressure, pb) * flow
        kw.update(pressure=pressure, cap_side=push, flow=flow, hydraulic_power=power)
    ele = actuator.electric
    if ele is not None:
        k = 2.0 * np.pi * ele.gear_ratio / ele.lead  # motor rad per metre of leg travel
        omega = k * speed
        omega_dot = k * accel
        j_eff = ele.motor_inertia + ele.screw_inertia / ele.gear_ratio**2
        driving = force * speed >= 0.0
        load_torque = np.where(driving, force / (k * ele.efficiency), force * ele.efficiency / k)
        torque = load_torque + j_eff * omega_dot
        mech = torque * omega
        electrical = np.where(mech >= 0.0, mech / ele.motor_efficiency, mech * ele.motor_efficiency)
        kw.update(motor_speed=omega, motor_torque=torque, electrical_power=electrical)
    return ActuatorResult(time=time, force=force, friction=friction, mechanical_power=mech, limits=actuator.limits, speed=speed, **kw)
