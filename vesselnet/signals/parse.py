"""Time-dependent boundary signals.

A *signal* is a function of time ``t`` that gives a boundary value: an
inflow, a pressure, a resistance, ... Its value is in whatever unit the
boundary condition using it expects (the units of the network); ``t`` is in
the time unit of the network.

A network description can give a signal in these forms (see
:func:`parse_signal`):

=====================================================  ========================
spec                                                   signal
=====================================================  ========================
``1.5e4``                                              :class:`Constant`
``{file: inflow.csv, period: 0.8}``                    :class:`Table`
``{sine: {amplitude: A, frequency: F,``                :class:`Sine`
``phase: P, offset: C}}``
``{expression: "8e4*sin(2*pi*t)"}``                    :class:`Expression`
any Python callable of ``t`` (Python input only)       :class:`CallableSignal`
=====================================================  ========================

Every signal is called with a float or a numpy array of times and returns a
float or an array of the same shape:

>>> s = parse_signal({"expression": "1 + 2*t"})
>>> s(0.5)
2.0
>>> s(np.array([0.0, 1.0])).tolist()
[1.0, 3.0]
>>> print(s.describe())
expression 1 + 2*t
>>> evaluate_all([Constant(1.0), s], 2.0).tolist()
[1.0, 5.0]
"""

from __future__ import annotations

import ast
import math
import numbers
import os
import re
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from ..errors import ConfigError, Problem

__all__ = [
    "Signal",
    "Constant",
    "Table",
    "Sine",
    "Expression",
    "CallableSignal",
    "SignalRangeError",
    "parse_signal",
    "evaluate_all",
    "EXPRESSION_FUNCTIONS",
    "EXPRESSION_CONSTANTS",
    "SIGNAL_KEYS",
]

#: What :func:`parse_signal` accepts, as shown in error messages.
SIGNAL_FORMS = (
    "a number, {file: PATH, period: T}, "
    "{sine: {amplitude: A, frequency: F, phase: P, offset: C}} "
    "or {expression: 'formula in t'}"
)

#: Functions allowed in an :class:`Expression`: name -> (numpy function, number of arguments).
EXPRESSION_FUNCTIONS = {
    "sin": (np.sin, 1),
    "cos": (np.cos, 1),
    "tan": (np.tan, 1),
    "arcsin": (np.arcsin, 1),
    "arccos": (np.arccos, 1),
    "arctan": (np.arctan, 1),
    "sinh": (np.sinh, 1),
    "cosh": (np.cosh, 1),
    "tanh": (np.tanh, 1),
    "exp": (np.exp, 1),
    "log": (np.log, 1),
    "log10": (np.log10, 1),
    "sqrt": (np.sqrt, 1),
    "abs": (np.abs, 1),
    "floor": (np.floor, 1),
    "ceil": (np.ceil, 1),
    "sign": (np.sign, 1),
    "arctan2": (np.arctan2, 2),
    "minimum": (np.minimum, 2),
    "maximum": (np.maximum, 2),
    "heaviside": (np.heaviside, 2),
}

#: Named constants allowed in an :class:`Expression`.
EXPRESSION_CONSTANTS = {"pi": math.pi, "e": math.e}

_BINARY_OPS = {
    ast.Add: (np.add, "+"),
    ast.Sub: (np.subtract, "-"),
    ast.Mult: (np.multiply, "*"),
    ast.Div: (np.true_divide, "/"),
    ast.Pow: (np.power, "**"),
    ast.Mod: (np.mod, "%"),
}
_UNARY_OPS = {ast.UAdd: (np.positive, "+"), ast.USub: (np.negative, "-")}

EXPRESSION_ALLOWED = (
    "an expression may use numbers, the time t, the constants pi and e, "
    "parentheses, the operators + - * / ** % and the functions "
    + ", ".join(
        f"{name}({', '.join('xy'[:n])})" for name, (_, n) in EXPRESSION_FUNCTIONS.items()
    )
)

_MAX_EXPRESSION_LENGTH = 2000


