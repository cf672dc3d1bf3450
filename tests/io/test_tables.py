"""Per-sample tables written chunk by chunk (CSV, Parquet): same columns, atomic, bit for bit."""

import os

import numpy as np
import pandas as pd
import pytest

from hexadyn.errors import ArgumentError
from hexadyn.io.tables import TABLE_FORMATS, require_format, table_file

if not os.environ.get("CI"):  # the parquet extra is in [test] (tools/setup_test_env.py): CI must run these
    pytest.importorskip("pyarrow", reason='the parquet extra is not installed: pip install "hexadyn[parquet]"')


def _frames(rng, sizes):
    start = 0
    for n in sizes:
        yield pd.DataFrame({"time_s": np.arange(start, start + n) * 1e-3, "force_1_N": rng.normal(size=n) * 1e3,
                            "singular": rng.random(n) < 0.1})
        start += n


def _read(path, fmt):
    return pd.read_parquet(path) if fmt == "parquet" else pd.read_csv(path)


@pytest.mark.parametrize("fmt", TABLE_FORMATS)
def test_chunks_read_back_as_one_table_bit_for_bit(tmp_path, rng, fmt, monkeypatch):
    from hexadyn.io import tables

    monkeypatch.setattr(tables, "ROW_GROUP_ROWS", 8)  # chunks of 7 and 1 rows make one row group
    path = tmp_path / f"legs.{fmt}"
    frames = list(_frames(rng, [7, 1, 30]))
    with table_file(path, fmt) as write:
        for frame in frames:
            write(frame)
    back = _read(path, fmt)
    whole = pd.concat(frames, ignore_index=True)
    assert list(back.columns) == list(whole.columns)
    pd.testing.assert_frame_equal(back, whole, check_exact=True)
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]
    if fmt == "parquet":
        import pyarrow.parquet as pq

        meta = pq.ParquetFile(path).metadata
        assert [meta.row_group(i).num_rows for i in range(meta.num_row_groups)] == [8, 30]


@pytest.mark.parametrize("fmt", TABLE_FORMATS)
def test_a_failure_midway_leaves_no_file(tmp_path, rng, fmt):
    path = tmp_path / f"legs.{fmt}"
    path.write_text("old")
    frames = _frames(rng, [5, 5])
    with pytest.raises(RuntimeError, match="boom"):
        with table_file(path, fmt) as write:
            write(next(frames))
            raise RuntimeError("boom")
    assert path.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == [path.name]


@pytest.mark.parametrize("fmt", TABLE_FORMATS)
def test_chunks_with_other_columns_are_refused_naming_the_file(tmp_path, rng, fmt):
    path = tmp_path / f"legs.{fmt}"
    first, second = _frames(rng, [3, 3])
    with pytest.raises(ArgumentError, match=rf"legs.{fmt}: a chunk's columns differ from the first chunk's "
                                            r"\(new: \['extra'\], missing: \['singular'\]\)"):
        with table_file(path, fmt) as write:
            write(first)
            write(second.rename(columns={"singular": "extra"}))
    assert not path.exists()


def test_an_empty_table_is_a_valid_file(tmp_path):
    with table_file(tmp_path / "t.parquet", "parquet"):
        pass
    assert len(pd.read_parquet(tmp_path / "t.parquet")) == 0


def test_formats_are_checked():
    with pytest.raises(ArgumentError, match="fmt: expected one of csv, parquet, got 'xlsx'"):
        require_format("xlsx")
