r"""Junctions of two or more vessel ends (docs/theory/nodes.md).

Each end ``k`` has orientation ``s_k`` (+1: the vessel starts at the node,
-1: it ends there).  Its ghost state lies on the half-Riemann lines through the
trace, ``A^c = A + s sigma_A, v_A^c = Q + lam sigma_A`` and
``u^c = u + s sigma_u, v_u^c = h + lam sigma_u``; the flux of the end is
``(v_A^c, v_u^c)``.  Both solvers conserve mass,
``sum_k (-s_k) v_{A,k}^c = 0``, and are consistent (traces in equilibrium
that satisfy the conditions give ``sigma = 0``).

``pressure: static`` (solver S) imposes a common static pressure
``p_k(A_k^c) = P``.  With the tube law the mass condition is a scalar quadratic
in ``P``, ``Qd P^2 + B P + C = 0``, solved in closed form (larger root, no
Newton).  One closure per end makes the solver consistent:

* ``closure: bernoulli`` (b, default): ``v_u^c = (u^c)^2/2 + P/rho``, i.e.
  ``u^c = s (lam - sqrt(D))``, ``D = lam^2 - 2 lam s u + 2 v_u - 2 P / rho``;
* ``closure: mass`` (a): ``v_A^c = A^c u^c``.

``pressure: total`` (solver T, energy-consistent) imposes a common total
pressure: in ``(A, u)`` variables ``v_u`` *is* total pressure / rho, so
``v_{u,k}^c = H`` for all k, linear in the unknowns:
``u_k^c = u_k + s_k (H - h_k)/lam`` and, with closure (a),
``A_k^c = R_k^A / (u_k^c - s_k lam)``, ``v_{A,k}^c = A_k^c u_k^c``.  Writing
``y_k = s_k u_k^c`` and ``a_k = A_k (lam - s_k u_k) > 0``, the mass condition is

.. math::

    G(H) = -\sum_k a_k \frac{y_k}{\lambda - y_k} = 0, \qquad
    G'(H) = -\sum_k \frac{a_k}{(\lambda - y_k)^2} < 0,

strictly decreasing (and concave) on ``H < min_k (h_k + lam (lam - s_k u_k))``
from ``sum a_k > 0`` to ``-inf``: one root, found by Newton with a bisection
safeguard, started from the root of ``G`` linearised at the traces,
``H_0 = (sum_k w_k h_k - sum_k s_k Q_k) / sum_k w_k``,
``w_k = A_k / (lam - s_k u_k)``.  Solver T always uses closure (a) (its ghost
velocity is fixed by ``v_u^c = H``); the ``closure`` parameter applies to
``pressure: static`` only.

Robustness (large pressure jumps, e.g. suction next to a junction).  With
``lambda = max(|u| + c)`` a static junction pressure far above a trace's
pressure, ``P - p_k > rho (lam - s_k u_k)^2 / 2``, makes ``D_k < 0``: closure
(b) has no real ghost velocity at that end (a jump of 2e5 dyne/cm^2 is
enough).  The end then takes closure (a) instead.  Mass and the common static
pressure still hold exactly; what is lost at that end is the Bernoulli
consistency of the ghost: its ``v_u^c`` differs from ``(u^c)^2/2 + P/rho`` by
``(|D_k| + (u^c - s_k lam)^2)/2`` (where closure (b) has a root the defect is
0).  Consistency in the sense above is kept, because equilibrium traces that
satisfy the conditions have ``D_k = (lam - s_k u_k)^2 >= 0``.  Where solver S
has no admissible pressure at all (negative discriminant, or a ghost area or
``sqrt(A^c + A_c)`` not positive: a stiff vessel next to a collapsing one),
the node is solved by T, which always has exactly one root: mass holds
exactly and the total pressure is common, so the static pressures of the
ends differ by ``rho ((u_j^c)^2 - (u_k^c)^2) / 2``.  Both fallbacks are only
taken where S used to raise an error (or, for a negative ``sqrt(A^c + A_c)``,
returned a ghost whose tube-law pressure was not ``P``), so results that ran
before are unchanged bit for bit; tests/test_junction_robust.py checks every
junction type at jumps up to 5e5 dyne/cm^2.

Loops, any orientation and catheterised vessels are allowed: a catheter that
passes through the junction couples its two catheterised ends 1-1 by the
upwind flux of :func:`vesselnet.kernels.catheter_passthrough`.  All junctions of a batch, static
and total, are solved in one compiled call.  YAML::

    bifurcation: {type: junction, pressure: static}
    confluence: {type: junction, pressure: total}
"""

