"""Fuzz the public Python API: one argument at a time replaced by a bad value.

The contract (issue 12): a call either succeeds, or raises a :class:`~hexadyn.HexadynError`
that is also a ValueError or TypeError and whose message names the argument (or the field it
feeds).  Nothing from numpy, scipy, numba, pint or the standard library escapes; no
``ComplexWarning`` or ``UnitStrippedWarning`` stands in for an error.

Each case is a public callable, keyword arguments that are valid, and for each argument the
names an error about it may use.  Hypothesis picks the argument and the mutation.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import hexadyn
import hexadyn.dynamics.modes
from hexadyn import (
    ExternalLoad,
    Hexapod,
    LegModel,
    Motion,
    RigidBody,
    Sinusoid,
    presets,
)
from hexadyn.errors import HexadynError

HEX = presets.tanaka2015()
BODY = RigidBody(mass=4.0, com=[0.0, 0.0, 0.01], inertia=np.diag([0.0441, 0.0441, 0.0882]))
POSE = HEX.neutral_pose + np.array([0.01, 0.0, 0.005, 0.02, 0.0, 0.03])
POSES = HEX.neutral_pose + np.linspace(0, 1, 8)[:, None] * np.array([0.02, 0.01, 0.0, 0.0, 0.05, 0.0])
MOTION = Motion.sinusoidal(HEX, {"surge": Sinusoid(0.02, 1.0)}, duration=0.2, sample_rate=50)
TIMES = np.linspace(0.0, 0.7, 8)
LENGTHS = hexadyn.leg_lengths(HEX, POSE)


class _Opaque:
    def __repr__(self):
        return "<opaque>"


#: Values that are wrong for (nearly) any argument.
SCALARS = [None, "abc", "90 mm", "", b"1", 10**400, -(10**400), 1e300, -1e300, float("nan"), float("inf"),
           -float("inf"), 0, 0.0, -1, -1e-300, 1e-300, 1j, 1 + 0j, True, False, [], [[]], {}, {"a": 1}, set(),
           _Opaque(), (), np.array([]), np.float64("nan"), np.int64(2**62), 2**64]


def mutations(valid):
    """Bad variants of a valid value: generic junk, and arrays of its shape with a bad element."""
    out = list(SCALARS)
    plain = not isinstance(valid, (Hexapod, RigidBody, Motion, str, dict)) and not (
        isinstance(valid, (list, tuple)) and any(isinstance(v, (Motion, ExternalLoad, str)) for v in valid))
    arr = np.asarray(valid) if plain else None
    if arr is not None and arr.dtype.kind in "if" and arr.size:
        shape = arr.shape
        flat = arr.astype(float).ravel()
        for bad in (np.nan, np.inf, -np.inf, 1e300, -1e300, 0.0, -1.0):
            x = flat.copy()
            x[-1] = bad
            out.append(x.reshape(shape))
        out += [arr.astype(complex) + 1j, arr.astype(complex), arr.astype(str), arr.astype(object),
                np.zeros(shape + (2,)), np.zeros(shape[:-1]) if shape else np.zeros(3), np.zeros((0,) + shape),
                -arr, 1e6 * arr, arr.astype(bool)]
        obj = arr.astype(object).ravel()
        obj[0] = 10**400
        out.append(obj.reshape(shape).tolist())
    return out


def _symmetric(**kw):
    return Hexapod.symmetric(**kw)


SYMMETRIC = dict(base_radius=0.225, platform_radius=0.175, base_spacing=0.36, platform_spacing=0.46,
                 neutral_height=0.25, platform=BODY)

#: name -> (callable, valid keyword arguments, {argument: names its errors may use})
CASES = {
    "RigidBody": (RigidBody, dict(mass=4.0, com=[0.0, 0.0, 0.01], inertia=np.diag([0.0441, 0.0441, 0.0882])), {}),
    "RigidBody.disc": (RigidBody.disc, dict(mass=4.0, radius=0.21, com=[0.0, 0.0, 0.0]),
                       {"mass": ("mass", "inertia"), "radius": ("radius", "inertia")}),
    "RigidBody.box": (RigidBody.box, dict(mass=4.0, size=[0.1, 0.2, 0.3]),
                      {"mass": ("mass", "inertia"), "size": ("size", "inertia")}),
    "RigidBody.point_mass": (RigidBody.point_mass, dict(mass=2.0, com=[0.0, 0.1, 0.0]), {"mass": ("mass", "inertia")}),
    "Hexapod": (Hexapod, dict(base_joints=HEX.base_joints, platform_joints=HEX.platform_joints, platform=BODY,
                              neutral_pose=HEX.neutral_pose, leg_limits=(0.1, 0.6)),
                {"base_joints": ("base_joints", "neutral_pose", "leg_limits"),
                 "platform_joints": ("platform_joints", "neutral_pose", "leg_limits"),
                 "neutral_pose": ("neutral_pose", "leg_limits")}),
    "Hexapod.symmetric": (_symmetric, SYMMETRIC,
                          {k: (k, "base_joints", "platform_joints", "neutral_pose") for k in SYMMETRIC}),
    "Hexapod.with_neutral_height": (HEX.with_neutral_height, dict(height=0.3), {"height": ("height", "neutral_pose")}),
    "Hexapod.with_payload": (HEX.with_payload, dict(body=BODY), {"body": ("payload", "body")}),
    "Hexapod.with_leg_limits": (HEX.with_leg_limits, dict(limits=(0.1, 0.6)), {"limits": ("leg_limits", "limits")}),
    "Sinusoid": (Sinusoid, dict(amplitude=0.01, frequency=1.0, phase=0.0, offset=0.0), {}),
    "Motion": (Motion, dict(time=TIMES, pose=POSES, pose_rate=np.zeros((8, 6)), pose_accel=np.zeros((8, 6))),
               {"time": ("time", "pose")}),
    "Motion.at_rest": (Motion.at_rest, dict(pose=POSES, time=TIMES), {"time": ("time",), "pose": ("pose", "time")}),
    "Motion.sinusoidal": (Motion.sinusoidal, dict(neutral=HEX, components={"surge": Sinusoid(0.02, 1.0)},
                                                  duration=0.2, sample_rate=50.0, fade_in=0.0),
                          {"neutral": ("neutral",), "duration": ("duration", "samples"),
                           "sample_rate": ("sample_rate", "samples"), "components": ("components", "axis")}),
    "Motion.from_samples": (Motion.from_samples, dict(time=TIMES, pose=POSES, method="quintic"),
                            {"time": ("time", "pose", "samples"), "pose": ("pose", "samples")}),
    "Motion.from_samples(smoothing)": (Motion.from_samples, dict(time=TIMES, pose=POSES, method="smoothing",
                                                                 smoothing=1e-3), {}),
    "ExternalLoad": (ExternalLoad, dict(force=[0.0, 0.0, -10.0], moment=[0.0, 0.0, 0.0], point=[0.0, 0.0, 0.0],
                                        frame="base"), {}),
    "LegModel": (LegModel, dict(cylinder_mass=0.5, cylinder_com=0.1, cylinder_inertia=0.001, piston_mass=0.3,
                                piston_com=0.1, piston_inertia=0.001), {}),
    "leg_lengths": (hexadyn.leg_lengths, dict(hexapod=HEX, pose=POSES), {}),
    "leg_vectors": (hexadyn.leg_vectors, dict(hexapod=HEX, pose=POSE), {}),
    "jacobian": (hexadyn.jacobian, dict(hexapod=HEX, pose=POSE, wrt="twist"), {}),
    "condition_number": (hexadyn.condition_number, dict(hexapod=HEX, pose=POSES), {}),
    "leg_kinematics": (hexadyn.leg_kinematics, dict(hexapod=HEX, motion=POSES, pose_rate=np.zeros((8, 6)),
                                                    pose_accel=np.zeros((8, 6))),
                       {"motion": ("motion", "pose")}),
    "inverse_dynamics": (hexadyn.inverse_dynamics, dict(hexapod=HEX, motion=MOTION, loads=(), gravity=9.81,
                                                        max_condition=1e6, on_singular="raise"),
                         {"gravity": ("gravity",), "loads": ("loads",)}),
    "leg_forces": (hexadyn.leg_forces, dict(hexapod=HEX, pose=POSES, pose_rate=np.zeros((8, 6)),
                                            pose_accel=np.zeros((8, 6)), gravity=9.81, max_condition=1e6),
                   {"pose": ("pose",)}),
    "forward_kinematics": (hexadyn.forward_kinematics, dict(hexapod=HEX, leg_lengths=LENGTHS, guess=HEX.neutral_pose,
                                                            sequential=False, tol=1e-12, max_iter=50,
                                                            max_condition=1e6), {}),
}

LIMITS = hexadyn.ActuatorLimits(stroke=(0.15, 0.26), force=300.0, speed=0.3)
FORCES = np.tile(hexadyn.leg_forces(HEX, HEX.neutral_pose), (8, 1))
CASES.update({
    "Friction": (hexadyn.Friction, dict(viscous=10.0, coulomb=1.0, smoothing_speed=1e-3), {}),
    "HydraulicCylinder": (hexadyn.HydraulicCylinder, dict(bore=0.05, rod=0.025, back_pressure=0.0),
                          {"bore": ("bore", "rod"), "rod": ("rod", "bore")}),
    "ElectricActuator": (hexadyn.ElectricActuator, dict(lead=0.005, gear_ratio=1.0, efficiency=0.9, motor_inertia=0.0,
                                                        screw_inertia=0.0, motor_efficiency=1.0), {}),
    "ActuatorLimits": (hexadyn.ActuatorLimits, dict(stroke=(0.15, 0.26), force=300.0, speed=0.3, pressure=1e7,
                                                    flow=1e-3, torque=1.0, motor_speed=300.0), {}),
    "Actuator": (hexadyn.Actuator, dict(friction=hexadyn.Friction(viscous=1.0), limits=LIMITS), {}),
    "TimedLoad": (hexadyn.TimedLoad, dict(load=ExternalLoad(force=[0.0, 0.0, -1.0]), start=0.0, stop=1.0), {}),
    "PIDController": (hexadyn.PIDController, dict(kp=2e4, kd=300.0, ki=0.0, feedforward="full"), {}),
    "ServoActuator": (hexadyn.ServoActuator, dict(force_limit=200.0, speed_limit=1.0, bandwidth=50.0),
                      {"speed_limit": ("speed_limit", "force_limit")}),
    "task_space_dynamics": (hexadyn.task_space_dynamics, dict(hexapod=HEX, position=HEX.neutral_pose[:3],
                                                              rotation=np.eye(3), twist=np.zeros(6), gravity=9.81,
                                                              max_condition=1e6), {"rotation": ("rotation",)}),
    "forward_dynamics": (hexadyn.forward_dynamics, dict(hexapod=HEX, leg_forces=FORCES, initial_pose=HEX.neutral_pose,
                                                        t_span=(0.0, 0.01), force_times=np.linspace(0, 0.01, 8),
                                                        interpolation="linear", sample_rate=1000.0, rtol=1e-6,
                                                        atol=1e-9, max_step=0.01, max_condition=1e6),
                         {"leg_forces": ("leg_forces", "force_times"), "force_times": ("force_times", "leg_forces", "t_span"),
                          "t_span": ("t_span", "force_times", "max_step")}),
    "simulate_tracking": (hexadyn.simulate_tracking, dict(hexapod=HEX, motion=MOTION[:4], length_noise=0.0,
                                                          velocity_noise=0.0, seed=0, substeps=2), {}),
    "design.feasible": (hexadyn.design.feasible, dict(hexapod=HEX, pose=POSES, limits=LIMITS, clearance=0.0,
                                                      max_condition=1e3), {}),
    "design.check_motion": (hexadyn.design.check_motion, dict(hexapod=HEX, motion=MOTION, limits=LIMITS,
                                                              clearance=0.0, gravity=9.81), {}),
    "design.workspace_volume": (hexadyn.design.workspace_volume, dict(hexapod=HEX, limits=LIMITS, samples=256,
                                                                      replicates=2, seed=0, keep_points=0,
                                                                      orientation=(0.0, 0.0, 0.1)), {}),
    "design.scaled_condition_number": (hexadyn.design.scaled_condition_number, dict(hexapod=HEX, pose=POSE), {}),
    "design.payload_capacity": (hexadyn.design.payload_capacity, dict(hexapod=HEX, limits=LIMITS,
                                                                      com=[0.0, 0.0, 0.0], gravity=9.81),
                                {"limits": ("limits", "force"), "com": ("com", "inertia")}),
})


# -- the modules the first fuzz never saw: fast path, streaming, feed-forward, stiffness,
#    modes, linearisation, the rest of hexadyn.design, presets ----------------------------
HC = HEX.with_actuator(hexadyn.Actuator(stiffness=2e6, damping=200.0))  # compliant legs: modes exist
FF = hexadyn.FeedForward(HEX)
LIN = hexadyn.linearize(HC, HEX.neutral_pose)
N_MOTION = len(MOTION)
LIMITS_F = hexadyn.ActuatorLimits(stroke=(0.15, 0.26), force=300.0, speed=0.3, min_frequency=10.0, min_stiffness=1e3)
WORKSPACE = hexadyn.design.workspace_volume(HEX, LIMITS, samples=256, replicates=2, seed=0, keep_points=256)
STIFF = dict(geometric=True, loads=(), gravity=9.81)


def _chunks(**kw):
    """The stream consumed: its errors may come at the first chunk."""
    return list(hexadyn.inverse_dynamics_chunks(**kw))


def _motion_chunks(size):
    return list(MOTION.chunks(size))


def _feedforward(**kw):
    return hexadyn.FeedForward(**kw)


CASES.update({
    "FeedForward": (_feedforward, dict(hexapod=HEX, gravity=9.81, loads=(), max_condition=1e6), {}),
    "FeedForward.__call__": (FF.__call__, dict(pose=POSE, pose_rate=np.zeros(6), pose_accel=np.zeros(6),
                                               out=np.empty(6)), {}),
    "inverse_dynamics(outputs)": (hexadyn.inverse_dynamics,
                                  dict(hexapod=HEX, motion=MOTION, loads=(), gravity=9.81, max_condition=1e6,
                                       on_singular="raise", outputs=("leg_forces", "leg_lengths"),
                                       out={"leg_forces": np.empty((N_MOTION, 6))}, parallel=False),
                                  {"gravity": ("gravity",), "loads": ("loads",), "out": ("out", "leg_forces")}),
    "inverse_dynamics(out=array)": (hexadyn.inverse_dynamics,
                                    dict(hexapod=HEX, motion=MOTION, outputs="leg_forces", out=np.empty((N_MOTION, 6))),
                                    {"out": ("out", "leg_forces")}),
    "inverse_dynamics_chunks": (_chunks, dict(hexapod=HEX, motion_chunks=list(MOTION.chunks(4)), loads=(),
                                              gravity=9.81, max_condition=1e6, on_singular="raise",
                                              outputs=("leg_forces",), parallel=False),
                                {"motion_chunks": ("motion_chunks", "motion")}),
    "Motion.chunks": (_motion_chunks, dict(size=4), {}),
    "Motion.at": (MOTION.at, dict(time=[0.05, 0.1]), {}),
    "Hexapod.with_neutral_pose": (HEX.with_neutral_pose, dict(pose=HEX.neutral_pose), {"pose": ("pose", "neutral_pose")}),
    "Hexapod.with_actuator": (HEX.with_actuator, dict(actuator=hexadyn.Actuator(stiffness=2e6)), {}),
    "Hexapod.with_legs": (HEX.with_legs, dict(legs=LegModel(cylinder_mass=0.5, cylinder_com=0.1, cylinder_inertia=0.001,
                                                            piston_mass=0.3, piston_com=0.1, piston_inertia=0.001)),
                          {"legs": ("legs", "LegModel")}),
    "Actuator(compliant)": (hexadyn.Actuator, dict(stiffness=2e6, damping=200.0,
                                                   hydraulic=hexadyn.HydraulicCylinder(bore=0.05, rod=0.025)), {}),
    "ActuatorLimits(stiffness)": (hexadyn.ActuatorLimits, dict(stroke=(0.15, 0.26), min_frequency=10.0,
                                                               min_stiffness=1e3), {}),
    "presets.tanaka2015": (presets.tanaka2015, dict(neutral_height=0.25), {"neutral_height": ("neutral_height", "height")}),
    "presets.get": (presets.get, dict(name="tanaka2015", neutral_height=0.25),
                    {"neutral_height": ("neutral_height", "height")}),
    "stiffness_matrix": (hexadyn.stiffness_matrix, dict(hexapod=HC, pose=POSES, max_condition=1e6, **STIFF), {}),
    "modes": (hexadyn.modes, dict(hexapod=HC, pose=POSES, max_condition=1e6, **STIFF), {}),
    "dynamics.modes.mass_matrix": (hexadyn.dynamics.modes.mass_matrix, dict(hexapod=HC, pose=POSES, max_condition=1e6),
                                   {}),
    "linearize": (hexadyn.linearize, dict(hexapod=HC, pose=POSE, inputs="leg_forces", outputs=("pose", "leg_lengths"),
                                          max_condition=1e6, **STIFF), {}),
    "LinearModel.frequency_response": (LIN.frequency_response, dict(frequencies=[1.0, 10.0]), {}),
    "design.stiffness_eigenvalues": (hexadyn.design.stiffness_eigenvalues, dict(hexapod=HC, pose=POSES,
                                                                                length_scale=0.2, **STIFF), {}),
    "design.stiffness_along_motion": (hexadyn.design.stiffness_along_motion,
                                      dict(hexapod=HC, motion=MOTION, length_scale=0.2, loads=(), gravity=9.81), {}),
    "design.stiffness_map": (hexadyn.design.stiffness_map, dict(hexapod=HC, workspace=WORKSPACE, axis="z", value=0.25,
                                                                resolution=4, length_scale=0.2, loads=(), gravity=9.81),
                             {"value": ("value",)}),
    "design.stiffness_violation": (hexadyn.design.stiffness_violation,
                                   dict(hexapod=HC, limits=LIMITS_F, pose=POSES, loads=(), gravity=9.81,
                                        length_scale=0.2), {}),
    "design.JointLimits": (hexadyn.design.JointLimits, dict(base_max_angle=0.8, platform_max_angle=0.8,
                                                            base_axes=(0.0, 0.0, 1.0), platform_axes=(0.0, 0.0, -1.0)),
                           {}),
    "design.nearest_singularity": (hexadyn.design.nearest_singularity, dict(hexapod=HEX, motion=MOTION,
                                                                            length_scale=0.2), {}),
    "design.orientation_workspace": (hexadyn.design.orientation_workspace,
                                     dict(hexapod=HEX, limits=LIMITS, position=HEX.neutral_pose[:3],
                                          bounds=(0.5, 0.5, 1.0), joints=None, clearance=0.0, max_condition=1e3,
                                          samples=256, seed=0), {}),
    "design.travel_ranges": (hexadyn.design.travel_ranges,
                             dict(hexapod=HEX, limits=LIMITS, joints=None, clearance=0.0, max_condition=1e3,
                                  axes=("x", "roll"), start=HEX.neutral_pose, span=0.2, steps=50, tol=1e-6), {}),
    "design.inscribed_sphere": (hexadyn.design.inscribed_sphere,
                                dict(hexapod=HEX, limits=LIMITS, joints=None, clearance=0.0, max_condition=1e3,
                                     points=256, tol=1e-6, seed=0), {}),
    "design.inscribed_box": (hexadyn.design.inscribed_box,
                             dict(hexapod=HEX, limits=LIMITS, aspect=(1.0, 1.0, 1.0), joints=None, clearance=0.0,
                                  max_condition=1e3, resolution=3, tol=1e-6), {}),
    "design.motion_envelope": (hexadyn.design.motion_envelope,
                               dict(hexapod=HEX, limits=LIMITS, frequencies=(1.0,), axes=("x",), joints=None,
                                    clearance=0.0, max_condition=1e3, loads=(), gravity=9.81, samples_per_period=32,
                                    rtol=1e-3), {}),
    "design.size_actuators": (hexadyn.design.size_actuators, dict(hexapod=HEX, duty_cycle=[MOTION], limits=LIMITS,
                                                                  loads=(), gravity=9.81), {}),
})
#: Cases whose single call takes a noticeable fraction of a second: fuzzed with fewer examples.
SLOW_CASES = {"design.motion_envelope"}

#: Contract violations found (and fixed) after the first pass: (case, argument) -> (the value
#: that showed it, where the fix went); each is a regression test, and the fuzz covers them.
FIXED = {
    ("inverse_dynamics(outputs)", "loads"): (None, "dynamics/inverse.py:_fast: loads = as_loads(loads)"),
    ("inverse_dynamics(outputs)", "outputs"): (3, "dynamics/fast.py:check_outputs: as_names(outputs, ...)"),
    ("inverse_dynamics(out=array)", "outputs"): (1j, "dynamics/fast.py:check_outputs: as_names(outputs, ...)"),
    ("inverse_dynamics_chunks", "loads"): (None, "dynamics/stream.py:inverse_dynamics_chunks: as_loads(loads)"),
    ("inverse_dynamics_chunks", "outputs"): (3, "dynamics/fast.py:check_outputs: as_names(outputs, ...)"),
    ("inverse_dynamics_chunks", "motion_chunks"): (None, "dynamics/stream.py:inverse_dynamics_chunks: refuse a "
                                                        "non-iterable motion_chunks up front"),
    ("design.motion_envelope", "frequencies"): ("abc", "design/envelope.py:motion_envelope: as_array(frequencies, "
                                                       "(None,), 'frequencies', dim='frequency', gt=0)"),
    ("design.motion_envelope", "rtol"): ("abc", "design/envelope.py:motion_envelope: as_float(rtol, 'rtol', positive=True, "
                                               "lt=1)"),
    ("design.motion_envelope", "samples_per_period"): ("abc", "design/envelope.py:motion_envelope: as_int("
                                                               "samples_per_period, 'samples_per_period', ge=..., le=...)"),
    ("design.size_actuators", "duty_cycle"): (None, "design/capacity.py:size_actuators: refuse a non-sequence "
                                                    "duty_cycle and non-pair items naming duty_cycle[k]"),
    ("design.size_actuators", "limits"): ("abc", "design/capacity.py:size_actuators: as_instance(limits, 'limits', "
                                                 "ActuatorLimits) (or design_args)"),
}

#: Arguments whose every value is accepted: free text; and (case, argument) pairs not fuzzed
#: because their large valid values are merely slow (a 1 GHz output rate of a simulation).
FREE = {"name"}
SLOW = {("forward_dynamics", "sample_rate")}
#: Calls that some valid-looking mutations legitimately make singular or unreachable.
PHYSICAL = (hexadyn.SingularPoseError, hexadyn.UnreachablePoseError)


def check_contract(func, kwargs, arg, names):
    """Call ``func(**kwargs)``; any exception must be in the contract and name ``names``."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.simplefilter("ignore", RuntimeWarning)  # overflow in user arithmetic is theirs
        warnings.simplefilter("error", np.exceptions.ComplexWarning)  # a RuntimeWarning, but a dropped imaginary part is ours
        try:
            with np.errstate(all="ignore"):
                func(**kwargs)
        except HexadynError as exc:
            assert isinstance(exc, (ValueError, TypeError)), f"{arg}: {type(exc).__name__} is neither: {exc}"
            message = str(exc)
            assert "\n" not in message.strip() or len(message.splitlines()) <= 3, message
            if not isinstance(exc, PHYSICAL):
                assert any(n in message for n in names), f"{arg}: message names none of {names}: {message!r}"
        except Exception as exc:  # noqa: BLE001 (this is the point of the test)
            pytest.fail(f"{arg}={kwargs[arg]!r:.80}: {type(exc).__name__} escaped: {exc}"[:600])


