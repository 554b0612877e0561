r"""openBF's tube law and wall-thickness law in vesselnet's terms.

openBF writes ``P = Pext + (4/3) sqrt(pi) E h0 / sqrt(A0) (sqrt(A/A0) - 1)``,
vesselnet ``p = p_ref + beta (sqrt(A) - sqrt(A0))``; :func:`_beta` is the
``beta`` that makes them equal.  The wall thickness of a vessel without
``h0`` follows openBF's empirical law (Avolio 1980, :func:`wall_thickness`).
The package docstring (:mod:`vesselnet.convert.openbf`) derives both.
"""

from __future__ import annotations

import math

__all__ = ["WALL_LAW", "wall_thickness", "characteristic_impedance"]

#: Constants of openBF's empirical wall-thickness law ``h = R (a e^{bR} + c e^{dR})`` [-, 1/m].
WALL_LAW = (0.2802, -505.3, 0.1324, -11.14)

#: ``1 - nu^2`` of openBF's tube law (incompressible wall, Poisson ratio 1/2).
_ONE_MINUS_NU2 = 0.75


def wall_thickness(radius: float) -> float:
    """openBF's empirical wall thickness ``h = R (a e^{bR} + c e^{dR})`` [m].

    >>> round(wall_thickness(0.0075824225) * 1e3, 4)  # bifurcation case, parent
    0.9687
    >>> round(wall_thickness(0.01595) * 1e3, 4)       # ADAN56 aortic arch I at Rp
    1.7694
    """
    a, b, c, d = WALL_LAW
    return radius * (a * math.exp(b * radius) + c * math.exp(d * radius))


def _beta(young_modulus: float, thickness: float, radius: float) -> float:
    """vesselnet ``beta = (4/3) sqrt(pi) E h0 / A0`` of openBF's tube law [Pa/m]."""
    return math.sqrt(math.pi) * young_modulus / _ONE_MINUS_NU2 * thickness / (math.pi * radius**2)


def characteristic_impedance(beta: float, radius: float, density: float) -> float:
    """``Z0 = rho c0 / A0`` with ``c0 = sqrt(beta sqrt(A0) / (2 rho))`` [Pa s/m^3].

    ``beta`` in vesselnet's form ``p = p_ref + beta (sqrt(A) - sqrt(A0))``.

    >>> b = _beta(700e3, 0.3e-3, 3.0e-3)   # Boileau CCA at the diastolic reference
    >>> round(b / 1e7, 6), round(characteristic_impedance(b, 3.0e-3, 1060.0) / 1e8, 4)
    (1.755256, 2.4875)
    """
    A0 = math.pi * radius**2
    c0 = math.sqrt(beta * math.sqrt(A0) / (2.0 * density))
    return density * c0 / A0
