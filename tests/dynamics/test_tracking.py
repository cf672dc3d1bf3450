"""Tracking control in simulation: feed-forward helps, limits hold, disturbances are rejected."""

from __future__ import annotations

import numpy as np
import pytest

import hexadyn
from hexadyn import ExternalLoad, LegModel, Motion, Sinusoid
from hexadyn.dynamics.control import ServoActuator, PIDController, simulate_tracking, tracking_study
from hexadyn.errors import ModelError
from hexadyn.dynamics.forward import TimedLoad


@pytest.fixture(scope="module")
def surge():
    hexapod = hexadyn.presets.tanaka2015()
    return hexapod, Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 1.0)}, duration=2.0, sample_rate=1000)


def test_feedforward_reduces_tracking_error(surge):
    hexapod, motion = surge
    err = {}
    for ff in ("none", "gravity", "full"):
        res = simulate_tracking(hexapod, motion, controller=PIDController(feedforward=ff))
        err[ff] = res.summary()["rms_length_error_m"]
    assert err["full"] < 0.05 * err["none"]
    assert err["full"] < err["gravity"] < err["none"]


def test_a_diverging_loop_stops_and_says_when(surge):
    """Gains far too high for one RK4 step per period: the loop blows up within milliseconds.
    The result stops at the last sane instant (no NaN, no overflow) and says so; a stable run
    says it completed."""
    hexapod, motion = surge
    wild = PIDController(kp=1e9, kd=300.0)
    res = simulate_tracking(hexapod, motion, controller=wild, substeps=1,
                            actuator=ServoActuator(force_limit=1e12, bandwidth=5000.0))
    assert res.status == "diverged"
    n = res.time.size
    assert 1 < n < 100 and res.pose.shape == (n, 6) and res.leg_forces.shape == (n, 6)
    assert np.isfinite(res.pose).all() and np.isfinite(res.length_error).all()
    assert f"the result stops at sample {n - 1} of {motion.n_samples}" in res.message
    assert f"t = {res.time[-1]:.6g} s and {motion.time[n]:.6g} s" in res.message
    assert all(np.isfinite(leg["rms_length_error_m"]) for leg in res.summary()["legs"])
    calm = simulate_tracking(hexapod, motion)
    assert (calm.status, calm.time.size) == ("completed", motion.n_samples)


def test_saturation_is_respected(surge):
    hexapod, motion = surge
    act = ServoActuator(force_limit=12.0, speed_limit=0.25, bandwidth=40.0)
    res = simulate_tracking(hexapod, motion, actuator=act)
    assert np.all(np.abs(res.command) <= 12.0 + 1e-12)
    assert np.all(np.abs(res.leg_forces) <= 12.0 + 1e-9)  # a first-order lag cannot overshoot
    v = res.simulation.leg_velocities
    hi = 12.0 * np.clip(1 - v / 0.25, 0, 1)
    lo = -12.0 * np.clip(1 + v / 0.25, 0, 1)
    assert np.all(res.command <= hi + 1e-9) and np.all(res.command >= lo - 1e-9)
    s = res.summary()
    assert res.saturated.any() and 0 < s["saturation_fraction"] <= 1
    assert max(leg["saturation_time_s"] for leg in s["legs"]) > 0


def test_disturbance_rejected_and_integral_action(surge):
    hexapod, _ = surge
    hold = Motion.at_rest(np.tile(hexapod.neutral_pose, (1501, 1)), time=np.arange(1501) / 1000)
    tool = TimedLoad(ExternalLoad(force=[0, 0, -20.0], frame="platform"), start=0.5)
    pd_ = simulate_tracking(hexapod, hold, disturbances=[tool])
    pid = simulate_tracking(hexapod, hold, disturbances=[tool], controller=PIDController(ki=4e5))
    assert np.abs(pd_.pose_error[:490]).max() < 1e-9
    assert abs(pd_.pose_error[-1, 2]) > 1e-4  # PD: steady sag under the tool force
    assert abs(pid.pose_error[-1, 2]) < 0.1 * abs(pd_.pose_error[-1, 2])


def test_noise_and_legs(surge):
    hexapod, motion = surge
    m = motion[:300]
    legs = LegModel(cylinder_mass=0.5, cylinder_com=0.05, piston_mass=0.2, piston_com=0.05)
    res = simulate_tracking(hexapod.with_legs(legs), m, length_noise=1e-5, velocity_noise=1e-3, substeps=1)
    assert res.summary()["rms_length_error_m"] < 1e-4
    df = res.to_dataframe()
    assert {"time_s", "error_x_m", "force_1_N", "saturated_6", "feedforward_3_N"} <= set(df.columns)


def test_study_ratios():
    df = tracking_study(cases=(("surge", 0.09, 1.0), ("yaw", np.deg2rad(30), 1.0)), periods=1.0)
    full = df[df.feedforward == "full"]
    assert np.all(full.error_ratio < 0.1)
    assert np.all(df[df.feedforward == "none"].error_ratio == 1.0)


def test_bad_settings():
    with pytest.raises(ModelError, match="speed_limit: needs force_limit"):
        ServoActuator(speed_limit=1.0)
    with pytest.raises(ModelError, match="kp"):
        PIDController(kp=-1)
    with pytest.raises(ModelError, match="feedforward"):
        PIDController(feedforward="some")
