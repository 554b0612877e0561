"""Running a network: the time loop, save times, probes and failure handling."""

from __future__ import annotations

import time as _time
from typing import Iterable

import numpy as np

from .errors import ConfigError, Problem, SimulationError
from .layout import Layout
from .network import Network
from .result import Result, _neighbours
from .scheme import CentralScheme, MUSCLScheme

__all__ = ["simulate", "make_scheme"]

SCHEMES = {1: CentralScheme, 2: MUSCLScheme}


def make_scheme(layout: Layout, solver: dict):
    """The scheme for ``solver['order']`` on ``layout``."""
    order = int(solver.get("order", 1))
    try:
        cls = SCHEMES[order]
    except KeyError:
        raise ConfigError([Problem("solver.order", f"order {order} is not available",
                                   "one of " + ", ".join(map(str, SCHEMES)))]) from None
    if order == 1:
        return cls(layout, cfl=solver.get("cfl", 0.9))
    return cls(layout, cfl=solver.get("cfl", 0.5), limiter=solver.get("limiter", "minmod"))


def _save_times(t_end: float, save_at: Iterable[float]) -> np.ndarray:
    times = sorted({0.0, float(t_end), *(float(t) for t in save_at if 0.0 <= t <= t_end)})
    return np.array(times)


def simulate(network: Network, t_end: float | None = None, save_at=None, *,
             progress: bool = False) -> Result:
    """Run ``network`` from its initial state.

    Parameters
    ----------
    network : Network
        From :func:`vesselnet.load_network`.
    t_end : float, optional
        End time [time]; overrides ``run.t_end``.
    save_at : sequence of float, optional
        Times at which to save the state [time]; overrides ``run.save_at``.
        Time 0 and ``t_end`` are always saved; steps are clipped to hit every
        save time exactly.
    progress : bool
        Show a progress bar if the run takes longer than a second.

    Returns
    -------
    Result

    Raises
    ------
    SimulationError
        On a numerical failure; its ``result`` holds what was saved up to the
        last good time (that state included).
    """
    t_end = network.run.get("t_end") if t_end is None else t_end
    if t_end is None or not t_end > 0:
        raise ConfigError([Problem("run.t_end", f"no valid end time ({t_end!r})",
                                   "a number > 0 in run.t_end or simulate(t_end=...)")])
    save_at = network.run.get("save_at", []) if save_at is None else save_at
    times = _save_times(t_end, save_at)

    layout = Layout(network)
    scheme = make_scheme(layout, network.solver)
    U = layout.initial_state()
    scheme.check(U, 0.0)
    scheme.initialise(U)

    probes = _Probes(network, layout)
    saved_t, saved_U = [], []
    node_state = {f"{name}.{k}": [] for b in layout.batches for k in b.condition.state
                  for name in b.condition.names}

    def save(t_save):
        saved_t.append(float(t_save))
        saved_U.append(U.copy())
        for b in layout.batches:
            for k, v in b.condition.state.items():
                for i, name in enumerate(b.condition.names):
                    node_state[f"{name}.{k}"].append(float(v[i]))

    save(0.0)
    probes.record(0.0, U)

    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=float(t_end), delay=1.0, unit="s(sim)", leave=False,
                   bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} [{elapsed}<{remaining}]")
    steps, lam_max, t = 0, 0.0, 0.0
    start = _time.perf_counter()

    def result(stop_t):
        wall = _time.perf_counter() - start
        return Result(network=network, layout=layout, times=np.array(saved_t),
                      states=np.array(saved_U), node_state={k: np.array(v) for k, v in node_state.items()},
                      probes=probes.result(),
                      stats={"steps": steps, "cells": layout.size, "wall_time": wall,
                             "cell_updates_per_second": steps * layout.size / wall if wall > 0 else 0.0,
                             "t_end": stop_t, "lambda_max": lam_max})

    try:
        for target in times[1:]:
            while t < target:
                remaining = target - t
                dt, lam = scheme.step(U, t, remaining)
                steps += 1
                lam_max = max(lam_max, lam)
                t = target if dt >= remaining else t + dt
                probes.record(t, U)
                if bar is not None:
                    bar.update(dt)
            save(target)
    except SimulationError as err:
        # keep what was computed: the saved snapshots plus the last good state,
        # which the scheme leaves untouched when a step fails
        if t > saved_t[-1]:
            save(t)
        err.result = result(t)
        raise
    finally:
        if bar is not None:
            bar.close()
    return result(float(t_end))


class _Probes:
    """Records ``(A, u, w)`` at the two cells around each probe position every step."""

    def __init__(self, network: Network, layout: Layout):
        self.keys, cells = [], []
        for pr in network.run.get("probes", []):
            v = network.vessel(pr["vessel"])
            i0, i1, _ = _neighbours(v, pr["position"])
            off = layout.block(v.name).start
            self.keys.append((v.name, float(pr["position"])))
            cells.append([off + i0, off + i1])
        self.cells = np.array(cells, dtype=int).reshape(-1, 2)
        self.t: list[float] = []
        self.values: list[np.ndarray] = []

    def record(self, t, U):
        if self.keys:
            self.t.append(t)
            self.values.append(U[:, self.cells])

    def result(self):
        if not self.keys:
            return {}
        t = np.array(self.t)
        vals = np.array(self.values)  # (steps, 3, probes, 2)
        return {key: (t, {q: vals[:, k, j, :] for k, q in enumerate("Auw")})
                for j, key in enumerate(self.keys)}
