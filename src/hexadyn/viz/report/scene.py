"""The report's 3D scene: the hexapod drawn at each pose, animated over the motion.

:func:`scene_figure` builds the plotly Figure: static traces (base, its joints B_i, the base
frame O), moving traces (platform, legs coloured by force, joints A_i, the platform frame
O'), one animation frame per sample of :func:`~.series.frame_indices`, play/pause buttons
and a time slider.  Lengths are drawn in mm.  plotly is imported on call.
"""

from __future__ import annotations

import numpy as np

from .series import frame_indices

__all__ = ["scene_figure"]

#: Colours of the frames' x, y, z axes.
_AXIS_COLORS = ("#d62728", "#2ca02c", "#1f77b4")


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
    """Vertices of the fan mesh of a closed ring: the ring's points, then their centroid."""
    pts = ring[:-1]
    c = pts.mean(axis=0)
    xyz = np.vstack([pts, c])
    return {"x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2]}


def _scene_state(hexapod, pose: np.ndarray, forces: np.ndarray, lengths: np.ndarray, scale: float) -> list[dict]:
    """Data of the moving traces at one pose: platform mesh, outline, legs, joints, frame O'."""
    from ...kinematics.rotation import rpy_matrix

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


def _static_traces(B: np.ndarray, scale: float) -> list:
    """Traces that do not move: base plate and outline, base joints B_i, base frame O."""
    import plotly.graph_objects as go

    ring_b = _ring(B)
    fi, fj, fk = _fan(6)
    static = [
        go.Mesh3d(**_poly_mesh(ring_b), i=fi, j=fj, k=fk, color="#9aa5b1", opacity=0.35,
                  name="base", hoverinfo="skip", showlegend=False),
        go.Scatter3d(x=ring_b[:, 0], y=ring_b[:, 1], z=ring_b[:, 2], mode="lines", line=dict(color="#52606d", width=4),
                     name="base", hoverinfo="skip", showlegend=False),
        go.Scatter3d(x=B[:, 0], y=B[:, 1], z=B[:, 2], mode="markers+text", text=[f"B{i + 1}" for i in range(6)],
                     textposition="bottom center", marker=dict(size=4, color="#323f4b"), name="base joints B_i",
                     hovertemplate="%{text}: (%{x:.1f}, %{y:.1f}, %{z:.1f}) mm<extra></extra>",
                     showlegend=False),
    ]
    for k, color in enumerate(_AXIS_COLORS):
        e = np.zeros(3)
        e[k] = scale
        static.append(go.Scatter3d(x=[0, e[0]], y=[0, e[1]], z=[0, e[2]], mode="lines+text",
                                   text=["O" if k == 0 else "", "xyz"[k]], line=dict(color=color, width=5),
                                   hoverinfo="skip", showlegend=False, name=f"O {'xyz'[k]}"))
    return static


def _moving_traces(state: list[dict], fmax: float) -> list:
    """Traces of the first pose that the frames move: platform, legs (colour bar), A_i, O'."""
    import plotly.graph_objects as go

    mesh, ring, legs, joints, ax, ay, az = state
    fi, fj, fk = _fan(6)
    return [
        go.Mesh3d(x=mesh["x"], y=mesh["y"], z=mesh["z"], i=fi, j=fj, k=fk,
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
          for k, (a, c) in enumerate(zip((ax, ay, az), _AXIS_COLORS))),
    ]


def _frame_data(state: list[dict], fmax: float) -> list[dict]:
    """One animation frame's trace updates (leg colours keep the fixed colour scale)."""
    data = []
    for tr in state:
        d = {key: v for key, v in tr.items() if key not in ("type", "text")}
        d["type"] = tr["type"]
        if "line" in d:
            d["line"] = dict(d["line"], cmin=-fmax, cmax=fmax, colorscale="RdBu", reversescale=True,
                             width=9, showscale=True)
            d["text"] = tr["text"]
        data.append(d)
    return data


def _scene_box(hexapod, result, B: np.ndarray, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """Axis ranges [mm] holding the base, the platform's path and its frame: (lo, hi)."""
    lo = np.vstack([B, (result.pose[:, :3].min(axis=0) * 1e3)]).min(axis=0) - 0.6 * scale
    hi = np.vstack([B, (result.pose[:, :3].max(axis=0) * 1e3)]).max(axis=0) + 0.6 * scale
    lo[2] = min(lo[2], -0.2 * scale)
    hi[2] = max(hi[2], (np.max(result.pose[:, 2]) * 1e3 + np.max(np.abs(hexapod.platform_joints[:, 2])) * 1e3) + 0.5 * scale)
    return lo, hi


def _scene_layout(title: str, lo: np.ndarray, hi: np.ndarray, steps: list[dict], frame_ms: int) -> dict:
    """Layout of the scene: equal-scale axes, camera, play/pause buttons and the time slider."""
    return dict(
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
    scale = 0.35 * (hexapod.size * 1e3)
    B = hexapod.base_joints * 1e3
    static = _static_traces(B, scale)

    def state(k):
        return _round(_scene_state(hexapod, result.pose[k], F[k], L[k], scale))

    first = [{key: v for key, v in tr.items() if key != "type"} for tr in state(int(idx[0]))]
    fig = go.Figure(data=static + _moving_traces(first, fmax))
    moving_ids = list(range(len(static), len(fig.data)))
    frames, steps = [], []
    for k in idx:
        name = f"{time[k]:.6g}"
        frames.append(go.Frame(name=name, data=_frame_data(state(int(k)), fmax), traces=moving_ids))
        steps.append(dict(method="animate", label=f"{time[k]:.2f}",
                          args=[[name], dict(mode="immediate", frame=dict(duration=0, redraw=True),
                                             transition=dict(duration=0))]))
    fig.frames = frames
    span = float(time[-1] - time[0]) if n > 1 else 0.0
    frame_ms = max(30, int(round(1e3 * span / max(len(idx) - 1, 1))))
    lo, hi = _scene_box(hexapod, result, B, scale)
    fig.update_layout(**_scene_layout(title, lo, hi, steps, frame_ms))
    return fig
