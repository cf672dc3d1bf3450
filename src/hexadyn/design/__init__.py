"""Design support: feasibility, workspace, motion envelope, payload capacity, sizing, sweeps.

Every analysis takes a hexapod and the limits it must respect (stroke, joint angles, leg
clearance, singularity, actuator ratings) and is batched over poses.  ``sweep`` runs an
evaluation over a family of geometries, serially, on processes or on Dask.

May import: ``dynamics``, ``kinematics``, ``model``, the kernels, the boundary helpers and
``errors``.  No figures: those are in :mod:`hexadyn.viz`.

Modules, by analysis: ``feasibility`` (the limits, :func:`feasible`, the scaled condition
number, :func:`check_motion`), ``workspace`` (volumes, travel ranges, inscribed shapes),
``envelope`` (the motion-platform chart), ``capacity`` (payload capacity, actuator sizing),
``bisection`` (the one search behind "the largest value the limits allow") and ``sweep``.
"""

from .capacity import CapacityResult, SizingResult, payload_capacity, size_actuators
from .envelope import EnvelopeResult, motion_envelope
from .feasibility import (
    VIOLATIONS,
    Feasibility,
    JointLimits,
    MotionCheck,
    check_motion,
    feasible,
    nearest_singularity,
    scaled_condition_number,
)
from .workspace import (
    WorkspaceResult,
    inscribed_box,
    inscribed_sphere,
    orientation_workspace,
    travel_ranges,
    workspace_volume,
)

__all__ = [
    "JointLimits",
    "Feasibility",
    "feasible",
    "check_motion",
    "MotionCheck",
    "scaled_condition_number",
    "nearest_singularity",
    "WorkspaceResult",
    "workspace_volume",
    "orientation_workspace",
    "travel_ranges",
    "inscribed_sphere",
    "inscribed_box",
    "EnvelopeResult",
    "motion_envelope",
    "CapacityResult",
    "payload_capacity",
    "SizingResult",
    "size_actuators",
    "VIOLATIONS",
]
