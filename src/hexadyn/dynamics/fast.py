"""The fast path of the massless inverse dynamics: only the requested quantities, in place.

:func:`hexadyn.inverse_dynamics` with ``outputs=`` lands here (see :func:`solve_lean`).  The
kernel (:mod:`hexadyn._kernels.lean`) solves ``J^T F = w`` by LU with one right-hand side, one
pose per SIMD lane, and screens conditioning with a cheap upper bound of the 2-norm condition
number; the exact (SVD) condition number is computed only where that bound reaches
``SCREEN * max_condition``, so the singular samples are exactly today's.  Reachability is
checked in the same pass.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from .._arrays import as_names
from ..errors import ArgumentError, ArgumentTypeError, ShapeError
from ..kinematics.inverse import (_CROSSING_MARGIN, _plausible_data, check_reachable, cond2, kinematics_arrays,
                                  raise_singular, unreachable_error)
from ..model.hexapod import Hexapod
from ..model.loads import ExternalLoad, stack_loads

__all__ = ["OUTPUTS", "LegForceResult", "PARALLEL_MIN_POSES"]

#: Quantities the fast path can return (``inverse_dynamics(..., outputs=...)``).
OUTPUTS = ("leg_forces", "leg_lengths", "leg_velocities")

#: Batch size from which ``parallel=None`` runs the fast path on all of numba's threads.
#: Once numba's threads exist (the first parallel call starts them, about 7 ms) waking them
#: costs tens of microseconds, and 2 threads already halve the time of 10,000 poses on an
#: idle machine; on a loaded one a thread may wait for its core, so the default stays above
#: that (measured: benchmarks/bench_fast_path.py).
PARALLEL_MIN_POSES = 50_000

#: Room per thread for the indices of poses the condition screen passes on to the SVD
#: (normally none; when more, the batch runs once more with room for all).
CANDIDATE_ROOM = 1024


@dataclass(frozen=True, eq=False)
class LegForceResult:
    """What the fast path computed, for N samples (the quantities not asked for are None).

    Attributes
    ----------
    time : ndarray, shape (N,), [s]
    leg_forces : ndarray, shape (N, 6), [N]
        As :attr:`InverseDynamicsResult.leg_forces` (to rounding, 1e-12 relative).
    leg_lengths : ndarray, shape (N, 6), [m], or None
    leg_velocities : ndarray, shape (N, 6), [m/s], or None
    singular : ndarray of bool, shape (N,)
        Samples flagged singular (forces NaN), as with ``on_singular="nan"``.
    gravity : ndarray, shape (3,), [m/s^2]
    max_condition : float
    """

    time: np.ndarray
    leg_forces: np.ndarray
    leg_lengths: np.ndarray | None
    leg_velocities: np.ndarray | None
    singular: np.ndarray
    gravity: np.ndarray
    max_condition: float

    def __len__(self) -> int:
        return self.leg_forces.shape[0]


def pack_constants(hexapod: Hexapod, g: np.ndarray) -> np.ndarray:
    """The kernel's constants (52,): a_i, b_i, mass, COM, inertia, gravity (lean.CONSTANTS)."""
    body = hexapod.moving_body
    return np.concatenate([hexapod.platform_joints.ravel(), hexapod.base_joints.ravel(), [body.mass],
                           body.com, body.inertia.ravel(), g]).astype(np.float64)


def pack_loads(loads: Sequence[ExternalLoad], n: int) -> np.ndarray:
    """External loads as the 21 wrench terms of the kernel, (1, 21) or (N, 21).

    The legs see ``f = Fb + R Fp`` and ``n = Mb + sum_j R[:, j] x Fj + R Pm`` (base
    components), with Fb, Mb the summed base-frame forces and moments, ``Fj = sum_k p_kj f_k``
    over the base-frame loads (p_k their points, platform frame), Fp the summed platform-frame
    forces and ``Pm = sum_k (p_k x f_k + m_k)`` over the platform-frame loads: exact, since
    ``(R p) x f`` is linear in the columns of R.
    """
    lf, lm, lp, lplat = stack_loads(loads, n)
    ext = np.zeros((lf.shape[1], 21))
    for k in range(lf.shape[0]):
        f, m, p = lf[k], lm[k], lp[k]
        if lplat[k]:
            ext[:, 15:18] += f
            ext[:, 18:21] += np.cross(p, f) + m
        else:
            ext[:, 0:3] += f
            ext[:, 3:6] += m
            for j in range(3):
                ext[:, 6 + 3 * j:9 + 3 * j] += p[j] * f
    return ext


