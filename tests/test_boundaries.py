"""Tests of the boundary conditions: inflow, pressure, reflection, windkessel, resistance.

Conditions are checked to round-off on random traces at both orientations
(with and without catheter), then in runs: exact inflow volume, the
Windkessel's steady state and volume balance, and bad input.
"""

from pathlib import Path

import numpy as np
import pytest
from scipy.special import hyp2f1

import vesselnet
from vesselnet import model
from vesselnet.errors import ConfigError, SimulationError
from vesselnet.layout import Layout
from vesselnet.nodes import EndInfo, node_types
from vesselnet.nodes.base import EndTraces
from vesselnet.nodes.boundaries import (Inflow, PressureInlet, Reflection, Resistance, Windkessel,
                                        riemann_integral)
from vesselnet.signals import Constant, parse_signal
from vesselnet.simulation import make_scheme

ROUND = 1e-13  # relative round-off tolerance of the closed-form conditions
ROOT = Path(__file__).resolve().parent.parent


# --------------------------------------------------------------------------- helpers

def random_traces(rng, n, s, catheter=False, rho=1.06):
    """Random admissible traces of ``n`` one-end nodes with orientation ``s`` (CGS magnitudes)."""
    shape = (n, 1)
    A0 = rng.uniform(0.3, 1.0, shape)
    beta = rng.uniform(1e5, 6e5, shape)
    A_c = rng.uniform(0.01, 0.1, shape) if catheter else np.zeros(shape)
    p_ext = rng.uniform(-1e3, 1e3, shape)
    p = p_ext + rng.uniform(-2e4, 3e4, shape)
    A = model.area_from_pressure(p, A0, beta, A_c, p_ext)
    u = rng.uniform(-150, 150, shape)
    w = rng.uniform(-500, 500, shape) if catheter else np.zeros(shape)
    lam = 1.3 * float((np.abs(u) + model.wave_speed(A, beta, A_c, rho)).max())
    return EndTraces(A=A, u=u, w=w, v_A=A * u, v_u=0.5 * u * u + p / rho, p=p, A0=A0, beta=beta,
                     A_c=A_c, p_ext=p_ext, orientation=np.full(shape, s, dtype=np.int64),
                     catheter=np.full(shape, catheter), rho=rho, lam=lam, t=0.25)


def make(cls, n, s, catheter=False, **params):
    """A condition of ``n`` nodes; ``params`` are lists (or scalars repeated)."""
    names = [f"b{i}" for i in range(n)]
    full = {}
    for key, p in cls.parameters.items():
        value = params.get(key, p.default)
        full[key] = list(value) if isinstance(value, (list, np.ndarray)) else [value] * n
    ends = [[EndInfo("v", s, catheter)] for _ in range(n)]
    return cls(names, full, ends)


def ghost_of(tr, F_A, F_u):
    """Ghost state on the half-Riemann lines that the fluxes imply."""
    s = tr.orientation
    return tr.A + s * (F_A - tr.v_A) / tr.lam, tr.u + s * (F_u - tr.v_u) / tr.lam


def check_closure(tr, closure, Ag, ug, F_A, F_u):
    P = model.pressure(Ag, tr.A0, tr.beta, tr.A_c, tr.p_ext)
    if closure == "mass":
        np.testing.assert_allclose(F_A, Ag * ug, rtol=0, atol=ROUND * np.abs(tr.A * tr.lam).max())
    else:
        np.testing.assert_allclose(F_u, 0.5 * ug * ug + P / tr.rho, rtol=ROUND * 10,
                                   atol=ROUND * tr.lam ** 2)


def riemann_reference(A, A_ref, beta, A_c, rho):
    """int_{A_ref}^{A} c/a da independently: closed form, or hypergeometric with a catheter."""
    K = np.sqrt(beta / (2 * rho))

    def I(a):
        if np.all(A_c == 0):
            return 4 * K * a ** 0.25
        return 2 * K * np.sqrt(a) * A_c ** -0.25 * hyp2f1(0.25, 0.5, 1.5, -a / A_c)

    return I(A) - I(A_ref)


def cgs_tube(name="a", src="in", dst="out", cells=50, length=10.0, initial=None):
    v = {"name": name, "from": src, "to": dst, "length": length, "radius": 0.5,
         "wall": {"young_modulus": 3e6, "thickness": 0.05}, "cells": cells}
    if initial:
        v["initial"] = initial
    return v


