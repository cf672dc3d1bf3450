"""Units at the edges: parse "90 mm", "30 deg", "0.5 Hz" into SI floats (with pint).

The library itself works in SI (m, kg, s, rad, N) and never sees a unit string; config files,
CSV headers and the command line pass their quantities through here.
"""

from __future__ import annotations

from functools import lru_cache

__all__ = ["DIMENSIONS", "to_si", "unit_factor", "split_column"]

#: hexadyn's physical dimensions and the SI unit each is converted to.
DIMENSIONS: dict[str, str] = {
    "length": "m",
    "angle": "rad",
    "time": "s",
    "frequency": "Hz",
    "mass": "kg",
    "inertia": "kg * m**2",
    "force": "N",
    "moment": "N * m",
    "acceleration": "m / s**2",
    "speed": "m / s",
    "pressure": "Pa",
    "flow": "m**3 / s",
    "damping": "N * s / m",
    "angular_speed": "rad / s",
    "stiffness": "N / m",
    "integral_gain": "N / (m * s)",
    "dimensionless": "",
}


def _a(word: str) -> str:
    """'a length', 'an angle'."""
    return ("an " if word[:1] in "aeiou" else "a ") + word


@lru_cache(maxsize=1)
def _registry():
    import pint

    return pint.UnitRegistry()


@lru_cache(maxsize=256)
def unit_factor(unit: str, dimension: str) -> float:
    """Factor that converts a value in ``unit`` to hexadyn's SI unit of ``dimension``.

    Raises
    ------
    ValueError
        If ``unit`` is unknown, or of another dimension (``"kg"`` for a length); the message
        says which dimension was expected.
    """
    import pint

    if dimension not in DIMENSIONS:
        raise ValueError(f"unknown dimension {dimension!r}; valid: {', '.join(DIMENSIONS)}")
    ureg = _registry()
    try:
        q = ureg.Quantity(1.0, unit.strip() or "dimensionless")
        return float(q.to(DIMENSIONS[dimension] or "dimensionless").magnitude)
    except pint.DimensionalityError:
        raise ValueError(f"unit {unit!r} is not {_a(dimension)} (expected something convertible to {DIMENSIONS[dimension] or '1'})") from None
    except (pint.UndefinedUnitError, AttributeError, TypeError, ValueError, AssertionError, SyntaxError):
        raise ValueError(f"unknown unit {unit!r} (expected {_a(dimension)}, e.g. {DIMENSIONS[dimension] or '1'})") from None


def to_si(value: float | int | str, dimension: str, *, default_unit: str | None = None) -> float:
    """Convert a number or a string with a unit to an SI float of ``dimension``.

    Parameters
    ----------
    value : float, int or str
        A bare number (taken in ``default_unit``, or in SI if that is None) or a string such as
        ``"90 mm"``, ``"30 deg"``, ``"0.5 Hz"``, ``"44100 kg*mm^2"``.
    dimension : str
        One of :data:`DIMENSIONS`.
    default_unit : str, optional
        Unit of a bare number.

    Examples
    --------
    >>> to_si("90 mm", "length")
    0.09
    >>> round(to_si("30 deg", "angle"), 6)
    0.523599
    """
    import pint

    if isinstance(value, bool):
        raise ValueError(f"expected {_a(dimension)}, got the boolean {value!r}")
    if isinstance(value, (int, float)):
        factor = 1.0 if default_unit is None else unit_factor(default_unit, dimension)
        return float(value) * factor
    if not isinstance(value, str):
        raise ValueError(f"expected a number or a string such as '90 mm', got {value!r}")
    ureg = _registry()
    try:
        q = ureg.Quantity(value.strip())
    except (pint.UndefinedUnitError, AttributeError, TypeError, ValueError, AssertionError, SyntaxError, pint.errors.DefinitionSyntaxError):
        raise ValueError(f"cannot read {value!r} as {_a(dimension)} (write e.g. '90 mm', '30 deg', '0.5 Hz')") from None
    if isinstance(q, (int, float)):
        return to_si(float(q), dimension, default_unit=default_unit)
    if q.dimensionless and default_unit is not None and str(q.units) == "dimensionless":
        return float(q.magnitude) * unit_factor(default_unit, dimension)
    target = DIMENSIONS[dimension] or "dimensionless"
    try:
        return float(q.to(target).magnitude)
    except pint.DimensionalityError:
        raise ValueError(f"{value!r} is not {_a(dimension)} (its unit {q.units:~} has dimension {q.dimensionality}; expected {target})") from None


def split_column(header: str) -> tuple[str, str]:
    """Split a column header into its name and unit.

    ``"x_mm"`` -> ("x", "mm"); ``"t [ms]"`` -> ("t", "ms"); ``"speed_m_per_s"`` ->
    ("speed", "m/s"); ``"mx_N_m"`` -> ("mx", "N*m"); ``"x"`` -> ("x", "").
    """
    h = header.strip()
    if h.endswith("]") and "[" in h:
        name, unit = h[:-1].split("[", 1)
        return name.strip(), unit.strip()
    if "_" in h:
        name, unit = h.split("_", 1)
        return name.strip(), unit.strip().replace("_per_", "/").replace("_", "*")
    return h, ""
