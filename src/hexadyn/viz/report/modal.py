"""The report's modal section: a frequency table, the animated mode shapes and the lowest
natural frequency along the motion (see docs/stiffness.md)."""

from __future__ import annotations

import html

import numpy as np

__all__ = ["modal_html", "frequency_table"]


def frequency_table(result) -> str:
    """HTML table: mode, natural frequency [Hz], damping ratio, dominant motion."""
    rows = ["<table class=\"summary modal\"><thead><tr><th>Mode</th><th>Frequency [Hz]</th><th>Damping ratio [-]</th>"
            "<th>Dominant motion</th></tr></thead><tbody>"]
    for j in range(6):
        f, z = result.frequencies[j], result.damping_ratios[j]
        fs = f"{f:.4g}" if np.isfinite(f) else "unstable"
        zs = f"{z:.3g}" if np.isfinite(z) else "-"
        rows.append(f"<tr><td>{j + 1}</td><td>{fs}</td><td>{zs}</td><td>{html.escape(result.labels[j])}</td></tr>")
    rows.append("</tbody></table>")
    return "".join(rows)


def _trace_figure(trace, limit):
    import plotly.graph_objects as go

    fig = go.Figure(go.Scatter(x=np.asarray(trace.time).tolist(), y=np.asarray(trace.lowest_frequency).tolist(), mode="lines",
                               name="lowest natural frequency"))
    if limit is not None:
        fig.add_hline(y=limit, line_dash="dash", line_color="#d62728", annotation_text=f"limit {limit:.4g} Hz")
    fig.update_layout(height=320, margin=dict(l=60, r=20, t=30, b=50), xaxis_title="Time t [s]",
                      yaxis_title="Lowest natural frequency [Hz]")
    return fig


def modal_html(hexapod, result, trace=None, *, limit=None, fig_json) -> tuple[list[str], list[tuple[str, str, None]]]:
    """The section's HTML and its figures ((div id, figure JSON, None)); ``fig_json`` serialises."""
    from ..modes import mode_shape_animation

    body = ['<h2 id="modes">Modes</h2>',
            "<p>Natural frequencies and mode shapes at the neutral pose, legs as springs holding the static "
            "load (docs/stiffness.md). Press a mode's button to animate it.</p>",
            frequency_table(result),
            '<div class="plot modes" id="mode-shapes"></div>']
    figs = [("mode-shapes", fig_json(mode_shape_animation(hexapod, result, title="Mode shapes")), None)]
    if trace is not None:
        worst = trace.minimum()
        body.append(f"<h3>Lowest natural frequency along the motion</h3><p>Minimum {worst['lowest_frequency_Hz']:.4g} Hz "
                    f"at t = {worst['time_lowest_frequency_s']:.4g} s.</p>")
        body.append('<div class="plot modes" id="lowest-frequency"></div>')
        figs.append(("lowest-frequency", fig_json(_trace_figure(trace, limit)), None))
    return body, figs
