"""The sweep file: reading, strict validation, and the members it defines.

A sweep file (format in ``docs/sweeps.md``)::

    network: ../networks/paper/suction-w5000.yaml   # relative to this file
    set: {vessels.proximal.cells: 40}               # overrides of every member
    parameters:                                     # override key -> values
      vessels.proximal.catheter.radius: [0.05, 0.1]
      vessels.proximal.catheter.velocity: {range: [-7000, -1000], samples: 4}
    design: grid          # grid | zip | random | lhs | sobol | table
    samples: 64           # random, lhs, sobol
    seed: 1               # random, lhs, sobol (default 0)
    table: members.csv    # design: table
    metrics:
      min_p: {vessel: distal, position: 0.5, quantity: p, reduce: min}
    save: metrics         # metrics | full

:func:`load_spec` checks all of it -- unknown and missing keys, values, that
every parameter key addresses something in the network, the metrics' vessels
and positions -- and reports every problem together as ``file:line: path:
problem; what is allowed`` (:class:`vesselnet.ConfigError`).  The members are
a pure function of the file (and the seed), so the same file gives the same
members and values.
"""

from __future__ import annotations

import csv
import itertools
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import ConfigError, Problem
from ..io.checker import _BAD, _Checker, _hint, _kind_name
from ..io.overrides import apply_overrides, resolve_key
from ..io.strict_yaml import format_path, load_located
from ..params import Param
from .metrics import Metric, OVER, REDUCERS

__all__ = ["SweepSpec", "load_spec", "DESIGNS", "SAVE"]

DESIGNS = ("grid", "zip", "random", "lhs", "sobol", "table")
#: designs whose members are drawn from ranges
SAMPLED = ("random", "lhs", "sobol")
SAVE = ("metrics", "full")
SWEEP_FILE = "<sweep mapping>"

_TOP = ("network", "description", "set", "parameters", "design", "samples", "seed", "table",
        "metrics", "save")
_RANGE_KEYS = ("range", "samples", "scale")
_SCALES = ("linear", "log")
_METRIC_KEYS = ("vessel", "position", "quantity", "reduce", "over")
_SAMPLES = Param("integer", "number of members", minimum=1)
_SEED = Param("integer", "seed of the random generator", default=0, minimum=0)
_DESIGN = Param("choice", "design", default="grid", choices=DESIGNS)
_SAVE = Param("choice", "what is saved per member", default="metrics", choices=SAVE)
_VALUES = ("a list of values, or {range: [low, high], samples: n, scale: linear or log} "
           "(samples only for grid and zip)")
_DESCRIBE = {
    "network": "the base network file, relative to the sweep file",
    "parameters": "a mapping of override keys to " + _VALUES,
    "metrics": "a mapping of names to {vessel, position, quantity, reduce, over}",
    "table": "a CSV file with one row per member, columns = override keys",
    "vessel": "a vessel name", "position": "a number [length]",
    "reduce": "one of " + ", ".join(REDUCERS),
}


@dataclass
class SweepSpec:
    """A validated sweep.

    Attributes
    ----------
    network : pathlib.Path
        The base network file (absolute).
    keys : list of str
        The parameter keys (columns of the summary), in file order.
    members : list of dict
        Per member: key -> value (Python scalars or data), in member order.
    overrides : dict
        Overrides applied to every member before its own (``set:`` and ``--set``).
    metrics : dict of str to Metric
    design, seed, samples, save, description :
        As given (defaults filled in).
    spec : dict
        The resolved sweep as written to ``sweep.json``.
    """

    network: Path
    keys: list
    members: list
    overrides: dict
    metrics: dict
    design: str = "grid"
    seed: int = 0
    samples: int | None = None
    save: str = "metrics"
    description: str = ""
    file: str | None = None
    table: Path | None = None
    parameters: dict = field(default_factory=dict)

    def member_overrides(self, member: int) -> dict:
        """All overrides of ``member``: the common ones, then the member's own."""
        return {**self.overrides, **self.members[member]}

    def to_json(self) -> dict:
        """The resolved sweep (plain data): what ``sweep.json`` holds under ``spec``."""
        return {
            "file": self.file, "network": str(self.network), "description": self.description,
            "set": _plain(self.overrides),
            "parameters": {k: v.to_json() if isinstance(v, Range) else _plain(v)
                           for k, v in self.parameters.items()},
            "design": self.design, "samples": self.samples, "seed": self.seed,
            "table": None if self.table is None else str(self.table),
            "metrics": {k: m.to_json() for k, m in self.metrics.items()},
            "save": self.save, "keys": list(self.keys),
            "members": [_plain(m) for m in self.members],
        }


