"""Building library objects from a validated spec: hexapod, motion, loads, actuator, design.

Each builder turns one table of a :class:`~.schema.ConfigSpec` into the library's object and
re-raises the library's own errors as :class:`~.errors.ConfigError` at the table's key, so a
message such as ``LegModel.piston_mass: ...`` becomes ``FILE: legs.piston_mass (line N): ...``.
The ``[simulation]`` table is built by :mod:`.simulation`.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import numpy as np

from ...errors import HexadynError
from .columns import _read_columns
from .errors import ConfigError, _located, _strip_owner, _wrap
from .schema import _AXIS_KEYS, ActuatorSpec, ConfigSpec, DesignSpec, HexapodSpec, LoadSpec, MotionSpec
from ..._arrays import sample_count
from .settings import Config, DesignSettings, _SinusoidalMotion
from .simulation import _build_simulation

def _build(spec: ConfigSpec, where: str, lines, base: Path, units: dict[str, str]) -> Config:
    """The :class:`Config` of ``spec``; ``base`` is the folder relative file names resolve against."""
    from ...dynamics.inverse import STANDARD_GRAVITY

    hexapod = _add_parts(_build_hexapod(spec.hexapod, where, lines), spec, where, lines)
    gravity = np.array(spec.gravity if spec.gravity is not None else (0.0, 0.0, -STANDARD_GRAVITY))
    motion = None
    if spec.motion is not None:
        motion = _build_motion(spec.motion, hexapod, where, lines, base, lazy=spec.simulation is None)
    loads = _build_loads(spec.load, motion, where, lines, base)
    return Config(
        path=Path(where) if where != "<config>" else None,
        hexapod=hexapod, _motion=motion, loads=tuple(loads), gravity=gravity,
        max_condition=spec.analysis.max_condition, spec=spec, source="\n".join(lines),
        design=_build_design(spec.design, hexapod, where, lines),
        simulation=_build_simulation(spec.simulation, motion, loads, where, lines, base),
    )


def _body(spec, name_default: str, base=None):
    """A RigidBody from a ``[...platform]`` table, keys not given taken from ``base``."""
    from ...model.rigid_body import RigidBody

    if spec is None:
        return base
    kw = {} if base is None else {"mass": base.mass, "com": base.com, "inertia": base.inertia, "name": base.name}
    if spec.name is not None:
        kw["name"] = spec.name
    kw.setdefault("name", name_default)
    if spec.mass is not None:
        kw["mass"] = spec.mass
    if spec.com is not None:
        kw["com"] = spec.com
    kw.setdefault("com", (0.0, 0.0, 0.0))
    if spec.inertia is not None:
        kw["inertia"] = spec.inertia
    return RigidBody(**kw)


def _build_hexapod(h: HexapodSpec, where, lines):
    """The ``[hexapod]`` table: a preset with changes, or a geometry given in full."""
    from ...model import presets
    from ...model.hexapod import Hexapod

    try:
        try:
            platform = _body(h.platform, "platform", None if h.preset is None else presets.get(h.preset).platform)
        except HexadynError as exc:
            raise _wrap(where, lines, "hexapod.platform", exc) from None
        if h.preset is not None:
            hexapod = presets.get(h.preset)
            if h.neutral_height is not None:
                hexapod = hexapod.with_neutral_height(h.neutral_height)
            changes: dict[str, Any] = {"platform": platform}
            for key in ("neutral_pose", "base_joints", "platform_joints", "leg_limits", "name"):
                if getattr(h, key) is not None:
                    changes[key] = getattr(h, key)
            return dataclasses.replace(hexapod, **changes)
        pose = h.neutral_pose if h.neutral_pose is not None else (0.0, 0.0, h.neutral_height, 0.0, 0.0, 0.0)
        return Hexapod(
            base_joints=h.base_joints, platform_joints=h.platform_joints, platform=platform,
            neutral_pose=pose, leg_limits=h.leg_limits, name=h.name or "custom",
        )
    except ConfigError:
        raise
    except HexadynError as exc:
        raise _wrap(where, lines, "hexapod", exc) from None


def _add_parts(hexapod, spec: ConfigSpec, where, lines):
    """``hexapod`` with the ``[[payload]]`` bodies, the ``[legs]`` and the ``[actuator]``."""
    from ...model.legs import LegModel
    from ...model.rigid_body import RigidBody

    for k, ps in enumerate(spec.payload):
        try:
            if ps.inertia is None:
                body = RigidBody.point_mass(ps.mass, ps.com, name=ps.name)
            else:
                body = RigidBody(mass=ps.mass, com=ps.com, inertia=ps.inertia, name=ps.name)
            hexapod = hexapod.with_payload(body)
        except HexadynError as exc:
            raise _wrap(where, lines, f"payload[{k}]", exc) from None
    if spec.legs is not None:
        try:
            hexapod = hexapod.with_legs(LegModel(**dict(spec.legs)))
        except HexadynError as exc:
            raise _wrap(where, lines, "legs", _strip_owner(exc, "LegModel")) from None
    if spec.actuator is not None:
        hexapod = hexapod.with_actuator(_build_actuator(spec.actuator, where, lines))
    if spec.stiffness is not None:
        hexapod = hexapod.with_actuator(_add_stiffness(hexapod.actuator, spec.stiffness, where, lines))
    return hexapod


def _add_stiffness(act, s, where, lines):
    """The actuator with the ``[stiffness]`` table's compliance, damping and modal limits."""
    from ...model.actuators import Actuator, ActuatorLimits

    act = Actuator() if act is None else act
    changes: dict[str, Any] = {}
    hyd_keys = {"bulk_modulus": "bulk_modulus", "dead_volume": "dead_volume", "cylinder_stroke": "stroke"}
    hyd = {field: getattr(s, key) for key, field in hyd_keys.items() if getattr(s, key) is not None}
    if hyd:
        if act.hydraulic is None:
            key = next(k for k in hyd_keys if getattr(s, k) is not None)
            raise ConfigError(_located(where, f"stiffness.{key}", lines, "the oil column needs an [actuator.hydraulic] table"))
        try:
            changes["hydraulic"] = dataclasses.replace(act.hydraulic, **hyd)
        except HexadynError as exc:
            raise _wrap(where, lines, "stiffness", _config_key(_strip_owner(exc, "HydraulicCylinder"))) from None
    for key, field in (("leg_stiffness", "stiffness"), ("leg_damping", "damping")):
        if getattr(s, key) is not None:
            changes[field] = getattr(s, key)
    modal = {k: getattr(s, k) for k in ("min_frequency", "min_stiffness") if getattr(s, k) is not None}
    try:
        if modal:
            changes["limits"] = dataclasses.replace(act.limits or ActuatorLimits(), **modal)
        return dataclasses.replace(act, **changes)
    except HexadynError as exc:
        raise _wrap(where, lines, "stiffness", _config_key(_strip_owner(_strip_owner(exc, "Actuator"), "ActuatorLimits"))) from None


