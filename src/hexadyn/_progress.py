"""A transient progress bar on stderr (rich, imported only when a bar is shown)."""

from __future__ import annotations

from contextlib import contextmanager

__all__ = ["progress_bar"]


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
