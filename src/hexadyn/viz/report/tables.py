"""The report's HTML tables and lists: per-leg summary, model parameters, assumptions.

:func:`summary_table` gives per leg the stroke, peak speed, peak and RMS force, the actuator
model's peaks and the margins against limits (red over the limit, amber within 10 % of it; a
limit on the six legs' total, such as a pump's flow, as a total below the table), for a
continuous motion those of the motion in continuous time; :func:`parameters_html` lists
joints, neutral pose, bodies, legs, the actuator (friction, drive, ratings), gravity and loads;
:func:`_auto_assumptions` the assumptions, read from the model object itself (never a fixed
list).  Values are shown in mm, mm/s, N, s, deg (SI inside).
"""

from __future__ import annotations

import html
from collections.abc import Sequence

import numpy as np

from ...errors import ArgumentError
from .series import LegSeries, frame_indices

__all__ = ["summary_table", "parameters_html"]

_SUMMARY_HEAD = ["Leg", "Min length [mm]", "Max length [mm]", "Stroke used [mm]", "Length margin [mm]",
                 "Peak speed [mm/s]", "Speed margin [mm/s]", "Peak force [N]", "at t [s]", "RMS force [N]",
                 "Force margin [N]"]


def _per_leg(value, name: str) -> np.ndarray | None:
    """A limit as one positive value per leg, shape (6,); None stays None."""
    if value is None:
        return None
    arr = np.asarray(value, dtype=np.float64)
    if arr.ndim == 0:
        arr = np.full(6, float(arr))
    if arr.shape != (6,) or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise ArgumentError(f"{name}: expected a positive number or 6 of them (one per leg), got {value!r}")
    return arr


def _cell(text: str, margin: float | None = None, limit: float | None = None, near: float = 0.1) -> str:
    """A table cell, marked "over" for a negative margin, "near" within ``near`` of the limit."""
    cls = ""
    if margin is not None and np.isfinite(margin):
        if margin < 0:
            cls = ' class="over" title="over the limit"'
        elif limit is not None and margin < near * limit:
            cls = ' class="near" title="within 10 % of the limit"'
    return f"<td{cls}>{html.escape(text)}</td>"


def _leg_cells(i: int, leg: dict, L: np.ndarray, lim, fl, sl) -> list[str]:
    """Summary cells of leg ``i`` (0-based): lengths, stroke, speed and force, with margins."""
    cells = [f"<th>{i + 1}</th>"]
    cells.append(_cell(f"{leg['min_length_m'] * 1e3:.2f}"))
    cells.append(_cell(f"{leg['max_length_m'] * 1e3:.2f}"))
    cells.append(_cell(f"{leg['stroke_used_m'] * 1e3:.2f}"))
    if lim is None:
        cells.append(_cell("no limits"))
    else:
        lo, hi = lim[i]
        margin = float(min(leg["min_length_m"] - lo, hi - leg["max_length_m"]))
        cells.append(_cell(f"{margin * 1e3:.2f}", margin, float(hi - lo)))
    cells.append(_cell(f"{leg['peak_speed_m_per_s'] * 1e3:.2f}"))
    if sl is None:
        cells.append(_cell("no limit"))
    else:
        m = float(sl[i] - leg["peak_speed_m_per_s"])
        cells.append(_cell(f"{m * 1e3:.2f}", m, float(sl[i])))
    cells.append(_cell(f"{leg['peak_force_N']:.3f}",
                       None if fl is None else float(fl[i] - leg["peak_force_N"]), None if fl is None else float(fl[i])))
    cells.append(_cell(f"{leg['peak_force_time_s']:.4g}"))
    cells.append(_cell(f"{leg['rms_force_N']:.3f}"))
    if fl is None:
        cells.append(_cell("no limit"))
    else:
        m = float(fl[i] - leg["peak_force_N"])
        cells.append(_cell(f"{m:.3f}", m, float(fl[i])))
    return cells


