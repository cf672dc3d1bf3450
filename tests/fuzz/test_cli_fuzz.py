"""Fuzz the command line: generated configs with one mutation each.

A valid config is built as a Python dict; hypothesis picks one mutation (a wrong type, a
wrong or unknown unit, a value out of range, a vector of the wrong shape, a missing key, an
unknown key, or a problem with a file) and runs ``hexadyn check`` and ``hexadyn run`` on it,
in-process (``hexadyn.cli.main``, the console script's entry point; a few subprocess runs in
tests/cli cover the script itself).  The contract: a malformed input exits 2 with at most
three lines on stderr that name the config file and the key, nothing else fails, and no file
or folder is left behind.
"""

from __future__ import annotations

import copy
import math
import os
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import warnings

import numpy as np

from _cli_helpers import run_cli as _run_cli


def run_cli(*args, cwd):
    """The CLI in-process, with numpy's default floating-point handling (the tests' conftest
    makes overflow raise; a user's shell does not)."""
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        return _run_cli(*args, cwd=cwd)

BASE = {
    "schema_version": 1,
    "gravity": "9.81 m/s^2",
    "hexapod": {
        "preset": "tanaka2015",
        "neutral_height": "250 mm",
        "platform": {"mass": "4 kg", "com": [0, 0, "10 mm"]},
    },
    "motion": {
        "duration": "0.5 s",
        "sample_rate": "40 Hz",
        "fade_in": "0.1 s",
        "surge": {"amplitude": "20 mm", "frequency": "1 Hz", "phase": "0 deg", "offset": "1 mm"},
    },
    "analysis": {"max_condition": 1e6},
    "load": [{"force": [0, 0, "-5 N"], "point": ["10 mm", 0, 0], "frame": "base"}],
    "payload": [{"mass": "1 kg", "com": [0, 0, "30 mm"]}],
}

#: key path -> (dimension, rule): the values a mutation can break.  rule "pos" = must be > 0,
#: "nonneg" = >= 0, "any" = any finite value, "cond" = > 1.
LEAVES = {
    ("gravity",): ("acceleration", "any"),
    ("hexapod", "neutral_height"): ("length", "any"),
    ("hexapod", "platform", "mass"): ("mass", "pos"),
    ("motion", "duration"): ("time", "pos"),
    ("motion", "sample_rate"): ("frequency", "pos"),
    ("motion", "fade_in"): ("time", "nonneg"),
    ("motion", "surge", "amplitude"): ("length", "any"),
    ("motion", "surge", "frequency"): ("frequency", "nonneg"),
    ("motion", "surge", "phase"): ("angle", "any"),
    ("analysis", "max_condition"): ("dimensionless", "cond"),
    ("payload", 0, "mass"): ("mass", "pos"),
}
#: Other names an error about a key may use instead (a value that makes the pose singular is
#: reported on the pose or the motion; issue 11 adds the key that drives it).
ALIASES = {
    ("hexapod", "neutral_height"): ("hexapod.neutral_pose", "hexapod: "),
    ("motion", "surge", "amplitude"): ("motion: ", "motion (line"),
    ("motion", "surge", "frequency"): ("motion: ", "motion (line"),
    ("motion", "surge", "phase"): ("motion: ", "motion (line"),
    ("gravity",): ("motion: ",),
}
#: Values so large that only these keys must refuse them (the rest may give huge, finite results).
HUGE_FAILS = {("motion", "duration"), ("motion", "sample_rate"), ("analysis", "max_condition")}
VECTORS = {
    ("hexapod", "platform", "com"): 3,
    ("load", 0, "force"): 3,
    ("load", 0, "point"): 3,
    ("payload", 0, "com"): 3,
}
REQUIRED = [("schema_version",), ("motion", "sample_rate"), ("motion", "surge", "frequency"),
            ("motion", "surge", "amplitude"), ("payload", 0, "mass"), ("hexapod", "preset")]
TABLES = [(), ("hexapod",), ("hexapod", "platform"), ("motion",), ("motion", "surge"), ("analysis",), ("load", 0),
          ("payload", 0)]
