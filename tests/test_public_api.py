"""Pin the public API: the names later work and outside checks rely on."""

import hexadyn


def test_top_level_names_are_pinned():
    assert sorted(hexadyn.__all__) == sorted([
        "__version__", "presets", "design", "Hexapod", "RigidBody", "LegModel", "task_space_dynamics", "Actuator", "ActuatorLimits", "Friction",
        "HydraulicCylinder", "ElectricActuator", "ExternalLoad", "Motion", "Sinusoid",
        "LegKinematics", "InverseDynamicsResult", "STANDARD_GRAVITY", "inverse_dynamics",
        "leg_forces", "leg_kinematics", "leg_lengths", "leg_vectors", "jacobian",
        "condition_number", "forward_kinematics", "FKStatus", "ForwardKinematicsResult",
        "ForwardKinematicsError", "forward_dynamics", "ForwardDynamicsResult", "SimulationStatus", "TimedLoad",
        "simulate_tracking", "PIDController", "ServoActuator", "TrackingResult", "HexadynError", "ArgumentError", "ArgumentTypeError", "MemoryBudgetError", "memory_budget", "set_memory_budget", "ModelError", "MotionError", "ShapeError",
        "SingularPoseError", "UnreachablePoseError", "LegForceResult", "FeedForward",
        "inverse_dynamics_chunks", "stiffness_matrix", "modes", "ModalResult", "linearize",
        "LinearModel", "SamplingWarning",
    ])
    for name in hexadyn.__all__:
        assert hasattr(hexadyn, name), name


def test_contract_names_exist():
    for name in ("Hexapod", "RigidBody", "Motion", "ExternalLoad", "inverse_dynamics", "presets"):
        assert name in hexadyn.__all__
    assert callable(hexadyn.presets.tanaka2015)
    assert hasattr(hexadyn.Hexapod, "with_payload")
    result_fields = hexadyn.InverseDynamicsResult.__dataclass_fields__
    assert "leg_forces" in result_fields
    assert isinstance(hexadyn.InverseDynamicsResult.leg_lengths, property)
