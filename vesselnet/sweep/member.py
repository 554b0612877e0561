"""One member of a sweep, as a worker runs it: load, simulate, reduce, report.

:func:`run_member` never raises for a problem of the member itself: an
invalid value (:class:`vesselnet.ConfigError`), a numerical failure
(:class:`vesselnet.SimulationError`) or any other exception becomes a row with
``status`` ``failed`` and the message, so the other members go on.

The member's run is the one ``vesselnet run NETWORK --set KEY=VALUE ...``
does with the same overrides, except that the metrics' points are added to
``run.probes`` (which records them every step, or every ``run.probe_interval``,
and changes nothing else of the run).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import replace
from pathlib import Path

__all__ = ["run_member", "member_network", "kernel_cache_stats", "warm_up"]


def _one_line(text: str) -> str:
    return " | ".join(part.strip() for part in str(text).splitlines() if part.strip())


def member_network(network_path, overrides, metrics):
    """The member's network: the base file with ``overrides``, the metrics' probes added."""
    from ..network import load_network

    net = load_network(network_path, overrides=overrides)
    probes = list(net.run.get("probes", []))
    have = {(p["vessel"], float(p["position"])) for p in probes}
    for m in metrics.values():
        point = (m.vessel, float(m.position))
        if point not in have:
            have.add(point)
            probes.append({"vessel": m.vessel, "position": float(m.position)})
    return replace(net, run={**net.run, "probes": probes})


def run_member(member: int, network_path, overrides: dict, metrics: dict,
               save_dir=None) -> dict:
    """Run one member and return its summary row.

    Parameters
    ----------
    member : int
        The member's number.
    network_path : str or path-like
        The base network file.
    overrides : dict
        All overrides of the member (common ones and its own).
    metrics : dict of str to Metric
    save_dir : path-like, optional
        With ``save: full``: the member's results folder (``results.npz``,
        ``results.json``, ``stream/``, as ``vesselnet run`` writes them).

    Returns
    -------
    dict
        ``member``, ``status`` (``ok`` / ``failed``), ``error`` (empty if ok),
        one value per metric (NaN if failed), ``wall_time`` and ``cpu_time``
        [s] (all of the member: wall time, and CPU time of the thread that
        ran it), and, as far as they were reached, ``load_time`` (reading
        and validating the network), ``simulate_time`` and
        ``simulate_cpu_time`` [s] (the run, compiling or loading the kernels
        included; wall time, and CPU time of the member's thread: on a busy
        machine the wall time is larger).  The CPU times are those of the
        member's own thread, not of the process, whose other threads (Dask's
        event loop) work meanwhile.
    """
    from ..errors import ConfigError, SimulationError
    from ..simulation import simulate
    from .metrics import evaluate

    start, cpu_start = time.perf_counter(), time.thread_time()
    row = {"member": int(member), "status": "ok", "error": ""}
    values = {name: math.nan for name in metrics}
    result = None
    try:
        net = member_network(network_path, overrides, metrics)
        loaded = time.perf_counter()
        row["load_time"] = loaded - start
        out = None if save_dir is None else Path(save_dir)
        cpu = time.thread_time()
        try:
            result = simulate(net, output=None if out is None else out / "stream")
            row["simulate_time"] = time.perf_counter() - loaded
            row["simulate_cpu_time"] = time.thread_time() - cpu
        except SimulationError as err:
            if out is not None and err.result is not None:
                from ..io.results import save_result

                save_result(err.result, out, error=str(err))
            raise
        if out is not None:
            from ..io.results import save_result

            save_result(result, out)
        for name, metric in metrics.items():
            values[name] = evaluate(result, metric)
    except ConfigError as err:
        row.update(status="failed", error=_one_line(err))
    except SimulationError as err:
        row.update(status="failed", error="simulation failed: " + _one_line(err))
    except Exception as err:  # a member's failure must not stop the sweep
        row.update(status="failed", error=f"{type(err).__name__}: {_one_line(err)}")
    row.update(values)
    row["wall_time"] = time.perf_counter() - start
    row["cpu_time"] = time.thread_time() - cpu_start
    return row


def _dispatchers():
    """The numba dispatchers of the loaded vesselnet modules."""
    try:
        from numba.core.dispatcher import Dispatcher
    except ImportError:  # pragma: no cover
        return []
    seen = {}
    for name, mod in list(sys.modules.items()):
        if mod is None or not (name == "vesselnet" or name.startswith("vesselnet.")):
            continue
        for value in list(vars(mod).values()):
            if isinstance(value, Dispatcher):
                seen[id(value)] = value
    return list(seen.values())


def kernel_cache_stats() -> dict:
    """This process's kernels: how many were loaded from numba's disk cache, how many compiled.

    Returns
    -------
    dict
        ``loaded`` (cache hits), ``compiled`` (cache misses: compiled in
        this process and written to the cache), ``cache_dirs`` (where the
        cache files are).
    """
    hits = misses = 0
    dirs = set()
    for d in _dispatchers():
        st = d.stats
        h, m = sum(st.cache_hits.values()), sum(st.cache_misses.values())
        hits += h
        misses += m
        if (h or m) and st.cache_path:
            dirs.add(str(st.cache_path))
    return {"loaded": hits, "compiled": misses, "cache_dirs": sorted(dirs)}


def warm_up(network_path, overrides: dict, metrics: dict) -> dict:
    """Compile (or load) the kernels a member needs with a run of a single step.

    Run once before the members, so that a cold numba cache is filled by one
    worker and the others load from it instead of each compiling.
    """
    try:
        from ..simulation import simulate

        net = member_network(network_path, overrides, metrics)
        t_end = net.run.get("t_end") or 1.0
        tiny = 1e-12 * float(t_end)
        simulate(replace(net, run={**net.run, "save_at": [], "until_periodic": None,
                                   "t_end": tiny}), t_end=tiny)
    except Exception:  # the member itself will report it
        pass
    return kernel_cache_stats()
