r"""Convert openBF models into vesselnet networks.

openBF (github.com/INSIGNEO/openBF, Apache-2.0) describes a network in one
YAML file: ``blood``, ``solver`` and a ``network`` list of vessels joined by
numbered nodes (``sn`` -> ``tn``), all in SI units.  Two spellings of the
keys exist and both are read:

* **openBF 1.x** (up to v1.5, the ``test/*.yml`` cases): ``project name``,
  per vessel ``inlet: Q``, ``inlet file``, ``inlet number`` and
  ``outlet: wk3 | wk2 | reflection``, ``convergence tolerance``;
* **openBF 2.x** (underscores, the ``models/`` files at openBF HEAD):
  ``project_name``, one top-level ``inlet_file`` (default
  ``<project_name>_inlet.dat``; a vessel's own ``inlet file`` wins) imposed
  as a flow at node 1, ``convergence_tolerance``; an outlet is a windkessel
  when ``R1`` is non-zero, else a reflection ``Rt``.

A third dialect, jaxFlowSim's (numeric inlet/outlet codes, ``proj_name``,
``num_snapshots``, ``conv_tol``, no ``cycles``), is read with openBF 1.x's
defaults; :mod:`vesselnet.convert.openbf_dialects` detects the dialect,
documents its codes and maps a convergence tolerance to
``run.until_periodic``.  Relative inlet-table paths are looked for in the
model's folder and then in its ancestors.

The version is detected from these keys (or given as ``version="1"``/``"2"``);
it selects openBF's defaults.  :func:`convert_mapping` returns a vesselnet
network mapping (:mod:`vesselnet.io.document`, ``units: si``);
:func:`convert_file` writes it as YAML and copies the inlet tables beside it.

What is converted, and how
--------------------------
===========================  ================================================================
openBF                       vesselnet
===========================  ================================================================
``label``, ``sn``, ``tn``    vessel ``name``; nodes ``n<sn>``, ``n<tn>``
``L``                        ``length``
``R0`` | ``Rp``, ``Rd``      ``radius`` (number, or ``{proximal, distal}`` when tapered);
                             1.x: ``R0`` wins over ``Rp``/``Rd``; 2.x: ``Rp`` wins, ``Rd``
                             defaults to ``Rp``
``M``                        ``cells = max(5, M, ceil(1000 L))`` (openBF's rule, also when
                             ``M`` is absent: cells of at most 1 mm)
``E``, ``h0``                ``wall`` (tube law below)
``Pext``                     ``reference_pressure`` (openBF's radii are given at ``P = Pext``)
                             and the initial pressure (openBF starts at ``A = A0``, ``u = 0``)
``gamma_profile``            ``friction: {profile: zeta}`` (friction ``-2 (zeta+2) pi mu Q/A``
                             per unit mass); default 9 in 1.x, 2 in 2.x
``blood: rho, mu``           ``blood: {density, viscosity}``
``Ccfl``                     ``solver: {order: 1, cfl: Ccfl}`` (0.9 if Ccfl is not in (0, 1])
``cycles``, ``jump``         ``run: {cycles, period: T, t_end: cycles * T}``; ``save_at``
                             = the ``jump`` times ``(cycles-1) T + k T/(jump-1)`` of the last
                             cycle (openBF's ``.last`` sampling); T = period of the first inlet
                             table
===========================  ================================================================

**Tube law.** openBF: ``P = Pext + b (sqrt(A/A0) - 1)`` with
``b = sqrt(pi) E h0 / ((1 - nu^2) sqrt(A0))``, ``nu = 1/2``, i.e.
``(4/3) sqrt(pi) E h0 / sqrt(A0)``.  vesselnet: ``p = p_ref + beta (sqrt(A) -
sqrt(A0))``, and ``wall: {young_modulus: E, thickness: h0}`` means ``beta = E h0
sqrt(pi) / A0``.  Hence vesselnet's ``beta = b / sqrt(A0) = (4/3) sqrt(pi) E h0 /
A0``, 4/3 times what ``{young_modulus: E, thickness: h0}`` would give:

* a uniform vessel gets ``wall: {beta: (4/3) sqrt(pi) E h0 / A0}`` (exact);
* in a tapered vessel ``beta`` varies with ``A0(x)``, which one ``beta`` cannot
  represent; it gets ``wall: {young_modulus: E / 0.75, thickness: h0}``, so that
  vesselnet's per-cell ``beta = E' h0 sqrt(pi) / A0(x)`` is openBF's.

**Wall thickness.** ``h0`` if given; otherwise openBF's empirical law (Avolio
1980) ``h = R (a e^{bR} + c e^{dR})``, ``a = 0.2802``, ``b = -505.3 /m``,
``c = 0.1324``, ``d = -11.14 /m`` (:func:`wall_thickness`), evaluated once per
vessel, since a vesselnet wall has one thickness:

* 1.x at ``R = (Rp + Rd)/2``, exactly what openBF 1.x does;
* 2.x at ``R = Rp``.  openBF 2.x evaluates the law per node at ``R0[i] = Rp +
  (Rd - Rp)/(M - 1) (i - 1) dx``; the slope is per cell *and* multiplied by dx,
  so ``R0`` stays within ``|Rd - Rp| dx`` of ``Rp``: in effect ``h(Rp)`` (the
  STARFiSh template of Boileau's ADAN56 also lists ``h(Rp)``).  The same slip
  makes openBF 2.x run tapered vessels as nearly uniform (``R ~ Rp``).  The
  converter keeps the linear taper ``Rp -> Rd`` that the model describes;
  ``strict_openbf=True`` gives the uniform ``Rp`` that openBF 2.x computes.

**Nodes** by the vessel ends meeting there:

* one end, an inlet: ``inflow {flow: {file: TABLE, period: T}}`` (``inlet: Q``)
  or ``pressure {pressure: ...}`` (1.x ``inlet: P``); ``T`` is the table's last
  time (openBF's cardiac period).  Several inlets are allowed (1.x), each with
  its own table and period; the run period is that of the first inlet vessel
  in file order, as in openBF 1.x;
* one end, an outlet: ``windkessel``, ``resistance`` or ``reflection`` (below);
* two or more ends: ``junction``.  openBF couples a conjunction (one vessel
  in, one out) with *total*-pressure continuity ``P + rho u^2/2`` (1.x
  ``solveConjunction``, 2.x ``join_vessels!``), bifurcations (1 in, 2 out) and
  anastomoses (2 in, 1 out) with *static* pressure: ``pressure: total`` for
  1-in/1-out nodes, ``pressure: static`` for all others.

**Outlets.**

* ``R1``, ``R2``, ``Cc`` -> ``windkessel {R1, C: Cc, R2, p_out: Pout}``;
  ``Pout`` defaults to 0 (openBF up to 1.5 hard-codes 0 and ignores ``Pout``).
* ``R2`` absent (2.x: or 0): the file gives the *total* peripheral resistance
  ``R_T`` in ``R1`` (the convention of Alastruey 2007 and Matthys 2007 and of
  openBF 1.x's ``outlet: wk2``): ``R1 = Z0``, ``R2 = R_T - Z0`` with ``Z0 = rho
  c0 / A0`` the characteristic impedance of the converted vessel's distal end,
  ``c0 = sqrt(beta sqrt(A0) / (2 rho))`` (:func:`characteristic_impedance`).
  openBF 2.x instead keeps ``R1`` and sets ``R2 = R1 - Z0`` (total ``2 R1 -
  Z0``); ``strict_openbf=True`` reproduces that.
* ``R1`` absent but ``R2`` given (1.x ``wk3``): ``R1 = Z0``.
* a compliance whose time constant ``R_T Cc`` is below 1e-3 of the period is a
  placeholder for a purely resistive outlet (Matthys 2007: ``Cc = 1e-13``,
  ``R_T Cc ~ 3e-4 s``): ``resistance {R: R_T, p_out}``.
* ``inlet_impedance_matching: true`` (2.x: openBF resets ``R1`` to the
  impedance of the current outlet area every step): ``R1 = Z0`` of the
  reference area, ``R2 = R1 + R2 - Z0``.
* ``Rt`` (``outlet: reflection``; 2.x when ``R1`` is 0) -> ``reflection
  {coefficient: Rt}``; 2.x default ``Rt = 0`` (non-reflecting).
* openBF starts a windkessel's capacitor at ``P_c = 0``; the converted one
  starts at the pressure of its vessel end (vesselnet's default), which only
  changes the transient.

**Checked against openBF.** With the networks of ``networks/openbf/`` (openBF
1.5's regression cases), vesselnet's last cycle matches openBF's ``.last``
files at mid-vessel to 0.3-1.5 % of the pulse pressure, and ADAN56 to a
median 0.44 % of the peak pressure (``networks/openbf/README.md``).

**Keys.** Unknown keys raise :class:`~vesselnet.errors.ConfigError` listing
every one (with ``file:line`` when read from a file); so do missing or invalid
values.  Read without a vesselnet counterpart: ``write_results``, ``jump``
(used for ``save_at``), ``convergence tolerance``, ``inlet number``,
``to_save``, ``initial_pressure`` (ignored by openBF too).  Accepted only at
their default (vesselnet has no visco-elastic wall): ``phi: 0``,
``visco-elastic: false``, ``initial_flow: 0``.  The misspelt ``gamma profile``
is read as the profile the author meant, though openBF itself ignores it
(``strict_openbf=True`` ignores it too).

>>> import tempfile, pathlib
>>> d = pathlib.Path(tempfile.mkdtemp())
>>> _ = (d / "q.dat").write_text("0.0 1e-6\n0.5 2e-6\n1.0 1e-6\n")
>>> net = convert_mapping({
...     "project name": "tube", "blood": {"rho": 1060.0, "mu": 0.004},
...     "solver": {"Ccfl": 0.9, "cycles": 3, "convergence tolerance": 1.0},
...     "network": [{"label": "a", "sn": 1, "tn": 2, "L": 0.1, "R0": 0.01, "E": 4e5,
...                  "h0": 1e-3, "inlet": "Q", "inlet file": "q.dat", "inlet number": 1,
...                  "outlet": "reflection", "Rt": 0.0}]}, source_dir=d)
>>> v = net["vessels"][0]
>>> v["radius"], round(v["wall"]["beta"]), v["cells"], v["friction"]
(0.01, 3009011, 100, {'profile': 9.0})
>>> net["nodes"]["n1"]
{'type': 'inflow', 'flow': {'file': 'q.dat', 'period': 1.0}}
>>> net["nodes"]["n2"]
{'type': 'reflection', 'coefficient': 0.0}
>>> net["run"]["t_end"], len(net["run"]["save_at"])
(3.0, 100)
"""