def network(vessels, nodes, **extra):
    return vesselnet.load_network({"name": "t", "units": "cgs", "blood": {"density": 1.06},
                                   "vessels": vessels, "nodes": nodes, **extra})


def volume(lay, U):
    return float((U[0] * lay.dx).sum())


# --------------------------------------------------------------------------- registry

def test_types_are_registered():
    types = node_types()
    for name, cls in [("inflow", Inflow), ("pressure", PressureInlet), ("reflection", Reflection),
                      ("windkessel", Windkessel), ("resistance", Resistance)]:
        assert types[name] is cls
        assert cls.ends == (1, 1)
        assert "YAML" in cls.__doc__


# --------------------------------------------------------------------------- conditions on traces

ORIENT = [pytest.param(1, id="start"), pytest.param(-1, id="end")]
CATH = [pytest.param(False, id="free"), pytest.param(True, id="catheter")]
CLOSURE = ["bernoulli", "mass"]


@pytest.mark.parametrize("s", ORIENT)
@pytest.mark.parametrize("catheter", CATH)
@pytest.mark.parametrize("closure", CLOSURE)
def test_inflow_conditions(s, catheter, closure):
    rng = np.random.default_rng(1)
    tr = random_traces(rng, 40, s, catheter)
    Q = rng.uniform(-30, 30, 40)
    cond = make(Inflow, 40, s, catheter, flow=[Constant(q) for q in Q], closure=closure)
    F_A, F_u, H = cond.fluxes(tr)
    np.testing.assert_array_equal(F_A[:, 0], s * Q)  # exactly the prescribed flow, into the net
    Ag, ug = ghost_of(tr, F_A, F_u)
    check_closure(tr, closure, Ag, ug, F_A, F_u)
    np.testing.assert_array_equal(H, 0.5 * tr.w ** 2)


@pytest.mark.parametrize("s", ORIENT)
@pytest.mark.parametrize("catheter", CATH)
@pytest.mark.parametrize("closure", CLOSURE)
def test_pressure_conditions(s, catheter, closure):
    rng = np.random.default_rng(2)
    tr = random_traces(rng, 40, s, catheter)
    P = tr.p_ext[:, 0] + rng.uniform(-1e4, 2e4, 40)
    cond = make(PressureInlet, 40, s, catheter, pressure=[Constant(x) for x in P], closure=closure)
    F_A, F_u, _ = cond.fluxes(tr)
    Ag, ug = ghost_of(tr, F_A, F_u)
    np.testing.assert_allclose(model.pressure(Ag, tr.A0, tr.beta, tr.A_c, tr.p_ext)[:, 0], P,
                               rtol=0, atol=ROUND * 3e4)
    check_closure(tr, closure, Ag, ug, F_A, F_u)


@pytest.mark.parametrize("s", ORIENT)
@pytest.mark.parametrize("catheter", CATH)
@pytest.mark.parametrize("R_T", [-1.0, -0.5, 0.0, 0.5, 0.8, 0.9, 1.0])
def test_reflection_conditions(s, catheter, R_T):
    rng = np.random.default_rng(3)
    tr = random_traces(rng, 40, s, catheter)
    ref = random_traces(rng, 40, s, catheter)  # the state at t = 0: same tube law
    for k in ("A0", "beta", "A_c", "p_ext"):
        setattr(ref, k, getattr(tr, k))
    ref.A = model.area_from_pressure(ref.p, tr.A0, tr.beta, tr.A_c, tr.p_ext)
    cond = make(Reflection, 40, s, catheter, coefficient=R_T)
    cond.fluxes(ref)  # the first call stores W(0) ...
    cond.initialise(tr)  # ... once: later calls do not change it
    F_A, F_u, _ = cond.fluxes(tr)
    Ag, ug = ghost_of(tr, F_A, F_u)
    check_closure(tr, "mass", Ag, ug, F_A, F_u)
    dI = riemann_reference(Ag, ref.A, tr.beta, tr.A_c, tr.rho)
    # outgoing / incoming characteristic variables: W1 = u + I, W2 = u - I, swapped at a start
    W1, W2 = ug + dI, ug - dI
    W1_0, W2_0 = ref.u, ref.u
    out, inc = (W1 - W1_0, W2 - W2_0) if s < 0 else (W2 - W2_0, W1 - W1_0)
    np.testing.assert_allclose(inc, -R_T * out, rtol=0, atol=1e-11 * tr.lam)
    if R_T == 1.0:
        np.testing.assert_allclose(ug, ref.u, rtol=0, atol=1e-12 * tr.lam)


