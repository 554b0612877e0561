"""Signal entries of node parameter tables (SignalColumns) and fixed kernel parameters.

The compiled interpolation of periodic tables must give the value of
``Table.__call__`` to the last bit (the paper's and every stored run depend on
it); a time is evaluated once; constants are written once; batches whose
parameters are one array at every time are recognised (``fixed_params``).
"""

from pathlib import Path

import numpy as np
import pytest

import vesselnet
from vesselnet.layout import Layout
from vesselnet.nodes import EndInfo
from vesselnet.nodes.base import NodeCondition
from vesselnet.nodes.boundaries import Inflow, Reflection, Resistance, Windkessel
from vesselnet.nodes.columns import ParameterTable, SignalColumns
from vesselnet.nodes.junction import Junction
from vesselnet.nodes.neumann import Neumann
from vesselnet.signals import CallableSignal, Constant, Expression, Table, parse_signal
from vesselnet.simulation import make_scheme

ROOT = Path(__file__).resolve().parent.parent


def _tables():
    inlets = [("alastruey2007", "circle_of_willis_inlet.dat"), ("boileau2015", "adan56_inlet.dat")]
    return [parse_signal({"file": f, "period": 1.0}, base_dir=ROOT / "networks" / d)
            for d, f in inlets] + [
        Table([0.1, 0.3, 0.35, 0.8], [1.0, -2.0, 5.0, 5.0], period=1.0),  # wraps to row 1
        Table([0.0, 0.5, 1.0], [0.0, 1e300, -1e300], period=1.0),  # closes its period
        Table([-0.3, 0.0, 0.4], [3.0, 1.0, 2.0], period=0.7),  # starts before 0
    ]


def test_periodic_tables_match_table_call_bit_for_bit():
    tables = _tables()
    table = np.zeros((len(tables), 2))
    cols = SignalColumns(table)
    cols.add(1, range(len(tables)), tables)
    rng = np.random.default_rng(7)
    times = [rng.uniform(-3.0, 30.0, 4000), np.arange(0.0, 3.0, 1e-3),
             [0.0, 0.7, 1.0, 1.35, 2.1, -0.3, 1e9 + 0.1, 1e-300]]
    for tab in tables:  # the knots, shifted by whole periods
        times += [tab._tt, tab._tt + tab.period, tab._tt - 3 * tab.period]
    for t in np.concatenate(times).tolist():
        cols.at(t)
        want = np.array([tab(t) for tab in tables])
        assert np.array_equal(table[:, 1], want), t
        assert np.array_equal(np.signbit(table[:, 1]), np.signbit(want)), t
    assert not table[:, 0].any()  # other columns untouched


def test_signal_columns_evaluate_each_time_once_and_constants_at_add():
    calls = []

    def f(t):
        calls.append(t)
        return 2.0 * t

    table = np.full((4, 1), -1.0)
    cols = SignalColumns(table)
    assert not cols
    cols.add(0, [0, 2], [Constant(3.5), Constant(-1.0)])
    assert not cols  # constants: nothing varies
    assert table[:, 0].tolist() == [3.5, -1.0, -1.0, -1.0]
    cols.add(0, [1, 3], [CallableSignal(f), Expression("1 + t")])
    assert cols
    out = cols.at(0.25)
    assert out is table
    assert table[:, 0].tolist() == [3.5, 0.5, -1.0, 1.25]
    cols.at(0.25)
    assert calls == [0.25]  # the same time again: not evaluated
    cols.at(0.5)
    assert calls == [0.25, 0.5] and table[3, 0] == 1.5


def test_non_periodic_table_keeps_its_range_error():
    from vesselnet.signals import SignalRangeError

    cols = SignalColumns(np.zeros((1, 1)))
    cols.add(0, [0], [Table([0.0, 1.0], [1.0, 3.0])])
    assert cols.at(0.5)[0, 0] == 2.0
    with pytest.raises(SignalRangeError):
        cols.at(2.0)


def test_parameter_table_signals():
    from vesselnet.params import Param

    declared = {"R": Param("signal", "a resistance"), "k": Param("number", "a number")}
    tab = Table([0.0, 0.5], [0.0, 10.0], period=1.0)
    pt = ParameterTable(declared, {"R": [tab, Constant(4.0)], "k": [1, 2]}, 2)
    assert pt.at(0.25).tolist() == [[5.0, 1.0], [4.0, 2.0]]
    assert pt.at(0.75)[0, 0] == tab(0.75)


def _one_end(cls, n=2, **params):
    full = {}
    for key, p in cls.parameters.items():
        value = params.get(key, p.default)
        full[key] = list(value) if isinstance(value, list) else [value] * n
    return cls([f"b{i}" for i in range(n)], full, [[EndInfo("v", -1, False)] for _ in range(n)])


