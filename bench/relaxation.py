"""Benchmark of ``solver: {relaxation: global | local}`` (issue 14, section 3).

For the Circle of Willis (``networks/alastruey2007``) and ADAN56 (``networks/boileau2015``),
at order 1 (Courant number 0.9) and order 2 (MUSCL + Heun, 0.5), it runs one cardiac cycle
(1 s) from the initial state with the global and the local relaxation speed, alternately
(``--repeat`` times each; the best counts), and prints the time steps, the wall time of the
stepping loop, the time per step and the ratios global / local.  The load average is
printed with the table: the machine may be shared.

Usage::

    python bench/relaxation.py [--repeat 3] [--quick]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(ROOT))

import vesselnet  # noqa: E402
from vesselnet.layout import Layout  # noqa: E402
from vesselnet.simulation import make_scheme  # noqa: E402

NETWORKS = {"circle-of-willis": ROOT / "networks" / "alastruey2007" / "circle_of_willis.yaml",
            "adan56": ROOT / "networks" / "boileau2015" / "adan56.yaml"}


def one_run(net, order, relaxation, T):
    """``(steps, wall time [s])`` of stepping ``net`` over ``[0, T]``."""
    solver = {"order": order, "relaxation": relaxation}
    lay = Layout(net)
    scheme = make_scheme(lay, solver)
    U = lay.initial_state()
    scheme.initialise(U)
    t, steps = 0.0, 0
    t0 = time.perf_counter()
    while t < T:
        dt, _ = scheme.step(U, t, T - t)
        t = T if dt >= T - t else t + dt
        steps += 1
    return steps, time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--quick", action="store_true", help="a quarter cycle")
    args = ap.parse_args(argv)
    T = 0.25 if args.quick else 1.0
    print(f"load average {os.getloadavg()[0]:.2f} at the start; one run = {T:g} s simulated")
    print("| network | cells | order | steps global | steps local | steps global/local | "
          "time global [s] | time local [s] | time global/local | µs/step global | "
          "µs/step local |\n|---|---|---|---|---|---|---|---|---|---|---|")
    for name, path in NETWORKS.items():
        net = vesselnet.load_network(path)
        for order in (1, 2):
            for relaxation in ("global", "local"):  # warm-up: the kernels loaded
                one_run(net, order, relaxation, 1e-4)
            best = {}
            for _ in range(args.repeat):
                for relaxation in ("global", "local"):
                    steps, wall = one_run(net, order, relaxation, T)
                    old = best.get(relaxation, (steps, float("inf")))
                    best[relaxation] = (steps, min(old[1], wall))
            (sg, tg), (sl, tl) = best["global"], best["local"]
            print(f"| {name} | {net.cells} | {order} | {sg} | {sl} | {sg / sl:.3f} | {tg:.3f} | "
                  f"{tl:.3f} | {tg / tl:.3f} | {1e6 * tg / sg:.1f} | {1e6 * tl / sl:.1f} |",
                  flush=True)
    print(f"load average {os.getloadavg()[0]:.2f} at the end")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
