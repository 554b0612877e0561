"""A strict, located YAML loader for network descriptions.

PyYAML's ``safe_load`` silently keeps the last of two equal keys in a mapping
(yaml/pyyaml#165) and forgets where each value came from.  This loader

* rejects duplicate keys, reporting *every* duplicate of the document;
* records the 1-based line of every mapping key and sequence item, keyed by
  its path tuple, e.g. ``("vessels", 1, "radius")``, so that later validation
  can point at the offending line;
* turns YAML syntax errors into :class:`~vesselnet.errors.ConfigError` with
  ``file:line``;
* reads ``1e4`` as a float (YAML 1.2), where YAML 1.1 would give the string
  ``'1e4'``.

It builds on PyYAML's ``SafeLoader`` (the libyaml ``CSafeLoader`` if
available), so only plain data comes out: mappings, lists, strings, numbers,
booleans, ``None`` and timestamps.  Merge keys (``<<: *anchor``) work as
usual; only keys written twice in the same mapping are duplicates.

>>> data, lines = load_located("a: 1\\nb:\\n  - x: 2\\n  - 3e4\\n", "net.yaml")
>>> data
{'a': 1, 'b': [{'x': 2}, 30000.0]}
>>> lines[("b", 0, "x")], lines[("b", 1)]
(3, 4)
>>> load_located("a: 1\\nb: 2\\na: 3\\n", "net.yaml")
Traceback (most recent call last):
    ...
vesselnet.errors.ConfigError: 1 problem in the network description:
  net.yaml:3: a: duplicate key 'a' (first given on line 1); each key at most once per mapping
"""

from __future__ import annotations

import re
from typing import Any

import yaml
from yaml.nodes import MappingNode, ScalarNode, SequenceNode

from ..errors import ConfigError, Problem

__all__ = ["load_located", "format_path", "parse_path", "Lines"]

#: Lines of a document: path tuple -> 1-based line of the key or item.
Lines = dict

_BaseLoader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

_MERGE_TAG = "tag:yaml.org,2002:merge"
_MAP_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:omap", "tag:yaml.org,2002:set",
             "tag:yaml.org,2002:pairs"}
_SEQ_TAGS = {"tag:yaml.org,2002:seq", "tag:yaml.org,2002:omap", "tag:yaml.org,2002:pairs"}


