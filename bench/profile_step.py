"""Where the time of a step goes: each phase of ``CentralScheme.step`` (or, with ``--order 2``,
``MUSCLScheme.step``) timed alone.

For each network (default: ADAN56, the Circle of Willis, the paper's suction-w5000) the
phases of a step are timed in a loop of real steps (10th percentile over ``--steps`` steps, so
that preemption on a shared machine does not count):

* ``interior``: :func:`vesselnet.kernels.interior_fluxes` -- pressure, physical flux, the
  relaxation speed (time-step reduction), area jumps across tapered faces, the copy of the
  state and the traces of every node batch;
* ``nodes``: every batch's ``fluxes`` (``kernel_params``, i.e. signals, and the compiled
  kernel), and each batch alone;
* ``update``: :func:`vesselnet.kernels.advance_cells` -- interior fluxes on the fly, node
  fluxes at the vessel ends, the update in place and its check;
* ``lumped state``: ``advance`` of stateful conditions (Windkessel capacitors);
* ``step``: ``scheme.step`` as a whole, and ``saving``: one snapshot copy of the state.

Second order (``--order 2``), per stage of Heun's method: ``reconstruct``
(:func:`vesselnet.kernels.reconstruct`: pressure, impedance and the relaxation speed of every
cell, limited slopes, face areas), ``nodes`` (the first node solve on the extrapolated traces,
:func:`~vesselnet.kernels.limit_ends` and the second solve), ``faces + update``
(:func:`~vesselnet.kernels.muscl_update`: the interior face fluxes, the update and, in the last
stage, the mean with the step-start state), ``lumped state`` and the final copy into the state.

Usage::

    python bench/profile_step.py [NETWORK.yaml ...] [--steps 3000] [--order 2]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

import vesselnet
from vesselnet import kernels
from vesselnet.layout import Layout
from vesselnet.simulation import make_scheme

ROOT = Path(__file__).resolve().parent.parent
DEFAULT = [ROOT / "networks" / "boileau2015" / "adan56.yaml",
           ROOT / "networks" / "alastruey2007" / "circle_of_willis.yaml",
           ROOT / "networks" / "paper" / "suction-w5000.yaml"]


def warm_scheme(path: Path, order: int):
    """``(layout, scheme, state, t)`` of the network at ``order`` after 50 steps.

    The network's Courant number where its order is ``order``, else the scheme's default.
    """
    net = vesselnet.load_network(path)
    if net.solver.get("order", 1) != order:
        net.solver.pop("cfl", None)
    net.solver["order"] = order
    lay = Layout(net)
    sch = make_scheme(lay, net.solver)
    U = lay.initial_state()
    sch.initialise(U)
    t = 0.0
    for _ in range(50):
        dt, _ = sch.step(U, t, np.inf)
        t += dt
    return lay, sch, U, t


def profile(path: Path, steps: int) -> None:
    lay, sch, U, t = warm_scheme(path, 1)
    clock = time.perf_counter_ns
    names = (["interior", "nodes"] + [f"  {p.condition.type_name} x{p.cell.shape[0]}"
                                      f" ({p.cell.shape[1]} ends)" for p in sch.plans]
             + ["update", "lumped state", "step", "saving"])
    rec = np.zeros((steps, len(names)))
    nb = len(sch.plans)
    for it in range(steps):
        row = rec[it]
        c0 = clock()
        lam = sch._interior(U)
        c1 = clock()
        row[0] = c1 - c0
        for k, plan in enumerate(sch.plans):
            a = clock()
            plan.fluxes(lam, t)
            row[2 + k] = clock() - a
        c2 = clock()
        row[1] = c2 - c1
        dt = min(sch.cfl * sch.dx_min / lam, np.inf)
        kernels.advance_cells(U, lam, dt, *sch._advance_args)
        c3 = clock()
        row[2 + nb] = c3 - c2
        for plan in sch._stateful:
            plan.condition.advance(plan.traces(lam, t), plan.flux_A, dt)
        c4 = clock()
        row[3 + nb] = c4 - c3
        t += dt
        a = clock()
        dt, _ = sch.step(U, t, np.inf)
        row[4 + nb] = clock() - a
        t += dt
        a = clock()
        U.copy()
        row[5 + nb] = clock() - a
    us = np.percentile(rec, 10, axis=0) / 1000
    step = us[4 + nb]
    print(f"\n{path.relative_to(ROOT)}: {lay.size} cells, {len(sch.plans)} node batches; "
          f"step {step:.1f} us = {lay.size / step * 1e6:.3g} cell updates/s")
    for name, v in zip(names, us):
        print(f"  {name:34s} {v:8.2f} us  {100 * v / step:5.1f} %")


def profile_order2(path: Path, steps: int) -> None:
    lay, sch, U, t = warm_scheme(path, 2)
    clock = time.perf_counter_ns
    names = ["stage 1: reconstruct", "stage 1: nodes", "stage 1: faces + update",
             "lumped state", "stage 2: reconstruct", "stage 2: nodes",
             "stage 2: faces + update (+ mean)", "lumped state", "copy into the state",
             "step", "saving"]
    rec = np.zeros((steps, len(names)))
    stateful, saved, F0 = sch._lumped, sch._saved, sch._F0
    U1, U2 = sch._U1, sch._U2
    for it in range(steps):
        row = rec[it]
        c = [clock()]
        lam = sch._reconstruct(U)
        c.append(clock())
        dt = sch.cfl * sch.dx_min / lam
        for p, old in zip(stateful, saved):
            for k, v in p.condition.state.items():
                old[k][...] = v
        sch._node_fluxes(U, lam, t)
        c.append(clock())
        sch._update(U, lam, dt, U1, None)
        c.append(clock())
        for p, F in zip(stateful, F0):
            F[...] = p.flux_A
            p.condition.advance(p.traces(lam, t), p.flux_A, dt)
        c.append(clock())
        lam2 = max(lam, sch._reconstruct(U1))
        c.append(clock())
        sch._node_fluxes(U1, lam2, t + dt)
        c.append(clock())
        sch._update(U1, lam2, dt, U2, U)
        c.append(clock())
        sch._restore(stateful, saved)
        for p, F in zip(stateful, F0):
            F += p.flux_A
            F *= 0.5
            p.condition.advance(p.traces(lam2, t + dt), F, dt)
        c.append(clock())
        U[...] = U2
        c.append(clock())
        row[:9] = np.diff(c)
        t += dt
        a = clock()
        dt, _ = sch.step(U, t, np.inf)
        row[9] = clock() - a
        t += dt
        a = clock()
        U.copy()
        row[10] = clock() - a
    us = np.percentile(rec, 10, axis=0) / 1000
    step = us[9]
    limiter = {v: k for k, v in sch.LIMITERS.items()}[sch.limiter]
    print(f"\n{path.relative_to(ROOT)} (order 2, {limiter}): "
          f"{lay.size} cells, {len(sch.plans)} node batches; step {step:.1f} us = "
          f"{lay.size / step * 1e6:.3g} cell updates/s")
    for name, v in zip(names, us):
        print(f"  {name:34s} {v:8.2f} us  {100 * v / step:5.1f} %")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("networks", nargs="*", type=Path, default=DEFAULT)
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--order", type=int, choices=(1, 2), default=1)
    args = ap.parse_args(argv)
    for path in args.networks:
        (profile if args.order == 1 else profile_order2)(path.resolve(), args.steps)


if __name__ == "__main__":
    main()
