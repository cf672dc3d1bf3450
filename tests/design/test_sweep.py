"""Sweeps: serial, process and Dask backends give the same table; error rows; Pareto mask;
sweep files; plots."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hexadyn.design import sweep as sw

FIXED = dict(neutral_height=0.25, platform_spacing=0.35, stroke=0.12, force=300.0, speed=0.3,
             frequencies=(0.5, 2.0), envelope_axes=("x", "yaw"), workspace_samples=4096)
GRID = {"base_radius": [0.2, 0.3], "platform_radius": [0.15, 0.2], "base_spacing": [0.3, 2.5]}


@pytest.fixture(scope="module")
def serial_table():
    sets = sw.expand(GRID) + [{"base_radius": 0.25, "platform_radius": 0.0, "base_spacing": 0.3}]
    return sets, sw.sweep(sw.symmetric_metrics, sets, fixed=FIXED, backend="serial")


def test_grid_expansion_order():
    sets = sw.expand({"a": [1, 2], "b": [3, 4], "c": 5})
    assert sets == [{"a": 1, "b": 3, "c": 5}, {"a": 1, "b": 4, "c": 5}, {"a": 2, "b": 3, "c": 5}, {"a": 2, "b": 4, "c": 5}]
    assert sw.expand([{"a": 1}]) == [{"a": 1}]
    with pytest.raises(TypeError, match=r"parameters\[0\]"):
        sw.expand([1])


def test_serial_table_rows_columns_and_error_row(serial_table):
    sets, table = serial_table
    assert len(table) == len(sets)
    assert list(table.columns[:3]) == ["base_radius", "platform_radius", "base_spacing"]
    assert table.columns[-1] == "error"
    for col in ("workspace_volume_m3", "condition_number", "payload_capacity_kg", "inscribed_sphere_m",
                "travel_yaw_max_rad", "envelope_x_2Hz_m", "envelope_yaw_0.5Hz_binding"):
        assert col in table.columns
    ok = table.error.isna()
    assert ok[:-1].all()
    assert not ok.iloc[-1] and "Error" in table.error.iloc[-1]
    assert np.isnan(table.workspace_volume_m3.iloc[-1])
    assert (table.workspace_volume_m3[ok] > 0).all()
    assert (table.condition_number[ok] > 1).all()
    pd.testing.assert_frame_equal(table[["base_radius", "platform_radius", "base_spacing"]],
                                  pd.DataFrame(sets))


def test_process_and_dask_match_serial(serial_table):
    sets, serial = serial_table
    process = sw.sweep(sw.symmetric_metrics, sets, fixed=FIXED, backend="process", workers=2, chunksize=2)
    pd.testing.assert_frame_equal(serial, process)
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        dask = sw.sweep(sw.symmetric_metrics, sets, fixed=FIXED, backend="dask", client=client, chunksize=3)
    pd.testing.assert_frame_equal(serial, dask)


def test_bad_options():
    with pytest.raises(ValueError, match="backend"):
        sw.sweep(sw.symmetric_metrics, [], backend="threads")
    with pytest.raises(ValueError, match="workers"):
        sw.sweep(sw.symmetric_metrics, [], workers=0)
    table = sw.sweep(sw.symmetric_metrics, [{"base_radius": 0.2}], backend="serial")
    assert "missing parameter(s)" in table.error.iloc[0]
    table = sw.sweep(sw.symmetric_metrics, [{"colour": "red"}], backend="serial")
    assert "unknown parameter(s) colour" in table.error.iloc[0]


def test_pareto_front_hand_made():
    t = pd.DataFrame({"cost": [1.0, 2.0, 3.0, 1.5, 2.0, np.nan, 1.0],
                      "gain": [1.0, 3.0, 3.0, 0.5, 3.0, 9.0, 1.0]})
    # row 0 (1, 1) and its duplicate 6 kept; 1 and 4 (2, 3) kept; 2 dominated by 1; 3 by 0; 5 NaN
    mask = sw.pareto_front(t, minimize=["cost"], maximize=["gain"])
    assert mask.tolist() == [True, True, False, False, True, False, True]
    assert sw.pareto_front(t, minimize=["cost"]).tolist() == [True, False, False, False, False, False, True]
    with pytest.raises(KeyError, match="no column"):
        sw.pareto_front(t, minimize=["weight"])
    with pytest.raises(ValueError, match="at least one"):
        sw.pareto_front(t)


def test_write_table_csv_and_parquet(tmp_path, serial_table):
    _, table = serial_table
    sw.write_table(table, tmp_path / "t.csv")
    back = pd.read_csv(tmp_path / "t.csv")
    np.testing.assert_array_equal(back.workspace_volume_m3.to_numpy(), table.workspace_volume_m3.to_numpy())
    pytest.importorskip("pyarrow")
    sw.write_table(table, tmp_path / "t.parquet")
    # pandas may read the text columns back as its string dtype: compare values
    back = pd.read_parquet(tmp_path / "t.parquet")
    pd.testing.assert_frame_equal(back.drop(columns="error"), table.drop(columns="error"), check_dtype=False)
    assert back.error.isna().tolist() == table.error.isna().tolist() and back.error.iloc[-1] == table.error.iloc[-1]
    with pytest.raises(ValueError, match=r"\.csv or \.parquet"):
        sw.write_table(table, tmp_path / "t.xlsx")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv", "t.parquet"]


def test_design_plots_return_handles(serial_table):
    from hexadyn import design, presets
    from hexadyn.viz import design as dp
    from hexadyn.model.actuators import ActuatorLimits

    _, table = serial_table
    ok = table[table.error.isna()]
    mask = sw.pareto_front(ok, minimize=["condition_number"], maximize=["workspace_volume_m3"])
    h = dp.plot_pareto(ok, "condition_number", "workspace_volume_m3", mask=mask)
    assert h.axes.get_ylabel() == "workspace volume [m^3]" and h.axes.get_xlabel() == "condition number [-]"
    hexapod = presets.tanaka2015()
    limits = ActuatorLimits(stroke=(0.15, 0.26), speed=0.3)
    ws = design.workspace_volume(hexapod, limits, samples=4096)
    s = dp.plot_workspace_slice(ws, resolution=40)
    assert s.axes.get_xlabel() == "x [mm]" and s.axes.get_ylabel() == "y [mm]"
    c = dp.plot_condition_map(hexapod, ws, axis="x", resolution=30)
    assert c.colorbar is not None and c.axes.get_xlabel() == "y [mm]"
    env = design.motion_envelope(hexapod, limits, (0.5, 2.0), axes=("x", "yaw"))
    e = dp.plot_envelope(env, quantity="velocity", kind="rotation")
    assert e.axes.get_ylabel() == "Peak velocity [deg/s]" and e.axes.get_xscale() == "log"
    fig = dp.envelope_figure(env)
    assert fig.axes.shape == (3, 2)
    with pytest.raises(ValueError, match="axis"):
        dp.plot_workspace_slice(ws, axis="roll")
