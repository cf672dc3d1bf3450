"""Hexapod, RigidBody and presets: construction, validation, payload algebra."""

import dataclasses

import numpy as np
import pytest

from conftest import random_body, symmetric_hexapod
from hexadyn import Hexapod, ModelError, RigidBody, presets


def test_tanaka_preset_is_table_1_in_si(tanaka):
    assert tanaka.name == "tanaka2015"
    np.testing.assert_allclose(tanaka.platform_joints[0], [0.1198, 0.1275, -0.060])
    np.testing.assert_allclose(tanaka.base_joints[5], [0.2214, -0.040, 0.050])
    assert tanaka.platform.mass == 4.0
    np.testing.assert_allclose(np.diag(tanaka.platform.inertia), [0.0441, 0.0441, 0.0882])
    assert tanaka.neutral_height == 0.25
    # the inertia is that of a thin disc of 210 mm radius, as the paper notes say
    disc = RigidBody.disc(4.0, 0.21, com=np.zeros(3))
    np.testing.assert_allclose(disc.inertia, tanaka.platform.inertia, rtol=1e-12)


def test_preset_neutral_height_override():
    h = presets.tanaka2015(neutral_height=0.3)
    assert h.neutral_pose.tolist() == [0, 0, 0.3, 0, 0, 0]
    assert presets.get("tanaka2015") == presets.tanaka2015()
    with pytest.raises(KeyError, match="valid presets: tanaka2015"):
        presets.get("nope")
    assert "Tanaka" in presets.describe()["tanaka2015"]


def test_symmetric_constructor_reproduces_table_1_to_its_rounding(tanaka, symmetric):
    # Table 1 is rounded to 0.1 mm; the exact symmetric construction is within ~0.1 mm
    np.testing.assert_allclose(symmetric.base_joints, tanaka.base_joints, atol=1.2e-4)
    np.testing.assert_allclose(symmetric.platform_joints, tanaka.platform_joints, atol=1.2e-4)


def test_hexapod_is_immutable(tanaka):
    with pytest.raises(dataclasses.FrozenInstanceError):
        tanaka.name = "x"
    with pytest.raises(ValueError, match="read-only"):
        tanaka.base_joints[0, 0] = 1.0


def test_with_payload_uses_parallel_axis_theorem(tanaka):
    payload = RigidBody(mass=2.0, com=[0.1, 0.0, 0.05], inertia=np.diag([0.01, 0.02, 0.02]))
    h = tanaka.with_payload(payload)
    body = h.moving_body
    assert body.mass == 6.0
    np.testing.assert_allclose(body.com, [2.0 * 0.1 / 6.0, 0.0, 2.0 * 0.05 / 6.0])
    # by hand about the combined COM c: I = sum I_k + m_k (|d|^2 E - d d^T), d = c_k - c
    c = body.com
    expected = np.zeros((3, 3))
    for m, ck, Ik in ((4.0, np.zeros(3), tanaka.platform.inertia), (2.0, payload.com, payload.inertia)):
        d = ck - c
        expected += Ik + m * (d @ d * np.eye(3) - np.outer(d, d))
    np.testing.assert_allclose(body.inertia, expected, rtol=1e-14)
    assert tanaka.payloads == ()  # the original is unchanged
    assert h.payloads == (payload,)


