"""Inverse dynamics: agreement with the plain reference, batching, results, errors."""

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import reference
from conftest import random_body, random_hexapod, random_poses, symmetric_hexapod
from hexadyn import (
    ExternalLoad,
    Hexapod,
    ModelError,
    Motion,
    Sinusoid,
    SingularPoseError,
    UnreachablePoseError,
    inverse_dynamics,
    leg_forces,
)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1))
def test_agrees_with_plain_reference_on_random_geometries(seed):
    rng = np.random.default_rng(seed)
    hexapod = random_hexapod(rng)
    n = 8
    q = random_poses(rng, hexapod, n, trans=0.03, rot=0.15)
    qd = rng.normal(0, 1, (n, 6))
    qdd = rng.normal(0, 10, (n, 6))
    g = rng.normal(0, 5, 3)
    loads = (
        ExternalLoad(force=rng.normal(0, 20, 3), moment=rng.normal(0, 2, 3), point=rng.uniform(-0.2, 0.2, 3)),
        ExternalLoad(force=rng.normal(0, 20, 3), moment=rng.normal(0, 2, 3), point=rng.uniform(-0.2, 0.2, 3), frame="platform"),
    )
    result = inverse_dynamics(hexapod, Motion(np.arange(n) * 0.01, q, qd, qdd), loads=loads, gravity=g, on_singular="nan")
    for i in np.flatnonzero(~result.singular):
        F, wrench = reference.leg_forces(hexapod, q[i], qd[i], qdd[i], gravity=g, loads=loads)
        scale = np.abs(F).max() + 1.0
        np.testing.assert_allclose(result.leg_forces[i], F, rtol=1e-9, atol=1e-9 * scale)
        np.testing.assert_allclose(result.platform_wrench[i], wrench, rtol=1e-10, atol=1e-10 * (np.abs(wrench).max() + 1))


@settings(max_examples=20, deadline=None)
@given(st.integers(1, 30), st.integers(0, 2**32 - 1))
def test_batch_equals_per_sample_loop(n, seed):
    rng = np.random.default_rng(seed)
    hexapod = random_hexapod(rng)
    q = random_poses(rng, hexapod, n, trans=0.03, rot=0.15)
    qd, qdd = rng.normal(size=(n, 6)), rng.normal(size=(n, 6))
    load_rows = rng.normal(size=(n, 3))
    motion = Motion(np.arange(n, dtype=float), q, qd, qdd)
    batch = inverse_dynamics(hexapod, motion, loads=[ExternalLoad(force=load_rows, point=[0.1, 0, 0])], on_singular="nan")
    for i in range(n):
        one = inverse_dynamics(hexapod, motion[i], loads=[ExternalLoad(force=load_rows[i], point=[0.1, 0, 0])], on_singular="nan")
        np.testing.assert_array_equal(one.leg_forces[0], batch.leg_forces[i])
        np.testing.assert_array_equal(one.wrench_parts[:, 0], batch.wrench_parts[:, i])


def test_parts_add_up_and_isolate_their_causes(tanaka, rng):
    q = random_poses(rng, tanaka, 10)
    motion = Motion(np.arange(10.0), q, rng.normal(size=(10, 6)), rng.normal(size=(10, 6)))
    loads = [ExternalLoad(force=[1, 2, 3], point=[0.1, 0.1, 0])]
    r = inverse_dynamics(tanaka, motion, loads=loads)
    np.testing.assert_allclose(r.leg_force_parts.sum(axis=0), r.leg_forces, rtol=1e-14, atol=1e-13)
    only_gravity = inverse_dynamics(tanaka, Motion.at_rest(q))
    np.testing.assert_allclose(r.leg_force_parts[1], only_gravity.leg_forces, rtol=1e-13)
    only_load = inverse_dynamics(tanaka, Motion.at_rest(q), loads=loads, gravity=0)
    np.testing.assert_allclose(r.leg_force_parts[2], only_load.leg_forces, rtol=1e-13)
    np.testing.assert_allclose(r.leg_force_parts[0], (r.leg_forces - only_gravity.leg_forces - only_load.leg_forces), atol=1e-12)
    # J^T F reproduces the wrench
    np.testing.assert_allclose(np.einsum("nji,nj->ni", r.jacobian, r.leg_forces), r.platform_wrench, atol=1e-12)