class SignalRangeError(ValueError):
    """A non-periodic :class:`Table` was asked for a time outside its rows.

    Attributes
    ----------
    file : str or None
        The table file (``None`` for a table built from arrays).
    t_first, t_last : float
        Range of times the table covers [time unit of the network].
    time : float
        The asked time outside that range.
    """

    def __init__(self, file, t_first, t_last, time):
        self.file = file
        self.t_first = t_first
        self.t_last = t_last
        self.time = time
        name = f"signal table {file!r}" if file else "signal table"
        super().__init__(
            f"{name} covers t in [{t_first:.9g}, {t_last:.9g}] only, but was asked "
            f"for t = {time:.9g}; extend the table or give 'period' to repeat it"
        )


class Signal:
    """Base class of the boundary signals: a function of time.

    Subclasses implement :meth:`_evaluate` on a float array of times and
    :meth:`describe`.

    Calling a signal with a float (or any 0-d value) returns a Python
    ``float``; calling it with an array of times returns a float array of
    the same shape. Values are in the unit the boundary condition expects.
    """

    def __call__(self, t):
        """Value of the signal at time(s) ``t``.

        Parameters
        ----------
        t : float or array_like
            Time(s) [time unit of the network].

        Returns
        -------
        float or numpy.ndarray
            A float for a scalar ``t``, else a float array shaped like ``t``.
        """
        arr = np.asarray(t, dtype=float)
        out = np.asarray(self._evaluate(arr), dtype=float)
        if arr.ndim == 0:
            return float(out.reshape(-1)[0]) if out.ndim else float(out)
        if out.shape != arr.shape:
            out = np.array(np.broadcast_to(out, arr.shape), dtype=float)
        return out

    def _evaluate(self, t):  # pragma: no cover - abstract
        raise NotImplementedError

    def describe(self) -> str:
        """One-line human-readable description of the signal."""
        return type(self).__name__

    def __repr__(self) -> str:
        return f"<{type(self).__name__}: {self.describe()}>"

    @staticmethod
    def batch(signals, t) -> np.ndarray:
        """Evaluate several signals at one time.

        Parameters
        ----------
        signals : iterable of Signal
            The signals.
        t : float
            Time [time unit of the network].

        Returns
        -------
        numpy.ndarray
            Float array, ``out[i] = signals[i](t)``.

        >>> Signal.batch([Constant(2.0), Sine(1.0, 0.25)], 1.0).tolist()
        [2.0, 1.0]
        """
        t = float(t)
        signals = list(signals)
        return np.fromiter((s(t) for s in signals), dtype=float, count=len(signals))


def evaluate_all(signals, t) -> np.ndarray:
    """Evaluate several signals at one time into a float array.

    Same as :meth:`Signal.batch`.

    >>> evaluate_all([Constant(3.0), Constant(-1.0)], 0.0).tolist()
    [3.0, -1.0]
    """
    return Signal.batch(signals, t)


class Constant(Signal):
    """A value that does not change in time.

    Parameters
    ----------
    value : float
        The value [unit of the boundary condition].

    >>> c = Constant(1333.2)
    >>> c(10.0)
    1333.2
    >>> c(np.zeros(2)).tolist()
    [1333.2, 1333.2]
    """

    def __init__(self, value):
        value = float(value)
        if not math.isfinite(value):
            raise ValueError(f"a constant signal must be finite, got {value}")
        self.value = value

    def _evaluate(self, t):
        return np.full(t.shape, self.value)

    def describe(self) -> str:
        return f"constant {self.value:.9g}"


class Sine(Signal):
    """``offset + amplitude * sin(2 pi frequency t + phase)``.

    Parameters
    ----------
    amplitude : float
        Amplitude [unit of the boundary condition].
    frequency : float
        Frequency [1 / time unit of the network].
    phase : float, optional
        Phase [rad], default 0.
    offset : float, optional
        Mean value [unit of the boundary condition], default 0.

    >>> s = Sine(amplitude=2.0, frequency=0.25, offset=1.0)
    >>> s(1.0)
    3.0
    >>> print(s.describe())
    sine 1 + 2*sin(2*pi*0.25*t + 0)
    """

    def __init__(self, amplitude, frequency, phase=0.0, offset=0.0):
        self.amplitude = float(amplitude)
        self.frequency = float(frequency)
        self.phase = float(phase)
        self.offset = float(offset)
        for name in ("amplitude", "frequency", "phase", "offset"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"sine {name} must be finite, got {getattr(self, name)}")
        self._omega = 2.0 * math.pi * self.frequency

    def _evaluate(self, t):
        return self.offset + self.amplitude * np.sin(self._omega * t + self.phase)

    def describe(self) -> str:
        return (
            f"sine {self.offset:.9g} + {self.amplitude:.9g}*sin(2*pi*{self.frequency:.9g}*t"
            f" + {self.phase:.9g})"
        )


