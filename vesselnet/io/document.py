"""Loading and validating a network description.

:func:`load_document` reads a network description -- a YAML file or a Python
mapping of the same shape -- checks *everything* and either returns a
:class:`Document` with validated, normalised data (defaults filled in) or
raises one :class:`~vesselnet.errors.ConfigError` listing every problem, each
located as ``file:line: path: problem; what is allowed``.

The format (``[unit]`` in the network's unit system; optional keys show their
default)::

    name: insertion                 # required
    description: ""
    units: cgs                      # required: cgs | si
    blood: {density: 1.06, viscosity: 0.0}      # density required, > 0
    initial: {pressure: 0.0, velocity: 0.0}     # default initial state
    vessels:                        # required, at least one
      - name: proximal              # unique
        from: inlet                 # node names
        to: tip
        length: 10.0                # > 0 [length]
        radius: 0.5                 # > 0, or {proximal: r0, distal: r1}
        wall: {young_modulus: 3.0e6, thickness: 0.05}   # or {beta: ...}
        cells: 200                  # integer >= 1
        catheter: {radius: 0.2, velocity: 0.0}   # optional; radius < vessel radius
        initial: {pressure: 0.0}    # optional, per key; defaults from `initial`
        reference_pressure: 0.0     # pressure at which `radius` is given
        friction: {profile: 9.0}    # optional; velocity profile order > -2, or none
    nodes:                          # required: name -> {type, parameters}
      inlet: {type: neumann}
      tip: {type: catheter-tip, position: [10.0, 0.0]}   # position: optional [x, y] [length]
    solver: {order: 1, cfl: 0.9, limiter: minmod}
    friction: {profile: 9.0}        # where viscosity > 0: vessels without friction: (or none)
    run: {t_end: 0.1, save_at: [0.05, 0.1], probes: [{vessel: proximal, position: 5.0}]}
    catheters: []                   # catheters along vessel paths (vesselnet.io.catheters)
    # periodic runs (all optional): record probes every 1 ms instead of every step, run at
    # most 10 cycles of 1.1 s (t_end = 11) and stop after the first cycle that differs
    # from the one before by less than 1e-3 (see vesselnet.simulation)
    #   run: {probe_interval: 1.0e-3, cycles: 10, period: 1.1,
    #         until_periodic: {tolerance: 1.0e-3, quantity: p, min_cycles: 2}}
    # long runs (both optional): a checkpoint every 0.5 [time] (vesselnet run --resume), and
    # instead of save_at 200 snapshots per cycle of which only the last cycle is kept
    #   run: {checkpoint_interval: 0.5, save: {last_cycle: 200}}   # or save: last_cycle (100)

The normalised :attr:`Document.data` has every key above: ``radius`` is
``{"proximal": r, "distal": r}``, ``wall`` holds the keys given (floats),
``catheter`` is ``None`` when absent, ``friction`` is ``None`` when absent and
the blood inviscid, or ``none`` (else the network's ``friction``), every vessel has a
full ``initial`` mapping, ``run`` has every key (``t_end`` filled in as
``cycles * period`` when only those are given; ``probe_interval``, ``cycles``,
``period``, ``until_periodic``, ``checkpoint_interval`` and ``save`` ``None`` when
absent; ``until_periodic`` with its defaults filled in; ``save`` as
``{"last_cycle": N}``), and each node is ``{"type": str, "params": dict}``
(plus ``"position": (x, y)`` if given) with all declared parameters of its type (``signal``
parameters parsed into
:class:`vesselnet.signals.Signal` objects).  A ``catheters:`` entry is expanded
(:func:`vesselnet.io.catheters.expand`): its path vessels get ``catheter``,
its tip vessel is replaced by two parts and a ``catheter-tip`` node is added,
and ``catheters`` then lists the fields of each
:class:`~vesselnet.io.catheters.CatheterPath`.  An optional key given as
``null``/``None`` counts as absent.

>>> doc = load_document({
...     "name": "one tube", "units": "cgs", "blood": {"density": 1.06},
...     "vessels": [{"name": "a", "from": "in", "to": "out", "length": 10,
...                  "radius": 0.5, "wall": {"beta": 2e5}, "cells": 50}],
...     "nodes": {"in": {"type": "neumann"}, "out": {"type": "neumann"}}})
>>> doc.data["vessels"][0]["radius"], doc.data["solver"]
({'proximal': 0.5, 'distal': 0.5}, {'order': 1, 'cfl': 0.9, 'limiter': 'minmod', 'stepping': None, 'relaxation': 'global'})
>>> network_ends(doc.data)["out"]
[EndInfo(vessel='a', orientation=-1, catheter=False)]
>>> load_document({"name": "x", "unit": "cgs"})  # doctest: +ELLIPSIS
Traceback (most recent call last):
    ...
vesselnet.errors.ConfigError: 5 problems in the network description:
  <mapping>: unit: unknown key 'unit' (did you mean 'units'?); allowed keys: name, ...
  <mapping>: units: missing required key 'units'; one of 'cgs', 'si'
  ...
"""

from __future__ import annotations

import difflib
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ConfigError, Problem
from ..methods import DEFAULT_STEPPING, method_key, method_of
from ..params import REQUIRED, Param
from .overrides import apply_overrides, drop_lines, locate
from .strict_yaml import format_path, load_located, parse_path

__all__ = ["Document", "load_document", "read_document", "network_ends", "MAPPING_FILE"]

#: How the "file" of a Python-mapping description appears in problems.
MAPPING_FILE = "<mapping>"

_BAD: Any = object()  # marker: the value was invalid (a problem has been recorded)


