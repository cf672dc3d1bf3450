"""Reading a config: TOML text -> validated :class:`~.schema.ConfigSpec` -> :class:`~.settings.Config`.

Validation runs twice over the file: ``[units]`` first (its defaults are the context of
every other quantity), then the whole file; every pydantic error becomes a located
:class:`~.errors.ConfigError` problem.
"""

from __future__ import annotations

import re
import tomllib
from os import PathLike
from pathlib import Path

from pydantic import ValidationError

from .build import _build
from .errors import ConfigError, _problems
from .schema import SCHEMA_VERSION, ConfigSpec, UnitsSpec
from .settings import Config

__all__ = ["load_config", "loads_config"]


def load_config(path: str | PathLike) -> Config:
    """Read, validate and build the config file ``path``.

    Raises
    ------
    ConfigError
        Naming the file, the key (and its line where it can be found) and what is wrong.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError(f"{p}: no such file") from None
    except IsADirectoryError:
        raise ConfigError(f"{p}: is a directory, not a config file") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(f"{p}: not a UTF-8 text file ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise ConfigError(f"{p}: cannot read ({exc.strerror})") from None
    return loads_config(text, path=p)


def loads_config(text: str, *, path: str | PathLike | None = None) -> Config:
    """Like :func:`load_config` for TOML ``text``; relative file names resolve against ``path``'s folder."""
    p = Path(path) if path is not None else None
    where = str(p) if p is not None else "<config>"
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc)
        m = re.search(r"\(at line (\d+), column (\d+)\)$", msg)
        if m:
            msg = f"line {m.group(1)}, column {m.group(2)}: TOML syntax error: {msg[: m.start()].strip()}"
        else:
            msg = f"TOML syntax error: {msg}"
        raise ConfigError(f"{where}: {msg}") from None
    if "schema_version" not in data:
        raise ConfigError(f"{where}: schema_version: missing; put 'schema_version = {SCHEMA_VERSION}' at the top of the file")
    lines = text.splitlines()
    raw_units = data.get("units", {})
    try:
        units_spec = UnitsSpec.model_validate(raw_units) if isinstance(raw_units, dict) else None
    except ValidationError as exc:
        raise ConfigError(*_problems(exc, where, lines, UnitsSpec, prefix=("units",))) from None
    units = {k: v for k, v in (units_spec or UnitsSpec()) if v is not None}
    try:
        spec = ConfigSpec.model_validate(data, context={"units": units})
    except ValidationError as exc:
        raise ConfigError(*_problems(exc, where, lines, ConfigSpec)) from None
    base = p.parent if p is not None else Path(".")
    return _build(spec, where, lines, base, units)
