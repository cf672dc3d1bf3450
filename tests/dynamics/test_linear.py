"""linearize: finite differences of forward_dynamics' right-hand side, small-amplitude step
responses against the nonlinear simulation, free vibration along each mode shape."""

import sys

import numpy as np
import pytest
from scipy.linalg import expm
from scipy.spatial.transform import Rotation

import hexadyn
from hexadyn import Actuator, linearize, modes
from hexadyn.dynamics import forward as fd
from hexadyn.dynamics._platform_kernels import _legs_state
from hexadyn.kinematics.rotation import rpy_matrix
from modal_cases import displaced, random_hexapod, random_loads, random_pose

G0 = 9.80665


def twist_accel(hexapod, pose0, xi, twist, *, dF=np.zeros(6), s=np.zeros(6), sdot=np.zeros(6), loads=(), gravity=G0):
    """forward_dynamics' own right-hand side, legs as springs about the holding forces."""
    g = hexadyn.dynamics.inverse.gravity_vector(gravity)
    model = fd._Model(hexapod, fd._timed(loads), g)
    pose = displaced(pose0, xi)
    y = np.concatenate([pose[:3], fd.rotation_to_quaternion(rpy_matrix(pose[3:])), twist])
    _legs_state(y, model.a, model.b, model.R, model.L, model.Ld, model.J)
    L0 = hexadyn.leg_lengths(hexapod, pose0)
    k = hexapod.actuator.leg_stiffness(L0, hexapod.leg_limits)
    c = hexapod.actuator.leg_damping
    F_hold = hexadyn.leg_forces(hexapod, pose0, loads=loads, gravity=gravity)
    F = F_hold - k * (model.L - L0 - s) - c * (model.Ld - sdot) + dF
    ydot = np.empty(13)
    model.accel(y, F, np.ones(len(loads), dtype=bool), ydot)
    return ydot[7:]


def fd_columns(fun, n, step):
    cols = []
    for j in range(n):
        e = np.zeros(n)
        e[j] = step
        cols.append((fun(e) - fun(-e)) / (2 * step))
    return np.column_stack(cols)


@pytest.mark.parametrize("seed", range(3))
def test_equals_finite_difference_linearisation_of_forward_dynamics(seed):
    rng = np.random.default_rng(300 + seed)
    hexapod = random_hexapod(rng, legs=seed != 1)
    pose = random_pose(rng, hexapod)
    loads = random_loads(rng)
    lin = linearize(hexapod, pose, inputs=("leg_forces", "base_motion"), outputs=("pose", "leg_lengths"), loads=loads)
    z = np.zeros(6)
    kw = dict(loads=loads)
    A_xi = fd_columns(lambda e: twist_accel(hexapod, pose, e, z, **kw), 6, 1e-6)
    A_v = fd_columns(lambda e: twist_accel(hexapod, pose, z, e, **kw), 6, 1e-4)
    B_F = fd_columns(lambda e: twist_accel(hexapod, pose, z, z, dF=e, **kw), 6, 1.0)
    B_s = fd_columns(lambda e: twist_accel(hexapod, pose, z, z, s=e, **kw), 6, 1e-6)
    B_sd = fd_columns(lambda e: twist_accel(hexapod, pose, z, z, sdot=e, **kw), 6, 1e-4)
    A = lin.A

    def close(a, b, tol):
        assert np.max(np.abs(a - b)) <= tol * np.max(np.abs(b)), np.max(np.abs(a - b)) / np.max(np.abs(b))

    np.testing.assert_array_equal(A[:6], np.hstack([np.zeros((6, 6)), np.eye(6)]))
    close(A[6:, :6], A_xi, 1e-6)
    close(A[6:, 6:], A_v, 1e-6)
    close(lin.B[6:, :6], B_F, 1e-8)
    # base motion: x2 = xi' - B_sd s absorbs the s' term
    close(lin.B[:6, 6:], B_sd, 1e-6)
    close(lin.B[6:, 6:], B_s + A[6:, 6:] @ B_sd, 1e-6)
    # outputs: the pose (Euler angles) and the leg lengths of the displaced pose
    C_pose = fd_columns(lambda e: displaced(pose, e) - pose, 6, 1e-6)
    close(lin.C[:6, :6], C_pose, 1e-8)
    C_len = fd_columns(lambda e: hexadyn.leg_lengths(hexapod, displaced(pose, e)), 6, 1e-6)
    close(lin.C[6:, :6], C_len, 1e-8)
    np.testing.assert_array_equal(lin.D[6:, 6:], -np.eye(6))
    assert lin.state_names[6] == "vx_shifted_m_per_s" and lin.input_names[6] == "base_1_m"
    assert lin.output_names[:6] == ("x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad")


