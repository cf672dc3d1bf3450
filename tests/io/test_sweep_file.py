"""Sweep files (hexadyn.io.config.sweep_file): units converted to SI, errors naming key and line."""

from __future__ import annotations

import numpy as np
import pytest

from hexadyn.io.config import ConfigError
from hexadyn.io.config.sweep_file import load_sweep


def test_load_sweep_units_and_errors(tmp_path):
    f = tmp_path / "s.toml"
    f.write_text('schema_version = 1\n[sweep]\nbackend = "serial"\n[sweep.fixed]\nneutral_height = "250 mm"\n'
                 'platform_spacing = "20 deg"\nstroke = "12 cm"\nfrequencies = ["0.5 Hz", 2]\n'
                 '[sweep.grid]\nbase_radius = ["200 mm", 0.3]\nplatform_radius = ["150 mm"]\nbase_spacing = ["15 deg"]\n'
                 '[sweep.pareto]\nminimize = ["condition_number"]\n')
    spec = load_sweep(f)
    assert spec.backend == "serial" and spec.minimize == ["condition_number"]
    assert spec.fixed["stroke"] == pytest.approx(0.12) and spec.fixed["frequencies"] == (0.5, 2.0)
    assert [p["base_radius"] for p in spec.parameters] == pytest.approx([0.2, 0.3])
    assert spec.parameters[0]["base_spacing"] == pytest.approx(np.deg2rad(15))
    bad = {
        'base_radius = ["200 kg"]': r"sweep\.grid\.base_radius\[0\].*not a length",
        'bore = ["1 mm"]': r"sweep\.grid\.bore.*unknown parameter",
        'base_radius = []': r"sweep\.grid\.base_radius.*non-empty list",
    }
    for line, match in bad.items():
        f.write_text(f'schema_version = 1\n[sweep]\n[sweep.fixed]\nneutral_height = 0.25\n[sweep.grid]\n{line}\n')
        with pytest.raises(ConfigError, match=match):
            load_sweep(f)
