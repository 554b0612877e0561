"""Convergence of the first-order scheme to exact Riemann solutions (``tests/exact_riemann.py``).

A vessel's ``initial`` block is uniform, so the Riemann problem is built from two vessels of
equal properties (5 cm each, Neumann outer ends) joined at ``x = 5`` by a node: a static
junction (both closures), a total-pressure junction, or the paper's tip with a catheter of
radius 0 (which is the plain central flux).  Left and right states differ by their initial
pressure and velocity.  At ``t = 0.006`` no wave has reached the outer ends.  The L1 error of
``A`` and ``u`` (relative to the L1 norm of the exact solution) must decrease with
``N = 100, 200, 400, 800`` cells per vessel; the observed order (least-squares slope) must lie
in ``[0.5, 1.1]`` for the shock problem, be ``>= 0.6`` for the rarefaction problem and lie
in ``[0.6, 1.1]`` for an asymmetric dam break (a rarefaction and a shock).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import vesselnet
from conftest import A0, BETA, RHO, area, network, vessel
from exact_riemann import ExactRiemann, riemann_solution

L = 5.0
T = 0.006
RESOLUTIONS = (100, 200, 400, 800)
PROBLEMS = {
    # name: (left, right, expected wave types)
    "rarefaction": ({"pressure": 0.0, "velocity": -100.0}, {"pressure": 0.0, "velocity": 100.0},
                    ("rarefaction", "rarefaction")),
    "shock": ({"pressure": 0.0, "velocity": 100.0}, {"pressure": 0.0, "velocity": -100.0},
              ("shock", "shock")),
    # not symmetric: the closures and junction types give different discrete solutions
    "dam-break": ({"pressure": 2.0e4, "velocity": 30.0}, {"pressure": -1.0e4, "velocity": 0.0},
                  ("rarefaction", "shock")),
}
NODES = {
    "static-bernoulli": ({"type": "junction", "pressure": "static", "closure": "bernoulli"}, None),
    "static-mass": ({"type": "junction", "pressure": "static", "closure": "mass"}, None),
    "total": ({"type": "junction", "pressure": "total"}, None),
    "static-catheter-0.1": ({"type": "junction", "pressure": "static"}, 0.1),
    "tip-radius-0": ({"type": "catheter-tip"}, 0.0),
}


def riemann_network(left, right, N, node, rc):
    """Vessel ``l`` (catheter ``rc`` if not None) -node-> vessel ``r``.

    With a static junction both vessels carry the catheter (``w = 0``); with the tip only the
    left one does (radius 0).
    """
    tip = node["type"] == "catheter-tip"
    return network([vessel("l", "a", "j", length=L, cells=N, initial=left, catheter=rc),
                    vessel("r", "j", "b", length=L, cells=N, initial=right,
                           catheter=None if tip else rc)],
                   {"a": "neumann", "j": node, "b": "neumann"})


def l1_errors(left, right, N, node, rc):
    res = vesselnet.simulate(vesselnet.load_network(riemann_network(left, right, N, node, rc)),
                             t_end=T)
    A_c = 0.0 if rc is None else math.pi * rc * rc
    A_L = float(area(left["pressure"], A_c=A_c))
    A_R = float(area(right["pressure"], A_c=A_c))
    x = np.concatenate([res.x("l"), L + res.x("r")])
    A_ex, u_ex = riemann_solution(x, T, L, (A_L, left["velocity"]), (A_R, right["velocity"]),
                                  RHO, BETA, A0, A_c)
    A = np.concatenate([res.field("l", "A")[-1], res.field("r", "A")[-1]])
    u = np.concatenate([res.field("l", "u")[-1], res.field("r", "u")[-1]])
    # the waves stay inside: the outer cells still hold the initial states
    assert A[0] == pytest.approx(A_L, rel=1e-12) and A[-1] == pytest.approx(A_R, rel=1e-12)
    e_A = np.sum(np.abs(A - A_ex)) / np.sum(np.abs(A_ex))
    e_u = np.sum(np.abs(u - u_ex)) / np.sum(np.abs(u_ex))
    return e_A, e_u


def observed_order(errors):
    slope = np.polyfit(np.log(RESOLUTIONS), np.log(errors), 1)[0]
    return -slope


@pytest.mark.parametrize("problem", PROBLEMS)
def test_exact_solution_has_the_expected_waves(problem):
    left, right, waves = PROBLEMS[problem]
    for A_c in (0.0, math.pi * 0.01):
        sol = ExactRiemann(RHO, BETA, A0, A_c).solve(float(area(left["pressure"], A_c=A_c)),
                                                     left["velocity"],
                                                     float(area(right["pressure"], A_c=A_c)),
                                                     right["velocity"])
        assert sol.wave_types == waves
        # fastest wave within the vessels at T
        assert max(abs(sol.speeds[0][0]), abs(sol.speeds[1][1])) * T < 0.9 * L


@pytest.mark.parametrize("node", NODES)
@pytest.mark.parametrize("problem", PROBLEMS)
def test_convergence_to_exact_riemann_solution(problem, node, record_property):
    left, right, _ = PROBLEMS[problem]
    spec, rc = NODES[node]
    errors = np.array([l1_errors(left, right, N, spec, rc) for N in RESOLUTIONS])
    order_A, order_u = observed_order(errors[:, 0]), observed_order(errors[:, 1])
    record_property("errors", errors.tolist())
    record_property("order", (float(order_A), float(order_u)))
    assert np.all(np.diff(errors, axis=0) < 0), errors
    for order in (order_A, order_u):
        if problem == "shock":
            assert 0.5 <= order <= 1.1, (order_A, order_u, errors)
        elif problem == "rarefaction":
            assert order >= 0.6, (order_A, order_u, errors)
        else:  # a rarefaction and a shock
            assert 0.6 <= order <= 1.1, (order_A, order_u, errors)
    # the finest grid is accurate in absolute terms too (u changes sign: larger relative error)
    assert errors[-1, 0] < 3e-3 and errors[-1, 1] < 2e-2, errors
