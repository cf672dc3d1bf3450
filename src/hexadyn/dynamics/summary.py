"""Per-leg summaries of an analysis: extremes, stroke, peak speed, peak and RMS force.

:class:`LegSummary` accumulates over chunks of samples (so a long run need not hold every
sample at once) and reports a JSON-ready dict whose keys carry their units.

Continuous time
---------------
For a continuous motion (:meth:`~hexadyn.Motion.sinusoidal`, :meth:`~hexadyn.Motion.from_samples`)
the summary is that of the motion, not of its samples: every extremum of every summarised
quantity (leg lengths, speeds, forces, the condition number, the actuator quantities) found
on the scan grid is refined by golden-section search on the analysis evaluated between the
samples (:class:`~hexadyn.dynamics.inverse.Analysis`), and RMS values are time averages
(trapezoid rule).  The scan grid is the motion's own samples when they resolve it (20 or
more per period of its fastest component, :mod:`hexadyn.kinematics.sampling`), else a
uniform grid of 32 per period.  Motions given by samples only keep sample statistics.
"""

from __future__ import annotations

import math

import numpy as np

from ..kinematics.sampling import RESOLVED, samples_per_period, scan_times

__all__ = ["LegSummary", "golden_maxima", "peak_estimate"]

_GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)
#: Golden-section steps per bracket: the bracket (two sample steps) shrinks 0.618^24 ~ 1e-5 times.
_STEPS = 24
#: Candidates kept per quantity and leg: those whose parabolic estimate is within this fraction
#: of the quantity's range of the best one (at most _KEEP of them).
_MARGIN = 0.01
_KEEP = 64
#: Brackets held before the weakest are dropped (:meth:`_Candidates._compact`); bounds a stream's memory.
_COMPACT_AFTER = 200_000
_CHUNK = 100_000


def _channels(result) -> np.ndarray:
    """Every summarised quantity of a result as columns to maximise, (N, C)."""
    L, v, F = result.leg_lengths, result.leg_velocities, result.leg_forces
    cols = [-L, L, np.abs(v), -F, F, np.abs(F), np.asarray(result.condition_number)[:, None]]
    act = result.actuation
    if act is not None:
        from .actuation import ActuatorSummary

        for _, attr, _, stat in ActuatorSummary._SERIES:
            data = getattr(act, attr)
            if data is not None:
                cols.append(np.abs(data) if stat == "absmax" else data)
        for attr in ("speed",):
            if getattr(act, attr, None) is not None:
                cols.append(np.abs(getattr(act, attr)))
        for attr in ActuatorSummary().totals:
            data = getattr(act, attr, None)
            if data is not None:
                cols.append(data.sum(axis=1)[:, None])
    return np.concatenate(cols, axis=1)


def _trapezoid_weights(t: np.ndarray) -> np.ndarray:
    """Trapezoid-rule weights [s] of samples t (N,); a single sample weighs 1."""
    if t.size == 1:
        return np.ones(1)
    w = np.zeros(t.size)
    if t.size > 1:
        d = np.diff(t)
        w[:-1] += 0.5 * d
        w[1:] += 0.5 * d
    return w


