"""Tests of user-defined couplings (ResidualCoupling) through examples/occlusion_junction.py.

The stenosis of the example states mass, a static pressure loss
``p_0 - p_1 = K rho u|u|/2`` and closure (a) at both ends.  Checked: its
equations hold to round-off on random traces (any orientation), it is
consistent, ``K = 0`` is the built-in static junction with closure (a), the
example runs, and failures name the node, the time and the residual.
"""

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

import vesselnet
from vesselnet import model
from vesselnet.errors import SimulationError
from vesselnet.nodes import EndInfo, node_types, register
from vesselnet.nodes.base import EndTraces
from vesselnet.nodes.coupling import ResidualCoupling
from vesselnet.nodes.junction import Junction

ROOT = Path(__file__).resolve().parent.parent
RHO = 1.06


def example():
    """examples/occlusion_junction.py, imported once (it registers 'stenosis')."""
    name = "occlusion_junction"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, ROOT / "examples" / f"{name}.py")
        mod = importlib.util.module_from_spec(spec)
        sys.modules[name] = mod
        spec.loader.exec_module(mod)
    return sys.modules[name]


def random_traces(rng, n, m=2, catheter=False):
    shape = (n, m)
    A0 = rng.uniform(0.3, 1.0, shape)
    beta = rng.uniform(1e5, 6e5, shape)
    A_c = rng.uniform(0.01, 0.08, shape) if catheter else np.zeros(shape)
    p_ext = rng.uniform(-1e3, 1e3, shape)
    p = p_ext + rng.uniform(-1e4, 2e4, shape)
    A = model.area_from_pressure(p, A0, beta, A_c, p_ext)
    u = rng.uniform(-100, 100, shape)
    s = rng.choice([-1, 1], size=shape).astype(np.int64)
    lam = 1.3 * float((np.abs(u) + model.wave_speed(A, beta, A_c, RHO)).max())
    return EndTraces(A=A, u=u, w=np.zeros(shape), v_A=A * u, v_u=0.5 * u * u + p / RHO, p=p,
                     A0=A0, beta=beta, A_c=A_c, p_ext=p_ext, orientation=s,
                     catheter=np.full(shape, catheter), rho=RHO, lam=lam, t=0.125)


def build(cls, tr, **params):
    n, m = tr.A.shape
    ends = [[EndInfo(f"v{k}", int(tr.orientation[i, k]), bool(tr.catheter[i, k]))
             for k in range(m)] for i in range(n)]
    full = {k: list(v) if isinstance(v, (list, np.ndarray)) else [v] * n
            for k, v in params.items()}
    return cls([f"n{i}" for i in range(n)], full, ends)


def test_stenosis_is_registered_with_its_parameter():
    Stenosis = example().Stenosis
    assert node_types()["stenosis"] is Stenosis
    assert issubclass(Stenosis, ResidualCoupling)
    K = Stenosis.parameters["K"]
    assert K.minimum == 0 and K.required


@pytest.mark.parametrize("catheter", [False, True])
def test_stenosis_conditions_to_round_off(catheter):
    rng = np.random.default_rng(1)
    tr = random_traces(rng, 50, catheter=catheter)
    K = rng.uniform(0, 50, 50)
    cond = build(example().Stenosis, tr, K=K)
    F_A, F_u, H = cond.fluxes(tr)
    s = tr.orientation
    Ag = tr.A + s * (F_A - tr.v_A) / tr.lam
    ug = tr.u + s * (F_u - tr.v_u) / tr.lam
    p = model.pressure(Ag, tr.A0, tr.beta, tr.A_c, tr.p_ext)
    flow = (tr.lam * tr.A).max()
    # mass
    np.testing.assert_allclose((-s * F_A).sum(axis=1), 0.0, atol=1e-14 * flow)
    # pressure loss
    towards = -s * ug
    u = 0.5 * (towards[:, 0] - towards[:, 1])
    np.testing.assert_allclose(p[:, 0] - p[:, 1], 0.5 * K * RHO * u * np.abs(u), rtol=0,
                               atol=1e-11 * np.abs(p).max())
    # closure (a) at both ends
    np.testing.assert_allclose(F_A, Ag * ug, rtol=0, atol=1e-14 * flow)
    assert np.abs(K * u * np.abs(u)).max() > 100.0  # the loss term is not negligible
    np.testing.assert_array_equal(H, 0.5 * tr.w ** 2)


