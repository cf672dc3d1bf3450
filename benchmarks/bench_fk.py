"""Benchmark: batched forward kinematics, solves per CPU second, against the previous kernel.

Run:  python benchmarks/bench_fk.py [--quick]

N = 20,000 random poses near the neutral pose of the tanaka2015 preset (+-30 mm, +-5 deg on
every axis), their leg lengths from ``leg_lengths``, solved from the default guess (the
neutral pose).  CPU time (``time.process_time``, best of several repeats: the machine is
shared).  Baseline, measured in the same run: the kernel as it was before issue 13
(``_fk_reference``, frozen), called the same way; its statuses, iterations and poses are
compared with today's (bit for bit).  Then the lane kernel ``_kernels.fk_lanes`` (one sample
per SIMD lane, the same iteration bit for bit; what ``forward_kinematics`` runs when not
``sequential``) against today's scalar kernel.  Also: the public ``forward_kinematics``
(validation, the exact condition-number check, Euler angles) and a sequential trajectory.
Target (issue 13): >= 1,000,000 solves/s batched.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from _timing import best_of

import _fk_reference
import hexadyn
from hexadyn import leg_lengths
from hexadyn._kernels.fk_lanes import fk_lanes_batch
from hexadyn._kernels.forward import _fk_batch
from hexadyn.kinematics.forward import forward_kinematics


def kernel_call(kernel, h, L, guess, sequential=False):
    """A no-argument call of an FK kernel on lengths L (N, 6), as forward_kinematics makes it."""
    n = L.shape[0]
    outside = np.zeros(n, dtype=np.bool_)
    out = (np.empty((n, 3)), np.empty((n, 3, 3)), np.empty(n, dtype=np.int8),
           np.empty(n, dtype=np.int64), np.empty(n), np.empty(n))
    size = h.size

    def call():
        if kernel is fk_lanes_batch:  # independent samples only (no ``sequential`` argument)
            kernel(L, guess, outside, h.platform_joints, h.base_joints, 1e-12, 50, 0.25 * size, 0.5,
                   1e-6 * size, *out)
        else:
            kernel(L, guess, sequential, outside, h.platform_joints, h.base_joints, 1e-12, 50,
                   0.25 * size, 0.5, 1e-6 * size, *out)
        return out

    return call


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    repeat = 3 if args.quick else 9
    n = 20_000
    rng = np.random.default_rng(0)
    h = hexadyn.presets.tanaka2015()
    off = np.column_stack([rng.uniform(-0.03, 0.03, (n, 3)),
                           rng.uniform(-np.deg2rad(5), np.deg2rad(5), (n, 3))])
    L = leg_lengths(h, h.neutral_pose + off)
    guess = h.neutral_pose[None].copy()
    new = kernel_call(_fk_batch, h, L, guess)
    old = kernel_call(_fk_reference._fk_batch, h, L, guess)
    lanes = kernel_call(fk_lanes_batch, h, L, guess)
    a, b = new(), old()  # compile / load the caches
    same = all(np.array_equal(x, y) for x, y in zip(a[:5], b[:5]))
    cond = np.max(np.abs(a[5] - b[5]) / b[5])
    c = [x.copy() for x in lanes()]
    lanes_same = all(np.array_equal(x, y) for x, y in zip(c, a))
    print(f"hexadyn {hexadyn.__version__} FK benchmark, N = {n}, CPU time, best of {repeat}")
    print(f"  mean {a[3].mean():.2f} iterations; statuses {np.bincount(a[2], minlength=6).tolist()}; "
          f"poses, statuses, iterations, residuals bit-identical to the previous kernel: {same}; "
          f"condition numbers to {cond:.1e} (relative)")
    print(f"  lane kernel: every output bit-identical to the scalar kernel's: {lanes_same}")
    t_old, t_new, t_lanes = np.inf, np.inf, np.inf
    for _ in range(repeat):  # alternate, so that all see the same load
        t_old = min(t_old, best_of(old, 1, clock=time.process_time))
        t_new = min(t_new, best_of(new, 1, clock=time.process_time))
        t_lanes = min(t_lanes, best_of(lanes, 1, clock=time.process_time))
    print(f"  kernel before issue 13: {n / t_old:>12,.0f} solves/s")
    print(f"  scalar kernel now:      {n / t_new:>12,.0f} solves/s  ({t_old / t_new:.2f}x)")
    print(f"  lane kernel:            {n / t_lanes:>12,.0f} solves/s  ({t_new / t_lanes:.2f}x the scalar kernel)")
    forward_kinematics(h, L[:10])
    t_pub = best_of(lambda: forward_kinematics(h, L), repeat, clock=time.process_time)
    print(f"  forward_kinematics:     {n / t_pub:>12,.0f} solves/s  (lane kernel {t_lanes / t_pub:.0%} of it; "
          f"{t_new / t_pub:.2f}x the scalar kernel alone)")
    motion = hexadyn.Motion.sinusoidal(h, {"surge": hexadyn.Sinusoid(0.03, 1.0),
                                           "yaw": hexadyn.Sinusoid(0.09, 0.5)},
                                       duration=n / 1000, sample_rate=1000)
    Lm = leg_lengths(h, motion.pose)
    seq_new = kernel_call(_fk_batch, h, Lm, guess, sequential=True)
    seq_old = kernel_call(_fk_reference._fk_batch, h, Lm, guess, sequential=True)
    seq_new(), seq_old()
    s_old = best_of(seq_old, repeat, clock=time.process_time)
    s_new = best_of(seq_new, repeat, clock=time.process_time)
    print(f"  sequential trajectory, N = {Lm.shape[0]}: {Lm.shape[0] / s_new:,.0f} solves/s "
          f"(before {Lm.shape[0] / s_old:,.0f}, {s_old / s_new:.2f}x)")
    print(f"  target >= 1,000,000 solves/s (forward_kinematics): "
          f"{'met' if n / t_pub >= 1e6 else 'NOT met'}")


if __name__ == "__main__":
    main()
