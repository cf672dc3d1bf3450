"""The commands of ``hexadyn``: each loads its input, calls the library, writes outputs.

No physics here.  Heavy imports (the library, pandas, matplotlib) happen inside the commands
that need them, so ``hexadyn --version`` and ``hexadyn presets`` start fast.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Optional

import typer

from .._progress import progress_bar
from ..errors import HexadynError

__all__ = ["app", "CliError", "output_folder"]


class CliError(HexadynError, ValueError):
    """A bad command-line argument (an output folder in the way, a bad option value)."""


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
CHUNK = 100_000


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


def _check_out(out: Path, force: bool) -> Path:
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise CliError(f"--out {out}: exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise CliError(f"--out {out}: folder exists and is not empty; pass --force to overwrite its files")
    return out


@contextmanager
def output_folder(out: Path, force: bool):
    """Yield a temporary sibling folder; on success move its files into ``out``.

    A new (or empty) ``out`` is created by renaming the temporary folder; with ``--force`` an
    existing folder gets each file replaced atomically (other files are kept).  On failure or
    interrupt nothing is left behind: the temporary folder is removed, ``out`` is untouched,
    and the parent folders this run created for ``out`` are removed again.  Temporary folders
    of earlier runs into the same ``out`` that were killed (their process is gone) are removed
    first.  An operating-system error about the temporary folder is reported on ``--out``.
    """
    out = _check_out(out, force)
    created = _make_parents(out.parent, out)
    tmp = None
    try:
        _remove_stale(out)
        import secrets

        # named before it exists, so that an interrupt at any moment leaves nothing behind
        tmp = out.parent / f".{out.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
        try:
            tmp.mkdir(mode=0o700)
        except OSError as exc:
            raise CliError(f"--out {out}: cannot create the output folder in {out.parent} "
                           f"({exc.strerror or exc})") from None
        yield tmp
        _publish_modes(tmp)
        if out.is_dir() and not any(out.iterdir()):
            out.rmdir()
        if not out.exists():
            os.rename(tmp, out)
        else:
            for f in sorted(tmp.iterdir()):
                os.replace(f, out / f.name)
            tmp.rmdir()
    except OSError as exc:
        _discard(tmp, created)
        if isinstance(exc, BrokenPipeError) or tmp is None:
            raise
        message = _on_out(exc, tmp, out)
        if message is None:
            raise
        raise CliError(message) from None
    except BaseException:
        _discard(tmp, created)
        raise


def _make_parents(folder: Path, out: Path) -> list[Path]:
    """Create ``folder`` and its missing parents; return the ones created, deepest first."""
    missing = []
    p = folder
    while not p.exists() and p != p.parent:
        missing.append(p)
        p = p.parent
    made = []
    try:
        for d in reversed(missing):
            made.insert(0, d)  # before it exists: an interrupt in mkdir still removes it
            d.mkdir(exist_ok=True)
    except OSError as exc:
        _discard(None, made)
        raise CliError(f"--out {out}: cannot create the folder {d} ({exc.strerror or exc})") from None
    return made


def _discard(tmp: Path | None, created: list[Path]) -> None:
    """Remove the temporary folder and the (still empty) parents this run created."""
    if tmp is not None:
        shutil.rmtree(tmp, ignore_errors=True)
    for d in created:
        try:
            d.rmdir()
        except FileNotFoundError:
            continue
        except OSError:  # not empty: someone else's files are in it now
            break


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # exists, owned by someone else
        return True
    return True


#: Age after which a temporary output folder that names no process is taken for stale [s].
STALE_AFTER = 600.0


def _remove_stale(out: Path) -> None:
    """Remove ``.<out>.<pid>.<random>.tmp`` folders whose process is gone (a killed run), and
    older ``.<out>.<random>.tmp`` folders (no pid) untouched for :data:`STALE_AFTER` seconds."""
    import time

    prefix = f".{out.name}."
    try:
        candidates = [p for p in out.parent.iterdir()
                      if p.name.startswith(prefix) and p.name.endswith(".tmp") and p.is_dir()]
    except OSError:
        return
    for p in candidates:
        middle = p.name[len(prefix):-len(".tmp")]
        pid, _, rest = middle.partition(".")
        try:
            stale = (not _pid_alive(int(pid))) if pid.isdigit() and rest else \
                time.time() - p.stat().st_mtime > STALE_AFTER
        except OSError:
            continue
        if stale:
            shutil.rmtree(p, ignore_errors=True)


def _on_out(exc: OSError, tmp: Path, out: Path) -> str | None:
    """The message of an OS error about the temporary folder, told about ``out`` instead."""
    name = exc.filename
    if name is None:
        return None
    try:
        rel = Path(os.fspath(name)).resolve().relative_to(tmp.resolve())
    except (ValueError, OSError, TypeError):
        return None
    parts = [part for part in rel.parts]
    if parts and parts[-1].startswith(".") and parts[-1].endswith(".tmp"):  # an atomic write's temporary file
        parts[-1] = parts[-1][1:].rsplit(".", 2)[0]
    where = f"{out}/{'/'.join(parts)}" if parts else str(out)
    return f"--out {out}: cannot write {where} ({exc.strerror or exc})"


def _publish_modes(folder: Path) -> None:
    """Give the folder the mode the umask allows (mkdtemp makes it private)."""
    from .._files import umask

    folder.chmod(0o777 & ~umask())


def _load(config: Path):
    from ..io.config import load_config

    return load_config(config)


def _in_config(config: Path, key: str, exc: Exception) -> CliError:
    return CliError(f"{config}: {key}: {exc}")


def _analyse_chunks(cfg, config: Path, chunk: int):
    """Yield inverse-dynamics results over consecutive chunks of the motion.

    The motion is built chunk by chunk too (:meth:`Config.motion_chunks`), so memory stays
    bounded whatever its length.  A singular or unreachable sample is reported as if the whole
    motion had been run at once (same sample index and time), prefixed with the config file.
    """
    from .. import ExternalLoad, inverse_dynamics
    from ..errors import MemoryBudgetError, SingularPoseError, UnreachablePoseError

    n = cfg.motion_samples
    for start, piece in zip(range(0, n, chunk), cfg.motion_chunks(chunk)):
        stop = min(start + chunk, n)
        loads = [
            ld if ld.samples == 1 else ExternalLoad(ld.force[start:stop], ld.moment[start:stop] if ld.moment.shape[0] > 1 else ld.moment,
                                                    ld.point, ld.frame, ld.name)
            for ld in cfg.loads
        ]
        try:
            yield inverse_dynamics(cfg.hexapod, piece, loads=loads, gravity=cfg.gravity,
                                   max_condition=cfg.max_condition)
        except (SingularPoseError, UnreachablePoseError) as exc:
            if start:
                try:
                    inverse_dynamics(cfg.hexapod, cfg.motion, loads=cfg.loads, gravity=cfg.gravity,
                                     max_condition=cfg.max_condition)
                except (SingularPoseError, UnreachablePoseError) as full:
                    exc = full
                except MemoryBudgetError:  # too long to run at once: the chunk's report stands
                    pass
            raise _in_config(config, "motion", exc) from None
        except HexadynError as exc:
            raise _in_config(config, "load" if cfg.loads else "motion", exc) from None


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
    configs: Annotated[list[Path], typer.Argument(metavar="CONFIG...", help="Config file(s) (TOML).", show_default=False)],
):
    """Validate each CONFIG and print what it describes, or every problem found (exit 2).

    The motion is run through the inverse dynamics too, so unreachable or singular poses are
    reported (with leg, sample and time).  Problems go to stderr, one line each.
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
    cfg = _load(config)
    lines = [_describe(cfg)]
    if cfg.spec.motion is not None:
        from ..dynamics.summary import LegSummary

        summary = LegSummary()
        for res in _analyse_chunks(cfg, config, CHUNK):
            summary.add(res)
        d = summary.as_dict()
        lines.append("over the motion (every sample reachable and non-singular):")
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
    fmt: Annotated[str, typer.Option("--format", help="Plot file formats, comma separated (png, svg, pdf).")] = "png",
):
    """Analyse the hexapod and motion of CONFIG; write legs.csv, summary.json and plots to OUT.

    legs.csv is the time series (SI, units in the column names); summary.json gives per leg
    the min/max length, stroke used, peak speed, peak and RMS force and the worst condition
    number; lengths/speeds/forces plots are drawn against time.
    """
    import time as _time

    import numpy as np

    from .._version import __version__
    from .._files import atomic_path, write_text
    from ..dynamics.summary import LegSummary

    formats = _formats(fmt) if plots else []
    _check_out(out, force)
    cfg = _load(config)
    if cfg.spec.motion is None:
        raise CliError(f"{config}: motion: missing; 'hexadyn run' needs a [motion] table (see docs/config.md)")
    n = cfg.motion_samples
    stride = max(1, n // 20_000)
    keep: dict[str, list] = {"time": [], "leg_lengths": [], "leg_velocities": [], "leg_forces": [], "leg_stretch": []}
    summary = LegSummary()
    started = _time.perf_counter()
    with output_folder(out, force) as tmp, progress_bar(n + (len(formats) * 3 if plots else 0) * max(n // 30, 1), "analysing") as advance:
        with atomic_path(tmp / "legs.csv") as csv_tmp, open(csv_tmp, "w", newline="", encoding="utf-8") as fh:
            offset = 0
            for res in _analyse_chunks(cfg, config, CHUNK):
                res.to_dataframe().to_csv(fh, index=False, header=offset == 0, float_format="%.17g")
                summary.add(res)
                sel = slice((-offset) % stride, None, stride)
                for name in keep:
                    keep[name].append(getattr(res, name)[sel])
                offset += len(res)
                advance(len(res))
        info = summary.as_dict()
        info = {
            "hexadyn_version": __version__,
            "config": str(config),
            "hexapod": cfg.hexapod.name,
            "moving_mass_kg": cfg.hexapod.moving_body.mass,
            "gravity_m_per_s2": cfg.gravity.tolist(),
            "motion": cfg.describe_motion(),
            **info,
        }
        write_text(tmp / "summary.json", json.dumps(info, indent=2) + "\n")
        write_text(tmp / "config.toml", Path(config).read_text(encoding="utf-8"))
        if plots:
            from types import SimpleNamespace

            from ..viz.legs import plot_leg_time_series, save_figure

            data = SimpleNamespace(**{k: np.concatenate(v) for k, v in keep.items()})
            for quantity, stem in (("length", "lengths"), ("speed", "speeds"), ("force", "forces")):
                handle = plot_leg_time_series(data, quantity, title=f"{cfg.hexapod.name}: cylinder {quantity}")
                for ext in formats:
                    save_figure(handle.figure, tmp / f"{stem}.{ext}", close=ext == formats[-1])
                    advance(max(n // 30, 1), description="plotting")
    written = sorted(p.name for p in Path(out).iterdir())
    typer.echo(f"wrote {len(written)} files to {out} in {_time.perf_counter() - started:.2f} s: {', '.join(written)}")
    worst = max(info["legs"], key=lambda leg: leg["peak_force_N"])
    typer.echo(f"peak force {worst['peak_force_N']:.6g} N (leg {worst['leg']}); worst condition number "
               f"{info['worst_condition_number']:.4g}")


def _formats(fmt: str) -> list[str]:
    formats = [f.strip().lower().lstrip(".") for f in fmt.split(",") if f.strip()]
    bad = [f for f in formats if f not in ("png", "svg", "pdf")]
    if bad or not formats:
        raise CliError(f"--format: expected png, svg or pdf (comma separated), got {fmt!r}")
    return formats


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
    from .._files import write_dataframe, write_text
    from ..units import to_si

    if paper != "tanaka2015":
        raise CliError(f"PAPER: unknown paper {paper!r}; valid: tanaka2015")
    try:
        h = to_si(neutral_height, "length", default_unit="m")
    except ValueError as exc:
        raise CliError(f"--neutral-height: {exc}") from None
    try:
        g = to_si(gravity, "acceleration", default_unit="m/s^2")
    except ValueError as exc:
        raise CliError(f"--gravity: {exc}") from None
    if samples_per_period < 200:
        raise CliError(f"--samples-per-period: must be >= 200 for smooth curves, got {samples_per_period}")
    _check_out(out, force)
    started = _time.perf_counter()
    hexapod = presets.tanaka2015(neutral_height=h)
    files: dict[str, list[str]] = {}
    with output_folder(out, force) as tmp, progress_bar(len(rep.CASES) + 2 * len(rep.FIGURES) + 1, "computing") as advance:
        results = rep.run(hexapod, gravity=g, samples_per_period=samples_per_period)
        for key, res in results.items():
            write_dataframe(res.to_dataframe(), tmp / f"{key}.csv")
            advance()
        from ..viz.legs import save_figure

        for name, keys in rep.FIGURES.items():
            fig, _ = rep.draw_figure(name, results)
            save_figure(fig, tmp / f"{name}.png", close=False)
            advance(description="plotting")
            save_figure(fig, tmp / f"{name}.svg")
            advance()
            files[name] = [f"{name}.png", f"{name}.svg"] + [f"{k}.csv" for k in keys]
        write_text(tmp / "summary.md", rep.summary_markdown(results, hexapod, gravity=g,
                                                             samples_per_period=samples_per_period, files=files))
        if report:
            write_text(tmp / "report.html", rep.report_for_reproduce(results, hexapod, gravity=g,
                                                                     samples_per_period=samples_per_period))
        advance()
    typer.echo(f"wrote Figs. 5-7 of Tanaka et al. (2015) to {out} in {_time.perf_counter() - started:.2f} s")
    for case in rep.CASES:
        typer.echo(f"  {case.label:<10} {case.title.lstrip('(ab) '):<28} peak force {rep.peak_forces(results[case.key]).max():8.2f} N")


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
            from ..units import to_si

            try:
                kwargs["neutral_height"] = to_si(neutral_height, "length", default_unit="m")
            except ValueError as exc:
                raise CliError(f"--neutral-height: {exc}") from None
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
