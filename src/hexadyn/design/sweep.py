"""Sweeps: evaluate a design analysis over a family of geometries, serially or in parallel.

:func:`sweep` runs ``evaluate(params) -> dict`` for every parameter set and returns one
table row per set (the parameters, then the metrics), in input order, whatever the backend:

* ``"serial"``: in this process;
* ``"process"``: a pool of worker processes on this machine (``workers``, default all cores);
* ``"dask"``: a ``dask.distributed`` cluster (``client=``, or the current client, or a
  temporary local cluster), the same code on many machines.

Every evaluation is deterministic (the analyses seed their quasi-random samples), so the
three backends give identical tables.  An error in one geometry (an impossible geometry,
an unreachable neutral pose) becomes a row whose ``error`` column says what went wrong;
the sweep goes on.

:func:`symmetric_metrics` is a ready evaluator for :meth:`Hexapod.symmetric` geometries,
:func:`pareto_front` picks the non-dominated rows and :func:`write_table` writes CSV or Parquet
atomically.  Sweep files (TOML, units at the edge) for ``hexadyn sweep`` are read by
:func:`hexadyn.io.config.sweep_file.load_sweep`.
"""

from __future__ import annotations

import itertools
import math
import os
import re
from collections.abc import Callable, Mapping, Sequence
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import optional_import
from .._arrays import as_float
from ..errors import ArgumentError, ArgumentTypeError
from .._progress import progress_bar

__all__ = [
    "failure_summary",
    "describe_failures",
    "sweep",
    "expand",
    "symmetric_metrics",
    "SYMMETRIC_PARAMETERS",
    "pareto_front",
    "write_table",
    "EVALUATORS",
]

BACKENDS = ("serial", "process", "dask")


# -- parameter sets ----------------------------------------------------------------------


def expand(parameters) -> list[dict]:
    """Parameter sets from a list of dicts (as is) or a dict of lists (their cartesian product).

    In a grid, the last key varies fastest: ``{"a": [1, 2], "b": [3, 4]}`` gives
    ``a=1,b=3; a=1,b=4; a=2,b=3; a=2,b=4``.  A scalar value in a grid is held fixed.
    """
    if isinstance(parameters, Mapping):
        keys = list(parameters)
        values = []
        for k in keys:
            v = parameters[k]
            if isinstance(v, (str, bytes)) or not isinstance(v, (Sequence, np.ndarray)):
                v = [v]
            if len(v) == 0:
                raise ArgumentError(f"parameters[{k!r}]: empty list of values")
            values.append(list(v))
        return [dict(zip(keys, combo)) for combo in itertools.product(*values)]
    out = []
    for k, p in enumerate(parameters):
        if not isinstance(p, Mapping):
            raise ArgumentTypeError(f"parameters[{k}]: expected a dict of parameter values, got {type(p).__name__}")
        out.append(dict(p))
    return out


def _evaluate_one(evaluate: Callable, params: dict, fixed: dict) -> dict:
    """``evaluate({**fixed, **params})``; any exception becomes ``{"error": "Type: message"}``."""
    try:
        metrics = evaluate({**fixed, **params})
        if not isinstance(metrics, Mapping):
            raise ArgumentTypeError(f"evaluate must return a dict of metrics, got {type(metrics).__name__}")
        return dict(metrics)
    except Exception as exc:  # one bad geometry must not end the sweep
        return {"error": f"{type(exc).__name__}: {' '.join(str(exc).split())}"}


def _evaluate_chunk(evaluate: Callable, chunk: list[dict], fixed: dict) -> list[dict]:
    return [_evaluate_one(evaluate, p, fixed) for p in chunk]


