"""Benchmark: start-up of the command line and of ``hexadyn reproduce tanaka2015``, each in a
fresh process, against the bare interpreter measured in the same run.

Run:  python benchmarks/bench_startup.py [--quick]

Wall time of fresh processes (best of several; the machine is shared):

* the bare interpreter (``python -c pass``) and ``import numpy``: the floor;
* ``import hexadyn`` and ``hexadyn --help``;
* ``hexadyn reproduce tanaka2015`` with warm caches, and its first run after install: empty
  numba and matplotlib caches (``NUMBA_CACHE_DIR``, ``MPLCONFIGDIR`` in a new folder);
* the paper's four analyses alone in a fresh process: on the numpy twins (what reproduce
  runs) and on the compiled kernels, warm and with an empty numba cache (what reproduce ran
  before).

Targets (issue 13): ``import hexadyn`` and ``--help`` < 0.3 s; reproduce < 1.5 s once
installed, < 4 s on its first run.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HEXADYN = [sys.executable, "-c", "import sys; from hexadyn.cli import main; sys.exit(main(sys.argv[1:]))"]
ANALYSES = ("from hexadyn.papers import tanaka2015 as rep; from hexadyn import inverse_dynamics, presets; "
            "h = presets.tanaka2015(); ")
NUMPY = ANALYSES + "rep.run(h)"
COMPILED = ANALYSES + "[inverse_dynamics(h, rep.case_motion(h, c)) for c in rep.CASES]"


def _wall(cmd, env=None, cwd=None) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env, cwd=cwd)
    return time.perf_counter() - t0


def best(cmd, repeat, fresh_caches=False, cwd=None) -> float:
    """Best wall time of ``repeat`` runs [s]; ``fresh_caches``: each with empty numba and
    matplotlib caches."""
    times = []
    for _ in range(repeat):
        env = dict(os.environ)
        scratch = tempfile.mkdtemp(prefix="hexadyn-bench-")
        if fresh_caches:
            env["NUMBA_CACHE_DIR"] = os.path.join(scratch, "numba")
            env["MPLCONFIGDIR"] = os.path.join(scratch, "matplotlib")
        try:
            times.append(_wall([a.replace("{out}", os.path.join(scratch, "out")) for a in cmd], env, cwd))
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repeats")
    args = ap.parse_args()
    r = 3 if args.quick else 7
    cwd = tempfile.mkdtemp(prefix="hexadyn-bench-cwd-")
    py = [sys.executable, "-c"]
    rows = [
        ("python -c pass (the floor)", best(py + ["pass"], r, cwd=cwd)),
        ("import numpy", best(py + ["import numpy"], r, cwd=cwd)),
        ("import hexadyn", best(py + ["import hexadyn"], r, cwd=cwd)),
        ("hexadyn --help", best(HEXADYN + ["--help"], r, cwd=cwd)),
        ("hexadyn reproduce tanaka2015", best(HEXADYN + ["reproduce", "tanaka2015", "--out", "{out}"], r, cwd=cwd)),
        ("  first run (empty caches)", best(HEXADYN + ["reproduce", "tanaka2015", "--out", "{out}"], max(1, r // 3),
                                            fresh_caches=True, cwd=cwd)),
        ("4 analyses, numpy twins", best(py + [NUMPY], r, cwd=cwd)),
        ("4 analyses, compiled, warm cache", best(py + [COMPILED], r, cwd=cwd)),
        ("4 analyses, compiled, empty cache", best(py + [COMPILED], 1, fresh_caches=True, cwd=cwd)),
    ]
    shutil.rmtree(cwd, ignore_errors=True)
    floor = rows[0][1]
    print(f"python {sys.version.split()[0]}, {os.cpu_count()} CPUs; wall time of a fresh process, best of {r}")
    print(f"{'what':36s} {'wall [s]':>9s} {'- floor [s]':>12s}")
    for name, t in rows:
        print(f"{name:36s} {t:9.3f} {t - floor:12.3f}")
    twins, warm, cold = rows[6][1], rows[7][1], rows[8][1]
    print(f"analyses: compiled (warm cache) / numpy twins = {warm / twins:.2f}x; "
          f"compiled (empty cache) / numpy twins = {cold / twins:.1f}x")


if __name__ == "__main__":
    main()
