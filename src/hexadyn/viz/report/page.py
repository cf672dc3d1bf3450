"""The report page: one self-contained HTML string with plotly.js inside, and its writer.

:func:`build_report` lays out the page (header, navigation, per section a summary table, a 3D
animation, time series and the paper-style plots, then parameters and assumptions); the
figures travel as JSON in ``<script type="application/json">`` blocks that a small loader
renders once plotly.js is available.

Size: the data are plotted in full (float32, base64 typed arrays; uniform time axes as
``x0``/``dx``); only the animation is decimated (``max_frames``).  The plotly.js bundle
(4.8 MB minified) is embedded gzip-compressed and base64-encoded by default (about 2.0 MB),
unpacked in the browser with the standard ``DecompressionStream`` (Chrome/Edge 80+, Firefox
113+, Safari 16.4+); ``plotlyjs="plain"`` embeds the minified bundle as is, for any browser.
"""

from __future__ import annotations

import base64
import datetime as _dt
import gzip
import html
from collections.abc import Sequence
from functools import lru_cache
from os import PathLike
from typing import Literal

from ...errors import ArgumentError
from .figures import paper_figure, time_series_figure
from .scene import scene_figure
from .series import _AXIS_DISPLAY, ReportSection
from .tables import _auto_assumptions, parameters_html, summary_table

__all__ = ["build_report", "write_report"]


@lru_cache(maxsize=2)
def _plotlyjs(mode: str) -> str:
    from plotly.offline import get_plotlyjs

    js = get_plotlyjs()
    if mode == "plain":
        return "<script>" + js.replace("</script", "<\\/script") + "</script>"
    packed = base64.b64encode(gzip.compress(js.encode("utf-8"), 9, mtime=0)).decode("ascii")
    return f'<script type="application/octet-stream" id="plotlyjs-gzip-base64">{packed}</script>'


def _fig_json(fig) -> str:
    return fig.to_json(validate=False).replace("</", "<\\/")


_CSS = """
body{font-family:system-ui,-apple-system,"Segoe UI",Roboto,Helvetica,Arial,sans-serif;margin:0 auto;max-width:1280px;padding:0 18px 40px;color:#1f2933}
h1{font-size:1.6em;margin:18px 0 4px}h2{font-size:1.3em;border-bottom:1px solid #cbd2d9;padding-bottom:3px;margin-top:30px}
h3{font-size:1.1em}.meta{color:#52606d;font-size:.9em}
table{border-collapse:collapse;font-size:.86em;margin:8px 0}th,td{border:1px solid #cbd2d9;padding:3px 7px;text-align:right}
thead th{background:#f0f4f8;text-align:center}td.over{background:#f8d7da;color:#8a1c1c;font-weight:bold}
td.near{background:#fff3cd}.note{color:#52606d;font-size:.85em}.plot{width:100%;min-height:300px}
nav a{margin-right:12px}#report-status{color:#8a1c1c;font-weight:bold}
.warning{background:#fff3cd;border-left:4px solid #b7791f;padding:6px 10px;color:#5f370e}
"""

_LOADER = r"""
(function () {
  "use strict";
  var status = document.getElementById("report-status");
  window.hexadynReport = {ready: false, errors: []};
  function fail(msg) { window.hexadynReport.errors.push(String(msg)); status.textContent = msg; }
  async function loadPlotly() {
    if (window.Plotly) return;
    var packed = document.getElementById("plotlyjs-gzip-base64");
    if (!packed) throw new Error("plotly.js is missing from this report");
    if (typeof DecompressionStream === "undefined")
      throw new Error("This browser cannot unpack the embedded plotting library (needs DecompressionStream: " +
                      "Chrome/Edge 80+, Firefox 113+, Safari 16.4+). Rebuild the report with --plotlyjs plain.");
    var bin = atob(packed.textContent.trim()), bytes = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
    var stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
    var text = await new Response(stream).text();
    var s = document.createElement("script"); s.textContent = text; document.head.appendChild(s);
  }
  function linkToScene(plot, scene) {
    // clicking a time in a time-series plot shows the nearest animation frame in the 3D view
    var names = (scene._transitionData && scene._transitionData._frames || []).map(function (f) { return f.name; });
    var times = names.map(Number);
    plot.on("plotly_click", function (ev) {
      if (!ev.points || !ev.points.length || !times.length) return;
      var t = Number(ev.points[0].x), best = 0;
      for (var k = 1; k < times.length; k++) if (Math.abs(times[k] - t) < Math.abs(times[best] - t)) best = k;
      Plotly.animate(scene, [names[best]], {mode: "immediate", frame: {duration: 0, redraw: true}, transition: {duration: 0}});
    });
  }
  async function render() {
    await loadPlotly();
    var config = {responsive: true, displaylogo: false, scrollZoom: false,
                  toImageButtonOptions: {format: "png", scale: 2}};
    var nodes = document.querySelectorAll("script.figure-data");
    for (var k = 0; k < nodes.length; k++) {
      var spec = JSON.parse(nodes[k].textContent), div = document.getElementById(nodes[k].dataset.target);
      await Plotly.newPlot(div, spec.data, spec.layout, config);
      if (spec.frames && spec.frames.length) await Plotly.addFrames(div, spec.frames);
    }
    document.querySelectorAll(".plot[data-scene]").forEach(function (div) {
      var scene = document.getElementById(div.dataset.scene);
      if (scene) linkToScene(div, scene);
    });
    window.hexadynReport.ready = true;
    document.body.dataset.ready = "true";
  }
  render().catch(function (err) { fail(err && err.message ? err.message : err); console.error(err); });
})();
"""



