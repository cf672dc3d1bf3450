"""Readable figures: plain log tick labels, coinciding curves said so, legends off the data,
force axes scaled to the data (limit lines drawn but not setting the range)."""

from __future__ import annotations

import re

import matplotlib.pyplot as plt
import numpy as np
import pytest

import hexadyn
from hexadyn import Motion, ServoActuator, Sinusoid, design, presets, simulate_tracking
from hexadyn.model.actuators import ActuatorLimits
from hexadyn.papers import tanaka2015 as rep
from hexadyn.viz import design as dp
from hexadyn.viz.legs import coinciding_legs, plot_leg_time_series, plot_legs
from hexadyn.viz.simulation import plot_forward_dynamics, plot_tracking

PLAIN = re.compile(r"^[\u2212-]?\d+(\.\d+)?$")


@pytest.fixture(scope="module")
def hexapod():
    return presets.tanaka2015()


@pytest.fixture(scope="module")
def paper_results(hexapod):
    return rep.run(hexapod, gravity=9.80665, samples_per_period=200)


@pytest.fixture(autouse=True)
def _close_all():
    yield
    plt.close("all")


def _labels(axis) -> list[str]:
    axis.figure.canvas.draw()
    lo, hi = sorted(axis.get_view_interval())
    return [t.get_text() for t in axis.get_ticklabels(which="both") if t.get_text() and lo <= t.get_position()[axis.axis_name == "y"] <= hi]


def _assert_plain(axis):
    labels = _labels(axis)
    assert len(labels) >= 2, labels
    for text in labels:
        assert PLAIN.match(text), labels


def _assert_legends_clear_of_data(fig):
    """No data point of any line, in display coordinates, lies inside any legend's box."""
    fig.canvas.draw()
    legends = [ax.get_legend() for ax in fig.axes if ax.get_legend() is not None]
    assert legends
    for leg in legends:
        box = leg.get_window_extent()
        for ax in fig.axes:
            for line in ax.get_lines():
                xy = line.get_xydata()
                xy = xy[np.all(np.isfinite(xy), axis=1)]
                if not line.get_visible() or xy.size == 0:
                    continue
                pts = ax.transData.transform(xy)
                # only points inside the axes are drawn
                clip = ax.get_window_extent()
                drawn = pts[(pts[:, 0] >= clip.x0) & (pts[:, 0] <= clip.x1) & (pts[:, 1] >= clip.y0) & (pts[:, 1] <= clip.y1)]
                inside = (drawn[:, 0] >= box.x0) & (drawn[:, 0] <= box.x1) & (drawn[:, 1] >= box.y0) & (drawn[:, 1] <= box.y1)
                assert not inside.any(), f"legend covers {inside.sum()} points of {line.get_label()!r}"


def test_envelope_and_condition_map_log_axes_have_plain_labels(hexapod):
    limits = ActuatorLimits(stroke=(0.15, 0.26), speed=0.3)
    env = design.motion_envelope(hexapod, limits, (0.1, 0.5, 1.0, 5.0), axes=("x", "z", "yaw"))
    fig = dp.envelope_figure(env)
    for ax in fig.axes.ravel():
        _assert_plain(ax.xaxis)
        _assert_plain(ax.yaxis)
    _assert_legends_clear_of_data(fig.figure)
    ws = design.workspace_volume(hexapod, limits, samples=4096)
    c = dp.plot_condition_map(hexapod, ws, resolution=40)
    _assert_plain(c.colorbar.ax.yaxis)  # the range is 1.7..2.4: no "2x10^0"


def test_log_ticks_at_1_2_5(hexapod):
    _, ax = plt.subplots()
    ax.plot([1, 100], [0.5, 2000])
    ax.set_xscale("log")
    ax.set_yscale("log")
    from hexadyn.viz.legs import plain_log_axis

    plain_log_axis(ax.xaxis)
    plain_log_axis(ax.yaxis)
    assert _labels(ax.xaxis) == ["1", "2", "5", "10", "20", "50", "100"]
    assert _labels(ax.yaxis)[:4] == ["0.5", "1", "2", "5"]


def test_coinciding_legs_are_said_so(paper_results):
    fig5, handles = rep.draw_figure("fig5", paper_results)
    texts = [t.get_text() for t in handles[1].legend.get_texts()]
    assert texts == ["Cylinders 1 and 6 (coincide)", "Cylinders 2 and 5 (coincide)", "Cylinders 3 and 4 (coincide)"]
    fig6, handles = rep.draw_figure("fig6", paper_results)
    texts = [t.get_text() for t in handles[1].legend.get_texts()]
    assert len(texts) == 2 and texts[0].startswith("Cylinders 1, 3 and 5 (coincide to 0.")
    assert texts[1].startswith("Cylinders 2, 4 and 6 (coincide to 0.")
    for fig in (fig5, fig6, rep.draw_figure("fig7", paper_results)[0]):
        _assert_legends_clear_of_data(fig)
    # a group is drawn in its first leg's style, as the legend shows
    lines = handles[1].lines
    assert lines[2].get_color() == lines[0].get_color() and lines[4].get_linestyle() == lines[0].get_linestyle()


def test_coinciding_legs_groups():
    t = np.linspace(0, 1, 50)
    v = np.column_stack([np.sin(t), np.cos(t), np.sin(t), t, np.cos(t) + 1e-12, t + 0.01])
    groups = coinciding_legs(v)
    assert [g for g, _ in groups] == [[0, 2], [1, 4], [3], [5]]
    assert all(w < 1e-9 for _, w in groups)
    handle = plot_legs(t, v, quantity="force")
    assert [x.get_text() for x in handle.legend.get_texts()] == [
        "Cylinders 1 and 3 (coincide)", "Cylinders 2 and 5 (coincide)", "Cylinder 4", "Cylinder 6"]


@pytest.fixture(scope="module")
def surge(hexapod):
    return Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=200)


def test_leg_time_series_legend_clear_of_data(hexapod, surge):
    res = hexadyn.inverse_dynamics(hexapod, surge)
    for quantity in ("length", "speed", "force"):
        _assert_legends_clear_of_data(plot_leg_time_series(res, quantity).figure)


def test_forward_plot_legends_clear_of_data(hexapod, surge):
    F = hexadyn.inverse_dynamics(hexapod, surge).leg_forces
    r = hexadyn.forward_dynamics(hexapod, F, force_times=surge.time, initial_pose=surge.pose[0],
                                 initial_velocity=surge.pose_rate[0], t_span=(0, 0.3), sample_rate=100)
    _assert_legends_clear_of_data(plot_forward_dynamics(r).figure)


def test_tracking_force_axis_scales_to_the_data(hexapod, surge):
    res = simulate_tracking(hexapod, surge[:121], actuator=ServoActuator(force_limit=200.0))
    handle = plot_tracking(res)
    ax = handle.axes[2]
    lo, hi = ax.get_ylim()
    peak = np.abs(res.leg_forces).max()
    assert peak < 50.0  # ~30 N forces against a 200 N limit
    assert hi - lo < 2.5 * (res.leg_forces.max() - res.leg_forces.min())  # the data fill the panel
    limits = sorted(line.get_ydata()[0] for line in ax.get_lines() if line not in handle.lines)
    assert limits == [-200.0, 200.0]  # still drawn
    assert "200 N" in ax.get_title(loc="right") and "outside" in ax.get_title(loc="right")
    _assert_legends_clear_of_data(handle.figure)
