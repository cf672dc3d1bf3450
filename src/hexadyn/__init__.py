"""hexadyn: dynamic force analysis of 6-DOF parallel manipulators (Stewart-Gough platforms).

Conventions (docs/conventions.md): SI units; pose = (x, y, z, roll, pitch, yaw) with
``Rot = Rz(yaw) Ry(pitch) Rx(roll)`` mapping platform to base components; leg i joins the
platform joint A_i and the base joint B_i of the paper's Table 1; a positive leg force pushes
the platform away from the base; arrays are batch-first.

Layout, one subpackage per concern, each importing only the layers below it (top first)::

    cli         thin commands over the library
    (hexadyn)   this module: the public API, re-exported
    papers      reproductions of published results (tanaka2015)
    viz         every figure and the HTML report (the only place, with cli, for matplotlib/plotly)
    io          config files, MJCF export; crosscheck: the same hexapod in Pinocchio
    design      feasibility, workspace, envelope, capacity and sizing, sweeps
    dynamics    inverse and forward dynamics, tracking control, result summaries
    kinematics  rotation, motions, inverse and forward kinematics
    model       Hexapod, RigidBody, LegModel, actuators, loads, presets
    _kernels, _arrays, units, _files, _version   compiled kernels and boundary helpers
    errors      the error family

``tests/test_architecture.py`` reads every import and holds the package to this order.

Every name is loaded on first use (PEP 562 ``__getattr__``), so ``import hexadyn`` loads
neither numpy's users nor numba and scipy: ``hexadyn.Motion`` imports
:mod:`hexadyn.kinematics.motion` the first time it is read.  The imports under
``TYPE_CHECKING`` below are the same names for type checkers and for the architecture test;
:data:`_EXPORTS` is what runs, and ``tests/test_startup.py`` checks that the two agree.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

from ._version import __version__

if TYPE_CHECKING:  # the same names as _EXPORTS, for type checkers and tests/test_architecture.py
    from .model import presets
    from . import design
    from .model.actuators import Actuator, ActuatorLimits, ElectricActuator, Friction, HydraulicCylinder
    from .dynamics.inverse import STANDARD_GRAVITY, InverseDynamicsResult, inverse_dynamics, leg_forces, task_space_dynamics
    from .dynamics.fast import LegForceResult
    from .dynamics.feedforward import FeedForward
    from .dynamics.stream import inverse_dynamics_chunks
    from .dynamics.control import PIDController, ServoActuator, TrackingResult, simulate_tracking
    from ._arrays import memory_budget, set_memory_budget
    from .errors import (
        ArgumentError,
        ArgumentTypeError,
        HexadynError,
        MemoryBudgetError,
        ModelError,
        MotionError,
        ShapeError,
        SingularPoseError,
        UnreachablePoseError,
        SamplingWarning,
    )
    from .kinematics.forward import FKStatus, ForwardKinematicsError, ForwardKinematicsResult, forward_kinematics
    from .model.hexapod import Hexapod
    from .model.rigid_body import RigidBody
    from .model.legs import LegModel
    from .kinematics.inverse import LegKinematics, condition_number, jacobian, leg_kinematics, leg_lengths, leg_vectors
    from .model.loads import ExternalLoad
    from .kinematics.motion import Motion, Sinusoid
    from .dynamics.forward import ForwardDynamicsResult, SimulationStatus, TimedLoad, forward_dynamics
    from .dynamics.stiffness import stiffness_matrix
    from .dynamics.modes import ModalResult, modes
    from .dynamics.linear import LinearModel, linearize

#: Where each public name lives: module (relative to this package) -> names.
_EXPORTS: dict[str, tuple[str, ...]] = {
    ".model.presets": ("presets",),
    ".design": ("design",),
    ".model.actuators": ("Actuator", "ActuatorLimits", "ElectricActuator", "Friction", "HydraulicCylinder"),
    ".dynamics.inverse": ("STANDARD_GRAVITY", "InverseDynamicsResult", "inverse_dynamics", "leg_forces",
                          "task_space_dynamics"),
    ".dynamics.fast": ("LegForceResult",),
    ".dynamics.feedforward": ("FeedForward",),
    ".dynamics.stream": ("inverse_dynamics_chunks",),
    ".dynamics.control": ("PIDController", "ServoActuator", "TrackingResult", "simulate_tracking"),
    "._arrays": ("memory_budget", "set_memory_budget"),
    ".errors": ("HexadynError", "ArgumentError", "ArgumentTypeError", "MemoryBudgetError", "ModelError",
                "MotionError", "ShapeError", "SingularPoseError", "UnreachablePoseError", "SamplingWarning"),
    ".kinematics.forward": ("FKStatus", "ForwardKinematicsError", "ForwardKinematicsResult", "forward_kinematics"),
    ".model.hexapod": ("Hexapod",),
    ".model.rigid_body": ("RigidBody",),
    ".model.legs": ("LegModel",),
    ".kinematics.inverse": ("LegKinematics", "condition_number", "jacobian", "leg_kinematics", "leg_lengths",
                            "leg_vectors"),
    ".model.loads": ("ExternalLoad",),
    ".kinematics.motion": ("Motion", "Sinusoid"),
    ".dynamics.forward": ("ForwardDynamicsResult", "SimulationStatus", "TimedLoad", "forward_dynamics"),
    ".dynamics.stiffness": ("stiffness_matrix",),
    ".dynamics.modes": ("ModalResult", "modes"),
    ".dynamics.linear": ("LinearModel", "linearize"),
}
_WHERE = {name: module for module, names in _EXPORTS.items() for name in names}
#: The public names that are modules themselves, not names in a module.
_MODULES = {"presets": ".model.presets", "design": ".design"}


def __getattr__(name: str):
    """Import a public name's module on first use and keep the name here (PEP 562)."""
    module = _WHERE.get(name)
    if module is None:
        raise AttributeError(f"module 'hexadyn' has no attribute {name!r}")
    loaded = importlib.import_module(module, __name__)
    value = loaded if _MODULES.get(name) == module else getattr(loaded, name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))


__all__ = [
    "__version__",
    "presets",
    "design",
    "Hexapod",
    "RigidBody",
    "LegModel",
    "Actuator",
    "ActuatorLimits",
    "Friction",
    "HydraulicCylinder",
    "ElectricActuator",
    "ExternalLoad",
    "Motion",
    "Sinusoid",
    "LegKinematics",
    "InverseDynamicsResult",
    "LegForceResult",
    "FeedForward",
    "inverse_dynamics_chunks",
    "STANDARD_GRAVITY",
    "inverse_dynamics",
    "leg_forces",
    "task_space_dynamics",
    "leg_kinematics",
    "leg_lengths",
    "leg_vectors",
    "jacobian",
    "condition_number",
    "forward_kinematics",
    "FKStatus",
    "ForwardKinematicsResult",
    "ForwardKinematicsError",
    "forward_dynamics",
    "ForwardDynamicsResult",
    "SimulationStatus",
    "TimedLoad",
    "stiffness_matrix",
    "modes",
    "ModalResult",
    "linearize",
    "LinearModel",
    "simulate_tracking",
    "PIDController",
    "ServoActuator",
    "TrackingResult",
    "HexadynError",
    "ArgumentError",
    "ArgumentTypeError",
    "MemoryBudgetError",
    "memory_budget",
    "set_memory_budget",
    "ModelError",
    "MotionError",
    "ShapeError",
    "SingularPoseError",
    "UnreachablePoseError",
    "SamplingWarning",
]
