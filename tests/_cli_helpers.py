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


def run_cli(*args, cwd):
    """``hexadyn args...`` in-process (``hexadyn.cli.main``): (exit status, stdout, stderr).

    About a thousand times cheaper than a subprocess; for the fuzz suites and for tests that
    need no real signals or pipes.
    """
    import contextlib
    import io

    from hexadyn.cli import main

    out, err = io.StringIO(), io.StringIO()
    old = os.getcwd()
    os.chdir(cwd)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                main([str(a) for a in args])
                code = 0
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 1)
    finally:
        os.chdir(old)
    return code, out.getvalue(), err.getvalue()