def _fuzzed(case) -> list[str]:
    """The arguments of a case that the fuzz replaces."""
    valid = CASES[case][1]
    return sorted(k for k in valid if k not in FREE and (case, k) not in SLOW)


def _fuzz_one(case, data):
    func, valid, names = CASES[case]
    arg = data.draw(st.sampled_from(_fuzzed(case)), label="argument")
    value = data.draw(st.sampled_from(mutations(valid[arg])), label="value")
    kwargs = dict(valid, **{arg: value})
    check_contract(func, kwargs, arg, names.get(arg, (arg,)))


@pytest.mark.parametrize("case", sorted(set(CASES) - SLOW_CASES))
@settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_api_contract(case, data):
    _fuzz_one(case, data)


@pytest.mark.parametrize("case", sorted(SLOW_CASES))
@settings(max_examples=5, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_api_contract_slow_cases(case, data):
    _fuzz_one(case, data)


@pytest.mark.parametrize("case", sorted(CASES))
def test_every_argument_survives_every_mutation_of_one_kind(case):
    """Deterministic sweep: every argument with the most common junk (None, a string, a huge int, complex)."""
    func, valid, names = CASES[case]
    values = (None, "abc", 1j) if case in SLOW_CASES else (None, "abc", 10**400, 1j, float("nan"), _Opaque())
    for arg in _fuzzed(case):
        for value in values:
            check_contract(func, dict(valid, **{arg: value}), arg, names.get(arg, (arg,)))


def test_valid_cases_are_valid():
    """The fuzz's base calls succeed, so every failure above is the mutation's."""
    for case, (func, valid, _) in CASES.items():
        func(**valid)


@pytest.mark.parametrize("func, kwargs, arg", [
    (hexadyn.inverse_dynamics, dict(hexapod=None, motion=MOTION), "hexapod"),
    (hexadyn.leg_forces, dict(hexapod=None, pose=POSE), "hexapod"),
    (hexadyn.forward_kinematics, dict(hexapod="tanaka", leg_lengths=LENGTHS), "hexapod"),
    (hexadyn.leg_lengths, dict(hexapod=3, pose=POSE), "hexapod"),
    (Motion.sinusoidal, dict(neutral=HEX, components=[("surge", Sinusoid(0.01, 1.0))], duration=1.0,
                             sample_rate=10.0), "components"),
])
def test_wrong_objects_are_type_errors_naming_the_argument(func, kwargs, arg):
    with pytest.raises(TypeError, match=arg) as info:
        func(**kwargs)
    assert isinstance(info.value, HexadynError)


@pytest.mark.parametrize("case, arg", sorted(FIXED))
def test_former_violations_are_fixed(case, arg):
    """The violations found at the boundary of the fast path, streaming and the design
    analyses after issue 12's first pass, each with the value that showed it."""
    func, valid, names = CASES[case]
    value, _ = FIXED[(case, arg)]
    check_contract(func, dict(valid, **{arg: value}), arg, names.get(arg, (arg,)))
