"""Running a sweep on Dask distributed: members as tasks, rows as they finish, nothing lost.

:func:`sweep` submits one task per member (:func:`vesselnet.sweep.member.run_member`)
to a Dask cluster -- by default a ``LocalCluster`` of one single-threaded
worker process per core, with numba's and the BLAS libraries' threads pinned
to one and distributed's periodic callbacks thinned out (``WORKER_CONFIG``) --
and collects the rows as the members finish:

* every finished row is appended at once to ``DIR/journal.jsonl`` (one JSON
  object a line), so a sweep killed in any way keeps what it did;
* ``DIR/summary.csv`` (one row per member, in member order) is written at the
  end, and also when the sweep is interrupted (Ctrl-C) or fails;
* ``resume=True`` keeps the rows of the journal and runs only the members
  missing from it, after checking that ``DIR/sweep.json`` describes the same
  sweep (the same members with the same values);
* a worker process that dies while running a member is replaced by Dask and the
  member retried once (``distributed.scheduler.allowed-failures: 1`` on the
  local cluster); if that worker dies too, the member is a ``failed`` row.

Before the members, one worker runs a single step of the first member
(:func:`vesselnet.sweep.member.warm_up`), which fills numba's on-disk cache if it
is cold; then the other workers do the same at once, loading the compiled
kernels from the cache instead of each compiling them.  ``sweep.json`` records per worker how many
kernels it loaded and compiled, and where the CPU time of the members phase went (``cpu``).
"""

from __future__ import annotations

import json
import math
import os
import platform
import sys
import time
from collections.abc import Mapping
from pathlib import Path

from ..errors import ConfigError, Problem
from .spec import SweepSpec, load_spec

__all__ = ["sweep", "SUMMARY", "JOURNAL", "SWEEP_JSON", "MEMBERS", "WORKER_ENV",
           "WORKER_CONFIG", "read_journal"]

SUMMARY, JOURNAL, SWEEP_JSON, MEMBERS = "summary.csv", "journal.jsonl", "sweep.json", "members"
#: Environment of the local workers: one thread each (the parallelism is the workers).
WORKER_ENV = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
              "OPENBLAS_NUM_THREADS": "1"}
#: Dask settings of the local cluster's worker processes (and of its scheduler and nannies,
#: in this process), against the CPU that distributed's periodic callbacks take from the members
#: on a machine with as many workers as cores: an idle default worker takes 4-5 % of a core
#: (its event loop wakes every 10 ms to sample the stacks for the dashboard's profile, every
#: 20 ms to measure its own latency, every 100 ms to check its memory), 0.4-0.5 % with these.
#: The heartbeats, the memory limit (a worker above 95 % of its share is restarted) and the
#: retries are kept.
WORKER_CONFIG = {
    "distributed.worker.profile.enabled": False,            # no stack sampling every 10 ms
    "distributed.admin.tick.interval": "1s",                 # event-loop latency check, 20 ms
    "distributed.admin.system-monitor.interval": "5s",       # CPU/memory/network record, 500 ms
    "distributed.admin.system-monitor.disk": False,          # and no disk counters
    "distributed.worker.memory.monitor-interval": "1s",      # memory check, 100 ms
}
#: Value of ``format`` in ``sweep.json``.
FORMAT = "vesselnet-sweep"
#: The function a worker runs per member (tests replace it); ``None``: ``run_member``.
_RUNNER = None
#: Spec entries that must agree for ``resume``.
_SAME = ("network", "set", "keys", "members", "metrics", "save")


def _versions() -> dict:
    from .. import __version__

    out = {"vesselnet": __version__, "python": platform.python_version()}
    for name in ("numpy", "scipy", "numba", "pandas", "dask", "distributed"):
        try:
            out[name] = __import__(name).__version__
        except Exception:  # pragma: no cover - a missing optional library
            out[name] = None
    return out


def member_name(member: int, count: int) -> str:
    """Folder name of ``member`` under ``DIR/members`` (zero-padded)."""
    return f"{member:0{max(4, len(str(count - 1)))}d}"