def _series_peaks(s_: LegSeries, actuators) -> tuple[np.ndarray, bool]:
    """Per-leg peak absolute value of a series, SI (6,), and whether it comes from the summary.

    A series of the actuator model (``s_.source`` set) takes its peaks from the actuator
    summary ``actuators`` (:class:`~hexadyn.dynamics.actuation.ActuatorSummary`, folded by
    the continuous-time :class:`~hexadyn.dynamics.summary.LegSummary`); any other, from its
    samples.
    """
    if s_.source is not None and actuators is not None:
        from ...dynamics.actuation import ActuatorSummary

        for name, attr, factor, _ in ActuatorSummary._SERIES:
            key = f"peak_{name}"
            if attr == s_.source and key in actuators["legs"][0]:
                return np.array([leg[key] for leg in actuators["legs"]]) / factor, True
    return np.nanmax(np.abs(s_.values), axis=0), False


def _extra_cells(i: int, extra: Sequence[LegSeries], peaks: Sequence[np.ndarray]) -> list[str]:
    """Summary cells of leg ``i`` for the extra series: peak and margin of each."""
    cells = []
    for s_, peak_ in zip(extra, peaks):
        peak = float(peak_[i])
        sl_ = _per_leg(s_.limit, f"{s_.key} limit")
        cells.append(_cell(f"{peak * s_.scale:.4g}"))
        if sl_ is None:
            cells.append(_cell("total limit: see below" if s_.total_limit is not None else "no limit"))
        else:
            m = float(sl_[i] - peak)
            cells.append(_cell(f"{m * s_.scale:.4g}", m, float(sl_[i])))
    return cells


def summary_table(hexapod, result, *, force_limit=None, speed_limit=None, extra: Sequence[LegSeries] = ()) -> str:
    """Per-leg summary as an HTML table: stroke, peak speed, peak and RMS force, margins.

    Margins are limit minus the value used (length: the smaller distance to either length
    limit); a negative margin (over the limit) is marked red, one within 10 % of the limit
    amber.  For a continuous motion every value is the motion's in continuous time
    (:class:`~hexadyn.dynamics.summary.LegSummary`), the actuator model's series included;
    an ``extra`` series known at its samples only is labelled so.
    """
    from ...dynamics.summary import LegSummary

    s = LegSummary()
    s.add(result)
    cond = s.as_dict()
    d = cond["legs"]
    continuous = bool(cond.get("continuous_time"))
    fl = _per_leg(force_limit, "force_limit")
    sl = _per_leg(speed_limit, "speed_limit")
    L = np.asarray(result.leg_lengths)
    found = [_series_peaks(s_, cond.get("actuators")) for s_ in extra]
    peaks = [p for p, _ in found]
    sampled = [s_ for s_, (_, from_summary) in zip(extra, found) if continuous and not from_summary]
    head = list(_SUMMARY_HEAD)
    for s_ in extra:
        where = " at the samples" if any(s_ is x for x in sampled) else ""
        head += [f"Peak {s_.label.lower()}{where} [{s_.unit}]", f"{s_.label} margin{where} [{s_.unit}]"]
    rows = ["<tr>" + "".join(_leg_cells(i, leg, L, hexapod.leg_limits, fl, sl) + _extra_cells(i, extra, peaks)) + "</tr>"
            for i, leg in enumerate(d)]
    return (
        '<table class="summary"><thead><tr>' + "".join(f"<th>{html.escape(h)}</th>" for h in head)
        + "</tr></thead><tbody>" + "\n".join(rows) + "</tbody></table>"
        + f'<p class="note">{d and len(result.time)} samples, t = {cond["time_span_s"][0]:.6g} .. '
        f'{cond["time_span_s"][1]:.6g} s; worst condition number of the leg Jacobian '
        f'{cond["worst_condition_number"]:.4g} (t = {cond["worst_condition_time_s"]:.4g} s)'
        + ("; extremes, peaks and RMS values are the motion's in continuous time (refined between samples)"
           + (", the actuator model's included" if any(f for _, f in found) else "")
           + ("; " + ", ".join(html.escape(s_.label.lower()) for s_ in sampled) + ": at the samples only"
              if sampled else "")
           if continuous else "; values at the samples") + ".</p>"
        + "".join(_total_note(s_, result.time, s.actuators if from_summary else None)
                  for s_, (_, from_summary) in zip(extra, found) if s_.total_limit is not None)
    )


