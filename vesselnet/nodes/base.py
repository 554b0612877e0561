"""Node conditions: the base class, the batched trace container and the registry.

A *node condition* closes the network at a node: a boundary condition (one
vessel end) or a coupling condition (two or more ends).  The scheme never
calls a node condition per node.  All nodes of one type with the same number
of ends form one *batch*: their traces are gathered into arrays of shape
``(nodes, ends)``, solved in one vectorised call and the fluxes scattered back.

Contract of a node condition (subclass of :class:`NodeCondition`):

1. Declare ``type_name`` (the YAML ``type:``), ``ends`` (how many vessel ends
   it accepts) and ``parameters`` (name -> :class:`~vesselnet.params.Param`).
2. Implement :meth:`NodeCondition.solve`: given the :class:`EndTraces` of the
   batch, return the interface fluxes ``(F_A, F_u)`` of every end, each in the
   coordinate of its own vessel, as arrays of shape ``(nodes, ends)``.
   In the relaxation framework the flux of an end equals the relaxation
   variables ``(v_A, v_u)`` of its ghost state (docs/theory/relaxation.md).
3. For speed, a built-in type may instead provide ``kernel``, a compiled
   (numba) batch solver with the signature of :meth:`NodeCondition.kernel_call`
   that writes the fluxes into a preallocated array; its Python :meth:`solve`
   is then the same kernel, so there is one implementation of the physics.
   User-defined conditions need none of this (their Python path is slower:
   it allocates the arrays it returns).
4. Optionally override :meth:`NodeCondition.catheter_flux` (the Burgers flux of
   catheterised ends), :meth:`NodeCondition.advance` (lumped state such as a
   capacitor pressure), :meth:`NodeCondition.check_ends` (topology rules beyond
   the count) and :meth:`NodeCondition.arrange_ends` (a canonical end order).

The public :meth:`NodeCondition.fluxes` does the bookkeeping around the hook:
it calls :meth:`solve` and turns non-finite results into a
:class:`~vesselnet.errors.SimulationError` naming the node.

Register a new type with the :func:`register` decorator; third-party packages
add types through the entry-point group ``vesselnet.node_conditions``.
"""

from __future__ import annotations

import difflib
import warnings
from dataclasses import dataclass
from importlib.metadata import entry_points
from typing import ClassVar, Mapping, Sequence

import numpy as np

from ..errors import SimulationError
from ..params import Param

__all__ = [
    "EndInfo",
    "EndTraces",
    "NodeCondition",
    "register",
    "node_type",
    "node_types",
    "ENTRY_POINT_GROUP",
]

ENTRY_POINT_GROUP = "vesselnet.node_conditions"


@dataclass(frozen=True)
class EndInfo:
    """Static description of one vessel end at a node.

    Attributes
    ----------
    vessel : str
        Vessel name.
    orientation : int
        ``+1`` if the vessel starts at the node (the node is at ``x = 0``),
        ``-1`` if it ends there (the node is at ``x = length``).
    catheter : bool
        Whether the vessel carries a catheter (of any radius, 0 included).
    """

    vessel: str
    orientation: int
    catheter: bool


@dataclass
class EndTraces:
    """Traces of all ends of one batch, each array of shape ``(nodes, ends)``.

    Velocities and fluxes are in the coordinate of each end's own vessel.
    For the first-order scheme the traces are the cell averages next to the
    node and ``v_A, v_u`` their physical fluxes; a higher-order scheme passes
    reconstructed values.

    Attributes
    ----------
    A, u, w : ndarray
        Net area [length^2], velocity and catheter velocity [length/time]
        (``w`` is 0 for ends without catheter).
    v_A, v_u : ndarray
        Relaxation variables of the traces, ``A u`` [length^3/time] and
        ``u^2/2 + p/rho`` [length^2/time^2].
    p : ndarray
        Pressure of the traces [pressure].
    A0, beta, A_c, p_ext : ndarray
        Tube-law parameters at the vessel end.
    orientation : ndarray of int
        ``+1`` where the vessel starts at the node, ``-1`` where it ends there.
    catheter : ndarray of bool
        Which ends carry a catheter.
    rho : float
        Blood density [mass/length^3].
    lam : float or ndarray
        Relaxation speed of the step [length/time]: one number (``solver:
        {relaxation: global}``), or one per node as a column of shape ``(nodes,
        1)`` (``relaxation: local``), which broadcasts against the ``(nodes,
        ends)`` arrays.  :meth:`node_lam` gives node ``i``'s.
    t : float
        Time at which the fluxes are evaluated [time].
    """

    A: np.ndarray
    u: np.ndarray
    w: np.ndarray
    v_A: np.ndarray
    v_u: np.ndarray
    p: np.ndarray
    A0: np.ndarray
    beta: np.ndarray
    A_c: np.ndarray
    p_ext: np.ndarray
    orientation: np.ndarray
    catheter: np.ndarray
    rho: float
    lam: float
    t: float

    def node_lam(self, i: int) -> float:
        """The relaxation speed of node ``i`` of the batch (:attr:`lam` per node or global)."""
        return float(self.lam if np.ndim(self.lam) == 0 else np.ravel(self.lam)[i])


