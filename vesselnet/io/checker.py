"""Collecting the problems of a description while normalising its values.

:class:`_Checker` is the machinery that every strict reader of vesselnet's
input shares (the network file, :mod:`vesselnet.io.sections`; the sweep file,
:mod:`vesselnet.sweep.spec`): it records each problem as a located
:class:`~vesselnet.errors.Problem` (``file:line`` of the value, or the
override that set it) and goes on, so that one
:class:`~vesselnet.errors.ConfigError` lists them all.  An invalid value is
replaced by the marker ``_BAD``, so that later checks can skip what depends
on it without reporting it twice.
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from typing import Any

from ..errors import Problem
from .keys import _DESCRIBE
from .overrides import locate
from .strict_yaml import format_path


_BAD: Any = object()  # marker: the value was invalid (a problem has been recorded)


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


def _contains_bad(obj) -> bool:
    if obj is _BAD:
        return True
    if isinstance(obj, dict):
        return any(_contains_bad(v) for v in obj.values())
    if isinstance(obj, list):
        return any(_contains_bad(v) for v in obj)
    return False
