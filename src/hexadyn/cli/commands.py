"""The commands of ``hexadyn``: each loads its input, calls the library, writes outputs.

No physics here.  Heavy imports (the library, pandas, matplotlib) happen inside the commands
that need them, so ``hexadyn --version`` and ``hexadyn presets`` start fast.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from .._progress import progress_bar
from ..errors import HexadynError
from .outputs import CliError, Forks, _check_out, _names, output_folder, written_line

__all__ = ["app", "CliError", "output_folder"]


app = typer.Typer(
    name="hexadyn",
    help="Dynamic force analysis of 6-DOF Stewart-Gough platforms (hexapods).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)
config_app = typer.Typer(help="Write and inspect config files.", no_args_is_help=True)
app.add_typer(config_app, name="config")

OutOption = Annotated[Path, typer.Option("--out", "-o", help="Output folder (created; must be empty unless --force).")]
ForceOption = Annotated[bool, typer.Option("--force", help="Overwrite files in an existing, non-empty output folder.")]
#: Samples per chunk of the streamed commands (run, check): about 100 MB of working memory each.
CHUNK = 25_000


def _version(value: bool):
    if value:
        from .._version import __version__

        typer.echo(f"hexadyn {__version__}")
        raise typer.Exit()


@app.callback()
def _root(
    version: Annotated[Optional[bool], typer.Option("--version", callback=_version, is_eager=True,
                                                    help="Print the version and exit.")] = None,
    debug: Annotated[bool, typer.Option("--debug", help="Show Python tracebacks on errors.")] = False,
):
    """Dynamic force analysis of 6-DOF Stewart-Gough platforms (hexapods).

    Bad input exits with status 2 and one line on stderr naming the file, key, leg and sample.
    """


# -- helpers -----------------------------------------------------------------------------


def _load(config: Path):
    from ..io.config import load_config

    return load_config(config)


#: Two units of each dimension an option takes (a common one, SI), for the bare-number message.
_OPTION_UNITS = {"length": ("mm", "m"), "acceleration": ("m/s^2", "g0"), "force": ("N", "kN"),
                 "speed": ("mm/s", "m/s"), "time": ("ms", "s")}


#: The options' default values in SI, so that a command run with its defaults does not load
#: pint (0.4-0.6 s); ``tests/cli/test_cli_units.py`` checks each against pint's conversion.
DEFAULTS_SI = {("250 mm", "length"): 0.25, ("9.80665 m/s^2", "acceleration"): 9.80665, ("1 ms", "time"): 0.001}


def quantity_option(text: str, option: str, dimension: str) -> float:
    """The SI value of a physical-quantity option such as ``--neutral-height "300 mm"``.

    A bare number is refused (it would be read silently in some unit): the one-line
    :class:`CliError` shows the fix, ``--neutral-height "300 mm"``.
    """
    known = DEFAULTS_SI.get((text, dimension))
    if known is not None:
        return known
    from ..units import to_si

    try:
        number = float(text)
    except ValueError:
        number = None
    if number is not None:
        a, b = _OPTION_UNITS[dimension]
        raise CliError(f"{option}: {text!r} has no unit; give one, e.g. {option} \"{text} {a}\" or "
                       f"{option} \"{text} {b}\"")
    try:
        return to_si(text, dimension)
    except ValueError as exc:
        raise CliError(f"{option}: {exc}") from None


def _in_config(config: Path, key: str, exc: Exception, cfg=None) -> CliError:
    """``FILE: key: message``; for a refused pose (with ``cfg``), the [motion] keys that drive it.

    A :class:`ConfigError` (building the whole motion past the memory budget) already says
    ``FILE: key (line): ...`` and passes as it is.
    """
    from ..io.config import ConfigError

    if isinstance(exc, ConfigError):
        return CliError(str(exc))
    pose = getattr(exc, "pose", None)
    extra = cfg.explain_pose(pose) if cfg is not None and pose is not None and len(pose) == 6 else ""
    msg = str(exc).removeprefix(f"{key}: ")
    return CliError(f"{config}: {key}: {msg}" + (f"; {extra}" if extra else ""))


def _analyse_chunks(cfg, config: Path, chunk: int):
    """Yield inverse-dynamics results over consecutive chunks of the motion.

    The motion is built chunk by chunk too (:meth:`Config.motion_slice`), so memory stays
    bounded whatever its length.  A singular or unreachable sample is reported as if the whole
    motion had been run at once (same sample index and time), prefixed with the config file;
    so is a singular pose crossed between samples (the guard runs on each chunk and the
    sample before it).  A grid too coarse for the motion gets one warning line on stderr.
    """
    import numpy as np

    from .. import ExternalLoad, inverse_dynamics
    from ..dynamics.inverse import _inverse_dynamics
    from ..dynamics.stream import _shifted
    from ..errors import MemoryBudgetError, SingularPoseError, UnreachablePoseError
    from ..io.config import ConfigError  # (building the whole motion past the memory budget)
    from ..kinematics.sampling import undersampling_message
    from ..kinematics.singular import check_crossings

    n = cfg.motion_samples
    whole = cfg.continuous_motion
    if (message := undersampling_message(whole)) is not None:
        typer.echo(f"hexadyn: warning: {config}: motion: {message}", err=True)
    previous = None  # Jacobian and condition number of the last sample of the previous chunk
    for start in range(0, n, chunk):
        stop = min(start + chunk, n)
        loads = [
            ld if ld.samples == 1 else ExternalLoad(ld.force[start:stop], ld.moment[start:stop] if ld.moment.shape[0] > 1 else ld.moment,
                                                    ld.point, ld.frame, ld.name)
            for ld in cfg.loads
        ]
        try:
            piece = cfg.motion_slice(max(start - 1, 0), stop)  # with the sample before, for the guard
            res = _inverse_dynamics(cfg.hexapod, piece[1:] if start else piece, loads, cfg.gravity,
                                    cfg.max_condition, "raise", guard=False)
            if piece.is_continuous:
                J, c = res.jacobian, res.condition_number
                if previous is not None:
                    J, c = np.concatenate([previous[0], J]), np.concatenate([previous[1], c])
                check_crossings(cfg.hexapod, piece, cfg.max_condition, screen=(J, c))
                previous = (J[-1:], c[-1:])
            yield res
        except (SingularPoseError, UnreachablePoseError) as exc:
            if start:
                try:
                    inverse_dynamics(cfg.hexapod, cfg.motion, loads=cfg.loads, gravity=cfg.gravity,
                                     max_condition=cfg.max_condition)
                except (SingularPoseError, UnreachablePoseError) as full:
                    exc = full
                except (MemoryBudgetError, ConfigError):  # too long to build or run at once: the chunk's report
                    crossing = getattr(exc, "interval", None) is not None  # found on the piece from start - 1
                    exc = _shifted(exc, start - 1 if crossing else start, start // chunk, stop - start + crossing)
            raise _in_config(config, "motion", exc, cfg) from None
        except HexadynError as exc:
            raise _in_config(config, "load" if cfg.loads else "motion", exc) from None


def _summary(cfg):
    """A :class:`~hexadyn.dynamics.summary.LegSummary` of the whole motion (continuous time)."""
    from ..dynamics.inverse import Analysis, gravity_vector
    from ..dynamics.summary import LegSummary

    motion = cfg.continuous_motion
    if not motion.is_continuous:
        return LegSummary()
    return LegSummary(Analysis(cfg.hexapod, motion, tuple(cfg.loads), gravity_vector(cfg.gravity), float(cfg.max_condition)))


# -- commands ----------------------------------------------------------------------------


@app.command("presets")
def presets_cmd():
    """List the built-in hexapods, one line each."""
    from ..model import presets

    for name, text in presets.describe().items():
        typer.echo(f"{name:<12} {text}")


@app.command("check")
def check_cmd(
    ctx: typer.Context,
    configs: Annotated[list[Path], typer.Argument(metavar="FILE...", help="Config, sweep (TOML) or CSV file(s).", show_default=False)],
):
    """Validate each FILE and print what it describes, or every problem found (exit 2).

    A FILE is a config, a sweep file (a [sweep] table) or a CSV file (sampled poses, a load
    history or leg forces).  A config's motion is run through the inverse dynamics too, so
    unreachable or singular poses are reported (with leg, sample and time).  Problems go to
    stderr, one line each.
    """
    from ..io.config import ConfigError

    debug = bool(ctx.find_root().params.get("debug"))
    failed = 0
    for k, config in enumerate(configs):
        if k:
            typer.echo("")
        try:
            _check_one(config)
        except ConfigError as exc:
            if debug:
                raise
            failed += 1
            for problem in exc.problems:
                typer.echo(f"hexadyn: error: {' '.join(problem.split())}", err=True)
        except HexadynError as exc:
            if debug:
                raise
            failed += 1
            typer.echo(f"hexadyn: error: {' '.join(str(exc).split())}", err=True)
    if failed:
        raise typer.Exit(2)


def _check_one(config: Path) -> None:
    from .check_files import describe_csv, describe_sweep, file_kind

    kind = file_kind(config)
    if kind != "config":
        typer.echo(describe_csv(config) if kind == "csv" else describe_sweep(config))
        return
    cfg = _load(config)
    lines = [_describe(cfg)]
    if cfg.spec.motion is not None:
        summary = _summary(cfg)
        for res in _analyse_chunks(cfg, config, CHUNK):
            summary.add(res)
        d = summary.as_dict()
        lines.append("over the motion (every sample reachable and non-singular"
                     + ("; peaks in continuous time, between samples too):" if d["continuous_time"] else "):"))
        lines.append("  leg  min length [mm]  max length [mm]  stroke [mm]  peak speed [mm/s]  peak force [N]")
        for leg in d["legs"]:
            lines.append(f"  {leg['leg']:>3}  {leg['min_length_m'] * 1e3:15.3f}  {leg['max_length_m'] * 1e3:15.3f}  "
                         f"{leg['stroke_used_m'] * 1e3:11.3f}  {leg['peak_speed_m_per_s'] * 1e3:17.3f}  {leg['peak_force_N']:14.3f}")
        lines.append(f"  worst condition number {d['worst_condition_number']:.4g} (t = {d['worst_condition_time_s']:.6g} s)")
        if "actuators" in d:
            lines.extend(_actuator_lines(d["actuators"]))
    lines.append(f"OK: {config} is valid")
    typer.echo("\n".join(lines))


def _actuator_lines(a: dict) -> list[str]:
    """The actuator part of a summary: peaks per leg, supply needs, limits exceeded."""
    legs = a["legs"]
    keys = [k for k in ("peak_actuator_force_N", "peak_pressure_bar", "peak_flow_L_per_min",
                        "peak_motor_torque_N_m", "peak_motor_speed_rpm") if k in legs[0]]
    out = ["actuators:", "  leg  " + "  ".join(f"{k.removeprefix('peak_'):>20}" for k in keys) + "  margins"]
    for leg in legs:
        margins = ", ".join(f"{k} {m:+.0%}" for k, m in leg["margins"].items()) or "no ratings"
        out.append(f"  {leg['leg']:>3}  " + "  ".join(f"{leg[k]:20.4g}" for k in keys) + f"  {margins}")
    if "supply_pressure_needed_bar" in a:
        out.append(f"  supply: {a['supply_pressure_needed_bar']:.4g} bar, {a['supply_flow_needed_L_per_min']:.4g} L/min, "
                   f"peak hydraulic power {a['peak_total_hydraulic_power_W']:.4g} W")
    if "peak_total_electrical_power_W" in a:
        out.append(f"  peak electrical power {a['peak_total_electrical_power_W']:.4g} W")
    out.append("  over the ratings: " + (", ".join(a["over_limit"]) if a["over_limit"] else "none"))
    return out


def _per_leg_text(values, factor: float, unit: str) -> str:
    """'1.2 kg' when every leg has the same value, else '(1, 1.1, ...) kg'."""
    v = [float(x) * factor for x in values]
    text = f"{v[0]:.6g}" if all(x == v[0] for x in v) else "(" + ", ".join(f"{x:.6g}" for x in v) + ")"
    return f"{text} {unit}".rstrip()


def _describe(cfg) -> str:
    import numpy as np

    h = cfg.hexapod
    body = h.moving_body
    q = h.neutral_pose
    out = [
        f"config: {cfg.path}",
        f"hexapod: {h.name}" + (f" (preset {cfg.spec.hexapod.preset})" if cfg.spec.hexapod.preset else ""),
        f"  neutral pose: x={q[0] * 1e3:.6g} mm, y={q[1] * 1e3:.6g} mm, z={q[2] * 1e3:.6g} mm, "
        f"roll={np.rad2deg(q[3]):.6g} deg, pitch={np.rad2deg(q[4]):.6g} deg, yaw={np.rad2deg(q[5]):.6g} deg",
        "  leg  base joint B_i [mm]           platform joint A_i [mm]       neutral length [mm]  limits [mm]",
    ]
    for i in range(6):
        b = ", ".join(f"{v * 1e3:7.1f}" for v in h.base_joints[i])
        a = ", ".join(f"{v * 1e3:7.1f}" for v in h.platform_joints[i])
        lim = "none" if h.leg_limits is None else f"{h.leg_limits[i, 0] * 1e3:.1f}..{h.leg_limits[i, 1] * 1e3:.1f}"
        out.append(f"  {i + 1:>3}  ({b})  ({a})  {h.neutral_leg_lengths[i] * 1e3:19.3f}  {lim}")
    out.append(f"  platform: {h.platform.mass:.6g} kg" + (f" ({h.platform.name})" if h.platform.name else ""))
    for k, p in enumerate(h.payloads):
        out.append(f"  payload {k + 1}: {p.mass:.6g} kg at ({', '.join(f'{v * 1e3:.6g}' for v in p.com)}) mm"
                   + (f" ({p.name})" if p.name else ""))
    out.append(f"  moving body: {body.mass:.6g} kg, COM ({', '.join(f'{v * 1e3:.6g}' for v in body.com)}) mm, "
               f"principal inertia ({', '.join(f'{v * 1e6:.6g}' for v in np.linalg.eigvalsh(body.inertia))}) kg mm^2")
    if h.legs is None:
        out.append("  legs: massless")
    else:
        lg = h.legs
        out.append(f"  legs: {lg.total_mass.sum():.6g} kg in all" + (f" ({lg.name})" if lg.name else "")
                   + f"; cylinder {_per_leg_text(lg.cylinder_mass, 1, 'kg')} at {_per_leg_text(lg.cylinder_com, 1e3, 'mm')} from B_i, "
                   f"piston {_per_leg_text(lg.piston_mass, 1, 'kg')} at {_per_leg_text(lg.piston_com, 1e3, 'mm')} from A_i")
    if h.actuator is not None:
        act = h.actuator
        parts = []
        if act.friction is not None:
            parts.append(f"friction {_per_leg_text(act.friction.viscous, 1, 'N s/m')} + {_per_leg_text(act.friction.coulomb, 1, 'N')} Coulomb")
        if act.hydraulic is not None:
            parts.append(f"hydraulic bore {_per_leg_text(act.hydraulic.bore, 1e3, 'mm')}, rod {_per_leg_text(act.hydraulic.rod, 1e3, 'mm')}")
        if act.electric is not None:
            parts.append(f"electric lead {_per_leg_text(act.electric.lead, 1e3, 'mm')}, gear {_per_leg_text(act.electric.gear_ratio, 1, '')}")
        if act.limits is not None:
            import dataclasses

            set_limits = [k for k, v in dataclasses.asdict(act.limits).items() if v is not None]
            parts.append(f"ratings for {', '.join(set_limits)}")
        out.append("actuator: " + ("; ".join(parts) if parts else "no models") + (f" ({act.name})" if act.name else ""))
    out.append(f"gravity: ({', '.join(f'{v:.6g}' for v in cfg.gravity)}) m/s^2")
    out.append(f"motion: {cfg.describe_motion()}")
    if cfg.loads:
        for k, ld in enumerate(cfg.loads):
            f = "time series" if ld.samples > 1 else f"force ({', '.join(f'{v:.6g}' for v in ld.force[0])}) N, moment ({', '.join(f'{v:.6g}' for v in ld.moment[0])}) N m"
            out.append(f"load {k + 1}{' (' + ld.name + ')' if ld.name else ''}: {f} at ({', '.join(f'{v * 1e3:.6g}' for v in ld.point)}) mm, {ld.frame} frame")
    else:
        out.append("loads: none")
    return "\n".join(out)


@app.command("run")
def run_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML).", show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write the default plots.")] = True,
    fmt: Annotated[str, typer.Option("--format", help="Output formats, comma separated: the table as csv and/or "
                                                      "parquet (default csv), the plots as png, svg and/or pdf "
                                                      "(default png).")] = "png",
):
    """Analyse the hexapod and motion of CONFIG; write legs.csv, summary.json and plots to OUT.

    legs.csv is the time series (SI, units in the column names; legs.parquet with --format
    parquet, the same columns); summary.json gives per leg the min/max length, stroke used,
    peak speed, peak and RMS force and the worst condition number; lengths/speeds/forces plots
    are drawn against time.  The motion is built, analysed and written chunk by chunk, so memory
    stays flat however many samples it has.
    """
    import time as _time

    from .._version import __version__
    from .._files import write_text

    tables, formats = _formats(fmt, plots)
    _check_out(out, force)
    cfg = _load(config)
    if cfg.spec.motion is None:
        raise CliError(f"{config}: motion: missing; 'hexadyn run' needs a [motion] table (see docs/config.md)")
    n = cfg.motion_samples
    started = _time.perf_counter()
    plot_steps = len(formats) * 3 * max(n // 30, 1)
    with output_folder(out, force) as tmp, progress_bar(n + plot_steps, "analysing") as advance:
        summary, series = _write_tables(cfg, config, tmp, tables, advance)
        info = {
            "hexadyn_version": __version__,
            "config": str(config),
            "hexapod": cfg.hexapod.name,
            "moving_mass_kg": cfg.hexapod.moving_body.mass,
            "gravity_m_per_s2": cfg.gravity.tolist(),
            "motion": cfg.describe_motion(),
            **summary.as_dict(),
        }
        write_text(tmp / "summary.json", json.dumps(info, indent=2) + "\n")
        write_text(tmp / "config.toml", Path(config).read_text(encoding="utf-8"))
        if formats:
            _write_plots(cfg, tmp, series, formats, lambda: advance(max(n // 30, 1), description="plotting"))
        written = _names(tmp)
    worst = max(info["legs"], key=lambda leg: leg["peak_force_N"])
    typer.echo(f"peak force {worst['peak_force_N']:.6g} N (leg {worst['leg']}); worst condition number "
               f"{info['worst_condition_number']:.4g}")
    typer.echo(written_line(out, written, started))


#: The time series the run's plots are drawn from, at most this many samples (decimated).
PLOT_SAMPLES = 20_000
_PLOTTED = ("time", "leg_lengths", "leg_velocities", "leg_forces", "leg_stretch")


def _write_tables(cfg, config: Path, folder: Path, tables: list[str], advance):
    """Analyse the motion chunk by chunk, appending each chunk to ``legs.<fmt>`` in ``folder``.

    Returns the :class:`~hexadyn.dynamics.summary.LegSummary` of the whole motion and the
    decimated series for the plots (every ``stride``-th sample, at most about
    :data:`PLOT_SAMPLES`), the only things kept across chunks.
    """
    from contextlib import ExitStack

    from ..io.tables import table_file

    n = cfg.motion_samples
    stride = max(1, n // PLOT_SAMPLES)
    keep: dict[str, list] = {name: [] for name in _PLOTTED}
    summary = _summary(cfg)
    with ExitStack() as stack:
        writers = [stack.enter_context(table_file(folder / f"legs.{ext}", ext)) for ext in tables]
        offset = 0
        for res in _analyse_chunks(cfg, config, CHUNK):
            frame = res.to_dataframe()
            for write in writers:
                write(frame)
            del frame
            summary.add(res)
            sel = slice((-offset) % stride, None, stride)
            for name in keep:
                keep[name].append(getattr(res, name)[sel].copy())  # a copy: the chunk's arrays go
            offset += len(res)
            advance(len(res))
    return summary, keep


def _write_plots(cfg, folder: Path, series: dict, formats: list[str], step) -> None:
    """The lengths, speeds and forces plots of the decimated series, in each format."""
    from types import SimpleNamespace

    import numpy as np

    from ..viz.legs import plot_leg_time_series, save_figure

    data = SimpleNamespace(**{k: np.concatenate(v) for k, v in series.items()})
    for quantity, stem in (("length", "lengths"), ("speed", "speeds"), ("force", "forces")):
        handle = plot_leg_time_series(data, quantity, title=f"{cfg.hexapod.name}: cylinder {quantity}")
        for ext in formats:
            save_figure(handle.figure, folder / f"{stem}.{ext}", close=ext == formats[-1])
            step()


TABLES = ("csv", "parquet")
FIGURES = ("png", "svg", "pdf")


def _formats(fmt: str, plots: bool = True) -> tuple[list[str], list[str]]:
    """The table formats (default csv) and figure formats (default png; none without plots) of ``--format``.

    A parquet table needs pyarrow: checked here, before anything is computed or written.
    """
    formats = list(dict.fromkeys(f.strip().lower().lstrip(".") for f in fmt.split(",") if f.strip()))
    bad = [f for f in formats if f not in TABLES + FIGURES]
    if bad or not formats:
        raise CliError(f"--format: expected csv or parquet (the table) and png, svg or pdf (the plots), comma "
                       f"separated, got {fmt!r}")
    tables = [f for f in formats if f in TABLES] or ["csv"]
    figures = [f for f in formats if f in FIGURES] or ["png"]
    if "parquet" in tables:
        from ..io.tables import require_format

        require_format("parquet", "hexadyn run --format parquet")
    return tables, figures if plots else []


@app.command("reproduce")
def reproduce_cmd(
    paper: Annotated[str, typer.Argument(metavar="PAPER", help="Which paper: tanaka2015.", show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    neutral_height: Annotated[str, typer.Option(help="Neutral height of O' above O (assumed; with a unit).")] = "250 mm",
    samples_per_period: Annotated[int, typer.Option(help="Sample intervals per period of each sinusoid.")] = 400,
    gravity: Annotated[str, typer.Option(help="Gravity magnitude along -z (with a unit).")] = "9.80665 m/s^2",
    report: Annotated[bool, typer.Option("--report", help="Also write report.html (self-contained, offline; docs/report.md).")] = False,
):
    """Reproduce Figures 5-7 of the paper's Section 5: PNG and SVG, their data as CSV, and summary.md."""
    import time as _time

    from ..model import presets
    from ..papers import tanaka2015 as rep
    from .._files import write_text
    if paper != "tanaka2015":
        raise CliError(f"PAPER: unknown paper {paper!r}; valid: tanaka2015")
    h = quantity_option(neutral_height, "--neutral-height", "length")
    g = quantity_option(gravity, "--gravity", "acceleration")
    if samples_per_period < 200:
        raise CliError(f"--samples-per-period: must be >= 200 for smooth curves, got {samples_per_period}")
    _check_out(out, force)
    started = _time.perf_counter()
    hexapod = presets.tanaka2015(neutral_height=h)
    files = {name: [f"{name}.png", f"{name}.svg"] + [f"{k}.csv" for k in keys] for name, keys in rep.FIGURES.items()}
    with output_folder(out, force) as tmp, Forks() as forks:
        results = rep.run(hexapod, gravity=g, samples_per_period=samples_per_period)

        def tables():
            for key, res in results.items():
                res.to_csv(tmp / f"{key}.csv")
            write_text(tmp / "summary.md", rep.summary_markdown(results, hexapod, gravity=g,
                                                                 samples_per_period=samples_per_period, files=files))
            if report:
                write_text(tmp / "report.html", rep.report_for_reproduce(results, hexapod, gravity=g,
                                                                         samples_per_period=samples_per_period))

        def figure(name):
            fig, _ = rep.draw_figure(name, results)
            save_figure(fig, tmp / f"{name}.png", close=False)
            fig.set_layout_engine("none")  # keep the PNG's layout: the SVG does not compute it again
            save_figure(fig, tmp / f"{name}.svg")

        # child processes write the tables (while matplotlib loads here) and draw each figure
        forks.start(tables)
        from ..viz.legs import save_figure

        for name in rep.FIGURES:
            forks.start(lambda name=name: figure(name))
        with progress_bar(1 + len(rep.FIGURES), "writing tables and figures") as advance:
            forks.wait(advance)  # the bar after the forks: a child must not inherit its thread
        written = _names(tmp)
    typer.echo("Figs. 5-7 of Tanaka et al. (2015):")
    for case in rep.CASES:
        typer.echo(f"  {case.label:<10} {case.title.lstrip('(ab) '):<28} peak force {rep.peak_forces(results[case.key]).max():8.2f} N")
    typer.echo(written_line(out, written, started))


