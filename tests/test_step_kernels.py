"""Pieces of the fused time step: the speed maximum, the tube law in roots and products, signal caching.

These are the parts the speed work of issue 5 added to the step; the step as a whole is
checked against the pre-optimisation results in ``test_speed_regression.py``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import vesselnet
from conftest import single_vessel
from vesselnet import kernels, model
from vesselnet.layout import Layout
from vesselnet.signals import CallableSignal
from vesselnet.simulation import make_scheme

speeds = st.lists(st.one_of(st.just(0.0), st.floats(0.0, 1e300), st.just(np.inf)), min_size=1,
                  max_size=300)


@settings(max_examples=200, deadline=None)
@given(speeds)
def test_maximum_of_speed_bits_is_the_maximum_speed(values):
    top = max(int(kernels.speed_bits(v)) for v in values)
    assert kernels.bits_speed(np.uint64(top)) == max(values)


with np.errstate(invalid="ignore"):
    DEFAULT_NAN = np.sqrt(-np.ones(1))[0]  # the processor's NaN (sign bit set on x86)


@pytest.mark.parametrize("nan", [np.nan, -np.nan, DEFAULT_NAN])
def test_speed_bits_of_nan_of_either_sign_lie_above_every_speed(nan):
    assert int(kernels.speed_bits(nan)) > int(kernels.speed_bits(np.inf))
    assert np.isnan(kernels.bits_speed(np.uint64(kernels.speed_bits(nan))))


@pytest.mark.parametrize("where", [0, 17, 49])
def test_second_order_speed_is_nan_where_a_state_is(where):
    net = vesselnet.load_network({**single_vessel(cells=50), "solver": {"order": 2}})
    scheme = make_scheme(Layout(net), net.solver)
    U = scheme.layout.initial_state()
    for nan in (np.nan, -np.nan, DEFAULT_NAN):
        U[1, where] = nan
        assert np.isnan(scheme._reconstruct(U))


@settings(max_examples=100, deadline=None)
@given(st.floats(1e-4, 10.0), st.floats(1e-3, 10.0), st.floats(1e3, 1e7), st.floats(0.0, 0.5),
       st.floats(-1e4, 1e4))
def test_tube_law_in_roots_is_the_tube_law(A, A0, beta, A_c, p_ext):
    """The kernels' form with ``sqrt(A0)`` kept per cell gives the model's values bit for bit."""
    p = model.pressure(A, A0, beta, A_c, p_ext)
    assert kernels.tube_pressure(np.sqrt(A + A_c), np.sqrt(A0), beta, p_ext) == p
    assert model.tube_pressure(np.sqrt(A + A_c), np.sqrt(A0), beta, p_ext) == p
    r = kernels.root_at_pressure(p, np.sqrt(A0), beta, p_ext)
    assert r * r - A_c == model.area_from_pressure(p, A0, beta, A_c, p_ext)


@settings(max_examples=200, deadline=None)
@given(st.floats(1e-6, 1e3), st.floats(1e2, 1e9), st.floats(0.5, 2.0))
def test_wave_speed_without_catheter_is_the_wave_speed(A, beta, rho):
    """The product form of the second-order reconstruction agrees with the model to round-off."""
    c = model.wave_speed(A, beta, 0.0, rho)
    k = beta / (2.0 * rho)
    for f in (model.wave_speed_no_catheter, kernels.wave_speed_no_catheter):
        assert f(np.sqrt(A), k) == pytest.approx(c, rel=4e-16, abs=0.0)


@settings(max_examples=200, deadline=None)
@given(st.floats(-5e4, 5e4), st.floats(-5e4, 5e4), st.floats(1e-3, 10.0), st.floats(1e4, 1e7),
       st.floats(0.0, 0.5), st.floats(-1e3, 1e3))
def test_law_area_jump_is_the_difference_of_the_areas(pl, pr, A0, beta, A_c, p_ext):
    """The difference-of-squares form is the difference of ``area_from_pressure`` (round-off of
    the areas), and exactly zero between equal pressures (a state at rest stays at rest)."""
    want = (model.area_from_pressure(pr, A0, beta, A_c, p_ext)
            - model.area_from_pressure(pl, A0, beta, A_c, p_ext))
    scale = max(abs(model.area_from_pressure(p, A0, beta, A_c, p_ext)) + A_c for p in (pl, pr))
    got = kernels.law_area_jump(pl, pr, A0, beta, A_c, p_ext)
    assert abs(got - want) <= 8e-16 * scale
    assert kernels.law_area_jump(pl, pl, A0, beta, A_c, p_ext) == 0.0


@pytest.mark.parametrize("catheter", [False, True])
def test_second_order_speed_comes_with_the_reconstruction(catheter):
    spec = single_vessel(cells=50)
    if catheter:  # the catheter cells take the wave speed with the catheter area
        spec["vessels"][0]["catheter"] = {"radius": 0.1, "velocity": 0.0}
    net = vesselnet.load_network({**spec, "solver": {"order": 2}})
    lay = Layout(net)
    scheme = make_scheme(lay, net.solver)
    U = lay.initial_state()
    U[1] = np.linspace(-300.0, 500.0, lay.size)
    assert scheme._reconstruct(U) == pytest.approx(scheme.speed(U), rel=4e-16, abs=0.0)
    if catheter:
        U[2] = np.linspace(-1e4, 2e4, lay.size)  # |w| is the fastest
        assert scheme._reconstruct(U) == scheme.speed(U) == 2e4
    U[1, 17] = np.nan
    assert np.isnan(scheme._reconstruct(U)) and np.isnan(scheme.speed(U))


def test_boundary_signals_are_evaluated_once_per_time():
    """A batch solved several times at one time (order 2) evaluates its signals once."""
    calls = []

    def flow(t):
        calls.append(t)
        return 5.0 + t

    doc = single_vessel(cells=10)
    doc["nodes"]["n0"] = {"type": "inflow", "flow": CallableSignal(flow)}
    lay = Layout(vesselnet.load_network(doc))
    inflow = next(b.condition for b in lay.batches if b.condition.type_name == "inflow")
    calls.clear()
    for t in (0.0, 0.0, 0.5, 0.5, 0.5, 0.25, 0.0):
        assert inflow.kernel_params(t)[0, 0] == 5.0 + t
    assert calls == [0.0, 0.5, 0.25, 0.0]


def test_kernel_cache_is_stamped_with_every_kernel_source(tmp_path, monkeypatch):
    """An edit of model.py, kernels.py or a node module invalidates every cached kernel."""
    import shutil

    from vesselnet import _cache

    locator = kernels.pressure._cache._impl.locator
    assert locator.get_source_stamp()[1] == _cache.SOURCE_FINGERPRINT
    package = Path(kernels.__file__).resolve().parent
    copy = tmp_path / "vesselnet"
    shutil.copytree(package, copy, ignore=shutil.ignore_patterns("__pycache__"))
    monkeypatch.setattr(_cache, "_PACKAGE", copy)
    assert _cache._fingerprint() == _cache.SOURCE_FINGERPRINT
    for name in ("model.py", "kernels.py", "nodes/junction.py"):
        original = (copy / name).read_text()
        (copy / name).write_text(original + "\n# edited\n")
        assert _cache._fingerprint() != _cache.SOURCE_FINGERPRINT, name
        (copy / name).write_text(original)
    (copy / "cli.py").write_text("# not compiled\n")  # not a kernel source
    assert _cache._fingerprint() == _cache.SOURCE_FINGERPRINT
