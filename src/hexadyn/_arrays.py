"""Boundary helpers: turn user input into clean float64 arrays, or say what is wrong.

Validation happens once, here, at the public boundary; the kernels trust their input.  Every
helper takes the argument's ``name`` (used in each message) and the error family to raise
(``error=``, a :class:`~hexadyn.errors.ArgumentError` subclass; wrong kinds of value raise
its TypeError variant, :func:`~hexadyn.errors.type_error_for`).  The checks, in order:

* **type**: real numbers only.  Strings, booleans, ``None`` (as a scalar), objects and
  complex numbers are refused (complex is refused, not cast with a warning); integers too
  large for a float (``10**400``) are refused, not an :class:`OverflowError`;
* **shape**: exactly the given shape (``None`` in a shape matches any length >= 1);
* **finite**: no NaN or infinity, the first bad element named;
* **range**: ``gt``/``ge``/``lt``/``le`` bounds, the first bad element named;
* **dimension** (``dim=``, one of :data:`hexadyn.units.DIMENSIONS`): a pint ``Quantity`` is
  converted to SI after checking its dimension.  A Quantity given where no dimension is
  declared is refused rather than stripped of its unit;
* **size**: :func:`check_memory` refuses a request whose arrays would not fit in the memory
  budget (default :data:`DEFAULT_BUDGET_FRACTION` of the machine's memory, settable by
  ``HEXADYN_MEMORY_BUDGET`` or :func:`set_memory_budget`), before anything is allocated.
"""

from __future__ import annotations

import math
import os
import re
from contextlib import contextmanager
from numbers import Integral, Real

import numpy as np
from numpy.typing import ArrayLike

from .errors import (
    ArgumentError,
    MemoryBudgetError,
    ModelError,
    ShapeError,
    _plain,
    type_error_for,
)
from .units import DIMENSIONS, _a, _holds_quantity, _is_quantity, si

__all__ = [
    "as_array",
    "as_batch",
    "as_float",
    "as_int",
    "as_bool",
    "as_choice",
    "as_names",
    "as_instance",
    "as_limits",
    "per_leg",
    "per_leg_pairs",
    "rewrap",
    "sample_count",
    "check_memory",
    "memory_budget",
    "set_memory_budget",
    "budget",
    "parse_bytes",
    "format_bytes",
    "DEFAULT_BUDGET_FRACTION",
    "BUDGET_VARIABLE",
]

#: Default memory budget, as a fraction of the machine's physical memory.
DEFAULT_BUDGET_FRACTION = 0.5
#: Environment variable that sets the budget: bytes with a unit (``"4 GiB"``) or a share
#: of the machine's memory (``"25%"``).
BUDGET_VARIABLE = "HEXADYN_MEMORY_BUDGET"
#: Largest sample count any request may ask for, whatever the budget (fits an int64 index).
MAX_SAMPLES = 2**53
#: Largest sample count a config's motion may have when it is streamed (``hexadyn run`` and
#: ``check``, whose memory does not grow with it): about 20 minutes of inverse dynamics at a
#: million samples a second, 400 GB of Parquet table.  Beyond it a motion is almost surely a
#: slip of unit (``100 kHz`` for ``100 Hz``), refused before anything runs.
MAX_STREAMED_SAMPLES = 10**9


# -- messages ------------------------------------------------------------------------------
def _describe(shape) -> str:
    parts = ["N" if s is None else str(s) for s in shape]
    return f"({parts[0]},)" if len(parts) == 1 else "(" + ", ".join(parts) + ")"


def _given(value, limit: int = 60) -> str:
    """A short repr of what the user gave, for messages."""
    if isinstance(value, np.ndarray):
        text = f"an array of shape {value.shape} and dtype {value.dtype}"
        return text if value.size > 6 else f"{text}: {value.tolist()!r}"[: limit + 40]
    try:
        text = _plain(value)
    except Exception:  # a broken __repr__ must not hide the real problem
        text = f"<{type(value).__name__}>"
    if isinstance(value, Integral) and not isinstance(value, bool) and len(text) > 20:
        return f"the integer {text[:6]}... ({len(text)} digits)"
    return text if len(text) <= limit else text[: limit - 3] + "..."


def _unit_text(unit: str | None) -> str:
    return f" {unit}" if unit else ""


def _in_unit(unit: str | None) -> str:
    return f" in {unit}" if unit else ""


def _dim_unit(dim: str | None) -> str | None:
    return None if dim is None else (DIMENSIONS.get(dim) or None)


