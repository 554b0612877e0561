r"""The clot: a resistive pressure loss between two vessel ends, ``p_1 - p_2 = R(t) Q``.

A clot (or any lumped resistive link: a stenosis, a collateral bed) sits at a
node of two vessel ends.  ``Q`` is the volume flow through the node from the
first end's vessel into the second's; it is continuous, so mass is conserved
exactly.  The pressure condition is on the static pressures by default
(``pressure: static``, the usual reading of a Darcy or Poiseuille resistance
between two pressure taps); ``pressure: total`` puts the loss on the total
pressures ``p + rho u^2/2`` instead.

The resistance is given either directly, as a signal of time (recanalisation:
a resistance that falls to zero), or by Darcy's law for a porous plug of
length ``L`` and permeability ``kappa`` filling the lumen,

.. math::

    R = \frac{\mu L}{\kappa A_0},

with ``mu`` the blood viscosity (``blood.viscosity``, which must then be
positive) and ``A_0`` the *smaller* of the two ends' reference (gross,
zero-pressure) areas at the node: the clot plugs the narrower lumen.  Darcy
(1856); clot permeabilities of ``1e-3`` to ``1e-5 mm^2`` are the range that
Arrarte Terreros et al. (2020, "From perviousness to permeability, modelling
and measuring intra-thrombus flow in acute ischemic stroke", J Biomech 111:
110001, doi:10.1016/j.jbiomech.2020.110001) derived from dynamic CT
angiography of 49 patients' thrombi.

Relaxation form.  End ``k`` (orientation ``s_k``) has its ghost on the
half-Riemann lines through its trace, ``A^c = A + s sigma_A, v_A^c = Q_k +
lam sigma_A`` and ``u^c = u + s sigma_u, v_u^c = h + lam sigma_u``
(:mod:`vesselnet.nodes.junction`).  With ``v_{A,1}^c = -s_1 Q`` and ``v_{A,2}^c
= s_2 Q`` mass holds for any ``Q``, and the ghost areas are linear in ``Q``:

.. math::

    A_1^c(Q) = A_1 - (s_1 Q_1 + Q)/\lambda, \qquad
    A_2^c(Q) = A_2 + (Q - s_2 Q_2)/\lambda .

``pressure: static`` solves ``f(Q) = p_1(A_1^c) - p_2(A_2^c) - R Q = 0``;
``f`` is strictly decreasing on the admissible interval (both ghost areas
positive), so the root is unique; it is found by Newton with a bisection
safeguard.  The velocities follow the closure of each end: (b) Bernoulli
``v_u^c = (u^c)^2/2 + p_k(A_k^c)/rho`` (default), falling back to (a) at an
end where (b) has no real root, or (a) ``v_A^c = A^c u^c``.  If no admissible
static root exists (extreme suction next to vessels of different tube laws)
the node is solved with the total-pressure form, as the junction does.

``pressure: total`` solves ``v_{u,1}^c - v_{u,2}^c = R Q / rho`` with closure
(a), ``v_{u,k}^c = h_k + s_k lam (v_{A,k}^c / A_k^c - u_k)``: the left side
runs from ``+inf`` to ``-inf`` over the admissible interval, strictly
decreasing, so a root always exists.

Properties: mass is conserved exactly; traces in equilibrium that satisfy
the condition (``Q_1`` into the node equal to ``Q_2`` out of it and ``p_1 -
p_2 = R Q``) give ``sigma = 0`` (consistency: rest states and steady states
through the clot are kept); ``R = 0`` is the static (or total-pressure)
junction of two ends; the catheter velocity passes through
(:func:`vesselnet.kernels.catheter_passthrough`).

YAML::

    clot: {type: clot, length: 1.0, permeability: 1.0e-5}     # Darcy, cm and cm^2 (CGS)
    clot: {type: clot, resistance: 5.7e4}                     # [pressure*time/volume]
    clot: {type: clot, resistance: {expression: "5.7e4*(1 - tanh((t - 2)/0.005))/2"}}
"""

from __future__ import annotations

import numpy as np

from ..kernels import catheter_passthrough, jit, node_speed
from ..model import tube_pressure
from ..params import Param
from ..signals import Constant
from .base import register
from .boundaries import _Boundary, bernoulli_velocity

__all__ = ["Clot", "clot_kernel", "clot_node"]

_TOL = 1e-9  # relative Newton step after which one more step puts Q at round-off


