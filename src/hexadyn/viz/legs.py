"""Figures of leg results (matplotlib, imported only here; the backend is the user's choice).

Every function takes the data to draw and an optional ``ax``, draws one panel with labelled
axes (units in brackets) and a legend "Cylinder 1" .. "Cylinder 6" beside the axes (never over
the data; coinciding curves share one entry, "Cylinders 1 and 6 (coincide)"), and returns a
:class:`PlotHandle` holding the figure, axes, lines and legend, so callers can restyle
without re-plotting.  Data arrive in SI; the plots show mm, deg, N.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._arrays import as_choice
from ..errors import ShapeError

__all__ = ["PlotHandle", "plot_legs", "plot_leg_time_series", "new_figure", "save_figure", "coinciding_legs",
           "leg_legend", "legend_outside", "plain_log_axis", "LEG_STYLES", "QUANTITIES", "AXIS_LABELS"]

import matplotlib.pyplot as plt
from matplotlib.ticker import Locator, MaxNLocator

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
    leg = leg_legend(ax, lines, values) if legend else None
    return PlotHandle(ax.figure, ax, lines, leg)


def coinciding_legs(values: np.ndarray, *, rtol: float = 2e-3) -> list[tuple[list[int], float]]:
    """Groups of legs (0-based, in order) whose curves coincide in a plot, with how closely.

    Two legs coincide when their values (N, 6) differ nowhere by more than ``rtol`` times the
    span of ``values`` (the plotted range; 0.2 % is below a line width), e.g. legs paired by
    the platform's symmetry under surge, or nearly so under yaw when the joint coordinates
    are rounded.  Returns ``(legs, largest difference / span)`` per group.
    """
    values = np.asarray(values, dtype=float)
    finite = values[np.isfinite(values)]
    span = float(finite.max() - finite.min()) if finite.size else 0.0
    groups: list[tuple[list[int], float]] = []
    for i in range(values.shape[1]):
        for k, (g, worst) in enumerate(groups):
            a, b = values[:, i], values[:, g[0]]
            same_nan = np.isnan(a) == np.isnan(b)
            diff = np.abs(a - b)[~np.isnan(a) & ~np.isnan(b)]
            d = float(diff.max()) if diff.size else 0.0
            if same_nan.all() and d <= rtol * span:
                groups[k] = (g + [i], max(worst, d / span if span > 0 else 0.0))
                break
        else:
            groups.append(([i], 0.0))
    return groups


def _group_label(group: list[int], worst: float) -> str:
    names = [str(i + 1) for i in group]
    if len(names) == 1:
        return f"Cylinder {names[0]}"
    how = "coincide" if worst <= 1e-9 else f"coincide to {_round_up(worst * 100)}%"
    return f"Cylinders {', '.join(names[:-1])} and {names[-1]} ({how})"


def _round_up(x: float) -> str:
    """``x`` rounded up to one significant digit, as text (0.0743 -> '0.08')."""
    e = int(np.floor(np.log10(x)))
    return f"{np.ceil(x / 10.0 ** e) * 10.0 ** e:.{max(0, -e)}f}"


def legend_outside(ax, handles=None, labels=None, **kwargs):
    """A legend to the right of ``ax``, outside it, so it never covers data."""
    options = {"loc": "upper left", "bbox_to_anchor": (1.02, 1.0), "borderaxespad": 0.0, "fontsize": "small"}
    options.update(kwargs)
    if handles is None:
        return ax.legend(**options)
    return ax.legend(handles, labels, **options)


def leg_legend(ax, lines: list, values: np.ndarray, **kwargs):
    """The legend of six leg curves ``lines`` drawn from ``values`` (N, 6), outside ``ax``:
    one entry per group of coinciding curves ("Cylinders 1 and 6 (coincide)"), whose curves
    take the style of the group's first leg."""
    groups = coinciding_legs(values)
    for g, _ in groups:  # a group is drawn in its first leg's style, as its legend entry shows
        for i in g[1:]:
            lines[i].set_color(lines[g[0]].get_color())
            lines[i].set_linestyle(lines[g[0]].get_linestyle())
    return legend_outside(ax, [lines[g[0]] for g, _ in groups], [_group_label(g, w) for g, w in groups], **kwargs)


def _plain_number(x: float, _pos=None) -> str:
    return f"{x:.6g}"


class _PlainLogLocator(Locator):
    """Ticks of a log axis at 1, 2, 5 x 10^k; where fewer than 3 of those fall in view (a
    narrow range), evenly spaced round numbers instead (1.7 to 2.4 gets 1.8, 2, 2.2, 2.4)."""

    def __call__(self):
        lo, hi = self.axis.get_view_interval()
        return self.tick_values(lo, hi)

    def tick_values(self, vmin, vmax):
        lo, hi = sorted((float(vmin), float(vmax)))
        if not (hi > 0 and np.isfinite(hi)):
            return np.array([])
        lo = max(lo, hi * 1e-12)
        k = np.arange(np.floor(np.log10(lo)) - 1, np.ceil(np.log10(hi)) + 2)
        ticks = np.sort(np.concatenate([m * 10.0 ** k for m in (1.0, 2.0, 5.0)]))
        inside = ticks[(ticks >= lo * (1 - 1e-9)) & (ticks <= hi * (1 + 1e-9))]
        if inside.size >= 3:
            return inside
        even = MaxNLocator(nbins=5, steps=[1, 2, 2.5, 5, 10]).tick_values(lo, hi)
        return even[(even > 0) & (even >= lo * (1 - 1e-9)) & (even <= hi * (1 + 1e-9))]


def plain_log_axis(axis) -> None:
    """Label a log-scaled matplotlib ``axis`` (``ax.xaxis``, ``ax.yaxis``, a colorbar's) with
    plain numbers: 0.1, 0.2, 0.5, 1, 2, 5, 10, ... (no "6x10^1"); minor ticks unlabelled."""
    from matplotlib.ticker import FuncFormatter, NullFormatter

    axis.set_major_locator(_PlainLogLocator())
    axis.set_major_formatter(FuncFormatter(_plain_number))
    axis.set_minor_formatter(NullFormatter())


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
