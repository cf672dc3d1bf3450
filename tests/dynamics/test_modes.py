"""Modes: closed forms, the mass matrix against kinetic energy and the inverse dynamics,
leg inertia lowering the frequencies by the independently computed amount."""

import numpy as np
import pytest
from scipy.linalg import eigh

import hexadyn
from hexadyn import Actuator, HydraulicCylinder, LegModel, ModelError, Motion, RigidBody, modes
from hexadyn.dynamics.stiffness import skew
from hexadyn.kinematics.rotation import euler_rate_matrix, rpy_matrix
from modal_cases import random_hexapod, random_pose
from test_stiffness import vertical_springs

G0 = 9.80665


def energy_mass_matrix(hexapod, pose):
    """Task-space mass matrix from the kinetic energy, written independently of the dynamics.

    Platform: T = m/2 |v + w x rho|^2 + 1/2 w.R I_c R^T w.  Leg i (axis u, length L, platform
    joint velocity v_A = v + w x r): cylinder and piston turn with u' = P v_A / L, the piston
    also slides at L' = u.v_A, so T_i = 1/2 v_A^T [m_p u u^T + (I_c + m_c e_c^2 + I_p +
    m_p (L - e_p)^2) / L^2 P] v_A.
    """
    body = hexapod.moving_body
    R = rpy_matrix(pose[3:])
    rho = R @ body.com
    m = body.mass
    S = skew(rho)
    M = np.zeros((6, 6))
    M[:3, :3] = m * np.eye(3)
    M[:3, 3:] = -m * S
    M[3:, :3] = m * S
    M[3:, 3:] = R @ body.inertia @ R.T - m * S @ S
    legs = hexapod.legs
    if legs is None:
        return M
    for i in range(6):
        r = R @ hexapod.platform_joints[i]
        l = pose[:3] + r - hexapod.base_joints[i]
        L = np.linalg.norm(l)
        u = l / L
        P = np.eye(3) - np.outer(u, u)
        rot = legs.cylinder_inertia[i] + legs.cylinder_mass[i] * legs.cylinder_com[i] ** 2 + legs.piston_inertia[i] \
            + legs.piston_mass[i] * (L - legs.piston_com[i]) ** 2
        Lam = legs.piston_mass[i] * np.outer(u, u) + rot / L**2 * P
        T = np.hstack([np.eye(3), -skew(r)])  # v_A = T (v, w)
        M += T.T @ Lam @ T
    return M


@pytest.mark.parametrize("seed", range(4))
def test_mass_matrix_is_the_kinetic_energy_and_the_inverse_dynamics(seed):
    rng = np.random.default_rng(200 + seed)
    hexapod = random_hexapod(rng)
    pose = random_pose(rng, hexapod)
    M = hexadyn.dynamics.modes.mass_matrix(hexapod, pose)
    np.testing.assert_allclose(M, energy_mass_matrix(hexapod, pose), rtol=1e-11, atol=1e-12 * np.abs(M).max())
    # M a = J^T F for any acceleration at rest without gravity (the inverse dynamics' forces)
    accel = rng.normal(size=6)
    result = hexadyn.inverse_dynamics(hexapod, Motion(time=[0.0], pose=[pose], pose_rate=[np.zeros(6)],
                                                      pose_accel=[accel]), gravity=0.0)
    twist_accel = np.concatenate([accel[:3], rpy_matrix(pose[3:]) @ euler_rate_matrix(pose[3:]) @ accel[3:]])
    np.testing.assert_allclose(M @ twist_accel, result.jacobian[0].T @ result.leg_forces[0], rtol=1e-10,
                               atol=1e-12 * np.abs(M).max())


def test_leg_inertia_lowers_frequencies_as_computed_independently():
    rng = np.random.default_rng(11)
    light = RigidBody(mass=1.5, com=[0, 0, 0.02], inertia=np.diag([0.012, 0.012, 0.02]))
    base = random_hexapod(rng, legs=False, payload=False)
    base = hexapod_with(base, platform=light)
    legs = LegModel(cylinder_mass=1.2, cylinder_com=0.12, cylinder_inertia=4e-3, piston_mass=0.6,
                    piston_com=0.1, piston_inertia=2e-3)
    heavy_legs = base.with_legs(legs)
    pose = random_pose(rng, base)
    bare = modes(base, pose, gravity=0.0)
    with_legs = modes(heavy_legs, pose, gravity=0.0)
    # same stiffness (no gravity: the legs' weight does not enter), more inertia
    np.testing.assert_allclose(with_legs.stiffness_matrix, bare.stiffness_matrix, rtol=1e-12)
    lam = eigh(bare.stiffness_matrix, energy_mass_matrix(heavy_legs, pose), eigvals_only=True)
    np.testing.assert_allclose(with_legs.frequencies, np.sqrt(lam) / (2 * np.pi), rtol=1e-9)
    drop = 1 - with_legs.frequencies / bare.frequencies
    assert np.all(drop > 0.05), drop  # noticeable on a light platform
    lam0 = eigh(bare.stiffness_matrix, energy_mass_matrix(base, pose), eigvals_only=True)
    np.testing.assert_allclose(bare.frequencies, np.sqrt(lam0) / (2 * np.pi), rtol=1e-9)


def hexapod_with(hexapod, **fields):
    import dataclasses

    return dataclasses.replace(hexapod, **fields)


