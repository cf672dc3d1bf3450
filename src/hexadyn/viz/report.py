"""Self-contained HTML reports of an analysis, drawn with plotly and readable offline.

One file holds everything: the plotting library's JavaScript (no CDN, no network), a 3D view
of the hexapod with an animation of the motion (play/pause, a time slider, legs coloured by
their force), time series of every leg quantity with linked hover and a legend per leg, the
paper-style plots (stretch and force against the moved axis) for sinusoidal motions, a
summary table per leg with margins against limits, the model's parameters and every
assumption made.  See docs/report.md.

Size: the data are plotted in full (float32, base64 typed arrays; uniform time axes as
``x0``/``dx``); only the animation is decimated (``max_frames``).  The plotly.js bundle
(4.8 MB minified) is embedded gzip-compressed and base64-encoded by default (about 2.0 MB),
unpacked in the browser with the standard ``DecompressionStream`` (Chrome/Edge 80+, Firefox
113+, Safari 16.4+); ``plotlyjs="plain"`` embeds the minified bundle as is, for any browser.

Computation never happens here: the functions take :class:`~hexadyn.InverseDynamicsResult`
objects (or a config, analysed with the library) and only draw.
"""

from __future__ import annotations

import base64
import datetime as _dt
import gzip
import html
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from os import PathLike
from typing import Literal

import numpy as np

__all__ = [
    "LegSeries",
    "ReportSection",
    "OPTIONAL_SERIES",
    "actuator_series",
    "LEG_COLORS",
    "scene_figure",
    "time_series_figure",
    "paper_figure",
    "build_report",
    "write_report",
    "report_from_config",
    "report_for_reproduce",
]

#: Leg colours (matplotlib's tab10, as in :mod:`hexadyn.plotting`) and dash styles.
LEG_COLORS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
_LEG_DASH = ("solid", "dash", "dashdot", "dot", "longdashdot", "longdash")

#: Display of the pose axes: (label, SI-to-display factor, unit).
_AXIS_DISPLAY = {
    "x": ("Surge x", 1e3, "mm"),
    "y": ("Sway y", 1e3, "mm"),
    "z": ("Heave z", 1e3, "mm"),
    "roll": ("Roll \u03c6", float(np.degrees(1.0)), "deg"),
    "pitch": ("Pitch \u03b8", float(np.degrees(1.0)), "deg"),
    "yaw": ("Yaw \u03c8", float(np.degrees(1.0)), "deg"),
}
_AXES = tuple(_AXIS_DISPLAY)


@dataclass(frozen=True, eq=False)
class LegSeries:
    """One extra per-leg time series to plot (pressures, flows, motor torques, ...).

    Parameters
    ----------
    key : str
        Identifier (``"pressure"``).
    label : str
        Axis label without unit (``"Pressure"``).
    unit : str
        Display unit (``"bar"``).
    values : array_like, shape (N, 6)
        In SI, one column per leg, at the result's time samples.
    scale : float
        SI-to-display factor (1e-5 for Pa -> bar).
    limit : float or array_like, shape (6,), optional
        Largest allowed absolute value, SI; the summary table shows the margin.
    """

    key: str
    label: str
    unit: str
    values: np.ndarray
    scale: float = 1.0
    limit: float | np.ndarray | None = None

    def __post_init__(self):
        arr = np.asarray(self.values, dtype=np.float64)
        if arr.ndim != 2 or arr.shape[1] != 6:
            raise ValueError(f"LegSeries {self.key!r}: values must have shape (N, 6), got {arr.shape}")
        object.__setattr__(self, "values", arr)


#: Series of an actuator model drawn automatically when present (``result.actuation``, see
#: :mod:`hexadyn.actuators`): (attribute, key, label, display unit, SI-to-display factor,
#: name of the matching ``ActuatorLimits`` field or None).
OPTIONAL_SERIES = (
    ("force", "actuator_force", "Actuator force (with friction)", "N", 1.0, "force"),
    ("pressure", "pressure", "Pressure", "bar", 1e-5, "pressure"),
    ("flow", "flow", "Flow", "L/min", 6e4, None),
    ("motor_torque", "motor_torque", "Motor torque", "N m", 1.0, "torque"),
    ("motor_speed", "motor_speed", "Motor speed", "rpm", 60.0 / (2 * np.pi), "motor_speed"),
)


def actuator_series(result) -> list[LegSeries]:
    """The actuator model's per-leg series of ``result`` (none without a model)."""
    act = getattr(result, "actuation", None)
    if act is None:
        return []
    limits = getattr(act, "limits", None)
    out = []
    for attr, key, label, unit, scale, limit in OPTIONAL_SERIES:
        values = getattr(act, attr, None)
        if values is not None:
            lim = None if limits is None or limit is None else getattr(limits, limit, None)
            out.append(LegSeries(key, label, unit, values, scale, lim))
    return out


