"""Sweep files: the ``[sweep]`` table of ``hexadyn sweep`` read into a :class:`SweepSpec`.

A sweep file (TOML, ``schema_version = 1``; see docs/design.md) names an evaluator of
:mod:`hexadyn.design.sweep`, the backend, fixed parameters and a grid or list of cases
(quantities with units, converted to SI here), and the Pareto objectives.  Problems are
:class:`~.errors.ConfigError` naming the file, the key and its line.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Callable
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path

from ...errors import ArgumentError
from ...design.sweep import _GEOMETRY, BACKENDS, EVALUATORS, expand
from ...units import _a, to_si
from .errors import ConfigError, _located
from .schema import SCHEMA_VERSION

__all__ = ["SweepSpec", "load_sweep"]


@dataclass(frozen=True)
class SweepSpec:
    """A sweep file, read by :func:`load_sweep`: what to evaluate over which parameter sets.

    Attributes
    ----------
    evaluate : callable
    parameters : list of dict
        The varied parameter sets (SI), written to the table.
    fixed : dict
        Parameters common to every set (SI), not written to the table.
    backend : str
    workers : int or None
    minimize, maximize : list of str
        Objectives of the Pareto front (table columns).
    path : Path or None
    """

    evaluate: Callable
    parameters: list
    fixed: dict
    backend: str = "process"
    workers: int | None = None
    minimize: list = field(default_factory=list)
    maximize: list = field(default_factory=list)
    path: Path | None = None


_SWEEP_KEYS = ("evaluate", "backend", "workers", "fixed", "grid", "case", "pareto")


def load_sweep(path: str | PathLike) -> SweepSpec:
    """Read a sweep file (TOML, ``schema_version = 1``, a ``[sweep]`` table; see docs/design.md).

    Raises :class:`~hexadyn.io.config.ConfigError` naming the file, the key and its line.
    """
    p = Path(path)
    data, lines = _read_toml(p)
    where = str(p)

    def fail(key: str, msg: str):
        raise ConfigError(_located(where, key, lines, msg))

    s = _sweep_table(data, fail)
    name = s.get("evaluate", "symmetric")
    if name not in EVALUATORS:
        fail("sweep.evaluate", f"unknown evaluator {name!r}; valid: {', '.join(EVALUATORS)}")
    evaluate, known = EVALUATORS[name]
    backend = s.get("backend", "process")
    if backend not in BACKENDS:
        fail("sweep.backend", f"expected one of {', '.join(BACKENDS)}, got {backend!r}")
    workers = s.get("workers")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        fail("sweep.workers", f"expected a positive integer, got {workers!r}")
    fixed, parameters = _parameter_sets(s, known, fail)
    if name == "symmetric":
        varied = {k for ps in parameters for k in ps}
        missing = [k for k in _GEOMETRY if known[k][1] is None and k not in varied and k not in fixed]
        if missing:
            fail("sweep", f"missing parameter(s) {', '.join(missing)} (in [sweep.fixed] or [sweep.grid])")
    objectives = _objectives(s.get("pareto", {}), fail)
    return SweepSpec(evaluate=evaluate, parameters=parameters, fixed=fixed, backend=backend, workers=workers,
                     minimize=objectives["minimize"], maximize=objectives["maximize"], path=p)


def _read_toml(p: Path) -> tuple[dict, list[str]]:
    """The parsed TOML of ``p`` and its lines (for locating keys)."""
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{p}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError(f"{p}: cannot read ({exc})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(f"{p}: TOML syntax error: {exc}") from None
    return data, text.splitlines()


def _sweep_table(data: dict, fail) -> dict:
    """The ``[sweep]`` table, after checking the version and the keys."""
    if data.get("schema_version") != SCHEMA_VERSION:
        fail("schema_version", f"expected schema_version = {SCHEMA_VERSION}, got {data.get('schema_version')!r}")
    extra = sorted(set(data) - {"schema_version", "sweep"})
    if extra:
        fail(extra[0], "unknown table or key; a sweep file has schema_version and [sweep]")
    s = data.get("sweep")
    if not isinstance(s, dict):
        fail("sweep", "missing; give a [sweep] table")
    for k in s:
        if k not in _SWEEP_KEYS:
            fail(f"sweep.{k}", f"unknown key; valid keys here: {', '.join(_SWEEP_KEYS)}")
    return s


def _parameter_sets(s: dict, known: dict, fail) -> tuple[dict, list[dict]]:
    """(fixed, parameter sets) of ``[sweep.fixed]`` and ``[sweep.grid]`` or ``[[sweep.case]]``, in SI.

    ``known`` is the evaluator's parameter table (name -> (dimension, default, description)).
    """

    def value(key: str, name: str, v):
        if name not in known:
            fail(key, f"unknown parameter; valid: {', '.join(known)}")
        dim = known[name][0]
        try:
            return _convert(v, dim)
        except ValueError as exc:
            fail(key, str(exc))

    fixed_raw = s.get("fixed", {})
    if not isinstance(fixed_raw, dict):
        fail("sweep.fixed", "expected a table of parameter = value")
    fixed = {k: value(f"sweep.fixed.{k}", k, v) for k, v in fixed_raw.items()}
    grid, cases = s.get("grid"), s.get("case")
    if (grid is None) == (cases is None):
        fail("sweep", "give [sweep.grid] (lists of values, all combinations) or [[sweep.case]] (one table per set), one of them")
    if grid is not None:
        if not isinstance(grid, dict) or not grid:
            fail("sweep.grid", "expected a table of parameter = [values]")
        g = {}
        for k, v in grid.items():
            if not isinstance(v, list) or not v:
                fail(f"sweep.grid.{k}", f"expected a non-empty list of values, got {v!r}")
            g[k] = [value(f"sweep.grid.{k}[{i}]", k, item) for i, item in enumerate(v)]
        parameters = expand(g)
    else:
        if not isinstance(cases, list) or not all(isinstance(c, dict) for c in cases):
            fail("sweep.case", "expected [[sweep.case]] tables")
        parameters = [{k: value(f"sweep.case[{i}].{k}", k, v) for k, v in c.items()} for i, c in enumerate(cases)]
    both = sorted({k for ps in parameters for k in ps} & set(fixed))
    if both:
        fail(f"sweep.fixed.{both[0]}", "is also varied; keep it in one place")
    return fixed, parameters


def _objectives(pareto, fail) -> dict:
    """``[sweep.pareto]``: {"minimize": [...], "maximize": [...]} column names."""
    objectives = {}
    for k in ("minimize", "maximize"):
        v = pareto.get(k, []) if isinstance(pareto, dict) else None
        if not isinstance(v, list) or not all(isinstance(c, str) for c in v):
            fail(f"sweep.pareto.{k}", f"expected a list of column names, got {v!r}")
        objectives[k] = v
    if isinstance(pareto, dict):
        for k in pareto:
            if k not in ("minimize", "maximize"):
                fail(f"sweep.pareto.{k}", "unknown key; valid keys here: minimize, maximize")
    return objectives


def _convert(v, dim: str):
    """A sweep-file value in SI: quantities with units, lists of them, names, counts."""
    if dim == "name":
        items = v if isinstance(v, list) else [v]
        if not all(isinstance(x, str) for x in items):
            raise ArgumentError(f"expected a name or a list of names, got {v!r}")
        return tuple(items) if isinstance(v, list) else v
    if dim == "count":
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            raise ArgumentError(f"expected a positive integer, got {v!r}")
        return v
    if isinstance(v, list):
        return tuple(_convert(x, dim) for x in v)
    if isinstance(v, bool) or not isinstance(v, (int, float, str)):
        raise ArgumentError(f"expected {_a(dim)} (a number or a string with a unit), got {v!r}")
    if dim == "dimensionless":
        if isinstance(v, str):
            raise ArgumentError(f"expected a plain number, got {v!r}")
        return float(v)
    x = to_si(v, dim)
    if not math.isfinite(x):
        raise ArgumentError(f"must be finite, got {v!r}")
    return x
