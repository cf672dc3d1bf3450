"""Lean massless inverse dynamics: leg forces (and optionally lengths, speeds) only.

The fast path of :func:`hexadyn.inverse_dynamics`.  Poses are processed in blocks of
``W`` = 64, one pose per SIMD lane: :func:`_fill` transposes a block of the (N, 6) inputs into
a structure-of-arrays buffer (with a branch-free sine and cosine), the straight-line kernels
generated at the end of this module (by :mod:`._lanes_gen`) compute the forces of every lane
(``lane_forces``; before it ``lane_leg_wrench`` adds the wrench of legs with mass to the
external terms, and after it ``lane_plausible_split`` screens the poses of a hexapod without
leg limits), and the results are copied out.  :func:`one_pose` is the same for one pose (FeedForward).

Everything a block touches lives in one flat buffer ``B`` whose row stride ``W`` is a
compile-time constant, so LLVM can prove that the rows do not overlap and vectorises the lane
loop without runtime alias checks (with separate input and output arrays the number of checks
exceeds LLVM's limit and the loop stays scalar).

Solve: ``J^T F = w`` by LU with partial pivoting and one right-hand side.  Conditioning screen
(cheap and conservative): with ``P J^T = L U`` and ``M(T)`` the comparison matrix of a
triangular T (|diagonal|, minus |off-diagonal|), ``|T^-1| <= M(T)^-1`` elementwise, so

    cond_2(J) <= ||J||_F sqrt(6) ||M(U)^-1 M(L)^-1 e||_inf  =: bound

(Higham, Accuracy and Stability of Numerical Algorithms, 2nd ed., Sec. 8.2 and 6.2).  The
bound costs about 60 flops per pose; a pose is a candidate for the exact SVD condition number
only if ``bound >= SCREEN * max_condition``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ._jit import JIT
from .geometry import leg_row, rotation


#: Safety factor of the screen: a pose with bound < SCREEN * max_condition is non-singular.
#: The bound is rigorous for the computed LU factors; the factor covers their rounding.
SCREEN = 0.5

#: |angle| up to which the branch-free sine/cosine is used (else libm, per block).
TRIG_LIMIT = 1.0e5
_INV_PIO2 = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e+00
_PIO2_2 = 6.07710050630396597660e-11
_PIO2_3 = 2.02226624871116645580e-21

#: Lanes per block: the row stride of the block buffer B (row r of lane k at B[r * W + k]).
W = 64
#: Rows of B: 42 inputs (see _lanes_gen.IN_ROWS), then 19 outputs (_lanes_gen.OUT_ROWS).
N_IN = 42
N_CONSTANTS = 52  # length of the constants array C (see _lanes_gen.CONSTANTS)
_EXT = 21  # first of the 21 external-wrench input rows
_OUT_F = N_IN
_OUT_L = N_IN + 6
_OUT_BOUND = N_IN + 12
_OUT_SPEED = N_IN + 13
_OUT_PLAUS = N_IN + 19
N_OUT = 20
#: Length of the plausibility screen's table P (_lanes_gen.PLAUS).
PLAUS_SIZE = 148
#: Rows of the split screen's scratch buffer (_lanes_gen.SPLIT_ROWS).
N_SPLIT = 26


@njit(**JIT)
def sincos(x):
    """``(sin x, cos x)`` without branches, for |x| <= TRIG_LIMIT (fdlibm kernels, <= 2 ulp).

    Cody-Waite reduction by pi/2 in three parts (exact products for |x| < 2^19 pi/2), then the
    fdlibm minimax polynomials on [-pi/4, pi/4] and the quadrant by selects.
    """
    fn = math.floor(x * _INV_PIO2 + 0.5)
    r = ((x - fn * _PIO2_1) - fn * _PIO2_2) - fn * _PIO2_3
    j = int(fn)
    z = r * r
    s = r + z * r * (-1.66666666666666324348e-01 + z * (8.33333333332248946124e-03 + z * (
        -1.98412698298579493134e-04 + z * (2.75573137070700676789e-06 + z * (
            -2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))))
    c = 1.0 - (0.5 * z - z * z * (4.16666666666666019037e-02 + z * (-1.38888888888741095749e-03 + z * (
        2.48015872894767294178e-05 + z * (-2.75573143513906633035e-07 + z * (
            2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))))))
    swap = (j & 1) == 1
    ss = c if swap else s
    cc = s if swap else c
    return (1.0 - (j & 2)) * ss, (1.0 - ((j + 1) & 2)) * cc


@njit(**JIT)
def sincos_batch(x, s, c):
    """:func:`sincos` of every x (N,) into s, c (N,) (for tests and benchmarks)."""
    for i in range(x.shape[0]):
        s[i], c[i] = sincos(x[i])


@njit(**JIT)
def _fill(pose, rate, accel, ext, n0, m, B):
    """Transpose poses [n0, n0 + m) into the input rows of B (cos/sin of the angles)."""
    over = 0
    for k in range(m):
        n = n0 + k
        B[0 * W + k] = pose[n, 0]
        B[1 * W + k] = pose[n, 1]
        B[2 * W + k] = pose[n, 2]
        for j in range(3):
            B[(4 + 2 * j) * W + k] = pose[n, 3 + j]  # the angle, replaced by its sine below
            over += 1 if abs(pose[n, 3 + j]) > TRIG_LIMIT else 0
        for j in range(6):
            B[(9 + j) * W + k] = rate[n, j]
            B[(15 + j) * W + k] = accel[n, j]
    if over:  # huge angles: libm's full range reduction
        for k in range(m):
            for j in range(3):
                B[(3 + 2 * j) * W + k] = math.cos(pose[n0 + k, 3 + j])
                B[(4 + 2 * j) * W + k] = math.sin(pose[n0 + k, 3 + j])
    else:
        _sincos_rows(B, m)
    if ext.shape[0] > 1:
        for r in range(21):
            for k in range(m):
                B[(_EXT + r) * W + k] = ext[n0 + k, r]


@njit(**JIT)
def _sincos_rows(B, m):
    """Rows 4, 6, 8 of B hold angles: replace them by their sines, rows 3, 5, 7 by cosines."""
    for j in range(3):
        for k in range(m):
            s, c = sincos(B[(4 + 2 * j) * W + k])
            B[(3 + 2 * j) * W + k] = c
            B[(4 + 2 * j) * W + k] = s


@njit(**JIT)
def _range(pose, rate, accel, C, ext, G, lo, hi, P, forces, lengths, speeds, bound, cand, flags, start, stop, screen):
    """Poses [start, stop): fill forces (N, 6), and lengths, speeds, bound if flags say so.

    ``flags``: 1 lengths (N, 6), 2 speeds (N, 6), 4 the condition bound (N,).  ``lo``, ``hi``
    (6,) leg limits (empty: none).  ``G`` (36,) the legs' inertia (``LegModel.as_array()``;
    empty: massless legs).  ``P`` (PLAUS_SIZE,) the plausibility screen's table
    (empty: no screen).  The poses whose bound is not below ``screen`` (NaN included) are
    the candidates: their indices go to ``cand`` (K,) while it has room.  Returns
    ``(candidates, unreachable, first_n, first_leg, first_length, suspects)``: how many
    candidates, how many poses need a length outside the limits, the first such (pose, leg,
    length) in row-major order (-1 if none), and how many poses the plausibility screen
    could not clear (see ``_lanes_gen.plausibility_body``).
    """
    want_lengths = flags & 1
    want_speeds = flags & 2
    want_bound = flags & 4
    limits = lo.shape[0] == 6
    plausible = P.shape[0] == PLAUS_SIZE
    legs = G.shape[0] == 36
    shared_ext = ext.shape[0] == 1
    suspects = 0
    room = cand.shape[0]
    B = np.empty((N_IN + N_OUT) * W)
    S = np.empty(N_SPLIT * W)
    for r in range(21):
        for k in range(W):
            B[(_EXT + r) * W + k] = ext[0, r]
    count = 0
    unreach = 0
    first_n = -1
    first_i = -1
    first_len = 0.0
    for n0 in range(start, stop, W):
        m = min(W, stop - n0)
        _fill(pose, rate, accel, ext, n0, m, B)
        if legs:  # the legs' wrench joins the external terms e0-5 of each lane
            if shared_ext:  # (rows the previous block changed)
                for r in range(6):
                    for k in range(W):
                        B[(_EXT + r) * W + k] = ext[0, r]
            lane_leg_wrench(B, m, C, G)
        lane_forces(B, m, C)
        if want_speeds:
            lane_speeds(B, m, C)
        if plausible:
            lane_plausible_split(B, m, C, P, S)
            for k in range(m):
                suspects += 0 if B[_OUT_PLAUS * W + k] > 0.0 else 1
        for k in range(m):
            for i in range(6):
                forces[n0 + k, i] = B[(_OUT_F + i) * W + k]
        for k in range(m):
            if not B[_OUT_BOUND * W + k] < screen:
                if count < room:
                    cand[count] = n0 + k
                count += 1
        if want_bound:
            for k in range(m):
                bound[n0 + k] = B[_OUT_BOUND * W + k]
        if want_lengths:
            for k in range(m):
                for i in range(6):
                    lengths[n0 + k, i] = B[(_OUT_L + i) * W + k]
        if want_speeds:
            for k in range(m):
                for i in range(6):
                    speeds[n0 + k, i] = B[(_OUT_SPEED + i) * W + k]
        if limits:
            for k in range(m):
                bad = False
                for i in range(6):
                    length = B[(_OUT_L + i) * W + k]
                    if length < lo[i] or length > hi[i]:
                        if not bad and first_n < 0:
                            first_n, first_i, first_len = n0 + k, i, length
                        bad = True
                unreach += 1 if bad else 0
    return count, unreach, first_n, first_i, first_len, suspects


@njit(**JIT)
def lean_batch(pose, rate, accel, C, ext, G, lo, hi, P, forces, lengths, speeds, bound, cand, flags, screen):
    """All N poses on one thread; see :func:`_range`.  ``candidates > cand.shape[0]``: overflow."""
    return _range(pose, rate, accel, C, ext, G, lo, hi, P, forces, lengths, speeds, bound, cand, flags, 0,
                  pose.shape[0], screen)


@njit(parallel=True, **JIT)
def lean_batch_parallel(pose, rate, accel, C, ext, G, lo, hi, P, forces, lengths, speeds, bound, cand, flags, screen,
                        chunks):
    """As :func:`lean_batch`, the poses split into ``chunks`` ranges run on numba's threads.

    Call it under ``numba.parallel_chunksize(1)``: the chunks are then handed out one at a
    time (a dynamic schedule), so a thread slowed by other load on its core takes fewer.  Each chunk keeps
    its candidates in its share of ``cand``; they are gathered to the front in pose order.
    Returns ``candidates = -1`` if a chunk ran out of room.
    """
    n = pose.shape[0]
    per = (n + chunks - 1) // chunks
    per = (per + W - 1) // W * W
    room = cand.shape[0] // chunks
    res = np.zeros((chunks, 8))  # a row of 64 bytes per chunk: one cache line each
    for c in prange(chunks):
        start = min(c * per, n)
        stop = min(start + per, n)
        k, bad, fn, fi, fl, sus = _range(pose, rate, accel, C, ext, G, lo, hi, P, forces, lengths, speeds, bound,
                                         cand[c * room:(c + 1) * room], flags, start, stop, screen)
        res[c, 0] = k
        res[c, 1] = bad
        res[c, 2] = fn
        res[c, 3] = fi
        res[c, 4] = fl
        res[c, 5] = sus
    count = 0
    unreach = 0
    suspects = 0
    first_n = -1
    first_i = -1
    first_len = 0.0
    overflow = False
    for c in range(chunks):
        k = int(res[c, 0])
        overflow = overflow or k > room
        if not overflow:
            for j in range(k):
                cand[count + j] = cand[c * room + j]
        count += k
        unreach += int(res[c, 1])
        suspects += int(res[c, 5])
        if first_n < 0 and res[c, 2] >= 0:
            first_n, first_i, first_len = int(res[c, 2]), int(res[c, 3]), res[c, 4]
    return (-1 if overflow else count), unreach, first_n, first_i, first_len, suspects


@njit(**JIT)
def plausibility_margins(pose, C, P, margin, split):
    """The plausibility screen's margin of every pose (N, 6) into margin (N,) (for tests).

    A pose with margin > 0 passes the screen (see ``_lanes_gen.plausibility_body``); with
    ``split``, the margin of :func:`lane_plausible_split`, which the batches run.
    """
    n = pose.shape[0]
    B = np.zeros((N_IN + N_OUT) * W)
    S = np.empty(N_SPLIT * W)
    ext = np.zeros((1, 21))
    for n0 in range(0, n, W):
        m = min(W, n - n0)
        _fill(pose, pose, pose, ext, n0, m, B)
        if split:
            lane_plausible_split(B, m, C, P, S)
        else:
            lane_plausible(B, m, C, P)
        for k in range(m):
            margin[n0 + k] = B[_OUT_PLAUS * W + k]


# -- one pose, for FeedForward ----------------------------------------------------------------
#: Layout of a FeedForward state array: constants C, external wrench, leg limits, settings,
#: two info slots written by :func:`one_pose`, the plausibility table (a hexapod without leg
#: limits), then the block buffer B (whose lane 0 holds the external wrench in its rows
#: _EXT.., see :func:`new_state`).
ST_C = 0
ST_EXT = 52
ST_LO = 73
ST_HI = 79
ST_LIMITS = 85
ST_SCREEN = 86
ST_MAXCOND = 87
ST_INFO = 88
ST_PLAUS = 90
ST_P = 91
ST_L = ST_P + PLAUS_SIZE  # scratch: the leg vectors and squared lengths of the pose (24,)
ST_B = ST_L + 24
STATE_SIZE = ST_B + (N_IN + N_OUT) * W

#: Status codes of :func:`one_pose`.
OK, BAD_SHAPE, NOT_FINITE, UNREACHABLE, SINGULAR, IMPLAUSIBLE = 0, 1, 2, 3, 4, 5


def new_state(C, ext, lo, hi, screen, max_condition, P):
    """A FeedForward state array (STATE_SIZE,) from the constants, ext (21,), limits and the
    plausibility table P (PLAUS_SIZE,; empty: not screened)."""
    st = np.zeros(STATE_SIZE)
    if P.shape[0] == PLAUS_SIZE:
        st[ST_PLAUS] = 1.0
        st[ST_P:ST_P + PLAUS_SIZE] = P
    st[ST_C:ST_C + N_CONSTANTS] = C
    st[ST_EXT:ST_EXT + 21] = ext
    if lo.shape[0] == 6:
        st[ST_LO:ST_LO + 6] = lo
        st[ST_HI:ST_HI + 6] = hi
        st[ST_LIMITS] = 1.0
    st[ST_SCREEN] = screen
    st[ST_MAXCOND] = max_condition
    for r in range(21):
        st[ST_B + (_EXT + r) * W] = ext[r]
    return st


@njit(**JIT)
def cond2_one(pose, a, b):
    """Exact 2-norm condition number of the twist Jacobian at one pose (6,), as numpy's SVD."""
    R = np.empty((3, 3))
    p = np.empty(3)
    J = np.empty((1, 6, 6))
    rotation(pose[3], pose[4], pose[5], R)
    p[0], p[1], p[2] = pose[0], pose[1], pose[2]
    for i in range(6):
        leg_row(p, R, a, b, i, J, 0)
    s = np.linalg.svd(J[0])[1]
    c = s[0] / s[5]
    return c if math.isfinite(c) else np.inf


@njit(inline="always", **JIT)
def _side_margin(P, p, l, i, j):
    """Pair p's (legs i, j) signed-volume margin (``_lanes_gen._pair_side``; > 0: it passes)."""
    lix, liy, liz, ljx, ljy, ljz, sqi, sqj = l[3 * i], l[3 * i + 1], l[3 * i + 2], l[3 * j], l[3 * j + 1], l[
        3 * j + 2], l[18 + i], l[18 + j]
    cx, cy, cz = liy * ljz - liz * ljy, liz * ljx - lix * ljz, lix * ljy - liy * ljx
    return (P[4 * p] * cx + P[4 * p + 1] * cy + P[4 * p + 2] * cz) - P[4 * p + 3] * (sqi + sqj)