def _plain(obj):
    if isinstance(obj, Mapping):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.generic):
        return obj.item()
    return obj


def load_spec(source, *, overrides: Mapping | None = None, base_dir=None) -> SweepSpec:
    """Read and validate a sweep.

    Parameters
    ----------
    source : str, path-like or mapping
        A sweep file, or a mapping of the same shape.
    overrides : mapping, optional
        Overrides of every member, applied after the file's ``set:`` (the
        command line's ``--set``).
    base_dir : path-like, optional
        Folder ``network`` and ``table`` are relative to; default the sweep
        file's folder (the current folder for a mapping).

    Returns
    -------
    SweepSpec

    Raises
    ------
    ConfigError
        Listing every problem of the sweep file (and of the base network,
        which is validated with the common overrides).
    """
    problems: list = []
    if isinstance(source, Mapping):
        file, shown, raw, lines = None, SWEEP_FILE, source, {}
        folder = Path(base_dir) if base_dir is not None else Path.cwd()
    else:
        file = shown = os.fspath(source)
        try:
            text = Path(file).read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as exc:
            reason = getattr(exc, "strerror", None) or str(exc)
            raise ConfigError([Problem("", f"cannot read the sweep file: {reason}",
                                       "a readable UTF-8 YAML file", file)]) from None
        raw, lines = load_located(text, file, problems=problems)
        folder = Path(base_dir) if base_dir is not None else Path(file).absolute().parent
    ck = _Checker(shown, lines, folder, problems)
    doc = ck.mapping(raw, (), _TOP, ("network",), describe=_DESCRIBE,
                     what="a sweep: a mapping with the keys " + ", ".join(_TOP))
    if doc is None:
        raise ConfigError(problems)
    design = ck.param(doc, "design", (), _DESIGN)
    save = ck.param(doc, "save", (), _SAVE)
    seed = ck.param(doc, "seed", (), _SEED)
    description = ck.text(doc, "description", (), "", nonempty=False)
    network = ck.text(doc, "network", ())
    net_path = None
    if isinstance(network, str):
        net_path = (folder / network).absolute()
        if not net_path.is_file():
            ck.add(("network",), f"no network file {str(net_path)!r}",
                   _DESCRIBE["network"])
            net_path = None
    common = {}
    if doc.get("set") is not None:
        m = ck.mapping(doc["set"], ("set",), tuple(doc["set"]) if isinstance(doc["set"], Mapping)
                       else (), what="a mapping of override keys to values")
        common = {str(k): v for k, v in (m or {}).items()}
    common.update(overrides or {})

    # the base network with the common overrides, for keys and metrics
    base_raw = base_net = None
    if net_path is not None:
        from ..io.document import read_document
        from ..network import load_network

        try:
            base_raw = read_document(net_path)
            base_raw, _ = apply_overrides(base_raw, common)
            base_net = load_network(net_path, overrides=common)
        except ConfigError as err:
            problems.extend(err.problems)
            base_raw = base_raw if isinstance(base_raw, Mapping) else None

    samples = None
    if design in SAMPLED:
        if doc.get("samples") is None:
            ck.add(("samples",), f"design {design!r} needs the number of members",
                   "samples: " + _SAMPLES.allowed())
        else:
            samples = ck.param(doc, "samples", (), _SAMPLES)
    elif doc.get("samples") is not None and design is not _BAD:
        ck.add(("samples",), f"samples is for the designs {', '.join(SAMPLED)}, not {design!r}",
               "give the values of each parameter (a list or {range, samples})")
    table = None
    if design == "table":
        if doc.get("parameters") is not None:
            ck.add(("parameters",), "design 'table' takes its parameters from the table",
                   "either design: table with table: FILE, or parameters")
        if doc.get("table") is None:
            ck.add(("table",), "design 'table' needs a table file", _DESCRIBE["table"])
        else:
            t = ck.text(doc, "table", ())
            table = (folder / t).absolute() if isinstance(t, str) else None
        keys, members = _table(table, ck, base_raw) if table is not None else ([], [])
        params: dict = {}
    else:
        if doc.get("table") is not None:
            ck.add(("table",), "table is for design 'table'", "design: table")
        params = {}
        keys, members = [], []
        value = doc.get("parameters")
        if value is None:
            ck.add(("parameters",), "missing required key 'parameters'",
                   _DESCRIBE["parameters"])
        elif not isinstance(value, Mapping) or not value:
            ck.add(("parameters",), f"must be a non-empty mapping, got {_kind_name(value)}",
                   _DESCRIBE["parameters"])
        else:
            for key, spec in value.items():
                path = ("parameters", key)
                if not _check_key(ck, key, path, base_raw):
                    continue
                vals = _values(ck, spec, path, design)
                if vals is not _BAD:
                    params[str(key)] = vals
            keys = list(params)
            if design is not _BAD and samples is not _BAD and len(params) == len(value):
                members = _design(ck, design, params, samples, seed)
    metrics = _metrics(ck, doc.get("metrics"), base_net)
    if problems:
        problems.sort(key=lambda p: (p.file != shown, p.line is None, p.line or 0))
        raise ConfigError(problems)
    return SweepSpec(network=net_path, keys=keys, members=members, overrides=common,
                     metrics=metrics, design=design, seed=seed, samples=samples, save=save,
                     description=description, file=file, table=table,
                     parameters=params)


