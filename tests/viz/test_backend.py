"""hexadyn sets no matplotlib backend the user did not ask for; the CLI draws with Agg."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

CODE = """
import matplotlib
matplotlib.use({backend!r})
import hexadyn.viz, hexadyn.viz.legs, hexadyn.viz.design, hexadyn.viz.simulation, hexadyn.papers.tanaka2015
import matplotlib.pyplot as plt
print(matplotlib.get_backend().lower())
"""


def _python(code: str, **env_changes) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    env.update(env_changes)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=120)


@pytest.mark.parametrize("backend", ["svg", "pdf"])
def test_importing_hexadyn_viz_keeps_the_users_backend(backend):
    r = _python(CODE.format(backend=backend))
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == backend


def test_importing_hexadyn_viz_sets_no_backend():
    r = _python("import hexadyn.viz.legs, os, matplotlib; print(os.environ.get('MPLBACKEND'), "
                "matplotlib.rcParams._get_backend_or_none())")
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["None", "None"]  # nothing chose a backend on the user's behalf


def test_cli_uses_agg_for_its_files_unless_the_user_set_a_backend():
    code = ("import os, sys; from hexadyn.cli import _file_backend; _file_backend(); "
            "print(os.environ.get('MPLBACKEND'))")
    assert _python(code).stdout.strip() == "Agg"
    assert _python(code, MPLBACKEND="svg").stdout.strip() == "svg"
