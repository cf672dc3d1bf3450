"""Timing helper shared by the benchmarks (run them as scripts: python benchmarks/bench_*.py)."""

from __future__ import annotations

import time

import numpy as np


def best_of(fn, repeat: int) -> float:
    """Best wall time of ``repeat`` calls [s] (the least disturbed by other load)."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best
