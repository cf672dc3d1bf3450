"""Plausibility of poses without leg limits: platform through the base plane, legs crossing,
leg lengths far off the neutral ones (see :func:`hexadyn.kinematics.inverse.check_reachable`).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from . import formulas
from ._jit import JIT

_leg_pair = njit(inline="always", **JIT)(formulas.leg_pair)


@njit(**JIT)
def plausibility_batch(L, J, short, long, has_plane, normal, base_height, pair_i, pair_j, d, side0, cross0,
                       inside0, clear0, valid, margin, code, which):
    """Classify N poses from their leg lengths L (N, 6) and Jacobians J (N, 6, 6).

    ``code[n]``: 0 plausible; 1 a platform joint on or beyond the base plane (``which``: the
    leg, 0-based); 2 a leg pair that has passed through each other or touches (``which``: the
    pair index into ``pair_i``, ``pair_j``); 3 a leg length outside ``[short, long]``
    (``which``: the leg).  One code per sample, in that order of precedence.

    Two legs pass through each other where the signed volume ``d . (l_i x l_j)`` of their
    lines changes sign, with their common normal ``l_i x l_j`` keeping its direction (a flip
    of the normal is the lines passing through parallel, not through each other), between
    consecutive samples (from the neutral pose's ``side0`` before
    sample 0, where ``clear0``) while the closest points of the lines lie on both segments, at
    least ``margin`` (a fraction of the leg) from either end: legs that meet near a shared
    joint region are not counted.  An odd number of such passes leaves the pair crossed.  Pairs not ``valid`` (those that
    already touch at the neutral pose) are not checked.
    """
    n_samples = L.shape[0]
    n_pairs = pair_i.shape[0]
    prev_side = side0.copy()
    prev_cross = cross0.copy()
    prev_inside = inside0.copy()
    state = np.zeros(n_pairs, dtype=np.bool_)
    for n in range(n_samples):
        code[n] = 0
        which[n] = -1
        if has_plane:
            lowest = np.inf
            arg = -1
            for i in range(6):
                h = base_height[i] + L[n, i] * (J[n, i, 0] * normal[0] + J[n, i, 1] * normal[1] + J[n, i, 2] * normal[2])
                if h < lowest:
                    lowest = h
                    arg = i
            if lowest <= 0.0:
                code[n] = 1
                which[n] = arg
        for p in range(n_pairs):
            if not valid[p]:
                continue
            i = pair_i[p]
            j = pair_j[p]
            lix, liy, liz = L[n, i] * J[n, i, 0], L[n, i] * J[n, i, 1], L[n, i] * J[n, i, 2]
            ljx, ljy, ljz = L[n, j] * J[n, j, 0], L[n, j] * J[n, j, 1], L[n, j] * J[n, j, 2]
            cx, cy, cz, side, inside, size = _leg_pair(lix, liy, liz, ljx, ljy, ljz, d[p, 0], d[p, 1], d[p, 2],
                                                       margin)
            same_normal = cx * prev_cross[p, 0] + cy * prev_cross[p, 1] + cz * prev_cross[p, 2] > 0.0
            trusted = clear0[p] if n == 0 else True
            if inside and prev_inside[p] and trusted and same_normal and side * prev_side[p] < 0.0:
                state[p] = not state[p]
            touching = inside and abs(side) <= 1e-12 * size
            prev_side[p] = side
            prev_cross[p, 0], prev_cross[p, 1], prev_cross[p, 2] = cx, cy, cz
            prev_inside[p] = inside
            if (state[p] or touching) and code[n] == 0:
                code[n] = 2
                which[n] = p
        if code[n] == 0:
            for i in range(6):
                if L[n, i] < short[i] or L[n, i] > long[i]:
                    code[n] = 3
                    which[n] = i
                    break
