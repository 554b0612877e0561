r"""The relaxation central scheme on the flat layout (paper eqs. (16)-(20)).

One driver runs every network.  A step of the first-order scheme is

1. the relaxation speed ``lam = max(|u| + c, |w|)`` over all cells (20) and
   ``dt = cfl min(dx) / lam`` (a smaller ``dt`` if a save time is reached);
2. the *face values* of every cell (first order: the cell average itself;
   a second-order variant reconstructs them -- only
   :meth:`CentralScheme.face_fluxes` changes);
3. interior fluxes, the central (relaxation-limit) flux
   ``F_{j+1/2} = (f_j + f_{j+1})/2 - lam/2 (U_{j+1} - U_j)`` (17), for all
   adjacent cells at once -- the few pairs straddling two vessels are
   overwritten in step 4;
4. node fluxes: every batch of node conditions gets the face values at its
   vessel ends and returns the ends' fluxes (18), scattered into the face-flux
   arrays;
5. the conservative update (16) and, for lumped node models, their advance.

All arrays are preallocated and the loops over cells are compiled
(:mod:`vesselnet.kernels`); the step has no Python loop over vessels or nodes,
only over node *batches* (one per node type and end count).
"""

from __future__ import annotations

import numpy as np

from . import kernels
from .errors import SimulationError
from .layout import Layout
from .nodes.base import EndTraces

__all__ = ["CentralScheme"]


class _BatchPlan:
    """Static gather/scatter data and work arrays of one node batch."""

    def __init__(self, batch, lay: Layout):
        self.condition = batch.condition
        self.cell = np.ascontiguousarray(batch.cell)
        self.orientation = np.ascontiguousarray(batch.orientation)
        self.static = dict(A0=lay.A0[self.cell], beta=lay.beta[self.cell], A_c=lay.A_c[self.cell],
                           p_ext=lay.p_ext[self.cell], orientation=self.orientation,
                           catheter=lay.catheter[self.cell], rho=lay.rho)
        self.g = np.empty((6, *self.cell.shape))  # traces A, u, w, v_A, v_u, p
        self.stateful = bool(self.condition.state_names)
        self.flux_A = None

    def traces(self, lam, t) -> EndTraces:
        g = self.g
        return EndTraces(A=g[0], u=g[1], w=g[2], v_A=g[3], v_u=g[4], p=g[5], lam=lam, t=t,
                         **self.static)

    def fluxes(self, lam, t):
        cond = self.condition
        if cond.kernel is not None:
            F_A, F_u, H = cond.kernel_call(self.g, self.static, lam, t)
        else:  # user-defined condition in plain Python
            F_A, F_u, H = cond.fluxes(self.traces(lam, t))
            F_A, F_u, H = (np.ascontiguousarray(np.broadcast_to(x, self.cell.shape), dtype=float)
                           for x in (F_A, F_u, H))
        self.flux_A = F_A
        return F_A, F_u, H


class CentralScheme:
    """First-order relaxation central scheme of the paper on a :class:`Layout`.

    Parameters
    ----------
    layout : Layout
        The flat network layout.
    cfl : float
        Courant number, ``dt lam = cfl dx`` (0.9 in the paper).
    """

    order = 1

    def __init__(self, layout: Layout, cfl: float = 0.9):
        self.layout = layout
        self.cfl = float(cfl)
        n = layout.size
        self.dx_min = float(layout.dx.min())
        self.inv_dx = 1.0 / layout.dx
        self.plans = [_BatchPlan(b, layout) for b in layout.batches]
        # work arrays: pressure, physical fluxes (rows A, u, w), face fluxes, next state
        self._p = np.empty(n)
        self._f = np.empty((3, n))
        self._FL = np.empty((3, n))  # flux through the left face of each cell
        self._FR = np.empty((3, n))  # flux through the right face of each cell
        self._next = np.empty((3, n))

    def initialise(self, U: np.ndarray) -> None:
        """Hand the traces of the initial state to every node condition (:meth:`NodeCondition.initialise`)."""
        lay = self.layout
        lam = self.speed(U)
        kernels.interior_fluxes(U[0], U[1], U[2], lay.A0, lay.beta, lay.A_c, lay.p_ext, lay.rho,
                                lam, self._p, self._f, self._FL, self._FR)
        for plan in self.plans:
            kernels.gather(U, self._f, self._p, plan.cell, plan.g)
            plan.condition.initialise(plan.traces(lam, 0.0))

    def speed(self, U: np.ndarray) -> float:
        """Relaxation speed ``max(|u| + c, |w|)`` over all cells (paper (20))."""
        lay = self.layout
        return kernels.speed(U[0], U[1], U[2], lay.beta, lay.A_c, lay.catheter, lay.rho)

    def face_fluxes(self, U: np.ndarray, lam: float, t: float):
        """Fluxes through the left and right face of every cell, ``(FL, FR)``, shape ``(3, cells)``.

        Interior faces get the central flux (17), faces at vessel ends the
        node fluxes (18).  A second-order variant changes only the face values
        fed to both.
        """
        lay = self.layout
        FL, FR, f, p = self._FL, self._FR, self._f, self._p
        kernels.interior_fluxes(U[0], U[1], U[2], lay.A0, lay.beta, lay.A_c, lay.p_ext, lay.rho,
                                lam, p, f, FL, FR)
        for plan in self.plans:
            kernels.gather(U, f, p, plan.cell, plan.g)
            F_A, F_u, H = plan.fluxes(lam, t)
            kernels.scatter(FL, FR, plan.cell, plan.orientation, F_A, F_u, H)
        return FL, FR

    def step(self, U: np.ndarray, t: float, dt_max: float) -> tuple[float, float]:
        """Advance ``U`` in place by one step of at most ``dt_max``; return ``(dt, lam)``.

        If the new state is not admissible, :class:`SimulationError` is raised
        and ``U`` is left at the last good state.
        """
        lam = self.speed(U)
        if not (np.isfinite(lam) and lam > 0.0):
            self._raise_state(U, t, "non-finite state")
        dt = min(self.cfl * self.dx_min / lam, dt_max)
        FL, FR = self.face_fluxes(U, lam, t)
        bad = kernels.update(U, FL, FR, self.inv_dx, self.layout.K_R, dt, self._next)
        if bad >= 0:
            self._raise_state(self._next, t, "")
        for plan in self.plans:
            if plan.stateful:
                plan.condition.advance(plan.traces(lam, t), plan.flux_A, dt)
        U[...] = self._next
        return dt, lam

    def check(self, U: np.ndarray, t: float) -> None:
        """Raise :class:`SimulationError` if the state has a non-positive area or a NaN."""
        if not (U[0].min() > 0.0 and np.isfinite(U[1:]).all()):
            self._raise_state(U, t, "")

    def _raise_state(self, U, t, message):
        bad = ~(U[0] > 0.0) | ~np.isfinite(U).all(axis=0)
        i = int(np.flatnonzero(bad)[0]) if bad.any() else 0
        vessel, cell = self.layout.locate(i)
        what = message or ("non-positive area" if np.isfinite(U[:, i]).all() else "non-finite value")
        raise SimulationError(f"{what} (A={U[0, i]:.6g}, u={U[1, i]:.6g}, w={U[2, i]:.6g})",
                              where=f"vessel {vessel}", cell=cell, time=t)


