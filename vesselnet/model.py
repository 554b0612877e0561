r"""The per-vessel model: tube law, wave speed and physical flux.

A vessel carries the paper's system (5) in the conservative variables
``(A, u)`` -- net section area and mean axial velocity -- and, if a catheter is
inserted, the catheter velocity ``w`` (inviscid Burgers):

.. math::

    A_t + (A u)_x = 0, \qquad
    u_t + \left(\tfrac12 u^2 + p/\rho\right)_x = 0, \qquad
    w_t + \left(\tfrac12 w^2\right)_x = 0,

with the tube law :math:`p = p_{ext} + \beta(\sqrt{A + A_c} - \sqrt{A_0})`
(paper eq. (3)).  Every formula here works element-wise on floats and on numpy
arrays alike, and is the single implementation used by the scheme, the node
conditions and the post-processing.  Units are those of the network (e.g. CGS:
cm, g, s, dyne/cm^2); nothing here converts.

>>> import math
>>> A0 = math.pi * 0.25; beta = beta_from_wall(3e6, 0.05, A0)
>>> float(pressure(A0, A0, beta, 0.0, 0.0))
0.0
>>> round(float(wave_speed(A0, beta, 0.0, 1.0)), 3)
387.298
"""

from __future__ import annotations

import numpy as np
from numba.extending import register_jitable

__all__ = [
    "beta_from_wall",
    "pressure",
    "tube_pressure",
    "area_from_pressure",
    "root_at_pressure",
    "wave_speed",
    "wave_speed_no_catheter",
    "energy_flux",
]


def beta_from_wall(young_modulus, thickness, A0):
    r"""Wall stiffness :math:`\beta = E h_0 \sqrt{\pi} / A_0`.

    Parameters
    ----------
    young_modulus : float or ndarray
        Young's modulus ``E`` [pressure].
    thickness : float or ndarray
        Wall thickness ``h0`` [length].
    A0 : float or ndarray
        Reference (gross) section area [length^2].

    Returns
    -------
    float or ndarray
        ``beta`` [pressure / length].
    """
    return young_modulus * thickness * np.sqrt(np.pi) / A0


def pressure(A, A0, beta, A_c, p_ext):
    r"""Tube law :math:`p = p_{ext} + \beta (\sqrt{A + A_c} - \sqrt{A_0})` [pressure].

    Parameters
    ----------
    A : float or ndarray
        Net section area (gross area minus catheter area) [length^2].
    A0 : float or ndarray
        Reference gross area at ``p = p_ext`` [length^2].
    beta : float or ndarray
        Wall stiffness [pressure / length].
    A_c : float or ndarray
        Catheter section area, 0 without catheter [length^2].
    p_ext : float or ndarray
        External (reference) pressure [pressure].
    """
    return tube_pressure(np.sqrt(A + A_c), np.sqrt(A0), beta, p_ext)


@register_jitable  # plain Python here, compiled inline where a kernel calls it
def tube_pressure(root, root0, beta, p_ext):
    r"""The tube law in square roots of areas, :math:`p_{ext} + \beta (r - r_0)` [pressure].

    ``root = sqrt(A + A_c)`` and ``root0 = sqrt(A0)`` [length]: :func:`pressure`
    with the roots given, for kernels that keep ``sqrt(A0)`` per cell.
    """
    return p_ext + beta * (root - root0)


def area_from_pressure(p, A0, beta, A_c, p_ext):
    """Net area at pressure ``p``: the inverse of :func:`pressure` [length^2]."""
    root = root_at_pressure(p, np.sqrt(A0), beta, p_ext)
    return root * root - A_c


@register_jitable
def root_at_pressure(p, root0, beta, p_ext):
    """``sqrt(A + A_c)`` at pressure ``p`` [length], with ``root0 = sqrt(A0)``: the inverse of :func:`tube_pressure`."""
    return root0 + (p - p_ext) / beta


def wave_speed(A, beta, A_c, rho):
    r"""Pulse wave speed :math:`c = \sqrt{\beta A / (2 \rho \sqrt{A + A_c})}` [length/time].

    This is paper eq. (20): ``c = sqrt(beta / (2 rho)) sqrt(A) / (A + A_c)**(1/4)``.
    """
    return np.sqrt(beta * A / (2.0 * rho * np.sqrt(A + A_c)))


@register_jitable
def wave_speed_no_catheter(root, k):
    r""":func:`wave_speed` where there is no catheter (``A_c = 0``): :math:`c = \sqrt{k \sqrt{A}}` [length/time].

    ``root = sqrt(A)`` [length] and ``k = beta / (2 rho)`` [length/time^2]:
    ``A / sqrt(A) = sqrt(A)`` turns the division of :func:`wave_speed` into a
    product (the same value to round-off).
    """
    return np.sqrt(k * root)


def energy_flux(u, p, rho):
    r"""Flux of the velocity equation, :math:`u^2/2 + p/\rho` [length^2/time^2]."""
    return 0.5 * u * u + p / rho