@dataclass(frozen=True, eq=False)
class Document:
    """A validated network description.

    Attributes
    ----------
    data : dict
        Validated, normalised description (see the module docstring).
    file : str or None
        The file it was read from; ``None`` for a Python mapping.
    base_dir : pathlib.Path
        Folder that relative paths in the description (signal tables) are
        resolved against: the file's folder, or the current directory for
        a mapping.
    lines : dict
        Path tuple -> 1-based line of every key and list item (empty for a
        mapping; without the overridden values); use :meth:`line`.
    raw : mapping or None
        The description as read, with the overrides applied, before validation
        and defaults (what :mod:`vesselnet.io.provenance` writes into a results
        folder).
    overrides : dict
        The overrides applied (dotted key -> value), empty if none.
    """

    data: dict
    file: str | None
    base_dir: Path
    lines: dict = field(default_factory=dict, repr=False)
    raw: Any = field(default=None, repr=False)
    overrides: dict = field(default_factory=dict, repr=False)

    def line(self, path) -> int | None:
        """Line of ``path`` (a tuple or a string such as ``'vessels[1].radius'``).

        Falls back to the nearest parent with a known line; ``None`` if none
        (always for a mapping).

        >>> Document({}, "net.yaml", Path("."), {("vessels",): 3,
        ...                                       ("vessels", 1): 9}).line("vessels[1].radius")
        9
        """
        return _nearest_line(self.lines, parse_path(path) if isinstance(path, str) else path)


def _nearest_line(lines, path) -> int | None:
    path = tuple(path)
    for k in range(len(path), -1, -1):
        line = lines.get(path[:k])
        if line is not None:
            return line
    return None


# --------------------------------------------------------------------------- schema

def _num(doc, unit="", default=REQUIRED, **bounds) -> Param:
    return Param("number", doc, unit=unit, default=default, **bounds)


_POSITIVE = {"minimum": 0, "exclusive_minimum": True}

_TOP_KEYS = ("name", "description", "units", "blood", "vessels", "nodes", "initial", "solver",
             "run", "catheters", "friction", "plugins")
_TOP_REQUIRED = ("name", "units", "blood", "vessels", "nodes")
_UNITS = Param("choice", "unit system", choices=("cgs", "si"))

_BLOOD = {
    "density": _num("blood density", "density", **_POSITIVE),
    "viscosity": _num("dynamic viscosity", "viscosity", default=0.0, minimum=0),
}
_INITIAL = {
    "pressure": _num("initial pressure", "pressure", default=0.0),
    "velocity": _num("initial velocity", "velocity", default=0.0),
}
_SOLVER = {
    "order": Param("integer", "order of the scheme", default=1, minimum=1, maximum=2),
    "cfl": _num("Courant number dt lam / dx; default: the method's (0.9 at order 1, 0.5 at "
                "order 2, vesselnet.methods)", default=None, minimum=0, exclusive_minimum=True,
                maximum=1),
    "limiter": Param("choice", "slope limiter (order 2)", default="minmod",
                     choices=("minmod", "mc", "mc-smooth")),
    "stepping": Param("choice", "time stepping at order 2: heun (MUSCL with Heun's two stages) "
                      "or hancock (MUSCL-Hancock, one stage); default heun",
                      default=None, choices=("heun", "hancock")),
    "relaxation": Param("choice", "relaxation speed: global (one lam = max(|u| + c, |w|) over "
                        "the network, the paper's scheme) or local (each face the larger of its "
                        "two cells' speeds, each node the largest of its ends', dt = cfl "
                        "min(dx_i / lam_i)); not with stepping: hancock", default="global",
                        choices=("global", "local")),
}
_SOLVER_ALLOWED = {"order": "1 or 2"}

_VESSEL_KEYS = ("name", "from", "to", "length", "radius", "wall", "cells", "catheter",
                "initial", "reference_pressure", "friction")
_VESSEL_REQUIRED = ("name", "from", "to", "length", "radius", "wall", "cells")
_LENGTH = _num("vessel length", "length", **_POSITIVE)
_RADIUS = _num("lumen radius", "length", **_POSITIVE)
_CELLS = Param("integer", "number of cells", minimum=1)
_REF_PRESSURE = _num("pressure at which the radius is given", "pressure", default=0.0)
_WALL = {
    "young_modulus": _num("Young's modulus", "pressure", **_POSITIVE),
    "thickness": _num("wall thickness", "length", **_POSITIVE),
    "beta": _num("wall stiffness", "pressure/length", **_POSITIVE),
}
_WALL_ALLOWED = ("either {young_modulus: E > 0, thickness: h > 0} [pressure, length] "
                 "or {beta: b > 0} [pressure/length]")
_CATHETER = {
    "radius": _num("catheter radius", "length", minimum=0),
    "velocity": _num("catheter velocity", "velocity", default=0.0),
}
_FRICTION = {"profile": _num("order of the velocity profile", minimum=-2,
                             exclusive_minimum=True)}
#: The value of ``friction:`` that switches friction off (a vessel's, or the network default).
FRICTION_NONE = "none"
#: The network's default friction (top-level ``friction:``), for vessels without their own
#: where ``blood.viscosity > 0``: profile 9, openBF 1.x's default (openBF 2.x: 2, Poiseuille).
_DEFAULT_FRICTION = {"profile": _num("order of the velocity profile of vessels without "
                                     "friction: of their own", default=9.0, minimum=-2,
                                     exclusive_minimum=True)}
_RUN_KEYS = ("t_end", "save_at", "probes", "probe_interval", "cycles", "period",
             "until_periodic", "checkpoint_interval", "save")
_CHECKPOINT = _num("simulated time between two checkpoints", "time", default=None,
                   **_POSITIVE)
