"""Leg springs and dampers in the exported MJCF: MuJoCo's finite-difference linearisation
(mjd_transitionFD) has hexadyn's natural frequencies and poles."""

from __future__ import annotations

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is needed: pip install -e '.[test]' (or hexadyn[mujoco])")

import hexadyn  # noqa: E402
from hexadyn import Actuator, LegModel, linearize, modes, presets  # noqa: E402
from hexadyn.io.mjcf import effective_legs, to_mjcf  # noqa: E402

pytestmark = pytest.mark.crosscheck

LEGS = LegModel(cylinder_mass=0.3, cylinder_com=0.05, cylinder_inertia=4e-4, piston_mass=0.15, piston_com=0.06,
                piston_inertia=2e-4)
#: MuJoCo's loop closures are soft (impedance at most 0.9999): measured at a 0.1 ms step,
#: poles agree to 2.3e-4 relative with legs with mass, 1.1e-3 with the 1 g stand-ins of
#: massless legs (the closures' softness scales with the tiny leg masses)
RTOL = {"legs with mass": 5e-4, "massless legs": 3e-3}


def mujoco_poles(hexapod, dt=1e-4):
    model = mujoco.MjModel.from_xml_string(to_mjcf(hexapod, timestep=dt))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    A = np.zeros((2 * model.nv, 2 * model.nv))
    mujoco.mjd_transitionFD(model, data, 1e-8, 1, A, None, None, None)
    lam = np.log(np.linalg.eigvals(A).astype(complex)) / dt
    # the six platform modes: lightly damped pairs (the soft loop closures are overdamped)
    osc = lam[(np.abs(lam.imag) > 3 * np.abs(lam.real)) & (lam.imag > 0)]
    return osc[np.argsort(osc.imag)]


@pytest.mark.parametrize("legs", [None, LEGS], ids=["massless legs", "legs with mass"])
def test_frequencies_match_mujoco(legs):
    rng = np.random.default_rng(800)
    hexapod = presets.tanaka2015().with_legs(legs).with_actuator(Actuator(stiffness=rng.uniform(1.5e4, 2.5e4, 6)))
    poles = mujoco_poles(hexapod)
    assert poles.size == 6
    ref = modes(hexapod.with_legs(effective_legs(hexapod)), hexapod.neutral_pose).frequencies
    np.testing.assert_allclose(poles.imag / (2 * np.pi), ref, rtol=RTOL["massless legs" if legs is None else "legs with mass"])


def test_damped_poles_match_mujoco():
    rng = np.random.default_rng(801)
    hexapod = presets.tanaka2015().with_legs(LEGS).with_actuator(
        Actuator(stiffness=rng.uniform(1.5e4, 2.5e4, 6), damping=rng.uniform(5.0, 15.0, 6)))
    poles = mujoco_poles(hexapod)
    lin = linearize(hexapod.with_legs(effective_legs(hexapod)), hexapod.neutral_pose)
    ref = lin.poles[lin.poles.imag > 0]
    ref = ref[np.argsort(ref.imag)]
    np.testing.assert_allclose(poles, ref, rtol=RTOL["legs with mass"])
    assert np.all(-poles.real / np.abs(poles) > 0.005)  # the dampers are exported


def test_springs_hold_the_neutral_pose_at_zero_control():
    hexapod = presets.tanaka2015().with_legs(LEGS).with_actuator(Actuator(stiffness=2e4, damping=20.0))
    model = mujoco.MjModel.from_xml_string(to_mjcf(hexapod))
    data = mujoco.MjData(model)
    for _ in range(1000):
        mujoco.mj_step(model, data)
    np.testing.assert_allclose(data.site("O'").xpos, hexapod.neutral_pose[:3], atol=1e-6)
    slide = model.joint("leg1_slide")
    F = hexadyn.leg_forces(hexapod.with_legs(effective_legs(hexapod)), hexapod.neutral_pose)
    assert slide.stiffness[0] == pytest.approx(2e4) and slide.damping[0] == pytest.approx(20.0)
    assert model.qpos_spring[slide.qposadr[0]] * 2e4 == pytest.approx(F[0], rel=1e-10)
    # without compliance nothing changes in the export
    assert "stiffness=" not in to_mjcf(presets.tanaka2015())
