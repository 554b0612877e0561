r"""Running a network: the time loop, save times, probes, periodic runs, streaming and failures.

:func:`simulate` runs the ``run:`` section of a network (see
:mod:`vesselnet.io.document` for its keys):

* **Save times.**  Time 0, ``save_at`` and the end time are saved; steps are
  clipped to hit every save time exactly.
* **Probes** (``probes: [{vessel, position}]``) record ``(A, u, w)`` at the
  two cell centres around each position -- every step, or with
  ``probe_interval: dt`` at ``t = 0, dt, 2 dt, ...``.  Steps are *not*
  clipped for probes: a sample at ``m dt`` is the linear interpolation in
  time between the states of the two steps around it (exactly the step's
  state if a step ends at ``m dt``).  :meth:`Result.probe` interpolates
  linearly in space between the two cell centres.
* **Aspiration.**  The drawn flow ``Q_c`` of every catheter tip with a
  suction device is sampled like the probes (:mod:`vesselnet.aspiration`,
  :meth:`Result.aspiration`); ``stats["aspirated_volume"]`` holds the volumes.
* **Cycles.**  ``cycles: n`` with ``period: T`` sets ``t_end = n T``.  With
  ``until_periodic: {tolerance: eps, quantity: p, min_cycles: 2}`` the ends of
  the cycles ``k T`` are hit exactly and, after each cycle ``k >= 2``, the
  difference to the cycle before is

  .. math::

      d_k = \max_{m} \frac{\max_i |x^m_k(\tau_i) - x^m_{k-1}(\tau_i)|}
                          {\max_i x^m_k(\tau_i) - \min_i x^m_k(\tau_i)}

  where ``m`` runs over the probes of ``run.probes`` -- or, if there are
  none, over the mid-points of all vessels (sampled like probes, not saved)
  -- ``x^m_k`` is ``quantity`` at probe ``m`` in cycle ``k``, ``tau_i = t_i -
  (k - 1) T`` are the phases of cycle ``k``'s probe samples (every step or
  every ``probe_interval``; the last sample of a cycle also opens the next),
  and ``x^m_{k-1}(tau)`` is the previous cycle interpolated linearly at those
  phases (held constant beyond its first and last sample).  A probe whose
  quantity is constant over the cycle counts 0 if it did not change and
  infinity otherwise.  The run stops at ``k T`` after the first cycle
  ``k >= min_cycles`` with ``d_k < tolerance``; that state is saved.
  ``Result.stats`` gets ``cycles`` (completed cycles, whenever a ``period``
  is given), ``converged`` and ``periodicity`` (``[d_2, d_3, ...]``).
* **Streaming.**  ``simulate(..., output=DIR)`` appends every snapshot and
  probe sample to files in ``DIR`` as it goes
  (:class:`vesselnet.io.results.StreamWriter`, format in
  ``docs/results-format.md``) and returns a :class:`Result` whose states are
  memory-mapped from there, so the memory of a run is proportional to its
  cells, not to its saved times or probe samples.
* **Last cycle.**  ``run.save: {last_cycle: N}`` saves the phases ``(k - 1) T + j
  T / N`` (``j = 0 .. N``) of every cycle ``k`` and keeps the last complete
  cycle (and the running one after it, if the run ends inside a cycle):
  when cycle ``k`` ends the snapshots before ``(k - 1) T`` are dropped.
  They are held in memory and handed to the store (memory or stream) when
  the run ends.
* **Checkpoints.**  ``run.checkpoint_interval`` (or ``checkpoint_interval=``)
  writes the full state to a checkpoint file (:mod:`vesselnet.checkpoint`)
  after the first step reaching every multiple of it; ``resume=`` continues
  from one, bit for bit.
* **Interrupts.**  With ``handle_signals=True``, SIGINT and SIGTERM stop the
  run after the current step (:mod:`vesselnet.interrupts`): a checkpoint, the
  results so far and :class:`~vesselnet.errors.RunInterrupted`.
* **Memory.**  A run whose estimated memory exceeds the available memory is
  refused before anything is allocated (:mod:`vesselnet.estimate`).
"""

