r"""The catheter tip: the paper's Riemann solver (Section 3.2 and Appendix A).

The tip joins a catheterised vessel (net area ``A``, velocity ``u``, catheter
velocity ``w``, catheter area ``A_c``) and a free vessel.  In the paper's frame
the catheterised segment lies on ``x < 0`` and the free one on ``x > 0``; the
coupling data satisfy

* (9a) ``A_R + A_c = A_L`` -- continuous gross area, hence continuous pressure;
* (9b) ``A_R u_R + A_c w_R = A_L u_L`` -- continuous mean velocity;
* (11a) ``v_R^A + A_c w_R = v_L^A`` and (11b) ``v_R^u + (u_L^2 - u_R^2)/2 = v_L^u``;
* the half-Riemann lines (13) through the traces, and ``w_R = -|w^-|`` (15).

Areas follow in closed form (14); the velocity parameter ``sigma_u^+`` is the
root of minimal modulus of the quadratic (23), computed without cancellation as
``q = -(b + sign(b) sqrt(b^2 - 4 a c)) / 2``, ``sigma_u^+ = c / q`` (exact as
``A_c -> 0``, where ``a -> 0``; docs/theory/catheter-tip.md).  A negative discriminant raises
:class:`~vesselnet.errors.SimulationError`.

The interface fluxes are the ghost relaxation variables (the central flux
between a trace and a ghost on its line equals the ghost's ``v``): ``(v_R^A,
v_R^u)`` for the catheterised vessel and ``(v_L^A, v_L^u)`` for the free one,
so the tip removes exactly ``-A_c w_R`` of volume per unit time.  Either vessel
may have either orientation; ends are mirrored into the paper's frame
(``x -> -x``: ``u, v_A, w`` change sign, ``A, v_u`` and the Burgers flux do not).

Suction devices (:class:`CatheterTip`, ``docs/suction.md``) replace (15) by a
given ``w_R``: a prescribed velocity, or ``w_R = -Q_c / A_c`` for a drawn flow
``Q_c`` (a flow signal, or the lumen flow of a pump, :mod:`vesselnet.nodes.lumen`).

YAML::

    tip: {type: catheter-tip}                      # the paper's w_R = -|w^-|
    tip: {type: catheter-tip, velocity: -5000.0}   # a prescribed catheter velocity w_R(t)
    tip: {type: catheter-tip, flow: 4.0}           # a syringe drawing Q_c(t)
    tip: {type: catheter-tip, pump_pressure: -8.68e+5, lumen_radius: 0.0864, lumen_length: 132.0}
"""

from __future__ import annotations

import numpy as np

from ..errors import SimulationError
from ..kernels import jit, node_speed
from ..model import pressure
from ..params import Param
from ..signals import Constant
from .base import EndInfo, NodeCondition, register
from .columns import SignalColumns
from .lumen import BLASIUS, LAMINAR, blasius_constants, lumen_step

__all__ = ["CatheterTip", "tip_coupling", "tip_coupling_w", "initial_catheter_velocity",
           "suction_device", "describe_suction"]

_pressure = jit(pressure)


@jit
def tip_coupling(A_m, u_m, vA_m, vu_m, w_m, A_p, u_p, vA_p, vu_p, A_c, lam):
    """Coupling data of the tip Riemann solver (12) in the paper's frame, ``w_R = -|w^-|`` (15).

    Works on floats and on arrays (element-wise).  :func:`tip_coupling_w`
    with ``w_R = -|w_m|``.

    Parameters
    ----------
    A_m, u_m, vA_m, vu_m, w_m : float or ndarray
        Traces left of the tip (catheterised segment): net area [length^2],
        velocity [length/time], relaxation variables ``v^A`` [length^3/time]
        and ``v^u`` [length^2/time^2], catheter velocity [length/time].
    A_p, u_p, vA_p, vu_p : float or ndarray
        Traces right of the tip (free segment).
    A_c : float or ndarray
        Catheter area [length^2].
    lam : float
        Relaxation speed [length/time].

    Returns
    -------
    tuple
        ``(A_R, u_R, vA_R, vu_R, w_R, A_L, u_L, vA_L, vu_L, disc)``, ``disc``
        being the discriminant of (23) (negative where the solver fails).
    """
    return tip_coupling_w(A_m, u_m, vA_m, vu_m, -np.abs(w_m), A_p, u_p, vA_p, vu_p, A_c, lam)