def step_response(lin, u, t):
    """Exact response of the linear model to the constant input u from rest."""
    n = lin.A.shape[0]
    aug = np.zeros((n + 1, n + 1))
    aug[:n, :n] = lin.A
    aug[:n, n] = lin.B @ u
    x = np.array([expm(aug * tk)[:n, n] for tk in t])
    return x @ lin.C.T + lin.D @ u


def soft_hexapod(rng, legs=False):
    hexapod = random_hexapod(rng, legs=legs)
    return hexapod.with_actuator(Actuator(stiffness=rng.uniform(1.5e4, 3e4, 6), damping=rng.uniform(5, 20, 6)))


@pytest.mark.parametrize("legs", [False, True])
def test_small_step_response_matches_the_nonlinear_simulation(legs):
    rng = np.random.default_rng(41 if legs else 40)
    hexapod = soft_hexapod(rng, legs)
    pose = random_pose(rng, hexapod)
    lin = linearize(hexapod, pose, outputs=("pose", "leg_lengths"))
    lin_nogeo = linearize(hexapod, pose, outputs=("pose", "leg_lengths"), geometric=False)
    k, c, F_hold = lin.leg_stiffness, lin.leg_damping, lin.holding_forces
    L0 = hexadyn.leg_lengths(hexapod, pose)
    dF = rng.normal(size=6) * 0.5  # N: displacements of some 10 um
    sim = hexadyn.forward_dynamics(hexapod, lambda t, st: F_hold - k * (st.leg_lengths - L0) - c * st.leg_velocities + dF,
                                   initial_pose=pose, t_span=(0.0, 0.25), sample_rate=200.0, rtol=1e-11, atol=1e-13)
    assert sim.completed
    y_nl = np.hstack([sim.pose - pose, sim.leg_lengths - L0])
    y_lin = step_response(lin, dF, sim.time)
    err = np.max(np.abs(y_lin - y_nl)) / np.max(np.abs(y_nl))
    assert err < 2e-3, err
    err_nogeo = np.max(np.abs(step_response(lin_nogeo, dF, sim.time) - y_nl)) / np.max(np.abs(y_nl))
    assert err_nogeo > 5 * err  # the geometric term is needed to match


def test_base_motion_response_matches_the_nonlinear_simulation():
    rng = np.random.default_rng(42)
    hexapod = soft_hexapod(rng)
    pose = random_pose(rng, hexapod)
    lin = linearize(hexapod, pose, inputs="base_motion", outputs=("pose", "twist", "leg_lengths"))
    k, c, F_hold = lin.leg_stiffness, lin.leg_damping, lin.holding_forces
    L0 = hexadyn.leg_lengths(hexapod, pose)
    s0, T = rng.normal(size=6) * 2e-5, 0.05

    def s(t):
        return s0 * (0.5 - 0.5 * np.cos(np.pi * min(t, T) / T))

    def sdot(t):
        return s0 * 0.5 * np.pi / T * np.sin(np.pi * t / T) if t < T else 0.0 * s0

    sim = hexadyn.forward_dynamics(
        hexapod, lambda t, st: F_hold - k * (st.leg_lengths - L0 - s(t)) - c * (st.leg_velocities - sdot(t)),
        initial_pose=pose, t_span=(0.0, 0.2), sample_rate=2000.0, rtol=1e-11, atol=1e-13)
    from scipy.signal import lsim

    u = np.array([s(t) for t in sim.time])
    _, y_lin, _ = lsim((lin.A, lin.B, lin.C, lin.D), u, sim.time)
    y_nl = np.hstack([sim.pose - pose, sim.twist, sim.leg_lengths - L0 - u])
    scale = np.max(np.abs(y_nl), axis=0)
    for part, sl in (("pose", slice(0, 6)), ("twist", slice(6, 12)), ("leg lengths", slice(12, 18))):
        err = np.max(np.abs(y_lin[:, sl] - y_nl[:, sl])) / np.max(scale[sl])
        assert err < 3e-3, (part, err)


