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

import os
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..errors import ConfigError, Problem
from .checker import _contains_bad
from .overrides import apply_overrides, drop_lines
from .sections import _NetworkChecker
from .strict_yaml import load_located, parse_path

__all__ = ["Document", "load_document", "read_document", "network_ends", "MAPPING_FILE"]

#: How the "file" of a Python-mapping description appears in problems.
MAPPING_FILE = "<mapping>"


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
    checker = _NetworkChecker(shown, lines, folder, problems, origins)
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
