r"""The mapping of an openBF model to a vesselnet network.

:func:`convert_mapping` checks every key of the model (openBF 1.x, 2.x or
jaxFlowSim's dialect, :mod:`vesselnet.convert.openbf_dialects`), collects
every problem into one :class:`~vesselnet.errors.ConfigError`, and builds the
network mapping: vessels, nodes (inlets, outlets, junctions) and the run.
What is converted, and how, is in the package docstring
(:mod:`vesselnet.convert.openbf`).
"""

from __future__ import annotations

import difflib
import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ...errors import ConfigError, Problem
from ...io.strict_yaml import format_path
from ..openbf_dialects import (DEFAULT_MAX_CYCLES, DIALECTS, INLET_CODES, OUTLET_CODES,
                              detect_dialect, periodic_from_tolerance, resolve_table)
from .laws import _ONE_MINUS_NU2, _beta, characteristic_impedance, wall_thickness
from .reader import _read_table

__all__ = ["convert_mapping", "PLACEHOLDER_COMPLIANCE_FRACTION"]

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
        beta_d = _beta(v.E, v.h, v.Rd)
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