def _total_note(s_: LegSeries, time, actuators=None) -> str:
    """The six legs' total of a series against its total limit: peak, when, margin.

    With ``actuators`` (the :class:`~hexadyn.dynamics.actuation.ActuatorSummary` that holds
    the series' total, refined in continuous time) its peak and time; else the samples'.
    """
    if actuators is not None and s_.source in actuators.totals and actuators.has.get(s_.source):
        peak, t = float(actuators.totals[s_.source]), actuators.total_times[s_.source]
        where = ""
    else:
        total = np.nansum(s_.values, axis=1)
        k = int(np.nanargmax(np.abs(total)))
        peak, t = float(abs(total[k])), float(time[k])
        where = " at the samples"
    margin = float(s_.total_limit - peak)
    cls = ' class="over"' if margin < 0 else ""
    return (f'<p class="note"{cls}>Total {html.escape(s_.label.lower())} of the six legs: peak{where} '
            f"{peak * s_.scale:.4g} {html.escape(s_.unit)} (t = {float(t):.4g} s), limit "
            f"{s_.total_limit * s_.scale:.4g} {html.escape(s_.unit)} (a total), margin "
            f"{margin * s_.scale:.4g} {html.escape(s_.unit)}.</p>")


def _vec_mm(v) -> str:
    """A vector in m shown in mm: ``(x, y, z)``."""
    return "(" + ", ".join(f"{x * 1e3:.2f}" for x in v) + ")"


def _joints_table(hexapod, fl, sl) -> list[str]:
    """Rows of the joints table: B_i, A_i, neutral length and the limits of each leg.

    The force limit is ``fl`` (on the leg force) if given, else the actuator's force rating
    (on the actuator force, friction included), else none.
    """
    limits = getattr(hexapod.actuator, "limits", None)
    if fl is None and limits is not None and limits.force is not None:
        fl_text = [f"{limits.force:.6g} (actuator force rating)"] * 6
    else:
        fl_text = ["none" if fl is None else f"{fl[i]:.6g}" for i in range(6)]
    out = ['<table class="params"><thead><tr><th>Leg</th><th>Base joint B<sub>i</sub> [mm] (frame O)</th>'
           "<th>Platform joint A<sub>i</sub> [mm] (frame O')</th><th>Neutral length [mm]</th>"
           "<th>Length limits [mm]</th><th>Force limit [N]</th><th>Speed limit [mm/s]</th></tr></thead><tbody>"]
    for i in range(6):
        lim = "none" if hexapod.leg_limits is None else f"{hexapod.leg_limits[i, 0] * 1e3:.2f} .. {hexapod.leg_limits[i, 1] * 1e3:.2f}"
        out.append(f"<tr><th>{i + 1}</th><td>{_vec_mm(hexapod.base_joints[i])}</td><td>{_vec_mm(hexapod.platform_joints[i])}</td>"
                   f"<td>{hexapod.neutral_leg_lengths[i] * 1e3:.3f}</td><td>{lim}</td>"
                   f"<td>{fl_text[i]}</td><td>{'none' if sl is None else f'{sl[i] * 1e3:.6g}'}</td></tr>")
    out.append("</tbody></table>")
    return out


def _bodies_table(hexapod) -> list[str]:
    """Rows of the bodies table: platform, each payload and their total (mass, COM, inertia)."""
    out = ['<table class="params"><thead><tr><th>Body</th><th>Mass [kg]</th><th>COM [mm] (frame O\')</th>'
           "<th>Inertia about COM [kg m\u00b2] (platform axes)</th></tr></thead><tbody>"]
    for label, body in [("platform" + (f" ({body_name})" if (body_name := hexapod.platform.name) else ""), hexapod.platform)] + [
            (f"payload {k + 1}" + (f" ({p.name})" if p.name else ""), p) for k, p in enumerate(hexapod.payloads)] + (
            [("moving body (total)", hexapod.moving_body)] if hexapod.payloads else []):
        inertia = "; ".join(" ".join(f"{v:.6g}" for v in row) for row in body.inertia)
        out.append(f"<tr><td>{html.escape(label)}</td><td>{body.mass:.6g}</td><td>{_vec_mm(body.com)}</td>"
                   f"<td>[{inertia}]</td></tr>")
    out.append("</tbody></table>")
    return out


