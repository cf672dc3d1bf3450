"""Figures of leg results (matplotlib, imported only here; the Agg backend unless one is set).

Every function takes the data to draw and an optional ``ax``, draws one panel with labelled
axes (units in brackets) and a legend "Cylinder 1" .. "Cylinder 6", and returns a
:class:`PlotHandle` holding the figure, axes, lines and legend, so callers can restyle
without re-plotting.  Data arrive in SI; the plots show mm, deg, N.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._arrays import as_choice
from ..errors import ShapeError

__all__ = ["PlotHandle", "plot_legs", "plot_leg_time_series", "new_figure", "save_figure",
           "LEG_STYLES", "QUANTITIES", "AXIS_LABELS"]

if "MPLBACKEND" not in os.environ:
    import matplotlib

    matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

#: One (colour, line style) per leg: overlapping legs (1, 3, 5 under yaw) stay visible.
LEG_STYLES = (
    ("tab:blue", "-"),
    ("tab:orange", "--"),
    ("tab:green", "-."),
    ("tab:red", ":"),
    ("tab:purple", (0, (5, 1.5, 1, 1.5, 1, 1.5))),
    ("tab:brown", (0, (8, 2))),
)

#: quantity -> (label, SI-to-display factor, display unit)
QUANTITIES = {
    "length": ("Cylinder length", 1e3, "mm"),
    "stretch": ("Cylinder stretch", 1e3, "mm"),
    "speed": ("Cylinder speed", 1e3, "mm/s"),
    "force": ("Cylinder force", 1.0, "N"),
}

#: abscissa -> (label, SI-to-display factor)
AXIS_LABELS = {
    "time": ("Time t [s]", 1.0),
    "x": ("Surge x [mm]", 1e3),
    "y": ("Sway y [mm]", 1e3),
    "z": ("Heave z [mm]", 1e3),
    "roll": ("Roll \u03c6 [deg]", float(np.degrees(1.0))),
    "pitch": ("Pitch \u03b8 [deg]", float(np.degrees(1.0))),
    "yaw": ("Yaw \u03c8 [deg]", float(np.degrees(1.0))),
}


@dataclass
class PlotHandle:
    """What a plot function drew: ``figure``, ``axes``, one line per leg, the ``legend``."""

    figure: Any
    axes: Any
    lines: list
    legend: Any


def new_figure(nrows: int = 1, ncols: int = 1, *, width: float = 7.0, height: float = 4.5, **kwargs):
    """A figure and its axes (``plt.subplots``) sized for reports."""
    fig, axes = plt.subplots(nrows, ncols, figsize=(width * ncols, height * nrows), squeeze=False,
                             layout="constrained", **kwargs)
    return fig, axes


def plot_legs(abscissa: np.ndarray, values: np.ndarray, *, quantity: str, against: str = "time",
              ax=None, title: str | None = None, legend: bool = True) -> PlotHandle:
    """Draw one curve per leg: ``values`` (N, 6) [SI] against ``abscissa`` (N,) [SI].

    Parameters
    ----------
    abscissa : ndarray, shape (N,)
        Time [s] or a pose component [m or rad], named by ``against``.
    values : ndarray, shape (N, 6)
        Leg quantity in SI, named by ``quantity`` (one of :data:`QUANTITIES`).
    against : str
        One of :data:`AXIS_LABELS` ("time", "x", ..., "yaw").
    ax : matplotlib Axes, optional
        Drawn into if given, else a new figure is made.
    """
    quantity = as_choice(quantity, "quantity", tuple(QUANTITIES))
    against = as_choice(against, "against", tuple(AXIS_LABELS))
    values = np.asarray(values, dtype=float)
    abscissa = np.asarray(abscissa, dtype=float)
    if values.ndim != 2 or values.shape[1] != 6 or abscissa.shape != values.shape[:1]:
        raise ShapeError(f"expected abscissa (N,) and values (N, 6), got {abscissa.shape} and {values.shape}")
    if ax is None:
        _, axes = new_figure()
        ax = axes[0, 0]
    label, factor, unit = QUANTITIES[quantity]
    xlabel, xfactor = AXIS_LABELS[against]
    lines = []
    for i in range(6):
        color, style = LEG_STYLES[i]
        (line,) = ax.plot(abscissa * xfactor, values[:, i] * factor, color=color, linestyle=style,
                          linewidth=1.6, label=f"Cylinder {i + 1}")
        lines.append(line)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(f"{label} [{unit}]")
    ax.grid(True, alpha=0.3)
    if title:
        ax.set_title(title)
    leg = ax.legend(loc="best", fontsize="small", ncols=2) if legend else None
    return PlotHandle(ax.figure, ax, lines, leg)


def plot_leg_time_series(result, quantity: str, *, ax=None, title: str | None = None) -> PlotHandle:
    """``plot_legs`` of an :class:`~hexadyn.InverseDynamicsResult` (or any object with
    ``time``, ``leg_lengths``, ``leg_velocities``, ``leg_forces``, ``leg_stretch``) against time."""
    data = {"length": result.leg_lengths, "stretch": result.leg_stretch,
            "speed": result.leg_velocities, "force": result.leg_forces}
    quantity = as_choice(quantity, "quantity", tuple(data))
    return plot_legs(result.time, data[quantity], quantity=quantity, against="time", ax=ax, title=title)


def save_figure(figure, path, *, dpi: int = 150, close: bool = True) -> None:
    """Save ``figure`` atomically to ``path`` (format from the suffix); close it if ``close``."""
    from pathlib import Path

    from .._files import atomic_path

    p = Path(path)
    try:
        with atomic_path(p) as tmp:
            figure.savefig(tmp, format=p.suffix.lstrip(".").lower(), dpi=dpi)
    finally:
        if close:
            plt.close(figure)
