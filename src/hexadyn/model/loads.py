"""External loads on the platform: a force and a moment applied at a point of the platform."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch, as_instance, rewrap
from ..errors import HexadynError, ModelError

__all__ = ["ExternalLoad", "as_loads", "stack_loads"]


@dataclass(frozen=True, eq=False)
class ExternalLoad:
    """A force and a moment acting on the platform (what the platform's surroundings exert).

    Parameters
    ----------
    force : array_like, shape (3,) or (N, 3), [N]
        Force acting *on* the platform, constant or one row per time sample.
    moment : array_like, shape (3,) or (N, 3), [N m]
        Pure moment (couple) acting on the platform, constant or one row per sample.
    point : array_like, shape (3,), [m]
        Point of application of ``force``, fixed on the platform, in platform coordinates
        (platform frame O').  Its moment about the centre of mass enters the rotational
        equations (the paper's Eq. 14 omits it; see docs/theory.md).
    frame : {"base", "platform"}
        Frame of the force and moment *components*: ``"base"`` for a dead load whose
        direction is fixed in space (a weight, a spring to ground), ``"platform"`` for a
        tool load that turns with the platform (a cutting force).
    name : str
        Free text used in reports.

    Examples
    --------
    A 20 N downward load 0.1 m off-centre:

    >>> load = ExternalLoad(force=(0.0, 0.0, -20.0), point=(0.1, 0.0, 0.0))
    >>> load.frame
    'base'
    """

    force: np.ndarray
    moment: np.ndarray = (0.0, 0.0, 0.0)
    point: np.ndarray = (0.0, 0.0, 0.0)
    frame: Literal["base", "platform"] = "base"
    name: str = ""

    def __post_init__(self):
        try:
            force, _ = as_batch(self.force, (3,), "force", dim="force")
            moment, _ = as_batch(self.moment, (3,), "moment", dim="moment")
            point = as_array(self.point, (3,), "point", dim="length")
        except HexadynError as exc:
            raise rewrap(exc, ModelError, f"ExternalLoad {self.name!r}: " if self.name else "ExternalLoad: ") from None
        if not (isinstance(self.frame, str) and self.frame in ("base", "platform")):
            raise ModelError(f"ExternalLoad: frame must be 'base' or 'platform', got {self.frame!r:.60}")
        if force.shape[0] > 1 and moment.shape[0] > 1 and force.shape[0] != moment.shape[0]:
            raise ModelError(
                f"ExternalLoad: force has {force.shape[0]} rows but moment has {moment.shape[0]}; "
                "give one row per time sample, or a constant (3,)"
            )
        for arr in (force, moment, point):
            arr.flags.writeable = False
        object.__setattr__(self, "force", force)
        object.__setattr__(self, "moment", moment)
        object.__setattr__(self, "point", point)

    @property
    def samples(self) -> int:
        """Rows of the load history: 1 for a constant load, else the number of time samples."""
        return max(self.force.shape[0], self.moment.shape[0])

    def __repr__(self) -> str:
        def show(arr):
            return arr[0].tolist() if arr.shape[0] == 1 else f"<{arr.shape[0]} samples>"

        return (
            f"ExternalLoad(force={show(self.force)}, moment={show(self.moment)}, "
            f"point={self.point.tolist()}, frame={self.frame!r}, name={self.name!r})"
        )


def as_loads(loads, name: str = "loads") -> tuple:
    """``loads`` as a tuple of :class:`ExternalLoad`, or a TypeError-family
    :class:`~hexadyn.errors.ModelError` naming ``name`` (or ``name[k]`` for a bad element)."""
    try:
        iterable = not isinstance(loads, (str, bytes, dict, ExternalLoad))
        loads = tuple(loads) if iterable else loads
    except TypeError:
        iterable = False
    if not iterable:
        hint = "wrap a single load in a list: loads=[load]" if isinstance(loads, ExternalLoad) else "or ()"
        as_instance(loads, name, (tuple, list), error=ModelError, hint=f"a sequence of ExternalLoad; {hint}")
    for k, load in enumerate(loads):
        as_instance(load, f"{name}[{k}]", ExternalLoad, error=ModelError)
    return loads


def stack_loads(loads, n_samples: int):
    """Pack loads for the kernel: force, moment (K, M, 3); point (K, 3); in_platform (K,).

    M is 1 when every load is constant, else ``n_samples``; a load whose row count is neither
    1 nor ``n_samples`` is an error naming it.
    """
    loads = as_loads(loads)
    for k, load in enumerate(loads):
        if load.samples not in (1, n_samples):
            label = f" ({load.name})" if load.name else ""
            raise ModelError(
                f"loads[{k}]{label}: has {load.samples} rows, but the motion has {n_samples} "
                "time samples; give one row per sample or a constant (3,)"
            )
    rows = n_samples if any(load.samples > 1 for load in loads) else 1
    force = np.zeros((len(loads), rows, 3))
    moment = np.zeros((len(loads), rows, 3))
    point = np.zeros((len(loads), 3))
    in_platform = np.zeros(len(loads), dtype=np.bool_)
    for k, load in enumerate(loads):
        force[k] = load.force
        moment[k] = load.moment
        point[k] = load.point
        in_platform[k] = load.frame == "platform"
    return force, moment, point, in_platform
