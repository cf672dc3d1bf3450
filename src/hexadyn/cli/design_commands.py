"""Design-support commands: workspace, envelope and sweep (see docs/design.md)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated, Optional

import typer

from ..errors import HexadynError
from .commands import CliError, ForceOption, OutOption, _check_out, _in_config, _load, _names, app, output_folder, written_line


# -- design: workspace, envelope, sweep ---------------------------------------------------


def _design_call(config: Path, fn, *args, **kwargs):
    """Run a design analysis; its errors name the config's [design] table."""
    try:
        return fn(*args, **kwargs)
    except HexadynError as exc:
        raise _in_config(config, "design", exc) from None


@app.command("workspace")
def workspace_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML) with a [design] table.", show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write the slice and condition-map PNGs.")] = True,
):
    """Workspace of CONFIG's hexapod under the [design] limits: volume (with its error), travel
    ranges, inscribed sphere and box to workspace.json / travel_ranges.csv, slices and a
    condition-number map as PNG.  See docs/design.md."""
    import numpy as np

    from .. import design
    from .._files import write_dataframe, write_text

    _check_out(out, force)
    cfg = _load(config)
    d, h = cfg.design, cfg.hexapod
    opts = d.options()
    ws = _design_call(config, design.workspace_volume, h, d.limits, d.orientation, samples=d.workspace_samples, **opts)
    ranges = _design_call(config, design.travel_ranges, h, d.limits, **opts)
    sphere = _design_call(config, design.inscribed_sphere, h, d.limits, **opts)
    box = _design_call(config, design.inscribed_box, h, d.limits, **opts)
    ok = bool(design.feasible(h, h.neutral_pose, d.limits, **opts).ok[0])
    cond = float(design.scaled_condition_number(h, h.neutral_pose))
    unit = {a: ("rad" if a in ("roll", "pitch", "yaw") else "m") for a in ranges}
    summary = {
        "config": str(config), "hexapod": h.name,
        "volume_m3": ws.volume, "standard_error_m3": ws.standard_error, "relative_error": ws.relative_error,
        "samples": ws.samples, "orientation_rad": ws.orientation.tolist(), "sampled_box_m": ws.box.tolist(),
        "neutral_pose_feasible": ok,
        "travel_ranges": {a: {"min": lo, "max": hi, "unit": unit[a]} for a, (lo, hi) in ranges.items()},
        "inscribed_sphere_radius_m": sphere, "inscribed_box_half_widths_m": np.asarray(box).tolist(),
        "neutral_scaled_condition_number": cond,
    }
    import pandas as pd

    with output_folder(out, force) as tmp:
        write_text(tmp / "workspace.json", json.dumps(summary, indent=2) + "\n")
        write_dataframe(pd.DataFrame([{"axis": a, "min": lo, "max": hi, "unit": unit[a]} for a, (lo, hi) in ranges.items()]),
                        tmp / "travel_ranges.csv")
        write_dataframe(pd.DataFrame(ws.points, columns=["x_m", "y_m", "z_m"]), tmp / "workspace_points.csv")
        if plots and ws.volume > 0:
            from ..viz import design as dp
            from ..viz.legs import save_figure

            save_figure(dp.plot_workspace_slice(ws, axis="z").figure, tmp / "workspace_slice_z.png")
            save_figure(dp.plot_workspace_slice(ws, axis="y").figure, tmp / "workspace_slice_y.png")
            save_figure(dp.plot_condition_map(h, ws, axis="z").figure, tmp / "condition_map_z.png")
        written = _names(tmp)
    typer.echo(f"workspace of {h.name}: {ws.volume * 1e6:.6g} cm^3 +- {ws.standard_error * 1e6:.2g} "
               f"({ws.relative_error:.2%}, {ws.samples} samples); inscribed sphere radius {sphere * 1e3:.4g} mm; "
               f"neutral scaled condition number {cond:.4g}")
    for a, (lo, hi) in ranges.items():
        f, u = (1e3, "mm") if unit[a] == "m" else (float(np.degrees(1.0)), "deg")
        typer.echo(f"  {a:<6} {lo * f:+10.4g} .. {hi * f:+10.4g} {u}")
    typer.echo(written_line(out, written))


