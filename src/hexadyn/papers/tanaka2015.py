"""The paper's Section 5 simulations (Tanaka et al. 2015, Figs. 5-7), as data and a runner.

Each :class:`Case` is one sinusoidal motion about the neutral pose of the ``tanaka2015``
preset: surge ``x = 90 mm sin(2 pi f t)`` or yaw ``psi = 30 deg sin(2 pi f t)``, at 0.5 Hz
(Figs. 5, 6) or 1 Hz (Fig. 7), sampled over one period.  :func:`run` returns the library's
:class:`~hexadyn.InverseDynamicsResult` for each; :func:`draw_figure` (matplotlib, imported
on call) and :func:`summary_markdown` turn them into the paper's figures and a report;
:func:`report_for_reproduce` into the HTML report (:mod:`hexadyn.viz.report`, plotly on call).

What the paper does not state is assumed here and written into the summary: neutral height
0.25 m, standard gravity, massless legs, no leg stroke limits, 400 samples per period.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._kernels import numpy_kernels
from ..errors import ArgumentError
from ..dynamics.inverse import STANDARD_GRAVITY, InverseDynamicsResult, inverse_dynamics
from ..kinematics.motion import AXES, Motion, Sinusoid

__all__ = ["Case", "CASES", "FIGURES", "SAMPLES_PER_PERIOD", "case_motion", "run", "draw_figure",
           "summary_markdown", "peak_forces", "stroke_used", "report_for_reproduce"]

#: Default sampling: one period at this many intervals (``N = SAMPLES_PER_PERIOD + 1`` samples).
SAMPLES_PER_PERIOD = 400


@dataclass(frozen=True)
class Case:
    """One simulation of Section 5.

    Attributes
    ----------
    key : str
        File stem of its data, e.g. ``"fig7a"``.
    label : str
        The paper's figure, e.g. ``"Fig. 7(a)"``.
    axis : str
        Pose axis moved (``"x"`` or ``"yaw"``).
    amplitude : float, [m] or [rad]
    frequency : float, [Hz]
    panels : tuple of str
        Leg quantities the paper plots against the axis ("stretch", "force").
    """

    key: str
    label: str
    axis: str
    amplitude: float
    frequency: float
    panels: tuple[str, ...]
    title: str


CASES: tuple[Case, ...] = (
    Case("fig5", "Fig. 5", "x", 0.090, 0.5, ("stretch", "force"), "Surge x = \u00b190 mm, 0.5 Hz"),
    Case("fig6", "Fig. 6", "yaw", float(np.deg2rad(30.0)), 0.5, ("stretch", "force"), "Yaw \u03c8 = \u00b130 deg, 0.5 Hz"),
    Case("fig7a", "Fig. 7(a)", "x", 0.090, 1.0, ("force",), "(a) Surge x = \u00b190 mm, 1 Hz"),
    Case("fig7b", "Fig. 7(b)", "yaw", float(np.deg2rad(30.0)), 1.0, ("force",), "(b) Yaw \u03c8 = \u00b130 deg, 1 Hz"),
)

#: Figure file stem -> the case keys drawn in it (one panel row per case).
FIGURES: dict[str, tuple[str, ...]] = {"fig5": ("fig5",), "fig6": ("fig6",), "fig7": ("fig7a", "fig7b")}


def _case(key: str) -> Case:
    for case in CASES:
        if case.key == key:
            return case
    raise KeyError(f"unknown case {key!r}; valid: {', '.join(c.key for c in CASES)}")


def case_motion(hexapod, case: Case, *, samples_per_period: int = SAMPLES_PER_PERIOD) -> Motion:
    """One period of the case's sinusoid about ``hexapod``'s neutral pose, both ends sampled."""
    if int(samples_per_period) < 2:
        raise ArgumentError(f"samples_per_period: must be >= 2, got {samples_per_period!r}")
    return Motion.sinusoidal(
        hexapod, {case.axis: Sinusoid(case.amplitude, case.frequency)},
        duration=1.0 / case.frequency, sample_rate=int(samples_per_period) * case.frequency,
    )


def run(hexapod=None, *, gravity: float = STANDARD_GRAVITY,
        samples_per_period: int = SAMPLES_PER_PERIOD) -> dict[str, InverseDynamicsResult]:
    """Inverse dynamics of every case: case key -> result.

    ``hexapod`` defaults to ``presets.tanaka2015()`` (neutral height 0.25 m, assumed).  The
    kernels run as numpy (:func:`hexadyn._kernels.numpy_kernels`): the same results bit for
    bit, without numba's start and compilation (the compiled kernels take over above
    ``_kernels.vectorised.MAX_SAMPLES`` samples per motion).
    """
    if hexapod is None:
        from ..model.presets import tanaka2015

        hexapod = tanaka2015()
    with numpy_kernels():  # four motions of a few hundred samples: numpy, nothing to compile
        return {
            case.key: inverse_dynamics(hexapod, case_motion(hexapod, case, samples_per_period=samples_per_period),
                                       gravity=gravity)
            for case in CASES
        }


def peak_forces(result: InverseDynamicsResult) -> np.ndarray:
    """Largest absolute force of each leg over the motion, shape (6,) [N]."""
    return np.max(np.abs(result.leg_forces), axis=0)


def stroke_used(result: InverseDynamicsResult) -> np.ndarray:
    """Longest minus shortest length of each leg over the motion, shape (6,) [m]."""
    return np.ptp(result.leg_lengths, axis=0)


def draw_figure(name: str, results: dict[str, InverseDynamicsResult]):
    """The paper's figure ``name`` ("fig5", "fig6", "fig7") as a matplotlib figure.

    Fig. 5 and 6: (a) stretch and (b) force of each cylinder against the moved axis;
    Fig. 7: (a) surge and (b) yaw forces at 1 Hz against their axes.
    Returns ``(figure, handles)`` (one :class:`~hexadyn.viz.legs.PlotHandle` per panel).
    """
    from ..viz.legs import new_figure, plot_legs

    if name not in FIGURES:
        raise KeyError(f"unknown figure {name!r}; valid: {', '.join(FIGURES)}")
    cases = [_case(k) for k in FIGURES[name]]
    panels = [(c, q) for c in cases for q in c.panels]
    fig, axes = new_figure(1, len(panels), width=6.0, height=4.5)
    handles = []
    letters = "abcdef"
    for k, ((case, quantity), ax) in enumerate(zip(panels, axes[0])):
        res = results[case.key]
        values = {"stretch": res.leg_stretch, "force": res.leg_forces}[quantity]
        if len(cases) == 1:
            title = f"({letters[k]}) Cylinder {quantity}"
        else:
            title = case.title
        handles.append(plot_legs(res.pose[:, AXES.index(case.axis)], values, quantity=quantity,
                                 against=case.axis, ax=ax, title=title))
    suptitle = {"fig5": "Fig. 5  Surge motion x = \u00b190 mm, 0.5 Hz",
                "fig6": "Fig. 6  Yaw motion \u03c8 = \u00b130 deg, 0.5 Hz",
                "fig7": "Fig. 7  Cylinder forces at 1 Hz"}[name]
    fig.suptitle(f"{suptitle} (Tanaka et al. 2015, reproduced by hexadyn)")
    return fig, handles


def summary_markdown(results: dict[str, InverseDynamicsResult], hexapod, *, gravity: float,
                     samples_per_period: int, files: dict[str, list[str]] | None = None) -> str:
    """A short report: what was assumed, and each case's peak forces and stroke used."""
    from .._version import __version__

    lines = [
        "# Tanaka et al. (2015), Section 5, reproduced by hexadyn",
        "",
        f"hexadyn {__version__}, preset `{hexapod.name}` (Table 1).",
        "",
        "## Assumptions (not stated in the paper)",
        "",
        f"- Neutral height of the platform centroid O' above the base centroid O: "
        f"{hexapod.neutral_height * 1e3:.6g} mm.",
        f"- Gravity: {gravity:.6g} m/s^2 along -z of the base frame.",
        f"- Moving mass {hexapod.moving_body.mass:.6g} kg, inertia diag("
        + ", ".join(f"{v * 1e6:.6g}" for v in np.diag(hexapod.moving_body.inertia))
        + ") kg mm^2 about O' (Table 1); legs massless; no friction; no stroke limits.",
        f"- Sampling: one period of each sinusoid, {samples_per_period} intervals "
        f"({samples_per_period + 1} samples, both ends included); motions start at full speed "
        "(no fade-in), as a pure sinusoid does.",
        "- Surge: x = 90 mm sin(2 pi f t); yaw: psi = 30 deg sin(2 pi f t), about the neutral pose.",
        "",
        "## Peak cylinder forces and stroke used",
        "",
        "| Case | Motion | Peak force per cylinder 1..6 [N] | Max peak [N] | Stroke used per cylinder 1..6 [mm] |",
        "|---|---|---|---|---|",
    ]
    for case in CASES:
        res = results[case.key]
        pk = peak_forces(res)
        st = stroke_used(res) * 1e3
        lines.append(
            f"| {case.label} | {case.title.lstrip('(ab) ')} | {', '.join(f'{v:.2f}' for v in pk)} | "
            f"{pk.max():.2f} | {', '.join(f'{v:.2f}' for v in st)} |"
        )
    lines += ["", "Faster motion needs larger forces: compare Fig. 5 with Fig. 7(a), Fig. 6 with Fig. 7(b).", ""]
    if files:
        lines += ["## Files", ""]
        for stem, names in files.items():
            lines.append(f"- {stem}: " + ", ".join(f"`{n}`" for n in names))
        lines += ["", "CSV columns are SI, units in the names (time_s, x_m, ..., force_1_N, ...).", ""]
    return "\n".join(lines)


