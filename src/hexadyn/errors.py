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
    "SamplingWarning",
    "MissingExtraError",
    "EXTRAS",
    "missing_extra_message",
    "optional_import",
    "package_missing",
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
    interval : tuple of float or None
        For a singular pose crossed between samples: the time interval ``(t_a, t_b)`` [s]
        that contains it (then ``samples`` are the samples around it and ``condition`` the
        condition number found in the interval); None otherwise.
    """

    def __init__(self, message: str, samples=(), condition=(), interval=None):
        super().__init__(message)
        self.samples = tuple(int(s) for s in samples)
        self.condition = tuple(float(c) for c in condition)
        self.interval = None if interval is None else (float(interval[0]), float(interval[1]))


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


class SamplingWarning(UserWarning):
    """A motion's sample grid is too coarse to show it (fewer than about 20 samples per period
    of its fastest component): the time series miss its peaks.  Reported peaks, RMS values
    and singularity checks are still those of the motion in continuous time."""


def _plain(value) -> str:
    """A value as a message shows it: numbers plainly (``0.1``, not ``np.float64(0.1)``),
    arrays and sequences as lists of plain numbers, anything else by its ``repr``."""
    import numbers

    if isinstance(value, bool) or value is None or isinstance(value, str):
        return repr(value)
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if hasattr(value, "tolist") and not isinstance(value, numbers.Number):
        value = value.tolist()
        if not isinstance(value, (list, tuple)):
            return _plain(value)
    if isinstance(value, (list, tuple)):
        inner = ", ".join(_plain(v) for v in value)
        return f"[{inner}]" if isinstance(value, list) else f"({inner}{',' if len(value) == 1 else ''})"
    return repr(value)


#: Optional packages (top-level import names) and the extra that brings each:
#: ``pip install "hexadyn[EXTRA]"``.  The core needs only numpy, scipy and numba.
EXTRAS: dict[str, str] = {
    "pandas": "data",
    "pint": "data",
    "matplotlib": "plot",
    "typer": "cli",
    "click": "cli",
    "rich": "cli",
    "pydantic": "cli",
    "tomli_w": "cli",
    "plotly": "report",
    "pinocchio": "crosscheck",
    "mujoco": "mujoco",
    "dask": "dask",
    "distributed": "dask",
    "pyarrow": "parquet",
    "xarray": "xarray",
    "control": "control",
}


class MissingExtraError(HexadynError, ImportError):
    """An optional feature needs a package that is not installed; the message names the
    extra that brings it (``pip install "hexadyn[cli]"``)."""


def missing_extra_message(module: str, feature: str | None = None, extra: str | None = None) -> str:
    """One line: what needs ``module`` and the pip command that installs its extra
    (``extra``, default the one :data:`EXTRAS` names for it)."""
    top = module.split(".")[0]
    extra = extra or EXTRAS.get(top, "all")
    what = f"{feature} needs" if feature else "this needs"
    return f"{what} {top}, which is not installed: pip install \"hexadyn[{extra}]\""


def package_missing(name: str) -> bool:
    """True if the top-level package ``name`` cannot be imported at all (not installed, or
    blocked with ``sys.modules[name] = None``)."""
    import importlib.util
    import sys

    top = name.split(".")[0]
    if top in sys.modules:
        return sys.modules[top] is None
    try:
        return importlib.util.find_spec(top) is None
    except (ImportError, ValueError):
        return True


def optional_import(module: str, feature: str):
    """Import an optional dependency, or raise :class:`MissingExtraError` naming its extra.

    Parameters
    ----------
    module : str
        Module to import, e.g. ``"pandas"`` or ``"plotly.graph_objects"``.
    feature : str
        What needs it, for the message, e.g. ``"to_dataframe()"``.

    Examples
    --------
    >>> optional_import("math", "a doctest").pi > 3
    True
    """
    import importlib

    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as exc:
        top = module.split(".")[0]
        if not package_missing(top):
            raise  # the package is there but something inside it is missing: not an extra
        raise MissingExtraError(missing_extra_message(module, feature)) from None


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
