"""Homogeneous Neumann boundary: the flux is the physical flux of the boundary cell."""

from __future__ import annotations

import numpy as np

from ..kernels import jit
from .base import NodeCondition, register


@jit
def neumann_kernel(g, law, orientation, catheter, params, rho, lam, out):
    """Ghost = trace (``sigma = 0``): fluxes ``(v_A, v_u, w^2/2)`` of the trace."""
    for j in range(g.shape[1]):
        for k in range(g.shape[2]):
            out[0, j, k] = g[3, j, k]
            out[1, j, k] = g[4, j, k]
            out[2, j, k] = 0.5 * g[2, j, k] * g[2, j, k]
    return -1, 0


@register
class Neumann(NodeCondition):
    """Homogeneous Neumann (zero-gradient) boundary, ``sigma = 0``.

    The ghost state equals the trace, so the fluxes are the trace's own
    ``(A u, u^2/2 + p/rho)`` and, on a catheterised end, ``w^2/2`` (the
    catheter velocity is copied).  For small pulses it is nearly
    non-reflecting.  YAML::

        inlet: {type: neumann}
    """

    type_name = "neumann"
    ends = (1, 1)
    kernel = neumann_kernel
