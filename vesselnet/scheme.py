r"""The relaxation central scheme on the flat layout (paper eqs. (16)-(20)).

One driver runs every network.  A step of the first-order scheme is

1. the relaxation speed ``lam = max(|u| + c, |w|)`` over all cells (20) and
   ``dt = cfl min(dx) / lam`` (a smaller ``dt`` if a save time is reached); with
   ``solver: {relaxation: local}`` a speed per interior face and per node instead, and
   ``dt = cfl min_i(dx_i / lam_i)`` (:class:`CentralScheme`, ``relaxation``);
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
only over node *batches* (one per node type and end count).  The first-order
step fuses these stages into two compiled passes around the node batches
(:class:`CentralScheme`); it allocates nothing.
"""

from __future__ import annotations

import numpy as np

from . import kernels, model
from .errors import SimulationError
from .layout import Layout
from .nodes.base import EndTraces, traces_of

__all__ = ["CentralScheme"]

_INF = float("inf")
_interior_fluxes = kernels.interior_fluxes
_advance_cells = kernels.advance_cells
_reconstruct = kernels.reconstruct
_limit_ends = kernels.limit_ends
_muscl_update = kernels.muscl_update


class _BatchPlan:
    """Static gather/scatter data and work arrays of one node batch.

    ``g`` (traces, rows ``A, u, w, v_A, v_u, p``) and ``out`` (fluxes, rows
    ``F_A, F_u, H``) are contiguous ``(rows, nodes, ends)`` arrays, preallocated
    once: views into flat buffers shared by all batches when the scheme passes
    them, so that one compiled call fills the traces of every batch and one
    scatters all their fluxes.
    """

    def __init__(self, batch, lay: Layout, g=None, out=None):
        self.condition = batch.condition
        self.cell = np.ascontiguousarray(batch.cell)
        self.orientation = np.ascontiguousarray(batch.orientation)
        law = np.stack([lay.A0[self.cell], lay.beta[self.cell], lay.A_c[self.cell],
                        lay.p_ext[self.cell]])
        self.static = dict(A0=law[0], beta=law[1], A_c=law[2], p_ext=law[3], law=law,
                           orientation=self.orientation, catheter=lay.catheter[self.cell],
                           rho=lay.rho)
        shape = self.cell.shape
        self.g = np.empty((6, *shape)) if g is None else g  # traces A, u, w, v_A, v_u, p
        self.out = np.empty((3, *shape)) if out is None else out  # fluxes F_A, F_u, H
        if self.g.shape != (6, *shape) or self.out.shape != (3, *shape):
            raise ValueError(f"batch buffers of shape {self.g.shape}, {self.out.shape} do not "
                             f"fit {shape} ends")
        self.stateful = bool(self.condition.state_names)
        self.compiled = self.condition.kernel is not None
        self.flux_A = self.out[0]
        g = self.g
        self._traces = traces_of(g, self.static, 0.0, 0.0)
        # the compiled path after the first call: the kernel itself, its arguments looked up
        # once (NodeCondition.kernel_call does the first call, with its set-up, and reports
        # failures)
        self._called = False
        self._kernel = type(self.condition).kernel
        self._kernel_params = self.condition.kernel_params
        self._args = (g, law, self.orientation, self.static["catheter"])
        self._rho = lay.rho
        # the kernel's arguments before (lam, out) when its parameters are one array at every
        # time (NodeCondition.fixed_params), after the first call
        self._fixed = None

    def traces(self, lam, t) -> EndTraces:
        """The batch's :class:`EndTraces` (views of ``g``; one object, re-used with ``lam, t``)."""
        tr = self._traces
        tr.lam = lam
        tr.t = t
        return tr

    def fluxes(self, lam, t):
        """Solve the batch on the gathered traces ``g``: the fluxes ``out``.

        ``out`` (shape ``(3, nodes, ends)``) unpacks as ``F_A, F_u, H = plan.fluxes(lam, t)``.
        """
        out = self.out
        fixed = self._fixed
        if fixed is not None:
            bad, _ = self._kernel(*fixed, lam, out)
            if bad >= 0:  # again through kernel_call, which raises naming the node
                self.condition.kernel_call(self.g, self.static, lam, t, out)
        elif self._called:
            bad, _ = self._kernel(*self._args, self._kernel_params(t), self._rho, lam, out)
            if bad >= 0:
                self.condition.kernel_call(self.g, self.static, lam, t, out)
        elif self.compiled:
            self.condition.kernel_call(self.g, self.static, lam, t, out)
            self._called = True
            if self.condition.fixed_params:
                self._fixed = (*self._args, self._kernel_params(t), self._rho)
        else:  # user-defined condition in plain Python (allocates; the slower path)
            for row, x in zip(out, self.condition.fluxes(self.traces(lam, t))):
                np.copyto(row, x)
        return out