@dataclass(frozen=True, eq=False)
class ReportSection:
    """One analysed motion in a report.

    Parameters
    ----------
    title : str
    result : InverseDynamicsResult
    axes : tuple of str
        Pose axes moved by sinusoids ("x", ..., "yaw"): each gets the paper-style plots of
        stretch and force against it.
    description : str
        What the motion is (one line).
    extra_series : tuple of LegSeries
        Further per-leg series (added to those found on the result, see
        :data:`OPTIONAL_SERIES`).
    """

    title: str
    result: object
    axes: tuple[str, ...] = ()
    description: str = ""
    extra_series: tuple[LegSeries, ...] = field(default_factory=tuple)

    def series(self) -> list[LegSeries]:
        """Every extra series: those found on the result, then ``extra_series``."""
        return actuator_series(self.result) + list(self.extra_series)


# -- figures -----------------------------------------------------------------------------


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


def _ring(points: np.ndarray) -> np.ndarray:
    """The six joints in angular order about their centroid, closed: (7, 3)."""
    c = points.mean(axis=0)
    order = np.argsort(np.arctan2(points[:, 1] - c[1], points[:, 0] - c[0]))
    return np.vstack([points[order], points[order[:1]]])


def _fan(n: int) -> tuple[list[int], list[int], list[int]]:
    """Triangles of a fan over ring vertices 0..n-1 plus the centroid (index n)."""
    i = list(range(n))
    return i, [(k + 1) % n for k in i], [n] * n


def _poly_mesh(ring: np.ndarray) -> dict:
    pts = ring[:-1]
    c = pts.mean(axis=0)
    xyz = np.vstack([pts, c])
    return {"x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2]}


def _scene_state(hexapod, pose: np.ndarray, forces: np.ndarray, lengths: np.ndarray, scale: float) -> list[dict]:
    """Data of the moving traces at one pose: platform mesh, outline, legs, joints, frame O'."""
    from ..kinematics.rotation import rpy_matrix

    R = rpy_matrix(pose[3:])
    p = pose[:3]
    A = (p + hexapod.platform_joints @ R.T) * 1e3
    B = hexapod.base_joints * 1e3
    ring = _ring(A)
    mesh = _poly_mesh(ring)
    lx, ly, lz, lc, text = [], [], [], [], []
    for i in range(6):
        for P in (B[i], A[i]):
            lx.append(P[0]); ly.append(P[1]); lz.append(P[2])
            lc.append(float(forces[i]))
            text.append(f"leg {i + 1}: F = {forces[i]:.4g} N, L = {lengths[i] * 1e3:.2f} mm")
        lx.append(None); ly.append(None); lz.append(None); lc.append(0.0); text.append("")
    origin = p * 1e3
    axes = [np.vstack([origin, origin + R[:, k] * scale]) for k in range(3)]
    return [
        {"type": "mesh3d", **mesh},
        {"type": "scatter3d", "x": ring[:, 0], "y": ring[:, 1], "z": ring[:, 2]},
        {"type": "scatter3d", "x": lx, "y": ly, "z": lz, "line": {"color": lc}, "text": text},
        {"type": "scatter3d", "x": A[:, 0], "y": A[:, 1], "z": A[:, 2]},
        *({"type": "scatter3d", "x": ax[:, 0], "y": ax[:, 1], "z": ax[:, 2]} for ax in axes),
    ]


def _round(state: list[dict], digits: int = 3) -> list[dict]:
    """Animation frames carry rounded coordinates (0.001 mm): small and exact enough."""
    out = []
    for tr in state:
        t = dict(tr)
        for k in ("x", "y", "z"):
            v = t[k]
            t[k] = [None if a is None else round(float(a), digits) for a in v]
        if "line" in t:
            t["line"] = {"color": [round(c, 4) for c in t["line"]["color"]]}
        out.append(t)
    return out


def frame_indices(n: int, max_frames: int) -> np.ndarray:
    """Samples shown by the animation: at most ``max_frames``, evenly spread, both ends."""
    if n <= max_frames:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, max_frames).round().astype(int))


