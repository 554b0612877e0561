r"""The network-level ``catheters:`` key: a catheter along a path of vessels.

A catheter is declared once, in the network's units, and the loader turns it
into what the scheme already knows (per-vessel ``catheter:`` entries and a
``catheter-tip`` node), so that the layout and the scheme are unchanged::

    catheters:
      - name: aspiration            # default catheter-1, catheter-2, ... (the tip node's name)
        path: [cca, ica, m1]        # consecutive vessels, from the insertion end to the tip vessel
        from: inlet                 # optional: the node where the path enters its first vessel
        tip: 0.5                    # [length] from where the path enters its last vessel
        radius: 0.0864              # outer radius [length], or one per path vessel
        suction: {velocity: -5000}  # optional; {velocity: S}, {flow: S} or {pump: {...}}

Validation (:func:`check_catheters`, called by
:func:`vesselnet.io.document.load_document`; every problem located and
collected with all others):

* ``path`` names existing vessels, each once; vessel ``k + 1`` starts or ends
  at the node where vessel ``k`` leaves the path.  A vessel may be run against
  its ``from``/``to`` direction.  The path enters its first vessel at ``from``
  if given; else at the end that the second vessel does not share (at the
  first vessel's ``from`` for a one-vessel path, or where both ends are shared).
* ``tip`` lies inside the last vessel, ``0 < tip < length``, at least half a
  cell from both its ends; the last vessel has one radius (the tip conditions
  join two sides with the same tube law; other path vessels may taper).
* ``radius`` (a number >= 0, or a list with one per path vessel) is smaller
  than the vessel radius everywhere on the path (in the tip vessel up to the
  tip); a path vessel must not have its own ``catheter:`` key, and no vessel
  is on two paths.
* ``suction`` holds exactly one of ``velocity``, ``flow`` and ``pump``; the
  values are checked by the ``catheter-tip`` node's parameters.

Expansion (:func:`expand`) of a valid document:

* each path vessel gets ``catheter: {radius, velocity}`` with the initial
  catheter velocity (below) in the vessel's own coordinate (its sign flips
  where the path runs against the vessel);
* the tip vessel ``V`` is split at the tip into ``V.catheterised`` and
  ``V.free`` (names listed by ``vesselnet check``), both keeping ``V``'s
  direction, with the tip node (the catheter's ``name``) between them.  The
  cells keep the spacing ``dx = length / cells`` of ``V`` exactly: the tip is
  placed on the nearest cell face, ``n = round(tip / dx)`` cells from the
  entry end (ties to even), so the placed tip ``n dx`` differs from ``tip`` by
  at most ``dx / 2``; ``vesselnet check`` shows both.  The part next to ``V``'s
  ``from`` node takes ``V``'s place in the vessel list, the other is appended
  at the end.  The radius of a tapered vessel is interpolated linearly at the
  split (a path vessel before the tip).  Probes on ``V`` move to the part that
  holds them.
  :class:`vesselnet.result.Result` takes ``V`` over its whole length, in
  ``V``'s own coordinate (the two parts stitched).
* ``suction`` becomes parameters of the tip node: ``velocity`` -> ``velocity``,
  ``flow`` -> ``flow``, ``pump: {pressure, lumen_radius, lumen_length,
  tubing_resistance, entrance_loss, friction}`` -> ``pump_pressure,
  lumen_radius, lumen_length, tubing_resistance, entrance_loss,
  lumen_friction``.

Initial catheter velocity (along the path, positive towards the tip), by
:func:`vesselnet.nodes.catheter_tip.initial_catheter_velocity`: the suction
velocity at ``t = 0`` for ``velocity``; ``-Q_c(0) / A_c`` for ``flow``
(``A_c = pi r_c^2`` of each vessel: the catheter carries the drawn volume); 0
for a pump (its lumen starts at rest, ``Q_c(0) = 0``) and without suction.
Without suction the tip keeps the paper's ``w_R = -|w^-|``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..params import Param

__all__ = ["CatheterPath", "SplitVessel", "check_catheters", "expand", "check_catheter_ends",
           "CATHETERISED", "FREE"]

#: suffixes of the two parts of a split tip vessel
CATHETERISED = ".catheterised"
FREE = ".free"

_KEYS = ("name", "path", "from", "tip", "radius", "suction")
_REQUIRED = ("path", "tip", "radius")
_SUCTION_KINDS = ("velocity", "flow", "pump")
#: YAML key of ``suction.pump`` -> parameter of the ``catheter-tip`` node
_PUMP = {"pressure": "pump_pressure", "lumen_radius": "lumen_radius",
         "lumen_length": "lumen_length", "tubing_resistance": "tubing_resistance",
         "entrance_loss": "entrance_loss", "friction": "lumen_friction"}
_PUMP_REQUIRED = ("pressure", "lumen_radius", "lumen_length")
_TIP = Param("number", "tip position from where the path enters its last vessel", unit="length",
             minimum=0, exclusive_minimum=True)
_RADIUS = Param("number", "outer catheter radius", unit="length", minimum=0)
_DESCRIBE = {
    "path": "a list of consecutive vessel names, from the insertion end to the tip vessel",
    "tip": "a number > 0 [length] inside the last path vessel",
    "radius": "a number >= 0 [length], or a list with one per path vessel",
    "suction": "{velocity: SIGNAL}, {flow: SIGNAL} or {pump: {pressure: SIGNAL, lumen_radius, "
               "lumen_length, tubing_resistance: 0, entrance_loss: 0, friction: laminar}}",
}


@dataclass(frozen=True)
class SplitVessel:
    """A tip vessel split in two at the tip; both parts keep its direction.

    Attributes
    ----------
    name : str
        The original vessel.
    first, second : str
        The part next to the original ``from`` node and the one next to its ``to`` node.
    split : float
        Position of the tip in the original vessel's coordinate (from its ``from``) [length].
    length : float
        Length of the original vessel [length].
    """

    name: str
    first: str
    second: str
    split: float
    length: float

    def locate(self, position: float) -> tuple[str, float]:
        """``(part, position in the part)`` of a position in the original coordinate.

        The tip itself belongs to the second part.
        """
        if position < self.split:
            return self.first, float(position)
        return self.second, float(position - self.split)


@dataclass(frozen=True)
class CatheterPath:
    """A catheter declared with the ``catheters:`` key, as loaded (see the module docstring).

    Attributes
    ----------
    name : str
        Name of the catheter and of its tip node.
    path : tuple of str
        The vessels from the insertion end to the tip vessel (original names).
    orientation : tuple of int
        ``+1`` where the path runs along the vessel's ``from -> to``, ``-1`` against it.
    entry : str
        The node where the catheter enters the path.
    tip, tip_placed : float
        Tip position asked for and placed (on a cell face), from where the path
        enters the tip vessel [length].
    radius : tuple of float
        Catheter radius in each path vessel [length].
    suction : dict
        ``{"kind": "velocity" | "flow" | "pump" | None, ...}`` with the tip node's parameters.
    split : SplitVessel
    velocity : float
        Initial catheter velocity along the path [length/time].
    """

    name: str
    path: tuple
    orientation: tuple
    entry: str
    tip: float
    tip_placed: float
    radius: tuple
    suction: Mapping
    split: SplitVessel
    velocity: float

    @property
    def areas(self) -> tuple:
        """Catheter area ``A_c = pi r_c^2`` in each path vessel [length^2]."""
        return tuple(float(np.pi * r * r) for r in self.radius)

    @property
    def parts(self) -> tuple[str, str]:
        """Names of the catheterised and the free part of the tip vessel."""
        v = self.split.name
        return v + CATHETERISED, v + FREE


def _tip_parameters():
    from ..nodes import node_type

    return dict(node_type("catheter-tip").parameters)


# --------------------------------------------------------------------------- validation

def check_catheters(ck, value, out):
    """Validate the ``catheters:`` list; normalised entries (``_BAD`` where invalid).

    Parameters
    ----------
    ck : vesselnet.io.checker._Checker
        Collects the problems (located ``file:line: path: problem; allowed``).
    value : list or None
        The raw ``catheters:`` value.
    out : dict
        The document validated so far (``vessels``, ``nodes``).
    """
    from .checker import _BAD, _hint, _is_list, _kind_name

    path = ("catheters",)
    if value is None:
        return []
    if not _is_list(value):
        ck.add(path, f"must be a list of catheters, got {_kind_name(value)}",
               "a list of {name, path, tip, radius, suction}")
        return _BAD
    vessels = out["vessels"]
    by_name = {} if vessels is _BAD else {v["name"]: v for v in vessels
                                          if v is not _BAD and isinstance(v["name"], str)}
    nodes = out["nodes"] if isinstance(out["nodes"], dict) else {}
    result, names, used = [], {}, {}
    for i, c in enumerate(value):
        p = path + (i,)
        m = ck.mapping(c, p, _KEYS, _REQUIRED, describe=_DESCRIBE)
        if m is None:
            result.append(_BAD)
            continue
        name = ck.text(m, "name", p, f"catheter-{i + 1}")
        if isinstance(name, str):
            if name in names:
                ck.add(p + ("name",), f"catheter name {name!r} is already used by "
                       f"catheters[{names[name]}]", "a unique catheter name")
            elif name in nodes:
                ck.add(p + ("name",), f"catheter name {name!r} is already a node name",
                       "a name that is not a node name (it names the catheter's tip node)")
            names.setdefault(name, i)
        entry = ck.text(m, "from", p, None)
        route = _route(ck, m.get("path"), entry, p, by_name, vessels is _BAD, _hint, _kind_name)
        tip = ck.param(m, "tip", p, _TIP, _DESCRIBE["tip"])
        radius = _radii(ck, m.get("radius"), p, route, _BAD, _is_list, _kind_name)
        suction = _suction(ck, m.get("suction"), p, _BAD, _kind_name)
        entry_c = {"name": name, "route": route, "tip": tip, "radius": radius,
                   "suction": suction}
        if _BAD not in (name, route, tip, radius, suction):
            _check_geometry(ck, entry_c, p, by_name, used, nodes)
        result.append(entry_c if not _bad_any(entry_c, _BAD) else _BAD)
    return result


def _bad_any(entry, bad):
    return any(v is bad for v in entry.values())


def _route(ck, value, entry, p, by_name, no_vessels, _hint, _kind_name):
    """``(vessels, orientations, nodes)`` of the path, or ``_BAD``."""
    from .checker import _BAD

    pp = p + ("path",)
    if value is None:
        return _BAD  # reported as missing
    if not isinstance(value, (list, tuple)) or not value:
        ck.add(pp, f"must be a non-empty list of vessel names, got {_kind_name(value)}",
               _DESCRIBE["path"])
        return _BAD
    if no_vessels:
        return _BAD
    ok = True
    for k, v in enumerate(value):
        if not isinstance(v, str) or v not in by_name:
            what = repr(v) if isinstance(v, str) else _kind_name(v)
            ck.add(pp + (k,), f"no vessel is called {what}{_hint(v, by_name)}",
                   "a vessel name: " + ", ".join(by_name))
            ok = False
        elif v in value[:k]:
            ck.add(pp + (k,), f"vessel {v!r} is on the path twice", "each vessel once")
            ok = False
    if not ok:
        return _BAD
    first = by_name[value[0]]
    ends = (first["from"], first["to"])
    if entry is not None and entry is not _BAD:
        if entry not in ends:
            ck.add(p + ("from",), f"the path's first vessel {value[0]!r} joins {ends[0]!r} "
                   f"and {ends[1]!r}, not {entry!r}", f"{ends[0]!r} or {ends[1]!r}")
            return _BAD
        node = entry
    elif entry is _BAD:
        return _BAD
    elif len(value) > 1:
        nxt = by_name[value[1]]
        shared = [n for n in ends if n in (nxt["from"], nxt["to"])]
        node = ends[1] if shared == [ends[0]] else ends[0]
    else:
        node = ends[0]
    orient, nodes = [], [node]
    for k, v in enumerate(value):
        d = by_name[v]
        if d["from"] == node:
            orient.append(+1)
            node = d["to"]
        elif d["to"] == node:
            orient.append(-1)
            node = d["from"]
        else:
            ck.add(pp + (k,), f"vessel {v!r} (from {d['from']!r} to {d['to']!r}) does not "
                   f"continue the path at node {node!r}, where {value[k - 1]!r} leaves it",
                   "consecutive vessels that share a node")
            return _BAD
        nodes.append(node)
    return {"vessels": list(value), "orientation": orient, "nodes": nodes}


def _radii(ck, value, p, route, _BAD, _is_list, _kind_name):
    if value is None:
        return _BAD  # reported as missing
    if _is_list(value):
        n = len(route["vessels"]) if route is not _BAD else None
        if n is not None and len(value) != n:
            ck.add(p + ("radius",), f"{len(value)} radii for a path of {n} vessels",
                   f"one radius per path vessel ({n}), or a single number")
            return _BAD
        radii = [ck.param({k: r}, k, p + ("radius",), _RADIUS) if r is not None else _BAD
                 for k, r in enumerate(value)]
        for k, r in enumerate(value):
            if r is None:
                ck.add(p + ("radius", k), "nothing (null) is not a number", _RADIUS.allowed())
        return _BAD if _BAD in radii else radii
    r = ck.param({"radius": value}, "radius", p, _RADIUS, _DESCRIBE["radius"])
    if r is _BAD or route is _BAD:
        return _BAD if r is _BAD else [r]
    return [r] * len(route["vessels"])


def _suction(ck, value, p, _BAD, _kind_name):
    """``{"kind": ..., "params": {tip parameter: value}}``; kind ``None`` without suction."""
    sp = p + ("suction",)
    if value is None:
        return {"kind": None, "params": {}}
    m = ck.mapping(value, sp, _SUCTION_KINDS, what=_DESCRIBE["suction"])
    if m is None:
        return _BAD
    given = [k for k in _SUCTION_KINDS if m.get(k) is not None]
    if len(given) != 1:
        ck.add(sp, ("needs one of velocity, flow and pump" if not given else
                    f"give one of velocity, flow and pump, not {' and '.join(given)}"),
               _DESCRIBE["suction"])
        return _BAD
    kind = given[0]
    declared = _tip_parameters()
    if kind == "pump":
        pm = ck.mapping(m["pump"], sp + ("pump",), tuple(_PUMP), _PUMP_REQUIRED,
                        what=_DESCRIBE["suction"],
                        describe={"pressure": "the pump's (gauge) pressure, a signal [pressure]",
                                  "lumen_radius": "inner radius of the catheter lumen > 0 "
                                                  "[length]",
                                  "lumen_length": "length of the catheter lumen > 0 [length]"})
        if pm is None:
            return _BAD
        spec = {_PUMP[k]: (sp + ("pump",), k, v) for k, v in pm.items() if k in _PUMP}
    else:
        spec = {kind: (sp, kind, m[kind])}
    params = {}
    for name, (where, key, raw) in spec.items():
        param = declared.get(name)
        if param is None:
            ck.add(where + (key,), f"suction {key!r} needs the catheter-tip parameter "
                   f"{name!r}, which this vesselnet does not have",
                   "catheter-tip parameters: " + (", ".join(declared) or "none"))
            params[name] = _BAD
        elif raw is None:
            params[name] = _BAD  # reported as missing
        elif param.kind == "signal":
            params[name] = ck.signal(raw, where + (key,))
        else:
            params[name] = ck.param({key: raw}, key, where, param)
    if _BAD in params.values():
        return _BAD
    return {"kind": kind, "params": params}


def _check_geometry(ck, c, p, by_name, used, nodes):
    """Tip inside the last vessel, the catheter fits, vessels free, part names free."""
    route = c["route"]
    last = by_name[route["vessels"][-1]]
    L, N = last["length"], last["cells"]
    if isinstance(L, float) and isinstance(N, int):
        dx = L / N
        n = int(np.round(c["tip"] / dx)) if c["tip"] < L else N
        if not c["tip"] < L:
            ck.add(p + ("tip",), f"tip {c['tip']:g} is not inside the last path vessel "
                   f"{last['name']!r} of length {L:g}",
                   f"a number in (0, {L:g}) [length] from where the path enters it")
        elif not 1 <= n <= N - 1:
            ck.add(p + ("tip",), f"tip {c['tip']:g} is within half a cell (dx = {dx:g}) of an "
                   f"end of {last['name']!r}: the tip is placed on a cell face and both parts "
                   f"need a cell", f"a number in [{1.5 * dx:g}, {L - 1.5 * dx:g}) [length]"
                   if N > 2 else "a vessel of at least 2 cells")
        else:
            c["cells"] = n
            c["tip_placed"] = n * dx
    for k, (v, s, rc) in enumerate(zip(route["vessels"], route["orientation"], c["radius"])):
        d = by_name[v]
        where = p + ("radius",) if len(set(c["radius"])) == 1 else p + ("radius", k)
        r = d["radius"]
        if d["catheter"] is not None:
            ck.add(p + ("path", k), f"vessel {v!r} has its own catheter key and is on the path "
                   f"of catheter {c['name']!r}", "either the vessel's catheter: key or a "
                   "catheters: path through it")
        if v in used:
            ck.add(p + ("path", k), f"vessel {v!r} is on the paths of catheters {used[v]!r} and "
                   f"{c['name']!r}", "at most one catheter in a vessel")
        used.setdefault(v, c["name"])
        if r is None or not isinstance(r, dict) or d["length"] is None:
            continue
        radii = {"from": r["proximal"], "to": r["distal"]}
        if k == len(route["vessels"]) - 1:
            if "tip_placed" not in c:
                continue  # the tip is invalid (reported): where the catheter ends is unknown
            xs = c["tip_placed"] if s > 0 else d["length"] - c["tip_placed"]
            at_tip = r["proximal"] + (r["distal"] - r["proximal"]) * xs / d["length"]
            radii = {("from" if s > 0 else "to"): radii["from" if s > 0 else "to"],
                     "tip": at_tip}
        too_wide = [f"{end} {rv:g}" for end, rv in radii.items() if not rc < rv]
        if too_wide:
            ck.add(where, f"the catheter (radius {rc:g}) does not fit into vessel {v!r}: its "
                   f"radius must be smaller than the vessel radius ({', '.join(too_wide)})",
                   f"a catheter radius >= 0 and < {min(radii.values()):g} [length]")
    if c["suction"]["kind"] == "flow" and min(c["radius"]) == 0.0:
        ck.add(p + ("radius",), "a catheter of radius 0 cannot carry a flow suction",
               "a radius > 0 [length]")
    v = route["vessels"][-1]
    r = last["radius"]
    if isinstance(r, dict) and r["proximal"] != r["distal"]:
        ck.add(p + ("path", len(route["vessels"]) - 1), f"the tip vessel {v!r} tapers (radius "
               f"{r['proximal']:g} to {r['distal']:g}); the tip model joins two sides with one "
               f"tube law", "a tip vessel of one radius (the other path vessels may taper)")
    for part in (v + CATHETERISED, v + FREE):
        if part in by_name:
            ck.add(p + ("path", len(route["vessels"]) - 1), f"the tip vessel {v!r} is split "
                   f"into {v + CATHETERISED!r} and {v + FREE!r}, but a vessel {part!r} exists",
                   "rename that vessel")


# --------------------------------------------------------------------------- expansion

def expand(ck, data, lines):
    """Turn the validated ``data["catheters"]`` into vessel catheters, split tip vessels and tip nodes.

    ``data`` and ``lines`` (path tuple -> line) are changed in place; each
    ``data["catheters"]`` entry is replaced by its :class:`CatheterPath`
    fields (a dict, see :meth:`CatheterPath.from_data`).  Returns ``data``.
    """
    from ..nodes import node_type
    from ..nodes.catheter_tip import initial_catheter_velocity

    vessels = data["vessels"]
    index = {v["name"]: i for i, v in enumerate(vessels)}
    declared = _tip_parameters()
    out = []
    for i, c in enumerate(data["catheters"]):
        line = lines.get(("catheters", i))
        route = c["route"]
        names, orient = route["vessels"], route["orientation"]
        params = {}
        for key, p in declared.items():
            if key in c["suction"]["params"]:
                params[key] = c["suction"]["params"][key]
            elif p.kind == "signal" and p.default is not None:
                params[key] = ck.signal(p.default, ("catheters", i, "suction"))
            else:
                params[key] = p.default
        for key, msg, allowed in node_type("catheter-tip").check_params(params):
            ck.add(("catheters", i, "suction"), msg, allowed)
        w0 = [initial_catheter_velocity(params, np.pi * r * r) or 0.0 for r in c["radius"]]
        for v, s, rc, w in zip(names[:-1], orient[:-1], c["radius"][:-1], w0[:-1]):
            vessels[index[v]]["catheter"] = {"radius": rc, "velocity": s * w}
        v, s, rc, w = names[-1], orient[-1], c["radius"][-1], w0[-1]
        iv = index[v]
        d = vessels[iv]
        L, N = d["length"], d["cells"]
        dx = L / N
        n_first = c["cells"] if s > 0 else N - c["cells"]
        split = n_first * dx
        r0, r1 = d["radius"]["proximal"], d["radius"]["distal"]
        rs = r0 + (r1 - r0) * split / L
        cath = {"radius": rc, "velocity": s * w}
        first = dict(d, to=c["name"], length=split, cells=n_first,
                     radius={"proximal": r0, "distal": rs},
                     catheter=cath if s > 0 else None)
        second = dict(d, **{"from": c["name"]}, length=(N - n_first) * dx, cells=N - n_first,
                      radius={"proximal": rs, "distal": r1},
                      catheter=None if s > 0 else cath)
        first["name"] = v + (CATHETERISED if s > 0 else FREE)
        second["name"] = v + (FREE if s > 0 else CATHETERISED)
        vessels[iv] = first
        vessels.append(second)
        lines[("vessels", len(vessels) - 1)] = line
        data["nodes"][c["name"]] = {"type": "catheter-tip", "params": params}
        lines[("nodes", c["name"])] = line
        sv = SplitVessel(v, first["name"], second["name"], split, L)
        for probe in data["run"]["probes"]:
            if probe["vessel"] == v:
                probe["vessel"], probe["position"] = sv.locate(probe["position"])
        out.append({"name": c["name"], "path": tuple(names), "orientation": tuple(orient),
                    "entry": route["nodes"][0], "tip": c["tip"], "tip_placed": c["tip_placed"],
                    "radius": tuple(c["radius"]), "suction": c["suction"], "split": sv,
                    "velocity": w})
    data["catheters"] = out
    return data


def check_catheter_ends(ck, data):
    """A node joins at most two catheterised ends (a catheter passes through it 1-1)."""
    ends: dict[str, list] = {n: [] for n in data["nodes"]}
    for v in data["vessels"]:
        if v.get("catheter") is not None:
            ends[v["from"]].append(f"{v['name']} (start)")
            ends[v["to"]].append(f"{v['name']} (end)")
    for node, cath in ends.items():
        if len(cath) > 2:
            ck.add(("nodes", node), f"node {node!r} joins {len(cath)} catheterised vessel ends: "
                   f"{', '.join(cath)}", "at most two (one catheter passing through the node)")
