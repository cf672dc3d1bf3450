"""cli.outputs.in_parallel: tasks that write files, in forked children where that is safe."""

from __future__ import annotations

import os
import threading
import time

import pytest

from hexadyn.cli import outputs
from hexadyn.cli.outputs import in_parallel

forks = pytest.mark.skipif(not outputs._can_fork(), reason="forking is not safe here (not Linux, or threads)")


def _writer(path, text=None):
    def task():
        path.write_text(text if text is not None else str(os.getpid()))
    return task


@forks
def test_the_first_task_runs_here_the_others_in_children(tmp_path):
    paths = [tmp_path / f"{k}.txt" for k in range(4)]
    done = []
    in_parallel([_writer(p) for p in paths], lambda: __import__("contextlib").nullcontext(lambda: done.append(1)))
    pids = [int(p.read_text()) for p in paths]
    assert pids[0] == os.getpid()
    assert len(set(pids[1:])) == 3 and os.getpid() not in pids[1:]
    assert len(done) == 4


@forks
def test_a_task_that_fails_in_its_child_is_run_again_here_for_its_error(tmp_path):
    parent = os.getpid()
    path = tmp_path / "flaky.txt"

    def flaky():  # fails in a child only: the run here succeeds
        if os.getpid() != parent:
            raise RuntimeError("child")
        path.write_text("here")

    def broken():
        raise ValueError("disk full, say")

    in_parallel([lambda: None, flaky])
    assert path.read_text() == "here"
    with pytest.raises(ValueError, match="disk full, say"):
        in_parallel([lambda: None, broken])


@forks
def test_an_error_here_kills_and_reaps_the_children_first(tmp_path):
    pid_file = tmp_path / "child.pid"

    def slow():
        pid_file.write_text(str(os.getpid()))
        time.sleep(60)
        (tmp_path / "late.txt").write_text("too late")

    def fail_here():
        for _ in range(500):
            if pid_file.exists() and pid_file.read_text():
                break
            time.sleep(0.01)
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        in_parallel([fail_here, slow])
    child = int(pid_file.read_text())
    with pytest.raises(ChildProcessError):  # reaped already: not our child any more
        os.waitpid(child, os.WNOHANG)
    with pytest.raises(ProcessLookupError):
        os.kill(child, 0)
    assert not (tmp_path / "late.txt").exists()


def test_with_another_thread_alive_everything_runs_here(tmp_path):
    stop = threading.Event()
    worker = threading.Thread(target=stop.wait)
    worker.start()
    try:
        assert not outputs._can_fork()
        paths = [tmp_path / f"{k}.txt" for k in range(3)]
        in_parallel([_writer(p) for p in paths])
        assert {int(p.read_text()) for p in paths} == {os.getpid()}
    finally:
        stop.set()
        worker.join()