from __future__ import annotations

import math
import time as _time
from pathlib import Path
from typing import Iterable

import numpy as np

from .aspiration import AspirationSampler
from .sampling import Sampler
from .errors import ConfigError, Problem, SimulationError
from .layout import Layout
from .methods import METHODS, method_key
from .network import Network
from .result import Result, _neighbours, derive
from .scheme import CentralScheme, HancockScheme, MUSCLScheme

__all__ = ["simulate", "make_scheme"]

SCHEMES = {(1, None): CentralScheme, (2, "heun"): MUSCLScheme, (2, "hancock"): HancockScheme}

#: Times closer than this fraction of ``t_end`` are the same target (a save time
#: and a cycle end, say): no step of round-off length between them.
_SAME_TIME = 1e-9


def make_scheme(layout: Layout, solver: dict):
    """The scheme of the method ``(solver['order'], solver['stepping'])`` on ``layout``."""
    order = int(solver.get("order", 1))
    try:
        key = method_key(solver)
        cls = SCHEMES[key]
    except KeyError:
        raise ConfigError([Problem("solver.order", f"order {order} is not available",
                                   "one of " + ", ".join(sorted({str(k[0]) for k in SCHEMES})))]
                          ) from None
    cfl = solver.get("cfl") or METHODS[key].default_cfl
    relaxation = solver.get("relaxation") or "global"
    if order == 1:
        return cls(layout, cfl=cfl, relaxation=relaxation)
    return cls(layout, cfl=cfl, limiter=solver.get("limiter", "minmod"), relaxation=relaxation)


def _save_times(t_end: float, save_at: Iterable[float]) -> np.ndarray:
    times = sorted({0.0, float(t_end), *(float(t) for t in save_at if 0.0 <= t <= t_end)})
    return np.array(times)


def _targets(t_end: float, save_times: np.ndarray, period: float | None):
    """The times steps are clipped to: ``[(time, is_save_time, cycle or 0)]`` after 0.

    Cycle ends ``k period`` within ``_SAME_TIME t_end`` of a save time (or of
    ``t_end``) take that time.
    """
    tol = _SAME_TIME * t_end
    out = {float(t): [True, 0] for t in save_times[1:]}
    if period:
        k = 1
        while k * period <= t_end + tol:
            tc = k * period
            near = [t for t in out if abs(t - tc) <= tol]
            if near:
                out[near[0]][1] = k
            else:
                out[tc] = [False, k]
            k += 1
    return [(t, *out[t]) for t in sorted(out)]


