"""Config loading in-process: units, presets, round trips, error messages."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexadyn import Hexapod, RigidBody, presets
from hexadyn.config import ConfigError, dump_config, load_config, loads_config

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"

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
