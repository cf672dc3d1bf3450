"""``hexadyn simulate``: tracking and forward runs through the installed console script."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from _cli_helpers import run_hexadyn, run_many

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n'
MOTION = ('[motion]\nduration = "0.5 s"\nsample_rate = "500 Hz"\n'
          '[motion.surge]\namplitude = "90 mm"\nfrequency = "1 Hz"\n')
TRACKING = ('[simulation]\nkind = "tracking"\nlength_noise = "10 um"\nseed = 3\nsubsteps = 2\n'
            'initial_offset = ["0.5 mm", 0, 0, 0, 0, 0]\n'
            '[simulation.controller]\nkp = "2e4 N/m"\nkd = "300 N*s/m"\nki = "1000 N/(m*s)"\nfeedforward = "full"\n'
            '[simulation.servo]\nforce_limit = "22 N"\nspeed_limit = "1 m/s"\nbandwidth = "50 Hz"\n'
            '[[simulation.disturbance]]\nname = "tool"\nforce = ["0 N", "0 N", "-10 N"]\nframe = "platform"\n'
            'start = "0.2 s"\nstop = "0.3 s"\n')
FORWARD = '[simulation]\nkind = "forward"\nleg_forces = "inverse_dynamics"\nrtol = 1e-9\natol = 1e-11\n'
FORCES_CSV = "time_s,f1_N,f2_N,f3_N,f4_N,f5_N,f6_N\n" + "".join(f"{k * 0.05:.2f},{',' .join(['12'] * 6)}\n" for k in range(5))
FORWARD_FILE = ('[simulation]\nkind = "forward"\nleg_forces_file = "forces.csv"\ninterpolation = "linear"\n'
                'sample_rate = "200 Hz"\nmethod = "RK45"\n')

GOOD = {
    "tracking": (HEAD + MOTION + TRACKING, {}),
    "forward": (HEAD + MOTION + FORWARD, {}),
    "forward_file": (HEAD + FORWARD_FILE, {"forces.csv": FORCES_CSV}),
}

# name -> (config text, extra files, key named in the message, message fragment)
BAD = {
    "no_simulation": (HEAD + MOTION, {}, "simulation: missing", "needs a [simulation] table"),
    "unknown_key": (HEAD + MOTION + TRACKING.replace("kd =", "kdd ="), {}, "simulation.controller.kdd (line",
                    "did you mean 'kd'"),
    "wrong_dimension": (HEAD + MOTION + TRACKING.replace('"2e4 N/m"', '"2e4 N"'), {}, "simulation.controller.kp (line",
                        "is not a stiffness"),
    "bad_kind": (HEAD + MOTION + TRACKING.replace('"tracking"', '"trackign"'), {}, "simulation.kind (line",
                 "'tracking' or 'forward'"),
    "negative_gain": (HEAD + MOTION + TRACKING.replace('"300 N*s/m"', '"-300 N*s/m"'), {}, "simulation.controller.kd (line",
                      "must be >= 0"),
    "missing_motion": (HEAD + TRACKING, {}, "motion: missing", "kind = 'tracking' needs a [motion]"),
    "bad_feedforward": (HEAD + MOTION + TRACKING.replace('"full"', '"partial"'), {}, "simulation.controller.feedforward (line",
                        "'full', 'gravity' or 'none'"),
    "bad_bandwidth": (HEAD + MOTION + TRACKING.replace('"50 Hz"', '"-5 Hz"'), {}, "simulation.servo.bandwidth (line",
                      "must be > 0 Hz"),
    "disturbance_stop": (HEAD + MOTION + TRACKING.replace('"0.3 s"', '"0.1 s"'), {}, "simulation.disturbance[0].stop (line",
                         "must come after start"),
    "noise_dimension": (HEAD + MOTION + TRACKING.replace('"10 um"', '"10 N"'), {}, "simulation.length_noise (line",
                        "is not a length"),
    "forward_key_in_tracking": (HEAD + MOTION + TRACKING.replace("seed = 3\n", "seed = 3\nrtol = 1e-6\n"), {},
                                "simulation.rtol (line", "only used with kind = 'forward'"),
    "forward_forces_shape": (HEAD + MOTION + FORWARD.replace('"inverse_dynamics"', '["1 N", "2 N"]'), {},
                             "simulation.leg_forces (line", "expected 6 values"),
    "forward_no_end": (HEAD + '[simulation]\nkind = "forward"\nleg_forces = "10 N"\n', {}, "simulation (line",
                       "give duration (or t_span)"),
    "forward_file_missing": (HEAD + FORWARD_FILE, {}, "simulation.leg_forces_file (line", "forces.csv: no such file"),
    "forward_bad_method": (HEAD + MOTION + FORWARD + 'method = "Euler"\n', {}, "simulation.method (line",
                           "unknown integrator 'Euler'"),
    "forward_span_outside_motion": (HEAD + MOTION + FORWARD + 'duration = "2 s"\n', {}, "simulation.duration (line",
                                    "covers the motion's t = 0..0.5 s"),
}


def _write_case(folder: Path, text: str, files: dict) -> None:
    folder.mkdir()
    (folder / "sim.toml").write_text(text, encoding="utf-8")
    for name, content in files.items():
        (folder / name).write_text(content, encoding="utf-8")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Every good and bad case run concurrently, one subprocess each, plus one check of all bad files."""
    root = tmp_path_factory.mktemp("simulate")
    for name, (text, files) in GOOD.items():
        _write_case(root / name, text, files)
    for name, (text, files, _, _) in BAD.items():
        _write_case(root / name, text, files)
    jobs = [("simulate", f"{n}/sim.toml", "--out", f"{n}/out") for n in GOOD]
    jobs += [("simulate", f"{n}/sim.toml", "--out", f"{n}/out") for n in BAD]
    jobs += [("check", *[f"{n}/sim.toml" for n in BAD if n != "no_simulation"])]
    results = run_many(jobs, cwd=root, workers=8)
    names = list(GOOD) + list(BAD)
    return root, dict(zip(names, results)), results[-1]