def scene_figure(hexapod, result, *, max_frames: int = 150, title: str = ""):
    """3D view of the hexapod with an animation of the motion (plotly Figure).

    Base and platform (joints numbered B_i, A_i), six legs coloured by their force (colour
    bar in N; positive pushes), base frame O and platform frame O' (x red, y green, z blue).
    Play/pause buttons and a time slider step through at most ``max_frames`` samples (the
    animation is decimated, the plots of the data are not).
    """
    import plotly.graph_objects as go

    time = np.asarray(result.time)
    F = np.asarray(result.leg_forces)
    L = np.asarray(result.leg_lengths)
    n = time.size
    idx = frame_indices(n, max_frames)
    fmax = float(np.nanmax(np.abs(F))) if np.isfinite(F).any() else 1.0
    fmax = fmax if fmax > 0 else 1.0
    size = hexapod.size * 1e3
    scale = 0.35 * size
    B = hexapod.base_joints * 1e3
    ring_b = _ring(B)
    static = [
        go.Mesh3d(**_poly_mesh(ring_b), i=_fan(6)[0], j=_fan(6)[1], k=_fan(6)[2], color="#9aa5b1", opacity=0.35,
                  name="base", hoverinfo="skip", showlegend=False),
        go.Scatter3d(x=ring_b[:, 0], y=ring_b[:, 1], z=ring_b[:, 2], mode="lines", line=dict(color="#52606d", width=4),
                     name="base", hoverinfo="skip", showlegend=False),
        go.Scatter3d(x=B[:, 0], y=B[:, 1], z=B[:, 2], mode="markers+text", text=[f"B{i + 1}" for i in range(6)],
                     textposition="bottom center", marker=dict(size=4, color="#323f4b"), name="base joints B_i",
                     hovertemplate="B%{text}: (%{x:.1f}, %{y:.1f}, %{z:.1f}) mm<extra></extra>".replace("B%{text}", "%{text}"),
                     showlegend=False),
    ]
    for k, color in enumerate(("#d62728", "#2ca02c", "#1f77b4")):
        e = np.zeros(3)
        e[k] = scale
        static.append(go.Scatter3d(x=[0, e[0]], y=[0, e[1]], z=[0, e[2]], mode="lines+text",
                                   text=["O" if k == 0 else "", "xyz"[k]], line=dict(color=color, width=5),
                                   hoverinfo="skip", showlegend=False, name=f"O {'xyz'[k]}"))
    n_static = len(static)

    def moving(state):
        mesh, ring, legs, joints, ax, ay, az = state
        return [
            go.Mesh3d(x=mesh["x"], y=mesh["y"], z=mesh["z"], i=_fan(6)[0], j=_fan(6)[1], k=_fan(6)[2],
                      color="#e4b363", opacity=0.45, name="platform", hoverinfo="skip", showlegend=False),
            go.Scatter3d(ring, mode="lines", line=dict(color="#8d6e29", width=4), name="platform",
                         hoverinfo="skip", showlegend=False),
            go.Scatter3d(x=legs["x"], y=legs["y"], z=legs["z"], mode="lines", name="legs", text=legs["text"],
                         hovertemplate="%{text}<extra></extra>", showlegend=False,
                         line=dict(color=legs["line"]["color"], width=9, colorscale="RdBu", reversescale=True,
                                   cmin=-fmax, cmax=fmax, showscale=True,
                                   colorbar=dict(title=dict(text="Leg force [N]<br>(+ pushes)"), len=0.75))),
            go.Scatter3d(joints, mode="markers+text", text=[f"A{i + 1}" for i in range(6)], textposition="top center",
                         marker=dict(size=4, color="#5c3c00"), name="platform joints A_i",
                         hovertemplate="%{text}<extra></extra>", showlegend=False),
            *(go.Scatter3d(a, mode="lines+text", text=["O'" if k == 0 else "", "xyz"[k] + "'"],
                           line=dict(color=c, width=5), hoverinfo="skip", showlegend=False)
              for k, (a, c) in enumerate(zip((ax, ay, az), ("#d62728", "#2ca02c", "#1f77b4")))),
        ]

    def state(k):
        return _round(_scene_state(hexapod, result.pose[k], F[k], L[k], scale))

    def strip(tr):
        return {key: v for key, v in tr.items() if key != "type"}

    first = [strip(tr) for tr in state(int(idx[0]))]
    fig = go.Figure(data=static + moving(first))
    moving_ids = list(range(n_static, len(fig.data)))
    frames, steps = [], []
    for k in idx:
        name = f"{time[k]:.6g}"
        st = state(int(k))
        data = []
        for tr in st:
            d = {key: v for key, v in tr.items() if key not in ("type", "text")}
            d["type"] = tr["type"]
            if "line" in d:
                d["line"] = dict(d["line"], cmin=-fmax, cmax=fmax, colorscale="RdBu", reversescale=True,
                                 width=9, showscale=True)
                d["text"] = tr["text"]
            data.append(d)
        frames.append(go.Frame(name=name, data=data, traces=moving_ids))
        steps.append(dict(method="animate", label=f"{time[k]:.2f}",
                          args=[[name], dict(mode="immediate", frame=dict(duration=0, redraw=True),
                                             transition=dict(duration=0))]))
    fig.frames = frames
    span = float(time[-1] - time[0]) if n > 1 else 0.0
    frame_ms = max(30, int(round(1e3 * span / max(len(idx) - 1, 1))))
    lo = np.vstack([B, (result.pose[:, :3].min(axis=0) * 1e3)]).min(axis=0) - 0.6 * scale
    hi = np.vstack([B, (result.pose[:, :3].max(axis=0) * 1e3)]).max(axis=0) + 0.6 * scale
    lo[2] = min(lo[2], -0.2 * scale)
    hi[2] = max(hi[2], (np.max(result.pose[:, 2]) * 1e3 + np.max(np.abs(hexapod.platform_joints[:, 2])) * 1e3) + 0.5 * scale)
    fig.update_layout(
        title=dict(text=title or "Hexapod (dimensions in mm)"),
        height=640,
        margin=dict(l=0, r=0, t=50, b=80),
        scene=dict(
            xaxis=dict(title=dict(text="x [mm]"), range=[lo[0], hi[0]]),
            yaxis=dict(title=dict(text="y [mm]"), range=[lo[1], hi[1]]),
            zaxis=dict(title=dict(text="z [mm]"), range=[lo[2], hi[2]]),
            aspectmode="manual",
            aspectratio=dict(x=1.0, y=float((hi[1] - lo[1]) / (hi[0] - lo[0])), z=float((hi[2] - lo[2]) / (hi[0] - lo[0]))),
            camera=dict(eye=dict(x=1.5, y=-1.5, z=0.9)),
        ),
        updatemenus=[dict(
            type="buttons", direction="left", x=0.0, y=0.0, xanchor="left", yanchor="top", pad=dict(t=40, r=10),
            showactive=False,
            buttons=[
                dict(label="\u25b6 Play", method="animate",
                     args=[None, dict(frame=dict(duration=frame_ms, redraw=True), fromcurrent=True,
                                      transition=dict(duration=0), mode="immediate")]),
                dict(label="\u275a\u275a Pause", method="animate",
                     args=[[None], dict(frame=dict(duration=0, redraw=False), mode="immediate",
                                        transition=dict(duration=0))]),
            ],
        )],
        sliders=[dict(active=0, steps=steps, x=0.16, len=0.84, y=0.0, yanchor="top", pad=dict(t=30),
                      currentvalue=dict(prefix="t = ", suffix=" s", visible=True),
                      transition=dict(duration=0))],
    )
    return fig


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
        raise ValueError(f"axis: expected one of {', '.join(_AXES)}, got {axis!r}")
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


