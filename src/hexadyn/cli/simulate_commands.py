"""The simulate command: forward-dynamics and tracking-control runs (see docs/simulation.md)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Annotated

import typer

from .._progress import progress_bar
from ..errors import HexadynError
from .commands import CliError, ForceOption, OutOption, _check_out, _in_config, _load, _names, app, output_folder, written_line


@app.command("simulate")
def simulate_cmd(
    config: Annotated[Path, typer.Argument(metavar="CONFIG", help="Config file (TOML) with a [simulation] table.", show_default=False)],
    out: OutOption,
    force: ForceOption = False,
    plots: Annotated[bool, typer.Option("--plots/--no-plots", help="Write the PNG plots.")] = True,
):
    """Simulate CONFIG's [simulation]: a tracking run (PID + feed-forward following the
    [motion], kind = "tracking") or a forward-dynamics run (kind = "forward"); write
    simulation.csv, summary.json, config.toml and PNG plots to OUT.  See docs/cli.md."""
    import time as _time

    from .._version import __version__
    from .._files import write_dataframe, write_text

    _check_out(out, force)
    cfg = _load(config)
    s = cfg.simulation
    if s is None:
        raise CliError(f"{config}: simulation: missing; 'hexadyn simulate' needs a [simulation] table (see docs/config.md)")
    started = _time.perf_counter()
    with progress_bar(3 if plots else 2, f"simulating ({s.kind})") as advance:
        run = _sim_tracking if s.kind == "tracking" else _sim_forward
        result, frame, info, line = run(cfg, config, s)
        advance()
        info = {"hexadyn_version": __version__, "config": str(config), "hexapod": cfg.hexapod.name,
                "motion": cfg.describe_motion(), "gravity_m_per_s2": cfg.gravity.tolist(), **info}
        with output_folder(out, force) as tmp:
            write_dataframe(frame, tmp / "simulation.csv")
            write_text(tmp / "summary.json", json.dumps(info, indent=2) + "\n")
            write_text(tmp / "config.toml", Path(config).read_text(encoding="utf-8"))
            advance(description="plotting")
            if plots:
                from ..viz.legs import save_figure

                title = f"{cfg.hexapod.name}: {s.kind} run"
                if s.kind == "tracking":
                    from ..viz.simulation import plot_tracking

                    save_figure(plot_tracking(result, title=title).figure, tmp / "tracking.png")
                    result = result.simulation
                if len(result):
                    from ..viz.simulation import plot_forward_dynamics

                    save_figure(plot_forward_dynamics(result, title=title).figure,
                                tmp / ("motion.png" if s.kind == "tracking" else "forward.png"))
            advance()
            written = _names(tmp)
    typer.echo(line)
    typer.echo(written_line(out, written, started))


def _sim_error(config: Path, exc: Exception) -> CliError:
    from ..errors import SingularPoseError, UnreachablePoseError

    key = "motion" if isinstance(exc, (SingularPoseError, UnreachablePoseError)) and "initial_pose" not in str(exc) else "simulation"
    return _in_config(config, key, exc)


def _sim_effort(time, forces) -> dict:
    import numpy as np

    total = np.abs(forces).sum(axis=1)
    impulse = float(np.sum(0.5 * (total[1:] + total[:-1]) * np.diff(time))) if len(time) > 1 else 0.0
    return {"rms_force_N": float(np.sqrt(np.mean(forces ** 2))) if forces.size else 0.0,
            "peak_force_N": float(np.abs(forces).max()) if forces.size else 0.0,
            "impulse_N_s": impulse}


def _sim_tracking(cfg, config: Path, s):
    import numpy as np

    from ..dynamics.control import simulate_tracking
    from ..kinematics.motion import POSE_COLUMNS

    initial_pose = None if s.initial_offset is None else cfg.motion.pose[0] + np.asarray(s.initial_offset)
    try:
        res = simulate_tracking(cfg.hexapod, cfg.motion, loads=cfg.loads, gravity=cfg.gravity,
                                initial_pose=initial_pose, **s.tracking_options())
    except (HexadynError, ValueError) as exc:
        raise _sim_error(config, exc) from None
    frame = res.to_dataframe()
    for j, name in enumerate(POSE_COLUMNS):
        frame.insert(1 + j, f"desired_{name}", res.desired_pose[:, j])
    at = frame.columns.get_loc("length_1_m")
    for i in range(6):
        frame.insert(at + i, f"desired_length_{i + 1}_m", res.desired_lengths[:, i])
    for i in range(6):
        frame[f"saturated_{i + 1}"] = frame[f"saturated_{i + 1}"].astype(int)
    summary = res.summary()
    sat = max(leg["saturation_time_s"] for leg in summary["legs"])
    c, a = res.controller, res.actuator
    info = {
        "kind": "tracking",
        "status": res.status,
        "message": res.message,
        "samples": int(res.time.size),
        "controller": {"kp_N_per_m": c.kp.tolist(), "kd_N_s_per_m": c.kd.tolist(), "ki_N_per_m_s": c.ki.tolist(),
                       "feedforward": c.feedforward},
        "servo": {"force_limit_N": None if a.force_limit is None else a.force_limit.tolist(),
                  "speed_limit_m_per_s": None if a.speed_limit is None else a.speed_limit.tolist(),
                  "bandwidth_Hz": a.bandwidth},
        "length_noise_m": s.length_noise, "velocity_noise_m_per_s": s.velocity_noise, "seed": s.seed,
        "substeps": s.substeps,
        "disturbances": [{"name": d.load.name, "force_N": d.load.force[0].tolist(), "moment_N_m": d.load.moment[0].tolist(),
                          "point_m": d.load.point.tolist(), "frame": d.load.frame, "start_s": d.start,
                          "stop_s": None if not np.isfinite(d.stop) else d.stop} for d in s.disturbances],
        **summary,
        "control_effort": _sim_effort(res.time, res.leg_forces),
        "saturation_time_s": sat,
    }
    worst = max(summary["legs"], key=lambda leg: leg["peak_force_N"])
    line = (f"tracking ({c.feedforward} feed-forward) over {summary['duration_s']:.6g} s, {res.time.size} samples: "
            f"RMS leg-length error {summary['rms_length_error_m'] * 1e6:.4g} um, peak force {worst['peak_force_N']:.6g} N "
            f"(leg {worst['leg']}), saturated {sat:.6g} s; {res.status}"
            + ("" if res.status == "completed" else f": {res.message}"))
    return res, frame, info, line


def _sim_forward(cfg, config: Path, s):
    import numpy as np

    fd, source, pose0 = _run_forward(cfg, config, s)
    t0, t1 = s.t_span
    frame = fd.to_dataframe()
    axes, lerr, ok = _against_motion(cfg, fd, frame)
    info = {
        "kind": "forward",
        "status": fd.status.value,
        "message": fd.message,
        "event_time_s": fd.event_time,
        "event_leg": fd.event_leg,
        "samples": len(fd),
        "t_span_s": [t0, t1],
        "duration_s": float(fd.time[-1] - fd.time[0]) if len(fd) else 0.0,
        "leg_forces": source,
        "interpolation": s.interpolation if source != "constant" else None,
        "initial_pose": pose0.tolist(),
        "integrator": {"method": fd.method, "rtol": fd.rtol, "atol": fd.atol, "nfev": fd.nfev},
        "axes": axes,
        "legs": _forward_legs(fd, axes, lerr, ok),
        "rms_length_error_m": (float(np.sqrt(np.mean(lerr[ok] ** 2))) if axes is not None else None),
        "control_effort": _sim_effort(fd.time, fd.leg_forces),
        "saturation_time_s": None,
    }
    err_text = (f", RMS leg-length error {info['rms_length_error_m'] * 1e6:.4g} um against the motion"
                if axes is not None else "")
    line = f"forward dynamics ({source} leg forces, {fd.method}) over {t0:.6g}..{t1:.6g} s: {fd.status.value} ({fd.message}){err_text}"
    return fd, frame, info, line


def _run_forward(cfg, config: Path, s):
    """The forward-dynamics run of ``[simulation]``: (result, source of the leg forces, initial pose)."""
    import numpy as np

    from ..dynamics.forward import forward_dynamics
    from ..dynamics.inverse import inverse_dynamics

    m = cfg.motion
    t0, t1 = s.t_span
    if m is not None:
        start = np.array([np.interp(t0, m.time, m.pose[:, j]) for j in range(6)])
        rate = np.array([np.interp(t0, m.time, m.pose_rate[:, j]) for j in range(6)])
    else:
        start, rate = np.array(cfg.hexapod.neutral_pose, dtype=float), None
    pose0 = start + (np.asarray(s.initial_offset) if s.initial_offset is not None else 0.0)
    velocity = np.asarray(s.initial_velocity) if s.initial_velocity is not None else rate
    try:
        if isinstance(s.leg_forces, str):
            forces = inverse_dynamics(cfg.hexapod, m, loads=cfg.loads, gravity=cfg.gravity,
                                      max_condition=cfg.max_condition).leg_forces
            times, source = m.time, "inverse_dynamics"
        else:
            forces, times = s.leg_forces, s.force_times
            source = "file" if times is not None else "constant"
        t_eval = None
        if s.sample_rate is None and m is not None:
            t_eval = m.time[(m.time >= t0) & (m.time <= t1)]
            if t_eval.size < 2:
                t_eval = None
        fd = forward_dynamics(cfg.hexapod, forces, initial_pose=pose0, t_span=(t0, t1), initial_velocity=velocity,
                              force_times=times, interpolation=s.interpolation, loads=cfg.loads, gravity=cfg.gravity,
                              t_eval=t_eval, sample_rate=s.sample_rate or 1000.0, method=s.method, rtol=s.rtol,
                              atol=s.atol, max_step=s.max_step, max_condition=cfg.max_condition)
    except (HexadynError, ValueError) as exc:
        raise _sim_error(config, exc) from None
    return fd, source, pose0


def _against_motion(cfg, fd, frame):
    """With a ``[motion]``: the desired pose and leg lengths and the errors, as columns of
    ``frame`` (inserted in place); returns (per-axis error stats or None, leg-length errors
    (N, 6) or None, mask of the samples inside the motion's span or None)."""
    import numpy as np

    from ..kinematics.inverse import leg_kinematics
    from ..kinematics.motion import AXES, POSE_COLUMNS

    m = cfg.motion
    if m is None or not len(fd):
        return None, None, None
    inside = (fd.time >= m.time[0] - 1e-12) & (fd.time <= m.time[-1] + 1e-12)
    desired = np.column_stack([np.interp(fd.time, m.time, m.pose[:, j]) for j in range(6)])
    desired[~inside] = np.nan
    lengths = np.full((len(fd), 6), np.nan)
    if inside.any():
        lengths[inside] = leg_kinematics(cfg.hexapod, desired[inside]).lengths
    err = fd.pose - desired
    err[:, 3:] = (err[:, 3:] + np.pi) % (2 * np.pi) - np.pi
    lerr = fd.leg_lengths - lengths
    for j, name in enumerate(POSE_COLUMNS):
        frame.insert(1 + j, f"desired_{name}", desired[:, j])
    at = frame.columns.get_loc("vx_m_per_s")
    for j, name in enumerate(POSE_COLUMNS):
        frame.insert(at + j, f"error_{name}", err[:, j])
    at = frame.columns.get_loc("length_1_m")
    for i in range(6):
        frame.insert(at + i, f"desired_length_{i + 1}_m", lengths[:, i])
    at = frame.columns.get_loc("length_6_m") + 1
    for i in range(6):
        frame.insert(at + i, f"length_error_{i + 1}_m", lerr[:, i])
    axes = {}
    for j, a in enumerate(AXES):
        unit = "m" if j < 3 else "rad"
        e = err[inside, j]
        axes[a] = {f"rms_error_{unit}": float(np.sqrt(np.mean(e ** 2))), f"max_error_{unit}": float(np.abs(e).max())}
    return axes, lerr, inside


def _forward_legs(fd, axes, lerr, ok) -> list[dict]:
    """Per-leg statistics of a forward-dynamics run (length errors with a ``[motion]``)."""
    import numpy as np

    legs = []
    for i in range(6):
        leg = {"leg": i + 1}
        if axes is not None:
            e = lerr[ok, i]
            leg.update({"rms_length_error_m": float(np.sqrt(np.mean(e ** 2))), "max_length_error_m": float(np.abs(e).max())})
        F = fd.leg_forces[:, i]
        leg.update({"min_length_m": float(fd.leg_lengths[:, i].min()) if len(fd) else None,
                    "max_length_m": float(fd.leg_lengths[:, i].max()) if len(fd) else None,
                    "rms_force_N": float(np.sqrt(np.mean(F ** 2))) if len(fd) else 0.0,
                    "peak_force_N": float(np.abs(F).max()) if len(fd) else 0.0})
        legs.append(leg)
    return legs
