"""Table signals: piecewise-linear rows of ``(t, value)``, from arrays or a text file.

:class:`Table` interpolates its rows, repeated with a period or bounded
(:class:`SignalRangeError` outside them); :func:`_table_problems` checks rows
and :func:`_read_rows` reads the rows of a table file's text, each problem
located at its line of that file.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..errors import Problem
from .base import Signal

__all__ = ["Table", "SignalRangeError"]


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
        from .parse import parse_signal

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


_SPLIT = re.compile(r"[,\s]+")


def _read_rows(text, name, fpath, period, problems):
    """The :class:`Table` in the text of table file ``name``, or ``None`` if it has problems.

    Each problem (a bad row, rows that are not a valid table) is appended to
    ``problems`` at ``fpath`` (where the description names the file) and
    located at its line in the table file.
    """
    n_before = len(problems)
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
