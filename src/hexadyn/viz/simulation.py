"""Figures of simulations: a forward-dynamics run, a tracking run (matplotlib).

Like :mod:`hexadyn.viz.legs`, every function takes the result and optional ``axes``, draws
labelled panels (units in brackets, legends "Cylinder 1" .. "Cylinder 6") and returns a
:class:`~hexadyn.viz.legs.PlotHandle`.  matplotlib is imported only when a function is called.
Data arrive in SI; the plots show mm, deg, N.
"""

from __future__ import annotations

import numpy as np

from ..dynamics.control import TrackingResult
from ..dynamics.forward import ForwardDynamicsResult
from ..kinematics.motion import AXES

__all__ = ["plot_forward_dynamics", "plot_tracking"]


def plot_forward_dynamics(result: ForwardDynamicsResult, *, axes=None, title: str | None = None):
    """Pose (mm, deg) and leg forces (N) against time, two panels; returns a PlotHandle."""
    from .legs import LEG_STYLES, PlotHandle, new_figure

    if axes is None:
        fig, ax = new_figure(2, 1, height=3.2)
        axes = ax[:, 0]
    lines = []
    ax0, ax1 = axes
    for j, (name, f, unit) in enumerate((("x", 1e3, "mm"), ("y", 1e3, "mm"), ("z", 1e3, "mm"),
                                         ("roll", np.degrees(1), "deg"), ("pitch", np.degrees(1), "deg"),
                                         ("yaw", np.degrees(1), "deg"))):
        base = result.pose[0, j] if len(result) else 0.0
        (line,) = ax0.plot(result.time, (result.pose[:, j] - base) * f, label=f"{name} - {name}(0) [{unit}]")
        lines.append(line)
    ax0.set_ylabel("pose change [mm, deg]")
    ax0.grid(True, alpha=0.3)
    ax0.legend(fontsize="small", ncols=3)
    for i in range(6):
        color, style = LEG_STYLES[i]
        (line,) = ax1.plot(result.time, result.leg_forces[:, i], color=color, linestyle=style, label=f"Cylinder {i + 1}")
        lines.append(line)
    ax1.set_xlabel("Time t [s]")
    ax1.set_ylabel("Cylinder force [N]")
    ax1.grid(True, alpha=0.3)
    leg = ax1.legend(fontsize="small", ncols=3)
    if title:
        ax0.set_title(title)
    return PlotHandle(ax0.figure, axes, lines, leg)


def plot_tracking(result: TrackingResult, *, axes=None, title: str | None = None):
    """Three panels: pose error (mm, deg), leg length error (mm), actuator forces (N)."""
    from .legs import LEG_STYLES, PlotHandle, new_figure

    if axes is None:
        _, ax = new_figure(3, 1, height=3.0)
        axes = ax[:, 0]
    lines = []
    e = result.pose_error
    for j, a in enumerate(AXES):
        f, unit = (1e3, "mm") if j < 3 else (np.degrees(1.0), "deg")
        (line,) = axes[0].plot(result.time, e[:, j] * f, label=f"{a} [{unit}]")
        lines.append(line)
    axes[0].set_ylabel("Pose error [mm, deg]")
    axes[0].legend(fontsize="small", ncols=3)
    for i in range(6):
        color, style = LEG_STYLES[i]
        (line,) = axes[1].plot(result.time, result.length_error[:, i] * 1e3, color=color, linestyle=style,
                               label=f"Cylinder {i + 1}")
        lines.append(line)
        (line,) = axes[2].plot(result.time, result.leg_forces[:, i], color=color, linestyle=style)
        lines.append(line)
    axes[1].set_ylabel("Length error [mm]")
    axes[1].legend(fontsize="small", ncols=3)
    axes[2].set_ylabel("Cylinder force [N]")
    axes[2].set_xlabel("Time t [s]")
    if result.actuator.force_limit is not None:
        for s in (1, -1):
            axes[2].axhline(s * result.actuator.force_limit.max(), color="k", linewidth=0.8, linestyle=":")
    for ax in axes:
        ax.grid(True, alpha=0.3)
    if title:
        axes[0].set_title(title)
    return PlotHandle(axes[0].figure, axes, lines, axes[1].get_legend())
