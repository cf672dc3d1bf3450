"""The [stiffness] config table: units, where each key lands, errors at the key, round trip."""

import numpy as np
import pytest

from hexadyn.io.config import ConfigError, dump_config, loads_config

BASE = """
schema_version = 1
[hexapod]
preset = "tanaka2015"
leg_limits = ["150 mm", "260 mm"]
[actuator.hydraulic]
bore = "32 mm"
rod = "18 mm"
"""


def test_keys_land_in_the_actuator_and_the_design_limits():
    cfg = loads_config(BASE + """
[stiffness]
leg_stiffness = ["5e7 N/m", "5e7 N/m", "4e7 N/m", "5e7 N/m", "5e7 N/m", "50 kN/mm"]
leg_damping = "80 N*s/m"
bulk_modulus = "1.4 GPa"
dead_volume = ["20 cm^3", "15 cm^3"]
cylinder_stroke = "100 mm"
min_frequency = "20 Hz"
min_stiffness = "1e5 N/m"
geometric = false
""")
    act = cfg.hexapod.actuator
    np.testing.assert_allclose(act.stiffness, [5e7, 5e7, 4e7, 5e7, 5e7, 5e7])
    np.testing.assert_allclose(act.damping, 80.0)
    np.testing.assert_allclose(act.hydraulic.bulk_modulus, 1.4e9)
    np.testing.assert_allclose(act.hydraulic.dead_volume, np.tile([2e-5, 1.5e-5], (6, 1)))
    np.testing.assert_allclose(act.hydraulic.stroke, 0.1)
    assert act.limits.min_frequency == 20.0 and cfg.design.limits.min_frequency == 20.0
    assert cfg.design.limits.min_stiffness == 1e5
    assert cfg.spec.stiffness.geometric is False
    again = loads_config(dump_config(cfg.hexapod))
    assert again.hexapod == cfg.hexapod


def test_strut_only_without_an_actuator_table():
    cfg = loads_config("schema_version = 1\n[hexapod]\npreset = \"tanaka2015\"\n[stiffness]\nleg_stiffness = \"2e5 N/m\"\n")
    np.testing.assert_allclose(cfg.hexapod.actuator.stiffness, 2e5)


@pytest.mark.parametrize("table, message", [
    ("leg_stiffness = \"-1 N/m\"", r"stiffness.leg_stiffness \(line \d+\): leg 1 .* must be > 0"),
    ("leg_stiffness = \"2 N\"", r"stiffness.leg_stiffness.*not a stiffness"),
    ("dead_volume = [1, 2, 3]", r"stiffness.dead_volume.*expected one volume, \[cap, rod\], or 6 rows"),
    ("bulk_modulus = \"0 Pa\"", r"stiffness.bulk_modulus.*must be > 0"),
    ("min_frequency = \"-1 Hz\"", r"stiffness.*min_frequency.*positive"),
    ("stifness = 1", r"stiffness.stifness.*unknown key"),
])
def test_errors_name_the_key(table, message):
    with pytest.raises(ConfigError, match=message):
        loads_config(BASE + "[stiffness]\n" + table + "\n")


def test_oil_column_needs_a_hydraulic_table():
    with pytest.raises(ConfigError, match=r"stiffness.bulk_modulus \(line \d+\): the oil column needs an \[actuator.hydraulic\]"):
        loads_config("schema_version = 1\n[hexapod]\npreset = \"tanaka2015\"\n[stiffness]\nbulk_modulus = \"1 GPa\"\n")