def _legs_html(hexapod) -> list[str]:
    """The legs' masses and inertias (a table), or that they are massless."""
    if hexapod.legs is None:
        return ["<p>Legs: massless (as in the paper).</p>"]
    lm = hexapod.legs
    out = ['<table class="params"><thead><tr><th>Leg</th><th>Cylinder mass [kg]</th><th>Cylinder COM from B<sub>i</sub> [mm]</th>'
           "<th>Cylinder inertia [kg m\u00b2]</th><th>Piston mass [kg]</th><th>Piston COM from A<sub>i</sub> [mm]</th>"
           "<th>Piston inertia [kg m\u00b2]</th></tr></thead><tbody>"]
    for i in range(6):
        out.append(f"<tr><th>{i + 1}</th><td>{lm.cylinder_mass[i]:.6g}</td><td>{lm.cylinder_com[i] * 1e3:.6g}</td>"
                   f"<td>{lm.cylinder_inertia[i]:.6g}</td><td>{lm.piston_mass[i]:.6g}</td>"
                   f"<td>{lm.piston_com[i] * 1e3:.6g}</td><td>{lm.piston_inertia[i]:.6g}</td></tr>")
    out.append("</tbody></table>")
    return out


def _values(arr, factor=1.0) -> str:
    """A per-leg parameter: one value if all legs share it, else the six."""
    arr = np.asarray(arr, dtype=float) * factor
    return f"{arr[0]:.6g}" if np.all(arr == arr[0]) else "(" + ", ".join(f"{x:.6g}" for x in arr) + ")"


def friction_text(friction) -> str:
    """What the friction model is, read from the object ('viscous 40 N s/m, ...'), or 'none'."""
    if friction is None or (not np.any(friction.viscous) and not np.any(friction.coulomb)):
        return "none"
    parts = []
    if np.any(friction.viscous):
        parts.append(f"viscous {_values(friction.viscous)} N s/m")
    if np.any(friction.coulomb):
        parts.append(f"Coulomb {_values(friction.coulomb)} N (smoothed, tanh(v / v_s), "
                     f"v_s = {_values(friction.smoothing_speed, 1e3)} mm/s)")
    return ", ".join(parts)


def drive_text(actuator) -> str:
    """The drive of ``actuator`` with its parameters, or 'none (leg forces only)'."""
    if actuator is None or (actuator.hydraulic is None and actuator.electric is None):
        return "none (leg forces only)"
    if actuator.hydraulic is not None:
        h = actuator.hydraulic
        return (f"hydraulic cylinder: bore {_values(h.bore, 1e3)} mm, rod {_values(h.rod, 1e3)} mm, "
                f"back pressure {_values(h.back_pressure, 1e-5)} bar")
    e = actuator.electric
    return (f"electric screw: lead {_values(e.lead, 1e3)} mm/rev, gear ratio {_values(e.gear_ratio)}, screw "
            f"efficiency {_values(e.efficiency)}, motor inertia {_values(e.motor_inertia)} kg m\u00b2, screw inertia "
            f"{_values(e.screw_inertia)} kg m\u00b2, motor efficiency {_values(e.motor_efficiency)}")


def ratings_text(limits) -> str:
    """Every rating that is set, and where it applies (the flow rating is the six legs' total)."""
    if limits is None:
        return "none"
    parts = []
    if limits.stroke is not None:
        rows = np.asarray(limits.stroke)
        parts.append(f"stroke (leg length) {_values(rows[:, 0], 1e3)} .. {_values(rows[:, 1], 1e3)} mm")
    for name, label, factor, unit, where in (
            ("force", "force", 1.0, "N", "per leg, on the actuator force"),
            ("speed", "speed", 1e3, "mm/s", "per leg"),
            ("pressure", "pressure", 1e-5, "bar", "per leg, driving side"),
            ("flow", "flow", 6e4, "L/min", "total of the six legs"),
            ("torque", "motor torque", 1.0, "N m", "per leg"),
            ("motor_speed", "motor speed", 60 / (2 * np.pi), "rpm", "per leg")):
        value = getattr(limits, name)
        if value is not None:
            parts.append(f"{label} {value * factor:.6g} {unit} ({where})")
    return "; ".join(parts) if parts else "none"


def _actuator_html(actuator) -> list[str]:
    """The actuator: friction, drive and ratings, each as the model has it."""
    if actuator is None:
        return ["<p>Actuator: none modelled (the leg forces are what the actuators must deliver; no friction, "
                "no drive, no ratings).</p>"]
    name = f" ({html.escape(actuator.name)})" if actuator.name else ""
    return [f"<p>Actuator{name}:</p><ul>",
            f"<li>Friction: {html.escape(friction_text(actuator.friction))}.</li>",
            f"<li>Drive: {html.escape(drive_text(actuator))}.</li>",
            f"<li>Ratings: {html.escape(ratings_text(actuator.limits))}.</li>",
            "</ul>"]


