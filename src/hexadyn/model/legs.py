"""Leg inertia: each leg as a cylinder (housing) and a piston (rod) sliding in it.

The cylinder turns with its universal joint at the base joint B_i; the piston slides along the
cylinder's axis, turns with it, and meets the platform in a spherical joint at A_i.  Inertia
about the leg axis is neglected (then the result does not depend on how the universal joint's
axes are oriented), so each body is described by its mass, the position of its centre of mass
on the leg axis and its transverse moment of inertia about that centre of mass.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import per_leg
from ..errors import ModelError

__all__ = ["LegModel"]

_FIELDS = ("cylinder_mass", "cylinder_com", "cylinder_inertia", "piston_mass", "piston_com", "piston_inertia")
_UNITS = ("kg", "m", "kg m^2", "kg", "m", "kg m^2")


@dataclass(frozen=True, eq=False)
class LegModel:
    """Mass properties of the six legs (one value for all legs, or one per leg).

    Parameters
    ----------
    cylinder_mass : float or array_like, shape (6,), [kg]
        Mass of the cylinder (housing), >= 0.
    cylinder_com : float or array_like, shape (6,), [m]
        Distance of the cylinder's centre of mass from the base joint B_i, along the leg axis
        towards the platform (negative for a counterweight behind the joint).
    cylinder_inertia : float or array_like, shape (6,), [kg m^2]
        Cylinder's moment of inertia about a transverse axis through its centre of mass, >= 0.
    piston_mass : float or array_like, shape (6,), [kg]
        Mass of the piston and rod, >= 0.
    piston_com : float or array_like, shape (6,), [m]
        Distance of the piston's centre of mass from the platform joint A_i, along the leg
        axis towards the base.
    piston_inertia : float or array_like, shape (6,), [kg m^2]
        Piston's transverse moment of inertia about its centre of mass, >= 0.
    name : str
        Free text used in reports.

    Examples
    --------
    >>> legs = LegModel(cylinder_mass=1.2, cylinder_com=0.06, cylinder_inertia=2e-3,
    ...                 piston_mass=0.5, piston_com=0.08, piston_inertia=1e-3)
    >>> legs.as_array().shape
    (6, 6)
    """

    cylinder_mass: ArrayLike = 0.0
    cylinder_com: ArrayLike = 0.0
    cylinder_inertia: ArrayLike = 0.0
    piston_mass: ArrayLike = 0.0
    piston_com: ArrayLike = 0.0
    piston_inertia: ArrayLike = 0.0
    name: str = ""

    def __post_init__(self):
        for field, unit in zip(_FIELDS, _UNITS):
            dim = {"kg": "mass", "m": "length", "kg m^2": "inertia"}[unit]
            value = per_leg("LegModel", field, getattr(self, field), unit, nonneg=field.endswith(("mass", "inertia")), dim=dim)
            object.__setattr__(self, field, value)

    @classmethod
    def per_leg(cls, legs: Sequence["LegModel"], name: str = "") -> "LegModel":
        """One model from six (leg 1 first), each taking its own leg's values."""
        legs = tuple(legs)
        if len(legs) != 6 or not all(isinstance(leg, LegModel) for leg in legs):
            raise ModelError(f"LegModel.per_leg: expected 6 LegModel objects, got {len(legs)} items")
        return cls(**{f: [getattr(leg, f)[i] for i, leg in enumerate(legs)] for f in _FIELDS}, name=name)

    def as_array(self) -> np.ndarray:
        """Rows = legs, columns = (m_c, e_c, I_c, m_p, e_p, I_p), shape (6, 6), SI."""
        return np.ascontiguousarray(np.column_stack([getattr(self, f) for f in _FIELDS]))

    @property
    def massless(self) -> bool:
        """True if every mass and inertia is zero (the paper's massless legs)."""
        return not any(np.any(getattr(self, f) != 0) for f in _FIELDS if f.endswith(("mass", "inertia")))

    @property
    def total_mass(self) -> np.ndarray:
        """Mass of each leg, shape (6,) [kg]."""
        return self.cylinder_mass + self.piston_mass

    def __eq__(self, other) -> bool:
        if not isinstance(other, LegModel):
            return NotImplemented
        return self.name == other.name and all(np.array_equal(getattr(self, f), getattr(other, f)) for f in _FIELDS)

    __hash__ = None

    def __repr__(self) -> str:
        def show(arr):
            return repr(float(arr[0])) if np.all(arr == arr[0]) else repr(arr.tolist())

        inner = ", ".join(f"{f}={show(getattr(self, f))}" for f in _FIELDS)
        return f"LegModel({inner}, name={self.name!r})"