def _config_key(msg: str) -> str:
    """'stiffness: leg 3 ...' -> 'leg_stiffness: leg 3 ...': the library's field as the [stiffness] key."""
    for field, key in (("stiffness", "leg_stiffness"), ("damping", "leg_damping"), ("stroke", "cylinder_stroke")):
        if msg.startswith(field + ":"):
            return key + msg[len(field):]
    return msg


def _build_actuator(a: ActuatorSpec, where, lines):
    """The ``[actuator]`` table: friction, a hydraulic or electric drive, ratings."""
    from ...model.actuators import Actuator, ActuatorLimits, ElectricActuator, Friction, HydraulicCylinder

    parts = {}
    for key, cls, spec in (("friction", Friction, a.friction), ("hydraulic", HydraulicCylinder, a.hydraulic),
                           ("electric", ElectricActuator, a.electric), ("limits", ActuatorLimits, a.limits)):
        if spec is None:
            continue
        try:
            parts[key] = cls(**dict(spec))
        except HexadynError as exc:
            raise _wrap(where, lines, f"actuator.{key}", _strip_owner(exc, cls.__name__)) from None
    return Actuator(name=a.name, **parts)


def _build_design(d: DesignSpec, hexapod, where, lines) -> DesignSettings:
    """The ``[design]`` table; stroke, speed and force default to the actuator's ratings."""
    from ...design import JointLimits
    from ...model.actuators import ActuatorLimits

    rated = hexapod.actuator.limits if hexapod.actuator is not None and hexapod.actuator.limits is not None else None
    values = {k: getattr(d, k, None) if getattr(d, k, None) is not None else (getattr(rated, k) if rated is not None else None)
              for k in ("stroke", "speed", "force", "min_frequency", "min_stiffness")}
    try:
        limits = ActuatorLimits(**values)
    except HexadynError as exc:
        raise _wrap(where, lines, "design", _strip_owner(exc, "ActuatorLimits")) from None
    try:
        joints = JointLimits(base_max_angle=d.base_max_angle, platform_max_angle=d.platform_max_angle)
    except HexadynError as exc:
        raise _wrap(where, lines, "design", _strip_owner(exc, "JointLimits")) from None
    axes = tuple(_AXIS_KEYS[a] for a in d.axes)
    return DesignSettings(limits=limits, joints=joints, clearance=d.clearance, max_condition=d.max_condition,
                          frequencies=tuple(d.frequencies), axes=axes, workspace_samples=d.workspace_samples,
                          orientation=tuple(d.orientation))