def _check_key(ck, key, path, base_raw) -> bool:
    if not isinstance(key, str) or not key or any(not p for p in key.split(".")):
        ck.add(path, f"a parameter key must be a dotted name, got {_kind_name(key)}",
               "e.g. vessels.proximal.catheter.radius")
        return False
    if base_raw is None:
        return True
    try:
        resolve_key(base_raw, key)
    except ConfigError as err:
        for p in err.problems:
            ck.add(path, f"{p.path}: {p.message}", p.allowed)
        return False
    return True


@dataclass(frozen=True)
class Range:
    """``{range: [low, high], samples: n, scale: linear | log}`` of a parameter."""

    low: float
    high: float
    samples: int | None = None
    scale: str = "linear"
    integer: bool = False

    def at(self, u):
        """Values at the unit coordinates ``u`` in [0, 1]."""
        u = np.asarray(u, dtype=float)
        if self.scale == "log":
            return np.exp(np.log(self.low) + u * (np.log(self.high) - np.log(self.low)))
        return self.low + u * (self.high - self.low)

    def grid(self) -> list:
        """``samples`` values from ``low`` to ``high`` (both included)."""
        n = self.samples
        vals = self.at(np.linspace(0.0, 1.0, n)) if n > 1 else np.array([self.low])
        if n > 1:  # the ends exactly, not through round-off
            vals[0], vals[-1] = self.low, self.high
        if self.integer and np.all(vals == np.round(vals)):
            return [int(v) for v in vals]
        return [float(v) for v in vals]

    def to_json(self) -> dict:
        return {"range": [self.low, self.high], "samples": self.samples, "scale": self.scale}