def simulate(network: Network, t_end: float | None = None, save_at=None, *,
             output=None, progress: bool = False, checkpoint=None,
             checkpoint_interval: float | None = None, resume=None,
             handle_signals: bool = False, check_memory: bool = True) -> Result:
    """Run ``network`` from its initial state.

    Parameters
    ----------
    network : Network
        From :func:`vesselnet.load_network`.
    t_end : float, optional
        End time [time]; overrides ``run.t_end`` (or ``run.cycles * run.period``).
        With ``run.until_periodic`` it is the latest end.
    save_at : sequence of float, optional
        Times at which to save the state [time]; overrides ``run.save_at``
        (and ``run.save``).  Time 0 and the end time are always saved; steps
        are clipped to hit every save time exactly.
    output : str or path-like, optional
        Stream folder: every snapshot and probe sample is appended to files
        in it while the run goes on, and the returned result reads them
        lazily (memory-mapped).  The folder is created if needed; stream
        files in it are replaced.  ``None`` (default): keep everything in
        memory.
    progress : bool
        Show progress on stderr if the run takes longer than a second: a
        bar on a terminal, plain periodic lines otherwise
        (:mod:`vesselnet.progress`).
    checkpoint : str or path-like, optional
        Checkpoint file (:mod:`vesselnet.checkpoint`); default
        ``output/checkpoint.npz`` when checkpoints are on.
    checkpoint_interval : float, optional
        Simulated time between checkpoints [time]; overrides
        ``run.checkpoint_interval``.
    resume : str or path-like, optional
        A checkpoint file of an earlier run of the same network with the same
        arguments: continue from it (a stream in ``output`` is cut back to
        the checkpoint and appended to).  The result equals that of a run
        that was never interrupted, bit for bit.
    handle_signals : bool
        Catch SIGINT and SIGTERM: finish the step, write a checkpoint (if
        they are on), keep what was computed and raise
        :class:`~vesselnet.errors.RunInterrupted` with the partial result
        (``vesselnet run`` does this).
    check_memory : bool
        Refuse a run whose estimated memory exceeds the available memory,
        before anything is allocated (:func:`vesselnet.estimate.check_memory`).

    Returns
    -------
    Result
        See the module docstring for ``stats`` of periodic runs;
        ``stats["arguments"]`` holds the end time and save times used.

    Raises
    ------
    ConfigError
        If there is no valid end time, checkpoints have no file, or the run
        does not fit into memory.
    SimulationError
        On a numerical failure; its ``result`` holds what was saved up to the
        last good time (that state included).
    RunInterrupted
        With ``handle_signals``, on SIGINT or SIGTERM; its ``result`` holds
        what was saved and the state reached.
    """
    from .checkpoint import read_checkpoint, write_checkpoint
    from .errors import RunInterrupted
    from .estimate import check_memory as _check_memory
    from .interrupts import catch_signals
    from .progress import make_progress

    run = network.run
    arguments = {"t_end": t_end, "save_at": None if save_at is None else
                 [float(t) for t in save_at], "checkpoint_interval": checkpoint_interval}
    t_end = run.get("t_end") if t_end is None else t_end
    if t_end is None or not t_end > 0:
        raise ConfigError([Problem("run.t_end", f"no valid end time ({t_end!r})",
                                   "a number > 0 in run.t_end (or run.cycles with run.period) "
                                   "or simulate(t_end=...)")])
    t_end = float(t_end)
    period = run.get("period")
    last_cycle = None
    if save_at is None and run.get("save") is not None:
        last_cycle = int(run["save"]["last_cycle"])
        save_at = _cycle_times(t_end, float(period), last_cycle)
    save_at = [float(t) for t in (run.get("save_at", []) if save_at is None else save_at)]
    periodic = run.get("until_periodic")
    if periodic is not None and not period:
        raise ConfigError([Problem("run.until_periodic", "until_periodic needs the period of "
                                   "a cycle", "run.period: a number > 0 [time]")])
    save_times = _save_times(t_end, save_at)
    targets = _targets(t_end, save_times, period if (periodic or last_cycle) else None)
    interval = run.get("checkpoint_interval") if checkpoint_interval is None \
        else checkpoint_interval
    if interval is not None and not interval > 0:
        raise ConfigError([Problem("run.checkpoint_interval", f"must be > 0, got {interval!r}",
                                   "a number > 0 [time]")])
    if checkpoint is None and interval is not None:
        if output is None:
            raise ConfigError([Problem("run.checkpoint_interval", "checkpoints need a file",
                                       "simulate(..., output=DIR) (the checkpoint is "
                                       "DIR/checkpoint.npz) or simulate(..., checkpoint=PATH)")])
        checkpoint = Path(output) / "checkpoint.npz"
    if check_memory:
        _check_memory(network, t_end, len(save_times), streamed=output is not None,
                      last_cycle=last_cycle)

    layout = Layout(network)
    scheme = make_scheme(layout, network.solver)
    U = layout.initial_state()
    scheme.check(U, 0.0)
    scheme.initialise(U)

    probes = [(pr["vessel"], float(pr["position"])) for pr in run.get("probes", [])]
    interval_p = run.get("probe_interval")
    node_keys = [f"{name}.{k}" for b in layout.batches for k in b.condition.state
                 for name in b.condition.names]
    suction = AspirationSampler(layout, interval_p)  # Q_c of the tips with a suction device
    ck_meta = ck = None
    if resume is not None:
        ck_meta, ck = read_checkpoint(resume)
        _check_resumable(ck_meta, network, layout, node_keys, t_end, save_times, resume,
                         streamed=output is not None)
    store = (_MemoryStore(node_keys, probes) if output is None else
             _StreamStore(Path(output), network, layout, node_keys, probes,
                          aspiration=suction.names,
                          resume=None if ck_meta is None else ck_meta["stream"]))
    if last_cycle is not None:
        store = _LastCycleStore(store, float(period), _SAME_TIME * t_end)
    samplers = []
    if suction.names:
        store.aspiration_names = suction.names
        suction.sinks.append(store.aspiration)
        samplers.append(suction)
    user = None
    if probes:
        user = _Sampler(network, layout, probes, interval_p)
        user.sinks.append(store.probe)
        samplers.append(user)
    monitor = None
    if periodic is not None:
        if user is not None:
            mon_sampler = user
        else:
            mids = [(v.name, 0.5 * v.length) for v in network.vessels]
            mon_sampler = _Sampler(network, layout, mids, interval_p)
            samplers.append(mon_sampler)
        monitor = _Periodicity(mon_sampler, layout, periodic["quantity"], float(period))
        mon_sampler.sinks.append(monitor.add)

    def save(t_save):
        values = [float(v[i]) for b in layout.batches for v in b.condition.state.values()
                  for i in range(len(b.condition.names))]
        store.snapshot(float(t_save), U, values)

    steps, lam_max, t = 0, 0.0, 0.0
    completed, converged = 0, False
    first_step = 0.0
    first_target = 0
    wall_before = 0.0
    next_ck = interval if interval is not None else math.inf
    if ck is None:
        save(0.0)
        for smp in samplers:
            smp.start(U)
    else:
        U[...] = ck["U"]
        for b, batch in enumerate(layout.batches):
            for k, v in batch.condition.state.items():
                v[...] = ck[f"node/{b}/{k}"]
        for k, smp in enumerate(samplers):
            smp.restore(ck, f"sampler/{k}/")
        if monitor is not None:
            monitor.restore(ck, "monitor/")
        store.restore(ck)
        t, steps, lam_max = float(ck_meta["t"]), int(ck_meta["steps"]), ck_meta["lambda_max"]
        completed, converged = int(ck_meta["cycles"]), bool(ck_meta["converged"])
        first_step, wall_before = ck_meta["first_step_time"], ck_meta["wall_time"]
        first_target = int(ck_meta["target"])
        if interval is not None:
            next_ck = (math.floor(t / interval) + 1) * interval

    start = _time.perf_counter()

    def stats(stop_t):
        wall = wall_before + _time.perf_counter() - start
        out = {"steps": steps, "cells": layout.size, "wall_time": wall,
               "cell_updates_per_second": steps * layout.size / wall if wall > 0 else 0.0,
               "first_step_time": first_step, "t_end": stop_t, "lambda_max": lam_max}
        if period:
            out["cycles"] = (completed if periodic is not None
                             else int(math.floor(stop_t / period * (1 + _SAME_TIME))))
        if monitor is not None:
            out["converged"] = converged
            out["periodicity"] = list(monitor.defects)
        if suction.names:
            out["aspirated_volume"] = suction.volumes()
        out["arguments"] = arguments  # as given (None: from the run section), for --from
        return out

    def write_ck(target_index):
        arrays = {"U": U}
        for b, batch in enumerate(layout.batches):
            for k, v in batch.condition.state.items():
                arrays[f"node/{b}/{k}"] = v
        for k, smp in enumerate(samplers):
            arrays.update(smp.capture(f"sampler/{k}/"))
        if monitor is not None:
            arrays.update(monitor.capture("monitor/"))
        arrays.update(store.capture())
        meta = {"network": _identity(network, layout, node_keys), "t": t, "steps": steps,
                "target": target_index, "lambda_max": lam_max, "cycles": completed,
                "converged": converged, "first_step_time": first_step,
                "wall_time": wall_before + _time.perf_counter() - start,
                "t_end": t_end, "save_times": save_times, "stream": store.stream_rows()}
        write_checkpoint(checkpoint, meta, arrays)

    bar = make_progress(t_end, t, network) if progress else None
    ti = first_target
    # the handlers stay while what was computed is saved: a second signal is ignored
    with catch_signals(handle_signals) as interrupt:
        try:
            for ti in range(first_target, len(targets)):
                target, is_save, cycle = targets[ti]
                while t < target:
                    remaining = target - t
                    t0 = t
                    dt, lam = scheme.step(U, t, remaining)
                    steps += 1
                    if steps == 1:  # with the kernels' compilation or loading in a fresh process
                        first_step = _time.perf_counter() - start
                    lam_max = max(lam_max, lam)
                    t = target if dt >= remaining else t + dt
                    for smp in samplers:
                        smp.step(t0, t, U)
                    if bar is not None:
                        bar.update(t, steps)
                    if t >= next_ck:
                        write_ck(ti)
                        next_ck = (math.floor(t / interval) + 1) * interval
                    if interrupt.signal is not None:
                        raise _Stop(interrupt.signal)
                if is_save:
                    save(target)
                if cycle:
                    completed = cycle
                    store.end_cycle(cycle)
                    if monitor is not None:
                        d = monitor.end_cycle(target)
                        if (d is not None and d < periodic["tolerance"]
                                and cycle >= periodic["min_cycles"]):
                            converged = True
                            if not is_save:
                                save(target)
                            break
        except _Stop as stop:
            # a consistent state between two steps: a checkpoint to resume from, then what was
            # computed, the state reached included
            if checkpoint is not None:
                write_ck(ti)
            if t > store.last_time:
                save(t)
            message = f"interrupted by {stop.name} at t = {t:.9g}"
            result = store.result(network, layout, stats(t), error=message)
            raise RunInterrupted(message, signal=stop.signum, time=t, result=result) from None
        except SimulationError as err:
            # keep what was computed: the saved snapshots plus the last good state,
            # which the scheme leaves untouched when a step fails
            if t > store.last_time:
                save(t)
            err = suction.explain(err)  # a vessel emptied by a suction tip
            err.result = store.result(network, layout, stats(t), error=str(err))
            raise err
        except BaseException:
            store.abandon()  # an unexpected exception or an interrupt: close the stream files
            raise
        finally:
            if bar is not None:
                bar.close()
    result = store.result(network, layout, stats(t))
    if checkpoint is not None and Path(checkpoint).exists():
        Path(checkpoint).unlink()  # the run is complete: nothing to resume
    return result


