"""Design support: feasibility, workspace, motion envelope, payload capacity, sizing, sweeps,
stiffness and lowest natural frequency across the motion and the workspace.

Every analysis takes a hexapod and the limits it must respect (stroke, joint angles, leg
clearance, singularity, actuator ratings) and is batched over poses.  ``sweep`` runs an
evaluation over a family of geometries, serially, on processes or on Dask.

May import: ``dynamics``, ``kinematics``, ``model``, the kernels, the boundary helpers and
``errors``.  No figures: those are in :mod:`hexadyn.viz`.
"""

from .analysis import *  # noqa: F401,F403
from .analysis import VIOLATIONS, __all__ as _analysis_all
from .stiffness import *  # noqa: F401,F403
from .stiffness import __all__ as _stiffness_all

__all__ = [*_analysis_all, "VIOLATIONS", *_stiffness_all]