WRONG_UNIT = {"length": "5 kg", "mass": "5 m", "time": "5 m", "frequency": "5 kg", "angle": "5 m",
              "acceleration": "5 N", "dimensionless": "5 mm", "stiffness": "5 kg", "damping": "5 m",
              "pressure": "5 m", "volume": "5 kg"}
BIG = 10**400  # a TOML integer no float can hold


def to_toml(data: dict) -> str:
    """A minimal TOML writer for the shapes used here (tables, arrays of tables, scalars, lists)."""
    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, float):
            return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
        if isinstance(v, int):
            return str(v)
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        if isinstance(v, dict):
            return "{" + ", ".join(f"{k} = {value(x)}" for k, x in v.items()) + "}"
        raise TypeError(v)

    lines: list[str] = []

    def table(d, prefix):
        scalars = {k: v for k, v in d.items() if not isinstance(v, dict)
                   and not (isinstance(v, list) and v and all(isinstance(x, dict) for x in v))}
        if prefix:
            lines.append(f"[{'.'.join(prefix)}]")
        lines.extend(f"{k} = {value(v)}" for k, v in scalars.items())
        for k, v in d.items():
            if isinstance(v, dict):
                table(v, prefix + [k])
            elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
                for item in v:
                    lines.append(f"[[{'.'.join(prefix + [k])}]]")
                    lines.extend(f"{kk} = {value(vv)}" for kk, vv in item.items())

    table(data, [])
    return "\n".join(lines) + "\n"


def _parent(data, path):
    node = data
    for p in path[:-1]:
        node = node[p]
    return node