class _Candidates:
    """Brackets [a, b] around sample maxima of channel columns, to refine between samples."""

    def __init__(self):
        self.parts: list[tuple] = []  # (analysis, column (K,), a (K,), b (K,), estimate (K,))
        self.size = 0  # brackets held

    def _append(self, part) -> None:
        self.parts.append(part)
        self.size += part[1].size
        if self.size > _COMPACT_AFTER:
            self._compact()

    def _compact(self) -> None:
        """Keep only the _KEEP brackets of each column with the largest estimates (the first
        ones among equals), so that a long stream holds a bounded number.

        Exact: :meth:`best` picks, per column, the largest estimates among those within the
        margin of the top, at most _KEEP of them; those qualifying are closed upwards in the
        estimate, so a bracket outside a column's _KEEP largest now is never picked later.
        """
        col, a, b, est, owner = self._flat()
        order = np.lexsort((np.arange(col.size), -est, col))  # by column, estimate down, then first come
        rank = np.empty(col.size, dtype=np.int64)
        starts = np.searchsorted(col[order], col[order], side="left")
        rank[order] = np.arange(col.size) - starts
        keep = np.sort(np.flatnonzero(rank < _KEEP))
        parts = []
        for k in np.unique(owner[keep]):  # in their first order: ties keep resolving the same way
            sel = keep[owner[keep] == k]
            parts.append((self.parts[k][0], col[sel], a[sel], b[sel], est[sel]))
        self.parts = parts
        self.size = int(keep.size)

    def _flat(self):
        """Every bracket's column, ends a and b, estimate and part index, (K,) each."""
        col = np.concatenate([p[1] for p in self.parts])
        a = np.concatenate([p[2] for p in self.parts])
        b = np.concatenate([p[3] for p in self.parts])
        est = np.concatenate([p[4] for p in self.parts])
        owner = np.concatenate([np.full(p[1].size, k) for k, p in enumerate(self.parts)])
        return col, a, b, est, owner

    def add(self, analysis, t, V, first: int, last: int):
        """Brackets around the local maxima at rows first..last of V (N, C) sampled at t (N,).

        Row 0 counts if above row 1 (the start of a stretch), row N - 1 (only as
        ``first == last == N - 1``) if above row N - 2 (its end).
        """
        n = t.size
        if n < 2 or last < first:
            return
        if first == n - 1:  # the end of a stretch: one-sided
            peak = V[n - 1] > V[n - 2]
            c = np.flatnonzero(peak)
            if c.size:
                self._append((analysis, c, np.full(c.size, t[n - 2]), np.full(c.size, t[n - 1]), V[n - 1, c]))
            return
        Vr = V[first:last + 1]
        Vn = V[first + 1:last + 2]
        Vl = V[first - 1:last] if first > 0 else np.concatenate([V[:1], V[:last]])
        with np.errstate(invalid="ignore"):
            peak = (Vr > Vl) & (Vr >= Vn)
            if first == 0:
                peak[0] = V[0] > V[1]
        r, c = np.nonzero(peak)
        if not r.size:
            return
        vr, vl, vn = Vr[r, c], Vl[r, c], Vn[r, c]
        curv = 2.0 * vr - vl - vn
        with np.errstate(invalid="ignore", divide="ignore"):
            est = np.where(curv > 0, vr + (vn - vl) ** 2 / (8.0 * curv), vr)
        rows = r + first
        self._append((analysis, c, t[np.maximum(rows - 1, 0)], t[rows + 1], est))

    def best(self, sample_max: np.ndarray, sample_min: np.ndarray):
        """Per analysis: (column, a, b) of the brackets worth refining."""
        if not self.parts:
            return []
        col, a, b, est, owner = self._flat()
        top = np.fmax(sample_max, np.array([est[col == c].max() if np.any(col == c) else -np.inf
                                            for c in range(sample_max.size)]))
        span = np.where(np.isfinite(sample_max - sample_min), sample_max - sample_min, 0.0)
        keep = est >= top[col] - _MARGIN * span[col] - 1e-12 * np.abs(top[col])
        out = []
        for c in np.unique(col[keep]):
            idx = np.flatnonzero(keep & (col == c))
            idx = idx[np.argsort(-est[idx], kind="stable")[:_KEEP]]
            out.append(idx)
        idx = np.concatenate(out) if out else np.empty(0, dtype=int)
        groups: dict[int, list] = {}  # one per analysis (the chunks of a stream share one)
        for k in np.unique(owner[idx]):
            sel = idx[owner[idx] == k]
            group = groups.setdefault(id(self.parts[k][0]), [self.parts[k][0], [], [], []])
            for store, values in zip(group[1:], (col[sel], a[sel], b[sel])):
                store.append(values)
        return [(an, np.concatenate(c), np.concatenate(a_), np.concatenate(b_)) for an, c, a_, b_ in groups.values()]


def peak_estimate(V: np.ndarray) -> float:
    """Largest value of samples V (N, C) (rows at uniform or slowly varying steps), with every
    local maximum raised to the vertex of the parabola through it and its two neighbours."""
    V = np.asarray(V, dtype=float)
    top = float(np.nanmax(V))
    if V.shape[0] < 3:
        return top
    vl, vr, vn = V[:-2], V[1:-1], V[2:]
    curv = 2.0 * vr - vl - vn
    with np.errstate(invalid="ignore", divide="ignore"):
        est = np.where((vr > vl) & (vr >= vn) & (curv > 0), vr + (vn - vl) ** 2 / (8.0 * curv), -np.inf)
    return max(top, float(np.nanmax(est)))


def _evaluate(analysis, t: np.ndarray, col: np.ndarray) -> np.ndarray:
    """Channel ``col[k]`` of the analysis at time ``t[k]`` (any order), (K,)."""
    uniq, inv = np.unique(t, return_inverse=True)
    values = np.empty(t.size)
    for s in range(0, uniq.size, _CHUNK):
        V = _channels(analysis(uniq[s:s + _CHUNK]))
        sel = (inv >= s) & (inv < s + _CHUNK)
        values[sel] = V[inv[sel] - s, col[sel]]
    return values


