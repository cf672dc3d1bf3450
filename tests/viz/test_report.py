"""The HTML report (structure, size, offline embedding) and the CLI commands report / export mjcf."""

from __future__ import annotations

import base64
import gzip
import json
import re

import numpy as np
import pytest

import hexadyn
from hexadyn import Motion, Sinusoid, presets
from hexadyn.viz.report import (
    LegSeries,
    ReportSection,
    build_report,
    frame_indices,
    paper_figure,
    scene_figure,
    time_series_figure,
)


@pytest.fixture(scope="module")
def long_result():
    hexapod = presets.tanaka2015()
    motion = Motion.sinusoidal(hexapod, {"x": Sinusoid(0.09, 0.5)}, duration=10.0, sample_rate=1000.0, fade_in=0.5)
    return hexapod, hexadyn.inverse_dynamics(hexapod, motion)


def figures(text: str) -> dict[str, dict]:
    return {m.group(1): json.loads(m.group(2).replace("<\\/", "</")) for m in re.finditer(
        r'<script type="application/json" class="figure-data" data-target="([^"]+)">(.*?)</script>', text, re.S)}


def test_report_10000_samples_is_a_few_mb_and_offline(long_result):
    hexapod, result = long_result
    assert len(result.time) == 10001
    text = build_report(hexapod, [ReportSection("surge", result, axes=("x",))])
    size = len(text.encode("utf-8"))
    assert size < 5.0e6, f"{size / 1e6:.2f} MB"  # measured 4.74 MB: 2.0 MB plotly.js (gzip) + data in full + 150 frames
    # plotly.js is inside, and is the real bundle
    packed = re.search(r'id="plotlyjs-gzip-base64">([^<]+)</script>', text).group(1)
    from plotly.offline import get_plotlyjs

    same = gzip.decompress(base64.b64decode(packed)).decode("utf-8") == get_plotlyjs()
    assert same
    # nothing outside the bundle loads from the network (no src= or href= to another host)
    outside = text.replace(packed, "")
    remote = re.findall(r"(?:src|href)\s*=\s*[\"']?(?:https?:)?//[^\"' >]*", outside)
    assert remote == []
    figs = figures(text)
    assert set(figs) == {"scene-0", "timeseries-0", "paper-0-x"}
    # the data are plotted in full (float32 typed arrays), the animation is decimated
    ts = figs["timeseries-0"]["data"]
    assert len(ts) == 18 and all(tr["y"]["dtype"] == "f4" for tr in ts)
    assert len(base64.b64decode(ts[0]["y"]["bdata"])) == 4 * 10001
    assert ts[0]["dx"] == pytest.approx(1e-3)
    assert len(figs["scene-0"]["frames"]) == 150
    paper = figs["paper-0-x"]["data"]
    assert len(paper) == 12 and len(base64.b64decode(paper[0]["x"]["bdata"])) == 4 * 10001


def test_plain_embedding(tanaka):
    result = hexadyn.inverse_dynamics(tanaka, Motion.at_rest(tanaka.neutral_pose[None].repeat(3, axis=0), time=[0, 1, 2]))
    text = build_report(tanaka, [ReportSection("rest", result)], plotlyjs="plain")
    has_gzip = 'id="plotlyjs-gzip-base64"' in text
    assert not has_gzip and text.count("<script>") == 2
    with pytest.raises(ValueError, match="plotlyjs"):
        build_report(tanaka, [ReportSection("rest", result)], plotlyjs="cdn")


def test_scene_figure(long_result):
    hexapod, result = long_result
    fig = scene_figure(hexapod, result, max_frames=20)
    assert len(fig.frames) == 20 and len(fig.layout.sliders[0].steps) == 20
    assert [b.label for b in fig.layout.updatemenus[0].buttons] == ["\u25b6 Play", "\u275a\u275a Pause"]
    legs = next(tr for tr in fig.data if tr.name == "legs")
    assert legs.line.colorbar.title.text.startswith("Leg force [N]")
    assert legs.line.cmin == -legs.line.cmax == pytest.approx(-np.abs(result.leg_forces).max())
    joints = next(tr for tr in fig.data if tr.name == "platform joints A_i")
    assert list(joints.text) == [f"A{i}" for i in range(1, 7)]
    # frame k draws the legs from B_i to the platform joints at that sample
    k = int(frame_indices(len(result.time), 20)[7])
    frame = fig.frames[7]
    leg_trace = next(d for d in frame.data if d.type == "scatter3d" and len(d.x) == 18)
    L = np.hypot.reduce([np.subtract(leg_trace[c][1::3], leg_trace[c][0::3]) for c in "xyz"], axis=0)
    np.testing.assert_allclose(np.array(L) * 1e-3, result.leg_lengths[k], atol=2e-6)
    np.testing.assert_allclose(leg_trace.line.color[0::3], result.leg_forces[k], atol=1e-4)


def test_frame_indices():
    assert frame_indices(5, 10).tolist() == [0, 1, 2, 3, 4]
    idx = frame_indices(10001, 150)
    assert idx[0] == 0 and idx[-1] == 10000 and idx.size == 150


