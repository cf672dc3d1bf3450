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

__all__ = ["atomic_path", "write_text", "write_dataframe", "write_columns_csv", "umask"]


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


def write_columns_csv(columns, path: str | PathLike) -> None:
    """Write equal-length 1-D columns (name -> array) as CSV, atomically, without pandas.

    The bytes pandas writes for their DataFrame with :func:`write_dataframe` (``index=False``,
    ``float_format="%.17g"``): floats with 17 significant digits (they read back bit for bit),
    NaN as an empty field, booleans as True/False, a header row, ``os.linesep`` line ends
    (``tests/test_files.py`` compares the two).  For the commands that need no other pandas
    (importing it costs half a second).
    """
    import csv

    import numpy as np

    text = []
    for values in columns.values():
        v = np.asarray(values)
        if v.dtype == np.bool_:
            text.append(np.where(v, "True", "False"))
        elif v.dtype.kind == "f":
            cells = np.char.mod("%.17g", v).astype(object)
            cells[np.isnan(v)] = ""
            text.append(cells)
        else:
            text.append(v.astype(str))
    with atomic_path(path) as tmp, open(tmp, "w", newline="", encoding="utf-8") as fh:
        out = csv.writer(fh, lineterminator=os.linesep)
        out.writerow(list(columns))
        out.writerows(zip(*text))