def _summary(root, name):
    return json.loads((root / name / "out" / "summary.json").read_text())


def test_tracking_run_writes_files_and_columns(runs):
    root, res, _ = runs
    r = res["tracking"]
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # no progress bar off a terminal
    assert "tracking (full feed-forward)" in r.stdout
    out = root / "tracking" / "out"
    assert sorted(p.name for p in out.iterdir()) == ["config.toml", "motion.png", "simulation.csv", "summary.json",
                                                     "tracking.png"]
    assert sorted(p.name for p in (root / "tracking").iterdir()) == ["out", "sim.toml"]  # no temporary folder
    frame = pd.read_csv(out / "simulation.csv")
    assert len(frame) == 251
    pose = ["x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad"]
    cols = (["time_s"] + [f"desired_{c}" for c in pose] + pose + [f"error_{c}" for c in pose]
            + [f"{stem}_{i}_{u}" for i in range(1, 7) for stem, u in (("desired_length", "m"), ("length", "m"),
                                                                     ("length_error", "m"), ("force", "N"),
                                                                     ("command", "N"), ("feedforward", "N"))]
            + [f"saturated_{i}" for i in range(1, 7)])
    assert set(cols) <= set(frame.columns)
    assert set(np.unique(frame[[f"saturated_{i}" for i in range(1, 7)]].to_numpy())) <= {0, 1}
    np.testing.assert_allclose(frame.length_error_1_m, frame.length_1_m - frame.desired_length_1_m, atol=1e-15)
    s = _summary(root, "tracking")
    assert s["kind"] == "tracking" and s["status"] == "completed" and s["samples"] == 251
    assert s["legs"][0]["max_length_error_m"] == pytest.approx(frame.length_error_1_m.abs().max(), rel=1e-12)
    assert s["legs"][2]["peak_force_N"] == pytest.approx(frame.force_3_N.abs().max(), rel=1e-12)
    assert s["axes"]["x"]["max_error_m"] == pytest.approx(frame.error_x_m.abs().max(), rel=1e-12)
    assert s["saturation_time_s"] > 0  # the 22 N limit binds
    assert s["control_effort"]["peak_force_N"] <= 22.0 + 1e-9
    assert s["controller"]["ki_N_per_m_s"] == [1000.0] * 6 and s["servo"]["bandwidth_Hz"] == 50.0
    assert s["disturbances"][0]["force_N"] == [0.0, 0.0, -10.0] and s["disturbances"][0]["stop_s"] == pytest.approx(0.3)


def test_tracking_summary_matches_the_library(runs):
    """Same numbers as simulate_tracking called in-process on the same config."""
    from hexadyn import simulate_tracking
    from hexadyn.io.config import load_config

    root, _, _ = runs
    cfg = load_config(root / "tracking" / "sim.toml")
    sim = cfg.simulation
    res = simulate_tracking(cfg.hexapod, cfg.motion, controller=sim.controller, actuator=sim.servo, loads=cfg.loads,
                            disturbances=sim.disturbances, gravity=cfg.gravity, length_noise=sim.length_noise,
                            velocity_noise=sim.velocity_noise, seed=sim.seed, substeps=sim.substeps,
                            initial_pose=cfg.motion.pose[0] + np.asarray(sim.initial_offset))
    expected = res.summary()
    got = _summary(root, "tracking")
    for key in ("duration_s", "rms_length_error_m", "rms_force_N", "saturation_fraction"):
        assert got[key] == pytest.approx(expected[key], rel=1e-9, abs=1e-15), key
    for a in expected["axes"]:
        for k, v in expected["axes"][a].items():
            assert got["axes"][a][k] == pytest.approx(v, rel=1e-9, abs=1e-15), (a, k)
    for mine, theirs in zip(got["legs"], expected["legs"]):
        for k, v in theirs.items():
            assert mine[k] == pytest.approx(v, rel=1e-9, abs=1e-15), (mine["leg"], k)
    frame = pd.read_csv(root / "tracking" / "out" / "simulation.csv")
    np.testing.assert_allclose(frame[[f"command_{i}_N" for i in range(1, 7)]].to_numpy(), res.command, rtol=1e-12, atol=1e-9)
    np.testing.assert_array_equal(frame[[f"saturated_{i}" for i in range(1, 7)]].to_numpy().astype(bool), res.saturated)


