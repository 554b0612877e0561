"""Shared helpers of the vesselnet test-suite (CGS units of the paper unless said otherwise).

Test modules import the helpers directly (``from conftest import chain``); ``tests/`` is on
``sys.path`` because it is not a package.  Physics formulas are written out here
independently of :mod:`vesselnet.model`, so that a wrong tube law in the package cannot make
a test pass against itself.

Contents
--------
* constants of the paper (``RHO, R0, A0, E, H0, BETA``);
* tube law ``pressure``, its inverse ``area``, ``wave_speed``, ``h_flux`` (``u^2/2 + p/rho``);
* network mappings for :func:`vesselnet.load_network`: ``vessel``, ``network``, ``chain``,
  ``single_vessel``;
* ``make_traces``: an :class:`~vesselnet.nodes.EndTraces` from arrays of states;
* ``VolumeBalance``: manual stepping of :class:`~vesselnet.scheme.CentralScheme` with the
  volume budget accumulated from the boundary face fluxes and the catheter removal.

Property tests (hypothesis) run *derandomised* by default (profile ``reproducible``): every
run on every machine draws the same examples, so a red CI run is a regression, not the luck of
the draw.  ``python -m pytest --hypothesis-profile=explore`` draws new random examples (500 for the
tests that do not set their own count) to look for new counterexamples; add any it finds as
an ``@example``.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
from hypothesis import settings

settings.register_profile("reproducible", derandomize=True)
settings.register_profile("explore", derandomize=False, max_examples=500)
settings.load_profile("reproducible")

ROOT = Path(__file__).resolve().parent.parent
TESTS = Path(__file__).resolve().parent
if str(TESTS) not in sys.path:  # for ``from conftest import ...`` and ``exact_riemann``
    sys.path.insert(0, str(TESTS))

# -- the paper's constants (CGS) ---------------------------------------------------------------
RHO = 1.0            # g/cm^3
R0 = 0.5             # cm
A0 = math.pi * R0 * R0
E = 3.0e6            # dyne/cm^2
H0 = 0.05            # cm
BETA = E * H0 * math.sqrt(math.pi) / A0
C0 = math.sqrt(BETA * math.sqrt(A0) / (2.0 * RHO))  # wave speed at rest without catheter


# -- tube law, written out independently of vesselnet.model ------------------------------------
def beta_of(young_modulus, thickness, ref_area):
    """``beta = E h0 sqrt(pi) / A0``."""
    return young_modulus * thickness * math.sqrt(math.pi) / ref_area


def pressure(A, ref_area=A0, beta=BETA, A_c=0.0, p_ext=0.0):
    """``p = p_ext + beta (sqrt(A + A_c) - sqrt(A0))``."""
    return p_ext + beta * (np.sqrt(np.asarray(A, dtype=float) + A_c) - np.sqrt(ref_area))


def area(p, ref_area=A0, beta=BETA, A_c=0.0, p_ext=0.0):
    """Net area at pressure ``p`` (inverse of :func:`pressure`)."""
    return (np.sqrt(ref_area) + (np.asarray(p, dtype=float) - p_ext) / beta) ** 2 - A_c


def wave_speed(A, beta=BETA, A_c=0.0, rho=RHO):
    """``c = sqrt(beta A / (2 rho sqrt(A + A_c)))``."""
    A = np.asarray(A, dtype=float)
    return np.sqrt(beta * A / (2.0 * rho * np.sqrt(A + A_c)))


def h_flux(A, u, ref_area=A0, beta=BETA, A_c=0.0, p_ext=0.0, rho=RHO):
    """Physical flux of the velocity equation, ``u^2/2 + p/rho``."""
    return 0.5 * np.asarray(u, dtype=float) ** 2 + pressure(A, ref_area, beta, A_c, p_ext) / rho


# -- network mappings --------------------------------------------------------------------------
PAPER_WALL = {"young_modulus": E, "thickness": H0}


def vessel(name, frm, to, *, length=5.0, radius=R0, cells=100, wall=None, catheter=None,
           initial=None, **extra):
    """One vessel entry of a network mapping.

    ``catheter`` is a radius (velocity 0), a ``(radius, velocity)`` pair or a mapping;
    ``initial`` a mapping ``{pressure, velocity}`` (per key, optional).
    """
    v = {"name": name, "from": frm, "to": to, "length": float(length), "radius": radius,
         "wall": dict(PAPER_WALL if wall is None else wall), "cells": int(cells)}
    if catheter is not None:
        if isinstance(catheter, dict):
            v["catheter"] = dict(catheter)
        elif isinstance(catheter, (tuple, list)):
            v["catheter"] = {"radius": float(catheter[0]), "velocity": float(catheter[1])}
        else:
            v["catheter"] = {"radius": float(catheter), "velocity": 0.0}
    if initial is not None:
        v["initial"] = dict(initial)
    v.update(extra)
    return v


def network(vessels, nodes, *, name="test network", initial=None, t_end=None, save_at=None,
            cfl=0.9, density=RHO, viscosity=0.0, units="cgs"):
    """A complete network mapping; ``nodes`` maps names to a type string or a node mapping."""
    doc = {"name": name, "units": units, "blood": {"density": density, "viscosity": viscosity},
           "vessels": list(vessels),
           "nodes": {k: ({"type": v} if isinstance(v, str) else dict(v)) for k, v in nodes.items()},
           "solver": {"order": 1, "cfl": cfl}}
    if initial is not None:
        doc["initial"] = dict(initial)
    run = {}
    if t_end is not None:
        run["t_end"] = float(t_end)
    if save_at:
        run["save_at"] = [float(t) for t in save_at]
    if run:
        doc["run"] = run
    return doc


def chain(node_types, *, lengths=5.0, cells=100, radius=R0, walls=None, catheters=None,
          initials=None, names=None, node_names=None, **net_kw):
    """A chain ``n0 -v0-> n1 -v1-> ... -> nN`` of N vessels and N + 1 nodes.

    ``node_types`` lists the N + 1 node types (strings or node mappings).  The per-vessel
    options (``lengths, cells, radius, walls, catheters, initials``) are a single value for
    all vessels or a list of N values; ``catheters`` entries follow :func:`vessel`.
    """
    n = len(node_types) - 1
    if n < 1:
        raise ValueError("a chain needs at least two nodes")
    names = names or [f"v{k}" for k in range(n)]
    node_names = node_names or [f"n{k}" for k in range(n + 1)]

    def per(value):
        return list(value) if isinstance(value, list) else [value] * n

    L, N, R, W, C, I = (per(x) for x in (lengths, cells, radius, walls, catheters, initials))
    vessels = [vessel(names[k], node_names[k], node_names[k + 1], length=L[k], cells=N[k],
                      radius=R[k], wall=W[k], catheter=C[k], initial=I[k]) for k in range(n)]
    return network(vessels, dict(zip(node_names, node_types)), **net_kw)


def single_vessel(left="neumann", right="neumann", **kw):
    """One vessel ``v0`` between nodes ``n0`` (type ``left``) and ``n1`` (type ``right``)."""
    return chain([left, right], **kw)


def paper_tip_network(*, rc=0.1, w=0.0, cells=100, u=254.65, p=0.0, **net_kw):
    """The paper's set-up: ``proximal`` (catheterised) -> tip -> ``distal``, Neumann ends."""
    return network([vessel("proximal", "inlet", "tip", cells=cells, catheter=(rc, w)),
                    vessel("distal", "tip", "outlet", cells=cells)],
                   {"inlet": "neumann", "tip": "catheter-tip", "outlet": "neumann"},
                   initial={"pressure": p, "velocity": u}, **net_kw)


