"""Continuous-time answers (issue 11): singular poses crossed between samples, undersampled
grids, peaks of the motion rather than of its samples."""

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hexadyn import Motion, SamplingWarning, Sinusoid, SingularPoseError, inverse_dynamics, presets
from hexadyn.kinematics.inverse import condition_number


@pytest.fixture(scope="module")
def tanaka():
    return presets.tanaka2015()


def test_yaw_through_the_singular_pose_is_refused_between_samples(tanaka):
    # the case: yaw 100 deg passes +-90 deg, where J is singular; no sample lands on it
    m = Motion.sinusoidal(tanaka, {"yaw": Sinusoid(np.deg2rad(100.0), 0.5)}, duration=2.0, sample_rate=200)
    assert condition_number(tanaka, m.pose).max() < 1e6  # the samples alone look fine
    with pytest.raises(SingularPoseError) as info:
        inverse_dynamics(tanaka, m)
    a, b = info.value.interval
    t_star = np.arcsin(0.9) / np.pi  # first time yaw = 90 deg
    assert a <= t_star + 1e-9 and t_star - 1e-9 <= b and b - a <= 0.005 + 1e-12
    assert info.value.condition[0] > 1e6
    assert "between samples" in str(info.value) and "0.355" in str(info.value)
    flagged = inverse_dynamics(tanaka, m, on_singular="nan")
    assert flagged.singular.sum() == 2 and np.isnan(flagged.leg_forces[flagged.singular]).all()


def test_a_grid_too_coarse_for_the_motion_warns(tanaka):
    coarse = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=1)
    with pytest.warns(SamplingWarning, match="2 samples per period"):
        inverse_dynamics(tanaka, coarse)
    fine = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=100)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        inverse_dynamics(tanaka, fine)
    assert issubclass(SamplingWarning, UserWarning)


def test_motion_evaluates_itself_between_samples(tanaka):
    m = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=10, fade_in=0.5)
    fine = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=1000, fade_in=0.5)
    at = m.at(fine.time)
    np.testing.assert_array_equal(at.pose, fine.pose)
    np.testing.assert_array_equal(at.pose_accel, fine.pose_accel)
    assert m.max_frequency == 1.0  # the fade-in (0.5 s) is faster than the 0.5 Hz sinusoid
    s = Motion.from_samples(fine.time[::10], fine.pose[::10])
    np.testing.assert_allclose(s.at(fine.time).pose[:, 0], fine.pose[:, 0], atol=1e-6)
    assert s.max_frequency is None and s[5:20].is_continuous
    assert not Motion.at_rest(tanaka.neutral_pose).is_continuous