class Table(Signal):
    """Piecewise-linear interpolation of a table of ``(t, value)`` rows.

    Parameters
    ----------
    times : array_like
        Strictly increasing times [time unit of the network].
    values : array_like
        Values at these times [unit of the boundary condition].
    period : float, optional
        If given (> 0), the table is one period of a periodic signal:
        the value at ``t`` is that at ``t`` shifted by a multiple of
        ``period`` into ``[times[0], times[0] + period)``. Between the last
        row and ``times[0] + period`` the values are interpolated towards
        ``values[0]`` (wrap-around), so the table need not start at 0 nor end
        at ``period``. The rows must span at most one period. Without a
        period, asking for a time outside ``[times[0], times[-1]]`` (beyond a
        relative rounding tolerance of 1e-12) raises :class:`SignalRangeError`.
    file : str, optional
        File the table was read from (for messages only).

    Attributes
    ----------
    times, values : numpy.ndarray
        The rows, read-only.
    period : float or None
        The period, if any.

    Raises
    ------
    ValueError
        If the rows are not valid (see above).

    >>> tab = Table([0.0, 0.5], [0.0, 10.0], period=1.0)
    >>> tab(0.25), tab(0.75), tab(1.25)
    (5.0, 5.0, 5.0)
    >>> Table([0.0, 1.0], [1.0, 3.0])(0.5)
    2.0
    """

    def __init__(self, times, values, period=None, *, file=None):
        times = np.array(times, dtype=float).reshape(-1)
        values = np.array(values, dtype=float).reshape(-1)
        if period is not None:
            period = float(period)
        problems = _table_problems(times, values, period)
        if problems:
            raise ValueError("; ".join(msg for msg, _ in problems))
        times.flags.writeable = False
        values.flags.writeable = False
        self.times = times
        self.values = values
        self.period = period
        self.file = None if file is None else str(file)
        t0, t1 = float(times[0]), float(times[-1])
        self._t0 = t0
        self._tol = 1e-12 * max(abs(t0), abs(t1), t1 - t0)
        if period is None:
            self._tt, self._vv = times, values
        else:
            end = t0 + period
            if t1 < end - self._tol:
                self._tt = np.append(times, end)
                self._vv = np.append(values, values[0])
            else:  # the table already closes the period
                self._tt, self._vv = times, values

    @classmethod
    def from_file(cls, file, period=None, *, base_dir=None):
        """Read a table file, see :func:`parse_signal`.

        Raises
        ------
        ConfigError
            If the file cannot be read or its rows are not valid.
        """
        spec = {"file": file} if period is None else {"file": file, "period": period}
        return parse_signal(spec, base_dir=base_dir)

    def __call__(self, t):
        if type(t) is float and self.period is not None:
            # the scalar path of every step: the same arithmetic as _evaluate, without arrays
            t0 = self._t0
            return float(np.interp(t0 + (t - t0) % self.period, self._tt, self._vv))
        return super().__call__(t)

    def _evaluate(self, t):
        if self.period is None:
            lo, hi = self.times[0], self.times[-1]
            bad = (t < lo - self._tol) | (t > hi + self._tol) | np.isnan(t)
            if bad.any():
                raise SignalRangeError(self.file, float(lo), float(hi), float(t[bad].flat[0]))
            return np.interp(t, self._tt, self._vv)
        t0 = self.times[0]
        tau = t0 + np.mod(t - t0, self.period)
        return np.interp(tau, self._tt, self._vv)

    def describe(self) -> str:
        name = self.file if self.file else "<arrays>"
        text = (
            f"table {name}: {len(self.times)} rows, t in "
            f"[{self.times[0]:.9g}, {self.times[-1]:.9g}]"
        )
        if self.period is not None:
            text += f", repeated with period {self.period:.9g}"
        return text


