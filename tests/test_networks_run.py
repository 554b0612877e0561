"""Every network file shipped under ``networks/`` loads and runs a few steps without NaN.

The files are collected recursively (``*.yaml``) when the module is imported, so networks
added later are tested too.  Each runs for about five time steps of its own initial state
(``t_end = 5 cfl min(dx) / lambda_0``) with the solver its file declares.
"""

from __future__ import annotations

import numpy as np
import pytest

import vesselnet
from conftest import ROOT
from vesselnet.layout import Layout
from vesselnet.scheme import CentralScheme

NETWORKS = sorted((ROOT / "networks").rglob("*.yaml"))


def test_there_are_network_files():
    assert len(NETWORKS) >= 4
    assert {p.stem for p in NETWORKS} >= {"insertion-rc010", "insertion-rc025", "suction-w5000",
                                          "suction-w10000"}


@pytest.mark.parametrize("path", NETWORKS, ids=[str(p.relative_to(ROOT / "networks"))
                                                  for p in NETWORKS])
def test_network_loads_and_runs_a_few_steps(path):
    net = vesselnet.load_network(path)
    assert net.vessels and net.nodes
    layout = Layout(net)
    U0 = layout.initial_state()
    assert np.all(np.isfinite(U0)) and np.all(U0[0] > 0), "inadmissible initial state"
    lam0 = CentralScheme(layout).speed(U0)
    assert np.isfinite(lam0) and lam0 > 0
    t_end = 5.0 * net.solver.get("cfl", 0.9) * float(layout.dx.min()) / lam0
    res = vesselnet.simulate(net, t_end=t_end, save_at=[t_end / 2])
    assert list(res.times) == [0.0, t_end / 2, t_end]
    assert 3 <= res.stats["steps"] <= 50
    assert np.all(np.isfinite(res.states)), "NaN or inf in the states"
    assert np.all(res.states[:, 0] > 0)
    for v in net.vessels:
        for q in ("p", "Q"):
            assert np.all(np.isfinite(res.field(v.name, q)))
    for name, values in res.node_state.items():
        assert np.all(np.isfinite(values)), name
