"""The contract of a boundary signal and its evaluation.

A :class:`Signal` is a function of time; a subclass implements
:meth:`Signal._evaluate` on a float array of times, and calling the signal
turns a scalar time into a Python ``float`` and an array into an array of
the same shape.  :meth:`Signal.batch` (and :func:`evaluate_all`) evaluates
the signals of a node batch at one time, as the time step does.
"""

from __future__ import annotations

import numpy as np

__all__ = ["Signal", "evaluate_all"]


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

        >>> from vesselnet.signals import Constant, Sine
        >>> Signal.batch([Constant(2.0), Sine(1.0, 0.25)], 1.0).tolist()
        [2.0, 1.0]
        """
        t = float(t)
        signals = list(signals)
        return np.fromiter((s(t) for s in signals), dtype=float, count=len(signals))


def evaluate_all(signals, t) -> np.ndarray:
    """Evaluate several signals at one time into a float array.

    Same as :meth:`Signal.batch`.

    >>> from vesselnet.signals import Constant
    >>> evaluate_all([Constant(3.0), Constant(-1.0)], 0.0).tolist()
    [3.0, -1.0]
    """
    return Signal.batch(signals, t)
