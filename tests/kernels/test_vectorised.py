"""The numpy twins (hexadyn._kernels.vectorised) against the numba kernels they translate.

The twins are written in the kernels' order of operations with the same pivoting, so they
are held to the kernels' results bit for bit (the forces also to the issue's 1e-12), on
random 6-6 geometries, payloads, loads, gravity vectors, both input forms, exactly singular
Jacobians and every plausibility verdict.
"""

from __future__ import annotations

import threading

import numpy as np
import pytest

from conftest import random_hexapod, random_rotation
from hexadyn import ExternalLoad, Motion, Sinusoid, _kernels, inverse_dynamics, presets
from hexadyn._kernels import dynamics, geometry, plausibility, singular, vectorised
from hexadyn.kinematics.inverse import _PAIRS, _CROSSING_MARGIN, _plausible_data, kinematics_arrays
from hexadyn.model.loads import stack_loads


def _motion_arrays(rng, hexapod, n, trans=0.05, rot=0.3):
    q = hexapod.neutral_pose + np.concatenate([rng.uniform(-trans, trans, (n, 3)), rng.uniform(-rot, rot, (n, 3))], 1)
    return q, rng.normal(0, 0.5, (n, 6)), rng.normal(0, 5.0, (n, 6))


def _kinematics(module, hexapod, q, qd, qdd, euler):
    n = q.shape[0]
    out = [np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6, 6))]
    module.kinematics_batch(q, qd, qdd, euler, hexapod.platform_joints, hexapod.base_joints, *out)
    return out


def _twist_form(q, qd, qdd):
    """Position and rotation matrix (N, 12), with any twist: the kernels' other input form."""
    R = np.stack([random_rotation(np.random.default_rng(k)) for k in range(q.shape[0])])
    return np.ascontiguousarray(np.concatenate([q[:, :3], R.reshape(-1, 9)], 1)), qd, qdd


@pytest.mark.parametrize("seed", range(4))
def test_lengths_and_kinematics_are_the_kernels_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    hexapod = random_hexapod(rng)
    q, qd, qdd = _motion_arrays(rng, hexapod, 300)
    a, b = hexapod.platform_joints, hexapod.base_joints
    lengths = [np.empty((300, 6)), np.empty((300, 6))]
    geometry.lengths_batch(q, a, b, lengths[0])
    vectorised.lengths_batch(q, a, b, lengths[1])
    np.testing.assert_array_equal(lengths[1], lengths[0])
    for euler, args in ((True, (q, qd, qdd)), (False, _twist_form(q, qd, qdd))):
        for got, want in zip(_kinematics(vectorised, hexapod, *args, euler), _kinematics(geometry, hexapod, *args, euler)):
            np.testing.assert_array_equal(got, want)


def test_the_neutral_pose_checks_are_the_kernels_exactly(tanaka):
    """Hexapod checks its neutral pose with the twins: the stretch at the neutral pose of a
    compiled run must stay exactly zero."""
    for hexapod in (tanaka, random_hexapod(np.random.default_rng(3))):
        L, _, _, J = _kinematics(geometry, hexapod, hexapod.neutral_pose[None], np.zeros((1, 6)), np.zeros((1, 6)), True)
        np.testing.assert_array_equal(hexapod.neutral_jacobian, J[0])
        L0 = np.empty((1, 6))
        geometry.lengths_batch(hexapod.neutral_pose[None], hexapod.platform_joints, hexapod.base_joints, L0)
        np.testing.assert_array_equal(hexapod.neutral_leg_lengths, L0[0])


def _id(module, hexapod, q, qd, qdd, euler, loads, g, a=None):
    n = q.shape[0]
    body = hexapod.moving_body
    out = dict(L=np.empty((n, 6)), Ld=np.empty((n, 6)), Ldd=np.empty((n, 6)), J=np.empty((n, 6, 6)),
               wrench=np.empty((3, n, 6)), parts=np.empty((3, n, 6)), forces=np.empty((n, 6)), cond1=np.empty(n))
    module.inverse_dynamics_batch(q, qd, qdd, euler, hexapod.platform_joints if a is None else a, hexapod.base_joints,
                                  body.mass, body.com, body.inertia, g, *stack_loads(loads, n), np.zeros((6, 6)),
                                  False, *out.values(), np.empty((3, 0, 6, 3)))
    return out


