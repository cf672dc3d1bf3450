"""Issue 11, part 7: each reported actuator quantity has one definition, said the same everywhere."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import hexadyn
from hexadyn import Actuator, ActuatorLimits, Friction, HydraulicCylinder, LegModel, Motion, Sinusoid, presets
from hexadyn.dynamics import actuation
from hexadyn.model import actuators

ROOT = Path(__file__).resolve().parents[2]


def _readme_rig():
    hexapod = presets.tanaka2015()
    rig = hexapod.with_legs(LegModel(cylinder_mass=1.0, cylinder_com=0.07, cylinder_inertia=2.5e-3,
                                     piston_mass=0.45, piston_com=0.09, piston_inertia=1.2e-3))
    rig = rig.with_actuator(Actuator(
        friction=Friction(viscous=40.0, coulomb=3.0),
        hydraulic=HydraulicCylinder(bore=0.032, rod=0.018, back_pressure=3e5),
        limits=ActuatorLimits(force=500.0, speed=0.5, pressure=70e5, flow=80 / 6e4)))
    motion = Motion.sinusoidal(rig, {"surge": Sinusoid(0.09, 1.0)}, duration=2.0, sample_rate=200)
    return rig, hexadyn.inverse_dynamics(rig, motion).actuation


def test_hydraulic_power_is_what_the_supply_delivers():
    rig, a = _readme_rig()
    h = rig.actuator.hydraulic
    v, F = a.speed, a.force
    filling_drives = (v >= 0) == (F >= 0)
    p_fill = np.where(filling_drives, a.pressure, h.back_pressure)
    np.testing.assert_array_equal(a.hydraulic_power, p_fill * a.flow)
    # the load drives the motion on a good share of the README rig's samples: there p Q differs
    assert 0.1 < (~filling_drives).mean() < 0.9
    assert np.abs(a.pressure * a.flow - a.hydraulic_power).max() > 0.1 * a.hydraulic_power.max()
    # mechanical power is its own column; the difference is the loss at the back pressure, >= 0
    np.testing.assert_array_equal(a.mechanical_power, F * v)
    A_other = np.where(v >= 0, h.rod_area, h.cap_area)  # the outflow chamber's area
    A_fill = np.where(v >= 0, h.cap_area, h.rod_area)
    loss = np.where(filling_drives, h.back_pressure * A_other * np.abs(v),  # outflow against p_back
                    h.back_pressure * A_fill * np.abs(v) + np.abs(F * v))   # and the load's work, throttled
    np.testing.assert_allclose(a.hydraulic_power - a.mechanical_power, loss, rtol=1e-12, atol=1e-9)
    assert (a.hydraulic_power - a.mechanical_power >= -1e-9).all()
    cols = hexadyn.inverse_dynamics(rig, Motion.at_rest(rig.neutral_pose)).to_dataframe().columns
    assert "hydraulic_power_1_W" in cols and "mechanical_power_1_W" in cols


def test_docs_and_docstrings_give_the_same_definition():
    doc = actuators.__doc__
    assert "hydraulic power ``p Q``" not in doc
    assert "P_hyd = p_fill Q" in doc and "filling" in doc
    assert "p_fill Q" in actuation.ActuatorResult.__doc__
    theory = (ROOT / "docs" / "theory.md").read_text()
    assert "`hydraulic_power` | what the supply (pump) must deliver, `p_fill Q`" in theory
    assert "`mechanical_power` | `F_act v`" in theory
