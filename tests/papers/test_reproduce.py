"""``hexadyn reproduce tanaka2015``: figure files, the data behind them, and their physics."""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET

import numpy as np
import pandas as pd
import pytest

from _cli_helpers import run_hexadyn
from hexadyn import inverse_dynamics, presets
from hexadyn.papers import tanaka2015 as rep


@pytest.fixture(scope="module")
def out(tmp_path_factory):
    folder = tmp_path_factory.mktemp("repro") / "tanaka2015"
    res = run_hexadyn("reproduce", "tanaka2015", "--out", folder)
    assert res.returncode == 0, res.stderr
    assert res.stderr == ""
    assert "peak force" in res.stdout
    return folder


def test_files(out):
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted([f"{f}.{e}" for f in ("fig5", "fig6", "fig7") for e in ("png", "svg")]
                           + [f"{c.key}.csv" for c in rep.CASES] + ["summary.md"])


@pytest.mark.parametrize("fig", ["fig5", "fig6", "fig7"])
def test_images_are_valid(out, fig):
    data = (out / f"{fig}.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    width, height = struct.unpack(">II", data[16:24])
    assert 1000 <= width <= 4000 and 500 <= height <= 2000
    assert len(data) > 20_000
    root = ET.parse(out / f"{fig}.svg").getroot()
    assert root.tag.endswith("svg")
    text = (out / f"{fig}.svg").read_text()
    for label in ("Cylinder 1", "Cylinder 6", "Cylinder force [N]"):
        assert label in text
    assert ("Surge x [mm]" in text) or ("Yaw" in text)


def test_fig5_csv_matches_library(out):
    frame = pd.read_csv(out / "fig5.csv")
    hexapod = presets.tanaka2015()
    res = inverse_dynamics(hexapod, rep.case_motion(hexapod, rep.CASES[0]))
    assert len(frame) == rep.SAMPLES_PER_PERIOD + 1
    np.testing.assert_allclose(frame["x_m"], res.pose[:, 0], rtol=0, atol=1e-15)
    assert np.max(np.abs(frame["x_m"])) == pytest.approx(0.090, rel=1e-9)
    for i in range(6):
        np.testing.assert_allclose(frame[f"force_{i + 1}_N"], res.leg_forces[:, i], rtol=1e-14, atol=1e-12)
        np.testing.assert_allclose(frame[f"stretch_{i + 1}_m"], res.leg_stretch[:, i], rtol=1e-14, atol=1e-15)


@pytest.mark.parametrize("key", [c.key for c in rep.CASES])
def test_force_against_axis_is_single_valued(out, key):
    """Samples k and N/2 - k share x (or psi) with opposite velocity: forces must agree."""
    frame = pd.read_csv(out / f"{key}.csv")
    case = next(c for c in rep.CASES if c.key == key)
    axis = {"x": "x_m", "yaw": "yaw_rad"}[case.axis]
    n = rep.SAMPLES_PER_PERIOD
    k = np.arange(n // 2 + 1)
    a = frame[axis].to_numpy()
    np.testing.assert_allclose(a[k], a[n // 2 - k], rtol=0, atol=1e-12)
    forces = frame[[f"force_{i}_N" for i in range(1, 7)]].to_numpy()
    scale = np.abs(forces).max()
    assert np.max(np.abs(forces[k] - forces[n // 2 - k])) < 1e-9 * scale
    k2 = np.arange(n // 2, n + 1)
    assert np.max(np.abs(forces[k2] - forces[3 * n // 2 - k2])) < 1e-9 * scale


def test_symmetries_and_faster_needs_more(out):
    f = {c.key: pd.read_csv(out / f"{c.key}.csv")[[f"force_{i}_N" for i in range(1, 7)]].to_numpy() for c in rep.CASES}
    # yaw: legs 1, 3, 5 and 2, 4, 6 carry equal forces (to Table 1's 0.1 mm rounding)
    for F in (f["fig6"], f["fig7b"]):
        for group in ((0, 2, 4), (1, 3, 5)):
            assert np.max(np.abs(F[:, group] - F[:, [group[0]]])) < 2e-3 * np.abs(F).max()
    # surge: mirror pairs (1, 6), (2, 5), (3, 4)
    for F in (f["fig5"], f["fig7a"]):
        for i, j in ((0, 5), (1, 4), (2, 3)):
            assert np.max(np.abs(F[:, i] - F[:, j])) < 2e-3 * np.abs(F).max()
    assert np.abs(f["fig7a"]).max() > np.abs(f["fig5"]).max()
    assert np.abs(f["fig7b"]).max() > np.abs(f["fig6"]).max()


def test_summary(out):
    text = (out / "summary.md").read_text()
    for piece in ("Neutral height", "250 mm", "9.80665 m/s^2", "401 samples", "Peak force", "Stroke used",
                  "Fig. 5", "Fig. 7(b)", "massless"):
        assert piece in text
    results = rep.run()
    assert f"{rep.peak_forces(results['fig5']).max():.2f}" in text


def test_existing_output_folder_is_refused(out):
    before = sorted((p.name, p.stat().st_mtime_ns) for p in out.iterdir())
    res = run_hexadyn("reproduce", "tanaka2015", "--out", out)
    assert res.returncode == 2
    assert res.stderr.strip() == f"hexadyn: error: --out {out}: folder exists and is not empty; pass --force to overwrite its files"
    assert sorted((p.name, p.stat().st_mtime_ns) for p in out.iterdir()) == before


def test_html_report_has_a_section_and_paper_plot_per_case():
    """``reproduce --report``: one section per case, each with the plots against its axis."""
    import re

    hexapod = presets.tanaka2015(neutral_height=0.3)
    results = rep.run(hexapod, gravity=9.81, samples_per_period=200)
    text = rep.report_for_reproduce(results, hexapod, gravity=9.81, samples_per_period=200,
                                    assumptions=["Extra note."], max_frames=10, plotlyjs="plain")
    assert "<title>Tanaka et al. (2015), Section 5, reproduced by hexadyn</title>" in text
    targets = re.findall(r'class="figure-data" data-target="([^"]+)"', text)
    expected = [f"{kind}-{k}" for k in range(len(rep.CASES)) for kind in ("scene", "timeseries")]
    expected += [f"paper-{k}-{c.axis}" for k, c in enumerate(rep.CASES)]
    assert sorted(targets) == sorted(expected)
    for k, case in enumerate(rep.CASES):
        assert f'<h2 id="section-{k}">{case.label}: {case.title.lstrip("(ab) ")}</h2>' in text
    for piece in ("Neutral height of O' above O: 300 mm", "|g| = 9.81", "200 intervals", "201 samples plotted",
                  "Extra note."):
        assert piece.replace("'", "&#x27;") in text
