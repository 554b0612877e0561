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

>>> import numpy as np
>>> s = parse_signal({"expression": "1 + 2*t"})
>>> s(0.5)
2.0
>>> s(np.array([0.0, 1.0])).tolist()
[1.0, 3.0]
>>> print(s.describe())
expression 1 + 2*t
>>> evaluate_all([Constant(1.0), s], 2.0).tolist()
[1.0, 5.0]

The package holds one idea per module:

* ``base``: :class:`Signal`, the contract of every signal and its
  evaluation (:meth:`Signal.batch`, :func:`evaluate_all`);
* ``basic``: :class:`Constant`, :class:`Sine` and :class:`CallableSignal`;
* ``table``: :class:`Table`, the checks of its rows and the reading of a
  table file (:class:`SignalRangeError`);
* ``expression``: :class:`Expression`, the safe formula in ``t`` compiled to
  numpy calls (:data:`EXPRESSION_FUNCTIONS`, :data:`EXPRESSION_CONSTANTS`);
* ``parse``: :func:`parse_signal`, a network-description value to a signal,
  every problem located (:data:`SIGNAL_KEYS`).
"""

from .base import Signal, evaluate_all
from .basic import CallableSignal, Constant, Sine
from .expression import EXPRESSION_ALLOWED, EXPRESSION_CONSTANTS, EXPRESSION_FUNCTIONS, Expression
from .parse import SIGNAL_FORMS, SIGNAL_KEYS, parse_signal
from .table import SignalRangeError, Table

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
