"""``hexadyn workspace``, ``hexadyn envelope`` and ``hexadyn sweep``, run as installed scripts."""

from __future__ import annotations

import json

import pandas as pd
import pytest

from _cli_helpers import run_many

HEAD = 'schema_version = 1\n[hexapod]\npreset = "tanaka2015"\n'
DESIGN = ('[design]\nstroke = ["150 mm", "260 mm"]\nspeed = "0.3 m/s"\nforce = "300 N"\n'
          'frequencies = ["0.5 Hz", "2 Hz"]\naxes = ["surge", "yaw"]\nworkspace_samples = 4096\n')
SWEEP = ('schema_version = 1\n[sweep]\nbackend = "serial"\n[sweep.fixed]\nneutral_height = "250 mm"\n'
         'platform_spacing = "20 deg"\nstroke = "120 mm"\nspeed = "0.3 m/s"\nforce = "300 N"\nfrequencies = ["1 Hz"]\n'
         'envelope_axes = ["x"]\nworkspace_samples = 2048\n[sweep.grid]\nbase_radius = ["200 mm", "300 mm"]\n'
         'platform_radius = ["150 mm", "0 mm"]\nbase_spacing = ["15 deg"]\n'
         '[sweep.pareto]\nmaximize = ["workspace_volume_m3"]\nminimize = ["condition_number"]\n')

