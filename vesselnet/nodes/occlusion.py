r"""The occlusion: a closed wall at a node of one or two vessel ends.

Every end of the node is walled off: its volume flux is zero.  In relaxation
form (half-Riemann lines through the trace ``(A, u, Q = A u, h)`` of an end of
orientation ``s``, see :mod:`vesselnet.nodes.boundaries`) the wall fixes

.. math::

    v_A^c = 0, \qquad A^c = A - s\,Q/\lambda = A\,(1 - s u/\lambda),

and the ghost velocity follows the mass-consistent closure (a),
``u^c = v_A^c / A^c = 0`` (the fluid at the wall is at rest), so

.. math::

    v_u^c = h - s\,\lambda\,u .

This is the ``inflow`` condition with ``Q_in = 0`` and ``closure: mass``.  It
is consistent: a trace at rest (``u = 0``, any pressure) gives ``sigma = 0``.
For small waves it reflects with coefficient 1 (pressure doubled at the wall,
velocity zero).  ``A^c > 0`` needs ``lambda > s u``, which every admissible
``lambda >= max(|u| + c)`` satisfies; otherwise the node fails with a clear
error.

With two ends the vessels are walled off from each other: no blood crosses
the node, each side sees its own closed end.  Catheterised ends are allowed:
the blood is blocked, the catheter velocity passes through the node (with
two catheterised ends the catheter runs through the wall: this is how a
balloon guide catheter arrests the flow around an aspiration catheter; with
one, the catheter field leaves through a zero-gradient end).  The catheter
flux is that of :func:`vesselnet.kernels.catheter_passthrough`, the junction's.

YAML::

    closed-end: {type: occlusion}          # one vessel end
    balloon: {type: occlusion}             # two vessel ends, e.g. inside the ICA
"""

from __future__ import annotations

from ..kernels import catheter_passthrough, jit, node_speed
from .base import NodeCondition, register

__all__ = ["Occlusion", "occlusion_kernel"]


@jit
def occlusion_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Closed wall at every end: ``F_A = 0``, ``F_u = v_u - s lam u``; catheter passes through."""
    n, m = g.shape[1], g.shape[2]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    catheter_passthrough(g, H, orientation, catheter)
    for j in range(n):
        lam = node_speed(lams, j)
        for k in range(m):
            s = orientation[j, k]
            u = g[1, j, k]
            if not lam - s * u > 0.0:  # A^c = A (1 - s u / lam) must stay positive
                return j, 1
            F_A[j, k] = 0.0
            F_u[j, k] = g[4, j, k] - s * lam * u
    return -1, 0


@register
class Occlusion(NodeCondition):
    """Closed wall (zero volume flux, ghost velocity 0) at each of its 1 or 2 vessel ends.

    See the module docstring for the equations.  Takes no parameters.
    """

    type_name = "occlusion"
    ends = (1, 2)
    kernel = occlusion_kernel
    failures = {1: "occlusion ghost area is not positive (lambda <= s u at the wall)"}

    @classmethod
    def describe(cls, node, network):
        ends = ", ".join(e.vessel for e in node.ends)
        if len(node.ends) == 2 and all(e.catheter for e in node.ends):
            return (f"occlusion {node.name} ({ends}): blood blocked, the catheter passes "
                    "(balloon guide catheter)")
        return f"occlusion {node.name} ({ends}): closed wall"
