"""Benchmark: design.feasible, the lean path (stroke and joint angles) against the full kernel.

Run:  python benchmarks/bench_feasibility.py [--quick]

Both in one run, best of several repeats (the machine is shared: compare the ratios), and
wall as well as CPU time: ``full kernel`` is ``_kernels.feasibility_batch`` (what
``design.feasible`` ran for every call before issue 13) with the same post-processing; the
lean path must give the same codes (checked here too).  Issue 13 target: >= 20 M poses/s/core.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from _timing import best_of

import hexadyn
from hexadyn import ActuatorLimits, _kernels, design
from hexadyn.design.feasibility import stroke_bounds


def full_kernel(h, q, limits, joints):
    """design.feasible's arrays as computed before issue 13 (no clearance, no condition)."""
    lmin, lmax = stroke_bounds(h, limits)
    bc, pc = joints.cosines()
    n = q.shape[0]
    code, leg = np.empty(n, np.int8), np.empty(n, np.int8)
    _kernels.feasibility_batch(q, h.platform_joints, h.base_joints, lmin, lmax, joints.base_axes, bc,
                               joints.platform_axes, pc, 0.0, code, leg)
    code = code.astype(np.int64)
    leg = leg.astype(np.int64)
    other = np.where(code == 5, leg % 8 + 1, 0)
    leg = np.where(code == 5, leg // 8 + 1, np.where(code > 0, leg + 1, 0))
    return code == 0, code, leg, other


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    n = 200_000 if args.quick else 2_000_000
    reps = 3 if args.quick else 7
    rng = np.random.default_rng(0)
    h = hexadyn.presets.tanaka2015()
    limits = ActuatorLimits(stroke=(0.15, 0.26), speed=0.3, force=300.0)
    joints = design.JointLimits(base_max_angle=np.deg2rad(60), platform_max_angle=np.deg2rad(60))
    q = h.neutral_pose + np.concatenate([rng.uniform(-0.05, 0.05, (n, 3)), rng.uniform(-0.15, 0.15, (n, 3))], axis=1)
    print(f"hexadyn {hexadyn.__version__}: design.feasible, {n:.0e} poses, one thread, best of {reps}")
    print(f"{'case':<40}{'wall [s]':>10}{'M/s wall':>10}{'M/s cpu':>10}{'vs full':>9}")
    for name, jl in (("stroke", design.JointLimits()), ("stroke + joint angles", joints)):
        full = full_kernel(h, q[:1000], limits, jl), design.feasible(h, q[:1000], limits, joints=jl)  # warm up
        ref = full_kernel(h, q, limits, jl)
        res = design.feasible(h, q, limits, joints=jl)
        for a, b in zip(ref, (res.ok, res.code, res.leg, res.other_leg)):
            assert np.array_equal(a, b), "the lean path's codes differ"
        t_full = best_of(lambda: full_kernel(h, q, limits, jl), reps)
        c_full = best_of(lambda: full_kernel(h, q, limits, jl), reps, time.process_time)
        t_lean = best_of(lambda: design.feasible(h, q, limits, joints=jl), reps)
        c_lean = best_of(lambda: design.feasible(h, q, limits, joints=jl), reps, time.process_time)
        for label, t, c in ((f"{name}: full kernel (before)", t_full, c_full), (f"{name}: design.feasible", t_lean, c_lean)):
            print(f"{label:<40}{t:>10.4f}{n / t / 1e6:>10.2f}{n / c / 1e6:>10.2f}{t_full / t:>8.2f}x")
        print(f"  feasible fraction {res.ok.mean():.3f}; codes {np.bincount(res.code, minlength=5)[:5].tolist()}")


if __name__ == "__main__":
    main()