def test_fixed_params():
    assert _one_end(Windkessel, R1=1.0, C=1.0, R2=1.0).fixed_params
    assert _one_end(Resistance, R=1.0).fixed_params
    assert _one_end(Reflection, coefficient=0.5).fixed_params
    assert _one_end(Neumann).fixed_params
    assert _one_end(Inflow, flow=Constant(1.0)).fixed_params
    assert not _one_end(Inflow, flow=Table([0.0, 0.5], [0.0, 1.0], period=1.0)).fixed_params
    assert _one_end(Junction).fixed_params

    class Varying(Junction):  # a junction subclass with parameters in time is not fixed
        type_name = "varying-junction-test"

        def kernel_params(self, t):
            return self._params * (1.0 + t)

    assert not _one_end(Varying).fixed_params

    class Own(NodeCondition):  # overrides kernel_params without declaring it fixed
        type_name = "own-test"

        def kernel_params(self, t):
            return np.full((1, 1), t)

    assert not Own(["a"], {}, [[EndInfo("v", 1, False)]]).fixed_params


def test_windkessel_capacitor_pressure_is_its_kernel_column():
    wk = _one_end(Windkessel, R1=1.0, C=1.0, R2=1.0, initial_pressure=[7.0, 9.0])
    kp = wk.kernel_params(0.0)
    assert kp[:, 1].tolist() == [7.0, 9.0]
    wk.state["pressure"][:] = [1.0, 2.0]
    assert wk.kernel_params(0.5) is kp and kp[:, 1].tolist() == [1.0, 2.0]
    import copy
    import pickle

    for twin in (pickle.loads(pickle.dumps(wk)), copy.deepcopy(wk)):  # the link survives
        twin.state["pressure"][:] = [3.0, 4.0]
        assert twin.kernel_params(0.0)[:, 1].tolist() == [3.0, 4.0]
    assert kp[:, 1].tolist() == [1.0, 2.0]


@pytest.mark.parametrize("stepping", [None, "heun", "hancock"])
def test_fixed_batches_called_with_arguments_looked_up_once(stepping):
    net = vesselnet.load_network(ROOT / "networks" / "alastruey2007" / "circle_of_willis.yaml")
    net.solver.pop("cfl", None)
    if stepping:
        net.solver.update({"order": 2, "stepping": stepping})
    lay = Layout(net)
    sch = make_scheme(lay, net.solver)
    U = lay.initial_state()
    sch.initialise(U)
    t = 0.0
    for _ in range(3):
        dt, _ = sch.step(U, t, np.inf)
        t += dt
    fixed = {p.condition.type_name: p._fixed is not None for p in sch.plans}
    assert fixed == {"inflow": False, "junction": True, "windkessel": True}
    wk = next(p for p in sch.plans if p.condition.type_name == "windkessel")
    assert wk._fixed[4] is wk.condition.state["pressure"].base  # the live capacitor column



class _CountingOutlet(NodeCondition):
    """A transmissive outlet with the outflow volume ``V`` as lumped state, advanced in place."""

    type_name = "counting-outlet-test"
    ends = (1, 1)
    parameters = {}
    state_names = ("V",)

    def solve(self, tr):
        return tr.v_A, tr.v_u

    def advance(self, tr, F_A, dt):
        self.state["V"] += dt * (tr.orientation[:, 0] * F_A[:, 0])


class _RebindingOutlet(_CountingOutlet):
    """The same, binding a new array to ``V`` at every advance (allowed in a user condition)."""

    type_name = "rebinding-outlet-test"

    def advance(self, tr, F_A, dt):
        self.state["V"] = self.state["V"] + dt * (tr.orientation[:, 0] * F_A[:, 0])


@pytest.mark.parametrize("stepping", ["heun", "hancock"])
def test_lumped_state_bound_anew_in_advance_is_saved_and_restored(stepping):
    """The second-order steps undo their trial advances of the lumped state also where a
    condition's ``advance`` binds a new array: in place and rebinding give the same volume."""
    from conftest import chain
    from vesselnet.nodes import register

    for cls in (_CountingOutlet, _RebindingOutlet):
        register(cls)
    volumes = []
    for outlet in ("counting-outlet-test", "rebinding-outlet-test"):
        doc = chain([{"type": "inflow", "flow": {"expression": "10*sin(6.28*t)"}}, outlet],
                    cells=20)
        net = vesselnet.load_network(dict(doc, solver={"order": 2, "stepping": stepping}))
        lay = Layout(net)
        sch = make_scheme(lay, net.solver)
        cond = next(p.condition for p in sch.plans if p.condition.type_name == outlet)
        U = lay.initial_state()
        sch.initialise(U)
        t = 0.0
        for _ in range(200):
            dt, _ = sch.step(U, t, 1e9)
            t += dt
        volumes.append(float(cond.state["V"][0]))
    assert volumes[1] == volumes[0] != 0.0
