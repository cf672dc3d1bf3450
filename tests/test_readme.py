"""The README's Python examples run as written, and its quick start matches .ci/run."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


def test_python_examples_run():
    blocks = re.findall(r"```python\n(.*?)```", README, flags=re.S)
    assert len(blocks) >= 2
    namespace: dict = {}
    for block in blocks:  # later blocks use names from earlier ones, as a reader would
        exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["result"].leg_forces.shape == (401, 6)
    assert namespace["forces"].shape == (401, 6)


def test_each_python_example_runs_on_its_own():
    """A reader may copy any one snippet: none leans on names from another (issue 15)."""
    blocks = re.findall(r"```python\n(.*?)```", README, flags=re.S)
    for number, block in enumerate(blocks, 1):
        try:
            exec(compile(block, f"README.md, Python example {number}", "exec"), {})
        except Exception as exc:
            raise AssertionError(f"README Python example {number} fails on its own: {type(exc).__name__}: {exc}") from None


def quick_start() -> tuple[str, str]:
    """The README's two quick-start commands, as written."""
    block = re.search(r"## Quick start\n.*?```bash\n(.*?)```", README, flags=re.S).group(1)
    first = re.search(r"^# 1\. .*\n(.+)$", block, flags=re.M).group(1).strip()
    second = re.search(r"^# 2\. .*\n(.+)$", block, flags=re.M).group(1).strip()
    commands = [line for line in block.splitlines() if line.strip() and not line.lstrip().startswith("#")]
    assert commands == [first, second], f"the quick start is two commands: {commands}"
    return first, second


def test_quick_start_is_two_commands_that_make_a_venv_and_install_the_cli():
    first, second = quick_start()
    assert first.startswith("python3 -m venv .venv && . .venv/bin/activate && ")
    assert 'pip install ".[cli]"' in first and "hexadyn reproduce tanaka2015" in first
    setup, _, test_command = second.rpartition(" && ")
    assert setup == "python3 tools/setup_test_env.py" and test_command == "python3 -m pytest"
    assert (ROOT / "tools" / "setup_test_env.py").is_file()


def test_ci_runs_the_readme_test_command():
    _, second = quick_start()
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert second in [line.strip() for line in ci.splitlines()], f".ci/run does not run {second!r}"


def test_every_command_in_the_readme_table_exists():
    import shutil
    import subprocess

    commands = re.findall(r"^\| `hexadyn ([a-z]+(?: mjcf)?)", README, flags=re.M)
    assert len(commands) >= 5
    exe = shutil.which("hexadyn")
    assert exe, "the hexadyn console script is not installed (pip install -e .)"
    for cmd in commands:
        out = subprocess.run([exe, *cmd.split(), "--help"], capture_output=True, text=True, timeout=120)
        assert out.returncode == 0, f"hexadyn {cmd} --help failed: {out.stderr}"


def test_every_example_file_named_in_the_readme_exists():
    names = set(re.findall(r"\b(examples/[\w/.-]+\.(?:toml|csv))", README))
    assert names
    missing = sorted(n for n in names if not (ROOT / n).is_file())
    assert not missing, f"README names missing example files: {missing}"
