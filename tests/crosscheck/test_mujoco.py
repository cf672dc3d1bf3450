"""The exported MJCF model in MuJoCo against hexadyn: static forces and a driven run.

The MuJoCo model (:mod:`hexadyn.io.mjcf`) closes the six leg loops with soft ``connect``
constraints; its massless-leg stand-ins (1 g per body) are given to hexadyn too
(:func:`hexadyn.io.mjcf.effective_legs`), so both solve the same physics.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

mujoco = pytest.importorskip("mujoco", reason="MuJoCo is needed: pip install -e '.[test]' (or hexadyn[mujoco])")

import hexadyn  # noqa: E402
from hexadyn import LegModel, Motion, Sinusoid, presets  # noqa: E402
from hexadyn.io.mjcf import effective_legs, to_mjcf  # noqa: E402

pytestmark = pytest.mark.crosscheck

#: Documented tolerance of the static check (docs/report.md): the connect constraints are
#: soft, measured error about 2e-5 relative (massless legs) and 1e-7 (legs with mass).
STATIC_RTOL = 1e-4

HEAVY_LEGS = LegModel(cylinder_mass=0.3, cylinder_com=0.05, cylinder_inertia=4e-4,
                      piston_mass=0.15, piston_com=0.06, piston_inertia=2e-4)


def build(hexapod, **kwargs):
    model = mujoco.MjModel.from_xml_string(to_mjcf(hexapod, **kwargs))
    return model, mujoco.MjData(model)


def slide_addresses(model):
    joints = [model.joint(f"leg{i + 1}_slide") for i in range(6)]
    return np.array([j.qposadr[0] for j in joints]), np.array([j.dofadr[0] for j in joints])


def test_model_structure(tanaka):
    model, data = build(tanaka)
    assert (model.nv, model.neq, model.nu) == (24, 6, 6)  # 6 x (2 hinges + slide) + free platform
    np.testing.assert_allclose(model.opt.gravity, [0.0, 0.0, -9.80665])
    platform = model.body("platform")
    assert platform.mass[0] == pytest.approx(tanaka.moving_body.mass)
    mujoco.mj_forward(model, data)
    # every piston joint site sits on its platform joint site at the neutral pose
    for i in range(6):
        np.testing.assert_allclose(data.site(f"leg{i + 1}_A").xpos, data.site(f"A{i + 1}").xpos, atol=1e-12)
        np.testing.assert_allclose(data.site(f"B{i + 1}").xpos, tanaka.base_joints[i], atol=1e-12)


def test_payload_and_ball_joints(tanaka):
    loaded = tanaka.with_payload(hexadyn.RigidBody(mass=1.5, com=[0.02, -0.01, 0.05], inertia=np.diag([2e-3, 3e-3, 4e-3])))
    model, _ = build(loaded, joint="ball")
    assert model.nv == 6 * 4 + 6
    assert model.body("platform").mass[0] == pytest.approx(5.5)
    np.testing.assert_allclose(model.body("platform").ipos, loaded.moving_body.com, atol=1e-12)


@pytest.mark.parametrize("legs", [None, HEAVY_LEGS], ids=["massless legs", "legs with mass"])
def test_static_forces_match(tanaka, legs):
    """Hold the neutral pose under gravity with a PID on each slide (no feed-forward): the
    actuator forces MuJoCo settles on are hexadyn's static leg forces."""
    hexapod = tanaka.with_legs(legs)
    model, data = build(hexapod)
    qa, va = slide_addresses(model)
    dt = model.opt.timestep
    kp, ki, kd = 2e4, 2e5, 400.0
    integral = np.zeros(6)
    for _ in range(3000):  # 3 s
        e = -data.qpos[qa]
        integral += e * dt
        data.ctrl[:] = kp * e + ki * integral - kd * data.qvel[va]
        mujoco.mj_step(model, data)
    assert np.abs(data.qvel).max() < 1e-8  # settled
    expected = hexadyn.inverse_dynamics(hexapod.with_legs(effective_legs(hexapod)),
                                        Motion.at_rest(hexapod.neutral_pose)).leg_forces[0]
    got = data.actuator_force.copy()
    np.testing.assert_allclose(got, expected, rtol=STATIC_RTOL)
    np.testing.assert_allclose(data.sensordata[:6], got)  # the force sensors report the same
    # the constraint violation behind the residual error is tiny
    assert np.abs(data.efc_pos[:18]).max() < 1e-5
    if legs is None:  # the 1 g stand-ins change the massless answer by about 0.15 %
        massless = hexadyn.inverse_dynamics(hexapod, Motion.at_rest(hexapod.neutral_pose)).leg_forces[0]
        np.testing.assert_allclose(got, massless, rtol=3e-3)


