"""ConfigError, and finding a problem in the file: dotted keys, their lines, valid-key hints.

Every problem in a config or sweep file becomes a :class:`ConfigError` whose message starts
with ``FILE: key.path (line N):``, so a user can go straight to it.
"""

from __future__ import annotations

import difflib
import re
import typing
from typing import Any

from pydantic import BaseModel, ValidationError

from ...errors import HexadynError

__all__ = ["ConfigError"]


class ConfigError(HexadynError, ValueError):
    """A config file is missing, unreadable or invalid.

    ``str(error)`` is one line, ``FILE: key.path: what is wrong``; ``problems`` lists every
    problem found (the message shows the first and counts the rest).
    """

    def __init__(self, message: str, problems: typing.Sequence[str] | None = None):
        self.problems = list(problems) if problems else [message]
        extra = len(self.problems) - 1
        if extra > 0:
            message = f"{message} (and {extra} more problem{'s' if extra > 1 else ''}; run 'hexadyn check' to list them)"
        super().__init__(message)


def _show(value: Any) -> str:
    """A bad value as a message shows it: 'a table', 'a list of 3', "str 'abc'"."""
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    return f"{type(value).__name__} {value!r}"


def _problems(exc: ValidationError, where: str, lines, root: type[BaseModel], prefix=()):
    """(first message, every message) of a pydantic error, each located by :func:`_located`.

    ``root`` is the model validated; ``prefix`` the keys above it in the file (``("units",)``).
    """
    out = []
    for err in exc.errors(include_url=False):
        loc = tuple(prefix) + tuple(err["loc"])
        msg = err["msg"]
        for lead in ("Value error, ", "Assertion failed, "):
            if msg.startswith(lead):
                msg = msg[len(lead):]
        if err["type"] == "extra_forbidden":
            valid = _valid_keys(root, loc[len(prefix):-1])
            close = difflib.get_close_matches(str(loc[-1]), valid, n=1)
            hint = f"did you mean {close[0]!r}? " if close else ""
            msg = f"unknown key; {hint}valid keys here: {', '.join(valid)}"
        elif err["type"] == "missing":
            msg = "missing (required)"
        elif err["type"] == "literal_error":
            msg = f"{msg}, got {err.get('input')!r}"
        elif err["type"] in ("string_type", "int_type", "bool_type", "dict_type", "model_type", "list_type", "float_type"):
            msg = f"{msg}, got {_show(err.get('input'))}"
        key = _dotted(loc)
        out.append(_located(where, key, lines, msg))
    return out[0], out


def _dotted(loc) -> str:
    s = ""
    for part in loc:
        if isinstance(part, int):
            s += f"[{part}]"
        else:
            s += ("." if s else "") + str(part)
    return s


def _located(where: str, key: str, lines, msg: str) -> str:
    """'FILE: key (line N): msg' (the line where :func:`_find_line` finds the key)."""
    line = _find_line(lines, key) if key else None
    at = f" (line {line})" if line else ""
    sep = "" if msg.startswith("[") else ": "
    return f"{where}: {key}{at}{sep}{msg}" if key else f"{where}: {msg}"


def _find_line(lines, key: str) -> int | None:
    """Best-effort 1-based line of ``key`` (dotted, list indices stripped) in the TOML text."""
    parts = [re.sub(r"\[\d+\]", "", k) for k in key.split(".")]
    parts = [k for k in parts if k]
    if not parts:
        return None
    table: list[str] = []
    last = parts[-1]
    found = None
    for n, raw in enumerate(lines, 1):
        s = raw.split("#", 1)[0].strip()
        m = re.match(r"^\[\[?\s*([^\]]+?)\s*\]\]?$", s)
        if m:
            table = [t.strip().strip('"') for t in m.group(1).split(".")]
            if table == parts:
                return n
            continue
        m = re.match(r'^"?([A-Za-z0-9_\-.]+)"?\s*=', s)
        if m:
            full = table + [t.strip() for t in m.group(1).split(".")]
            if full == parts:
                return n
            if full[-1] == last and found is None and full[: len(parts) - 1] == parts[:-1][: len(full) - 1]:
                found = n
    if found is None and len(parts) > 1:
        return _find_line(lines, ".".join(parts[:-1]))
    return found


def _valid_keys(model, loc) -> list[str]:
    """The keys of the table at ``loc`` (a pydantic loc) below ``model``."""
    cls = model
    for part in loc:
        if isinstance(part, int):
            continue
        info = cls.model_fields.get(part)
        if info is None:
            break
        nxt = _model_in(info.annotation)
        if nxt is None:
            break
        cls = nxt
    return list(cls.model_fields)


def _model_in(tp):
    if isinstance(tp, type) and issubclass(tp, BaseModel):
        return tp
    for arg in typing.get_args(tp):
        found = _model_in(arg)
        if found is not None:
            return found
    return None


def _wrap(where, lines, key, exc) -> ConfigError:
    """A library error as a ConfigError at ``key``, moving a leading 'field:' into the key."""
    msg = str(exc)
    m = re.match(r"^([A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])?): (.*)$", msg, re.S)
    if m and not key.endswith(m.group(1)):
        key, msg = f"{key}.{m.group(1)}", m.group(2)
    return ConfigError(_located(where, key, lines, msg))


def _strip_owner(exc: Exception, owner: str) -> str:
    """'LegModel.piston_mass: leg 3 ...' -> 'piston_mass: leg 3 ...' (the key is the config's)."""
    msg = str(exc)
    return msg[len(owner) + 1:] if msg.startswith(owner + ".") else msg
