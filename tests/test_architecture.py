"""The package's architecture, read from its source: layers, no import circle, small modules.

Every import is read with ``ast``, including imports inside functions, so a lazy import up
the layers counts as much as one at the top of a module.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PKG = SRC / "hexadyn"

#: The layers, bottom first: a module may import its own layer and those below it.  The same
#: order is written in the package docstring (src/hexadyn/__init__.py).
LAYERS = [
    ("errors",),
    ("_version", "_arrays", "units", "_files", "_progress", "_kernels"),
    ("model",),
    ("kinematics",),
    ("dynamics",),
    ("design",),
    ("io", "crosscheck"),
    ("viz",),
    ("papers",),
    ("",),  # the package itself: the public API re-exports
    ("cli",),
]
LAYER = {name: rank for rank, names in enumerate(LAYERS) for name in names}

#: Only these may import a plotting library.
PLOTTING = ("matplotlib", "plotly")
PLOTTING_ALLOWED = ("viz", "cli")

MAX_LINES = 600
#: Modules allowed past MAX_LINES, each with its reason.  Kernels are exempt as a whole:
#: straight-line numerical code reads best unsplit.
LONG_MODULES: dict[str, str] = {}


def _modules() -> dict[str, Path]:
    mods = {}
    for path in sorted(PKG.rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        mods[".".join(parts)] = path
    return mods


MODULES = _modules()


def _imports(name: str, path: Path) -> list[tuple[str, int]]:
    """(absolute module, line) for every import in the module, at any depth."""
    is_pkg = path.name == "__init__.py"
    package = name if is_pkg else name.rpartition(".")[0]
    found = []
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found += [(alias.name, node.lineno) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module
            # `from pkg import submodule` imports the submodule
            subs = [f"{target}.{a.name}" for a in node.names if f"{target}.{a.name}" in MODULES]
            found += [(s, node.lineno) for s in subs] or [(target, node.lineno)]
    return found


def _layer_of(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "hexadyn":
        return None
    return LAYER[parts[1] if len(parts) > 1 else ""]


def _graph() -> dict[str, set[str]]:
    graph = {}
    for name, path in MODULES.items():
        graph[name] = {t for t, _ in _imports(name, path) if t in MODULES and t != name}
    return graph


def test_every_subpackage_has_a_layer():
    top = {n.split(".")[1] for n in MODULES if n.count(".") >= 1}
    assert top <= set(LAYER), f"no layer for {sorted(top - set(LAYER))}: add it to LAYERS"


def test_no_import_runs_up_the_layers():
    bad = []
    for name, path in MODULES.items():
        own = _layer_of(name)
        for target, line in _imports(name, path):
            rank = _layer_of(target)
            if rank is not None and rank > own:
                bad.append(f"{path.relative_to(SRC)}:{line} imports {target}")
    assert not bad, "imports up the layers:\n" + "\n".join(bad)


def test_no_import_circle():
    graph = _graph()
    cycles = []
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(node):
        state[node] = 1
        stack.append(node)
        for nxt in sorted(graph[node]):
            # a package's __init__ importing its own modules is not a circle with them
            if state.get(nxt) == 1 and not node.startswith(nxt + "."):
                cycles.append(stack[stack.index(nxt):] + [nxt])
            elif nxt not in state:
                visit(nxt)
        stack.pop()
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node)
    assert not cycles, "import circles:\n" + "\n".join(" -> ".join(c) for c in cycles)


def test_plotting_libraries_only_in_viz_and_cli():
    bad = []
    for name, path in MODULES.items():
        where = name.split(".")[1] if "." in name else ""
        for target, line in _imports(name, path):
            if target.split(".")[0] in PLOTTING and where not in PLOTTING_ALLOWED:
                bad.append(f"{path.relative_to(SRC)}:{line} imports {target}")
    assert not bad, "plotting outside viz/ and cli/:\n" + "\n".join(bad)


def test_modules_stay_small():
    long = {}
    for name, path in MODULES.items():
        if name.startswith("hexadyn._kernels"):
            continue
        n = len(path.read_text().splitlines())
        if n > MAX_LINES and name not in LONG_MODULES:
            long[name] = n
    assert not long, f"modules past {MAX_LINES} lines (split them, or justify in LONG_MODULES): {long}"


def test_long_module_exceptions_are_still_needed():
    stale = [m for m in LONG_MODULES if m not in MODULES or len(MODULES[m].read_text().splitlines()) <= MAX_LINES]
    assert not stale, f"LONG_MODULES entries no longer needed: {stale}"


@pytest.mark.parametrize("name", sorted(n for n, p in MODULES.items() if p.name == "__init__.py"))
def test_each_package_says_what_lives_there(name):
    doc = ast.get_docstring(ast.parse(MODULES[name].read_text()))
    assert doc and len(doc) > 80, f"{name}: open __init__.py with what lives there and what it may import"
    if name != "hexadyn" and name not in ("hexadyn.cli", "hexadyn.crosscheck"):
        assert "may import" in doc.lower(), f"{name}: say what the package may import"


def test_the_checker_sees_a_violation(tmp_path, monkeypatch):
    """The import reader is not blind: a lazy import up the layers is found."""
    path = tmp_path / "mod.py"
    path.write_text("def f():\n    from ..viz import legs\n")
    assert ("hexadyn.viz.legs", 2) in _imports("hexadyn.model.mod", path)
    assert _layer_of("hexadyn.viz.legs") > _layer_of("hexadyn.model.mod")
