"""Issue 11, part 6: every [analysis], [design] and [simulation] number is range-checked."""

from __future__ import annotations

import pytest

from _cli_helpers import run_hexadyn
from hexadyn.io.config import ConfigError, loads_config

HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n'


@pytest.mark.parametrize("table, key, value, rule", [
    ("analysis", "max_condition", "-1", "must be > 1"),
    ("analysis", "max_condition", "1", "must be > 1"),
    ("design", "max_condition", "0.5", "must be > 1"),
    ("design", "speed", '"-1 m/s"', "must be > 0 m/s"),
    ("design", "force", "0", "must be > 0 N"),
    ("design", "clearance", '"-2 mm"', "must be >= 0 m"),
    ("design", "base_max_angle", '"200 deg"', "must be <= 3.14159 rad"),
    ("design", "frequencies", "[1, -2]", "must be > 0 Hz"),
    ("design", "workspace_samples", "4", "must be >= 16"),
])
def test_out_of_range_settings_name_the_key(table, key, value, rule):
    with pytest.raises(ConfigError) as info:
        loads_config(f"{HEAD}[{table}]\n{key} = {value}\n")
    msg = str(info.value)
    assert f"{table}.{key}" in msg and rule in msg, msg


@pytest.mark.parametrize("key, value, rule", [
    ("length_noise", '"-1 mm"', "must be >= 0 m"),
    ("velocity_noise", "-0.1", "must be >= 0 m/s"),
    ("substeps", "0", "must be >= 1"),
    ("seed", "-3", "must be >= 0"),
    ("rtol", "0", "must be > 0"),
    ("atol", "-1e-9", "must be > 0"),
    ("max_step", '"-1 ms"', "must be > 0 s"),
    ("duration", '"0 s"', "must be > 0 s"),
    ("sample_rate", '"-5 Hz"', "must be > 0 Hz"),
])
def test_simulation_numbers_are_range_checked(key, value, rule):
    with pytest.raises(ConfigError) as info:
        loads_config(f'{HEAD}[simulation]\nkind = "tracking"\n{key} = {value}\n')
    msg = str(info.value)
    assert f"simulation.{key}" in msg and rule in msg, msg


def test_controller_and_servo_ranges():
    with pytest.raises(ConfigError, match=r"simulation.controller.kp.*must be >= 0"):
        loads_config(f'{HEAD}[simulation]\nkind = "tracking"\n[simulation.controller]\nkp = -5\n')
    with pytest.raises(ConfigError, match=r"simulation.servo.bandwidth.*must be > 0 Hz"):
        loads_config(f'{HEAD}[simulation]\nkind = "tracking"\n[simulation.servo]\nbandwidth = "0 Hz"\n')


def test_cli_check_refuses_negative_max_condition_and_blames_the_key(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(f"{HEAD}[analysis]\nmax_condition = -1\n[motion]\nduration = \"1 s\"\nsample_rate = \"50 Hz\"\n"
                    "[motion.surge]\namplitude = \"10 mm\"\nfrequency = \"1 Hz\"\n")
    proc = run_hexadyn("check", path)
    assert proc.returncode == 2
    assert "analysis.max_condition (line 5): must be > 1" in proc.stderr
    assert "motion" not in proc.stderr