from __future__ import annotations

import numpy as np

from ..kernels import catheter_passthrough, jit, node_speed
from ..model import area_from_pressure
from ..params import Param
from .base import NodeCondition, register

area = jit(area_from_pressure)

__all__ = ["Junction", "total_pressure_node"]


@jit
def _total_G(H, g, orientation, j, m, lam):
    """Mass defect ``G(H)`` of solver T at node ``j`` and its derivative ``G'(H)``."""
    G = 0.0
    dG = 0.0
    for k in range(m):
        s = orientation[j, k]
        u = g[1, j, k]
        a = g[0, j, k] * (lam - s * u)
        y = s * u + (H - g[4, j, k]) / lam
        d = lam - y
        G -= a * y / d
        dG -= a / (d * d)
    return G, dG


@jit
def total_pressure_node(g, orientation, j, m, lam, F_A, F_u):
    """Solver T at node ``j``: fills ``F_A[j], F_u[j]``; returns a failure code or 0."""
    H_max = np.inf
    num = 0.0
    den = 0.0
    for k in range(m):
        s = orientation[j, k]
        A = g[0, j, k]
        u = g[1, j, k]
        if not (A > 0.0 and lam - s * u > 0.0):
            return 4
        H_max = min(H_max, g[4, j, k] + lam * (lam - s * u))
        wk = A / (lam - s * u)
        num += wk * g[4, j, k] - s * g[3, j, k]
        den += wk
    scale = lam * lam + abs(H_max)
    # start: the root of G linearised at the traces, kept inside the admissible set
    H = num / den
    if not H < H_max:
        H = H_max - 1e-3 * scale
    # Newton with a bisection safeguard on the bracket [lo, hi] (G(lo) > 0 > G(hi)); G is
    # concave and decreasing, so from the right of the root Newton converges monotonically
    lo = -np.inf
    hi = H_max
    converged = False
    for it in range(200):
        G, dG = _total_G(H, g, orientation, j, m, lam)
        if G == 0.0:
            converged = True
            break
        if G > 0.0:
            lo = H
        else:
            hi = H
        dH = -G / dG
        if abs(dH) <= 1e-9 * scale:
            # Newton converges quadratically: after this step H is at round-off
            H += dH
            converged = True
            break
        Hn = H + dH
        if not (Hn > lo and Hn < hi):
            if lo == -np.inf:  # no left bracket yet: step left, doubling
                Hn = H - 2.0 * max(abs(dH), 1e-6 * scale)
            else:
                Hn = 0.5 * (lo + hi)
        H = Hn
    if not converged:
        return 5
    for k in range(m):
        s = orientation[j, k]
        u = g[1, j, k]
        y = s * u + (H - g[4, j, k]) / lam
        Ag = g[0, j, k] * (lam - s * u) / (lam - y)
        if not Ag > 0.0:
            return 2
        F_A[j, k] = Ag * s * y
        F_u[j, k] = H
    return 0