# -- traces ------------------------------------------------------------------------------------
def make_traces(A, u, *, w=None, ref_area=A0, beta=BETA, A_c=0.0, p_ext=0.0, orientation,
                catheter=None, lam, rho=RHO, t=0.0, v_A=None, v_u=None):
    """An :class:`~vesselnet.nodes.EndTraces` of shape ``(nodes, ends)``.

    Scalars broadcast.  ``v_A, v_u`` default to the equilibrium values ``A u`` and
    ``u^2/2 + p/rho`` (as the first-order scheme passes them).
    """
    from vesselnet.nodes import EndTraces

    A = np.atleast_2d(np.asarray(A, dtype=float))
    shape = A.shape

    def arr(x, dtype=float):
        return np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=dtype), shape)).copy()

    u = arr(u)
    w = arr(0.0 if w is None else w)
    ref_area, beta, A_c, p_ext = arr(ref_area), arr(beta), arr(A_c), arr(p_ext)
    p = pressure(A, ref_area, beta, A_c, p_ext)
    v_A = A * u if v_A is None else arr(v_A)
    v_u = 0.5 * u * u + p / rho if v_u is None else arr(v_u)
    orientation = arr(orientation, dtype=np.int64)
    catheter = arr(A_c > 0 if catheter is None else catheter, dtype=bool)
    return EndTraces(A=A.copy(), u=u, w=w, v_A=v_A, v_u=v_u, p=p, A0=ref_area, beta=beta,
                     A_c=A_c, p_ext=p_ext, orientation=orientation, catheter=catheter,
                     rho=float(rho), lam=float(lam), t=float(t))