@njit(inline="always", **JIT)
def _closest_margin(P, p, l, i, j):
    """Pair p's (legs i, j) closest-points margin (``_lanes_gen._pair_off``; > 0: it passes)."""
    lix, liy, liz, ljx, ljy, ljz, sqi, sqj = l[3 * i], l[3 * i + 1], l[3 * i + 2], l[3 * j], l[3 * j + 1], l[
        3 * j + 2], l[18 + i], l[18 + j]
    dx, dy, dz = P[P_D + 3 * p], P[P_D + 3 * p + 1], P[P_D + 3 * p + 2]
    bb = lix * ljx + liy * ljy + liz * ljz
    dd = lix * dx + liy * dy + liz * dz
    ee = ljx * dx + ljy * dy + ljz * dz
    qq = sqi * sqj
    den = qq - bb * bb
    hd = 0.5 * den
    o1 = abs((dd * sqj - bb * ee) - hd)
    o2 = abs((bb * dd - sqi * ee) - hd)
    off = (o1 if o1 > o2 else o2) - P[P_HW] * den
    v = den - PARALLEL * qq
    return v if v < off else off


@njit(**JIT)
def _plausible_one(pose, ab, P, B, l):
    """The plausibility screen of one pose, scalar (FeedForward); True: the pose passes.

    The tests of ``_lanes_gen.plausibility_body`` with its table P; a pair passes if either
    test does, the one its mode names tried first.  ``ab`` the joints a, b (36,); B the
    block buffer with lane 0 filled (its cos and sin rows); ``l`` (24,) scratch for the leg
    vectors and squared lengths.
    """
    cf, sf, ct, st, cp, sp = B[3 * W], B[4 * W], B[5 * W], B[6 * W], B[7 * W], B[8 * W]
    R00, R01, R02 = cp * ct, cp * st * sf - sp * cf, cp * st * cf + sp * sf
    R10, R11, R12 = sp * ct, sp * st * sf + cp * cf, sp * st * cf - cp * sf
    R20, R21, R22 = -st, ct * sf, ct * cf
    for i in range(6):
        a0, a1, a2 = ab[3 * i], ab[3 * i + 1], ab[3 * i + 2]
        lx = pose[0] + (R00 * a0 + R01 * a1 + R02 * a2) - ab[18 + 3 * i]
        ly = pose[1] + (R10 * a0 + R11 * a1 + R12 * a2) - ab[19 + 3 * i]
        lz = pose[2] + (R20 * a0 + R21 * a1 + R22 * a2) - ab[20 + 3 * i]
        sq = lx * lx + ly * ly + lz * lz
        if not (sq - P[P_SH + i] > 0.0 and P[P_LG + i] - sq > 0.0):
            return False
        if not P[P_BH + i] + (lx * P[P_N] + ly * P[P_N + 1] + lz * P[P_N + 2]) - P[P_TH + i] > 0.0:
            return False
        l[3 * i], l[3 * i + 1], l[3 * i + 2], l[18 + i] = lx, ly, lz, sq
    p = 0
    for i in range(6):
        for j in range(i + 1, 6):
            if P[P_MD + p] == CLOSEST_FIRST:
                ok = _closest_margin(P, p, l, i, j) > 0.0 or _side_margin(P, p, l, i, j) > 0.0
            else:
                ok = _side_margin(P, p, l, i, j) > 0.0 or _closest_margin(P, p, l, i, j) > 0.0
            if not ok:
                return False
            p += 1
    return True


@njit(**JIT)
def one_pose(state, pose, rate, accel, out):
    """Leg forces of one pose into out (6,); returns a status code (OK ... SINGULAR).

    Validates in compiled code: shapes (BAD_SHAPE), finite input (NOT_FINITE, info[0] = the
    index 0-17 of the first bad value), leg limits (UNREACHABLE, info = leg, length), without
    leg limits the plausibility screen (IMPLAUSIBLE: the pose did not pass the cheap screen,
    the exact check decides; out holds its forces) and the condition number (SINGULAR,
    info[1] = the exact condition number; out is NaN), in the full path's order.
    """
    if pose.shape[0] != 6 or rate.shape[0] != 6 or accel.shape[0] != 6 or out.shape[0] != 6:
        return BAD_SHAPE
    B = state[ST_B:]
    for j in range(6):
        for v, src in ((pose[j], 0), (rate[j], 6), (accel[j], 12)):
            if not math.isfinite(v):
                state[ST_INFO] = src + j
                return NOT_FINITE
    B[0] = pose[0]
    B[W] = pose[1]
    B[2 * W] = pose[2]
    for j in range(3):
        s, c = sincos(pose[3 + j]) if abs(pose[3 + j]) <= TRIG_LIMIT else (math.sin(pose[3 + j]), math.cos(pose[3 + j]))
        B[(3 + 2 * j) * W] = c
        B[(4 + 2 * j) * W] = s
    for j in range(6):
        B[(9 + j) * W] = rate[j]
        B[(15 + j) * W] = accel[j]
    lane_forces(B, 1, state[ST_C:ST_C + N_CONSTANTS])
    for i in range(6):
        out[i] = B[(_OUT_F + i) * W]
    if state[ST_LIMITS] != 0.0:
        for i in range(6):
            length = B[(_OUT_L + i) * W]
            if length < state[ST_LO + i] or length > state[ST_HI + i]:
                state[ST_INFO] = i
                state[ST_INFO + 1] = length
                return UNREACHABLE
    if state[ST_PLAUS] != 0.0 and not _plausible_one(pose, state[ST_C:ST_C + 36], state[ST_P:ST_P + PLAUS_SIZE],
                                                     B, state[ST_L:ST_L + 24]):
        return IMPLAUSIBLE
    if not (B[_OUT_BOUND * W] < state[ST_SCREEN]):
        a = state[ST_C:ST_C + 18].reshape((6, 3))
        b = state[ST_C + 18:ST_C + 36].reshape((6, 3))
        c2 = cond2_one(pose, a, b)
        if not (c2 <= state[ST_MAXCOND]):
            state[ST_INFO + 1] = c2
            for i in range(6):
                out[i] = np.nan
            return SINGULAR
    return OK


# ---- GENERATED by _lanes_gen.py below this line: do not edit ----


