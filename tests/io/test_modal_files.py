"""Modal outputs on disk: the CSV and JSON hold exactly the result, NaN as null."""

import json

import numpy as np
import pandas as pd

from hexadyn import Actuator, Motion, Sinusoid, design, modes, presets
from hexadyn.io.modal import write_modal_outputs


def test_written_files_round_trip(tmp_path):
    hexapod = presets.tanaka2015().with_actuator(Actuator(stiffness=2e5, damping=50.0))
    res = modes(hexapod, hexapod.neutral_pose)
    trace = design.stiffness_along_motion(hexapod, Motion.sinusoidal(hexapod, {"z": Sinusoid(0.02, 1.0)}, duration=1.0,
                                                                     sample_rate=20))
    paths = write_modal_outputs(tmp_path / "out", res, trace)
    table = pd.read_csv(paths["modes_csv"])
    np.testing.assert_array_equal(table.frequency_Hz.to_numpy(), res.frequencies)
    np.testing.assert_array_equal(table[["x_m", "y_m", "z_m", "rx_rad", "ry_rad", "rz_rad"]].to_numpy().T, res.shapes)
    summary = json.loads(paths["modes_json"].read_text())
    assert [m["label"] for m in summary["modes"]] == list(res.labels)
    assert summary["modes"][0]["frequency_Hz"] == res.frequencies[0]
    np.testing.assert_array_equal(np.array(summary["stiffness_matrix_SI"]), res.stiffness_matrix)
    assert summary["along_motion"]["lowest_frequency_Hz"] == float(np.min(trace.lowest_frequency))
    low = pd.read_csv(paths["lowest_frequency_csv"])
    np.testing.assert_array_equal(low.lowest_frequency_Hz.to_numpy(), trace.lowest_frequency)


def test_unstable_modes_are_null(tmp_path):
    # soft legs under a heavy payload: the static load buckles them
    hexapod = presets.tanaka2015().with_actuator(Actuator(stiffness=10.0))
    res = modes(hexapod, hexapod.neutral_pose)
    assert np.isnan(res.frequencies[0])
    summary = json.loads(write_modal_outputs(tmp_path, res)["modes_json"].read_text())
    assert summary["modes"][0]["frequency_Hz"] is None
