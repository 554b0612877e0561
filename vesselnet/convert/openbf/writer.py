"""The network file of a conversion: its YAML text and the copied inlet tables.

:func:`convert_file` converts a model file (:mod:`.mapping`), copies its
inlet tables beside the output and writes the network with
:func:`dump_network`, a YAML writer whose layout (one vessel or node per
line, wrapped description, ``save_at`` as a wrapped flow list) keeps the
shipped networks readable and their diffs small.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import textwrap
from collections.abc import Mapping
from pathlib import Path

from .mapping import _convert
from .reader import read_model

__all__ = ["convert_file", "dump_network"]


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
