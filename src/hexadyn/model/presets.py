"""Built-in hexapods, usable without any file.

``tanaka2015`` is the platform of the seed paper (Tanaka et al. 2015, Table 1).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .._arrays import as_float
from ..errors import ModelError
from .hexapod import Hexapod
from .rigid_body import RigidBody

__all__ = ["tanaka2015", "PRESETS", "get", "describe"]

# Table 1, in mm; row i is leg i + 1 (A_1i platform joints, B_1i base joints)
_TANAKA_A_MM = np.array(
    [
        [119.8, 127.5, -60.0],
        [50.5, 167.5, -60.0],
        [-170.3, 40.0, -60.0],
        [-170.3, -40.0, -60.0],
        [50.5, -167.5, -60.0],
        [119.8, -127.5, -60.0],
    ]
)
_TANAKA_B_MM = np.array(
    [
        [221.4, 40.0, 50.0],
        [-76.0, 211.7, 50.0],
        [-145.3, 171.7, 50.0],
        [-145.3, -171.7, 50.0],
        [-76.0, -211.7, 50.0],
        [221.4, -40.0, 50.0],
    ]
)

#: Table 1 motion ranges about the neutral pose, SI: x, y, z [m]; roll, pitch, yaw [rad].
TANAKA2015_RANGES = {
    "x": 0.090,
    "y": 0.090,
    "z": 0.050,
    "roll": float(np.deg2rad(18.0)),
    "pitch": float(np.deg2rad(18.0)),
    "yaw": float(np.deg2rad(30.0)),
}


def tanaka2015(neutral_height: float = 0.25) -> Hexapod:
    """The hydraulic hexapod of Tanaka et al. (2015), Table 1, in SI units.

    Platform mass 4.0 kg; inertia diag(44100, 44100, 88200) kg mm^2 = diag(0.0441, 0.0441,
    0.0882) kg m^2 about O' (a thin disc of radius 210 mm); centre of mass at O'.

    Parameters
    ----------
    neutral_height : float, [m]
        Height of the platform centroid O' above the base centroid O at the home pose.
        **Assumed**: the paper does not state it; 0.25 m is hexadyn's documented default.

    Notes
    -----
    Table 1's coordinates are rounded to 0.1 mm, so the platform's three-fold symmetry holds
    to about 1e-3 relative, not to machine precision.  The paper gives no leg stroke, so no
    leg limits are set.
    """
    neutral_height = as_float(neutral_height, "neutral_height", dim="length", error=ModelError)
    platform = RigidBody(
        mass=4.0,
        com=np.zeros(3),
        inertia=np.diag([44100.0, 44100.0, 88200.0]) * 1e-6,
        name="platform (Table 1)",
    )
    return Hexapod(
        base_joints=_TANAKA_B_MM * 1e-3,
        platform_joints=_TANAKA_A_MM * 1e-3,
        platform=platform,
        neutral_pose=[0.0, 0.0, neutral_height, 0.0, 0.0, 0.0],
        name="tanaka2015",
    )


#: Name -> (factory, one-line description) of every built-in hexapod.
PRESETS: dict[str, tuple[Callable[..., Hexapod], str]] = {
    "tanaka2015": (
        tanaka2015,
        "Tanaka et al. 2015, Table 1: hydraulic 6-6 hexapod, 4 kg disc platform, "
        "neutral height 0.25 m (assumed)",
    ),
}


def get(name: str, **kwargs) -> Hexapod:
    """The preset ``name`` built with ``kwargs``; a ``KeyError`` lists the valid names."""
    try:
        factory, _ = PRESETS[name]
    except KeyError:
        raise KeyError(f"unknown preset {name!r}; valid presets: {', '.join(sorted(PRESETS))}") from None
    return factory(**kwargs)


def describe() -> dict[str, str]:
    """Name -> one-line description of every preset."""
    return {name: text for name, (_, text) in PRESETS.items()}
