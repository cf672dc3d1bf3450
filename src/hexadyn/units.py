"""Units at the edges: parse "90 mm", "30 deg", "0.5 Hz" into SI floats (with pint).

The library itself works in SI (m, kg, s, rad, N) and never sees a unit string; config files,
CSV headers and the command line pass their quantities through here.  :func:`read_columns`
reads a CSV table whose headers carry units (``x_mm``, ``t [ms]``) into SI columns, for
``Motion.from_csv`` and the config files' motion, load and leg-force files alike.
"""

from __future__ import annotations

from functools import lru_cache

from os import PathLike
from pathlib import Path

from .errors import ArgumentError

__all__ = ["DIMENSIONS", "to_si", "unit_factor", "split_column", "read_columns", "ColumnError"]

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
        raise ArgumentError(f"unknown dimension {dimension!r}; valid: {', '.join(DIMENSIONS)}")
    ureg = _registry()
    try:
        q = ureg.Quantity(1.0, unit.strip() or "dimensionless")
        return float(q.to(DIMENSIONS[dimension] or "dimensionless").magnitude)
    except pint.DimensionalityError:
        raise ArgumentError(f"unit {unit!r} is not {_a(dimension)} (expected something convertible to {DIMENSIONS[dimension] or '1'})") from None
    except (pint.UndefinedUnitError, AttributeError, TypeError, ValueError, AssertionError, SyntaxError):
        raise ArgumentError(f"unknown unit {unit!r} (expected {_a(dimension)}, e.g. {DIMENSIONS[dimension] or '1'})") from None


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
        raise ArgumentError(f"expected {_a(dimension)}, got the boolean {value!r}")
    if isinstance(value, (int, float)):
        factor = 1.0 if default_unit is None else unit_factor(default_unit, dimension)
        try:
            return float(value) * factor
        except OverflowError:
            raise ArgumentError(f"expected {_a(dimension)}, got an integer of {len(str(value))} digits, "
                                "too large for a float") from None
    if not isinstance(value, str):
        raise ArgumentError(f"expected a number or a string such as '90 mm', got {value!r}")
    ureg = _registry()
    try:
        q = ureg.Quantity(value.strip())
    except (pint.UndefinedUnitError, AttributeError, TypeError, ValueError, AssertionError, SyntaxError, pint.errors.DefinitionSyntaxError):
        raise ArgumentError(f"cannot read {value!r} as {_a(dimension)} (write e.g. '90 mm', '30 deg', '0.5 Hz')") from None
    if isinstance(q, (int, float)):
        return to_si(float(q), dimension, default_unit=default_unit)
    if q.dimensionless and default_unit is not None and str(q.units) == "dimensionless":
        return float(q.magnitude) * unit_factor(default_unit, dimension)
    target = DIMENSIONS[dimension] or "dimensionless"
    try:
        return float(q.to(target).magnitude)
    except pint.DimensionalityError:
        raise ArgumentError(f"{value!r} is not {_a(dimension)} (its unit {q.units:~} has dimension {q.dimensionality}; expected {target})") from None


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


#: How a column header spells each dimension's SI unit (for hints such as 'x_m', 'mx_N_m').
HEADER_SI = {"time": "s", "length": "m", "angle": "rad", "force": "N", "moment": "N_m"}


class ColumnError(ArgumentError):
    """A CSV table cannot be read into SI columns; the message names the file and the column.

    ``about`` says what is at fault: ``"file"`` (the file or a column of it) or ``"units"``
    (the units declared for its columns), so a caller can point at the right key.
    """

    def __init__(self, message: str, about: str = "file"):
        super().__init__(message)
        self.about = about


