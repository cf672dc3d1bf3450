"""Start-up: ``import hexadyn`` loads neither numba nor scipy (the first computation does)."""

import subprocess
import sys


def _loaded_after(code: str) -> list[str]:
    probe = code + "; import sys; print(' '.join(m for m in ('numba', 'scipy', 'pandas', 'matplotlib', 'plotly') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True)
    return out.stdout.split()


def test_import_hexadyn_loads_no_heavy_dependency():
    assert _loaded_after("import hexadyn") == []


def test_the_first_computation_loads_numba():
    code = "import hexadyn; h = hexadyn.presets.tanaka2015(); hexadyn.leg_lengths(h, h.neutral_pose)"
    assert "numba" in _loaded_after(code)
