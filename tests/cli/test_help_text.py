"""``hexadyn --help`` lists every command with its whole description (nothing cut with "...")."""

from __future__ import annotations

import os
import subprocess

import pytest

from _cli_helpers import hexadyn_exe

COMMANDS = ["presets", "check", "run", "reproduce", "workspace", "envelope", "sweep", "report", "simulate", "config",
            "export"]


@pytest.mark.parametrize("columns", ["80", "200"])
def test_help_shows_whole_descriptions(columns):
    env = dict(os.environ, COLUMNS=columns, NO_COLOR="1")
    r = subprocess.run([hexadyn_exe(), "--help"], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0, r.stderr
    listing = r.stdout.split("Commands:")[1]
    assert "..." not in listing, listing
    text = " ".join(listing.split())
    for cmd in COMMANDS:
        assert cmd in text.split()
    # whole first paragraphs, wrapped rather than cut
    assert "or every problem found (exit 2)." in text
    assert "write simulation.csv, summary.json, config.toml and PNG plots to OUT." in text


def test_subcommand_group_help_is_whole():
    env = dict(os.environ, COLUMNS="80", NO_COLOR="1")
    r = subprocess.run([hexadyn_exe(), "config", "--help"], capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0 and "..." not in r.stdout.split("Commands:")[1], r.stdout
