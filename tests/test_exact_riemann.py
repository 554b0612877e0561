"""Tests of the standalone exact Riemann solver ``tests/exact_riemann.py``.

CGS units throughout: rho = 1 g/cm^3, R0 = 0.5 cm, A0 = pi R0^2,
beta = E h0 sqrt(pi) / A0 with E = 3e6 dyn/cm^2, h0 = 0.05 cm.
"""

from __future__ import annotations

import numpy as np
import pytest

try:
    from exact_riemann import ExactRiemann, riemann_solution
except ImportError:  # pragma: no cover - if tests/ becomes a package
    from tests.exact_riemann import ExactRiemann, riemann_solution

RHO = 1.0
R0 = 0.5
A0 = np.pi * R0**2
E, H0 = 3.0e6, 0.05
BETA = E * H0 * np.sqrt(np.pi) / A0
A_CATH = np.pi * 0.1**2

DAM = (1.1 * A0, 0.0, 0.9 * A0, 0.0)         # 1-rarefaction + 2-shock
DAM_MIRROR = (0.9 * A0, 0.0, 1.1 * A0, 0.0)  # 1-shock + 2-rarefaction
TWO_RARE = (A0, -100.0, A0, 100.0)           # two rarefactions
TWO_SHOCK = (A0, 100.0, A0, -100.0)          # two shocks
STRONG = (2.0 * A0, 150.0, 0.5 * A0, -50.0)  # strong, asymmetric
PROBLEMS = [DAM, DAM_MIRROR, TWO_RARE, TWO_SHOCK, STRONG]
CATHETERS = [0.0, A_CATH]


def solver(A_c=0.0):
    return ExactRiemann(RHO, BETA, A0, A_c)


def _rh_residuals(S, sol, family):
    """Relative RH residuals (mass, momentum) of the shock of ``family``."""
    s = sol.shock_speeds[family]
    if family == 0:
        Aa, ua, Ab, ub = sol.A_L, sol.u_L, sol.A_star, sol.u_star
    else:
        Aa, ua, Ab, ub = sol.A_star, sol.u_star, sol.A_R, sol.u_R
    Fa = S.flux(Aa, ua)
    Fb = S.flux(Ab, ub)
    r_mass = s * (Ab - Aa) - (Fb[0] - Fa[0])
    r_mom = s * (ub - ua) - (Fb[1] - Fa[1])
    sc_mass = abs(s) * max(Aa, Ab) + abs(Fa[0]) + abs(Fb[0])
    sc_mom = abs(s) * max(abs(ua), abs(ub)) + abs(Fa[1]) + abs(Fb[1]) + S.beta * np.sqrt(max(Aa, Ab)) / S.rho
    return abs(r_mass) / sc_mass, abs(r_mom) / sc_mom


# ----------------------------------------------------------------------
# constitutive pieces
# ----------------------------------------------------------------------
@pytest.mark.parametrize("A_c", CATHETERS)
def test_riemann_integral_closed_form_matches_quadrature(A_c):
    S = solver(A_c)
    A = np.array([1e-6, 0.1, 0.5, 1.0, 2.0, 5.0]) * A0
    closed = S.riemann_integral(A)
    numeric = S.riemann_integral(A, method="quad")
    np.testing.assert_allclose(closed, numeric, rtol=1e-11)
    if A_c == 0.0:
        np.testing.assert_allclose(closed, 4.0 * S.wave_speed(A), rtol=1e-14)
    # dW/dA = c/A
    h = 1e-6 * A0
    dW = (S.riemann_integral(A0 + h) - S.riemann_integral(A0 - h)) / (2 * h)
    assert dW == pytest.approx(S.wave_speed(A0) / A0, rel=1e-8)


def test_wave_speed_definition():
    for A_c in CATHETERS:
        S = solver(A_c)
        A = np.linspace(0.3, 2.0, 7) * A0
        h = 1e-7 * A0
        dp = (S.pressure(A + h) - S.pressure(A - h)) / (2 * h)
        np.testing.assert_allclose(S.wave_speed(A) ** 2, A * dp / RHO, rtol=1e-7)