class _Stop(Exception):
    """Internal: a caught signal ends the time loop between two steps."""

    def __init__(self, signum):
        import signal as _signal

        self.signum = int(signum)
        self.name = _signal.Signals(signum).name


def _cycle_times(t_end: float, period: float, n: int) -> list[float]:
    """``save: {last_cycle: n}``: the times ``(c + j / n) period`` up to ``t_end``."""
    cycles = int(math.floor(t_end / period * (1 + _SAME_TIME))) + 1
    return [(c + j / n) * period for c in range(cycles) for j in range(1, n + 1)
            if (c + j / n) * period <= t_end * (1 + _SAME_TIME)]


def _identity(network, layout, node_keys) -> dict:
    return {"name": network.name, "cells": layout.size,
            "vessels": [[v.name, v.cells] for v in network.vessels], "node_state": node_keys}


def _check_resumable(meta, network, layout, node_keys, t_end, save_times, path, streamed):
    """A checkpoint fits this network and these arguments, or a ConfigError says why."""
    problems = []
    if (meta["stream"] is not None) != streamed:
        problems.append("it was written by a run " + ("streamed to disk (give output=)"
                                                      if meta["stream"] is not None
                                                      else "kept in memory (no output=)"))
    mine = _identity(network, layout, node_keys)
    if meta["network"] != mine:
        problems.append(f"it was written for network {meta['network']['name']!r} with "
                        f"{meta['network']['cells']} cells, this is {mine['name']!r} with "
                        f"{mine['cells']} cells (or the vessels or node state differ)")
    if meta["t_end"] != t_end or list(meta["save_times"]) != list(save_times):
        problems.append(f"it was written for t_end {meta['t_end']:g} and "
                        f"{len(meta['save_times'])} save times, this run has t_end {t_end:g} "
                        f"and {len(save_times)}")
    if problems:
        raise ConfigError([Problem("resume", f"cannot resume from {path}: {msg}",
                                   "the checkpoint of a run of the same network with the same "
                                   "end and save times") for msg in problems])


