"""How results show themselves: short ``repr``s, notebook HTML tables, ``xarray`` datasets.

A result class derives from :class:`Displayed` and gives

- ``_summary()``: (label, text) rows, a few numbers (N, time span, peak values) that stand
  for the whole result; ``repr`` joins them on one line, ``_repr_html_`` makes a table;
- optionally ``_leg_table()``: per-leg rows (a dict of column -> 6 texts), added to the HTML;
- optionally ``_xarray()``: the variables of :meth:`Displayed.to_xarray`.

The dataclass decorators of these classes pass ``repr=False`` so this ``__repr__`` is used.
xarray is optional: :meth:`Displayed.to_xarray` imports it and says how to install it.
"""

from __future__ import annotations

import html

import numpy as np

from ..errors import optional_import

__all__ = ["Displayed", "AXIS_COORDS", "span_text", "peak_text", "shape_text", "xarray_dataset"]

#: Pose axes and their units, the ``axis`` coordinate of every dataset.
AXIS_COORDS = {"axis": ["x", "y", "z", "roll", "pitch", "yaw"], "axis_unit": ["m", "m", "m", "rad", "rad", "rad"]}
LEG_COORD = [1, 2, 3, 4, 5, 6]


def shape_text(a) -> str:
    return "(" + ", ".join(map(str, np.shape(a))) + ")"


def span_text(a, unit: str, factor: float = 1.0) -> str:
    """'151.2..261.6 mm' over the finite values of ``a`` (SI, shown times ``factor``)."""
    a = np.asarray(a, dtype=float) * factor
    a = a[np.isfinite(a)]
    if a.size == 0:
        return "none"
    a = np.where(np.abs(a) < 1e-9, 0.0, a)  # rounding noise (1e-14 mm) shows as 0
    return f"{a.min():.4g}..{a.max():.4g} {unit}".rstrip()


def peak_text(a, unit: str, factor: float = 1.0, *, per_leg: bool = True) -> str:
    """'17.3 N (leg 2)': the largest magnitude of ``a`` (N, 6), and its leg."""
    a = np.abs(np.asarray(a, dtype=float))
    if a.size == 0 or not np.isfinite(a).any():
        return "none"
    flat = int(np.nanargmax(a))
    value = a.flat[flat] * factor
    if per_leg and a.ndim == 2 and a.shape[1] == 6:
        return f"{value:.4g} {unit} (leg {flat % 6 + 1})"
    return f"{value:.4g} {unit}"


class Displayed:
    """Mixin: ``__repr__`` and ``_repr_html_`` from ``_summary()``, ``to_xarray`` from ``_xarray()``."""

    def _summary(self) -> list[tuple[str, str]]:  # pragma: no cover - each class gives its own
        raise NotImplementedError

    def _leg_table(self) -> dict[str, list[str]] | None:
        return None

    def __repr__(self) -> str:
        return f"{type(self).__name__}(" + ", ".join(f"{k}={v}" for k, v in self._summary()) + ")"

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><th style='text-align:left'>{html.escape(k)}</th><td style='text-align:left'>"
                       f"{html.escape(v)}</td></tr>" for k, v in self._summary())
        out = [f"<div class='hexadyn-repr'><strong>{html.escape(type(self).__name__)}</strong>",
               f"<table>{rows}</table>"]
        legs = self._leg_table()
        if legs:
            head = "<tr><th>leg</th>" + "".join(f"<th>{html.escape(c)}</th>" for c in legs) + "</tr>"
            body = "".join("<tr><td>" + str(i + 1) + "</td>" + "".join(f"<td>{html.escape(v[i])}</td>" for v in legs.values())
                           + "</tr>" for i in range(6))
            out.append(f"<table>{head}{body}</table>")
        extra = self._html_extra()
        if extra:
            out.append(extra)
        out.append("</div>")
        return "".join(out)

    def _html_extra(self) -> str:
        return ""

    def to_xarray(self):
        """The result as an :class:`xarray.Dataset`: named dimensions (``time`` or ``sample``,
        ``leg`` 1..6, ``axis`` x..yaw, ...), SI values, units in each variable's ``units``
        attribute.  Needs the optional package xarray."""
        variables, coords, attrs = self._xarray()
        return xarray_dataset(variables, coords, attrs)

    def _xarray(self):
        raise NotImplementedError(f"{type(self).__name__} has no xarray form")


def xarray_dataset(variables: dict, coords: dict, attrs: dict | None = None):
    """An xarray Dataset of ``variables`` (name -> (dims, data, units, description))."""
    xr = optional_import("xarray", "to_xarray()")
    data_vars = {name: (dims, np.asarray(data), {"units": units, "long_name": text})
                 for name, (dims, data, units, text) in variables.items()}
    c = {}
    for name, value in coords.items():
        if isinstance(value, tuple):
            c[name] = value
        else:
            c[name] = (name, np.asarray(value))
    return xr.Dataset(data_vars, coords=c, attrs={k: v for k, v in (attrs or {}).items() if v is not None})


