"""Figures of the modes: mode shapes drawn on the 3D hexapod, and the lowest natural
frequency along a motion (matplotlib, through :mod:`hexadyn.viz.legs`'s backend choice).

Data arrive in SI (twist-coordinate mode shapes [m, rad]); the plots show mm and Hz.  Each
function returns a :class:`~hexadyn.viz.legs.PlotHandle`.
"""

from __future__ import annotations

import numpy as np

from ..kinematics.rotation import rpy_matrix
from .legs import PlotHandle, new_figure
from ..errors import ArgumentError

__all__ = ["mode_joint_displacements", "plot_mode_shapes", "plot_lowest_frequency", "mode_shape_animation"]


def mode_joint_displacements(hexapod, pose, shape) -> np.ndarray:
    """Displacements (6, 3) [m] of the platform joints for a twist displacement ``shape`` (6,):
    ``dp + dtheta x r_i``, ``r_i = Rot a_i``."""
    r = hexapod.platform_joints @ rpy_matrix(np.asarray(pose)[3:]).T
    return shape[:3] + np.cross(shape[3:], r)


def _draw(ax, hexapod, pose, disp, color, alpha, label):
    R = rpy_matrix(np.asarray(pose)[3:])
    A = pose[:3] + hexapod.platform_joints @ R.T + disp
    B = hexapod.base_joints
    ring = np.vstack([A, A[:1]])
    lines = [ax.plot(ring[:, 0], ring[:, 1], ring[:, 2], color=color, alpha=alpha, linewidth=2, label=label)[0]]
    for i in range(6):
        lines.append(ax.plot(*np.column_stack([B[i], A[i]]), color=color, alpha=alpha, linewidth=1.2)[0])
    return lines


def plot_mode_shapes(hexapod, result, *, amplitude: float | None = None, title: str | None = None) -> PlotHandle:
    """The six mode shapes of a single-pose :class:`~hexadyn.ModalResult` on the hexapod.

    One 3D panel per mode: the hexapod at the pose (grey) and displaced by the mode shape
    (colour), scaled so that the largest platform-joint displacement is ``amplitude`` [m]
    (default 15 % of the hexapod's size); titles give the frequency and the dominant motion.
    """
    if not result.single:
        raise ArgumentError("result: plot_mode_shapes draws the modes of one pose; index a batch first (modes(hexapod, pose))")
    amplitude = 0.15 * hexapod.size if amplitude is None else float(amplitude)
    fig, _ = new_figure(2, 3, width=4.2, height=4.0)
    for ax in fig.axes:
        ax.remove()
    axes, lines = [], []
    B = hexapod.base_joints
    for j in range(6):
        ax = fig.add_subplot(2, 3, j + 1, projection="3d")
        axes.append(ax)
        shape = result.shapes[:, j]
        d = mode_joint_displacements(hexapod, result.pose, shape)
        scale = amplitude / max(float(np.max(np.linalg.norm(d, axis=1))), 1e-300)
        ring_b = np.vstack([B, B[:1]])
        ax.plot(ring_b[:, 0], ring_b[:, 1], ring_b[:, 2], color="0.4", linewidth=1.5)
        lines += _draw(ax, hexapod, result.pose, np.zeros((6, 3)), "0.6", 0.6, "at rest")
        lines += _draw(ax, hexapod, result.pose, scale * d, "tab:red", 1.0, "mode shape")
        f = result.frequencies[j]
        ax.set_title(f"Mode {j + 1}: {f:.4g} Hz\n{result.labels[j]}" if np.isfinite(f) else
                     f"Mode {j + 1}: unstable\n{result.labels[j]}", fontsize="small")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_zlabel("z [m]")
        ax.set_box_aspect((1, 1, 0.8))
    if title:
        fig.suptitle(title)
    legend = axes[0].legend(handles=lines[:1] + lines[7:8], fontsize="x-small", loc="upper left")
    return PlotHandle(fig, axes, lines, legend)


