r"""Compiling a residual coupling: a per-node residual function and a compiled Newton.

A :class:`~vesselnet.nodes.coupling.ResidualCoupling` that defines the
*per-node* hook ``residual(ghost, trace, params, out)`` (a ``staticmethod``)
gets a numba kernel built here, so that it runs as fast as a built-in node
condition: the scheme calls it once per batch and step, with no Python in
between.  Per node, the kernel

1. parametrises the ghost states of the ``n`` ends by the half-Riemann lines
   (``2n`` parameters ``sigma``, scaled by the trace areas and ``lambda``);
2. solves ``residual = 0`` by Newton's method from ``sigma = 0`` (the traces)
   with a forward finite-difference Jacobian (``2n`` residual calls),
   Gaussian elimination with partial pivoting, and steps damped so that every
   ghost area stays above a tenth of its value -- the same iteration as the
   Python path of :meth:`ResidualCoupling.solve_sigma`, with its tolerances;
3. writes the ends' fluxes ``(v_A^c, v_u^c)`` and the catheter flux.

The records handed to ``residual`` are named tuples of one node's arrays
(length ``n``, one entry per end): ``ghost`` has ``A, u, v_A, v_u, p``;
``trace`` has ``A, u, v_A, v_u, p, A0, beta, A_c, p_ext, s`` (orientation,
as floats) and the scalars ``rho, lam``; ``params`` has the node's declared
parameters by name (numbers; signals evaluated at the step's time; a
``choice`` as the index of its value in ``choices``).  ``out`` (length
``2n``) receives the residuals.

If numba cannot compile ``residual`` (a Python feature it does not support),
:func:`build_kernel` falls back to the same Newton in plain Python, and the
node type warns once naming numba's reason.
"""

from __future__ import annotations

import collections
import inspect
import math
import warnings

import numpy as np
from numba import njit
from numba.core.errors import NumbaError

from .. import model
from ..kernels import catheter_passthrough, node_speed, pressure

__all__ = ["GhostRecord", "TraceRecord", "build_kernel", "FAILURES"]

#: One node's ghost states (arrays over its ends).
GhostRecord = collections.namedtuple("GhostRecord", "A u v_A v_u p")
#: One node's traces and tube law (arrays over its ends), ``rho`` and ``lam``.
TraceRecord = collections.namedtuple("TraceRecord",
                                     "A u v_A v_u p A0 beta A_c p_ext s rho lam")

#: Failure codes of the compiled Newton (``NodeCondition.failures``).
FAILURES = {1: "Newton iteration did not converge",
            2: "singular Newton Jacobian; the equations do not determine all 2n line parameters",
            3: "residual is not finite",
            4: "ghost area is not positive"}


def _params_packer(cls):
    """``pack(row)``: the node's parameter row as a named tuple of the declared names."""
    names = tuple(cls.parameters)
    record = collections.namedtuple(f"{cls.__name__}Params", names) if names else None
    args = ", ".join(f"row[{i}]" for i in range(len(names)))
    source = f"def pack(row):\n    return record({args})\n" if names else \
        "def pack(row):\n    return ()\n"
    scope = {"record": record}
    exec(source, scope)  # the arity differs per node type
    return scope["pack"]


def _solve_small(J, b, x):
    """``x = J^{-1} b`` by Gaussian elimination with partial pivoting (``J, b`` overwritten).

    Returns False if ``J`` is singular to working precision.
    """
    N = b.shape[0]
    for c in range(N):
        piv = c
        for i in range(c + 1, N):
            if abs(J[i, c]) > abs(J[piv, c]):
                piv = i
        if not abs(J[piv, c]) > 1e-300:
            return False
        if piv != c:
            for k in range(N):
                J[c, k], J[piv, k] = J[piv, k], J[c, k]
            b[c], b[piv] = b[piv], b[c]
        for i in range(c + 1, N):
            f = J[i, c] / J[c, c]
            for k in range(c, N):
                J[i, k] -= f * J[c, k]
            b[i] -= f * b[c]
    for c in range(N - 1, -1, -1):
        acc = b[c]
        for k in range(c + 1, N):
            acc -= J[c, k] * x[k]
        x[c] = acc / J[c, c]
    return True