def test_free_vibration_along_each_mode_shape():
    rng = np.random.default_rng(43)
    hexapod = soft_hexapod(rng).with_actuator(Actuator(stiffness=rng.uniform(1.5e4, 3e4, 6)))  # undamped
    pose = random_pose(rng, hexapod)
    res = modes(hexapod, pose)
    k, L0 = hexapod.actuator.leg_stiffness(hexadyn.leg_lengths(hexapod, pose)), hexadyn.leg_lengths(hexapod, pose)
    F_hold = hexadyn.leg_forces(hexapod, pose)
    T, rate = 2.0, 400.0
    R0 = rpy_matrix(pose[3:])
    Phi, M = res.shapes, res.mass_matrix
    for j in range(6):
        start = displaced(pose, 1e-4 * Phi[:, j])
        sim = hexadyn.forward_dynamics(hexapod, lambda t, st: F_hold - k * (st.leg_lengths - L0), initial_pose=start,
                                       t_span=(0.0, T), sample_rate=rate, rtol=1e-10, atol=1e-12)
        xi = np.hstack([sim.pose[:, :3] - pose[:3], Rotation.from_matrix(sim.rotation @ R0.T).as_rotvec()])
        eta = xi @ (M @ Phi)  # modal coordinates
        spec = np.abs(np.fft.rfft(eta[:-1] * np.hanning(eta.shape[0] - 1)[:, None], axis=0))
        freqs = np.fft.rfftfreq(eta.shape[0] - 1, 1 / rate)
        peak = freqs[np.argmax(spec[1:, j]) + 1]
        assert abs(peak - res.frequencies[j]) <= 1 / T, (j, peak, res.frequencies[j])
        others = np.delete(np.max(np.abs(eta), axis=0), j)
        assert np.all(others < 1e-3 * np.max(np.abs(eta[:, j]))), (j, others)


def test_poles_damping_and_frequency_response():
    rng = np.random.default_rng(44)
    hexapod = random_hexapod(rng).with_actuator(Actuator(stiffness=1e6, damping=400.0))
    pose = hexapod.neutral_pose
    lin = linearize(hexapod, pose, gravity=0.0, outputs="pose")
    res = modes(hexapod, pose, gravity=0.0)
    # identical legs: proportional damping, so the poles are -zeta w +- j w sqrt(1 - zeta^2)
    w, z = 2 * np.pi * res.frequencies, res.damping_ratios
    expected = np.concatenate([-z * w + 1j * w * np.sqrt(1 - z**2), -z * w - 1j * w * np.sqrt(1 - z**2)])
    got = lin.poles
    np.testing.assert_allclose(np.sort_complex(got), np.sort_complex(expected), rtol=1e-9)
    # static gain: K xi = J^T dF
    H0 = lin.frequency_response(0.0)[0]
    J = hexadyn.jacobian(hexapod, pose)
    xi = np.linalg.solve(res.stiffness_matrix, J.T)
    np.testing.assert_allclose(H0, lin.C[:, :6] @ xi, rtol=1e-9, atol=1e-15)


def test_free_platform_without_stiffness_and_errors():
    rng = np.random.default_rng(45)
    hexapod = random_hexapod(rng).with_actuator(None)
    lin = linearize(hexapod, hexapod.neutral_pose, gravity=0.0, outputs="twist")
    np.testing.assert_array_equal(lin.A[6:], 0.0)  # no stiffness, no damping, no preload
    M = hexadyn.dynamics.modes.mass_matrix(hexapod, hexapod.neutral_pose)
    np.testing.assert_allclose(lin.B[6:], np.linalg.solve(M, hexadyn.jacobian(hexapod, hexapod.neutral_pose).T))
    with pytest.raises(ValueError, match="inputs: unknown 'torques'"):
        linearize(hexapod, hexapod.neutral_pose, inputs="torques")
    with pytest.raises(ValueError, match="leg_velocities"):
        linearize(hexapod, hexapod.neutral_pose, inputs="base_motion", outputs="leg_velocities")


def test_to_statespace_error_without_python_control(monkeypatch):
    rng = np.random.default_rng(46)
    hexapod = random_hexapod(rng)
    lin = linearize(hexapod, hexapod.neutral_pose)
    monkeypatch.setitem(sys.modules, "control", None)
    with pytest.raises(ImportError, match=r"pip install \"hexadyn\[control\]\""):
        lin.to_statespace()


def test_to_statespace():
    import control  # in the test extra: a missing python-control fails here, it is not skipped
    rng = np.random.default_rng(47)
    hexapod = random_hexapod(rng)
    lin = linearize(hexapod, hexapod.neutral_pose)
    sys_ = lin.to_statespace()
    assert isinstance(sys_, control.StateSpace)
    np.testing.assert_array_equal(sys_.A, lin.A)