@jit
def tip_coupling_w(A_m, u_m, vA_m, vu_m, w_R, A_p, u_p, vA_p, vu_p, A_c, lam):
    """Coupling data of the tip Riemann solver with a given catheter velocity ``w_R`` at the tip.

    As :func:`tip_coupling`, with ``w_R`` [length/time] (the paper's
    ``-|w^-|``, or a suction device's value) in place of the trace ``w_m``.
    """
    # (14): areas from (9a), (11a) and the lines (13)
    A_R = 0.5 * (A_m + A_p - A_c) + (vA_m - vA_p + A_c * w_R) / (2.0 * lam)
    A_L = A_R + A_c
    vA_R = 0.5 * (vA_m + vA_p - A_c * w_R) + 0.5 * lam * (A_m - A_p + A_c)
    vA_L = vA_R + A_c * w_R
    # (21)-(23): velocities from (9b) and (11b)
    s0 = A_R * u_m + A_c * w_R - A_L * u_p
    s1 = vu_m + 0.5 * (u_p * u_p - u_m * u_m) - vu_p
    r = A_L / A_R
    a = 0.5 * (r * r - 1.0)
    b = lam * (1.0 + r) + u_m * r - u_p - s0 * A_L / (A_R * A_R)
    c = (s0 / (2.0 * A_R) - lam - u_m) * s0 / A_R - s1
    disc = b * b - 4.0 * a * c
    # root of minimal modulus without cancellation (docs/theory/catheter-tip.md): q = -(b + sign(b) sqrt(disc)) / 2
    q = -0.5 * (b + np.copysign(np.sqrt(np.maximum(disc, 0.0)), b))
    sigma_p = c / q
    sigma_m = s0 / A_R - r * sigma_p
    return (A_R, u_m - sigma_m, vA_R, vu_m + lam * sigma_m, w_R,
            A_L, u_p + sigma_p, vA_L, vu_p + lam * sigma_p, disc)


#: ``params`` columns of :func:`tip_kernel`: the suction mode, the prescribed ``w_R``, the
#: drawn flow ``Q_c`` and (written by the kernel) the coupling pressure at the tip.
MODE, W_R, Q_C, P_TIP = 0, 1, 2, 3
#: suction modes: the paper's ``w_R = -|w^-|``, a prescribed ``w_R``, a drawn flow ``Q_c``
PAPER, VELOCITY, FLOW = 0, 1, 2


@jit
def tip_kernel(g, law, orientation, catheter, params, rho, lams, out):
    """Batched tip fluxes; end 0 catheterised, end 1 free; mirrors ends into the paper's frame.

    ``params[j]``: ``MODE`` (``PAPER``, ``VELOCITY``: ``w_R = params[j, W_R]``, ``FLOW``:
    ``w_R = -params[j, Q_C] / A_c``); the kernel writes the coupling pressure at the tip
    into ``params[j, P_TIP]`` where the table has that column.
    """
    A0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    n = g.shape[1]
    F_A = out[0]
    F_u = out[1]
    H = out[2]
    H[:] = 0.0
    with_p = params.shape[1] > P_TIP
    for j in range(n):
        lam = node_speed(lams, j)
        sm = -orientation[j, 0]  # +1 if the catheterised vessel ends at the tip
        sp = orientation[j, 1]   # +1 if the free vessel starts at the tip
        w_m = sm * g[2, j, 0]
        mode = params[j, MODE] if params.shape[1] > 0 else 0.0
        if mode == VELOCITY:
            w_R = params[j, W_R]
        elif mode == FLOW:
            if not A_c[j, 0] > 0.0:
                return j, 3
            w_R = -params[j, Q_C] / A_c[j, 0]
        else:
            w_R = -np.abs(w_m)
        A_R, u_R, vA_R, vu_R, w_R, A_L, u_L, vA_L, vu_L, disc = tip_coupling_w(
            g[0, j, 0], sm * g[1, j, 0], sm * g[3, j, 0], g[4, j, 0], w_R,
            g[0, j, 1], sp * g[1, j, 1], sp * g[3, j, 1], g[4, j, 1], A_c[j, 0], lam)
        if not disc >= 0.0:
            return j, 1
        if not (A_R > 0.0 and A_L > 0.0):
            return j, 2
        F_A[j, 0] = sm * vA_R
        F_u[j, 0] = vu_R
        F_A[j, 1] = sp * vA_L
        F_u[j, 1] = vu_L
        # central Burgers flux between the trace w^- and the ghost w_R
        H[j, 0] = 0.25 * (w_m * w_m + w_R * w_R) - 0.5 * lam * (w_R - w_m)
        if with_p:
            params[j, P_TIP] = _pressure(A_L, A0[j, 1], beta[j, 1], A_c[j, 1], p_ext[j, 1])
    return -1, 0


