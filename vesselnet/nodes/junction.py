r"""Junctions of two or more vessel ends (numerics.md section 3).

Each end ``k`` has orientation ``s_k`` (+1: the vessel starts at the node,
-1: it ends there).  Its ghost state lies on the half-Riemann lines through the
trace, ``A^c = A + s sigma_A, v_A^c = Q + lam sigma_A`` and
``u^c = u + s sigma_u, v_u^c = h + lam sigma_u``; the flux of the end is
``(v_A^c, v_u^c)``.

``pressure: static`` (solver S) imposes conservation of mass
``sum_k (-s_k) v_{A,k}^c = 0`` and a common static pressure
``p_k(A_k^c) = P``.  With the tube law the mass condition is a scalar quadratic
in ``P``, ``Qd P^2 + B P + C = 0``, solved in closed form (larger root, no
Newton).  One closure per end makes the solver consistent:

* ``closure: bernoulli`` (b, default): ``v_u^c = (u^c)^2/2 + P/rho``, i.e.
  ``u^c = s (lam - sqrt(D))``, ``D = lam^2 - 2 lam s u + 2 v_u - 2 P / rho``;
* ``closure: mass`` (a): ``v_A^c = A^c u^c``.

Loops, any orientation and catheterised vessels are allowed (the catheter
velocity passes through transparently).  YAML::

    bifurcation: {type: junction, pressure: static}
"""

from __future__ import annotations

import numpy as np

from ..kernels import jit
from ..model import area_from_pressure
from ..params import Param
from .base import NodeCondition, register

area = jit(area_from_pressure)

__all__ = ["Junction"]


@jit
def static_junction_kernel(g, A0, beta, A_c, p_ext, orientation, catheter, params, rho, lam):
    """Solver S for each node of the batch; ``params[:, 0]`` is 1 for closure (a), 0 for (b)."""
    n, m = g.shape[1], g.shape[2]
    F_A = np.empty((n, m))
    F_u = np.empty((n, m))
    H = 0.5 * g[2] * g[2]  # the catheter velocity passes through
    for j in range(n):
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
            return F_A, F_u, H, j, 1
        root = np.sqrt(disc)
        # the larger root, without cancellation
        P = 2.0 * C / (-B - root) if B > 0.0 else (root - B) / (2.0 * Qd)
        for k in range(m):
            s = orientation[j, k]
            A = g[0, j, k]
            u = g[1, j, k]
            Ag = area(P, A0[j, k], beta[j, k], A_c[j, k], p_ext[j, k])
            if not Ag > 0.0:
                return F_A, F_u, H, j, 2
            vA = g[3, j, k] + s * lam * (Ag - A)
            F_A[j, k] = vA
            if params[j, 0] == 0.0:  # (b) Bernoulli-consistent ghost
                D = lam * lam - 2.0 * lam * s * u + 2.0 * g[4, j, k] - 2.0 * P / rho
                if not D >= 0.0:
                    return F_A, F_u, H, j, 3
                ug = s * (lam - np.sqrt(D))
                F_u[j, k] = 0.5 * ug * ug + P / rho
            else:  # (a) mass-consistent ghost v_A = A u
                F_u[j, k] = g[4, j, k] + s * lam * (vA / Ag - u)
    return F_A, F_u, H, -1, 0


@register
class Junction(NodeCondition):
    """Mass-conserving junction with continuous static pressure (solver S)."""

    type_name = "junction"
    ends = (2, None)
    parameters = {
        "pressure": Param("choice", "which pressure is continuous across the junction",
                          default="static", choices=("static",)),
        "closure": Param("choice", "closure of the ghost velocity: Bernoulli-consistent (b) or "
                         "mass-consistent (a)", default="bernoulli", choices=("bernoulli", "mass")),
    }
    kernel = static_junction_kernel
    failures = {1: "no admissible junction pressure (negative discriminant)",
                2: "junction ghost area is not positive",
                3: "Bernoulli closure has no real ghost velocity (lambda too small)"}

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._closure = np.array([[c == "mass"] for c in self.params["closure"]], dtype=float)

    def kernel_params(self, t):
        return self._closure
