"""Config loading in-process: units, presets, round trips, error messages."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexadyn import Hexapod, RigidBody, presets
from hexadyn.io.config import ConfigError, dump_config, load_config, loads_config

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n'


def test_preset_with_units_is_the_preset():
    cfg = loads_config(HEAD + 'neutral_height = "250 mm"\n')
    assert cfg.hexapod == presets.tanaka2015()
    assert cfg.motion is None and cfg.loads == ()
    np.testing.assert_array_equal(cfg.gravity, [0.0, 0.0, -9.80665])


def test_units_table_applies_to_bare_numbers():
    a = loads_config('schema_version = 1\n[units]\nlength = "mm"\n[hexapod]\npreset = "tanaka2015"\nneutral_height = 300\n')
    b = loads_config(HEAD + 'neutral_height = "0.3 m"\n')
    assert a.hexapod == b.hexapod
    assert a.hexapod.neutral_height == pytest.approx(0.3)


def test_inertia_string_units_and_overrides():
    cfg = loads_config(HEAD + '[hexapod.platform]\nmass = "5000 g"\ninertia = ["44100 kg*mm^2", "44100 kg*mm^2", "88200 kg*mm^2"]\n')
    assert cfg.hexapod.platform.mass == pytest.approx(5.0)
    np.testing.assert_allclose(np.diag(cfg.hexapod.platform.inertia), [0.0441, 0.0441, 0.0882])
    assert cfg.hexapod.platform.name == presets.tanaka2015().platform.name


def test_sinusoid_aliases_match_library_motion():
    from hexadyn import Motion, Sinusoid

    cfg = loads_config(HEAD + '[motion]\nduration = "2 s"\nsample_rate = "100 Hz"\n'
                       '[motion.surge]\namplitude = "90 mm"\nfrequency = "0.5 Hz"\n'
                       '[motion.yaw]\namplitude = "30 deg"\nfrequency = "1 Hz"\nphase = "90 deg"\n')
    ref = Motion.sinusoidal(cfg.hexapod, {"x": Sinusoid(0.09, 0.5), "yaw": Sinusoid(np.deg2rad(30), 1.0, np.pi / 2)},
                            duration=2.0, sample_rate=100.0)
    np.testing.assert_allclose(cfg.motion.pose, ref.pose, rtol=0, atol=1e-15)
    np.testing.assert_allclose(cfg.motion.pose_accel, ref.pose_accel, rtol=1e-13, atol=1e-13)


def test_round_trip_preset_is_identical():
    hexapod = presets.tanaka2015(neutral_height=0.2731)
    assert loads_config(dump_config(hexapod)).hexapod == hexapod


def test_round_trip_with_payloads_limits_and_loads():
    from hexadyn import ExternalLoad

    hexapod = (presets.tanaka2015()
               .with_payload(RigidBody(mass=1.3, com=[0.01, -0.02, 0.05], inertia=[[3e-3, 1e-4, 0], [1e-4, 2e-3, 0], [0, 0, 4e-3]], name="tool"))
               .with_payload(RigidBody.point_mass(0.7, [0.1, 0.0, 0.0], name="clamp"))
               .with_leg_limits([[0.15, 0.3 + 0.01 * i] for i in range(6)]))
    load = ExternalLoad(force=[1.0, 2.0, -3.0], moment=[0.1, 0, 0], point=[0.1, 0.2, 0.3], frame="platform", name="tool")
    text = dump_config(hexapod, gravity=[0.1, 0.0, -9.81], loads=[load], max_condition=1e5)
    cfg = loads_config(text)
    assert cfg.hexapod == hexapod
    assert isinstance(cfg.hexapod, Hexapod)
    np.testing.assert_array_equal(cfg.gravity, [0.1, 0.0, -9.81])
    assert cfg.max_condition == 1e5
    (back,) = cfg.loads
    np.testing.assert_array_equal(back.force, load.force)
    np.testing.assert_array_equal(back.point, load.point)
    assert back.frame == "platform" and back.name == "tool"


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.toml")), ids=lambda p: p.name)
def test_examples_load(path):
    cfg = load_config(path)
    assert cfg.motion is not None
    assert cfg.describe_motion()


def test_csv_motion_declared_units():
    cfg = load_config(EXAMPLES / "sampled_motion.toml")
    # poses.csv holds offsets in mm and deg; the first row is x = 0 mm, roll = 5 sin(0.3) deg
    assert cfg.motion.pose[0, 2] == pytest.approx(cfg.hexapod.neutral_height)
    assert cfg.motion.pose[0, 3] == pytest.approx(np.deg2rad(5 * np.sin(0.3)), abs=1e-8)
    (load,) = cfg.loads
    assert load.samples == cfg.motion.n_samples
    assert load.force[0, 2] == pytest.approx(-20.0)


@pytest.mark.parametrize(
    "text, pieces",
    [
        (HEAD + 'neutral_height = "90 kg"\n', ["<config>: hexapod.neutral_height (line 4)", "is not a length"]),
        (HEAD + "neutral_hieght = 3\n", ["hexapod.neutral_hieght (line 4)", "unknown key", "did you mean 'neutral_height'"]),
        ("schema_version = 1\n[hexapod\n", ["line 2", "TOML syntax error"]),
        (HEAD + "[hexapod.platform]\ncom = [1, 2]\n", ["hexapod.platform.com (line 5)", "expected 3 values"]),
        (HEAD + "[hexapod.platform]\nmass = -1\n", ["hexapod.platform.mass", "positive"]),
    ],
)
def test_error_messages_name_key_and_line(text, pieces):
    with pytest.raises(ConfigError) as info:
        loads_config(text)
    for piece in pieces:
        assert piece in str(info.value)
    assert "\n" not in str(info.value)


def test_every_problem_is_listed():
    text = HEAD + 'neutral_height = "1 kg"\n[hexapod.platform]\ncom = [1]\nmass = "2 s"\n'
    with pytest.raises(ConfigError) as info:
        loads_config(text, path="many.toml")
    assert len(info.value.problems) == 3
    assert "and 2 more problems" in str(info.value)
    assert all(p.startswith("many.toml: hexapod.") for p in info.value.problems)


def test_legs_and_actuator_sections_build_the_models():
    from hexadyn import Actuator, ActuatorLimits, Friction, HydraulicCylinder, LegModel

    cfg = load_config(EXAMPLES / "hydraulic_tanaka2015.toml")
    legs = cfg.hexapod.legs
    assert legs == LegModel(cylinder_mass=1.0, cylinder_com=0.07, cylinder_inertia=2.5e-3, piston_mass=0.45,
                            piston_com=0.09, piston_inertia=1.2e-3, name="assumed cylinder 32/18 mm")
    act = cfg.hexapod.actuator
    for got, want in ((act.hydraulic, HydraulicCylinder(bore=0.032, rod=0.018, back_pressure=3e5)),
                      (act.friction, Friction(viscous=40.0, coulomb=3.0, smoothing_speed=1e-3))):
        for name in ("bore", "rod", "back_pressure") if isinstance(got, HydraulicCylinder) else ("viscous", "coulomb", "smoothing_speed"):
            np.testing.assert_allclose(getattr(got, name), getattr(want, name), rtol=1e-14)
    assert (act.limits.force, act.limits.speed, act.limits.torque) == (500.0, 0.5, None)
    assert act.limits.pressure == pytest.approx(70e5) and act.limits.flow == pytest.approx(80e-3 / 60)
    assert isinstance(act.limits, ActuatorLimits)
    assert isinstance(act, Actuator)


def test_per_leg_values_and_electric_drive():
    cfg = loads_config(HEAD + '[legs]\ncylinder_mass = ["1 kg", "1.1 kg", "1.2 kg", "1.3 kg", "1.4 kg", "1.5 kg"]\n'
                       'cylinder_com = "5 cm"\n[actuator.electric]\nlead = "5 mm"\ngear_ratio = 2\n'
                       'motor_inertia = "1.2 kg*cm^2"\n[actuator.limits]\ntorque = "1.5 N*m"\nmotor_speed = "3000 rpm"\n')
    np.testing.assert_allclose(cfg.hexapod.legs.cylinder_mass, [1.0, 1.1, 1.2, 1.3, 1.4, 1.5])
    e = cfg.hexapod.actuator.electric
    assert e.lead[0] == pytest.approx(0.005) and e.gear_ratio[0] == 2.0 and e.motor_inertia[0] == pytest.approx(1.2e-4)
    assert cfg.hexapod.actuator.limits.motor_speed == pytest.approx(100 * np.pi)


def test_round_trip_with_legs_and_actuator():
    from hexadyn import Actuator, ActuatorLimits, ElectricActuator, Friction, LegModel

    hexapod = (presets.tanaka2015()
               .with_legs(LegModel(cylinder_mass=[1, 2, 3, 4, 5, 6], cylinder_com=0.05, piston_mass=0.3, piston_com=0.1,
                                   piston_inertia=1e-3, name="legs"))
               .with_actuator(Actuator(friction=Friction(viscous=10.0, coulomb=[1, 1, 1, 2, 2, 2]),
                                       electric=ElectricActuator(lead=0.004, gear_ratio=3.0, motor_inertia=1e-5),
                                       limits=ActuatorLimits(force=200.0, torque=0.8), name="drive")))
    assert loads_config(dump_config(hexapod)).hexapod == hexapod


@pytest.mark.parametrize(
    "snippet, message",
    [
        ('[legs]\npiston_mass = "-1 kg"\n', r"legs.piston_mass \(line \d+\): leg 1 is -1.0 kg; must be >= 0"),
        ('[legs]\ncylinder_com = "2 kg"\n', r"legs.cylinder_com \(line \d+\): '2 kg' is not a length"),
        ('[legs]\ncylinder_mass = [1, 2]\n', r"legs.cylinder_mass \(line \d+\): expected 6 values \(one mass per leg\)"),
        ('[legs]\npiston_weight = 1\n', r"legs.piston_weight \(line \d+\): unknown key; did you mean 'piston_inertia'|legs.piston_weight .*unknown key"),
        ('[actuator.hydraulic]\nbore = "20 mm"\nrod = "25 mm"\n', r"actuator.hydraulic.rod \(line \d+\): leg 1 rod 0.025 m must be smaller than the bore 0.02 m"),
        ('[actuator.hydraulic]\nbore = "32 mm"\n', r"actuator.hydraulic.rod.*missing \(required\)"),
        ('[actuator.hydraulic]\nbore = "32 mm"\nrod = "18 mm"\nback_pressure = "3 kg"\n', r"actuator.hydraulic.back_pressure \(line \d+\): '3 kg' is not a pressure"),
        ('[actuator.electric]\nlead = "5 mm"\nefficiency = 1.5\n', r"actuator.electric.efficiency \(line \d+\): leg 1 is 1.5; must be <= 1.0"),
        ('[actuator.hydraulic]\nbore = "32 mm"\nrod = "18 mm"\n[actuator.electric]\nlead = "5 mm"\n', r"actuator.*not both"),
        ('[actuator.limits]\nflow = "20 bar"\n', r"actuator.limits.flow \(line \d+\): '20 bar' is not a flow"),
        ('[actuator.friction]\nviscous = "40 N"\n', r"actuator.friction.viscous \(line \d+\): '40 N' is not a damping"),
    ],
)
def test_bad_legs_and_actuator_sections(snippet, message):
    with pytest.raises(ConfigError, match=message):
        loads_config(HEAD + snippet, path="rig.toml")


def test_a_loaded_config_pickles_with_its_lazy_motion():
    """Configs cross process boundaries (sweeps on a process pool): a sinusoidal motion kept to
    be built on use must pickle too, and build the same samples afterwards."""
    import pickle

    cfg = load_config(EXAMPLES / "tanaka2015_surge.toml")
    back = pickle.loads(pickle.dumps(cfg))
    assert back.motion_samples == cfg.motion_samples
    np.testing.assert_array_equal(next(back.motion_chunks(50)).pose, next(cfg.motion_chunks(50)).pose)
