"""The installed ``hexadyn`` console script, run in subprocesses: exit codes, messages, files."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pandas as pd
import pytest

from _cli_helpers import run_hexadyn, run_many

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n'
MOTION = '[motion]\nduration = "1 s"\nsample_rate = "100 Hz"\n[motion.surge]\namplitude = "90 mm"\nfrequency = "1 Hz"\n'
GOOD = HEAD + MOTION
JOINTS = "[[0.22, 0.04, 0.05], [-0.08, 0.21, 0.05], [-0.15, 0.17, 0.05], [-0.15, -0.17, 0.05], [-0.08, -0.21, 0.05], [0.22, -0.04, 0.05]]"
PJOINTS = "[[0.12, 0.13, -0.06], [0.05, 0.17, -0.06], [-0.17, 0.04, -0.06], [-0.17, -0.04, -0.06], [0.05, -0.17, -0.06], [0.12, -0.13, -0.06]]"

# name -> (config text or None for a missing file, extra files, key named, message fragment)
BAD = {
    "missing_file": (None, {}, "missing_file.toml", "no such file"),
    "toml_syntax": ("schema_version = 1\n[hexapod]\npreset = tanaka\n", {}, "line 3", "TOML syntax error"),
    "no_schema_version": ('[hexapod]\npreset = "tanaka2015"\n', {}, "schema_version", "missing"),
    "bad_schema_version": ('schema_version = 7\n[hexapod]\npreset = "tanaka2015"\n', {}, "schema_version", "not supported"),
    "unknown_top_key": (GOOD + "[motoin]\nduration = 1\n", {}, "motoin", "unknown key; did you mean 'motion'"),
    "unknown_nested_key": (HEAD + "neutral_hieght = 0.2\n" + MOTION, {}, "hexapod.neutral_hieght (line 4)", "did you mean 'neutral_height'"),
    "wrong_dimension": (HEAD + 'neutral_height = "90 kg"\n' + MOTION, {}, "hexapod.neutral_height (line 4)", "is not a length"),
    "unknown_unit": (HEAD + 'neutral_height = "90 blargs"\n' + MOTION, {}, "hexapod.neutral_height", "cannot read '90 blargs' as a length"),
    "nan_value": (HEAD + "neutral_height = nan\n" + MOTION, {}, "hexapod.neutral_height", "must be a finite length"),
    "vector_shape": (HEAD + "[hexapod.platform]\ncom = [0, 0]\n" + MOTION, {}, "hexapod.platform.com (line 5)", "expected 3 values"),
    "joints_shape": ('schema_version = 1\n[hexapod]\nneutral_height = 0.25\nbase_joints = [[0, 0, 0]]\nplatform_joints = '
                     + PJOINTS + '\n[hexapod.platform]\nmass = 4\ninertia = [0.04, 0.04, 0.08]\n' + MOTION,
                     {}, "hexapod.base_joints (line 4)", "expected 6 rows"),
    "incomplete_hexapod": ("schema_version = 1\n[hexapod]\nneutral_height = 0.25\nbase_joints = " + JOINTS + "\n" + MOTION,
                           {}, "hexapod", "without a preset, give platform_joints, platform"),
    "coincident_joints": ('schema_version = 1\n[hexapod]\nneutral_height = 0.25\nbase_joints = '
                          + JOINTS.replace("[-0.08, 0.21, 0.05]", "[0.22, 0.04, 0.05]") + "\nplatform_joints = " + PJOINTS
                          + '\n[hexapod.platform]\nmass = 4\ninertia = [0.04, 0.04, 0.08]\n' + MOTION,
                          {}, "hexapod.base_joints", "joints of legs 1 and 2 coincide"),
    "unknown_preset": ('schema_version = 1\n[hexapod]\npreset = "tanaka2016"\n' + MOTION, {}, "hexapod", "unknown preset 'tanaka2016'; valid presets: tanaka2015"),
    "negative_mass": (HEAD + "[hexapod.platform]\nmass = -4\n" + MOTION, {}, "hexapod.platform.mass", "positive"),
    "bad_inertia": (HEAD + "[hexapod.platform]\ninertia = [0.01, 0.01, 0.5]\n" + MOTION, {}, "hexapod.platform.inertia", "triangle inequality"),
    "wrong_type": (HEAD + '[motion]\nduration = true\nsample_rate = "100 Hz"\n[motion.surge]\namplitude = "9 mm"\nfrequency = "1 Hz"\n',
                   {}, "motion.duration", "got bool True"),
    "missing_sample_rate": (HEAD + '[motion]\nduration = "1 s"\n[motion.surge]\namplitude = "9 mm"\nfrequency = "1 Hz"\n',
                            {}, "motion", "needs sample_rate"),
    "axis_twice": (GOOD + '[motion.x]\namplitude = "9 mm"\nfrequency = "1 Hz"\n', {}, "motion", "x and surge both set the x axis"),
    "unknown_axis": (GOOD + '[motion.spin]\namplitude = "9 deg"\nfrequency = "1 Hz"\n', {}, "motion.spin", "unknown key"),
    "amplitude_angle_for_length": (HEAD + '[motion]\nduration = "1 s"\nsample_rate = "100 Hz"\n[motion.surge]\namplitude = "9 deg"\nfrequency = "1 Hz"\n',
                                   {}, "motion.surge[0].amplitude", "is not a length"),
    "motion_file_missing": (HEAD + '[motion]\nfile = "nope.csv"\n', {}, "motion.file", "nope.csv: no such file"),
    "motion_csv_not_number": (HEAD + '[motion]\nfile = "p.csv"\n',
                              {"p.csv": "time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n" + "".join(
                                  f"{k * 0.1},0,0,{'abc' if k == 4 else 0.25},0,0,0\n" for k in range(8))},
                              "motion.file", "column 'z_m', data row 5: not a finite number"),
    "motion_csv_no_unit": (HEAD + '[motion]\nfile = "p.csv"\n',
                           {"p.csv": "time_s,x,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n" + "".join(f"{k * 0.1},0,0,0.25,0,0,0\n" for k in range(8))},
                           "motion.file", "column 'x' has no unit"),
    "bad_frame": (GOOD + '[[load]]\nforce = [0, 0, -1]\nframe = "world"\n', {}, "load[0].frame", "'base' or 'platform'"),
    "load_force_and_file": (GOOD + '[[load]]\nforce = [0, 0, -1]\nfile = "l.csv"\n', {}, "load[0]", "not both"),
    "load_file_short": (GOOD + '[[load]]\nfile = "l.csv"\n', {"l.csv": "time_s,fz_N\n0,1\n0.5,2\n"}, "load[0].file", "covers t = 0..0.5 s"),
    "bad_units_table": ('schema_version = 1\n[units]\nlength = "kg"\n[hexapod]\npreset = "tanaka2015"\n', {}, "units", "not a length"),
    "payload_missing_mass": (GOOD + '[[payload]]\ncom = [0, 0, 0.1]\n', {}, "payload[0].mass", "missing"),
    "bad_gravity": (GOOD + 'gravity = "9.81 kg"\n', {}, "gravity", "is not an acceleration"),
    "height_and_pose": (HEAD + "neutral_height = 0.2\nneutral_pose = [0, 0, 0.2, 0, 0, 0]\n" + MOTION, {}, "hexapod", "not both"),
    "unreachable_pose": (HEAD + "leg_limits = [0.17, 0.22]\n" + MOTION, {}, "motion: sample", "needs length"),
    "singular_pose": (GOOD + "[analysis]\nmax_condition = 1.5\n", {}, "motion: sample 0", "singular"),
}


#: cases also run through ``hexadyn run --out`` (each a subprocess) to prove nothing is left behind
RUN_CASES = ("missing_file", "toml_syntax", "wrong_dimension", "motion_csv_not_number", "load_file_short",
             "unreachable_pose", "singular_pose")


@pytest.fixture(scope="module")
def bad_results(tmp_path_factory):
    """Every bad config checked by one ``hexadyn check`` per case-batch, and some by ``run``.

    Each case lives in its own folder; ``hexadyn check`` takes them all in one process (one
    start-up) and prints one stderr line per bad file, so lines are matched to cases by file.
    """
    root = tmp_path_factory.mktemp("bad")
    for name, (text, files, _, _) in BAD.items():
        folder = root / name
        folder.mkdir()
        if text is not None:
            (folder / f"{name}.toml").write_text(_hoist(text), encoding="utf-8")
        for fname, content in files.items():
            (folder / fname).write_text(content, encoding="utf-8")
    jobs = [("check", *[f"{n}/{n}.toml" for n in BAD])]
    jobs += [("run", f"{n}/{n}.toml", "--out", f"{n}/out") for n in RUN_CASES]
    check, *runs = run_many(jobs, cwd=root, workers=2)
    return root, check, dict(zip(RUN_CASES, runs))


def _hoist(text: str) -> str:
    """Move a trailing top-level ``gravity = ...`` line before the first table."""
    lines = text.splitlines()
    top = [ln for ln in lines if ln.startswith("gravity =")]
    rest = [ln for ln in lines if not ln.startswith("gravity =")]
    return "\n".join(rest[:1] + top + rest[1:]) + "\n"


def test_bad_suite_is_large_enough():
    assert len(BAD) >= 25


def _listing(root, name):
    return sorted(p.name for p in (root / name).iterdir())


def _expected_files(name):
    text, files, _, _ = BAD[name]
    return sorted([f"{name}.toml"] * (text is not None) + list(files))


@pytest.mark.parametrize("name", list(BAD))
def test_bad_config(bad_results, name):
    root, check, runs = bad_results
    _, _, key, fragment = BAD[name]
    assert check.returncode == 2
    assert "Traceback" not in check.stderr
    mine = [ln for ln in check.stderr.splitlines() if f"{name}/{name}.toml" in ln]
    assert len(mine) == 1, check.stderr  # exactly one line for this config
    line = mine[0]
    assert line.startswith("hexadyn: error: ")
    assert key in line
    assert fragment in line
    assert f"OK: {name}/{name}.toml" not in check.stdout
    assert _listing(root, name) == _expected_files(name)


def test_check_prints_one_line_per_bad_file(bad_results):
    _, check, _ = bad_results
    assert len(check.stderr.splitlines()) == len(BAD)


@pytest.mark.parametrize("name", RUN_CASES)
def test_bad_config_run_leaves_nothing(bad_results, name):
    root, _, runs = bad_results
    res = runs[name]
    _, _, key, fragment = BAD[name]
    assert res.returncode == 2, res.stderr
    assert res.stdout == ""
    assert len(res.stderr.splitlines()) == 1
    assert res.stderr.startswith("hexadyn: error: ") and key in res.stderr and fragment in res.stderr
    assert _listing(root, name) == _expected_files(name)  # no out/, no temporary folder


def test_version_help_presets():
    cmds = [("--version",), ("--help",), ("run", "--help"), ("check", "--help"), ("reproduce", "--help"),
            ("presets", "--help"), ("config", "dump", "--help"), ("presets",)]
    results = dict(zip(cmds, run_many(cmds)))
    from hexadyn import __version__

    assert results[("--version",)].stdout.strip() == f"hexadyn {__version__}"
    for cmd, res in results.items():
        assert res.returncode == 0, (cmd, res.stderr)
        assert res.stderr == ""
    for cmd in ("run", "check", "reproduce", "presets"):
        assert cmd in results[("--help",)].stdout
    assert "--out" in results[("run", "--help")].stdout and "--force" in results[("run", "--help")].stdout
    out = results[("presets",)].stdout.splitlines()
    assert len(out) == 1 and out[0].startswith("tanaka2015 ") and "Table 1" in out[0]


def test_usage_errors_are_one_line():
    results = run_many([("run",), ("bogus",), ("reproduce", "tanaka1999", "--out", "x")])
    for res in results:
        assert res.returncode == 2
        assert len(res.stderr.splitlines()) == 1 and res.stderr.startswith("hexadyn: error: ")
    assert "Missing argument 'CONFIG'" in results[0].stderr or "Missing argument" in results[0].stderr
    assert "No such command 'bogus'" in results[1].stderr
    assert "unknown paper 'tanaka1999'" in results[2].stderr


def test_check_describes_and_lists_every_problem(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(HEAD + 'neutral_height = "1 kg"\n[hexapod.platform]\ncom = [1]\n', encoding="utf-8")
    good, many = run_many([("check", EXAMPLES / "payload_and_loads.toml"), ("check", bad)])
    assert good.returncode == 0, good.stderr
    for piece in ("hexapod: tanaka2015 (preset tanaka2015)", "payload 1: 1.5 kg", "neutral length [mm]",
                  "gravity: (0, 0, -9.81) m/s^2", "yaw 20 deg at 0.5 Hz + yaw 5 deg at 2 Hz", "tool force",
                  "worst condition number", "is valid"):
        assert piece in good.stdout
    assert many.returncode == 2
    lines = many.stderr.splitlines()
    assert len(lines) == 2
    assert "hexapod.neutral_height (line 4)" in lines[0] and "hexapod.platform.com (line 6)" in lines[1]


def test_run_writes_outputs_and_protects_existing(tmp_path):
    out = tmp_path / "res"
    res = run_hexadyn("run", EXAMPLES / "tanaka2015_surge.toml", "--out", out)
    assert res.returncode == 0, res.stderr
    assert res.stderr == ""
    names = sorted(p.name for p in out.iterdir())
    assert names == ["config.toml", "forces.png", "legs.csv", "lengths.png", "speeds.png", "summary.json"]
    frame = pd.read_csv(out / "legs.csv")
    assert len(frame) == 401
    for col in ["time_s", "x_m", "yaw_rad", "condition_number"] + [f"{s}_{i}_{u}" for i in range(1, 7) for s, u in
                                                                   (("length", "m"), ("speed", "m_per_s"), ("force", "N"))]:
        assert col in frame.columns
    summary = json.loads((out / "summary.json").read_text())
    assert summary["samples"] == 401 and len(summary["legs"]) == 6
    leg = summary["legs"][0]
    for key in ("min_length_m", "max_length_m", "stroke_used_m", "peak_speed_m_per_s", "peak_force_N", "rms_force_N",
                "worst_condition_number"):
        assert key in leg
    assert leg["stroke_used_m"] == pytest.approx(frame["length_1_m"].max() - frame["length_1_m"].min())
    assert leg["peak_force_N"] == pytest.approx(frame["force_1_N"].abs().max())
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    again, broken = run_many([
        ("run", EXAMPLES / "tanaka2015_surge.toml", "--out", out),
        ("run", tmp_path / "missing.toml", "--out", out, "--force"),
    ])
    assert again.returncode == 2 and "folder exists and is not empty; pass --force" in again.stderr
    assert broken.returncode == 2 and "missing.toml: no such file" in broken.stderr
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before
    forced = run_hexadyn("run", EXAMPLES / "tanaka2015_surge.toml", "--out", out, "--force", "--no-plots")
    assert forced.returncode == 0, forced.stderr
    assert (out / "legs.csv").stat().st_mtime_ns > before["legs.csv"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["res"]  # no temporary folders left


def test_config_dump_round_trip(tmp_path):
    from hexadyn import presets
    from hexadyn.io.config import load_config

    path = tmp_path / "rig.toml"
    res, stdout = run_many([("config", "dump", "tanaka2015", "--neutral-height", "271.3 mm", "--out", path),
                            ("config", "dump", "--config", EXAMPLES / "payload_and_loads.toml")])
    assert res.returncode == 0, res.stderr
    from hexadyn.units import to_si

    assert load_config(path).hexapod == presets.tanaka2015(neutral_height=to_si("271.3 mm", "length"))
    assert stdout.returncode == 0 and stdout.stdout.startswith("# hexadyn config")
    copy = tmp_path / "copy.toml"
    copy.write_text(stdout.stdout)
    assert load_config(copy).hexapod == load_config(EXAMPLES / "payload_and_loads.toml").hexapod
    again = run_hexadyn("config", "dump", "tanaka2015", "--out", path)
    assert again.returncode == 2 and "file exists; pass --force" in again.stderr


def test_debug_shows_traceback(tmp_path):
    res = run_hexadyn("--debug", "check", tmp_path / "none.toml")
    assert res.returncode != 0
    assert "Traceback" in res.stderr and "ConfigError" in res.stderr