@jit
def static_pressure_node(g, law, orientation, j, m, rho, lam, bernoulli, F_A, F_u):
    """Solver S at node ``j``: fills ``F_A[j], F_u[j]``; returns a failure code or 0.

    ``bernoulli``: closure (b), with closure (a) at the ends where (b) has no real
    root (``D < 0``); otherwise closure (a) at every end.  Code 1: no real
    junction pressure; code 2: some ghost area (or ``sqrt(A^c + A_c)``) is not
    positive at the junction pressure.
    """
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    # mass: sum_k (a_k + b_k P)^2 = M + sum_k A_c,k, a quadratic in P
    M = 0.0
    Qd = 0.0
    B = 0.0
    C = 0.0
    for k in range(m):
        s = orientation[j, k]
        a_k = np.sqrt(A0[j, k]) - p_ext[j, k] / beta[j, k]
        b_k = 1.0 / beta[j, k]
        M += g[0, j, k] - s * g[3, j, k] / lam
        Qd += b_k * b_k
        B += 2.0 * a_k * b_k
        C += a_k * a_k - A_c[j, k]
    C -= M
    disc = B * B - 4.0 * Qd * C
    if not disc >= 0.0:
        return 1
    root = np.sqrt(disc)
    # the larger root, without cancellation
    P = 2.0 * C / (-B - root) if B > 0.0 else (root - B) / (2.0 * Qd)
    for k in range(m):
        # the tube law holds at P only where sqrt(A^c + A_c) = sqrt(A0) + (P - p_ext)/beta > 0
        if not (np.sqrt(A0[j, k]) + (P - p_ext[j, k]) / beta[j, k] > 0.0
                and area(P, A0[j, k], beta[j, k], A_c[j, k], p_ext[j, k]) > 0.0):
            return 2
    for k in range(m):
        s = orientation[j, k]
        A = g[0, j, k]
        u = g[1, j, k]
        Ag = area(P, A0[j, k], beta[j, k], A_c[j, k], p_ext[j, k])
        vA = g[3, j, k] + s * lam * (Ag - A)
        F_A[j, k] = vA
        D = lam * lam - 2.0 * lam * s * u + 2.0 * g[4, j, k] - 2.0 * P / rho
        if bernoulli and D >= 0.0:  # (b) Bernoulli-consistent ghost
            ug = s * (lam - np.sqrt(D))
            F_u[j, k] = 0.5 * ug * ug + P / rho
        else:  # (a) mass-consistent ghost v_A = A u; also the fallback of (b) where D < 0
            F_u[j, k] = g[4, j, k] + s * lam * (vA / Ag - u)
    return 0


@jit
def static_junction_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Solvers S and T for each node of the batch.

    ``params[:, 0]`` is 1 for closure (a), 0 for (b); ``params[:, 1]`` is 1 for
    ``pressure: total`` (solver T), 0 for static (solver S).  A static node
    without an admissible junction pressure is solved by T (the fallback).
    """
    n, m = g.shape[1], g.shape[2]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    catheter_passthrough(g, H, orientation, catheter)  # the catheter field, upwind 1-1
    for j in range(n):
        lam = node_speed(lams, j)
        if params[j, 1] == 0.0:
            code = static_pressure_node(g, law, orientation, j, m, rho, lam, params[j, 0] == 0.0,
                                        F_A, F_u)
            if code == 0:
                continue
        code = total_pressure_node(g, orientation, j, m, lam, F_A, F_u)
        if code != 0:
            return j, code
    return -1, 0


@register
class Junction(NodeCondition):
    """Mass-conserving junction of n >= 2 ends, continuous static (S) or total (T) pressure.

    See the module docstring for the equations.  ``closure`` applies to
    ``pressure: static``; ``pressure: total`` always uses closure (a).
    """

    type_name = "junction"
    ends = (2, None)
    parameters = {
        "pressure": Param("choice", "which pressure is continuous across the junction: static "
                          "p (solver S) or total p + rho u^2/2 (solver T)",
                          default="static", choices=("static", "total")),
        "closure": Param("choice", "closure of the ghost velocity: Bernoulli-consistent (b) or "
                         "mass-consistent (a), for pressure 'static' (pressure 'total' always uses "
                         "(a))", default="bernoulli", choices=("bernoulli", "mass")),
    }
    kernel = static_junction_kernel
    failures = {2: "junction ghost area is not positive",
                4: "total-pressure junction: a trace is outside the admissible set "
                   "(A <= 0 or lambda <= |u|)",
                5: "total-pressure junction: Newton iteration did not converge"}

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        total = [p == "total" for p in self.params["pressure"]]
        self._params = np.array([[tot or c == "mass", tot]
                                 for c, tot in zip(self.params["closure"], total)], dtype=float)

    @property
    def fixed_params(self) -> bool:
        """``kernel_params`` returns the one array ``_params`` (unless a subclass overrides it)."""
        return type(self).kernel_params is Junction.kernel_params

    def kernel_params(self, t):
        return self._params