def traces_of(g, static, lam, t) -> EndTraces:
    """:class:`EndTraces` of gathered traces ``g`` (rows ``A, u, w, v_A, v_u, p``) and ``static``."""
    return EndTraces(A=g[0], u=g[1], w=g[2], v_A=g[3], v_u=g[4], p=g[5], A0=static["A0"],
                     beta=static["beta"], A_c=static["A_c"], p_ext=static["p_ext"],
                     orientation=static["orientation"], catheter=static["catheter"],
                     rho=static["rho"], lam=lam, t=t)


class NodeCondition:
    """Base class of all node conditions; one instance serves a whole batch.

    Parameters
    ----------
    names : sequence of str
        Names of the nodes in the batch.
    params : mapping of str to list
        Validated parameter values, one list entry per node, for every name in
        ``parameters`` (signals already parsed into callables).
    ends : sequence of sequence of EndInfo
        The ends of each node, in the order fixed by :meth:`arrange_ends`.
    """

    #: YAML ``type:`` of the condition.
    type_name: ClassVar[str] = ""
    #: Accepted number of vessel ends ``(minimum, maximum)``; ``None``: no maximum.
    ends: ClassVar[tuple[int, int | None]] = (1, 1)
    #: Declared parameters.
    parameters: ClassVar[Mapping[str, Param]] = {}
    #: Names of lumped state variables per node (saved with the results).
    state_names: ClassVar[tuple[str, ...]] = ()
    #: Optional compiled batch solver, see :meth:`kernel_call`.
    kernel: ClassVar = None
    #: Messages for the failure codes a kernel returns.
    failures: ClassVar[Mapping[int, str]] = {}
    #: True while a two-stage scheme makes the closing :meth:`advance` of a step: from the
    #: step-start state over ``dt`` with the mean end flux of the stages, the traces and the
    #: last flux evaluation being those of the last stage (at ``t + dt``).
    final_stage: bool = False
    #: Cell index inside its vessel of every end (set by :meth:`attach`), or None.
    end_cells: list | None = None

    def __init__(self, names: Sequence[str], params: Mapping[str, list],
                 ends: Sequence[Sequence[EndInfo]]):
        self.names = list(names)
        self.params = {k: list(v) for k, v in params.items()}
        self.end_info = [list(e) for e in ends]
        #: Lumped state, one array of length ``len(names)`` per state name.
        self.state = {k: np.zeros(len(self.names)) for k in self.state_names}
        self._no_params = np.zeros((len(self.names), 0))

    # -- topology ---------------------------------------------------------
    @classmethod
    def arrange_ends(cls, ends: list[EndInfo]) -> list[EndInfo]:
        """Return the ends in the order :meth:`solve` expects (default: as given)."""
        return list(ends)

    @classmethod
    def check_ends(cls, ends: list[EndInfo]) -> list[str]:
        """Topology problems of one node beyond the end count (default: none)."""
        return []

    @classmethod
    def check_params(cls, params: Mapping) -> list[tuple[str, str, str]]:
        """Problems among one node's validated parameters together (default: none).

        Returns ``(parameter, problem, what is allowed)`` triples; the loader
        reports them with the file and line of the parameter.
        """
        return []

    def attach(self, layout, cell) -> None:
        """Called once by the :class:`~vesselnet.layout.Layout` that holds the batch.

        ``cell`` (shape ``(nodes, ends)``) are the flat indices of the end
        cells; the default keeps their indices inside their vessels
        (:attr:`end_cells`).  Override to take network data (the blood's
        viscosity, the catheter areas) that the parameters do not carry.
        """
        self.end_cells = [[layout.locate(int(i))[1] for i in row] for row in np.asarray(cell)]

    @classmethod
    def check_network(cls, node, network) -> list[tuple[str | None, str, str]]:
        """Problems of one node that depend on the rest of the network (default: none).

        Called when a network is loaded, with the :class:`~vesselnet.network.Node`
        and the :class:`~vesselnet.network.Network` (e.g. a parameter that needs the
        blood viscosity).  Each problem is ``(parameter name or None, problem,
        what is allowed)``; they are reported like every other
        :class:`~vesselnet.ConfigError`.
        """
        return []

    @classmethod
    def describe(cls, node, network) -> str | None:
        """One line about ``node`` for ``vesselnet check`` (default: none)."""
        return None

    @classmethod
    def accepts(cls, count: int) -> bool:
        lo, hi = cls.ends
        return count >= lo and (hi is None or count <= hi)

    @classmethod
    def ends_allowed(cls) -> str:
        lo, hi = cls.ends
        if hi == lo:
            return f"exactly {lo} vessel end{'s' if lo != 1 else ''}"
        if hi is None:
            return f"{lo} or more vessel ends"
        return f"{lo} to {hi} vessel ends"

    def bind(self, network) -> None:
        """Take what the batch needs from the :class:`~vesselnet.network.Network` it runs in.

        Called once by :class:`~vesselnet.layout.Layout` after construction
        (default: nothing); e.g. a clot's Darcy resistance needs the blood
        viscosity and the vessels' reference areas.
        """

    # -- the step ---------------------------------------------------------
    def kernel_params(self, t: float) -> np.ndarray:
        """Numeric per-node parameters handed to ``kernel`` at time ``t``, shape ``(nodes, m)``.

        Called every step: time-dependent values (signals) and lumped state
        (a capacitor pressure) are passed to the kernel this way.  Return a
        preallocated array where possible.
        """
        return self._no_params

    @property
    def fixed_params(self) -> bool:
        """Whether :meth:`kernel_params` returns one array at every time, changed only in place.

        Then the scheme looks the array up once, after the first call, instead of calling
        :meth:`kernel_params` at every solve.  True where :meth:`kernel_params` is not
        overridden; a subclass that overrides it may declare ``fixed_params = True``.
        """
        return type(self).kernel_params is NodeCondition.kernel_params

    def kernel_call(self, g, static, lam, t, out=None):
        """Run the compiled ``kernel`` on gathered traces; raise on failure.

        ``g`` has shape ``(6, nodes, ends)`` with rows ``A, u, w, v_A, v_u, p``;
        ``static`` holds ``A0, beta, A_c, p_ext, orientation, catheter, rho``
        and optionally ``law``, those four tube-law arrays stacked (shape
        ``(4, nodes, ends)``; built here if missing); ``out`` (shape ``(3,
        nodes, ends)``, allocated if not given) receives the fluxes, rows
        ``F_A, F_u, H``.  The kernel is called as ``kernel(g, law, orientation,
        catheter, params, rho, lam, out)`` with ``params = kernel_params(t)``,
        writes every entry of ``out`` and returns ``(bad, code)`` with ``bad``
        the first failing node (or -1) and ``code`` a key of ``failures``; it
        must not allocate (the scheme calls it every step).  Returns ``out``,
        which unpacks as ``F_A, F_u, H = ...``.
        """
        if out is None:
            out = np.empty((3, *g.shape[1:]))
        law = static.get("law")
        if law is None:
            law = np.stack([static["A0"], static["beta"], static["A_c"], static["p_ext"]])
        bad, code = type(self).kernel(g, law, static["orientation"], static["catheter"],
                                      self.kernel_params(t), static["rho"], lam, out)
        if bad >= 0:
            mask = np.zeros(len(self.names), dtype=bool)
            mask[bad] = True
            self.fail(mask, self.failures.get(code, f"failure code {code}"),
                      traces_of(g, static, lam, t))
        return out

    def fluxes(self, tr: EndTraces) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Interface fluxes ``(F_A, F_u, H)`` of every end; checked for finiteness.

        ``H`` is the Burgers flux of the catheter velocity (ignored on ends
        without catheter).
        """
        if self.kernel is not None:
            g = np.stack([tr.A, tr.u, tr.w, tr.v_A, tr.v_u, tr.p]).astype(float)
            static = dict(A0=tr.A0, beta=tr.beta, A_c=tr.A_c, p_ext=tr.p_ext,
                          orientation=tr.orientation, catheter=tr.catheter, rho=tr.rho)
            F_A, F_u, H = self.kernel_call(g, static, tr.lam, tr.t)
            return F_A, F_u, H
        F_A, F_u = self.solve(tr)
        H = self.catheter_flux(tr)
        bad = ~(np.isfinite(F_A) & np.isfinite(F_u) & np.isfinite(H))
        if bad.any():
            self.fail(bad.any(axis=1), "node condition produced a non-finite flux", tr)
        return F_A, F_u, H

    def solve(self, tr: EndTraces) -> tuple[np.ndarray, np.ndarray]:
        """Hook: fluxes ``(F_A, F_u)`` of every end, shape ``(nodes, ends)``."""
        if self.kernel is not None:
            return self.fluxes(tr)[:2]
        raise NotImplementedError

    def catheter_flux(self, tr: EndTraces) -> np.ndarray:
        """Burgers flux of the catheter at each end.

        Default: :func:`vesselnet.kernels.catheter_passthrough`, the upwind 1-1
        coupling of two catheterised ends and the outflow flux ``w^2/2`` at any
        other end.
        """
        if self.kernel is not None:
            return self.fluxes(tr)[2]
        from ..kernels import catheter_passthrough

        w = np.asarray(tr.w, dtype=float)
        H = np.empty_like(w)
        catheter_passthrough(np.stack([w, w, w]), H, np.asarray(tr.orientation, dtype=np.int64),
                             np.asarray(tr.catheter, dtype=np.bool_))
        return H

    def initialise(self, tr: EndTraces) -> None:
        """Take reference values or lumped state from the initial traces (default: nothing).

        Called once by the scheme with the traces of the initial state, before
        time 0 is saved.
        """

    def advance(self, tr: EndTraces, F_A: np.ndarray, dt: float) -> None:
        """Advance lumped state over a step of length ``dt`` (default: nothing)."""

    # -- errors -----------------------------------------------------------
    def fail(self, mask, message: str, tr: EndTraces):
        """Raise :class:`SimulationError` for the first node where ``mask`` holds."""
        i = int(np.flatnonzero(np.asarray(mask))[0])
        ends = ", ".join(f"{e.vessel}({'start' if e.orientation > 0 else 'end'})"
                         for e in self.end_info[i])
        traces = "; ".join(
            f"A={tr.A[i, k]:.6g} u={tr.u[i, k]:.6g}" + (f" w={tr.w[i, k]:.6g}"
                                                         if tr.catheter[i, k] else "")
            for k in range(tr.A.shape[1]))
        raise SimulationError(f"{self.type_name}: {message} (ends {ends}; traces {traces};"
                              f" lambda={tr.node_lam(i):.6g})", where=f"node {self.names[i]}", time=tr.t)


# -- registry -----------------------------------------------------------------
_BUILTIN: dict[str, type[NodeCondition]] = {}
_PLUGINS: dict[str, type[NodeCondition]] | None = None


def register(cls: type[NodeCondition]) -> type[NodeCondition]:
    """Class decorator: register a node condition under its ``type_name``.

    Example (see ``docs/extending.md`` for a complete, tested one)::

        @register
        class Wall(NodeCondition):
            "Closed end: zero volume flux, pressure from the trace."
            type_name = "wall"

            def solve(self, tr):
                return 0.0 * tr.A, tr.v_u
    """
    name = cls.type_name
    if not name:
        raise ValueError(f"{cls.__name__} has no type_name")
    if name in _BUILTIN and _BUILTIN[name] is not cls:
        raise ValueError(f"node type {name!r} is already registered by {_BUILTIN[name].__name__}")
    _BUILTIN[name] = cls
    return cls


def _plugins() -> dict[str, type[NodeCondition]]:
    global _PLUGINS
    if _PLUGINS is None:
        _PLUGINS = {}
        for ep in entry_points(group=ENTRY_POINT_GROUP):
            try:
                cls = ep.load()
                if not (isinstance(cls, type) and issubclass(cls, NodeCondition)):
                    raise TypeError("not a NodeCondition subclass")
                _PLUGINS[ep.name] = cls
            except Exception as exc:  # a broken plugin must not break vesselnet
                warnings.warn(f"ignoring node-condition plugin {ep.name!r} ({ep.value}): {exc}",
                              RuntimeWarning, stacklevel=2)
    return _PLUGINS


def node_types() -> dict[str, type[NodeCondition]]:
    """All registered node conditions, built-in and from plugins, by type name."""
    from . import builtin  # noqa: F401  (registers the built-in types)

    return {**_plugins(), **_BUILTIN}


def node_type(name: str) -> type[NodeCondition]:
    """The node condition registered as ``name``; ``KeyError`` lists the valid names."""
    types = node_types()
    try:
        return types[name]
    except KeyError:
        close = difflib.get_close_matches(name, types, n=1)
        hint = f" (did you mean {close[0]!r}?)" if close else ""
        raise KeyError(f"unknown node type {name!r}{hint}; registered: "
                       + ", ".join(sorted(types))) from None