def _values(ck, spec, path, design):
    """A parameter's values: a list, or a :class:`Range`."""
    if isinstance(spec, (list, tuple)):
        if design in SAMPLED:
            ck.add(path, f"design {design!r} draws values from a range, not a list",
                   "{range: [low, high]}")
            return _BAD
        if not spec:
            ck.add(path, "needs at least one value", _VALUES)
            return _BAD
        return list(spec)
    if not isinstance(spec, Mapping):
        ck.add(path, f"must be a list of values or a range, got {_kind_name(spec)}",
               _VALUES + "; a value for every member goes into set:")
        return _BAD
    m = ck.mapping(spec, path, _RANGE_KEYS, ("range",),
                   describe={"range": "[low, high], two numbers"})
    if m is None or m.get("range") is None:
        return _BAD
    bounds = m["range"]
    num = Param("number", "bound")
    if (not isinstance(bounds, (list, tuple)) or len(bounds) != 2
            or any(num.check(b) is not None for b in bounds)):
        ck.add(path + ("range",), f"must be two numbers [low, high], got {bounds!r}",
               "[low, high]")
        return _BAD
    low, high = (float(b) for b in bounds)
    ok = True
    if not high > low:
        ck.add(path + ("range",), f"high {high:g} must be greater than low {low:g}",
               "[low, high] with low < high")
        ok = False
    scale = ck.param(m, "scale", path, Param("choice", "scale", default="linear",
                                             choices=_SCALES))
    if scale == "log" and low <= 0:
        ck.add(path + ("scale",), f"a log scale needs low > 0, got {low:g}",
               "scale: linear, or a range of positive numbers")
        ok = False
    n = None
    if design in SAMPLED:
        if m.get("samples") is not None:
            ck.add(path + ("samples",), f"design {design!r} draws the members' values: the "
                   "number of members is the top-level samples",
                   "{range: [low, high]} without samples")
            ok = False
    elif design is not _BAD:
        if m.get("samples") is None:
            ck.add(path + ("samples",), f"design {design!r} needs the number of values of "
                   "a range", "samples: an integer >= 1")
            ok = False
        else:
            n = ck.param(m, "samples", path, _SAMPLES)
            ok = ok and n is not _BAD
    if not ok or scale is _BAD:
        return _BAD
    integer = all(isinstance(b, int) and not isinstance(b, bool) for b in bounds)
    r = Range(low, high, n, scale, integer)
    return r.grid() if design in ("grid", "zip") else r


def _design(ck, design, params, samples, seed) -> list:
    keys = list(params)
    if design == "grid":
        return [dict(zip(keys, combo)) for combo in itertools.product(*params.values())]
    if design == "zip":
        sizes = {k: len(v) for k, v in params.items()}
        if len(set(sizes.values())) > 1:
            listing = ", ".join(f"{k}: {n}" for k, n in sizes.items())
            ck.add(("parameters",), f"design 'zip' needs the same number of values for every "
                   f"parameter, got {listing}", "lists (or ranges' samples) of equal length")
            return []
        return [dict(zip(keys, combo)) for combo in zip(*params.values())]
    d = len(keys)
    u = _unit_samples(design, d, samples, seed)
    cols = [params[k].at(u[:, j]) for j, k in enumerate(keys)]
    return [{k: float(cols[j][i]) for j, k in enumerate(keys)} for i in range(samples)]


def _unit_samples(design, d, n, seed) -> np.ndarray:
    """``(n, d)`` points in the unit cube for the sampled designs."""
    if design == "random":
        return np.random.default_rng(seed).random((n, d))
    from scipy.stats import qmc

    cls = qmc.Sobol if design == "sobol" else qmc.LatinHypercube
    try:
        engine = cls(d, rng=seed)
    except TypeError:  # scipy < 1.15
        engine = cls(d, seed=seed)
    return engine.random(n)


def _table(path, ck, base_raw):
    """Keys and members of a table file: a CSV header of keys, one row per member."""
    shown = os.fspath(path)
    try:
        with open(path, newline="", encoding="utf-8") as fh:
            rows = list(csv.reader(fh))
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        ck.add(("table",), f"cannot read the table {shown!r}: {reason}", _DESCRIBE["table"])
        return [], []
    rows = [(i + 1, r) for i, r in enumerate(rows) if r and any(c.strip() for c in r)]
    if not rows:
        ck.add(("table",), f"the table {shown!r} is empty", _DESCRIBE["table"])
        return [], []
    (_, header), body = rows[0], rows[1:]
    keys = [h.strip() for h in header]
    bad = False
    for col, key in enumerate(keys):
        if not key:
            ck.problems.append(Problem(f"column {col + 1}", "empty column name",
                                       "an override key", shown, 1))
            bad = True
        elif not _check_key(_Located(ck, shown, 1), key, (key,), base_raw):
            bad = True
    if len(set(keys)) != len(keys):
        dup = sorted({k for k in keys if keys.count(k) > 1})
        ck.problems.append(Problem("", f"columns given twice: {', '.join(dup)}",
                                   "each key once", shown, 1))
        bad = True
    if not body:
        ck.problems.append(Problem("", "the table has no members (rows below the header)",
                                   "one row per member", shown, 1))
    members = []
    for line, row in body:
        if len(row) != len(keys):
            ck.problems.append(Problem(f"row {line}", f"{len(row)} values for {len(keys)} "
                                       "columns", "one value per column", shown, line))
            bad = True
            continue
        member = {}
        for key, cell in zip(keys, row):
            if not cell.strip():
                ck.problems.append(Problem(key, "empty value", "a value (YAML, e.g. 0.1)",
                                           shown, line))
                bad = True
                continue
            probs: list = []
            value, _ = load_located(cell, shown, problems=probs)
            if probs:
                ck.problems.extend(probs)
                bad = True
            member[key] = value
        members.append(member)
    return (keys, members) if not bad else (keys, [])


