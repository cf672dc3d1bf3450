"""Summaries and xarray forms of the design results (see :mod:`hexadyn.model._display`)."""

from __future__ import annotations

import numpy as np

from ..model._display import shape_text


def workspace_summary(w) -> list[tuple[str, str]]:
    return [("volume", f"{w.volume * 1e6:.6g} cm^3 +- {w.standard_error * 1e6:.2g}"),
            ("samples", str(w.samples)), ("points", shape_text(w.points)),
            ("box", " .. ".join("(" + ", ".join(f"{v * 1e3:.4g}" for v in corner) + ")" for corner in w.box) + " mm"),
            ("orientation", "(" + ", ".join(f"{np.degrees(v):.4g}" for v in w.orientation) + ") deg")]


def workspace_xarray(w):
    variables = {"position": (("point", "xyz"), w.points, "m", "feasible sample points, base frame")}
    attrs = {"volume_m3": float(w.volume), "standard_error_m3": float(w.standard_error), "samples": int(w.samples),
             "orientation_rad": list(map(float, w.orientation))}
    return variables, {"xyz": ["x", "y", "z"], "point": np.arange(w.points.shape[0])}, attrs


def envelope_summary(e) -> list[tuple[str, str]]:
    t = e.table
    rows = [("axes", ", ".join(dict.fromkeys(t.axis))), ("frequencies", ", ".join(f"{f:g}" for f in sorted(set(t.frequency_Hz))) + " Hz")]
    counts = t.binding.value_counts()
    rows.append(("binding", ", ".join(f"{k} {v}" for k, v in counts.items())))
    return rows


def capacity_summary(c) -> list[tuple[str, str]]:
    return [("capacity", f"{c.capacity:.4g} kg"), ("N", str(np.size(c.mass))),
            ("binding", f"leg {int(np.atleast_1d(c.leg)[c.sample])} at sample {c.sample}")]


def sizing_summary(s) -> list[tuple[str, str]]:
    failed = s.checks[~s.checks.passes] if len(s.checks) else s.checks
    rows = [("passes", str(s.passes)), ("checks", str(len(s.checks)))]
    if len(failed):
        rows.append(("fails", ", ".join(f"leg {r.leg} {r.quantity}" for r in failed.itertuples())[:200]))
    peak = max(leg["peak_force_N"] for leg in s.legs) if s.legs else float("nan")
    rows.append(("peak force", f"{peak:.4g} N"))
    return rows
