"""Summaries and xarray forms of the dynamics results (see :mod:`hexadyn.model._display`)."""

from __future__ import annotations

import numpy as np

from ..model._display import peak_text, pose_coords, span_text

LEG = ("time", "leg")
POSE = ("time", "axis")
POSE_UNITS = "m (x, y, z), rad (roll, pitch, yaw); see axis_unit"
WRENCH = ["fx", "fy", "fz", "mx", "my", "mz"]
WRENCH_UNITS = ["N", "N", "N", "N m", "N m", "N m"]


def _time_text(t) -> str:
    return f"{t[0]:.4g}..{t[-1]:.4g} s" if len(t) else "empty"


def _legs(lengths, speeds, forces) -> dict[str, list[str]]:
    return {"length [mm]": [span_text(lengths[:, i], "", 1e3) for i in range(6)],
            "peak speed [mm/s]": [f"{np.nanmax(np.abs(speeds[:, i])) * 1e3:.4g}" if len(speeds) else "" for i in range(6)],
            "peak force [N]": [f"{np.nanmax(np.abs(forces[:, i])):.4g}" if len(forces) else "" for i in range(6)]}


def inverse_summary(r) -> list[tuple[str, str]]:
    # the samples' extremes (a continuous motion's own peaks: hexadyn.dynamics.summary.LegSummary)
    rows = [("N", str(len(r))), ("time", _time_text(r.time)), ("sample peak force", peak_text(r.leg_forces, "N")),
            ("lengths", span_text(r.leg_lengths, "mm", 1e3)),
            ("sample peak speed", peak_text(r.leg_velocities, "mm/s", 1e3))]
    if len(r):
        cond = r.condition_number
        rows.append(("worst condition", f"{np.nanmax(cond):.4g} (t = {r.time[int(np.nanargmax(cond))]:.4g} s)"))
    rows.append(("singular samples", str(int(np.count_nonzero(r.singular)))))
    rows.append(("leg masses", "massless" if r.leg_terms is None else "with mass"))
    rows.append(("actuator", "none" if r.actuator is None else "models"))
    return rows


def inverse_legs(r):
    return _legs(r.leg_lengths, r.leg_velocities, r.leg_forces)


def inverse_xarray(r):
    variables = {
        "pose": (POSE, r.pose, POSE_UNITS, "platform pose"),
        "pose_rate": (POSE, r.pose_rate, "m/s, rad/s (per axis_unit, per second)", "pose rate"),
        "pose_accel": (POSE, r.pose_accel, "m/s^2, rad/s^2 (per axis_unit, per second squared)", "pose acceleration"),
        "leg_length": (LEG, r.leg_lengths, "m", "leg length L_i"),
        "leg_stretch": (LEG, r.leg_stretch, "m", "leg length minus neutral length"),
        "leg_velocity": (LEG, r.leg_velocities, "m/s", "leg extension rate"),
        "leg_acceleration": (LEG, r.leg_accelerations, "m/s^2", "leg extension acceleration"),
        "leg_force": (LEG, r.leg_forces, "N", "actuator force along the leg, positive pushes the platform away"),
        "leg_force_part": (("part", "time", "leg"), r.leg_force_parts, "N", "leg force split into inertial, gravity, external"),
        "platform_wrench": (("time", "wrench"), r.platform_wrench, "N (fx, fy, fz), N m (mx, my, mz) about O', base frame",
                            "wrench the legs apply to the platform"),
        "condition_number": (("time",), r.condition_number, "1", "2-norm condition number of the twist Jacobian"),
        "singular": (("time",), r.singular, "1", "sample flagged singular (forces NaN)"),
    }
    coords = pose_coords("time", r.time)
    coords["part"] = ["inertial", "gravity", "external"]
    coords["wrench"] = WRENCH
    coords["wrench_unit"] = ("wrench", WRENCH_UNITS)
    attrs = {"gravity_m_per_s2": list(map(float, r.gravity)), "max_condition": float(r.max_condition)}
    return variables, coords, attrs


