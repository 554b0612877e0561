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

__all__ = ["jit", "speed", "interior_fluxes", "central_flux", "central_fluxes", "update",
           "advance_cells", "gather", "scatter"]


def jit(func):
    """Compile ``func`` with numba in the project's settings (nopython, cached)."""
    return njit(cache=True, fastmath=False, error_model="numpy")(func)


pressure = jit(model.pressure)
wave_speed = jit(model.wave_speed)
area_from_pressure = jit(model.area_from_pressure)
energy_flux = jit(model.energy_flux)


@jit
def _cell_speed(A, u, w, beta, A_c, catheter, rho):
    """``|u| + c`` of a cell, and ``max(., |w|)`` where it carries a catheter (paper (20)).

    The helpers of the loops take scalars: array arguments of a nested call cost
    reference counting and stop the compiler from vectorising the loop.
    """
    s = abs(u) + wave_speed(A, beta, A_c, rho)
    if catheter:
        s = max(s, abs(w))
    return s


@jit
def mean_law_area_jump(pl, pr, A0l, A0r, betal, betar, A_cl, A_cr, p_extl, p_extr):
    """:func:`area_jump` where the tube laws left and right of a face differ: the areas of
    the two pressures with the face's mean properties (scalars)."""
    a0 = 0.5 * (A0l + A0r)
    b = 0.5 * (betal + betar)
    ac = 0.5 * (A_cl + A_cr)
    pe = 0.5 * (p_extl + p_extr)
    return area_from_pressure(pr, a0, b, ac, pe) - area_from_pressure(pl, a0, b, ac, pe)


@jit
def area_jump(Al, Ar, pl, pr, i, j, A0, beta, A_c, p_ext):
    """Area difference that the central flux diffuses across the face between cells i and j.

    Where the tube law is the same on both sides this is ``Ar - Al``.  Where it
    differs (taper, property jump inside a vessel) it is the difference of the
    areas the two pressures give with the face's mean properties
    (:func:`mean_law_area_jump`), so that a state at rest (uniform pressure, no
    flow) has no numerical flux.
    """
    if A0[i] == A0[j] and beta[i] == beta[j] and A_c[i] == A_c[j] and p_ext[i] == p_ext[j]:
        return Ar - Al
    return mean_law_area_jump(pl, pr, A0[i], A0[j], beta[i], beta[j], A_c[i], A_c[j],
                              p_ext[i], p_ext[j])


#: cells per block of :func:`interior_fluxes` (speeds are evaluated block-wise where needed)
SPEED_BLOCK = 128
#: relative margin of the speed bound of :func:`_below`
SPEED_MARGIN = 1e-6


@jit
def _below(A, u, w, beta, r, L, T, rho):
    """Whether the speed ``max(|u| + c, |w|)`` of a cell provably does not exceed ``L`` (cheaply).

    ``r = sqrt(A + A_c)`` and ``T = L (1 - SPEED_MARGIN)``.  With ``d = T - |u| > 0`` the
    test ``beta A <= d^2 2 rho r (1 - SPEED_MARGIN)`` is ``c^2 <= d^2 (1 - SPEED_MARGIN)``
    without the division and square root of the wave speed; the margin covers the
    round-off of both sides, so a cell that passes has a rounded ``|u| + c < T`` and
    ``|w| <= L``.  NaN or a non-positive area never passes.
    """
    d = T - abs(u)
    return ((A > 0.0) & (abs(w) <= L) & (d > 0.0)
            & (beta * A <= d * d * (2.0 * rho) * r * (1.0 - SPEED_MARGIN)))


