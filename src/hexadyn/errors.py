"""Exceptions raised by hexadyn: one family.

Every exception hexadyn raises on bad input or an impossible request derives from
:class:`HexadynError`, so a caller (the command-line tool, for one) can catch everything
hexadyn raises on purpose with a single ``except``.  Each is also the built-in exception
that carries its meaning, so ordinary Python code keeps working:

* a bad value (out of range, wrong shape, not finite, a singular pose) is a
  :class:`ValueError`;
* a value of the wrong kind (``None`` where a :class:`~hexadyn.Hexapod` belongs, a string
  or a complex number where real numbers belong) is a :class:`TypeError` as well; the
  ``*TypeError`` classes below are also the ``ValueError`` family they belong to, so
  ``except ModelError`` still catches a wrong type given to a model.

The tree::

    HexadynError
    +-- ArgumentError (ValueError)          a bad value of an argument
    |   +-- ModelError                      hexapod, body, load, leg, actuator fields
    |   |   +-- ModelTypeError (TypeError)
    |   +-- MotionError                     time base, poses, derivatives
    |   |   +-- MotionTypeError (TypeError)
    |   +-- ShapeError                      array shape, dtype, finiteness
    |   |   +-- ShapeTypeError (TypeError)
    |   +-- MemoryBudgetError               a request too large for the memory budget
    |   +-- SingularPoseError (ArithmeticError)
    |   +-- UnreachablePoseError
    +-- ArgumentTypeError (TypeError)       a value of the wrong kind

(:class:`~hexadyn.ForwardKinematicsError`, the configuration and the command-line errors
join the family in their own modules.)  Messages say *where* (argument, leg, time sample,
file and key), *what would be valid* and *what was given*.
"""

from __future__ import annotations

__all__ = [
    "HexadynError",
    "ArgumentError",
    "ArgumentTypeError",
    "ModelError",
    "ModelTypeError",
    "ShapeError",
    "ShapeTypeError",
    "MotionError",
    "MotionTypeError",
    "MemoryBudgetError",
    "SingularPoseError",
    "UnreachablePoseError",
    "type_error_for",
]


class HexadynError(Exception):
    """Base class of every error hexadyn raises on purpose."""


class ArgumentError(HexadynError, ValueError):
    """An argument has a bad value (names the argument, what is valid and what was given)."""


class ArgumentTypeError(HexadynError, TypeError):
    """An argument is of the wrong kind (names the argument, the expected and the given type)."""


class ModelError(ArgumentError):
    """A hexapod, rigid body, load or leg description is invalid (names the field)."""


class ShapeError(ArgumentError):
    """An array argument has the wrong shape, or holds non-finite values."""


class MotionError(ArgumentError):
    """A motion (time base, poses or their derivatives) is invalid."""


class ModelTypeError(ModelError, ArgumentTypeError):
    """A model field is of the wrong kind (a :class:`ModelError` and a :class:`TypeError`)."""


class ShapeTypeError(ShapeError, ArgumentTypeError):
    """An array argument holds no real numbers (strings, complex, objects): also a TypeError."""


class MotionTypeError(MotionError, ArgumentTypeError):
    """A motion argument is of the wrong kind (a :class:`MotionError` and a :class:`TypeError`)."""


class MemoryBudgetError(ArgumentError):
    """A request whose arrays would not fit in the memory budget, refused before allocating.

    The budget defaults to a fraction of the machine's memory; set it with the environment
    variable ``HEXADYN_MEMORY_BUDGET`` (``"4 GiB"``, ``"25%"``) or
    :func:`hexadyn._arrays.set_memory_budget`.

    Attributes
    ----------
    needed : int
        Estimated size of the arrays the request would allocate [bytes].
    budget : int
        The memory budget in force [bytes].
    """

    def __init__(self, message: str, needed: float = 0, budget: float = 0):
        super().__init__(message)
        self.needed = int(needed)
        self.budget = int(budget)


class SingularPoseError(ArgumentError, ArithmeticError):
    """The leg Jacobian is singular, or too ill-conditioned to trust, at some samples.

    A :class:`ValueError` (the poses asked for cannot be used) and, as before, an
    :class:`ArithmeticError`.

    Attributes
    ----------
    samples : tuple of int
        Indices of every offending time sample (0-based).
    condition : tuple of float
        2-norm condition number of the leg Jacobian at those samples (``inf`` if exactly
        singular).
    """

    def __init__(self, message: str, samples=(), condition=()):
        super().__init__(message)
        self.samples = tuple(int(s) for s in samples)
        self.condition = tuple(float(c) for c in condition)


class UnreachablePoseError(ArgumentError):
    """A pose needs a leg length outside the leg's limits.

    Attributes
    ----------
    sample : int
        Index of the first offending time sample (0-based).
    leg : int
        Leg number, 1-based as in the paper's Table 1.
    length : float
        Leg length the pose needs [m].
    limits : tuple of float
        ``(min_length, max_length)`` of that leg [m].
    """

    def __init__(self, message: str, sample: int, leg: int, length: float, limits):
        super().__init__(message)
        self.sample = int(sample)
        self.leg = int(leg)
        self.length = float(length)
        self.limits = (float(limits[0]), float(limits[1]))


_TYPE_ERRORS = {ModelError: ModelTypeError, ShapeError: ShapeTypeError, MotionError: MotionTypeError}


def type_error_for(error: type[HexadynError]) -> type[HexadynError]:
    """The TypeError variant of an error class: ``ModelError`` -> :class:`ModelTypeError`.

    A class that is already a TypeError is returned as it is; a family without a variant of
    its own gets :class:`ArgumentTypeError`.
    """
    if issubclass(error, TypeError):
        return error
    for cls in error.__mro__:
        if cls in _TYPE_ERRORS:
            return _TYPE_ERRORS[cls]
    return ArgumentTypeError
