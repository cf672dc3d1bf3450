"""What ``hexadyn check`` says about the files that are not configs: sweep files and CSV tables.

A sweep file (TOML with a ``[sweep]`` table) is read by :func:`~hexadyn.io.config.sweep_file.load_sweep`
and described (evaluator, backend, fixed and varied parameters, objectives).  A CSV file is
recognised by its columns as sampled poses (time, x, y, z, roll, pitch, yaw), a load history
(time and some of fx, fy, fz, mx, my, mz) or leg forces (time, f1..f6); each column must hold
finite numbers and the time must increase strictly.  Problems are
:class:`~hexadyn.io.config.ConfigError` naming the file (and column, and data row).
"""

from __future__ import annotations

import tomllib
from pathlib import Path

__all__ = ["file_kind", "describe_sweep", "describe_csv"]

#: Column name (lower case) -> dimension, per kind of CSV file; aliases as in config files.
_POSE = {"x": "length", "y": "length", "z": "length", "roll": "angle", "pitch": "angle", "yaw": "angle"}
_LOAD = {n: ("force" if n[0] == "f" else "moment") for n in ("fx", "fy", "fz", "mx", "my", "mz")}
_LEG_FORCES = {f"f{i}": "force" for i in range(1, 7)}
_ALIASES = {"t": "time", "surge": "x", "sway": "y", "heave": "z"}
_SHOWN_UNIT = {"length": ("mm", 1e3), "angle": ("deg", 57.29577951308232), "force": ("N", 1.0),
               "moment": ("N m", 1.0), "time": ("s", 1.0)}


def file_kind(path: Path) -> str:
    """``"csv"``, ``"sweep"`` (TOML with a [sweep] table and no [hexapod]) or ``"config"``."""
    path = Path(path)
    if path.suffix.lower() == ".csv":
        return "csv"
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError):
        return "config"  # the config loader gives the located message
    return "sweep" if "sweep" in data and "hexapod" not in data else "config"


_SWEEP_UNIT = {**_SHOWN_UNIT, "mass": ("kg", 1.0), "speed": ("m/s", 1.0), "frequency": ("Hz", 1.0)}


def _quantity(v, dim: str) -> str:
    """A sweep parameter's SI value shown in a readable unit (mm, deg, ...)."""
    if isinstance(v, tuple):
        return "[" + ", ".join(_quantity(x, dim) for x in v) + "]"
    if isinstance(v, float):
        unit, f = _SWEEP_UNIT.get(dim, ("", 1.0))
        return f"{v * f:.6g} {unit}".rstrip()
    return str(v)


def describe_sweep(path: Path) -> str:
    """The text ``check`` prints for a sweep file (raises ConfigError on a problem)."""
    from ..io.config.sweep_file import load_sweep

    from ..design.sweep import EVALUATORS

    spec = load_sweep(path)
    known = next((params for fn, params in EVALUATORS.values() if fn is spec.evaluate), {})

    def dim(name: str) -> str:
        return known[name][0] if name in known else ""

    varied = sorted({k for ps in spec.parameters for k in ps})
    out = [f"sweep file: {path}",
           f"  evaluator: {spec.evaluate.__module__}.{spec.evaluate.__name__}",
           f"  backend: {spec.backend}" + (f", {spec.workers} workers" if spec.workers else ""),
           f"  {len(spec.parameters)} parameter sets varying {', '.join(varied) or 'nothing'}"]
    for k in varied:
        values = sorted({ps[k] for ps in spec.parameters if k in ps}, key=repr)
        out.append(f"    {k}: {', '.join(_quantity(v, dim(k)) for v in values)}")
    if spec.fixed:
        out.append("  fixed: " + ", ".join(f"{k} = {_quantity(v, dim(k))}" for k, v in spec.fixed.items()))
    if spec.minimize or spec.maximize:
        out.append("  Pareto front: " + "; ".join(
            part for part in (("minimize " + ", ".join(spec.minimize)) if spec.minimize else "",
                              ("maximize " + ", ".join(spec.maximize)) if spec.maximize else "") if part))
    out.append(f"OK: {path} is a valid sweep file")
    return "\n".join(out)