def _table(sets: list[dict], results: list[dict]):
    pd = optional_import("pandas", "the sweep table")

    pkeys: dict[str, None] = {}
    for p in sets:
        pkeys.update(dict.fromkeys(p))
    mkeys: dict[str, None] = {}
    for r in results:
        mkeys.update(dict.fromkeys(k for k in r if k != "error"))
    clash = [k for k in mkeys if k in pkeys]
    if clash:
        raise ArgumentError(f"evaluate returned metric(s) named like parameters: {', '.join(clash)}")
    columns = list(pkeys) + list(mkeys) + ["error"]
    rows = [{**p, **{k: r.get(k, np.nan) for k in mkeys}, "error": r.get("error")} for p, r in zip(sets, results)]
    frame = pd.DataFrame(rows, columns=columns)
    for c in mkeys:  # yes/no metrics with failed rows: nullable booleans (round-trip through Parquet)
        col = frame[c]
        if col.dtype == object and col.notna().any() and all(isinstance(v, (bool, np.bool_)) for v in col.dropna()):
            frame[c] = col.astype("boolean")
    frame["error"] = frame["error"].astype(object).where(frame["error"].notna(), None)
    return frame


# -- the sweep ---------------------------------------------------------------------------


def sweep(
    evaluate: Callable[[dict], dict],
    parameters,
    *,
    fixed: Mapping[str, Any] | None = None,
    backend: str = "process",
    workers: int | None = None,
    client=None,
    progress: bool | None = None,
    chunksize: int | None = None,
):
    """Evaluate ``evaluate`` over parameter sets; one table row per set, in input order.

    Parameters
    ----------
    evaluate : callable
        ``evaluate(params) -> dict`` of metrics (numbers or strings).  For the ``process``
        and ``dask`` backends it must be picklable: a module-level function.
    parameters : list of dict, or dict of lists
        The parameter sets, or a grid (cartesian product, see :func:`expand`).
    fixed : dict, optional
        Parameters passed to every evaluation but not written to the table (limits,
        frequencies, ...).
    backend : {"process", "serial", "dask"}
    workers : int, optional
        Worker processes for ``process`` (default: all cores); workers of the temporary local
        cluster for ``dask`` when no client is given.
    client : dask.distributed.Client, optional
        For ``dask``; default the current client, or a temporary ``LocalCluster``.
    progress : bool, optional
        Show a progress bar (rich, on stderr); default only when stderr is a terminal.
    chunksize : int, optional
        Parameter sets per task (default: about four tasks per worker, at most 64 sets).

    Returns
    -------
    pandas.DataFrame
        Parameter columns (in the order first seen), metric columns (likewise), and
        ``error``: None, or ``"ErrorType: message"`` for a set whose evaluation raised (its
        metrics are NaN).
    """
    if backend not in BACKENDS:
        raise ArgumentError(f"backend: expected one of {', '.join(BACKENDS)}, got {backend!r}")
    if workers is not None and (not isinstance(workers, int) or workers < 1):
        raise ArgumentError(f"workers: expected a positive integer, got {workers!r}")
    if chunksize is not None and (not isinstance(chunksize, int) or chunksize < 1):
        raise ArgumentError(f"chunksize: expected a positive integer, got {chunksize!r}")
    sets = expand(parameters)
    fixed = dict(fixed or {})
    n = len(sets)
    if backend == "serial":
        results = []
        with progress_bar(n, "sweep (serial)", show=progress, counts=True) as advance:
            for p in sets:
                results.append(_evaluate_one(evaluate, p, fixed))
                advance(1)
        return _table(sets, results)
    if backend == "process":
        workers = workers or os.cpu_count() or 1
        results = _run_processes(evaluate, sets, fixed, workers, _chunksize(n, workers, chunksize), progress)
    else:
        results = _run_dask(evaluate, sets, fixed, workers, client, chunksize, progress)
    return _table(sets, results)


def _chunksize(n: int, workers: int, chunksize: int | None) -> int:
    if chunksize is not None:
        return chunksize
    return max(1, min(64, math.ceil(n / (4 * workers))))


def _chunks(sets: list[dict], size: int) -> list[list[dict]]:
    return [sets[i:i + size] for i in range(0, len(sets), size)]