def test_time_series_extra_rows_and_nonuniform_time(tanaka):
    t = np.array([0.0, 0.1, 0.25, 0.5])
    poses = tanaka.neutral_pose + np.outer(t, [0.01, 0, 0, 0, 0, 0])
    result = hexadyn.inverse_dynamics(tanaka, Motion.at_rest(poses, time=t))
    extra = LegSeries("pressure", "Pressure", "bar", np.full((4, 6), 2e5), scale=1e-5, limit=1.5e5)
    fig = time_series_figure(result, [extra])
    assert len(fig.data) == 24
    assert fig.layout.hovermode == "x unified" and fig.layout.hoversubplots == "axis"
    assert {tr.yaxis for tr in fig.data} == {"y", "y2", "y3", "y4"} and {tr.xaxis for tr in fig.data} == {"x"}
    assert [tr.showlegend for tr in fig.data[:7]] == [True] * 6 + [False]
    np.testing.assert_allclose(fig.data[0].x, t)
    text = build_report(tanaka, [ReportSection("steps", result, extra_series=(extra,))])
    assert "Peak pressure [bar]" in text and 'class="over"' in text


def test_margins_marked(long_result):
    hexapod, result = long_result
    peak = np.abs(result.leg_forces).max(axis=0)
    lim = hexapod.with_leg_limits([0.15, 0.30])
    text = build_report(lim, [ReportSection("surge", result)], force_limit=peak.max() * 0.99, speed_limit=10.0)
    summary = text[text.index('<table class="summary">'):text.index("</table>")]
    # the peak force and the force margin of each leg over the limit
    assert summary.count('class="over"') == 2 * int(np.sum(peak > peak.max() * 0.99))
    assert "no limits" not in summary  # length margins computed
    assert "Length limits [mm]" in text and "150.00 .. 300.00" in text


def test_paper_figure(long_result):
    _, result = long_result
    fig = paper_figure(result, "x")
    assert fig.layout.xaxis.title.text == "Surge x [mm]" and fig.layout.yaxis2.title.text == "Force [N]"
    with pytest.raises(ValueError, match="axis"):
        paper_figure(result, "w")


def test_assumptions_and_parameters(tanaka):
    loaded = tanaka.with_payload(hexadyn.RigidBody.point_mass(1.0, [0, 0, 0.05], name="tool"))
    result = hexadyn.inverse_dynamics(loaded, Motion.at_rest(loaded.neutral_pose))
    text = build_report(loaded, [ReportSection("rest", result)], assumptions=["Custom assumption."], gravity=9.81)
    assert "Legs massless" in text and "Custom assumption." in text and "|g| = 9.81" in text
    assert "payload 1 (tool)" in text and "moving body (total)" in text


def run_cli(*args):
    from _cli_helpers import run_hexadyn

    return run_hexadyn(*args)


def test_cli_report_and_mjcf(tmp_path):
    out = tmp_path / "r.html"
    proc = run_cli("report", "examples/tanaka2015_surge.toml", "--out", str(out), "--force-limit", "15 N")
    assert proc.returncode == 0, proc.stderr
    assert out.stat().st_size < 3e6 and 'class="over"' in out.read_text()
    again = run_cli("report", "examples/tanaka2015_surge.toml", "--out", str(out))
    assert again.returncode == 2 and "pass --force" in again.stderr and again.stderr.count("\n") == 1
    bad = run_cli("report", "examples/tanaka2015_surge.toml", "--out", str(tmp_path / "b.html"), "--force-limit", "3 kg")
    assert bad.returncode == 2 and bad.stderr.startswith("hexadyn: error: --force-limit")
    xml = tmp_path / "h.xml"
    proc = run_cli("export", "mjcf", "examples/payload_and_loads.toml", "--out", str(xml))
    assert proc.returncode == 0, proc.stderr
    assert xml.read_text().count("<connect ") == 6 and xml.read_text().count("<motor ") == 6


def test_long_motion_with_actuator_is_decimated_and_summarised_in_full():
    """Plots of a long motion show every k-th sample, actuator series included; the summary
    table (with the actuator's rows) uses every sample."""
    from hexadyn.io.config import load_config
    from hexadyn.viz.report import report_from_config, summary_table

    cfg = load_config("examples/hydraulic_tanaka2015.toml")
    full = hexadyn.inverse_dynamics(cfg.hexapod, cfg.motion, loads=cfg.loads, gravity=cfg.gravity,
                                    max_condition=cfg.max_condition)
    n = len(full.time)
    stride = -(-n // 97)
    assert stride > 1
    text = report_from_config(cfg, max_samples=97, max_frames=10, plotlyjs="plain")
    assert f"plots show every {stride}th sample" in text
    table = summary_table(cfg.hexapod, full, speed_limit=cfg.hexapod.actuator.limits.speed,
                          extra=ReportSection("", full).series())
    assert table in text and "Peak pressure [bar]" in table and f"{n} samples" in table
    ts = figures(text)["timeseries-0"]["data"]
    rows = {tr["meta"] for tr in ts}
    assert {"pressure", "flow", "actuator_force"} <= rows
    n_plotted = len(range(0, n, stride))
    assert all(len(base64.b64decode(tr["y"]["bdata"])) == 4 * n_plotted for tr in ts)
