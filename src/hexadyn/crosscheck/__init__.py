"""Independent cross-checks of hexadyn's physics against other engines.

:mod:`hexadyn.crosscheck.pinocchio_model` recomputes the platform wrench and the leg forces
with Pinocchio's recursive Newton-Euler algorithm on a free-flyer model of the moving body;
:mod:`hexadyn.crosscheck.pinocchio_modes` the closed chain's mass and stiffness matrices.
Pinocchio is an optional dependency: ``pip install hexadyn[crosscheck]``.  It is imported
only when a function of that module is called, so importing this package never needs it.
"""

from .pinocchio_model import (
    body_rates,
    build_model,
    leg_forces,
    leg_jacobian,
    pinocchio_state,
    platform_wrench,
    rotation_matrices,
)
from .pinocchio_legs import (
    ClosedChainModel,
    ClosedChainResult,
    build_closed_chain_model,
    closed_chain_dynamics,
    closed_chain_state,
)
from .pinocchio_modes import closed_chain_frequencies, closed_chain_mass_matrix, closed_chain_stiffness

__all__ = [
    "build_model",
    "platform_wrench",
    "leg_forces",
    "leg_jacobian",
    "rotation_matrices",
    "body_rates",
    "pinocchio_state",
    "ClosedChainModel",
    "ClosedChainResult",
    "build_closed_chain_model",
    "closed_chain_state",
    "closed_chain_dynamics",
    "closed_chain_mass_matrix",
    "closed_chain_stiffness",
    "closed_chain_frequencies",
]
