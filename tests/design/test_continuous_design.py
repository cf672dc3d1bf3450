"""The design analyses check the ratings on the motion's continuous-time peaks (issue 11), not
on its samples: each test compares with a grid 64 times finer."""

import warnings

import numpy as np
import pytest

from hexadyn import ActuatorLimits, Motion, RigidBody, SamplingWarning, Sinusoid, design, inverse_dynamics, presets

SURGE = {"surge": Sinusoid(0.09, 0.55, 0.3)}  # no sample lands on a peak at 1 or 20 Hz


def _fine_motion(hexapod, motion, components):
    """The same motion on a grid 64 times finer than the finer of its own and a resolving one."""
    dt = min(float(np.diff(motion.time).max()), 1.0 / (20.0 * motion.max_frequency)) / 64.0
    t0, t1 = motion.span
    return Motion.sinusoidal(hexapod, components, time=np.linspace(t0, t1, int(np.ceil((t1 - t0) / dt)) + 1))


@pytest.mark.parametrize("rate", [1.0, 20.0])
def test_payload_capacity_is_that_of_the_motion_between_samples(tanaka, rate):
    # at 1 Hz the three samples see the static load only; at 20 Hz the peaks fall between them
    limits = ActuatorLimits(force=30.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        m = Motion.sinusoidal(tanaka, SURGE, duration=2.0, sample_rate=rate)
        cap = design.payload_capacity(tanaka, limits, m)
    fine = design.payload_capacity(tanaka, limits, _fine_motion(tanaka, m, SURGE))
    reference = float(fine.mass.min())  # the 64-times-finer grid's samples
    assert cap.capacity == pytest.approx(reference, rel=1e-4)
    assert cap.mass.min() > reference * 1.003  # the samples alone overstate it
    assert cap.time == pytest.approx(fine.time, abs=1e-3)
    # mounted, that payload keeps every leg within the rating on the fine grid, and reaches it
    F = inverse_dynamics(tanaka.with_payload(RigidBody.point_mass(cap.capacity)), fine_motion := _fine_motion(tanaka, m, SURGE)).leg_forces
    assert np.abs(F).max() == pytest.approx(30.0, rel=1e-4) and np.abs(F).max() <= 30.0 * (1 + 1e-6)
    assert len(fine_motion) - 1 >= 64 * (len(m) - 1)


def test_payload_capacity_at_rest_is_unchanged(tanaka):
    cap = design.payload_capacity(tanaka, ActuatorLimits(force=30.0))
    assert cap.sample == 0 and cap.time == 0.0 and cap.capacity == cap.mass[0]


def test_envelope_checks_the_ratings_between_samples(tanaka):
    from hexadyn.design.envelope import _envelope_violation

    # five samples of one period: the samples' peaks fall short of the motion's
    m = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.05, 1.0)}, time=np.arange(5) / 5.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        coarse = inverse_dynamics(tanaka, m)
    fine = inverse_dynamics(tanaka, Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.05, 1.0)}, time=np.linspace(0, 0.8, 257)))
    for limit, sampled, true in (("speed", coarse.leg_velocities, fine.leg_velocities),
                                 ("force", coarse.leg_forces, fine.leg_forces)):
        lo, hi = np.abs(sampled).max(), np.abs(true).max()
        assert hi > lo * 1.01
        rating = ActuatorLimits(**{limit: 0.5 * (lo + hi)})  # the samples pass, the motion does not
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", SamplingWarning)
            assert _envelope_violation(tanaka, rating, m, {}, (), 9.80665) == limit


@pytest.mark.parametrize("limits", [ActuatorLimits(force=60.0), ActuatorLimits(speed=0.25)], ids=["force", "speed"])
def test_envelope_amplitude_is_tight_on_its_rating_whatever_the_grid(limits):
    # a coarse grid (4 samples per period) used to leave up to 0.5 % of the amplitude unused
    h = presets.tanaka2015().with_payload(RigidBody.point_mass(8.0, (0.04, 0, 0.05)))
    env = design.motion_envelope(h, limits, frequencies=[1.0], axes=("x", "roll"), samples_per_period=4, rtol=1e-5)
    for row in env.table.itertuples():
        assert row.binding == ("force" if limits.force else "speed")
        t = np.linspace(0, 1 / row.frequency_Hz, 64 * 16 * 4 + 1)  # 64 times the envelope's fine grid
        r = inverse_dynamics(h, Motion.sinusoidal(h, {row.axis: Sinusoid(row.amplitude, row.frequency_Hz)}, time=t))
        peak = np.abs(r.leg_forces if limits.force else r.leg_velocities).max()
        rating = limits.force or limits.speed
        assert rating * (1 - 1e-3) <= peak <= rating * (1 + 1e-6), (row.axis, peak / rating)


def test_a_singular_pose_between_samples_stops_capacity_and_binds_the_envelope(tanaka):
    from hexadyn import SingularPoseError
    from hexadyn.design.envelope import _envelope_violation

    # issue 11, case 2: yaw 100 deg passes +-90 deg (J singular) with no sample on it
    yaw = Motion.sinusoidal(tanaka, {"yaw": Sinusoid(np.deg2rad(100.0), 0.5)}, duration=2.0, sample_rate=200)
    with pytest.raises(SingularPoseError, match="between samples"):
        design.payload_capacity(tanaka, ActuatorLimits(force=30.0), yaw)
    wide = tanaka.with_leg_limits((0.01, 1.0))  # so that the legs crossing is not refused first
    assert _envelope_violation(wide, ActuatorLimits(force=1e6), yaw, {}, (), 9.80665) == "singular"