@jit
def _fastest(A, u, w, beta, A_c, catheter, rho, fast, lam, j):
    """Exact maximum speed from ``(lam, j)`` (speed, cell) over the blocks flagged in ``fast``.

    Returns ``(lam, j)``; ``lam`` is NaN if a speed is NaN.
    """
    words = fast.view(np.uint64)
    per = SPEED_BLOCK // 8
    nan = False
    n = A.size
    for blk in range(words.size // per):
        any_fast = np.uint64(0)
        for k in range(blk * per, blk * per + per):
            any_fast |= words[k]
        if any_fast == 0:
            continue
        for i in range(blk * SPEED_BLOCK, min(n, blk * SPEED_BLOCK + SPEED_BLOCK)):
            s = _cell_speed(A[i], u[i], w[i], beta[i], A_c[i], catheter[i], rho)
            if s > lam:
                lam = s
                j = i
            elif not s <= lam:
                nan = True
    return (np.nan if nan else lam), j


@jit
def speed(A, u, w, beta, A_c, catheter, rho, ref, fast):
    """``max(|u| + c, |w|)`` over all cells (``|w|`` only where ``catheter``); NaN if any state is NaN.

    Exact; the wave speed is evaluated only where a cheap bound does not show
    that a cell is slower than the reference cell ``ref[0]`` (updated to the
    fastest cell), as in :func:`interior_fluxes`; ``fast`` is scratch (see there).
    """
    n = A.size
    j = ref[0] if ref[0] < n else 0
    lam = _cell_speed(A[j], u[j], w[j], beta[j], A_c[j], catheter[j], rho)
    T = lam * (1.0 - SPEED_MARGIN)
    for i in range(n):
        a = A[i]
        fast[i] = 0 if _below(a, u[i], w[i], beta[i], np.sqrt(a + A_c[i]), lam, T, rho) else 1
    lam, j = _fastest(A, u, w, beta, A_c, catheter, rho, fast, lam, j)
    ref[0] = j
    return lam


@jit
def _cell(A, u, w, A0, beta, A_c, p_ext, L, T, rho):
    """Pass-1 quantities of a cell: pressure, ``v_u``, and whether its speed may exceed ``L``."""
    pi = pressure(A, A0, beta, A_c, p_ext)
    # the same square root as in the pressure (the compiler computes it once)
    below = _below(A, u, w, beta, np.sqrt(A + A_c), L, T, rho)
    return pi, energy_flux(u, pi, rho), below


@jit
def interior_fluxes(U, A0, beta, A_c, p_ext, catheter, rho, fix, flags, p, f1, fast, D, old,
                    gidx, G):
    """Everything of a first-order step that is per cell before the node conditions.

    One pass over the cells gives the pressure ``p``, the physical flux ``f1 =
    u^2/2 + p/rho`` of the velocity equation (the other two, ``A u`` and
    ``w^2/2``, are recomputed where needed: cheaper than storing them), the
    area difference ``D[j] = A[j+1] - A[j]`` across the face ``j | j+1`` and
    a copy of the rows ``A, u`` of ``U`` in ``old`` (for
    :func:`advance_cells`).  On the runs ``fix[k, 0] <= j < fix[k, 1]`` where
    the tube law changes inside a vessel ``D`` is the taper-aware
    :func:`mean_law_area_jump`.  The traces ``(A, u, w, v_A, v_u, p)`` of the
    cells ``gidx[0]`` are gathered into the flat ``G`` at ``gidx[1] + row *
    gidx[2]`` (all node batches at once).

    Returns the relaxation speed ``lam = max(|u| + c, |w|)`` (20), NaN if a
    state is NaN.  It is exact, but the wave speed (a division and a square
    root per cell) is evaluated only in the blocks of ``SPEED_BLOCK`` cells
    that hold a cell whose speed may reach that of the reference cell
    ``flags[0]`` (the fastest cell of the previous call, updated here);
    elsewhere a cheap bound (:func:`_below`) shows that it does not.  ``fast``
    is scratch (``uint8``, zero, a whole number of blocks long).  ``flags[1]``
    is set to whether any catheter velocity ``w`` is not zero (else
    :func:`advance_cells` leaves the ``w`` row alone: it stays zero).
    """
    n = U.shape[1]
    A = U[0]
    u = U[1]
    w = U[2]
    A_old = old[0]
    u_old = old[1]
    j = flags[0] if flags[0] < n else 0
    lam = _cell_speed(A[j], u[j], w[j], beta[j], A_c[j], catheter[j], rho)
    T = lam * (1.0 - SPEED_MARGIN)
    moving = False
    for i in range(n - 1):
        # load first, store last: the loop vectorises
        a = A[i]
        v = u[i]
        ww = w[i]
        pi, hi, below = _cell(a, v, ww, A0[i], beta[i], A_c[i], p_ext[i], lam, T, rho)
        D[i] = A[i + 1] - a
        fast[i] = 0 if below else 1
        moving |= ww != 0.0
        p[i] = pi
        f1[i] = hi
        A_old[i] = a
        u_old[i] = v
    i = n - 1
    pi, hi, below = _cell(A[i], u[i], w[i], A0[i], beta[i], A_c[i], p_ext[i], lam, T, rho)
    fast[i] = 0 if below else 1
    moving |= w[i] != 0.0
    p[i] = pi
    f1[i] = hi
    A_old[i] = A[i]
    u_old[i] = u[i]
    lam, j = _fastest(A, u, w, beta, A_c, catheter, rho, fast, lam, j)
    flags[0] = j
    flags[1] = moving
    for k in range(fix.shape[0]):
        for i in range(fix[k, 0], fix[k, 1]):
            D[i] = mean_law_area_jump(p[i], p[i + 1], A0[i], A0[i + 1], beta[i], beta[i + 1],
                                      A_c[i], A_c[i + 1], p_ext[i], p_ext[i + 1])
    for q in range(gidx.shape[1]):
        i = gidx[0, q]
        b = gidx[1, q]
        st = gidx[2, q]
        G[b] = A[i]
        G[b + st] = u[i]
        G[b + 2 * st] = w[i]
        G[b + 3 * st] = A[i] * u[i]
        G[b + 4 * st] = f1[i]
        G[b + 5 * st] = p[i]
    return lam


@jit
def central_flux(fl, fr, dq, h):
    """The central (relaxation-limit) flux (17), ``(fl + fr)/2 - h dq`` with ``h = lam/2``.

    ``fl, fr`` are the physical fluxes left and right of the face and ``dq`` the
    jump of the conserved variable across it (for the area: :func:`area_jump`).
    """
    return 0.5 * (fl + fr) - h * dq


@jit
def conservative(q, FL, FR, r):
    """The conservative update (16) of one variable, ``q - r (FR - FL)`` with ``r = dt / dx``."""
    return q - r * (FR - FL)


@jit
def friction(un, u, A, K_R, dt):
    """Add the friction source ``-dt K_R u / A`` of the old state ``(A, u)`` to ``un`` (if ``K_R``)."""
    if K_R != 0.0:
        un -= dt * K_R * u / A
    return un


@jit
def _update_cell(A, u, w, FLA, FLu, FLw, FRA, FRu, FRw, inv_dx, K_R, dt):
    """The update (16) of a cell with friction: the new ``(A, u, w)``."""
    r = dt * inv_dx
    return (conservative(A, FLA, FRA, r), friction(conservative(u, FLu, FRu, r), u, A, K_R, dt),
            conservative(w, FLw, FRw, r))


@jit
def _admissible(A, uu, ww):
    """Positive area and finite velocities (without short-circuit: the loops stay vectorised)."""
    return (A > 0.0) & np.isfinite(uu) & np.isfinite(ww)


@jit
def _first_bad(U):
    for i in range(U.shape[1]):
        if not _admissible(U[0, i], U[1, i], U[2, i]):
            return i
    return -1


@jit
def update(U, FL, FR, inv_dx, K_R, dt, out):
    """``out = U + dt (FL - FR) / dx`` (plus friction); index of the first bad cell or -1."""
    n = U.shape[1]
    ok = True
    for i in range(n):
        A, uu, ww = _update_cell(U[0, i], U[1, i], U[2, i], FL[0, i], FL[1, i], FL[2, i],
                                 FR[0, i], FR[1, i], FR[2, i], inv_dx[i], K_R[i], dt)
        out[0, i] = A
        out[1, i] = uu
        out[2, i] = ww
        ok &= _admissible(A, uu, ww)
    return -1 if ok else _first_bad(out)


@jit
def central_fluxes(U, f1, D, lam, FL, FR):
    """Central fluxes (17) of every face ``j | j+1`` into ``FR[:, j]`` and ``FL[:, j+1]``.

    ``f1`` and ``D`` from :func:`interior_fluxes`; the faces between two
    vessels get a meaningless value (overwritten by the node fluxes).
    """
    h = 0.5 * lam
    A = U[0]
    u = U[1]
    w = U[2]
    for i in range(U.shape[1] - 1):
        FR[0, i] = central_flux(A[i] * u[i], A[i + 1] * u[i + 1], D[i], h)
        FR[1, i] = central_flux(f1[i], f1[i + 1], u[i + 1] - u[i], h)
        FR[2, i] = central_flux(0.5 * w[i] * w[i], 0.5 * w[i + 1] * w[i + 1], w[i + 1] - w[i], h)
    for k in range(3):
        L = FL[k]
        R = FR[k]
        for i in range(U.shape[1] - 1):
            L[i + 1] = R[i]


@jit
def advance_cells(U, f1, D, lam, dt, inv_dx, K_R, flags, ends, is_end, first, last, sidx, F, FL,
                  FR, old):
    """The first-order update (16) of every cell, in place, with the face fluxes on the fly.

    ``old`` holds the step-start rows ``A, u`` (from :func:`interior_fluxes`);
    the ``w`` row is copied here.  The caller restores ``U`` from ``old`` if the
    step fails.  Interior faces get the central flux (17) of the physical
    fluxes (``f1`` from :func:`interior_fluxes`, ``A u`` and ``w^2/2``
    recomputed) and ``D``, computed while updating -- the face arrays are not
    stored.  The node fluxes of end ``q`` (rows F_A, F_u, H at ``F[sidx[1, q] +
    row * sidx[2, q]]``) are written to the left face ``FL[:, sidx[0, q]]`` of
    its cell where ``sidx[3, q] > 0`` (vessel start), else to the right face
    ``FR``; the cells next to a node, ``ends`` (flagged ``is_end``, ``first`` /
    ``last``), are then updated with them.  Returns whether the new state is
    admissible (positive areas, finite values).

    Where :func:`interior_fluxes` found every ``w`` zero (``flags[1] == 0``) the
    ``w`` row is neither updated (it stays zero, exactly what the update would
    give up to the sign of zero) nor copied to ``old``.
    """
    n = U.shape[1]
    h = 0.5 * lam
    moving = flags[1] != 0
    A = U[0]
    u = U[1]
    w = U[2]
    Ao = old[0]
    uo = old[1]
    wo = old[2] if moving else w
    ok = True
    # one vectorised loop over the cells 1 .. n-2 for A and u, one for w; the cells next
    # to a node (among them 0 and n-1) get their node fluxes below
    for i in range(1, n - 1):
        r = dt * inv_dx[i]
        a0 = Ao[i - 1]
        a1 = Ao[i]
        a2 = Ao[i + 1]
        v0 = uo[i - 1]
        v1 = uo[i]
        v2 = uo[i + 1]
        an = conservative(a1, central_flux(a0 * v0, a1 * v1, D[i - 1], h),
                          central_flux(a1 * v1, a2 * v2, D[i], h), r)
        vn = friction(conservative(v1, central_flux(f1[i - 1], f1[i], v1 - v0, h),
                                   central_flux(f1[i], f1[i + 1], v2 - v1, h), r),
                      v1, a1, K_R[i], dt)
        A[i] = an
        u[i] = vn
        ok &= ((an > 0.0) & np.isfinite(vn)) | is_end[i]
    if moving:
        for i in range(n):
            wo[i] = w[i]
        for i in range(1, n - 1):
            w0 = wo[i - 1]
            w1 = wo[i]
            w2 = wo[i + 1]
            wn = conservative(w1, central_flux(0.5 * w0 * w0, 0.5 * w1 * w1, w1 - w0, h),
                              central_flux(0.5 * w1 * w1, 0.5 * w2 * w2, w2 - w1, h),
                              dt * inv_dx[i])
            w[i] = wn
            ok &= np.isfinite(wn) | is_end[i]
    for q in range(sidx.shape[1]):
        i = sidx[0, q]
        b = sidx[1, q]
        st = sidx[2, q]
        side = FL if sidx[3, q] > 0 else FR
        side[0, i] = F[b]
        side[1, i] = F[b + st]
        side[2, i] = F[b + 2 * st]
    for e in range(ends.size):
        i = ends[e]
        if not first[i]:
            FL[0, i] = central_flux(Ao[i - 1] * uo[i - 1], Ao[i] * uo[i], D[i - 1], h)
            FL[1, i] = central_flux(f1[i - 1], f1[i], uo[i] - uo[i - 1], h)
            FL[2, i] = central_flux(0.5 * wo[i - 1] * wo[i - 1], 0.5 * wo[i] * wo[i],
                                    wo[i] - wo[i - 1], h)
        if not last[i]:
            FR[0, i] = central_flux(Ao[i] * uo[i], Ao[i + 1] * uo[i + 1], D[i], h)
            FR[1, i] = central_flux(f1[i], f1[i + 1], uo[i + 1] - uo[i], h)
            FR[2, i] = central_flux(0.5 * wo[i] * wo[i], 0.5 * wo[i + 1] * wo[i + 1],
                                    wo[i + 1] - wo[i], h)
        an, vn, wn = _update_cell(Ao[i], uo[i], wo[i], FL[0, i], FL[1, i], FL[2, i],
                                  FR[0, i], FR[1, i], FR[2, i], inv_dx[i], K_R[i], dt)
        A[i] = an
        u[i] = vn
        if moving:
            w[i] = wn
    for e in range(ends.size):
        i = ends[e]
        ok &= _admissible(A[i], u[i], w[i])
    return ok


@jit
def catheter_passthrough(g, H):
    """``H = w^2/2`` at every end of a batch (traces ``g``): the catheter velocity passes through."""
    for j in range(H.shape[0]):
        for k in range(H.shape[1]):
            H[j, k] = 0.5 * g[2, j, k] * g[2, j, k]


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


# -- second order (MUSCL) ------------------------------------------------------------------
#
# Slopes are limited in the characteristic variables W+- = u +- p / z (z = rho c of the
# cell) of the linearised system in (p, u) -- componentwise limiting of (p, u) lets a
# Riemann problem grow new oscillations -- and the catheter velocity w by itself.  Face
# values are p +- s_p/2 (then A from the tube law, so rest states stay at rest across
# taper and property jumps), u +- s_u/2, w +- s_w/2.  An end cell (next to a node) first
# gets the one-sided difference towards the interior; :func:`limit_ends` then limits it
# against the node's ghost state (numerics.md section 5).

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
def _minmod(a, b):
    if a * b <= 0.0:
        return 0.0
    return a if abs(a) < abs(b) else b


@jit
def _char_slopes(dlp, dlu, drp, dru, z, limiter):
    """Slopes ``(s_p, s_u)`` limited in ``W+- = u +- p / z`` from left and right differences."""
    sP = limited_slope(dlu + dlp / z, dru + drp / z, limiter)
    sM = limited_slope(dlu - dlp / z, dru - drp / z, limiter)
    return 0.5 * z * (sP - sM), 0.5 * (sP + sM)


@jit
def _faces(U, pc, A0, beta, A_c, p_ext, i, sp, su, sw, UL, UR):
    """Face values of cell ``i`` from its slopes; cell average if a face area is not positive."""
    aL = area_from_pressure(pc[i] - 0.5 * sp, A0[i], beta[i], A_c[i], p_ext[i])
    aR = area_from_pressure(pc[i] + 0.5 * sp, A0[i], beta[i], A_c[i], p_ext[i])
    if aL > 0.0 and aR > 0.0:
        UL[0, i] = aL
        UR[0, i] = aR
    else:
        UL[0, i] = U[0, i]
        UR[0, i] = U[0, i]
    UL[1, i] = U[1, i] - 0.5 * su
    UR[1, i] = U[1, i] + 0.5 * su
    UL[2, i] = U[2, i] - 0.5 * sw
    UR[2, i] = U[2, i] + 0.5 * sw


@jit
def _interior_slopes(U, pc, i, z, limiter):
    """Limited slopes ``(s_p, s_u, s_w)`` of a cell ``i`` with neighbours ``i -+ 1``."""
    sp, su = _char_slopes(pc[i] - pc[i - 1], U[1, i] - U[1, i - 1],
                          pc[i + 1] - pc[i], U[1, i + 1] - U[1, i], z, limiter)
    sw = limited_slope(U[2, i] - U[2, i - 1], U[2, i + 1] - U[2, i], limiter)
    return sp, su, sw


@jit
def reconstruct(U, A0, beta, A_c, p_ext, rho, first, last, limiter, pc, S, UL, UR):
    """MUSCL face values ``UL, UR`` of ``(A, u, w)``; cell pressures ``pc``, slopes ``S``.

    ``S`` holds the slopes (per cell width) of ``p, u, w``.  Interior cells:
    limited in ``W+- = u +- p/(rho c)`` and ``w``.  Cells at a vessel end: the
    one-sided difference towards the interior, limited by minmod (in the same
    variables) against the slope of the interior neighbour -- a second-order
    extrapolation for smooth flow that does not extrapolate across a
    discontinuity one cell inside -- and later against the node by
    :func:`limit_ends`.  A one-cell vessel has zero slopes.
    """
    n = U.shape[1]
    for i in range(n):
        pc[i] = pressure(U[0, i], A0[i], beta[i], A_c[i], p_ext[i])
    for i in range(n):
        z = rho * wave_speed(U[0, i], beta[i], A_c[i], rho)
        if first[i] and last[i]:
            sp = 0.0
            su = 0.0
            sw = 0.0
        elif first[i] or last[i]:
            j = i + 1 if first[i] else i - 1
            sg = 1.0 if first[i] else -1.0
            dp = sg * (pc[j] - pc[i])
            du = sg * (U[1, j] - U[1, i])
            dw = sg * (U[2, j] - U[2, i])
            if first[j] or last[j]:  # two-cell vessel: the one-sided difference
                sp = dp
                su = du
                sw = dw
            else:
                zj = rho * wave_speed(U[0, j], beta[j], A_c[j], rho)
                np_, nu, nw = _interior_slopes(U, pc, j, zj, limiter)
                sP = _minmod(du + dp / z, nu + np_ / z)
                sM = _minmod(du - dp / z, nu - np_ / z)
                sp = 0.5 * z * (sP - sM)
                su = 0.5 * (sP + sM)
                sw = _minmod(dw, nw)
        else:
            sp, su, sw = _interior_slopes(U, pc, i, z, limiter)
        S[0, i] = sp
        S[1, i] = su
        S[2, i] = sw
        _faces(U, pc, A0, beta, A_c, p_ext, i, sp, su, sw, UL, UR)


@jit
def limit_ends(g, F_A, F_u, H, cell, orientation, first, last, U, pc, A0, beta, A_c, p_ext,
               rho, lam, S, UL, UR):
    """Limit the slope of every end cell of a node batch against the node's ghost state.

    ``g`` are the batch's traces (from the unlimited one-sided slopes) and
    ``F_A, F_u, H`` the fluxes the node condition returned for them.  The
    ghost state of an end is the intermediate state of the central flux
    between trace and ghost, ``q* = q + s (F - f(q)) / lam`` (on the
    half-Riemann lines, numerics.md section 2).  The end cell's slope is then
    limited by minmod against ``2 s (q_i - q*)`` (the ghost sits half a cell
    away), in ``W+- = u +- p/(rho c)`` and ``w``: the trace does not overshoot
    the ghost state.  For smooth flow ``q*`` is the trace to second order, so
    the limiting changes the slope by O(dx^2) and keeps second order; at a
    discontinuity next to the node it removes the overshoot that unlimited
    extrapolation would feed the node.
    """
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            if first[i] and last[i]:
                continue
            s = orientation[j, k]
            Ag = g[0, j, k] + s * (F_A[j, k] - g[3, j, k]) / lam
            ug = g[1, j, k] + s * (F_u[j, k] - g[4, j, k]) / lam
            wg = g[2, j, k] + s * (H[j, k] - 0.5 * g[2, j, k] * g[2, j, k]) / lam
            pg = pressure(Ag, A0[i], beta[i], A_c[i], p_ext[i]) if Ag + A_c[i] > 0.0 else pc[i]
            # outer difference per cell width, in the +x direction
            dp = 2.0 * s * (pc[i] - pg)
            du = 2.0 * s * (U[1, i] - ug)
            z = rho * wave_speed(U[0, i], beta[i], A_c[i], rho)
            sP = _minmod(S[1, i] + S[0, i] / z, du + dp / z)
            sM = _minmod(S[1, i] - S[0, i] / z, du - dp / z)
            sp = 0.5 * z * (sP - sM)
            su = 0.5 * (sP + sM)
            sw = _minmod(S[2, i], 2.0 * s * (U[2, i] - wg))
            S[0, i] = sp
            S[1, i] = su
            S[2, i] = sw
            _faces(U, pc, A0, beta, A_c, p_ext, i, sp, su, sw, UL, UR)


@jit
def face_zero_slopes(U, pc, A0, beta, A_c, p_ext, cell, S, UL, UR):
    """First-order (cell-average) faces for the end cells ``cell`` (fallback of a failing node)."""
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            S[0, i] = 0.0
            S[1, i] = 0.0
            S[2, i] = 0.0
            _faces(U, pc, A0, beta, A_c, p_ext, i, 0.0, 0.0, 0.0, UL, UR)


@jit
def face_fluxes(UL, UR, A0, beta, A_c, p_ext, rho, lam, pL, pR, fL, fR, FL, FR):
    """Central fluxes between the right face of cell ``j`` and the left face of ``j+1``.

    ``pL, pR, fL, fR`` are work arrays (pressures and physical fluxes of the
    face values).  Faces at vessel ends are overwritten by the node fluxes.
    """
    n = UL.shape[1]
    for i in range(n):
        pl = pressure(UL[0, i], A0[i], beta[i], A_c[i], p_ext[i])
        pr = pressure(UR[0, i], A0[i], beta[i], A_c[i], p_ext[i])
        pL[i] = pl
        pR[i] = pr
        fL[0, i] = UL[0, i] * UL[1, i]
        fL[1, i] = energy_flux(UL[1, i], pl, rho)
        fL[2, i] = 0.5 * UL[2, i] * UL[2, i]
        fR[0, i] = UR[0, i] * UR[1, i]
        fR[1, i] = energy_flux(UR[1, i], pr, rho)
        fR[2, i] = 0.5 * UR[2, i] * UR[2, i]
    h = 0.5 * lam
    for i in range(n - 1):
        dA = area_jump(UR[0, i], UL[0, i + 1], pR[i], pL[i + 1], i, i + 1, A0, beta, A_c, p_ext)
        a = 0.5 * (fR[0, i] + fL[0, i + 1]) - h * dA
        b = 0.5 * (fR[1, i] + fL[1, i + 1]) - h * (UL[1, i + 1] - UR[1, i])
        c = 0.5 * (fR[2, i] + fL[2, i + 1]) - h * (UL[2, i + 1] - UR[2, i])
        FR[0, i] = a
        FR[1, i] = b
        FR[2, i] = c
        FL[0, i + 1] = a
        FL[1, i + 1] = b
        FL[2, i + 1] = c


@jit
def gather_faces(UL, UR, A0, beta, A_c, p_ext, rho, cell, orientation, out):
    """Traces ``(A, u, w, v_A, v_u, p)`` at node ends: left faces at vessel starts, right at ends.

    The relaxation variables are the physical fluxes of the face values
    (equilibrium traces).
    """
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            F = UL if orientation[j, k] > 0 else UR
            A = F[0, i]
            u = F[1, i]
            p = pressure(A, A0[i], beta[i], A_c[i], p_ext[i])
            out[0, j, k] = A
            out[1, j, k] = u
            out[2, j, k] = F[2, i]
            out[3, j, k] = A * u
            out[4, j, k] = energy_flux(u, p, rho)
            out[5, j, k] = p