@jit
def suction_advance(V, Q, kind, orientation, F_A, dt, kp, pumps, dp, final, lumen, law, c_b):
    """One step of the suction state of a batch, in place (:meth:`CatheterTip.advance`).

    ``V`` (aspirated volume) gains ``dt`` times the removed flow, the sum of
    the two ends' outflows ``-s F_A``; ``Q = `` that flow where ``kind == 1``
    (``velocity``, ``flow``).  Pump ``m`` (node ``pumps[m]``) enters with
    ``dp[m] = -p_pump`` and advances its lumen with the driving pressure
    ``p_tip + dp[m]`` (``p_tip`` from ``kp``), or, in the closing stage
    (``final``), with the mean of that and the predictor's, which ``dp`` holds
    on return otherwise.  ``lumen`` rows: inertance, ``R_lam``, ``R_t``, ``k``.
    """
    for j in range(V.size):
        if kind[j] == 0:
            continue
        drawn = -(orientation[j, 0] * F_A[j, 0] + orientation[j, 1] * F_A[j, 1])
        V[j] += dt * drawn
        if kind[j] == 1:
            Q[j] = drawn
    for m in range(pumps.size):
        i = pumps[m]
        d = kp[i, P_TIP] + dp[m, 0]
        if final:
            d = 0.5 * (dp[m, 1] + d)
        else:
            dp[m, 1] = d
        Q[i] = lumen_step(Q[i], d, dt, lumen[0, m], lumen[1, m], lumen[2, m], lumen[3, m],
                          law[m], c_b[m])


@jit
def _pump_flows(kp, Q, pumps):
    """The pumps' lumen flows ``Q`` into the ``Q_C`` column of the kernel's parameters ``kp``."""
    for i in pumps:
        kp[i, Q_C] = Q[i]


_SIGNAL = dict(default=None)
_LENGTH = dict(unit="length", default=None, minimum=0, exclusive_minimum=True)
#: parameters of the pump's lumen (allowed only with ``pump_pressure``) and their values when
#: not given
_PUMP_DEFAULTS = {"lumen_radius": None, "lumen_length": None, "tubing_resistance": 0.0,
                  "entrance_loss": 0.0, "lumen_friction": "laminar"}
_DEVICES = ("velocity", "flow", "pump_pressure")


def suction_device(params) -> str | None:
    """Which suction parameter of one node's ``params`` is given (``None``: the paper's rule)."""
    given = [k for k in _DEVICES if params.get(k) is not None]
    return given[0] if given else None


def initial_catheter_velocity(params, catheter_area: float) -> float | None:
    """The catheter velocity at ``t = 0`` that a tip's suction implies, or ``None``.

    ``velocity``: ``velocity(0)``; ``flow``: ``-flow(0) / A_c``; pump: 0 (the
    lumen starts at rest, ``Q_c(0) = 0``); no suction parameter: ``None`` (keep
    the catheter's own ``velocity``).  ``A_c`` is the catheter area in the
    vessel [length^2]: the tip removes ``-A_c w_R`` per unit time, so
    ``w_R = -Q_c / A_c`` removes exactly ``Q_c``.
    """
    device = suction_device(params)
    if device == "velocity":
        return float(params["velocity"](0.0))
    if device == "flow":
        return -float(params["flow"](0.0)) / catheter_area
    if device == "pump_pressure":
        return 0.0
    return None


