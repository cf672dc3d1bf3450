"""The report's summary table gives the motion's peaks in continuous time (issue 11)."""

import warnings

from hexadyn import Motion, SamplingWarning, Sinusoid, inverse_dynamics, presets
from hexadyn.viz.report.tables import summary_table


def test_summary_table_of_an_undersampled_motion_shows_the_true_peak():
    h = presets.tanaka2015()
    m = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        res = inverse_dynamics(h, m)
        table = summary_table(h, res)
    assert "<td>17.296</td>" in table  # not the static 9.05 N of the three samples
    assert "continuous time" in table


def _table(html_text):
    """The summary table as (header, rows of cell texts)."""
    import re

    head = re.findall(r"<th>([^<]*)</th>", html_text.split("</thead>", 1)[0])
    body = html_text.split("<tbody>", 1)[1].split("</tbody>", 1)[0]
    rows = [re.findall(r"<td[^>]*>([^<]*)</td>", row) for row in body.split("</tr>") if "<td" in row]
    return head, rows


def test_actuator_columns_are_the_motions_peaks_not_the_samples():
    import numpy as np
    import pytest

    from hexadyn import Actuator, ActuatorLimits, Friction, HydraulicCylinder
    from hexadyn.viz.report import LegSeries, actuator_series

    act = Actuator(friction=Friction(viscous=40.0, coulomb=3.0), hydraulic=HydraulicCylinder(bore=0.032, rod=0.018, back_pressure=3e5),
                   limits=ActuatorLimits(force=500.0, pressure=70e5, flow=80 / 6e4))
    h = presets.tanaka2015().with_actuator(act)
    comps = {"surge": Sinusoid(0.09, 0.55, 0.3), "heave": Sinusoid(0.02, 0.55, 1.0)}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SamplingWarning)
        res = inverse_dynamics(h, Motion.sinusoidal(h, comps, duration=2.0, sample_rate=3))
        user = LegSeries("strain", "Strain", "1", res.leg_forces * 1e-6)  # the caller's: known at its samples
        table = summary_table(h, res, extra=actuator_series(res) + [user])
    # the 64-times-finer reference: 64 times a resolving grid (20 per period)
    fine = inverse_dynamics(h, Motion.sinusoidal(h, comps, time=np.linspace(0.0, float(res.time[-1]), 1 + int(2.0 * 0.55 * 20 * 64))))
    head, rows = _table(table)
    for series in actuator_series(fine):
        col = head.index(f"Peak {series.label.lower()} [{series.unit}]") - 1  # the first header is "Leg"
        true = np.abs(series.values).max(axis=0) * series.scale
        sampled = np.abs(getattr(res.actuation, series.source)).max(axis=0) * series.scale
        shown = np.array([float(r[col]) for r in rows])
        np.testing.assert_allclose(shown, true, rtol=1.5e-3, err_msg=series.key)
        assert np.any(np.abs(sampled / true - 1) > 0.005), series.key  # the samples would have been wrong
    total = fine.actuation.flow.sum(axis=1).max() * 6e4
    assert f"Total flow of the six legs: peak {total:.4g} L/min" in table
    assert "Peak strain at the samples [1]" in head and "strain: at the samples only" in table
    assert "the actuator model's included" in table


def test_the_report_of_an_undersampled_motion_says_so_at_the_top_of_its_section():
    import pytest

    from hexadyn.io.config import loads_config
    from hexadyn.viz.report import ReportSection, build_report, report_from_config

    h = presets.tanaka2015()
    coarse = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=1)
    fine = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 0.5)}, duration=2.0, sample_rate=40)
    with pytest.warns(SamplingWarning):
        res = inverse_dynamics(h, coarse)
    text = build_report(h, [ReportSection("coarse", res), ReportSection("fine", inverse_dynamics(h, fine))],
                        max_frames=2, plotlyjs="plain")
    coarse_part, fine_part = text.split('id="section-0"', 1)[1].split('id="section-1"', 1)
    assert coarse_part.count('<p class="warning" role="note">') == 1 and "2 samples per period" in coarse_part
    assert 'class="warning"' not in fine_part.split('id="parameters"', 1)[0]
    cfg = loads_config('schema_version = 1\n[hexapod]\npreset = "tanaka2015"\nneutral_height = "250 mm"\n[motion]\n'
                       'duration = "2 s"\nsample_rate = "1 Hz"\n[motion.surge]\namplitude = "90 mm"\nfrequency = "0.5 Hz"\n')
    with pytest.warns(SamplingWarning):  # the API still warns; the report says it once
        text = report_from_config(cfg, max_frames=2, plotlyjs="plain")
    assert text.count('<p class="warning" role="note">') == 1 and "fewer than 20" in text
