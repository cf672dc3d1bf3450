"""Config files: a hexapod, a motion, payloads, loads and settings described in TOML (schema_version 1).

The file is the command line's input (``hexadyn run``, ``check``, ``simulate``, ``workspace``);
quantities carry their units here, at the edge, and leave as SI floats.  One concern per
module: ``quantities`` (unit-bearing value validators), ``schema`` (the pydantic models, one
per table), ``errors`` (:class:`ConfigError`; locating a problem by dotted key and line,
valid-key suggestions), ``load`` (TOML -> validated spec), ``build`` and ``simulation``
(spec -> Hexapod, Motion, loads, actuator, design and simulation settings), ``columns``
(the CSV files a config names), ``settings`` (:class:`Config` and the settings it holds),
``dump`` (:func:`dump_config`, which :func:`load_config` reads back into an identical model)
and ``sweep_file`` (the ``[sweep]`` files of ``hexadyn sweep``).  The format is documented
in ``docs/config.md``.  May import: ``design``, ``dynamics``, ``kinematics``, ``model``, the
boundary helpers (``units``, ``_arrays``, ``_files``) and ``errors``; never ``viz``,
``papers`` or ``cli``.
"""

from __future__ import annotations

from .dump import dump_config
from .errors import ConfigError
from .load import load_config, loads_config
from .schema import SCHEMA_VERSION, ConfigSpec
from .settings import Config, DesignSettings, SimulationSettings

__all__ = ["SCHEMA_VERSION", "Config", "ConfigError", "ConfigSpec", "DesignSettings", "SimulationSettings",
           "load_config", "loads_config", "dump_config"]
