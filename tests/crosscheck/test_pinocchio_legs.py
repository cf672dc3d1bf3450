"""hexadyn's massive-leg inverse dynamics against Pinocchio on the closed kinematic chain.

Pinocchio models the whole mechanism (platform on a free flyer, per leg a universal joint,
the cylinder, the prismatic actuator and the piston; the six spherical joints as loop
closures), see :mod:`hexadyn.crosscheck.pinocchio_legs`.  The actuator forces, the platform
joint forces and the base joint forces must agree to ~1e-9 relative (they agree to ~1e-15).
All randomness is seeded.
"""

from __future__ import annotations

import sys

import numpy as np
import pytest

pin = pytest.importorskip(
    "pinocchio",
    reason="Pinocchio (PyPI 'pin') is needed for the cross-check: pip install -e '.[test]' (hexadyn[test])",
)

import hexadyn  # noqa: E402
from hexadyn import (  # noqa: E402
    ExternalLoad,
    Hexapod,
    LegModel,
    Motion,
    RigidBody,
    Sinusoid,
    inverse_dynamics,
    presets,
)
from hexadyn.crosscheck import pinocchio_legs as pl  # noqa: E402
from hexadyn.crosscheck import pinocchio_model as pm  # noqa: E402
import crosscheck_random as cr  # noqa: E402
from crosscheck_random import random_gravity  # noqa: E402

pytestmark = pytest.mark.crosscheck

RTOL = 1e-9
G0 = 9.80665


# -- random inputs -------------------------------------------------------------------------


# this file's bodies: a little lighter and closer to O' than the free-flyer check's
_BODY = dict(mass=(0.5, 20.0), com_xy=0.2, com_z=(-0.1, 0.3))


def random_body(rng, name: str = "") -> RigidBody:
    return cr.random_body(rng, name, **_BODY)


def with_random_payloads(rng, hexapod: Hexapod, max_payloads: int = 2) -> Hexapod:
    return cr.with_random_payloads(rng, hexapod, max_payloads, **_BODY)


def random_symmetric(rng) -> Hexapod:
    return cr.random_symmetric(rng, **_BODY)


def random_legs(rng) -> LegModel:
    """Different mass properties per leg, COMs on either side of their joints."""
    return LegModel(
        cylinder_mass=rng.uniform(0.1, 5.0, 6),
        cylinder_com=rng.uniform(-0.08, 0.3, 6),
        cylinder_inertia=rng.uniform(0.0, 0.05, 6),
        piston_mass=rng.uniform(0.05, 3.0, 6),
        piston_com=rng.uniform(-0.05, 0.3, 6),
        piston_inertia=rng.uniform(0.0, 0.03, 6),
        name="random",
    )


def random_motion(rng, hexapod: Hexapod, n: int) -> Motion:
    """Poses within +-40 mm, +-15 deg of neutral; rates and accelerations over 2.5 decades."""
    pose = hexapod.neutral_pose + np.column_stack(
        [rng.uniform(-0.04, 0.04, (n, 3)), np.deg2rad(rng.uniform(-15.0, 15.0, (n, 3)))]
    )
    scale = 10.0 ** rng.uniform(-1.0, 1.5, (n, 1))
    rate = scale * np.column_stack([rng.normal(0.0, 0.3, (n, 3)), rng.normal(0.0, 1.0, (n, 3))])
    scale = 10.0 ** rng.uniform(-1.0, 1.5, (n, 1))
    accel = scale * np.column_stack([rng.normal(0.0, 5.0, (n, 3)), rng.normal(0.0, 20.0, (n, 3))])
    return Motion(np.arange(n, dtype=float), pose, rate, accel)


def random_loads(rng, n: int) -> list[ExternalLoad]:
    """One to three loads, constant or per sample, in both frames when there are several."""
    k = int(rng.integers(1, 4))
    loads = []
    for j in range(k):
        force = rng.normal(0.0, 100.0, (3,) if rng.random() < 0.5 else (n, 3))
        moment = rng.normal(0.0, 20.0, (3,) if rng.random() < 0.5 else (n, 3))
        frame = ("base", "platform")[j % 2] if k > 1 else str(rng.choice(["base", "platform"]))
        loads.append(ExternalLoad(force=force, moment=moment, point=rng.uniform(-0.5, 0.5, 3), frame=frame))
    return loads


# -- comparisons -----------------------------------------------------------------------------


