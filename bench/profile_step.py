"""Where the time of a step goes: each phase of ``CentralScheme.step`` (or, with ``--order 2``,
``MUSCLScheme.step``; with ``--stepping hancock``, ``HancockScheme.step``) timed alone.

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

MUSCL-Hancock (``--stepping hancock``, order 2, the scheme's own Courant number 0.9):
``reconstruct``, ``limit`` (the first node solve on the extrapolated traces and
:func:`~vesselnet.kernels.limit_ends`), ``lumped state to mid-step``, ``predict``
(:func:`~vesselnet.kernels.hancock_predict`), ``gather + faces``
(:func:`~vesselnet.kernels.gather_predicted`, :func:`~vesselnet.kernels.hancock_faces`),
``nodes`` (the solve on the predicted traces), ``update``
(:func:`~vesselnet.kernels.hancock_update`), ``lumped state`` (restore and the full step) and
the copy into the state; ``save/restore lumped state`` is the copy of the lumped state at
the step start (in the Heun table it counts to stage 1's nodes).

Every table ends with ``step`` (the scheme's own ``step``, timed alone) and ``saving``.

Usage::

    python bench/profile_step.py [NETWORK.yaml ...] [--steps 3000] [--order 2]
                                 [--stepping heun|hancock]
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


def warm_scheme(path: Path, order: int, stepping: str | None = None):
    """``(layout, scheme, state, t)`` of the network at ``order`` (and ``stepping``) after 50 steps.

    The network's Courant number where its method is the one asked for, else the scheme's
    default.
    """
    net = vesselnet.load_network(path)
    if order == 2 and stepping is None:
        stepping = "heun"
    if (net.solver.get("order", 1) != order
            or (order == 2 and net.solver.get("stepping", "heun") != stepping)):
        net.solver.pop("cfl", None)
    net.solver["order"] = order
    if order == 2:
        net.solver["stepping"] = stepping
    else:
        net.solver.pop("stepping", None)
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
    lay, sch, U, t = warm_scheme(path, 2, "heun")
    clock = time.perf_counter_ns
    names = ["stage 1: reconstruct", "stage 1: nodes", "stage 1: faces + update",
             "lumped state", "stage 2: reconstruct", "stage 2: nodes",
             "stage 2: faces + update (+ mean)", "lumped state", "copy into the state",
             "step", "saving"]
    rec = np.zeros((steps, len(names)))
    stateful, F0 = sch._lumped, sch._F0
    U1, U2 = sch._U1, sch._U2
    for it in range(steps):
        row = rec[it]
        c = [clock()]
        lam = sch._reconstruct(U)
        c.append(clock())
        dt = sch.cfl * sch.dx_min / lam
        sch._save_lumped()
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
        sch._restore_lumped()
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


def profile_hancock(path: Path, steps: int) -> None:
    lay, sch, U, t = warm_scheme(path, 2, "hancock")
    clock = time.perf_counter_ns
    names = ["reconstruct", "save/restore lumped state", "limit (first node solve)",
             "lumped state to mid-step", "predict + clip ends", "gather + faces", "nodes",
             "update", "lumped state", "copy into the state", "step", "saving"]
    rec = np.zeros((steps, len(names)))
    stateful = sch._lumped
    for it in range(steps):
        row = rec[it]
        c = [clock()]
        lam = sch._reconstruct(U)
        c.append(clock())
        dt = sch.cfl * sch.dx_min / lam
        sch._save_lumped()
        c.append(clock())
        sch._limit(U, lam, t)
        c.append(clock())
        for p in stateful:
            if not p.solved:
                p.fluxes(lam, t)
            p.condition.advance(p.traces(lam, t), p.flux_A, 0.5 * dt)
        c.append(clock())
        top = kernels.hancock_predict(U, *sch._predict_args, dt, sch.inv_dx, lay.K_R,
                                      sch._first, sch._last, sch._clip, sch._QL, sch._QR)
        lam2 = max(lam, top)
        kernels.hancock_clip_ends(U, sch._pc, sch._zc, sch._muscl_law, lay.rho, sch._GH,
                                  sch._gidx, sch._sidx, sch._QL, sch._QR)
        c.append(clock())
        kernels.gather_predicted(sch._QL, sch._QR, *sch._gather_args)
        kernels.hancock_faces(sch._QL, sch._QR, lay.rho, lam2, sch._cflag, sch._fix_law,
                              bool(sch._wflags[0]), sch._Fc)
        c.append(clock())
        t_mid = t + 0.5 * dt
        for plan in sch.plans:
            plan.fluxes(lam2, t_mid)
        c.append(clock())
        kernels.hancock_update(U, dt, sch._U1, sch._QL, sch._QR, sch._first, sch._last,
                               sch._ends, sch.inv_dx, lay.K_R, sch._sidx, sch._F, sch._Fc,
                               sch._FLm, sch._FRm)
        c.append(clock())
        sch._restore_lumped()
        for p in stateful:
            p.condition.advance(p.traces(lam2, t_mid), p.flux_A, dt)
        c.append(clock())
        U[...] = sch._U1
        c.append(clock())
        row[:10] = np.diff(c)
        t += dt
        a = clock()
        dt, _ = sch.step(U, t, np.inf)
        row[10] = clock() - a
        t += dt
        a = clock()
        U.copy()
        row[11] = clock() - a
    us = np.percentile(rec, 10, axis=0) / 1000
    step = us[10]
    limiter = {v: k for k, v in sch.LIMITERS.items()}[sch.limiter]
    print(f"\n{path.relative_to(ROOT)} (order 2, hancock, {limiter}, cfl {sch.cfl:g}): "
          f"{lay.size} cells, {len(sch.plans)} node batches; step {step:.1f} us = "
          f"{lay.size / step * 1e6:.3g} cell updates/s")
    for name, v in zip(names, us):
        print(f"  {name:34s} {v:8.2f} us  {100 * v / step:5.1f} %")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("networks", nargs="*", type=Path, default=DEFAULT)
    ap.add_argument("--steps", type=int, default=3000)
    ap.add_argument("--order", type=int, choices=(1, 2), default=1)
    ap.add_argument("--stepping", choices=("heun", "hancock"), default=None,
                    help="the second-order time stepping (implies --order 2; default heun)")
    args = ap.parse_args(argv)
    for path in args.networks:
        if args.stepping == "hancock":
            profile_hancock(path.resolve(), args.steps)
        elif args.order == 2 or args.stepping == "heun":
            profile_order2(path.resolve(), args.steps)
        else:
            profile(path.resolve(), args.steps)


if __name__ == "__main__":
    main()
