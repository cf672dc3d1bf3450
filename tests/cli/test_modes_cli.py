"""``hexadyn modes``, run as the installed script: files hold the library's numbers; errors."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd

from _cli_helpers import run_many

import hexadyn
from hexadyn.io.config import load_config

CONFIG = """schema_version = 1
[hexapod]
preset = "tanaka2015"
leg_limits = ["150 mm", "260 mm"]
[actuator.hydraulic]
bore = "32 mm"
rod = "18 mm"
[stiffness]
leg_stiffness = "5e7 N/m"
leg_damping = "80 N*s/m"
bulk_modulus = "1.4 GPa"
dead_volume = ["20 cm^3", "15 cm^3"]
min_frequency = "300 Hz"
[motion]
duration = "1 s"
sample_rate = "20 Hz"
[motion.heave]
amplitude = "20 mm"
frequency = "1 Hz"
"""


def test_modes_command_writes_the_library_results(tmp_path):
    (tmp_path / "rig.toml").write_text(CONFIG)
    (tmp_path / "plain.toml").write_text('schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n')
    ok, bad = run_many([["modes", "rig.toml", "--out", "out"], ["modes", "plain.toml", "--out", "out2"]], cwd=tmp_path)
    assert ok.returncode == 0, ok.stderr
    out = tmp_path / "out"
    assert {p.name for p in out.iterdir()} == {"modes.csv", "modes.json", "mode_shapes.png", "lowest_frequency.csv",
                                               "lowest_frequency.png"}
    cfg = load_config(tmp_path / "rig.toml")
    res = hexadyn.modes(cfg.hexapod, cfg.hexapod.neutral_pose, gravity=cfg.gravity)
    summary = json.loads((out / "modes.json").read_text())
    np.testing.assert_allclose([m["frequency_Hz"] for m in summary["modes"]], res.frequencies, rtol=1e-12)
    np.testing.assert_allclose([m["damping_ratio"] for m in summary["modes"]], res.damping_ratios, rtol=1e-12)
    table = pd.read_csv(out / "modes.csv")
    np.testing.assert_allclose(table.frequency_Hz, res.frequencies, rtol=1e-12)
    trace = hexadyn.design.stiffness_along_motion(cfg.hexapod, cfg.motion, gravity=cfg.gravity)
    np.testing.assert_allclose(pd.read_csv(out / "lowest_frequency.csv").lowest_frequency_Hz, trace.lowest_frequency,
                               rtol=1e-12)
    assert f"{res.frequencies[0]:.4g} Hz" in ok.stdout and "(limit 300 Hz)" in ok.stdout
    assert ok.stdout.strip().splitlines()[-1].startswith("wrote 5 files to out: lowest_frequency.csv")
    # no leg stiffness: one line naming the table, exit status 2, no output folder
    assert bad.returncode == 2
    assert bad.stderr.strip().count("\n") == 0 and "plain.toml: stiffness:" in bad.stderr and "leg stiffness" in bad.stderr
    assert not (tmp_path / "out2").exists()