def max_rel(actual, expected) -> float:
    """Max abs difference over the largest expected magnitude (vector norm for (..., 3))."""
    actual, expected = np.asarray(actual), np.asarray(expected)
    vectors = expected.ndim == 3 and expected.shape[-1] == 3
    mags = np.linalg.norm(expected, axis=-1) if vectors else np.abs(expected)
    scale = max(float(np.max(mags)), 1e-300)
    return float(np.max(np.abs(actual - expected)) / scale)


def crosscheck(hexapod, motion, loads, gravity, worst: dict | None = None):
    """Both sides; asserts F, joint forces and the reference's own consistency to RTOL."""
    result = inverse_dynamics(hexapod, motion, loads=loads, gravity=gravity)
    ref = pl.closed_chain_dynamics(hexapod, motion, loads, gravity)
    n = len(motion)
    assert ref.leg_forces.shape == (n, 6)
    assert ref.platform_joint_forces.shape == ref.base_joint_forces.shape == (n, 6, 3)
    errors = {
        "leg_forces": max_rel(result.leg_forces, ref.leg_forces),
        "platform_joint_forces": max_rel(result.platform_joint_forces, ref.platform_joint_forces),
        "base_joint_forces": max_rel(result.base_joint_forces, ref.base_joint_forces),
    }
    for what, err in errors.items():
        assert err < RTOL, f"{what}: max relative disagreement {err:.3e} >= {RTOL:g}"
    check_reference(ref, motion)
    if worst is not None:
        for what, err in errors.items():
            worst[what] = max(worst.get(what, 0.0), err)
    return result, ref


def check_reference(ref, motion):
    """The closed-chain solution itself: constraints, second RNEA, no moment at the U joints."""
    res = ref.constraint_residuals
    scale_v = np.abs(motion.pose_rate).max(axis=1) + 1e-3
    scale_a = np.abs(motion.pose_accel).max(axis=1) + np.abs(motion.pose_rate).max(axis=1) ** 2 + 1e-3
    assert np.all(res[:, 0] < 1e-14), res[:, 0].max()
    assert np.all(res[:, 1] < 1e-13 * scale_v), (res[:, 1] / scale_v).max()
    assert np.all(res[:, 2] < 1e-12 * scale_a), (res[:, 2] / scale_a).max()
    assert np.all(ref.tau_residual < 1e-12), ref.tau_residual.max()
    force_scale = np.linalg.norm(ref.base_joint_forces, axis=-1).max()
    assert np.abs(ref.base_joint_moments).max() < 1e-12 * force_scale  # [N m]; lever arms are < 1 m


# -- the reference itself ------------------------------------------------------------------


def test_model_structure_masses_and_gravity():
    rng = np.random.default_rng(501)
    legs = random_legs(rng)
    hexapod = with_random_payloads(rng, presets.tanaka2015()).with_legs(legs)
    chain = pl.build_closed_chain_model(hexapod, [0.5, -1.0, -9.0])
    model = chain.model
    assert (model.nq, model.nv, model.njoints) == (25, 24, 20)
    np.testing.assert_array_equal(model.gravity.linear, [0.5, -1.0, -9.0])
    np.testing.assert_array_equal(pl.build_closed_chain_model(hexapod).model.gravity.linear, [0.0, 0.0, -G0])
    total = sum(model.inertias[j].mass for j in range(model.njoints))
    assert total == pytest.approx(hexapod.moving_body.mass + legs.total_mass.sum(), rel=1e-14)
    for i in range(6):
        cyl = model.inertias[int(chain.universal[i, 1])]
        pis = model.inertias[int(chain.prismatic[i])]
        assert cyl.mass == legs.cylinder_mass[i] and pis.mass == legs.piston_mass[i]
        np.testing.assert_array_equal(cyl.lever, [0.0, 0.0, legs.cylinder_com[i]])
        np.testing.assert_array_equal(pis.lever, [0.0, 0.0, -legs.piston_com[i]])
        np.testing.assert_array_equal(np.diag(cyl.inertia), [legs.cylinder_inertia[i]] * 2 + [0.0])
        np.testing.assert_array_equal(np.diag(pis.inertia), [legs.piston_inertia[i]] * 2 + [0.0])
    # at the neutral pose the universal joints are at zero angle, the prismatic at L_i
    q, qd, qdd, _ = pm.pinocchio_state(Motion.at_rest(hexapod.neutral_pose))
    q_full, v, a, _, res = pl.closed_chain_state(chain, q[0], qd[0], qdd[0])
    np.testing.assert_allclose(q_full[chain.leg_q[:, :2]], 0.0, atol=1e-14)
    np.testing.assert_allclose(q_full[chain.leg_q[:, 2]], hexapod.neutral_leg_lengths, rtol=1e-14)
    np.testing.assert_array_equal(v, 0.0)
    np.testing.assert_array_equal(a, 0.0)
    assert res.max() < 1e-15