def read_journal(directory) -> dict[int, dict]:
    """The rows of ``DIR/journal.jsonl`` by member (a truncated last line is ignored)."""
    path = Path(directory) / JOURNAL
    rows: dict[int, dict] = {}
    if not path.is_file():
        return rows
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            row = json.loads(line)
        except json.JSONDecodeError:
            continue
        if isinstance(row, dict) and "member" in row:
            rows[int(row["member"])] = row
    return rows


def _frame(spec: SweepSpec, rows: Mapping[int, dict]):
    """The summary table: member, parameter keys, status, error, metrics, wall_time."""
    import pandas as pd

    columns = ["member", *spec.keys, "status", "error", *spec.metrics, "wall_time"]
    records = []
    for m in sorted(rows):
        row = rows[m]
        rec = {"member": m}
        for k in spec.keys:
            v = spec.members[m][k]
            rec[k] = json.dumps(v) if isinstance(v, (list, dict)) else v
        rec["status"] = row.get("status", "failed")
        rec["error"] = row.get("error", "")
        for name in spec.metrics:
            v = row.get(name)
            rec[name] = math.nan if v is None else float(v)
        rec["wall_time"] = float(row.get("wall_time", math.nan))
        records.append(rec)
    return pd.DataFrame.from_records(records, columns=columns)


def _write_summary(out: Path, frame) -> None:
    tmp = out / (SUMMARY + ".tmp")
    frame.to_csv(tmp, index=False)
    os.replace(tmp, out / SUMMARY)


def _write_json(path: Path, data) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(data, indent=1, allow_nan=True) + "\n", encoding="utf-8")
    os.replace(tmp, path)


def _check_resume(out: Path, spec_json: dict) -> dict:
    path = out / SWEEP_JSON
    try:
        old = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        raise ConfigError([Problem("", f"cannot resume: {path} is missing or unreadable",
                                   "the output folder of an earlier run of this sweep",
                                   str(out))]) from None
    old_spec = old.get("spec", {})
    differ = [k for k in _SAME if old_spec.get(k) != spec_json.get(k)]
    if differ:
        raise ConfigError([Problem("", f"cannot resume: {out} holds another sweep (its "
                                   f"{', '.join(differ)} differ)",
                                   "the same sweep (and --set), or another output folder",
                                   str(out))])
    return old


def _local_cluster(workers: int):
    import dask
    from distributed import LocalCluster

    try:
        import bokeh  # noqa: F401  (the dashboard needs it)
        dashboard = ":8787"
    except ImportError:
        dashboard = None
    # a member whose worker dies is retried once, then reported (KilledWorker); one task
    # at a time on a worker, so that only the member that was running counts as suspect
    with dask.config.set({**WORKER_CONFIG, "distributed.scheduler.allowed-failures": 1,
                          "distributed.scheduler.worker-saturation": 1.0}):
        return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                            env=dict(WORKER_ENV), dashboard_address=dashboard)


