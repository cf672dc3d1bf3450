"""Config files: a hexapod, a motion, payloads and loads described in TOML (schema_version 1).

The file is the command line's input (``hexadyn run``, ``hexadyn check``); quantities carry
their units here, at the edge, and leave as SI floats.  Validation is done once, with
pydantic; every problem becomes a :class:`ConfigError` whose message starts with
``FILE: key.path:`` (and the line, where it can be found), so a user can go straight to it.

The format is documented in ``docs/config.md``; :func:`dump_config` writes a file that
:func:`load_config` reads back into an identical model.
"""

from __future__ import annotations

import difflib
import math
import re
import tomllib
import typing
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, ValidationError, ValidationInfo, model_validator

from ..errors import HexadynError

__all__ = ["SCHEMA_VERSION", "Config", "ConfigError", "load_config", "loads_config", "dump_config"]

#: The config format version this hexadyn reads and writes.
SCHEMA_VERSION = 1

_EXAMPLES = {
    "length": "'90 mm'",
    "angle": "'30 deg'",
    "time": "'2 s'",
    "frequency": "'0.5 Hz'",
    "mass": "'4 kg'",
    "inertia": "'44100 kg*mm^2'",
    "force": "'20 N'",
    "moment": "'1.5 N*m'",
    "acceleration": "'9.81 m/s^2'",
    "speed": "'0.2 m/s'",
    "pressure": "'210 bar'",
    "flow": "'20 L/min'",
    "damping": "'50 N*s/m'",
    "angular_speed": "'3000 rpm'",
    "stiffness": "'2e4 N/m'",
    "integral_gain": "'1000 N/(m*s)'",
    "dimensionless": "1e6",
}


class ConfigError(HexadynError, ValueError):
    """A config file is missing, unreadable or invalid.

    ``str(error)`` is one line, ``FILE: key.path: what is wrong``; ``problems`` lists every
    problem found (the message shows the first and counts the rest).
    """

    def __init__(self, message: str, problems: typing.Sequence[str] | None = None):
        self.problems = list(problems) if problems else [message]
        extra = len(self.problems) - 1
        if extra > 0:
            message = f"{message} (and {extra} more problem{'s' if extra > 1 else ''}; run 'hexadyn check' to list them)"
        super().__init__(message)


# -- quantities with units ---------------------------------------------------------------


def _units(info: ValidationInfo) -> dict[str, str]:
    return (info.context or {}).get("units", {})


def _quantity(value: Any, dim: str, units: dict[str, str]) -> float:
    from ..units import to_si

    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ValueError(f"expected a {dim} (a number or a string such as {_EXAMPLES[dim]}), got {_show(value)}")
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            pass
    default = units.get(dim)
    if dim == "dimensionless" and isinstance(value, str):
        raise ValueError(f"expected a plain number, got {value!r}")
    x = to_si(value, dim, default_unit=default) if dim != "dimensionless" else float(value)
    if not math.isfinite(x):
        raise ValueError(f"must be a finite {dim}, got {_show(value)}")
    return x


def _show(value: Any) -> str:
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return f"{type(value).__name__} {value!r}"


def _q(dim: str):
    def validate(value: Any, info: ValidationInfo) -> float:
        return _quantity(value, dim, _units(info))

    return BeforeValidator(validate)


def _vec(dims: tuple[str, ...], what: str):
    def validate(value: Any, info: ValidationInfo) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) != len(dims):
            raise ValueError(f"expected {len(dims)} values ({what}), got {_show(value)}")
        out = []
        for k, (item, dim) in enumerate(zip(value, dims)):
            try:
                out.append(_quantity(item, dim, _units(info)))
            except ValueError as exc:
                raise ValueError(f"[{k}]: {exc}") from None
        return tuple(out)

    return BeforeValidator(validate)


def _mat(rows: int, cols: int, dim: str, what: str):
    def validate(value: Any, info: ValidationInfo) -> tuple[tuple[float, ...], ...]:
        if not isinstance(value, list) or len(value) != rows:
            raise ValueError(f"expected {rows} rows ({what}), got {_show(value)}")
        out = []
        for i, row in enumerate(value):
            if not isinstance(row, list) or len(row) != cols:
                raise ValueError(f"[{i}]: expected {cols} values per row, got {_show(row)}")
            r = []
            for j, item in enumerate(row):
                try:
                    r.append(_quantity(item, dim, _units(info)))
                except ValueError as exc:
                    raise ValueError(f"[{i}][{j}]: {exc}") from None
            out.append(tuple(r))
        return tuple(out)

    return BeforeValidator(validate)


def _per_leg(dim: str):
    """One quantity for every leg, or a list of six (leg 1 first)."""

    def validate(value: Any, info: ValidationInfo):
        if isinstance(value, list):
            return _vec((dim,) * 6, f"one {dim} per leg").func(value, info)
        return _quantity(value, dim, _units(info))

    return BeforeValidator(validate)


def _inertia(value: Any, info: ValidationInfo):
    """3 principal moments (diagonal) or a 3 x 3 tensor."""
    if isinstance(value, list) and len(value) == 3 and not any(isinstance(v, list) for v in value):
        d = _vec(("inertia",) * 3, "Ixx, Iyy, Izz").func(value, info)
        return tuple(tuple(d[i] if i == j else 0.0 for j in range(3)) for i in range(3))
    if isinstance(value, list) and len(value) == 3:
        return _mat(3, 3, "inertia", "a 3 x 3 tensor").func(value, info)
    raise ValueError(f"expected 3 principal moments [Ixx, Iyy, Izz] or a 3 x 3 tensor, got {_show(value)}")


def _gravity(value: Any, info: ValidationInfo):
    if isinstance(value, list):
        return _vec(("acceleration",) * 3, "gx, gy, gz in base components").func(value, info)
    g = _quantity(value, "acceleration", _units(info))
    return (0.0, 0.0, -g)


def _limits(value: Any, info: ValidationInfo):
    if isinstance(value, list) and len(value) == 2 and not any(isinstance(v, list) for v in value):
        return _vec(("length",) * 2, "min, max").func(value, info)
    if isinstance(value, list) and len(value) == 6:
        return _mat(6, 2, "length", "(min, max) per leg").func(value, info)
    raise ValueError(f"expected [min, max] for every leg, or 6 rows [min, max], got {_show(value)}")