def _columns(frame) -> dict[str, tuple[str, str]]:
    """Canonical column name -> (header, unit) for the columns a hexadyn CSV file can have."""
    from ..units import split_column

    known = {"time", *_POSE, *_LOAD, *_LEG_FORCES}
    out = {}
    for col in map(str, frame.columns):
        name, unit = split_column(col)
        key = _ALIASES.get(name.lower(), name.lower())
        if key not in known:
            key, unit = _ALIASES.get(col.strip().lower(), col.strip().lower()), ""
        if key in known:
            out[key] = (col, unit)
    return out


def describe_csv(path: Path) -> str:
    """The text ``check`` prints for a CSV file (raises ConfigError on a problem)."""
    import numpy as np
    import pandas as pd

    from ..io.config import ConfigError
    from ..units import ColumnError, _read_frame, unit_factor

    path = Path(path)
    try:
        frame = _read_frame(path, str(path))
    except ColumnError as exc:
        raise ConfigError(str(exc)) from None
    cols = _columns(frame)
    kinds = [(name, dims) for name, dims in (("sampled poses (a [motion] file)", _POSE),
                                             ("leg forces (a [simulation] leg_forces_file)", _LEG_FORCES),
                                             ("a load history (a [[load]] file)", _LOAD)) if any(k in cols for k in dims)]
    if "time" not in cols or not kinds:
        raise ConfigError(f"{path}: not a hexadyn CSV file: expected a time column and pose columns (x, y, z, roll, "
                          f"pitch, yaw), load columns (fx, ..., mz) or leg forces (f1, ..., f6); "
                          f"found {', '.join(map(str, frame.columns))}")
    kind, dims = kinds[0]
    if dims is not _LOAD:
        missing = [k for k in dims if k not in cols]
        if missing:
            raise ConfigError(f"{path}: {kind}: missing column(s) {', '.join(missing)}")
    dims = {"time": "time", **dims}
    out = [f"CSV file: {path}", f"  {kind}: {len(frame)} rows, columns {', '.join(map(str, frame.columns))}"]
    values = {}
    for key in [k for k in dims if k in cols]:
        header, unit = cols[key]
        data = pd.to_numeric(frame[header], errors="coerce").to_numpy(dtype=float)
        bad = np.flatnonzero(~np.isfinite(data))
        if bad.size:
            raise ConfigError(f"{path}: column {header!r}, data row {int(bad[0]) + 1}: not a finite number "
                              f"({frame[header].iloc[bad[0]]!r})")
        if unit:
            try:
                data = data * unit_factor(unit, dims[key])
            except ValueError as exc:
                raise ConfigError(f"{path}: column {header!r}: {exc}") from None
        values[key] = (data, unit)
    t, t_unit = values["time"]
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise ConfigError(f"{path}: column {cols['time'][0]!r}: time must increase strictly, with at least 2 rows")
    no_unit = [cols[k][0] for k, (_, u) in values.items() if not u]
    for key, (data, unit) in values.items():
        if unit:
            shown, f = _SHOWN_UNIT[dims[key]]
            out.append(f"  {key:<6} {data.min() * f:12.6g} .. {data.max() * f:<12.6g} {shown}")
        else:
            out.append(f"  {key:<6} {data.min():12.6g} .. {data.max():<12.6g} (no unit in the header)")
    if t_unit:
        dt = np.diff(t)
        out.append(f"  time step {dt.min():.6g}..{dt.max():.6g} s" if not np.allclose(dt, dt[0]) else
                   f"  uniform time step {dt[0]:.6g} s ({1 / dt[0]:.6g} Hz)")
    if no_unit:
        table = {"sampled poses (a [motion] file)": "[motion.units]"}.get(kind, "the units table of the config that names it")
        out.append(f"  columns without a unit ({', '.join(no_unit)}) take theirs from {table}")
    out.append(f"OK: {path} is a valid CSV file")
    return "\n".join(out)