def golden_maxima(f, a: np.ndarray, b: np.ndarray, steps: int = _STEPS) -> np.ndarray:
    """Times of the largest value of ``f`` in each bracket [a[k], b[k]] (golden-section search).

    Parameters
    ----------
    f : callable
        ``f(t)`` (K,) -> (K,): the k-th function at time ``t[k]`` [s] (any order).
    a, b : ndarray, shape (K,), [s]
        The brackets; each is searched as if ``f`` were unimodal in it.
    steps : int
        Golden-section steps (each shrinks the bracket 0.618 times).

    Returns
    -------
    ndarray, shape (K,), [s]
    """
    x1 = b - _GOLDEN * (b - a)
    x2 = a + _GOLDEN * (b - a)
    f1 = f(x1)
    f2 = f(x2)
    for _ in range(steps):
        right = f2 > f1
        a = np.where(right, x1, a)
        b = np.where(right, b, x2)
        x1n = np.where(right, x2, b - _GOLDEN * (b - a))
        x2n = np.where(right, a + _GOLDEN * (b - a), x1)
        fnew = f(np.where(right, x2n, x1n))
        f1, f2 = np.where(right, f2, fnew), np.where(right, fnew, f1)
        x1, x2 = x1n, x2n
    return np.where(f1 >= f2, x1, x2)


