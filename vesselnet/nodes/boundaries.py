r"""Boundary conditions in relaxation form (docs/theory/nodes.md).

A boundary is a node with one vessel end of orientation ``s`` (``+1``: the
vessel starts at the node, ``x = 0``; ``-1``: it ends there, ``x = length``).
Its ghost state lies on the half-Riemann lines through the trace
``(A, u, Q = A u, h = u^2/2 + p/rho)``,

.. math::

    A^c = A + s\,\sigma_A,\quad v_A^c = Q + \lambda\sigma_A, \qquad
    u^c = u + s\,\sigma_u,\quad v_u^c = h + \lambda\sigma_u,

and the boundary flux (in the vessel's own coordinate) is ``(v_A^c, v_u^c)``.
Equivalently ``v_A^c = R^A + s lam A^c`` and ``v_u^c = R^u + s lam u^c`` with
the entering invariants ``R^A = Q - s lam A``, ``R^u = h - s lam u``.  One
physical condition fixes ``sigma_A`` (or ties it to ``sigma_u``) and a
*closure* fixes the velocity:

* (a) ``closure: mass`` -- mass-consistent ghost ``v_A^c = A^c u^c``, i.e.
  ``u^c = v_A^c / A^c`` and ``v_u^c = h + s lam (u^c - u)``;
* (b) ``closure: bernoulli`` -- Bernoulli-consistent ghost
  ``v_u^c = (u^c)^2/2 + P/rho`` with ``P = p(A^c)``:
  ``u^c = s x``, ``x = 2 c0 / (lam + sqrt(D))`` (the root of
  ``x^2/2 - lam x + c0 = 0`` closest to ``s u``, without cancellation),
  ``c0 = P/rho - h + lam s u``, ``D = lam^2 - 2 c0``.

Both closures are *consistent*: traces in equilibrium that satisfy the
condition give ``sigma = 0``.  Every type here works at either orientation and
on catheterised ends (the tube law uses the catheter area ``A_c``; the
catheter leaves the network there: the outflow (zero-gradient) Burgers flux
``w^2/2`` of :func:`~vesselnet.kernels.catheter_passthrough`).  Signals (``flow``,
``pressure``) are evaluated once per step in :meth:`kernel_params`; the
physics runs in one compiled call per batch.

Lumped and reference state.  The Windkessel capacitor pressure ``P_c`` is
node state (``state_names = ("pressure",)``, saved with the results).  Where
it is not given (``initial_pressure``) it is, like the reference state
``W(0)`` of the reflection condition, taken from the traces of the first
flux evaluation, i.e. the initial state of the attached vessel end
(:meth:`initialise`).
"""

from __future__ import annotations

import numpy as np

from ..kernels import catheter_passthrough, jit, node_speed
from ..model import area_from_pressure, pressure
from ..params import Param
from .base import EndTraces, NodeCondition, register, traces_of
from .columns import SignalColumns

__all__ = ["Inflow", "PressureInlet", "Reflection", "Windkessel", "Resistance",
           "riemann_integral", "bernoulli_velocity", "capacitor_advance"]

_area = jit(area_from_pressure)
_pressure = jit(pressure)

#: 16-point Gauss-Legendre rule on [-1, 1] for the catheterised Riemann integral.
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)

_CLOSURE = Param("choice", "closure of the ghost velocity: Bernoulli-consistent (b) or "
                 "mass-consistent (a)", default="bernoulli", choices=("bernoulli", "mass"))
_POSITIVE = {"minimum": 0, "exclusive_minimum": True}


# --------------------------------------------------------------------------- kernels' pieces

@jit
def bernoulli_velocity(s, u, vu, P, rho, lam):
    """Ghost velocity of closure (b) on the ``u``-line through ``(u, vu)`` at pressure ``P``.

    Returns ``(u_c, D)``; ``D < 0`` means there is no real ghost velocity
    (``lambda`` too small for the imposed pressure jump).
    """
    c0 = P / rho - vu + lam * s * u
    D = lam * lam - 2.0 * c0
    if not D >= 0.0:
        return 0.0, D
    return s * (2.0 * c0 / (lam + np.sqrt(D))), D


