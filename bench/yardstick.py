"""Yardstick: a tight single-vessel loop of vesselnet's first-order scheme, in C and in numba.

The *same* scheme as :class:`vesselnet.scheme.CentralScheme`, with the same formulas in the
same order of operations, so that on one uniform vessel with homogeneous Neumann ends it gives
vesselnet's results bit for bit (``bench/run.py`` checks this before timing):

* tube law ``p = p_ext + beta (sqrt(A + A_c) - sqrt(A0))``, ``v_u = u^2/2 + p/rho``,
  wave speed ``c = sqrt(beta A / (2 rho sqrt(A + A_c)))`` (here ``A_c = 0``);
* ``lam = max(|u| + c)`` (20), ``dt = cfl dx / lam``, the central flux (17) with
  ``lam/2`` diffusion, friction ``-dt K_R u / A``, Neumann ends (the flux of the end cell).

It is written the way one writes the fastest code for *one uniform vessel*: scalar tube-law
constants (the compiler hoists ``sqrt(A0)``), ``sqrt(A)`` of the new state computed once for
the next step's speed and pressure, the next ``lam`` reduced inside the update loop, two
vectorised passes per step over contiguous arrays, double buffers swapped instead of copied,
no catheter row, no node conditions.  The ``lam`` reduction is exact and NaN-propagating
(unsigned-integer maximum of the bit patterns, which the compiler vectorises), so the loop
keeps the scheme's failure detection.

The C version (the yardstick: build 'c' of :data:`C_BUILDS`; the portable and scalar
builds are references) is compiled once with ``gcc -O3 -march=native -fno-math-errno
-ffp-contract=off`` (IEEE arithmetic: no ``-ffast-math``; ``-fno-math-errno`` only lets
``sqrt`` be inlined, ``-ffp-contract=off`` keeps ``a*b + c`` from becoming a fused
multiply-add, which rounds differently) into a shared library in
``~/.cache/vesselnet-bench`` and called through :mod:`ctypes`; the numba version is the
same loop with ``njit(fastmath=False, error_model="numpy")``.
:func:`yardstick` runs both and returns the faster, the one ``bench/run.py`` divides by.

Usage::

    python bench/yardstick.py [--cells 800 3314 8933] [--seconds 0.3]
"""

from __future__ import annotations

import argparse
import ctypes
import hashlib
import os
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

C_SOURCE = r"""
#include <math.h>
#include <stdint.h>
#include <string.h>

static inline uint64_t bits(double x) { uint64_t b; memcpy(&b, &x, sizeof b); return b; }
static inline double real(uint64_t b) { double x; memcpy(&x, &b, sizeof x); return x; }

/* `steps` steps on n >= 2 cells.  State A, u and sA = sqrt(A) (double-buffered with An, un,
   sAn), physical fluxes fA, fu.  Returns the simulated time; the final state is in A, u. */
double run(long n, long steps, double *restrict A, double *restrict u, double *restrict sA,
           double *restrict An, double *restrict un, double *restrict sAn,
           double *restrict fA, double *restrict fu, double A0, double beta, double p_ext,
           double rho, double K_R, double dx, double cfl)
{
    double *A_in = A, *u_in = u, *sA_in = sA;
    const double inv_dx = 1.0 / dx;
    uint64_t m = 0;
    for (long i = 0; i < n; i++) {
        double c = sqrt(beta * A[i] / (2.0 * rho * sA[i]));
        uint64_t b = bits(fabs(u[i]) + c);
        m = b > m ? b : m;
    }
    double lam = real(m), t = 0.0;
    for (long it = 0; it < steps; it++) {
        const double dt = cfl * dx / lam, r = dt * inv_dx, h = 0.5 * lam, q = dt * K_R;
        for (long i = 0; i < n; i++) {            /* physical fluxes */
            double p = p_ext + beta * (sA[i] - sqrt(A0));
            fA[i] = A[i] * u[i];
            fu[i] = 0.5 * u[i] * u[i] + p / rho;
        }
        m = 0;
#define FA(l, k) (0.5 * (fA[l] + fA[k]) - h * (A[k] - A[l]))
#define FU(l, k) (0.5 * (fu[l] + fu[k]) - h * (u[k] - u[l]))
#define CELL(i, FLA, FLu, FRA, FRu) do {                                  \
            double a = A[i] - r * ((FRA) - (FLA));                        \
            double v = u[i] - r * ((FRu) - (FLu));                        \
            v -= q * u[i] / A[i];                                         \
            double sa = sqrt(a);                                          \
            An[i] = a; un[i] = v; sAn[i] = sa;                            \
            uint64_t b = bits(fabs(v) + sqrt(beta * a / (2.0 * rho * sa))); \
            m = b > m ? b : m;                                            \
        } while (0)
        CELL(0, fA[0], fu[0], FA(0, 1), FU(0, 1));          /* Neumann end */
        for (long i = 1; i < n - 1; i++)
            CELL(i, FA(i - 1, i), FU(i - 1, i), FA(i, i + 1), FU(i, i + 1));
        CELL(n - 1, FA(n - 2, n - 1), FU(n - 2, n - 1), fA[n - 1], fu[n - 1]);
        double *tmp;
        tmp = A; A = An; An = tmp;
        tmp = u; u = un; un = tmp;
        tmp = sA; sA = sAn; sAn = tmp;
        lam = real(m);
        t += dt;
    }
    if (A != A_in) {
        memcpy(A_in, A, n * sizeof *A); memcpy(u_in, u, n * sizeof *u);
        memcpy(sA_in, sA, n * sizeof *sA);
    }
    return t;
}
"""

