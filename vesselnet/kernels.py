"""Compiled kernels of the time step (numba).

The formulas are not repeated here: the tube law and fluxes of
:mod:`vesselnet.model` are compiled as they are (they are written to work on
scalars and arrays), and the kernels only arrange the loops over the flat cell
array.  Every kernel is cached on disk (``cache=True``); the first call of a
fresh installation compiles them (a few seconds, reported by the benchmark).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from . import model

__all__ = ["jit", "speed", "interior_fluxes", "update", "gather", "scatter"]


def jit(func):
    """Compile ``func`` with numba in the project's settings (nopython, cached)."""
    return njit(cache=True, fastmath=False, error_model="numpy")(func)


pressure = jit(model.pressure)
wave_speed = jit(model.wave_speed)
energy_flux = jit(model.energy_flux)


@jit
def speed(A, u, w, beta, A_c, catheter, rho):
    """``max(|u| + c, |w|)`` over all cells; NaN if any state is NaN."""
    lam = 0.0
    for i in range(A.size):
        s = abs(u[i]) + wave_speed(A[i], beta[i], A_c[i], rho)
        if catheter[i]:
            s = max(s, abs(w[i]))
        if not s <= lam:  # also catches NaN
            lam = s
            if np.isnan(s):
                return s
    return lam


@jit
def interior_fluxes(A, u, w, A0, beta, A_c, p_ext, rho, lam, p, f, FL, FR):
    """Physical fluxes ``f`` (rows A, u, w), pressure ``p`` and central interior fluxes.

    ``FR[:, j]`` and ``FL[:, j+1]`` receive the flux between cells ``j`` and
    ``j+1``; the faces at vessel ends are overwritten by the node conditions.
    """
    n = A.size
    for i in range(n):
        p[i] = pressure(A[i], A0[i], beta[i], A_c[i], p_ext[i])
        f[0, i] = A[i] * u[i]
        f[1, i] = energy_flux(u[i], p[i], rho)
        f[2, i] = 0.5 * w[i] * w[i]
    h = 0.5 * lam
    for i in range(n - 1):
        a = 0.5 * (f[0, i] + f[0, i + 1]) - h * (A[i + 1] - A[i])
        b = 0.5 * (f[1, i] + f[1, i + 1]) - h * (u[i + 1] - u[i])
        c = 0.5 * (f[2, i] + f[2, i + 1]) - h * (w[i + 1] - w[i])
        FR[0, i] = a
        FR[1, i] = b
        FR[2, i] = c
        FL[0, i + 1] = a
        FL[1, i + 1] = b
        FL[2, i + 1] = c


@jit
def update(U, FL, FR, inv_dx, K_R, dt, out):
    """``out = U + dt (FL - FR) / dx`` (plus friction); index of the first bad cell or -1."""
    n = U.shape[1]
    bad = -1
    for i in range(n):
        r = dt * inv_dx[i]
        A = U[0, i] - r * (FR[0, i] - FL[0, i])
        uu = U[1, i] - r * (FR[1, i] - FL[1, i])
        if K_R[i] != 0.0:
            uu -= dt * K_R[i] * U[1, i] / U[0, i]
        ww = U[2, i] - r * (FR[2, i] - FL[2, i])
        out[0, i] = A
        out[1, i] = uu
        out[2, i] = ww
        if bad < 0 and not (A > 0.0 and np.isfinite(uu) and np.isfinite(ww)):
            bad = i
    return bad


@jit
def gather(U, f, p, cell, out):
    """Traces ``(A, u, w, v_A, v_u, p)`` of the cells ``cell`` (shape (nodes, ends)) into ``out``."""
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            out[0, j, k] = U[0, i]
            out[1, j, k] = U[1, i]
            out[2, j, k] = U[2, i]
            out[3, j, k] = f[0, i]
            out[4, j, k] = f[1, i]
            out[5, j, k] = p[i]


@jit
def scatter(FL, FR, cell, orientation, F_A, F_u, H):
    """Write end fluxes into the left (vessel start) or right (vessel end) face of their cell."""
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            if orientation[j, k] > 0:
                FL[0, i] = F_A[j, k]
                FL[1, i] = F_u[j, k]
                FL[2, i] = H[j, k]
            else:
                FR[0, i] = F_A[j, k]
                FR[1, i] = F_u[j, k]
                FR[2, i] = H[j, k]
