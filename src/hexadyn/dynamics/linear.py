"""Linear state-space models of the platform on its compliant legs, about an equilibrium.

At a pose held statically (zero velocity; the legs push the holding forces ``F_hold`` of
gravity, payloads and constant loads) each leg's axial force is

    F_i = F_hold,i - k_i (L_i - L_i0 - s_i) - c_i (L_i' - s_i') + dF_i

with ``k``, ``c`` the legs' stiffness and damping (:class:`hexadyn.Actuator`), ``dF`` an
added actuator force and ``s`` a displacement of the base joint along the leg axis (towards
the platform).  Linearised in the twist coordinates ``xi = (dp, dtheta)`` (base axes, at O'),

    M xi'' + C xi' + K xi = J^T dF + J^T diag(k) s + J^T diag(c) s'

(:func:`hexadyn.modes` for M, C, K).  The state is ``x = (xi, xi')``.  With base-motion
inputs and leg damping the ``s'`` term is absorbed by the usual change of state
``x2 = xi' - M^-1 J^T diag(c) s`` (state names ``v..._shifted``); the outputs stay the true
quantities (``D`` carries the difference).  With no leg stiffness (force-source legs) the model is the free platform
driven by leg forces (only the geometric term of the holding forces acts as a stiffness).

Outputs are deviations from the equilibrium: ``"pose"`` (x, y, z [m], roll, pitch, yaw
[rad]), ``"twist"`` (velocity of O' and angular velocity), ``"leg_lengths"`` (``J xi - s``),
``"leg_velocities"`` and ``"leg_forces"`` (the axial force above, minus ``F_hold``); the last two
depend on ``s'`` (an improper model) and are refused with base-motion inputs (``leg_forces``
only with damping).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import as_array, as_batch, as_bool, as_names
from ..errors import ArgumentError, HexadynError, optional_import
from ..kinematics.rotation import euler_rate_matrix, rpy_matrix
from ..model.hexapod import MAX_CONDITION, Hexapod, as_hexapod
from ..model.loads import ExternalLoad
from .inverse import STANDARD_GRAVITY, gravity_vector
from .modes import mass_matrix
from .stiffness import _stiffness_parts, leg_damping

__all__ = ["LinearModel", "linearize", "INPUTS", "OUTPUTS"]

INPUTS = ("leg_forces", "base_motion")
OUTPUTS = ("pose", "twist", "leg_lengths", "leg_velocities", "leg_forces")

_XI = ("x_m", "y_m", "z_m", "rx_rad", "ry_rad", "rz_rad")
_RATE = ("vx_m_per_s", "vy_m_per_s", "vz_m_per_s", "wx_rad_per_s", "wy_rad_per_s", "wz_rad_per_s")
_POSE = ("x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad")
_LEG = {"leg_lengths": "length_{}_m", "leg_velocities": "speed_{}_m_per_s", "leg_forces": "force_{}_N"}


@dataclass(frozen=True, eq=False)
class LinearModel:
    """``x' = A x + B u``, ``y = C x + D u`` about an equilibrium (deviations, SI units).

    Attributes
    ----------
    A, B, C, D : ndarray, shapes (12, 12), (12, m), (p, 12), (p, m)
    state_names, input_names, output_names : tuple of str
        With units: ``x_m`` ... ``rz_rad`` (twist displacement), ``vx_m_per_s`` ...
        ``wz_rad_per_s``; inputs ``dforce_i_N`` and ``base_i_m``; outputs as in the module notes.
    pose : (6,), [m, rad]
        The equilibrium pose.
    holding_forces : (6,), [N]
        The leg forces that hold it.
    leg_stiffness, leg_damping : (6,), [N/m], [N s/m]
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple[str, ...]
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]
    pose: np.ndarray
    holding_forces: np.ndarray
    leg_stiffness: np.ndarray
    leg_damping: np.ndarray

    @property
    def poles(self) -> np.ndarray:
        """Eigenvalues of A [1/s], sorted by magnitude (the exact damped poles)."""
        w = np.linalg.eigvals(self.A)
        return w[np.argsort(np.abs(w), kind="stable")]

    def frequency_response(self, frequencies: ArrayLike) -> np.ndarray:
        """``C (j 2 pi f I - A)^-1 B + D``, shape (F, p, m), at frequencies f [Hz] (F,)."""
        f, _ = as_batch(frequencies, (), "frequencies", dim="frequency", ge=0.0)
        eye = np.eye(self.A.shape[0])
        out = []
        for fk in f:
            try:
                out.append(self.C @ np.linalg.solve(2j * np.pi * fk * eye - self.A, self.B) + self.D)
            except np.linalg.LinAlgError:
                raise ArgumentError(f"frequencies: {fk:g} Hz is a pole of the model (j 2 pi f I - A is singular); "
                                    "the response is infinite there") from None
        return np.array(out)

    def to_statespace(self):
        """The model as a python-control ``StateSpace`` (``pip install control``)."""
        control = optional_import("control", "LinearModel.to_statespace")
        return control.ss(self.A, self.B, self.C, self.D, states=list(self.state_names),
                          inputs=list(self.input_names), outputs=list(self.output_names))