def forward_summary(r) -> list[tuple[str, str]]:
    rows = [("N", str(len(r))), ("time", _time_text(r.time)), ("status", r.status.value), ("message", r.message)]
    if r.event_time is not None:
        rows.append(("event", f"t = {r.event_time:.6g} s" + (f", leg {r.event_leg}" if r.event_leg else "")))
    if len(r):
        rows.append(("peak force", peak_text(r.leg_forces, "N")))
        rows.append(("lengths", span_text(r.leg_lengths, "mm", 1e3)))
    rows.append(("integrator", f"{r.method}, rtol {r.rtol:g}, atol {r.atol:g}, {r.nfev} evaluations"))
    return rows


def forward_legs(r):
    return _legs(r.leg_lengths, r.leg_velocities, r.leg_forces) if len(r) else None


def forward_xarray(r):
    variables = {
        "pose": (POSE, r.pose, POSE_UNITS, "platform pose (angles unwrapped along time)"),
        "twist": (("time", "twist_axis"), r.twist, "m/s (vx, vy, vz), rad/s (wx, wy, wz), base components",
                  "velocity of O' and angular velocity"),
        "quaternion": (("time", "component"), r.quaternion, "1", "orientation quaternion (w, x, y, z)"),
        "leg_length": (LEG, r.leg_lengths, "m", "leg length"),
        "leg_velocity": (LEG, r.leg_velocities, "m/s", "leg extension rate"),
        "leg_force": (LEG, r.leg_forces, "N", "leg force applied"),
    }
    coords = pose_coords("time", r.time)
    coords["twist_axis"] = ["vx", "vy", "vz", "wx", "wy", "wz"]
    coords["component"] = ["w", "x", "y", "z"]
    attrs = {"status": r.status.value, "message": r.message, "method": r.method, "rtol": r.rtol, "atol": r.atol,
             "nfev": int(r.nfev), "event_time_s": r.event_time, "event_leg": r.event_leg}
    return variables, coords, attrs


def tracking_summary(r) -> list[tuple[str, str]]:
    rows = [("N", str(r.time.shape[0])), ("time", _time_text(r.time)),
            ("feed-forward", r.controller.feedforward),
            ("RMS length error", f"{np.sqrt(np.mean(r.length_error ** 2)) * 1e6:.4g} um"),
            ("peak length error", peak_text(r.length_error, "um", 1e6)),
            ("peak force", peak_text(r.leg_forces, "N")),
            ("saturated samples", str(int(np.count_nonzero(np.any(r.saturated, axis=1)))))]
    return rows


def tracking_legs(r):
    return {"peak length error [um]": [f"{np.abs(r.length_error[:, i]).max() * 1e6:.4g}" for i in range(6)],
            "peak force [N]": [f"{np.abs(r.leg_forces[:, i]).max():.4g}" for i in range(6)]}


def tracking_xarray(r):
    variables = {
        "pose": (POSE, r.pose, POSE_UNITS, "actual platform pose"),
        "desired_pose": (POSE, r.desired_pose, POSE_UNITS, "desired platform pose"),
        "pose_error": (POSE, r.pose_error, POSE_UNITS, "actual minus desired pose (angles wrapped)"),
        "leg_length": (LEG, r.leg_lengths, "m", "actual leg length"),
        "desired_length": (LEG, r.desired_lengths, "m", "desired leg length"),
        "length_error": (LEG, r.length_error, "m", "actual minus desired leg length"),
        "leg_force": (LEG, r.leg_forces, "N", "actuator force at the sample instants"),
        "command": (LEG, r.command, "N", "saturated command held over the following period"),
        "feedforward": (LEG, r.feedforward, "N", "feed-forward force"),
        "saturated": (LEG, r.saturated, "1", "the command was clipped"),
    }
    return variables, pose_coords("time", r.time), {"feedforward": r.controller.feedforward}