def _check_options(hexapod, sections, plotlyjs, max_frames, speed_limit):
    """Validated sections (a list) and the speed limit (the actuator's rating by default)."""
    if plotlyjs not in ("gzip", "plain"):
        raise ArgumentError(f"plotlyjs: expected 'gzip' or 'plain', got {plotlyjs!r}")
    if int(max_frames) < 2:
        raise ArgumentError(f"max_frames: must be >= 2, got {max_frames!r}")
    speed_limit = _speed_limit(hexapod, speed_limit)
    sections = list(sections)
    if not sections:
        raise ArgumentError("sections: at least one analysed motion is needed")
    return sections, speed_limit


def _speed_limit(hexapod, speed_limit):
    """The leg speed limit of the summary: ``speed_limit``, else the actuator's rating, if any."""
    limits = getattr(getattr(hexapod, "actuator", None), "limits", None)
    if speed_limit is None and limits is not None:
        speed_limit = limits.speed  # the actuator's force rating is checked on the actuator force row
    return speed_limit


def _header(title: str, version: str, generated: str) -> list[str]:
    """Title, the version and date line with how to use the page, and the status line."""
    return [f"<h1>{html.escape(title)}</h1>",
            f'<p class="meta">hexadyn {html.escape(version)}, {html.escape(generated)}. Units: mm, mm/s, N, s, deg '
            "(SI inside). Drag to rotate the 3D view; click a time in a time-series plot to show that instant in it; "
            "click a legend entry to hide or show a leg.</p>",
            '<p id="report-status"></p>']


def _section_html(k: int, s: ReportSection, hexapod, *, force_limit, speed_limit,
                  max_frames: int) -> tuple[list[str], list[tuple[str, str, str | None]]]:
    """Section ``k``'s HTML (summary, 3D scene, time series, paper-style plots) and figures.

    The figures are (div id, figure JSON, id of the scene a click in it animates, or None).
    """
    extra = s.series()
    scene_id, ts_id = f"scene-{k}", f"timeseries-{k}"
    body = [f'<h2 id="section-{k}">{html.escape(s.title)}</h2>']
    figs: list[tuple[str, str, str | None]] = []
    if s.description:
        body.append(f"<p>{html.escape(s.description)}</p>")
    for notice in s.notices():
        body.append(f'<p class="warning" role="note"><b>Warning.</b> {html.escape(notice)}</p>')
    body.append("<h3>Summary per leg</h3>")
    body.append(summary_table(hexapod, s.result, force_limit=force_limit, speed_limit=speed_limit, extra=extra))
    body.append("<h3>Hexapod and motion</h3>")
    body.append(f'<div class="plot scene" id="{scene_id}"></div>')
    figs.append((scene_id, _fig_json(scene_figure(hexapod, s.result, max_frames=max_frames,
                                                  title=f"{s.title}: legs coloured by force")), None))
    body.append("<h3>Time series</h3>")
    body.append(f'<div class="plot timeseries" id="{ts_id}" data-scene="{scene_id}"></div>')
    figs.append((ts_id, _fig_json(time_series_figure(s.result, extra, title=f"{s.title}: leg time series")), scene_id))
    for axis in s.axes:
        pid = f"paper-{k}-{axis}"
        body.append(f"<h3>Against {html.escape(_AXIS_DISPLAY[axis][0])} (as in the paper's Figs. 5-7)</h3>")
        body.append(f'<div class="plot paper" id="{pid}"></div>')
        figs.append((pid, _fig_json(paper_figure(s.result, axis, title=f"{s.title}: stretch and force against "
                                                                   f"{_AXIS_DISPLAY[axis][0]}")), None))
    return body, figs


