"""Issue 12 in the Python API: each bullet of the issue's list, as a regression test.

(The fuzz suite, tests/fuzz/test_api_fuzz.py, covers the same contract at random.)
"""

from __future__ import annotations

import ast
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

import hexadyn
from hexadyn import Hexapod, Motion, RigidBody, Sinusoid, presets
from hexadyn.errors import HexadynError, MemoryBudgetError

SRC = Path(hexadyn.__file__).resolve().parent
HEX = presets.tanaka2015()
MOTION = Motion.sinusoidal(HEX, {"surge": Sinusoid(0.02, 1.0)}, duration=0.2, sample_rate=50)


def _raises_in_family(exc_info, *kinds):
    exc = exc_info.value
    assert isinstance(exc, HexadynError), f"{type(exc).__name__}: {exc}"
    assert isinstance(exc, kinds), f"{type(exc).__name__} is not a {kinds}"
    return str(exc)


def test_no_plain_value_or_type_error_is_raised_anywhere_in_the_package():
    """Every ``raise`` of a built-in ValueError/TypeError bypasses HexadynError; none is left."""
    plain = []
    for path in sorted(SRC.rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Raise) and node.exc is not None:
                target = node.exc.func if isinstance(node.exc, ast.Call) else node.exc
                lazy_module_attribute = path.name == "__init__.py" and target is not None and getattr(
                    target, "id", "") == "AttributeError"  # a module's __getattr__ must raise AttributeError
                if isinstance(target, ast.Name) and target.id in ("ValueError", "TypeError", "OverflowError",
                                                                 "AttributeError") and not lazy_module_attribute:
                    plain.append(f"{path.relative_to(SRC)}:{node.lineno}: raise {target.id}")
    assert not plain, "\n".join(plain)


def test_singular_pose_and_forward_kinematics_errors_are_value_errors():
    with pytest.raises(ValueError):
        hexadyn.inverse_dynamics(HEX, MOTION, max_condition=1.5)
    assert issubclass(hexadyn.SingularPoseError, ValueError)
    assert issubclass(hexadyn.ForwardKinematicsError, ValueError)
    assert issubclass(hexadyn.ForwardKinematicsError, HexadynError)
    fk = hexadyn.forward_kinematics(HEX, np.full(6, 10.0))
    with pytest.raises(ValueError):
        fk.check()


@pytest.mark.parametrize("call, name", [
    (lambda: RigidBody(mass=10**400, com=[0, 0, 0], inertia=np.eye(3)), "mass"),
    (lambda: Sinusoid(amplitude=10**400, frequency=1.0), "amplitude"),
    (lambda: hexadyn.inverse_dynamics(HEX, MOTION, gravity=10**400), "gravity"),
    (lambda: hexadyn.forward_kinematics(HEX, hexadyn.leg_lengths(HEX, HEX.neutral_pose), max_iter=10**400), "max_iter"),
    (lambda: Motion.sinusoidal(HEX, {"surge": Sinusoid(0.01, 1.0)}, duration=1e300, sample_rate=100), "duration"),
    (lambda: Motion.sinusoidal(HEX, {"surge": Sinusoid(0.01, 1.0)}, duration=1.0, sample_rate=1e300), "sample_rate"),
])
def test_overflow_is_a_hexadyn_error_naming_the_argument(call, name):
    with pytest.raises(HexadynError) as info:
        call()
    assert name in _raises_in_family(info, ValueError)


def test_a_huge_fade_in_is_no_overflow():
    m = Motion.sinusoidal(HEX, {"surge": Sinusoid(0.01, 1.0)}, duration=1.0, sample_rate=10, fade_in=1e300)
    assert np.all(np.isfinite(m.pose_accel)) and np.allclose(m.pose, HEX.neutral_pose)


@pytest.mark.parametrize("call, name", [
    (lambda: hexadyn.inverse_dynamics(None, MOTION), "hexapod"),
    (lambda: hexadyn.leg_forces(None, HEX.neutral_pose), "hexapod"),
    (lambda: hexadyn.leg_lengths(None, HEX.neutral_pose), "hexapod"),
    (lambda: hexadyn.forward_kinematics(None, np.full(6, 0.2)), "hexapod"),
    (lambda: hexadyn.inverse_dynamics(HEX, None), "motion"),
    (lambda: hexadyn.inverse_dynamics(HEX, MOTION, loads=None), "loads"),
    (lambda: Motion.sinusoidal(HEX, None, duration=1.0, sample_rate=10), "components"),
])
def test_wrong_objects_are_type_errors_naming_the_argument(call, name):
    with pytest.raises(HexadynError) as info:
        call()
    assert name in _raises_in_family(info, TypeError)


