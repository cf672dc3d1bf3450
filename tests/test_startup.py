"""Start-up: ``import hexadyn`` and ``hexadyn --help`` load no heavy dependency.

numba, scipy, pandas and matplotlib load when a computation (or a command) first needs them;
the public names of :mod:`hexadyn` are loaded on first use (PEP 562).  No wall-clock
thresholds here: the loaded modules are what is checked.
"""

import ast
import subprocess
import sys
import types
from pathlib import Path

import pytest

import hexadyn

HEAVY = ("numba", "scipy", "pandas", "matplotlib", "plotly", "pydantic", "pyarrow", "dask")


def _loaded_after(code: str) -> list[str]:
    probe = code + f"; import sys; print(' '.join(m for m in {HEAVY!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return out.stdout.split()


def test_import_hexadyn_loads_no_heavy_dependency():
    assert _loaded_after("import hexadyn") == []


def test_import_hexadyn_loads_not_even_numpy():
    assert _loaded_after("import hexadyn; import sys; assert 'numpy' not in sys.modules, 'numpy'") == []


def test_help_loads_no_heavy_dependency():
    code = ("import contextlib, io\nfrom hexadyn.cli import main\nwith contextlib.redirect_stdout(io.StringIO()):\n"
            "    try:\n        main(['--help'])\n    except SystemExit as exc:\n        assert exc.code == 0, exc.code\n"
            "import sys; assert 'numpy' not in sys.modules, 'numpy'")
    assert _loaded_after(code) == []


def test_the_first_computation_loads_numba():
    code = "import hexadyn; h = hexadyn.presets.tanaka2015(); hexadyn.leg_lengths(h, h.neutral_pose)"
    assert "numba" in _loaded_after(code)


def test_lazy_names_are_the_objects_of_their_modules():
    import importlib

    for module, names in hexadyn._EXPORTS.items():
        loaded = importlib.import_module(module, "hexadyn")
        for name in names:
            value = getattr(hexadyn, name)
            if name in hexadyn._MODULES:
                assert value is loaded and isinstance(value, types.ModuleType), name
            else:
                assert value is getattr(loaded, name), name
    assert set(hexadyn.__all__) == set(hexadyn._WHERE) | {"__version__"}
    assert set(hexadyn.__all__) <= set(dir(hexadyn))
    with pytest.raises(AttributeError, match="module 'hexadyn' has no attribute 'Hexapd'"):
        hexadyn.Hexapd  # noqa: B018


def test_type_checking_imports_match_the_lazy_table():
    """The ``if TYPE_CHECKING:`` imports (what type checkers and the architecture test read)
    name the same modules and names as ``_EXPORTS`` (what runs)."""
    tree = ast.parse(Path(hexadyn.__file__).read_text())
    block = next(n for n in tree.body if isinstance(n, ast.If) and getattr(n.test, "id", "") == "TYPE_CHECKING")
    seen: dict[str, set[str]] = {}
    for node in block.body:
        assert isinstance(node, ast.ImportFrom) and node.level == 1, ast.dump(node)
        for alias in node.names:
            module = "." + ".".join(part for part in (node.module, alias.name) if part)
            if module != hexadyn._MODULES.get(alias.name):  # `from .model import presets` imports the module
                module = f".{node.module}"
            seen.setdefault(module, set()).add(alias.name)
    assert seen == {m: set(names) for m, names in hexadyn._EXPORTS.items()}


def test_a_preset_and_reproduce_compile_nothing(tmp_path):
    """A hexapod checks its neutral pose in numpy, and ``hexadyn reproduce`` runs its analysis in
    numpy (hexadyn._kernels.numpy_kernels): neither imports numba, so the first run after
    install compiles nothing (numba's start and the kernels' compilation took 9-11 s)."""
    assert "numba" not in _loaded_after("import hexadyn; [hexadyn.presets.get(n) for n in hexadyn.presets.PRESETS]")
    code = ("import contextlib, io\nfrom hexadyn.cli import main\nwith contextlib.redirect_stdout(io.StringIO()):\n"
            f"    try:\n        main(['reproduce', 'tanaka2015', '--out', {str(tmp_path / 'out')!r}])\n"
            "    except SystemExit as exc:\n        assert exc.code in (0, None), exc.code\nfinished = True")
    loaded = _loaded_after(code)
    assert "numba" not in loaded and "matplotlib" in loaded
    assert sorted(p.name for p in (tmp_path / "out").iterdir())[:3] == ["fig5.csv", "fig5.png", "fig5.svg"]