def _make(compile_, residual, pack, tube_pressure, passthrough, tol, max_iter, h):
    """The batched Newton kernel around ``residual``, compiled by ``compile_`` (or not)."""
    residual, pack, solve_small = compile_(residual), compile_(pack), compile_(_solve_small)

    @compile_
    def set_ghost(z, scale, tr, G):
        n = tr.A.shape[0]
        for k in range(n):
            dA = z[k] * scale[k]
            du = z[n + k] * scale[n + k]
            G.A[k] = tr.A[k] + tr.s[k] * dA
            G.u[k] = tr.u[k] + tr.s[k] * du
            G.v_A[k] = tr.v_A[k] + tr.lam * dA
            G.v_u[k] = tr.v_u[k] + tr.lam * du
            G.p[k] = tube_pressure(G.A[k], tr.A0[k], tr.beta[k], tr.A_c[k], tr.p_ext[k])

    @compile_
    def kernel(g, law, orientation, catheter, params, rho, lams, out):
        nodes, n = g.shape[1], g.shape[2]
        N = 2 * n
        z = np.empty(N)
        zk = np.empty(N)
        scale = np.empty(N)
        r = np.empty(N)
        rk = np.empty(N)
        dz = np.empty(N)
        J = np.empty((N, N))
        s = np.empty(n)
        G = GhostRecord(np.empty(n), np.empty(n), np.empty(n), np.empty(n), np.empty(n))
        passthrough(g, out[2], orientation, catheter)
        for j in range(nodes):
            lam = node_speed(lams, j)
            for k in range(n):
                s[k] = orientation[j, k]
                scale[k] = abs(g[0, j, k])
                scale[n + k] = lam
            z[:] = 0.0
            tr = TraceRecord(g[0, j], g[1, j], g[3, j], g[4, j], g[5, j], law[0, j], law[1, j],
                             law[2, j], law[3, j], s, rho, lam)
            prm = pack(params[j])
            set_ghost(z, scale, tr, G)
            residual(G, tr, prm, r)
            converged = False
            for _ in range(max_iter):
                for k in range(N):
                    if not math.isfinite(r[k]):
                        return j, 3
                for c in range(N):
                    zk[:] = z
                    zk[c] += h
                    set_ghost(zk, scale, tr, G)
                    residual(G, tr, prm, rk)
                    for i in range(N):
                        J[i, c] = (rk[i] - r[i]) / h
                for i in range(N):
                    rk[i] = -r[i]
                if not solve_small(J, rk, dz):
                    return j, 2
                # damping: every ghost area stays above a tenth of its current value
                alpha = 1.0
                for k in range(n):
                    A_now = tr.A[k] + s[k] * z[k] * scale[k]
                    dA = s[k] * dz[k] * scale[k]
                    if dA < 0.0:
                        alpha = min(alpha, 0.9 * A_now / -dA)
                step = 0.0
                for c in range(N):
                    z[c] += alpha * dz[c]
                    step = max(step, abs(dz[c]))
                set_ghost(z, scale, tr, G)
                residual(G, tr, prm, r)
                if alpha == 1.0 and step <= tol:
                    converged = True
                    break
            if not converged:
                return j, 1
            for k in range(n):
                if not G.A[k] > 0.0:
                    return j, 4
                out[0, j, k] = G.v_A[k]
                out[1, j, k] = G.v_u[k]
        return -1, 0

    return kernel


def build_kernel(cls):
    """The compiled batch kernel of ``cls.residual``, or its plain-Python twin.

    Returns ``(kernel, reason)``: ``reason`` is ``None`` when the kernel is
    compiled, else numba's message (the kernel is then the Python fallback).
    Compilation happens here, on a trial batch of two rest-state nodes with
    the class's smallest end count, so that a failure is found at set-up.
    """
    residual = inspect.getattr_static(cls, "residual")
    residual = getattr(residual, "__func__", residual)  # a staticmethod's function
    pack = _params_packer(cls)
    knobs = (cls.tolerance, cls.max_iterations, cls.fd_step)
    try:
        kernel = _make(njit, residual, pack, pressure, catheter_passthrough, *knobs)
        _trial(kernel, cls)
        return kernel, None
    except NumbaError as err:
        text = str(err).strip()
        reason = next((line for line in text.splitlines() if line.strip()), type(err).__name__)
        kernel = _make(_plain, residual, pack, model.pressure, catheter_passthrough.py_func,
                       *knobs)
        return kernel, reason


def _plain(func):
    return func


def _trial(kernel, cls):
    n = max(cls.ends[0], 1)
    nodes = 2
    g = np.zeros((6, nodes, n))
    g[0] = 1.0
    law = np.zeros((4, nodes, n))
    law[0] = 1.0
    law[1] = 1.0e5
    orientation = np.ones((nodes, n), dtype=int)  # the types of Layout's batches
    catheter = np.zeros((nodes, n), dtype=np.bool_)
    params = np.zeros((nodes, len(cls.parameters)))
    out = np.empty((3, nodes, n))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        kernel(g, law, orientation, catheter, params, 1.0, 1.0, out)
