"""Boileau et al. (2015) benchmark 1, a single pulse in a reflection-free vessel, against linear theory.

The case card is ``reference-data/boileau2015-single-pulse/README.md``; the network,
the linear-theory reference (inviscid: the inlet pulse translated at ``c0``; viscous: the
linearised equations solved exactly by a shifted-contour FFT) and the peak detection are in
``examples/boileau_single_pulse.py``.  The test runs the vessel shortened to 2.5 m (the
STARFiSh working copy's length) at the benchmark's 1 mm cells; the full 10 m run is the
example's, its output is recorded in ``docs/orders.md``.

Second order, ``limiter: mc-smooth``, CFL 0.5: peak arrival times and amplitudes of p and Q at
x = 0, L/4, L/2, 3L/4, L within 1 % of linear theory, inviscid and viscous (measured: at most
0.22 % in time, 0.13 % in amplitude), and the viscous damping of the pressure peak within 1 %
of linear theory and of the README's weak-damping estimate ``exp(-kappa x / (2 c0))``.  At the
same cells the first-order scheme loses 6 % of the amplitude over 2.5 m, second order with
minmod 3.7 % and with MC 0.9 % (clipping of the smooth extremum).
"""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

import vesselnet

ROOT = Path(__file__).resolve().parents[1]
LENGTH = 2.5
TOL = 0.01


def _example():
    spec = importlib.util.spec_from_file_location("boileau_single_pulse",
                                                  ROOT / "examples" / "boileau_single_pulse.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


B = _example()


@pytest.fixture(scope="module")
def runs():
    out = {}
    for viscous in (False, True):
        out[viscous] = vesselnet.simulate(B.network(LENGTH, 1e-3, viscous, 2, "mc-smooth"))
    return out


def test_case_card_values():
    assert B.BETA == pytest.approx(4.513517e6, rel=1e-6)
    assert B.C0 == pytest.approx(6.1721, rel=1e-4)
    assert B.Z0 == pytest.approx(2.0629e7, rel=1e-4)
    assert B.KAPPA / (2 * B.C0) == pytest.approx(0.0679, rel=1e-3)  # README: exp(-0.0679 x)


def test_linear_reference():
    """The viscous solver reduces to the translated pulse without friction; damping as estimated."""
    t = np.linspace(0.0, 2.0, 4001)
    kappa = B.KAPPA
    try:
        B.KAPPA = 0.0
        p, Q = B.linear_reference(5.0, t, viscous=True)
    finally:
        B.KAPPA = kappa
    p0, Q0 = B.linear_reference(5.0, t, viscous=False)
    np.testing.assert_allclose(Q, Q0, rtol=0, atol=1e-9 * Q0.max())
    np.testing.assert_allclose(p, p0, rtol=0, atol=1e-9 * p0.max())
    assert B.peak(t, p0)[1] == pytest.approx(B.Z0 * 1e-6, rel=1e-5)  # README: about 20.6 Pa
    pv, Qv = B.linear_reference(5.0, t, viscous=True)
    ratio = B.peak(t, Qv)[1] / B.peak(t, Q0)[1]
    assert ratio == pytest.approx(math.exp(-0.0679 * 5.0), rel=2e-3)  # README: about 0.71


@pytest.mark.parametrize("viscous", [False, True], ids=["inviscid", "viscous"])
def test_peaks_within_one_percent_of_linear_theory(runs, viscous, record_property):
    rows = B.compare(runs[viscous], viscous)
    assert len(rows) == 10  # p and Q at five stations
    errors = []
    for x, q, t_ref, t_num, a_ref, a_num in rows:
        errors.append((x, q, (t_num - t_ref) / t_ref, (a_num - a_ref) / a_ref))
    record_property("errors", errors)
    for x, q, et, ea in errors:
        assert abs(et) <= TOL and abs(ea) <= TOL, (x, q, et, ea)


def test_viscous_damping(runs):
    rows = [r for r in B.compare(runs[True], True) if r[1] == "p"]
    a0_num, a0_ref = rows[0][5], rows[0][4]
    for x, q, t_ref, t_num, a_ref, a_num in rows[1:]:
        damping = a_num / a0_num
        assert damping == pytest.approx(a_ref / a0_ref, rel=TOL), x
        assert damping == pytest.approx(math.exp(-B.KAPPA * x / (2 * B.C0)), rel=TOL), x
    # the viscous pulse is really damped: 16 % over 2.5 m
    assert rows[-1][5] / a0_num < 0.86


@pytest.mark.parametrize("viscous", [False, True], ids=["inviscid", "viscous"])
def test_hancock_peaks_within_one_percent(viscous, record_property):
    """The one-stage scheme (``stepping: hancock``, CFL 0.9, mc-smooth): measured at most 0.16 %
    (inviscid) and 0.22 % (viscous) in time and amplitude."""
    res = vesselnet.simulate(B.network(LENGTH, 1e-3, viscous, 2, "mc-smooth", stepping="hancock"))
    assert res.stats["steps"] < 4000  # CFL 0.9: 3535 steps (Heun at CFL 0.5: about 6400)
    worst = 0.0
    for x, q, t_ref, t_num, a_ref, a_num in B.compare(res, viscous):
        worst = max(worst, abs(t_num - t_ref) / t_ref, abs(a_num - a_ref) / a_ref)
    record_property("worst", worst)
    assert worst <= TOL, worst


def test_first_order_misses_the_amplitude_at_one_millimetre():
    res = vesselnet.simulate(B.network(LENGTH, 1e-3, False, 1))
    x, q, t_ref, t_num, a_ref, a_num = [r for r in B.compare(res) if r[1] == "p"][-1]
    assert (a_ref - a_num) / a_ref > 0.03  # 6 % numerical damping over 2.5 m
