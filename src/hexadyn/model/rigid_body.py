"""Rigid-body mass properties: the platform, its payloads, and how they combine."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_float, as_instance
from ..errors import ModelError

__all__ = ["RigidBody"]

_SYM_TOL = 1e-9


@dataclass(frozen=True, eq=False)
class RigidBody:
    """Mass, centre of mass and inertia tensor of a rigid body carried by the platform.

    Parameters
    ----------
    mass : float, [kg]
        Positive.
    com : array_like, shape (3,), [m]
        Centre of mass in the platform frame O' (measured from the platform frame origin).
    inertia : array_like, shape (3, 3), [kg m^2]
        Inertia tensor about the centre of mass, in platform-frame axes. Symmetric, positive
        definite, principal moments obeying the triangle inequality.
    name : str
        Free text used in reports.

    Examples
    --------
    >>> disc = RigidBody.disc(mass=4.0, radius=0.21)
    >>> disc.inertia.diagonal().round(4)
    array([0.0441, 0.0441, 0.0882])
    """

    mass: float
    com: np.ndarray
    inertia: np.ndarray
    name: str = ""

    def __post_init__(self):
        mass = as_float(self.mass, "mass", dim="mass", error=ModelError, positive=True)
        com = as_array(self.com, (3,), "com", dim="length", error=ModelError)
        inertia = as_array(self.inertia, (3, 3), "inertia", dim="inertia", error=ModelError)
        _check_inertia(inertia, "inertia")
        inertia = 0.5 * (inertia + inertia.T)
        com.flags.writeable = False
        inertia.flags.writeable = False
        object.__setattr__(self, "mass", mass)
        object.__setattr__(self, "com", com)
        object.__setattr__(self, "inertia", inertia)

    # -- factories -------------------------------------------------------------------------
    @classmethod
    def point_mass(cls, mass: float, com: ArrayLike = (0.0, 0.0, 0.0), name: str = "") -> "RigidBody":
        """A body whose inertia about its COM is negligible (1e-12 of ``mass * 1 m^2``).

        A true point mass has a singular inertia tensor, which :class:`RigidBody` refuses; this
        factory uses a tiny isotropic inertia instead, far below any physical effect.
        """
        mass = as_float(mass, "mass", dim="mass", error=ModelError, positive=True)
        return cls(mass=mass, com=com, inertia=np.eye(3) * 1e-12 * mass, name=name)

    @classmethod
    def disc(cls, mass: float, radius: float, com: ArrayLike = (0.0, 0.0, 0.0), name: str = "") -> "RigidBody":
        """Thin disc in the platform x-y plane: I_xx = I_yy = m r^2 / 4, I_zz = m r^2 / 2."""
        mass = as_float(mass, "mass", dim="mass", error=ModelError, positive=True)
        radius = as_float(radius, "radius", dim="length", error=ModelError, positive=True)
        i = mass * radius * radius
        return cls(mass=mass, com=com, inertia=np.diag([i / 4.0, i / 4.0, i / 2.0]), name=name)

    @classmethod
    def box(cls, mass: float, size: ArrayLike, com: ArrayLike = (0.0, 0.0, 0.0), name: str = "") -> "RigidBody":
        """Solid cuboid with edge lengths ``size = (sx, sy, sz)`` [m] along platform axes."""
        sx, sy, sz = as_array(size, (3,), "size", dim="length", error=ModelError, gt=0)
        k = as_float(mass, "mass", dim="mass", error=ModelError, positive=True) / 12.0
        return cls(mass=mass, com=com, inertia=np.diag([k * (sy**2 + sz**2), k * (sx**2 + sz**2), k * (sx**2 + sy**2)]), name=name)

    # -- algebra ---------------------------------------------------------------------------
    def inertia_about(self, point: ArrayLike) -> np.ndarray:
        """Inertia tensor [kg m^2] about ``point`` (platform frame), by the parallel-axis theorem."""
        d = self.com - as_array(point, (3,), "point", dim="length")
        return self.inertia + self.mass * (d @ d * np.eye(3) - np.outer(d, d))

    def combine(self, *others: "RigidBody", name: str | None = None) -> "RigidBody":
        """The single rigid body made of this one and ``others`` fixed together."""
        for k, body in enumerate(others):
            as_instance(body, f"others[{k}]", RigidBody, error=ModelError)
        bodies = (self, *others)
        mass = sum(b.mass for b in bodies)
        com = sum(b.mass * b.com for b in bodies) / mass
        inertia = sum(b.inertia_about(com) for b in bodies)
        return RigidBody(mass=mass, com=com, inertia=inertia, name=self.name if name is None else name)

    def __repr__(self) -> str:
        return (
            f"RigidBody(mass={self.mass!r}, com={self.com.tolist()!r}, "
            f"inertia={self.inertia.tolist()!r}, name={self.name!r})"
        )

    def __eq__(self, other) -> bool:
        if not isinstance(other, RigidBody):
            return NotImplemented
        return (
            self.mass == other.mass
            and np.array_equal(self.com, other.com)
            and np.array_equal(self.inertia, other.inertia)
            and self.name == other.name
        )

    __hash__ = None


def _check_inertia(inertia: np.ndarray, name: str) -> None:
    """Symmetric, positive definite, triangle inequality on the principal moments."""
    scale = max(float(np.max(np.abs(inertia))), 1e-300)
    if np.max(np.abs(inertia - inertia.T)) > _SYM_TOL * scale:
        raise ModelError(f"{name}: must be symmetric, got {inertia.tolist()}")
    moments = np.linalg.eigvalsh(0.5 * (inertia + inertia.T))
    if moments[0] <= 0.0:
        raise ModelError(
            f"{name}: must be positive definite (all principal moments > 0 kg m^2), "
            f"got principal moments {moments.tolist()}"
        )
    if moments[0] + moments[1] < moments[2] * (1.0 - 1e-9):
        raise ModelError(
            f"{name}: principal moments {moments.tolist()} kg m^2 violate the triangle "
            f"inequality I1 + I2 >= I3; no rigid body has such an inertia"
        )
