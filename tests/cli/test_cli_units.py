"""Issue 11, part 5: command-line options that are physical quantities need a unit."""

from __future__ import annotations

import pytest

from _cli_helpers import run_many


@pytest.mark.parametrize("args, option, fix", [
    (("config", "dump", "tanaka2015", "--neutral-height", "300"), "--neutral-height", '--neutral-height "300 mm"'),
    (("reproduce", "tanaka2015", "--out", "{tmp}/r", "--neutral-height", "0.3"), "--neutral-height", '"0.3 m"'),
    (("reproduce", "tanaka2015", "--out", "{tmp}/g", "--gravity", "9.81"), "--gravity", '--gravity "9.81 m/s^2"'),
    (("report", "examples/tanaka2015_surge.toml", "--out", "{tmp}/a.html", "--force-limit", "15"), "--force-limit",
     '--force-limit "15 N"'),
    (("report", "examples/tanaka2015_surge.toml", "--out", "{tmp}/b.html", "--speed-limit", "0.3"), "--speed-limit",
     '--speed-limit "0.3 m/s"'),
    (("export", "mjcf", "examples/tanaka2015_surge.toml", "--out", "{tmp}/m.xml", "--timestep", "0.001"), "--timestep",
     '--timestep "0.001 s"'),
])
def test_bare_numbers_are_refused_with_the_fix(tmp_path, args, option, fix):
    (proc,) = run_many([[a.format(tmp=tmp_path) for a in args]])
    assert proc.returncode == 2, proc.stderr
    err = proc.stderr.strip()
    assert len(err.splitlines()) == 1
    assert err.startswith(f"hexadyn: error: {option}: ") and "has no unit" in err and fix in err


def test_quantities_with_units_still_work(tmp_path):
    (proc,) = run_many([("config", "dump", "tanaka2015", "--neutral-height", "300 mm")])
    assert proc.returncode == 0 and "0.3" in proc.stdout


def test_option_defaults_known_in_si_are_pints_values():
    """The defaults converted without pint (cli.commands.DEFAULTS_SI) are pint's, exactly, and
    are still option defaults."""
    import inspect

    from hexadyn.cli import commands, report_commands
    from hexadyn.units import to_si

    sources = inspect.getsource(commands) + inspect.getsource(report_commands)
    for (text, dimension), value in commands.DEFAULTS_SI.items():
        assert to_si(text, dimension) == value, text
        assert f'= "{text}",' in sources or f'= "{text}"\n' in sources, f"{text!r}: no longer an option default"