# -- manual stepping with a volume budget ----------------------------------------------------
class VolumeBalance:
    """Steps a network with :class:`~vesselnet.scheme.CentralScheme` and budgets its volume.

    The expected volume change of a step is accumulated from

    * the boundary faces (nodes with one end): ``+dt F_A`` through the left face of a vessel
      that starts there, ``-dt F_A`` through the right face of one that ends there, read from
      the scheme's face-flux arrays after the step;
    * every catheter tip: ``dt A_c w_R`` with ``w_R = -|w|`` of the catheterised cell next
      to the tip *before* the step (the catheter removes ``-A_c w_R``; derived here, not read
      from the scheme).

    Junctions and tips must conserve everything else exactly.  ``check_neumann`` also
    asserts that the flux of every Neumann end is the physical flux ``A u`` of its cell.
    """

    def __init__(self, net, cfl=0.9):
        import vesselnet
        from vesselnet.layout import Layout
        from vesselnet.scheme import CentralScheme

        self.network = net if isinstance(net, vesselnet.Network) else vesselnet.load_network(net)
        self.layout = Layout(self.network)
        self.scheme = CentralScheme(self.layout, cfl=cfl)
        self.U = self.layout.initial_state()
        self.t = 0.0
        self.steps = 0
        self.dx = self.layout.dx
        self.V0 = self.volume()
        self.expected = 0.0        # accumulated expected change
        self.removed = 0.0         # accumulated catheter removal (>= 0)
        self.boundary = []         # (cell, orientation, node type)
        self.tips = []             # catheterised cell next to each tip
        for b in self.layout.batches:
            name = b.condition.type_name
            for j in range(b.cell.shape[0]):
                if b.cell.shape[1] == 1:
                    self.boundary.append((int(b.cell[j, 0]), int(b.orientation[j, 0]), name))
                if name == "catheter-tip":
                    cells = [int(c) for c in b.cell[j] if self.layout.catheter[c]]
                    assert len(cells) == 1
                    self.tips.append(cells[0])

    def volume(self):
        return float(np.sum(self.U[0] * self.dx))

    def step(self, dt_max=np.inf, check_neumann=True):
        U_old = self.U.copy()
        dt, lam = self.scheme.step(self.U, self.t, dt_max)
        FL, FR = self.scheme._FL, self.scheme._FR
        dV = 0.0
        for cell, s, name in self.boundary:
            F = FL[0, cell] if s > 0 else FR[0, cell]
            if check_neumann and name == "neumann":
                assert F == U_old[0, cell] * U_old[1, cell], (cell, F)
            dV += s * F
        for cell in self.tips:
            w_R = -abs(U_old[2, cell])
            dV += self.layout.A_c[cell] * w_R
            self.removed -= dt * self.layout.A_c[cell] * w_R
        self.expected += dt * dV
        self.t += dt
        self.steps += 1
        return dt, lam

    def run(self, t_end, **kw):
        while self.t < t_end:
            remaining = t_end - self.t
            dt, _ = self.step(remaining, **kw)
            if dt >= remaining:
                self.t = float(t_end)
        return self

    @property
    def defect(self):
        """``V - V0 - expected``."""
        return self.volume() - self.V0 - self.expected