@config_app.command("dump")
def config_dump_cmd(
    preset: Annotated[Optional[str], typer.Argument(metavar="PRESET", help="Preset to write (see 'hexadyn presets').", show_default=False)] = None,
    config: Annotated[Optional[Path], typer.Option("--config", help="Write out the model of this config instead.")] = None,
    neutral_height: Annotated[Optional[str], typer.Option(help="Neutral height (with a unit) for the preset.")] = None,
    out: Annotated[Optional[Path], typer.Option("--out", "-o", help="File to write (default: stdout).")] = None,
    force: ForceOption = False,
):
    """Write a complete config (every joint, mass and inertia, SI) for a preset or a config."""
    from ..model import presets
    from ..io.config import dump_config
    from .._files import write_text

    if (preset is None) == (config is None):
        raise CliError("config dump: give a PRESET or --config FILE (one of them)")
    if config is not None:
        cfg = _load(config)
        text = dump_config(cfg.hexapod, gravity=cfg.gravity,
                           loads=[ld for ld in cfg.loads if ld.samples == 1], max_condition=cfg.max_condition)
    else:
        kwargs = {}
        if neutral_height is not None:
            kwargs["neutral_height"] = quantity_option(neutral_height, "--neutral-height", "length")
        try:
            hexapod = presets.get(preset, **kwargs)
        except KeyError as exc:
            raise CliError(f"PRESET: {exc.args[0]}") from None
        text = dump_config(hexapod)
    if out is None:
        sys.stdout.write(text)
        return
    if Path(out).exists() and not force:
        raise CliError(f"--out {out}: file exists; pass --force to overwrite it")
    write_text(out, text)
    typer.echo(f"wrote {out}")