@pytest.mark.parametrize("call, name", [
    (lambda: RigidBody.disc(mass="4 kg", radius=0.2), "mass"),
    (lambda: RigidBody.disc(mass=4.0, radius=None), "radius"),
    (lambda: Hexapod.symmetric(base_radius="0.2", platform_radius=0.175, base_spacing=0.3, platform_spacing=0.4,
                               neutral_height=0.25, platform=HEX.platform), "base_radius"),
    (lambda: HEX.with_neutral_height("250 mm"), "height"),
    (lambda: Motion.sinusoidal(HEX, {"surge": Sinusoid(0.01, 1.0)}, duration="2", sample_rate=10), "duration"),
    (lambda: Motion(time="abc", pose=np.zeros((1, 6)), pose_rate=np.zeros((1, 6)), pose_accel=np.zeros((1, 6))),
     "time"),
    (lambda: hexadyn.forward_kinematics(HEX, np.full(6, 0.2), tol=None), "tol"),
    (lambda: hexadyn.inverse_dynamics(HEX, MOTION, max_condition=None), "max_condition"),
])
def test_strings_and_none_where_numbers_belong_name_the_argument(call, name):
    with pytest.raises(HexadynError) as info:
        call()
    assert name in _raises_in_family(info, TypeError)


def test_scipy_messages_are_not_passed_through():
    t = np.linspace(0, 1, 10)
    q = HEX.neutral_pose + np.zeros((10, 6))
    with pytest.raises(HexadynError) as info:
        Motion.from_samples(t, q, method="smoothing", smoothing=-1.0)
    message = _raises_in_family(info, ValueError)
    assert "smoothing" in message and "Regularization parameter" not in message
    with pytest.raises(HexadynError) as info:
        Motion.from_samples(t, q, method="smoothing", smoothing="a lot")
    assert "smoothing" in _raises_in_family(info, TypeError)


@pytest.mark.parametrize("call, name", [
    (lambda: RigidBody(mass=4.0, com=np.array([0, 0, 0.01]) + 1j, inertia=np.eye(3)), "com"),
    (lambda: hexadyn.leg_lengths(HEX, HEX.neutral_pose + 0j), "pose"),
    (lambda: Motion.at_rest(HEX.neutral_pose.astype(complex)), "pose"),
    (lambda: hexadyn.forward_kinematics(HEX, np.full(6, 0.2) + 0j), "leg_lengths"),
])
def test_complex_arrays_are_refused_not_warned(call, name):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(HexadynError) as info:
            call()
    assert name in _raises_in_family(info, TypeError)


@pytest.mark.parametrize("value", [0, 1, -1, 0.5, float("nan")])
@pytest.mark.parametrize("call", [
    lambda mc: hexadyn.inverse_dynamics(HEX, MOTION, max_condition=mc),
    lambda mc: hexadyn.leg_forces(HEX, HEX.neutral_pose, max_condition=mc),
    lambda mc: hexadyn.forward_kinematics(HEX, hexadyn.leg_lengths(HEX, HEX.neutral_pose), max_condition=mc),
], ids=["inverse_dynamics", "leg_forces", "forward_kinematics"])
def test_max_condition_must_exceed_one(call, value):
    with pytest.raises(HexadynError) as info:
        call(value)
    assert "max_condition" in _raises_in_family(info, ValueError)


def test_huge_sample_counts_are_refused_up_front():
    started = time.perf_counter()
    with pytest.raises(MemoryBudgetError) as info:
        Motion.sinusoidal(HEX, {"surge": Sinusoid(0.09, 0.5)}, duration=1e5, sample_rate=1e5)
    assert time.perf_counter() - started < 5
    message = str(info.value)
    for piece in ("duration", "sample_rate", "1e+10 samples", "memory budget", "GiB", "lower the sample rate"):
        assert piece in message, message
    assert info.value.needed > info.value.budget > 0


def test_memory_budget_applies_to_explicit_arrays_too():
    from hexadyn import _arrays

    with _arrays.budget("1 MiB"):
        with pytest.raises(MemoryBudgetError, match="inverse dynamics of 20000 samples"):
            hexadyn.inverse_dynamics(HEX, Motion.at_rest(np.tile(HEX.neutral_pose, (20_000, 1))))