def _run_processes(evaluate, sets, fixed, workers, size, progress) -> list[dict]:
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    chunks = _chunks(sets, size)
    if not chunks:
        return []
    # forkserver: workers fork from a clean server process (never from this one, which may
    # hold threads: dask, numba, a GUI), and the server imports hexadyn only once
    ctx = multiprocessing.get_context("forkserver")
    ctx.set_forkserver_preload(["hexadyn.design.sweep"])
    out: list[list[dict] | None] = [None] * len(chunks)
    with ProcessPoolExecutor(max_workers=min(workers, len(chunks)), mp_context=ctx) as pool, \
            progress_bar(len(sets), f"sweep ({workers} processes)", show=progress, counts=True) as advance:
        futures = {pool.submit(_evaluate_chunk, evaluate, c, fixed): k for k, c in enumerate(chunks)}
        for fut in as_completed(futures):
            k = futures[fut]
            out[k] = fut.result()
            advance(len(chunks[k]))
    return [r for chunk in out for r in chunk]


def _run_dask(evaluate, sets, fixed, workers, client, chunksize, progress) -> list[dict]:
    distributed = optional_import("dask.distributed", "backend='dask'")
    Client, LocalCluster, as_completed = distributed.Client, distributed.LocalCluster, distributed.as_completed
    own = None
    if client is None:
        try:
            from dask.distributed import get_client

            client = get_client()
        except ValueError:
            own = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                               dashboard_address=None)  # no dashboard: no port to collide on
            client = Client(own)
    try:
        nthreads = sum(client.nthreads().values()) or 1
        chunks = _chunks(sets, _chunksize(len(sets), nthreads, chunksize))
        if not chunks:
            return []
        futures = client.map(_evaluate_chunk, [evaluate] * len(chunks), chunks, [fixed] * len(chunks), pure=False)
        index = {f.key: k for k, f in enumerate(futures)}
        out: list[list[dict] | None] = [None] * len(chunks)
        with progress_bar(len(sets), f"sweep (dask, {nthreads} threads)", show=progress, counts=True) as advance:
            for fut in as_completed(futures):
                k = index[fut.key]
                out[k] = fut.result()
                advance(len(chunks[k]))
        return [r for chunk in out for r in chunk]
    finally:
        if own is not None:
            client.close()
            own.close()


# -- a ready evaluator for symmetric hexapods --------------------------------------------

#: Parameters of :func:`symmetric_metrics`: name -> (dimension, default, meaning).  Units in
#: a sweep file are converted with these dimensions; inside, everything is SI.
SYMMETRIC_PARAMETERS: dict[str, tuple[str, Any, str]] = {
    "base_radius": ("length", None, "radius of the base joint circle"),
    "platform_radius": ("length", None, "radius of the platform joint circle"),
    "base_spacing": ("angle", None, "angle between the two base joints of a pair"),
    "platform_spacing": ("angle", None, "angle between the two platform joints of a pair"),
    "neutral_height": ("length", None, "height of O' above O at the neutral pose"),
    "base_z": ("length", 0.0, "base joint plane above O"),
    "platform_z": ("length", 0.0, "platform joint plane above O'"),
    "platform_mass": ("mass", 4.0, "platform mass (a thin disc of the platform radius)"),
    "payload_mass": ("mass", 0.0, "point-mass payload at payload_height above O'"),
    "payload_height": ("length", 0.0, "payload position above O'"),
    "stroke": ("length", None, "leg travel, centred on the neutral leg length"),
    "min_length": ("length", None, "shortest leg (instead of stroke)"),
    "max_length": ("length", None, "longest leg (instead of stroke)"),
    "force": ("force", None, "actuator force rating"),
    "speed": ("speed", None, "leg speed rating"),
    "base_max_angle": ("angle", math.pi / 2, "largest base joint angle from +z"),
    "platform_max_angle": ("angle", math.pi / 2, "largest platform joint angle from -z"),
    "clearance": ("length", 0.0, "leg diameter (capsules must not overlap)"),
    "max_condition": ("dimensionless", None, "largest scaled condition number"),
    "leg_stiffness": ("stiffness", None, "axial stiffness of each leg (enables the stiffness metrics)"),
    "min_frequency": ("frequency", None, "lowest natural frequency allowed (needs leg_stiffness)"),
    "min_stiffness": ("stiffness", None, "smallest scaled stiffness eigenvalue allowed (needs leg_stiffness)"),
    "frequencies": ("frequency", (0.5, 2.0), "envelope frequencies (a list)"),
    "envelope_axes": ("name", ("x", "z", "yaw"), "envelope axes (a list)"),
    "workspace_samples": ("count", 2**16, "workspace volume samples"),
    "metrics": ("name", ("workspace", "travel", "sphere", "condition", "capacity", "envelope"),
                "which metric groups to compute (a list)"),
}

