"""Self-contained HTML reports of an analysis, drawn with plotly and readable offline.

One file holds the plotting library's JavaScript (no network), per analysed motion a 3D
animation of the hexapod (legs coloured by force), leg time series with linked hover, the
paper-style plots and a summary table with margins, then the model's parameters and every
assumption (docs/report.md).  One concern a module: ``series`` (sections, extra per-leg
series, pose axes, animation frames), ``figures`` (time series, paper-style figures),
``scene`` (the animated 3D scene), ``tables`` (summary, parameters, assumptions), ``page``
(:func:`build_report`, embedded plotly.js and loader, :func:`write_report`) and
``from_config`` (the report of a config, the only module that computes).  A paper's report
lives with the paper (:mod:`hexadyn.papers`).

May import: ``io``, ``design``, ``dynamics``, ``kinematics``, ``model``, the boundary
helpers (``_kernels``, ``_arrays``, ``units``, ``_files``, ``_version``) and ``errors``;
never ``papers`` or ``cli``.  plotly is imported on call.
"""

from __future__ import annotations

from .figures import LEG_COLORS, paper_figure, time_series_figure
from .from_config import report_from_config
from .page import build_report, write_report
from .scene import scene_figure
from .series import OPTIONAL_SERIES, LegSeries, ReportSection, actuator_series, frame_indices, moved_axes
from .tables import parameters_html, summary_table

__all__ = [
    "LegSeries",
    "ReportSection",
    "OPTIONAL_SERIES",
    "actuator_series",
    "LEG_COLORS",
    "scene_figure",
    "time_series_figure",
    "paper_figure",
    "build_report",
    "write_report",
    "report_from_config",
    "frame_indices",
    "moved_axes",
    "summary_table",
    "parameters_html",
]
