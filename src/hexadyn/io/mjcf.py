"""The same hexapod as a MuJoCo model (MJCF XML), to simulate it or cross-check hexadyn.

Model (all in SI, angles in radians, built at the neutral pose; see docs/report.md):

* ``world``: the base, a site ``B{i}`` at each base joint, the base frame O at the origin.
* per leg i = 1..6: a body ``leg{i}_cylinder`` at B_i, its z axis along the leg at the
  neutral pose, hung on a **universal joint** (hinges ``leg{i}_u1`` about its x axis and
  ``leg{i}_u2`` about its y axis); a child body ``leg{i}_piston`` on a **slide joint**
  ``leg{i}_slide`` along z (``qpos`` = stretch, length minus neutral length), whose origin is
  the platform joint A_i (site ``leg{i}_A``); a **force actuator** ``leg{i}`` (a ``motor``,
  gear 1, unlimited) on the slide: ``ctrl`` = leg force [N], positive pushes the platform away
  from the base, as in hexadyn.
* ``platform``: a free body at the neutral pose carrying the moving body's mass, centre of
  mass and full inertia (platform and payloads combined; a site per payload COM), sites
  ``A{i}`` at the platform joints and ``O'`` at its origin.
* six ``connect`` equality constraints join ``leg{i}_A`` to ``A{i}`` (spherical joints at
  the platform) and close the loops: 6 x (2 + 1) + 6 = 24 DOF minus 18 constraints = 6.

Legs: with a :class:`~hexadyn.LegModel` the cylinder and piston get its masses, COM
positions and transverse inertias (axial inertia ``axial_inertia_ratio`` times the
transverse one, as hexadyn neglects it).  Massless legs cannot be simulated; they get
``min_mass`` [kg] at their joint (cylinder COM at B_i, piston COM at A_i, so the base takes
the cylinder's weight and each piston adds ``min_mass g`` to its leg's force) and
``min_inertia`` [kg m^2]: :func:`effective_legs` returns that model, so hexadyn can be asked
for exactly the same physics.

Leg stiffness and damping: with compliant legs (:class:`~hexadyn.Actuator` ``stiffness``,
a hydraulic ``bulk_modulus``, ``damping``) each slide joint gets MuJoCo's joint spring and
damper, ``stiffness`` = the leg's stiffness at the neutral pose (a linear spring; the oil
column's change with the piston position is not exported), ``damping`` = the leg's damping
and ``springref`` = ``F_hold / k``: the spring alone holds the neutral pose statically
(gravity, effective legs) at ``ctrl = 0``, so ``ctrl`` is the force added to the holding force.

Solver: ``timestep`` 1 ms, ``implicitfast`` integrator, Newton solver (tolerance 1e-10, 100
iterations), contacts disabled, gravity set explicitly (MuJoCo's default is 9.81, hexadyn's
9.80665).  Equality constraints are soft in MuJoCo; ``solref = (2 timestep, 1)`` (the
stiffest time constant MuJoCo accepts at that step) and ``solimp = (0.9999, 0.9999,
0.001)`` make them stiff: holding the neutral pose, the joints separate by about 1e-7 m and
the actuator forces match hexadyn's static forces to better than 1e-4 relative (measured in
tests/crosscheck/test_mujoco.py).
"""

from __future__ import annotations

from os import PathLike
from xml.sax.saxutils import quoteattr

import numpy as np

from .._arrays import as_choice, as_float

__all__ = ["to_mjcf", "write_mjcf", "effective_legs", "DEFAULT_TIMESTEP"]

#: Default integration step [s].
DEFAULT_TIMESTEP = 1e-3


def _f(x) -> str:
    return " ".join(f"{float(v):.12g}" for v in np.atleast_1d(x))