_GEOMETRY = ("base_radius", "platform_radius", "base_spacing", "platform_spacing", "neutral_height", "base_z", "platform_z")
_ANGULAR = ("roll", "pitch", "yaw")


def _axis_unit(axis: str) -> str:
    return "rad" if axis in _ANGULAR else "m"


def symmetric_hexapod(params: Mapping[str, Any]):
    """The :meth:`Hexapod.symmetric` geometry and :class:`ActuatorLimits` of ``params`` (SI)."""
    from ..model.actuators import ActuatorLimits
    from .feasibility import JointLimits
    from ..errors import ModelError
    from ..model.hexapod import Hexapod
    from ..model.rigid_body import RigidBody

    unknown = sorted(set(params) - set(SYMMETRIC_PARAMETERS))
    if unknown:
        raise ModelError(f"symmetric_metrics: unknown parameter(s) {', '.join(unknown)}; valid: {', '.join(SYMMETRIC_PARAMETERS)}")
    p = {k: params.get(k, d) for k, (_, d, _) in SYMMETRIC_PARAMETERS.items()}
    missing = [k for k in _GEOMETRY if p[k] is None]
    if missing:
        raise ModelError(f"symmetric_metrics: missing parameter(s) {', '.join(missing)}")
    geometry = {k: as_float(p[k], k, error=ModelError) for k in _GEOMETRY}  # named as in the sweep
    geometry["platform_radius"] = as_float(p["platform_radius"], "platform_radius", error=ModelError, positive=True)
    body = RigidBody.disc(mass=as_float(p["platform_mass"], "platform_mass", error=ModelError, positive=True),
                          radius=geometry["platform_radius"])
    hexapod = Hexapod.symmetric(**geometry, platform=body, name="symmetric")
    if p["payload_mass"]:
        hexapod = hexapod.with_payload(RigidBody.point_mass(float(p["payload_mass"]), (0.0, 0.0, float(p["payload_height"]))))
    L0 = hexapod.neutral_leg_lengths
    if p["stroke"] is not None:
        if p["min_length"] is not None or p["max_length"] is not None:
            raise ModelError("symmetric_metrics: give stroke or min_length/max_length, not both")
        stroke = [(L - p["stroke"] / 2, L + p["stroke"] / 2) for L in L0]
    elif p["min_length"] is not None and p["max_length"] is not None:
        stroke = (p["min_length"], p["max_length"])
    else:
        raise ModelError("symmetric_metrics: needs stroke, or min_length and max_length")
    limits = ActuatorLimits(stroke=stroke, force=p["force"], speed=p["speed"], min_frequency=p["min_frequency"],
                            min_stiffness=p["min_stiffness"])
    if p["leg_stiffness"] is not None:
        from ..model.actuators import Actuator

        hexapod = hexapod.with_actuator(Actuator(stiffness=float(p["leg_stiffness"])))
    joints = JointLimits(base_max_angle=p["base_max_angle"], platform_max_angle=p["platform_max_angle"])
    return hexapod, limits, joints, p