@njit(**JIT)
def lane_forces(B, m, C):
    """Lanes k < m of B: forces F0-5, lengths len0-5 and the condition bound."""
    a00 = C[0]
    a01 = C[1]
    a02 = C[2]
    a10 = C[3]
    a11 = C[4]
    a12 = C[5]
    a20 = C[6]
    a21 = C[7]
    a22 = C[8]
    a30 = C[9]
    a31 = C[10]
    a32 = C[11]
    a40 = C[12]
    a41 = C[13]
    a42 = C[14]
    a50 = C[15]
    a51 = C[16]
    a52 = C[17]
    b00 = C[18]
    b01 = C[19]
    b02 = C[20]
    b10 = C[21]
    b11 = C[22]
    b12 = C[23]
    b20 = C[24]
    b21 = C[25]
    b22 = C[26]
    b30 = C[27]
    b31 = C[28]
    b32 = C[29]
    b40 = C[30]
    b41 = C[31]
    b42 = C[32]
    b50 = C[33]
    b51 = C[34]
    b52 = C[35]
    mass = C[36]
    c0 = C[37]
    c1 = C[38]
    c2 = C[39]
    I00 = C[40]
    I01 = C[41]
    I02 = C[42]
    I10 = C[43]
    I11 = C[44]
    I12 = C[45]
    I20 = C[46]
    I21 = C[47]
    I22 = C[48]
    g0 = C[49]
    g1 = C[50]
    g2 = C[51]
    for k in range(m):
        x = B[0 + k]
        y = B[64 + k]
        z = B[128 + k]
        cf = B[192 + k]
        sf = B[256 + k]
        ct = B[320 + k]
        st = B[384 + k]
        cp = B[448 + k]
        sp = B[512 + k]
        phd = B[768 + k]
        thd = B[832 + k]
        psd = B[896 + k]
        xdd = B[960 + k]
        ydd = B[1024 + k]
        zdd = B[1088 + k]
        phdd = B[1152 + k]
        thdd = B[1216 + k]
        psdd = B[1280 + k]
        e0 = B[1344 + k]
        e1 = B[1408 + k]
        e2 = B[1472 + k]
        e3 = B[1536 + k]
        e4 = B[1600 + k]
        e5 = B[1664 + k]
        e6 = B[1728 + k]
        e7 = B[1792 + k]
        e8 = B[1856 + k]
        e9 = B[1920 + k]
        e10 = B[1984 + k]
        e11 = B[2048 + k]
        e12 = B[2112 + k]
        e13 = B[2176 + k]
        e14 = B[2240 + k]
        e15 = B[2304 + k]
        e16 = B[2368 + k]
        e17 = B[2432 + k]
        e18 = B[2496 + k]
        e19 = B[2560 + k]
        e20 = B[2624 + k]
        R00 = cp * ct
        R01 = cp * st * sf - sp * cf
        R02 = cp * st * cf + sp * sf
        R10 = sp * ct
        R11 = sp * st * sf + cp * cf
        R12 = sp * st * cf - cp * sf
        R20 = -st
        R21 = ct * sf
        R22 = ct * cf
        w0 = phd - psd * st
        w1 = thd * cf + psd * ct * sf
        w2 = -thd * sf + psd * ct * cf
        al0 = phdd - psdd * st - psd * ct * thd
        al1 = thdd * cf + psdd * ct * sf - thd * sf * phd + psd * (cf * ct * phd - sf * st * thd)
        al2 = -thdd * sf + psdd * ct * cf - thd * cf * phd - psd * (sf * ct * phd + cf * st * thd)
        t0 = w1 * c2 - w2 * c1
        t1 = w2 * c0 - w0 * c2
        t2 = w0 * c1 - w1 * c0
        k0 = (al1 * c2 - al2 * c1) + (w1 * t2 - w2 * t1)
        k1 = (al2 * c0 - al0 * c2) + (w2 * t0 - w0 * t2)
        k2 = (al0 * c1 - al1 * c0) + (w0 * t1 - w1 * t0)
        iw0 = I00 * w0 + I01 * w1 + I02 * w2
        iw1 = I10 * w0 + I11 * w1 + I12 * w2
        iw2 = I20 * w0 + I21 * w1 + I22 * w2
        h0 = I00 * al0 + I01 * al1 + I02 * al2 + (w1 * iw2 - w2 * iw1)
        h1 = I10 * al0 + I11 * al1 + I12 * al2 + (w2 * iw0 - w0 * iw2)
        h2 = I20 * al0 + I21 * al1 + I22 * al2 + (w0 * iw1 - w1 * iw0)
        fm0 = mass * (xdd + (R00 * k0 + R01 * k1 + R02 * k2) - g0)
        fm1 = mass * (ydd + (R10 * k0 + R11 * k1 + R12 * k2) - g1)
        fm2 = mass * (zdd + (R20 * k0 + R21 * k1 + R22 * k2) - g2)
        rho0 = R00 * c0 + R01 * c1 + R02 * c2
        rho1 = R10 * c0 + R11 * c1 + R12 * c2
        rho2 = R20 * c0 + R21 * c1 + R22 * c2
        fe0 = e0 + R00 * e15 + R01 * e16 + R02 * e17
        fe1 = e1 + R10 * e15 + R11 * e16 + R12 * e17
        fe2 = e2 + R20 * e15 + R21 * e16 + R22 * e17
        ne0 = e3 + R00 * e18 + R01 * e19 + R02 * e20 + (R10 * e8 - R20 * e7) + (R11 * e11 - R21 * e10) + (R12 * e14 - R22 * e13)
        ne1 = e4 + R10 * e18 + R11 * e19 + R12 * e20 + (R20 * e6 - R00 * e8) + (R21 * e9 - R01 * e11) + (R22 * e12 - R02 * e14)
        ne2 = e5 + R20 * e18 + R21 * e19 + R22 * e20 + (R00 * e7 - R10 * e6) + (R01 * e10 - R11 * e9) + (R02 * e13 - R12 * e12)
        q0 = fm0 - fe0
        q1 = fm1 - fe1
        q2 = fm2 - fe2
        q3 = R00 * h0 + R01 * h1 + R02 * h2 + (rho1 * fm2 - rho2 * fm1) - ne0
        q4 = R10 * h0 + R11 * h1 + R12 * h2 + (rho2 * fm0 - rho0 * fm2) - ne1
        q5 = R20 * h0 + R21 * h1 + R22 * h2 + (rho0 * fm1 - rho1 * fm0) - ne2
        fro = 6.0
        r0x = R00 * a00 + R01 * a01 + R02 * a02
        r0y = R10 * a00 + R11 * a01 + R12 * a02
        r0z = R20 * a00 + R21 * a01 + R22 * a02
        l0x = x + r0x - b00
        l0y = y + r0y - b01
        l0z = z + r0z - b02
        len0 = math.sqrt(l0x * l0x + l0y * l0y + l0z * l0z)
        inv0 = 1.0 / len0
        A0_0 = l0x * inv0
        A1_0 = l0y * inv0
        A2_0 = l0z * inv0
        A3_0 = r0y * A2_0 - r0z * A1_0
        A4_0 = r0z * A0_0 - r0x * A2_0
        A5_0 = r0x * A1_0 - r0y * A0_0
        fro += A3_0 * A3_0 + A4_0 * A4_0 + A5_0 * A5_0
        r1x = R00 * a10 + R01 * a11 + R02 * a12
        r1y = R10 * a10 + R11 * a11 + R12 * a12
        r1z = R20 * a10 + R21 * a11 + R22 * a12
        l1x = x + r1x - b10
        l1y = y + r1y - b11
        l1z = z + r1z - b12
        len1 = math.sqrt(l1x * l1x + l1y * l1y + l1z * l1z)
        inv1 = 1.0 / len1
        A0_1 = l1x * inv1
        A1_1 = l1y * inv1
        A2_1 = l1z * inv1
        A3_1 = r1y * A2_1 - r1z * A1_1
        A4_1 = r1z * A0_1 - r1x * A2_1
        A5_1 = r1x * A1_1 - r1y * A0_1
        fro += A3_1 * A3_1 + A4_1 * A4_1 + A5_1 * A5_1
        r2x = R00 * a20 + R01 * a21 + R02 * a22
        r2y = R10 * a20 + R11 * a21 + R12 * a22
        r2z = R20 * a20 + R21 * a21 + R22 * a22
        l2x = x + r2x - b20
        l2y = y + r2y - b21
        l2z = z + r2z - b22
        len2 = math.sqrt(l2x * l2x + l2y * l2y + l2z * l2z)
        inv2 = 1.0 / len2
        A0_2 = l2x * inv2
        A1_2 = l2y * inv2
        A2_2 = l2z * inv2
        A3_2 = r2y * A2_2 - r2z * A1_2
        A4_2 = r2z * A0_2 - r2x * A2_2
        A5_2 = r2x * A1_2 - r2y * A0_2
        fro += A3_2 * A3_2 + A4_2 * A4_2 + A5_2 * A5_2
        r3x = R00 * a30 + R01 * a31 + R02 * a32
        r3y = R10 * a30 + R11 * a31 + R12 * a32
        r3z = R20 * a30 + R21 * a31 + R22 * a32
        l3x = x + r3x - b30
        l3y = y + r3y - b31
        l3z = z + r3z - b32
        len3 = math.sqrt(l3x * l3x + l3y * l3y + l3z * l3z)
        inv3 = 1.0 / len3
        A0_3 = l3x * inv3
        A1_3 = l3y * inv3
        A2_3 = l3z * inv3
        A3_3 = r3y * A2_3 - r3z * A1_3
        A4_3 = r3z * A0_3 - r3x * A2_3
        A5_3 = r3x * A1_3 - r3y * A0_3
        fro += A3_3 * A3_3 + A4_3 * A4_3 + A5_3 * A5_3
        r4x = R00 * a40 + R01 * a41 + R02 * a42
        r4y = R10 * a40 + R11 * a41 + R12 * a42
        r4z = R20 * a40 + R21 * a41 + R22 * a42
        l4x = x + r4x - b40
        l4y = y + r4y - b41
        l4z = z + r4z - b42
        len4 = math.sqrt(l4x * l4x + l4y * l4y + l4z * l4z)
        inv4 = 1.0 / len4
        A0_4 = l4x * inv4
        A1_4 = l4y * inv4
        A2_4 = l4z * inv4
        A3_4 = r4y * A2_4 - r4z * A1_4
        A4_4 = r4z * A0_4 - r4x * A2_4
        A5_4 = r4x * A1_4 - r4y * A0_4
        fro += A3_4 * A3_4 + A4_4 * A4_4 + A5_4 * A5_4
        r5x = R00 * a50 + R01 * a51 + R02 * a52
        r5y = R10 * a50 + R11 * a51 + R12 * a52
        r5z = R20 * a50 + R21 * a51 + R22 * a52
        l5x = x + r5x - b50
        l5y = y + r5y - b51
        l5z = z + r5z - b52
        len5 = math.sqrt(l5x * l5x + l5y * l5y + l5z * l5z)
        inv5 = 1.0 / len5
        A0_5 = l5x * inv5
        A1_5 = l5y * inv5
        A2_5 = l5z * inv5
        A3_5 = r5y * A2_5 - r5z * A1_5
        A4_5 = r5z * A0_5 - r5x * A2_5
        A5_5 = r5x * A1_5 - r5y * A0_5
        fro += A3_5 * A3_5 + A4_5 * A4_5 + A5_5 * A5_5
        y0 = 1.0
        y1 = 1.0
        y2 = 1.0
        y3 = 1.0
        y4 = 1.0
        y5 = 1.0
        s = abs(A1_0) > abs(A0_0)
        tmp = A1_0 if s else A0_0
        A1_0 = A0_0 if s else A1_0
        A0_0 = tmp
        tmp = A1_1 if s else A0_1
        A1_1 = A0_1 if s else A1_1
        A0_1 = tmp
        tmp = A1_2 if s else A0_2
        A1_2 = A0_2 if s else A1_2
        A0_2 = tmp
        tmp = A1_3 if s else A0_3
        A1_3 = A0_3 if s else A1_3
        A0_3 = tmp
        tmp = A1_4 if s else A0_4
        A1_4 = A0_4 if s else A1_4
        A0_4 = tmp
        tmp = A1_5 if s else A0_5
        A1_5 = A0_5 if s else A1_5
        A0_5 = tmp
        tmp = q1 if s else q0
        q1 = q0 if s else q1
        q0 = tmp
        tmp = y1 if s else y0
        y1 = y0 if s else y1
        y0 = tmp
        s = abs(A2_0) > abs(A0_0)
        tmp = A2_0 if s else A0_0
        A2_0 = A0_0 if s else A2_0
        A0_0 = tmp
        tmp = A2_1 if s else A0_1
        A2_1 = A0_1 if s else A2_1
        A0_1 = tmp
        tmp = A2_2 if s else A0_2
        A2_2 = A0_2 if s else A2_2
        A0_2 = tmp
        tmp = A2_3 if s else A0_3
        A2_3 = A0_3 if s else A2_3
        A0_3 = tmp
        tmp = A2_4 if s else A0_4
        A2_4 = A0_4 if s else A2_4
        A0_4 = tmp
        tmp = A2_5 if s else A0_5
        A2_5 = A0_5 if s else A2_5
        A0_5 = tmp
        tmp = q2 if s else q0
        q2 = q0 if s else q2
        q0 = tmp
        tmp = y2 if s else y0
        y2 = y0 if s else y2
        y0 = tmp
        s = abs(A3_0) > abs(A0_0)
        tmp = A3_0 if s else A0_0
        A3_0 = A0_0 if s else A3_0
        A0_0 = tmp
        tmp = A3_1 if s else A0_1
        A3_1 = A0_1 if s else A3_1
        A0_1 = tmp
        tmp = A3_2 if s else A0_2
        A3_2 = A0_2 if s else A3_2
        A0_2 = tmp
        tmp = A3_3 if s else A0_3
        A3_3 = A0_3 if s else A3_3
        A0_3 = tmp
        tmp = A3_4 if s else A0_4
        A3_4 = A0_4 if s else A3_4
        A0_4 = tmp
        tmp = A3_5 if s else A0_5
        A3_5 = A0_5 if s else A3_5
        A0_5 = tmp
        tmp = q3 if s else q0
        q3 = q0 if s else q3
        q0 = tmp
        tmp = y3 if s else y0
        y3 = y0 if s else y3
        y0 = tmp
        s = abs(A4_0) > abs(A0_0)
        tmp = A4_0 if s else A0_0
        A4_0 = A0_0 if s else A4_0
        A0_0 = tmp
        tmp = A4_1 if s else A0_1
        A4_1 = A0_1 if s else A4_1
        A0_1 = tmp
        tmp = A4_2 if s else A0_2
        A4_2 = A0_2 if s else A4_2
        A0_2 = tmp
        tmp = A4_3 if s else A0_3
        A4_3 = A0_3 if s else A4_3
        A0_3 = tmp
        tmp = A4_4 if s else A0_4
        A4_4 = A0_4 if s else A4_4
        A0_4 = tmp
        tmp = A4_5 if s else A0_5
        A4_5 = A0_5 if s else A4_5
        A0_5 = tmp
        tmp = q4 if s else q0
        q4 = q0 if s else q4
        q0 = tmp
        tmp = y4 if s else y0
        y4 = y0 if s else y4
        y0 = tmp
        s = abs(A5_0) > abs(A0_0)
        tmp = A5_0 if s else A0_0
        A5_0 = A0_0 if s else A5_0
        A0_0 = tmp
        tmp = A5_1 if s else A0_1
        A5_1 = A0_1 if s else A5_1
        A0_1 = tmp
        tmp = A5_2 if s else A0_2
        A5_2 = A0_2 if s else A5_2
        A0_2 = tmp
        tmp = A5_3 if s else A0_3
        A5_3 = A0_3 if s else A5_3
        A0_3 = tmp
        tmp = A5_4 if s else A0_4
        A5_4 = A0_4 if s else A5_4
        A0_4 = tmp
        tmp = A5_5 if s else A0_5
        A5_5 = A0_5 if s else A5_5
        A0_5 = tmp
        tmp = q5 if s else q0
        q5 = q0 if s else q5
        q0 = tmp
        tmp = y5 if s else y0
        y5 = y0 if s else y5
        y0 = tmp
        d0 = 1.0 / A0_0
        f = A1_0 * d0
        A1_1 -= f * A0_1
        A1_2 -= f * A0_2
        A1_3 -= f * A0_3
        A1_4 -= f * A0_4
        A1_5 -= f * A0_5
        q1 -= f * q0
        y1 += abs(f) * y0
        f = A2_0 * d0
        A2_1 -= f * A0_1
        A2_2 -= f * A0_2
        A2_3 -= f * A0_3
        A2_4 -= f * A0_4
        A2_5 -= f * A0_5
        q2 -= f * q0
        y2 += abs(f) * y0
        f = A3_0 * d0
        A3_1 -= f * A0_1
        A3_2 -= f * A0_2
        A3_3 -= f * A0_3
        A3_4 -= f * A0_4
        A3_5 -= f * A0_5
        q3 -= f * q0
        y3 += abs(f) * y0
        f = A4_0 * d0
        A4_1 -= f * A0_1
        A4_2 -= f * A0_2
        A4_3 -= f * A0_3
        A4_4 -= f * A0_4
        A4_5 -= f * A0_5
        q4 -= f * q0
        y4 += abs(f) * y0
        f = A5_0 * d0
        A5_1 -= f * A0_1
        A5_2 -= f * A0_2
        A5_3 -= f * A0_3
        A5_4 -= f * A0_4
        A5_5 -= f * A0_5
        q5 -= f * q0
        y5 += abs(f) * y0
        s = abs(A2_1) > abs(A1_1)
        tmp = A2_1 if s else A1_1
        A2_1 = A1_1 if s else A2_1
        A1_1 = tmp
        tmp = A2_2 if s else A1_2
        A2_2 = A1_2 if s else A2_2
        A1_2 = tmp
        tmp = A2_3 if s else A1_3
        A2_3 = A1_3 if s else A2_3
        A1_3 = tmp
        tmp = A2_4 if s else A1_4
        A2_4 = A1_4 if s else A2_4
        A1_4 = tmp
        tmp = A2_5 if s else A1_5
        A2_5 = A1_5 if s else A2_5
        A1_5 = tmp
        tmp = q2 if s else q1
        q2 = q1 if s else q2
        q1 = tmp
        tmp = y2 if s else y1
        y2 = y1 if s else y2
        y1 = tmp
        s = abs(A3_1) > abs(A1_1)
        tmp = A3_1 if s else A1_1
        A3_1 = A1_1 if s else A3_1
        A1_1 = tmp
        tmp = A3_2 if s else A1_2
        A3_2 = A1_2 if s else A3_2
        A1_2 = tmp
        tmp = A3_3 if s else A1_3
        A3_3 = A1_3 if s else A3_3
        A1_3 = tmp
        tmp = A3_4 if s else A1_4
        A3_4 = A1_4 if s else A3_4
        A1_4 = tmp
        tmp = A3_5 if s else A1_5
        A3_5 = A1_5 if s else A3_5
        A1_5 = tmp
        tmp = q3 if s else q1
        q3 = q1 if s else q3
        q1 = tmp
        tmp = y3 if s else y1
        y3 = y1 if s else y3
        y1 = tmp
        s = abs(A4_1) > abs(A1_1)
        tmp = A4_1 if s else A1_1
        A4_1 = A1_1 if s else A4_1
        A1_1 = tmp
        tmp = A4_2 if s else A1_2
        A4_2 = A1_2 if s else A4_2
        A1_2 = tmp
        tmp = A4_3 if s else A1_3
        A4_3 = A1_3 if s else A4_3
        A1_3 = tmp
        tmp = A4_4 if s else A1_4
        A4_4 = A1_4 if s else A4_4
        A1_4 = tmp
        tmp = A4_5 if s else A1_5
        A4_5 = A1_5 if s else A4_5
        A1_5 = tmp
        tmp = q4 if s else q1
        q4 = q1 if s else q4
        q1 = tmp
        tmp = y4 if s else y1
        y4 = y1 if s else y4
        y1 = tmp
        s = abs(A5_1) > abs(A1_1)
        tmp = A5_1 if s else A1_1
        A5_1 = A1_1 if s else A5_1
        A1_1 = tmp
        tmp = A5_2 if s else A1_2
        A5_2 = A1_2 if s else A5_2
        A1_2 = tmp
        tmp = A5_3 if s else A1_3
        A5_3 = A1_3 if s else A5_3
        A1_3 = tmp
        tmp = A5_4 if s else A1_4
        A5_4 = A1_4 if s else A5_4
        A1_4 = tmp
        tmp = A5_5 if s else A1_5
        A5_5 = A1_5 if s else A5_5
        A1_5 = tmp
        tmp = q5 if s else q1
        q5 = q1 if s else q5
        q1 = tmp
        tmp = y5 if s else y1
        y5 = y1 if s else y5
        y1 = tmp
        d1 = 1.0 / A1_1
        f = A2_1 * d1
        A2_2 -= f * A1_2
        A2_3 -= f * A1_3
        A2_4 -= f * A1_4
        A2_5 -= f * A1_5
        q2 -= f * q1
        y2 += abs(f) * y1
        f = A3_1 * d1
        A3_2 -= f * A1_2
        A3_3 -= f * A1_3
        A3_4 -= f * A1_4
        A3_5 -= f * A1_5
        q3 -= f * q1
        y3 += abs(f) * y1
        f = A4_1 * d1
        A4_2 -= f * A1_2
        A4_3 -= f * A1_3
        A4_4 -= f * A1_4
        A4_5 -= f * A1_5
        q4 -= f * q1
        y4 += abs(f) * y1
        f = A5_1 * d1
        A5_2 -= f * A1_2
        A5_3 -= f * A1_3
        A5_4 -= f * A1_4
        A5_5 -= f * A1_5
        q5 -= f * q1
        y5 += abs(f) * y1
        s = abs(A3_2) > abs(A2_2)
        tmp = A3_2 if s else A2_2
        A3_2 = A2_2 if s else A3_2
        A2_2 = tmp
        tmp = A3_3 if s else A2_3
        A3_3 = A2_3 if s else A3_3
        A2_3 = tmp
        tmp = A3_4 if s else A2_4
        A3_4 = A2_4 if s else A3_4
        A2_4 = tmp
        tmp = A3_5 if s else A2_5
        A3_5 = A2_5 if s else A3_5
        A2_5 = tmp
        tmp = q3 if s else q2
        q3 = q2 if s else q3
        q2 = tmp
        tmp = y3 if s else y2
        y3 = y2 if s else y3
        y2 = tmp
        s = abs(A4_2) > abs(A2_2)
        tmp = A4_2 if s else A2_2
        A4_2 = A2_2 if s else A4_2
        A2_2 = tmp
        tmp = A4_3 if s else A2_3
        A4_3 = A2_3 if s else A4_3
        A2_3 = tmp
        tmp = A4_4 if s else A2_4
        A4_4 = A2_4 if s else A4_4
        A2_4 = tmp
        tmp = A4_5 if s else A2_5
        A4_5 = A2_5 if s else A4_5
        A2_5 = tmp
        tmp = q4 if s else q2
        q4 = q2 if s else q4
        q2 = tmp
        tmp = y4 if s else y2
        y4 = y2 if s else y4
        y2 = tmp
        s = abs(A5_2) > abs(A2_2)
        tmp = A5_2 if s else A2_2
        A5_2 = A2_2 if s else A5_2
        A2_2 = tmp
        tmp = A5_3 if s else A2_3
        A5_3 = A2_3 if s else A5_3
        A2_3 = tmp
        tmp = A5_4 if s else A2_4
        A5_4 = A2_4 if s else A5_4
        A2_4 = tmp
        tmp = A5_5 if s else A2_5
        A5_5 = A2_5 if s else A5_5
        A2_5 = tmp
        tmp = q5 if s else q2
        q5 = q2 if s else q5
        q2 = tmp
        tmp = y5 if s else y2
        y5 = y2 if s else y5
        y2 = tmp
        d2 = 1.0 / A2_2
        f = A3_2 * d2
        A3_3 -= f * A2_3
        A3_4 -= f * A2_4
        A3_5 -= f * A2_5
        q3 -= f * q2
        y3 += abs(f) * y2
        f = A4_2 * d2
        A4_3 -= f * A2_3
        A4_4 -= f * A2_4
        A4_5 -= f * A2_5
        q4 -= f * q2
        y4 += abs(f) * y2
        f = A5_2 * d2
        A5_3 -= f * A2_3
        A5_4 -= f * A2_4
        A5_5 -= f * A2_5
        q5 -= f * q2
        y5 += abs(f) * y2
        s = abs(A4_3) > abs(A3_3)
        tmp = A4_3 if s else A3_3
        A4_3 = A3_3 if s else A4_3
        A3_3 = tmp
        tmp = A4_4 if s else A3_4
        A4_4 = A3_4 if s else A4_4
        A3_4 = tmp
        tmp = A4_5 if s else A3_5
        A4_5 = A3_5 if s else A4_5
        A3_5 = tmp
        tmp = q4 if s else q3
        q4 = q3 if s else q4
        q3 = tmp
        tmp = y4 if s else y3
        y4 = y3 if s else y4
        y3 = tmp
        s = abs(A5_3) > abs(A3_3)
        tmp = A5_3 if s else A3_3
        A5_3 = A3_3 if s else A5_3
        A3_3 = tmp
        tmp = A5_4 if s else A3_4
        A5_4 = A3_4 if s else A5_4
        A3_4 = tmp
        tmp = A5_5 if s else A3_5
        A5_5 = A3_5 if s else A5_5
        A3_5 = tmp
        tmp = q5 if s else q3
        q5 = q3 if s else q5
        q3 = tmp
        tmp = y5 if s else y3
        y5 = y3 if s else y5
        y3 = tmp
        d3 = 1.0 / A3_3
        f = A4_3 * d3
        A4_4 -= f * A3_4
        A4_5 -= f * A3_5
        q4 -= f * q3
        y4 += abs(f) * y3
        f = A5_3 * d3
        A5_4 -= f * A3_4
        A5_5 -= f * A3_5
        q5 -= f * q3
        y5 += abs(f) * y3
        s = abs(A5_4) > abs(A4_4)
        tmp = A5_4 if s else A4_4
        A5_4 = A4_4 if s else A5_4
        A4_4 = tmp
        tmp = A5_5 if s else A4_5
        A5_5 = A4_5 if s else A5_5
        A4_5 = tmp
        tmp = q5 if s else q4
        q5 = q4 if s else q5
        q4 = tmp
        tmp = y5 if s else y4
        y5 = y4 if s else y5
        y4 = tmp
        d4 = 1.0 / A4_4
        f = A5_4 * d4
        A5_5 -= f * A4_5
        q5 -= f * q4
        y5 += abs(f) * y4
        d5 = 1.0 / A5_5
        F5 = (q5) * d5
        z5 = (y5) * abs(d5)
        F4 = (q4 - A4_5 * F5) * d4
        z4 = (y4 + abs(A4_5) * z5) * abs(d4)
        F3 = (q3 - A3_4 * F4 - A3_5 * F5) * d3
        z3 = (y3 + abs(A3_4) * z4 + abs(A3_5) * z5) * abs(d3)
        F2 = (q2 - A2_3 * F3 - A2_4 * F4 - A2_5 * F5) * d2
        z2 = (y2 + abs(A2_3) * z3 + abs(A2_4) * z4 + abs(A2_5) * z5) * abs(d2)
        F1 = (q1 - A1_2 * F2 - A1_3 * F3 - A1_4 * F4 - A1_5 * F5) * d1
        z1 = (y1 + abs(A1_2) * z2 + abs(A1_3) * z3 + abs(A1_4) * z4 + abs(A1_5) * z5) * abs(d1)
        F0 = (q0 - A0_1 * F1 - A0_2 * F2 - A0_3 * F3 - A0_4 * F4 - A0_5 * F5) * d0
        z0 = (y0 + abs(A0_1) * z1 + abs(A0_2) * z2 + abs(A0_3) * z3 + abs(A0_4) * z4 + abs(A0_5) * z5) * abs(d0)
        zm = max(max(max(z0, z1), max(z2, z3)), max(z4, z5))
        bound = math.sqrt(6.0 * fro) * zm
        B[2688 + k] = F0
        B[2752 + k] = F1
        B[2816 + k] = F2
        B[2880 + k] = F3
        B[2944 + k] = F4
        B[3008 + k] = F5
        B[3072 + k] = len0
        B[3136 + k] = len1
        B[3200 + k] = len2
        B[3264 + k] = len3
        B[3328 + k] = len4
        B[3392 + k] = len5
        B[3456 + k] = bound