def test_riemann_integral_matches_closed_forms():
    rng = np.random.default_rng(4)
    for _ in range(50):
        A_ref, A = rng.uniform(0.2, 1.5, 2)
        beta, A_c = rng.uniform(1e5, 5e5), rng.choice([0.0, rng.uniform(1e-3, 0.2)])
        got = riemann_integral(A, A_ref, beta, A_c, 1.06)
        want = riemann_reference(A, A_ref, beta, A_c, 1.06)
        assert abs(got - want) <= 1e-13 * np.sqrt(beta)


@pytest.mark.parametrize("s", ORIENT)
@pytest.mark.parametrize("catheter", CATH)
@pytest.mark.parametrize("closure", CLOSURE)
@pytest.mark.parametrize("cls", [Windkessel, Resistance])
def test_windkessel_and_resistance_conditions(s, catheter, closure, cls):
    rng = np.random.default_rng(5)
    tr = random_traces(rng, 40, s, catheter)
    R1 = rng.uniform(50, 2000, 40)
    P = rng.uniform(0, 2e4, 40)
    if cls is Windkessel:
        cond = make(cls, 40, s, catheter, R1=R1, C=1e-4, R2=1e4, initial_pressure=P,
                    closure=closure)
    else:
        cond = make(cls, 40, s, catheter, R=R1, p_out=P, closure=closure)
    F_A, F_u, _ = cond.fluxes(tr)
    Ag, ug = ghost_of(tr, F_A, F_u)
    Q_out = -s * F_A[:, 0]
    p = model.pressure(Ag, tr.A0, tr.beta, tr.A_c, tr.p_ext)[:, 0]
    np.testing.assert_allclose(p, P + R1 * Q_out, rtol=0, atol=ROUND * 1e5)
    check_closure(tr, closure, Ag, ug, F_A, F_u)


def equilibrium(tr, A, u):
    """``tr`` with the trace state replaced by the equilibrium state ``(A, u)``."""
    p = model.pressure(A, tr.A0, tr.beta, tr.A_c, tr.p_ext)
    return EndTraces(A=A, u=u, w=tr.w, v_A=A * u, v_u=0.5 * u * u + p / tr.rho, p=p, A0=tr.A0,
                     beta=tr.beta, A_c=tr.A_c, p_ext=tr.p_ext, orientation=tr.orientation,
                     catheter=tr.catheter, rho=tr.rho, lam=tr.lam, t=tr.t)


@pytest.mark.parametrize("s", ORIENT)
@pytest.mark.parametrize("closure", CLOSURE)
def test_consistency(s, closure):
    """Equilibrium traces that satisfy a condition give sigma = 0: fluxes = trace fluxes."""
    rng = np.random.default_rng(6)
    tr = random_traces(rng, 30, s, catheter=True)
    scale_A, scale_u = np.abs(tr.v_A).max(), tr.lam ** 2
    checks = []
    # inflow: Q_in = s Q of the trace
    cond = make(Inflow, 30, s, True, flow=[Constant(x) for x in s * tr.v_A[:, 0]],
                closure=closure)
    checks.append((cond, tr))
    # pressure: p_in = trace pressure
    cond = make(PressureInlet, 30, s, True, pressure=[Constant(x) for x in tr.p[:, 0]],
                closure=closure)
    checks.append((cond, tr))
    # windkessel: P_c chosen so that p = P_c + R1 Q_out holds at the trace
    R1 = rng.uniform(100, 1000, 30)
    cond = make(Windkessel, 30, s, True, R1=R1, C=1e-4, R2=1e4,
                initial_pressure=tr.p[:, 0] - R1 * (-s * tr.v_A[:, 0]), closure=closure)
    checks.append((cond, tr))
    for cond, t in checks:
        F_A, F_u, _ = cond.fluxes(t)
        np.testing.assert_allclose(F_A, t.v_A, rtol=0, atol=1e-12 * scale_A)
        np.testing.assert_allclose(F_u, t.v_u, rtol=0, atol=1e-12 * scale_u)
    # reflection: any trace equal to its own t = 0 state
    cond = make(Reflection, 30, s, True, coefficient=0.6)
    F_A, F_u, _ = cond.fluxes(tr)
    np.testing.assert_allclose(F_A, tr.v_A, rtol=0, atol=1e-12 * scale_A)
    np.testing.assert_allclose(F_u, tr.v_u, rtol=0, atol=1e-12 * scale_u)