def _table_problems(times, values, period, label=None):
    """Problems of table rows as ``(message, row index or None)``.

    ``label(i)`` names row ``i`` in messages (default ``"row i+1"``).
    """
    if label is None:
        def label(i):
            return f"row {i + 1}"
    out = []
    if times.shape != values.shape:
        return [(f"times ({times.size}) and values ({values.size}) differ in length", None)]
    if times.size < 2:
        return [(f"a table needs at least 2 rows, got {times.size}", None)]
    for name, arr in (("time", times), ("value", values)):
        bad = np.flatnonzero(~np.isfinite(arr))
        if bad.size:
            i = int(bad[0])
            out.append((f"{name} {arr[i]} in {label(i)} is not finite", i))
    if out:
        return out
    step = np.diff(times)
    bad = np.flatnonzero(step <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        out.append(
            (
                f"times must be strictly increasing, but t = {times[i]:.9g} ({label(i)}) "
                f"is not greater than t = {times[i - 1]:.9g} ({label(i - 1)})",
                i,
            )
        )
    if period is not None:
        if not math.isfinite(period) or period <= 0:
            out.append((f"period must be a finite number > 0, got {period}", None))
        else:
            span = float(times[-1] - times[0])
            if span > period * (1 + 1e-12):
                out.append(
                    (
                        f"the table spans {span:.9g} (t in [{times[0]:.9g}, {times[-1]:.9g}]), "
                        f"more than one period {period:.9g}",
                        None,
                    )
                )
    return out


class Expression(Signal):
    """A safe arithmetic formula in ``t``.

    The formula is parsed with :mod:`ast` and only these are allowed:
    numbers, the name ``t``, the constants ``pi`` and ``e``, parentheses,
    unary ``+``/``-``, the binary operators ``+ - * / ** %`` and calls (with
    positional arguments) of the functions in :data:`EXPRESSION_FUNCTIONS`:
    ``sin cos tan arcsin arccos arctan sinh cosh tanh exp log log10 sqrt
    abs floor ceil sign`` (one argument) and ``arctan2 minimum maximum
    heaviside`` (two arguments; ``heaviside(x, h0)`` is 0 for x < 0, h0 at
    0 and 1 for x > 0). Attributes, subscripts, other names, strings,
    comparisons, lambdas etc. are rejected before anything is evaluated. The
    checked tree is turned into a tree of numpy calls (constant parts are
    folded), so it evaluates vectorised on arrays of ``t``. Operators follow
    numpy semantics (e.g. ``(-1)**0.5`` is nan, ``1/0`` is inf, with a numpy
    warning).

    Parameters
    ----------
    source : str
        The formula, e.g. ``"8e4*sin(2*pi*t)"``.

    Raises
    ------
    ValueError
        If the formula is not valid or uses something not allowed.

    >>> f = Expression("1e4 + 2e3*sin(2*pi*t)")
    >>> f(0.25)
    12000.0
    >>> f(np.array([0.0, 0.75])).tolist()
    [10000.0, 8000.0]
    >>> Expression("t.__class__")
    Traceback (most recent call last):
        ...
    ValueError: attribute access 't.__class__' (column 1) is not allowed
    """

    def __init__(self, source):
        if not isinstance(source, str):
            raise ValueError(f"an expression must be a string, got {type(source).__name__}")
        self.source = source
        self._fn = _compile_expression(source)

    def _evaluate(self, t):
        fn = self._fn
        if isinstance(fn, float):
            return np.full(t.shape, fn)
        return fn(t)

    def describe(self) -> str:
        return f"expression {self.source.strip()}"


def _compile_expression(source):
    """Validate ``source`` and build a callable ``f(t_array)`` (or a float)."""
    text = source.strip()
    if not text:
        raise ValueError("the expression is empty")
    if len(text) > _MAX_EXPRESSION_LENGTH:
        raise ValueError(
            f"the expression is longer than {_MAX_EXPRESSION_LENGTH} characters"
        )
    try:
        tree = ast.parse(text, mode="eval")
    except SyntaxError as exc:
        col = f" at column {exc.offset}" if exc.offset else ""
        msg = "" if exc.msg == "invalid syntax" else f": {exc.msg}"
        raise ValueError(f"invalid syntax{col}{msg}") from None
    except (RecursionError, MemoryError, ValueError):
        raise ValueError("the expression is too deeply nested or invalid") from None
    try:
        return _build(tree.body)
    except RecursionError:
        raise ValueError("the expression is too deeply nested") from None


def _where(node):
    col = getattr(node, "col_offset", None)
    return f" (column {col + 1})" if col is not None else ""


def _build(node):
    """Return a float (constant subtree) or a function of the time array."""
    if isinstance(node, ast.Constant):
        value = node.value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"the literal {value!r}{_where(node)} is not a number")
        try:
            value = float(value)
        except OverflowError:
            raise ValueError(f"the number{_where(node)} is too large") from None
        if not math.isfinite(value):
            raise ValueError(f"the number{_where(node)} is not finite")
        return value
    if isinstance(node, ast.Name):
        if node.id == "t":
            return lambda t: t
        if node.id in EXPRESSION_CONSTANTS:
            return EXPRESSION_CONSTANTS[node.id]
        if node.id in EXPRESSION_FUNCTIONS:
            raise ValueError(f"the function {node.id}{_where(node)} must be called")
        raise ValueError(f"unknown name {node.id!r}{_where(node)}; names allowed: t, pi, e")
    if isinstance(node, ast.UnaryOp) and type(node.op) in _UNARY_OPS:
        op = _UNARY_OPS[type(node.op)][0]
        return _apply(op, [_build(node.operand)])
    if isinstance(node, ast.BinOp) and type(node.op) in _BINARY_OPS:
        op = _BINARY_OPS[type(node.op)][0]
        return _apply(op, [_build(node.left), _build(node.right)])
    if isinstance(node, ast.Call):
        func = node.func
        if not isinstance(func, ast.Name):
            raise ValueError(
                f"calling {_snippet(func)}{_where(node)} is not allowed; only the listed "
                "functions may be called"
            )
        if func.id not in EXPRESSION_FUNCTIONS:
            raise ValueError(f"the function {func.id!r}{_where(node)} is not allowed")
        fn, nargs = EXPRESSION_FUNCTIONS[func.id]
        if node.keywords or any(isinstance(a, ast.Starred) for a in node.args):
            raise ValueError(f"{func.id}(){_where(node)} takes positional arguments only")
        if len(node.args) != nargs:
            raise ValueError(
                f"{func.id}(){_where(node)} takes {nargs} argument{'s' * (nargs != 1)}, "
                f"got {len(node.args)}"
            )
        return _apply(fn, [_build(a) for a in node.args])
    if isinstance(node, ast.Attribute):
        raise ValueError(f"attribute access {_snippet(node)}{_where(node)} is not allowed")
    if isinstance(node, (ast.BinOp, ast.UnaryOp)):
        raise ValueError(
            f"the operator {type(node.op).__name__} in {_snippet(node)}{_where(node)} "
            "is not allowed"
        )
    kind = _KIND_NAMES.get(type(node), type(node).__name__)
    raise ValueError(f"{kind} ({_snippet(node)}{_where(node)}) are not allowed")


