"""Units at the edges: parse "90 mm", "30 deg", "0.5 Hz" into SI floats (with pint).

The library itself works in SI (m, kg, s, rad, N) and never sees a unit string; config files,
CSV headers and the command line pass their quantities through here.  :func:`read_columns`
reads a CSV table whose headers carry units (``x_mm``, ``t [ms]``) into SI columns, for
``Motion.from_csv`` and the config files' motion, load and leg-force files alike.
"""

from __future__ import annotations

import sys
from functools import lru_cache

from os import PathLike
from pathlib import Path

from .errors import ArgumentError, optional_import

__all__ = ["DIMENSIONS", "si", "si_pose", "to_si", "unit_factor", "split_column", "read_columns", "ColumnError"]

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
    "angular_acceleration": "rad / s**2",
    "stiffness": "N / m",
    "volume": "m**3",
    "integral_gain": "N / (m * s)",
    "dimensionless": "",
}


def _a(word: str) -> str:
    """'a length', 'an angle', 'an ExternalLoad'."""
    return ("an " if word[:1].lower() in "aeiou" else "a ") + word


@lru_cache(maxsize=1)
def _registry():
    pint = optional_import("pint", "a quantity with a unit ('90 mm')")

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
    pint = optional_import("pint", "a quantity with a unit ('90 mm')")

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


def _is_quantity(value) -> bool:
    """True if ``value`` is a pint Quantity (never imports pint: without it, nothing is one)."""
    pint = sys.modules.get("pint")
    return pint is not None and isinstance(value, pint.Quantity)


def _holds_quantity(value) -> bool:
    if _is_quantity(value):
        return True
    return isinstance(value, (list, tuple)) and any(_holds_quantity(v) for v in value)


def si(value, dimension: str, name: str, *, error: type[Exception] | None = None):
    """``value`` in SI: a pint Quantity (scalar or array) converted to :data:`DIMENSIONS`'s unit.

    Anything that is not a Quantity (a number, a list or an array of numbers) is returned
    unchanged: plain numbers are SI.  A list or tuple that holds Quantities is converted item
    by item (its plain numbers are SI), so no unit is ever stripped silently.

    Parameters
    ----------
    value : object
        A Quantity, a list/tuple that may hold Quantities, or anything else.
    dimension : str
        One of :data:`DIMENSIONS` (``"length"``, ``"force"``, ...).
    name : str
        The argument, for messages (``"RigidBody.com"``).
    error : exception class, optional
        What to raise (default :class:`~hexadyn.errors.ModelError`, a ValueError).

    Returns
    -------
    object
        ``value`` itself, or its SI magnitude: a float or an ndarray of floats.

    Raises
    ------
    ModelError (or ``error``)
        If the Quantity's unit is not of ``dimension``; the message names the argument, its
        unit and the expected dimension.

    Examples
    --------
    >>> si(2.0, "length", "x")
    2.0
    """
    if dimension not in DIMENSIONS:
        raise ArgumentError(f"unknown dimension {dimension!r}; valid: {', '.join(DIMENSIONS)}")
    if isinstance(value, (list, tuple)) and _holds_quantity(value):
        return [si(v, dimension, f"{name}[{k}]", error=error) for k, v in enumerate(value)]
    if not _is_quantity(value):
        return value
    import numpy as np
    import pint

    if error is None:
        from .errors import ModelError as error
    target = DIMENSIONS[dimension] or "dimensionless"
    try:
        magnitude = value.to(target).magnitude
    except pint.DimensionalityError:
        raise error(
            f"{name}: unit {value.units:~} (dimension {value.dimensionality}) is not {_a(dimension)}; "
            f"expected something convertible to {target}"
        ) from None
    if np.ndim(magnitude) == 0:
        return float(magnitude)
    return np.asarray(magnitude, dtype=float)


#: Dimensions of the six pose items (x, y, z, roll, pitch, yaw), of their rates and accelerations.
POSE_DIMS = {
    "pose": ("length",) * 3 + ("angle",) * 3,
    "rate": ("speed",) * 3 + ("angular_speed",) * 3,
    "accel": ("acceleration",) * 3 + ("angular_acceleration",) * 3,
}


def si_pose(value, name: str, kind: str = "pose", *, error: type[Exception] | None = None):
    """A pose (6,) or poses (N, 6) in SI: items that are pint Quantities converted by position.

    A pose mixes lengths and angles, so one Quantity cannot carry it: give the six items as
    Quantities (``[Q(0, "mm"), Q(0, "mm"), Q(250, "mm"), Q(0, "deg"), ...]``; plain numbers are
    SI), or rows of such items.  A single Quantity is refused, with a message saying how to
    write it.  ``kind``:
    ``"pose"``, ``"rate"`` or ``"accel"`` (:data:`POSE_DIMS`).  Anything without Quantities
    is returned unchanged.
    """
    dims = POSE_DIMS[kind]
    if _is_quantity(value):
        if error is None:
            from .errors import ModelError as error
        raise error(
            f"{name}: a pose mixes lengths and angles, so one Quantity (unit {value.units:~}) cannot "
            "carry it; give the six items (x, y, z, roll, pitch, yaw) as Quantities or SI numbers"
        )
    if not (isinstance(value, (list, tuple)) and _holds_quantity(value)):
        return value
    if len(value) == 6 and not any(isinstance(v, (list, tuple)) for v in value) and not any(
        _is_quantity(v) and getattr(v, "ndim", 0) > 0 for v in value
    ):
        return [si(v, d, f"{name}[{j}]", error=error) for j, (v, d) in enumerate(zip(value, dims))]
    return [si_pose(row, f"{name}[{k}]", kind, error=error) for k, row in enumerate(value)]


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
    pint = optional_import("pint", "a quantity with a unit ('90 mm')")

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

    pd = optional_import("pandas", "reading a CSV file")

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
    pd = optional_import("pandas", "reading a CSV file")

    try:
        return pd.read_csv(path)
    except FileNotFoundError:
        where = f" (looked in {path.parent})" if name != str(path) else ""
        raise ColumnError(f"{name}: no such file{where}") from None
    except Exception as exc:  # pandas raises many kinds; name the file
        first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise ColumnError(f"{name}: cannot read as CSV ({first})") from None
