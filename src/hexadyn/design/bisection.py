"""Bisection on a monotone limit: the one search behind travel ranges, inscribed shapes and envelopes.

Every "largest value the limits allow" in :mod:`hexadyn.design` is found the same way: a
value known to pass, one known (or supposed) to fail, and halving the bracket until it is
narrow enough.  The search assumes the limit is monotone: once a value fails, every larger
one fails too.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["bisect_limit", "failing"]


def bisect_limit(
    violation: Callable[[float], Any],
    lo: float,
    hi: float,
    *,
    atol: float = 0.0,
    rtol: float = 0.0,
) -> tuple[float, Any]:
    """Largest passing value in ``[lo, hi]``, by bisection, and what fails just above it.

    Parameters
    ----------
    violation : callable
        ``violation(x)`` is None when ``x`` passes, else what fails there (a limit's name,
        or any other non-None value).
    lo, hi : float
        The bracket: ``lo`` passes (it is not tested), ``hi`` is taken to fail (not tested).
    atol, rtol : float
        Stop when ``hi - lo <= atol + rtol * hi`` (absolute, relative to ``hi``).

    Returns
    -------
    value : float
        The last passing value (``lo`` itself if no midpoint passed).
    reason : object
        ``violation`` at the final ``hi``: None if no midpoint failed (``hi`` was never
        tested; the caller knows why it fails).
    """
    reason = None
    while hi - lo > (atol + rtol * hi if rtol else atol):
        mid = 0.5 * (lo + hi)
        if not lo < mid < hi:  # no float between them: a tolerance below the resolution ends here
            break
        v = violation(mid)
        if v is None:
            lo = mid
        else:
            hi, reason = mid, v
    return lo, reason


def failing(passes: Callable[[float], bool]) -> Callable[[float], bool | None]:
    """``passes(x) -> bool`` as a ``violation(x)`` for :func:`bisect_limit` (None or True)."""
    return lambda x: None if passes(x) else True