def plot_lowest_frequency(trace, *, ax=None, limit: float | None = None, title: str | None = None) -> PlotHandle:
    """The lowest natural frequency [Hz] along a motion (a :class:`~hexadyn.design.StiffnessTrace`),
    with an optional design limit (a dashed line)."""
    if ax is None:
        _, axs = new_figure(1, 1, height=3.2)
        ax = axs[0, 0]
    (line,) = ax.plot(trace.time, trace.lowest_frequency, color="tab:blue", label="lowest natural frequency")
    lines = [line]
    if limit is not None:
        lines.append(ax.axhline(limit, color="tab:red", linestyle="--", label=f"limit {limit:.4g} Hz"))
    ax.set_xlabel("Time t [s]")
    ax.set_ylabel("Frequency [Hz]")
    ax.grid(True, alpha=0.3)
    legend = ax.legend(fontsize="small")
    if title:
        ax.set_title(title)
    return PlotHandle(ax.figure, ax, lines, legend)


def _wire(hexapod, pose, disp) -> dict:
    """Platform ring and legs as one line trace (mm), gaps as None."""
    R = rpy_matrix(np.asarray(pose)[3:])
    A = (pose[:3] + hexapod.platform_joints @ R.T + disp) * 1e3
    B = hexapod.base_joints * 1e3
    pts = [*A, A[0], None]
    for i in range(6):
        pts += [B[i], A[i], None]
    xyz = [[None if p is None else round(float(p[k]), 3) for p in pts] for k in range(3)]
    return dict(x=xyz[0], y=xyz[1], z=xyz[2])


def mode_shape_animation(hexapod, result, *, amplitude: float | None = None, phases: int = 16, title: str = ""):
    """Animated mode shapes (plotly Figure): one button per mode plays one period of it.

    The platform and legs move by ``sin(2 pi k / phases)`` times the mode shape, scaled so that
    the largest platform-joint displacement is ``amplitude`` [m] (default 15 % of the size);
    the hexapod at rest is drawn in grey.  Lengths in mm.
    """
    import plotly.graph_objects as go

    if not result.single:
        raise ArgumentError("result: mode_shape_animation animates the modes of one pose")
    amplitude = 0.15 * hexapod.size if amplitude is None else float(amplitude)
    B = hexapod.base_joints * 1e3
    ring_b = np.vstack([B, B[:1]])
    rest = _wire(hexapod, result.pose, np.zeros((6, 3)))
    data = [go.Scatter3d(x=ring_b[:, 0], y=ring_b[:, 1], z=ring_b[:, 2], mode="lines", line=dict(color="#52606d", width=4),
                         name="base", hoverinfo="skip"),
            go.Scatter3d(**rest, mode="lines", line=dict(color="#bcccdc", width=3), name="at rest", hoverinfo="skip"),
            go.Scatter3d(**rest, mode="lines", line=dict(color="#d62728", width=6), name="mode shape", hoverinfo="skip")]
    frames, buttons = [], []
    for j in range(6):
        d = mode_joint_displacements(hexapod, result.pose, result.shapes[:, j])
        scale = amplitude / max(float(np.max(np.linalg.norm(d, axis=1))), 1e-300)
        names = []
        for k in range(phases + 1):
            name = f"mode{j + 1}_{k}"
            names.append(name)
            frames.append(go.Frame(name=name, data=[go.Scatter3d(**_wire(hexapod, result.pose,
                                                                         np.sin(2 * np.pi * k / phases) * scale * d))],
                                   traces=[2]))
        f = result.frequencies[j]
        label = f"Mode {j + 1}: {f:.4g} Hz" if np.isfinite(f) else f"Mode {j + 1}: unstable"
        buttons.append(dict(label=label, method="animate",
                            args=[names, dict(mode="immediate", frame=dict(duration=60, redraw=True),
                                              transition=dict(duration=0))]))
    fig = go.Figure(data=data, frames=frames)
    fig.update_layout(title=title or None, height=560, margin=dict(l=0, r=0, t=40, b=0),
                      updatemenus=[dict(type="buttons", direction="down", buttons=buttons, x=0.0, y=1.0,
                                        xanchor="left", yanchor="top")],
                      scene=dict(aspectmode="data", xaxis_title="x [mm]", yaxis_title="y [mm]", zaxis_title="z [mm]"))
    return fig