def _as_list(value: Any) -> Any:
    return [value] if isinstance(value, dict) else value


Length = Annotated[float, _q("length")]
Angle = Annotated[float, _q("angle")]
Time = Annotated[float, _q("time")]
Frequency = Annotated[float, _q("frequency")]
Mass = Annotated[float, _q("mass")]
Number = Annotated[float, _q("dimensionless")]
Vec3Length = Annotated[tuple[float, float, float], _vec(("length",) * 3, "x, y, z")]
Vec3Force = Annotated[tuple[float, float, float], _vec(("force",) * 3, "fx, fy, fz")]
Vec3Moment = Annotated[tuple[float, float, float], _vec(("moment",) * 3, "mx, my, mz")]
Pose6 = Annotated[
    tuple[float, float, float, float, float, float],
    _vec(("length",) * 3 + ("angle",) * 3, "x, y, z, roll, pitch, yaw"),
]
Joints = Annotated[tuple[tuple[float, float, float], ...], _mat(6, 3, "length", "one [x, y, z] per leg")]
Inertia = Annotated[tuple[tuple[float, float, float], ...], BeforeValidator(_inertia)]
Gravity = Annotated[tuple[float, float, float], BeforeValidator(_gravity)]
Limits = Annotated[tuple[Any, ...], BeforeValidator(_limits)]
Speed = Annotated[float, _q("speed")]
Force = Annotated[float, _q("force")]
Pressure = Annotated[float, _q("pressure")]
Flow = Annotated[float, _q("flow")]
Torque = Annotated[float, _q("moment")]
AngularSpeed = Annotated[float, _q("angular_speed")]
PerLeg = Any  # a float or a tuple of six floats, validated by _per_leg


def _leg(dim: str):
    return Annotated[PerLeg, _per_leg(dim)]


# -- schema ------------------------------------------------------------------------------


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

    @model_validator(mode="after")
    def _known(self):
        from ..units import unit_factor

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
        from ..model import presets

        if self.preset is not None and self.preset not in presets.PRESETS:
            raise ValueError(f"unknown preset {self.preset!r}; valid presets: {', '.join(sorted(presets.PRESETS))}")
        if self.neutral_height is not None and self.neutral_pose is not None:
            raise ValueError("give neutral_height or neutral_pose, not both")
        if self.preset is None:
            missing = [k for k in ("base_joints", "platform_joints", "platform") if getattr(self, k) is None]
            if self.neutral_height is None and self.neutral_pose is None:
                missing.append("neutral_height (or neutral_pose)")
            if self.platform is not None:
                missing += [f"platform.{k}" for k in ("mass", "inertia") if getattr(self.platform, k) is None]
            if missing:
                raise ValueError(f"without a preset, give {', '.join(missing)}")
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
            raise ValueError("give [actuator.hydraulic] or [actuator.electric], not both")
        return self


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

    @model_validator(mode="after")
    def _one_kind(self):
        axes = [k for k in _AXIS_KEYS if getattr(self, k) is not None]
        seen: dict[str, str] = {}
        for k in axes:
            if _AXIS_KEYS[k] in seen:
                raise ValueError(f"{seen[_AXIS_KEYS[k]]} and {k} both set the {_AXIS_KEYS[k]} axis; keep one")
            seen[_AXIS_KEYS[k]] = k
        if self.file is not None:
            if axes:
                raise ValueError(f"give sinusoids ({', '.join(axes)}) or a file, not both")
            if self.duration is not None or self.sample_rate is not None:
                raise ValueError("duration and sample_rate come from the file's time column; remove them")
        else:
            if not axes:
                raise ValueError("give at least one axis (surge, sway, heave, roll, pitch, yaw) or a file of poses")
            missing = [k for k in ("duration", "sample_rate") if getattr(self, k) is None]
            if missing:
                raise ValueError(f"sinusoidal motion needs {' and '.join(missing)}")
            for k in ("units", "smoothing"):
                if getattr(self, k) is not None:
                    raise ValueError(f"{k} is only used with a file of poses")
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
            raise ValueError("give a constant force/moment or a file, not both")
        if self.file is None and self.force is None and self.moment is None:
            raise ValueError("give force and/or moment, or a file of force/moment columns")
        if self.file is None and self.units is not None:
            raise ValueError("units is only used with a file")
        return self


class AnalysisSpec(_Section):
    max_condition: Number = 1e6


_DESIGN_AXES = ("x", "y", "z", "roll", "pitch", "yaw", "surge", "sway", "heave")


class DesignSpec(_Section):
    """Limits and settings of the design analyses (``hexadyn workspace``, ``hexadyn envelope``).

    stroke, speed and force default to ``[actuator.limits]``; stroke then to the hexapod's
    leg_limits.  The joint angles default to 90 deg (no joint points below its mounting
    plane, which also excludes the mirror-image workspace below the base).
    """

    stroke: Limits | None = None
    speed: Speed | None = None
    force: Force | None = None
    base_max_angle: Angle | None = math.pi / 2
    platform_max_angle: Angle | None = math.pi / 2
    clearance: Length = 0.0
    max_condition: Number | None = None
    frequencies: list[Frequency] = [0.1, 0.2, 0.5, 1.0, 2.0, 5.0]
    axes: list[str] = ["x", "y", "z", "roll", "pitch", "yaw"]
    workspace_samples: int = 2**18
    orientation: Annotated[tuple[float, float, float], _vec(("angle",) * 3, "roll, pitch, yaw")] = (0.0, 0.0, 0.0)

    @model_validator(mode="after")
    def _valid(self):
        bad = [a for a in self.axes if a not in _DESIGN_AXES]
        if bad:
            raise ValueError(f"axes: unknown axis {bad[0]!r}; valid: x, y, z, roll, pitch, yaw (or surge, sway, heave)")
        if not self.frequencies or any(not f > 0 for f in self.frequencies):
            raise ValueError(f"frequencies: expected a non-empty list of positive frequencies, got {list(self.frequencies)}")
        if self.workspace_samples < 16:
            raise ValueError(f"workspace_samples: expected at least 16, got {self.workspace_samples}")
        if self.clearance < 0:
            raise ValueError(f"clearance: must be >= 0 m, got {self.clearance}")
        if self.max_condition is not None and not self.max_condition > 1:
            raise ValueError(f"max_condition: must be > 1, got {self.max_condition}")
        return self