def test_closed_chain_state_matches_leg_kinematics():
    """Tips stay on the A_i; the prismatic joints' q, v, a are hexadyn's L, L', L''."""
    rng = np.random.default_rng(502)
    for hexapod in (presets.tanaka2015(), random_symmetric(rng)):
        motion = random_motion(rng, hexapod, 20)
        chain = pl.build_closed_chain_model(hexapod)
        kin = inverse_dynamics(hexapod, motion).kinematics
        L, Ld, Ldd = kin.lengths, kin.velocities, kin.accelerations
        q, qd, qdd, _ = pm.pinocchio_state(motion)
        for k in range(len(motion)):
            qk, vk, ak, Jc, res = pl.closed_chain_state(chain, q[k], qd[k], qdd[k])
            assert Jc.shape == (18, 24)
            assert res[0] < 1e-14
            np.testing.assert_allclose(qk[chain.leg_q[:, 2]], L[k], rtol=1e-14)
            v_act, a_act = vk[chain.actuated_v], ak[chain.actuated_v]
            np.testing.assert_allclose(v_act, Ld[k], rtol=1e-12, atol=1e-13 * np.abs(Ld[k]).max())
            np.testing.assert_allclose(a_act, Ldd[k], rtol=1e-12, atol=1e-12 * np.abs(Ldd[k]).max())


def test_closed_chain_state_matches_finite_differences():
    """Along a smooth motion, the leg joints' v and a are the time derivatives of q and v."""
    hexapod = presets.tanaka2015()
    motion = Motion.sinusoidal(
        hexapod,
        {
            "x": Sinusoid(0.03, 0.7, 0.3),
            "y": Sinusoid(0.02, 1.1, 1.0),
            "z": Sinusoid(0.025, 0.9),
            "roll": Sinusoid(np.deg2rad(12.0), 0.8, 0.5),
            "pitch": Sinusoid(np.deg2rad(10.0), 1.3, 2.0),
            "yaw": Sinusoid(np.deg2rad(14.0), 0.6, -1.0),
        },
        time=0.37 + np.array([-2e-5, -1e-5, 0.0, 1e-5, 2e-5]),
    )
    chain = pl.build_closed_chain_model(hexapod)
    q, qd, qdd, _ = pm.pinocchio_state(motion)
    states = [pl.closed_chain_state(chain, q[k], qd[k], qdd[k]) for k in range(5)]
    legs_q = chain.leg_q.ravel()
    legs_v = chain.leg_v.ravel()
    Q = np.array([s[0][legs_q] for s in states])
    V = np.array([s[1][legs_v] for s in states])
    A = np.array([s[2][legs_v] for s in states])
    h = 1e-5
    v_fd = (Q[0] - 8 * Q[1] + 8 * Q[3] - Q[4]) / (12 * h)
    a_fd = (V[0] - 8 * V[1] + 8 * V[3] - V[4]) / (12 * h)
    np.testing.assert_allclose(V[2], v_fd, rtol=0, atol=1e-8 * np.abs(V[2]).max())
    np.testing.assert_allclose(A[2], a_fd, rtol=0, atol=1e-7 * np.abs(A[2]).max())
    # guard: without the drift term the accelerations would be visibly wrong here
    assert np.abs(A[2]).max() > 1e-2


# -- full inverse dynamics -------------------------------------------------------------------


def test_tanaka2015_random_legs_payloads_gravity_loads():
    rng = np.random.default_rng(601)
    base = presets.tanaka2015()
    worst: dict = {}
    for trial in range(12):
        hexapod = base if trial == 0 else with_random_payloads(rng, base)
        hexapod = hexapod.with_legs(random_legs(rng))
        motion = random_motion(rng, hexapod, 20)
        loads = [] if trial == 0 else random_loads(rng, len(motion))
        gravity = G0 if trial == 0 else random_gravity(rng)
        crosscheck(hexapod, motion, loads, gravity, worst)
    print("max relative disagreement (tanaka2015):", {k: f"{v:.2e}" for k, v in worst.items()})
    assert max(worst.values()) < RTOL