def test_forward_playback_follows_the_motion(runs):
    root, res, _ = runs
    r = res["forward"]
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    out = root / "forward" / "out"
    assert sorted(p.name for p in out.iterdir()) == ["config.toml", "forward.png", "simulation.csv", "summary.json"]
    frame = pd.read_csv(out / "simulation.csv")
    assert len(frame) == 251  # the motion's samples
    for col in ("time_s", "desired_x_m", "x_m", "error_x_m", "desired_length_1_m", "length_1_m", "length_error_1_m",
                "speed_1_m_per_s", "force_1_N", "qw", "vx_m_per_s"):
        assert col in frame.columns
    s = _summary(root, "forward")
    assert s["kind"] == "forward" and s["status"] == "completed" and s["leg_forces"] == "inverse_dynamics"
    assert s["integrator"]["method"] == "DOP853" and s["integrator"]["rtol"] == 1e-9
    assert s["axes"]["x"]["max_error_m"] < 1e-8  # feed-forward playback over 0.5 s from the exact start
    assert s["axes"]["x"]["max_error_m"] == pytest.approx(frame.error_x_m.abs().max(), rel=1e-9)
    assert s["legs"][0]["peak_force_N"] == pytest.approx(frame.force_1_N.abs().max(), rel=1e-12)


def test_forward_constant_forces_from_file(runs):
    root, res, _ = runs
    r = res["forward_file"]
    assert r.returncode == 0, r.stderr
    frame = pd.read_csv(root / "forward_file" / "out" / "simulation.csv")
    s = _summary(root, "forward_file")
    assert s["leg_forces"] == "file" and s["t_span_s"] == [0.0, 0.2] and s["axes"] is None
    assert "desired_x_m" not in frame.columns
    np.testing.assert_allclose(frame[[f"force_{i}_N" for i in range(1, 7)]].to_numpy(), 12.0)
    if s["status"] == "completed":
        assert len(frame) == 41
    assert s["status"] in ("completed", "leg_limit", "singular")


def test_bad_suite_is_large_enough():
    assert len(BAD) >= 8


@pytest.mark.parametrize("name", list(BAD))
def test_bad_input(runs, name):
    root, res, _ = runs
    _, files, key, fragment = BAD[name]
    r = res[name]
    assert r.returncode == 2, (r.stdout, r.stderr)
    assert r.stdout == ""
    assert "Traceback" not in r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith(f"hexadyn: error: {name}/sim.toml: ")
    assert key in lines[0] and fragment in lines[0], lines[0]
    assert sorted(p.name for p in (root / name).iterdir()) == sorted(["sim.toml", *files])  # no out/, no temporary folder


def test_check_reports_simulation_problems(runs):
    _, _, check = runs
    assert check.returncode == 2
    lines = check.stderr.splitlines()
    assert len(lines) == len(BAD) - 1
    for name, (_, _, key, fragment) in BAD.items():
        if name != "no_simulation":
            mine = [ln for ln in lines if f"{name}/sim.toml" in ln]
            assert len(mine) == 1 and key in mine[0] and fragment in mine[0], (name, mine)


def test_examples_and_existing_output(tmp_path):
    track, fwd = tmp_path / "track", tmp_path / "fwd"
    (fwd).mkdir()
    (fwd / "keep.txt").write_text("mine")
    a, b = run_many([("simulate", EXAMPLES / "simulate_tracking_surge.toml", "--out", track, "--no-plots"),
                     ("simulate", EXAMPLES / "simulate_forward.toml", "--out", fwd)])
    assert a.returncode == 0, a.stderr
    s = json.loads((track / "summary.json").read_text())
    assert s["status"] == "completed" and s["disturbances"][0]["name"] == "tool force"
    assert s["rms_length_error_m"] < 1e-3
    assert sorted(p.name for p in track.iterdir()) == ["config.toml", "simulation.csv", "summary.json"]
    assert b.returncode == 2 and "folder exists and is not empty; pass --force" in b.stderr
    assert sorted(p.name for p in fwd.iterdir()) == ["keep.txt"]
    forced = run_hexadyn("simulate", EXAMPLES / "simulate_forward.toml", "--out", fwd, "--force")
    assert forced.returncode == 0, forced.stderr
    assert sorted(p.name for p in fwd.iterdir()) == ["config.toml", "forward.png", "keep.txt", "simulation.csv",
                                                     "summary.json"]
    assert json.loads((fwd / "summary.json").read_text())["status"] == "completed"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fwd", "track"]


def test_debug_shows_traceback(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(HEAD + MOTION + TRACKING.replace('"tracking"', '"bogus"'), encoding="utf-8")
    r = run_hexadyn("--debug", "simulate", bad, "--out", tmp_path / "out")
    assert r.returncode != 0 and "Traceback" in r.stderr and "ConfigError" in r.stderr
    assert not (tmp_path / "out").exists()