def test_K0_is_the_static_junction_with_closure_a():
    rng = np.random.default_rng(2)
    tr = random_traces(rng, 50, catheter=True)
    F_A, F_u, _ = build(example().Stenosis, tr, K=0.0).fluxes(tr)
    G_A, G_u, _ = build(Junction, tr, pressure="static", closure="mass").fluxes(tr)
    np.testing.assert_allclose(F_A, G_A, rtol=0, atol=1e-13 * (tr.lam * tr.A).max())
    np.testing.assert_allclose(F_u, G_u, rtol=0, atol=1e-13 * tr.lam ** 2)


def test_consistency():
    """Equilibrium traces satisfying the stenosis equations give sigma = 0."""
    rng = np.random.default_rng(3)
    tr = random_traces(rng, 30)
    tr.u *= 0.4
    s = tr.orientation
    K = rng.uniform(0, 10, 30)
    # end 1 carries the flow of end 0 (mass); its pressure follows from the loss law
    # (fixed point in u, which depends on A_1 through the flow)
    q0 = -s[:, 0] * tr.A[:, 0] * tr.u[:, 0]  # flow into the node from end 0
    A1 = tr.A[:, 1].copy()
    for _ in range(100):
        u1 = s[:, 1] * q0 / A1
        u = 0.5 * (-s[:, 0] * tr.u[:, 0] + s[:, 1] * u1)
        p1 = tr.p[:, 0] - 0.5 * K * RHO * u * np.abs(u)
        A1 = model.area_from_pressure(p1, tr.A0[:, 1], tr.beta[:, 1], tr.A_c[:, 1],
                                      tr.p_ext[:, 1])
    tr.A[:, 1], tr.u[:, 1] = A1, s[:, 1] * q0 / A1
    tr.p = model.pressure(tr.A, tr.A0, tr.beta, tr.A_c, tr.p_ext)
    tr.v_A, tr.v_u = tr.A * tr.u, 0.5 * tr.u ** 2 + tr.p / RHO
    tr.lam = 1.3 * float((np.abs(tr.u) + model.wave_speed(tr.A, tr.beta, tr.A_c, RHO)).max())
    cond = build(example().Stenosis, tr, K=K)
    sigma = cond.solve_sigma(tr)
    assert np.abs(sigma[:, :2]).max() <= 1e-12 * tr.A.max()
    assert np.abs(sigma[:, 2:]).max() <= 1e-12 * tr.lam
    F_A, F_u, _ = cond.fluxes(tr)
    np.testing.assert_allclose(F_A, tr.v_A, rtol=0, atol=1e-12 * (tr.lam * tr.A).max())
    np.testing.assert_allclose(F_u, tr.v_u, rtol=1e-12)


def test_permutation_symmetry():
    rng = np.random.default_rng(4)
    tr = random_traces(rng, 20)
    F_A, F_u, _ = build(example().Stenosis, tr, K=7.0).fluxes(tr)
    swapped = EndTraces(**{k: (v[:, ::-1] if isinstance(v, np.ndarray) else v)
                           for k, v in vars(tr).items()})
    G_A, G_u, _ = build(example().Stenosis, swapped, K=7.0).fluxes(swapped)
    np.testing.assert_allclose(G_A, F_A[:, ::-1], rtol=0, atol=1e-12 * (tr.lam * tr.A).max())
    np.testing.assert_allclose(G_u, F_u[:, ::-1], rtol=0, atol=1e-12 * tr.lam ** 2)


def test_example_runs(capsys):
    computed, predicted = example().main(K=10.0, cells=20, t_end=0.25)
    assert "pressure drop" in capsys.readouterr().out
    assert computed == pytest.approx(predicted, rel=0.02)
    assert computed > 1000.0


