"""Benchmark: design analyses (feasibility, condition number, workspace volume, sweeps).

Run:  python benchmarks/bench_design.py [--quick]

Prints seconds and rates, and ratios against baselines measured in the same run (the machine
is shared and noisy: compare ratios, not absolute times):

* feasibility of 1e7 poses with ``design.feasible`` (stroke and joint angles; then with the
  leg-clearance check too), against a plain vectorised numpy leg-length check;
* the scaled condition number: the exact 1-norm screen ``_kernels.scaled_cond1_batch`` on
  1e7 poses, and the 2-norm ``design.scaled_condition_number`` (SVD) on 1e6 poses (its 1e7
  time is extrapolated, and says so);
* workspace volume to 1 % for the paper's platform (``tanaka2015`` with the stroke of
  ``examples/design_tanaka2015.toml``): the smallest power-of-two ``samples`` whose
  ``relative_error`` is below 1 %;
* a 1,000-geometry sweep of the motion envelope, serial against all cores.

Targets (issue 6): >= 5e6 feasibility checks per second per core; workspace to 1 % in < 2 s.
Timings are never asserted in tests.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

import hexadyn
from hexadyn import ActuatorLimits, _kernels, design
from hexadyn.kinematics.inverse import leg_lengths
from hexadyn.design.sweep import expand, sweep, symmetric_metrics

CHUNK = 1_000_000


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def random_poses(hexapod, n, rng):
    off = np.concatenate([rng.uniform(-0.08, 0.08, (n, 3)), rng.uniform(-0.3, 0.3, (n, 3))], axis=1)
    return hexapod.neutral_pose + off


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="1e6 poses, 100 geometries")
    args = ap.parse_args()
    n_poses = 1_000_000 if args.quick else 10_000_000
    n_geom = 100 if args.quick else 1000
    rng = np.random.default_rng(0)
    h = hexadyn.presets.tanaka2015()
    limits = ActuatorLimits(stroke=(0.15, 0.26), speed=0.3, force=300.0)
    joints = design.JointLimits(base_max_angle=np.deg2rad(60), platform_max_angle=np.deg2rad(60))
    chunk = random_poses(h, CHUNK, rng)
    # warm up (compile / load the numba cache)
    design.feasible(h, chunk[:1000], limits, joints=joints, clearance=0.02)
    design.scaled_condition_number(h, chunk[:1000])
    c1 = np.empty(CHUNK)
    _kernels.scaled_cond1_batch(chunk[:1000], h.platform_joints, h.base_joints, 0.15, c1[:1000])
    k = n_poses // CHUNK
    print(f"hexadyn {hexadyn.__version__}; {os.cpu_count()} cores; {n_poses:.0e} poses in chunks of {CHUNK:.0e}, single thread")

    # -- feasibility ------------------------------------------------------------------------
    lmin, lmax = 0.15, 0.26

    def numpy_stroke():
        L = leg_lengths(h, chunk)
        return np.all((L >= lmin) & (L <= lmax), axis=1)

    t_np, ok_np = timed(lambda: [numpy_stroke() for _ in range(k)])
    t_stroke, res = timed(lambda: [design.feasible(h, chunk, limits) for _ in range(k)])
    assert np.array_equal(res[0].ok, ok_np[0])
    t_joint, res = timed(lambda: [design.feasible(h, chunk, limits, joints=joints) for _ in range(k)])
    t_all, res = timed(lambda: [design.feasible(h, chunk, limits, joints=joints, clearance=0.02) for _ in range(k)])
    print("feasibility (design.feasible):")
    print(f"  numpy leg lengths + stroke test  {t_np:7.2f} s  {n_poses / t_np:12.4g} poses/s  (baseline)")
    for name, t in (("stroke", t_stroke), ("stroke + joint angles", t_joint), ("stroke + joints + clearance", t_all)):
        print(f"  {name:<32} {t:7.2f} s  {n_poses / t:12.4g} poses/s  x{t_np / t:5.2f} vs numpy  "
              f"(target 5e6/s per core: {'met' if n_poses / t >= 5e6 else 'NOT met'})")
    print(f"  feasible fraction {res[0].ok.mean():.3f}")

    # -- condition number -------------------------------------------------------------------
    Lc = float(np.linalg.norm(h.platform_joints, axis=1).mean())
    t_c1, _ = timed(lambda: [_kernels.scaled_cond1_batch(chunk, h.platform_joints, h.base_joints, Lc, c1) for _ in range(k)])
    t_c2, c2 = timed(lambda: design.scaled_condition_number(h, chunk))
    print("scaled condition number:")
    print(f"  1-norm screen (_kernels.scaled_cond1_batch), {n_poses:.0e} poses  {t_c1:7.2f} s  {n_poses / t_c1:12.4g} poses/s")
    print(f"  2-norm (design.scaled_condition_number), {CHUNK:.0e} poses  {t_c2:7.2f} s  {CHUNK / t_c2:12.4g} poses/s"
          f"  -> {t_c2 * n_poses / CHUNK:.1f} s for {n_poses:.0e} (extrapolated); 1-norm is x{(t_c2 * n_poses / CHUNK) / t_c1:.1f} faster")
    ratio = c1 / c2
    print(f"  cond_1 / cond_2 over the poses: {ratio.min():.3f} .. {ratio.max():.3f} (theory: 1/6 .. 6)")

    # -- workspace volume to 1 % ------------------------------------------------------------
    print("workspace volume (tanaka2015, stroke 150..260 mm, joints 60 deg):")
    design.workspace_volume(h, limits, joints=joints, samples=2**12)
    for m in range(12, 25):
        t, ws = timed(lambda: design.workspace_volume(h, limits, joints=joints, samples=2**m, keep_points=0))
        print(f"  samples 2^{m:<2} {t:7.3f} s  volume {ws.volume * 1e6:9.5g} cm^3  relative error {ws.relative_error:.3%}")
        if ws.relative_error < 0.01 and m >= 14:
            print(f"  -> 1 % reached with samples = 2^{m} in {t:.3f} s (target < 2 s: {'met' if t < 2 else 'NOT met'})")
            break
    t_ref, ref = timed(lambda: design.workspace_volume(h, limits, joints=joints, samples=2**22, keep_points=0))
    print(f"  reference 2^22 samples: {ref.volume * 1e6:.6g} cm^3 +- {ref.relative_error:.3%} ({t_ref:.2f} s); "
          f"the 1 % estimate is off by {abs(ws.volume / ref.volume - 1):.3%}")

    # -- sweep ------------------------------------------------------------------------------
    side = int(round(n_geom ** (1 / 3)))
    grid = {"base_radius": np.linspace(0.18, 0.32, side).tolist(), "platform_radius": np.linspace(0.12, 0.24, side).tolist(),
            "base_spacing": np.linspace(0.2, 2.0, int(np.ceil(n_geom / side**2))).tolist()}
    sets = expand(grid)[:n_geom]
    fixed = dict(neutral_height=0.25, platform_spacing=0.35, stroke=0.12, speed=0.3, force=300.0,
                 frequencies=(0.5, 2.0), envelope_axes=("x", "z", "yaw"), metrics=("envelope",))
    print(f"sweep: motion envelope (x, z, yaw at 0.5 and 2 Hz) of {len(sets)} symmetric geometries:")
    t_s, serial = timed(lambda: sweep(symmetric_metrics, sets, fixed=fixed, backend="serial", progress=False))
    t_p, par = timed(lambda: sweep(symmetric_metrics, sets, fixed=fixed, backend="process", progress=False))
    same = serial.equals(par)
    print(f"  serial          {t_s:7.2f} s  {len(sets) / t_s:7.2f} geometries/s")
    print(f"  process x{os.cpu_count():<2}     {t_p:7.2f} s  {len(sets) / t_p:7.2f} geometries/s  speed-up x{t_s / t_p:.2f}  "
          f"(tables identical: {same}; failed rows: {int(serial.error.notna().sum())})")


if __name__ == "__main__":
    main()
