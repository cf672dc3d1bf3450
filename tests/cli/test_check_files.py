"""``hexadyn check`` on every kind of input file: configs, sweep files and CSV tables."""

from __future__ import annotations

from pathlib import Path

import pytest

from _cli_helpers import run_hexadyn, run_many

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
EXAMPLE_FILES = sorted(p for p in EXAMPLES.rglob("*") if p.is_file())


def test_check_accepts_every_shipped_example_file():
    assert len(EXAMPLE_FILES) >= 11, EXAMPLE_FILES
    results = run_many([["check", p] for p in EXAMPLE_FILES], cwd=EXAMPLES, workers=4)
    for path, r in zip(EXAMPLE_FILES, results):
        assert r.returncode == 0, (path, r.stderr)
        assert r.stdout.rstrip().splitlines()[-1].startswith(f"OK: {path}"), (path, r.stdout)


def test_check_describes_a_sweep_file():
    r = run_hexadyn("check", EXAMPLES / "sweeps" / "symmetric.toml")
    assert r.returncode == 0, r.stderr
    assert "18 parameter sets varying base_radius, base_spacing, platform_radius" in r.stdout
    assert "base_radius: 200 mm, 250 mm, 300 mm" in r.stdout
    assert "maximize workspace_volume_m3" in r.stdout


def test_check_describes_csv_files():
    r = run_hexadyn("check", EXAMPLES / "poses.csv", EXAMPLES / "loads.csv")
    assert r.returncode == 0, r.stderr
    assert "sampled poses (a [motion] file): 201 rows" in r.stdout
    assert "[motion.units]" in r.stdout  # poses.csv has no units in its header
    assert "a load history (a [[load]] file): 41 rows" in r.stdout
    assert "uniform time step 0.05 s (20 Hz)" in r.stdout


@pytest.mark.parametrize("text, fragment", [
    ("time_s,fx_N\n0,1\n0,2\n", "time must increase strictly"),
    ("time_s,fx_N\n0,1\n1,abc\n", "column 'fx_N', data row 2: not a finite number"),
    ("a,b\n1,2\n", "not a hexadyn CSV file"),
    ("time,x,y,z\n0,0,0,0\n1,0,0,0\n", "missing column(s) roll, pitch, yaw"),
    ("time_s,fx_kg\n0,1\n1,2\n", "column 'fx_kg'"),
])
def test_check_rejects_bad_csv_files(tmp_path, text, fragment):
    p = tmp_path / "bad.csv"
    p.write_text(text)
    r = run_hexadyn("check", p)
    assert r.returncode == 2
    assert fragment in r.stderr and str(p) in r.stderr, r.stderr


def test_check_rejects_a_bad_sweep_file_naming_the_key(tmp_path):
    p = tmp_path / "sweep.toml"
    p.write_text('schema_version = 1\n[sweep]\n[sweep.grid]\nbase_radius = ["200 mm", "9 kg"]\n')
    r = run_hexadyn("check", p)
    assert r.returncode == 2
    assert "sweep.grid.base_radius[1]" in r.stderr, r.stderr
