"""Sweep throughput on Dask: ``--workers 2`` against ``--workers 1``, and the per-member overhead.

The sweep: ``networks/boileau2015/ibif.yaml`` at one cardiac cycle (1.1 s), its
first outlet's R1 varied over ``--members`` values (16 by default), one metric
(the maximum pressure at the middle of the aorta).  Each worker count runs the
same sweep in a fresh local cluster; the numba cache is warm (a first,
unreported run fills it if needed).  With ``--repeat N`` the worker counts
take turns N times (1, 2, 1, 2, ...), so that a change of the machine's load
falls on both, and the medians are printed at the end.

Printed per run:

- ``cluster``: starting the LocalCluster and its worker processes [s];
- ``warm-up``: one step of the first member on each worker (kernels loaded
  from the disk cache, or compiled into it) [s];
- ``members``: from the first submission to the last row [s], and the
  throughput [members/s] that the speed-up compares;
- per member [ms]: ``load`` (reading and validating the network with its
  overrides), ``run`` (simulating and reducing to the metrics: the member's
  wall time minus its load), ``CPU`` (the CPU time of the member's thread:
  CPU much below wall means the worker waited for a core), and ``scheduling``
  = members phase x workers / members - the member's wall time (the time a
  worker is not running a member: the round trip to the scheduler, transfer
  of the task and the row, waiting for a core);
- the CPU account of the members phase, per member [ms], which the machine's
  load does not change: ``members`` (the members' threads), ``dask in
  workers`` (the workers' other threads: event loop, heartbeats, monitors),
  ``client+scheduler`` (this process: the client, the scheduler, the
  nannies), and the overhead as a share of the members' CPU;
- the bytes shipped per member (the pickled task arguments and row);
- with ``--plain``, the same members in 1 and 2 plain processes without Dask
  (static split, the kernels warm), with their ratio: what the machine allows.

The ratio that issue 12 asks for is the median over the repeats of
throughput(2 workers) / throughput(1 worker), printed with each round's ratio;
after it, the ratio that the CPU account allows on an idle machine: with
``w`` workers on ``w`` cores each member costs its CPU plus the overhead,
with one worker the overhead runs on the spare core.  On a busy machine the
measured ratio falls below it (the workers wait for a core).

Usage::

    python bench/sweep.py [--members 16] [--cycles 1] [--workers 1 2] [--repeat 3] [--plain]
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from vesselnet.sweep import load_spec, read_journal, sweep  # noqa: E402

IBIF = ROOT / "networks" / "boileau2015" / "ibif.yaml"


def spec(members: int, cycles: int) -> dict:
    return {
        "network": str(IBIF),
        "set": {"run.cycles": cycles, "run.t_end": None, "run.save_at": []},
        "parameters": {"nodes.n3.R1": {"range": [4.0e7, 1.0e8], "samples": members}},
        "metrics": {"p_max": {"vessel": "parent", "position": 0.043, "quantity": "p",
                              "reduce": "max"}},
    }


def shipped(members: int, cycles: int, rows) -> float:
    """Mean bytes per member: the pickled task arguments there and the row back."""
    s = load_spec(spec(members, cycles))
    sizes = [len(pickle.dumps((m, str(s.network), s.member_overrides(m), s.metrics, None)))
             + len(pickle.dumps(rows[m])) for m in rows]
    return float(np.mean(sizes))


def one(workers: int, members: int, cycles: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "sweep"
        start = time.perf_counter()
        frame = sweep(spec(members, cycles), workers=workers, output=out)
        total = time.perf_counter() - start
        info = json.loads((out / "sweep.json").read_text())
        rows = read_journal(out)
    assert set(frame["status"]) == {"ok"}, frame["error"].tolist()
    loop = info["timing"]["members"]
    wall = np.array([r["wall_time"] for r in rows.values()])
    load = np.array([r["load_time"] for r in rows.values()])
    cpu = np.array([r["cpu_time"] for r in rows.values()])
    acc = info["cpu"]
    worker_cpu = sum(acc["workers"].values()) if acc["workers"] else np.nan
    ms = 1e3 / members
    return {"workers": workers, "total": total, "cluster": info.get("cluster_start", np.nan),
            "warm_up": info["timing"]["warm_up"], "loop": loop, "throughput": members / loop,
            "load_ms": 1e3 * load.mean(), "run_ms": 1e3 * (wall - load).mean(),
            "cpu_ms": 1e3 * cpu.mean(),
            "sched_ms": 1e3 * (loop * workers / members - wall.mean()),
            "acc_members_ms": ms * acc["members"],
            "acc_dask_ms": ms * (worker_cpu - acc["members"]),
            "acc_client_ms": ms * acc["client"],
            "overhead": (worker_cpu - acc["members"] + acc["client"]) / acc["members"],
            "bytes": shipped(members, cycles, rows),
            "compiled": [k["compiled"] for k in info.get("kernels", {}).values()]}


def _plain_worker(k, workers, members, cycles, ready, go, out):
    """A plain process of ``plain``: warm up, wait for the start, run members k, k+workers, ..."""
    from vesselnet.sweep.member import run_member, warm_up

    s = load_spec(spec(members, cycles))
    net = str(s.network)
    warm_up(net, s.member_overrides(0), s.metrics)
    ready.wait()
    go.wait()
    for m in range(k, members, workers):
        out.put(run_member(m, net, s.member_overrides(m), s.metrics))


def plain(workers: int, members: int, cycles: int) -> dict:
    """The same members in plain processes, without Dask: what the machine allows."""
    import multiprocessing as mp

    from vesselnet.sweep.engine import WORKER_ENV

    ctx = mp.get_context("spawn")
    ready, go, out = ctx.Barrier(workers + 1), ctx.Event(), ctx.Queue()
    saved = {k: os.environ.get(k) for k in WORKER_ENV}
    os.environ.update(WORKER_ENV)
    try:
        procs = [ctx.Process(target=_plain_worker, args=(k, workers, members, cycles, ready, go,
                                                         out)) for k in range(workers)]
        for pr in procs:
            pr.start()
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v
    ready.wait()
    t0 = time.perf_counter()
    go.set()
    rows = [out.get() for _ in range(members)]
    loop = time.perf_counter() - t0
    for pr in procs:
        pr.join()
    assert all(r["status"] == "ok" for r in rows), [r["error"] for r in rows]
    return {"workers": workers, "throughput": members / loop,
            "wall_ms": 1e3 * np.mean([r["wall_time"] for r in rows]),
            "cpu_ms": 1e3 * np.mean([r["cpu_time"] for r in rows])}


def show(r: dict) -> str:
    return (f"workers {r['workers']}: cluster {r['cluster']:.2f} s, warm-up {r['warm_up']:.2f} s, "
            f"members {r['loop']:.2f} s ({r['throughput']:.2f} members/s)\n"
            f"  per member: load {r['load_ms']:.1f} ms, run {r['run_ms']:.0f} ms (CPU "
            f"{r['cpu_ms']:.0f}), scheduling {r['sched_ms']:.1f} ms; {r['bytes']:.0f} bytes "
            f"shipped; kernels compiled per worker {r['compiled']}\n"
            f"  CPU per member: members {r['acc_members_ms']:.0f} ms, dask in workers "
            f"{r['acc_dask_ms']:.1f} ms, client+scheduler {r['acc_client_ms']:.1f} ms "
            f"(overhead {100 * r['overhead']:.1f} % of the members' CPU)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--members", type=int, default=16)
    ap.add_argument("--cycles", type=int, default=1)
    ap.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=1, help="rounds over the worker counts")
    ap.add_argument("--plain", action="store_true",
                    help="also run the members in plain processes (no Dask) in each round")
    args = ap.parse_args(argv)
    print(f"cores: {os.cpu_count()}; load before: {_uptime()}")
    print(f"sweep: {args.members} members of {IBIF.relative_to(ROOT)} at {args.cycles} "
          "cycle(s)", flush=True)
    one(args.workers[0], 2, args.cycles)  # fills a cold numba cache; not reported
    results: dict[int, list] = {w: [] for w in args.workers}
    plains: dict[int, list] = {w: [] for w in args.workers}
    for k in range(args.repeat):
        for w in args.workers:
            r = one(w, args.members, args.cycles)
            results[w].append(r)
            print(f"[round {k + 1}, load {os.getloadavg()[0]:.2f}] {show(r)}", flush=True)
        for w in args.workers if args.plain else ():
            r = plain(w, args.members, args.cycles)
            plains[w].append(r)
            print(f"[round {k + 1}, load {os.getloadavg()[0]:.2f}] plain processes {w} (no "
                  f"Dask): {r['throughput']:.2f} members/s; per member: wall "
                  f"{r['wall_ms']:.0f} ms, CPU {r['cpu_ms']:.0f} ms", flush=True)
    print("medians:")
    keys = ("throughput", "load_ms", "run_ms", "cpu_ms", "sched_ms", "acc_members_ms",
            "acc_dask_ms", "acc_client_ms", "overhead")
    for w, rs in results.items():
        med = {key: float(np.median([r[key] for r in rs])) for key in keys}
        print(f"  workers {w}: {med['throughput']:.2f} members/s; per member: load "
              f"{med['load_ms']:.1f} ms, run {med['run_ms']:.0f} ms (CPU {med['cpu_ms']:.0f}), "
              f"scheduling {med['sched_ms']:.1f} ms; CPU overhead {100 * med['overhead']:.1f} %")
    if 1 in results:
        for w, rs in results.items():
            if w == 1:
                continue
            ratios = [r["throughput"] / b["throughput"] for r, b in zip(rs, results[1])]
            print(f"throughput {w} workers / 1 worker: median {np.median(ratios):.2f}x "
                  f"(rounds: {', '.join(f'{x:.2f}' for x in ratios)})")
            # what the CPU account allows on an idle machine with >= w cores: w workers each
            # pay a member's CPU plus the overhead; 1 worker leaves the overhead to a spare core
            m1 = np.median([r["acc_members_ms"] for r in results[1]])
            mw = np.median([r["acc_members_ms"] + r["acc_dask_ms"] + r["acc_client_ms"]
                            for r in rs])
            print(f"  from the CPU account (idle machine, {w} cores): at most {w * m1 / mw:.2f}x "
                  f"= {w} x {m1:.0f} ms / {mw:.0f} ms (CPU per member, 1 worker: members; "
                  f"{w} workers: members and overhead)")
    if args.plain and 1 in plains:
        for w, rs in plains.items():
            if w != 1:
                ratios = [r["throughput"] / b["throughput"] for r, b in zip(rs, plains[1])]
                print(f"plain processes (no Dask), {w} / 1: median {np.median(ratios):.2f}x "
                      f"(rounds: {', '.join(f'{x:.2f}' for x in ratios)})")
    print(f"load after: {_uptime()}")
    return 0


def _uptime() -> str:
    try:
        return subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    except OSError:  # pragma: no cover
        return "?"


if __name__ == "__main__":
    raise SystemExit(main())
