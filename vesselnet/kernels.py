"""Compiled kernels of the time step (numba).

The formulas are not repeated here: the tube law and fluxes of
:mod:`vesselnet.model` are compiled as they are (they are written to work on
scalars and arrays), and the kernels only arrange the loops over the flat cell
array.  Every kernel is cached on disk (:func:`jit`); the first call of a
fresh installation compiles them (a few seconds, reported by the benchmark).

A first-order step is :func:`interior_fluxes` and :func:`advance_cells` around
the node batches (``docs/performance.md``).  The loops are written so that the
compiler vectorises them without fast-math (results stay those of IEEE
arithmetic): helpers take scalars, loads come before stores, and the arrays a
loop writes are separate objects.
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic, overload

from . import model
from ._cache import enable_caching

__all__ = ["jit", "speed", "interior_fluxes", "advance_cells", "central_flux", "central_fluxes",
           "conservative", "friction", "update", "area_jump", "face_law", "law_area_jump",
           "catheter_passthrough", "burgers_godunov", "gather", "scatter"]


def jit(func):
    """Compile ``func`` with numba in the project's settings (nopython, cached on disk).

    The cache is invalidated by an edit of any kernel source of the package
    (:mod:`vesselnet._cache`), not only of ``func``'s own file.
    """
    return enable_caching(njit(fastmath=False, error_model="numpy")(func))


pressure = jit(model.pressure)
wave_speed = jit(model.wave_speed)
wave_speed_no_catheter = jit(model.wave_speed_no_catheter)
area_from_pressure = jit(model.area_from_pressure)
tube_pressure = jit(model.tube_pressure)
root_at_pressure = jit(model.root_at_pressure)
energy_flux = jit(model.energy_flux)


def node_speed(lam, j):
    """The relaxation speed of node (or face, or end) ``j``.

    ``lam`` is one speed for all (a number: ``solver: {relaxation: global}``) or
    one per node, face or end (an array, ``relaxation: local``; a column
    ``(nodes, 1)`` too, as :class:`~vesselnet.nodes.base.EndTraces` holds it).
    Compiled, the number case is ``lam`` itself: the global scheme's code and
    results are unchanged.
    """
    if np.ndim(lam) == 0:
        return lam
    lam = np.asarray(lam)
    return lam[j] if lam.ndim == 1 else lam[j, 0]


@overload(node_speed)
def _node_speed(lam, j):
    if isinstance(lam, types.Number):
        return lambda lam, j: lam
    if isinstance(lam, types.Array) and lam.ndim == 1:
        return lambda lam, j: lam[j]
    if isinstance(lam, types.Array) and lam.ndim == 2:
        return lambda lam, j: lam[j, 0]
    return None


#: the speed of face ``j | j+1`` of an interior-face array (or the global number)
face_speed = node_speed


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
def face_law(A0l, A0r, betal, betar, A_cl, A_cr, p_extl, p_extr):
    """Tube law of a face between two cells: the means ``(A0, beta, A_c, p_ext)`` of both."""
    return (0.5 * (A0l + A0r), 0.5 * (betal + betar), 0.5 * (A_cl + A_cr),
            0.5 * (p_extl + p_extr))


@jit
def law_area_jump(pl, pr, A0, beta, A_c, p_ext):
    """Difference of the areas of the pressures ``pr`` and ``pl`` under one tube law."""
    return root_law_area_jump(pl, pr, 2.0 * root_at_pressure(0.0, np.sqrt(A0), beta, p_ext),
                              1.0 / beta)


@jit
def root_law_area_jump(pl, pr, m, inv_beta):
    """:func:`law_area_jump` with ``m = 2 r_z`` and ``inv_beta = 1 / beta``.

    ``r_z = sqrt(A0) - p_ext / beta`` is the root ``sqrt(A + A_c)`` at zero pressure
    (:func:`root_at_pressure` of 0).

    The areas are :func:`area_from_pressure`, ``r^2 - A_c`` with ``r = r0 +
    (p - p_ext) / beta``; their difference is written as ``(r_r - r_l) (r_r +
    r_l) = (pr - pl) / beta (m + (pr + pl) / beta)`` (``A_c`` cancels): no
    division, no cancellation of the two areas, and exactly 0 where ``pl == pr``.
    """
    return (pr - pl) * inv_beta * (m + (pr + pl) * inv_beta)


@jit
def mean_law_area_jump(pl, pr, A0l, A0r, betal, betar, A_cl, A_cr, p_extl, p_extr):
    """:func:`area_jump` where the tube laws left and right of a face differ: the areas of
    the two pressures with the face's mean properties (:func:`face_law`; scalars)."""
    a0, b, ac, pe = face_law(A0l, A0r, betal, betar, A_cl, A_cr, p_extl, p_extr)
    return law_area_jump(pl, pr, a0, b, ac, pe)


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


#: unsigned index steps: a loop whose start is not 0 or 1 (``range(2, n - 2)``, ``range(lo, hi)``)
#: indexes with Python's wraparound of negative indices, which does not vectorise, unless its
#: indices are unsigned
_ONE = np.uint64(1)
_TWO = np.uint64(2)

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
def _cell(A, u, w, r0, beta, A_c, p_ext, L, T, rho):
    """Pass-1 quantities of a cell: pressure, ``v_u``, and whether its speed may exceed ``L``.

    ``r0 = sqrt(A0)`` (kept per cell: one square root per cell and step less).
    """
    r = np.sqrt(A + A_c)
    pi = tube_pressure(r, r0, beta, p_ext)
    below = _below(A, u, w, beta, r, L, T, rho)
    return pi, energy_flux(u, pi, rho), below


@jit
def _jumps_and_traces(A, u, w, p, f1, D, fix, fix_law, gidx, G):
    """The area jumps ``D`` across the tapered faces ``fix`` and the traces ``G`` of every node
    end (rows ``A, u, w, A u, f1, p``) from the cells' state and pressures
    (:func:`interior_fluxes`, :func:`interior_local`)."""
    m0 = fix_law[0]
    b0 = fix_law[1]
    for k in range(fix.shape[0]):
        for i in range(np.uint64(fix[k, 0]), np.uint64(fix[k, 1])):
            D[i] = root_law_area_jump(p[i], p[i + _ONE], m0[i], b0[i])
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


