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


def test_report_of_an_undersampled_motion_warns_in_one_line_and_says_so_in_the_report(tmp_path):
    from _cli_helpers import run_hexadyn

    cfg = tmp_path / "surge.toml"
    cfg.write_text(SURGE_1HZ)
    out = tmp_path / "r.html"
    proc = run_hexadyn("report", cfg, "--out", out, "--max-frames", "2", "--plotlyjs", "plain")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert len(lines) == 1, proc.stderr  # no raw Python warning (file, line, "SamplingWarning", source)
    assert lines[0].startswith(f"hexadyn: warning: {cfg}: motion: the motion's sample grid has 2 samples per period")
    assert "SamplingWarning" not in proc.stderr and "warnings.warn" not in proc.stderr
    html_text = out.read_text()
    note = html_text.split('<p class="warning" role="note">', 1)[1].split("</p>", 1)[0]
    assert "2 samples per period" in note and "fewer than 20" in note and "continuous time" in note
    assert html_text.count('class="warning"') == 1
    assert "<td>17.296</td>" in html_text  # the motion's peak force, not the samples' 9.05 N