def test_singular_pose_is_reported_with_sample_and_condition(tanaka):
    q = np.tile(tanaka.neutral_pose, (5, 1))
    q[3, 5] = np.pi / 2  # the paper's platform is singular at yaw = 90 deg
    motion = Motion.at_rest(q, time=np.arange(5) * 0.1)
    with pytest.raises(SingularPoseError, match=r"sample 3 \(t = 0.3 s\): the leg Jacobian is singular or nearly so \(condition number .* > 1e\+06\); 1 of 5 samples") as info:
        inverse_dynamics(tanaka, motion)
    assert info.value.samples == (3,)
    assert info.value.condition[0] > 1e6
    flagged = inverse_dynamics(tanaka, motion, on_singular="nan")
    assert flagged.singular.tolist() == [False, False, False, True, False]
    assert np.isnan(flagged.leg_forces[3]).all() and np.isfinite(flagged.leg_forces[[0, 1, 2, 4]]).all()
    # a lower threshold turns a merely ill-conditioned pose into an error too
    with pytest.raises(SingularPoseError, match="> 5"):
        inverse_dynamics(tanaka, Motion.at_rest(tanaka.neutral_pose), max_condition=5.0)


def test_unreachable_pose_names_sample_and_leg(tanaka):
    hexapod = tanaka.with_leg_limits((0.18, 0.21))
    motion = Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=100)
    with pytest.raises(UnreachablePoseError, match=r"sample \d+ \(t = [\d.]+ s\): leg \d needs length [\d.]+ m, outside its limits \[0.18, 0.21\] m") as info:
        inverse_dynamics(hexapod, motion)
    err = info.value
    assert 1 <= err.leg <= 6 and err.limits == (0.18, 0.21)
    assert not (0.18 <= err.length <= 0.21)
    # it is the first such sample: every earlier one is within the limits
    earlier = inverse_dynamics(tanaka, motion[: err.sample]).leg_lengths
    assert ((earlier >= 0.18) & (earlier <= 0.21)).all()


def test_bad_arguments(tanaka):
    motion = Motion.at_rest(tanaka.neutral_pose)
    with pytest.raises(TypeError, match="motion: expected a hexadyn.Motion"):
        inverse_dynamics(tanaka, tanaka.neutral_pose)
    with pytest.raises(ModelError, match=r"gravity: expected shape \(3,\)"):
        inverse_dynamics(tanaka, motion, gravity=[0, -9.8])
    with pytest.raises(ModelError, match=r"loads\[0\]: has 3 rows, but the motion has 1 time samples"):
        inverse_dynamics(tanaka, motion, loads=[ExternalLoad(force=np.zeros((3, 3)))])
    with pytest.raises(ModelError, match=r"loads\[0\]: expected an ExternalLoad, got tuple"):
        inverse_dynamics(tanaka, motion, loads=[(0, 0, 1)])
    with pytest.raises(ModelError, match="frame must be 'base' or 'platform'"):
        ExternalLoad(force=[0, 0, 1], frame="world")
    with pytest.raises(ValueError, match="on_singular: expected 'raise' or 'nan'"):
        inverse_dynamics(tanaka, motion, on_singular="ignore")


def test_result_table_has_units_in_column_names(tanaka, tmp_path):
    motion = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=20)
    r = inverse_dynamics(tanaka, motion)
    df = r.to_dataframe()
    for name in ("time_s", "x_m", "yaw_rad", "length_1_m", "stretch_6_m", "speed_3_m_per_s", "accel_2_m_per_s2", "force_1_N", "force_gravity_4_N", "wrench_mz_N_m", "condition_number"):
        assert name in df.columns
    assert len(df) == 41
    np.testing.assert_array_equal(df["force_5_N"].to_numpy(), r.leg_forces[:, 4])
    path = tmp_path / "legs.csv"
    r.to_csv(path)
    back = pd.read_csv(path)
    np.testing.assert_array_equal(back["force_2_N"].to_numpy(), r.leg_forces[:, 1])  # full precision
    assert sorted(p.name for p in tmp_path.iterdir()) == ["legs.csv"]  # no temporary left


def test_leg_forces_fast_path(tanaka, rng):
    q = random_poses(rng, tanaka, 4)
    qd, qdd = rng.normal(size=(4, 6)), rng.normal(size=(4, 6))
    full = inverse_dynamics(tanaka, Motion(np.arange(4.0), q, qd, qdd)).leg_forces
    np.testing.assert_array_equal(leg_forces(tanaka, q, qd, qdd), full)
    single = leg_forces(tanaka, q[1], qd[1], qdd[1])
    assert single.shape == (6,)
    np.testing.assert_array_equal(single, full[1])
