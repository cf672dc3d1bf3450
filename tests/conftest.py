"""Shared fixtures: the paper's platform, a perfectly symmetric one, random payloads."""

from __future__ import annotations

import os

import numpy as np
import pytest
from hypothesis import settings

# No wall-clock deadlines: machines here are shared and noisy, and the first call of a numba
# kernel loads it from the cache.  In CI, derandomize so that every run checks the same cases.
settings.register_profile("hexadyn", deadline=None, derandomize=bool(os.environ.get("CI")))
settings.load_profile("hexadyn")

import hexadyn
from hexadyn import Hexapod, RigidBody, presets


@pytest.fixture
def tanaka() -> Hexapod:
    return presets.tanaka2015()


def symmetric_hexapod(**overrides) -> Hexapod:
    """An exactly three-fold symmetric hexapod close to the paper's (radii 225/175 mm)."""
    kw = dict(
        base_radius=0.225,
        platform_radius=0.175,
        base_spacing=2 * np.arcsin(0.040 / 0.225),
        platform_spacing=2 * np.arcsin(0.040 / 0.175),
        neutral_height=0.25,
        platform=RigidBody(mass=4.0, com=np.zeros(3), inertia=np.diag([0.0441, 0.0441, 0.0882])),
        base_z=0.05,
        platform_z=-0.06,
    )
    kw.update(overrides)
    return Hexapod.symmetric(**kw)


@pytest.fixture
def symmetric() -> Hexapod:
    return symmetric_hexapod()


def random_rotation(rng) -> np.ndarray:
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(q).as_matrix()


def random_body(rng, mass_range=(0.5, 20.0), com_scale=0.1) -> RigidBody:
    """A rigid body with a full (non-diagonal) inertia tensor and an off-centre COM."""
    mass = rng.uniform(*mass_range)
    a, b = rng.uniform(0.2, 1.0, size=2)
    moments = np.array([a, b, rng.uniform(abs(a - b) + 0.05, a + b)]) * mass * 0.01
    R = random_rotation(rng)
    return RigidBody(mass=mass, com=rng.uniform(-com_scale, com_scale, 3), inertia=R @ np.diag(moments) @ R.T)


def random_poses(rng, hexapod: Hexapod, n: int, trans=0.04, rot=np.deg2rad(12)) -> np.ndarray:
    """``n`` poses within ``trans`` [m] and ``rot`` [rad] of the neutral pose that hexadyn's
    plausibility screen accepts (on a random 6-6 geometry a large offset can cross two legs;
    such draws are redrawn, so that the tests' poses are physical ones)."""
    from hexadyn.kinematics.inverse import implausible, kinematics_arrays

    def draw(k):
        off = np.concatenate([rng.uniform(-trans, trans, (k, 3)), rng.uniform(-rot, rot, (k, 3))], axis=1)
        return hexapod.neutral_pose + off

    q = draw(n)
    for _ in range(100):
        L, _, _, J = kinematics_arrays(hexapod, q)
        bad = implausible(hexapod, L, J)
        if bad is None:
            return q
        q[bad[0]] = draw(1)[0]
    raise AssertionError("random_poses: no plausible poses within these offsets of the neutral pose")


@pytest.fixture
def rng():
    return np.random.default_rng(20151118)


@pytest.fixture(autouse=True)
def _numpy_errors():
    with np.errstate(divide="raise", invalid="raise", over="raise"):
        yield


__all__ = ["hexadyn", "symmetric_hexapod", "random_body", "random_poses", "random_rotation"]


def random_hexapod(rng) -> Hexapod:
    """A random, fully asymmetric 6-6 hexapod with a random platform body and payload."""
    base = symmetric_hexapod(
        base_radius=rng.uniform(0.2, 0.6),
        platform_radius=rng.uniform(0.1, 0.35),
        base_spacing=rng.uniform(0.1, 0.8),
        platform_spacing=rng.uniform(0.1, 0.8),
        neutral_height=rng.uniform(0.3, 0.7),
    )
    # break every symmetry: jitter all joints by up to 2 cm
    return Hexapod(
        base_joints=base.base_joints + rng.uniform(-0.02, 0.02, (6, 3)),
        platform_joints=base.platform_joints + rng.uniform(-0.02, 0.02, (6, 3)),
        platform=random_body(rng),
        neutral_pose=base.neutral_pose,
    ).with_payload(random_body(rng))
