"""Issue 11, parts 4 and 6: pint Quantities in the Python API; max_condition > 1."""

from __future__ import annotations

import sys
import warnings

import numpy as np
import pint
import pytest

import hexadyn as hd
from hexadyn import (
    Actuator, ActuatorLimits, ExternalLoad, Friction, HydraulicCylinder, LegModel, Motion, RigidBody, Sinusoid,
    inverse_dynamics, presets,
)
from hexadyn.design import JointLimits, feasible
from hexadyn.errors import HexadynError, ModelError, MotionError
from hexadyn.units import si

U = pint.UnitRegistry()
Q = U.Quantity


@pytest.fixture(autouse=True)
def _no_stripped_units():
    with warnings.catch_warnings():
        warnings.simplefilter("error", pint.UnitStrippedWarning)
        yield


def test_rigid_body_com_in_mm():
    body = RigidBody(mass=Q(4000, "g"), com=Q([30, 0, 80], "mm"), inertia=Q(np.diag([441, 441, 882]), "kg*cm^2"))
    np.testing.assert_allclose(body.com, [0.03, 0.0, 0.08])
    assert body.mass == pytest.approx(4.0)
    np.testing.assert_allclose(np.diag(body.inertia), [0.0441, 0.0441, 0.0882])
    disc = RigidBody.disc(Q(4, "kg"), Q(210, "mm"))
    np.testing.assert_allclose(np.diag(disc.inertia), np.diag(RigidBody.disc(4.0, 0.21).inertia))


def test_external_load_in_kN():
    load = ExternalLoad(force=Q([0, 0, -40], "kN"), moment=Q([0, 0, 1.5], "N*m"), point=Q([100, 0, 0], "mm"))
    np.testing.assert_allclose(load.force, [[0, 0, -40000.0]])
    np.testing.assert_allclose(load.point, [0.1, 0, 0])


def test_wrong_dimension_names_argument_unit_and_dimension():
    with pytest.raises(ModelError, match=r"com: unit kg .* is not a length; expected something convertible to m"):
        RigidBody(mass=4.0, com=Q([30, 0, 80], "kg"), inertia=np.eye(3))
    with pytest.raises(ModelError, match=r"force: unit mm .* is not a force"):
        ExternalLoad(force=Q([0, 0, 1], "mm"))
    with pytest.raises(ValueError, match=r"HydraulicCylinder.bore: unit bar"):
        HydraulicCylinder(bore=Q(40, "bar"))


def test_plain_numbers_stay_si_and_need_no_pint():
    assert si(0.09, "length", "x") == 0.09
    arr = np.array([1.0, 2.0])
    assert si(arr, "length", "x") is arr


def test_models_and_motions_accept_quantities():
    hexapod = presets.tanaka2015(neutral_height=Q(250, "mm"))
    assert hexapod == presets.tanaka2015()
    sym = hd.Hexapod.symmetric(base_radius=Q(225, "mm"), platform_radius=Q(175, "mm"), base_spacing=Q(20, "deg"),
                               platform_spacing=Q(30, "deg"), neutral_height=Q(0.25, "m"), platform=hexapod.platform)
    ref = hd.Hexapod.symmetric(base_radius=0.225, platform_radius=0.175, base_spacing=np.deg2rad(20),
                               platform_spacing=np.deg2rad(30), neutral_height=0.25, platform=hexapod.platform)
    np.testing.assert_allclose(sym.base_joints, ref.base_joints, rtol=1e-15)
    legs = LegModel(cylinder_mass=Q(1.2, "kg"), cylinder_com=Q(60, "mm"), cylinder_inertia=Q(20, "kg*cm^2"))
    assert legs.cylinder_com[0] == pytest.approx(0.06)
    act = Actuator(friction=Friction(viscous=Q(50, "N*s/m"), coulomb=Q(0.01, "kN")),
                   hydraulic=HydraulicCylinder(bore=Q(40, "mm"), rod=Q(20, "mm"), back_pressure=Q(2, "bar")),
                   limits=ActuatorLimits(force=Q(0.5, "kN"), flow=Q(80, "L/min"), stroke=Q([150, 300], "mm")))
    assert act.limits.force == 500.0 and act.limits.flow == pytest.approx(80 / 6e4)
    assert act.hydraulic.back_pressure[0] == pytest.approx(2e5)
    m1 = Motion.sinusoidal(hexapod, {"surge": Sinusoid(Q(90, "mm"), Q(0.5, "Hz"))}, duration=Q(2, "s"),
                           sample_rate=Q(100, "Hz"))
    m2 = Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=100.0)
    np.testing.assert_array_equal(m1.pose, m2.pose)
    r1 = Motion.sinusoidal(hexapod, {"roll": Sinusoid(Q(10, "deg"), 1.0)}, duration=1.0, sample_rate=100.0)
    assert r1.pose[:, 3].max() == pytest.approx(np.deg2rad(10), rel=1e-3)
    f1 = inverse_dynamics(hexapod, m1, gravity=Q(9.80665, "m/s^2")).leg_forces
    f2 = inverse_dynamics(hexapod, m2).leg_forces
    np.testing.assert_array_equal(f1, f2)
    rest = Motion.at_rest([Q(0, "mm"), 0, Q(250, "mm"), Q(5, "deg"), 0, 0])
    np.testing.assert_allclose(rest.pose[0], [0, 0, 0.25, np.deg2rad(5), 0, 0])
    JointLimits(base_max_angle=Q(60, "deg"))
    feasible(hexapod, hexapod.neutral_pose, clearance=Q(10, "mm"))


def test_wrong_kind_on_an_axis_and_a_whole_pose_quantity():
    hexapod = presets.tanaka2015()
    with pytest.raises(MotionError, match="roll axis needs an angle"):
        Motion.sinusoidal(hexapod, {"roll": Sinusoid(Q(90, "mm"), 1.0)}, duration=1.0, sample_rate=10)
    with pytest.raises(MotionError, match="mixes lengths and angles"):
        Motion.at_rest(Q([0, 0, 250, 0, 0, 0], "mm"))
    with pytest.raises(MotionError, match="Sinusoid.frequency: unit mm"):
        Sinusoid(0.01, Q(1, "mm"))


@pytest.mark.parametrize("bad", [-1, 0.5, 1.0, float("nan")])
def test_max_condition_must_exceed_one(bad):
    hexapod = presets.tanaka2015()
    rest = Motion.at_rest(hexapod.neutral_pose)
    with pytest.raises(ModelError, match=r"max_condition: must be > 1"):
        inverse_dynamics(hexapod, rest, max_condition=bad)
    with pytest.raises(ModelError, match=r"max_condition: must be > 1"):
        hd.leg_forces(hexapod, hexapod.neutral_pose, max_condition=bad)
    with pytest.raises(ModelError, match=r"max_condition: must be > 1"):
        feasible(hexapod, hexapod.neutral_pose, max_condition=bad)
    with pytest.raises(ModelError, match=r"max_condition: must be > 1"):
        hd.forward_kinematics(hexapod, hexapod.neutral_leg_lengths, max_condition=bad)
