"""Issue 12 on the command line: huge requests, left-overs, interrupts, pipes, kills.

Each test here failed on the code before issue 12.  The real console script runs in
subprocesses where signals and pipes are involved; the rest run ``hexadyn.cli.main``
in-process (tests/fuzz/test_cli_fuzz.py:run_cli).
"""

from __future__ import annotations

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from _cli_helpers import hexadyn_exe, run_cli, run_hexadyn

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n'


def motion(duration="1 s", rate="100 Hz") -> str:
    return (f'[motion]\nduration = "{duration}"\nsample_rate = "{rate}"\n'
            '[motion.surge]\namplitude = "20 mm"\nfrequency = "1 Hz"\n')


SIMULATE = '[simulation]\nkind = "forward"\nleg_forces = "inverse_dynamics"\n'


@pytest.mark.parametrize("command", ["check", "run", "simulate"])
def test_huge_sample_counts_are_refused_up_front(tmp_path, command):
    (tmp_path / "rig.toml").write_text(HEAD + motion("1e5 s", "100 kHz") + SIMULATE, encoding="utf-8")
    args = (command, "rig.toml") + (("--out", "out", "--no-plots") if command != "check" else ())
    started = time.perf_counter()
    code, out, err = run_cli(*args, cwd=tmp_path)
    assert time.perf_counter() - started < 20
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "rig.toml" in err and "motion.duration" in err and "motion.sample_rate" in err
    assert "1e+10 samples" in err and "too many samples (at most 1e+09)" in err and "slip of unit" in err
    assert "lower" in err  # what to do instead
    assert sorted(os.listdir(tmp_path)) == ["rig.toml"]


@pytest.mark.parametrize("command", ["simulate", "report"])
def test_a_whole_motion_past_the_memory_budget_is_refused_up_front(tmp_path, command):
    """1e8 samples: streamed by run and check (flat memory), but a simulation or a report needs
    the whole motion at once (28 GiB): refused before anything is built, naming the file and
    key once."""
    (tmp_path / "rig.toml").write_text(HEAD + motion("1e5 s", "1 kHz") + (SIMULATE if command == "simulate" else ""),
                                       encoding="utf-8")
    out = ("--out", "out", "--no-plots") if command == "simulate" else ("--out", "report.html")
    code, _, err = run_cli(command, "rig.toml", *out, cwd=tmp_path)
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert err.startswith("hexadyn: error: rig.toml: motion (line 4): 1e+08 samples (motion.duration = 100000 s"), err
    assert "at once would need about" in err and "memory budget" in err and "stream the motion" in err
    assert sorted(os.listdir(tmp_path)) == ["rig.toml"]


def test_a_streamed_motion_is_not_held_to_the_memory_of_a_whole_one(tmp_path):
    """A 1e8-sample motion loads for the streaming commands (its chunks fit the budget); only
    building it whole is refused, located in the file."""
    from hexadyn.io.config import ConfigError, load_config

    (tmp_path / "rig.toml").write_text(HEAD + motion("1e5 s", "1 kHz"), encoding="utf-8")
    cfg = load_config(tmp_path / "rig.toml")
    assert cfg.motion_samples == 100_000_001
    chunk = next(cfg.motion_chunks(25_000))
    assert chunk.n_samples == 25_000 and chunk.time[-1] == 24_999 / 1000
    with pytest.raises(ConfigError, match=r"rig.toml: motion \(line 4\): 1e\+08 samples .* at once would need"):
        cfg.motion


def test_memory_budget_is_settable_for_the_cli(tmp_path, monkeypatch):
    (tmp_path / "rig.toml").write_text(HEAD + motion("10 s", "1 kHz"), encoding="utf-8")
    monkeypatch.setenv("HEXADYN_MEMORY_BUDGET", "1 MiB")
    code, _, err = run_cli("check", "rig.toml", cwd=tmp_path)
    assert code == 2 and "HEXADYN_MEMORY_BUDGET=1 MiB" in err and "10001 samples" in err.replace("1e+04", "10001")