def linearize(
    hexapod: Hexapod,
    pose: ArrayLike,
    *,
    inputs: str | Sequence[str] = "leg_forces",
    outputs: str | Sequence[str] = ("pose", "leg_lengths"),
    geometric: bool = True,
    loads: Sequence[ExternalLoad] = (),
    gravity: float | ArrayLike = STANDARD_GRAVITY,
    max_condition: float = MAX_CONDITION,
) -> LinearModel:
    """Linear model of the platform about the equilibrium at ``pose``.

    Parameters
    ----------
    hexapod : Hexapod
        Leg stiffness and damping from its ``actuator`` (none: force-source legs), leg
        inertia from ``hexapod.legs``.
    pose : array_like, shape (6,), [m, rad]
    inputs : str or sequence of {"leg_forces", "base_motion"}
        ``"leg_forces"``: six added actuator forces [N]; ``"base_motion"``: six base-joint
        displacements along the leg axes, towards the platform [m].
    outputs : str or sequence of {"pose", "twist", "leg_lengths", "leg_velocities", "leg_forces"}
    geometric, loads, gravity, max_condition
        As :func:`hexadyn.stiffness_matrix`.

    Returns
    -------
    LinearModel
    """
    hexapod = as_hexapod(hexapod)
    try:
        q = as_array(pose, (6,), "pose")
    except HexadynError as exc:
        raise type(exc)(f"{exc} (linearize takes one pose)") from None
    ins = as_names(inputs, "inputs", INPUTS)
    outs = as_names(outputs, "outputs", OUTPUTS)
    geometric = as_bool(geometric, "geometric")
    g = gravity_vector(gravity)
    c = leg_damping(hexapod)
    if "base_motion" in ins:
        improper = [o for o in outs if o == "leg_velocities" or (o == "leg_forces" and np.any(c > 0))]
        if improper:
            raise ArgumentError(f"outputs: {improper[0]!r} with base_motion inputs depends on the base velocity s' "
                             "(not a proper state-space model); use pose, twist or leg_lengths")
    K_e, K_g, J, F_hold, k = _stiffness_parts(hexapod, q[None], loads, g, max_condition)
    K = (K_e + K_g if geometric else K_e)[0]
    J, F_hold, k = J[0], F_hold[0], k[0]
    M = mass_matrix(hexapod, q, max_condition=max_condition)
    Minv = np.linalg.inv(M)
    C_damp = J.T @ (c[:, None] * J)
    A = np.block([[np.zeros((6, 6)), np.eye(6)], [-Minv @ K, -Minv @ C_damp]])
    B_blocks, shift, in_names = [], [], []  # shift: xi' = x2 + shift @ u
    base_shift = Minv @ J.T * c  # M^-1 J^T diag(c)
    for name in ins:
        if name == "leg_forces":
            B_blocks.append(np.vstack([np.zeros((6, 6)), Minv @ J.T]))
            shift.append(np.zeros((6, 6)))
            in_names += [f"dforce_{i + 1}_N" for i in range(6)]
        else:
            B_blocks.append(np.vstack([base_shift, Minv @ (J.T * k - C_damp @ base_shift)]))
            shift.append(base_shift)
            in_names += [f"base_{i + 1}_m" for i in range(6)]
    B = np.hstack(B_blocks)
    S = np.hstack(shift)  # (6, m)
    shifted = "base_motion" in ins and np.any(c > 0)
    state_names = _XI + tuple(n.replace("_", "_shifted_", 1) if shifted else n for n in _RATE)
    C, D, out_names = _outputs(outs, ins, q, J, k, c, S)
    return LinearModel(A=A, B=B, C=C, D=D, state_names=state_names,
                       input_names=tuple(in_names), output_names=out_names, pose=q, holding_forces=F_hold,
                       leg_stiffness=k, leg_damping=c)


def _outputs(outs, ins, q, J, k, c, S):
    """C (p, 12), D (p, m) and the names of the outputs; ``S`` maps the inputs to the velocity
    shift (``xi' = x2 + S u``)."""
    n_in = S.shape[1]
    # rows of y as maps of (xi, xi', dF, s)
    sel_F = np.zeros((6, n_in))
    sel_s = np.zeros((6, n_in))
    for j, name in enumerate(ins):
        (sel_F if name == "leg_forces" else sel_s)[:, 6 * j:6 * j + 6] = np.eye(6)
    RE = rpy_matrix(q[3:]) @ euler_rate_matrix(q[3:])
    pose_map = np.eye(6)
    pose_map[3:, 3:] = np.linalg.inv(RE)
    Cs, Ds, out_names = [], [], []
    for name in outs:
        if name == "pose":
            Cx, Cv, Du = pose_map, np.zeros((6, 6)), np.zeros((6, n_in))
        elif name == "twist":
            Cx, Cv, Du = np.zeros((6, 6)), np.eye(6), np.zeros((6, n_in))
        elif name == "leg_lengths":
            Cx, Cv, Du = J, np.zeros((6, 6)), -sel_s
        elif name == "leg_velocities":
            Cx, Cv, Du = np.zeros((6, 6)), J, np.zeros((6, n_in))
        else:  # leg_forces: -k (J xi - s) - c J xi' + dF (no s' term: checked above)
            Cx, Cv, Du = -k[:, None] * J, -c[:, None] * J, sel_F + k[:, None] * sel_s
        # xi' = x2 + S u: the velocity part's feed-through
        D_row = Du + Cv @ S
        Cs.append(np.hstack([Cx, Cv]))
        Ds.append(D_row)
        out_names += list(_POSE if name == "pose" else _RATE if name == "twist" else
                          [_LEG[name].format(i + 1) for i in range(6)])
    return np.vstack(Cs), np.vstack(Ds), tuple(out_names)