#: Tolerances of the in-kernel plausibility screen: its margins are shrunk by these (relative)
#: so that rounding (its leg vectors are computed differently from ``kinematics_arrays``) can
#: only send a pose to the exact check, never let an implausible one through.
_SIDE_TOL = 1e-9
_LENGTH_TOL = 1e-9
_INSIDE_SLACK = 1e-6


def pack_plausibility(hexapod: Hexapod) -> np.ndarray:
    """The lean kernel's plausibility table (``_lanes_gen.PLAUS``) for a hexapod without leg limits.

    The data of :func:`hexadyn.kinematics.inverse.check_reachable`, with each pair's base
    offset signed by its neutral signed volume (zero for the pairs not checked, whose
    tolerance is -1 so that they always pass) and the tolerances above.  Cached on the hexapod.
    """
    cached = hexapod.__dict__.get("_lean_plausible")
    if cached is not None:
        return cached
    from .._kernels import lean

    data = _plausible_data(hexapod)
    pairs = np.empty((15, 4))
    pairs[:, :3] = data.d * (np.sign(data.side0) * data.valid)[:, None]
    pairs[:, 3] = np.where(data.valid, 0.5 * _SIDE_TOL * np.linalg.norm(data.d, axis=1), -1.0)
    if data.has_plane:
        plane = np.concatenate([data.normal, data.base_height, _SIDE_TOL * (np.abs(data.base_height) + data.long)])
    else:
        plane = np.concatenate([np.zeros(3), np.ones(6), np.zeros(6)])
    lengths = np.concatenate([(data.short * (1 + _LENGTH_TOL)) ** 2, (data.long * (1 - _LENGTH_TOL)) ** 2])
    margin = _CROSSING_MARGIN - _INSIDE_SLACK
    # the split screen's first test per pair: the signed volume where the neutral pose's
    # orientation is clear (or the pair is not checked), else the closest points where they
    # are off the legs at the neutral pose, else both (see _lanes_gen.split_screen_source)
    modes = np.where(data.clear0 | ~data.valid, lean.SIDE_FIRST,
                     np.where(~data.inside0, lean.CLOSEST_FIRST, lean.BOTH))
    table = np.concatenate([pairs.ravel(), plane, lengths, data.d.ravel(), [0.5 - margin], modes]).astype(np.float64)
    object.__setattr__(hexapod, "_lean_plausible", table)
    return table


def _limits(hexapod: Hexapod) -> tuple[np.ndarray, np.ndarray]:
    if hexapod.leg_limits is None:
        return np.empty(0), np.empty(0)
    return np.ascontiguousarray(hexapod.leg_limits[:, 0]), np.ascontiguousarray(hexapod.leg_limits[:, 1])


def _buffer(out: Mapping[str, np.ndarray], name: str, n: int) -> np.ndarray:
    arr = out.get(name)
    if arr is None:
        return np.empty((n, 6))
    if not (isinstance(arr, np.ndarray) and arr.dtype == np.float64 and arr.shape == (n, 6) and arr.flags.c_contiguous
            and arr.flags.writeable):
        raise ShapeError(f"out[{name!r}]: expected a writeable C-contiguous float64 array of shape ({n}, 6), got "
                         f"{getattr(arr, 'dtype', type(arr).__name__)} {np.shape(arr)}")
    return arr


#: Poses per chunk of the parallel kernel (0.2-0.5 ms of work on one core): chunks small
#: enough that the dynamic schedule balances threads slowed by other load, large enough
#: that handing them out costs nothing.  At most CHUNKS_PER_THREAD chunks per thread.
CHUNK_POSES = 4096
CHUNKS_PER_THREAD = 32


