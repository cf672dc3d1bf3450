"""The report's 2D plotly figures: leg time series with linked hover, and the paper's plots.

The data are plotted in full, as float32 base64 typed arrays (7 significant digits); a
uniform time axis is stored as ``x0``/``dx`` instead of an array.  plotly is imported on
call.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ...errors import ArgumentError
from .series import _AXES, _AXIS_DISPLAY, LegSeries

__all__ = ["LEG_COLORS", "time_series_figure", "paper_figure"]

#: Leg colours (matplotlib's tab10, as in :mod:`hexadyn.viz.legs`) and dash styles.
LEG_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
_LEG_DASH = ("solid", "dash", "dashdot", "dot", "longdashdot", "longdash")


def _f32(values) -> np.ndarray:
    """Display data as float32 (7 significant digits; base64 typed arrays in the JSON)."""
    return np.ascontiguousarray(np.asarray(values, dtype=np.float64).astype(np.float32))


def _time_axis(time: np.ndarray) -> dict:
    """``x0``/``dx`` for a uniform time base (no array stored), else the array itself."""
    t = np.asarray(time, dtype=np.float64)
    if t.size >= 2:
        dt = np.diff(t)
        if np.all(np.abs(dt - dt.mean()) <= 1e-9 * max(abs(dt.mean()), 1e-300)):
            return {"x0": float(t[0]), "dx": float(dt.mean())}
    return {"x": t}


def time_series_figure(result, extra: Sequence[LegSeries] = (), *, title: str = ""):
    """Leg lengths, speeds, forces (and any ``extra`` series) against time, one row each.

    All rows share one time axis: hovering shows every row's values at that time (linked
    hover) and zooming one zooms all.  One legend entry per leg toggles it in every row.
    """
    import plotly.graph_objects as go

    rows = [("length", "Length", "mm", 1e3, result.leg_lengths),
            ("speed", "Speed", "mm/s", 1e3, result.leg_velocities),
            ("force", "Force", "N", 1.0, result.leg_forces)]
    rows += [(s.key, s.label, s.unit, s.scale, s.values) for s in extra]
    n_rows = len(rows)
    gap = 0.03
    h = (1.0 - gap * (n_rows - 1)) / n_rows
    taxis = _time_axis(result.time)
    fig = go.Figure()
    layout = {}
    for r, (key, label, unit, scale, values) in enumerate(rows):
        yname = "y" if r == 0 else f"y{r + 1}"
        top = 1.0 - r * (h + gap)
        layout["yaxis" if r == 0 else f"yaxis{r + 1}"] = dict(
            title=dict(text=f"{label} [{unit}]"), domain=[top - h, top], anchor="x", zeroline=True)
        values = np.asarray(values)
        for i in range(6):
            fig.add_trace(go.Scatter(
                **taxis, y=_f32(values[:, i] * scale), yaxis=yname, xaxis="x", mode="lines",
                name=f"Leg {i + 1}", legendgroup=f"leg{i + 1}", showlegend=r == 0,
                line=dict(color=LEG_COLORS[i], dash=_LEG_DASH[i], width=1.6),
                hovertemplate=f"{label} {i + 1}: %{{y:.4g}} {unit}<extra></extra>",
                meta=key,
            ))
    fig.update_layout(
        **layout,
        title=dict(text=title or "Leg time series"),
        height=230 * n_rows + 80,
        margin=dict(l=70, r=20, t=60, b=50),
        hovermode="x unified",
        hoversubplots="axis",
        xaxis=dict(title=dict(text="Time t [s]"), anchor="y" if n_rows == 1 else f"y{n_rows}",
                   showspikes=True, spikemode="across", spikesnap="cursor", spikethickness=1),
        legend=dict(orientation="h", x=0.0, y=1.0, yanchor="bottom", xanchor="left", entrywidth=70,
                    title=dict(text="click to hide/show a leg: ")),
        template="plotly_white",
    )
    return fig


def paper_figure(result, axis: str, *, title: str = ""):
    """The paper's plots (Tanaka et al. 2015, Figs. 5-7): (a) stretch and (b) force of each
    leg against the moved pose axis ``axis``."""
    import plotly.graph_objects as go
    from plotly.subplots import make_subplots

    if axis not in _AXIS_DISPLAY:
        raise ArgumentError(f"axis: expected one of {', '.join(_AXES)}, got {axis!r}")
    label, factor, unit = _AXIS_DISPLAY[axis]
    xs = _f32(np.asarray(result.pose)[:, _AXES.index(axis)] * factor)
    fig = make_subplots(rows=1, cols=2, subplot_titles=("(a) Leg stretch", "(b) Leg force"), horizontal_spacing=0.1)
    for c, (values, scale, ylabel) in enumerate(((result.leg_stretch, 1e3, "Stretch [mm]"),
                                                  (result.leg_forces, 1.0, "Force [N]"))):
        for i in range(6):
            fig.add_trace(go.Scatter(
                x=xs, y=_f32(np.asarray(values)[:, i] * scale), mode="lines", name=f"Leg {i + 1}",
                legendgroup=f"leg{i + 1}", showlegend=c == 0,
                line=dict(color=LEG_COLORS[i], dash=_LEG_DASH[i], width=1.6),
                hovertemplate=f"leg {i + 1}: %{{y:.4g}} at {label.split()[-1]} = %{{x:.4g}} {unit}<extra></extra>",
            ), row=1, col=c + 1)
        fig.update_xaxes(title_text=f"{label} [{unit}]", row=1, col=c + 1)
        fig.update_yaxes(title_text=ylabel, row=1, col=c + 1)
    fig.update_layout(title=dict(text=title or f"Stretch and force against {label}"), height=430,
                      margin=dict(l=70, r=20, t=80, b=50), template="plotly_white",
                      legend=dict(orientation="h", x=0, y=-0.18, xanchor="left", yanchor="top"))
    return fig
