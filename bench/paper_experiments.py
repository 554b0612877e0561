"""Benchmark: the paper's four experiments, vesselnet versus a plain numpy implementation.

Runs ``networks/paper/{insertion-rc010, insertion-rc025, suction-w5000,
suction-w10000}.yaml`` with vesselnet (warm: kernels compiled and loaded
before timing; the first-call time is printed separately) and the same
experiments with the independent plain-numpy transcription of the paper's
scheme in ``reference_paper_scheme.py``.  Prints time steps per second and cell
updates per second for both, best of ``--repeat`` runs.

Usage::

    python bench/paper_experiments.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import vesselnet  # noqa: E402
from reference_paper_scheme import run_reference  # noqa: E402

CASES = {
    "insertion-rc010": dict(Rc=0.1, w0=0.0, t_end=0.008, save_at=(0.002, 0.004, 0.006)),
    "insertion-rc025": dict(Rc=0.25, w0=0.0, t_end=0.008, save_at=(0.002, 0.004, 0.006)),
    "suction-w5000": dict(Rc=0.1, w0=-5000.0, t_end=0.005, save_at=(0.0025,)),
    "suction-w10000": dict(Rc=0.1, w0=-10000.0, t_end=0.005, save_at=(0.0025,)),
}


def best_of(repeat, func):
    best, out = float("inf"), None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = func()
        best = min(best, time.perf_counter() - t0)
    return best, out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args(argv)

    nets = {k: vesselnet.load_network(HERE.parent / "networks" / "paper" / f"{k}.yaml") for k in CASES}
    t0 = time.perf_counter()
    vesselnet.simulate(nets["insertion-rc010"], t_end=1e-5)
    print(f"first call (compile or load cached kernels): {time.perf_counter() - t0:.2f} s")

    head = f"{'experiment':18s} {'steps':>6s} {'cells':>5s} {'vesselnet s':>11s} {'steps/s':>9s} " \
           f"{'cell upd/s':>10s} {'numpy s':>8s} {'steps/s':>9s} {'cell upd/s':>10s} {'speed-up':>8s}"
    print(head)
    tot = [0, 0.0, 0.0, 0]
    for name, case in CASES.items():
        tv, res = best_of(args.repeat, lambda: vesselnet.simulate(nets[name]))
        tr, ref = best_of(args.repeat, lambda: run_reference(u0=254.65, **case))
        steps, cells = res.stats["steps"], res.stats["cells"]
        tot[0] += steps
        tot[1] += tv
        tot[2] += tr
        tot[3] += steps * cells
        print(f"{name:18s} {steps:6d} {cells:5d} {tv:11.4f} {steps / tv:9.0f} {steps * cells / tv:10.3g} "
              f"{tr:8.4f} {ref['steps'] / tr:9.0f} {ref['steps'] * cells / tr:10.3g} {tr / tv:8.2f}")
    steps, tv, tr, upd = tot
    print(f"{'total':18s} {steps:6d} {'':5s} {tv:11.4f} {steps / tv:9.0f} {upd / tv:10.3g} "
          f"{tr:8.4f} {steps / tr:9.0f} {upd / tr:10.3g} {tr / tv:8.2f}")


if __name__ == "__main__":
    main()
