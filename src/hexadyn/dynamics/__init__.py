"""What the legs must push: inverse dynamics, forward dynamics, tracking control, summaries.

``inverse`` (leg forces for a planned motion, split into inertial, gravity and external
parts, with leg inertia and the actuator's demand), ``forward`` (the platform integrated
under given leg forces; its compiled kernels in ``_platform_kernels``, the packed model,
initial state and start checks in ``_forward_setup``), ``control`` (leg-space PID tracking
with inverse-dynamics feed-forward) and ``summary`` (per-leg peaks and RMS of a result,
chunk by chunk).  The figures of these results live in :mod:`hexadyn.viz.simulation`.

May import: ``kinematics``, ``model``, the kernels, the boundary helpers and ``errors``.
"""