def test_random_symmetric_geometries():
    rng = np.random.default_rng(602)
    worst: dict = {}
    for _ in range(12):
        hexapod = with_random_payloads(rng, random_symmetric(rng)).with_legs(random_legs(rng))
        motion = random_motion(rng, hexapod, 15)
        crosscheck(hexapod, motion, random_loads(rng, len(motion)), random_gravity(rng), worst)
    print("max relative disagreement (symmetric):", {k: f"{v:.2e}" for k, v in worst.items()})
    assert max(worst.values()) < RTOL


# 40 Hz is 13 samples per period of the 3 Hz yaw: hexadyn says so (SamplingWarning); the
# forces at those samples are what is cross-checked here
@pytest.mark.filterwarnings("ignore::hexadyn.errors.SamplingWarning")
def test_sinusoidal_motion_heavy_legs():
    """A paper-like sinusoid, legs heavier than the platform, counterweighted cylinders."""
    hexapod = presets.tanaka2015().with_legs(
        LegModel(cylinder_mass=6.0, cylinder_com=-0.02, cylinder_inertia=0.02,
                 piston_mass=2.5, piston_com=0.12, piston_inertia=0.008)
    )
    motion = Motion.sinusoidal(
        hexapod,
        {
            "z": Sinusoid(0.03, 2.0),
            "roll": Sinusoid(np.deg2rad(10.0), 1.5, 0.4),
            "yaw": Sinusoid(np.deg2rad(8.0), 3.0),
        },
        duration=0.5,
        sample_rate=40.0,
    )
    load = ExternalLoad(force=(20.0, 0.0, -40.0), point=(0.1, 0.05, 0.1), frame="platform")
    crosscheck(hexapod, motion, [load], G0)


@pytest.mark.parametrize("part", ["inertial", "gravity", "external"])
def test_force_parts_with_legs(part):
    """Each of hexadyn's parts alone (the others switched off) matches Pinocchio."""
    rng = np.random.default_rng(603 + ["inertial", "gravity", "external"].index(part))
    hexapod = with_random_payloads(rng, presets.tanaka2015()).with_legs(random_legs(rng))
    motion = random_motion(rng, hexapod, 12)
    gravity, loads = 0.0, []
    if part != "inertial":
        motion = Motion.at_rest(motion.pose)
    if part == "gravity":
        gravity = rng.normal(size=3) * 9.0
    if part == "external":
        loads = random_loads(rng, len(motion))
    result, ref = crosscheck(hexapod, motion, loads, gravity)
    k = ["inertial", "gravity", "external"].index(part)
    assert max_rel(result.leg_force_parts[k], ref.leg_forces) < RTOL
    others = [j for j in range(3) if j != k]
    np.testing.assert_array_equal(result.leg_force_parts[others], 0.0)


def test_massless_legs_reproduce_free_flyer():
    """All-zero LegModel (and no LegModel): closed chain = free flyer = hexadyn; joint forces F u."""
    rng = np.random.default_rng(604)
    worst = 0.0
    for hexapod in (
        presets.tanaka2015(),
        with_random_payloads(rng, presets.tanaka2015()),
        with_random_payloads(rng, random_symmetric(rng)),
    ):
        motion = random_motion(rng, hexapod, 12)
        loads = random_loads(rng, len(motion))
        gravity = random_gravity(rng)
        free = pm.leg_forces(hexapod, motion, loads, gravity)
        for h in (hexapod, hexapod.with_legs(LegModel())):
            result, ref = crosscheck(h, motion, loads, gravity)
            worst = max(worst, max_rel(ref.leg_forces, free), max_rel(result.leg_forces, free))
            assert max_rel(ref.leg_forces, free) < RTOL
            u = result.kinematics.unit_vectors
            assert max_rel(ref.platform_joint_forces, free[..., None] * u) < RTOL
            assert max_rel(ref.base_joint_forces, ref.platform_joint_forces) < RTOL
    assert worst < RTOL


