"""Modal results on disk: mode table (CSV), summary with mode shapes (JSON), lowest
frequency along a motion (CSV).  Units in every column name and JSON key; NaN (an unstable
mode) is written as JSON ``null``."""

from __future__ import annotations

import json
import math
from os import PathLike
from pathlib import Path

import numpy as np

from .._files import write_dataframe, write_text
from ..dynamics.modes import MOTION_NAMES, SHAPE_COLUMNS
from ..errors import ArgumentError

__all__ = ["modal_summary", "write_modal_outputs"]


def _clean(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def _list(arr) -> list:
    return [_clean(float(v)) if np.ndim(v) == 0 else _list(v) for v in np.asarray(arr, dtype=float)]


def modal_summary(result, trace=None) -> dict:
    """JSON-ready summary of a single-pose :class:`~hexadyn.ModalResult` (and optionally a
    :class:`~hexadyn.design.StiffnessTrace` along a motion)."""
    if not result.single:
        raise ArgumentError("result: modal_summary takes the modes of one pose")
    modes = []
    for j in range(6):
        modes.append({
            "mode": j + 1,
            "frequency_Hz": _clean(float(result.frequencies[j])),
            "damping_ratio": _clean(float(result.damping_ratios[j])),
            "label": result.labels[j],
            "shape": {name: float(result.shapes[i, j]) for i, name in enumerate(SHAPE_COLUMNS)},
        })
    out = {
        "pose": dict(zip(("x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"), (float(v) for v in result.pose))),
        "coordinates": "twist displacement at O', base axes: x, y, z [m], rotations about x, y, z [rad] ("
                       + ", ".join(MOTION_NAMES) + ")",
        "modes": modes,
        "mass_matrix_SI": _list(result.mass_matrix),
        "stiffness_matrix_SI": _list(result.stiffness_matrix),
        "damping_matrix_SI": _list(result.damping_matrix),
    }
    if trace is not None:
        out["along_motion"] = {k: _clean(v) for k, v in trace.minimum().items()}
        out["along_motion"]["length_scale_m"] = float(trace.length_scale)
    return out


def write_modal_outputs(directory: str | PathLike, result, trace=None) -> dict[str, Path]:
    """Write ``modes.csv``, ``modes.json`` and (with ``trace``) ``lowest_frequency.csv`` into
    ``directory`` (created if needed), atomically each; returns the paths by name."""
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    paths = {"modes_csv": out / "modes.csv", "modes_json": out / "modes.json"}
    write_dataframe(result.to_dataframe(), paths["modes_csv"])
    write_text(paths["modes_json"], json.dumps(modal_summary(result, trace), indent=2, allow_nan=False) + "\n")
    if trace is not None:
        paths["lowest_frequency_csv"] = out / "lowest_frequency.csv"
        write_dataframe(trace.to_dataframe(), paths["lowest_frequency_csv"])
    return paths
