"""``hexadyn modes``: natural frequencies, damping ratios and mode shapes (see docs/stiffness.md)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import HexadynError
from .commands import ForceOption, OutOption, _check_out, _in_config, _load, _names, app, output_folder, written_line


@app.command("modes")
def modes_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML) with leg stiffness ([stiffness]).",
                                           show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write the mode-shape and frequency PNGs.")] = True,
):
    """Modes of CONFIG's hexapod at its neutral pose: frequencies, damping ratios and mode
    shapes to modes.csv and modes.json, the mode shapes on the 3D hexapod (mode_shapes.png);
    with a [motion], the lowest natural frequency along it (lowest_frequency.csv, .png).
    See docs/stiffness.md."""
    from .. import design
    from ..dynamics.modes import modes
    from ..io.modal import write_modal_outputs

    _check_out(out, force)
    cfg = _load(config)
    h = cfg.hexapod
    geometric = cfg.spec.stiffness.geometric if cfg.spec.stiffness is not None else True
    constant = tuple(ld for ld in cfg.loads if ld.samples == 1)
    try:
        res = modes(h, h.neutral_pose, geometric=geometric, loads=constant, gravity=cfg.gravity,
                    max_condition=cfg.max_condition)
        trace = None
        if cfg.motion is not None:
            trace = design.stiffness_along_motion(h, cfg.motion, loads=cfg.loads, gravity=cfg.gravity)
    except HexadynError as exc:
        raise _in_config(config, "stiffness", exc) from None
    limit = cfg.design.limits.min_frequency
    with output_folder(out, force) as tmp:
        write_modal_outputs(tmp, res, trace)
        if plots:
            from ..viz.legs import save_figure
            from ..viz.modes import plot_lowest_frequency, plot_mode_shapes

            save_figure(plot_mode_shapes(h, res, title=f"{h.name}: modes at the neutral pose").figure,
                        tmp / "mode_shapes.png")
            if trace is not None:
                save_figure(plot_lowest_frequency(trace, limit=limit, title=f"{h.name}: lowest natural frequency").figure,
                            tmp / "lowest_frequency.png")
        written = _names(tmp)
    typer.echo(f"modes of {h.name} at the neutral pose:")
    for j in range(6):
        f, z = res.frequencies[j], res.damping_ratios[j]
        shown = f"{f:10.4g} Hz" if f == f else "  unstable  "
        typer.echo(f"  {j + 1}  {shown}  damping {z:.3g}  {res.labels[j]}" if z == z else f"  {j + 1}  {shown}  {res.labels[j]}")
    if trace is not None:
        worst = trace.minimum()
        typer.echo(f"lowest natural frequency along the motion: {worst['lowest_frequency_Hz']:.4g} Hz at "
                   f"t = {worst['time_lowest_frequency_s']:.4g} s" + (f" (limit {limit:.4g} Hz)" if limit else ""))
    typer.echo(written_line(out, written))
