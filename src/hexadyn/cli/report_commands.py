"""Commands that show the analysis elsewhere: the HTML report and the MuJoCo export."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Annotated, Optional

import typer

from ..errors import HexadynError, SamplingWarning
from .commands import CliError, ForceOption, _in_config, _load, app, quantity_option


@app.command("report")
def report_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML) with a [motion].", show_default=False)],
    out: Annotated[Path, typer.Option("--out", "-o", help="HTML file to write.")] = Path("report.html"),
    force: ForceOption = False,
    force_limit: Annotated[Optional[str], typer.Option(help="Largest allowed leg force (with a unit), for the margins.")] = None,
    speed_limit: Annotated[Optional[str], typer.Option(help="Largest allowed leg speed (with a unit), for the margins.")] = None,
    max_frames: Annotated[int, typer.Option(help="Animation frames at most (the plotted data are not decimated).")] = 150,
    plotlyjs: Annotated[str, typer.Option(help="How plotly.js is embedded: gzip (about 2 MB; current browsers) or plain (4.8 MB; any browser).")] = "gzip",
):
    """Write a self-contained HTML report of CONFIG's analysis (opens offline in a browser).

    3D view and animation of the hexapod (legs coloured by force), time series of every leg
    quantity, stretch and force against the moved axis for sinusoids, a per-leg summary with
    margins against limits, the model's parameters and the assumptions.  A sample grid too
    coarse for the motion gets one warning line on stderr and a note in the report.  See
    docs/report.md.
    """
    from .._files import write_text
    from ..kinematics.sampling import undersampling_message
    from ..viz.report import report_from_config

    if plotlyjs not in ("gzip", "plain"):
        raise CliError(f"--plotlyjs: expected gzip or plain, got {plotlyjs!r}")
    if max_frames < 2:
        raise CliError(f"--max-frames: must be >= 2, got {max_frames}")
    limits = {}
    for name, text, dim in (("force_limit", force_limit, "force"), ("speed_limit", speed_limit, "speed")):
        if text is not None:
            limits[name] = quantity_option(text, f"--{name.replace('_', '-')}", dim)
            if not limits[name] > 0:
                raise CliError(f"--{name.replace('_', '-')}: must be positive, got {text!r}")
    if Path(out).exists() and not force:
        raise CliError(f"--out {out}: file exists; pass --force to overwrite it")
    cfg = _load(config)
    if cfg.motion_samples == 0:
        raise CliError(f"{config}: motion: missing; 'hexadyn report' needs a [motion] table (see docs/config.md)")
    if (message := undersampling_message(cfg.continuous_motion)) is not None:
        typer.echo(f"hexadyn: warning: {config}: motion: {message}", err=True)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SamplingWarning)  # said above, one line, and in the report
            text = report_from_config(cfg, max_frames=max_frames, plotlyjs=plotlyjs, **limits)
    except HexadynError as exc:
        raise _in_config(config, "motion", exc, cfg) from None
    write_text(out, text)
    typer.echo(f"wrote {out} ({Path(out).stat().st_size / 1e6:.2f} MB)")


export_app = typer.Typer(help="Export the hexapod to other tools.", no_args_is_help=True)
app.add_typer(export_app, name="export")


@export_app.command("mjcf")
def export_mjcf_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML).", show_default=False)],
    out: Annotated[Path, typer.Option("--out", "-o", help="MJCF (XML) file to write.")] = Path("hexapod.xml"),
    force: ForceOption = False,
    timestep: Annotated[str, typer.Option(help="MuJoCo integration step (with a unit).")] = "1 ms",
    joint: Annotated[str, typer.Option(help="Base joint of each leg: universal or ball.")] = "universal",
):
    """Write CONFIG's hexapod as a MuJoCo model (MJCF): legs with slide actuators, free
    platform, connect constraints closing the loops.  See docs/report.md."""
    from ..io.mjcf import write_mjcf

    if joint not in ("universal", "ball"):
        raise CliError(f"--joint: expected universal or ball, got {joint!r}")
    dt = quantity_option(timestep, "--timestep", "time")
    if not dt > 0:
        raise CliError(f"--timestep: must be positive, got {timestep!r}")
    if Path(out).exists() and not force:
        raise CliError(f"--out {out}: file exists; pass --force to overwrite it")
    cfg = _load(config)
    write_mjcf(out, cfg.hexapod, gravity=cfg.gravity, timestep=dt, joint=joint)
    typer.echo(f"wrote {out}: MuJoCo model of {cfg.hexapod.name} (6 legs, 6 connect constraints, 6 force actuators)")