def _threads(parallel: bool | None, n: int) -> int:
    """Chunks for the parallel kernel (0: run serially)."""
    if parallel is False or (parallel is None and n < PARALLEL_MIN_POSES):
        return 0
    import numba

    threads = numba.get_num_threads()
    if threads < 2:
        return 0
    chunks = -(-(-(-n // CHUNK_POSES)) // threads) * threads  # a multiple of the threads: equal shares
    return int(min(chunks, CHUNKS_PER_THREAD * threads))


def solve_lean(hexapod: Hexapod, q, qd, qdd, loads, g, max_condition, on_singular, time, outputs, out, parallel,
               name="motion"):
    """Fast path on validated (N, 6) arrays; returns (forces, lengths, speeds, singular).

    ``outputs`` a set of names from :data:`OUTPUTS`; ``out`` a mapping name -> (N, 6) buffer.
    Raises as :func:`~hexadyn.inverse_dynamics` does, with the same messages.  Without leg
    limits the kernel screens plausibility in the same pass; only if some pose fails the
    cheap screen does the exact check (:func:`~hexadyn.kinematics.inverse.check_reachable`,
    whose error names ``name``) run over the batch.
    """
    from .._kernels import lean  # here: numba loads with the first computation, not at import

    n = q.shape[0]
    forces = _buffer(out, "leg_forces", n)
    lengths = _buffer(out, "leg_lengths", n) if "leg_lengths" in outputs else forces  # forces: not written
    speeds = _buffer(out, "leg_velocities", n) if "leg_velocities" in outputs else forces
    flags = (1 if lengths is not forces else 0) | (2 if speeds is not forces else 0)
    C = pack_constants(hexapod, g)
    ext = pack_loads(loads, n)
    # legs with mass: the kernel adds their wrench per sample to the loads' terms
    G = np.empty(0) if hexapod.legs is None else np.ascontiguousarray(hexapod.legs.as_array(), np.float64).ravel()
    lo, hi = _limits(hexapod)
    P = pack_plausibility(hexapod) if hexapod.leg_limits is None else np.empty(0)
    screen = lean.SCREEN * float(max_condition)
    chunks = _threads(parallel, n)
    args = (q, qd, qdd, C, ext, G, lo, hi, P, forces, lengths, speeds, np.empty(0))
    cand = np.empty(CANDIDATE_ROOM * max(chunks, 1), dtype=np.int64)
    if chunks:
        import numba

        with numba.parallel_chunksize(1):  # dynamic schedule: one chunk at a time per thread
            res = lean.lean_batch_parallel(*args, cand, flags, screen, chunks)
    else:
        res = lean.lean_batch(*args, cand, flags, screen)
    candidates, unreachable, first_n, first_leg, first_length, suspects = res
    if suspects:  # the exact plausibility check, as the full path runs it (raises there)
        L, _, _, J = kinematics_arrays(hexapod, q)
        check_reachable(hexapod, L, time, q, jacobian=J, euler=True, name=name)
    if candidates < 0 or candidates > cand.shape[0]:  # more candidates than room: again, with room for all
        cand = np.empty(n, dtype=np.int64)
        candidates = lean.lean_batch(*args, cand, flags, screen)[0]
    if unreachable:
        raise unreachable_error(hexapod, first_n, first_leg, first_length, unreachable, n, time)
    singular = np.zeros(n, dtype=bool)
    if candidates:
        idx = cand[:candidates]
        J = kinematics_arrays(hexapod, q[idx], qd[idx], qdd[idx])[3]
        c2 = cond2(J)
        over = ~(c2 <= max_condition)
        bad, cond = idx[over], c2[over]
        if bad.size:
            if on_singular == "raise":
                raise_singular(bad, cond, n, max_condition, time)
            singular[bad] = True
            forces[bad] = np.nan
    return forces, (lengths if "leg_lengths" in outputs else None), (speeds if "leg_velocities" in outputs else None), singular


_F8 = np.dtype(np.float64)
_ZERO6 = np.zeros(6)  # the rates and accelerations of a static pose (the kernel only reads it)
#: Bound one-pose states kept per hexapod (one per gravity and max_condition used).
_ONE_POSE_STATES = 8


def _vec6(x) -> bool:
    return type(x) is np.ndarray and x.dtype is _F8 and x.shape == (6,) and x.flags.c_contiguous


def _one_pose_state(hexapod: Hexapod, gravity, max_condition, gravity_vector, check_max_condition) -> np.ndarray:
    """The constants of :func:`hexadyn._kernels.dynamics.one_pose_forces` (OP_SIZE,), cached."""
    from .._kernels import dynamics as kd

    states = hexapod.__dict__.get("_one_pose")
    if states is None:
        states = {}
        object.__setattr__(hexapod, "_one_pose", states)
    key = (gravity, max_condition)
    st = states.get(key)
    if st is not None:
        return st
    mc = check_max_condition(max_condition)  # in the full path's order: its errors first
    g = gravity_vector(gravity)
    body = hexapod.moving_body
    st = np.zeros(kd.OP_SIZE)
    st[kd.OP_A:kd.OP_A + 18] = hexapod.platform_joints.ravel()
    st[kd.OP_B:kd.OP_B + 18] = hexapod.base_joints.ravel()
    st[kd.OP_MASS] = body.mass
    st[kd.OP_COM:kd.OP_COM + 3] = body.com
    st[kd.OP_I:kd.OP_I + 9] = body.inertia.ravel()
    st[kd.OP_G:kd.OP_G + 3] = g
    if hexapod.legs is not None:
        st[kd.OP_LEGS:kd.OP_LEGS + 36] = hexapod.legs.as_array().ravel()
        st[kd.OP_HAS_LEGS] = 1.0
    if hexapod.leg_limits is not None:
        st[kd.OP_LIMITS] = 1.0
        st[kd.OP_LO:kd.OP_LO + 6] = hexapod.leg_limits[:, 0]
        st[kd.OP_HI:kd.OP_HI + 6] = hexapod.leg_limits[:, 1]
    else:
        st[kd.OP_PLAUS] = 1.0
        st[kd.OP_P:kd.OP_SIZE] = pack_plausibility(hexapod)
    st[kd.OP_SCREEN] = mc / 6.0  # as singular_samples: only cond1 >= max / 6 needs the SVD
    if len(states) >= _ONE_POSE_STATES:
        states.clear()
    states[key] = st
    return st


def one_pose_forces(hexapod: Hexapod, pose, rate, accel, gravity, max_condition, gravity_vector,
                    check_max_condition) -> np.ndarray | None:
    """Leg forces of one plain pose (6,) without loads, pre-bound; None: take the full path.

    Only float64 (6,) arrays (rates None or such) and a plain number for gravity and
    max_condition; the state is built (and the arguments validated, with the full path's
    functions ``gravity_vector`` and ``check_max_condition``) once per hexapod and values.
    The forces are the full kernel's bit for bit; any pose that is not clearly fine
    (non-finite, off the limits, not passing the plausibility screen, near singular) returns
    None, so that the full path raises exactly as before.
    """
    if not (_vec6(pose) and (rate is None or _vec6(rate)) and (accel is None or _vec6(accel))
            and type(gravity) in _NUMBER and type(max_condition) in _NUMBER):
        return None
    states = hexapod.__dict__.get("_one_pose")
    st = states.get((gravity, max_condition)) if states is not None else None
    if st is None:
        st = _one_pose_state(hexapod, gravity, max_condition, gravity_vector, check_max_condition)
    kernel = _KERNEL[0]
    if kernel is None:
        from .._kernels.dynamics import one_pose_forces as kernel  # numba loads with the first call

        _KERNEL[0] = kernel
    out = np.empty(6)
    if kernel(st, pose, _ZERO6 if rate is None else rate, _ZERO6 if accel is None else accel, out):
        return None
    return out


_NUMBER = (float, int)
_KERNEL = [None]


def check_outputs(outputs, out) -> tuple[frozenset, Mapping]:
    """Validate ``outputs=`` and ``out=`` of :func:`~hexadyn.inverse_dynamics`."""
    names = as_names(outputs, "outputs", OUTPUTS, unique=False)
    if "leg_forces" not in names:
        raise ArgumentError("outputs: must include 'leg_forces'")
    if out is None:
        out = {}
    elif isinstance(out, np.ndarray):
        out = {"leg_forces": out}
    elif not isinstance(out, Mapping):
        raise ArgumentTypeError(f"out: expected a mapping of output name to array, got {type(out).__name__}")
    for name in out:
        if name not in names:
            raise ArgumentError(f"out: {name!r} is not one of the requested outputs {names}")
    return frozenset(names), out
