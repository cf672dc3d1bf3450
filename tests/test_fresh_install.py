"""The README's quick start, verbatim, in a fresh clone and a fresh virtual environment.

The first command (make a venv, install hexadyn with its command line, reproduce the
paper's figures) runs as written; then the second command's set-up part (everything before
``python3 -m pytest``) runs in the same venv, and pytest there collects the whole suite.
``.ci/run`` runs the second command itself, so CI proves the rest.  Slow (minutes: it
installs everything from the package index, or pip's cache).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from test_readme import quick_start

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.slow


def _bash(command: str, cwd: Path, timeout: float) -> subprocess.CompletedProcess:
    # a user's shell: no virtual environment active, and not this checkout's source on the path
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH", "PYTHONHOME")}
    return subprocess.run(["bash", "-c", command], cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.fail("the fresh-install test clones this repository: it needs git and a git checkout")
    where = tmp_path_factory.mktemp("fresh") / "hexadyn"
    out = subprocess.run(["git", "clone", "--quiet", str(ROOT), str(where)], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    return where


def test_the_first_command_verbatim(clone):
    first, _ = quick_start()
    out = _bash(first, clone, timeout=1800)
    assert out.returncode == 0, f"{first}\nfailed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    for name in ("fig5.png", "fig6.png", "fig7.png", "summary.md"):
        assert (clone / "figures" / name).is_file(), name
    assert (clone / ".venv" / "bin" / "hexadyn").is_file()
    # the core and the command line, not the report or the test tools
    probe = _bash(". .venv/bin/activate && python3 -c 'import importlib.util as u; "
                  "print([m for m in (\"typer\", \"pandas\", \"matplotlib\", \"plotly\", \"pytest\") if u.find_spec(m)])'",
                  clone, timeout=120)
    assert probe.stdout.strip() == "['typer', 'pandas', 'matplotlib']", probe.stdout + probe.stderr


def test_the_second_commands_set_up_in_that_venv(clone):
    if not (clone / ".venv" / "bin" / "hexadyn").is_file():
        pytest.fail("the first command did not make the venv (see test_the_first_command_verbatim)")
    _, second = quick_start()
    setup, _, test_command = second.rpartition(" && ")
    out = _bash(f". .venv/bin/activate && {setup}", clone, timeout=1800)
    assert out.returncode == 0, f"{setup}\nfailed:\n{out.stdout[-3000:]}\n{out.stderr[-3000:]}"
    collect = _bash(f". .venv/bin/activate && {test_command} --collect-only -q -p no:cacheprovider", clone, timeout=900)
    assert collect.returncode == 0, collect.stdout[-3000:] + collect.stderr[-3000:]
    assert re.search(r"^\d+ tests collected", collect.stdout, flags=re.M), collect.stdout[-2000:]