def test_check_streams_the_motion(tmp_path):
    """``check`` of a motion that fits the budget never builds the whole motion: its peak memory
    stays far below the size of the motion's arrays."""
    n = 1_000_000  # pose, rate, accel and time: 1e6 * 19 * 8 B = 152 MB if built at once, twice that to build
    (tmp_path / "rig.toml").write_text(HEAD + motion(f"{(n - 1) / 1e5} s", "100 kHz"), encoding="utf-8")
    probe = ("import resource, subprocess, sys; "
             "r = subprocess.run(sys.argv[1:], capture_output=True, text=True); "
             "print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss); "
             "sys.stderr.write(r.stderr)")
    res = subprocess.run([sys.executable, "-c", probe, hexadyn_exe(), "check", "rig.toml"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=600)
    code, peak_kib = map(int, res.stdout.split())
    assert code == 0, res.stderr
    # streamed: ~400 MiB whatever the length (the process itself is ~220 MiB); built at once, this
    # motion took 575 MiB (3e6 samples: 1287 MiB)
    assert peak_kib / 1024 < 520, f"check peaked at {peak_kib / 1024:.0f} MiB"


def test_failed_run_leaves_no_parent_folders(tmp_path):
    (tmp_path / "rig.toml").write_text(HEAD + 'neutral_height = "1 kg"\n' + motion(), encoding="utf-8")
    code, _, err = run_cli("run", "rig.toml", "--out", "a/b/out", "--no-plots", cwd=tmp_path)
    assert code == 2, err
    assert sorted(os.listdir(tmp_path)) == ["rig.toml"]
    # the folder is refused late too: a singular pose found while analysing
    (tmp_path / "rig.toml").write_text(HEAD + motion() + "[analysis]\nmax_condition = 1.5\n", encoding="utf-8")
    code, _, err = run_cli("run", "rig.toml", "--out", "a/b/out", "--no-plots", cwd=tmp_path)
    assert code == 2 and "singular" in err, err
    assert sorted(os.listdir(tmp_path)) == ["rig.toml"]


def test_stale_temporary_folder_is_removed_by_the_next_run(tmp_path):
    (tmp_path / "rig.toml").write_text(HEAD + motion(), encoding="utf-8")
    stale = tmp_path / ".out.k1ll3d.tmp"
    stale.mkdir()
    (stale / "legs.csv").write_text("half a file", encoding="utf-8")
    old = time.time() - 3600
    os.utime(stale, (old, old))
    code, out, err = run_cli("run", "rig.toml", "--out", "out", "--no-plots", cwd=tmp_path)
    assert code == 0, err
    assert sorted(os.listdir(tmp_path)) == ["out", "rig.toml"]
    assert sorted(os.listdir(tmp_path / "out")) == ["config.toml", "legs.csv", "summary.json"]


def _refuse_temporary_folders(monkeypatch):
    """Make creating any ``*.tmp`` folder fail as a read-only parent makes it fail (EACCES),
    for every user: root bypasses file modes, so a chmod alone proves nothing under CI."""
    import pathlib

    real_mkdir = pathlib.Path.mkdir

    def mkdir(self, *args, **kwargs):
        if self.name.endswith(".tmp"):
            raise PermissionError(13, "Permission denied", str(self))
        return real_mkdir(self, *args, **kwargs)

    monkeypatch.setattr(pathlib.Path, "mkdir", mkdir)


@pytest.mark.parametrize("how", ["read-only parent", "parent is a file"])
def test_unwritable_out_folder_names_the_out_path(tmp_path, monkeypatch, how):
    """The error names --out as the user gave it, never the temporary folder, and leaves
    nothing behind.  Runs as root too (CI): EACCES is injected where the temporary folder is
    made, and ENOTDIR (a path component that is a regular file) stops root as well."""
    (tmp_path / "rig.toml").write_text(HEAD + motion(), encoding="utf-8")
    if how == "read-only parent":
        (tmp_path / "locked").mkdir()
        _refuse_temporary_folders(monkeypatch)
        reason = "Permission denied"
    else:
        (tmp_path / "locked").write_text("a file, not a folder", encoding="utf-8")
        reason = "Not a directory"
    before = sorted(os.listdir(tmp_path))
    code, _, err = run_cli("run", "rig.toml", "--out", "locked/out", "--no-plots", cwd=tmp_path)
    assert code == 2, err
    assert "locked/out" in err and ".tmp" not in err and reason in err, err
    assert len(err.strip().splitlines()) == 1, err
    assert sorted(os.listdir(tmp_path)) == before
    if (tmp_path / "locked").is_dir():
        assert os.listdir(tmp_path / "locked") == []


def test_read_only_folder_for_real_names_the_out_path(tmp_path):
    """The same with a real read-only folder: as root the write succeeds (root ignores the
    mode), which is fine too; the test checks the contract either way, never skips."""
    (tmp_path / "rig.toml").write_text(HEAD + motion(), encoding="utf-8")
    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        code, _, err = run_cli("run", "rig.toml", "--out", "locked/out", "--no-plots", cwd=tmp_path)
        left = sorted(os.listdir(locked))
    finally:
        locked.chmod(0o755)
    if code == 0:  # root: the folder's mode did not stop the write
        assert left == ["out"] and (locked / "out" / "summary.json").is_file(), err
    else:
        assert code == 2, err
        assert "locked/out" in err and ".tmp" not in err, err
        assert left == [], left


def test_os_errors_name_the_out_path_not_the_temporary_one(tmp_path, monkeypatch):
    """Whatever fails while publishing the results is reported on --out (root-proof variant of
    the read-only test: the rename onto --out fails)."""
    (tmp_path / "rig.toml").write_text(HEAD + motion(), encoding="utf-8")

    def refuse(src, dst, *a, **k):
        raise PermissionError(13, "Permission denied", str(src), None, str(dst))

    monkeypatch.setattr(os, "rename", refuse)
    monkeypatch.setattr(os, "replace", refuse)
    code, _, err = run_cli("run", "rig.toml", "--out", "res", "--no-plots", cwd=tmp_path)
    assert code == 2, err
    assert "res" in err and ".tmp" not in err and "Permission denied" in err, err
    assert sorted(os.listdir(tmp_path)) == ["rig.toml"]


def _start(args, cwd, **kw):
    env = dict(os.environ, COLUMNS="200", NO_COLOR="1")
    return subprocess.Popen([hexadyn_exe(), *map(str, args)], cwd=cwd, env=env, text=True, **kw)


def _wait_for_start(folder: Path, proc, timeout=60.0):
    """Until the run has created its temporary folder (the imports are done)."""
    end = time.monotonic() + timeout
    while time.monotonic() < end and proc.poll() is None:
        if any(p.name.endswith(".tmp") for p in folder.iterdir()):
            return
        time.sleep(0.02)


@pytest.mark.parametrize("sig, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)], ids=["SIGINT", "SIGTERM"])
def test_ctrl_c_and_sigterm_print_one_line_and_exit_128_plus_the_signal(tmp_path, sig, status):
    """Ctrl-C (130) and a plain ``kill`` or ``timeout`` (SIGTERM, 143): one line, nothing left."""
    (tmp_path / "rig.toml").write_text(HEAD + motion("30 s", "1 kHz"), encoding="utf-8")
    proc = _start(("run", "rig.toml", "--out", "out", "--no-plots"), tmp_path, stdout=subprocess.PIPE,
                  stderr=subprocess.PIPE)
    _wait_for_start(tmp_path, proc)
    proc.send_signal(sig)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == status, err
    assert err.strip().splitlines() == ["hexadyn: interrupted; no output was left behind"], err
    assert sorted(os.listdir(tmp_path)) == ["rig.toml"]


def test_closed_pipe_ends_quietly(tmp_path):
    proc = _start(("check", EXAMPLES / "payload_and_loads.toml"), tmp_path, stdout=subprocess.PIPE,
                  stderr=subprocess.PIPE)
    proc.stdout.close()  # the reader went away (like `| head -0`)
    with proc.stderr:
        err = proc.stderr.read()
    proc.wait(timeout=120)
    assert proc.returncode == 128 + signal.SIGPIPE, err
    assert err == "", err


COMPLETE = ["config.toml", "legs.csv", "summary.json"]


def _complete_or_absent(folder: Path, n_rows: int) -> str:
    out = folder / "out"
    if not out.exists():
        return "absent"
    assert sorted(os.listdir(out)) == COMPLETE
    with open(out / "legs.csv", encoding="utf-8") as fh:
        assert sum(1 for _ in fh) == n_rows + 1
    return "complete"


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL], ids=["SIGINT", "SIGKILL"])
def test_killed_runs_leave_out_absent_or_complete_and_a_rerun_succeeds(tmp_path, sig):
    """Kill a run that writes ~10 MB at a random moment (seeded): --out is absent or complete;
    a stale temporary folder (SIGKILL) is cleaned up by the next run into the same --out."""
    n = 10_001
    (tmp_path / "rig.toml").write_text(HEAD + motion("10 s", "1 kHz"), encoding="utf-8")
    rng = random.Random(12 + int(sig))
    outcomes = []
    for attempt in range(3):
        proc = _start(("run", "rig.toml", "--out", "out", "--no-plots"), tmp_path, stdout=subprocess.DEVNULL,
                      stderr=subprocess.PIPE)
        _wait_for_start(tmp_path, proc)
        time.sleep(rng.uniform(0.0, 1.5))
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=120)
        outcome = _complete_or_absent(tmp_path, n)
        outcomes.append((proc.returncode, outcome))
        if sig == signal.SIGINT and proc.returncode == 130:
            assert outcome == "absent" and err.strip() == "hexadyn: interrupted; no output was left behind", err
            # (done<k>: an earlier attempt's complete output, moved aside by this test)
            assert sorted(p for p in os.listdir(tmp_path) if not p.startswith("done")) == ["rig.toml"]
        if outcome == "complete":
            (tmp_path / "out").rename(tmp_path / f"done{attempt}")
    res = run_hexadyn("run", "rig.toml", "--out", "out", "--no-plots", cwd=tmp_path)
    assert res.returncode == 0, (outcomes, res.stderr)
    assert _complete_or_absent(tmp_path, n) == "complete"
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")], os.listdir(tmp_path)


