"""Observed order of the second-order scheme (MUSCL + Heun) on a smooth nonlinear pulse.

Errors are measured between successive refinements (the finer solution averaged onto the
coarser cells), in L1 of the velocity, at a time before the pulse reaches the ends.  Measured
on this set-up (N = 100 ... 1600, MC limiter, CFL 0.5): single vessel 1.70, 1.77, 1.91; first
order 0.88 ... 0.93.  Through nodes: ``test_second_order_nodes.py``.

Why the order used to drop through a junction (1.85, 1.69, 1.60 with the first version of the
scheme, 1.78, 1.65, 1.63 now, with the same bump across a 1-1 junction of different
vessels): the bump is still 6 % of its peak at the
junction at ``t = 0``, and the initial data do not satisfy the junction conditions there
(pressure is continuous, but the flow ``A u`` jumps with the area).  That is a small Riemann
problem at the junction; its waves are discontinuities, which no scheme resolves at second
order.  ``test_nonequilibrium_initial_data_at_a_junction_costs_order`` keeps that finding
checked; with data in equilibrium at the node the order is >= 1.8 on the finest pairs.

Also here: rest states stay at rest across taper, the fused step equals the
``face_fluxes`` + ``update`` path, and the order-comparison example runs.
"""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import vesselnet
from vesselnet import kernels, model
from vesselnet.layout import Layout
from vesselnet.simulation import make_scheme

ROOT = Path(__file__).resolve().parents[1]
WALL = {"young_modulus": 3e6, "thickness": 0.05}


def pulse_network(N, order, junction=False, limiter="mc"):
    if junction:
        vessels = [{"name": "a", "from": "i", "to": "j", "length": 5.0, "radius": 0.5,
                    "wall": WALL, "cells": N // 2},
                   {"name": "b", "from": "j", "to": "o", "length": 5.0, "radius": 0.45,
                    "wall": {"young_modulus": 4e6, "thickness": 0.05}, "cells": N // 2}]
        nodes = {"i": {"type": "neumann"}, "j": {"type": "junction"}, "o": {"type": "neumann"}}
    else:
        vessels = [{"name": "a", "from": "i", "to": "o", "length": 10.0, "radius": 0.5,
                    "wall": WALL, "cells": N}]
        nodes = {"i": {"type": "neumann"}, "o": {"type": "neumann"}}
    solver = {"order": order, "cfl": 0.5 if order == 2 else 0.9, "limiter": limiter}
    return vesselnet.load_network({"name": "pulse", "units": "cgs", "blood": {"density": 1.0},
                                   "vessels": vessels, "nodes": nodes, "solver": solver})


def run(net, T=0.006):
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    x = np.concatenate([v.cell_centres() + 5.0 * k for k, v in enumerate(net.vessels)])
    bump = np.exp(-((x - 4.0) / 0.6) ** 2)
    U[0] = model.area_from_pressure(5000.0 * bump, lay.A0, lay.beta, lay.A_c, lay.p_ext)
    U[1] = 50.0 * bump
    t = 0.0
    while t < T:
        dt, _ = scheme.step(U, t, T - t)
        t = T if dt >= T - t else t + dt
    return U


def observed_orders(order, junction, Ns=(100, 200, 400, 800, 1600)):
    sols = [run(pulse_network(N, order, junction)) for N in Ns]
    errs = [np.abs(c[1] - 0.5 * (f[1, 0::2] + f[1, 1::2])).mean() for c, f in zip(sols, sols[1:])]
    return [np.log2(a / b) for a, b in zip(errs, errs[1:])]


def test_second_order_single_vessel():
    orders = observed_orders(2, junction=False)
    assert orders[-1] >= 1.8 and min(orders) >= 1.65, orders


def test_nonequilibrium_initial_data_at_a_junction_costs_order():
    """The old junction set-up: a bump that overlaps the junction at t = 0 (see the docstring)."""
    orders = observed_orders(2, junction=True)
    assert orders[-1] < 1.7 and orders[-1] < orders[0] - 0.1, orders


def test_first_order_is_first_order():
    orders = observed_orders(1, junction=False, Ns=(100, 200, 400, 800))
    assert all(0.8 <= o <= 1.2 for o in orders), orders


@pytest.mark.parametrize("limiter", ["minmod", "mc"])
def test_second_order_keeps_rest_in_tapered_vessel(limiter):
    net = vesselnet.load_network({
        "name": "rest", "units": "cgs", "blood": {"density": 1.0},
        "vessels": [{"name": "a", "from": "i", "to": "o", "length": 10.0,
                     "radius": {"proximal": 0.5, "distal": 0.35}, "wall": WALL, "cells": 80}],
        "nodes": {"i": {"type": "neumann"}, "o": {"type": "neumann"}},
        "initial": {"pressure": 3000.0}, "solver": {"order": 2, "limiter": limiter, "cfl": 0.5}})
    res = vesselnet.simulate(net, t_end=0.01)
    np.testing.assert_allclose(res.states[-1, 0], res.states[0, 0], rtol=1e-13)
    assert np.abs(res.states[-1, 1]).max() < 1e-9


@pytest.mark.parametrize("limiter", ["minmod", "mc"])
def test_fused_stage_equals_face_fluxes_and_update(limiter):
    """The step's fused stage (no stored interior faces) is the update with ``face_fluxes``."""
    net = pulse_network(200, 2, junction=True, limiter=limiter)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    x = np.concatenate([v.cell_centres() + 5.0 * k for k, v in enumerate(net.vessels)])
    U[0] = model.area_from_pressure(4000.0 * np.sin(x) ** 2, lay.A0, lay.beta, lay.A_c, lay.p_ext)
    U[1] = 30.0 * np.cos(2 * x)
    scheme.initialise(U)
    lam = 1.1 * scheme.speed(U)
    dt = 0.5 * lay.dx.min() / lam
    assert scheme._reconstruct(U) == scheme.speed(U)  # the speed comes with the reconstruction
    fused = np.empty_like(U)
    scheme._stage(U, lam, 0.0, dt, fused)
    FL, FR = scheme.face_fluxes(U, lam, 0.0)
    plain = np.empty_like(U)
    assert kernels.update(U, FL, FR, scheme.inv_dx, lay.K_R, dt, plain) == -1
    np.testing.assert_array_equal(fused, plain)
    # Heun's last stage: the mean with the step-start state, fused into the update
    base = U[:, ::-1].copy()
    mean = np.empty_like(U)
    scheme._reconstruct(U)
    scheme._stage(U, lam, 0.0, dt, mean, base=base)
    np.testing.assert_array_equal(mean, (plain + base) * 0.5)


def test_order_comparison_example_runs(tmp_path):
    spec = importlib.util.spec_from_file_location("order_comparison",
                                                  ROOT / "examples" / "order_comparison.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    paths = mod.main(out_dir=tmp_path, cells=40, quick=True)
    for path in paths:
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and path.stat().st_size > 10_000