@njit(**JIT)
def lane_speeds(B, m, C):
    """Lanes k < m of B: leg speeds sp0-5."""
    a00 = C[0]
    a01 = C[1]
    a02 = C[2]
    a10 = C[3]
    a11 = C[4]
    a12 = C[5]
    a20 = C[6]
    a21 = C[7]
    a22 = C[8]
    a30 = C[9]
    a31 = C[10]
    a32 = C[11]
    a40 = C[12]
    a41 = C[13]
    a42 = C[14]
    a50 = C[15]
    a51 = C[16]
    a52 = C[17]
    b00 = C[18]
    b01 = C[19]
    b02 = C[20]
    b10 = C[21]
    b11 = C[22]
    b12 = C[23]
    b20 = C[24]
    b21 = C[25]
    b22 = C[26]
    b30 = C[27]
    b31 = C[28]
    b32 = C[29]
    b40 = C[30]
    b41 = C[31]
    b42 = C[32]
    b50 = C[33]
    b51 = C[34]
    b52 = C[35]
    for k in range(m):
        x = B[0 + k]
        y = B[64 + k]
        z = B[128 + k]
        cf = B[192 + k]
        sf = B[256 + k]
        ct = B[320 + k]
        st = B[384 + k]
        cp = B[448 + k]
        sp = B[512 + k]
        xd = B[576 + k]
        yd = B[640 + k]
        zd = B[704 + k]
        phd = B[768 + k]
        thd = B[832 + k]
        psd = B[896 + k]
        R00 = cp * ct
        R01 = cp * st * sf - sp * cf
        R02 = cp * st * cf + sp * sf
        R10 = sp * ct
        R11 = sp * st * sf + cp * cf
        R12 = sp * st * cf - cp * sf
        R20 = -st
        R21 = ct * sf
        R22 = ct * cf
        w0 = phd - psd * st
        w1 = thd * cf + psd * ct * sf
        w2 = -thd * sf + psd * ct * cf
        wb0 = R00 * w0 + R01 * w1 + R02 * w2
        wb1 = R10 * w0 + R11 * w1 + R12 * w2
        wb2 = R20 * w0 + R21 * w1 + R22 * w2
        r0x = R00 * a00 + R01 * a01 + R02 * a02
        r0y = R10 * a00 + R11 * a01 + R12 * a02
        r0z = R20 * a00 + R21 * a01 + R22 * a02
        l0x = x + r0x - b00
        l0y = y + r0y - b01
        l0z = z + r0z - b02
        len0 = math.sqrt(l0x * l0x + l0y * l0y + l0z * l0z)
        inv0 = 1.0 / len0
        A0_0 = l0x * inv0
        A1_0 = l0y * inv0
        A2_0 = l0z * inv0
        sp0 = A0_0 * (xd + (wb1 * r0z - wb2 * r0y)) + A1_0 * (yd + (wb2 * r0x - wb0 * r0z)) + A2_0 * (zd + (wb0 * r0y - wb1 * r0x))
        r1x = R00 * a10 + R01 * a11 + R02 * a12
        r1y = R10 * a10 + R11 * a11 + R12 * a12
        r1z = R20 * a10 + R21 * a11 + R22 * a12
        l1x = x + r1x - b10
        l1y = y + r1y - b11
        l1z = z + r1z - b12
        len1 = math.sqrt(l1x * l1x + l1y * l1y + l1z * l1z)
        inv1 = 1.0 / len1
        A0_1 = l1x * inv1
        A1_1 = l1y * inv1
        A2_1 = l1z * inv1
        sp1 = A0_1 * (xd + (wb1 * r1z - wb2 * r1y)) + A1_1 * (yd + (wb2 * r1x - wb0 * r1z)) + A2_1 * (zd + (wb0 * r1y - wb1 * r1x))
        r2x = R00 * a20 + R01 * a21 + R02 * a22
        r2y = R10 * a20 + R11 * a21 + R12 * a22
        r2z = R20 * a20 + R21 * a21 + R22 * a22
        l2x = x + r2x - b20
        l2y = y + r2y - b21
        l2z = z + r2z - b22
        len2 = math.sqrt(l2x * l2x + l2y * l2y + l2z * l2z)
        inv2 = 1.0 / len2
        A0_2 = l2x * inv2
        A1_2 = l2y * inv2
        A2_2 = l2z * inv2
        sp2 = A0_2 * (xd + (wb1 * r2z - wb2 * r2y)) + A1_2 * (yd + (wb2 * r2x - wb0 * r2z)) + A2_2 * (zd + (wb0 * r2y - wb1 * r2x))
        r3x = R00 * a30 + R01 * a31 + R02 * a32
        r3y = R10 * a30 + R11 * a31 + R12 * a32
        r3z = R20 * a30 + R21 * a31 + R22 * a32
        l3x = x + r3x - b30
        l3y = y + r3y - b31
        l3z = z + r3z - b32
        len3 = math.sqrt(l3x * l3x + l3y * l3y + l3z * l3z)
        inv3 = 1.0 / len3
        A0_3 = l3x * inv3
        A1_3 = l3y * inv3
        A2_3 = l3z * inv3
        sp3 = A0_3 * (xd + (wb1 * r3z - wb2 * r3y)) + A1_3 * (yd + (wb2 * r3x - wb0 * r3z)) + A2_3 * (zd + (wb0 * r3y - wb1 * r3x))
        r4x = R00 * a40 + R01 * a41 + R02 * a42
        r4y = R10 * a40 + R11 * a41 + R12 * a42
        r4z = R20 * a40 + R21 * a41 + R22 * a42
        l4x = x + r4x - b40
        l4y = y + r4y - b41
        l4z = z + r4z - b42
        len4 = math.sqrt(l4x * l4x + l4y * l4y + l4z * l4z)
        inv4 = 1.0 / len4
        A0_4 = l4x * inv4
        A1_4 = l4y * inv4
        A2_4 = l4z * inv4
        sp4 = A0_4 * (xd + (wb1 * r4z - wb2 * r4y)) + A1_4 * (yd + (wb2 * r4x - wb0 * r4z)) + A2_4 * (zd + (wb0 * r4y - wb1 * r4x))
        r5x = R00 * a50 + R01 * a51 + R02 * a52
        r5y = R10 * a50 + R11 * a51 + R12 * a52
        r5z = R20 * a50 + R21 * a51 + R22 * a52
        l5x = x + r5x - b50
        l5y = y + r5y - b51
        l5z = z + r5z - b52
        len5 = math.sqrt(l5x * l5x + l5y * l5y + l5z * l5z)
        inv5 = 1.0 / len5
        A0_5 = l5x * inv5
        A1_5 = l5y * inv5
        A2_5 = l5z * inv5
        sp5 = A0_5 * (xd + (wb1 * r5z - wb2 * r5y)) + A1_5 * (yd + (wb2 * r5x - wb0 * r5z)) + A2_5 * (zd + (wb0 * r5y - wb1 * r5x))
        B[3520 + k] = sp0
        B[3584 + k] = sp1
        B[3648 + k] = sp2
        B[3712 + k] = sp3
        B[3776 + k] = sp4
        B[3840 + k] = sp5