@jit
def _clot_defect(total, Q, g, law, orientation, j, rho, lam, R):
    """Defect of the clot condition at flow ``Q`` and its derivative; ``(f, f')``."""
    s0 = orientation[j, 0]
    s1 = orientation[j, 1]
    A0c = g[0, j, 0] - (s0 * g[3, j, 0] + Q) / lam
    A1c = g[0, j, 1] + (Q - s1 * g[3, j, 1]) / lam
    if total:
        # v_u^c by closure (a) on both ends: h_k + s_k lam (v_A^c / A^c - u_k)
        a0 = g[0, j, 0] - s0 * g[3, j, 0] / lam
        a1 = g[0, j, 1] - s1 * g[3, j, 1] / lam
        f = (g[4, j, 0] - lam * Q / A0c - s0 * lam * g[1, j, 0]
             - g[4, j, 1] - lam * Q / A1c + s1 * lam * g[1, j, 1] - R * Q / rho)
        df = -lam * a0 / (A0c * A0c) - lam * a1 / (A1c * A1c) - R / rho
        return f, df
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    # (clipped at 0: at the ends of the admissible interval a ghost area is 0 up to round-off)
    r0 = np.sqrt(max(A0c, 0.0) + A_c[j, 0])
    r1 = np.sqrt(max(A1c, 0.0) + A_c[j, 1])
    f = (tube_pressure(r0, np.sqrt(A0[j, 0]), beta[j, 0], p_ext[j, 0])
         - tube_pressure(r1, np.sqrt(A0[j, 1]), beta[j, 1], p_ext[j, 1]) - R * Q)
    df = -beta[j, 0] / (2.0 * lam * r0) - beta[j, 1] / (2.0 * lam * r1) - R
    return f, df


@jit
def _clot_flow(total, g, law, orientation, j, rho, lam, R):
    """The flow ``Q`` solving the clot condition at node ``j``; ``(Q, code)``, code 0 if found.

    Code 1: the static form has no root with positive ghost areas; code 3:
    the traces leave no admissible interval (``lambda <= |u|``).
    """
    s0 = orientation[j, 0]
    s1 = orientation[j, 1]
    # admissible interval: A_2^c > 0 above lo, A_1^c > 0 below hi
    lo = s1 * g[3, j, 1] - lam * g[0, j, 1]
    hi = lam * g[0, j, 0] - s0 * g[3, j, 0]
    if not lo < hi:
        return 0.0, 3
    scale = abs(lo) + abs(hi)
    if not total:
        # f decreasing: a root inside needs f(lo) > 0 > f(hi) (ghost areas 0 at the ends)
        f_lo, _ = _clot_defect(False, lo, g, law, orientation, j, rho, lam, R)
        f_hi, _ = _clot_defect(False, hi, g, law, orientation, j, rho, lam, R)
        if not (f_lo > 0.0 and f_hi < 0.0):
            return 0.0, 1
    # start: the mean of the traces' flows through the node (the root if they are steady)
    Q = 0.5 * (-s0 * g[3, j, 0] + s1 * g[3, j, 1])
    if not (Q > lo and Q < hi):
        Q = 0.5 * (lo + hi)
    for it in range(200):
        f, df = _clot_defect(total, Q, g, law, orientation, j, rho, lam, R)
        if f == 0.0:
            return Q, 0
        if f > 0.0:
            lo = Q
        else:
            hi = Q
        dQ = -f / df
        if abs(dQ) <= _TOL * scale:
            return Q + dQ, 0  # Newton converges quadratically: Q is now at round-off
        Qn = Q + dQ
        if not (Qn > lo and Qn < hi):
            Qn = 0.5 * (lo + hi)
        Q = Qn
    return Q, 4


@jit
def clot_node(g, law, orientation, j, rho, lam, R, total, mass, F_A, F_u):
    """The clot at node ``j``: fills ``F_A[j], F_u[j]``; returns a failure code or 0."""
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    if not R >= 0.0:
        return 2
    if not total:
        Q, code = _clot_flow(False, g, law, orientation, j, rho, lam, R)
        if code == 1:  # no admissible static root: the total-pressure form always has one
            total = True
        elif code != 0:
            return code
    if total:
        Q, code = _clot_flow(True, g, law, orientation, j, rho, lam, R)
        if code != 0:
            return code
    for k in range(2):
        s = orientation[j, k]
        A = g[0, j, k]
        u = g[1, j, k]
        vA = -s * Q if k == 0 else s * Q
        Ag = A + s * (vA - g[3, j, k]) / lam
        if not Ag > 0.0:
            return 5
        F_A[j, k] = vA
        if total or mass:
            F_u[j, k] = g[4, j, k] + s * lam * (vA / Ag - u)  # closure (a)
        else:
            P = tube_pressure(np.sqrt(Ag + A_c[j, k]), np.sqrt(A0[j, k]), beta[j, k], p_ext[j, k])
            ug, D = bernoulli_velocity(s, u, g[4, j, k], P, rho, lam)
            if D >= 0.0:  # closure (b)
                F_u[j, k] = 0.5 * ug * ug + P / rho
            else:  # (b) has no real root here: closure (a)
                F_u[j, k] = g[4, j, k] + s * lam * (vA / Ag - u)
    return 0


