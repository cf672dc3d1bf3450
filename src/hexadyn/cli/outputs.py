"""The output folder of a command: written whole or not at all, and the errors on the way.

:func:`output_folder` gives a command a temporary folder beside ``--out`` and moves its files
into ``--out`` only when the command succeeds; a failed or interrupted run leaves neither
the files nor the folders ``--out`` would have created, and a stale temporary folder of a
killed run is removed by the next run into the same ``--out``.  :class:`Forks` writes a
command's files in forked child processes (``reproduce``'s tables and figures).
"""

from __future__ import annotations

import os
import shutil
from contextlib import contextmanager
from pathlib import Path

from ..errors import HexadynError

__all__ = ["CliError", "output_folder", "written_line", "published", "Forks"]

#: Set once an output folder has been moved into place (see :func:`published`).
_PUBLISHED = [False]


def published() -> bool:
    """True once the running command's output is in place: an interrupt must not then say that
    nothing was left behind (the CLI lets the command finish instead)."""
    return _PUBLISHED[0]


class CliError(HexadynError, ValueError):
    """A bad command-line argument (an output folder in the way, a bad option value)."""


def _check_out(out: Path, force: bool) -> Path:
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise CliError(f"--out {out}: exists and is not a folder")
    if out.is_dir() and any(out.iterdir()) and not force:
        raise CliError(f"--out {out}: folder exists and is not empty; pass --force to overwrite its files")
    return out


@contextmanager
def output_folder(out: Path, force: bool):
    """Yield a temporary sibling folder; on success move its files into ``out``.

    A new (or empty) ``out`` is created by renaming the temporary folder; with ``--force`` an
    existing folder gets each file replaced atomically (other files are kept).  On failure or
    interrupt nothing is left behind: the temporary folder is removed, ``out`` is untouched,
    and the parent folders this run created for ``out`` are removed again.  Temporary folders
    of earlier runs into the same ``out`` that were killed (their process is gone) are removed
    first.  An operating-system error about the temporary folder is reported on ``--out``.
    """
    out = _check_out(out, force)
    created = _make_parents(out.parent, out)
    tmp = None
    try:
        _remove_stale(out)
        import secrets

        # named before it exists, so that an interrupt at any moment leaves nothing behind
        tmp = out.parent / f".{out.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
        try:
            tmp.mkdir(mode=0o700)
        except OSError as exc:
            raise CliError(f"--out {out}: cannot create the output folder in {out.parent} "
                           f"({exc.strerror or exc})") from None
        yield tmp
        _publish_modes(tmp)
        if out.is_dir() and not any(out.iterdir()):
            out.rmdir()
        if not out.exists():
            os.rename(tmp, out)
            _PUBLISHED[0] = True
        else:
            for f in sorted(tmp.iterdir()):
                os.replace(f, out / f.name)
                _PUBLISHED[0] = True
            tmp.rmdir()
    except OSError as exc:
        _discard(tmp, created)
        if isinstance(exc, BrokenPipeError) or tmp is None:
            raise
        message = _on_out(exc, tmp, out)
        if message is None:
            raise
        raise CliError(message) from None
    except BaseException:
        _discard(tmp, created)
        raise


def _make_parents(folder: Path, out: Path) -> list[Path]:
    """Create ``folder`` and its missing parents; return the ones created, deepest first."""
    missing = []
    p = folder
    while not p.exists() and p != p.parent:
        missing.append(p)
        p = p.parent
    made = []
    try:
        for d in reversed(missing):
            made.insert(0, d)  # before it exists: an interrupt in mkdir still removes it
            d.mkdir(exist_ok=True)
    except OSError as exc:
        _discard(None, made)
        raise CliError(f"--out {out}: cannot create the folder {d} ({exc.strerror or exc})") from None
    return made


def _discard(tmp: Path | None, created: list[Path]) -> None:
    """Remove the temporary folder and the (still empty) parents this run created."""
    if tmp is not None:
        shutil.rmtree(tmp, ignore_errors=True)
    for d in created:
        try:
            d.rmdir()
        except FileNotFoundError:
            continue
        except OSError:  # not empty: someone else's files are in it now
            break


def _pid_alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except OSError:  # exists, owned by someone else
        return True
    return True


#: Age after which a temporary output folder that names no process is taken for stale [s].
STALE_AFTER = 600.0