class DisturbanceSpec(_Section):
    """A sudden load on the platform, unknown to the controller: acts from start until stop."""

    name: str = ""
    force: Vec3Force | None = None
    moment: Vec3Moment | None = None
    point: Vec3Length = (0.0, 0.0, 0.0)
    frame: Literal["base", "platform"] = "base"
    start: Time = 0.0
    stop: Time | None = None


class ControllerSpec(_Section):
    """Leg-space PID (PIDController); gains one value for all legs or a list of six."""

    kp: _leg("stiffness") = 2.0e4
    kd: _leg("damping") = 300.0
    ki: _leg("integral_gain") = 0.0
    feedforward: Literal["full", "gravity", "none"] = "full"


class ServoSpec(_Section):
    """Servo limits of the simulated actuators (ServoActuator); omitted: ideal."""

    force_limit: _leg("force") | None = None
    speed_limit: _leg("speed") | None = None
    bandwidth: Frequency | None = None


def _sim_forces(value: Any, info: ValidationInfo):
    """leg_forces: "inverse_dynamics", one force for every leg, or a list of six."""
    if isinstance(value, str) and value.strip() == "inverse_dynamics":
        return "inverse_dynamics"
    if isinstance(value, list):
        return _vec(("force",) * 6, "one force per leg").func(value, info)
    try:
        return (_quantity(value, "force", _units(info)),) * 6
    except ValueError as exc:
        raise ValueError(f"expected \"inverse_dynamics\", a force or a list of 6 forces ({exc})") from None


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
    length_noise: Length = 0.0
    velocity_noise: Speed = 0.0
    seed: int | None = 0
    substeps: int = 4
    # forward
    t_span: Annotated[tuple[float, float], _vec(("time",) * 2, "t0, t1")] | None = None
    duration: Time | None = None
    sample_rate: Frequency | None = None
    initial_velocity: Annotated[tuple[float, float, float, float, float, float],
                                _vec(("speed",) * 3 + ("angular_speed",) * 3,
                                     "vx, vy, vz, roll rate, pitch rate, yaw rate")] | None = None
    leg_forces: Annotated[Any, BeforeValidator(_sim_forces)] = None
    leg_forces_file: str | None = None
    units: dict[str, str] | None = None
    interpolation: Literal["cubic", "linear", "previous"] = "cubic"
    method: str = "DOP853"
    rtol: Number = 1e-8
    atol: Number = 1e-10
    max_step: Time | None = None


class ConfigSpec(_Section):
    schema_version: int
    units: UnitsSpec | None = None
    hexapod: HexapodSpec
    payload: Annotated[list[PayloadSpec], BeforeValidator(_as_list)] = []
    legs: LegsSpec | None = None
    actuator: ActuatorSpec | None = None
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
            raise ValueError(f"schema_version {data['schema_version']!r} is not supported; this hexadyn reads schema_version = {SCHEMA_VERSION}")
        return data


# -- the loaded config -------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Config:
    """A validated config: library objects in SI, plus where they came from.

    Attributes
    ----------
    path : Path or None
    hexapod : Hexapod
        Including payloads.
    motion : Motion or None
        None if the file has no ``[motion]`` table.
    loads : tuple of ExternalLoad
    gravity : ndarray, shape (3,), [m/s^2]
    max_condition : float
    spec : ConfigSpec
        The validated file contents (SI floats).
    design : DesignSettings
        The ``[design]`` table.
    simulation : SimulationSettings or None
        The ``[simulation]`` table (``hexadyn simulate``); None if absent.
    """

    path: Path | None
    hexapod: Any
    motion: Any
    loads: tuple
    gravity: np.ndarray
    max_condition: float
    spec: ConfigSpec = field(repr=False)
    design: Any = field(default=None, repr=False)
    simulation: Any = field(default=None, repr=False)

    def describe_motion(self) -> str:
        """One line saying what the motion is."""
        m = self.spec.motion
        if m is None:
            return "none"
        if m.file is not None:
            return f"sampled poses from {m.file} ({self.motion.n_samples} samples, {m.method} spline)"
        parts = []
        for key in _AXIS_KEYS:
            for term in getattr(m, key) or ():
                angular = _AXIS_KEYS[key] in ("roll", "pitch", "yaw")
                amp = f"{np.rad2deg(term.amplitude):.6g} deg" if angular else f"{term.amplitude * 1e3:.6g} mm"
                parts.append(f"{key} {amp} at {term.frequency:.6g} Hz")
        return (f"{' + '.join(parts)}; {m.duration:.6g} s at {m.sample_rate:.6g} Hz "
                f"({self.motion.n_samples} samples)" + (f", fade-in {m.fade_in:.6g} s" if m.fade_in else ""))


def load_config(path: str | PathLike) -> Config:
    """Read, validate and build the config file ``path``.

    Raises
    ------
    ConfigError
        Naming the file, the key (and its line where it can be found) and what is wrong.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{p}: no such file") from None
    except IsADirectoryError:
        raise ConfigError(f"{p}: is a directory, not a config file") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{p}: not a UTF-8 text file ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise ConfigError(f"{p}: cannot read ({exc.strerror})") from None
    return loads_config(text, path=p)


def loads_config(text: str, *, path: str | PathLike | None = None) -> Config:
    """Like :func:`load_config` for TOML ``text``; relative file names resolve against ``path``'s folder."""
    p = Path(path) if path is not None else None
    where = str(p) if p is not None else "<config>"
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc)
        m = re.search(r"\(at line (\d+), column (\d+)\)$", msg)
        if m:
            msg = f"line {m.group(1)}, column {m.group(2)}: TOML syntax error: {msg[: m.start()].strip()}"
        else:
            msg = f"TOML syntax error: {msg}"
        raise ConfigError(f"{where}: {msg}") from None
    if "schema_version" not in data:
        raise ConfigError(f"{where}: schema_version: missing; put 'schema_version = {SCHEMA_VERSION}' at the top of the file")
    lines = text.splitlines()
    raw_units = data.get("units", {})
    try:
        units_spec = UnitsSpec.model_validate(raw_units) if isinstance(raw_units, dict) else None
    except ValidationError as exc:
        raise ConfigError(*_problems(exc, where, lines, prefix=("units",), root=UnitsSpec)) from None
    units = {k: v for k, v in (units_spec or UnitsSpec()) if v is not None}
    try:
        spec = ConfigSpec.model_validate(data, context={"units": units})
    except ValidationError as exc:
        raise ConfigError(*_problems(exc, where, lines)) from None
    base = p.parent if p is not None else Path(".")
    return _build(spec, where, lines, base, units)


