"""The singularity-crossing guard: singular poses a continuous motion passes between samples.

A motion that crosses a singular surface of the leg Jacobian changes the sign of det J there;
one that comes near it without crossing has a local maximum of the condition number.  Neither
needs a sample to land on the singular pose.  :func:`find_crossing` screens a motion on its
scan grid (:func:`~hexadyn.kinematics.sampling.scan_times`): every sign change of det J
between consecutive samples is located by bisection on the motion's own evaluation
(:meth:`~hexadyn.Motion.at`), every local maximum of the condition number refined by
golden-section search; the earliest singular pose found is reported.
"""

from __future__ import annotations

import math

import numpy as np

from .. import _kernels
from ..errors import SingularPoseError
from .inverse import cond2, kinematics_arrays
from .motion import Motion
from .sampling import scan_times

__all__ = ["find_crossing", "check_crossings"]

_CHUNK = 100_000
_GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)


def _det_cond(hexapod, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    J = kinematics_arrays(hexapod, np.ascontiguousarray(q))[3]
    det, c1 = np.empty(q.shape[0]), np.empty(q.shape[0])
    _kernels.det_cond_batch(J, det, c1)
    return det, c1, J


def _evaluate(hexapod, motion: Motion, t: np.ndarray):
    """det J and 1-norm condition number at times t (any order, duplicates allowed)."""
    uniq, inv = np.unique(t, return_inverse=True)
    det, c1, _ = _det_cond(hexapod, motion.at(uniq).pose)
    return det[inv], c1[inv]


def _bisect_sign(hexapod, motion, a, b, da):
    """Shrink brackets [a, b] (arrays) around a sign change of det J (da = det at a)."""
    span = float(motion.time[-1] - motion.time[0]) or 1.0
    for _ in range(200):
        if np.all(b - a <= 1e-12 * max(span, 1.0)):
            break
        m = 0.5 * (a + b)
        dm, _ = _evaluate(hexapod, motion, m)
        left = np.sign(dm) != np.sign(da)
        left |= dm == 0.0
        b = np.where(left, m, b)
        a = np.where(left, a, m)
        da = np.where(left, da, dm)
    return a, b


def _golden_max(hexapod, motion, a, b, iterations=30):
    """Time of the largest 1-norm condition number in each bracket [a, b], and that value."""
    x1 = b - _GOLDEN * (b - a)
    x2 = a + _GOLDEN * (b - a)
    f1 = _evaluate(hexapod, motion, x1)[1]
    f2 = _evaluate(hexapod, motion, x2)[1]
    for _ in range(iterations):
        right = f2 > f1  # the maximum lies in [x1, b]
        a = np.where(right, x1, a)
        b = np.where(right, b, x2)
        x1n = np.where(right, x2, b - _GOLDEN * (b - a))
        x2n = np.where(right, a + _GOLDEN * (b - a), x1)
        fnew = _evaluate(hexapod, motion, np.where(right, x2n, x1n))[1]
        f1, f2 = np.where(right, f2, fnew), np.where(right, fnew, f1)
        x1, x2 = x1n, x2n
    t = np.where(f1 > f2, x1, x2)
    return t, np.maximum(f1, f2)


def _screen(hexapod, motion: Motion, t: np.ndarray, q: np.ndarray, max_condition: float, screen=None):
    """(t_a, t_b, condition) of the earliest singular pose between samples t of a chunk, or None.

    ``screen``: the Jacobians (N, 6, 6) and a condition number (N,) at t, if known already.
    """
    if screen is None:
        det, c1, _ = _det_cond(hexapod, q)
    else:
        J, c1 = screen
        det = np.empty(t.size)
        _kernels.det_batch(J, det)
    found = []
    z = np.flatnonzero(~np.isfinite(c1))
    if z.size:  # a scan sample lands on a singular pose
        found.append((t[max(z[0] - 1, 0)], t[min(z[0] + 1, t.size - 1)], np.inf))
    k = np.flatnonzero(np.sign(det[:-1]) * np.sign(det[1:]) < 0)
    if k.size:
        a, b = _bisect_sign(hexapod, motion, t[k], t[k + 1], det[k])
        found.append((a[0], b[0], np.inf))
    # local maxima of the condition number, and the ends; cond2 <= 6 cond1 screens them
    if t.size >= 2:
        peak = np.ones(t.size, dtype=bool)
        peak[1:] &= c1[1:] > c1[:-1]
        peak[:-1] &= c1[:-1] >= c1[1:]
        idx = np.flatnonzero(peak & np.isfinite(c1))
        if idx.size:
            lo = t[np.maximum(idx - 1, 0)]
            hi = t[np.minimum(idx + 1, t.size - 1)]
            tm, cm = _golden_max(hexapod, motion, lo, hi)
            suspect = np.flatnonzero(6.0 * cm > max_condition)
            if suspect.size:
                c2 = cond2(kinematics_arrays(hexapod, motion.at(np.sort(tm[suspect])).pose)[3])
                tsorted = np.sort(tm[suspect])
                over = np.flatnonzero(~(c2 <= max_condition))
                if over.size:
                    j = over[0]
                    i = int(np.searchsorted(t, tsorted[j], side="right")) - 1
                    i = min(max(i, 0), t.size - 2)
                    found.append((t[i], t[i + 1], float(c2[j])))
    if not found:
        return None
    return min(found, key=lambda f: f[1])  # the earliest end: a bisected crossing before its sample interval


def find_crossing(hexapod, motion: Motion, max_condition: float, *, screen=None) -> tuple[float, float, float] | None:
    """The earliest singular pose a continuous motion passes between its scan samples.

    ``screen`` may give the Jacobians (N, 6, 6) and 1-norm condition numbers (N,) at the
    motion's samples (the inverse dynamics has them), used when the samples are the scan grid.

    Returns ``(t_a, t_b, condition)``: an interval [s] that contains it and the 2-norm
    condition number found there (inf for a sign change of det J); None if there is none or
    the motion is given by samples only (then consecutive samples need not be connected).
    """
    if not motion.is_continuous or motion.n_samples < 2 or not np.isfinite(max_condition):
        return None
    grid = scan_times(motion)
    t_all = motion.time if grid is None else grid
    for start in range(0, t_all.size - 1, _CHUNK):
        sel = slice(start, start + _CHUNK + 1)
        t = t_all[sel]
        q = motion.pose[sel] if grid is None else motion.at(t).pose
        known = None if grid is not None or screen is None else (screen[0][sel], screen[1][sel])
        hit = _screen(hexapod, motion, t, q, max_condition, known)
        if hit is not None:
            a, b, c = hit
            if not np.isfinite(c):
                c = float(cond2(kinematics_arrays(hexapod, motion.at(np.array([a, b])).pose)[3]).max())
            return float(a), float(b), c
    return None


def check_crossings(hexapod, motion: Motion, max_condition: float, *, screen=None) -> None:
    """Raise :class:`SingularPoseError` if the motion passes a singular pose (see find_crossing)."""
    hit = find_crossing(hexapod, motion, max_condition, screen=screen)
    if hit is None:
        return
    a, b, c = hit
    t = motion.time
    i = min(max(int(np.searchsorted(t, a, side="right")) - 1, 0), t.size - 2)
    j = min(int(np.searchsorted(t, b, side="left")), t.size - 1)
    j = max(j, i + 1)
    raise SingularPoseError(
        f"between samples {i} and {j} (t = {t[i]:.6g} .. {t[j]:.6g} s) the motion passes a singular pose "
        f"of the leg Jacobian, at t = {a:.12g} .. {b:.12g} s (condition number {c:.3g} > {max_condition:.3g}); "
        "no sample lands on it, but leg forces near it are meaningless; avoid the pose, or raise max_condition",
        samples=(i, j), condition=(c,), interval=(a, b),
    )
