"""The report of a config: analyse its motion with the library, then build the page.

:func:`report_from_config` is the one place in the report that computes (the inverse
dynamics of the config's motion); long motions are plotted at every k-th sample
(:class:`_Decimated`) while the summary table keeps every sample.
"""

from __future__ import annotations

import numpy as np

from .page import build_report
from .series import OPTIONAL_SERIES, ReportSection, moved_axes
from .tables import summary_table

__all__ = ["report_from_config"]


def report_from_config(cfg, *, max_samples: int = 50_000, **kwargs) -> str:
    """Analyse a :class:`~hexadyn.config.Config` (with a motion) and build its report.

    Motions longer than ``max_samples`` are plotted at every k-th sample (the summary table
    uses every sample).  Other keywords go to :func:`build_report`.
    """
    from ...dynamics.inverse import inverse_dynamics

    if cfg.motion is None:
        raise ValueError("the config has no [motion]; a report needs one")
    result = inverse_dynamics(cfg.hexapod, cfg.motion, loads=cfg.loads, gravity=cfg.gravity,
                              max_condition=cfg.max_condition)
    notes = list(kwargs.pop("assumptions", ()))
    n = len(result.time)
    sinusoidal = cfg.spec.motion is not None and cfg.spec.motion.file is None
    axes = moved_axes(result.pose) if sinusoidal else ()
    plotted = result
    if n > max_samples:
        stride = -(-n // max_samples)
        plotted = _Decimated(result, stride)
        notes.append(f"The motion has {n} samples: plots show every {stride}th sample; the summary table uses all.")
    if not sinusoidal and cfg.spec.motion is not None:
        notes.append(f"Sampled motion: velocities and accelerations from a {cfg.spec.motion.method} spline through the poses.")
    section = ReportSection(title=f"{cfg.hexapod.name}: {cfg.path.name if cfg.path else 'config'}", result=plotted,
                            axes=axes, description=f"Motion: {cfg.describe_motion()}.")
    html_text = build_report(cfg.hexapod, [section], gravity=cfg.gravity, loads=cfg.loads,
                             max_condition=cfg.max_condition, assumptions=notes, **kwargs)
    if plotted is not result:  # the summary must use every sample: rebuild its table
        full = summary_table(cfg.hexapod, result, force_limit=kwargs.get("force_limit"),
                             speed_limit=kwargs.get("speed_limit"), extra=section.series())
        part = summary_table(cfg.hexapod, plotted, force_limit=kwargs.get("force_limit"),
                             speed_limit=kwargs.get("speed_limit"), extra=section.series())
        html_text = html_text.replace(part, full, 1)
    return html_text


class _Decimated:
    """Every ``stride``-th sample of a result (the attributes the report reads)."""

    def __init__(self, result, stride: int):
        sel = slice(None, None, stride)
        for name in ("time", "pose", "leg_lengths", "leg_stretch", "leg_velocities", "leg_forces",
                     "condition_number"):
            setattr(self, name, np.asarray(getattr(result, name))[sel])
        act = getattr(result, "actuation", None)
        self.actuation = None
        if act is not None:
            from types import SimpleNamespace

            self.actuation = SimpleNamespace(limits=act.limits, **{
                a: (None if getattr(act, a, None) is None else np.asarray(getattr(act, a))[sel])
                for a, *_ in OPTIONAL_SERIES})