def test_six_vertical_springs_frequencies():
    k, R, L, m = 2e5, 0.3, 0.5, 40.0
    hexapod = vertical_springs(k, R, L, m, 0.0)
    res = modes(hexapod, hexapod.neutral_pose, gravity=0.0)
    I = 0.3  # platform inertia about x and y
    f_z, f_tilt = np.sqrt(6 * k / m) / (2 * np.pi), np.sqrt(3 * k * R**2 / I) / (2 * np.pi)
    np.testing.assert_allclose(np.sort(res.frequencies[3:]), np.sort([f_z, f_tilt, f_tilt]), rtol=1e-7)
    assert np.all(res.frequencies[:3] < 1e-3 * f_z)  # sideways and yaw: (almost) no stiffness
    iz = int(np.argmin(np.abs(res.frequencies - f_z)))
    assert res.labels[iz] == "z translation"
    # with gravity the legs' preload makes sideways and yaw unstable: NaN frequencies
    res_g = modes(hexapod, hexapod.neutral_pose)
    assert np.all(np.isnan(res_g.frequencies[:3])) and np.all(res_g.eigenvalues[:3] < 0)
    np.testing.assert_allclose(res_g.frequencies[3:], res.frequencies[3:], rtol=1e-3)


def test_oil_column_frequency_of_a_platform_on_six_vertical_cylinders():
    cyl = HydraulicCylinder(bore=0.032, rod=0.018, bulk_modulus=1.4e9, dead_volume=(3e-5, 2e-5))
    hexapod = vertical_springs(0, 0.3, 0.5, 120.0, 0.0, actuator=Actuator(hydraulic=cyl))
    A_cap, A_rod = np.pi * 0.032**2 / 4, np.pi * (0.032**2 - 0.018**2) / 4
    k = 1.4e9 * (A_cap**2 / (3e-5 + A_cap * 0.1) + A_rod**2 / (2e-5 + A_rod * 0.1))  # mid-stroke
    res = modes(hexapod, hexapod.neutral_pose, gravity=0.0)
    f_z = np.sqrt(6 * k / 120.0) / (2 * np.pi)  # 132.4 Hz
    iz = int(np.argmin(np.abs(res.frequencies - f_z)))
    assert res.frequencies[iz] == pytest.approx(f_z, rel=1e-7)
    assert res.labels[iz] == "z translation"


def test_result_shapes_normalisation_damping_and_table():
    rng = np.random.default_rng(5)
    hexapod = random_hexapod(rng)
    poses = np.array([random_pose(rng, hexapod) for _ in range(3)])
    res = modes(hexapod, poses)
    assert res.frequencies.shape == (3, 6) and res.shapes.shape == (3, 6, 6) and len(res.labels) == 3
    assert np.all(np.diff(res.frequencies, axis=1) >= 0)
    for n in range(3):
        phi, M, K = res.shapes[n], res.mass_matrix[n], res.stiffness_matrix[n]
        np.testing.assert_allclose(phi.T @ M @ phi, np.eye(6), atol=1e-10)
        np.testing.assert_allclose(phi.T @ K @ phi, np.diag((2 * np.pi * res.frequencies[n]) ** 2), rtol=1e-9,
                                   atol=1e-9 * np.abs(K).max())
        C = res.damping_matrix[n]
        np.testing.assert_allclose(res.damping_ratios[n], np.diag(phi.T @ C @ phi) / (4 * np.pi * res.frequencies[n]))
    one = modes(hexapod, poses[1])
    np.testing.assert_allclose(one.frequencies, res.frequencies[1], rtol=1e-12)
    assert one.labels == res.labels[1] and isinstance(one.lowest_frequency, float)
    df = res.to_dataframe()
    assert len(df) == 18 and list(df.columns[:5]) == ["pose_index", "mode", "frequency_Hz", "damping_ratio", "label"]
    assert all(isinstance(lab, str) and lab for lab in df["label"])


def test_identical_legs_damping_ratio_is_exact():
    # identical legs, no gravity: C = (c / k) K, so zeta_j = c omega_j / (2 k) exactly
    rng = np.random.default_rng(6)
    hexapod = random_hexapod(rng).with_actuator(Actuator(stiffness=1e6, damping=300.0))
    res = modes(hexapod, hexapod.neutral_pose, gravity=0.0)
    np.testing.assert_allclose(res.damping_ratios, 300.0 * 2 * np.pi * res.frequencies / 2e6, rtol=1e-10)


def test_modes_need_leg_stiffness():
    rng = np.random.default_rng(8)
    hexapod = random_hexapod(rng).with_actuator(Actuator(damping=10.0))
    with pytest.raises(ModelError, match="modes need leg stiffness"):
        modes(hexapod, hexapod.neutral_pose)


def test_follower_loads_give_the_general_eigenproblem():
    from hexadyn import ExternalLoad

    rng = np.random.default_rng(9)
    hexapod = random_hexapod(rng).with_actuator(Actuator(stiffness=rng.uniform(2e3, 5e3, 6)))
    loads = [ExternalLoad(force=[30.0, -20.0, -60.0], moment=[2.0, 1.0, -3.0], point=[0.05, 0.02, 0.1], frame="platform")]
    res = modes(hexapod, hexapod.neutral_pose, loads=loads)
    K, M = res.stiffness_matrix, res.mass_matrix
    assert np.max(np.abs(K - K.T)) > 1e-6 * np.max(np.abs(K))
    lam = np.sort(np.linalg.eigvals(np.linalg.solve(M, K)).real)
    np.testing.assert_allclose(res.eigenvalues, lam, rtol=1e-9)
    # the shapes are the eigenvectors: K phi = lam M phi, mass-normalised
    phi = res.shapes
    np.testing.assert_allclose(K @ phi, M @ phi * res.eigenvalues, rtol=1e-7, atol=1e-7 * np.abs(K @ phi).max())
    np.testing.assert_allclose(np.diag(phi.T @ M @ phi), 1.0, rtol=1e-12)