def test_combine_is_associative_and_keeps_total_mass(rng):
    a, b, c = (random_body(rng) for _ in range(3))
    left = a.combine(b).combine(c)
    right = a.combine(b, c)
    np.testing.assert_allclose(left.inertia, right.inertia, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(left.com, right.com, rtol=1e-12)
    assert left.mass == pytest.approx(a.mass + b.mass + c.mass)


def test_inertia_about_origin_of_point_mass():
    body = RigidBody.point_mass(2.0, com=[0.0, 0.0, 0.5])
    np.testing.assert_allclose(body.inertia_about([0, 0, 0]), np.diag([0.5, 0.5, 0.0]), atol=1e-11)


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(mass=-1.0), r"mass: must be a positive finite number of kg, got -1.0"),
        (dict(mass=np.nan), r"mass: must be a positive finite number"),
        (dict(mass="heavy"), r"mass: expected a number in kg, got 'heavy'"),
        (dict(com=[0, 0]), r"com: expected shape \(3,\), got \(2,\)"),
        (dict(inertia=np.eye(2)), r"inertia: expected shape \(3, 3\)"),
        (dict(inertia=[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]), r"inertia: must be symmetric"),
        (dict(inertia=np.diag([1.0, 1.0, -1.0])), r"inertia: must be positive definite"),
        (dict(inertia=np.diag([1.0, 1.0, 3.0])), r"violate the triangle inequality"),
    ],
)
def test_rigid_body_validation(kwargs, message):
    args = dict(mass=1.0, com=[0, 0, 0], inertia=np.eye(3))
    args.update(kwargs)
    with pytest.raises(ModelError, match=message):
        RigidBody(**args)


def _args(tanaka, **kw):
    args = dict(
        base_joints=tanaka.base_joints,
        platform_joints=tanaka.platform_joints,
        platform=tanaka.platform,
        neutral_pose=tanaka.neutral_pose,
    )
    args.update(kw)
    return args


@pytest.mark.parametrize(
    "field, value, message",
    [
        ("base_joints", np.zeros((5, 3)), r"base_joints: expected shape \(6, 3\), got \(5, 3\)"),
        ("platform_joints", np.full((6, 3), np.inf), r"platform_joints: every value must be finite"),
        ("neutral_pose", [0, 0, 0.25], r"neutral_pose: expected shape \(6,\)"),
        ("platform", "disc", r"platform: expected a RigidBody, got str"),
        ("payloads", ("box",), r"payloads\[0\]: expected a RigidBody"),
        ("leg_limits", (0.3, 0.2), r"leg_limits: leg 1 needs 0 < min < max"),
        ("leg_limits", np.ones((6, 3)), r"leg_limits: expected shape \(2,\) or \(6, 2\)"),
        ("leg_limits", (0.1, 0.15), r"leg_limits: leg 1 needs 0.19\d+ m at the neutral pose, outside its limits"),
        ("neutral_pose", [0, 0, 0.11, 0, 0, 0], r"neutral_pose: the leg Jacobian is singular there"),
    ],
)
def test_hexapod_validation_names_the_field(tanaka, field, value, message):
    with pytest.raises(ModelError, match=message):
        Hexapod(**_args(tanaka, **{field: value}))


def test_coincident_joints_are_rejected(tanaka):
    b = tanaka.base_joints.copy()
    b[3] = b[1]
    with pytest.raises(ModelError, match=r"base_joints: joints of legs 2 and 4 coincide"):
        Hexapod(**_args(tanaka, base_joints=b))


def test_planar_singular_geometry_is_rejected():
    # platform in the base plane with the joints on top of each other: all legs vertical...
    # ...and a platform rotated so every leg lies in the joint plane: a classic singularity
    b = np.array([[np.cos(t), np.sin(t), 0.0] for t in np.deg2rad([0, 60, 120, 180, 240, 300])])
    with pytest.raises(ModelError, match="singular"):
        Hexapod(base_joints=b, platform_joints=b * 0.5, platform=RigidBody.disc(1.0, 0.5), neutral_pose=[0, 0, 0.5, 0, 0, 0])


def test_leg_limits_broadcast_and_equality(tanaka):
    h = tanaka.with_leg_limits((0.15, 0.25))
    assert h.leg_limits.shape == (6, 2)
    assert h == tanaka.with_leg_limits([(0.15, 0.25)] * 6)
    assert h != tanaka
    assert tanaka.with_neutral_height(0.26).neutral_height == 0.26
    assert symmetric_hexapod() == symmetric_hexapod()
