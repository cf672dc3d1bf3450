"""Power balance: sum F_i dL_i/dt = d/dt(kinetic + potential energy) - external power."""

import numpy as np
import pytest

import reference
from conftest import random_body
from hexadyn import ExternalLoad, Motion, Sinusoid, inverse_dynamics


def _random_components(rng):
    comps = {}
    for axis, amp in zip(("x", "y", "z", "roll", "pitch", "yaw"), (0.03, 0.03, 0.02, 0.12, 0.12, 0.2)):
        comps[axis] = [Sinusoid(rng.uniform(0.3, 1.0) * amp, rng.uniform(0.2, 2.0), rng.uniform(0, 2 * np.pi)) for _ in range(2)]
    return comps


def _external_power(motion, loads):
    P = np.zeros(len(motion))
    for n in range(len(motion)):
        q, qd = motion.pose[n], motion.pose_rate[n]
        R = reference.rot(q[3:])
        w = R @ reference.omega_body(q[3:], qd[3:])
        for load in loads:
            f, m = load.force[0], load.moment[0]
            if load.frame == "platform":
                f, m = R @ f, R @ m
            v_p = qd[:3] + np.cross(w, R @ load.point)
            P[n] += f @ v_p + m @ w
    return P


@pytest.mark.parametrize("seed", range(4))
def test_power_balance_along_random_smooth_motions(tanaka, seed):
    rng = np.random.default_rng(seed)
    hexapod = tanaka.with_payload(random_body(rng, mass_range=(1.0, 8.0), com_scale=0.08))
    comps = _random_components(rng)
    g = np.array([0.3, -0.2, -9.80665])
    loads = (
        ExternalLoad(force=rng.normal(0, 10, 3), moment=rng.normal(0, 1, 3), point=rng.uniform(-0.1, 0.1, 3)),
        ExternalLoad(force=rng.normal(0, 10, 3), moment=rng.normal(0, 1, 3), point=rng.uniform(-0.1, 0.1, 3), frame="platform"),
    )
    t = np.linspace(0.0, 3.0, 301)
    motion = Motion.sinusoidal(hexapod, comps, time=t)
    result = inverse_dynamics(hexapod, motion, loads=loads, gravity=g)
    p_legs = (result.leg_forces * result.leg_velocities).sum(axis=1)
    # dE/dt by a fourth-order central difference of the exactly sampled energy
    h = 2e-4
    E = {k: reference.platform_energy(hexapod, Motion.sinusoidal(hexapod, comps, time=t + k * h), g) for k in (-2, -1, 1, 2)}
    dE = (E[-2] - 8 * E[-1] + 8 * E[1] - E[2]) / (12 * h)
    p_ext = _external_power(motion, loads)
    scale = np.abs(p_legs).max()
    assert scale > 1.0  # the motion really does work
    np.testing.assert_allclose(p_legs, dE - p_ext, rtol=0, atol=1e-8 * scale)


def test_power_balance_resolves_a_small_modelling_error(tanaka):
    """The check can fail: gravity off by 0.04 % (9.81 vs 9.80665) is far above its tolerance.

    (The gyroscopic moment omega x I omega does no work, so no power balance can see it; the
    reference and Pinocchio comparisons cover that term.)
    """
    rng = np.random.default_rng(11)
    hexapod = tanaka.with_payload(random_body(rng, mass_range=(1.0, 8.0), com_scale=0.08))
    comps = _random_components(rng)
    t = np.linspace(0.0, 2.0, 101)
    g = np.array([0.0, 0.0, -9.80665])
    motion = Motion.sinusoidal(hexapod, comps, time=t)
    wrong = inverse_dynamics(hexapod, motion, gravity=9.81)
    p_legs = (wrong.leg_forces * wrong.leg_velocities).sum(axis=1)
    h = 2e-4
    E = {k: reference.platform_energy(hexapod, Motion.sinusoidal(hexapod, comps, time=t + k * h), g) for k in (-2, -1, 1, 2)}
    dE = (E[-2] - 8 * E[-1] + 8 * E[1] - E[2]) / (12 * h)
    assert np.abs(p_legs - dE).max() > 1e4 * 1e-8 * np.abs(p_legs).max()
