"""The edges of a run: atomic file writes and the progress bar.

Atomic writes, so a failed run never leaves a half-written file; a progress bar on stderr
(rich, imported only when a bar is shown), so long computations say how far they are.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Callable
from contextlib import contextmanager
from os import PathLike
from pathlib import Path

__all__ = ["atomic_path", "write_text", "write_dataframe", "umask", "progress_bar"]


def umask() -> int:
    """The process's file-creation mask (read without changing it for longer than a call)."""
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path: str | PathLike):
    """Yield a temporary path next to ``path``; on success rename it onto ``path``.

    If the body raises, the temporary file is removed and ``path`` is left untouched.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    os.close(fd)
    os.chmod(tmp, 0o666 & ~umask())  # mkstemp makes it private; give the usual file mode
    try:
        yield Path(tmp)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text(path: str | PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def write_with(path: str | PathLike, writer: Callable[[Path], None]) -> None:
    """Call ``writer(tmp_path)`` and move the result onto ``path`` atomically."""
    with atomic_path(path) as tmp:
        writer(tmp)


def write_dataframe(frame, path: str | PathLike, **kwargs) -> None:
    """Write a pandas DataFrame as CSV (no index, full float precision) atomically."""
    kwargs.setdefault("index", False)
    kwargs.setdefault("float_format", "%.17g")
    with atomic_path(path) as tmp:
        frame.to_csv(tmp, **kwargs)


def _no_progress(n: float = 1, description: str | None = None) -> None:
    """What :func:`progress_bar` yields when no bar is shown."""


@contextmanager
def progress_bar(total: float, description: str, *, show: bool | None = None, counts: bool = False):
    """A transient progress bar on stderr; yields ``advance(n=1, description=None)``.

    Parameters
    ----------
    total : float
        Work to do, in any unit; each ``advance(n)`` adds ``n`` done (and may rename the task).
    description : str
        What is being done, shown left of the bar.
    show : bool, optional
        True shows the bar even off a terminal, False never; None (default) only when stderr
        is a terminal.  No bar for ``total == 0``.
    counts : bool
        Show "done/total" and the time remaining (the work is a count of items), instead of
        a percentage.
    """
    if show is False or total == 0:
        yield _no_progress
        return
    from rich.console import Console

    console = Console(stderr=True)
    if show is None and not console.is_terminal:
        yield _no_progress
        return
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    columns = [TextColumn("{task.description}"), BarColumn()]
    if counts:
        columns += [MofNCompleteColumn(), TimeElapsedColumn(), TimeRemainingColumn()]
    else:
        columns += [TextColumn("{task.percentage:>3.0f}%"), TimeElapsedColumn()]
    with Progress(*columns, console=console, transient=True) as bar:
        task = bar.add_task(description, total=total)

        def advance(n: float = 1, description: str | None = None) -> None:
            bar.update(task, advance=n, **({"description": description} if description else {}))

        yield advance
