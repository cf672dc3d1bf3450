"""Writing a config: :func:`dump_config`, a schema_version 1 TOML text that loads back identically."""

from __future__ import annotations

import dataclasses
from typing import Any

import numpy as np

from ...errors import ArgumentError
from .schema import SCHEMA_VERSION

__all__ = ["dump_config"]


def dump_config(hexapod, *, gravity=None, motion: dict | None = None, loads=(), max_condition: float | None = None) -> str:
    """A schema_version 1 TOML text describing ``hexapod`` exactly (SI numbers).

    Every joint, the neutral pose, the platform and each payload are written out in full
    (not as a preset), with shortest round-trip float reprs, so ``load_config`` gives a hexapod
    equal to ``hexapod``.  ``motion`` (a dict in the ``[motion]`` schema), constant ``loads``
    (ExternalLoad) and ``gravity`` (a (3,) vector [m/s^2]) are added if given.
    """
    from ..toml_writer import dumps

    def floats(a):
        return np.asarray(a, dtype=float).tolist()

    h = hexapod
    doc: dict[str, Any] = {
        "schema_version": SCHEMA_VERSION,
        "units": {"length": "m", "angle": "rad", "mass": "kg", "inertia": "kg*m^2", "time": "s",
                  "frequency": "Hz", "force": "N", "moment": "N*m", "acceleration": "m/s^2",
                  "speed": "m/s", "pressure": "Pa", "flow": "m^3/s", "damping": "N*s/m",
                  "angular_speed": "rad/s", "volume": "m^3"},
    }
    hx: dict[str, Any] = {"name": h.name, "neutral_pose": floats(h.neutral_pose),
                          "base_joints": floats(h.base_joints), "platform_joints": floats(h.platform_joints)}
    if h.leg_limits is not None:
        hx["leg_limits"] = floats(h.leg_limits)
    hx["platform"] = {"name": h.platform.name, "mass": float(h.platform.mass),
                      "com": floats(h.platform.com), "inertia": floats(h.platform.inertia)}
    doc["hexapod"] = hx
    if h.payloads:
        doc["payload"] = [{"name": b.name, "mass": float(b.mass), "com": floats(b.com), "inertia": floats(b.inertia)}
                          for b in h.payloads]
    if h.legs is not None:
        from ...model.legs import _FIELDS

        doc["legs"] = {"name": h.legs.name, **{f: floats(getattr(h.legs, f)) for f in _FIELDS}}
    if h.actuator is not None:
        doc["actuator"] = _dump_actuator(h.actuator, floats)
        stiffness = _dump_stiffness(h.actuator, floats)
        if stiffness:
            doc["stiffness"] = stiffness
    if gravity is not None:
        doc["gravity"] = floats(gravity)
    if motion is not None:
        doc["motion"] = motion
    if loads:
        out = []
        for ld in loads:
            if ld.samples != 1:
                raise ArgumentError(f"dump_config: load {ld.name!r} varies in time; only constant loads can be written")
            out.append({"name": ld.name, "force": floats(ld.force[0]), "moment": floats(ld.moment[0]),
                        "point": floats(ld.point), "frame": ld.frame})
        doc["load"] = out
    if max_condition is not None:
        doc["analysis"] = {"max_condition": float(max_condition)}
    return "# hexadyn config (schema_version 1), written by hexadyn.io.config.dump_config; SI units\n" + dumps(doc)


def _dump_actuator(act, floats) -> dict:
    """The ``[actuator]`` table of an Actuator (friction, drive, limits; SI)."""
    out: dict[str, Any] = {"name": act.name}
    for key in ("friction", "hydraulic", "electric"):
        part = getattr(act, key)
        if part is not None:
            out[key] = {f.name: floats(getattr(part, f.name)) for f in dataclasses.fields(part) if f.name not in _OIL}
    if act.limits is not None:
        out["limits"] = {k: (floats(v) if k == "stroke" else v) for k, v in dataclasses.asdict(act.limits).items()
                         if v is not None and k not in _MODAL}
    return out


_OIL = {"bulk_modulus": "bulk_modulus", "dead_volume": "dead_volume", "stroke": "cylinder_stroke"}
_MODAL = ("min_frequency", "min_stiffness")


def _dump_stiffness(act, floats) -> dict:
    """The ``[stiffness]`` table of an Actuator: strut, oil column, damping, modal limits (SI)."""
    out: dict[str, Any] = {}
    if act.stiffness is not None:
        out["leg_stiffness"] = floats(act.stiffness)
    if act.damping is not None:
        out["leg_damping"] = floats(act.damping)
    if act.hydraulic is not None:
        for field, key in _OIL.items():
            value = getattr(act.hydraulic, field)
            if value is not None and not (field == "dead_volume" and not np.any(value)):
                out[key] = floats(value)
    if act.limits is not None:
        out.update({k: getattr(act.limits, k) for k in _MODAL if getattr(act.limits, k) is not None})
    return out