def test_signal_is_evaluated_at_the_step_time():
    rng = np.random.default_rng(7)
    tr = random_traces(rng, 3, 1)
    sig = parse_signal({"expression": "10*t + 1"})
    cond = make(Inflow, 3, 1, flow=[sig, Constant(2.0), sig])
    for t in (0.0, 0.3, 1.7):
        tr.t = t
        F_A, _, _ = cond.fluxes(tr)
        np.testing.assert_allclose(F_A[:, 0], [10 * t + 1, 2.0, 10 * t + 1], rtol=1e-15)


def test_failure_names_the_node():
    rng = np.random.default_rng(8)
    tr = random_traces(rng, 4, -1)
    P = [0.0, 0.0, -1e9, 0.0]  # far below collapse: no admissible ghost area
    cond = make(PressureInlet, 4, -1, pressure=[Constant(x) for x in P])
    with pytest.raises(SimulationError, match=r"node b2, t = 0.25: pressure: prescribed pressure"):
        cond.fluxes(tr)


# --------------------------------------------------------------------------- runs

@pytest.mark.parametrize("inlet_at_start", [True, False])
def test_inflow_volume_is_exact(inlet_at_start):
    """Between an inflow and a wall (inflow 0) the volume gained is exactly sum dt Q_in."""
    q = "5 + 20*sin(2*pi*10*t)"
    src, dst = ("in", "wall") if inlet_at_start else ("wall", "in")
    net = network([cgs_tube(src=src, dst=dst, cells=60)],
                  {"in": {"type": "inflow", "flow": {"expression": q}},
                   "wall": {"type": "inflow", "flow": 0.0, "closure": "mass"}})
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    V0 = volume(lay, U)
    sig = net.nodes["in"].params["flow"]
    t, inflow = 0.0, 0.0
    while t < 0.05:
        dt, _ = scheme.step(U, t, 0.05 - t)
        inflow += dt * sig(t)
        t += dt
    assert abs(volume(lay, U) - V0 - inflow) <= 1e-13 * V0
    assert inflow > 0.1


def test_pressure_inlet_keeps_rest_state():
    net = network([cgs_tube(cells=30, initial={"pressure": 1e4})],
                  {"in": {"type": "pressure", "pressure": 1e4},
                   "out": {"type": "reflection", "coefficient": 0.3}})
    res = vesselnet.simulate(net, t_end=0.02)
    A0, A1 = res.states[0][0], res.states[-1][0]
    assert np.abs(A1 - A0).max() <= 1e-14 * A0.max()
    assert np.abs(res.states[-1][1]).max() <= 1e-12 * res.stats["lambda_max"]


@pytest.mark.parametrize("outlet_at_end", [True, False])
def test_windkessel_steady_state_and_volume_balance(outlet_at_end):
    # time constant R2 (C + vessel compliance 5.2e-5) = 0.072 s
    Q0, R1, C, R2 = 10.0, 500.0, 2e-5, 1e3
    src, dst = ("in", "wk") if outlet_at_end else ("wk", "in")
    net = network([cgs_tube(src=src, dst=dst, cells=40)],
                  {"in": {"type": "inflow", "flow": Q0},
                   "wk": {"type": "windkessel", "R1": R1, "C": C, "R2": R2}})
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    plan = next(p for p in scheme.plans if isinstance(p.condition, Windkessel))
    wk = plan.condition
    s = int(plan.orientation[0, 0])
    U = lay.initial_state()
    V0 = volume(lay, U)
    t, balance = 0.0, 0.0
    T = 1.2
    while t < T:
        Pc = wk.state["pressure"].copy()
        dt, _ = scheme.step(U, t, T - t)
        Q_out = -s * plan.flux_A[0, 0]
        if t == 0.0:
            Pc = np.array([0.0])  # initialised from the vessel's initial pressure (0)
        P_inf = R2 * Q_out
        np.testing.assert_allclose(wk.state["pressure"],
                                   P_inf + (Pc - P_inf) * np.exp(-dt / (R2 * C)), rtol=1e-14,
                                   atol=1e-10)
        balance += dt * (Q0 - Q_out)
        t += dt
    assert abs(volume(lay, U) - V0 - balance) <= 1e-13 * V0
    P_c = wk.state["pressure"][0]
    assert P_c == pytest.approx(Q0 * R2, rel=1e-4)
    cell = plan.cell[0, 0]
    p = model.pressure(U[0, cell], lay.A0[cell], lay.beta[cell], lay.A_c[cell], lay.p_ext[cell])
    assert p - P_c == pytest.approx(Q0 * R1, rel=1e-3)


