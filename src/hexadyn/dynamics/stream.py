"""Streaming inverse dynamics: results chunk by chunk, memory that of one chunk.

:func:`inverse_dynamics_chunks` takes any iterable of :class:`~hexadyn.Motion` chunks (a
generator, a file reader, ``Motion.chunks(n)``) and yields one result per chunk, so memory
stays flat however long the motion is.  Each sample's result is the one
:func:`~hexadyn.inverse_dynamics` gives for the whole motion, bit for bit (the samples are
independent); errors name samples by their index in the whole stream.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator, Sequence

from numpy.typing import ArrayLike

from ..errors import ArgumentTypeError, ModelError, MotionError, SingularPoseError, UnreachablePoseError
from ..kinematics.motion import Motion
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod
from ..model.loads import ExternalLoad, as_loads
from .fast import LegForceResult, check_outputs
from .inverse import STANDARD_GRAVITY, InverseDynamicsResult, inverse_dynamics

__all__ = ["inverse_dynamics_chunks"]


def inverse_dynamics_chunks(
    hexapod: Hexapod,
    motion_chunks: Iterable[Motion],
    *,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
    on_singular: str = "raise",
    outputs: Sequence[str] | None = None,
    parallel: bool | None = None,
) -> Iterator[InverseDynamicsResult | LegForceResult]:
    """:func:`~hexadyn.inverse_dynamics` of each chunk of a motion, one result at a time.

    Parameters
    ----------
    motion_chunks : iterable of Motion
        Consecutive pieces of one motion (time increasing across chunks), e.g.
        ``motion.chunks(100_000)`` or a generator reading a file.
    loads : sequence of ExternalLoad
        Constant loads only (a per-sample load would have to be as long as the stream).
    gravity, max_condition, on_singular, outputs, parallel
        As for :func:`~hexadyn.inverse_dynamics`.

    Yields
    ------
    InverseDynamicsResult, or LegForceResult with ``outputs``
        One per chunk; concatenated, they equal the one-shot result bit for bit.

    Raises
    ------
    SingularPoseError, UnreachablePoseError
        As ``inverse_dynamics``, for the first chunk with such a sample; the message and the
        ``samples`` / ``sample`` attributes count samples from the start of the stream.
    """
    hexapod = as_hexapod(hexapod)
    loads = as_loads(loads)
    if isinstance(motion_chunks, Motion) or not isinstance(motion_chunks, Iterable):
        hint = "; pass motion.chunks(n) or [motion]" if isinstance(motion_chunks, Motion) else ""
        raise ArgumentTypeError(f"motion_chunks: expected an iterable of hexadyn.Motion chunks, got "
                                f"{type(motion_chunks).__name__}{hint}")
    if outputs is not None:
        check_outputs(outputs, None)
    for k, load in enumerate(loads):
        if load.samples > 1:
            raise ModelError(f"loads[{k}]: has {load.samples} rows; streamed loads must be constant (one row)")
    return _stream(hexapod, motion_chunks, dict(loads=loads, gravity=gravity, max_condition=max_condition,
                                                on_singular=on_singular, outputs=outputs, parallel=parallel))


def _stream(hexapod, motion_chunks, options) -> Iterator:
    offset = 0
    last_time = None
    for i, chunk in enumerate(motion_chunks):
        if not isinstance(chunk, Motion):
            raise ArgumentTypeError(f"motion_chunks[{i}]: expected a hexadyn.Motion, got {type(chunk).__name__}")
        if last_time is not None and not chunk.time[0] > last_time:
            raise MotionError(f"motion_chunks[{i}]: time must keep increasing across chunks; it starts at "
                              f"t = {chunk.time[0]!r} s, after t = {last_time!r} s")
        try:
            result = inverse_dynamics(hexapod, chunk, **options)
        except (SingularPoseError, UnreachablePoseError) as exc:
            raise _shifted(exc, offset, i, len(chunk)) from None
        offset += len(chunk)
        last_time = chunk.time[-1]
        yield result


def _shifted(exc, offset: int, index: int, size: int):
    """The same error with sample numbers counted from the start of the stream.

    Shifts ``sample N`` (at the start or after ``name: ``) and ``between samples I and J`` in
    the message, and the ``samples`` / ``sample`` attributes; keeps the others (``interval``,
    ``pose``).  The message ends with the chunk's place in the stream, since its counts ("3 of
    N samples") are the chunk's.
    """
    shift = lambda m: str(int(m.group(0)) + offset)  # noqa: E731
    message = re.sub(r"(?:^|(?<=: ))sample \d+", lambda m: re.sub(r"\d+", shift, m.group(0)), str(exc), count=1)
    message = re.sub(r"between samples \d+ and \d+", lambda m: re.sub(r"\d+", shift, m.group(0)), message, count=1)
    message += f" [chunk {index}: samples {offset}-{offset + size - 1} of the stream]"
    if isinstance(exc, SingularPoseError):
        new = SingularPoseError(message, samples=[s + offset for s in exc.samples], condition=exc.condition,
                                interval=exc.interval)
    else:
        new = UnreachablePoseError(message, sample=exc.sample + offset, leg=exc.leg, length=exc.length,
                                   limits=exc.limits)
    if hasattr(exc, "pose"):
        new.pose = exc.pose
    return new
