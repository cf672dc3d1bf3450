"""Modes against Pinocchio's closed chain: CRBA mass matrix with the loop closures, and the
stiffness from the legs' springs plus Pinocchio's static forces; random geometries with leg
inertia, payloads, gravity and loads."""

from __future__ import annotations

import sys

import numpy as np
import pytest

pin = pytest.importorskip(
    "pinocchio",
    reason="Pinocchio (PyPI 'pin') is needed for the cross-check: pip install -e '.[test]' (hexadyn[test])",
)

import hexadyn  # noqa: E402
from hexadyn import Actuator, ExternalLoad, modes  # noqa: E402
from hexadyn.crosscheck import pinocchio_modes as pmo  # noqa: E402
import crosscheck_random as cr  # noqa: E402
from test_pinocchio_legs import random_legs, random_symmetric, with_random_payloads  # noqa: E402

pytestmark = pytest.mark.crosscheck


def random_case(rng):
    hexapod = with_random_payloads(rng, random_symmetric(rng)).with_legs(random_legs(rng))
    hexapod = hexapod.with_actuator(Actuator(stiffness=rng.uniform(1e5, 3e6, 6), damping=rng.uniform(0, 100, 6)))
    pose = hexapod.neutral_pose + np.concatenate([rng.uniform(-0.03, 0.03, 3), rng.uniform(-0.12, 0.12, 3)])
    return hexapod, pose


@pytest.mark.parametrize("seed", range(6))
def test_mass_matrix_matches_pinocchio_closed_chain(seed):
    rng = np.random.default_rng(500 + seed)
    hexapod, pose = random_case(rng)
    M = hexadyn.dynamics.modes.mass_matrix(hexapod, pose)
    M_pin = pmo.closed_chain_mass_matrix(hexapod, pose)
    assert np.max(np.abs(M - M_pin)) < 1e-11 * np.max(np.abs(M_pin))


@pytest.mark.parametrize("seed", range(6))
def test_frequencies_match_pinocchio_closed_chain(seed):
    rng = np.random.default_rng(600 + seed)
    hexapod, pose = random_case(rng)
    gravity = cr.random_gravity(rng)
    loads = [ExternalLoad(force=rng.normal(size=3) * 30, point=rng.uniform(-0.1, 0.1, 3))]
    res = modes(hexapod, pose, gravity=gravity, loads=loads)
    k = hexapod.actuator.leg_stiffness(hexadyn.leg_lengths(hexapod, pose))
    f_pin = pmo.closed_chain_frequencies(hexapod, pose, k, gravity=gravity, loads=loads)
    rel = np.max(np.abs(res.frequencies - f_pin) / f_pin)
    assert rel < 1e-9, rel  # the issue asks 1e-6; measured 4e-12 over 20 random cases
    K_pin = pmo.closed_chain_stiffness(hexapod, pose, k, gravity=gravity, loads=loads)
    assert np.max(np.abs(res.stiffness_matrix - K_pin)) < 1e-6 * np.max(np.abs(K_pin))


def test_soft_legs_geometric_term_matches_pinocchio():
    # soft legs and a heavy payload: the preload term is a large part of K
    rng = np.random.default_rng(700)
    hexapod, pose = random_case(rng)
    hexapod = hexapod.with_actuator(Actuator(stiffness=rng.uniform(300.0, 600.0, 6)))
    k = hexapod.actuator.leg_stiffness(hexadyn.leg_lengths(hexapod, pose))
    K = hexadyn.stiffness_matrix(hexapod, pose)
    K_e = hexadyn.stiffness_matrix(hexapod, pose, geometric=False)
    K_pin = pmo.closed_chain_stiffness(hexapod, pose, k)
    assert np.max(np.abs(K - K_e)) > 0.1 * np.max(np.abs(K_e))
    assert np.max(np.abs(K - K_pin)) < 1e-6 * np.max(np.abs(K_pin))