@jit
def clot_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Clots of a batch; ``params[:, 0] = R``, ``[:, 1]`` = closure (a), ``[:, 2]`` = total."""
    F_A = out[0]
    F_u = out[1]
    catheter_passthrough(g, out[2], orientation, catheter)
    for j in range(g.shape[1]):
        lam = node_speed(lams, j)
        code = clot_node(g, law, orientation, j, rho, lam, params[j, 0], params[j, 2] != 0.0,
                         params[j, 1] != 0.0, F_A, F_u)
        if code != 0:
            return j, code
    return -1, 0


def _reference_area(node, network, i=None):
    """The smaller reference area ``A0`` of the two vessel ends at the node [length^2]."""
    ends = node.ends if i is None else node.end_info[i]
    return min(float(network.vessel(e.vessel).reference_area()[0 if e.orientation > 0 else -1])
               for e in ends)


@register
class Clot(_Boundary):
    """Resistive pressure loss ``p_1 - p_2 = R(t) Q`` between two vessel ends, ``Q`` continuous.

    See the module docstring for the equations.  Give either ``resistance``
    (a signal) or ``length`` and ``permeability`` (Darcy's law with the blood
    viscosity).  The per-step signal handling is shared with the boundary
    conditions (:class:`~vesselnet.nodes.boundaries._Boundary`).
    """

    type_name = "clot"
    ends = (2, 2)
    parameters = {
        "resistance": Param("signal", "hydraulic resistance R(t) (instead of length and "
                            "permeability)", unit="pressure*time/volume", default=None, minimum=0),
        "length": Param("number", "clot length L for Darcy's law R = mu L / (kappa A0)",
                        unit="length", default=None, minimum=0, exclusive_minimum=True),
        "permeability": Param("number", "clot permeability kappa for Darcy's law", unit="area",
                              default=None, minimum=0, exclusive_minimum=True),
        "pressure": Param("choice", "which pressure drops by R Q: static p or total "
                          "p + rho u^2/2", default="static", choices=("static", "total")),
        "closure": Param("choice", "closure of the ghost velocity: Bernoulli-consistent (b) or "
                         "mass-consistent (a), for pressure 'static' (pressure 'total' always uses "
                         "(a))", default="bernoulli", choices=("bernoulli", "mass")),
    }
    kernel = clot_kernel
    failures = {1: "clot: no admissible flow (ghost areas not positive)",
                2: "clot resistance is negative or undefined (a Darcy clot is bound to its "
                   "network by the layout)",
                3: "clot: a trace is outside the admissible set (lambda <= |u|)",
                4: "clot: Newton iteration did not converge",
                5: "clot ghost area is not positive"}
    _columns = 3

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._closure_column(1)
        self._kp[:, 2] = [p == "total" for p in self.params["pressure"]]
        # Darcy clots get their constant resistance in bind(); -1 (a failure) until then
        self._darcy = [r is None for r in self.params["resistance"]]
        self._resistance = [Constant(-1.0) if r is None else r
                            for r in self.params["resistance"]]
        self._signals.add(0, range(len(self.names)), self._resistance)

    @classmethod
    def check_network(cls, node, network):
        p = node.params
        darcy = [k for k in ("length", "permeability") if p.get(k) is not None]
        given = "resistance" if p.get("resistance") is not None else None
        allowed = "either resistance: R, or length: L and permeability: kappa"
        if given and darcy:
            return [(darcy[0], f"a clot takes resistance or {' and '.join(darcy)}, not both",
                     allowed)]
        if not given and len(darcy) < 2:
            missing = [k for k in ("length", "permeability") if k not in darcy]
            what = ("resistance, or length and permeability" if not darcy
                    else " and ".join(missing))
            return [(None, f"a clot needs {what}", allowed)]
        R = p.get("resistance")
        if isinstance(R, Constant) and not R.value >= 0.0:
            return [("resistance", f"must be >= 0, got {R.value:g}",
                     cls.parameters["resistance"].allowed())]
        if darcy and not network.blood.viscosity > 0.0:
            return [("permeability", "Darcy's law R = mu L / (kappa A0) needs the blood "
                     f"viscosity mu, but blood.viscosity is {network.blood.viscosity:g}",
                     "blood.viscosity > 0, or the clot given by resistance: R")]
        return []

    @classmethod
    def describe(cls, node, network):
        p = node.params
        between = " -> ".join(e.vessel for e in node.ends)
        kind = f"{p['pressure']} pressure, closure {p['closure']}"
        if p.get("resistance") is not None:
            return f"clot {node.name} ({between}): R = {p['resistance'].describe()} ({kind})"
        R = network.blood.viscosity * p["length"] / (p["permeability"] * _reference_area(node, network))
        return (f"clot {node.name} ({between}): Darcy R = mu L / (kappa A0) = {R:.6g} "
                f"(L {p['length']:g}, kappa {p['permeability']:g}; {kind})")

    def bind(self, network):
        """Darcy resistances ``mu L / (kappa A0)``, ``A0`` the smaller reference area at the node."""
        mu = network.blood.viscosity
        for i, ends in enumerate(self.end_info):
            if not self._darcy[i]:
                continue
            R = mu * self.params["length"][i] / (self.params["permeability"][i]
                                                 * _reference_area(self, network, i))
            self._resistance[i] = Constant(R)
            self._kp[i, 0] = R

    @property
    def resistance(self) -> np.ndarray:
        """The resistance of every clot of the batch at the last evaluated time [pressure*time/volume]."""
        return self._kp[:, 0].copy()
