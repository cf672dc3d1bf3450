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


def test_ci_runs_the_readme_test_command():
    quick = re.search(r"# 2\. .*\n(.*)\n", README).group(1)
    test_command = quick.split("&&")[-1].strip()
    assert test_command == "python3 -m pytest"
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert test_command in ci.splitlines()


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
