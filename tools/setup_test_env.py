"""Install everything hexadyn's test suite needs into the running Python, or stop at once.

The README's second command is ``python3 tools/setup_test_env.py && python3 -m pytest``;
``.ci/run`` runs exactly that.  This script

1. refuses, in one line, a Python that pip may not install into (Debian's system Python is
   "externally managed", PEP 668): make a virtual environment first;
2. makes sure headless Chromium and its driver are there for the HTML report's browser test
   (``/usr/bin/chromium``, ``/usr/bin/chromedriver``, Debian's ``chromium`` and
   ``chromium-driver``), installing them with apt-get as root (or with ``sudo -n`` where that
   needs no password), or stops in one line saying what to install;
3. installs hexadyn editable with its ``test`` extra (``pip install -e ".[test]"``) into this
   same interpreter, so that the ``python3 -m pytest`` after it finds everything.

It checks before it installs anything, so it never leaves a half-ready environment that
would pass most tests and then error.  Exit status 0 when ready, 1 with one line on stderr
otherwise.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: The paths tests/viz/test_browser.py uses, and the Debian packages that provide them.
BROWSER = {"/usr/bin/chromium": "chromium", "/usr/bin/chromedriver": "chromium-driver"}
APT_HINT = "sudo apt-get install chromium chromium-driver"


class SetupError(Exception):
    """What to do, in one line."""


def in_virtualenv() -> bool:
    return sys.prefix != getattr(sys, "base_prefix", sys.prefix)


def externally_managed() -> bool:
    """True for an interpreter pip refuses to install into (PEP 668), outside a venv."""
    if in_virtualenv():
        return False
    return (Path(sysconfig.get_path("stdlib")) / "EXTERNALLY-MANAGED").is_file()


def check_python() -> None:
    if sys.version_info < (3, 11):
        raise SetupError(f"hexadyn needs Python >= 3.11; this is {sys.version.split()[0]} ({sys.executable})")
    if externally_managed():
        raise SetupError(f"{sys.executable} is the system's Python (externally managed, PEP 668): "
                         "make a virtual environment first: python3 -m venv .venv && . .venv/bin/activate")


def missing_browser(paths=BROWSER) -> list[str]:
    """Debian packages still to install for the browser test."""
    return [package for path, package in paths.items() if not os.access(path, os.X_OK)]


def apt_prefix() -> list[str] | None:
    """How to run apt-get here: directly as root, with ``sudo -n`` if allowed, else None."""
    if shutil.which("apt-get") is None:
        return None
    if os.geteuid() == 0:
        return []
    if shutil.which("sudo") and subprocess.run(["sudo", "-n", "true"], capture_output=True).returncode == 0:
        return ["sudo", "-n"]
    return None


def ensure_browser(paths=BROWSER, apt=apt_prefix) -> None:
    packages = missing_browser(paths)
    if not packages:
        return
    prefix = apt()
    if prefix is None:
        raise SetupError(f"the browser test needs headless Chromium and its driver ({', '.join(paths)}): "
                         f"install them ({APT_HINT} on Debian) and run this again")
    env = {**os.environ, "DEBIAN_FRONTEND": "noninteractive"}
    quiet = ["-qq"] if os.environ.get("CI") else []
    for cmd in (["apt-get", "update", *quiet], ["apt-get", "install", "-y", *quiet, "--no-install-recommends", *packages]):
        if subprocess.run(prefix + cmd, env=env).returncode != 0:
            raise SetupError(f"'{' '.join(prefix + cmd)}' failed: install {' '.join(packages)} and run this again")
    still = missing_browser(paths)
    if still:
        raise SetupError(f"apt-get installed {' '.join(packages)} but {', '.join(p for p in paths if not os.access(p, os.X_OK))} "
                         "is still missing")


def install_python_packages() -> None:
    quiet = ["--quiet"] if os.environ.get("CI") else []
    cmd = [sys.executable, "-m", "pip", "install", *quiet, "-e", f"{ROOT}[test]"]
    if subprocess.run(cmd).returncode != 0:
        raise SetupError(f"'{' '.join(cmd)}' failed (its output is above)")


def main() -> int:
    try:
        check_python()
        ensure_browser()
        install_python_packages()
    except SetupError as exc:
        print(f"setup_test_env: {exc}", file=sys.stderr)
        return 1
    print(f"setup_test_env: ready; run the tests with {Path(sys.executable).name} -m pytest")
    return 0


if __name__ == "__main__":
    sys.exit(main())