def refine_maxima(analysis, col: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Times of the largest value of channel col[k] in [a[k], b[k]] (golden-section search)."""
    return golden_maxima(lambda t: _evaluate(analysis, t, col), a, b)


class LegSummary:
    """Running per-leg statistics of lengths [m], speeds [m/s] and forces [N].

    Parameters
    ----------
    analysis : Analysis, optional
        The analysis of the whole motion, when results are added chunk by chunk (each
        chunk's own ``result.analysis`` covers that chunk only); by default each result's.
    """

    def __init__(self, analysis=None):
        self.n = 0
        self.min_length = np.full(6, np.inf)
        self.max_length = np.full(6, -np.inf)
        self.peak_speed = np.zeros(6)
        self.min_force = np.full(6, np.inf)
        self.max_force = np.full(6, -np.inf)
        self.peak_force = np.zeros(6)
        self.peak_force_time = np.zeros(6)
        self.sum_sq_force = np.zeros(6)
        self.weight = 0.0
        self.worst_condition = 0.0
        self.worst_condition_time = 0.0
        self.t0 = None
        self.t1 = None
        self.actuators = None
        self.sampling: dict | None = None
        self._analysis = analysis
        self._tail = None  # (analysis, t (<=2,), V (<=2, C)) of the last chunk of a continuous motion
        self._candidates = _Candidates()
        self._dense: list = []
        self._vmax = self._vmin = None
        self._done = False

    # -- folding samples ---------------------------------------------------------------------
    def add(self, result) -> None:
        """Fold in an :class:`~hexadyn.InverseDynamicsResult` (a chunk of consecutive samples)."""
        t = result.time
        self.n += t.size
        self.t0 = float(t[0]) if self.t0 is None else self.t0
        self.t1 = float(t[-1])
        self._done = False
        analysis = self._analysis or getattr(result, "analysis", None)
        if analysis is None:
            self._fold(result, np.ones(t.size))
            return
        self._note_sampling(analysis.motion)
        if scan_times(analysis.motion) is not None:
            # the samples cannot show the motion: its dense scan grid gives the answers
            self._fold(result, np.zeros(t.size))
            if not any(d is analysis for d in self._dense):
                self._dense.append(analysis)
            return
        self._add_continuous(analysis, result)

    def _add_continuous(self, analysis, result) -> None:
        t = result.time
        w = _trapezoid_weights(t)
        V = _channels(result)
        tail = self._tail
        joined = tail is not None and tail[0] is analysis and t[0] > tail[1][-1]
        if joined:
            w[0] += t[0] - tail[1][-1]
            t_ext, V_ext, first = np.concatenate([tail[1], t]), np.concatenate([tail[2], V]), tail[1].size - 1
        else:
            self._close_tail()
            t_ext, V_ext, first = t, V, 0
        self._candidates.add(analysis, t_ext, V_ext, first, t_ext.size - 2)
        self._tail = (analysis, t_ext[-2:].copy(), V_ext[-2:].copy())
        self._track_range(V)
        self._fold(result, w)

    def _close_tail(self) -> None:
        """The last sample of the previous continuous stretch is a one-sided candidate."""
        if self._tail is not None:
            analysis, t, V = self._tail
            self._candidates.add(analysis, t, V, t.size - 1, t.size - 1)
            self._tail = None

    def _track_range(self, V) -> None:
        vmax, vmin = np.nanmax(V, axis=0), np.nanmin(V, axis=0)
        if self._vmax is None or self._vmax.size != vmax.size:
            self._vmax, self._vmin = vmax, vmin
        else:
            self._vmax, self._vmin = np.fmax(self._vmax, vmax), np.fmin(self._vmin, vmin)

    def _note_sampling(self, motion) -> None:
        s = samples_per_period(motion)
        if s is None:
            return
        f = motion.max_frequency
        prev = self.sampling
        s = s if prev is None else min(s, prev["samples_per_period"])
        self.sampling = {"fastest_frequency_Hz": f if prev is None else max(f, prev["fastest_frequency_Hz"]),
                         "samples_per_period": s, "resolves_motion": bool(s >= RESOLVED * (1.0 - 1e-9))}

    def _fold(self, result, weights: np.ndarray) -> None:
        """Fold a result's samples into the statistics; ``weights`` (N,) weigh the RMS."""
        L, v, F = result.leg_lengths, result.leg_velocities, result.leg_forces
        t = result.time
        self.min_length = np.minimum(self.min_length, L.min(axis=0))
        self.max_length = np.maximum(self.max_length, L.max(axis=0))
        self.peak_speed = np.maximum(self.peak_speed, np.abs(v).max(axis=0))
        self.min_force = np.minimum(self.min_force, F.min(axis=0))
        self.max_force = np.maximum(self.max_force, F.max(axis=0))
        absF = np.abs(F)
        k = absF.argmax(axis=0)
        better = absF[k, np.arange(6)] > self.peak_force
        self.peak_force = np.where(better, absF[k, np.arange(6)], self.peak_force)
        self.peak_force_time = np.where(better, t[k], self.peak_force_time)
        self.sum_sq_force += (weights[:, None] * F * F).sum(axis=0)
        self.weight += float(weights.sum())
        if result.actuation is not None:
            from .actuation import ActuatorSummary

            self.actuators = self.actuators or ActuatorSummary()
            self.actuators.add(result.actuation, weights)
        c = result.condition_number
        j = int(np.argmax(c))
        if c[j] > self.worst_condition:
            self.worst_condition = float(c[j])
            self.worst_condition_time = float(t[j])

    # -- continuous time -----------------------------------------------------------------------
    def _finish(self) -> None:
        """Scan undersampled motions densely, then refine every candidate extremum."""
        if self._done:
            return
        self._done = True
        dense, self._dense = self._dense, []
        for analysis in dense:
            grid = scan_times(analysis.motion)
            for s in range(0, grid.size, _CHUNK):
                self._add_continuous(analysis, analysis(grid[s:s + _CHUNK]))
        self._close_tail()
        if self._vmax is None:
            return
        for analysis, col, a, b in self._candidates.best(self._vmax, self._vmin):
            t = np.unique(refine_maxima(analysis, col, a, b))
            self._fold(analysis(t), np.zeros(t.size))
        self._candidates = _Candidates()

    def as_dict(self) -> dict:
        """JSON-ready summary; every key names its unit."""
        self._finish()
        rms = np.sqrt(self.sum_sq_force / (self.weight if self.weight > 0 else 1.0))
        legs = []
        for i in range(6):
            legs.append({
                "leg": i + 1,
                "min_length_m": float(self.min_length[i]),
                "max_length_m": float(self.max_length[i]),
                "stroke_used_m": float(self.max_length[i] - self.min_length[i]),
                "peak_speed_m_per_s": float(self.peak_speed[i]),
                "min_force_N": float(self.min_force[i]),
                "max_force_N": float(self.max_force[i]),
                "peak_force_N": float(self.peak_force[i]),
                "peak_force_time_s": float(self.peak_force_time[i]),
                "rms_force_N": float(rms[i]),
                "worst_condition_number": self.worst_condition,
            })
        out = {
            "samples": self.n,
            "time_span_s": [self.t0, self.t1],
            "continuous_time": self._vmax is not None,
            "worst_condition_number": self.worst_condition,
            "worst_condition_time_s": self.worst_condition_time,
            "legs": legs,
            "units": {"length": "m", "speed": "m/s", "force": "N", "time": "s",
                      "condition_number": "1 (2-norm of the twist Jacobian, shared by all legs)"},
        }
        if self.sampling is not None:
            out["sampling"] = dict(self.sampling)
        if self.actuators is not None:
            out["actuators"] = self.actuators.as_dict()
        return out