def _problems(exc: ValidationError, where: str, lines, prefix=(), root=None):
    out = []
    for err in exc.errors(include_url=False):
        loc = tuple(prefix) + tuple(err["loc"])
        msg = err["msg"]
        for lead in ("Value error, ", "Assertion failed, "):
            if msg.startswith(lead):
                msg = msg[len(lead):]
        if err["type"] == "extra_forbidden":
            valid = _valid_keys(root or ConfigSpec, loc[len(prefix):-1] if root else loc[:-1])
            close = difflib.get_close_matches(str(loc[-1]), valid, n=1)
            hint = f"did you mean {close[0]!r}? " if close else ""
            msg = f"unknown key; {hint}valid keys here: {', '.join(valid)}"
        elif err["type"] == "missing":
            msg = "missing (required)"
        elif err["type"] == "literal_error":
            msg = f"{msg}, got {err.get('input')!r}"
        elif err["type"] in ("string_type", "int_type", "bool_type", "dict_type", "model_type", "list_type", "float_type"):
            msg = f"{msg}, got {_show(err.get('input'))}"
        key = _dotted(loc)
        out.append(_located(where, key, lines, msg))
    return out[0], out


def _dotted(loc) -> str:
    s = ""
    for part in loc:
        if isinstance(part, int):
            s += f"[{part}]"
        else:
            s += ("." if s else "") + str(part)
    return s


def _located(where: str, key: str, lines, msg: str) -> str:
    line = _find_line(lines, key) if key else None
    at = f" (line {line})" if line else ""
    sep = "" if msg.startswith("[") else ": "
    return f"{where}: {key}{at}{sep}{msg}" if key else f"{where}: {msg}"


def _find_line(lines, key: str) -> int | None:
    """Best-effort 1-based line of ``key`` (dotted, list indices stripped) in the TOML text."""
    parts = [re.sub(r"\[\d+\]", "", k) for k in key.split(".")]
    parts = [k for k in parts if k]
    if not parts:
        return None
    table: list[str] = []
    last = parts[-1]
    found = None
    for n, raw in enumerate(lines, 1):
        s = raw.split("#", 1)[0].strip()
        m = re.match(r"^\[\[?\s*([^\]]+?)\s*\]\]?$", s)
        if m:
            table = [t.strip().strip('"') for t in m.group(1).split(".")]
            if table == parts:
                return n
            continue
        m = re.match(r'^"?([A-Za-z0-9_\-.]+)"?\s*=', s)
        if m:
            full = table + [t.strip() for t in m.group(1).split(".")]
            if full == parts:
                return n
            if full[-1] == last and found is None and full[: len(parts) - 1] == parts[:-1][: len(full) - 1]:
                found = n
    if found is None and len(parts) > 1:
        return _find_line(lines, ".".join(parts[:-1]))
    return found


def _valid_keys(model, loc) -> list[str]:
    cls = model
    for part in loc:
        if isinstance(part, int):
            continue
        info = cls.model_fields.get(part)
        if info is None:
            break
        nxt = _model_in(info.annotation)
        if nxt is None:
            break
        cls = nxt
    return list(cls.model_fields)


def _model_in(tp):
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return tp
    for arg in typing.get_args(tp):
        found = _model_in(arg)
        if found is not None:
            return found
    return None


# -- building library objects ------------------------------------------------------------


def _wrap(where, lines, key, exc) -> ConfigError:
    msg = str(exc)
    m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])?): (.*)$", msg, re.S)
    if m and not key.endswith(m.group(1)):
        key, msg = f"{key}.{m.group(1)}", m.group(2)
    return ConfigError(_located(where, key, lines, msg))


def _body(spec, name_default: str, base=None):
    from ..model.rigid_body import RigidBody

    if spec is None:
        return base
    kw = {} if base is None else {"mass": base.mass, "com": base.com, "inertia": base.inertia, "name": base.name}
    if spec.name is not None:
        kw["name"] = spec.name
    kw.setdefault("name", name_default)
    if spec.mass is not None:
        kw["mass"] = spec.mass
    if spec.com is not None:
        kw["com"] = spec.com
    kw.setdefault("com", (0.0, 0.0, 0.0))
    if spec.inertia is not None:
        kw["inertia"] = spec.inertia
    return RigidBody(**kw)


