"""Streaming composes with dask: ``dask.array.map_blocks`` over row-chunked poses on a LocalCluster.

The samples are independent, so each block of poses is one call of the streaming path; the
blocks gathered equal the one-shot result (same ``outputs``) bit for bit.  The dask extra
(``pip install "hexadyn[dask]"``) is part of ``[test]``, which tools/setup_test_env.py
installs; without it these tests skip, except in CI (``CI`` set), where they must run.
"""

import os

import numpy as np
import pytest

from conftest import random_poses
from hexadyn import Motion, SingularPoseError, inverse_dynamics, inverse_dynamics_chunks

if os.environ.get("CI"):  # CI installs [test]: a missing dask is a broken set-up, not a skip
    import dask.array as da
    import distributed
else:
    da = pytest.importorskip("dask.array", reason='the dask extra is not installed: pip install "hexadyn[dask]"')
    distributed = pytest.importorskip("distributed", reason='the dask extra is not installed: pip install "hexadyn[dask]"')


def _forces_of_block(time, pose, rate, accel, *, hexapod, **options):
    """Leg forces (n, 6) [N] of one block of samples: time (n, 1) [s], pose/rate/accel (n, 6)."""
    motion = Motion(time[:, 0], pose, rate, accel)
    (result,) = inverse_dynamics_chunks(hexapod, [motion], outputs=("leg_forces",), **options)
    return result.leg_forces


def _dask_forces(hexapod, motion, rows, **options):
    arrays = [da.from_array(np.asarray(a), chunks=(rows, -1))
              for a in (motion.time[:, None], motion.pose, motion.pose_rate, motion.pose_accel)]
    return da.map_blocks(_forces_of_block, *arrays, hexapod=hexapod, dtype=float,
                         chunks=(arrays[1].chunks[0], (6,)), **options)


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster, distributed.Client(cluster) as c:
        yield c


def _motion(hexapod, rng, n):
    return Motion(np.arange(n) * 1e-3, random_poses(rng, hexapod, n), rng.normal(size=(n, 6)), rng.normal(size=(n, 6)))


def test_map_blocks_on_a_local_cluster_equals_the_one_shot_result_bit_for_bit(client, tanaka, rng):
    motion = _motion(tanaka, rng, 5000)
    forces = _dask_forces(tanaka, motion, 700, gravity=[0.0, -1.0, -9.7])
    assert forces.numblocks == (8, 1)
    gathered = client.compute(forces).result()
    whole = inverse_dynamics(tanaka, motion, gravity=[0.0, -1.0, -9.7], outputs=("leg_forces",)).leg_forces
    np.testing.assert_array_equal(gathered, whole)
    full = inverse_dynamics(tanaka, motion, gravity=[0.0, -1.0, -9.7]).leg_forces  # the full path: LU vs Gauss-Jordan
    np.testing.assert_allclose(gathered, full, rtol=1e-12, atol=1e-12 * np.abs(full).max())
    # reductions stay in dask: the peak force per leg without gathering the samples
    np.testing.assert_array_equal(client.compute(abs(forces).max(axis=0)).result(), np.abs(whole).max(axis=0))


def test_a_singular_block_raises_the_hexadyn_error_through_dask(client, tanaka, rng):
    motion = _motion(tanaka, rng, 300)
    pose = motion.pose.copy()
    pose[250] = tanaka.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]
    singular = Motion(motion.time, pose, motion.pose_rate, motion.pose_accel)
    with pytest.raises(SingularPoseError, match=r"^sample 50 \(t = 0.25 s\)"):  # counted in its block
        client.compute(_dask_forces(tanaka, singular, 100)).result()