_KIND_NAMES = {
    ast.Subscript: "subscripts",
    ast.Lambda: "lambdas",
    ast.Compare: "comparisons",
    ast.BoolOp: "and/or",
    ast.IfExp: "conditional expressions",
    ast.NamedExpr: "assignments",
    ast.List: "lists",
    ast.Tuple: "tuples",
    ast.Dict: "dicts",
    ast.Set: "sets",
    ast.ListComp: "comprehensions",
    ast.SetComp: "comprehensions",
    ast.DictComp: "comprehensions",
    ast.GeneratorExp: "comprehensions",
    ast.JoinedStr: "f-strings",
    ast.Starred: "starred arguments",
    ast.Await: "await",
    ast.Yield: "yield",
    ast.YieldFrom: "yield",
    ast.Slice: "slices",
}


def _snippet(node):
    try:
        text = ast.unparse(node)
    except Exception:  # pragma: no cover - defensive
        return ""
    return repr(text if len(text) <= 40 else text[:37] + "...")


def _apply(fn, args):
    """Fold constant arguments, else return a closure calling ``fn``."""
    if all(isinstance(a, float) for a in args):
        with np.errstate(all="ignore"):
            return float(fn(*(np.float64(a) for a in args)))
    if len(args) == 1:
        (a,) = args
        return lambda t: fn(a(t))
    a, b = args
    if isinstance(a, float):
        return lambda t: fn(a, b(t))
    if isinstance(b, float):
        return lambda t: fn(a(t), b)
    return lambda t: fn(a(t), b(t))


