"""Numbers in messages print as plain numbers; articles agree with the word ("an acceleration")."""

from __future__ import annotations

import numpy as np
import pytest

import hexadyn
from hexadyn.errors import _plain
from hexadyn.io.config import ConfigError, loads_config


def test_plain_numbers():
    assert _plain(np.float64(0.1)) == "0.1"
    assert _plain(np.int64(3)) == "3"
    assert _plain(np.array([0.5, 1.0])) == "[0.5, 1.0]"
    assert _plain((np.float64(1.5), 2)) == "(1.5, 2)"
    assert _plain("abc") == "'abc'"


def test_motion_time_error_prints_plain_numbers():
    with pytest.raises(hexadyn.MotionError) as info:
        hexadyn.Motion.from_samples(np.array([0.0, 0.1, 0.1, 0.2]), np.zeros((4, 6)))
    assert "t = 0.1 s" in str(info.value)
    assert "np.float64" not in str(info.value)


def test_leg_length_error_prints_plain_numbers():
    h = hexadyn.presets.tanaka2015()
    lengths = np.tile(h.neutral_leg_lengths, (2, 1))
    lengths[1, 2] = -0.5
    with pytest.raises(ValueError) as info:
        hexadyn.forward_kinematics(h, lengths)
    assert "got -0.5" in str(info.value) and "np." not in str(info.value)


def test_per_leg_value_error_prints_plain_numbers():
    with pytest.raises(hexadyn.ModelError) as info:
        hexadyn.HydraulicCylinder(bore=np.full(6, 0.02), rod=np.full(6, 0.03))
    assert "np." not in str(info.value) and "0.03 m" in str(info.value)


def test_an_acceleration():
    text = 'schema_version = 1\ngravity = [0, 0, true]\n[hexapod]\npreset = "tanaka2015"\n'
    with pytest.raises(ConfigError) as info:
        loads_config(text)
    msg = str(info.value)
    assert "an acceleration" in msg and "a acceleration" not in msg