from __future__ import annotations

import difflib
import math
import os
import re
import shutil
import textwrap
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ...errors import ConfigError, Problem
from ...io.strict_yaml import format_path
from ..openbf_dialects import (DEFAULT_MAX_CYCLES, DIALECTS, INLET_CODES, OUTLET_CODES,
                              detect_dialect, periodic_from_tolerance, resolve_table)

__all__ = [
    "convert_mapping",
    "convert_file",
    "read_model",
    "detect_version",
    "wall_thickness",
    "characteristic_impedance",
    "dump_network",
    "SHIPPED_NETWORKS",
    "regenerate_shipped",
    "read_positions",
    "converged_cycles",
]

#: Constants of openBF's empirical wall-thickness law ``h = R (a e^{bR} + c e^{dR})`` [-, 1/m].
WALL_LAW = (0.2802, -505.3, 0.1324, -11.14)

#: ``1 - nu^2`` of openBF's tube law (incompressible wall, Poisson ratio 1/2).
_ONE_MINUS_NU2 = 0.75

#: A windkessel whose ``R_T * C`` is below this fraction of the period is a resistance.
PLACEHOLDER_COMPLIANCE_FRACTION = 1e-3

# --------------------------------------------------------------------------- keys

_TOP_KEYS = {
    "project name": "name of the project (1.x)",
    "project_name": "name of the project (2.x)",
    "inlet_file": "inlet table (2.x)",
    "write_results": "quantities openBF writes (not used)",
    "blood": "blood properties",
    "solver": "solver settings",
    "network": "list of vessels",
}
_BLOOD_KEYS = {"rho": "density [kg/m^3]", "mu": "dynamic viscosity [Pa s]"}
_SOLVER_KEYS = {
    "Ccfl": "Courant number",
    "cycles": "maximum number of cardiac cycles",
    "jump": "samples per cycle in openBF's output",
    "convergence tolerance": "openBF's stopping criterion [%] (not used)",
    "convergence_tolerance": "openBF's stopping criterion [%] (not used)",
}
#: Vessel keys: key -> canonical key.
_VESSEL_KEYS = {
    "label": "label", "sn": "sn", "tn": "tn", "L": "L", "E": "E",
    "R0": "R0", "Rp": "Rp", "Rd": "Rd", "h0": "h0", "M": "M", "Pext": "Pext", "Pout": "Pout",
    "gamma_profile": "gamma_profile", "gamma profile": "gamma profile",
    "inlet": "inlet", "inlet file": "inlet file", "inlet_file": "inlet file",
    "inlet number": "inlet number", "inlet_number": "inlet number",
    "outlet": "outlet", "Rt": "Rt", "R1": "R1", "R2": "R2", "Cc": "Cc",
    "inlet_impedance_matching": "inlet_impedance_matching", "to_save": "to_save",
    "phi": "phi", "visco-elastic": "visco-elastic",
    "initial_pressure": "initial_pressure", "initial_flow": "initial_flow",
}
#: Keys accepted only at their default value: key -> (default, why).
_DEFAULT_ONLY = {
    "phi": (0.0, "vesselnet has no visco-elastic wall"),
    "visco-elastic": (False, "vesselnet has no visco-elastic wall"),
    "initial_flow": (0.0, "a non-zero initial flow is not converted"),
}
_OUTLETS = ("wk3", "wk2", "reflection")
_INLETS = ("Q", "P")
_LAW_RADIUS = ("mean", "proximal")


def _allowed(keys) -> str:
    return "openBF keys: " + ", ".join(keys)


# --------------------------------------------------------------------------- physics

def wall_thickness(radius: float) -> float:
    """openBF's empirical wall thickness ``h = R (a e^{bR} + c e^{dR})`` [m].

    >>> round(wall_thickness(0.0075824225) * 1e3, 4)  # bifurcation case, parent
    0.9687
    >>> round(wall_thickness(0.01595) * 1e3, 4)       # ADAN56 aortic arch I at Rp
    1.7694
    """
    a, b, c, d = WALL_LAW
    return radius * (a * math.exp(b * radius) + c * math.exp(d * radius))


def _beta(young_modulus: float, thickness: float, radius: float) -> float:
    """vesselnet ``beta = (4/3) sqrt(pi) E h0 / A0`` of openBF's tube law [Pa/m]."""
    return math.sqrt(math.pi) * young_modulus / _ONE_MINUS_NU2 * thickness / (math.pi * radius**2)


def characteristic_impedance(beta: float, radius: float, density: float) -> float:
    """``Z0 = rho c0 / A0`` with ``c0 = sqrt(beta sqrt(A0) / (2 rho))`` [Pa s/m^3].

    ``beta`` in vesselnet's form ``p = p_ref + beta (sqrt(A) - sqrt(A0))``.

    >>> b = _beta(700e3, 0.3e-3, 3.0e-3)   # Boileau CCA at the diastolic reference
    >>> round(b / 1e7, 6), round(characteristic_impedance(b, 3.0e-3, 1060.0) / 1e8, 4)
    (1.755256, 2.4875)
    """
    A0 = math.pi * radius**2
    c0 = math.sqrt(beta * math.sqrt(A0) / (2.0 * density))
    return density * c0 / A0


# --------------------------------------------------------------------------- reading

def read_model(path) -> tuple[dict, dict]:
    """Read an openBF YAML model: ``(data, lines)``.

    Duplicate keys are rejected and ``1e4``/``500.e3`` are read as numbers;
    ``lines`` maps key paths such as ``("network", 2, "R0")`` to 1-based lines.

    Raises
    ------
    ConfigError
        If the file cannot be read or is not valid YAML.
    """
    from ...io.strict_yaml import load_located

    file = os.fspath(path)
    try:
        text = Path(file).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or str(exc)
        raise ConfigError([Problem("", f"cannot read the openBF model: {reason}",
                                   "a readable UTF-8 YAML file", file)]) from None
    problems: list[Problem] = []
    data, lines = load_located(text, file, problems=problems)
    if problems:
        raise ConfigError(problems)
    return data, dict(lines)


def detect_version(model: Mapping) -> str:
    """``"1"`` for openBF 1.x keys (with spaces), ``"2"`` for 2.x keys (underscores).

    >>> detect_version({"project name": "x"}), detect_version({"project_name": "x"})
    ('1', '2')
    """
    if not isinstance(model, Mapping):
        return "2"
    if "project name" in model:
        return "1"
    if "project_name" in model or "inlet_file" in model:
        return "2"
    solver = model.get("solver")
    if isinstance(solver, Mapping):
        if "convergence tolerance" in solver:
            return "1"
        if "convergence_tolerance" in solver:
            return "2"
    net = model.get("network")
    if isinstance(net, list) and any(isinstance(v, Mapping) and ("inlet" in v or "inlet file" in v)
                                     for v in net):
        return "1"
    return "2"


def _read_table(path: Path):
    """Rows ``[(t, value), ...]`` of an openBF inlet table, whether the file is
    already a plain two-column table vesselnet reads as is, and the (1-based)
    data rows dropped because their time does not increase.

    openBF interpolates linearly on the first interval ``[t_i, t_i+1]`` that
    holds ``t``; a row that steps back in time (digitised waveforms have a
    few) is then only an interpolation anchor just after the previous row.
    Dropping it gives a table of increasing times that differs from openBF's
    lookup only between those two rows.
    """
    text = path.read_text(encoding="utf-8")
    rows = []
    plain = True
    for lineno, line in enumerate(text.splitlines(), 1):
        body = line.split("#", 1)[0].strip()
        if not body:
            continue
        fields = [f for f in re.split(r"[\s,;]+", body) if f]
        try:
            numbers = [float(f) for f in fields]
        except ValueError:
            raise ValueError(f"{path}:{lineno}: not a row of numbers: {line.strip()!r}") from None
        if len(numbers) < 2:
            raise ValueError(f"{path}:{lineno}: needs two columns (t, value), got {len(numbers)}")
        if len(numbers) != 2 or ";" in body:
            plain = False
        rows.append((numbers[0], numbers[1]))
    if len(rows) < 2:
        raise ValueError(f"{path}: an inlet table needs at least 2 rows, got {len(rows)}")
    kept, dropped = [rows[0]], []
    for k, row in enumerate(rows[1:], 2):
        if row[0] > kept[-1][0]:
            kept.append(row)
        else:
            dropped.append(k)
    if dropped:
        plain = False
    if len(kept) < 2:
        raise ValueError(f"{path}: an inlet table needs at least 2 increasing times")
    return kept, plain, dropped


# --------------------------------------------------------------------------- conversion

@dataclass
class _Vessel:
    index: int
    label: str
    sn: int
    tn: int
    L: float
    E: float
    Rp: float
    Rd: float
    h0: float | None
    M: int | None
    Pext: float
    gamma: float
    raw: dict
    h: float = 0.0
    tapered: bool = False