class _Located:
    """A checker stand-in that locates problems at one line of another file."""

    def __init__(self, ck, file, line):
        self.ck, self.file, self.line = ck, file, line

    def add(self, path, message, allowed=""):
        self.ck.problems.append(Problem(format_path(path), message, allowed, self.file, self.line))


def _metrics(ck, value, net) -> dict:
    path = ("metrics",)
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        ck.add(path, f"must be a mapping, got {_kind_name(value)}", _DESCRIBE["metrics"])
        return {}
    from ..result import QUANTITIES

    out = {}
    for name, spec in value.items():
        p = path + (name,)
        reserved = {"member", "status", "error", "wall_time"}
        if not isinstance(name, str) or name in reserved:
            ck.add(p, f"a metric name must be a string other than "
                   f"{', '.join(sorted(reserved))}, got {name!r}", "a name such as min_p")
            continue
        m = ck.mapping(spec, p, _METRIC_KEYS, ("vessel", "position", "reduce"),
                       describe=_DESCRIBE, what="{vessel, position, quantity, reduce, over}")
        if m is None:
            continue
        vessel = ck.text(m, "vessel", p)
        position = ck.param(m, "position", p, Param("number", "position", unit="length",
                                                    minimum=0))
        quantity = ck.param(m, "quantity", p, Param("choice", "quantity", default="p",
                                                    choices=tuple(QUANTITIES)))
        reduce = ck.param(m, "reduce", p, Param("choice", "reduction",
                                                choices=tuple(REDUCERS)))
        over = m.get("over", "all")
        if over is None:
            over = "all"
        if isinstance(over, (list, tuple)):
            num = Param("number", "time", unit="time", minimum=0)
            if (len(over) != 2 or any(num.check(t) is not None for t in over)
                    or not over[1] > over[0]):
                ck.add(p + ("over",), f"a time window must be [t0, t1] with 0 <= t0 < t1, "
                       f"got {over!r}", "all, last_cycle or [t0, t1] [time]")
                over = _BAD
            else:
                over = [float(t) for t in over]
        elif over not in OVER:
            ck.add(p + ("over",), f"{over!r} is not allowed{_hint(over, OVER)}",
                   "all, last_cycle or [t0, t1] [time]")
            over = _BAD
        if net is not None and isinstance(vessel, str):
            names = [v.name for v in net.vessels]
            if vessel not in names:
                ck.add(p + ("vessel",), f"no vessel is called {vessel!r}{_hint(vessel, names)}",
                       "a vessel name: " + ", ".join(names[:12]))
                vessel = _BAD
            elif position is not _BAD and not position <= net.vessel(vessel).length:
                ck.add(p + ("position",), f"position {position:g} is outside vessel {vessel!r}",
                       f"a number within [0, {net.vessel(vessel).length:g}] [length]")
                position = _BAD
        if over == "last_cycle" and net is not None and not net.run.get("period"):
            ck.add(p + ("over",), "last_cycle needs the period of a cycle (run.period)",
                   "run.period in the network (or set: {run.period: T}), or over: all")
            over = _BAD
        if _BAD in (vessel, position, quantity, reduce, over):
            continue
        out[name] = Metric(vessel, float(position), quantity, reduce,
                           over if isinstance(over, str) else tuple(over))
    return out
