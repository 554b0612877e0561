"""The keys of a network file as data, gathered from their declarations.

The checker declares the values it accepts (:mod:`vesselnet.io.keys`) as
:class:`~vesselnet.params.Param` objects, the node types declare their
``parameters`` (:mod:`vesselnet.nodes`) and the signal forms their keys
(:data:`vesselnet.signals.SIGNAL_KEYS`).  :func:`network_keys` collects these
declarations into one tree of :class:`Key` objects; the format reference
(:mod:`vesselnet.io.reference`) and the JSON Schema (:mod:`vesselnet.io.schema`)
are both rendered from it, so neither can drift from what the checker accepts.

A key of a section that the tree does not describe structurally (added to
``_TOP_KEYS``, ``_VESSEL_KEYS`` or ``_RUN_KEYS`` of :mod:`vesselnet.io.keys`)
is still listed: as its declaration ``_KEY`` (the key in upper case) when that
is a ``Param``, else as free-form with the checker's description of it
(:func:`undescribed` lists those, and a test asks for a declaration).

>>> top = network_keys()
>>> [k.name for k in top.keys][:5]
['name', 'description', 'units', 'blood', 'vessels']
>>> top.key("blood").key("viscosity").param.unit
'viscosity'
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..params import Param
from . import keys as _doc  # the key declarations of the checker

__all__ = ["Key", "network_keys", "node_classes", "node_common_keys", "undescribed"]


@dataclass(frozen=True)
class Key:
    """One key of a network file, or the value of a list item or a node.

    Attributes
    ----------
    name : str
        The key (``""`` for a list item).
    what : str
        One line saying what it is.
    required : bool
        Whether the key must be given.
    param : Param or None
        The declaration of a simple value.
    keys : tuple of Key
        The keys of a mapping value (closed: no others are allowed).
    items : Key or None
        The value of each item of a list value.
    values : Key or None
        The value of each entry of a mapping with free keys (``nodes``).
    text : str
        What is accepted, in words, where no ``param`` says it; also the
        default of such keys.
    kind : str
        ``param``, ``mapping``, ``list``, ``string``, ``any`` or one of the
        special values rendered by name: ``radius``, ``wall``, ``friction``,
        ``nodes``.
    """

    name: str
    what: str
    required: bool = False
    param: Param | None = None
    keys: tuple = ()
    items: Key | None = None
    values: Key | None = None
    text: str = ""
    kind: str = "param"

    def key(self, name: str) -> Key:
        """The sub-key ``name``."""
        for k in self.keys:
            if k.name == name:
                return k
        raise KeyError(name)


def _p(name, param, required=None, what=None) -> Key:
    return Key(name, what or param.doc, param.required if required is None else required,
               param=param)


def _by_convention(name, section) -> Key:
    """A key the tree does not describe: its ``_KEY`` declaration, else free-form."""
    param = getattr(_doc, "_" + name.upper(), None)
    if isinstance(param, Param):
        return _p(name, param, required=False)
    return Key(name, f"(undescribed key of {section})", kind="any",
               text=str(_doc._DESCRIBE.get(name, "")))


def _string(name, what, required=False) -> Key:
    return Key(name, what, required, kind="string", text="a string")


def vessel_key() -> Key:
    """One item of ``vessels:``."""
    known = {
        "name": _string("name", "unique name of the vessel", True),
        "from": _string("from", "node at x = 0 (the vessel's start)", True),
        "to": _string("to", "node at x = length (the vessel's end)", True),
        "length": _p("length", _doc._LENGTH),
        "radius": Key("radius", "lumen radius at the reference pressure: a number, or "
                      "{proximal: r0, distal: r1} for a linear taper of the radius",
                      True, param=_doc._RADIUS, kind="radius"),
        "wall": Key("wall", "wall of the tube law p = p_ref + beta (sqrt(A) - sqrt(A0)): "
                    "{young_modulus: E, thickness: h} (beta = E h sqrt(pi) / A0) or "
                    "{beta: b}", True, kind="wall",
                    keys=tuple(_p(k, p, False) for k, p in _doc._WALL.items())),
        "cells": _p("cells", _doc._CELLS),
        "catheter": Key("catheter", "a catheter along the whole vessel (optional)",
                        kind="mapping",
                        keys=tuple(_p(k, p) for k, p in _doc._CATHETER.items())),
        "initial": Key("initial", "initial state of this vessel (optional; each key "
                       "defaults to the top-level initial:)", kind="mapping",
                       keys=tuple(_p(k, p, False) for k, p in _doc._INITIAL.items())),
        "reference_pressure": _p("reference_pressure", _doc._REF_PRESSURE),
        "friction": Key("friction", "viscous friction -K_R u / A with K_R = 2 (zeta + 2) pi "
                        "mu / rho; 'none' switches it off (default: the top-level "
                        "friction: where blood.viscosity > 0, else none)", kind="friction",
                        keys=tuple(_p(k, p) for k, p in _doc._FRICTION.items())),
    }
    keys = tuple(known.get(k) or _by_convention(k, "a vessel") for k in _doc._VESSEL_KEYS)
    keys = tuple(replace(k, required=k.name in _doc._VESSEL_REQUIRED) for k in keys)
    return Key("", "a vessel", kind="mapping", keys=keys)


def run_key() -> Key:
    """The ``run:`` section."""
    from ..result import QUANTITIES

    periodic = Key("until_periodic", "stop after the first cycle that differs from the one "
                   "before by less than the tolerance (needs period, and cycles or t_end)",
                   kind="mapping", keys=(
                       _p("tolerance", _doc._TOLERANCE),
                       _p("quantity", Param("choice", "quantity compared between cycles",
                                            default="p", choices=tuple(QUANTITIES))),
                       _p("min_cycles", _doc._MIN_CYCLES)))
    probe = Key("", "a probe: records every quantity at one point of a vessel",
                kind="mapping", keys=(
                    _string("vessel", "name of the vessel", True),
                    Key("position", "distance from the vessel's start, within [0, length]",
                        True, param=_doc._num("probe position", "length"))))
    known = {
        "t_end": _p("t_end", _doc._T_END, what="end time (or give cycles and period)"),
        "save_at": Key("save_at", "increasing times at which every cell is saved (0 and "
                       "t_end are always saved)", kind="list", text="[]",
                       items=_p("", _doc._SAVE_AT)),
        "probes": Key("probes", "points recorded at every step (or every probe_interval)",
                      kind="list", text="[]", items=probe),
        "probe_interval": _p("probe_interval", _doc._PROBE_INTERVAL),
        "cycles": _p("cycles", _doc._CYCLES),
        "period": _p("period", _doc._PERIOD),
        "until_periodic": periodic,
        "checkpoint_interval": _p("checkpoint_interval", _doc._CHECKPOINT),
        "save": Key("save", "save: last_cycle keeps only the last complete cycle, at "
                    f"{_doc.LAST_CYCLE_DEFAULT} snapshots per cycle, or N with "
                    "{last_cycle: N} (needs period; not with save_at)", kind="save",
                    param=_doc._LAST_CYCLE),
    }
    keys = tuple(known.get(k) or _by_convention(k, "run") for k in _doc._RUN_KEYS)
    return Key("run", "what to run and record (optional when simulate() is given t_end)",
               kind="mapping", keys=keys)


def node_classes() -> dict:
    """Node type name -> its class, sorted by name (vesselnet's registered types)."""
    from ..nodes import node_types

    # the project's own: a type registered at run time by user code (a plug-in, an example)
    # or by an installed package documents itself
    return dict(sorted((k, v) for k, v in node_types().items()
                       if v.__module__.startswith("vesselnet.")))


def node_common_keys() -> tuple:
    """Keys every node takes besides ``type`` and its type's parameters.

    A key the checker accepts at every node (``_NetworkChecker.node`` of
    :mod:`vesselnet.io.sections`) belongs here as a :class:`Key`, so that the
    reference and the schema show it.
    """
    return (Key("position", "where the node is drawn in network maps, [x, y] in the "
                "network's length unit (optional; without it a layout is computed)",
                kind="pair", param=Param("number", "coordinate", unit="length")),)


def catheter_key() -> Key:
    """One item of ``catheters:`` (:mod:`vesselnet.io.catheters`)."""
    from ..nodes.catheter_tip import CatheterTip
    from . import catheters as _cat

    tip = CatheterTip.parameters
    pump = Key("pump", "a pump at a set vacuum drawing through a lumped lumen (the lumen's "
               "flow Q_c is node state)", kind="mapping",
               keys=tuple(_p(k, tip[v], required=k in _cat._PUMP_REQUIRED)
                          for k, v in _cat._PUMP.items()))
    suction = Key("suction", "the suction device, one of velocity, flow and pump (without "
                  "it the tip keeps the paper's w_R = -|w^-|)", kind="mapping",
                  keys=(_p("velocity", tip["velocity"], False),
                        _p("flow", tip["flow"], False), pump))
    keys = (
        _string("name", "name of the catheter and of its tip node (default catheter-N)"),
        Key("path", _cat._DESCRIBE["path"], True, kind="list",
            items=_string("", "a vessel name")),
        _string("from", "the node where the catheter enters its first vessel (default: "
                "that vessel's from)"),
        _p("tip", _cat._TIP, True),
        Key("radius", _cat._DESCRIBE["radius"], True, param=_cat._RADIUS,
            kind="number-or-list"),
        suction,
    )
    return Key("", "a catheter along a path of vessels", kind="mapping", keys=keys)


def network_keys() -> Key:
    """The tree of every key of a network file (the document's top level)."""
    units = Key("units", "unit system of every value in the file: cgs (cm, g, s, dyne/cm^2) "
                "or si (m, kg, s, Pa)", True, param=_doc._UNITS)
    known = {
        "name": _string("name", "name of the network (names the results folder)", True),
        "description": _string("description", "what the network is, where it comes from"),
        "units": units,
        "blood": Key("blood", "blood properties", True, kind="mapping",
                     keys=tuple(_p(k, p) for k, p in _doc._BLOOD.items())),
        "vessels": Key("vessels", "the vessels (edges of the network), at least one", True,
                       kind="list", items=vessel_key()),
        "nodes": Key("nodes", "node name -> {type: T, parameters of T}; every node joins "
                     "the vessel ends that name it in from: or to:", True, kind="nodes"),
        "initial": Key("initial", "initial state of every vessel (a vessel's initial: "
                       "overrides it per key)", kind="mapping",
                       keys=tuple(_p(k, p) for k, p in _doc._INITIAL.items())),
        "solver": Key("solver", "the numerical scheme", kind="mapping",
                      keys=tuple(_p(k, p) for k, p in _doc._SOLVER.items())),
        "run": run_key(),
        "catheters": Key("catheters", "catheters along vessel paths, each splitting its tip "
                         "vessel at the tip (docs/catheters.md)", kind="list", text="[]",
                         items=catheter_key()),
        "plugins": Key("plugins", "Python files (relative to the network file) or modules "
                       "to import before the node types are checked: they register node "
                       "types", kind="list", text="[]",
                       items=_string("", "a file ending in .py, or a module name")),
        "friction": Key("friction", "the network's friction: taken by every vessel without "
                        "friction: of its own where blood.viscosity > 0; 'none' switches "
                        "this default off", kind="friction",
                        keys=tuple(_p(k, p) for k, p in _doc._DEFAULT_FRICTION.items())),
    }
    keys = tuple(known.get(k) or _by_convention(k, "the network") for k in _doc._TOP_KEYS)
    keys = tuple(replace(k, required=k.name in _doc._TOP_REQUIRED) for k in keys)
    return Key("", "a network file", kind="mapping", keys=keys)


def undescribed(tree: Key | None = None, path: str = "") -> list[str]:
    """Paths of the keys that have neither a structure nor a ``Param`` declaration."""
    tree = tree or network_keys()
    out = []
    for k in tree.keys:
        p = f"{path}.{k.name}" if path else k.name
        if k.kind == "any":
            out.append(p)
        out += undescribed(k, p)
        if k.items is not None:
            out += undescribed(k.items, p + "[]")
    return out