@njit(**JIT)
def lane_leg_wrench(B, m, C, G):
    """Lanes k < m of B: the legs' inertia and weight, subtracted from rows e0-5."""
    a00 = C[0]
    a01 = C[1]
    a02 = C[2]
    a10 = C[3]
    a11 = C[4]
    a12 = C[5]
    a20 = C[6]
    a21 = C[7]
    a22 = C[8]
    a30 = C[9]
    a31 = C[10]
    a32 = C[11]
    a40 = C[12]
    a41 = C[13]
    a42 = C[14]
    a50 = C[15]
    a51 = C[16]
    a52 = C[17]
    b00 = C[18]
    b01 = C[19]
    b02 = C[20]
    b10 = C[21]
    b11 = C[22]
    b12 = C[23]
    b20 = C[24]
    b21 = C[25]
    b22 = C[26]
    b30 = C[27]
    b31 = C[28]
    b32 = C[29]
    b40 = C[30]
    b41 = C[31]
    b42 = C[32]
    b50 = C[33]
    b51 = C[34]
    b52 = C[35]
    g0 = C[49]
    g1 = C[50]
    g2 = C[51]
    mc0 = G[0]
    ec0 = G[1]
    ic0 = G[2]
    mp0 = G[3]
    ep0 = G[4]
    ip0 = G[5]
    mc1 = G[6]
    ec1 = G[7]
    ic1 = G[8]
    mp1 = G[9]
    ep1 = G[10]
    ip1 = G[11]
    mc2 = G[12]
    ec2 = G[13]
    ic2 = G[14]
    mp2 = G[15]
    ep2 = G[16]
    ip2 = G[17]
    mc3 = G[18]
    ec3 = G[19]
    ic3 = G[20]
    mp3 = G[21]
    ep3 = G[22]
    ip3 = G[23]
    mc4 = G[24]
    ec4 = G[25]
    ic4 = G[26]
    mp4 = G[27]
    ep4 = G[28]
    ip4 = G[29]
    mc5 = G[30]
    ec5 = G[31]
    ic5 = G[32]
    mp5 = G[33]
    ep5 = G[34]
    ip5 = G[35]
    for k in range(m):
        x = B[0 + k]
        y = B[64 + k]
        z = B[128 + k]
        cf = B[192 + k]
        sf = B[256 + k]
        ct = B[320 + k]
        st = B[384 + k]
        cp = B[448 + k]
        sp = B[512 + k]
        xd = B[576 + k]
        yd = B[640 + k]
        zd = B[704 + k]
        phd = B[768 + k]
        thd = B[832 + k]
        psd = B[896 + k]
        xdd = B[960 + k]
        ydd = B[1024 + k]
        zdd = B[1088 + k]
        phdd = B[1152 + k]
        thdd = B[1216 + k]
        psdd = B[1280 + k]
        e0 = B[1344 + k]
        e1 = B[1408 + k]
        e2 = B[1472 + k]
        e3 = B[1536 + k]
        e4 = B[1600 + k]
        e5 = B[1664 + k]
        R00 = cp * ct
        R01 = cp * st * sf - sp * cf
        R02 = cp * st * cf + sp * sf
        R10 = sp * ct
        R11 = sp * st * sf + cp * cf
        R12 = sp * st * cf - cp * sf
        R20 = -st
        R21 = ct * sf
        R22 = ct * cf
        w0 = phd - psd * st
        w1 = thd * cf + psd * ct * sf
        w2 = -thd * sf + psd * ct * cf
        al0 = phdd - psdd * st - psd * ct * thd
        al1 = thdd * cf + psdd * ct * sf - thd * sf * phd + psd * (cf * ct * phd - sf * st * thd)
        al2 = -thdd * sf + psdd * ct * cf - thd * cf * phd - psd * (sf * ct * phd + cf * st * thd)
        wb0 = R00 * w0 + R01 * w1 + R02 * w2
        wb1 = R10 * w0 + R11 * w1 + R12 * w2
        wb2 = R20 * w0 + R21 * w1 + R22 * w2
        ab0 = R00 * al0 + R01 * al1 + R02 * al2
        ab1 = R10 * al0 + R11 * al1 + R12 * al2
        ab2 = R20 * al0 + R21 * al1 + R22 * al2
        W0 = 0.0
        W1 = 0.0
        W2 = 0.0
        W3 = 0.0
        W4 = 0.0
        W5 = 0.0
        r0x = R00 * a00 + R01 * a01 + R02 * a02
        r0y = R10 * a00 + R11 * a01 + R12 * a02
        r0z = R20 * a00 + R21 * a01 + R22 * a02
        l0x = x + r0x - b00
        l0y = y + r0y - b01
        l0z = z + r0z - b02
        len0 = math.sqrt(l0x * l0x + l0y * l0y + l0z * l0z)
        inv0 = 1.0 / len0
        A0_0 = l0x * inv0
        A1_0 = l0y * inv0
        A2_0 = l0z * inv0
        ux = A0_0
        uy = A1_0
        uz = A2_0
        tx = wb1 * r0z - wb2 * r0y
        ty = wb2 * r0x - wb0 * r0z
        tz = wb0 * r0y - wb1 * r0x
        vx = xd + tx
        vy = yd + ty
        vz = zd + tz
        Ld = ux * vx + uy * vy + uz * vz
        ax = xdd + (ab1 * r0z - ab2 * r0y) + (wb1 * tz - wb2 * ty)
        ay = ydd + (ab2 * r0x - ab0 * r0z) + (wb2 * tx - wb0 * tz)
        az = zdd + (ab0 * r0y - ab1 * r0x) + (wb0 * ty - wb1 * tx)
        Ldd = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - Ld * Ld) * inv0
        udx = (vx - Ld * ux) * inv0
        udy = (vy - Ld * uy) * inv0
        udz = (vz - Ld * uz) * inv0
        uddx = (ax - Ldd * ux - 2.0 * Ld * udx) * inv0
        uddy = (ay - Ldd * uy - 2.0 * Ld * udy) * inv0
        uddz = (az - Ldd * uz - 2.0 * Ld * udz) * inv0
        sp = len0 - ep0
        cm = ec0 * mc0
        pm = sp * mp0
        it = ic0 + ip0
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        mg = cm + pm
        Xx = cm * (ec0 * uddx) + pm * apx + it * uddx - mg * g0
        Xy = cm * (ec0 * uddy) + pm * apy + it * uddy - mg * g1
        Xz = cm * (ec0 * uddz) + pm * apz + it * uddz - mg * g2
        axial = mp0 * ((apx - g0) * ux + (apy - g1) * uy + (apz - g2) * uz)
        xu = Xx * ux + Xy * uy + Xz * uz
        qx = (Xx - xu * ux) * inv0 + axial * ux
        qy = (Xy - xu * uy) * inv0 + axial * uy
        qz = (Xz - xu * uz) * inv0 + axial * uz
        W0 += qx
        W1 += qy
        W2 += qz
        W3 += r0y * qz - r0z * qy
        W4 += r0z * qx - r0x * qz
        W5 += r0x * qy - r0y * qx
        r1x = R00 * a10 + R01 * a11 + R02 * a12
        r1y = R10 * a10 + R11 * a11 + R12 * a12
        r1z = R20 * a10 + R21 * a11 + R22 * a12
        l1x = x + r1x - b10
        l1y = y + r1y - b11
        l1z = z + r1z - b12
        len1 = math.sqrt(l1x * l1x + l1y * l1y + l1z * l1z)
        inv1 = 1.0 / len1
        A0_1 = l1x * inv1
        A1_1 = l1y * inv1
        A2_1 = l1z * inv1
        ux = A0_1
        uy = A1_1
        uz = A2_1
        tx = wb1 * r1z - wb2 * r1y
        ty = wb2 * r1x - wb0 * r1z
        tz = wb0 * r1y - wb1 * r1x
        vx = xd + tx
        vy = yd + ty
        vz = zd + tz
        Ld = ux * vx + uy * vy + uz * vz
        ax = xdd + (ab1 * r1z - ab2 * r1y) + (wb1 * tz - wb2 * ty)
        ay = ydd + (ab2 * r1x - ab0 * r1z) + (wb2 * tx - wb0 * tz)
        az = zdd + (ab0 * r1y - ab1 * r1x) + (wb0 * ty - wb1 * tx)
        Ldd = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - Ld * Ld) * inv1
        udx = (vx - Ld * ux) * inv1
        udy = (vy - Ld * uy) * inv1
        udz = (vz - Ld * uz) * inv1
        uddx = (ax - Ldd * ux - 2.0 * Ld * udx) * inv1
        uddy = (ay - Ldd * uy - 2.0 * Ld * udy) * inv1
        uddz = (az - Ldd * uz - 2.0 * Ld * udz) * inv1
        sp = len1 - ep1
        cm = ec1 * mc1
        pm = sp * mp1
        it = ic1 + ip1
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        mg = cm + pm
        Xx = cm * (ec1 * uddx) + pm * apx + it * uddx - mg * g0
        Xy = cm * (ec1 * uddy) + pm * apy + it * uddy - mg * g1
        Xz = cm * (ec1 * uddz) + pm * apz + it * uddz - mg * g2
        axial = mp1 * ((apx - g0) * ux + (apy - g1) * uy + (apz - g2) * uz)
        xu = Xx * ux + Xy * uy + Xz * uz
        qx = (Xx - xu * ux) * inv1 + axial * ux
        qy = (Xy - xu * uy) * inv1 + axial * uy
        qz = (Xz - xu * uz) * inv1 + axial * uz
        W0 += qx
        W1 += qy
        W2 += qz
        W3 += r1y * qz - r1z * qy
        W4 += r1z * qx - r1x * qz
        W5 += r1x * qy - r1y * qx
        r2x = R00 * a20 + R01 * a21 + R02 * a22
        r2y = R10 * a20 + R11 * a21 + R12 * a22
        r2z = R20 * a20 + R21 * a21 + R22 * a22
        l2x = x + r2x - b20
        l2y = y + r2y - b21
        l2z = z + r2z - b22
        len2 = math.sqrt(l2x * l2x + l2y * l2y + l2z * l2z)
        inv2 = 1.0 / len2
        A0_2 = l2x * inv2
        A1_2 = l2y * inv2
        A2_2 = l2z * inv2
        ux = A0_2
        uy = A1_2
        uz = A2_2
        tx = wb1 * r2z - wb2 * r2y
        ty = wb2 * r2x - wb0 * r2z
        tz = wb0 * r2y - wb1 * r2x
        vx = xd + tx
        vy = yd + ty
        vz = zd + tz
        Ld = ux * vx + uy * vy + uz * vz
        ax = xdd + (ab1 * r2z - ab2 * r2y) + (wb1 * tz - wb2 * ty)
        ay = ydd + (ab2 * r2x - ab0 * r2z) + (wb2 * tx - wb0 * tz)
        az = zdd + (ab0 * r2y - ab1 * r2x) + (wb0 * ty - wb1 * tx)
        Ldd = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - Ld * Ld) * inv2
        udx = (vx - Ld * ux) * inv2
        udy = (vy - Ld * uy) * inv2
        udz = (vz - Ld * uz) * inv2
        uddx = (ax - Ldd * ux - 2.0 * Ld * udx) * inv2
        uddy = (ay - Ldd * uy - 2.0 * Ld * udy) * inv2
        uddz = (az - Ldd * uz - 2.0 * Ld * udz) * inv2
        sp = len2 - ep2
        cm = ec2 * mc2
        pm = sp * mp2
        it = ic2 + ip2
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        mg = cm + pm
        Xx = cm * (ec2 * uddx) + pm * apx + it * uddx - mg * g0
        Xy = cm * (ec2 * uddy) + pm * apy + it * uddy - mg * g1
        Xz = cm * (ec2 * uddz) + pm * apz + it * uddz - mg * g2
        axial = mp2 * ((apx - g0) * ux + (apy - g1) * uy + (apz - g2) * uz)
        xu = Xx * ux + Xy * uy + Xz * uz
        qx = (Xx - xu * ux) * inv2 + axial * ux
        qy = (Xy - xu * uy) * inv2 + axial * uy
        qz = (Xz - xu * uz) * inv2 + axial * uz
        W0 += qx
        W1 += qy
        W2 += qz
        W3 += r2y * qz - r2z * qy
        W4 += r2z * qx - r2x * qz
        W5 += r2x * qy - r2y * qx
        r3x = R00 * a30 + R01 * a31 + R02 * a32
        r3y = R10 * a30 + R11 * a31 + R12 * a32
        r3z = R20 * a30 + R21 * a31 + R22 * a32
        l3x = x + r3x - b30
        l3y = y + r3y - b31
        l3z = z + r3z - b32
        len3 = math.sqrt(l3x * l3x + l3y * l3y + l3z * l3z)
        inv3 = 1.0 / len3
        A0_3 = l3x * inv3
        A1_3 = l3y * inv3
        A2_3 = l3z * inv3
        ux = A0_3
        uy = A1_3
        uz = A2_3
        tx = wb1 * r3z - wb2 * r3y
        ty = wb2 * r3x - wb0 * r3z
        tz = wb0 * r3y - wb1 * r3x
        vx = xd + tx
        vy = yd + ty
        vz = zd + tz
        Ld = ux * vx + uy * vy + uz * vz
        ax = xdd + (ab1 * r3z - ab2 * r3y) + (wb1 * tz - wb2 * ty)
        ay = ydd + (ab2 * r3x - ab0 * r3z) + (wb2 * tx - wb0 * tz)
        az = zdd + (ab0 * r3y - ab1 * r3x) + (wb0 * ty - wb1 * tx)
        Ldd = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - Ld * Ld) * inv3
        udx = (vx - Ld * ux) * inv3
        udy = (vy - Ld * uy) * inv3
        udz = (vz - Ld * uz) * inv3
        uddx = (ax - Ldd * ux - 2.0 * Ld * udx) * inv3
        uddy = (ay - Ldd * uy - 2.0 * Ld * udy) * inv3
        uddz = (az - Ldd * uz - 2.0 * Ld * udz) * inv3
        sp = len3 - ep3
        cm = ec3 * mc3
        pm = sp * mp3
        it = ic3 + ip3
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        mg = cm + pm
        Xx = cm * (ec3 * uddx) + pm * apx + it * uddx - mg * g0
        Xy = cm * (ec3 * uddy) + pm * apy + it * uddy - mg * g1
        Xz = cm * (ec3 * uddz) + pm * apz + it * uddz - mg * g2
        axial = mp3 * ((apx - g0) * ux + (apy - g1) * uy + (apz - g2) * uz)
        xu = Xx * ux + Xy * uy + Xz * uz
        qx = (Xx - xu * ux) * inv3 + axial * ux
        qy = (Xy - xu * uy) * inv3 + axial * uy
        qz = (Xz - xu * uz) * inv3 + axial * uz
        W0 += qx
        W1 += qy
        W2 += qz
        W3 += r3y * qz - r3z * qy
        W4 += r3z * qx - r3x * qz
        W5 += r3x * qy - r3y * qx
        r4x = R00 * a40 + R01 * a41 + R02 * a42
        r4y = R10 * a40 + R11 * a41 + R12 * a42
        r4z = R20 * a40 + R21 * a41 + R22 * a42
        l4x = x + r4x - b40
        l4y = y + r4y - b41
        l4z = z + r4z - b42
        len4 = math.sqrt(l4x * l4x + l4y * l4y + l4z * l4z)
        inv4 = 1.0 / len4
        A0_4 = l4x * inv4
        A1_4 = l4y * inv4
        A2_4 = l4z * inv4
        ux = A0_4
        uy = A1_4
        uz = A2_4
        tx = wb1 * r4z - wb2 * r4y
        ty = wb2 * r4x - wb0 * r4z
        tz = wb0 * r4y - wb1 * r4x
        vx = xd + tx
        vy = yd + ty
        vz = zd + tz
        Ld = ux * vx + uy * vy + uz * vz
        ax = xdd + (ab1 * r4z - ab2 * r4y) + (wb1 * tz - wb2 * ty)
        ay = ydd + (ab2 * r4x - ab0 * r4z) + (wb2 * tx - wb0 * tz)
        az = zdd + (ab0 * r4y - ab1 * r4x) + (wb0 * ty - wb1 * tx)
        Ldd = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - Ld * Ld) * inv4
        udx = (vx - Ld * ux) * inv4
        udy = (vy - Ld * uy) * inv4
        udz = (vz - Ld * uz) * inv4
        uddx = (ax - Ldd * ux - 2.0 * Ld * udx) * inv4
        uddy = (ay - Ldd * uy - 2.0 * Ld * udy) * inv4
        uddz = (az - Ldd * uz - 2.0 * Ld * udz) * inv4
        sp = len4 - ep4
        cm = ec4 * mc4
        pm = sp * mp4
        it = ic4 + ip4
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        mg = cm + pm
        Xx = cm * (ec4 * uddx) + pm * apx + it * uddx - mg * g0
        Xy = cm * (ec4 * uddy) + pm * apy + it * uddy - mg * g1
        Xz = cm * (ec4 * uddz) + pm * apz + it * uddz - mg * g2
        axial = mp4 * ((apx - g0) * ux + (apy - g1) * uy + (apz - g2) * uz)
        xu = Xx * ux + Xy * uy + Xz * uz
        qx = (Xx - xu * ux) * inv4 + axial * ux
        qy = (Xy - xu * uy) * inv4 + axial * uy
        qz = (Xz - xu * uz) * inv4 + axial * uz
        W0 += qx
        W1 += qy
        W2 += qz
        W3 += r4y * qz - r4z * qy
        W4 += r4z * qx - r4x * qz
        W5 += r4x * qy - r4y * qx
        r5x = R00 * a50 + R01 * a51 + R02 * a52
        r5y = R10 * a50 + R11 * a51 + R12 * a52
        r5z = R20 * a50 + R21 * a51 + R22 * a52
        l5x = x + r5x - b50
        l5y = y + r5y - b51
        l5z = z + r5z - b52
        len5 = math.sqrt(l5x * l5x + l5y * l5y + l5z * l5z)
        inv5 = 1.0 / len5
        A0_5 = l5x * inv5
        A1_5 = l5y * inv5
        A2_5 = l5z * inv5
        ux = A0_5
        uy = A1_5
        uz = A2_5
        tx = wb1 * r5z - wb2 * r5y
        ty = wb2 * r5x - wb0 * r5z
        tz = wb0 * r5y - wb1 * r5x
        vx = xd + tx
        vy = yd + ty
        vz = zd + tz
        Ld = ux * vx + uy * vy + uz * vz
        ax = xdd + (ab1 * r5z - ab2 * r5y) + (wb1 * tz - wb2 * ty)
        ay = ydd + (ab2 * r5x - ab0 * r5z) + (wb2 * tx - wb0 * tz)
        az = zdd + (ab0 * r5y - ab1 * r5x) + (wb0 * ty - wb1 * tx)
        Ldd = ux * ax + uy * ay + uz * az + (vx * vx + vy * vy + vz * vz - Ld * Ld) * inv5
        udx = (vx - Ld * ux) * inv5
        udy = (vy - Ld * uy) * inv5
        udz = (vz - Ld * uz) * inv5
        uddx = (ax - Ldd * ux - 2.0 * Ld * udx) * inv5
        uddy = (ay - Ldd * uy - 2.0 * Ld * udy) * inv5
        uddz = (az - Ldd * uz - 2.0 * Ld * udz) * inv5
        sp = len5 - ep5
        cm = ec5 * mc5
        pm = sp * mp5
        it = ic5 + ip5
        apx = Ldd * ux + 2.0 * Ld * udx + sp * uddx
        apy = Ldd * uy + 2.0 * Ld * udy + sp * uddy
        apz = Ldd * uz + 2.0 * Ld * udz + sp * uddz
        mg = cm + pm
        Xx = cm * (ec5 * uddx) + pm * apx + it * uddx - mg * g0
        Xy = cm * (ec5 * uddy) + pm * apy + it * uddy - mg * g1
        Xz = cm * (ec5 * uddz) + pm * apz + it * uddz - mg * g2
        axial = mp5 * ((apx - g0) * ux + (apy - g1) * uy + (apz - g2) * uz)
        xu = Xx * ux + Xy * uy + Xz * uz
        qx = (Xx - xu * ux) * inv5 + axial * ux
        qy = (Xy - xu * uy) * inv5 + axial * uy
        qz = (Xz - xu * uz) * inv5 + axial * uz
        W0 += qx
        W1 += qy
        W2 += qz
        W3 += r5y * qz - r5z * qy
        W4 += r5z * qx - r5x * qz
        W5 += r5x * qy - r5y * qx
        B[1344 + k] = e0 - W0
        B[1408 + k] = e1 - W1
        B[1472 + k] = e2 - W2
        B[1536 + k] = e3 - W3
        B[1600 + k] = e4 - W4
        B[1664 + k] = e5 - W5