def read_columns(
    path: str | PathLike,
    dims: dict[str, str],
    *,
    name: str | None = None,
    aliases: dict[str, str] | None = None,
    declared: dict[str, str] | None = None,
    declared_at: str | None = None,
    required: tuple[str, ...] = (),
    expected: str = "",
) -> dict:
    """The columns of a CSV file named in ``dims``, converted to SI by their dimension.

    Each header is split by :func:`split_column` (``"x_mm"``, ``"t [ms]"``); its name,
    lower-cased and mapped through ``aliases``, picks the column (other columns are ignored)
    and its unit is converted to the SI unit of ``dims[name]``.

    Parameters
    ----------
    path : str or path-like
        The CSV file.
    dims : dict
        Column name -> dimension (one of :data:`DIMENSIONS`), e.g. ``{"time": "time", "x": "length"}``.
    name : str, optional
        How messages call the file (default ``str(path)``); if it differs from ``path``, a
        missing file's message says where it was looked for.
    aliases : dict, optional
        Other names of columns (lower case), e.g. ``{"t": "time", "surge": "x"}``.
    declared : dict, optional
        Units of columns whose headers carry none (column name or alias -> unit).
    declared_at : str, optional
        Where ``declared`` is written (e.g. ``"motion.units"``), for the no-unit hint.
    required : tuple of str
        Columns that must be present; ``expected`` says what a complete header looks like.

    Returns
    -------
    dict
        Column name -> ndarray, shape (N,), in SI.

    Raises
    ------
    ColumnError
        The file is missing or not CSV, a column is given twice, has no unit or a unit of the
        wrong dimension, holds a value that is not a finite number, or a required column is
        missing; the message starts with the file's ``name`` and names the column.
    """
    import numpy as np
    import pandas as pd

    path = Path(path)
    name = str(path) if name is None else name
    aliases = aliases or {}

    def canonical(column: str) -> str:
        return aliases.get(column.lower(), column.lower())

    frame = _read_frame(path, name)
    for column in declared or {}:
        if canonical(column) not in dims:
            raise ColumnError(f"unknown column {column!r}; valid: {', '.join(dims)}", "units")
    declared = {canonical(k): v for k, v in (declared or {}).items()}
    headers: dict[str, str] = {}
    out: dict[str, np.ndarray] = {}
    for col in map(str, frame.columns):
        key, unit = split_column(col)
        key = canonical(key)
        if key not in dims:  # a header that is a name only, underscores and all
            key, unit = canonical(col.strip()), ""
            if key not in dims:
                continue
        if key in headers:
            raise ColumnError(f"{name}: columns {headers[key]!r} and {col!r} both give {key}")
        headers[key] = col
        if key in declared:
            if unit and unit != declared[key]:
                raise ColumnError(f"{name}: column {col!r} says {unit!r} but units.{key} = {declared[key]!r}", "units")
            unit = declared[key]
        if not unit:
            hint = f" or declare {declared_at}.{key}" if declared_at else ""
            raise ColumnError(f"{name}: column {col!r} has no unit; write e.g. '{key}_{HEADER_SI.get(dims[key], 'SI')}'{hint}")
        try:
            factor = unit_factor(unit, dims[key])
        except ValueError as exc:
            raise ColumnError(f"{name}: column {col!r}: {exc}") from None
        data = pd.to_numeric(frame[col], errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(data))
        if bad.size:
            raise ColumnError(f"{name}: column {col!r}, data row {int(bad[0]) + 1}: not a finite number ({frame[col].iloc[bad[0]]!r})")
        out[key] = data * factor
    missing = [k for k in required if k not in out]
    if missing:
        raise ColumnError(f"{name}: missing column(s) {', '.join(missing)}; expected {expected}; found {list(map(str, frame.columns))}")
    return out


def _read_frame(path: Path, name: str):
    """The CSV file as a DataFrame; ColumnError naming the file if it is missing or not CSV."""
    import pandas as pd

    try:
        return pd.read_csv(path)
    except FileNotFoundError:
        where = f" (looked in {path.parent})" if name != str(path) else ""
        raise ColumnError(f"{name}: no such file{where}") from None
    except Exception as exc:  # pandas raises many kinds; name the file
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ColumnError(f"{name}: cannot read as CSV ({first})") from None