def _build(spec: ConfigSpec, where: str, lines, base: Path, units: dict[str, str]) -> Config:
    import dataclasses

    from ..model import presets
    from ..dynamics.inverse import STANDARD_GRAVITY
    from ..model.hexapod import Hexapod
    from ..model.rigid_body import RigidBody
    from ..model.legs import LegModel
    from ..model.loads import ExternalLoad

    h = spec.hexapod
    try:
        try:
            platform = _body(h.platform, "platform", None if h.preset is None else presets.get(h.preset).platform)
        except HexadynError as exc:
            raise _wrap(where, lines, "hexapod.platform", exc) from None
        if h.preset is not None:
            hexapod = presets.get(h.preset)
            if h.neutral_height is not None:
                hexapod = hexapod.with_neutral_height(h.neutral_height)
            changes: dict[str, Any] = {"platform": platform}
            for key in ("neutral_pose", "base_joints", "platform_joints", "leg_limits", "name"):
                if getattr(h, key) is not None:
                    changes[key] = getattr(h, key)
            hexapod = dataclasses.replace(hexapod, **changes)
        else:
            pose = h.neutral_pose if h.neutral_pose is not None else (0.0, 0.0, h.neutral_height, 0.0, 0.0, 0.0)
            hexapod = Hexapod(
                base_joints=h.base_joints, platform_joints=h.platform_joints, platform=platform,
                neutral_pose=pose, leg_limits=h.leg_limits, name=h.name or "custom",
            )
    except ConfigError:
        raise
    except HexadynError as exc:
        raise _wrap(where, lines, "hexapod", exc) from None
    for k, ps in enumerate(spec.payload):
        key = f"payload[{k}]"
        try:
            if ps.inertia is None:
                body = RigidBody.point_mass(ps.mass, ps.com, name=ps.name)
            else:
                body = RigidBody(mass=ps.mass, com=ps.com, inertia=ps.inertia, name=ps.name)
            hexapod = hexapod.with_payload(body)
        except HexadynError as exc:
            raise _wrap(where, lines, key, exc) from None
    if spec.legs is not None:
        try:
            hexapod = hexapod.with_legs(LegModel(**dict(spec.legs)))
        except HexadynError as exc:
            raise _wrap(where, lines, "legs", _strip_owner(exc, "LegModel")) from None
    if spec.actuator is not None:
        hexapod = hexapod.with_actuator(_build_actuator(spec.actuator, where, lines))
    gravity = np.array(spec.gravity if spec.gravity is not None else (0.0, 0.0, -STANDARD_GRAVITY))
    motion = None
    if spec.motion is not None:
        motion = _build_motion(spec.motion, hexapod, where, lines, base, units)
    loads = []
    for k, ls in enumerate(spec.load):
        key = f"load[{k}]"
        try:
            if ls.file is not None:
                if motion is None:
                    raise ConfigError(_located(where, f"{key}.file", lines, "a load file needs a [motion] to give the sample times"))
                force, moment = _load_file(ls, motion, where, lines, key, base, units)
            else:
                force = ls.force if ls.force is not None else (0.0, 0.0, 0.0)
                moment = ls.moment if ls.moment is not None else (0.0, 0.0, 0.0)
            loads.append(ExternalLoad(force=force, moment=moment, point=ls.point, frame=ls.frame, name=ls.name))
        except ConfigError:
            raise
        except HexadynError as exc:
            raise _wrap(where, lines, key, exc) from None
    return Config(
        path=Path(where) if where != "<config>" else None,
        hexapod=hexapod, motion=motion, loads=tuple(loads), gravity=gravity,
        max_condition=spec.analysis.max_condition, spec=spec,
        design=_build_design(spec.design, hexapod, where, lines),
        simulation=_build_simulation(spec.simulation, spec, hexapod, motion, loads, where, lines, base, units),
    )


def _strip_owner(exc: Exception, owner: str) -> str:
    """'LegModel.piston_mass: leg 3 ...' -> 'piston_mass: leg 3 ...' (the key is the config's)."""
    msg = str(exc)
    return msg[len(owner) + 1:] if msg.startswith(owner + ".") else msg


@dataclass(frozen=True, eq=False)
class DesignSettings:
    """The ``[design]`` table as library objects: what the design analyses take (SI).

    ``limits`` (ActuatorLimits: stroke, speed, force; from ``[design]``, else
    ``[actuator.limits]``), ``joints`` (JointLimits), ``clearance`` [m], ``max_condition``
    (scaled; None: unchecked), ``frequencies`` [Hz] and ``axes`` of the envelope,
    ``workspace_samples``, ``orientation`` (3,) [rad] of the workspace.
    """

    limits: Any
    joints: Any
    clearance: float
    max_condition: float | None
    frequencies: tuple
    axes: tuple
    workspace_samples: int
    orientation: tuple

    def options(self) -> dict:
        """Keyword arguments common to the design analyses: joints, clearance, max_condition."""
        return {"joints": self.joints, "clearance": self.clearance, "max_condition": self.max_condition}


def _build_design(d: DesignSpec, hexapod, where, lines) -> DesignSettings:
    from ..model.actuators import ActuatorLimits
    from ..design import JointLimits

    rated = hexapod.actuator.limits if hexapod.actuator is not None and hexapod.actuator.limits is not None else None
    values = {k: getattr(d, k) if getattr(d, k) is not None else (getattr(rated, k) if rated is not None else None)
              for k in ("stroke", "speed", "force")}
    try:
        limits = ActuatorLimits(**values)
    except HexadynError as exc:
        raise _wrap(where, lines, "design", _strip_owner(exc, "ActuatorLimits")) from None
    try:
        joints = JointLimits(base_max_angle=d.base_max_angle, platform_max_angle=d.platform_max_angle)
    except HexadynError as exc:
        raise _wrap(where, lines, "design", _strip_owner(exc, "JointLimits")) from None
    axes = tuple(_AXIS_KEYS[a] for a in d.axes)
    return DesignSettings(limits=limits, joints=joints, clearance=d.clearance, max_condition=d.max_condition,
                          frequencies=tuple(d.frequencies), axes=axes, workspace_samples=d.workspace_samples,
                          orientation=tuple(d.orientation))


def _build_actuator(a: ActuatorSpec, where, lines):
    from ..model.actuators import Actuator, ActuatorLimits, ElectricActuator, Friction, HydraulicCylinder

    parts = {}
    for key, cls, spec in (("friction", Friction, a.friction), ("hydraulic", HydraulicCylinder, a.hydraulic),
                           ("electric", ElectricActuator, a.electric), ("limits", ActuatorLimits, a.limits)):
        if spec is None:
            continue
        try:
            parts[key] = cls(**dict(spec))
        except HexadynError as exc:
            raise _wrap(where, lines, f"actuator.{key}", _strip_owner(exc, cls.__name__)) from None
    return Actuator(name=a.name, **parts)


