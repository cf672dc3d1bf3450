"""Benchmark: forward kinematics solves per second and forward-dynamics real-time factor.

Run:  python benchmarks/bench_forward.py [--quick]

Ratios against baselines measured in the same run (the machine is shared and noisy):
  * forward kinematics, batched N = 1e5 random reachable poses from the neutral guess, and
    sequentially along a trajectory; baseline: scipy.optimize.least_squares on one pose
    (a generic solver, per solve) and the inverse kinematics leg_lengths (per pose);
  * forward dynamics, 10 s of the paper's surge (90 mm, 1 Hz) under its inverse-dynamics leg
    forces (sampled at 1 kHz, cubic), hanging platform (stable under prescribed forces), at the
    default tolerance; simulated seconds per wall second; baseline: solve_ivp on a zero
    right-hand side with the same number of function evaluations (integrator overhead alone).
Targets (issue 5): >= 200,000 FK solves/s; >= 100x real time.
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from _timing import best_of

import hexadyn
from hexadyn import Motion, Sinusoid, inverse_dynamics, leg_lengths
from hexadyn.kinematics.forward import forward_kinematics
from hexadyn.dynamics.forward import forward_dynamics


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    n = 10_000 if args.quick else 100_000
    rng = np.random.default_rng(0)
    h = hexadyn.presets.tanaka2015()
    off = np.column_stack([rng.uniform(-0.09, 0.09, (n, 2)), rng.uniform(-0.05, 0.05, n),
                           rng.uniform(-0.31, 0.31, (n, 2)), rng.uniform(-0.52, 0.52, n)])
    pose = h.neutral_pose + off
    L = leg_lengths(h, pose)
    forward_kinematics(h, L[:10])  # compile / load cache
    t_fk = best_of(lambda: forward_kinematics(h, L), 3)
    fk = forward_kinematics(h, L)
    print(f"hexadyn {hexadyn.__version__} forward benchmark")
    print(f"FK batched, N = {n}: {n / t_fk:,.0f} solves/s  (mean {fk.iterations.mean():.2f} iterations; {fk.counts()})")
    motion = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 1.0), "yaw": Sinusoid(0.3, 0.5)}, duration=n / 1000, sample_rate=1000)
    Lm = leg_lengths(h, motion.pose)
    t_seq = best_of(lambda: forward_kinematics(h, Lm, sequential=True), 3)
    print(f"FK sequential trajectory, N = {Lm.shape[0]}: {Lm.shape[0] / t_seq:,.0f} solves/s")
    t_ik = best_of(lambda: leg_lengths(h, pose), 3)
    print(f"  baseline: inverse kinematics leg_lengths, {n / t_ik:,.0f} poses/s; ratio FK/IK time = {t_fk / t_ik:.1f}")
    from scipy.optimize import least_squares

    m = 200
    def ls():
        for k in range(m):
            least_squares(lambda q, k=k: leg_lengths(h, q) - L[k], h.neutral_pose, xtol=1e-14, ftol=1e-14, gtol=1e-14)
    t_ls = best_of(ls, 1) / m
    print(f"  baseline: scipy least_squares per pose, {1 / t_ls:,.0f} solves/s; speed-up {t_ls / (t_fk / n):,.0f}x")
    print(f"  target >= 200,000 solves/s: {'met' if n / t_fk >= 2e5 else 'NOT met'}")

    g = [0.0, 0.0, hexadyn.STANDARD_GRAVITY]  # hanging platform
    sim_t = 10.0
    mo = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 1.0)}, duration=sim_t, sample_rate=1000)
    F = inverse_dynamics(h, mo, gravity=g).leg_forces
    kw = dict(force_times=mo.time, initial_pose=mo.pose[0], initial_velocity=mo.pose_rate[0], t_span=(0, sim_t), gravity=g)
    forward_dynamics(h, F, **kw)
    t_fd = best_of(lambda: forward_dynamics(h, F, **kw), 3)
    r = forward_dynamics(h, F, **kw)
    err = np.abs(r.pose - mo.pose).max()
    print(f"FD 10 s surge 1 Hz (default DOP853 rtol={r.rtol:g}, atol={r.atol:g}): {sim_t / t_fd:.0f}x real time "
          f"({r.nfev} evaluations, {t_fd / r.nfev * 1e6:.1f} us each; max pose error vs the motion {err:.2e})")
    t_fd_nocheck = best_of(lambda: forward_dynamics(h, F, max_condition=None, **kw), 3)
    print(f"  without the singularity check: {sim_t / t_fd_nocheck:.0f}x real time")
    from scipy.integrate import solve_ivp

    y0 = np.zeros(13)
    steps = max(r.nfev // 12, 1)
    t_zero = best_of(lambda: solve_ivp(lambda t, y: np.zeros(13), (0, sim_t), y0, method="DOP853", max_step=sim_t / steps,
                                       first_step=sim_t / steps), 3)
    print(f"  baseline: solve_ivp on a zero right-hand side, same step count: {sim_t / t_zero:.0f}x real time "
          f"(ratio hexadyn/overhead time = {t_fd / t_zero:.2f})")
    print(f"  target >= 100x real time: {'met' if sim_t / t_fd >= 100 else 'NOT met'}")
    from hexadyn.dynamics.control import simulate_tracking

    mt = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 1.0)}, duration=sim_t, sample_rate=1000)
    simulate_tracking(h, mt[:10])
    t_tr = best_of(lambda: simulate_tracking(h, mt), 1)
    print(f"tracking loop, 10 s at 1 kHz, 4 RK4 substeps: {sim_t / t_tr:.0f}x real time")


if __name__ == "__main__":
    main()
