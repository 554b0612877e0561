"""Saving and loading simulation results (format: ``docs/results-format.md``).

A saved result is a folder with two files:

``results.npz``
    numpy arrays (``numpy.savez_compressed``): ``times``; per vessel
    ``<vessel>/<quantity>`` for the quantities ``A, u, Q, p, w, A_gross,
    Q_gross`` with shape ``(len(times), cells)``; ``x/<vessel>`` (cell
    centres from the vessel's ``from`` node); ``node_state/<node>.<var>``;
    per probe ``probe/<vessel>@<position>/t`` and ``.../<quantity>``.
``results.json``
    What the arrays are: network name and units, run statistics, the
    vessels (cells, length, ...), quantities with their units, the key of
    every array, vesselnet version, and whether the run completed.

Values are in the network's unit system (``units`` in the JSON).  The JSON
lists the npz key of every array, so readers never have to parse keys.

>>> import tempfile, vesselnet
>>> net = vesselnet.load_network({"name": "tube", "units": "cgs", "blood": {"density": 1.0},
...     "vessels": [{"name": "a", "from": "in", "to": "out", "length": 1, "radius": 0.5,
...                  "wall": {"beta": 1e5}, "cells": 4}],
...     "nodes": {"in": {"type": "neumann"}, "out": {"type": "neumann"}},
...     "initial": {"velocity": 10.0}})
>>> res = vesselnet.simulate(net, t_end=1e-3)
>>> folder = tempfile.mkdtemp()
>>> sorted(p.name for p in save_result(res, folder))
['results.json', 'results.npz']
>>> saved = load_saved(folder)
>>> saved["meta"]["network"]["name"], saved["fields"]["a"]["Q"].shape
('tube', (2, 4))
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np

from .. import units as _units
from ..result import QUANTITIES

__all__ = ["save_result", "load_saved", "FORMAT", "FORMAT_VERSION", "NPZ", "JSON"]

#: Value of ``format`` in ``results.json``.
FORMAT = "vesselnet-results"
#: Version of the format; bumped on incompatible changes.
FORMAT_VERSION = 1
#: File names inside a results folder.
NPZ, JSON = "results.npz", "results.json"

_DESCRIPTIONS = {
    "A": "net section area (blood only)",
    "u": "mean blood velocity",
    "Q": "blood flow rate A u",
    "p": "pressure from the tube law",
    "w": "catheter velocity (0 outside catheterised vessels)",
    "A_gross": "gross vessel section area A + A_c",
    "Q_gross": "gross flow rate A u + A_c w",
}


def _escape(name: str) -> str:
    """A vessel or node name usable as one npz key component ('/' and '%' escaped)."""
    return name.replace("%", "%25").replace("/", "%2F")


def _jsonable(obj):
    """``obj`` with numpy scalars/arrays turned into plain JSON values (NaN/inf -> None)."""
    if isinstance(obj, dict):
        return {str(k): _jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _jsonable(obj.tolist())
    if isinstance(obj, (bool, np.bool_)):
        return bool(obj)
    if isinstance(obj, (int, np.integer)):
        return int(obj)
    if isinstance(obj, (float, np.floating)):
        f = float(obj)
        return f if math.isfinite(f) else None
    if obj is None or isinstance(obj, str):
        return obj
    return str(obj)


def save_result(result, directory, *, error: str | None = None) -> list[Path]:
    """Write ``result`` as ``results.npz`` and ``results.json`` into ``directory``.

    Parameters
    ----------
    result : vesselnet.Result
    directory : str or path-like
        Created if missing; existing ``results.*`` files are replaced.
    error : str, optional
        Message of the failure if ``result`` is the partial result of a
        failed run (``SimulationError.result``); recorded in the JSON.

    Returns
    -------
    list of pathlib.Path
        ``[results.npz, results.json]``.

    Raises
    ------
    ValueError
        If two arrays would get the same key (e.g. a vessel called ``x``
        next to a vessel called ``A``).
    """
    from .. import __version__

    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    net = result.network
    system = _units.unit_system(net.units)
    arrays: dict[str, np.ndarray] = {}

    def put(key, value):
        if key in arrays:
            raise ValueError(f"two arrays would be saved as {key!r}; rename the vessel or node")
        arrays[key] = np.asarray(value)

    put("times", np.asarray(result.times, dtype=float))
    vessels = []
    for v in net.vessels:
        name = _escape(v.name)
        fields = {}
        for q in QUANTITIES:
            key = f"{name}/{q}"
            put(key, result.field(v.name, q))
            fields[q] = key
        put(f"x/{name}", result.x(v.name))
        vessels.append({
            "name": v.name, "from": v.source, "to": v.target, "cells": v.cells,
            "length": v.length, "dx": v.dx, "radius": list(v.radius),
            "catheter_radius": None if v.catheter is None else v.catheter.radius,
            "x": f"x/{name}", "fields": fields,
        })
    node_state = {}
    for k, vals in result.node_state.items():
        key = f"node_state/{_escape(k)}"
        put(key, np.asarray(vals, dtype=float))
        node_state[k] = key
    probes = []
    for (vessel, pos) in result.probes:
        base = f"probe/{_escape(vessel)}@{pos!r}"
        t = None
        fields = {}
        for q in QUANTITIES:
            t, vals = result.probe(vessel, pos, q)
            put(f"{base}/{q}", vals)
            fields[q] = f"{base}/{q}"
        put(f"{base}/t", t)
        probes.append({"vessel": vessel, "position": float(pos), "t": f"{base}/t",
                       "fields": fields})
    t_end = net.run.get("t_end")
    meta: dict[str, Any] = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "vesselnet_version": __version__,
        "network": {"name": net.name, "description": net.description, "source": net.source,
                    "cells": net.cells, "vessel_count": len(net.vessels),
                    "nodes": {n.name: n.type for n in net.nodes.values()}},
        "units": net.units,
        "unit_labels": {q: system.label(q) for q in _units.QUANTITIES},
        "quantities": {q: {"dimension": dim, "unit": system.label(dim),
                           "description": _DESCRIPTIONS[q]} for q, dim in QUANTITIES.items()},
        "times": {"key": "times", "count": int(len(result.times)), "unit": system.label("time")},
        "complete": error is None,
        "error": error,
        "run": {"t_end": t_end, "save_at": list(net.run.get("save_at", []))},
        "stats": dict(result.stats),
        "vessels": vessels,
        "node_state": node_state,
        "probes": probes,
    }
    npz, js = out / NPZ, out / JSON
    tmp = out / (NPZ + ".tmp.npz")
    np.savez_compressed(tmp, **arrays)
    os.replace(tmp, npz)
    js.write_text(json.dumps(_jsonable(meta), indent=2) + "\n", encoding="utf-8")
    return [npz, js]


def load_saved(directory) -> dict:
    """Read a folder written by :func:`save_result`.

    Parameters
    ----------
    directory : str or path-like
        Folder holding ``results.npz`` and ``results.json``.

    Returns
    -------
    dict
        ``meta``: the JSON; ``times``: ndarray [time]; ``fields``:
        ``{vessel: {quantity: ndarray (times, cells)}}``; ``x``:
        ``{vessel: ndarray}`` [length]; ``node_state``: ``{"node.var": ndarray}``;
        ``probes``: ``{(vessel, position): {"t": ndarray, quantity: ndarray}}``.

    Raises
    ------
    FileNotFoundError
        If a file is missing.
    ValueError
        If the folder is not in this format (or a newer version of it).
    """
    folder = Path(directory)
    meta = json.loads((folder / JSON).read_text(encoding="utf-8"))
    if meta.get("format") != FORMAT:
        raise ValueError(f"{folder / JSON}: not a vesselnet results file "
                         f"(format {meta.get('format')!r})")
    if int(meta.get("format_version", 0)) > FORMAT_VERSION:
        raise ValueError(f"{folder / JSON}: format version {meta['format_version']} is newer "
                         f"than this vesselnet reads ({FORMAT_VERSION})")
    with np.load(folder / NPZ, allow_pickle=False) as data:
        out = {
            "meta": meta,
            "times": data[meta["times"]["key"]],
            "fields": {v["name"]: {q: data[k] for q, k in v["fields"].items()}
                       for v in meta["vessels"]},
            "x": {v["name"]: data[v["x"]] for v in meta["vessels"]},
            "node_state": {k: data[key] for k, key in meta["node_state"].items()},
            "probes": {(p["vessel"], p["position"]):
                       {"t": data[p["t"]], **{q: data[k] for q, k in p["fields"].items()}}
                       for p in meta["probes"]},
        }
    return out