def _processes_naming(text: str) -> list[int]:
    """Pids of live processes whose command line contains ``text``."""
    pids = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                cmd = (entry / "cmdline").read_bytes()
                state = (entry / "stat").read_text().split(") ")[-1][:1]
            except OSError:
                continue
            if text.encode() in cmd and state != "Z":
                pids.append(int(entry.name))
    return pids


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reproduce forks its figure drawing on Linux")
def test_sigterm_while_reproduce_draws_in_child_processes_leaves_nothing_behind(tmp_path):
    """reproduce draws its figures in forked children: a SIGTERM to the command alone (not its
    process group) at any moment exits 143 with nothing left, or lets a published run finish;
    no child outlives it."""
    rng = random.Random(2015)
    for attempt in range(4):
        out = tmp_path / f"out{attempt}"
        proc = _start(("reproduce", "tanaka2015", "--out", out), tmp_path, stdout=subprocess.DEVNULL,
                      stderr=subprocess.PIPE)
        _wait_for_start(tmp_path, proc)
        time.sleep(rng.uniform(0.1, 0.9))
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
        if proc.returncode == 143:
            assert err.strip() == "hexadyn: interrupted; no output was left behind", err
            assert not out.exists()
        else:
            assert proc.returncode == 0, err
            assert len(os.listdir(out)) == 11
        assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]
        deadline = time.monotonic() + 5.0
        while _processes_naming(str(out)) and time.monotonic() < deadline:
            time.sleep(0.05)
        assert _processes_naming(str(out)) == []