def describe_suction(params, units: str, rho: float, mu: float) -> str | None:
    """One line on a tip's suction device for ``vesselnet check`` (``None``: the paper's rule).

    For a pump it gives the lumen and its steady flow and time constant at 0
    gauge tip pressure (:func:`~vesselnet.nodes.lumen.steady_flow`).
    """
    from ..units import label
    from .lumen import steady_flow, time_constant

    device = suction_device(params)
    if device is None:
        return None
    sig = params[device]
    what = sig.describe() if hasattr(sig, "describe") else str(sig)
    if device == "velocity":
        return f"catheter velocity w_R = {what} [{label('velocity', units)}]"
    if device == "flow":
        return f"drawn flow Q_c = {what} [{label('flow', units)}]"
    lumen = {k: (_PUMP_DEFAULTS[k] if params.get(k) is None else params[k])
             for k in _PUMP_DEFAULTS}
    r, L = lumen["lumen_radius"], lumen["lumen_length"]
    text = (f"pump at {what} [{label('pressure', units)}] through a lumen of radius {r:g} and "
            f"length {L:g} [{label('length', units)}] ({lumen['lumen_friction']}, K "
            f"{lumen['entrance_loss']:g}, tubing {lumen['tubing_resistance']:g})")
    if isinstance(sig, Constant) and sig.value != 0.0:
        Q = steady_flow(-sig.value, r, L, rho, mu, tubing_resistance=lumen["tubing_resistance"],
                        entrance_loss=lumen["entrance_loss"], friction=lumen["lumen_friction"])
        text += f": steady {Q:.4g} [{label('flow', units)}] at 0 tip pressure"
        if mu > 0:
            text += f", tau {time_constant(r, rho, mu):.3g} [{label('time', units)}]"
    return text


