"""Boundary helpers: turn user input into clean float64 arrays, or say what is wrong.

Validation happens once, here, at the public boundary; the kernels trust their input.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .errors import ModelError, ShapeError, _plain
from .units import si

__all__ = ["as_array", "as_batch", "as_limits", "per_leg", "per_leg_pairs"]


def _describe(shape) -> str:
    parts = ["N" if s is None else str(s) for s in shape]
    return f"({parts[0]},)" if len(parts) == 1 else "(" + ", ".join(parts) + ")"


def as_array(value: ArrayLike, shape: tuple[int, ...], name: str, *, dim: str | None = None) -> np.ndarray:
    """Return ``value`` as a finite, C-contiguous float64 array of exactly ``shape``.

    ``dim`` (one of :data:`hexadyn.units.DIMENSIONS`): a pint Quantity is converted to SI.
    """
    if dim is not None:
        value = si(value, dim, name)
    try:
        arr = np.array(value, dtype=np.float64, copy=True)
    except (TypeError, ValueError) as exc:
        raise ShapeError(f"{name}: expected numbers of shape {_describe(shape)}, got {_plain(value)}") from exc
    if arr.shape != tuple(shape):
        raise ShapeError(f"{name}: expected shape {_describe(shape)}, got {arr.shape}")
    _check_finite(arr, name)
    return np.ascontiguousarray(arr)


def as_batch(value: ArrayLike, row_shape: tuple[int, ...], name: str, *, dim: str | None = None) -> tuple[np.ndarray, bool]:
    """Return ``(batch, single)``: ``value`` as a finite float64 array of shape (N, *row_shape).

    A value of exactly ``row_shape`` is a single sample: it is returned as a batch of one and
    ``single`` is True, so the caller can hand a single result back.  ``dim``: a pint
    Quantity is converted to SI (see :func:`as_array`).
    """
    if dim is not None:
        value = si(value, dim, name)
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ShapeError(
            f"{name}: expected numbers of shape {_describe(row_shape)} or "
            f"{_describe((None, *row_shape))}, got {_plain(value)}"
        ) from exc
    single = arr.shape == tuple(row_shape)
    _check_finite(arr, name)
    if single:
        arr = arr[None]
    elif arr.ndim != len(row_shape) + 1 or arr.shape[1:] != tuple(row_shape) or arr.shape[0] == 0:
        raise ShapeError(
            f"{name}: expected shape {_describe(row_shape)} or {_describe((None, *row_shape))} "
            f"with N >= 1, got {np.shape(value)}"
        )
    return np.ascontiguousarray(arr), single


def _check_finite(arr: np.ndarray, name: str) -> None:
    if not np.all(np.isfinite(arr)):
        bad = np.argwhere(~np.isfinite(arr))[0]
        where = "[" + ", ".join(str(int(i)) for i in bad) + "]"
        raise ShapeError(f"{name}: every value must be finite; {name}{where} is {arr[tuple(bad)]}")


def per_leg(owner: str, name: str, value, unit: str, *, positive=False, nonneg=False, at_most=None,
            dim: str | None = None) -> np.ndarray:
    """One value for every leg, or six (leg 1 first), as a read-only (6,) float array.

    Errors (:class:`~hexadyn.errors.ModelError`) name ``owner.name``, the leg and the rule.
    ``dim``: a pint Quantity is converted to SI (see :func:`as_array`).
    """
    if dim is not None:
        value = si(value, dim, f"{owner}.{name}")
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}.{name}: expected a number in {unit} or one per leg, got {_plain(value)}") from None
    if arr.ndim == 0:
        arr = np.full(6, float(arr))
    if arr.shape != (6,):
        raise ModelError(f"{owner}.{name}: expected one value or one per leg (6,), got shape {arr.shape}")
    for i, x in enumerate(arr):
        if not np.isfinite(x):
            raise ModelError(f"{owner}.{name}: leg {i + 1} is {float(x)}; must be finite")
        if positive and x <= 0:
            raise ModelError(f"{owner}.{name}: leg {i + 1} is {_plain(x)} {unit}; must be > 0")
        if nonneg and x < 0:
            raise ModelError(f"{owner}.{name}: leg {i + 1} is {_plain(x)} {unit}; must be >= 0")
        if at_most is not None and x > at_most:
            raise ModelError(f"{owner}.{name}: leg {i + 1} is {_plain(x)}; must be <= {at_most}")
    arr.flags.writeable = False
    return arr


def as_limits(limits: ArrayLike) -> np.ndarray:
    """Leg length limits as a (6, 2) array of (min, max) [m]: one row for all legs, or one per leg."""
    try:
        arr = np.asarray(limits, dtype=np.float64)
    except (TypeError, ValueError):
        raise ModelError(f"leg_limits: expected (min, max) in m, or one such row per leg, got {_plain(limits)}") from None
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
    try:
        arr = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ModelError(f"{owner}.{name}: expected {unit} as a number, a {labels} pair or (6, 2), got {value!r}") from None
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
