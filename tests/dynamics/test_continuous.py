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
    # the issue's case: yaw 100 deg passes +-90 deg, where J is singular; no sample lands on it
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


def _reference_peaks(hexapod, components, duration, fade_in, dt):
    """Peak |F| per leg on a grid of step dt (the 64-times-finer reference)."""
    n = int(np.ceil(duration / dt)) + 1
    fine = Motion.sinusoidal(hexapod, components, time=np.linspace(0.0, duration, n), fade_in=fade_in)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        return np.abs(inverse_dynamics(hexapod, fine, gravity=0.0).leg_forces).max(axis=0)


_term = st.tuples(st.floats(0.2, 1.0), st.floats(0.2, 3.0), st.floats(0.0, 2 * np.pi))


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(terms=st.lists(st.tuples(st.sampled_from(["x", "y", "z", "roll", "pitch", "yaw"]), _term), min_size=1, max_size=4),
       rate=st.floats(0.3, 300.0), duration=st.floats(0.5, 3.0), fade=st.sampled_from([0.0, 0.3, 1.0]))
def test_reported_peaks_are_those_of_the_motion_whatever_the_sample_rate(tanaka, terms, rate, duration, fade):
    from hexadyn.dynamics.summary import LegSummary

    scale = {"x": 0.03, "y": 0.03, "z": 0.02, "roll": 0.12, "pitch": 0.12, "yaw": 0.3}
    comps: dict = {}
    for axis, (amp, f, phase) in terms:
        comps.setdefault(axis, []).append(Sinusoid(amp * scale[axis] / 2, f, phase))
    m = Motion.sinusoidal(tanaka, comps, duration=duration, sample_rate=rate, fade_in=fade)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        res = inverse_dynamics(tanaka, m, gravity=0.0)  # no static load: the peaks are all dynamics
    s = LegSummary()
    s.add(res)
    peaks = np.array([leg["peak_force_N"] for leg in s.as_dict()["legs"]])
    f_max = m.max_frequency
    dt = min(np.diff(m.time).max() if len(m) > 1 else duration, 1.0 / (20.0 * f_max)) / 64.0
    ref = _reference_peaks(tanaka, comps, float(m.time[-1]), fade, dt)
    np.testing.assert_allclose(peaks, ref, rtol=1e-3)
    assert np.all(peaks >= np.abs(res.leg_forces).max(axis=0) * (1 - 1e-12))  # never below the samples


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(amp=st.floats(95.0, 150.0), f=st.floats(0.2, 1.5), phase=st.floats(0.0, 2 * np.pi), per_period=st.floats(3.0, 300.0))
def test_crossings_between_samples_are_reported_with_an_interval_that_contains_them(tanaka, amp, f, phase, per_period):
    from scipy.optimize import brentq

    A = np.deg2rad(amp)
    # yaw past about 80 deg also makes legs cross, an implausible pose refused first on a
    # hexapod without leg limits: wide limits leave the singular crossing as the only fault
    tanaka = tanaka.with_leg_limits((0.01, 1.0))
    yaw = lambda t: A * np.sin(2 * np.pi * f * t + phase)  # noqa: E731
    duration = 2.0 / f
    m = Motion.sinusoidal(tanaka, {"yaw": Sinusoid(A, f, phase)}, duration=duration, sample_rate=per_period * f)
    # where |yaw| = 90 deg (J singular on this platform), from a fine grid and brentq
    tt = np.linspace(0.0, float(m.time[-1]), 200_001)
    g = np.abs(yaw(tt)) - np.pi / 2
    k = np.flatnonzero(np.sign(g[:-1]) != np.sign(g[1:]))
    crossings = [brentq(lambda t: abs(yaw(t)) - np.pi / 2, tt[i], tt[i + 1], xtol=1e-14) for i in k]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        if not crossings:
            return
        with pytest.raises(SingularPoseError) as info:
            inverse_dynamics(tanaka, m)
    a, b = info.value.interval
    assert any(a - 1e-9 <= c <= b + 1e-9 for c in crossings), (a, b, crossings)
    assert info.value.condition[0] > 1e6


def test_check_motion_sees_the_motion_between_samples(tanaka):
    from hexadyn import ActuatorLimits, design

    yaw = Motion.sinusoidal(tanaka, {"yaw": Sinusoid(np.deg2rad(100.0), 0.5)}, duration=2.0, sample_rate=200)
    res = design.check_motion(tanaka, yaw)
    assert not res.feasible and res.limit == "singular" and res.sample == 71
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        coarse = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=1)
        res = design.check_motion(tanaka, coarse, ActuatorLimits(speed=0.19, force=20.0))
    # the samples' speeds peak at 0.185 m/s; the motion's at 0.195 m/s (leg 2), between samples
    assert not res.feasible and res.limit == "speed" and res.leg == 2 and res.value == pytest.approx(0.19507, rel=1e-4)


def test_forward_dynamics_stops_at_a_singularity_between_output_samples(tanaka):
    from hexadyn import SimulationStatus, forward_dynamics

    r = forward_dynamics(tanaka, np.zeros(6), initial_pose=tanaka.neutral_pose, initial_twist=[0, 0, 0, 0, 0, 2.0],
                         t_span=(0, 2), gravity=0.0, max_condition=1e6, sample_rate=1.0)
    assert r.status is SimulationStatus.SINGULAR  # no output sample near t = pi / 4
    assert r.event_time == pytest.approx(np.pi / 4, abs=1e-3)


def test_the_issues_undersampled_surge_reports_the_motions_peak_through_the_api(tanaka):
    # issue 11, case 1: 0.5 Hz surge of 90 mm at 1 Hz: the three samples see the static 9.05 N only
    from hexadyn import design
    from hexadyn.dynamics.summary import LegSummary

    m = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=1)
    with pytest.warns(SamplingWarning, match="2 samples per period"):
        res = inverse_dynamics(tanaka, m)
    assert np.abs(res.leg_forces).max() == pytest.approx(9.05, abs=0.01)  # the samples, as asked for
    s = LegSummary()
    s.add(res)
    d = s.as_dict()
    assert max(leg["peak_force_N"] for leg in d["legs"]) == pytest.approx(17.2956, abs=1e-3)
    assert d["continuous_time"] and d["sampling"]["resolves_motion"] is False
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        sizing = design.size_actuators(tanaka, [m])
    assert max(leg["peak_force_N"] for leg in sizing.legs) == pytest.approx(17.2956, abs=1e-3)
