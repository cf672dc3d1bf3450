"""``hexadyn run`` streams: the table chunk by chunk (CSV or Parquet), memory flat in the samples."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from _cli_helpers import hexadyn_exe, run_cli
from _memory import peak_rss_of

from hexadyn.cli import commands

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
ROOT = EXAMPLES.parent
SURGE = EXAMPLES / "tanaka2015_surge.toml"  # 401 samples


def _pyarrow_parquet():
    """pyarrow.parquet; a skip where the parquet extra is missing, except in CI (which installs [test])."""
    if os.environ.get("CI"):
        import pyarrow.parquet

        return pyarrow.parquet
    return pytest.importorskip("pyarrow.parquet", reason='the parquet extra is not installed: pip install "hexadyn[parquet]"')


def _one_shot_frame(config: Path) -> pd.DataFrame:
    from hexadyn import inverse_dynamics
    from hexadyn.io.config import load_config

    cfg = load_config(config)
    return inverse_dynamics(cfg.hexapod, cfg.motion, loads=cfg.loads, gravity=cfg.gravity,
                            max_condition=cfg.max_condition).to_dataframe()


def test_parquet_table_has_the_csv_columns_and_the_one_shot_values_bit_for_bit(tmp_path, monkeypatch):
    pq = _pyarrow_parquet()
    from hexadyn.io import tables

    monkeypatch.setattr(commands, "CHUNK", 150)  # 401 samples: three chunks,
    monkeypatch.setattr(tables, "ROW_GROUP_ROWS", 300)  # two row groups
    code, stdout, stderr = run_cli("run", SURGE, "--out", tmp_path / "out", "--format", "parquet,csv", "--no-plots",
                                   cwd=tmp_path)
    assert code == 0, stderr
    out = tmp_path / "out"
    assert sorted(p.name for p in out.iterdir()) == ["config.toml", "legs.csv", "legs.parquet", "summary.json"]
    table, csv, whole = pd.read_parquet(out / "legs.parquet"), pd.read_csv(out / "legs.csv"), _one_shot_frame(SURGE)
    assert list(table.columns) == list(csv.columns) == list(whole.columns)
    assert "force_1_N" in table.columns and "speed_6_m_per_s" in table.columns
    pd.testing.assert_frame_equal(table, whole, check_exact=True)
    pd.testing.assert_frame_equal(csv, whole, check_exact=True, check_dtype=False)  # an all-zero column reads as int
    meta = pq.ParquetFile(out / "legs.parquet").metadata
    assert [meta.row_group(i).num_rows for i in range(meta.num_row_groups)] == [300, 101]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["samples"] == 401
    assert summary["legs"][0]["peak_force_N"] >= table["force_1_N"].abs().max()  # continuous time: >= the samples'


def test_format_chooses_the_table_and_the_plots(tmp_path):
    code, _, stderr = run_cli("run", SURGE, "--out", tmp_path / "a", "--format", "svg", cwd=tmp_path)
    assert code == 0, stderr
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == [
        "config.toml", "forces.svg", "legs.csv", "lengths.svg", "speeds.svg", "summary.json"]
    code, _, stderr = run_cli("run", SURGE, "--out", tmp_path / "b", "--format", "csv, XLS", "--no-plots", cwd=tmp_path)
    assert code == 2
    assert stderr == ("hexadyn: error: --format: expected csv or parquet (the table) and png, svg or pdf (the plots), "
                      "comma separated, got 'csv, XLS'\n")
    assert not (tmp_path / "b").exists()


def test_parquet_without_pyarrow_names_the_extra_and_writes_nothing(tmp_path):
    out = tmp_path / "out"
    code = ("import sys\nsys.modules['pyarrow'] = None\nfrom hexadyn.cli import main\n"
            f"main(['run', {str(SURGE)!r}, '--out', {str(out)!r}, '--format', 'parquet'])")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert res.returncode == 2, res.stderr
    assert res.stderr == ('hexadyn: error: hexadyn run --format parquet needs pyarrow, which is not installed: '
                          'pip install "hexadyn[parquet]"\n')
    assert list(tmp_path.iterdir()) == []


def test_a_failure_in_a_later_chunk_leaves_no_table(tmp_path, monkeypatch):
    _pyarrow_parquet()
    monkeypatch.setattr(commands, "CHUNK", 40)
    config = tmp_path / "limited.toml"  # the legs reach 151-262 mm: too long from about sample 70 on
    config.write_text(SURGE.read_text().replace('neutral_height = "250 mm"      # assumed; the paper does not state it',
                                                'neutral_height = "250 mm"\nleg_limits = ["150 mm", "250 mm"]'))
    code, _, stderr = run_cli("run", config, "--out", tmp_path / "out", "--format", "parquet,csv", cwd=tmp_path)
    assert code == 2 and stderr.startswith(f"hexadyn: error: {config}: motion: sample ") and "outside its limits" in stderr
    sample = int(stderr.split("sample ")[1].split()[0])
    assert sample >= 40, stderr  # not in the first chunk
    assert sorted(p.name for p in tmp_path.iterdir()) == ["limited.toml"]


# --- memory flat in the number of samples ----------------------------------------------------

#: Doubles per sample the one-shot result holds (the issue's count) and the table columns.
RESULT_DOUBLES, TABLE_COLUMNS = 97, 63


def _long_config(tmp_path: Path, seconds: int) -> Path:
    path = tmp_path / f"long{seconds}.toml"
    path.write_text('schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n[motion]\n'
                    f'duration = "{seconds} s"\nsample_rate = "1 kHz"\n'
                    '[motion.surge]\namplitude = "90 mm"\nfrequency = "0.5 Hz"\n'
                    '[motion.heave]\namplitude = "20 mm"\nfrequency = "1.5 Hz"\n')
    return path


@pytest.mark.slow
def test_run_memory_is_flat_in_the_number_of_samples(tmp_path):
    """``hexadyn run --format parquet`` of 2e5 and 1e6 samples: the same peak RSS, within 60 MB.

    Holding the run whole would take 8e5 x (97 + 63) doubles = 1 GB more for the longer run
    (measured by hand: 1e6 samples peak at about 380 MB, 2e5 at the same, the imports alone
    about 280 MB).
    """
    _pyarrow_parquet()
    peaks = {}
    for seconds in (200, 1000):
        config = _long_config(tmp_path, seconds)
        peaks[seconds] = peak_rss_of([hexadyn_exe(), "run", str(config), "--out", f"out{seconds}", "--format",
                                       "parquet", "--no-plots"], tmp_path)
        assert len(pd.read_parquet(tmp_path / f"out{seconds}" / "legs.parquet", columns=["time_s"])) == seconds * 1000 + 1
        for p in (tmp_path / f"out{seconds}").iterdir():
            p.unlink()  # 400 MB of table
    grown = peaks[1000] - peaks[200]
    whole = 800_000 * (RESULT_DOUBLES + TABLE_COLUMNS) * 8
    assert grown < 60e6, f"peak RSS {peaks[200] / 1e6:.0f} MB -> {peaks[1000] / 1e6:.0f} MB (whole: +{whole / 1e6:.0f} MB)"


def test_a_failure_too_long_to_rerun_whole_is_reported_with_stream_sample_numbers(tmp_path, monkeypatch):
    """Where the whole motion may not be run at once (the memory budget), the refused sample is
    still numbered from the start of the motion; the counts are the chunk's, and say so."""
    from hexadyn._arrays import set_memory_budget

    monkeypatch.setattr(commands, "CHUNK", 40)
    config = tmp_path / "limited.toml"
    config.write_text(SURGE.read_text().replace('neutral_height = "250 mm"      # assumed; the paper does not state it',
                                                'neutral_height = "250 mm"\nleg_limits = ["150 mm", "250 mm"]'))
    _, _, whole = run_cli("run", config, "--out", tmp_path / "out", "--no-plots", cwd=tmp_path)
    assert "sample 64 (t = 0.32 s): leg 2 needs length 0.250111 m" in whole and "(110 of 401 samples" in whole
    # 401 samples need about 119 kiB as inputs: 150 kB builds them but not the one-shot rerun;
    # 100 kB does not even build the whole motion
    for budget in ("150 kB", "100 kB"):
        set_memory_budget(budget)
        try:
            code, _, stderr = run_cli("run", config, "--out", tmp_path / "out", "--no-plots", cwd=tmp_path)
        finally:
            set_memory_budget(None)
        assert code == 2
        assert "sample 64 (t = 0.32 s): leg 2 needs length 0.250111 m" in stderr, stderr
        assert stderr.rstrip().endswith("(16 of 40 samples are unreachable) [chunk 1: samples 40-79 of the stream]")
        assert sorted(p.name for p in tmp_path.iterdir()) == ["limited.toml"]
