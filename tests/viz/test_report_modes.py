"""The report's modal section: frequency table and animated mode shapes from the library's modes."""

from __future__ import annotations

import json
import re

import numpy as np

import hexadyn
from hexadyn.io.config import loads_config
from hexadyn.viz.report import report_from_config

CONFIG = """schema_version = 1
[hexapod]
preset = "tanaka2015"
[stiffness]
leg_stiffness = "2e5 N/m"
leg_damping = "40 N*s/m"
min_frequency = "35 Hz"
[motion]
duration = "1 s"
sample_rate = "50 Hz"
[motion.heave]
amplitude = "20 mm"
frequency = "1 Hz"
"""


def figures(text: str) -> dict[str, dict]:
    return {m.group(1): json.loads(m.group(2).replace("<\\/", "</")) for m in re.finditer(
        r'<script type="application/json" class="figure-data" data-target="([^"]+)">(.*?)</script>', text, re.S)}


def test_modal_section(tmp_path):
    cfg = loads_config(CONFIG)
    text = report_from_config(cfg, plotlyjs="plain")
    res = hexadyn.modes(cfg.hexapod, cfg.hexapod.neutral_pose, gravity=cfg.gravity)
    assert '<h2 id="modes">Modes</h2>' in text and '<a href="#modes">Modes</a>' in text
    rows = re.findall(r"<tr><td>(\d)</td><td>([^<]+)</td><td>([^<]+)</td><td>([^<]+)</td></tr>", text)
    assert [r[1] for r in rows] == [f"{f:.4g}" for f in res.frequencies]
    assert [r[3] for r in rows] == list(res.labels)
    figs = figures(text)
    shapes = figs["mode-shapes"]
    assert [b["label"] for b in shapes["layout"]["updatemenus"][0]["buttons"]] == \
        [f"Mode {j + 1}: {f:.4g} Hz" for j, f in enumerate(res.frequencies)]
    low = figs["lowest-frequency"]
    trace = hexadyn.design.stiffness_along_motion(cfg.hexapod, cfg.motion, gravity=cfg.gravity)
    np.testing.assert_allclose(low["data"][0]["y"], trace.lowest_frequency, rtol=1e-12)
    # without leg stiffness there is no modal section
    plain = loads_config(CONFIG.split("[stiffness]")[0] + "[motion]" + CONFIG.split("[motion]")[1])
    assert 'id="modes"' not in report_from_config(plain, plotlyjs="plain")