@njit(**JIT)
def lane_plausible(B, m, C, P):
    """Lanes k < m of B: the plausibility margin plaus (> 0: plausible)."""
    a00 = C[0]
    a01 = C[1]
    a02 = C[2]
    a10 = C[3]
    a11 = C[4]
    a12 = C[5]
    a20 = C[6]
    a21 = C[7]
    a22 = C[8]
    a30 = C[9]
    a31 = C[10]
    a32 = C[11]
    a40 = C[12]
    a41 = C[13]
    a42 = C[14]
    a50 = C[15]
    a51 = C[16]
    a52 = C[17]
    b00 = C[18]
    b01 = C[19]
    b02 = C[20]
    b10 = C[21]
    b11 = C[22]
    b12 = C[23]
    b20 = C[24]
    b21 = C[25]
    b22 = C[26]
    b30 = C[27]
    b31 = C[28]
    b32 = C[29]
    b40 = C[30]
    b41 = C[31]
    b42 = C[32]
    b50 = C[33]
    b51 = C[34]
    b52 = C[35]
    sx0 = P[0]
    sy0 = P[1]
    sz0 = P[2]
    tp0 = P[3]
    sx1 = P[4]
    sy1 = P[5]
    sz1 = P[6]
    tp1 = P[7]
    sx2 = P[8]
    sy2 = P[9]
    sz2 = P[10]
    tp2 = P[11]
    sx3 = P[12]
    sy3 = P[13]
    sz3 = P[14]
    tp3 = P[15]
    sx4 = P[16]
    sy4 = P[17]
    sz4 = P[18]
    tp4 = P[19]
    sx5 = P[20]
    sy5 = P[21]
    sz5 = P[22]
    tp5 = P[23]
    sx6 = P[24]
    sy6 = P[25]
    sz6 = P[26]
    tp6 = P[27]
    sx7 = P[28]
    sy7 = P[29]
    sz7 = P[30]
    tp7 = P[31]
    sx8 = P[32]
    sy8 = P[33]
    sz8 = P[34]
    tp8 = P[35]
    sx9 = P[36]
    sy9 = P[37]
    sz9 = P[38]
    tp9 = P[39]
    sx10 = P[40]
    sy10 = P[41]
    sz10 = P[42]
    tp10 = P[43]
    sx11 = P[44]
    sy11 = P[45]
    sz11 = P[46]
    tp11 = P[47]
    sx12 = P[48]
    sy12 = P[49]
    sz12 = P[50]
    tp12 = P[51]
    sx13 = P[52]
    sy13 = P[53]
    sz13 = P[54]
    tp13 = P[55]
    sx14 = P[56]
    sy14 = P[57]
    sz14 = P[58]
    tp14 = P[59]
    n0 = P[60]
    n1 = P[61]
    n2 = P[62]
    bh0 = P[63]
    bh1 = P[64]
    bh2 = P[65]
    bh3 = P[66]
    bh4 = P[67]
    bh5 = P[68]
    th0 = P[69]
    th1 = P[70]
    th2 = P[71]
    th3 = P[72]
    th4 = P[73]
    th5 = P[74]
    sh0 = P[75]
    sh1 = P[76]
    sh2 = P[77]
    sh3 = P[78]
    sh4 = P[79]
    sh5 = P[80]
    lg0 = P[81]
    lg1 = P[82]
    lg2 = P[83]
    lg3 = P[84]
    lg4 = P[85]
    lg5 = P[86]
    dx0 = P[87]
    dy0 = P[88]
    dz0 = P[89]
    dx1 = P[90]
    dy1 = P[91]
    dz1 = P[92]
    dx2 = P[93]
    dy2 = P[94]
    dz2 = P[95]
    dx3 = P[96]
    dy3 = P[97]
    dz3 = P[98]
    dx4 = P[99]
    dy4 = P[100]
    dz4 = P[101]
    dx5 = P[102]
    dy5 = P[103]
    dz5 = P[104]
    dx6 = P[105]
    dy6 = P[106]
    dz6 = P[107]
    dx7 = P[108]
    dy7 = P[109]
    dz7 = P[110]
    dx8 = P[111]
    dy8 = P[112]
    dz8 = P[113]
    dx9 = P[114]
    dy9 = P[115]
    dz9 = P[116]
    dx10 = P[117]
    dy10 = P[118]
    dz10 = P[119]
    dx11 = P[120]
    dy11 = P[121]
    dz11 = P[122]
    dx12 = P[123]
    dy12 = P[124]
    dz12 = P[125]
    dx13 = P[126]
    dy13 = P[127]
    dz13 = P[128]
    dx14 = P[129]
    dy14 = P[130]
    dz14 = P[131]
    hw = P[132]
    for k in range(m):
        x = B[0 + k]
        y = B[64 + k]
        z = B[128 + k]
        cf = B[192 + k]
        sf = B[256 + k]
        ct = B[320 + k]
        st = B[384 + k]
        cp = B[448 + k]
        sp = B[512 + k]
        R00 = cp * ct
        R01 = cp * st * sf - sp * cf
        R02 = cp * st * cf + sp * sf
        R10 = sp * ct
        R11 = sp * st * sf + cp * cf
        R12 = sp * st * cf - cp * sf
        R20 = -st
        R21 = ct * sf
        R22 = ct * cf
        r0x = R00 * a00 + R01 * a01 + R02 * a02
        r0y = R10 * a00 + R11 * a01 + R12 * a02
        r0z = R20 * a00 + R21 * a01 + R22 * a02
        l0x = x + r0x - b00
        l0y = y + r0y - b01
        l0z = z + r0z - b02
        sq0 = l0x * l0x + l0y * l0y + l0z * l0z
        r1x = R00 * a10 + R01 * a11 + R02 * a12
        r1y = R10 * a10 + R11 * a11 + R12 * a12
        r1z = R20 * a10 + R21 * a11 + R22 * a12
        l1x = x + r1x - b10
        l1y = y + r1y - b11
        l1z = z + r1z - b12
        sq1 = l1x * l1x + l1y * l1y + l1z * l1z
        r2x = R00 * a20 + R01 * a21 + R02 * a22
        r2y = R10 * a20 + R11 * a21 + R12 * a22
        r2z = R20 * a20 + R21 * a21 + R22 * a22
        l2x = x + r2x - b20
        l2y = y + r2y - b21
        l2z = z + r2z - b22
        sq2 = l2x * l2x + l2y * l2y + l2z * l2z
        r3x = R00 * a30 + R01 * a31 + R02 * a32
        r3y = R10 * a30 + R11 * a31 + R12 * a32
        r3z = R20 * a30 + R21 * a31 + R22 * a32
        l3x = x + r3x - b30
        l3y = y + r3y - b31
        l3z = z + r3z - b32
        sq3 = l3x * l3x + l3y * l3y + l3z * l3z
        r4x = R00 * a40 + R01 * a41 + R02 * a42
        r4y = R10 * a40 + R11 * a41 + R12 * a42
        r4z = R20 * a40 + R21 * a41 + R22 * a42
        l4x = x + r4x - b40
        l4y = y + r4y - b41
        l4z = z + r4z - b42
        sq4 = l4x * l4x + l4y * l4y + l4z * l4z
        r5x = R00 * a50 + R01 * a51 + R02 * a52
        r5y = R10 * a50 + R11 * a51 + R12 * a52
        r5z = R20 * a50 + R21 * a51 + R22 * a52
        l5x = x + r5x - b50
        l5y = y + r5y - b51
        l5z = z + r5z - b52
        sq5 = l5x * l5x + l5y * l5y + l5z * l5z
        plaus = sq0 - sh0
        v = lg0 - sq0
        plaus = v if v < plaus else plaus
        v = sq1 - sh1
        plaus = v if v < plaus else plaus
        v = lg1 - sq1
        plaus = v if v < plaus else plaus
        v = sq2 - sh2
        plaus = v if v < plaus else plaus
        v = lg2 - sq2
        plaus = v if v < plaus else plaus
        v = sq3 - sh3
        plaus = v if v < plaus else plaus
        v = lg3 - sq3
        plaus = v if v < plaus else plaus
        v = sq4 - sh4
        plaus = v if v < plaus else plaus
        v = lg4 - sq4
        plaus = v if v < plaus else plaus
        v = sq5 - sh5
        plaus = v if v < plaus else plaus
        v = lg5 - sq5
        plaus = v if v < plaus else plaus
        v = bh0 + (l0x * n0 + l0y * n1 + l0z * n2) - th0
        plaus = v if v < plaus else plaus
        v = bh1 + (l1x * n0 + l1y * n1 + l1z * n2) - th1
        plaus = v if v < plaus else plaus
        v = bh2 + (l2x * n0 + l2y * n1 + l2z * n2) - th2
        plaus = v if v < plaus else plaus
        v = bh3 + (l3x * n0 + l3y * n1 + l3z * n2) - th3
        plaus = v if v < plaus else plaus
        v = bh4 + (l4x * n0 + l4y * n1 + l4z * n2) - th4
        plaus = v if v < plaus else plaus
        v = bh5 + (l5x * n0 + l5y * n1 + l5z * n2) - th5
        plaus = v if v < plaus else plaus
        cx = l0y * l1z - l0z * l1y
        cy = l0z * l1x - l0x * l1z
        cz = l0x * l1y - l0y * l1x
        side = (sx0 * cx + sy0 * cy + sz0 * cz) - tp0 * (sq0 + sq1)
        bb = l0x * l1x + l0y * l1y + l0z * l1z
        dd = l0x * dx0 + l0y * dy0 + l0z * dz0
        ee = l1x * dx0 + l1y * dy0 + l1z * dz0
        qq = sq0 * sq1
        den = qq - bb * bb
        sn = dd * sq1 - bb * ee
        tn = bb * dd - sq0 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l0y * l2z - l0z * l2y
        cy = l0z * l2x - l0x * l2z
        cz = l0x * l2y - l0y * l2x
        side = (sx1 * cx + sy1 * cy + sz1 * cz) - tp1 * (sq0 + sq2)
        bb = l0x * l2x + l0y * l2y + l0z * l2z
        dd = l0x * dx1 + l0y * dy1 + l0z * dz1
        ee = l2x * dx1 + l2y * dy1 + l2z * dz1
        qq = sq0 * sq2
        den = qq - bb * bb
        sn = dd * sq2 - bb * ee
        tn = bb * dd - sq0 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l0y * l3z - l0z * l3y
        cy = l0z * l3x - l0x * l3z
        cz = l0x * l3y - l0y * l3x
        side = (sx2 * cx + sy2 * cy + sz2 * cz) - tp2 * (sq0 + sq3)
        bb = l0x * l3x + l0y * l3y + l0z * l3z
        dd = l0x * dx2 + l0y * dy2 + l0z * dz2
        ee = l3x * dx2 + l3y * dy2 + l3z * dz2
        qq = sq0 * sq3
        den = qq - bb * bb
        sn = dd * sq3 - bb * ee
        tn = bb * dd - sq0 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l0y * l4z - l0z * l4y
        cy = l0z * l4x - l0x * l4z
        cz = l0x * l4y - l0y * l4x
        side = (sx3 * cx + sy3 * cy + sz3 * cz) - tp3 * (sq0 + sq4)
        bb = l0x * l4x + l0y * l4y + l0z * l4z
        dd = l0x * dx3 + l0y * dy3 + l0z * dz3
        ee = l4x * dx3 + l4y * dy3 + l4z * dz3
        qq = sq0 * sq4
        den = qq - bb * bb
        sn = dd * sq4 - bb * ee
        tn = bb * dd - sq0 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l0y * l5z - l0z * l5y
        cy = l0z * l5x - l0x * l5z
        cz = l0x * l5y - l0y * l5x
        side = (sx4 * cx + sy4 * cy + sz4 * cz) - tp4 * (sq0 + sq5)
        bb = l0x * l5x + l0y * l5y + l0z * l5z
        dd = l0x * dx4 + l0y * dy4 + l0z * dz4
        ee = l5x * dx4 + l5y * dy4 + l5z * dz4
        qq = sq0 * sq5
        den = qq - bb * bb
        sn = dd * sq5 - bb * ee
        tn = bb * dd - sq0 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l1y * l2z - l1z * l2y
        cy = l1z * l2x - l1x * l2z
        cz = l1x * l2y - l1y * l2x
        side = (sx5 * cx + sy5 * cy + sz5 * cz) - tp5 * (sq1 + sq2)
        bb = l1x * l2x + l1y * l2y + l1z * l2z
        dd = l1x * dx5 + l1y * dy5 + l1z * dz5
        ee = l2x * dx5 + l2y * dy5 + l2z * dz5
        qq = sq1 * sq2
        den = qq - bb * bb
        sn = dd * sq2 - bb * ee
        tn = bb * dd - sq1 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l1y * l3z - l1z * l3y
        cy = l1z * l3x - l1x * l3z
        cz = l1x * l3y - l1y * l3x
        side = (sx6 * cx + sy6 * cy + sz6 * cz) - tp6 * (sq1 + sq3)
        bb = l1x * l3x + l1y * l3y + l1z * l3z
        dd = l1x * dx6 + l1y * dy6 + l1z * dz6
        ee = l3x * dx6 + l3y * dy6 + l3z * dz6
        qq = sq1 * sq3
        den = qq - bb * bb
        sn = dd * sq3 - bb * ee
        tn = bb * dd - sq1 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l1y * l4z - l1z * l4y
        cy = l1z * l4x - l1x * l4z
        cz = l1x * l4y - l1y * l4x
        side = (sx7 * cx + sy7 * cy + sz7 * cz) - tp7 * (sq1 + sq4)
        bb = l1x * l4x + l1y * l4y + l1z * l4z
        dd = l1x * dx7 + l1y * dy7 + l1z * dz7
        ee = l4x * dx7 + l4y * dy7 + l4z * dz7
        qq = sq1 * sq4
        den = qq - bb * bb
        sn = dd * sq4 - bb * ee
        tn = bb * dd - sq1 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l1y * l5z - l1z * l5y
        cy = l1z * l5x - l1x * l5z
        cz = l1x * l5y - l1y * l5x
        side = (sx8 * cx + sy8 * cy + sz8 * cz) - tp8 * (sq1 + sq5)
        bb = l1x * l5x + l1y * l5y + l1z * l5z
        dd = l1x * dx8 + l1y * dy8 + l1z * dz8
        ee = l5x * dx8 + l5y * dy8 + l5z * dz8
        qq = sq1 * sq5
        den = qq - bb * bb
        sn = dd * sq5 - bb * ee
        tn = bb * dd - sq1 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l2y * l3z - l2z * l3y
        cy = l2z * l3x - l2x * l3z
        cz = l2x * l3y - l2y * l3x
        side = (sx9 * cx + sy9 * cy + sz9 * cz) - tp9 * (sq2 + sq3)
        bb = l2x * l3x + l2y * l3y + l2z * l3z
        dd = l2x * dx9 + l2y * dy9 + l2z * dz9
        ee = l3x * dx9 + l3y * dy9 + l3z * dz9
        qq = sq2 * sq3
        den = qq - bb * bb
        sn = dd * sq3 - bb * ee
        tn = bb * dd - sq2 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l2y * l4z - l2z * l4y
        cy = l2z * l4x - l2x * l4z
        cz = l2x * l4y - l2y * l4x
        side = (sx10 * cx + sy10 * cy + sz10 * cz) - tp10 * (sq2 + sq4)
        bb = l2x * l4x + l2y * l4y + l2z * l4z
        dd = l2x * dx10 + l2y * dy10 + l2z * dz10
        ee = l4x * dx10 + l4y * dy10 + l4z * dz10
        qq = sq2 * sq4
        den = qq - bb * bb
        sn = dd * sq4 - bb * ee
        tn = bb * dd - sq2 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l2y * l5z - l2z * l5y
        cy = l2z * l5x - l2x * l5z
        cz = l2x * l5y - l2y * l5x
        side = (sx11 * cx + sy11 * cy + sz11 * cz) - tp11 * (sq2 + sq5)
        bb = l2x * l5x + l2y * l5y + l2z * l5z
        dd = l2x * dx11 + l2y * dy11 + l2z * dz11
        ee = l5x * dx11 + l5y * dy11 + l5z * dz11
        qq = sq2 * sq5
        den = qq - bb * bb
        sn = dd * sq5 - bb * ee
        tn = bb * dd - sq2 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l3y * l4z - l3z * l4y
        cy = l3z * l4x - l3x * l4z
        cz = l3x * l4y - l3y * l4x
        side = (sx12 * cx + sy12 * cy + sz12 * cz) - tp12 * (sq3 + sq4)
        bb = l3x * l4x + l3y * l4y + l3z * l4z
        dd = l3x * dx12 + l3y * dy12 + l3z * dz12
        ee = l4x * dx12 + l4y * dy12 + l4z * dz12
        qq = sq3 * sq4
        den = qq - bb * bb
        sn = dd * sq4 - bb * ee
        tn = bb * dd - sq3 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l3y * l5z - l3z * l5y
        cy = l3z * l5x - l3x * l5z
        cz = l3x * l5y - l3y * l5x
        side = (sx13 * cx + sy13 * cy + sz13 * cz) - tp13 * (sq3 + sq5)
        bb = l3x * l5x + l3y * l5y + l3z * l5z
        dd = l3x * dx13 + l3y * dy13 + l3z * dz13
        ee = l5x * dx13 + l5y * dy13 + l5z * dz13
        qq = sq3 * sq5
        den = qq - bb * bb
        sn = dd * sq5 - bb * ee
        tn = bb * dd - sq3 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        cx = l4y * l5z - l4z * l5y
        cy = l4z * l5x - l4x * l5z
        cz = l4x * l5y - l4y * l5x
        side = (sx14 * cx + sy14 * cy + sz14 * cz) - tp14 * (sq4 + sq5)
        bb = l4x * l5x + l4y * l5y + l4z * l5z
        dd = l4x * dx14 + l4y * dy14 + l4z * dz14
        ee = l5x * dx14 + l5y * dy14 + l5z * dz14
        qq = sq4 * sq5
        den = qq - bb * bb
        sn = dd * sq5 - bb * ee
        tn = bb * dd - sq4 * ee
        hd = 0.5 * den
        o1 = abs(sn - hd)
        o2 = abs(tn - hd)
        off = (o1 if o1 > o2 else o2) - hw * den
        v = den - 1e-09 * qq
        off = v if v < off else off
        v = side if side > off else off
        plaus = v if v < plaus else plaus
        B[3904 + k] = plaus


