"""Issue 11 on the command line: undersampled motions and singular poses crossed between samples."""

from __future__ import annotations

import json

from _cli_helpers import run_many

HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\nneutral_height = "250 mm"\n'
SURGE_1HZ = HEAD + '[motion]\nduration = "2 s"\nsample_rate = "1 Hz"\n[motion.surge]\namplitude = "90 mm"\nfrequency = "0.5 Hz"\n'
YAW_100 = HEAD + '[motion]\nduration = "2 s"\nsample_rate = "200 Hz"\n[motion.yaw]\namplitude = "100 deg"\nfrequency = "0.5 Hz"\n'


def test_undersampled_surge_reports_the_true_peak_and_says_so(tmp_path):
    # the case: 1 sample per second of a 0.5 Hz surge saw only the static load (9.05 N)
    cfg = tmp_path / "surge.toml"
    cfg.write_text(SURGE_1HZ)
    run, check = run_many([("run", cfg, "--out", tmp_path / "out", "--no-plots"), ("check", cfg)])
    assert run.returncode == 0, run.stderr
    assert "fewer than 20" in run.stderr and "surge.toml: motion" in run.stderr
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert s["samples"] == 3 and s["continuous_time"] is True
    assert s["sampling"]["resolves_motion"] is False and s["sampling"]["samples_per_period"] == 2.0
    peak = max(leg["peak_force_N"] for leg in s["legs"])
    assert abs(peak - 17.2956) < 1e-3  # the motion's peak, not 9.05 N
    assert "peak force 17.2956 N" in run.stdout
    assert check.returncode == 0 and "fewer than 20" in check.stderr and "17.296" in check.stdout


def test_yaw_through_the_singular_pose_is_an_error_for_run_and_check(tmp_path):
    cfg = tmp_path / "yaw.toml"
    cfg.write_text(YAW_100)
    run, check = run_many([("run", cfg, "--out", tmp_path / "out", "--no-plots"), ("check", cfg)])
    for res in (run, check):
        assert res.returncode == 2, res.stdout
        assert "yaw.toml: motion: between samples 71 and 72" in res.stderr
        assert "singular pose" in res.stderr and "condition number" in res.stderr
    assert not (tmp_path / "out").exists()