class _Sampler(Sampler):
    """Samples ``(A, u, w)`` at the two cells around positions, every step or every ``interval``.

    Each sample ``(t, values)``, ``values`` of shape ``(3, P, 2)``, is passed to
    every callable in :attr:`sinks`.
    """

    def __init__(self, network: Network, layout: Layout, positions, interval=None):
        super().__init__(interval)
        self.keys, cells, weights = [], [], []
        for name, position in positions:
            v = network.vessel(name)
            i0, i1, wt = _neighbours(v, position)
            off = layout.block(v.name).start
            self.keys.append((v.name, float(position)))
            cells.append([off + i0, off + i1])
            weights.append(wt)
        self.cells = np.array(cells, dtype=int).reshape(-1, 2)
        self.weights = np.array(weights, dtype=float)

    def sample(self, U):
        return U[:, self.cells]


def _at_positions(quantity, values, params, weights):
    x = derive(quantity, values[:, 0], values[:, 1], values[:, 2], *params)
    return (1.0 - weights) * x[..., 0] + weights * x[..., 1]


class _Periodicity:
    """Cycle-to-cycle difference ``d_k`` of a quantity at sampled positions (module docstring)."""

    def __init__(self, sampler: _Sampler, layout: Layout, quantity: str, period: float):
        self.quantity = quantity
        self.period = period
        self.weights = sampler.weights
        c = sampler.cells
        self.params = [arr[c] for arr in (layout.A0, layout.beta, layout.A_c, layout.p_ext)]
        self.t: list[float] = []
        self.raw: list[np.ndarray] = []     # samples not yet reduced to the quantity
        self.x: list[np.ndarray] = []       # reduced blocks, (samples, positions)
        self.prev = None        # (phases, x) of the last complete cycle
        self.defects: list[float] = []

    #: samples reduced at once (memory per sample: one value per position)
    BLOCK = 256

    def _reduce(self):
        if self.raw:
            self.x.append(_at_positions(self.quantity, np.array(self.raw), self.params,
                                        self.weights))
            self.raw = []

    def add(self, t, values):
        self.t.append(t)
        self.raw.append(values)
        if len(self.raw) >= self.BLOCK:
            self._reduce()

    def capture(self, prefix) -> dict:
        """Arrays of the running and the last cycle for a checkpoint (nothing reduced anew)."""
        P = self.weights.shape[0]
        out = {prefix + "t": np.array(self.t, dtype=float),
               prefix + "raw": (np.array(self.raw) if self.raw else np.zeros((0, 3, P, 2))),
               prefix + "x": (np.concatenate(self.x) if self.x else np.zeros((0, P))),
               prefix + "defects": np.array(self.defects, dtype=float)}
        if self.prev is not None:
            out[prefix + "prev_phase"], out[prefix + "prev_x"] = self.prev
        return out

    def restore(self, arrays, prefix) -> None:
        self.t = [float(t) for t in arrays[prefix + "t"]]
        self.raw = list(arrays[prefix + "raw"])
        x = arrays[prefix + "x"]
        self.x = [x] if len(x) else []
        self.defects = [float(d) for d in arrays[prefix + "defects"]]
        self.prev = ((arrays[prefix + "prev_phase"], arrays[prefix + "prev_x"])
                     if prefix + "prev_phase" in arrays else None)

    def end_cycle(self, t_end_cycle: float):
        """Close the cycle ending at ``t_end_cycle``; its ``d_k`` (``None`` for the first)."""
        self._reduce()
        t = np.array(self.t)
        x = np.concatenate(self.x)
        phase = t - (t_end_cycle - self.period)
        d = None
        if self.prev is not None:
            ph0, x0 = self.prev
            worst = 0.0
            for m in range(x.shape[1]):
                diff = float(np.max(np.abs(x[:, m] - np.interp(phase, ph0, x0[:, m]))))
                span = float(np.max(x[:, m]) - np.min(x[:, m]))
                worst = max(worst, diff / span if span > 0 else (0.0 if diff == 0 else np.inf))
            d = worst
            self.defects.append(d)
        self.prev = (phase, x)
        # the last sample closes this cycle and opens the next
        self.t, self.x = self.t[-1:], [x[-1:]]
        return d