def report_for_reproduce(results: dict[str, InverseDynamicsResult], hexapod, *, gravity: float,
                samples_per_period: int, **kwargs) -> str:
    """The HTML report of ``hexadyn reproduce tanaka2015 --report``: one section per case.

    Parameters
    ----------
    results : dict of str to InverseDynamicsResult
        As returned by :func:`run`, keyed by :attr:`Case.key`.
    hexapod : Hexapod
        The preset the cases ran on (its neutral height is stated as an assumption).
    gravity : float
        Gravity magnitude [m/s^2] along -z, as run.
    samples_per_period : int
        Sample intervals per period, as run.
    **kwargs
        Passed on to :func:`hexadyn.viz.report.build_report` (``assumptions`` are appended
        to the paper's).

    Returns
    -------
    str
        The self-contained HTML document.
    """
    from ..viz.report import ReportSection, build_report

    sections = [ReportSection(title=f"{c.label}: {c.title.lstrip('(ab) ')}", result=results[c.key], axes=(c.axis,),
                              description=f"{c.label} of Tanaka et al. (2015): one period, "
                                          f"{samples_per_period} intervals.")
                for c in CASES]
    assumptions = [
        f"Neutral height of O' above O: {hexapod.neutral_height * 1e3:.6g} mm (assumed; the paper does not state it).",
        "Motions start at full speed (no fade-in), as a pure sinusoid does.",
        "Surge: x = 90 mm sin(2 pi f t); yaw: psi = 30 deg sin(2 pi f t), about the neutral pose.",
    ]
    return build_report(hexapod, sections, title="Tanaka et al. (2015), Section 5, reproduced by hexadyn",
                        gravity=gravity, assumptions=assumptions + list(kwargs.pop("assumptions", ())), **kwargs)
