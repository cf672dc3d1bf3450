"""Design support: feasibility, workspace, motion envelope, payload capacity, sizing, sweeps.

Every analysis takes a hexapod and the limits it must respect (stroke, joint angles, leg
clearance, singularity, actuator ratings) and is batched over poses.  ``sweep`` runs an
evaluation over a family of geometries, serially, on processes or on Dask.

May import: ``dynamics``, ``kinematics``, ``model``, the kernels, the boundary helpers and
``errors``.  No figures: those are in :mod:`hexadyn.viz`.
"""

from .analysis import *  # noqa: F401,F403
from .analysis import VIOLATIONS, __all__ as _analysis_all

__all__ = [*_analysis_all, "VIOLATIONS"]
