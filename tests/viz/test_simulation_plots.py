"""Figures of simulations (hexadyn.viz.simulation): a tracking run, a forward-dynamics run."""

from __future__ import annotations

import numpy as np
import pytest

import hexadyn
from hexadyn import LegModel, Motion, ServoActuator, Sinusoid, forward_dynamics, simulate_tracking
from hexadyn.viz.simulation import plot_forward_dynamics, plot_tracking


def _close(handle):
    import matplotlib.pyplot as plt  # after hexadyn.viz.legs has picked the backend

    plt.close(handle.figure)


@pytest.fixture(scope="module")
def surge():
    hexapod = hexadyn.presets.tanaka2015()
    return hexapod, Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 1.0)}, duration=0.3, sample_rate=1000)


def test_plot_tracking_with_leg_inertia(surge):
    hexapod, motion = surge
    legs = LegModel(cylinder_mass=0.5, cylinder_com=0.05, piston_mass=0.2, piston_com=0.05)
    res = simulate_tracking(hexapod.with_legs(legs), motion, length_noise=1e-5, velocity_noise=1e-3, substeps=1)
    handle = plot_tracking(res, title="legs")
    assert len(handle.lines) == 18  # 6 pose errors, 6 length errors, 6 forces
    assert handle.axes[0].get_title() == "legs"
    assert [t.get_text() for t in handle.legend.get_texts()] == [f"Cylinder {i}" for i in range(1, 7)]
    _close(handle)


def test_plot_tracking_marks_the_force_limit(surge):
    hexapod, motion = surge
    res = simulate_tracking(hexapod, motion, actuator=ServoActuator(force_limit=150.0))
    handle = plot_tracking(res)
    limits = sorted(line.get_ydata()[0] for line in handle.axes[2].get_lines() if line not in handle.lines)
    assert limits == [-150.0, 150.0]
    _close(handle)


def test_plot_forward_dynamics(surge):
    hexapod, motion = surge
    F = hexadyn.inverse_dynamics(hexapod, motion).leg_forces
    r = forward_dynamics(hexapod, F, force_times=motion.time, initial_pose=motion.pose[0],
                         initial_velocity=motion.pose_rate[0], t_span=(0, 0.3), sample_rate=100)
    handle = plot_forward_dynamics(r, title="surge")
    assert len(handle.lines) == 12  # 6 pose changes, 6 leg forces
    x = handle.lines[0]
    np.testing.assert_allclose(x.get_ydata(), (r.pose[:, 0] - r.pose[0, 0]) * 1e3)  # mm from the start
    np.testing.assert_allclose(handle.lines[6].get_ydata(), r.leg_forces[:, 0])
    assert handle.axes[0].get_title() == "surge"
    _close(handle)
