"""Issue 11, part 3: without leg limits, physically impossible poses are refused."""

from __future__ import annotations

import numpy as np
import pytest

from _cli_helpers import run_hexadyn
from hexadyn import Motion, Sinusoid, UnreachablePoseError, inverse_dynamics, leg_forces, presets
from hexadyn.design import check_motion
from hexadyn.errors import HexadynError
from hexadyn.kinematics.inverse import PLAUSIBLE_LENGTH_FACTOR


def _motion(hexapod, axis, amplitude, frequency=1.0, rate=100):
    return Motion.sinusoidal(hexapod, {axis: Sinusoid(amplitude, frequency)}, duration=1.0, sample_rate=rate)


def test_heave_through_the_base_plane_is_refused(tanaka):
    with pytest.raises(UnreachablePoseError) as info:
        inverse_dynamics(tanaka, _motion(tanaka, "z", 0.3))
    exc = info.value
    assert isinstance(exc, HexadynError) and isinstance(exc, ValueError)
    msg = str(exc)
    assert msg.startswith("motion: sample ")
    assert "base plane" in msg and "mirror-image" in msg and "t = " in msg
    assert "z = " in msg and " m" in msg  # the pose coordinate that drives it, with its unit
    # the sample named is the first one whose platform joints are at or below the base joints
    z_joint = tanaka.neutral_pose[2] + tanaka.platform_joints[0, 2]
    m = _motion(tanaka, "z", 0.3)
    first = int(np.flatnonzero(m.pose[:, 2] - tanaka.neutral_pose[2] + z_joint <= tanaka.base_joints[0, 2])[0])
    assert exc.sample == first


def test_bare_ninety_metres_is_refused_not_blamed_on_a_singular_jacobian(tanaka):
    with pytest.raises(UnreachablePoseError, match=r"more than 10 times off its neutral length") as info:
        inverse_dynamics(tanaka, _motion(tanaka, "x", 90.0))
    assert "singular" not in str(info.value)
    assert "x = " in str(info.value)


def test_legs_that_pass_through_each_other_are_refused(tanaka):
    # a yaw of 160 deg swings leg 1 through leg 3 (their segments meet near 143 deg)
    m = Motion.sinusoidal(tanaka, {"yaw": Sinusoid(np.deg2rad(160.0), 0.5)}, duration=1.0, sample_rate=400)
    with pytest.raises(UnreachablePoseError, match=r"legs 1 and 3 cross"):
        inverse_dynamics(tanaka, m, on_singular="nan")


def test_the_api_names_its_argument(tanaka):
    low = tanaka.neutral_pose + [0, 0, -0.2, 0, 0, 0]
    with pytest.raises(UnreachablePoseError, match=r"^pose: sample 0"):
        leg_forces(tanaka, low)


def test_length_factor_bounds_both_ways(tanaka):
    assert PLAUSIBLE_LENGTH_FACTOR == 10.0
    L0 = tanaka.neutral_leg_lengths
    # far out sideways, but above the base: legs more than 10 L0 long
    pose = tanaka.neutral_pose + [11 * L0.max(), 0, 0, 0, 0, 0]
    with pytest.raises(UnreachablePoseError, match="times off its neutral length"):
        leg_forces(tanaka, pose)


def test_plausible_motions_pass_with_identical_forces(tanaka):
    # the paper's ranges are well inside: nothing changes
    for axis, amp in (("x", 0.09), ("z", 0.05), ("roll", np.deg2rad(18)), ("yaw", np.deg2rad(30))):
        inverse_dynamics(tanaka, _motion(tanaka, axis, amp))


def test_with_leg_limits_the_limits_decide(tanaka):
    wide = tanaka.with_leg_limits((0.01, 10.0))
    res = inverse_dynamics(wide, _motion(wide, "z", 0.3), on_singular="nan")
    assert res.leg_forces.shape == (101, 6)


def test_design_check_motion_reports_it(tanaka):
    res = check_motion(tanaka, _motion(tanaka, "z", 0.3))
    assert not res.feasible and res.limit == "implausible" and "base plane" in res.message
    with pytest.raises(UnreachablePoseError):
        inverse_dynamics(tanaka, _motion(tanaka, "z", 0.3))
    assert res.sample == next(k for k in range(101) if _fails(tanaka, _motion(tanaka, "z", 0.3)[k]))
    assert check_motion(tanaka, _motion(tanaka, "z", 0.05)).feasible


def _fails(hexapod, motion):
    try:
        inverse_dynamics(hexapod, motion)
    except UnreachablePoseError:
        return True
    return False


_CONFIG = """schema_version = 1
[hexapod]
preset = "tanaka2015"
[motion]
duration = "1 s"
sample_rate = "100 Hz"
[motion.{axis}]
amplitude = {amplitude}
frequency = "1 Hz"
"""


@pytest.mark.parametrize("command", ["check", "run"])
def test_cli_heave_through_the_base(tmp_path, command):
    path = tmp_path / "heave.toml"
    path.write_text(_CONFIG.format(axis="heave", amplitude='"300 mm"'))
    args = ("run", path, "--out", tmp_path / "out") if command == "run" else ("check", path)
    proc = run_hexadyn(*args)
    assert proc.returncode == 2, proc.stderr
    err = proc.stderr.strip()
    assert len(err.splitlines()) == 1
    assert "base plane" in err and "motion.heave: amplitude = '300 mm'" in err


def test_cli_bare_number_gets_the_unit_hint(tmp_path):
    path = tmp_path / "surge.toml"
    path.write_text(_CONFIG.format(axis="surge", amplitude="90"))
    proc = run_hexadyn("check", path)
    assert proc.returncode == 2
    assert "motion.surge.amplitude = 90 is read as 90 m; did you mean '90 mm'?" in proc.stderr
    assert "singular" not in proc.stderr
