"""Cartesian stiffness: finite differences of the restoring wrench, closed forms, symmetry."""

import numpy as np
import pytest

import hexadyn
from hexadyn import Actuator, Hexapod, HydraulicCylinder, RigidBody, stiffness_matrix
from modal_cases import fd_stiffness, random_hexapod, random_loads, random_pose

G0 = 9.80665


def rel(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize("seed", range(6))
def test_matches_finite_differences_of_the_restoring_wrench(seed):
    rng = np.random.default_rng(100 + seed)
    hexapod = random_hexapod(rng, legs=seed % 2 == 0)
    pose = random_pose(rng, hexapod)
    gravity = rng.normal(size=3) * 10 if seed % 3 == 0 else G0
    loads = random_loads(rng, follower=seed >= 3)
    K = stiffness_matrix(hexapod, pose, loads=loads, gravity=gravity)
    K_fd = fd_stiffness(hexapod, pose, loads=loads, gravity=gravity)
    assert rel(K, K_fd) < 1e-6
    # the geometric term alone, against the same differences (it is small next to J^T k J)
    K_e = stiffness_matrix(hexapod, pose, geometric=False, loads=loads, gravity=gravity)
    J = hexadyn.jacobian(hexapod, pose)
    np.testing.assert_allclose(K_e, J.T @ np.diag(hexapod.actuator.stiffness) @ J, rtol=1e-12, atol=1e-9)
    assert rel(K - K_e, K_fd - K_e) < 1e-3
    assert rel(K_e, fd_stiffness(hexapod, pose, geometric=False)) < 1e-7


def test_geometric_term_checked_alone_on_soft_legs():
    # very soft legs, heavy load: the geometric term dominates, so the differences test it fully
    rng = np.random.default_rng(7)
    hexapod = random_hexapod(rng).with_actuator(Actuator(stiffness=rng.uniform(1.0, 5.0, 6)))
    pose = random_pose(rng, hexapod)
    loads = random_loads(rng, follower=True)
    K = stiffness_matrix(hexapod, pose, loads=loads)
    K_e = stiffness_matrix(hexapod, pose, loads=loads, geometric=False)
    assert np.max(np.abs(K - K_e)) > 10 * np.max(np.abs(K_e))
    assert rel(K, fd_stiffness(hexapod, pose, loads=loads)) < 1e-6


def test_symmetric_under_conservative_loads_only():
    rng = np.random.default_rng(3)
    hexapod = random_hexapod(rng)
    pose = random_pose(rng, hexapod)
    dead = random_loads(rng)
    K = stiffness_matrix(hexapod, pose, loads=dead, gravity=rng.normal(size=3) * 10)
    assert np.max(np.abs(K - K.T)) < 1e-9 * np.max(np.abs(K))
    follower = random_loads(rng, follower=True)
    K = stiffness_matrix(hexapod, pose, loads=follower)
    asym = np.max(np.abs(K - K.T))
    assert asym > 1e-3 * np.max(np.abs(K - stiffness_matrix(hexapod, pose, loads=follower, geometric=False)))


def test_batch_shape():
    rng = np.random.default_rng(4)
    hexapod = random_hexapod(rng)
    poses = np.array([random_pose(rng, hexapod) for _ in range(3)])
    K = stiffness_matrix(hexapod, poses)
    assert K.shape == (3, 6, 6)
    np.testing.assert_allclose(K[1], stiffness_matrix(hexapod, poses[1]), rtol=1e-13, atol=1e-9)


def cube_hexapod(a, k, height=0.6, delta=0.1):
    """Legs on six edges of a cube of edge a (the skew hexagon avoiding two opposite vertices),
    mutually orthogonal in pairs, the cube's centre at O'; the (1, 1, 1) diagonal is vertical."""
    upper = {(1, 1, -1): [(-1, 1, -1), (1, -1, -1)], (1, -1, 1): [(-1, -1, 1), (1, -1, -1)],
             (-1, 1, 1): [(-1, -1, 1), (-1, 1, -1)]}
    from scipy.spatial.transform import Rotation

    Rc = Rotation.align_vectors([[0, 0, 1]], [np.ones(3) / np.sqrt(3)])[0].as_matrix()
    a_pts, b_pts = [], []
    for U, downs in upper.items():
        for D in downs:
            U_, D_ = np.array(U) * a / 2, np.array(D) * a / 2
            e = (U_ - D_) / a
            # joints on the edge line, a little inside the edge (so the six joints are distinct)
            a_pts.append(Rc @ (U_ - delta * a * e))
            b_pts.append(Rc @ (D_ + delta * a * e) + [0, 0, height])
    body = RigidBody(mass=1.0, com=np.zeros(3), inertia=np.eye(3) * 0.01)
    return Hexapod(base_joints=b_pts, platform_joints=a_pts, platform=body, neutral_pose=[0, 0, height, 0, 0, 0],
                   actuator=Actuator(stiffness=k))


def test_cubic_configuration_closed_form():
    a, k = 0.3, 1.5e6
    hexapod = cube_hexapod(a, k)
    K = stiffness_matrix(hexapod, hexapod.neutral_pose, gravity=0.0)
    # translation 2 k I (two legs per cube axis); rotation k a^2 / 2 about horizontal axes and
    # 2 k a^2 about the vertical cube diagonal (each edge line is a / sqrt(2) from the centre);
    # no coupling at the cube's centre
    expected = np.diag([2 * k, 2 * k, 2 * k, k * a**2 / 2, k * a**2 / 2, 2 * k * a**2])
    np.testing.assert_allclose(K, expected, rtol=0, atol=1e-9 * k)
    # with gravity off, the geometric term vanishes
    np.testing.assert_array_equal(K, stiffness_matrix(hexapod, hexapod.neutral_pose, gravity=0.0, geometric=True))


def vertical_springs(k, R, L, m, h_c, eps=1e-4, actuator=None):
    """Six legs, nearly vertical (tilted by +-eps alternately, so the pose is not singular)."""
    theta = np.deg2rad([0, 60, 120, 180, 240, 300]) + 0.3
    tilt = eps * np.array([1, -1, 1, -1, 1, -1])
    a = np.column_stack([R * np.cos(theta), R * np.sin(theta), np.zeros(6)])
    b = np.column_stack([R * np.cos(theta + tilt), R * np.sin(theta + tilt), np.zeros(6)])
    body = RigidBody(mass=m, com=[0, 0, h_c], inertia=np.diag([0.3, 0.3, 0.5]))
    return Hexapod(base_joints=b, platform_joints=a, platform=body, neutral_pose=[0, 0, L, 0, 0, 0],
                   actuator=actuator or Actuator(stiffness=k), leg_limits=(L - 0.1, L + 0.1))


def test_six_vertical_springs_closed_form():
    k, R, L, m, h_c = 2e5, 0.3, 0.5, 40.0, 0.08
    hexapod = vertical_springs(k, R, L, m, h_c)
    K = stiffness_matrix(hexapod, hexapod.neutral_pose)
    # elastic: 6 k vertically, 3 k R^2 in roll and pitch; geometric (each leg holds m g / 6):
    # inverted pendulums -m g / L sideways, -m g R^2 / L in yaw, -m g h_c in roll and pitch
    mg = m * G0
    expected = np.diag([-mg / L, -mg / L, 6 * k, 3 * k * R**2 - mg * h_c, 3 * k * R**2 - mg * h_c, -mg * R**2 / L])
    np.testing.assert_allclose(K, expected, rtol=1e-7, atol=1e-5 * mg)  # tilt eps: O(eps^2)
    K_e = stiffness_matrix(hexapod, hexapod.neutral_pose, geometric=False)
    np.testing.assert_allclose(K_e, np.diag([0, 0, 6 * k, 3 * k * R**2, 3 * k * R**2, 0]), rtol=0, atol=1e-6 * k)


def test_hydraulic_legs_stiffness_follows_the_oil_column():
    k_strut, R, L = 5e7, 0.3, 0.5
    cyl = HydraulicCylinder(bore=0.04, rod=0.02, bulk_modulus=1.2e9, dead_volume=2e-5)
    act = Actuator(hydraulic=cyl, stiffness=k_strut)
    hexapod = vertical_springs(0, R, L, 40.0, 0.0, actuator=act)
    # fully retracted at L - 0.1 m, stroke 0.2 m: the piston is at mid-stroke
    k_oil = cyl.stiffness(0.1, stroke=0.2)[0]
    k = 1 / (1 / k_strut + 1 / k_oil)
    K = stiffness_matrix(hexapod, hexapod.neutral_pose, geometric=False)
    assert K[2, 2] == pytest.approx(6 * k, rel=1e-7)


def test_oil_column_follows_the_piston_along_a_heave():
    cyl = HydraulicCylinder(bore=0.04, rod=0.02, bulk_modulus=1.2e9, dead_volume=(2e-5, 3e-5))
    hexapod = vertical_springs(0, 0.3, 0.5, 40.0, 0.0, actuator=Actuator(hydraulic=cyl))
    A_c, A_r = np.pi * 0.04**2 / 4, np.pi * (0.04**2 - 0.02**2) / 4
    for dz in (-0.08, -0.03, 0.0, 0.05, 0.09):
        pose = hexapod.neutral_pose + [0, 0, dz, 0, 0, 0]
        x = 0.1 + dz  # piston travel from fully retracted (L - 0.4 m); nearly vertical legs
        k = 1.2e9 * (A_c**2 / (2e-5 + A_c * x) + A_r**2 / (3e-5 + A_r * (0.2 - x)))
        K = stiffness_matrix(hexapod, pose, geometric=False)
        assert K[2, 2] == pytest.approx(6 * k, rel=1e-7)
