"""Issue 11, part 4: the forward dynamics' initial state and the tracking controller's gains and
limits take pint Quantities like the rest of the API; a wrong dimension names the argument."""

from __future__ import annotations

import warnings

import numpy as np
import pint
import pytest

from hexadyn import Motion, PIDController, Sinusoid, forward_dynamics, presets, simulate_tracking
from hexadyn.dynamics.control import ServoActuator
from hexadyn.errors import ArgumentError, ModelError

U = pint.UnitRegistry()
Q = U.Quantity


@pytest.fixture(autouse=True)
def _no_stripped_units():
    with warnings.catch_warnings():
        warnings.simplefilter("error", pint.UnitStrippedWarning)
        yield


@pytest.fixture(scope="module")
def hexapod():
    return presets.tanaka2015()


def _pose_q(pose):
    """A pose [m, rad] (6,) as six Quantities in mm and deg."""
    return [Q(v * 1e3, "mm") for v in pose[:3]] + [Q(np.rad2deg(v), "deg") for v in pose[3:]]


def _run(hexapod, **kw):
    return forward_dynamics(hexapod, np.zeros(6), t_span=(0.0, 0.02), gravity=0.0, sample_rate=100, **kw)


def test_initial_state_in_mm_and_deg_is_the_same_run_as_in_si(hexapod):
    pose = hexapod.neutral_pose + np.array([0.004, -0.002, 0.003, 0.01, -0.02, 0.05])
    twist = np.array([0.01, 0.0, -0.02, 0.0, 0.1, 0.2])
    rate = np.array([0.02, -0.01, 0.0, 0.05, 0.0, -0.1])
    ref = _run(hexapod, initial_pose=pose, initial_twist=twist)
    got = _run(hexapod, initial_pose=_pose_q(pose),
               initial_twist=[Q(v * 1e3, "mm/s") for v in twist[:3]] + [Q(np.rad2deg(v), "deg/s") for v in twist[3:]])
    np.testing.assert_allclose(got.pose, ref.pose, rtol=0, atol=1e-13)
    ref = _run(hexapod, initial_pose=pose, initial_velocity=rate)
    got = _run(hexapod, initial_pose=pose, initial_velocity=[Q(v * 1e3, "mm/s") for v in rate[:3]]
               + [Q(np.rad2deg(v), "deg/s") for v in rate[3:]])
    np.testing.assert_allclose(got.pose, ref.pose, rtol=0, atol=1e-13)


def test_initial_state_of_the_wrong_dimension_names_the_argument(hexapod):
    pose = _pose_q(hexapod.neutral_pose)
    with pytest.raises(ArgumentError, match=r"initial_pose\[2\]: unit s .* is not a length"):
        _run(hexapod, initial_pose=pose[:2] + [Q(0.25, "s")] + pose[3:])
    with pytest.raises(ArgumentError, match=r"initial_twist\[5\]: unit deg .* is not an angular_speed"):
        _run(hexapod, initial_pose=pose, initial_twist=[Q(0, "mm/s")] * 3 + [Q(0, "deg/s")] * 2 + [Q(1, "deg")])
    with pytest.raises(ArgumentError, match=r"initial_velocity\[0\]: unit mm .* is not a speed"):
        _run(hexapod, initial_pose=pose, initial_velocity=[Q(1, "mm")] * 6)
    with pytest.raises(ArgumentError, match="initial_pose: a pose mixes lengths and angles"):
        _run(hexapod, initial_pose=Q(hexapod.neutral_pose, "m"))


def test_controller_gains_and_servo_limits_take_quantities():
    c = PIDController(kp=Q(20, "N/mm"), kd=Q(0.3, "N*s/mm"), ki=Q(np.arange(1, 7), "N/(mm*s)"))
    np.testing.assert_array_equal(c.kp, np.full(6, 2.0e4))
    np.testing.assert_allclose(c.kd, np.full(6, 300.0))
    np.testing.assert_allclose(c.ki, np.arange(1, 7) * 1e3)
    s = ServoActuator(force_limit=Q(0.5, "kN"), speed_limit=Q(300, "mm/s"), bandwidth=Q(2, "kHz"))
    np.testing.assert_allclose(s.force_limit, 500.0)
    np.testing.assert_allclose(s.speed_limit, 0.3)
    for kw, match in ((dict(kp=Q(20, "N")), r"PIDController.kp: unit N .* is not a stiffness"),
                      (dict(kd=Q(20, "N/m")), r"PIDController.kd: unit N / m .* is not a damping"),
                      (dict(ki=Q(1, "N*s/m")), r"PIDController.ki: unit N \* s / m .* is not an integral_gain")):
        with pytest.raises(ModelError, match=match):
            PIDController(**kw)
    with pytest.raises(ModelError, match=r"ServoActuator.force_limit: unit m .* is not a force"):
        ServoActuator(force_limit=Q(1, "m"))


def test_tracking_from_an_initial_pose_in_mm_and_deg(hexapod):
    motion = Motion.sinusoidal(hexapod, {"heave": Sinusoid(0.005, 1.0)}, duration=0.05, sample_rate=200)
    start = hexapod.neutral_pose + np.array([0.0, 0.0, 0.002, 0.0, 0.0, 0.01])
    ref = simulate_tracking(hexapod, motion, initial_pose=start, controller=PIDController(kp=2e4, kd=300.0))
    got = simulate_tracking(hexapod, motion, initial_pose=_pose_q(start),
                            controller=PIDController(kp=Q(20, "N/mm"), kd=Q(300, "N*s/m")))
    np.testing.assert_allclose(got.pose, ref.pose, rtol=0, atol=1e-12)
    with pytest.raises(ArgumentError, match=r"initial_pose\[3\]: unit mm .* is not an angle"):
        simulate_tracking(hexapod, motion, initial_pose=_pose_q(start)[:3] + [Q(1, "mm")] * 3)
