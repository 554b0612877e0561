"""The checks of a network file's sections: vessels, nodes, run and topology.

:class:`_NetworkChecker` walks a raw network description (as read by
:mod:`vesselnet.io.strict_yaml`, with the overrides applied) section by
section, checking each value against its declaration (:mod:`vesselnet.io.keys`)
and filling in the defaults; the machinery it is built on, the collection of
every problem and the checks of single values, is :mod:`vesselnet.io.checker`.
What relates sections is checked here too: a catheter narrower than its
vessel, probes inside their vessel, cycles and end time that agree, nodes
that are declared and joined by vessels, a connected network.  Catheters
(``catheters:``) are checked by :mod:`vesselnet.io.catheters`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from ..errors import ConfigError
from ..methods import DEFAULT_STEPPING, method_key, method_of
from ..params import Param
from .checker import _BAD, _Checker, _contains_bad, _hint, _is_list, _kind_name
from .keys import (_BLOOD, _CATHETER, _CELLS, _CHECKPOINT, _CYCLES, _DEFAULT_FRICTION,
                   _DESCRIBE, _FRICTION, _INITIAL, _LAST_CYCLE, _LENGTH, _MIN_CYCLES,
                   _PERIOD, _PERIODIC_KEYS, _PROBE_INTERVAL, _PROBE_KEYS, _RADIUS,
                   _REF_PRESSURE, _RUN_KEYS, _SAVE_ALLOWED, _SAVE_AT, _SOLVER,
                   _SOLVER_ALLOWED, _T_END, _T_END_RTOL, _TOLERANCE, _TOP_KEYS,
                   _TOP_REQUIRED, _UNITS, _VESSEL_KEYS, _VESSEL_REQUIRED, _WALL,
                   _WALL_ALLOWED, FRICTION_NONE, LAST_CYCLE_DEFAULT, _num)
from .strict_yaml import format_path


class _NetworkChecker(_Checker):
    """Checks and normalises a network description; :meth:`document` is the entry."""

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
