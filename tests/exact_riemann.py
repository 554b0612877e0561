r"""Exact Riemann solver for the 1D blood-flow equations in conservative (A, u) form.

This is a standalone test-support module (it does not import ``vesselnet``).
It solves the Riemann problem for

.. math::

    A_t + (A u)_x = 0, \qquad
    u_t + \left(\tfrac12 u^2 + p(A)/\rho\right)_x = 0,

with the tube law

.. math::

    p(A) = \beta\left(\sqrt{A + A_c} - \sqrt{A_0}\right),

where ``A`` is the *net* lumen area (cm^2), ``A_c >= 0`` a constant catheter
area (cm^2, possibly 0), ``A_0`` the reference area (cm^2), ``beta`` the wall
stiffness (dyn/cm^3), ``rho`` the blood density (g/cm^3) and ``u`` the mean
velocity (cm/s).  All formulas are unit-agnostic; CGS is assumed in the
docstrings.

Note that the *velocity* equation is the conserved one here, so the shock
(Rankine-Hugoniot) relations differ from those of the (A, Q = A u) form.

Characteristic structure
------------------------
The flux Jacobian is ``[[u, A], [p'(A)/rho, u]]`` with eigenvalues
``lambda_{1,2} = u -+ c`` and

.. math::

    c^2 = \frac{A p'(A)}{\rho} = \frac{\beta A}{2\rho\sqrt{A + A_c}}
        = K^2 \frac{A}{\sqrt{A + A_c}}, \qquad K = \sqrt{\beta / (2\rho)}.

Right eigenvectors are ``r_{1,2} = (A, -+c)``.  Since
``d(c^2)/dA = K^2 (A/2 + A_c) (A + A_c)^{-3/2} > 0`` we have ``c' > 0`` and
``grad(lambda_k) . r_k = -+(A c' + c) != 0`` for ``A > 0``: both fields are
genuinely nonlinear, so every wave is either a shock or a rarefaction (no
contact).

Rarefactions (Riemann invariants)
---------------------------------
Along a 1-rarefaction ``du/dA = -c/A`` so ``u + W(A)`` is constant, along a
2-rarefaction ``u - W(A)`` is constant, with

.. math::

    W(A) = \int_0^A \frac{c(a)}{a}\,da
         = K \int_0^A a^{-1/2} (a + A_c)^{-1/4}\,da
         = 2K \int_0^{\sqrt{A}} (s^2 + A_c)^{-1/4}\,ds   \quad (a = s^2).

Closed forms:

* ``A_c = 0``: ``W(A) = 4 K A^{1/4} = 4 c(A)`` (the classical ``4c``).
* ``A_c > 0``: using ``int_0^x (1 + t^2)^{-a} dt = x 2F1(a, 1/2; 3/2; -x^2)``,

  .. math::

      W(A) = 2 K A_c^{-1/4} \sqrt{A}\;
             {}_2F_1\!\left(\tfrac14, \tfrac12; \tfrac32; -A/A_c\right),

  evaluated with :func:`scipy.special.hyp2f1` (verified against
  :func:`scipy.integrate.quad` to ~1e-15 relative; ``method="quad"`` in
  :meth:`ExactRiemann.riemann_integral` gives the quadrature instead).
  It is an incomplete elliptic-type integral (``s = sqrt(A_c) sinh(theta)``
  gives ``A_c^{1/4} int cosh^{1/2}``), so no elementary form exists.

Inside a 1-fan ``xi = x/t = u - c(A)`` and ``u = u_L + W(A_L) - W(A)``, i.e.
``W(A) + c(A) = u_L + W(A_L) - xi``; inside a 2-fan
``W(A) + c(A) = xi - u_R + W(A_R)``.  ``G = W + c`` is strictly increasing,
so ``A`` is found by (vectorised) bisection, or in closed form for
``A_c = 0`` (``5c = u_L + 4c_L - xi`` etc.).

Shocks (Hugoniot locus)
-----------------------
Rankine-Hugoniot between a known state ``(A_K, u_K)`` and ``(A, u)``,
with ``[q] = q - q_K``:

.. math::

    s [A] = [A u], \qquad s [u] = [u^2/2] + [p]/\rho.

Eliminate ``s``: ``[A u][u] = [A]([u^2/2] + [p]/\rho)``.  With
``du = u - u_K``: ``[A u] = u_K [A] + A du`` and
``[u^2/2] = du (u_K + du/2)``, hence

.. math::

    u_K [A] du + A du^2 = u_K [A] du + [A] du^2/2 + [A][p]/\rho
    \;\Longrightarrow\;
    du^2 \frac{A + A_K}{2} = \frac{[A][p]}{\rho}.

Because ``[p] = beta [A] / (sigma + sigma_K)`` with
``sigma = sqrt(A + A_c)`` (no cancellation), this is

.. math::

    (u - u_K)^2 = (A - A_K)^2 \phi(A, A_K)^2, \qquad
    \phi(A, A_K) = \sqrt{\frac{2\beta}{\rho (A + A_K)(\sigma + \sigma_K)}} .

The shock speed then follows from ``s = u_K + A (u - u_K)/(A - A_K)``.
Lax's entropy condition (``lambda_1(*) < s_1 < lambda_1(L)``,
``lambda_2(R) < s_2 < lambda_2(*)``) selects the compressive branches:

* 1-shock (``A_* > A_L``): ``u_* = u_L - (A_* - A_L) phi``,
  ``s_1 = u_L - A_* phi(A_*, A_L)``;
* 2-shock (``A_* > A_R``): ``u_* = u_R + (A_* - A_R) phi``,
  ``s_2 = u_R + A_* phi(A_*, A_R)``.

As ``A_* -> A_K``, ``A phi -> c(A_K)``, so ``s`` tends to the characteristic
speed (weak shocks are well conditioned in this form).

Middle state
------------
With the wave functions ``f_K(A) = W(A) - W(A_K)`` for ``A <= A_K``
(rarefaction) and ``f_K(A) = (A - A_K) phi(A, A_K)`` for ``A > A_K``
(shock), the middle state satisfies ``u_* = u_L - f_L(A_*) = u_R + f_R(A_*)``,
i.e. ``F(A_*) = f_L(A_*) + f_R(A_*) + u_R - u_L = 0``.  ``F`` is continuous
and strictly increasing on ``[0, inf)``, ``F(0) = u_R - u_L - W(A_L) - W(A_R)``
and ``F -> inf``; it is solved with :func:`scipy.optimize.brentq`.  If
``F(0) >= 0`` (``u_R - u_L >= W(A_L) + W(A_R)``) a vacuum (``A = 0``) forms
between two rarefactions; there the velocity is set to ``u = xi`` (the
particle-path value, continuous with both fan edges where ``c = 0``).

Examples
--------
>>> import numpy as np
>>> A0 = np.pi * 0.5**2
>>> beta = 3e6 * 0.05 * np.sqrt(np.pi) / A0
>>> rs = ExactRiemann(rho=1.0, beta=beta, A0=A0).solve(1.1 * A0, 0.0, 0.9 * A0, 0.0)
>>> rs.wave_types
('rarefaction', 'shock')
>>> bool(0.9 * A0 < rs.A_star < 1.1 * A0 and rs.u_star > 0)
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import hyp2f1

__all__ = ["ExactRiemann", "RiemannSolution", "riemann_solution"]


class ExactRiemann:
    r"""Exact Riemann solver for the (A, u) blood-flow system.

    Parameters
    ----------
    rho : float
        Blood density (g/cm^3).
    beta : float
        Tube-law stiffness (dyn/cm^3), ``p = beta (sqrt(A + A_c) - sqrt(A0))``.
    A0 : float
        Reference (unstressed) area (cm^2).  Only shifts the pressure; it does
        not affect the solution of the Riemann problem.
    A_c : float, optional
        Constant catheter area (cm^2), ``>= 0``.  ``A`` is the net area.

    Notes
    -----
    See the module docstring for the derivation of the wave curves.
    """

    def __init__(self, rho: float, beta: float, A0: float, A_c: float = 0.0):
        if rho <= 0 or beta <= 0 or A0 <= 0:
            raise ValueError("rho, beta and A0 must be positive")
        if A_c < 0:
            raise ValueError("A_c must be >= 0")
        self.rho = float(rho)
        self.beta = float(beta)
        self.A0 = float(A0)
        self.A_c = float(A_c)
        self.K = np.sqrt(self.beta / (2.0 * self.rho))  # cm^(1/2)/s

    # ------------------------------------------------------------------
    # constitutive relations
    # ------------------------------------------------------------------
    def pressure(self, A):
        """Transmural pressure ``p(A)`` (dyn/cm^2) for net area ``A`` (cm^2)."""
        A = np.asarray(A, dtype=float)
        return self.beta * (np.sqrt(A + self.A_c) - np.sqrt(self.A0))

    def wave_speed(self, A):
        """Wave speed ``c(A) = sqrt(beta A / (2 rho sqrt(A + A_c)))`` (cm/s)."""
        A = np.asarray(A, dtype=float)
        Ap = np.maximum(A, 0.0)
        return self.K * np.sqrt(Ap) * (Ap + self.A_c) ** -0.25 if self.A_c > 0 else self.K * Ap**0.25

    def eigenvalues(self, A, u):
        """Characteristic speeds ``(u - c, u + c)`` (cm/s)."""
        c = self.wave_speed(A)
        u = np.asarray(u, dtype=float)
        return u - c, u + c

    def flux(self, A, u):
        """Conservative flux ``(A u, u^2/2 + p/rho)`` (cm^3/s, cm^2/s^2)."""
        A = np.asarray(A, dtype=float)
        u = np.asarray(u, dtype=float)
        return A * u, 0.5 * u * u + self.pressure(A) / self.rho

    def riemann_integral(self, A, method: str = "closed"):
        r"""Riemann-invariant integral ``W(A) = int_0^A c(a)/a da`` (cm/s).

        Parameters
        ----------
        A : array_like
            Net area (cm^2), ``>= 0``.
        method : {"closed", "quad"}
            ``"closed"`` uses ``4 c`` (``A_c = 0``) or the hypergeometric form
            ``2 K A_c^{-1/4} sqrt(A) 2F1(1/4, 1/2; 3/2; -A/A_c)``; ``"quad"``
            integrates ``2K int_0^sqrt(A) (s^2 + A_c)^{-1/4} ds`` numerically.

        Returns
        -------
        ndarray
            ``W(A)``; ``u + W`` is invariant along 1-rarefactions and
            ``u - W`` along 2-rarefactions.
        """
        A = np.maximum(np.asarray(A, dtype=float), 0.0)
        if method == "quad":
            Ac = self.A_c
            f = np.vectorize(
                lambda a: 2.0 * self.K * quad(lambda s: (s * s + Ac) ** -0.25, 0.0, np.sqrt(a),
                                              epsabs=0.0, epsrel=1e-13, limit=200)[0]
            )
            return f(A)
        if method != "closed":
            raise ValueError("method must be 'closed' or 'quad'")
        if self.A_c == 0.0:
            return 4.0 * self.K * A**0.25
        return 2.0 * self.K * self.A_c**-0.25 * np.sqrt(A) * hyp2f1(0.25, 0.5, 1.5, -A / self.A_c)

    # ------------------------------------------------------------------
    # wave curves
    # ------------------------------------------------------------------
    def _phi(self, A, AK):
        """Hugoniot factor ``phi`` with ``|u - u_K| = |A - A_K| phi`` (cm^-2 * cm/s)."""
        sig = np.sqrt(A + self.A_c) + np.sqrt(AK + self.A_c)
        return np.sqrt(2.0 * self.beta / (self.rho * (A + AK) * sig))

    def wave_function(self, A, AK):
        """Velocity jump function ``f_K(A)`` of the module docstring (cm/s).

        ``u_* = u_L - f_L(A_*)`` across the 1-wave and
        ``u_* = u_R + f_R(A_*)`` across the 2-wave.
        """
        A = float(A)
        AK = float(AK)
        if A > AK:
            return (A - AK) * float(self._phi(A, AK))
        return float(self.riemann_integral(A) - self.riemann_integral(AK))

    def _G(self, A):
        """``W(A) + c(A)``, strictly increasing; used inside fans."""
        return self.riemann_integral(A) + self.wave_speed(A)

    def _invert_G(self, target, lo, hi):
        """Solve ``G(A) = target`` for ``A`` in ``[lo, hi]`` elementwise."""
        target = np.asarray(target, dtype=float)
        if target.size == 0:
            return target.copy()
        if self.A_c == 0.0:
            c = np.maximum(target, 0.0) / 5.0
            return np.clip((c / self.K) ** 4, lo, hi)
        a = np.full(target.shape, float(lo))
        b = np.full(target.shape, float(hi))
        for _ in range(200):
            m = 0.5 * (a + b)
            below = self._G(m) < target
            a = np.where(below, m, a)
            b = np.where(below, b, m)
            if np.all(b - a <= 4 * np.finfo(float).eps * np.maximum(b, 1e-300)):
                break
        return 0.5 * (a + b)

    # ------------------------------------------------------------------
    def solve(self, A_L: float, u_L: float, A_R: float, u_R: float) -> "RiemannSolution":
        """Solve the Riemann problem with left/right states ``(A, u)``.

        Parameters
        ----------
        A_L, A_R : float
            Left/right net areas (cm^2), ``> 0``.
        u_L, u_R : float
            Left/right velocities (cm/s).

        Returns
        -------
        RiemannSolution
            Middle state, wave types and speeds; ``.sample(xi)`` evaluates the
            self-similar solution at ``xi = (x - x0)/t`` (cm/s).
        """
        A_L, u_L, A_R, u_R = map(float, (A_L, u_L, A_R, u_R))
        if not (A_L > 0 and A_R > 0):
            raise ValueError("A_L and A_R must be positive")
        W_L = float(self.riemann_integral(A_L))
        W_R = float(self.riemann_integral(A_R))
        du = u_R - u_L

        def F(A):
            return self.wave_function(A, A_L) + self.wave_function(A, A_R) + du

        vacuum = F(0.0) >= 0.0
        if vacuum:
            A_s = 0.0
            u_s = np.nan
            types = ("rarefaction", "rarefaction")
            speeds = ((u_L - float(self.wave_speed(A_L)), u_L + W_L),
                      (u_R - W_R, u_R + float(self.wave_speed(A_R))))
        else:
            hi = max(A_L, A_R)
            while F(hi) <= 0.0:
                hi *= 2.0
            A_s = brentq(F, 0.0, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)
            fL = self.wave_function(A_s, A_L)
            fR = self.wave_function(A_s, A_R)
            # Use the shock side for u_* so the RH relations hold to round-off.
            shock_L, shock_R = A_s > A_L, A_s > A_R
            if shock_L and not shock_R:
                u_s = u_L - fL
            elif shock_R and not shock_L:
                u_s = u_R + fR
            else:
                u_s = 0.5 * ((u_L - fL) + (u_R + fR))
            c_s = float(self.wave_speed(A_s))
            if shock_L:
                s1 = u_L - A_s * float(self._phi(A_s, A_L))
                sp1 = (s1, s1)
            else:
                sp1 = (u_L - float(self.wave_speed(A_L)), u_s - c_s)
            if shock_R:
                s2 = u_R + A_s * float(self._phi(A_s, A_R))
                sp2 = (s2, s2)
            else:
                sp2 = (u_s + c_s, u_R + float(self.wave_speed(A_R)))
            types = ("shock" if shock_L else "rarefaction", "shock" if shock_R else "rarefaction")
            speeds = (sp1, sp2)
        return RiemannSolution(A_L=A_L, u_L=u_L, A_R=A_R, u_R=u_R, A_star=float(A_s),
                               u_star=float(u_s), wave_types=types, speeds=speeds,
                               vacuum=bool(vacuum), solver=self)


@dataclass(frozen=True)
class RiemannSolution:
    """Solution of one Riemann problem (returned by :meth:`ExactRiemann.solve`).

    Attributes
    ----------
    A_L, u_L, A_R, u_R : float
        Input states (cm^2, cm/s).
    A_star, u_star : float
        Middle state (cm^2, cm/s).  For a vacuum ``A_star = 0`` and
        ``u_star = nan``.
    wave_types : tuple of str
        ``("shock" | "rarefaction", "shock" | "rarefaction")`` for families 1, 2.
    speeds : tuple of tuple of float
        ``((xi_min, xi_max), (xi_min, xi_max))`` for each wave (cm/s): the
        head/tail of a rarefaction fan, or ``(s, s)`` for a shock.
    vacuum : bool
        True if a vacuum (``A = 0``) region forms.
    solver : ExactRiemann
        The solver (constitutive parameters) used.
    """

    A_L: float
    u_L: float
    A_R: float
    u_R: float
    A_star: float
    u_star: float
    wave_types: tuple
    speeds: tuple
    vacuum: bool
    solver: Any = field(repr=False)

    @property
    def shock_speeds(self):
        """Tuple of the shock speed (cm/s) per family, ``None`` for rarefactions."""
        return tuple(sp[0] if t == "shock" else None for t, sp in zip(self.wave_types, self.speeds))

    def sample(self, xi):
        """Evaluate the self-similar solution.

        Parameters
        ----------
        xi : array_like
            Similarity variable ``(x - x0)/t`` (cm/s); ``+-inf`` allowed.

        Returns
        -------
        A, u : ndarray
            Net area (cm^2) and velocity (cm/s), same shape as ``xi``.
            At a shock position the right-hand state is returned.
        """
        S = self.solver
        xi = np.asarray(xi, dtype=float)
        A = np.empty(xi.shape)
        u = np.empty(xi.shape)
        (a1, b1), (a2, b2) = self.speeds
        left = xi < a1
        fan1 = (xi >= a1) & (xi < b1)
        right = xi >= b2
        fan2 = (xi >= a2) & (xi < b2)
        star = ~(left | fan1 | fan2 | right)
        A[left], u[left] = self.A_L, self.u_L
        A[right], u[right] = self.A_R, self.u_R
        if self.vacuum:
            A[star], u[star] = 0.0, xi[star]
        else:
            A[star], u[star] = self.A_star, self.u_star
        if np.any(fan1):
            W_L = float(S.riemann_integral(self.A_L))
            Af = S._invert_G(self.u_L + W_L - xi[fan1], self.A_star, self.A_L)
            A[fan1] = Af
            u[fan1] = self.u_L + W_L - S.riemann_integral(Af)
        if np.any(fan2):
            W_R = float(S.riemann_integral(self.A_R))
            Af = S._invert_G(xi[fan2] - self.u_R + W_R, self.A_star, self.A_R)
            A[fan2] = Af
            u[fan2] = self.u_R - W_R + S.riemann_integral(Af)
        return A, u


def riemann_solution(x, t, x0, left, right, rho, beta, A0, A_c=0.0):
    """Exact solution of a Riemann problem at time ``t``.

    Parameters
    ----------
    x : array_like
        Positions (cm).
    t : float
        Time (s), ``>= 0``.  At ``t = 0`` the initial data is returned
        (right state for ``x >= x0``).
    x0 : float
        Position of the initial discontinuity (cm).
    left, right : tuple of float
        ``(A, u)`` states (cm^2, cm/s) for ``x < x0`` and ``x > x0``.
    rho, beta, A0, A_c : float
        Density (g/cm^3), stiffness (dyn/cm^3), reference area (cm^2) and
        catheter area (cm^2), see :class:`ExactRiemann`.

    Returns
    -------
    A, u : ndarray
        Net area (cm^2) and velocity (cm/s) at ``x``.
    """
    sol = ExactRiemann(rho, beta, A0, A_c).solve(left[0], left[1], right[0], right[1])
    x = np.asarray(x, dtype=float)
    if t < 0:
        raise ValueError("t must be >= 0")
    if t == 0:
        xi = np.where(x < x0, -np.inf, np.inf)
    else:
        xi = (x - x0) / t
    return sol.sample(xi)
