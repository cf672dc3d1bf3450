"""What a hexapod is: the constant description every analysis takes.

:class:`Hexapod` (joints, moving body, leg limits), :class:`RigidBody` (mass, centre of mass,
inertia; the parallel-axis combination of payloads), :class:`LegModel` (leg inertia),
the actuator models (friction, hydraulic and electric drives, ratings), :class:`ExternalLoad`
and the built-in presets.  Everything here is a frozen, validated value object.

May import: the kernels (``hexadyn._kernels``), the boundary helpers (``_arrays``, ``units``,
``_files``) and ``errors``; nothing from kinematics, dynamics or above.
"""