# ----------------------------------------------------------------------
# wave structure, RH, Lax, invariants
# ----------------------------------------------------------------------
@pytest.mark.parametrize("A_c", CATHETERS)
def test_expected_wave_types(A_c):
    S = solver(A_c)
    assert S.solve(*DAM).wave_types == ("rarefaction", "shock")
    assert S.solve(*DAM_MIRROR).wave_types == ("shock", "rarefaction")
    assert S.solve(*TWO_RARE).wave_types == ("rarefaction", "rarefaction")
    assert S.solve(*TWO_SHOCK).wave_types == ("shock", "shock")
    sol = S.solve(*DAM)
    assert 0.9 * A0 < sol.A_star < 1.1 * A0 and sol.u_star > 0


@pytest.mark.parametrize("A_c", CATHETERS)
@pytest.mark.parametrize("prob", PROBLEMS)
def test_middle_state_consistent_from_both_sides(A_c, prob):
    S = solver(A_c)
    sol = S.solve(*prob)
    uL = sol.u_L - S.wave_function(sol.A_star, sol.A_L)
    uR = sol.u_R + S.wave_function(sol.A_star, sol.A_R)
    assert abs(uL - uR) <= 1e-10 * (abs(sol.u_star) + S.wave_speed(sol.A_star))


@pytest.mark.parametrize("A_c", CATHETERS)
@pytest.mark.parametrize("prob", PROBLEMS)
def test_rankine_hugoniot_and_lax(A_c, prob):
    S = solver(A_c)
    sol = S.solve(*prob)
    lam_L = S.eigenvalues(sol.A_L, sol.u_L)
    lam_s = S.eigenvalues(sol.A_star, sol.u_star)
    lam_R = S.eigenvalues(sol.A_R, sol.u_R)
    n_shocks = 0
    for fam in (0, 1):
        if sol.wave_types[fam] != "shock":
            continue
        n_shocks += 1
        r_mass, r_mom = _rh_residuals(S, sol, fam)
        assert r_mass < 1e-10 and r_mom < 1e-10
        s = sol.shock_speeds[fam]
        if fam == 0:
            assert sol.A_star > sol.A_L
            assert lam_s[0] < s < lam_L[0]  # Lax: 1-characteristics enter the shock
            assert s < lam_s[1]
        else:
            assert sol.A_star > sol.A_R
            assert lam_R[1] < s < lam_s[1]
            assert lam_s[0] < s
    if prob in (DAM, DAM_MIRROR):
        assert n_shocks == 1
    if prob == TWO_SHOCK:
        assert n_shocks == 2


def test_rh_is_specific_to_conservative_u_form():
    """The computed shock does *not* satisfy RH of the (A, Q = A u) form."""
    S = solver()
    sol = S.solve(*DAM)
    s = sol.shock_speeds[1]
    Q_s, Q_R = sol.A_star * sol.u_star, sol.A_R * sol.u_R

    def fq(A, Q):
        return Q**2 / A + BETA / (3 * RHO) * A**1.5

    res = s * (Q_s - Q_R) - (fq(sol.A_star, Q_s) - fq(sol.A_R, Q_R))
    assert abs(res) / abs(fq(sol.A_star, Q_s) - fq(sol.A_R, Q_R)) > 1e-5


