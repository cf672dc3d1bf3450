"""Summaries and xarray forms of the kinematics results (see :mod:`hexadyn.model._display`)."""

from __future__ import annotations

import numpy as np

from ..model._display import peak_text, pose_coords, shape_text, span_text

LEG = ("sample", "leg")
POSE = ("sample", "axis")


def leg_kinematics_summary(k) -> list[tuple[str, str]]:
    return [("N", str(k.lengths.shape[0])), ("lengths", span_text(k.lengths, "mm", 1e3)),
            ("stretch", span_text(k.stretch, "mm", 1e3)), ("peak speed", peak_text(k.velocities, "mm/s", 1e3)),
            ("peak acceleration", peak_text(k.accelerations, "m/s^2")), ("jacobian", shape_text(k.jacobian))]


def leg_kinematics_legs(k) -> dict[str, list[str]]:
    return {"length [mm]": [span_text(k.lengths[:, i], "", 1e3) for i in range(6)],
            "peak speed [mm/s]": [f"{np.abs(k.velocities[:, i]).max() * 1e3:.4g}" for i in range(6)]}


def leg_kinematics_xarray(k):
    n = k.lengths.shape[0]
    variables = {
        "pose": (POSE, k.pose, "m (x, y, z), rad (roll, pitch, yaw); see axis_unit", "platform pose"),
        "leg_length": (LEG, k.lengths, "m", "leg length L_i"),
        "leg_stretch": (LEG, k.stretch, "m", "leg length minus neutral length"),
        "leg_velocity": (LEG, k.velocities, "m/s", "leg extension rate"),
        "leg_acceleration": (LEG, k.accelerations, "m/s^2", "leg extension acceleration"),
        "condition_number": (("sample",), k.condition_number, "1", "2-norm condition number of the twist Jacobian"),
    }
    return variables, pose_coords("sample", np.arange(n)), {}


def fk_summary(r) -> list[tuple[str, str]]:
    counts = r.counts()
    rows = [("N", str(len(r))), ("status", ", ".join(f"{k} {v}" for k, v in counts.items()))]
    pose = np.atleast_2d(r.pose)
    rows.append(("position", ", ".join(f"{a} {span_text(pose[:, j], 'mm', 1e3)}" for j, a in enumerate("xyz"))))
    rows.append(("orientation", ", ".join(f"{a} {span_text(pose[:, j + 3], 'deg', float(np.degrees(1.0)))}"
                                           for j, a in enumerate(("roll", "pitch", "yaw")))))
    rows.append(("max residual", f"{np.nanmax(np.atleast_1d(r.residual)):.3g} m"))
    rows.append(("max iterations", str(int(np.max(np.atleast_1d(r.iterations))))))
    return rows


def fk_xarray(r, statuses):
    """``statuses``: the FKStatus enum (passed in, so this module imports no result module)."""
    pose = np.atleast_2d(r.pose)
    n = pose.shape[0]
    status = np.atleast_1d(r.status).astype(np.int8)
    variables = {
        "pose": (POSE, pose, "m (x, y, z), rad (roll, pitch, yaw); see axis_unit", "solved platform pose"),
        "leg_length": (LEG, np.atleast_2d(r.leg_lengths), "m", "leg lengths solved for"),
        "status": (("sample",), status, "1", "FKStatus code: " + ", ".join(f"{s.value} {s.name.lower()}" for s in statuses)),
        "iterations": (("sample",), np.atleast_1d(r.iterations), "1", "Newton iterations"),
        "residual": (("sample",), np.atleast_1d(r.residual), "m", "largest leg-length error at the returned pose"),
        "condition_estimate": (("sample",), np.atleast_1d(r.condition_estimate), "1", "1-norm condition estimate"),
    }
    return variables, pose_coords("sample", np.arange(n)), {}