CFLAGS = ["-O3", "-march=native", "-fno-math-errno", "-ffp-contract=off", "-shared", "-fPIC"]
#: compiler flags of the C builds: 'c' (the yardstick: vectorised for this processor, AVX2 here),
#: 'c-portable' (plain ``gcc -O3`` for any x86-64: SSE2, two doubles per instruction; this is
#: the issue's "tight C loop, about 1.6e8 cell updates per second") and 'c-scalar' (not
#: vectorised at all); the same IEEE arithmetic, so all give vesselnet's results bit for bit
C_BUILDS = {
    "c": CFLAGS,
    "c-portable": [f for f in CFLAGS if f != "-march=native"],
    "c-scalar": CFLAGS + ["-fno-tree-vectorize", "-fno-tree-slp-vectorize"],
}


def _c_library(kind: str = "c"):
    """The compiled C build ``kind`` of :data:`C_BUILDS` (cached by source and flags), or ``None`` without gcc."""
    gcc = shutil.which("gcc")
    if gcc is None:
        return None
    flags = C_BUILDS[kind]
    key = hashlib.sha256((C_SOURCE + " ".join(flags)).encode()).hexdigest()[:16]
    cache = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "vesselnet-bench"
    lib = cache / f"yardstick-{key}.so"
    if not lib.exists():
        cache.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory() as tmp:
            src = Path(tmp) / "yardstick.c"
            src.write_text(C_SOURCE)
            out = Path(tmp) / lib.name
            subprocess.run([gcc, *flags, str(src), "-o", str(out), "-lm"], check=True)
            shutil.move(str(out), lib)
    so = ctypes.CDLL(str(lib))
    so.run.restype = ctypes.c_double
    so.run.argtypes = ([ctypes.c_long, ctypes.c_long] + [ctypes.c_void_p] * 8
                       + [ctypes.c_double] * 7)
    return so


@njit(cache=True, fastmath=False, error_model="numpy")
def _numba_run(steps, A, u, sA, An, un, sAn, fA, fu, s, A0, beta, p_ext, rho, K_R, dx, cfl):
    """The C loop in numba; ``s`` (length n + 1) holds the speeds for the bitwise max."""
    n = A.size
    A_in = A
    u_in = u
    inv_dx = 1.0 / dx
    bits = s.view(np.uint64)
    for i in range(n):
        s[i] = abs(u[i]) + np.sqrt(beta * A[i] / (2.0 * rho * sA[i]))
    m = np.uint64(0)
    for i in range(n):
        m = bits[i] if bits[i] > m else m
    bits[n] = m
    lam = s[n]
    t = 0.0
    for it in range(steps):
        dt = cfl * dx / lam
        r = dt * inv_dx
        h = 0.5 * lam
        q = dt * K_R
        for i in range(n):
            p = p_ext + beta * (sA[i] - np.sqrt(A0))
            fA[i] = A[i] * u[i]
            fu[i] = 0.5 * u[i] * u[i] + p / rho
        for i in range(n):
            if i == 0:
                FLA = fA[0]
                FLu = fu[0]
            else:
                FLA = 0.5 * (fA[i - 1] + fA[i]) - h * (A[i] - A[i - 1])
                FLu = 0.5 * (fu[i - 1] + fu[i]) - h * (u[i] - u[i - 1])
            if i == n - 1:
                FRA = fA[i]
                FRu = fu[i]
            else:
                FRA = 0.5 * (fA[i] + fA[i + 1]) - h * (A[i + 1] - A[i])
                FRu = 0.5 * (fu[i] + fu[i + 1]) - h * (u[i + 1] - u[i])
            a = A[i] - r * (FRA - FLA)
            v = u[i] - r * (FRu - FLu)
            v -= q * u[i] / A[i]
            sa = np.sqrt(a)
            An[i] = a
            un[i] = v
            sAn[i] = sa
            s[i] = abs(v) + np.sqrt(beta * a / (2.0 * rho * sa))
        m = np.uint64(0)
        for i in range(n):
            m = bits[i] if bits[i] > m else m
        bits[n] = m
        lam = s[n]
        A, An = An, A
        u, un = un, u
        sA, sAn = sAn, sA
        t += dt
    if steps % 2 == 1:
        A_in[:] = A
        u_in[:] = u
    return t