def test_yaml_validation_of_K():
    example()
    net = example().network(K=-1.0)
    with pytest.raises(vesselnet.ConfigError, match=r"nodes.narrowing.K: must be >= 0"):
        vesselnet.load_network(net)


def test_volume_conservation_in_a_run():
    example()
    from vesselnet.layout import Layout
    from vesselnet.simulation import make_scheme

    data = example().network(K=5.0, cells=20)
    data["nodes"]["inlet"] = {"type": "inflow", "flow": 0.0}
    data["nodes"]["outlet"] = {"type": "inflow", "flow": 0.0}
    data["vessels"][0]["initial"] = {"pressure": 2e4}
    net = vesselnet.load_network(data)
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    V0 = float((U[0] * lay.dx).sum())
    t = 0.0
    while t < 0.02:
        dt, _ = scheme.step(U, t, 0.02 - t)
        t += dt
    assert abs(float((U[0] * lay.dx).sum()) - V0) <= 1e-13 * V0
    assert np.abs(U[1]).max() > 1.0


class _NoRoot(ResidualCoupling):
    """Equations without solution: arctan(x) + 2 = 0 for the area parameter."""

    type_name = "test-no-root"
    ends = (2, 2)
    max_iterations = 8

    def residuals(self, ghost, tr):
        x = (ghost.A - tr.A) / tr.A
        return np.hstack([np.arctan(x) + 2.0, ghost.u - tr.u])


class _Underdetermined(ResidualCoupling):
    """Only mass and pressure: the Jacobian is singular."""

    type_name = "test-underdetermined"
    ends = (2, 2)

    def residuals(self, ghost, tr):
        mass = (-tr.orientation * ghost.v_A).sum(axis=1)
        dp = ghost.p[:, 0] - ghost.p[:, 1]
        zero = np.zeros_like(mass)
        return np.column_stack([mass, dp, zero, zero])


def test_non_convergence_names_node_time_and_residual():
    tr = random_traces(np.random.default_rng(5), 3)
    with pytest.raises(SimulationError) as info:
        build(_NoRoot, tr).fluxes(tr)
    text = str(info.value)
    assert text.startswith("node n0, t = 0.125:")
    assert "did not converge in 8 iterations" in text and "residual" in text


def test_singular_jacobian_is_reported():
    tr = random_traces(np.random.default_rng(6), 3)
    with pytest.raises(SimulationError, match=r"node n0, t = 0.125: .*singular Newton Jacobian"):
        build(_Underdetermined, tr).fluxes(tr)


def test_wrong_residual_shape_is_reported():
    class Bad(ResidualCoupling):
        type_name = "test-bad-shape"
        ends = (2, 2)

        def residuals(self, ghost, tr):
            return ghost.A

    tr = random_traces(np.random.default_rng(7), 2)
    with pytest.raises(ValueError, match=r"returned shape \(2, 2\), expected \(2, 4\)"):
        build(Bad, tr).fluxes(tr)


def test_minimal_docstring_example_is_the_static_junction():
    """The n-end static junction of the coupling module docstring, as a residual coupling."""

    class StaticJunctionA(ResidualCoupling):
        type_name = "test-junction-a"
        ends = (2, None)

        def residuals(self, ghost, tr):
            s = tr.orientation
            mass = (-s * ghost.v_A).sum(axis=1, keepdims=True)
            dp = ghost.p[:, 1:] - ghost.p[:, :1]
            closure = ghost.v_A - ghost.A * ghost.u
            return np.hstack([mass, dp, closure])

    tr = random_traces(np.random.default_rng(8), 20, m=4)
    F_A, F_u, _ = build(StaticJunctionA, tr).fluxes(tr)
    G_A, G_u, _ = build(Junction, tr, pressure="static", closure="mass").fluxes(tr)
    np.testing.assert_allclose(F_A, G_A, rtol=0, atol=1e-13 * (tr.lam * tr.A).max())
    np.testing.assert_allclose(F_u, G_u, rtol=0, atol=1e-13 * tr.lam ** 2)
    assert register  # the real registration is shown in examples/occlusion_junction.py