def _motion(hexapod, dt, duration):
    return Motion.sinusoidal(hexapod, {"x": Sinusoid(0.05, 1.0), "yaw": Sinusoid(np.deg2rad(15.0), 0.8),
                                       "z": Sinusoid(0.02, 1.3)},
                             duration=duration, sample_rate=1.0 / dt, fade_in=0.4)


@pytest.mark.parametrize("legs", [None, HEAVY_LEGS], ids=["massless legs", "legs with mass"])
def test_feed_forward_tracks_motion(tanaka, legs):
    """hexadyn's inverse-dynamics forces fed forward (plus a weak PD on the leg lengths, as a
    real controller has, needed because force-driven legs have no stiffness): MuJoCo follows
    the motion to a fraction of a millimetre, and the PD adds well under 1 % of the force."""
    hexapod = tanaka.with_legs(legs)
    model, data = build(hexapod)
    qa, va = slide_addresses(model)
    pj = model.joint("platform").qposadr[0]
    motion = _motion(hexapod, model.opt.timestep, 1.5)
    ref = hexadyn.inverse_dynamics(hexapod.with_legs(effective_legs(hexapod)), motion)
    F, L, V = ref.leg_forces, ref.leg_stretch, ref.leg_velocities
    kp, kd = 2e3, 40.0
    pos_err, rot_err, feedback = [], [], []
    for k in range(len(motion.time) - 1):
        fb = kp * (L[k] - data.qpos[qa]) + kd * (V[k] - data.qvel[va])
        data.ctrl[:] = F[k] + fb
        feedback.append(np.abs(fb).max())
        mujoco.mj_step(model, data)
        pos_err.append(np.linalg.norm(data.qpos[pj:pj + 3] - motion.pose[k + 1, :3]))
        R_mj = Rotation.from_quat(data.qpos[pj + 3:pj + 7], scalar_first=True)
        rot_err.append((R_mj.inv() * Rotation.from_euler("xyz", motion.pose[k + 1, 3:])).magnitude())
    assert max(pos_err) < 2e-4  # m; measured 5e-5
    assert np.rad2deg(max(rot_err)) < 0.05  # deg; measured 0.01
    assert max(feedback) < 0.01 * np.abs(F).max()  # measured 0.25 %


def test_open_loop_feed_forward_short_run(tanaka):
    """Feed-forward alone (no feedback) for 0.5 s: the legs follow hexadyn's lengths to
    about 0.01 mm (then the force-driven platform, having no stiffness, drifts away)."""
    model, data = build(tanaka)
    qa, _ = slide_addresses(model)
    motion = _motion(tanaka, model.opt.timestep, 0.5)
    ref = hexadyn.inverse_dynamics(tanaka.with_legs(effective_legs(tanaka)), motion)
    worst = 0.0
    for k in range(len(motion.time) - 1):
        data.ctrl[:] = ref.leg_forces[k]
        mujoco.mj_step(model, data)
        worst = max(worst, float(np.abs(data.qpos[qa] - ref.leg_stretch[k + 1]).max()))
    assert worst < 5e-5  # m; measured 1e-5
