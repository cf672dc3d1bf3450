"""The config file's schema: one frozen pydantic model per table, unknown keys refused.

Fields are declared with the unit-bearing types of :mod:`.quantities`, so a validated
:class:`ConfigSpec` holds SI floats; cross-field rules (a preset or a full geometry, one
motion kind, one drive) are model validators whose messages name the keys involved.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, field_validator, model_validator

from ..._arrays import MAX_STREAMED_SAMPLES, sample_count
from ...errors import ArgumentError
from ...units import unit_factor
from .quantities import (
    Angle, AngularSpeed, Flow, Force, Frequency, Gravity, Inertia, Joints, Length, Limits, Mass, Number, Pose6,
    Pressure, Speed, Stiffness, Time, Torque, Vec3Force, Vec3Length, Vec3Moment, DeadVolume, _as_list, _leg,
    _sim_forces, _vec, in_range,
)

_COND = dict(gt=1, why="a condition number is at least 1; the default is 1e6")
_POS = dict(gt=0)
_NONNEG = dict(ge=0)

__all__ = ["SCHEMA_VERSION", "ConfigSpec"]

#: The config format version this hexadyn reads and writes.
SCHEMA_VERSION = 1


class _Section(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class UnitsSpec(_Section):
    """Default units of bare numbers, per dimension."""

    length: str | None = None
    angle: str | None = None
    time: str | None = None
    frequency: str | None = None
    mass: str | None = None
    inertia: str | None = None
    force: str | None = None
    moment: str | None = None
    acceleration: str | None = None
    speed: str | None = None
    pressure: str | None = None
    flow: str | None = None
    damping: str | None = None
    angular_speed: str | None = None
    stiffness: str | None = None
    integral_gain: str | None = None
    volume: str | None = None

    @model_validator(mode="after")
    def _known(self):
        for dim, unit in self:
            if unit is not None:
                unit_factor(unit, dim)
        return self


class BodySpec(_Section):
    name: str | None = None
    mass: Mass | None = None
    com: Vec3Length | None = None
    inertia: Inertia | None = None


class PayloadSpec(_Section):
    name: str = ""
    mass: Mass
    com: Vec3Length = (0.0, 0.0, 0.0)
    inertia: Inertia | None = None


class HexapodSpec(_Section):
    preset: str | None = None
    name: str | None = None
    neutral_height: Length | None = None
    neutral_pose: Pose6 | None = None
    base_joints: Joints | None = None
    platform_joints: Joints | None = None
    platform: BodySpec | None = None
    leg_limits: Limits | None = None

    @model_validator(mode="after")
    def _complete(self):
        from ...model import presets

        if self.preset is not None and self.preset not in presets.PRESETS:
            raise ArgumentError(f"unknown preset {self.preset!r}; valid presets: {', '.join(sorted(presets.PRESETS))}")
        if self.neutral_height is not None and self.neutral_pose is not None:
            raise ArgumentError("give neutral_height or neutral_pose, not both")
        if self.preset is None:
            missing = [k for k in ("base_joints", "platform_joints", "platform") if getattr(self, k) is None]
            if self.neutral_height is None and self.neutral_pose is None:
                missing.append("neutral_height (or neutral_pose)")
            if self.platform is not None:
                missing += [f"platform.{k}" for k in ("mass", "inertia") if getattr(self.platform, k) is None]
            if missing:
                raise ArgumentError(f"without a preset, give {', '.join(missing)}")
        return self


class LegsSpec(_Section):
    """Leg mass properties (LegModel); each a value for all legs or a list of six."""

    name: str = ""
    cylinder_mass: _leg("mass") = 0.0
    cylinder_com: _leg("length") = 0.0
    cylinder_inertia: _leg("inertia") = 0.0
    piston_mass: _leg("mass") = 0.0
    piston_com: _leg("length") = 0.0
    piston_inertia: _leg("inertia") = 0.0


class FrictionSpec(_Section):
    viscous: _leg("damping") = 0.0
    coulomb: _leg("force") = 0.0
    smoothing_speed: _leg("speed") = 1e-3


class HydraulicSpec(_Section):
    bore: _leg("length")
    rod: _leg("length")
    back_pressure: _leg("pressure") = 0.0


class ElectricSpec(_Section):
    lead: _leg("length")
    gear_ratio: _leg("dimensionless") = 1.0
    efficiency: _leg("dimensionless") = 0.9
    motor_inertia: _leg("inertia") = 0.0
    screw_inertia: _leg("inertia") = 0.0
    motor_efficiency: _leg("dimensionless") = 1.0


class RatingsSpec(_Section):
    stroke: Limits | None = None
    force: Force | None = None
    speed: Speed | None = None
    pressure: Pressure | None = None
    flow: Flow | None = None
    torque: Torque | None = None
    motor_speed: AngularSpeed | None = None


class ActuatorSpec(_Section):
    name: str = ""
    friction: FrictionSpec | None = None
    hydraulic: HydraulicSpec | None = None
    electric: ElectricSpec | None = None
    limits: RatingsSpec | None = None

    @model_validator(mode="after")
    def _one_drive(self):
        if self.hydraulic is not None and self.electric is not None:
            raise ArgumentError("give [actuator.hydraulic] or [actuator.electric], not both")
        return self


class StiffnessSpec(_Section):
    """Leg compliance and damping, and the modal design limits (``hexadyn modes``, the envelope).

    ``leg_stiffness`` and ``leg_damping`` are the strut's (Actuator.stiffness, .damping);
    ``bulk_modulus``, ``dead_volume`` and ``cylinder_stroke`` give the oil column of
    ``[actuator.hydraulic]`` (in series with the strut).
    """

    leg_stiffness: _leg("stiffness") | None = None
    leg_damping: _leg("damping") | None = None
    bulk_modulus: _leg("pressure") | None = None
    dead_volume: DeadVolume | None = None
    cylinder_stroke: _leg("length") | None = None
    geometric: bool = True
    min_frequency: Frequency | None = None
    min_stiffness: Stiffness | None = None


class LinearTerm(_Section):
    amplitude: Length
    frequency: Frequency
    phase: Angle = 0.0
    offset: Length = 0.0


class AngularTerm(_Section):
    amplitude: Angle
    frequency: Frequency
    phase: Angle = 0.0
    offset: Angle = 0.0


LinearTerms = Annotated[list[LinearTerm], BeforeValidator(_as_list)]
AngularTerms = Annotated[list[AngularTerm], BeforeValidator(_as_list)]

_AXIS_KEYS = {"x": "x", "surge": "x", "y": "y", "sway": "y", "z": "z", "heave": "z",
              "roll": "roll", "pitch": "pitch", "yaw": "yaw"}


class MotionSpec(_Section):
    # sinusoids
    duration: Time | None = None
    sample_rate: Frequency | None = None
    fade_in: Time = 0.0
    x: LinearTerms | None = None
    y: LinearTerms | None = None
    z: LinearTerms | None = None
    surge: LinearTerms | None = None
    sway: LinearTerms | None = None
    heave: LinearTerms | None = None
    roll: AngularTerms | None = None
    pitch: AngularTerms | None = None
    yaw: AngularTerms | None = None
    # sampled poses
    file: str | None = None
    units: dict[str, str] | None = None
    method: Literal["quintic", "cubic", "smoothing"] = "quintic"
    smoothing: Number | None = None
    relative: bool = False

    @field_validator("duration", "sample_rate")
    @classmethod
    def _positive(cls, v, info):
        if v is not None and not v > 0:
            unit = "s" if info.field_name == "duration" else "Hz"
            raise ArgumentError(f"must be > 0 {unit}, got {v:g} {unit}")
        return v

    @field_validator("fade_in")
    @classmethod
    def _not_negative(cls, v):
        if not v >= 0:
            raise ArgumentError(f"must be >= 0 s, got {v:g} s")
        return v

    @model_validator(mode="after")
    def _one_kind(self):
        axes = [k for k in _AXIS_KEYS if getattr(self, k) is not None]
        seen: dict[str, str] = {}
        for k in axes:
            if _AXIS_KEYS[k] in seen:
                raise ArgumentError(f"{seen[_AXIS_KEYS[k]]} and {k} both set the {_AXIS_KEYS[k]} axis; keep one")
            seen[_AXIS_KEYS[k]] = k
        if self.file is not None:
            if axes:
                raise ArgumentError(f"give sinusoids ({', '.join(axes)}) or a file, not both")
            if self.duration is not None or self.sample_rate is not None:
                raise ArgumentError("duration and sample_rate come from the file's time column; remove them")
        else:
            if not axes:
                raise ArgumentError("give at least one axis (surge, sway, heave, roll, pitch, yaw) or a file of poses")
            missing = [k for k in ("duration", "sample_rate") if getattr(self, k) is None]
            if missing:
                raise ArgumentError(f"sinusoidal motion needs {' and '.join(missing)}")
            for k in ("units", "smoothing"):
                if getattr(self, k) is not None:
                    raise ArgumentError(f"{k} is only used with a file of poses")
            # refused here, before anything runs: more samples than a stream may have (the memory
            # of a whole motion is checked where one is built, see build._build_motion)
            sample_count(self.duration, self.sample_rate, names=("motion.duration", "motion.sample_rate"),
                         hint="lower motion.sample_rate or motion.duration (hexadyn streams at most 1e9 samples "
                              "in one run, about 20 minutes of computing: more is most likely a slip of unit)",
                         max_samples=MAX_STREAMED_SAMPLES)
        return self


class LoadSpec(_Section):
    name: str = ""
    force: Vec3Force | None = None
    moment: Vec3Moment | None = None
    point: Vec3Length = (0.0, 0.0, 0.0)
    frame: Literal["base", "platform"] = "base"
    file: str | None = None
    units: dict[str, str] | None = None

    @model_validator(mode="after")
    def _one_kind(self):
        if self.file is not None and (self.force is not None or self.moment is not None):
            raise ArgumentError("give a constant force/moment or a file, not both")
        if self.file is None and self.force is None and self.moment is None:
            raise ArgumentError("give force and/or moment, or a file of force/moment columns")
        if self.file is None and self.units is not None:
            raise ArgumentError("units is only used with a file")
        return self


class AnalysisSpec(_Section):
    max_condition: Annotated[Number, in_range(**_COND)] = 1e6

    @field_validator("max_condition")
    @classmethod
    def _above_one(cls, v):
        if not v > 1:
            raise ArgumentError(f"must be > 1 (every condition number is >= 1), got {v:g}")
        return v


_DESIGN_AXES = ("x", "y", "z", "roll", "pitch", "yaw", "surge", "sway", "heave")


class DesignSpec(_Section):
    """Limits and settings of the design analyses (``hexadyn workspace``, ``hexadyn envelope``).

    stroke, speed and force default to ``[actuator.limits]``; stroke then to the hexapod's
    leg_limits.  The joint angles default to 90 deg (no joint points below its mounting
    plane, which also excludes the mirror-image workspace below the base).
    """

    stroke: Limits | None = None
    speed: Annotated[Speed, in_range(gt=0, unit="m/s")] | None = None
    force: Annotated[Force, in_range(gt=0, unit="N")] | None = None
    base_max_angle: Annotated[Angle, in_range(gt=0, le=math.pi, unit="rad")] | None = math.pi / 2
    platform_max_angle: Annotated[Angle, in_range(gt=0, le=math.pi, unit="rad")] | None = math.pi / 2
    clearance: Annotated[Length, in_range(ge=0, unit="m")] = 0.0
    max_condition: Annotated[Number, in_range(**_COND)] | None = None
    frequencies: list[Annotated[Frequency, in_range(gt=0, unit="Hz")]] = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0]
    axes: list[str] = ["x", "y", "z", "roll", "pitch", "yaw"]
    workspace_samples: Annotated[int, in_range(ge=16, why="samples of the workspace estimate")] = 2**18
    orientation: Annotated[tuple[float, float, float], _vec(("angle",) * 3, "roll, pitch, yaw")] = (0.0, 0.0, 0.0)

    @model_validator(mode="after")
    def _valid(self):
        bad = [a for a in self.axes if a not in _DESIGN_AXES]
        if bad:
            raise ArgumentError(f"axes: unknown axis {bad[0]!r}; valid: x, y, z, roll, pitch, yaw (or surge, sway, heave)")
        if not self.frequencies or any(not f > 0 for f in self.frequencies):
            raise ArgumentError(f"frequencies: expected a non-empty list of positive frequencies, got {list(self.frequencies)}")
        if self.workspace_samples < 16:
            raise ArgumentError(f"workspace_samples: expected at least 16, got {self.workspace_samples}")
        if self.clearance < 0:
            raise ArgumentError(f"clearance: must be >= 0 m, got {self.clearance}")
        if self.max_condition is not None and not self.max_condition > 1:
            raise ArgumentError(f"max_condition: must be > 1, got {self.max_condition}")
        return self


class DisturbanceSpec(_Section):
    """A sudden load on the platform, unknown to the controller: acts from start until stop."""

    name: str = ""
    force: Vec3Force | None = None
    moment: Vec3Moment | None = None
    point: Vec3Length = (0.0, 0.0, 0.0)
    frame: Literal["base", "platform"] = "base"
    start: Annotated[Time, in_range(ge=0, unit="s")] = 0.0
    stop: Annotated[Time, in_range(ge=0, unit="s")] | None = None


class ControllerSpec(_Section):
    """Leg-space PID (PIDController); gains one value for all legs or a list of six."""

    kp: Annotated[_leg("stiffness"), in_range(ge=0, unit="N/m")] = 2.0e4
    kd: Annotated[_leg("damping"), in_range(ge=0, unit="N s/m")] = 300.0
    ki: Annotated[_leg("integral_gain"), in_range(ge=0, unit="N/(m s)")] = 0.0
    feedforward: Literal["full", "gravity", "none"] = "full"


class ServoSpec(_Section):
    """Servo limits of the simulated actuators (ServoActuator); omitted: ideal."""

    force_limit: Annotated[_leg("force"), in_range(gt=0, unit="N")] | None = None
    speed_limit: Annotated[_leg("speed"), in_range(gt=0, unit="m/s")] | None = None
    bandwidth: Annotated[Frequency, in_range(gt=0, unit="Hz")] | None = None


_SIM_METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
_TRACKING_KEYS = ("controller", "servo", "disturbance", "length_noise", "velocity_noise", "seed", "substeps")
_FORWARD_KEYS = ("t_span", "duration", "sample_rate", "initial_velocity", "leg_forces", "leg_forces_file", "units",
                 "interpolation", "method", "rtol", "atol", "max_step")


class SimulationSpec(_Section):
    """The ``[simulation]`` table of ``hexadyn simulate`` (see docs/config.md)."""

    kind: Literal["tracking", "forward"]
    initial_offset: Pose6 | None = None
    # tracking
    controller: ControllerSpec | None = None
    servo: ServoSpec | None = None
    disturbance: Annotated[list[DisturbanceSpec], BeforeValidator(_as_list)] = []
    length_noise: Annotated[Length, in_range(ge=0, unit="m")] = 0.0
    velocity_noise: Annotated[Speed, in_range(ge=0, unit="m/s")] = 0.0
    seed: Annotated[int, in_range(ge=0)] | None = 0
    substeps: Annotated[int, in_range(ge=1)] = 4
    # forward
    t_span: Annotated[tuple[float, float], _vec(("time",) * 2, "t0, t1")] | None = None
    duration: Annotated[Time, in_range(gt=0, unit="s")] | None = None
    sample_rate: Annotated[Frequency, in_range(gt=0, unit="Hz")] | None = None
    initial_velocity: Annotated[tuple[float, float, float, float, float, float],
                                _vec(("speed",) * 3 + ("angular_speed",) * 3,
                                     "vx, vy, vz, roll rate, pitch rate, yaw rate")] | None = None
    leg_forces: Annotated[Any, BeforeValidator(_sim_forces)] = None
    leg_forces_file: str | None = None
    units: dict[str, str] | None = None
    interpolation: Literal["cubic", "linear", "previous"] = "cubic"
    method: str = "DOP853"
    rtol: Annotated[Number, in_range(gt=0)] = 1e-8
    atol: Annotated[Number, in_range(gt=0)] = 1e-10
    max_step: Annotated[Time, in_range(gt=0, unit="s")] | None = None

    @model_validator(mode="after")
    def _size(self):
        if self.kind == "forward" and self.sample_rate is not None:
            span = self.duration if self.duration is not None else (
                self.t_span[1] - self.t_span[0] if self.t_span is not None else None)
            if span is not None and span > 0:
                sample_count(span, self.sample_rate, bytes_per_sample=8 * 64,
                             names=("simulation.duration", "simulation.sample_rate"),
                             hint="lower simulation.sample_rate or the simulated time")
        return self


class ConfigSpec(_Section):
    schema_version: int
    units: UnitsSpec | None = None
    hexapod: HexapodSpec
    payload: Annotated[list[PayloadSpec], BeforeValidator(_as_list)] = []
    legs: LegsSpec | None = None
    actuator: ActuatorSpec | None = None
    stiffness: StiffnessSpec | None = None
    gravity: Gravity | None = None
    motion: MotionSpec | None = None
    load: Annotated[list[LoadSpec], BeforeValidator(_as_list)] = []
    analysis: AnalysisSpec = AnalysisSpec()
    design: DesignSpec = DesignSpec()
    simulation: SimulationSpec | None = None

    @model_validator(mode="before")
    @classmethod
    def _version(cls, data):
        if isinstance(data, dict) and "schema_version" in data and data["schema_version"] != SCHEMA_VERSION:
            raise ArgumentError(f"schema_version {data['schema_version']!r} is not supported; this hexadyn reads schema_version = {SCHEMA_VERSION}")
        return data
