"""Benchmark: batched inverse dynamics vs single-pose calls vs a per-pose Python loop.

Run:  python benchmarks/bench_inverse_dynamics.py [--quick]

Prints poses per second for N = 1e5 and 1e6, the single-pose latency, and ratios against
baselines measured in the same run (this machine is shared and noisy; compare ratios, not
absolute times):
  * ``loop``: a plain Python loop calling hexadyn once per pose (``leg_forces``);
  * ``numpy loop``: a plain per-pose numpy implementation of the same Newton-Euler equations
    (what one writes without a batched kernel), for scale;
  * ``numpy-solve``: numpy's batched ``np.linalg.solve`` of N 6x6 systems, the cost of the
    linear algebra alone with no kinematics, as a machine-speed yardstick.
Single-threaded: numba kernels are serial and BLAS is not used on the hot path.
"""

from __future__ import annotations

import argparse

import numpy as np
from _timing import best_of

import hexadyn
from hexadyn import ExternalLoad, LegModel, Motion, RigidBody, inverse_dynamics, leg_forces
from hexadyn.kinematics.rotation import body_angular_acceleration, body_angular_velocity, rpy_matrix


def random_motion(hexapod, n: int, rng) -> Motion:
    off = np.concatenate([rng.uniform(-0.04, 0.04, (n, 3)), rng.uniform(-0.2, 0.2, (n, 3))], axis=1)
    return Motion(np.arange(n) * 1e-3, hexapod.neutral_pose + off, rng.normal(0, 0.5, (n, 6)), rng.normal(0, 5, (n, 6)))


def numpy_per_pose(hexapod, q, qd, qdd, g=9.80665):
    """Textbook per-pose Newton-Euler with numpy (no payload COM shortcuts, no batching)."""
    body = hexapod.moving_body
    R = rpy_matrix(q[3:])
    w = R @ body_angular_velocity(q[3:], qd[3:])
    al = R @ body_angular_acceleration(q[3:], qd[3:], qdd[3:])
    rho = R @ body.com
    a_c = qdd[:3] + np.cross(al, rho) + np.cross(w, np.cross(w, rho))
    I = R @ body.inertia @ R.T
    f = body.mass * (a_c - np.array([0.0, 0.0, -g]))
    n = I @ al + np.cross(w, I @ w) + np.cross(rho, f)
    r = hexapod.platform_joints @ R.T
    l = q[:3] + r - hexapod.base_joints
    u = l / np.linalg.norm(l, axis=1)[:, None]
    return np.linalg.solve(np.vstack([u.T, np.cross(r, u).T]), np.concatenate([f, n]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="smaller sizes (smoke run)")
    args = parser.parse_args()
    sizes = (10_000, 100_000) if args.quick else (100_000, 1_000_000)
    rng = np.random.default_rng(0)
    hexapod = hexadyn.presets.tanaka2015().with_payload(RigidBody(2.0, [0.02, -0.01, 0.05], np.diag([0.01, 0.012, 0.015])))
    load = [ExternalLoad(force=[5.0, 0.0, -20.0], point=[0.1, 0.0, 0.05])]

    # warm-up: compile / load the cached kernels
    inverse_dynamics(hexapod, random_motion(hexapod, 10, rng), loads=load)

    print(f"hexadyn {hexadyn.__version__} inverse dynamics benchmark (massless legs, payload, one external load)")
    print(f"{'case':<38}{'N':>10}{'time [s]':>12}{'poses/s':>14}")
    rates = {}
    for n in sizes:
        motion = random_motion(hexapod, n, rng)
        t = best_of(lambda: inverse_dynamics(hexapod, motion, loads=load), 3)
        rates[n] = n / t
        print(f"{'batched inverse_dynamics':<38}{n:>10}{t:>12.4f}{n / t:>14,.0f}")
        A = np.linalg.qr(rng.normal(size=(n, 6, 6)))[0] + 2 * np.eye(6)
        b = rng.normal(size=(n, 6, 1))
        ts = best_of(lambda: np.linalg.solve(A, b), 3)
        print(f"{'  baseline: numpy batched solve only':<38}{n:>10}{ts:>12.4f}{n / ts:>14,.0f}   ratio hexadyn/solve = {ts / t:.2f}")
        del A, b

    # leg inertia: the same poses with cylinders and pistons of mass
    legs = hexapod.with_legs(LegModel(cylinder_mass=1.5, cylinder_com=0.06, cylinder_inertia=3e-3,
                                      piston_mass=0.7, piston_com=0.08, piston_inertia=1.5e-3))
    n = sizes[-1]
    motion = random_motion(hexapod, n, rng)
    t_bare = best_of(lambda: inverse_dynamics(hexapod, motion, loads=load), 3)
    t_legs = best_of(lambda: inverse_dynamics(legs, motion, loads=load), 3)
    print(f"{'batched, massless legs':<38}{n:>10}{t_bare:>12.4f}{n / t_bare:>14,.0f}")
    print(f"{'batched, legs with inertia':<38}{n:>10}{t_legs:>12.4f}{n / t_legs:>14,.0f}   cost ratio legs/massless = {t_legs / t_bare:.2f}")
    del motion

    # single pose: the feed-forward call, and the full result for one sample
    m1 = random_motion(hexapod, 1, rng)
    q, qd, qdd = m1.pose[0].copy(), m1.pose_rate[0].copy(), m1.pose_accel[0].copy()
    reps = 2000
    t_ff = best_of(lambda: [leg_forces(hexapod, q, qd, qdd, loads=load) for _ in range(reps)], 5) / reps
    t_full = best_of(lambda: [inverse_dynamics(hexapod, m1, loads=load) for _ in range(reps)], 5) / reps
    print(f"single pose, leg_forces(...)            latency {t_ff * 1e6:8.1f} us")
    print(f"single pose, inverse_dynamics(motion)   latency {t_full * 1e6:8.1f} us")

    # plain per-pose Python loop over the same kind of poses
    n_loop = 2000
    motion = random_motion(hexapod, n_loop, rng)
    t_loop = best_of(lambda: [leg_forces(hexapod, motion.pose[i], motion.pose_rate[i], motion.pose_accel[i], loads=load) for i in range(n_loop)], 3)
    loop_rate = n_loop / t_loop
    print(f"{'per-pose Python loop (leg_forces)':<38}{n_loop:>10}{t_loop:>12.4f}{loop_rate:>14,.0f}")
    t_np = best_of(lambda: [numpy_per_pose(hexapod, motion.pose[i], motion.pose_rate[i], motion.pose_accel[i]) for i in range(n_loop)], 3)
    np_rate = n_loop / t_np
    print(f"{'per-pose numpy loop (textbook code)':<38}{n_loop:>10}{t_np:>12.4f}{np_rate:>14,.0f}")
    for n, r in rates.items():
        print(f"ratio batched/loop at N = {n:>9,}: {r / loop_rate:6.0f}x  (vs numpy loop: {r / np_rate:6.0f}x)")


if __name__ == "__main__":
    main()
