"""Installing hexadyn: a light core, extras that name themselves, one version, the test set-up.

The fresh-venv run of the README's quick start is in ``test_fresh_install.py`` (slow).
"""

from __future__ import annotations

import importlib.metadata
import importlib.util
import os
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

import hexadyn
from hexadyn.errors import EXTRAS, MissingExtraError, optional_import

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
OPTIONAL = sorted(EXTRAS)


def _run(code: str, *args: str, missing=()) -> subprocess.CompletedProcess:
    """Run ``code`` in a fresh interpreter in which the ``missing`` modules cannot be imported."""
    block = "import sys\n" + "".join(f"sys.modules[{m!r}] = None\n" for m in missing)
    return subprocess.run([sys.executable, "-c", block + code, *args], capture_output=True, text=True,
                          timeout=300, cwd=ROOT)


def _load_setup():
    spec = importlib.util.spec_from_file_location("setup_test_env", ROOT / "tools" / "setup_test_env.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


# --- a light core --------------------------------------------------------------------------

def test_core_dependencies_are_the_numerical_stack():
    names = sorted(d.split(">")[0].split("=")[0].strip() for d in PYPROJECT["project"]["dependencies"])
    assert names == ["numba", "numpy", "scipy"]


def test_every_optional_package_has_its_extra():
    extras = PYPROJECT["project"]["optional-dependencies"]
    for module, extra in EXTRAS.items():
        assert extra in extras, f"{module}: extra [{extra}] is not in pyproject.toml"
    for extra in ("cli", "report", "all", "docs", "test"):
        assert extra in extras


def test_the_core_imports_and_computes_without_any_extra():
    code = """
import hexadyn
from hexadyn import Motion, Sinusoid, presets
h = presets.tanaka2015()
m = Motion.sinusoidal(h, {"surge": Sinusoid(amplitude=0.09, frequency=0.5)}, duration=1.0, sample_rate=50)
r = hexadyn.inverse_dynamics(h, m)
hexadyn.forward_kinematics(h, r.leg_lengths[:3])
hexadyn.design.check_motion(h, m)
loaded = [k for k, v in sys.modules.items() if v is not None and k.split('.')[0] in %r]
assert not loaded, loaded
print(r.leg_forces.shape)
""" % (OPTIONAL,)
    out = _run(code, missing=OPTIONAL)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "(51, 6)"


def test_to_dataframe_without_pandas_names_the_extra():
    code = """
import hexadyn
h = hexadyn.presets.tanaka2015()
r = hexadyn.inverse_dynamics(h, hexadyn.Motion.at_rest(h.neutral_pose))
try:
    r.to_dataframe()
except ImportError as exc:
    print(type(exc).__name__, exc)
"""
    out = _run(code, missing=["pandas"])
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == ('MissingExtraError to_dataframe() needs pandas, which is not installed: '
                                  'pip install "hexadyn[data]"')


@pytest.mark.parametrize("missing, argv, extra", [
    (["typer"], ["--version"], "cli"),
    (["matplotlib"], ["run", "examples/tanaka2015_surge.toml", "--out", "{tmp}/out"], "cli"),
    (["pydantic"], ["check", "examples/tanaka2015_surge.toml"], "cli"),
    (["plotly"], ["report", "examples/tanaka2015_surge.toml", "--out", "{tmp}/r.html"], "report"),
])
def test_a_command_without_its_extra_says_which_to_install(tmp_path, missing, argv, extra):
    argv = [a.replace("{tmp}", str(tmp_path)) for a in argv]
    out = _run("from hexadyn.cli import main; main(sys.argv[1:])", *argv, missing=missing)
    assert out.returncode == 2, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in out.stderr, out.stderr
    assert lines[0].startswith("hexadyn: error: ") and f'pip install "hexadyn[{extra}]"' in lines[0]
    assert missing[0] in lines[0]
    assert not list(tmp_path.iterdir())


def test_optional_import_names_the_extra_and_lets_other_errors_through(monkeypatch):
    monkeypatch.setitem(sys.modules, "plotly", None)  # as if plotly were not installed
    with pytest.raises(MissingExtraError, match=r'^plotting needs plotly, which is not installed: pip install "hexadyn\[report\]"$'):
        optional_import("plotly", "plotting")
    with pytest.raises(ModuleNotFoundError) as info:  # a missing submodule of an installed package is a bug, not an extra
        optional_import("numpy._no_such_module", "nothing")
    assert not isinstance(info.value, MissingExtraError)


# --- one version ---------------------------------------------------------------------------

def test_one_version_everywhere():
    exe = shutil.which("hexadyn")
    assert exe, "the hexadyn console script is not installed (python3 tools/setup_test_env.py)"
    cli = subprocess.run([exe, "--version"], capture_output=True, text=True, timeout=120)
    assert cli.returncode == 0, cli.stderr
    assert cli.stdout.strip() == f"hexadyn {hexadyn.__version__}"
    installed = importlib.metadata.version("hexadyn")
    assert installed == hexadyn.__version__, (
        f"the installed metadata says {installed}, the source {hexadyn.__version__}: a stale install; "
        "reinstall with python3 tools/setup_test_env.py")
    assert PYPROJECT["project"]["dynamic"] == ["version"]
    assert PYPROJECT["tool"]["hatch"]["version"]["path"] == "src/hexadyn/_version.py"
    written = [p for p in (ROOT / "src").rglob("*.py") if "__version__ = " in p.read_text(encoding="utf-8")]
    assert [p.name for p in written] == ["_version.py"]


# --- the test set-up (the README's second command) -----------------------------------------

def test_setup_stops_in_one_line_when_it_cannot_install_the_browser(tmp_path):
    setup = _load_setup()
    paths = {str(tmp_path / "chromium"): "chromium", str(tmp_path / "chromedriver"): "chromium-driver"}
    assert setup.missing_browser(paths) == ["chromium", "chromium-driver"]
    with pytest.raises(setup.SetupError) as info:
        setup.ensure_browser(paths, apt=lambda: None)
    message = str(info.value)
    assert "\n" not in message
    assert "apt-get install chromium chromium-driver" in message and "Chromium" in message


def test_setup_is_content_when_the_browser_is_there(tmp_path):
    setup = _load_setup()
    paths = {}
    for name, package in (("chromium", "chromium"), ("chromedriver", "chromium-driver")):
        path = tmp_path / name
        path.write_text("#!/bin/sh\n")
        path.chmod(0o755)
        paths[str(path)] = package
    setup.ensure_browser(paths, apt=lambda: pytest.fail("apt-get must not run"))


def test_setup_refuses_an_externally_managed_python_before_installing_anything():
    system = Path("/usr/bin/python3")
    if not system.is_file():
        pytest.skip("no /usr/bin/python3 on this machine")
    probe = subprocess.run([str(system), "-c", "import sys, sysconfig, pathlib; print(sys.version_info >= (3, 11) and "
                            "(pathlib.Path(sysconfig.get_path('stdlib')) / 'EXTERNALLY-MANAGED').is_file())"],
                           capture_output=True, text=True, timeout=60)
    if probe.stdout.strip() != "True":
        pytest.skip("/usr/bin/python3 is not an externally managed Python >= 3.11")
    env = {k: v for k, v in os.environ.items() if k not in ("VIRTUAL_ENV", "PYTHONPATH")}
    out = subprocess.run([str(system), str(ROOT / "tools" / "setup_test_env.py")], capture_output=True,
                         text=True, timeout=60, env=env)
    assert out.returncode == 1
    assert out.stdout == ""
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and "python3 -m venv .venv && . .venv/bin/activate" in lines[0], out.stderr