@pytest.mark.parametrize("seed", range(4))
def test_inverse_dynamics_is_the_kernel_bit_for_bit(seed):
    rng = np.random.default_rng(100 + seed)
    hexapod = random_hexapod(rng)  # random platform body and payload: full inertia, COM off O'
    n = 250
    q, qd, qdd = _motion_arrays(rng, hexapod, n)
    g = rng.normal(0, 9.8, 3)
    loads = [ExternalLoad(force=rng.normal(0, 20, 3), moment=rng.normal(0, 2, 3), point=rng.normal(0, 0.1, 3)),
             ExternalLoad(force=rng.normal(0, 20, 3), point=rng.normal(0, 0.1, 3), frame="platform"),
             ExternalLoad(force=rng.normal(0, 20, (n, 3)), moment=rng.normal(0, 2, (n, 3)), frame="platform")]
    for euler, args in ((True, (q, qd, qdd)), (False, _twist_form(q, qd, qdd))):
        for ld in ([], loads[:2], loads):
            got = _id(vectorised, hexapod, *args, euler, ld, g)
            want = _id(dynamics, hexapod, *args, euler, ld, g)
            np.testing.assert_allclose(got["forces"], want["forces"], rtol=1e-12, atol=0)
            for key in want:
                np.testing.assert_array_equal(got[key], want[key], err_msg=key)


def test_an_exactly_singular_jacobian_gives_nan_forces_and_infinite_condition_in_both():
    """All platform joints at O': the moment columns of J are exactly zero."""
    rng = np.random.default_rng(7)
    hexapod = random_hexapod(rng)
    q, qd, qdd = _motion_arrays(rng, hexapod, 20, rot=0.0)
    got = _id(vectorised, hexapod, q, qd, qdd, True, [], np.array([0, 0, -9.8]), a=np.zeros((6, 3)))
    want = _id(dynamics, hexapod, q, qd, qdd, True, [], np.array([0, 0, -9.8]), a=np.zeros((6, 3)))
    assert np.all(np.isinf(want["cond1"])) and np.all(np.isnan(want["forces"]))
    for key in want:
        np.testing.assert_array_equal(got[key], want[key], err_msg=key)


def test_det_and_condition_number_are_the_kernels_bit_for_bit():
    rng = np.random.default_rng(11)
    hexapod = random_hexapod(rng)
    q, qd, qdd = _motion_arrays(rng, hexapod, 200, trans=0.1, rot=0.8)
    J = _kinematics(geometry, hexapod, q, qd, qdd, True)[3]
    J[5] = 0.0  # exactly singular: a zero matrix, a repeated row, a zero column
    J[6, 2] = J[6, 4]
    J[7, :, 3] = 0.0
    J[8] *= 1e-300  # tiny but regular
    J = np.ascontiguousarray(J)
    dets = [np.empty(200), np.empty(200)]
    singular.det_batch(J, dets[0])
    vectorised.det_batch(J, dets[1])
    np.testing.assert_array_equal(dets[1], dets[0])
    det_c = [(np.empty(200), np.empty(200)), (np.empty(200), np.empty(200))]
    singular.det_cond_batch(J, *det_c[0])
    vectorised.det_cond_batch(J, *det_c[1])
    for got, want in zip(det_c[1], det_c[0]):
        np.testing.assert_array_equal(got, want)
    assert np.all(np.isinf(det_c[0][1][[5, 6, 7]]))


def _codes(module, hexapod, L, J):
    data = _plausible_data(hexapod)
    n = L.shape[0]
    code, which = np.empty(n, dtype=np.int64), np.empty(n, dtype=np.int64)
    module.plausibility_batch(np.ascontiguousarray(L), np.ascontiguousarray(J), data.short, data.long, data.has_plane,
                              data.normal, data.base_height, _PAIRS[0], _PAIRS[1], data.d, data.side0, data.cross0,
                              data.inside0, data.clear0, data.valid, _CROSSING_MARGIN, code, which)
    return code, which


