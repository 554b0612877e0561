"""Parsing a signal from a network description: every problem located.

:func:`parse_signal` turns a value of the description -- a number,
``{file, period}``, ``{sine: ...}``, ``{expression: ...}``, a
:class:`~vesselnet.signals.Signal` or a Python callable -- into a signal, and
reports every problem of it (unknown keys, bad numbers, a table file that
cannot be found or read, bad rows, a forbidden formula) together as one
:class:`~vesselnet.errors.ConfigError`.  Relative table paths are resolved
against the network file's folder.  :data:`SIGNAL_KEYS` declares the keys of
each form for the format reference and the JSON Schema.
"""

from __future__ import annotations

import math
import numbers
import os
from collections.abc import Mapping
from pathlib import Path

from ..errors import ConfigError, Problem
from .base import Signal
from .basic import CallableSignal, Constant, Sine
from .expression import EXPRESSION_ALLOWED, Expression
from .table import _read_rows

__all__ = ["parse_signal", "SIGNAL_KEYS", "SIGNAL_FORMS"]

#: What :func:`parse_signal` accepts, as shown in error messages.
SIGNAL_FORMS = (
    "a number, {file: PATH, period: T}, "
    "{sine: {amplitude: A, frequency: F, phase: P, offset: C}} "
    "or {expression: 'formula in t'}"
)


#: The keys of each signal form, for the format reference and the JSON Schema
#: (:mod:`vesselnet.io.reference`, :mod:`vesselnet.io.schema`): form -> key -> ``(what, kind,
#: unit, default)``; ``kind`` is ``number``, ``path`` or ``text``, ``unit`` ``value`` means the
#: unit of the parameter the signal gives, ``default`` ``None`` marks a required key.
SIGNAL_KEYS = {
    "file": {
        "file": ("two-column text file of rows 't value' (or 't, value'; '#' starts a comment), "
                 "absolute or relative to the network file's folder; linear between rows",
                 "path", "", None),
        "period": ("the table is one period, repeated (optional: without it, times outside "
                   "the rows are an error)", "number", "time", "none"),
    },
    "sine": {
        "amplitude": ("amplitude", "number", "value", None),
        "frequency": ("frequency (cycles per time unit)", "number", "1/time", None),
        "phase": ("phase, in radians: offset + amplitude sin(2 pi frequency t + phase)",
                  "number", "rad", 0.0),
        "offset": ("mean value", "number", "value", 0.0),
    },
    "expression": {
        "expression": ("a formula in the time t (see below)", "text", "", None),
    },
}
_TABLE_KEYS = tuple(SIGNAL_KEYS["file"])
_SINE_KEYS = tuple(SIGNAL_KEYS["sine"])
_FORM_KEYS = ("file", "sine", "expression")


def _join(path, key):
    return f"{path}.{key}" if path else str(key)


def _number(value, path, problems, file, line, *, positive=False, allowed="a number"):
    """Read a finite float (also from a numeric string, as YAML gives ``1e4``)."""
    num = None
    if isinstance(value, bool):
        num = None
    elif isinstance(value, numbers.Real):
        num = float(value)
    elif isinstance(value, str):
        try:
            num = float(value.strip())
        except ValueError:
            num = None
    if num is None:
        problems.append(Problem(path, f"{value!r} is not a number", allowed, file, line))
        return None
    if not math.isfinite(num):
        problems.append(Problem(path, f"{value!r} is not finite", allowed, file, line))
        return None
    if positive and num <= 0:
        problems.append(Problem(path, f"must be > 0, got {value!r}", allowed, file, line))
        return None
    return num


