"""Declared node parameters as the numeric ``(nodes, m)`` table a compiled kernel reads.

:class:`SignalColumns` evaluates the time-dependent entries of such a table
(signals) once per new time; periodic :class:`~vesselnet.signals.Table`
signals -- the measured inflow waveforms of the arterial networks -- are
interpolated in one compiled call, every other signal in Python.
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from ..kernels import jit
from ..params import Param
from ..signals import Constant, Table

__all__ = ["ParameterTable", "SignalColumns", "periodic_tables_at"]


@jit
def periodic_tables_at(t, table, index, par, knots):
    """``table[index[0, k], index[1, k]]`` = periodic table ``k`` at time ``t``, for every ``k``.

    Table ``k`` has the knots ``tt = knots[0, a:b]`` (closing its period) and
    values ``vv = knots[1, a:b]``, ``a, b = index[2, k], index[3, k]``; its
    value is the piecewise-linear interpolant at ``t0 + (t - t0) mod period``,
    ``t0, period = par[:, k]``.  The arithmetic is that of
    :class:`~vesselnet.signals.Table` (Python's floating modulo and
    ``numpy.interp``'s formula, its edge cases included), to the last bit.
    (Few arguments: each one costs time per call.)
    """
    tt = knots[0]
    vv = knots[1]
    for k in range(index.shape[1]):
        a = index[2, k]
        b = index[3, k]
        x = par[0, k] + (t - par[0, k]) % par[1, k]
        if x != x:  # NaN
            y = x
        elif x < tt[a]:
            y = vv[a]
        elif x > tt[b - 1]:
            y = vv[b - 1]
        else:
            j = a + np.searchsorted(tt[a:b], x, side="right") - 1  # tt[j] <= x < tt[j + 1]
            if j == b - 1 or tt[j] == x:
                y = vv[j]
            else:
                slope = (vv[j + 1] - vv[j]) / (tt[j + 1] - tt[j])
                y = slope * (x - tt[j]) + vv[j]
                if y != y:  # as numpy.interp: from the other knot, then the flat value
                    y = slope * (x - tt[j + 1]) + vv[j + 1]
                    if y != y and vv[j] == vv[j + 1]:
                        y = vv[j]
        table[index[0, k], index[1, k]] = y


class SignalColumns:
    """The signal entries of a numeric parameter table, evaluated once per new time.

    A :class:`~vesselnet.signals.Constant` is written into the table once
    (:meth:`add`); a periodic :class:`~vesselnet.signals.Table` goes to the
    compiled :func:`periodic_tables_at`; any other signal is called in
    Python.  Signals are functions of time only, so a time is evaluated once
    however often a batch is solved at it.

    Parameters
    ----------
    table : ndarray, shape ``(nodes, m)``
        The parameter table, updated in place.
    """

    def __init__(self, table: np.ndarray):
        self.table = table
        self._python = []  # (row, column, signal)
        self._periodic = []  # (row, column, Table)
        self._packed = None  # the periodic tables' arrays for periodic_tables_at
        self._time = None

    def add(self, col: int, rows: Sequence[int], signals: Sequence) -> None:
        """Entries ``table[rows[i], col]`` of ``signals[i]``."""
        for i, sg in zip(rows, signals):
            if isinstance(sg, Constant):
                self.table[i, col] = sg.value
            elif type(sg) is Table and sg.period is not None:
                self._periodic.append((i, col, sg))
            else:
                self._python.append((i, col, sg))
        self._packed = None
        self._time = None

    def __bool__(self) -> bool:
        """Whether any entry depends on time."""
        return bool(self._python or self._periodic)

    def _pack(self):
        ts = self._periodic
        stop = np.cumsum([sg._tt.size for _, _, sg in ts])
        index = np.array([[i for i, _, _ in ts], [c for _, c, _ in ts],
                          [0, *stop[:-1]], stop], dtype=np.int64)
        par = np.array([[sg._t0 for _, _, sg in ts], [sg.period for _, _, sg in ts]],
                       dtype=float)
        knots = np.array([np.concatenate([sg._tt for _, _, sg in ts]),
                          np.concatenate([sg._vv for _, _, sg in ts])], dtype=float)
        self._packed = (index, par, knots)

    def at(self, t: float) -> np.ndarray:
        """The table with every signal at time ``t`` (the same array, updated in place)."""
        if t != self._time:
            if self._periodic:
                if self._packed is None:
                    self._pack()
                periodic_tables_at(float(t), self.table, *self._packed)
            table = self.table
            for i, col, sg in self._python:
                table[i, col] = sg(t)
            self._time = t
        return self.table


class ParameterTable:
    """One column per declared parameter, in declaration order; signals evaluated per time.

    Numbers and integers are stored as floats, booleans as 0/1, a ``choice``
    as the index of its value in ``choices``, a constant signal once and any
    other signal at every new time (:class:`SignalColumns`).

    Parameters
    ----------
    declared : mapping of str to Param
        The node type's ``parameters``.
    values : mapping of str to list
        Validated values, one list entry per node (``NodeCondition.params``).
    nodes : int
        Number of nodes (rows).
    """

    def __init__(self, declared: Mapping[str, Param], values: Mapping[str, list], nodes: int):
        names = list(declared)
        self.table = np.zeros((nodes, len(names)))
        self._signals = SignalColumns(self.table)
        for col, name in enumerate(names):
            p, vals = declared[name], values[name]
            if p.kind == "signal":
                self._signals.add(col, range(nodes), vals)
            elif p.kind == "choice":
                self.table[:, col] = [p.choices.index(v) for v in vals]
            else:
                self.table[:, col] = [float(v) for v in vals]

    def at(self, t: float) -> np.ndarray:
        """The table with every signal at time ``t`` (the same array, updated in place)."""
        return self._signals.at(t)
