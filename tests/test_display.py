"""Notebook-friendly results: short reprs, HTML tables, xarray datasets (xarray is required here:
it is in the test extra)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
import xarray as xr

import hexadyn
from hexadyn import Motion, Sinusoid, design, forward_dynamics, forward_kinematics, inverse_dynamics, simulate_tracking
from hexadyn.model.actuators import ActuatorLimits


@pytest.fixture(scope="module")
def results():
    h = hexadyn.presets.tanaka2015()
    m = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=200)
    inv = inverse_dynamics(h, m)
    short = m[:61]
    fd = forward_dynamics(h, inv.leg_forces[:61], force_times=short.time, initial_pose=short.pose[0],
                          initial_velocity=short.pose_rate[0], t_span=(0, 0.3), sample_rate=100)
    limits = ActuatorLimits(stroke=(0.15, 0.26), speed=0.3, force=100.0)
    return {
        "hexapod": h, "inverse": inv, "kinematics": inv.kinematics, "fk": forward_kinematics(h, inv.leg_lengths),
        "forward": fd, "tracking": simulate_tracking(h, short), "workspace": design.workspace_volume(h, limits, samples=1024),
        "capacity": design.payload_capacity(h, limits), "envelope": design.motion_envelope(h, limits, (0.5,), axes=("x",)),
    }


@pytest.mark.parametrize("name", ["inverse", "kinematics", "fk", "forward", "tracking", "workspace", "capacity", "envelope"])
def test_repr_is_short(results, name):
    text = repr(results[name])
    assert "\n" not in text and len(text) < 420, text
    assert "array(" not in text and "..., " not in text
    assert text.startswith(type(results[name]).__name__ + "(")


def test_repr_gives_n_and_peaks(results):
    text = repr(results["inverse"])
    assert "N=401" in text and "time=0..2 s" in text
    peak = np.abs(results["inverse"].leg_forces).max()
    assert f"sample peak force={peak:.4g} N (leg " in text  # the samples' peak, and says so
    assert "N=401" in repr(results["fk"]) and "converged 401" in repr(results["fk"])
    assert "e-14" not in repr(results["fk"])  # rounding noise shows as 0


@pytest.mark.parametrize("name", ["hexapod", "inverse", "kinematics", "fk", "forward", "tracking", "workspace", "capacity"])
def test_html_tables(results, name):
    page = results[name]._repr_html_()
    assert page.startswith("<div") and "<table>" in page and page.endswith("</div>")
    assert "&" not in page.replace("&amp;", "").replace("&#x27;", "").replace("&quot;", "").replace("&lt;", "").replace("&gt;", "")


def test_hexapod_html_has_joints_and_a_top_view(results):
    page = results["hexapod"]._repr_html_()
    assert "<svg" in page and page.count("<line") == 6 and "221.4, 40.0, 50.0" in page


def test_html_does_not_import_plotly():
    code = ("import sys, hexadyn; h = hexadyn.presets.tanaka2015(); h._repr_html_(); "
            "m = hexadyn.Motion.at_rest(h.neutral_pose); hexadyn.inverse_dynamics(h, m)._repr_html_(); "
            "print('plotly' in sys.modules, 'matplotlib' in sys.modules)")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["False", "False"]


def test_inverse_dynamics_to_xarray(results):
    res = results["inverse"]
    ds = res.to_xarray()
    assert isinstance(ds, xr.Dataset)
    assert ds.sizes["time"] == 401 and ds.sizes["leg"] == 6 and ds.sizes["axis"] == 6
    assert ds.leg_force.dims == ("time", "leg") and ds.leg_force.attrs["units"] == "N"
    assert ds.leg_length.attrs["units"] == "m" and ds.time.attrs["units"] == "s"
    assert list(ds.axis.values) == ["x", "y", "z", "roll", "pitch", "yaw"]
    assert list(ds.axis_unit.values) == ["m", "m", "m", "rad", "rad", "rad"]
    np.testing.assert_array_equal(ds.leg_force.sel(leg=2).values, res.leg_forces[:, 1])
    np.testing.assert_array_equal(ds.pose.sel(axis="x").values, res.pose[:, 0])
    np.testing.assert_array_equal(ds.leg_force_part.sum("part").values, res.leg_force_parts.sum(axis=0))
    assert ds.attrs["gravity_m_per_s2"] == [0.0, 0.0, -9.80665]


@pytest.mark.parametrize("name, n_dim", [("kinematics", "sample"), ("fk", "sample"), ("forward", "time"), ("tracking", "time")])
def test_other_results_to_xarray(results, name, n_dim):
    ds = results[name].to_xarray()
    assert n_dim in ds.dims and ds.sizes["leg"] == 6 and ds.sizes["axis"] == 6
    assert all("units" in v.attrs for v in ds.data_vars.values())
    assert ds.leg_length.dims == (n_dim, "leg")


def test_workspace_to_xarray(results):
    ds = results["workspace"].to_xarray()
    assert ds.position.dims == ("point", "xyz") and ds.position.attrs["units"] == "m"
    assert ds.attrs["volume_m3"] == results["workspace"].volume


def test_modal_result_repr_and_html():
    """ModalResult reads like the other results: one short line, and an HTML table of the modes."""
    from hexadyn import Actuator, modes, presets

    hexapod = presets.tanaka2015().with_actuator(Actuator(stiffness=2e5))
    res = modes(hexapod, hexapod.neutral_pose)
    text = repr(res)
    assert text.startswith("ModalResult(frequencies=") and "Hz" in text and "\n" not in text and len(text) < 200
    assert f"{res.frequencies[0]:.4g}" in text
    page = res._repr_html_()
    assert page.count("<tr><td>") == 6 and "frequency [Hz]" in page and res.labels[0] in page
    batch = modes(hexapod, np.stack([hexapod.neutral_pose] * 3))
    assert "N=3" in repr(batch) and "lowest frequency=" in repr(batch)