def test_docs_extending_code_runs(monkeypatch):
    """The Python blocks of docs/extending.md define working conditions."""
    import re

    from vesselnet.nodes import base

    registry = {k: v for k, v in base._BUILTIN.items() if k != "stenosis"}
    monkeypatch.setattr(base, "_BUILTIN", registry)  # keep the global registry clean
    text = (ROOT / "docs" / "extending.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 2
    namespace = {}
    for block in blocks:
        if block.lstrip().startswith("Param("):
            continue  # a listing of declarations, not a program
        exec(compile(block, "docs/extending.md", "exec"), namespace)
    ConstantFlow, Stenosis = namespace["ConstantFlow"], namespace["Stenosis"]
    assert registry["constant-flow"] is ConstantFlow and registry["stenosis"] is Stenosis
    rng = np.random.default_rng(9)
    tr = random_traces(rng, 10, m=1)
    Q = rng.uniform(-5, 5, 10)
    F_A, F_u, _ = build(ConstantFlow, tr, Q=Q).fluxes(tr)
    s = tr.orientation
    np.testing.assert_array_equal(F_A[:, 0], s[:, 0] * Q)
    Ag = tr.A + s * (F_A - tr.v_A) / tr.lam
    ug = tr.u + s * (F_u - tr.v_u) / tr.lam
    np.testing.assert_allclose(F_A, Ag * ug, rtol=0, atol=1e-13 * (tr.lam * tr.A).max())
    tr2 = random_traces(rng, 10)
    F_A, F_u, _ = build(Stenosis, tr2, K=3.0).fluxes(tr2)
    G_A, G_u, _ = build(example().Stenosis, tr2, K=3.0).fluxes(tr2)
    np.testing.assert_array_equal(F_A, G_A)


# -- a user condition that drives the catheter velocity (its own catheter_flux) ---------------
class _CatheterPump(vesselnet.nodes.NodeCondition):
    """Transparent for blood; feeds the catheter from a ghost velocity ``w = -100 cm/s``."""

    type_name = "test-catheter-pump"

    def solve(self, tr):
        return tr.v_A.copy(), tr.v_u.copy()

    def catheter_flux(self, tr):
        w_ghost = -100.0  # the central flux between the trace and the ghost
        return (0.25 * (tr.w ** 2 + w_ghost ** 2)
                - 0.5 * tr.lam * tr.orientation * (tr.w - w_ghost))


@pytest.mark.parametrize("order", [1, 2])
def test_a_node_can_set_a_resting_catheter_in_motion(monkeypatch, order):
    """A node's catheter flux moves ``w`` even where every ``w`` starts at zero (the schemes
    skip the catheter row while it is zero, but not at the node's end)."""
    from vesselnet.nodes import base

    vesselnet.node_types()  # the built-ins first: they must stay in the real registry
    monkeypatch.setattr(base, "_BUILTIN", dict(base._BUILTIN))
    register(_CatheterPump)

    def run(w0):
        doc = {"name": "pump", "units": "cgs", "blood": {"density": 1.0},
               "vessels": [{"name": "v", "from": "a", "to": "b", "length": 5.0, "radius": 0.5,
                            "wall": {"young_modulus": 3e6, "thickness": 0.05}, "cells": 60,
                            "catheter": {"radius": 0.1, "velocity": w0}}],
               "nodes": {"a": {"type": "test-catheter-pump"}, "b": {"type": "neumann"}},
               "initial": {"pressure": 0.0, "velocity": 0.0},
               "solver": {"order": order, "cfl": 0.5}, "run": {"t_end": 5e-4}}
        return vesselnet.simulate(vesselnet.load_network(doc)).states[-1]

    at_rest, barely_moving = run(0.0), run(1e-300)  # the second never skips the row
    assert np.abs(at_rest[2]).max() > 10.0
    np.testing.assert_allclose(at_rest, barely_moving, rtol=0, atol=1e-12)
