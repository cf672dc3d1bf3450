"""The documentation site builds, strictly and offline, and a broken reference fails it.

``mkdocs build --strict`` renders docs/*.md, runs the tutorial notebook (docs/tutorial.ipynb)
and writes the API reference from the docstrings (mkdocstrings).  Needs the ``docs`` extra.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytestmark = pytest.mark.slow


def _build(config: Path, site: Path) -> subprocess.CompletedProcess:
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(config), "-d", str(site)],
                          capture_output=True, text=True, timeout=900, env=env, cwd=config.parent)


def test_the_site_builds_strictly(tmp_path):
    out = _build(ROOT / "mkdocs.yml", tmp_path / "site")
    assert out.returncode == 0, out.stderr[-4000:]
    site = tmp_path / "site"
    tutorial = (site / "tutorial.html").read_text(encoding="utf-8")
    assert "Traceback" not in tutorial
    assert "sum of their vertical parts:   39.2266 N" in tutorial  # the notebook ran, and balances
    api = (site / "api" / "hexadyn.html").read_text(encoding="utf-8")
    for name in ("inverse_dynamics", "Hexapod", "Motion", "forward_kinematics", "simulate_tracking"):
        assert f'id="hexadyn.{name}"' in api, name
    assert 'id="hexadyn.design.motion_envelope"' in (site / "api" / "design.html").read_text(encoding="utf-8")
    assert 'id="hexadyn.presets.tanaka2015"' in (site / "api" / "presets.html").read_text(encoding="utf-8")
    for page in ("theory", "conventions", "design", "simulation", "cli", "config", "report"):
        assert (site / f"{page}.html").is_file(), page


@pytest.mark.parametrize("page", ["See [the theory](no_such_page.md).\n", "::: hexadyn.no_such_name\n"],
                         ids=["broken-link", "broken-api-reference"])
def test_a_broken_reference_fails_the_build(tmp_path, page):
    import yaml

    config = yaml.safe_load((ROOT / "mkdocs.yml").read_text(encoding="utf-8"))
    docs = tmp_path / "docs"
    docs.mkdir()
    (docs / "index.md").write_text("# hexadyn\n\n" + page, encoding="utf-8")
    config["docs_dir"] = str(docs)
    config["nav"] = [{"Home": "index.md"}]
    config["plugins"] = [p for p in config["plugins"] if not (isinstance(p, dict) and "mkdocs-jupyter" in p)]
    for plugin in config["plugins"]:
        if isinstance(plugin, dict) and "mkdocstrings" in plugin:
            plugin["mkdocstrings"]["handlers"]["python"]["paths"] = [str(ROOT / "src")]
    path = tmp_path / "mkdocs.yml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    out = _build(path, tmp_path / "site")
    assert out.returncode != 0, "mkdocs build --strict accepted a broken reference"
    assert "no_such" in out.stdout + out.stderr, out.stderr[-2000:]
