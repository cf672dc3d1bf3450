"""CSV files named in a config (motion, load, leg forces): their columns in SI, problems located.

The reading itself is :func:`hexadyn.units.read_columns`, shared with ``Motion.from_csv``;
this module resolves the file against the config's folder and turns its errors into
:class:`~.errors.ConfigError` at the config key that names the file (or its units).
"""

from __future__ import annotations

from pathlib import Path

from ...units import ColumnError, read_columns
from .errors import ConfigError, _located

#: Other names of CSV columns (lower case) in config files' motion, load and leg-force files.
CSV_ALIASES = {"t": "time", "surge": "x", "sway": "y", "heave": "z"}


def _read_columns(file: str, declared, dims, where, lines, section, base: Path, *, key=None, required=(), expected=""):
    """Columns of ``file`` named in ``dims`` in SI (:func:`hexadyn.units.read_columns`).

    A problem is a ConfigError at ``key`` (default ``{section}.file``), or at
    ``{section}.units`` if the declared units are at fault.
    """
    path = Path(file)
    if not path.is_absolute():
        path = base / path
    try:
        return read_columns(path, dims, name=file, aliases=CSV_ALIASES, declared=declared,
                            declared_at=f"{section}.units", required=required, expected=expected)
    except ColumnError as exc:
        at = f"{section}.units" if exc.about == "units" else (key or f"{section}.file")
        raise ConfigError(_located(where, at, lines, str(exc))) from None
