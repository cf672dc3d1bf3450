"""units.read_columns: the one CSV reader of Motion.from_csv and the config files."""

from __future__ import annotations

import numpy as np
import pytest

from hexadyn.units import ColumnError, read_columns

DIMS = {"time": "time", "x": "length", "roll": "angle"}


def test_headers_give_units_and_aliases_pick_columns(tmp_path):
    f = tmp_path / "p.csv"
    f.write_text("t [ms],surge_mm,roll_deg,notes\n0,1,90,a\n500,2,180,b\n")
    cols = read_columns(f, DIMS, aliases={"t": "time", "surge": "x"})
    assert sorted(cols) == ["roll", "time", "x"]
    np.testing.assert_allclose(cols["time"], [0.0, 0.5])
    np.testing.assert_allclose(cols["x"], [1e-3, 2e-3])
    np.testing.assert_allclose(cols["roll"], [np.pi / 2, np.pi])


def test_declared_units_fill_bare_headers_and_must_agree(tmp_path):
    f = tmp_path / "p.csv"
    f.write_text("time,x_mm\n0,10\n1,20\n")
    cols = read_columns(f, DIMS, declared={"time": "min", "x": "mm"}, declared_at="motion.units")
    np.testing.assert_allclose(cols["time"], [0.0, 60.0])
    with pytest.raises(ColumnError, match=r"column 'x_mm' says 'mm' but units.x = 'cm'") as info:
        read_columns(f, DIMS, declared={"time": "s", "x": "cm"})
    assert info.value.about == "units"
    with pytest.raises(ColumnError, match=r"unknown column 'speed'; valid: time, x, roll") as info:
        read_columns(f, DIMS, declared={"speed": "m/s"})
    assert info.value.about == "units"
    with pytest.raises(ColumnError, match=r"column 'time' has no unit; write e.g. 'time_s' or declare motion.units.time"):
        read_columns(f, DIMS, declared_at="motion.units")


@pytest.mark.parametrize(
    "text, message",
    [
        ("time_s,x_m,x_mm\n0,0,0\n", r"p.csv: columns 'x_m' and 'x_mm' both give x"),
        ("time_s,x_N\n0,0\n", r"p.csv: column 'x_N': unit 'N' is not a length"),
        ("time_s,x_m\n0,nan\n", r"p.csv: column 'x_m', data row 1: not a finite number"),
        ("time_s,x_m\n0,0\n", r"p.csv: missing column\(s\) roll; expected time_s, x_m, roll_rad; found \['time_s', 'x_m'\]"),
    ],
)
def test_errors_name_file_and_column(tmp_path, text, message):
    f = tmp_path / "p.csv"
    f.write_text(text)
    with pytest.raises(ColumnError, match=message) as info:
        read_columns(f, DIMS, name="p.csv", required=tuple(DIMS), expected="time_s, x_m, roll_rad")
    assert info.value.about == "file"


def test_missing_file_says_where_it_looked(tmp_path):
    with pytest.raises(ColumnError, match=r"^none.csv: no such file \(looked in .*\)$"):
        read_columns(tmp_path / "none.csv", DIMS, name="none.csv")
    with pytest.raises(ColumnError, match=r"none.csv: no such file$"):
        read_columns(tmp_path / "none.csv", DIMS)