def parse_signal(spec, *, base_dir=None, path="", file=None, line=None) -> Signal:
    """Build a :class:`Signal` from a network-description value.

    Parameters
    ----------
    spec : number, str, mapping, Signal or callable
        One of

        - a number (or a numeric string such as ``"1e4"``, which YAML 1.1
          gives for ``1e4``): :class:`Constant`;
        - ``{file: PATH}`` or ``{file: PATH, period: T}``: :class:`Table`
          read from a text file of two columns ``t value`` separated by
          whitespace and/or a comma, one row per line, ``#`` starting a
          comment; ``PATH`` is absolute or relative to ``base_dir``;
        - ``{sine: {amplitude: A, frequency: F, phase: P, offset: C}}``
          (``phase`` in rad and ``offset`` default to 0): :class:`Sine`;
        - ``{expression: "formula in t"}``: :class:`Expression`;
        - a :class:`Signal` (returned as is) or any other callable of ``t``
          (Python input): :class:`CallableSignal`.
    base_dir : str or path-like, optional
        Folder relative table paths are resolved against (the network
        file's folder); default the current directory.
    path : str, optional
        Location of ``spec`` in the description, e.g.
        ``"nodes.inlet.pressure"``, used in problems.
    file, line : optional
        File and 1-based line of ``spec`` in the description, used in
        problems. Problems about the rows of a table file are located in
        that table file instead (its name and the line of the row).

    Returns
    -------
    Signal

    Raises
    ------
    ConfigError
        Listing every problem found: wrong type, unknown or missing keys,
        bad numbers, non-positive period, missing or unreadable table file,
        bad or non-increasing rows, invalid or forbidden expression.

    Examples
    --------
    >>> parse_signal(2.5)(1.0)
    2.5
    >>> parse_signal({"sine": {"amplitude": 1.0, "frequency": 0.25}})(1.0)
    1.0
    >>> import os, tempfile
    >>> with tempfile.TemporaryDirectory() as d:
    ...     with open(os.path.join(d, "q.csv"), "w") as fh:
    ...         _ = fh.write("# t, Q\\n0.0, 0.0\\n0.5, 8.0\\n")
    ...     q = parse_signal({"file": "q.csv", "period": 1.0}, base_dir=d)
    >>> q(0.25), q(0.75), q(1.25)
    (4.0, 4.0, 4.0)
    >>> parse_signal({"expression": "__import__('os')"},
    ...              path="nodes.in.pressure")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
        ...
    vesselnet.errors.ConfigError: 1 problem in the network description:
      <mapping>: nodes.in.pressure.expression: the function '__import__' (column 1) is not allowed; ...
    """
    problems = []
    signal = _parse(spec, base_dir, path, file, line, problems)
    if problems:
        raise ConfigError(problems)
    return signal


def _parse(spec, base_dir, path, file, line, problems):
    if isinstance(spec, Signal):
        return spec
    if isinstance(spec, (numbers.Real, str)) and not isinstance(spec, bool):
        if isinstance(spec, str):
            try:
                float(spec.strip())
            except ValueError:
                problems.append(
                    Problem(
                        path,
                        f"the string {spec!r} is not a number (for a formula write "
                        f"{{expression: {spec!r}}})",
                        SIGNAL_FORMS,
                        file,
                        line,
                    )
                )
                return None
        value = _number(spec, path, problems, file, line, allowed=SIGNAL_FORMS)
        return None if value is None else Constant(value)
    if isinstance(spec, Mapping):
        return _parse_mapping(spec, base_dir, path, file, line, problems)
    if callable(spec):
        return CallableSignal(spec)
    problems.append(
        Problem(path, f"a signal cannot be a {type(spec).__name__}", SIGNAL_FORMS, file, line)
    )
    return None


