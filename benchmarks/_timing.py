"""Timing helper shared by the benchmarks (run them as scripts: python benchmarks/bench_*.py)."""

from __future__ import annotations

import time

import numpy as np


def best_of(fn, repeat: int, clock=time.perf_counter) -> float:
    """Best time of ``repeat`` calls [s] (the least disturbed by other load).

    ``clock``: wall time by default; ``time.process_time`` gives the CPU time this process
    ran, steadier on a shared machine.
    """
    best = np.inf
    for _ in range(repeat):
        t0 = clock()
        fn()
        best = min(best, clock() - t0)
    return best
