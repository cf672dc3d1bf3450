"""Files in and out: config files, summaries for ``summary.json``, the MuJoCo (MJCF) export.

``config`` reads a TOML config (units at the edges, every error naming file, line and key)
into the library's objects, and writes one back; ``mjcf`` writes the hexapod as a MuJoCo
model; ``tables`` writes per-sample tables (CSV, Parquet) chunk by chunk.

May import: ``design``, ``dynamics``, ``kinematics``, ``model``, the boundary helpers and
``errors``; never ``viz``, ``papers`` or ``cli``.
"""