def symmetric_metrics(params: Mapping[str, Any]) -> dict:
    """Design metrics of a :meth:`Hexapod.symmetric` geometry (every value SI).

    ``params`` holds the geometry (``base_radius``, ``platform_radius``, ``base_spacing``,
    ``platform_spacing``, ``neutral_height``, optionally ``base_z``, ``platform_z``), the
    moving mass, and the limits (``stroke`` or ``min_length``/``max_length``, ``force``,
    ``speed``, joint angles, ``clearance``, ``max_condition``); see
    :data:`SYMMETRIC_PARAMETERS`.  The joint angles default to 90 deg, which excludes the
    mirror-image workspace below the base.

    Returns
    -------
    dict
        ``neutral_leg_length_m``, ``neutral_feasible``, ``workspace_volume_m3`` and
        ``workspace_error_m3``, ``travel_<axis>_min_<unit>`` / ``_max_<unit>`` for the six axes,
        ``inscribed_sphere_m``, ``condition_number`` (scaled, 2-norm, neutral pose),
        ``payload_capacity_kg`` (static, neutral pose; with ``force``), and per envelope axis
        and frequency ``envelope_<axis>_<f>Hz_<unit>`` with ``..._binding``; with
        ``leg_stiffness``, ``lowest_frequency_Hz`` and ``min_stiffness_N_per_m`` (neutral pose;
        :mod:`hexadyn.design.stiffness`), and ``min_frequency`` / ``min_stiffness`` bind the
        envelope.
    """
    from .. import design
    from ..kinematics.motion import Motion

    hexapod, limits, joints, p = symmetric_hexapod(params)
    kw = dict(joints=joints, clearance=float(p["clearance"]),
              max_condition=None if p["max_condition"] is None else float(p["max_condition"]))
    groups = set(p["metrics"])
    out: dict[str, Any] = {"neutral_leg_length_m": float(hexapod.neutral_leg_lengths.mean())}
    ok = bool(design.feasible(hexapod, hexapod.neutral_pose, limits, **kw).ok[0])
    out["neutral_feasible"] = ok
    if "workspace" in groups:
        ws = design.workspace_volume(hexapod, limits, samples=int(p["workspace_samples"]), keep_points=0, **kw)
        out["workspace_volume_m3"] = ws.volume
        out["workspace_error_m3"] = ws.standard_error
    if "travel" in groups:
        ranges = design.travel_ranges(hexapod, limits, **kw) if ok else {a: (0.0, 0.0) for a in ("x", "y", "z", *_ANGULAR)}
        for axis, (lo, hi) in ranges.items():
            out[f"travel_{axis}_min_{_axis_unit(axis)}"] = lo
            out[f"travel_{axis}_max_{_axis_unit(axis)}"] = hi
    if "sphere" in groups:
        out["inscribed_sphere_m"] = design.inscribed_sphere(hexapod, limits, points=2048, tol=1e-5, **kw) if ok else 0.0
    if "condition" in groups:
        out["condition_number"] = float(design.scaled_condition_number(hexapod, hexapod.neutral_pose))
    if p["leg_stiffness"] is not None and ok:
        worst = design.stiffness_along_motion(hexapod, Motion.at_rest(hexapod.neutral_pose)).minimum()
        out["lowest_frequency_Hz"] = worst["lowest_frequency_Hz"]
        out["min_stiffness_N_per_m"] = worst["min_stiffness_N_per_m"]
    if "capacity" in groups and limits.force is not None:
        out["payload_capacity_kg"] = design.payload_capacity(hexapod, limits).capacity
    if "envelope" in groups:
        freqs = [float(f) for f in np.atleast_1d(p["frequencies"])]
        axes = list(p["envelope_axes"])
        if ok:
            env = design.motion_envelope(hexapod, limits, freqs, axes=axes, samples_per_period=128, rtol=1e-3, **kw).table
            rows = zip(env.axis, env.frequency_Hz, env.amplitude, env.binding)
        else:
            rows = ((a, f, 0.0, "neutral pose infeasible") for a in axes for f in freqs)
        for axis, f, amp, binding in rows:
            key = f"envelope_{axis}_{f:g}Hz"
            out[f"{key}_{_axis_unit(axis)}"] = float(amp)
            out[f"{key}_binding"] = binding
    return out


#: Evaluators a sweep file can name (``evaluate = "symmetric"``) -> (function, parameters).
EVALUATORS = {"symmetric": (symmetric_metrics, SYMMETRIC_PARAMETERS)}


# -- failures ----------------------------------------------------------------------------

_NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