@jit
def riemann_integral(A, A_ref, beta, A_c, rho):
    r"""``int_{A_ref}^{A} c(a)/a da`` with ``c^2 = beta a / (2 rho sqrt(a + A_c))`` [length/time].

    Without catheter it is ``4 (c(A) - c(A_ref))``.  With ``A_c > 0`` it is
    ``2 sqrt(beta/(2 rho)) int_{sqrt(A_ref)}^{sqrt(A)} (r^2 + A_c)^{-1/4} dr``
    (substitution ``a = r^2``, a smooth integrand), by 16-point Gauss-Legendre:
    round-off accurate for the short intervals met at an outlet.
    """
    K = np.sqrt(beta / (2.0 * rho))
    if A_c == 0.0:
        return 4.0 * K * (np.sqrt(np.sqrt(A)) - np.sqrt(np.sqrt(A_ref)))
    r0 = np.sqrt(A_ref)
    r1 = np.sqrt(A)
    half = 0.5 * (r1 - r0)
    mid = 0.5 * (r1 + r0)
    acc = 0.0
    for i in range(_GL_X.size):
        r = mid + half * _GL_X[i]
        acc += _GL_W[i] / np.sqrt(np.sqrt(r * r + A_c))
    return 2.0 * K * half * acc


@jit
def _velocity_closure(s, A, u, vu, Ag, vA, P, rho, lam, mass):
    """``v_u^c`` by closure (a) (``mass``) or (b); ``(v_u^c, ok)``."""
    if mass:
        return vu + s * lam * (vA / Ag - u), True
    ug, D = bernoulli_velocity(s, u, vu, P, rho, lam)
    if not D >= 0.0:
        return 0.0, False
    return 0.5 * ug * ug + P / rho, True


# --------------------------------------------------------------------------- kernels

@jit
def inflow_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Prescribed inflow; ``params[:, 0] = Q_in`` (into the network), ``[:, 1]`` = closure (a)."""
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    n = g.shape[1]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    catheter_passthrough(g, H, orientation, catheter)
    for j in range(n):
        lam = node_speed(lams, j)
        s = orientation[j, 0]
        A = g[0, j, 0]
        vA = s * params[j, 0]
        Ag = A + s * (vA - g[3, j, 0]) / lam
        if not Ag > 0.0:
            return j, 1
        P = _pressure(Ag, A0[j, 0], beta[j, 0], A_c[j, 0], p_ext[j, 0])
        vu, ok = _velocity_closure(s, A, g[1, j, 0], g[4, j, 0], Ag, vA, P, rho, lam,
                                   params[j, 1] != 0.0)
        if not ok:
            return j, 2
        F_A[j, 0] = vA
        F_u[j, 0] = vu
    return -1, 0


@jit
def pressure_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Prescribed pressure; ``params[:, 0] = p_in``, ``params[:, 1]`` = closure (a)."""
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    n = g.shape[1]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    catheter_passthrough(g, H, orientation, catheter)
    for j in range(n):
        lam = node_speed(lams, j)
        s = orientation[j, 0]
        A = g[0, j, 0]
        P = params[j, 0]
        Ag = _area(P, A0[j, 0], beta[j, 0], A_c[j, 0], p_ext[j, 0])
        if not (Ag > 0.0 and np.sqrt(A0[j, 0]) + (P - p_ext[j, 0]) / beta[j, 0] > 0.0):
            return j, 1
        vA = g[3, j, 0] + s * lam * (Ag - A)
        vu, ok = _velocity_closure(s, A, g[1, j, 0], g[4, j, 0], Ag, vA, P, rho, lam,
                                   params[j, 1] != 0.0)
        if not ok:
            return j, 2
        F_A[j, 0] = vA
        F_u[j, 0] = vu
    return -1, 0


@jit
def _reflection_G(x, R, lam, su0, C, A_ref, beta, A_c, rho):
    """``G(x) = x phi(x) - C`` and ``G'(x)`` of the reflection condition (:class:`Reflection`)."""
    dI = riemann_integral(x, A_ref, beta, A_c, rho)
    phi = (1.0 + R) * (lam - su0) + (1.0 - R) * dI
    c = np.sqrt(beta * x / (2.0 * rho * np.sqrt(x + A_c)))
    return x * phi - C, phi + (1.0 - R) * c


