"""Issue 12: a sweep reports its failed geometries by cause, and says why when all fail."""

from __future__ import annotations

import os

import numpy as np
import pytest

from _cli_helpers import run_cli
from hexadyn.design import sweep as sw

FIXED = dict(platform_spacing=np.deg2rad(20), neutral_height=0.25, platform_mass=4.0, stroke=0.12,
             speed=0.3, force=300.0, frequencies=[0.5], envelope_axes=["x"], workspace_samples=512)


def _table(parameters):
    return sw.sweep(sw.symmetric_metrics, parameters, fixed=FIXED, backend="serial")


def test_failures_are_counted_by_cause_with_the_first_example():
    fixed = {k: v for k, v in FIXED.items() if k != "neutral_height"}
    table = sw.sweep(sw.symmetric_metrics, {"base_radius": [0.2], "platform_radius": [0.0, 0.15],
                                            "neutral_height": [0.25, 0.0], "base_spacing": [0.3]},
                     fixed=fixed, backend="serial")
    assert int(table.error.notna().sum()) == 3  # one error row per failed geometry
    causes = sw.failure_summary(table)
    assert [c["count"] for c in causes] == [2, 1], causes
    for cause in causes:
        assert cause["first_error"] == table.error[cause["first_row"]]
    assert "platform_radius" in causes[0]["first_error"] and causes[0]["first_row"] == 0
    assert "neutral_pose" in causes[1]["first_error"] and "singular" in causes[1]["first_error"]
    assert sw.failure_summary(_table({"base_radius": [0.2], "platform_radius": [0.15],
                                      "base_spacing": [0.3]})) == []


def test_describe_failures_is_short_and_says_why():
    table = _table({"base_radius": [0.2, 0.25, 0.3], "platform_radius": [0.0], "base_spacing": [0.3]})
    text = sw.describe_failures(table)
    assert text.startswith("3 of 3 geometries failed: 3 x ")
    assert "platform_radius" in text and "row 0" in text
    assert "\n" not in text


SWEEP = """schema_version = 1
[sweep]
evaluate = "symmetric"
backend = "serial"
[sweep.fixed]
platform_spacing = "20 deg"
neutral_height = "250 mm"
platform_mass = "4 kg"
stroke = "120 mm"
speed = "0.3 m/s"
force = "300 N"
frequencies = ["0.5 Hz"]
envelope_axes = ["x"]
workspace_samples = 512
[sweep.grid]
base_radius = ["200 mm", "250 mm"]
platform_radius = {radii}
base_spacing = ["15 deg"]
[sweep.pareto]
maximize = ["workspace_volume_m3"]
minimize = ["condition_number"]
"""


def test_cli_sweep_where_every_geometry_fails_says_why(tmp_path):
    (tmp_path / "s.toml").write_text(SWEEP.format(radii='["0 mm"]'), encoding="utf-8")
    code, out, err = run_cli("sweep", "s.toml", "--out", "res", cwd=tmp_path)
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "s.toml" in err and "all 2 geometries failed" in err and "platform_radius" in err, err
    assert "no column" not in err
    assert sorted(os.listdir(tmp_path)) == ["s.toml"]


def test_cli_sweep_reports_failures_by_cause(tmp_path):
    (tmp_path / "s.toml").write_text(SWEEP.format(radii='["0 mm", "150 mm", "-10 mm"]'), encoding="utf-8")
    code, out, err = run_cli("sweep", "s.toml", "--out", "res", cwd=tmp_path)
    assert code == 0, err
    assert "4 of 6 geometries failed, by cause" in out
    assert "4 x ModelError: platform_radius: must be a positive finite number" in out  # one line per cause
    assert "first: row 0" in out