def test_plausibility_verdicts_are_the_kernels(tanaka):
    """Every verdict (plausible, through the base plane, legs crossed, lengths far off), on
    motions that reach each of them, and on random poses of random geometries."""
    cases = [(tanaka, Motion.sinusoidal(tanaka, {ax: Sinusoid(amp, 0.5)}, duration=4.0, sample_rate=200).pose)
             for ax, amp in (("z", 0.6), ("yaw", 2.8), ("x", 0.09), ("roll", 1.4), ("z", 3.0))]
    rng = np.random.default_rng(5)
    for _ in range(3):
        h = random_hexapod(rng)
        cases.append((h, _motion_arrays(rng, h, 400, trans=0.5, rot=1.5)[0]))
    seen = set()
    for hexapod, q in cases:
        L, _, _, J = kinematics_arrays(hexapod, np.ascontiguousarray(q))
        got, want = _codes(vectorised, hexapod, L, J), _codes(plausibility, hexapod, L, J)
        np.testing.assert_array_equal(got[0], want[0])
        np.testing.assert_array_equal(got[1], want[1])
        seen |= set(want[0].tolist())
    assert seen == {0, 1, 2, 3}, seen  # the cases reach every verdict


def test_numpy_kernels_select_the_twins_only_within_the_context():
    compiled = _kernels.det_batch
    assert compiled is singular.det_batch
    with _kernels.numpy_kernels():
        assert _kernels.det_batch is vectorised.det_batch
        assert _kernels.lengths_batch is vectorised.lengths_batch
        assert _kernels.rotation is geometry.rotation  # kernels without a twin stay compiled
        seen = []
        worker = threading.Thread(target=lambda: seen.append(_kernels.det_batch))
        worker.start()
        worker.join()
        assert seen == [singular.det_batch]  # the context is this thread's
    assert _kernels.det_batch is singular.det_batch


def test_a_whole_analysis_in_numpy_is_the_compiled_one(tanaka):
    """inverse_dynamics with its reachability check and singularity-crossing guard, in numpy."""
    motion = Motion.sinusoidal(tanaka, {"x": Sinusoid(0.05, 1.0), "yaw": Sinusoid(0.3, 0.7)}, duration=2.0,
                               sample_rate=200)
    loads = [ExternalLoad(force=(3.0, 0.0, -20.0), point=(0.02, 0.0, 0.01), frame="platform")]
    want = inverse_dynamics(tanaka.with_payload(presets.tanaka2015().platform), motion, loads=loads)
    with _kernels.numpy_kernels():
        got = inverse_dynamics(tanaka.with_payload(presets.tanaka2015().platform), motion, loads=loads)
    for key in ("leg_forces", "leg_lengths", "leg_velocities", "leg_accelerations", "condition_number",
                "leg_force_parts", "wrench_parts", "singular"):
        np.testing.assert_array_equal(getattr(got, key), getattr(want, key), err_msg=key)


def test_batches_above_max_samples_go_to_the_compiled_kernel(monkeypatch):
    """numpy's temporaries grow with the batch: a large one is handed to the kernel itself."""
    rng = np.random.default_rng(13)
    J = np.ascontiguousarray(rng.normal(size=(12, 6, 6)))
    calls = []
    compiled = singular.det_batch
    monkeypatch.setattr(singular, "det_batch", lambda *args: calls.append(len(args[0])) or compiled(*args))
    monkeypatch.setattr(vectorised, "MAX_SAMPLES", 10)
    got, want = np.empty(12), np.empty(12)
    vectorised.det_batch(J, got)
    compiled(J, want)
    assert calls == [12]
    np.testing.assert_array_equal(got, want)
    vectorised.det_batch(J[:10].copy(), got[:10])
    assert calls == [12]  # at the limit: numpy
