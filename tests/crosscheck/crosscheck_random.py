"""Random inputs shared by the engine cross-checks (seeded generators only)."""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

import hexadyn
from hexadyn import Hexapod, RigidBody


def random_inertia(rng, scale: float) -> np.ndarray:
    """Full symmetric inertia R diag(I1, I2, I3) R^T obeying the triangle inequality [kg m^2]."""
    s = rng.uniform(0.05, 1.0, 3) * scale  # second moments sum m x^2 etc. (> 0)
    principal = np.array([s[1] + s[2], s[0] + s[2], s[0] + s[1]])  # triangle inequality holds
    R = Rotation.random(random_state=rng).as_matrix()
    inertia = R @ np.diag(principal) @ R.T
    return 0.5 * (inertia + inertia.T)


def random_body(rng, name: str = "", *, mass=(0.2, 25.0), com_xy: float = 0.25, com_z=(-0.1, 0.4)) -> RigidBody:
    """A body of random mass, COM in a box and full inertia."""
    m = rng.uniform(*mass)
    com = np.array([rng.uniform(-com_xy, com_xy), rng.uniform(-com_xy, com_xy), rng.uniform(*com_z)])
    return RigidBody(mass=m, com=com, inertia=random_inertia(rng, m * 0.02), name=name)


def with_random_payloads(rng, hexapod: Hexapod, max_payloads: int = 3, **body) -> Hexapod:
    for k in range(rng.integers(1, max_payloads + 1)):
        hexapod = hexapod.with_payload(random_body(rng, f"payload {k}", **body))
    return hexapod


def random_symmetric(rng, **body) -> Hexapod:
    """A random, well-conditioned three-fold symmetric hexapod with an off-centre platform COM."""
    while True:
        try:
            hexapod = Hexapod.symmetric(
                base_radius=rng.uniform(0.2, 0.7),
                platform_radius=rng.uniform(0.1, 0.45),
                base_spacing=np.deg2rad(rng.uniform(8.0, 50.0)),
                platform_spacing=np.deg2rad(rng.uniform(8.0, 50.0)),
                neutral_height=rng.uniform(0.3, 0.9),
                platform=random_body(rng, "platform", **body),
                base_z=rng.uniform(-0.05, 0.05),
                platform_z=rng.uniform(-0.08, 0.02),
            )
        except hexadyn.ModelError:
            continue
        if np.linalg.cond(hexapod.neutral_jacobian) < 50.0:
            return hexapod


def random_gravity(rng):
    """A scalar (along -z) or a vector of random direction and magnitude [m/s^2]."""
    if rng.random() < 0.25:
        return float(rng.uniform(0.0, 20.0))
    return rng.normal(size=3) * rng.uniform(0.0, 15.0)