class CentralScheme:
    """First-order relaxation central scheme of the paper on a :class:`Layout`.

    A step is two compiled calls around the node batches: :func:`kernels.interior_fluxes`
    (pressure, physical flux, the relaxation speed, the area jumps across tapered faces,
    a copy of the state and the traces of every node batch) and
    :func:`kernels.advance_cells` (the update in place, with the interior face fluxes
    computed on the fly and the node fluxes at the vessel ends).  Nothing is allocated
    per step.  After a step the face arrays ``_FL, _FR`` hold the fluxes of the faces at
    vessel ends only; :meth:`face_fluxes` fills them all.

    Parameters
    ----------
    layout : Layout
        The flat network layout.
    cfl : float
        Courant number, ``dt lam = cfl dx`` (0.9 in the paper).
    relaxation : {'global', 'local'}
        ``global`` (the paper's scheme): one speed ``lam`` over the whole network.
        ``local``: face-local speeds (:func:`kernels.local_speeds`): an interior
        face the larger of its two cells' speeds, a node the largest of its ends'
        cells', and ``dt = cfl min_i(dx_i / lam_i)`` with ``lam_i`` the larger of
        cell ``i``'s two faces' speeds (``docs/orders.md``, "Local relaxation
        speeds").
    """

    order = 1
    RELAXATIONS = ("global", "local")

    def __init__(self, layout: Layout, cfl: float = 0.9, relaxation: str = "global"):
        lay = self.layout = layout
        self.cfl = float(cfl)
        if relaxation not in self.RELAXATIONS:
            raise ValueError(f"relaxation {relaxation!r}: one of {self.RELAXATIONS}")
        self.relaxation = relaxation
        self._local = relaxation == "local"
        n = lay.size
        self.dx_min = float(lay.dx.min())
        self.inv_dx = 1.0 / lay.dx
        self._make_plans(lay)
        self._stateful = [plan for plan in self.plans if plan.stateful]
        # static per-cell data, stacked (every kernel argument costs time per call)
        self._law = np.stack([lay.sqrt_A0, lay.beta, lay.A_c, lay.p_ext])
        self._cellpar = np.stack([self.inv_dx, lay.K_R])
        self._cflag = np.zeros(n, dtype=np.uint8)  # kernels.FIRST | LAST | TAPERED
        self._cflag[lay.first] |= kernels.FIRST
        self._cflag[lay.last] |= kernels.LAST
        self._ends = np.flatnonzero(self._cflag & (kernels.FIRST | kernels.LAST)).astype(np.int64)
        self._fix = self._taper_runs(lay)
        faces = np.concatenate([np.arange(a, b) for a, b in self._fix] + [np.zeros(0, int)])
        self._cflag[faces] |= kernels.TAPERED
        # the tube law of those faces, rows 2 r_z (r_z: the root at zero pressure), 1 / beta, by
        # face (zero elsewhere; kernels.root_law_area_jump)
        a0, b0, _, e0 = kernels.face_law(lay.A0[faces], lay.A0[faces + 1], lay.beta[faces],
                                         lay.beta[faces + 1], lay.A_c[faces], lay.A_c[faces + 1],
                                         lay.p_ext[faces], lay.p_ext[faces + 1])
        self._fix_law = np.zeros((2, n))
        self._fix_law[0, faces] = 2.0 * model.root_at_pressure(0.0, np.sqrt(a0), b0, e0)
        self._fix_law[1, faces] = 1.0 / b0
        # work arrays: pressure, physical flux v_u, area jumps across the tapered faces j | j+1
        self._p = np.empty(n)
        self._f1 = np.empty(n)
        self._D = np.empty(n)
        self._speed_ref = np.zeros(1, dtype=np.int64)  # fastest cell of the last speed()
        self._flags = np.zeros(2, dtype=np.int64)  # fastest cell of the last step, any w != 0
        blocks = -(-n // kernels.SPEED_BLOCK)
        self._fast = np.zeros(blocks * kernels.SPEED_BLOCK, dtype=np.uint8)  # scratch
        # flux through the left / right face of each cell
        self._faces = np.empty((2, 3, n))
        self._FL, self._FR = self._faces
        self._old = np.empty((3, n))  # the step-start state
        self._next = np.empty((3, n))  # work array of subclasses
        # the kernels' arguments after the state (and lam, dt), looked up once
        self._interior_args = (self._law, lay.catheter, lay.rho, self._fix, self._fix_law,
                               self._flags, self._p, self._f1, self._D, self._fast, self._old,
                               self._gidx, self._G)
        self._advance_args = (self._f1, self._D, self._cflag, self._cellpar, self._flags,
                              self._ends, self._sidx, self._F, self._faces, self._old)
        self._solve = [plan.fluxes for plan in self.plans]
        if relaxation == "local":
            self._init_local(lay)

    def _init_local(self, lay: Layout) -> None:
        """Work arrays of the face-local speeds; the local step replaces :meth:`step`."""
        n = lay.size
        ends = [plan.cell.shape for plan in self.plans]
        nodes = np.cumsum([0] + [shape[0] for shape in ends])
        # the flat node of every end, in the order of the gathered traces (gidx)
        self._end_node = np.ascontiguousarray(np.concatenate(
            [o + np.repeat(np.arange(shape[0]), shape[1]) for o, shape in zip(nodes, ends)]
            + [np.zeros(0, int)]), dtype=np.int64)
        self._s = np.zeros(n)  # cell speeds max(|u| + c, |w|)
        self._lamF = np.zeros(n)  # speed of face i | i+1
        self._lamN = np.zeros(max(int(nodes[-1]), 1))  # speed of each node
        self._lamE = np.zeros(max(self._end_node.size, 1))  # speed of each end (its node's)
        # each batch's node speeds as a column (nodes, 1): what its kernel and EndTraces get
        for plan, a, b in zip(self.plans, nodes[:-1], nodes[1:]):
            plan.lam_local = self._lamN[a:b].reshape(-1, 1)
            # every solve of the batch with its nodes' speeds, whatever lam it is passed (the
            # global scheme's calls stay as they are)
            plan.fluxes = (lambda solve, lams: lambda lam, t: solve(lams, t))(plan.fluxes,
                                                                             plan.lam_local)
        self._local_args = (lay.beta, lay.A_c, lay.catheter, lay.rho, self._cflag, self.inv_dx,
                            self._gidx, self._end_node)
        self._faces_args = (self._cflag, self.inv_dx, self._gidx, self._end_node, self._lamF,
                            self._lamN, self._lamE)
        self._interior_local_args = (self._law, lay.catheter, lay.rho, self._fix, self._fix_law,
                                     self._flags, self._p, self._f1, self._D, self._old,
                                     self._gidx, self._G, self._s)
        self.step = self._step_local

    def _local_speeds(self, U, keep=False) -> float:
        """Fill the cell, face, node and end speeds of ``U``; the largest ``lam_i / dx_i``."""
        return kernels.local_speeds(U, *self._local_args, keep, self._s, self._lamF, self._lamN,
                                    self._lamE)

    def _make_plans(self, lay: Layout) -> None:
        """Node batches with their traces and fluxes in two flat buffers, and the index maps."""
        sizes = [b.cell.size for b in lay.batches]
        self._G = np.empty(6 * sum(sizes))
        self._F = np.empty(3 * sum(sizes))
        self.plans = []
        gidx, sidx = [], []
        og = of = 0
        for b, m in zip(lay.batches, sizes):
            shape = b.cell.shape
            plan = _BatchPlan(b, lay, g=self._G[og:og + 6 * m].reshape(6, *shape),
                              out=self._F[of:of + 3 * m].reshape(3, *shape))
            self.plans.append(plan)
            cell = plan.cell.ravel()
            k = np.arange(m)
            gidx.append(np.stack([cell, og + k, np.full(m, m)]))
            sidx.append(np.stack([cell, of + k, np.full(m, m), plan.orientation.ravel()]))
            og += 6 * m
            of += 3 * m
        self._gidx = np.ascontiguousarray(np.hstack(gidx) if gidx else np.zeros((3, 0)),
                                          dtype=np.int64)
        self._sidx = np.ascontiguousarray(np.hstack(sidx) if sidx else np.zeros((4, 0)),
                                          dtype=np.int64)

    @classmethod
    def _taper_runs(cls, lay: Layout) -> np.ndarray:
        """Runs ``[start, stop)`` of faces ``j | j+1`` inside a vessel where the tube law changes."""
        same = ((lay.A0[:-1] == lay.A0[1:]) & (lay.beta[:-1] == lay.beta[1:])
                & (lay.A_c[:-1] == lay.A_c[1:]) & (lay.p_ext[:-1] == lay.p_ext[1:]))
        inside = lay.vessel_of_cell[:-1] == lay.vessel_of_cell[1:]
        return cls._runs(~same & inside)

    @staticmethod
    def _runs(flags) -> np.ndarray:
        """Runs ``[start, stop)`` of the indices where ``flags`` holds, shape ``(runs, 2)``."""
        flag = np.concatenate([[False], np.asarray(flags, dtype=bool), [False]]).astype(np.int8)
        edges = np.flatnonzero(np.diff(flag))
        return np.ascontiguousarray(edges.reshape(-1, 2), dtype=np.int64)

    def _interior(self, U):
        """Pressure, physical flux, taper area jumps, state copy and batch traces; ``lam``."""
        return kernels.interior_fluxes(U, *self._interior_args)

    def initialise(self, U: np.ndarray) -> None:
        """Hand the traces of the initial state to every node condition (:meth:`NodeCondition.initialise`)."""
        lam = self._interior(U)
        if self.relaxation == "local":
            CentralScheme._local_speeds(self, U)  # (no reconstruction here)
        for plan in self.plans:
            plan.condition.initialise(plan.traces(self._node_lam(plan, lam), 0.0))

    def _node_lam(self, plan, lam):
        """The speed ``lam`` a node batch gets: the global number, or its nodes' local speeds."""
        return plan.lam_local if self.relaxation == "local" else lam

    def speed(self, U: np.ndarray) -> float:
        """Relaxation speed ``max(|u| + c, |w|)`` over all cells (paper (20))."""
        lay = self.layout
        return kernels.speed(U[0], U[1], U[2], lay.beta, lay.A_c, lay.catheter, lay.rho,
                             self._speed_ref, self._fast)

    def face_fluxes(self, U: np.ndarray, lam: float, t: float):
        """Fluxes through the left and right face of every cell, ``(FL, FR)``, shape ``(3, cells)``.

        Interior faces get the central flux (17), faces at vessel ends the
        node fluxes (18).  A second-order variant changes only the face values
        fed to both.  (:meth:`step` does not call this: it computes the same
        fluxes on the fly.)
        """
        FL, FR = self._FL, self._FR
        self._interior(U)
        if self.relaxation == "local":  # lam is then ignored: the local speeds of U
            self._local_speeds(U)
        kernels.central_fluxes(U, self._f1, self._D, self._cflag, self._face_lam(lam), FL, FR)
        for plan in self.plans:
            kernels.scatter(FL, FR, plan.cell, plan.orientation,
                            *plan.fluxes(self._node_lam(plan, lam), t))
        return FL, FR

    def _face_lam(self, lam):
        """The interior faces' speeds: the global number, or the face-local speeds."""
        return self._lamF if self.relaxation == "local" else lam

    def step(self, U: np.ndarray, t: float, dt_max: float) -> tuple[float, float]:
        """Advance ``U`` in place by one step of at most ``dt_max``; return ``(dt, lam)``.

        If the new state is not admissible, :class:`SimulationError` is raised
        and ``U`` is left at the last good state.
        """
        lam = _interior_fluxes(U, *self._interior_args)
        if not (lam > 0.0 and lam < _INF):
            self._raise_state(U, t, "non-finite state")
        dt = self.cfl * self.dx_min / lam
        if dt > dt_max:
            dt = dt_max
        for solve in self._solve:
            solve(lam, t)
        if not _advance_cells(U, lam, dt, *self._advance_args):
            bad = U.copy()
            rows = 3 if self._flags[1] else 2  # the w row is untouched if it is zero
            U[:rows] = self._old[:rows]
            self._raise_state(bad, t, "")
        for plan in self._stateful:
            plan.condition.advance(plan.traces(lam, t), plan.flux_A, dt)
        return dt, lam

    def _step_local(self, U: np.ndarray, t: float, dt_max: float) -> tuple[float, float]:
        """:meth:`step` with face-local relaxation speeds; returns ``(dt, max lam)``."""
        lam = kernels.interior_local(U, *self._interior_local_args)
        rate = kernels.local_faces(self._s, *self._faces_args)
        if not (lam > 0.0 and lam < _INF and rate < _INF):
            self._raise_state(U, t, "non-finite state")
        dt = self.cfl / rate
        if dt > dt_max:
            dt = dt_max
        for plan in self.plans:
            plan.fluxes(plan.lam_local, t)
        if not _advance_cells(U, self._lamF, dt, *self._advance_args):
            bad = U.copy()
            rows = 3 if self._flags[1] else 2
            U[:rows] = self._old[:rows]
            self._raise_state(bad, t, "")
        for plan in self._stateful:
            plan.condition.advance(plan.traces(plan.lam_local, t), plan.flux_A, dt)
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

    See ``docs/orders.md`` for the measured orders, the CFL range and the
    choice of limiter.

    *Reconstruction* (:func:`vesselnet.kernels.reconstruct`): slopes of
    ``(p, u)`` limited in the characteristic variables ``W+- = u +- p/(rho c)``
    of each cell, and of the catheter velocity ``w``; face areas from the face
    pressures (pressure rather than area keeps rest states exactly at rest
    across taper and property jumps).  Limiting ``(p, u)`` componentwise
    instead grows new oscillations at Riemann problems.  Limiters: ``minmod``,
    ``mc`` and ``mc-smooth`` -- MC, except where a characteristic variable is
    smooth over five cells (second differences of one sign, within a factor
    3), where its central slope is used: TVD limiters clip smooth extrema
    (pressure peaks) to first order, which costs 2 % (MC) to 9 % (minmod) of a
    pulse's amplitude over 10 m at 1 mm cells.  The relaxation variables of a
    face are the physical fluxes of its values, so node conditions receive
    equilibrium traces.

    *Cells next to a node* take the one-sided difference towards the interior
    (a second-order extrapolation to the vessel end), limited by minmod
    against the interior neighbour's slope; the node condition is solved with
    these traces, the ghost state of every end is recovered from its flux,
    ``q* = q + s (F - f(q)) / lam``, and the end cell's slope is limited so
    that its trace does not overshoot the ghost
    (:func:`vesselnet.kernels.limit_ends`); then the node is solved again
    with the limited traces.  For smooth flow the ghost equals the trace to
    O(dx^2), so junctions, boundaries and the catheter tip keep second order;
    at a discontinuity next to a node (a Riemann problem at a junction, the
    insertion of a catheter) the extrapolation would overshoot.  At a
    boundary with supercritical inflow the trace is the cell average.  If the
    first solve of a batch fails, its end cells fall back to cell-average
    traces (the first-order scheme) for that stage.  Neumann ends skip the
    first solve (their ghost is the trace: the limiting is void).

    *Time integration*: Heun's method, the first stage at ``t`` with the
    relaxation speed ``lam`` of the step start, the second at ``t + dt`` with
    ``max(lam, speed of the predictor)``.  Lumped node state (a Windkessel's
    capacitor pressure) is advanced over the first stage to feed the second
    stage, and then once more from the step-start state over ``dt`` with the
    mean of the two stages' end fluxes -- the volume the vessel update passes
    through the end.  For an ``advance`` that integrates exactly with the
    flux frozen this is second order; averaging two advances like the vessel
    states is first order (measured: 1.17 and falling for the capacitor
    pressure).

    Parameters
    ----------
    layout : Layout
    cfl : float
        Courant number; 0.5 (default) is the TVD bound of MUSCL with a
        forward-Euler stage and therefore of Heun's method; 0.7 still works,
        0.9 does not (docs/orders.md).
    limiter : {'minmod', 'mc', 'mc-smooth'}
    relaxation : {'global', 'local'}
        As for :class:`CentralScheme`; with ``local`` the cell speeds are those of
        the cell averages, the second stage's the larger of the step start's and
        the predictor's per cell, and ``dt`` that of the step start.
    """

    order = 2
    LIMITERS = {"minmod": 0, "mc": 1, "mc-smooth": 2}

    def __init__(self, layout: Layout, cfl: float = 0.5, limiter: str = "minmod",
                 relaxation: str = "global"):
        super().__init__(layout, cfl, relaxation)
        n = layout.size
        self.limiter = self.LIMITERS[limiter]
        self._first = np.zeros(n, dtype=np.bool_)
        self._last = np.zeros(n, dtype=np.bool_)
        self._first[layout.first] = True
        self._last[layout.last] = True
        # work arrays: cell pressure and impedance rho c, slopes (p, u, w), face areas (left,
        # right), interior face fluxes, fluxes of the faces at vessel ends, stage states
        self._pc = np.empty(n)
        self._zc = np.empty(n)
        self._S = np.zeros((3, n))
        self._AF = np.empty((2, n))
        # the cells' tube law, rows r_z = sqrt(A0) - p_ext / beta (the root at zero pressure), beta,
        # 1 / beta, A_c, and the cells whose wave speed needs the catheter area and |w|
        # (kernels.reconstruct)
        lay = layout
        r_z = model.root_at_pressure(0.0, lay.sqrt_A0, lay.beta, lay.p_ext)
        self._muscl_law = np.stack([r_z, lay.beta, 1.0 / lay.beta, lay.A_c])
        self._cath_runs = self._runs(lay.catheter)  # A_c = 0 elsewhere
        # any w != 0; the w slopes, the w face fluxes may be non-zero (kernels.reconstruct)
        self._wflags = np.ones(3, dtype=np.int64)
        # cells i whose five cells i-2 .. i+2 lie in one vessel (mc-smooth)
        v = layout.vessel_of_cell
        self._inner5 = np.zeros(n, dtype=np.bool_)
        if n >= 5:
            self._inner5[2:-2] = (v[:-4] == v[4:])
        self._Fc = np.empty((3, max(n - 1, 1)))
        self._FLm = np.zeros((3, n))
        self._FRm = np.zeros((3, n))
        self._U1 = np.empty((3, n))
        self._U2 = np.empty((3, n))
        # node ends whose slope is limited against a first node solve (Neumann's ghost is its
        # trace: nothing to limit), and which of them are boundaries
        from .nodes.neumann import Neumann

        self._limit_plans, which, boundary = [], [], []
        q = 0
        for plan in self.plans:
            m = plan.cell.size
            plan.solved = False  # by the last _limit (which never solves a Neumann batch)
            if not isinstance(plan.condition, Neumann):
                self._limit_plans.append((plan, np.arange(q, q + m)))
                which.append(np.arange(q, q + m))
            boundary += [plan.cell.shape[1] == 1] * m
            q += m
        self._which = np.ascontiguousarray(np.concatenate(which) if which else np.zeros(0),
                                           dtype=np.int64)
        # lumped node state: its step-start copy and the first stage's end fluxes
        self._lumped = [p for p in self.plans if p.stateful]
        self._saved = [{k: v.copy() for k, v in p.condition.state.items()} for p in self._lumped]
        self._F0 = [np.empty_like(p.flux_A) for p in self._lumped]
        self._boundary = np.array(boundary, dtype=np.bool_)
        # the kernels' arguments after the state (and lam, dt, ...), looked up once
        self._reconstruct_args = (self._muscl_law, lay.catheter, self._cath_runs, lay.rho,
                                  self._first, self._last, self._ends, self._inner5,
                                  self.limiter, self._pc, self._zc, self._S, self._AF,
                                  self._wflags, self._gidx, self._sidx, self._G)
        self._limit_args = (self._G, self._F, self._gidx, self._sidx, self._boundary,
                            self._first, self._last, self._pc, self._zc, self._muscl_law,
                            lay.rho, self._S, self._AF)
        self._update_args = (self._pc, self._S, self._AF, lay.rho, self._cflag, self._fix_law,
                             self._wflags, self._first, self._last, self._ends, self.inv_dx,
                             lay.K_R, self._sidx, self._F, self._Fc, self._FLm, self._FRm)

    def _reconstruct(self, U):
        """Cell pressures, impedances, limited slopes and face areas of ``U``; its speed ``lam``."""
        return _reconstruct(U, *self._reconstruct_args)

    def _local_speeds(self, U, keep=False) -> float:
        """:meth:`CentralScheme._local_speeds` from the impedances of the last reconstruction."""
        return kernels.local_speeds_zc(U, self._zc, self.layout.rho, self.layout.catheter,
                                       *self._local_args[4:], keep, self._s, self._lamF,
                                       self._lamN, self._lamE)

    def _limit(self, U, lam, t):
        """Limit the end cells of the reconstructed ``U`` against a first node solve.

        The first solve, on the extrapolated traces (gathered by reconstruct), gives the ghost
        states; :func:`kernels.limit_ends` limits the slopes and gathers the limited traces.
        ``plan.solved`` records which batches that solve reached (never the Neumann ones).
        """
        if not self._limit_plans:
            return
        which = self._which
        for plan, entries in self._limit_plans:
            plan.solved = False
            try:
                plan.fluxes(lam, t)
                plan.solved = True
            except SimulationError:  # these traces fail: cell averages instead
                kernels.zero_slopes(plan.cell, U, self._S, self._AF)
                which = np.setdiff1d(which, entries)
        _limit_ends(U, self._lamE if self._local else lam, which, *self._limit_args)

    def _node_fluxes(self, U, lam, t):
        """Limit the end cells of the reconstructed ``U``; solve every node batch (flat ``_F``)."""
        self._limit(U, lam, t)
        for plan in self.plans:
            plan.fluxes(lam, t)

    def _stage(self, U, lam, t, dt, out, base=None, base_w=True):
        """``out = U + dt L(U, t)`` of the reconstructed ``U``, or its mean with ``base``.

        ``U`` must have been reconstructed first (:meth:`_reconstruct`).

        Raises :class:`SimulationError` (time ``t``) with the first state that
        is not admissible, or from a node.
        """
        self._node_fluxes(U, lam, t)
        bad = self._update(U, lam, dt, out, base, base_w)
        if bad == -2:  # only the stage value before the mean with base is bad: report it
            self._update(U, lam, dt, out, None)
        if bad != -1:
            self._raise_state(out, t, "")

    def _update(self, U, lam, dt, out, base, base_w=True):
        return _muscl_update(U, self._lamF if self._local else lam, dt, base is not None, U if base is None else base, base_w,
                             out, *self._update_args)

    def face_fluxes(self, U, lam, t):
        """Fluxes through the left and right face of every cell, ``(FL, FR)`` (for inspection).

        The step itself does not store the interior faces (:func:`kernels.muscl_update`).
        """
        self._reconstruct(U)
        if self.relaxation == "local":  # lam is then ignored: the local speeds of U
            self._local_speeds(U)
        self._node_fluxes(U, lam, t)
        lay = self.layout
        kernels.scatter_flat(self._sidx, self._F, self._FLm, self._FRm)
        kernels.muscl_faces(U, self._pc, self._S, self._AF, lay.rho, self._face_lam(lam),
                            self._cflag,
                            self._fix_law, self._wflags, self._Fc)
        FL, FR = self._FLm.copy(), self._FRm.copy()
        kernels.face_arrays(self._Fc, self._first, self._last, FL, FR)
        return FL, FR

    def step(self, U, t, dt_max):
        """:meth:`CentralScheme.step` by Heun's method, with either relaxation.

        ``relaxation: local``: the time step from the face-local speeds, and in stage 2 per cell
        the larger of the step start's and the predictor's speed (``lam`` is then only the
        largest cell speed, for the record).
        """
        local = self._local
        lam = self._reconstruct(U)
        rate = self._local_speeds(U) if local else 0.0
        if not (lam > 0.0 and lam < _INF and rate < _INF):
            self._raise_state(U, t, "non-finite state")
        moving = bool(self._wflags[0])  # a catheter velocity of U is not zero
        dt = min(self.cfl / rate if local else self.cfl * self.dx_min / lam, dt_max)
        stateful, F0 = self._lumped, self._F0
        self._save_lumped()
        U1, U2 = self._U1, self._U2
        try:
            # stage 1: predictor U1 = U + dt L(U, t)
            self._stage(U, lam, t, dt, U1)
            for p, F in zip(stateful, F0):
                F[...] = p.flux_A
                p.condition.advance(p.traces(self._node_lam(p, lam), t), p.flux_A, dt)
            # stage 2: U2 = (U + U1 + dt L(U1, t + dt)) / 2
            if local:
                self._reconstruct(U1)
                if not self._local_speeds(U1, keep=True) < _INF:
                    self._raise_state(U1, t, "non-finite state")
                lam2 = lam
            else:
                lam2 = max(lam, self._reconstruct(U1))
            try:
                self._stage(U1, lam2, t + dt, dt, U2, base=U, base_w=moving)
            except SimulationError as err:  # raised at t + dt: the last good time is t
                raise SimulationError(err.message, where=err.where, time=t,
                                      cell=err.cell) from err
        except BaseException:
            self._restore_lumped()
            raise
        # lumped node state: from the step start, with the mean end flux of the two stages
        self._restore_lumped()
        for p, F in zip(stateful, F0):
            F += p.flux_A
            F *= 0.5
            p.condition.final_stage = True
            try:
                p.condition.advance(p.traces(self._node_lam(p, lam2), t + dt), F, dt)
            finally:
                p.condition.final_stage = False
        U[...] = U2
        return dt, lam

    _step_local = step  # (CentralScheme._init_local binds it: this step takes both speeds)

    def _save_lumped(self):
        """Copy the lumped node state of the step start (in place).

        The state arrays are looked up at every call: a condition's ``advance`` may bind a new
        array to a state name instead of writing into the old one.
        """
        for p, old in zip(self._lumped, self._saved):
            state = p.condition.state
            for k, o in old.items():
                o[...] = state[k]

    def _restore_lumped(self):
        """Put the lumped node state back to the step start's copy (in place)."""
        for p, old in zip(self._lumped, self._saved):
            state = p.condition.state
            for k, o in old.items():
                state[k][...] = o


class HancockScheme(MUSCLScheme):
    r"""Second-order relaxation central scheme in one stage: MUSCL-Hancock.

    ``solver: {order: 2, stepping: hancock}``.  The reconstruction (slopes
    limited in characteristic variables, face areas from face pressures) and
    the limiting of the cells next to a node against a first node solve are
    those of :class:`MUSCLScheme`.  Then, in one stage:

    1. *predictor* (:func:`vesselnet.kernels.hancock_predict`): both face
       values of every cell move by half a step with the cell's own physical
       fluxes, ``q^{n+1/2}_{L,R} = q_{L,R} - dt/(2 dx) (f(q_R) - f(q_L))``,
       plus half a step of the friction source; face pressures from the new
       areas.  With MC and mc-smooth the faces inside a vessel are clipped to
       the range of the neighbouring averages (in characteristic variables;
       :func:`vesselnet.kernels.hancock_predict`), and the end traces of every
       limiter against the ghost states of the first node solve
       (:func:`vesselnet.kernels.hancock_clip_ends`);
    2. one central flux (17) between the predicted faces of neighbouring
       cells, with ``lam`` the larger of the step start's and the predicted
       faces' speed bound;
    3. one solve of every node batch on the predicted end traces at
       ``t + dt/2``;
    4. the update with these mid-step fluxes (friction at the mid-step cell
       state), and the lumped node state advanced over ``dt`` with the
       mid-step end fluxes.

    The midpoint rule in time with a second-order reconstruction is second
    order; with the Courant number measured against the step start's speed,
    it is stable up to about 1 (default 0.9, as at first order).

    Parameters
    ----------
    layout : Layout
    cfl : float
        Courant number (default 0.9).
    limiter : {'minmod', 'mc', 'mc-smooth'}
    """

    def __init__(self, layout: Layout, cfl: float = 0.9, limiter: str = "minmod",
                 relaxation: str = "global"):
        if relaxation != "global":  # (the document rejects it first, with its place)
            raise ValueError(f"relaxation {relaxation!r}: MUSCL-Hancock has only 'global'")
        super().__init__(layout, cfl=cfl, limiter=limiter)
        n = layout.size
        self._QL = np.empty((4, n))
        self._QR = np.empty((4, n))
        self._predict_args = (self._pc, self._zc, self._S, self._AF, self._muscl_law, layout.rho)
        self._gather_args = (layout.rho, self._gidx, self._sidx, self._G)
        # the traces of the reconstruction (before the limiting replaces them) and the ghost
        # states of the first node solve, which the predicted end traces are clipped against
        self._G0 = np.empty_like(self._G)
        self._clip = self.limiter != self.LIMITERS["minmod"]  # (kernels.hancock_predict)
        self._GH = np.zeros((4, self._gidx.shape[1]))

    def _predicted_fluxes(self, U, lam, t, dt):
        """Reconstruct-and-limit done: predict, then the faces' and the nodes' mid-step fluxes."""
        lay = self.layout
        top = kernels.hancock_predict(U, *self._predict_args, dt, self.inv_dx, lay.K_R,
                                      self._first, self._last, self._clip, self._QL, self._QR)
        lam2 = max(lam, top)
        kernels.hancock_clip_ends(U, self._pc, self._zc, self._muscl_law, lay.rho, self._GH,
                                  self._gidx, self._sidx, self._QL, self._QR)
        kernels.gather_predicted(self._QL, self._QR, *self._gather_args)
        moving = bool(self._wflags[0])  # with every w of U zero, every predicted face's w is zero
        kernels.hancock_faces(self._QL, self._QR, lay.rho, lam2, self._cflag, self._fix_law,
                              moving, self._Fc)
        t_mid = t + 0.5 * dt
        for plan in self.plans:
            plan.fluxes(lam2, t_mid)
        return lam2, t_mid

    def _limit(self, U, lam, t):
        """The limiting of :class:`MUSCLScheme`, and the ghost states of its node solve."""
        self._G0[...] = self._G
        super()._limit(U, lam, t)
        which = self._which
        if not all(p.solved for p, _ in self._limit_plans):
            which = np.concatenate([e for p, e in self._limit_plans if p.solved]
                                   + [which[:0]])
        kernels.hancock_ghosts(U, lam, which, self._G0, self._F, self._gidx, self._sidx,
                               self._boundary, self._pc, self._zc, self._muscl_law,
                               self.layout.rho, self._GH)

    def face_fluxes(self, U, lam, t, dt=None):
        """Mid-step fluxes of every cell's faces ``(FL, FR)`` for a step ``dt`` (inspection)."""
        self._reconstruct(U)
        dt = self.cfl * self.dx_min / lam if dt is None else dt
        self._limit(U, lam, t)
        self._predicted_fluxes(U, lam, t, dt)
        FL, FR = self._FLm.copy(), self._FRm.copy()
        kernels.scatter_flat(self._sidx, self._F, FL, FR)
        kernels.face_arrays(self._Fc, self._first, self._last, FL, FR)
        return FL, FR

    def step(self, U, t, dt_max):
        lam = self._reconstruct(U)
        if not (lam > 0.0 and lam < _INF):
            self._raise_state(U, t, "non-finite state")
        dt = min(self.cfl * self.dx_min / lam, dt_max)
        stateful = self._lumped
        self._save_lumped()
        try:
            self._limit(U, lam, t)
            # lumped node state at mid-step for the predicted solve (the midpoint rule): half a
            # step with the end fluxes of the step start
            for p in stateful:
                if not p.solved:  # a batch the limiting does not solve
                    p.fluxes(lam, t)
                p.condition.advance(p.traces(lam, t), p.flux_A, 0.5 * dt)
            lam2, t_mid = self._predicted_fluxes(U, lam, t, dt)
        except BaseException:
            self._restore_lumped()
            raise
        lay = self.layout
        bad = kernels.hancock_update(U, dt, self._U1, self._QL, self._QR, self._first,
                                     self._last, self._ends, self.inv_dx, lay.K_R, self._sidx,
                                     self._F, self._Fc, self._FLm, self._FRm)
        self._restore_lumped()
        if bad != -1:
            self._raise_state(self._U1, t, "")
        # the full step from the step-start state with the mid-step end fluxes
        for p in stateful:
            p.condition.advance(p.traces(lam2, t_mid), p.flux_A, dt)
        U[...] = self._U1
        return dt, lam
