"""The package version, written in this one place (pyproject.toml reads it through hatch)."""

__version__ = "0.2.0"