def _build_motion(m: MotionSpec, hexapod, where, lines, base: Path, units):
    from ..kinematics.motion import AXES, Motion, Sinusoid

    try:
        if m.file is None:
            comps = {}
            for key in _AXIS_KEYS:
                terms = getattr(m, key)
                if terms:
                    comps[_AXIS_KEYS[key]] = [Sinusoid(t.amplitude, t.frequency, t.phase, t.offset) for t in terms]
            return Motion.sinusoidal(hexapod, comps, duration=m.duration, sample_rate=m.sample_rate, fade_in=m.fade_in)
        dims = {"time": "time", **{a: ("length" if a in ("x", "y", "z") else "angle") for a in AXES}}
        cols = _read_columns(m.file, m.units, dims, where, lines, "motion", base, units)
        missing = [k for k in dims if k not in cols]
        if missing:
            raise ConfigError(_located(where, "motion.file", lines,
                              f"{m.file}: missing column(s) {', '.join(missing)}; expected time, x, y, z, roll, pitch, yaw (or surge, sway, heave) with units"))
        pose = np.column_stack([cols[a] for a in AXES])
        if m.relative:
            pose = pose + hexapod.neutral_pose
        return Motion.from_samples(cols["time"], pose, method=m.method, smoothing=m.smoothing)
    except ConfigError:
        raise
    except HexadynError as exc:
        key = "motion.file" if m.file else "motion"
        raise ConfigError(_located(where, key, lines, f"{m.file + ': ' if m.file else ''}{exc}")) from None


_CSV_ALIASES = {"t": "time", "surge": "x", "sway": "y", "heave": "z"}


def _read_columns(file: str, declared, dims, where, lines, section, base: Path, units):
    """Columns of ``file`` named in ``dims``, converted to SI with their header or declared units."""
    import pandas as pd

    from ..units import split_column, unit_factor

    key = f"{section}.file"
    path = Path(file)
    if not path.is_absolute():
        path = base / path
    try:
        frame = pd.read_csv(path)
    except FileNotFoundError:
        raise ConfigError(_located(where, key, lines, f"{file}: no such file (looked in {path.parent})")) from None
    except Exception as exc:  # pandas raises many kinds; name the file
        raise ConfigError(_located(where, key, lines, f"{file}: cannot read as CSV ({str(exc).splitlines()[0]})")) from None
    declared = dict(declared or {})
    for name in declared:
        canon = _CSV_ALIASES.get(name.lower(), name.lower())
        if canon not in dims:
            raise ConfigError(_located(where, f"{section}.units", lines, f"unknown column {name!r}; valid: {', '.join(dims)}"))
    declared = {_CSV_ALIASES.get(k.lower(), k.lower()): v for k, v in declared.items()}
    out: dict[str, np.ndarray] = {}
    for col in frame.columns:
        name, unit = split_column(str(col))
        canon = _CSV_ALIASES.get(name.lower(), name.lower())
        if canon not in dims:
            name, unit = str(col).strip(), ""
            canon = _CSV_ALIASES.get(name.lower(), name.lower())
            if canon not in dims:
                continue
        if canon in out:
            raise ConfigError(_located(where, key, lines, f"{file}: two columns give {canon}"))
        if canon in declared:
            if unit and unit != declared[canon]:
                raise ConfigError(_located(where, f"{section}.units", lines,
                                  f"{file}: column {col!r} says {unit!r} but units.{canon} = {declared[canon]!r}"))
            unit = declared[canon]
        if not unit:
            raise ConfigError(_located(where, key, lines,
                              f"{file}: column {col!r} has no unit; write e.g. '{canon}_{_SI_HINT[dims[canon]]}' or declare {section}.units.{canon}"))
        try:
            factor = unit_factor(unit, dims[canon])
        except ValueError as exc:
            raise ConfigError(_located(where, key, lines, f"{file}: column {col!r}: {exc}")) from None
        data = pd.to_numeric(frame[col], errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(data))
        if bad.size:
            raise ConfigError(_located(where, key, lines,
                              f"{file}: column {col!r}, data row {int(bad[0]) + 1}: not a finite number ({frame[col].iloc[bad[0]]!r})"))
        out[canon] = data * factor
    return out


_SI_HINT = {"time": "s", "length": "m", "angle": "rad", "force": "N", "moment": "N_m"}


def _load_file(ls: LoadSpec, motion, where, lines, key, base, units):
    names = ("fx", "fy", "fz", "mx", "my", "mz")
    dims = {"time": "time", **{n: ("force" if n[0] == "f" else "moment") for n in names}}
    cols = _read_columns(ls.file, ls.units, dims, where, lines, key, base, units)
    if "time" not in cols:
        raise ConfigError(_located(where, f"{key}.file", lines, f"{ls.file}: needs a time column (e.g. time_s)"))
    if not any(n in cols for n in names):
        raise ConfigError(_located(where, f"{key}.file", lines, f"{ls.file}: no force or moment columns; expected some of fx_N, fy_N, fz_N, mx_N_m, my_N_m, mz_N_m"))
    t = cols["time"]
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise ConfigError(_located(where, f"{key}.file", lines, f"{ls.file}: time column must be strictly increasing, with at least 2 rows"))
    mt = motion.time
    if mt[0] < t[0] - 1e-12 or mt[-1] > t[-1] + 1e-12:
        raise ConfigError(_located(where, f"{key}.file", lines,
                          f"{ls.file}: covers t = {t[0]:.6g}..{t[-1]:.6g} s but the motion runs over {mt[0]:.6g}..{mt[-1]:.6g} s"))
    series = np.column_stack([np.interp(mt, t, cols[n]) if n in cols else np.zeros(mt.size) for n in names])
    return series[:, :3], series[:, 3:]


