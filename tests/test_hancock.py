"""The one-stage second-order scheme, ``solver: {order: 2, stepping: hancock}`` (MUSCL-Hancock).

Measured at CFL 0.9 (docs/orders.md has the tables): observed orders on the smooth pulse of
``test_second_order.py`` 1.86, 1.90, 1.96 (MC) and 1.98, 1.92, 1.94 (mc-smooth); at N = 200,
400, 800 through a junction 1.89, the catheter tip 1.97 and a Windkessel 1.84 with its capacitor
pressure 1.96 (mc-smooth; MC at the tip only 1.67, not asserted).  Riemann problems: L1 error
0.19-0.41 of first order's (all limiters).  Total variation, with the predicted faces clipped
(:func:`vesselnet.kernels.hancock_predict`, :func:`vesselnet.kernels.hancock_clip_ends`): at
most 1.8 % on the rarefactions and shocks at the total-pressure junction, the catheter tip and
inside a vessel, but up to 4.2 % on the dam break and 7.6 % at a static Bernoulli junction
(before the clipping: 8.3 %) -- above the 2 % of MUSCL-Heun, which is why Heun stays the
default.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

import vesselnet
import test_riemann_order2 as riemann
import test_second_order as smooth
import test_second_order_nodes as nodes
from conftest import network, vessel
from vesselnet.layout import Layout
from vesselnet.scheme import HancockScheme
from vesselnet.simulation import make_scheme

HANCOCK = {"stepping": "hancock", "cfl": 0.9}
#: the issue's bound of the total-variation growth, met on the rarefactions and shocks except at a
#: static Bernoulli junction (measured at most 1.8 %)
TV_SLACK = riemann.TV_SLACK
#: not met: the dam break (measured up to 4.2 %, mc-smooth) and a static Bernoulli junction (up
#: to 7.6 %); a regression above these bounds
TV_MEASURED_BOUND = {"dam-break": 0.05, "static-bernoulli": 0.08}


def hancock(net, **solver):
    return replace(net, solver={**net.solver, **HANCOCK, **solver})


def _doc(**solver):
    return {"name": "p", "units": "cgs", "blood": {"density": 1.0},
            "vessels": [vessel("a", "i", "o", cells=40)],
            "nodes": {"i": {"type": "neumann"}, "o": {"type": "neumann"}}, "solver": solver}


def test_the_solver_key_selects_it_with_its_courant_number():
    net = vesselnet.load_network(_doc(order=2, stepping="hancock"))
    assert net.solver["cfl"] == 0.9 and net.solver["stepping"] == "hancock"
    assert isinstance(make_scheme(Layout(net), net.solver), HancockScheme)
    assert vesselnet.load_network(_doc(order=2)).solver["stepping"] == "heun"  # the default
    with pytest.raises(vesselnet.ConfigError, match="stepping: applies to order 2 only"):
        vesselnet.load_network(_doc(order=1, stepping="hancock"))


@pytest.mark.parametrize("limiter", ["mc", "mc-smooth"])
def test_second_order_in_a_vessel_at_cfl_09(limiter, monkeypatch):
    monkeypatch.setattr(smooth, "pulse_network",
                        lambda N, order, junction=False, limiter=limiter, _f=smooth.pulse_network:
                        hancock(_f(N, order, junction, limiter)))
    orders = smooth.observed_orders(2, junction=False)
    assert min(orders) >= 1.85, orders


@pytest.mark.parametrize("case", ["junction", "tip", "windkessel"])
def test_second_order_through_nodes(case, monkeypatch):
    original = nodes.case_network
    monkeypatch.setattr(nodes, "case_network",
                        lambda c, n, limiter="mc", order=2, cfl=None:
                        hancock(original(c, n, limiter, order, cfl)))
    orders, node_orders, errs = nodes.observed_orders(case, "mc-smooth", ns=(200, 400, 800))
    assert np.all(np.diff(errs) < 0), errs
    assert min(orders) >= 1.8, orders
    if case == "windkessel":  # the capacitor is advanced by the midpoint rule
        assert min(node_orders) >= 1.9, node_orders


@pytest.mark.parametrize("config", ["static-bernoulli", "total", "tip-radius-0", "interior"])
@pytest.mark.parametrize("problem", riemann.PROBLEMS)
def test_riemann_problems(problem, config):
    e1, _ = riemann.solve(problem, config, 200, 1)
    for limiter in riemann.RATIO:
        e2, tv = riemann.solve(problem, config, 200, 2, limiter, stepping="hancock")
        assert np.all(e2 <= 0.6 * e1), (limiter, e2 / e1)
        slack = max(TV_MEASURED_BOUND.get(problem, TV_SLACK),
                    TV_MEASURED_BOUND.get(config, TV_SLACK))
        assert np.all(tv <= 1.0 + slack), (limiter, tv)


def test_predicted_faces_stay_between_the_cell_averages():
    """At a discontinuity the predicted faces inside a vessel do not pass the neighbouring averages.

    In ``W+- = u +- p/(rho c)``, up to the slack ``CLIP_SLACK`` of the smaller of the two
    differences of the cell (zero at a step); without the clipping the MC slope carries the
    downwind face of the step's cells about 0.9 of the jump past the neighbour's average.
    """
    from vesselnet import kernels

    doc = _doc(order=2, stepping="hancock", limiter="mc")
    net = vesselnet.load_network(doc)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    U[0, :20] *= 1.3
    U[1, :20] = 60.0
    scheme.initialise(U)
    lam = scheme._reconstruct(U)
    dt = 0.9 * scheme.dx_min / lam
    scheme._limit(U, lam, 0.0)
    scheme._predicted_fluxes(U, lam, 0.0, dt)
    z = scheme._zc
    for sign in (1.0, -1.0):
        W = U[1] + sign * scheme._pc / z
        for Q, nb in ((scheme._QL, -1), (scheme._QR, 1)):
            Wf = Q[1] + sign * Q[3] / z
            i = np.arange(2, 38)
            Wn = U[1, i + nb] + sign * scheme._pc[i + nb] / z[i]
            Wi = U[1, i] + sign * scheme._pc[i] / z[i]
            dm = np.abs(Wi - (U[1, i - 1] + sign * scheme._pc[i - 1] / z[i]))
            dp = np.abs(U[1, i + 1] + sign * scheme._pc[i + 1] / z[i] - Wi)
            e = kernels.CLIP_SLACK * np.minimum(dm, dp) + 1e-9 * np.abs(Wi)
            assert np.all(Wf[i] <= np.maximum(Wi, Wn) + e), (sign, nb)
            assert np.all(Wf[i] >= np.minimum(Wi, Wn) - e), (sign, nb)
        assert np.ptp(W) > 1.0  # (a real step)


def test_rest_stays_at_rest_across_a_taper():
    net = vesselnet.load_network({
        "name": "rest", "units": "cgs", "blood": {"density": 1.0},
        "vessels": [{"name": "a", "from": "i", "to": "o", "length": 10.0,
                     "radius": {"proximal": 0.5, "distal": 0.35}, "wall": smooth.WALL,
                     "cells": 80}],
        "nodes": {"i": {"type": "neumann"}, "o": {"type": "neumann"}},
        "initial": {"pressure": 3000.0}, "solver": {"order": 2, "stepping": "hancock"}})
    res = vesselnet.simulate(net, t_end=0.01)
    np.testing.assert_allclose(res.states[-1, 0], res.states[0, 0], rtol=1e-13)
    assert np.abs(res.states[-1, 1]).max() < 1e-9


def test_volume_balance():
    """Volume changes only through the boundary faces and the catheter (mid-step fluxes)."""
    A_c = math.pi * 0.1 ** 2
    doc = network([
        vessel("in", "inlet", "j1", cells=60, initial={"pressure": 4000.0, "velocity": 80.0}),
        vessel("d1", "j1", "tip", cells=50, radius=0.45, catheter=(0.1, -800.0),
               wall={"young_modulus": 4e6, "thickness": 0.05}),
        vessel("d2", "tip", "wk", cells=50, radius=0.45,
               wall={"young_modulus": 4e6, "thickness": 0.05}),
        vessel("d3", "out", "j1", cells=40, radius=0.3, initial={"pressure": -1000.0}),
    ], {"inlet": {"type": "inflow", "flow": {"expression": "150*sin(100*t)**2"}},
        "j1": {"type": "junction", "pressure": "total"}, "tip": "catheter-tip",
        "wk": {"type": "windkessel", "R1": 300.0, "C": 1e-5, "R2": 3000.0},
        "out": {"type": "pressure", "pressure": {"expression": "1000*sin(250*t)"}}})
    doc["solver"] = {"order": 2, "stepping": "hancock", "limiter": "minmod"}
    net = vesselnet.load_network(doc)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    scheme.initialise(U)
    ends = [(int(b.cell[j, 0]), int(b.orientation[j, 0])) for b in lay.batches
            if b.cell.shape[1] == 1 for j in range(b.cell.shape[0])]
    tip_plan = next(p for p in scheme.plans if p.condition.type_name == "catheter-tip")
    V0 = float(np.sum(U[0] * lay.dx))
    expected, t = 0.0, 0.0
    for _ in range(300):
        U_old = U.copy()
        dt, _ = scheme.step(U, t, np.inf)
        FL, FR = scheme._FLm, scheme._FRm  # the mid-step fluxes of the step
        inflow = sum(s * (FL[0, i] if s > 0 else FR[0, i]) for i, s in ends)
        # what flows into the tip and not out again is drawn by the catheter (A_c |w_R|)
        F_A, s = tip_plan.out[0][0], tip_plan.orientation[0]
        drawn = -s[0] * F_A[0] - s[1] * F_A[1]
        expected += dt * (inflow - drawn)
        t += dt
    V = float(np.sum(U[0] * lay.dx))
    assert abs(V - V0 - expected) <= 1e-12 * V0, (V - V0, expected)
    assert abs(expected) > 1e-4 * V0


def test_the_paper_suction_runs(tmp_path):
    net = vesselnet.load_network(smooth.ROOT / "networks" / "paper" / "suction-w5000.yaml")
    net = hancock(net.with_cells(100), limiter="mc")
    res = vesselnet.simulate(net, save_at=[])
    assert np.isfinite(res.states[-1]).all() and res.stats["steps"] > 0


def test_the_unclipped_predictor_is_the_cell_formula_bit_for_bit():
    """``hancock_predict`` without clipping (minmod) runs in loops over few arrays; every face and
    the speed bound are the predictor's formula, evaluated here in numpy with the same operations
    (so to the bit), also where a predicted area is not positive and the cell falls back to its
    average."""
    from vesselnet import kernels

    rng = np.random.default_rng(7)
    n = 257
    U = np.stack([rng.uniform(0.5, 2.0, n), rng.normal(0.0, 30.0, n), rng.normal(0.0, 5.0, n)])
    pc = rng.normal(1e4, 3e3, n)
    zc = rng.uniform(1e3, 5e3, n)
    S = np.stack([rng.normal(0.0, 2e3, n), rng.normal(0.0, 10.0, n), rng.normal(0.0, 2.0, n)])
    AF = U[0] + np.stack([-1.0, 1.0])[:, None] * rng.uniform(0.0, 0.3, n)
    law = np.stack([np.sqrt(U[0]), rng.uniform(1e4, 1e5, n), np.zeros(n), np.zeros(n)])
    law[2] = 1.0 / law[1]
    inv_dx = rng.uniform(5.0, 50.0, n)
    inv_dx[::17] = 5e3  # steep: predicted areas below zero, the fall-back
    K_R = -rng.uniform(0.0, 50.0, n)
    rho, dt = 1.06, 1e-4
    none = np.zeros(n, dtype=np.bool_)
    QL, QR = np.empty((4, n)), np.empty((4, n))
    top = kernels.hancock_predict(U, pc, zc, S, AF, law, rho, dt, inv_dx, K_R, none, none, False,
                                  QL, QR)
    A, u, w = U
    sp, su, sw = S
    r = 0.5 * dt * inv_dx
    uL, uR = u - 0.5 * su, u + 0.5 * su
    dA = r * (AF[1] * uR - AF[0] * uL)
    du = r * (u * su + sp * (1.0 / rho)) + 0.5 * dt * K_R * u / A
    dw = r * (w * sw)
    aL, aR = AF[0] - dA, AF[1] - dA
    pL = 0.0 + law[1] * (np.sqrt(np.maximum(aL + law[3], 1e-300)) - law[0])
    pR = 0.0 + law[1] * (np.sqrt(np.maximum(aR + law[3], 1e-300)) - law[0])
    ok = (aL > 0.0) & (aR > 0.0)
    assert (~ok).sum() >= 5  # the fall-back is exercised
    expect_L = np.where(ok, [aL, uL - du, w - 0.5 * sw - dw, pL], [A, u, w, pc])
    expect_R = np.where(ok, [aR, uR - du, w + 0.5 * sw - dw, pR], [A, u, w, pc])
    assert np.array_equal(QL, expect_L) and np.array_equal(QR, expect_R)
    speeds = np.maximum(np.maximum(abs(expect_L[1]), abs(expect_R[1])) + zc * (1.0 / rho),
                        np.maximum(abs(expect_L[2]), abs(expect_R[2])))
    assert top == speeds.max()
