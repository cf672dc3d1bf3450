"""Peak memory of a command, measured in a fresh process (shared by the streaming tests)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path


def peak_rss_of(argv: list[str], cwd: Path) -> int:
    """Peak resident memory [bytes] of ``argv`` run as the only child of a fresh interpreter."""
    probe = ("import resource, subprocess, sys\n"
             "res = subprocess.run(sys.argv[1:], capture_output=True, text=True)\n"
             "assert res.returncode == 0, res.stderr\n"
             "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")
    out = subprocess.run([sys.executable, "-c", probe, *argv], capture_output=True, text=True, timeout=1800,
                         cwd=cwd, check=True)
    return int(out.stdout) * 1024  # Linux reports kB