@jit
def reflection_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Reflection coefficient; ``params[:, 0] = R_T``, ``[:, 1] = A(0)``, ``[:, 2] = u(0)``."""
    beta, A_c = law[1], law[2]
    n = g.shape[1]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    catheter_passthrough(g, H, orientation, catheter)
    for j in range(n):
        lam = node_speed(lams, j)
        s = orientation[j, 0]
        A = g[0, j, 0]
        Q = g[3, j, 0]
        R = params[j, 0]
        A_ref = params[j, 1]
        su0 = s * params[j, 2]
        b = beta[j, 0]
        ac = A_c[j, 0]
        C = (1.0 + R) * (lam * A - s * Q)  # (1 + R_T) (-s R^A) > 0
        if R == -1.0:
            x = A_ref  # W1 - W1(0) = W2 - W2(0): the area (pressure) is held at its t = 0 value
        elif R == 1.0:
            if not lam - su0 > 0.0:
                return j, 2
            x = C / (2.0 * (lam - su0))  # closed end: u^c = u(0)
        else:
            if not C > 0.0:
                return j, 2
            # bracket: G(0) = -C < 0, G -> +inf; unique root where phi > 0
            lo = 0.0
            hi = max(A, A_ref)
            Gh, dGh = _reflection_G(hi, R, lam, su0, C, A_ref, b, ac, rho)
            it = 0
            while not Gh > 0.0:
                lo = hi
                hi *= 2.0
                Gh, dGh = _reflection_G(hi, R, lam, su0, C, A_ref, b, ac, rho)
                it += 1
                if it > 200:
                    return j, 1
            x = min(max(A, lo), hi)
            if x == lo:
                x = 0.5 * (lo + hi)
            done = False
            for it in range(200):
                G, dG = _reflection_G(x, R, lam, su0, C, A_ref, b, ac, rho)
                if G == 0.0:
                    done = True
                    break
                if G < 0.0:
                    lo = x
                else:
                    hi = x
                dx = -G / dG if dG > 0.0 else np.inf
                if abs(dx) <= 1e-9 * x:
                    x += dx  # quadratic convergence: x is now at round-off
                    done = True
                    break
                xn = x + dx
                if not (xn > lo and xn < hi):
                    xn = 0.5 * (lo + hi)
                x = xn
            if not done:
                return j, 1
        if not x > 0.0:
            return j, 2
        vA = Q + s * lam * (x - A)
        F_A[j, 0] = vA
        F_u[j, 0] = g[4, j, 0] + s * lam * (vA / x - g[1, j, 0])  # closure (a)
    return -1, 0


@jit
def windkessel_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """``p(A^c) = P + R Q_out``.

    ``params[:, 0] = R`` (R1), ``[:, 1] = P`` (P_c or p_out), ``[:, 2]`` = closure (a).
    """
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    n = g.shape[1]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    catheter_passthrough(g, H, orientation, catheter)
    for j in range(n):
        lam = node_speed(lams, j)
        s = orientation[j, 0]
        A = g[0, j, 0]
        b = beta[j, 0]
        ac = A_c[j, 0]
        R1 = params[j, 0]
        Rout = lam * A - s * g[3, j, 0]  # -s R^A: Q_out = Rout - lam A^c
        K = b * np.sqrt(A0[j, 0]) - p_ext[j, 0] + params[j, 1] + R1 * (Rout + lam * ac)
        if not K > 0.0:
            return j, 1
        r = 2.0 * K / (b + np.sqrt(b * b + 4.0 * lam * R1 * K))
        Ag = r * r - ac
        if not Ag > 0.0:
            return j, 1
        vA = g[3, j, 0] + s * lam * (Ag - A)
        P = _pressure(Ag, A0[j, 0], b, ac, p_ext[j, 0])
        vu, ok = _velocity_closure(s, A, g[1, j, 0], g[4, j, 0], Ag, vA, P, rho, lam,
                                   params[j, 2] != 0.0)
        if not ok:
            return j, 2
        F_A[j, 0] = vA
        F_u[j, 0] = vu
    return -1, 0


@jit
def capacitor_advance(P, p_out, R2, tau, orientation, F_A, dt):
    """Windkessel capacitors ``P`` over ``dt``, in place, with the outflow ``Q = -s F_A`` frozen.

    ``P <- P_inf + (P - P_inf) exp(-dt / tau)``, ``P_inf = p_out + R2 Q``, ``tau = R2 C``
    (:meth:`Windkessel.advance`).
    """
    for j in range(P.size):
        Q = -orientation[j, 0] * F_A[j, 0]
        P_inf = p_out[j] + R2[j] * Q
        P[j] = P_inf + (P[j] - P_inf) * np.exp(-dt / tau[j])


# --------------------------------------------------------------------------- classes

class _Boundary(NodeCondition):
    """Shared bookkeeping: one end, per-node numeric parameters, signals, first-call set-up."""

    ends = (1, 1)
    #: number of columns of :meth:`kernel_params`
    _columns = 2

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._kp = np.zeros((len(self.names), self._columns))
        self._signals = SignalColumns(self._kp)  # the signal entries of _kp, once per time
        self._initialised = False

    def _closure_column(self, col):
        self._kp[:, col] = [c == "mass" for c in self.params["closure"]]

    def _signal_column(self, col, name):
        self._signals.add(col, range(len(self.names)), self.params[name])

    def kernel_params(self, t):
        # signals are functions of time only: the second-order scheme solves a batch twice
        # per stage at one time, so each time is evaluated once (SignalColumns.at)
        return self._signals.at(t)

    @property
    def fixed_params(self) -> bool:
        """No signal varies (numbers and lumped state live in the one table ``_kp``)."""
        return not self._signals and type(self).kernel_params is _Boundary.kernel_params

    def initialise(self, tr: EndTraces) -> None:
        """Take reference / lumped state from the traces of the initial state, once.

        Called with the traces of the first flux evaluation (``t = 0`` in a
        run) before those fluxes are computed, or earlier by a driver that
        has the initial traces; later calls do nothing.
        """
        if not self._initialised:
            self._initialised = True
            self._initialise(tr)

    def _initialise(self, tr: EndTraces) -> None:
        """Hook of :meth:`initialise` (default: nothing)."""

    def kernel_call(self, g, static, lam, t, out=None):
        if not self._initialised:
            self.initialise(traces_of(g, static, lam, t))
        return super().kernel_call(g, static, lam, t, out)


@register
class Inflow(_Boundary):
    r"""Prescribed volume inflow ``Q_in(t)`` into the network.

    ``Q_in > 0`` enters the network whatever the orientation of the end; in
    the vessel's coordinate the volume flux is ``s Q_in``:

    .. math::

        v_A^c = s\,Q_{in}(t), \qquad A^c = A + s\,(v_A^c - Q)/\lambda,

    and the velocity by closure (b) (default) or (a) with ``P = p(A^c)``.  The
    volume entering over a step is exactly ``dt Q_in(t)``; ``Q_in = 0`` is a
    wall.  Fails (naming the node) if ``A^c <= 0`` or closure (b) has no real
    root.

    YAML::

        inlet: {type: inflow, flow: {file: inflow.csv, period: 0.8}, closure: bernoulli}
    """

    type_name = "inflow"
    parameters = {
        "flow": Param("signal", "volume flow into the network", unit="flow"),
        "closure": _CLOSURE,
    }
    kernel = inflow_kernel
    failures = {1: "inflow ghost area is not positive (inflow too large for lambda)",
                2: "Bernoulli closure has no real ghost velocity (lambda too small)"}

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._signal_column(0, "flow")
        self._closure_column(1)


@register
class PressureInlet(_Boundary):
    r"""Prescribed pressure ``p_in(t)`` at a vessel end (inlet or outlet).

    .. math::

        A^c = A(p_{in}) = \left(\sqrt{A_0} + (p_{in} - p_{ext})/\beta\right)^2 - A_c,
        \qquad v_A^c = R^A + s\,\lambda A^c,

    velocity by closure (b) with ``P = p_in`` (default) or closure (a).
    Fails if ``A(p_in) <= 0`` or closure (b) has no real root.

    YAML (the paper's occlusion experiment)::

        inlet: {type: pressure, pressure: {expression: "8e4*sin(2*pi*t)"}}
    """

    type_name = "pressure"
    parameters = {
        "pressure": Param("signal", "pressure imposed at the vessel end", unit="pressure"),
        "closure": _CLOSURE,
    }
    kernel = pressure_kernel
    failures = {1: "prescribed pressure gives a non-positive ghost area",
                2: "Bernoulli closure has no real ghost velocity (lambda too small)"}

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._signal_column(0, "pressure")
        self._closure_column(1)


@register
class Reflection(_Boundary):
    r"""Reflection coefficient ``R_T`` (Formaggia et al. 2006): 1 closed end, 0 absorbing.

    With the characteristic variables ``W_{1,2} = u +- I(A)``,
    ``I(A) = int c(a)/a da`` (``= 4 c`` without catheter), the outgoing
    variable is ``W_1`` at a vessel end (``s = -1``) and ``W_2`` at a vessel
    start (``s = +1``: by the mirror ``x -> -x`` the roles swap).  The
    condition "incoming change = ``-R_T`` x outgoing change", relative to the
    end's state at ``t = 0`` (``A(0), u(0)``, taken at the first call), reads
    for both orientations

    .. math::

        -s\,(u^c - u(0)) = k\,\Delta I(A^c), \qquad k = \frac{1 - R_T}{1 + R_T},
        \qquad \Delta I(A) = \int_{A(0)}^{A} \frac{c(a)}{a}\,da.

    (``s = -1``: ``W2 - W2(0) = -R_T (W1 - W1(0))``; ``s = +1``:
    ``W1 - W1(0) = -R_T (W2 - W2(0))``.)  With closure (a),
    ``A^c (u^c - s lam) = R^A``, multiplied by ``-s (1 + R_T)``:

    .. math::

        G(A^c) = A^c\,\phi(A^c) - (1 + R_T)(\lambda A - s Q) = 0, \qquad
        \phi(a) = (1 + R_T)(\lambda - s u(0)) + (1 - R_T)\,\Delta I(a).

    ``phi`` increases, so ``G < 0`` where ``phi <= 0`` and ``G`` increases
    where ``phi > 0``: one root, found by Newton (``G' = phi + (1 - R_T) c``)
    safeguarded by bisection on a bracket ``[0, hi]``.  ``R_T = 1`` is explicit
    (``u^c = u(0)``, closed end at rest), ``R_T = -1`` holds the area at
    ``A(0)``.  Then ``v_A^c = R^A + s lam A^c``, ``u^c = v_A^c / A^c``,
    ``v_u^c = R^u + s lam u^c``.  Catheterised ends use ``I`` with the
    catheter area (16-point Gauss-Legendre in ``sqrt(a)``, see
    :func:`riemann_integral`).  For a linear pulse the pressure reflection
    coefficient is ``R_T``.

    YAML::

        outlet: {type: reflection, coefficient: 0.8}
    """

    type_name = "reflection"
    parameters = {
        "coefficient": Param("number", "reflection coefficient R_T (1: closed end, "
                             "0: absorbing, -1: pressure held)", minimum=-1, maximum=1),
    }
    kernel = reflection_kernel
    failures = {1: "reflection condition: Newton iteration did not converge",
                2: "reflection condition: no positive ghost area (lambda too small)"}
    _columns = 3

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._kp[:, 0] = self.params["coefficient"]

    def _initialise(self, tr):
        """Store the reference state ``A(0), u(0)`` of every outlet from the first traces."""
        self._kp[:, 1] = tr.A[:, 0]
        self._kp[:, 2] = tr.u[:, 0]


@register
class Windkessel(_Boundary):
    r"""Three-element Windkessel ``R1 - (C || R2) - p_out`` at a vessel end.

    With the outflow ``Q = -s v_A^c = -s R^A - lam A^c`` (out of the network
    for either orientation) the conditions are ``p(A^c) = P_c + R1 Q`` and
    ``C dP_c/dt = Q - (P_c - p_out)/R2``.  With ``r = sqrt(A^c + A_c)`` the
    first is ``lam R1 r^2 + beta r - K = 0``,

    .. math::

        K = \beta\sqrt{A_0} - p_{ext} + P_c + R_1(-s R^A) + R_1 \lambda A_c, \qquad
        r = \frac{2K}{\beta + \sqrt{\beta^2 + 4\lambda R_1 K}}

    (the positive root without cancellation; ``-s R^A = lam A - s Q``), then
    ``v_A^c = R^A + s lam A^c`` and the velocity by closure (b) (default) or
    (a).  After each step the capacitor is advanced exactly with ``Q``
    frozen: ``P_c <- P_inf + (P_c - P_inf) exp(-dt/(R2 C))``,
    ``P_inf = p_out + R2 Q``; so the steady state under a constant inflow
    ``Q0`` is ``P_c = p_out + Q0 R2``, ``p = P_c + Q0 R1``.

    ``P_c`` is node state ``"pressure"`` (saved as ``NODE.pressure``).  It
    starts at ``initial_pressure`` or, if that is not given, at the pressure
    of the attached vessel end at ``t = 0``, taken by :meth:`initialise` at
    the first flux evaluation.  (The run saves its ``t = 0`` snapshot before
    that evaluation, so without ``initial_pressure`` the saved ``P_c(0)`` is
    0; all later values are right.)

    YAML::

        outlet: {type: windkessel, R1: 500.0, C: 1.0e-4, R2: 1.0e+4, p_out: 0.0}
    """

    type_name = "windkessel"
    parameters = {
        "R1": Param("number", "proximal (characteristic) resistance", unit="pressure*time/volume",
                    **_POSITIVE),
        "C": Param("number", "compliance", unit="volume/pressure", **_POSITIVE),
        "R2": Param("number", "peripheral resistance", unit="pressure*time/volume", **_POSITIVE),
        "p_out": Param("number", "venous (outflow) pressure", unit="pressure", default=0.0),
        "initial_pressure": Param("number", "initial capacitor pressure (default: the pressure "
                                  "of the vessel end at t = 0)", unit="pressure", default=None),
        "closure": _CLOSURE,
    }
    state_names = ("pressure",)
    kernel = windkessel_kernel
    failures = {1: "Windkessel: no positive ghost area",
                2: "Bernoulli closure has no real ghost velocity (lambda too small)"}
    _columns = 3

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._kp[:, 0] = self.params["R1"]
        self._closure_column(2)
        # the capacitor pressures are the kernel's column P (a view): kernel_params copies nothing
        self.state["pressure"] = self._kp[:, 1]
        self._R2 = np.array(self.params["R2"], dtype=float)
        self._tau = self._R2 * np.array(self.params["C"], dtype=float)
        self._p_out = np.array(self.params["p_out"], dtype=float)
        self._given = np.array([p is not None for p in self.params["initial_pressure"]])
        self.state["pressure"][:] = [0.0 if p is None else p
                                     for p in self.params["initial_pressure"]]

    def __setstate__(self, state):
        # a pickled view comes back as an array of its own: make it the kernel column again
        self.__dict__.update(state)
        self._kp[:, 1] = self.state["pressure"]
        self.state["pressure"] = self._kp[:, 1]

    def _initialise(self, tr):
        """Start ``P_c`` at the end's initial pressure where ``initial_pressure`` is not given."""
        P = self.state["pressure"]
        P[~self._given] = tr.p[~self._given, 0]

    def advance(self, tr, F_A, dt):
        """Exact capacitor update over ``dt`` with the step's outflow ``Q = -s F_A`` frozen."""
        capacitor_advance(self.state["pressure"], self._p_out, self._R2, self._tau,
                          tr.orientation, F_A, dt)


@register
class Resistance(_Boundary):
    r"""Pure resistance ``p(A^c) = p_out + R Q`` (the Windkessel with ``C = 0``).

    ``Q = -s v_A^c`` is the outflow; ``A^c`` in closed form as for
    :class:`Windkessel` with ``R1 = R``, ``P_c = p_out``; velocity by closure
    (b) (default) or (a).

    YAML::

        outlet: {type: resistance, R: 1.0e+4, p_out: 0.0}
    """

    type_name = "resistance"
    parameters = {
        "R": Param("number", "resistance", unit="pressure*time/volume", **_POSITIVE),
        "p_out": Param("number", "outflow pressure", unit="pressure", default=0.0),
        "closure": _CLOSURE,
    }
    kernel = windkessel_kernel
    failures = {1: "resistance: no positive ghost area",
                2: "Bernoulli closure has no real ghost velocity (lambda too small)"}
    _columns = 3

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        self._kp[:, 0] = self.params["R"]
        self._kp[:, 1] = self.params["p_out"]
        self._closure_column(2)