class MUSCLScheme(CentralScheme):
    r"""Second-order relaxation central scheme: MUSCL reconstruction + Heun (SSP-RK2).

    Face values come from limited slopes of ``(p, u, w)`` (pressure rather than
    area keeps rest states exactly at rest across taper and property jumps);
    the relaxation variables of a face are the physical fluxes of its values,
    so node conditions receive equilibrium traces, extrapolated to the vessel
    end and limited.  Cells next to a node use the one-sided difference towards
    the interior, so junctions, boundaries and the catheter tip stay second
    order for smooth flow.  Time integration is Heun's method with the
    relaxation speed ``lam^n`` of the step start (raised for the second stage
    if the predictor is faster); lumped node state is integrated with the same
    two stages.

    Parameters
    ----------
    layout : Layout
    cfl : float
        Courant number; 0.5 is the TVD bound of MUSCL with a forward-Euler
        stage and therefore of Heun's method.
    limiter : {'minmod', 'mc'}
    """

    order = 2
    LIMITERS = {"minmod": 0, "mc": 1}

    def __init__(self, layout: Layout, cfl: float = 0.5, limiter: str = "minmod"):
        super().__init__(layout, cfl)
        n = layout.size
        self.limiter = self.LIMITERS[limiter]
        self._first = np.zeros(n, dtype=np.bool_)
        self._last = np.zeros(n, dtype=np.bool_)
        self._first[layout.first] = True
        self._last[layout.last] = True
        self._UL = np.empty((3, n))
        self._UR = np.empty((3, n))
        self._pR = np.empty(n)
        self._fR = np.empty((3, n))
        self._stage = np.empty((3, n))

    def face_fluxes(self, U, lam, t):
        lay = self.layout
        UL, UR, FL, FR = self._UL, self._UR, self._FL, self._FR
        kernels.reconstruct(U, lay.A0, lay.beta, lay.A_c, lay.p_ext, self._first, self._last,
                            self.limiter, UL, UR)
        kernels.face_fluxes(UL, UR, lay.A0, lay.beta, lay.A_c, lay.p_ext, lay.rho, lam,
                            self._p, self._pR, self._f, self._fR, FL, FR)
        for plan in self.plans:
            kernels.gather_faces(UL, UR, self._f, self._fR, self._p, self._pR, plan.cell,
                                 plan.orientation, plan.g)
            F_A, F_u, H = plan.fluxes(lam, t)
            kernels.scatter(FL, FR, plan.cell, plan.orientation, F_A, F_u, H)
        return FL, FR

    def _advance_nodes(self, lam, t, dt):
        for plan in self.plans:
            if plan.stateful:
                plan.condition.advance(plan.traces(lam, t), plan.flux_A, dt)

    def step(self, U, t, dt_max):
        lam = self.speed(U)
        if not (np.isfinite(lam) and lam > 0.0):
            self._raise_state(U, t, "non-finite state")
        dt = min(self.cfl * self.dx_min / lam, dt_max)
        lay = self.layout
        saved = [{k: v.copy() for k, v in p.condition.state.items()} for p in self.plans]
        # stage 1: predictor U1 = U + dt L(U)
        U1 = self._next
        FL, FR = self.face_fluxes(U, lam, t)
        bad = kernels.update(U, FL, FR, self.inv_dx, lay.K_R, dt, U1)
        if bad >= 0:
            self._raise_state(U1, t, "")
        self._advance_nodes(lam, t, dt)
        # stage 2: U2 = U1 + dt L(U1), then U <- (U + U2) / 2
        lam2 = max(lam, self.speed(U1))
        U2 = self._stage
        FL, FR = self.face_fluxes(U1, lam2, t + dt)
        bad = kernels.update(U1, FL, FR, self.inv_dx, lay.K_R, dt, U2)
        if bad >= 0:
            self._raise_state(U2, t, "")
        self._advance_nodes(lam2, t + dt, dt)
        for plan, old in zip(self.plans, saved):
            for k, v in old.items():
                plan.condition.state[k][...] = 0.5 * (v + plan.condition.state[k])
        U2 += U
        U2 *= 0.5
        self.check(U2, t)  # reports the last good time
        U[...] = U2
        return dt, lam
