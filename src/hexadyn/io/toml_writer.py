"""A small TOML writer for config files: vectors and matrices as inline arrays.

``tomli_w`` writes every array one element per line (a 3x3 inertia takes 13 lines); a config
is easier to read and edit with ``com = [0.0, 0.0, 0.02]`` and a 6x3 joint table as one row
per line.  This writer covers what :func:`~hexadyn.io.config.dump_config` writes: tables,
arrays of tables, strings, booleans, integers, floats (shortest round-trip repr) and
(nested) arrays of those; ``None`` values are left out.
"""

from __future__ import annotations

import math
import re
from ..errors import ArgumentTypeError
from collections.abc import Mapping
from typing import Any

__all__ = ["dumps"]

#: Nested arrays up to this many characters stay on one line; longer ones get a row per line.
INLINE_WIDTH = 88
_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")
_ESCAPES = {"\\": "\\\\", '"': '\\"', "\b": "\\b", "\t": "\\t", "\n": "\\n", "\f": "\\f", "\r": "\\r"}


def _key(k: str) -> str:
    return k if _BARE_KEY.match(k) else _string(k)


def _string(s: str) -> str:
    out = []
    for ch in s:
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _scalar(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return _string(v)
    raise ArgumentTypeError(f"cannot write {type(v).__name__} {v!r} to TOML")


def _inline(v: Any) -> str:
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_inline(x) for x in v) + "]"
    if isinstance(v, Mapping):
        return "{" + ", ".join(f"{_key(k)} = {_inline(x)}" for k, x in v.items() if x is not None) + "}"
    return _scalar(v)


def _value(key: str, v: Any) -> str:
    """``key = value``: flat arrays inline; nested arrays inline if short, else a row per line."""
    text = f"{_key(key)} = {_inline(v)}"
    nested = isinstance(v, (list, tuple)) and any(isinstance(x, (list, tuple, Mapping)) for x in v)
    if len(text) <= INLINE_WIDTH or not nested:
        return text
    rows = ",\n".join(f"    {_inline(x)}" for x in v)
    return f"{_key(key)} = [\n{rows},\n]"


def _is_table_array(v: Any) -> bool:
    return isinstance(v, (list, tuple)) and bool(v) and all(isinstance(x, Mapping) for x in v)


def _table(doc: Mapping, path: tuple[str, ...], out: list[str]) -> None:
    plain = [(k, v) for k, v in doc.items() if v is not None and not isinstance(v, Mapping) and not _is_table_array(v)]
    for k, v in plain:
        out.append(_value(k, v))
    for k, v in doc.items():
        if isinstance(v, Mapping):
            sub = (*path, k)
            has_values = any(x is not None and not isinstance(x, Mapping) and not _is_table_array(x) for x in v.values())
            if has_values or not v:
                out.append("")
                out.append("[" + ".".join(map(_key, sub)) + "]")
            _table(v, sub, out)
        elif _is_table_array(v):
            sub = (*path, k)
            for item in v:
                out.append("")
                out.append("[[" + ".".join(map(_key, sub)) + "]]")
                _table(item, sub, out)


def dumps(doc: Mapping[str, Any]) -> str:
    """The TOML text of ``doc`` (a dict of tables, arrays of tables and values)."""
    out: list[str] = []
    _table(doc, (), out)
    return "\n".join(out).lstrip("\n") + "\n"
