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
