"""Observed orders, CFL range and Riemann behaviour of the first- and second-order schemes.

Prints the tables of ``docs/orders.md``.  The set-ups are those of the tests (imported from
``tests/``): smooth-pulse convergence through every node type
(``tests/test_second_order_nodes.py``, plus the single vessel of ``tests/test_second_order.py``)
and the Riemann problems of ``tests/test_riemann_order2.py``.

Usage::

    python bench/order2_study.py [--quick]

``--quick`` skips the finest resolution (about 15 s instead of 40 s).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

import test_riemann_order2 as riemann  # noqa: E402
import test_second_order as single  # noqa: E402
import test_second_order_nodes as nodes  # noqa: E402

from vesselnet import SimulationError  # noqa: E402

CASES = ["junction", "bifurcation", "windkessel", "tip"]


def fmt(orders):
    return " ".join(f"{o:5.2f}" for o in orders)


def single_vessel_orders(order, limiter, cfl, Ns):
    sols = []
    for N in Ns:
        net = single.pulse_network(N, order, limiter=limiter)
        net.solver["cfl"] = cfl
        sols.append(single.run(net))
    errs = [np.abs(c[1] - 0.5 * (f[1, 0::2] + f[1, 1::2])).mean() for c, f in zip(sols, sols[1:])]
    return [float(np.log2(a / b)) for a, b in zip(errs, errs[1:])], errs


def order_table(ns, ns_single):
    print("## Observed orders (successive pairs, finest last)\n")
    print(f"cells per 5 cm: {ns} (single vessel: {ns_single} per 10 cm)\n")
    print("| case | order 1 (CFL 0.9) | order 2 minmod | order 2 MC | order 2 mc-smooth |")
    print("|---|---|---|---|---|")
    row = [fmt(single_vessel_orders(order, limiter, cfl, ns_single)[0]) for order, limiter, cfl
           in ((1, "minmod", 0.9), (2, "minmod", 0.5), (2, "mc", 0.5), (2, "mc-smooth", 0.5))]
    print("| single vessel | " + " | ".join(row) + " |")
    for case in CASES:
        row = []
        cap = []
        for order, limiter, cfl in ((1, "minmod", 0.9), (2, "minmod", 0.5), (2, "mc", 0.5),
                                    (2, "mc-smooth", 0.5)):
            o, node_o, _ = nodes.observed_orders(case, limiter, ns, order=order, cfl=cfl)
            row.append(fmt(o))
            cap.append(fmt(node_o))
        print(f"| {case} | " + " | ".join(row) + " |")
        if case == "windkessel":
            print("| windkessel, capacitor pressure | " + " | ".join(cap) + " |")
    print()


def cfl_table(ns, ns_single):
    print("## CFL study of the second-order scheme\n")
    print("Observed orders (successive pairs, finest last); 'unstable' = the run failed or the "
          "error grew under refinement.\n")
    print("| CFL | limiter | single vessel | junction | tip | Riemann max TV/TV_exact | "
          "Riemann L1 / order 1 |")
    print("|---|---|---|---|---|---|---|")
    for cfl in (0.5, 0.7, 0.9):
        for limiter in ("minmod", "mc", "mc-smooth"):
            cells = []
            try:
                o, errs = single_vessel_orders(2, limiter, cfl, ns_single)
                cells.append(fmt(o) + (" (error grows)" if np.any(np.diff(errs) > 0) else ""))
            except SimulationError as err:
                cells.append(f"unstable ({err.where})")
            for case in ("junction", "tip"):
                try:
                    o, _, errs = nodes.observed_orders(case, limiter, ns, order=2, cfl=cfl)
                    cells.append(fmt(o) + (" (error grows)" if np.any(np.diff(errs) > 0) else ""))
                except SimulationError as err:
                    cells.append(f"unstable ({err.where})")
            tv, ratio = [], []
            for problem in riemann.PROBLEMS:
                for config in ("static-bernoulli", "interior"):
                    try:
                        e1, _ = riemann.solve(problem, config, 200, 1)
                        e2, t = riemann.solve(problem, config, 200, 2, limiter, cfl=cfl)
                        tv.append(t.max())
                        ratio.append((e2 / e1).max())
                    except SimulationError:
                        tv.append(np.inf)
                        ratio.append(np.inf)
            cells.append(f"{max(tv):.4f}")
            cells.append(f"{max(ratio):.2f}")
            print(f"| {cfl} | {limiter} | " + " | ".join(cells) + " |")
    print()


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="skip the finest resolution")
    args = p.parse_args(argv)
    ns = (100, 200, 400, 800) if args.quick else (100, 200, 400, 800, 1600)
    ns_single = (100, 200, 400, 800, 1600) if args.quick else (100, 200, 400, 800, 1600, 3200)
    start = time.perf_counter()
    order_table(ns, ns_single)
    cfl_table(ns, ns_single)
    print(f"({time.perf_counter() - start:.0f} s)")


if __name__ == "__main__":
    main()
