"""Benchmark: the fast path (``inverse_dynamics(..., outputs=...)``), its threads, FeedForward.

Run:  python benchmarks/bench_fast_path.py [--quick]

Everything is measured in one run, against baselines measured in the same run (the machine
is shared and noisy: each figure is the best of several repeats; compare the ratios):
  * ``today``: the full ``inverse_dynamics`` result (the default path);
  * ``numpy loop``: a plain per-pose numpy implementation of the same equations;
  * the scalar and SIMD compute bounds of this machine for this kernel, as measured for
    issue 13 (8.5 M and 77 M poses/s per core), and the kernel's own flop count per pose.
"""

from __future__ import annotations

import argparse
import os
import re
import time

import numba
import numpy as np
from _timing import best_of
from numba import njit, prange
from bench_inverse_dynamics import numpy_per_pose, random_motion

import hexadyn
from hexadyn import ExternalLoad, FeedForward, LegModel, RigidBody, inverse_dynamics, leg_forces

#: Compute bounds of this machine for the massless inverse dynamics (issue 13): scalar with
#: trig, div and sqrt counted, and with one pose per AVX-512 lane [poses/s per core].
SCALAR_BOUND = 8.5e6
SIMD_BOUND = 77e6


def kernel_flops() -> dict[str, int]:
    """Operations per pose in the generated lane kernel (read with ast), plus sin/cos."""
    import ast

    from hexadyn._kernels import _lanes_gen

    counts = dict.fromkeys(("mul", "add/sub", "div", "sqrt", "abs", "select"), 0)
    names = {ast.Mult: "mul", ast.Add: "add/sub", ast.Sub: "add/sub", ast.Div: "div"}
    for node in ast.walk(ast.parse("\n".join(_lanes_gen.forces_body()))):
        if isinstance(node, (ast.BinOp, ast.AugAssign)) and type(node.op) in names:
            counts[names[type(node.op)]] += 1
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub):
            counts["add/sub"] += 1
        elif isinstance(node, ast.Call):
            fn = node.func.attr if isinstance(node.func, ast.Attribute) else node.func.id
            counts[{"sqrt": "sqrt", "abs": "abs", "max": "select"}[fn]] += 1
        elif isinstance(node, (ast.IfExp, ast.Compare)):
            counts["select"] += 1
    counts["sin/cos: 3 polynomial pairs"] = 3 * 34
    counts["total flops"] = sum(counts[k] for k in ("mul", "add/sub", "div", "sqrt", "sin/cos: 3 polynomial pairs"))
    return counts


def _screen_outside(hexapod, motion, load, out):
    """The fast path as it was before the screen moved into the kernel (issue 13, part 1)."""
    from hexadyn.kinematics.inverse import check_reachable, kinematics_arrays

    L, _, _, J = kinematics_arrays(hexapod, motion.pose)
    check_reachable(hexapod, L, motion.time, motion.pose, jacobian=J, euler=True, name="motion")
    return inverse_dynamics(hexapod.with_leg_limits((1e-9, 1e9)), motion, loads=load, outputs=("leg_forces",),
                            parallel=False, out={"leg_forces": out})


def best_pair(fn1, fn2, repeat: int) -> tuple[float, float]:
    """Best wall times of fn1 and fn2, interleaved (both see the same load of the machine)."""
    b1 = b2 = np.inf
    for _ in range(repeat):
        b1 = min(b1, best_of(fn1, 1))
        b2 = min(b2, best_of(fn2, 1))
    return b1, b2


@njit
def _spin_range(a, b):
    s = 0.0
    for i in range(a, b):
        v = float(i)
        for _ in range(50):
            v = v * 0.999999 + 1e-7
        s += v
    return s


def _spin(n):
    return _spin_range(0, n)


@njit(parallel=True)
def _spin_chunks(n, chunks):
    per = (n + chunks - 1) // chunks
    out = np.zeros(chunks)
    for c in prange(chunks):
        out[c] = _spin_range(c * per, min(n, (c + 1) * per))
    return out.sum()