# -- pint quantities (the hook for units in the API) -----------------------------------------
def _quantity_free(value, name: str, dim: str | None, error):
    """``value`` with its pint Quantities in SI (:func:`hexadyn.units.si`, the one conversion).

    With ``dim`` None the argument takes plain numbers: a dimensionless Quantity gives its
    magnitude, any other Quantity is refused (a unit is never dropped silently).
    """
    if dim is not None:
        return si(value, dim, name, error=error)
    if not _holds_quantity(value):
        return value
    if _is_quantity(value) and value.dimensionless:
        return value.to("dimensionless").magnitude
    unit = f"in {value.units}" if _is_quantity(value) else "with a unit"
    raise type_error_for(error)(f"{name}: got a quantity {unit}; this argument takes plain numbers in SI units")


# -- conversion ------------------------------------------------------------------------------
def _real_array(value, name: str, expected: str, error, dim: str | None) -> np.ndarray:
    """``value`` as a new float64 array, refusing everything that is not real numbers."""
    type_error = type_error_for(error)
    value = _quantity_free(value, name, dim, error)
    if value is None or isinstance(value, (str, bytes, bool, np.bool_, dict, set)):
        what = "None" if value is None or isinstance(value, str) else f"{type(value).__name__} {_given(value)}"
        what = _given(value) if isinstance(value, str) else what
        raise type_error(f"{name}: expected {expected}, got {what}")
    try:
        raw = np.asarray(value)
    except (ValueError, TypeError, OverflowError):  # ragged nesting, odd objects
        raise error(f"{name}: expected {expected}, got {_given(value)} (not a regular array of numbers)") from None
    kind = raw.dtype.kind
    if kind == "c":
        raise type_error(f"{name}: expected {expected}, got complex numbers (only real ones are accepted): {_given(value)}")
    if kind in "USVMmb":
        label = {"U": "strings", "S": "bytes", "V": "raw records", "M": "dates", "m": "time deltas", "b": "booleans"}[kind]
        raise type_error(f"{name}: expected {expected}, got {label}: {_given(value)}")
    if kind == "O":
        for item in raw.flat:
            if isinstance(item, (complex, np.complexfloating)):
                raise type_error(f"{name}: expected {expected}, got complex numbers (only real ones are accepted): {_given(value)}")
            if item is None or isinstance(item, (str, bytes, bool, np.bool_)) or not isinstance(item, Real):
                raise type_error(f"{name}: expected {expected}, got {_given(item)} in {_given(value)}")
    try:
        return np.array(raw, dtype=np.float64, copy=True)
    except OverflowError:
        raise error(f"{name}: {_given(value)} is too large for a float (|x| must be below 1.8e308)") from None
    except (TypeError, ValueError):
        raise type_error(f"{name}: expected {expected}, got {_given(value)}") from None


def _check_shape(arr: np.ndarray, shape, name: str, error) -> None:
    wanted = _describe(shape) + (" with N >= 1" if None in shape else "")
    if (arr.ndim != len(shape) or any(s is not None and s != a for s, a in zip(shape, arr.shape))
            or any(s is None and a == 0 for s, a in zip(shape, arr.shape))):
        raise error(f"{name}: expected shape {wanted}, got {arr.shape}")


def _index(bad) -> str:
    return "[" + ", ".join(str(int(i)) for i in bad) + "]"


def _check_finite(arr: np.ndarray, name: str, error=ShapeError) -> None:
    finite = np.isfinite(arr)
    if not finite.all():
        if arr.ndim == 0:
            raise error(f"{name}: must be finite, got {float(arr)}")
        bad = np.argwhere(~finite)[0]
        raise error(f"{name}: every value must be finite; {name}{_index(bad)} is {arr[tuple(bad)]}")


def _check_range(arr: np.ndarray, name: str, error, unit, gt, ge, lt, le) -> None:
    for bound, op, sign in ((gt, np.less_equal, ">"), (ge, np.less, ">="), (lt, np.greater_equal, "<"),
                            (le, np.greater, "<=")):
        if bound is None:
            continue
        bad = op(arr, bound)
        if np.any(bad):
            if arr.ndim == 0:
                raise error(f"{name}: must be {sign} {bound:g}{_unit_text(unit)}, got {float(arr)!r}")
            where = np.argwhere(bad)[0]
            raise error(f"{name}: every value must be {sign} {bound:g}{_unit_text(unit)}; "
                        f"{name}{_index(where)} is {float(arr[tuple(where)])!r}")


