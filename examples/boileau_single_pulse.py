"""Boileau et al. (2015), benchmark 1: a single Gaussian pulse in a reflection-free 10 m vessel.
=============================================================================================

Case card: ``reference-data/boileau2015-single-pulse/README.md`` (SI): r0 = 10 mm,
h = 1.5 mm, E = 400 kPa, rho = 1050 kg/m^3, ``beta = (4/3) sqrt(pi) E h / A0``; inflow
``Q_in(t) = 1e-6 exp(-1e4 (t - 0.05)^2)`` m^3/s, reflection-free outlet (``reflection``,
``R_T = 0``), inviscid or viscous (mu = 4 mPa s, zeta = 9).

Reference: the linear theory of the README.  Inviscid, the inlet pulse travels undeformed at
``c0``: ``Q(x, t) = Q_in(t - x/c0)``, ``p = Z0 Q``.  Viscous, the linearised equations
``A_t + Q_x = 0``, ``Q_t + c0^2 A_x = -kappa Q`` (``kappa = K_R / A0``) have, for a
semi-infinite vessel, ``Q(x, s) = Q_in(s) exp(-gamma x)`` and ``p(x, s) = (rho c0^2 / A0)
(gamma / s) Q(x, s)`` with ``gamma = sqrt(s (s + kappa)) / c0``, inverted numerically
(:func:`linear_reference`, a shifted-contour FFT: exact to about 1e-6 here); the weak-damping
estimate ``exp(-kappa x / (2 c0))`` of the README is printed beside it.

Peaks (time and amplitude of p and Q at x = 0, L/4, L/2, 3L/4, L) are taken from probes
recorded every step, refined by a parabola through the three samples around the maximum.
Probes at 0 and L read the first and last cell centres (0.5 mm inside); the reference is
taken at the nominal stations.

Usage::

    python examples/boileau_single_pulse.py                 # 10 m, 1 mm cells, both orders
    python examples/boileau_single_pulse.py --length 2.5    # the test's shortened vessel
    python examples/boileau_single_pulse.py --limiters mc-smooth,mc,minmod
    python examples/boileau_single_pulse.py --orders 2 --stepping hancock
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import numpy as np

import vesselnet

# -- the case card (SI) -----------------------------------------------------------------------
LENGTH = 10.0
R0 = 0.01
A0 = math.pi * R0 * R0
H = 1.5e-3
E = 400e3
RHO = 1050.0
MU = 4e-3
ZETA = 9.0
BETA = 4.0 / 3.0 * math.sqrt(math.pi) * E * H / A0  # 4.513517e6 Pa/m
C0 = math.sqrt(BETA * math.sqrt(A0) / (2.0 * RHO))  # 6.1721 m/s
Z0 = RHO * C0 / A0
KAPPA = 2.0 * (ZETA + 2.0) * math.pi * MU / RHO / A0  # friction rate K_R / A0 [1/s]
INFLOW = "1e-6*exp(-1e4*(t-0.05)**2)"


def q_in(t):
    return 1e-6 * np.exp(-1e4 * (np.asarray(t) - 0.05) ** 2)


def stations(length=LENGTH):
    return [0.0, 0.25 * length, 0.5 * length, 0.75 * length, length]


def network(length=LENGTH, dx=1e-3, viscous=False, order=2, limiter="minmod", cfl=None,
            t_end=None, stepping=None):
    """The benchmark as a vesselnet network; probes at the five stations.

    ``stepping`` (order 2): ``heun`` (CFL 0.5) or ``hancock`` (CFL 0.9) unless ``cfl`` is given.
    """
    cells = int(round(length / dx))
    vessel = {"name": "artery", "from": "inlet", "to": "outlet", "length": length,
              "radius": R0, "wall": {"beta": BETA}, "cells": cells}
    if viscous:
        vessel["friction"] = {"profile": ZETA}
    heun = order == 2 and stepping != "hancock"
    solver = {"order": order, "cfl": cfl or (0.5 if heun else 0.9)}
    if order == 2:
        solver["limiter"] = limiter
        if stepping:
            solver["stepping"] = stepping
    t_end = t_end or 0.05 + length / C0 + 0.06
    return vesselnet.load_network({
        "name": f"boileau2015-single-pulse-{'viscous' if viscous else 'inviscid'}",
        "units": "si", "blood": {"density": RHO, "viscosity": MU if viscous else 0.0},
        "vessels": [vessel],
        "nodes": {"inlet": {"type": "inflow", "flow": {"expression": INFLOW}},
                  "outlet": {"type": "reflection", "coefficient": 0.0}},
        "solver": solver,
        "run": {"t_end": t_end, "save_at": [],
                "probes": [{"vessel": "artery", "position": x} for x in stations(length)]}})


def linear_reference(x, t, viscous=False):
    """Linear-theory ``(p, Q)`` at position ``x`` and times ``t`` (arrays of ``t``)."""
    t = np.asarray(t, dtype=float)
    if not viscous:
        Q = q_in(t - x / C0)
        return Z0 * Q, Q
    T = 2.0 * max(4.0, float(t.max()) + 1.0)  # the FFT window
    dt = 5e-5
    M = int(round(T / dt))
    tj = np.arange(M) * dt
    sigma = 12.0 / T  # aliasing ~ exp(-sigma T)
    s = sigma + 2j * np.pi * np.fft.fftfreq(M, dt)
    G = dt * np.fft.fft(q_in(tj) * np.exp(-sigma * tj))  # Laplace transform of Q_in at s
    gamma = np.sqrt(s * (s + KAPPA)) / C0
    Qx = G * np.exp(-gamma * x)
    px = (RHO * C0 * C0 / A0) * (gamma / s) * Qx
    back = lambda F: (np.fft.ifft(F).real / dt) * np.exp(sigma * tj)
    return np.interp(t, tj, back(px)), np.interp(t, tj, back(Qx))


def peak(t, y):
    """Time and value of the maximum of ``y(t)``, refined by a parabola through three samples."""
    k = int(np.argmax(y))
    if 0 < k < len(y) - 1:
        t0, t1, t2 = t[k - 1:k + 2]
        y0, y1, y2 = y[k - 1:k + 2]
        # vertex of the parabola through the three points (non-uniform spacing)
        d0, d2 = t0 - t1, t2 - t1
        a = ((y0 - y1) / d0 - (y2 - y1) / d2) / (d0 - d2)
        b = (y0 - y1) / d0 - a * d0
        if a < 0:
            tp = -b / (2 * a)
            return t1 + tp, y1 + b * tp + a * tp * tp
    return t[k], y[k]


def compare(result, viscous=False):
    """Rows ``(x, q, t_ref, t_num, amp_ref, amp_num)`` for ``q`` in ``p, Q`` at every station."""
    rows = []
    length = result.network.vessel("artery").length
    for x in stations(length):
        tt = np.linspace(0.0, result.stats["t_end"], 40001)
        ref = dict(zip("pQ", linear_reference(x, tt, viscous)))
        for q in "pQ":
            t, y = result.probe("artery", x, q)
            tn, an = peak(t, y)
            tr, ar = peak(tt, ref[q])
            rows.append((x, q, tr, tn, ar, an))
    return rows


def report(result, viscous, label):
    rows = compare(result, viscous)
    lines = [f"{label}: {result.stats['cells']} cells, {result.stats['steps']} steps, "
             f"{result.stats['wall_time']:.1f} s",
             "| x [m] | quantity | peak time ref [s] | peak time [s] | error | amplitude ref | "
             "amplitude | error |",
             "|---|---|---|---|---|---|---|---|"]
    worst = 0.0
    for x, q, tr, tn, ar, an in rows:
        et, ea = (tn - tr) / tr, (an - ar) / ar
        worst = max(worst, abs(et), abs(ea))
        unit = "Pa" if q == "p" else "ml/s"
        f = 1.0 if q == "p" else 1e6
        lines.append(f"| {x:g} | {q} [{unit}] | {tr:.4f} | {tn:.4f} | {100 * et:+.3f} % | "
                     f"{ar * f:.4f} | {an * f:.4f} | {100 * ea:+.3f} % |")
    lines.append(f"largest relative error: {100 * worst:.3f} %")
    if viscous:
        amp0 = [an for x, q, tr, tn, ar, an in rows if q == "p" and x == 0.0][0]
        lines.append("damping of the pressure peak, amp(x) / amp(0): simulated | linear theory "
                     "| weak-damping estimate exp(-kappa x / (2 c0))")
        ref0 = [ar for x, q, tr, tn, ar, an in rows if q == "p" and x == 0.0][0]
        for x, q, tr, tn, ar, an in rows:
            if q == "p" and x > 0:
                lines.append(f"  x = {x:g} m: {an / amp0:.4f} | {ar / ref0:.4f} | "
                             f"{math.exp(-KAPPA * x / (2 * C0)):.4f}")
    return "\n".join(lines), worst


def main(argv=None):
    p = argparse.ArgumentParser(description=(__doc__ or "").partition("\n")[0])
    p.add_argument("--length", type=float, default=LENGTH, help="vessel length [m]")
    p.add_argument("--dx", type=float, default=1e-3, help="cell size [m]")
    p.add_argument("--orders", default="1,2", help="orders to run, e.g. 2 or 1,2")
    p.add_argument("--limiters", default="mc-smooth",
                   help="limiters of the order-2 runs, e.g. mc-smooth,mc,minmod")
    p.add_argument("--stepping", default="heun", help="time stepping of the order-2 runs: "
                   "heun (CFL 0.5) or hancock (CFL 0.9)")
    args = p.parse_args(argv)
    print(f"c0 = {C0:.4f} m/s, Z0 = {Z0:.5g} Pa s/m^3, beta = {BETA:.6g} Pa/m, "
          f"kappa = {KAPPA:.4f} 1/s")
    runs = []
    for order in (int(o) for o in args.orders.split(",")):
        runs += [(2, lim) for lim in args.limiters.split(",")] if order == 2 else [(1, None)]
    for viscous in (False, True):
        for order, limiter in runs:
            start = time.perf_counter()
            net = network(args.length, args.dx, viscous, order, limiter or "minmod",
                          stepping=args.stepping if order == 2 else None)
            res = vesselnet.simulate(net)
            text, _ = report(res, viscous, f"{'viscous' if viscous else 'inviscid'}, order "
                             f"{order}{' ' + limiter if limiter else ''}"
                             f"{' ' + args.stepping if order == 2 else ''}, "
                             f"dx = {args.dx * 1e3:g} mm, L = {args.length:g} m")
            print(text)
            print(f"({time.perf_counter() - start:.1f} s)\n", flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