def _spin_parallel(n):
    with numba.parallel_chunksize(1):
        return _spin_chunks(n, 8 * numba.get_num_threads())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="smaller sizes (smoke run)")
    args = parser.parse_args()
    n_big = 100_000 if args.quick else 1_000_000
    reps = 3 if args.quick else 5
    rng = np.random.default_rng(0)
    hexapod = hexadyn.presets.tanaka2015().with_payload(RigidBody(2.0, [0.02, -0.01, 0.05], np.diag([0.01, 0.012, 0.015])))
    load = [ExternalLoad(force=[5.0, 0.0, -20.0], point=[0.1, 0.0, 0.05])]
    forces_only = ("leg_forces",)
    full = ("leg_forces", "leg_lengths", "leg_velocities")

    # warm-up: load (or compile) every kernel once
    warm = random_motion(hexapod, 100, rng)
    for par in (False, True):
        inverse_dynamics(hexapod, warm, loads=load, outputs=full, parallel=par)
    inverse_dynamics(hexapod, warm, loads=load)
    ff = FeedForward(hexapod, loads=load)
    ff(warm.pose[0])
    _spin(10), _spin_parallel(10)
    spin_each = best_of(lambda: _spin(200_000), 3) / 200_000

    print(f"hexadyn {hexadyn.__version__} fast-path benchmark (massless legs, payload, one external load); "
          f"numba threads: {__import__('numba').get_num_threads()}, cpus: {os.cpu_count()}; best of {reps}")
    motion = random_motion(hexapod, n_big, rng)
    out = np.empty((n_big, 6))
    L0 = hexapod.neutral_leg_lengths
    limited = hexapod.with_leg_limits(np.column_stack([0.2 * L0, 3.0 * L0]))  # wide: never reached
    inverse_dynamics(limited, warm, loads=load, outputs=forces_only, parallel=False)
    heavy = hexapod.with_legs(LegModel(cylinder_mass=1.5, cylinder_com=0.06, cylinder_inertia=3e-3, piston_mass=0.7,
                                       piston_com=0.08, piston_inertia=1.5e-3))
    inverse_dynamics(heavy, warm, loads=load, outputs=forces_only, parallel=False), inverse_dynamics(heavy, warm)
    cases = [
        ("today: inverse_dynamics (full result)", lambda: inverse_dynamics(hexapod, motion, loads=load)),
        ("fast path, forces only, 1 thread",
         lambda: inverse_dynamics(hexapod, motion, loads=load, outputs=forces_only, parallel=False)),
        ("  the same into out= buffers",
         lambda: inverse_dynamics(hexapod, motion, loads=load, outputs=forces_only, parallel=False,
                                  out={"leg_forces": out})),
        ("  with leg limits (no plausibility screen)",
         lambda: inverse_dynamics(limited, motion, loads=load, outputs=forces_only, parallel=False,
                                  out={"leg_forces": out})),
        ("  screen outside the kernel (before #13.1)", lambda: _screen_outside(hexapod, motion, load, out)),
        ("fast path, forces+lengths+speeds, 1 thr",
         lambda: inverse_dynamics(hexapod, motion, loads=load, outputs=full, parallel=False)),
        ("legs with mass: inverse_dynamics (full)", lambda: inverse_dynamics(heavy, motion, loads=load)),
        ("legs with mass: fast path, forces, 1 thr",
         lambda: inverse_dynamics(heavy, motion, loads=load, outputs=forces_only, parallel=False,
                                  out={"leg_forces": out})),
    ]
    rows = [(name, best_of(fn, reps), best_of(fn, reps, time.process_time)) for name, fn in cases]
    n_np = 2000
    t_np = best_of(lambda: [numpy_per_pose(hexapod, motion.pose[i], motion.pose_rate[i], motion.pose_accel[i])
                            for i in range(n_np)], 3) / n_np * n_big
    rows.append(("per-pose numpy loop (extrapolated)", t_np, t_np))
    t_today = rows[0][1]
    print("\n(wall: best wall-clock time; cpu: best CPU time of this process, less disturbed by other load)")
    print(f"{'case':<42}{'N':>9}{'wall [s]':>10}{'M/s wall':>10}{'M/s cpu':>9}{'vs today':>10}{'vs numpy':>10}")
    for name, t, tc in rows:
        print(f"{name:<42}{n_big:>9}{t:>10.4f}{n_big / t / 1e6:>10.2f}{n_big / tc / 1e6:>9.2f}{t_today / t:>9.1f}x"
              f"{t_np / t:>9.0f}x")

    flops = kernel_flops()
    rate = n_big / min(rows[2][1], rows[2][2])
    print(f"\nper pose in the kernel: {flops.pop('total flops')} flops (" + ", ".join(f"{k} {v}" for k, v in flops.items())
          + "); the physics needs about 650 (issue 13)")
    print(f"forces only, into out= (best of wall and cpu): {rate / 1e6:.2f} M/s = {rate / SCALAR_BOUND:.0%} of the scalar bound "
          f"({SCALAR_BOUND / 1e6:.1f} M/s), {rate / SIMD_BOUND:.0%} of the SIMD bound ({SIMD_BOUND / 1e6:.0f} M/s)")

    print(f"\n{'threads (forces only, into out=), wall':<42}{'N':>10}{'1 thread':>11}{'all':>11}{'ratio':>10}"
          f"{'machine':>10}")
    print("(machine: the same ratio for a trivially parallel loop of the same duration, measured alongside: what "
          "the shared cores gave at that moment)")
    for n in (10_000, 100_000, n_big):
        m = motion[:n] if n < n_big else motion
        buf = {"leg_forces": np.empty((n, 6))}
        t1, t2 = best_pair(lambda: inverse_dynamics(hexapod, m, loads=load, outputs=forces_only, parallel=False, out=buf),
                           lambda: inverse_dynamics(hexapod, m, loads=load, outputs=forces_only, parallel=True, out=buf),
                           3 * reps)
        work = max(1, int(t1 / spin_each))  # about as long as the single-thread run
        r1, r2 = best_pair(lambda: _spin(work), lambda: _spin_parallel(work), 3 * reps)
        print(f"{'':<42}{n:>10}{n / t1 / 1e6:>9.2f}M/s{n / t2 / 1e6:>8.2f}M/s{t1 / t2:>9.2f}x{r1 / r2:>9.2f}x")
    del motion, out

    one = random_motion(hexapod, 1, rng)
    q, qd, qdd = one.pose[0].copy(), one.pose_rate[0].copy(), one.pose_accel[0].copy()
    f6 = np.empty(6)
    k = 20_000
    t_ff_out = best_of(lambda: [ff(q, qd, qdd, out=f6) for _ in range(k)], reps) / k
    t_ff = best_of(lambda: [ff(q, qd, qdd) for _ in range(k)], reps) / k
    t_kernel = best_of(lambda: [ff.kernel(ff.state, q, qd, qdd, f6) for _ in range(k)], reps) / k
    t_lf = best_of(lambda: [leg_forces(hexapod, q, qd, qdd, loads=load) for _ in range(2000)], reps) / 2000
    plain = hexapod  # no loads: the pre-bound one-pose call
    ql, qdl, qddl = q.tolist(), qd.tolist(), qdd.tolist()
    t_plain = best_of(lambda: [leg_forces(plain, q, qd, qdd) for _ in range(k)], reps) / k
    t_list = best_of(lambda: [leg_forces(plain, ql, qdl, qddl) for _ in range(2000)], reps) / 2000
    print(f"\n{'one pose':<42}{'us per call':>12}")
    for name, t in (("FeedForward(...)(q, qd, qdd, out=f)", t_ff_out), ("FeedForward(...)(q, qd, qdd)", t_ff),
                    ("ff.kernel(ff.state, ...) from Python", t_kernel),
                    ("leg_forces(hexapod, q, qd, qdd), no loads", t_plain),
                    ("  the same with lists (the full path)", t_list),
                    ("leg_forces(..., loads=...) (full path)", t_lf)):
        print(f"{name:<42}{t * 1e6:>12.2f}")
    print(f"FeedForward vs leg_forces: {t_lf / t_ff_out:.0f}x")


if __name__ == "__main__":
    t0 = time.perf_counter()
    main()
    print(f"\n(total {time.perf_counter() - t0:.0f} s)")