#: snapshots per cycle of ``save: last_cycle``
LAST_CYCLE_DEFAULT = 100
_LAST_CYCLE = Param("integer", "snapshots per cycle", minimum=1)
_SAVE_ALLOWED = (f"last_cycle ({LAST_CYCLE_DEFAULT} snapshots per cycle) or "
                 "{last_cycle: N} with N an integer >= 1; needs run.period, not with save_at")
_T_END = _num("end time", "time", default=None, **_POSITIVE)
_CYCLES = Param("integer", "number of cycles (t_end = cycles * period)", default=None,
                minimum=1)
_PERIOD = _num("period of a cycle", "time", default=None, **_POSITIVE)
_PROBE_INTERVAL = _num("interval between probe samples", "time", default=None, **_POSITIVE)
_PERIODIC_KEYS = ("tolerance", "quantity", "min_cycles")
_TOLERANCE = _num("largest relative difference between two consecutive cycles",
                  **_POSITIVE)
_MIN_CYCLES = Param("integer", "cycles to run at least", default=2, minimum=2)
#: relative tolerance of ``t_end == cycles * period``
_T_END_RTOL = 1e-9
_SAVE_AT = _num("save time", "time", minimum=0)
_PROBE_KEYS = ("vessel", "position")

_DESCRIBE = {
    "name": "a string",
    "description": "a string",
    "units": _UNITS.allowed(),
    "blood": "a mapping {density: > 0, viscosity: >= 0}",
    "vessels": "a non-empty list of vessels",
    "nodes": "a mapping of node names to {type: ..., parameters}",
    "initial": "a mapping {pressure: p, velocity: u}",
    "solver": "a mapping {order: 1 or 2, cfl: (0, 1], limiter: minmod, mc or mc-smooth}",
    "catheters": "a list of catheters {name, path, tip, radius, suction} (vesselnet.io.catheters)",
    "plugins": "a list of Python files (relative to the network file) or module names that "
               "register node types",
    "run": "a mapping {t_end: T, save_at: [t, ...], probes: [{vessel, position}, ...], "
           "probe_interval: dt, cycles: n, period: T, until_periodic: {tolerance: e}, "
           "checkpoint_interval: T, save: last_cycle}",
    "until_periodic": "a mapping {tolerance: e > 0, quantity: p, min_cycles: n >= 2}",
    "from": "a node name",
    "to": "a node name",
    "length": _LENGTH.allowed(),
    "radius": f"{_RADIUS.allowed()}, or {{proximal: r0, distal: r1}}",
    "wall": _WALL_ALLOWED,
    "cells": _CELLS.allowed(),
    "type": "a registered node type",
    "vessel": "a vessel name",
    "position": "a number within [0, length of the vessel] [length]",
    "friction": "{profile: zeta > -2} or 'none'",
}