@dataclass(frozen=True, eq=False)
class SimulationSettings:
    """The ``[simulation]`` table as library objects (SI), for ``hexadyn simulate``.

    ``kind`` is ``"tracking"`` (:func:`hexadyn.simulate_tracking` of the config's motion) or
    ``"forward"`` (:func:`hexadyn.forward_dynamics`).  Tracking: ``controller``
    (PIDController), ``servo`` (ServoActuator), ``disturbances`` (TimedLoad),
    ``length_noise`` [m], ``velocity_noise`` [m/s], ``seed``, ``substeps``.  Forward:
    ``t_span`` (t0, t1) [s], ``sample_rate`` [Hz] (None: the motion's samples),
    ``leg_forces`` ("inverse_dynamics", (6,) or (M, 6) [N]) with ``force_times`` (M,) [s],
    ``interpolation``, ``initial_velocity`` (6,) or None, ``method``, ``rtol``, ``atol``,
    ``max_step``.  Both: ``initial_offset`` (6,) [m, rad] added to the start pose (the
    motion's first pose, else the neutral pose), or None.
    """

    kind: str
    initial_offset: tuple | None = None
    controller: Any = None
    servo: Any = None
    disturbances: tuple = ()
    length_noise: float = 0.0
    velocity_noise: float = 0.0
    seed: int | None = 0
    substeps: int = 4
    t_span: tuple | None = None
    sample_rate: float | None = None
    leg_forces: Any = None
    force_times: Any = None
    interpolation: str = "cubic"
    initial_velocity: tuple | None = None
    method: str = "DOP853"
    rtol: float = 1e-8
    atol: float = 1e-10
    max_step: float = math.inf

    def tracking_options(self) -> dict:
        """Keyword arguments of :func:`hexadyn.simulate_tracking` set by the table (not loads, gravity)."""
        return {"controller": self.controller, "actuator": self.servo, "disturbances": self.disturbances,
                "length_noise": self.length_noise, "velocity_noise": self.velocity_noise, "seed": self.seed,
                "substeps": self.substeps}


def _build_simulation(s: SimulationSpec | None, spec: ConfigSpec, hexapod, motion, loads, where, lines, base, units):
    if s is None:
        return None
    from ..dynamics.control import PIDController, ServoActuator
    from ..model.loads import ExternalLoad
    from ..dynamics.forward import TimedLoad

    def fail(key, msg):
        return ConfigError(_located(where, key, lines, msg))

    other = _FORWARD_KEYS if s.kind == "tracking" else _TRACKING_KEYS
    for key in other:
        if key in s.model_fields_set:
            raise fail(f"simulation.{key}", f"only used with kind = {'forward' if s.kind == 'tracking' else 'tracking'!r}; "
                                            f"this is kind = {s.kind!r}")
    varying = [k for k, ld in enumerate(loads) if ld.samples != 1]
    if varying:
        raise fail(f"load[{varying[0]}].file", "a simulation takes constant loads only; use [[simulation.disturbance]] "
                                              "for a load switched on and off")
    if motion is None and (s.kind == "tracking" or s.leg_forces in (None, "inverse_dynamics") and s.leg_forces_file is None):
        need = "the desired motion" if s.kind == "tracking" else "leg_forces = \"inverse_dynamics\" (the default)"
        raise ConfigError(f"{where}: motion: missing; [simulation] kind = {s.kind!r} needs a [motion] table ({need})")
    if s.kind == "tracking":
        ctl = s.controller or ControllerSpec()
        try:
            controller = PIDController(ctl.kp, ctl.kd, ctl.ki, ctl.feedforward)
        except HexadynError as exc:
            raise _wrap(where, lines, "simulation.controller", _strip_owner(exc, "PIDController")) from None
        sv = s.servo or ServoSpec()
        try:
            servo = ServoActuator(sv.force_limit, sv.speed_limit, sv.bandwidth)
        except HexadynError as exc:
            raise _wrap(where, lines, "simulation.servo", _strip_owner(exc, "ServoActuator")) from None
        for key in ("length_noise", "velocity_noise"):
            if getattr(s, key) < 0:
                raise fail(f"simulation.{key}", f"must be >= 0, got {getattr(s, key)!r}")
        if s.substeps < 1:
            raise fail("simulation.substeps", f"must be >= 1, got {s.substeps}")
        dist = []
        for k, d in enumerate(s.disturbance):
            key = f"simulation.disturbance[{k}]"
            if d.force is None and d.moment is None:
                raise fail(key, "give force and/or moment")
            stop = math.inf if d.stop is None else d.stop
            if not stop > d.start:
                raise fail(f"{key}.stop", f"must come after start ({d.start:.6g} s), got {stop:.6g} s")
            try:
                ld = ExternalLoad(force=d.force or (0.0, 0.0, 0.0), moment=d.moment or (0.0, 0.0, 0.0),
                                  point=d.point, frame=d.frame, name=d.name)
                dist.append(TimedLoad(ld, start=d.start, stop=stop))
            except HexadynError as exc:
                raise _wrap(where, lines, key, exc) from None
        return SimulationSettings(kind="tracking", initial_offset=s.initial_offset, controller=controller, servo=servo,
                                  disturbances=tuple(dist), length_noise=s.length_noise, velocity_noise=s.velocity_noise,
                                  seed=s.seed, substeps=s.substeps)
    # forward
    method = {m.lower(): m for m in _SIM_METHODS}.get(s.method.lower())
    if method is None:
        close = difflib.get_close_matches(s.method, _SIM_METHODS, n=1)
        raise fail("simulation.method", f"unknown integrator {s.method!r}; {f'did you mean {close[0]!r}? ' if close else ''}"
                                        f"valid: {', '.join(_SIM_METHODS)}")
    for key in ("rtol", "atol", "max_step", "sample_rate"):
        v = getattr(s, key)
        if v is not None and not v > 0:
            raise fail(f"simulation.{key}", f"must be > 0, got {v!r}")
    if s.leg_forces is not None and s.leg_forces_file is not None:
        raise fail("simulation.leg_forces", "give leg_forces or leg_forces_file, not both")
    if s.units is not None and s.leg_forces_file is None:
        raise fail("simulation.units", "only used with leg_forces_file")
    if s.t_span is not None and s.duration is not None:
        raise fail("simulation.duration", "give t_span or duration, not both")
    force_times = None
    if s.leg_forces_file is not None:
        dims = {"time": "time", **{f"f{i}": "force" for i in range(1, 7)}}
        key = "simulation.leg_forces_file"
        try:
            cols = _read_columns(s.leg_forces_file, s.units, dims, where, lines, "simulation", base, units)
        except ConfigError as exc:  # _read_columns names the key simulation.file
            m = re.match(rf"^{re.escape(where)}: simulation\.file(?: \(line \d+\))?: (.*)$", str(exc), re.S)
            if m is None:
                raise
            raise fail(key, m.group(1)) from None
        missing = [k for k in dims if k not in cols]
        if missing:
            raise fail(key, f"{s.leg_forces_file}: missing column(s) {', '.join(missing)}; expected time_s, f1_N, ..., f6_N")
        force_times = cols["time"]
        if force_times.size < 2 or np.any(np.diff(force_times) <= 0):
            raise fail(key, f"{s.leg_forces_file}: time column must be strictly increasing, with at least 2 rows")
        forces = np.column_stack([cols[f"f{i}"] for i in range(1, 7)])
        span = (float(force_times[0]), float(force_times[-1]))
    elif s.leg_forces is None or s.leg_forces == "inverse_dynamics":
        forces = "inverse_dynamics"
        span = (float(motion.time[0]), float(motion.time[-1]))
    else:
        forces = np.array(s.leg_forces, dtype=float)
        span = (float(motion.time[0]), float(motion.time[-1])) if motion is not None else None
    if s.t_span is not None:
        t_span = tuple(s.t_span)
        if not t_span[1] > t_span[0]:
            raise fail("simulation.t_span", f"t1 must come after t0, got [{t_span[0]:.6g}, {t_span[1]:.6g}] s")
    elif s.duration is not None:
        if not s.duration > 0:
            raise fail("simulation.duration", f"must be > 0, got {s.duration!r}")
        t_span = ((span or (0.0, 0.0))[0], (span or (0.0, 0.0))[0] + s.duration)
    elif span is not None:
        t_span = span
    else:
        raise fail("simulation", "give duration (or t_span): constant leg forces and no [motion] give no end time")
    if isinstance(forces, str) and (t_span[0] < motion.time[0] - 1e-12 or t_span[1] > motion.time[-1] + 1e-9):
        raise fail("simulation.t_span" if s.t_span is not None else "simulation.duration",
                   f"leg_forces = \"inverse_dynamics\" covers the motion's t = {motion.time[0]:.6g}..{motion.time[-1]:.6g} s, "
                   f"not {t_span[0]:.6g}..{t_span[1]:.6g} s")
    return SimulationSettings(kind="forward", initial_offset=s.initial_offset, t_span=t_span, sample_rate=s.sample_rate,
                              leg_forces=forces, force_times=force_times, interpolation=s.interpolation,
                              initial_velocity=s.initial_velocity, method=method, rtol=s.rtol, atol=s.atol,
                              max_step=math.inf if s.max_step is None else s.max_step)


