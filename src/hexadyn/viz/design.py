"""Figures of the design analyses: workspace slices, envelope chart, condition map, Pareto plot.

Like :mod:`hexadyn.viz.legs`, every function takes the data and an optional ``ax``, draws one
panel with units in every axis label, and returns a handle (:class:`DesignPlot`) holding the
figure, axes and artists.  matplotlib is imported only when a function is called (through
:mod:`hexadyn.viz.legs`).  Log axes are labelled with plain numbers (1, 2, 5, 10, ...).  Data arrive in SI;
the plots show mm, deg.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import ArgumentError

__all__ = ["DesignPlot", "plot_workspace_slice", "plot_condition_map", "plot_envelope", "envelope_figure",
           "plot_pareto", "BINDING_MARKERS"]

#: Marker of each binding limit in the envelope chart.
BINDING_MARKERS = {"stroke": "o", "joint": "s", "clearance": "D", "singular": "X", "frequency": "P", "stiffness": "*",
                   "speed": "^", "force": "v"}

_ANGULAR = ("roll", "pitch", "yaw")
_AXIS_NAMES = {"x": "surge x", "y": "sway y", "z": "heave z", "roll": "roll", "pitch": "pitch", "yaw": "yaw"}


@dataclass
class DesignPlot:
    """What a design plot function drew: ``figure``, ``axes``, its ``artists``, and the
    ``colorbar`` and ``legend`` where there is one."""

    figure: Any
    axes: Any
    artists: list = field(default_factory=list)
    colorbar: Any = None
    legend: Any = None


def _axes(ax):
    if ax is not None:
        return ax
    from .legs import new_figure

    _, axes = new_figure()
    return axes[0, 0]


def _plane(axis: str) -> tuple[int, int, int]:
    if axis not in ("x", "y", "z"):
        raise ArgumentError(f"axis: expected the normal of the slice, x, y or z, got {axis!r}")
    k = "xyz".index(axis)
    u, v = [j for j in range(3) if j != k]
    return k, u, v


def plot_workspace_slice(workspace, *, axis: str = "z", value: float | None = None, resolution: int = 200,
                         ax=None, title: str | None = None) -> DesignPlot:
    """The feasible region of a constant-orientation workspace on a plane (filled).

    ``workspace`` is a :class:`~hexadyn.design.WorkspaceResult`; ``axis`` the plane's normal,
    ``value`` its coordinate [m] (default: the neutral pose's).
    """
    k, iu, iv = _plane(axis)
    u, v, mask = workspace.slice(axis, value, resolution)
    ax = _axes(ax)
    at = workspace._check["neutral"][k] if value is None else value
    filled = ax.contourf(u * 1e3, v * 1e3, mask.astype(float), levels=[0.5, 1.5], colors=["tab:blue"], alpha=0.45)
    edge = ax.contour(u * 1e3, v * 1e3, mask.astype(float), levels=[0.5], colors=["tab:blue"], linewidths=1.2)
    ax.set_xlabel(f"{'xyz'[iu]} [mm]")
    ax.set_ylabel(f"{'xyz'[iv]} [mm]")
    ax.set_aspect("equal", adjustable="box")
    ax.grid(True, alpha=0.3)
    area = mask.mean() * (u[-1] - u[0]) * (v[-1] - v[0])
    ax.set_title(title or f"Workspace at {axis} = {at * 1e3:.1f} mm (area {area * 1e4:.4g} cm^2)")
    return DesignPlot(ax.figure, ax, [filled, edge])


def plot_condition_map(hexapod, workspace, *, axis: str = "z", value: float | None = None, resolution: int = 120,
                       length_scale: float | None = None, ax=None, title: str | None = None) -> DesignPlot:
    """Scaled condition number (2-norm, :func:`~hexadyn.design.scaled_condition_number`) on a
    workspace slice, log colour scale; infeasible points are left blank."""
    from matplotlib.colors import LogNorm

    from ..design import scaled_condition_number

    k, iu, iv = _plane(axis)
    u, v, mask = workspace.slice(axis, value, resolution)
    at = workspace._check["neutral"][k] if value is None else value
    U, V = np.meshgrid(u, v)
    cond = np.full(U.shape, np.nan)
    if mask.any():
        pts = np.zeros((int(mask.sum()), 6))
        pts[:, iu] = U[mask]
        pts[:, iv] = V[mask]
        pts[:, k] = at
        pts[:, 3:] = workspace.orientation
        cond[mask] = scaled_condition_number(hexapod, pts, length_scale=length_scale)
    ax = _axes(ax)
    finite = cond[np.isfinite(cond)]
    norm = LogNorm(vmin=max(finite.min(), 1.0), vmax=max(finite.max(), finite.min() * 1.01)) if finite.size else None
    mesh = ax.pcolormesh(u * 1e3, v * 1e3, np.ma.masked_invalid(cond), shading="auto", cmap="viridis", norm=norm)
    cb = ax.figure.colorbar(mesh, ax=ax, label="Scaled condition number [-]")
    if norm is not None:
        from .legs import plain_log_axis

        plain_log_axis(cb.ax.yaxis)
    ax.set_xlabel(f"{'xyz'[iu]} [mm]")
    ax.set_ylabel(f"{'xyz'[iv]} [mm]")
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(title or f"Condition number at {axis} = {at * 1e3:.1f} mm")
    return DesignPlot(ax.figure, ax, [mesh], colorbar=cb)


_QUANTITIES = {
    # quantity -> (column, label, unit (translation), unit (rotation))
    "amplitude": ("amplitude", "Amplitude", "mm", "deg"),
    "velocity": ("peak_velocity", "Peak velocity", "mm/s", "deg/s"),
    "acceleration": ("peak_acceleration", "Peak acceleration", "mm/s^2", "deg/s^2"),
}


def plot_envelope(envelope, *, quantity: str = "amplitude", kind: str = "translation", ax=None,
                  title: str | None = None, legend: bool = True) -> DesignPlot:
    """Motion envelope: largest amplitude (or peak velocity, acceleration) per axis against
    frequency, log-log; each point's marker names the limit that binds there.

    ``envelope`` is a :class:`~hexadyn.design.EnvelopeResult` (or its table); ``kind``
    selects the translational (mm) or rotational (deg) axes.
    """
    if quantity not in _QUANTITIES:
        raise ArgumentError(f"quantity: expected one of {', '.join(_QUANTITIES)}, got {quantity!r}")
    if kind not in ("translation", "rotation"):
        raise ArgumentError(f"kind: expected translation or rotation, got {kind!r}")
    table = getattr(envelope, "table", envelope)
    column, label, tunit, runit = _QUANTITIES[quantity]
    unit, factor = (runit, float(np.degrees(1.0))) if kind == "rotation" else (tunit, 1e3)
    axes = [a for a in dict.fromkeys(table.axis) if (a in _ANGULAR) == (kind == "rotation")]
    ax = _axes(ax)
    artists = []
    for a in axes:
        rows = table[table.axis == a].sort_values("frequency_Hz")
        f = rows.frequency_Hz.to_numpy(float)
        y = rows[column].to_numpy(float) * factor
        (line,) = ax.plot(f, np.where(y > 0, y, np.nan), label=_AXIS_NAMES.get(a, a), linewidth=1.5)
        artists.append(line)
        for binding, marker in BINDING_MARKERS.items():
            sel = (rows.binding == binding).to_numpy() & (y > 0)
            if sel.any():
                artists.append(ax.plot(f[sel], y[sel], linestyle="none", marker=marker, color=line.get_color(),
                                       markersize=6)[0])
    from .legs import legend_outside, plain_log_axis

    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_axis(ax.xaxis)
    plain_log_axis(ax.yaxis)
    ax.set_xlabel("Frequency [Hz]")
    ax.set_ylabel(f"{label} [{unit}]")
    ax.grid(True, which="both", alpha=0.3)
    if title:
        ax.set_title(title)
    leg = None
    if legend and axes:
        from matplotlib.lines import Line2D

        seen = [b for b in BINDING_MARKERS if b in set(table.binding)]
        handles = [ln for ln in artists if ln.get_label() and not ln.get_label().startswith("_")]
        handles += [Line2D([], [], linestyle="none", marker=BINDING_MARKERS[b], color="0.3", label=f"limit: {b}") for b in seen]
        leg = legend_outside(ax, handles=handles, labels=[h.get_label() for h in handles])
    return DesignPlot(ax.figure, ax, artists, legend=leg)


def envelope_figure(envelope, *, title: str | None = None) -> DesignPlot:
    """The whole chart: amplitude, peak velocity and peak acceleration (rows) for the
    translational and rotational axes (columns) present."""
    from .legs import new_figure

    table = getattr(envelope, "table", envelope)
    kinds = [k for k in ("translation", "rotation") if any((a in _ANGULAR) == (k == "rotation") for a in set(table.axis))]
    fig, axes = new_figure(3, len(kinds), width=6.0, height=3.6)
    artists = []
    for j, kind in enumerate(kinds):
        for i, quantity in enumerate(_QUANTITIES):
            h = plot_envelope(table, quantity=quantity, kind=kind, ax=axes[i, j], legend=(i == 0),
                              title=f"{kind.capitalize()}" if i == 0 else None)
            artists.extend(h.artists)
    if title:
        fig.suptitle(title)
    return DesignPlot(fig, axes, artists)


def plot_pareto(table, x: str, y: str, *, mask=None, xlabel: str | None = None, ylabel: str | None = None,
                ax=None, title: str | None = None) -> DesignPlot:
    """Scatter of a sweep table, ``x`` against ``y`` columns, with the Pareto front (``mask``,
    from :func:`~hexadyn.design.sweep.pareto_front`) highlighted and joined.

    Axis labels default to the column names, whose suffix gives the unit
    (``workspace_volume_m3`` -> ``workspace volume [m^3]``).
    """
    for c in (x, y):
        if c not in table.columns:
            raise KeyError(f"plot_pareto: no column {c!r}; columns: {', '.join(map(str, table.columns))}")
    ax = _axes(ax)
    xs, ys = table[x].to_numpy(float), table[y].to_numpy(float)
    artists = [ax.scatter(xs, ys, s=14, color="0.6", label="all designs")]
    if mask is not None:
        mask = np.asarray(mask, dtype=bool)
        order = np.argsort(xs[mask])
        artists.append(ax.plot(xs[mask][order], ys[mask][order], "-o", color="tab:red", markersize=5,
                               label="Pareto front")[0])
    ax.set_xlabel(xlabel or _label(x))
    ax.set_ylabel(ylabel or _label(y))
    ax.grid(True, alpha=0.3)
    if title:
        ax.set_title(title)
    from .legs import legend_outside

    leg = legend_outside(ax)
    return DesignPlot(ax.figure, ax, artists, legend=leg)


_UNIT_TEXT = {"m3": "m^3", "m": "m", "rad": "rad", "kg": "kg", "N": "N", "Hz": "Hz", "s": "s"}


def _label(column: str) -> str:
    for suffix, unit in _UNIT_TEXT.items():
        if column.endswith("_" + suffix):
            return f"{column[: -len(suffix) - 1].replace('_', ' ')} [{unit}]"
    return f"{column.replace('_', ' ')} [-]"