def test_windkessel_state_is_saved_and_initialised():
    net = network([cgs_tube(cells=20, initial={"pressure": 8e3})],
                  {"in": {"type": "inflow", "flow": 5.0},
                   "out": {"type": "windkessel", "R1": 300.0, "C": 1e-4, "R2": 2e3},
                   }, run={"t_end": 0.01, "save_at": [0.005]})
    res = vesselnet.simulate(net)
    P = res.node_state["out.pressure"]
    assert P.shape == res.times.shape
    assert abs(P[1] - 8e3) < 0.05 * 8e3  # starts at the vessel's pressure, not at 0
    given = network([cgs_tube(cells=20, initial={"pressure": 8e3})],
                    {"in": {"type": "inflow", "flow": 5.0},
                     "out": {"type": "windkessel", "R1": 300.0, "C": 1e-4, "R2": 2e3,
                             "initial_pressure": 1e3}})
    res = vesselnet.simulate(given, t_end=1e-4)
    assert res.node_state["out.pressure"][0] == 1e3


def test_resistance_run_reaches_p_equals_RQ():
    Q0, R = 10.0, 800.0
    net = network([cgs_tube(cells=30)], {"in": {"type": "inflow", "flow": Q0},
                                         "out": {"type": "resistance", "R": R, "p_out": 100.0}})
    res = vesselnet.simulate(net, t_end=0.6)
    assert res.field("a", "p")[-1, -1] == pytest.approx(100.0 + R * Q0, rel=1e-4)
    assert res.field("a", "Q")[-1, -1] == pytest.approx(Q0, rel=1e-4)


# --------------------------------------------------------------------------- bad input

@pytest.mark.parametrize("node, key", [
    ({"type": "windkessel", "R1": 0.0, "C": 1e-4, "R2": 1e3}, "R1"),
    ({"type": "windkessel", "R1": 10.0, "C": -1e-4, "R2": 1e3}, "C"),
    ({"type": "windkessel", "R1": 10.0, "C": 1e-4, "R2": 0}, "R2"),
    ({"type": "resistance", "R": -5.0}, "R"),
    ({"type": "reflection", "coefficient": 1.5}, "coefficient"),
    ({"type": "inflow"}, "flow"),
    ({"type": "pressure", "pressure": {"expression": "sin(x)"}}, "pressure"),
])
def test_bad_parameters_name_the_node(node, key):
    with pytest.raises(ConfigError) as info:
        network([cgs_tube()], {"in": {"type": "neumann"}, "outlet9": node})
    text = str(info.value)
    assert f"nodes.outlet9.{key}" in text


def test_boundary_takes_one_end():
    with pytest.raises(ConfigError, match="takes exactly 1 vessel end"):
        network([cgs_tube(dst="j"), cgs_tube(name="b", src="j", dst="out")],
                {"in": {"type": "neumann"}, "j": {"type": "resistance", "R": 1.0},
                 "out": {"type": "neumann"}})


# --------------------------------------------------------------------------- the paper's networks

def test_occlusion_networks_load():
    for name, radius in (("untreated", 0.0), ("aspiration", 0.1)):
        net = vesselnet.load_network(ROOT / "networks" / "paper" / f"occlusion-{name}.yaml")
        assert net.nodes["inlet"].type == "pressure"
        assert net.nodes["outlet"].params["coefficient"] == 0.8
        assert net.run["t_end"] == 0.5
        assert net.vessel("proximal").catheter.radius == radius
        assert len(net.run["save_at"]) == 99
        assert "Fig. 5" in net.description


def test_figure5_example_runs_small(tmp_path):
    import importlib.util

    spec = importlib.util.spec_from_file_location("paper_figure5",
                                                  ROOT / "examples" / "paper_figure5.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = mod.main(tmp_path, cells=25)
    assert out.exists() and out.stat().st_size > 10000
