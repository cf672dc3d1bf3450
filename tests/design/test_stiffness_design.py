"""Stiffness and lowest frequency across a motion and a workspace slice; envelope limits."""

import numpy as np
import pytest

from hexadyn import Actuator, ActuatorLimits, ModelError, Motion, RigidBody, Sinusoid, design, modes, stiffness_matrix

import sys, pathlib  # noqa: E401

sys.path.insert(0, str(pathlib.Path(__file__).parents[1] / "dynamics"))
from test_stiffness import cube_hexapod  # noqa: E402


@pytest.fixture
def stiff(tanaka):
    return tanaka.with_payload(RigidBody.point_mass(6.0, (0.02, 0, 0.08))).with_actuator(
        Actuator(stiffness=[2.0e5, 2.1e5, 1.9e5, 2.0e5, 2.2e5, 1.8e5]))


def test_scaled_eigenvalues_closed_form_on_the_cube():
    a, k, ell = 0.3, 1.5e6, 0.2
    hexapod = cube_hexapod(a, k)
    lam = design.stiffness_eigenvalues(hexapod, hexapod.neutral_pose, length_scale=ell, gravity=0.0)
    expected = np.sort([2 * k, 2 * k, 2 * k, k * a**2 / 2 / ell**2, k * a**2 / 2 / ell**2, 2 * k * a**2 / ell**2])
    np.testing.assert_allclose(lam, expected, rtol=1e-12)
    # default length scale: the mean platform joint distance from O'
    ell0 = np.linalg.norm(hexapod.platform_joints, axis=1).mean()
    np.testing.assert_allclose(design.stiffness_eigenvalues(hexapod, hexapod.neutral_pose, gravity=0.0)[0],
                               min(2 * k, k * a**2 / 2 / ell0**2), rtol=1e-12)


def test_along_a_motion_matches_per_pose_modes(stiff):
    motion = Motion.sinusoidal(stiff, {"z": Sinusoid(0.03, 0.5), "yaw": Sinusoid(0.3, 0.5)}, duration=2.0, sample_rate=50)
    trace = design.stiffness_along_motion(stiff, motion)
    assert trace.lowest_frequency.shape == (len(motion.time),)
    for i in (0, 17, 63):
        res = modes(stiff, motion.pose[i])
        assert trace.lowest_frequency[i] == pytest.approx(res.frequencies[0], rel=1e-12)
        s = np.array([1, 1, 1, 1 / trace.length_scale, 1 / trace.length_scale, 1 / trace.length_scale])
        K = stiffness_matrix(stiff, motion.pose[i]) * np.outer(s, s)
        assert trace.min_stiffness[i] == pytest.approx(np.linalg.eigvalsh(0.5 * (K + K.T))[0], rel=1e-10)
    worst = trace.minimum()
    assert worst["lowest_frequency_Hz"] == pytest.approx(trace.lowest_frequency.min())
    assert np.ptp(trace.lowest_frequency) > 0.01 * trace.lowest_frequency.min()  # it varies along the motion
    assert list(trace.to_dataframe().columns) == ["time_s", "lowest_frequency_Hz", "min_stiffness_N_per_m"]


def test_workspace_slice_map(stiff):
    ws = design.workspace_volume(stiff, ActuatorLimits(stroke=(0.16, 0.26)), samples=2**12, replicates=2)
    m = design.stiffness_map(stiff, ws, axis="z", resolution=12)
    u, v, mask = ws.slice("z", None, 12)
    assert mask.any() and (~mask).any()
    np.testing.assert_array_equal(np.isnan(m.lowest_frequency), ~mask)
    iy, ix = np.argwhere(mask)[0]
    pose = np.array([u[ix], v[iy], m.value, 0, 0, 0])
    assert m.lowest_frequency[iy, ix] == pytest.approx(modes(stiff, pose).frequencies[0], rel=1e-12)


def _fine_trace(hexapod, axis, amplitude, f):
    t = np.linspace(0, 1 / f, 4097)
    return design.stiffness_along_motion(hexapod, Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, f)}, time=t))


@pytest.mark.parametrize("which", ["frequency", "stiffness"])
def test_motion_envelope_binds_on_min_frequency_and_min_stiffness(stiff, which):
    # a bound just below the neutral value: the envelope stops where the motion first reaches it
    trace = _fine_trace(stiff, "z", 0.02, 1.0)
    if which == "frequency":
        limits = ActuatorLimits(stroke=(0.15, 0.33), min_frequency=float(np.min(trace.lowest_frequency)))
        value = "lowest_frequency"
    else:
        limits = ActuatorLimits(stroke=(0.15, 0.33), min_stiffness=float(np.min(trace.min_stiffness)))
        value = "min_stiffness"
    bound = limits.min_frequency if which == "frequency" else limits.min_stiffness
    env = design.motion_envelope(stiff, limits, frequencies=[1.0], axes=("z",), samples_per_period=32, rtol=1e-4)
    row = env.table.iloc[0]
    assert row.binding == which
    assert np.min(getattr(_fine_trace(stiff, "z", row.amplitude, 1.0), value)) >= bound * (1 - 1e-9)
    assert np.min(getattr(_fine_trace(stiff, "z", row.amplitude * 1.01, 1.0), value)) < bound
    assert row.amplitude == pytest.approx(0.02, rel=2e-3)


def test_limits_need_compliant_legs(tanaka):
    with pytest.raises(ModelError, match="legs have no stiffness"):
        design.stiffness_violation(tanaka, ActuatorLimits(min_frequency=10.0), tanaka.neutral_pose)
    with pytest.raises(ModelError, match="ActuatorLimits.min_frequency"):
        ActuatorLimits(min_frequency=-1.0)
    assert design.stiffness_violation(tanaka, ActuatorLimits(force=10.0), tanaka.neutral_pose) is None


def test_sweep_metrics_and_envelope_bind_on_min_frequency():
    from hexadyn.design import sweep as sw

    params = dict(base_radius=0.25, platform_radius=0.18, base_spacing=0.3, platform_spacing=0.35, neutral_height=0.3,
                  stroke=0.12, leg_stiffness=3e5, metrics=("envelope",), envelope_axes=("z",), frequencies=(1.0,))
    out = sw.symmetric_metrics(params)
    hexapod, _, _, _ = sw.symmetric_hexapod(params)
    assert out["lowest_frequency_Hz"] == pytest.approx(modes(hexapod, hexapod.neutral_pose).frequencies[0], rel=1e-12)
    assert out["envelope_z_1Hz_binding"] == "stroke"
    bound = dict(params, min_frequency=0.98 * out["lowest_frequency_Hz"])
    limited = sw.symmetric_metrics(bound)
    assert limited["envelope_z_1Hz_binding"] == "frequency"
    assert 0 < limited["envelope_z_1Hz_m"] < out["envelope_z_1Hz_m"]
