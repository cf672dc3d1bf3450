"""cli.outputs.Forks: tasks that write files, in forked children where that is safe."""

from __future__ import annotations

import os
import threading
import time

import pytest

from hexadyn.cli import outputs
from hexadyn.cli.outputs import Forks

forks_safe = pytest.mark.skipif(not outputs._can_fork(), reason="forking is not safe here (not Linux, or threads)")


def _writer(path):
    def task():
        path.write_text(str(os.getpid()))
    return task


@forks_safe
def test_each_task_runs_in_its_own_child_and_done_is_called_here(tmp_path):
    paths = [tmp_path / f"{k}.txt" for k in range(4)]
    done = []
    with Forks() as forks:
        for p in paths:
            forks.start(_writer(p))
        forks.wait(lambda: done.append(os.getpid()))
    pids = [int(p.read_text()) for p in paths]
    assert len(set(pids)) == 4 and os.getpid() not in pids
    assert done == [os.getpid()] * 4


@forks_safe
def test_a_task_that_fails_in_its_child_is_run_again_here_for_its_error(tmp_path):
    parent = os.getpid()
    path = tmp_path / "flaky.txt"

    def flaky():  # fails in a child only: the run here succeeds
        if os.getpid() != parent:
            raise RuntimeError("child")
        path.write_text("here")

    def broken():
        raise ValueError("disk full, say")

    with Forks() as forks:
        forks.start(flaky)
        forks.wait()
    assert path.read_text() == "here"
    with pytest.raises(ValueError, match="disk full, say"), Forks() as forks:
        forks.start(broken)
        forks.wait()


@forks_safe
def test_an_error_in_the_block_kills_and_reaps_the_children_first(tmp_path):
    pid_file = tmp_path / "child.pid"

    def slow():
        pid_file.write_text(str(os.getpid()))
        time.sleep(60)
        (tmp_path / "late.txt").write_text("too late")

    with pytest.raises(KeyboardInterrupt), Forks() as forks:
        forks.start(slow)
        for _ in range(500):
            if pid_file.exists() and pid_file.read_text():
                break
            time.sleep(0.01)
        raise KeyboardInterrupt
    child = int(pid_file.read_text())
    with pytest.raises(ChildProcessError):  # reaped already: not our child any more
        os.waitpid(child, os.WNOHANG)
    with pytest.raises(ProcessLookupError):
        os.kill(child, 0)
    assert not (tmp_path / "late.txt").exists()


def test_with_another_thread_alive_each_task_runs_here_at_once(tmp_path):
    stop = threading.Event()
    worker = threading.Thread(target=stop.wait)
    worker.start()
    try:
        assert not outputs._can_fork()
        paths = [tmp_path / f"{k}.txt" for k in range(3)]
        done = []
        with Forks() as forks:
            for p in paths:
                forks.start(_writer(p))
                assert p.exists()  # run by start() itself
            forks.wait(lambda: done.append(1))
        assert {int(p.read_text()) for p in paths} == {os.getpid()}
        assert len(done) == 3
    finally:
        stop.set()
        worker.join()
