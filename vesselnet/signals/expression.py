"""Expression signals: a safe arithmetic formula in ``t``, compiled to numpy calls.

The formula is parsed with :mod:`ast`; only numbers, ``t``, the constants of
:data:`EXPRESSION_CONSTANTS`, arithmetic operators and the functions of
:data:`EXPRESSION_FUNCTIONS` pass the check, and the checked tree becomes a
tree of numpy calls with its constant parts folded (:func:`_build`), so it
evaluates vectorised on arrays of ``t``.
"""

from __future__ import annotations

import ast
import math

import numpy as np

from .base import Signal

__all__ = ["Expression", "EXPRESSION_FUNCTIONS", "EXPRESSION_CONSTANTS", "EXPRESSION_ALLOWED"]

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
