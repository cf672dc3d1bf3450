"""Mode-shape and lowest-frequency figures draw what they are given."""

import numpy as np
import pytest

from hexadyn import Actuator, Motion, Sinusoid, design, modes, presets
from hexadyn.viz.modes import mode_joint_displacements, mode_shape_animation, plot_lowest_frequency, plot_mode_shapes


@pytest.fixture
def hexapod():
    return presets.tanaka2015().with_actuator(Actuator(stiffness=2e5))


def test_mode_shapes_figure(hexapod):
    res = modes(hexapod, hexapod.neutral_pose)
    h = plot_mode_shapes(hexapod, res, amplitude=0.02)
    assert len(h.axes) == 6
    assert h.axes[0].get_title().startswith(f"Mode 1: {res.frequencies[0]:.4g} Hz")
    # the drawn displaced platform ring is the rest ring plus the scaled joint displacements
    d = mode_joint_displacements(hexapod, res.pose, res.shapes[:, 2])
    scale = 0.02 / np.max(np.linalg.norm(d, axis=1))
    rest, moved = h.axes[2].lines[1], h.axes[2].lines[8]
    x0, y0, z0 = rest.get_data_3d()
    x1, y1, z1 = moved.get_data_3d()
    np.testing.assert_allclose(np.column_stack([x1, y1, z1])[:6] - np.column_stack([x0, y0, z0])[:6], scale * d, atol=1e-12)
    with pytest.raises(ValueError, match="one pose"):
        plot_mode_shapes(hexapod, modes(hexapod, [hexapod.neutral_pose] * 2))


def test_lowest_frequency_figure(hexapod):
    motion = Motion.sinusoidal(hexapod, {"z": Sinusoid(0.02, 1.0)}, duration=1.0, sample_rate=20)
    trace = design.stiffness_along_motion(hexapod, motion)
    h = plot_lowest_frequency(trace, limit=10.0)
    np.testing.assert_array_equal(h.lines[0].get_ydata(), trace.lowest_frequency)
    assert h.axes.get_ylabel() == "Frequency [Hz]"


def test_mode_shape_animation(hexapod):
    res = modes(hexapod, hexapod.neutral_pose)
    fig = mode_shape_animation(hexapod, res, amplitude=0.01, phases=8)
    assert len(fig.frames) == 6 * 9
    buttons = fig.layout.updatemenus[0].buttons
    assert [b.label for b in buttons] == [f"Mode {j + 1}: {f:.4g} Hz" for j, f in enumerate(res.frequencies)]
    # a quarter period into mode 3 the platform joints sit at rest + the scaled shape (mm)
    d = mode_joint_displacements(hexapod, res.pose, res.shapes[:, 2])
    scale = 0.01 / np.max(np.linalg.norm(d, axis=1))
    quarter = fig.frames[2 * 9 + 2].data[0]
    rest = fig.data[1]
    moved = np.column_stack([quarter.x[:6], quarter.y[:6], quarter.z[:6]]).astype(float)
    at_rest = np.column_stack([rest.x[:6], rest.y[:6], rest.z[:6]]).astype(float)
    np.testing.assert_allclose(moved - at_rest, scale * d * 1e3, atol=2e-3)