def _parse_mapping(spec, base_dir, path, file, line, problems):
    forms = [k for k in _FORM_KEYS if k in spec]
    if not forms:
        keys = ", ".join(repr(str(k)) for k in spec) or "none"
        problems.append(
            Problem(
                path,
                f"a signal mapping needs one of the keys 'file', 'sine', 'expression' "
                f"(keys given: {keys})",
                SIGNAL_FORMS,
                file,
                line,
            )
        )
        return None
    if len(forms) > 1:
        problems.append(
            Problem(
                path,
                f"give only one of the keys {', '.join(map(repr, forms))}",
                SIGNAL_FORMS,
                file,
                line,
            )
        )
        return None
    form = forms[0]
    allowed_keys = _TABLE_KEYS if form == "file" else (form,)
    n_before = len(problems)
    for key in spec:
        if key not in allowed_keys:
            problems.append(
                Problem(
                    _join(path, key),
                    f"unknown key {str(key)!r} for a {form!r} signal",
                    "allowed keys: " + ", ".join(allowed_keys),
                    file,
                    line,
                )
            )
    if form == "file":
        signal = _parse_table(spec, base_dir, path, file, line, problems)
    elif form == "sine":
        signal = _parse_sine(spec["sine"], _join(path, "sine"), file, line, problems)
    else:
        signal = _parse_expression(spec["expression"], _join(path, "expression"), file, line,
                                   problems)
    return signal if len(problems) == n_before else None


def _parse_sine(spec, path, file, line, problems):
    allowed = "{amplitude: A, frequency: F, phase: P (rad, default 0), offset: C (default 0)}"
    if not isinstance(spec, Mapping):
        problems.append(
            Problem(path, f"must be a mapping, got {type(spec).__name__}", allowed, file, line)
        )
        return None
    n_before = len(problems)
    for key in spec:
        if key not in _SINE_KEYS:
            problems.append(
                Problem(
                    _join(path, key),
                    f"unknown key {str(key)!r} for a sine",
                    "allowed keys: " + ", ".join(_SINE_KEYS),
                    file,
                    line,
                )
            )
    values = {}
    for key in _SINE_KEYS:
        if key not in spec:
            if key in ("amplitude", "frequency"):
                problems.append(Problem(_join(path, key), "is missing", allowed, file, line))
            continue
        values[key] = _number(spec[key], _join(path, key), problems, file, line)
    if len(problems) != n_before:
        return None
    return Sine(**values)


def _parse_expression(source, path, file, line, problems):
    if not isinstance(source, str):
        problems.append(
            Problem(
                path,
                f"must be a string, got {type(source).__name__}",
                EXPRESSION_ALLOWED,
                file,
                line,
            )
        )
        return None
    try:
        return Expression(source)
    except ValueError as exc:
        problems.append(Problem(path, str(exc), EXPRESSION_ALLOWED, file, line))
        return None


def _parse_table(spec, base_dir, path, file, line, problems):
    n_before = len(problems)
    period = None
    if "period" in spec:
        period = _number(
            spec["period"],
            _join(path, "period"),
            problems,
            file,
            line,
            positive=True,
            allowed="a number > 0 (the period of the table, in the network's time unit)",
        )
    fpath = _join(path, "file")
    allowed_file = (
        "a path to a two-column (t, value) text file, absolute or relative to "
        + (f"{os.fspath(base_dir)!r}" if base_dir is not None else "the current directory")
    )
    raw = spec["file"]
    if not isinstance(raw, (str, os.PathLike)) or not os.fspath(raw):
        problems.append(Problem(fpath, f"{raw!r} is not a file path", allowed_file, file, line))
        return None
    target = Path(os.path.expanduser(os.fspath(raw)))
    if not target.is_absolute():
        target = Path(base_dir if base_dir is not None else os.getcwd()) / target
    name = str(target)
    try:
        text = target.read_text(encoding="utf-8")
    except FileNotFoundError:
        problems.append(
            Problem(fpath, f"table file {os.fspath(raw)!r} not found ({name})", allowed_file,
                    file, line)
        )
        return None
    except (OSError, UnicodeDecodeError) as exc:
        problems.append(
            Problem(fpath, f"cannot read table file {name}: {exc}", allowed_file, file, line)
        )
        return None
    table = _read_rows(text, name, fpath, period, problems)
    if len(problems) != n_before:
        return None
    return table
