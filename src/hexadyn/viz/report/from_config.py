"""The report of a config: analyse its motion with the library, then build the page.

:func:`report_from_config` is the one place in the report that computes (the inverse
dynamics of the config's motion); long motions are plotted at every k-th sample
(:class:`_Decimated`) while the summary table keeps every sample.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ...errors import ArgumentError
from .page import _speed_limit, build_report
from .series import ReportSection, actuator_series, moved_axes, sampling_notice
from .tables import summary_table

__all__ = ["report_from_config"]


def report_from_config(cfg, *, max_samples: int = 50_000, **kwargs) -> str:
    """Analyse a :class:`~hexadyn.io.config.Config` (with a motion) and build its report.

    Motions longer than ``max_samples`` are plotted at every k-th sample (the summary table
    uses every sample).  A sample grid too coarse for the motion warns
    (:class:`~hexadyn.SamplingWarning`, from the inverse dynamics) and the report says so at
    the top of its section.  Other keywords go to :func:`build_report`.
    """
    from ...dynamics.inverse import inverse_dynamics
    from ...kinematics.sampling import undersampling_message

    if cfg.motion is None:
        raise ArgumentError("the config has no [motion]; a report needs one")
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
    message = undersampling_message(cfg.motion)
    section = ReportSection(title=f"{cfg.hexapod.name}: {cfg.path.name if cfg.path else 'config'}", result=plotted,
                            axes=axes, description=f"Motion: {cfg.describe_motion()}.",
                            warnings=() if message is None else (sampling_notice(message),))
    html_text = build_report(cfg.hexapod, [section], gravity=cfg.gravity, loads=cfg.loads,
                             max_condition=cfg.max_condition, assumptions=notes, modal=_modal(cfg), **kwargs)
    if plotted is not result:  # the summary must use every sample: rebuild its table
        limits = dict(force_limit=kwargs.get("force_limit"),
                      speed_limit=_speed_limit(cfg.hexapod, kwargs.get("speed_limit")))
        full = summary_table(cfg.hexapod, result, extra=actuator_series(result), **limits)
        part = summary_table(cfg.hexapod, plotted, extra=section.series(), **limits)
        if part not in html_text:  # never leave the summary of the plotted samples only
            raise RuntimeError("report_from_config: the summary table of the plotted samples was not found")
        html_text = html_text.replace(part, full, 1)
    return html_text


def _modal(cfg):
    """(modes at the neutral pose, lowest frequency along the motion, limit) with compliant legs, else None."""
    act = cfg.hexapod.actuator
    if act is None or not act.compliant:
        return None
    from ...design.stiffness import stiffness_along_motion
    from ...dynamics.modes import modes

    h = cfg.hexapod
    geometric = cfg.spec.stiffness.geometric if cfg.spec.stiffness is not None else True
    constant = tuple(ld for ld in cfg.loads if ld.samples == 1)
    res = modes(h, h.neutral_pose, geometric=geometric, loads=constant, gravity=cfg.gravity, max_condition=cfg.max_condition)
    trace = stiffness_along_motion(h, cfg.motion, loads=cfg.loads, gravity=cfg.gravity)
    return res, trace, cfg.design.limits.min_frequency


class _Decimated:
    """Every ``stride``-th sample of a result (the attributes the report reads).

    The actuator result, if any, is decimated whole (every per-sample array), so that the
    summary of the plotted samples sees the same quantities as that of the full result.
    """

    def __init__(self, result, stride: int):
        sel = slice(None, None, stride)
        for name in ("time", "pose", "leg_lengths", "leg_stretch", "leg_velocities", "leg_forces",
                     "condition_number"):
            setattr(self, name, np.asarray(getattr(result, name))[sel])
        act = getattr(result, "actuation", None)
        self.actuation = None if act is None else dataclasses.replace(act, **{
            f.name: value[sel] for f in dataclasses.fields(act)
            if isinstance(value := getattr(act, f.name), np.ndarray)})