@pytest.mark.parametrize("A_c", CATHETERS)
@pytest.mark.parametrize("prob", [DAM, DAM_MIRROR, TWO_RARE, STRONG])
def test_riemann_invariants_constant_in_fans(A_c, prob):
    S = solver(A_c)
    sol = S.solve(*prob)
    checked = 0
    for fam in (0, 1):
        if sol.wave_types[fam] != "rarefaction":
            continue
        a, b = sol.speeds[fam]
        assert a < b
        xi = np.linspace(a, b, 41)[1:-1]
        A, u = sol.sample(xi)
        c = S.wave_speed(A)
        W = S.riemann_integral(A)
        if fam == 0:
            inv = u + W
            ref = sol.u_L + S.riemann_integral(sol.A_L)
            np.testing.assert_allclose(u - c, xi, rtol=0, atol=1e-9 * np.max(np.abs(xi)))
            assert np.all(np.diff(A) < 0)
        else:
            inv = u - W
            ref = sol.u_R - S.riemann_integral(sol.A_R)
            np.testing.assert_allclose(u + c, xi, rtol=0, atol=1e-9 * np.max(np.abs(xi)))
            assert np.all(np.diff(A) > 0)
        np.testing.assert_allclose(inv, ref, rtol=0, atol=1e-10 * np.max(np.abs(W)))
        # the fan is continuous with the adjacent constant states
        Ae, ue = sol.sample(np.array([a, np.nextafter(b, -np.inf), b]))
        outer = (sol.A_L, sol.u_L) if fam == 0 else (sol.A_star, sol.u_star)
        inner = (sol.A_star, sol.u_star) if fam == 0 else (sol.A_R, sol.u_R)
        assert Ae[0] == pytest.approx(outer[0], rel=1e-9) and Ae[1] == pytest.approx(inner[0], rel=1e-9)
        assert ue[0] == pytest.approx(outer[1], abs=1e-7) and ue[1] == pytest.approx(inner[1], abs=1e-7)
        checked += 1
    assert checked >= 1


@pytest.mark.parametrize("A_c", CATHETERS)
@pytest.mark.parametrize("prob", PROBLEMS)
def test_mirror_symmetry(A_c, prob):
    S = solver(A_c)
    A_L, u_L, A_R, u_R = prob
    sol = S.solve(A_L, u_L, A_R, u_R)
    mir = S.solve(A_R, -u_R, A_L, -u_L)
    assert mir.A_star == pytest.approx(sol.A_star, rel=1e-12)
    assert mir.u_star == pytest.approx(-sol.u_star, abs=1e-9)
    assert mir.wave_types == sol.wave_types[::-1]
    rng = np.random.default_rng(1)
    xi = rng.uniform(-700.0, 700.0, 2001)
    A1, u1 = sol.sample(xi)
    A2, u2 = mir.sample(-xi)
    np.testing.assert_allclose(A2, A1, rtol=1e-10)
    np.testing.assert_allclose(u2, -u1, rtol=0, atol=1e-8)


@pytest.mark.parametrize("A_c", CATHETERS)
@pytest.mark.parametrize("state", [(A0, 0.0), (1.3 * A0, 57.0), (0.6 * A0, -120.0)])
def test_trivial_problem_constant(A_c, state):
    S = solver(A_c)
    sol = S.solve(state[0], state[1], state[0], state[1])
    assert sol.A_star == pytest.approx(state[0], rel=1e-12)
    assert sol.u_star == pytest.approx(state[1], abs=1e-9)
    A, u = sol.sample(np.linspace(-2000, 2000, 301))
    np.testing.assert_allclose(A, state[0], rtol=1e-12)
    np.testing.assert_allclose(u, state[1], rtol=0, atol=1e-9)


@pytest.mark.parametrize("A_c", CATHETERS)
def test_vacuum(A_c):
    S = solver(A_c)
    sol = S.solve(A0, -2000.0, A0, 2000.0)
    assert sol.vacuum and sol.A_star == 0.0
    A, u = sol.sample(np.array([-1.0, 0.0, 1.0]))
    np.testing.assert_array_equal(A, 0.0)
    np.testing.assert_allclose(u, [-1.0, 0.0, 1.0])
    A, u = sol.sample(np.linspace(*sol.speeds[0], 50)[1:-1])
    assert np.all((A > 0) & (A < A0)) and np.all(np.diff(A) < 0)