def _loads_html(loads) -> list[str]:
    """The external loads as a list (constant ones with their force and moment)."""
    if not loads:
        return ["<p>External loads: none.</p>"]
    out = ["<ul>"]
    for k, ld in enumerate(loads):
        what = ("time series" if ld.samples > 1 else
                f"force ({', '.join(f'{v:.6g}' for v in ld.force[0])}) N, moment ({', '.join(f'{v:.6g}' for v in ld.moment[0])}) N m")
        out.append(f"<li>Load {k + 1}{' (' + html.escape(ld.name) + ')' if ld.name else ''}: {what} at "
                   f"{_vec_mm(ld.point)} mm (platform frame), components in the {ld.frame} frame</li>")
    out.append("</ul>")
    return out


def parameters_html(hexapod, *, gravity=None, loads=(), max_condition=None, force_limit=None, speed_limit=None) -> str:
    """The model's parameters as HTML: joints, neutral pose, bodies, legs, gravity, loads."""
    from ...dynamics.inverse import STANDARD_GRAVITY, gravity_vector

    g = gravity_vector(STANDARD_GRAVITY if gravity is None else gravity)
    q = hexapod.neutral_pose
    out = [f"<p>Hexapod <b>{html.escape(hexapod.name)}</b>; neutral pose x = {q[0] * 1e3:.6g} mm, "
           f"y = {q[1] * 1e3:.6g} mm, z = {q[2] * 1e3:.6g} mm, roll = {np.rad2deg(q[3]):.6g} deg, "
           f"pitch = {np.rad2deg(q[4]):.6g} deg, yaw = {np.rad2deg(q[5]):.6g} deg.</p>"]
    out += _joints_table(hexapod, _per_leg(force_limit, "force_limit"), _per_leg(speed_limit, "speed_limit"))
    out += _bodies_table(hexapod)
    out += _legs_html(hexapod)
    out += _actuator_html(hexapod.actuator)
    out.append(f"<p>Gravity ({', '.join(f'{v:.6g}' for v in g)}) m/s\u00b2 (base frame)"
               + (f"; singular above condition number {max_condition:.3g}" if max_condition is not None else "") + ".</p>")
    out += _loads_html(loads)
    return "\n".join(out)


def _auto_assumptions(hexapod, gravity, sections, max_frames) -> list[str]:
    """The assumptions every report states: model, gravity, limits, sign, sampling per section."""
    from ...dynamics.inverse import STANDARD_GRAVITY, gravity_vector

    g = gravity_vector(STANDARD_GRAVITY if gravity is None else gravity)
    act = hexapod.actuator
    friction = friction_text(getattr(act, "friction", None))
    out = [
        "Rigid bodies and ideal joints: universal (or spherical) joints at the base, spherical joints at the "
        "platform, prismatic actuators along the leg axes; no joint compliance.",
        "No friction in the prismatic joints." if friction == "none" else
        f"Friction in the prismatic joints: {friction}; the actuator force is the leg force plus friction.",
        f"Drive: {drive_text(act)}." + ("" if act is None or act.hydraulic is None else
                                         " Hydraulic power is what the supply delivers: the filling chamber's "
                                         "pressure times the flow into it (docs/theory.md)."),
        f"Actuator ratings: {ratings_text(getattr(act, 'limits', None))}.",
        "Legs massless (as in the paper)." if hexapod.legs is None else
        "Leg masses as listed; leg inertia about its own axis neglected.",
        ("No payloads." if not hexapod.payloads else
         f"{len(hexapod.payloads)} payload(s) rigidly fixed to the platform, as listed."),
        f"Gravity |g| = {np.linalg.norm(g):.6g} m/s\u00b2 along ({', '.join(f'{v:.3g}' for v in g / max(np.linalg.norm(g), 1e-300))}).",
        "No leg length limits given." if hexapod.leg_limits is None else "Leg length limits as listed.",
        "Leg forces are positive when the leg pushes the platform away from the base (compression).",
    ]
    for s in sections:
        n = len(s.result.time)
        k = frame_indices(n, max_frames).size
        out.append(f"{s.title}: {s.description + '; ' if s.description else ''}{n} samples plotted in full "
                   f"(float32 display precision); the 3D animation shows {k} of them.")
    return out