@jit
def interior_fluxes(U, law, catheter, rho, fix, fix_law, flags, p, f1, D, fast, old, gidx, G):
    """Everything of a first-order step that is per cell before the node conditions.

    ``law`` holds the per-cell tube law, rows ``sqrt(A0), beta, A_c, p_ext`` (one
    argument: each costs time per call; but the arrays written in the loops
    are separate, else the loops are not vectorised).
    One pass over the cells gives the pressure ``p``, the physical flux ``f1 =
    u^2/2 + p/rho`` of the velocity equation (the other two, ``A u`` and
    ``w^2/2``, are recomputed where needed: cheaper than storing them) and a
    copy of the rows ``A, u`` of ``U`` in ``old`` (for :func:`advance_cells`).
    On the runs ``fix[k, 0] <= j < fix[k, 1]`` of faces ``j | j+1`` where the
    tube law changes inside a vessel, ``D[j]`` receives the area difference
    the central flux diffuses there, the taper-aware
    :func:`mean_law_area_jump` (with the faces' laws :func:`face_law`
    precomputed in ``fix_law``, rows ``2 (sqrt(A0) - p_ext / beta), 1 / beta`` by
    face: :func:`root_law_area_jump`); elsewhere it is ``A[j+1] - A[j]`` and computed where used
    (:func:`_jump`).  The traces ``(A, u, w, v_A, v_u, p)`` of the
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
    r0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    A_old = old[0]
    u_old = old[1]
    j = flags[0] if flags[0] < n else 0
    lam = _cell_speed(A[j], u[j], w[j], beta[j], A_c[j], catheter[j], rho)
    T = lam * (1.0 - SPEED_MARGIN)
    moving = False
    for i in range(n):
        # load first, store last: the loop vectorises
        a = A[i]
        v = u[i]
        ww = w[i]
        pi, hi, below = _cell(a, v, ww, r0[i], beta[i], A_c[i], p_ext[i], lam, T, rho)
        fast[i] = 0 if below else 1
        moving |= ww != 0.0
        p[i] = pi
        f1[i] = hi
        A_old[i] = a
        u_old[i] = v
    lam, j = _fastest(A, u, w, beta, A_c, catheter, rho, fast, lam, j)
    flags[0] = j
    flags[1] = moving
    _jumps_and_traces(A, u, w, p, f1, D, fix, fix_law, gidx, G)
    return lam


@jit
def local_faces(s, cflag, inv_dx, gidx, end_node, lamF, lamN, lamE):
    """Face, node and end speeds from the cell speeds ``s``; the largest ``lam_i / dx_i``.

    An interior face ``i | i+1`` gets ``lamF[i] = max(s[i], s[i+1])`` (a face
    between two vessels a meaningless value: node fluxes replace it); the node
    of end ``q`` (cell ``gidx[0, q]``, node ``end_node[q]`` of the flat node list)
    the largest ``s`` of its ends' cells, ``lamN``, and each end its node's
    speed, ``lamE[q]``.  A cell's speed ``lam_i`` is the larger of its two
    faces' (the node's at a vessel end): the stable step is ``dt = cfl /
    max_i(lam_i / dx_i)``, and that maximum is returned.
    """
    n = s.size
    top = np.uint64(0)  # the largest speed_bits (a maximum that vectorises)
    for i in range(n - 1):
        f = max(s[i], s[i + 1])
        lamF[i] = f
        inside = (cflag[i] & LAST) == 0  # face i | i+1 inside a vessel
        top = max(top, speed_bits(f * max(inv_dx[i], inv_dx[i + 1]) if inside else 0.0))
    lamF[n - 1] = s[n - 1]
    lamN[:] = 0.0
    for q in range(end_node.size):
        k = end_node[q]
        lamN[k] = max(lamN[k], s[gidx[0, q]])
    for q in range(end_node.size):
        e = lamN[end_node[q]]
        lamE[q] = e
        top = max(top, speed_bits(e * inv_dx[gidx[0, q]]))
    return bits_speed(top)


@jit
def local_speeds(U, beta, A_c, catheter, rho, cflag, inv_dx, gidx, end_node, keep, s, lamF, lamN,
                 lamE):
    """Face-local relaxation speeds (``solver: {relaxation: local}``); the largest ``lam_i / dx_i``.

    ``s[i] = max(|u| + c, |w|)`` of every cell (``|w|`` only where ``catheter``;
    with ``keep``, the larger of that and the ``s[i]`` passed in: the second
    stage of Heun's method), then :func:`local_faces`.  NaN if a state is NaN or
    a speed is not positive.
    """
    n = U.shape[1]
    A = U[0]
    u = U[1]
    w = U[2]
    top = np.uint64(0)
    for i in range(n):
        ww = abs(w[i]) if catheter[i] else 0.0
        si = max(abs(u[i]) + wave_speed(A[i], beta[i], A_c[i], rho), ww)
        if keep:
            si = max(si, s[i])
        top = max(top, speed_bits(si))
        s[i] = si
    rate = local_faces(s, cflag, inv_dx, gidx, end_node, lamF, lamN, lamE)
    return rate if bits_speed(top) < np.inf else np.nan


@jit
def local_speeds_zc(U, zc, rho, catheter, cflag, inv_dx, gidx, end_node, keep, s, lamF, lamN,
                    lamE):
    """:func:`local_speeds` from the cells' impedances ``zc = rho c`` (of :func:`reconstruct`).

    ``c = zc / rho``: no square root or division by the tube law per cell.
    """
    n = U.shape[1]
    u = U[1]
    w = U[2]
    inv_rho = 1.0 / rho
    top = np.uint64(0)
    for i in range(n):
        ww = abs(w[i]) if catheter[i] else 0.0
        si = max(abs(u[i]) + zc[i] * inv_rho, ww)
        if keep:
            si = max(si, s[i])
        top = max(top, speed_bits(si))
        s[i] = si
    rate = local_faces(s, cflag, inv_dx, gidx, end_node, lamF, lamN, lamE)
    return rate if bits_speed(top) < np.inf else np.nan


@jit
def interior_local(U, law, catheter, rho, fix, fix_law, flags, p, f1, D, old, gidx, G, s):
    """:func:`interior_fluxes` with every cell's speed ``s = max(|u| + c, |w|)`` stored.

    The same pressures, fluxes, area jumps, state copy and traces; instead of the
    one global speed, each cell's (``relaxation: local``; then :func:`local_faces`).
    Returns the largest, NaN if a state is NaN or a speed not positive.
    """
    n = U.shape[1]
    A = U[0]
    u = U[1]
    w = U[2]
    r0, beta, A_c, p_ext = law[0], law[1], law[2], law[3]
    A_old = old[0]
    u_old = old[1]
    moving = False
    top = np.uint64(0)  # the largest speed_bits
    for i in range(n):
        a = A[i]
        v = u[i]
        ww = w[i]
        r = np.sqrt(a + A_c[i])
        pi = tube_pressure(r, r0[i], beta[i], p_ext[i])
        si = max(abs(v) + np.sqrt(beta[i] * a / (2.0 * rho * r)), abs(ww) if catheter[i] else 0.0)
        top = max(top, speed_bits(si))
        moving |= ww != 0.0
        p[i] = pi
        f1[i] = energy_flux(v, pi, rho)
        s[i] = si
        A_old[i] = a
        u_old[i] = v
    flags[1] = moving
    _jumps_and_traces(A, u, w, p, f1, D, fix, fix_law, gidx, G)
    return bits_speed(top)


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


#: bits of the per-cell flags: first / last cell of a vessel, face ``j | j+1`` in a taper run
FIRST, LAST, TAPERED = 1, 2, 4


@jit
def _jump(flag, D, Al, Ar):
    """Area difference across a face: ``D`` where the tube law changes (``TAPERED``), else ``Ar - Al``."""
    return D if flag & TAPERED else Ar - Al


@jit
def central_fluxes(U, f1, D, cflag, lam, FL, FR):
    """Central fluxes (17) of every face ``j | j+1`` into ``FR[:, j]`` and ``FL[:, j+1]``.

    ``f1, D`` from :func:`interior_fluxes`, ``cflag`` the per-cell bits
    ``FIRST | LAST | TAPERED``; the faces between two vessels get a
    meaningless value (overwritten by the node fluxes).
    """
    A = U[0]
    u = U[1]
    w = U[2]
    for i in range(U.shape[1] - 1):
        h = 0.5 * face_speed(lam, i)
        FR[0, i] = central_flux(A[i] * u[i], A[i + 1] * u[i + 1],
                                _jump(cflag[i], D[i], A[i], A[i + 1]), h)
        FR[1, i] = central_flux(f1[i], f1[i + 1], u[i + 1] - u[i], h)
        FR[2, i] = central_flux(0.5 * w[i] * w[i], 0.5 * w[i + 1] * w[i + 1], w[i + 1] - w[i], h)
    for k in range(3):
        L = FL[k]
        R = FR[k]
        for i in range(U.shape[1] - 1):
            L[i + 1] = R[i]


@jit
def advance_cells(U, lam, dt, f1, D, cflag, cellpar, flags, ends, sidx, F, faces, old):
    """The first-order update (16) of every cell, in place, with the face fluxes on the fly.

    ``f1, D`` are from :func:`interior_fluxes`, ``cflag`` holds the per-cell
    bits ``FIRST | LAST | TAPERED``, ``cellpar`` the rows ``1/dx, K_R``,
    ``faces`` the face fluxes ``FL, FR``.  ``old`` holds the step-start rows
    ``A, u`` (from :func:`interior_fluxes`); the ``w`` row is copied here.  The
    caller restores ``U`` from ``old`` if the step fails.

    Interior faces get the central flux (17) of the physical fluxes (``f1``,
    ``A u`` and ``w^2/2`` recomputed) and the area jumps (:func:`_jump`),
    computed while updating -- the interior face fluxes are not stored.  The
    node fluxes of end ``q`` (rows F_A, F_u, H at ``F[sidx[1, q] + row *
    sidx[2, q]]``) are written to the left face ``FL[:, sidx[0, q]]`` of its
    cell where ``sidx[3, q] > 0`` (vessel start), else to the right face
    ``FR``; the cells next to a node, ``ends`` (flagged ``FIRST`` / ``LAST``),
    are then updated with them (and their other face flux is recorded in
    ``FL`` / ``FR`` too).  Returns whether the new state is admissible
    (positive areas, finite values).

    Where :func:`interior_fluxes` found every ``w`` zero (``flags[1] == 0``) and
    no node flux ``H`` is non-zero (else ``flags[1]`` is set here), the ``w`` row
    is neither updated (it stays zero, exactly what the update would give up to
    the sign of zero) nor copied to ``old``.
    """
    n = U.shape[1]
    moving = flags[1] != 0
    if not moving:  # a node may drive the catheter velocity: a non-zero flux H of an end
        for q in range(sidx.shape[1]):
            if F[sidx[1, q] + 2 * sidx[2, q]] != 0.0:
                moving = True
        flags[1] = moving
    inv_dx = cellpar[0]
    K_R = cellpar[1]
    FL = faces[0]
    FR = faces[1]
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
        hl = 0.5 * face_speed(lam, i - 1)
        h = 0.5 * face_speed(lam, i)
        a0 = Ao[i - 1]
        a1 = Ao[i]
        a2 = Ao[i + 1]
        v0 = uo[i - 1]
        v1 = uo[i]
        v2 = uo[i + 1]
        an = conservative(a1, central_flux(a0 * v0, a1 * v1, _jump(cflag[i - 1], D[i - 1], a0, a1),
                                           hl),
                          central_flux(a1 * v1, a2 * v2, _jump(cflag[i], D[i], a1, a2), h), r)
        vn = friction(conservative(v1, central_flux(f1[i - 1], f1[i], v1 - v0, hl),
                                   central_flux(f1[i], f1[i + 1], v2 - v1, h), r),
                      v1, a1, K_R[i], dt)
        # every load before the stores (else the loop is not vectorised)
        ok &= ((an > 0.0) & np.isfinite(vn)) | ((cflag[i] & (FIRST | LAST)) != 0)
        A[i] = an
        u[i] = vn
    if moving:
        for i in range(n):
            wo[i] = w[i]
        for i in range(1, n - 1):
            w0 = wo[i - 1]
            w1 = wo[i]
            w2 = wo[i + 1]
            hl = 0.5 * face_speed(lam, i - 1)
            h = 0.5 * face_speed(lam, i)
            wn = conservative(w1, central_flux(0.5 * w0 * w0, 0.5 * w1 * w1, w1 - w0, hl),
                              central_flux(0.5 * w1 * w1, 0.5 * w2 * w2, w2 - w1, h),
                              dt * inv_dx[i])
            ok &= np.isfinite(wn) | ((cflag[i] & (FIRST | LAST)) != 0)
            w[i] = wn
    scatter_flat(sidx, F, FL, FR)
    for e in range(ends.size):
        i = ends[e]
        if not cflag[i] & FIRST:
            h = 0.5 * face_speed(lam, i - 1)
            FL[0, i] = central_flux(Ao[i - 1] * uo[i - 1], Ao[i] * uo[i],
                                    _jump(cflag[i - 1], D[i - 1], Ao[i - 1], Ao[i]), h)
            FL[1, i] = central_flux(f1[i - 1], f1[i], uo[i] - uo[i - 1], h)
            FL[2, i] = central_flux(0.5 * wo[i - 1] * wo[i - 1], 0.5 * wo[i] * wo[i],
                                    wo[i] - wo[i - 1], h)
        if not cflag[i] & LAST:
            h = 0.5 * face_speed(lam, i)
            FR[0, i] = central_flux(Ao[i] * uo[i], Ao[i + 1] * uo[i + 1],
                                    _jump(cflag[i], D[i], Ao[i], Ao[i + 1]), h)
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
def burgers_godunov(wl, wr):
    """Godunov (exact Riemann) flux of Burgers' equation ``w_t + (w^2/2)_x = 0``.

    ``wl, wr`` are the states left and right of the face in one coordinate.
    Upwind: where both move the same way the flux is ``w^2/2`` of the upstream
    state; a rarefaction around 0 gives 0 (the sonic point).
    """
    if wl > wr:  # shock, speed (wl + wr)/2
        return 0.5 * wl * wl if wl + wr > 0.0 else 0.5 * wr * wr
    if wl > 0.0:
        return 0.5 * wl * wl
    if wr < 0.0:
        return 0.5 * wr * wr
    return 0.0


@jit
def catheter_passthrough(g, H, orientation, catheter):
    """Burgers flux ``H`` of the catheter velocity at every end of a batch (traces ``g``).

    A catheter that passes through a node joins two catheterised ends 1-1: in
    the coordinate of the catheter, running from the first catheterised end
    ``a`` (its velocity towards the node ``-s_a w_a``) into the second ``b``
    (``s_b w_b``), both ends get the same upwind (Godunov) flux of these two
    traces, so a time-varying ``w`` travels through the node and the catheter
    volume ``sum A_c w dx`` (equal ``A_c``) is conserved across it.  ``w``
    changes sign under mirroring, the Burgers flux does not, so the flux is
    the same number in both vessels' own coordinates.  Any other end (the
    only catheterised end of a node, where the catheter leaves the network or
    stops) gets the outflow (homogeneous Neumann) flux ``w^2/2`` of its trace.
    Nodes with more than two catheterised ends are rejected when the network
    is loaded.  ``orientation`` and ``catheter`` are the batch's arrays of
    shape ``(nodes, ends)``.
    """
    for j in range(H.shape[0]):
        a = -1
        b = -1
        for k in range(H.shape[1]):
            H[j, k] = 0.5 * g[2, j, k] * g[2, j, k]
            if catheter[j, k]:
                if a < 0:
                    a = k
                elif b < 0:
                    b = k
        if b >= 0:
            f = burgers_godunov(-orientation[j, a] * g[2, j, a], orientation[j, b] * g[2, j, b])
            H[j, a] = f
            H[j, b] = f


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
# State of a stage: the cell pressures ``pc``, the wave impedances ``zc = rho c``, the
# slopes ``S`` (rows p, u, w; per cell width) and the face areas ``AF`` (rows left, right).
# The face of cell i on side ``d`` (-1 left, +1 right) has the pressure ``pc + d S_p / 2``
# and the area of that pressure by the tube law (so that rest states stay at rest across
# taper and property jumps), ``u + d S_u / 2`` and ``w + d S_w / 2``.  Slopes of ``(p, u)``
# are limited in the characteristic variables ``W+- = u +- p / z`` of the linearised
# system -- componentwise limiting of ``(p, u)`` lets Riemann problems grow new
# oscillations -- and ``w`` by itself.  A cell next to a node takes the one-sided
# difference towards the interior, limited by minmod against its neighbour's slope
# (:func:`reconstruct`) and then against the node's ghost state (:func:`limit_ends`;
# docs/theory/second-order.md).  Node traces and fluxes use the flat buffers of all batches
# (``G``, ``F`` with the index maps ``gidx``, ``sidx`` of :class:`~vesselnet.scheme.CentralScheme`).
# The helpers take scalars, so that the loops vectorise.

@jit
def limited_slope(dl, dr, limiter):
    """Limited slope from the left and right differences; ``limiter`` 0: minmod, 1: MC.

    Branch-free: ``(sign dl + sign dr) / 2 * min(...)`` is 0 where the signs differ.
    """
    s = 0.5 * (np.copysign(1.0, dl) + np.copysign(1.0, dr))
    m = min(abs(dl), abs(dr))
    if limiter == 1:
        m = min(2.0 * m, 0.5 * abs(dl + dr))
    return s * m


@jit
def _minmod(a, b):
    return 0.5 * (np.copysign(1.0, a) + np.copysign(1.0, b)) * min(abs(a), abs(b))


@jit
def _char_slopes(dlp, dlu, drp, dru, z, limiter):
    """Slopes ``(s_p, s_u)`` limited in ``W+- = u +- p / z`` from left and right differences."""
    iz = 1.0 / z
    sP = limited_slope(dlu + dlp * iz, dru + drp * iz, limiter)
    sM = limited_slope(dlu - dlp * iz, dru - drp * iz, limiter)
    return 0.5 * z * (sP - sM), 0.5 * (sP + sM)


@jit
def _interior_slopes(p0, p1, p2, u0, u1, u2, z, limiter):
    """Limited slopes ``(s_p, s_u)`` of a cell ``(p1, u1)`` between ``(p0, u0)`` and ``(p2, u2)``."""
    return _char_slopes(p1 - p0, u1 - u0, p2 - p1, u2 - u1, z, limiter)


@jit
def _face_areas(A, p, sp, r_z, inv_beta):
    """``(A_left, A_right, s_p)`` of a cell; ``s_p = 0`` (both faces ``A``) if a face area is not positive.

    The areas of the face pressures ``p -+ s_p / 2`` under the cell's tube law
    (:func:`area_from_pressure`; ``r_z`` is the root ``sqrt(A + A_c)`` at zero
    pressure, ``inv_beta = 1 / beta``), written as the cell's area plus the
    difference of the squared roots, ``A + (r_f - r)(r_f + r)`` with ``r = r_z
    + p / beta``: ``A_c`` cancels, no division, and no cancellation of two
    areas.
    """
    d = 0.5 * sp * inv_beta  # the roots of the faces are r -+ d
    r = r_z + p * inv_beta
    aL = A - d * (2.0 * r - d)
    aR = A + d * (2.0 * r + d)
    ok = (aL > 0.0) & (aR > 0.0) & (sp != 0.0)
    return (aL if ok else A), (aR if ok else A), (sp if ok else 0.0)


@jit
def _face_blood(Af, u, p, sp, su, d, rho):
    """``(u, p, A u, u^2/2 + p/rho)`` of the face on side ``d`` (+-1) of a cell with area ``Af``."""
    pf = p + 0.5 * d * sp
    uf = u + 0.5 * d * su
    return uf, pf, Af * uf, energy_flux(uf, pf, rho)


@jit
def _face_catheter(w, sw, d):
    """``(w, w^2/2)`` of the face on side ``d`` (+-1) of a cell."""
    wf = w + 0.5 * d * sw
    return wf, 0.5 * wf * wf


@jit
def _face(Af, u, w, p, sp, su, sw, d, rho):
    """Face value on side ``d`` (+-1) with area ``Af`` and its physical fluxes.

    Returns ``(u, w, p, A u, u^2/2 + p/rho, w^2/2)`` of the face.
    """
    uf, pf, fA, fu = _face_blood(Af, u, p, sp, su, d, rho)
    wf, fw = _face_catheter(w, sw, d)
    return uf, wf, pf, fA, fu, fw


#: largest ratio of the second differences in a smooth region (limiter ``mc-smooth``)
SMOOTH_RATIO = 3.0


@jit
def _smooth(Dm, D0, Dp):
    """Whether a variable with the second differences ``Dm, D0, Dp`` at cells ``i-1, i, i+1`` is smooth at ``i``.

    Smooth: the three have one sign and differ by at most a factor
    ``SMOOTH_RATIO``.  A discontinuity, a kink (the corner of a rarefaction) or
    an oscillation breaks one of the two; the central slope may then not
    replace the limited one.
    """
    a = abs(Dm)
    b = abs(D0)
    c = abs(Dp)
    return ((Dm * D0 > 0.0) & (Dp * D0 > 0.0)
            & (max(max(a, b), c) <= SMOOTH_RATIO * min(min(a, b), c)))


@jit
def _smooth_char(d0p, d1p, d2p, d3p, d0u, d1u, d2u, d3u, iz, inner, sp, su):
    """``(s_W+, s_W-)`` of ``mc-smooth`` from the four differences of ``p`` and ``u`` around a cell.

    The MC slopes ``sp, su`` (in ``p, u``) are kept for a ``W`` that is not
    smooth (or where the five cells are not in one vessel, ``inner`` false).
    """
    a0 = d0u + d0p * iz
    a1 = d1u + d1p * iz
    a2 = d2u + d2p * iz
    a3 = d3u + d3p * iz
    b0 = d0u - d0p * iz
    b1 = d1u - d1p * iz
    b2 = d2u - d2p * iz
    b3 = d3u - d3p * iz
    okP = inner & _smooth(a1 - a0, a2 - a1, a3 - a2)
    okM = inner & _smooth(b1 - b0, b2 - b1, b3 - b2)
    sP = 0.5 * (a1 + a2) if okP else su + sp * iz
    sM = 0.5 * (b1 + b2) if okM else su - sp * iz
    return sP, sM


@intrinsic
def _bits(typingctx, x):
    """The bit pattern of a double as an unsigned 64-bit integer (a bit cast, no conversion)."""
    if x != types.float64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))

    return types.uint64(types.float64), codegen


@intrinsic
def _from_bits(typingctx, b):
    """The double of a bit pattern (the inverse of :func:`_bits`)."""
    if b != types.uint64:
        return None

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.DoubleType())

    return types.float64(types.uint64), codegen


@jit
def speed_bits(s):
    """:func:`_bits` of a speed ``s`` (``+0``, positive or NaN): their maximum is the speeds'.

    As unsigned integers the bit patterns of non-negative doubles keep their
    order and every NaN (of either sign) lies above ``inf``; a maximum of them
    vectorises where a floating-point maximum with a NaN test does not.
    """
    return _bits(s)


@jit
def bits_speed(b):
    """The speed of the bit pattern ``b`` (:func:`speed_bits`)."""
    return _from_bits(b)


@jit
def reconstruct(U, law, catheter, cath_runs, rho, first, last, ends, inner5, limiter, pc, zc, S,
                AF, wflags, gidx, sidx, G):
    """Cell pressures ``pc``, impedances ``zc = rho c``, limited slopes ``S``, face areas ``AF``.

    The traces of every node end go to ``G`` (:func:`gather_faces`).

    Returns the relaxation speed ``max(|u| + c, |w|)`` of ``U`` (paper (20),
    ``|w|`` where ``catheter``; NaN if a speed is NaN), from the same wave
    speeds, as the maximum of their :func:`speed_bits`.  ``law`` holds the
    cells' tube law, rows ``r_z = sqrt(A0) - p_ext / beta, beta, 1 / beta,
    A_c``: the tube law as :func:`tube_pressure` with the root ``r_z`` where
    the pressure is zero (the same values where ``p_ext = 0``; one array to
    read instead of two).  The wave speed is :func:`wave_speed_no_catheter` with
    ``k = beta (0.5 / rho)`` in one loop over all cells, then
    :func:`wave_speed` in the runs ``cath_runs[k, 0] <= i < cath_runs[k, 1]``
    of the cells of ``catheter`` (``A_c`` is zero elsewhere), whose ``k`` is
    zero in the first loop: their speed there is ``|u|``, below their own.

    ``wflags[0]`` is set to whether any catheter velocity ``w`` is not zero;
    where all are, the slopes of ``w`` are zero (``wflags[1]`` records that
    they may not be) and :func:`muscl_faces` skips them: ``w`` stays zero.

    Interior cells: slopes limited (``limiter`` 0 minmod, 1 MC) in
    ``W+- = u +- p/(rho c)`` and ``w``; ``limiter`` 2 (``mc-smooth``) is MC
    except where a variable is smooth over the five cells ``i-2 .. i+2`` of
    one vessel (:func:`_smooth`): there its central slope, so that
    smooth extrema are not clipped.  Cells at a vessel end (``ends``,
    flagged in ``first`` / ``last``): the one-sided difference towards the
    interior, limited by minmod in the same variables against the slope of the
    interior neighbour -- a second-order extrapolation for smooth flow that
    does not extrapolate a discontinuity one cell inside; :func:`limit_ends`
    then limits it against the node.  One-cell vessels have zero slopes.  A
    pressure slope that would give a face a non-positive area is set to zero
    (:func:`_face_areas`).  ``inner5`` flags the cells ``i`` whose five cells
    ``i-2 .. i+2`` lie in one vessel (``mc-smooth``).
    """
    n = U.shape[1]
    A = U[0]
    u = U[1]
    w = U[2]
    r_z = law[0]  # the root sqrt(A + A_c) at zero pressure
    beta = law[1]
    inv_beta = law[2]
    A_c = law[3]
    h = 0.5 / rho
    Sp = S[0]
    Su = S[1]
    Sw = S[2]
    moving = False
    top = np.uint64(0)  # the largest speed_bits
    for i in range(n):
        a = A[i]
        v = u[i]
        ww = w[i]
        b = beta[i]
        r = np.sqrt(a + A_c[i])
        c = wave_speed_no_catheter(r, 0.0 if catheter[i] else b * h)
        top = max(top, speed_bits(abs(v) + c))
        moving |= ww != 0.0
        pc[i] = tube_pressure(r, r_z[i], b, 0.0)
        zc[i] = rho * c
    for k in range(cath_runs.shape[0]):
        for i in range(np.uint64(cath_runs[k, 0]), np.uint64(cath_runs[k, 1])):
            c = wave_speed(A[i], beta[i], A_c[i], rho)
            top = max(top, speed_bits(max(abs(u[i]) + c, abs(w[i]))))
            zc[i] = rho * c
    lam = bits_speed(top)
    wflags[0] = moving
    # every cell 1 .. n-2 as if interior (the end cells are redone below); minmod and MC check
    # the face areas in the same loop, mc-smooth after changing the slopes
    AL = AF[0]
    AR = AF[1]
    lim = 1 if limiter == 2 else limiter
    if limiter == 2:
        for i in range(1, n - 1):
            sp, su = _interior_slopes(pc[i - 1], pc[i], pc[i + 1], u[i - 1], u[i], u[i + 1],
                                      zc[i], lim)
            Sp[i] = sp
            Su[i] = su
    else:
        for i in range(1, n - 1):
            sp, su = _interior_slopes(pc[i - 1], pc[i], pc[i + 1], u[i - 1], u[i], u[i + 1],
                                      zc[i], lim)
            aL, aR, sp = _face_areas(A[i], pc[i], sp, r_z[i], inv_beta[i])
            AL[i] = aL
            AR[i] = aR
            Sp[i] = sp
            Su[i] = su
    if limiter == 2:
        # mc-smooth: where a characteristic variable is smooth over the five cells i-2 .. i+2
        # (of one vessel), its central slope replaces the MC slope: smooth extrema are not
        # clipped
        for i in range(_TWO, np.uint64(max(n - 2, 2))):
            z = zc[i]
            iz = 1.0 / z
            f = inner5[i]
            d0p = pc[i - _ONE] - pc[i - _TWO]
            d1p = pc[i] - pc[i - _ONE]
            d2p = pc[i + _ONE] - pc[i]
            d3p = pc[i + _TWO] - pc[i + _ONE]
            d0u = u[i - _ONE] - u[i - _TWO]
            d1u = u[i] - u[i - _ONE]
            d2u = u[i + _ONE] - u[i]
            d3u = u[i + _TWO] - u[i + _ONE]
            sP, sM = _smooth_char(d0p, d1p, d2p, d3p, d0u, d1u, d2u, d3u, iz, f, Sp[i], Su[i])
            Sp[i] = 0.5 * z * (sP - sM)
            Su[i] = 0.5 * (sP + sM)
    if moving:
        for i in range(1, n - 1):
            Sw[i] = limited_slope(w[i] - w[i - 1], w[i + 1] - w[i], lim)
        wflags[1] = 1
    elif wflags[1]:
        Sw[:] = 0.0
        wflags[1] = 0
    if limiter == 2 and moving:
        for i in range(_TWO, np.uint64(max(n - 2, 2))):
            if inner5[i] and _smooth(w[i] - 2.0 * w[i - _ONE] + w[i - _TWO],
                                     w[i + _ONE] - 2.0 * w[i] + w[i - _ONE],
                                     w[i + _TWO] - 2.0 * w[i + _ONE] + w[i]):
                Sw[i] = 0.5 * (w[i + _ONE] - w[i - _ONE])
    for e in range(ends.size):
        i = ends[e]
        if first[i] and last[i]:
            sp = 0.0
            su = 0.0
            sw = 0.0
        else:
            j = i + 1 if first[i] else i - 1
            sg = 1.0 if first[i] else -1.0
            dp = sg * (pc[j] - pc[i])
            du = sg * (u[j] - u[i])
            dw = sg * (w[j] - w[i])
            if first[j] or last[j]:  # a two-cell vessel: the one-sided difference
                sp = dp
                su = du
                sw = dw
            else:
                # the neighbour's slope before its face areas were checked (minmod, MC: again)
                if limiter == 2:
                    spj, suj = S[0, j], S[1, j]
                else:
                    spj, suj = _interior_slopes(pc[j - 1], pc[j], pc[j + 1], u[j - 1], u[j],
                                                u[j + 1], zc[j], lim)
                iz = 1.0 / zc[i]
                sP = _minmod(du + dp * iz, suj + spj * iz)
                sM = _minmod(du - dp * iz, suj - spj * iz)
                sp = 0.5 * zc[i] * (sP - sM)
                su = 0.5 * (sP + sM)
                sw = _minmod(dw, S[2, j])
        aL, aR, sp = _face_areas(A[i], pc[i], sp, r_z[i], inv_beta[i])
        AL[i] = aL
        AR[i] = aR
        S[0, i] = sp
        S[1, i] = su
        S[2, i] = sw
    if limiter == 2:  # (the end cells again: their checked slopes give the same areas)
        for i in range(1, n - 1):
            aL, aR, sp = _face_areas(A[i], pc[i], Sp[i], r_z[i], inv_beta[i])
            AL[i] = aL
            AR[i] = aR
            Sp[i] = sp
    gather_faces(U, pc, S, AF, rho, gidx, sidx, G)
    return lam


@jit
def gather_faces(U, pc, S, AF, rho, gidx, sidx, G):
    """Traces ``(A, u, w, v_A, v_u, p)`` of every node end into the flat buffer ``G``.

    The left face of the cell at a vessel start (``sidx[3] > 0``), the right
    face at a vessel end; the relaxation variables are the physical fluxes of
    the face values (equilibrium traces).
    """
    for q in range(gidx.shape[1]):
        i = gidx[0, q]
        b = gidx[1, q]
        st = gidx[2, q]
        left = sidx[3, q] > 0
        Af = AF[0, i] if left else AF[1, i]
        uf, wf, pf, fA, fu, fw = _face(Af, U[1, i], U[2, i], pc[i], S[0, i], S[1, i], S[2, i],
                                       -1.0 if left else 1.0, rho)
        G[b] = Af
        G[b + st] = uf
        G[b + 2 * st] = wf
        G[b + 3 * st] = fA
        G[b + 4 * st] = fu
        G[b + 5 * st] = pf


@jit
def _ghost(G, F, b, st, bf, sf, s, inv_lam, p, r_z, beta, A_c):
    """Ghost state ``(u, p, w)`` of a node end: ``q* = q + s (F - f(q)) / lam`` (:func:`limit_ends`).

    From the trace at ``G[b + k st]`` and the node's fluxes at ``F[bf + k sf]``; its pressure by
    the cell's tube law, or the cell's ``p`` where the ghost area is not positive.
    """
    Ag = G[b] + s * (F[bf] - G[b + 3 * st]) * inv_lam
    ug = G[b + st] + s * (F[bf + sf] - G[b + 4 * st]) * inv_lam
    wt = G[b + 2 * st]
    wg = wt + s * (F[bf + 2 * sf] - 0.5 * wt * wt) * inv_lam
    pg = tube_pressure(np.sqrt(Ag + A_c), r_z, beta, 0.0) if Ag + A_c > 0.0 else p
    return ug, pg, wg


@jit
def limit_ends(U, lam, which, G, F, gidx, sidx, boundary, first, last, pc, zc, law, rho, S, AF):
    """Limit the slope of the end cells ``which`` (entries of ``gidx``) against their ghost states.

    ``G`` holds the traces (from :func:`reconstruct`) and ``F`` (rows ``F_A,
    F_u, H``) the fluxes the node conditions returned for them; the traces of
    the limited slopes replace them in ``G`` (:func:`gather_faces`).  The ghost
    state of an end is the intermediate state of the central flux between
    trace and ghost, ``q* = q + s (F - f(q)) / lam`` (on the half-Riemann
    lines, docs/theory/relaxation.md).  The end cell's slope is then limited by
    minmod against ``2 s (q_i - q*)`` (the ghost sits half a cell away), in
    ``W+- = u +- p/(rho c)`` and ``w``: the trace does not overshoot the ghost
    state.  For smooth flow ``q*`` is the trace to second order, so the slope
    changes by O(dx^2) and the scheme stays second order; at a discontinuity
    next to the node it removes the overshoot the extrapolation would feed
    the node.

    ``law`` is the cells' tube law as for :func:`reconstruct`.  At a boundary
    (``boundary[q]``: one end per node) with supercritical inflow (``s u >=
    c``) both characteristics enter the vessel and nothing inside it is
    upwind: the trace is the cell average (zero slopes).
    (Without this, a shock reaching the pressure inlet of the
    occlusion-aspiration experiment grows without bound.)
    """
    r_z = law[0]  # the root sqrt(A + A_c) at zero pressure
    beta = law[1]
    inv_beta = law[2]
    A_c = law[3]
    for e in range(which.size):
        q = which[e]
        inv_lam = 1.0 / node_speed(lam, q)  # the end's (its node's) speed
        i = gidx[0, q]
        if first[i] and last[i]:
            continue
        b = gidx[1, q]
        st = gidx[2, q]
        bf = sidx[1, q]
        sf = sidx[2, q]
        s = sidx[3, q]
        z = zc[i]
        if boundary[q] and s * U[1, i] * rho >= z:
            sp = 0.0
            S[1, i] = 0.0
            S[2, i] = 0.0
        else:
            ug, pg, wg = _ghost(G, F, b, st, bf, sf, s, inv_lam, pc[i], r_z[i], beta[i], A_c[i])
            # outer difference per cell width, in the +x direction
            dp = 2.0 * s * (pc[i] - pg)
            du = 2.0 * s * (U[1, i] - ug)
            iz = 1.0 / z
            sP = _minmod(S[1, i] + S[0, i] * iz, du + dp * iz)
            sM = _minmod(S[1, i] - S[0, i] * iz, du - dp * iz)
            sp = 0.5 * z * (sP - sM)
            S[1, i] = 0.5 * (sP + sM)
            S[2, i] = _minmod(S[2, i], 2.0 * s * (U[2, i] - wg))
        aL, aR, sp = _face_areas(U[0, i], pc[i], sp, r_z[i], inv_beta[i])
        AF[0, i] = aL
        AF[1, i] = aR
        S[0, i] = sp

    gather_faces(U, pc, S, AF, rho, gidx, sidx, G)


@jit
def zero_slopes(cell, U, S, AF):
    """Zero slopes (cell-average traces) in the cells ``cell`` (fallback of a failing node)."""
    for j in range(cell.shape[0]):
        for k in range(cell.shape[1]):
            i = cell[j, k]
            S[0, i] = 0.0
            S[1, i] = 0.0
            S[2, i] = 0.0
            AF[0, i] = U[0, i]
            AF[1, i] = U[0, i]


@jit
def muscl_faces(U, pc, S, AF, rho, lam, cflag, fix_law, wflags, Fc):
    """Central fluxes (17) of the reconstructed faces: ``Fc[:, j]`` between cells ``j, j+1``.

    Between the right face of cell ``j`` and the left face of ``j+1``; the faces
    between two vessels get a meaningless value (the node fluxes replace it).
    Where every ``w`` is zero (``wflags[0] == 0``, from :func:`reconstruct`) the
    catheter row of ``Fc`` is zero (``wflags[2]`` records that it may not be).
    On the faces flagged ``TAPERED`` in ``cflag``, where the tube law changes
    inside a vessel, the area jump is the taper-aware
    :func:`mean_law_area_jump` of the two face pressures (the faces' laws
    precomputed in ``fix_law`` as for :func:`interior_fluxes`); selected in the
    one loop over all faces, which stays vectorised.
    """
    u = U[1]
    w = U[2]
    Sp = S[0]
    Su = S[1]
    Sw = S[2]
    AL = AF[0]
    AR = AF[1]
    FA = Fc[0]
    Fu = Fc[1]
    Fw = Fc[2]
    m0 = fix_law[0]
    b0 = fix_law[1]
    m = U.shape[1] - 1
    for j in range(m):
        i = j + 1
        Al = AR[j]
        Ar = AL[i]
        ul, pl, fAl, ful = _face_blood(Al, u[j], pc[j], Sp[j], Su[j], 1.0, rho)
        ur, pr, fAr, fur = _face_blood(Ar, u[i], pc[i], Sp[i], Su[i], -1.0, rho)
        d = root_law_area_jump(pl, pr, m0[j], b0[j]) if cflag[j] & TAPERED else Ar - Al
        h = 0.5 * face_speed(lam, j)
        FA[j] = central_flux(fAl, fAr, d, h)
        Fu[j] = central_flux(ful, fur, ur - ul, h)
    if wflags[0]:
        for j in range(m):
            wl, fwl = _face_catheter(w[j], Sw[j], 1.0)
            wr, fwr = _face_catheter(w[j + 1], Sw[j + 1], -1.0)
            Fw[j] = central_flux(fwl, fwr, wr - wl, 0.5 * face_speed(lam, j))
        wflags[2] = 1
    elif wflags[2]:
        Fw[:] = 0.0
        wflags[2] = 0


@jit
def face_arrays(Fc, first, last, FL, FR):
    """Fill ``FL, FR`` (left / right face flux of every cell) from ``Fc``, except at vessel ends."""
    n = FL.shape[1]
    for k in range(3):
        for j in range(n - 1):
            if not last[j]:
                FR[k, j] = Fc[k, j]
            if not first[j + 1]:
                FL[k, j + 1] = Fc[k, j]


@jit
def scatter_flat(sidx, F, FL, FR):
    """Node fluxes of every end (flat buffer ``F``) into the left / right face of its cell."""
    for q in range(sidx.shape[1]):
        i = sidx[0, q]
        b = sidx[1, q]
        st = sidx[2, q]
        side = FL if sidx[3, q] > 0 else FR
        side[0, i] = F[b]
        side[1, i] = F[b + st]
        side[2, i] = F[b + 2 * st]


@jit
def _stage_cell(A, u, w, FLA, FLu, FLw, FRA, FRu, FRw, inv_dx, K_R, dt, average, bA, bu, bw):
    """A cell's stage value (:func:`_update_cell`), or with ``average`` its mean with the base
    ``(bA, bu, bw)``; whether both are admissible.  ``(A, u, w, ok)``."""
    A, uu, ww = _update_cell(A, u, w, FLA, FLu, FLw, FRA, FRu, FRw, inv_dx, K_R, dt)
    good = _admissible(A, uu, ww)
    if average:
        A = (A + bA) * 0.5
        uu = (uu + bu) * 0.5
        ww = (ww + bw) * 0.5
        good &= _admissible(A, uu, ww)
    return A, uu, ww, good


@jit
def muscl_update(U, lam, dt, average, base, base_w, out, pc, S, AF, rho, cflag, fix_law, wflags,
                 first, last, ends, inv_dx, K_R, sidx, F, Fc, FL, FR):
    """One forward-Euler stage ``out = U + dt L(U)`` of the reconstructed scheme.

    The node fluxes (flat ``F``) go to the faces at vessel ends (``FL, FR``),
    :func:`muscl_faces` gives the interior faces ``Fc``, then the update (16)
    with friction: the left face of a cell is ``Fc[:, i-1]``, or ``FL[:, i]`` at
    a vessel start; the right face ``Fc[:, i]``, or ``FR[:, i]`` at a vessel
    end (the cells ``ends``, flagged in ``first`` / ``last``; the cells 0 and
    ``n - 1`` are among them).  With ``average`` (the last stage of Heun's method) ``out`` receives
    ``(U + dt L(U) + base) / 2`` instead; ``base_w`` tells whether a ``w`` of
    ``base`` may be non-zero.  Where every ``w`` of ``U`` (``wflags[0]`` of
    :func:`reconstruct`) and of ``base`` is zero, so is every catheter flux of
    an interior face, and the interior cells' ``w`` stay exactly zero: that
    loop leaves the ``w`` row out (a fifth of its memory traffic).  Returns -1
    if the new state is admissible, else the first cell of ``out`` that is
    not, or -2 if only the stage value before averaging is not.
    """
    scatter_flat(sidx, F, FL, FR)
    muscl_faces(U, pc, S, AF, rho, lam, cflag, fix_law, wflags, Fc)
    n = U.shape[1]
    ok = True
    # every cell but the first and last as if interior, in one vectorised loop (the cells
    # next to a node are redone below with their node fluxes)
    if wflags[0] or (average and base_w):
        for i in range(1, n - 1):
            A, uu, ww, good = _stage_cell(U[0, i], U[1, i], U[2, i], Fc[0, i - 1], Fc[1, i - 1],
                                          Fc[2, i - 1], Fc[0, i], Fc[1, i], Fc[2, i], inv_dx[i],
                                          K_R[i], dt, average, base[0, i], base[1, i],
                                          base[2, i])
            ok &= good | first[i] | last[i]
            out[0, i] = A
            out[1, i] = uu
            out[2, i] = ww
    else:  # the same with every w and catheter flux zero (the compiler folds them)
        for i in range(1, n - 1):
            A, uu, ww, good = _stage_cell(U[0, i], U[1, i], 0.0, Fc[0, i - 1], Fc[1, i - 1], 0.0,
                                          Fc[0, i], Fc[1, i], 0.0, inv_dx[i], K_R[i], dt,
                                          average, base[0, i], base[1, i], 0.0)
            ok &= good | first[i] | last[i]
            out[0, i] = A
            out[1, i] = uu
            out[2, i] = ww
    for e in range(ends.size):
        i = ends[e]
        fi = first[i]
        la = last[i]
        A, uu, ww, good = _stage_cell(U[0, i], U[1, i], U[2, i],
                                      FL[0, i] if fi else Fc[0, i - 1],
                                      FL[1, i] if fi else Fc[1, i - 1],
                                      FL[2, i] if fi else Fc[2, i - 1],
                                      FR[0, i] if la else Fc[0, i], FR[1, i] if la else Fc[1, i],
                                      FR[2, i] if la else Fc[2, i], inv_dx[i], K_R[i], dt,
                                      average, base[0, i], base[1, i], base[2, i])
        ok &= good
        out[0, i] = A
        out[1, i] = uu
        out[2, i] = ww
    if ok:
        return -1
    bad = _first_bad(out)
    return bad if bad >= 0 else -2


# -- second order, one stage: MUSCL-Hancock --------------------------------------------------
# The reconstruction and the limiting at nodes are those of MUSCL-Heun above.  Each cell's two
# face values are then advanced by half a step with the cell's own fluxes and source
# (hancock_predict); one central flux of the predicted faces (hancock_faces) and one node solve on
# the predicted end traces (gather_predicted) give the mid-step fluxes of the single update
# (hancock_update).

@jit
def _predicted_pressure(A, A_c, r_z, beta):
    """The pressure of a predicted face area by the cell's tube law (``A <= 0``: any value)."""
    x = A + A_c
    # max(x, 1e-300) as a select (a NaN stays NaN), which vectorises
    return tube_pressure(np.sqrt(1e-300 if 1e-300 > x else x), r_z, beta, 0.0)


#: how far a predicted face may leave the range of its cell averages, in units of the smaller
#: of the cell's two differences (:func:`hancock_predict`)
CLIP_SLACK = 0.15


@jit
def _clip(x, a, b, f, e):
    """``x`` clipped to the range of ``a, b, f`` widened by ``e`` on either side."""
    return min(max(x, min(min(a, b), f) - e), max(max(a, b), f) + e)


@jit
def _clip_face(A, u, p, Wp, Wm, Wpn, Wmn, Wpf, Wmf, eP, eM, iz, z, r_z, inv_beta, A_c):
    """A predicted face ``(A, u, p)`` with ``W+- = u +- p/z`` clipped to the range of the cell's, the
    neighbour's (``Wpn, Wmn``) and the unpredicted face's (``Wpf, Wmf``) values.

    Where neither is clipped the face is returned unchanged; else its pressure and velocity from
    the clipped ``W+-`` and its area from the pressure by the cell's tube law.
    """
    P = u + p * iz
    M = u - p * iz
    Pc = _clip(P, Wp, Wpn, Wpf, eP)
    Mc = _clip(M, Wm, Wmn, Wmf, eM)
    same = (Pc == P) & (Mc == M)
    q = 0.5 * z * (Pc - Mc)
    r = r_z + q * inv_beta
    return (A if same else r * r - A_c), (u if same else 0.5 * (Pc + Mc)), (p if same else q)


@jit
def _predict_faces(Ac, uc, wc, pc, Sp, Su, Sw, AFL, AFR, dt, inv_dx, K_R, inv_rho, A_c, r_z, beta,
                   LA, Lu, Lw, Lp, RA, Ru, Rw, Rp):
    """Every cell's predicted faces, unclipped (:func:`hancock_predict`).

    With ``r = dt / (2 dx)`` and the reconstructed faces ``A_{L,R}``, ``u -+ s_u/2``,
    ``w -+ s_w/2``: both areas move by ``r (A_R u_R - A_L u_L)``, both velocities by
    ``r (u s_u + s_p / rho)`` plus half a step of friction, both ``w`` by ``r w s_w``; the
    pressures from the new areas.  Both faces take the cell average where a predicted area is
    not positive.  In loops over few arrays: one loop over all 22 with the fall-back's selects
    stays scalar (LLVM does not vectorise it; measured 2.5x slower on 9,000 cells).
    """
    n = np.uint64(Ac.size)  # unsigned: no wraparound test on the indices
    for i in range(n):  # areas and velocities
        A = Ac[i]
        u = uc[i]
        su = Su[i]
        AL = AFL[i]
        AR = AFR[i]
        r = 0.5 * dt * inv_dx[i]
        uL = u - 0.5 * su
        uR = u + 0.5 * su
        dA = r * (AR * uR - AL * uL)
        du = r * (u * su + Sp[i] * inv_rho) + 0.5 * dt * K_R[i] * u / A
        LA[i] = AL - dA
        RA[i] = AR - dA
        Lu[i] = uL - du
        Ru[i] = uR - du
    for i in range(n):  # catheter velocity
        w = wc[i]
        sw = Sw[i]
        dw = 0.5 * dt * inv_dx[i] * (w * sw)
        Lw[i] = w - 0.5 * sw - dw
        Rw[i] = w + 0.5 * sw - dw
    for i in range(n):  # pressures, the cell's where a predicted area is not positive
        aL = LA[i]
        aR = RA[i]
        ok = (aL > 0.0) & (aR > 0.0)
        qL = _predicted_pressure(aL, A_c[i], r_z[i], beta[i])
        qR = _predicted_pressure(aR, A_c[i], r_z[i], beta[i])
        Lp[i] = qL if ok else pc[i]
        Rp[i] = qR if ok else pc[i]
    for i in range(n):  # rare: such a cell takes its average on both faces (first order)
        if not ((LA[i] > 0.0) & (RA[i] > 0.0)):
            LA[i] = RA[i] = Ac[i]
            Lu[i] = Ru[i] = uc[i]
            Lw[i] = Rw[i] = wc[i]


@jit
def _face_speeds(Lu, Ru, Lw, Rw, zc, inv_rho):
    """A bound of the predicted faces' speeds, ``max(|u_f| + zc / rho, |w_f|)`` over the cells."""
    top = np.uint64(0)  # the largest speed_bits (a maximum that vectorises)
    for i in range(np.uint64(Lu.size)):
        c = zc[i] * inv_rho
        top = max(top, speed_bits(max(max(abs(Lu[i]), abs(Ru[i])) + c,
                                      max(abs(Lw[i]), abs(Rw[i])))))
    return bits_speed(top)


@jit
def hancock_predict(U, pc, zc, S, AF, law, rho, dt, inv_dx, K_R, first, last, clip, QL, QR):
    """Half-step predictor of every cell's left and right face values into ``QL, QR``.

    ``QL, QR`` have rows ``A, u, w, p``.  With the face values ``q_L, q_R`` of
    the reconstruction (:func:`reconstruct`, :func:`limit_ends`) and the
    physical fluxes ``f``, both faces move by
    ``-dt/(2 dx) (f(q_R) - f(q_L))`` plus half a step of the friction source
    of the cell average; face pressures follow from the new areas by the
    cell's tube law (``law`` rows as for :func:`reconstruct`).  With the faces
    ``u -+ s_u/2, p -+ s_p/2`` the velocity flux difference is exactly
    ``u s_u + s_p / rho`` (and ``w s_w`` for the catheter).  A state at rest
    has equal face fluxes and stays at rest.  Where a predicted face area is
    not positive, both faces of that cell take the cell average (first order
    there).

    A face inside a vessel is then clipped, in ``W+- = u +- p/(rho c)`` (the
    cell's impedance) and in ``w``, to the range of the two cell averages it
    separates and of its unpredicted value: the predictor moves the face by
    ``-nu s / 2`` (``nu`` the Courant number of a characteristic, ``s`` its
    slope), which takes the downwind face of a steep limited slope past the
    neighbour's average and lets the total variation grow at large Courant
    numbers.  For linear advection the clipping is the Courant-number-aware
    slope bound of the MUSCL-Hancock TVD region (Toro 2009, sec. 14.4);
    for smooth flow the predicted faces lie inside the range and nothing is
    clipped (the unpredicted value keeps the smooth extrema of
    ``mc-smooth``).  Faces at vessel ends are not clipped here
    (:func:`hancock_clip_ends`).  Only with ``clip`` (MC and mc-smooth): a
    minmod slope is at most the smaller difference, so its predicted faces
    stay in the range for Courant numbers up to 1 (measured: the same total
    variation without the clipping), and the loop is then a third as long.

    Returns a bound of the speeds of the predicted faces for the relaxation
    speed of the step's fluxes: ``max(|u_f| + c, |w_f|)`` with ``c`` the
    cell's wave speed (``zc / rho`` from :func:`reconstruct`; the faces' own
    differ from it by the slope).
    """
    r_z = law[0]
    beta = law[1]
    inv_beta = law[2]
    A_c = law[3]
    inv_rho = 1.0 / rho
    Ac = U[0]  # row views: the loop indexes 1-D arrays and vectorises
    uc = U[1]
    wc = U[2]
    Sp = S[0]
    Su = S[1]
    Sw = S[2]
    AFL = AF[0]
    AFR = AF[1]
    LA, Lu, Lw, Lp = QL[0], QL[1], QL[2], QL[3]
    RA, Ru, Rw, Rp = QR[0], QR[1], QR[2], QR[3]
    n = U.shape[1]
    _predict_faces(Ac, uc, wc, pc, Sp, Su, Sw, AFL, AFR, dt, inv_dx, K_R, inv_rho, A_c, r_z, beta,
                   LA, Lu, Lw, Lp, RA, Ru, Rw, Rp)
    if clip:
        # cells 1 .. n-2: their faces inside a vessel clipped, in one branch-free loop (selects)
        for i in range(_ONE, np.uint64(max(n - 1, 1))):
            u = uc[i]
            w = wc[i]
            p = pc[i]
            su = Su[i]
            sw = Sw[i]
            z = zc[i]
            iz = 1.0 / z
            Wp = u + p * iz
            Wm = u - p * iz
            fp = 0.5 * Sp[i] * iz
            uL = u - 0.5 * su
            uR = u + 0.5 * su
            Pm = uc[i - _ONE] + pc[i - _ONE] * iz
            Mm = uc[i - _ONE] - pc[i - _ONE] * iz
            Pp = uc[i + _ONE] + pc[i + _ONE] * iz
            Mp = uc[i + _ONE] - pc[i + _ONE] * iz
            eP = CLIP_SLACK * min(abs(Wp - Pm), abs(Pp - Wp))
            eM = CLIP_SLACK * min(abs(Wm - Mm), abs(Mp - Wm))
            ew = CLIP_SLACK * min(abs(w - wc[i - _ONE]), abs(wc[i + _ONE] - w))
            fi = first[i]
            la = last[i]
            aL, vL, qL = LA[i], Lu[i], Lp[i]
            aR, vR, qR = RA[i], Ru[i], Rp[i]
            bL, xL, rL = _clip_face(aL, vL, qL, Wp, Wm, Pm, Mm, uL - fp, uL + fp, eP, eM,
                                    iz, z, r_z[i], inv_beta[i], A_c[i])
            bR, xR, rR = _clip_face(aR, vR, qR, Wp, Wm, Pp, Mp, uR + fp, uR - fp, eP, eM,
                                    iz, z, r_z[i], inv_beta[i], A_c[i])
            wl = Lw[i]
            wr = Rw[i]
            Lw[i] = wl if fi else _clip(wl, w, wc[i - _ONE], w - 0.5 * sw, ew)
            Rw[i] = wr if la else _clip(wr, w, wc[i + _ONE], w + 0.5 * sw, ew)
            Lu[i] = vL if fi else xL
            Ru[i] = vR if la else xR
            LA[i] = aL if fi else bL
            Lp[i] = qL if fi else rL
            RA[i] = aR if la else bR
            Rp[i] = qR if la else rR
    return _face_speeds(Lu, Ru, Lw, Rw, zc, inv_rho)


@jit
def hancock_faces(QL, QR, rho, lam, cflag, fix_law, moving, Fc):
    """Central fluxes (17) of the predicted faces: ``Fc[:, j]`` between cells ``j, j+1``.

    As :func:`muscl_faces`, from the right face ``QR[:, j]`` of cell ``j`` and
    the left face ``QL[:, j+1]`` of cell ``j+1`` (taper-aware area jump on the
    ``TAPERED`` faces; the catheter row only where ``moving``, else zero).
    """
    h = 0.5 * lam
    m0 = fix_law[0]
    b0 = fix_law[1]
    m = QL.shape[1] - 1
    for j in range(m):
        i = j + 1
        Al = QR[0, j]
        Ar = QL[0, i]
        ul = QR[1, j]
        ur = QL[1, i]
        pl = QR[3, j]
        pr = QL[3, i]
        d = root_law_area_jump(pl, pr, m0[j], b0[j]) if cflag[j] & TAPERED else Ar - Al
        Fc[0, j] = central_flux(Al * ul, Ar * ur, d, h)
        Fc[1, j] = central_flux(energy_flux(ul, pl, rho), energy_flux(ur, pr, rho), ur - ul, h)
    if moving:
        for j in range(m):
            wl = QR[2, j]
            wr = QL[2, j + 1]
            Fc[2, j] = central_flux(0.5 * wl * wl, 0.5 * wr * wr, wr - wl, h)
    else:
        for j in range(m):
            Fc[2, j] = 0.0


@jit
def hancock_ghosts(U, lam, which, G, F, gidx, sidx, boundary, pc, zc, law, rho, GH):
    """The ghost states of the node ends ``which`` in ``W+- = u +- p/(rho c)`` and ``w`` into ``GH``.

    ``GH[:, q]`` (rows ``W+, W-, w``, and 1 in row 3 where set) from the traces ``G`` that
    :func:`reconstruct` gathered and the fluxes ``F`` of the first node solve, as
    :func:`limit_ends` takes them (:func:`_ghost`); ``W+-`` with the end cell's impedance.
    Row 3 is 0 for the other ends and at a boundary with supercritical inflow (no limiting
    there: :func:`limit_ends`).
    """
    r_z = law[0]
    beta = law[1]
    A_c = law[3]
    inv_lam = 1.0 / lam
    GH[3, :] = 0.0
    for e in range(which.size):
        q = which[e]
        i = gidx[0, q]
        s = sidx[3, q]
        if boundary[q] and s * U[1, i] * rho >= zc[i]:
            continue
        ug, pg, wg = _ghost(G, F, gidx[1, q], gidx[2, q], sidx[1, q], sidx[2, q], s, inv_lam,
                            pc[i], r_z[i], beta[i], A_c[i])
        iz = 1.0 / zc[i]
        GH[0, q] = ug + pg * iz
        GH[1, q] = ug - pg * iz
        GH[2, q] = wg
        GH[3, q] = 1.0


@jit
def _clip_end(x, m, g, incoming):
    """``x`` clipped to ``[m, g]`` (outgoing), or to ``[m, 2 g - m]`` (incoming) in either order."""
    h = 2.0 * g - m if incoming else g
    return min(max(x, min(m, h)), max(m, h))


@jit
def hancock_clip_ends(U, pc, zc, law, rho, GH, gidx, sidx, QL, QR):
    """Clip the predicted end traces against the ghost states ``GH`` (:func:`hancock_ghosts`).

    In ``W+- = u +- p/(rho c)`` and ``w``, per characteristic: one leaving the vessel through
    the end (speed ``u -+ c``, ``w``, of the cell, pointing out of it) to the range of the
    cell average and the ghost state, which it reaches only if the predictor carries the
    trace past the node's solution -- the overshoot the node would be fed; one entering the
    vessel, which the predictor moves past the ghost (it sits half a cell away) by design, to
    the range of the average and the ghost's mirror ``2 q* - q_i``, one cell away, as an
    interior face is clipped to its neighbour's average.  For smooth flow neither is
    clipped.  Pressure and velocity from the clipped ``W+-``, the area from the pressure by
    the cell's tube law; an end not clipped keeps its values.
    """
    r_z = law[0]
    inv_beta = law[2]
    A_c = law[3]
    for q in range(gidx.shape[1]):
        if GH[3, q] == 0.0:
            continue
        i = gidx[0, q]
        s = sidx[3, q]  # +1 at a vessel start (its left face), -1 at its end
        Q = QL if s > 0 else QR
        z = zc[i]
        iz = 1.0 / z
        u = U[1, i]
        c = z / rho
        A = Q[0, i]
        uf = Q[1, i]
        pf = Q[3, i]
        P = uf + pf * iz
        M = uf - pf * iz
        Pc = _clip_end(P, u + pc[i] * iz, GH[0, q], s * (u + c) > 0.0)
        Mc = _clip_end(M, u - pc[i] * iz, GH[1, q], s * (u - c) > 0.0)
        Q[2, i] = _clip_end(Q[2, i], U[2, i], GH[2, q], s * U[2, i] > 0.0)
        if Pc != P or Mc != M:
            pn = 0.5 * z * (Pc - Mc)
            r = r_z[i] + pn * inv_beta[i]
            A = r * r - A_c[i]
            if A > 0.0:
                Q[0, i] = A
                Q[1, i] = 0.5 * (Pc + Mc)
                Q[3, i] = pn


@jit
def gather_predicted(QL, QR, rho, gidx, sidx, G):
    """The predicted traces ``(A, u, w, v_A, v_u, p)`` of every node end into ``G``.

    The left face of the cell at a vessel start, the right face at a vessel
    end, as :func:`gather_faces`; relaxation variables are the faces'
    physical fluxes.
    """
    for q in range(gidx.shape[1]):
        i = gidx[0, q]
        b = gidx[1, q]
        st = gidx[2, q]
        Q = QL if sidx[3, q] > 0 else QR
        A = Q[0, i]
        u = Q[1, i]
        p = Q[3, i]
        G[b] = A
        G[b + st] = u
        G[b + 2 * st] = Q[2, i]
        G[b + 3 * st] = A * u
        G[b + 4 * st] = energy_flux(u, p, rho)
        G[b + 5 * st] = p


@jit
def _hancock_cell(A, u, w, FLA, FLu, FLw, FRA, FRu, FRw, r, A_mid, u_mid, K_R, dt):
    """A cell's update with the mid-step fluxes; friction of the mid-step state."""
    return (conservative(A, FLA, FRA, r),
            friction(conservative(u, FLu, FRu, r), u_mid, A_mid, K_R, dt),
            conservative(w, FLw, FRw, r))


@jit
def hancock_update(U, dt, out, QL, QR, first, last, ends, inv_dx, K_R, sidx, F, Fc, FL, FR):
    """The one update ``out = U - dt/dx (F_R - F_L)`` with the mid-step fluxes and friction.

    The node fluxes (flat ``F``) go to the faces at vessel ends, the interior
    faces are ``Fc`` (:func:`hancock_faces`); friction takes the mid-step
    state of the cell, the mean of its predicted faces.  Every cell is first
    updated as if interior, in one branch-free loop, and the cells next to a
    node again with their node fluxes.  Returns -1 if the new state is
    admissible, else the first cell that is not.
    """
    scatter_flat(sidx, F, FL, FR)
    n = U.shape[1]
    ok = True
    for i in range(1, n - 1):
        A, uu, ww = _hancock_cell(U[0, i], U[1, i], U[2, i], Fc[0, i - 1], Fc[1, i - 1],
                                  Fc[2, i - 1], Fc[0, i], Fc[1, i], Fc[2, i], dt * inv_dx[i],
                                  0.5 * (QL[0, i] + QR[0, i]), 0.5 * (QL[1, i] + QR[1, i]),
                                  K_R[i], dt)
        ok &= _admissible(A, uu, ww) | first[i] | last[i]
        out[0, i] = A
        out[1, i] = uu
        out[2, i] = ww
    for e in range(ends.size):
        i = ends[e]
        fi = first[i]
        la = last[i]
        A, uu, ww = _hancock_cell(U[0, i], U[1, i], U[2, i],
                                  FL[0, i] if fi else Fc[0, i - 1],
                                  FL[1, i] if fi else Fc[1, i - 1],
                                  FL[2, i] if fi else Fc[2, i - 1],
                                  FR[0, i] if la else Fc[0, i], FR[1, i] if la else Fc[1, i],
                                  FR[2, i] if la else Fc[2, i], dt * inv_dx[i],
                                  0.5 * (QL[0, i] + QR[0, i]), 0.5 * (QL[1, i] + QR[1, i]),
                                  K_R[i], dt)
        ok &= _admissible(A, uu, ww)
        out[0, i] = A
        out[1, i] = uu
        out[2, i] = ww
    return -1 if ok else _first_bad(out)
