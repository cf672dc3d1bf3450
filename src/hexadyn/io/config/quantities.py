"""Quantities with units: pydantic validators that turn '90 mm', 30 or ['1 N', 0, 0] into SI.

A bare number is taken in the file's ``[units]`` default for its dimension (passed in the
validation context), else in SI; a string carries its own unit.  The annotated types here
(``Length``, ``Pose6``, ``Inertia``, ...) are what the schema's fields are declared with.
"""

from __future__ import annotations

import math
from typing import Annotated, Any

from pydantic import AfterValidator, BeforeValidator, ValidationInfo

from ...errors import ArgumentError
from ...units import _a, to_si
from .errors import _show

#: An example of each dimension, for messages.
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
    "volume": "'20 cm^3'",
    "integral_gain": "'1000 N/(m*s)'",
    "dimensionless": "1e6",
}


def _units(info: ValidationInfo) -> dict[str, str]:
    """The file's default units (dimension -> unit), from the validation context."""
    return (info.context or {}).get("units", {})


def _quantity(value: Any, dim: str, units: dict[str, str]) -> float:
    """A number (in ``units[dim]``, else SI) or a string with a unit, as a finite SI float."""
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise ArgumentError(f"expected {_a(dim)} (a number or a string such as {_EXAMPLES[dim]}), got {_show(value)}")
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            pass
    default = units.get(dim)
    if dim == "dimensionless" and isinstance(value, str):
        raise ArgumentError(f"expected a plain number, got {value!r}")
    try:
        x = to_si(value, dim, default_unit=default) if dim != "dimensionless" else float(value)
    except OverflowError:
        raise ArgumentError(f"expected a {dim}, got an integer of {len(str(value))} digits, too large for a float") from None
    if not math.isfinite(x):
        raise ArgumentError(f"must be a finite {dim}, got {_show(value)}")
    return x


def _q(dim: str):
    def validate(value: Any, info: ValidationInfo) -> float:
        return _quantity(value, dim, _units(info))

    return BeforeValidator(validate)


def _vec(dims: tuple[str, ...], what: str):
    def validate(value: Any, info: ValidationInfo) -> tuple[float, ...]:
        if not isinstance(value, list) or len(value) != len(dims):
            raise ArgumentError(f"expected {len(dims)} values ({what}), got {_show(value)}")
        out = []
        for k, (item, dim) in enumerate(zip(value, dims)):
            try:
                out.append(_quantity(item, dim, _units(info)))
            except ValueError as exc:
                raise ArgumentError(f"[{k}]: {exc}") from None
        return tuple(out)

    return BeforeValidator(validate)


def _mat(rows: int, cols: int, dim: str, what: str):
    def validate(value: Any, info: ValidationInfo) -> tuple[tuple[float, ...], ...]:
        if not isinstance(value, list) or len(value) != rows:
            raise ArgumentError(f"expected {rows} rows ({what}), got {_show(value)}")
        out = []
        for i, row in enumerate(value):
            if not isinstance(row, list) or len(row) != cols:
                raise ArgumentError(f"[{i}]: expected {cols} values per row, got {_show(row)}")
            r = []
            for j, item in enumerate(row):
                try:
                    r.append(_quantity(item, dim, _units(info)))
                except ValueError as exc:
                    raise ArgumentError(f"[{i}][{j}]: {exc}") from None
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
    raise ArgumentError(f"expected 3 principal moments [Ixx, Iyy, Izz] or a 3 x 3 tensor, got {_show(value)}")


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
    raise ArgumentError(f"expected [min, max] for every leg, or 6 rows [min, max], got {_show(value)}")


def _dead_volume(value: Any, info: ValidationInfo):
    """One volume for both chambers of every leg, a [cap, rod] pair, or 6 such pairs."""
    if isinstance(value, list) and len(value) == 2 and not any(isinstance(v, list) for v in value):
        return _vec(("volume",) * 2, "cap, rod").func(value, info)
    if isinstance(value, list) and len(value) == 6:
        return _mat(6, 2, "volume", "(cap, rod) per leg").func(value, info)
    if isinstance(value, list):
        raise ArgumentError(f"expected one volume, [cap, rod], or 6 rows [cap, rod], got {_show(value)}")
    return _quantity(value, "volume", _units(info))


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
Stiffness = Annotated[float, _q("stiffness")]
DeadVolume = Annotated[Any, BeforeValidator(_dead_volume)]
PerLeg = Any  # a float or a tuple of six floats, validated by _per_leg


def in_range(*, gt: float | None = None, ge: float | None = None, le: float | None = None,
             unit: str = "", why: str = ""):
    """An AfterValidator refusing SI values (a float, or every item of a tuple) out of range.

    The message says the rule in SI (``unit``), the value, and ``why`` the rule holds; pydantic
    puts the key in front of it.
    """
    u = f" {unit}" if unit else ""

    def check(value):
        if value is None:
            return value
        items = value if isinstance(value, (tuple, list)) else (value,)
        for k, x in enumerate(items):
            at = f"[{k}] " if len(items) > 1 else ""
            rule = None
            if gt is not None and not x > gt:
                rule = f"> {gt:g}{u}"
            elif ge is not None and not x >= ge:
                rule = f">= {ge:g}{u}"
            elif le is not None and not x <= le:
                rule = f"<= {le:g}{u}"
            if rule is not None:
                raise ArgumentError(f"{at}must be {rule}{f' ({why})' if why else ''}, got {x:g}{u}")
        return value

    return AfterValidator(check)


def _leg(dim: str):
    return Annotated[PerLeg, _per_leg(dim)]


def _sim_forces(value: Any, info: ValidationInfo):
    """leg_forces: "inverse_dynamics", one force for every leg, or a list of six."""
    if isinstance(value, str) and value.strip() == "inverse_dynamics":
        return "inverse_dynamics"
    if isinstance(value, list):
        return _vec(("force",) * 6, "one force per leg").func(value, info)
    try:
        return (_quantity(value, "force", _units(info)),) * 6
    except ValueError as exc:
        raise ArgumentError(f"expected \"inverse_dynamics\", a force or a list of 6 forces ({exc})") from None