class _MemoryStore:
    """Snapshots and probe samples kept in memory."""

    def __init__(self, node_keys, probes):
        self.node_keys = node_keys
        self.probe_keys = probes
        self.t: list[float] = []
        self.U: list[np.ndarray] = []
        self.node: list[list[float]] = []
        self.pt: list[float] = []
        self.pv: list[np.ndarray] = []
        self.at: list[float] = []
        self.av: list[np.ndarray] = []
        self.aspiration_names: list[str] = []

    @property
    def last_time(self) -> float:
        return self.t[-1]

    def aspiration(self, t, values):
        self.at.append(t)
        self.av.append(values)

    def snapshot(self, t, U, node_values):
        self.t.append(t)
        self.U.append(U.copy())
        self.node.append(node_values)

    def probe(self, t, values):
        self.pt.append(t)
        self.pv.append(values)

    def abandon(self):
        pass

    def end_cycle(self, cycle):
        pass

    def stream_rows(self):
        return None

    def capture(self) -> dict:
        """The snapshots and probe samples so far, for a checkpoint."""
        K, P = len(self.node_keys), len(self.probe_keys)
        return {"store/t": np.array(self.t, dtype=float),
                "store/U": np.array(self.U) if self.U else np.zeros((0, 3, 0)),
                "store/node": np.array(self.node, dtype=float).reshape(len(self.t), K),
                "store/pt": np.array(self.pt, dtype=float),
                "store/pv": np.array(self.pv) if self.pv else np.zeros((0, 3, P, 2)),
                "store/at": np.array(self.at, dtype=float),
                "store/av": (np.array(self.av) if self.av
                             else np.zeros((0, len(self.aspiration_names))))}

    def restore(self, arrays) -> None:
        self.t = [float(t) for t in arrays["store/t"]]
        self.U = list(arrays["store/U"])
        self.node = [list(row) for row in arrays["store/node"]]
        self.pt = [float(t) for t in arrays["store/pt"]]
        self.pv = list(arrays["store/pv"])
        self.at = [float(t) for t in arrays["store/at"]]
        self.av = list(arrays["store/av"])

    def result(self, network, layout, stats, error=None):
        node = np.array(self.node, dtype=float).reshape(len(self.t), len(self.node_keys))
        probes = {}
        if self.probe_keys:
            t = np.array(self.pt)
            vals = np.array(self.pv)  # (samples, 3, probes, 2)
            probes = {key: (t, {q: vals[:, k, j, :] for k, q in enumerate("Auw")})
                      for j, key in enumerate(self.probe_keys)}
        aspirations = {}
        if self.av:
            t, vals = np.array(self.at), np.array(self.av)
            aspirations = {name: (t, vals[:, j]) for j, name in enumerate(self.aspiration_names)}
        return Result(network=network, layout=layout, times=np.array(self.t),
                      states=np.array(self.U), stats=stats,
                      node_state={k: node[:, i] for i, k in enumerate(self.node_keys)},
                      probes=probes, aspirations=aspirations)