def sweep(spec_or_path, workers: int | None = None, client=None, *, output=None,
          resume: bool = False, overrides: Mapping | None = None, scheduler: str | None = None,
          progress: bool = False, log=None):
    """Run a sweep and return its summary.

    Parameters
    ----------
    spec_or_path : str, path-like, mapping or SweepSpec
        A sweep file (format in ``docs/sweeps.md``), a mapping of the same
        shape (relative paths against the current folder), or a
        :class:`~vesselnet.sweep.spec.SweepSpec`.
    workers : int, optional
        Worker processes of the local cluster; default one per core.
    client : distributed.Client, optional
        Use this cluster instead of starting one (it is not closed).
    output : str or path-like, optional
        Output folder ``DIR``: ``summary.csv``, ``sweep.json``,
        ``journal.jsonl`` and, with ``save: full``, ``members/<member>/``.
        ``None``: nothing is written (not allowed with ``save: full``).
    resume : bool
        Keep the members already in ``DIR`` and run the others.
    overrides : mapping, optional
        Overrides of every member, after the sweep file's ``set:``.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``).
    progress : bool
        Show a progress bar over the members (tqdm, stderr).
    log : callable, optional
        Called with one-line messages (cluster, warnings); default none.

    Returns
    -------
    pandas.DataFrame
        One row per member done, in member order: ``member``, one column per
        parameter key, ``status`` (``ok``/``failed``), ``error``, one column
        per metric, ``wall_time`` [s].

    Raises
    ------
    ConfigError
        If the sweep file or the base network is invalid, or ``DIR`` holds
        another sweep.
    KeyboardInterrupt
        After the summary of the members done has been written.
    """
    say = log or (lambda msg: None)
    spec = spec_or_path if isinstance(spec_or_path, SweepSpec) else load_spec(
        spec_or_path, overrides=overrides)
    if isinstance(spec_or_path, SweepSpec) and overrides:
        raise TypeError("overrides cannot be added to a loaded SweepSpec")
    if sum(x is not None for x in (workers, client, scheduler)) > 1:
        raise ValueError("give at most one of workers, client and scheduler")
    if workers is not None and int(workers) < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    if spec.save == "full" and output is None:
        raise ValueError("save: full needs an output folder")
    spec_json = spec.to_json()
    count = len(spec.members)
    out = None if output is None else Path(output)
    done: dict[int, dict] = {}
    info = {"format": FORMAT, "version": 1, "spec": spec_json, "seed": spec.seed,
            "versions": _versions(), "started": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    if out is not None:
        if resume and not (out / SWEEP_JSON).exists() and (out / JOURNAL).exists():
            _check_resume(out, spec_json)  # raises: rows without the sweep they belong to
        if resume and (out / SWEEP_JSON).exists():
            _check_resume(out, spec_json)
            done = {m: r for m, r in read_journal(out).items() if 0 <= m < count}
        elif resume:
            say(f"nothing to resume in {out}: starting the sweep")
        elif (out / JOURNAL).exists() or (out / SUMMARY).exists():
            raise ConfigError([Problem("", f"{out} already holds a sweep",
                                       "--resume to continue it, or another output folder",
                                       str(out))])
        out.mkdir(parents=True, exist_ok=True)
        _write_json(out / SWEEP_JSON, info)
    todo = [m for m in range(count) if m not in done]
    if done:
        say(f"resuming: {len(done)} of {count} members done, {len(todo)} to run")
    start = time.perf_counter()
    journal = None if out is None else open(out / JOURNAL, "a", encoding="utf-8")
    own_client = own_cluster = None
    futures = {}
    status = "complete"
    try:
        if todo:
            if client is None:
                from distributed import Client

                if scheduler is not None:
                    client = own_client = Client(scheduler)
                else:
                    n = int(workers) if workers is not None else (os.cpu_count() or 1)
                    t0 = time.perf_counter()
                    own_cluster = _local_cluster(n)
                    client = own_client = Client(own_cluster)
                    info["cluster_start"] = time.perf_counter() - t0
            info["workers"] = len(client.scheduler_info().get("workers", {}))
            board = "bokeh" in sys.modules or own_cluster is None
            say(f"dask: {info['workers']} workers" +
                (f", dashboard {client.dashboard_link}" if board else ""))
            _run(spec, client, todo, done, journal, out, count, progress, say, info, futures)
            if "kernels" in info:
                compiled = {w: s["compiled"] for w, s in info["kernels"].items() if s["compiled"]}
                if len(compiled) > 1:
                    say(f"warning: {len(compiled)} workers compiled kernels instead of loading "
                        f"them from the cache: {compiled}")
    except KeyboardInterrupt:
        status = "interrupted"
        for f in futures:
            f.cancel()
        raise
    except BaseException:
        status = "failed"
        raise
    finally:
        if journal is not None:
            journal.close()
        frame = _frame(spec, done)
        if out is not None:
            _write_summary(out, frame)
            info.update(finished=time.strftime("%Y-%m-%dT%H:%M:%S%z"), status=status,
                        wall_time=time.perf_counter() - start, members=count, done=len(done),
                        ok=int(sum(r.get("status") == "ok" for r in done.values())))
            _write_json(out / SWEEP_JSON, info)
        if status == "interrupted":
            say(f"interrupted: {len(done)} of {count} members done; "
                + (f"summary in {out / SUMMARY}; run again with --resume to finish"
                   if out is not None else "nothing saved (no output folder)"))
        if own_client is not None:
            try:
                own_client.close()
            finally:
                if own_cluster is not None:
                    own_cluster.close()
    return frame


def _run(spec, client, todo, done, journal, out, count, progress, say, info, futures):
    from distributed import as_completed
    from distributed.client import FutureCancelledError
    from distributed.scheduler import KilledWorker

    from .member import kernel_cache_stats, run_member, warm_up

    net = str(spec.network)
    first = spec.member_overrides(todo[0])
    t0 = time.perf_counter()
    # one worker first (it fills a cold cache), then the others at once (they load from it)
    addrs = list(client.scheduler_info().get("workers", {})) or [None]
    for group in (addrs[:1], addrs[1:]):
        warm = [client.submit(warm_up, net, first, spec.metrics, pure=False,
                              workers=None if a is None else [a], allow_other_workers=False,
                              key=f"vesselnet-warm-up-{k}-{os.getpid()}-{time.time_ns()}")
                for k, a in enumerate(group)]
        client.gather(warm)
    cpu0 = _cpu_times(client)
    t1 = time.perf_counter()
    token = f"{os.getpid()}-{time.time_ns()}"
    runner = _RUNNER or run_member
    for m in todo:
        save_dir = (None if spec.save != "full" else
                    str((out / MEMBERS / member_name(m, count)).absolute()))
        f = client.submit(runner, m, net, spec.member_overrides(m), spec.metrics, save_dir,
                          pure=False, key=f"vesselnet-member-{m}-{token}")
        futures[f] = m
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=count, initial=len(done), unit="member", file=sys.stderr)
    try:
        for f in as_completed(list(futures)):
            m = futures[f]
            try:
                row = f.result()
            except KilledWorker as err:
                row = {"member": m, "status": "failed",
                       "error": f"the worker running this member died, and again on the "
                                f"retry ({type(err).__name__}: {err})",
                       "wall_time": math.nan}
            except FutureCancelledError as err:  # pragma: no cover - cluster shut down
                row = {"member": m, "status": "failed", "error": f"cancelled: {err}",
                       "wall_time": math.nan}
            except Exception as err:  # pragma: no cover - run_member catches the member's errors
                row = {"member": m, "status": "failed",
                       "error": f"{type(err).__name__}: {err}", "wall_time": math.nan}
            done[m] = row
            if journal is not None:
                journal.write(json.dumps(row, allow_nan=True) + "\n")
                journal.flush()
            if bar is not None:
                bar.update(1)
            f.release()
    finally:
        if bar is not None:
            bar.close()
        info["timing"] = {"warm_up": t1 - t0, "members": time.perf_counter() - t1}
    info["cpu"] = _cpu_account(cpu0, _cpu_times(client),
                               [done[m] for m in futures.values() if m in done])
    try:
        info["kernels"] = client.run(kernel_cache_stats)
    except Exception as err:  # pragma: no cover - informative only
        say(f"warning: kernel cache statistics not collected: {err}")


def _cpu_times(client):
    """CPU time [s] of this process and of each worker process (``None`` if not reachable)."""
    try:
        workers = client.run(time.process_time)
    except Exception:  # pragma: no cover - informative only
        workers = None
    return time.process_time(), workers


def _cpu_account(before, after, rows) -> dict:
    """Where the CPU went during the members phase [s]; unlike wall times, load changes it little.

    ``members``: the members' own threads (the sum of the rows' ``cpu_time``);
    ``workers``: the worker processes in all (the members and Dask's threads
    of the workers that lived through the phase); ``client``: this process (the
    client and, with a local cluster, its scheduler and nannies).
    """
    out = {"members": float(sum(r.get("cpu_time", 0.0) for r in rows
                                if isinstance(r.get("cpu_time"), float))),
           "client": after[0] - before[0], "workers": None}
    if before[1] is not None and after[1] is not None:
        out["workers"] = {w: after[1][w] - before[1][w] for w in after[1] if w in before[1]}
    return out