@app.command("envelope")
def envelope_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML) with a [design] table.", show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write the envelope chart PNG.")] = True,
):
    """Motion envelope of CONFIG's hexapod: the largest sinusoid amplitude per axis and
    frequency ([design] frequencies, axes) within the stroke, joint, speed and force limits,
    and the limit that binds; envelope.csv and envelope.png.  See docs/design.md."""
    from .. import design
    from .._files import write_dataframe

    _check_out(out, force)
    cfg = _load(config)
    d, h = cfg.design, cfg.hexapod
    env = _design_call(config, design.motion_envelope, h, d.limits, d.frequencies, axes=d.axes, loads=cfg.loads,
                       gravity=cfg.gravity, **d.options())
    t = env.table.copy()
    rot = t.amplitude_unit == "rad"
    t.insert(t.columns.get_loc("peak_velocity") + 1, "velocity_unit", rot.map({True: "rad/s", False: "m/s"}))
    t.insert(t.columns.get_loc("peak_acceleration") + 1, "acceleration_unit", rot.map({True: "rad/s^2", False: "m/s^2"}))
    with output_folder(out, force) as tmp:
        write_dataframe(t, tmp / "envelope.csv")
        if plots:
            from ..viz import design as dp
            from ..viz.legs import save_figure

            save_figure(dp.envelope_figure(env, title=f"Motion envelope of {h.name}").figure, tmp / "envelope.png")
        written = _names(tmp)
    typer.echo(f"motion envelope of {h.name} (largest amplitude; binding limit):")
    for row in t.itertuples():
        f, u = (1e3, "mm") if row.amplitude_unit == "m" else (57.29577951308232, "deg")
        typer.echo(f"  {row.axis:<6} {row.frequency_Hz:8.4g} Hz  {row.amplitude * f:10.4g} {u:<3}  {row.binding}")
    typer.echo(written_line(out, written))


@app.command("sweep")
def sweep_cmd(
    sweep_file: Annotated[Path, typer.Argument(metavar="SWEEP", help="Sweep file (TOML) with a [sweep] table.", show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    backend: Annotated[Optional[str], typer.Option(help="serial, process or dask (default: the file's, else process).")] = None,
    workers: Annotated[Optional[int], typer.Option(help="Worker processes (default: the file's, else all cores).")] = None,
    scheduler: Annotated[Optional[str], typer.Option(help="Dask scheduler address (tcp://...) for --backend dask.")] = None,
):
    """Evaluate the design metrics over the geometries of SWEEP (in parallel); write
    sweep.csv (+ sweep.parquet with pyarrow) and pareto.png.  See docs/design.md."""
    import time as _time

    from ..design import sweep as sw
    from ..io.config.sweep_file import load_sweep

    if backend is not None and backend not in sw.BACKENDS:
        raise CliError(f"--backend: expected one of {', '.join(sw.BACKENDS)}, got {backend!r}")
    if workers is not None and workers < 1:
        raise CliError(f"--workers: must be >= 1, got {workers}")
    _check_out(out, force)
    spec = load_sweep(sweep_file)
    backend = backend or spec.backend
    if scheduler is not None and backend != "dask":
        raise CliError("--scheduler: only used with --backend dask")
    client = None
    if scheduler is not None:
        from dask.distributed import Client

        client = Client(scheduler)
    started = _time.perf_counter()
    try:
        table = sw.sweep(spec.evaluate, spec.parameters, fixed=spec.fixed, backend=backend,
                         workers=workers or spec.workers, client=client)
    finally:
        if client is not None:
            client.close()
    elapsed = _time.perf_counter() - started
    objectives = spec.minimize + spec.maximize
    failed = int(table.error.notna().sum())
    if len(table) and failed == len(table):
        why = sw.describe_failures(table).replace(f"{failed} of {len(table)} geometries", f"all {failed} geometries", 1)
        raise CliError(f"{sweep_file}: {why}")
    missing = [c for c in objectives if c not in table.columns]
    if missing:
        raise CliError(f"{sweep_file}: sweep.pareto: no column(s) {', '.join(missing)} in the table; "
                       f"columns: {', '.join(map(str, table.columns))}")
    if objectives:
        table["pareto"] = sw.pareto_front(table, spec.minimize, spec.maximize)
    written = ["sweep.csv"]
    with output_folder(out, force) as tmp:
        sw.write_table(table, tmp / "sweep.csv")
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            pass
        else:
            sw.write_table(table, tmp / "sweep.parquet")
            written.append("sweep.parquet")
        if len(objectives) >= 2:
            from ..viz import design as dp
            from ..viz.legs import save_figure

            ok = table.error.isna()
            save_figure(dp.plot_pareto(table[ok], objectives[0], objectives[1], mask=table.pareto[ok],
                                       title=f"Pareto front ({'min ' + ', '.join(spec.minimize) if spec.minimize else ''}"
                                             f"{'; ' if spec.minimize and spec.maximize else ''}"
                                             f"{'max ' + ', '.join(spec.maximize) if spec.maximize else ''})").figure,
                        tmp / "pareto.png")
            written.append("pareto.png")
    typer.echo(f"swept {len(table)} geometries in {elapsed:.2f} s ({backend}); {failed} failed"
               + (f"; {int(table.pareto.sum())} on the Pareto front" if objectives else ""))
    if failed:
        first = table[table.error.notna()].iloc[0]
        typer.echo(f"  first failure (row {first.name}): {first.error}")
        causes = sw.failure_summary(table)
        typer.echo(f"  {failed} of {len(table)} geometries failed, by cause (the table has one error row each):")
        for cause in causes[:10]:
            typer.echo(f"    {cause['count']} x {cause['first_error']} (first: row {cause['first_row']})")
        if len(causes) > 10:
            typer.echo(f"    ... and {len(causes) - 10} other causes (see the error column)")
    typer.echo(written_line(out, written))


# -- simulation: tracking control and forward dynamics -------------------------------------