def as_array(value: ArrayLike, shape: tuple, name: str, *, dim: str | None = None, error=ShapeError,
             gt=None, ge=None, lt=None, le=None, finite: bool = True) -> np.ndarray:
    """Return ``value`` as a finite, C-contiguous float64 array of exactly ``shape`` (a copy).

    Parameters
    ----------
    value : array_like or pint Quantity
    shape : tuple of int or None
        The required shape; ``None`` matches any length >= 1.
    name : str
        The argument's name, used in every message.
    dim : str, optional
        Physical dimension (a key of :data:`hexadyn.units.DIMENSIONS`): a Quantity is
        converted to its SI unit; None: plain numbers only.
    error : type
        The :class:`~hexadyn.errors.ArgumentError` subclass to raise.
    gt, ge, lt, le : float, optional
        Bounds every element must meet (in SI units).
    finite : bool
        Refuse NaN and infinities (default).
    """
    unit = _dim_unit(dim)
    expected = f"numbers{_in_unit(unit)} of shape {_describe(shape)}"
    arr = _real_array(value, name, expected, error, dim)
    _check_shape(arr, shape, name, error)
    if finite:
        _check_finite(arr, name, error)
    _check_range(arr, name, error, unit, gt, ge, lt, le)
    return np.ascontiguousarray(arr)


def as_batch(value: ArrayLike, row_shape: tuple[int, ...], name: str, *, dim: str | None = None,
             error=ShapeError, gt=None, ge=None, lt=None, le=None) -> tuple[np.ndarray, bool]:
    """Return ``(batch, single)``: ``value`` as a finite float64 array of shape (N, *row_shape).

    A value of exactly ``row_shape`` is a single sample: it is returned as a batch of one and
    ``single`` is True, so the caller can hand a single result back.  The other arguments are
    those of :func:`as_array`.
    """
    unit = _dim_unit(dim)
    expected = f"numbers{_in_unit(unit)} of shape {_describe(row_shape)} or {_describe((None, *row_shape))}"
    arr = _real_array(value, name, expected, error, dim)
    single = arr.shape == tuple(row_shape)
    if single:
        arr = arr[None]
    elif arr.ndim != len(row_shape) + 1 or arr.shape[1:] != tuple(row_shape) or arr.shape[0] == 0:
        raise error(f"{name}: expected shape {_describe(row_shape)} or {_describe((None, *row_shape))} "
                    f"with N >= 1, got {arr.shape}")
    _check_finite(arr[0] if single else arr, name, error)
    _check_range(arr, name, error, unit, gt, ge, lt, le)
    return np.ascontiguousarray(arr), single


def as_float(value, name: str, *, dim: str | None = None, unit: str | None = None, error=ArgumentError,
             gt=None, ge=None, lt=None, le=None, allow_inf: bool = False, positive: bool = False) -> float:
    """One real number (SI), range-checked: ``as_float(tol, "tol", dim="length", gt=0)``.

    ``unit`` (default: the SI unit of ``dim``) is only used in messages.  ``allow_inf`` lets
    ``+inf``/``-inf`` through (for "no limit" settings); NaN never passes.  ``positive``:
    finite and > 0, refused as "must be a positive finite number of <unit>".
    """
    unit = unit if unit is not None else _dim_unit(dim)
    if isinstance(value, np.ndarray) and value.ndim:
        raise type_error_for(error)(f"{name}: expected a number{_in_unit(unit)}, got {_given(value)}")
    arr = _real_array(value, name, f"a number{_in_unit(unit)}", error, dim)
    if arr.ndim:
        raise type_error_for(error)(f"{name}: expected a number{_in_unit(unit)}, got {_given(value)}")
    x = float(arr)
    if positive and not (math.isfinite(x) and x > 0):
        raise error(f"{name}: must be a positive finite number{' of ' + unit if unit else ''}, got {_given(value)}")
    if math.isnan(x) or (math.isinf(x) and not allow_inf):
        raise error(f"{name}: must be a finite number{_in_unit(unit)}, got {_given(value)}")
    _check_range(np.float64(x), name, error, unit, gt, ge, lt, le)
    return x


