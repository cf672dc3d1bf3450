"""Running the installed ``hexadyn`` console script in subprocesses (shared by CLI tests)."""

from __future__ import annotations

import os
import shutil
import subprocess
from concurrent.futures import ThreadPoolExecutor

import pytest


def hexadyn_exe() -> str:
    exe = shutil.which("hexadyn")
    if exe is None:
        pytest.fail("the 'hexadyn' console script is not on PATH; install the package with pip install -e '.[test]'")
    return exe


def run_hexadyn(*args, cwd=None, timeout=900) -> subprocess.CompletedProcess:
    # a hang guard, not a speed check: generous, since shared machines can be 10x slower
    env = dict(os.environ, COLUMNS="200", NO_COLOR="1")
    env.pop("MPLBACKEND", None)
    return subprocess.run([hexadyn_exe(), *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          timeout=timeout, env=env)


def run_many(arg_lists, cwd=None, workers=8):
    """Run several command lines concurrently (each start costs ~1 s of imports)."""
    with ThreadPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(lambda args: run_hexadyn(*args, cwd=cwd), arg_lists))