def _key_text(path) -> str:
    """How the CLI names a key: ``payload[0].mass``."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (("." if out else "") + p)
    return out


def mutations(leaves=LEAVES, vectors=VECTORS, required=REQUIRED, tables=TABLES, huge=HUGE_FAILS):
    """(description, key path, bad value (KeyError: delete the key), must_fail)."""
    out = []
    for path, (dim, rule) in leaves.items():
        for bad in (True, "abc", [1, 2], {"a": 1}):
            out.append((f"type {path} = {bad!r}", path, bad, True))
        out.append((f"unit {path}", path, WRONG_UNIT[dim], True))
        out.append((f"unknown unit {path}", path, "5 blargs", dim != "dimensionless"))
        out.append((f"complex {path}", path, "1+2j", True))
        for bad in (float("nan"), float("inf"), -float("inf"), BIG, -BIG):
            out.append((f"range {path} = {bad!r:.12}", path, bad, True))
        for bad, fails in ((-1.0, rule in ("pos", "nonneg", "cond")), (0, rule in ("pos", "cond")),
                           (1e300, path in huge and path[-1] != "max_condition"),
                           (1, rule == "cond")):
            out.append((f"range {path} = {bad!r}", path, bad, fails))
    for path, n in vectors.items():
        out.append((f"shape {path} short", path, [0] * (n - 1), True))
        out.append((f"shape {path} long", path, [0] * (n + 1), True))
        out.append((f"shape {path} nested", path, [[0, 0, 0]] * n, True))
        out.append((f"shape {path} scalar", path, 0, True))
        out.append((f"type {path} strings", path, ["a", "b", "c"], True))
        out.append((f"range {path} nan", path, [0, float("nan"), 0], True))
        out.append((f"range {path} big", path, [0, BIG, 0], True))
    for path in required:
        out.append((f"missing {path}", path, KeyError, True))
    for path in tables:
        out.append((f"unknown key in {path}", path + ("sampel_rate",), "1 Hz", True))
    return out


MUTATIONS = mutations()
FILE_PROBLEMS = ["missing", "directory", "empty", "binary", "not_toml", "motion_file_missing", "motion_file_garbage",
                 "load_file_empty", "huge_samples"]


def apply(path, value, base=BASE):
    data = copy.deepcopy(base)
    parent = _parent(data, path)
    if value is KeyError:
        del parent[path[-1]]
        if path == ("hexapod", "preset"):  # without a preset the hexapod needs its joints
            pass
    else:
        parent[path[-1]] = value
    return data


def check_failure(code, err, config_name, key, must_fail, listing_before, folder, aliases=()):
    lines = [ln for ln in err.splitlines() if ln.strip()]
    if code == 0:
        assert not must_fail, f"accepted: {err}"
        return
    assert code == 2, f"exit {code}: {err}"
    assert "Traceback" not in err and "internal error" not in err, err
    assert 1 <= len(lines) <= 3, err
    assert config_name in err, f"file not named: {err}"
    if key:
        plain = err.replace("[0]", "")
        assert any(k.replace("[0]", "") in plain for k in (key, *aliases)), f"key {key!r} not named: {err}"
    assert sorted(os.listdir(folder)) == listing_before, f"left behind: {sorted(os.listdir(folder))}"


def _write_case(folder: Path, problem: str) -> tuple[str, str | None, bool]:
    """Write a config with a file problem; (config name, key named, must fail)."""
    good = to_toml(BASE)
    name = "rig.toml"
    if problem == "missing":
        return name, None, True
    if problem == "directory":
        (folder / name).mkdir()
        return name, None, True
    if problem == "empty":
        (folder / name).write_text("", encoding="utf-8")
        return name, "schema_version", True
    if problem == "binary":
        (folder / name).write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe" * 20)
        return name, None, True
    if problem == "not_toml":
        (folder / name).write_text(good + "motion = [\n", encoding="utf-8")
        return name, "TOML", True
    if problem == "huge_samples":
        data = copy.deepcopy(BASE)
        data["motion"]["duration"] = "1e5 s"
        data["motion"]["sample_rate"] = "100 kHz"
        (folder / name).write_text(to_toml(data), encoding="utf-8")
        return name, "motion", True
    data = copy.deepcopy(BASE)
    if problem.startswith("motion_file"):
        data["motion"] = {"file": "poses.csv"}
        if problem == "motion_file_garbage":
            (folder / "poses.csv").write_bytes(b"\x00\x01\x02garbage\xff\n" * 5)
        (folder / name).write_text(to_toml(data), encoding="utf-8")
        return name, "motion.file", True
    if problem == "load_file_empty":
        data["load"] = [{"file": "loads.csv"}]
        (folder / "loads.csv").write_text("", encoding="utf-8")
        (folder / name).write_text(to_toml(data), encoding="utf-8")
        return name, "load[0].file", True
    raise AssertionError(problem)


def test_base_config_is_valid(tmp_path):
    (tmp_path / "rig.toml").write_text(to_toml(BASE), encoding="utf-8")
    code, out, err = run_cli("check", "rig.toml", cwd=tmp_path)
    assert code == 0, err
    assert "OK: rig.toml is valid" in out


@settings(max_examples=70, deadline=None, suppress_health_check=list(HealthCheck))
@given(mutation=st.sampled_from(MUTATIONS))
def test_check_contract(mutation):
    _, path, value, must_fail = mutation
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "rig.toml").write_text(to_toml(apply(path, value)), encoding="utf-8")
        before = sorted(os.listdir(folder))
        code, _, err = run_cli("check", "rig.toml", cwd=folder)
        key = _key_text(path[:-1] if value is KeyError and len(path) > 1 else path)
        check_failure(code, err, "rig.toml", key, must_fail, before, folder, ALIASES.get(path, ()))


@settings(max_examples=25, deadline=None, suppress_health_check=list(HealthCheck))
@given(mutation=st.sampled_from(MUTATIONS))
def test_run_contract_leaves_nothing(mutation):
    _, path, value, must_fail = mutation
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "rig.toml").write_text(to_toml(apply(path, value)), encoding="utf-8")
        before = sorted(os.listdir(folder))
        code, _, err = run_cli("run", "rig.toml", "--out", "a/b/out", "--no-plots", cwd=folder)
        if code == 0:
            assert not must_fail, err
            assert (folder / "a" / "b" / "out" / "summary.json").is_file()
            return
        key = _key_text(path[:-1] if value is KeyError and len(path) > 1 else path)
        check_failure(code, err, "rig.toml", key, must_fail, before, folder, ALIASES.get(path, ()))


@pytest.mark.parametrize("problem", FILE_PROBLEMS)
@pytest.mark.parametrize("command", ["check", "run"])
def test_file_problems(tmp_path, problem, command):
    name, key, must_fail = _write_case(tmp_path, problem)
    before = sorted(os.listdir(tmp_path))
    args = ("check", name) if command == "check" else ("run", name, "--out", "a/b/out", "--no-plots")
    code, _, err = run_cli(*args, cwd=tmp_path)
    check_failure(code, err, name, key, must_fail, before, tmp_path)


# -- hexadyn modes (the stiffness and modal analysis; a command the first fuzz never saw) ------
MODES_BASE = {
    "schema_version": 1,
    "hexapod": {"preset": "tanaka2015", "neutral_height": "250 mm", "leg_limits": ["150 mm", "260 mm"]},
    "legs": {"cylinder_mass": "1.0 kg", "cylinder_com": "70 mm", "cylinder_inertia": "2.5e3 kg*mm^2",
             "piston_mass": "0.45 kg", "piston_com": "90 mm", "piston_inertia": "1.2e3 kg*mm^2"},
    "actuator": {"hydraulic": {"bore": "32 mm", "rod": "18 mm"}},
    "stiffness": {"leg_stiffness": "60 kN/mm", "leg_damping": "150 N*s/m", "bulk_modulus": "1.2 GPa",
                  "dead_volume": ["15 cm^3", "12 cm^3"], "min_frequency": "150 Hz"},
    "motion": {"duration": "0.5 s", "sample_rate": "20 Hz", "heave": {"amplitude": "10 mm", "frequency": "0.5 Hz"}},
}
MODES_LEAVES = {
    ("stiffness", "leg_stiffness"): ("stiffness", "pos"),
    ("stiffness", "leg_damping"): ("damping", "nonneg"),
    ("stiffness", "bulk_modulus"): ("pressure", "pos"),
    ("stiffness", "min_frequency"): ("frequency", "nonneg"),
    ("actuator", "hydraulic", "bore"): ("length", "pos"),
    ("legs", "piston_mass"): ("mass", "nonneg"),
    ("motion", "duration"): ("time", "pos"),
}
MODES_VECTORS = {("stiffness", "dead_volume"): 2}
MODES_REQUIRED = [("stiffness",), ("hexapod", "preset"), ("actuator", "hydraulic", "bore")]
MODES_TABLES = [(), ("stiffness",), ("actuator", "hydraulic"), ("legs",)]
#: A value that leaves the legs without a working oil column or platform stiffness is
#: reported on the table that needs it.
MODES_ALIASES = {("stiffness", "leg_stiffness"): ("stiffness",), ("stiffness", "bulk_modulus"): ("stiffness",),
                 ("actuator", "hydraulic", "bore"): ("actuator.hydraulic", "stiffness"),
                 ("legs", "piston_mass"): ("legs",), ("motion", "duration"): ("motion",)}
MODES_MUTATIONS = [(d, p, v, fails and not (p == ("stiffness", "dead_volume") and v == 0))  # one volume for both sides
                   for d, p, v, fails in mutations(MODES_LEAVES, MODES_VECTORS, MODES_REQUIRED, MODES_TABLES,
                                                   {("motion", "duration")})]


def test_modes_base_config_is_valid(tmp_path):
    (tmp_path / "rig.toml").write_text(to_toml(MODES_BASE), encoding="utf-8")
    code, out, err = run_cli("modes", "rig.toml", "--out", "out", "--no-plots", cwd=tmp_path)
    assert code == 0, err
    assert (tmp_path / "out" / "modes.json").is_file()


@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(mutation=st.sampled_from(MODES_MUTATIONS))
def test_modes_contract_leaves_nothing(mutation):
    _, path, value, must_fail = mutation
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "rig.toml").write_text(to_toml(apply(path, value, MODES_BASE)), encoding="utf-8")
        before = sorted(os.listdir(folder))
        code, _, err = run_cli("modes", "rig.toml", "--out", "a/b/out", "--no-plots", cwd=folder)
        if code == 0:
            assert not must_fail, err
            assert (folder / "a" / "b" / "out" / "modes.json").is_file()
            return
        key = _key_text(path[:-1] if value is KeyError and len(path) > 1 else path)
        check_failure(code, err, "rig.toml", key, must_fail, before, folder, MODES_ALIASES.get(path, ()))


@pytest.mark.parametrize("problem", ["missing", "directory", "empty", "binary", "not_toml", "huge_samples"])
def test_modes_file_problems(tmp_path, problem):
    name, key, must_fail = _write_case(tmp_path, problem)
    before = sorted(os.listdir(tmp_path))
    code, _, err = run_cli("modes", name, "--out", "a/b/out", "--no-plots", cwd=tmp_path)
    check_failure(code, err, name, key, must_fail, before, tmp_path)


# -- the other commands that read a config: workspace, envelope, simulate, report, export ------
DESIGN = {"stroke": ["150 mm", "260 mm"], "speed": "0.5 m/s", "force": "300 N", "base_max_angle": "60 deg",
          "platform_max_angle": "60 deg", "clearance": "10 mm", "frequencies": ["1 Hz"], "axes": ["x"],
          "workspace_samples": 4096}
SIMULATION = {"kind": "tracking", "length_noise": "0 um", "velocity_noise": "0 m/s", "seed": 0, "substeps": 2,
              "controller": {"kp": "2e4 N/m", "kd": "300 N*s/m", "ki": "0 N/(m*s)"}}
OTHER_BASE = dict(copy.deepcopy(BASE), design=DESIGN, simulation=SIMULATION)
#: command -> its arguments after the config (the output inside folders it must not leave behind).
OTHER_COMMANDS = {
    "workspace": ("--out", "a/b/out", "--no-plots"),
    "envelope": ("--out", "a/b/out", "--no-plots"),
    "simulate": ("--out", "a/b/out", "--no-plots"),
    "report": ("--out", "a/b/report.html"),
    "export mjcf": ("--out", "a/b/hexapod.xml"),
    "config dump --config": ("--out", "a/b/full.toml"),
}
OTHER_LEAVES = {**LEAVES, ("design", "clearance"): ("length", "nonneg"),
                ("design", "base_max_angle"): ("angle", "pos"),
                ("simulation", "length_noise"): ("length", "nonneg"),
                ("simulation", "controller", "kp"): ("stiffness", "nonneg")}
OTHER_MUTATIONS = mutations(leaves=OTHER_LEAVES,
                            vectors={**VECTORS, ("design", "stroke"): 2},
                            tables=TABLES + [("design",), ("simulation",), ("simulation", "controller")])


@pytest.mark.parametrize("command", sorted(OTHER_COMMANDS))
def test_other_commands_accept_the_base_config(tmp_path, command):
    (tmp_path / "rig.toml").write_text(to_toml(OTHER_BASE), encoding="utf-8")
    code, _, err = run_cli(*command.split(), "rig.toml", *OTHER_COMMANDS[command], cwd=tmp_path)
    assert code == 0, err
    assert (tmp_path / "a" / "b").is_dir()


@pytest.mark.parametrize("command", sorted(OTHER_COMMANDS))
@settings(max_examples=6, deadline=None, suppress_health_check=list(HealthCheck))
@given(mutation=st.sampled_from(OTHER_MUTATIONS))
def test_other_commands_contract_leaves_nothing(command, mutation):
    """A malformed config exits 2 naming the file and the key, and leaves nothing behind; a
    mutation of a table the command does not read may be accepted (the value is then unused
    or valid for it), but never with another exit status."""
    _, path, value, must_fail = mutation
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        (folder / "rig.toml").write_text(to_toml(apply(path, value, OTHER_BASE)), encoding="utf-8")
        before = sorted(os.listdir(folder))
        code, _, err = run_cli(*command.split(), "rig.toml", *OTHER_COMMANDS[command], cwd=folder)
        if code == 0:
            return
        key = _key_text(path[:-1] if value is KeyError and len(path) > 1 else path)
        check_failure(code, err, "rig.toml", key, False, before, folder, ALIASES.get(path, ()) + ("motion", "design"))


@pytest.mark.parametrize("problem", ["missing", "directory", "empty", "binary", "not_toml"])
@pytest.mark.parametrize("command", sorted(OTHER_COMMANDS))
def test_other_commands_file_problems(tmp_path, problem, command):
    name, key, must_fail = _write_case(tmp_path, problem)
    before = sorted(os.listdir(tmp_path))
    code, _, err = run_cli(*command.split(), name, *OTHER_COMMANDS[command], cwd=tmp_path)
    check_failure(code, err, name, key, must_fail, before, tmp_path)
