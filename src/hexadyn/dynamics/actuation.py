"""What the actuators must deliver along a motion: force, pressure, flow, torque, power.

:func:`actuator_demand` turns the inverse dynamics' leg forces and speeds into the demand of an
:class:`~hexadyn.Actuator` (friction, hydraulic or electric drive); :class:`ActuatorResult`
holds it per sample and :class:`ActuatorSummary` folds chunks of it into peaks, RMS values and
margins against the ratings.  The definitions (which pressure, which power) are in
docs/theory.md.

May import: ``model``, the boundary helpers and ``errors`` (it is part of ``dynamics``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..model.actuators import Actuator, ActuatorLimits

__all__ = ["ActuatorResult", "ActuatorSummary", "actuator_demand"]


@dataclass(frozen=True, eq=False)
class ActuatorResult:
    """What the actuators must deliver over a motion (arrays (N, 6), SI units).

    Attributes
    ----------
    force : actuator force, leg force plus friction [N]
    friction : friction force [N]
    pressure, flow, hydraulic_power : with a hydraulic drive: pressure of the driving side
        [Pa] (what the supply must reach), oil flow into the filling chamber [m^3/s], and the
        power the supply must deliver ``p_fill Q`` [W] (``p_fill`` = ``pressure`` where
        ``F_act v >= 0``, else the back pressure; see the module docstring); else None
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
        #: time [s] of each total's peak (None until a sample is folded in)
        self.total_times: dict[str, float | None] = dict.fromkeys(self.totals)
        self.has = {"flow": False, "hydraulic_power": False, "electrical_power": False}
        self.limits: ActuatorLimits | None = None

    def add(self, result: ActuatorResult, weights: np.ndarray | None = None) -> None:
        """Fold in the next chunk of samples.

        ``weights`` (N,): each sample's weight in the RMS values (default 1; a time step in s
        for a time average; 0 folds a sample into the peaks only).
        """
        w = np.ones(result.force.shape[0]) if weights is None else np.asarray(weights, dtype=float)
        self.n += float(w.sum())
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
                self.sum_sq[attr] = self.sum_sq.get(attr, np.zeros(6)) + (w[:, None] * data * data).sum(axis=0)
        for attr in self.totals:
            data = getattr(result, attr)
            if data is not None:
                total = data.sum(axis=1)
                k = int(np.argmax(total))
                if self.total_times[attr] is None or total[k] > self.totals[attr]:
                    self.total_times[attr] = float(result.time[k])
                self.totals[attr] = max(self.totals[attr], float(total[k]))
                self.has[attr] = True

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
                    leg[key] = float(np.sqrt(self.sum_sq[attr][i] / (self.n if self.n > 0 else 1.0)))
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