def as_int(value, name: str, *, error=ArgumentError, ge=None, le=None) -> int:
    """One integer (a float with an integral value is accepted), within ``[ge, le]`` and int64."""
    if isinstance(value, (bool, np.bool_)) or value is None or isinstance(value, (str, bytes)):
        raise type_error_for(error)(f"{name}: expected an integer, got {_given(value)}")
    if isinstance(value, Integral):
        n = int(value)
    elif isinstance(value, Real) and not isinstance(value, complex):
        x = float(value)
        if not (math.isfinite(x) and x == int(x)):
            raise error(f"{name}: expected an integer, got {_given(value)}")
        n = int(x)
    else:
        raise type_error_for(error)(f"{name}: expected an integer, got {_given(value)}")
    lo = -(2**63) if ge is None else ge
    hi = 2**63 - 1 if le is None else le
    if n < lo:
        raise error(f"{name}: must be >= {lo}, got {_given(value)}")
    if n > hi:
        raise error(f"{name}: must be <= {hi}, got {_given(value)}")
    return n


def as_bool(value, name: str, *, error=ArgumentError) -> bool:
    """A flag: True or False (numpy booleans too), nothing else."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise type_error_for(error)(f"{name}: expected True or False, got {_given(value)}")


def as_choice(value, name: str, choices, *, error=ArgumentError):
    """``value`` if it is one of ``choices`` (compared with ==), else an error listing them."""
    for choice in choices:
        if isinstance(value, type(choice)) and not isinstance(value, np.ndarray) and value == choice:
            return choice
    choices = tuple(choices)
    listed = (" or ".join(repr(c) for c in choices) if len(choices) <= 2
              else "one of " + ", ".join(repr(c) for c in choices))
    raise error(f"{name}: expected {listed}, got {_given(value)}")


def as_names(value, name: str, choices, *, error=ArgumentError, unique: bool = True,
             fold_case: bool = False) -> tuple[str, ...]:
    """One name or a sequence of names, each one of ``choices``, as a non-empty tuple.

    ``as_names("pose", "outputs", OUTPUTS) == ("pose",)``.  Anything else (None, a number, a
    mapping, a name that is not a choice, an empty sequence, or with ``unique`` a name given
    twice) is an error naming ``name`` and listing the choices.  ``fold_case``: names are
    compared (and returned) in lower case.
    """
    listed = ", ".join(repr(c) for c in choices)
    if isinstance(value, str):
        names = (value,)
    elif isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim == 1):
        names = tuple(value.tolist() if isinstance(value, np.ndarray) else value)
    else:
        raise type_error_for(error)(f"{name}: expected a name or a sequence of names from {listed}, got {_given(value)}")
    if not names:
        raise error(f"{name}: give at least one of {listed}")
    for item in names:
        if not isinstance(item, str):
            raise type_error_for(error)(f"{name}: expected names from {listed}, got {_given(item)} in {_given(value)}")
        if fold_case and item.lower() in choices:
            continue
        if item not in choices:
            raise error(f"{name}: unknown {item!r}; expected one of {listed}")
    if fold_case:
        names = tuple(n.lower() for n in names)
    if unique and len(set(names)) != len(names):
        raise error(f"{name}: {_given(value)} names one twice")
    return names


def as_instance(value, name: str, cls, *, error=ArgumentError, hint: str = ""):
    """``value`` if it is an instance of ``cls`` (a class or a tuple), else a TypeError-family error."""
    if isinstance(value, cls):
        return value
    wanted = " or ".join(_a(c.__name__) for c in (cls if isinstance(cls, tuple) else (cls,)))
    got = "None" if value is None else f"{type(value).__name__} {_given(value, 40)}"
    raise type_error_for(error)(f"{name}: expected {wanted}, got {got}{'; ' + hint if hint else ''}")


def rewrap(exc: Exception, error, prefix: str = "") -> Exception:
    """``exc`` as an ``error`` (its TypeError variant if ``exc`` is a TypeError), the message
    prefixed: ``raise rewrap(exc, ModelError, "ExternalLoad: ") from None``."""
    cls = type_error_for(error) if isinstance(exc, TypeError) else error
    return cls(prefix + str(exc))


# -- per-leg parameters and limits -----------------------------------------------------------
def per_leg(owner: str, name: str, value, unit: str, *, positive=False, nonneg=False, at_most=None,
            dim: str | None = None) -> np.ndarray:
    """One value for every leg, or six (leg 1 first), as a read-only (6,) float array.

    Errors (:class:`~hexadyn.errors.ModelError`) name ``owner.name``, the leg and the rule.
    ``dim``: a pint Quantity is converted to SI (see :func:`as_array`).
    """
    label = f"{owner}.{name}"
    arr = _real_array(value, label, f"a number in {unit} or one per leg", ModelError, dim)
    if arr.ndim == 0:
        arr = np.full(6, float(arr))
    if arr.shape != (6,):
        raise ModelError(f"{label}: expected one value or one per leg (6,), got shape {arr.shape}")
    for i, x in enumerate(arr):
        if not np.isfinite(x):
            raise ModelError(f"{label}: leg {i + 1} is {float(x)}; must be finite")
        if positive and x <= 0:
            raise ModelError(f"{label}: leg {i + 1} is {_plain(x)} {unit}; must be > 0")
        if nonneg and x < 0:
            raise ModelError(f"{label}: leg {i + 1} is {_plain(x)} {unit}; must be >= 0")
        if at_most is not None and x > at_most:
            raise ModelError(f"{label}: leg {i + 1} is {_plain(x)}; must be <= {at_most}")
    arr.flags.writeable = False
    return arr


def as_limits(limits: ArrayLike) -> np.ndarray:
    """Leg length limits as a (6, 2) array of (min, max) [m]: one row for all legs, or one per leg."""
    arr = _real_array(limits, "leg_limits", "(min, max) in m, or one such row per leg", ModelError, "length")
    if arr.shape == (2,):
        arr = np.tile(arr, (6, 1))
    if arr.shape != (6, 2):
        raise ModelError(f"leg_limits: expected shape (2,) or (6, 2), got {np.shape(limits)}")
    arr = np.ascontiguousarray(arr)
    for i in range(6):
        lo, hi = arr[i]
        if not (np.isfinite(lo) and np.isfinite(hi) and 0.0 < lo < hi):
            raise ModelError(f"leg_limits: leg {i + 1} needs 0 < min < max (finite, m), got ({_plain(lo)}, {_plain(hi)})")
    return arr


def per_leg_pairs(owner: str, name: str, value, unit: str, labels: tuple[str, str]) -> np.ndarray:
    """A non-negative pair per leg as a read-only (6, 2) array: one number for all, one pair
    ``labels`` for every leg, or one pair per leg (6, 2).  Errors name ``owner.name``."""
    arr = _real_array(value, f"{owner}.{name}", f"{unit} as a number, a {labels} pair or (6, 2)", ModelError, None)
    if arr.ndim == 0:
        arr = np.full((6, 2), float(arr))
    elif arr.shape == (2,):
        arr = np.tile(arr, (6, 1))
    if arr.shape != (6, 2):
        raise ModelError(f"{owner}.{name}: expected a number, a {labels} pair or (6, 2), got shape {arr.shape}")
    bad = np.argwhere(~(np.isfinite(arr) & (arr >= 0.0)))
    if bad.size:
        i, j = (int(v) for v in bad[0])
        raise ModelError(f"{owner}.{name}: leg {i + 1} {labels[j]} side is {float(arr[i, j])!r} {unit}; must be finite and >= 0")
    arr.flags.writeable = False
    return arr


# -- size: the memory budget -----------------------------------------------------------------
_BUDGET: int | None = None  # set_memory_budget; None: the environment, or the default
_UNITS = {"": 1, "b": 1, "kb": 10**3, "mb": 10**6, "gb": 10**9, "tb": 10**12,
          "kib": 2**10, "mib": 2**20, "gib": 2**30, "tib": 2**40, "k": 2**10, "m": 2**20, "g": 2**30, "t": 2**40}


def machine_memory() -> int:
    """Physical memory of this machine [bytes] (8 GiB if the system does not say)."""
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return 8 * 2**30


def format_bytes(n: float) -> str:
    """``74.5 GiB``, ``512 MiB``, ``1.2 kiB``, ``100 B``."""
    n = float(n)
    for unit, size in (("TiB", 2**40), ("GiB", 2**30), ("MiB", 2**20), ("kiB", 2**10)):
        if n >= size:
            value = n / size
            return f"{value:.3g} {unit}" if value < 1e4 else f"{value:.3e} {unit}"
    return f"{n:.0f} B"


def parse_bytes(text, name: str = BUDGET_VARIABLE) -> int:
    """A size in bytes from ``"4 GiB"``, ``"500 MB"``, ``"2e9"`` or ``"25%"`` (of the machine)."""
    if isinstance(text, Real) and not isinstance(text, bool):
        size = float(text)
    else:
        match = re.fullmatch(r"\s*([0-9.eE+-]+)\s*(%|[A-Za-z]*)\s*", str(text))
        try:
            number = float(match.group(1)) if match else math.nan
        except ValueError:
            number = math.nan
        unit = match.group(2).lower() if match else "?"
        if unit == "%":
            size = number / 100.0 * machine_memory()
        elif unit in _UNITS:
            size = number * _UNITS[unit]
        else:
            size = math.nan
        if not math.isfinite(size):
            raise ArgumentError(f"{name}: expected a size such as '4 GiB', '500 MB' or '25%', got {text!r}")
    if not (math.isfinite(size) and size > 0):
        raise ArgumentError(f"{name}: must be a positive size, got {text!r}")
    return int(size)


def memory_budget() -> int:
    """The memory budget in force [bytes]: :func:`set_memory_budget`, else the environment
    variable ``HEXADYN_MEMORY_BUDGET``, else :data:`DEFAULT_BUDGET_FRACTION` of the machine."""
    if _BUDGET is not None:
        return _BUDGET
    env = os.environ.get(BUDGET_VARIABLE, "").strip()
    if env:
        return parse_bytes(env)
    return int(DEFAULT_BUDGET_FRACTION * machine_memory())


def set_memory_budget(size) -> int | None:
    """Set the budget (bytes, or a string such as ``"4 GiB"``, ``"25%"``; None: the default).

    Returns the previous setting (None if there was none), so it can be restored.
    """
    global _BUDGET
    previous = _BUDGET
    _BUDGET = None if size is None else parse_bytes(size, "memory budget")
    return previous


@contextmanager
def budget(size):
    """``with budget("1 GiB"): ...``: a temporary memory budget."""
    previous = set_memory_budget(size)
    try:
        yield
    finally:
        global _BUDGET
        _BUDGET = previous


def check_memory(nbytes: float, what: str, hint: str = "") -> None:
    """Refuse, before allocating, a request needing ``nbytes``, if it exceeds the budget.

    Raises
    ------
    MemoryBudgetError
        Naming ``what`` (e.g. "1e10 samples of duration and sample_rate"), the estimated size,
        the budget and ``hint`` (what to do instead).
    """
    limit = memory_budget()
    if not nbytes <= limit:  # also refuses NaN
        source = os.environ.get(BUDGET_VARIABLE) if _BUDGET is None else None
        how = (f"{BUDGET_VARIABLE}={source}" if source else
               "set by set_memory_budget" if _BUDGET is not None else
               f"{DEFAULT_BUDGET_FRACTION:.0%} of this machine's {format_bytes(machine_memory())}; "
               f"{BUDGET_VARIABLE} sets it")
        raise MemoryBudgetError(
            f"{what} would need about {format_bytes(nbytes)}, more than the memory budget of "
            f"{format_bytes(limit)} ({how})" + (f"; {hint}" if hint else ""),
            needed=min(nbytes, 2**63 - 1), budget=limit,
        )


def sample_count(duration: float, sample_rate: float, *, bytes_per_sample: float = 0.0,
                 names=("duration", "sample_rate"), units=("s", "Hz"), error=ArgumentError,
                 hint: str = "lower the sample rate or the duration", max_samples: float = MAX_SAMPLES) -> int:
    """Number of samples ``round(duration * sample_rate) + 1`` of ``t = 0, 1/rate, ..., duration``,
    checked before anything is allocated.

    ``duration`` and ``sample_rate`` must be positive finite numbers (or pint Quantities of
    time and frequency); the count must be at most ``max_samples`` (:data:`MAX_SAMPLES`;
    :data:`MAX_STREAMED_SAMPLES` for a streamed motion), and ``count * bytes_per_sample``
    must fit in the memory budget (:func:`check_memory`).  Errors name ``names`` (e.g. the
    config keys).
    """
    d = as_float(duration, names[0], dim="time", unit=units[0], error=error, gt=0)
    r = as_float(sample_rate, names[1], dim="frequency", unit=units[1], error=error, gt=0)
    count = d * r + 1.0  # a float: 1e300 s at 1 kHz stays representable
    what = f"{count:.3g} samples ({names[0]} = {d:g} {units[0]}, {names[1]} = {r:g} {units[1]})"
    if not count <= max_samples:
        raise error(f"{what}: too many samples (at most {max_samples:.3g}); {hint}")
    if bytes_per_sample:
        check_memory(count * bytes_per_sample, what, hint)
    return int(round(d * r)) + 1