def _page(title: str, plotlyjs: str, body: Sequence[str], figs: Sequence[tuple[str, str, str | None]]) -> str:
    """The whole document: head (CSP, style, plotly.js), body, figure data, loader."""
    data = "\n".join(f'<script type="application/json" class="figure-data" data-target="{fid}">{js}</script>'
                     for fid, js, _ in figs)
    return (
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; script-src 'unsafe-inline' "
        "'unsafe-eval'; style-src 'unsafe-inline'; img-src data: blob:; font-src data:; connect-src data: blob:\">\n"
        f"<title>{html.escape(title)}</title>\n<style>{_CSS}</style>\n"
        f"{_plotlyjs(plotlyjs)}\n</head>\n<body>\n" + "\n".join(body) + "\n" + data
        + f"\n<script>{_LOADER}</script>\n</body>\n</html>\n"
    )


def build_report(
    hexapod,
    sections: Sequence[ReportSection],
    *,
    title: str = "",
    assumptions: Sequence[str] = (),
    gravity=None,
    loads=(),
    max_condition: float | None = None,
    force_limit=None,
    speed_limit=None,
    max_frames: int = 150,
    plotlyjs: Literal["gzip", "plain"] = "gzip",
    generated: str | None = None,
    modal=None,
) -> str:
    """The report as one self-contained HTML string (no network needed to view it).

    Parameters
    ----------
    hexapod : Hexapod
    sections : sequence of ReportSection
        One per analysed motion (each gets a 3D animation, time series, paper-style plots
        for its ``axes`` and a summary table).
    title : str
    assumptions : sequence of str
        Listed after the automatic ones (model, gravity, limits, sampling, decimation).
    gravity, loads, max_condition
        As analysed, for the parameter listing.
    force_limit : float or array_like, shape (6,), [N], optional
        Largest allowed absolute leg force; the summary shows the margin.
    speed_limit : float or array_like, shape (6,), [m/s], optional
        Largest allowed leg speed.
    max_frames : int
        Animation frames per section at most (the data plots are never decimated).
    plotlyjs : {"gzip", "plain"}
        How plotly.js is embedded: gzip + base64 (about 2.0 MB; needs DecompressionStream) or
        the plain minified bundle (4.8 MB; any browser).
    generated : str, optional
        Date line in the header (default: today, UTC).
    modal : tuple, optional
        ``(ModalResult, StiffnessTrace or None, min_frequency or None)``: adds the modal section
        (frequency table, animated mode shapes, lowest frequency along the motion).

    Returns
    -------
    str
        The HTML document.
    """
    from ..._version import __version__

    sections, speed_limit = _check_options(hexapod, sections, plotlyjs, max_frames, speed_limit)
    generated = generated or _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    title = title or f"hexadyn report: {hexapod.name}"
    figs: list[tuple[str, str, str | None]] = []  # (div id, json, linked scene id)
    body = _header(title, __version__, generated)
    nav = ['<nav><a href="#parameters">Model</a><a href="#assumptions">Assumptions</a>']
    for k, s in enumerate(sections):
        nav.append(f'<a href="#section-{k}">{html.escape(s.title)}</a>')
        part, part_figs = _section_html(k, s, hexapod, force_limit=force_limit, speed_limit=speed_limit,
                                        max_frames=int(max_frames))
        body += part
        figs += part_figs
    if modal is not None:
        from .modal import modal_html

        nav.append('<a href="#modes">Modes</a>')
        part, part_figs = modal_html(hexapod, modal[0], modal[1], limit=modal[2], fig_json=_fig_json)
        body += part
        figs += part_figs
    nav.append("</nav>")
    body.insert(2, "".join(nav))
    body.append('<h2 id="parameters">Model parameters</h2>')
    body.append(parameters_html(hexapod, gravity=gravity, loads=loads, max_condition=max_condition,
                                force_limit=force_limit, speed_limit=speed_limit))
    body.append('<h2 id="assumptions">Assumptions</h2><ul>')
    for a in _auto_assumptions(hexapod, gravity, sections, int(max_frames)) + list(assumptions):
        body.append(f"<li>{html.escape(a)}</li>")
    body.append("</ul>")
    return _page(title, plotlyjs, body, figs)


def write_report(path: str | PathLike, text: str) -> None:
    """Write the report ``text`` to ``path`` atomically."""
    from ..._files import write_text

    write_text(path, text)