#: a uniform vessel in CGS: radius 0.5 cm, beta of the paper's wall, friction of a profile-9
#: vessel in blood of viscosity 0.04 P (K_R as vesselnet.layout computes it), dx a power of 2
_MU, _ZETA, _RHO = 0.04, 9.0, 1.06
PARAMS = dict(A0=np.pi * 0.25, beta=3.0e6 * 0.05 * np.sqrt(np.pi) / (np.pi * 0.25), p_ext=0.0,
              rho=_RHO, K_R=2.0 * (_ZETA + 2.0) * np.pi * _MU / _RHO, dx=0.125, cfl=0.9)


def initial_state(n):
    """A pressure bump on a flowing state (not at rest, so that nothing is trivial): ``A, u``."""
    x = (np.arange(n) + 0.5) / n
    A = PARAMS["A0"] * (1.0 + 0.05 * np.exp(-((x - 0.3) / 0.05) ** 2))
    u = 30.0 + 10.0 * np.sin(2 * np.pi * x)
    return A, u


def run(cells: int, steps: int, kind: str = "c"):
    """Run ``steps`` steps on ``cells`` cells; ``(A, u, t, wall)``, or ``None`` for 'c' without gcc."""
    p = PARAMS
    A, u = initial_state(cells)
    A, u = A.copy(), u.copy()
    work = [np.sqrt(A)] + [np.empty(cells) for _ in range(5)]
    args = (p["A0"], p["beta"], p["p_ext"], p["rho"], p["K_R"], p["dx"], p["cfl"])
    if kind in C_BUILDS:
        so = _c_library(kind)
        if so is None:
            return None
        ptr = [a.ctypes.data for a in [A, u] + work]
        t0 = time.perf_counter()
        t = so.run(cells, steps, *ptr, *args)
    else:
        s = np.empty(cells + 1)
        t0 = time.perf_counter()
        t = _numba_run(steps, A, u, *work, s, *args)
    wall = time.perf_counter() - t0
    return A, u, t, wall


def network(cells: int, t_end: float):
    """The yardstick's vessel as a vesselnet network mapping (for the bitwise comparison)."""
    p = PARAMS
    return {"name": "yardstick vessel", "units": "cgs",
            "blood": {"density": p["rho"], "viscosity": _MU},
            "vessels": [{"name": "v", "from": "a", "to": "b", "length": cells * p["dx"],
                         "radius": 0.5, "wall": {"beta": p["beta"]}, "cells": cells,
                         "friction": {"profile": _ZETA}}],
            "nodes": {"a": {"type": "neumann"}, "b": {"type": "neumann"}},
            "solver": {"order": 1, "cfl": p["cfl"]}, "run": {"t_end": t_end}}


def measure(cells: int, seconds: float = 0.3, kind: str = "c", repeat: int = 3):
    """Cell updates per second of the ``kind`` (a C build or 'numba') yardstick on ``cells`` cells.

    Returns ``(updates_per_second, steps, wall)`` of the best of ``repeat`` runs of about
    ``seconds`` each; ``None`` for a C kind if gcc is missing.
    """
    first = run(cells, 10, kind)
    if first is None:
        return None
    per_step = run(cells, 200, kind)[3] / 200
    steps = max(10, int(seconds / per_step))
    walls = []
    for _ in range(repeat):
        A, u, t, wall = run(cells, steps, kind)
        assert np.isfinite(A).all() and A.min() > 0 and np.isfinite(u).all()
        walls.append(wall)
    wall = min(walls)
    return cells * steps / wall, steps, wall


def yardstick(cells: int, seconds: float = 0.3):
    """``(updates_per_second, kind, steps, wall)`` of the faster yardstick on ``cells`` cells."""
    best = None
    for kind in ("c", "numba"):
        m = measure(cells, seconds, kind)
        if m is not None and (best is None or m[0] > best[0]):
            best = (m[0], kind, m[1], m[2])
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, nargs="+", default=[800, 3314, 8933])
    ap.add_argument("--seconds", type=float, default=0.3)
    args = ap.parse_args(argv)
    kinds = ["c", "numba", "c-portable", "c-scalar"]
    print("cell updates per second: " + ", ".join(
        f"{k} ({' '.join(f for f in C_BUILDS[k] if f not in ('-shared', '-fPIC'))})"
        if k in C_BUILDS else k for k in kinds))
    print(f"{'cells':>6s}" + "".join(f"{k:>12s}" for k in kinds))
    for n in args.cells:
        rates = [measure(n, args.seconds, k) for k in kinds]
        print(f"{n:6d}" + "".join(f"{r[0] if r else float('nan'):12.3g}" for r in rates))


if __name__ == "__main__":
    main()
