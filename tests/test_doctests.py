"""The docstring examples run as written: every module of hexadyn, through doctest.

A wrong example fails here with the example and what it printed.  Printed numbers in the
examples are physics (static balance, closed forms), not whatever came out: fix the code or
the reasoning, never paste the output.
"""

from __future__ import annotations

import doctest
import importlib
import io
import pkgutil

import numpy as np
import pytest

import hexadyn

FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE

MODULES = ["hexadyn", *sorted(m.name for m in pkgutil.walk_packages(hexadyn.__path__, "hexadyn."))]


def _examples(name: str) -> list[doctest.DocTest]:
    module = importlib.import_module(name)
    return [t for t in doctest.DocTestFinder(exclude_empty=True).find(module, name) if t.examples]


WITH_EXAMPLES = [name for name in MODULES if _examples(name)]


@pytest.mark.parametrize("name", WITH_EXAMPLES)
def test_docstring_examples_run(name):
    tests = _examples(name)
    out = io.StringIO()
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    with np.printoptions(legacy=False):
        for test in tests:
            runner.run(test, out=out.write)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{name}: {result.failed} of {result.attempted} examples failed\n{out.getvalue()}"


def test_the_examples_are_there():
    """Guards the test above against finding nothing (a broken finder passes vacuously)."""
    assert len(MODULES) > 50  # every module was walked, not only the package
    counts = {name: sum(len(t.examples) for t in _examples(name)) for name in MODULES}
    assert sum(counts.values()) >= 20
    assert counts["hexadyn.dynamics.inverse"] >= 5
    assert counts["hexadyn.units"] >= 2


def test_a_wrong_example_fails():
    """The runner is not blind: an example that prints the wrong number is a failure."""
    test = doctest.DocTestParser().get_doctest(">>> 1 + 1\n3\n", {}, "wrong", "wrong.py", 0)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    runner.run(test, out=lambda s: None)
    assert runner.summarize(verbose=False).failed == 1