class CallableSignal(Signal):
    """A signal given by a Python callable ``func(t)``.

    ``func`` is first called with the whole array of times; if that fails or
    gives a result of the wrong shape, it is called once per time with a
    float.  Like every signal it must be a function of time only: a boundary
    condition evaluates it once per time and re-uses the value (the
    second-order scheme solves each node several times at one time).

    Parameters
    ----------
    func : callable
        ``func(t) -> float`` (or an array for an array ``t``), in the unit
        of the boundary condition.

    >>> import math
    >>> s = CallableSignal(lambda t: 2.0 * t)
    >>> s(1.5)
    3.0
    >>> CallableSignal(math.cos)(np.array([0.0, 0.0])).tolist()
    [1.0, 1.0]
    """

    def __init__(self, func):
        if not callable(func):
            raise TypeError(f"expected a callable of t, got {type(func).__name__}")
        self.func = func

    def __call__(self, t):
        arr = np.asarray(t, dtype=float)
        if arr.ndim == 0:
            return float(self.func(float(arr)))
        try:
            out = np.asarray(self.func(arr), dtype=float)
            if out.shape != arr.shape:
                out = np.array(np.broadcast_to(out, arr.shape), dtype=float)
            return out
        except Exception:
            pass
        flat = [float(self.func(float(x))) for x in arr.reshape(-1)]
        return np.array(flat, dtype=float).reshape(arr.shape)

    def _evaluate(self, t):  # pragma: no cover - __call__ is overridden
        return self(t)

    def describe(self) -> str:
        name = getattr(self.func, "__qualname__", None) or type(self.func).__name__
        return f"Python callable {name}"


# --------------------------------------------------------------------------- parsing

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


_SPLIT = re.compile(r"[,\s]+")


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

    rows_allowed = "rows of two numbers 't value' (or 't, value'); '#' starts a comment"
    times, values, lines = [], [], []
    bad_rows = 0
    for lineno, raw_line in enumerate(text.splitlines(), start=1):
        content = raw_line.split("#", 1)[0].strip()
        if not content:
            continue
        fields = [f for f in _SPLIT.split(content) if f]
        msg = None
        if len(fields) != 2:
            msg = f"expected 2 columns (t, value), found {len(fields)}: {content!r}"
        else:
            try:
                t_val, v_val = float(fields[0]), float(fields[1])
            except ValueError:
                msg = f"not two numbers: {content!r}"
        if msg is not None:
            bad_rows += 1
            if bad_rows <= 5:
                problems.append(
                    Problem(fpath, f"line {lineno} of {name}: {msg}", rows_allowed, name, lineno)
                )
            continue
        times.append(t_val)
        values.append(v_val)
        lines.append(lineno)
    if bad_rows > 5:
        problems.append(
            Problem(fpath, f"{bad_rows - 5} more bad rows in {name}", rows_allowed, name, None)
        )
    if bad_rows:
        return None
    t_arr = np.array(times, dtype=float)
    v_arr = np.array(values, dtype=float)
    for msg, row in _table_problems(t_arr, v_arr, period, lambda i: f"line {lines[i]}"):
        data_line = lines[row] if row is not None else None
        problems.append(Problem(fpath, f"table file {name}: {msg}", rows_allowed, name, data_line))
    if len(problems) != n_before:
        return None
    return Table(t_arr, v_arr, period, file=name)