def _remove_stale(out: Path) -> None:
    """Remove ``.<out>.<pid>.<random>.tmp`` folders whose process is gone (a killed run), and
    older ``.<out>.<random>.tmp`` folders (no pid) untouched for :data:`STALE_AFTER` seconds."""
    import time

    prefix = f".{out.name}."
    try:
        candidates = [p for p in out.parent.iterdir()
                      if p.name.startswith(prefix) and p.name.endswith(".tmp") and p.is_dir()]
    except OSError:
        return
    for p in candidates:
        middle = p.name[len(prefix):-len(".tmp")]
        pid, _, rest = middle.partition(".")
        try:
            stale = (not _pid_alive(int(pid))) if pid.isdigit() and rest else \
                time.time() - p.stat().st_mtime > STALE_AFTER
        except OSError:
            continue
        if stale:
            shutil.rmtree(p, ignore_errors=True)


def _on_out(exc: OSError, tmp: Path, out: Path) -> str | None:
    """The message of an OS error about the temporary folder, told about ``out`` instead."""
    name = exc.filename
    if name is None:
        return None
    try:
        rel = Path(os.fspath(name)).resolve().relative_to(tmp.resolve())
    except (ValueError, OSError, TypeError):
        return None
    parts = [part for part in rel.parts]
    if parts and parts[-1].startswith(".") and parts[-1].endswith(".tmp"):  # an atomic write's temporary file
        parts[-1] = parts[-1][1:].rsplit(".", 2)[0]
    where = f"{out}/{'/'.join(parts)}" if parts else str(out)
    return f"--out {out}: cannot write {where} ({exc.strerror or exc})"


def _publish_modes(folder: Path) -> None:
    """Give the folder the mode the umask allows (mkdtemp makes it private)."""
    from .._files import umask

    folder.chmod(0o777 & ~umask())


def written_line(out: Path, names, started: float | None = None) -> str:
    """The last line of a command that wrote files: how many, where, how long, which."""
    import time

    names = sorted(names)
    took = f" in {time.perf_counter() - started:.2f} s" if started is not None else ""
    return f"wrote {len(names)} file{'s' if len(names) != 1 else ''} to {out}{took}: {', '.join(names)}"


def _can_fork() -> bool:
    """Forking is safe here: Linux (macOS frameworks may not survive a fork), and no other
    thread (a lock another thread holds stays held in the child)."""
    import sys
    import threading

    return hasattr(os, "fork") and sys.platform.startswith("linux") and threading.active_count() == 1


def _fork(task) -> int:
    """Run ``task()`` in a forked child process; return its pid.

    The child writes nothing to stdout or stderr, dies at once on SIGINT or SIGTERM (the
    parent cleans up; the two are blocked across the fork, so that the parent's handler never
    runs in the child), and leaves by ``os._exit``: status 0 if the task returned, 1 if it
    raised; none of this process's clean-up runs in it.
    """
    import signal
    import sys

    sys.stdout.flush()
    sys.stderr.flush()
    signals = {signal.SIGINT, signal.SIGTERM}
    signal.pthread_sigmask(signal.SIG_BLOCK, signals)  # none may run this process's handler in the child
    try:
        pid = os.fork()
    except BaseException:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, signals)
        raise
    if pid:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, signals)  # one that came meanwhile is handled now
        return pid
    status = 1
    try:
        for sig in signals:
            signal.signal(sig, signal.SIG_DFL)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, signals)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        task()
        status = 0
    finally:
        os._exit(status)


class Forks:
    """Independent tasks that write files, each run in a forked child process where forking
    is safe (:func:`_can_fork`), else at once in this process.

    ``with Forks() as forks:`` then ``forks.start(task)`` for each task, and ``forks.wait(done)``
    to wait for them all, calling ``done()`` here as each finishes.  A task that failed in its
    child is run again here, so that its error is raised as if it had run here (the tasks write
    files into a command's temporary output folder: running one twice only writes its files
    again).  An error or interrupt in the block kills the children and waits for them before
    it propagates, so that no child still writes when the temporary folder is removed.
    """

    def __init__(self):
        self._children: dict[int, object] = {}
        self._finished = 0  # tasks run here by start(), not yet reported to done()

    def __enter__(self) -> "Forks":
        return self

    def start(self, task) -> None:
        if _can_fork():
            self._children[_fork(task)] = task
        else:
            task()
            self._finished += 1

    def wait(self, done=lambda: None) -> None:
        for _ in range(self._finished):
            done()
        self._finished = 0
        failed = []
        for pid in list(self._children):
            _, status = os.waitpid(pid, 0)
            task = self._children.pop(pid)
            if status == 0:
                done()
            else:
                failed.append(task)
        for task in failed:
            task()
            done()

    def __exit__(self, *exc) -> None:
        import signal

        for pid in self._children:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        for pid in self._children:
            try:
                os.waitpid(pid, 0)
            except ChildProcessError:
                pass
        self._children.clear()


def _names(folder: Path) -> list[str]:
    return sorted(p.name for p in Path(folder).iterdir())
