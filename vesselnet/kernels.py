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
area_from_pressure = jit(model.area_from_pressure)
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
def area_jump(Al, Ar, pl, pr, i, j, A0, beta, A_c, p_ext):
    """Area difference that the central flux diffuses across the face between cells i and j.

    Where the tube law is the same on both sides this is ``Ar - Al``.  Where it
    differs (taper, property jump inside a vessel) it is the difference of the
    areas the two pressures give with the face's mean properties, so that a
    state at rest (uniform pressure, no flow) has no numerical flux.
    """
    if A0[i] == A0[j] and beta[i] == beta[j] and A_c[i] == A_c[j] and p_ext[i] == p_ext[j]:
        return Ar - Al
    a0 = 0.5 * (A0[i] + A0[j])
    b = 0.5 * (beta[i] + beta[j])
    ac = 0.5 * (A_c[i] + A_c[j])
    pe = 0.5 * (p_ext[i] + p_ext[j])
    return area_from_pressure(pr, a0, b, ac, pe) - area_from_pressure(pl, a0, b, ac, pe)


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
        dA = area_jump(A[i], A[i + 1], p[i], p[i + 1], i, i + 1, A0, beta, A_c, p_ext)
        a = 0.5 * (f[0, i] + f[0, i + 1]) - h * dA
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


@jit
def limited_slope(dl, dr, limiter):
    """Limited slope from the left and right differences; ``limiter`` 0: minmod, 1: MC."""
    if dl * dr <= 0.0:
        return 0.0
    if limiter == 0:
        return dl if abs(dl) < abs(dr) else dr
    s = 1.0 if dl > 0.0 else -1.0
    return s * min(2.0 * abs(dl), 2.0 * abs(dr), 0.5 * abs(dl + dr))


@jit
def reconstruct(U, A0, beta, A_c, p_ext, first, last, limiter, UL, UR):
    """MUSCL face values of ``(A, u, w)`` from limited slopes of ``(p, u, w)``.

    Pressure is reconstructed instead of area so that a state at rest (uniform
    pressure, any taper or property jump) stays exactly at rest.  Cells at a
    vessel end use the one-sided difference towards the interior (so that node
    conditions get second-order traces); a face area that would not be positive
    falls back to the cell average.
    """
    n = U.shape[1]
    for i in range(n):
        p = pressure(U[0, i], A0[i], beta[i], A_c[i], p_ext[i])
        for k in range(3):
            q = p if k == 0 else U[k, i]
            if first[i] and last[i]:
                s = 0.0
            elif first[i] or last[i]:
                j = i + 1 if first[i] else i - 1
                qj = pressure(U[0, j], A0[j], beta[j], A_c[j], p_ext[j]) if k == 0 else U[k, j]
                s = (qj - q) if first[i] else (q - qj)
            else:
                if k == 0:
                    ql = pressure(U[0, i - 1], A0[i - 1], beta[i - 1], A_c[i - 1], p_ext[i - 1])
                    qr = pressure(U[0, i + 1], A0[i + 1], beta[i + 1], A_c[i + 1], p_ext[i + 1])
                else:
                    ql = U[k, i - 1]
                    qr = U[k, i + 1]
                s = limited_slope(q - ql, qr - q, limiter)
            if k == 0:
                aL = area_from_pressure(p - 0.5 * s, A0[i], beta[i], A_c[i], p_ext[i])
                aR = area_from_pressure(p + 0.5 * s, A0[i], beta[i], A_c[i], p_ext[i])
                if aL > 0.0 and aR > 0.0:
                    UL[0, i] = aL
                    UR[0, i] = aR
                else:
                    UL[0, i] = U[0, i]
                    UR[0, i] = U[0, i]
            else:
                UL[k, i] = q - 0.5 * s
                UR[k, i] = q + 0.5 * s


@jit
def _physical(U, A0, beta, A_c, p_ext, rho, p, f):
    for i in range(U.shape[1]):
        p[i] = pressure(U[0, i], A0[i], beta[i], A_c[i], p_ext[i])
        f[0, i] = U[0, i] * U[1, i]
        f[1, i] = energy_flux(U[1, i], p[i], rho)
        f[2, i] = 0.5 * U[2, i] * U[2, i]


@jit
def face_fluxes(UL, UR, A0, beta, A_c, p_ext, rho, lam, pL, pR, fL, fR, FL, FR):
    """Central fluxes between the right face of cell ``j`` and the left face of ``j+1``.

    Also fills the physical fluxes ``fL, fR`` and pressures ``pL, pR`` of the
    face values (the traces handed to node conditions).
    """
    _physical(UL, A0, beta, A_c, p_ext, rho, pL, fL)
    _physical(UR, A0, beta, A_c, p_ext, rho, pR, fR)
    h = 0.5 * lam
    for i in range(UL.shape[1] - 1):
        for k in range(3):
            if k == 0:
                dq = area_jump(UR[0, i], UL[0, i + 1], pR[i], pL[i + 1], i, i + 1,
                               A0, beta, A_c, p_ext)
            else:
                dq = UL[k, i + 1] - UR[k, i]
            F = 0.5 * (fR[k, i] + fL[k, i + 1]) - h * dq
            FR[k, i] = F
            FL[k, i + 1] = F


@jit
def gather_faces(UL, UR, fL, fR, pL, pR, cell, orientation, out):
    """Traces at node ends: left-face values at vessel starts, right-face values at ends."""
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            if orientation[j, k] > 0:
                out[0, j, k] = UL[0, i]
                out[1, j, k] = UL[1, i]
                out[2, j, k] = UL[2, i]
                out[3, j, k] = fL[0, i]
                out[4, j, k] = fL[1, i]
                out[5, j, k] = pL[i]
            else:
                out[0, j, k] = UR[0, i]
                out[1, j, k] = UR[1, i]
                out[2, j, k] = UR[2, i]
                out[3, j, k] = fR[0, i]
                out[4, j, k] = fR[1, i]
                out[5, j, k] = pR[i]