#: Pair test modes of lane_plausible_split (see _lanes_gen.SIDE_FIRST).
SIDE_FIRST, CLOSEST_FIRST, BOTH = 0, 1, 2
#: Offsets in the plausibility table P (_lanes_gen.PLAUS) and the parallel-legs fraction.
P_N, P_BH, P_TH, P_SH, P_LG, P_D, P_HW, P_MD = 60, 63, 69, 75, 81, 87, 132, 133
PARALLEL = 1e-09


@njit(**JIT)
def lane_plausible_split(B, m, C, P, S):
    """Lanes k < m of B: the plausibility margin plaus (> 0: plausible), one cheap test per pair."""
    a00 = C[0]
    a01 = C[1]
    a02 = C[2]
    a10 = C[3]
    a11 = C[4]
    a12 = C[5]
    a20 = C[6]
    a21 = C[7]
    a22 = C[8]
    a30 = C[9]
    a31 = C[10]
    a32 = C[11]
    a40 = C[12]
    a41 = C[13]
    a42 = C[14]
    a50 = C[15]
    a51 = C[16]
    a52 = C[17]
    b00 = C[18]
    b01 = C[19]
    b02 = C[20]
    b10 = C[21]
    b11 = C[22]
    b12 = C[23]
    b20 = C[24]
    b21 = C[25]
    b22 = C[26]
    b30 = C[27]
    b31 = C[28]
    b32 = C[29]
    b40 = C[30]
    b41 = C[31]
    b42 = C[32]
    b50 = C[33]
    b51 = C[34]
    b52 = C[35]
    n0 = P[60]
    n1 = P[61]
    n2 = P[62]
    bh0 = P[63]
    bh1 = P[64]
    bh2 = P[65]
    bh3 = P[66]
    bh4 = P[67]
    bh5 = P[68]
    th0 = P[69]
    th1 = P[70]
    th2 = P[71]
    th3 = P[72]
    th4 = P[73]
    th5 = P[74]
    sh0 = P[75]
    sh1 = P[76]
    sh2 = P[77]
    sh3 = P[78]
    sh4 = P[79]
    sh5 = P[80]
    lg0 = P[81]
    lg1 = P[82]
    lg2 = P[83]
    lg3 = P[84]
    lg4 = P[85]
    lg5 = P[86]
    hw = P[132]
    for k in range(m):
        x = B[0 + k]
        y = B[64 + k]
        z = B[128 + k]
        cf = B[192 + k]
        sf = B[256 + k]
        ct = B[320 + k]
        st = B[384 + k]
        cp = B[448 + k]
        sp = B[512 + k]
        R00 = cp * ct
        R01 = cp * st * sf - sp * cf
        R02 = cp * st * cf + sp * sf
        R10 = sp * ct
        R11 = sp * st * sf + cp * cf
        R12 = sp * st * cf - cp * sf
        R20 = -st
        R21 = ct * sf
        R22 = ct * cf
        r0x = R00 * a00 + R01 * a01 + R02 * a02
        r0y = R10 * a00 + R11 * a01 + R12 * a02
        r0z = R20 * a00 + R21 * a01 + R22 * a02
        l0x = x + r0x - b00
        l0y = y + r0y - b01
        l0z = z + r0z - b02
        sq0 = l0x * l0x + l0y * l0y + l0z * l0z
        r1x = R00 * a10 + R01 * a11 + R02 * a12
        r1y = R10 * a10 + R11 * a11 + R12 * a12
        r1z = R20 * a10 + R21 * a11 + R22 * a12
        l1x = x + r1x - b10
        l1y = y + r1y - b11
        l1z = z + r1z - b12
        sq1 = l1x * l1x + l1y * l1y + l1z * l1z
        r2x = R00 * a20 + R01 * a21 + R02 * a22
        r2y = R10 * a20 + R11 * a21 + R12 * a22
        r2z = R20 * a20 + R21 * a21 + R22 * a22
        l2x = x + r2x - b20
        l2y = y + r2y - b21
        l2z = z + r2z - b22
        sq2 = l2x * l2x + l2y * l2y + l2z * l2z
        r3x = R00 * a30 + R01 * a31 + R02 * a32
        r3y = R10 * a30 + R11 * a31 + R12 * a32
        r3z = R20 * a30 + R21 * a31 + R22 * a32
        l3x = x + r3x - b30
        l3y = y + r3y - b31
        l3z = z + r3z - b32
        sq3 = l3x * l3x + l3y * l3y + l3z * l3z
        r4x = R00 * a40 + R01 * a41 + R02 * a42
        r4y = R10 * a40 + R11 * a41 + R12 * a42
        r4z = R20 * a40 + R21 * a41 + R22 * a42
        l4x = x + r4x - b40
        l4y = y + r4y - b41
        l4z = z + r4z - b42
        sq4 = l4x * l4x + l4y * l4y + l4z * l4z
        r5x = R00 * a50 + R01 * a51 + R02 * a52
        r5y = R10 * a50 + R11 * a51 + R12 * a52
        r5z = R20 * a50 + R21 * a51 + R22 * a52
        l5x = x + r5x - b50
        l5y = y + r5y - b51
        l5z = z + r5z - b52
        sq5 = l5x * l5x + l5y * l5y + l5z * l5z
        plaus = sq0 - sh0
        v = lg0 - sq0
        plaus = v if v < plaus else plaus
        v = sq1 - sh1
        plaus = v if v < plaus else plaus
        v = lg1 - sq1
        plaus = v if v < plaus else plaus
        v = sq2 - sh2
        plaus = v if v < plaus else plaus
        v = lg2 - sq2
        plaus = v if v < plaus else plaus
        v = sq3 - sh3
        plaus = v if v < plaus else plaus
        v = lg3 - sq3
        plaus = v if v < plaus else plaus
        v = sq4 - sh4
        plaus = v if v < plaus else plaus
        v = lg4 - sq4
        plaus = v if v < plaus else plaus
        v = sq5 - sh5
        plaus = v if v < plaus else plaus
        v = lg5 - sq5
        plaus = v if v < plaus else plaus
        v = bh0 + (l0x * n0 + l0y * n1 + l0z * n2) - th0
        plaus = v if v < plaus else plaus
        v = bh1 + (l1x * n0 + l1y * n1 + l1z * n2) - th1
        plaus = v if v < plaus else plaus
        v = bh2 + (l2x * n0 + l2y * n1 + l2z * n2) - th2
        plaus = v if v < plaus else plaus
        v = bh3 + (l3x * n0 + l3y * n1 + l3z * n2) - th3
        plaus = v if v < plaus else plaus
        v = bh4 + (l4x * n0 + l4y * n1 + l4z * n2) - th4
        plaus = v if v < plaus else plaus
        v = bh5 + (l5x * n0 + l5y * n1 + l5z * n2) - th5
        plaus = v if v < plaus else plaus
        S[0 + k] = l0x
        S[64 + k] = l0y
        S[128 + k] = l0z
        S[192 + k] = l1x
        S[256 + k] = l1y
        S[320 + k] = l1z
        S[384 + k] = l2x
        S[448 + k] = l2y
        S[512 + k] = l2z
        S[576 + k] = l3x
        S[640 + k] = l3y
        S[704 + k] = l3z
        S[768 + k] = l4x
        S[832 + k] = l4y
        S[896 + k] = l4z
        S[960 + k] = l5x
        S[1024 + k] = l5y
        S[1088 + k] = l5z
        S[1152 + k] = sq0
        S[1216 + k] = sq1
        S[1280 + k] = sq2
        S[1344 + k] = sq3
        S[1408 + k] = sq4
        S[1472 + k] = sq5
        S[1600 + k] = plaus
    # pair 0: legs 1 and 2
    md = P[133]
    sx0 = P[0]
    sy0 = P[1]
    sz0 = P[2]
    tp0 = P[3]
    dx0 = P[87]
    dy0 = P[88]
    dz0 = P[89]
    bad = 0
    if md == 0:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            sq0 = S[1152 + k]
            sq1 = S[1216 + k]
            cx = l0y * l1z - l0z * l1y
            cy = l0z * l1x - l0x * l1z
            cz = l0x * l1y - l0y * l1x
            side = (sx0 * cx + sy0 * cy + sz0 * cz) - tp0 * (sq0 + sq1)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            sq0 = S[1152 + k]
            sq1 = S[1216 + k]
            bb = l0x * l1x + l0y * l1y + l0z * l1z
            dd = l0x * dx0 + l0y * dy0 + l0z * dz0
            ee = l1x * dx0 + l1y * dy0 + l1z * dz0
            qq = sq0 * sq1
            den = qq - bb * bb
            sn = dd * sq1 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            sq0 = S[1152 + k]
            sq1 = S[1216 + k]
            cx = l0y * l1z - l0z * l1y
            cy = l0z * l1x - l0x * l1z
            cz = l0x * l1y - l0y * l1x
            side = (sx0 * cx + sy0 * cy + sz0 * cz) - tp0 * (sq0 + sq1)
            bb = l0x * l1x + l0y * l1y + l0z * l1z
            dd = l0x * dx0 + l0y * dy0 + l0z * dz0
            ee = l1x * dx0 + l1y * dy0 + l1z * dz0
            qq = sq0 * sq1
            den = qq - bb * bb
            sn = dd * sq1 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 1: legs 1 and 3
    md = P[134]
    sx1 = P[4]
    sy1 = P[5]
    sz1 = P[6]
    tp1 = P[7]
    dx1 = P[90]
    dy1 = P[91]
    dz1 = P[92]
    bad = 0
    if md == 0:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            sq0 = S[1152 + k]
            sq2 = S[1280 + k]
            cx = l0y * l2z - l0z * l2y
            cy = l0z * l2x - l0x * l2z
            cz = l0x * l2y - l0y * l2x
            side = (sx1 * cx + sy1 * cy + sz1 * cz) - tp1 * (sq0 + sq2)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            sq0 = S[1152 + k]
            sq2 = S[1280 + k]
            bb = l0x * l2x + l0y * l2y + l0z * l2z
            dd = l0x * dx1 + l0y * dy1 + l0z * dz1
            ee = l2x * dx1 + l2y * dy1 + l2z * dz1
            qq = sq0 * sq2
            den = qq - bb * bb
            sn = dd * sq2 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            sq0 = S[1152 + k]
            sq2 = S[1280 + k]
            cx = l0y * l2z - l0z * l2y
            cy = l0z * l2x - l0x * l2z
            cz = l0x * l2y - l0y * l2x
            side = (sx1 * cx + sy1 * cy + sz1 * cz) - tp1 * (sq0 + sq2)
            bb = l0x * l2x + l0y * l2y + l0z * l2z
            dd = l0x * dx1 + l0y * dy1 + l0z * dz1
            ee = l2x * dx1 + l2y * dy1 + l2z * dz1
            qq = sq0 * sq2
            den = qq - bb * bb
            sn = dd * sq2 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 2: legs 1 and 4
    md = P[135]
    sx2 = P[8]
    sy2 = P[9]
    sz2 = P[10]
    tp2 = P[11]
    dx2 = P[93]
    dy2 = P[94]
    dz2 = P[95]
    bad = 0
    if md == 0:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq0 = S[1152 + k]
            sq3 = S[1344 + k]
            cx = l0y * l3z - l0z * l3y
            cy = l0z * l3x - l0x * l3z
            cz = l0x * l3y - l0y * l3x
            side = (sx2 * cx + sy2 * cy + sz2 * cz) - tp2 * (sq0 + sq3)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq0 = S[1152 + k]
            sq3 = S[1344 + k]
            bb = l0x * l3x + l0y * l3y + l0z * l3z
            dd = l0x * dx2 + l0y * dy2 + l0z * dz2
            ee = l3x * dx2 + l3y * dy2 + l3z * dz2
            qq = sq0 * sq3
            den = qq - bb * bb
            sn = dd * sq3 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq0 = S[1152 + k]
            sq3 = S[1344 + k]
            cx = l0y * l3z - l0z * l3y
            cy = l0z * l3x - l0x * l3z
            cz = l0x * l3y - l0y * l3x
            side = (sx2 * cx + sy2 * cy + sz2 * cz) - tp2 * (sq0 + sq3)
            bb = l0x * l3x + l0y * l3y + l0z * l3z
            dd = l0x * dx2 + l0y * dy2 + l0z * dz2
            ee = l3x * dx2 + l3y * dy2 + l3z * dz2
            qq = sq0 * sq3
            den = qq - bb * bb
            sn = dd * sq3 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 3: legs 1 and 5
    md = P[136]
    sx3 = P[12]
    sy3 = P[13]
    sz3 = P[14]
    tp3 = P[15]
    dx3 = P[96]
    dy3 = P[97]
    dz3 = P[98]
    bad = 0
    if md == 0:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq0 = S[1152 + k]
            sq4 = S[1408 + k]
            cx = l0y * l4z - l0z * l4y
            cy = l0z * l4x - l0x * l4z
            cz = l0x * l4y - l0y * l4x
            side = (sx3 * cx + sy3 * cy + sz3 * cz) - tp3 * (sq0 + sq4)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq0 = S[1152 + k]
            sq4 = S[1408 + k]
            bb = l0x * l4x + l0y * l4y + l0z * l4z
            dd = l0x * dx3 + l0y * dy3 + l0z * dz3
            ee = l4x * dx3 + l4y * dy3 + l4z * dz3
            qq = sq0 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq0 = S[1152 + k]
            sq4 = S[1408 + k]
            cx = l0y * l4z - l0z * l4y
            cy = l0z * l4x - l0x * l4z
            cz = l0x * l4y - l0y * l4x
            side = (sx3 * cx + sy3 * cy + sz3 * cz) - tp3 * (sq0 + sq4)
            bb = l0x * l4x + l0y * l4y + l0z * l4z
            dd = l0x * dx3 + l0y * dy3 + l0z * dz3
            ee = l4x * dx3 + l4y * dy3 + l4z * dz3
            qq = sq0 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 4: legs 1 and 6
    md = P[137]
    sx4 = P[16]
    sy4 = P[17]
    sz4 = P[18]
    tp4 = P[19]
    dx4 = P[99]
    dy4 = P[100]
    dz4 = P[101]
    bad = 0
    if md == 0:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq0 = S[1152 + k]
            sq5 = S[1472 + k]
            cx = l0y * l5z - l0z * l5y
            cy = l0z * l5x - l0x * l5z
            cz = l0x * l5y - l0y * l5x
            side = (sx4 * cx + sy4 * cy + sz4 * cz) - tp4 * (sq0 + sq5)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq0 = S[1152 + k]
            sq5 = S[1472 + k]
            bb = l0x * l5x + l0y * l5y + l0z * l5z
            dd = l0x * dx4 + l0y * dy4 + l0z * dz4
            ee = l5x * dx4 + l5y * dy4 + l5z * dz4
            qq = sq0 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l0x = S[0 + k]
            l0y = S[64 + k]
            l0z = S[128 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq0 = S[1152 + k]
            sq5 = S[1472 + k]
            cx = l0y * l5z - l0z * l5y
            cy = l0z * l5x - l0x * l5z
            cz = l0x * l5y - l0y * l5x
            side = (sx4 * cx + sy4 * cy + sz4 * cz) - tp4 * (sq0 + sq5)
            bb = l0x * l5x + l0y * l5y + l0z * l5z
            dd = l0x * dx4 + l0y * dy4 + l0z * dz4
            ee = l5x * dx4 + l5y * dy4 + l5z * dz4
            qq = sq0 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq0 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 5: legs 2 and 3
    md = P[138]
    sx5 = P[20]
    sy5 = P[21]
    sz5 = P[22]
    tp5 = P[23]
    dx5 = P[102]
    dy5 = P[103]
    dz5 = P[104]
    bad = 0
    if md == 0:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            sq1 = S[1216 + k]
            sq2 = S[1280 + k]
            cx = l1y * l2z - l1z * l2y
            cy = l1z * l2x - l1x * l2z
            cz = l1x * l2y - l1y * l2x
            side = (sx5 * cx + sy5 * cy + sz5 * cz) - tp5 * (sq1 + sq2)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            sq1 = S[1216 + k]
            sq2 = S[1280 + k]
            bb = l1x * l2x + l1y * l2y + l1z * l2z
            dd = l1x * dx5 + l1y * dy5 + l1z * dz5
            ee = l2x * dx5 + l2y * dy5 + l2z * dz5
            qq = sq1 * sq2
            den = qq - bb * bb
            sn = dd * sq2 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            sq1 = S[1216 + k]
            sq2 = S[1280 + k]
            cx = l1y * l2z - l1z * l2y
            cy = l1z * l2x - l1x * l2z
            cz = l1x * l2y - l1y * l2x
            side = (sx5 * cx + sy5 * cy + sz5 * cz) - tp5 * (sq1 + sq2)
            bb = l1x * l2x + l1y * l2y + l1z * l2z
            dd = l1x * dx5 + l1y * dy5 + l1z * dz5
            ee = l2x * dx5 + l2y * dy5 + l2z * dz5
            qq = sq1 * sq2
            den = qq - bb * bb
            sn = dd * sq2 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 6: legs 2 and 4
    md = P[139]
    sx6 = P[24]
    sy6 = P[25]
    sz6 = P[26]
    tp6 = P[27]
    dx6 = P[105]
    dy6 = P[106]
    dz6 = P[107]
    bad = 0
    if md == 0:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq1 = S[1216 + k]
            sq3 = S[1344 + k]
            cx = l1y * l3z - l1z * l3y
            cy = l1z * l3x - l1x * l3z
            cz = l1x * l3y - l1y * l3x
            side = (sx6 * cx + sy6 * cy + sz6 * cz) - tp6 * (sq1 + sq3)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq1 = S[1216 + k]
            sq3 = S[1344 + k]
            bb = l1x * l3x + l1y * l3y + l1z * l3z
            dd = l1x * dx6 + l1y * dy6 + l1z * dz6
            ee = l3x * dx6 + l3y * dy6 + l3z * dz6
            qq = sq1 * sq3
            den = qq - bb * bb
            sn = dd * sq3 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq1 = S[1216 + k]
            sq3 = S[1344 + k]
            cx = l1y * l3z - l1z * l3y
            cy = l1z * l3x - l1x * l3z
            cz = l1x * l3y - l1y * l3x
            side = (sx6 * cx + sy6 * cy + sz6 * cz) - tp6 * (sq1 + sq3)
            bb = l1x * l3x + l1y * l3y + l1z * l3z
            dd = l1x * dx6 + l1y * dy6 + l1z * dz6
            ee = l3x * dx6 + l3y * dy6 + l3z * dz6
            qq = sq1 * sq3
            den = qq - bb * bb
            sn = dd * sq3 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 7: legs 2 and 5
    md = P[140]
    sx7 = P[28]
    sy7 = P[29]
    sz7 = P[30]
    tp7 = P[31]
    dx7 = P[108]
    dy7 = P[109]
    dz7 = P[110]
    bad = 0
    if md == 0:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq1 = S[1216 + k]
            sq4 = S[1408 + k]
            cx = l1y * l4z - l1z * l4y
            cy = l1z * l4x - l1x * l4z
            cz = l1x * l4y - l1y * l4x
            side = (sx7 * cx + sy7 * cy + sz7 * cz) - tp7 * (sq1 + sq4)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq1 = S[1216 + k]
            sq4 = S[1408 + k]
            bb = l1x * l4x + l1y * l4y + l1z * l4z
            dd = l1x * dx7 + l1y * dy7 + l1z * dz7
            ee = l4x * dx7 + l4y * dy7 + l4z * dz7
            qq = sq1 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq1 = S[1216 + k]
            sq4 = S[1408 + k]
            cx = l1y * l4z - l1z * l4y
            cy = l1z * l4x - l1x * l4z
            cz = l1x * l4y - l1y * l4x
            side = (sx7 * cx + sy7 * cy + sz7 * cz) - tp7 * (sq1 + sq4)
            bb = l1x * l4x + l1y * l4y + l1z * l4z
            dd = l1x * dx7 + l1y * dy7 + l1z * dz7
            ee = l4x * dx7 + l4y * dy7 + l4z * dz7
            qq = sq1 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 8: legs 2 and 6
    md = P[141]
    sx8 = P[32]
    sy8 = P[33]
    sz8 = P[34]
    tp8 = P[35]
    dx8 = P[111]
    dy8 = P[112]
    dz8 = P[113]
    bad = 0
    if md == 0:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq1 = S[1216 + k]
            sq5 = S[1472 + k]
            cx = l1y * l5z - l1z * l5y
            cy = l1z * l5x - l1x * l5z
            cz = l1x * l5y - l1y * l5x
            side = (sx8 * cx + sy8 * cy + sz8 * cz) - tp8 * (sq1 + sq5)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq1 = S[1216 + k]
            sq5 = S[1472 + k]
            bb = l1x * l5x + l1y * l5y + l1z * l5z
            dd = l1x * dx8 + l1y * dy8 + l1z * dz8
            ee = l5x * dx8 + l5y * dy8 + l5z * dz8
            qq = sq1 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l1x = S[192 + k]
            l1y = S[256 + k]
            l1z = S[320 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq1 = S[1216 + k]
            sq5 = S[1472 + k]
            cx = l1y * l5z - l1z * l5y
            cy = l1z * l5x - l1x * l5z
            cz = l1x * l5y - l1y * l5x
            side = (sx8 * cx + sy8 * cy + sz8 * cz) - tp8 * (sq1 + sq5)
            bb = l1x * l5x + l1y * l5y + l1z * l5z
            dd = l1x * dx8 + l1y * dy8 + l1z * dz8
            ee = l5x * dx8 + l5y * dy8 + l5z * dz8
            qq = sq1 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq1 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 9: legs 3 and 4
    md = P[142]
    sx9 = P[36]
    sy9 = P[37]
    sz9 = P[38]
    tp9 = P[39]
    dx9 = P[114]
    dy9 = P[115]
    dz9 = P[116]
    bad = 0
    if md == 0:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq2 = S[1280 + k]
            sq3 = S[1344 + k]
            cx = l2y * l3z - l2z * l3y
            cy = l2z * l3x - l2x * l3z
            cz = l2x * l3y - l2y * l3x
            side = (sx9 * cx + sy9 * cy + sz9 * cz) - tp9 * (sq2 + sq3)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq2 = S[1280 + k]
            sq3 = S[1344 + k]
            bb = l2x * l3x + l2y * l3y + l2z * l3z
            dd = l2x * dx9 + l2y * dy9 + l2z * dz9
            ee = l3x * dx9 + l3y * dy9 + l3z * dz9
            qq = sq2 * sq3
            den = qq - bb * bb
            sn = dd * sq3 - bb * ee
            tn = bb * dd - sq2 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            sq2 = S[1280 + k]
            sq3 = S[1344 + k]
            cx = l2y * l3z - l2z * l3y
            cy = l2z * l3x - l2x * l3z
            cz = l2x * l3y - l2y * l3x
            side = (sx9 * cx + sy9 * cy + sz9 * cz) - tp9 * (sq2 + sq3)
            bb = l2x * l3x + l2y * l3y + l2z * l3z
            dd = l2x * dx9 + l2y * dy9 + l2z * dz9
            ee = l3x * dx9 + l3y * dy9 + l3z * dz9
            qq = sq2 * sq3
            den = qq - bb * bb
            sn = dd * sq3 - bb * ee
            tn = bb * dd - sq2 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 10: legs 3 and 5
    md = P[143]
    sx10 = P[40]
    sy10 = P[41]
    sz10 = P[42]
    tp10 = P[43]
    dx10 = P[117]
    dy10 = P[118]
    dz10 = P[119]
    bad = 0
    if md == 0:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq2 = S[1280 + k]
            sq4 = S[1408 + k]
            cx = l2y * l4z - l2z * l4y
            cy = l2z * l4x - l2x * l4z
            cz = l2x * l4y - l2y * l4x
            side = (sx10 * cx + sy10 * cy + sz10 * cz) - tp10 * (sq2 + sq4)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq2 = S[1280 + k]
            sq4 = S[1408 + k]
            bb = l2x * l4x + l2y * l4y + l2z * l4z
            dd = l2x * dx10 + l2y * dy10 + l2z * dz10
            ee = l4x * dx10 + l4y * dy10 + l4z * dz10
            qq = sq2 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq2 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq2 = S[1280 + k]
            sq4 = S[1408 + k]
            cx = l2y * l4z - l2z * l4y
            cy = l2z * l4x - l2x * l4z
            cz = l2x * l4y - l2y * l4x
            side = (sx10 * cx + sy10 * cy + sz10 * cz) - tp10 * (sq2 + sq4)
            bb = l2x * l4x + l2y * l4y + l2z * l4z
            dd = l2x * dx10 + l2y * dy10 + l2z * dz10
            ee = l4x * dx10 + l4y * dy10 + l4z * dz10
            qq = sq2 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq2 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 11: legs 3 and 6
    md = P[144]
    sx11 = P[44]
    sy11 = P[45]
    sz11 = P[46]
    tp11 = P[47]
    dx11 = P[120]
    dy11 = P[121]
    dz11 = P[122]
    bad = 0
    if md == 0:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq2 = S[1280 + k]
            sq5 = S[1472 + k]
            cx = l2y * l5z - l2z * l5y
            cy = l2z * l5x - l2x * l5z
            cz = l2x * l5y - l2y * l5x
            side = (sx11 * cx + sy11 * cy + sz11 * cz) - tp11 * (sq2 + sq5)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq2 = S[1280 + k]
            sq5 = S[1472 + k]
            bb = l2x * l5x + l2y * l5y + l2z * l5z
            dd = l2x * dx11 + l2y * dy11 + l2z * dz11
            ee = l5x * dx11 + l5y * dy11 + l5z * dz11
            qq = sq2 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq2 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l2x = S[384 + k]
            l2y = S[448 + k]
            l2z = S[512 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq2 = S[1280 + k]
            sq5 = S[1472 + k]
            cx = l2y * l5z - l2z * l5y
            cy = l2z * l5x - l2x * l5z
            cz = l2x * l5y - l2y * l5x
            side = (sx11 * cx + sy11 * cy + sz11 * cz) - tp11 * (sq2 + sq5)
            bb = l2x * l5x + l2y * l5y + l2z * l5z
            dd = l2x * dx11 + l2y * dy11 + l2z * dz11
            ee = l5x * dx11 + l5y * dy11 + l5z * dz11
            qq = sq2 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq2 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 12: legs 4 and 5
    md = P[145]
    sx12 = P[48]
    sy12 = P[49]
    sz12 = P[50]
    tp12 = P[51]
    dx12 = P[123]
    dy12 = P[124]
    dz12 = P[125]
    bad = 0
    if md == 0:
        for k in range(m):
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq3 = S[1344 + k]
            sq4 = S[1408 + k]
            cx = l3y * l4z - l3z * l4y
            cy = l3z * l4x - l3x * l4z
            cz = l3x * l4y - l3y * l4x
            side = (sx12 * cx + sy12 * cy + sz12 * cz) - tp12 * (sq3 + sq4)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq3 = S[1344 + k]
            sq4 = S[1408 + k]
            bb = l3x * l4x + l3y * l4y + l3z * l4z
            dd = l3x * dx12 + l3y * dy12 + l3z * dz12
            ee = l4x * dx12 + l4y * dy12 + l4z * dz12
            qq = sq3 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq3 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            sq3 = S[1344 + k]
            sq4 = S[1408 + k]
            cx = l3y * l4z - l3z * l4y
            cy = l3z * l4x - l3x * l4z
            cz = l3x * l4y - l3y * l4x
            side = (sx12 * cx + sy12 * cy + sz12 * cz) - tp12 * (sq3 + sq4)
            bb = l3x * l4x + l3y * l4y + l3z * l4z
            dd = l3x * dx12 + l3y * dy12 + l3z * dz12
            ee = l4x * dx12 + l4y * dy12 + l4z * dz12
            qq = sq3 * sq4
            den = qq - bb * bb
            sn = dd * sq4 - bb * ee
            tn = bb * dd - sq3 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 13: legs 4 and 6
    md = P[146]
    sx13 = P[52]
    sy13 = P[53]
    sz13 = P[54]
    tp13 = P[55]
    dx13 = P[126]
    dy13 = P[127]
    dz13 = P[128]
    bad = 0
    if md == 0:
        for k in range(m):
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq3 = S[1344 + k]
            sq5 = S[1472 + k]
            cx = l3y * l5z - l3z * l5y
            cy = l3z * l5x - l3x * l5z
            cz = l3x * l5y - l3y * l5x
            side = (sx13 * cx + sy13 * cy + sz13 * cz) - tp13 * (sq3 + sq5)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq3 = S[1344 + k]
            sq5 = S[1472 + k]
            bb = l3x * l5x + l3y * l5y + l3z * l5z
            dd = l3x * dx13 + l3y * dy13 + l3z * dz13
            ee = l5x * dx13 + l5y * dy13 + l5z * dz13
            qq = sq3 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq3 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l3x = S[576 + k]
            l3y = S[640 + k]
            l3z = S[704 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq3 = S[1344 + k]
            sq5 = S[1472 + k]
            cx = l3y * l5z - l3z * l5y
            cy = l3z * l5x - l3x * l5z
            cz = l3x * l5y - l3y * l5x
            side = (sx13 * cx + sy13 * cy + sz13 * cz) - tp13 * (sq3 + sq5)
            bb = l3x * l5x + l3y * l5y + l3z * l5z
            dd = l3x * dx13 + l3y * dy13 + l3z * dz13
            ee = l5x * dx13 + l5y * dy13 + l5z * dz13
            qq = sq3 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq3 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    # pair 14: legs 5 and 6
    md = P[147]
    sx14 = P[56]
    sy14 = P[57]
    sz14 = P[58]
    tp14 = P[59]
    dx14 = P[129]
    dy14 = P[130]
    dz14 = P[131]
    bad = 0
    if md == 0:
        for k in range(m):
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq4 = S[1408 + k]
            sq5 = S[1472 + k]
            cx = l4y * l5z - l4z * l5y
            cy = l4z * l5x - l4x * l5z
            cz = l4x * l5y - l4y * l5x
            side = (sx14 * cx + sy14 * cy + sz14 * cz) - tp14 * (sq4 + sq5)
            v = side
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    elif md == 1:
        for k in range(m):
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq4 = S[1408 + k]
            sq5 = S[1472 + k]
            bb = l4x * l5x + l4y * l5y + l4z * l5z
            dd = l4x * dx14 + l4y * dy14 + l4z * dz14
            ee = l5x * dx14 + l5y * dy14 + l5z * dz14
            qq = sq4 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq4 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = off
            S[1536 + k] = v
            bad += 0 if v > 0.0 else 1
    if bad or md == 2:
        for k in range(m):
            l4x = S[768 + k]
            l4y = S[832 + k]
            l4z = S[896 + k]
            l5x = S[960 + k]
            l5y = S[1024 + k]
            l5z = S[1088 + k]
            sq4 = S[1408 + k]
            sq5 = S[1472 + k]
            cx = l4y * l5z - l4z * l5y
            cy = l4z * l5x - l4x * l5z
            cz = l4x * l5y - l4y * l5x
            side = (sx14 * cx + sy14 * cy + sz14 * cz) - tp14 * (sq4 + sq5)
            bb = l4x * l5x + l4y * l5y + l4z * l5z
            dd = l4x * dx14 + l4y * dy14 + l4z * dz14
            ee = l5x * dx14 + l5y * dy14 + l5z * dz14
            qq = sq4 * sq5
            den = qq - bb * bb
            sn = dd * sq5 - bb * ee
            tn = bb * dd - sq4 * ee
            hd = 0.5 * den
            o1 = abs(sn - hd)
            o2 = abs(tn - hd)
            off = (o1 if o1 > o2 else o2) - hw * den
            v = den - 1e-09 * qq
            off = v if v < off else off
            v = side if side > off else off
            S[1536 + k] = v
    for k in range(m):
        t = S[1536 + k]
        pl = S[1600 + k]
        S[1600 + k] = t if t < pl else pl
    for k in range(m):
        B[3904 + k] = S[1600 + k]