def _quat_z_to(u: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) rotating +z onto the unit vector ``u`` (shortest arc)."""
    z = np.array([0.0, 0.0, 1.0])
    c = float(np.dot(z, u))
    if c < -1.0 + 1e-12:
        return np.array([0.0, 1.0, 0.0, 0.0])
    axis = np.cross(z, u)
    q = np.array([1.0 + c, *axis])
    return q / np.linalg.norm(q)


def _quat_from_matrix(R: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    x, y, z, w = Rotation.from_matrix(R).as_quat()
    return np.array([w, x, y, z])


def effective_legs(hexapod, *, min_mass: float = 1e-3, min_inertia: float = 1e-6):
    """The leg model the MJCF file carries (a :class:`~hexadyn.LegModel`).

    Zero masses and inertias are raised to ``min_mass`` and ``min_inertia`` (MuJoCo needs
    moving bodies with mass); a massless cylinder gets its COM at B_i, a massless piston at
    A_i.  ``hexapod.with_legs(effective_legs(hexapod))`` in hexadyn is the same physics as
    the MuJoCo model.
    """
    from ..model.legs import LegModel

    legs = hexapod.legs or LegModel()
    mc = np.where(legs.cylinder_mass > 0, legs.cylinder_mass, min_mass)
    mp = np.where(legs.piston_mass > 0, legs.piston_mass, min_mass)
    ec = np.where(legs.cylinder_mass > 0, legs.cylinder_com, 0.0)
    ep = np.where(legs.piston_mass > 0, legs.piston_com, 0.0)
    ic = np.where(legs.cylinder_inertia > 0, legs.cylinder_inertia, min_inertia)
    ip = np.where(legs.piston_inertia > 0, legs.piston_inertia, min_inertia)
    return LegModel(cylinder_mass=mc, cylinder_com=ec, cylinder_inertia=ic, piston_mass=mp, piston_com=ep,
                    piston_inertia=ip, name=(legs.name or "legs") + " (as in the MJCF model)")


def to_mjcf(
    hexapod,
    *,
    gravity=None,
    timestep: float = DEFAULT_TIMESTEP,
    joint: str = "universal",
    min_mass: float = 1e-3,
    min_inertia: float = 1e-6,
    axial_inertia_ratio: float = 1e-3,
    solref: tuple[float, float] | None = None,
    solimp: tuple[float, float, float] = (0.9999, 0.9999, 0.001),
) -> str:
    """MJCF XML text of ``hexapod`` at its neutral pose (see the module notes).

    Parameters
    ----------
    hexapod : Hexapod
    gravity : float or array_like, shape (3,), [m/s^2]
        Default standard gravity 9.80665 along -z.
    timestep : float, [s]
    joint : {"universal", "ball"}
        Base joint of each leg: two hinges, or a ball joint (then the leg may spin about its
        axis, a free mode of tiny inertia).
    min_mass, min_inertia : float
        Stand-ins for massless legs, see :func:`effective_legs`.
    axial_inertia_ratio : float
        Inertia of a leg body about its own axis, as a fraction of its transverse inertia.
    solref, solimp
        Softness of the loop-closing ``connect`` constraints (MuJoCo's solref/solimp);
        ``solref`` defaults to ``(2 timestep, 1)``.
    """
    from ..dynamics.inverse import STANDARD_GRAVITY, gravity_vector
    from ..kinematics.rotation import rpy_matrix

    joint = as_choice(joint, "joint", ("universal", "ball"))
    timestep = as_float(timestep, "timestep", dim="time", positive=True)
    g = gravity_vector(STANDARD_GRAVITY if gravity is None else gravity)
    solref = (2.0 * timestep, 1.0) if solref is None else tuple(solref)
    legs = effective_legs(hexapod, min_mass=min_mass, min_inertia=min_inertia)
    q0 = hexapod.neutral_pose
    R0 = rpy_matrix(q0[3:])
    p0 = q0[:3]
    A_world = p0 + hexapod.platform_joints @ R0.T
    B = hexapod.base_joints
    L0 = hexapod.neutral_leg_lengths
    size = hexapod.size
    r_leg = 0.04 * size
    springs = _leg_springs(hexapod, legs, g)
    x = _header(hexapod, g, timestep, solref, solimp, p0, B, size)
    for i in range(6):
        x += _leg_bodies(i, B[i], A_world[i], L0[i], legs, joint, r_leg, axial_inertia_ratio, hexapod.leg_limits, springs)
    x += _platform_body(hexapod, p0, R0, size)
    x += _constraints_and_sensors()
    return "\n".join(x) + "\n"


def _header(hexapod, g, timestep, solref, solimp, p0, B, size) -> list[str]:
    """The model's options, defaults and the fixed world: floor, base, base joints B_i."""
    x = ['<mujoco model=' + quoteattr(f"hexadyn {hexapod.name}") + '>',
         "  <!-- written by hexadyn.io.mjcf: SI units; leg i = actuator leg{i}, ctrl = leg force [N], "
         "positive pushes the platform away from the base; slide qpos = stretch [m] -->",
         '  <compiler angle="radian" inertiafromgeom="false" autolimits="true"/>',
         f'  <option timestep="{timestep:.12g}" gravity="{_f(g)}" integrator="implicitfast" solver="Newton" '
         'iterations="100" tolerance="1e-10" ls_iterations="50">',
         '    <flag contact="disable"/>',
         "  </option>",
         "  <default>",
         f'    <equality solref="{_f(solref)}" solimp="{_f(solimp)}"/>',
         '    <geom contype="0" conaffinity="0" group="1"/>',
         '    <site size="0.004" group="2"/>',
         "  </default>",
         "  <visual><global offwidth=\"1280\" offheight=\"960\"/></visual>",
         "  <worldbody>",
         f'    <light pos="0 0 {3 * size + p0[2]:.6g}" dir="0 0 -1" directional="true"/>',
         f'    <geom name="floor" type="plane" size="{2 * size:.6g} {2 * size:.6g} 0.01" pos="0 0 {min(B[:, 2].min(), 0) - 0.02 * size:.6g}" rgba="0.85 0.87 0.9 1"/>',
         f'    <geom name="base" type="cylinder" size="{np.linalg.norm(B[:, :2], axis=1).max() * 1.1:.6g} {0.02 * size:.6g}" '
         f'pos="0 0 {B[:, 2].mean() - 0.02 * size:.6g}" rgba="0.6 0.65 0.7 1"/>',
         '    <site name="O" pos="0 0 0" size="0.006" rgba="1 1 1 1"/>']
    for i in range(6):
        x.append(f'    <site name="B{i + 1}" pos="{_f(B[i])}" rgba="0.2 0.25 0.3 1"/>')
    return x


def _leg_bodies(i, B, A, L0, legs, joint, r_leg, axial_inertia_ratio, limits, springs) -> list[str]:
    """Leg ``i + 1``: its cylinder on the base joint, its piston on the slide (the actuator)."""
    n = i + 1
    quat = _quat_z_to((A - B) / L0)
    mc, ec, ic = legs.cylinder_mass[i], legs.cylinder_com[i], legs.cylinder_inertia[i]
    mp, ep, ip = legs.piston_mass[i], legs.piston_com[i], legs.piston_inertia[i]
    x = [f'    <body name="leg{n}_cylinder" pos="{_f(B)}" quat="{_f(quat)}">',
         f'      <inertial pos="0 0 {ec:.12g}" mass="{mc:.12g}" diaginertia="{ic:.12g} {ic:.12g} {ic * axial_inertia_ratio:.12g}"/>']
    if joint == "universal":
        x.append(f'      <joint name="leg{n}_u1" type="hinge" axis="1 0 0"/>')
        x.append(f'      <joint name="leg{n}_u2" type="hinge" axis="0 1 0"/>')
    else:
        x.append(f'      <joint name="leg{n}_ball" type="ball"/>')
    x.append(f'      <geom type="capsule" fromto="0 0 0 0 0 {0.6 * L0:.6g}" size="{r_leg:.6g}" rgba="0.3 0.45 0.7 1"/>')
    x.append(f'      <body name="leg{n}_piston" pos="0 0 {L0:.12g}">')
    x.append(f'        <inertial pos="0 0 {-ep:.12g}" mass="{mp:.12g}" diaginertia="{ip:.12g} {ip:.12g} {ip * axial_inertia_ratio:.12g}"/>')
    rng = ""
    if limits is not None:
        rng = f' range="{limits[i, 0] - L0:.12g} {limits[i, 1] - L0:.12g}"'
    if springs is not None:
        k, c, ref = (float(v[i]) for v in springs)
        rng += f' stiffness="{k:.12g}" springref="{ref:.12g}" damping="{c:.12g}"'
    x.append(f'        <joint name="leg{n}_slide" type="slide" axis="0 0 1"{rng}/>')
    x.append(f'        <geom type="capsule" fromto="0 0 {-0.55 * L0:.6g} 0 0 0" size="{0.6 * r_leg:.6g}" rgba="0.75 0.75 0.78 1"/>')
    x.append(f'        <site name="leg{n}_A" pos="0 0 0"/>')
    x.append("      </body>")
    x.append("    </body>")
    return x


def _platform_body(hexapod, p0, R0, size) -> list[str]:
    """The moving body (platform and payloads) on a free joint, its joints A_i as sites."""
    body = hexapod.moving_body
    I = body.inertia
    A = hexapod.platform_joints
    x = [f'    <body name="platform" pos="{_f(p0)}" quat="{_f(_quat_from_matrix(R0))}">',
         "      <freejoint name=\"platform\"/>",
         f"      <!-- moving body: {hexapod.platform.mass:.6g} kg platform"
         + "".join(f" + {p.mass:.6g} kg payload {k + 1}" for k, p in enumerate(hexapod.payloads))
         + " (combined by the parallel-axis theorem) -->",
         f'      <inertial pos="{_f(body.com)}" mass="{body.mass:.12g}" '
         f'fullinertia="{_f([I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2]])}"/>',
         f'      <geom name="platform" type="cylinder" size="{np.linalg.norm(A[:, :2], axis=1).max() * 1.1:.6g} {0.015 * size:.6g}" '
         f'pos="0 0 {A[:, 2].mean() + 0.015 * size:.6g}" rgba="0.89 0.7 0.39 0.9"/>',
         '      <site name="O\'" pos="0 0 0" size="0.006" rgba="1 1 1 1"/>']
    for i in range(6):
        x.append(f'      <site name="A{i + 1}" pos="{_f(A[i])}" rgba="0.36 0.24 0 1"/>')
    for k, p in enumerate(hexapod.payloads):
        x.append(f'      <site name="payload{k + 1}_com" pos="{_f(p.com)}" size="0.008" rgba="0.8 0.2 0.2 1"/>')
    x.append("    </body>")
    x.append("  </worldbody>")
    return x


def _constraints_and_sensors() -> list[str]:
    """The loop-closing connects, the leg motors and the sensors."""
    x = ["  <equality>"]
    x += [f'    <connect name="leg{i + 1}_platform_joint" site1="leg{i + 1}_A" site2="A{i + 1}"/>' for i in range(6)]
    x += ["  </equality>", "  <actuator>"]
    x += [f'    <motor name="leg{i + 1}" joint="leg{i + 1}_slide" gear="1"/>' for i in range(6)]
    x += ["  </actuator>", "  <sensor>"]
    x += [f'    <actuatorfrc name="force{i + 1}" actuator="leg{i + 1}"/>' for i in range(6)]
    x += [f'    <jointpos name="stretch{i + 1}" joint="leg{i + 1}_slide"/>' for i in range(6)]
    x += ['    <framepos name="platform_pos" objtype="site" objname="O\'"/>',
          '    <framequat name="platform_quat" objtype="site" objname="O\'"/>',
          "  </sensor>", "</mujoco>"]
    return x


def _leg_springs(hexapod, legs, g):
    """(k, c, springref) per leg (6,) each, or None for legs without stiffness."""
    from ..dynamics.inverse import leg_forces
    from ..dynamics.stiffness import leg_damping, leg_stiffness

    act = hexapod.actuator
    if act is None or not act.compliant:
        return None
    k = leg_stiffness(hexapod, hexapod.neutral_leg_lengths)
    F = leg_forces(hexapod.with_legs(legs), hexapod.neutral_pose, gravity=g)
    return k, leg_damping(hexapod), F / k


def write_mjcf(path: str | PathLike, hexapod, **kwargs) -> None:
    """Write :func:`to_mjcf` of ``hexapod`` to ``path`` atomically."""
    from .._files import write_text

    write_text(path, to_mjcf(hexapod, **kwargs))
