"""``dump_config`` writes readable TOML: vectors and matrices inline, and loads back identically."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import numpy as np
import pytest

import hexadyn
from hexadyn.io.config import dump_config, load_config, loads_config
from hexadyn.io.toml_writer import dumps

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
CONFIGS = [p for p in sorted(EXAMPLES.glob("*.toml"))]
ONE_NUMBER = re.compile(r"^\s*[-+]?(\d|inf|nan)[\w.+-]*,?\s*$")


def _dump(cfg):
    return dump_config(cfg.hexapod, gravity=cfg.gravity, loads=[ld for ld in cfg.loads if ld.samples == 1],
                       max_condition=cfg.max_condition)


@pytest.mark.parametrize("path", CONFIGS, ids=lambda p: p.name)
def test_dump_round_trips_and_has_no_one_number_lines(path):
    cfg = load_config(path)
    text = _dump(cfg)
    back = loads_config(text)
    assert back.hexapod == cfg.hexapod
    assert np.array_equal(back.gravity, cfg.gravity)
    lonely = [line for line in text.splitlines() if ONE_NUMBER.match(line)]
    assert not lonely, lonely


def test_inertia_is_one_line_and_joints_one_row_per_line():
    text = dump_config(hexadyn.presets.tanaka2015())
    assert "inertia = [[0.0441, 0.0, 0.0], [0.0, 0.0441, 0.0], [0.0, 0.0, 0.0882]]" in text
    assert "neutral_pose = [0.0, 0.0, 0.25, 0.0, 0.0, 0.0]" in text
    assert "\n    [0.2214, 0.04, 0.05],\n" in text
    assert len(text.splitlines()) < 60


def test_writer_matches_tomllib():
    doc = {"a": 1, "b": [1.5, -2.0, float("inf")], "s": 'quote " back \\ tab \t', "t": True,
           "m": [[1.0, 2.0], [3.0, 4.0]] * 20, "key with space": "x",
           "tab": {"x": [0.1, 0.2], "sub": {"y": 0.30000000000000004}}, "rows": [{"n": "one"}, {"n": "two", "v": [1, 2]}]}
    assert tomllib.loads(dumps(doc)) == doc