def pose_coords(n_name: str, n_values) -> dict:
    """Coordinates of a pose-and-legs dataset: ``n_name`` (time [s] or sample), axis (with
    its unit), leg."""
    coords = {"axis": AXIS_COORDS["axis"], "axis_unit": ("axis", AXIS_COORDS["axis_unit"]), "leg": LEG_COORD}
    if n_name == "time":
        coords["time"] = ("time", np.asarray(n_values), {"units": "s", "long_name": "time"})
    else:
        coords[n_name] = np.asarray(n_values)
    return coords


def hexapod_html(h) -> str:
    """A Hexapod for notebooks: a table of its joints and masses, and a top view (inline SVG)."""
    rows = [("name", h.name), ("neutral height", f"{h.neutral_height * 1e3:.6g} mm"),
            ("moving mass", f"{h.moving_body.mass:.6g} kg"), ("payloads", str(len(h.payloads))),
            ("legs", "massless" if h.legs is None else f"{h.legs.total_mass.sum():.4g} kg in all"),
            ("actuator", "none" if h.actuator is None else (h.actuator.name or "models"))]
    head = "".join(f"<tr><th style='text-align:left'>{html.escape(k)}</th><td style='text-align:left'>{html.escape(v)}</td></tr>"
                   for k, v in rows)
    legs = "".join(
        f"<tr><td>{i + 1}</td><td>{', '.join(f'{v * 1e3:.1f}' for v in h.base_joints[i])}</td>"
        f"<td>{', '.join(f'{v * 1e3:.1f}' for v in h.platform_joints[i])}</td>"
        f"<td>{h.neutral_leg_lengths[i] * 1e3:.2f}</td>"
        f"<td>{'none' if h.leg_limits is None else f'{h.leg_limits[i, 0] * 1e3:.1f}..{h.leg_limits[i, 1] * 1e3:.1f}'}</td></tr>"
        for i in range(6))
    table = ("<table><tr><th>leg</th><th>base joint B_i [mm]</th><th>platform joint A_i [mm]</th>"
             f"<th>neutral length [mm]</th><th>limits [mm]</th></tr>{legs}</table>")
    return (f"<div class='hexadyn-repr'><strong>Hexapod</strong><div style='display:flex;gap:1em;align-items:flex-start'>"
            f"<div><table>{head}</table>{table}</div>{_top_view_svg(h)}</div></div>")


def _top_view_svg(h, size: int = 220) -> str:
    """Base (grey) and platform (blue) joints at the neutral pose seen from above, legs between."""
    return _svg(h.base_joints[:, :2], _neutral_platform_points(h)[:, :2], size)


def _neutral_platform_points(h) -> np.ndarray:
    """Platform joints A_i in the base frame at the neutral pose (N, 3) [m]: B_i plus the leg
    vector, whose direction is the neutral Jacobian's u_i and length the neutral leg length."""
    u = np.asarray(h.neutral_jacobian)[:, :3]
    return h.base_joints + u * h.neutral_leg_lengths[:, None]


def _svg(base: np.ndarray, plat: np.ndarray, size: int) -> str:
    pts = np.vstack([base, plat])
    scale = 0.45 * size / max(float(np.abs(pts).max()), 1e-9)

    def xy(p):
        return f"{size / 2 + p[0] * scale:.1f},{size / 2 - p[1] * scale:.1f}"

    out = [f"<svg xmlns='http://www.w3.org/2000/svg' width='{size}' height='{size}' viewBox='0 0 {size} {size}'>",
           f"<polygon points='{' '.join(xy(p) for p in base)}' fill='#ddd' stroke='#888'/>",
           f"<polygon points='{' '.join(xy(p) for p in plat)}' fill='#cfe0f5' fill-opacity='0.7' stroke='#1f77b4'/>"]
    for i in range(6):
        (x1, y1), (x2, y2) = (map(float, xy(base[i]).split(",")), map(float, xy(plat[i]).split(",")))
        out.append(f"<line x1='{x1}' y1='{y1}' x2='{x2}' y2='{y2}' stroke='#d62728' stroke-width='1.5'/>")
        out.append(f"<text x='{x1 + 3}' y='{y1 - 3}' font-size='10'>{i + 1}</text>")
    out.append(f"<text x='4' y='{size - 4}' font-size='10' fill='#555'>top view, neutral pose (x right, y up)</text></svg>")
    return "".join(out)