# -- tables ------------------------------------------------------------------------------


def _per_leg(value, name: str) -> np.ndarray | None:
    if value is None:
        return None
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim == 0:
        arr = np.full(6, float(arr))
    if arr.shape != (6,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise ValueError(f"{name}: expected a positive number or 6 of them (one per leg), got {value!r}")
    return arr


def _cell(text: str, margin: float | None = None, limit: float | None = None, near: float = 0.1) -> str:
    cls = ""
    if margin is not None and np.isfinite(margin):
        if margin < 0:
            cls = ' class="over" title="over the limit"'
        elif limit is not None and margin < near * limit:
            cls = ' class="near" title="within 10 % of the limit"'
    return f"<td{cls}>{html.escape(text)}</td>"


def summary_table(hexapod, result, *, force_limit=None, speed_limit=None, extra: Sequence[LegSeries] = ()) -> str:
    """Per-leg summary as an HTML table: stroke, peak speed, peak and RMS force, margins.

    Margins are limit minus the value used (length: the smaller distance to either length
    limit); a negative margin (over the limit) is marked red, one within 10 % of the limit
    amber.
    """
    from ..dynamics.summary import LegSummary

    s = LegSummary()
    s.add(result)
    d = s.as_dict()["legs"]
    fl = _per_leg(force_limit, "force_limit")
    sl = _per_leg(speed_limit, "speed_limit")
    lim = hexapod.leg_limits
    L = np.asarray(result.leg_lengths)
    head = ["Leg", "Min length [mm]", "Max length [mm]", "Stroke used [mm]", "Length margin [mm]",
            "Peak speed [mm/s]", "Speed margin [mm/s]", "Peak force [N]", "at t [s]", "RMS force [N]",
            "Force margin [N]"]
    for s_ in extra:
        head += [f"Peak {s_.label.lower()} [{s_.unit}]", f"{s_.label} margin [{s_.unit}]"]
    rows = []
    for i, leg in enumerate(d):
        cells = [f"<th>{i + 1}</th>"]
        cells.append(_cell(f"{leg['min_length_m'] * 1e3:.2f}"))
        cells.append(_cell(f"{leg['max_length_m'] * 1e3:.2f}"))
        cells.append(_cell(f"{leg['stroke_used_m'] * 1e3:.2f}"))
        if lim is None:
            cells.append(_cell("no limits"))
        else:
            lo, hi = lim[i]
            margin = float(min(L[:, i].min() - lo, hi - L[:, i].max()))
            cells.append(_cell(f"{margin * 1e3:.2f}", margin, float(hi - lo)))
        cells.append(_cell(f"{leg['peak_speed_m_per_s'] * 1e3:.2f}"))
        if sl is None:
            cells.append(_cell("no limit"))
        else:
            m = float(sl[i] - leg["peak_speed_m_per_s"])
            cells.append(_cell(f"{m * 1e3:.2f}", m, float(sl[i])))
        cells.append(_cell(f"{leg['peak_force_N']:.3f}",
                           None if fl is None else float(fl[i] - leg["peak_force_N"]), None if fl is None else float(fl[i])))
        cells.append(_cell(f"{leg['peak_force_time_s']:.4g}"))
        cells.append(_cell(f"{leg['rms_force_N']:.3f}"))
        if fl is None:
            cells.append(_cell("no limit"))
        else:
            m = float(fl[i] - leg["peak_force_N"])
            cells.append(_cell(f"{m:.3f}", m, float(fl[i])))
        for s_ in extra:
            peak = float(np.nanmax(np.abs(s_.values[:, i])))
            sl_ = _per_leg(s_.limit, f"{s_.key} limit")
            cells.append(_cell(f"{peak * s_.scale:.4g}"))
            if sl_ is None:
                cells.append(_cell("no limit"))
            else:
                m = float(sl_[i] - peak)
                cells.append(_cell(f"{m * s_.scale:.4g}", m, float(sl_[i])))
        rows.append("<tr>" + "".join(cells) + "</tr>")
    cond = s.as_dict()
    return (
        '<table class="summary"><thead><tr>' + "".join(f"<th>{html.escape(h)}</th>" for h in head)
        + "</tr></thead><tbody>" + "\n".join(rows) + "</tbody></table>"
        + f'<p class="note">{d and len(result.time)} samples, t = {cond["time_span_s"][0]:.6g} .. '
        f'{cond["time_span_s"][1]:.6g} s; worst condition number of the leg Jacobian '
        f'{cond["worst_condition_number"]:.4g} (t = {cond["worst_condition_time_s"]:.4g} s).</p>'
    )


def _vec_mm(v) -> str:
    return "(" + ", ".join(f"{x * 1e3:.2f}" for x in v) + ")"


def parameters_html(hexapod, *, gravity=None, loads=(), max_condition=None, force_limit=None, speed_limit=None) -> str:
    """The model's parameters as HTML: joints, neutral pose, bodies, legs, gravity, loads."""
    from ..dynamics.inverse import STANDARD_GRAVITY, gravity_vector

    g = gravity_vector(STANDARD_GRAVITY if gravity is None else gravity)
    q = hexapod.neutral_pose
    out = [f"<p>Hexapod <b>{html.escape(hexapod.name)}</b>; neutral pose x = {q[0] * 1e3:.6g} mm, "
           f"y = {q[1] * 1e3:.6g} mm, z = {q[2] * 1e3:.6g} mm, roll = {np.rad2deg(q[3]):.6g} deg, "
           f"pitch = {np.rad2deg(q[4]):.6g} deg, yaw = {np.rad2deg(q[5]):.6g} deg.</p>"]
    out.append('<table class="params"><thead><tr><th>Leg</th><th>Base joint B<sub>i</sub> [mm] (frame O)</th>'
               "<th>Platform joint A<sub>i</sub> [mm] (frame O')</th><th>Neutral length [mm]</th>"
               "<th>Length limits [mm]</th><th>Force limit [N]</th><th>Speed limit [mm/s]</th></tr></thead><tbody>")
    fl = _per_leg(force_limit, "force_limit")
    sl = _per_leg(speed_limit, "speed_limit")
    for i in range(6):
        lim = "none" if hexapod.leg_limits is None else f"{hexapod.leg_limits[i, 0] * 1e3:.2f} .. {hexapod.leg_limits[i, 1] * 1e3:.2f}"
        out.append(f"<tr><th>{i + 1}</th><td>{_vec_mm(hexapod.base_joints[i])}</td><td>{_vec_mm(hexapod.platform_joints[i])}</td>"
                   f"<td>{hexapod.neutral_leg_lengths[i] * 1e3:.3f}</td><td>{lim}</td>"
                   f"<td>{'none' if fl is None else f'{fl[i]:.6g}'}</td><td>{'none' if sl is None else f'{sl[i] * 1e3:.6g}'}</td></tr>")
    out.append("</tbody></table>")
    out.append('<table class="params"><thead><tr><th>Body</th><th>Mass [kg]</th><th>COM [mm] (frame O\')</th>'
               "<th>Inertia about COM [kg m\u00b2] (platform axes)</th></tr></thead><tbody>")
    for label, body in [("platform" + (f" ({body_name})" if (body_name := hexapod.platform.name) else ""), hexapod.platform)] + [
            (f"payload {k + 1}" + (f" ({p.name})" if p.name else ""), p) for k, p in enumerate(hexapod.payloads)] + (
            [("moving body (total)", hexapod.moving_body)] if hexapod.payloads else []):
        inertia = "; ".join(" ".join(f"{v:.6g}" for v in row) for row in body.inertia)
        out.append(f"<tr><td>{html.escape(label)}</td><td>{body.mass:.6g}</td><td>{_vec_mm(body.com)}</td>"
                   f"<td>[{inertia}]</td></tr>")
    out.append("</tbody></table>")
    if hexapod.legs is None:
        out.append("<p>Legs: massless (as in the paper).</p>")
    else:
        lm = hexapod.legs
        out.append('<table class="params"><thead><tr><th>Leg</th><th>Cylinder mass [kg]</th><th>Cylinder COM from B<sub>i</sub> [mm]</th>'
                   "<th>Cylinder inertia [kg m\u00b2]</th><th>Piston mass [kg]</th><th>Piston COM from A<sub>i</sub> [mm]</th>"
                   "<th>Piston inertia [kg m\u00b2]</th></tr></thead><tbody>")
        for i in range(6):
            out.append(f"<tr><th>{i + 1}</th><td>{lm.cylinder_mass[i]:.6g}</td><td>{lm.cylinder_com[i] * 1e3:.6g}</td>"
                       f"<td>{lm.cylinder_inertia[i]:.6g}</td><td>{lm.piston_mass[i]:.6g}</td>"
                       f"<td>{lm.piston_com[i] * 1e3:.6g}</td><td>{lm.piston_inertia[i]:.6g}</td></tr>")
        out.append("</tbody></table>")
    out.append(f"<p>Gravity ({', '.join(f'{v:.6g}' for v in g)}) m/s\u00b2 (base frame)"
               + (f"; singular above condition number {max_condition:.3g}" if max_condition is not None else "") + ".</p>")
    if loads:
        out.append("<ul>")
        for k, ld in enumerate(loads):
            what = ("time series" if ld.samples > 1 else
                    f"force ({', '.join(f'{v:.6g}' for v in ld.force[0])}) N, moment ({', '.join(f'{v:.6g}' for v in ld.moment[0])}) N m")
            out.append(f"<li>Load {k + 1}{' (' + html.escape(ld.name) + ')' if ld.name else ''}: {what} at "
                       f"{_vec_mm(ld.point)} mm (platform frame), components in the {ld.frame} frame</li>")
        out.append("</ul>")
    else:
        out.append("<p>External loads: none.</p>")
    return "\n".join(out)


def _auto_assumptions(hexapod, gravity, sections, max_frames) -> list[str]:
    from ..dynamics.inverse import STANDARD_GRAVITY, gravity_vector

    g = gravity_vector(STANDARD_GRAVITY if gravity is None else gravity)
    out = [
        "Rigid bodies and ideal joints: universal (or spherical) joints at the base, spherical joints at the "
        "platform, prismatic actuators along the leg axes; no friction, no joint compliance.",
        "Legs massless (as in the paper)." if hexapod.legs is None else
        "Leg masses as listed; leg inertia about its own axis neglected.",
        f"Gravity |g| = {np.linalg.norm(g):.6g} m/s\u00b2 along ({', '.join(f'{v:.3g}' for v in g / max(np.linalg.norm(g), 1e-300))}).",
        "No leg length limits given." if hexapod.leg_limits is None else "Leg length limits as listed.",
        "Leg forces are positive when the leg pushes the platform away from the base (compression).",
    ]
    for s in sections:
        n = len(s.result.time)
        k = frame_indices(n, max_frames).size
        out.append(f"{s.title}: {s.description + '; ' if s.description else ''}{n} samples plotted in full "
                   f"(float32 display precision); the 3D animation shows {k} of them.")
    return out


# -- the page ----------------------------------------------------------------------------


@lru_cache(maxsize=2)
def _plotlyjs(mode: str) -> str:
    from plotly.offline import get_plotlyjs

    js = get_plotlyjs()
    if mode == "plain":
        return "<script>" + js.replace("</script", "<\\/script") + "</script>"
    packed = base64.b64encode(gzip.compress(js.encode("utf-8"), 9, mtime=0)).decode("ascii")
    return f'<script type="application/octet-stream" id="plotlyjs-gzip-base64">{packed}</script>'


def _fig_json(fig) -> str:
    return fig.to_json(validate=False).replace("</", "<\\/")


_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,Helvetica,Arial,sans-serif;margin:0 auto;max-width:1280px;padding:0 18px 40px;color:#1f2933}
h1{font-size:1.6em;margin:18px 0 4px}h2{font-size:1.3em;border-bottom:1px solid #cbd2d9;padding-bottom:3px;margin-top:30px}
h3{font-size:1.1em}.meta{color:#52606d;font-size:.9em}
table{border-collapse:collapse;font-size:.86em;margin:8px 0}th,td{border:1px solid #cbd2d9;padding:3px 7px;text-align:right}
thead th{background:#f0f4f8;text-align:center}td.over{background:#f8d7da;color:#8a1c1c;font-weight:bold}
td.near{background:#fff3cd}.note{color:#52606d;font-size:.85em}.plot{width:100%;min-height:300px}
nav a{margin-right:12px}#report-status{color:#8a1c1c;font-weight:bold}
"""

_LOADER = r"""
(function () {
  "use strict";
  var status = document.getElementById("report-status");
  window.hexadynReport = {ready: false, errors: []};
  function fail(msg) { window.hexadynReport.errors.push(String(msg)); status.textContent = msg; }
  async function loadPlotly() {
    if (window.Plotly) return;
    var packed = document.getElementById("plotlyjs-gzip-base64");
    if (!packed) throw new Error("plotly.js is missing from this report");
    if (typeof DecompressionStream === "undefined")
      throw new Error("This browser cannot unpack the embedded plotting library (needs DecompressionStream: " +
                      "Chrome/Edge 80+, Firefox 113+, Safari 16.4+). Rebuild the report with --plotlyjs plain.");
    var bin = atob(packed.textContent.trim()), bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
    var text = await new Response(stream).text();
    var s = document.createElement("script"); s.textContent = text; document.head.appendChild(s);
  }
  function linkToScene(plot, scene) {
    // clicking a time in a time-series plot shows the nearest animation frame in the 3D view
    var names = (scene._transitionData && scene._transitionData._frames || []).map(function (f) { return f.name; });
    var times = names.map(Number);
    plot.on("plotly_click", function (ev) {
      if (!ev.points || !ev.points.length || !times.length) return;
      var t = Number(ev.points[0].x), best = 0;
      for (var k = 1; k < times.length; k++) if (Math.abs(times[k] - t) < Math.abs(times[best] - t)) best = k;
      Plotly.animate(scene, [names[best]], {mode: "immediate", frame: {duration: 0, redraw: true}, transition: {duration: 0}});
    });
  }
  async function render() {
    await loadPlotly();
    var config = {responsive: true, displaylogo: false, scrollZoom: false,
                  toImageButtonOptions: {format: "png", scale: 2}};
    var nodes = document.querySelectorAll("script.figure-data");
    for (var k = 0; k < nodes.length; k++) {
      var spec = JSON.parse(nodes[k].textContent), div = document.getElementById(nodes[k].dataset.target);
      await Plotly.newPlot(div, spec.data, spec.layout, config);
      if (spec.frames && spec.frames.length) await Plotly.addFrames(div, spec.frames);
    }
    document.querySelectorAll(".plot[data-scene]").forEach(function (div) {
      var scene = document.getElementById(div.dataset.scene);
      if (scene) linkToScene(div, scene);
    });
    window.hexadynReport.ready = true;
    document.body.dataset.ready = "true";
  }
  render().catch(function (err) { fail(err && err.message ? err.message : err); console.error(err); });
})();
"""


def build_report(
    hexapod,
    sections: Sequence[ReportSection],
    *,
    title: str = "",
    assumptions: Sequence[str] = (),
    gravity=None,
    loads=(),
    max_condition: float | None = None,
    force_limit=None,
    speed_limit=None,
    max_frames: int = 150,
    plotlyjs: Literal["gzip", "plain"] = "gzip",
    generated: str | None = None,
) -> str:
    """The report as one self-contained HTML string (no network needed to view it).

    Parameters
    ----------
    hexapod : Hexapod
    sections : sequence of ReportSection
        One per analysed motion (each gets a 3D animation, time series, paper-style plots
        for its ``axes`` and a summary table).
    title : str
    assumptions : sequence of str
        Listed after the automatic ones (model, gravity, limits, sampling, decimation).
    gravity, loads, max_condition
        As analysed, for the parameter listing.
    force_limit : float or array_like, shape (6,), [N], optional
        Largest allowed absolute leg force; the summary shows the margin.
    speed_limit : float or array_like, shape (6,), [m/s], optional
        Largest allowed leg speed.
    max_frames : int
        Animation frames per section at most (the data plots are never decimated).
    plotlyjs : {"gzip", "plain"}
        How plotly.js is embedded: gzip + base64 (about 2.0 MB; needs DecompressionStream) or
        the plain minified bundle (4.8 MB; any browser).
    generated : str, optional
        Date line in the header (default: today, UTC).
    """
    from .._version import __version__

    if plotlyjs not in ("gzip", "plain"):
        raise ValueError(f"plotlyjs: expected 'gzip' or 'plain', got {plotlyjs!r}")
    if int(max_frames) < 2:
        raise ValueError(f"max_frames: must be >= 2, got {max_frames!r}")
    limits = getattr(getattr(hexapod, "actuator", None), "limits", None)
    if speed_limit is None and limits is not None:
        speed_limit = limits.speed  # the actuator's force rating is checked on the actuator force row
    sections = list(sections)
    if not sections:
        raise ValueError("sections: at least one analysed motion is needed")
    generated = generated or _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    title = title or f"hexadyn report: {hexapod.name}"
    figs: list[tuple[str, str, str | None]] = []  # (div id, json, linked scene id)
    body = [f"<h1>{html.escape(title)}</h1>",
            f'<p class="meta">hexadyn {html.escape(__version__)}, {html.escape(generated)}. Units: mm, mm/s, N, s, deg '
            "(SI inside). Drag to rotate the 3D view; click a time in a time-series plot to show that instant in it; "
            "click a legend entry to hide or show a leg.</p>",
            '<p id="report-status"></p>']
    nav = ['<nav><a href="#parameters">Model</a><a href="#assumptions">Assumptions</a>']
    for k, s in enumerate(sections):
        nav.append(f'<a href="#section-{k}">{html.escape(s.title)}</a>')
        extra = s.series()
        scene_id, ts_id = f"scene-{k}", f"timeseries-{k}"
        body.append(f'<h2 id="section-{k}">{html.escape(s.title)}</h2>')
        if s.description:
            body.append(f"<p>{html.escape(s.description)}</p>")
        body.append("<h3>Summary per leg</h3>")
        body.append(summary_table(hexapod, s.result, force_limit=force_limit, speed_limit=speed_limit, extra=extra))
        body.append("<h3>Hexapod and motion</h3>")
        body.append(f'<div class="plot scene" id="{scene_id}"></div>')
        figs.append((scene_id, _fig_json(scene_figure(hexapod, s.result, max_frames=int(max_frames),
                                                      title=f"{s.title}: legs coloured by force")), None))
        body.append("<h3>Time series</h3>")
        body.append(f'<div class="plot timeseries" id="{ts_id}" data-scene="{scene_id}"></div>')
        figs.append((ts_id, _fig_json(time_series_figure(s.result, extra, title=f"{s.title}: leg time series")), scene_id))
        for axis in s.axes:
            pid = f"paper-{k}-{axis}"
            body.append(f"<h3>Against {html.escape(_AXIS_DISPLAY[axis][0])} (as in the paper's Figs. 5-7)</h3>")
            body.append(f'<div class="plot paper" id="{pid}"></div>')
            figs.append((pid, _fig_json(paper_figure(s.result, axis, title=f"{s.title}: stretch and force against "
                                                                       f"{_AXIS_DISPLAY[axis][0]}")), None))
    nav.append("</nav>")
    body.insert(2, "".join(nav))
    body.append('<h2 id="parameters">Model parameters</h2>')
    body.append(parameters_html(hexapod, gravity=gravity, loads=loads, max_condition=max_condition,
                                force_limit=force_limit, speed_limit=speed_limit))
    body.append('<h2 id="assumptions">Assumptions</h2><ul>')
    for a in _auto_assumptions(hexapod, gravity, sections, int(max_frames)) + list(assumptions):
        body.append(f"<li>{html.escape(a)}</li>")
    body.append("</ul>")
    data = "\n".join(f'<script type="application/json" class="figure-data" data-target="{fid}">{js}</script>'
                     for fid, js, _ in figs)
    return (
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline' "
        "'unsafe-eval'; style-src 'unsafe-inline'; img-src data: blob:; font-src data:; connect-src data: blob:\">\n"
        f"<title>{html.escape(title)}</title>\n<style>{_CSS}</style>\n"
        f"{_plotlyjs(plotlyjs)}\n</head>\n<body>\n" + "\n".join(body) + "\n" + data
        + f"\n<script>{_LOADER}</script>\n</body>\n</html>\n"
    )


def write_report(path: str | PathLike, text: str) -> None:
    """Write the report ``text`` to ``path`` atomically."""
    from .._files import write_text

    write_text(path, text)


def moved_axes(pose: np.ndarray) -> tuple[str, ...]:
    """Pose axes that change over the motion (by more than 1e-9 m or rad)."""
    pose = np.asarray(pose)
    return tuple(a for j, a in enumerate(_AXES) if np.ptp(pose[:, j]) > 1e-9)


def report_from_config(cfg, *, max_samples: int = 50_000, **kwargs) -> str:
    """Analyse a :class:`~hexadyn.config.Config` (with a motion) and build its report.

    Motions longer than ``max_samples`` are plotted at every k-th sample (the summary table
    uses every sample).  Other keywords go to :func:`build_report`.
    """
    from ..dynamics.inverse import inverse_dynamics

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


def report_for_reproduce(results: dict, hexapod, *, gravity: float, samples_per_period: int, **kwargs) -> str:
    """The report of ``hexadyn reproduce tanaka2015``: one section per case of Figs. 5-7."""
    from ..papers import tanaka2015 as rep

    sections = [ReportSection(title=f"{c.label}: {c.title.lstrip('(ab) ')}", result=results[c.key], axes=(c.axis,),
                              description=f"{c.label} of Tanaka et al. (2015): one period, "
                                          f"{samples_per_period} intervals.")
                for c in rep.CASES]
    assumptions = [
        f"Neutral height of O' above O: {hexapod.neutral_height * 1e3:.6g} mm (assumed; the paper does not state it).",
        "Motions start at full speed (no fade-in), as a pure sinusoid does.",
        "Surge: x = 90 mm sin(2 pi f t); yaw: psi = 30 deg sin(2 pi f t), about the neutral pose.",
    ]
    return build_report(hexapod, sections, title="Tanaka et al. (2015), Section 5, reproduced by hexadyn",
                        gravity=gravity, assumptions=assumptions + list(kwargs.pop("assumptions", ())), **kwargs)