def test_riemann_solution_wrapper():
    x = np.linspace(-1.0, 1.0, 201)
    x0, t = 0.1, 1e-3
    A, u = riemann_solution(x, t, x0, DAM[:2], DAM[2:], RHO, BETA, A0, A_c=A_CATH)
    sol = ExactRiemann(RHO, BETA, A0, A_CATH).solve(*DAM)
    A2, u2 = sol.sample((x - x0) / t)
    np.testing.assert_array_equal(A, A2)
    np.testing.assert_array_equal(u, u2)
    A, u = riemann_solution(x, 0.0, x0, DAM[:2], DAM[2:], RHO, BETA, A0)
    np.testing.assert_array_equal(A, np.where(x < x0, DAM[0], DAM[2]))


# ----------------------------------------------------------------------
# independent check: first-order Rusanov finite volumes on (A, u)
# ----------------------------------------------------------------------
def rusanov(N, T, left, right, A_c, L=1.0, cfl=0.9):
    """First-order Rusanov FV solution of the (A, u) system on [-L, L]."""
    dx = 2 * L / N
    xc = -L + (np.arange(N) + 0.5) * dx
    K = np.sqrt(BETA / (2 * RHO))
    A = np.where(xc < 0, left[0], right[0]).astype(float)
    u = np.where(xc < 0, left[1], right[1]).astype(float)
    t = 0.0
    while t < T:
        Ag, ug = np.pad(A, 1, mode="edge"), np.pad(u, 1, mode="edge")
        c = K * np.sqrt(Ag) * (Ag + A_c) ** -0.25
        F1, F2 = Ag * ug, 0.5 * ug**2 + BETA * (np.sqrt(Ag + A_c) - np.sqrt(A0)) / RHO
        a = np.maximum(np.abs(ug[:-1]) + c[:-1], np.abs(ug[1:]) + c[1:])
        dt = min(cfl * dx / a.max(), T - t)
        G1 = 0.5 * (F1[:-1] + F1[1:]) - 0.5 * a * (Ag[1:] - Ag[:-1])
        G2 = 0.5 * (F2[:-1] + F2[1:]) - 0.5 * a * (ug[1:] - ug[:-1])
        A = A - dt / dx * (G1[1:] - G1[:-1])
        u = u - dt / dx * (G2[1:] - G2[:-1])
        t += dt
    return xc, dx, A, u


def _l1_errors(prob, A_c, Ns, T=1.2e-3):
    """L1 errors of (A, u), relative to the L1 norm of (exact - initial)."""
    sol = ExactRiemann(RHO, BETA, A0, A_c).solve(*prob)
    errs, scale = [], None
    for N in Ns:
        xc, dx, A, u = rusanov(N, T, prob[:2], prob[2:], A_c)
        sub = (np.arange(8) + 0.5) / 8 - 0.5  # exact cell averages by sub-sampling
        Ae, ue = sol.sample(((xc[:, None] + sub * dx) / T))
        Ae, ue = Ae.mean(axis=1), ue.mean(axis=1)
        if scale is None:  # L1 size of the wave pattern, to normalise errors
            A_init = np.where(xc < 0, prob[0], prob[2])
            u_init = np.where(xc < 0, prob[1], prob[3])
            scale = (np.sum(np.abs(Ae - A_init)) * dx, np.sum(np.abs(ue - u_init)) * dx)
        errs.append((np.sum(np.abs(A - Ae)) * dx / scale[0], np.sum(np.abs(u - ue)) * dx / scale[1]))
    return np.array(errs)


@pytest.mark.parametrize("prob,A_c", [(DAM, 0.0), (DAM, A_CATH), (TWO_RARE, 0.0)])
def test_rusanov_converges_to_exact(prob, A_c):
    Ns = [500, 1000, 2000, 4000]
    errs = _l1_errors(prob, A_c, Ns)
    orders = np.log2(errs[:-1] / errs[1:])
    assert np.all(np.diff(errs[:, 0]) < 0) and np.all(np.diff(errs[:, 1]) < 0)
    assert np.all(orders > 0.5) and np.all(orders < 1.1), orders
    # on the finest grid the error is < 2% of the L1 size of the wave pattern
    assert np.all(errs[-1] < 0.02), errs[-1]
