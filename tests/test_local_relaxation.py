"""``solver: {relaxation: local}``: face-local relaxation speeds.

* the rule itself: the interior face fluxes are the central flux with the larger of the two
  cells' speeds, every node is solved with the largest speed of its ends' cells, and ``dt`` is
  ``cfl min_i(dx_i / lam_i)`` with ``lam_i`` the larger of cell ``i``'s two faces' speeds
  (recomputed here in NumPy from the state);
* the node conditions with one ``lam`` per node give, node by node, exactly the fluxes of the
  same node solved alone with that number (so their property tests with a scalar ``lam``,
  ``test_node_properties.py``, hold per node);
* conservation: the volume balance of order 1 through junctions and a tip with suction, and the
  exact volume of closed networks at orders 1 and 2;
* accuracy: observed orders on the smooth pulse of ``test_second_order.py`` (measured: order 1
  0.9-1.0, order 2 >= 1.8 on the finest pair) and L1 errors on the Riemann problems of
  ``test_riemann_convergence.py`` against the exact solutions;
* the document: ``relaxation`` is declared, ``local`` is refused with ``stepping: hancock``.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings

import vesselnet
from conftest import A0, BETA, RHO, VolumeBalance, area, chain, network, vessel
from exact_riemann import riemann_solution
from test_conservation import bifurcation
from test_node_properties import LAYOUTS, TYPES, random_node, traces_for
from test_riemann_convergence import L, NODES, PROBLEMS, T, riemann_network
from test_second_order import pulse_network, run as run_pulse
from vesselnet import model
from vesselnet.layout import Layout
from vesselnet.scheme import CentralScheme, MUSCLScheme
from vesselnet.simulation import make_scheme


def local(net, **solver):
    """``net`` (a mapping) loaded with ``solver.relaxation: local`` (and ``solver``)."""
    net = dict(net)
    net["solver"] = dict(net.get("solver") or {}, relaxation="local", **solver)
    return vesselnet.load_network(net)


def cell_speeds(U, lay):
    c = model.wave_speed(U[0], lay.beta, lay.A_c, lay.rho)
    return np.maximum(np.abs(U[1]) + c, np.where(lay.catheter, np.abs(U[2]), 0.0))


def junction_network():
    """Bifurcation with a catheterised parent, unequal vessels and a moving state."""
    net = bifurcation({"type": "junction"}, catheter=(0.1, -200.0))
    net["solver"] = {"order": 1, "cfl": 0.9}
    return net


# -- the rule -----------------------------------------------------------------------------------
@pytest.mark.parametrize("order", [1, 2])
def test_face_and_node_speeds_and_time_step_follow_the_rule(order):
    net = local(junction_network(), order=order)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    assert scheme.relaxation == "local"
    U = lay.initial_state()
    rng = np.random.default_rng(3)
    U[1] += 20.0 * rng.standard_normal(lay.size)  # every cell its own speed
    scheme.initialise(U)
    s = cell_speeds(U, lay)
    FL, FR = scheme.face_fluxes(U, None, 0.0)
    np.testing.assert_allclose(scheme._s, s, rtol=1e-14)
    # interior faces (order 1): the central flux with max(s_i, s_i+1)
    inside = np.flatnonzero(lay.vessel_of_cell[:-1] == lay.vessel_of_cell[1:])
    if order == 1:
        i, j = inside, inside + 1
        p = model.pressure(U[0], lay.A0, lay.beta, lay.A_c, lay.p_ext)
        lam = np.maximum(s[i], s[j])
        F_A = 0.5 * (U[0, i] * U[1, i] + U[0, j] * U[1, j]) - 0.5 * lam * (U[0, j] - U[0, i])
        h = 0.5 * U[1] ** 2 + p / lay.rho
        F_u = 0.5 * (h[i] + h[j]) - 0.5 * lam * (U[1, j] - U[1, i])
        np.testing.assert_allclose(FR[0, i], F_A, rtol=1e-12, atol=1e-12 * np.abs(F_A).max())
        np.testing.assert_allclose(FR[1, i], F_u, rtol=1e-12, atol=1e-12 * np.abs(F_u).max())
        np.testing.assert_array_equal(FL[:, j], FR[:, i])
    # every node: the largest speed of its ends' cells, and its fluxes are those of that number
    for plan in scheme.plans:
        node_lam = s[plan.cell].max(axis=1)
        np.testing.assert_allclose(plan.lam_local[:, 0], node_lam, rtol=1e-14)
        if order == 1:
            for j in range(plan.cell.shape[0]):
                out = plan.condition.kernel_call(plan.g[:, j:j + 1].copy(),
                                                 {k: (v[j:j + 1] if isinstance(v, np.ndarray)
                                                      and v.ndim >= 2 and k != "law" else v)
                                                  for k, v in plan.static.items() if k != "law"},
                                                 float(plan.lam_local[j, 0]), 0.0)
                for k, (cell, o) in enumerate(zip(plan.cell[j], plan.orientation[j])):
                    face = FL if o > 0 else FR
                    np.testing.assert_array_equal(face[:, cell], out[:, 0, k])
    # dt = cfl min_i dx_i / lam_i, lam_i the larger of the cell's faces' speeds
    lam_i = s.copy()
    lam_i[inside] = np.maximum(lam_i[inside], np.maximum(s[inside], s[inside + 1]))
    lam_i[inside + 1] = np.maximum(lam_i[inside + 1], np.maximum(s[inside], s[inside + 1]))
    for plan in scheme.plans:
        lam_i[plan.cell] = np.maximum(lam_i[plan.cell], s[plan.cell].max(axis=1)[:, None])
    dt_expected = scheme.cfl * float((lay.dx / lam_i).min())
    dt, _ = scheme.step(U, 0.0, np.inf)
    assert dt == pytest.approx(dt_expected, rel=1e-14)
    dt_global = scheme.cfl * lay.dx.min() / s.max()
    assert dt > dt_global * 1.01  # the vessels differ: the local step is longer here


@pytest.mark.parametrize("order", [1, 2])
def test_global_is_the_default_and_unchanged(order):
    net = junction_network()
    net["solver"] = {"order": order}
    net = vesselnet.load_network(net)
    assert net.solver["relaxation"] == "global"
    assert make_scheme(Layout(net), net.solver).relaxation == "global"


# -- node conditions with one lam per node ------------------------------------------------------
PER_NODE = settings(max_examples=25, deadline=None,
                    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])


@pytest.mark.parametrize("type_name", TYPES)
def test_node_fluxes_with_per_node_lam_are_those_of_each_node_alone(type_name):
    if not LAYOUTS[type_name]:
        pytest.skip(f"{type_name}: no layout of 1-4 vessel ends satisfies its ends/check_ends")

    @PER_NODE
    @given(random_node(type_name, mild=True))
    def check(node):
        cond, row, batch, lay, A, u, w, lam = node
        nodes = batch.cell.shape[0]
        lams = lam * (1.0 + 0.25 * np.arange(nodes))[:, None]  # a column, one per node
        lams = np.roll(lams, row, axis=0)  # the node under test keeps lam
        try:
            F = [np.asarray(x).copy() for x in cond.fluxes(traces_for(batch, lay, row, A, u, w,
                                                                       lams))]
        except vesselnet.SimulationError:
            assume(False)
        for j in range(nodes):
            G = cond.fluxes(traces_for(batch, lay, row, A, u, w, float(lams[j, 0])))
            for a, b in zip(F, G):
                np.testing.assert_array_equal(a[j], np.asarray(b)[j])

    check()


@pytest.mark.parametrize("catheter", [False, True])
def test_user_coupling_conditions_with_per_node_lam(catheter):
    """The stenosis of ``examples/occlusion_junction.py`` (a ``ResidualCoupling``) with one
    ``lam`` per node (a column): its equations hold at each node to round-off."""
    from dataclasses import replace

    from test_user_coupling import RHO as RHO_EXAMPLE
    from test_user_coupling import build as build_coupling
    from test_user_coupling import example, random_traces

    rng = np.random.default_rng(5)
    tr = random_traces(rng, 40, catheter=catheter)
    tr = replace(tr, lam=tr.lam * rng.uniform(1.0, 2.0, (40, 1)))
    K = rng.uniform(0, 50, 40)
    F_A, F_u, H = build_coupling(example().Stenosis, tr, K=K).fluxes(tr)
    s = tr.orientation
    Ag = tr.A + s * (F_A - tr.v_A) / tr.lam
    ug = tr.u + s * (F_u - tr.v_u) / tr.lam
    p = model.pressure(Ag, tr.A0, tr.beta, tr.A_c, tr.p_ext)
    flow = (tr.lam * tr.A).max()
    np.testing.assert_allclose((-s * F_A).sum(axis=1), 0.0, atol=1e-14 * flow)
    towards = -s * ug
    u = 0.5 * (towards[:, 0] - towards[:, 1])
    np.testing.assert_allclose(p[:, 0] - p[:, 1], 0.5 * K * RHO_EXAMPLE * u * np.abs(u), rtol=0,
                               atol=1e-11 * np.abs(p).max())
    np.testing.assert_allclose(F_A, Ag * ug, rtol=0, atol=1e-14 * flow)
    # and node by node the fluxes of that node alone with its number
    for j in (0, 17, 39):
        one = replace(tr, **{k: getattr(tr, k)[j:j + 1] for k in
                             ("A", "u", "w", "v_A", "v_u", "p", "A0", "beta", "A_c", "p_ext",
                              "orientation", "catheter")}, lam=float(tr.lam[j, 0]))
        G_A, G_u, _ = build_coupling(example().Stenosis, one, K=K[j:j + 1]).fluxes(one)
        np.testing.assert_allclose(F_A[j], G_A[0], rtol=1e-13, atol=1e-13 * flow)
        np.testing.assert_allclose(F_u[j], G_u[0], rtol=1e-13,
                                   atol=1e-13 * float(tr.lam.max()) ** 2)


# -- conservation --------------------------------------------------------------------------------
@pytest.mark.parametrize("junction", [{"type": "junction", "pressure": "static"},
                                      {"type": "junction", "pressure": "total"}],
                         ids=["static", "total"])
@pytest.mark.parametrize("catheter", [None, 0.1], ids=["free", "catheterised-parent"])
def test_volume_balance_local_order_1(junction, catheter):
    vb = VolumeBalance(bifurcation(junction, catheter))
    vb.scheme = CentralScheme(vb.layout, cfl=0.9, relaxation="local")
    vb.run(0.02)
    assert vb.steps > 100
    assert abs(vb.volume() - vb.V0) > 1e-3 * vb.V0
    assert abs(vb.defect) <= 1e-12 * vb.V0, (vb.defect, vb.V0)


def test_volume_balance_local_tip_with_suction():
    net = network([
        vessel("a", "in", "j", cells=60, initial={"pressure": 6000.0, "velocity": 80.0}),
        vessel("b", "j", "tip", cells=60, catheter=(0.12, -3000.0)),
        vessel("c", "tip", "out", cells=60),
        vessel("d", "j", "out2", cells=50, radius=0.35, initial={"pressure": -1000.0}),
    ], {"in": "neumann", "j": {"type": "junction"}, "tip": "catheter-tip", "out": "neumann",
        "out2": "neumann"})
    vb = VolumeBalance(net)
    vb.scheme = CentralScheme(vb.layout, cfl=0.9, relaxation="local")
    vb.run(0.01)
    assert vb.removed > 1e-3
    assert abs(vb.defect) <= 1e-12 * vb.V0, (vb.defect, vb.V0)


@pytest.mark.parametrize("order", [1, 2])
def test_closed_network_keeps_its_volume(order):
    """Occlusions at both outer ends, a junction and unequal vessels: the volume is constant."""
    net = chain(["occlusion", {"type": "junction"}, {"type": "junction", "pressure": "total"},
                 "occlusion"], lengths=[3.0, 1.0, 2.0], cells=[60, 15, 40],
                radius=[0.5, 0.3, 0.45],
                initials=[{"pressure": 8000.0, "velocity": 50.0}, {"pressure": 0.0},
                          {"pressure": -3000.0, "velocity": -20.0}])
    net = local(net, order=order)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    scheme.initialise(U)
    V0 = float((U[0] * lay.dx).sum())
    t, steps = 0.0, 0
    while t < 0.02:
        dt, _ = scheme.step(U, t, 0.02 - t)
        t += dt
        steps += 1
    assert steps > 50
    assert abs(float((U[0] * lay.dx).sum()) - V0) <= 1e-13 * V0


# -- accuracy ------------------------------------------------------------------------------------
def _orders(order, Ns, relaxation):
    sols = []
    for N in Ns:
        net = pulse_network(N, order)
        net.solver["relaxation"] = relaxation
        sols.append(run_pulse(net))
    errs = [np.abs(c[1] - 0.5 * (f[1, 0::2] + f[1, 1::2])).mean() for c, f in zip(sols, sols[1:])]
    return [np.log2(a / b) for a, b in zip(errs, errs[1:])]


def test_local_first_order_is_first_order():
    orders = _orders(1, (100, 200, 400, 800), "local")
    assert all(0.8 <= o <= 1.2 for o in orders), orders


def test_local_second_order_is_second_order():
    orders = _orders(2, (100, 200, 400, 800, 1600), "local")
    assert orders[-1] >= 1.8 and min(orders) >= 1.65, orders


def _riemann_errors(problem, config, N, order, relaxation):
    left, right, _ = PROBLEMS[problem]
    spec, rc = NODES[config]
    doc = riemann_network(left, right, N, spec, rc)
    doc["solver"] = {"order": order, "relaxation": relaxation}
    net = vesselnet.load_network(doc)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    A_c = 0.0 if rc is None else math.pi * rc * rc
    A_L = float(area(left["pressure"], A_c=A_c))
    A_R = float(area(right["pressure"], A_c=A_c))
    U = lay.initial_state()
    scheme.initialise(U)
    x = (np.arange(2 * N) + 0.5) * L / N
    A_ex, u_ex = riemann_solution(x, T, L, (A_L, left["velocity"]), (A_R, right["velocity"]),
                                  RHO, BETA, A0, A_c)
    t = 0.0
    while t < T:
        dt, _ = scheme.step(U, t, T - t)
        t = T if dt >= T - t else t + dt
    return np.array([np.abs(U[0] - A_ex).sum() / np.abs(A_ex).sum(),
                     np.abs(U[1] - u_ex).sum() / np.abs(u_ex).sum()])


@pytest.mark.parametrize("config", ["static-bernoulli", "total"])
@pytest.mark.parametrize("problem", sorted(PROBLEMS))
def test_riemann_l1_error_local(problem, config, record_property):
    """Local speeds diffuse less than the global one at both orders.

    Measured (N = 200, minmod): order 1 local / global 0.74-0.88, order 2 local / global
    0.95-0.98, order 2 local / order 1 global 0.47-0.73.
    """
    N = 200
    g1 = _riemann_errors(problem, config, N, 1, "global")
    g2 = _riemann_errors(problem, config, N, 2, "global")
    l1 = _riemann_errors(problem, config, N, 1, "local")
    l2 = _riemann_errors(problem, config, N, 2, "local")
    record_property("errors", {"global1": g1.tolist(), "global2": g2.tolist(),
                               "local1": l1.tolist(), "local2": l2.tolist()})
    assert np.all(l1 <= 0.92 * g1), (l1, g1)
    assert np.all(l2 <= g2), (l2, g2)
    assert np.all(l2 <= 0.8 * g1), (l2, g1)
    assert np.all(_riemann_errors(problem, config, 2 * N, 1, "local") < 0.75 * l1)


# -- the document --------------------------------------------------------------------------------
def test_local_with_hancock_is_a_config_error():
    net = junction_network()
    net["solver"] = {"order": 2, "stepping": "hancock", "relaxation": "local"}
    with pytest.raises(vesselnet.ConfigError, match=r"solver\.relaxation: local is not available"):
        vesselnet.load_network(net)


def test_unknown_relaxation_is_a_config_error():
    net = junction_network()
    net["solver"] = {"relaxation": "per-cell"}
    with pytest.raises(vesselnet.ConfigError, match=r"solver\.relaxation"):
        vesselnet.load_network(net)
    with pytest.raises(ValueError):
        CentralScheme(Layout(vesselnet.load_network(junction_network())), relaxation="x")
    assert MUSCLScheme.RELAXATIONS == ("global", "local")


# -- a whole run with lumped node state ------------------------------------------------------------
@pytest.mark.parametrize("order", [1, 2])
def test_windkessel_network_local_close_to_global(order):
    """Boileau's aortic bifurcation (inflow, junction, two Windkessels), 0.3 s: the local run
    follows the global one (the schemes differ by their diffusion only), with fewer steps."""
    path = Path(__file__).resolve().parents[1] / "networks" / "boileau2015" / "ibif.yaml"
    out = {}
    for relaxation in ("global", "local"):
        net = vesselnet.load_network(path)
        net.solver.update(order=order, relaxation=relaxation, cfl=0.9 if order == 1 else 0.5)
        res = vesselnet.simulate(net, t_end=0.3, save_at=[0.3])
        out[relaxation] = (res.stats["steps"], np.concatenate(
            [np.asarray(res.field(v.name, "p"))[-1] for v in net.vessels]))
    (sg, pg), (sl, pl) = out["global"], out["local"]
    assert sl <= sg
    scale = np.abs(pg).max()
    assert np.abs(pl - pg).max() <= 0.01 * scale, np.abs(pl - pg).max() / scale
    assert np.abs(pl - pg).max() > 0.0


def test_make_scheme_refuses_a_relaxation_it_does_not_have():
    """A solver section changed in Python (not through the document's checks) is refused, not run
    with the global speed."""
    from vesselnet.layout import Layout
    from vesselnet.simulation import make_scheme

    lay = Layout(vesselnet.load_network(chain(["neumann", "neumann"], cells=10)))
    with pytest.raises(ValueError, match="relaxation 'Local'"):
        make_scheme(lay, {"order": 1, "relaxation": "Local"})
    with pytest.raises(ValueError, match="MUSCL-Hancock has only 'global'"):
        make_scheme(lay, {"order": 2, "stepping": "hancock", "relaxation": "local"})
    assert make_scheme(lay, {"order": 2, "relaxation": "local"}).relaxation == "local"