class _StreamStore:
    """Snapshots and probe samples appended to a stream folder."""

    def __init__(self, directory: Path, network, layout, node_keys, probes, aspiration=(),
                 resume=None):
        from .io.results import StreamWriter

        rows = []
        for name, pos in probes:
            i0, i1, wt = _neighbours(network.vessel(name), pos)
            off = layout.block(name).start
            rows.append((name, pos, off + i0, off + i1, wt))
        self.directory = directory
        self.node_keys = node_keys
        self.writer = StreamWriter(directory, network, layout, node_keys, rows,
                                   aspiration=aspiration, resume=resume)
        self._last = None
        if resume is not None and resume["times"]:
            self._last = float(np.load(directory / "times.npy", mmap_mode="r")[-1])
        self._open = True

    @property
    def last_time(self) -> float:
        return self._last

    def snapshot(self, t, U, node_values):
        self.writer.snapshot(t, U, node_values)
        self._last = t

    def probe(self, t, values):
        self.writer.probe(t, values)

    def aspiration(self, t, values):
        self.writer.aspiration(t, values)

    def abandon(self):
        if self._open:
            self._open = False
            self.writer.close(error="the run did not finish")

    def end_cycle(self, cycle):
        pass

    def stream_rows(self) -> dict:
        """Rows of every stream file, written out (the checkpoint's resume point)."""
        self.writer.flush()
        return self.writer.rows()

    def capture(self) -> dict:
        return {}

    def restore(self, arrays) -> None:
        pass

    def result(self, network, layout, stats, error=None):
        self._open = False
        self.writer.close(stats, error)
        return Result.from_stream(network, self.directory, layout)