def test_task_space_dynamics_with_legs():
    """hexadyn's twist-form M, h (legs included) reproduce Pinocchio's actuator wrench J^T F."""
    rng = np.random.default_rng(607)
    hexapod = with_random_payloads(rng, random_symmetric(rng)).with_legs(random_legs(rng))
    motion = random_motion(rng, hexapod, 15)
    loads = random_loads(rng, len(motion))
    gravity = random_gravity(rng)
    ref = pl.closed_chain_dynamics(hexapod, motion, loads, gravity)
    pose, rate, accel = motion.pose, motion.pose_rate, motion.pose_accel
    R = pm.rotation_matrices(pose[:, 3:])
    omega_b, alpha_b = pm.body_rates(pose[:, 3:], rate[:, 3:], accel[:, 3:])
    twist = np.hstack([rate[:, :3], np.einsum("nij,nj->ni", R, omega_b)])
    twist_accel = np.hstack([accel[:, :3], np.einsum("nij,nj->ni", R, alpha_b)])
    M, h, J = hexadyn.task_space_dynamics(hexapod, pose[:, :3], R, twist, loads=loads, gravity=gravity)
    wrench = np.einsum("nij,nj->ni", M, twist_accel) + h
    expected = np.einsum("nji,nj->ni", pm.leg_jacobian(hexapod, pose), ref.leg_forces)
    assert max_rel(wrench, expected) < RTOL


def test_universal_joint_orientation_does_not_matter():
    """No inertia about the leg axes: the universal joints' reference frames are irrelevant."""
    rng = np.random.default_rng(605)
    hexapod = with_random_payloads(rng, presets.tanaka2015()).with_legs(random_legs(rng))
    motion = random_motion(rng, hexapod, 10)
    loads = random_loads(rng, len(motion))
    a = pl.closed_chain_dynamics(hexapod, motion, loads, G0)
    other = hexapod.neutral_pose + np.array([0.03, -0.02, 0.01, 0.2, -0.15, 0.3])
    chain = pl.build_closed_chain_model(hexapod, G0, reference_pose=other)
    assert not np.allclose(chain.reference, pl.build_closed_chain_model(hexapod).reference)
    b = pl.closed_chain_dynamics(hexapod, motion, loads, G0, chain=chain)
    assert max_rel(b.leg_forces, a.leg_forces) < 1e-12
    assert max_rel(b.platform_joint_forces, a.platform_joint_forces) < 1e-12
    assert max_rel(b.base_joint_forces, a.base_joint_forces) < 1e-12


def test_comparison_detects_leg_model_errors():
    """The tolerance has teeth: plausible slips in the leg model are caught by far."""
    rng = np.random.default_rng(606)
    legs = random_legs(rng)
    hexapod = presets.tanaka2015().with_legs(legs)
    motion = random_motion(rng, hexapod, 10)
    ref = pl.closed_chain_dynamics(hexapod, motion, (), G0)
    arr = legs.as_array()
    slips = {
        "piston COM measured from B": dict(piston_com=hexapod.neutral_leg_lengths - arr[:, 4]),
        "piston COM sign": dict(piston_com=-arr[:, 4]),
        "cylinder COM sign": dict(cylinder_com=-arr[:, 1]),
        # (swapping I_c and I_p is no slip: both bodies turn alike, only I_c + I_p matters)
        "piston inertia dropped": dict(piston_inertia=0.0),
        "cylinder inertia about B": dict(cylinder_inertia=arr[:, 2] + arr[:, 0] * arr[:, 1] ** 2),
        "masses swapped": dict(cylinder_mass=arr[:, 3], piston_mass=arr[:, 0]),
        "legs permuted": {f: np.roll(getattr(legs, f), 1) for f in ("cylinder_mass", "piston_mass")},
    }
    fields = ("cylinder_mass", "cylinder_com", "cylinder_inertia", "piston_mass", "piston_com", "piston_inertia")
    base = {f: getattr(legs, f) for f in fields}
    for name, change in slips.items():
        wrong = hexapod.with_legs(LegModel(**{**base, **change}))
        result = inverse_dynamics(wrong, motion, gravity=G0)
        err = max(
            max_rel(result.leg_forces, ref.leg_forces),
            max_rel(result.platform_joint_forces, ref.platform_joint_forces),
            max_rel(result.base_joint_forces, ref.base_joint_forces),
        )
        assert err > 1e3 * RTOL, f"{name}: only {err:.2e}"


def test_missing_pinocchio_gives_install_hint(monkeypatch):
    monkeypatch.setitem(sys.modules, "pinocchio", None)
    with pytest.raises(ImportError, match=r"install \"hexadyn\[crosscheck\]\""):
        pl.build_closed_chain_model(presets.tanaka2015())