def _hint(word, options) -> str:
    close = difflib.get_close_matches(str(word), [str(o) for o in options], n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _is_list(value) -> bool:
    return isinstance(value, (list, tuple))


def _kind_name(value) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"the boolean {value!r}"
    if isinstance(value, Mapping):
        return "a mapping"
    if _is_list(value):
        return "a list"
    if isinstance(value, str):
        return f"the string {value!r}"
    return repr(value)


# --------------------------------------------------------------------------- checker

class _Checker:
    """Collects the problems of one document while normalising it."""

    def __init__(self, file, lines, base_dir, problems, origins=None):
        self.file = file
        self.lines = lines
        self.base_dir = base_dir
        self.problems = problems
        self.origins = origins or {}  # overridden path -> "override KEY"

    # -- reporting --------------------------------------------------------
    def where(self, path):
        """``(file, line)`` of ``path``: its line in the file, or the override that set it."""
        return locate(path, self.lines, self.origins, self.file)

    def add(self, path, message, allowed=""):
        self.problems.append(Problem(format_path(path), message, allowed, *self.where(path)))

    # -- generic pieces ----------------------------------------------------
    def mapping(self, value, path, keys, required=(), *, what="", describe=None):
        """``value`` as a dict if it is a mapping; report unknown and missing keys."""
        if not isinstance(value, Mapping):
            self.add(path, f"must be a mapping, got {_kind_name(value)}",
                     what or f"a mapping with the keys {', '.join(keys)}")
            return None
        for key in value:
            if key not in keys:
                self.add(path + (key,), f"unknown key {key!r}{_hint(key, keys)}",
                         "allowed keys: " + ", ".join(keys))
        describe = {**_DESCRIBE, **(describe or {})}
        for key in required:
            if value.get(key) is None:
                msg = (f"missing required key {key!r}" if key not in value
                       else f"required key {key!r} has no value")
                self.add(path + (key,), msg, describe.get(key, ""))
        return dict(value)

    def param(self, m, key, path, param, allowed=None):
        """Validated value of ``m[key]`` by ``param``, its default, or ``_BAD``.

        Missing required keys are reported by :meth:`mapping`, not here.
        """
        value = m.get(key)
        if value is None:
            return _BAD if param.required else param.default
        msg = param.check(value)
        if msg is not None:
            if msg.startswith("must be"):
                msg += f", got {value!r}"
            self.add(path + (key,), msg, allowed or param.allowed())
            return _BAD
        if param.kind == "number":
            return float(value)
        if param.kind == "integer":
            return int(value)
        return value

    def params(self, m, path, spec, allowed=None):
        allowed = allowed or {}
        return {k: self.param(m, k, path, p, allowed.get(k)) for k, p in spec.items()}

    def text(self, m, key, path, default=_BAD, *, nonempty=True):
        value = m.get(key)
        if value is None:
            return default
        if not isinstance(value, str):
            self.add(path + (key,), f"must be a string, got {_kind_name(value)}", "a string")
            return _BAD
        if nonempty and not value.strip():
            self.add(path + (key,), "must not be empty", "a non-empty string")
            return _BAD
        return value

    def section(self, doc, key, spec, allowed=None):
        """An optional mapping section of simple parameters, defaults filled."""
        value = doc.get(key)
        if value is None:
            return {k: p.default for k, p in spec.items()}
        m = self.mapping(value, (key,), tuple(spec))
        if m is None:
            return {k: (p.default if not p.required else _BAD) for k, p in spec.items()}
        return self.params(m, (key,), spec, allowed)

    # -- the document -------------------------------------------------------
    def document(self, raw):
        doc = self.mapping(raw, (), _TOP_KEYS, _TOP_REQUIRED,
                           what="a mapping with the keys " + ", ".join(_TOP_KEYS))
        if doc is None:
            return None
        out = {
            "name": self.text(doc, "name", ()),
            "description": self.text(doc, "description", (), "", nonempty=False),
            "units": self.param(doc, "units", (), _UNITS),
        }
        blood = self.mapping(doc["blood"], ("blood",), tuple(_BLOOD), ("density",)) \
            if doc.get("blood") is not None else None
        out["blood"] = self.params(blood, ("blood",), _BLOOD) if blood is not None else _BAD
        out["plugins"] = self.plugins(doc.get("plugins"))  # before the node types are checked
        out["initial"] = self.section(doc, "initial", _INITIAL)
        out["vessels"] = self.vessels(doc.get("vessels"), out["initial"])
        out["nodes"] = self.nodes(doc.get("nodes"))
        out["solver"] = self.section(doc, "solver", _SOLVER, _SOLVER_ALLOWED)
        out["friction"] = self.default_friction(doc, out)
        solver = out["solver"]
        if solver["order"] in DEFAULT_STEPPING and solver["stepping"] is not _BAD:
            if solver["order"] == 1 and solver["stepping"] is not None:
                self.add(("solver", "stepping"), "applies to order 2 only",
                         "remove it, or set solver.order: 2")
            solver["stepping"] = method_key(solver)[1]
            if solver["cfl"] is None:
                solver["cfl"] = method_of(solver).default_cfl
            if solver["relaxation"] == "local" and solver["stepping"] == "hancock":
                self.add(("solver", "relaxation"), "local is not available with stepping: "
                         "hancock", "relaxation: global, or stepping: heun")
        out["run"] = self.run(doc.get("run"), out["vessels"])
        if out["vessels"] is not _BAD and out["nodes"] is not _BAD:
            self.topology(out["vessels"], out["nodes"])
        from .catheters import check_catheters

        out["catheters"] = check_catheters(self, doc.get("catheters"), out)
        return {key: out[key] for key in _TOP_KEYS}

    def plugins(self, value):
        """Import the plug-ins of ``plugins:`` (their node types register); the list as given."""
        if value is None:
            return []
        if not _is_list(value) or not all(isinstance(v, str) and v.strip() for v in value):
            self.add(("plugins",), f"must be a list of strings, got {_kind_name(value)}",
                     _DESCRIBE["plugins"])
            return _BAD
        from ..plugins import PluginError, load_plugin

        for i, spec in enumerate(value):
            try:
                load_plugin(spec, self.base_dir)
            except PluginError as err:
                self.add(("plugins", i), str(err), _DESCRIBE["plugins"])
        return list(value)

    # -- vessels ---------------------------------------------------------------
    def vessels(self, value, initial):
        path = ("vessels",)
        if value is None:
            return _BAD  # reported as missing
        if not _is_list(value):
            self.add(path, f"must be a list of vessels, got {_kind_name(value)}",
                     _DESCRIBE["vessels"])
            return _BAD
        if not value:
            self.add(path, "needs at least one vessel", _DESCRIBE["vessels"])
            return _BAD
        out = [self.vessel(v, path + (i,), initial) for i, v in enumerate(value)]
        seen: dict[str, int] = {}
        for i, v in enumerate(out):
            name = v["name"] if v is not _BAD else _BAD
            if isinstance(name, str):
                if name in seen:
                    self.add(path + (i, "name"), f"vessel name {name!r} is already used by "
                             f"vessels[{seen[name]}]", "a unique vessel name")
                else:
                    seen[name] = i
        return out

    def vessel(self, value, path, initial):
        m = self.mapping(value, path, _VESSEL_KEYS, _VESSEL_REQUIRED,
                         what="a mapping with the keys " + ", ".join(_VESSEL_KEYS))
        if m is None:
            return _BAD
        v = {
            "name": self.text(m, "name", path),
            "from": self.text(m, "from", path),
            "to": self.text(m, "to", path),
            "length": self.param(m, "length", path, _LENGTH),
            "radius": self.radius(m.get("radius"), path + ("radius",)),
            "wall": self.wall(m.get("wall"), path + ("wall",)),
            "cells": self.param(m, "cells", path, _CELLS),
        }
        v["catheter"] = None
        if m.get("catheter") is not None:
            cm = self.mapping(m["catheter"], path + ("catheter",), tuple(_CATHETER), ("radius",),
                              describe={"radius": _CATHETER["radius"].allowed()})
            v["catheter"] = _BAD if cm is None else self.params(cm, path + ("catheter",),
                                                                _CATHETER)
        init_spec = {k: Param("number", p.doc, unit=p.unit,
                              default=initial[k] if initial[k] is not _BAD else 0.0)
                     for k, p in _INITIAL.items()}
        v["initial"] = {k: p.default for k, p in init_spec.items()}
        if m.get("initial") is not None:
            im = self.mapping(m["initial"], path + ("initial",), tuple(_INITIAL))
            if im is not None:
                v["initial"] = self.params(im, path + ("initial",), init_spec)
        v["reference_pressure"] = self.param(m, "reference_pressure", path, _REF_PRESSURE)
        v["friction"] = None
        if m.get("friction") == FRICTION_NONE:
            v["friction"] = FRICTION_NONE  # resolved by default_friction
        elif m.get("friction") is not None:
            fm = self.mapping(m["friction"], path + ("friction",), tuple(_FRICTION),
                              ("profile",), what=_DESCRIBE["friction"],
                              describe={"profile": _FRICTION["profile"].allowed()})
            v["friction"] = _BAD if fm is None else self.params(fm, path + ("friction",),
                                                                _FRICTION)
        self.catheter_fits(v, path)
        return v

    def default_friction(self, doc, out):
        """The network's ``friction:``; fills it into the vessels without their own.

        Where ``blood.viscosity > 0`` a vessel without ``friction:`` takes the network's
        (default profile 9); ``friction: none`` (of a vessel or the network) switches it off.
        """
        value = doc.get("friction")
        if value == FRICTION_NONE:
            default = None
        elif value is not None and not isinstance(value, Mapping):
            self.add(("friction",), f"must be a mapping or 'none', got {_kind_name(value)}",
                     _DESCRIBE["friction"])
            default = _BAD
        else:
            default = self.section(doc, "friction", _DEFAULT_FRICTION)
        viscous = out["blood"] is not _BAD and isinstance(out["blood"]["viscosity"], float) \
            and out["blood"]["viscosity"] > 0
        for v in out["vessels"] if _is_list(out["vessels"]) else ():
            if v is _BAD:
                continue
            if v["friction"] == FRICTION_NONE:
                v["friction"] = None
            elif v["friction"] is None and viscous and default is not None:
                v["friction"] = dict(default) if default is not _BAD else _BAD
        return default

    def radius(self, value, path):
        if value is None:
            return _BAD  # reported as missing
        if isinstance(value, Mapping):
            keys = ("proximal", "distal")
            m = self.mapping(value, path, keys, keys,
                             describe={k: _RADIUS.allowed() for k in keys})
            r = {k: self.param(m, k, path, _RADIUS) for k in keys}
            return _BAD if _BAD in r.values() else r
        r = self.param({"radius": value}, "radius", path[:-1], _RADIUS, _DESCRIBE["radius"])
        return _BAD if r is _BAD else {"proximal": r, "distal": r}

    def wall(self, value, path):
        if value is None:
            return _BAD  # reported as missing
        m = self.mapping(value, path, tuple(_WALL), what=_WALL_ALLOWED)
        if m is None:
            return _BAD
        given = [k for k in _WALL if m.get(k) is not None]
        if "beta" in given and len(given) > 1:
            self.add(path, "give either beta or young_modulus and thickness, not both",
                     _WALL_ALLOWED)
            return _BAD
        if not given:
            self.add(path, "needs beta or young_modulus and thickness", _WALL_ALLOWED)
            return _BAD
        need = ["beta"] if given == ["beta"] else ["young_modulus", "thickness"]
        ok = True
        for k in need:
            if k not in given:
                other = next(g for g in given if g != k)
                self.add(path + (k,), f"missing required key {k!r} ({other} is given)",
                         _WALL_ALLOWED)
                ok = False
        out = {k: self.param(m, k, path, _WALL[k]) for k in need if k in given}
        return out if ok and _BAD not in out.values() else _BAD

    def catheter_fits(self, v, path):
        cath, radius = v["catheter"], v["radius"]
        if cath in (None, _BAD) or radius is _BAD or cath["radius"] is _BAD:
            return
        rc = cath["radius"]
        too_wide = [f"{end} {r:g}" for end, r in radius.items() if rc >= r]
        if too_wide:
            smallest = min(radius.values())
            self.add(path + ("catheter", "radius"),
                     f"the catheter (radius {rc:g}) does not fit into the vessel: its radius "
                     f"must be smaller than the vessel radius ({', '.join(too_wide)})",
                     f"a catheter radius >= 0 and < {smallest:g} [length]")

    # -- nodes -------------------------------------------------------------------
    def nodes(self, value):
        path = ("nodes",)
        if value is None:
            return _BAD  # reported as missing
        if not isinstance(value, Mapping):
            self.add(path, f"must be a mapping of node names, got {_kind_name(value)}",
                     _DESCRIBE["nodes"])
            return _BAD
        if not value:
            self.add(path, "needs at least one node", _DESCRIBE["nodes"])
            return _BAD
        from ..nodes import node_types

        types = node_types()
        out = {}
        for name, spec in value.items():
            if not isinstance(name, str) or not name.strip():
                self.add(path + (name,), f"a node name must be a non-empty string, got "
                         f"{_kind_name(name)}", "a string")
                continue
            out[name] = self.node(name, spec, path + (name,), types)
        return out

    def node(self, name, spec, path, types):
        registered = ", ".join(sorted(types))
        if not isinstance(spec, Mapping):
            self.add(path, f"node {name!r} must be a mapping with a 'type', got "
                     f"{_kind_name(spec)}", f"{{type: T, ...}} with T one of {registered}")
            return {"type": _BAD, "params": {}}
        t = spec.get("type")
        if t is None:
            msg = "missing required key 'type'" if "type" not in spec else "'type' has no value"
            self.add(path + ("type",), msg, f"a registered node type: {registered}")
            return {"type": _BAD, "params": {}}
        if not isinstance(t, str) or t not in types:
            what = repr(t) if isinstance(t, str) else _kind_name(t)
            self.add(path + ("type",), f"unknown node type {what}{_hint(t, types)}",
                     f"registered node types: {registered}")
            return {"type": _BAD, "params": {}}
        cls = types[t]
        declared = dict(cls.parameters)
        if declared:
            allowed = (f"parameters of {t!r}: "
                       + "; ".join(f"{k} ({p.allowed()})" for k, p in declared.items()))
        else:
            allowed = f"node type {t!r} takes no parameters"
        for key in spec:
            if key not in ("type", "position") and key not in declared:
                self.add(path + (key,), f"unknown parameter {key!r} of node type {t!r}"
                         f"{_hint(key, declared)}", allowed)
        params = {}
        for key, p in declared.items():
            value = spec.get(key)
            if value is None:
                if p.required:
                    self.add(path + (key,), f"missing required parameter {key!r} of node type "
                             f"{t!r}", p.allowed())
                    params[key] = _BAD
                    continue
                value = p.default
                if value is None or p.kind != "signal":
                    params[key] = value
                    continue
            if p.kind == "signal":
                params[key] = self.signal(value, path + (key,))
            else:
                params[key] = self.param(spec, key, path, p)
        if not _contains_bad(params):
            for key, msg, allowed in cls.check_params(params):
                self.add(path + (key,), msg, allowed)
        out = {"type": t, "params": params}
        if spec.get("position") is not None:
            out["position"] = self.position(spec["position"], path + ("position",))
        return out

    def position(self, value, path):
        """``nodes.X.position``: two finite numbers ``[x, y]`` [length] as a tuple of floats."""
        ok = (_is_list(value) and len(value) == 2
              and all(isinstance(c, (int, float)) and not isinstance(c, bool)
                      and math.isfinite(c) for c in value))
        if not ok:
            self.add(path, "must be two finite numbers [x, y], got "
                     + (repr(list(value)) if _is_list(value) else _kind_name(value)),
                     "[x, y]: the node's drawing position in the network's length unit")
            return _BAD
        return (float(value[0]), float(value[1]))

    def signal(self, value, path):
        from ..signals import parse_signal

        try:
            file, line = self.where(path)
            return parse_signal(value, base_dir=self.base_dir, path=format_path(path),
                                file=file, line=line)
        except ConfigError as exc:
            self.problems.extend(exc.problems)
            return _BAD

    # -- run -----------------------------------------------------------------------
    def run(self, value, vessels):
        path = ("run",)
        out = {"t_end": None, "save_at": [], "probes": [], "probe_interval": None,
               "cycles": None, "period": None, "until_periodic": None,
               "checkpoint_interval": None, "save": None}
        if value is None:
            return out
        m = self.mapping(value, path, _RUN_KEYS)
        if m is None:
            return out
        out["t_end"] = self.param(m, "t_end", path, _T_END)
        save = m.get("save_at")
        if save is not None:
            out["save_at"] = self.save_at(save, path + ("save_at",))
        probes = m.get("probes")
        if probes is not None:
            out["probes"] = self.probes(probes, path + ("probes",), vessels)
        out["probe_interval"] = self.param(m, "probe_interval", path, _PROBE_INTERVAL)
        out["cycles"] = self.param(m, "cycles", path, _CYCLES)
        out["period"] = self.param(m, "period", path, _PERIOD)
        if m.get("until_periodic") is not None:
            out["until_periodic"] = self.until_periodic(m["until_periodic"],
                                                        path + ("until_periodic",))
        self.cycles(m, out, path)
        out["checkpoint_interval"] = self.param(m, "checkpoint_interval", path, _CHECKPOINT)
        if m.get("save") is not None:
            out["save"] = self.save(m, out, path + ("save",))
        return out

    def save(self, m, out, path):
        """``run.save``: ``last_cycle`` or ``{last_cycle: N}`` -> ``{"last_cycle": N}``."""
        value = m["save"]
        if value == "last_cycle":
            n = LAST_CYCLE_DEFAULT
        elif isinstance(value, Mapping) and set(value) == {"last_cycle"}:
            n = self.param(value, "last_cycle", path, _LAST_CYCLE, _SAVE_ALLOWED)
            if n is _BAD:
                return _BAD
        else:
            self.add(path, f"must be last_cycle or {{last_cycle: N}}, got {_kind_name(value)}",
                     _SAVE_ALLOWED)
            return _BAD
        if out["period"] is None:
            self.add(path, "save: last_cycle needs the period of a cycle",
                     f"run.period: {_PERIOD.allowed()}")
            return _BAD
        if m.get("save_at") is not None:
            self.add(path, "give either save (the last cycle) or save_at (times), not both",
                     _SAVE_ALLOWED)
            return _BAD
        return {"last_cycle": n}

    def until_periodic(self, value, path):
        from ..result import QUANTITIES

        m = self.mapping(value, path, _PERIODIC_KEYS, ("tolerance",),
                         what=_DESCRIBE["until_periodic"],
                         describe={"tolerance": _TOLERANCE.allowed()})
        if m is None:
            return _BAD
        quantity = Param("choice", "quantity compared between cycles", default="p",
                         choices=tuple(QUANTITIES))
        return self.params(m, path, {"tolerance": _TOLERANCE, "quantity": quantity,
                                     "min_cycles": _MIN_CYCLES})

    def cycles(self, m, out, path):
        """Cross-checks of ``t_end``, ``cycles``, ``period`` and ``until_periodic``."""
        t_end, cycles, period = out["t_end"], out["cycles"], out["period"]
        periodic = out["until_periodic"]
        if cycles is not None and cycles is not _BAD and period is None:
            self.add(path + ("cycles",), f"cycles: {cycles} needs the period of a cycle",
                     f"run.period: {_PERIOD.allowed()}")
        if periodic is not None and periodic is not _BAD:
            if period is None:
                self.add(path + ("until_periodic",), "until_periodic needs the period of a "
                         "cycle", f"run.period: {_PERIOD.allowed()}")
            if t_end is None and cycles is None:
                self.add(path + ("until_periodic",), "until_periodic needs a largest number "
                         "of cycles or an end time",
                         "run.cycles: an integer >= 1, or run.t_end [time]")
        if _BAD in (t_end, cycles, period) or cycles is None or period is None:
            return
        total = cycles * period
        if t_end is None:
            out["t_end"] = total
        elif abs(t_end - total) > _T_END_RTOL * total:
            self.add(path + ("t_end",), f"t_end {t_end:g} contradicts cycles * period = "
                     f"{cycles} * {period:g} = {total:g}",
                     "give either t_end or cycles (with period), or make them agree")

    def save_at(self, value, path):
        if not _is_list(value):
            self.add(path, f"must be a list of times, got {_kind_name(value)}",
                     "a list of increasing times >= 0 [time]")
            return _BAD
        times = []
        for i, t in enumerate(value):
            if t is None:
                self.add(path + (i,), "nothing (null) is not a number", _SAVE_AT.allowed())
                times.append(_BAD)
            else:
                times.append(self.param({i: t}, i, path, _SAVE_AT))
        for i in range(1, len(times)):
            a, b = times[i - 1], times[i]
            if a is not _BAD and b is not _BAD and not b > a:
                self.add(path + (i,), f"save times must increase: {b:g} follows {a:g}",
                         "a list of increasing times >= 0 [time]")
        return times

    def probes(self, value, path, vessels):
        if not _is_list(value):
            self.add(path, f"must be a list of probes, got {_kind_name(value)}",
                     "a list of {vessel: NAME, position: x}")
            return _BAD
        lengths = {}
        if vessels is not _BAD:
            lengths = {v["name"]: v["length"] for v in vessels
                       if v is not _BAD and isinstance(v["name"], str)}
        out = []
        for i, probe in enumerate(value):
            p = path + (i,)
            m = self.mapping(probe, p, _PROBE_KEYS, _PROBE_KEYS)
            if m is None:
                out.append(_BAD)
                continue
            vessel = self.text(m, "vessel", p)
            position = self.param(m, "position", p, _num("probe position", "length"),
                                  _DESCRIBE["position"])
            if isinstance(vessel, str) and vessels is not _BAD and vessel not in lengths:
                self.add(p + ("vessel",), f"no vessel is called {vessel!r}"
                         f"{_hint(vessel, lengths)}",
                         "a vessel name: " + ", ".join(map(str, lengths)))
                vessel = _BAD
            length = lengths.get(vessel, _BAD) if isinstance(vessel, str) else _BAD
            if position is not _BAD and length is not _BAD and not 0 <= position <= length:
                self.add(p + ("position",), f"position {position:g} is outside vessel "
                         f"{vessel!r}", f"a number within [0, {length:g}] [length]")
                position = _BAD
            out.append({"vessel": vessel, "position": position})
        return out

    # -- topology --------------------------------------------------------------------
    def topology(self, vessels, nodes):
        import networkx as nx

        declared = list(nodes)
        ends: dict[str, list] = {n: [] for n in declared}
        graph = nx.Graph()
        edges = []  # (vessel label, from, to)
        from ..nodes import EndInfo

        for i, v in enumerate(vessels):
            if v is _BAD:
                continue
            label = v["name"] if isinstance(v["name"], str) else f"vessels[{i}]"
            src, dst = v["from"], v["to"]
            for key, node, verb in (("from", src, "starts"), ("to", dst, "ends")):
                if isinstance(node, str) and node not in ends:
                    self.add(("vessels", i, key), f"vessel {label!r} {verb} at the undeclared "
                             f"node {node!r}{_hint(node, declared)}",
                             "declared nodes: " + (", ".join(declared) or "none"))
            if isinstance(src, str) and src == dst:
                self.add(("vessels", i, "to"), f"vessel {label!r} starts and ends at the same "
                         f"node {src!r}", "a vessel joins two different nodes")
            cath = v["catheter"] is not None
            if isinstance(src, str) and src in ends:
                ends[src].append(EndInfo(label, +1, cath))
            if isinstance(dst, str) and dst in ends:
                ends[dst].append(EndInfo(label, -1, cath))
            if isinstance(src, str) and isinstance(dst, str):
                graph.add_edge(src, dst)
                edges.append((label, src, dst))

        for name, spec in nodes.items():
            path = ("nodes", name)
            node_ends = ends[name]
            if not node_ends:
                self.add(path, f"node {name!r} is not connected to any vessel",
                         "every node is the 'from' or 'to' of at least one vessel")
                continue
            if spec["type"] is _BAD:
                continue
            from ..nodes import node_type

            cls = node_type(spec["type"])
            if not cls.accepts(len(node_ends)):
                listing = ", ".join(f"{e.vessel} ({'start' if e.orientation > 0 else 'end'})"
                                    for e in node_ends)
                n = len(node_ends)
                self.add(path, f"node {name!r} of type {spec['type']!r} has {n} vessel "
                         f"end{'s' if n != 1 else ''}: {listing}",
                         f"a {spec['type']!r} node takes {cls.ends_allowed()}")
                continue
            for msg in cls.check_ends(cls.arrange_ends(list(node_ends))):
                self.add(path, f"node {name!r}: {msg}")

        if graph.number_of_nodes() and nx.number_connected_components(graph) > 1:
            parts = []
            for comp in nx.connected_components(graph):
                parts.append([lab for lab, s, _ in edges if s in comp])
            parts.sort(key=lambda part: [e[0] for e in edges].index(part[0]))
            listing = "; ".join("[" + ", ".join(p) + "]" for p in parts)
            self.add(("vessels",), f"the network is not connected; its {len(parts)} separate "
                     f"parts have the vessels {listing}",
                     "a single connected network (every vessel reachable from every other)")


# --------------------------------------------------------------------------- API

def _contains_bad(obj) -> bool:
    if obj is _BAD:
        return True
    if isinstance(obj, dict):
        return any(_contains_bad(v) for v in obj.values())
    if isinstance(obj, list):
        return any(_contains_bad(v) for v in obj)
    return False


def load_document(source, *, base_dir=None, overrides=None) -> Document:
    """Read and validate a network description.

    Parameters
    ----------
    source : str, os.PathLike, mapping or Document
        Path of a YAML file, or a mapping of the same shape (Python input,
        without line numbers; problems name the file ``<mapping>``).  A
        :class:`Document` is returned unchanged.
    base_dir : str or path-like, optional
        Folder for relative paths in the description; default the file's
        folder (the current directory for a mapping).
    overrides : mapping of str to value, optional
        Dotted keys -> values applied before validation
        (:mod:`vesselnet.io.overrides`); problems of overridden values are
        located at the override, those of the other keys at their line.

    Returns
    -------
    Document

    Raises
    ------
    ConfigError
        Listing every problem found (duplicate keys, unknown and missing
        keys, wrong types and values, node types and parameters, topology),
        sorted by line; or if the file cannot be read or is not valid YAML.
    """
    if isinstance(source, Document):
        if overrides:
            raise TypeError("overrides cannot be applied to a validated Document")
        return source
    problems: list[Problem] = []
    if isinstance(source, Mapping):
        file, shown, lines, raw = None, MAPPING_FILE, {}, source
        folder = Path(base_dir) if base_dir is not None else Path.cwd()
    elif isinstance(source, (str, os.PathLike)):
        file = shown = os.fspath(source)
        folder = Path(base_dir) if base_dir is not None else Path(file).absolute().parent
        raw, lines = _read_file(file, problems)
    else:
        raise TypeError(f"load_document needs a file path or a mapping, not "
                        f"{type(source).__name__}")
    origins: dict = {}
    if overrides:
        if problems:  # duplicate keys: report them before anything is overridden
            raise ConfigError(problems)
        raw, origins = apply_overrides(raw, overrides)
        lines = drop_lines(lines, origins)
    checker = _Checker(shown, lines, folder, problems, origins)
    data = checker.document(raw)
    if not problems and data is not None and not _contains_bad(data):
        from .catheters import check_catheter_ends, expand

        expand(checker, data, lines)  # catheters: paths -> vessel catheters, split tip vessels
        check_catheter_ends(checker, data)
    if problems or data is None or _contains_bad(data):
        if not problems:  # pragma: no cover - every _BAD comes with a problem
            problems.append(Problem("", "invalid network description", "", shown))
        problems.sort(key=lambda p: (p.line is None, p.line or 0))
        raise ConfigError(problems)
    return Document(data=data, file=file, base_dir=folder, lines=dict(lines), raw=_copy(raw),
                    overrides=dict(overrides or {}))


def _copy(raw):
    """A deep copy of the description as read (the caller may change its mapping later)."""
    import copy

    try:
        return copy.deepcopy(raw)
    except Exception:  # objects that cannot be copied (a Python callable signal, say)
        return raw


def _read_file(file, problems):
    try:
        text = Path(file).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise ConfigError([Problem("", f"cannot read the network file: {reason}",
                                   "a readable UTF-8 YAML file", file)]) from None
    return load_located(text, file, problems=problems)


def read_document(path, *, overrides=None) -> dict:
    """The raw mapping of a network file, as vesselnet's strict YAML reading gives it.

    Unlike ``yaml.safe_load``, ``3.0e6`` is a float and a key written twice
    is an error.  The mapping is not validated: change it and pass it to
    :func:`vesselnet.load_network` with ``base_dir`` set to the file's folder
    (where its table files are).

    Parameters
    ----------
    path : str or path-like
        A YAML network file.
    overrides : mapping of str to value, optional
        Dotted keys -> values (:mod:`vesselnet.io.overrides`) applied to the
        mapping.

    Returns
    -------
    dict
        Plain data: mappings, lists, strings, numbers, booleans, ``None``.

    Raises
    ------
    ConfigError
        If the file cannot be read, is not valid YAML, has duplicate keys,
        or an override does not apply.

    >>> raw = read_document("networks/paper/suction-w5000.yaml",
    ...                     overrides={"vessels.proximal.cells": 40})  # doctest: +SKIP
    >>> raw["vessels"][0]["wall"], raw["vessels"][0]["cells"]         # doctest: +SKIP
    ({'young_modulus': 3000000.0, 'thickness': 0.05}, 40)
    """
    problems: list = []
    raw, _ = _read_file(os.fspath(path), problems)
    if problems:
        raise ConfigError(problems)
    return apply_overrides(raw, overrides)[0] if overrides else raw


def network_ends(data) -> dict[str, list]:
    """The vessel ends at every node, in the order of its type's ``arrange_ends``.

    Parameters
    ----------
    data : dict or Document
        A validated description (:attr:`Document.data`).

    Returns
    -------
    dict
        Node name -> list of :class:`vesselnet.nodes.EndInfo`; within a node,
        ends first follow the order of the vessels (a vessel's start before
        its end), then the node type may reorder them.
    """
    from ..nodes import EndInfo, node_type

    if isinstance(data, Document):
        data = data.data
    ends: dict[str, list] = {name: [] for name in data["nodes"]}
    for v in data["vessels"]:
        cath = v.get("catheter") is not None
        ends[v["from"]].append(EndInfo(v["name"], +1, cath))
        ends[v["to"]].append(EndInfo(v["name"], -1, cath))
    return {name: node_type(spec["type"]).arrange_ends(ends[name])
            for name, spec in data["nodes"].items()}