class _Loader(_BaseLoader):  # type: ignore[misc, valid-type]
    """Safe loader that also resolves YAML 1.2 floats without a dot (``1e4``)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*)(?:\.[0-9_]*)?[eE][-+]?[0-9]+$"),
    list("-+0123456789"),
)


def format_path(path) -> str:
    """Format a path tuple as used in problems.

    >>> format_path(("vessels", 1, "wall", "young_modulus"))
    'vessels[1].wall.young_modulus'
    >>> format_path(("nodes", "tip", "type"))
    'nodes.tip.type'
    >>> format_path(())
    ''
    """
    text = ""
    for part in path:
        if isinstance(part, int) and not isinstance(part, bool):
            text += f"[{part}]"
        else:
            text += f".{part}" if text else str(part)
    return text


_PART = re.compile(r"\[(\d+)\]|\.?([^.\[\]]+)")


def parse_path(text: str) -> tuple:
    """Inverse of :func:`format_path` (names containing ``.`` or ``[`` excepted).

    >>> parse_path("vessels[1].radius")
    ('vessels', 1, 'radius')
    """
    return tuple(int(m.group(1)) if m.group(1) is not None else m.group(2)
                 for m in _PART.finditer(text))


def _line(node) -> int:
    return node.start_mark.line + 1


class _Builder:
    def __init__(self, loader, file, problems):
        self.loader = loader
        self.file = file
        self.problems = problems
        self.lines: dict[tuple, int] = {}

    def problem(self, path, message, allowed, line):
        self.problems.append(Problem(format_path(path), message, allowed, self.file, line))

    def build(self, node, path, active=frozenset()):
        if isinstance(node, ScalarNode):
            try:
                return self.loader.construct_object(node, deep=True)
            except yaml.MarkedYAMLError as exc:
                mark = exc.problem_mark or exc.context_mark
                self.problem(path, _message(exc, "unsupported value"),
                             "plain YAML data (no custom tags)",
                             mark.line + 1 if mark else _line(node))
                return None
        if id(node) in active:
            self.problem(path, "recursive alias", "a tree of mappings and lists", _line(node))
            return None
        active = active | {id(node)}
        if isinstance(node, SequenceNode):
            if node.tag not in _SEQ_TAGS:
                self.problem(path, f"unsupported tag {node.tag!r}", "a plain list", _line(node))
            out = []
            for i, item in enumerate(node.value):
                self.lines[path + (i,)] = _line(item)
                out.append(self.build(item, path + (i,), active))
            return out
        if isinstance(node, MappingNode):
            if node.tag not in _MAP_TAGS:
                self.problem(path, f"unsupported tag {node.tag!r}", "a plain mapping",
                             _line(node))
            return self.mapping(node, path, active)
        self.problem(path, "unsupported YAML node", "plain YAML data", _line(node))
        return None

    def key(self, key_node, path):
        if not isinstance(key_node, ScalarNode):
            self.problem(path, "a mapping key must be a plain scalar (not a list or mapping)",
                         "a name such as 'radius'", _line(key_node))
            return _INVALID
        key = self.build(key_node, path)
        try:
            hash(key)
        except TypeError:  # pragma: no cover - scalars are hashable
            return _INVALID
        return key

    def pairs(self, node, path, active, own_only=False):
        """Key/value node pairs of ``node`` with merges applied, checking own duplicates."""
        merged: dict = {}
        own: dict = {}
        for key_node, value_node in node.value:
            if key_node.tag == _MERGE_TAG and not own_only:
                sources = value_node.value if isinstance(value_node, SequenceNode) else [value_node]
                # earlier sources take precedence over later ones
                for src in reversed(sources):
                    if not isinstance(src, MappingNode) or id(src) in active:
                        self.problem(path, "a merge key '<<' needs a mapping or a list of "
                                     "mappings", "<<: *anchor", _line(value_node))
                        continue
                    merged.update(self.pairs(src, path, active | {id(src)}))
                continue
            key = self.key(key_node, path)
            if key is _INVALID:
                continue
            if key in own:
                first = own[key][0]
                self.problem(path + (key,), f"duplicate key {key!r} (first given on line "
                             f"{_line(first)})", "each key at most once per mapping",
                             _line(key_node))
                continue  # keep the first
            own[key] = (key_node, value_node)
        merged.update(own)
        return merged

    def mapping(self, node, path, active):
        out = {}
        for key, (key_node, value_node) in self.pairs(node, path, active).items():
            sub = path + (key,)
            self.lines[sub] = _line(key_node)
            out[key] = self.build(value_node, sub, active)
        return out


_INVALID = object()


def _message(exc: yaml.YAMLError, what: str = "YAML syntax error") -> str:
    parts = [getattr(exc, "context", None), getattr(exc, "problem", None)]
    text = ", ".join(p for p in parts if p) or str(exc)
    return f"{what}: {text}"


def load_located(text: str, file: str | None = None, *,
                 problems: list | None = None) -> tuple[Any, dict[tuple, int]]:
    """Parse one YAML document strictly and locate its keys and items.

    Parameters
    ----------
    text : str
        The YAML text.
    file : str, optional
        File name used in problems.
    problems : list, optional
        If given, duplicate-key and tag problems are appended to it (the first
        of duplicate keys is kept) instead of being raised, so that a caller
        can report them together with its own problems.

    Returns
    -------
    data : object
        Plain Python data (``None`` for an empty document).
    lines : dict
        Path tuple -> 1-based line of every mapping key and sequence item;
        ``()`` gives the line where the document's content starts.

    Raises
    ------
    ConfigError
        On a YAML syntax error or more than one document (always), and on
        duplicate keys (listing all of them) unless ``problems`` is given.
    """
    own: list = [] if problems is None else problems
    loader = _Loader(text)
    try:
        try:
            root = loader.get_single_node()
        except yaml.MarkedYAMLError as exc:
            mark = exc.problem_mark or exc.context_mark
            raise ConfigError([Problem("", _message(exc), "valid YAML", file,
                                       mark.line + 1 if mark else None)]) from None
        except yaml.YAMLError as exc:  # pragma: no cover - e.g. reader errors without mark
            raise ConfigError([Problem("", _message(exc), "valid YAML", file)]) from None
        if root is None:
            return None, {}
        builder = _Builder(loader, file, own)
        builder.lines[()] = _line(root)
        data = builder.build(root, ())
    finally:
        loader.dispose()
    if problems is None and own:
        raise ConfigError(own)
    return data, builder.lines
