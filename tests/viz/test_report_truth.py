"""Issue 11, part 8: the report's parameters and assumptions come from the model object."""

from __future__ import annotations

import pytest

import hexadyn
from hexadyn import (
    Actuator, ActuatorLimits, ElectricActuator, ExternalLoad, Friction, HydraulicCylinder, LegModel, Motion,
    RigidBody, Sinusoid, presets,
)
from hexadyn.viz.report import ReportSection, build_report


def _report(hexapod, loads=(), **kw):
    motion = Motion.sinusoidal(hexapod, {"surge": Sinusoid(0.02, 1.0)}, duration=0.5, sample_rate=40)
    result = hexadyn.inverse_dynamics(hexapod, motion, loads=loads)
    return build_report(hexapod, [ReportSection("m", result)], loads=loads, max_frames=5, plotlyjs="plain", **kw)


def _assumptions(text):
    return text.split('id="assumptions"', 1)[1]


def _parameters(text):
    return text.split('id="parameters"', 1)[1].split('id="assumptions"', 1)[0]


FRICTION = Friction(viscous=40.0, coulomb=3.0)
HYD = HydraulicCylinder(bore=0.032, rod=0.018, back_pressure=3e5)
RATINGS = ActuatorLimits(force=500.0, speed=0.5, pressure=70e5, flow=80 / 6e4)


def test_bare_model_says_no_friction_no_actuator():
    text = _report(presets.tanaka2015())
    a = _assumptions(text)
    assert "No friction in the prismatic joints." in a and "Drive: none" in a and "Actuator ratings: none" in a
    assert "Legs massless" in a and "No payloads." in a
    assert "Actuator: none modelled" in _parameters(text)


@pytest.mark.parametrize("friction", [FRICTION, None])
@pytest.mark.parametrize("drive", ["hydraulic", "electric", None])
@pytest.mark.parametrize("limits", [RATINGS, None])
def test_each_part_of_the_actuator_is_stated_as_modelled(friction, drive, limits):
    kw = {"hydraulic": HYD} if drive == "hydraulic" else {"electric": ElectricActuator(lead=0.005)} if drive else {}
    hexapod = presets.tanaka2015().with_actuator(Actuator(friction=friction, limits=limits, **kw))
    text = _report(hexapod)
    a, p = _assumptions(text), _parameters(text)
    if friction is None:
        assert "No friction in the prismatic joints." in a
    else:
        assert "no friction" not in a.lower()
        assert "viscous 40 N s/m" in a and "Coulomb 3 N" in a and "viscous 40 N s/m" in p
    if drive == "hydraulic":
        assert "bore 32 mm, rod 18 mm, back pressure 3 bar" in p and "filling chamber" in a
    elif drive == "electric":
        assert "electric screw: lead 5 mm/rev" in p
    else:
        assert "Drive: none" in a
    if limits is not None:
        for text_ in ("force 500 N (per leg, on the actuator force)", "speed 500 mm/s", "pressure 70 bar",
                      "flow 80 L/min (total of the six legs)"):
            assert text_ in p and text_ in a
        assert "500 (actuator force rating)" in p
        assert "Force limit [N]</th>" in p and "<td>none</td><td>500</td>" not in p
    else:
        assert "Actuator ratings: none" in a


def test_total_flow_limit_is_shown_as_a_total():
    hexapod = presets.tanaka2015().with_actuator(Actuator(friction=FRICTION, hydraulic=HYD, limits=RATINGS))
    text = _report(hexapod)
    assert "Total flow of the six legs: peak" in text and "limit 80 L/min (a total)" in text
    assert "total limit: see below" in text
    summary = text.split("Summary per leg", 1)[1].split("Hexapod and motion", 1)[0]
    flow_cells = [row.split("<td>")[-1] for row in summary.split("<tr>")[2:]]  # the flow margin is the last column
    assert len(flow_cells) == 6 and all(c.startswith("total limit: see below") for c in flow_cells)


def test_legs_payloads_loads_and_gravity_from_the_model():
    hexapod = presets.tanaka2015().with_payload(RigidBody.point_mass(1.0, [0, 0, 0.05], name="tool"))
    hexapod = hexapod.with_legs(LegModel(cylinder_mass=1.0, cylinder_com=0.07, piston_mass=0.45, piston_com=0.09))
    load = ExternalLoad(force=[0, 0, -40.0], point=[0.1, 0, 0], name="cut")
    text = _report(hexapod, loads=[load], gravity=9.81)
    a, p = _assumptions(text), _parameters(text)
    assert "Leg masses as listed" in a and "1 payload(s)" in a and "|g| = 9.81" in a
    assert "payload 1 (tool)" in p and "Load 1 (cut)" in p and "-40" in p


def test_cli_report_states_the_configured_actuator(tmp_path):
    from _cli_helpers import run_hexadyn

    out = tmp_path / "r.html"
    proc = run_hexadyn("report", "examples/hydraulic_tanaka2015.toml", "--out", out, "--max-frames", "5")
    assert proc.returncode == 0, proc.stderr
    text = out.read_text()
    assert "no friction" not in _assumptions(text).lower()
    from hexadyn.io.config import load_config

    cfg_act = load_config("examples/hydraulic_tanaka2015.toml").hexapod.actuator
    from hexadyn.viz.report.tables import drive_text, friction_text, ratings_text

    assert friction_text(cfg_act.friction) in text
    assert drive_text(cfg_act) in text and ratings_text(cfg_act.limits) in text
