"""The signals given by a few numbers or by Python: constant, sine, callable."""

from __future__ import annotations

import math

import numpy as np

from .base import Signal

__all__ = ["Constant", "Sine", "CallableSignal"]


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