class _LastCycleStore:
    """``save: last_cycle``: snapshots held in memory, those before the last complete cycle dropped.

    When cycle ``c`` completes (at ``c T``), the snapshots before ``(c - 1) T``
    are dropped; the others -- the last complete cycle and the running one --
    go to the wrapped store when the run ends (or fails, or is interrupted).
    Probe samples pass straight through.
    """

    def __init__(self, store, period: float, tol: float):
        self.store = store
        self.period = period
        self.tol = tol
        self.t: list[float] = []
        self.U: list[np.ndarray] = []
        self.node: list[list[float]] = []

    @property
    def last_time(self) -> float:
        return self.t[-1] if self.t else self.store.last_time

    def snapshot(self, t, U, node_values):
        self.t.append(t)
        self.U.append(U.copy())
        self.node.append(list(node_values))

    def probe(self, t, values):
        self.store.probe(t, values)

    def aspiration(self, t, values):
        self.store.aspiration(t, values)

    @property
    def aspiration_names(self) -> list[str]:
        return self.store.aspiration_names

    @aspiration_names.setter
    def aspiration_names(self, names) -> None:
        self.store.aspiration_names = names

    def end_cycle(self, cycle):
        start = (cycle - 1) * self.period - self.tol
        keep = next((i for i, t in enumerate(self.t) if t >= start), len(self.t))
        del self.t[:keep], self.U[:keep], self.node[:keep]

    def _flush(self):
        for t, U, node in zip(self.t, self.U, self.node):
            self.store.snapshot(t, U, node)
        self.t, self.U, self.node = [], [], []

    def abandon(self):
        self._flush()
        self.store.abandon()

    def stream_rows(self):
        return self.store.stream_rows()

    def capture(self) -> dict:
        K = len(self.store.node_keys)
        return {**self.store.capture(), "cycle/t": np.array(self.t, dtype=float),
                "cycle/U": np.array(self.U) if self.U else np.zeros((0, 3, 0)),
                "cycle/node": np.array(self.node, dtype=float).reshape(len(self.t), K)}

    def restore(self, arrays) -> None:
        self.store.restore(arrays)
        self.t = [float(t) for t in arrays["cycle/t"]]
        self.U = list(arrays["cycle/U"])
        self.node = [list(row) for row in arrays["cycle/node"]]

    def result(self, network, layout, stats, error=None):
        self._flush()
        return self.store.result(network, layout, stats, error)
