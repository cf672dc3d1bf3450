"""Issue 11 on the command line, the cases not covered next to their code: the power columns
(case 7) are those the docs define, and the report refuses a singular pose crossed between
samples (case 2) as run and check do."""

from __future__ import annotations

import json

import numpy as np

from _cli_helpers import run_many

YAW_100 = ('schema_version = 1\n[hexapod]\npreset = "tanaka2015"\nneutral_height = "250 mm"\n[motion]\nduration = "2 s"\n'
           'sample_rate = "200 Hz"\n[motion.yaw]\namplitude = "100 deg"\nfrequency = "0.5 Hz"\n')


def _columns(path):
    import pandas as pd

    frame = pd.read_csv(path)
    return {name: frame[name].to_numpy() for name in frame.columns}


def test_run_writes_the_documented_power_columns_and_the_report_refuses_a_crossing(tmp_path):
    yaw = tmp_path / "yaw.toml"
    yaw.write_text(YAW_100)
    run, report = run_many([("run", "examples/hydraulic_tanaka2015.toml", "--out", tmp_path / "out", "--no-plots"),
                            ("report", yaw, "--out", tmp_path / "yaw.html")])
    # case 7: hydraulic_power = p_fill Q (the filling chamber's pressure: the driving side's
    # where the actuator force and the leg speed agree, else the 3 bar back pressure), and the
    # mechanical power F_act v in its own column (docs/theory.md)
    assert run.returncode == 0, run.stderr
    c = _columns(tmp_path / "out" / "legs.csv")
    back = 3e5
    differs = 0
    for i in range(1, 7):
        F, v = c[f"actuator_force_{i}_N"], c[f"speed_{i}_m_per_s"]
        p, Q = c[f"pressure_{i}_bar"] * 1e5, c[f"flow_{i}_L_per_min"] / 6e4
        p_fill = np.where((F >= 0) == (v >= 0), p, back)
        np.testing.assert_allclose(c[f"hydraulic_power_{i}_W"], p_fill * Q, rtol=1e-9, atol=1e-9)
        np.testing.assert_allclose(c[f"mechanical_power_{i}_W"], F * v, rtol=1e-9, atol=1e-9)
        differs += int(np.any(np.abs(p * Q - p_fill * Q) > 0.05 * np.abs(p_fill * Q).max()))
    assert differs  # on this rig the driving-side p Q would have been wrong
    s = json.loads((tmp_path / "out" / "summary.json").read_text())
    total = sum(c[f"hydraulic_power_{i}_W"] for i in range(1, 7))
    assert s["actuators"]["peak_total_hydraulic_power_W"] >= total.max() * (1 - 1e-9)  # continuous time: >= samples
    # case 2: the report, like run and check, refuses the singular pose between samples 71 and 72
    assert report.returncode == 2, report.stdout
    assert "yaw.toml: motion: between samples 71 and 72" in report.stderr and "singular pose" in report.stderr
    assert len(report.stderr.strip().splitlines()) == 1
    assert not (tmp_path / "yaw.html").exists()