# -- writing -----------------------------------------------------------------------------


def dump_config(hexapod, *, gravity=None, motion: dict | None = None, loads=(), max_condition: float | None = None) -> str:
    """A schema_version 1 TOML text describing ``hexapod`` exactly (SI numbers).

    Every joint, the neutral pose, the platform and each payload are written out in full
    (not as a preset), with shortest round-trip float reprs, so ``load_config`` gives a hexapod
    equal to ``hexapod``.  ``motion`` (a dict in the ``[motion]`` schema), constant ``loads``
    (ExternalLoad) and ``gravity`` (a (3,) vector [m/s^2]) are added if given.
    """
    import tomli_w

    def floats(a):
        return np.asarray(a, dtype=float).tolist()

    h = hexapod
    doc: dict[str, Any] = {
        "schema_version": SCHEMA_VERSION,
        "units": {"length": "m", "angle": "rad", "mass": "kg", "inertia": "kg*m^2", "time": "s",
                  "frequency": "Hz", "force": "N", "moment": "N*m", "acceleration": "m/s^2",
                  "speed": "m/s", "pressure": "Pa", "flow": "m^3/s", "damping": "N*s/m",
                  "angular_speed": "rad/s"},
    }
    hx: dict[str, Any] = {"name": h.name, "neutral_pose": floats(h.neutral_pose),
                          "base_joints": floats(h.base_joints), "platform_joints": floats(h.platform_joints)}
    if h.leg_limits is not None:
        hx["leg_limits"] = floats(h.leg_limits)
    hx["platform"] = {"name": h.platform.name, "mass": float(h.platform.mass),
                      "com": floats(h.platform.com), "inertia": floats(h.platform.inertia)}
    doc["hexapod"] = hx
    if h.payloads:
        doc["payload"] = [{"name": b.name, "mass": float(b.mass), "com": floats(b.com), "inertia": floats(b.inertia)}
                          for b in h.payloads]
    if h.legs is not None:
        from ..model.legs import _FIELDS

        doc["legs"] = {"name": h.legs.name, **{f: floats(getattr(h.legs, f)) for f in _FIELDS}}
    if h.actuator is not None:
        doc["actuator"] = _dump_actuator(h.actuator, floats)
    if gravity is not None:
        doc["gravity"] = floats(gravity)
    if motion is not None:
        doc["motion"] = motion
    if loads:
        out = []
        for ld in loads:
            if ld.samples != 1:
                raise ValueError(f"dump_config: load {ld.name!r} varies in time; only constant loads can be written")
            out.append({"name": ld.name, "force": floats(ld.force[0]), "moment": floats(ld.moment[0]),
                        "point": floats(ld.point), "frame": ld.frame})
        doc["load"] = out
    if max_condition is not None:
        doc["analysis"] = {"max_condition": float(max_condition)}
    return "# hexadyn config (schema_version 1), written by hexadyn.config.dump_config; SI units\n" + tomli_w.dumps(doc)


def _dump_actuator(act, floats) -> dict:
    import dataclasses

    out: dict[str, Any] = {"name": act.name}
    for key in ("friction", "hydraulic", "electric"):
        part = getattr(act, key)
        if part is not None:
            out[key] = {f.name: floats(getattr(part, f.name)) for f in dataclasses.fields(part)}
    if act.limits is not None:
        out["limits"] = {k: (floats(v) if k == "stroke" else v) for k, v in dataclasses.asdict(act.limits).items() if v is not None}
    return out