# name -> (args builder, file name, file text, fragments expected in stderr)
BAD = {
    "stroke_dimension": ("workspace", "c.toml", HEAD + DESIGN.replace('"260 mm"', '"260 kg"'),
                         ["c.toml: design.stroke (line 5)[1]", "is not a length"]),
    "no_stroke": ("workspace", "c.toml", HEAD, ["c.toml: design: workspace: needs a maximum leg length"]),
    "unknown_design_key": ("envelope", "c.toml", HEAD + DESIGN + "strok = 1\n", ["design.strok", "did you mean 'stroke'"]),
    "bad_axis": ("envelope", "c.toml", HEAD + DESIGN.replace('"yaw"', '"spin"'), ["design", "unknown axis 'spin'"]),
    "sweep_unknown_parameter": ("sweep", "s.toml", SWEEP.replace("base_spacing", "bore"),
                                ["s.toml: sweep.grid.bore[0]", "unknown parameter"]),
    "sweep_bad_unit": ("sweep", "s.toml", SWEEP.replace('"200 mm"', '"200 kg"'), ["sweep.grid.base_radius[0]", "is not a length"]),
    "sweep_pareto_column": ("sweep", "s.toml", SWEEP.replace('"condition_number"', '"cost"'), ["sweep.pareto: no column(s) cost"]),
    "sweep_backend": ("sweep-threads", "s.toml", SWEEP, ["--backend: expected one of serial, process, dask, got 'threads'"]),
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Every command line of this module, run concurrently once."""
    root = tmp_path_factory.mktemp("design_cli")
    (root / "design.toml").write_text(HEAD + DESIGN)
    (root / "sweep.toml").write_text(SWEEP)
    (root / "full").mkdir()
    (root / "full" / "old.txt").write_text("x")
    jobs = {
        "workspace": ["workspace", root / "design.toml", "--out", root / "ws"],
        "envelope": ["envelope", root / "design.toml", "--out", root / "env"],
        "sweep": ["sweep", root / "sweep.toml", "--out", root / "sw"],
        "sweep_process": ["sweep", root / "sweep.toml", "--out", root / "swp", "--backend", "process", "--workers", "2"],
        "not_empty": ["envelope", root / "design.toml", "--out", root / "full"],
    }
    for name, (cmd, fname, text, _) in BAD.items():
        d = root / name
        d.mkdir()
        (d / fname).write_text(text)
        args = [cmd.split("-")[0], d / fname, "--out", d / "out"]
        if cmd == "sweep-threads":
            args += ["--backend", "threads"]
        jobs[name] = args
    results = dict(zip(jobs, run_many(list(jobs.values()), cwd=root, workers=4)))
    return root, results


def test_workspace_outputs(runs):
    root, res = runs
    r = res["workspace"]
    assert r.returncode == 0, r.stderr
    assert "workspace of tanaka2015:" in r.stdout and "inscribed sphere radius" in r.stdout and r.stderr == ""
    out = root / "ws"
    assert sorted(p.name for p in out.iterdir()) == ["condition_map_z.png", "travel_ranges.csv", "workspace.json",
                                                     "workspace_points.csv", "workspace_slice_y.png", "workspace_slice_z.png"]
    s = json.loads((out / "workspace.json").read_text())
    assert s["volume_m3"] > 0 and 0 < s["relative_error"] < 0.1 and s["neutral_pose_feasible"]
    assert set(s["travel_ranges"]) == {"x", "y", "z", "roll", "pitch", "yaw"}
    assert s["travel_ranges"]["yaw"]["unit"] == "rad" and s["inscribed_sphere_radius_m"] > 0
    tr = pd.read_csv(out / "travel_ranges.csv")
    assert list(tr.columns) == ["axis", "min", "max", "unit"] and (tr["min"] < 0).all() and (tr["max"] > 0).all()
    assert list(pd.read_csv(out / "workspace_points.csv").columns) == ["x_m", "y_m", "z_m"]
    assert (out / "workspace_slice_z.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_envelope_outputs(runs):
    root, res = runs
    r = res["envelope"]
    assert r.returncode == 0, r.stderr
    assert "motion envelope of tanaka2015" in r.stdout
    t = pd.read_csv(root / "env" / "envelope.csv")
    assert list(t.columns) == ["axis", "frequency_Hz", "amplitude", "amplitude_unit", "peak_velocity", "velocity_unit",
                               "peak_acceleration", "acceleration_unit", "binding"]
    assert t.axis.tolist() == ["x", "x", "yaw", "yaw"] and set(t.binding) <= {"stroke", "speed", "force", "joint"}
    assert (t.amplitude > 0).all() and t.velocity_unit.tolist() == ["m/s", "m/s", "rad/s", "rad/s"]
    assert (root / "env" / "envelope.png").stat().st_size > 1000


def test_sweep_outputs_and_backends_agree(runs):
    root, res = runs
    for name in ("sweep", "sweep_process"):
        r = res[name]
        assert r.returncode == 0, r.stderr
        assert "swept 4 geometries" in r.stdout and "2 failed" in r.stdout and "first failure (row 1)" in r.stdout
    t = pd.read_csv(root / "sw" / "sweep.csv")
    assert len(t) == 4 and t.error.notna().sum() == 2 and "pareto" in t.columns
    assert t.pareto[t.error.notna()].eq(False).all()
    pd.testing.assert_frame_equal(t, pd.read_csv(root / "swp" / "sweep.csv"))
    names = sorted(p.name for p in (root / "sw").iterdir())
    assert "pareto.png" in names and "sweep.csv" in names
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        assert "sweep.parquet" not in names
    else:
        assert "sweep.parquet" in names


def test_output_folder_not_empty(runs):
    root, res = runs
    r = res["not_empty"]
    assert r.returncode == 2 and "folder exists and is not empty; pass --force" in r.stderr
    assert sorted(p.name for p in (root / "full").iterdir()) == ["old.txt"]


@pytest.mark.parametrize("name", sorted(BAD))
def test_bad_input_names_the_key(runs, name):
    root, res = runs
    r = res[name]
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("hexadyn: error: ")
    for fragment in BAD[name][3]:
        assert fragment in lines[0]
    assert not (root / name / "out").exists()


@pytest.mark.parametrize("name, folder", [("workspace", "ws"), ("envelope", "env"), ("sweep", "sw")])
def test_design_commands_end_with_the_files_they_wrote(runs, name, folder):
    root, res = runs
    r = res[name]
    assert r.returncode == 0, r.stderr
    names = sorted(p.name for p in (root / folder).iterdir())
    last = r.stdout.rstrip().splitlines()[-1]
    assert last.startswith(f"wrote {len(names)} file") and last.endswith(": " + ", ".join(names)), last
    assert str(root / folder) in last