@register
class CatheterTip(NodeCondition):
    """Tip of an aspiration catheter between a catheterised and a free vessel.

    End 0 is the catheterised vessel, end 1 the free vessel (see
    :meth:`arrange_ends`).  A catheter of radius 0 gives the plain central
    (Lax-Friedrichs) flux between the two traces.

    Suction: at most one of

    * ``velocity`` -- the catheter velocity at the tip, ``w_R = velocity(t)``
      [length/time], in the paper's frame (negative: into the catheter, away
      from the tip), in place of the paper's ``-|w^-|``; a constant gives the
      paper's suction experiments;
    * ``flow`` -- a volumetric pump or syringe drawing ``Q_c(t)`` [flow] out of
      the blood (positive: out);
    * ``pump_pressure`` -- a pump at the gauge pressure ``p_pump(t)`` behind the
      lumen (``lumen_radius``, ``lumen_length``, optional ``tubing_resistance``,
      ``entrance_loss``, ``lumen_friction``), a lumped line whose flow ``Q_c``
      is node state (:mod:`vesselnet.nodes.lumen`), driven by the coupling
      pressure at the tip.

    With ``flow`` and the pump, ``w_R = -Q_c / A_c`` (``A_c`` the catheter area
    in the vessel), so that the tip removes exactly ``Q_c``.  Without a suction
    parameter: the paper's ``w_R = -|w^-|``.  A tip with suction has the node
    state ``Q_c`` (the drawn flow: the lumen's flow for a pump, the flow the
    last step removed otherwise) and ``aspirated_volume`` (the volume removed
    so far, as the scheme applied it).
    """

    type_name = "catheter-tip"
    ends = (2, 2)
    parameters = {
        "velocity": Param("signal", "catheter velocity w_R at the tip, in place of the paper's "
                          "-|w^-| (negative: suction into the catheter)", unit="velocity",
                          **_SIGNAL),
        "flow": Param("signal", "flow drawn out of the blood by a pump or syringe (positive: "
                      "out)", unit="flow", **_SIGNAL),
        "pump_pressure": Param("signal", "gauge pressure of a pump behind the catheter's lumen "
                               "(negative: vacuum)", unit="pressure", **_SIGNAL),
        "lumen_radius": Param("number", "inner radius of the catheter (with pump_pressure)",
                              **_LENGTH),
        "lumen_length": Param("number", "length of the catheter's lumen (with pump_pressure)",
                              **_LENGTH),
        "tubing_resistance": Param("number", "resistance of tubing and connectors between "
                                   "catheter and pump (with pump_pressure; default 0)",
                                   unit="pressure*time/volume", default=None, minimum=0),
        "entrance_loss": Param("number", "entrance and kinetic loss coefficient K of the lumen "
                               "(with pump_pressure; default 0; 1.25: laminar entrance)",
                               default=None, minimum=0),
        "lumen_friction": Param("choice", "friction law of the lumen (with pump_pressure; "
                                "default laminar)", default=None,
                                choices=("laminar", "blasius")),
    }
    kernel = tip_kernel
    failures = {1: "no real root of the tip quadratic (23): negative discriminant",
                2: "tip coupling area is not positive",
                3: "flow or pump suction needs a catheter of positive radius"}
    #: the message of a failure of a tip with suction where its vessel empties
    COLLAPSE = "vessel collapsed under suction"

    @classmethod
    def check_params(cls, params):
        """One node's suction parameters: one device at most; the lumen only with the pump."""
        problems = []
        given = [k for k in _DEVICES if params.get(k) is not None]
        for k in given[1:]:
            problems.append((k, f"the suction devices {', '.join(given)} are given together",
                             "at most one of velocity, flow, pump_pressure"))
        pump = "pump_pressure" in given
        for k in _PUMP_DEFAULTS:
            if not pump and params.get(k) is not None:
                problems.append((k, f"{k!r} belongs to the pump and needs 'pump_pressure'",
                                 "pump_pressure with lumen_radius, lumen_length and optional "
                                 "tubing_resistance, entrance_loss, lumen_friction"))
        if pump:
            for k in ("lumen_radius", "lumen_length"):
                if params.get(k) is None:
                    problems.append((k, f"missing {k!r}: the pump needs it",
                                     "a number > 0 [length]"))
        return problems

    def __init__(self, names, params, ends):
        super().__init__(names, params, ends)
        n = len(self.names)
        for i in range(n):
            problems = self.check_params({k: v[i] for k, v in self.params.items()})
            if problems:
                raise ValueError(f"catheter-tip {self.names[i]!r}: "
                                 + "; ".join(f"{k}: {m}" for k, m, _ in problems))
        none = [None] * n
        self.device = [suction_device({k: v[i] for k, v in self.params.items()})
                       for i in range(n)]
        self._kp = np.zeros((n, 4))
        self._signals = SignalColumns(self._kp)  # the signal entries of _kp, once per time
        self._set_signal(VELOCITY, W_R, self.params.get("velocity", none))
        self._set_signal(FLOW, Q_C, self.params.get("flow", none))
        self._pump = np.array([i for i, d in enumerate(self.device) if d == "pump_pressure"],
                              dtype=np.int64)
        self._kp[self._pump, MODE] = FLOW
        self._suction = np.array([d is not None for d in self.device])
        # 0: no suction, 1: Q_c is the flow the step removed, 2: Q_c is a pump's lumen flow
        self._kind = np.array([0 if d is None else 2 if d == "pump_pressure" else 1
                               for d in self.device], dtype=np.int64)
        if self._suction.any():
            self.state_names = ("Q_c", "aspirated_volume")
            self.state = {k: np.zeros(n) for k in self.state_names}
        self._p_pump = [self.params["pump_pressure"][i] for i in self._pump]
        self._pump_constant = all(isinstance(sg, Constant) for sg in self._p_pump)
        # per pump: -p_pump, and the driving pressure of the predictor stage
        self._dp = np.zeros((len(self._pump), 2))
        if self._pump_constant:
            self._dp[:, 0] = [-sg.value for sg in self._p_pump]
        self._any = bool(self._suction.any())
        # lumen coefficients (rows inertance, R_lam, R_t, k), friction laws, Blasius constants;
        # from attach()
        self._lumen = None if self._pump.size else (np.zeros((4, 0)), np.zeros(0, np.int64),
                                                    np.zeros((0, 2)))

    def _set_signal(self, mode, col, sigs):
        """Nodes with a given signal get ``mode``; constants are written once, others each step."""
        idx = [i for i, sg in enumerate(sigs) if sg is not None]
        if not idx:
            return
        self._kp[idx, MODE] = mode
        self._signals.add(col, idx, [sigs[i] for i in idx])

    def attach(self, layout, cell):
        """Take the blood's viscosity and the catheter areas; start ``Q_c`` at ``t = 0``."""
        super().attach(layout, cell)
        rho, mu = layout.rho, layout.network.blood.viscosity
        A_c = layout.A_c[np.asarray(cell)[:, 0]]
        if self._suction.any():
            for i, d in enumerate(self.device):
                if d == "velocity":
                    self.state["Q_c"][i] = -A_c[i] * float(self.params[d][i](0.0))
                elif d == "flow":
                    self.state["Q_c"][i] = float(self.params[d][i](0.0))
        if self._pump.size:
            r = np.array([self.params["lumen_radius"][i] for i in self._pump], dtype=float)
            L = np.array([self.params["lumen_length"][i] for i in self._pump], dtype=float)

            def value(key, i):
                v = self.params[key][i]
                return _PUMP_DEFAULTS[key] if v is None else v

            A_l = np.pi * r * r
            self._lumen = (
                np.array([rho * L / A_l, 8.0 * mu * L / (np.pi * r ** 4),
                          [value("tubing_resistance", i) for i in self._pump],
                          np.array([1.0 + value("entrance_loss", i) for i in self._pump])
                          * rho / (2.0 * A_l * A_l)], dtype=float),
                np.array([BLASIUS if value("lumen_friction", i) == "blasius" else LAMINAR
                          for i in self._pump], dtype=np.int64),
                np.array([blasius_constants(ri, rho, mu) * (1.0, Li)
                          for ri, Li in zip(r, L)]).reshape(-1, 2),
            )

    def kernel_params(self, t):
        # signals are functions of time only: evaluate each time once (the second-order
        # scheme solves a batch twice per stage at one time)
        self._signals.at(t)
        if self._pump.size:
            _pump_flows(self._kp, self.state["Q_c"], self._pump)
        return self._kp

    @property
    def fixed_params(self) -> bool:
        """No signal varies and no pump sets its flow: ``kernel_params`` only returns ``_kp``."""
        return (not self._signals and not self._pump.size
                and type(self).kernel_params is CatheterTip.kernel_params)

    def advance(self, tr, F_A, dt):
        """The volume the step removed; the pump's lumen flow over ``dt``.

        The removed flow is the sum of the outflows ``-s F_A`` of the two ends,
        i.e. what the vessel update applied (the mean of the stages at second
        order).  The lumen sees the coupling pressure of the last flux
        evaluation, frozen; in the closing advance of a two-stage step
        (:attr:`final_stage`) the mean of the two stages' driving pressures.
        """
        if not self._any:
            return
        if self._pump.size:
            if self._lumen is None:
                raise RuntimeError("catheter-tip: attach() was not called (the Layout calls it)")
            if not self._pump_constant:
                self._dp[:, 0] = [-sg(tr.t) for sg in self._p_pump]
        suction_advance(self.state["aspirated_volume"], self.state["Q_c"], self._kind,
                        tr.orientation, F_A, dt, self._kp, self._pump, self._dp, self.final_stage,
                        *self._lumen)

    def fail(self, mask, message, tr):
        """A tip with suction whose coupling area vanishes: the catheterised vessel collapsed."""
        i = int(np.flatnonzero(np.asarray(mask))[0])
        if self.device[i] is not None and message in (self.failures[1], self.failures[2]):
            end = self.end_info[i][0]
            cell = None if self.end_cells is None else self.end_cells[i][0]
            raise SimulationError(
                f"{self.COLLAPSE} at the tip {self.names[i]!r} ({message}; A={tr.A[i, 0]:.6g}"
                f" u={tr.u[i, 0]:.6g} w={tr.w[i, 0]:.6g}, lambda={tr.node_lam(i):.6g})",
                where=f"vessel {end.vessel}", cell=cell, time=tr.t)
        super().fail(mask, message, tr)

    @classmethod
    def describe(cls, node, network):
        text = describe_suction(node.params, network.units, network.blood.density,
                                network.blood.viscosity)
        return f"suction at {node.name}: {text}" if text else None

    @classmethod
    def check_network(cls, node, network):
        """Flow and pump suction need a catheter area; a lumen fits inside its catheter."""
        device = suction_device(node.params)
        cath = [network.vessel(e.vessel).catheter for e in node.ends
                if network.vessel(e.vessel).catheter]
        if device not in ("flow", "pump_pressure") or not cath:
            return []
        rc = cath[0].radius
        if rc <= 0.0:
            return [(device, f"{device} suction draws through the catheter, whose radius is 0",
                     "a catheter radius > 0 in the catheterised vessel")]
        r_l = node.params.get("lumen_radius")
        if r_l is not None and r_l > rc:
            return [("lumen_radius", f"the lumen (radius {r_l:g}) is wider than the catheter "
                     f"(outer radius {rc:g})", f"a lumen radius <= {rc:g} [length]")]
        return []

    @classmethod
    def arrange_ends(cls, ends: list[EndInfo]) -> list[EndInfo]:
        return sorted(ends, key=lambda e: not e.catheter)

    @classmethod
    def check_ends(cls, ends: list[EndInfo]) -> list[str]:
        n_cath = sum(e.catheter for e in ends)
        if n_cath != 1:
            names = ", ".join(e.vessel for e in ends)
            return [f"a catheter tip joins exactly one catheterised and one free vessel; "
                    f"{n_cath} of {names} carry a catheter"]
        return []