@dataclass
class _Inlet:
    vessel: _Vessel
    kind: str          # "Q" or "P"
    ref: str           # the path as written in the model
    path: Path         # resolved source path
    rows: list
    plain: bool

    @property
    def period(self) -> float:
        return self.rows[-1][0]


@dataclass
class _Result:
    mapping: dict
    inlets: list = field(default_factory=list)


class _Converter:
    def __init__(self, model, *, name, source_dir, version, strict_openbf, vessel_overrides,
                 description, source, cycles, ignore_keys, wall_law_radius, lines, file,
                 vessel_names=None, node_positions=None, run_options=None, dialect=None,
                 until_periodic=None):
        self.model = model
        self.name = name
        self.source_dir = Path(source_dir) if source_dir is not None else Path.cwd()
        self.strict = bool(strict_openbf)
        self.overrides = dict(vessel_overrides or {})
        self.description = description
        self.source = source
        self.cycles = cycles
        self.ignore = set(ignore_keys or ())
        self.vessel_names = vessel_names
        self.positions = dict(node_positions or {})
        self.run_options = dict(run_options or {})
        self.lines = lines or {}
        self.file = file or "<openBF model>"
        self.problems: list[Problem] = []
        self.notes: list[str] = []
        if dialect is None:
            dialect = (detect_dialect(model) if version is None
                       else {"1": "openbf-1", "2": "openbf-2"}.get(str(version), "?"))
        if dialect not in DIALECTS:
            raise ValueError(f"dialect must be one of {tuple(DIALECTS)}, not {dialect!r}")
        self.dialect = DIALECTS[dialect]
        self.until_periodic = (self.dialect.until_periodic if until_periodic is None
                               else bool(until_periodic))
        self.version = str(version) if version is not None else self.dialect.version
        if self.version not in ("1", "2"):
            raise ValueError(f"version must be '1' or '2', not {version!r}")
        self.law_radius = wall_law_radius or ("mean" if self.version == "1" else "proximal")
        if self.law_radius not in _LAW_RADIUS:
            raise ValueError(f"wall_law_radius must be one of {_LAW_RADIUS}, "
                             f"not {wall_law_radius!r}")

    # -- problems ------------------------------------------------------------
    def add(self, path, message, allowed=""):
        line = None
        for k in range(len(path), -1, -1):
            line = self.lines.get(tuple(path[:k]))
            if line is not None:
                break
        self.problems.append(Problem(format_path(path), message, allowed, self.file, line))

    def unknown(self, mapping, path, keys, where):
        for key in mapping:
            if key in keys or key in self.ignore:
                continue
            close = difflib.get_close_matches(str(key), list(keys), n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            if self.dialect.codes:
                self.add(path + (key,), f"unknown key {key!r} in {where} of a "
                         f"{self.dialect.label} model{hint}",
                         "keys: " + ", ".join(keys))
            else:
                self.add(path + (key,), f"unknown openBF key {key!r} in {where}{hint}",
                         _allowed(keys))

    def number(self, m, key, path, *, required=False, default=None, positive=False,
               minimum=None):
        value = m.get(key)
        if value is None:
            if required:
                self.add(path + (key,), f"missing required key {key!r}", "a number")
            return default
        if isinstance(value, str):
            try:
                value = float(value)
            except ValueError:
                pass
        if isinstance(value, bool) or not isinstance(value, (int, float)) \
                or not math.isfinite(float(value)):
            self.add(path + (key,), f"{key} must be a finite number, got {value!r}", "a number")
            return default
        value = float(value)
        if positive and not value > 0:
            self.add(path + (key,), f"{key} must be > 0, got {value!r}", "a number > 0")
            return default
        if minimum is not None and value < minimum:
            self.add(path + (key,), f"{key} must be >= {minimum}, got {value!r}",
                     f"a number >= {minimum}")
            return default
        return value

    def integer(self, m, key, path, *, required=False):
        value = self.number(m, key, path, required=required)
        if value is None:
            return None
        if value != int(value):
            self.add(path + (key,), f"{key} must be an integer, got {m.get(key)!r}", "an integer")
            return None
        return int(value)

    # -- the model -------------------------------------------------------------
    def run(self) -> _Result:
        model = self.model
        if not isinstance(model, Mapping):
            raise ConfigError([Problem("", f"an openBF model must be a mapping, got "
                                       f"{type(model).__name__}", "a mapping with the keys "
                                       + ", ".join(_TOP_KEYS), self.file)])
        d = self.dialect
        self.unknown(model, (), {**_TOP_KEYS, **d.top}, "the model")
        project = model.get("project name", model.get("project_name", model.get("proj_name")))
        if project is not None and not isinstance(project, str):
            project = str(project)
        blood = self.section(model, "blood", _BLOOD_KEYS, required=True)
        solver = self.section(model, "solver", {**_SOLVER_KEYS, **d.solver})
        rho = self.number(blood, "rho", ("blood",), required=True, positive=True)
        mu = self.number(blood, "mu", ("blood",), required=True, minimum=0.0)
        ccfl = self.number(solver, "Ccfl", ("solver",), default=0.9)
        cycles = self.number(solver, "cycles", ("solver",), default=None, positive=True)
        jump = self.integer(solver, "jump", ("solver",))
        if jump is None and "num_snapshots" in solver:
            jump = self.integer(solver, "num_snapshots", ("solver",))
        jump = 100 if jump is None else jump
        if jump < 2:
            self.add(("solver", "jump"), f"jump must be >= 2, got {jump}", "an integer >= 2")
            jump = 100
        if self.cycles is not None:
            if cycles is not None and float(self.cycles) != cycles:
                self.notes.append(f"run length {int(self.cycles)} cycles instead of the "
                                  f"model's cycles = {cycles:g}")
            cycles = float(self.cycles)
        elif cycles is None and self.until_periodic:
            cycles = float(DEFAULT_MAX_CYCLES)
            self.notes.append(f"the model gives no cycles: at most {DEFAULT_MAX_CYCLES}")
        elif cycles is None:
            self.add(("solver", "cycles"), "missing required key 'cycles'",
                     "the number of cardiac cycles to run (or convert with cycles=N, "
                     "--cycles N)")
        elif cycles != int(cycles):
            self.add(("solver", "cycles"), f"cycles must be an integer, got {cycles!r}",
                     "an integer >= 1")

        if self.until_periodic:
            self.periodic(solver, jump)
        network = model.get("network")
        vessels = self.vessels(network)
        if len(vessels) != (len(network) if isinstance(network, list) else -1):
            raise ConfigError(self.problems)  # the topology is unknown: stop here

        ends = self.topology(vessels)
        self.failed_inlets: set[int] = set()
        inlets = self.inlets(model, vessels, project, ends)
        period = inlets[0].period if inlets else None
        self.walls(vessels)
        nodes = self.nodes(vessels, ends, inlets, rho, period)
        self.place(nodes)
        if self.problems:
            raise ConfigError(self.problems)

        name = self.name or project or "openbf-model"
        cycles = int(cycles)
        t_end = _clean(cycles * period)
        save_at = [_clean((cycles - 1) * period + k * period / (jump - 1)) for k in range(jump)]
        save_at[-1] = t_end
        pressures = [v.Pext for v in vessels]
        p0 = max(set(pressures), key=pressures.count)
        mapping = {
            "name": name,
            "description": self.describe(name, project, vessels, nodes, cycles, period),
            "units": "si",
            "blood": {"density": rho, "viscosity": mu},
            "initial": {"pressure": p0, "velocity": 0.0},
            "vessels": [self.vessel(v, p0) for v in vessels],
            "nodes": nodes,
            "solver": {"order": 1, "cfl": ccfl if 0.0 < ccfl <= 1.0 else 0.9},
            "run": {"cycles": cycles, "period": period, "t_end": t_end, "save_at": save_at,
                    **self.run_options},
        }
        names = [v["name"] for v in mapping["vessels"]]
        if len(set(names)) != len(names):
            raise ValueError("vessel_names gives two vessels the same name: "
                             + ", ".join(sorted({n for n in names if names.count(n) > 1})))
        return _Result(mapping, inlets)

    def periodic(self, solver, jump):
        """``run.until_periodic`` from the model's convergence tolerance."""
        if "until_periodic" in self.run_options:
            return
        tol = None
        for key in ("conv_tol", "convergence tolerance", "convergence_tolerance"):
            if key in solver:
                tol = self.number(solver, key, ("solver",), positive=True)
                break
        else:
            tol = 1.0
            self.notes.append("the model gives no convergence tolerance: 1 mmHg")
        if tol is None:
            return
        self.run_options["until_periodic"] = periodic_from_tolerance(tol, jump, self.version)
        self.run_options.setdefault("save_at", [])
        new = self.run_options["until_periodic"]["tolerance"]
        if self.version == "2":
            self.notes.append(f"convergence tolerance {tol:g} % (openBF 2.x: largest relative "
                              f"change of the mid-vessel pressure) -> until_periodic tolerance "
                              f"{new:g} (relative to the pulse pressure)")
        else:
            self.notes.append(f"convergence tolerance {tol:g} mmHg (openBF's L2 norm over {jump} "
                              f"samples of the mid-vessel pressure) -> until_periodic tolerance "
                              f"{new:g} (relative to the pulse pressure; implies openBF's "
                              f"criterion up to 40 mmHg of pulse pressure)")

    def place(self, nodes):
        """Add ``position: [x, y]`` from ``node_positions`` (keys ``n<k>``) to the nodes."""
        unknown = sorted(set(self.positions) - set(nodes))
        if unknown:
            raise ValueError("node_positions names nodes the model does not have: "
                             + ", ".join(unknown))
        for name, xy in self.positions.items():
            nodes[name]["position"] = [float(c) for c in xy]

    def section(self, model, key, keys, required=False):
        value = model.get(key)
        if value is None:
            if required:
                self.add((key,), f"missing required section {key!r}",
                         "a mapping with " + ", ".join(keys))
            return {}
        if not isinstance(value, Mapping):
            self.add((key,), f"{key} must be a mapping", "a mapping with " + ", ".join(keys))
            return {}
        self.unknown(value, (key,), keys, f"section {key!r}")
        return value

    # -- vessels -----------------------------------------------------------------
    def vessels(self, network):
        if network is None:
            self.add(("network",), "missing required section 'network'", "a list of vessels")
            return []
        if not isinstance(network, list) or not network:
            self.add(("network",), "network must be a non-empty list of vessels",
                     "a list of vessels")
            return []
        labels = [v.get("label") for v in network if isinstance(v, Mapping)]
        for key in self.overrides:
            if key != "*" and key not in labels:
                raise ValueError(f"vessel_overrides names {key!r}, which is not a vessel label "
                                 f"of the model")
        out = []
        seen: dict[str, int] = {}
        pairs: dict[tuple, str] = {}
        for i, raw in enumerate(network):
            path = ("network", i)
            if not isinstance(raw, Mapping):
                self.add(path, "a vessel must be a mapping", "a mapping of openBF vessel keys")
                continue
            v = self.vessel_in(i, raw, path)
            if v is None:
                continue
            if v.label in seen:
                self.add(path + ("label",), f"label {v.label!r} is already used by "
                         f"network[{seen[v.label]}]", "unique vessel labels")
            seen.setdefault(v.label, i)
            if (v.sn, v.tn) in pairs:
                self.add(path, f"vessels {pairs[(v.sn, v.tn)]!r} and {v.label!r} both join "
                         f"nodes {v.sn} -> {v.tn}; openBF keeps only one of them",
                         "at most one vessel per pair of nodes")
            pairs.setdefault((v.sn, v.tn), v.label)
            out.append(v)
        return out

    def vessel_in(self, i, raw, path):
        raw = dict(raw)
        label = raw.get("label")
        changes = {**self.overrides.get("*", {}), **self.overrides.get(label, {})}
        for key, value in changes.items():
            old = raw.get(key)
            if value is None:
                raw.pop(key, None)
            else:
                raw[key] = value
            if old != value:
                self.notes.append(f"{label}: {key} {_fmt_value(old)} -> {_fmt_value(value)}")
        self.unknown(raw, path, _VESSEL_KEYS, f"vessel {label!r}" if label else f"network[{i}]")
        canon: dict[str, Any] = {}
        for key, value in raw.items():
            if key in _VESSEL_KEYS:
                c = _VESSEL_KEYS[key]
                if c in canon:
                    self.add(path + (key,), f"{key!r} repeats another spelling of {c!r}",
                             "one spelling per key")
                canon[c] = value
        for key, (default, why) in _DEFAULT_ONLY.items():
            value = canon.get(key)
            if value is not None and value != default:
                self.add(path + (key,), f"{key}: {value!r} is not supported ({why})",
                         f"{key}: {default!r} or no {key!r} key")
        if label is None:
            self.add(path + ("label",), "missing required key 'label'", "a vessel label")
            return None
        label = str(label)
        sn = self.integer(canon, "sn", path, required=True)
        tn = self.integer(canon, "tn", path, required=True)
        L = self.number(canon, "L", path, required=True, positive=True)
        E = self.number(canon, "E", path, required=True, positive=True)
        R0 = self.number(canon, "R0", path, positive=True)
        Rp = self.number(canon, "Rp", path, positive=True)
        Rd = self.number(canon, "Rd", path, positive=True)
        if self.version == "1":
            if R0 is not None:
                Rp = Rd = R0
            elif Rp is None or Rd is None:
                self.add(path, f"vessel {label!r} needs R0, or Rp and Rd", "R0 or Rp, Rd [m]")
        else:
            Rp = Rp if Rp is not None else R0
            Rd = Rd if Rd is not None else Rp
            if Rp is None:
                self.add(path, f"vessel {label!r} needs R0 or Rp", "R0 or Rp [, Rd] [m]")
        h0 = self.number(canon, "h0", path, minimum=0.0)
        if h0 == 0.0:  # openBF: h0 = 0 means "use the wall law"
            h0 = None
        M = self.integer(canon, "M", path)
        Pext = self.number(canon, "Pext", path, default=0.0)
        gamma = self.gamma(canon, path, label)
        if sn is not None and tn is not None and sn == tn:
            self.add(path + ("tn",), f"vessel {label!r} starts and ends at node {sn}",
                     "sn != tn")
        if None in (sn, tn, L, E, Rp, Rd, gamma):
            return None
        return _Vessel(i, label, sn, tn, L, E, Rp, Rd, h0, M, Pext, gamma, canon)

    def gamma(self, canon, path, label):
        default = 9.0 if self.version == "1" else 2.0
        right = self.number(canon, "gamma_profile", path, minimum=-2.0)
        wrong = self.number(canon, "gamma profile", path, minimum=-2.0)
        if right is not None:
            return right
        if wrong is not None:
            if self.strict:
                self.note_once("gamma", f"the key 'gamma profile' is ignored as openBF ignores it "
                               f"(it reads 'gamma_profile'): profile {default:g}")
                return default
            self.note_once("gamma", f"the misspelt key 'gamma profile' ({wrong:g}) is used as "
                           f"the friction profile; openBF reads only 'gamma_profile' and so ran "
                           f"this model with its default {default:g}")
            return wrong
        return default

    def note_once(self, tag, text):
        tag = f"[{tag}]"
        if not any(n.startswith(tag) for n in self.notes):
            self.notes.append(tag + " " + text)

    def walls(self, vessels):
        for v in vessels:
            if self.strict and self.version == "2" and v.Rp != v.Rd:
                self.note_once("taper", "tapered vessels are uniform with radius Rp, as openBF "
                               "2.x computes them (strict_openbf)")
                v.Rd = v.Rp
            v.tapered = v.Rp != v.Rd
            if v.h0 is not None:
                v.h = v.h0
            else:
                R = 0.5 * (v.Rp + v.Rd) if self.law_radius == "mean" else v.Rp
                v.h = wall_thickness(R)

    def vessel(self, v: _Vessel, p0: float) -> dict:
        out: dict[str, Any] = {"name": self.vessel_name(v.label), "from": f"n{v.sn}",
                               "to": f"n{v.tn}",
                               "length": v.L}
        if v.tapered:
            out["radius"] = {"proximal": v.Rp, "distal": v.Rd}
            out["wall"] = {"young_modulus": v.E / _ONE_MINUS_NU2, "thickness": v.h}
        else:
            out["radius"] = v.Rp
            out["wall"] = {"beta": _beta(v.E, v.h, v.Rp)}
        out["cells"] = max(5, v.M or 5, math.ceil(v.L * 1e3))
        if v.Pext != 0.0:
            out["reference_pressure"] = v.Pext
        if v.Pext != p0:
            out["initial"] = {"pressure": v.Pext}
        out["friction"] = {"profile": v.gamma}
        return out

    def vessel_name(self, label: str) -> str:
        """The vessel name for an openBF label (``vessel_names``; default the label)."""
        names = self.vessel_names
        if names is None:
            return label
        if callable(names):
            return str(names(label))
        return str(names.get(label, label))

    # -- topology ----------------------------------------------------------------
    def topology(self, vessels):
        ends: dict[int, list] = {}
        for v in vessels:
            ends.setdefault(v.sn, []).append((v, +1))
            ends.setdefault(v.tn, []).append((v, -1))
        return dict(sorted(ends.items()))

    def inlets(self, model, vessels, project, ends):
        found = []
        if self.version == "1":
            for v in vessels:
                kind = v.raw.get("inlet")
                path = ("network", v.index)
                if self.dialect.codes and isinstance(kind, int) and not isinstance(kind, bool):
                    kind = INLET_CODES.get(kind, "P")
                if kind is None:
                    for key in ("inlet file", "inlet number"):
                        if key in v.raw:
                            self.add(path, f"vessel {v.label!r} has {key!r} but no 'inlet'",
                                     "inlet: Q (or P) with 'inlet file'")
                    continue
                if kind not in _INLETS:
                    self.add(path + ("inlet",), f"unknown inlet type {kind!r}",
                             "inlet: Q (flow) or P (pressure); jaxFlowSim: 1 (flow) or "
                             "0 (pressure)")
                    self.failed_inlets.add(v.sn)
                    continue
                ref = v.raw.get("inlet file")
                if ref is None:
                    self.add(path, f"inlet vessel {v.label!r} has no 'inlet file'",
                             "'inlet file': a two-column table t [s], value")
                    continue
                found.append(self.inlet(v, kind, str(ref), path + ("inlet file",)))
                if found[-1] is None:
                    self.failed_inlets.add(v.sn)
        else:
            for v in vessels:
                if "inlet" in v.raw and v.raw["inlet"] not in (None, "Q"):
                    self.add(("network", v.index, "inlet"), f"openBF 2.x imposes a flow at node 1;"
                             f" inlet {v.raw['inlet']!r} is not supported", "inlet: Q")
            starts = [v for v in vessels if v.sn == 1]
            if not starts:
                self.add(("network",), "no vessel starts at node 1, where openBF 2.x imposes "
                         "the inlet", "a vessel with sn: 1")
            for v in starts:
                ref, where = v.raw.get("inlet file"), ("network", v.index, "inlet file")
                if ref is None:
                    ref, where = model.get("inlet_file"), ("inlet_file",)
                if ref is None:
                    if project is None:
                        self.add(("inlet_file",), "no 'inlet_file' and no 'project_name' to "
                                 "derive it from", "inlet_file: PATH")
                        continue
                    ref = f"{project}_inlet.dat"
                found.append(self.inlet(v, "Q", str(ref), where))
                if found[-1] is None:
                    self.failed_inlets.add(v.sn)
        found = [f for f in found if f is not None]
        if not found and not self.problems and not self.failed_inlets:
            self.add(("network",), "the model has no inlet", "an inlet vessel")
        for inl in found:
            n = len(ends[inl.vessel.sn])
            if n != 1:
                self.add(("network", inl.vessel.index), f"the inlet node {inl.vessel.sn} of "
                         f"vessel {inl.vessel.label!r} joins {n} vessel ends",
                         "an inlet node with one vessel end")
        return found

    def inlet(self, v, kind, ref, path):
        src, tried = resolve_table(ref, self.source_dir)
        if src is None:
            self.add(path, f"inlet table {ref!r} of vessel {v.label!r} not found (looked in "
                     f"the model's folder and its ancestors: {tried[0]}"
                     f"{f' ... {tried[-1]}' if len(tried) > 1 else ''})",
                     "a two-column table t [s], value")
            return None
        if src != self.source_dir / ref:
            ref = os.path.relpath(src, self.source_dir)
        try:
            rows, plain, dropped = _read_table(src)
        except FileNotFoundError:
            self.add(path, f"inlet table {ref!r} of vessel {v.label!r} not found "
                     f"(looked for {src})", "a two-column table t [s], value")
            return None
        except (OSError, UnicodeDecodeError, ValueError) as exc:
            self.add(path, f"inlet table {ref!r} of vessel {v.label!r}: {exc}",
                     "a two-column table t [s], value")
            return None
        if dropped:
            self.notes.append(f"inlet table {src.name}: dropped data rows "
                              f"{', '.join(map(str, dropped))}, whose times do not increase")
        if rows[0][0] != 0.0:
            self.add(path, f"inlet table {ref!r} starts at t = {rows[0][0]!r}; openBF expects "
                     f"one cycle from t = 0 to the period", "a table starting at t = 0")
            return None
        return _Inlet(v, kind, ref, src, rows, plain)

    # -- nodes -------------------------------------------------------------------
    def nodes(self, vessels, ends, inlets, rho, period):
        by_node = {inl.vessel.sn: inl for inl in inlets}
        nodes: dict[str, dict] = {}
        for node, node_ends in ends.items():
            name = f"n{node}"
            if node in self.failed_inlets:
                continue
            if node in by_node:
                inl = by_node[node]
                signal = {"file": inl.ref, "period": inl.period}
                nodes[name] = ({"type": "inflow", "flow": signal} if inl.kind == "Q"
                               else {"type": "pressure", "pressure": signal})
                continue
            if len(node_ends) == 1:
                v, orient = node_ends[0]
                if orient > 0:
                    self.add(("network", v.index, "sn"), f"vessel {v.label!r} starts at node "
                             f"{node}, which no other vessel reaches and which is not an inlet",
                             "an inlet vessel, or a node shared with another vessel")
                    continue
                spec = self.outlet(v, rho, period)
                if spec is not None:
                    nodes[name] = spec
                continue
            n_in = sum(1 for _, o in node_ends if o < 0)
            n_out = len(node_ends) - n_in
            total = n_in == 1 and n_out == 1
            nodes[name] = {"type": "junction", "pressure": "total" if total else "static"}
        for v in vessels:
            if "outlet" in v.raw and len(ends[v.tn]) != 1:
                self.add(("network", v.index, "outlet"), f"vessel {v.label!r} has an outlet, "
                         f"but its end node {v.tn} joins other vessels", "outlets at terminal "
                         "nodes only")
        return nodes

    def outlet(self, v: _Vessel, rho: float, period: float):
        path = ("network", v.index)
        raw = v.raw
        kind = raw.get("outlet")
        if self.dialect.codes and isinstance(kind, int) and not isinstance(kind, bool):
            kind = OUTLET_CODES.get(kind, kind)
        if kind is None and self.dialect.codes and "Rt" in raw:
            kind = "reflection"
        if kind is not None and kind not in _OUTLETS:
            self.add(path + ("outlet",), f"unknown outlet type {kind!r}",
                     "outlet: " + " | ".join(_OUTLETS) + "; jaxFlowSim: "
                     + ", ".join(f"{c} ({k})" for c, k in OUTLET_CODES.items()))
            return None
        R1 = self.number(raw, "R1", path, minimum=0.0)
        R2 = self.number(raw, "R2", path)
        Cc = self.number(raw, "Cc", path, minimum=0.0)
        Rt = self.number(raw, "Rt", path)
        Pout = self.number(raw, "Pout", path, default=0.0)
        if kind is None:
            if self.version == "1":
                self.add(path, f"vessel {v.label!r} ends at the terminal node {v.tn} without "
                         f"an 'outlet' (openBF 1.x would leave it without a condition)",
                         "outlet: " + " | ".join(_OUTLETS))
                return None
            kind = "wk3" if R1 else "reflection"
        if Pout and self.version == "1":
            self.note_once("pout", "Pout is used as the windkessel's p_out; openBF up to 1.5 "
                           "ignores it (venous pressure 0)")
        if kind == "reflection":
            if Rt is None:
                if self.version == "1":
                    self.add(path, f"reflection outlet of {v.label!r} needs 'Rt'",
                             "Rt: reflection coefficient in [-1, 1]")
                    return None
                Rt = 0.0
            return {"type": "reflection", "coefficient": Rt}
        if Cc is None or not Cc > 0:
            self.add(path + ("Cc",), f"windkessel outlet of {v.label!r} needs 'Cc' > 0",
                     "Cc: peripheral compliance [m^3/Pa]")
            return None
        beta_d = math.sqrt(math.pi) * v.E / _ONE_MINUS_NU2 * v.h / (math.pi * v.Rd**2)
        Z0 = characteristic_impedance(beta_d, v.Rd, rho)
        if kind == "wk2":
            if R1 is None:
                self.add(path, f"wk2 outlet of {v.label!r} needs 'R1' (the total resistance)",
                         "R1 [Pa s/m^3]")
                return None
            R_T = R1
            R1, R2 = Z0, R_T - Z0
            self.note_once("wk2", "wk2 outlets: R1 = Z0, R2 = R_T - Z0 (openBF 1.x)")
        else:
            if not R2:
                R2 = None
            if R1 is None and R2 is None:
                self.add(path, f"windkessel outlet of {v.label!r} needs 'R1'",
                         "R1 [, R2] [Pa s/m^3], Cc [m^3/Pa]")
                return None
            if R1 is None:
                if self.strict:
                    self.add(path, f"windkessel outlet of {v.label!r} has no 'R1' (openBF fails "
                             "or uses a reflection)", "R1 [Pa s/m^3]")
                    return None
                R1 = Z0
                self.note_once("r1", "windkessels without R1: R1 = Z0, the characteristic "
                               "impedance of the vessel's distal end")
            elif R2 is None:
                if self.strict:
                    if self.version == "1":
                        self.add(path, f"wk3 outlet of {v.label!r} needs 'R2' in openBF 1.x",
                                 "R2 [Pa s/m^3]")
                        return None
                    R2 = R1 - Z0
                    self.note_once("r2", "windkessels without R2: R2 = R1 - Z0, keeping R1, as "
                                   "openBF 2.x does (strict_openbf)")
                else:
                    R_T = R1
                    R1, R2 = Z0, R_T - Z0
                    self.note_once("r2", "windkessels without R2: R1 of the file is the total "
                                   "peripheral resistance R_T; R1 = Z0 (characteristic impedance "
                                   "of the vessel's distal end) and R2 = R_T - Z0, as in the "
                                   "papers (openBF 2.x keeps R1 and sets R2 = R1 - Z0 instead)")
            if raw.get("inlet_impedance_matching") is True:
                R1, R2 = Z0, R1 + R2 - Z0
                self.note_once("iim", "inlet_impedance_matching: R1 = Z0 at the reference area, "
                               "R2 = total - Z0 (openBF updates R1 to the current area every step)")
        if not R2 > 0:
            self.add(path, f"windkessel of {v.label!r}: R2 = {R2:.6g} is not positive (the total "
                     f"resistance does not exceed Z0 = {Z0:.6g} Pa s/m^3)", "R2 > 0")
            return None
        R_T = R1 + R2
        if not self.strict and period is not None \
                and R_T * Cc < PLACEHOLDER_COMPLIANCE_FRACTION * period:
            self.note_once("res", f"windkessels whose R_T C is below "
                           f"{PLACEHOLDER_COMPLIANCE_FRACTION:g} of the period (a placeholder "
                           f"compliance) are resistances R = R_T")
            return {"type": "resistance", "R": R_T, "p_out": Pout}
        return {"type": "windkessel", "R1": R1, "C": Cc, "R2": R2, "p_out": Pout}

    # -- description ---------------------------------------------------------------
    def describe(self, name, project, vessels, nodes, cycles, period):
        kinds = {"inflow": 0, "pressure": 0, "junction total": 0, "junction static": 0,
                 "windkessel": 0, "resistance": 0, "reflection": 0}
        for spec in nodes.values():
            key = spec["type"] + (f" {spec['pressure']}" if spec["type"] == "junction" else "")
            kinds[key] = kinds.get(key, 0) + 1
        words = {"inflow": ("inflow", "inflows"), "pressure": ("pressure inlet", "pressure inlets"),
                 "junction total": ("total-pressure junction", "total-pressure junctions"),
                 "junction static": ("static-pressure junction", "static-pressure junctions"),
                 "windkessel": ("windkessel", "windkessels"),
                 "resistance": ("resistance", "resistances"),
                 "reflection": ("reflecting outlet", "reflecting outlets")}
        listing = ", ".join(f"{n} {words[k][n != 1]}" for k, n in kinds.items() if n)
        tapered = sum(v.tapered for v in vessels)
        where = f" ({self.source})" if self.source else ""
        label = (f"openBF {self.version}.x" if self.dialect.key.startswith("openbf")
                 else self.dialect.label)
        head = (f"{label} model {project or name!r}{where}: {len(vessels)} "
                f"vessel{'s' if len(vessels) != 1 else ''}"
                f"{f' ({tapered} tapered)' if tapered else ''}; nodes: {listing}.")
        law = (f"Tube law p = p_ref + beta (sqrt(A) - sqrt(A0)) with openBF's beta = (4/3) "
               f"sqrt(pi) E h0 / A0; h0 from openBF's wall law at "
               f"{'(Rp+Rd)/2' if self.law_radius == 'mean' else 'Rp'} where not given. "
               f"Run: {cycles} cycles of T = {period:g} s; save_at = the last cycle.")
        if "until_periodic" in self.run_options:
            law = law.replace(f"Run: {cycles} cycles", f"Run: at most {cycles} cycles (until "
                              f"periodic)")
        if "save_at" in self.run_options:
            law = law.replace("; save_at = the last cycle", "")
        parts = [self.description.strip()] if self.description else []
        parts.append(head + " " + law)
        if self.notes:
            parts.append("Conversion notes: " + "; ".join(re.sub(r"^\[\w+\] ", "", n)
                                                          for n in self.notes) + ".")
        return "\n\n".join(parts)


def _clean(x: float) -> float:
    """``x`` rounded to 12 significant digits (removes ``k * T`` round-off)."""
    return float(f"{x:.12g}")


def _fmt_value(x) -> str:
    if x is None:
        return "(absent)"
    return repr(x) if not isinstance(x, float) else f"{x:g}"


def _convert(model, *, name=None, source_dir=None, version=None, strict_openbf=False,
             vessel_overrides=None, description=None, source=None, cycles=None, ignore_keys=(),
             wall_law_radius=None, lines=None, file=None, vessel_names=None,
             node_positions=None, run_options=None, dialect=None,
             until_periodic=None) -> _Result:
    return _Converter(model, name=name, source_dir=source_dir, version=version,
                      strict_openbf=strict_openbf, vessel_overrides=vessel_overrides,
                      description=description, source=source, cycles=cycles,
                      ignore_keys=ignore_keys, wall_law_radius=wall_law_radius, lines=lines,
                      file=file, vessel_names=vessel_names, node_positions=node_positions,
                      run_options=run_options, dialect=dialect,
                      until_periodic=until_periodic).run()


def convert_mapping(model: Mapping, *, name: str | None = None, source_dir=None,
                    version: str | None = None, strict_openbf: bool = False,
                    vessel_overrides: Mapping | None = None, description: str | None = None,
                    source: str | None = None, cycles: int | None = None,
                    ignore_keys=(), wall_law_radius: str | None = None,
                    vessel_names=None, node_positions: Mapping | None = None,
                    run_options: Mapping | None = None, dialect: str | None = None,
                    until_periodic: bool | None = None) -> dict:
    """Convert an openBF model (a mapping as read from its YAML) to a vesselnet network.

    Parameters
    ----------
    model : mapping
        The openBF model (1.x or 2.x keys, see the module docstring).
    name : str, optional
        Network name; default the openBF project name.
    source_dir : path-like, optional
        Folder that the model's inlet-table paths are relative to (the
        model's folder); default the current directory.  The tables are read
        for their period; the returned mapping refers to them by the paths
        written in the model (:func:`convert_file` copies them).
    version : {"1", "2"}, optional
        openBF version of the keys and defaults; detected when not given.
    dialect : {"openbf-1", "openbf-2", "jaxflowsim"}, optional
        The dialect (:mod:`vesselnet.convert.openbf_dialects`); detected from
        the keys when neither it nor ``version`` is given.
    until_periodic : bool, optional
        Stop when the cycles are periodic: the model's convergence tolerance
        becomes ``run.until_periodic`` and ``cycles`` is only a cap.  Default:
        yes for jaxFlowSim (which has no ``cycles``), no for openBF.
    strict_openbf : bool
        Reproduce what openBF computes where it departs from what the model
        describes: a misspelt ``gamma profile`` is ignored, a windkessel
        without ``R2`` keeps ``R1`` with ``R2 = R1 - Z0`` (2.x), 2.x tapered
        vessels are uniform (radius ``Rp``) and no windkessel becomes a
        resistance.  Default ``False``: convert the model as described.
    vessel_overrides : mapping, optional
        ``{label: {openBF key: value}}`` applied to the vessels before the
        conversion (``"*"`` for every vessel; a value ``None`` removes the
        key), e.g. published values replacing the file's.  Each change is
        listed in the description.
    description : str, optional
        Text put before the generated description of the conversion.
    source : str, optional
        How the description names the model (e.g. its path).
    cycles : int, optional
        Cardiac cycles to run instead of the solver's ``cycles``.
    ignore_keys : iterable of str
        Keys to skip instead of reporting them as unknown.
    wall_law_radius : {"mean", "proximal"}, optional
        Radius at which the wall-thickness law is evaluated when ``h0`` is
        absent; default ``"mean"`` for 1.x, ``"proximal"`` for 2.x.
    vessel_names : mapping or callable, optional
        The vessel names: ``{label: name}`` (labels not in it keep their
        label) or a function of the label; default the labels.
    node_positions : mapping, optional
        ``{node: [x, y]}`` [m] written as the nodes' ``position`` (node names
        ``n<k>`` for openBF's node ``k``).
    run_options : mapping, optional
        Extra keys of the ``run`` section (``until_periodic``,
        ``probe_interval``, ``probes``), written after the converted ones.
        An ``until_periodic`` given here wins over the model's tolerance.

    Returns
    -------
    dict
        A network mapping for :func:`vesselnet.load_network` (SI units).

    Raises
    ------
    ConfigError
        Listing every problem: unknown keys, missing or invalid values,
        unsupported features, inlet tables that cannot be read, outlets or
        inlets that openBF would not accept.
    """
    return _convert(model, name=name, source_dir=source_dir, version=version,
                    strict_openbf=strict_openbf, vessel_overrides=vessel_overrides,
                    description=description, source=source, cycles=cycles,
                    ignore_keys=ignore_keys, wall_law_radius=wall_law_radius,
                    vessel_names=vessel_names, node_positions=node_positions,
                    run_options=run_options, dialect=dialect,
                    until_periodic=until_periodic).mapping


def convert_file(model_path, out_path, *, source: str | None = None, **options) -> Path:
    """Convert an openBF YAML model file into a vesselnet network file.

    Writes ``out_path`` (YAML, with a header comment naming the source) and
    copies every inlet table beside it, under its own file name: verbatim
    when it is a plain two-column table, else rewritten as ``t value`` rows
    (first two columns).  The network refers to the copies by relative paths,
    so the output folder can be moved.

    Parameters
    ----------
    model_path : path-like
        The openBF model; inlet paths in it are relative to its folder.
    out_path : path-like
        The network file to write (its folder is created if needed).
    source : str, optional
        How the header and description name the model; default its file name.
    **options
        Passed to :func:`convert_mapping` (``name``, ``version``,
        ``strict_openbf``, ``vessel_overrides``, ``description``, ``cycles``,
        ``ignore_keys``, ``wall_law_radius``, ``vessel_names``, ``node_positions``,
        ``run_options``).

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ConfigError
        If the model cannot be read or converted (every problem located as
        ``file:line``).
    """
    model_path = Path(model_path)
    out_path = Path(out_path)
    data, lines = read_model(model_path)
    label = source or model_path.name
    result = _convert(data, source_dir=model_path.parent, source=label, lines=lines,
                      file=os.fspath(model_path), **options)
    out_dir = out_path.parent
    out_dir.mkdir(parents=True, exist_ok=True)
    used: dict[str, Path] = {}
    renamed: dict[str, str] = {}
    for inl in result.inlets:
        if inl.ref in renamed:
            continue
        target = inl.path.name
        stem, dot, ext = target.rpartition(".")
        k = 2
        while target in used and used[target] != inl.path.resolve():
            target = f"{stem}_{k}{dot}{ext}" if dot else f"{inl.path.name}_{k}"
            k += 1
        used[target] = inl.path.resolve()
        renamed[inl.ref] = target
        dest = out_dir / target
        if inl.plain:
            if not (dest.exists() and dest.resolve() == inl.path.resolve()):
                shutil.copyfile(inl.path, dest)
        else:
            body = "".join(f"{t!r} {q!r}\n" for t, q in inl.rows)
            dest.write_text(f"# t [s], value: the inlet table {inl.path.name} as two columns of "
                            f"increasing times (vesselnet.convert.openbf)\n{body}",
                            encoding="utf-8")
    for spec in result.mapping["nodes"].values():
        for key in ("flow", "pressure"):
            sig = spec.get(key)
            if isinstance(sig, dict) and "file" in sig:
                sig["file"] = renamed[sig["file"]]
    header = (f"Converted by vesselnet.convert.openbf from the openBF model {label}.\n"
              f"Inlet tables: {', '.join(sorted(set(renamed.values())))} (copied beside this "
              f"file).")
    out_path.write_text(dump_network(result.mapping, header=header), encoding="utf-8")
    return out_path


# --------------------------------------------------------------------------- YAML output

_PLAIN = re.compile(r"[A-Za-z_][A-Za-z0-9_.\-]*")
_RESERVED = {"y", "n", "yes", "no", "on", "off", "true", "false", "null", "~"}


def _scalar(x) -> str:
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        if math.isnan(x) or math.isinf(x):
            raise ValueError(f"cannot write {x!r}")
        text = repr(x)
        if "e" in text and "." not in text:  # YAML 1.1 needs a dot: 1.0e-10
            text = text.replace("e", ".0e", 1)
        return text
    if x is None:
        return "null"
    s = str(x)
    if _PLAIN.fullmatch(s) and s.lower() not in _RESERVED:
        return s
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _flow(x) -> str:
    if isinstance(x, Mapping):
        return "{" + ", ".join(f"{_scalar(k)}: {_flow(v)}" for k, v in x.items()) + "}"
    if isinstance(x, (list, tuple)):
        return "[" + ", ".join(_flow(v) for v in x) + "]"
    return _scalar(x)


def _flow_list(key: str, items, indent: str, width: int = 96) -> list[str]:
    """``key: [a, b, ...]`` wrapped over lines."""
    words = [_scalar(v) for v in items]
    lines, cur = [], f"{indent}{key}: ["
    cont = indent + " " * (len(key) + 3)
    for i, w in enumerate(words):
        piece = w + ("]" if i == len(words) - 1 else ",")
        if len(cur) + len(piece) + 1 > width and not cur.endswith("["):
            lines.append(cur.rstrip())
            cur = cont
        cur += piece + ("" if i == len(words) - 1 else " ")
    if not words:
        cur += "]"
    lines.append(cur.rstrip())
    return lines


def dump_network(mapping: Mapping, *, header: str | None = None) -> str:
    """A network mapping as YAML text in vesselnet's style (deterministic).

    >>> print(dump_network({"name": "x", "units": "si", "blood": {"density": 1060.0},
    ...                     "run": {"t_end": 1.0, "save_at": [0.5]}}), end="")
    name: x
    units: si
    blood: {density: 1060.0}
    run:
      t_end: 1.0
      save_at: [0.5]
    """
    out: list[str] = []
    if header:
        out += [f"# {line}".rstrip() for line in header.splitlines()]
    for key, value in mapping.items():
        if key == "description":
            out.append("description: >-")
            for k, para in enumerate(str(value).split("\n\n")):
                if k:
                    out.append("")
                out += textwrap.wrap(" ".join(para.split()), width=94, initial_indent="  ",
                                     subsequent_indent="  ", break_long_words=False,
                                     break_on_hyphens=False)
        elif key == "vessels":
            out.append("vessels:")
            for v in value:
                first = True
                for k, x in v.items():
                    lead = "  - " if first else "    "
                    first = False
                    out.append(f"{lead}{_scalar(k)}: {_flow(x)}")
        elif key == "nodes":
            out.append("nodes:")
            out += [f"  {_scalar(k)}: {_flow(x)}" for k, x in value.items()]
        elif key == "run":
            out.append("run:")
            for k, x in value.items():
                if isinstance(x, list) and k == "save_at":
                    out += _flow_list(k, x, "  ")
                else:
                    out.append(f"  {k}: {_flow(x)}")
        else:
            out.append(f"{_scalar(key)}: {_flow(value)}")
    return "\n".join(out) + "\n"


# --------------------------------------------------------------------------- shipped networks

@dataclass(frozen=True)
class ShippedNetwork:
    """A network file of the repository made by this converter.

    ``out`` is relative to the repository's ``networks/`` folder, ``model``
    and ``conv`` to the ``reference-data/`` folder; ``options`` go to
    :func:`convert_file`.
    """

    out: str
    model: str
    options: Mapping = field(default_factory=dict)
    #: openBF's ``.conv`` file of the run that produced the reference results,
    #: relative to ``reference-data/``: the network then runs as many cycles
    #: as openBF did (:func:`converged_cycles`) instead of the model's cap.
    conv: str | None = None
    #: A table of node drawing positions (:func:`read_positions`), relative to the
    #: repository's ``networks/`` folder: written as the nodes' ``position``.
    positions: str | None = None


def _strip_segment_suffix(label: str) -> str:
    """An openBF label without its segment suffix.

    >>> _strip_segment_suffix("Basilar Artery I seg_0")
    'Basilar Artery I'
    """
    return re.sub(r" seg_\d+$", "", label)


_BOILEAU = ("Boileau E et al., A benchmark study of numerical schemes for one-dimensional "
            "arterial blood flow modelling, Int J Numer Meth Biomed Eng 2015;31:e02732")

#: The networks under ``networks/`` produced by :func:`regenerate_shipped`.
SHIPPED_NETWORKS = (
    ShippedNetwork("openbf/single-artery.yaml",
                   "openbf-results-single-artery/single-artery.yml", {
                       "description": "openBF's regression case test/single-artery (openBF "
                       "1.5, Apache-2.0): one vessel (upper thoracic aorta geometry) with a "
                       "periodic inflow and a three-element windkessel. openBF's converged "
                       "last cycle is in reference-data/openbf-results-single-artery "
                       "(code-to-code reference; compare at mid-vessel).",
                   }, conv="openbf-results-single-artery/single-artery.conv"),
    ShippedNetwork("openbf/bifurcation.yaml",
                   "openbf-results-bifurcation/bifurcation.yml", {
                       "description": "openBF's regression case test/bifurcation (openBF 1.5, "
                       "Apache-2.0): an aorta splitting into two identical iliacs, each with a "
                       "three-element windkessel; static-pressure junction. openBF's last cycle "
                       "is in reference-data/openbf-results-bifurcation.",
                   }, conv="openbf-results-bifurcation/bifurcation.conv"),
    ShippedNetwork("openbf/conjunction.yaml",
                   "openbf-results-conjunction/conjunction.yml", {
                       "description": "openBF's regression case test/conjunction (openBF 1.5, "
                       "Apache-2.0): two vessels in series with a jump of radius and stiffness, "
                       "joined with total-pressure continuity as openBF does, non-reflecting "
                       "outlet (Rt = 0). openBF's last cycle is in "
                       "reference-data/openbf-results-conjunction.",
                   }, conv="openbf-results-conjunction/conjunction.conv"),
    ShippedNetwork("openbf/aspirator.yaml",
                   "openbf-results-aspirator/aspirator.yml", {
                       "description": "openBF's regression case test/aspirator (openBF 1.5, "
                       "Apache-2.0): two inlets merging into one vessel (2:1 anastomosis, static "
                       "pressure); in1 carries the iliac-bifurcation inflow, in2 draws a "
                       "constant 1 ml/s out (its table has period 1.0 s, in1's 1.1 s); "
                       "non-reflecting outlet. openBF's last cycle is in "
                       "reference-data/openbf-results-aspirator.",
                   }, conv="openbf-results-aspirator/aspirator.conv"),
    ShippedNetwork("openbf/adan56.yaml", "openbf-results-adan56/adan56.yml", {
        "description": "ADAN56 (Blanco et al. 2015, as in Boileau et al. 2015), the openBF 1.x / "
        "jaxFlowSim non-tapered variant (radius = Boileau's Rp, Pext = 0, profile 9): 77 "
        "segments, 30 bifurcations, 16 conjunctions (total pressure) and 31 windkessels. "
        "openBF's converged 16th cycle is in reference-data/openbf-results-adan56 "
        "(code-to-code reference).",
    }, conv="openbf-results-adan56/adan56.conv"),
    ShippedNetwork("boileau2015/cca.yaml", "boileau2015-common-carotid/cca.yaml", {
        "name": "boileau2015-cca",
        "description": f"{_BOILEAU}, benchmark 2: a common carotid artery with a periodic "
        "inflow and an RCR outlet whose R1 equals the characteristic impedance. Paper values "
        "(Xiao et al. 2014): radius 3.0 mm and wall 0.3 mm at the diastolic pressure 10.9 kPa, "
        "which is the reference pressure and the initial state; openBF's cca.yaml gives the "
        "unloaded R0 = 2.6485 mm, h0 = 0.24 mm instead (2.6 % stiffer). Profile 2 as in "
        "openBF's file (not confirmed from the paper). Reference solutions are in the paper's "
        "supplement (not included).",
        "vessel_overrides": {"common_carotid_artery": {"R0": 3.0e-3, "h0": 0.3e-3,
                                                       "Pext": 10900.0}},
    }),
    ShippedNetwork("boileau2015/uta.yaml", "boileau2015-upper-thoracic-aorta/uta.yaml", {
        "name": "boileau2015-uta",
        "description": f"{_BOILEAU}, benchmark 3: the upper thoracic aorta with a periodic "
        "inflow (with backflow) and an RCR outlet. Geometry as in openBF's uta.yaml (unloaded "
        "R0 = 9.87 mm, h0 = 0.82 mm at p = 0): the diastolic-reference values that reproduce it "
        "(r = 12 mm, h = 1.2 mm at about 9.47 kPa) are inferred, not confirmed from the paper, "
        "so they are not used. Reference solutions are in the paper's supplement (not "
        "included).",
    }),
    ShippedNetwork("boileau2015/ibif.yaml", "boileau2015-aortic-bifurcation/ibif.yaml", {
        "name": "boileau2015-ibif",
        "description": f"{_BOILEAU}, benchmark 4: an aorta splitting into two identical iliac "
        "arteries with RCR outlets (static-pressure junction). Paper values (Table 3, Xiao et "
        "al. 2014) at the diastolic pressure 9.5 kPa (reference pressure and initial state): "
        "aorta r = 8.6 mm, h = 1.032 mm, E = 500 kPa; iliacs r = 6.0 mm, h = 0.72 mm, E = "
        "700 kPa. openBF's ibif.yaml has unloaded radii with h0 = 0.90/0.68 mm, 12-13 % "
        "stiffer. Reference solutions are in the paper's supplement (not included).",
        "vessel_overrides": {
            "parent": {"R0": 8.6e-3, "h0": 1.032e-3, "Pext": 9500.0},
            "d1": {"R0": 6.0e-3, "h0": 0.72e-3, "Pext": 9500.0},
            "d2": {"R0": 6.0e-3, "h0": 0.72e-3, "Pext": 9500.0},
        },
    }),
    ShippedNetwork("boileau2015/adan56.yaml", "boileau2015-adan56/adan56.yaml", {
        "name": "boileau2015-adan56",
        "description": f"{_BOILEAU}, benchmark 6: ADAN56 (Blanco et al. 2015), 56 arteries in "
        "77 segments with linear taper Rp -> Rd, radii at the reference pressure 10 kPa, E = "
        "225 kPa, 31 RCR outlets, aortic-root inflow. Wall thickness from openBF's empirical "
        "law at Rp, one value per segment, as in the STARFiSh template of the benchmark (openBF "
        "2.x evaluates it per node, but its radius slope makes that h(Rp) too, and it runs the "
        "segments nearly untapered; the taper here is the paper's). Open: density 1060 "
        "(openBF) or 1040 kg/m^3 (STARFiSh). Reference solutions are in the paper's supplement "
        "(not included).",
    }),
    ShippedNetwork("alastruey2007/circle_of_willis.yaml",
                   "alastruey2007-circle-of-willis/circle_of_willis.yaml", {
                       "name": "alastruey2007-circle-of-willis",
                       "description": "Alastruey J et al., Modelling the circle of Willis to "
                       "assess the effects of anatomical variations and occlusions on cerebral "
                       "flows, J Biomech 2007;40:1794-1805: aortic arch, arm, neck and cerebral "
                       "arteries with the complete circle of Willis (closed loops; the "
                       "vertebrals merge into the basilar), 33 segments, 11 RCR outlets whose "
                       "total resistance R_T is split as R1 = Z0, R2 = R_T - Z0. Data from "
                       "openBF's models/alastruey2007 (Apache-2.0); wall thickness from openBF's "
                       "empirical law (the paper's Table 1 not checked).",
                   }, positions="alastruey2007/circle_of_willis-positions.csv"),
    ShippedNetwork("matthys2007/invitro_37.yaml",
                   "matthys2007-37-artery-invitro/invitro_model.yaml", {
                       "name": "matthys2007-invitro-37",
                       "description": "Matthys KS et al., Pulse wave propagation in a model "
                       "human arterial network: assessment of 1-D numerical simulations against "
                       "in vitro measurements, J Biomech 2007;40:3476-3486 (Boileau 2015 "
                       "benchmark 5): 37 silicone tubes with the measured aortic-root inflow and "
                       "16 purely resistive terminals (openBF's placeholder Cc = 1e-13 dropped). "
                       "Data from openBF's models/matthys2007 (Apache-2.0): E is tuned for "
                       "openBF's empirical wall law, not the silicone modulus, and the wall "
                       "thickness comes from that law; the paper's Table 1 was not available. "
                       "Measurements are not included.",
                   }),
    ShippedNetwork("charlton2019/pwdb-116.yaml", "charlton2019-pwdb-116-artery/config.yml", {
        "name": "charlton2019-pwdb-116",
        "description": "Charlton PH et al., Modeling arterial pulse waves in healthy aging: a "
        "database for in silico evaluation of hemodynamics and pulse wave indexes, Am J Physiol "
        "Heart Circ Physiol 2019;317:H1062-H1085 (PWDB), virtual subject 1 (25-year baseline: "
        "heart rate 72.9 /min, stroke volume 66.3 ml, the aortic inflow of inlet.dat with "
        "period 0.822 s): the 116-artery adult network of Mynard & Smolich 2015 (Ann Biomed Eng "
        "43:1443-1460) with the complete circle of Willis, separate M1 and superior/inferior M2 "
        "segments of the middle cerebral arteries, the external carotids and the hands; 46 RCR "
        "outlets draining to 33.2 mmHg. Data from openBF's models/Charlton2019 conversion (MIT "
        "and CC BY 4.0 data, Apache-2.0 conversion), which does not reproduce the PWDB's "
        "visco-elastic Nektar1D runs exactly; the wall here is elastic. The 'Heart function' "
        "section of the file (HR, SV, LVET, PFT, RFV) describes the inflow and is not read. "
        "Vessel names are openBF's labels without the ' seg_0' suffix. The run stops at the "
        "first cycle whose pressures differ from the previous cycle's by less than 1e-3 of "
        "their pulse pressure (run.until_periodic).",
        "ignore_keys": ("Heart function",),
        "vessel_names": _strip_segment_suffix,
        "run_options": {"save_at": [], "probe_interval": 1.0e-3,
                        "until_periodic": {"tolerance": 1.0e-3, "quantity": "p",
                                           "min_cycles": 2}},
    }, positions="charlton2019/pwdb-116-positions.csv"),
)


_CONV = re.compile(r"(?:(Converged) after (\d+) iterations?|Not converged after (\d+) cycles?)")


def converged_cycles(path) -> int:
    """Cardiac cycles that openBF 1.x simulated, read from its ``<project>.conv`` file.

    openBF writes "Converged after N iterations" when the cycle-to-cycle
    change fell below its tolerance after N comparisons: the first comparison
    is made at the end of cycle 2, so it ran ``N + 1`` cycles (and its
    ``.last`` files hold cycle ``N + 1``).  "Not converged after N cycles"
    means it stopped at its ``cycles`` cap N.

    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "x.conv"
    >>> _ = f.write_text("Converged after 15 iterations")
    >>> converged_cycles(f)
    16

    Raises
    ------
    ValueError
        If the file holds neither sentence.
    """
    text = Path(path).read_text(encoding="utf-8")
    m = _CONV.search(text)
    if m is None:
        raise ValueError(f"{path}: not an openBF .conv file (expected 'Converged after N "
                         f"iterations'), got {text.strip()[:80]!r}")
    return int(m.group(2)) + 1 if m.group(1) else int(m.group(3))


_NETWORKS = Path(__file__).resolve().parents[3] / "networks"


def read_positions(path) -> dict[str, list[float]]:
    """Node drawing positions from a table ``node,x,y`` (``#`` comment lines, one header row).

    >>> import tempfile, pathlib
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "p.csv"
    >>> _ = f.write_text("# where to draw\\nnode,x,y\\nn1,0,0.5\\nn2, 0.1 ,0.5\\n")
    >>> read_positions(f)
    {'n1': [0.0, 0.5], 'n2': [0.1, 0.5]}

    Raises
    ------
    ValueError
        On a row that is not ``name,x,y`` with finite numbers, or a repeated node.
    """
    out: dict[str, list[float]] = {}
    header = True
    for lineno, line in enumerate(Path(path).read_text(encoding="utf-8").splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in line.split(",")]
        if header:
            header = False
            if fields != ["node", "x", "y"]:
                raise ValueError(f"{path}:{lineno}: the header must be 'node,x,y'")
            continue
        try:
            name, x, y = fields
            xy = [float(x), float(y)]
        except ValueError:
            raise ValueError(f"{path}:{lineno}: not a row 'node,x,y': {line.strip()!r}") from None
        if not all(math.isfinite(c) for c in xy):
            raise ValueError(f"{path}:{lineno}: the position must be finite numbers")
        if name in out:
            raise ValueError(f"{path}:{lineno}: node {name!r} is listed twice")
        out[name] = xy
    return out


def _default_reference_dir() -> Path:
    env = os.environ.get("VESSELNET_REFERENCE_DATA")
    if env:
        return Path(env)
    repo = Path(__file__).resolve().parents[3]
    return repo / "reference-data"


def regenerate_shipped(reference_dir=None, networks_dir=None, *, only=None) -> list[Path]:
    """(Re)write the networks of :data:`SHIPPED_NETWORKS` with their inlet tables.

    Parameters
    ----------
    reference_dir : path-like, optional
        The ``reference-data`` folder; default ``$VESSELNET_REFERENCE_DATA``
        or the repository's ``reference-data/``.
    networks_dir : path-like, optional
        Where to write; default the repository's ``networks/`` folder.
    only : iterable of str, optional
        Restrict to these ``out`` paths.

    Returns
    -------
    list of pathlib.Path
        The network files written.
    """
    ref = Path(reference_dir) if reference_dir is not None else _default_reference_dir()
    nets = (Path(networks_dir) if networks_dir is not None
            else Path(__file__).resolve().parents[3] / "networks")
    written = []
    for item in SHIPPED_NETWORKS:
        if only is not None and item.out not in only:
            continue
        options = dict(item.options)
        if item.conv is not None:
            options["cycles"] = converged_cycles(ref / item.conv)
        if item.positions is not None:
            options["node_positions"] = read_positions(_NETWORKS / item.positions)
        written.append(convert_file(ref / item.model, nets / item.out,
                                    source=f"reference-data/{item.model}", **options))
    return written


def _main(argv=None) -> int:
    import argparse

    p = argparse.ArgumentParser(prog="python -m vesselnet.convert.openbf",
                                description="Convert openBF models, or regenerate the "
                                            "networks shipped in networks/.")
    p.add_argument("model", nargs="?", help="openBF model file")
    p.add_argument("-o", "--output", help="network file to write")
    p.add_argument("--regenerate", action="store_true",
                   help="rewrite the shipped networks from the reference data in reference-data/")
    p.add_argument("--reference-data", default=None, help="the reference-data folder")
    args = p.parse_args(argv)
    try:
        if args.regenerate:
            for path in regenerate_shipped(args.reference_data):
                print(f"wrote {path}")
            return 0
        if not args.model or not args.output:
            p.error("give MODEL and -o OUT, or --regenerate")
        print(f"wrote {convert_file(args.model, args.output)}")
    except ConfigError as err:
        print(err)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(_main())
