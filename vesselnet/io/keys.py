"""What each key of a network file accepts: the checker's declarations.

Every value the checker (:mod:`vesselnet.io.sections`) accepts is declared
here once, as a :class:`~vesselnet.params.Param` (kind, unit, default,
bounds) or as the tuple of a section's keys, with the short description a
problem shows as "what is allowed" (``_DESCRIBE``).  The format reference and
the JSON Schema are rendered from these declarations
(:mod:`vesselnet.io.declarations`), which finds the declaration of a key
``k`` of ``_TOP_KEYS``, ``_VESSEL_KEYS`` or ``_RUN_KEYS`` under the name
``_K`` when it is not described structurally.
"""

from __future__ import annotations

from ..params import REQUIRED, Param

__all__ = ["FRICTION_NONE", "LAST_CYCLE_DEFAULT"]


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