def _cause(error: str) -> str:
    """An error message with its numbers blanked: the geometries that failed for one reason
    (``platform_radius: must be > 0 m, got -0.1`` and ``... got 0.0``) share it."""
    return _NUMBER.sub("#", error)


def failure_summary(table) -> list[dict]:
    """The failed rows of a sweep table grouped by cause, most frequent first.

    Returns
    -------
    list of dict
        One per cause: ``count`` (rows that failed so), ``first_row`` (index of the first
        such row), ``first_error`` (its ``error`` text) and ``cause`` (the text with numbers
        blanked, ``#``).  Empty if no row failed.
    """
    failed = table.error[table.error.notna()]
    groups: dict[str, dict] = {}
    for row, error in failed.items():
        key = _cause(str(error))
        if key not in groups:
            groups[key] = {"cause": key, "count": 0, "first_row": row, "first_error": str(error)}
        groups[key]["count"] += 1
    return sorted(groups.values(), key=lambda g: -g["count"])


def describe_failures(table, limit: int = 3) -> str:
    """One line: ``"4 of 6 geometries failed: 3 x <first error> (row 0); 1 x ..."``."""
    causes = failure_summary(table)
    if not causes:
        return f"0 of {len(table)} geometries failed"
    parts = [f"{c['count']} x {c['first_error']} (row {c['first_row']})" for c in causes[:limit]]
    more = f"; and {len(causes) - limit} other cause(s)" if len(causes) > limit else ""
    total = sum(c["count"] for c in causes)
    return f"{total} of {len(table)} geometries failed: " + "; ".join(parts) + more


# -- Pareto front ------------------------------------------------------------------------


def pareto_front(table, minimize: Sequence[str] = (), maximize: Sequence[str] = ()) -> np.ndarray:
    """Boolean mask of the rows no other row dominates.

    Row ``a`` dominates row ``b`` if it is at least as good in every objective and better in
    one (smaller for ``minimize`` columns, larger for ``maximize`` ones).  Rows with a NaN in
    an objective (failed evaluations) are never on the front; identical rows are all kept.
    """
    pd = optional_import("pandas", "the Pareto front")

    minimize, maximize = list(minimize), list(maximize)
    if not minimize and not maximize:
        raise ArgumentError("pareto_front: give at least one column to minimize or maximize")
    frame = table if isinstance(table, pd.DataFrame) else pd.DataFrame(table)
    missing = [c for c in minimize + maximize if c not in frame.columns]
    if missing:
        raise KeyError(f"pareto_front: no column(s) {', '.join(missing)}; columns: {', '.join(map(str, frame.columns))}")
    cost = np.column_stack([frame[c].to_numpy(dtype=float) for c in minimize]
                           + [-frame[c].to_numpy(dtype=float) for c in maximize])
    valid = np.all(np.isfinite(cost), axis=1)
    mask = np.zeros(len(frame), dtype=bool)
    idx = np.flatnonzero(valid)
    c = cost[idx]
    keep = np.ones(idx.size, dtype=bool)
    for k in range(idx.size):
        if not keep[k]:
            continue
        dominated = np.all(c <= c[k], axis=1) & np.any(c < c[k], axis=1)
        if dominated.any():
            keep[k] = False
            continue
        # k dominates these: drop them now (fewer comparisons later)
        worse = np.all(c >= c[k], axis=1) & np.any(c > c[k], axis=1)
        keep &= ~worse
    mask[idx[keep]] = True
    return mask


# -- writing -----------------------------------------------------------------------------


def write_table(table, path: str | PathLike) -> Path:
    """Write a sweep table atomically: CSV (``.csv``) or Parquet (``.parquet``, needs pyarrow)."""
    from .._files import atomic_path, write_dataframe

    p = Path(path)
    suffix = p.suffix.lower()
    if suffix == ".csv":
        write_dataframe(table, p)
    elif suffix in (".parquet", ".pq"):
        optional_import("pyarrow", "writing Parquet")
        with atomic_path(p) as tmp:
            table.to_parquet(tmp, index=False)
    else:
        raise ArgumentError(f"write_table: {p}: expected a .csv or .parquet file name")
    return p
