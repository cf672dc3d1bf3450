"""How a forward-dynamics run ends: its status, and the terminal events that stop it.

:class:`SimulationStatus` names the ends; ``_StopEvents`` gives
:func:`scipy.integrate.solve_ivp` the events of a leg reaching its length limits and of the
pose becoming singular, and locates the one that fired.  Used by
:mod:`hexadyn.dynamics.forward`.
"""

from __future__ import annotations

import math
from enum import Enum

import numpy as np

from ..model.hexapod import Hexapod
from ._forward_setup import _Model

__all__ = ["SimulationStatus"]


class SimulationStatus(str, Enum):
    """How a simulation ended."""

    #: Reached the end of ``t_span``.
    COMPLETED = "completed"
    #: A leg reached one of its length limits (``event_leg`` says which).
    LEG_LIMIT = "leg_limit"
    #: The leg Jacobian's condition number reached ``max_condition``.
    SINGULAR = "singular"
    #: The integrator failed (``message`` says why).
    FAILED = "failed"


class _StopEvents:
    """The terminal events of a run, for :func:`scipy.integrate.solve_ivp`: a leg reaching its
    length limits (``hexapod.leg_limits``), the pose becoming singular (``max_condition``)."""

    def __init__(self, hexapod: Hexapod, model: _Model, y0: np.ndarray, max_condition: float | None):
        from ._platform_kernels import _det_state, _leg_margin, _singular_margin

        self.functions = []
        self.max_condition = max_condition
        a, b = model.a, model.b
        self.a, self.b = a, b
        limits = hexapod.leg_limits
        if limits is not None:
            lo, hi = np.ascontiguousarray(limits[:, 0]), np.ascontiguousarray(limits[:, 1])
            self.lo, self.hi = lo, hi

            def leg_limit(t, y):
                return _leg_margin(y, a, b, lo, hi)

            leg_limit.terminal = True
            leg_limit.direction = -1
            self.functions.append(leg_limit)
        if max_condition is not None and np.isfinite(max_condition):
            logmax = math.log(max_condition)
            self.logmax = logmax

            # min of the condition margin and of det J / det J(t0): a fast motion may cross the
            # singularity within one step, between two samples of the condition number, but det J
            # changes sign there, which cannot be missed
            det0 = _det_state(y0, a, b)

            def singular(t, y):
                return _singular_margin(y, a, b, logmax, det0)

            singular.terminal = True
            singular.direction = -1
            self.functions.append(singular)

    def located(self, sol, t_start: float):
        """(status, message, event_time, event_leg, state) of the event that stopped ``sol``,
        a solve_ivp solution with dense output of the segment begun at ``t_start``."""
        from ._platform_kernels import _cond_margin

        which = [i for i, te in enumerate(sol.t_events) if te.size]
        ev = self.functions[which[0]]
        event_time = float(sol.t_events[which[0]][0])
        ye = sol.y_events[which[0]][0]
        if ev.__name__ == "leg_limit":
            return self._leg_limit(event_time, ye)
        if _cond_margin(np.ascontiguousarray(ye), self.a, self.b, self.logmax) > 1e-9:
            # det J changed sign: go back to where the condition number hit the limit
            from scipy.optimize import brentq

            def margin(t):
                return _cond_margin(np.ascontiguousarray(sol.sol(t)), self.a, self.b, self.logmax)

            ta = sol.t[-2] if sol.t.size > 1 else t_start
            if margin(ta) > 0:
                event_time = brentq(margin, ta, event_time, xtol=1e-12)
                ye = sol.sol(event_time)
        message = f"the pose became singular (condition number {self.max_condition:.3g}) at t = {event_time:.6g} s"
        return SimulationStatus.SINGULAR, message, event_time, None, ye

    def _leg_limit(self, event_time, ye):
        from ._platform_kernels import _legs_state

        lo, hi = self.lo, self.hi
        Lbuf, Ldbuf, Rbuf, Jbuf = np.empty(6), np.empty(6), np.empty((3, 3)), np.empty((6, 6))
        _legs_state(ye, self.a, self.b, Rbuf, Lbuf, Ldbuf, Jbuf)
        margin = np.minimum(Lbuf - lo, hi - Lbuf)
        event_leg = int(np.argmin(margin)) + 1
        side = "minimum" if (Lbuf - lo)[event_leg - 1] < (hi - Lbuf)[event_leg - 1] else "maximum"
        message = f"leg {event_leg} reached its {side} length {Lbuf[event_leg - 1]:.6g} m at t = {event_time:.6g} s"
        return SimulationStatus.LEG_LIMIT, message, event_time, event_leg, ye