def _build_motion(m: MotionSpec, hexapod, where, lines, base: Path, lazy: bool = False):
    """The ``[motion]`` table: sums of sinusoids, or sampled poses from a CSV file."""
    from ...kinematics.motion import AXES, Motion, Sinusoid

    try:
        if m.file is None:
            comps = {}
            for key in _AXIS_KEYS:
                terms = getattr(m, key)
                if terms:
                    comps[_AXIS_KEYS[key]] = [Sinusoid(t.amplitude, t.frequency, t.phase, t.offset) for t in terms]
            n = sample_count(m.duration, m.sample_rate, names=("motion.duration", "motion.sample_rate"))
            # where a refusal to build it (past the memory budget) points: 'FILE: motion (line N): '
            located = _located(where, "motion", lines, "")
            built = _SinusoidalMotion(hexapod.neutral_pose, comps, float(m.sample_rate), n, float(m.fade_in), located)
            if lazy:  # built when used (or streamed in chunks: Config.motion_chunks)
                built.build(0, min(n, 2))  # the checks of the whole motion, on its first and last samples
                built.build(n - 1, n)
                return built
            built.check_memory(n)
            return Motion.sinusoidal(hexapod, comps, duration=m.duration, sample_rate=m.sample_rate, fade_in=m.fade_in)
        dims = {"time": "time", **{a: ("length" if a in ("x", "y", "z") else "angle") for a in AXES}}
        cols = _read_columns(m.file, m.units, dims, where, lines, "motion", base, required=tuple(dims),
                             expected="time, x, y, z, roll, pitch, yaw (or surge, sway, heave) with units")
        pose = np.column_stack([cols[a] for a in AXES])
        if m.relative:
            pose = pose + hexapod.neutral_pose
        return Motion.from_samples(cols["time"], pose, method=m.method, smoothing=m.smoothing)
    except ConfigError:
        raise
    except HexadynError as exc:
        key = "motion.file" if m.file else "motion"
        raise ConfigError(_located(where, key, lines, f"{m.file + ': ' if m.file else ''}{exc}")) from None


def _build_loads(specs: list[LoadSpec], motion, where, lines, base: Path) -> list:
    """The ``[[load]]`` tables: constant loads, or force/moment columns sampled at the motion's times."""
    from ...model.loads import ExternalLoad

    loads = []
    for k, ls in enumerate(specs):
        key = f"load[{k}]"
        try:
            if ls.file is not None:
                if motion is None:
                    raise ConfigError(_located(where, f"{key}.file", lines, "a load file needs a [motion] to give the sample times"))
                force, moment = _load_file(ls, motion, where, lines, key, base)
            else:
                force = ls.force if ls.force is not None else (0.0, 0.0, 0.0)
                moment = ls.moment if ls.moment is not None else (0.0, 0.0, 0.0)
            loads.append(ExternalLoad(force=force, moment=moment, point=ls.point, frame=ls.frame, name=ls.name))
        except ConfigError:
            raise
        except HexadynError as exc:
            raise _wrap(where, lines, key, exc) from None
    return loads


def _load_file(ls: LoadSpec, motion, where, lines, key, base):
    """Force (N, 3) [N] and moment (N, 3) [N m] of a load file, interpolated at the motion's times."""
    names = ("fx", "fy", "fz", "mx", "my", "mz")
    dims = {"time": "time", **{n: ("force" if n[0] == "f" else "moment") for n in names}}
    cols = _read_columns(ls.file, ls.units, dims, where, lines, key, base)
    if "time" not in cols:
        raise ConfigError(_located(where, f"{key}.file", lines, f"{ls.file}: needs a time column (e.g. time_s)"))
    if not any(n in cols for n in names):
        raise ConfigError(_located(where, f"{key}.file", lines, f"{ls.file}: no force or moment columns; expected some of fx_N, fy_N, fz_N, mx_N_m, my_N_m, mz_N_m"))
    t = cols["time"]
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise ConfigError(_located(where, f"{key}.file", lines, f"{ls.file}: time column must be strictly increasing, with at least 2 rows"))
    mt = motion.time
    if mt[0] < t[0] - 1e-12 or mt[-1] > t[-1] + 1e-12:
        raise ConfigError(_located(where, f"{key}.file", lines,
                          f"{ls.file}: covers t = {t[0]:.6g}..{t[-1]:.6g} s but the motion runs over {mt[0]:.6g}..{mt[-1]:.6g} s"))
    series = np.column_stack([np.interp(mt, t, cols[n]) if n in cols else np.zeros(mt.size) for n in names])
    return series[:, :3], series[:, 3:]
